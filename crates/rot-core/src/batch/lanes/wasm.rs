//! wasm32 `simd128` lanes: `F32x4` and `F64x2`, compiled when the build enables `simd128`
//! (`-C target-feature=+simd128`), so every instruction used is available wherever this code
//! runs. `simd128` has no fused multiply-add: `mul_add` rounds twice.
//!
//! The only `unsafe` operations are the loads and stores through raw pointers into local
//! arrays of exactly one vector. (The shared operator macros wrap every intrinsic in `unsafe`,
//! needed on the other backends: hence `allow(unused_unsafe)`.)
#![allow(unused_unsafe)]

use core::arch::wasm32::*;

use super::{simd_lanes, Lanes};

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
    any: v128_any_true, bits: |m| u32::from(i32x4_bitmask(m)),
    extra: {}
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
    any: v128_any_true, bits: |m| u32::from(i64x2_bitmask(m)),
    extra: {}
);
