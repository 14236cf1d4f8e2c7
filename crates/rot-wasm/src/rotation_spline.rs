//! scipy's C2 rotation spline (`f64`): rot-core's [`OwnedRotationSpline`] on the wasm side, held
//! by the JS `RotationSpline`.

use rot_core::f64::{EndRates, OwnedRotationSpline, Rotation as R64, Vec3 as DVec3};
use rot_core::Error;
use wasm_bindgen::prelude::*;

use crate::buffers::{busy, out_vec, take, BUF64};
use crate::error::{refuse, status, Fail};
use crate::scratch::{input, js_rotation_at, put};

/// The refusal of a time at which the extrapolation overflows.
const TOO_FAR: Error = Error::OutOfRange {
    what: "t is so far outside the key times that the extrapolated spline overflows",
};

/// rot-core's C2 [`OwnedRotationSpline`] (scipy's `RotationSpline`, its equations solved to
/// convergence), owned on the wasm side; the JS `RotationSpline` holds one (freed by
/// wasm-bindgen's `FinalizationRegistry` when the JS object is collected).
#[wasm_bindgen]
pub struct RawRotationSpline {
    spline: OwnedRotationSpline,
}

#[wasm_bindgen]
impl RawRotationSpline {
    /// A spline through `n` keys: times from slot 0 and quaternions (`4n`, from JS `Rotation`s)
    /// from slot 1 of the `f64` buffers; scipy's mean end rates, or if `clamped` the body rates
    /// at the first and last key from the scratch input (6 numbers). `None` if refused (by
    /// [`OwnedRotationSpline::with_ends`]: too few keys, times, non-convergence).
    #[must_use]
    pub fn create(n: usize, clamped: bool) -> Option<RawRotationSpline> {
        let ends = if clamped {
            let [a, b, c, d, e, f] = input::<6>();
            EndRates::Clamped {
                first: DVec3::new(a, b, c),
                last: DVec3::new(d, e, f),
            }
        } else {
            EndRates::Mean
        };
        let made = BUF64.with(|b| -> Result<RawRotationSpline, Fail> {
            let b = b.try_borrow().map_err(|_| busy())?;
            let [t, q, ..] = &*b;
            let times = take(t, n, 1)?;
            let keys: Vec<R64> = take(q, n, 4)?
                .chunks_exact(4)
                .map(|c| js_rotation_at(c, 0))
                .collect();
            let spline = OwnedRotationSpline::with_ends(times, &keys, ends)?;
            Ok(RawRotationSpline { spline })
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
        self.spline.as_spline().keys().len()
    }

    /// True if there are no keys (never: [`RawRotationSpline::create`] refuses that).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The relative residual the rates were solved to.
    #[must_use]
    pub fn residual(&self) -> f64 {
        self.spline.as_spline().residual()
    }

    /// The Newton iterations the rates took.
    #[must_use]
    pub fn iterations(&self) -> u32 {
        self.spline.as_spline().iterations()
    }

    /// The spline at finite `t`: the quaternion `[x, y, z, w]`, the body angular rate and the
    /// body angular acceleration (10 numbers) to the scratch output. Refuses a `t` so far
    /// outside the key times that the extrapolating end cubic overflows.
    pub fn state(&self, t: f64) -> u32 {
        if !t.is_finite() {
            return refuse(Fail::new(Error::NonFinite));
        }
        let s = self.spline.state(t);
        let [x, y, z, w] = s.rotation.to_xyzw();
        let (r, a) = (s.rate, s.acceleration);
        let v = [x, y, z, w, r.x, r.y, r.z, a.x, a.y, a.z];
        if v.iter().any(|v| !v.is_finite()) {
            return refuse(Fail::new(TOO_FAR));
        }
        put(&v);
        0
    }

    /// The spline at the `n` times of slot 0 of the `f64` buffers, to slot 3: `what` 0 the
    /// quaternions (4 numbers per time), 1 the body angular rates (3), 2 the body angular
    /// accelerations (3). Refuses a non-finite time, or one so far outside the key times that
    /// the extrapolation overflows (its index recorded).
    pub fn sample(&self, n: usize, what: u32) -> u32 {
        status(BUF64.with(|b| {
            let mut b = b.try_borrow_mut().map_err(|_| busy())?;
            let [t, _, _, out, ..] = &mut *b;
            let k = match what {
                0 => 4,
                1 | 2 => 3,
                _ => {
                    return Err(Fail::new(Error::OutOfRange {
                        what: "spline output must be 0, 1 or 2",
                    }))
                }
            };
            let t = take(t, n, 1)?;
            if let Some(i) = t.iter().position(|t| !t.is_finite()) {
                return Err(Fail::at(Error::NonFinite, i));
            }
            let out = out_vec(out, n, k)?;
            let s = self.spline.as_spline();
            for (i, (t, o)) in t.iter().zip(out.chunks_exact_mut(k)).enumerate() {
                match what {
                    0 => o.copy_from_slice(&s.at(*t).to_xyzw()),
                    1 => o.copy_from_slice(&s.angular_rate(*t).to_array()),
                    _ => o.copy_from_slice(&s.angular_acceleration(*t).to_array()),
                }
                if o.iter().any(|v| !v.is_finite()) {
                    return Err(Fail::at(TOO_FAR, i));
                }
            }
            Ok(())
        }))
    }
}
