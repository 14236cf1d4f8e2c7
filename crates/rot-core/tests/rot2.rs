//! Rotations of the plane: the lecture's 2D formulas, angles, matrices, checked constructors.
//! Both precisions from one source.
//!
//! Bounds hold for both maths back ends (std and `--no-default-features --features libm`).
//! Measured worst cases are printed: `cargo test -p rot-core --test rot2 -- --nocapture 2>&1 | grep measured`.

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

macro_rules! rot2_tests {
    ($modname:ident, $p:ident, $R:ident, $V2:ident, $M2:ident,
     bounds { $($bname:ident = $bval:expr),* $(,)? }) => {
        mod $modname {
            use super::{angle_diff, Rng};
            use proptest::prelude::*;
            use rot_core::$p::Rotation2;
            use rot_core::glam::{$M2 as M2, $V2 as V2};
            use rot_core::Error;
            type R = $R;
            const PREC: &str = stringify!($R);
            const PI: R = core::f64::consts::PI as R;
            $(const $bname: f64 = $bval;)*

            fn angles(rng: &mut Rng) -> Vec<R> {
                let mut a: Vec<R> = (0..20_000).map(|_| (std::f64::consts::PI * rng.sym()) as R).collect();
                for d in [0.0, 1e-30, 1e-12, 1e-7, 1e-3] {
                    for base in [0.0, std::f64::consts::FRAC_PI_2, std::f64::consts::PI, -std::f64::consts::FRAC_PI_2] {
                        a.push((base + d) as R);
                        a.push((base - d) as R);
                    }
                }
                a
            }

            #[test]
            fn rotation_formulas_2d_match_the_lecture() {
                // x' = x cos θ − y sin θ, y' = x sin θ + y cos θ.
                let mut rng = Rng(1);
                for _ in 0..1000 {
                    let t = (4.0 * rng.sym()) as R;
                    let v = V2::new(rng.sym() as R, rng.sym() as R);
                    let r = Rotation2::from_angle(t);
                    // cos and sin of θ (to an ulp: the maths back end may be std or libm) ...
                    let (c, s) = r.cos_sin();
                    let (s0, c0) = t.sin_cos();
                    assert!((c - c0).abs() <= R::EPSILON && (s - s0).abs() <= R::EPSILON);
                    // ... and then exactly the lecture's formulas.
                    assert_eq!(r * v, V2::new(v.x * c - v.y * s, v.x * s + v.y * c));
                    assert_eq!(r.rotate(v), r * v);
                }
            }

            #[test]
            fn to_matrix_is_the_lecture_matrix() {
                let mut rng = Rng(2);
                for _ in 0..1000 {
                    let t = (4.0 * rng.sym()) as R;
                    let r = Rotation2::from_angle(t);
                    let (c, s) = r.cos_sin();
                    // Row-major as on paper: [[cos, −sin], [sin, cos]].
                    assert_eq!(r.to_rows(), [[c, -s], [s, c]]);
                    // glam is column-major: the first column is (cos, sin).
                    let m = r.to_matrix();
                    assert_eq!(m.x_axis, V2::new(c, s));
                    assert_eq!(m.y_axis, V2::new(-s, c));
                    assert_eq!(M2::from(r), m);
                    let v = V2::new(rng.sym() as R, rng.sym() as R);
                    assert!((m * v - r * v).abs().max_element() <= R::EPSILON);
                }
            }

            #[test]
            fn quarter_turn_is_counter_clockwise() {
                let r = Rotation2::from_angle(PI / 2.0);
                assert!((r * V2::X - V2::Y).length() <= R::EPSILON);
                assert!((r * V2::Y + V2::X).length() <= R::EPSILON);
                assert!((r.inverse() * V2::Y - V2::X).length() <= R::EPSILON);
            }

            #[test]
            fn angle_round_trip_and_canonical_range() {
                let mut rng = Rng(3);
                let mut worst: f64 = 0.0;
                for a in angles(&mut rng) {
                    let got = Rotation2::from_angle(a).angle();
                    assert!(got > -PI && got <= PI, "{a} → {got}");
                    worst = worst.max(angle_diff(f64::from(got), f64::from(a)).abs());
                }
                eprintln!("measured {PREC}: from_angle(a).angle() − a = {worst:e}");
                assert!(worst <= ANGLE_ROUND_TRIP, "{worst:e}");
            }

            #[test]
            fn half_turn_angle_is_plus_pi() {
                assert_eq!(Rotation2::from_cos_sin(-1.0, -0.0).unwrap().angle(), PI);
                assert_eq!(Rotation2::from_cos_sin(-1.0, 0.0).unwrap().angle(), PI);
                assert_eq!(Rotation2::from_cos_sin_unchecked(-1.0, -1e-30).angle(), PI);
                for t in [PI, -PI] {
                    let a = Rotation2::from_angle(t).angle();
                    assert!(a > -PI && a <= PI && (f64::from(a).abs() - std::f64::consts::PI).abs() <= f64::from(R::EPSILON) * 4.0, "{a}");
                }
                assert_eq!(Rotation2::IDENTITY.angle(), 0.0);
                assert_eq!(Rotation2::default(), Rotation2::IDENTITY);
            }

            #[test]
            fn composition_adds_angles_and_is_the_matrix_product() {
                let mut rng = Rng(4);
                let (mut wa, mut wm): (f64, f64) = (0.0, 0.0);
                for _ in 0..20_000 {
                    let (a, b) = ((PI as f64 * rng.sym()) as R, (PI as f64 * rng.sym()) as R);
                    let (ra, rb) = (Rotation2::from_angle(a), Rotation2::from_angle(b));
                    let ab = ra * rb;
                    wa = wa.max(angle_diff(f64::from(ab.angle()), f64::from(a) + f64::from(b)).abs());
                    let d = (ab.to_matrix() - ra.to_matrix() * rb.to_matrix()).to_cols_array();
                    wm = wm.max(d.iter().fold(0.0, |m: f64, x| m.max(f64::from(x.abs()))));
                    assert_eq!(ra * rb, rb * ra);
                    let mut c = ra;
                    c *= rb;
                    assert_eq!(c, ab);
                }
                eprintln!("measured {PREC}: (a·b).angle() − (a + b) = {wa:e}, |M(a·b) − M(a)M(b)| = {wm:e}");
                assert!(wa <= COMPOSE_ANGLE, "{wa:e}");
                assert!(wm <= COMPOSE_MATRIX, "{wm:e}");
            }

            #[test]
            fn inverse_undoes_the_rotation() {
                let mut rng = Rng(5);
                for _ in 0..1000 {
                    let r = Rotation2::from_angle((4.0 * rng.sym()) as R);
                    let i = r.inverse() * r;
                    assert!((i.angle()).abs() <= 2.0 * R::EPSILON);
                    assert_eq!(r.inverse().inverse(), r);
                }
            }

            #[test]
            fn from_cos_sin_normalises_robustly() {
                assert_eq!(Rotation2::from_cos_sin(3.0, 4.0).unwrap().cos_sin(), (0.6, 0.8));
                assert_eq!(Rotation2::from_cos_sin(-30.0, 40.0).unwrap().cos_sin(), (-0.6, 0.8));
                let h = core::f64::consts::FRAC_1_SQRT_2 as R;
                let (c, s) = Rotation2::from_cos_sin(R::MAX, R::MAX).unwrap().cos_sin();
                assert!((c - h).abs() <= R::EPSILON && (s - h).abs() <= R::EPSILON);
                // Subnormal: 3 and 4 times the smallest subnormal.
                let tiny = R::MIN_POSITIVE * R::EPSILON;
                assert_eq!(Rotation2::from_cos_sin(3.0 * tiny, 4.0 * tiny).unwrap().cos_sin(), (0.6, 0.8));
                assert_eq!(Rotation2::from_cos_sin(0.0, -tiny).unwrap().cos_sin(), (0.0, -1.0));
                assert_eq!(Rotation2::from_cos_sin(0.0, 0.0), Err(Error::ZeroNorm));
                assert_eq!(Rotation2::from_cos_sin(-0.0, 0.0), Err(Error::ZeroNorm));
                for bad in [R::NAN, R::INFINITY, R::NEG_INFINITY] {
                    assert_eq!(Rotation2::from_cos_sin(bad, 1.0), Err(Error::NonFinite));
                    assert_eq!(Rotation2::from_cos_sin(1.0, bad), Err(Error::NonFinite));
                }
            }

            #[test]
            fn from_cos_sin_unit_and_direction_worst_case() {
                let mut rng = Rng(8);
                let (mut wu, mut wd): (f64, f64) = (0.0, 0.0);
                for _ in 0..50_000 {
                    // Components of any magnitude, from subnormal to near the largest.
                    let e = |rng: &mut Rng| (f64::from(R::MAX_EXP) * 1.1 * rng.sym()).exp2();
                    let (c, s) = ((rng.sym() * e(&mut rng)) as R, (rng.sym() * e(&mut rng)) as R);
                    let Ok(r) = Rotation2::from_cos_sin(c, s) else { continue };
                    let (rc, rs) = r.cos_sin();
                    let (rc, rs) = (f64::from(rc), f64::from(rs));
                    wu = wu.max((rc * rc + rs * rs - 1.0).abs());
                    wd = wd.max(angle_diff(rs.atan2(rc), f64::from(s).atan2(f64::from(c))).abs());
                }
                eprintln!("measured {PREC}: from_cos_sin | c² + s² − 1 | = {wu:e}, direction error {wd:e}");
                assert!(wu <= UNIT, "{wu:e}");
                assert!(wd <= DIRECTION, "{wd:e}");
            }

            proptest! {
                #[test]
                fn prop_from_cos_sin_is_unit_and_keeps_direction(c in proptest::num::f64::ANY, s in proptest::num::f64::ANY) {
                    let (c, s) = (c as R, s as R);
                    match Rotation2::from_cos_sin(c, s) {
                        Ok(r) => {
                            let (rc, rs) = r.cos_sin();
                            let (rc, rs) = (f64::from(rc), f64::from(rs));
                            prop_assert!((rc * rc + rs * rs - 1.0).abs() <= UNIT);
                            // Same direction: the f64 angle of the input.
                            let want = f64::from(s).atan2(f64::from(c));
                            let e = angle_diff(rs.atan2(rc), want).abs();
                            prop_assert!(e <= DIRECTION, "{e:e}");
                        }
                        Err(Error::ZeroNorm) => prop_assert!(c == 0.0 && s == 0.0),
                        Err(Error::NonFinite) => prop_assert!(!c.is_finite() || !s.is_finite()),
                        Err(e) => prop_assert!(false, "{e:?}"),
                    }
                }

                #[test]
                fn prop_angle_in_canonical_range(a in -1e4f64..1e4) {
                    let r = Rotation2::from_angle(a as R);
                    let t = r.angle();
                    prop_assert!(t > -PI && t <= PI);
                    prop_assert!(angle_diff(f64::from(t), f64::from(a as R)).abs() <= ANGLE_ROUND_TRIP + f64::from(a.abs() as R) * f64::from(R::EPSILON));
                }

                #[test]
                fn prop_matrix_round_trip(a in -4.0f64..4.0) {
                    let r = Rotation2::from_angle(a as R);
                    let back = Rotation2::from_matrix(r.to_matrix()).unwrap();
                    prop_assert!(angle_diff(f64::from(back.angle()), f64::from(r.angle())).abs() <= MATRIX_ROUND_TRIP);
                    let back = Rotation2::from_rows(r.to_rows()).unwrap();
                    prop_assert!(angle_diff(f64::from(back.angle()), f64::from(r.angle())).abs() <= MATRIX_ROUND_TRIP);
                    prop_assert_eq!(Rotation2::try_from(r.to_matrix()), Rotation2::from_matrix(r.to_matrix()));
                }

                #[test]
                fn prop_checked_matrix_constructors_never_panic(e in proptest::array::uniform4(proptest::num::f64::ANY), t in proptest::num::f64::ANY) {
                    let m = M2::from_cols_array(&e.map(|x| x as R));
                    let _ = Rotation2::from_matrix(m);
                    let _ = Rotation2::from_matrix_with_tolerance(m, t as R);
                    let _ = Rotation2::from_matrix_orthonormalize(m);
                }
            }

            #[test]
            fn matrix_round_trip_worst_case() {
                let mut rng = Rng(6);
                let mut worst: f64 = 0.0;
                for a in angles(&mut rng) {
                    let r = Rotation2::from_angle(a);
                    let back = Rotation2::from_matrix(r.to_matrix()).unwrap();
                    worst = worst.max(angle_diff(f64::from(back.angle()), f64::from(r.angle())).abs());
                }
                eprintln!("measured {PREC}: angle → matrix → rotation error {worst:e}");
                assert!(worst <= MATRIX_ROUND_TRIP, "{worst:e}");
            }

            #[test]
            fn from_matrix_errors() {
                assert_eq!(Rotation2::from_matrix(M2::IDENTITY), Ok(Rotation2::IDENTITY));
                for i in 0..4 {
                    let mut e = M2::IDENTITY.to_cols_array();
                    e[i] = R::NAN;
                    assert_eq!(Rotation2::from_matrix(M2::from_cols_array(&e)), Err(Error::NonFinite));
                    assert_eq!(Rotation2::from_matrix_orthonormalize(M2::from_cols_array(&e)), Err(Error::NonFinite));
                }
                let k: R = 1.001;
                let want = f64::from(k) * f64::from(k) - 1.0;
                let m = M2::from_diagonal(V2::new(1.0, k));
                assert_eq!(Rotation2::from_matrix(m), Err(Error::NotOrthonormal { deviation: want }));
                let shear = M2::from_cols(V2::X, V2::new(0.25, 1.0));
                assert_eq!(Rotation2::from_matrix(shear), Err(Error::NotOrthonormal { deviation: 0.25 }));
                let mirror = M2::from_diagonal(V2::new(1.0, -1.0));
                assert_eq!(Rotation2::from_matrix(mirror), Err(Error::Reflection));
                assert_eq!(Rotation2::from_rows([[0.0, 1.0], [1.0, 0.0]]), Err(Error::Reflection));
                assert_eq!(Rotation2::from_matrix(M2::from_diagonal(V2::new(1.0, -1.5))), Err(Error::NotOrthonormal { deviation: 1.25 }));
                let what = "tolerance must be >= 0 (and not NaN)";
                assert_eq!(Rotation2::from_matrix_with_tolerance(M2::IDENTITY, R::NAN), Err(Error::OutOfRange { what }));
                assert_eq!(Rotation2::from_matrix_with_tolerance(M2::IDENTITY, -1.0), Err(Error::OutOfRange { what }));
                assert_eq!(Rotation2::from_matrix_with_tolerance(m, (want * 1.000001) as R).map(|r| r.angle()), Ok(0.0));
                assert_eq!(Rotation2::from_matrix_with_tolerance(M2::ZERO, R::INFINITY), Err(Error::Singular));
                let big = M2::from_cols(V2::new(R::MAX, -R::MAX), V2::new(R::MAX, R::MAX));
                match Rotation2::from_matrix(big) {
                    Err(Error::NotOrthonormal { deviation }) => assert!(deviation > 1e30 && !deviation.is_nan()),
                    other => panic!("{other:?}"),
                }
                // A rotation typed with 7 digits is accepted (and normalised).
                let c = 0.8660254 as R;
                let r = Rotation2::from_rows([[c, -0.5], [0.5, c]]).unwrap();
                assert!(angle_diff(f64::from(r.angle()), std::f64::consts::FRAC_PI_6).abs() <= 1e-7_f64.max(f64::from(R::EPSILON)));
            }

            #[test]
            fn orthonormalize_gives_the_nearest_rotation() {
                let mut rng = Rng(7);
                let frob = |m: M2, r: Rotation2| -> f64 {
                    (m - r.to_matrix()).to_cols_array().iter().map(|x| f64::from(*x) * f64::from(*x)).sum::<f64>().sqrt()
                };
                let mut worst: f64 = 0.0;
                for i in 0..2000 {
                    let t = (PI as f64 * rng.sym()) as R;
                    let r = Rotation2::from_angle(t);
                    // m = R·S with S symmetric positive definite: the polar factor is R.
                    let (a, b, c) = (1.0 + 0.9 * rng.sym(), 0.5 * rng.sym(), 1.0 + 0.9 * rng.sym());
                    if a * c - b * b <= 0.05 {
                        continue;
                    }
                    let s = M2::from_cols(V2::new(a as R, b as R), V2::new(b as R, c as R));
                    let m = r.to_matrix() * s * [1.0 as R, 1e20 as R, 1e-20 as R][i % 3];
                    let got = Rotation2::from_matrix_orthonormalize(m).unwrap();
                    worst = worst.max(angle_diff(f64::from(got.angle()), f64::from(t)).abs());
                    // Brute force (at scale 1, where distances resolve): nothing nearby is nearer.
                    if i % 3 == 0 {
                        let d0 = frob(m, got);
                        for step in [1e-2, 1e-3, -1e-3, -1e-2] {
                            assert!(frob(m, got * Rotation2::from_angle(step as R)) > d0);
                        }
                    }
                }
                eprintln!("measured {PREC}: orthonormalize(R·S) angle error {worst:e}");
                assert!(worst <= ORTHONORMALIZE, "{worst:e}");
                assert_eq!(Rotation2::from_matrix_orthonormalize(M2::ZERO), Err(Error::Singular));
                assert_eq!(Rotation2::from_matrix_orthonormalize(M2::from_diagonal(V2::new(1.0, 0.0))), Err(Error::Singular));
                assert_eq!(Rotation2::from_matrix_orthonormalize(M2::from_diagonal(V2::new(2.0, -1.0))), Err(Error::Reflection));
                let tiny = R::MIN_POSITIVE * R::EPSILON;
                let r = Rotation2::from_matrix_orthonormalize(M2::from_cols(V2::new(tiny, tiny), V2::new(-tiny, tiny))).unwrap();
                assert!(angle_diff(f64::from(r.angle()), std::f64::consts::FRAC_PI_4).abs() <= f64::from(R::EPSILON));
            }
        }
    };
}

rot2_tests!(single, f32, f32, Vec2, Mat2, bounds {
    ANGLE_ROUND_TRIP = 2.5e-7,
    COMPOSE_ANGLE = 3.5e-7,
    COMPOSE_MATRIX = 1.2e-7,
    UNIT = 2.6e-7,
    DIRECTION = 7e-8,
    MATRIX_ROUND_TRIP = 2.5e-7,
    ORTHONORMALIZE = 2.5e-7,
});

rot2_tests!(double, f64, f64, DVec2, DMat2, bounds {
    ANGLE_ROUND_TRIP = 4.5e-16,
    COMPOSE_ANGLE = 1e-15,
    COMPOSE_MATRIX = 2.3e-16,
    UNIT = 5.5e-16,
    DIRECTION = 4.5e-16,
    MATRIX_ROUND_TRIP = 4.5e-16,
    ORTHONORMALIZE = 4.5e-16,
});

/// f32 against the f64 path on the same (exactly representable) input.
mod f32_vs_f64 {
    use super::{angle_diff, Rng};

    #[test]
    fn f32_angle_and_rotation_against_f64() {
        let mut rng = Rng(0xf32);
        let (mut wa, mut wv): (f64, f64) = (0.0, 0.0);
        for _ in 0..50_000 {
            let t = (std::f64::consts::PI * rng.sym()) as f32;
            let r32 = rot_core::Rotation2::from_angle(t);
            let r64 = rot_core::f64::Rotation2::from_angle(f64::from(t));
            wa = wa.max(angle_diff(f64::from(r32.angle()), r64.angle()).abs());
            let v = rot_core::glam::Vec2::new(rng.sym() as f32, rng.sym() as f32);
            let d = (r32 * v).as_dvec2() - r64 * v.as_dvec2();
            wv = wv.max(d.abs().max_element());
        }
        eprintln!("measured f32 vs f64: Rotation2 angle {wa:e}, rotated vector {wv:e}");
        assert!(wa <= 2.5e-7, "{wa:e}");
        assert!(wv <= 1.8e-7, "{wv:e}");
    }
}
