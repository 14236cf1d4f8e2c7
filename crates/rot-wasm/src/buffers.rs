//! The batch buffers: each precision has [`SLOTS`] reusable `Vec`s ("slots") in wasm memory.
//! JS copies a batch call's inputs into slots 0–2 ([`buffer_f32`], [`buffer_f64`] reserve them
//! and give their addresses), the kernels write slot 3, and JS copies the result out; the
//! slots after that are the kernels' temporaries. A JS `WasmArray` swaps its own `Vec` into a
//! slot instead of being copied ([`crate::RawF32`], [`crate::RawF64`]).
//!
//! Every length is checked against the buffer it concerns ([`take`], [`out_mut`]), and
//! buffers grow with `try_reserve`, so wrong counts and exhausted memory are refusals, never an
//! out-of-bounds access or an abort.

use core::cell::RefCell;

use rot_core::Error;
use wasm_bindgen::prelude::*;

use crate::error::{refuse, Fail};

/// Batch buffers per precision: slots 0–2 (inputs) and 3 (output) are JS's, 4–6 the kernels'
/// temporaries (the normalised quaternions of inputs 0–2).
pub(crate) const SLOTS: usize = 7;

/// The batch buffers of one precision.
pub(crate) type Buffers<R> = RefCell<[Vec<R>; SLOTS]>;

thread_local! {
    /// The `f32` batch buffers (`Float32Array` calls).
    pub(crate) static BUF32: Buffers<f32> = const { RefCell::new([const { Vec::new() }; SLOTS]) };
    /// The `f64` batch buffers (`Float64Array` calls, the object API's lists).
    pub(crate) static BUF64: Buffers<f64> = const { RefCell::new([const { Vec::new() }; SLOTS]) };
}

/// The refusal of a call made while the buffers are borrowed (a re-entrant call).
pub(crate) fn busy() -> Fail {
    Fail::new(Error::OutOfRange {
        what: "batch buffers are in use (re-entrant call)",
    })
}

/// The first `n·k` numbers of `s`, or a length error.
pub(crate) fn take<R>(s: &[R], n: usize, k: usize) -> Result<&[R], Fail> {
    match n.checked_mul(k) {
        Some(len) => s.get(..len).ok_or(Fail::length(len, s.len())),
        None => Err(Fail::length(usize::MAX, s.len())),
    }
}

/// The first `n·k` numbers of `out`, or a length error.
pub(crate) fn out_mut<R>(out: &mut [R], n: usize, k: usize) -> Result<&mut [R], Fail> {
    let found = out.len();
    let len = n.checked_mul(k).ok_or(Fail::length(usize::MAX, found))?;
    out.get_mut(..len).ok_or(Fail::length(len, found))
}

/// The first `n·k` numbers of `out`, grown to hold them if needed.
pub(crate) fn out_vec<R: Copy + Default>(
    out: &mut Vec<R>,
    n: usize,
    k: usize,
) -> Result<&mut [R], Fail> {
    let len = n
        .checked_mul(k)
        .ok_or(Fail::length(usize::MAX, out.len()))?;
    grow(out, len)?;
    out_mut(out, n, k)
}

/// Makes `v` hold at least `len` numbers (never shrinks; contents unspecified).
pub(crate) fn grow<R: Copy + Default>(v: &mut Vec<R>, len: usize) -> Result<(), Fail> {
    if v.len() < len {
        let bytes = len.saturating_mul(core::mem::size_of::<R>());
        v.try_reserve_exact(len - v.len())
            .map_err(|_| Fail::out_of_memory(bytes))?;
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
