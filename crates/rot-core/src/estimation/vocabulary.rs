//! The words of the estimation layer that carry no numbers, shared by both precisions: how an
//! attitude filter ([`Madgwick`](crate::Madgwick), [`Mahony`](crate::Mahony)) advances its
//! attitude each sample, and the interface both filters offer in either precision.

use crate::Error;

/// What every attitude filter of rot offers ([`Madgwick`](crate::Madgwick) and
/// [`Mahony`](crate::Mahony), in `f32` at the crate root and in `f64` under
/// [`rot_core::f64`](mod@crate::f64)), so that code written once takes either filter in either
/// precision: one update whether or not the sample has a magnetometer reading, the slice
/// `run`, and the attitude.
///
/// ```
/// use rot_core::{glam::Vec3, AttitudeFilter, Madgwick, Mahony, Rotation};
/// // One loop for any filter: a level sensor at rest, with or without a magnetometer.
/// fn settle<F: AttitudeFilter<Real = f32, Vec3 = Vec3, Rotation = Rotation>>(
///     mut f: F,
///     mag: Option<Vec3>,
/// ) -> Result<Rotation, rot_core::Error> {
///     for _ in 0..2000 {
///         f.update_with(Vec3::new(1e-3, 0.0, 0.0), Vec3::new(0.0, 0.0, 9.81), mag, 0.01)?;
///     }
///     Ok(f.attitude())
/// }
/// let tilted = Rotation::from_rotation_x(0.5);
/// let q = settle(Madgwick::new(0.1)?.with_attitude(tilted), None)?;
/// assert!(q.angle() < 1e-3); // the tilt has been corrected away
/// let q = settle(Mahony::new(1.0, 0.3)?.with_attitude(tilted), Some(Vec3::new(0.0, 20.0, -40.0)))?;
/// assert!(q.angle() < 1e-3); // tilt and heading: the field's north is Mahony's world +y
/// # Ok::<(), rot_core::Error>(())
/// ```
pub trait AttitudeFilter: Copy {
    /// The scalar type of the filter's precision (`f32` or `f64`).
    type Real: Copy;
    /// The vector type of the readings (glam's `Vec3` or `DVec3`).
    type Vec3: Copy;
    /// The rotation type of the attitude (`rot_core::Rotation` or `rot_core::f64::Rotation`).
    type Rotation: Copy;

    /// One update with the gyroscope reading `gyr` (body axes, rad/s), the accelerometer
    /// reading `acc` (specific force, body axes), the magnetometer reading `mag` if the sample
    /// has one, and the sample interval `dt` (seconds): the filter's `update` for `None`, its
    /// `update_marg` for `Some`. Returns the new attitude.
    ///
    /// # Errors
    /// Those of `update` and `update_marg`: [`Error::NonFinite`] for a non-finite reading or
    /// `dt` (or a step that overflows), [`Error::OutOfRange`] for `dt ≤ 0`; the state is then
    /// unchanged.
    fn update_with(
        &mut self,
        gyr: Self::Vec3,
        acc: Self::Vec3,
        mag: Option<Self::Vec3>,
        dt: Self::Real,
    ) -> Result<Self::Rotation, Error>;

    /// The filter's `run` over a recording: sample `k` is `gyr[k]`, `acc[k]` (and `mag[k]`),
    /// all `dt` apart; `out[k]` is the attitude after it.
    ///
    /// # Errors
    /// Those of the filter's `run` ([`Error::LengthMismatch`] and the errors of the updates);
    /// on error neither `out` nor the filter has changed.
    fn run(
        &mut self,
        gyr: &[Self::Vec3],
        acc: &[Self::Vec3],
        mag: Option<&[Self::Vec3]>,
        dt: Self::Real,
        out: &mut [Self::Rotation],
    ) -> Result<(), Error>;

    /// The current attitude estimate (body → world).
    fn attitude(&self) -> Self::Rotation;
}

/// How an attitude filter advances its attitude over one sample, from the rate of change `q̇`
/// it has formed (gyroscope plus correction).
///
/// Both filters define `q̇ = ½ q ⊗ ω` for a body rate `ω` (Madgwick adds a term along the
/// normalised gradient, Mahony corrects `ω` itself); the two steps differ only in how `q̇` is
/// applied over the sample interval `dt`.
///
/// ```
/// use rot_core::{glam::Vec3, FilterStep, Mahony};
/// let mut exact = Mahony::new(1.0, 0.3)?.with_step(FilterStep::Exact);
/// let mut first = Mahony::new(1.0, 0.3)?; // FilterStep::FirstOrder, as the filters are defined
/// let (gyr, acc) = (Vec3::new(0.0, 0.0, 2.0), Vec3::new(0.0, 0.0, 9.81));
/// let a = exact.update(gyr, acc, 0.5)?;   // a turn of 1 rad about z (gravity along z: no correction)
/// let b = first.update(gyr, acc, 0.5)?;   // the first-order step: atan(0.5)·2 = 0.927 rad
/// assert!((a.angle() - 1.0).abs() < 1e-6 && (b.angle() - 0.927_295_2).abs() < 1e-6);
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum FilterStep {
    /// `q ← normalise(q + q̇·dt)`: the first-order (Euler) step followed by normalisation, as
    /// the filters are defined by their authors and as the `ahrs` package and the C originals
    /// implement them. The default, and the one that agrees with `ahrs` to rounding.
    #[default]
    FirstOrder,
    /// `q ← q ⊗ exp(ω dt / 2)`: the exact step of [`Rotation::integrate`](crate::Rotation::integrate)
    /// for the body rate `ω = 2·vec(q⁻¹ ⊗ q̇)` the filter has formed (the part of `q̇` tangent
    /// to the unit sphere; the radial part is what the first-order step's normalisation
    /// removes). No truncation error in the gyroscope integration at any step length; a
    /// deviation from the reference algorithms: results differ from `ahrs` by the first-order
    /// step's own error (on the reference runs of `tests/ahrs_reference.rs`, 100 and 250 Hz,
    /// rates up to 1.5 rad/s: up to 6.9e-4 rad).
    Exact,
}
