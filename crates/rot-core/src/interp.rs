//! Interpolation of vectors and rotations: lerp, nlerp, slerp, squad, keyframe splines, means.
//!
//! This file is compiled once per precision (see `lib.rs`). The user guide ("which one do I
//! use, and what does it cost") is the documentation of [`Spline`].
//!
//! # The slerp kernel
//!
//! Slerp is `q(t) = sin((1−t)θ)/sin θ · a + sin(tθ)/sin θ · b` with `cos θ = a·b ≥ 0` after the
//! short-way flip. Following D. Eberly, "A Fast and Accurate Algorithm for Computing SLERP",
//! Journal of Graphics, GPU, and Game Tools 15(3), 2011, the ratio is expanded in `y = cos θ − 1`:
//!
//! ```text
//! sin(sθ)/sin θ = s · (1 + b₁ y (1 + b₂ y (1 + … (1 + b_n y)))),   b_i = (s² − i²)/(i(2i+1))
//!                                                                      = u_i s² − v_i
//! ```
//!
//! (from the recurrence of the Taylor coefficients of `sin(sθ)/sin θ` in `cos θ − 1`), so
//! slerp costs a few multiply-adds and no trigonometry, no division by `sin θ`, and is exact
//! for tiny angles. The adaptation made here: the series converges at the rate `|y|/2` per term,
//! which on the whole short-way range (`θ ≤ π/2`, `y ∈ [−1, 0]`) needs 12–13 terms for f32
//! accuracy even with refit coefficients. So the arc is first halved: with the midpoint
//! `m = (a + b)/|a + b|`, `t ≤ ½` interpolates from `a` to `m` at `2t`, `t > ½` from `m` to
//! `b` at `2t − 1`; the half arc `φ = θ/2 ≤ π/4` has `y = cos φ − 1 = |a + b|/2 − 1 ∈
//! [−0.293, 0]`, and 5 terms (f32) or 16 terms (f64) reach a fraction of an ulp. The midpoint is
//! never formed: its coefficient `1/|a + b|` is folded into the two scalar weights, so the
//! kernel is one dot product, one square root, one division, two short polynomials and one
//! weighted sum, without branches (two selects).
//!
//! The coefficients are derived here (not taken from the paper): the first terms are the exact
//! `u_i = 1/(i(2i+1))`, `v_i = i/(2i+1)`; the last term(s) absorb the truncated tail. In f32 the
//! last two pairs `(u₄, v₄, u₅, v₅)` were refit by iteratively reweighted least squares (a
//! Lawson-style minimax) of the 4D error `|Δc₀ a + Δc₁ m|` over `s ∈ [0, 1]`, `φ ∈ [0, π/4]`;
//! in f64 the 16th pair is scaled by one factor `μ`, Eberly's end correction, minimised the
//! same way in extended precision. Error of the approximation itself: 2.3e-8 (f32), 1.9e-17
//! (f64). Since `u₁ = v₁` exactly, `b₁(1) = 0` and the weights are exactly 1 and 0 at `t = 0`
//! and `t = 1`: the endpoints are reproduced bit for bit.

use super::kernels::arc::{align, arc_poly, nlerp_lanes};
use super::{Quat, Real, Rotation, Vec3, Vec4};
use crate::math;
use crate::Error;

// ---------------------------------------------------------------------------------------------
// Vector lerp
// ---------------------------------------------------------------------------------------------

/// Linear interpolation in the lecture's first form, `(1 − t)·a + t·b`.
///
/// Exact at both ends (`t = 0` gives `a`, `t = 1` gives `b`, bit for bit) and symmetric
/// (`lerp(a, b, t)` and `lerp(b, a, 1 − t)` agree to rounding), but not guaranteed monotone in
/// `t` in floating point: for `t` between 0 and 1 a component can step back by an ulp. Use
/// [`lerp_monotone`] when monotonicity matters more than hitting `b` exactly.
///
/// ```
/// use rot_core::{glam::Vec3, lerp};
/// let (a, b) = (Vec3::new(0.1, 0.2, 0.3), Vec3::new(7.0, -1.0, 0.5));
/// assert_eq!(lerp(a, b, 1.0), b);
/// assert_eq!(lerp(a, b, 0.0), a);
/// ```
#[inline]
#[must_use]
pub fn lerp(a: Vec3, b: Vec3, t: Real) -> Vec3 {
    a * (1.0 - t) + b * t
}

/// Linear interpolation in the lecture's second form, `a + t·(b − a)`.
///
/// Monotone in `t` (each component moves one way only, even after rounding) and exact at
/// `t = 0`, but at `t = 1` it gives `a + (b − a)`, which can differ from `b` by an ulp of the
/// larger of `|a|`, `|b|`. Use [`lerp`] when the end point must be hit exactly. Where `b − a`
/// overflows (components of opposite signs near `Real::MAX`), that component is evaluated on
/// halves and doubled, so the result is never NaN for finite input and `t` in `[0, 1]`.
///
/// ```
/// use rot_core::{glam::Vec3, lerp_monotone};
/// let (a, b) = (Vec3::ZERO, Vec3::new(2.0, 4.0, 8.0));
/// assert_eq!(lerp_monotone(a, b, 0.25), Vec3::new(0.5, 1.0, 2.0));
/// ```
#[inline]
#[must_use]
pub fn lerp_monotone(a: Vec3, b: Vec3, t: Real) -> Vec3 {
    let d = b - a;
    let direct = a + d * t;
    if d.is_finite() {
        return direct;
    }
    // Only the components whose difference overflowed (both ends huge, so halving is exact).
    let (ha, hb) = (a * 0.5, b * 0.5);
    Vec3::select(d.is_finite_mask(), direct, (ha + (hb - ha) * t) * 2.0)
}

// ---------------------------------------------------------------------------------------------
// Kernels
// ---------------------------------------------------------------------------------------------

/// `v / |v|` and `|v|` for a 4-vector, without overflow or underflow, or `None` for zero.
#[inline]
fn normalize4_with_len(v: Vec4) -> Option<(Vec4, Real)> {
    let m = v.abs().max_element();
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let s = v / m;
    let l = s.length();
    Some((s / l, l * m))
}

/// A unit 4-vector orthogonal to the unit 4-vector `p` (`(−y, x, −w, z)`).
#[inline]
fn perpendicular4(p: Vec4) -> Vec4 {
    Vec4::new(-p.y, p.x, -p.w, p.z)
}

/// The point at any finite `t` on the great arc from `a` to `b` (any `a·b`), by trigonometry.
///
/// Writes the arc from the nearer end `p` as `cos(uθ)·p + sin(uθ)·ê` with `ê` the unit
/// component of the other end orthogonal to `p` and `θ = atan2(|e|, p·o)`, accurate for tiny
/// angles and for nearly antipodal ends (no division by `sin θ`). For antipodal ends (`ê` undefined) it picks a fixed
/// perpendicular direction.
fn arc_trig(a: Vec4, b: Vec4, t: Real) -> Vec4 {
    let d = a.dot(b);
    let lower = t <= 0.5;
    let (p, o, u) = if lower { (a, b, t) } else { (b, a, 1.0 - t) };
    // e = the part of o orthogonal to p, formed from δ = o ∓ p (the nearer of ±p, exact by
    // Sterbenz when o ≈ ±p) rather than from o − (p·o)p, which keeps only rounding error
    // when o ≈ ±p. Projected twice ("twice is enough"): when p, o differ slightly in length,
    // δ is mostly along p and one projection leaves a rounding residue comparable to |e|.
    let sigma: Real = if d < 0.0 { -1.0 } else { 1.0 };
    let pp = p.length_squared();
    let delta = o - p * sigma;
    let e1 = delta - p * (p.dot(delta) / pp);
    let e = e1 - p * (p.dot(e1) / pp);
    let (dir, s) = normalize4_with_len(e).unwrap_or((perpendicular4(p), 0.0));
    // From ends that differ by little more than rounding, `e` is mostly rounding itself and
    // need not be orthogonal to `p`; a large |u·θ| then turns that into a result far off unit
    // (found by the `interp` fuzz target: 0.2 off at t = −4e31). One more projection, now of
    // the unit direction, is orthogonal to working precision; if it leaves less than half (ê
    // was mostly along p), any perpendicular serves, the angle being rounding too.
    let r = dir - p * (p.dot(dir) / pp);
    let l = r.length();
    let dir = if l >= 0.5 { r / l } else { perpendicular4(p) };
    // tan θ = |e|·|p| / (p·o) for p, o of any length.
    let theta = math::atan2(s * math::sqrt(pp), d);
    // For |u| near Real::MAX the angle overflows; clamped, it is as right as any other (its
    // ulp is far beyond 2π), and sin_cos(±inf) would be NaN.
    #[allow(clippy::manual_clamp)]
    let angle = (u * theta).max(-Real::MAX).min(Real::MAX);
    let (sn, cs) = math::sin_cos(angle);
    p * cs + dir * sn
}

/// The great arc from `a` to `b` as given (no flipping): the polynomial kernel where it
/// applies, trigonometry elsewhere.
#[inline]
fn arc(a: Vec4, b: Vec4, t: Real) -> Vec4 {
    if (0.0..=1.0).contains(&t) && a.dot(b) >= 0.0 {
        arc_poly(a, b, t)
    } else {
        arc_trig(a, b, t)
    }
}

#[inline(always)]
fn v4(r: Rotation) -> Vec4 {
    Vec4::from(r.to_quat())
}

/// The last arc of squad: from the point on the key arc (`inner`) toward the point on the
/// helper arc (`outer`) by `u = 2t(1 − t)`. Both are slerp results, unit only to the slerp
/// bound, and an arc between them would add its rounding to theirs: the result is
/// renormalised, except at `u = 0` (the keys themselves, which stay exact).
fn squad_blend(inner: Vec4, outer: Vec4, u: Real) -> Rotation {
    let r = arc(inner, outer, u);
    rot(if u == 0.0 { r } else { r.normalize() })
}

#[inline(always)]
fn rot(v: Vec4) -> Rotation {
    Rotation::from_quat_unchecked(Quat::from_vec4(v))
}

/// The logarithm of the unit quaternion `q` taken the short way (`w ≥ 0`): `(θ/2)·axis`.
/// One implementation serves the crate: `axis_angle::ln_unit`.
#[inline]
fn ln_short(q: Vec4) -> Vec3 {
    let q = if q.w < 0.0 { -q } else { q };
    super::kernels::rotvec::ln_unit(Quat::from_vec4(q))
}

/// `a⁻¹ b` for unit quaternions as 4-vectors.
#[inline]
fn rel(a: Vec4, b: Vec4) -> Vec4 {
    Vec4::from(Quat::from_vec4(a).conjugate() * Quat::from_vec4(b))
}

/// `a b` for quaternions as 4-vectors.
#[inline]
fn qmul(a: Vec4, b: Vec4) -> Vec4 {
    Vec4::from(Quat::from_vec4(a) * Quat::from_vec4(b))
}

// ---------------------------------------------------------------------------------------------
// Rotation methods
// ---------------------------------------------------------------------------------------------

impl Rotation {
    /// Spherical linear interpolation (Shoemake 1985), the short way: the rotation at `t` of
    /// the way from `self` to `end` at constant angular velocity, about one fixed axis.
    ///
    /// * If the quaternions' dot product is negative, `end` is negated first (the same
    ///   rotation), so the path is at most a half turn. When the relative rotation is within
    ///   rounding of a half turn both ways are equally short and either may be taken.
    /// * `t = 0` gives `self` and `t = 1` gives `end` (or `−end`, see above), bit for bit.
    /// * `t` outside `[0, 1]` extrapolates along the same arc (by trigonometry, still accurate);
    ///   a non-finite `t` gives `self`.
    /// * The result is unit to within 3.5e-7 (f32) without renormalisation, or to the inputs'
    ///   own distance from unit plus 1.5ε if that is larger ([`Rotation::from_quat`] keeps
    ///   input up to 2ε off unit as it is).
    ///
    /// For `t ∈ [0, 1]` no trigonometry is evaluated: see [`Rotation::slerp_fast`] for the
    /// method (Eberly 2011, on the half arc). Measured worst error over random, identical,
    /// 1e-7 rad apart, antipodal, near-antipodal and near-half-turn pairs and `t` in `[0, 1]`
    /// (angle between the result and the exact great-arc point of the same inputs, computed in
    /// f64; `tests/interp_slerp.rs`): f32 3.4e-7 rad, about half of it inherited from the
    /// inputs' own rounding (unit only to an ulp), unit to 3e-7; f64 1.4e-15 rad (against an
    /// f64 reference, whose own rounding is part of that). Extrapolation to `|t| ≤ 2`:
    /// f32 5.5e-7 rad, f64 1.6e-15 rad.
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let a = Rotation::from_rotation_z(0.2);
    /// let b = Rotation::from_rotation_z(1.0);
    /// assert!(a.slerp(b, 0.5).approx_eq(Rotation::from_rotation_z(0.6), 1e-6));
    /// assert_eq!(a.slerp(b, 1.0), b);
    /// // −b is the same rotation: the path is the same.
    /// assert_eq!(a.slerp(-b, 0.3), a.slerp(b, 0.3));
    /// ```
    #[inline]
    #[must_use]
    pub fn slerp(self, end: Rotation, t: Real) -> Rotation {
        let a = v4(self);
        let b = align(a, v4(end));
        if (0.0..=1.0).contains(&t) {
            rot(arc_poly(a, b, t))
        } else if t.is_finite() {
            rot(arc_trig(a, b, t))
        } else {
            self
        }
    }

    /// Fast slerp for batches and firmware: [`Rotation::slerp`] without trigonometry and
    /// without branches, for `t` clamped to `[0, 1]` (NaN counts as 0).
    ///
    /// Method: D. Eberly, "A Fast and Accurate Algorithm for Computing SLERP" (2011): the slerp
    /// weights `sin(sφ)/sin φ` as a polynomial in `cos φ − 1` with factors `u_i s² − v_i`,
    /// evaluated here on half the arc (`t ≤ ½` from `self` to the midpoint, else from the
    /// midpoint to `end`), where 5 terms (f32) or 16 terms (f64) suffice; the coefficients were
    /// fit for this library. Cost: one square root, one division, two dot products and about
    /// 25 SIMD multiply-adds (f32; 16 terms in f64); no `sin`, `acos`, `atan2`. On x86_64 it
    /// takes about 0.6× the time of glam's `Quat::slerp`.
    ///
    /// Measured worst error (same test as [`Rotation::slerp`], including near-antipodal
    /// quaternion pairs, which take the short way so the dot product is ≥ 0): f32 3.4e-7 rad,
    /// unit to 3.5e-7 as slerp (fuzzing found 3.3e-7); f64 1.4e-15 rad. Endpoints exact, as for
    /// slerp.
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let a = Rotation::from_rotation_x(-0.5);
    /// let b = Rotation::from_rotation_x(2.5);
    /// assert!(a.slerp_fast(b, 0.25).approx_eq(Rotation::from_rotation_x(0.25), 1e-6));
    /// assert_eq!(a.slerp_fast(b, 7.0), a.slerp_fast(b, 1.0)); // clamped
    /// ```
    #[inline]
    #[must_use]
    pub fn slerp_fast(self, end: Rotation, t: Real) -> Rotation {
        let a = v4(self);
        let b = align(a, v4(end));
        // Not `clamp`: `max` maps NaN to 0.
        #[allow(clippy::manual_clamp)]
        let t = t.max(0.0).min(1.0);
        rot(arc_poly(a, b, t))
    }

    /// Slerp along the great arc through the quaternions as given, without the short-way
    /// flip: when `self·end < 0` this is the long way round (more than a half turn).
    ///
    /// Exact at `t = 0` and `t = 1`; extrapolates for `t` outside `[0, 1]`; a non-finite `t`
    /// gives `self`. For exactly antipodal quaternions (`end = −self`, a full turn) the
    /// plane of the turn is undefined: a fixed one is chosen (deterministically).
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let a = Rotation::IDENTITY;
    /// let b = -Rotation::from_rotation_z(0.5); // the same rotation, the other hemisphere
    /// // The long way from 0 to 0.5 rad about z turns by 0.5 − 2π; halfway is 0.25 − π.
    /// let half = a.slerp_long(b, 0.5);
    /// assert!(half.approx_eq(Rotation::from_rotation_z(0.25 - core::f32::consts::PI), 1e-6));
    /// ```
    #[inline]
    #[must_use]
    pub fn slerp_long(self, end: Rotation, t: Real) -> Rotation {
        if t.is_finite() {
            rot(arc(v4(self), v4(end), t))
        } else {
            self
        }
    }

    /// Normalised linear interpolation, the short way: `(1 − t)·a + t·b` with `b` on `a`'s
    /// hemisphere, renormalised.
    ///
    /// Cheaper than [`Rotation::slerp`] (no polynomial) and follows the same path (same axis,
    /// same end points), but not at constant speed: the angular speed at `t` is
    /// `sin θ / |(1 − t)a + tb|²` for the quaternions' angle `θ`, from 0.64× (ends) to 1.27×
    /// (middle) the mean for a half-turn arc, within 0.5 % for a 20° arc. Good for small
    /// steps and for blending many samples; endpoints to within rounding. A non-finite `t`
    /// gives `self`.
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let a = Rotation::from_rotation_y(0.0);
    /// let b = Rotation::from_rotation_y(1.0);
    /// // Same path as slerp, same midpoint (by symmetry).
    /// assert!(a.nlerp(b, 0.5).approx_eq(a.slerp(b, 0.5), 1e-6));
    /// ```
    #[inline]
    #[must_use]
    pub fn nlerp(self, end: Rotation, t: Real) -> Rotation {
        let a = v4(self);
        let b = align(a, v4(end));
        let (u, degenerate) = nlerp_lanes::<Real>(a.to_array(), b.to_array(), t);
        if degenerate {
            self
        } else {
            rot(Vec4::from_array(u))
        }
    }

    /// `self` turned toward `target` by at most `max_angle` radians (of rotation angle), the
    /// short way, along the slerp arc: returns `target` itself when it is within reach.
    ///
    /// Never overshoots: the result lies on the arc between `self` and `target`, at an angle
    /// `min(max_angle, self.angle_to(target))` from `self` (to rounding). A `max_angle` that is
    /// zero, negative or NaN gives `self`. A slerp: unit to 3.5e-7 (f32) as
    /// [`Rotation::slerp`].
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let a = Rotation::IDENTITY;
    /// let b = Rotation::from_rotation_z(1.0);
    /// let step = a.rotate_towards(b, 0.25);
    /// assert!((step.angle() - 0.25).abs() < 1e-6);
    /// assert_eq!(a.rotate_towards(b, 2.0), b);
    /// ```
    #[must_use]
    pub fn rotate_towards(self, target: Rotation, max_angle: Real) -> Rotation {
        if max_angle.is_nan() || max_angle <= 0.0 {
            return self;
        }
        let angle = self.angle_to(target);
        if max_angle >= angle {
            return target;
        }
        // 0 < max_angle < angle ≤ π, so t ∈ (0, 1).
        self.slerp_fast(target, max_angle / angle)
    }

    /// Shoemake's spherical quadrangle interpolation between `self` (at `t = 0`) and `end`
    /// (at `t = 1`) with the helper ("intermediate") rotations `helper_start`, `helper_end`:
    ///
    /// `squad = slerp(slerp(self, end, t), slerp(helper_start, helper_end, t), 2t(1 − t))`,
    /// renormalised (the outer slerp's inputs are only as unit as slerp makes them), so the
    /// result is unit to 3e-7 (f32); at `t = 0` and `t = 1` it is the key itself, as given.
    ///
    /// K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985, and the squad
    /// form of his 1987 SIGGRAPH course notes "Quaternion calculus and fast animation".
    /// Computing the helpers with [`Rotation::squad_intermediate`] from the neighbouring keys
    /// makes consecutive segments join with a continuous angular velocity (C1); [`Spline`]
    /// does that for keyframes.
    ///
    /// Signs do not matter: `end` is taken on `self`'s hemisphere, `helper_start` on
    /// `self`'s and `helper_end` on `end`'s, and the slerps inside follow the great arcs
    /// through those (no further flipping, so the curve is smooth in `t`). Exact at `t = 0`
    /// (`self`) and `t = 1` (`end` or `−end`). Cost: three slerps.
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let a = Rotation::from_rotation_x(0.1);
    /// let b = Rotation::from_rotation_x(0.9);
    /// // With the end points as helpers, squad is slerp.
    /// assert!(a.squad(a, b, b, 0.3).approx_eq(a.slerp(b, 0.3), 1e-6));
    /// ```
    #[must_use]
    pub fn squad(
        self,
        helper_start: Rotation,
        helper_end: Rotation,
        end: Rotation,
        t: Real,
    ) -> Rotation {
        let q0 = v4(self);
        let q1 = align(q0, v4(end));
        let s0 = align(q0, v4(helper_start));
        let s1 = align(q1, v4(helper_end));
        if !t.is_finite() {
            return self;
        }
        let inner = arc(q0, q1, t);
        let outer = arc(s0, s1, t);
        // 2t(1 − t) overflows to −inf for |t| beyond ~1e19 (f32): clamp (see `arc_trig`).
        let u = (2.0 * t * (1.0 - t)).max(-Real::MAX);
        squad_blend(inner, outer, u)
    }

    /// Shoemake's helper rotation for the key `cur` between `prev` and `next`, for keys at
    /// equally spaced times: `s = cur · exp(−(ln(cur⁻¹·next) + ln(cur⁻¹·prev)) / 4)`.
    ///
    /// `prev` and `next` are first taken on `cur`'s hemisphere, so the result does not depend
    /// on the signs of the inputs. For keys at uneven times use
    /// [`Rotation::squad_intermediate_timed`] (this is it with equal spacings).
    #[must_use]
    pub fn squad_intermediate(prev: Rotation, cur: Rotation, next: Rotation) -> Rotation {
        Rotation::squad_intermediate_timed(prev, cur, next, 1.0, 1.0)
    }

    /// The helper rotation for the key `cur` that makes squad C1 **in time** when the key
    /// before is `dt_prev` earlier and the key after `dt_next` later:
    ///
    /// `s = cur · exp(−(dt_prev·ln(cur⁻¹·next) + dt_next·ln(cur⁻¹·prev)) / (2(dt_prev + dt_next)))`
    ///
    /// Derivation: a squad segment leaves its start key with the log-space velocity
    /// `(ln(q⁻¹ q_next) + 2 ln(q⁻¹ s))/dt_next` and arrives at its end key with
    /// `−(ln(q⁻¹ q_prev) + 2 ln(q⁻¹ s))/dt_prev`; equating them gives `s`, and the common
    /// velocity is the central difference `(ln(q⁻¹q_next) − ln(q⁻¹q_prev))/(dt_prev + dt_next)`.
    /// With equal spacings this is Shoemake's `−(…)/4`.
    ///
    /// Spacings that are not both positive and finite are treated as equal.
    #[must_use]
    pub fn squad_intermediate_timed(
        prev: Rotation,
        cur: Rotation,
        next: Rotation,
        dt_prev: Real,
        dt_next: Real,
    ) -> Rotation {
        let q = v4(cur);
        let p = align(q, v4(prev));
        let n = align(q, v4(next));
        rot(helper(p, q, n, dt_prev, dt_next))
    }

    /// The chordal L2 mean of rotations: the unit quaternion `q` maximising `Σ (q·qᵢ)²`, the
    /// top eigenvector of `Σ qᵢqᵢᵀ` (as scipy's `Rotation.mean`; F. L. Markley et al.,
    /// "Averaging Quaternions", J. Guidance, Control, and Dynamics 30(4), 2007).
    ///
    /// Signs of the inputs do not matter. The result is on the hemisphere of the first input.
    /// When the top eigenvalue is repeated the mean is not unique (e.g. two rotations a half
    /// turn apart); one of the candidates is returned, deterministically.
    ///
    /// # Errors
    /// As [`Rotation::weighted_mean`] (empty input).
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let rs = [Rotation::from_rotation_z(0.1), Rotation::from_rotation_z(0.3)];
    /// assert!(Rotation::mean(&rs).unwrap().approx_eq(Rotation::from_rotation_z(0.2), 1e-6));
    /// ```
    pub fn mean(rotations: &[Rotation]) -> Result<Rotation, Error> {
        weighted_mean_impl(rotations, None)
    }

    /// The weighted chordal L2 mean: the top eigenvector of `Σ wᵢ qᵢqᵢᵀ` (see
    /// [`Rotation::mean`]).
    ///
    /// The 4x4 sum is accumulated in f64 (also in the f32 build) and diagonalised by cyclic
    /// Jacobi rotations (at most 32 sweeps; 4x4 converges in about 5). Weights are scaled by
    /// their largest, so any finite weights work. No heap.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if `weights.len() != rotations.len()`; [`Error::OutOfRange`]
    /// for an empty input, a negative weight, or a total weight of zero; [`Error::NonFinite`]
    /// for a NaN or infinite weight.
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let rs = [Rotation::from_rotation_x(0.0), Rotation::from_rotation_x(1.0)];
    /// let m = Rotation::weighted_mean(&rs, &[1.0, 0.0]).unwrap();
    /// assert!(m.approx_eq(rs[0], 1e-6));
    /// assert!(Rotation::weighted_mean(&rs, &[1.0, -1.0]).is_err());
    /// ```
    pub fn weighted_mean(rotations: &[Rotation], weights: &[Real]) -> Result<Rotation, Error> {
        if weights.len() != rotations.len() {
            return Err(Error::LengthMismatch {
                expected: rotations.len(),
                found: weights.len(),
            });
        }
        weighted_mean_impl(rotations, Some(weights))
    }
}

/// Takes every key onto the hemisphere of the one before it (`keys[i]·keys[i−1] ≥ 0`), in
/// place, so that a sequence of quaternions is continuous as 4-vectors. The rotations do not
/// change.
///
/// Interpolation does not need this ([`Spline`] and [`Rotation::slerp`] align as they go), but
/// quaternions sampled from an aligned spline then never change sign at a keyframe.
pub fn align_hemispheres(keys: &mut [Rotation]) {
    let mut prev: Option<Vec4> = None;
    for k in keys.iter_mut() {
        let q = v4(*k);
        let q = match prev {
            Some(p) => align(p, q),
            None => q,
        };
        *k = rot(q);
        prev = Some(q);
    }
}

/// The timed squad helper for `q` with `p`, `n` already on `q`'s hemisphere.
fn helper(p: Vec4, q: Vec4, n: Vec4, dt_prev: Real, dt_next: Real) -> Vec4 {
    let ok = |d: Real| d > 0.0 && d.is_finite();
    let (wp, wn) = if ok(dt_prev) && ok(dt_next) {
        // Scale so that wp + wn = 1 without overflow.
        let m = dt_prev.max(dt_next);
        let (a, b) = (dt_prev / m, dt_next / m);
        (a / (a + b), b / (a + b))
    } else {
        (0.5, 0.5)
    };
    let ln_next = ln_short(rel(q, n));
    let ln_prev = ln_short(rel(q, p));
    // −(dt_prev·L_next + dt_next·L_prev) / (2(dt_prev + dt_next))
    let s = (ln_next * wp + ln_prev * wn) * -0.5;
    qmul(q, Vec4::from(super::kernels::rotvec::exp_pure(s)))
}

// `f64::from` and `as Real` are identities in the f64 build.
#[allow(clippy::useless_conversion, clippy::unnecessary_cast)]
fn weighted_mean_impl(rotations: &[Rotation], weights: Option<&[Real]>) -> Result<Rotation, Error> {
    if rotations.is_empty() {
        return Err(Error::OutOfRange {
            what: "mean needs at least one rotation",
        });
    }
    let mut wmax: Real = 0.0;
    if let Some(ws) = weights {
        for &w in ws {
            if !w.is_finite() {
                return Err(Error::NonFinite);
            }
            if w < 0.0 {
                return Err(Error::OutOfRange {
                    what: "weights must be >= 0",
                });
            }
            wmax = wmax.max(w);
        }
        if wmax <= 0.0 {
            return Err(Error::OutOfRange {
                what: "total weight must be > 0",
            });
        }
    }
    let mut m = [[0.0f64; 4]; 4];
    let mut first: Option<[f64; 4]> = None;
    for (i, r) in rotations.iter().enumerate() {
        let w = match weights {
            Some(ws) => match ws.get(i) {
                Some(&w) => f64::from(w / wmax),
                None => 0.0,
            },
            None => 1.0,
        };
        if w == 0.0 {
            continue;
        }
        let [x, y, z, qw] = r.to_xyzw();
        let q = [f64::from(x), f64::from(y), f64::from(z), f64::from(qw)];
        if first.is_none() {
            first = Some(q);
        }
        for (row, &qa) in m.iter_mut().zip(q.iter()) {
            for (cell, &qb) in row.iter_mut().zip(q.iter()) {
                *cell += w * qa * qb;
            }
        }
    }
    let v = crate::eigen::top_eigenvector4(m);
    let f = first.unwrap_or([0.0, 0.0, 0.0, 1.0]);
    let dot = v[0] * f[0] + v[1] * f[1] + v[2] * f[2] + v[3] * f[3];
    let sign = if dot < 0.0 { -1.0 } else { 1.0 };
    let q = Vec4::new(
        (sign * v[0]) as Real,
        (sign * v[1]) as Real,
        (sign * v[2]) as Real,
        (sign * v[3]) as Real,
    );
    Rotation::from_quat(Quat::from_vec4(q))
}

// ---------------------------------------------------------------------------------------------
// Keyframe spline
// ---------------------------------------------------------------------------------------------

/// Keyframe interpolation of rotations over borrowed slices: squad (smooth) or piecewise slerp
/// (scipy's `Slerp`), evaluated at any time with no heap and no precomputation.
///
/// # Choosing an interpolation (and what it costs)
///
/// | method | path | speed along it | at the keys | cost per sample (f32, x86_64) |
/// |---|---|---|---|---|
/// | [`Rotation::nlerp`] | the great arc | uneven: 0.64×–1.27× the mean for a half turn, within 0.5 % for 20° | — | ≈ 6 ns: a blend and a normalisation |
/// | [`Rotation::slerp`], [`Rotation::slerp_fast`] | the great arc | constant | — | ≈ 10 ns (0.6× glam's `Quat::slerp`): a square root, a division, ~25 SIMD multiply-adds, no trigonometry |
/// | [`Spline::slerp`] | great arcs through the keys | constant per segment | C0: the angular velocity jumps | a binary search + one slerp (≈ 25 ns for 16 keys) |
/// | [`Spline::squad`] | a smooth curve through the keys | smoothly varying | C1: continuous angular velocity | a binary search, 2 helpers (4 logs, 2 exps) and 3 slerps (≈ 230 ns); with helpers precomputed by [`Spline::helper`], [`Rotation::squad`] costs 3 slerps |
/// | [`Rotation::mean`] | — | — | — | one pass `Σ wᵢ qᵢqᵢᵀ` + a 4x4 Jacobi solve (≈ 0.9 µs for 16 rotations) |
///
/// * **nlerp** when the steps are small (per-frame blending, smoothing filters): within a
///   few degrees it is indistinguishable from slerp, and it is the cheapest.
/// * **slerp** for a transition between two orientations at constant angular speed (camera
///   moves; "turn to face" with [`Rotation::rotate_towards`]). `slerp_fast` is the same
///   kernel without the extrapolation branch, for batches and firmware.
/// * **[`Spline::slerp`]** to resample recorded keyframes as scipy's `Slerp` does (constant
///   speed on each segment, an abrupt change of angular velocity at each key).
/// * **[`Spline::squad`]** for animation through several keys: it passes through every key and
///   its angular velocity is continuous across keys, also for uneven key times.
/// * **[`Rotation::mean`]** to average noisy measurements of one orientation.
///
/// # Semantics
///
/// Keys are `(times[i], keys[i])` with strictly increasing finite times. At a key's time the
/// result is that key exactly. Outside `[times[0], times[last]]` the spline is **clamped**: it
/// returns the first or last key (a NaN time gives the first key). A single key gives that key
/// everywhere. The quaternion signs of the keys do not matter (each segment aligns its
/// neighbours), but the sign of the output follows the keys as given, so it can flip at a key;
/// call [`align_hemispheres`] on the keys first for a sign-continuous output.
///
/// Squad helpers come from [`Rotation::squad_intermediate_timed`] with the neighbouring keys'
/// times (so the spline is C1 in time, not only in the segment parameter); the first and last
/// key are their own helpers (the first and last segment start and end like a slerp between
/// their keys; with two keys the squad spline is the slerp).
///
/// ```
/// use rot_core::{Rotation, Spline};
/// let times = [0.0, 1.0, 3.0];
/// let keys = [
///     Rotation::IDENTITY,
///     Rotation::from_rotation_z(1.0),
///     Rotation::from_rotation_x(1.0),
/// ];
/// let spline = Spline::new(&times, &keys).unwrap();
/// assert_eq!(spline.squad(1.0), keys[1]);
/// assert_eq!(spline.squad(-5.0), keys[0]); // clamped
/// let halfway = spline.slerp(0.5); // scipy's Slerp
/// assert!(halfway.approx_eq(Rotation::from_rotation_z(0.5), 1e-6));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spline<'a> {
    times: &'a [Real],
    keys: &'a [Rotation],
}

impl<'a> Spline<'a> {
    /// A spline through the keys `keys[i]` at `times[i]` (borrowed, not copied).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the slices differ in length (`expected` is
    /// `times.len()`); [`Error::OutOfRange`] for no keys or times that are not strictly
    /// increasing (or whose differences overflow); [`Error::NonFinite`] for a NaN or infinite
    /// time.
    pub fn new(times: &'a [Real], keys: &'a [Rotation]) -> Result<Spline<'a>, Error> {
        if times.len() != keys.len() {
            return Err(Error::LengthMismatch {
                expected: times.len(),
                found: keys.len(),
            });
        }
        if times.is_empty() {
            return Err(Error::OutOfRange {
                what: "a spline needs at least one key",
            });
        }
        if times.iter().any(|t| !t.is_finite()) {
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
        Ok(Spline { times, keys })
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

    /// The segment containing time `t` and the position in it: `(i, h)` with
    /// `times[i] ≤ t ≤ times[i + 1]` and `h = (t − times[i]) / (times[i + 1] − times[i])` in
    /// `[0, 1]`. Clamped: before the first key `(0, 0.0)`; at or after the last key
    /// `(last, 0.0)` with `last = times.len() − 1` (there is no segment after it); NaN gives
    /// `(0, 0.0)`. Binary search, `O(log n)`.
    #[must_use]
    pub fn locate(&self, t: Real) -> (usize, Real) {
        let n = self.times.len();
        // Number of times ≤ t; 0 for t before the first key or NaN.
        let count = self.times.partition_point(|&x| x <= t);
        if count == 0 {
            return (0, 0.0);
        }
        let i = count - 1;
        if i + 1 >= n {
            return (n.saturating_sub(1), 0.0);
        }
        match (self.times.get(i), self.times.get(i + 1)) {
            (Some(&t0), Some(&t1)) => {
                let h = (t - t0) / (t1 - t0);
                #[allow(clippy::manual_clamp)]
                let h = h.max(0.0).min(1.0);
                (i, h)
            }
            _ => (i, 0.0),
        }
    }

    /// Key `i` as a 4-vector (the identity if out of range, which callers never ask for).
    fn key(&self, i: usize) -> Vec4 {
        self.keys.get(i).map_or(Vec4::W, |r| v4(*r))
    }

    fn time(&self, i: usize) -> Real {
        self.times.get(i).copied().unwrap_or(0.0)
    }

    /// The timed squad helper of key `i` given that key as the 4-vector `q` (possibly negated).
    fn helper_at(&self, i: usize, q: Vec4) -> Vec4 {
        let last = self.keys.len().saturating_sub(1);
        if i == 0 || i >= last {
            return q;
        }
        let p = align(q, self.key(i - 1));
        let n = align(q, self.key(i + 1));
        let dt_prev = self.time(i) - self.time(i - 1);
        let dt_next = self.time(i + 1) - self.time(i);
        helper(p, q, n, dt_prev, dt_next)
    }

    /// The squad helper ("intermediate") rotation of key `i`, as [`Spline::squad`] uses it, or
    /// `None` if `i` is out of range: [`Rotation::squad_intermediate_timed`] of the neighbours
    /// with their time spacings, and the key itself for the first and last key.
    ///
    /// For hot loops over a fixed spline, compute these once per key and call
    /// `keys[i].squad(helper[i], helper[i + 1], keys[i + 1], h)` with `(i, h)` from
    /// [`Spline::locate`]: the same result, a third of the cost.
    #[must_use]
    pub fn helper(&self, i: usize) -> Option<Rotation> {
        self.keys.get(i).map(|k| rot(self.helper_at(i, v4(*k))))
    }

    /// The squad spline at time `t` (C1 through every key; see the type's documentation).
    ///
    /// ```
    /// use rot_core::{Rotation, Spline};
    /// let times = [0.0, 0.5, 2.0, 2.5];
    /// let keys = [0.0, 1.0, 0.5, 2.0].map(Rotation::from_rotation_y);
    /// let s = Spline::new(&times, &keys).unwrap();
    /// for (t, k) in times.iter().zip(&keys) {
    ///     assert_eq!(s.squad(*t), *k);
    /// }
    /// ```
    #[must_use]
    pub fn squad(&self, t: Real) -> Rotation {
        let (i, h) = self.locate(t);
        let q0 = self.key(i);
        if h == 0.0 || i + 1 >= self.keys.len() {
            return rot(q0);
        }
        let q1 = align(q0, self.key(i + 1));
        let s0 = self.helper_at(i, q0);
        let s1 = align(q1, self.helper_at(i + 1, q1));
        let inner = arc(q0, q1, h);
        let outer = arc(align(q0, s0), s1, h);
        squad_blend(inner, outer, 2.0 * h * (1.0 - h))
    }

    /// Piecewise slerp between consecutive keys at time `t`: scipy's
    /// `scipy.spatial.transform.Slerp`, which interpolates the rotation vector of the relative
    /// rotation, `rᵢ · exp(h · rotvec(rᵢ⁻¹ rᵢ₊₁))` — the same rotation as the short-way
    /// [`Rotation::slerp`] used here. Continuous, constant angular velocity on each segment,
    /// clamped outside the key times (scipy raises an error there instead).
    #[must_use]
    pub fn slerp(&self, t: Real) -> Rotation {
        let (i, h) = self.locate(t);
        let q0 = self.key(i);
        if h == 0.0 || i + 1 >= self.keys.len() {
            return rot(q0);
        }
        rot(arc_poly(q0, align(q0, self.key(i + 1)), h))
    }
}
