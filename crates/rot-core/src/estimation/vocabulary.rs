//! The words of the estimation layer that carry no numbers, shared by both precisions: how an
//! attitude filter ([`Madgwick`](crate::Madgwick), [`Mahony`](crate::Mahony)) advances its
//! attitude each sample.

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
