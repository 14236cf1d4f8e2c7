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
//! * **Batch buffers.** Each precision has reusable buffers ("slots", [`buffer_f32`],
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
//!
//! ## Source layout
//!
//! | file | what |
//! |---|---|
//! | `error.rs` | refusals ([`Failure`]) and how JS reads the last one ([`error_kind`], …) |
//! | `scratch.rs` | the scratch area: the object API's numbers in and out |
//! | `buffers.rs` | the batch buffers (slots) of each precision, reserved and read by JS |
//! | `wasm_array.rs` | [`RawF32`], [`RawF64`]: numbers in wasm memory, lent to the kernels |
//! | `convention.rs` | Euler conventions by index ([`parse_convention`]) |
//! | `constructors.rs` | `from_quat`, `from_matrix`, `from_euler`, `from_davenport`, `from_mrp`, …, `random` |
//! | `views.rs` | `as_quat`, `as_matrix`, `as_euler`, `as_davenport`, `as_mrp`, … |
//! | `operations.rs` | `mul`, `inverse`, `apply`, `magnitude`, `angle_to`, `pow`, `swing_twist` |
//! | `frames.rs` | named frames by code ([`parse_axes`]) and [`reexpress`] |
//! | `interpolation.rs` | slerp, nlerp, rotate-towards, squad, the chordal mean |
//! | `rigid.rs` | rigid transforms (poses): matrices, components, poses, glTF, dual quaternions, exponential coordinates, composition, ScLERP, means, frames; the kernel of `apply_transforms` |
//! | `spline.rs` | [`RawSpline`], the keys of a JS `SquadSpline` |
//! | `rotation_spline.rs` | [`RawRotationSpline`], the C2 spline of a JS `RotationSpline` |
//! | `gltf.rs` | glTF rotation samplers on the `f32` buffers ([`sample_gltf`], [`gltf_ints`]) |
//! | `time.rs` | angular velocity, the exact step, the quaternion derivative; the gyro integrators and Euler unwrapping of both precisions |
//! | `estimation.rs` | orientation from measurements: align vectors (Wahba), the attitude from gravity and a magnetic field, the Madgwick and Mahony filters (one sample or a recording; the state stays in JS) |
//! | `spherical.rs` | spherical coordinates |
//! | `batch/` | the batch exports: one table entry each (`mod.rs`), the run they share (`run.rs`), the input checks (`checks.rs`), both precisions from one source (`precision.rs`) |

#![deny(missing_docs)]
#![deny(unsafe_code)]

mod batch;
mod buffers;
mod constructors;
mod convention;
mod error;
mod estimation;
mod frames;
mod gltf;
mod interpolation;
mod operations;
mod rigid;
mod rotation_spline;
mod scratch;
mod spherical;
mod spline;
mod time;
mod views;
mod wasm_array;

use wasm_bindgen::prelude::*;

pub use batch::{
    apply_transforms, matrices_to_quats, mul_quats, quats_from_euler, quats_to_euler,
    quats_to_matrices, rotate_vectors, slerp_quats, BLOCK,
};
pub use buffers::{
    buffer_f32, buffer_f64, read_buffer_f32, read_buffer_f64, write_buffer_f32, write_buffer_f64,
};
pub use constructors::{
    from_axis_angle, from_basis, from_davenport, from_euler, from_matrix, from_mrp, from_quat,
    from_rotvec, random,
};
pub use convention::parse_convention;
pub use error::{
    error_detail, error_index, error_kind, error_message, error_number, kind_of, Failure,
};
pub use estimation::{
    align_vectors, filter_check, filter_run, filter_update, from_gravity_and_field,
};
pub use frames::{parse_axes, reexpress};
pub use gltf::{gltf_ints, sample_gltf};
pub use interpolation::{interpolate, mean, squad, squad_intermediate};
pub use operations::{angle_to, apply, inverse, magnitude, mul, pow, swing_twist};
pub use rigid::{
    rigid_apply, rigid_approx_eq, rigid_as_dual_quat, rigid_as_exp_coords, rigid_as_matrix,
    rigid_from_components, rigid_from_dual_quat, rigid_from_exp_coords, rigid_from_gltf,
    rigid_from_matrix, rigid_from_pose, rigid_interpolate, rigid_inverse, rigid_mean, rigid_mul,
    rigid_pow, rigid_reexpress,
};
pub use rotation_spline::RawRotationSpline;
pub use scratch::{
    scratch, scratch_in_ptr, scratch_ptr, set_scratch_input, SCRATCH_IN, SCRATCH_OUT,
};
pub use spherical::{spherical_from_cartesian, spherical_to_cartesian};
pub use spline::RawSpline;
pub use time::{
    angular_velocity, angular_velocity_from_derivative, derivative, integrate,
    integrate_deltas_f32, integrate_deltas_f64, integrate_rates_f32, integrate_rates_f64,
    unwrap_euler_f32, unwrap_euler_f64,
};
pub use views::{
    as_axis_angle, as_davenport, as_euler, as_matrix, as_matrix4, as_mrp, as_quat, as_rotvec,
};
pub use wasm_array::{RawF32, RawF64};

/// The module's `WebAssembly.Memory` (JS reads the scratch area and the buffers through it).
#[wasm_bindgen]
pub fn module_memory() -> JsValue {
    wasm_bindgen::memory()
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

/// The module's allocator: talc on its own growable wasm heaps (`WasmGrowAndClaim`), in place of
/// the standard library's dlmalloc. A boundary-tagged, binned free-list allocator: freed blocks
/// are merged and reused, so memory stays bounded across calls. Single-threaded wasm only (the
/// package's module has no threads), which `new_wasm` checks when the program is compiled.
#[cfg(all(target_arch = "wasm32", not(target_feature = "atomics")))]
#[global_allocator]
static ALLOCATOR: talc::cell::TalcSyncCell<talc::wasm::WasmGrowAndClaim, talc::wasm::WasmBinning> =
    talc::cell::TalcSyncCell::new_wasm(talc::wasm::WasmGrowAndClaim);
