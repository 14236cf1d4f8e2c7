//! Rotation-vector kernels on the half rotation vector `h = (θ/2)·n`: the exponential of a
//! pure quaternion (by the vector maths' minimax polynomials in `|h|²` up to half a turn of the
//! rotation, the closed form beyond) and the logarithm of a unit quaternion (with Grassia's
//! series below a small cutoff), and axis-angle from and to quaternions, in scalars or SIMD
//! lanes. Derivation: `docs/derivations.md#small-angle-series`.

use super::quat::non_canonical;
use super::{consts, Quat, Real, Vec3, Vec4};
use crate::math::{self, Float};
use crate::simd::{all_lanes, Elem, Lanes};
use glam::Vec4Swizzles;

/// Below this half angle the logarithm's series replaces its closed form (`params`, in `f32.rs`/`f64.rs`).
const CUTOFF: Real = super::params::SMALL_ANGLE_SERIES_CUTOFF;

/// `exp` of the pure quaternion `(h, 0)`: the unit quaternion `(sin|h|/|h| · h, cos|h|)`,
/// the rotation by `2|h|` about `h`.
///
/// `sinc φ` and `cos φ` come from `φ² = |h|²` alone by [`exp_poly`] with the wide minimax
/// polynomials of the vector maths' `sin_cos` (`vmath.rs`, fitted on `|φ| ≤ π/2`) up to
/// `WIDE_LIMIT` (a little above `π/2`: every canonical rotation vector, `|θ| ≤ π`), with no
/// square root, division or library call; tiny and subnormal `h` need no series (the
/// polynomials are exact to rounding there, and `|h|²` may underflow). Beyond, out of line, see
/// [`exp_pure_far`]. Never NaN for finite `h`.
///
/// One copy per precision in wasm and on bare-metal targets (not inlined into each caller: code
/// size); inlined elsewhere.
#[cfg_attr(any(target_arch = "wasm32", target_os = "none"), inline(never))]
#[cfg_attr(not(any(target_arch = "wasm32", target_os = "none")), inline)]
pub(crate) fn exp_pure(h: Vec3) -> Quat {
    let [x, y, z] = h.to_array();
    let phi2 = x * x + y * y + z * z;
    let wide = <Real as Elem>::WIDE_LIMIT;
    if phi2 <= wide * wide {
        let (sinc, cos) = exp_poly(phi2, <Real as Elem>::SIN_WIDE, <Real as Elem>::COS_WIDE);
        return Quat::from_xyzw(x * sinc, y * sinc, z * sinc, cos);
    }
    // Beyond the interval, or NaN.
    exp_pure_far(x, y, z, phi2)
}

/// `q · exp(h)` (`exp_on_left` false) or `exp(h) · q` (true) for the pure quaternion `(h, 0)`,
/// not renormalised, as the four components `[x, y, z, w]`: the product of [`exp_pure`] with
/// `q`, for the exact integration step.
///
/// Up to `|h| ≤ π/4` (a quarter turn of the rotation per step, at any angle below it),
/// `sinc φ` and `cos φ` come from `φ² = |h|²` alone by [`exp_poly`], as `sinc φ = 1 + φ²·P(φ²)`
/// and `cos φ = (1 − φ²/2) + φ⁴·Q(φ²)` with the minimax polynomials of the vector maths'
/// `sin_cos` (`vmath.rs`, fitted on `|φ| ≤ π/4`), by Estrin's scheme: no square root, division
/// or library call, and the same operations at every angle below, tiny ones included. The
/// product is split as `sinc φ · (q ⊗ (h, 0)) + cos φ · q`, whose first factor does not wait
/// for the polynomials. Beyond (or for non-finite `h`) it is the product with
/// [`exp_pure_far`]'s closed form, out of line.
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
/// turn are rare): the product with [`exp_pure_far`].
#[cold]
#[inline(never)]
fn mul_exp_pure_far(q: Quat, x: Real, y: Real, z: Real, phi2: Real, exp_on_left: bool) -> Quat {
    let e = exp_pure_far(x, y, z, phi2);
    if exp_on_left {
        e * q
    } else {
        q * e
    }
}

/// `(sinc φ, cos φ)` from `φ²` by the polynomials `ps` (of `sin`) and `pc` (of `cos`) of the
/// vector maths, on their interval: `sinc φ = 1 + φ²·P(φ²)`, the rounding of its leading sum
/// `1 + p₀φ²` recovered (Dekker's Fast2Sum, `|p₀φ²| < 1`) and added back with the rest, and
/// [`cos_poly`].
#[inline(always)]
fn exp_poly<L: Lanes<Elem = Real>>(phi2: L, ps: &[Real], pc: &[Real]) -> (L, L) {
    let one = L::splat(1.0);
    let phi4 = phi2 * phi2;
    let a = L::splat(ps[0]) * phi2;
    let s = one + a;
    let e = (one - s) + a;
    let sinc = s + (e + phi4 * estrin(phi2, phi4, &ps[1..]));
    (sinc, cos_poly(phi2, phi4, pc))
}

/// `cos φ = (1 − φ²/2) + φ⁴·Q(φ²)` from `φ²` and `φ⁴` by the polynomial `pc` of the vector
/// maths, the rounding of `1 − φ²/2` recovered as in fdlibm's kernel.
#[inline(always)]
fn cos_poly<L: Lanes<Elem = Real>>(phi2: L, phi4: L, pc: &[Real]) -> L {
    let one = L::splat(1.0);
    let hz = L::splat(0.5) * phi2;
    let w = one - hz;
    w + (((one - w) - hz) + phi4 * estrin(phi2, phi4, pc))
}

/// `Σ p[k]·t^k` by Estrin's scheme (pairs `p[2k] + p[2k+1]·t`, then pairs of pairs with `t²`,
/// and so on; a last odd coefficient joins with its power of `t`): about half the dependent
/// steps of Horner's rule. `t2` is `t²`; for 2 to 8 coefficients (Horner's rule for others).
#[inline(always)]
fn estrin<L: Lanes<Elem = Real>>(t: L, t2: L, p: &[Real]) -> L {
    let c = |k: usize| L::splat(p[k]);
    let pair = |k: usize| c(k) + c(k + 1) * t;
    let t4 = t2 * t2;
    match p.len() {
        2 => pair(0),
        3 => pair(0) + c(2) * t2,
        4 => pair(0) + pair(2) * t2,
        5 => (pair(0) + pair(2) * t2) + t4 * c(4),
        6 => (pair(0) + pair(2) * t2) + t4 * pair(4),
        7 => (pair(0) + pair(2) * t2) + t4 * (pair(4) + c(6) * t2),
        8 => (pair(0) + pair(2) * t2) + t4 * (pair(4) + pair(6) * t2),
        _ => p
            .iter()
            .rev()
            .fold(L::splat(0.0), |a, &k| a * t + L::splat(k)),
    }
}

/// The exponential by its closed form for any `phi2 = |h|²`: [`exp_pure`] beyond `WIDE_LIMIT`
/// and the step beyond `π/4` (out of line: rotations of more than half a turn, steps of more
/// than a quarter turn, are rare), from the components of `h` and `phi2` as scalars, so that the
/// common path keeps them in registers: [`exp_closed`], or [`exp_pure_huge`] if `|h|²`
/// overflowed (or is NaN).
#[cold]
#[inline(never)]
fn exp_pure_far(x: Real, y: Real, z: Real, phi2: Real) -> Quat {
    if phi2 <= Real::MAX {
        let (sinc, cos) = exp_closed::<Real>(phi2);
        Quat::from_xyzw(x * sinc, y * sinc, z * sinc, cos)
    } else {
        exp_pure_huge(Vec3::new(x, y, z))
    }
}

/// The closed form `(sin φ / φ, cos φ)` from `φ² = |h|²` (finite, beyond the polynomials'
/// interval), in scalars (the library's `sin_cos`) or SIMD lanes (the vector maths').
#[inline(always)]
fn exp_closed<L: Lanes<Elem = Real>>(phi2: L) -> (L, L) {
    let phi = phi2.sqrt();
    let (s, c) = phi.sin_cos();
    (s / phi, c)
}

/// [`exp_pure`] in scalars or SIMD lanes: lanes within `WIDE_LIMIT` take [`exp_poly`],
/// the same bits as [`exp_pure`] on every backend; lanes beyond take [`exp_closed`], selected
/// per lane and computed only when some lane needs it (the same bits as [`exp_pure`] in scalars,
/// within the vector `sin_cos`'s bound of them in vectors); lanes whose `|h|²` overflows (or is
/// NaN) take the scalar path.
#[inline(always)]
pub(crate) fn exp_pure_lanes<L: Lanes<Elem = Real>>(h: [L; 3]) -> [L; 4] {
    let [x, y, z] = h;
    let phi2 = x * x + y * y + z * z;
    let (sinc, cos) = exp_poly(phi2, <Real as Elem>::SIN_WIDE, <Real as Elem>::COS_WIDE);
    let wide = <Real as Elem>::WIDE_LIMIT;
    let inside = phi2.le(L::splat(wide * wide));
    if L::bitmask(inside) == all_lanes::<L>() {
        return [x * sinc, y * sinc, z * sinc, cos];
    }
    let (far_sinc, far_cos) = exp_closed(phi2);
    let sinc = L::select(inside, sinc, far_sinc);
    let cos = L::select(inside, cos, far_cos);
    let out = [x * sinc, y * sinc, z * sinc, cos];
    // |h|² overflowed (or h is not finite: garbage in, garbage out, but no panic).
    let huge = !phi2.le(L::splat(Real::MAX));
    if L::any(huge) {
        return fix_lanes(huge, out, |i| {
            exp_pure_huge(Vec3::new(x.lane(i), y.lane(i), z.lane(i))).to_array()
        });
    }
    out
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
///
/// The norm is taken on `h` scaled by its largest component; if even `|h|` overflows, the angle
/// is clamped to `Real::MAX` (its ulp there is far beyond 2π: any angle about the axis is as
/// right as any other).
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
