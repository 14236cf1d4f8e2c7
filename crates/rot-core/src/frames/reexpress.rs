//! Rotations re-expressed between named frames ([`Axes`]): an operator as `C R Cᵀ`, an attitude
//! as `C_w R C_bᵀ`; rigid transforms (poses) likewise, their translations as positions (`C t`).
//!
//! This file is compiled once per precision (see `lib.rs`); the frame types themselves carry no
//! numbers and are shared (`axes.rs`).

use super::{EulerAngles, Mat3, Quat, Real, RigidTransform, Rotation, Vec3};
use crate::{Attitude, BasisChange, Convention, Error, Sequence};

/// Unity's Euler order: `z`, then `x`, then `y` about the fixed axes (`R = R_y R_x R_z`).
const UNITY: Convention = Convention::intrinsic(Sequence::YXZ);

/// The rotation of a proper signed permutation (one of the 24 rotations of the cube): its
/// quaternion components are `0`, `±1`, `±1/2` or `±√½`, each correctly rounded.
#[inline]
fn rotation_of(c: BasisChange) -> Rotation {
    let r = c.rows();
    let f = |i: usize, j: usize| Real::from(r[i][j]);
    let m = Mat3::from_cols(
        Vec3::new(f(0, 0), f(1, 0), f(2, 0)),
        Vec3::new(f(0, 1), f(1, 1), f(2, 1)),
        Vec3::new(f(0, 2), f(1, 2), f(2, 2)),
    );
    Rotation::from_matrix_unchecked(m)
}

impl Rotation {
    /// This rotation as an operator in another frame: `C R Cᵀ`, where `change` takes
    /// coordinates of the frame `R` acts in to the new frame (`Axes::to`).
    ///
    /// `C R Cᵀ` is a proper rotation also when `C` changes handedness: the quaternion's vector
    /// part is a pseudovector and transforms by `det(C)·C`, its scalar part stays. Exact: the
    /// result's components are the input's, permuted and sign-flipped (no arithmetic), so it is
    /// the same rotation, as re-expressing its matrix by [`BasisChange::matrix`]: their matrices differ by at
    /// most 1.5 ulp, the rounding of `to_matrix` (`tests/frames.rs`, every pair of named frames). Rotation vectors and angular velocities
    /// transform the same way ([`BasisChange::pseudovector`]).
    ///
    /// A glTF node's rotation (its local axes in its parent's, both glTF) imported into Unreal
    /// (a model's front, glTF `+z`, becomes Unreal's forward `+x`):
    /// ```
    /// use rot_core::{glam::Vec3, Axes, Rotation};
    /// let node = Rotation::from_rotation_y(0.5);                 // glTF: a turn about up (+y)
    /// let unreal = node.reexpress_operator(Axes::GLTF.to(Axes::UNREAL));
    /// // In Unreal, left-handed with z up, the same turn is about z (with the opposite sign, as
    /// // the handedness changes).
    /// assert!(unreal.approx_eq(Rotation::from_rotation_z(-0.5), 1e-6));
    /// ```
    #[inline]
    #[must_use]
    pub fn reexpress_operator(self, change: BasisChange) -> Rotation {
        let [x, y, z, w] = self.to_xyzw();
        let [x, y, z] = change.pseudovector([x, y, z]);
        Rotation::from_quat_unchecked(Quat::from_xyzw(x, y, z, w))
    }

    /// This attitude (body axes to world axes) re-expressed with new world and body axes:
    /// `R′ = C_w R C_bᵀ` ([`Attitude`] holds `C_w` and `C_b`).
    ///
    /// Computed as `(C_w R C_wᵀ)·D` with `D = C_w C_bᵀ`: the first factor exactly, as
    /// [`Rotation::reexpress_operator`], then one quaternion product with the constant `D` (a
    /// multiple of 90°). When `D` is the identity or a half-turn about a frame axis (its
    /// quaternion components are 0 and ±1) the result is exact; otherwise the product costs at
    /// most 1.3e-7 rad in `f32` and 6.2e-16 rad in `f64` (measured against the matrix form
    /// `C_w M C_bᵀ` for every pair of world pairs and body pairs of named frames,
    /// `tests/frames.rs`). Euler angles of the result: ask them in the target's own convention
    /// (`to_euler`); body angular velocities transform by [`Attitude::body_rate`].
    ///
    /// A PX4 attitude (FRD body in NED world) to ROS (FLU body in ENU world), as mavros does:
    /// ```
    /// use rot_core::{glam::Vec3, Attitude, Axes, Rotation};
    /// let px4_to_ros = Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU).unwrap();
    /// // PX4: yaw 90° (nose east), a turn about down.
    /// let px4 = Rotation::from_yaw_pitch_roll(core::f32::consts::FRAC_PI_2, 0.0, 0.0).unwrap();
    /// let ros = px4.reexpress(px4_to_ros);
    /// assert!((ros * Vec3::X - Vec3::X).length() < 1e-6);        // ROS: forward is east (+x)
    /// // ROS: facing east is yaw 0 (ENU yaw counts from east, counter-clockwise).
    /// assert!(ros.approx_eq(Rotation::IDENTITY, 1e-6));
    /// ```
    /// A ROS attitude (FLU body in ENU world) to Unity (a Unity object's axes in Unity's
    /// world, Unity `+z` north):
    /// ```
    /// use rot_core::{glam::Vec3, Attitude, Axes, Rotation};
    /// let ros_to_unity = Attitude::new(Axes::ENU, Axes::FLU, Axes::UNITY, Axes::UNITY).unwrap();
    /// let ros = Rotation::from_rotation_z(core::f32::consts::FRAC_PI_2); // facing north
    /// let unity = ros.reexpress(ros_to_unity);
    /// assert!(unity.approx_eq(Rotation::IDENTITY, 1e-6));           // Unity: facing +z, north
    /// ```
    #[inline]
    #[must_use]
    pub fn reexpress(self, attitude: Attitude) -> Rotation {
        let inner = self.reexpress_operator(attitude.world());
        let d = attitude.offset();
        if d == BasisChange::IDENTITY {
            inner
        } else {
            inner * rotation_of(d)
        }
    }

    /// Unity's `Quaternion.Euler(x, y, z)`: degrees `[x, y, z]`, turned about `z`, then `x`,
    /// then `y` of Unity's fixed axes (`R = R_y(y)·R_x(x)·R_z(z)`, rot's intrinsic `YXZ` with
    /// the angles reordered). The rotation is one of Unity's axes ([`Axes::UNITY`](crate::Axes::UNITY)):
    /// re-express a rotation into them first ([`Rotation::reexpress`]).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an angle is NaN or infinite.
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let r = Rotation::from_unity_euler_degrees([10.0, 20.0, 30.0]).unwrap();
    /// let q = Rotation::from_rotation_y(20f32.to_radians())
    ///     * Rotation::from_rotation_x(10f32.to_radians())
    ///     * Rotation::from_rotation_z(30f32.to_radians());
    /// assert!(r.approx_eq(q, 1e-6));
    /// ```
    pub fn from_unity_euler_degrees(xyz: [Real; 3]) -> Result<Rotation, Error> {
        let [x, y, z] = xyz;
        Rotation::from_euler_degrees(UNITY, [y, x, z])
    }

    /// The Unity Euler angles `[x, y, z]` in degrees of this rotation (in Unity's axes), as
    /// [`Rotation::from_unity_euler_degrees`] takes them, in rot's canonical ranges: `x` in
    /// `[−90, 90]`, `y` and `z` in `[−180, 180]` (Unity's `eulerAngles` gives the same angles
    /// modulo 360). At gimbal lock (`x = ±90`) `z` is 0.
    #[must_use]
    pub fn to_unity_euler_degrees(self) -> EulerAngles {
        let e = self.to_euler_degrees(UNITY);
        let [y, x, z] = e.angles;
        EulerAngles {
            angles: [x, y, z],
            gimbal_lock: e.gimbal_lock,
        }
    }

    /// Unreal Engine's `FRotator(pitch, yaw, roll)` in degrees, as `FRotator::Quaternion`
    /// converts it: `q = q_z(yaw)·q_y(−pitch)·q_x(−roll)` in Unreal's axes
    /// ([`Axes::UNREAL`](crate::Axes::UNREAL); positive pitch raises the nose, positive roll
    /// lowers the right wing).
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an angle is NaN or infinite.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let nose_up = Rotation::from_unreal_rotator_degrees([30.0, 0.0, 0.0]).unwrap();
    /// assert!((nose_up * Vec3::X).z > 0.49); // forward (+x) tilts up (+z)
    /// ```
    pub fn from_unreal_rotator_degrees(pitch_yaw_roll: [Real; 3]) -> Result<Rotation, Error> {
        let [p, y, r] = pitch_yaw_roll;
        Rotation::from_euler_degrees(Convention::YAW_PITCH_ROLL, [y, -p, -r])
    }

    /// The `FRotator` angles `[pitch, yaw, roll]` in degrees of this rotation (in Unreal's
    /// axes): pitch in `[−90, 90]`, yaw and roll in `[−180, 180]`; at gimbal lock
    /// (`pitch = ±90`) roll is 0.
    #[must_use]
    pub fn to_unreal_rotator_degrees(self) -> EulerAngles {
        let e = self.to_euler_degrees(Convention::YAW_PITCH_ROLL);
        let [y, p, r] = e.angles;
        // −0.0 + 0.0 = +0.0: a zero roll at gimbal lock stays +0.
        EulerAngles {
            angles: [-p + 0.0, y, -r + 0.0],
            gimbal_lock: e.gimbal_lock,
        }
    }
}

impl RigidTransform {
    /// This transform as an operator in another frame: `C T Cᵀ`, the same motion with
    /// coordinates taken in the target frame of `change` (`Axes::to`): rotation `C R Cᵀ` as
    /// [`Rotation::reexpress_operator`], translation `C t` (a displacement is a vector).
    ///
    /// Exact (components permuted and sign-flipped, no arithmetic), so
    /// `(C T Cᵀ)(C p) = C (T p)` to the rounding of the two applications.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Axes, RigidTransform, Rotation};
    /// // A step 1 east with a left turn, in ENU; the same motion in NED (x north, y east, z down).
    /// let enu = RigidTransform::from_components(Vec3::X, Rotation::from_rotation_z(0.5))?;
    /// let ned = enu.reexpress_operator(Axes::ENU.to(Axes::NED));
    /// assert_eq!(ned.translation(), Vec3::Y);                              // east is NED +y
    /// assert!(ned.rotation().approx_eq(Rotation::from_rotation_z(-0.5), 1e-7)); // about down
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn reexpress_operator(self, change: BasisChange) -> RigidTransform {
        let [x, y, z] = change.vector(self.translation().to_array());
        RigidTransform::from_components_unchecked(
            Vec3::new(x, y, z),
            self.rotation().reexpress_operator(change),
        )
    }

    /// This pose (body coordinates to world coordinates, `p_w = R p_b + t`) re-expressed with
    /// new world and body axes: `p_w′ = C_w p_w` and `p_b′ = C_b p_b` give
    /// `R′ = C_w R C_bᵀ` (as [`Rotation::reexpress`], with its bound) and `t′ = C_w t` (exact:
    /// the body's origin is a position in the world).
    ///
    /// A ROS pose (FLU body in ENU world) to Unity (a Unity object in Unity's world):
    /// ```
    /// use rot_core::{glam::Vec3, Attitude, Axes, RigidTransform, Rotation};
    /// let ros_to_unity = Attitude::new(Axes::ENU, Axes::FLU, Axes::UNITY, Axes::UNITY)?;
    /// // 3 m north and 1 m up, facing north.
    /// let ros = RigidTransform::from_components(
    ///     Vec3::new(0.0, 3.0, 1.0),
    ///     Rotation::from_rotation_z(core::f32::consts::FRAC_PI_2),
    /// )?;
    /// let unity = ros.reexpress(ros_to_unity);
    /// assert_eq!(unity.translation(), Vec3::new(0.0, 1.0, 3.0));  // Unity: y up, z north
    /// assert!(unity.rotation().approx_eq(Rotation::IDENTITY, 1e-6)); // facing +z
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    #[must_use]
    pub fn reexpress(self, attitude: Attitude) -> RigidTransform {
        let [x, y, z] = attitude.world().vector(self.translation().to_array());
        RigidTransform::from_components_unchecked(
            Vec3::new(x, y, z),
            self.rotation().reexpress(attitude),
        )
    }
}
