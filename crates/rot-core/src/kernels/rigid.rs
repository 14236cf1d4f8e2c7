//! Rigid-transform kernels: a pose applied to a point, the product of two poses, and a stored
//! 3x4 matrix applied to a point, in scalars or SIMD lanes (the batch kernels of `batch/ops.rs`).
//!
//! A pose in lanes is the 7 values `[x, y, z, qx, qy, qz, qw]` (translation, then the unit
//! quaternion scalar last: ROS's `geometry_msgs/Pose` order, `RigidTransform::to_pose_xyzw`).
//!
//! The rotation of a point is the quaternion form `v + k (w c + u × c)` with `c = u × v` and
//! `k = 2/|q|²` taken to first order as `2(2 − |q|²)` (exactly 2 for an exactly unit
//! quaternion), which is `q v q* / |q|²` for `q = (u, w)`: the stored quaternion's norm error
//! (a few ulp) stays out of the result, as it does in `rows_of_quat`. Every partial sum is
//! bounded by `2|v|`. Derivation: `docs/derivations.md#rotating-a-point-by-the-quaternion`.

use super::quat::{cross3, dot4, quat_mul_lanes};
use super::Real;
use crate::simd::Lanes;

/// The quaternion `[qx, qy, qz, qw]` of a pose.
#[inline(always)]
fn quat_of<L: Copy>(pose: [L; 7]) -> [L; 4] {
    [pose[3], pose[4], pose[5], pose[6]]
}

/// `R v` for the quaternion `q = (u, w)` (unit to a few ulp) as `k (w c + u × c) + v`,
/// `c = u × v`, `k = 2(2 − |q|²)` (see the module documentation): 6 products and 6
/// multiply-adds for the two cross products, 4 for `|q|²`, 6 more for the result.
#[inline(always)]
pub(crate) fn rotate_point_lanes<L: Lanes<Elem = Real>>(q: [L; 4], v: [L; 3]) -> [L; 3] {
    let [x, y, z, w] = q;
    let u = [x, y, z];
    let inv = L::splat(2.0) - dot4(q, q);
    let k = inv + inv;
    let c = cross3(u, v);
    let uc = cross3(u, c);
    [
        k.mul_add(w.mul_add(c[0], uc[0]), v[0]),
        k.mul_add(w.mul_add(c[1], uc[1]), v[1]),
        k.mul_add(w.mul_add(c[2], uc[2]), v[2]),
    ]
}

/// `R p + t` for the pose `(t, q)`, with `R p` as [`rotate_point_lanes`] computes it, then 3
/// additions.
#[inline(always)]
pub(crate) fn transform_point_lanes<L: Lanes<Elem = Real>>(pose: [L; 7], p: [L; 3]) -> [L; 3] {
    let r = rotate_point_lanes(quat_of(pose), p);
    [r[0] + pose[0], r[1] + pose[1], r[2] + pose[2]]
}

/// `M p + t` for the row-major 3x3 matrix `rows` (a rotation's, computed once for many points)
/// and the translation `t`: each row as `m₀ x + (m₁ y + (m₂ z + t))`, 9 multiply-adds.
#[inline(always)]
pub(crate) fn affine_point_lanes<L: Lanes>(rows: [L; 9], t: [L; 3], p: [L; 3]) -> [L; 3] {
    let [m00, m01, m02, m10, m11, m12, m20, m21, m22] = rows;
    let [x, y, z] = p;
    [
        m00.mul_add(x, m01.mul_add(y, m02.mul_add(z, t[0]))),
        m10.mul_add(x, m11.mul_add(y, m12.mul_add(z, t[1]))),
        m20.mul_add(x, m21.mul_add(y, m22.mul_add(z, t[2]))),
    ]
}

/// The pose of `a · b` (`b` applied first): rotation `q_a q_b` (the Hamilton product), translation
/// `R_a t_b + t_a` (the product of the homogeneous matrices).
#[inline(always)]
pub(crate) fn compose_lanes<L: Lanes<Elem = Real>>(a: [L; 7], b: [L; 7]) -> [L; 7] {
    let qa = quat_of(a);
    let [x, y, z] = transform_point_lanes(a, [b[0], b[1], b[2]]);
    let [qx, qy, qz, qw] = quat_mul_lanes(qa, quat_of(b));
    [x, y, z, qx, qy, qz, qw]
}
