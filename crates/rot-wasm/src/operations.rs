//! The object API's operations on rotations (`f64`): composition, inverse, rotating a vector,
//! angles, powers. `x, y, z, w` (and `ax, …`, `bx, …`) are unit quaternions of JS `Rotation`s.

use rot_core::f64::Vec3 as DVec3;
use rot_core::Error;
use wasm_bindgen::prelude::*;

use crate::error::{refuse, Fail};
use crate::scratch::{js_rotation, put, put_result, put_rot};

/// `a * b`: applies `b` first, then `a`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn mul(ax: f64, ay: f64, az: f64, aw: f64, bx: f64, by: f64, bz: f64, bw: f64) {
    put_rot(js_rotation(ax, ay, az, aw) * js_rotation(bx, by, bz, bw));
}

/// The inverse rotation.
#[wasm_bindgen]
pub fn inverse(x: f64, y: f64, z: f64, w: f64) {
    put_rot(js_rotation(x, y, z, w).inverse());
}

/// `R v` for one vector (3 numbers out).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn apply(x: f64, y: f64, z: f64, w: f64, vx: f64, vy: f64, vz: f64) -> u32 {
    let v = DVec3::new(vx, vy, vz);
    if !v.is_finite() {
        return refuse(Fail::new(Error::NonFinite));
    }
    put(&(js_rotation(x, y, z, w) * v).to_array());
    0
}

/// The rotation angle in `[0, π]`.
#[wasm_bindgen]
#[must_use]
pub fn magnitude(x: f64, y: f64, z: f64, w: f64) -> f64 {
    js_rotation(x, y, z, w).angle()
}

/// The angle in `[0, π]` between the rotations `a` and `b`.
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn angle_to(ax: f64, ay: f64, az: f64, aw: f64, bx: f64, by: f64, bz: f64, bw: f64) -> f64 {
    js_rotation(ax, ay, az, aw).angle_to(js_rotation(bx, by, bz, bw))
}

/// `r^t` (the rotation about the same axis by `t` times the angle).
#[wasm_bindgen]
pub fn pow(x: f64, y: f64, z: f64, w: f64, t: f64) -> u32 {
    put_result(js_rotation(x, y, z, w).powf(t))
}
