//! Gyroscope streams: rate samples or delta-angle increments, one sample at a time (a plain
//! state for firmware) or over a whole recording (slices).
//!
//! Every method forms a rotation vector `φ` for each step and applies it exactly,
//! `q ← q · exp(φ / 2)`, renormalised (the step of [`Rotation::integrate`]); the methods differ
//! only in how `φ` is estimated from the samples. Rates are body rates, as a strapped-down
//! gyroscope measures them ([`RateFrame::Body`](crate::RateFrame::Body)).
//!
//! Orders are those of the attitude error after a fixed time as the step `h` shrinks, for a
//! smooth motion (the drift test `tests/time_drift.rs` measures them on a coning motion).
//! The measured drift of each method is in the documentation of `RateMethod`.

use super::velocity::check_times;
use super::{check_dt, Error, Real, Rotation, Vec3};
use crate::{DeltaAngleMethod, RateFrame, RateMethod};

/// The rotation vector of a rate step (`ω₀`, `ω₁` finite, `dt` valid), or `Err(NonFinite)` if
/// it overflows.
#[inline]
fn rate_phi(method: RateMethod, w0: Vec3, w1: Vec3, dt: Real) -> Result<Vec3, Error> {
    let phi = match method {
        RateMethod::ZeroOrderHold => w0 * dt,
        RateMethod::SecondOrder => (0.5 * dt) * (w0 + w1) + (dt * dt * (1.0 / 12.0)) * w0.cross(w1),
    };
    if phi.is_finite() {
        Ok(phi)
    } else {
        Err(Error::NonFinite)
    }
}

/// The rotation vector of a delta-angle step, or `Err(NonFinite)` if it overflows.
#[inline]
fn delta_phi(method: DeltaAngleMethod, previous: Vec3, delta: Vec3) -> Result<Vec3, Error> {
    let phi = match method {
        DeltaAngleMethod::Uncorrected => delta,
        DeltaAngleMethod::Coning => delta + (1.0 / 12.0) * previous.cross(delta),
    };
    if phi.is_finite() {
        Ok(phi)
    } else {
        Err(Error::NonFinite)
    }
}

/// `Err(NonFinite)` unless `v` is finite.
#[inline]
fn check_sample(v: Vec3) -> Result<(), Error> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Error::NonFinite)
    }
}

/// An attitude integrated from gyroscope rate samples, one sample at a time: a plain state (no
/// heap, `Copy`) for firmware loops.
///
/// [`RateIntegrator::update`] takes each body-rate sample `ω` with a time step `dt`:
/// - [`RateMethod::ZeroOrderHold`]: `dt` is the time the sample is held for (until the next
///   sample); the attitude advances by `ω·dt` at once, so after the update it is the
///   attitude at the sample's time plus `dt`.
/// - [`RateMethod::SecondOrder`]: `dt` is the time since the previous sample; the step between
///   the previous sample and this one is taken, so after the update the attitude is the one at
///   this sample's time. The first update only records its sample (its `dt` is checked, not
///   used).
///
/// A rejected sample leaves the state unchanged.
///
/// ```
/// use rot_core::{glam::Vec3, RateIntegrator, RateMethod, Rotation};
/// let mut imu = RateIntegrator::new(Rotation::IDENTITY, RateMethod::SecondOrder);
/// for _ in 0..=1000 {
///     imu.update(Vec3::new(0.0, 0.0, 1.0), 0.001)?; // 1 rad/s about z, 1 kHz, 1 s
/// }
/// assert!(imu.attitude().approx_eq(Rotation::from_rotation_z(1.0), 1e-4));
/// assert!(imu.update(Vec3::new(f32::NAN, 0.0, 0.0), 0.001).is_err());
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateIntegrator {
    attitude: Rotation,
    method: RateMethod,
    previous: Option<Vec3>,
}

impl RateIntegrator {
    /// A new integrator at `attitude`, with no sample seen yet.
    #[inline]
    #[must_use]
    pub const fn new(attitude: Rotation, method: RateMethod) -> RateIntegrator {
        RateIntegrator {
            attitude,
            method,
            previous: None,
        }
    }

    /// The current attitude (body to world).
    #[inline]
    #[must_use]
    pub const fn attitude(&self) -> Rotation {
        self.attitude
    }

    /// The method this integrator uses.
    #[inline]
    #[must_use]
    pub const fn method(&self) -> RateMethod {
        self.method
    }

    /// Takes one body-rate sample `omega` (rad/s) and the time step `dt` (seconds; its meaning
    /// per method is in the type's documentation), and returns the new attitude.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite sample or `dt` (or a step that overflows),
    /// [`Error::OutOfRange`] for `dt ≤ 0`; the state is then unchanged.
    pub fn update(&mut self, omega: Vec3, dt: Real) -> Result<Rotation, Error> {
        check_sample(omega)?;
        check_dt(dt)?;
        let w0 = match (self.method, self.previous) {
            (RateMethod::ZeroOrderHold, _) => omega,
            (RateMethod::SecondOrder, Some(w0)) => w0,
            (RateMethod::SecondOrder, None) => {
                self.previous = Some(omega);
                return Ok(self.attitude);
            }
        };
        let phi = rate_phi(self.method, w0, omega, dt)?;
        self.attitude = super::step(self.attitude, phi, RateFrame::Body);
        self.previous = Some(omega);
        Ok(self.attitude)
    }
}

/// An attitude integrated from delta-angle increments, one at a time: a plain state (no heap,
/// `Copy`) for firmware loops. [`DeltaAngleIntegrator::update`] takes the increment `Δθ` of
/// the interval that has just ended; afterwards the attitude is the one at its end.
///
/// ```
/// use rot_core::{glam::Vec3, DeltaAngleIntegrator, DeltaAngleMethod, Rotation};
/// let mut imu = DeltaAngleIntegrator::new(Rotation::IDENTITY, DeltaAngleMethod::Coning);
/// for _ in 0..100 {
///     imu.update(Vec3::new(0.01, 0.0, 0.0))?; // 0.01 rad about x per sample
/// }
/// assert!(imu.attitude().approx_eq(Rotation::from_rotation_x(1.0), 1e-5));
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DeltaAngleIntegrator {
    attitude: Rotation,
    method: DeltaAngleMethod,
    previous: Vec3,
}

impl DeltaAngleIntegrator {
    /// A new integrator at `attitude`, with no increment seen yet (the previous increment is 0).
    #[inline]
    #[must_use]
    pub const fn new(attitude: Rotation, method: DeltaAngleMethod) -> DeltaAngleIntegrator {
        DeltaAngleIntegrator {
            attitude,
            method,
            previous: Vec3::ZERO,
        }
    }

    /// The current attitude (body to world).
    #[inline]
    #[must_use]
    pub const fn attitude(&self) -> Rotation {
        self.attitude
    }

    /// The method this integrator uses.
    #[inline]
    #[must_use]
    pub const fn method(&self) -> DeltaAngleMethod {
        self.method
    }

    /// Takes the delta-angle increment `delta` (radians, body axes) of the interval that has
    /// just ended, and returns the attitude at its end.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite increment (or a corrected one that overflows); the
    /// state is then unchanged.
    pub fn update(&mut self, delta: Vec3) -> Result<Rotation, Error> {
        check_sample(delta)?;
        let phi = delta_phi(self.method, self.previous, delta)?;
        self.attitude = super::step(self.attitude, phi, RateFrame::Body);
        self.previous = delta;
        Ok(self.attitude)
    }
}

/// The sample times of a recording of rate samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sampling<'a> {
    /// A fixed sample period (seconds; the inverse of the rate in Hz), finite and `> 0`.
    Period(Real),
    /// The time of every sample (seconds), strictly increasing, one per sample.
    Times(&'a [Real]),
}

/// Integrates a recording of body-rate samples `rates` (rad/s) from the attitude `initial` at
/// the first sample's time: `out[k]` is the attitude at sample `k` (`out[0] = initial`).
///
/// The step from sample `k` to `k + 1` is `q ← q · exp(φₖ / 2)` with `φₖ` from `ωₖ`, `ωₖ₊₁` and
/// the interval `dtₖ` by `method` (see [`RateMethod`]; [`RateMethod::ZeroOrderHold`] does not
/// use the last sample). The same steps as [`RateIntegrator::update`].
///
/// # Errors
/// Checked before anything is written: [`Error::LengthMismatch`] if `out` (or the times of
/// [`Sampling::Times`]) differ in length from `rates` (`expected` is `rates.len()`);
/// [`Error::NonFinite`] for a non-finite sample, time or period (or a step that overflows);
/// [`Error::OutOfRange`] for a period `≤ 0` or times that are not strictly increasing.
///
/// ```
/// use rot_core::{glam::Vec3, integrate_rates, RateMethod, Rotation, Sampling};
/// let rates = [Vec3::new(0.0, 0.0, 1.0); 11];   // 1 rad/s about z
/// let mut out = [Rotation::IDENTITY; 11];
/// integrate_rates(Rotation::IDENTITY, &rates, Sampling::Period(0.1), RateMethod::SecondOrder,
///     &mut out)?;
/// assert!(out[10].approx_eq(Rotation::from_rotation_z(1.0), 1e-5));
/// # Ok::<(), rot_core::Error>(())
/// ```
pub fn integrate_rates(
    initial: Rotation,
    rates: &[Vec3],
    sampling: Sampling<'_>,
    method: RateMethod,
    out: &mut [Rotation],
) -> Result<(), Error> {
    let n = rates.len();
    if out.len() != n {
        return Err(Error::LengthMismatch {
            expected: n,
            found: out.len(),
        });
    }
    match sampling {
        Sampling::Period(dt) => check_dt(dt)?,
        Sampling::Times(times) => {
            if times.len() != n {
                return Err(Error::LengthMismatch {
                    expected: n,
                    found: times.len(),
                });
            }
            check_times(times)?;
        }
    }
    for &w in rates {
        check_sample(w)?;
    }
    let dt = |k: usize| match sampling {
        Sampling::Period(dt) => dt,
        Sampling::Times(times) => match (times.get(k), times.get(k + 1)) {
            (Some(a), Some(b)) => b - a,
            _ => 0.0,
        },
    };
    // The step rotation vectors are formed twice: first only to check that none overflows, so
    // that `out` is untouched on error.
    for (k, w) in rates.windows(2).enumerate() {
        rate_phi(method, w[0], w[1], dt(k))?;
    }
    let mut q = initial;
    let mut slots = out.iter_mut();
    if let Some(first) = slots.next() {
        *first = q;
    }
    for ((k, w), slot) in rates.windows(2).enumerate().zip(slots) {
        if let Ok(phi) = rate_phi(method, w[0], w[1], dt(k)) {
            q = super::step(q, phi, RateFrame::Body);
        }
        *slot = q;
    }
    Ok(())
}

/// Integrates a recording of delta-angle increments `deltas` (radians, body axes) from the
/// attitude `initial`: `out[k]` is the attitude at the end of interval `k`.
///
/// The step of interval `k` is `q ← q · exp(φₖ / 2)` with `φₖ` by `method` (see
/// [`DeltaAngleMethod`]; the increment before the first is taken as 0). The same steps as
/// [`DeltaAngleIntegrator::update`].
///
/// # Errors
/// Checked before anything is written: [`Error::LengthMismatch`] if `out` differs in length
/// from `deltas` (`expected` is `deltas.len()`); [`Error::NonFinite`] for a non-finite
/// increment (or a corrected one that overflows).
///
/// ```
/// use rot_core::{glam::Vec3, integrate_delta_angles, DeltaAngleMethod, Rotation};
/// let deltas = [Vec3::new(0.0, 0.1, 0.0); 10];
/// let mut out = [Rotation::IDENTITY; 10];
/// integrate_delta_angles(Rotation::IDENTITY, &deltas, DeltaAngleMethod::Coning, &mut out)?;
/// assert!(out[9].approx_eq(Rotation::from_rotation_y(1.0), 1e-5));
/// # Ok::<(), rot_core::Error>(())
/// ```
pub fn integrate_delta_angles(
    initial: Rotation,
    deltas: &[Vec3],
    method: DeltaAngleMethod,
    out: &mut [Rotation],
) -> Result<(), Error> {
    if out.len() != deltas.len() {
        return Err(Error::LengthMismatch {
            expected: deltas.len(),
            found: out.len(),
        });
    }
    let mut previous = Vec3::ZERO;
    for &d in deltas {
        check_sample(d)?;
        delta_phi(method, previous, d)?;
        previous = d;
    }
    let mut state = DeltaAngleIntegrator::new(initial, method);
    for (&d, slot) in deltas.iter().zip(out.iter_mut()) {
        *slot = state.update(d).unwrap_or(state.attitude);
    }
    Ok(())
}
