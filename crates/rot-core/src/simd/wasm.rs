//! wasm32 `simd128` lanes: `F32x4` and `F64x2`, compiled when the build enables `simd128`
//! (`-C target-feature=+simd128`), so every instruction used is available wherever this code
//! runs. `simd128` has no fused multiply-add: `mul_add` rounds twice.
//!
//! Records go in and out of lanes through whole-vector loads and stores and shuffles
//! ([`Aos`]): lane-by-lane gathers cost more than the arithmetic of the cheaper kernels, such
//! as a quaternion product.
//!
//! The only `unsafe` operations are loads and stores through raw pointers, each within a
//! slice whose length is checked first (or within local arrays of exactly one vector), and
//! `opaque`'s rebuilding of a slice from its own pointer and length. (The
//! shared operator macros wrap every intrinsic in `unsafe`, needed on the other backends:
//! hence `allow(unused_unsafe)`.)
#![allow(unused_unsafe)]

use core::arch::wasm32::*;

use super::lanes::{gather_aos, scatter_aos, Lanes};
use super::vector::simd_lanes;

/// The transposes every wasm type adds to `simd_lanes!`, sign changes by `and` and `xor` of
/// the sign bit (the generic forms negate and blend: `v128.bitselect` is three x64
/// instructions in V8, and the negation a fourth), and constants kept in memory
/// ([`Lanes::opaque`]).
macro_rules! wasm_extra {
    ($t:ident, $elem:ty) => {
        #[inline(always)]
        fn opaque<T>(x: &[T]) -> &[T] {
            // SAFETY: `black_box` returns its argument unchanged, so this is `x` itself; only
            // the address is hidden from the optimiser (the length stays a known constant,
            // so that loops over it are still unrolled).
            unsafe { core::slice::from_raw_parts(core::hint::black_box(x.as_ptr()), x.len()) }
        }
        #[inline(always)]
        fn keep(self, m: Self::Mask) -> $t {
            $t(v128_and(self.0, m.0))
        }
        #[inline(always)]
        fn neg_if(self, m: Self::Mask) -> $t {
            $t(v128_xor(
                self.0,
                v128_and(m.0, <$t as Lanes>::splat(-0.0).0),
            ))
        }
        #[inline(always)]
        fn flip_sign(self, s: $t) -> $t {
            $t(v128_xor(
                self.0,
                v128_and(s.0, <$t as Lanes>::splat(-0.0).0),
            ))
        }
        #[inline(always)]
        fn load_aos<const K: usize>(src: &[$elem]) -> [$t; K] {
            <$t as Aos>::load::<K>(src).unwrap_or_else(|| gather_aos(src))
        }
        #[inline(always)]
        fn store_aos<const K: usize>(v: &[$t; K], dst: &mut [$elem]) {
            if !<$t as Aos>::store::<K>(v, dst) {
                scatter_aos(v, dst)
            }
        }
    };
}

simd_lanes!(F32x4(v128), M32x4(v128), f32, 4,
    splat: f32x4_splat,
    load: |p: *const f32| v128_load(p.cast::<v128>()),
    store: |p: *mut f32, v| v128_store(p.cast::<v128>(), v),
    add: f32x4_add, sub: f32x4_sub, mul: f32x4_mul, div: f32x4_div, neg: f32x4_neg,
    fma: |a, b, c| f32x4_add(f32x4_mul(a, b), c), sqrt: f32x4_sqrt,
    abs: f32x4_abs, min: f32x4_pmin, max: f32x4_pmax,
    lt: f32x4_lt, le: f32x4_le, eq: f32x4_eq, sign: |a| i32x4_shr(a, 31),
    select: |m, a, b| v128_bitselect(a, b, m),
    and: v128_and, or: v128_or, not: v128_not,
    any: v128_any_true, bits: |m| u32::from(i32x4_bitmask(m)), shl: i32x4_shl,
    extra: { wasm_extra!(F32x4, f32); }
);

simd_lanes!(F64x2(v128), M64x2(v128), f64, 2,
    splat: f64x2_splat,
    load: |p: *const f64| v128_load(p.cast::<v128>()),
    store: |p: *mut f64, v| v128_store(p.cast::<v128>(), v),
    add: f64x2_add, sub: f64x2_sub, mul: f64x2_mul, div: f64x2_div, neg: f64x2_neg,
    fma: |a, b, c| f64x2_add(f64x2_mul(a, b), c), sqrt: f64x2_sqrt,
    abs: f64x2_abs, min: f64x2_pmin, max: f64x2_pmax,
    lt: f64x2_lt, le: f64x2_le, eq: f64x2_eq, sign: |a| i64x2_shr(a, 63),
    select: |m, a, b| v128_bitselect(a, b, m),
    and: v128_and, or: v128_or, not: v128_not,
    any: v128_any_true, bits: |m| u32::from(i64x2_bitmask(m)), shl: i64x2_shl,
    extra: { wasm_extra!(F64x2, f64); }
);

/// Transposes between `LANES` records of `K` values (array of structures, in a slice of at
/// least `LANES · K` values) and `K` vectors of one value of every record. `load` returns `None`
/// (and `store` false) when the slice is shorter; the caller then goes lane by lane.
trait Aos: Lanes {
    fn load<const K: usize>(src: &[Self::Elem]) -> Option<[Self; K]>;
    fn store<const K: usize>(v: &[Self; K], dst: &mut [Self::Elem]) -> bool;
}

/// `[a, b, c, d]` (four rows of four) transposed; its own inverse.
#[inline(always)]
fn transpose4(r: [v128; 4]) -> [v128; 4] {
    let t0 = i32x4_shuffle::<0, 4, 1, 5>(r[0], r[1]);
    let t1 = i32x4_shuffle::<0, 4, 1, 5>(r[2], r[3]);
    let t2 = i32x4_shuffle::<2, 6, 3, 7>(r[0], r[1]);
    let t3 = i32x4_shuffle::<2, 6, 3, 7>(r[2], r[3]);
    [
        i32x4_shuffle::<0, 1, 4, 5>(t0, t1),
        i32x4_shuffle::<2, 3, 6, 7>(t0, t1),
        i32x4_shuffle::<0, 1, 4, 5>(t2, t3),
        i32x4_shuffle::<2, 3, 6, 7>(t2, t3),
    ]
}

impl Aos for F32x4 {
    #[inline(always)]
    fn load<const K: usize>(src: &[f32]) -> Option<[F32x4; K]> {
        if src.len() < 4 * K {
            return None;
        }
        let p = src.as_ptr();
        // SAFETY: `o + 4 ≤ 4·K ≤ src.len()` at every call below.
        let at = |o: usize| unsafe { v128_load(p.add(o).cast::<v128>()) };
        let mut out = [F32x4(f32x4_splat(0.0)); K];
        match K {
            1 => {
                if let Some(o) = out.first_mut() {
                    *o = F32x4(at(0));
                }
            }
            3 => {
                // [x0 y0 z0 x1] [y1 z1 x2 y2] [z2 x3 y3 z3] → x, y, z.
                let (a, b, c) = (at(0), at(4), at(8));
                let x = i32x4_shuffle::<0, 1, 2, 5>(i32x4_shuffle::<0, 3, 6, 7>(a, b), c);
                let y = i32x4_shuffle::<0, 1, 2, 6>(i32x4_shuffle::<1, 4, 7, 0>(a, b), c);
                let z = i32x4_shuffle::<0, 1, 4, 7>(i32x4_shuffle::<2, 5, 0, 0>(a, b), c);
                for (o, v) in out.iter_mut().zip([x, y, z]) {
                    *o = F32x4(v);
                }
            }
            _ => {
                // Blocks of four values of each record, transposed; the rest lane by lane.
                let mut c = 0;
                while c + 4 <= K {
                    let t = transpose4([at(c), at(K + c), at(2 * K + c), at(3 * K + c)]);
                    for (o, v) in out.iter_mut().skip(c).zip(t) {
                        *o = F32x4(v);
                    }
                    c += 4;
                }
                let get = |i: usize| src.get(i).copied().unwrap_or(0.0);
                for (c, o) in out.iter_mut().enumerate().skip(c) {
                    *o = F32x4(f32x4(get(c), get(K + c), get(2 * K + c), get(3 * K + c)));
                }
            }
        }
        Some(out)
    }

    #[inline(always)]
    fn store<const K: usize>(v: &[F32x4; K], dst: &mut [f32]) -> bool {
        if dst.len() < 4 * K {
            return false;
        }
        let p = dst.as_mut_ptr();
        // SAFETY: `o + 4 ≤ 4·K ≤ dst.len()` at every call below.
        let put = |o: usize, x: v128| unsafe { v128_store(p.add(o).cast::<v128>(), x) };
        let ch = |c: usize| v[c % K].0;
        match K {
            1 => put(0, ch(0)),
            2 => {
                // a, b → [a0 b0 a1 b1] [a2 b2 a3 b3].
                put(0, i32x4_shuffle::<0, 4, 1, 5>(ch(0), ch(1)));
                put(4, i32x4_shuffle::<2, 6, 3, 7>(ch(0), ch(1)));
            }
            3 => {
                // x, y, z → [x0 y0 z0 x1] [y1 z1 x2 y2] [z2 x3 y3 z3].
                let (x, y, z) = (ch(0), ch(1), ch(2));
                put(
                    0,
                    i32x4_shuffle::<0, 1, 4, 2>(i32x4_shuffle::<0, 4, 1, 5>(x, y), z),
                );
                put(
                    4,
                    i32x4_shuffle::<0, 1, 6, 2>(i32x4_shuffle::<1, 5, 2, 6>(y, z), x),
                );
                put(
                    8,
                    i32x4_shuffle::<2, 4, 5, 3>(z, i32x4_shuffle::<3, 7, 3, 7>(x, y)),
                );
            }
            _ => {
                let mut c = 0;
                while c + 4 <= K {
                    let t = transpose4([ch(c), ch(c + 1), ch(c + 2), ch(c + 3)]);
                    for (e, x) in t.into_iter().enumerate() {
                        put(e * K + c, x);
                    }
                    c += 4;
                }
                for c in c..K {
                    let x = ch(c);
                    let lanes = [
                        f32x4_extract_lane::<0>(x),
                        f32x4_extract_lane::<1>(x),
                        f32x4_extract_lane::<2>(x),
                        f32x4_extract_lane::<3>(x),
                    ];
                    for (e, value) in lanes.into_iter().enumerate() {
                        if let Some(d) = dst.get_mut(e * K + c) {
                            *d = value;
                        }
                    }
                }
            }
        }
        true
    }
}

impl Aos for F64x2 {
    #[inline(always)]
    fn load<const K: usize>(src: &[f64]) -> Option<[F64x2; K]> {
        if src.len() < 2 * K {
            return None;
        }
        let p = src.as_ptr();
        // SAFETY: `o + 2 ≤ 2·K ≤ src.len()` at every call below.
        let at = |o: usize| unsafe { v128_load(p.add(o).cast::<v128>()) };
        let mut out = [F64x2(f64x2_splat(0.0)); K];
        // Pairs of values of both records: [a_c a_c+1] [b_c b_c+1] → [a_c b_c] [a_c+1 b_c+1].
        for (c, o) in out.iter_mut().enumerate() {
            *o = F64x2(if c % 2 == 1 {
                i64x2_shuffle::<1, 3>(at(c - 1), at(K + c - 1))
            } else if c + 2 <= K {
                i64x2_shuffle::<0, 2>(at(c), at(K + c))
            } else {
                let get = |i: usize| src.get(i).copied().unwrap_or(0.0);
                f64x2(get(c), get(K + c))
            });
        }
        Some(out)
    }

    #[inline(always)]
    fn store<const K: usize>(v: &[F64x2; K], dst: &mut [f64]) -> bool {
        if dst.len() < 2 * K {
            return false;
        }
        let p = dst.as_mut_ptr();
        // SAFETY: `o + 2 ≤ 2·K ≤ dst.len()` at every call below.
        let put = |o: usize, x: v128| unsafe { v128_store(p.add(o).cast::<v128>(), x) };
        let ch = |c: usize| v[c % K].0;
        let mut c = 0;
        while c + 2 <= K {
            let (x, y) = (ch(c), ch(c + 1));
            put(c, i64x2_shuffle::<0, 2>(x, y));
            put(K + c, i64x2_shuffle::<1, 3>(x, y));
            c += 2;
        }
        if c < K {
            let x = ch(c);
            if let Some(d) = dst.get_mut(c) {
                *d = f64x2_extract_lane::<0>(x);
            }
            if let Some(d) = dst.get_mut(K + c) {
                *d = f64x2_extract_lane::<1>(x);
            }
        }
        true
    }
}
