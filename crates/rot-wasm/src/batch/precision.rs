//! [`Precision`]: what the batch code needs of `f32` and `f64`, so that it is written once for
//! both. The two impls come from one macro over rot-core's modules of each precision: every
//! method forwards to rot-core (`rot_core::batch` or `rot_core::f64::batch`, and
//! `rot_core::batch::fused::f32` or `…::f64`), whose kernels run in SIMD lanes.

use std::thread::LocalKey;

use rot_core::{Convention, Error};

use crate::buffers::{Buffers, BUF32, BUF64};
use crate::error::Fail;
use crate::rigid::Apply;

/// A precision of the batch functions (`f32` for a JS `Float32Array`, `f64` for a
/// `Float64Array`): its batch buffers and rot-core's kernels for it, over flat slices (4
/// numbers per quaternion `[x, y, z, w]`, 3 per vector or Euler triple, 9 per matrix).
///
/// The `fused_*` kernels check the inputs' quaternions (or angles) in their own pass and
/// return `Ok(true)` when every one passes, as `rot_core::batch::fused` documents; the others
/// assume unit quaternions. All refuse slices whose lengths do not fit.
pub(crate) trait Precision: Copy + Default + 'static {
    /// The identity quaternion `[0, 0, 0, 1]`.
    const IDENTITY: [Self; 4];
    /// This precision's batch buffers.
    fn buffers() -> &'static LocalKey<Buffers<Self>>;
    /// `t` in this precision (rounded to nearest for `f32`).
    fn from_f64(t: f64) -> Self;
    /// Neither infinite nor NaN.
    fn is_finite(self) -> bool;

    /// `fused::all_unit`: whether every quaternion is unit by `from_quat`'s rule (kept bit for bit).
    fn all_unit(q: &[Self], scalar_first: bool) -> Result<bool, Error>;
    /// `batch::normalize` (as `Rotation::from_quat`), returning how many it refused.
    fn normalize(q: &[Self], out: &mut [Self]) -> Result<usize, Error>;
    /// `Rotation::from_xyzw`'s refusal of the quaternion `q`, if any.
    fn check_quat(q: [Self; 4]) -> Result<(), Error>;

    /// `fused::euler_to_quat`: Euler angles → quaternions, `Ok(true)` if every angle is finite.
    fn fused_euler_to_quat(
        conv: Convention,
        angles: &[Self],
        out: &mut [Self],
        degrees: bool,
    ) -> Result<bool, Error>;
    /// `fused::quat_to_euler`: quaternions → canonical Euler angles.
    fn fused_quat_to_euler(
        conv: Convention,
        q: &[Self],
        out: &mut [Self],
        degrees: bool,
    ) -> Result<bool, Error>;
    /// `fused::quat_to_mat3`: quaternions → 3x3 matrices.
    fn fused_quat_to_mat3(q: &[Self], out: &mut [Self], column_major: bool) -> Result<bool, Error>;
    /// `fused::quat_mul`: the products `a[i] · b[i]`.
    fn fused_quat_mul(a: &[Self], b: &[Self], out: &mut [Self]) -> Result<bool, Error>;
    /// `fused::slerp`: short-way slerp of the pairs at `t`.
    fn fused_slerp(a: &[Self], b: &[Self], t: Self, out: &mut [Self]) -> Result<bool, Error>;

    /// `batch::rotate`: `q[i] v[i]`.
    fn rotate(q: &[Self], v: &[Self], out: &mut [Self]) -> Result<(), Error>;
    /// `batch::rotate_one`: `q v[i]`.
    fn rotate_one(q: [Self; 4], v: &[Self], out: &mut [Self]) -> Result<(), Error>;
    /// `Rotation::slerp` of one pair.
    fn slerp_one(a: [Self; 4], b: [Self; 4], t: Self) -> [Self; 4];
    /// `Rotation::from_matrix` of one matrix (9 numbers, row-major unless `column_major`):
    /// its quaternion `[x, y, z, w]`.
    fn quat_from_matrix(m: [Self; 9], column_major: bool) -> Result<[Self; 4], Error>;
    /// Rigid transforms (ROS poses, 7 numbers each, one or `n`) applied to `n` vectors (3
    /// numbers each, one or `n`), per element: `rigid.rs`'s `apply_poses`.
    fn apply_poses(
        poses: &[Self],
        points: &[Self],
        n: usize,
        out: &mut [Self],
        scalar_first: bool,
        mode: Apply,
    ) -> Result<(), Fail>;
}

macro_rules! precision {
    ($p:ident, $buffers:ident) => {
        const _: () = {
            /// The rotation of a unit quaternion `[x, y, z, w]`.
            fn rotation(q: [$p; 4]) -> rot_core::$p::Rotation {
                rot_core::$p::Rotation::from_quat_unchecked(rot_core::$p::Quat::from_array(q))
            }

            impl Precision for $p {
                const IDENTITY: [$p; 4] = [0.0, 0.0, 0.0, 1.0];

                fn buffers() -> &'static LocalKey<Buffers<$p>> {
                    &$buffers
                }

                #[allow(clippy::unnecessary_cast)]
                fn from_f64(t: f64) -> $p {
                    t as $p
                }

                fn is_finite(self) -> bool {
                    <$p>::is_finite(self)
                }

                fn all_unit(q: &[$p], scalar_first: bool) -> Result<bool, Error> {
                    rot_core::batch::fused::$p::all_unit(q, scalar_first)
                }

                fn normalize(q: &[$p], out: &mut [$p]) -> Result<usize, Error> {
                    rot_core::$p::batch::normalize(q, out)
                }

                fn check_quat([x, y, z, w]: [$p; 4]) -> Result<(), Error> {
                    rot_core::$p::Rotation::from_xyzw(x, y, z, w).map(|_| ())
                }

                fn fused_euler_to_quat(
                    conv: Convention,
                    angles: &[$p],
                    out: &mut [$p],
                    degrees: bool,
                ) -> Result<bool, Error> {
                    rot_core::batch::fused::$p::euler_to_quat(conv, angles, out, degrees)
                }

                fn fused_quat_to_euler(
                    conv: Convention,
                    q: &[$p],
                    out: &mut [$p],
                    degrees: bool,
                ) -> Result<bool, Error> {
                    rot_core::batch::fused::$p::quat_to_euler(conv, q, out, degrees)
                }

                fn fused_quat_to_mat3(
                    q: &[$p],
                    out: &mut [$p],
                    column_major: bool,
                ) -> Result<bool, Error> {
                    rot_core::batch::fused::$p::quat_to_mat3(q, out, column_major)
                }

                fn fused_quat_mul(a: &[$p], b: &[$p], out: &mut [$p]) -> Result<bool, Error> {
                    rot_core::batch::fused::$p::quat_mul(a, b, out)
                }

                fn fused_slerp(a: &[$p], b: &[$p], t: $p, out: &mut [$p]) -> Result<bool, Error> {
                    rot_core::batch::fused::$p::slerp(a, b, t, out)
                }

                fn rotate(q: &[$p], v: &[$p], out: &mut [$p]) -> Result<(), Error> {
                    rot_core::$p::batch::rotate(q, v, out)
                }

                fn rotate_one(q: [$p; 4], v: &[$p], out: &mut [$p]) -> Result<(), Error> {
                    rot_core::$p::batch::rotate_one(rotation(q), v, out)
                }

                fn slerp_one(a: [$p; 4], b: [$p; 4], t: $p) -> [$p; 4] {
                    rotation(a).slerp(rotation(b), t).to_xyzw()
                }

                fn quat_from_matrix(m: [$p; 9], column_major: bool) -> Result<[$p; 4], Error> {
                    let m = rot_core::$p::Mat3::from_cols_array(&m);
                    let m = if column_major { m } else { m.transpose() };
                    rot_core::$p::Rotation::from_matrix(m).map(|r| r.to_xyzw())
                }

                fn apply_poses(
                    poses: &[$p],
                    points: &[$p],
                    n: usize,
                    out: &mut [$p],
                    scalar_first: bool,
                    mode: Apply,
                ) -> Result<(), Fail> {
                    crate::rigid::$p::apply_poses(poses, points, n, out, scalar_first, mode)
                }
            }
        };
    };
}
precision!(f32, BUF32);
precision!(f64, BUF64);
