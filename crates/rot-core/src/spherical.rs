//! Spherical coordinates (ISO 80000-2): radius `r ≥ 0`, polar angle `θ ∈ [0, π]` from +z,
//! azimuth `φ ∈ (−π, π]` from +x toward +y.

use super::{Real, Vec3};
use crate::{Error, SphericalSingularity};

/// A point in spherical coordinates (ISO 80000-2; physics convention).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spherical {
    /// Distance from the origin, `r ≥ 0`.
    pub r: Real,
    /// Polar angle from +z, `θ ∈ [0, π]`.
    pub theta: Real,
    /// Azimuth from +x toward +y, `φ ∈ (−π, π]`.
    pub phi: Real,
}

impl Spherical {
    /// Checked constructor: `r ≥ 0`, all finite. Angles outside their canonical ranges are
    /// accepted and describe the point they name; [`Spherical::from_cartesian`] of
    /// [`Spherical::to_cartesian`] gives the canonical form.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`] for `r < 0`.
    pub fn new(r: Real, theta: Real, phi: Real) -> Result<Spherical, Error> {
        todo!("{r}{theta}{phi}")
    }

    /// The Cartesian point `(r sinθ cosφ, r sinθ sinφ, r cosθ)`.
    #[must_use]
    pub fn to_cartesian(self) -> Vec3 {
        todo!()
    }

    /// The canonical spherical coordinates of `v`, and whether `v` is on the polar axis (then
    /// `φ = 0`) or at the origin (then `θ = φ = 0`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite input.
    pub fn from_cartesian(v: Vec3) -> Result<(Spherical, SphericalSingularity), Error> {
        todo!("{v}")
    }
}
