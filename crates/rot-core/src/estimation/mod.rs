//! Orientation from measurements: the rotation that best aligns two sets of vectors (Wahba's
//! problem), the attitude from gravity and a magnetic field (TRIAD), and the Madgwick and
//! Mahony attitude filters.
//!
//! This file is compiled once per precision (see `lib.rs`); [`FilterStep`](crate::FilterStep),
//! which carries no numbers, is shared (`vocabulary.rs`).
//!
//! - `align.rs`: [`Rotation::align_vectors`] and its result [`Alignment`];
//! - `triad.rs`: [`Rotation::from_gravity_and_field`], built on `align_vectors`;
//! - `madgwick.rs`: the [`Madgwick`] filter;
//! - `mahony.rs`: the [`Mahony`] filter;
//! - this file: the sample checks, steps and `run` loop both filters share.
//!
//! Every attitude here is read as every [`Rotation`] of rot is when it describes an
//! orientation: it turns body (sensor) coordinates into world coordinates.

use super::time::check_dt;
use super::{Quat, Real, Rotation, Vec3, Vec4};
use glam::Vec4Swizzles;
use crate::{math, Error, RateFrame};

mod align;
mod madgwick;
mod mahony;
mod triad;

pub use align::*;
pub use madgwick::*;
pub use mahony::*;

// The sample checks and steps both filters share.

/// `Err(NonFinite)` unless every reading and `dt` are finite; then `Err(OutOfRange)` unless
/// `dt > 0` (the time layer's check of `dt`).
#[inline]
fn check_sample(readings: [Vec3; 3], dt: Real) -> Result<(), Error> {
    if !(readings[0].is_finite() & readings[1].is_finite() & readings[2].is_finite()) {
        return Err(Error::NonFinite);
    }
    check_dt(dt)
}

/// `Err(OutOfRange)` unless the gain is finite and `≥ 0`.
#[inline]
fn check_gain(gain: Real, what: &'static str) -> Result<(), Error> {
    if gain.is_finite() && gain >= 0.0 {
        Ok(())
    } else {
        Err(Error::OutOfRange { what })
    }
}

/// Whether a gyroscope reading counts as zero for the filters' guard: its squared length is 0
/// (the reading is zero, or so small that its square underflows; `ahrs` tests `norm(gyr) == 0`,
/// which is the same test).
#[inline]
fn is_zero(v: Vec3) -> bool {
    v.length_squared() == 0.0
}

/// The direction of a finite reading, or `None` if its squared length is 0 (the filters skip a
/// correction then, as `ahrs` does for `norm(v) == 0`). A reading so large that its squared
/// length overflows is scaled first, so its direction is still exact.
#[inline]
fn direction(v: Vec3) -> Option<Vec3> {
    let n2 = v.length_squared();
    if n2 > 0.0 && n2 < Real::INFINITY {
        Some(v * (1.0 / math::sqrt(n2)))
    } else if n2 == 0.0 {
        None
    } else {
        Some(direction_of_huge(v))
    }
}

/// The direction of a finite vector whose squared length overflows. Inlined (a call here would
/// make the common path save and restore its vector registers around it).
#[inline(always)]
fn direction_of_huge(v: Vec3) -> Vec3 {
    let u = v * (1.0 / v.abs().max_element());
    u * (1.0 / math::sqrt(u.length_squared()))
}

/// `[U, 0]`, `U = R(q)ᵀ·[0, 0, 1] / 2 = [xz − wy, wx + yz, ½ − x² − y²]`, for `q` as
/// `[x, y, z, w]`.
#[inline(always)]
fn up_half(q: Vec4) -> Vec4 {
    let n = -q;
    q.xxxx() * Vec4::new(q.z, q.w, n.x, 0.0)
        + q.yyyy() * Vec4::new(n.w, q.z, n.y, 0.0)
        + Vec4::new(0.0, 0.0, 0.5, 0.0)
}

/// `[W, 0]`, `W = R(q)ᵀ·[0, 1, 0] / 2 = [xy + wz, ½ − x² − z², yz − wx]` (half the second
/// row of `q`'s matrix), for `q` as `[x, y, z, w]`.
#[inline(always)]
fn north_half(q: Vec4) -> Vec4 {
    let n = -q;
    q.xxxx() * Vec4::new(q.y, n.x, n.w, 0.0)
        + q.zzzz() * Vec4::new(q.w, n.z, q.y, 0.0)
        + Vec4::new(0.0, 0.5, 0.0, 0.0)
}

/// `[v/2, 0]`.
#[inline(always)]
fn half(v: Vec3) -> Vec4 {
    Vec4::new(0.5 * v.x, 0.5 * v.y, 0.5 * v.z, 0.0)
}

/// The gyroscope part of the first-order step for the half-step rotation vector
/// `w = ½·dt·ω`: `A = q + q ⊗ (w, 0)` and its squared length `|A|² = |q|²·(1 + |w|²)`, exact
/// in real arithmetic because `q ⊗ (w, 0)` is orthogonal to `q` in ℝ⁴ and has length
/// `|q|·|w|`; computed so, `|A|²` is known without waiting for `A` and has no cancellation.
/// Both are finite whenever `|A|²` is.
#[inline(always)]
fn rate_step(q: Quat, w: Vec3) -> (Quat, Real) {
    let n2q = q.length_squared();
    (q + q * pure(w), n2q + n2q * w.length_squared())
}

/// `p / |p|` given `n2 = |p|²` (to rounding), or `Err(NonFinite)` unless `n2` is finite and
/// positive (a step so long that it overflows, or cancels `q`).
#[inline(always)]
fn normalised(p: Quat, n2: Real) -> Result<Rotation, Error> {
    if n2 > 0.0 && n2 < Real::INFINITY {
        Ok(Rotation::from_quat_unchecked(p / math::sqrt(n2)))
    } else {
        Err(Error::NonFinite)
    }
}

/// The exact step `q ⊗ exp(ω dt / 2)` of the time layer, or `Err(NonFinite)` if `ω·dt`
/// overflows.
#[inline]
fn exact(q: Rotation, omega: Vec3, dt: Real) -> Result<Rotation, Error> {
    let r = q.integrate_unchecked(omega, dt, RateFrame::Body);
    if r.to_quat().is_finite() {
        Ok(r)
    } else {
        Err(Error::NonFinite)
    }
}

/// `Err(LengthMismatch)` unless `found == expected`.
#[inline]
fn check_len(expected: usize, found: usize) -> Result<(), Error> {
    if expected == found {
        Ok(())
    } else {
        Err(Error::LengthMismatch { expected, found })
    }
}

/// The pure quaternion `(v, 0)`.
#[inline]
fn pure(v: Vec3) -> Quat {
    Quat::from_xyzw(v.x, v.y, v.z, 0.0)
}

/// The `run` of both filters: checks the lengths (`acc`, `mag` and `out` against `gyr`) and
/// `dt`, runs the updates once on a copy of `filter` (so that nothing is written if a sample
/// is rejected), then on `filter` itself, writing the attitude after sample `k` to `out[k]`:
/// `imu` for each sample when `mag` is `None`, `marg` otherwise.
#[inline]
fn run<F: Copy>(
    filter: &mut F,
    imu: impl Fn(&mut F, Vec3, Vec3, Real) -> Result<Rotation, Error>,
    marg: impl Fn(&mut F, Vec3, Vec3, Vec3, Real) -> Result<Rotation, Error>,
    (gyr, acc, mag): (&[Vec3], &[Vec3], Option<&[Vec3]>),
    dt: Real,
    out: &mut [Rotation],
) -> Result<(), Error> {
    let n = gyr.len();
    check_len(n, acc.len())?;
    check_len(n, out.len())?;
    if let Some(mag) = mag {
        check_len(n, mag.len())?;
    }
    check_sample([Vec3::ZERO; 3], dt)?;
    let mut trial = *filter;
    match mag {
        None => {
            for (&g, &a) in gyr.iter().zip(acc) {
                imu(&mut trial, g, a, dt)?;
            }
            for ((&g, &a), slot) in gyr.iter().zip(acc).zip(out.iter_mut()) {
                *slot = imu(filter, g, a, dt)?;
            }
        }
        Some(mag) => {
            for ((&g, &a), &m) in gyr.iter().zip(acc).zip(mag) {
                marg(&mut trial, g, a, m, dt)?;
            }
            for (((&g, &a), &m), slot) in gyr.iter().zip(acc).zip(mag).zip(out.iter_mut()) {
                *slot = marg(filter, g, a, m, dt)?;
            }
        }
    }
    Ok(())
}
