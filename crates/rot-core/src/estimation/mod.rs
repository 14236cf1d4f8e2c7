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
use crate::{math, Error, FilterStep, RateFrame};
use glam::Vec4Swizzles;

/// `impl AttitudeFilter for $filter`, the same for both filters: `update_with` is `update_marg`
/// with a magnetometer reading and `update` without, `run` and `attitude` the filter's own.
macro_rules! attitude_filter {
    ($filter:ident) => {
        impl AttitudeFilter for $filter {
            type Real = Real;
            type Vec3 = Vec3;
            type Rotation = Rotation;

            #[inline(always)]
            fn update_with(
                &mut self,
                gyr: Vec3,
                acc: Vec3,
                mag: Option<Vec3>,
                dt: Real,
            ) -> Result<Rotation, Error> {
                match mag {
                    Some(mag) => self.update_marg(gyr, acc, mag, dt),
                    None => self.update(gyr, acc, dt),
                }
            }

            #[inline]
            fn run(
                &mut self,
                gyr: &[Vec3],
                acc: &[Vec3],
                mag: Option<&[Vec3]>,
                dt: Real,
                out: &mut [Rotation],
            ) -> Result<(), Error> {
                $filter::run(self, gyr, acc, mag, dt, out)
            }

            #[inline]
            fn attitude(&self) -> Rotation {
                self.attitude
            }
        }
    };
}

mod align;
mod madgwick;
mod mahony;
mod triad;

pub use align::*;
pub use madgwick::*;
pub use mahony::*;

// The sample checks and steps both filters share.

/// `Err(NonFinite)` unless every reading and `dt` are finite; then `Err(OutOfRange)` unless
/// `dt > 0` (the time layer's check of `dt`). A finite squared length means finite components,
/// so the common case is two comparisons in all (the squared lengths are the ones the update
/// forms anyway); only where one overflows, or `dt` is not in `(0, ∞)`, are the components
/// looked at.
#[inline(always)]
fn check_sample(readings: [Vec3; 3], dt: Real) -> Result<(), Error> {
    let [a, b, c] = readings.map(Vec3::length_squared);
    // All four finite (and the lengths not overflowing) exactly when the sum is.
    if (a + b + c + dt < Real::INFINITY) & (dt > 0.0) {
        return Ok(());
    }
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
#[inline(always)]
fn direction(v: Vec3) -> Option<Vec3> {
    let n2 = v.length_squared();
    if n2 < Real::INFINITY {
        if n2 != 0.0 {
            Some(v / math::sqrt(n2))
        } else {
            None
        }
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

/// `[U, 0]`, `U = R(q)ᵀ·[0, 0, 1] / 2 = [xz − wy, wx + yz, ½ − x² − y²]`, for `q` as
/// `[x, y, z, w]`.
#[inline(always)]
fn up_half(q: Vec4) -> Vec4 {
    let n = -q;
    q.xxxx() * Vec4::new(q.z, q.w, n.x, 0.0)
        + q.yyyy() * Vec4::new(n.w, q.z, n.y, 0.0)
        + Vec4::new(0.0, 0.0, 0.5, 0.0)
}

/// `[W, 0]`, `W = R(q)ᵀ·[0, 1, 0] / 2 = [xy + wz, ½ − x² − z², yz − wx]` (half the second
/// row of `q`'s matrix), for `q` as `[x, y, z, w]`.
#[inline(always)]
fn north_half(q: Vec4) -> Vec4 {
    let n = -q;
    q.xxxx() * Vec4::new(q.y, n.x, n.w, 0.0)
        + q.zzzz() * Vec4::new(q.w, n.z, q.y, 0.0)
        + Vec4::new(0.0, 0.5, 0.0, 0.0)
}

/// `[h/2, 0]` for `h = R(q)·m`: the reading `m` (body axes) in world axes, halved, as the
/// columns of `R(q)/2` weighted by `m`'s components (for `q` as `[x, y, z, w]`).
#[inline(always)]
fn to_world_half(q: Vec4, m: Vec3) -> Vec4 {
    let n = -q;
    let c0 = q.yyyy() * Vec4::new(n.y, q.x, n.w, 0.0)
        + q.zzzz() * Vec4::new(n.z, q.w, q.x, 0.0)
        + Vec4::new(0.5, 0.0, 0.0, 0.0);
    let c1 = q.xxxx() * Vec4::new(q.y, n.x, q.w, 0.0)
        + q.zzzz() * Vec4::new(n.w, n.z, q.y, 0.0)
        + Vec4::new(0.0, 0.5, 0.0, 0.0);
    let c2 = q.xxxx() * Vec4::new(q.z, n.w, n.x, 0.0)
        + q.yyyy() * Vec4::new(q.w, q.z, n.y, 0.0)
        + Vec4::new(0.0, 0.0, 0.5, 0.0);
    m.x * c0 + m.y * c1 + m.z * c2
}

/// `[v/2, 0]`.
#[inline(always)]
fn half(v: Vec3) -> Vec4 {
    Vec4::new(0.5 * v.x, 0.5 * v.y, 0.5 * v.z, 0.0)
}

/// The gyroscope part of the first-order step for the half-step rotation vector
/// `w = ½·dt·ω`: `A = q + q ⊗ (w, 0)` and its squared length `|A|² = |q|²·(1 + |w|²)`, exact
/// in real arithmetic because `q ⊗ (w, 0)` is orthogonal to `q` in ℝ⁴ and has length
/// `|q|·|w|`; computed so, `|A|²` is known without waiting for `A` and has no cancellation.
/// Both are finite whenever `|A|²` is.
#[inline(always)]
fn rate_step(q: Quat, w: Vec3) -> (Quat, Real) {
    let n2q = q.length_squared();
    (q + q * pure(w), n2q + n2q * w.length_squared())
}

/// `p / |p|` given `n2 = |p|²` (to rounding), for an `n2` that is positive unless it is not
/// finite; with `CHECK`, `Err(NonFinite)` unless `n2` and `p` are finite (a step so long that
/// it overflows: `p`'s own terms can overflow where the `n2` formed beside them does not).
#[inline(always)]
fn normalised<const CHECK: bool>(p: Quat, n2: Real) -> Result<Rotation, Error> {
    let finite = n2 < Real::INFINITY && p.is_finite();
    if CHECK && !finite {
        return Err(Error::NonFinite);
    }
    Ok(Rotation::from_quat_unchecked(p / math::sqrt(n2)))
}

/// The exact step `q ⊗ exp(ω dt / 2)` of the time layer; with `CHECK`, `Err(NonFinite)` if
/// `ω·dt` overflows.
#[inline(always)]
fn exact<const CHECK: bool>(q: Rotation, omega: Vec3, dt: Real) -> Result<Rotation, Error> {
    // The time layer's check (`Rotation::integrate`): the step's own product, `ω·(dt/2)`, can
    // stay finite where `ω·dt` does not, so the test is on `ω·dt` itself.
    if CHECK && !(omega * dt).is_finite() {
        return Err(Error::NonFinite);
    }
    let [x, y, z, w] = q.to_xyzw();
    Ok(exact_step(x, y, z, w, omega.x, omega.y, omega.z, dt))
}

/// `q.integrate_unchecked(omega, dt, RateFrame::Body)` for `q = [x, y, z, w]`, out of line:
/// its sine and cosine are a call, across which a filter's attitude would otherwise be kept in
/// memory on every update, whichever its step. Scalars in: a vector argument would be built in
/// memory on the common path too.
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn exact_step(
    x: Real,
    y: Real,
    z: Real,
    w: Real,
    wx: Real,
    wy: Real,
    wz: Real,
    dt: Real,
) -> Rotation {
    Rotation::from_quat_unchecked(Quat::from_xyzw(x, y, z, w)).integrate_unchecked(
        Vec3::new(wx, wy, wz),
        dt,
        RateFrame::Body,
    )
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

/// The largest magnitude of a component of `vs` (0 for none), or `None` if one is not finite.
/// Four vectors at a time as three four-lane vectors, with three accumulators each: `x·0` is
/// 0 for a finite `x` and NaN otherwise, so the sums stay 0 exactly when every component is
/// finite.
#[inline]
fn largest(vs: &[Vec3]) -> Option<Real> {
    if !INLINE_RUN {
        // The short loop, where `run` is built for size.
        let (mut top, mut zero) = (Vec3::ZERO, Vec3::ZERO);
        for &v in vs {
            top = top.max(v.abs());
            zero += v * 0.0;
        }
        return (zero == Vec3::ZERO).then_some(top.max_element());
    }
    let mut top = [Vec4::ZERO; 3];
    let mut zero = [Vec4::ZERO; 3];
    let mut fours = vs.chunks_exact(4);
    for c in &mut fours {
        for (i, l) in four(c).into_iter().enumerate() {
            top[i] = top[i].max(l.abs());
            zero[i] += l * 0.0;
        }
    }
    let mut top = top[0].max(top[1]).max(top[2]);
    let mut zero = zero[0] + zero[1] + zero[2];
    for v in fours.remainder() {
        let v = v.extend(0.0);
        top = top.max(v.abs());
        zero += v * 0.0;
    }
    (zero == Vec4::ZERO).then_some(top.max_element())
}

/// Whether every component of `vs` is finite: [`largest`] without the largest.
#[inline]
fn finite(vs: &[Vec3]) -> bool {
    if !INLINE_RUN {
        return largest(vs).is_some();
    }
    let mut zero = [Vec4::ZERO; 3];
    let mut fours = vs.chunks_exact(4);
    for c in &mut fours {
        for (i, l) in four(c).into_iter().enumerate() {
            zero[i] += l * 0.0;
        }
    }
    let mut zero = zero[0] + zero[1] + zero[2];
    for v in fours.remainder() {
        zero += v.extend(0.0) * 0.0;
    }
    zero == Vec4::ZERO
}

/// The 12 components of four vectors as three four-lane vectors.
#[inline(always)]
fn four(c: &[Vec3]) -> [Vec4; 3] {
    [
        Vec4::new(c[0].x, c[0].y, c[0].z, c[1].x),
        Vec4::new(c[1].y, c[1].z, c[2].x, c[2].y),
        Vec4::new(c[2].z, c[3].x, c[3].y, c[3].z),
    ]
}

/// The bound on `|½·dt·Ω|` (the half-step rotation vector of a filter's corrected rate) under
/// which `run` proves every update of a recording finite: `2³²`, so `|½·dt·Ω|² ≤ 2⁶⁴`, far
/// inside both precisions.
const RUN_HALF_STEP_BOUND: Real = 4_294_967_296.0;

/// Whether `run`'s one pass inlines the updates (a copy of each: speed) or calls the checked
/// update once a sample (the copy `run`'s other way has anyway: size). Size on wasm32 (the npm
/// package's budget) and on targets without an operating system (flash).
const INLINE_RUN: bool = !cfg!(any(target_arch = "wasm32", target_os = "none"));

/// The updates of a filter, checked (`CHECK`: a step that overflows is `Err(NonFinite)`) or
/// unchecked (never `Err`: for the recordings [`Updates::finite_run`] accepts), the readings
/// already known finite and `dt > 0`, advancing by `step` (the filter's own, passed so that
/// `run` can fix it for a whole loop).
trait Updates: Copy {
    /// The IMU update (gyroscope, accelerometer).
    fn imu<const CHECK: bool>(
        &mut self,
        gyr: Vec3,
        acc: Vec3,
        dt: Real,
        step: FilterStep,
    ) -> Result<Rotation, Error>;
    /// The MARG update (and magnetometer).
    fn marg<const CHECK: bool>(
        &mut self,
        gyr: Vec3,
        acc: Vec3,
        mag: Vec3,
        dt: Real,
        step: FilterStep,
    ) -> Result<Rotation, Error>;
    /// The filter's step.
    fn step(&self) -> FilterStep;

    /// The public IMU update (readings and `dt` checked), from the readings' components as
    /// scalars. The public `update` passes them so, always inlined, and this may stay out of
    /// line: a `Vec3` (or tuple, or array) argument of an out-of-line call is built by the
    /// caller in memory in two stores and read back across them, which cannot be forwarded
    /// and stalls the update; scalars go in registers.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn checked_imu(
        &mut self,
        gx: Real,
        gy: Real,
        gz: Real,
        ax: Real,
        ay: Real,
        az: Real,
        dt: Real,
    ) -> Result<Rotation, Error> {
        let (gyr, acc) = (Vec3::new(gx, gy, gz), Vec3::new(ax, ay, az));
        check_sample([gyr, acc, Vec3::ZERO], dt)?;
        let step = self.step();
        self.imu::<true>(gyr, acc, dt, step)
    }

    /// The public MARG update, as [`Updates::checked_imu`].
    #[inline]
    #[allow(clippy::too_many_arguments)]
    fn checked_marg(
        &mut self,
        gx: Real,
        gy: Real,
        gz: Real,
        ax: Real,
        ay: Real,
        az: Real,
        mx: Real,
        my: Real,
        mz: Real,
        dt: Real,
    ) -> Result<Rotation, Error> {
        let (gyr, acc, mag) = (
            Vec3::new(gx, gy, gz),
            Vec3::new(ax, ay, az),
            Vec3::new(mx, my, mz),
        );
        check_sample([gyr, acc, mag], dt)?;
        let step = self.step();
        self.marg::<true>(gyr, acc, mag, dt, step)
    }
    /// Whether every update of `n` samples `dt` apart, with finite readings whose gyroscope
    /// components are at most `gyr_max` in magnitude, is finite: then the unchecked updates
    /// are the checked ones. A sufficient condition, stated and argued by each filter.
    fn finite_run(&self, gyr_max: Real, dt: Real, n: usize) -> bool;
}

/// The `run` of both filters: checks the lengths (`acc`, `mag` and `out` against `gyr`) and
/// `dt`, then in one pass that every reading is finite (finding the largest gyroscope
/// component); then, where the filter proves the whole recording finite from that
/// ([`Updates::finite_run`]), runs the updates once (unchecked, or where built for size the
/// checked ones, which then cannot fail: see [`INLINE_RUN`]), writing the attitude after
/// sample `k` to `out[k]`. Otherwise (a step might overflow) it runs the checked updates on a
/// copy of `filter` first, so that nothing is written if one is refused, then on `filter`.
/// `imu` for each sample when `mag` is `None`, `marg` otherwise. The errors are the updates':
/// each refusal of a sample with finite `dt` is `NonFinite`.
#[inline]
fn run<F: Updates>(
    filter: &mut F,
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
    let gyr_max = largest(gyr).ok_or(Error::NonFinite)?;
    if !(finite(acc) && mag.is_none_or(finite)) {
        return Err(Error::NonFinite);
    }
    if !filter.finite_run(gyr_max, dt, n) {
        return run_checked(filter, (gyr, acc, mag), dt, out);
    }
    // No update can be refused (`Err` does not occur, and would write nothing).
    if !INLINE_RUN {
        let samples = gyr.iter().zip(acc).zip(out.iter_mut());
        match mag {
            None => {
                for ((&g, &a), slot) in samples {
                    if let Ok(r) = checked_update(filter, g, a, None, dt) {
                        *slot = r;
                    }
                }
            }
            Some(mag) => {
                for (((&g, &a), slot), &m) in samples.zip(mag) {
                    if let Ok(r) = checked_update(filter, g, a, Some(m), dt) {
                        *slot = r;
                    }
                }
            }
        }
        return Ok(());
    }
    // A local copy, so that the state stays in registers along the loop.
    let mut f = *filter;
    let step = f.step();
    match mag {
        None => {
            for ((&g, &a), slot) in gyr.iter().zip(acc).zip(out.iter_mut()) {
                if let Ok(r) = f.imu::<false>(g, a, dt, step) {
                    *slot = r;
                }
            }
        }
        Some(mag) => {
            for (((&g, &a), &m), slot) in gyr.iter().zip(acc).zip(mag).zip(out.iter_mut()) {
                if let Ok(r) = f.marg::<false>(g, a, m, dt, step) {
                    *slot = r;
                }
            }
        }
    }
    *filter = f;
    Ok(())
}

/// `run`'s way where a step might overflow: the checked updates on a copy of `filter` first,
/// then on `filter`. Out of line, and each update a call of [`checked_update`], so that it
/// leaves `run`'s one-pass loops small and adds one copy of the updates, not four.
#[inline(never)]
fn run_checked<F: Updates>(
    filter: &mut F,
    (gyr, acc, mag): (&[Vec3], &[Vec3], Option<&[Vec3]>),
    dt: Real,
    out: &mut [Rotation],
) -> Result<(), Error> {
    let mut trial = *filter;
    match mag {
        None => {
            for (&g, &a) in gyr.iter().zip(acc) {
                checked_update(&mut trial, g, a, None, dt)?;
            }
            for ((&g, &a), slot) in gyr.iter().zip(acc).zip(out.iter_mut()) {
                *slot = checked_update(filter, g, a, None, dt)?;
            }
        }
        Some(mag) => {
            for ((&g, &a), &m) in gyr.iter().zip(acc).zip(mag) {
                checked_update(&mut trial, g, a, Some(m), dt)?;
            }
            for (((&g, &a), &m), slot) in gyr.iter().zip(acc).zip(mag).zip(out.iter_mut()) {
                *slot = checked_update(filter, g, a, Some(m), dt)?;
            }
        }
    }
    Ok(())
}

/// One checked update of `filter` (the readings known finite), MARG if `mag` is `Some`.
#[inline(never)]
fn checked_update<F: Updates>(
    filter: &mut F,
    gyr: Vec3,
    acc: Vec3,
    mag: Option<Vec3>,
    dt: Real,
) -> Result<Rotation, Error> {
    let step = filter.step();
    match mag {
        None => filter.imu::<true>(gyr, acc, dt, step),
        Some(mag) => filter.marg::<true>(gyr, acc, mag, dt, step),
    }
}
