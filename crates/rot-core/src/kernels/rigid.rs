//! Rigid-transform kernels: a pose applied to a point, the product of two poses, and a stored
//! 3x4 matrix applied to a point, in scalars or SIMD lanes (the batch kernels of `batch/ops.rs`).
//!
//! A pose in lanes is the 7 values `[x, y, z, qx, qy, qz, qw]` (translation, then the unit
//! quaternion scalar last: ROS's `geometry_msgs/Pose` order, `RigidTransform::to_pose_xyzw`).

use super::quat::{quat_mul_lanes, rotate_lanes};
use crate::simd::Lanes;

/// The quaternion `[qx, qy, qz, qw]` of a pose.
#[inline(always)]
fn quat_of<L: Copy>(pose: [L; 7]) -> [L; 4] {
    [pose[3], pose[4], pose[5], pose[6]]
}

/// `R p + t` for the pose `(t, q)`, with `R p` as [`rotate_lanes`] computes it
/// (`p + w·u' + u × u'`, `u' = 2 u × p`, 15 multiply-adds), then 3 additions.
#[inline(always)]
pub(crate) fn transform_point_lanes<L: Lanes>(pose: [L; 7], p: [L; 3]) -> [L; 3] {
    let r = rotate_lanes(quat_of(pose), p);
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
pub(crate) fn compose_lanes<L: Lanes>(a: [L; 7], b: [L; 7]) -> [L; 7] {
    let qa = quat_of(a);
    let [x, y, z] = transform_point_lanes(a, [b[0], b[1], b[2]]);
    let [qx, qy, qz, qw] = quat_mul_lanes(qa, quat_of(b));
    [x, y, z, qx, qy, qz, qw]
}
