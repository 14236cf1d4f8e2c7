//! Rigid transforms (poses) of the object API (`f64`): rot-core's `RigidTransform`, its
//! matrices, components, ROS poses, glTF TRS, dual quaternions, exponential coordinates,
//! composition, interpolation, means and frames; and the per-element kernel of the batch
//! function `apply_transforms` in both precisions ([`f32::apply_poses`], [`f64::apply_poses`]).
//!
//! A JS `RigidTransform` travels as seven numbers in ROS order, `tx, ty, tz, qx, qy, qz, qw`
//! (its translation, then its rotation's unit quaternion), and every transform result is
//! written to the scratch output in the same order ([`put_transform`]).

use rot_core::f64::{DualQuat, Mat4 as DMat4, RigidTransform as T64, Vec3 as DVec3};
use rot_core::{Attitude, Error};
use wasm_bindgen::prelude::*;

use crate::buffers::{busy, take, BUF64};
use crate::error::{refuse, Fail};
use crate::frames::axes;
use crate::scratch::{input, js_rotation, put};

/// The transform of the seven numbers of a JS `RigidTransform` (translation finite and
/// quaternion unit by construction).
#[allow(clippy::too_many_arguments)]
fn js_transform(tx: f64, ty: f64, tz: f64, qx: f64, qy: f64, qz: f64, qw: f64) -> T64 {
    T64::from_components_unchecked(DVec3::new(tx, ty, tz), js_rotation(qx, qy, qz, qw))
}

/// The transform of the seven numbers of `v` starting at `at`, or the identity if `v` is too
/// short.
fn js_transform_at(v: &[f64], at: usize) -> T64 {
    match v.get(at..at + 7) {
        Some(&[tx, ty, tz, qx, qy, qz, qw]) => js_transform(tx, ty, tz, qx, qy, qz, qw),
        _ => T64::IDENTITY,
    }
}

/// Writes `t` as `[tx, ty, tz, qx, qy, qz, qw]` (its ROS pose) to the scratch output.
pub(crate) fn put_transform(t: T64) {
    put(&t.to_pose_xyzw());
}

/// Writes the transform of a checked result, or records the error.
fn put_transform_result(r: Result<T64, Error>) -> u32 {
    match r {
        Ok(t) => {
            put_transform(t);
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}

/// The transform of the 4x4 homogeneous matrix in the scratch input (16 numbers, row-major
/// unless `column_major`), checked by rot-core's `RigidTransform::from_mat4`.
#[wasm_bindgen]
pub fn rigid_from_matrix(column_major: bool) -> u32 {
    let m = DMat4::from_cols_array(&input::<16>());
    put_transform_result(T64::from_mat4(if column_major { m } else { m.transpose() }))
}

/// The transform of the translation `(tx, ty, tz)` (checked: finite) and the rotation of a JS
/// `Rotation` (`qx, …`): `RigidTransform::from_components`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_from_components(tx: f64, ty: f64, tz: f64, qx: f64, qy: f64, qz: f64, qw: f64) -> u32 {
    put_transform_result(T64::from_components(
        DVec3::new(tx, ty, tz),
        js_rotation(qx, qy, qz, qw),
    ))
}

/// The transform of the exponential coordinates `[φ, ρ]`: `RigidTransform::from_exp_coords`.
#[wasm_bindgen]
pub fn rigid_from_exp_coords(p0: f64, p1: f64, p2: f64, r0: f64, r1: f64, r2: f64) -> u32 {
    put_transform_result(T64::from_exp_coords([p0, p1, p2, r0, r1, r2]))
}

/// The transform of the dual quaternion in the scratch input (8 numbers: real part, then dual
/// part, each `[x, y, z, w]`, or `[w, x, y, z]` if `scalar_first`), normalised as scipy's
/// `from_dual_quat`: `RigidTransform::from_dual_quat`.
#[wasm_bindgen]
pub fn rigid_from_dual_quat(scalar_first: bool) -> u32 {
    let a = input::<8>();
    let dq = if scalar_first {
        DualQuat::from_wxyz(a)
    } else {
        DualQuat::from_xyzw(a)
    };
    put_transform_result(T64::from_dual_quat(dq))
}

/// The transform of the pose `[x, y, z, qx, qy, qz, qw]` (ROS; `[x, y, z, qw, qx, qy, qz]` if
/// `scalar_first`), its quaternion normalised as `Rotation::from_quat`:
/// `RigidTransform::from_pose_xyzw` (or `from_pose_wxyz`).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_from_pose(
    scalar_first: bool,
    x: f64,
    y: f64,
    z: f64,
    a: f64,
    b: f64,
    c: f64,
    d: f64,
) -> u32 {
    // Scalar first: reordered here, as `from_pose_wxyz` does, so that one checked path is linked.
    let pose = if scalar_first {
        [x, y, z, b, c, d, a]
    } else {
        [x, y, z, a, b, c, d]
    };
    put_transform_result(T64::from_pose_xyzw(pose))
}

/// The transform of the glTF node properties in the scratch input (10 numbers: translation,
/// rotation `[x, y, z, w]`, scale): `RigidTransform::from_gltf_trs` (a scale other than 1 is
/// refused).
#[wasm_bindgen]
pub fn rigid_from_gltf() -> u32 {
    let [t0, t1, t2, q0, q1, q2, q3, s0, s1, s2] = input::<10>();
    put_transform_result(T64::from_gltf_trs(
        [t0, t1, t2],
        [q0, q1, q2, q3],
        [s0, s1, s2],
    ))
}

/// The 4x4 homogeneous matrix (16 numbers out, row-major unless `column_major`).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_as_matrix(
    tx: f64,
    ty: f64,
    tz: f64,
    qx: f64,
    qy: f64,
    qz: f64,
    qw: f64,
    column_major: bool,
) {
    let m = js_transform(tx, ty, tz, qx, qy, qz, qw).to_mat4();
    put(&if column_major { m } else { m.transpose() }.to_cols_array());
}

/// The exponential coordinates `[φ, ρ]` (6 numbers out): `RigidTransform::to_exp_coords`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_as_exp_coords(tx: f64, ty: f64, tz: f64, qx: f64, qy: f64, qz: f64, qw: f64) {
    put(&js_transform(tx, ty, tz, qx, qy, qz, qw).to_exp_coords());
}

/// The unit dual quaternion (8 numbers out, real then dual, `[x, y, z, w]` each or
/// `[w, x, y, z]` if `scalar_first`): `RigidTransform::to_dual_quat`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_as_dual_quat(
    tx: f64,
    ty: f64,
    tz: f64,
    qx: f64,
    qy: f64,
    qz: f64,
    qw: f64,
    scalar_first: bool,
) {
    let dq = js_transform(tx, ty, tz, qx, qy, qz, qw).to_dual_quat();
    put(&if scalar_first {
        dq.to_wxyz()
    } else {
        dq.to_xyzw()
    });
}

/// How a transform acts on a vector: the [`apply_poses`](f64::apply_poses) and [`rigid_apply`]
/// modes.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Apply {
    /// A point: `R p + t` (`transform_point`).
    Point,
    /// A point, by the inverse: `Rᵀ (p − t)` (`inverse_transform_point`).
    InversePoint,
    /// A direction: `R v` (`transform_direction`).
    Direction,
    /// A direction, by the inverse: `Rᵀ v`.
    InverseDirection,
}

impl Apply {
    /// The mode of a point (`directions` false) or direction, by the transform or its inverse.
    #[must_use]
    pub fn new(inverse: bool, directions: bool) -> Apply {
        match (inverse, directions) {
            (false, false) => Apply::Point,
            (true, false) => Apply::InversePoint,
            (false, true) => Apply::Direction,
            (true, true) => Apply::InverseDirection,
        }
    }
}

/// The point or direction `(px, py, pz)` (checked: finite) under the transform (3 numbers
/// out): `transform_point`, `inverse_transform_point` (`inverse`), `transform_direction`
/// (`direction`), or the inverse rotation (both).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_apply(
    tx: f64,
    ty: f64,
    tz: f64,
    qx: f64,
    qy: f64,
    qz: f64,
    qw: f64,
    px: f64,
    py: f64,
    pz: f64,
    inverse: bool,
    direction: bool,
) -> u32 {
    let p = DVec3::new(px, py, pz);
    if !p.is_finite() {
        return refuse(Fail::new(Error::NonFinite));
    }
    let t = js_transform(tx, ty, tz, qx, qy, qz, qw);
    let v = match Apply::new(inverse, direction) {
        Apply::Point => t.transform_point(p),
        Apply::InversePoint => t.inverse_transform_point(p),
        Apply::Direction => t.transform_direction(p),
        Apply::InverseDirection => t.rotation().inverse().rotate(p),
    };
    put(&v.to_array());
    0
}

/// `a * b`: applies `b` first, then `a`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_mul(
    atx: f64,
    aty: f64,
    atz: f64,
    aqx: f64,
    aqy: f64,
    aqz: f64,
    aqw: f64,
    btx: f64,
    bty: f64,
    btz: f64,
    bqx: f64,
    bqy: f64,
    bqz: f64,
    bqw: f64,
) {
    let a = js_transform(atx, aty, atz, aqx, aqy, aqz, aqw);
    let b = js_transform(btx, bty, btz, bqx, bqy, bqz, bqw);
    put_transform(a * b);
}

/// The inverse transform `(R⁻¹, −R⁻¹ t)`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_inverse(tx: f64, ty: f64, tz: f64, qx: f64, qy: f64, qz: f64, qw: f64) {
    put_transform(js_transform(tx, ty, tz, qx, qy, qz, qw).inverse());
}

/// The transform raised to the power `p` (`RigidTransform::powf`, refused for a non-finite `p`
/// or an overflow).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_pow(tx: f64, ty: f64, tz: f64, qx: f64, qy: f64, qz: f64, qw: f64, p: f64) -> u32 {
    put_transform_result(js_transform(tx, ty, tz, qx, qy, qz, qw).powf(p))
}

/// True if the two transforms are the same motion within `rotation_tolerance` radians and
/// `translation_tolerance` in distance (`RigidTransform::approx_eq`).
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn rigid_approx_eq(
    atx: f64,
    aty: f64,
    atz: f64,
    aqx: f64,
    aqy: f64,
    aqz: f64,
    aqw: f64,
    btx: f64,
    bty: f64,
    btz: f64,
    bqx: f64,
    bqy: f64,
    bqz: f64,
    bqw: f64,
    rotation_tolerance: f64,
    translation_tolerance: f64,
) -> bool {
    let a = js_transform(atx, aty, atz, aqx, aqy, aqz, aqw);
    let b = js_transform(btx, bty, btz, bqx, bqy, bqz, bqw);
    a.approx_eq(b, rotation_tolerance, translation_tolerance)
}

/// Interpolation from `a` to `b` at `t` (must be finite): `kind` 0 is the screw interpolation
/// `sclerp`, 1 `interpolate_decoupled` (slerp and lerp).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_interpolate(
    kind: u32,
    atx: f64,
    aty: f64,
    atz: f64,
    aqx: f64,
    aqy: f64,
    aqz: f64,
    aqw: f64,
    btx: f64,
    bty: f64,
    btz: f64,
    bqx: f64,
    bqy: f64,
    bqz: f64,
    bqw: f64,
    t: f64,
) -> u32 {
    let a = js_transform(atx, aty, atz, aqx, aqy, aqz, aqw);
    let b = js_transform(btx, bty, btz, bqx, bqy, bqz, bqw);
    let r = match kind {
        0 | 1 if !t.is_finite() => return refuse(Fail::new(Error::NonFinite)),
        0 => a.sclerp(b, t),
        1 => a.interpolate_decoupled(b, t),
        _ => {
            return refuse(Fail::new(Error::OutOfRange {
                what: "interpolation kind must be 0 or 1",
            }))
        }
    };
    // Extrapolation far outside [0, 1] can overflow the translation.
    if !r.translation().is_finite() {
        return refuse(Fail::new(Error::NonFinite));
    }
    put_transform(r);
    0
}

/// The (weighted) mean of `n` transforms in slot 0 of the `f64` buffers (`7n` numbers, from
/// JS `RigidTransform`s), with `n` weights in slot 1 if `weighted`: `RigidTransform::mean`
/// (or `weighted_mean`), scipy's `mean`.
#[wasm_bindgen]
pub fn rigid_mean(n: usize, weighted: bool) -> u32 {
    let r = BUF64.with(|b| -> Result<T64, Fail> {
        let b = b.try_borrow().map_err(|_| busy())?;
        let [v, w, ..] = &*b;
        let v = take(v, n, 7)?;
        let transforms: Vec<T64> = v.chunks_exact(7).map(|c| js_transform_at(c, 0)).collect();
        // Unweighted as weights of 1 (the same numbers): one copy of the mean's code.
        let ones;
        let w = if weighted {
            take(w, n, 1)?
        } else {
            ones = vec![1.0; n];
            &ones
        };
        Ok(T64::weighted_mean(&transforms, w)?)
    });
    match r {
        Ok(t) => {
            put_transform(t);
            0
        }
        Err(f) => refuse(f),
    }
}

/// The pose re-expressed with body axes `to_body` in world axes `to_world` (frame codes of
/// [`parse_axes`](crate::parse_axes)), from `from_body` in `from_world`:
/// `RigidTransform::reexpress` (`R′ = C_w R C_bᵀ`, `t′ = C_w t`). With `from_world ==
/// from_body` and `to_world == to_body` this is the operator form `C T Cᵀ`. Refused
/// (`InvalidAxes`) if the world and body changes differ in handedness.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rigid_reexpress(
    tx: f64,
    ty: f64,
    tz: f64,
    qx: f64,
    qy: f64,
    qz: f64,
    qw: f64,
    from_world: u32,
    from_body: u32,
    to_world: u32,
    to_body: u32,
) -> u32 {
    let attitude = (|| {
        let (fw, fb) = (axes(from_world)?, axes(from_body)?);
        let (tw, tb) = (axes(to_world)?, axes(to_body)?);
        Ok::<_, Fail>(Attitude::new(fw, fb, tw, tb)?)
    })();
    match attitude {
        Ok(a) => {
            put_transform(js_transform(tx, ty, tz, qx, qy, qz, qw).reexpress(a));
            0
        }
        Err(f) => refuse(f),
    }
}

/// The per-element kernel of `apply_transforms` in both precisions, from one source.
macro_rules! apply_poses {
    ($p:ident) => {
        /// `apply_transforms`' kernel in this precision.
        pub mod $p {
            use rot_core::$p::{RigidTransform, Vec3};

            use super::Apply;
            use crate::error::Fail;

            /// Pose `i` of `poses` (7 numbers each, `[x, y, z, qx, qy, qz, qw]`, or
            /// `[x, y, z, qw, qx, qy, qz]` if `scalar_first`), checked as
            /// `RigidTransform::from_pose_xyzw` (or `_wxyz`) checks it; a refusal names
            /// element `i`.
            // Not inlined: one copy of the checks for the one pose and the many.
            #[inline(never)]
            fn pose(poses: &[$p], i: usize, scalar_first: bool) -> Result<RigidTransform, Fail> {
                let mut p: [$p; 7] = poses
                    .get(7 * i..7 * i + 7)
                    .and_then(|c| c.try_into().ok())
                    .ok_or(Fail::length(7 * (i + 1), poses.len()))?;
                if scalar_first {
                    // [qw, qx, qy, qz] → [qx, qy, qz, qw], as `from_pose_wxyz` reorders.
                    if let Some(q) = p.get_mut(3..) {
                        q.rotate_left(1);
                    }
                }
                RigidTransform::from_pose_xyzw(p).map_err(|e| Fail::at(e, i))
            }

            /// `mode` applied to each of the `n` vectors (3 numbers each; `points` holds one,
            /// used for all, or `n`) by the poses (one, used for all, or `n`): out[i] is the
            /// vector `i` under pose `i`, written in `out` (`3n` numbers). Per element through
            /// rot-core's `RigidTransform` (`transform_point`, `inverse_transform_point`,
            /// `transform_direction`, the inverse rotation); the points must be finite
            /// (checked by the caller).
            ///
            /// # Errors
            /// A pose's refusal (`NonFinite`, `ZeroNorm`) with its element, or
            /// `LengthMismatch` for counts other than 1 and `n`.
            pub fn apply_poses(
                poses: &[$p],
                points: &[$p],
                n: usize,
                out: &mut [$p],
                scalar_first: bool,
                mode: Apply,
            ) -> Result<(), Fail> {
                let (np, nv) = (poses.len() / 7, points.len() / 3);
                for (count, stride) in [(np, 7), (nv, 3)] {
                    if count != 1 && count != n {
                        return Err(Fail::length(stride * n, stride * count));
                    }
                }
                if out.len() != 3 * n {
                    return Err(Fail::length(3 * n, out.len()));
                }
                let one = if np == 1 {
                    Some(pose(poses, 0, scalar_first)?)
                } else {
                    None
                };
                for (i, o) in out.chunks_exact_mut(3).enumerate() {
                    let t = match one {
                        Some(t) => t,
                        None => pose(poses, i, scalar_first)?,
                    };
                    let j = if nv == 1 { 0 } else { i };
                    let v = match points.get(3 * j..3 * j + 3) {
                        Some(&[x, y, z]) => Vec3::new(x, y, z),
                        _ => return Err(Fail::length(3 * n, points.len())),
                    };
                    let r = match mode {
                        Apply::Point => t.transform_point(v),
                        Apply::InversePoint => t.inverse_transform_point(v),
                        Apply::Direction => t.transform_direction(v),
                        Apply::InverseDirection => t.rotation().inverse().rotate(v),
                    };
                    for (d, x) in o.iter_mut().zip(r.to_array()) {
                        *d = x;
                    }
                }
                Ok(())
            }
        }
    };
}

apply_poses!(f32);
apply_poses!(f64);
