//! Orientation from measurements (`f64`): the rotation that best aligns two sets of vectors
//! (Wahba's problem, batch buffers in, scratch out), the attitude from one accelerometer and one
//! magnetometer reading (scalars in, scratch out), and one update or a whole recording of the
//! Madgwick and Mahony filters.
//!
//! The filters keep no state here: a JS `Madgwick` or `Mahony` holds its attitude and bias, and
//! each call rebuilds rot-core's filter from them (`with_attitude`, `with_bias`), advances it,
//! and writes the new state to the scratch output. A refused call writes nothing, so the JS
//! object keeps its state.

use rot_core::f64::{Madgwick, Mahony, Rotation as R64, Vec3 as DVec3};
use rot_core::{AttitudeFilter, Error, FilterStep};
use wasm_bindgen::prelude::*;

use crate::buffers::{busy, out_vec, take, BUF64};
use crate::error::{refuse, status, Fail};
use crate::frames::axes;
use crate::scratch::{input, js_rotation, put, put_rot};

/// The vectors of `3·n` numbers.
#[inline(never)]
fn vectors(s: &[f64]) -> Vec<DVec3> {
    s.chunks_exact(3)
        .map(|c| DVec3::new(c[0], c[1], c[2]))
        .collect()
}

/// rot-core's `Rotation::align_vectors` on `n` target vectors `a` (slot 0 of the `f64` buffers,
/// 3 numbers each), `n` source vectors `b` (slot 1) and, if `weighted`, `n` weights (slot 2):
/// the rotation with `R bᵢ ≈ aᵢ`. To the scratch output: the quaternion `[x, y, z, w]`, the
/// root-sum-square distance, `1` and the 9 numbers of the sensitivity matrix (row-major), or
/// `0` where rot-core gives none.
#[wasm_bindgen]
pub fn align_vectors(n: usize, weighted: bool) -> u32 {
    status(BUF64.with(|bufs| {
        let bufs = bufs.try_borrow().map_err(|_| busy())?;
        let [a, b, w, ..] = &*bufs;
        let (a, b) = (vectors(take(a, n, 3)?), vectors(take(b, n, 3)?));
        let weights = if weighted { Some(take(w, n, 1)?) } else { None };
        let found = R64::align_vectors(&a, &b, weights)?;
        let [x, y, z, w] = found.rotation.to_xyzw();
        let (flag, s) = match found.sensitivity {
            Some(m) => (1.0, m.transpose().to_cols_array()),
            None => (0.0, [0.0; 9]),
        };
        put(&[
            x, y, z, w, found.rssd, flag, s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8],
        ]);
        Ok(())
    }))
}

/// rot-core's `Rotation::from_gravity_and_field`: the attitude (body → world) from the
/// accelerometer reading `a` (specific force, body axes) and the magnetometer reading `m` (body
/// axes), in the world axes of the frame code `world` (from `parse_axes`), with the magnetic
/// declination `declination` (east positive; degrees if `degrees`, else radians). The
/// quaternion to the scratch output.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn from_gravity_and_field(
    ax: f64,
    ay: f64,
    az: f64,
    mx: f64,
    my: f64,
    mz: f64,
    world: u32,
    declination: f64,
    degrees: bool,
) -> u32 {
    let found = axes(world).and_then(|world| {
        let d = if degrees {
            declination.to_radians()
        } else {
            declination
        };
        let (acc, mag) = (DVec3::new(ax, ay, az), DVec3::new(mx, my, mz));
        Ok(R64::from_gravity_and_field(acc, mag, world, d)?)
    });
    match found {
        Ok(r) => {
            put_rot(r);
            0
        }
        Err(f) => refuse(f),
    }
}

/// A filter of rot-core, as the exports use either: rot-core's [`AttitudeFilter`] (in `f64`),
/// and how the exports build one and read its state back.
trait Filter: AttitudeFilter<Real = f64, Vec3 = DVec3, Rotation = R64> {
    /// The filter with the gains `g1`, `g2` (Madgwick: the gain; Mahony: k_P, k_I), checked by
    /// rot-core.
    fn new(g1: f64, g2: f64) -> Result<Self, Error>;
    /// The filter with this attitude, (Mahony) bias and step.
    fn with_state(self, q: R64, bias: DVec3, step: FilterStep) -> Self;
    /// The bias estimate (zero for Madgwick).
    fn bias(&self) -> DVec3;
}

impl Filter for Madgwick {
    fn new(gain: f64, _: f64) -> Result<Self, Error> {
        Madgwick::new(gain)
    }
    fn with_state(self, q: R64, _: DVec3, step: FilterStep) -> Self {
        self.with_attitude(q).with_step(step)
    }
    fn bias(&self) -> DVec3 {
        DVec3::ZERO
    }
}

impl Filter for Mahony {
    fn new(k_p: f64, k_i: f64) -> Result<Self, Error> {
        Mahony::new(k_p, k_i)
    }
    fn with_state(self, q: R64, bias: DVec3, step: FilterStep) -> Self {
        self.with_attitude(q).with_bias(bias).with_step(step)
    }
    fn bias(&self) -> DVec3 {
        Mahony::bias(self)
    }
}

/// The filter step of its code: 0 `FirstOrder`, 1 `Exact`.
fn filter_step(code: u32) -> Result<FilterStep, Fail> {
    match code {
        0 => Ok(FilterStep::FirstOrder),
        1 => Ok(FilterStep::Exact),
        _ => Err(Fail::new(Error::OutOfRange {
            what: "filter step must be 0 (FirstOrder) or 1 (Exact)",
        })),
    }
}

/// The refusal of a filter kind other than 0 and 1.
fn unknown_kind() -> Fail {
    Fail::new(Error::OutOfRange {
        what: "filter kind must be 0 (Madgwick) or 1 (Mahony)",
    })
}

/// Checks the gains of a filter of `kind` (0 Madgwick: `g1` the gain; 1 Mahony: `g1` k_P, `g2`
/// k_I) and the step code as rot-core's constructors do; `0` if they are accepted.
#[wasm_bindgen]
pub fn filter_check(kind: u32, g1: f64, g2: f64, step: u32) -> u32 {
    let checked = filter_step(step).and_then(|_| match kind {
        0 => Madgwick::new(g1).map(|_| ()).map_err(Fail::new),
        1 => Mahony::new(g1, g2).map(|_| ()).map_err(Fail::new),
        _ => Err(unknown_kind()),
    });
    status(checked)
}

/// Runs the samples through the filter `F` (gains `g1`, `g2`, step code `step`) from the state
/// in the scratch input (`[x, y, z, w]` of the attitude, then the bias), the attitudes to `out`,
/// the final state to the scratch output (attitude, bias); nothing written if refused.
fn advance<F: Filter>(
    (g1, g2, step): (f64, f64, u32),
    gyr: &[DVec3],
    acc: &[DVec3],
    mag: Option<&[DVec3]>,
    dt: f64,
    out: &mut [R64],
) -> Result<(), Fail> {
    let [x, y, z, w, bx, by, bz] = input::<7>();
    let q = js_rotation(x, y, z, w);
    let mut f = F::new(g1, g2)?.with_state(q, DVec3::new(bx, by, bz), filter_step(step)?);
    f.run(gyr, acc, mag, dt, out)?;
    let (q, b) = (f.attitude(), Filter::bias(&f));
    let [x, y, z, w] = q.to_xyzw();
    put(&[x, y, z, w, b.x, b.y, b.z]);
    Ok(())
}

/// [`advance`] for the filter of `kind` (0 Madgwick, 1 Mahony). One sample is a recording of
/// one: both exports run the same code.
#[inline(never)]
fn advance_kind(
    kind: u32,
    gains: (f64, f64, u32),
    gyr: &[DVec3],
    acc: &[DVec3],
    mag: Option<&[DVec3]>,
    dt: f64,
    out: &mut [R64],
) -> Result<(), Fail> {
    match kind {
        0 => advance::<Madgwick>(gains, gyr, acc, mag, dt, out),
        1 => advance::<Mahony>(gains, gyr, acc, mag, dt, out),
        _ => Err(unknown_kind()),
    }
}

/// One sample through the filter of `kind` (0 Madgwick, 1 Mahony; gains `g1`, `g2`; `step` 0
/// first order, 1 exact) from the state in the scratch input: numbers 0–3 the attitude `[x, y,
/// z, w]`, 4–6 the bias (Mahony), 7–9 the gyroscope (rad/s), 10–12 the accelerometer, 13–15
/// the magnetometer if `marg`; `dt` seconds. The new state (attitude, bias) to the scratch
/// output; nothing written if refused.
#[wasm_bindgen]
pub fn filter_update(kind: u32, g1: f64, g2: f64, step: u32, marg: bool, dt: f64) -> u32 {
    let [_, _, _, _, _, _, _, gx, gy, gz, ax, ay, az, mx, my, mz] = input::<16>();
    let (g, a, m) = (
        [DVec3::new(gx, gy, gz)],
        [DVec3::new(ax, ay, az)],
        [DVec3::new(mx, my, mz)],
    );
    let mag = if marg { Some(&m[..]) } else { None };
    let mut out = [R64::IDENTITY];
    status(advance_kind(
        kind,
        (g1, g2, step),
        &g,
        &a,
        mag,
        dt,
        &mut out,
    ))
}

/// A recording of `n` samples through the filter of `kind` (as [`filter_update`]), from the
/// state in the scratch input (attitude, bias): gyroscope readings in slot 0 of the `f64`
/// buffers, accelerometer readings in slot 1, magnetometer readings in slot 2 if `marg` (3
/// numbers per sample), a sample every `dt` seconds. The attitude after every sample (4
/// numbers `[x, y, z, w]`) to slot 3, the final state to the scratch output. rot-core checks
/// every sample before anything is written: a refused recording writes nothing.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn filter_run(kind: u32, g1: f64, g2: f64, step: u32, n: usize, marg: bool, dt: f64) -> u32 {
    status(BUF64.with(|bufs| {
        let mut bufs = bufs.try_borrow_mut().map_err(|_| busy())?;
        let [g, a, m, out, ..] = &mut *bufs;
        let (g, a) = (vectors(take(g, n, 3)?), vectors(take(a, n, 3)?));
        let m = if marg {
            Some(vectors(take(m, n, 3)?))
        } else {
            None
        };
        let dst = out_vec(out, n, 4)?;
        let mut result = vec![R64::IDENTITY; n];
        advance_kind(kind, (g1, g2, step), &g, &a, m.as_deref(), dt, &mut result)?;
        for (o, r) in dst.chunks_exact_mut(4).zip(&result) {
            for (d, v) in o.iter_mut().zip(r.to_xyzw()) {
                *d = v;
            }
        }
        Ok(())
    }))
}
