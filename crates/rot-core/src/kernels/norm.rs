//! Lengths and normalisation of glam vectors without overflow or underflow.

use core::ops::Div;

use super::{Real, Vec3, Vec4};
use crate::math;
use crate::Error;

/// The glam vectors the robust normalisation works on (`Vec3`, `Vec4` of this precision).
trait Vector: Copy + Div<Real, Output = Self> {
    /// Every component is finite.
    fn finite(self) -> bool;
    /// The largest `|component|`.
    fn max_abs(self) -> Real;
    /// The Euclidean length (of a vector whose largest component is 1 here: no overflow or
    /// underflow).
    fn len(self) -> Real;
}

macro_rules! vector {
    ($($v:ty),*) => {$(
        impl Vector for $v {
            #[inline(always)]
            fn finite(self) -> bool {
                self.is_finite()
            }
            #[inline(always)]
            fn max_abs(self) -> Real {
                self.abs().max_element()
            }
            #[inline(always)]
            fn len(self) -> Real {
                self.length()
            }
        }
    )*};
}
vector!(Vec3, Vec4);

/// The one robust normalisation: `v / |v|` and `|v|`, with `v` first divided by its largest
/// magnitude, so that vectors near `Real::MAX` or in the subnormal range normalise correctly.
/// `|v|` may overflow to infinity; the direction never does.
///
/// Returns `Err(NonFinite)` for NaN or infinite components and `Err(ZeroNorm)` for zero.
#[inline]
fn direction_and_length<V: Vector>(v: V) -> Result<(V, Real), Error> {
    if !v.finite() {
        return Err(Error::NonFinite);
    }
    let m = v.max_abs();
    if m == 0.0 {
        return Err(Error::ZeroNorm);
    }
    let s = v / m;
    let l = s.len();
    Ok((s / l, l * m))
}

/// `q / |q|` by [`direction_and_length`], except that a quaternion already unit to rounding
/// (`|q|²` within `4ε` of 1) is kept bit for bit, so that normalising a unit quaternion (e.g.
/// one read back from its own output) never changes it.
///
/// Returns `Err(NonFinite)` for NaN or infinite components and `Err(ZeroNorm)` for zero.
pub(crate) fn normalize_robust(v: Vec4) -> Result<Vec4, Error> {
    let n2 = v.length_squared();
    if math::abs(n2 - 1.0) <= 4.0 * Real::EPSILON {
        return Ok(v);
    }
    direction_and_length(v).map(|(d, _)| d)
}

/// `v / |v|` for a 3-vector by [`direction_and_length`], together with `|v|`.
pub(crate) fn normalize3_robust(v: Vec3) -> Result<(Vec3, Real), Error> {
    direction_and_length(v)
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
