//! Euler angles in all 24 conventions, converted directly from the quaternion.
//!
//! quaternion → Euler follows Bernardes & Viollet (2022), "Quaternion to Euler angles
//! conversion: A direct, general and computationally efficient method", PLoS ONE 17(11).

use super::{Real, Rotation};
use crate::{Convention, Error};

/// Euler angles as returned by [`Rotation::to_euler`]: canonical angles and the gimbal flag.
///
/// Canonical: first and third angle in `[−π, π]`; the middle one in `[−π/2, π/2]`
/// (Tait-Bryan) or `[0, π]` (proper Euler). At gimbal lock the third angle is 0 and the first
/// carries the whole free angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles {
    /// The three angles (radians), in the order the convention names its axes.
    pub angles: [Real; 3],
    /// True if the middle angle is at the singularity, where only the sum (or difference) of
    /// the first and third angles is defined.
    pub gimbal_lock: bool,
}

impl Rotation {
    /// The rotation with these Euler angles (radians, in the order the axes are named).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an angle is NaN or infinite.
    pub fn from_euler(convention: Convention, angles: [Real; 3]) -> Result<Rotation, Error> {
        todo!("{convention}{angles:?}")
    }

    /// As [`Rotation::from_euler`], angles in degrees.
    ///
    /// # Errors
    /// As [`Rotation::from_euler`].
    pub fn from_euler_degrees(
        convention: Convention,
        angles: [Real; 3],
    ) -> Result<Rotation, Error> {
        todo!("{convention}{angles:?}")
    }

    /// As [`Rotation::from_euler`], unchecked: non-finite angles give a non-finite quaternion.
    #[must_use]
    pub fn from_euler_unchecked(convention: Convention, angles: [Real; 3]) -> Rotation {
        todo!("{convention}{angles:?}")
    }

    /// The canonical Euler angles of this rotation in `convention`, and whether it is
    /// gimbal-locked.
    #[must_use]
    pub fn to_euler(self, convention: Convention) -> EulerAngles {
        todo!("{convention}")
    }

    /// As [`Rotation::to_euler`], angles in degrees.
    #[must_use]
    pub fn to_euler_degrees(self, convention: Convention) -> EulerAngles {
        todo!("{convention}")
    }

    /// Yaw (about z), pitch (about the new y), roll (about the newest x): intrinsic `ZYX`,
    /// `q = q_yaw · q_pitch · q_roll`.
    ///
    /// # Errors
    /// As [`Rotation::from_euler`].
    pub fn from_yaw_pitch_roll(yaw: Real, pitch: Real, roll: Real) -> Result<Rotation, Error> {
        todo!("{yaw}{pitch}{roll}")
    }

    /// `[yaw, pitch, roll]` (intrinsic `ZYX`) and the gimbal flag (pitch at ±90°).
    #[must_use]
    pub fn to_yaw_pitch_roll(self) -> EulerAngles {
        todo!()
    }
}
