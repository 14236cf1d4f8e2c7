//! Axis-angle, rotation vectors, and the quaternion exponential, logarithm and power.

use super::{Quat, Real, Rotation, Vec3};
use crate::Error;

impl Rotation {
    /// The rotation by `angle` radians (counter-clockwise, right-handed) about `axis`, which is
    /// normalised first.
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for a zero axis, [`Error::NonFinite`] for non-finite input.
    pub fn from_axis_angle(axis: Vec3, angle: Real) -> Result<Rotation, Error> {
        todo!("{axis}{angle}")
    }

    /// As [`Rotation::from_axis_angle`], assuming `axis` is unit and everything finite.
    #[must_use]
    pub fn from_axis_angle_unchecked(axis: Vec3, angle: Real) -> Rotation {
        todo!("{axis}{angle}")
    }

    /// The unit axis and the angle in `[0, π]`. The identity gives the axis `+x` and angle 0.
    #[must_use]
    pub fn to_axis_angle(self) -> (Vec3, Real) {
        todo!()
    }

    /// The rotation whose rotation vector is `v`: angle `|v|` about `v / |v|`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite input (zero gives the identity).
    pub fn from_rotvec(v: Vec3) -> Result<Rotation, Error> {
        todo!("{v}")
    }

    /// As [`Rotation::from_rotvec`] without the finiteness check.
    #[must_use]
    pub fn from_rotvec_unchecked(v: Vec3) -> Rotation {
        todo!("{v}")
    }

    /// The rotation vector: the unit axis times the angle, `|v| ≤ π`.
    #[must_use]
    pub fn to_rotvec(self) -> Vec3 {
        todo!()
    }

    /// The logarithm of the unit quaternion: the pure quaternion `(θ/2)·axis`, returned as its
    /// vector part (half the rotation vector).
    #[must_use]
    pub fn ln(self) -> Vec3 {
        todo!()
    }

    /// The exponential of the pure quaternion with vector part `v`: the rotation by `2|v|`
    /// about `v` (inverse of [`Rotation::ln`]).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite input.
    pub fn exp(v: Vec3) -> Result<Rotation, Error> {
        todo!("{v}")
    }

    /// `self` raised to the power `t`: the same axis, `t` times the angle (taken the short way).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite `t`.
    pub fn powf(self, t: Real) -> Result<Rotation, Error> {
        todo!("{t}")
    }
}

/// The exponential of a general quaternion `q = (v, w)`: `e^w (cos|v| + sin|v| v/|v|)`.
#[must_use]
pub fn quat_exp(q: Quat) -> Quat {
    todo!("{q}")
}

/// The natural logarithm of a general non-zero quaternion: `(ln|q|, acos(w/|q|) v/|v|)`.
/// Zero gives `w = −∞`.
#[must_use]
pub fn quat_ln(q: Quat) -> Quat {
    todo!("{q}")
}
