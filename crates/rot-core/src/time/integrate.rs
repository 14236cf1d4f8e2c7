//! The exact step for a constant angular velocity: the exponential map.

use super::{check_dt, step, step_half, Error, RateFrame, Real, Rotation, Vec3};

impl Rotation {
    /// This attitude after turning at the constant angular velocity `omega` (expressed in
    /// `frame`) for the time `dt`: `q · exp(ω dt / 2)` (body) or `exp(ω dt / 2) · q` (world).
    ///
    /// The exact solution of `q̇ = ½ q ω` (or `½ ω q`) for constant `ω`: no truncation error for
    /// any step, any `|ω|·dt` (several turns included). The exponential keeps its accuracy at
    /// tiny angles (polynomials in the squared half angle up to a quarter turn per step, the
    /// closed form of [`Rotation::exp`] beyond) and stays unit for huge ones; the product is
    /// renormalised, so the result is unit to the crate's bounds and long chains of steps do
    /// not drift off the unit sphere. Two steps of `dt` are one step of `2 dt`, to rounding.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `omega` or `dt`, or an `omega · dt` that
    /// overflows; [`Error::OutOfRange`] for `dt ≤ 0` (turn the other way by negating `omega`).
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RateFrame, Rotation};
    /// let r = Rotation::from_rotation_x(0.5);
    /// let body = r.integrate(Vec3::new(0.0, 0.0, 2.0), 0.25, RateFrame::Body)?;
    /// assert!(body.approx_eq(r * Rotation::from_rotation_z(0.5), 1e-6));
    /// let world = r.integrate(Vec3::new(0.0, 0.0, 2.0), 0.25, RateFrame::World)?;
    /// assert!(world.approx_eq(Rotation::from_rotation_z(0.5) * r, 1e-6));
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    pub fn integrate(self, omega: Vec3, dt: Real, frame: RateFrame) -> Result<Rotation, Error> {
        check_dt(dt)?;
        let phi = omega * dt;
        if !phi.is_finite() {
            return Err(Error::NonFinite);
        }
        Ok(step(self, phi, frame))
    }

    /// As [`Rotation::integrate`], unchecked, for hot loops: assumes a finite `omega`, a finite
    /// `dt` and a finite product. Any other input gives a meaningless rotation (never a panic);
    /// `dt ≤ 0` turns backwards.
    #[inline]
    #[must_use]
    pub fn integrate_unchecked(self, omega: Vec3, dt: Real, frame: RateFrame) -> Rotation {
        // `ω·(dt/2)`: the same bits as `(ω·dt)/2` wherever the product is finite and normal.
        step_half(self, omega * (0.5 * dt), frame)
    }
}
