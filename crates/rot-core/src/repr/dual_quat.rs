//! Dual quaternions `q_r + ε q_d` (`ε² = 0`) and their conversions with [`RigidTransform`].
//!
//! A rigid transform with rotation quaternion `q` and translation `t` is the unit dual
//! quaternion `q + ε ½ (t, 0) q`: the real part is the rotation, the dual part half the pure
//! quaternion of the translation times it (Clifford 1873; the form used by Kavan et al. 2008,
//! "Geometric skinning with approximate dual quaternion blending", ACM TOG 27(4), and by
//! scipy's `RigidTransform.as_dual_quat`). Products of dual quaternions are products of
//! transforms: `dq(b) * dq(a) = dq(b * a)` for the stored signs, to rounding.
//!
//! This file is compiled once per precision (see `lib.rs`).

use core::ops::Mul;

use super::{Quat, Real, RigidTransform, Rotation, Vec3, Vec4};
use crate::Error;

/// A dual quaternion `real + ε dual` (`ε² = 0`), each part a glam quaternion stored
/// `[x, y, z, w]`.
///
/// Plain data with no invariant: [`RigidTransform::to_dual_quat`] makes unit ones
/// (`|real| = 1`, `real · dual = 0`), and [`RigidTransform::from_dual_quat`] checks and
/// normalises any. `(real, dual)` and `(−real, −dual)` are the same transform. [`PartialEq`]
/// compares the stored numbers.
///
/// The array forms follow scipy's `as_dual_quat`: the real part, then the dual part, each
/// scalar last (`[x, y, z, w, x, y, z, w]`, [`DualQuat::to_xyzw`]) or, with scipy's
/// `scalar_first=True`, scalar first ([`DualQuat::to_wxyz`]).
///
/// ```
/// use rot_core::{glam::Vec3, DualQuat, RigidTransform, Rotation};
/// let a = RigidTransform::from_components(Vec3::new(1.0, 0.0, 0.0), Rotation::from_rotation_z(0.5))?;
/// let b = RigidTransform::from_components(Vec3::new(0.0, 2.0, 0.0), Rotation::from_rotation_x(1.0))?;
/// let product = RigidTransform::from_dual_quat(b.to_dual_quat() * a.to_dual_quat())?;
/// assert!(product.approx_eq(b * a, 1e-6, 1e-6));
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct DualQuat {
    /// The real part (the rotation quaternion, for a unit dual quaternion).
    pub real: Quat,
    /// The dual part (`½ (t, 0) · real`, for a unit dual quaternion of translation `t`).
    pub dual: Quat,
}

impl Default for DualQuat {
    /// The identity `1 + ε 0`.
    #[inline]
    fn default() -> DualQuat {
        DualQuat::IDENTITY
    }
}

/// The quaternion with all four components zero.
const ZERO_QUAT: Quat = Quat::from_xyzw(0.0, 0.0, 0.0, 0.0);

impl DualQuat {
    /// The identity transform `1 + ε 0`.
    pub const IDENTITY: DualQuat = DualQuat {
        real: Quat::IDENTITY,
        dual: ZERO_QUAT,
    };

    /// The dual quaternion `real + ε dual`, as given (no check).
    #[inline]
    #[must_use]
    pub const fn new(real: Quat, dual: Quat) -> DualQuat {
        DualQuat { real, dual }
    }

    /// The dual quaternion of scipy's default layout `[x, y, z, w, x, y, z, w]`: the real part,
    /// then the dual part, each scalar last. No check.
    #[inline]
    #[must_use]
    pub fn from_xyzw(a: [Real; 8]) -> DualQuat {
        let [rx, ry, rz, rw, dx, dy, dz, dw] = a;
        DualQuat {
            real: Quat::from_xyzw(rx, ry, rz, rw),
            dual: Quat::from_xyzw(dx, dy, dz, dw),
        }
    }

    /// scipy's default layout `[x, y, z, w, x, y, z, w]` (real part, then dual part, each
    /// scalar last).
    #[inline]
    #[must_use]
    pub fn to_xyzw(self) -> [Real; 8] {
        let [rx, ry, rz, rw] = self.real.to_array();
        let [dx, dy, dz, dw] = self.dual.to_array();
        [rx, ry, rz, rw, dx, dy, dz, dw]
    }

    /// The dual quaternion of scipy's `scalar_first=True` layout `[w, x, y, z, w, x, y, z]`
    /// (real part, then dual part, each scalar first). No check.
    #[inline]
    #[must_use]
    pub fn from_wxyz(a: [Real; 8]) -> DualQuat {
        let [rw, rx, ry, rz, dw, dx, dy, dz] = a;
        DualQuat::from_xyzw([rx, ry, rz, rw, dx, dy, dz, dw])
    }

    /// scipy's `scalar_first=True` layout `[w, x, y, z, w, x, y, z]`.
    #[inline]
    #[must_use]
    pub fn to_wxyz(self) -> [Real; 8] {
        let [rx, ry, rz, rw, dx, dy, dz, dw] = self.to_xyzw();
        [rw, rx, ry, rz, dw, dx, dy, dz]
    }

    /// The quaternion conjugate of both parts, `real* + ε dual*`: the inverse of a unit dual
    /// quaternion (the inverse transform).
    #[inline]
    #[must_use]
    pub fn conjugate(self) -> DualQuat {
        DualQuat {
            real: self.real.conjugate(),
            dual: self.dual.conjugate(),
        }
    }
}

impl Mul for DualQuat {
    type Output = DualQuat;
    /// The dual quaternion product `(a_r + ε a_d)(b_r + ε b_d) = a_r b_r + ε (a_r b_d + a_d b_r)`;
    /// for unit dual quaternions the composition of transforms, `b` applied first.
    #[inline]
    fn mul(self, rhs: DualQuat) -> DualQuat {
        DualQuat {
            real: self.real * rhs.real,
            dual: self.real * rhs.dual + self.dual * rhs.real,
        }
    }
}

impl RigidTransform {
    /// The unit dual quaternion `q + ε ½ (t, 0) q` of this transform, `q` the stored rotation
    /// quaternion ([`Rotation::to_quat`]) and `t` the translation (scipy's `as_dual_quat`).
    ///
    /// Sign: the real part is the stored quaternion, so products of the results equal the
    /// results of products with no sign flips. scipy, which stores matrices, returns the sign
    /// of its matrix-to-quaternion step (the largest of `|x|, |y|, |z|, |w|` positive); a
    /// transform read from a matrix ([`RigidTransform::from_mat4`]) has `w ≥ 0`. Either sign
    /// is the same transform; [`Rotation::canonical`] picks one.
    ///
    /// ```
    /// use rot_core::{glam::{Quat, Vec3}, RigidTransform};
    /// let t = RigidTransform::from_translation(Vec3::new(2.0, 0.0, 0.0))?;
    /// let dq = t.to_dual_quat();
    /// assert_eq!(dq.real, Quat::IDENTITY);
    /// assert_eq!(dq.dual, Quat::from_xyzw(1.0, 0.0, 0.0, 0.0)); // ½ (t, 0)
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[must_use]
    pub fn to_dual_quat(self) -> DualQuat {
        let q = self.rotation().to_quat();
        let t = self.translation();
        let half_t = Quat::from_xyzw(0.5 * t.x, 0.5 * t.y, 0.5 * t.z, 0.0);
        DualQuat {
            real: q,
            dual: half_t * q,
        }
    }

    /// The transform of a dual quaternion, normalised as scipy's `from_dual_quat` does: both
    /// parts divided by `|real|`, then the dual part made orthogonal to the real part
    /// (`d − (r·d) r`), then `t = 2 (d r*)` (its vector part) and the rotation `r`. The real
    /// part is scaled by its largest component first, so huge and tiny dual quaternions
    /// normalise without overflow.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite component, [`Error::ZeroNorm`] if the real
    /// part is zero (it has no rotation).
    ///
    /// ```
    /// use rot_core::{glam::Vec3, DualQuat, Error, RigidTransform};
    /// let dq = DualQuat::from_xyzw([0.0, 0.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0]); // real part not unit
    /// let t = RigidTransform::from_dual_quat(dq)?;
    /// assert!((t.translation() - Vec3::new(1.0, 0.0, 0.0)).length() < 1e-6);
    /// assert_eq!(RigidTransform::from_dual_quat(DualQuat::new(
    ///     rot_core::glam::Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), rot_core::glam::Quat::IDENTITY,
    /// )), Err(Error::ZeroNorm));
    /// # Ok::<(), Error>(())
    /// ```
    pub fn from_dual_quat(dq: DualQuat) -> Result<RigidTransform, Error> {
        let r = Vec4::from(dq.real);
        let d = Vec4::from(dq.dual);
        if !(r.is_finite() && d.is_finite()) {
            return Err(Error::NonFinite);
        }
        let m = r.abs().max_element();
        if m == 0.0 {
            return Err(Error::ZeroNorm);
        }
        let (r, d) = (r / m, d / m);
        let n = r.length();
        let (r, d) = (r / n, d / n);
        let d = d - r * r.dot(d);
        let rq = Quat::from_vec4(r);
        let t = Quat::from_vec4(d) * rq.conjugate();
        let translation = 2.0 * Vec3::new(t.x, t.y, t.z);
        let rotation = Rotation::from_quat(rq)?;
        RigidTransform::from_components(translation, rotation)
    }
}

impl From<RigidTransform> for DualQuat {
    /// As [`RigidTransform::to_dual_quat`].
    #[inline]
    fn from(t: RigidTransform) -> DualQuat {
        t.to_dual_quat()
    }
}

impl TryFrom<DualQuat> for RigidTransform {
    type Error = Error;
    /// As [`RigidTransform::from_dual_quat`].
    #[inline]
    fn try_from(dq: DualQuat) -> Result<RigidTransform, Error> {
        RigidTransform::from_dual_quat(dq)
    }
}
