//! Euler angles in all 24 conventions, converted directly from the quaternion.
//!
//! quaternion → Euler follows Bernardes & Viollet (2022), "Quaternion to Euler angles
//! conversion: A direct, general and computationally efficient method", PLoS ONE 17(11)
//! e0276302. Their method is stated for extrinsic sequences; intrinsic sequences are handled as
//! scipy does, by reversing the axis order and swapping the first and third angles (intrinsic
//! `XYZ` with `[a, b, c]` is extrinsic `zyx` with `[c, b, a]`).
//!
//! The quaternion's components are permuted (proper sequences) or turned by 90° about the middle
//! axis (Tait-Bryan) into two complex numbers `u`, `v`, whose moduli give the middle angle and
//! whose arguments the other two. The adaptation made here evaluates those relations without
//! cancellation: the middle angle by one `atan2` of its sine and cosine (one square root), the
//! first and third as `arg(u·v̄)` and `arg(u·v)` (one `atan2` each, already in `[−π, π]`), and
//! the gimbal-lock test as a comparison of `|v|²` with `|u|²` scaled by
//! [`EulerAngles::GIMBAL_LOCK_THRESHOLD`] (no trigonometry, no square root).
//! Derivation: `docs/derivations.md#quaternion-to-euler-angles`.

use super::kernels::angle::{DEG_PER_RAD, HALF_RAD_PER_DEG};
use super::kernels::euler::{euler_from_quat, layout_of, quat_from_half_angles};
use super::{Quat, Real, Rotation};
use crate::{Convention, Error};

/// Euler angles as returned by [`Rotation::to_euler`]: canonical angles and the gimbal flag.
///
/// Canonical: first and third angle in `[−π, π]`; the middle one in `[−π/2, π/2]`
/// (Tait-Bryan) or `[0, π]` (proper Euler). At gimbal lock the third angle is 0, the middle
/// one is exactly at the singularity (`±π/2`, or `0` / `π`) and the first carries the whole
/// free angle, so that the angles still reproduce the rotation.
///
/// ```
/// use rot_core::{Convention, Rotation};
/// let c: Convention = "ZYX".parse().unwrap();
/// let r = Rotation::from_euler(c, [0.3, 0.2, 0.1]).unwrap();
/// let e = r.to_euler(c);
/// assert!(!e.gimbal_lock);
/// assert!((e.angles[0] - 0.3).abs() < 1e-6);
/// assert!((e.angles[1] - 0.2).abs() < 1e-6);
/// assert!((e.angles[2] - 0.1).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles {
    /// The three angles (radians), in the order the convention names its axes.
    pub angles: [Real; 3],
    /// True if the middle angle is at the singularity, where only the sum (or difference) of
    /// the first and third angles is defined.
    pub gimbal_lock: bool,
}

impl EulerAngles {
    /// How close (radians) the middle angle must be to its singularity (`±π/2` Tait-Bryan,
    /// `0` or `π` proper) for [`Rotation::to_euler`] to report gimbal lock: a few ulp of 1
    /// (`4·ε`: `4.8e-7` in `f32`, `8.9e-16` in `f64`).
    ///
    /// Below it the first and third angles cannot be told apart at working precision, and
    /// setting the third one to 0 changes the rotation by at most this angle. Above it they
    /// are separated, and the returned angles rebuild the rotation to working precision.
    ///
    /// Why `4·ε`: the part of the quaternion that separates the first from the third angle has
    /// size `sin(δ/2) ≈ δ/2` at distance `δ` from the singularity, while every component of a
    /// stored unit quaternion (e.g. one built by `from_euler` from `FRAC_PI_2`, itself `0.4·ε`
    /// away from `π/2` in `f32`) carries rounding of ~`ε/2` to `ε`. At `δ ≤ 4ε` that part is at
    /// most ~2ε, so its phase (the separation) is rounding noise, and exact-lock inputs built in
    /// any convention land here (measured worst `δ` of such inputs: `0.73ε`, `tests/euler.rs`).
    /// Setting the third angle to 0 there moves the rebuilt rotation by at most `δ ≤ 4ε` rad;
    /// anywhere above it the angles are computed, not forced. Every other mention of the
    /// threshold (the batch kernels, the CLI, the JS package) refers to this one.
    pub const GIMBAL_LOCK_THRESHOLD: Real = public_value!(GIMBAL_LOCK_THRESHOLD);
}

/// `Err(NonFinite)` unless all three angles are finite.
#[inline(always)]
fn check_finite(angles: [Real; 3]) -> Result<(), Error> {
    if angles[0].is_finite() && angles[1].is_finite() && angles[2].is_finite() {
        Ok(())
    } else {
        Err(Error::NonFinite)
    }
}

impl Rotation {
    /// The rotation with these Euler angles (radians, in the order the axes are named).
    ///
    /// Intrinsic `XYZ` with `[a, b, c]` is `Rx(a)·Ry(b)·Rz(c)` (`q = q_x(a)·q_y(b)·q_z(c)`);
    /// extrinsic `xyz` is `Rz(c)·Ry(b)·Rx(a)`. The quaternion is formed directly from products
    /// of the half-angle sines and cosines (no quaternion products): unit to a few ulp.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an angle is NaN or infinite.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Convention, Rotation};
    /// use core::f32::consts::FRAC_PI_2;
    /// let c: Convention = "XYZ".parse().unwrap();
    /// let r = Rotation::from_euler(c, [0.0, FRAC_PI_2, 0.0]).unwrap();
    /// assert!((r * Vec3::Z - Vec3::X).length() < 1e-6); // Ry(90°) takes +z to +x
    /// assert!(Rotation::from_euler(c, [f32::NAN, 0.0, 0.0]).is_err());
    /// ```
    #[inline]
    pub fn from_euler(convention: Convention, angles: [Real; 3]) -> Result<Rotation, Error> {
        check_finite(angles)?;
        Ok(Rotation::from_euler_unchecked(convention, angles))
    }

    /// As [`Rotation::from_euler`], angles in degrees.
    ///
    /// # Errors
    /// As [`Rotation::from_euler`].
    #[inline]
    pub fn from_euler_degrees(
        convention: Convention,
        angles: [Real; 3],
    ) -> Result<Rotation, Error> {
        check_finite(angles)?;
        let h = HALF_RAD_PER_DEG;
        let q = quat_from_half_angles::<Real>(
            layout_of(convention),
            [angles[0] * h, angles[1] * h, angles[2] * h],
        );
        Ok(Rotation::from_quat_unchecked(Quat::from_array(q)))
    }

    /// As [`Rotation::from_euler`], unchecked: non-finite angles give a non-finite quaternion.
    #[inline]
    #[must_use]
    pub fn from_euler_unchecked(convention: Convention, angles: [Real; 3]) -> Rotation {
        let q = quat_from_half_angles::<Real>(
            layout_of(convention),
            [0.5 * angles[0], 0.5 * angles[1], 0.5 * angles[2]],
        );
        Rotation::from_quat_unchecked(Quat::from_array(q))
    }

    /// The canonical Euler angles of this rotation in `convention`, and whether it is
    /// gimbal-locked.
    ///
    /// Direct method of Bernardes & Viollet (2022) for all 24 conventions (intrinsic ones by
    /// reversing the axes, as scipy does), evaluated without cancellation.
    /// Derivation: `docs/derivations.md#quaternion-to-euler-angles`.
    /// `q` and `−q` give identical angles. Gimbal lock is reported only when the middle angle
    /// is within [`EulerAngles::GIMBAL_LOCK_THRESHOLD`] of its singularity; then the third
    /// angle is 0, the middle one exactly singular, the first carries the free angle.
    ///
    /// Accuracy (measured by `tests/euler.rs`, angle between the input rotation and the one
    /// rebuilt with [`Rotation::from_euler`], including the rebuild's own rounding, over all
    /// 24 conventions, random rotations and dense sweeps from `1e-9` to `1e-3` rad of lock):
    /// at most `5.9e-7` rad in `f32`, `1.0e-15` rad in `f64`. At lock the extra error of setting
    /// the third angle to 0 is at most the distance from the singularity, below the threshold.
    ///
    /// The method is scale-invariant, so even a non-unit quaternion (via
    /// [`Rotation::from_quat_unchecked`]) gets the angles of its direction. Cost: one square
    /// root and three `atan2`, no other branch than the convention's layout and the lock test.
    ///
    /// ```
    /// use rot_core::{Convention, Rotation};
    /// use core::f32::consts::FRAC_PI_2;
    /// let ypr = Convention::YAW_PITCH_ROLL;
    /// let r = Rotation::from_euler(ypr, [0.5, FRAC_PI_2, 0.25]).unwrap();
    /// let e = r.to_euler(ypr);
    /// assert!(e.gimbal_lock);
    /// assert_eq!(e.angles[2], 0.0); // third angle 0, the first carries yaw − roll
    /// assert!((e.angles[0] - 0.25).abs() < 1e-6);
    /// assert!(Rotation::from_euler(ypr, e.angles).unwrap().approx_eq(r, 1e-6));
    /// ```
    // Always inlined: with the convention a constant at the call site (the usual case) its
    // layout folds away (no table load, no branches on it, no indexed lane reads).
    #[inline(always)]
    #[must_use]
    pub fn to_euler(self, convention: Convention) -> EulerAngles {
        let (angles, gimbal_lock) =
            euler_from_quat::<Real>(layout_of(convention), self.to_quat().to_array());
        EulerAngles {
            angles,
            gimbal_lock,
        }
    }

    /// As [`Rotation::to_euler`], angles in degrees (first and third in `[−180, 180]`, middle
    /// in `[−90, 90]` or `[0, 180]`).
    #[inline]
    #[must_use]
    pub fn to_euler_degrees(self, convention: Convention) -> EulerAngles {
        let r = self.to_euler(convention);
        let [a, b, c] = r.angles;
        // PI·DEG_PER_RAD rounds to exactly 180 (FRAC_PI_2 to 90) in both precisions, and the
        // product is monotonic, so the ranges stay canonical.
        EulerAngles {
            angles: [a * DEG_PER_RAD, b * DEG_PER_RAD, c * DEG_PER_RAD],
            gimbal_lock: r.gimbal_lock,
        }
    }

    /// Yaw (about z), pitch (about the new y), roll (about the newest x): intrinsic `ZYX`,
    /// `q = q_yaw · q_pitch · q_roll`.
    ///
    /// # Errors
    /// As [`Rotation::from_euler`].
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let r = Rotation::from_yaw_pitch_roll(0.3, 0.2, 0.1).unwrap();
    /// let q = Rotation::from_rotation_z(0.3) * Rotation::from_rotation_y(0.2)
    ///     * Rotation::from_rotation_x(0.1);
    /// assert!(r.approx_eq(q, 1e-6));
    /// ```
    #[inline]
    pub fn from_yaw_pitch_roll(yaw: Real, pitch: Real, roll: Real) -> Result<Rotation, Error> {
        Rotation::from_euler(Convention::YAW_PITCH_ROLL, [yaw, pitch, roll])
    }

    /// `[yaw, pitch, roll]` (intrinsic `ZYX`) and the gimbal flag (pitch at ±90°).
    #[inline]
    #[must_use]
    pub fn to_yaw_pitch_roll(self) -> EulerAngles {
        self.to_euler(Convention::YAW_PITCH_ROLL)
    }
}
