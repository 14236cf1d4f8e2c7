//! Angular velocity: between two attitudes, from and to the quaternion derivative, and along a
//! sampled sequence.

use super::{check_dt, rotvec_short, Error, Quat, RateFrame, Real, Rotation, Vec3};

impl Rotation {
    /// The constant angular velocity that carries `a` to `b` in the time `dt`, in `frame`.
    ///
    /// Body frame: `ω = log(a⁻¹ b) / dt`; world frame: `ω = log(b a⁻¹) / dt` (`= a ω_body`).
    /// The logarithm is the rotation vector taken the short way (`q` and `−q` give the same
    /// `ω`), computed with `atan2` and the small-angle series, never `acos`: exact for any
    /// relative angle below π and keeping its relative accuracy down to tiny angles. At exactly
    /// a half turn the two ways are equally short; the one of the stored sign is taken.
    /// Inverse of [`Rotation::integrate`]: `angular_velocity(a, a.integrate(ω, dt, f)?, dt, f)`
    /// is `ω` to rounding whenever `|ω|·dt < π`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `dt`, [`Error::OutOfRange`] for `dt ≤ 0`.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RateFrame, Rotation};
    /// let a = Rotation::from_rotation_x(1.0);
    /// let b = a * Rotation::from_rotation_z(0.5);                // turned about the body's z
    /// let w = Rotation::angular_velocity(a, b, 0.25, RateFrame::Body)?;
    /// assert!((w - Vec3::new(0.0, 0.0, 2.0)).length() < 1e-6);    // 0.5 rad in 0.25 s
    /// let w_world = Rotation::angular_velocity(a, b, 0.25, RateFrame::World)?;
    /// assert!((w_world - a * w).length() < 1e-6);                 // ω_world = R ω_body
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    pub fn angular_velocity(
        a: Rotation,
        b: Rotation,
        dt: Real,
        frame: RateFrame,
    ) -> Result<Vec3, Error> {
        check_dt(dt)?;
        let d = match frame {
            RateFrame::Body => a.to_quat().conjugate() * b.to_quat(),
            RateFrame::World => b.to_quat() * a.to_quat().conjugate(),
        };
        Ok(rotvec_short(d) / dt)
    }

    /// The time derivative of this attitude's quaternion when it turns at the angular velocity
    /// `omega` (expressed in `frame`): `q̇ = ½ q ω` (body) or `q̇ = ½ ω q` (world), `ω` as the
    /// pure quaternion `(ω, 0)`.
    ///
    /// The result is tangent to the unit sphere at `q` (`q · q̇ = 0` to rounding). Non-finite
    /// `omega` gives a non-finite result (no check: this is a formula, not a constructor).
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RateFrame, Rotation};
    /// let q = Rotation::from_rotation_y(0.7);
    /// let w = Vec3::new(0.1, -0.2, 0.3);
    /// let qdot = q.derivative(w, RateFrame::Body);
    /// assert!((q.angular_velocity_from_derivative(qdot, RateFrame::Body) - w).length() < 1e-6);
    /// assert!(qdot.dot(q.to_quat()).abs() < 1e-7);
    /// ```
    #[inline]
    #[must_use]
    pub fn derivative(self, omega: Vec3, frame: RateFrame) -> Quat {
        let w = Quat::from_xyzw(omega.x, omega.y, omega.z, 0.0);
        let q = self.to_quat();
        let p = match frame {
            RateFrame::Body => q * w,
            RateFrame::World => w * q,
        };
        p * 0.5
    }

    /// The angular velocity (in `frame`) of this attitude moving with the quaternion derivative
    /// `qdot`: `ω_body = 2 vec(q* q̇)`, `ω_world = 2 vec(q̇ q*)`.
    ///
    /// The inverse of [`Rotation::derivative`]. A `qdot` with a component along `q` (one that
    /// would change the norm, not the rotation) has that component dropped: the result is the
    /// rate of the rotation the normalised quaternion follows. Works with either sign of `q`,
    /// as long as `qdot` is the derivative of the same sign. Non-finite `qdot` gives a
    /// non-finite result.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RateFrame, Rotation};
    /// let q = Rotation::from_rotation_z(1.0);
    /// let w = Vec3::new(0.0, 0.0, 3.0);
    /// let qdot = q.derivative(w, RateFrame::World);
    /// let back = q.angular_velocity_from_derivative(qdot, RateFrame::World);
    /// assert!((back - w).length() < 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn angular_velocity_from_derivative(self, qdot: Quat, frame: RateFrame) -> Vec3 {
        let c = self.to_quat().conjugate();
        let p = match frame {
            RateFrame::Body => c * qdot,
            RateFrame::World => qdot * c,
        };
        2.0 * Vec3::new(p.x, p.y, p.z)
    }
}

/// The angular velocity at every sample of the attitudes `rotations` taken at `times` (strictly
/// increasing, any spacing), in `frame`, written to `out`.
///
/// Central differences on the log map: with `ω₋ = log(q₋⁻¹ q)/h₋` and `ω₊ = log(q⁻¹ q₊)/h₊`
/// the mean body rates over the intervals before and after a sample (lengths `h₋`, `h₊`),
/// `ω = (h₊ ω₋ + h₋ ω₊) / (h₋ + h₊)`, the weighting that cancels the first-order error for
/// uneven spacing (second order in the spacing for a smooth motion). The first and last
/// samples take the one-sided rate of their interval (first order). World rates are the body
/// rates turned by the sample's attitude (`ω_world = R ω_body`). Each logarithm is taken the
/// short way, so `q`/`−q` sign flips between samples change nothing; the motion between two
/// samples is assumed to be less than a half turn.
///
/// # Errors
/// Checked before anything is written:
/// [`Error::LengthMismatch`] if `rotations` or `out` differ in length from `times`
/// (`expected` is `times.len()`); [`Error::OutOfRange`] for fewer than two samples or times
/// that are not strictly increasing; [`Error::NonFinite`] for a non-finite time (or a
/// non-finite difference of two times).
///
/// ```
/// use rot_core::{angular_velocities, glam::Vec3, RateFrame, Rotation};
/// let times = [0.0, 0.1, 0.3, 0.4];
/// let rots = times.map(|t| Rotation::from_rotation_z(2.0 * t)); // 2 rad/s about z
/// let mut w = [Vec3::ZERO; 4];
/// angular_velocities(&times, &rots, RateFrame::Body, &mut w)?;
/// assert!(w.iter().all(|w| (*w - Vec3::new(0.0, 0.0, 2.0)).length() < 1e-5));
/// # Ok::<(), rot_core::Error>(())
/// ```
pub fn angular_velocities(
    times: &[Real],
    rotations: &[Rotation],
    frame: RateFrame,
    out: &mut [Vec3],
) -> Result<(), Error> {
    let n = times.len();
    for len in [rotations.len(), out.len()] {
        if len != n {
            return Err(Error::LengthMismatch {
                expected: n,
                found: len,
            });
        }
    }
    if n < 2 {
        return Err(Error::OutOfRange {
            what: "angular velocities need at least two samples",
        });
    }
    check_times(times)?;
    // The mean body rate over the interval between two samples.
    let mean = |(r0, r1): (&Rotation, &Rotation), (t0, t1): (Real, Real)| {
        let d = r0.to_quat().conjugate() * r1.to_quat();
        rotvec_short(d) / (t1 - t0)
    };
    let to_frame = |r: Rotation, w: Vec3| match frame {
        RateFrame::Body => w,
        RateFrame::World => r * w,
    };
    let pairs = rotations.iter().zip(rotations.iter().skip(1));
    let spans = times.iter().copied().zip(times.iter().copied().skip(1));
    let mut left: Option<(Vec3, Real)> = None;
    for ((pair, span), slot) in pairs.zip(spans).zip(out.iter_mut()) {
        let right = mean(pair, span);
        let h = span.1 - span.0;
        *slot = to_frame(
            *pair.0,
            match left {
                None => right,
                Some((wl, hl)) => (wl * h + right * hl) / (hl + h),
            },
        );
        left = Some((right, h));
    }
    if let (Some(slot), Some(r), Some((w, _))) = (out.last_mut(), rotations.last(), left) {
        *slot = to_frame(*r, w);
    }
    Ok(())
}

/// `Ok` if every time is finite and the times strictly increase with finite differences.
pub(super) fn check_times(times: &[Real]) -> Result<(), Error> {
    if times.iter().any(|t| !t.is_finite()) {
        return Err(Error::NonFinite);
    }
    for w in times.windows(2) {
        let d = w[1] - w[0];
        if !d.is_finite() {
            return Err(Error::NonFinite);
        }
        if d <= 0.0 {
            return Err(Error::OutOfRange {
                what: "times must be strictly increasing",
            });
        }
    }
    Ok(())
}
