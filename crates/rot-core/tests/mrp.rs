//! Modified Rodrigues parameters: round trips, the shadow set, the tie at π, the identity,
//! extreme inputs, typed errors — both precisions from one macro (scipy agreement in f64:
//! `tests/scipy_frames.rs`).
//!
//! Measured worst cases print with
//! `cargo test -p rot-core --test mrp -- --nocapture 2>&1 | grep measured`.

mod common;

macro_rules! mrp_suite {
    ($name:ident, $m:ident, $t:ty, rebuild: $rebuild:expr) => {
        mod $name {
            use super::common;
            use rot_core::$m::{Quat, Rotation, Vec3};
            use rot_core::Error;
            type Real = $t;
            const EPS: Real = <$t>::EPSILON;
            const PI: Real = core::$m::consts::PI;

            fn as64(r: Rotation) -> rot_core::f64::Rotation {
                let a = r.to_xyzw().map(|c| c as f64);
                rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(a))
            }

            #[test]
            fn round_trip_and_shadow() {
                let mut rng = common::Rng::new(41);
                let mut worst = 0.0f64;
                let mut rs: Vec<Rotation> = (0..5000)
                    .map(|_| {
                        Rotation::from_quat(Quat::from_array(rng.quat().map(|c| c as Real)))
                            .unwrap()
                    })
                    .collect();
                for k in 0..30 {
                    let d = (10.0 as Real).powi(-k);
                    let n = Vec3::from_array(rng.unit3().map(|c| c as Real));
                    rs.push(Rotation::from_axis_angle(n, d).unwrap());
                    rs.push(Rotation::from_axis_angle(n, PI - d).unwrap());
                    rs.push(Rotation::from_axis_angle(n, PI + d).unwrap());
                }
                for r in rs {
                    let p = r.to_mrp();
                    assert!(p.length() <= 1.0 + 2.0 * EPS, "{p:?}");
                    assert_eq!((-r).to_mrp(), p);
                    let back = Rotation::from_mrp(p).unwrap();
                    worst = worst.max(as64(back).angle_to(as64(r)));
                    // |p| = tan(θ/4).
                    assert!((p.length() - (r.angle() / 4.0).tan()).abs() <= 4.0 * EPS);
                    if let Some(s) = r.to_mrp_shadow() {
                        assert!(s.length() >= 1.0 - 2.0 * EPS);
                        let b = Rotation::from_mrp(s).unwrap();
                        worst = worst.max(as64(b).angle_to(as64(r)));
                        let ss = Rotation::mrp_shadow(s).unwrap();
                        assert!(
                            (ss - p).length() <= 4.0 * EPS * (1.0 + p.length()),
                            "{ss:?} {p:?}"
                        );
                    }
                }
                println!(
                    "measured mrp: from_mrp(to_mrp(r)) and from_mrp(shadow) within {worst:.2e} rad"
                );
                assert!(worst <= $rebuild, "{worst}");
            }

            #[test]
            fn tie_at_pi_follows_the_canonical_quaternion() {
                for v in [
                    Vec3::X,
                    Vec3::NEG_Y,
                    Vec3::new(0.0, -0.6, 0.8),
                    Vec3::new(-0.6, 0.0, -0.8),
                ] {
                    let r = Rotation::from_quat(Quat::from_xyzw(v.x, v.y, v.z, 0.0)).unwrap();
                    let p = r.to_mrp();
                    assert_eq!(p, (-r).to_mrp());
                    assert_eq!(p, r.canonical().to_quat().xyz());
                    // The shadow has norm 1 too: it is −p.
                    assert!((r.to_mrp_shadow().unwrap() + p).length() <= 2.0 * EPS);
                }
            }

            #[test]
            fn identity_has_no_shadow_and_extremes_work() {
                assert_eq!(Rotation::IDENTITY.to_mrp(), Vec3::ZERO);
                assert_eq!(Rotation::IDENTITY.to_mrp_shadow(), None);
                assert_eq!(Rotation::mrp_shadow(Vec3::ZERO), None);
                assert_eq!(Rotation::mrp_shadow(Vec3::new(Real::NAN, 0.0, 0.0)), None);
                assert_eq!(Rotation::from_mrp(Vec3::ZERO).unwrap(), Rotation::IDENTITY);
                // Huge parameters are the shadows of tiny rotations: no overflow.
                for s in [1e10 as Real, 1e30 as Real, Real::MAX, -Real::MAX] {
                    let r = Rotation::from_mrp(Vec3::new(s, s * 0.5, 0.0)).unwrap();
                    assert!(
                        r.to_quat().is_finite() && r.angle() <= 4.0 / s.abs() + EPS,
                        "{s} {r:?}"
                    );
                    assert!((r.to_quat().length() - 1.0).abs() <= 4.0 * EPS);
                }
                // Tiny parameters keep their relative accuracy.
                let p = Vec3::new(1e-30, -2e-30, 0.0);
                let r = Rotation::from_mrp(p).unwrap();
                let rel = (r.to_mrp() - p).abs().max_element() / p.abs().max_element();
                assert!(rel <= 2.0 * EPS, "{rel}");
                // The shadow of a tiny rotation is huge but finite.
                let s = r.to_mrp_shadow().unwrap();
                assert!(s.is_finite() && s.length() > 1e29);
                for bad in [Real::NAN, Real::INFINITY, Real::NEG_INFINITY] {
                    assert_eq!(
                        Rotation::from_mrp(Vec3::new(0.0, bad, 0.0)),
                        Err(Error::NonFinite)
                    );
                }
            }
        }
    };
}

mrp_suite!(f32_mrp, f32, f32, rebuild: 4.5e-7);
mrp_suite!(f64_mrp, f64, f64, rebuild: 8.3e-16);
