//! The words of the time layer that carry no numbers, shared by both precisions: the frame an
//! angular velocity is expressed in, and the gyroscope integration methods (the functions that
//! use them are in `velocity.rs`, `integrate.rs` and `gyro.rs`).

/// The axes an angular velocity `ω` is expressed in: the rotating body's own axes, or the fixed
/// world axes.
///
/// For an attitude `R(t)` (body coordinates to world coordinates, as every [`Rotation`] of rot
/// is read when it describes an orientation), the two are related by `ω_body = R⁻¹ ω_world`:
/// the body-frame rate is the world-frame rate seen from the body's axes. A gyroscope strapped
/// to the body measures `ω_body`. In quaternions, `q̇ = ½ q ω_body = ½ ω_world q` (the rates as
/// pure quaternions).
///
/// This is not the intrinsic/extrinsic choice of an Euler-angle convention ([`EulerFrame`]),
/// nor a named axis convention ([`Axes`]).
///
/// [`Rotation`]: crate::Rotation
/// [`EulerFrame`]: crate::EulerFrame
/// [`Axes`]: crate::Axes
///
/// ```
/// use rot_core::{glam::Vec3, RateFrame, Rotation};
/// let r = Rotation::from_rotation_z(core::f32::consts::FRAC_PI_2);
/// let omega_world = Vec3::new(0.0, 1.0, 0.0);
/// let omega_body = r.inverse() * omega_world; // ω_body = R⁻¹ ω_world
/// let a = r.integrate(omega_body, 0.1, RateFrame::Body)?;
/// let b = r.integrate(omega_world, 0.1, RateFrame::World)?;
/// assert!(a.approx_eq(b, 1e-6));
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RateFrame {
    /// `ω` in the rotating body's axes (what a strapped-down gyroscope measures):
    /// `q̇ = ½ q ω`, a step is `q · exp(ω dt / 2)`.
    Body,
    /// `ω` in the fixed world axes: `q̇ = ½ ω q`, a step is `exp(ω dt / 2) · q`.
    World,
}

/// How rate samples `ω₀, ω₁` (the body rates at the start and end of a step of length `dt`)
/// become the step's rotation vector `φ`.
///
/// Every method of both input models applies its `φ` exactly (`q ← q · exp(φ/2)`), so they
/// differ only in how `φ` is estimated. Their drift, measured on a coning motion (`β = 0.1`
/// rad, 2 Hz, 10⁶ steps at 1 kHz, f64; `tests/time_drift.rs`, the full table with f32 and the
/// command in `docs/derivations.md#gyro-drift-on-a-coning-motion`):
///
/// | method | samples | order | latency | final attitude error (rad) |
/// |---|---|---|---|---|
/// | `q += q̇·dt; normalise` (what not to do) | rates | 1 | none | 8.3e-4 |
/// | [`RateMethod::ZeroOrderHold`] | rates | 1 | none | 8.2e-4 |
/// | [`RateMethod::SecondOrder`] | rates | 2 | one sample | 1.6e-3 |
/// | [`DeltaAngleMethod::Uncorrected`] | increments | 2 | none | 1.6e-3 |
/// | [`DeltaAngleMethod::Coning`] | increments | 3 | none | 5.4e-8 |
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RateMethod {
    /// Zero-order hold: the rate at the start of the step is held over it, `φ = ω₀·dt`.
    /// First order (global error `O(h)`); needs no later sample (no latency).
    ZeroOrderHold,
    /// The second-order step for a rate that varies linearly over the step:
    /// `φ = ½(ω₀ + ω₁)·dt + (dt²/12)·ω₀ × ω₁`, the trapezoid rule plus the coning term of the
    /// rotation-vector equation (Bortz 1971) for that rate. Second order (global error
    /// `O(h²)`); needs the sample at the end of the step (one sample of latency). Under coning
    /// it drifts as much as [`DeltaAngleMethod::Uncorrected`]: the drift of the linear-rate
    /// model itself (`docs/derivations.md#a-coning-motion-in-closed-form`).
    SecondOrder,
}

/// How delta-angle increments `Δθₖ` (the integral of the body rate over sample interval `k`,
/// as IMU FIFOs deliver them) become the step's rotation vector `φₖ` (measured drift: see
/// [`RateMethod`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum DeltaAngleMethod {
    /// Each increment taken as the rotation vector, `φₖ = Δθₖ`: exact when the rate's
    /// direction is fixed over the interval, otherwise it misses the coning term (a
    /// systematic drift under coning motion). Global error `O(h²)`; no latency.
    Uncorrected,
    /// The coning correction of Bortz (1971) and Savage (1998, "Strapdown inertial navigation
    /// integration algorithm design, part 1", the one-sample-plus-previous form):
    /// `φₖ = Δθₖ + (1/12)·Δθₖ₋₁ × Δθₖ`, exact to second order for a rate that varies linearly
    /// across the two intervals (`Δθ₋₁ = 0` for the first increment). Global error `O(h³)`
    /// (the dropped terms are of fourth order per step; on the pure coning motion of the drift
    /// test the measured order is 4); uses the previous increment only (no latency).
    Coning,
}
