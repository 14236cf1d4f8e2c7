//! Modified Rodrigues parameters (MRP): `p = n·tan(θ/4)`, and their shadow set.
//!
//! Shuster (1993), "A survey of attitude representations", J. Astronautical Sciences 41(4),
//! §6: with the quaternion `q = (v, w)`, `p = v/(1 + w)` and `q = (2p, 1 − |p|²)/(1 + |p|²)`.
//! `q` and `−q` give the two parameter sets of one rotation, `p` and its shadow
//! `−p/|p|²`; the one of norm at most 1 (rotation angle at most π) is the one returned, as in
//! scipy. This file is compiled once per precision (see `lib.rs`).

use super::{Quat, Rotation, Vec3};
use crate::Error;

/// `−p/|p|²` without overflow or underflow in `|p|²`, or `None` if it is not finite.
#[inline]
fn shadow(p: Vec3) -> Option<Vec3> {
    let m = p.abs().max_element();
    if !p.is_finite() || m == 0.0 {
        return None;
    }
    let u = p / m;
    let s = -(u / (u.length_squared() * m));
    s.is_finite().then_some(s)
}

impl Rotation {
    /// The rotation with modified Rodrigues parameters `p` (`n·tan(θ/4)` for the rotation by
    /// `θ` about the unit axis `n`).
    ///
    /// Every finite `p` is a rotation: `|p| ≤ 1` for angles up to π, `|p| > 1` for the shadow
    /// set (the same rotation as `−p/|p|²`), `p = 0` the identity. The quaternion is
    /// `(2p, 1 − |p|²)/(1 + |p|²)`, evaluated on `p` scaled by its largest component when that
    /// exceeds 1, so `|p|²` never overflows (huge `p` tend to the identity). Accuracy (measured):
    /// within 3.1e-16 rad of scipy's `from_mrp` (`tests/scipy_frames.rs`); `from_mrp` of
    /// [`to_mrp`](Rotation::to_mrp) or of the shadow rebuilds the rotation to 4.5e-7 rad in
    /// `f32` and 8.3e-16 rad in `f64` (`tests/mrp.rs`, random rotations and 1e-29..1 rad
    /// from 0 and from π).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if a component is NaN or infinite.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let p = Vec3::new(0.0, 0.0, (0.5f32 / 4.0).tan());        // 0.5 rad about z
    /// let r = Rotation::from_mrp(p).unwrap();
    /// assert!(r.approx_eq(Rotation::from_rotation_z(0.5), 1e-6));
    /// let shadow = Rotation::mrp_shadow(p).unwrap();           // the same rotation
    /// assert!(Rotation::from_mrp(shadow).unwrap().approx_eq(r, 1e-6));
    /// ```
    pub fn from_mrp(p: Vec3) -> Result<Rotation, Error> {
        if !p.is_finite() {
            return Err(Error::NonFinite);
        }
        let m = p.abs().max_element();
        let (v, w) = if m <= 1.0 {
            let n2 = p.length_squared();
            let d = 1.0 + n2;
            (p * (2.0 / d), (1.0 - n2) / d)
        } else {
            // Divide numerator and denominator by m²: (2u/m, 1/m² − |u|²)/(1/m² + |u|²).
            let u = p / m;
            let n2 = u.length_squared();
            let i2 = (1.0 / m) / m;
            let d = i2 + n2;
            (u * ((2.0 / m) / d), (i2 - n2) / d)
        };
        Ok(Rotation::from_quat_unchecked(Quat::from_xyzw(
            v.x, v.y, v.z, w,
        )))
    }

    /// The modified Rodrigues parameters of norm at most 1: `v/(1 + w)` of the quaternion in
    /// [`canonical`](Rotation::canonical) form (`w ≥ 0`).
    ///
    /// `|p| = tan(θ/4) ≤ 1` for the rotation angle `θ ∈ [0, π]`. At exactly π (`w = 0`) both
    /// parameter sets have norm 1; rot returns the one of the canonical quaternion (first
    /// non-zero of `x, y, z` positive), so `q` and `−q` give the same `p` also there (scipy
    /// follows the stored sign of `w` instead and may return `−p`). No cancellation anywhere
    /// (`1 + w ≥ 1`): within 2.6e-16 of scipy's `as_mrp` (`|Δp|`, f64,
    /// `tests/scipy_frames.rs`).
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let r = Rotation::from_xyzw(0.0, -1.0, 0.0, 0.0).unwrap(); // exactly π about −y
    /// assert_eq!(r.to_mrp(), Vec3::Y);                             // the tie: canonical sign
    /// assert_eq!((-r).to_mrp(), Vec3::Y);
    /// let s = Rotation::from_rotation_x(0.5);
    /// assert!((s.to_mrp() - Vec3::new((0.5f32 / 4.0).tan(), 0.0, 0.0)).length() < 1e-7);
    /// assert_eq!(Rotation::IDENTITY.to_mrp(), Vec3::ZERO);
    /// ```
    #[must_use]
    pub fn to_mrp(self) -> Vec3 {
        let q = self.canonical().to_quat();
        q.xyz() / (1.0 + q.w)
    }

    /// The shadow parameter set `−p/|p|²` of [`to_mrp`](Rotation::to_mrp) (norm at least 1), or
    /// `None` for the identity (and for rotations within about `1e-308` rad of it in `f64`,
    /// `1e-38` in `f32`, whose shadow overflows).
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let r = Rotation::from_rotation_z(0.5);
    /// let s = r.to_mrp_shadow().unwrap();
    /// assert!(s.length() > 1.0 && Rotation::from_mrp(s).unwrap().approx_eq(r, 1e-6));
    /// assert_eq!(Rotation::IDENTITY.to_mrp_shadow(), None);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_mrp_shadow(self) -> Option<Vec3> {
        shadow(self.to_mrp())
    }

    /// The other parameter set of the rotation that `p` describes: `−p/|p|²`, or `None` for
    /// `p = 0` (the identity has no shadow), non-finite `p`, or a shadow that overflows.
    #[inline]
    #[must_use]
    pub fn mrp_shadow(p: Vec3) -> Option<Vec3> {
        shadow(p)
    }
}
