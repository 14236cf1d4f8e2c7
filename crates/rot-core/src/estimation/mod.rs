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

/// The world's up axis (`+z`) in body coordinates for the attitude `q` (body → world): the third
/// row of `q`'s matrix, `R(q)ᵀ·[0, 0, 1]`.
#[inline]
fn up_in_body(q: Quat) -> Vec3 {
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    Vec3::new(
        2.0 * (x * z - w * y),
        2.0 * (w * x + y * z),
        2.0 * (0.5 - x * x - y * y),
    )
}

/// The gyroscope part of the first-order step: `A = q + ½·dt·q ⊗ ω` and its squared length
/// `|A|² = |q|²·(1 + |½·dt·ω|²)`, exact in real arithmetic because `q ⊗ (ω, 0)` is orthogonal
/// to `q` in ℝ⁴ and has length `|q|·|ω|`; computed so, `|A|²` is known without waiting for `A`
/// and has no cancellation. Both are finite whenever `|A|²` is.
#[inline(always)]
fn rate_step(q: Quat, omega: Vec3, dt: Real) -> (Quat, Real) {
    let w = omega * (0.5 * dt);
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
