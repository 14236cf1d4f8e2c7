//! Interpolation of rigid transforms: screw linear interpolation (ScLERP) and the decoupled
//! slerp-and-lerp.

use super::{lerp, Real, RigidTransform};

impl RigidTransform {
    /// Screw linear interpolation (ScLERP): the transform at `t` of the way from `self` to
    /// `end` along the constant twist between them, `self * exp(t · log(self⁻¹ * end))`.
    ///
    /// The motion is a screw: a rotation about one fixed axis in space at constant angular
    /// speed, with a constant speed along that axis, so every point of the body moves on a
    /// helix (a circle arc, for a motion without translation along the axis): the screw
    /// linear interpolation of dual quaternions (`a (a* b)^t`, as Kavan et al. 2008 use it),
    /// computed here through the exponential coordinates ([`RigidTransform::to_exp_coords`]). The relative rotation is taken the
    /// short way (at most a half turn).
    ///
    /// * `t = 0` gives `self` and `t = 1` gives `end`, bit for bit.
    /// * `t` outside `[0, 1]` extrapolates along the same screw; a non-finite `t` gives
    ///   `self`. A `t` so large that the translation overflows gives non-finite components.
    ///
    /// Compared with [`RigidTransform::interpolate_decoupled`] (slerp the rotation, lerp the
    /// translation): the rotations are the same, the positions differ. A door swinging a
    /// quarter turn on its hinge: ScLERP keeps the door's corner on the circle about the
    /// hinge, the decoupled path cuts across it.
    /// ```
    /// use rot_core::{glam::Vec3, RigidTransform, Rotation};
    /// let hinge = Vec3::new(0.0, 1.0, 0.0);
    /// let r = Rotation::from_rotation_z(core::f32::consts::FRAC_PI_2);
    /// let closed = RigidTransform::IDENTITY;
    /// let open = RigidTransform::from_components(hinge - r * hinge, r)?; // about the hinge
    /// let corner = Vec3::ZERO; // 1 from the hinge
    /// let screw = closed.sclerp(open, 0.5).transform_point(corner);
    /// let decoupled = closed.interpolate_decoupled(open, 0.5).transform_point(corner);
    /// assert!(((screw - hinge).length() - 1.0).abs() < 1e-6);        // on the circle
    /// assert!(((decoupled - hinge).length() - 0.7071).abs() < 1e-4); // inside it
    /// assert!(closed
    ///     .sclerp(open, 0.5)
    ///     .rotation()
    ///     .approx_eq(closed.interpolate_decoupled(open, 0.5).rotation(), 1e-6));
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[must_use]
    pub fn sclerp(self, end: RigidTransform, t: Real) -> RigidTransform {
        if !t.is_finite() || t == 0.0 {
            return self;
        }
        if t == 1.0 {
            return end;
        }
        let (phi, rho) = (self.inverse() * end).log_parts();
        self * RigidTransform::exp_unchecked(phi * t, rho * t)
    }

    /// The decoupled interpolation: the rotation by [`Rotation::slerp`](super::Rotation::slerp)
    /// (the short way, constant angular speed), the translation by [`lerp`] (a straight line at
    /// constant speed), each on its own.
    ///
    /// The origin of the body moves on the straight line between the two positions, whereas
    /// [`RigidTransform::sclerp`] moves every point on a helix about the screw axis; the
    /// rotations are the same. `t = 0` gives `self` and `t = 1` `end` (with the rotation's
    /// sign as slerp returns it), `t` outside `[0, 1]` extrapolates, a non-finite `t` gives
    /// `self`.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RigidTransform, Rotation};
    /// let a = RigidTransform::from_translation(Vec3::ZERO)?;
    /// let b = RigidTransform::from_components(Vec3::new(2.0, 0.0, 0.0), Rotation::from_rotation_x(1.0))?;
    /// let mid = a.interpolate_decoupled(b, 0.5);
    /// assert_eq!(mid.translation(), Vec3::new(1.0, 0.0, 0.0));
    /// assert!(mid.rotation().approx_eq(Rotation::from_rotation_x(0.5), 1e-6));
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[must_use]
    pub fn interpolate_decoupled(self, end: RigidTransform, t: Real) -> RigidTransform {
        if !t.is_finite() {
            return self;
        }
        RigidTransform::from_components_unchecked(
            lerp(self.translation(), end.translation(), t),
            self.rotation().slerp(end.rotation(), t),
        )
    }
}
