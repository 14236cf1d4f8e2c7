//! Euler angles along a time series: unwrapped into continuous angles, and wrapped back into
//! the canonical ranges.

use super::{consts, Error, EulerAngles, Real};
use crate::{Convention, EulerFrame};

/// The nearest integer to `x` (halves away from zero); `x` itself once it is too large to
/// have a fraction. No `round` in `core`, so by a cast, which saturates and never panics.
#[inline]
fn nearest_integer(x: Real) -> Real {
    if x.is_nan() || x.abs() >= 1.0 / Real::EPSILON {
        return x;
    }
    let half = if x < 0.0 { -0.5 } else { 0.5 };
    ((x + half) as i64) as Real
}

/// `x` plus the multiple of 2π that brings it nearest to `target`.
#[inline]
fn near(x: Real, target: Real) -> Real {
    x + consts::TAU * nearest_integer((target - x) / consts::TAU)
}

/// `x` reduced into `[−π, π]`.
#[inline]
fn wrap_angle(x: Real) -> Real {
    near(x, 0.0)
}

/// The other triple of the same rotation: `(a + π, π − b, c + π)` for Tait-Bryan sequences,
/// `(a + π, −b, c + π)` for proper Euler sequences.
#[inline]
fn other_triple(convention: Convention, [a, b, c]: [Real; 3]) -> [Real; 3] {
    let pi = consts::PI;
    let b = if convention.is_proper() { -b } else { pi - b };
    [a + pi, b, c + pi]
}

/// At gimbal lock the rotation depends only on `a + σ·c`; returns `Some(σ)` (`±1`) if the
/// middle angle `b` is within [`EulerAngles::GIMBAL_LOCK_THRESHOLD`] of its singularity.
///
/// Proper Euler `i j i`: `R_j(0) = I` gives `a + c`; `R_j(π) R_i(c) = R_i(−c) R_j(π)` gives
/// `a − c`. Tait-Bryan `i j k` (intrinsic): `R_j(±π/2)` takes axis `k` onto `±(j × k)`, which
/// is `±i` for a cyclic sequence (`xyz`, `yzx`, `zxy`) and `∓i` otherwise, so `σ` is the
/// sequence's parity times the sign of `sin b`; the extrinsic sequence is the intrinsic one
/// reversed, of the opposite parity. Derivation: `docs/derivations.md#unwrapping-euler-angles`.
#[inline]
fn lock_sign(convention: Convention, b: Real) -> Option<Real> {
    let t = EulerAngles::GIMBAL_LOCK_THRESHOLD;
    let (s, c) = crate::math::sin_cos(b);
    if convention.is_proper() {
        (s.abs() <= t).then_some(if c < 0.0 { -1.0 } else { 1.0 })
    } else {
        if c.abs() > t {
            return None;
        }
        let [i, j, _] = convention.axes();
        let cyclic = (j.index() + 3 - i.index()) % 3 == 1;
        let parity = if cyclic { 1.0 } else { -1.0 };
        let frame = match convention.frame {
            EulerFrame::Intrinsic => 1.0,
            EulerFrame::Extrinsic => -1.0,
        };
        Some(parity * frame * if s < 0.0 { -1.0 } else { 1.0 })
    }
}

/// Squared distance between two triples.
#[inline]
fn dist2(x: [Real; 3], y: [Real; 3]) -> Real {
    (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2])
}

/// The triple of the rotation `angles` nearest the previous unwrapped triple `prev`.
fn unwrap_one(convention: Convention, prev: [Real; 3], angles: [Real; 3]) -> [Real; 3] {
    let b = near(angles[1], prev[1]);
    if let Some(sigma) = lock_sign(convention, b) {
        // Only s = a + σc is defined: keep the previous split d = a − σc.
        let d = prev[0] - sigma * prev[2];
        let s = near(angles[0] + sigma * angles[2], prev[0] + sigma * prev[2]);
        return [0.5 * (s + d), b, sigma * 0.5 * (s - d)];
    }
    let nearest = |t: [Real; 3]| {
        [
            near(t[0], prev[0]),
            near(t[1], prev[1]),
            near(t[2], prev[2]),
        ]
    };
    let first = nearest(angles);
    let second = nearest(other_triple(convention, angles));
    if dist2(second, prev) < dist2(first, prev) {
        second
    } else {
        first
    }
}

/// `Err(NonFinite)` unless every angle is finite.
fn check_finite(angles: &[[Real; 3]]) -> Result<(), Error> {
    if angles.iter().flatten().all(|a| a.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite)
    }
}

/// Unwraps a time series of Euler triples (radians, in `convention`) in place, so that the
/// angles change continuously: each triple becomes the triple of the same rotation nearest
/// (in the sum of squared differences) to the one before it.
///
/// For each sample two triples describe its rotation, the one given and the other,
/// `(a + π, π − b, c + π)` (Tait-Bryan) or `(a + π, −b, c + π)` (proper Euler); each of their
/// angles is moved by the multiple of 2π that brings it nearest the previous sample's, and the
/// nearer of the two is kept. So where the middle angle passes its limit (a Tait-Bryan pitch
/// through ±π/2, a proper middle angle through 0 or π) the sequence switches to the other
/// triple instead of jumping. At gimbal lock (the middle angle within
/// [`EulerAngles::GIMBAL_LOCK_THRESHOLD`] of its singularity) only one combination `a ± c` of
/// the first and third angles is defined; the other, the split between them, is kept from the
/// previous sample. The first sample is left as it is.
///
/// Every triple still describes the same rotation as before (to rounding). Near, but not at,
/// gimbal lock the first and third angles of any continuous description change fast, and so
/// do these. [`wrap_euler`] takes the triples back into the canonical ranges.
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite angle; the slice is then unchanged.
///
/// ```
/// use rot_core::{unwrap_euler, Convention, Rotation};
/// let c = Convention::YAW_PITCH_ROLL;
/// // Yaw turning steadily through ±180°: canonical angles jump from π to −π.
/// let mut angles: Vec<[f32; 3]> = (0..8)
///     .map(|k| Rotation::from_euler(c, [2.5 + 0.2 * k as f32, 0.1, 0.0]).unwrap())
///     .map(|r| r.to_euler(c).angles)
///     .collect();
/// assert!(angles[7][0] < 0.0);
/// unwrap_euler(c, &mut angles)?;
/// assert!((angles[7][0] - 3.9).abs() < 1e-5); // continues past π
/// # Ok::<(), rot_core::Error>(())
/// ```
pub fn unwrap_euler(convention: Convention, angles: &mut [[Real; 3]]) -> Result<(), Error> {
    check_finite(angles)?;
    let mut prev: Option<[Real; 3]> = None;
    for t in angles.iter_mut() {
        if let Some(p) = prev {
            *t = unwrap_one(convention, p, *t);
        }
        prev = Some(*t);
    }
    Ok(())
}

/// Wraps Euler triples (radians, in `convention`) in place back into the canonical ranges of
/// [`Rotation::to_euler`](super::Rotation::to_euler): first and third angle in `[−π, π]`, the
/// middle one in `[−π/2, π/2]` (Tait-Bryan) or `[0, π]` (proper Euler), switching to the other
/// triple of the same rotation where the middle angle is out of its range.
///
/// Away from gimbal lock the result is `to_euler` of the same rotation, to rounding (up to the
/// choice of `−π` or `π` at the ends of a range). At gimbal lock it keeps the given split
/// between the first and third angle instead of moving it all into the first, so it is the
/// same rotation but not `to_euler`'s triple. The inverse of [`unwrap_euler`]: wrapping an
/// unwrapped canonical series gives it back.
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite angle; the slice is then unchanged.
///
/// ```
/// use rot_core::{wrap_euler, Convention};
/// let mut angles = [[3.9f32, 0.1, 0.0], [1.0, 2.0, 0.5]];
/// wrap_euler(Convention::YAW_PITCH_ROLL, &mut angles)?;
/// assert!((angles[0][0] - (3.9 - core::f32::consts::TAU)).abs() < 1e-6);
/// // pitch 2.0 is past 90°: the other triple, (1 + π, π − 2, 0.5 + π), wrapped
/// assert!((angles[1][1] - (core::f32::consts::PI - 2.0)).abs() < 1e-6);
/// # Ok::<(), rot_core::Error>(())
/// ```
pub fn wrap_euler(convention: Convention, angles: &mut [[Real; 3]]) -> Result<(), Error> {
    check_finite(angles)?;
    for t in angles.iter_mut() {
        let [a, b, c] = *t;
        let b = wrap_angle(b);
        let out_of_range = if convention.is_proper() {
            b < 0.0
        } else {
            b.abs() > consts::FRAC_PI_2
        };
        let [a, b, c] = if out_of_range {
            other_triple(convention, [a, b, c])
        } else {
            [a, b, c]
        };
        *t = [wrap_angle(a), wrap_angle(b), wrap_angle(c)];
    }
    Ok(())
}
