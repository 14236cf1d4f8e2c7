//! Rotations of the plane: the lecture's `R(θ) = [[cos θ, −sin θ], [sin θ, cos θ]]`.

use core::ops::Mul;

use super::{Mat2, Real, Vec2};
use crate::Error;

/// A rotation of the plane, stored as the unit complex number `cos θ + i sin θ`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotation2 {
    cos: Real,
    sin: Real,
}

impl Rotation2 {
    /// The identity.
    pub const IDENTITY: Rotation2 = Rotation2 { cos: 1.0, sin: 0.0 };

    /// The counter-clockwise rotation by `angle` radians.
    #[must_use]
    pub fn from_angle(angle: Real) -> Rotation2 {
        todo!("{angle}")
    }

    /// The angle in `(−π, π]`.
    #[must_use]
    pub fn angle(self) -> Real {
        todo!()
    }

    /// The rotation taking direction `(c, s)` from +x: `(c, s)` is normalised first.
    ///
    /// # Errors
    /// [`Error::ZeroNorm`], [`Error::NonFinite`].
    pub fn from_cos_sin(cos: Real, sin: Real) -> Result<Rotation2, Error> {
        todo!("{cos}{sin}")
    }

    /// `(cos θ, sin θ)`.
    #[must_use]
    pub fn cos_sin(self) -> (Real, Real) {
        (self.cos, self.sin)
    }

    /// The 2x2 matrix `[[cos θ, −sin θ], [sin θ, cos θ]]`.
    #[must_use]
    pub fn to_matrix(self) -> Mat2 {
        todo!()
    }

    /// The rotation of a 2x2 matrix, checked (orthonormal within
    /// [`crate::Rotation::ORTHONORMAL_TOLERANCE`], det > 0).
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::NotOrthonormal`], [`Error::Reflection`].
    pub fn from_matrix(m: Mat2) -> Result<Rotation2, Error> {
        todo!("{m}")
    }

    /// The inverse rotation (by `−θ`).
    #[must_use]
    pub fn inverse(self) -> Rotation2 {
        Rotation2 {
            cos: self.cos,
            sin: -self.sin,
        }
    }
}

impl Mul for Rotation2 {
    type Output = Rotation2;
    /// Composition: angles add.
    fn mul(self, rhs: Rotation2) -> Rotation2 {
        todo!("{rhs:?}")
    }
}

impl Mul<Vec2> for Rotation2 {
    type Output = Vec2;
    /// Rotates a vector: `x' = x cos θ − y sin θ`, `y' = x sin θ + y cos θ`.
    fn mul(self, v: Vec2) -> Vec2 {
        todo!("{v}")
    }
}
