//! The object API's views (`f64`): `x, y, z, w` is the unit quaternion of a JS `Rotation`; each
//! writes its numbers to the scratch output.

use wasm_bindgen::prelude::*;

use rot_core::Error;

use crate::constructors::davenport_axes;
use crate::convention::convention;
use crate::error::{refuse, Fail};
use crate::scratch::{js_rotation, put};

/// The quaternion, scalar last or first, as stored or in rot-core's canonical form (`w ≥ 0`).
#[wasm_bindgen]
pub fn as_quat(x: f64, y: f64, z: f64, w: f64, scalar_first: bool, canonical: bool) {
    let r = js_rotation(x, y, z, w);
    let r = if canonical { r.canonical() } else { r };
    put(&if scalar_first {
        r.to_wxyz()
    } else {
        r.to_xyzw()
    });
}

/// The 3x3 matrix, 9 numbers row-major (or column-major). (`Rotation.asMatrix` with an `out`
/// computes it in JS, `js/src/formulas.ts`, tested bit for bit against this export.)
#[wasm_bindgen]
pub fn as_matrix(x: f64, y: f64, z: f64, w: f64, column_major: bool) {
    let m = js_rotation(x, y, z, w).to_matrix();
    put(&if column_major { m } else { m.transpose() }.to_cols_array());
}

/// The 4x4 homogeneous matrix, 16 numbers column-major (WebGL's layout).
#[wasm_bindgen]
pub fn as_matrix4(x: f64, y: f64, z: f64, w: f64) {
    put(&js_rotation(x, y, z, w).to_mat4().to_cols_array());
}

/// The rotation vector (radians, or degrees).
#[wasm_bindgen]
pub fn as_rotvec(x: f64, y: f64, z: f64, w: f64, degrees: bool) {
    let r = js_rotation(x, y, z, w);
    put(&if degrees {
        r.to_rotvec_degrees()
    } else {
        r.to_rotvec()
    }
    .to_array());
}

/// The unit axis and the angle in `[0, π]` (or degrees): 4 numbers.
#[wasm_bindgen]
pub fn as_axis_angle(x: f64, y: f64, z: f64, w: f64, degrees: bool) {
    let (axis, angle) = js_rotation(x, y, z, w).to_axis_angle();
    let angle = if degrees { angle.to_degrees() } else { angle };
    put(&[axis.x, axis.y, axis.z, angle]);
}

/// The canonical Euler angles in the convention of index `conv`, and the gimbal-lock flag
/// (`1` or `0`) as the fourth number.
#[wasm_bindgen]
pub fn as_euler(x: f64, y: f64, z: f64, w: f64, conv: u32, degrees: bool) -> u32 {
    let c3 = match convention(conv) {
        Ok(c3) => c3,
        Err(f) => return refuse(f),
    };
    let r = js_rotation(x, y, z, w);
    let e = if degrees {
        r.to_euler_degrees(c3)
    } else {
        r.to_euler(c3)
    };
    let [a, b, c] = e.angles;
    put(&[a, b, c, f64::from(u8::from(e.gimbal_lock))]);
    0
}

/// The Davenport angles (radians, or degrees) about the axes in the scratch input (see
/// `from_davenport`) and the gimbal-lock flag (`1` or `0`) as the fourth number: rot-core's
/// `to_davenport`. Refused if the axes are.
#[wasm_bindgen]
pub fn as_davenport(x: f64, y: f64, z: f64, w: f64, intrinsic: bool, degrees: bool) -> u32 {
    let axes = match davenport_axes(intrinsic) {
        Ok(a) => a,
        Err(e) => return refuse(Fail::new(e)),
    };
    let e = js_rotation(x, y, z, w).to_davenport(&axes);
    let [a, b, c] = if degrees {
        e.angles.map(f64::to_degrees)
    } else {
        e.angles
    };
    put(&[a, b, c, f64::from(u8::from(e.gimbal_lock))]);
    0
}

/// The modified Rodrigues parameters of norm at most 1 (rot-core's `to_mrp`), or with `shadow`
/// the shadow set (`to_mrp_shadow`), which the identity does not have (refused: `OutOfRange`).
#[wasm_bindgen]
pub fn as_mrp(x: f64, y: f64, z: f64, w: f64, shadow: bool) -> u32 {
    let r = js_rotation(x, y, z, w);
    let p = if shadow {
        match r.to_mrp_shadow() {
            Some(p) => p,
            None => return refuse(Fail::new(Error::OutOfRange {
                what: "the identity has no shadow set (nor has a rotation within 1e-308 rad of it)",
            })),
        }
    } else {
        r.to_mrp()
    };
    put(&p.to_array());
    0
}
