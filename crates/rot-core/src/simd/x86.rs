//! x86_64 lanes: SSE2 (`F32x4`, `F64x2`, part of the x86_64 baseline, so always available),
//! AVX2+FMA (`F32x8`, `F64x4`) and AVX-512 F+DQ (`F32x16`, `F64x8`), both run-time detected
//! under `std`.
//!
//! # Safety of the AVX2 and AVX-512 types
//!
//! Every operation of `F32x8`/`F64x4` executes AVX/AVX2/FMA instructions, and every operation
//! of `F32x16`/`F64x8` AVX-512 F/DQ ones (and the AVX2 ones, for their halves). Values of these
//! types are created only inside the kernels instantiated by `dispatch.rs` within
//! `#[target_feature(enable = "avx2,fma")]` functions (`F32x8`, `F64x4`) or
//! `#[target_feature(enable = "avx512f,avx512dq,avx2,fma")]` ones (all four), which it calls
//! only after `is_x86_feature_detected!` has confirmed those features. That is the invariant
//! every `unsafe` block below relies on ("the backend's features are enabled"). The SSE2 operations need no
//! such argument (SSE2 is part of the x86_64 target); their intrinsics are `unsafe` only for
//! Rust before 1.87, hence `allow(unused_unsafe)`.
//!
//! Loads and stores go through raw pointers; each one states why it stays in bounds.
#![allow(unused_unsafe)]

use core::arch::x86_64::*;

use super::lanes::{gather_aos, scatter_aos, Lanes};
use super::vector::simd_lanes;

/// The methods every x86 type adds to `simd_lanes!`: the specialised transposes and the
/// streaming stores.
macro_rules! x86_extra {
    ($t:ident, $elem:ty, $stream:expr) => {
        #[inline(always)]
        fn load_aos<const K: usize>(src: &[$elem]) -> [$t; K] {
            <$t as Aos>::load::<K>(src).unwrap_or_else(|| gather_aos(src))
        }
        #[inline(always)]
        fn store_aos<const K: usize>(v: &[$t; K], dst: &mut [$elem]) {
            if !<$t as Aos>::store::<K>(v, dst, false) {
                scatter_aos(v, dst)
            }
        }
        #[inline(always)]
        fn store_aos_buffer<const K: usize>(v: &[$t; K], dst: &mut [$elem]) {
            if !<$t as Aos>::store::<K>(v, dst, true) {
                scatter_aos(v, dst)
            }
        }
        #[inline(always)]
        fn stream(src: &[$elem], dst: &mut [$elem]) -> bool {
            const PER: usize = 16 / core::mem::size_of::<$elem>();
            if dst.as_ptr() as usize % 16 != 0 || dst.len() % PER != 0 || src.len() != dst.len() {
                return false;
            }
            for (s, d) in src.chunks_exact(PER).zip(dst.chunks_exact_mut(PER)) {
                // SAFETY: `s` and `d` hold 16 bytes each, `d` 16-byte aligned (checked: `dst`
                // is, and every chunk is 16 bytes further); SSE2 only.
                unsafe { ($stream)(d.as_mut_ptr(), s.as_ptr()) };
            }
            true
        }
        #[inline(always)]
        fn stream_fence() {
            // SAFETY: SSE only.
            unsafe { _mm_sfence() }
        }
    };
}

/// `neg_if` and `flip_sign` by the sign bit, `self ^ (x & −0.0)`: one `and` and one `xor`
/// (a blend of `−self` and `self` costs twice the µops; the same bits). With `masked`, `neg_if`
/// is one masked `xor` (AVX-512).
macro_rules! sign_ops {
    ($t:ident, $m:ident, $xor:ident, $and:ident, $splat:ident) => {
        #[inline(always)]
        fn neg_if(self, m: $m) -> $t {
            // SAFETY: the backend's instructions are available (module documentation).
            $t(unsafe { $xor(self.0, $and(m.0, $splat(-0.0))) })
        }
        sign_ops!(@flip $t, $xor, $and, $splat);
    };
    ($t:ident, $m:ident, $xor:ident, $and:ident, $splat:ident, masked: $mxor:ident) => {
        #[inline(always)]
        fn neg_if(self, m: $m) -> $t {
            // SAFETY: the backend's instructions are available (module documentation).
            $t(unsafe { $mxor(self.0, m.0, self.0, $splat(-0.0)) })
        }
        sign_ops!(@flip $t, $xor, $and, $splat);
    };
    (@flip $t:ident, $xor:ident, $and:ident, $splat:ident) => {
        #[inline(always)]
        fn flip_sign(self, s: $t) -> $t {
            // SAFETY: the backend's instructions are available (module documentation).
            $t(unsafe { $xor(self.0, $and(s.0, $splat(-0.0))) })
        }
    };
}

// --- SSE2 -----------------------------------------------------------------------------------

simd_lanes!(F32x4(__m128), M32x4(__m128), f32, 4,
    splat: _mm_set1_ps, load: _mm_loadu_ps, store: _mm_storeu_ps,
    add: _mm_add_ps, sub: _mm_sub_ps, mul: _mm_mul_ps, div: _mm_div_ps,
    neg: |a| _mm_xor_ps(a, _mm_set1_ps(-0.0)),
    fma: |a, b, c| _mm_add_ps(_mm_mul_ps(a, b), c), sqrt: _mm_sqrt_ps,
    abs: |a| _mm_andnot_ps(_mm_set1_ps(-0.0), a), min: _mm_min_ps, max: _mm_max_ps,
    lt: _mm_cmplt_ps, le: _mm_cmple_ps, eq: _mm_cmpeq_ps,
    sign: |a| _mm_castsi128_ps(_mm_srai_epi32::<31>(_mm_castps_si128(a))),
    select: |m, a, b| _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)),
    and: _mm_and_ps, or: _mm_or_ps,
    not: |a| _mm_andnot_ps(a, _mm_castsi128_ps(_mm_set1_epi32(-1))),
    any: |m| _mm_movemask_ps(m) != 0, bits: |m| _mm_movemask_ps(m) as u32,
    shl: |a, n: u32| _mm_castsi128_ps(_mm_sll_epi32(_mm_castps_si128(a), _mm_cvtsi32_si128(n as i32))),
    extra: { x86_extra!(F32x4, f32, |d, s| _mm_stream_ps(d, _mm_loadu_ps(s)));
        sign_ops!(F32x4, M32x4, _mm_xor_ps, _mm_and_ps, _mm_set1_ps);
    }
);

simd_lanes!(F64x2(__m128d), M64x2(__m128d), f64, 2,
    splat: _mm_set1_pd, load: _mm_loadu_pd, store: _mm_storeu_pd,
    add: _mm_add_pd, sub: _mm_sub_pd, mul: _mm_mul_pd, div: _mm_div_pd,
    neg: |a| _mm_xor_pd(a, _mm_set1_pd(-0.0)),
    fma: |a, b, c| _mm_add_pd(_mm_mul_pd(a, b), c), sqrt: _mm_sqrt_pd,
    abs: |a| _mm_andnot_pd(_mm_set1_pd(-0.0), a), min: _mm_min_pd, max: _mm_max_pd,
    lt: _mm_cmplt_pd, le: _mm_cmple_pd, eq: _mm_cmpeq_pd,
    // The sign of each upper 32-bit half, copied to both halves of its lane.
    sign: |a| _mm_castsi128_pd(_mm_shuffle_epi32::<0b11_11_01_01>(
        _mm_srai_epi32::<31>(_mm_castpd_si128(a)))),
    select: |m, a, b| _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b)),
    and: _mm_and_pd, or: _mm_or_pd,
    not: |a| _mm_andnot_pd(a, _mm_castsi128_pd(_mm_set1_epi32(-1))),
    any: |m| _mm_movemask_pd(m) != 0, bits: |m| _mm_movemask_pd(m) as u32,
    shl: |a, n: u32| _mm_castsi128_pd(_mm_sll_epi64(_mm_castpd_si128(a), _mm_cvtsi32_si128(n as i32))),
    extra: { x86_extra!(F64x2, f64, |d, s| _mm_stream_pd(d, _mm_loadu_pd(s)));
        sign_ops!(F64x2, M64x2, _mm_xor_pd, _mm_and_pd, _mm_set1_pd);
    }
);

// --- AVX2 + FMA -----------------------------------------------------------------------------

simd_lanes!(F32x8(__m256), M32x8(__m256), f32, 8,
    splat: _mm256_set1_ps, load: _mm256_loadu_ps, store: _mm256_storeu_ps,
    add: _mm256_add_ps, sub: _mm256_sub_ps, mul: _mm256_mul_ps, div: _mm256_div_ps,
    neg: |a| _mm256_xor_ps(a, _mm256_set1_ps(-0.0)),
    fma: _mm256_fmadd_ps, sqrt: _mm256_sqrt_ps,
    abs: |a| _mm256_andnot_ps(_mm256_set1_ps(-0.0), a), min: _mm256_min_ps, max: _mm256_max_ps,
    lt: _mm256_cmp_ps::<_CMP_LT_OQ>, le: _mm256_cmp_ps::<_CMP_LE_OQ>,
    eq: _mm256_cmp_ps::<_CMP_EQ_OQ>,
    sign: |a| _mm256_castsi256_ps(_mm256_srai_epi32::<31>(_mm256_castps_si256(a))),
    select: |m, a, b| _mm256_blendv_ps(b, a, m),
    and: _mm256_and_ps, or: _mm256_or_ps,
    not: |a| _mm256_andnot_ps(a, _mm256_castsi256_ps(_mm256_set1_epi32(-1))),
    any: |m| _mm256_movemask_ps(m) != 0, bits: |m| _mm256_movemask_ps(m) as u32,
    shl: |a, n: u32| _mm256_castsi256_ps(
        _mm256_sll_epi32(_mm256_castps_si256(a), _mm_cvtsi32_si128(n as i32))),
    extra: { x86_extra!(F32x8, f32, |d, s| _mm_stream_ps(d, _mm_loadu_ps(s)));
        sign_ops!(F32x8, M32x8, _mm256_xor_ps, _mm256_and_ps, _mm256_set1_ps);
    }
);

simd_lanes!(F64x4(__m256d), M64x4(__m256d), f64, 4,
    splat: _mm256_set1_pd, load: _mm256_loadu_pd, store: _mm256_storeu_pd,
    add: _mm256_add_pd, sub: _mm256_sub_pd, mul: _mm256_mul_pd, div: _mm256_div_pd,
    neg: |a| _mm256_xor_pd(a, _mm256_set1_pd(-0.0)),
    fma: _mm256_fmadd_pd, sqrt: _mm256_sqrt_pd,
    abs: |a| _mm256_andnot_pd(_mm256_set1_pd(-0.0), a), min: _mm256_min_pd, max: _mm256_max_pd,
    lt: _mm256_cmp_pd::<_CMP_LT_OQ>, le: _mm256_cmp_pd::<_CMP_LE_OQ>,
    eq: _mm256_cmp_pd::<_CMP_EQ_OQ>,
    sign: |a| _mm256_castsi256_pd(_mm256_shuffle_epi32::<0b11_11_01_01>(
        _mm256_srai_epi32::<31>(_mm256_castpd_si256(a)))),
    select: |m, a, b| _mm256_blendv_pd(b, a, m),
    and: _mm256_and_pd, or: _mm256_or_pd,
    not: |a| _mm256_andnot_pd(a, _mm256_castsi256_pd(_mm256_set1_epi32(-1))),
    any: |m| _mm256_movemask_pd(m) != 0, bits: |m| _mm256_movemask_pd(m) as u32,
    shl: |a, n: u32| _mm256_castsi256_pd(
        _mm256_sll_epi64(_mm256_castpd_si256(a), _mm_cvtsi32_si128(n as i32))),
    extra: { x86_extra!(F64x4, f64, |d, s| _mm_stream_pd(d, _mm_loadu_pd(s)));
        sign_ops!(F64x4, M64x4, _mm256_xor_pd, _mm256_and_pd, _mm256_set1_pd);
    }
);

// --- AVX-512 (F, DQ) -------------------------------------------------------------------------

simd_lanes!(F32x16(__m512), M32x16(__mmask16), f32, 16,
    splat: _mm512_set1_ps, load: _mm512_loadu_ps, store: _mm512_storeu_ps,
    add: _mm512_add_ps, sub: _mm512_sub_ps, mul: _mm512_mul_ps, div: _mm512_div_ps,
    neg: |a| _mm512_xor_ps(a, _mm512_set1_ps(-0.0)),
    fma: _mm512_fmadd_ps, sqrt: _mm512_sqrt_ps,
    abs: _mm512_abs_ps, min: _mm512_min_ps, max: _mm512_max_ps,
    lt: _mm512_cmp_ps_mask::<_CMP_LT_OQ>, le: _mm512_cmp_ps_mask::<_CMP_LE_OQ>,
    eq: _mm512_cmp_ps_mask::<_CMP_EQ_OQ>,
    sign: |a| _mm512_movepi32_mask(_mm512_castps_si512(a)),
    select: |m, a, b| _mm512_mask_blend_ps(m, b, a),
    and: |a: __mmask16, b: __mmask16| a & b, or: |a: __mmask16, b: __mmask16| a | b,
    not: |a: __mmask16| !a,
    any: |m: __mmask16| m != 0, bits: |m: __mmask16| u32::from(m),
    shl: |a, n: u32| _mm512_castsi512_ps(
        _mm512_sll_epi32(_mm512_castps_si512(a), _mm_cvtsi32_si128(n as i32))),
    extra: { x86_extra!(F32x16, f32, |d, s| _mm_stream_ps(d, _mm_loadu_ps(s)));
        sign_ops!(F32x16, M32x16, _mm512_xor_ps, _mm512_and_ps, _mm512_set1_ps, masked: _mm512_mask_xor_ps);
    }
);

simd_lanes!(F64x8(__m512d), M64x8(__mmask8), f64, 8,
    splat: _mm512_set1_pd, load: _mm512_loadu_pd, store: _mm512_storeu_pd,
    add: _mm512_add_pd, sub: _mm512_sub_pd, mul: _mm512_mul_pd, div: _mm512_div_pd,
    neg: |a| _mm512_xor_pd(a, _mm512_set1_pd(-0.0)),
    fma: _mm512_fmadd_pd, sqrt: _mm512_sqrt_pd,
    abs: _mm512_abs_pd, min: _mm512_min_pd, max: _mm512_max_pd,
    lt: _mm512_cmp_pd_mask::<_CMP_LT_OQ>, le: _mm512_cmp_pd_mask::<_CMP_LE_OQ>,
    eq: _mm512_cmp_pd_mask::<_CMP_EQ_OQ>,
    sign: |a| _mm512_movepi64_mask(_mm512_castpd_si512(a)),
    select: |m, a, b| _mm512_mask_blend_pd(m, b, a),
    and: |a: __mmask8, b: __mmask8| a & b, or: |a: __mmask8, b: __mmask8| a | b,
    not: |a: __mmask8| !a,
    any: |m: __mmask8| m != 0, bits: |m: __mmask8| u32::from(m),
    shl: |a, n: u32| _mm512_castsi512_pd(
        _mm512_sll_epi64(_mm512_castpd_si512(a), _mm_cvtsi32_si128(n as i32))),
    extra: { x86_extra!(F64x8, f64, |d, s| _mm_stream_pd(d, _mm_loadu_pd(s)));
        sign_ops!(F64x8, M64x8, _mm512_xor_pd, _mm512_and_pd, _mm512_set1_pd, masked: _mm512_mask_xor_pd);
    }
);

/// Specialised transposes between records of `K` values and lanes, for the record sizes the
/// kernels use most (`K` = 1, 3, 4, 7, 9; in `f64` 1, 4, 7, 9). `load` returns `None` (and `store` false) for other `K`
/// or too short a slice; the caller then goes lane by lane.
trait Aos: Lanes {
    fn load<const K: usize>(src: &[Self::Elem]) -> Option<[Self; K]>;
    /// `plain`: with the plain store intrinsics, which the compiler may merge or elide (for a
    /// stack buffer read right back), else as written.
    fn store<const K: usize>(v: &[Self; K], dst: &mut [Self::Elem], plain: bool) -> bool;
}

mod aos {
    use super::*;

    /// # Safety
    /// SSE (and AVX for the 256-bit version) must be available.
    ///
    /// `[a, b, c, d]` (four rows of four) transposed, in the lanes of 128-bit vectors (and in
    /// each 128-bit half of 256-bit vectors).
    #[inline(always)]
    pub(super) unsafe fn transpose4_ps(r: [__m128; 4]) -> [__m128; 4] {
        // SAFETY: the caller guarantees the instructions are available.
        unsafe {
            let t0 = _mm_unpacklo_ps(r[0], r[1]);
            let t1 = _mm_unpacklo_ps(r[2], r[3]);
            let t2 = _mm_unpackhi_ps(r[0], r[1]);
            let t3 = _mm_unpackhi_ps(r[2], r[3]);
            [
                _mm_movelh_ps(t0, t1),
                _mm_movehl_ps(t1, t0),
                _mm_movelh_ps(t2, t3),
                _mm_movehl_ps(t3, t2),
            ]
        }
    }

    /// The last row of [`transpose4_ps`] (lane 3 of each input), in three shuffles.
    ///
    /// # Safety
    /// SSE must be available.
    #[inline(always)]
    pub(super) unsafe fn last_of4_ps(r: [__m128; 4]) -> __m128 {
        // SAFETY: the caller guarantees the instructions are available.
        unsafe { _mm_movehl_ps(_mm_unpackhi_ps(r[2], r[3]), _mm_unpackhi_ps(r[0], r[1])) }
    }

    /// As [`last_of4_ps`], in each 128-bit half (AVX), in `vshufps` only: in-lane `vshufps`
    /// issues on two ports here where `vunpck*` has one (`benches/ports.c`).
    ///
    /// # Safety
    /// AVX must be available.
    #[inline(always)]
    pub(super) unsafe fn last_of4_ps256(r: [__m256; 4]) -> __m256 {
        // SAFETY: the caller guarantees the instructions are available.
        unsafe {
            _mm256_shuffle_ps::<0b10_00_10_00>(
                _mm256_shuffle_ps::<0b11_11_11_11>(r[0], r[1]),
                _mm256_shuffle_ps::<0b11_11_11_11>(r[2], r[3]),
            )
        }
    }

    /// As [`transpose4_ps`], in each 128-bit half (AVX), in eight `vshufps` (pairs of values
    /// first, then every other one), for the reason of [`last_of4_ps256`].
    #[inline(always)]
    pub(super) unsafe fn transpose4_ps256(r: [__m256; 4]) -> [__m256; 4] {
        // SAFETY: the caller guarantees the instructions are available.
        unsafe {
            let t0 = _mm256_shuffle_ps::<0b01_00_01_00>(r[0], r[1]);
            let t1 = _mm256_shuffle_ps::<0b11_10_11_10>(r[0], r[1]);
            let t2 = _mm256_shuffle_ps::<0b01_00_01_00>(r[2], r[3]);
            let t3 = _mm256_shuffle_ps::<0b11_10_11_10>(r[2], r[3]);
            [
                _mm256_shuffle_ps::<0b10_00_10_00>(t0, t2),
                _mm256_shuffle_ps::<0b11_01_11_01>(t0, t2),
                _mm256_shuffle_ps::<0b10_00_10_00>(t1, t3),
                _mm256_shuffle_ps::<0b11_01_11_01>(t1, t3),
            ]
        }
    }

    /// Three channels from four records of three (`[x0 y0 z0 x1] [y1 z1 x2 y2] [z2 x3 y3 z3]`),
    /// in the lanes of 128-bit vectors or each 128-bit half of 256-bit ones; `$s` is the
    /// shuffle (`_mm_shuffle_ps` / `_mm256_shuffle_ps`).
    macro_rules! deinterleave3 {
        ($s:ident, $a:expr, $b:expr, $c:expr) => {{
            let (a, b, c) = ($a, $b, $c);
            let x = $s::<0b10_00_11_00>(a, $s::<0b01_01_10_10>(b, c));
            let y = $s::<0b10_00_10_00>($s::<0b00_00_01_01>(a, b), $s::<0b10_10_11_11>(b, c));
            let z = $s::<0b10_00_10_00>($s::<0b01_01_10_10>(a, b), $s::<0b11_11_00_00>(c, c));
            [x, y, z]
        }};
    }
    pub(super) use deinterleave3;

    /// The inverse of [`deinterleave3`]: four records of three from three channels.
    macro_rules! interleave3 {
        ($s:ident, $lo:ident, $hi:ident, $x:expr, $y:expr, $z:expr) => {{
            let (x, y, z) = ($x, $y, $z);
            let a = $s::<0b10_00_01_00>($lo(x, y), $s::<0b01_01_00_00>(z, x));
            let b = $s::<0b01_00_10_00>($s::<0b01_01_01_01>(y, z), $hi(x, y));
            let c = $s::<0b10_00_10_00>($s::<0b11_11_10_10>(z, x), $s::<0b11_11_11_11>(y, z));
            [a, b, c]
        }};
    }
    pub(super) use interleave3;

    /// For odd `K`, the last channel of `LANES` records of `K` values, read lane by lane (the
    /// pair transposes of the `f64` lanes cover channels two at a time).
    #[inline(always)]
    pub(super) fn load_odd_channel<L: Lanes, const K: usize>(src: &[L::Elem], out: &mut [L; K]) {
        if K % 2 == 1 {
            let c = K - 1;
            out[c] = L::from_fn(|i| {
                src.get(i * K + c)
                    .copied()
                    .unwrap_or(<L::Elem as crate::math::Float>::ZERO)
            });
        }
    }

    /// For odd `K`, the last channel of `v` written lane by lane into `LANES` records of `K`
    /// values (the inverse of [`load_odd_channel`]).
    #[inline(always)]
    pub(super) fn store_odd_channel<L: Lanes, const K: usize>(v: &[L; K], dst: &mut [L::Elem]) {
        if K % 2 == 1 {
            let c = K - 1;
            let last = v[c % K];
            for i in 0..L::LANES {
                if let Some(d) = dst.get_mut(i * K + c) {
                    *d = last.lane(i);
                }
            }
        }
    }

    /// `[v[c % N]]` as an array of `K` (for `K == N`, the identity; the modulo keeps the
    /// indexing panic-free for the other `K`, where it is never called).
    #[inline(always)]
    pub(super) fn resize<T: Copy, const N: usize, const K: usize>(v: [T; N]) -> [T; K] {
        core::array::from_fn(|c| v[c % N])
    }
}

impl Aos for F32x4 {
    #[inline(always)]
    fn load<const K: usize>(src: &[f32]) -> Option<[F32x4; K]> {
        let p = src.as_ptr();
        match K {
            1 if src.len() >= 4 => {
                // SAFETY: 4 values are readable at `p`.
                Some(aos::resize([F32x4(unsafe { _mm_loadu_ps(p) })]))
            }
            4 if src.len() >= 16 => {
                // SAFETY: 16 values are readable at `p`.
                let r = unsafe { [0, 4, 8, 12].map(|o| _mm_loadu_ps(p.add(o))) };
                // SAFETY: SSE2 only.
                let t = unsafe { aos::transpose4_ps(r) };
                Some(aos::resize(t.map(F32x4)))
            }
            3 if src.len() >= 12 => {
                // SAFETY: 12 values are readable at `p`; SSE2 only.
                let t = unsafe {
                    let r = [0, 4, 8].map(|o| _mm_loadu_ps(p.add(o)));
                    aos::deinterleave3!(_mm_shuffle_ps, r[0], r[1], r[2])
                };
                Some(aos::resize(t.map(F32x4)))
            }
            7 if src.len() >= 28 => {
                // Values 0..4 and 3..7 of each record, each set transposed (value 3 twice).
                // SAFETY: the highest value read is at 7·3 + 3 + 3 = 27 < 28; SSE2 only.
                let (a, b) = unsafe {
                    let lo = [0, 7, 14, 21].map(|o| _mm_loadu_ps(p.add(o)));
                    let hi = [3, 10, 17, 24].map(|o| _mm_loadu_ps(p.add(o)));
                    (aos::transpose4_ps(lo), aos::transpose4_ps(hi))
                };
                let all = [a[0], a[1], a[2], a[3], b[1], b[2], b[3]].map(F32x4);
                Some(aos::resize(all))
            }
            9 if src.len() >= 36 => {
                // SAFETY: the highest value read is at 9·3 + 4 + 3 = 34 < 36.
                let lo = unsafe { [0, 9, 18, 27].map(|o| _mm_loadu_ps(p.add(o))) };
                let hi = unsafe { [4, 13, 22, 31].map(|o| _mm_loadu_ps(p.add(o))) };
                // Channel 8: the last lane of the values 5..9 of each record.
                // SAFETY: the highest value read is at 9·3 + 5 + 3 = 35 < 36.
                let tail = unsafe { [5, 14, 23, 32].map(|o| _mm_loadu_ps(p.add(o))) };
                // SAFETY: SSE2 only.
                let (a, b) = unsafe { (aos::transpose4_ps(lo), aos::transpose4_ps(hi)) };
                // SAFETY: SSE2 only.
                let last = F32x4(unsafe { aos::last_of4_ps(tail) });
                let all = [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]].map(F32x4);
                Some(core::array::from_fn(
                    |c| if c < 8 { all[c % 8] } else { last },
                ))
            }
            _ => None,
        }
    }

    #[inline(always)]
    fn store<const K: usize>(v: &[F32x4; K], dst: &mut [f32], _plain: bool) -> bool {
        let p = dst.as_mut_ptr();
        match K {
            1 if dst.len() >= 4 => {
                // SAFETY: 4 values are writable at `p`.
                unsafe { _mm_storeu_ps(p, v[0].0) };
                true
            }
            4 if dst.len() >= 16 => {
                // SAFETY: SSE2 only.
                let r = unsafe { aos::transpose4_ps([v[0].0, v[1 % K].0, v[2 % K].0, v[3 % K].0]) };
                for (o, x) in [0, 4, 8, 12].into_iter().zip(r) {
                    // SAFETY: the highest value written is at 12 + 3 < 16.
                    unsafe { _mm_storeu_ps(p.add(o), x) };
                }
                true
            }
            3 if dst.len() >= 12 => {
                let ch = |c: usize| v[c % K].0;
                // SAFETY: 12 values are writable at `p`; SSE2 only.
                unsafe {
                    let r = aos::interleave3!(
                        _mm_shuffle_ps,
                        _mm_unpacklo_ps,
                        _mm_unpackhi_ps,
                        ch(0),
                        ch(1),
                        ch(2)
                    );
                    for (o, x) in [0, 4, 8].into_iter().zip(r) {
                        _mm_storeu_ps(p.add(o), x);
                    }
                }
                true
            }
            7 if dst.len() >= 28 => {
                let ch = |c: usize| v[c % K].0;
                // Values 0..4 and 3..7 of each record (value 3 written twice, the same).
                // SAFETY: SSE2 only.
                let lo = unsafe { aos::transpose4_ps([ch(0), ch(1), ch(2), ch(3)]) };
                let hi = unsafe { aos::transpose4_ps([ch(3), ch(4), ch(5), ch(6)]) };
                for e in 0..4 {
                    // SAFETY: the highest value written is at 7·3 + 3 + 3 = 27 < 28.
                    unsafe {
                        _mm_storeu_ps(p.add(7 * e), lo[e]);
                        _mm_storeu_ps(p.add(7 * e + 3), hi[e]);
                    }
                }
                true
            }
            9 if dst.len() >= 36 => {
                let ch = |c: usize| v[c % K].0;
                // SAFETY: SSE2 only.
                let lo = unsafe { aos::transpose4_ps([ch(0), ch(1), ch(2), ch(3)]) };
                let hi = unsafe { aos::transpose4_ps([ch(4), ch(5), ch(6), ch(7)]) };
                for e in 0..4 {
                    // SAFETY: the highest value written is at 9·3 + 4 + 3 = 34 < 36.
                    unsafe {
                        _mm_storeu_ps(p.add(9 * e), lo[e]);
                        _mm_storeu_ps(p.add(9 * e + 4), hi[e]);
                    }
                }
                let last = v[8 % K];
                for e in 0..4 {
                    if let Some(d) = dst.get_mut(9 * e + 8) {
                        *d = last.lane(e);
                    }
                }
                true
            }
            _ => false,
        }
    }
}

/// Stores the low half of `x` at `lo` and the high half at `hi` (four `f32` each), as two
/// plain 16-byte stores that the compiler keeps as they are: left to itself, LLVM merges the
/// halves of neighbouring rows into 32-byte stores, at a `vinsertf128` and a `vperm2f128` per
/// pair — two shuffle-port µops where `vmovups xmm` and `vextractf128` to memory take none, and
/// the shuffle port is what bounds the AoS kernels (benches/README.md).
///
/// # Safety
/// 16 bytes must be writable at `lo` and at `hi`; AVX must be available.
#[inline]
#[target_feature(enable = "avx")]
unsafe fn store_halves(lo: *mut f32, hi: *mut f32, x: __m256) {
    // SAFETY: the caller's guarantees; the asm writes exactly those 32 bytes.
    unsafe {
        core::arch::asm!(
            "vmovups xmmword ptr [{lo}], {x:x}",
            "vextractf128 xmmword ptr [{hi}], {x}, 1",
            lo = in(reg) lo,
            hi = in(reg) hi,
            x = in(ymm_reg) x,
            options(nostack, preserves_flags),
        );
    }
}

impl Aos for F32x8 {
    #[inline(always)]
    fn load<const K: usize>(src: &[f32]) -> Option<[F32x8; K]> {
        let p = src.as_ptr();
        // Rows `e` (low half) and `e + 4` (high half) of four values each, at offset `o`.
        // SAFETY (callers): `o + 4·(e + 4)·stride`... see each use.
        let pair = |o: usize, stride: usize, e: usize| unsafe {
            _mm256_insertf128_ps::<1>(
                _mm256_castps128_ps256(_mm_loadu_ps(p.add(o + stride * e))),
                _mm_loadu_ps(p.add(o + stride * (e + 4))),
            )
        };
        match K {
            1 if src.len() >= 8 => {
                // SAFETY: 8 values are readable at `p`; AVX enabled (module documentation).
                Some(aos::resize([F32x8(unsafe { _mm256_loadu_ps(p) })]))
            }
            4 if src.len() >= 32 => {
                // The highest value read is at 4·7 + 3 = 31 < 32.
                let r = [0, 1, 2, 3].map(|e| pair(0, 4, e));
                // SAFETY: AVX enabled.
                let t = unsafe { aos::transpose4_ps256(r) };
                Some(aos::resize(t.map(F32x8)))
            }
            3 if src.len() >= 24 => {
                // Records 0..4 in the low halves, 4..8 in the high halves; the highest value
                // read is at 12 + 8 + 3 = 23 < 24.
                let r = [0, 4, 8].map(|o| pair(o, 3, 0));
                // SAFETY: AVX enabled.
                let t = unsafe { aos::deinterleave3!(_mm256_shuffle_ps, r[0], r[1], r[2]) };
                Some(aos::resize(t.map(F32x8)))
            }
            7 if src.len() >= 56 => {
                // Values 0..4 and 3..7 of each record, each set transposed (value 3 twice);
                // the highest value read is at 7·7 + 3 + 3 = 55 < 56.
                let lo = [0, 1, 2, 3].map(|e| pair(0, 7, e));
                let hi = [0, 1, 2, 3].map(|e| pair(3, 7, e));
                // SAFETY: AVX enabled.
                let (a, b) = unsafe { (aos::transpose4_ps256(lo), aos::transpose4_ps256(hi)) };
                let all = [a[0], a[1], a[2], a[3], b[1], b[2], b[3]].map(F32x8);
                Some(aos::resize(all))
            }
            9 if src.len() >= 72 => {
                // The highest value read is at 9·7 + 4 + 3 = 70 < 72.
                let lo = [0, 1, 2, 3].map(|e| pair(0, 9, e));
                let hi = [0, 1, 2, 3].map(|e| pair(4, 9, e));
                // Channel 8: the last lane of the values 5..9 of each record (the highest
                // value read is at 9·7 + 5 + 3 = 71 < 72).
                let tail = [0, 1, 2, 3].map(|e| pair(5, 9, e));
                // SAFETY: AVX enabled.
                let (a, b) = unsafe { (aos::transpose4_ps256(lo), aos::transpose4_ps256(hi)) };
                // SAFETY: AVX enabled.
                let last = F32x8(unsafe { aos::last_of4_ps256(tail) });
                let all = [a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]].map(F32x8);
                Some(core::array::from_fn(
                    |c| if c < 8 { all[c % 8] } else { last },
                ))
            }
            _ => None,
        }
    }

    #[inline(always)]
    fn store<const K: usize>(v: &[F32x8; K], dst: &mut [f32], plain: bool) -> bool {
        let p = dst.as_mut_ptr();
        // Writes the two halves of `x` as rows `e` and `e + 4` at offset `o`.
        let put = |o: usize, stride: usize, e: usize, x: __m256| unsafe {
            let (lo, hi) = (p.add(o + stride * e), p.add(o + stride * (e + 4)));
            if plain {
                _mm_storeu_ps(lo, _mm256_castps256_ps128(x));
                _mm_storeu_ps(hi, _mm256_extractf128_ps::<1>(x));
            } else {
                store_halves(lo, hi, x);
            }
        };
        let ch = |c: usize| v[c % K].0;
        match K {
            1 if dst.len() >= 8 => {
                // SAFETY: 8 values are writable at `p`; AVX enabled.
                unsafe { _mm256_storeu_ps(p, v[0].0) };
                true
            }
            4 if dst.len() >= 32 => {
                // SAFETY: AVX enabled.
                let r = unsafe { aos::transpose4_ps256([ch(0), ch(1), ch(2), ch(3)]) };
                // The highest value written is at 4·7 + 3 = 31 < 32.
                for (e, x) in r.into_iter().enumerate() {
                    put(0, 4, e, x);
                }
                true
            }
            3 if dst.len() >= 24 => {
                // SAFETY: AVX enabled.
                let r = unsafe {
                    aos::interleave3!(
                        _mm256_shuffle_ps,
                        _mm256_unpacklo_ps,
                        _mm256_unpackhi_ps,
                        ch(0),
                        ch(1),
                        ch(2)
                    )
                };
                // The highest value written is at 12 + 8 + 3 = 23 < 24.
                for (o, x) in [0, 4, 8].into_iter().zip(r) {
                    put(o, 3, 0, x);
                }
                true
            }
            7 if dst.len() >= 56 => {
                // Values 0..4 and 3..7 of each record (value 3 written twice, the same).
                // SAFETY: AVX enabled.
                let lo = unsafe { aos::transpose4_ps256([ch(0), ch(1), ch(2), ch(3)]) };
                let hi = unsafe { aos::transpose4_ps256([ch(3), ch(4), ch(5), ch(6)]) };
                // The highest value written is at 7·7 + 3 + 3 = 55 < 56.
                for e in 0..4 {
                    put(0, 7, e, lo[e]);
                    put(3, 7, e, hi[e]);
                }
                true
            }
            9 if dst.len() >= 72 => {
                // SAFETY: AVX enabled.
                let lo = unsafe { aos::transpose4_ps256([ch(0), ch(1), ch(2), ch(3)]) };
                let hi = unsafe { aos::transpose4_ps256([ch(4), ch(5), ch(6), ch(7)]) };
                // The highest value written is at 9·7 + 4 + 3 = 70 < 72.
                for e in 0..4 {
                    put(0, 9, e, lo[e]);
                    put(4, 9, e, hi[e]);
                }
                // The ninth values through a stack buffer, read back as plain 4-byte loads
                // (volatile, else the compiler turns them into `vextractps`, a shuffle-port µop
                // each).
                let mut last = [0.0f32; 8];
                // SAFETY: `last` has room for 8 values; AVX enabled.
                unsafe { _mm256_storeu_ps(last.as_mut_ptr(), ch(8)) };
                for (e, x) in last.iter().enumerate() {
                    if let Some(d) = dst.get_mut(9 * e + 8) {
                        // SAFETY: `x` is a valid, aligned reference to an initialised `f32`.
                        *d = unsafe { core::ptr::read_volatile(x) };
                    }
                }
                true
            }
            _ => false,
        }
    }
}

impl Aos for F64x2 {
    #[inline(always)]
    fn load<const K: usize>(src: &[f64]) -> Option<[F64x2; K]> {
        let p = src.as_ptr();
        match K {
            1 if src.len() >= 2 => {
                // SAFETY: 2 values are readable at `p`.
                Some(aos::resize([F64x2(unsafe { _mm_loadu_pd(p) })]))
            }
            // Pairs of channels (2c, 2c + 1) of records 0 and 1, one unpack each.
            4 | 7 | 9 if src.len() >= 2 * K => {
                let mut out = [F64x2::splat(0.0); K];
                for c in 0..K / 2 {
                    // SAFETY: the highest value read is at K + 2c + 1 < 2K.
                    let (a, b) =
                        unsafe { (_mm_loadu_pd(p.add(2 * c)), _mm_loadu_pd(p.add(K + 2 * c))) };
                    if let Some(o) = out.get_mut(2 * c..2 * c + 2) {
                        o[0] = F64x2(unsafe { _mm_unpacklo_pd(a, b) });
                        o[1] = F64x2(unsafe { _mm_unpackhi_pd(a, b) });
                    }
                }
                aos::load_odd_channel(src, &mut out);
                Some(out)
            }
            _ => None,
        }
    }

    #[inline(always)]
    fn store<const K: usize>(v: &[F64x2; K], dst: &mut [f64], _plain: bool) -> bool {
        let p = dst.as_mut_ptr();
        match K {
            1 if dst.len() >= 2 => {
                // SAFETY: 2 values are writable at `p`.
                unsafe { _mm_storeu_pd(p, v[0].0) };
                true
            }
            4 | 7 | 9 if dst.len() >= 2 * K => {
                for c in 0..K / 2 {
                    let (x, y) = (v[(2 * c) % K].0, v[(2 * c + 1) % K].0);
                    // SAFETY: the highest value written is at K + 2c + 1 < 2K.
                    unsafe {
                        _mm_storeu_pd(p.add(2 * c), _mm_unpacklo_pd(x, y));
                        _mm_storeu_pd(p.add(K + 2 * c), _mm_unpackhi_pd(x, y));
                    }
                }
                aos::store_odd_channel(v, dst);
                true
            }
            _ => false,
        }
    }
}

impl Aos for F64x4 {
    #[inline(always)]
    fn load<const K: usize>(src: &[f64]) -> Option<[F64x4; K]> {
        let p = src.as_ptr();
        // Two values of record `e` (low half) and `e + 2` (high half), at offset `o`.
        let pair = |o: usize, e: usize| unsafe {
            _mm256_insertf128_pd::<1>(
                _mm256_castpd128_pd256(_mm_loadu_pd(p.add(o + K * e))),
                _mm_loadu_pd(p.add(o + K * (e + 2))),
            )
        };
        match K {
            1 if src.len() >= 4 => {
                // SAFETY: 4 values are readable at `p`; AVX enabled.
                Some(aos::resize([F64x4(unsafe { _mm256_loadu_pd(p) })]))
            }
            4 | 7 | 9 if src.len() >= 4 * K => {
                let mut out = [F64x4::splat(0.0); K];
                for c in 0..K / 2 {
                    // The highest value read is at 2c + 3K + 1 < 4K.
                    let (a, b) = (pair(2 * c, 0), pair(2 * c, 1));
                    if let Some(o) = out.get_mut(2 * c..2 * c + 2) {
                        // SAFETY: AVX enabled.
                        o[0] = F64x4(unsafe { _mm256_unpacklo_pd(a, b) });
                        o[1] = F64x4(unsafe { _mm256_unpackhi_pd(a, b) });
                    }
                }
                aos::load_odd_channel(src, &mut out);
                Some(out)
            }
            _ => None,
        }
    }

    #[inline(always)]
    fn store<const K: usize>(v: &[F64x4; K], dst: &mut [f64], _plain: bool) -> bool {
        let p = dst.as_mut_ptr();
        match K {
            1 if dst.len() >= 4 => {
                // SAFETY: 4 values are writable at `p`; AVX enabled.
                unsafe { _mm256_storeu_pd(p, v[0].0) };
                true
            }
            4 | 7 | 9 if dst.len() >= 4 * K => {
                for c in 0..K / 2 {
                    let (x, y) = (v[(2 * c) % K].0, v[(2 * c + 1) % K].0);
                    // SAFETY: AVX enabled; the highest value written is at 2c + 3K + 1 < 4K.
                    unsafe {
                        let lo = _mm256_unpacklo_pd(x, y); // records 0 | 2
                        let hi = _mm256_unpackhi_pd(x, y); // records 1 | 3
                        _mm_storeu_pd(p.add(2 * c), _mm256_castpd256_pd128(lo));
                        _mm_storeu_pd(p.add(2 * c + 2 * K), _mm256_extractf128_pd::<1>(lo));
                        _mm_storeu_pd(p.add(2 * c + K), _mm256_castpd256_pd128(hi));
                        _mm_storeu_pd(p.add(2 * c + 3 * K), _mm256_extractf128_pd::<1>(hi));
                    }
                }
                aos::store_odd_channel(v, dst);
                true
            }
            _ => false,
        }
    }
}

/// Index vectors of `vpermt2ps`/`vpermt2pd` (lane `i` takes lane `idx[i] mod L` of the first
/// source, or of the second when `idx[i] & L`) for the 512-bit transposes of `L` lanes (16 or 8),
/// computed here from the layout rather than written out. Records of 3 values fold the three
/// source vectors in two steps (the values from the first two, then the rest from the third);
/// records of 4 use a tree (pairs of channels first).
mod perm {
    /// What a transpose step computes.
    #[derive(Clone, Copy)]
    pub(super) enum Step {
        /// Records of 3 in, channel `c`: step 1 (from vectors 0 and 1) or 2 (vector 2).
        Load3(usize, u8),
        /// Channels in, records of 3 out, vector `j`: step 1 (channels 0, 1) or 2 (channel 2).
        Store3(usize, u8),
        /// Records of 4 in: step 1 (`c` = 0: channels 0, 1; 2: channels 2, 3) from two
        /// vectors of records.
        Load4Pairs(usize),
        /// Records of 4 in: step 2, the low (`h` = 0) or high halves of two pair vectors.
        Load4Halves(usize),
        /// Records of 4 out: step 1, pairs of channels, records of the low or high half.
        Store4Pairs(usize),
        /// Records of 4 out: step 2, vector `j` (0, 1) of records from two pair vectors.
        Store4Records(usize),
    }

    /// The index vector of `step` for `L` lanes (the first `L` entries).
    pub(super) const fn index(l: usize, step: Step) -> [i32; 16] {
        let mut v = [0i32; 16];
        let mut i = 0;
        while i < l {
            v[i] = match step {
                Step::Load3(c, 1) => {
                    let f = 3 * i + c;
                    if f < 2 * l {
                        f
                    } else {
                        0
                    }
                }
                Step::Load3(c, _) => {
                    let f = 3 * i + c;
                    // Lane f − 2L of the third vector: index L + (f − 2L).
                    if f < 2 * l {
                        i
                    } else {
                        f - l
                    }
                }
                Step::Store3(j, 1) => {
                    let f = l * j + i;
                    match f % 3 {
                        0 => f / 3,
                        1 => l + f / 3,
                        _ => 0,
                    }
                }
                Step::Store3(j, _) => {
                    let f = l * j + i;
                    if f % 3 == 2 {
                        l + f / 3
                    } else {
                        i
                    }
                }
                Step::Load4Pairs(c) => 4 * (i % (l / 2)) + c + i / (l / 2),
                Step::Load4Halves(h) => {
                    let half = l / 2;
                    if i < half {
                        h * half + i
                    } else {
                        l + h * half + i - half
                    }
                }
                Step::Store4Pairs(h) => (i % 2) * l + h * (l / 2) + i / 2,
                Step::Store4Records(j) => {
                    let ch = i % 4;
                    (ch / 2) * l + 2 * (i / 4 + j * (l / 4)) + ch % 2
                }
            } as i32;
            i += 1;
        }
        v
    }

    /// [`index`] for the 16 lanes of `vpermt2ps`.
    pub(super) const fn index32(step: Step) -> [i32; 16] {
        index(16, step)
    }

    /// [`index`] widened to the 8 lanes (64-bit) of `vpermt2pd`.
    pub(super) const fn index64(step: Step) -> [i64; 8] {
        let v = index(8, step);
        let mut w = [0i64; 8];
        let mut i = 0;
        while i < 8 {
            w[i] = v[i] as i64;
            i += 1;
        }
        w
    }
}

/// The 512-bit transposes: records of 1, 3 and 4 values by two-source permutes
/// (`vpermt2ps`/`vpermt2pd`, two per channel), records of 9 `f32` written by `$store9`, and
/// the other cases as two 256-bit halves (records `0..LANES/2` and the rest) through the AVX2
/// transposes, whose shuffles cost no more than 512-bit ones (one port for both).
macro_rules! aos512 {
    ($t:ident($reg:ty), $half:ident, $elem:ty, $n:expr, $idx:path, $permute:ident,
     $ld:ident, $st:ident, $lo:path, $hi:path, $join:ident, $store9:path) => {
        impl Aos for $t {
            #[inline(always)]
            fn load<const K: usize>(src: &[$elem]) -> Option<[$t; K]> {
                use perm::Step::*;
                if src.len() < $n * K {
                    return None;
                }
                let p = src.as_ptr();
                // SAFETY: `K·LANES` values are readable at `p` (checked); AVX-512 enabled
                // (module documentation).
                unsafe {
                    // (Macros, not closures: a closure is compiled without the backend's
                    // features, and the intrinsics in it would stay calls.)
                    macro_rules! v {
                        ($j:expr) => {
                            $t($ld(p.add($n * $j)))
                        };
                    }
                    macro_rules! pm {
                        ($a:expr, $step:expr, $b:expr) => {
                            $t($permute(
                                $a.0,
                                _mm512_loadu_si512(const { $idx($step) }.as_ptr().cast()),
                                $b.0,
                            ))
                        };
                    }
                    match K {
                        1 => return Some(aos::resize([v!(0)])),
                        3 => {
                            let (a, b, c) = (v!(0), v!(1), v!(2));
                            return Some(aos::resize([
                                pm!(pm!(a, Load3(0, 1), b), Load3(0, 2), c),
                                pm!(pm!(a, Load3(1, 1), b), Load3(1, 2), c),
                                pm!(pm!(a, Load3(2, 1), b), Load3(2, 2), c),
                            ]));
                        }
                        4 => {
                            let (a, b, c, d) = (v!(0), v!(1), v!(2), v!(3));
                            let (xy0, zw0) = (pm!(a, Load4Pairs(0), b), pm!(a, Load4Pairs(2), b));
                            let (xy1, zw1) = (pm!(c, Load4Pairs(0), d), pm!(c, Load4Pairs(2), d));
                            return Some(aos::resize([
                                pm!(xy0, Load4Halves(0), xy1),
                                pm!(xy0, Load4Halves(1), xy1),
                                pm!(zw0, Load4Halves(0), zw1),
                                pm!(zw0, Load4Halves(1), zw1),
                            ]));
                        }
                        _ => {}
                    }
                }
                let lo = <$half as Aos>::load::<K>(src.get(..$n / 2 * K)?)?;
                let hi = <$half as Aos>::load::<K>(src.get($n / 2 * K..$n * K)?)?;
                let mut out = [<$t as Lanes>::splat(0.0); K];
                for c in 0..K {
                    // SAFETY: AVX-512 enabled.
                    out[c] = $t(unsafe { $join!(lo[c].0, hi[c].0) });
                }
                Some(out)
            }

            #[inline(always)]
            fn store<const K: usize>(v: &[$t; K], dst: &mut [$elem], plain: bool) -> bool {
                use perm::Step::*;
                if dst.len() < $n * K {
                    return false;
                }
                let p = dst.as_mut_ptr();
                let ch = |c: usize| v[c % K];
                // SAFETY: `K·LANES` values are writable at `p` (checked); AVX-512 enabled.
                unsafe {
                    macro_rules! put {
                        ($j:expr, $x:expr) => {
                            $st(p.add($n * $j), $x.0)
                        };
                    }
                    macro_rules! pm {
                        ($a:expr, $step:expr, $b:expr) => {
                            $t($permute(
                                $a.0,
                                _mm512_loadu_si512(const { $idx($step) }.as_ptr().cast()),
                                $b.0,
                            ))
                        };
                    }
                    match K {
                        1 => {
                            put!(0, ch(0));
                            return true;
                        }
                        3 => {
                            let (x, y, z) = (ch(0), ch(1), ch(2));
                            put!(0, pm!(pm!(x, Store3(0, 1), y), Store3(0, 2), z));
                            put!(1, pm!(pm!(x, Store3(1, 1), y), Store3(1, 2), z));
                            put!(2, pm!(pm!(x, Store3(2, 1), y), Store3(2, 2), z));
                            return true;
                        }
                        4 => {
                            let xy0 = pm!(ch(0), Store4Pairs(0), ch(1));
                            let xy1 = pm!(ch(0), Store4Pairs(1), ch(1));
                            let zw0 = pm!(ch(2), Store4Pairs(0), ch(3));
                            let zw1 = pm!(ch(2), Store4Pairs(1), ch(3));
                            put!(0, pm!(xy0, Store4Records(0), zw0));
                            put!(1, pm!(xy0, Store4Records(1), zw0));
                            put!(2, pm!(xy1, Store4Records(0), zw1));
                            put!(3, pm!(xy1, Store4Records(1), zw1));
                            return true;
                        }
                        // Not into the streaming stores' stack buffer: its 16-byte reads would
                        // straddle the 32-byte stores, which the core cannot forward.
                        9 if !plain && $store9(v, p) => return true,
                        _ => {}
                    }
                }
                let (a, b) = dst.split_at_mut($n / 2 * K);
                let mut lo = [<$half as Lanes>::splat(0.0); K];
                let mut hi = lo;
                for c in 0..K {
                    // SAFETY: AVX-512 enabled.
                    (lo[c], hi[c]) = unsafe { ($half($lo(v[c].0)), $half($hi(v[c].0))) };
                }
                <$half as Aos>::store::<K>(&lo, a, plain)
                    && <$half as Aos>::store::<K>(&hi, b, plain)
            }
        }
    };
}

/// Sixteen records of 9 values from 9 channels (`K` = 9; false, and nothing written, for any
/// other `K`): in-lane 4×4 transposes of channels 0–3 and 4–7 (records `4L + j` in 128-bit lane
/// `L` of vector `j`), one `vpermt2ps` per pair of records joining their two halves into 8
/// values, stored with one 32-byte store per record, and the ninth values through a stack
/// buffer (24 shuffle-port µops and 32 stores per 16 records, against 2 × 25 of the AVX2
/// halves).
///
/// # Safety
/// AVX-512 F and DQ must be available; `16·9` values must be writable at `p`.
#[inline(always)]
unsafe fn store9_ps<const K: usize>(v: &[F32x16; K], p: *mut f32) -> bool {
    if K != 9 {
        return false;
    }
    let ch = |c: usize| v[c % K].0;
    /// Lanes 0 and 1 of `t` and `u` interleaved, then lanes 2 and 3: `[t₀ u₀ | t₁ u₁]` and
    /// `[t₂ u₂ | t₃ u₃]` (128-bit lanes).
    const FIRST: [i32; 16] = [0, 1, 2, 3, 16, 17, 18, 19, 4, 5, 6, 7, 20, 21, 22, 23];
    const SECOND: [i32; 16] = [8, 9, 10, 11, 24, 25, 26, 27, 12, 13, 14, 15, 28, 29, 30, 31];
    // SAFETY: the caller's guarantees; the highest value written is at 9·15 + 8 < 144.
    unsafe {
        let t = transpose4_ps512([ch(0), ch(1), ch(2), ch(3)]);
        let u = transpose4_ps512([ch(4), ch(5), ch(6), ch(7)]);
        let (first, second) = (
            _mm512_loadu_si512(FIRST.as_ptr().cast()),
            _mm512_loadu_si512(SECOND.as_ptr().cast()),
        );
        for j in 0..4 {
            let a = _mm512_permutex2var_ps(t[j], first, u[j]);
            let b = _mm512_permutex2var_ps(t[j], second, u[j]);
            _mm256_storeu_ps(p.add(9 * j), _mm512_castps512_ps256(a));
            _mm256_storeu_ps(p.add(9 * (4 + j)), _mm512_extractf32x8_ps::<1>(a));
            _mm256_storeu_ps(p.add(9 * (8 + j)), _mm512_castps512_ps256(b));
            _mm256_storeu_ps(p.add(9 * (12 + j)), _mm512_extractf32x8_ps::<1>(b));
        }
        // Read back as plain loads (volatile: else they become `vextractps`, a shuffle each).
        let mut last = [0.0f32; 16];
        _mm512_storeu_ps(last.as_mut_ptr(), ch(8));
        for (r, x) in last.iter().enumerate() {
            *p.add(9 * r + 8) = core::ptr::read_volatile(x);
        }
    }
    true
}

/// No 512-bit special case for records of 9 `f64` (the AVX2 halves serve).
///
/// # Safety
/// None needed: it does nothing.
#[inline(always)]
unsafe fn store9_none<const K: usize>(_v: &[F64x8; K], _p: *mut f64) -> bool {
    false
}

/// As [`aos::transpose4_ps`], in each 128-bit lane of 512-bit vectors.
///
/// # Safety
/// AVX-512 F must be available.
#[inline(always)]
unsafe fn transpose4_ps512(r: [__m512; 4]) -> [__m512; 4] {
    // SAFETY: the caller's guarantee.
    unsafe {
        let t0 = _mm512_unpacklo_ps(r[0], r[1]);
        let t1 = _mm512_unpacklo_ps(r[2], r[3]);
        let t2 = _mm512_unpackhi_ps(r[0], r[1]);
        let t3 = _mm512_unpackhi_ps(r[2], r[3]);
        [
            _mm512_shuffle_ps::<0b01_00_01_00>(t0, t1),
            _mm512_shuffle_ps::<0b11_10_11_10>(t0, t1),
            _mm512_shuffle_ps::<0b01_00_01_00>(t2, t3),
            _mm512_shuffle_ps::<0b11_10_11_10>(t2, t3),
        ]
    }
}

/// The upper 256 bits.
///
/// # Safety
/// AVX-512 DQ must be available.
#[inline(always)]
unsafe fn upper_half_ps(x: __m512) -> __m256 {
    // SAFETY: the caller's guarantee.
    unsafe { _mm512_extractf32x8_ps::<1>(x) }
}

/// The upper 256 bits.
///
/// # Safety
/// AVX-512 F must be available.
#[inline(always)]
unsafe fn upper_half_pd(x: __m512d) -> __m256d {
    // SAFETY: the caller's guarantee.
    unsafe { _mm512_extractf64x4_pd::<1>(x) }
}

/// One 512-bit vector from its lower and upper 256 bits (AVX-512 DQ).
macro_rules! join_ps {
    ($lo:expr, $hi:expr) => {
        _mm512_insertf32x8::<1>(_mm512_castps256_ps512($lo), $hi)
    };
}

/// One 512-bit vector from its lower and upper 256 bits (AVX-512 F).
macro_rules! join_pd {
    ($lo:expr, $hi:expr) => {
        _mm512_insertf64x4::<1>(_mm512_castpd256_pd512($lo), $hi)
    };
}

aos512!(
    F32x16(__m512),
    F32x8,
    f32,
    16,
    perm::index32,
    _mm512_permutex2var_ps,
    _mm512_loadu_ps,
    _mm512_storeu_ps,
    _mm512_castps512_ps256,
    upper_half_ps,
    join_ps,
    store9_ps
);
aos512!(
    F64x8(__m512d),
    F64x4,
    f64,
    8,
    perm::index64,
    _mm512_permutex2var_pd,
    _mm512_loadu_pd,
    _mm512_storeu_pd,
    _mm512_castpd512_pd256,
    upper_half_pd,
    join_pd,
    store9_none
);
