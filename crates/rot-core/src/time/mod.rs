//! Orientation over time: angular velocity, the exact integration step, gyroscope integrators
//! and Euler-angle unwrapping.
//!
//! This file is compiled once per precision (see `lib.rs`); [`RateFrame`](crate::RateFrame),
//! [`RateMethod`](crate::RateMethod) and
//! [`DeltaAngleMethod`](crate::DeltaAngleMethod), which carry no numbers, are shared
//! (`vocabulary.rs`).
//!
//! - `velocity.rs`: [`Rotation::angular_velocity`] between two attitudes, the quaternion
//!   derivative [`Rotation::derivative`] and its inverse, [`angular_velocities`] along a
//!   sampled sequence;
//! - `integrate.rs`: the exact step for a constant rate, [`Rotation::integrate`];
//! - `gyro.rs`: gyroscope streams, as rate samples ([`RateIntegrator`], [`integrate_rates`])
//!   or delta-angle increments ([`DeltaAngleIntegrator`], [`integrate_delta_angles`]);
//! - `unwrap.rs`: [`unwrap_euler`] and [`wrap_euler`] for sequences of Euler triples.
//!
//! Every function here takes the frame of `ω` as an explicit [`RateFrame`](crate::RateFrame)
//! argument, or states that it works in the body frame (gyroscopes).

use super::kernels::rotvec::{ln_unit, mul_exp_pure};
use super::{consts, EulerAngles, Quat, Real, Rotation, Vec3, Vec4};
use crate::{Error, RateFrame};
use glam::Vec4Swizzles;

mod gyro;
mod integrate;
mod unwrap;
mod velocity;

pub use gyro::*;
pub use unwrap::*;
pub use velocity::*;

/// `Err(NonFinite)` for a non-finite `dt`, `Err(OutOfRange)` for `dt ≤ 0`.
#[inline]
pub(super) fn check_dt(dt: Real) -> Result<(), Error> {
    if !dt.is_finite() {
        return Err(Error::NonFinite);
    }
    if dt <= 0.0 {
        return Err(Error::OutOfRange {
            what: "dt must be > 0",
        });
    }
    Ok(())
}

/// The rotation vector of the unit quaternion `q` taken the short way: `2·ln(±q)` with `w ≥ 0`
/// (`atan2`-based, with the series at tiny angles; no `acos`).
#[inline]
fn rotvec_short(q: Quat) -> Vec3 {
    let q = if q.w < 0.0 { -q } else { q };
    2.0 * ln_unit(q)
}

/// The one step `q ← q · exp(ω dt / 2)` (body) or `exp(ω dt / 2) · q` (world), unit to rounding,
/// from the rotation vector `phi = ω dt`.
#[inline]
fn step(q: Rotation, phi: Vec3, frame: RateFrame) -> Rotation {
    step_half(q, 0.5 * phi, frame)
}

/// [`step`] from the half rotation vector `h = ω dt / 2`: the product with the exponential
/// (`mul_exp_pure`), brought back to unit length so that long chains of steps do not drift off
/// the unit sphere.
///
/// One copy per precision in wasm and on bare-metal targets (not inlined into each caller: code
/// size); inlined elsewhere.
#[cfg_attr(any(target_arch = "wasm32", target_os = "none"), inline(never))]
#[cfg_attr(not(any(target_arch = "wasm32", target_os = "none")), inline)]
fn step_half(q: Rotation, h: Vec3, frame: RateFrame) -> Rotation {
    let p = mul_exp_pure(q.to_quat(), h, matches!(frame, RateFrame::World));
    // |p|² in every lane, the pairs summed as `Vec4::length_squared` sums them.
    let pp = p * p;
    let pairs = pp + pp.zwxy();
    let n2 = pairs + pairs.yxwz();
    // Both factors are unit to a few ulp, so |p|² is within a few ulp of 1: one correction
    // step of the inverse square root, `(3 − n²)/2`, is exact to rounding there. Written
    // `(p/2)·(3 − n²)`: the same bits as `p·(1.5 − n²/2)`, with the halving beside the sum.
    Rotation::from_quat_unchecked(Quat::from_vec4((0.5 * p) * (Vec4::splat(3.0) - n2)))
}
