//! The C2 rotation spline of scipy's `RotationSpline`: per segment a cubic in the rotation
//! vector relative to the segment's first key, with the rates at the keys chosen so that the
//! angular acceleration is continuous; solved by Newton's method to a stated residual.
//! Derivation: `docs/derivations.md#c2-rotation-spline`.

use super::super::Mat3;
use super::{exp_pure, ln_short, rel, v4, Error, Real, Rotation, Vec3};
use crate::math;

/// The coefficients `k(n)` of the rotation-vector calculus below, as power series in `x = n²`
/// (`n = |r|`) up to a cutoff and closed forms above it.
mod coef {
    use super::{math, Real};

    /// `n!` in the precision (exact for the factorials used here up to rounding).
    const fn fact(n: u32) -> Real {
        let mut f: Real = 1.0;
        let mut i = 2;
        while i <= n {
            f *= i as Real;
            i += 1;
        }
        f
    }

    const TERMS: usize = 12;

    /// `(1 − cos n)/n² = Σ (−1)ᵐ xᵐ/(2m+2)!`.
    const K1: [Real; TERMS] = {
        let mut c = [0.0; TERMS];
        let mut m = 0;
        while m < TERMS {
            let s = if m % 2 == 0 { 1.0 } else { -1.0 };
            c[m] = s / fact(2 * m as u32 + 2);
            m += 1;
        }
        c
    };
    /// `(n − sin n)/n³ = Σ (−1)ᵐ xᵐ/(2m+3)!`.
    const K2: [Real; TERMS] = {
        let mut c = [0.0; TERMS];
        let mut m = 0;
        while m < TERMS {
            let s = if m % 2 == 0 { 1.0 } else { -1.0 };
            c[m] = s / fact(2 * m as u32 + 3);
            m += 1;
        }
        c
    };
    /// `(2(1 − cos n) − n sin n)/n⁴ = Σ (−1)ⁱ 2(i+1)/(2i+4)! xⁱ`.
    const Q1: [Real; TERMS] = {
        let mut c = [0.0; TERMS];
        let mut i = 0;
        while i < TERMS {
            let s = if i % 2 == 0 { 1.0 } else { -1.0 };
            c[i] = s * 2.0 * (i as Real + 1.0) / fact(2 * i as u32 + 4);
            i += 1;
        }
        c
    };
    /// `(3 sin n − n cos n − 2n)/n⁵ = Σ (−1)ⁱ⁺¹ 2(i+1)/(2i+5)! xⁱ`.
    const Q2: [Real; TERMS] = {
        let mut c = [0.0; TERMS];
        let mut i = 0;
        while i < TERMS {
            let s = if i % 2 == 0 { -1.0 } else { 1.0 };
            c[i] = s * 2.0 * (i as Real + 1.0) / fact(2 * i as u32 + 5);
            i += 1;
        }
        c
    };
    /// `(1 − (n/2) cot(n/2))/n² = Σₖ |B₂ₖ|/(2k)! xᵏ⁻¹` (Bernoulli numbers `B₂ … B₂₂`).
    const KA: [Real; 11] = {
        const B: [(Real, Real); 11] = [
            (1.0, 6.0),
            (1.0, 30.0),
            (1.0, 42.0),
            (1.0, 30.0),
            (5.0, 66.0),
            (691.0, 2730.0),
            (7.0, 6.0),
            (3617.0, 510.0),
            (43867.0, 798.0),
            (174611.0, 330.0),
            (854513.0, 138.0),
        ];
        let mut c = [0.0; 11];
        let mut k = 0;
        while k < 11 {
            c[k] = B[k].0 / B[k].1 / fact(2 * k as u32 + 2);
            k += 1;
        }
        c
    };

    #[inline]
    fn horner(c: &[Real], x: Real) -> Real {
        c.iter().rev().fold(0.0, |acc, &ci| acc * x + ci)
    }

    /// Below `n = 2` the series (12 terms: the first dropped one is under 1e-19 relative);
    /// above, the closed forms, whose cancellation costs at most a few hundred ulp at `n = 2`.
    const SERIES_X: Real = 4.0;

    /// `[k1, k2, q1, q2]` of `n² = x`: `(1 − cos n)/n²`, `(n − sin n)/n³`, and the two
    /// coefficients of the quadratic term of the angular acceleration.
    #[inline]
    pub(super) fn all(x: Real) -> [Real; 4] {
        if x < SERIES_X {
            return [
                horner(&K1, x),
                horner(&K2, x),
                horner(&Q1, x),
                horner(&Q2, x),
            ];
        }
        let n = math::sqrt(x);
        let (sh, ch) = math::sin_cos(0.5 * n);
        let (s, c) = (2.0 * sh * ch, 1.0 - 2.0 * sh * sh);
        let one_minus_cos = 2.0 * sh * sh;
        [
            one_minus_cos / x,
            (n - s) / (x * n),
            (2.0 * one_minus_cos - n * s) / (x * x),
            (3.0 * s - n * c - 2.0 * n) / (x * x * n),
        ]
    }

    /// `(1 − (n/2) cot(n/2))/n²` for `n = √x ≤ π` (the rotation vectors between keys).
    #[inline]
    pub(super) fn ka(x: Real) -> Real {
        if x < 1.0 {
            return horner(&KA, x);
        }
        let n = math::sqrt(x);
        let (s, c) = math::sin_cos(0.5 * n);
        (1.0 - 0.5 * n * c / s) / x
    }
}

/// `[r]×`, the cross-product matrix: `skew(r) v = r × v`.
#[inline]
fn skew(r: Vec3) -> Mat3 {
    Mat3::from_cols(
        Vec3::new(0.0, r.z, -r.y),
        Vec3::new(-r.z, 0.0, r.x),
        Vec3::new(r.y, -r.x, 0.0),
    )
}

/// `a bᵀ`.
#[inline]
fn outer(a: Vec3, b: Vec3) -> Mat3 {
    Mat3::from_cols(a * b.x, a * b.y, a * b.z)
}

/// The body angular rate of `R exp(r)` from `ṙ`: `ω = J(r) ṙ` with the right Jacobian
/// `J(r) = I − k1 [r]× + k2 [r]×²`.
#[inline]
fn rate(r: Vec3, rd: Vec3, k: &[Real; 4]) -> Vec3 {
    let c = r.cross(rd);
    rd - k[0] * c + k[1] * r.cross(c)
}

/// `J(r)⁻¹ ω = ω + ½ r × ω + kA r × (r × ω)`: the derivative of the rotation vector from the
/// body rate.
#[inline]
fn rotvec_dot(r: Vec3, w: Vec3, ka: Real) -> Vec3 {
    let c = r.cross(w);
    w + 0.5 * c + ka * r.cross(c)
}

/// The quadratic term of the angular acceleration, `α = J(r) r̈ + n(r, ṙ)`:
/// `n = (r·ṙ)(q1 r×ṙ + q2 r×(r×ṙ)) + k2 ṙ×(r×ṙ)`.
#[inline]
fn nonlinear(r: Vec3, rd: Vec3, k: &[Real; 4]) -> Vec3 {
    let dp = r.dot(rd);
    let cp = r.cross(rd);
    dp * (k[2] * cp + k[3] * r.cross(cp)) + k[1] * rd.cross(cp)
}

/// `∂n/∂ṙ` of [`nonlinear`].
#[inline]
fn nonlinear_jacobian(r: Vec3, rd: Vec3, k: &[Real; 4]) -> Mat3 {
    let dp = r.dot(rd);
    let cp = r.cross(rd);
    let s = skew(r);
    let s2 = s * s;
    (s * k[2] + s2 * k[3]) * dp
        + outer(k[2] * cp + k[3] * r.cross(cp), r)
        + (outer(r, rd) * 2.0 - Mat3::from_diagonal(Vec3::splat(dp)) - outer(rd, r)) * k[1]
}

/// `J(r)⁻¹` and `J(r)` as matrices.
#[inline]
fn jacobians(r: Vec3) -> (Mat3, Mat3) {
    let x = r.length_squared();
    let k = coef::all(x);
    let ka = coef::ka(x);
    let s = skew(r);
    let s2 = s * s;
    let a = Mat3::IDENTITY + s * 0.5 + s2 * ka;
    let a_inv = Mat3::IDENTITY - s * k[0] + s2 * k[1];
    (a, a_inv)
}

/// `m⁻¹ v` for a 3x3 block by its adjugate, or `None` if the determinant is zero or not finite.
#[inline]
fn inverse(m: Mat3) -> Option<Mat3> {
    let (c0, c1, c2) = (m.x_axis, m.y_axis, m.z_axis);
    let r0 = c1.cross(c2);
    let r1 = c2.cross(c0);
    let r2 = c0.cross(c1);
    let det = c2.dot(r2);
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inv = Mat3::from_cols(r0, r1, r2).transpose() * (1.0 / det);
    if inv.is_finite() {
        Some(inv)
    } else {
        None
    }
}

/// Storage for one segment of a [`RotationSpline`]: the cubic of its rotation vector, and the
/// solver's working space while the spline is built. Make an array of
/// [`SegmentCoeffs::ZERO`] of [`RotationSpline::coeffs_len`] entries and hand it to
/// [`RotationSpline::new`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SegmentCoeffs {
    /// The cubic `p(τ) = ((a τ + b) τ + c) τ` (during the solve: other data).
    a: Vec3,
    b: Vec3,
    c: Vec3,
    /// After the solve: the segment's rotation vector and the rate at its end; during the
    /// solve: the block-tridiagonal factorisation.
    w: [Vec3; 3],
}

impl SegmentCoeffs {
    /// Empty storage, to fill arrays with (`[SegmentCoeffs::ZERO; 8]`).
    pub const ZERO: SegmentCoeffs = SegmentCoeffs {
        a: Vec3::ZERO,
        b: Vec3::ZERO,
        c: Vec3::ZERO,
        w: [Vec3::ZERO; 3],
    };

    /// The segment's cubic `[a, b, c]`: the rotation vector relative to the segment's first key
    /// is `p(τ) = a τ³ + b τ² + c τ`, `τ` the time since that key (so `c` is the body angular
    /// rate at the key). Meaningful once a [`RotationSpline`] has been built in this storage.
    #[inline]
    #[must_use]
    pub fn cubic(&self) -> [Vec3; 3] {
        [self.a, self.b, self.c]
    }
}

/// The end conditions of a [`RotationSpline`]: the body angular rates at the first and last key.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EndRates {
    /// scipy's end condition: the rate at the first key is the mean rate of the first segment
    /// (its rotation vector over its duration), the rate at the last key the mean rate of the
    /// last segment.
    Mean,
    /// Given body angular rates (rad per unit of time) at the first and the last key.
    Clamped {
        /// The body angular rate at `times[0]`.
        first: Vec3,
        /// The body angular rate at `times[last]`.
        last: Vec3,
    },
}

/// The rotation, body angular rate and body angular acceleration of a [`RotationSpline`] at
/// one time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SplineState {
    /// The rotation.
    pub rotation: Rotation,
    /// The angular rate `ω` in the body frame (rad per unit of time): `Ṙ = R [ω]×`.
    pub rate: Vec3,
    /// The angular acceleration `ω̇` in the body frame (rad per unit of time squared).
    pub acceleration: Vec3,
}

/// The C2 rotation spline through keyframes at uneven times, as scipy's `RotationSpline`
/// defines it, over borrowed keys and caller-provided coefficient storage (no heap).
///
/// # Definition
///
/// On segment `i` (from `times[i]` to `times[i + 1]`, duration `hᵢ`) the rotation is
/// `keys[i] · exp(p(τ))`, `τ = t − times[i]`, with `p` a cubic rotation vector:
/// `p(0) = 0`, `p(hᵢ) = rᵢ = log(keys[i]⁻¹ keys[i + 1])` (the short way, `|rᵢ| ≤ π`),
/// `ṗ(0) = ωᵢ`, `ṗ(hᵢ) = J(rᵢ)⁻¹ ωᵢ₊₁`, where `ωᵢ` is the body angular rate at key `i` and
/// `J` the right Jacobian of the exponential map. So the rate is continuous (C1) by
/// construction; the interior rates `ω₁ … ωₙ₋₁` are the solution of the `n − 1` equations
/// "the angular acceleration at key `k` from the left equals the one from the right"
/// (continuous acceleration, C2): block-tridiagonal in the rates, with a term quadratic in
/// them. The end rates are [`EndRates::Mean`] (scipy's: the mean rates `r₀/h₀` and
/// `rₙ₋₁/hₙ₋₁` of the first and last segment; not a natural spline) or given
/// ([`EndRates::Clamped`]).
///
/// This is the curve of scipy's `RotationSpline`, with the equations solved to convergence:
/// scipy stops its fixed-point iteration after 10 rounds (or a relative change of 1e-9), which
/// can leave a curve that is not C2; here Newton's method on the same equations (the
/// block-tridiagonal Jacobian, a backtracking step, restarts if it stalls) runs until the
/// largest jump of angular acceleration at a key is at most
/// [`RotationSpline::RESIDUAL_TOLERANCE`] of the size of the terms that cancel in it, and a
/// spline that does not get there is [`Error::NotConverged`], never returned. Formulas: `docs/derivations.md#c2-rotation-spline`.
///
/// # Evaluation
///
/// [`RotationSpline::at`], [`RotationSpline::angular_rate`],
/// [`RotationSpline::angular_acceleration`] or all three with [`RotationSpline::state`], at any
/// time: a binary search for the segment, the cubic (in its Hermite form, exact at both ends of
/// the segment), one exponential (the rotation), the Jacobian's coefficients (rate and
/// acceleration). ω and α are in the **body** frame, as scipy returns them
/// (`ω_world = R ω_body`). At a key's time the segment starting there is used, so the rotation
/// is that key exactly (the last key: within 8ε); [`RotationSpline::segment_state`] gives the
/// left-hand limits. **Outside `[times[0], times[last]]` the first and last cubic
/// extrapolate**, as scipy's do (the squad [`Spline`](super::Spline) clamps instead): the
/// rotation vector grows as `τ³`, so the rotation turns ever faster away from the end keys. A
/// NaN time is taken as `times[0]`; an infinite one gives a meaningless (never a panicking)
/// result.
///
/// Key signs do not matter (`rᵢ` is a rotation's logarithm): flipping keys changes the rates
/// and accelerations not at all and the output quaternion only in sign, which follows
/// `keys[i]` on segment `i`.
///
/// # Accuracy (measured, `tests/scipy_spline.rs`, `tests/rotation_spline.rs`)
///
/// Against scipy 1.17.1's algorithm iterated to convergence, on 75 cases of random keys at
/// uneven times (turns up to π between keys, intervals up to 415:1, up to 30 keys): f64
/// rotations within 4.9e-14 rad on `[times[0], times[last]]` and `5.1e-14·(1 + |p|)` rad
/// extrapolated, rates and accelerations within 5.4e-14 relative to the case's largest. f32
/// (keys and times rounded to f32) within 1.1e-4 rad, 2.1e-5 and 4.2e-6 relative; of that, the
/// f32 arithmetic alone (against f64 on the same rounded input) is 1.1e-5 rad, 6.0e-7 and
/// 2.1e-6: the equations amplify rounding on the worst-conditioned cases. At the keys, the two
/// sides agree to 2.1ε (rate, relative) and 8.1ε (acceleration, relative to the largest
/// acceleration or squared rate), and meet the keys within 4.5ε rad.
///
/// ```
/// use rot_core::{glam::Vec3, RotationSpline, SegmentCoeffs};
/// # use rot_core::Rotation;
/// let times = [0.0, 1.0, 2.5, 3.0];
/// let keys = [
///     Rotation::IDENTITY,
///     Rotation::from_rotation_z(1.0),
///     Rotation::from_rotation_x(1.0),
///     Rotation::from_rotation_y(0.5),
/// ];
/// let mut storage = [SegmentCoeffs::ZERO; 3]; // RotationSpline::coeffs_len(4)
/// let spline = RotationSpline::new(&times, &keys, &mut storage)?;
/// assert_eq!(spline.at(1.0), keys[1]);
/// let w = spline.angular_rate(1.75);      // body frame, rad/s
/// let a = spline.angular_acceleration(1.75);
/// assert!(w.is_finite() && a.is_finite());
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotationSpline<'a> {
    times: &'a [Real],
    keys: &'a [Rotation],
    coeffs: &'a [SegmentCoeffs],
    residual: Real,
    iterations: u32,
}

/// Row `j` of the interior equations (key `j + 1`) at the rates `x(seg[j])` (the rate at key
/// `j + 1`; the last segment's `b` is the fixed end rate): the jump of angular acceleration at
/// the key and the largest term that cancels in it.
fn row(
    seg: &[SegmentCoeffs],
    times: &[Real],
    first: Vec3,
    j: usize,
    x: &impl Fn(&SegmentCoeffs) -> Vec3,
) -> (Vec3, Real) {
    let m = seg.len() - 1;
    // Rows exist for `j < m` only (the callers' loops), where these are all `Some`: a NaN row
    // otherwise, which fails the solve, rather than a panic path.
    let (Some(s0), Some(s1), Some(&t0), Some(&t1), Some(&t2)) = (
        seg.get(j),
        seg.get(j + 1),
        times.get(j),
        times.get(j + 1),
        times.get(j + 2),
    ) else {
        return (Vec3::NAN, Real::NAN);
    };
    let (h0, h1) = (t1 - t0, t2 - t1);
    let (r0, r1) = (s0.w[0], s1.w[0]);
    let prev = if j == 0 { first } else { x(&seg[j - 1]) };
    let xj = x(s0);
    let next = if j + 1 == m { s1.b } else { x(s1) };
    let x0 = r0.length_squared();
    let k0 = coef::all(x0);
    let v = rotvec_dot(r0, xj, coef::ka(x0));
    let terms = [
        rate(r0, prev, &k0) * (2.0 / h0),
        xj * (4.0 * (1.0 / h0 + 1.0 / h1)),
        rotvec_dot(r1, next, coef::ka(r1.length_squared())) * (2.0 / h1),
        nonlinear(r0, v, &k0),
        -(r0 * (6.0 / (h0 * h0)) + r1 * (6.0 / (h1 * h1))),
    ];
    let f = terms.iter().fold(Vec3::ZERO, |acc, &t| acc + t);
    let scale = terms
        .iter()
        .fold(0.0, |acc: Real, t| acc.max(t.abs().max_element()));
    (f, scale)
}

/// The largest absolute jump over all rows, the largest term (NaN if any is NaN), and the sum
/// of the squared jumps (the merit function of the line search).
fn residual(
    seg: &[SegmentCoeffs],
    times: &[Real],
    first: Vec3,
    x: impl Fn(&SegmentCoeffs) -> Vec3,
) -> (Real, Real, Real) {
    let mut worst: Real = 0.0;
    let mut scale: Real = 0.0;
    let mut squares: Real = 0.0;
    for j in 0..seg.len() - 1 {
        let (f, s) = row(seg, times, first, j, &x);
        let e = f.abs().max_element();
        worst = if e > worst || e.is_nan() { e } else { worst };
        scale = if s > scale || s.is_nan() { s } else { scale };
        squares += f.length_squared();
    }
    (worst, scale, squares)
}

impl<'a> RotationSpline<'a> {
    /// The relative residual at which the rates are accepted: the largest jump of angular
    /// acceleration at a key is at most this fraction of the largest term of the equations
    /// (`64 ε`: `1.4e-14` in f64, `7.6e-6` in f32).
    pub const RESIDUAL_TOLERANCE: Real = 64.0 * Real::EPSILON;

    /// The most Newton steps of one attempt (there are up to four: see
    /// [`RotationSpline::with_ends`]).
    pub const MAX_ITERATIONS: u32 = 100;

    /// How many [`SegmentCoeffs`] a spline through `keys` keys needs: `keys − 1` (0 for fewer
    /// than two keys).
    #[inline]
    #[must_use]
    pub const fn coeffs_len(keys: usize) -> usize {
        keys.saturating_sub(1)
    }

    /// The spline through `keys[i]` at `times[i]` with scipy's end condition
    /// ([`EndRates::Mean`]), its coefficients written to `coeffs` (at least
    /// [`RotationSpline::coeffs_len`] entries; the rest are not touched).
    ///
    /// # Errors
    /// As [`RotationSpline::with_ends`].
    pub fn new(
        times: &'a [Real],
        keys: &'a [Rotation],
        coeffs: &'a mut [SegmentCoeffs],
    ) -> Result<RotationSpline<'a>, Error> {
        RotationSpline::with_ends(times, keys, EndRates::Mean, coeffs)
    }

    /// The spline through `keys[i]` at `times[i]` with the given end rates, its coefficients
    /// written to `coeffs` (at least [`RotationSpline::coeffs_len`] entries).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if `keys.len() != times.len()` (`expected` is `times.len()`);
    /// [`Error::OutOfRange`] for fewer than two keys or times that are not strictly increasing
    /// (or whose differences overflow); [`Error::NonFinite`] for a NaN or infinite time, key
    /// component or end rate; [`Error::StorageTooSmall`] if `coeffs` is shorter than
    /// [`RotationSpline::coeffs_len`]; [`Error::NotConverged`] (with the smallest residual
    /// reached) if Newton's method does not bring the residual under
    /// [`RotationSpline::RESIDUAL_TOLERANCE`]: from scipy's start (each interior rate the mean
    /// rate of the segment before its key), with the sum of the squared jumps as the line
    /// search's merit, then the largest jump, then the same two from the central rates
    /// `(rₖ₋₁ + rₖ)/(hₖ₋₁ + hₖ)`, each attempt at most [`RotationSpline::MAX_ITERATIONS`]
    /// steps (the storage then holds no spline). The first attempt that converges gives the
    /// curve; where scipy's iteration converges, that is its curve.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, EndRates, Error, Rotation, RotationSpline, SegmentCoeffs};
    /// let times = [0.0, 1.0, 2.0];
    /// let keys = [Rotation::IDENTITY, Rotation::from_rotation_z(1.0), Rotation::IDENTITY];
    /// let mut storage = [SegmentCoeffs::ZERO; 2];
    /// let ends = EndRates::Clamped { first: Vec3::ZERO, last: Vec3::ZERO }; // start and stop at rest
    /// let s = RotationSpline::with_ends(&times, &keys, ends, &mut storage)?;
    /// assert!(s.angular_rate(0.0).length() < 1e-6 && s.angular_rate(2.0).length() < 1e-6);
    /// let mut small = [SegmentCoeffs::ZERO; 1];
    /// assert_eq!(
    ///     RotationSpline::new(&times, &keys, &mut small),
    ///     Err(Error::StorageTooSmall { needed: 2, found: 1 })
    /// );
    /// # Ok::<(), Error>(())
    /// ```
    pub fn with_ends(
        times: &'a [Real],
        keys: &'a [Rotation],
        ends: EndRates,
        coeffs: &'a mut [SegmentCoeffs],
    ) -> Result<RotationSpline<'a>, Error> {
        if times.len() != keys.len() {
            return Err(Error::LengthMismatch {
                expected: times.len(),
                found: keys.len(),
            });
        }
        if times.len() < 2 {
            return Err(Error::OutOfRange {
                what: "a rotation spline needs at least two keys",
            });
        }
        if times.iter().any(|t| !t.is_finite())
            || keys.iter().any(|k| !k.to_quat().is_finite())
            || matches!(ends, EndRates::Clamped { first, last } if !(first.is_finite() && last.is_finite()))
        {
            return Err(Error::NonFinite);
        }
        for w in times.windows(2) {
            let d = w[1] - w[0];
            if !(d > 0.0 && d.is_finite()) {
                return Err(Error::OutOfRange {
                    what: "key times must be strictly increasing (with finite differences)",
                });
            }
        }
        // `times.len() ≥ 2` (checked above), so this is `coeffs_len(keys.len())`.
        let n = times.len() - 1;
        if coeffs.len() < n {
            return Err(Error::StorageTooSmall {
                needed: n,
                found: coeffs.len(),
            });
        }
        let seg = &mut coeffs[..n];
        // Rotation vectors of the segments (w[0]); the rates at their ends (b).
        for ((s, k), t) in seg.iter_mut().zip(keys.windows(2)).zip(times.windows(2)) {
            let q = rel(v4(k[0]), v4(k[1]));
            let r = 2.0 * ln_short(q);
            *s = SegmentCoeffs::ZERO;
            s.w[0] = r;
            s.b = r / (t[1] - t[0]);
        }
        let first = match ends {
            EndRates::Mean => seg[0].b,
            EndRates::Clamped { first, last } => {
                seg[n - 1].b = last;
                first
            }
        };
        let (residual, iterations) = if n >= 2 {
            solve_with_restarts(seg, times, first)?
        } else {
            (0.0, 0)
        };
        // The cubics, last segment first (segment i reads the rate at its start from i − 1).
        for i in (0..n).rev() {
            let start = if i == 0 { first } else { seg[i - 1].b };
            let s = &mut seg[i];
            let h = times[i + 1] - times[i];
            let r = s.w[0];
            let end = s.b;
            let v = rotvec_dot(r, end, coef::ka(r.length_squared()));
            s.a = (-2.0 * r + h * start + h * v) / (h * h * h);
            s.b = (3.0 * r - 2.0 * h * start - h * v) / (h * h);
            s.c = start;
            s.w = [r, end, v];
        }
        let coeffs: &'a [SegmentCoeffs] = &coeffs[..n];
        Ok(RotationSpline {
            times,
            keys,
            coeffs,
            residual,
            iterations,
        })
    }

    /// The key times.
    #[inline]
    #[must_use]
    pub fn times(&self) -> &'a [Real] {
        self.times
    }

    /// The keys.
    #[inline]
    #[must_use]
    pub fn keys(&self) -> &'a [Rotation] {
        self.keys
    }

    /// The segments' coefficients (`keys − 1` entries).
    #[inline]
    #[must_use]
    pub fn coeffs(&self) -> &'a [SegmentCoeffs] {
        self.coeffs
    }

    /// The relative residual the rates were accepted at (at most
    /// [`RotationSpline::RESIDUAL_TOLERANCE`]; 0 for two keys, which need no solve).
    #[inline]
    #[must_use]
    pub fn residual(&self) -> Real {
        self.residual
    }

    /// The Newton steps the solve took (over all its attempts).
    #[inline]
    #[must_use]
    pub fn iterations(&self) -> u32 {
        self.iterations
    }

    /// The body angular rate at key `i` (`None` if out of range): the solved rate for an
    /// interior key, the end condition's for the first and last.
    #[inline]
    #[must_use]
    pub fn key_rate(&self, i: usize) -> Option<Vec3> {
        match self.coeffs.get(i) {
            Some(s) => Some(s.c),
            None if i == self.coeffs.len() => self.coeffs.last().map(|s| s.w[1]),
            None => None,
        }
    }

    /// The segment used at time `t`: the last `i` with `times[i] ≤ t`, within `0..keys − 1`
    /// (so before the first key 0, from the last key on the last segment; NaN gives 0).
    #[inline]
    #[must_use]
    pub fn segment(&self, t: Real) -> usize {
        let count = self.times.partition_point(|&x| x <= t);
        count.saturating_sub(1).min(self.coeffs.len() - 1)
    }

    /// The rotation, rate and acceleration that segment `i`'s cubic gives at time `t`, also
    /// outside the segment (`None` if `i` is not a segment). At `t = times[i + 1]` this is the
    /// left-hand limit at key `i + 1`, which [`RotationSpline::state`] (the segment starting at
    /// the key) does not show.
    #[must_use]
    pub fn segment_state(&self, i: usize, t: Real) -> Option<SplineState> {
        let (key, [p, pd, pdd]) = self.hermite(i, t, 2)?;
        let k = coef::all(p.length_squared());
        Some(SplineState {
            rotation: Rotation::from_quat_unchecked(key.to_quat() * exp_pure(0.5 * p)),
            rate: rate(p, pd, &k),
            acceleration: rate(p, pdd, &k) + nonlinear(p, pd, &k),
        })
    }

    /// Segment `i`'s key and its rotation vector with the first `order` derivatives at `t`, in
    /// the Hermite form `p = h₁₀ h ω + h₀₁ r + h₁₁ h v` (`s = τ/h`), which is exact at both
    /// ends: `p(0) = 0`, `ṗ(0) = ω`, `p(h) = r`, `ṗ(h) = v` with no rounding.
    #[inline]
    fn hermite(&self, i: usize, t: Real, order: u8) -> Option<(Rotation, [Vec3; 3])> {
        let seg = self.coeffs.get(i)?;
        let key = *self.keys.get(i)?;
        let t0 = *self.times.get(i)?;
        let h = *self.times.get(i + 1)? - t0;
        let (w, r, v) = (seg.c, seg.w[0], seg.w[2]);
        let s = (t - t0) / h;
        let s1 = s - 1.0;
        let p = (s * s1 * s1 * h) * w + (s * s * (3.0 - 2.0 * s)) * r + (s * s * s1 * h) * v;
        if order == 0 {
            return Some((key, [p, Vec3::ZERO, Vec3::ZERO]));
        }
        let pd =
            (s1 * (3.0 * s - 1.0)) * w + (6.0 * s * (1.0 - s) / h) * r + (s * (3.0 * s - 2.0)) * v;
        let pdd =
            ((6.0 * s - 4.0) * w + (6.0 * s - 2.0) * v) / h + ((6.0 - 12.0 * s) / (h * h)) * r;
        Some((key, [p, pd, pdd]))
    }

    /// The rotation, body angular rate and body angular acceleration at time `t` (extrapolated
    /// outside the keys' times; see the type's documentation).
    #[inline]
    #[must_use]
    pub fn state(&self, t: Real) -> SplineState {
        let t = if t.is_nan() {
            self.times.first().copied().unwrap_or(t)
        } else {
            t
        };
        let i = self.segment(t);
        self.segment_state(i, t).unwrap_or(SplineState {
            rotation: Rotation::IDENTITY,
            rate: Vec3::ZERO,
            acceleration: Vec3::ZERO,
        })
    }

    /// The rotation at time `t`: the key itself at a key's time.
    #[must_use]
    pub fn at(&self, t: Real) -> Rotation {
        let t = if t.is_nan() {
            self.times.first().copied().unwrap_or(t)
        } else {
            t
        };
        match self.hermite(self.segment(t), t, 0) {
            Some((key, [p, ..])) => {
                Rotation::from_quat_unchecked(key.to_quat() * exp_pure(0.5 * p))
            }
            None => Rotation::IDENTITY,
        }
    }

    /// The body angular rate at time `t` (rad per unit of time).
    #[inline]
    #[must_use]
    pub fn angular_rate(&self, t: Real) -> Vec3 {
        self.state(t).rate
    }

    /// The body angular acceleration at time `t` (rad per unit of time squared).
    #[inline]
    #[must_use]
    pub fn angular_acceleration(&self, t: Real) -> Vec3 {
        self.state(t).acceleration
    }
}

/// [`solve`] from scipy's start (each interior rate the mean rate of the segment before its
/// key) with the sum of squares as the merit function, then, if that stalls, with the largest
/// jump as the merit, then from the central rates `(r_{k−1} + r_k)/(h_{k−1} + h_k)` with
/// either; the first that converges, else the smallest residual as [`Error::NotConverged`].
// `f64::from` widens the f32 residual; in f64 it is the identity.
#[allow(clippy::useless_conversion)]
fn solve_with_restarts(
    seg: &mut [SegmentCoeffs],
    times: &[Real],
    first: Vec3,
) -> Result<(Real, u32), Error> {
    // At least two segments and their end times (as the caller checked), the times as a slice
    // of exactly that length, so that every index below is provably in range (no panic path
    // in the firmware build).
    let n = seg.len();
    let (true, Some(times)) = (n >= 2, times.get(..n + 1)) else {
        return Err(Error::LengthMismatch {
            expected: n + 1,
            found: times.len(),
        });
    };
    let m = n - 1;
    let mut best = Real::INFINITY;
    let mut steps = 0;
    for attempt in 0..4 {
        for j in 0..m {
            let h0 = times[j + 1] - times[j];
            let h1 = times[j + 2] - times[j + 1];
            seg[j].b = if attempt < 2 {
                seg[j].w[0] / h0
            } else {
                (seg[j].w[0] + seg[j + 1].w[0]) / (h0 + h1)
            };
        }
        match solve(seg, times, first, attempt % 2 == 1) {
            Ok((residual, iterations)) => return Ok((residual, steps + iterations)),
            Err((residual, iterations)) => {
                steps += iterations;
                best = if residual < best || residual.is_nan() {
                    residual
                } else {
                    best
                };
            }
        }
    }
    Err(Error::NotConverged {
        residual: f64::from(best),
    })
}

/// Newton's method on the interior equations. On entry `seg[i].w[0]` is `rᵢ`, `seg[i].b` the
/// initial rate at key `i + 1` (the last one fixed: the end condition). On success the `b`
/// fields hold the solved rates; returns the residual and the steps taken.
///
/// Storage during the solve: `b` the rates, `a` a trial step's rates, `c`, `w[1]`, `w[2]`
/// the columns of `D̃ⱼ⁻¹ Uⱼ` of the block-Thomas elimination, and the right-hand side and then
/// the step in `a` before the trial.
fn solve(
    seg: &mut [SegmentCoeffs],
    times: &[Real],
    first: Vec3,
    max_norm: bool,
) -> Result<(Real, u32), (Real, u32)> {
    // As in `solve_with_restarts`: two segments or more, their end times as a slice of that
    // length.
    let n = seg.len();
    let (true, Some(times)) = (n >= 2, times.get(..n + 1)) else {
        return Err((Real::NAN, 0));
    };
    let m = n - 1;
    let tol = RotationSpline::RESIDUAL_TOLERANCE;
    let (mut worst, mut scale, mut squares) = residual(seg, times, first, |s| s.b);
    let mut iterations = 0;
    let mut improving = true;
    loop {
        let relative = worst / scale.max(Real::MIN_POSITIVE);
        if !(worst.is_finite() && scale.is_finite()) {
            return Err((relative, iterations));
        }
        // Converged: at the tolerance, and the last step no longer halved the residual (it is
        // at rounding level), or nothing is left.
        if worst <= tol * scale && (worst == 0.0 || !improving) {
            return Ok((relative, iterations));
        }
        if iterations >= RotationSpline::MAX_ITERATIONS {
            if worst <= tol * scale {
                return Ok((relative, iterations));
            }
            return Err((relative, iterations));
        }
        iterations += 1;
        for j in 0..m {
            seg[j].a = row(seg, times, first, j, &|s: &SegmentCoeffs| s.b).0;
        }
        // Block-Thomas forward sweep on J Δ = −F: D̃ⱼ = Dⱼ − Lⱼ Cⱼ₋₁, Cⱼ = D̃ⱼ⁻¹ Uⱼ,
        // dⱼ = D̃ⱼ⁻¹ (−Fⱼ − Lⱼ dⱼ₋₁).
        let mut prev_c = Mat3::ZERO;
        let mut prev_d = Vec3::ZERO;
        for j in 0..m {
            let h0 = times[j + 1] - times[j];
            let h1 = times[j + 2] - times[j + 1];
            let r0 = seg[j].w[0];
            let (a0, a_inv0) = jacobians(r0);
            let k0 = coef::all(r0.length_squared());
            let v = a0 * seg[j].b;
            let d = Mat3::from_diagonal(Vec3::splat(4.0 * (1.0 / h0 + 1.0 / h1)))
                + nonlinear_jacobian(r0, v, &k0) * a0;
            let l = a_inv0 * (2.0 / h0);
            let (dt, rhs) = if j == 0 {
                (d, -seg[j].a)
            } else {
                (d - l * prev_c, -seg[j].a - l * prev_d)
            };
            let Some(inv) = inverse(dt) else {
                return Err((relative, iterations));
            };
            let cj = if j + 1 < m {
                inv * (jacobians(seg[j + 1].w[0]).0 * (2.0 / h1))
            } else {
                Mat3::ZERO
            };
            let dj = inv * rhs;
            seg[j].c = cj.x_axis;
            seg[j].w[1] = cj.y_axis;
            seg[j].w[2] = cj.z_axis;
            seg[j].a = dj;
            prev_c = cj;
            prev_d = dj;
        }
        // Back substitution: Δⱼ = dⱼ − Cⱼ Δⱼ₊₁, into `a`.
        let mut next = Vec3::ZERO;
        for s in seg[..m].iter_mut().rev() {
            let cj = Mat3::from_cols(s.c, s.w[1], s.w[2]);
            s.a -= cj * next;
            next = s.a;
        }
        // Backtracking: the full step, else halves of it, until the sum of the squared jumps
        // decreases (the Newton step is a descent direction of it).
        let mut lambda: Real = 1.0;
        let mut accepted = false;
        for _ in 0..40 {
            for s in seg[..m].iter_mut() {
                s.c = s.b + lambda * s.a;
            }
            let (w_t, s_t, q_t) = residual(seg, times, first, |s| s.c);
            let lower = if max_norm { w_t < worst } else { q_t < squares };
            if lower && s_t.is_finite() {
                for s in seg[..m].iter_mut() {
                    s.b = s.c;
                }
                improving = w_t < 0.5 * worst;
                worst = w_t;
                scale = s_t;
                squares = q_t;
                accepted = true;
                break;
            }
            lambda *= 0.5;
        }
        if !accepted {
            let relative = worst / scale.max(Real::MIN_POSITIVE);
            return if worst <= tol * scale {
                Ok((relative, iterations))
            } else {
                Err((relative, iterations))
            };
        }
    }
}

/// A [`RotationSpline`] that owns its times, keys and coefficients (feature `alloc`, on with
/// `std`): the same curve, built and evaluated the same way.
///
/// ```
/// use rot_core::{OwnedRotationSpline, Rotation};
/// let times = vec![0.0, 1.0, 3.0];
/// let keys = vec![Rotation::IDENTITY, Rotation::from_rotation_z(1.0), Rotation::from_rotation_x(1.0)];
/// let spline = OwnedRotationSpline::new(&times, &keys)?;
/// assert_eq!(spline.at(1.0), keys[1]);
/// assert!(spline.at(3.0).angle_to(keys[2]) <= 8.0 * f32::EPSILON); // the last key: within 8ε
/// assert!(spline.angular_rate(2.0).is_finite());
/// # Ok::<(), rot_core::Error>(())
/// ```
#[cfg(feature = "alloc")]
#[derive(Clone, Debug, PartialEq)]
pub struct OwnedRotationSpline {
    times: alloc::vec::Vec<Real>,
    keys: alloc::vec::Vec<Rotation>,
    coeffs: alloc::vec::Vec<SegmentCoeffs>,
    residual: Real,
    iterations: u32,
}

#[cfg(feature = "alloc")]
impl OwnedRotationSpline {
    /// As [`RotationSpline::new`], copying the times and keys.
    ///
    /// # Errors
    /// As [`RotationSpline::with_ends`] (never [`Error::StorageTooSmall`]).
    pub fn new(times: &[Real], keys: &[Rotation]) -> Result<OwnedRotationSpline, Error> {
        OwnedRotationSpline::with_ends(times, keys, EndRates::Mean)
    }

    /// As [`RotationSpline::with_ends`], copying the times and keys.
    ///
    /// # Errors
    /// As [`RotationSpline::with_ends`] (never [`Error::StorageTooSmall`]).
    pub fn with_ends(
        times: &[Real],
        keys: &[Rotation],
        ends: EndRates,
    ) -> Result<OwnedRotationSpline, Error> {
        let mut coeffs = alloc::vec![SegmentCoeffs::ZERO; RotationSpline::coeffs_len(keys.len().min(times.len()))];
        let (residual, iterations) = {
            let s = RotationSpline::with_ends(times, keys, ends, &mut coeffs)?;
            (s.residual, s.iterations)
        };
        Ok(OwnedRotationSpline {
            times: times.to_vec(),
            keys: keys.to_vec(),
            coeffs,
            residual,
            iterations,
        })
    }

    /// The borrowing view, with every evaluation method of [`RotationSpline`].
    #[inline]
    #[must_use]
    pub fn as_spline(&self) -> RotationSpline<'_> {
        RotationSpline {
            times: &self.times,
            keys: &self.keys,
            coeffs: &self.coeffs,
            residual: self.residual,
            iterations: self.iterations,
        }
    }

    /// [`RotationSpline::at`].
    #[inline]
    #[must_use]
    pub fn at(&self, t: Real) -> Rotation {
        self.as_spline().at(t)
    }

    /// [`RotationSpline::angular_rate`].
    #[inline]
    #[must_use]
    pub fn angular_rate(&self, t: Real) -> Vec3 {
        self.as_spline().angular_rate(t)
    }

    /// [`RotationSpline::angular_acceleration`].
    #[inline]
    #[must_use]
    pub fn angular_acceleration(&self, t: Real) -> Vec3 {
        self.as_spline().angular_acceleration(t)
    }

    /// [`RotationSpline::state`].
    #[inline]
    #[must_use]
    pub fn state(&self, t: Real) -> SplineState {
        self.as_spline().state(t)
    }
}
