//! The scalar maths every algorithm uses, for `f32` and `f64` alike.
//!
//! With the `std` feature the functions come from the standard library; without it (firmware)
//! they come from the `libm` crate. The rest of the crate calls the free functions here,
//! `math::sin(x)`, generic over `f32` and `f64`, so one source compiles for both precisions and
//! both back ends.

/// Floating-point operations used by rot's algorithms, implemented for `f32` and `f64`.
pub(crate) trait Float: Copy {
    fn sqrt(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn tan(self) -> Self;
    fn asin(self) -> Self;
    fn acos(self) -> Self;
    fn atan(self) -> Self;
    fn atan2(self, x: Self) -> Self;
    fn hypot(self, y: Self) -> Self;
    fn exp(self) -> Self;
    fn ln(self) -> Self;
    fn abs(self) -> Self;
    fn copysign(self, sign: Self) -> Self;
    fn mul_add(self, a: Self, b: Self) -> Self;
    /// `(sin x, cos x)`.
    fn sin_cos(self) -> (Self, Self);
}

macro_rules! impl_real {
    ($t:ident, $sincos:ident: $($f:ident($($a:ident),*) = $libm:ident),* $(,)?) => {
        impl Float for $t {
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
    sqrt() = sqrtf, sin() = sinf, cos() = cosf, tan() = tanf, asin() = asinf, acos() = acosf,
    atan() = atanf, atan2(x) = atan2f, hypot(y) = hypotf, exp() = expf, ln() = logf,
    abs() = fabsf, copysign(sign) = copysignf, mul_add(a, b) = fmaf,
);
impl_real!(f64, sincos:
    sqrt() = sqrt, sin() = sin, cos() = cos, tan() = tan, asin() = asin, acos() = acos,
    atan() = atan, atan2(x) = atan2, hypot(y) = hypot, exp() = exp, ln() = log,
    abs() = fabs, copysign(sign) = copysign, mul_add(a, b) = fma,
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
    sqrt(), sin(), cos(), tan(), asin(), acos(), atan(), atan2(x), hypot(y), exp(), ln(), abs(),
    copysign(sign), mul_add(a, b),
);

/// `(sin x, cos x)`.
#[inline(always)]
pub(crate) fn sin_cos<T: Float>(x: T) -> (T, T) {
    Float::sin_cos(x)
}
