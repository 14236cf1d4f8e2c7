//! The scalar types of the lanes (`f32`, `f64`): the constants of the vectorised maths and
//! each target's baseline vector type ([`Elem::Pair`]).

use super::lanes::Elem;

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
    pub(crate) use crate::simd::x86::{F32x4 as F32, F64x2 as F64};

    #[cfg(target_arch = "aarch64")]
    pub(crate) use crate::simd::neon::{F32x4 as F32, F64x2 as F64};

    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    pub(crate) use crate::simd::wasm::{F32x4 as F32, F64x2 as F64};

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
