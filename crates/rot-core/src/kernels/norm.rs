//! Lengths and normalisation of glam vectors without overflow or underflow.

use super::{Real, Vec3, Vec4};
use crate::math;
use crate::Error;

/// `q / |q|` computed without overflow or underflow: the components are first scaled by the
/// largest magnitude, so quaternions near `Real::MAX` or in the subnormal range normalise
/// correctly.
///
/// Returns `Err(NonFinite)` for NaN or infinite components and `Err(ZeroNorm)` for zero.
pub(crate) fn normalize_robust(v: Vec4) -> Result<Vec4, Error> {
    let n2 = v.length_squared();
    // Already unit to rounding (|q|² within 4ε of 1): keep it bit for bit, so normalising a
    // unit quaternion (e.g. one read back from its own output) never changes it.
    if math::abs(n2 - 1.0) <= 4.0 * Real::EPSILON {
        return Ok(v);
    }
    if !v.is_finite() {
        return Err(Error::NonFinite);
    }
    let m = v.abs().max_element();
    if m == 0.0 {
        return Err(Error::ZeroNorm);
    }
    let s = v / m;
    Ok(s / s.length())
}

/// `|v|` without underflow for tiny components (rotation components are ≤ 1, so no overflow).
#[inline]
pub(crate) fn length3_small(v: Vec3) -> Real {
    let n2 = v.length_squared();
    if n2 >= Real::MIN_POSITIVE {
        return math::sqrt(n2);
    }
    let m = v.abs().max_element();
    if m == 0.0 {
        return 0.0;
    }
    (v / m).length() * m
}

/// `v / |v|` for a 3-vector, robust like [`normalize_robust`], together with `|v|`
/// (which may overflow to infinity; the direction never does).
pub(crate) fn normalize3_robust(v: Vec3) -> Result<(Vec3, Real), Error> {
    if !v.is_finite() {
        return Err(Error::NonFinite);
    }
    let m = v.abs().max_element();
    if m == 0.0 {
        return Err(Error::ZeroNorm);
    }
    let s = v / m;
    let l = s.length();
    Ok((s / l, l * m))
}
