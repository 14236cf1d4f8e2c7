//! Rigid transforms: the invariants (proptest), the typed errors, the exponential coordinates
//! near 0 and π, the f32 path against the f64 path, interpolation, the mean, and poses
//! re-expressed between named frames against the 4x4 matrix form — both precisions from one
//! macro.
//!
//! Measured worst cases print with
//! `cargo test -p rot-core --test rigid -- --nocapture 2>&1 | grep measured`.

use rot_core::{Attitude, Axes, BasisChange, Error};

mod common;
use common::Rng as Splitmix;

/// Offsets from 0 and from π: 1e-9 .. 1e-3 and a few tinier.
const SMALL: [f64; 10] = [1e-15, 1e-12, 1e-9, 3e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3];

macro_rules! rigid_tests {
    ($name:ident, $p:ident, $R:ty, $V3:ident, $V4:ident, $Q:ident, $M4:ident,
     bounds { $($bname:ident = $bval:expr),* $(,)? }) => {
        mod $name {
            #![allow(clippy::excessive_precision)]
            use super::*;
            use proptest::prelude::*;
            use rot_core::glam::{$M4 as M4, $Q as Q, $V3 as V3, $V4 as V4};
            use rot_core::$p::{DualQuat, RigidTransform, Rotation};
            type R = $R;
            const PREC: &str = stringify!($R);
            const EPS: f64 = <$R>::EPSILON as f64;
            $(const $bname: f64 = $bval;)*

            /// The angle between two rotations, in f64.
            fn ang(a: Rotation, b: Rotation) -> f64 {
                let w = |r: Rotation| {
                    let [x, y, z, w] = r.to_xyzw();
                    rot_core::f64::Rotation::from_xyzw(x as f64, y as f64, z as f64, w as f64)
                        .unwrap()
                };
                w(a).angle_to(w(b))
            }

            fn len(v: V3) -> f64 {
                let (x, y, z) = (v.x as f64, v.y as f64, v.z as f64);
                (x * x + y * y + z * z).sqrt()
            }

            /// `|a − b|` in f64, relative to `scale` (or absolute for a zero scale).
            fn rel_dist(a: V3, b: V3, scale: f64) -> f64 {
                let d = len(V3::new(a.x - b.x, a.y - b.y, a.z - b.z));
                if scale > 0.0 { d / scale } else { d }
            }

            fn transform(q: [f64; 4], t: [f64; 3]) -> RigidTransform {
                let r = Rotation::from_quat(Q::from_xyzw(q[0] as R, q[1] as R, q[2] as R, q[3] as R))
                    .unwrap();
                RigidTransform::from_components(V3::new(t[0] as R, t[1] as R, t[2] as R), r).unwrap()
            }

            /// The same transform in f64 (the stored numbers widened).
            fn wide(t: RigidTransform) -> rot_core::f64::RigidTransform {
                let p = t.to_pose_xyzw().map(|x| x as f64);
                rot_core::f64::RigidTransform::from_components_unchecked(
                    rot_core::glam::DVec3::new(p[0], p[1], p[2]),
                    rot_core::f64::Rotation::from_quat_unchecked(
                        rot_core::glam::DQuat::from_xyzw(p[3], p[4], p[5], p[6]),
                    ),
                )
            }

            /// (rotation angle, translation distance relative to `scale`) between two transforms.
            fn diff(a: RigidTransform, b: RigidTransform, scale: f64) -> (f64, f64) {
                (ang(a.rotation(), b.rotation()), rel_dist(a.translation(), b.translation(), scale))
            }

            prop_compose! {
                fn rotation()(x in -1.0..1.0f64, y in -1.0..1.0f64, z in -1.0..1.0f64,
                              w in -1.0..1.0f64) -> Rotation {
                    Rotation::from_quat(Q::from_xyzw(x as R, y as R, z as R, w as R))
                        .unwrap_or(Rotation::IDENTITY)
                }
            }
            prop_compose! {
                fn vector()(x in -1e3..1e3f64, y in -1e3..1e3f64, z in -1e3..1e3f64) -> V3 {
                    V3::new(x as R, y as R, z as R)
                }
            }
            prop_compose! {
                fn rigid()(r in rotation(), t in vector()) -> RigidTransform {
                    RigidTransform::from_components(t, r).unwrap()
                }
            }

            /// The largest translation among the transforms (and 1), the scale of the
            /// translations' rounding.
            fn scale(ts: &[RigidTransform]) -> f64 {
                ts.iter().map(|t| len(t.translation())).fold(1.0, f64::max)
            }

            proptest! {
                #[test]
                fn compose_is_associative(a in rigid(), b in rigid(), c in rigid()) {
                    let (r, t) = diff((a * b) * c, a * (b * c), scale(&[a, b, c]));
                    prop_assert!(r <= 8.0 * EPS && t <= 12.0 * EPS, "{r:e} {t:e}");
                }

                #[test]
                fn compose_applies_the_right_operand_first(a in rigid(), b in rigid(), p in vector()) {
                    let s = scale(&[a, b]).max(len(p));
                    let d = rel_dist((a * b).transform_point(p), a.transform_point(b.transform_point(p)), s);
                    prop_assert!(d <= 8.0 * EPS, "{d:e}");
                }

                #[test]
                fn inverse_undoes_the_transform(a in rigid(), p in vector()) {
                    let s = scale(&[a]);
                    let (r, t) = diff(a.inverse() * a, RigidTransform::IDENTITY, s);
                    prop_assert!(r <= 4.0 * EPS && t <= 4.0 * EPS, "{r:e} {t:e}");
                    let (r, t) = diff(a * a.inverse(), RigidTransform::IDENTITY, s);
                    prop_assert!(r <= 4.0 * EPS && t <= 4.0 * EPS, "{r:e} {t:e}");
                    let back = a.inverse_transform_point(a.transform_point(p));
                    prop_assert!(rel_dist(back, p, s.max(len(p))) <= 6.0 * EPS);
                    let other = a.inverse().transform_point(p);
                    prop_assert!(rel_dist(a.inverse_transform_point(p), other, s.max(len(p))) <= 6.0 * EPS);
                }

                #[test]
                fn apply_is_the_homogeneous_matrix_product(a in rigid(), p in vector(), v in vector()) {
                    let m = a.to_mat4();
                    let s = scale(&[a]).max(len(p));
                    let hp = m * V4::new(p.x, p.y, p.z, 1.0);
                    prop_assert!(rel_dist(a.transform_point(p), hp.truncate(), s) <= 4.0 * EPS);
                    prop_assert_eq!(hp.w, 1.0);
                    let hv = m * V4::new(v.x, v.y, v.z, 0.0);
                    prop_assert!(rel_dist(a.transform_direction(v), hv.truncate(), len(v)) <= 4.0 * EPS);
                    prop_assert_eq!(a.transform_direction(v), a.rotation() * v);
                }

                #[test]
                fn matrix_round_trip(a in rigid(), b in rigid()) {
                    let back = RigidTransform::from_mat4(a.to_mat4()).unwrap();
                    let (r, t) = diff(back, a, scale(&[a]));
                    prop_assert!(r <= 4.0 * EPS, "{r:e}");
                    prop_assert_eq!(back.translation(), a.translation());
                    prop_assert_eq!(t, 0.0);
                    // The matrix of a product is the product of the matrices.
                    let prod = a.to_mat4() * b.to_mat4();
                    let c = RigidTransform::from_mat4(prod).unwrap();
                    let (r, t) = diff(c, a * b, scale(&[a, b]));
                    prop_assert!(r <= 6.0 * EPS && t <= 6.0 * EPS, "{r:e} {t:e}");
                    prop_assert_eq!(RigidTransform::from_rows4(a.to_rows4()), RigidTransform::from_mat4(a.to_mat4()));
                }

                #[test]
                fn pose_arrays_round_trip_bit_for_bit(a in rigid()) {
                    prop_assert_eq!(RigidTransform::from_pose_xyzw(a.to_pose_xyzw()), Ok(a));
                    prop_assert_eq!(RigidTransform::from_pose_wxyz(a.to_pose_wxyz()), Ok(a));
                    let (t, q, s) = a.to_gltf_trs();
                    prop_assert_eq!(RigidTransform::from_gltf_trs(t, q, s), Ok(a));
                    prop_assert_eq!(RigidTransform::from_components(a.translation(), a.rotation()), Ok(a));
                    let [x, y, z, qw, qx, qy, qz] = a.to_pose_wxyz();
                    prop_assert_eq!([x, y, z, qx, qy, qz, qw], a.to_pose_xyzw());
                }

                #[test]
                fn exp_log_round_trip(a in rigid()) {
                    let e = a.to_exp_coords();
                    let phi = V3::new(e[0], e[1], e[2]);
                    prop_assert!(len(phi) <= core::f64::consts::PI * (1.0 + 2.0 * EPS));
                    let back = RigidTransform::from_exp_coords(e).unwrap();
                    let (r, t) = diff(back, a, scale(&[a]));
                    prop_assert!(r <= 6.0 * EPS && t <= 12.0 * EPS, "{r:e} {t:e}");
                }

                #[test]
                fn log_exp_round_trip(phi in vector(), rho in vector()) {
                    // |φ| < π: the logarithm is unique.
                    let phi = phi * (3.0 / 1.8e3);
                    prop_assume!(len(phi) < 3.0);
                    let e = [phi.x, phi.y, phi.z, rho.x, rho.y, rho.z];
                    let back = RigidTransform::from_exp_coords(e).unwrap().to_exp_coords();
                    let s = len(rho).max(1.0);
                    for i in 0..3 {
                        prop_assert!(((back[i] - e[i]) as f64).abs() <= 8.0 * EPS, "{back:?} {e:?}");
                        prop_assert!(((back[i + 3] - e[i + 3]) as f64).abs() <= 24.0 * EPS * s, "{back:?} {e:?}");
                    }
                }

                #[test]
                fn dual_quat_round_trip_and_product(a in rigid(), b in rigid()) {
                    let s = scale(&[a, b]);
                    let back = RigidTransform::from_dual_quat(a.to_dual_quat()).unwrap();
                    let (r, t) = diff(back, a, s);
                    prop_assert!(r <= 4.0 * EPS && t <= 6.0 * EPS, "{r:e} {t:e}");
                    let prod = RigidTransform::from_dual_quat(a.to_dual_quat() * b.to_dual_quat()).unwrap();
                    let (r, t) = diff(prod, a * b, s);
                    prop_assert!(r <= 6.0 * EPS && t <= 12.0 * EPS, "{r:e} {t:e}");
                    // The conjugate is the inverse.
                    let inv = RigidTransform::from_dual_quat(a.to_dual_quat().conjugate()).unwrap();
                    let (r, t) = diff(inv, a.inverse(), s);
                    prop_assert!(r <= 4.0 * EPS && t <= 6.0 * EPS, "{r:e} {t:e}");
                    // A unit dual quaternion: |real| = 1, real·dual = 0.
                    let dq = a.to_dual_quat();
                    let (rv, dv) = (V4::from(dq.real), V4::from(dq.dual));
                    prop_assert!(((rv.length() - 1.0) as f64).abs() <= 4.0 * EPS);
                    prop_assert!((rv.dot(dv) as f64).abs() <= 4.0 * EPS * s);
                    // −dq is the same transform.
                    let neg = DualQuat::new(-dq.real, -dq.dual);
                    let (r, t) = diff(RigidTransform::from_dual_quat(neg).unwrap(), a, s);
                    prop_assert!(r <= 4.0 * EPS && t <= 6.0 * EPS);
                }

                #[test]
                fn sclerp_hits_its_ends_and_keeps_a_constant_twist(a in rigid(), b in rigid(),
                                                                     t1 in 0.0..1.0f64, t2 in 0.0..1.0f64) {
                    prop_assert_eq!(a.sclerp(b, 0.0), a);
                    prop_assert_eq!(a.sclerp(b, 1.0), b);
                    prop_assert_eq!(a.sclerp(b, R::NAN), a);
                    // The motion from t1 to t2 is the motion from 0 to t2 − t1 (constant twist),
                    // seen from the body frame at t1.
                    let (t1, t2) = (t1 as R, t2 as R);
                    let p1 = a.sclerp(b, t1);
                    let step = p1.inverse() * a.sclerp(b, t2);
                    let first = a.inverse() * a.sclerp(b, t2 - t1);
                    let s = scale(&[a, b]);
                    let (r, t) = diff(step, first, s);
                    prop_assert!(r <= 64.0 * EPS && t <= 128.0 * EPS, "{r:e} {t:e}");
                    // The rotation is the slerp of the rotations.
                    let q = a.rotation().slerp(b.rotation(), t1);
                    prop_assert!(ang(p1.rotation(), q) <= 64.0 * EPS);
                }

                #[test]
                fn decoupled_interpolation_hits_its_ends(a in rigid(), b in rigid(), t in 0.0..1.0f64) {
                    prop_assert_eq!(a.interpolate_decoupled(b, 0.0), a);
                    let end = a.interpolate_decoupled(b, 1.0);
                    prop_assert_eq!(end.translation(), b.translation());
                    prop_assert!(ang(end.rotation(), b.rotation()) <= 2.0 * EPS);
                    let mid = a.interpolate_decoupled(b, t as R);
                    let line = rot_core::$p::lerp(a.translation(), b.translation(), t as R);
                    prop_assert_eq!(mid.translation(), line);
                }

                #[test]
                fn powf_is_the_screw_taken_p_times(a in rigid(), p in -3.0..3.0f64) {
                    let half = a.powf(0.5).unwrap();
                    let s = scale(&[a]);
                    let (r, t) = diff(half * half, a, s);
                    prop_assert!(r <= 8.0 * EPS && t <= 16.0 * EPS, "{r:e} {t:e}");
                    prop_assert_eq!(a.powf(0.0), Ok(RigidTransform::IDENTITY));
                    prop_assert_eq!(a.powf(1.0), Ok(a));
                    prop_assert_eq!(a.powf(-1.0), Ok(a.inverse()));
                    // a^p equals the ScLERP from the identity.
                    let (r, t) = diff(a.powf(p as R).unwrap(), RigidTransform::IDENTITY.sclerp(a, p as R), s);
                    prop_assert!(r <= 4.0 * EPS && t <= 4.0 * EPS, "{r:e} {t:e}");
                }

                #[test]
                fn mean_of_copies_is_the_transform(a in rigid(), w in 0.1..10.0f64) {
                    let m = RigidTransform::weighted_mean(&[a, a, a], &[w as R, 1.0, 0.0]).unwrap();
                    let (r, t) = diff(m, a, scale(&[a]));
                    prop_assert!(r <= 4.0 * EPS && t <= 4.0 * EPS, "{r:e} {t:e}");
                }
            }

            #[test]
            fn checked_constructors_refuse_bad_input() {
                let nan = R::NAN;
                let id = Rotation::IDENTITY;
                assert_eq!(RigidTransform::from_components(V3::new(0.0, R::INFINITY, 0.0), id), Err(Error::NonFinite));
                assert_eq!(RigidTransform::from_translation(V3::new(nan, 0.0, 0.0)), Err(Error::NonFinite));
                // 4x4 matrices.
                let good = RigidTransform::from_components(V3::new(1.0, 2.0, 3.0), Rotation::from_rotation_y(0.4)).unwrap();
                let mut m = good.to_mat4();
                m.w_axis.y = nan;
                assert_eq!(RigidTransform::from_mat4(m), Err(Error::NonFinite));
                for (col, value) in [(0, 1e-3), (1, -0.5), (2, 2.0), (3, 0.5)] {
                    let mut m = good.to_mat4();
                    m.col_mut(col).w = value;
                    let deviation = if col == 3 { (value - 1.0).abs() } else { value.abs() };
                    assert_eq!(RigidTransform::from_mat4(m), Err(Error::NotHomogeneous { deviation: deviation as f64 }));
                }
                // Within the tolerance: accepted.
                let mut m = good.to_mat4();
                m.x_axis.w = Rotation::ORTHONORMAL_TOLERANCE;
                assert!(RigidTransform::from_mat4(m).is_ok());
                let mut m = good.to_mat4();
                m.x_axis.x = -m.x_axis.x;
                m.y_axis.x = -m.y_axis.x;
                m.z_axis.x = -m.z_axis.x; // a mirrored rotation block
                assert_eq!(RigidTransform::from_mat4(m), Err(Error::Reflection));
                let scaled = M4::from_scale(V3::new(1.0, 2.0, 1.0));
                assert!(matches!(RigidTransform::from_mat4(scaled), Err(Error::NotOrthonormal { .. })));
                // Poses.
                assert_eq!(RigidTransform::from_pose_xyzw([0.0; 7]), Err(Error::ZeroNorm));
                assert_eq!(RigidTransform::from_pose_xyzw([nan, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]), Err(Error::NonFinite));
                assert_eq!(RigidTransform::from_pose_wxyz([0.0, 0.0, 0.0, 1.0, 0.0, nan, 0.0]), Err(Error::NonFinite));
                let half = RigidTransform::from_pose_wxyz([1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 2.0]).unwrap();
                assert!(half.rotation().approx_eq(Rotation::from_rotation_z(core::f64::consts::PI as R), 1e-6));
                // glTF.
                let q = [0.0, 0.0, 0.0, 1.0];
                assert_eq!(RigidTransform::from_gltf_trs([0.0; 3], q, [1.0, 1.0, -1.0]), Err(Error::NotUnitScale { deviation: 2.0 }));
                assert_eq!(RigidTransform::from_gltf_trs([0.0; 3], q, [1.0, 1.0, 0.5]), Err(Error::NotUnitScale { deviation: 0.5 }));
                assert_eq!(RigidTransform::from_gltf_trs([0.0; 3], q, [1.0, nan, 1.0]), Err(Error::NonFinite));
                assert_eq!(RigidTransform::from_gltf_trs([0.0; 3], [0.0; 4], [1.0; 3]), Err(Error::ZeroNorm));
                assert_eq!(RigidTransform::from_gltf_trs([nan, 0.0, 0.0], q, [1.0; 3]), Err(Error::NonFinite));
                let within = 1.0 + Rotation::ORTHONORMAL_TOLERANCE / 2.0;
                assert!(RigidTransform::from_gltf_trs([0.0; 3], q, [within, 1.0, 1.0]).is_ok());
                // Exponential coordinates, dual quaternions, powers.
                assert_eq!(RigidTransform::from_exp_coords([0.0, 0.0, 0.0, 0.0, R::INFINITY, 0.0]), Err(Error::NonFinite));
                assert_eq!(RigidTransform::from_exp_coords([nan, 0.0, 0.0, 0.0, 0.0, 0.0]), Err(Error::NonFinite));
                let mut dq = [0.0; 8];
                assert_eq!(RigidTransform::from_dual_quat(DualQuat::from_xyzw(dq)), Err(Error::ZeroNorm));
                dq[3] = 1.0;
                dq[5] = nan;
                assert_eq!(RigidTransform::from_dual_quat(DualQuat::from_xyzw(dq)), Err(Error::NonFinite));
                assert_eq!(good.powf(nan), Err(Error::NonFinite));
                assert_eq!(good.powf(R::INFINITY), Err(Error::NonFinite));
                let far = RigidTransform::from_translation(V3::new(R::MAX / 4.0, 0.0, 0.0)).unwrap();
                assert_eq!(far.powf(8.0), Err(Error::NonFinite));
                // Means.
                assert!(matches!(RigidTransform::mean(&[]), Err(Error::OutOfRange { .. })));
                assert!(matches!(RigidTransform::weighted_mean(&[good], &[-1.0]), Err(Error::OutOfRange { .. })));
                assert!(matches!(RigidTransform::weighted_mean(&[good], &[0.0]), Err(Error::OutOfRange { .. })));
                assert_eq!(RigidTransform::weighted_mean(&[good], &[nan]), Err(Error::NonFinite));
                assert_eq!(
                    RigidTransform::weighted_mean(&[good, good], &[1.0]),
                    Err(Error::LengthMismatch { expected: 2, found: 1 })
                );
            }

            #[test]
            fn gltf_node_with_scale_one_keeps_its_numbers() {
                let t = [1.5, -2.0, 0.25];
                let q = [0.0, 0.6, 0.0, 0.8];
                let node = RigidTransform::from_gltf_trs(t, q, [1.0; 3]).unwrap();
                assert_eq!(node.to_gltf_trs(), (t, q, [1.0; 3]));
                // glTF's matrix form is column-major: the same transform.
                let cols = node.to_mat4().to_cols_array();
                assert_eq!(&cols[12..15], &t);
                let again = RigidTransform::from_mat4(M4::from_cols_array(&cols)).unwrap();
                assert!(again.approx_eq(node, 4.0 * R::EPSILON, 0.0));
            }

            #[test]
            fn dual_quat_layouts_follow_scipy() {
                // Half a turn about z, then 2 along x: q = (0, 0, 1, 0), d = ½ (2, 0, 0, 0) q.
                let t = RigidTransform::from_pose_xyzw([2.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]).unwrap();
                let dq = t.to_dual_quat();
                // (1i)(1k) = −j: d = (0, −1, 0, 0).
                assert_eq!(dq.to_xyzw(), [0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0]);
                assert_eq!(dq.to_wxyz(), [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0]);
                assert_eq!(DualQuat::from_xyzw(dq.to_xyzw()), dq);
                assert_eq!(DualQuat::default(), DualQuat::IDENTITY);
                assert_eq!(RigidTransform::IDENTITY.to_dual_quat(), DualQuat::IDENTITY);
                assert_eq!(RigidTransform::default(), RigidTransform::IDENTITY);
                assert_eq!(RigidTransform::identity(), RigidTransform::IDENTITY);
            }

            /// Transforms with rotation angles near 0 and near π (1e-15 .. 1e-3 away), each
            /// with a translation of length 1 .. 1e3 in a random direction.
            fn adversarial(rng: &mut Splitmix) -> Vec<(RigidTransform, String)> {
                let mut out = Vec::new();
                for &d in SMALL.iter() {
                    for base in [0.0, core::f64::consts::PI] {
                        for _ in 0..20 {
                            let angle = if base == 0.0 { d } else { base - d };
                            let n = rng.unit3();
                            let (s, c) = (0.5 * angle).sin_cos();
                            let t = rng.unit3().map(|x| x * 10f64.powf(3.0 * rng.unit()));
                            out.push((
                                transform([n[0] * s, n[1] * s, n[2] * s, c], t),
                                format!("angle {base} - {d:e}"),
                            ));
                        }
                    }
                }
                for _ in 0..200 {
                    let t = rng.unit3().map(|x| x * 10f64.powf(3.0 * rng.unit()));
                    out.push((transform(rng.quat(), t), "random".into()));
                }
                out
            }

            #[test]
            fn exp_coords_are_exact_near_zero_and_half_turn() {
                let mut rng = Splitmix::new(20261220);
                let (mut rot_w, mut tr_w, mut at_r, mut at_t) = (0.0f64, 0.0f64, String::new(), String::new());
                let (mut f_rot, mut f_tr, mut f_at) = (0.0f64, 0.0f64, String::new());
                for (a, what) in adversarial(&mut rng) {
                    let e = a.to_exp_coords();
                    let back = RigidTransform::from_exp_coords(e).unwrap();
                    let s = len(a.translation());
                    let (r, t) = diff(back, a, s);
                    if r > rot_w { rot_w = r; at_r = what.clone(); }
                    if t > tr_w { tr_w = t; at_t = what.clone(); }
                    // Against the f64 path on the same (widened) input.
                    let e64 = wide(a).to_exp_coords();
                    let phi = (0..3).map(|i| (e[i] as f64 - e64[i]).powi(2)).sum::<f64>().sqrt();
                    let rho_s = (3..6).map(|i| e64[i] * e64[i]).sum::<f64>().sqrt().max(s);
                    let rho = (3..6).map(|i| (e[i] as f64 - e64[i]).powi(2)).sum::<f64>().sqrt() / rho_s;
                    if phi > f_rot { f_rot = phi; f_at = what.clone(); }
                    f_tr = f_tr.max(rho);
                    // Tiny rotations: the rotation vector keeps its relative accuracy.
                    if what.starts_with("angle 0 ") {
                        let angle = 2.0 * a.rotation().ln().length() as f64;
                        let got = (e[0] as f64).hypot(e[1] as f64).hypot(e[2] as f64);
                        assert!((got - angle).abs() <= 2.0 * EPS * angle, "{what}: {got:e} vs {angle:e}");
                    }
                }
                println!("measured {PREC} exp(log T) vs T: rotation {rot_w:.2e} rad ({at_r}), translation {tr_w:.2e} relative ({at_t})");
                println!("measured {PREC} to_exp_coords vs the f64 path: rotation vector {f_rot:.2e} rad ({f_at}), translation part {f_tr:.2e} relative");
                assert!(rot_w <= EXP_ROT && tr_w <= EXP_TR, "{rot_w:e} {tr_w:e}");
                assert!(f_rot <= F64_ROT && f_tr <= F64_TR, "{f_rot:e} {f_tr:e}");
            }

            #[test]
            fn exact_half_turn_logs_back_to_itself() {
                // At exactly π both signs of φ are logarithms; the one returned must be one.
                for q in [[1.0, 0.0, 0.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.6, -0.8, 0.0]] {
                    let a = transform(q, [1.0, -2.0, 3.0]);
                    let e = a.to_exp_coords();
                    let back = RigidTransform::from_exp_coords(e).unwrap();
                    let (r, t) = diff(back, a, 3.7);
                    assert!(r <= 4.0 * EPS && t <= 8.0 * EPS, "{q:?}: {r:e} {t:e}");
                }
            }

            #[test]
            fn screw_exp_is_rotation_about_an_offset_axis() {
                // exp of the twist of a rotation by θ about the axis z through c (no pitch):
                // φ = θ z, ρ = −φ × c = c × φ; the axis point c stays fixed.
                let c = V3::new(0.5, -1.0, 0.0);
                for theta in [1e-7, 0.3, 2.0, 3.1] {
                    let phi = V3::Z * theta as R;
                    let rho = c.cross(phi);
                    let t = RigidTransform::from_exp_coords([phi.x, phi.y, phi.z, rho.x, rho.y, rho.z]).unwrap();
                    assert!(rel_dist(t.transform_point(c), c, 1.0) <= 4.0 * EPS, "{theta}");
                    assert!(ang(t.rotation(), Rotation::from_rotation_z(theta as R)) <= 2.0 * EPS);
                }
            }

            #[test]
            fn f32_and_f64_paths_agree() {
                let mut rng = Splitmix::new(7);
                let cases = adversarial(&mut rng);
                let (mut comp_r, mut comp_t, mut apply_t, mut dq_t) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
                for w in cases.windows(2) {
                    let (a, b) = (w[0].0, w[1].0);
                    let s = scale(&[a, b]);
                    let got = wide(a * b);
                    let want = wide(a) * wide(b);
                    comp_r = comp_r.max(got.rotation().angle_to(want.rotation()));
                    comp_t = comp_t.max((got.translation() - want.translation()).length() / s);
                    let p = V3::new(0.3, -0.7, 0.2);
                    let ap = a.transform_point(p);
                    let ap64 = wide(a).transform_point(rot_core::glam::DVec3::new(p.x as f64, p.y as f64, p.z as f64));
                    apply_t = apply_t.max(((ap.x as f64 - ap64.x).powi(2) + (ap.y as f64 - ap64.y).powi(2) + (ap.z as f64 - ap64.z).powi(2)).sqrt() / s);
                    let d = RigidTransform::from_dual_quat(a.to_dual_quat()).unwrap();
                    dq_t = dq_t.max(rel_dist(d.translation(), a.translation(), s));
                }
                println!("measured {PREC} against f64 on the same inputs: compose rotation {comp_r:.2e} rad, compose translation {comp_t:.2e}, apply {apply_t:.2e}; dual quaternion round trip {dq_t:.2e} (relative)");
                assert!(comp_r <= F64_ROT && comp_t <= F64_TR && apply_t <= F64_TR && dq_t <= F64_TR);
            }

            /// The 4x4 homogeneous matrix of a change of basis (no translation).
            fn change4(c: BasisChange) -> M4 {
                let r = c.rows();
                let e = |i: usize, j: usize| R::from(r[i][j]);
                M4::from_cols(
                    V4::new(e(0, 0), e(1, 0), e(2, 0), 0.0),
                    V4::new(e(0, 1), e(1, 1), e(2, 1), 0.0),
                    V4::new(e(0, 2), e(1, 2), e(2, 2), 0.0),
                    V4::new(0.0, 0.0, 0.0, 1.0),
                )
            }

            #[test]
            fn poses_reexpressed_between_every_pair_of_frames_match_the_matrix_form() {
                let mut rng = Splitmix::new(11);
                let poses: Vec<RigidTransform> = (0..8)
                    .map(|_| transform(rng.quat(), rng.unit3().map(|x| 5.0 * x)))
                    .collect();
                let mut worst = 0.0f64;
                let mut n = 0;
                for w0 in Axes::ALL_NAMED {
                    for w1 in Axes::ALL_NAMED {
                        for b0 in Axes::ALL_NAMED {
                            for b1 in Axes::ALL_NAMED {
                                let Ok(att) = Attitude::new(w0, b0, w1, b1) else { continue };
                                let (cw, cb) = (change4(att.world()), change4(att.body()));
                                for &pose in &poses {
                                    let got = pose.reexpress(att);
                                    let want = cw * pose.to_mat4() * cb.transpose();
                                    let got4 = got.to_mat4();
                                    let d = (0..4).flat_map(|c| (0..4).map(move |r| (c, r)))
                                        .map(|(c, r)| (got4.col(c)[r] - want.col(c)[r]).abs() as f64)
                                        .fold(0.0, f64::max);
                                    worst = worst.max(d);
                                    // The translation is moved exactly (a signed permutation).
                                    assert_eq!(got.translation(), want.w_axis.truncate());
                                    n += 1;
                                }
                            }
                        }
                    }
                }
                println!("measured {PREC} pose re-expression vs C_w T C_bᵀ: {worst:.2e} (max entry, {n} cases)");
                assert!(worst <= FRAMES, "{worst:e}");
            }

            #[test]
            fn enu_ned_and_ros_unity_poses() {
                // ENU ↔ NED as an operator: x and y swap, z flips; applying it twice is the
                // identity change, and the re-expressed transform moves re-expressed points.
                let c = Axes::ENU.to(Axes::NED);
                let pose = transform([0.1, 0.2, 0.3, 0.9], [10.0, 20.0, -5.0]);
                let ned = pose.reexpress_operator(c);
                assert_eq!(ned.translation(), V3::new(20.0, 10.0, 5.0));
                assert_eq!(ned.reexpress_operator(Axes::NED.to(Axes::ENU)), pose);
                let p = V3::new(1.0, -2.0, 0.5);
                let cp = |v: V3| V3::from_array(c.vector(v.to_array()));
                assert!(rel_dist(ned.transform_point(cp(p)), cp(pose.transform_point(p)), 25.0) <= 4.0 * EPS);
                // ROS (FLU in ENU) to Unity (Unity in Unity) and glTF (glTF in glTF): a pose
                // 1 east, 2 north, 3 up, facing east, in both.
                let ros = RigidTransform::from_components(V3::new(1.0, 2.0, 3.0), Rotation::IDENTITY).unwrap();
                let unity = ros.reexpress(Attitude::new(Axes::ENU, Axes::FLU, Axes::UNITY, Axes::UNITY).unwrap());
                assert_eq!(unity.translation(), V3::new(1.0, 3.0, 2.0)); // Unity: x east, y up, z north
                // The body's forward (ROS +x) is Unity's +z, facing east (+x in Unity).
                assert!(rel_dist(unity.transform_direction(V3::Z), V3::X, 1.0) <= 2.0 * EPS);
                let gltf = ros.reexpress(Attitude::new(Axes::ENU, Axes::FLU, Axes::GLTF, Axes::GLTF).unwrap());
                let east = V3::from_array(Axes::ENU.to(Axes::GLTF).vector([1.0, 0.0, 0.0]));
                assert_eq!(gltf.translation(), V3::from_array(Axes::ENU.to(Axes::GLTF).vector([1.0, 2.0, 3.0])));
                assert!(rel_dist(gltf.transform_direction(V3::Z), east, 1.0) <= 2.0 * EPS); // glTF front +z
                // Back again.
                let back = unity.reexpress(Attitude::new(Axes::UNITY, Axes::UNITY, Axes::ENU, Axes::FLU).unwrap());
                assert!(back.approx_eq(ros, 2.0 * R::EPSILON, 0.0));
            }

            #[test]
            fn mean_weights_and_translations() {
                let a = transform([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0]);
                let b = transform([0.0, 0.0, (0.2f64).sin(), (0.2f64).cos()], [3.0, 0.0, -6.0]);
                let m = RigidTransform::weighted_mean(&[a, b], &[2.0, 1.0]).unwrap();
                assert!(rel_dist(m.translation(), V3::new(1.0, 0.0, -2.0), 1.0) <= 2.0 * EPS);
                let r = Rotation::weighted_mean(&[a.rotation(), b.rotation()], &[2.0, 1.0]).unwrap();
                assert_eq!(m.rotation(), r);
                // A zero weight drops its transform.
                let m = RigidTransform::weighted_mean(&[a, b], &[0.0, 5.0]).unwrap();
                assert!(m.approx_eq(b, 4.0 * R::EPSILON, 4.0 * R::EPSILON));
                // Huge weights and translations do not overflow.
                let big = R::MAX / 2.0;
                let far = transform([0.0, 0.0, 0.0, 1.0], [big as f64, 0.0, 0.0]);
                let m = RigidTransform::weighted_mean(&[far, far], &[R::MAX, R::MAX]).unwrap();
                assert_eq!(m.translation().x, big);
            }

            #[test]
            fn error_messages_name_the_problem() {
                let e = Error::NotHomogeneous { deviation: 0.5 };
                assert_eq!(e.to_string(), "4x4 matrix is not homogeneous (last row off 0,0,0,1 by 5e-1)");
                let e = Error::NotUnitScale { deviation: 1.0 };
                assert_eq!(e.to_string(), "a rigid transform has no scale (scale off 1 by 1e0)");
            }
        }
    };
}

// Bounds at the measured worst cases (printed by the tests): exp(log T) against T, the path
// against the f64 path on the same inputs (in the f64 build: against itself, so only the
// angle measurement's and the dual quaternion round trip's rounding), pose re-expression
// against the matrix form.
rigid_tests!(f64_rigid, f64, f64, DVec3, DVec4, DQuat, DMat4, bounds {
    EXP_ROT = 4.0 * f64::EPSILON, EXP_TR = 4.0 * f64::EPSILON,
    F64_ROT = 1.0 * f64::EPSILON, F64_TR = 4.0 * f64::EPSILON, FRAMES = 2.0 * f64::EPSILON,
});
rigid_tests!(f32_rigid, f32, f32, Vec3, Vec4, Quat, Mat4, bounds {
    EXP_ROT = 4.0 * f32::EPSILON as f64, EXP_TR = 4.0 * f32::EPSILON as f64,
    F64_ROT = 5e-7, F64_TR = 3e-7, FRAMES = 2.0 * f32::EPSILON as f64,
});

#[cfg(feature = "serde")]
#[test]
fn serde_round_trips_as_a_ros_pose_and_validates() {
    use rot_core::{glam::Vec3, RigidTransform, Rotation};
    let t =
        RigidTransform::from_components(Vec3::new(1.0, -2.0, 3.5), Rotation::from_rotation_y(0.5))
            .unwrap();
    let json = serde_json::to_string(&t).unwrap();
    assert_eq!(
        serde_json::from_str::<[f32; 7]>(&json).unwrap(),
        t.to_pose_xyzw()
    );
    assert_eq!(serde_json::from_str::<RigidTransform>(&json).unwrap(), t);
    assert!(serde_json::from_str::<RigidTransform>("[0,0,0,0,0,0,0]").is_err());
    assert!(serde_json::from_str::<RigidTransform>("[0,0,0,0,0,0]").is_err());
    let scaled: RigidTransform = serde_json::from_str("[1,2,3,0,0,0,2]").unwrap();
    assert_eq!(
        scaled,
        RigidTransform::from_translation(Vec3::new(1.0, 2.0, 3.0)).unwrap()
    );
}
