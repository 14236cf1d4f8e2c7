//! SIMD lanes: one small trait ([`Lanes`]) over which every kernel is written once, implemented
//! for the plain scalars (`f32`, `f64`: one lane, used by the per-element API, by `thumbv*` and by
//! wasm without `simd128`) and for each backend's vectors (`x86.rs`: SSE2 and AVX2+FMA;
//! `neon.rs`; `wasm.rs`).
//!
//! A kernel is a generic function `fn k<L: Lanes>(…)` marked `#[inline(always)]`; instantiated
//! with a backend's vector type inside a function compiled for that backend's target features
//! (see `dispatch.rs`), every lane operation inlines to one or a few instructions. This is the
//! scheme of `ultraviolet` and `pulp`: one source, no copies per backend.

use core::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

use crate::math::Float;

#[cfg(target_arch = "aarch64")]
pub(crate) mod neon;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(crate) mod wasm;
#[cfg(target_arch = "x86_64")]
pub(crate) mod x86;

/// The scalar types, with the constants of the vectorised maths (`vmath.rs`; the `sin_cos`
/// ones are unused on targets without SIMD lanes).
#[cfg_attr(
    not(any(
        target_arch = "x86_64",
        target_arch = "aarch64",
        all(target_arch = "wasm32", target_feature = "simd128")
    )),
    allow(dead_code)
)]
pub(crate) trait Elem: Float + Default + core::fmt::Debug + 'static {
    /// `2/π`.
    const FRAC_2_PI: Self;
    /// `π/4 = hi + lo` with `hi` short enough (21 bits in f32, 50 in f64) that `m·hi` is exact
    /// for `m ≤ 4`.
    const FRAC_PI_4_SPLIT: [Self; 2];
    /// `1.5·2^(p−1)` for `p` mantissa bits: `(x + M) − M` rounds `x` to an integer (ties to
    /// even) for `|x| < 2^(p−2)`.
    const ROUND_MAGIC: Self;
    /// Cody-Waite parts of `π/2` (the first two with few enough bits that `k·part` is exact for
    /// `|k| ≤ SINCOS_MAX_K`).
    const PIO2: [Self; 3];
    /// Largest `|x|` the polynomial `sin_cos` reduces (beyond it: the scalar library).
    const SINCOS_LIMIT: Self;
    /// `sin_cos`'s other constants in static memory, `[M, 2/π, −p₁, p₂, −p₃, ½, 1]` (`M` the
    /// `ROUND_MAGIC`, `pᵢ` the `PIO2` parts), for reading through [`Lanes::opaque`].
    const SINCOS_K: &'static [Self; 7];
    /// `atan(t) = t + t³·P(t²)` on `|t| ≤ 1/2`: the coefficients of `P`, lowest first.
    const ATAN: &'static [Self];
    /// `sin(r) = r + r³·P(r²)` on `|r| ≤ π/4`.
    const SIN: &'static [Self];
    /// `cos(r) = 1 − r²/2 + r⁴·Q(r²)` on `|r| ≤ π/4`.
    const COS: &'static [Self];
    /// `sin(r) = r + r³·P(r²)` on `|r| ≤ WIDE_LIMIT` (no reduction needed).
    const SIN_WIDE: &'static [Self];
    /// `cos(r) = 1 − r²/2 + r⁴·Q(r²)` on `|r| ≤ WIDE_LIMIT`.
    const COS_WIDE: &'static [Self];
    /// A little above `π/2`: the end of the interval of `SIN_WIDE` and `COS_WIDE`.
    const WIDE_LIMIT: Self;
    /// Four-term dot products are summed `(x + z) + (y + w)` (glam's SSE2 order for `f32`)
    /// rather than left to right (glam's order for `f64`), so that the lanes agree with glam
    /// to the bit.
    const DOT_PAIRWISE: bool;
    /// A vector type of at least two lanes of this scalar (the baseline SIMD of the target, or
    /// the scalar itself without one), in which the one-lane code evaluates independent
    /// computations at once (slerp's two weights, Euler's three `atan2`).
    type Pair: Lanes<Elem = Self>;
    /// `x` converted from `f64` (rounded).
    fn from_f64(x: f64) -> Self;
}

/// `Elem::SINCOS_K` of a precision, from its other constants.
macro_rules! sincos_k {
    () => {
        &[
            Self::ROUND_MAGIC,
            Self::FRAC_2_PI,
            -Self::PIO2[0],
            Self::PIO2[1],
            -Self::PIO2[2],
            0.5,
            1.0,
        ]
    };
}

// Coefficients: near-minimax fits by `fit.py` (in this folder), error of the approximation
// itself far below half an ulp (atan: 2.4e-10 relative in f32, 2.0e-19 in f64; sin: 3.6e-9,
// 3.4e-18; cos: 9.5e-11, 4.7e-20; on the wide interval, sin: 4.8e-9, 2.2e-19; cos: 3.9e-10,
// 9.0e-21).
#[allow(clippy::excessive_precision)]
impl Elem for f32 {
    const FRAC_2_PI: f32 = core::f32::consts::FRAC_2_PI;
    // The high part is π/4 cut to 21 bits on purpose (not `FRAC_PI_4`).
    #[allow(clippy::approx_constant)]
    const FRAC_PI_4_SPLIT: [f32; 2] = [0.785_398, 1.569_582_4e-7];
    const ROUND_MAGIC: f32 = 12_582_912.0;
    // 12 + 12 bits, then the rest: exact products for |k| ≤ 2^12.
    const PIO2: [f32; 3] = [1.570_800_8, -4.453_584_6e-6, -8.705_516e-10];
    const SINCOS_LIMIT: f32 = 6000.0;
    const SINCOS_K: &'static [f32; 7] = sincos_k!();
    const DOT_PAIRWISE: bool = true;
    type Pair = pair::F32;
    const ATAN: &'static [f32] = &[
        -0.333_333_27,
        0.199_994_99,
        -0.142_722_51,
        0.109_423_676,
        -0.079_891_17,
        0.038_791_852,
    ];
    const SIN: &'static [f32] = &[-0.166_666_55, 0.008_332_178, -1.951_729_8e-4];
    const COS: &'static [f32] = &[0.041_666_646, -0.001_388_736_7, 2.443_845e-5];
    const SIN_WIDE: &'static [f32] =
        &[-0.166_666_6, 0.008_333_088, -1.981_111_2e-4, 2.608_931_6e-6];
    const COS_WIDE: &'static [f32] = &[
        0.041_666_656,
        -0.001_388_856_9,
        2.476_930_4e-5,
        -2.619_380_3e-7,
    ];
    // Above π/2 on purpose (the fits' interval ends there), not `FRAC_PI_2`.
    #[allow(clippy::approx_constant)]
    const WIDE_LIMIT: f32 = 1.5708;
    #[inline(always)]
    fn from_f64(x: f64) -> f32 {
        x as f32
    }
}

#[allow(clippy::excessive_precision)]
impl Elem for f64 {
    const FRAC_2_PI: f64 = core::f64::consts::FRAC_2_PI;
    // The high part is π/4 cut to 50 bits on purpose (not `FRAC_PI_4`).
    #[allow(clippy::approx_constant)]
    const FRAC_PI_4_SPLIT: [f64; 2] = [
        0.785_398_163_397_448_278_999_490_867_136,
        3.061_616_997_868_382_943_065_165e-17,
    ];
    const ROUND_MAGIC: f64 = 6_755_399_441_055_744.0;
    // 33 + 33 bits, then the rest: exact products for |k| ≤ 2^20.
    const PIO2: [f64; 3] = [
        1.570_796_326_734_125_614_166_259_765_625,
        6.077_100_506_303_965_976_595_549_136_618_5e-11,
        2.022_266_248_795_950_732_399_684_620_094_757_7e-21,
    ];
    const SINCOS_LIMIT: f64 = 1.5e6;
    const SINCOS_K: &'static [f64; 7] = sincos_k!();
    const DOT_PAIRWISE: bool = false;
    type Pair = pair::F64;
    const ATAN: &'static [f64] = &[
        -0.333_333_333_333_333_129_196_191_4,
        0.199_999_999_999_934_446_245_016_7,
        -0.142_857_142_849_776_847_249_339_5,
        0.111_111_110_693_605_652_246_988_3,
        -0.090_909_076_919_946_061_563_045_02,
        0.076_922_774_753_608_494_190_352_29,
        -0.066_662_236_907_790_772_242_126_55,
        0.058_778_092_713_911_392_219_151_46,
        -0.052_300_298_619_356_499_877_081_27,
        0.045_895_324_508_562_859_203_492_37,
        -0.037_121_281_723_992_878_289_184_41,
        0.023_659_294_582_563_911_357_951_71,
        -0.008_368_760_028_474_201_368_754_778,
    ];
    const SIN: &'static [f64] = &[
        -0.166_666_666_666_666_320_673_194_7,
        0.008_333_333_333_322_424_362_023_651,
        -1.984_126_982_981_684_114_202_125e-4,
        2.755_731_369_519_377_623_015_444e-6,
        -2.505_075_864_873_384_261_236_017e-8,
        1.589_682_769_161_852_684_591_826e-10,
    ];
    const COS: &'static [f64] = &[
        0.041_666_666_666_666_599_553_642_58,
        -0.001_388_888_888_887_413_826_810_828,
        2.480_158_728_949_162_443_989_634e-5,
        -2.755_731_435_518_903_967_142_567e-7,
        2.087_572_367_787_799_839_123_444e-9,
        -1.135_966_955_443_962_522_907_588e-11,
    ];
    const SIN_WIDE: &'static [f64] = &[
        -0.166_666_666_666_666_657_440_188_5,
        0.008_333_333_333_333_212_055_268_364,
        -1.984_126_984_121_534_841_448_211e-4,
        2.755_731_921_214_320_667_168_962e-6,
        -2.505_210_696_125_336_837_354_714e-8,
        1.605_894_398_580_529_734_816_674e-10,
        -7.643_098_927_691_292_170_041_837e-13,
        2.722_268_217_988_065_696_996_635e-15,
    ];
    const COS_WIDE: &'static [f64] = &[
        0.041_666_666_666_666_664_666_111_45,
        -0.001_388_888_888_888_871_287_270_882,
        2.480_158_730_152_756_104_583_134e-5,
        -2.755_731_921_345_941_689_010_004e-7,
        2.087_675_591_329_911_821_532_144e-9,
        -1.147_067_958_084_170_783_480_826e-11,
        4.777_067_485_381_561_092_483_383e-14,
        -1.513_679_622_569_379_974_072_777e-16,
    ];
    // Above π/2 on purpose (the fits' interval ends there), not `FRAC_PI_2`.
    #[allow(clippy::approx_constant)]
    const WIDE_LIMIT: f64 = 1.5708;
    #[inline(always)]
    fn from_f64(x: f64) -> f64 {
        x
    }
}

/// The baseline vector types of the target ([`Elem::Pair`]).
mod pair {
    #[cfg(target_arch = "x86_64")]
    pub(crate) use super::x86::{F32x4 as F32, F64x2 as F64};

    #[cfg(target_arch = "aarch64")]
    pub(crate) use super::neon::{F32x4 as F32, F64x2 as F64};

    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    pub(crate) use super::wasm::{F32x4 as F32, F64x2 as F64};

    #[cfg(not(any(
        target_arch = "x86_64",
        target_arch = "aarch64",
        all(target_arch = "wasm32", target_feature = "simd128")
    )))]
    pub(crate) type F32 = f32;
    #[cfg(not(any(
        target_arch = "x86_64",
        target_arch = "aarch64",
        all(target_arch = "wasm32", target_feature = "simd128")
    )))]
    pub(crate) type F64 = f64;
}

/// A comparison result per lane (`bool` for scalars, all-ones/all-zeros bits for vectors).
pub(crate) trait Mask:
    Copy + BitAnd<Output = Self> + BitOr<Output = Self> + Not<Output = Self>
{
}
impl Mask for bool {}

/// `LANES` values of one precision, operated on together.
///
/// Semantics of the vector implementations match the scalar one lane by lane, except that
/// [`Lanes::mul_add`] is fused where the backend has FMA (one rounding instead of two), and
/// `min`/`max` with a NaN operand return either operand. `sin_cos` and `atan2` are the
/// polynomials of `vmath.rs` for vectors; for scalars `sin_cos` is the standard library's
/// (or `libm`'s) and `atan2` is the polynomial in `f32`, the library's in `f64`.
pub(crate) trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The scalar type of one lane.
    type Elem: Elem;
    /// The per-lane comparison result.
    type Mask: Mask;
    /// How many lanes.
    const LANES: usize;

    /// Every lane `x`.
    fn splat(x: Self::Elem) -> Self;
    /// Lane `i` is `f(i)`.
    fn from_fn(f: impl FnMut(usize) -> Self::Elem) -> Self;
    /// Lane `i` (`i < LANES`; anything else gives lane 0's value).
    fn lane(self, i: usize) -> Self::Elem;
    /// `self·b + c`, fused (one rounding) where the backend has FMA.
    fn mul_add(self, b: Self, c: Self) -> Self;
    /// Square root (correctly rounded).
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Minimum (either operand if one is NaN).
    fn min(self, o: Self) -> Self;
    /// Maximum (either operand if one is NaN).
    fn max(self, o: Self) -> Self;
    /// `self < o`.
    fn lt(self, o: Self) -> Self::Mask;
    /// `self <= o`.
    fn le(self, o: Self) -> Self::Mask;
    /// `self == o`.
    fn eq(self, o: Self) -> Self::Mask;
    /// The sign bit is set (true for `−0.0` and negative NaNs).
    fn sign_negative(self) -> Self::Mask;
    /// `a` where `m`, else `b`.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
    /// True if any lane of `m` is set.
    fn any(m: Self::Mask) -> bool;
    /// Bit `i` is lane `i` of `m`.
    fn bitmask(m: Self::Mask) -> u32;
    /// The raw bits of each lane shifted left by `n` as an integer of the lane's width
    /// (`n` < width; a constant in every use, so that it compiles to an immediate shift).
    fn shl_bits(self, n: u32) -> Self;
    /// `(sin x, cos x)`.
    fn sin_cos(self) -> (Self, Self);
    /// [`Lanes::sin_cos`] of three half angles of Euler angles, and whether all are finite
    /// (the vector lanes: [`vmath::sin_cos_3`](crate::batch::vmath)).
    #[inline(always)]
    fn sin_cos_3(x: [Self; 3]) -> ([(Self, Self); 3], bool) {
        let sc = [x[0].sin_cos(), x[1].sin_cos(), x[2].sin_cos()];
        (sc, crate::batch::vmath::all_finite(x))
    }
    /// `atan2(self, x)`.
    fn atan2(self, x: Self) -> Self;

    /// Reads `LANES` records of `K` values each from `src` (structure of arrays out of an array
    /// of structures): lane `i` of result `c` is `src[i·K + c]`. Missing values read as 0.
    #[inline(always)]
    fn load_aos<const K: usize>(src: &[Self::Elem]) -> [Self; K] {
        gather_aos(src)
    }

    /// As [`Lanes::store_aos`], into a small buffer that is read right back (the streaming
    /// stores): the backend may let the compiler keep it in registers.
    #[inline(always)]
    fn store_aos_buffer<const K: usize>(v: &[Self; K], dst: &mut [Self::Elem]) {
        Self::store_aos(v, dst)
    }

    /// Writes `LANES` records of `K` values each to `dst` (the inverse of
    /// [`Lanes::load_aos`]); values that do not fit are dropped.
    #[inline(always)]
    fn store_aos<const K: usize>(v: &[Self; K], dst: &mut [Self::Elem]) {
        scatter_aos(v, dst)
    }

    /// Copies `src` into `dst` (as long) with non-temporal stores, which bypass the caches, if
    /// the backend has them and `dst` is 16-byte aligned and a multiple of 16 bytes long;
    /// returns false (and writes nothing) otherwise. Follow with [`Lanes::stream_fence`].
    #[inline(always)]
    fn stream(src: &[Self::Elem], dst: &mut [Self::Elem]) -> bool {
        let _ = (src, dst);
        false
    }

    /// Orders the non-temporal stores of [`Lanes::stream`] before any later store.
    #[inline(always)]
    fn stream_fence() {}

    // Provided: derived operations, the same for every backend.

    /// `atan2(y[i], x[i])` for three pairs; one-lane types evaluate them in the lanes of
    /// [`Elem::Pair`] when that has four lanes (the same arithmetic, a third of the time).
    #[inline(always)]
    fn atan2_3(y: [Self; 3], x: [Self; 3]) -> [Self; 3] {
        [y[0].atan2(x[0]), y[1].atan2(x[1]), y[2].atan2(x[2])]
    }

    /// `x` itself. The wasm lanes return it through `black_box`, so that constants read
    /// through it stay loads from memory: V8 rebuilds every vector constant from immediates
    /// in every loop iteration (three instructions, and a spill when registers run out),
    /// where a load-and-splat is one.
    #[inline(always)]
    fn opaque<T>(x: &[T]) -> &[T] {
        x
    }

    /// `self > o`.
    #[inline(always)]
    fn gt(self, o: Self) -> Self::Mask {
        o.lt(self)
    }
    /// `self >= o`.
    #[inline(always)]
    fn ge(self, o: Self) -> Self::Mask {
        o.le(self)
    }
    /// `self` where `m`, else `+0` (on wasm one `and`, where a select is three instructions).
    #[inline(always)]
    fn keep(self, m: Self::Mask) -> Self {
        Self::select(m, self, Self::splat(Self::Elem::ZERO))
    }
    /// `−self` where `m`, else `self`.
    #[inline(always)]
    fn neg_if(self, m: Self::Mask) -> Self {
        Self::select(m, -self, self)
    }
    /// `−self` where the sign bit of `s` is set, else `self` (the sign of `self` exclusive-or
    /// the sign of `s`; the other bits of `s` do not matter).
    #[inline(always)]
    fn flip_sign(self, s: Self) -> Self {
        self.neg_if(s.sign_negative())
    }
    /// Horner's scheme: `p[0] + x·(p[1] + x·(…))`. Starts from the top coefficient itself
    /// (not `0·x + p[n−1]`, which the compiler may not fold: one multiply-add less on the
    /// critical path, the same result for every finite `x`).
    #[inline(always)]
    fn poly(self, p: &[Self::Elem]) -> Self {
        let Some((&top, rest)) = p.split_last() else {
            return Self::splat(Self::Elem::ZERO);
        };
        let mut acc = Self::splat(top);
        let mut i = rest.len();
        while i > 0 {
            i -= 1;
            acc = acc.mul_add(self, Self::splat(p[i]));
        }
        acc
    }
}

/// Bits `0..LANES` set: the [`Lanes::bitmask`] of a mask true in every lane.
#[inline(always)]
pub(crate) fn all_lanes<L: Lanes>() -> u32 {
    (1u32 << L::LANES) - 1
}

/// [`Lanes::load_aos`] lane by lane (the fallback of the vector implementations).
#[inline(always)]
pub(crate) fn gather_aos<L: Lanes, const K: usize>(src: &[L::Elem]) -> [L; K] {
    core::array::from_fn(|c| L::from_fn(|i| src.get(i * K + c).copied().unwrap_or(L::Elem::ZERO)))
}

/// [`Lanes::store_aos`] lane by lane (the fallback of the vector implementations).
#[inline(always)]
pub(crate) fn scatter_aos<L: Lanes, const K: usize>(v: &[L; K], dst: &mut [L::Elem]) {
    for (c, ch) in v.iter().enumerate() {
        for i in 0..L::LANES {
            if let Some(d) = dst.get_mut(i * K + c) {
                *d = ch.lane(i);
            }
        }
    }
}

macro_rules! scalar_lanes {
    ($t:ident, poly_atan2: $poly_atan2:expr) => {
        impl Lanes for $t {
            type Elem = $t;
            type Mask = bool;
            const LANES: usize = 1;
            #[inline(always)]
            fn splat(x: $t) -> $t {
                x
            }
            #[inline(always)]
            fn from_fn(mut f: impl FnMut(usize) -> $t) -> $t {
                f(0)
            }
            #[inline(always)]
            fn lane(self, _i: usize) -> $t {
                self
            }
            #[inline(always)]
            fn mul_add(self, b: $t, c: $t) -> $t {
                // Not fused: `f32::mul_add` is a slow library call without hardware FMA.
                self * b + c
            }
            #[inline(always)]
            fn sqrt(self) -> $t {
                crate::math::sqrt(self)
            }
            #[inline(always)]
            fn abs(self) -> $t {
                crate::math::abs(self)
            }
            #[inline(always)]
            fn min(self, o: $t) -> $t {
                if o < self {
                    o
                } else {
                    self
                }
            }
            #[inline(always)]
            fn max(self, o: $t) -> $t {
                if o > self {
                    o
                } else {
                    self
                }
            }
            #[inline(always)]
            fn lt(self, o: $t) -> bool {
                self < o
            }
            #[inline(always)]
            fn le(self, o: $t) -> bool {
                self <= o
            }
            #[inline(always)]
            fn eq(self, o: $t) -> bool {
                self == o
            }
            #[inline(always)]
            fn sign_negative(self) -> bool {
                self.is_sign_negative()
            }
            #[inline(always)]
            fn select(m: bool, a: $t, b: $t) -> $t {
                if m {
                    a
                } else {
                    b
                }
            }
            #[inline(always)]
            fn any(m: bool) -> bool {
                m
            }
            #[inline(always)]
            fn bitmask(m: bool) -> u32 {
                u32::from(m)
            }
            #[inline(always)]
            fn shl_bits(self, n: u32) -> $t {
                $t::from_bits(self.to_bits().wrapping_shl(n))
            }
            #[inline(always)]
            fn sin_cos(self) -> ($t, $t) {
                crate::math::sin_cos(self)
            }
            #[inline(always)]
            fn atan2(self, x: $t) -> $t {
                if $poly_atan2 {
                    // The polynomial of the vector lanes (1.42 ulp, `vmath.rs`): several times
                    // faster than the library's `atan2f`, and scalar and SIMD paths agree.
                    crate::batch::vmath::atan2(self, x)
                } else {
                    crate::math::atan2(self, x)
                }
            }
            #[inline(always)]
            fn atan2_3(y: [$t; 3], x: [$t; 3]) -> [$t; 3] {
                type P = <$t as Elem>::Pair;
                if $poly_atan2 && P::LANES >= 4 {
                    let yv = P::from_fn(|i| if i < 3 { y[i % 3] } else { 0.0 });
                    let xv = P::from_fn(|i| if i < 3 { x[i % 3] } else { 1.0 });
                    let r = crate::batch::vmath::atan2(yv, xv);
                    [r.lane(0), r.lane(1), r.lane(2)]
                } else {
                    [
                        Lanes::atan2(y[0], x[0]),
                        Lanes::atan2(y[1], x[1]),
                        Lanes::atan2(y[2], x[2]),
                    ]
                }
            }
            #[inline(always)]
            fn load_aos<const K: usize>(src: &[$t]) -> [$t; K] {
                core::array::from_fn(|c| src.get(c).copied().unwrap_or(0.0))
            }
            #[inline(always)]
            fn store_aos<const K: usize>(v: &[$t; K], dst: &mut [$t]) {
                for (d, s) in dst.iter_mut().zip(v) {
                    *d = *s;
                }
            }
        }
    };
}
// f32 scalars use the polynomial `atan2` (per-element `to_euler` is then half glam's time);
// f64 scalars keep the library's (correctly rounded to 0.5 ulp, which `to_rotvec`'s
// `|v| ≤ π` bound relies on).
scalar_lanes!(f32, poly_atan2: true);
scalar_lanes!(f64, poly_atan2: false);

/// Defines a vector lane type `$t` over the register `$reg`, its mask type `$m` over `$mreg`,
/// and their operators and [`Lanes`] implementation, from the backend's intrinsics (each given
/// as a function or closure, called inside `unsafe`); `extra` adds or overrides methods
/// (transposes, streaming stores). One definition for every backend: the backends differ only
/// in the intrinsics named at the invocation.
///
/// Every `unsafe` block in the expansion relies on the invariant stated by the backend's
/// module: its instructions are available wherever a value of its types exists.
#[allow(unused_macros)]
macro_rules! simd_lanes {
    (
        $t:ident($reg:ty), $m:ident($mreg:ty), $elem:ty, $n:expr,
        splat: $splat:expr, load: $load:expr, store: $store:expr,
        add: $add:expr, sub: $sub:expr, mul: $mul:expr, div: $div:expr, neg: $neg:expr,
        fma: $fma:expr, sqrt: $sqrt:expr, abs: $abs:expr, min: $min:expr, max: $max:expr,
        lt: $lt:expr, le: $le:expr, eq: $eq:expr, sign: $sign:expr, select: $select:expr,
        and: $and:expr, or: $or:expr, not: $not:expr, any: $any:expr, bits: $bits:expr,
        shl: $shl:expr, extra: { $($extra:tt)* }
    ) => {
        #[derive(Clone, Copy, Debug)]
        #[repr(transparent)]
        pub(crate) struct $t(pub(crate) $reg);

        #[derive(Clone, Copy, Debug)]
        #[repr(transparent)]
        pub(crate) struct $m(pub(crate) $mreg);

        $crate::batch::lanes::simd_lanes!(@bin $t, Add, add, $add);
        $crate::batch::lanes::simd_lanes!(@bin $t, Sub, sub, $sub);
        $crate::batch::lanes::simd_lanes!(@bin $t, Mul, mul, $mul);
        $crate::batch::lanes::simd_lanes!(@bin $t, Div, div, $div);
        $crate::batch::lanes::simd_lanes!(@bin $m, BitAnd, bitand, $and);
        $crate::batch::lanes::simd_lanes!(@bin $m, BitOr, bitor, $or);

        impl core::ops::Neg for $t {
            type Output = $t;
            #[inline(always)]
            fn neg(self) -> $t {
                // SAFETY: the backend's instructions are available (see above).
                $t(unsafe { ($neg)(self.0) })
            }
        }
        impl core::ops::Not for $m {
            type Output = $m;
            #[inline(always)]
            fn not(self) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($not)(self.0) })
            }
        }
        impl $crate::batch::lanes::Mask for $m {}

        impl Lanes for $t {
            type Elem = $elem;
            type Mask = $m;
            const LANES: usize = $n;

            #[inline(always)]
            fn splat(x: $elem) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($splat)(x) })
            }
            #[inline(always)]
            fn from_fn(f: impl FnMut(usize) -> $elem) -> $t {
                let a: [$elem; $n] = core::array::from_fn(f);
                // SAFETY: `a` holds exactly one vector's worth of values; instructions as above.
                $t(unsafe { ($load)(a.as_ptr()) })
            }
            #[inline(always)]
            fn lane(self, i: usize) -> $elem {
                let mut a = [0.0; $n];
                // SAFETY: `a` has room for exactly one vector; instructions as above.
                unsafe { ($store)(a.as_mut_ptr(), self.0) };
                a[i % $n]
            }
            #[inline(always)]
            fn mul_add(self, b: $t, c: $t) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($fma)(self.0, b.0, c.0) })
            }
            #[inline(always)]
            fn sqrt(self) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($sqrt)(self.0) })
            }
            #[inline(always)]
            fn abs(self) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($abs)(self.0) })
            }
            #[inline(always)]
            fn min(self, o: $t) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($min)(self.0, o.0) })
            }
            #[inline(always)]
            fn max(self, o: $t) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($max)(self.0, o.0) })
            }
            #[inline(always)]
            fn lt(self, o: $t) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($lt)(self.0, o.0) })
            }
            #[inline(always)]
            fn le(self, o: $t) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($le)(self.0, o.0) })
            }
            #[inline(always)]
            fn eq(self, o: $t) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($eq)(self.0, o.0) })
            }
            #[inline(always)]
            fn sign_negative(self) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($sign)(self.0) })
            }
            #[inline(always)]
            fn select(m: $m, a: $t, b: $t) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($select)(m.0, a.0, b.0) })
            }
            #[inline(always)]
            fn any(m: $m) -> bool {
                // SAFETY: the backend's instructions are available.
                unsafe { ($any)(m.0) }
            }
            #[inline(always)]
            fn bitmask(m: $m) -> u32 {
                // SAFETY: the backend's instructions are available.
                unsafe { ($bits)(m.0) }
            }
            #[inline(always)]
            fn shl_bits(self, n: u32) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($shl)(self.0, n) })
            }
            #[inline(always)]
            fn sin_cos(self) -> ($t, $t) {
                $crate::batch::vmath::sin_cos(self)
            }
            #[inline(always)]
            fn sin_cos_3(x: [$t; 3]) -> ([($t, $t); 3], bool) {
                $crate::batch::vmath::sin_cos_3(x)
            }
            #[inline(always)]
            fn atan2(self, x: $t) -> $t {
                $crate::batch::vmath::atan2(self, x)
            }
            $($extra)*
        }
    };
    (@bin $t:ident, $tr:ident, $f:ident, $op:expr) => {
        impl core::ops::$tr for $t {
            type Output = $t;
            #[inline(always)]
            fn $f(self, o: $t) -> $t {
                // SAFETY: the backend's instructions are available (see `simd_lanes!`).
                $t(unsafe { ($op)(self.0, o.0) })
            }
        }
    };
}
#[allow(unused_imports)]
pub(crate) use simd_lanes;
