//! Axis-angle, rotation vectors, ln/exp/powf and the general quaternion exp/ln, in both
//! precisions from one source (`precision_tests!`), plus the f32 path measured against the f64
//! path on the same (exactly representable) inputs (`mod f32_against_f64`).
//!
//! Every accuracy test prints its measured worst case:
//! `cargo test -p rot-core --test axis_angle -- --nocapture --test-threads=1 2>&1 | grep worst`

/// Measured worst cases (std and libm back ends), asserted with a small margin. Units: `*_ulp` in multiples of the
/// precision's epsilon, `*_rad` in radians.
pub struct Bounds {
    /// Angle between `from_rotvec(v)` and `from_axis_angle(v̂, |v|)`, in ε.
    rotvec_vs_axis_angle_ulp: f64,
    /// Relative error of `to_axis_angle` / `to_rotvec` angle on rotations built with
    /// `from_rotation_x/y/z` (tiny angles and the whole range), in ε.
    angle_rel_ulp: f64,
    /// Absolute angle error of `to_axis_angle` near 180°, in ε.
    angle_near_pi_ulp: f64,
    /// Round trips rotation → representation → rotation, angle in ε.
    round_trip_ulp: f64,
    /// Relative error of `quat_exp(quat_ln(q))` and `quat_ln(quat_exp(q))`, in ε.
    quat_exp_ln_ulp: f64,
    /// `powf` against the composition it must equal, angle in ε.
    powf_ulp: f64,
}

/// Deterministic xorshift64* stream for the sweeps of every module below.
struct Xorshift(u64);
impl Xorshift {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in [-1, 1).
    fn sym(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

macro_rules! precision_tests {
    ($m:ident, $R:ident, $V3:ident, $Q:ident, $b:expr, tiny_exp10 = $tiny:expr, huge = $huge:expr) => {
        mod $m {
            use proptest::prelude::*;
            use rot_core::glam::{$Q as Q, $V3 as V3};
            use rot_core::$R::{quat_exp, quat_ln, Rotation};
            use rot_core::Error;

            type R = $R;
            const B: super::Bounds = $b;
            const EPS: R = R::EPSILON;
            const PI: R = core::$R::consts::PI;
            /// The smallest power of ten whose square still is a normal number... and below.
            const TINY_EXP10: i32 = $tiny;
            /// A magnitude whose square overflows.
            const HUGE: R = $huge;

            fn report(name: &str, worst: R, unit: &str) {
                eprintln!("[{}] {name}: worst = {:.3e} {unit}", stringify!($m), worst);
            }

            use super::Xorshift as Rng;

            /// The sweeps' inputs in this precision.
            trait Sweep {
                /// Uniform in [-1, 1).
                fn uniform(&mut self) -> R;
                /// A random unit vector.
                fn unit_vector(&mut self) -> V3;
                /// A random rotation.
                fn rotation(&mut self) -> Rotation;
            }
            impl Sweep for Rng {
                fn uniform(&mut self) -> R {
                    self.sym() as R
                }
                fn unit_vector(&mut self) -> V3 {
                    loop {
                        let v = V3::new(self.uniform(), self.uniform(), self.uniform());
                        let l = v.length();
                        if l > 0.1 && l < 1.0 {
                            return v / l;
                        }
                    }
                }
                fn rotation(&mut self) -> Rotation {
                    loop {
                        let q = Q::from_xyzw(
                            self.uniform(),
                            self.uniform(),
                            self.uniform(),
                            self.uniform(),
                        );
                        if let Ok(r) = Rotation::from_quat(q) {
                            return r;
                        }
                    }
                }
            }

            /// Offsets 1e-9 .. 1e-3 (and below, to 1e-15, where the precision allows).
            fn small_offsets() -> impl Iterator<Item = R> {
                (6..=30)
                    .map(|k| (10.0 as R).powf(-(k as R) / 2.0))
                    .filter(|&d| d > 4.0 * EPS)
            }

            /// `|a − b| / |b|`, measured on both scaled by `b`'s largest component (no underflow).
            fn rel3(a: V3, b: V3) -> R {
                let m = b.abs().max_element();
                (a / m - b / m).length() / (b / m).length()
            }

            fn unit_error(r: Rotation) -> R {
                (r.to_quat().length() - 1.0).abs()
            }

            #[test]
            fn right_hand_rule_quarter_turn_about_z_takes_x_to_y() {
                let r = Rotation::from_axis_angle(V3::new(0.0, 0.0, 3.0), PI / 2.0).unwrap();
                assert!((r * V3::X - V3::Y).length() <= 2.0 * EPS);
                let ry = Rotation::from_axis_angle(V3::Y, PI / 2.0).unwrap();
                assert!(
                    (ry * V3::Z - V3::X).length() <= 2.0 * EPS,
                    "R_y(90°) takes +z to +x"
                );
                let rv = Rotation::from_rotvec(V3::new(PI / 2.0, 0.0, 0.0)).unwrap();
                assert!((rv * V3::Y - V3::Z).length() <= 2.0 * EPS);
            }

            #[test]
            fn from_axis_angle_refuses_zero_axis_and_non_finite_input() {
                assert_eq!(
                    Rotation::from_axis_angle(V3::ZERO, 1.0),
                    Err(Error::ZeroNorm)
                );
                assert_eq!(
                    Rotation::from_axis_angle(-V3::ZERO, 0.0),
                    Err(Error::ZeroNorm)
                );
                for bad in [R::NAN, R::INFINITY, R::NEG_INFINITY] {
                    assert_eq!(Rotation::from_axis_angle(V3::X, bad), Err(Error::NonFinite));
                    assert_eq!(
                        Rotation::from_axis_angle(V3::ZERO, bad),
                        Err(Error::NonFinite)
                    );
                    let axis = V3::new(1.0, bad, 0.0);
                    assert_eq!(Rotation::from_axis_angle(axis, 1.0), Err(Error::NonFinite));
                }
            }

            #[test]
            fn from_axis_angle_normalises_huge_and_subnormal_axes() {
                let want = Rotation::from_axis_angle(V3::new(1.0, -2.0, 2.0) / 3.0, 0.7).unwrap();
                for scale in [
                    R::MAX / 2.0,
                    HUGE,
                    1.0,
                    R::MIN_POSITIVE,
                    R::MIN_POSITIVE * EPS * 8.0,
                ] {
                    let axis = V3::new(scale / 2.0, -scale, scale);
                    let r = Rotation::from_axis_angle(axis, 0.7).unwrap();
                    assert!(r.angle_to(want) <= 4.0 * EPS, "scale {scale:e}: {r:?}");
                    assert!(unit_error(r) <= 2.0 * EPS);
                }
            }

            #[test]
            fn from_axis_angle_accepts_any_finite_angle() {
                let a = Rotation::from_axis_angle(V3::Z, 2.0 * PI + 0.5).unwrap();
                assert!(a.angle_to(Rotation::from_rotation_z(0.5)) <= 8.0 * EPS);
                let b = Rotation::from_axis_angle(V3::Z, -0.5).unwrap();
                assert!(b.angle_to(Rotation::from_rotation_z(-0.5)) <= 2.0 * EPS);
                let c = Rotation::from_axis_angle(V3::Z, R::MAX).unwrap();
                assert!(unit_error(c) <= 2.0 * EPS);
            }

            #[test]
            fn identity_axis_angle_is_x_and_zero() {
                assert_eq!(Rotation::IDENTITY.to_axis_angle(), (V3::X, 0.0));
                assert_eq!((-Rotation::IDENTITY).to_axis_angle(), (V3::X, 0.0));
                assert_eq!(Rotation::IDENTITY.to_rotvec(), V3::ZERO);
                assert_eq!((-Rotation::IDENTITY).to_rotvec(), V3::ZERO);
                assert_eq!(Rotation::IDENTITY.ln(), V3::ZERO);
            }

            #[test]
            fn q_and_minus_q_give_the_same_axis_angle_and_rotvec_even_at_180() {
                let mut rng = Rng(11);
                let mut rs: Vec<Rotation> = (0..200).map(|_| rng.rotation()).collect();
                for (x, y, z) in [(0.0, 1.0, 0.0), (0.6, -0.8, 0.0), (0.0, 0.0, -1.0)] {
                    rs.push(Rotation::from_xyzw(x, y, z, 0.0).unwrap());
                }
                for r in rs {
                    assert_eq!(r.to_axis_angle(), (-r).to_axis_angle());
                    assert_eq!(r.to_rotvec(), (-r).to_rotvec());
                    assert_eq!(r.ln(), (-r).ln());
                }
            }

            #[test]
            fn half_turn_axis_angle_is_exactly_pi_about_the_canonical_axis() {
                let r = Rotation::from_xyzw(0.0, -0.6, 0.8, 0.0).unwrap();
                let (axis, angle) = r.to_axis_angle();
                assert_eq!(angle, PI);
                assert!((axis - V3::new(0.0, 0.6, -0.8)).length() <= 2.0 * EPS);
                let v = r.to_rotvec();
                assert!((v - V3::new(0.0, 0.6, -0.8) * PI).length() <= 4.0 * EPS);
            }

            #[test]
            fn to_axis_angle_is_accurate_near_0_and_180_degrees() {
                let mut worst_rel: R = 0.0;
                let mut worst_pi: R = 0.0;
                let mut rng = Rng(3);
                let mut deltas: Vec<R> = small_offsets().collect();
                deltas.extend((TINY_EXP10..-1).step_by(7).map(|e| (10.0 as R).powi(e)));
                for d in deltas {
                    for i in 0..3 {
                        let r = match i {
                            0 => Rotation::from_rotation_x(d),
                            1 => Rotation::from_rotation_y(-d),
                            _ => Rotation::from_rotation_z(d),
                        };
                        let (axis, angle) = r.to_axis_angle();
                        worst_rel = worst_rel.max((angle - d).abs() / d);
                        assert_eq!(axis[i].abs(), 1.0, "axis {axis} for {d:e}");
                        let v = r.to_rotvec();
                        worst_rel = worst_rel.max((v[i].abs() - d).abs() / d);
                    }
                    // Near 180°: quaternion (n, sin(d/2)) built directly, angle π − d.
                    if d < 0.1 {
                        let n = rng.unit_vector();
                        let (s, c) = (d / 2.0).sin_cos();
                        let r = Rotation::from_quat(Q::from_xyzw(c * n.x, c * n.y, c * n.z, s))
                            .unwrap();
                        let (axis, angle) = r.to_axis_angle();
                        worst_pi = worst_pi.max((angle - (PI - d)).abs());
                        assert!((axis - n).length() <= 4.0 * EPS);
                    }
                }
                report(
                    "to_axis_angle relative angle error near 0",
                    worst_rel / EPS,
                    "eps",
                );
                report(
                    "to_axis_angle absolute angle error near 180",
                    worst_pi / EPS,
                    "eps",
                );
                assert!(worst_rel <= B.angle_rel_ulp as R * EPS);
                assert!(worst_pi <= B.angle_near_pi_ulp as R * EPS);
            }

            #[test]
            fn rotvec_angle_is_accurate_across_the_series_cutoff() {
                // A dense sweep 1e-5 .. 2 rad crosses the series/closed-form switch.
                let mut worst: R = 0.0;
                let mut worst_q: R = 0.0;
                let n = 20_000;
                for k in 0..=n {
                    let theta = (10.0 as R).powf(-5.0 + 5.3 * k as R / n as R);
                    let r = Rotation::from_rotation_y(theta);
                    let v = r.to_rotvec();
                    worst = worst
                        .max((v.y - theta).abs() / theta)
                        .max(v.x.abs())
                        .max(v.z.abs());
                    let q = Rotation::from_rotvec(V3::new(0.0, theta, 0.0))
                        .unwrap()
                        .to_quat();
                    let (s, c) = (0.5 * theta).sin_cos();
                    worst_q = worst_q.max((q.y - s).abs() / s).max((q.w - c).abs());
                }
                report(
                    "to_rotvec relative error, sweep over cutoff",
                    worst / EPS,
                    "eps",
                );
                report(
                    "from_rotvec relative error, sweep over cutoff",
                    worst_q / EPS,
                    "eps",
                );
                assert!(worst <= B.angle_rel_ulp as R * EPS);
                assert!(worst_q <= B.angle_rel_ulp as R * EPS);
            }

            #[test]
            fn from_rotvec_of_zero_is_the_identity_exactly() {
                assert_eq!(Rotation::from_rotvec(V3::ZERO), Ok(Rotation::IDENTITY));
                assert_eq!(Rotation::from_rotvec(-V3::ZERO).unwrap().to_quat().w, 1.0);
                assert_eq!(Rotation::exp(V3::ZERO), Ok(Rotation::IDENTITY));
            }

            #[test]
            fn from_rotvec_and_exp_refuse_non_finite_input() {
                for bad in [R::NAN, R::INFINITY, R::NEG_INFINITY] {
                    let v = V3::new(0.0, bad, 1.0);
                    assert_eq!(Rotation::from_rotvec(v), Err(Error::NonFinite));
                    assert_eq!(Rotation::from_rotvec_degrees(v), Err(Error::NonFinite));
                    assert_eq!(Rotation::exp(v), Err(Error::NonFinite));
                }
            }

            #[test]
            fn from_rotvec_of_a_tiny_vector_is_half_the_vector_plus_one() {
                // |v|² underflows here, yet q = (v/2, 1) to the last bit.
                for e in (TINY_EXP10 - 8)..=(TINY_EXP10 + 12) {
                    let s = (10.0 as R).powi(e);
                    let v = V3::new(3.0 * s, -s, 2.0 * s);
                    let q = Rotation::from_rotvec(v).unwrap().to_quat();
                    assert_eq!(q.w, 1.0);
                    assert!(rel3(q.xyz(), 0.5 * v) <= EPS, "{e}: {q:?}");
                    let back = Rotation::from_quat_unchecked(q).to_rotvec();
                    assert!(rel3(back, v) <= EPS, "{e}: {back:?}");
                }
                let sub = V3::new(R::MIN_POSITIVE * EPS * 4.0, 0.0, 0.0);
                assert_eq!(Rotation::from_rotvec(sub).unwrap().to_quat().x, sub.x / 2.0);
            }

            #[test]
            fn from_rotvec_matches_from_axis_angle() {
                let mut rng = Rng(5);
                let mut worst: R = 0.0;
                for i in 0..30_000 {
                    let n = rng.unit_vector();
                    // Also at the switches of the polynomials (half angles π/4 and 1.5708).
                    #[allow(clippy::approx_constant)]
                    const WIDE: R = 1.5708;
                    let theta = match i % 6 {
                        0 => 20.0 * rng.uniform().abs(),
                        1 => PI - (10.0 as R).powf(-7.0 * rng.uniform().abs()),
                        2 => (10.0 as R).powf(-6.0 * rng.uniform().abs()),
                        3 => PI / 2.0 * (1.0 + rng.uniform() * 1e-5),
                        4 => 2.0 * WIDE * (1.0 + rng.uniform() * 1e-5),
                        _ => PI + rng.uniform() * 1e-3,
                    };
                    let v = n * theta;
                    let (nn, l) = (v.normalize(), v.length());
                    let want = Rotation::from_axis_angle(nn, l).unwrap();
                    let got = Rotation::from_rotvec(v).unwrap();
                    worst = worst.max(got.angle_to(want));
                    assert!(unit_error(got) <= 2.0 * EPS);
                }
                report("from_rotvec vs from_axis_angle", worst / EPS, "eps rad");
                assert!(worst <= B.rotvec_vs_axis_angle_ulp as R * EPS);
            }

            #[test]
            fn huge_rotation_vectors_give_unit_quaternions_about_their_axis() {
                for v in [
                    V3::new(R::MAX, R::MAX, -R::MAX),
                    V3::new(HUGE, 0.0, 0.0),
                    V3::new(0.0, -HUGE, HUGE / 3.0),
                ] {
                    for r in [Rotation::from_rotvec(v).unwrap(), Rotation::exp(v).unwrap()] {
                        assert!(
                            r.to_quat().is_finite() && unit_error(r) <= 4.0 * EPS,
                            "{r:?}"
                        );
                        let n = v.normalize_or_zero();
                        let n = if n == V3::ZERO {
                            (v / R::MAX).normalize()
                        } else {
                            n
                        };
                        assert!((r * n - n).length() <= 8.0 * EPS, "axis is kept: {r:?}");
                    }
                }
            }

            #[test]
            fn rotvec_longer_than_pi_comes_back_the_short_way() {
                let r = Rotation::from_rotvec(V3::new(PI + 0.5, 0.0, 0.0)).unwrap();
                let v = r.to_rotvec();
                assert!(
                    (v - V3::new(-(PI - 0.5), 0.0, 0.0)).length() <= 8.0 * EPS,
                    "{v}"
                );
                let r = Rotation::from_rotvec(V3::new(0.0, 0.0, -4.0 * PI - 1.0)).unwrap();
                assert!((r.to_rotvec() - V3::new(0.0, 0.0, -1.0)).length() <= 32.0 * EPS);
            }

            #[test]
            fn rotvec_degrees_agree_with_radians() {
                let r = Rotation::from_rotvec_degrees(V3::new(0.0, 90.0, 0.0)).unwrap();
                assert!(r.angle_to(Rotation::from_rotation_y(PI / 2.0)) <= 2.0 * EPS);
                let d = Rotation::from_rotation_z(-PI / 3.0).to_rotvec_degrees();
                assert!((d - V3::new(0.0, 0.0, -60.0)).length() <= 64.0 * EPS);
                let d = Rotation::from_xyzw(1.0, 0.0, 0.0, 0.0)
                    .unwrap()
                    .to_rotvec_degrees();
                assert_eq!(d, V3::new(180.0, 0.0, 0.0), "a half turn is exactly 180°");
                let d = Rotation::from_rotation_y(PI / 2.0).to_rotvec_degrees();
                assert!((d - V3::new(0.0, 90.0, 0.0)).length() <= 90.0 * EPS, "{d}");
            }

            #[test]
            fn rotvec_length_is_at_most_pi_to_one_rounding() {
                let mut rng = Rng(7);
                let mut worst: R = 0.0;
                for i in 0..20_000 {
                    let n = rng.unit_vector();
                    let w = match i % 3 {
                        0 => 0.0,
                        1 => (10.0 as R).powf(-9.0 * rng.uniform().abs()) * rng.uniform(),
                        _ => rng.uniform(),
                    };
                    let r = Rotation::from_quat(Q::from_xyzw(n.x, n.y, n.z, w)).unwrap();
                    let l = r.to_rotvec().length();
                    worst = worst.max(l - PI);
                    let (_, angle) = r.to_axis_angle();
                    assert!((0.0..=PI).contains(&angle), "{angle}");
                }
                report("to_rotvec |v| - pi", worst / (2.0 * EPS), "ulp(pi)");
                assert!(worst <= 2.0 * (2.0 * EPS), "at most 2 ulp of π above π");
            }

            #[test]
            fn round_trips_through_axis_angle_rotvec_and_ln_keep_the_rotation() {
                let mut rng = Rng(13);
                let (mut w_aa, mut w_rv, mut w_ln) = (0.0 as R, 0.0 as R, 0.0 as R);
                let mut rs: Vec<Rotation> = (0..10_000).map(|_| rng.rotation()).collect();
                for d in small_offsets() {
                    let n = rng.unit_vector();
                    rs.push(Rotation::from_axis_angle(n, d).unwrap());
                    rs.push(Rotation::from_axis_angle(n, PI - d).unwrap());
                    rs.push(Rotation::from_axis_angle(n, PI + d).unwrap());
                    rs.push(-Rotation::from_axis_angle(n, d).unwrap());
                }
                for r in rs {
                    let (axis, angle) = r.to_axis_angle();
                    w_aa = w_aa.max(Rotation::from_axis_angle(axis, angle).unwrap().angle_to(r));
                    w_rv = w_rv.max(Rotation::from_rotvec(r.to_rotvec()).unwrap().angle_to(r));
                    let back = Rotation::exp(r.ln()).unwrap();
                    w_ln = w_ln.max(back.angle_to(r));
                    assert!(back.to_quat().w >= 0.0, "exp(ln r) is the canonical r");
                }
                report("axis-angle round trip", w_aa / EPS, "eps rad");
                report("rotvec round trip", w_rv / EPS, "eps rad");
                report("exp(ln) round trip", w_ln / EPS, "eps rad");
                for w in [w_aa, w_rv, w_ln] {
                    assert!(w <= B.round_trip_ulp as R * EPS);
                }
            }

            proptest! {
                #[test]
                fn ln_is_half_the_rotation_vector(x in -1.0 as R..1.0, y in -1.0 as R..1.0,
                                                  z in -1.0 as R..1.0, w in -1.0 as R..1.0) {
                    let r = Rotation::from_xyzw(x, y, z, w);
                    prop_assume!(r.is_ok());
                    let r = r.unwrap();
                    prop_assert_eq!(2.0 * r.ln(), r.to_rotvec());
                    prop_assert!(r.ln().length() <= PI / 2.0 * (1.0 + 2.0 * EPS));
                }

                #[test]
                fn exp_of_v_turns_by_twice_its_length_about_v(
                    x in -3.0 as R..3.0, y in -3.0 as R..3.0, z in -3.0 as R..3.0) {
                    let v = V3::new(x, y, z);
                    prop_assume!(v.length() > 1e-3);
                    let r = Rotation::exp(v).unwrap();
                    let want = Rotation::from_axis_angle(v, 2.0 * v.length()).unwrap();
                    prop_assert!(r.angle_to(want) <= 16.0 * EPS);
                    prop_assert!((r * v - v).length() <= 16.0 * EPS * v.length());
                }

                #[test]
                fn powf_keeps_the_axis_and_scales_the_angle(
                    x in -1.0 as R..1.0, y in -1.0 as R..1.0, z in -1.0 as R..1.0,
                    angle in 0.0 as R..3.1, t in 0.0 as R..1.0) {
                    let axis = V3::new(x, y, z);
                    prop_assume!(axis.length() > 0.1);
                    let r = Rotation::from_axis_angle(axis, angle).unwrap();
                    let p = r.powf(t).unwrap();
                    let want = Rotation::from_axis_angle(axis, t * angle).unwrap();
                    prop_assert!(p.angle_to(want) <= 16.0 * EPS, "{:e}", p.angle_to(want));
                }
            }

            #[test]
            fn powf_zero_is_the_identity_and_one_is_self_exactly() {
                let mut rng = Rng(17);
                for _ in 0..100 {
                    let r = rng.rotation();
                    assert_eq!(r.powf(0.0), Ok(Rotation::IDENTITY));
                    assert_eq!(r.powf(-0.0), Ok(Rotation::IDENTITY));
                    assert_eq!(r.powf(1.0), Ok(r));
                }
            }

            #[test]
            fn powf_refuses_non_finite_exponents() {
                let r = Rotation::from_rotation_x(0.3);
                for bad in [R::NAN, R::INFINITY, R::NEG_INFINITY] {
                    assert_eq!(r.powf(bad), Err(Error::NonFinite));
                }
            }

            #[test]
            fn powf_agrees_with_products_and_inverse() {
                let mut rng = Rng(19);
                let mut worst: R = 0.0;
                let mut rs: Vec<Rotation> = (0..5_000).map(|_| rng.rotation()).collect();
                for d in small_offsets() {
                    let n = rng.unit_vector();
                    rs.push(Rotation::from_axis_angle(n, d).unwrap());
                    rs.push(Rotation::from_axis_angle(n, PI - d).unwrap());
                }
                for r in rs {
                    worst = worst.max(r.powf(2.0).unwrap().angle_to(r * r));
                    worst = worst.max(r.powf(-1.0).unwrap().angle_to(r.inverse()));
                    worst = worst.max(r.powf(3.0).unwrap().angle_to(r * r * r));
                    let h = r.powf(0.5).unwrap();
                    worst = worst.max((h * h).angle_to(r));
                    assert!(
                        h.angle() <= PI / 2.0 + EPS,
                        "square root takes the short way"
                    );
                }
                report("powf vs products", worst / EPS, "eps rad");
                assert!(worst <= B.powf_ulp as R * EPS);
            }

            #[test]
            fn powf_takes_the_short_way_for_either_sign() {
                let r = Rotation::from_axis_angle(V3::Z, 1.5 * PI).unwrap(); // w < 0
                assert!(r.to_quat().w < 0.0);
                let h = r.powf(0.5).unwrap();
                // 270° about +z is −90° about z: the half is −45°.
                assert!(h.angle_to(Rotation::from_rotation_z(-PI / 4.0)) <= 8.0 * EPS);
                assert!((-r).powf(0.5).unwrap().angle_to(h) <= 2.0 * EPS);
            }

            #[test]
            fn powf_keeps_relative_accuracy_for_tiny_angles() {
                let mut worst: R = 0.0;
                for e in TINY_EXP10..=-3 {
                    let a = (10.0 as R).powi(e);
                    let p = Rotation::from_rotation_x(a).powf(0.25).unwrap();
                    worst = worst.max((p.to_rotvec().x - 0.25 * a).abs() / (0.25 * a));
                }
                report("powf relative angle error, tiny angles", worst / EPS, "eps");
                assert!(worst <= B.angle_rel_ulp as R * EPS);
            }

            #[test]
            fn powf_with_huge_exponent_is_a_finite_unit_rotation_about_the_axis() {
                let r = Rotation::from_rotation_y(0.5);
                for t in [R::MAX, -R::MAX, HUGE] {
                    let p = r.powf(t).unwrap();
                    assert!(
                        p.to_quat().is_finite() && unit_error(p) <= 4.0 * EPS,
                        "{p:?}"
                    );
                    assert!((p * V3::Y - V3::Y).length() <= 4.0 * EPS);
                }
            }

            #[test]
            fn quat_exp_and_quat_ln_invert_each_other_on_general_quaternions() {
                let mut rng = Rng(23);
                let (mut w1, mut w2) = (0.0 as R, 0.0 as R);
                for i in 0..20_000 {
                    let scale = (10.0 as R).powf(rng.uniform() * (-TINY_EXP10 as R) / 2.0);
                    let mut q =
                        Q::from_xyzw(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
                    match i % 5 {
                        0 => q.w = 0.0,
                        1 => (q.x, q.y, q.z) = (q.x * 1e-5, 0.0, q.z * 1e-4),
                        2 => q.w = -q.w.abs(),
                        _ => {}
                    }
                    let q = q * scale;
                    if q.length() == 0.0 {
                        continue;
                    }
                    // e^(ln|q|) amplifies the rounding of ln|q| by |ln|q||: divide it out.
                    let back = quat_exp(quat_ln(q));
                    let cond = 1.0 + q.length().ln().abs();
                    w1 = w1.max((back - q).length() / q.length() / cond);
                    // ln(exp(p)) = p for |vector part| < π (the principal logarithm).
                    let p = Q::from_xyzw(
                        3.0 * rng.uniform(),
                        rng.uniform(),
                        rng.uniform(),
                        20.0 * rng.uniform(),
                    );
                    if p.xyz().length() < PI - 1e-3 {
                        let back = quat_ln(quat_exp(p));
                        w2 = w2.max((back - p).length() / p.length());
                    }
                }
                report(
                    "quat_exp(quat_ln(q)) relative / (1 + |ln|q||)",
                    w1 / EPS,
                    "eps",
                );
                report("quat_ln(quat_exp(p)) relative", w2 / EPS, "eps");
                assert!(w1 <= B.quat_exp_ln_ulp as R * EPS);
                assert!(w2 <= B.quat_exp_ln_ulp as R * EPS);
            }

            #[test]
            fn quat_ln_special_values_have_no_nan() {
                let l = quat_ln(Q::from_xyzw(0.0, 0.0, 0.0, 0.0));
                assert_eq!((l.x, l.y, l.z, l.w), (0.0, 0.0, 0.0, R::NEG_INFINITY));
                let l = quat_ln(Q::from_xyzw(0.0, 0.0, 0.0, -0.0));
                assert_eq!(l.w, R::NEG_INFINITY);
                let l = quat_ln(Q::from_xyzw(0.0, 0.0, 0.0, 2.0));
                assert_eq!((l.x, l.y, l.z), (0.0, 0.0, 0.0));
                assert!((l.w - (2.0 as R).ln()).abs() <= EPS);
                let l = quat_ln(Q::from_xyzw(0.0, -0.0, 0.0, -3.0));
                assert_eq!(
                    (l.x, l.y, l.z),
                    (PI, 0.0, 0.0),
                    "ln of a negative real is π·x"
                );
                assert!((l.w - (3.0 as R).ln()).abs() <= 2.0 * EPS);
                assert!((quat_exp(l) - Q::from_xyzw(0.0, 0.0, 0.0, -3.0)).length() <= 8.0 * EPS);
                for bad in [R::NAN, R::INFINITY] {
                    assert!(quat_ln(Q::from_xyzw(bad, 0.0, 0.0, 1.0)).is_nan());
                }
            }

            #[test]
            fn quat_ln_of_a_unit_quaternion_is_rotation_ln() {
                let mut rng = Rng(29);
                for _ in 0..1000 {
                    let r = rng.rotation().canonical();
                    let l = quat_ln(r.to_quat());
                    assert!(l.w.abs() <= EPS);
                    assert!((l.xyz() - r.ln()).length() <= 4.0 * EPS);
                }
            }

            #[test]
            fn quat_ln_handles_huge_and_tiny_norms() {
                let base = Q::from_xyzw(0.3, -0.4, 1e-3, 0.5);
                let lb = quat_ln(base);
                for e in [
                    TINY_EXP10 * 2 + 10,
                    TINY_EXP10,
                    -TINY_EXP10,
                    -TINY_EXP10 * 2 - 10,
                ] {
                    let s = (10.0 as R).powi(e);
                    let l = quat_ln(base * s);
                    assert!((l.xyz() - lb.xyz()).length() <= 4.0 * EPS, "{e}: {l:?}");
                    let want = lb.w + (e as R) * (10.0 as R).ln();
                    assert!((l.w - want).abs() <= 4.0 * EPS * want.abs(), "{e}: {l:?}");
                }
                // A vector part far below the scalar: the angle survives underflow of |v|².
                let t = (10.0 as R).powi(TINY_EXP10 - 5);
                let l = quat_ln(Q::from_xyzw(t, 0.0, 0.0, 1.0));
                assert!((l.x - t).abs() <= 2.0 * EPS * t && l.w == 0.0);
            }

            #[test]
            fn quat_exp_special_values_have_no_nan() {
                assert_eq!(quat_exp(Q::from_xyzw(0.0, 0.0, 0.0, 0.0)), Q::IDENTITY);
                let e = quat_exp(Q::from_xyzw(0.0, 0.0, 0.0, 1.0));
                assert_eq!((e.x, e.y, e.z), (0.0, 0.0, 0.0));
                assert!((e.w - core::$R::consts::E).abs() <= 2.0 * EPS);
                let e = quat_exp(Q::from_xyzw(0.0, 0.0, 0.0, -1e4));
                assert_eq!(e, Q::from_xyzw(0.0, 0.0, 0.0, 0.0));
                // e^w overflows, e^w·sin|v| does not: the finite components stay finite.
                let big_w = R::MAX.ln() + 0.5;
                let e = quat_exp(Q::from_xyzw(1e-5, 0.0, 0.0, big_w));
                assert!(
                    !e.is_nan() && e.w == R::INFINITY && e.y == 0.0 && e.z == 0.0,
                    "{e:?}"
                );
                let sinc = (1e-5 as R).sin() / 1e-5;
                let want_x = (big_w - 5.0 * (10.0 as R).ln()).exp() * sinc;
                assert!(
                    (e.x - want_x).abs() <= 300.0 * EPS * want_x,
                    "{e:?} vs {want_x:e}"
                );
                let e = quat_exp(Q::from_xyzw(0.0, 0.0, 0.0, 1e4));
                assert_eq!(e, Q::from_xyzw(0.0, 0.0, 0.0, R::INFINITY));
                // Huge vector part: unit factor, no NaN.
                let e = quat_exp(Q::from_xyzw(R::MAX, R::MAX, 0.0, 0.0));
                assert!(e.is_finite() && (e.length() - 1.0).abs() <= 4.0 * EPS);
            }
        }
    };
}

precision_tests!(
    f32_tests,
    f32,
    Vec3,
    Quat,
    super::Bounds {
        rotvec_vs_axis_angle_ulp: 4.5,
        angle_rel_ulp: 2.5,
        angle_near_pi_ulp: 2.5,
        round_trip_ulp: 6.0,
        quat_exp_ln_ulp: 4.5,
        powf_ulp: 20.0,
    },
    tiny_exp10 = -19,
    huge = 1e30
);

precision_tests!(
    f64_tests,
    f64,
    DVec3,
    DQuat,
    super::Bounds {
        rotvec_vs_axis_angle_ulp: 4.5,
        angle_rel_ulp: 2.5,
        angle_near_pi_ulp: 2.5,
        round_trip_ulp: 6.0,
        quat_exp_ln_ulp: 3.5, // 2.2 with std, 3.03 with libm
        powf_ulp: 20.0,
    },
    tiny_exp10 = -154,
    huge = 1e200
);

/// The f32 path against the f64 path on the same inputs (f32 values are exact in f64), so the
/// difference is the f32 path's own error. Project targets: ≤ 1e-6 rad, unit to ≤ 3e-7.
mod f32_against_f64 {
    use rot_core::f64 as d;
    use rot_core::glam::{DQuat, DVec3, Quat, Vec3};
    use rot_core::Rotation;

    fn up3(v: Vec3) -> DVec3 {
        v.as_dvec3()
    }
    fn upq(q: Quat) -> DQuat {
        DQuat::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64)
    }
    /// The f32 rotation as an f64 rotation (normalised in f64, so only its direction counts).
    fn up(r: Rotation) -> d::Rotation {
        d::Rotation::from_quat(upq(r.to_quat())).unwrap()
    }
    fn unit_error(r: Rotation) -> f64 {
        (upq(r.to_quat()).length() - 1.0).abs()
    }

    use super::Xorshift as Rng;

    /// The sweeps' inputs in f32.
    trait Sweep {
        /// Uniform in [-1, 1).
        fn uniform(&mut self) -> f32;
        /// A vector of three uniform components.
        fn vec(&mut self) -> Vec3;
        /// An angle of the whole range or an adversarial one.
        fn angle(&mut self, i: usize) -> f32;
    }
    impl Sweep for Rng {
        fn uniform(&mut self) -> f32 {
            self.sym() as f32
        }
        fn vec(&mut self) -> Vec3 {
            Vec3::new(self.uniform(), self.uniform(), self.uniform())
        }
        /// Angles over the whole range plus adversarial ones: tiny (1e-9 .. 1e-3), near π
        /// (below and above), and beyond 2π.
        fn angle(&mut self, i: usize) -> f32 {
            let pi = core::f32::consts::PI;
            let tiny = 10f32.powf(-3.0 - 6.0 * self.uniform().abs());
            match i % 5 {
                0 => tiny,
                1 => pi - tiny.max(3e-7),
                2 => pi + tiny.max(3e-7),
                3 => 2.0 * pi * self.uniform(),
                _ => pi * self.uniform(),
            }
        }
    }

    #[derive(Default)]
    struct Worst {
        rotation: f64,
        unit: f64,
        angle: f64,
        vector: f64,
    }
    impl Worst {
        fn rot(&mut self, got: Rotation, want: d::Rotation) {
            self.rotation = self.rotation.max(up(got).angle_to(want));
            self.unit = self.unit.max(unit_error(got));
        }
        fn report_and_check(&self, name: &str, rotation: f64, angle: f64, vector: f64) {
            eprintln!(
                "[f32 vs f64] {name}: worst rotation {:.3e} rad, |q|-1 {:.3e}, angle {:.3e} rad, vector {:.3e}",
                self.rotation, self.unit, self.angle, self.vector
            );
            assert!(
                self.rotation <= rotation,
                "{name}: rotation {:e}",
                self.rotation
            );
            assert!(self.unit <= 2e-7, "{name}: unit {:e}", self.unit);
            assert!(self.angle <= angle, "{name}: angle {:e}", self.angle);
            assert!(self.vector <= vector, "{name}: vector {:e}", self.vector);
        }
    }

    const N: usize = 20_000;

    #[test]
    fn f32_from_axis_angle_and_from_rotvec_match_f64() {
        let mut rng = Rng(101);
        let (mut aa, mut rv) = (Worst::default(), Worst::default());
        for i in 0..N {
            let axis = rng.vec() * 10f32.powi((i % 7) as i32 * 6 - 18);
            let angle = rng.angle(i);
            if let Ok(r) = Rotation::from_axis_angle(axis, angle) {
                aa.rot(
                    r,
                    d::Rotation::from_axis_angle(up3(axis), angle as f64).unwrap(),
                );
            }
            let v = rng.vec().normalize_or(Vec3::X) * rng.angle(i);
            let r = Rotation::from_rotvec(v).unwrap();
            rv.rot(r, d::Rotation::from_rotvec(up3(v)).unwrap());
        }
        aa.report_and_check("from_axis_angle", 2.5e-7, 0.0, 0.0);
        rv.report_and_check("from_rotvec", 6e-7, 0.0, 0.0);
        // Longer vectors: |v| itself is rounded in f32, so the error grows as ε·|v|.
        let mut long = 0f64;
        for _ in 0..N {
            let v = rng.vec() * 100.0;
            let r = Rotation::from_rotvec(v).unwrap();
            let e = up(r).angle_to(d::Rotation::from_rotvec(up3(v)).unwrap());
            long = long.max(e / (v.length() as f64 * f32::EPSILON as f64));
        }
        eprintln!("[f32 vs f64] from_rotvec, |v| up to 170: worst rotation {long:.3} ε·|v|");
        assert!(long <= 1.0);
    }

    /// `from_rotvec` region by region of the half angle `φ = |v|/2`: tiny (`|v|²` underflowing
    /// too), at the switch from the quarter-turn to the wide polynomials (`π/4`), at `π/2`
    /// and the end of the wide ones (`WIDE_LIMIT`, 1.5708), all of them (canonical vectors,
    /// `|v| ≤ π`), and beyond up to a turn (`|v| ≤ 2π`, the closed form).
    #[test]
    fn f32_from_rotvec_matches_f64_at_the_switches_of_its_polynomials() {
        let mut rng = Rng(109);
        let pi = core::f64::consts::PI;
        // The end of the wide polynomials' interval (`WIDE_LIMIT`), not π/2.
        #[allow(clippy::approx_constant)]
        const WIDE: f64 = 1.5708;
        let mut canonical = Worst::default();
        let mut beyond = Worst::default();
        for i in 0..300_000 {
            let near = |rng: &mut Rng, x: f64| x * (1.0 + 1e-5 * rng.sym());
            let phi = match i % 6 {
                0 => 10f64.powf(-25.0 + 23.0 * rng.sym().abs()),
                1 => near(&mut rng, pi / 4.0),
                2 => near(&mut rng, pi / 2.0),
                // Between π/2 and the end of the wide polynomials, and a hair beyond.
                3 => pi / 2.0 + (WIDE - pi / 2.0) * 1.1 * rng.sym().abs(),
                4 => WIDE * rng.sym().abs(),
                _ => WIDE + (pi - WIDE) * rng.sym().abs(),
            };
            let axis = rng.vec().normalize_or(Vec3::X).as_dvec3() * (2.0 * phi);
            let v = axis.as_vec3();
            let r = Rotation::from_rotvec(v).unwrap();
            let want = d::Rotation::from_rotvec(up3(v)).unwrap();
            if up3(v).length() <= 2.0 * WIDE {
                canonical.rot(r, want);
            } else {
                beyond.rot(r, want);
            }
        }
        canonical.report_and_check("from_rotvec, |v| <= 3.1416", 3.1e-7, 0.0, 0.0);
        // Measured 6.45e-7 (std maths), 7.22e-7 (libm: its own sinf and cosf).
        beyond.report_and_check("from_rotvec, 3.1416 < |v| <= 2 pi", 7.5e-7, 0.0, 0.0);
        assert!(canonical.unit <= 1.9e-7, "{:e}", canonical.unit);
    }

    #[test]
    fn f32_to_axis_angle_and_to_rotvec_match_f64() {
        let mut rng = Rng(103);
        let (mut aa, mut rv) = (Worst::default(), Worst::default());
        for i in 0..N {
            let axis = rng.vec();
            let Ok(r) = Rotation::from_axis_angle(axis, rng.angle(i)) else {
                continue;
            };
            let r64 = up(r);
            let (a32, t32) = r.to_axis_angle();
            let (a64, t64) = r64.to_axis_angle();
            aa.angle = aa.angle.max((t32 as f64 - t64).abs());
            aa.vector = aa.vector.max((up3(a32) - a64).length());
            let v32 = r.to_rotvec();
            let v64 = r64.to_rotvec();
            // At (within rounding of) 180° the two ends ±π·n are the same rotation.
            if t64 < core::f64::consts::PI - 1e-6 {
                rv.vector = rv.vector.max((up3(v32) - v64).length());
            }
            rv.rot(Rotation::from_rotvec(v32).unwrap(), r64);
        }
        aa.report_and_check("to_axis_angle", 0.0, 2.5e-7, 1.5e-7);
        rv.report_and_check("to_rotvec", 6e-7, 0.0, 5e-7);
    }

    #[test]
    fn f32_ln_exp_powf_match_f64() {
        let mut rng = Rng(107);
        let (mut ln, mut exp, mut pow) = (Worst::default(), Worst::default(), Worst::default());
        for i in 0..N {
            let Ok(r) = Rotation::from_axis_angle(rng.vec(), rng.angle(i)) else {
                continue;
            };
            let r64 = up(r);
            ln.vector = ln.vector.max((up3(r.ln()) - r64.ln()).length());
            let v = rng.vec() * 2.0;
            exp.rot(Rotation::exp(v).unwrap(), d::Rotation::exp(up3(v)).unwrap());
            let t = match i % 4 {
                0 => rng.uniform(),
                1 => 4.0 * rng.uniform(),
                2 => 1e-4 * rng.uniform(),
                _ => 1.0 + 1e-4 * rng.uniform(),
            };
            let got = r.powf(t).unwrap();
            let e = up(got).angle_to(r64.powf(t as f64).unwrap());
            if t.abs() <= 1.0 {
                pow.rotation = pow.rotation.max(e);
            }
            // The rounding of ln r is multiplied by t: measure per (1 + |t|).
            pow.angle = pow.angle.max(e / (1.0 + t.abs() as f64));
            pow.unit = pow.unit.max(unit_error(got));
        }
        ln.report_and_check("ln", 0.0, 0.0, 2.5e-7);
        exp.report_and_check("exp (|v| <= 3.5)", 7e-7, 0.0, 0.0);
        pow.report_and_check(
            "powf (rotation: |t| <= 1; angle: error / (1 + |t|))",
            7e-7,
            4.5e-7,
            0.0,
        );
    }

    #[test]
    fn f32_quat_exp_and_quat_ln_match_f64() {
        let mut rng = Rng(109);
        let (mut e, mut l) = (0f64, 0f64);
        for i in 0..N {
            let v = rng.vec() * if i % 3 == 0 { 1e-4 } else { 3.0 };
            let w = 10.0 * rng.uniform();
            let q = Quat::from_xyzw(v.x, v.y, v.z, w);
            let (g, want) = (upq(rot_core::quat_exp(q)), d::quat_exp(upq(q)));
            e = e.max((g - want).length() / want.length());
            let q = q * 10f32.powi((i % 11) as i32 * 3 - 15);
            let (g, want) = (upq(rot_core::quat_ln(q)), d::quat_ln(upq(q)));
            l = l.max((g - want).length() / want.length().max(1.0));
        }
        eprintln!("[f32 vs f64] quat_exp relative {e:.3e}, quat_ln relative {l:.3e}");
        assert!(e <= 4.5e-7 && l <= 2e-7);
    }
}
