//! aarch64 NEON lanes: `F32x4` and `F64x2` (NEON is part of the aarch64 baseline).
//!
//! The intrinsics are `unsafe` to call only because they are `#[target_feature(enable =
//! "neon")]` functions; NEON is always enabled on aarch64, so every `unsafe` block below is
//! sound for that reason alone (each repeats it briefly). Loads and stores go through raw
//! pointers into local arrays of exactly one vector.
#![allow(unused_unsafe)]

use core::arch::aarch64::*;

use super::vector::simd_lanes;

simd_lanes!(F32x4(float32x4_t), M32x4(uint32x4_t), f32, 4,
    splat: vdupq_n_f32, load: vld1q_f32, store: vst1q_f32,
    add: vaddq_f32, sub: vsubq_f32, mul: vmulq_f32, div: vdivq_f32, neg: vnegq_f32,
    fma: |a, b, c| vfmaq_f32(c, a, b), sqrt: vsqrtq_f32,
    abs: vabsq_f32, min: vminq_f32, max: vmaxq_f32, lt: vcltq_f32, le: vcleq_f32,
    eq: vceqq_f32,
    sign: |a| vcltq_s32(vreinterpretq_s32_f32(a), vdupq_n_s32(0)),
    select: vbslq_f32,
    and: vandq_u32, or: vorrq_u32, not: vmvnq_u32,
    any: |m| vmaxvq_u32(m) != 0,
    bits: |m| {
        let w: [u32; 4] = [1, 2, 4, 8];
        vaddvq_u32(vandq_u32(m, vld1q_u32(w.as_ptr())))
    },
    shl: |a, n: u32| vreinterpretq_f32_u32(vshlq_u32(vreinterpretq_u32_f32(a), vdupq_n_s32(n as i32))),
    extra: {}
);

simd_lanes!(F64x2(float64x2_t), M64x2(uint64x2_t), f64, 2,
    splat: vdupq_n_f64, load: vld1q_f64, store: vst1q_f64,
    add: vaddq_f64, sub: vsubq_f64, mul: vmulq_f64, div: vdivq_f64, neg: vnegq_f64,
    fma: |a, b, c| vfmaq_f64(c, a, b), sqrt: vsqrtq_f64,
    abs: vabsq_f64, min: vminq_f64, max: vmaxq_f64, lt: vcltq_f64, le: vcleq_f64,
    eq: vceqq_f64,
    sign: |a| vcltq_s64(vreinterpretq_s64_f64(a), vdupq_n_s64(0)),
    select: vbslq_f64,
    and: vandq_u64, or: vorrq_u64, not: |m| veorq_u64(m, vdupq_n_u64(!0)),
    any: |m| vmaxvq_u32(vreinterpretq_u32_u64(m)) != 0,
    bits: |m| {
        let w: [u64; 2] = [1, 2];
        vaddvq_u64(vandq_u64(m, vld1q_u64(w.as_ptr()))) as u32
    },
    shl: |a, n: u32| vreinterpretq_f64_u64(vshlq_u64(vreinterpretq_u64_f64(a), vdupq_n_s64(i64::from(n)))),
    extra: {}
);
