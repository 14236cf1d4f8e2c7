//! The SIMD instruction sets ([`Backend`]) and which of them this machine has.

/// A SIMD instruction set the batch kernels can run on.
///
/// [`Backend::best`] is what the free functions use; `Batch::with_backend` runs on a chosen
/// one (for comparisons and tests).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Backend {
    /// One value at a time (every target; the only choice on `thumbv*`).
    Scalar,
    /// SSE2, 4 `f32` or 2 `f64` lanes (x86_64 baseline).
    Sse2,
    /// AVX2 with FMA, 8 `f32` or 4 `f64` lanes (x86_64; detected at run time with `std`, or
    /// enabled at compile time with `-C target-feature=+avx2,+fma`).
    Avx2Fma,
    /// AVX-512 F and DQ (with AVX2 and FMA), 16 `f32` or 8 `f64` lanes and 32 registers
    /// (x86_64; detected at run time with `std`, or enabled at compile time).
    Avx512,
    /// NEON, 4 `f32` or 2 `f64` lanes (aarch64 baseline).
    Neon,
    /// wasm `simd128`, 4 `f32` or 2 `f64` lanes (when built with `-C target-feature=+simd128`).
    Simd128,
}

impl Backend {
    /// Every backend, available here or not.
    pub const ALL: [Backend; 6] = [
        Backend::Scalar,
        Backend::Sse2,
        Backend::Avx2Fma,
        Backend::Avx512,
        Backend::Neon,
        Backend::Simd128,
    ];

    /// True if this backend can run on this machine (and was compiled in).
    #[inline]
    #[must_use]
    pub fn is_available(self) -> bool {
        match self {
            Backend::Scalar => true,
            Backend::Sse2 => cfg!(target_arch = "x86_64"),
            Backend::Avx2Fma => avx2_fma(),
            Backend::Avx512 => avx512(),
            Backend::Neon => cfg!(target_arch = "aarch64"),
            Backend::Simd128 => cfg!(all(target_arch = "wasm32", target_feature = "simd128")),
        }
    }

    /// The fastest available backend.
    #[inline]
    #[must_use]
    pub fn best() -> Backend {
        if avx512() {
            Backend::Avx512
        } else if avx2_fma() {
            Backend::Avx2Fma
        } else if cfg!(target_arch = "x86_64") {
            Backend::Sse2
        } else if cfg!(target_arch = "aarch64") {
            Backend::Neon
        } else if cfg!(all(target_arch = "wasm32", target_feature = "simd128")) {
            Backend::Simd128
        } else {
            Backend::Scalar
        }
    }

    /// The available backends, fastest last.
    #[inline]
    pub fn available() -> impl Iterator<Item = Backend> {
        Backend::ALL.into_iter().filter(|b| b.is_available())
    }

    /// The name, e.g. `"avx2+fma"`.
    #[inline]
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Backend::Scalar => "scalar",
            Backend::Sse2 => "sse2",
            Backend::Avx2Fma => "avx2+fma",
            Backend::Avx512 => "avx512",
            Backend::Neon => "neon",
            Backend::Simd128 => "simd128",
        }
    }
}

/// AVX2 and FMA: detected at run time with `std` (the result is cached by the standard
/// library), else whether the build enables them.
#[inline]
fn avx2_fma() -> bool {
    #[cfg(all(target_arch = "x86_64", feature = "std"))]
    {
        std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(all(target_arch = "x86_64", feature = "std")))]
    {
        cfg!(all(
            target_arch = "x86_64",
            target_feature = "avx2",
            target_feature = "fma"
        ))
    }
}

/// AVX-512 F and DQ, with AVX2 and FMA: detected at run time with `std`, else whether the build
/// enables them.
#[inline]
fn avx512() -> bool {
    #[cfg(all(target_arch = "x86_64", feature = "std"))]
    {
        avx2_fma()
            && std::is_x86_feature_detected!("avx512f")
            && std::is_x86_feature_detected!("avx512dq")
    }
    #[cfg(not(all(target_arch = "x86_64", feature = "std")))]
    {
        cfg!(all(
            target_arch = "x86_64",
            target_feature = "avx2",
            target_feature = "fma",
            target_feature = "avx512f",
            target_feature = "avx512dq"
        ))
    }
}
