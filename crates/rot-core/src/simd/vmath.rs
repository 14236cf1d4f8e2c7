//! Vectorised `sin`/`cos` and `atan2`: polynomials evaluated in every lane at once, with no
//! table and no branch on the data (one rare, whole-vector branch for huge `sin_cos`
//! arguments). Used by the vector [`Lanes`] types; scalars use the standard library or `libm`.
//!
//! The coefficients are near-minimax fits (`fit.py`, Lawson's reweighted least squares in
//! 60-digit arithmetic), whose own error is far below half an ulp; what remains is the rounding
//! of the arithmetic. Derivation: `docs/derivations.md#vectorised-sin-and-cos` and
//! `docs/derivations.md#vectorised-atan2`.
//!
//! Measured bounds, against the standard library (which is within 1 ulp of the exact value),
//! over dense samples of the whole domain (`tests/batch_vmath.rs`):
//!
//! | function | f32 (SSE2, AVX2+FMA) | f64 (SSE2, AVX2+FMA) |
//! |---|---|---|
//! | `sin_cos`, `\|x\| ≤ 16` | 0.86 ulp | 1.0 ulp |
//! | `sin_cos`, any `x` | 2.2 ulp (near zeros of sin/cos at `\|x\|` in the thousands), 5.1e-8 absolute | 1.0 ulp, 1.1e-16 absolute |
//! | `atan2`, any `(y, x)` | 1.42 ulp | 1.0 ulp |
//! | `sin_cos_3` (Euler half angles), `\|x\| ≤ 1.5708` | sin 1.93 ulp, cos 0.56 ulp of 1 | sin 2.0 ulp, cos 0.53 ulp of 1 |
//!
//! (ulp of the result; the f64 figures include the standard library's own rounding.)

// Without a SIMD backend (thumbv*, wasm without simd128) only `atan2` is used (by f32 scalars).
#![cfg_attr(
    not(any(
        target_arch = "x86_64",
        target_arch = "aarch64",
        all(target_arch = "wasm32", target_feature = "simd128")
    )),
    allow(dead_code)
)]

use super::lanes::{all_finite, all_lanes, Elem, Lanes};
use crate::math::Float;

/// `(sin x, cos x)` in every lane.
///
/// Cody-Waite reduction `r = x − k·π/2` by three parts of `π/2` into a remainder of twice the
/// working precision, then minimax polynomials for `sin` and `cos` on `[−π/4, π/4]`; the
/// quadrant `k mod 4` is read from the bits of the rounding `x·2/π + M` and applied by one
/// select and two sign flips. Lanes with `|x|` beyond `SINCOS_LIMIT` (6000 in f32, 1.5e6 in
/// f64), and infinities, are recomputed by the scalar library, which reduces exactly; NaN gives
/// NaN. Bounds: the module's table. Derivation: `docs/derivations.md#vectorised-sin-and-cos`.
#[inline(always)]
pub(crate) fn sin_cos<L: Lanes>(x: L) -> (L, L) {
    let c = L::opaque(L::Elem::SINCOS_K);
    let magic = L::splat(c[0]);
    // t = M + k with k = round(x·2/π): its last two bits are k mod 4 (M is a multiple of 4).
    let t = x.mul_add(L::splat(c[1]), magic);
    let k = t - magic;
    // y = x − k·p1 is exact; r + e = y − k·p2 − k·p3 to twice the working precision (the
    // error of the subtraction recovered exactly, Dekker's Fast2Sum, since |y| ≥ |k·p2|).
    let y = k.mul_add(L::splat(c[2]), x);
    let kp2 = k * L::splat(c[3]);
    let r = y - kp2;
    let e = k.mul_add(L::splat(c[4]), (y - r) - kp2);
    let r = r + e;
    let e = e - (r - (y - kp2));
    let r2 = r * r;
    // sin(r + e) = r + (r³·P(r²) + e) and cos(r + e) = (1 − r²/2) + (r⁴·Q(r²) − r·e), the
    // rounding of 1 − r²/2 recovered as in fdlibm's kernel: both within an ulp.
    let s = r + (r * r2).mul_add(r2.poly(L::opaque(L::Elem::SIN)), e);
    let (half, one) = (L::splat(c[5]), L::splat(c[6]));
    let hz = half * r2;
    let w = one - hz;
    let c = w + (((one - w) - hz) + (r2 * r2).mul_add(r2.poly(L::opaque(L::Elem::COS)), -(r * e)));
    // Bit 0 of k (odd: sin and cos swap) and bit 1 (k ≡ 2, 3: sin negated) moved to the sign
    // bit; cos is negated for k ≡ 1, 2, bit 1 of k + 1 (t + 1 is exact).
    let width = 8 * core::mem::size_of::<L::Elem>() as u32;
    let odd = t.shl_bits(width - 1).sign_negative();
    let sin = L::select(odd, c, s).flip_sign(t.shl_bits(width - 2));
    let cos = L::select(odd, s, c).flip_sign((t + one).shl_bits(width - 2));
    let big = x.abs().gt(L::splat(L::Elem::SINCOS_LIMIT));
    if L::any(big) {
        return sin_cos_scalar_lanes(x, big, sin, cos);
    }
    (sin, cos)
}

/// The lanes of `big` recomputed by the scalar library (kept out of line: it is rare).
#[inline(never)]
#[cold]
fn sin_cos_scalar_lanes<L: Lanes>(x: L, big: L::Mask, sin: L, cos: L) -> (L, L) {
    let bits = L::bitmask(big);
    let pick = |i: usize| bits & (1 << i) != 0;
    let s = L::from_fn(|i| {
        if pick(i) {
            crate::math::sin_cos(x.lane(i)).0
        } else {
            sin.lane(i)
        }
    });
    let c = L::from_fn(|i| {
        if pick(i) {
            crate::math::sin_cos(x.lane(i)).1
        } else {
            cos.lane(i)
        }
    });
    (s, c)
}

/// [`sin_cos`] of three vectors, for Euler angles' halves, and whether every lane is finite.
///
/// Lanes within `WIDE_LIMIT` (a little above `π/2`: half of any angle in `[−π, π]`) take
/// polynomials that cover that whole interval, with no reduction and no quadrant; the others
/// (NaN and infinities too) take [`sin_cos`]. The choice is made per lane, so that a record's
/// result does not depend on its neighbours; when every lane is within (the rule), only the
/// wide polynomials are computed.
///
/// The wide `cos` is accurate in absolute terms (within about an ulp of 1), not relative ones
/// near `±π/2`, which is what the products of a quaternion's components need.
///
/// No closures here or below: a closure is compiled without the backend's target features,
/// and its intrinsics then stay calls (see `dispatch.rs`).
#[inline(always)]
pub(crate) fn sin_cos_3<L: Lanes>(x: [L; 3]) -> ([(L, L); 3], bool) {
    let limit = L::splat(L::Elem::WIDE_LIMIT);
    let inside = [
        x[0].abs().le(limit),
        x[1].abs().le(limit),
        x[2].abs().le(limit),
    ];
    let wide = sin_cos_wide(x);
    if L::bitmask(inside[0] & inside[1] & inside[2]) == all_lanes::<L>() {
        return (wide, true);
    }
    let reduced = [sin_cos(x[0]), sin_cos(x[1]), sin_cos(x[2])];
    (
        [
            choose(inside[0], wide[0], reduced[0]),
            choose(inside[1], wide[1], reduced[1]),
            choose(inside[2], wide[2], reduced[2]),
        ],
        all_finite(x),
    )
}

/// `a` in the lanes of `m`, else `b`, for both of a `(sin, cos)` pair.
#[inline(always)]
fn choose<L: Lanes>(m: L::Mask, a: (L, L), b: (L, L)) -> (L, L) {
    (L::select(m, a.0, b.0), L::select(m, a.1, b.1))
}

/// `sin_cos` of three vectors by the wide polynomials alone (right for `|x| ≤ WIDE_LIMIT`),
/// evaluated step by step for the three at once, so that each coefficient is loaded once and
/// used three times in a row (V8 keeps few vector constants in registers).
#[inline(always)]
fn sin_cos_wide<L: Lanes>(x: [L; 3]) -> [(L, L); 3] {
    let c = L::opaque(L::Elem::SINCOS_K);
    let (half, one) = (L::splat(c[5]), L::splat(c[6]));
    let r2 = [x[0] * x[0], x[1] * x[1], x[2] * x[2]];
    let ps = poly_3(r2, L::opaque(L::Elem::SIN_WIDE));
    let pc = poly_3(r2, L::opaque(L::Elem::COS_WIDE));
    [
        wide_terms(x[0], r2[0], ps[0], pc[0], half, one),
        wide_terms(x[1], r2[1], ps[1], pc[1], half, one),
        wide_terms(x[2], r2[2], ps[2], pc[2], half, one),
    ]
}

/// [`Lanes::poly`] of three vectors at once (the same operations in each).
#[inline(always)]
fn poly_3<L: Lanes>(t: [L; 3], p: &[L::Elem]) -> [L; 3] {
    let Some((&top, rest)) = p.split_last() else {
        return [L::splat(L::Elem::ZERO); 3];
    };
    let mut acc = [L::splat(top); 3];
    for k in rest.iter().rev() {
        let k = L::splat(*k);
        acc = [
            acc[0].mul_add(t[0], k),
            acc[1].mul_add(t[1], k),
            acc[2].mul_add(t[2], k),
        ];
    }
    acc
}

/// `sin x = x + x³·P(x²)` and `cos x = (1 − x²/2) + x⁴·Q(x²)` from `x`, `r2 = x²` and the
/// polynomials' values (the rounding of `1 − x²/2` recovered as in fdlibm's kernel).
#[inline(always)]
fn wide_terms<L: Lanes>(x: L, r2: L, ps: L, pc: L, half: L, one: L) -> (L, L) {
    let s = x + (x * r2) * ps;
    let hz = half * r2;
    let w = one - hz;
    let c = w + (((one - w) - hz) + (r2 * r2) * pc);
    (s, c)
}

/// `atan2(y, x)` in every lane, in `[−π, π]`, with the standard library's signs of zero
/// (`atan2(±0, +0) = ±0`, `atan2(±0, −0) = ±π`).
///
/// With `a = min(|x|, |y|)`, `b = max(|x|, |y|)`: `t = a/b`, or `t = (a − b)/(a + b)` (and
/// `+π/4`) when `a > b/2`, one division either way; then the odd minimax polynomial on
/// `|t| ≤ 1/2` and the octant's reflections `π/2 − r`, `π − r` and sign, added as one sum of
/// `m·π/4` (in two parts) and `±atan(t)`. The switch at `1/2` (rather than the usual
/// `tan(π/8)`) makes `a − b` exact (Sterbenz), which saves an ulp. NaN in either argument gives
/// NaN; infinite arguments give NaN (not needed by any kernel). Bounds: the module's table.
/// Derivation: `docs/derivations.md#vectorised-atan2`.
#[inline(always)]
pub(crate) fn atan2<L: Lanes>(y: L, x: L) -> L {
    let zero = L::splat(L::Elem::ZERO);
    let (ax, ay) = (x.abs(), y.abs());
    let (lo, hi) = (ax.min(ay), ax.max(ay));
    let reduce = lo.gt(hi * L::splat(L::Elem::from_f64(0.5)));
    // lo − hi and lo + hi, or lo and hi (adding +0 leaves them exact).
    let num = lo - hi.keep(reduce);
    let den = hi + lo.keep(reduce);
    // 0/0 (both arguments zero) gives t = 0 (den ≥ 0; NaN is restored below).
    let t = (num / den).keep(den.gt(zero));
    let t2 = t * t;
    let p = (t * t2) * t2.poly(L::Elem::ATAN);
    // The octant: θ = m·π/4 ± atan(t) with m ∈ {0, …, 4} (reduction: m = 1; |y| > |x|: the
    // reflection π/2 − θ; x < 0: π − θ), added in one step with π/4 in two parts, so that the
    // result is rounded once (no ulp lost to rounding π/4, π/2 or π and reflecting).
    let one = L::splat(L::Elem::ONE);
    let swap = ay.gt(ax);
    let x_neg = x.sign_negative();
    let m = one.keep(reduce);
    let m = L::select(swap, one + one - m, m);
    let four = L::splat(L::Elem::from_f64(4.0));
    let m = L::select(x_neg, four - m, m);
    let negate = (swap & !x_neg) | (x_neg & !swap);
    let [hi, lo] = L::Elem::FRAC_PI_4_SPLIT.map(L::splat);
    let r = (m * hi) + (t.neg_if(negate) + m.mul_add(lo, p.neg_if(negate)));
    // NaN (and infinite) arguments: x − x is NaN, else +0 (which leaves r ≥ 0 unchanged).
    #[allow(clippy::eq_op)]
    let r = r + ((x - x) + (y - y));
    r.neg_if(y.sign_negative())
}
