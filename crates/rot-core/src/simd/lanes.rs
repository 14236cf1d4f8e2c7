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
    /// every `k` that `|x| ≤ SINCOS_LIMIT` gives).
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
    /// (the vector lanes: `vmath::sin_cos_3`).
    #[inline(always)]
    fn sin_cos_3(x: [Self; 3]) -> ([(Self, Self); 3], bool) {
        let sc = [x[0].sin_cos(), x[1].sin_cos(), x[2].sin_cos()];
        (sc, all_finite(x))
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
    /// [`Elem::Pair`] when that has four lanes (the same arithmetic, in one vector pass).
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

/// Whether every lane of the three is finite.
#[inline(always)]
pub(crate) fn all_finite<L: Lanes>(x: [L; 3]) -> bool {
    let zero = L::splat(L::Elem::ZERO);
    #[allow(clippy::eq_op)]
    let finite = (x[0] - x[0]).eq(zero) & (x[1] - x[1]).eq(zero) & (x[2] - x[2]).eq(zero);
    L::bitmask(finite) == all_lanes::<L>()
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
