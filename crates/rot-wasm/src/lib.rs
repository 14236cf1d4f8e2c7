//! # rot-wasm
//!
//! The WebAssembly half of the `rot-wasm` npm package: thin `#[wasm_bindgen]` exports over
//! [`rot_core::f64`] (the object API, numbers are `f64` inside) and over both precisions of
//! rot-core (the typed-array batch functions: `Float32Array` runs the `f32` code, `Float64Array`
//! the `f64` code). Every result is computed by rot-core; this crate only moves numbers.
//!
//! The JavaScript layer of the package (`js/src/`) is the public API. The exports here are its
//! private calling convention, designed so that a call costs no allocation and no input can
//! reach a wasm trap:
//!
//! * **Scalars in, scratch out.** Arguments travel as `f64` scalars; results are written to a
//!   small scratch area in wasm memory ([`scratch_ptr`], [`SCRATCH_OUT`] numbers of output, then
//!   [`SCRATCH_IN`] numbers of input for the functions that take more than a few numbers, such
//!   as a 3x3 matrix). JS reads and writes it through one `Float64Array` view.
//! * **Status codes.** A fallible function returns `0` (done) or `1` (refused); then
//!   [`error_kind`] and its fields say why and [`error_index`] which element of a batch it
//!   was; JS turns that into a `RangeError` with rot-core's text (see [`error_message`]).
//! * **Batch buffers.** Each precision has four reusable buffers ("slots", [`buffer_f32`],
//!   [`buffer_f64`]): JS copies its inputs into slots 0–2, calls a kernel with the element
//!   count, and copies the result out of slot 3 — or, for data kept in a JS `WasmArray`
//!   ([`RawF32`], [`RawF64`]), swaps its `Vec` into the slot and back (no copy). The kernels
//!   check every length against the buffers they were given, so wrong counts give an error,
//!   never an out-of-bounds access.
//! * **No panics.** No indexing that can fail, no `unwrap`, buffers grow with `try_reserve`, and
//!   all code is safe Rust (`#![deny(unsafe_code)]`; the only `unsafe` is inside the
//!   `wasm_bindgen` macro expansion).
//!
//! The batch kernels are rot-core's (`rot_core::batch`, SIMD lanes, `simd128` in the package),
//! called after the checks that make the batch functions refuse what the object API refuses.

#![deny(missing_docs)]
#![deny(unsafe_code)]

use core::cell::{Cell, RefCell};
use core::fmt;

use rot_core::f64::{
    Mat3 as DMat3, Quat as DQuat, Rotation as R64, Spherical, Spline, Vec3 as DVec3,
};
use rot_core::{Convention, Error, SphericalSingularity};
use wasm_bindgen::prelude::*;

/// Numbers of output at the start of the scratch area (the largest result is a 4x4 matrix).
pub const SCRATCH_OUT: usize = 20;
/// Numbers of input after the output part (the largest input is a squad: four quaternions).
pub const SCRATCH_IN: usize = 20;
const SCRATCH_LEN: usize = SCRATCH_OUT + SCRATCH_IN;
/// Batch buffers per precision: slots 0–2 (inputs) and 3 (output) are JS's, 4 and 5 are the
/// kernels' temporaries (normalised quaternions).
const SLOTS: usize = 6;

/// Why a call was refused.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Failure {
    /// rot-core refused the input.
    Core(Error),
    /// A batch buffer of this many bytes could not be allocated.
    OutOfMemory {
        /// The size asked for.
        bytes: usize,
    },
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Core(e) => e.fmt(f),
            Failure::OutOfMemory { bytes } => {
                write!(
                    f,
                    "cannot allocate a buffer of {bytes} bytes in wasm memory"
                )
            }
        }
    }
}

/// A refusal and the batch element it concerns.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Fail {
    why: Failure,
    index: Option<usize>,
}

impl Fail {
    fn new(e: Error) -> Fail {
        Fail {
            why: Failure::Core(e),
            index: None,
        }
    }
    fn at(e: Error, index: usize) -> Fail {
        Fail {
            why: Failure::Core(e),
            index: Some(index),
        }
    }
    fn length(expected: usize, found: usize) -> Fail {
        Fail::new(Error::LengthMismatch { expected, found })
    }
}

impl From<Error> for Fail {
    fn from(e: Error) -> Fail {
        Fail::new(e)
    }
}

thread_local! {
    static LAST: Cell<Option<Fail>> = const { Cell::new(None) };
    static SCRATCH: [Cell<f64>; SCRATCH_LEN] = const { [const { Cell::new(0.0) }; SCRATCH_LEN] };
    static BUF32: RefCell<[Vec<f32>; SLOTS]> = const { RefCell::new([const { Vec::new() }; SLOTS]) };
    static BUF64: RefCell<[Vec<f64>; SLOTS]> = const { RefCell::new([const { Vec::new() }; SLOTS]) };
}

/// Records `f` as the last error and returns the status `1`.
fn refuse(f: Fail) -> u32 {
    LAST.with(|l| l.set(Some(f)));
    1
}

/// `0` for `Ok`, else records the error and returns `1`.
fn status(r: Result<(), Fail>) -> u32 {
    match r {
        Ok(()) => 0,
        Err(f) => refuse(f),
    }
}

/// Writes `values` to the output part of the scratch area.
fn put(values: &[f64]) {
    SCRATCH.with(|s| {
        for (cell, v) in s.iter().zip(values) {
            cell.set(*v);
        }
    });
}

/// Writes the quaternion of `r` as `[x, y, z, w]`.
fn put_rot(r: R64) {
    put(&r.to_xyzw());
}

/// Writes the quaternion of a checked result, or records the error.
fn put_result(r: Result<R64, Error>) -> u32 {
    match r {
        Ok(r) => {
            put_rot(r);
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}

/// The first `N` numbers of the input part of the scratch area.
fn input<const N: usize>() -> [f64; N] {
    SCRATCH.with(|s| core::array::from_fn(|i| s.get(SCRATCH_OUT + i).map_or(0.0, Cell::get)))
}

/// The rotation of a quaternion that came from a JS `Rotation` (unit by construction).
fn rq(x: f64, y: f64, z: f64, w: f64) -> R64 {
    R64::from_quat_unchecked(DQuat::from_xyzw(x, y, z, w))
}

/// The rotation of four numbers of the scratch input starting at `at`.
fn rq_at(v: &[f64], at: usize) -> R64 {
    match v.get(at..at + 4) {
        Some(&[x, y, z, w]) => rq(x, y, z, w),
        _ => R64::IDENTITY,
    }
}

fn convention(index: u32) -> Result<Convention, Fail> {
    Convention::ALL
        .get(index as usize)
        .copied()
        .ok_or(Fail::new(Error::OutOfRange {
            what: "convention index must be below 24",
        }))
}

// ---------------------------------------------------------------------------------------------
// Module plumbing

/// The module's `WebAssembly.Memory` (JS reads the scratch area and the buffers through it).
#[wasm_bindgen]
pub fn module_memory() -> JsValue {
    wasm_bindgen::memory()
}

/// Byte address of the scratch area: [`SCRATCH_OUT`] output numbers, then [`SCRATCH_IN`]
/// input numbers (`f64`).
#[wasm_bindgen]
pub fn scratch_ptr() -> usize {
    SCRATCH.with(|s| s.as_ptr() as usize)
}

/// Byte address of the input part of the scratch area ([`SCRATCH_IN`] numbers).
#[wasm_bindgen]
pub fn scratch_in_ptr() -> usize {
    SCRATCH.with(|s| {
        s.get(SCRATCH_OUT)
            .map_or(0, |c| c as *const Cell<f64> as usize)
    })
}

/// The scratch area as numbers (for tests; JS reads memory directly).
#[must_use]
pub fn scratch() -> [f64; SCRATCH_LEN] {
    SCRATCH.with(|s| core::array::from_fn(|i| s.get(i).map_or(0.0, Cell::get)))
}

/// Writes numbers to the input part of the scratch area (for tests; JS writes memory directly).
pub fn set_scratch_input(values: &[f64]) {
    SCRATCH.with(|s| {
        for (cell, v) in s.iter().skip(SCRATCH_OUT).zip(values) {
            cell.set(*v);
        }
    });
}

/// Why the last refused call was refused, as text (rot-core's `Display` of its [`Error`]).
///
/// Not exported: formatting a float (the deviation of a non-orthonormal matrix) would link
/// core's float formatting, 12 KB gzipped, into the package. JS builds the same text from
/// [`error_kind`], [`error_number`], [`error_detail`] and the message templates that
/// `examples/messages.rs` prints from rot-core's `Display` at build time (one source of text).
#[must_use]
pub fn error_message() -> String {
    LAST.with(|l| match l.get() {
        Some(f) => f.why.to_string(),
        None => String::from("no error"),
    })
}

/// The kind of the last refusal, the key of the message templates: 1 `NonFinite`, 2
/// `ZeroNorm`, 3 `NotOrthonormal`, 4 `Reflection`, 5 `Singular`, 6 `NotRotationMat4`, 7
/// `InvalidSequence`, 8 `LengthMismatch`, 9 `OutOfRange`, 10 out of memory; 0 for no error, 11
/// for an error kind this crate does not know yet.
#[wasm_bindgen]
#[must_use]
pub fn error_kind() -> u32 {
    LAST.with(|l| l.get().map_or(0, |f| kind_of(f.why).0))
}

/// Number `i` (0 or 1) of the last refusal: the deviation of a non-orthonormal matrix, the
/// expected and found lengths of a mismatch, the bytes that could not be allocated.
#[wasm_bindgen]
#[must_use]
pub fn error_number(i: u32) -> f64 {
    LAST.with(|l| {
        l.get()
            .and_then(|f| kind_of(f.why).1.get(i as usize).copied())
            .unwrap_or(f64::NAN)
    })
}

/// The text field of the last refusal (the reason of an invalid sequence, what is out of
/// range), or an empty string.
#[wasm_bindgen]
#[must_use]
pub fn error_detail() -> String {
    LAST.with(|l| match l.get().map(|f| f.why) {
        Some(Failure::Core(Error::InvalidSequence { reason })) => String::from(reason),
        Some(Failure::Core(Error::OutOfRange { what })) => String::from(what),
        _ => String::new(),
    })
}

/// The kind number (see [`error_kind`]) and the numbers of a refusal.
#[must_use]
pub fn kind_of(f: Failure) -> (u32, [f64; 2]) {
    match f {
        Failure::Core(e) => match e {
            Error::NonFinite => (1, [0.0; 2]),
            Error::ZeroNorm => (2, [0.0; 2]),
            Error::NotOrthonormal { deviation } => (3, [deviation, 0.0]),
            Error::Reflection => (4, [0.0; 2]),
            Error::Singular => (5, [0.0; 2]),
            Error::NotRotationMat4 => (6, [0.0; 2]),
            Error::InvalidSequence { .. } => (7, [0.0; 2]),
            Error::LengthMismatch { expected, found } => (8, [expected as f64, found as f64]),
            Error::OutOfRange { .. } => (9, [0.0; 2]),
            _ => (11, [0.0; 2]),
        },
        Failure::OutOfMemory { bytes } => (10, [bytes as f64, 0.0]),
    }
}

/// The batch element the last refusal concerns, or `-1` if it concerns no one element.
#[wasm_bindgen]
#[must_use]
pub fn error_index() -> f64 {
    LAST.with(|l| match l.get().and_then(|f| f.index) {
        Some(i) => i as f64,
        None => -1.0,
    })
}

/// True if the module was compiled with wasm SIMD (`-C target-feature=+simd128`), as the
/// package build does.
#[wasm_bindgen]
#[must_use]
pub fn simd128() -> bool {
    cfg!(target_feature = "simd128")
}

/// The crate version (the npm package carries the same).
#[wasm_bindgen]
#[must_use]
pub fn version() -> String {
    String::from(env!("CARGO_PKG_VERSION"))
}

/// The index in [`Convention::ALL`] of the convention named `text` (scipy's form: `"ZYX"`
/// intrinsic, `"zyx"` extrinsic), or `-1` (refused: [`error_message`] says why).
#[wasm_bindgen]
pub fn parse_convention(text: &str) -> i32 {
    match Convention::parse(text) {
        Ok(c) => match Convention::ALL.iter().position(|&k| k == c) {
            Some(i) => i as i32,
            None => -1,
        },
        Err(e) => {
            refuse(Fail::new(e));
            -1
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Constructors (f64). Each writes the quaternion [x, y, z, w] to the scratch output.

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

// ---------------------------------------------------------------------------------------------
// Views (f64). `x, y, z, w` is the unit quaternion of a JS `Rotation`.

/// The quaternion, scalar last or first, as stored or in rot-core's canonical form (`w ≥ 0`).
#[wasm_bindgen]
pub fn as_quat(x: f64, y: f64, z: f64, w: f64, scalar_first: bool, canonical: bool) {
    let r = rq(x, y, z, w);
    let r = if canonical { r.canonical() } else { r };
    put(&if scalar_first {
        r.to_wxyz()
    } else {
        r.to_xyzw()
    });
}

/// The 3x3 matrix, 9 numbers row-major (or column-major).
#[wasm_bindgen]
pub fn as_matrix(x: f64, y: f64, z: f64, w: f64, column_major: bool) {
    let m = rq(x, y, z, w).to_matrix();
    put(&if column_major { m } else { m.transpose() }.to_cols_array());
}

/// The 4x4 homogeneous matrix, 16 numbers column-major (WebGL's layout).
#[wasm_bindgen]
pub fn as_matrix4(x: f64, y: f64, z: f64, w: f64) {
    put(&rq(x, y, z, w).to_mat4().to_cols_array());
}

/// The rotation vector (radians, or degrees).
#[wasm_bindgen]
pub fn as_rotvec(x: f64, y: f64, z: f64, w: f64, degrees: bool) {
    let r = rq(x, y, z, w);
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
    let (axis, angle) = rq(x, y, z, w).to_axis_angle();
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
    let r = rq(x, y, z, w);
    let e = if degrees {
        r.to_euler_degrees(c3)
    } else {
        r.to_euler(c3)
    };
    let [a, b, c] = e.angles;
    put(&[a, b, c, f64::from(u8::from(e.gimbal_lock))]);
    0
}

// ---------------------------------------------------------------------------------------------
// Operations (f64)

/// `a * b`: applies `b` first, then `a`.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn mul(ax: f64, ay: f64, az: f64, aw: f64, bx: f64, by: f64, bz: f64, bw: f64) {
    put_rot(rq(ax, ay, az, aw) * rq(bx, by, bz, bw));
}

/// The inverse rotation.
#[wasm_bindgen]
pub fn inverse(x: f64, y: f64, z: f64, w: f64) {
    put_rot(rq(x, y, z, w).inverse());
}

/// `R v` for one vector (3 numbers out).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn apply(x: f64, y: f64, z: f64, w: f64, vx: f64, vy: f64, vz: f64) -> u32 {
    let v = DVec3::new(vx, vy, vz);
    if !v.is_finite() {
        return refuse(Fail::new(Error::NonFinite));
    }
    put(&(rq(x, y, z, w) * v).to_array());
    0
}

/// The rotation angle in `[0, π]`.
#[wasm_bindgen]
#[must_use]
pub fn magnitude(x: f64, y: f64, z: f64, w: f64) -> f64 {
    rq(x, y, z, w).angle()
}

/// The angle in `[0, π]` between the rotations `a` and `b`.
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn angle_to(ax: f64, ay: f64, az: f64, aw: f64, bx: f64, by: f64, bz: f64, bw: f64) -> f64 {
    rq(ax, ay, az, aw).angle_to(rq(bx, by, bz, bw))
}

/// Interpolation between `a` and `b`: `kind` 0 is the short-way `slerp` at `t`, 1 `nlerp` at `t`
/// (`t` must be finite), 2 `rotate_towards` by at most `t` radians (`t` must not be NaN).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn interpolate(
    kind: u32,
    ax: f64,
    ay: f64,
    az: f64,
    aw: f64,
    bx: f64,
    by: f64,
    bz: f64,
    bw: f64,
    t: f64,
) -> u32 {
    let (a, b) = (rq(ax, ay, az, aw), rq(bx, by, bz, bw));
    let r = match kind {
        0 if t.is_finite() => a.slerp(b, t),
        1 if t.is_finite() => a.nlerp(b, t),
        2 if !t.is_nan() => a.rotate_towards(b, t),
        0..=2 => return refuse(Fail::new(Error::NonFinite)),
        _ => {
            return refuse(Fail::new(Error::OutOfRange {
                what: "interpolation kind must be 0, 1 or 2",
            }))
        }
    };
    put_rot(r);
    0
}

/// `r^t` (the rotation about the same axis by `t` times the angle).
#[wasm_bindgen]
pub fn pow(x: f64, y: f64, z: f64, w: f64, t: f64) -> u32 {
    put_result(rq(x, y, z, w).powf(t))
}

/// Shoemake's squad of the scratch input `[a, helper_a, helper_b, b]` (16 numbers) at `t`.
#[wasm_bindgen]
pub fn squad(t: f64) -> u32 {
    if !t.is_finite() {
        return refuse(Fail::new(Error::NonFinite));
    }
    let v = input::<16>();
    put_rot(rq_at(&v, 0).squad(rq_at(&v, 4), rq_at(&v, 8), rq_at(&v, 12), t));
    0
}

/// The squad helper of the scratch input `[prev, cur, next]` (12 numbers).
#[wasm_bindgen]
pub fn squad_intermediate() {
    let v = input::<12>();
    put_rot(R64::squad_intermediate(
        rq_at(&v, 0),
        rq_at(&v, 4),
        rq_at(&v, 8),
    ));
}

/// The (weighted) chordal mean of `n` quaternions in slot 0 of the `f64` buffers (`4n`
/// numbers, from JS `Rotation`s), with `n` weights in slot 1 if `weighted`.
#[wasm_bindgen]
pub fn mean(n: usize, weighted: bool) -> u32 {
    let r = BUF64.with(|b| -> Result<R64, Fail> {
        let b = b.try_borrow().map_err(|_| busy())?;
        let [q, w, ..] = &*b;
        let q = take(q, n, 4)?;
        let rotations: Vec<R64> = q.chunks_exact(4).map(|c| rq_at(c, 0)).collect::<Vec<R64>>();
        if weighted {
            Ok(R64::weighted_mean(&rotations, take(w, n, 1)?)?)
        } else {
            Ok(R64::mean(&rotations)?)
        }
    });
    match r {
        Ok(r) => {
            put_rot(r);
            0
        }
        Err(f) => refuse(f),
    }
}

// ---------------------------------------------------------------------------------------------
// Spherical coordinates (f64, ISO 80000-2: θ from +z, φ from +x toward +y)

/// `Spherical::new(r, θ, φ)` (checked: finite, `r ≥ 0`; angles in radians, or degrees), then
/// `to_cartesian`: 3 numbers `[x, y, z]`.
#[wasm_bindgen]
pub fn spherical_to_cartesian(r: f64, theta: f64, phi: f64, degrees: bool) -> u32 {
    let (theta, phi) = if degrees {
        (theta.to_radians(), phi.to_radians())
    } else {
        (theta, phi)
    };
    match Spherical::new(r, theta, phi) {
        Ok(s) => {
            put(&s.to_cartesian().to_array());
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}

/// `Spherical::from_cartesian(x, y, z)`: 4 numbers `[r, θ, φ, flag]` (angles in radians, or
/// degrees), the flag `0` for a regular point, `1` on the polar axis (φ reported as 0), `2` at
/// the origin (θ and φ reported as 0).
#[wasm_bindgen]
pub fn spherical_from_cartesian(x: f64, y: f64, z: f64, degrees: bool) -> u32 {
    match Spherical::from_cartesian(DVec3::new(x, y, z)) {
        Ok((s, flag)) => {
            let flag = match flag {
                SphericalSingularity::None => 0.0,
                SphericalSingularity::Pole => 1.0,
                SphericalSingularity::Origin => 2.0,
            };
            let (theta, phi) = if degrees {
                (s.theta.to_degrees(), s.phi.to_degrees())
            } else {
                (s.theta, s.phi)
            };
            put(&[s.r, theta, phi, flag]);
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}

// ---------------------------------------------------------------------------------------------
// Keyframe splines (f64)

/// Keyframes for rot-core's [`Spline`] (squad through the keys, or scipy's piecewise slerp),
/// owned on the wasm side; the JS `RotationSpline` holds one (freed by wasm-bindgen's
/// `FinalizationRegistry` when the JS object is collected).
#[wasm_bindgen]
pub struct RawSpline {
    times: Vec<f64>,
    keys: Vec<R64>,
}

#[wasm_bindgen]
impl RawSpline {
    /// A spline of `n` keys: times from slot 0 and quaternions (`4n`, from JS `Rotation`s) from
    /// slot 1 of the `f64` buffers. `None` if refused (checked by [`Spline::new`]).
    #[must_use]
    pub fn create(n: usize) -> Option<RawSpline> {
        let made = BUF64.with(|b| -> Result<RawSpline, Fail> {
            let b = b.try_borrow().map_err(|_| busy())?;
            let [t, q, ..] = &*b;
            let times = take(t, n, 1)?.to_vec();
            let keys: Vec<R64> = take(q, n, 4)?
                .chunks_exact(4)
                .map(|c| rq_at(c, 0))
                .collect();
            Spline::new(&times, &keys)?;
            Ok(RawSpline { times, keys })
        });
        match made {
            Ok(s) => Some(s),
            Err(f) => {
                refuse(f);
                None
            }
        }
    }

    /// The number of keys.
    #[must_use]
    pub fn len(&self) -> usize {
        self.keys.len()
    }

    /// True if there are no keys (never: [`RawSpline::create`] refuses that).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.keys.is_empty()
    }

    /// The spline at time `t` (squad, or piecewise slerp), written to the scratch output.
    pub fn at(&self, t: f64, use_squad: bool) -> u32 {
        if t.is_nan() {
            return refuse(Fail::new(Error::NonFinite));
        }
        match Spline::new(&self.times, &self.keys) {
            Ok(s) => {
                put_rot(if use_squad { s.squad(t) } else { s.slerp(t) });
                0
            }
            Err(e) => refuse(Fail::new(e)),
        }
    }

    /// The spline at the `n` times in slot 0 of the `f64` buffers, quaternions to slot 3.
    pub fn sample(&self, n: usize, use_squad: bool) -> u32 {
        status(BUF64.with(|b| {
            let mut b = b.try_borrow_mut().map_err(|_| busy())?;
            let [t, _, _, out, ..] = &mut *b;
            let s = Spline::new(&self.times, &self.keys)?;
            let t = take(t, n, 1)?;
            let out = out_vec(out, n, 4)?;
            for (i, (t, o)) in t.iter().zip(out.chunks_exact_mut(4)).enumerate() {
                if t.is_nan() {
                    return Err(Fail::at(Error::NonFinite, i));
                }
                let r = if use_squad { s.squad(*t) } else { s.slerp(*t) };
                for (d, v) in o.iter_mut().zip(r.to_xyzw()) {
                    *d = v;
                }
            }
            Ok(())
        }))
    }
}

// ---------------------------------------------------------------------------------------------
// Batch buffers and kernels

fn busy() -> Fail {
    Fail::new(Error::OutOfRange {
        what: "batch buffers are in use (re-entrant call)",
    })
}

/// The first `n·k` numbers of `s`, or a length error.
fn take<R>(s: &[R], n: usize, k: usize) -> Result<&[R], Fail> {
    match n.checked_mul(k) {
        Some(len) => s.get(..len).ok_or(Fail::length(len, s.len())),
        None => Err(Fail::length(usize::MAX, s.len())),
    }
}

/// Makes buffer `slot` hold at least `len` numbers (never shrinks; contents unspecified).
fn grow<R: Copy + Default>(v: &mut Vec<R>, len: usize) -> Result<(), Fail> {
    if v.len() < len {
        let bytes = len.saturating_mul(core::mem::size_of::<R>());
        let oom = Fail {
            why: Failure::OutOfMemory { bytes },
            index: None,
        };
        v.try_reserve_exact(len - v.len()).map_err(|_| oom)?;
        v.resize(len, R::default());
    }
    Ok(())
}

macro_rules! buffer_fn {
    ($name:ident, $buf:ident, $R:ty) => {
        /// Makes batch buffer `slot` (0–3) of this precision hold at least `len` numbers and
        /// returns its byte address (valid until the next call that grows wasm memory), or 0
        /// if refused.
        #[wasm_bindgen]
        pub fn $name(slot: u32, len: usize) -> usize {
            let r = $buf.with(|b| -> Result<usize, Fail> {
                let mut b = b.try_borrow_mut().map_err(|_| busy())?;
                let v = b
                    .get_mut(slot as usize)
                    .filter(|_| slot <= 3)
                    .ok_or(Fail::new(Error::OutOfRange {
                        what: "buffer slot must be 0, 1, 2 or 3",
                    }))?;
                grow(v, len)?;
                Ok(v.as_ptr() as usize)
            });
            match r {
                Ok(p) => p,
                Err(f) => {
                    refuse(f);
                    0
                }
            }
        }
    };
}
buffer_fn!(buffer_f32, BUF32, f32);
buffer_fn!(buffer_f64, BUF64, f64);

macro_rules! buffer_io {
    ($write:ident, $read:ident, $buf:ident, $R:ty) => {
        /// Copies `values` into batch buffer `slot` (growing it), as JS does before a kernel
        /// call (for tests; JS writes memory directly). False if refused.
        pub fn $write(slot: u32, values: &[$R]) -> bool {
            $buf.with(|b| {
                let Ok(mut b) = b.try_borrow_mut() else {
                    return false;
                };
                let Some(v) = b.get_mut(slot as usize) else {
                    return false;
                };
                if grow(v, values.len()).is_err() {
                    return false;
                }
                for (d, x) in v.iter_mut().zip(values) {
                    *d = *x;
                }
                true
            })
        }

        /// The first `len` numbers of batch buffer `slot` (for tests; JS reads memory directly).
        #[must_use]
        pub fn $read(slot: u32, len: usize) -> Vec<$R> {
            $buf.with(|b| {
                b.try_borrow()
                    .ok()
                    .and_then(|b| {
                        b.get(slot as usize)
                            .map(|v| v.iter().take(len).copied().collect())
                    })
                    .unwrap_or_default()
            })
        }
    };
}
buffer_io!(write_buffer_f32, read_buffer_f32, BUF32, f32);
buffer_io!(write_buffer_f64, read_buffer_f64, BUF64, f64);

macro_rules! wasm_array {
    ($name:ident, $buf:ident, $R:ty) => {
        /// Numbers that live in wasm memory (the JS `WasmArray`), which the batch functions
        /// read and write in place: before a kernel call its `Vec` is swapped into a batch
        /// slot (no copy), and swapped back after it.
        #[wasm_bindgen]
        pub struct $name {
            data: Vec<$R>,
        }

        #[wasm_bindgen]
        impl $name {
            /// `len` zeros, or `None` if they cannot be allocated ([`error_kind`] says so).
            #[must_use]
            pub fn create(len: usize) -> Option<$name> {
                let mut data = Vec::new();
                match grow(&mut data, len) {
                    Ok(()) => Some($name { data }),
                    Err(f) => {
                        refuse(f);
                        None
                    }
                }
            }

            /// Byte address of the numbers (stable while they are not lent).
            #[must_use]
            pub fn ptr(&self) -> usize {
                self.data.as_ptr() as usize
            }

            /// How many numbers.
            #[must_use]
            pub fn len(&self) -> usize {
                self.data.len()
            }

            /// True if there are none.
            #[must_use]
            pub fn is_empty(&self) -> bool {
                self.data.is_empty()
            }

            /// Swaps the numbers with batch slot `slot` (0–3): once to lend them to a kernel
            /// call, once more to take them back. False if refused.
            pub fn swap(&mut self, slot: u32) -> bool {
                $buf.with(|b| match b.try_borrow_mut() {
                    Ok(mut b) => match b.get_mut(slot as usize).filter(|_| slot <= 3) {
                        Some(v) => {
                            core::mem::swap(v, &mut self.data);
                            true
                        }
                        None => false,
                    },
                    Err(_) => false,
                })
            }
        }
    };
}
wasm_array!(RawF32, BUF32, f32);
wasm_array!(RawF64, BUF64, f64);

/// The buffers of one precision, as the kernels see them: one block of elements of the
/// inputs (an input that holds one element for all is given whole) and of the output.
struct Slots<'a, R> {
    a: &'a [R],
    b: &'a [R],
    c: &'a [R],
    out: &'a mut [R],
    /// Temporaries for normalised inputs.
    ta: &'a mut Vec<R>,
    tb: &'a mut Vec<R>,
}

/// The first `n·k` numbers of `out`, grown to hold them if needed.
fn out_vec<R: Copy + Default>(out: &mut Vec<R>, n: usize, k: usize) -> Result<&mut [R], Fail> {
    let len = n
        .checked_mul(k)
        .ok_or(Fail::length(usize::MAX, out.len()))?;
    grow(out, len)?;
    out_mut(out, n, k)
}

/// The first `n·k` numbers of the output block, or a length error.
fn out_mut<R>(out: &mut [R], n: usize, k: usize) -> Result<&mut [R], Fail> {
    let found = out.len();
    let len = n.checked_mul(k).ok_or(Fail::length(usize::MAX, found))?;
    out.get_mut(..len).ok_or(Fail::length(len, found))
}

/// Elements per block of a batch call: the kernels run block by block, so that the checks and
/// the kernel of one block read numbers still in the cache (2048 elements of up to 16 `f64`
/// are 256 KB), instead of one pass over the whole batch each.
pub const BLOCK: usize = 2048;

/// The layout of a batch call's buffers: for input slots 0–2, numbers per element (0: the
/// slot is unused) and element count (`n`, or 1 for one element used for all); numbers per
/// output element.
#[derive(Clone, Copy)]
struct Shape {
    ins: [(usize, usize); 3],
    out: usize,
}

/// A kernel on one block: the buffers, the block's element count, the inputs' counts.
type BlockKernel<'k, R> = dyn FnMut(Slots<'_, R>, usize, [usize; 3]) -> Result<(), Fail> + 'k;

/// Runs `k32` on the `f32` buffers or `k64` on the `f64` ones, block by block: each call gets
/// a block of at most [`BLOCK`] of the `n` elements (its size, and the element counts of the
/// inputs for the block: 1 stays 1) and a refusal names its element in the whole batch.
/// Returns the status.
fn run(
    double: bool,
    n: usize,
    shape: Shape,
    k32: impl FnMut(Slots<'_, f32>, usize, [usize; 3]) -> Result<(), Fail>,
    k64: impl FnMut(Slots<'_, f64>, usize, [usize; 3]) -> Result<(), Fail>,
) -> u32 {
    // One block loop per precision (not per kernel): the kernel is called through `dyn`.
    #[inline(never)]
    fn with<R: Copy + Default>(
        buf: &'static std::thread::LocalKey<RefCell<[Vec<R>; SLOTS]>>,
        n: usize,
        shape: Shape,
        k: &mut BlockKernel<'_, R>,
    ) -> Result<(), Fail> {
        buf.with(|b| {
            let mut b = b.try_borrow_mut().map_err(|_| busy())?;
            let [a, bb, c, out, ta, tb] = &mut *b;
            let ins: [&[R]; 3] = [a, bb, c];
            // The counts and lengths for the whole batch, before any work.
            for (&(stride, count), v) in shape.ins.iter().zip(ins) {
                if stride == 0 {
                    continue;
                }
                if count != 1 && count != n {
                    return Err(Fail::length(
                        stride.saturating_mul(n),
                        stride.saturating_mul(count),
                    ));
                }
                take(v, count, stride)?;
            }
            let len = n
                .checked_mul(shape.out)
                .ok_or(Fail::length(usize::MAX, out.len()))?;
            grow(out, len)?;
            let mut i0 = 0;
            loop {
                let i1 = n.min(i0 + BLOCK);
                let bn = i1 - i0;
                let part = |k: usize| -> (&[R], usize) {
                    let (stride, count) = shape.ins[k];
                    let v: &[R] = ins[k];
                    match count {
                        _ if stride == 0 => (&[], 0),
                        _ if count == n => (v.get(i0 * stride..i1 * stride).unwrap_or(&[]), bn),
                        _ => (v, count),
                    }
                };
                let ((a, ca), (b, cb), (c, cc)) = (part(0), part(1), part(2));
                let out = out
                    .get_mut(i0 * shape.out..i1 * shape.out)
                    .unwrap_or(&mut []);
                let slots = Slots {
                    a,
                    b,
                    c,
                    out,
                    ta: &mut *ta,
                    tb: &mut *tb,
                };
                k(slots, bn, [ca, cb, cc]).map_err(|f| Fail {
                    index: f.index.map(|i| i + i0),
                    ..f
                })?;
                i0 = i1;
                if i0 >= n {
                    return Ok(());
                }
            }
        })
    }
    let (mut k32, mut k64) = (k32, k64);
    status(if double {
        with(&BUF64, n, shape, &mut k64)
    } else {
        with(&BUF32, n, shape, &mut k32)
    })
}

/// The batch kernels of one precision, over flat slices: rot-core's batch API (SIMD lanes,
/// `simd128` here) after the checks that make them safe to call, and rot-core's per-element
/// API where no batch kernel fits (checked matrices, slerp of many pairs at many `t`).
///
/// The checks give the same refusals as the object API: quaternions are normalised first as
/// `Rotation::from_quat` does (`batch::normalize`, bit for bit; a zero or non-finite one is
/// reported with rot-core's error for it), angles, vectors and `t` must be finite.
macro_rules! kernels {
    ($module:ident, $precision:ident) => {
        mod $module {
            use super::{convention, out_mut, take, Fail, Slots};
            use rot_core::$precision::{batch, Mat3, Quat, Real, Rotation};
            use rot_core::{batch::fused::$precision as fused, Error};

            /// The error for the first non-finite number of `v` (`stride` per element).
            fn finite(v: &[Real], stride: usize) -> Result<(), Fail> {
                // One branch-free pass (it vectorises); the search only on failure.
                let mut all = true;
                for x in v {
                    all &= x.is_finite();
                }
                if all {
                    return Ok(());
                }
                match v.iter().position(|x| !x.is_finite()) {
                    Some(i) => Err(Fail::at(Error::NonFinite, i / stride.max(1))),
                    None => Ok(()),
                }
            }

            /// `[w, x, y, z]` ↔ `[x, y, z, w]` for each quaternion of `q`, in place.
            fn swizzle(q: &mut [Real], to_scalar_last: bool) {
                for c in q.chunks_exact_mut(4) {
                    if to_scalar_last {
                        c.rotate_left(1);
                    } else {
                        c.rotate_right(1);
                    }
                }
            }

            /// The `count` quaternions of `q` (given in `[x, y, z, w]` or scalar-first order)
            /// normalised as `Rotation::from_quat` does, scalar last: `q` itself when every
            /// one is unit already, else a copy in `tmp`; or rot-core's refusal of the first
            /// zero or non-finite one.
            ///
            /// The skip follows rot-core's rule: it keeps a quaternion with `| |q|² − 1 | ≤ 4ε`
            /// bit for bit (`Rotation::from_quat`, `batch::normalize`), with `|q|²` summed in
            /// the same order (`fused::all_unit`, the same code), so exactly the quaternions that
            /// `from_quat` keeps skip.
            fn normalized<'t>(
                q: &'t [Real],
                count: usize,
                scalar_first: bool,
                tmp: &'t mut Vec<Real>,
            ) -> Result<&'t [Real], Fail> {
                let q = take(q, count, 4)?;
                // `q` holds exactly `count` quaternions, so the length cannot be refused.
                let unit = matches!(fused::all_unit(q, scalar_first), Ok(true));
                if unit && !scalar_first {
                    return Ok(q);
                }
                let t = super::out_vec(tmp, count, 4)?;
                let refused = if !scalar_first {
                    batch::normalize(q, &mut *t).map_err(Fail::new)?
                } else {
                    // Swizzled first, then normalised: `from_quat` sums |q|² of `[x, y, z, w]`
                    // (in `f64` the order of the sum decides at the 4ε boundary), through a
                    // stack buffer since the kernel's input and output cannot be one slice.
                    for (d, x) in t.iter_mut().zip(q) {
                        *d = *x;
                    }
                    swizzle(t, true);
                    let mut refused = 0;
                    if !unit {
                        const CHUNK: usize = 1024;
                        for c in t.chunks_mut(CHUNK) {
                            let mut buf = [0.0; CHUNK];
                            for (b, x) in buf.iter_mut().zip(c.iter()) {
                                *b = *x;
                            }
                            let src = buf.get(..c.len()).unwrap_or(&[]);
                            refused += batch::normalize(src, c).map_err(Fail::new)?;
                        }
                    }
                    refused
                };
                if refused > 0 {
                    // Zero and non-finite quaternions are so in any component order.
                    for (i, c) in q.chunks_exact(4).enumerate() {
                        if let &[x, y, z, w] = c {
                            Rotation::from_xyzw(x, y, z, w).map_err(|e| Fail::at(e, i))?;
                        }
                    }
                }
                Ok(t)
            }

            /// The one quaternion of a normalised single-element buffer.
            fn first(q: &[Real]) -> Quat {
                match *q {
                    [x, y, z, w, ..] => Quat::from_xyzw(x, y, z, w),
                    _ => Quat::IDENTITY,
                }
            }

            /// `q` (1 or `n` quaternions) after the count check: one quaternion broadcasts.
            fn count(n: usize, c: usize) -> Result<usize, Fail> {
                if c == 1 || c == n {
                    Ok(c)
                } else {
                    Err(Fail::length(4 * n, 4 * c))
                }
            }

            pub fn quats_from_euler(
                s: Slots<'_, Real>,
                n: usize,
                conv: u32,
                degrees: bool,
                scalar_first: bool,
            ) -> Result<(), Fail> {
                let conv = convention(conv)?;
                let angles = take(s.a, n, 3)?;
                let out = out_mut(s.out, n, 4)?;
                // The finiteness check in the kernel's pass; the search for the culprit only
                // if one is not.
                if !fused::euler_to_quat(conv, angles, &mut *out, degrees).map_err(Fail::new)? {
                    finite(angles, 3)?;
                }
                if scalar_first {
                    swizzle(out, false);
                }
                Ok(())
            }

            pub fn quats_to_euler(
                s: Slots<'_, Real>,
                n: usize,
                conv: u32,
                degrees: bool,
                scalar_first: bool,
            ) -> Result<(), Fail> {
                let conv = convention(conv)?;
                if !scalar_first {
                    // The unit check in the kernel's pass; the checked path only if one fails.
                    let q = take(s.a, n, 4)?;
                    let out = out_mut(s.out, n, 3)?;
                    if fused::quat_to_euler(conv, q, out, degrees).map_err(Fail::new)? {
                        return Ok(());
                    }
                }
                let q = normalized(s.a, n, scalar_first, s.ta)?;
                let out = out_mut(s.out, n, 3)?;
                // The same kernel on the normalised quaternions: its angles are exactly
                // `batch::quat_to_euler(_degrees)`'s, its check no longer needed (one kernel in
                // the module instead of two).
                fused::quat_to_euler(conv, q, out, degrees).map_err(Fail::new)?;
                Ok(())
            }

            pub fn quats_to_matrices(
                s: Slots<'_, Real>,
                n: usize,
                column_major: bool,
                scalar_first: bool,
            ) -> Result<(), Fail> {
                if !scalar_first {
                    // The unit check in the kernel's pass; the checked path only if one fails.
                    let q = take(s.a, n, 4)?;
                    let out = out_mut(s.out, n, 9)?;
                    if fused::quat_to_mat3(q, out, column_major).map_err(Fail::new)? {
                        return Ok(());
                    }
                }
                let q = normalized(s.a, n, scalar_first, s.ta)?;
                let out = out_mut(s.out, n, 9)?;
                // The same kernel on the normalised quaternions: its result is exactly
                // `batch::quat_to_mat3(_colmajor)`'s, its check no longer needed (one kernel in
                // the module instead of two).
                fused::quat_to_mat3(q, out, column_major).map_err(Fail::new)?;
                Ok(())
            }

            /// Checked per element (`Rotation::from_matrix`: orthonormality and determinant).
            pub fn matrices_to_quats(
                s: Slots<'_, Real>,
                n: usize,
                column_major: bool,
                scalar_first: bool,
            ) -> Result<(), Fail> {
                let m = take(s.a, n, 9)?;
                let out = out_mut(s.out, n, 4)?;
                for (i, (m, o)) in m.chunks_exact(9).zip(out.chunks_exact_mut(4)).enumerate() {
                    let Ok(cols) = <[Real; 9]>::try_from(m) else {
                        continue;
                    };
                    let m = Mat3::from_cols_array(&cols);
                    let m = if column_major { m } else { m.transpose() };
                    let r = Rotation::from_matrix(m).map_err(|e| Fail::at(e, i))?;
                    let q = if scalar_first {
                        r.to_wxyz()
                    } else {
                        r.to_xyzw()
                    };
                    for (d, v) in o.iter_mut().zip(q) {
                        *d = v;
                    }
                }
                Ok(())
            }

            pub fn mul_quats(
                s: Slots<'_, Real>,
                n: usize,
                na: usize,
                nb: usize,
                scalar_first: bool,
            ) -> Result<(), Fail> {
                if !scalar_first && na == n && nb == n {
                    // The unit checks in the kernel's pass; the checked path only if one fails.
                    let (a, b) = (take(s.a, n, 4)?, take(s.b, n, 4)?);
                    let out = out_mut(s.out, n, 4)?;
                    if fused::quat_mul(a, b, out).map_err(Fail::new)? {
                        return Ok(());
                    }
                }
                let a = normalized(s.a, count(n, na)?, scalar_first, s.ta)?;
                let b = normalized(s.b, count(n, nb)?, scalar_first, s.tb)?;
                let out = out_mut(s.out, n, 4)?;
                if na == n && nb == n {
                    // Exactly `batch::quat_mul` (see `quats_to_matrices`).
                    fused::quat_mul(a, b, &mut *out).map(|_| ())
                } else if na == 1 {
                    batch::quat_mul_one_many(first(a), b, &mut *out)
                } else {
                    batch::quat_mul_many_one(a, first(b), &mut *out)
                }
                .map_err(Fail::new)?;
                if scalar_first {
                    swizzle(out, false);
                }
                Ok(())
            }

            pub fn rotate_vectors(
                s: Slots<'_, Real>,
                n: usize,
                nq: usize,
                scalar_first: bool,
            ) -> Result<(), Fail> {
                let q = normalized(s.a, count(n, nq)?, scalar_first, s.ta)?;
                let v = take(s.b, n, 3)?;
                finite(v, 3)?;
                let out = out_mut(s.out, n, 3)?;
                if nq == n {
                    batch::rotate(q, v, out)
                } else {
                    batch::rotate_one(Rotation::from_quat_unchecked(first(q)), v, out)
                }
                .map_err(Fail::new)
            }

            #[allow(clippy::too_many_arguments)]
            pub fn slerp_quats(
                s: Slots<'_, Real>,
                n: usize,
                na: usize,
                nb: usize,
                nt: usize,
                t: f64,
                scalar_first: bool,
            ) -> Result<(), Fail> {
                // The f32 kernel takes `t` rounded to f32 (identity for f64).
                #[allow(clippy::unnecessary_cast)]
                let t = t as Real;
                if !scalar_first && nt == 0 && na == n && nb == n && t.is_finite() {
                    // The unit checks in the kernel's pass; the checked path only if one fails.
                    let (a, b) = (take(s.a, n, 4)?, take(s.b, n, 4)?);
                    let out = out_mut(s.out, n, 4)?;
                    if fused::slerp(a, b, t, out).map_err(Fail::new)? {
                        return Ok(());
                    }
                }
                let a = normalized(s.a, count(n, na)?, scalar_first, s.ta)?;
                let b = normalized(s.b, count(n, nb)?, scalar_first, s.tb)?;
                let out = out_mut(s.out, n, 4)?;
                let rot = |q: &[Real], i: usize| match q.get(4 * i..4 * i + 4) {
                    Some(&[x, y, z, w]) => {
                        Rotation::from_quat_unchecked(Quat::from_xyzw(x, y, z, w))
                    }
                    _ => Rotation::IDENTITY,
                };
                if nt == 0 {
                    if !t.is_finite() {
                        return Err(Fail::at(Error::NonFinite, 0));
                    }
                    // One `t`: the batch kernel on pairs (a single quaternion is repeated).
                    let a = if na == n { &*a } else { &*repeat(a, n)? };
                    let b = if nb == n { &*b } else { &*repeat(b, n)? };
                    batch::slerp(a, b, t, &mut *out).map_err(Fail::new)?;
                } else {
                    let ts = match nt {
                        _ if nt == n => take(s.c, n, 1)?,
                        _ => return Err(Fail::length(n, nt)),
                    };
                    finite(ts, 1)?;
                    if na == 1 && nb == 1 {
                        batch::slerp_many_t(rot(a, 0), rot(b, 0), ts, &mut *out)
                            .map_err(Fail::new)?;
                    } else {
                        // Many pairs at many `t`: no batch kernel; rot-core per element.
                        for (i, (o, t)) in out.chunks_exact_mut(4).zip(ts).enumerate() {
                            let (ia, ib) =
                                (if na == 1 { 0 } else { i }, if nb == 1 { 0 } else { i });
                            let r = rot(a, ia).slerp(rot(b, ib), *t);
                            for (d, v) in o.iter_mut().zip(r.to_xyzw()) {
                                *d = v;
                            }
                        }
                    }
                }
                if scalar_first {
                    swizzle(out, false);
                }
                Ok(())
            }

            /// `n` copies of the single quaternion `q` (a fresh buffer; only for broadcasting
            /// into the pairwise slerp kernel).
            fn repeat(q: &[Real], n: usize) -> Result<Vec<Real>, Fail> {
                let mut v = Vec::new();
                super::grow(&mut v, n.saturating_mul(4))?;
                let one = q.get(..4).unwrap_or(&[0.0, 0.0, 0.0, 1.0]);
                for c in v.chunks_exact_mut(4) {
                    for (d, x) in c.iter_mut().zip(one) {
                        *d = *x;
                    }
                }
                Ok(v)
            }
        }
    };
}
kernels!(k32, f32);
kernels!(k64, f64);

/// Exports a batch kernel of both precisions: `double` picks the `f64` buffers and kernel, else
/// the `f32` ones; `n` is the element count, `$shape` the layout of the buffers ([`Shape`]);
/// the kernel gets each block's size and the block's element counts of the inputs (`$counts`);
/// the status is `0` or `1` (see [`error_message`]).
macro_rules! batch_export {
    ($(#[doc = $doc:literal])* $name:ident($n:ident $(, $arg:ident: $ty:ty)*)
     $shape:expr, |$counts:pat_param| ($($karg:expr),*)) => {
        $(#[doc = $doc])*
        #[wasm_bindgen]
        #[allow(clippy::too_many_arguments)]
        pub fn $name(double: bool, $n: usize, $($arg: $ty),*) -> u32 {
            run(
                double,
                $n,
                $shape,
                |s, bn, $counts| k32::$name(s, bn, $($karg),*),
                |s, bn, $counts| k64::$name(s, bn, $($karg),*),
            )
        }
    };
}

/// No input in this slot.
const NONE: (usize, usize) = (0, 0);

batch_export!(
    /// Euler angles (slot 0, `3n`) in the convention of index `conv` → quaternions (slot 3, `4n`).
    quats_from_euler(n, conv: u32, degrees: bool, scalar_first: bool)
    Shape { ins: [(3, n), NONE, NONE], out: 4 },
    |_| (conv, degrees, scalar_first)
);
batch_export!(
    /// Quaternions (slot 0, `4n`) → canonical Euler angles (slot 3, `3n`).
    quats_to_euler(n, conv: u32, degrees: bool, scalar_first: bool)
    Shape { ins: [(4, n), NONE, NONE], out: 3 },
    |_| (conv, degrees, scalar_first)
);
batch_export!(
    /// Quaternions (slot 0, `4n`) → 3x3 matrices (slot 3, `9n`, row-major or column-major).
    quats_to_matrices(n, column_major: bool, scalar_first: bool)
    Shape { ins: [(4, n), NONE, NONE], out: 9 },
    |_| (column_major, scalar_first)
);
batch_export!(
    /// 3x3 matrices (slot 0, `9n`), checked by `from_matrix` → quaternions (slot 3, `4n`).
    matrices_to_quats(n, column_major: bool, scalar_first: bool)
    Shape { ins: [(9, n), NONE, NONE], out: 4 },
    |_| (column_major, scalar_first)
);
batch_export!(
    /// `a[i] * b[i]` for quaternions in slots 0 and 1 (`na`, `nb` each 1 or `n`) → slot 3.
    mul_quats(n, na: usize, nb: usize, scalar_first: bool)
    Shape { ins: [(4, na), (4, nb), NONE], out: 4 },
    |[ca, cb, _]| (ca, cb, scalar_first)
);
batch_export!(
    /// `q[i] v[i]` for quaternions in slot 0 (`nq` = 1 or `n`) and vectors in slot 1 → slot 3.
    rotate_vectors(n, nq: usize, scalar_first: bool)
    Shape { ins: [(4, nq), (3, n), NONE], out: 3 },
    |[cq, _, _]| (cq, scalar_first)
);
batch_export!(
    /// Short-way slerp of slots 0 and 1 (`na`, `nb` each 1 or `n`) at `t` (one number, `nt = 0`)
    /// or at the `n` numbers of slot 2 → slot 3.
    slerp_quats(n, na: usize, nb: usize, nt: usize, t: f64, scalar_first: bool)
    Shape { ins: [(4, na), (4, nb), (usize::from(nt != 0), nt)], out: 4 },
    |[ca, cb, ct]| (ca, cb, ct, t, scalar_first)
);
