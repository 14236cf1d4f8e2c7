//! The checks that make the batch functions refuse exactly what the object API refuses:
//! quaternions are normalised first as `Rotation::from_quat` does (`batch::normalize`, bit for
//! bit; a zero or non-finite one is reported with rot-core's error for it), angles, vectors
//! and `t` must be finite. Also the reordering of quaternions for `{ scalarFirst: true }`.

use rot_core::Error;

use super::precision::Precision;
use crate::buffers::{grow, out_vec};
use crate::error::Fail;

/// The error for the first non-finite number of `v` (`stride` per element).
#[inline(never)]
pub(crate) fn finite<R: Precision>(v: &[R], stride: usize) -> Result<(), Fail> {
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
#[inline(never)]
pub(crate) fn swizzle<R>(q: &mut [R], to_scalar_last: bool) {
    for c in q.chunks_exact_mut(4) {
        if to_scalar_last {
            c.rotate_left(1);
        } else {
            c.rotate_right(1);
        }
    }
}

/// The quaternions of `q` (given in `[x, y, z, w]` or scalar-first order) normalised as
/// `Rotation::from_quat` does, scalar last: `q` itself when every one is unit already, else a
/// copy in `tmp`; or rot-core's refusal of the first zero or non-finite one.
///
/// The skip follows rot-core's rule: it keeps a quaternion with `| |q|² − 1 | ≤ 4ε` bit for
/// bit (`Rotation::from_quat`, `batch::normalize`), with `|q|²` summed in the same order
/// (`fused::all_unit`, the same code), so exactly the quaternions that `from_quat` keeps skip.
pub(crate) fn normalized<'t, R: Precision>(
    q: &'t [R],
    scalar_first: bool,
    tmp: &'t mut Vec<R>,
) -> Result<&'t [R], Fail> {
    let count = q.len() / 4;
    // `q` holds whole quaternions, so the length cannot be refused.
    let unit = matches!(R::all_unit(q, scalar_first), Ok(true));
    if unit && !scalar_first {
        return Ok(q);
    }
    let t = out_vec(tmp, count, 4)?;
    let refused = if !scalar_first {
        R::normalize(q, &mut *t)?
    } else {
        // Swizzled first, then normalised: `from_quat` sums |q|² of `[x, y, z, w]` (in `f64`
        // the order of the sum decides at the 4ε boundary), through a stack buffer since the
        // kernel's input and output cannot be one slice.
        for (d, x) in t.iter_mut().zip(q) {
            *d = *x;
        }
        swizzle(t, true);
        let mut refused = 0;
        if !unit {
            const CHUNK: usize = 1024;
            for c in t.chunks_mut(CHUNK) {
                let mut buf = [R::default(); CHUNK];
                for (b, x) in buf.iter_mut().zip(c.iter()) {
                    *b = *x;
                }
                let src = buf.get(..c.len()).unwrap_or(&[]);
                refused += R::normalize(src, c)?;
            }
        }
        refused
    };
    if refused > 0 {
        // Zero and non-finite quaternions are so in any component order.
        for (i, c) in q.chunks_exact(4).enumerate() {
            if let &[x, y, z, w] = c {
                R::check_quat([x, y, z, w]).map_err(|e| Fail::at(e, i))?;
            }
        }
    }
    Ok(t)
}

/// Quaternion `i` of `q`, or the identity if `q` is too short.
pub(crate) fn quat_at<R: Precision>(q: &[R], i: usize) -> [R; 4] {
    match q.get(4 * i..4 * i + 4) {
        Some(&[x, y, z, w]) => [x, y, z, w],
        _ => R::IDENTITY,
    }
}

/// `n` copies of the first quaternion of `q` (a fresh buffer; only for broadcasting one
/// quaternion into a pairwise kernel). Out of line: one copy per precision for the four
/// broadcasts of `mul_quats` and `slerp_quats`.
#[inline(never)]
pub(crate) fn repeat<R: Precision>(q: &[R], n: usize) -> Result<Vec<R>, Fail> {
    let mut v = Vec::new();
    grow(&mut v, n.saturating_mul(4))?;
    let one = quat_at(q, 0);
    for c in v.chunks_exact_mut(4) {
        for (d, x) in c.iter_mut().zip(one) {
            *d = x;
        }
    }
    Ok(v)
}
