//! Properties of lerp, nlerp, slerp and rotate_towards, both precisions (proptest).

use proptest::prelude::*;

macro_rules! interp_props {
    ($name:ident, $prec:path, $real:ty, $vec3:ty, $quat:ty, tol: $tol:expr) => {
        mod $name {
            use super::*;
            use p::Rotation;
            use $prec as p;
            type Real = $real;
            const TOL: f64 = $tol;

            /// The angle between two rotations, measured in f64 (so that the measurement
            /// adds no f32 rounding to what is tested).
            fn ang(a: Rotation, b: Rotation) -> f64 {
                let w = |r: Rotation| {
                    let [x, y, z, w] = r.to_xyzw();
                    rot_core::f64::Rotation::from_xyzw(x as f64, y as f64, z as f64, w as f64)
                        .unwrap()
                };
                w(a).angle_to(w(b))
            }

            prop_compose! {
                fn rotation()(x in -1.0..1.0f64, y in -1.0..1.0f64, z in -1.0..1.0f64,
                              w in -1.0..1.0f64) -> Rotation {
                    let q = <$quat>::from_xyzw(x as Real, y as Real, z as Real, w as Real);
                    Rotation::from_quat(q).unwrap_or(Rotation::IDENTITY)
                }
            }
            prop_compose! {
                fn vector()(x in -1e3..1e3f64, y in -1e3..1e3f64, z in -1e3..1e3f64) -> $vec3 {
                    <$vec3>::new(x as Real, y as Real, z as Real)
                }
            }

            proptest! {
                #[test]
                fn slerp_has_constant_angular_velocity(a in rotation(), b in rotation(),
                        t1 in 0.0..1.0f64, t2 in 0.0..1.0f64) {
                    let (t1, t2) = (t1 as Real, t2 as Real);
                    let total = ang(a, b);
                    let moved = ang(a.slerp(b, t1), a.slerp(b, t2));
                    let want = (t1 as f64 - t2 as f64).abs() * total;
                    prop_assert!((moved - want).abs() <= TOL, "moved {moved}, expected {want}");
                    prop_assert!((ang(a, a.slerp(b, t1)) - t1 as f64 * total).abs() <= TOL);
                }

                #[test]
                fn slerp_short_way_rule_holds_for_q_and_minus_q(a in rotation(), b in rotation(),
                        t in 0.0..1.0f64) {
                    let t = t as Real;
                    let r = a.slerp(b, t);
                    prop_assert!(ang(a.slerp(-b, t), r) <= TOL);
                    prop_assert!(ang((-a).slerp(b, t), r) <= TOL);
                    prop_assert!(ang((-a).slerp(-b, t), r) <= TOL);
                    // The short way: the path from a to b is the smaller angle, ≤ π.
                    prop_assert!(ang(a, r) <= t as f64 * ang(a, b) + TOL);
                    // As 4-vectors, negating the start negates the result exactly (when the
                    // dot product is not exactly zero, where both ways are equally short).
                    if a.to_quat().dot(b.to_quat()) != 0.0 {
                        prop_assert_eq!((-a).slerp(b, t), -r);
                        prop_assert_eq!(a.slerp(-b, t), r);
                    }
                }

                #[test]
                fn slerp_fast_equals_slerp_in_the_unit_interval(a in rotation(), b in rotation(),
                        t in 0.0..=1.0f64) {
                    prop_assert_eq!(a.slerp_fast(b, t as Real), a.slerp(b, t as Real));
                }

                #[test]
                fn slerp_long_and_slerp_agree_when_the_dot_product_is_positive(
                        a in rotation(), b in rotation(), t in -1.0..2.0f64) {
                    let b = if a.to_quat().dot(b.to_quat()) < 0.0 { -b } else { b };
                    prop_assert_eq!(a.slerp_long(b, t as Real), a.slerp(b, t as Real));
                }

                #[test]
                fn slerp_long_goes_the_other_way_round(a in rotation(), b in rotation(),
                        t in 0.0..1.0f64) {
                    // The long path's length is 2π minus the short one's.
                    let t = t as Real;
                    let b = if a.to_quat().dot(b.to_quat()) > 0.0 { -b } else { b };
                    let long = core::f64::consts::TAU - ang(a, b);
                    let r = a.slerp_long(b, t);
                    let travelled = t as f64 * long;
                    // angle_to folds angles to [0, π].
                    let folded = if travelled > core::f64::consts::PI {
                        core::f64::consts::TAU - travelled
                    } else {
                        travelled
                    };
                    prop_assert!((ang(a, r) - folded).abs() <= 2.0 * TOL);
                }

                #[test]
                fn nlerp_stays_on_the_slerp_arc_and_is_unit(a in rotation(), b in rotation(),
                        t in 0.0..1.0f64) {
                    let r = a.nlerp(b, t as Real);
                    let q = r.to_quat();
                    prop_assert!(((q.length() - 1.0).abs() as f64) <= TOL);
                    // On the arc: the angles from both ends add up to the whole.
                    let whole = ang(a, b);
                    prop_assert!((ang(a, r) + ang(r, b) - whole).abs() <= 2.0 * TOL);
                }

                #[test]
                fn rotate_towards_never_overshoots(a in rotation(), b in rotation(),
                        max_angle in 0.0..4.0f64) {
                    let max_angle = max_angle as Real;
                    let r = a.rotate_towards(b, max_angle);
                    let whole = ang(a, b);
                    let step = ang(a, r);
                    let reach = (max_angle as f64).min(whole);
                    prop_assert!(step <= reach + 2.0 * TOL, "{step} > {max_angle}");
                    // `t = max_angle / angle` inherits the rounding of `angle_to` (an ulp of π).
                    prop_assert!((step - reach).abs() <= 2.0 * TOL);
                    // On the arc toward b, never past it.
                    prop_assert!((step + ang(r, b) - whole).abs() <= 2.0 * TOL);
                    if max_angle >= a.angle_to(b) {
                        prop_assert_eq!(r, b);
                    }
                }

                #[test]
                fn lerp_hits_both_ends_exactly(a in vector(), b in vector()) {
                    prop_assert_eq!(p::lerp(a, b, 0.0), a);
                    prop_assert_eq!(p::lerp(a, b, 1.0), b);
                    prop_assert_eq!(p::lerp_monotone(a, b, 0.0), a);
                }

                #[test]
                fn lerp_monotone_is_monotone_in_t(a in vector(), b in vector(),
                        t1 in 0.0..1.0f64, t2 in 0.0..1.0f64) {
                    let (lo, hi) = if t1 <= t2 { (t1, t2) } else { (t2, t1) };
                    let (x, y) = (p::lerp_monotone(a, b, lo as Real),
                                  p::lerp_monotone(a, b, hi as Real));
                    for k in 0..3 {
                        if b[k] >= a[k] {
                            prop_assert!(x[k] <= y[k]);
                        } else {
                            prop_assert!(x[k] >= y[k]);
                        }
                    }
                    // Both forms agree to rounding.
                    let d = p::lerp(a, b, lo as Real) - x;
                    prop_assert!(d.abs().max_element() <= 4.0 * Real::EPSILON * 1e3);
                }
            }

            #[test]
            fn slerp_with_non_finite_t_gives_self() {
                let (a, b) = (
                    Rotation::from_rotation_x(0.3),
                    Rotation::from_rotation_y(1.0),
                );
                for t in [Real::NAN, Real::INFINITY, Real::NEG_INFINITY] {
                    assert_eq!(a.slerp(b, t), a);
                    assert_eq!(a.slerp_long(b, t), a);
                    assert_eq!(a.nlerp(b, t), a);
                    assert_eq!(a.squad(a, b, b, t), a);
                }
                assert_eq!(a.slerp_fast(b, Real::NAN), a);
                assert_eq!(a.slerp_fast(b, Real::INFINITY), a.slerp_fast(b, 1.0));
                assert_eq!(a.slerp_fast(b, -3.0), a);
            }

            #[test]
            fn rotate_towards_with_no_allowance_stays_put() {
                let (a, b) = (
                    Rotation::from_rotation_x(0.3),
                    Rotation::from_rotation_y(1.0),
                );
                for m in [0.0, -1.0, Real::NAN, Real::NEG_INFINITY] {
                    assert_eq!(a.rotate_towards(b, m), a);
                }
                assert_eq!(a.rotate_towards(b, Real::INFINITY), b);
            }

            #[test]
            fn slerp_long_of_antipodal_quaternions_makes_a_full_unit_turn() {
                let a = Rotation::from_rotation_z(0.7);
                for t in [0.0, 0.25, 0.5, 0.75, 1.0] {
                    let r = a.slerp_long(-a, t as Real);
                    assert!(((r.to_quat().length() - 1.0).abs() as f64) <= TOL);
                    // A full turn of 2π at constant speed: angle 2πt folded to [0, π].
                    let travelled = t * core::f64::consts::TAU;
                    let folded = travelled.min(core::f64::consts::TAU - travelled);
                    assert!((ang(a, r) - folded).abs() <= TOL, "t={t}");
                }
            }
        }
    };
}

interp_props!(f32_props, rot_core::f32, f32, rot_core::glam::Vec3, rot_core::glam::Quat,
    tol: 4e-7);
interp_props!(f64_props, rot_core::f64, f64, rot_core::glam::DVec3, rot_core::glam::DQuat,
    tol: 2e-15);
