//! The swing-twist decomposition of a rotation about an axis, in both orders.
//!
//! A rotation `q = (v, w)` and a unit axis `n` give the twist `t = (p n, w)/r`, the part of `q`
//! about `n` (`p = v·n`, `r = √(w² + p²)`), and the swing, the rest, whose axis is
//! perpendicular to `n`. With `v⊥ = v − p n`, the swing of `q = swing·twist` is
//! `(w v⊥ + p n × v⊥, r²)/r` and that of `q = twist·swing` is `(w v⊥ − p n × v⊥, r²)/r`: the
//! twist is the same, the swings are each other's conjugates by the twist. These closed forms
//! (the products `q t*` and `t* q` expanded) give the swing's scalar part `r` and an axial part
//! that is only the rounding of `v⊥`, so the swing axis stays perpendicular to `n` to working
//! precision (then renormalised: a stored quaternion may be up to 2ε off unit). This is the decomposition of Dobrowolski (2015), "Swing-twist
//! decomposition in Clifford algebra", arXiv:1506.05481, written out in components.
//!
//! This file is compiled once per precision (see `lib.rs`).

use super::kernels::norm::normalize3_robust;
use super::{consts, Quat, Real, Rotation, Vec3, Vec4};
use crate::math;
use crate::Error;

/// The two factors of a swing-twist decomposition ([`Rotation::swing_twist`],
/// [`Rotation::twist_swing`]).
///
/// `twist` is a rotation about the axis, by `twist_angle` (radians, right-handed about the unit
/// axis, in `[−π, π]`); `swing` is a rotation about an axis perpendicular to it, with its
/// quaternion's scalar part `≥ 0` (a swing of at most `π`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwingTwist {
    /// The rotation about an axis perpendicular to the decomposition axis.
    pub swing: Rotation,
    /// The rotation about the decomposition axis.
    pub twist: Rotation,
    /// The twist's angle about the (normalised) axis, in `[−π, π]`.
    pub twist_angle: Real,
    /// True if the rotation turns the axis by a half-turn to within
    /// [`SwingTwist::DEGENERATE_THRESHOLD`]: the twist is then undefined, reported as the
    /// identity (`twist_angle = 0`), and the swing is the whole rotation.
    pub degenerate: bool,
}

impl SwingTwist {
    /// How small `r = √(w² + (v·n)²)`, the norm of the twist part, must be for the
    /// decomposition to be reported degenerate: `4ε` (as
    /// [`EulerAngles::GIMBAL_LOCK_THRESHOLD`](super::EulerAngles::GIMBAL_LOCK_THRESHOLD)).
    ///
    /// `r` is the cosine of half the angle by which the rotation turns the axis away from itself
    /// (`r = 0`: by exactly π). Below `4ε` the twist's direction in the `(w, p)` plane is rounding
    /// noise; setting the twist to the identity then leaves a swing whose axial component is at
    /// most `r`, so the swing's axis is perpendicular to the axis to within `4ε` rad. Above it
    /// the twist is computed, with an angle error of about `ε/r` (its conditioning: any method
    /// moves the twist that much when the input moves by `ε`).
    pub const DEGENERATE_THRESHOLD: Real = public_value!(GIMBAL_LOCK_THRESHOLD);
}

impl Rotation {
    /// The swing-twist decomposition about `axis` with `self = swing * twist` (twist applied
    /// first): the twist about `axis` and the swing about an axis perpendicular to it.
    ///
    /// `axis` need not be unit (it is normalised robustly). The decomposition of `q` and `−q`
    /// is the same. Degenerate case (the rotation turns `axis` by π, where the twist is
    /// undefined): see [`SwingTwist::degenerate`]. Accuracy (measured, `tests/swing_twist.rs`,
    /// random rotations and axes, tiny twists and swings down to 1e-30 rad, within 1e-12..1e-3
    /// of the degenerate case): `swing * twist` rebuilds `self` to 2.9e-7 rad in `f32` and
    /// 7.1e-16 rad in `f64`; the swing's axial component (its quaternion's part along the axis)
    /// is at most 4.3e-7 (`f32`) and 2.8e-16 (`f64`); a tiny twist's angle keeps its relative
    /// accuracy (to 1 ulp).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::ZeroNorm`] for an axis that is not finite or zero.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let twist = Rotation::from_rotation_z(0.7);
    /// let swing = Rotation::from_rotation_x(0.3);
    /// let st = (swing * twist).swing_twist(Vec3::Z).unwrap();
    /// assert!((st.twist_angle - 0.7).abs() < 1e-6);
    /// assert!(st.twist.approx_eq(twist, 1e-6) && st.swing.approx_eq(swing, 1e-6));
    /// assert!((st.swing * st.twist).approx_eq(swing * twist, 1e-6));
    /// ```
    #[inline]
    pub fn swing_twist(self, axis: Vec3) -> Result<SwingTwist, Error> {
        self.decompose(axis, true)
    }

    /// The swing-twist decomposition about `axis` with `self = twist * swing` (swing applied
    /// first). The twist is the one of [`Rotation::swing_twist`]; the swing is that one's
    /// conjugate by the twist. Contract, errors and accuracy as there.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let r = Rotation::from_rotation_z(0.7) * Rotation::from_rotation_x(0.3);
    /// let ts = r.twist_swing(Vec3::Z).unwrap();
    /// assert!(ts.swing.approx_eq(Rotation::from_rotation_x(0.3), 1e-6));
    /// assert_eq!(ts.twist, r.swing_twist(Vec3::Z).unwrap().twist);
    /// ```
    #[inline]
    pub fn twist_swing(self, axis: Vec3) -> Result<SwingTwist, Error> {
        self.decompose(axis, false)
    }

    fn decompose(self, axis: Vec3, swing_first: bool) -> Result<SwingTwist, Error> {
        let (n, _) = normalize3_robust(axis)?;
        let [x, y, z, w] = self.to_xyzw();
        let v = Vec3::new(x, y, z);
        let p = v.dot(n);
        // The twist part (p, w), taken with w ≥ 0 (q and −q decompose alike).
        let (p, w, v) = if w < 0.0 { (-p, -w, -v) } else { (p, w, v) };
        let r = math::sqrt(w * w + p * p);
        if r.is_nan() || r <= SwingTwist::DEGENERATE_THRESHOLD {
            return Ok(SwingTwist {
                swing: Rotation::from_quat_unchecked(Quat::from_xyzw(v.x, v.y, v.z, w)),
                twist: Rotation::IDENTITY,
                twist_angle: 0.0,
                degenerate: true,
            });
        }
        let twist = Rotation::from_quat_unchecked(Quat::from_xyzw(
            n.x * (p / r),
            n.y * (p / r),
            n.z * (p / r),
            w / r,
        ));
        let perp = v - n * p;
        let turn = n.cross(perp) * p;
        let s = if swing_first {
            perp * w + turn
        } else {
            perp * w - turn
        } / r;
        // |swing| = |q| in exact arithmetic: renormalised (|s| ≥ r > 4ε), so that a stored
        // quaternion's own drift from unit (up to 2ε) does not add to the rounding here.
        let s = Vec4::new(s.x, s.y, s.z, r);
        let swing = Rotation::from_quat_unchecked(Quat::from_vec4(s / s.length()));
        // 2·atan2(p, w) with w ≥ 0 is in [−π, π]; at w = 0 it is ±π.
        let twist_angle = (2.0 * math::atan2(p, w)).clamp(-consts::PI, consts::PI);
        Ok(SwingTwist {
            swing,
            twist,
            twist_angle,
            degenerate: false,
        })
    }
}
