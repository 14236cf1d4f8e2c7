//! Exponential coordinates of rigid transforms: the SE(3) exponential and logarithm, and powers.
//!
//! The exponential coordinates `[φ, ρ]` of a transform are the rotation vector `φ` (angle
//! `θ = |φ|` about `n = φ/θ`) and the translation part `ρ` of the twist whose exponential it
//! is: `R = exp([φ]×)`, `t = V(φ) ρ` with the left Jacobian of SO(3)
//! `V(φ) = I + (1 − cos θ)/θ · [n]× + (1 − sin θ/θ) · [n]×²`, and back
//! `ρ = V⁻¹ t = t − ½ [φ]× t + (1 − (θ/2) cot(θ/2)) · [n]×² t` (the same coordinates as
//! scipy's `RigidTransform.from_exp_coords`/`as_exp_coords`; the exponential coordinates of
//! rigid motion of Murray, Li & Sastry, "A Mathematical Introduction to Robotic Manipulation",
//! 1994, ch. 2, written here on the unit axis and the half angle `h = θ/2`).
//!
//! The coefficients come from one `sin_cos(h)` (and, for the logarithm, from the quaternion's
//! own `(|v|, w) = (sin h, cos h)`): `(1 − cos θ)/θ = sin²h / h`, `1 − sin θ/θ = 1 − sin h cos h / h`,
//! `1 − h cot h = 1 − h w / |v|`. Below the crate's small-angle cutoff on `h` (2⁻⁵ in `f32`,
//! 2⁻¹⁰ in `f64`) they are replaced by their Taylor series (Grassia 1998, as for rotation
//! vectors), so tiny angles neither divide 0 by 0 nor cancel. Above it the cancellation in
//! `1 − sin θ/θ` and `1 − h cot h` costs an absolute error of a few ε in the coefficient,
//! which multiplies a vector no longer than `|ρ|` (or `|t|`): the result keeps a few ε of
//! relative accuracy, since `|V ρ| ≥ (2/π)|ρ|` for `θ ≤ π`.
//! Derivation: `docs/derivations.md#se3-exponential-and-logarithm`.
//!
//! Measured (`tests/rigid.rs`, `tests/scipy_rigid.rs`; rotation angles 1e-15 .. 1e-3 from 0
//! and from π, translations 1 .. 1e3, and random transforms): `exp(log T)` is within 8.0e-16
//! rad and 7.4e-16 (translation, relative) of `T` in `f64`, 4.0e-7 rad and 3.6e-7 in `f32`;
//! `to_exp_coords` in `f32` is within 4.3e-7 rad (rotation vector) and 2.8e-7 (translation
//! part, relative) of the `f64` path on the same input, and both directions agree with scipy to
//! 1.5e-15 in `f64`. Tiny rotations keep their rotation vector's relative accuracy (2ε).
//!
//! This file is compiled once per precision (see `lib.rs`).

use super::kernels::norm::{length3_small, normalize3_robust};
use super::{params, Real, RigidTransform, Rotation, Vec3};
use crate::math;
use crate::Error;

/// Below this half angle the series replace the closed forms (`params`, in `f32.rs`/`f64.rs`).
const CUTOFF: Real = params::SMALL_ANGLE_SERIES_CUTOFF;

/// `V(φ) ρ` for the rotation vector `φ` (the translation of the exponential of `[φ, ρ]`).
fn left_jacobian_times(phi: Vec3, rho: Vec3) -> Vec3 {
    let Ok((n, theta)) = normalize3_robust(phi) else {
        // φ = 0 (V = I), or not finite (garbage in: NaN out, never a panic).
        return if phi.is_finite() { rho } else { Vec3::NAN };
    };
    // Beyond the largest finite angle the angle is meaningless (its ulp exceeds 2π); clamp it
    // so that sin and cos stay defined, as `Rotation::from_rotvec` does.
    let h = 0.5 * theta.min(Real::MAX);
    let (a, b) = if h < CUTOFF {
        // sinc h = 1 − h²/6 + h⁴/120; (1 − cos θ)/θ = h sinc²h;
        // 1 − sin θ/θ = θ²/6 − θ⁴/120 + θ⁶/5040 = (2h²/3)(1 − h²/5 (1 − 2h²/21)).
        let h2 = h * h;
        let sinc = 1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0));
        (
            h * sinc * sinc,
            (2.0 / 3.0) * h2 * (1.0 - h2 * (0.2 - h2 * (2.0 / 105.0))),
        )
    } else {
        let (s, c) = math::sin_cos(h);
        (s * s / h, 1.0 - s * c / h)
    };
    let nr = n.cross(rho);
    rho + nr * a + n.cross(nr) * b
}

impl RigidTransform {
    /// The transform of the exponential coordinates `[φx, φy, φz, ρx, ρy, ρz]`: the rotation
    /// vector `φ` and the translation part `ρ` of the twist (scipy's `from_exp_coords`).
    ///
    /// The rotation is [`Rotation::from_rotvec`] of `φ`; the translation is `V(φ) ρ` (see the
    /// module documentation), so a twist with `φ = 0` is the pure translation `ρ`, and
    /// `[φ, ρ]` with `ρ` along `φ` a screw motion along its axis. Any finite `φ` is accepted
    /// (angles beyond π wind around); the series below the small-angle cutoff keep tiny
    /// angles exact.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite coordinate (or a translation that overflows).
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RigidTransform};
    /// use core::f32::consts::PI;
    /// // Half a turn about z while moving 1 along z: a screw; the x axis point (1, 0, 0)
    /// // ends at (−1, 0, 1).
    /// let screw = RigidTransform::from_exp_coords([0.0, 0.0, PI, 0.0, 0.0, 1.0])?;
    /// assert!((screw.transform_point(Vec3::ZERO) - Vec3::Z).length() < 1e-6);
    /// assert!((screw.transform_point(Vec3::X) - Vec3::new(-1.0, 0.0, 1.0)).length() < 1e-6);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    pub fn from_exp_coords(coords: [Real; 6]) -> Result<RigidTransform, Error> {
        let [px, py, pz, rx, ry, rz] = coords;
        let (phi, rho) = (Vec3::new(px, py, pz), Vec3::new(rx, ry, rz));
        if !(phi.is_finite() && rho.is_finite()) {
            return Err(Error::NonFinite);
        }
        RigidTransform::from_components(
            left_jacobian_times(phi, rho),
            Rotation::from_rotvec_unchecked(phi),
        )
    }

    /// `exp([φ, ρ])` without checks, for `φ`, `ρ` finite (non-finite input gives non-finite
    /// output, never a panic).
    #[inline]
    pub(crate) fn exp_unchecked(phi: Vec3, rho: Vec3) -> RigidTransform {
        RigidTransform::from_components_unchecked(
            left_jacobian_times(phi, rho),
            Rotation::from_rotvec_unchecked(phi),
        )
    }

    /// The exponential coordinates `[φx, φy, φz, ρx, ρy, ρz]` (scipy's `as_exp_coords`): the
    /// rotation vector `φ` as [`Rotation::to_rotvec`] gives it (`|φ| ≤ π`, the short way; at
    /// exactly a half turn the sign of [`Rotation::canonical`]), then `ρ = V(φ)⁻¹ t`.
    ///
    /// The inverse of [`RigidTransform::from_exp_coords`] for `|φ| < π`. At a half turn both
    /// signs of `φ` are logarithms (with different `ρ`); this one goes with the canonical sign.
    ///
    /// ```
    /// use rot_core::RigidTransform;
    /// let coords = [0.1, -0.2, 0.3, 1.0, 2.0, 3.0];
    /// let back = RigidTransform::from_exp_coords(coords)?.to_exp_coords();
    /// assert!(back.iter().zip(coords).all(|(a, b)| (a - b).abs() < 1e-6));
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[must_use]
    pub fn to_exp_coords(self) -> [Real; 6] {
        let (phi, rho) = self.log_parts();
        [phi.x, phi.y, phi.z, rho.x, rho.y, rho.z]
    }

    /// `(φ, ρ)`, the logarithm as [`RigidTransform::to_exp_coords`] computes it.
    pub(crate) fn log_parts(self) -> (Vec3, Vec3) {
        let r = self.rotation();
        let t = self.translation();
        // l = h n, the half rotation vector, from the quaternion with w ≥ 0 (the short way).
        let l = r.ln();
        let q = r.canonical().to_quat();
        let s = length3_small(q.xyz());
        let h = math::atan2(s, q.w);
        // k = (1 − h cot h)/h², so that V⁻¹ t = t − l × t + k l × (l × t).
        let k = if h < CUTOFF {
            // 1/3 + h²/45 + 2h⁴/945.
            let h2 = h * h;
            1.0 / 3.0 + h2 * (1.0 / 45.0 + h2 * (2.0 / 945.0))
        } else {
            (1.0 - h * q.w / s) / (h * h)
        };
        let lt = l.cross(t);
        (2.0 * l, t - lt + l.cross(lt) * k)
    }

    /// `self` raised to the power `p`: the transform of exponential coordinates
    /// `p · to_exp_coords()` (scipy's `RigidTransform.__pow__`), the screw motion taken `p`
    /// times as far along the same screw. `p = 0` gives the identity, `p = 1` `self` and
    /// `p = −1` [`RigidTransform::inverse`], exactly; `p = ½` is the square root
    /// (`h * h = self`).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `p`, or a `p` so large that the coordinates or the
    /// translation overflow.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RigidTransform, Rotation};
    /// let t = RigidTransform::from_components(Vec3::new(1.0, 0.0, 0.5), Rotation::from_rotation_z(1.0))?;
    /// let half = t.powf(0.5)?;
    /// assert!((half * half).approx_eq(t, 1e-6, 1e-6));
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    pub fn powf(self, p: Real) -> Result<RigidTransform, Error> {
        if !p.is_finite() {
            return Err(Error::NonFinite);
        }
        if p == 0.0 {
            return Ok(RigidTransform::IDENTITY);
        }
        if p == 1.0 {
            return Ok(self);
        }
        if p == -1.0 {
            return Ok(self.inverse());
        }
        let (phi, rho) = self.log_parts();
        let (phi, rho) = (phi * p, rho * p);
        if !(phi.is_finite() && rho.is_finite()) {
            return Err(Error::NonFinite);
        }
        let out = RigidTransform::exp_unchecked(phi, rho);
        if out.translation().is_finite() {
            Ok(out)
        } else {
            Err(Error::NonFinite)
        }
    }
}
