//! Slerp and its relatives: `slerp`, `slerp_fast`, `slerp_long`, `nlerp`, `rotate_towards`.
//!
//! # The slerp kernel
//!
//! Slerp is `q(t) = sin((1−t)θ)/sin θ · a + sin(tθ)/sin θ · b` with `cos θ = a·b ≥ 0` after the
//! short-way flip. Following D. Eberly, "A Fast and Accurate Algorithm for Computing SLERP",
//! Journal of Graphics, GPU, and Game Tools 15(3), 2011, the ratios are polynomials in
//! `y = cos θ − 1` with factors `u_i s² − v_i`, so slerp needs no trigonometry and no division by
//! `sin θ`, and is exact for tiny angles. The adaptation made here: the arc is first halved at
//! the midpoint `m = (a + b)/|a + b|` (never formed: `1/|a + b|` is folded into the two weights),
//! where 5 terms (`f32`) or 16 terms (`f64`) reach a fraction of an ulp, with the last
//! coefficients refit for the half arc. Error of the approximation itself: 2.3e-8 (f32), 1.9e-17
//! (f64); the endpoints are reproduced bit for bit. The kernel is `kernels::arc::arc_poly`.
//! Derivation: `docs/derivations.md#slerp-polynomial`.

use super::{align, arc_poly, math, nlerp_lanes, rot, v4, Real, Rotation, Vec4};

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
/// angles and for nearly antipodal ends (no division by `sin θ`). For antipodal ends (`ê`
/// undefined) it picks a fixed perpendicular direction.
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
    // (0.2 off at t = −4e31). One more projection, now of the unit direction, is orthogonal to
    // working precision; if it leaves less than half (ê was mostly along p), any perpendicular
    // serves, the angle being rounding too.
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
pub(super) fn arc(a: Vec4, b: Vec4, t: Real) -> Vec4 {
    if (0.0..=1.0).contains(&t) && a.dot(b) >= 0.0 {
        arc_poly(a, b, t)
    } else {
        arc_trig(a, b, t)
    }
}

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
    /// 25 SIMD multiply-adds (f32; 16 terms in f64); no `sin`, `acos`, `atan2`.
    /// Derivation: `docs/derivations.md#slerp-polynomial`.
    ///
    /// Measured worst error (same test as [`Rotation::slerp`], including near-antipodal
    /// quaternion pairs, which take the short way so the dot product is ≥ 0): f32 3.4e-7 rad,
    /// unit to 3.5e-7 as slerp; f64 1.4e-15 rad. Endpoints exact, as for slerp.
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
    #[inline]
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
}
