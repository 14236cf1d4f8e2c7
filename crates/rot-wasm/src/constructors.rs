//! The object API's constructors (`f64`): each checks its input as rot-core does and writes
//! the quaternion `[x, y, z, w]` of the rotation to the scratch output, or refuses.

use rot_core::f64::{DavenportAxes, Mat3 as DMat3, Rotation as R64, Vec3 as DVec3};
use rot_core::{Error, EulerFrame};
use wasm_bindgen::prelude::*;

use crate::convention::convention;
use crate::error::{refuse, Fail};
use crate::scratch::{input, put_result};

/// `Rotation::from_xyzw`, normalised (scipy's `from_quat`).
#[wasm_bindgen]
pub fn from_quat(x: f64, y: f64, z: f64, w: f64) -> u32 {
    put_result(R64::from_xyzw(x, y, z, w))
}

/// The rotation of the 3x3 matrix in the scratch input (9 numbers, row-major unless
/// `column_major`): checked by rot-core's `from_matrix` (or `from_matrix_with_tolerance`), or
/// the nearest rotation with `orthonormalize`.
#[wasm_bindgen]
pub fn from_matrix(column_major: bool, orthonormalize: bool, tolerance: Option<f64>) -> u32 {
    let m = DMat3::from_cols_array(&input::<9>());
    let m = if column_major { m } else { m.transpose() };
    put_result(if orthonormalize {
        R64::from_matrix_orthonormalize(m)
    } else if let Some(t) = tolerance {
        R64::from_matrix_with_tolerance(m, t)
    } else {
        R64::from_matrix(m)
    })
}

/// The rotation of the rotation vector `(x, y, z)` (radians, or degrees).
#[wasm_bindgen]
pub fn from_rotvec(x: f64, y: f64, z: f64, degrees: bool) -> u32 {
    let v = DVec3::new(x, y, z);
    put_result(if degrees {
        R64::from_rotvec_degrees(v)
    } else {
        R64::from_rotvec(v)
    })
}

/// The rotation by `angle` (radians, or degrees) about `(x, y, z)` (normalised).
#[wasm_bindgen]
pub fn from_axis_angle(x: f64, y: f64, z: f64, angle: f64, degrees: bool) -> u32 {
    let angle = if degrees { angle.to_radians() } else { angle };
    put_result(R64::from_axis_angle(DVec3::new(x, y, z), angle))
}

/// The rotation with Euler angles `a, b, c` in the convention of index `conv`.
#[wasm_bindgen]
pub fn from_euler(conv: u32, a: f64, b: f64, c: f64, degrees: bool) -> u32 {
    let c3 = match convention(conv) {
        Ok(c3) => c3,
        Err(f) => return refuse(f),
    };
    put_result(if degrees {
        R64::from_euler_degrees(c3, [a, b, c])
    } else {
        R64::from_euler(c3, [a, b, c])
    })
}

/// `Rotation::from_basis` of the vectors `a, b, c` in the scratch input (9 numbers).
#[wasm_bindgen]
pub fn from_basis() -> u32 {
    let [a0, a1, a2, b0, b1, b2, c0, c1, c2] = input::<9>();
    put_result(R64::from_basis(
        DVec3::new(a0, a1, a2),
        DVec3::new(b0, b1, b2),
        DVec3::new(c0, c1, c2),
    ))
}

/// The Davenport axes in the scratch input (9 numbers, the three axes one after the other),
/// intrinsic or extrinsic, checked by rot-core's `DavenportAxes::new`.
pub(crate) fn davenport_axes(intrinsic: bool) -> Result<DavenportAxes, Error> {
    let [a0, a1, a2, b0, b1, b2, c0, c1, c2] = input::<9>();
    let frame = if intrinsic {
        EulerFrame::Intrinsic
    } else {
        EulerFrame::Extrinsic
    };
    DavenportAxes::new(
        [
            DVec3::new(a0, a1, a2),
            DVec3::new(b0, b1, b2),
            DVec3::new(c0, c1, c2),
        ],
        frame,
    )
}

/// The rotation with Davenport angles `a, b, c` (radians, or degrees) about the axes in the
/// scratch input ([`davenport_axes`]): rot-core's `from_davenport`.
#[wasm_bindgen]
pub fn from_davenport(intrinsic: bool, a: f64, b: f64, c: f64, degrees: bool) -> u32 {
    let angles = if degrees {
        [a.to_radians(), b.to_radians(), c.to_radians()]
    } else {
        [a, b, c]
    };
    put_result(davenport_axes(intrinsic).and_then(|axes| R64::from_davenport(&axes, angles)))
}

/// The rotation with modified Rodrigues parameters `(x, y, z)`: rot-core's `from_mrp`.
#[wasm_bindgen]
pub fn from_mrp(x: f64, y: f64, z: f64) -> u32 {
    put_result(R64::from_mrp(DVec3::new(x, y, z)))
}

/// A uniformly distributed rotation from three independent uniform numbers in `[0, 1)`.
///
/// Shoemake's subgroup algorithm (K. Shoemake, "Uniform random rotations", Graphics Gems III,
/// 1992): `q = (√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃, √u₁ cos 2πu₃)`, unit by
/// construction (then normalised by rot-core to remove rounding).
#[wasm_bindgen]
pub fn random(u1: f64, u2: f64, u3: f64) -> u32 {
    if !((0.0..=1.0).contains(&u1) && (0.0..=1.0).contains(&u2) && (0.0..=1.0).contains(&u3)) {
        return refuse(Fail::new(Error::OutOfRange {
            what: "random numbers must be in [0, 1]",
        }));
    }
    let tau = core::f64::consts::TAU;
    let (r1, r2) = ((1.0 - u1).sqrt(), u1.sqrt());
    let (s2, c2) = (tau * u2).sin_cos();
    let (s3, c3) = (tau * u3).sin_cos();
    put_result(R64::from_xyzw(r1 * s2, r1 * c2, r2 * s3, r2 * c3))
}
