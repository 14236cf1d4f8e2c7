//! aarch64 NEON lanes: `F32x4` and `F64x2` (NEON is part of the aarch64 baseline).
//!
//! The intrinsics are `unsafe` to call only because they are `#[target_feature(enable =
//! "neon")]` functions; NEON is always enabled on aarch64, so every `unsafe` block below is
//! sound for that reason alone (each repeats it briefly). Loads and stores go through raw
//! pointers into local arrays of exactly one vector.
#![allow(unused_unsafe)]

use core::arch::aarch64::*;

use super::{mask_ops, vector_ops, Lanes};
use crate::batch::vmath;

macro_rules! neon_lanes {
    (
        $t:ident, $m:ident, $reg:ty, $mreg:ty, $elem:ty, $n:expr,
        dup: $dup:expr, ld: $ld:expr, st: $st:expr, fma: $fma:expr, sqrt: $sqrt:expr,
        abs: $abs:expr, min: $min:expr, max: $max:expr, lt: $lt:expr, le: $le:expr,
        eq: $eq:expr, sign: $sign:expr, bsl: $bsl:expr, any: $any:expr, bits: $bits:expr
    ) => {
        #[derive(Clone, Copy, Debug)]
        #[repr(transparent)]
        pub(crate) struct $t(pub(crate) $reg);

        #[derive(Clone, Copy, Debug)]
        #[repr(transparent)]
        pub(crate) struct $m(pub(crate) $mreg);

        impl Lanes for $t {
            type Elem = $elem;
            type Mask = $m;
            const LANES: usize = $n;
            #[inline(always)]
            fn splat(x: $elem) -> $t {
                // SAFETY: NEON is always enabled on aarch64.
                $t(unsafe { ($dup)(x) })
            }
            #[inline(always)]
            fn from_fn(f: impl FnMut(usize) -> $elem) -> $t {
                let a: [$elem; $n] = core::array::from_fn(f);
                // SAFETY: `a` holds one vector; NEON is always enabled on aarch64.
                $t(unsafe { ($ld)(a.as_ptr()) })
            }
            #[inline(always)]
            fn lane(self, i: usize) -> $elem {
                let mut a = [0.0; $n];
                // SAFETY: `a` has room for one vector; NEON is always enabled on aarch64.
                unsafe { ($st)(a.as_mut_ptr(), self.0) };
                a[i % $n]
            }
            #[inline(always)]
            fn mul_add(self, b: $t, c: $t) -> $t {
                // SAFETY: NEON is always enabled on aarch64.
                $t(unsafe { ($fma)(c.0, self.0, b.0) })
            }
            #[inline(always)]
            fn sqrt(self) -> $t {
                // SAFETY: NEON is always enabled on aarch64.
                $t(unsafe { ($sqrt)(self.0) })
            }
            #[inline(always)]
            fn abs(self) -> $t {
                // SAFETY: NEON is always enabled on aarch64.
                $t(unsafe { ($abs)(self.0) })
            }
            #[inline(always)]
            fn min(self, o: $t) -> $t {
                // SAFETY: NEON is always enabled on aarch64.
                $t(unsafe { ($min)(self.0, o.0) })
            }
            #[inline(always)]
            fn max(self, o: $t) -> $t {
                // SAFETY: NEON is always enabled on aarch64.
                $t(unsafe { ($max)(self.0, o.0) })
            }
            #[inline(always)]
            fn lt(self, o: $t) -> $m {
                // SAFETY: NEON is always enabled on aarch64.
                $m(unsafe { ($lt)(self.0, o.0) })
            }
            #[inline(always)]
            fn le(self, o: $t) -> $m {
                // SAFETY: NEON is always enabled on aarch64.
                $m(unsafe { ($le)(self.0, o.0) })
            }
            #[inline(always)]
            fn eq(self, o: $t) -> $m {
                // SAFETY: NEON is always enabled on aarch64.
                $m(unsafe { ($eq)(self.0, o.0) })
            }
            #[inline(always)]
            fn sign_negative(self) -> $m {
                // SAFETY: NEON is always enabled on aarch64.
                $m(unsafe { ($sign)(self.0) })
            }
            #[inline(always)]
            fn select(m: $m, a: $t, b: $t) -> $t {
                // SAFETY: NEON is always enabled on aarch64.
                $t(unsafe { ($bsl)(m.0, a.0, b.0) })
            }
            #[inline(always)]
            fn any(m: $m) -> bool {
                // SAFETY: NEON is always enabled on aarch64.
                unsafe { ($any)(m.0) }
            }
            #[inline(always)]
            fn bitmask(m: $m) -> u32 {
                // SAFETY: NEON is always enabled on aarch64.
                unsafe { ($bits)(m.0) }
            }
            #[inline(always)]
            fn sin_cos(self) -> ($t, $t) {
                vmath::sin_cos(self)
            }
            #[inline(always)]
            fn atan2(self, x: $t) -> $t {
                vmath::atan2(self, x)
            }
        }
    };
}

vector_ops!(F32x4, add: vaddq_f32, sub: vsubq_f32, mul: vmulq_f32, div: vdivq_f32,
    neg: vnegq_f32);
mask_ops!(M32x4, and: vandq_u32, or: vorrq_u32, not: vmvnq_u32);
neon_lanes!(F32x4, M32x4, float32x4_t, uint32x4_t, f32, 4,
    dup: vdupq_n_f32, ld: vld1q_f32, st: vst1q_f32, fma: vfmaq_f32, sqrt: vsqrtq_f32,
    abs: vabsq_f32, min: vminq_f32, max: vmaxq_f32, lt: vcltq_f32, le: vcleq_f32,
    eq: vceqq_f32,
    sign: |a| vcltq_s32(vreinterpretq_s32_f32(a), vdupq_n_s32(0)),
    bsl: vbslq_f32,
    any: |m| vmaxvq_u32(m) != 0,
    bits: |m| {
        let w: [u32; 4] = [1, 2, 4, 8];
        vaddvq_u32(vandq_u32(m, vld1q_u32(w.as_ptr())))
    }
);

vector_ops!(F64x2, add: vaddq_f64, sub: vsubq_f64, mul: vmulq_f64, div: vdivq_f64,
    neg: vnegq_f64);
mask_ops!(M64x2, and: vandq_u64, or: vorrq_u64, not: |m| veorq_u64(m, vdupq_n_u64(!0)));
neon_lanes!(F64x2, M64x2, float64x2_t, uint64x2_t, f64, 2,
    dup: vdupq_n_f64, ld: vld1q_f64, st: vst1q_f64, fma: vfmaq_f64, sqrt: vsqrtq_f64,
    abs: vabsq_f64, min: vminq_f64, max: vmaxq_f64, lt: vcltq_f64, le: vcleq_f64,
    eq: vceqq_f64,
    sign: |a| vcltq_s64(vreinterpretq_s64_f64(a), vdupq_n_s64(0)),
    bsl: vbslq_f64,
    any: |m| vmaxvq_u32(vreinterpretq_u32_u64(m)) != 0,
    bits: |m| {
        let w: [u64; 2] = [1, 2];
        vaddvq_u64(vandq_u64(m, vld1q_u64(w.as_ptr()))) as u32
    }
);
