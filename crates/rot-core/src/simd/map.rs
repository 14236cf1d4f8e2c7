//! The loops that feed a kernel records.
//!
//! [`map1`] and [`map2`] read slices of records (`K` values each, array of structures),
//! transpose `LANES` records at a time into lanes, call the kernel's work ([`Rec1`], [`Rec2`])
//! and transpose the results back. The tail (fewer than `LANES` records) is copied into a
//! padded stack buffer and run through the same vector code, so every record gets exactly the
//! same arithmetic wherever it sits in the slice.

use super::lanes::{Elem, Lanes};
use crate::math::Float;

/// A kernel's work on one vector of records (`KI` values each) giving records of `KO` values
/// and a bit mask of flags. A trait method, not a closure, so that `#[inline(always)]` carries
/// it into the backend's `#[target_feature]` function: a closure is compiled on its own,
/// without those features, and its intrinsics then stay calls.
pub(crate) trait Rec1<E: Elem, const KI: usize, const KO: usize> {
    /// The records from one vector of records.
    fn call<L: Lanes<Elem = E>>(&self, x: [L; KI]) -> ([L; KO], u32);
}

/// As [`Rec1`] for two inputs (no flags).
pub(crate) trait Rec2<E: Elem, const KA: usize, const KB: usize, const KO: usize> {
    /// The records from one vector of records of each input.
    fn call<L: Lanes<Elem = E>>(&self, a: [L; KA], b: [L; KB]) -> [L; KO];
}

/// Outputs at least this large (bytes) are written with non-temporal stores where the backend
/// has them: far beyond the caches, so caching them would only evict the input and cost a
/// read of every output line before it is written.
const STREAM_BYTES: usize = 8 << 20;

/// Stores one vector of records to `d`: through a stack buffer and non-temporal stores when
/// `stream`, else directly.
#[inline(always)]
fn put<L: Lanes, const K: usize>(out: &[L; K], d: &mut [L::Elem], stream: bool) {
    if stream {
        let mut buf = [L::Elem::ZERO; MAX_CHUNK];
        let n = d.len().min(MAX_CHUNK);
        L::store_aos_buffer::<K>(out, &mut buf[..n]);
        if L::stream(&buf[..n], d) {
            return;
        }
    }
    L::store_aos::<K>(out, d);
}

/// Whether to stream the output `dst` (large, and aligned for the stores).
#[inline(always)]
fn streaming<L: Lanes>(dst: &[L::Elem]) -> bool {
    core::mem::size_of_val(dst) >= STREAM_BYTES && (dst.as_ptr() as usize).is_multiple_of(16)
}

/// The largest `LANES · K` of any backend and record size (16 lanes of 9 values).
const MAX_CHUNK: usize = 144;

/// Flags of records, as a count and optionally one `bool` per record.
pub(crate) struct Flags<'a> {
    /// Where the flags go (`None`: only counted).
    pub(crate) out: Option<&'a mut [bool]>,
    /// How many were set.
    pub(crate) count: usize,
    /// The index of the next record.
    next: usize,
}

impl<'a> Flags<'a> {
    /// Flags written to `out` (if any) and counted.
    pub(crate) fn new(out: Option<&'a mut [bool]>) -> Flags<'a> {
        Flags {
            out,
            count: 0,
            next: 0,
        }
    }

    /// Records the flags of the next `n` records from the bit mask.
    #[inline(always)]
    fn push(&mut self, bits: u32, n: usize) {
        let bits = if n >= 32 {
            bits
        } else {
            bits & ((1u32 << n) - 1)
        };
        self.count += bits.count_ones() as usize;
        if let Some(out) = self.out.as_deref_mut() {
            if let Some(dst) = out.get_mut(self.next..) {
                for (i, d) in dst.iter_mut().take(n).enumerate() {
                    *d = bits & (1 << i) != 0;
                }
            }
        }
        self.next += n;
    }
}

/// Runs `f` on every record of `src` (`KI` values each), writing records of `KO` values to
/// `dst`, which holds as many records (checked by the caller: extra values are left alone).
/// `f` also returns a bit mask of flags (lane `i` → bit `i`), recorded in `flags`. `pad` fills
/// the unused lanes of the last, partial vector.
#[inline(always)]
pub(crate) fn map1<L: Lanes, const KI: usize, const KO: usize>(
    src: &[L::Elem],
    dst: &mut [L::Elem],
    pad: [L::Elem; KI],
    flags: &mut Flags<'_>,
    f: &impl Rec1<L::Elem, KI, KO>,
) {
    let n = L::LANES;
    let stream = streaming::<L>(dst);
    let mut si = src.chunks_exact(n * KI);
    let mut di = dst.chunks_exact_mut(n * KO);
    for (s, d) in (&mut si).zip(&mut di) {
        let (out, bits) = f.call(L::load_aos::<KI>(s));
        put::<L, KO>(&out, d, stream);
        flags.push(bits, n);
    }
    if stream {
        L::stream_fence();
    }
    let s = si.remainder();
    let d = di.into_remainder();
    let records = s.len() / KI;
    if records == 0 {
        return;
    }
    let mut inb = [L::Elem::ZERO; MAX_CHUNK];
    let mut outb = [L::Elem::ZERO; MAX_CHUNK];
    for (i, x) in inb.iter_mut().take(n * KI).enumerate() {
        *x = s.get(i).copied().unwrap_or(pad[i % KI]);
    }
    let (out, bits) = f.call(L::load_aos::<KI>(&inb[..(n * KI).min(MAX_CHUNK)]));
    L::store_aos::<KO>(&out, &mut outb[..(n * KO).min(MAX_CHUNK)]);
    for (d, o) in d.iter_mut().zip(outb) {
        *d = o;
    }
    flags.push(bits, records);
}

/// As [`map1`] for two inputs of `KA` and `KB` values per record (as many records each).
#[inline(always)]
pub(crate) fn map2<L: Lanes, const KA: usize, const KB: usize, const KO: usize>(
    a: &[L::Elem],
    b: &[L::Elem],
    dst: &mut [L::Elem],
    pad: ([L::Elem; KA], [L::Elem; KB]),
    f: &impl Rec2<L::Elem, KA, KB, KO>,
) {
    let n = L::LANES;
    let stream = streaming::<L>(dst);
    let mut ai = a.chunks_exact(n * KA);
    let mut bi = b.chunks_exact(n * KB);
    let mut di = dst.chunks_exact_mut(n * KO);
    for ((a, b), d) in (&mut ai).zip(&mut bi).zip(&mut di) {
        let out = f.call(L::load_aos::<KA>(a), L::load_aos::<KB>(b));
        put::<L, KO>(&out, d, stream);
    }
    if stream {
        L::stream_fence();
    }
    let (a, b, d) = (ai.remainder(), bi.remainder(), di.into_remainder());
    if a.is_empty() {
        return;
    }
    let mut ab = [L::Elem::ZERO; MAX_CHUNK];
    let mut bb = [L::Elem::ZERO; MAX_CHUNK];
    let mut outb = [L::Elem::ZERO; MAX_CHUNK];
    for (i, x) in ab.iter_mut().take(n * KA).enumerate() {
        *x = a.get(i).copied().unwrap_or(pad.0[i % KA]);
    }
    for (i, x) in bb.iter_mut().take(n * KB).enumerate() {
        *x = b.get(i).copied().unwrap_or(pad.1[i % KB]);
    }
    let out = f.call(
        L::load_aos::<KA>(&ab[..(n * KA).min(MAX_CHUNK)]),
        L::load_aos::<KB>(&bb[..(n * KB).min(MAX_CHUNK)]),
    );
    L::store_aos::<KO>(&out, &mut outb[..(n * KO).min(MAX_CHUNK)]);
    for (d, o) in d.iter_mut().zip(outb) {
        *d = o;
    }
}
