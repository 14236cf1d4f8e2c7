//! Spherical coordinates (ISO 80000-2): axes, canonical ranges, poles and origin, round trips,
//! huge and subnormal inputs. Both precisions from one source.
//!
//! Bounds hold for both maths back ends (std and `--no-default-features --features libm`).
//! Measured worst cases are printed: `cargo test -p rot-core --test spherical -- --nocapture 2>&1 | grep measured`.

/// splitmix64: a small deterministic generator for the sweeps.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [−1, 1).
    fn sym(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// `a − b` wrapped to [−π, π].
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

macro_rules! spherical_tests {
    ($modname:ident, $p:ident, $R:ident, $V3:ident,
     bounds { $($bname:ident = $bval:expr),* $(,)? }) => {
        mod $modname {
            use super::{angle_diff, Rng, ToDVec3};
            use proptest::prelude::*;
            use rot_core::$p::Spherical;
            use rot_core::glam::$V3 as V3;
            use rot_core::{Error, SphericalSingularity};
            type R = $R;
            const PREC: &str = stringify!($R);
            const PI: R = core::f64::consts::PI as R;
            const FRAC_PI_2: R = core::f64::consts::FRAC_PI_2 as R;
            $(const $bname: f64 = $bval;)*

            fn sph(v: V3) -> (Spherical, SphericalSingularity) {
                Spherical::from_cartesian(v).unwrap()
            }

            fn in_canonical_range(s: Spherical) -> bool {
                s.r >= 0.0 && (0.0..=PI).contains(&s.theta) && s.phi > -PI && s.phi <= PI
            }

            #[test]
            fn iso_80000_2_axes() {
                let cases = [
                    (V3::X, FRAC_PI_2, 0.0),
                    (V3::Y, FRAC_PI_2, FRAC_PI_2),
                    (-V3::X, FRAC_PI_2, PI),
                    (-V3::Y, FRAC_PI_2, -FRAC_PI_2),
                ];
                for (v, theta, phi) in cases {
                    let (s, flag) = sph(v * 3.0);
                    assert_eq!((s.r, s.theta, s.phi, flag), (3.0, theta, phi, SphericalSingularity::None), "{v}");
                }
                let (s, flag) = sph(V3::new(1.0, 1.0, 2.0f64.sqrt() as R));
                assert!((s.theta - PI / 4.0).abs() <= R::EPSILON && (s.phi - PI / 4.0).abs() <= R::EPSILON);
                assert!((s.r - 2.0).abs() <= 2.0 * R::EPSILON);
                assert_eq!(flag, SphericalSingularity::None);
            }

            #[test]
            fn longitude_at_the_north_pole_is_zero_and_flagged() {
                // The lecture: "what is the longitude at the north or south pole?"
                for (v, theta) in [
                    (V3::new(0.0, 0.0, 5.0), 0.0),
                    (V3::new(-0.0, 0.0, 5.0), 0.0),
                    (V3::new(0.0, -0.0, -3.0), PI),
                    (V3::new(-0.0, -0.0, -R::MAX), PI),
                    (V3::new(0.0, 0.0, R::MIN_POSITIVE * R::EPSILON), 0.0),
                ] {
                    let (s, flag) = sph(v);
                    assert_eq!(flag, SphericalSingularity::Pole, "{v}");
                    assert!(flag.is_singular());
                    assert_eq!((s.theta, s.phi), (theta, 0.0));
                    assert!(s.phi.is_sign_positive());
                    assert_eq!(s.r, v.z.abs());
                }
                // A hair off the axis is not a pole.
                let (s, flag) = sph(V3::new(R::MIN_POSITIVE * R::EPSILON, 0.0, 1.0));
                assert_eq!(flag, SphericalSingularity::None);
                assert!(!flag.is_singular());
                assert!(s.theta > 0.0 && s.phi == 0.0);
            }

            #[test]
            fn origin_has_both_angles_zero_and_is_flagged() {
                for v in [V3::ZERO, V3::new(-0.0, -0.0, -0.0), V3::new(0.0, -0.0, 0.0)] {
                    let (s, flag) = sph(v);
                    assert_eq!(flag, SphericalSingularity::Origin);
                    assert_eq!((s.r, s.theta, s.phi), (0.0, 0.0, 0.0));
                    assert!(s.r.is_sign_positive() && s.theta.is_sign_positive() && s.phi.is_sign_positive());
                }
            }

            #[test]
            fn azimuth_minus_pi_becomes_plus_pi() {
                // atan2(−0, −1) = −π; the range is (−π, π].
                let (s, _) = sph(V3::new(-1.0, -0.0, 0.0));
                assert_eq!(s.phi, PI);
                let (s, _) = sph(V3::new(-1.0, 0.0, 0.0));
                assert_eq!(s.phi, PI);
                // A tiny negative y: atan2 rounds to −π, reported as π (within rounding).
                let (s, _) = sph(V3::new(-1.0, -R::MIN_POSITIVE, 7.0));
                assert_eq!(s.phi, PI);
                // A visible negative y stays just above −π.
                let (s, _) = sph(V3::new(-1.0, -1e-3, 0.0));
                assert!(s.phi > -PI && s.phi < -PI + 2e-3);
                // −0 azimuth is reported as +0.
                let (s, _) = sph(V3::new(1.0, -0.0, 0.0));
                assert!(s.phi == 0.0 && s.phi.is_sign_positive());
            }

            #[test]
            fn huge_components_do_not_overflow() {
                let m = R::MAX;
                let (s, _) = sph(V3::new(m, 0.0, 0.0));
                assert_eq!((s.r, s.theta, s.phi), (m, FRAC_PI_2, 0.0));
                let (s, _) = sph(V3::new(-m, 0.0, 0.0));
                assert_eq!((s.r, s.phi), (m, PI));
                let h = m / 2.0;
                let (s, _) = sph(V3::new(h, h, h));
                let r = (f64::from(h) * 3f64.sqrt()) as R;
                assert!((f64::from(s.r) / f64::from(r) - 1.0).abs() <= f64::from(R::EPSILON));
                assert!((f64::from(s.theta) - 2f64.sqrt().atan()).abs() <= f64::from(R::EPSILON));
                assert!((s.phi - PI / 4.0).abs() <= R::EPSILON);
                let (s, _) = sph(V3::new(0.0, h, -h));
                assert!((s.theta - 0.75 * PI).abs() <= 2.0 * R::EPSILON && (s.phi - FRAC_PI_2).abs() <= R::EPSILON);
                let what = "radius |v| overflows the largest finite number";
                assert_eq!(Spherical::from_cartesian(V3::new(m, m, 0.0)), Err(Error::OutOfRange { what }));
                assert_eq!(Spherical::from_cartesian(V3::splat(m)), Err(Error::OutOfRange { what }));
            }

            #[test]
            fn subnormal_components_keep_their_precision() {
                let tiny = R::MIN_POSITIVE * R::EPSILON; // the smallest subnormal
                // 3-4-5 in units of the smallest subnormal: exact.
                let (s, _) = sph(V3::new(3.0 * tiny, 4.0 * tiny, 0.0));
                assert_eq!(s.r, 5.0 * tiny);
                assert_eq!(s.theta, FRAC_PI_2);
                assert_eq!(s.phi, (4.0 as R).atan2(3.0));
                let (s, _) = sph(V3::new(tiny, 0.0, tiny));
                assert_eq!(s.theta, PI / 4.0);
                // r = √2·tiny rounds to the nearest subnormal: tiny.
                assert_eq!(s.r, tiny);
                // Mixed: a normal z with subnormal x, y.
                let (s, _) = sph(V3::new(3.0 * tiny, -4.0 * tiny, R::MIN_POSITIVE));
                let want = (5.0 * f64::from(tiny)).atan2(f64::from(R::MIN_POSITIVE));
                assert!((f64::from(s.theta) - want).abs() <= f64::from(R::EPSILON) * want);
                assert_eq!(s.phi, (-4.0 as R).atan2(3.0));
            }

            #[test]
            fn non_finite_input_is_refused() {
                for bad in [R::NAN, R::INFINITY, R::NEG_INFINITY] {
                    for i in 0..3 {
                        let mut a = [1.0 as R; 3];
                        a[i] = bad;
                        assert_eq!(Spherical::from_cartesian(V3::from_array(a)), Err(Error::NonFinite));
                    }
                    assert_eq!(Spherical::new(bad, 0.0, 0.0), Err(Error::NonFinite));
                    assert_eq!(Spherical::new(1.0, bad, 0.0), Err(Error::NonFinite));
                    assert_eq!(Spherical::new(1.0, 0.0, bad), Err(Error::NonFinite));
                }
            }

            #[test]
            fn new_checks_radius_and_accepts_any_angles() {
                assert_eq!(Spherical::new(-1.0, 0.0, 0.0), Err(Error::OutOfRange { what: "radius must be >= 0" }));
                assert_eq!(Spherical::new(-R::MIN_POSITIVE, 0.0, 0.0).map(|_| ()), Err(Error::OutOfRange { what: "radius must be >= 0" }));
                let s = Spherical::new(2.0, 1.0, -0.5).unwrap();
                assert_eq!((s.r, s.theta, s.phi), (2.0, 1.0, -0.5));
                // Out-of-range angles name a point; from_cartesian gives its canonical form.
                let odd = Spherical::new(2.0, -1.0, 0.5 + 4.0 * PI).unwrap();
                let (c, _) = sph(odd.to_cartesian());
                assert!((c.r - 2.0).abs() <= 2.0 * R::EPSILON);
                assert!((c.theta - 1.0).abs() <= 8.0 * R::EPSILON, "{}", c.theta);
                assert!(angle_diff(f64::from(c.phi), 0.5 - std::f64::consts::PI).abs() <= 8.0 * f64::from(R::EPSILON), "{}", c.phi);
                assert!(in_canonical_range(c));
            }

            #[test]
            fn to_cartesian_is_the_iso_formula_and_direction_is_unit() {
                let mut rng = Rng(1);
                let mut worst: f64 = 0.0;
                for _ in 0..5000 {
                    let s = Spherical::new((10.0 * rng.sym().abs()) as R, (PI as f64 * rng.sym().abs()) as R, (PI as f64 * rng.sym()) as R).unwrap();
                    let (st, ct) = s.theta.sin_cos();
                    let (sp, cp) = s.phi.sin_cos();
                    let want = V3::new(s.r * st * cp, s.r * st * sp, s.r * ct);
                    assert!((s.to_cartesian() - want).abs().max_element() <= 2.0 * R::EPSILON * s.r.max(1.0));
                    let d = s.direction();
                    worst = worst.max(f64::from((d.length() - 1.0).abs()));
                    assert!((d * s.r - s.to_cartesian()).abs().max_element() <= R::EPSILON * s.r.max(1.0));
                }
                eprintln!("measured {PREC}: | |direction| − 1 | = {worst:e}");
                assert!(worst <= DIRECTION_UNIT, "{worst:e}");
            }

            /// Random vectors of every magnitude and shape (some components zero, some a hair
            /// from the axes).
            fn vectors(rng: &mut Rng) -> Vec<V3> {
                let mut out = Vec::new();
                for i in 0..40_000 {
                    let scale = (f64::from(R::MAX_EXP) * 0.95 * rng.sym()).exp2();
                    let mut v = [rng.sym(), rng.sym(), rng.sym()];
                    match i % 8 {
                        0 => v[0] = 0.0,
                        1 => v[1] = 0.0,
                        2 => { v[0] *= 1e-6; v[1] *= 1e-6 } // near a pole
                        3 => v[2] *= 1e-6,                   // near the equator
                        4 => v[1] *= 1e-6,                   // near the xz half-planes
                        _ => {}
                    }
                    let v = V3::new((v[0] * scale) as R, (v[1] * scale) as R, (v[2] * scale) as R);
                    if v.is_finite() {
                        out.push(v);
                    }
                }
                out
            }

            #[test]
            fn cartesian_round_trip_and_canonical_ranges() {
                let mut rng = Rng(2);
                let mut worst: f64 = 0.0;
                for v in vectors(&mut rng) {
                    let Ok((s, flag)) = Spherical::from_cartesian(v) else { panic!("{v}") };
                    assert!(in_canonical_range(s), "{v} → {s:?}");
                    assert_eq!(flag == SphericalSingularity::Pole, v.x == 0.0 && v.y == 0.0 && v.z != 0.0);
                    // Relative to |v|, in f64.
                    let back = s.to_cartesian();
                    let n = f64::from(s.r);
                    if n > f64::from(R::MIN_POSITIVE) / f64::from(R::EPSILON) {
                        // Divided first: near Real::MAX the difference would overflow when squared.
                        let d = (back.to_dvec3() / n - v.to_dvec3() / n).length();
                        worst = worst.max(d);
                    }
                }
                eprintln!("measured {PREC}: cartesian → spherical → cartesian |Δv|/|v| = {worst:e}");
                assert!(worst <= CARTESIAN_ROUND_TRIP, "{worst:e}");
            }

            #[test]
            fn spherical_round_trip() {
                let mut rng = Rng(3);
                let (mut wt, mut wp, mut wr): (f64, f64, f64) = (0.0, 0.0, 0.0);
                for i in 0..40_000 {
                    let theta = match i % 4 {
                        0 => 1e-3 + (std::f64::consts::PI - 2e-3) * 0.5 * (1.0 + rng.sym()),
                        1 => 1e-6 * (1.0 + rng.sym()),
                        2 => std::f64::consts::PI - 1e-6 * (1.0 + rng.sym()),
                        _ => std::f64::consts::FRAC_PI_2 + 1e-6 * rng.sym(),
                    } as R;
                    let phi = (std::f64::consts::PI * rng.sym()) as R;
                    let r = (100.0 * rng.sym()).exp2().abs() as R;
                    let s = Spherical::new(r, theta, phi).unwrap();
                    let (back, _) = sph(s.to_cartesian());
                    wt = wt.max((f64::from(back.theta) - f64::from(theta)).abs());
                    // φ is determined to ~ε / sin θ.
                    wp = wp.max(angle_diff(f64::from(back.phi), f64::from(phi)).abs() * f64::from(theta).sin());
                    wr = wr.max((f64::from(back.r) / f64::from(r) - 1.0).abs());
                }
                eprintln!("measured {PREC}: spherical → cartesian → spherical θ {wt:e}, φ·sinθ {wp:e}, r relative {wr:e}");
                assert!(wt <= ROUND_TRIP_THETA, "{wt:e}");
                assert!(wp <= ROUND_TRIP_PHI, "{wp:e}");
                assert!(wr <= ROUND_TRIP_R, "{wr:e}");
            }

            proptest! {
                #[test]
                fn prop_from_cartesian_canonical_and_consistent(x in proptest::num::f64::ANY, y in proptest::num::f64::ANY, z in proptest::num::f64::ANY) {
                    let v = V3::new(x as R, y as R, z as R);
                    match Spherical::from_cartesian(v) {
                        Ok((s, flag)) => {
                            prop_assert!(v.is_finite());
                            prop_assert!(in_canonical_range(s));
                            match flag {
                                SphericalSingularity::Origin => prop_assert!(v == V3::ZERO && s.r == 0.0),
                                SphericalSingularity::Pole => prop_assert!(v.x == 0.0 && v.y == 0.0 && v.z != 0.0 && s.phi == 0.0),
                                SphericalSingularity::None => prop_assert!(v.x != 0.0 || v.y != 0.0),
                            }
                            // The angles agree with the f64 formulas on the same input.
                            let (xd, yd, zd) = (f64::from(v.x), f64::from(v.y), f64::from(v.z));
                            let theta = xd.hypot(yd).atan2(zd);
                            if flag != SphericalSingularity::Origin {
                                prop_assert!((f64::from(s.theta) - theta).abs() <= ANGLE_VS_F64);
                            }
                            if flag == SphericalSingularity::None {
                                prop_assert!(angle_diff(f64::from(s.phi), yd.atan2(xd)).abs() <= ANGLE_VS_F64);
                            }
                        }
                        Err(Error::NonFinite) => prop_assert!(!v.is_finite()),
                        Err(Error::OutOfRange { .. }) => {
                            let (xd, yd, zd) = (f64::from(v.x), f64::from(v.y), f64::from(v.z));
                            prop_assert!(xd.hypot(yd).hypot(zd) > f64::from(R::MAX) * (1.0 - f64::from(R::EPSILON)));
                        }
                        Err(e) => prop_assert!(false, "{e:?}"),
                    }
                }

                #[test]
                fn prop_spherical_round_trip(r in 1e-3f64..1e3, theta in 0.01f64..(std::f64::consts::PI - 0.01), phi in -std::f64::consts::PI..std::f64::consts::PI) {
                    let s = Spherical::new(r as R, theta as R, phi as R).unwrap();
                    let (back, flag) = sph(s.to_cartesian());
                    prop_assert_eq!(flag, SphericalSingularity::None);
                    prop_assert!((f64::from(back.theta) - f64::from(s.theta)).abs() <= ROUND_TRIP_THETA);
                    prop_assert!(angle_diff(f64::from(back.phi), f64::from(s.phi)).abs() * f64::from(s.theta).sin() <= ROUND_TRIP_PHI);
                    prop_assert!((f64::from(back.r) / f64::from(s.r) - 1.0).abs() <= ROUND_TRIP_R);
                }
            }
        }
    };
}

/// `as_dvec3` for both precisions (glam has it on Vec3 only).
trait ToDVec3 {
    fn to_dvec3(self) -> rot_core::glam::DVec3;
}
impl ToDVec3 for rot_core::glam::Vec3 {
    fn to_dvec3(self) -> rot_core::glam::DVec3 {
        self.as_dvec3()
    }
}
impl ToDVec3 for rot_core::glam::DVec3 {
    fn to_dvec3(self) -> rot_core::glam::DVec3 {
        self
    }
}

spherical_tests!(single, f32, f32, Vec3, bounds {
    DIRECTION_UNIT = 1.5e-7,
    CARTESIAN_ROUND_TRIP = 3.5e-7,
    ROUND_TRIP_THETA = 2.5e-7,
    ROUND_TRIP_PHI = 2.5e-7,
    ROUND_TRIP_R = 2.6e-7,
    ANGLE_VS_F64 = 3e-7,
});

spherical_tests!(double, f64, f64, DVec3, bounds {
    DIRECTION_UNIT = 3e-16,
    CARTESIAN_ROUND_TRIP = 8e-16,
    ROUND_TRIP_THETA = 5e-16,
    ROUND_TRIP_PHI = 4.5e-16,
    ROUND_TRIP_R = 5.5e-16,
    ANGLE_VS_F64 = 4.5e-16,
});

/// f32 against the f64 path on the same (exactly representable) input.
mod f32_vs_f64 {
    use super::{angle_diff, Rng};
    use rot_core::glam::Vec3;

    #[test]
    fn f32_from_cartesian_against_f64() {
        let mut rng = Rng(0xf32);
        let (mut wt, mut wp, mut wr): (f64, f64, f64) = (0.0, 0.0, 0.0);
        for i in 0..100_000 {
            let scale = (120.0 * rng.sym()).exp2();
            let mut v = [rng.sym(), rng.sym(), rng.sym()];
            if i % 3 == 0 {
                v[0] *= 1e-5;
                v[1] *= 1e-5;
            }
            // Subnormal and huge scales too.
            let scale = match i % 50 {
                0 => 1e-42,
                1 => 1e38,
                _ => scale,
            };
            let v = Vec3::new(
                (v[0] * scale) as f32,
                (v[1] * scale) as f32,
                (v[2] * scale) as f32,
            );
            if v == Vec3::ZERO {
                continue;
            }
            let (s32, f32flag) = rot_core::Spherical::from_cartesian(v).unwrap();
            let (s64, f64flag) = rot_core::f64::Spherical::from_cartesian(v.as_dvec3()).unwrap();
            assert_eq!(f32flag, f64flag);
            wt = wt.max((f64::from(s32.theta) - s64.theta).abs());
            wp = wp.max(angle_diff(f64::from(s32.phi), s64.phi).abs());
            wr = wr.max((f64::from(s32.r) / (s64.r as f32) as f64 - 1.0).abs());
        }
        eprintln!("measured f32 vs f64: from_cartesian θ {wt:e}, φ {wp:e}, r relative (to the f32-rounded f64 r) {wr:e}");
        assert!(wt <= 3e-7, "{wt:e}");
        assert!(wp <= 3e-7, "{wp:e}");
        assert!(wr <= 1.5e-7, "{wr:e}");
    }

    #[test]
    fn f32_to_cartesian_against_f64() {
        let mut rng = Rng(0xf33);
        let mut worst: f64 = 0.0;
        for _ in 0..50_000 {
            let (r, t, p) = (
                (10.0 * rng.sym().abs()) as f32,
                (std::f64::consts::PI * rng.sym().abs()) as f32,
                (std::f64::consts::PI * rng.sym()) as f32,
            );
            let a = rot_core::Spherical::new(r, t, p).unwrap().to_cartesian();
            let b = rot_core::f64::Spherical::new(r.into(), t.into(), p.into())
                .unwrap()
                .to_cartesian();
            if r > 0.0 {
                worst = worst.max((a.as_dvec3() - b).abs().max_element() / f64::from(r));
            }
        }
        eprintln!("measured f32 vs f64: to_cartesian |Δv|/r {worst:e}");
        assert!(worst <= 1.5e-7, "{worst:e}");
    }
}
