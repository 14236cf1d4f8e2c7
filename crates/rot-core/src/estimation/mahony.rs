//! Mahony's complementary attitude filter with proportional and integral feedback.

use super::{
    check_gain, direction, exact, is_zero, normalised, north_half, rate_step, run, to_world_half,
    up_half, Updates, RUN_HALF_STEP_BOUND,
};
use super::{Quat, Real, Rotation, Vec3, Vec4};
use crate::{math, AttitudeFilter, Error, FilterStep};

/// Mahony's explicit complementary filter (Mahony, Hamel, Pflimlin 2008, "Nonlinear
/// complementary filters on the special orthogonal group", IEEE TAC 53(5), the explicit filter
/// with bias estimation), as the `ahrs` package (0.4.0, `ahrs.filters.Mahony`) implements it:
/// one update per sample on a plain `Copy` state (no heap), any sample rate (`dt` per update).
///
/// Each update measures the misalignment `ω_mes = Σ vᵢ × v̂ᵢ` between the measured directions
/// `vᵢ` (accelerometer, magnetometer, normalised, body axes) and the directions `v̂ᵢ` the
/// current attitude predicts, integrates the bias estimate `b ← b − k_I·ω_mes·dt`, corrects the
/// gyroscope reading to `Ω = ω − b + k_P·ω_mes` and advances the attitude with
/// `q̇ = ½ q ⊗ Ω` by [`FilterStep::FirstOrder`] (`normalise(q + q̇·dt)`, the default) or
/// [`FilterStep::Exact`] (`q ⊗ exp(Ω dt / 2)`).
///
/// # Conventions (the same as `ahrs`)
/// - The attitude `q` maps **body (sensor) coordinates to world coordinates**, as every
///   [`Rotation`] of rot that describes an orientation (`ahrs`'s `q.to_DCM()` is its matrix).
///   `ahrs` stores it `[w, x, y, z]` (scalar first); rot stores `[x, y, z, w]`
///   ([`Rotation::from_wxyz`], [`Rotation::to_wxyz`] convert).
/// - The world's `z` axis is **up**: the predicted gravity direction is `R(q)ᵀ·[0, 0, 1]`; at
///   rest the accelerometer reads the specific force, `+g` along up. Only directions are used,
///   in any units.
/// - With a magnetometer the predicted field is `R(q)ᵀ·[0, |(h_x, h_y)|, h_z]` with
///   `h = R(q)·m` the measured field in world axes: its horizontal part along world **`+y`**,
///   not `+x` as in Madgwick's filter. The filter settles in the world axes **x = east
///   (magnetic), y = magnetic north, z = up** ([`Axes::ENU`](crate::Axes::ENU)).
/// - [`Mahony::bias`] is `ahrs`'s `b` (its `b0` sets the initial value): the estimate of the
///   gyroscope's bias, subtracted from the readings; it is updated and subtracted only in
///   updates that have an accelerometer reading (with a zero accelerometer reading the raw
///   gyroscope reading is integrated and `b` is not used, as `ahrs` does).
/// - The gains have no defaults here; `ahrs`'s are `k_P = 1.0`, `k_I = 0.3` (its keywords
///   `k_P`/`kp`, `k_I`/`ki`). `ahrs` checks them `> 0`; rot also accepts 0 (`k_I = 0`: no bias
///   estimate).
/// - The initial attitude is the identity and the bias zero unless set
///   ([`Mahony::with_attitude`], [`Mahony::with_bias`]); `ahrs`'s batch mode starts from
///   `q0` or the first sample's attitude and applies the updates from the second sample on.
///   To start from the first sample in this filter's own world axes, take
///   `Rotation::from_gravity_and_field(acc, mag, Axes::ENU, 0.0)`. `ahrs`'s
///   `updateIMU(q, gyr, acc, dt)` is one [`Mahony::update`].
///
/// # Guards (as `ahrs`)
/// - A gyroscope reading whose squared length is 0 (zero, or so small its square underflows)
///   leaves the attitude and the bias unchanged.
/// - An accelerometer reading of squared length 0 skips the correction and the bias (in both
///   updates); a magnetometer reading of squared length 0 makes [`Mahony::update_marg`] the
///   IMU update [`Mahony::update`].
/// - No fast inverse square root: every normalisation is a true square root and a division.
///   (`ahrs` renormalises the predicted field `v̂_m`, which is unit to rounding by
///   construction; rot does not repeat that division.)
/// - A zero magnetometer reading in `ahrs`'s `updateMARG` falls back to `updateIMU` with the
///   filter's construction-time `Dt` instead of the `dt` passed; rot uses the `dt` passed.
///
/// Non-finite readings or `dt` are rejected with a typed error and leave the state unchanged;
/// the state is never NaN.
///
/// # Accuracy
/// In `f64` the attitude agrees with `ahrs` 0.4.0 (same gains, readings, initial state) within
/// 1.8e-14 rad and the bias within 3.2e-15 rad/s along runs of 3000 samples; the error against
/// a known truth, for both filters, is tabulated under
/// [Madgwick](super::Madgwick#error-against-a-known-truth).
///
/// ```
/// use rot_core::{glam::Vec3, Mahony};
/// let bias = Vec3::new(0.01, -0.02, 0.0);                // a gyroscope that reads this at rest
/// let mut f = Mahony::new(1.0, 0.3)?;
/// for _ in 0..6000 {
///     f.update(bias, Vec3::new(0.0, 0.0, 9.81), 0.01)?;  // level, at rest, 60 s
/// }
/// assert!((f.bias() - bias).length() < 1e-4);            // the tilt axes' bias is found
/// assert!(f.attitude().angle() < 1e-4);
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mahony {
    attitude: Rotation,
    bias: Vec3,
    k_p: Real,
    k_i: Real,
    step: FilterStep,
}

impl Mahony {
    /// A filter with the proportional gain `k_p` and the integral gain `k_i` (both 1/s), the
    /// identity attitude, a zero bias estimate and [`FilterStep::FirstOrder`].
    ///
    /// # Errors
    /// [`Error::OutOfRange`] unless both gains are finite and `≥ 0`.
    #[inline]
    pub fn new(k_p: Real, k_i: Real) -> Result<Mahony, Error> {
        check_gain(k_p, "k_p must be finite and >= 0")?;
        check_gain(k_i, "k_i must be finite and >= 0")?;
        Ok(Mahony {
            attitude: Rotation::IDENTITY,
            bias: Vec3::ZERO,
            k_p,
            k_i,
            step: FilterStep::FirstOrder,
        })
    }

    /// This filter with its attitude (body → world) set to `q`.
    #[inline]
    #[must_use]
    pub const fn with_attitude(self, q: Rotation) -> Mahony {
        Mahony {
            attitude: q,
            ..self
        }
    }

    /// This filter with its gyroscope-bias estimate set to `bias` (rad/s, body axes); a
    /// non-finite `bias` is replaced by zero, so the state is never NaN.
    #[inline]
    #[must_use]
    pub fn with_bias(self, bias: Vec3) -> Mahony {
        let bias = if bias.is_finite() { bias } else { Vec3::ZERO };
        Mahony { bias, ..self }
    }

    /// This filter advancing its attitude by `step`.
    #[inline]
    #[must_use]
    pub const fn with_step(self, step: FilterStep) -> Mahony {
        Mahony { step, ..self }
    }

    /// The current attitude estimate (body → world).
    #[inline]
    #[must_use]
    pub const fn attitude(&self) -> Rotation {
        self.attitude
    }

    /// The gyroscope-bias estimate (rad/s, body axes): `ahrs`'s integral term `b`, subtracted
    /// from the gyroscope readings.
    #[inline]
    #[must_use]
    pub const fn bias(&self) -> Vec3 {
        self.bias
    }

    /// The proportional gain `k_P`.
    #[inline]
    #[must_use]
    pub const fn k_p(&self) -> Real {
        self.k_p
    }

    /// The integral gain `k_I`.
    #[inline]
    #[must_use]
    pub const fn k_i(&self) -> Real {
        self.k_i
    }

    /// The step this filter advances by.
    #[inline]
    #[must_use]
    pub const fn step(&self) -> FilterStep {
        self.step
    }

    /// One IMU update: the gyroscope reading `gyr` (body axes, rad/s), the accelerometer
    /// reading `acc` (specific force, body axes, any unit) and the sample interval `dt`
    /// (seconds); returns the new attitude (as `ahrs`'s `updateIMU`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite reading or `dt` (or a step that overflows),
    /// [`Error::OutOfRange`] for `dt ≤ 0`; the state is then unchanged.
    #[inline(always)]
    pub fn update(&mut self, gyr: Vec3, acc: Vec3, dt: Real) -> Result<Rotation, Error> {
        self.checked_imu(gyr.x, gyr.y, gyr.z, acc.x, acc.y, acc.z, dt)
    }

    /// One MARG update: as [`Mahony::update`] with the magnetometer reading `mag` (body axes,
    /// any unit) as well (as `ahrs`'s `updateMARG`).
    ///
    /// # Errors
    /// As [`Mahony::update`]; the state is then unchanged.
    #[inline(always)]
    pub fn update_marg(
        &mut self,
        gyr: Vec3,
        acc: Vec3,
        mag: Vec3,
        dt: Real,
    ) -> Result<Rotation, Error> {
        let (g, a, m) = (gyr, acc, mag);
        self.checked_marg(g.x, g.y, g.z, a.x, a.y, a.z, m.x, m.y, m.z, dt)
    }

    /// Runs the filter over a recording: `gyr[k]`, `acc[k]` (and `mag[k]`, for the MARG
    /// filter) are sample `k`, all taken `dt` apart; `out[k]` is the attitude after sample `k`
    /// (the updates of [`Mahony::update`] or [`Mahony::update_marg`], in order). The filter is
    /// left after the last sample.
    ///
    /// Every reading is checked before any is used. Where
    /// `(2·max|ω_i| + |b| + 16·k_P + 16·k_I·dt·n)·dt ≤ 2³²` (`max|ω_i|` the largest gyroscope
    /// component in the recording, `b` the bias estimate, `n` the number of samples) no update
    /// can then fail, and the updates run once; otherwise they run once on a copy of the state
    /// first, to find a step that overflows before anything is written.
    ///
    /// # Errors
    /// Checked before anything is written: [`Error::LengthMismatch`] if `acc`, `mag` or `out`
    /// differ in length from `gyr` (`expected` is `gyr.len()`), and the errors of the updates.
    /// On error neither `out` nor the filter has changed.
    pub fn run(
        &mut self,
        gyr: &[Vec3],
        acc: &[Vec3],
        mag: Option<&[Vec3]>,
        dt: Real,
        out: &mut [Rotation],
    ) -> Result<(), Error> {
        run(self, (gyr, acc, mag), dt, out)
    }

    /// Integrates the bias with the misalignment `ω_mes = 2·half_error` (if any), corrects the
    /// rate and applies the step; commits only a finite result. Always inlined: out of line,
    /// each update would pass the error and the result through memory.
    #[inline(always)]
    fn advance<const CHECK: bool>(
        &mut self,
        q: Quat,
        gyr: Vec3,
        half_error: Option<Vec3>,
        dt: Real,
        step: FilterStep,
    ) -> Result<Rotation, Error> {
        // b ← b − k_I·ω_mes·dt, Ω = ω − b + k_P·ω_mes (with the new b); `(2·k_I)·E` is
        // `k_I·ω_mes` to the bit.
        let bias = match half_error {
            Some(e) => self.bias - ((2.0 * self.k_i) * e) * dt,
            None => self.bias,
        };
        let omega = match half_error {
            Some(e) => gyr - bias + (2.0 * self.k_p) * e,
            None => gyr,
        };
        let next = match step {
            FilterStep::FirstOrder => {
                // `q + q ⊗ (½·dt·Ω)`, its squared length beside it (the same terms, so that
                // the two agree to rounding for any finite step).
                let (p, n2) = rate_step(q, omega * (0.5 * dt));
                normalised::<CHECK>(p, n2)?
            }
            FilterStep::Exact => exact::<CHECK>(self.attitude, omega, dt)?,
        };
        // A finite squared length means a finite bias; only an overflowing one is looked at.
        if CHECK && !(bias.length_squared() < Real::INFINITY || bias.is_finite()) {
            return Err(Error::NonFinite);
        }
        self.attitude = next;
        self.bias = bias;
        Ok(next)
    }
}

impl Updates for Mahony {
    #[inline(always)]
    fn imu<const CHECK: bool>(
        &mut self,
        gyr: Vec3,
        acc: Vec3,
        dt: Real,
        step: FilterStep,
    ) -> Result<Rotation, Error> {
        if is_zero(gyr) {
            return Ok(self.attitude);
        }
        let q = self.attitude.to_quat();
        let half_error = direction(acc).map(|a| a.cross(up_half(Vec4::from(q)).truncate()));
        self.advance::<CHECK>(q, gyr, half_error, dt, step)
    }

    #[inline(always)]
    fn marg<const CHECK: bool>(
        &mut self,
        gyr: Vec3,
        acc: Vec3,
        mag: Vec3,
        dt: Real,
        step: FilterStep,
    ) -> Result<Rotation, Error> {
        if is_zero(gyr) {
            return Ok(self.attitude);
        }
        let q = self.attitude.to_quat();
        // Half the misalignment, `E = a × U + m × (b_y·W + b_z·U) = (a + b_z·m) × U + b_y·m × W`
        // with `U`, `W` half the third and second rows of `R(q)`:
        // `v̂_m = R(q)ᵀ·[0, b_y, b_z] = 2·(b_y·W + b_z·U)`.
        let half_error = match (direction(acc), direction(mag)) {
            (Some(a), Some(m)) => {
                let q = Vec4::from(q);
                // h = R(q)·m = 2·h2.
                let h2 = to_world_half(q, m);
                let by = 2.0 * math::sqrt(h2.x * h2.x + h2.y * h2.y);
                let (u, w) = (up_half(q).truncate(), north_half(q).truncate());
                Some((a + (2.0 * h2.z) * m).cross(u) + by * m.cross(w))
            }
            (Some(a), None) => Some(a.cross(up_half(Vec4::from(q)).truncate())),
            (None, _) => None,
        };
        self.advance::<CHECK>(q, gyr, half_error, dt, step)
    }

    /// With finite readings the directions have length 1 (to rounding; under 2 for any finite
    /// reading), so the half misalignment `E` has `|E| ≤ 8` and each update moves the bias by
    /// at most `16·k_I·dt`: along `n` updates `|b| ≤ |b₀| + 16·k_I·dt·n`, and the corrected
    /// rate `Ω = ω − b + 2·k_P·E` has `|Ω| ≤ 2·max|ω_i| + |b₀| + 16·k_P + 16·k_I·dt·n`. Under
    /// the bound, `|½·dt·Ω| ≤ 2³²`: the first-order step's `|A|² = |q|²·(1 + |½·dt·Ω|²)` is
    /// finite and positive, and so is the exact step's rotation vector `Ω·dt` (a unit rotation
    /// for every finite one); the bias stays finite.
    #[inline]
    fn step(&self) -> FilterStep {
        self.step
    }

    #[inline]
    fn finite_run(&self, gyr_max: Real, dt: Real, n: usize) -> bool {
        let rate =
            2.0 * gyr_max + self.bias.length() + 16.0 * self.k_p + 16.0 * self.k_i * dt * n as Real;
        rate * dt <= RUN_HALF_STEP_BOUND
    }
}

attitude_filter!(Mahony);
