//! [`Rotation`]: a unit quaternion, the type that ties every representation together.
//!
//! This file is compiled once per precision (see `lib.rs`); `Real`, `Quat`, `Vec3` are `f32`,
//! `Quat`, `Vec3` at the crate root and `f64`, `DQuat`, `DVec3` under [`crate::f64`](mod@crate::f64).

use core::ops::{Mul, MulAssign, Neg};

use super::kernels::matrix::matrix_times;
use super::kernels::norm::{length3_small, normalize3_robust, normalize_robust};
use super::kernels::quat::non_canonical;
use super::{Quat, Real, Vec3, Vec4};
use crate::math;
use crate::Error;

/// A rotation of 3D space, stored as a unit quaternion (Hamilton, `[x, y, z, w]` in memory).
///
/// `#[repr(transparent)]` over glam's quaternion, so it costs nothing and converts for free.
/// The quaternion is unit by construction: checked constructors normalise or refuse their input
/// (`Result`), and `*_unchecked` constructors state what they assume. `q` and `−q` are the same
/// rotation; [`PartialEq`] compares the stored quaternions, [`Rotation::approx_eq`] compares
/// rotations.
///
/// Rotations are active (`v' = R v`) and compose like matrices: `b * a` applies `a` first.
///
/// ```
/// use rot_core::{glam::Vec3, Rotation};
/// let quarter_turn_z = Rotation::from_rotation_z(core::f32::consts::FRAC_PI_2);
/// let v = quarter_turn_z * Vec3::X;
/// assert!((v - Vec3::Y).length() < 1e-7);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Rotation(Quat);

impl Default for Rotation {
    /// The identity rotation.
    #[inline]
    fn default() -> Rotation {
        Rotation::IDENTITY
    }
}

impl Rotation {
    /// The identity rotation (quaternion `[0, 0, 0, 1]`).
    pub const IDENTITY: Rotation = Rotation(Quat::IDENTITY);

    /// The largest deviation `max |MᵀM − I|` that [`Rotation::from_matrix`] accepts
    /// (`1e-5` in `f32`, `1e-6` in `f64`).
    pub const ORTHONORMAL_TOLERANCE: Real = public_value!(ORTHONORMAL_TOLERANCE);

    /// The largest deviation of lengths from 1 and of mutual dot products from 0 that
    /// [`Rotation::from_basis`] accepts (`1e-5` in `f32`, `1e-6` in `f64`).
    pub const BASIS_TOLERANCE: Real = public_value!(BASIS_TOLERANCE);

    /// The identity rotation.
    #[inline]
    #[must_use]
    pub const fn identity() -> Rotation {
        Rotation::IDENTITY
    }

    /// The rotation of the quaternion `q`, normalised (as scipy does).
    ///
    /// Robust for huge and subnormal components (they are scaled before the norm is taken).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if a component is NaN or infinite, [`Error::ZeroNorm`] if `q` is 0.
    ///
    /// ```
    /// use rot_core::{glam::Quat, Error, Rotation};
    /// let r = Rotation::from_quat(Quat::from_xyzw(0.0, 0.0, 2.0, 2.0)).unwrap();
    /// assert!((r.angle() - core::f32::consts::FRAC_PI_2).abs() < 1e-6);
    /// assert_eq!(Rotation::from_quat(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)), Err(Error::ZeroNorm));
    /// ```
    #[inline]
    pub fn from_quat(q: Quat) -> Result<Rotation, Error> {
        normalize_robust(Vec4::from(q)).map(|v| Rotation(Quat::from_vec4(v)))
    }

    /// The rotation of the quaternion `[x, y, z, w]` (scalar last), normalised.
    ///
    /// # Errors
    /// As [`Rotation::from_quat`].
    #[inline]
    pub fn from_xyzw(x: Real, y: Real, z: Real, w: Real) -> Result<Rotation, Error> {
        Rotation::from_quat(Quat::from_xyzw(x, y, z, w))
    }

    /// The rotation of the quaternion `w + xi + yj + zk` given scalar first, normalised.
    ///
    /// # Errors
    /// As [`Rotation::from_quat`].
    #[inline]
    pub fn from_wxyz(w: Real, x: Real, y: Real, z: Real) -> Result<Rotation, Error> {
        Rotation::from_quat(Quat::from_xyzw(x, y, z, w))
    }

    /// Wraps `q` without checking. Assumes `q` is finite and unit length (to within a few
    /// ulp); anything else gives meaningless (but never unsafe) results downstream.
    #[inline]
    #[must_use]
    pub const fn from_quat_unchecked(q: Quat) -> Rotation {
        Rotation(q)
    }

    /// The unit quaternion.
    #[inline]
    #[must_use]
    pub const fn to_quat(self) -> Quat {
        self.0
    }

    /// The quaternion as `[x, y, z, w]` (scalar last, glam's and scipy's default order).
    #[inline]
    #[must_use]
    pub fn to_xyzw(self) -> [Real; 4] {
        self.0.to_array()
    }

    /// The quaternion as `[w, x, y, z]` (scalar first).
    #[inline]
    #[must_use]
    pub fn to_wxyz(self) -> [Real; 4] {
        let [x, y, z, w] = self.0.to_array();
        [w, x, y, z]
    }

    /// The same rotation with the quaternion in canonical form: `w > 0`, or for `w = 0` the
    /// first non-zero of `x, y, z` positive (scipy's rule). `q` and `−q` map to one value.
    #[inline]
    #[must_use]
    pub fn canonical(self) -> Rotation {
        if non_canonical::<Real>(self.0.to_array()) {
            -self
        } else {
            self
        }
    }

    /// The inverse rotation (the conjugate quaternion): `r.inverse() * r` is the identity.
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Rotation {
        Rotation(self.0.conjugate())
    }

    /// The rotation angle in `[0, π]`, computed as `2·atan2(|v|, |w|)`, accurate for tiny and
    /// near-half-turn angles alike (relative error ≤ 1 ulp measured, down to angles of 1e-30 in
    /// f32: `tests/rotation.rs`).
    #[inline]
    #[must_use]
    pub fn angle(self) -> Real {
        let q = self.0;
        2.0 * math::atan2(length3_small(q.xyz()), math::abs(q.w))
    }

    /// The angle in `[0, π]` of the rotation between `self` and `other` (the angle of
    /// `self.inverse() * other`, equal to that of `other * self.inverse()`).
    ///
    /// Computed as `2·atan2(|d_xyz|, |d_w|)` with `d = self⁻¹·other`: accurate for tiny angles
    /// (no `acos` of a dot product, which loses half the digits there) and insensitive to the
    /// last-bit norm errors of its inputs, since `atan2` sees only the ratio.
    #[inline]
    #[must_use]
    pub fn angle_to(self, other: Rotation) -> Real {
        (self.inverse() * other).angle()
    }

    /// True if `self` and `other` are the same rotation to within `tolerance` radians
    /// (`q` and `−q` are equal).
    #[inline]
    #[must_use]
    pub fn approx_eq(self, other: Rotation, tolerance: Real) -> bool {
        self.angle_to(other) <= tolerance
    }

    /// The rotation by `angle` radians about +x (right-handed: +y turns toward +z).
    #[inline]
    #[must_use]
    pub fn from_rotation_x(angle: Real) -> Rotation {
        let (s, c) = math::sin_cos(0.5 * angle);
        Rotation(Quat::from_xyzw(s, 0.0, 0.0, c))
    }

    /// The rotation by `angle` radians about +y (right-handed: +z turns toward +x).
    #[inline]
    #[must_use]
    pub fn from_rotation_y(angle: Real) -> Rotation {
        let (s, c) = math::sin_cos(0.5 * angle);
        Rotation(Quat::from_xyzw(0.0, s, 0.0, c))
    }

    /// The rotation by `angle` radians about +z (right-handed: +x turns toward +y).
    #[inline]
    #[must_use]
    pub fn from_rotation_z(angle: Real) -> Rotation {
        let (s, c) = math::sin_cos(0.5 * angle);
        Rotation(Quat::from_xyzw(0.0, 0.0, s, c))
    }

    /// The smallest rotation that turns the direction of `from` onto the direction of `to`.
    ///
    /// The vectors need not be unit. For antiparallel vectors the half turn is about an axis
    /// perpendicular to `from` (any such axis is a smallest rotation; this one is chosen
    /// deterministically).
    ///
    /// Computed on unit vectors `a, b` from the half-way vector `h = a + b` as the normalised
    /// `(a × h, |h|²/2)` (equal to `(a × b, 1 + a·b)`), which stays accurate near 180° where
    /// `a × b` and `1 + a·b` cancel: the residual `|R a − b|` measured ≤ 4e-7 in f32, ≤ 8e-16 in
    /// f64 (`tests/rotation.rs`).
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] if either vector is zero, [`Error::NonFinite`] if not finite.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let r = Rotation::from_rotation_arc(Vec3::X, Vec3::new(0.0, 2.0, 0.0)).unwrap();
    /// assert!((r * Vec3::X - Vec3::Y).length() < 1e-6);
    /// let flip = Rotation::from_rotation_arc(Vec3::Z, -Vec3::Z).unwrap();
    /// assert!((flip * Vec3::Z + Vec3::Z).length() < 1e-6);
    /// ```
    pub fn from_rotation_arc(from: Vec3, to: Vec3) -> Result<Rotation, Error> {
        let (a, _) = normalize3_robust(from)?;
        let (b, _) = normalize3_robust(to)?;
        // With the half-way vector h = a + b (|h| = 2cos(θ/2)), the rotation is the unnormalised
        // quaternion (a × h, |h|²/2) = (a × b, 1 + a·b). Formed from h, both parts keep their
        // relative accuracy near 180°: a sum of two floats is correctly rounded, whereas a × b
        // and 1 + a·b cancel there (the axis of a × b tilts off a by ε/|a + b|).
        let sum = a + b;
        let w = 0.5 * sum.length_squared();
        let xyz = a.cross(sum);
        let q = Vec4::new(xyz.x, xyz.y, xyz.z, w);
        // At (or within rounding of) 180° both parts vanish; pick a perpendicular axis.
        if w <= Real::EPSILON * Real::EPSILON {
            let axis = a.any_orthonormal_vector();
            return Ok(Rotation(Quat::from_xyzw(axis.x, axis.y, axis.z, 0.0)));
        }
        normalize_robust(q).map(|v| Rotation(Quat::from_vec4(v)))
    }

    /// Rotates the vector `v` (`R v`). Same as `self * v`.
    ///
    /// Computed as the product with the rotation matrix, `M v` ([`Rotation::to_matrix`]; in
    /// `f32` from the matrix's parts without assembling it). `M` depends on the rotation alone,
    /// so a loop that turns many vectors by one rotation computes it once, and `M` keeps the
    /// stored quaternion's norm error out of the result: in `f32` within 2.0e-7·|v| of the exact
    /// rotation of the stored quaternion (`tests/matrix.rs`, `f32_rotate_against_f64`). Finite
    /// for every finite `v` whose length is finite (no intermediate overflows).
    /// Derivation: `docs/derivations.md#rotating-a-vector-by-the-matrix`.
    #[inline]
    #[must_use]
    pub fn rotate(self, v: Vec3) -> Vec3 {
        match matrix_times(self.0, v) {
            (r, true) => r,
            // Overflowed (or non-finite input): the same product on v/4, scaled back.
            _ => matrix_times(self.0, v * 0.25).0 * 4.0,
        }
    }
}

impl Mul for Rotation {
    type Output = Rotation;
    /// Composition: `b * a` applies `a` first, then `b` (as matrices do).
    #[inline]
    fn mul(self, rhs: Rotation) -> Rotation {
        Rotation(self.0 * rhs.0)
    }
}

impl MulAssign for Rotation {
    /// `self = self * rhs` (`rhs` applied first).
    #[inline]
    fn mul_assign(&mut self, rhs: Rotation) {
        *self = *self * rhs;
    }
}

impl Mul<Vec3> for Rotation {
    type Output = Vec3;
    /// Rotates a vector: `r * v` is `R v` ([`Rotation::rotate`]).
    #[inline]
    fn mul(self, v: Vec3) -> Vec3 {
        self.rotate(v)
    }
}

impl Neg for Rotation {
    type Output = Rotation;
    /// The negated quaternion: the same rotation, the other hemisphere.
    #[inline]
    fn neg(self) -> Rotation {
        Rotation(-self.0)
    }
}

impl From<Rotation> for Quat {
    /// The unit quaternion.
    #[inline]
    fn from(r: Rotation) -> Quat {
        r.0
    }
}

impl TryFrom<Quat> for Rotation {
    type Error = Error;
    /// As [`Rotation::from_quat`]: normalises, refuses zero and non-finite quaternions.
    #[inline]
    fn try_from(q: Quat) -> Result<Rotation, Error> {
        Rotation::from_quat(q)
    }
}

impl AsRef<Quat> for Rotation {
    #[inline]
    fn as_ref(&self) -> &Quat {
        &self.0
    }
}

#[cfg(feature = "mint")]
impl From<Rotation> for mint::Quaternion<Real> {
    #[inline]
    fn from(r: Rotation) -> mint::Quaternion<Real> {
        r.0.into()
    }
}

#[cfg(feature = "mint")]
impl TryFrom<mint::Quaternion<Real>> for Rotation {
    type Error = Error;
    /// As [`Rotation::from_quat`].
    #[inline]
    fn try_from(q: mint::Quaternion<Real>) -> Result<Rotation, Error> {
        Rotation::from_quat(q.into())
    }
}

// SAFETY: `Rotation` is `repr(transparent)` over glam's quaternion, which is plain floats with no
// padding; reading its bytes is sound. (`Pod` is not implemented: arbitrary bytes need not be a
// unit quaternion.)
#[cfg(feature = "bytemuck")]
unsafe impl bytemuck::NoUninit for Rotation {}

#[cfg(feature = "serde")]
impl serde::Serialize for Rotation {
    /// Serialises as the quaternion `[x, y, z, w]`.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.to_xyzw().serialize(s)
    }
}

#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for Rotation {
    /// Reads `[x, y, z, w]` and normalises it; zero or non-finite quaternions are an error.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Rotation, D::Error> {
        let [x, y, z, w] = <[Real; 4]>::deserialize(d)?;
        Rotation::from_xyzw(x, y, z, w).map_err(serde::de::Error::custom)
    }
}
