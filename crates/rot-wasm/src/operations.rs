//! The object API's operations on rotations (`f64`): composition, inverse, rotating a vector,
//! angles, powers. `x, y, z, w` (and `ax, …`, `bx, …`) are unit quaternions of JS `Rotation`s.

use rot_core::f64::Vec3 as DVec3;
use rot_core::Error;
use wasm_bindgen::prelude::*;

use crate::error::{refuse, Fail};
use crate::scratch::{js_rotation, put, put_result, put_rot};

/// `a * b`: applies `b` first, then `a`. (`Rotation.mul` computes the same product in JS,
/// `js/src/formulas.ts`; `js/test/formulas.test.mjs` compares the two bit for bit.)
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

/// `R v` for one vector (3 numbers out); refused for a NaN or infinite `v`. (`Rotation.apply`
/// computes `R v` in JS, `js/src/formulas.ts`, and calls this where that result is not finite.)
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

/// The swing-twist decomposition about `(ax, ay, az)` (normalised): `r = swing · twist` (twist
/// first) with `swing_first`, else `r = twist · swing` (rot-core's `swing_twist` and
/// `twist_swing`). 10 numbers out: the swing's quaternion, the twist's, the twist angle
/// (radians, or degrees), the degenerate flag (`1` or `0`).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn swing_twist(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    ax: f64,
    ay: f64,
    az: f64,
    swing_first: bool,
    degrees: bool,
) -> u32 {
    let r = js_rotation(x, y, z, w);
    let axis = DVec3::new(ax, ay, az);
    let st = if swing_first {
        r.swing_twist(axis)
    } else {
        r.twist_swing(axis)
    };
    match st {
        Ok(st) => {
            let [sx, sy, sz, sw] = st.swing.to_xyzw();
            let [tx, ty, tz, tw] = st.twist.to_xyzw();
            let angle = if degrees {
                st.twist_angle.to_degrees()
            } else {
                st.twist_angle
            };
            let flag = f64::from(u8::from(st.degenerate));
            put(&[sx, sy, sz, sw, tx, ty, tz, tw, angle, flag]);
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}
