//! Keyframe splines (`f64`): the keys live on the wasm side in a [`RawSpline`], which the JS
//! `SquadSpline` holds.

use rot_core::f64::{Rotation as R64, Spline};
use rot_core::Error;
use wasm_bindgen::prelude::*;

use crate::buffers::{busy, out_vec, take, BUF64};
use crate::error::{refuse, status, Fail};
use crate::scratch::{js_rotation_at, put_rot};

/// Keyframes for rot-core's [`Spline`] (squad through the keys, or scipy's piecewise slerp),
/// owned on the wasm side; the JS `SquadSpline` holds one (freed by wasm-bindgen's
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
                .map(|c| js_rotation_at(c, 0))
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
