//! Arc kernels: slerp by Eberly's polynomial on the half arc, the short-way alignment and nlerp,
//! written once for glam's `Vec4` and for SIMD lanes.
//! Derivation: `docs/derivations.md#slerp-polynomial`.

use super::params::{SLERP_U, SLERP_V};
use super::quat::dot4;
use super::{Real, Vec4};
use crate::simd::{Elem, Lanes};

/// `sin(xφ)/sin φ` for `y = cos φ − 1`: Eberly's nested polynomial
/// `x·(1 + y·c₁·(1 + y·c₂·(…)))` with `cᵢ = x²·uᵢ − vᵢ` (`params::SLERP_U`, `SLERP_V`).
#[inline(always)]
fn sin_ratio<L: Lanes<Elem = Real>>(x: L, y: L) -> L {
    let one = L::splat(1.0);
    let x2 = x * x;
    let mut acc = one;
    let mut i = SLERP_U.len();
    while i > 0 {
        i -= 1;
        // one + y·(x²·u − v)·acc, fused where the lanes have FMA (the same value otherwise).
        // `x²·u − v` depends on `t` only: computed once per batch (hoisted out of the loop).
        let c = x2.mul_add(L::splat(SLERP_U[i]), -L::splat(SLERP_V[i]));
        acc = (y * c).mul_add(acc, one);
    }
    x * acc
}

/// `(sin(sφ)/sin φ, sin((1−s)φ)/sin φ)`: [`sin_ratio`] at `s` and `1 − s` (exact for `s` in
/// `[0, 1]`), in every SIMD lane for `batch`; for one lane, both at once in two lanes of the
/// target's baseline vector (the same arithmetic, in one vector pass).
#[inline(always)]
fn sin_ratios<L: Lanes<Elem = Real>>(s: L, y: L) -> (L, L) {
    type P = <Real as Elem>::Pair;
    if L::LANES == 1 && P::LANES >= 2 {
        let (s, y) = (s.lane(0), y.lane(0));
        let x = P::from_fn(|i| if i == 0 { s } else { 1.0 - s });
        let r = sin_ratio(x, P::splat(y));
        return (L::splat(r.lane(0)), L::splat(r.lane(1)));
    }
    (sin_ratio(s, y), sin_ratio(L::splat(1.0) - s, y))
}

/// A quaternion as slerp's kernel sees it, a 4-vector with scalars `S`: glam's `Vec4` (SIMD
/// within one quaternion, scalars `Real`) for the per-element API, or `[L; 4]` (one quaternion
/// per lane of `L`) for the batch kernels. The kernel below is written once over this.
pub(crate) trait Quat4: Copy {
    /// The scalars (one per quaternion).
    type S: Lanes<Elem = Real>;
    /// `self + o`.
    fn add(self, o: Self) -> Self;
    /// `self · o`, summed in glam's order for this precision (see `dot4`).
    fn dot(self, o: Self) -> Self::S;
    /// `self·wa + o·wb`.
    fn weighted(self, wa: Self::S, o: Self, wb: Self::S) -> Self;
    /// `−self` where `m`.
    fn neg_if(self, m: <Self::S as Lanes>::Mask) -> Self;
}

impl Quat4 for Vec4 {
    type S = Real;
    #[inline(always)]
    fn add(self, o: Vec4) -> Vec4 {
        self + o
    }
    #[inline(always)]
    fn dot(self, o: Vec4) -> Real {
        Vec4::dot(self, o)
    }
    #[inline(always)]
    fn weighted(self, wa: Real, o: Vec4, wb: Real) -> Vec4 {
        self * wa + o * wb
    }
    #[inline(always)]
    fn neg_if(self, m: bool) -> Vec4 {
        if m {
            -self
        } else {
            self
        }
    }
}

impl<L: Lanes<Elem = Real>> Quat4 for [L; 4] {
    type S = L;
    #[inline(always)]
    fn add(self, o: [L; 4]) -> [L; 4] {
        [
            self[0] + o[0],
            self[1] + o[1],
            self[2] + o[2],
            self[3] + o[3],
        ]
    }
    #[inline(always)]
    fn dot(self, o: [L; 4]) -> L {
        dot4(self, o)
    }
    #[inline(always)]
    fn weighted(self, wa: L, o: [L; 4], wb: L) -> [L; 4] {
        [
            self[0].mul_add(wa, o[0] * wb),
            self[1].mul_add(wa, o[1] * wb),
            self[2].mul_add(wa, o[2] * wb),
            self[3].mul_add(wa, o[3] * wb),
        ]
    }
    #[inline(always)]
    fn neg_if(self, m: L::Mask) -> [L; 4] {
        [
            self[0].neg_if(m),
            self[1].neg_if(m),
            self[2].neg_if(m),
            self[3].neg_if(m),
        ]
    }
}

/// The point at `t ∈ [0, 1]` on the great arc from `a` to `b` (quaternions `[x, y, z, w]`),
/// assuming `a·b ≥ 0` and unit inputs: the trigonometry-free, branch-free kernel on the half
/// arc, for one quaternion (`Vec4`) or one per SIMD lane (`batch`).
#[inline(always)]
pub(crate) fn arc_poly<Q: Quat4>(a: Q, b: Q, t: Q::S) -> Q {
    let sum = a.add(b);
    // |a + b| = 2 cos φ ∈ [√2, 2] for unit a, b with a·b ≥ 0: never zero.
    let len = sum.dot(sum).sqrt();
    let one = Q::S::splat(1.0);
    let two = Q::S::splat(2.0);
    let inv_len = one / len;
    let y = Q::S::splat(0.5) * len - one;
    let lower = t.le(Q::S::splat(0.5));
    // Both exact in binary floating point for t in [0, 1].
    let s = Q::S::select(lower, two * t, two * t - one);
    let (far, near) = sin_ratios(s, y);
    // Lower half: near·a + far·m; upper half: near·m + far·b; with m = (a + b)/len.
    let far_m = far * inv_len;
    let near_m = near * inv_len;
    let wa = Q::S::select(lower, near + far_m, near_m);
    let wb = Q::S::select(lower, far_m, near_m + far);
    a.weighted(wa, b, wb)
}

/// `b` or `−b`, whichever is on `a`'s hemisphere (`a·b ≥ 0`), for one quaternion or lanes.
#[inline(always)]
pub(crate) fn align<Q: Quat4>(a: Q, b: Q) -> Q {
    b.neg_if(a.dot(b).lt(Q::S::splat(0.0)))
}

/// Normalised linear interpolation `(1 − t)·a + t·b` (no hemisphere flip), scaled by the
/// largest component before the norm is taken (no overflow or underflow), and whether it was
/// degenerate (zero or not finite; the caller substitutes `a`).
#[inline(always)]
pub(crate) fn nlerp_lanes<L: Lanes<Elem = Real>>(a: [L; 4], b: [L; 4], t: L) -> ([L; 4], L::Mask) {
    let u = L::splat(1.0) - t;
    let v = [
        a[0] * u + b[0] * t,
        a[1] * u + b[1] * t,
        a[2] * u + b[2] * t,
        a[3] * u + b[3] * t,
    ];
    let m = v[0].abs().max(v[1].abs()).max(v[2].abs().max(v[3].abs()));
    let s = [v[0] / m, v[1] / m, v[2] / m, v[3] / m];
    let l = dot4(s, s).sqrt();
    // m > 0 and finite (false for NaN).
    let ok = L::splat(0.0).lt(m) & m.lt(L::splat(Real::INFINITY));
    ([s[0] / l, s[1] / l, s[2] / l, s[3] / l], !ok)
}
