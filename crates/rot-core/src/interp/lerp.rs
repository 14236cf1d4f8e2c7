//! Linear interpolation of vectors: the lecture's `(1 − t)·a + t·b`, and a monotone form.

use super::{Real, Vec3};

/// Linear interpolation in the lecture's first form, `(1 − t)·a + t·b`.
///
/// Exact at both ends (`t = 0` gives `a`, `t = 1` gives `b`, bit for bit) and symmetric
/// (`lerp(a, b, t)` and `lerp(b, a, 1 − t)` agree to rounding), but not guaranteed monotone in
/// `t` in floating point: for `t` between 0 and 1 a component can step back by an ulp. Use
/// [`lerp_monotone`] when monotonicity matters more than hitting `b` exactly.
///
/// ```
/// use rot_core::{glam::Vec3, lerp};
/// let (a, b) = (Vec3::new(0.1, 0.2, 0.3), Vec3::new(7.0, -1.0, 0.5));
/// assert_eq!(lerp(a, b, 1.0), b);
/// assert_eq!(lerp(a, b, 0.0), a);
/// ```
#[inline]
#[must_use]
pub fn lerp(a: Vec3, b: Vec3, t: Real) -> Vec3 {
    a * (1.0 - t) + b * t
}

/// Linear interpolation in the lecture's second form, `a + t·(b − a)`.
///
/// Monotone in `t` (each component moves one way only, even after rounding) and exact at
/// `t = 0`, but at `t = 1` it gives `a + (b − a)`, which can differ from `b` by an ulp of the
/// larger of `|a|`, `|b|`. Use [`lerp`] when the end point must be hit exactly. Where `b − a`
/// overflows (components of opposite signs near the largest finite value), that component is
/// evaluated on halves and doubled, so the result is never NaN for finite input and `t` in
/// `[0, 1]`.
///
/// ```
/// use rot_core::{glam::Vec3, lerp_monotone};
/// let (a, b) = (Vec3::ZERO, Vec3::new(2.0, 4.0, 8.0));
/// assert_eq!(lerp_monotone(a, b, 0.25), Vec3::new(0.5, 1.0, 2.0));
/// ```
#[inline]
#[must_use]
pub fn lerp_monotone(a: Vec3, b: Vec3, t: Real) -> Vec3 {
    let d = b - a;
    let direct = a + d * t;
    if d.is_finite() {
        return direct;
    }
    // Only the components whose difference overflowed (both ends huge, so halving is exact).
    let (ha, hb) = (a * 0.5, b * 0.5);
    Vec3::select(d.is_finite_mask(), direct, (ha + (hb - ha) * t) * 2.0)
}
