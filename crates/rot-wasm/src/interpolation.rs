//! Interpolation between rotations (`f64`): slerp, nlerp, rotate-towards, Shoemake's squad and
//! its helper, and the chordal mean. The results go to the scratch output.

use rot_core::f64::Rotation as R64;
use rot_core::Error;
use wasm_bindgen::prelude::*;

use crate::buffers::{busy, take, BUF64};
use crate::error::{refuse, Fail};
use crate::scratch::{input, js_rotation, js_rotation_at, put_rot};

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
    let (a, b) = (js_rotation(ax, ay, az, aw), js_rotation(bx, by, bz, bw));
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

/// Shoemake's squad of the scratch input `[a, helper_a, helper_b, b]` (16 numbers) at `t`.
#[wasm_bindgen]
pub fn squad(t: f64) -> u32 {
    if !t.is_finite() {
        return refuse(Fail::new(Error::NonFinite));
    }
    let v = input::<16>();
    put_rot(js_rotation_at(&v, 0).squad(
        js_rotation_at(&v, 4),
        js_rotation_at(&v, 8),
        js_rotation_at(&v, 12),
        t,
    ));
    0
}

/// The squad helper of the scratch input `[prev, cur, next]` (12 numbers).
#[wasm_bindgen]
pub fn squad_intermediate() {
    let v = input::<12>();
    put_rot(R64::squad_intermediate(
        js_rotation_at(&v, 0),
        js_rotation_at(&v, 4),
        js_rotation_at(&v, 8),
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
        let rotations: Vec<R64> = q
            .chunks_exact(4)
            .map(|c| js_rotation_at(c, 0))
            .collect::<Vec<R64>>();
        // Unweighted as weights of 1 (the same numbers): one copy of the mean's code.
        let ones;
        let w = if weighted {
            take(w, n, 1)?
        } else {
            ones = vec![1.0; n];
            &ones
        };
        Ok(R64::weighted_mean(&rotations, w)?)
    });
    match r {
        Ok(r) => {
            put_rot(r);
            0
        }
        Err(f) => refuse(f),
    }
}
