//! Quaternion kernels: dot product, Hamilton product, rotating vectors, the canonical-sign test
//! and `from_quat`'s unit rule, in scalars or SIMD lanes.

use super::Real;
use crate::math::Float;
use crate::simd::Lanes;

/// `a·b` for 4-vectors in scalars or SIMD lanes, summed in the order of glam's dot product of
/// this precision (so that, e.g., the short-way test of slerp agrees with glam's `dot`).
#[inline(always)]
pub(crate) fn dot4<L: Lanes>(a: [L; 4], b: [L; 4]) -> L {
    if <L::Elem as crate::simd::Elem>::DOT_PAIRWISE {
        (a[0] * b[0] + a[2] * b[2]) + (a[1] * b[1] + a[3] * b[3])
    } else {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
    }
}

/// The Hamilton product `a b` of quaternions `[x, y, z, w]`, in scalars or SIMD lanes (the
/// batch kernels; the per-element API uses glam's, which is SIMD within one quaternion).
#[inline(always)]
pub(crate) fn quat_mul_lanes<L: Lanes>(a: [L; 4], b: [L; 4]) -> [L; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw.mul_add(bx, ax.mul_add(bw, ay.mul_add(bz, -(az * by)))),
        aw.mul_add(by, ay.mul_add(bw, az.mul_add(bx, -(ax * bz)))),
        aw.mul_add(bz, az.mul_add(bw, ax.mul_add(by, -(ay * bx)))),
        aw.mul_add(bw, -ax.mul_add(bx, ay.mul_add(by, az * bz))),
    ]
}

/// `a × b` in scalars or SIMD lanes.
#[inline(always)]
pub(crate) fn cross3<L: Lanes>(a: [L; 3], b: [L; 3]) -> [L; 3] {
    [
        a[1].mul_add(b[2], -(a[2] * b[1])),
        a[2].mul_add(b[0], -(a[0] * b[2])),
        a[0].mul_add(b[1], -(a[1] * b[0])),
    ]
}

/// `q v q*` for a unit quaternion `q = (u, w)`, as `v + w·t + u × t` with `t = 2 u × v`
/// (15 multiply-adds), in scalars or SIMD lanes.
#[inline(always)]
pub(crate) fn rotate_lanes<L: Lanes>(q: [L; 4], v: [L; 3]) -> [L; 3] {
    let [x, y, z, w] = q;
    let u = [x, y, z];
    let c = cross3(u, v);
    let two = L::splat(L::Elem::ONE + L::Elem::ONE);
    let t = [c[0] * two, c[1] * two, c[2] * two];
    let ut = cross3(u, t);
    [
        w.mul_add(t[0], v[0] + ut[0]),
        w.mul_add(t[1], v[1] + ut[1]),
        w.mul_add(t[2], v[2] + ut[2]),
    ]
}

/// The lanes whose quaternion `[x, y, z, w]` is not in [`Rotation::canonical`] form (its first
/// non-zero component of `w, x, y, z` is negative).
#[inline(always)]
pub(crate) fn non_canonical<L: Lanes>(q: [L; 4]) -> L::Mask {
    let zero = L::splat(L::Elem::ZERO);
    let [x, y, z, w] = q;
    let neg_z = z.lt(zero);
    let neg_y = y.lt(zero) | (y.eq(zero) & neg_z);
    let neg_x = x.lt(zero) | (x.eq(zero) & neg_y);
    w.lt(zero) | (w.eq(zero) & neg_x)
}

/// The lanes whose quaternion [`Rotation::from_quat`] keeps as it is: `| |q|² − 1 | ≤ 4ε`, with
/// `|q|²` summed in glam's order, written as `1 − 4ε ≤ |q|² ≤ 1 + 4ε` (the same test: `|q|² − 1`
/// is exact for `|q|²` in `[1/2, 2]` by Sterbenz's lemma, both bounds are representable, and
/// both forms fail outside that range and for NaN), in two comparisons instead of a
/// subtraction, an absolute value and a comparison.
#[inline(always)]
pub(crate) fn unit_lanes<L: Lanes<Elem = Real>>(q: [L; 4]) -> L::Mask {
    let n2 = dot4(q, q);
    let tol = 4.0 * Real::EPSILON;
    L::splat(1.0 - tol).le(n2) & n2.le(L::splat(1.0 + tol))
}

/// The quaternion scaled to unit length as [`Rotation::from_quat`] does it (kept bit for bit
/// when already unit to `4ε`; otherwise divided by its largest component, then by its length),
/// and the mask of zero or non-finite quaternions (whose result is NaN).
#[inline(always)]
pub(crate) fn normalize_lanes<L: Lanes<Elem = Real>>(q: [L; 4]) -> ([L; 4], L::Mask) {
    let unit = unit_lanes(q);
    let m = q[0].abs().max(q[1].abs()).max(q[2].abs().max(q[3].abs()));
    let s = [q[0] / m, q[1] / m, q[2] / m, q[3] / m];
    let l = dot4(s, s).sqrt();
    // m > 0 and finite, and no NaN among the components (then |s| ∈ [1, 2]; else NaN).
    let inf = L::splat(Real::INFINITY);
    let ok = L::splat(0.0).lt(m) & m.lt(inf) & l.lt(inf);
    let nan = L::splat(Real::NAN);
    let pick = |i: usize| L::select(unit, q[i], L::select(ok, s[i] / l, nan));
    let out = [pick(0), pick(1), pick(2), pick(3)];
    (out, !(unit | ok))
}
