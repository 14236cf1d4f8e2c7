//! [`RigidTransform`]: a pose, a rotation followed by a translation (`p ↦ R p + t`), and its
//! forms as components, 4x4 homogeneous matrices, ROS `[x, y, z, qx, qy, qz, qw]` poses and
//! glTF translation-rotation-scale.
//!
//! This file is compiled once per precision (see `lib.rs`). Dual quaternions are in
//! `dual_quat.rs`, exponential coordinates (and powers) in `exp_coords.rs`, interpolation and
//! means in `interp/`, re-expression between named frames in `frames/reexpress.rs`.

use core::ops::{Mul, MulAssign};

use super::kernels::matrix::matrix_times;
use super::matrix::to_f64;
use super::{Affine3, Mat3, Mat4, Quat, Real, Rotation, Vec3, Vec4};
use crate::Error;

/// A rigid transform (a proper rigid motion, a pose): the rotation `R` then the translation
/// `t`, so that a point `p` goes to `R p + t`.
///
/// As a pose it maps the coordinates of a point in the body (child) frame to its coordinates in
/// the world (parent) frame: `t` is where the body's origin is, `R` turns the body's axes into
/// the world's (as [`Rotation`] does for attitudes). Its 4x4 homogeneous matrix is
/// `[[R, t], [0, 0, 0, 1]]` ([`RigidTransform::to_mat4`]).
///
/// Transforms compose as their matrices do: `b * a` applies `a` first, then `b`
/// (`(b * a).transform_point(p) == b.transform_point(a.transform_point(p))`), as rotations do.
///
/// The rotation is a [`Rotation`] (unit by construction); the translation is finite when built
/// by a checked constructor (non-finite input is refused). Arithmetic on transforms is that of
/// vectors: compositions whose translations reach the largest finite value overflow to
/// infinity, as any vector sum would. [`PartialEq`] compares the stored quaternions and
/// translations; [`RigidTransform::approx_eq`] compares the motions (`q` and `−q` equal).
///
/// # Accuracy (measured, `tests/scipy_rigid.rs`, `tests/rigid.rs`)
///
/// Against scipy 1.17.1's `RigidTransform` on adversarial inputs (rotation angles 1e-15 ..
/// 1e-3 from 0 and from π, translations up to 1e12): matrices, inverse, apply, compose, dual
/// quaternions, exponential coordinates and the mean agree to 1.5e-15 in `f64` (rotation
/// entries absolute, translations relative to the inputs' scale); in `f32`, on the same
/// inputs, to 3.5e-7 (rotations) and 2.5e-7 (translations, relative). Compose and apply in
/// `f32` are within 1.6e-7 rad and 1.9e-7 (relative) of the `f64` path.
///
/// The memory layout is `#[repr(C)]`: the quaternion `[x, y, z, w]`, then the translation
/// `[x, y, z]` (with padding to the quaternion's alignment where glam aligns it).
///
/// ```
/// use rot_core::{glam::Vec3, RigidTransform, Rotation};
/// // A camera 2 m above the origin, turned a quarter turn about z.
/// let cam = RigidTransform::from_components(
///     Vec3::new(0.0, 0.0, 2.0),
///     Rotation::from_rotation_z(core::f32::consts::FRAC_PI_2),
/// )?;
/// let p = cam.transform_point(Vec3::X);                      // the camera's +x, in the world
/// assert!((p - Vec3::new(0.0, 1.0, 2.0)).length() < 1e-6);
/// assert!((cam.inverse_transform_point(p) - Vec3::X).length() < 1e-6);
/// assert!((cam.inverse() * cam).approx_eq(RigidTransform::IDENTITY, 1e-6, 1e-6));
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct RigidTransform {
    rotation: Rotation,
    translation: Vec3,
}

impl Default for RigidTransform {
    /// The identity transform.
    #[inline]
    fn default() -> RigidTransform {
        RigidTransform::IDENTITY
    }
}

impl RigidTransform {
    /// The identity: no rotation, no translation.
    pub const IDENTITY: RigidTransform = RigidTransform {
        rotation: Rotation::IDENTITY,
        translation: Vec3::ZERO,
    };

    /// The identity transform.
    #[inline]
    #[must_use]
    pub const fn identity() -> RigidTransform {
        RigidTransform::IDENTITY
    }

    /// The transform that rotates by `rotation`, then translates by `translation`
    /// (`p ↦ R p + t`; scipy's `from_components`, translation first in the argument list).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if a component of `translation` is NaN or infinite.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Error, RigidTransform, Rotation};
    /// let t = RigidTransform::from_components(Vec3::X, Rotation::from_rotation_y(0.5))?;
    /// assert_eq!(t.to_components(), (Vec3::X, Rotation::from_rotation_y(0.5)));
    /// assert_eq!(
    ///     RigidTransform::from_components(Vec3::NAN, Rotation::IDENTITY),
    ///     Err(Error::NonFinite)
    /// );
    /// # Ok::<(), Error>(())
    /// ```
    #[inline]
    pub fn from_components(translation: Vec3, rotation: Rotation) -> Result<RigidTransform, Error> {
        if !translation.is_finite() {
            return Err(Error::NonFinite);
        }
        Ok(RigidTransform::from_components_unchecked(
            translation,
            rotation,
        ))
    }

    /// As [`RigidTransform::from_components`] without the finiteness check: a non-finite
    /// translation gives non-finite points downstream (never a panic).
    #[inline]
    #[must_use]
    pub const fn from_components_unchecked(
        translation: Vec3,
        rotation: Rotation,
    ) -> RigidTransform {
        RigidTransform {
            rotation,
            translation,
        }
    }

    /// The pure rotation `p ↦ R p`.
    #[inline]
    #[must_use]
    pub const fn from_rotation(rotation: Rotation) -> RigidTransform {
        RigidTransform {
            rotation,
            translation: Vec3::ZERO,
        }
    }

    /// The pure translation `p ↦ p + t`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if a component is NaN or infinite.
    #[inline]
    pub fn from_translation(translation: Vec3) -> Result<RigidTransform, Error> {
        RigidTransform::from_components(translation, Rotation::IDENTITY)
    }

    /// The translation and the rotation, `(t, R)` (scipy's `as_components` order).
    #[inline]
    #[must_use]
    pub const fn to_components(self) -> (Vec3, Rotation) {
        (self.translation, self.rotation)
    }

    /// The rotation `R`.
    #[inline]
    #[must_use]
    pub const fn rotation(self) -> Rotation {
        self.rotation
    }

    /// The translation `t` (where the body's origin goes).
    #[inline]
    #[must_use]
    pub const fn translation(self) -> Vec3 {
        self.translation
    }

    /// The inverse transform `p ↦ Rᵀ (p − t)`: rotation `R⁻¹`, translation `−R⁻¹ t`.
    #[inline]
    #[must_use]
    pub fn inverse(self) -> RigidTransform {
        let r = self.rotation.inverse();
        RigidTransform {
            rotation: r,
            translation: -r.rotate(self.translation),
        }
    }

    /// The image of the point `p`: `R p + t` (scipy's `apply`).
    ///
    /// `R p` is [`Rotation::rotate`] (the matrix product, with its bound), then `t` is added.
    #[inline]
    #[must_use]
    pub fn transform_point(self, p: Vec3) -> Vec3 {
        self.rotate_point(p) + self.translation
    }

    /// `R p` as [`Rotation::rotate`] computes it, with its rare overflow path out of line.
    #[inline(always)]
    fn rotate_point(self, p: Vec3) -> Vec3 {
        match matrix_times(self.rotation.to_quat(), p) {
            (r, true) => r,
            _ => rotate_point_huge(self.rotation, p.x, p.y, p.z),
        }
    }

    /// The image of the direction (free vector) `v`: `R v`; translations do not move
    /// directions.
    #[inline]
    #[must_use]
    pub fn transform_direction(self, v: Vec3) -> Vec3 {
        self.rotation.rotate(v)
    }

    /// The point `p` taken back through the transform: `Rᵀ (p − t)` (scipy's
    /// `apply(inverse=True)`), equal to `self.inverse().transform_point(p)` to rounding.
    #[inline]
    #[must_use]
    pub fn inverse_transform_point(self, p: Vec3) -> Vec3 {
        self.rotation.inverse().rotate(p - self.translation)
    }

    /// True if `self` and `other` are the same motion to within `rotation_tolerance` radians
    /// (the angle between the rotations, `q` and `−q` equal) and `translation_tolerance` in the
    /// distance between the translations.
    #[inline]
    #[must_use]
    pub fn approx_eq(
        self,
        other: RigidTransform,
        rotation_tolerance: Real,
        translation_tolerance: Real,
    ) -> bool {
        self.rotation.approx_eq(other.rotation, rotation_tolerance)
            && (self.translation - other.translation).length() <= translation_tolerance
    }

    /// The transform of a 4x4 homogeneous matrix `[[R, t], [0, 0, 0, 1]]` (glam's, stored
    /// column-major: the translation is `w_axis`).
    ///
    /// The last row must be `(0, 0, 0, 1)` to within [`Rotation::ORTHONORMAL_TOLERANCE`] in each
    /// entry (a product of such matrices keeps it exactly); the upper-left 3x3 block is checked
    /// and converted as [`Rotation::from_matrix`] does (`max |MᵀM − I|` within the same
    /// tolerance, `det > 0`); the translation is taken as it is.
    ///
    /// # Errors
    /// [`Error::NonFinite`] (any of the 16 entries), [`Error::NotHomogeneous`] (the last row,
    /// with its largest deviation), or as [`Rotation::from_matrix`] ([`Error::NotOrthonormal`],
    /// [`Error::Reflection`]).
    ///
    /// ```
    /// use rot_core::{glam::{Mat4, Quat, Vec3}, Error, RigidTransform};
    /// let m = Mat4::from_rotation_translation(Quat::from_rotation_x(0.3), Vec3::new(1.0, 2.0, 3.0));
    /// let t = RigidTransform::from_mat4(m)?;
    /// assert_eq!(t.translation(), Vec3::new(1.0, 2.0, 3.0));
    /// assert!(t.to_mat4().abs_diff_eq(m, 1e-6));
    /// let mut projective = m;
    /// projective.z_axis.w = -1.0; // last row (0, 0, −1, 1)
    /// assert_eq!(RigidTransform::from_mat4(projective), Err(Error::NotHomogeneous { deviation: 1.0 }));
    /// # Ok::<(), Error>(())
    /// ```
    pub fn from_mat4(m: Mat4) -> Result<RigidTransform, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        let last_row = Vec4::new(m.x_axis.w, m.y_axis.w, m.z_axis.w, m.w_axis.w - 1.0);
        let deviation = last_row.abs().max_element();
        if deviation > Rotation::ORTHONORMAL_TOLERANCE {
            return Err(Error::NotHomogeneous {
                deviation: to_f64(deviation),
            });
        }
        let rotation = Rotation::from_matrix(Mat3::from_cols(
            m.x_axis.truncate(),
            m.y_axis.truncate(),
            m.z_axis.truncate(),
        ))?;
        Ok(RigidTransform {
            rotation,
            translation: m.w_axis.truncate(),
        })
    }

    /// The 4x4 homogeneous matrix `[[R, t], [0, 0, 0, 1]]` (glam's, column-major), with `R`
    /// as [`Rotation::to_matrix`] gives it. The last row is exactly `(0, 0, 0, 1)`.
    #[inline]
    #[must_use]
    pub fn to_mat4(self) -> Mat4 {
        let r = self.rotation.to_matrix();
        Mat4::from_cols(
            r.x_axis.extend(0.0),
            r.y_axis.extend(0.0),
            r.z_axis.extend(0.0),
            self.translation.extend(1.0),
        )
    }

    /// The transform of a 4x4 homogeneous matrix given as row-major rows (`rows[i][j]` is row
    /// `i`, column `j`; the translation is the last column), checked as
    /// [`RigidTransform::from_mat4`].
    ///
    /// # Errors
    /// As [`RigidTransform::from_mat4`].
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RigidTransform};
    /// // R_z(90°), then 5 along x, as written on paper.
    /// let t = RigidTransform::from_rows4([
    ///     [0.0, -1.0, 0.0, 5.0],
    ///     [1.0, 0.0, 0.0, 0.0],
    ///     [0.0, 0.0, 1.0, 0.0],
    ///     [0.0, 0.0, 0.0, 1.0],
    /// ])?;
    /// assert!((t.transform_point(Vec3::X) - Vec3::new(5.0, 1.0, 0.0)).length() < 1e-6);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    pub fn from_rows4(rows: [[Real; 4]; 4]) -> Result<RigidTransform, Error> {
        RigidTransform::from_mat4(Mat4::from_cols_array_2d(&rows).transpose())
    }

    /// The 4x4 homogeneous matrix as row-major rows (`rows[i][j]` is row `i`, column `j`).
    #[inline]
    #[must_use]
    pub fn to_rows4(self) -> [[Real; 4]; 4] {
        self.to_mat4().transpose().to_cols_array_2d()
    }

    /// The transform of a ROS-style pose `[x, y, z, qx, qy, qz, qw]` (`geometry_msgs/Pose`:
    /// the position, then the orientation quaternion scalar last), the quaternion normalised as
    /// [`Rotation::from_quat`] does.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite number, [`Error::ZeroNorm`] for a zero
    /// quaternion.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RigidTransform};
    /// let t = RigidTransform::from_pose_xyzw([1.0, 2.0, 3.0, 0.0, 0.0, 1.0, 1.0])?; // normalised
    /// assert!((t.transform_point(Vec3::X) - Vec3::new(1.0, 3.0, 3.0)).length() < 1e-6);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    pub fn from_pose_xyzw(pose: [Real; 7]) -> Result<RigidTransform, Error> {
        let [x, y, z, qx, qy, qz, qw] = pose;
        let rotation = Rotation::from_xyzw(qx, qy, qz, qw)?;
        RigidTransform::from_components(Vec3::new(x, y, z), rotation)
    }

    /// The pose as `[x, y, z, qx, qy, qz, qw]` (the stored quaternion, scalar last).
    #[inline]
    #[must_use]
    pub fn to_pose_xyzw(self) -> [Real; 7] {
        let [x, y, z] = self.translation.to_array();
        let [qx, qy, qz, qw] = self.rotation.to_xyzw();
        [x, y, z, qx, qy, qz, qw]
    }

    /// The transform of a pose `[x, y, z, qw, qx, qy, qz]` (the quaternion scalar first),
    /// checked and normalised as [`RigidTransform::from_pose_xyzw`].
    ///
    /// # Errors
    /// As [`RigidTransform::from_pose_xyzw`].
    #[inline]
    pub fn from_pose_wxyz(pose: [Real; 7]) -> Result<RigidTransform, Error> {
        let [x, y, z, qw, qx, qy, qz] = pose;
        RigidTransform::from_pose_xyzw([x, y, z, qx, qy, qz, qw])
    }

    /// The pose as `[x, y, z, qw, qx, qy, qz]` (the stored quaternion, scalar first).
    #[inline]
    #[must_use]
    pub fn to_pose_wxyz(self) -> [Real; 7] {
        let [x, y, z, qx, qy, qz, qw] = self.to_pose_xyzw();
        [x, y, z, qw, qx, qy, qz]
    }

    /// The transform of a glTF node's `translation`, `rotation` (a quaternion `[x, y, z, w]`,
    /// normalised as [`Rotation::from_quat`] does) and `scale`, which must be `[1, 1, 1]` to
    /// within [`Rotation::ORTHONORMAL_TOLERANCE`] per component: a rigid transform has no
    /// scale, and rot refuses one rather than drop it. (A glTF `matrix` is column-major:
    /// `Mat4::from_cols_array`, then [`RigidTransform::from_mat4`].)
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite number, [`Error::ZeroNorm`] for a zero
    /// quaternion, [`Error::NotUnitScale`] (with the largest `|sᵢ − 1|`) for any other scale,
    /// a mirroring one included.
    ///
    /// ```
    /// use rot_core::{Error, RigidTransform};
    /// let node = RigidTransform::from_gltf_trs([0.0, 1.5, 0.0], [0.0, 0.0, 0.0, 1.0], [1.0; 3])?;
    /// assert_eq!(node.to_gltf_trs(), ([0.0, 1.5, 0.0], [0.0, 0.0, 0.0, 1.0], [1.0; 3]));
    /// let scaled = RigidTransform::from_gltf_trs([0.0; 3], [0.0, 0.0, 0.0, 1.0], [2.0, 1.0, 1.0]);
    /// assert_eq!(scaled, Err(Error::NotUnitScale { deviation: 1.0 }));
    /// # Ok::<(), Error>(())
    /// ```
    pub fn from_gltf_trs(
        translation: [Real; 3],
        rotation: [Real; 4],
        scale: [Real; 3],
    ) -> Result<RigidTransform, Error> {
        let s = Vec3::from_array(scale);
        if !s.is_finite() {
            return Err(Error::NonFinite);
        }
        let deviation = (s - Vec3::ONE).abs().max_element();
        if deviation > Rotation::ORTHONORMAL_TOLERANCE {
            return Err(Error::NotUnitScale {
                deviation: to_f64(deviation),
            });
        }
        let r = Rotation::from_quat(Quat::from_array(rotation))?;
        RigidTransform::from_components(Vec3::from_array(translation), r)
    }

    /// The glTF node properties `(translation, rotation [x, y, z, w], scale)` of this
    /// transform; the scale is `[1, 1, 1]` and the rotation the stored quaternion.
    #[inline]
    #[must_use]
    pub fn to_gltf_trs(self) -> ([Real; 3], [Real; 4], [Real; 3]) {
        (
            self.translation.to_array(),
            self.rotation.to_xyzw(),
            [1.0; 3],
        )
    }
}

impl RigidTransform {
    /// The transform as glam's affine type (`Affine3A` in `f32`, `DAffine3` in `f64`): the
    /// matrix of [`Rotation::to_matrix`] and the translation, stored, so that each
    /// `transform_point3` on it is 9 multiply-adds and 3 additions.
    ///
    /// For one transform applied to many points one at a time: convert once, then apply
    /// (equal to [`RigidTransform::transform_point`] to rounding, which forms the matrix from
    /// the quaternion at every call). Slices of points go through `batch::transform_points_one`,
    /// which does the same in SIMD lanes.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RigidTransform, Rotation};
    /// let t = RigidTransform::from_components(Vec3::X, Rotation::from_rotation_z(0.3))?;
    /// let a = t.to_affine();
    /// let p = Vec3::new(1.0, 2.0, 3.0);
    /// assert!((a.transform_point3(p) - t.transform_point(p)).length() < 1e-6);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn to_affine(self) -> Affine3 {
        Affine3::from_mat3_translation(self.rotation.to_matrix(), self.translation)
    }
}

/// `R p` for a point whose matrix product overflowed (huge or non-finite):
/// [`Rotation::rotate`], which retries on `p/4`. Out of line, since it is rare, and
/// given the point's components as scalars: a `Vec3` argument would be copied to the stack in
/// 8- and 4-byte pieces, from which the common path would then read it back in vector loads
/// that the core cannot forward from those stores.
#[cold]
#[inline(never)]
fn rotate_point_huge(r: Rotation, x: Real, y: Real, z: Real) -> Vec3 {
    r.rotate(Vec3::new(x, y, z))
}

impl Mul for RigidTransform {
    type Output = RigidTransform;
    /// Composition: `b * a` applies `a` first, then `b`: rotation `R_b R_a` (the quaternion
    /// product), translation `R_b t_a + t_b` (the product of the homogeneous matrices), with
    /// `R_b t_a` as [`Rotation::rotate`] computes it.
    #[inline]
    fn mul(self, rhs: RigidTransform) -> RigidTransform {
        RigidTransform {
            rotation: self.rotation * rhs.rotation,
            translation: self.rotate_point(rhs.translation) + self.translation,
        }
    }
}

impl MulAssign for RigidTransform {
    /// `self = self * rhs` (`rhs` applied first).
    #[inline]
    fn mul_assign(&mut self, rhs: RigidTransform) {
        *self = *self * rhs;
    }
}

impl From<Rotation> for RigidTransform {
    /// The pure rotation ([`RigidTransform::from_rotation`]).
    #[inline]
    fn from(r: Rotation) -> RigidTransform {
        RigidTransform::from_rotation(r)
    }
}

impl From<RigidTransform> for Mat4 {
    /// The homogeneous matrix ([`RigidTransform::to_mat4`]).
    #[inline]
    fn from(t: RigidTransform) -> Mat4 {
        t.to_mat4()
    }
}

impl TryFrom<Mat4> for RigidTransform {
    type Error = Error;
    /// As [`RigidTransform::from_mat4`].
    #[inline]
    fn try_from(m: Mat4) -> Result<RigidTransform, Error> {
        RigidTransform::from_mat4(m)
    }
}

#[cfg(feature = "serde")]
impl serde::Serialize for RigidTransform {
    /// Serialises as the pose `[x, y, z, qx, qy, qz, qw]` ([`RigidTransform::to_pose_xyzw`]).
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.to_pose_xyzw().serialize(s)
    }
}

#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for RigidTransform {
    /// Reads `[x, y, z, qx, qy, qz, qw]` and checks it as [`RigidTransform::from_pose_xyzw`]
    /// (the quaternion normalised; non-finite numbers and a zero quaternion are an error).
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<RigidTransform, D::Error> {
        let pose = <[Real; 7]>::deserialize(d)?;
        RigidTransform::from_pose_xyzw(pose).map_err(serde::de::Error::custom)
    }
}
