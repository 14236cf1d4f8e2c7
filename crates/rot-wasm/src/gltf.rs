//! glTF 2.0 rotation samplers (rot-core's [`GltfSampler`], `f32` as glTF stores its data): the
//! key times and `f32` outputs travel in the `f32` batch buffers, normalized integer outputs in
//! buffers of their own ([`gltf_ints`]).

use core::cell::RefCell;

use rot_core::{Error, GltfInterpolation, GltfOutput, GltfSampler};
use wasm_bindgen::prelude::*;

use crate::buffers::{busy, grow, out_vec, take, BUF32};
use crate::error::{refuse, status, Fail};

thread_local! {
    /// Normalized signed short outputs (`Int16Array`).
    static SHORTS: RefCell<Vec<i16>> = const { RefCell::new(Vec::new()) };
    /// Normalized signed byte outputs (`Int8Array`).
    static BYTES: RefCell<Vec<i8>> = const { RefCell::new(Vec::new()) };
}

/// Makes the integer output buffer of `kind` (1 signed bytes, 2 signed shorts) hold at least
/// `len` numbers and returns its byte address (valid until wasm memory grows), or 0 if refused.
#[wasm_bindgen]
pub fn gltf_ints(kind: u32, len: usize) -> usize {
    fn reserve<T: Copy + Default>(v: &RefCell<Vec<T>>, len: usize) -> Result<usize, Fail> {
        let mut v = v.try_borrow_mut().map_err(|_| busy())?;
        grow(&mut v, len)?;
        Ok(v.as_ptr() as usize)
    }
    let r = match kind {
        1 => BYTES.with(|b| reserve(b, len)),
        2 => SHORTS.with(|s| reserve(s, len)),
        _ => Err(Fail::new(Error::OutOfRange {
            what: "glTF integer output kind must be 1 (byte) or 2 (short)",
        })),
    };
    match r {
        Ok(p) => p,
        Err(f) => {
            refuse(f);
            0
        }
    }
}

/// Samples a glTF rotation sampler at `m` times: `interpolation` 0 `STEP`, 1 `LINEAR`, 2
/// `CUBICSPLINE`; `n` key times in slot 0 of the `f32` buffers; `len` output numbers of
/// `kind` 0 float (slot 1), 1 normalized signed byte or 2 normalized signed short
/// ([`gltf_ints`]); the times to sample in slot 2, quaternions `[x, y, z, w]` (4 per time) to
/// slot 3. Refusals are rot-core's ([`GltfSampler::new`], [`GltfSampler::sample`]); a NaN
/// time is refused (its index recorded).
#[wasm_bindgen]
pub fn sample_gltf(interpolation: u32, n: usize, kind: u32, len: usize, m: usize) -> u32 {
    let mode = match interpolation {
        0 => GltfInterpolation::Step,
        1 => GltfInterpolation::Linear,
        2 => GltfInterpolation::CubicSpline,
        _ => {
            return refuse(Fail::new(Error::OutOfRange {
                what: "glTF interpolation must be 0 (STEP), 1 (LINEAR) or 2 (CUBICSPLINE)",
            }))
        }
    };
    status(BUF32.with(|b| {
        let mut b = b.try_borrow_mut().map_err(|_| busy())?;
        let [times, floats, ts, out, ..] = &mut *b;
        let times = take(times, n, 1)?;
        let ts = take(ts, m, 1)?;
        let out = out_vec(out, m, 4)?;
        let run = |output: GltfOutput<'_>, out: &mut [f32]| -> Result<(), Fail> {
            let sampler = GltfSampler::new(mode, times, output)?;
            for (i, (t, o)) in ts.iter().zip(out.chunks_exact_mut(4)).enumerate() {
                if t.is_nan() {
                    return Err(Fail::at(Error::NonFinite, i));
                }
                let r = sampler.sample(*t).map_err(|e| Fail::at(e, i))?;
                o.copy_from_slice(&r.to_xyzw());
            }
            Ok(())
        };
        match kind {
            0 => run(GltfOutput::Float(take(floats, len, 1)?), out),
            1 => BYTES.with(|v| {
                let v = v.try_borrow().map_err(|_| busy())?;
                run(GltfOutput::Byte(take(&v, len, 1)?), out)
            }),
            2 => SHORTS.with(|v| {
                let v = v.try_borrow().map_err(|_| busy())?;
                run(GltfOutput::Short(take(&v, len, 1)?), out)
            }),
            _ => Err(Fail::new(Error::OutOfRange {
                what: "glTF output kind must be 0 (float), 1 (byte) or 2 (short)",
            })),
        }
    }))
}
