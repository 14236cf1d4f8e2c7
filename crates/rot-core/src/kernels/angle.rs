//! Degrees and radians, correctly rounded in this precision.

use super::Real;

/// Radians per degree, correctly rounded (`PI / 180.0` in `f32` arithmetic is not).
#[allow(clippy::excessive_precision)]
pub(crate) const RAD_PER_DEG: Real = 0.017_453_292_519_943_295_769_236_907_684_886_13;

/// Degrees per radian, correctly rounded (`180.0 / PI` in `f32` arithmetic is 1 ulp low, which
/// would turn `π` into `179.99998°`); with it `PI` maps to exactly `180` and `FRAC_PI_2` to `90`
/// in both precisions.
#[allow(clippy::excessive_precision)]
pub(crate) const DEG_PER_RAD: Real = 57.295_779_513_082_320_876_798_154_814_105_17;

/// Half of [`RAD_PER_DEG`]: degrees to half angles in radians (Euler → quaternion).
pub(crate) const HALF_RAD_PER_DEG: Real = 0.5 * RAD_PER_DEG;
