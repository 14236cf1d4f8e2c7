//! wasm32 `simd128` lanes: `F32x4` and `F64x2`, compiled when the build enables `simd128`
//! (`-C target-feature=+simd128`), so every instruction used is available wherever this code
//! runs. `simd128` has no fused multiply-add: `mul_add` rounds twice.
//!
//! The only `unsafe` operations are the loads and stores through raw pointers into local
//! arrays of exactly one vector. (The shared operator macros wrap every intrinsic in `unsafe`,
//! needed on the other backends: hence `allow(unused_unsafe)`.)
#![allow(unused_unsafe)]

use core::arch::wasm32::*;

use super::{mask_ops, vector_ops, Lanes};
use crate::batch::vmath;

macro_rules! wasm_lanes {
    (
        $t:ident, $m:ident, $elem:ty, $n:expr, splat: $splat:expr, add: $add:expr,
        mul: $mul:expr, sqrt: $sqrt:expr, abs: $abs:expr, min: $min:expr, max: $max:expr,
        lt: $lt:expr, le: $le:expr, eq: $eq:expr, sign: $sign:expr, bits: $bits:expr
    ) => {
        #[derive(Clone, Copy, Debug)]
        #[repr(transparent)]
        pub(crate) struct $t(pub(crate) v128);

        #[derive(Clone, Copy, Debug)]
        #[repr(transparent)]
        pub(crate) struct $m(pub(crate) v128);

        mask_ops!($m, and: v128_and, or: v128_or, not: v128_not);

        impl Lanes for $t {
            type Elem = $elem;
            type Mask = $m;
            const LANES: usize = $n;
            #[inline(always)]
            fn splat(x: $elem) -> $t {
                $t(($splat)(x))
            }
            #[inline(always)]
            fn from_fn(f: impl FnMut(usize) -> $elem) -> $t {
                let a: [$elem; $n] = core::array::from_fn(f);
                // SAFETY: `a` holds 16 bytes; `v128_load` needs no alignment.
                $t(unsafe { v128_load(a.as_ptr().cast::<v128>()) })
            }
            #[inline(always)]
            fn lane(self, i: usize) -> $elem {
                let mut a = [0.0; $n];
                // SAFETY: `a` has room for 16 bytes; `v128_store` needs no alignment.
                unsafe { v128_store(a.as_mut_ptr().cast::<v128>(), self.0) };
                a[i % $n]
            }
            #[inline(always)]
            fn mul_add(self, b: $t, c: $t) -> $t {
                $t(($add)(($mul)(self.0, b.0), c.0))
            }
            #[inline(always)]
            fn sqrt(self) -> $t {
                $t(($sqrt)(self.0))
            }
            #[inline(always)]
            fn abs(self) -> $t {
                $t(($abs)(self.0))
            }
            #[inline(always)]
            fn min(self, o: $t) -> $t {
                $t(($min)(self.0, o.0))
            }
            #[inline(always)]
            fn max(self, o: $t) -> $t {
                $t(($max)(self.0, o.0))
            }
            #[inline(always)]
            fn lt(self, o: $t) -> $m {
                $m(($lt)(self.0, o.0))
            }
            #[inline(always)]
            fn le(self, o: $t) -> $m {
                $m(($le)(self.0, o.0))
            }
            #[inline(always)]
            fn eq(self, o: $t) -> $m {
                $m(($eq)(self.0, o.0))
            }
            #[inline(always)]
            fn sign_negative(self) -> $m {
                $m(($sign)(self.0))
            }
            #[inline(always)]
            fn select(m: $m, a: $t, b: $t) -> $t {
                $t(v128_bitselect(a.0, b.0, m.0))
            }
            #[inline(always)]
            fn any(m: $m) -> bool {
                v128_any_true(m.0)
            }
            #[inline(always)]
            fn bitmask(m: $m) -> u32 {
                u32::from(($bits)(m.0))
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

vector_ops!(F32x4, add: f32x4_add, sub: f32x4_sub, mul: f32x4_mul, div: f32x4_div,
    neg: f32x4_neg);
wasm_lanes!(F32x4, M32x4, f32, 4, splat: f32x4_splat, add: f32x4_add, mul: f32x4_mul,
    sqrt: f32x4_sqrt, abs: f32x4_abs, min: f32x4_pmin, max: f32x4_pmax, lt: f32x4_lt,
    le: f32x4_le, eq: f32x4_eq, sign: |a| i32x4_shr(a, 31), bits: i32x4_bitmask);

vector_ops!(F64x2, add: f64x2_add, sub: f64x2_sub, mul: f64x2_mul, div: f64x2_div,
    neg: f64x2_neg);
wasm_lanes!(F64x2, M64x2, f64, 2, splat: f64x2_splat, add: f64x2_add, mul: f64x2_mul,
    sqrt: f64x2_sqrt, abs: f64x2_abs, min: f64x2_pmin, max: f64x2_pmax, lt: f64x2_lt,
    le: f64x2_le, eq: f64x2_eq, sign: |a| i64x2_shr(a, 63), bits: i64x2_bitmask);
