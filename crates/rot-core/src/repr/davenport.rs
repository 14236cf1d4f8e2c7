//! Davenport angles: Euler angles about three arbitrary axes, the middle one perpendicular to
//! the other two.
//!
//! Davenport (1973), "Rotations about nonorthogonal axes", AIAA Journal 11(6), introduced them;
//! the conversion from the quaternion follows Shuster & Markley (2003), "Generalization of the
//! Euler angles", J. Astronautical Sciences 51(2), as scipy does, and reduces to rot's Euler
//! machinery as follows. For an extrinsic sequence with unit axes `n₁, n₂, n₃` (`n₂ ⟂ n₁, n₃`)
//! let `λ` be the angle from `n₁` to `n₃` about `−n₂`, so that `n₃ = R_{n₂}(−λ) n₁`. Then
//! `R_{n₃}(γ) R_{n₂}(β) R_{n₁}(α) = R_{n₂}(−λ) · R_{n₁}(γ) R_{n₂}(β + λ) R_{n₁}(α)`, and in the
//! orthonormal basis `(n₁, n₂, n₁ × n₂)` the right-hand factor is the proper Euler sequence
//! extrinsic `xyx` with the angles `(α, β + λ, γ)`. So `to_davenport` turns the quaternion by
//! `R_{n₂}(λ)`, takes its components in that basis (a fixed change of basis, computed once in
//! [`DavenportAxes::new`]), runs the Euler kernel of `xyx` (Bernardes & Viollet, with its
//! canonical ranges and gimbal-lock rule) and subtracts `λ` from the middle angle. Intrinsic
//! sequences swap `n₁` and `n₃` and reverse the angles, as for Euler angles. As scipy, a
//! negative `λ` is made positive by flipping `n₂` (and the middle angle's sign).
//!
//! This file is compiled once per precision (see `lib.rs`).

use super::kernels::euler::{euler_from_quat, layout_of};
use super::kernels::norm::normalize3_robust;
use super::EulerAngles;
use super::{Quat, Real, Rotation, Vec3, Vec4};
use crate::math;
use crate::{Axis, Convention, Error, EulerFrame, Sequence};

/// Three rotation axes and a frame (intrinsic or extrinsic) for Davenport angles, validated and
/// prepared once ([`DavenportAxes::new`]), then used by [`Rotation::from_davenport`] and
/// [`Rotation::to_davenport`].
///
/// The axes are stored normalised. The middle one must be perpendicular to the first and the
/// third; the first and the third may have any angle between them. Orthonormal-basis axes
/// give Euler angles ([`DavenportAxes::from_convention`]).
///
/// ```
/// use rot_core::{glam::Vec3, DavenportAxes, EulerFrame, Rotation};
/// let tilted = Vec3::new(1.0, 0.0, 1.0);            // 45° between the first and third axes
/// let axes = DavenportAxes::new([Vec3::Z, Vec3::Y, tilted], EulerFrame::Extrinsic).unwrap();
/// let r = Rotation::from_davenport(&axes, [0.3, 0.2, -0.4]).unwrap();
/// let e = r.to_davenport(&axes);
/// assert!(!e.gimbal_lock);
/// assert!(Rotation::from_davenport(&axes, e.angles).unwrap().approx_eq(r, 1e-6));
/// assert!(DavenportAxes::new([Vec3::Z, tilted, Vec3::X], EulerFrame::Extrinsic).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DavenportAxes {
    axes: [Vec3; 3],
    frame: EulerFrame,
    /// The basis `(n₁, n₂, n₁ × n₂)` of the computation (after the intrinsic swap and the flip
    /// of `n₂` for a negative `λ`), as rows.
    basis: [Vec3; 3],
    /// `λ ≥ 0`.
    lambda: Real,
    /// The quaternion of `R_{n₂}(λ)`.
    turn: Quat,
    /// `λ` was negative: `n₂` flipped, the middle angle's sign too.
    flipped: bool,
}

impl DavenportAxes {
    /// The largest `|n₁·n₂|` and `|n₂·n₃|` (of the normalised axes) that [`DavenportAxes::new`]
    /// accepts: `1e-5` in `f32`, `1e-7` in `f64` (scipy's).
    pub const ORTHOGONALITY_TOLERANCE: Real = if Real::EPSILON > 1e-10 { 1e-5 } else { 1e-7 };

    /// Axes `[n₁, n₂, n₃]` (any length, normalised here) turned about in the order named, each
    /// turn about the fixed axis (`EulerFrame::Extrinsic`) or the rotated one (`EulerFrame::Intrinsic`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroNorm`] for an axis that is not finite or zero;
    /// [`Error::InvalidAxes`] if the middle axis is not perpendicular to the first and the third
    /// (within [`DavenportAxes::ORTHOGONALITY_TOLERANCE`]).
    pub fn new(axes: [Vec3; 3], frame: EulerFrame) -> Result<DavenportAxes, Error> {
        let n = [
            normalize3_robust(axes[0])?.0,
            normalize3_robust(axes[1])?.0,
            normalize3_robust(axes[2])?.0,
        ];
        let tol = DavenportAxes::ORTHOGONALITY_TOLERANCE;
        if math::abs(n[0].dot(n[1])) > tol || math::abs(n[1].dot(n[2])) > tol {
            return Err(Error::InvalidAxes {
                reason:
                    "the middle Davenport axis must be perpendicular to the first and the third",
            });
        }
        Ok(DavenportAxes::prepare(n, frame))
    }

    /// The computation's basis, `λ` and turn for unit axes `n` (no checks).
    fn prepare(n: [Vec3; 3], frame: EulerFrame) -> DavenportAxes {
        let (n1, mut n2, n3) = match frame {
            EulerFrame::Extrinsic => (n[0], n[1], n[2]),
            EulerFrame::Intrinsic => (n[2], n[1], n[0]),
        };
        let mut cross = n1.cross(n2);
        let mut lambda = math::atan2(n3.dot(cross), n3.dot(n1));
        let flipped = lambda < 0.0;
        if flipped {
            n2 = -n2;
            cross = -cross;
            lambda = -lambda;
        }
        let (s, c) = math::sin_cos(0.5 * lambda);
        DavenportAxes {
            axes: n,
            frame,
            basis: [n1, n2, cross],
            lambda,
            turn: Quat::from_xyzw(n2.x * s, n2.y * s, n2.z * s, c),
            flipped,
        }
    }

    /// The Euler convention `c` as Davenport axes (its three coordinate axes).
    #[must_use]
    pub fn from_convention(c: Convention) -> DavenportAxes {
        let unit = |a: Axis| match a {
            Axis::X => Vec3::X,
            Axis::Y => Vec3::Y,
            Axis::Z => Vec3::Z,
        };
        let [a, b, d] = c.axes();
        DavenportAxes::prepare([unit(a), unit(b), unit(d)], c.frame)
    }

    /// The three unit axes, in the order named.
    #[inline]
    #[must_use]
    pub fn axes(&self) -> [Vec3; 3] {
        self.axes
    }

    /// Intrinsic or extrinsic.
    #[inline]
    #[must_use]
    pub fn frame(&self) -> EulerFrame {
        self.frame
    }

    /// The range `[lo, hi]` of the middle angle returned by [`Rotation::to_davenport`]:
    /// `[−λ, π − λ]` for `λ ≥ 0`, else `[−(π + λ), −λ]`, where `λ` is the signed angle from
    /// the first turned axis to the last about `n₁ × n₂` (scipy's rule). Euler angles:
    /// `[−π/2, π/2]` (Tait-Bryan), `[0, π]` (proper).
    #[must_use]
    pub fn middle_range(&self) -> [Real; 2] {
        let pi = super::consts::PI;
        if self.flipped {
            [-(pi - self.lambda), self.lambda]
        } else {
            [-self.lambda, pi - self.lambda]
        }
    }
}

impl Rotation {
    /// The rotation with Davenport angles `angles` (radians, in the order the axes are named)
    /// about `axes`: extrinsic `R = R₃(γ) R₂(β) R₁(α)`, intrinsic `R = R₁(α) R₂(β) R₃(γ)`, the
    /// product of the three axis-angle quaternions (as scipy's `from_davenport`), renormalised.
    ///
    /// Accuracy: agrees with scipy to 2.3e-15 rad in `f64` (`tests/scipy_frames.rs`: random
    /// axes, angles up to 10 rad, the neighbourhood of gimbal lock).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an angle is NaN or infinite.
    pub fn from_davenport(axes: &DavenportAxes, angles: [Real; 3]) -> Result<Rotation, Error> {
        if !(angles[0].is_finite() && angles[1].is_finite() && angles[2].is_finite()) {
            return Err(Error::NonFinite);
        }
        let [n1, n2, n3] = axes.axes;
        let q1 = Rotation::from_axis_angle_unchecked(n1, angles[0]);
        let q2 = Rotation::from_axis_angle_unchecked(n2, angles[1]);
        let q3 = Rotation::from_axis_angle_unchecked(n3, angles[2]);
        let q = match axes.frame {
            EulerFrame::Extrinsic => q3 * (q2 * q1),
            EulerFrame::Intrinsic => (q1 * q2) * q3,
        };
        // Two products of rounded factors drift up to 3ε from unit: renormalised (the length
        // is within a few ε of 1, never 0).
        let v = Vec4::from(q.to_quat());
        Ok(Rotation::from_quat_unchecked(Quat::from_vec4(
            v / v.length(),
        )))
    }

    /// The Davenport angles of this rotation about `axes` and whether they are gimbal-locked.
    ///
    /// Ranges as scipy's `as_davenport`: first and third angle in `[−π, π]`, the middle one in
    /// [`DavenportAxes::middle_range`]. Gimbal lock (the middle angle at an end of its range,
    /// where only the sum or difference of the others is defined) is reported within
    /// [`EulerAngles::GIMBAL_LOCK_THRESHOLD`] of it; then the third angle is 0 and the first
    /// carries the free angle, as for Euler angles. `q` and `−q` give the same angles. Method:
    /// the reduction to Euler `xyx` in the module documentation.
    ///
    /// Accuracy (measured, `tests/davenport.rs` and `tests/scipy_frames.rs`): the rotation
    /// rebuilt from the angles is within 1.5e-15 rad (`f64`) and 8.9e-7 rad (`f32`, axes rounded
    /// to `f32`) of the input, also within 1e-15..1e-3 rad of gimbal lock; at least 0.05 rad
    /// from lock the angles agree with scipy's to 5.6e-15 rad (8.0e-15 with `libm`'s maths;
    /// the rotations they give to 1.5e-15 rad). Nearer to lock scipy's angles are off by up to its 1e-7 rad lock
    /// threshold, rot's keep the bound above. Axes that are perpendicular only to within
    /// `δ ≤` [`DavenportAxes::ORTHOGONALITY_TOLERANCE`] cost about `δ` more: the reduction
    /// assumes them perpendicular.
    #[must_use]
    pub fn to_davenport(self, axes: &DavenportAxes) -> EulerAngles {
        let q = axes.turn * self.to_quat();
        let v = q.xyz();
        let [b1, b2, b3] = axes.basis;
        let e = Convention::new(Sequence::XYX, axes.frame);
        let (mut angles, gimbal_lock) =
            euler_from_quat::<Real>(layout_of(e), [v.dot(b1), v.dot(b2), v.dot(b3), q.w]);
        angles[1] -= axes.lambda;
        if axes.flipped {
            angles[1] = -angles[1];
        }
        EulerAngles {
            angles,
            gimbal_lock,
        }
    }
}
