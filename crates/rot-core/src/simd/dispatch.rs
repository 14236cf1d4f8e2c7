//! Running a kernel on a backend.
//!
//! A kernel is a value implementing [`Kernel`]: its generic `run::<L>()` is instantiated once
//! per backend lane type. [`run`] picks the instantiation; for AVX2 it calls it inside a
//! `#[target_feature(enable = "avx2,fma")]` function (for AVX-512 one with those features too), so
//! the `#[inline(always)]` kernel and lane operations are compiled with them.

use super::backend::Backend;
use super::lanes::{Elem, Lanes};

/// A batch computation, generic over the lanes it runs on.
pub(crate) trait Kernel<E: Elem> {
    /// What it returns (e.g. a count of flagged records).
    type Output;
    /// Runs it on lanes `L`.
    fn run<L: Lanes<Elem = E>>(self) -> Self::Output;
}

/// The vector lane types of a scalar type, per backend.
pub(crate) trait Simd: Elem + Lanes<Elem = Self> {
    /// SSE2 vectors.
    #[cfg(target_arch = "x86_64")]
    type Sse2: Lanes<Elem = Self>;
    /// AVX2+FMA vectors.
    #[cfg(target_arch = "x86_64")]
    type Avx2: Lanes<Elem = Self>;
    /// AVX-512 vectors.
    #[cfg(target_arch = "x86_64")]
    type Avx512: Lanes<Elem = Self>;
    /// NEON vectors.
    #[cfg(target_arch = "aarch64")]
    type Neon: Lanes<Elem = Self>;
    /// wasm `simd128` vectors.
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    type Simd128: Lanes<Elem = Self>;
}

impl Simd for f32 {
    #[cfg(target_arch = "x86_64")]
    type Sse2 = super::x86::F32x4;
    #[cfg(target_arch = "x86_64")]
    type Avx2 = super::x86::F32x8;
    #[cfg(target_arch = "x86_64")]
    type Avx512 = super::x86::F32x16;
    #[cfg(target_arch = "aarch64")]
    type Neon = super::neon::F32x4;
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    type Simd128 = super::wasm::F32x4;
}

impl Simd for f64 {
    #[cfg(target_arch = "x86_64")]
    type Sse2 = super::x86::F64x2;
    #[cfg(target_arch = "x86_64")]
    type Avx2 = super::x86::F64x4;
    #[cfg(target_arch = "x86_64")]
    type Avx512 = super::x86::F64x8;
    #[cfg(target_arch = "aarch64")]
    type Neon = super::neon::F64x2;
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    type Simd128 = super::wasm::F64x2;
}

/// Runs `k` on `backend`, which the caller has checked is available
/// ([`Backend::is_available`]); an unavailable one runs the scalar code instead.
#[inline(always)]
pub(crate) fn run<E: Simd, K: Kernel<E>>(backend: Backend, k: K) -> K::Output {
    match backend {
        #[cfg(target_arch = "x86_64")]
        Backend::Avx2Fma if backend.is_available() => {
            // SAFETY: AVX2 and FMA are available (checked just above), which is all that
            // `run_avx2` requires.
            unsafe { run_avx2(k) }
        }
        #[cfg(target_arch = "x86_64")]
        Backend::Avx512 if backend.is_available() => {
            // SAFETY: AVX-512 F and DQ, AVX2 and FMA are available (checked just above), which
            // is all that `run_avx512` requires.
            unsafe { run_avx512(k) }
        }
        #[cfg(target_arch = "x86_64")]
        Backend::Sse2 => k.run::<E::Sse2>(),
        #[cfg(target_arch = "aarch64")]
        Backend::Neon => k.run::<E::Neon>(),
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        Backend::Simd128 => k.run::<E::Simd128>(),
        _ => k.run::<E>(),
    }
}

/// `k` on AVX2+FMA lanes, compiled with those features.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn run_avx2<E: Simd, K: Kernel<E>>(k: K) -> K::Output {
    k.run::<E::Avx2>()
}

/// `k` on AVX-512 lanes, compiled with those features.
///
/// # Safety
/// The CPU must support AVX-512 F and DQ, AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx2,fma")]
unsafe fn run_avx512<E: Simd, K: Kernel<E>>(k: K) -> K::Output {
    k.run::<E::Avx512>()
}
