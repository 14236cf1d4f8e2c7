//! Axis-angle, rotation vectors, and the quaternion exponential, logarithm and power.
//!
//! Everything here goes through two kernels on the *half* rotation vector `h = (θ/2)·n`:
//!
//! - `exp_pure(h) = (sinc|h| · h, cos|h|)`, the exponential of a pure quaternion, and
//! - `ln_unit(q) = atan2(|v|, w)/|v| · v`, the logarithm of a unit quaternion `(v, w)`, `w ≥ 0`.
//!
//! `exp_pure` takes `sinc|h|` and `cos|h|` from `|h|²` alone by minimax polynomials (those of
//! the vector `sin_cos`) up to `|h|` = 1.5708, a little above half a turn of the rotation, and
//! the closed form beyond: no division, so tiny angles need no series. `ln_unit` switches to the
//! Taylor series below a small cutoff (2⁻⁵ in `f32`, 2⁻¹⁰ in `f64`), as Grassia (1998),
//! "Practical parameterization of rotations using the exponential map" (J. Graphics Tools 3(3)),
//! § 3 recommends, so that tiny angles neither divide 0 by 0 nor lose digits to underflow of the
//! squared norm. Below the cutoff the first dropped term is under ε/800 of the result (the series
//! is exact to rounding); above it the closed form is accurate to a few ulp.
//! Angles are recovered with `atan2(|v|, w)` rather than `acos(w)` or `asin(|v|)`, which lose
//! half their digits near 0° and 180° respectively.
//! Derivation: `docs/derivations.md#small-angle-series`.
//!
//! `Rotation::ln`, `Rotation::to_rotvec` and `Rotation::powf` take the quaternion with `w ≥ 0`
//! first (the short way round); the general [`quat_exp`] and [`quat_ln`] do not.
//!
//! # Accuracy (measured, `tests/axis_angle.rs` and `tests/scipy_reference.rs`)
//!
//! In ε of the precision (f64: 2.2e-16, f32: 1.2e-7), over random and adversarial inputs
//! (angles 1e-15 .. 1e-3 from 0° and 180°, subnormal and huge vectors, non-unit quaternions):
//! `from_rotvec` within 3.6ε rad of `from_axis_angle`; `to_axis_angle`/`to_rotvec` angles within
//! 2ε relative near 0° and 2ε absolute near 180°; round trips through axis-angle, rotation
//! vector and `exp(ln)` within 5.1ε rad; `quat_exp(quat_ln(q))` within `2.2ε·(1 + |ln|q||)`
//! relative (f64, 3.0ε with the libm back end; 3.7ε in f32); `powf` within 17ε rad of the
//! products it must equal. f64 agrees with scipy 1.17 to 1e-15 (rotations and rotation
//! vectors). The f32 path, against the f64 path on the same inputs: `from_axis_angle` 1.8e-7
//! rad, `from_rotvec` 3.1e-7 rad for `|v| ≤ π` (the polynomials; at their switches too), 6.5e-7 for
//! `|v| ≤ 2π` (7.3e-7 with the libm back end; beyond, `|v|` itself is rounded: `ε·|v|`),
//! `to_axis_angle` angle 2.2e-7 rad, `to_rotvec` 4.5e-7, `exp` 6.3e-7 rad, `powf` 5.6e-7 rad
//! for `|t| ≤ 1` (the rounding of `ln q` grows with `|t|`: `4.5e-7·(1 + |t|)`), returned
//! quaternions unit to 1.9e-7 (`from_rotvec` near `|v| = π`; 1.8e-7 elsewhere). Measured by
//! `cargo test -p rot-core --test axis_angle -- --nocapture --test-threads=1 2>&1 | grep worst`.

use super::kernels::angle::{DEG_PER_RAD, RAD_PER_DEG};
use super::{consts, Quat, Real, Rotation, Vec3, Vec4};
use crate::math;
use crate::Error;

use super::kernels::norm::normalize3_robust;
use super::kernels::rotvec::{exp_pure, ln_unit, quat_from_axis_angle_lanes};

impl Rotation {
    /// The rotation by `angle` radians (counter-clockwise, right-handed) about `axis`, which is
    /// normalised first.
    ///
    /// The axis is normalised robustly (scaled by its largest component first), so huge and
    /// subnormal axes work. Any finite angle is accepted; the quaternion is
    /// `(sin(angle/2)·n, cos(angle/2))`, so angles beyond π give `w < 0` (the same rotation as
    /// the short way round).
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] for a zero axis, [`Error::NonFinite`] for non-finite input.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Error, Rotation};
    /// let r = Rotation::from_axis_angle(Vec3::new(0.0, 0.0, 5.0), core::f32::consts::FRAC_PI_2)?;
    /// assert!((r * Vec3::X - Vec3::Y).length() < 1e-6);
    /// assert_eq!(Rotation::from_axis_angle(Vec3::ZERO, 1.0), Err(Error::ZeroNorm));
    /// # Ok::<(), Error>(())
    /// ```
    #[inline]
    pub fn from_axis_angle(axis: Vec3, angle: Real) -> Result<Rotation, Error> {
        if !angle.is_finite() {
            return Err(Error::NonFinite);
        }
        let (n, _) = normalize3_robust(axis)?;
        Ok(Rotation::from_axis_angle_unchecked(n, angle))
    }

    /// As [`Rotation::from_axis_angle`], assuming `axis` is unit and everything finite.
    ///
    /// A non-unit axis gives a non-unit quaternion (garbage, but never a panic).
    #[inline]
    #[must_use]
    pub fn from_axis_angle_unchecked(axis: Vec3, angle: Real) -> Rotation {
        let q = quat_from_axis_angle_lanes::<Real>(axis.to_array(), angle);
        Rotation::from_quat_unchecked(Quat::from_array(q))
    }

    /// The unit axis and the angle in `[0, π]`. The identity gives the axis `+x` and angle 0.
    ///
    /// The angle is `2·atan2(|v|, |w|)` (accurate near 0° and 180° alike) and the axis is the
    /// vector part normalised robustly, both of the quaternion taken in [`Rotation::canonical`]
    /// form, so `q` and `−q` give the same result, also at exactly 180°.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let (axis, angle) = Rotation::from_rotation_y(-0.5).to_axis_angle();
    /// assert!((axis - -Vec3::Y).length() < 1e-7 && (angle - 0.5).abs() < 1e-7);
    /// assert_eq!(Rotation::IDENTITY.to_axis_angle(), (Vec3::X, 0.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn to_axis_angle(self) -> (Vec3, Real) {
        let q = self.canonical().to_quat();
        match normalize3_robust(Vec3::new(q.x, q.y, q.z)) {
            Ok((n, s)) => (n, 2.0 * math::atan2(s, q.w)),
            Err(Error::ZeroNorm) => (Vec3::X, 0.0),
            // Only reachable through `from_quat_unchecked` with non-finite components.
            Err(_) => (Vec3::X, Real::NAN),
        }
    }

    /// The rotation whose rotation vector is `v`: angle `|v|` about `v / |v|`.
    ///
    /// Computed as `q = (sin(θ/2)/θ · v, cos(θ/2))`, `θ = |v|`, with `sin(θ/2)/(θ/2)` and
    /// `cos(θ/2)` as minimax polynomials in `θ²` for `θ ≤ 3.1416` (no division: tiny `θ` need no
    /// series; `docs/derivations.md#small-angle-series`), the closed form beyond, no overflow for huge
    /// `v` (the angle of a vector so long that its ulp exceeds 2π is meaningless, but the result
    /// is a unit quaternion about the right axis). Same as scipy's `Rotation.from_rotvec`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite input (zero gives the identity).
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let r = Rotation::from_rotvec(Vec3::new(0.0, 0.0, core::f32::consts::PI))?;
    /// assert!((r * Vec3::X + Vec3::X).length() < 1e-6);
    /// assert_eq!(Rotation::from_rotvec(Vec3::ZERO)?, Rotation::IDENTITY);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    pub fn from_rotvec(v: Vec3) -> Result<Rotation, Error> {
        if !v.is_finite() {
            return Err(Error::NonFinite);
        }
        Ok(Rotation::from_rotvec_unchecked(v))
    }

    /// As [`Rotation::from_rotvec`] without the finiteness check.
    ///
    /// Non-finite input gives a non-finite quaternion, never a panic.
    #[inline]
    #[must_use]
    pub fn from_rotvec_unchecked(v: Vec3) -> Rotation {
        Rotation::from_quat_unchecked(exp_pure(0.5 * v))
    }

    /// As [`Rotation::from_rotvec`] with `v` in degrees (scipy's `degrees=True`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite input.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let r = Rotation::from_rotvec_degrees(Vec3::new(90.0, 0.0, 0.0))?;
    /// assert!((r * Vec3::Y - Vec3::Z).length() < 1e-6);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    pub fn from_rotvec_degrees(v: Vec3) -> Result<Rotation, Error> {
        Rotation::from_rotvec(v * RAD_PER_DEG)
    }

    /// The rotation vector: the unit axis times the angle, `|v| ≤ π`.
    ///
    /// Computed as `θ/|v_q| · v_q` on the quaternion `(v_q, w)` with `w ≥ 0`, where
    /// `θ = 2·atan2(|v_q|, w)`, with the atan series for tiny `|v_q|`. The bound `|v| ≤ π` holds
    /// to one rounding (`|v|` may exceed the float `π` by an ulp). At exactly 180° the sign of
    /// `v` is that of [`Rotation::canonical`]. Same as scipy's `Rotation.as_rotvec`.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let v = Rotation::from_rotation_x(-3.0).to_rotvec();
    /// assert!((v - Vec3::new(-3.0, 0.0, 0.0)).length() < 1e-6);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_rotvec(self) -> Vec3 {
        2.0 * self.ln()
    }

    /// The rotation vector in degrees, `|v| ≤ 180` (scipy's `as_rotvec(degrees=True)`).
    #[inline]
    #[must_use]
    pub fn to_rotvec_degrees(self) -> Vec3 {
        self.to_rotvec() * DEG_PER_RAD
    }

    /// The logarithm of the unit quaternion: the pure quaternion `(θ/2)·axis`, returned as its
    /// vector part (half the rotation vector).
    ///
    /// Taken on the quaternion in [`Rotation::canonical`] form (`w ≥ 0`, the short way), so
    /// `|ln| ≤ π/2` and `Rotation::exp(r.ln())` is `r` (as [`Rotation::canonical`] stores it).
    /// For the logarithm of `−q` taken literally, use [`quat_ln`].
    #[inline]
    #[must_use]
    pub fn ln(self) -> Vec3 {
        ln_unit(self.canonical().to_quat())
    }

    /// The exponential of the pure quaternion with vector part `v`: the rotation by `2|v|`
    /// about `v` (inverse of [`Rotation::ln`]).
    ///
    /// `(sin|v|/|v| · v, cos|v|)`, as polynomials in `|v|²` for `|v| ≤ 1.5708` (see
    /// [`Rotation::from_rotvec`]); huge `v` give a unit
    /// quaternion about `v` (never NaN).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite input.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let r = Rotation::from_rotation_z(0.25);
    /// let back = Rotation::exp(r.ln())?;
    /// assert!(back.angle_to(r) < 1e-7);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    pub fn exp(v: Vec3) -> Result<Rotation, Error> {
        if !v.is_finite() {
            return Err(Error::NonFinite);
        }
        Ok(Rotation::from_quat_unchecked(exp_pure(v)))
    }

    /// `self` raised to the power `t`: the same axis, `t` times the angle (taken the short way).
    ///
    /// Computed as `exp(t · ln q)` on the quaternion with `w ≥ 0`, through the same kernels as
    /// [`Rotation::ln`] and [`Rotation::exp`], so tiny angles keep their relative accuracy.
    /// `t = 0` gives exactly the identity and `t = 1` exactly `self`; `t = −1` is the inverse
    /// and `t = 1/2` the square root. A half turn (`w = 0`) turns about the axis of
    /// [`Rotation::canonical`]. If `|t|` is so large that `t·θ` overflows, the angle is clamped
    /// (see [`Rotation::exp`]).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite `t` (or a non-finite `self`, which only
    /// [`Rotation::from_quat_unchecked`] can make).
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let r = Rotation::from_rotation_x(1.2);
    /// let third = r.powf(1.0 / 3.0)?;
    /// assert!((third * third * third).angle_to(r) < 1e-6);
    /// assert!((third.angle() - 0.4).abs() < 1e-6);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    pub fn powf(self, t: Real) -> Result<Rotation, Error> {
        if !t.is_finite() {
            return Err(Error::NonFinite);
        }
        if t == 0.0 {
            return Ok(Rotation::IDENTITY);
        }
        if t == 1.0 {
            return Ok(self);
        }
        let q = self.canonical().to_quat();
        let h = ln_unit(q);
        let p = h * t;
        if p.is_finite() {
            return Ok(Rotation::from_quat_unchecked(exp_pure(p)));
        }
        // t·h overflowed: keep the axis (and its sign), clamp the angle.
        match normalize3_robust(h) {
            Ok((n, _)) => Ok(Rotation::from_quat_unchecked(exp_pure(
                n * math::copysign(Real::MAX, t),
            ))),
            // Not reachable for a finite rotation (h = 0 cannot overflow).
            Err(e) => Err(e),
        }
    }
}

/// The exponential of a general quaternion `q = (v, w)`: `e^w (cos|v| + sin|v| v/|v|)`.
///
/// Any finite `q` gives a result without NaN: zero `v` gives the real `e^w`; `|v| ≤ 1.5708`
/// uses the polynomials of [`Rotation::exp`]; `e^w` that overflows is applied as `e^(w/2)·e^(w/2)` per
/// component (so components whose true value is finite stay finite) and zero components stay
/// zero. `quat_exp(0)` is `1` (the identity quaternion). Non-finite input gives non-finite
/// output.
///
/// ```
/// use rot_core::{glam::Quat, quat_exp, quat_ln};
/// let q = Quat::from_xyzw(0.3, -0.2, 0.1, 2.0);
/// assert!((quat_exp(quat_ln(q)) - q).length() < 1e-6);
/// assert_eq!(quat_exp(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)), Quat::IDENTITY);
/// ```
#[must_use]
pub fn quat_exp(q: Quat) -> Quat {
    let u = exp_pure(Vec3::new(q.x, q.y, q.z));
    let e = math::exp(q.w);
    if e <= Real::MAX {
        return u * e;
    }
    // e^w overflows (or w is NaN, which propagates through the products).
    let half = math::exp(0.5 * q.w);
    let scale = |c: Real| if c == 0.0 { c } else { (c * half) * half };
    Quat::from_xyzw(scale(u.x), scale(u.y), scale(u.z), scale(u.w))
}

/// The natural logarithm of a general non-zero quaternion: `(ln|q|, acos(w/|q|) v/|v|)`.
/// Zero gives `w = −∞`.
///
/// Computed without overflow or underflow on `q` scaled by its largest component, with the
/// angle as `atan2(|v|, w)` (equal to `acos(w/|q|)`, but accurate near 0 and π). The vector
/// part has length in `[0, π]`; unlike [`Rotation::ln`] it is not taken the short way, so
/// `quat_exp(quat_ln(q)) = q` for every non-zero finite `q`.
///
/// Special values: a zero vector part with `w > 0` gives `(0, 0, 0, ln w)`; with `w < 0`
/// (a negative real, whose logarithm is `ln|w| + π·u` for any unit `u`) it gives the vector
/// part `(π, 0, 0)`, the `+x` choice of [`Rotation::to_axis_angle`]. Zero gives
/// `(0, 0, 0, −∞)`. NaN or infinite components give NaN.
///
/// ```
/// use rot_core::{glam::Quat, quat_ln};
/// let l = quat_ln(Quat::from_xyzw(0.0, 0.0, 0.0, -2.0));
/// assert!((l.x - core::f32::consts::PI).abs() < 1e-6 && (l.w - 2f32.ln()).abs() < 1e-6);
/// assert_eq!(quat_ln(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)).w, f32::NEG_INFINITY);
/// ```
#[must_use]
pub fn quat_ln(q: Quat) -> Quat {
    let q4 = Vec4::from(q);
    if !q4.is_finite() {
        return Quat::from_xyzw(Real::NAN, Real::NAN, Real::NAN, Real::NAN);
    }
    let m = q4.abs().max_element();
    if m == 0.0 {
        return Quat::from_xyzw(0.0, 0.0, 0.0, Real::NEG_INFINITY);
    }
    let u = q4 / m;
    // |q| = m·|u| with |u| in [1, 2]: no overflow or underflow.
    let log_norm = math::ln(m) + 0.5 * math::ln(u.length_squared());
    let v = match normalize3_robust(Vec3::new(u.x, u.y, u.z)) {
        Ok((n, s)) => n * math::atan2(s, u.w),
        Err(_) if u.w < 0.0 => Vec3::new(consts::PI, 0.0, 0.0),
        Err(_) => Vec3::ZERO,
    };
    Quat::from_xyzw(v.x, v.y, v.z, log_norm)
}
