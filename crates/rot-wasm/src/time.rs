//! Orientation over time: the angular velocity between two rotations, the exact step, the
//! quaternion derivative and its inverse (`f64`, scalars in, scratch out), and the whole-recording
//! gyro integrators and Euler unwrapping of both precisions (batch buffers in, slot 3 out).

use rot_core::f64::{Quat as DQuat, Rotation as R64, Vec3 as DVec3};
use rot_core::{Convention, DeltaAngleMethod, Error, RateFrame, RateMethod};
use wasm_bindgen::prelude::*;

use crate::buffers::{busy, out_vec, take, BUF32, BUF64};
use crate::error::{refuse, status, Fail};
use crate::scratch::{js_rotation, put, put_rot};

/// The frame of an angular velocity: `true` for the world (fixed) frame, `false` for the body.
fn frame(world: bool) -> RateFrame {
    if world {
        RateFrame::World
    } else {
        RateFrame::Body
    }
}

/// The constant angular velocity (in the world frame if `world`, else the body frame) that
/// carries `a` to `b` in `dt` seconds (rot-core's `Rotation::angular_velocity`), 3 numbers to the
/// scratch output.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn angular_velocity(
    ax: f64,
    ay: f64,
    az: f64,
    aw: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    dt: f64,
    world: bool,
) -> u32 {
    let (a, b) = (js_rotation(ax, ay, az, aw), js_rotation(bx, by, bz, bw));
    match R64::angular_velocity(a, b, dt, frame(world)) {
        Ok(w) => {
            put(&w.to_array());
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}

/// The rotation `q` turned at the constant angular velocity `ω` (world frame if `world`) for
/// `dt` seconds: rot-core's exact step `Rotation::integrate`, to the scratch output.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn integrate(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    wx: f64,
    wy: f64,
    wz: f64,
    dt: f64,
    world: bool,
) -> u32 {
    let r = js_rotation(x, y, z, w).integrate(DVec3::new(wx, wy, wz), dt, frame(world));
    match r {
        Ok(r) => {
            put_rot(r);
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}

/// The quaternion derivative `q̇` (`[x, y, z, w]`) of `q` turning at `ω` (world frame if
/// `world`): rot-core's `Rotation::derivative`, to the scratch output. Refuses non-finite `ω`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn derivative(x: f64, y: f64, z: f64, w: f64, wx: f64, wy: f64, wz: f64, world: bool) -> u32 {
    let omega = DVec3::new(wx, wy, wz);
    if !omega.is_finite() {
        return refuse(Fail::new(Error::NonFinite));
    }
    let d = js_rotation(x, y, z, w).derivative(omega, frame(world));
    put(&d.to_array());
    0
}

/// The angular velocity (world frame if `world`) of `q` with quaternion derivative `q̇`
/// (`[dx, dy, dz, dw]`): rot-core's `Rotation::angular_velocity_from_derivative`, to the
/// scratch output. Refuses a non-finite `q̇`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn angular_velocity_from_derivative(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    dx: f64,
    dy: f64,
    dz: f64,
    dw: f64,
    world: bool,
) -> u32 {
    let qdot = DQuat::from_xyzw(dx, dy, dz, dw);
    if !qdot.is_finite() {
        return refuse(Fail::new(Error::NonFinite));
    }
    let v = js_rotation(x, y, z, w).angular_velocity_from_derivative(qdot, frame(world));
    put(&v.to_array());
    0
}

/// The gyro integrators and Euler unwrapping of one precision, over its batch buffers.
macro_rules! time_batch {
    ($rates:ident, $deltas:ident, $unwrap:ident, $buf:ident, $m:path, $R:ty) => {
        /// Integrates `n` body-rate samples (rad/s, 3 numbers each, slot 0 of this precision's
        /// buffers) from the attitude `[x, y, z, w]` (unit, from a JS `Rotation`): rot-core's
        /// `integrate_rates` with `method` 0 `ZeroOrderHold` or 1 `SecondOrder`, sampled every
        /// `period` seconds, or at the `n` times of slot 1 if `timed`. Quaternions `[x, y, z, w]`
        /// (4 per sample) to slot 3.
        #[wasm_bindgen]
        #[allow(clippy::too_many_arguments)]
        pub fn $rates(
            n: usize,
            x: f64,
            y: f64,
            z: f64,
            w: f64,
            method: u32,
            timed: bool,
            period: f64,
        ) -> u32 {
            use $m as p;
            status($buf.with(|b| {
                let mut b = b.try_borrow_mut().map_err(|_| busy())?;
                let [r, t, _, out, ..] = &mut *b;
                let method = match method {
                    0 => RateMethod::ZeroOrderHold,
                    1 => RateMethod::SecondOrder,
                    _ => {
                        return Err(Fail::new(Error::OutOfRange {
                            what: "rate method must be 0 (ZeroOrderHold) or 1 (SecondOrder)",
                        }))
                    }
                };
                let rates: Vec<p::Vec3> = take(r, n, 3)?
                    .chunks_exact(3)
                    .map(|c| p::Vec3::new(c[0], c[1], c[2]))
                    .collect();
                let initial = attitude::<$R, p::Rotation>(x, y, z, w);
                let mut result = vec![p::Rotation::IDENTITY; n];
                if timed {
                    let t = take(t, n, 1)?;
                    p::integrate_rates(
                        initial,
                        &rates,
                        p::Sampling::Times(t),
                        method,
                        &mut result,
                    )?;
                } else {
                    let dt = <$R>::from_f64(period);
                    p::integrate_rates(
                        initial,
                        &rates,
                        p::Sampling::Period(dt),
                        method,
                        &mut result,
                    )?;
                }
                write_quats(out_vec(out, n, 4)?, &result);
                Ok(())
            }))
        }

        /// Integrates `n` delta-angle increments (radians, body axes, 3 numbers each, slot 0)
        /// from the attitude `[x, y, z, w]`: rot-core's `integrate_delta_angles` with `method`
        /// 0 `Uncorrected` or 1 `Coning`. The attitude at the end of each interval (4 numbers)
        /// to slot 3.
        #[wasm_bindgen]
        pub fn $deltas(n: usize, x: f64, y: f64, z: f64, w: f64, method: u32) -> u32 {
            use $m as p;
            status($buf.with(|b| {
                let mut b = b.try_borrow_mut().map_err(|_| busy())?;
                let [d, _, _, out, ..] = &mut *b;
                let method = match method {
                    0 => DeltaAngleMethod::Uncorrected,
                    1 => DeltaAngleMethod::Coning,
                    _ => {
                        return Err(Fail::new(Error::OutOfRange {
                            what: "delta-angle method must be 0 (Uncorrected) or 1 (Coning)",
                        }))
                    }
                };
                let deltas: Vec<p::Vec3> = take(d, n, 3)?
                    .chunks_exact(3)
                    .map(|c| p::Vec3::new(c[0], c[1], c[2]))
                    .collect();
                let initial = attitude::<$R, p::Rotation>(x, y, z, w);
                let mut result = vec![p::Rotation::IDENTITY; n];
                p::integrate_delta_angles(initial, &deltas, method, &mut result)?;
                write_quats(out_vec(out, n, 4)?, &result);
                Ok(())
            }))
        }

        /// Unwraps (or, if `wrap`, wraps back into the canonical ranges) `n` Euler triples
        /// (slot 0, 3 numbers each, in convention `Convention::ALL[convention]`, degrees if
        /// `degrees`): rot-core's `unwrap_euler` / `wrap_euler`. The triples to slot 3.
        #[wasm_bindgen]
        pub fn $unwrap(n: usize, convention: u32, degrees: bool, wrap: bool) -> u32 {
            use $m as p;
            status($buf.with(|b| {
                let mut b = b.try_borrow_mut().map_err(|_| busy())?;
                let [a, _, _, out, ..] = &mut *b;
                let conv = Convention::ALL
                    .get(convention as usize)
                    .copied()
                    .ok_or(Fail::new(Error::OutOfRange {
                        what: "convention index must be below 24",
                    }))?;
                let mut angles: Vec<[$R; 3]> = take(a, n, 3)?
                    .chunks_exact(3)
                    .map(|c| {
                        let t = [c[0], c[1], c[2]];
                        if degrees {
                            t.map(<$R>::to_radians)
                        } else {
                            t
                        }
                    })
                    .collect();
                if wrap {
                    p::wrap_euler(conv, &mut angles)?;
                } else {
                    p::unwrap_euler(conv, &mut angles)?;
                }
                for (o, t) in out_vec(out, n, 3)?.chunks_exact_mut(3).zip(&angles) {
                    for (d, v) in o.iter_mut().zip(t) {
                        *d = if degrees { v.to_degrees() } else { *v };
                    }
                }
                Ok(())
            }))
        }
    };
}

/// The attitude of a JS `Rotation` (unit `f64` numbers) in a precision, rounded and
/// renormalised by rot-core's `from_xyzw` (the identity if that refuses, which a unit
/// quaternion never makes it do).
fn attitude<R: FromF64, Q: Xyzw<Real = R>>(x: f64, y: f64, z: f64, w: f64) -> Q {
    Q::from_xyzw([
        R::from_f64(x),
        R::from_f64(y),
        R::from_f64(z),
        R::from_f64(w),
    ])
}

/// Rounding from `f64` to a precision.
trait FromF64 {
    /// `v` in this precision (rounded to nearest).
    fn from_f64(v: f64) -> Self;
}
impl FromF64 for f32 {
    fn from_f64(v: f64) -> f32 {
        v as f32
    }
}
impl FromF64 for f64 {
    fn from_f64(v: f64) -> f64 {
        v
    }
}

/// Writes rotations as `[x, y, z, w]` numbers.
fn write_quats<Q: Xyzw>(out: &mut [Q::Real], rs: &[Q]) {
    for (o, r) in out.chunks_exact_mut(4).zip(rs) {
        for (d, v) in o.iter_mut().zip(r.xyzw()) {
            *d = v;
        }
    }
}

/// A rotation of either precision as its four quaternion numbers.
trait Xyzw {
    /// The precision's number type.
    type Real: Copy;
    /// `[x, y, z, w]`.
    fn xyzw(&self) -> [Self::Real; 4];
    /// The rotation of `[x, y, z, w]` (normalised; the identity if refused).
    fn from_xyzw(q: [Self::Real; 4]) -> Self;
}
impl Xyzw for rot_core::Rotation {
    type Real = f32;
    fn xyzw(&self) -> [f32; 4] {
        self.to_xyzw()
    }
    fn from_xyzw([x, y, z, w]: [f32; 4]) -> Self {
        rot_core::Rotation::from_xyzw(x, y, z, w).unwrap_or(rot_core::Rotation::IDENTITY)
    }
}
impl Xyzw for R64 {
    type Real = f64;
    fn xyzw(&self) -> [f64; 4] {
        self.to_xyzw()
    }
    fn from_xyzw([x, y, z, w]: [f64; 4]) -> Self {
        R64::from_xyzw(x, y, z, w).unwrap_or(R64::IDENTITY)
    }
}

time_batch!(
    integrate_rates_f32,
    integrate_deltas_f32,
    unwrap_euler_f32,
    BUF32,
    rot_core,
    f32
);
time_batch!(
    integrate_rates_f64,
    integrate_deltas_f64,
    unwrap_euler_f64,
    BUF64,
    rot_core::f64,
    f64
);
