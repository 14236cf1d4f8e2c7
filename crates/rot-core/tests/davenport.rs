//! Davenport angles: Euler axes give Euler angles, round trips over random axes and near gimbal
//! lock, scipy's ranges, `q ≡ −q`, typed errors — both precisions from one macro (scipy
//! agreement in f64: `tests/scipy_frames.rs`).
//!
//! Measured worst cases print with
//! `cargo test -p rot-core --test davenport -- --nocapture 2>&1 | grep measured`.

mod common;

macro_rules! davenport_suite {
    ($name:ident, $m:ident, $t:ty, rebuild: $rebuild:expr, euler: $euler:expr) => {
        mod $name {
            use super::common;
            use rot_core::$m::{DavenportAxes, Rotation, Vec3};
            use rot_core::{Convention, Error, EulerFrame};
            type Real = $t;
            const EPS: Real = <$t>::EPSILON;
            const PI: Real = core::$m::consts::PI;

            /// Random axes with the middle one perpendicular to the others.
            fn rng_axes(rng: &mut common::Rng, frame: EulerFrame) -> DavenportAxes {
                let n2 = rot_core::glam::DVec3::from_array(rng.unit3());
                let perp = |rng: &mut common::Rng| {
                    // Gram-Schmidt twice: perpendicular to rounding even when v is near ±n2.
                    let v = rot_core::glam::DVec3::from_array(rng.unit3());
                    let v = (v - n2 * v.dot(n2)).normalize();
                    (v - n2 * v.dot(n2)).normalize()
                };
                let (n1, n3) = (perp(rng), perp(rng));
                let c = |v: rot_core::glam::DVec3| Vec3::new(v.x as Real, v.y as Real, v.z as Real);
                DavenportAxes::new([c(n1), c(n2) * 2.0, c(n3) * 0.5], frame).unwrap()
            }

            fn as64(r: Rotation) -> rot_core::f64::Rotation {
                let a = r.to_xyzw().map(|c| c as f64);
                rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(a))
            }

            fn wrap(a: Real, b: Real) -> Real {
                let d = (a - b).rem_euclid(2.0 * PI);
                d.min(2.0 * PI - d)
            }

            #[test]
            fn euler_axes_give_euler_angles() {
                let mut rng = common::Rng::new(31);
                let mut worst = 0.0 as Real;
                for c in Convention::ALL {
                    let axes = DavenportAxes::from_convention(c);
                    let [lo, hi] = axes.middle_range();
                    if c.is_proper() {
                        assert!(lo.abs() <= EPS && (hi - PI).abs() <= 2.0 * EPS, "{c:?}");
                    } else {
                        assert!((lo + PI / 2.0).abs() <= 2.0 * EPS && (hi - PI / 2.0).abs() <= 2.0 * EPS, "{c:?}");
                    }
                    for _ in 0..300 {
                        let r = rng.rotation::<Rotation>();
                        let e = r.to_euler(c);
                        let d = r.to_davenport(&axes);
                        assert_eq!(e.gimbal_lock, d.gimbal_lock);
                        for i in 0..3 {
                            worst = worst.max(wrap(e.angles[i], d.angles[i]));
                        }
                        let a = [0.3, -1.1, 2.5];
                        let f = Rotation::from_davenport(&axes, a).unwrap();
                        assert!(f.approx_eq(Rotation::from_euler(c, a).unwrap(), 8.0 * EPS));
                    }
                    // At lock: the same flag, the third angle 0.
                    let [lo, _] = axes.middle_range();
                    let r = Rotation::from_davenport(&axes, [0.4, lo, 0.2]).unwrap();
                    let d = r.to_davenport(&axes);
                    assert!(d.gimbal_lock && d.angles[2] == 0.0, "{c:?} {d:?}");
                    assert!(r.to_euler(c).gimbal_lock);
                }
                println!("measured davenport: Euler-axis angles vs to_euler {worst:.2e} rad");
                assert!(worst <= $euler, "{worst}");
            }

            #[test]
            fn round_trip_over_random_axes_and_near_lock() {
                let mut rng = common::Rng::new(32);
                let mut worst = 0.0f64;
                let mut worst_lock = 0.0f64;
                let mut locked = 0;
                for frame in [EulerFrame::Extrinsic, EulerFrame::Intrinsic] {
                    for _ in 0..200 {
                        let axes = rng_axes(&mut rng, frame);
                        let [lo, hi] = axes.middle_range();
                        for _ in 0..10 {
                            let r = rng.rotation::<Rotation>();
                            let e = r.to_davenport(&axes);
                            assert!(lo <= e.angles[1] && e.angles[1] <= hi, "{e:?} {lo} {hi}");
                            assert!(e.angles[0].abs() <= PI && e.angles[2].abs() <= PI);
                            assert_eq!((-r).to_davenport(&axes), e);
                            let back = Rotation::from_davenport(&axes, e.angles).unwrap();
                            worst = worst.max(as64(back).angle_to(as64(r)));
                        }
                        for k in 0..=15 {
                            let d = (10.0 as Real).powi(-k);
                            for (edge, s) in [(lo, 1.0), (lo, -1.0), (hi, 1.0), (hi, -1.0)] {
                                let a = [rng.uniform(-3.0, 3.0) as Real, edge + s * d, rng.uniform(-3.0, 3.0) as Real];
                                let r = Rotation::from_davenport(&axes, a).unwrap();
                                let e = r.to_davenport(&axes);
                                locked += e.gimbal_lock as usize;
                                if e.gimbal_lock {
                                    assert_eq!(e.angles[2], 0.0);
                                }
                                let back = Rotation::from_davenport(&axes, e.angles).unwrap();
                                worst_lock = worst_lock.max(as64(back).angle_to(as64(r)));
                            }
                        }
                    }
                }
                println!("measured davenport: rebuild {worst:.2e} rad, within 1..1e-15 rad of lock {worst_lock:.2e} rad ({locked} locked)");
                assert!(locked > 0);
                assert!(worst.max(worst_lock) <= $rebuild, "{worst} {worst_lock}");
            }

            #[test]
            fn axes_are_checked() {
                let f = EulerFrame::Extrinsic;
                assert_eq!(DavenportAxes::new([Vec3::ZERO, Vec3::Y, Vec3::X], f), Err(Error::ZeroNorm));
                assert_eq!(DavenportAxes::new([Vec3::X, Vec3::new(Real::NAN, 1.0, 0.0), Vec3::X], f), Err(Error::NonFinite));
                for bad in [[Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Z], [Vec3::Z, Vec3::X, Vec3::new(1.0, 0.0, 1.0)]] {
                    assert!(matches!(DavenportAxes::new(bad, f), Err(Error::InvalidAxes { .. })));
                }
                // Within the tolerance is accepted; the first and third may coincide.
                let t = DavenportAxes::ORTHOGONALITY_TOLERANCE * 0.5;
                assert!(DavenportAxes::new([Vec3::X, Vec3::new(t, 1.0, 0.0), Vec3::X], f).is_ok());
                assert!(DavenportAxes::new([Vec3::X, Vec3::Y, -Vec3::X], EulerFrame::Intrinsic).is_ok());
                let axes = DavenportAxes::from_convention(Convention::YAW_PITCH_ROLL);
                assert_eq!(axes.axes(), [Vec3::Z, Vec3::Y, Vec3::X]);
                assert_eq!(axes.frame(), EulerFrame::Intrinsic);
                assert_eq!(Rotation::from_davenport(&axes, [0.0, Real::INFINITY, 0.0]), Err(Error::NonFinite));
            }
        }
    };
}

davenport_suite!(f32_davenport, f32, f32, rebuild: 9.0e-7, euler: 9.6e-7);
davenport_suite!(f64_davenport, f64, f64, rebuild: 1.5e-15, euler: 4.0e-15);
