//! The `Rotation` type itself: normalisation, canonical form, composition, angles,
//! `from_rotation_arc`, glam conversions — both precisions from one source.
//!
//! Measured worst cases print with
//! `cargo test -p rot-core --test rotation -- --nocapture 2>&1 | grep measured`.

use proptest::prelude::*;

mod common;

/// Deterministic uniform rotations, in f64.
fn random_quats(n: usize, seed: u64) -> Vec<[f64; 4]> {
    let mut rng = common::Rng::new(seed);
    (0..n).map(|_| rng.quat()).collect()
}

macro_rules! rotation_suite {
    ($name:ident, $m:ident, $t:ty, $Quat:ty, $Vec3:ty, $Mat3:ty,
     unit: $unit:expr, rot: $rot:expr, tiny_rel: $tiny_rel:expr, arc_residual: $arc:expr, arc_exact: $arc_exact:expr,
     angle_to_abs: $angle_to_abs:expr, $Vec4:ty) => {
        mod $name {
            use super::*;
            use rot_core::$m::Rotation;
            use rot_core::Error;
            type Real = $t;
            type Quat = $Quat;
            type Vec3 = $Vec3;
            type Mat3 = $Mat3;
            type Vec4Of = $Vec4;
            const PI: Real = core::$m::consts::PI;
            const EPS: Real = <$t>::EPSILON;

            fn quat(q: [f64; 4]) -> Quat {
                Quat::from_array(q.map(|c| c as Real))
            }

            fn unit_err(r: Rotation) -> f64 {
                ((r.to_quat().length() as f64) - 1.0).abs()
            }

            /// The f64 rotation of the same (rounded) quaternion, normalised in f64.
            fn exact(q: Quat) -> rot_core::f64::Rotation {
                let a = q.to_array().map(|c| c as f64);
                rot_core::f64::Rotation::from_xyzw(a[0], a[1], a[2], a[3]).unwrap()
            }

            fn as64(r: Rotation) -> rot_core::f64::Rotation {
                let a = r.to_xyzw().map(|c| c as f64);
                rot_core::f64::Rotation::from_xyzw(a[0], a[1], a[2], a[3]).unwrap()
            }

            #[test]
            fn from_quat_normalises_to_unit_for_any_scale() {
                let mut worst = 0.0f64;
                let mut worst_dir = 0.0f64;
                for q in random_quats(20000, 1) {
                    for scale in [1.0, 2.0, 1e-3, 1e20, 1e-30, 1e30] {
                        let s = quat(q.map(|c| c * scale));
                        let r = Rotation::from_quat(s).unwrap();
                        worst = worst.max(unit_err(r));
                        worst_dir = worst_dir.max(as64(r).angle_to(exact(quat(q))));
                    }
                }
                println!("measured {}: |from_quat| - 1 worst {worst:.3e}, direction {worst_dir:.3e}", stringify!($m));
                assert!(worst <= $unit, "unit norm {worst:e}");
                assert!(worst_dir <= $rot, "direction {worst_dir:e}");
            }

            #[test]
            fn from_quat_handles_huge_and_subnormal_components() {
                let max = Real::MAX;
                let tiny = Real::from_bits(1); // smallest subnormal
                for q in [
                    Quat::from_xyzw(max, max, max, max),
                    Quat::from_xyzw(-max, 0.0, max, 0.0),
                    Quat::from_xyzw(tiny, 0.0, 0.0, 0.0),
                    Quat::from_xyzw(tiny, tiny, tiny, tiny),
                    Quat::from_xyzw(0.0, 3.0 * tiny, 0.0, 4.0 * tiny),
                    Quat::from_xyzw(max, tiny, 0.0, 0.0),
                ] {
                    let r = Rotation::from_quat(q).unwrap();
                    assert!(unit_err(r) <= $unit, "{q:?} → {r:?}");
                    assert!(r.to_quat().is_finite());
                }
                // 3·tiny, 4·tiny is a 3-4-5 triangle: exactly (0, 0.6, 0, 0.8).
                let r = Rotation::from_quat(Quat::from_xyzw(0.0, 3.0 * tiny, 0.0, 4.0 * tiny)).unwrap();
                assert!((r.to_quat().y - 0.6).abs() <= 2.0 * EPS);
                assert!((r.to_quat().w - 0.8).abs() <= 2.0 * EPS);
            }

            #[test]
            fn from_quat_rejects_zero_and_non_finite() {
                assert_eq!(Rotation::from_quat(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)), Err(Error::ZeroNorm));
                assert_eq!(Rotation::from_quat(Quat::from_xyzw(-0.0, 0.0, -0.0, 0.0)), Err(Error::ZeroNorm));
                for bad in [Real::NAN, Real::INFINITY, Real::NEG_INFINITY] {
                    assert_eq!(Rotation::from_xyzw(bad, 0.0, 0.0, 1.0), Err(Error::NonFinite));
                    assert_eq!(Rotation::from_wxyz(1.0, 0.0, 0.0, bad), Err(Error::NonFinite));
                }
                assert_eq!(Rotation::try_from(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)), Err(Error::ZeroNorm));
            }

            #[test]
            fn quaternion_orders_are_named_and_consistent() {
                let r = Rotation::from_xyzw(1.0, 2.0, 3.0, 4.0).unwrap();
                let s = Rotation::from_wxyz(4.0, 1.0, 2.0, 3.0).unwrap();
                assert_eq!(r, s);
                let [x, y, z, w] = r.to_xyzw();
                assert_eq!(r.to_wxyz(), [w, x, y, z]);
                assert_eq!(Quat::from(r), r.to_quat());
                assert_eq!(Rotation::try_from(r.to_quat()).unwrap(), r);
                assert_eq!(Rotation::from_quat_unchecked(r.to_quat()), r);
            }

            #[test]
            fn canonical_form_has_nonnegative_w_and_merges_q_and_minus_q() {
                for q in random_quats(500, 2) {
                    let r = Rotation::from_quat(quat(q)).unwrap();
                    let c = r.canonical();
                    assert!(c.to_quat().w >= 0.0);
                    assert_eq!(c, (-r).canonical());
                    assert!(c.approx_eq(r, 4.0 * EPS));
                }
                // w = 0: the first non-zero of x, y, z decides.
                let half_turn = Rotation::from_xyzw(0.0, -0.6, 0.8, 0.0).unwrap();
                assert_eq!(half_turn.canonical().to_xyzw(), [0.0, 0.6, -0.8, 0.0]);
                assert_eq!(Rotation::default(), Rotation::IDENTITY);
                assert_eq!(Rotation::identity(), Rotation::IDENTITY);
            }

            #[test]
            fn q_and_minus_q_are_the_same_rotation() {
                for q in random_quats(500, 3) {
                    let r = Rotation::from_quat(quat(q)).unwrap();
                    let v = Vec3::new(0.3, -1.2, 2.0);
                    assert!(((r * v) - ((-r) * v)).length() <= 8.0 * EPS * v.length());
                    assert!(r.angle_to(-r) <= 4.0 * EPS);
                    assert_eq!(r.angle(), (-r).angle());
                }
            }

            #[test]
            fn right_hand_rule_for_elementary_rotations() {
                let q = PI / 2.0;
                let close = |a: Vec3, b: Vec3| (a - b).length() <= 4.0 * EPS;
                assert!(close(Rotation::from_rotation_x(q) * Vec3::Y, Vec3::Z));
                assert!(close(Rotation::from_rotation_y(q) * Vec3::Z, Vec3::X));
                assert!(close(Rotation::from_rotation_z(q) * Vec3::X, Vec3::Y));
                // and they agree with the lecture's matrices
                for angle in [-3.0, -0.5, 0.0, 0.1, 1.0, 2.5] {
                    let m = [
                        (Rotation::from_rotation_x(angle), rot_core::$m::rx(angle)),
                        (Rotation::from_rotation_y(angle), rot_core::$m::ry(angle)),
                        (Rotation::from_rotation_z(angle), rot_core::$m::rz(angle)),
                    ];
                    for (r, mat) in m {
                        assert!(r.to_matrix().abs_diff_eq(mat, 4.0 * EPS), "{angle}");
                    }
                }
            }

            #[test]
            fn quaternion_product_in_scalar_vector_form() {
                // The lecture: q q' = ⟨s s' − v·v', s v' + s' v + v × v'⟩.
                for pair in random_quats(400, 4).chunks(2) {
                    let (a, b) = (quat(pair[0]), quat(pair[1]));
                    let (s, v) = (a.w, Vec3::new(a.x, a.y, a.z));
                    let (s2, v2) = (b.w, Vec3::new(b.x, b.y, b.z));
                    let w = s * s2 - v.dot(v2);
                    let xyz = s * v2 + s2 * v + v.cross(v2);
                    let p = (Rotation::from_quat_unchecked(a) * Rotation::from_quat_unchecked(b)).to_quat();
                    let lecture = Quat::from_xyzw(xyz.x, xyz.y, xyz.z, w);
                    assert!((p - lecture).length() <= 8.0 * EPS, "{p:?} vs {lecture:?}");
                }
            }

            #[test]
            fn composition_applies_right_operand_first() {
                let a = Rotation::from_rotation_x(PI / 2.0);
                let b = Rotation::from_rotation_z(PI / 2.0);
                // a takes y to z; then b leaves z alone. b takes y to -x first otherwise.
                let v = (b * a) * Vec3::Y;
                assert!((v - Vec3::Z).length() <= 4.0 * EPS);
                assert!(((b * a) * Vec3::Y - b * (a * Vec3::Y)).length() <= 4.0 * EPS);
                let mut c = b;
                c *= a;
                assert_eq!(c, b * a);
            }

            #[test]
            fn composition_is_glams_product_to_the_bit() {
                let qs = random_quats(2000, 9);
                for (a, b) in qs.iter().zip(qs.iter().rev()) {
                    let (a, b) = (Rotation::from_quat(quat(*a)).unwrap(), Rotation::from_quat(quat(*b)).unwrap());
                    let (got, want) = ((a * b).to_quat(), a.to_quat() * b.to_quat());
                    assert_eq!(got.to_array().map(Real::to_bits), want.to_array().map(Real::to_bits));
                }
            }

            #[test]
            fn rotating_a_vector_equals_the_matrix_product() {
                for q in random_quats(500, 5) {
                    let r = Rotation::from_quat(quat(q)).unwrap();
                    let v = Vec3::new(1.5, -0.25, 0.75);
                    let m: Mat3 = r.to_matrix();
                    assert!((r * v - m * v).length() <= 8.0 * EPS * v.length());
                    assert_eq!(r * v, r.rotate(v));
                }
            }

            #[test]
            fn inverse_undoes_the_rotation() {
                for q in random_quats(500, 6) {
                    let r = Rotation::from_quat(quat(q)).unwrap();
                    assert!((r.inverse() * r).angle() <= 4.0 * EPS);
                    assert!((r * r.inverse()).approx_eq(Rotation::IDENTITY, 4.0 * EPS));
                }
            }

            #[test]
            fn angle_is_in_range_and_accurate_near_zero_and_half_turn() {
                let mut worst_rel = 0.0f64;
                for &angle in &[1e-30, 1e-20, 1e-9, 1e-6, 1e-3, 0.5, 2.0, 3.0] {
                    for axis in [Vec3::X, Vec3::new(1.0, 2.0, -2.0) / 3.0] {
                        let a = angle as Real;
                        let r = Rotation::from_axis_angle(axis, a).unwrap();
                        let got = r.angle() as f64;
                        let rel = (got - a as f64).abs() / (a as f64);
                        worst_rel = worst_rel.max(rel);
                        assert!((0.0..=PI).contains(&r.angle()));
                    }
                }
                println!("measured {}: angle() relative error {worst_rel:.3e}", stringify!($m));
                assert!(worst_rel <= $tiny_rel, "relative {worst_rel:e}");
                // Near the half turn: the angle of q and of −q, never above π.
                for d in [0.0, 1e-7, 1e-4] {
                    let r = Rotation::from_rotation_y(PI - d);
                    assert!(r.angle() <= PI);
                    assert!(((r.angle() as f64) - (PI - d) as f64).abs() <= 4.0 * EPS as f64);
                    assert!((-r).angle() <= PI);
                }
            }

            #[test]
            fn angle_to_is_accurate_for_tiny_angles() {
                // acos of a dot product loses half the digits here (3.5e-4 rad in f32 at 1e-9);
                // atan2 of the relative rotation keeps an absolute error of a few ulp.
                let mut worst_abs = 0.0f64;
                let mut worst_acos = 0.0f64;
                for q in random_quats(200, 7) {
                    let r = Rotation::from_quat(quat(q)).unwrap();
                    for &d in &[1e-9, 1e-7, 1e-5, 1e-2] {
                        let s = r * Rotation::from_rotation_z(d as Real);
                        // the relative rotation is Rz(d), up to the rounding of the product r·Rz(d)
                        let exact_angle = (d as Real) as f64;
                        let got = r.angle_to(s) as f64;
                        // against the exact angle between the two stored quaternions
                        worst_abs = worst_abs.max((got - exact_angle).abs());
                        let dot = (Vec4Of::from(r.to_quat()).dot(Vec4Of::from(s.to_quat()))).abs().min(1.0);
                        let acos_angle = 2.0 * (dot as f64).acos();
                        worst_acos = worst_acos.max((acos_angle - exact_angle).abs());
                    }
                }
                println!(
                    "measured {}: angle_to absolute error near 0: {worst_abs:.3e} (acos of dot: {worst_acos:.3e})",
                    stringify!($m)
                );
                assert!(worst_abs <= $angle_to_abs, "{worst_abs:e}");
                assert!(worst_acos > 100.0 * worst_abs);
                let r = Rotation::from_rotation_x(1.0);
                assert_eq!(r.angle_to(r), 0.0);
                assert!((Rotation::IDENTITY.angle_to(Rotation::from_rotation_x(PI)) - PI).abs() <= 2.0 * EPS);
            }

            #[test]
            fn angle_to_ignores_norm_errors_of_its_inputs() {
                let r = Rotation::from_rotation_x(0.3);
                let q = r.to_quat() * (1.0 - 4.0 * EPS);
                assert!(Rotation::from_quat_unchecked(q).angle_to(r) <= 2.0 * EPS);
                assert!(Rotation::from_quat_unchecked(Quat::from_xyzw(0.0, 0.0, 0.0, 1.0 - EPS / 2.0))
                    .approx_eq(Rotation::IDENTITY, 0.0));
            }

            #[test]
            fn from_rotation_arc_turns_from_onto_to() {
                let mut worst = 0.0f64;
                let mut worst_exact = 0.0f64;
                let qs = random_quats(40000, 8);
                for pair in qs.chunks(2) {
                    let a = Vec3::new(pair[0][0] as Real, pair[0][1] as Real, pair[0][2] as Real) * 3.0;
                    let b = Vec3::new(pair[1][0] as Real, pair[1][1] as Real, pair[1][3] as Real) * 0.2;
                    let r = Rotation::from_rotation_arc(a, b).unwrap();
                    let res = (r * a.normalize() - b.normalize()).length() as f64;
                    worst = worst.max(res);
                    // the same residual evaluated exactly (f64) for the rotation we returned
                    let up = |v: Vec3| rot_core::glam::DVec3::new(v.x as f64, v.y as f64, v.z as f64).normalize();
                    worst_exact = worst_exact.max((as64(r) * up(a) - up(b)).length());
                    // the smallest rotation: its angle is the angle between the vectors
                    let between = (a.normalize().cross(b.normalize()).length())
                        .atan2(a.normalize().dot(b.normalize()));
                    assert!((r.angle() - between).abs() <= 64.0 * EPS, "{} vs {between}", r.angle());
                    assert!(unit_err(r) <= $unit);
                }
                println!(
                    "measured {}: from_rotation_arc residual |R a - b| {worst:.3e}, in exact arithmetic {worst_exact:.3e}",
                    stringify!($m)
                );
                assert!(worst <= $arc, "{worst:e}");
                assert!(worst_exact <= $arc_exact, "{worst_exact:e}");
            }

            #[test]
            fn from_rotation_arc_handles_parallel_and_antiparallel() {
                for v in [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(1.0, -2.0, 0.5), Vec3::new(-1e-20, 0.0, 1.0)] {
                    let same = Rotation::from_rotation_arc(v, v * 5.0).unwrap();
                    assert!(same.angle() <= 4.0 * EPS, "{v}");
                    let flip = Rotation::from_rotation_arc(v, -v).unwrap();
                    assert!((flip * v.normalize() + v.normalize()).length() <= 8.0 * EPS, "{v}");
                    assert!((flip.angle() - PI).abs() <= 4.0 * EPS);
                    // a hair from antiparallel: still lands on the target
                    let perp = v.any_orthonormal_vector();
                    let near = -v.normalize() + perp * 1e-3;
                    let r = Rotation::from_rotation_arc(v, near).unwrap();
                    assert!((r * v.normalize() - near.normalize()).length() <= $arc, "{v}");
                }
                assert_eq!(Rotation::from_rotation_arc(Vec3::ZERO, Vec3::X), Err(Error::ZeroNorm));
                assert_eq!(Rotation::from_rotation_arc(Vec3::X, Vec3::NAN), Err(Error::NonFinite));
                let huge = Vec3::splat(Real::MAX);
                let r = Rotation::from_rotation_arc(huge, Vec3::new(Real::MAX, 0.0, 0.0)).unwrap();
                assert!((r * Vec3::ONE.normalize() - Vec3::X).length() <= 8.0 * EPS);
                let tiny = Real::from_bits(1);
                let r = Rotation::from_rotation_arc(Vec3::new(0.0, tiny, 0.0), Vec3::new(0.0, 0.0, tiny)).unwrap();
                assert!((r * Vec3::Y - Vec3::Z).length() <= 8.0 * EPS);
            }

            proptest! {
                #[test]
                fn prop_composition_is_associative_and_unit(
                    a in prop::array::uniform4(-1.0f64..1.0),
                    b in prop::array::uniform4(-1.0f64..1.0),
                    c in prop::array::uniform4(-1.0f64..1.0),
                ) {
                    let (Ok(a), Ok(b), Ok(c)) = (
                        Rotation::from_quat(quat(a)), Rotation::from_quat(quat(b)), Rotation::from_quat(quat(c)),
                    ) else { return Ok(()); };
                    let left = (a * b) * c;
                    let right = a * (b * c);
                    prop_assert!(left.angle_to(right) <= 8.0 * EPS);
                    prop_assert!(unit_err(left) <= 4.0 * EPS as f64);
                }

                #[test]
                fn prop_inverse_of_product_reverses_order(
                    a in prop::array::uniform4(-1.0f64..1.0),
                    b in prop::array::uniform4(-1.0f64..1.0),
                ) {
                    let (Ok(a), Ok(b)) = (Rotation::from_quat(quat(a)), Rotation::from_quat(quat(b))) else { return Ok(()); };
                    prop_assert!((a * b).inverse().angle_to(b.inverse() * a.inverse()) <= 4.0 * EPS);
                }
            }
        }
    };
}

rotation_suite!(single, f32, f32, rot_core::glam::Quat, rot_core::glam::Vec3, rot_core::glam::Mat3,
    unit: 1.3e-7, rot: 3e-7, tiny_rel: 2.4e-7, arc_residual: 5.5e-7, arc_exact: 1e-6, angle_to_abs: 1.8e-7, rot_core::glam::Vec4);
rotation_suite!(double, f64, f64, rot_core::glam::DQuat, rot_core::glam::DVec3, rot_core::glam::DMat3,
    unit: 4e-16, rot: 5e-16, tiny_rel: 4.5e-16, arc_residual: 9e-16, arc_exact: 1e-14, angle_to_abs: 3.4e-16, rot_core::glam::DVec4);

#[cfg(feature = "serde")]
#[test]
fn serde_round_trips_as_xyzw_and_validates() {
    use rot_core::Rotation;
    let r = Rotation::from_rotation_y(0.5);
    let json = serde_json::to_string(&r).unwrap();
    let [x, y, z, w] = r.to_xyzw();
    assert_eq!(
        serde_json::from_str::<[f32; 4]>(&json).unwrap(),
        [x, y, z, w]
    );
    assert_eq!(serde_json::from_str::<Rotation>(&json).unwrap(), r);
    assert!(serde_json::from_str::<Rotation>("[0,0,0,0]").is_err());
    let scaled: Rotation = serde_json::from_str("[0,0,0,2]").unwrap();
    assert_eq!(scaled, Rotation::IDENTITY);
    let conv: rot_core::Convention =
        serde_json::from_str(r#"{"sequence":"ZYX","frame":"Intrinsic"}"#).unwrap();
    assert_eq!(conv, rot_core::Convention::YAW_PITCH_ROLL);
}

#[cfg(feature = "mint")]
#[test]
fn mint_converts_both_ways() {
    use rot_core::Rotation;
    let r = Rotation::from_rotation_z(1.0);
    let m: mint::Quaternion<f32> = r.into();
    assert_eq!(Rotation::try_from(m).unwrap(), r);
}

#[cfg(feature = "bytemuck")]
#[test]
fn bytemuck_reads_rotations_as_floats() {
    use rot_core::Rotation;
    let rs = [Rotation::IDENTITY, Rotation::from_rotation_x(1.0)];
    let floats: &[f32] = bytemuck::cast_slice(&rs);
    assert_eq!(floats.len(), 8);
    assert_eq!(floats[3], 1.0);
}
