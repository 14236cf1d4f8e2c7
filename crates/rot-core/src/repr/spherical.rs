//! Spherical coordinates (ISO 80000-2): radius `r ≥ 0`, polar angle `θ ∈ [0, π]` from +z,
//! azimuth `φ ∈ (−π, π]` from +x toward +y.
//!
//! [`Spherical::from_cartesian`] uses `θ = atan2(hypot(x, y), z)` (accurate at the poles and
//! at the equator alike, unlike `acos(z / r)`) and `φ = atan2(y, x)`, with `r` and `hypot`
//! free of overflow and underflow: subnormal inputs are first scaled up by an exact power of
//! two.

use super::{consts, Real, Vec3};
use crate::math;
use crate::{Error, SphericalSingularity};

/// A point in spherical coordinates (ISO 80000-2; physics convention).
///
/// ```
/// use rot_core::{glam::Vec3, Spherical, SphericalSingularity};
/// let (s, flag) = Spherical::from_cartesian(Vec3::new(0.0, 2.0, 0.0)).unwrap();
/// assert_eq!(flag, SphericalSingularity::None);
/// assert_eq!((s.r, s.theta, s.phi), (2.0, core::f32::consts::FRAC_PI_2, core::f32::consts::FRAC_PI_2));
/// let (north, flag) = Spherical::from_cartesian(Vec3::Z).unwrap();
/// assert_eq!((flag, north.phi), (SphericalSingularity::Pole, 0.0));
/// ```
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
    #[inline]
    pub fn new(r: Real, theta: Real, phi: Real) -> Result<Spherical, Error> {
        if !(r.is_finite() && theta.is_finite() && phi.is_finite()) {
            return Err(Error::NonFinite);
        }
        if r < 0.0 {
            return Err(Error::OutOfRange {
                what: "radius must be >= 0",
            });
        }
        Ok(Spherical { r, theta, phi })
    }

    /// The Cartesian point `(r sinθ cosφ, r sinθ sinφ, r cosθ)`.
    #[inline]
    #[must_use]
    pub fn to_cartesian(self) -> Vec3 {
        self.direction() * self.r
    }

    /// The unit vector `(sinθ cosφ, sinθ sinφ, cosθ)`: the direction of the point whatever
    /// its radius.
    #[inline]
    #[must_use]
    pub fn direction(self) -> Vec3 {
        let (st, ct) = math::sin_cos(self.theta);
        let (sp, cp) = math::sin_cos(self.phi);
        Vec3::new(st * cp, st * sp, ct)
    }

    /// The canonical spherical coordinates of `v`, and whether `v` is on the polar axis (then
    /// `φ = 0`) or at the origin (then `θ = φ = 0`).
    ///
    /// `r = hypot(hypot(x, y), z)`, `θ = atan2(hypot(x, y), z)`, `φ = atan2(y, x)` with `−π`
    /// (from `y = −0`) reported as `π` and `−0` as `+0`. Components near the largest finite
    /// value do not overflow (as long as `|v|` itself is finite) and subnormal components keep
    /// their full relative precision. Measured against the `f64` path on the same input, the
    /// `f32` angles are within 2.5e-7 rad and `r` within 1.2e-7 relative (`tests/spherical.rs`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite input; [`Error::OutOfRange`] when `|v|` exceeds the
    /// largest finite value (components near it).
    pub fn from_cartesian(v: Vec3) -> Result<(Spherical, SphericalSingularity), Error> {
        if !v.is_finite() {
            return Err(Error::NonFinite);
        }
        let m = v.abs().max_element();
        if m == 0.0 {
            return Ok((
                Spherical {
                    r: 0.0,
                    theta: 0.0,
                    phi: 0.0,
                },
                SphericalSingularity::Origin,
            ));
        }
        // Below MIN_POSITIVE / ε a hypot of the smaller components could be subnormal and lose
        // relative precision: scale up by the exact power of two 1/ε² (then every non-zero
        // component is a normal number) and scale r back down at the end (one rounding).
        let eps2 = Real::EPSILON * Real::EPSILON;
        let tiny = m < Real::MIN_POSITIVE / Real::EPSILON;
        let (x, y, z) = if tiny {
            (v.x / eps2, v.y / eps2, v.z / eps2)
        } else {
            (v.x, v.y, v.z)
        };
        let rho = math::hypot(x, y);
        let r = math::hypot(rho, z);
        let r = if tiny { r * eps2 } else { r };
        if !r.is_finite() {
            return Err(Error::OutOfRange {
                what: "radius |v| overflows the largest finite number",
            });
        }
        let theta = math::atan2(rho, z);
        if rho == 0.0 {
            return Ok((Spherical { r, theta, phi: 0.0 }, SphericalSingularity::Pole));
        }
        let phi = math::atan2(y, x);
        // atan2(−0, x < 0) = −π (and atan2 of a tiny negative y rounds to −π): the azimuth
        // range is (−π, π]. `+ 0.0` turns −0 into +0.
        let phi = if phi <= -consts::PI {
            consts::PI
        } else {
            phi + 0.0
        };
        Ok((Spherical { r, theta, phi }, SphericalSingularity::None))
    }
}
