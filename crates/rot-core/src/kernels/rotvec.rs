//! Rotation-vector kernels on the half rotation vector `h = (θ/2)·n`: the exponential of a
//! pure quaternion and the logarithm of a unit quaternion, with Grassia's series below a small
//! cutoff, and axis-angle from and to quaternions, in scalars or SIMD lanes.
//! Derivation: `docs/derivations.md#small-angle-series`.

use super::quat::non_canonical;
use super::{consts, Quat, Real, Vec3, Vec4};
use crate::math::{self, Float};
use crate::simd::{Elem, Lanes};
use glam::Vec4Swizzles;

/// Below this half angle the series replace the closed forms (`params`, in `f32.rs`/`f64.rs`).
const CUTOFF: Real = super::params::SMALL_ANGLE_SERIES_CUTOFF;

/// `exp` of the pure quaternion `(h, 0)`: the unit quaternion `(sin|h|/|h| · h, cos|h|)`,
/// the rotation by `2|h|` about `h`.
///
/// Below the cutoff, `sinc φ = 1 − φ²/6 + φ⁴/120` and `cos φ = 1 − φ²/2 + φ⁴/24` (Grassia 1998,
/// eq. 5 and 6, written for the half angle). If `|h|²` overflows (`|h| > 1e154` in f64, `1e19`
/// in f32), the norm is taken on `h` scaled by its largest component; if even `|h|` overflows,
/// the angle is clamped to `Real::MAX` (its ulp there is far beyond 2π: any angle about the
/// axis is as right as any other). Never NaN for finite `h`.
#[inline]
pub(crate) fn exp_pure(h: Vec3) -> Quat {
    // One lane: below the cutoff only the series is evaluated (the operations of the lanes'
    // series, so the same bits as their selection), without the call to `sin_cos`; the rare
    // overflow branches to the out-of-line `exp_pure_huge` itself (what `fix_lanes` would call
    // for the lane), so the common result stays in registers.
    let [x, y, z] = h.to_array();
    let phi2 = x * x + y * y + z * z;
    if phi2 < CUTOFF * CUTOFF {
        let (sinc, cos) = exp_series::<Real>(phi2);
        return Quat::from_xyzw(x * sinc, y * sinc, z * sinc, cos);
    }
    let (out, huge) = exp_pure_parts::<Real>(h.to_array());
    if huge {
        return exp_pure_huge(h);
    }
    Quat::from_array(out)
}

/// `q · exp(h)` (`exp_on_left` false) or `exp(h) · q` (true) for the pure quaternion `(h, 0)`,
/// not renormalised, as the four components `[x, y, z, w]`: the product of [`exp_pure`] with
/// `q`, for the exact integration step.
///
/// Up to `|h| ≤ π/4` (a quarter turn of the rotation per step, at any angle below it),
/// `sinc φ` and `cos φ` come from `φ² = |h|²` alone, as `sinc φ = 1 + φ²·P(φ²)` and
/// `cos φ = (1 − φ²/2) + φ⁴·Q(φ²)` with the minimax polynomials of the vector maths' `sin_cos`
/// (`vmath.rs`, fitted on `|φ| ≤ π/4`), the rounding of `1 − φ²/2` recovered as in fdlibm's
/// kernel, by Estrin's scheme: no square root, division or library call, and the same
/// operations at every angle below, tiny ones included. The product is split as
/// `sinc φ · (q ⊗ (h, 0)) + cos φ · q`, whose first factor does not wait for the polynomials.
/// Beyond (or for non-finite `h`) it is the product with [`exp_pure`]'s closed form, out of
/// line.
#[inline(always)]
pub(crate) fn mul_exp_pure(q: Quat, h: Vec3, exp_on_left: bool) -> Vec4 {
    let [x, y, z] = h.to_array();
    let phi2 = x * x + y * y + z * z;
    let quarter = consts::FRAC_PI_4;
    if phi2 <= quarter * quarter {
        let q = Vec4::from(q);
        let a = mul_pure(q, Vec4::new(x, y, z, 0.0), exp_on_left);
        let (sinc, cos) = exp_poly(phi2, <Real as Elem>::SIN, <Real as Elem>::COS);
        a * sinc + q * cos
    } else {
        // Beyond the interval, or NaN.
        Vec4::from(mul_exp_pure_far(q, x, y, z, phi2, exp_on_left))
    }
}

/// `q ⊗ (h, 0)` (`h_on_left` false) or `(h, 0) ⊗ q` (true) for `h = (x, y, z, 0)`:
/// `(q_w h ± q_v × h, −q_v · h)`, by lane shuffles.
#[inline(always)]
fn mul_pure(q: Vec4, h: Vec4, h_on_left: bool) -> Vec4 {
    // The terms of x, y, z: q_w h, the two halves of the cross product; w gathers −q_x h_x,
    // −q_y h_y and −q_z h_z from the same three products.
    let sign = if h_on_left {
        Vec4::new(-1.0, -1.0, -1.0, 1.0)
    } else {
        Vec4::ONE
    };
    let b = q.wwwz() * h.xyzz() + sign * (q.yzxx() * h.zxyx());
    let c = sign * (q.zxyy() * h.yzxy());
    b * Vec4::new(1.0, 1.0, 1.0, -1.0) - c
}

/// [`mul_exp_pure`] beyond the polynomials' interval (out of line: steps of more than a quarter
/// turn are rare), from the components of `h` and `phi2 = |h|²` as scalars, so that the
/// common path keeps them in registers. There `|h| > π/4`, far above the series' cutoff: the
/// exponential is [`exp_pure`]'s closed form, or its scaled form if `|h|²` overflowed (or is
/// NaN).
#[cold]
#[inline(never)]
fn mul_exp_pure_far(q: Quat, x: Real, y: Real, z: Real, phi2: Real, exp_on_left: bool) -> Quat {
    let e = if phi2 <= Real::MAX {
        let phi = math::sqrt(phi2);
        let (s, c) = math::sin_cos(phi);
        let sinc = s / phi;
        Quat::from_xyzw(x * sinc, y * sinc, z * sinc, c)
    } else {
        exp_pure_huge(Vec3::new(x, y, z))
    };
    if exp_on_left {
        e * q
    } else {
        q * e
    }
}

/// `(sinc φ, cos φ)` from `φ²` by the polynomials `ps` (of `sin`) and `pc` (of `cos`) of the
/// vector maths, on their interval (see [`mul_exp_pure`]).
#[inline(always)]
fn exp_poly(phi2: Real, ps: &[Real], pc: &[Real]) -> (Real, Real) {
    let phi4 = phi2 * phi2;
    let sinc = 1.0 + phi2 * estrin(phi2, phi4, ps);
    let hz = 0.5 * phi2;
    let w = 1.0 - hz;
    let cos = w + (((1.0 - w) - hz) + phi4 * estrin(phi2, phi4, pc));
    (sinc, cos)
}

/// `Σ p[k]·t^k` by Estrin's scheme (pairs `p[2k] + p[2k+1]·t`, then pairs of pairs with `t²`,
/// and so on; a last odd coefficient joins with its power of `t`): about half the dependent
/// steps of Horner's rule. `t2` is `t²`; for 3, 4, 6 or 8 coefficients (Horner's rule for others).
#[inline(always)]
fn estrin(t: Real, t2: Real, p: &[Real]) -> Real {
    let pair = |k: usize| p[k] + p[k + 1] * t;
    match p.len() {
        3 => pair(0) + p[2] * t2,
        4 => pair(0) + pair(2) * t2,
        6 => (pair(0) + pair(2) * t2) + (t2 * t2) * pair(4),
        8 => (pair(0) + pair(2) * t2) + (t2 * t2) * (pair(4) + pair(6) * t2),
        _ => p.iter().rev().fold(0.0, |acc, &c| acc * t + c),
    }
}

/// [`exp_pure`] in scalars or SIMD lanes: the series and the closed form are both evaluated and
/// selected per lane; lanes whose `|h|²` overflows (or is NaN) take the scalar path.
#[inline(always)]
pub(crate) fn exp_pure_lanes<L: Lanes<Elem = Real>>(h: [L; 3]) -> [L; 4] {
    let (out, huge) = exp_pure_parts(h);
    if L::any(huge) {
        let [x, y, z] = h;
        return fix_lanes(huge, out, |i| {
            exp_pure_huge(Vec3::new(x.lane(i), y.lane(i), z.lane(i))).to_array()
        });
    }
    out
}

/// The closed form and the series of [`exp_pure_lanes`], selected per lane, and the lanes whose
/// `|h|²` overflowed (or is NaN), whose result is to be replaced.
#[inline(always)]
fn exp_pure_parts<L: Lanes<Elem = Real>>(h: [L; 3]) -> ([L; 4], L::Mask) {
    let [x, y, z] = h;
    let phi2 = x * x + y * y + z * z;
    let small = phi2.lt(L::splat(CUTOFF * CUTOFF));
    let (series_sinc, series_cos) = exp_series(phi2);
    let phi = phi2.sqrt();
    let (s, c) = phi.sin_cos();
    let sinc = L::select(small, series_sinc, s / phi);
    let cos = L::select(small, series_cos, c);
    // |h|² overflowed (or h is not finite: garbage in, garbage out, but no panic).
    let huge = !phi2.le(L::splat(Real::MAX));
    ([x * sinc, y * sinc, z * sinc, cos], huge)
}

/// The series of [`exp_pure`] below the cutoff: `(sinc φ, cos φ)` from `φ² = |h|²`.
#[inline(always)]
fn exp_series<L: Lanes<Elem = Real>>(phi2: L) -> (L, L) {
    let one = L::splat(1.0);
    let sinc = one - phi2 * (L::splat(1.0 / 6.0) - phi2 * L::splat(1.0 / 120.0));
    let cos = one - phi2 * (L::splat(0.5) - phi2 * L::splat(1.0 / 24.0));
    (sinc, cos)
}

/// `out` with the lanes of `mask` replaced by `f(lane)` (kept out of line: it is rare).
#[cold]
#[inline(never)]
pub(crate) fn fix_lanes<L: Lanes, const K: usize>(
    mask: L::Mask,
    out: [L; K],
    f: impl Fn(usize) -> [L::Elem; K],
) -> [L; K] {
    let bits = L::bitmask(mask);
    let mut lanes: [[L::Elem; K]; 16] = [[L::Elem::ZERO; K]; 16];
    for (i, lane) in lanes.iter_mut().enumerate().take(L::LANES) {
        *lane = if bits & (1 << i) != 0 {
            f(i)
        } else {
            core::array::from_fn(|c| out[c].lane(i))
        };
    }
    core::array::from_fn(|c| L::from_fn(|i| lanes[i % 16][c]))
}

/// [`exp_pure`] for `|h|²` beyond `Real::MAX` (or not finite); out of line, as it is rare.
#[cold]
#[inline(never)]
fn exp_pure_huge(h: Vec3) -> Quat {
    let m = h.abs().max_element();
    let u = h / m;
    let l = u.length();
    let mut phi = m * l;
    if phi > Real::MAX {
        phi = Real::MAX;
    }
    let (s, c) = math::sin_cos(phi);
    let v = u * (s / l);
    Quat::from_xyzw(v.x, v.y, v.z, c)
}

/// `ln` of a unit quaternion `q = (v, w)` with `w ≥ 0`, as the vector part `(θ/2)·n` of the
/// pure quaternion: `atan2(|v|, w)/|v| · v`, so `|result| ≤ π/2`.
///
/// Below the cutoff, `atan2(s, w)/s = (1/w)·(1 − t²/3 + t⁴/5)` with `t = s/w` (the atan series,
/// which keeps the result consistent with the closed form even for a quaternion a few ulp off
/// unit length). Assumes `w ≥ 0` (then `w ≈ 1` in the series branch): garbage in, garbage out
/// otherwise, never a panic.
#[inline]
pub(crate) fn ln_unit(q: Quat) -> Vec3 {
    Vec3::from_array(ln_unit_lanes::<Real>(q.to_array()))
}

/// [`ln_unit`] in scalars or SIMD lanes (series and closed form selected per lane).
#[inline(always)]
pub(crate) fn ln_unit_lanes<L: Lanes<Elem = Real>>(q: [L; 4]) -> [L; 3] {
    let [x, y, z, w] = q;
    let s2 = x * x + y * y + z * z;
    let small = s2.lt(L::splat(CUTOFF * CUTOFF));
    let t2 = s2 / (w * w);
    let series = (L::splat(1.0) - t2 * (L::splat(1.0 / 3.0) - t2 * L::splat(1.0 / 5.0))) / w;
    let s = s2.sqrt();
    let factor = L::select(small, series, s.atan2(w) / s);
    [x * factor, y * factor, z * factor]
}

/// The quaternion `(sin(θ/2)·n, cos(θ/2))` of a unit axis `n` and angle `θ`, in scalars or SIMD
/// lanes.
#[inline(always)]
pub(crate) fn quat_from_axis_angle_lanes<L: Lanes<Elem = Real>>(axis: [L; 3], angle: L) -> [L; 4] {
    let (s, c) = (L::splat(0.5) * angle).sin_cos();
    [axis[0] * s, axis[1] * s, axis[2] * s, c]
}

/// `[axis, angle]` of the quaternion in canonical form, as [`Rotation::to_axis_angle`]: the
/// axis is the vector part normalised after scaling by its largest component, the angle
/// `2·atan2(|v|, w)`; a zero vector part gives `+x` and 0.
#[inline(always)]
pub(crate) fn axis_angle_lanes<L: Lanes<Elem = Real>>(q: [L; 4]) -> [L; 4] {
    let flip = non_canonical(q);
    let [x, y, z, w] = [
        q[0].neg_if(flip),
        q[1].neg_if(flip),
        q[2].neg_if(flip),
        q[3].neg_if(flip),
    ];
    let zero = L::splat(0.0);
    let m = x.abs().max(y.abs()).max(z.abs());
    let null = m.eq(zero);
    let m1 = L::select(null, L::splat(1.0), m);
    let u = [x / m1, y / m1, z / m1];
    let l = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
    let l1 = L::select(null, L::splat(1.0), l);
    let angle = L::splat(2.0) * (l * m).atan2(w);
    [
        L::select(null, L::splat(1.0), u[0] / l1),
        L::select(null, zero, u[1] / l1),
        L::select(null, zero, u[2] / l1),
        L::select(null, zero, angle),
    ]
}
