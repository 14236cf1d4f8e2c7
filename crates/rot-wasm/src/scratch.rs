//! The scratch area: the object API's results (and its inputs of more than a few numbers, such
//! as a 3x3 matrix) travel through [`SCRATCH_OUT`] + [`SCRATCH_IN`] `f64` numbers in wasm
//! memory, which JS reads and writes through one `Float64Array` view. A `Rotation` travels as
//! its four quaternion numbers, unit by construction ([`js_rotation`]).

use core::cell::Cell;

use rot_core::f64::{Quat as DQuat, Rotation as R64};
use rot_core::Error;
use wasm_bindgen::prelude::*;

use crate::error::{refuse, Fail};

/// Numbers of output at the start of the scratch area (the largest result is a 4x4 matrix).
pub const SCRATCH_OUT: usize = 20;
/// Numbers of input after the output part (the largest input is a squad: four quaternions).
pub const SCRATCH_IN: usize = 20;
const SCRATCH_LEN: usize = SCRATCH_OUT + SCRATCH_IN;

thread_local! {
    /// The scratch area: [`SCRATCH_OUT`] numbers of output, then [`SCRATCH_IN`] of input.
    static SCRATCH: [Cell<f64>; SCRATCH_LEN] = const { [const { Cell::new(0.0) }; SCRATCH_LEN] };
}

/// Writes `values` to the output part of the scratch area.
pub(crate) fn put(values: &[f64]) {
    SCRATCH.with(|s| {
        for (cell, v) in s.iter().zip(values) {
            cell.set(*v);
        }
    });
}

/// Writes the quaternion of `r` as `[x, y, z, w]`.
pub(crate) fn put_rot(r: R64) {
    put(&r.to_xyzw());
}

/// Writes the quaternion of a checked result, or records the error.
pub(crate) fn put_result(r: Result<R64, Error>) -> u32 {
    match r {
        Ok(r) => {
            put_rot(r);
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}

/// The first `N` numbers of the input part of the scratch area.
pub(crate) fn input<const N: usize>() -> [f64; N] {
    SCRATCH.with(|s| core::array::from_fn(|i| s.get(SCRATCH_OUT + i).map_or(0.0, Cell::get)))
}

/// The rotation of a quaternion that came from a JS `Rotation` (unit by construction).
pub(crate) fn js_rotation(x: f64, y: f64, z: f64, w: f64) -> R64 {
    R64::from_quat_unchecked(DQuat::from_xyzw(x, y, z, w))
}

/// The rotation of the four numbers of `v` starting at `at` (a JS `Rotation`'s quaternion), or
/// the identity if `v` is too short.
pub(crate) fn js_rotation_at(v: &[f64], at: usize) -> R64 {
    match v.get(at..at + 4) {
        Some(&[x, y, z, w]) => js_rotation(x, y, z, w),
        _ => R64::IDENTITY,
    }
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
