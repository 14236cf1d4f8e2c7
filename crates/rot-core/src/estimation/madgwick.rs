//! Madgwick's gradient-descent attitude filter (gyroscope and accelerometer, optionally a
//! magnetometer).

use super::{
    check_gain, direction, exact, half, is_zero, normalised, rate_step, run, to_world_half,
    up_half, Updates, RUN_HALF_STEP_BOUND,
};
use super::{Quat, Real, Rotation, Vec3, Vec4};
use crate::{math, AttitudeFilter, Error, FilterStep};
use glam::Vec4Swizzles;

/// Madgwick's attitude filter (Madgwick 2010, "An efficient orientation filter for inertial and
/// inertial/magnetic sensor arrays", the gradient-descent algorithm of the report, not the
/// revised AHRS of x-io's later Fusion library), as the `ahrs` package (0.4.0,
/// `ahrs.filters.Madgwick`) implements it: one update per sample on a plain `Copy` state (no
/// heap), any sample rate (`dt` per update).
///
/// Each update forms `q̇ = ½ q ⊗ ω − β ∇f/|∇f|` from the gyroscope reading `ω` (body axes,
/// rad/s) and one step of gradient descent on the mismatch `f` between the measured directions
/// (accelerometer, magnetometer, normalised) and the directions the current attitude predicts,
/// then advances the attitude by [`FilterStep::FirstOrder`] (`normalise(q + q̇·dt)`, the
/// default) or [`FilterStep::Exact`].
///
/// # Conventions (the same as `ahrs` and Madgwick's C code)
/// - The attitude `q` maps **body (sensor) coordinates to world coordinates**, as every
///   [`Rotation`] of rot that describes an orientation: `v_world = q ⊗ v_body ⊗ q*`. Madgwick
///   calls the same quaternion the orientation of the earth frame relative to the sensor frame
///   (`ˢₑq̂`). `ahrs` stores it `[w, x, y, z]` (scalar first); rot stores `[x, y, z, w]`
///   ([`Rotation::from_wxyz`], [`Rotation::to_wxyz`] convert).
/// - The world's `z` axis is **up**: at rest the accelerometer reads the specific force, `+g`
///   along up (`[0, 0, +9.81]` when level); only its direction is used, in any unit.
/// - With a magnetometer the world field is modelled as `[b_x, 0, b_z]`: its horizontal part
///   along world `+x`. The filter settles in the world axes **x = magnetic north, y = west,
///   z = up** ([`Axes::NWU`](crate::Axes::NWU)), with the magnetometer in any unit.
///   `b_x = |(h_x, h_y)|`, `b_z = h_z` with `h = q ⊗ m ⊗ q*` the measured field in world axes
///   (the report's magnetic distortion compensation).
/// - No gyroscope-bias estimate: the report's bias compensation (its `ζ` term) is not part of
///   `ahrs`'s filter, nor of rot's ([`Mahony`](super::Mahony) estimates a bias).
/// - The gain `β` has no default here; `ahrs` uses `β = 0.033` when constructed for an IMU and
///   `0.041` when constructed with magnetometer data (`gain_imu`, `gain_marg`). `ahrs` checks
///   `β > 0`; rot also accepts `β = 0` (gyroscope integration alone).
/// - The initial attitude is the identity unless set ([`Madgwick::with_attitude`]); `ahrs`'s
///   batch mode instead starts from the first sample's attitude (`acc2q`, or `ecompass` in
///   `NED` for the MARG filter) and applies the updates from the second sample on. To start
///   from the first sample in this filter's own world axes, take
///   `Rotation::from_gravity_and_field(acc, mag, Axes::NWU, 0.0)`. `ahrs`'s
///   `updateIMU(q, gyr, acc, dt)` is one [`Madgwick::update`].
///
/// # Guards (as `ahrs`)
/// - A gyroscope reading whose squared length is 0 (zero, or so small its square underflows)
///   leaves the attitude unchanged: no correction either.
/// - An accelerometer reading of squared length 0 skips the correction (gyroscope only), in
///   both updates; a magnetometer reading of squared length 0 makes
///   [`Madgwick::update_marg`] the IMU update [`Madgwick::update`].
/// - Where the mismatch is zero, or its gradient is zero (the measured gravity exactly
///   opposite the predicted one at the identity: `ahrs` divides 0 by 0 there), the correction
///   is skipped. Any other mismatch, down to rounding size, gives a correction of the full gain
///   `β` (the gradient is normalised), as in `ahrs` and the C code.
/// - No fast inverse square root: every normalisation is a true square root and a division.
/// - A zero magnetometer reading in `ahrs`'s `updateMARG` falls back to `updateIMU` with the
///   filter's construction-time `Dt` instead of the `dt` passed; rot uses the `dt` passed.
///
/// Non-finite readings or `dt` are rejected with a typed error and leave the state unchanged;
/// the state is never NaN.
///
/// # Accuracy
/// Against `ahrs` 0.4.0 (same gains, readings, initial attitude; 8 runs of 3000 samples,
/// both filters, IMU and MARG, fixed and jittered rates, `tests/ahrs_reference.rs`): the f64
/// attitude within 1.8e-14 rad along the whole runs (7.4e-15 per quaternion component; the
/// bias of [`Mahony`](super::Mahony) within 3.2e-15 rad/s); the f32 path within 8.1e-6 rad of
/// the f64 path on the same readings.
///
/// # Error against a known truth
/// A synthetic IMU (`tests/filter_truth.rs`): 120 s at 100 Hz of a smooth motion turning at up
/// to 1.5 rad/s and swaying (linear acceleration up to 0.1 m/s²), its attitude by fine exact
/// integration (converged to 1.7e-8 rad), the ideal readings, and the same with white noise
/// (gyroscope 0.005 rad/s, accelerometer 0.05 m/s², magnetometer 0.5 µT of 48 µT) and a
/// constant gyroscope bias of (0.01, −0.02, 0.015) rad/s. Each filter starts at the identity,
/// 1.2 rad from the truth, with `ahrs`'s default gains (Madgwick `β` 0.033 IMU, 0.041 MARG;
/// Mahony `k_P` 1, `k_I` 0.3) and is fed the motion in its own world axes. Error in radians:
/// the attitude's for MARG, the tilt's (the up direction's; heading is not observable) for IMU.
///
/// | filter | readings | step | error | 1 s | 10 s | 60 s | worst 60–120 s |
/// |---|---|---|---|---|---|---|---|
/// | Madgwick IMU | ideal | FirstOrder | tilt | 5.7e-1 | 3.1e-2 | 1.6e-2 | 2.2e-2 |
/// | Madgwick IMU | ideal | Exact | tilt | 5.7e-1 | 3.0e-2 | 1.6e-2 | 2.2e-2 |
/// | Madgwick MARG | ideal | FirstOrder | attitude | 1.2e0 | 8.2e-1 | 2.5e-2 | 3.7e-2 |
/// | Madgwick MARG | ideal | Exact | attitude | 1.2e0 | 8.2e-1 | 2.5e-2 | 3.7e-2 |
/// | Mahony IMU | ideal | FirstOrder | tilt | 2.0e-1 | 3.5e-2 | 1.2e-2 | 2.2e-2 |
/// | Mahony IMU | ideal | Exact | tilt | 2.0e-1 | 3.5e-2 | 1.2e-2 | 2.2e-2 |
/// | Mahony MARG | ideal | FirstOrder | attitude | 1.1e0 | 6.2e-1 | 1.5e-2 | 3.1e-2 |
/// | Mahony MARG | ideal | Exact | attitude | 1.1e0 | 6.2e-1 | 1.5e-2 | 3.1e-2 |
/// | Madgwick IMU | noise + bias | FirstOrder | tilt | 5.4e-1 | 1.2e-2 | 1.6e-2 | 2.5e-2 |
/// | Madgwick IMU | noise + bias | Exact | tilt | 5.4e-1 | 1.2e-2 | 1.6e-2 | 2.5e-2 |
/// | Madgwick MARG | noise + bias | FirstOrder | attitude | 1.2e0 | 9.1e-1 | 2.3e-2 | 4.8e-2 |
/// | Madgwick MARG | noise + bias | Exact | attitude | 1.2e0 | 9.1e-1 | 2.3e-2 | 4.7e-2 |
/// | Mahony IMU | noise + bias | FirstOrder | tilt | 1.9e-1 | 3.9e-2 | 1.2e-2 | 2.2e-2 |
/// | Mahony IMU | noise + bias | Exact | tilt | 1.9e-1 | 3.9e-2 | 1.2e-2 | 2.2e-2 |
/// | Mahony MARG | noise + bias | FirstOrder | attitude | 1.1e0 | 6.4e-1 | 1.3e-2 | 3.0e-2 |
/// | Mahony MARG | noise + bias | Exact | attitude | 1.1e0 | 6.4e-1 | 1.3e-2 | 3.0e-2 |
///
/// After convergence the error is set by the filters themselves, not by the step (the two steps
/// agree to 1e-3 rad): each update compares the new readings with the previous attitude, a lag
/// of one sample (`|ω|·dt`, up to 0.015 rad here), and the accelerometer's linear acceleration
/// is taken for gravity (without it the worst errors are about 1.5e-2 rad). Print the table
/// with `cargo test -p rot-core --test filter_truth -- --nocapture`.
///
/// ```
/// use rot_core::{glam::Vec3, Madgwick, Rotation};
/// let mut f = Madgwick::new(0.1)?.with_attitude(Rotation::from_rotation_x(0.5));
/// for _ in 0..2000 {
///     f.update(Vec3::new(1e-3, 0.0, 0.0), Vec3::new(0.0, 0.0, 9.81), 0.01)?; // level, at rest
/// }
/// assert!(f.attitude().angle() < 1e-3); // the tilt has been corrected away
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Madgwick {
    attitude: Rotation,
    gain: Real,
    step: FilterStep,
}

impl Madgwick {
    /// A filter with the gain `β` (rad/s), the identity attitude and [`FilterStep::FirstOrder`].
    ///
    /// # Errors
    /// [`Error::OutOfRange`] unless `gain` is finite and `≥ 0`.
    #[inline]
    pub fn new(gain: Real) -> Result<Madgwick, Error> {
        check_gain(gain, "gain must be finite and >= 0")?;
        Ok(Madgwick {
            attitude: Rotation::IDENTITY,
            gain,
            step: FilterStep::FirstOrder,
        })
    }

    /// This filter with its attitude (body → world) set to `q`.
    #[inline]
    #[must_use]
    pub const fn with_attitude(self, q: Rotation) -> Madgwick {
        Madgwick {
            attitude: q,
            ..self
        }
    }

    /// This filter advancing its attitude by `step`.
    #[inline]
    #[must_use]
    pub const fn with_step(self, step: FilterStep) -> Madgwick {
        Madgwick { step, ..self }
    }

    /// The current attitude estimate (body → world).
    #[inline]
    #[must_use]
    pub const fn attitude(&self) -> Rotation {
        self.attitude
    }

    /// The gain `β`.
    #[inline]
    #[must_use]
    pub const fn gain(&self) -> Real {
        self.gain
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

    /// One MARG update: as [`Madgwick::update`] with the magnetometer reading `mag` (body axes,
    /// any unit) as well (as `ahrs`'s `updateMARG`).
    ///
    /// # Errors
    /// As [`Madgwick::update`]; the state is then unchanged.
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
    /// (the updates of [`Madgwick::update`] or [`Madgwick::update_marg`], in order). The filter
    /// is left after the last sample.
    ///
    /// Every reading is checked before any is used. Where `β·dt ≤ 1/16` and
    /// `(2·max|ω_i| + 4·β)·dt ≤ 2³²` (`max|ω_i|` the largest gyroscope component in the
    /// recording) no update can then fail, and the updates run once; otherwise they run once on
    /// a copy of the state first, to find a step that overflows before anything is written.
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

    /// `q̇ = ½ q ⊗ ω − β ĝ` (`ĝ = g/|g|` the normalised gradient, or 0 where `|g|² = 0`)
    /// applied by the filter's step.
    #[inline(always)]
    fn advance<const CHECK: bool>(
        &mut self,
        q: Quat,
        gyr: Vec3,
        g: Vec4,
        dt: Real,
        step: FilterStep,
    ) -> Result<Rotation, Error> {
        let next = match step {
            FilterStep::FirstOrder => descend::<CHECK>(q, gyr, g, self.gain * dt, dt)?,
            FilterStep::Exact => {
                // ω = 2·vec(q⁻¹ ⊗ q̇) = ω_gyr − 2·vec(q* ⊗ β ĝ).
                let correction = Quat::from_vec4(normalise_gradient(g) * self.gain);
                let omega = gyr - 2.0 * (q.conjugate() * correction).xyz();
                exact::<CHECK>(self.attitude, omega, dt)?
            }
        };
        self.attitude = next;
        Ok(next)
    }
}

impl Updates for Madgwick {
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
        let g = match direction(acc) {
            Some(a) => gradient_imu(q, a),
            None => Vec4::ZERO,
        };
        self.advance::<CHECK>(q, gyr, g, dt, step)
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
        let g = match (direction(acc), direction(mag)) {
            (Some(a), Some(m)) => gradient_marg(q, a, m),
            (Some(a), None) => gradient_imu(q, a),
            (None, _) => Vec4::ZERO,
        };
        self.advance::<CHECK>(q, gyr, g, dt, step)
    }

    /// With finite readings the directions have length 1 (to rounding; under 2 for any finite
    /// reading) or are absent, so `|q|² = 1` to rounding and `A·g/|g| ≤ 2·|A|` (the rounding
    /// of a subnormal `|g|²` included). First order: `|A|² = |q|²·(1 + |½·dt·ω|²)` with
    /// `|½·dt·ω| ≤ max|ω_i|·dt ≤ 2³²` is finite, and for `β·dt ≤ 1/16`
    /// `|p|² = |A|² + β·dt·(β·dt − 2·A·g/|g|) ≥ |A|²·(1 − 4·β·dt) ≥ ¾·|A|²` is finite and
    /// positive. Exact: `|ω − 2·vec(q*⊗βĝ)|·dt ≤ (2·max|ω_i| + 4·β)·dt` is finite, and the
    /// exact step is a unit rotation for every finite rotation vector.
    #[inline]
    fn step(&self) -> FilterStep {
        self.step
    }

    #[inline]
    fn finite_run(&self, gyr_max: Real, dt: Real, _n: usize) -> bool {
        self.gain * dt <= 0.0625 && (2.0 * gyr_max + 4.0 * self.gain) * dt <= RUN_HALF_STEP_BOUND
    }
}

attitude_filter!(Madgwick);

/// The first-order step `normalise(q + q̇·dt)` for `q̇ = ½ q ⊗ ω − β ĝ`, written as
/// `p = A − (β·dt/|g|)·g` with `A = q + ½·dt·q ⊗ ω` (see `rate_step`), and
/// `|p|² = |A|² + β·dt·(β·dt − 2·A·ĝ)`: the squared length from `A·g` and `|g|`, which are
/// formed beside `A` and `|g|²`, rather than from `p`. Where `β·dt > 1/16` the last form is
/// replaced by `|p|²` itself (`p` may then cancel `A`; below, `|p| ≥ |A| − β·dt ≥ 15/16·|A|`
/// and the form's rounding is a few ulps of `|p|²`).
#[inline(always)]
fn descend<const CHECK: bool>(
    q: Quat,
    gyr: Vec3,
    g: Vec4,
    beta_dt: Real,
    dt: Real,
) -> Result<Rotation, Error> {
    let (a, n2a) = rate_step(q, gyr * (0.5 * dt));
    // `|g|²` is finite (the gradient of unit directions at a unit `q` is bounded).
    let n2g = g.length_squared();
    if n2g > 0.0 {
        let r = math::sqrt(n2g);
        let p = a - Quat::from_vec4(g * beta_dt / r);
        let n2 = if beta_dt <= 0.0625 {
            (n2a + beta_dt * beta_dt) - 2.0 * beta_dt * Vec4::from(a).dot(g) / r
        } else {
            let n2 = p.length_squared();
            let positive = n2 > 0.0;
            if CHECK && !positive {
                return Err(Error::NonFinite); // the step cancels `q`
            }
            n2
        };
        normalised::<CHECK>(p, n2)
    } else {
        normalised::<CHECK>(a, n2a)
    }
}

/// A positive multiple of the gradient `Jᵀf` of the gravity mismatch
/// `f = R(q)ᵀ·[0, 0, 1] − a` (Madgwick 2010, eqs. 25–26 with `ᴱĝ = [0, 0, 1]`), in glam's
/// order `[x, y, z, w]`: `Jᵀf / 4`, exactly (a power of two), formed as `(J/2)ᵀ·(f/2)` in
/// four-lane steps.
#[inline(always)]
fn gradient_imu(q: Quat, a: Vec3) -> Vec4 {
    let q = Vec4::from(q);
    let f = up_half(q) - half(a);
    let (c1, c2, c3) = gravity_columns(q);
    f.xxxx() * c1 + f.yyyy() * c2 + f.zzzz() * c3
}

/// A positive multiple of the gradient `Jᵀf` of the gravity and field mismatch, the field
/// modelled as `[b_x, 0, b_z]` from the measured field in world axes (Madgwick 2010, eqs. 29–34
/// and 45–46), in glam's order: `Jᵀf / 4`, exactly as [`gradient_imu`]'s.
///
/// `f/2 = [U − a/2, b_x·X + b_z·U − m/2]` with `U` and `X` half the third and first rows of
/// `R(q)`; the columns of `J/2` are `C_i` for the gravity rows and `b_z·C_i + b_x·K_i` for the
/// field rows. Expanded in `b_x`, `Jᵀf/4 = G₀ + b_x·G₁ + b_x²·G₂`, where nothing but the first
/// factor `b_x = |(h_x, h_y)|` waits for the square root.
#[inline(always)]
fn gradient_marg(q: Quat, a: Vec3, m: Vec3) -> Vec4 {
    let q = Vec4::from(q);
    let n = -q;
    // h = R(q)·m = 2·h2.
    let h2 = to_world_half(q, m);
    let bx2 = 4.0 * (h2.x * h2.x + h2.y * h2.y);
    let bz = 2.0 * h2.z;
    let u = up_half(q);
    // X = [½ − y² − z², xy − wz, wy + xz].
    let x = q.yyyy() * Vec4::new(n.y, q.x, q.w, 0.0)
        + q.zzzz() * Vec4::new(n.z, n.w, q.x, 0.0)
        + Vec4::new(0.5, 0.0, 0.0, 0.0);
    let (c1, c2, c3) = gravity_columns(q);
    let k1 = Vec4::new(0.0, n.y + n.y, n.z + n.z, 0.0);
    let k2 = Vec4::new(q.y, q.x, n.w, n.z);
    let k3 = q.zwxy();
    let fa = u - half(a);
    let v = bz * u - half(m);
    let e = fa + bz * v;
    let bzx = bz * x;
    let g0 = e.xxxx() * c1 + e.yyyy() * c2 + e.zzzz() * c3;
    let g1 = (bzx.xxxx() * c1 + v.xxxx() * k1)
        + (bzx.yyyy() * c2 + v.yyyy() * k2)
        + (bzx.zzzz() * c3 + v.zzzz() * k3);
    let g2 = x.xxxx() * k1 + x.yyyy() * k2 + x.zzzz() * k3;
    (g0 + bx2 * g2) + math::sqrt(bx2) * g1
}

/// The columns `C_1, C_2, C_3` of `(J/2)ᵀ` for the gravity mismatch `f/2 = U − a/2`
/// (`J/2` the Jacobian of `U` in `[x, y, z, w]`).
#[inline(always)]
fn gravity_columns(q: Vec4) -> (Vec4, Vec4, Vec4) {
    let n = -q;
    (
        Vec4::new(q.z, n.w, q.x, n.y),
        q.wzyx(),
        Vec4::new(n.x + n.x, n.y + n.y, 0.0, 0.0),
    )
}

/// `g / |g|`, or 0 where `|g|² = 0` (the correction is skipped) or overflows.
#[inline]
fn normalise_gradient(g: Vec4) -> Vec4 {
    let n2 = g.length_squared();
    if n2 > 0.0 && n2 < Real::INFINITY {
        g * (1.0 / math::sqrt(n2))
    } else {
        Vec4::ZERO
    }
}
