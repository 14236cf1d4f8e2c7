//! Swing-twist decomposition: reconstruction, the twist about the axis, the swing's axis
//! perpendicular to it, both orders, the degenerate half-turn and tiny twists — both precisions
//! from one macro.
//!
//! Measured worst cases print with
//! `cargo test -p rot-core --test swing_twist -- --nocapture 2>&1 | grep measured`.

mod common;

macro_rules! swing_twist_suite {
    ($name:ident, $m:ident, $t:ty, rebuild: $rebuild:expr, axial: $axial:expr) => {
        mod $name {
            use super::common;
            use rot_core::$m::{Quat, Rotation, SwingTwist, Vec3};
            use rot_core::Error;
            type Real = $t;
            const EPS: Real = <$t>::EPSILON;
            const PI: Real = core::$m::consts::PI;

            fn rng_axis(rng: &mut common::Rng) -> Vec3 {
                Vec3::from_array(rng.unit3().map(|c| c as Real))
            }

            /// The rotations and axes of the sweep: random, tiny twists and swings, near-degenerate.
            fn cases() -> Vec<(Rotation, Vec3)> {
                let mut rng = common::Rng::new(77);
                let mut v = Vec::new();
                for _ in 0..2000 {
                    let n = rng_axis(&mut rng);
                    v.push((rng.rotation(), n * (0.5 + 3.0 * rng.unit() as Real)));
                }
                for k in 0..30 {
                    let n = rng_axis(&mut rng);
                    let perp = n.any_orthonormal_vector();
                    let tiny = (10.0 as Real).powi(-k);
                    let big = rng.uniform(-3.0, 3.0) as Real;
                    // A tiny twist with a big swing, a big twist with a tiny swing, both tiny.
                    for (tw, sw) in [(tiny, big), (big, tiny), (tiny, tiny), (-tiny, big)] {
                        let r = Rotation::from_axis_angle(perp, sw).unwrap()
                            * Rotation::from_axis_angle(n, tw).unwrap();
                        v.push((r, n));
                    }
                    // Near the degenerate case: the axis turned by π ± δ.
                    if k <= 12 {
                        for d in [tiny, -tiny] {
                            let r = Rotation::from_axis_angle(perp, PI + d).unwrap()
                                * Rotation::from_axis_angle(n, big).unwrap();
                            v.push((r, n));
                        }
                    }
                }
                v
            }

            fn check(
                r: Rotation,
                axis: Vec3,
                st: SwingTwist,
                swing_first: bool,
                worst: &mut [f64; 2],
            ) {
                let n = axis.normalize();
                // Measured in f64 on the stored factors: the decomposition's own error.
                let d = |r: Rotation| {
                    let a = r.to_xyzw().map(|c| c as f64);
                    rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(
                        a,
                    ))
                };
                let (sw, tw) = (d(st.swing), d(st.twist));
                let rebuilt = if swing_first { sw * tw } else { tw * sw };
                worst[0] = worst[0].max(rebuilt.angle_to(d(r)));
                let n64 = rot_core::glam::DVec3::from_array(axis.to_array().map(|c| c as f64))
                    .normalize();
                worst[1] = worst[1].max(sw.to_quat().xyz().dot(n64).abs());
                let s = st.swing.to_quat();
                assert!(s.w >= 0.0);
                // The twist is about the axis: its vector part is parallel to n.
                let t = st.twist.to_quat();
                assert!(t.xyz().cross(n).length() <= 4.0 * EPS, "{t:?} {n:?}");
                assert!((-PI..=PI).contains(&st.twist_angle));
                let from_angle = Rotation::from_axis_angle(n, st.twist_angle).unwrap();
                assert!(from_angle.approx_eq(st.twist, 8.0 * EPS));
                assert!(((st.swing.to_quat().length() - 1.0).abs()) <= 4.0 * EPS);
                assert!(((st.twist.to_quat().length() - 1.0).abs()) <= 4.0 * EPS);
            }

            #[test]
            fn swing_times_twist_rebuilds_the_rotation_and_swing_is_perpendicular() {
                let mut worst = [0.0f64; 2];
                for (r, axis) in cases() {
                    let st = r.swing_twist(axis).unwrap();
                    check(r, axis, st, true, &mut worst);
                    let ts = r.twist_swing(axis).unwrap();
                    check(r, axis, ts, false, &mut worst);
                    // The same twist in both orders; the swings are conjugates by the twist.
                    assert_eq!(st.twist, ts.twist);
                    assert_eq!(st.degenerate, ts.degenerate);
                    if !st.degenerate {
                        let conj = st.twist.inverse() * st.swing * st.twist;
                        assert!(conj.approx_eq(ts.swing, 8.0 * EPS));
                    }
                    // q and −q decompose alike.
                    assert_eq!((-r).swing_twist(axis).unwrap(), st);
                }
                println!(
                    "measured swing-twist: rebuild {:.2e} rad, swing axial component {:.2e}",
                    worst[0], worst[1]
                );
                assert!(worst[0] <= $rebuild, "{worst:?}");
                assert!(worst[1] <= $axial, "{worst:?}");
            }

            #[test]
            fn tiny_twists_keep_their_relative_accuracy() {
                let mut worst = 0.0f64;
                for k in 1..=30 {
                    let tw = (10.0 as Real).powi(-k);
                    for sw in [0.0, 1e-20, 0.5, 2.0, -3.0] {
                        for n in [Vec3::X, Vec3::Y, Vec3::Z] {
                            let perp = n.any_orthonormal_vector();
                            // Exact factors: the swing about a coordinate-perpendicular axis.
                            let twist = Rotation::from_axis_angle(n, tw).unwrap();
                            let r = Rotation::from_axis_angle(perp, sw).unwrap() * twist;
                            let st = r.swing_twist(n).unwrap();
                            worst =
                                worst.max(((st.twist_angle - tw) / tw).abs() as f64 / EPS as f64);
                        }
                    }
                }
                println!("measured swing-twist: tiny twist angles to {worst:.1} ulp relative");
                assert!(worst <= 2.0, "{worst}");
            }

            #[test]
            fn half_turn_of_the_axis_is_degenerate_with_identity_twist() {
                for n in [Vec3::X, Vec3::new(1.0, 2.0, -2.0)] {
                    let perp = n.normalize().any_orthonormal_vector();
                    let r = Rotation::from_axis_angle(perp, PI).unwrap();
                    let st = r.swing_twist(n).unwrap();
                    assert!(st.degenerate);
                    assert_eq!(st.twist, Rotation::IDENTITY);
                    assert_eq!(st.twist_angle, 0.0);
                    assert!(
                        st.swing.to_quat() == r.to_quat() || st.swing.to_quat() == -r.to_quat()
                    );
                    let ts = r.twist_swing(n).unwrap();
                    assert!(ts.degenerate && ts.twist == Rotation::IDENTITY);
                }
                // Exactly at the threshold's edge: a quaternion with w = p = 0 exactly.
                let r = Rotation::from_xyzw(0.0, 0.6, 0.8, 0.0).unwrap();
                assert!(r.swing_twist(Vec3::X).unwrap().degenerate);
                // A twist of exactly π is not degenerate: w = 0 but p = 1.
                let st = Rotation::from_rotation_z(PI).swing_twist(Vec3::Z).unwrap();
                assert!(!st.degenerate && (st.twist_angle.abs() - PI).abs() <= 2.0 * EPS);
                assert!(st.swing.approx_eq(Rotation::IDENTITY, 2.0 * EPS));
            }

            #[test]
            fn twist_about_the_axis_itself_and_identity() {
                let r = Rotation::from_rotation_y(1.25);
                let st = r.swing_twist(Vec3::new(0.0, 7.0, 0.0)).unwrap();
                assert!((st.twist_angle - 1.25).abs() <= 2.0 * EPS);
                assert_eq!(st.swing.to_quat().xyz(), Vec3::ZERO);
                let id = Rotation::IDENTITY.swing_twist(Vec3::Z).unwrap();
                assert_eq!(
                    (id.swing, id.twist, id.twist_angle, id.degenerate),
                    (Rotation::IDENTITY, Rotation::IDENTITY, 0.0, false)
                );
                // The negative axis gives the negative angle, the same twist.
                let a = r.swing_twist(Vec3::NEG_Y).unwrap();
                assert!((a.twist_angle + 1.25).abs() <= 2.0 * EPS);
                assert!(a.twist.approx_eq(st.twist, 2.0 * EPS));
                // Huge and tiny axes are normalised robustly.
                for s in [
                    1e-30 as Real,
                    1e30 as Real,
                    Real::MAX,
                    Real::MIN_POSITIVE / 8.0,
                ] {
                    let b = r.swing_twist(Vec3::Y * s).unwrap();
                    assert!((b.twist_angle - 1.25).abs() <= 2.0 * EPS, "{s}");
                }
            }

            #[test]
            fn bad_axes_are_typed_errors() {
                let r = Rotation::from_rotation_x(0.5);
                assert_eq!(r.swing_twist(Vec3::ZERO), Err(Error::ZeroNorm));
                assert_eq!(
                    r.twist_swing(Vec3::new(Real::NAN, 0.0, 1.0)),
                    Err(Error::NonFinite)
                );
                assert_eq!(
                    r.swing_twist(Vec3::new(Real::INFINITY, 0.0, 1.0)),
                    Err(Error::NonFinite)
                );
                // A non-unit quaternion from the unchecked constructor: no panic.
                let junk = Rotation::from_quat_unchecked(Quat::from_xyzw(Real::NAN, 1.0, 0.0, 0.0));
                let _ = junk.swing_twist(Vec3::Z);
            }
        }
    };
}

swing_twist_suite!(f32_swing_twist, f32, f32, rebuild: 2.9e-7, axial: 4.3e-7);
swing_twist_suite!(f64_swing_twist, f64, f64, rebuild: 7.1e-16, axial: 2.8e-16);
