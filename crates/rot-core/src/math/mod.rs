//! The scalar maths every algorithm uses, for `f32` and `f64` alike.
//!
//! With the `std` feature the functions come from the standard library; without it (firmware)
//! they come from the `libm` crate. The rest of the crate calls the free functions here,
//! `math::atan2(y, x)`, generic over `f32` and `f64`, so one source compiles for both precisions and
//! both back ends.

pub(crate) mod eigen;

/// Floating-point operations used by rot's algorithms, implemented for `f32` and `f64`.
pub(crate) trait Float:
    Copy
    + PartialOrd
    + core::ops::Add<Output = Self>
    + core::ops::Sub<Output = Self>
    + core::ops::Mul<Output = Self>
    + core::ops::Div<Output = Self>
{
    const ZERO: Self;
    const ONE: Self;
    const ONE_64TH: Self;
    const EPSILON: Self;
    fn sqrt(self) -> Self;

    fn atan2(self, x: Self) -> Self;
    fn hypot(self, y: Self) -> Self;
    fn exp(self) -> Self;
    fn ln(self) -> Self;
    fn abs(self) -> Self;
    fn copysign(self, sign: Self) -> Self;
    /// `(sin x, cos x)`.
    fn sin_cos(self) -> (Self, Self);
}

macro_rules! impl_real {
    ($t:ident, $sincos:ident: $($f:ident($($a:ident),*) = $libm:ident),* $(,)?) => {
        impl Float for $t {
            const ZERO: $t = 0.0;
            const ONE: $t = 1.0;
            const ONE_64TH: $t = 1.0 / 64.0;
            const EPSILON: $t = $t::EPSILON;
            $(
                #[inline(always)]
                fn $f(self $(, $a: $t)*) -> $t {
                    #[cfg(feature = "std")]
                    {
                        $t::$f(self $(, $a)*)
                    }
                    #[cfg(not(feature = "std"))]
                    {
                        libm::$libm(self $(, $a)*)
                    }
                }
            )*
            #[inline(always)]
            fn sin_cos(self) -> ($t, $t) {
                #[cfg(feature = "std")]
                {
                    $t::sin_cos(self)
                }
                #[cfg(not(feature = "std"))]
                {
                    libm::$sincos(self)
                }
            }
        }
    };
}

impl_real!(f32, sincosf:
    sqrt() = sqrtf, atan2(x) = atan2f, hypot(y) = hypotf, exp() = expf,
    ln() = logf, abs() = fabsf, copysign(sign) = copysignf,
);
impl_real!(f64, sincos:
    sqrt() = sqrt, atan2(x) = atan2, hypot(y) = hypot, exp() = exp,
    ln() = log, abs() = fabs, copysign(sign) = copysign,
);

macro_rules! free_fns {
    ($($f:ident($($a:ident),*)),* $(,)?) => {
        $(
            #[inline(always)]
            pub(crate) fn $f<T: Float>(x: T $(, $a: T)*) -> T {
                Float::$f(x $(, $a)*)
            }
        )*
    };
}

free_fns!(
    sqrt(),
    atan2(x),
    hypot(y),
    exp(),
    ln(),
    abs(),
    copysign(sign),
);

/// `(sin x, cos x)`.
#[inline(always)]
pub(crate) fn sin_cos<T: Float>(x: T) -> (T, T) {
    Float::sin_cos(x)
}
