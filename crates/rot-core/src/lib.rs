//! # rot-core
//!
//! 3D rotations and orientation: every representation of the lecture "Rotations and
//! Orientation", exact conversions between them in `f32` and `f64`, `no_std`, no allocator,
//! no panics on any input to a checked API.
//!
//! The `f32` types are at the crate root; the same API over `f64` (glam's `DQuat`, `DMat3`, ...)
//! is in [`f64`](mod@f64). Both are compiled from one source.
//!
//! ## Conventions
//!
//! Right-handed, active rotations (`v' = R v`), Hamilton quaternions stored `[x, y, z, w]`;
//! `b * a` applies `a` first. Euler text follows scipy: `"ZYX"` intrinsic, `"zyx"` extrinsic,
//! angles in the order the axes are named. Matrices written out as 9 numbers are row-major
//! ([`Rotation::from_rows`]); glam's matrices store columns. Radians everywhere, degrees only
//! where a name says so.
//!
//! ## One orientation, every representation
//!
//! Quaternions ([`Rotation`] is a unit quaternion):
//! ```
//! use rot_core::{glam::{Quat, Vec3}, Rotation};
//! let r = Rotation::from_quat(Quat::from_xyzw(0.0, 0.0, 1.0, 1.0)).unwrap(); // normalised
//! assert!((r * Vec3::X - Vec3::Y).length() < 1e-6);                         // 90° about z
//! assert!((r.inverse() * r).approx_eq(Rotation::IDENTITY, 1e-7));
//! ```
//! Matrices, 3x3 and 4x4, and the lecture's `Rx`, `Ry`, `Rz`:
//! ```
//! use rot_core::{glam::Vec3, ry, Rotation};
//! let m = ry(core::f32::consts::FRAC_PI_2);
//! assert!((m * Vec3::Z - Vec3::X).length() < 1e-6); // right-hand rule: +z turns to +x
//! let r = Rotation::from_matrix(m).unwrap();
//! let rows = r.to_rows();                              // row-major
//! assert!((rows[0][2] - 1.0).abs() < 1e-6);
//! let gl = r.to_mat4();                                // homogeneous, for OpenGL
//! assert_eq!(gl.w_axis.w, 1.0);
//! ```
//! Euler angles in any of the 24 conventions, with the gimbal-lock flag:
//! ```
//! use rot_core::{Convention, Rotation};
//! let zyx = Convention::YAW_PITCH_ROLL;
//! let r = Rotation::from_euler(zyx, [0.3, 1.5707964, 0.2]).unwrap(); // pitch 90°
//! let e = r.to_euler(zyx);
//! assert!(e.gimbal_lock && e.angles[2] == 0.0);
//! assert!(Rotation::from_euler(zyx, e.angles).unwrap().approx_eq(r, 1e-6));
//! let (xyz, angles) = zyx.equivalent([0.1, 0.2, 0.3]); // intrinsic ZYX = extrinsic xyz reversed
//! assert!(Rotation::from_euler(xyz, angles).unwrap()
//!     .approx_eq(Rotation::from_euler(zyx, [0.1, 0.2, 0.3]).unwrap(), 1e-6));
//! ```
//! Axis-angle and rotation vectors:
//! ```
//! use rot_core::{glam::Vec3, Rotation};
//! let r = Rotation::from_axis_angle(Vec3::new(0.0, 0.0, 2.0), 0.5).unwrap();
//! let (axis, angle) = r.to_axis_angle();
//! assert!((axis - Vec3::Z).length() < 1e-6 && (angle - 0.5).abs() < 1e-6);
//! assert!((r.to_rotvec() - Vec3::new(0.0, 0.0, 0.5)).length() < 1e-6);
//! ```
//! The basis matrix of the lecture (rows `a, b, c` take `a, b, c` onto `x, y, z`):
//! ```
//! use rot_core::{glam::Vec3, Rotation};
//! let (a, b, c) = (Vec3::Y, Vec3::Z, Vec3::X); // right-handed: a × b = c
//! let r = Rotation::from_basis(a, b, c).unwrap();
//! assert!((r * a - Vec3::X).length() < 1e-6);
//! ```
//! Spherical coordinates (ISO 80000-2) and 2D rotations:
//! ```
//! use rot_core::{glam::{Vec2, Vec3}, Rotation2, Spherical, SphericalSingularity};
//! let (s, flag) = Spherical::from_cartesian(Vec3::new(0.0, 0.0, 2.0)).unwrap();
//! assert_eq!((s.r, s.theta, s.phi, flag), (2.0, 0.0, 0.0, SphericalSingularity::Pole));
//! let v = Rotation2::from_angle(core::f32::consts::FRAC_PI_2) * Vec2::X;
//! assert!((v - Vec2::Y).length() < 1e-6);
//! ```
//!
//! ## Interpolation
//!
//! ```
//! use rot_core::{Rotation, Spline};
//! let a = Rotation::from_rotation_z(0.0);
//! let b = Rotation::from_rotation_z(2.0);
//! let mid = a.slerp(b, 0.5);                       // the short way, constant speed
//! assert!(mid.approx_eq(Rotation::from_rotation_z(1.0), 1e-6));
//! let keys = [a, mid, b, Rotation::from_rotation_x(1.0)];
//! let times = [0.0, 1.0, 2.0, 4.0];
//! let spline = Spline::new(&times, &keys).unwrap(); // borrowed slices, no heap
//! assert!(spline.squad(1.0).approx_eq(mid, 1e-6));  // passes through every key, C1 between
//! ```
//! **nlerp** for small per-frame steps (cheapest), **slerp** for a constant-speed transition
//! between two orientations (`slerp_fast` without the extrapolation branch, for batches and
//! firmware), **`Spline::slerp`** to resample keyframes as scipy's `Slerp` does, **`Spline::squad`**
//! for smooth animation through several keys, **`Rotation::mean`** to average noisy measurements.
//! What each costs: see [Choosing an interpolation](Spline#choosing-an-interpolation-and-what-it-costs).
//!
//! **[`RotationSpline`]** is scipy's C2 spline (continuous angular rate and acceleration, in the
//! body frame), its equations solved by Newton's method to a stated residual, over storage the
//! caller provides; **[`GltfSampler`]** evaluates a glTF 2.0 rotation channel (`STEP`, `LINEAR`,
//! `CUBICSPLINE`) from the buffer's data as the specification defines it.
//! ## Poses: rigid transforms
//!
//! [`RigidTransform`] is a rotation then a translation (`p ↦ R p + t`): 4x4 homogeneous
//! matrices, ROS poses `[x, y, z, qx, qy, qz, qw]`, glTF TRS, dual quaternions ([`DualQuat`]),
//! exponential coordinates (SE(3) exp and log), ScLERP and the mean, as scipy's
//! `RigidTransform` has them.
//! ```
//! use rot_core::{glam::Vec3, Axes, Attitude, RigidTransform};
//! let base_to_arm = RigidTransform::from_pose_xyzw([0.5, 0.0, 0.2, 0.0, 0.0, 0.0, 1.0])?;
//! let arm_to_tool = RigidTransform::from_exp_coords([0.0, 0.0, 1.0, 0.1, 0.0, 0.0])?;
//! let base_to_tool = base_to_arm * arm_to_tool;            // arm_to_tool applied first
//! let tip = base_to_tool.transform_point(Vec3::new(0.0, 0.0, 0.05));
//! assert!((base_to_tool.inverse_transform_point(tip) - Vec3::new(0.0, 0.0, 0.05)).length() < 1e-6);
//! let halfway = base_to_arm.sclerp(base_to_tool, 0.5);      // along the screw between them
//! let m = RigidTransform::from_mat4(halfway.to_mat4())?;    // 4x4 homogeneous, checked
//! assert!(m.approx_eq(halfway, 1e-6, 1e-6));
//! let ned = base_to_tool.reexpress(Attitude::new(Axes::ENU, Axes::FLU, Axes::NED, Axes::FRD)?);
//! assert_eq!(ned.translation().z, -base_to_tool.translation().z); // up is −down
//! # Ok::<(), rot_core::Error>(())
//! ```
//!
//! ## Orientation over time
//!
//! The frame of an angular velocity is always an argument ([`RateFrame`]: `Body` or `World`,
//! `ω_body = R⁻¹ ω_world`):
//! ```
//! use rot_core::{glam::Vec3, RateFrame, Rotation};
//! let a = Rotation::from_rotation_y(1.0);
//! let w = Vec3::new(0.0, 0.0, 2.0);
//! let b = a.integrate(w, 0.5, RateFrame::Body)?;          // the exact step, q·exp(ω dt/2)
//! let back = Rotation::angular_velocity(a, b, 0.5, RateFrame::Body)?;
//! assert!((back - w).length() < 1e-6);
//! # Ok::<(), rot_core::Error>(())
//! ```
//! [`Rotation::derivative`] and [`Rotation::angular_velocity_from_derivative`] convert between
//! `ω` and `q̇`; [`angular_velocities`] differentiates a sampled sequence; [`RateIntegrator`]
//! and [`DeltaAngleIntegrator`] integrate gyroscope samples one at a time, [`integrate_rates`]
//! and [`integrate_delta_angles`] over slices (methods, orders and measured drift:
//! [`RateMethod`], [`DeltaAngleMethod`]); [`unwrap_euler`] and [`wrap_euler`] make Euler-angle
//! series continuous and back.
//!
//! ## Orientation from measurements
//!
//! [`Rotation::align_vectors`] solves Wahba's problem with scipy's contract and argument order
//! (`a` the targets, `b` the sources: `R * b[i] ≈ a[i]`; weights, one infinite weight for a
//! pair aligned exactly, the root-sum-square distance and the sensitivity matrix);
//! [`Rotation::from_gravity_and_field`] is the attitude (body → world, in any right-handed
//! world [`Axes`]) from one accelerometer reading (specific force: `+g` up at rest) and one
//! magnetometer reading, as `align_vectors` with an infinite weight on gravity:
//! ```
//! use rot_core::{glam::Vec3, Axes, Rotation};
//! let truth = Rotation::from_rotation_z(0.4) * Rotation::from_rotation_y(0.1);
//! let b = [Vec3::X, Vec3::Y, Vec3::Z];
//! let a = b.map(|v| truth * v);
//! let fit = Rotation::align_vectors(&a, &b, Some(&[1.0, 2.0, 0.5]))?;
//! assert!(fit.rotation.angle_to(truth) < 1e-6 && fit.rssd < 1e-6);
//! // In NED: gravity's reaction points up (−z), the field north and down.
//! let accel = truth.inverse() * Vec3::new(0.0, 0.0, -9.81);
//! let mag = truth.inverse() * Vec3::new(0.2, 0.0, 0.4);
//! let attitude = Rotation::from_gravity_and_field(accel, mag, Axes::NED, 0.0)?;
//! assert!(attitude.angle_to(truth) < 1e-5);
//! # Ok::<(), rot_core::Error>(())
//! ```
//! Near degeneracy (all pairs close to one line) the attainable error grows like
//! `ε·σ₁/(σ₂+σ₃)` of the attitude profile matrix `B = Σ wᵢ aᵢ bᵢᵀ`; exactly degenerate input is
//! [`Error::Degenerate`].
//!
//! [`Madgwick`] and [`Mahony`] fuse a gyroscope with an accelerometer (and a magnetometer), one
//! update per sample on a plain `Copy` state, as the `ahrs` package (0.4.0) defines them: their
//! own first-order step by default, the exact step with [`FilterStep::Exact`]:
//! ```
//! use rot_core::{glam::Vec3, Madgwick, Mahony};
//! let mut madgwick = Madgwick::new(0.033)?;
//! let mut mahony = Mahony::new(1.0, 0.3)?;
//! let (gyr, acc) = (Vec3::new(0.0, 0.0, 0.1), Vec3::new(0.0, 0.0, 9.81)); // rad/s; at rest, z up
//! for _ in 0..100 {
//!     madgwick.update(gyr, acc, 0.01)?; // 100 Hz
//!     mahony.update(gyr, acc, 0.01)?;
//! }
//! assert!(madgwick.attitude().angle_to(mahony.attitude()) < 1e-3); // both turned 0.1 rad about z
//! assert!(madgwick.update(Vec3::new(f32::NAN, 0.0, 0.0), acc, 0.01).is_err()); // state kept
//! # Ok::<(), rot_core::Error>(())
//! ```
//! Their conventions (world axes, the earth field, gains, guards) and their measured error
//! against a synthetic IMU's true attitude are in [`Madgwick`]'s and [`Mahony`]'s documentation.
//!
//! ## Accuracy (measured worst cases, asserted by the tests named)
//!
//! Error is the angle of `R_expected⁻¹ · R_got`, over random inputs and adversarial ones
//! (within 1e-9..1e-3 rad of gimbal lock in every convention, near 0° and 180°, tiny angles,
//! antipodal and non-unit quaternions, huge and subnormal components). `f32` results are
//! compared with the `f64` path on the same input, `f64` results with scipy 1.17.1.
//!
//! | conversion | f32 | f64 | test |
//! |---|---|---|---|
//! | Euler → quaternion → Euler → quaternion, all 24 conventions | 4.2e-7 | 1.0e-15 | `tests/euler.rs` |
//! | the same within 1e-9..1e-3 rad of gimbal lock | 5.9e-7 | 1.0e-15 | `tests/euler.rs` |
//! | quaternion → matrix → quaternion | 2.7e-7 | 6.8e-16 | `tests/matrix.rs` |
//! | `to_matrix` orthonormality, max \|MᵀM − I\| | 3.8e-7 | 8.9e-16 | `tests/matrix.rs` |
//! | nearest rotation of a drifted matrix | 4.1e-7 | 8.2e-16 | `tests/matrix.rs` |
//! | rotation vector / axis-angle round trips (\|v\| ≤ 2π) | 5.3e-7 | 5 ulp | `tests/axis_angle.rs` |
//! | against scipy's reference vectors (every representation) | 4.6e-7 | 1.0e-15 | `tests/scipy_reference.rs` |
//! | rigid transforms against scipy's `RigidTransform` (rotation; translation relative) | 3.5e-7; 2.5e-7 | 1.5e-15 | `tests/scipy_rigid.rs` |
//! | SE(3) `exp(log T)` near 0 and π (rotation; translation relative) | 4.0e-7; 3.6e-7 | 8.0e-16; 7.4e-16 | `tests/rigid.rs` |
//! | `align_vectors`: against scipy (σ₁/(σ₂+σ₃) ≤ 1e3; f32 against f64, in units of ε·σ₁/(σ₂+σ₃)); near degeneracy against the truth, in units of ε·σ₁/(σ₂+σ₃) | 2.6; 1.4 | 1.7e-14; 1.5 | `tests/scipy_align.rs`, `tests/align.rs` |
//! | `from_gravity_and_field` against the analytic attitude, all 24 right-handed world axes | 5.4e-7 | 1.3e-15 | `tests/align.rs` |
//! | `Madgwick`, `Mahony` (IMU and MARG) along runs of 3000 samples: f64 against `ahrs` 0.4.0; f32 against f64 | 4.0e-6 | 1.8e-14 | `tests/ahrs_reference.rs` |
//! | returned quaternions, \|\|q\| − 1\| | 1.8e-7 | 2.3e-16 | all of the above |
//!
//! rot reports gimbal lock only within `4ε` of the singularity
//! ([`EulerAngles::GIMBAL_LOCK_THRESHOLD`]), where locking costs at most that much; a hair
//! farther away the angles are computed, not forced, and rebuild the rotation to the bounds
//! above.
//!
//! Print the measured values with
//! `cargo test -p rot-core -- --nocapture --test-threads=1 2>&1 | grep -E "measured|worst"`.
//! Why the formulas keep these bounds is derived in the repository's `docs/derivations.md`.
//!
//! ## Batch kernels
//!
//! [`batch`] converts whole slices at once in SIMD lanes (SSE2, AVX2+FMA and AVX-512 detected at
//! run time, NEON, wasm `simd128`, scalar elsewhere), in the layouts users have (`&[Quat]`, `&[[f32; 4]]`,
//! flat `&[f32]`): quaternion ↔ matrix, Euler angles in all 24 conventions, products, rotating
//! vectors, slerp, nlerp, rotation vectors and axis-angle, normalisation, and rigid transforms
//! applied to points and composed (poses as `[x, y, z, qx, qy, qz, qw]`). The per-element
//! methods above are the one-lane instances of the same kernels, with the same bounds.
//! ```
//! use rot_core::{batch, Convention, Rotation};
//! let r = [Rotation::from_rotation_y(0.3), Rotation::from_rotation_z(-1.0)];
//! let mut angles = [[0.0f32; 3]; 2];
//! batch::quat_to_euler(Convention::YAW_PITCH_ROLL, &r, &mut angles)?;
//! assert!((angles[0][1] - 0.3).abs() < 1e-6 && (angles[1][0] + 1.0).abs() < 1e-6);
//! # Ok::<(), rot_core::Error>(())
//! ```
//!
//! ## Errors
//!
//! Checked constructors return [`Result`] with the one [`Error`] enum; `*_unchecked` twins
//! skip the checks (garbage in, garbage out, but never a panic or UB).
//!
//! ## Features
//!
//! `std` (default) or `libm` (maths for `no_std` targets; one of the two is required), `serde`
//! (rotations as `[x, y, z, w]`, validated on input), `mint`, `bytemuck` (`NoUninit`).
//! `alloc` (on with `std`) adds the owning `OwnedRotationSpline`; everything else needs no
//! allocator.
//!
//! ### Other glam versions, nalgebra
//!
//! rot-core's types are glam 0.34's (re-exported as [`glam`]). A program on another glam (an
//! engine may pin its own) or on nalgebra turns on the feature that names that crate's version
//! and passes its own types; each feature works in `no_std` builds, with maths from `std` or
//! `libm` as rot-core's own.
//!
//! | feature | types it converts with (over `f32`, and `f64` for [`f64`](mod@f64)) |
//! |---|---|
//! | `glam-0_29`, `glam-0_30`, `glam-0_31`, `glam-0_32`, `glam-0_33` | that glam's `Quat`, `Mat3`, `Mat4`, `Vec3`, `Mat2`, `Vec2` (`DQuat`, `DMat3`, ... in `f64`) |
//! | `nalgebra-0_35` | `UnitQuaternion`, `Quaternion`, `Rotation3`, `Matrix3`, `Vector3`; `UnitComplex`, `Rotation2`, `Matrix2`, `Vector2` |
//!
//! They follow the rules of rot-core's own glam types. `From<Rotation>` (and `From<Rotation2>`)
//! is a view: bit for bit what [`Rotation::to_quat`], [`Rotation::to_matrix`],
//! [`Rotation::to_mat4`] or [`Rotation2::to_matrix`] return. `TryFrom` is a checked
//! constructor: it validates and normalises exactly as [`Rotation::from_quat`],
//! [`Rotation::from_matrix`], [`Rotation2::from_matrix`] (or, from `UnitComplex`,
//! [`Rotation2::from_cos_sin`]) do and returns their [`Error`] (nalgebra's unit types are checked
//! too: `new_unchecked` can hold anything). `rotation * v` rotates the foreign vector as
//! [`Rotation::rotate`] does, bit for bit. A rotation sent to a foreign quaternion and back is
//! the same rotation bit for bit (`tests/interop.rs`).
//! ```
//! # #[cfg(feature = "nalgebra-0_35")] {
//! # use nalgebra_0_35 as nalgebra;
//! use rot_core::{Error, Rotation};
//! let q = nalgebra::UnitQuaternion::from_euler_angles(0.1_f32, 0.2, 0.3);
//! let r = Rotation::try_from(q)?;                         // checked, as from_quat
//! let v = r * nalgebra::Vector3::new(1.0, 0.0, 0.0);      // their vector, rotated by rot
//! assert!((v - q * nalgebra::Vector3::x()).norm() < 1e-6);
//! assert_eq!(nalgebra::UnitQuaternion::from(r), q);       // back, bit for bit
//! let zero = nalgebra::Quaternion::new(0.0_f32, 0.0, 0.0, 0.0);
//! assert_eq!(Rotation::try_from(zero), Err(Error::ZeroNorm));
//! # }
//! # Ok::<(), rot_core::Error>(())
//! ```
#![no_std]
#![deny(missing_docs)]
#![forbid(unsafe_op_in_unsafe_fn)]
// One source, two precisions: `f32.rs` and `f64.rs` compile the same files (see `shared_sources!`).
#![allow(clippy::duplicate_mod)]

#[cfg(feature = "std")]
extern crate std;

#[cfg(feature = "alloc")]
extern crate alloc;

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("rot-core needs its maths from `std` (default feature) or `libm`: enable one");

pub use glam;

pub mod batch;
mod convention;
mod error;
#[path = "estimation/vocabulary.rs"]
mod estimation_vocabulary;
#[path = "frames/axes.rs"]
mod frame_axes;
mod interop;
mod math;
mod simd;
mod singularity;
#[path = "time/vocabulary.rs"]
mod time_vocabulary;

pub use convention::{Axis, Convention, EulerFrame, Sequence};
pub use error::Error;
pub use estimation_vocabulary::{AttitudeFilter, FilterStep};
pub use frame_axes::{Attitude, Axes, BasisChange, Direction, SignedAxis};
pub use singularity::SphericalSingularity;
pub use time_vocabulary::{DeltaAngleMethod, RateFrame, RateMethod};

/// The sources shared by both precisions. Each precision module (`f32.rs`, `f64.rs`) defines
/// `Real`, the glam types and `params`, then compiles these same files against them: one
/// source, two precisions, no copies.
macro_rules! shared_sources {
    () => {
        #[path = "kernels/mod.rs"]
        pub(crate) mod kernels;

        #[path = "repr/rotation.rs"]
        mod rotation;
        pub use rotation::*;

        #[path = "repr/matrix.rs"]
        mod matrix;
        pub use matrix::*;

        #[path = "repr/euler.rs"]
        mod euler;
        pub use euler::*;

        #[path = "repr/axis_angle.rs"]
        mod axis_angle;
        pub use axis_angle::*;

        #[path = "repr/spherical.rs"]
        mod spherical;
        pub use spherical::*;

        #[path = "repr/rot2.rs"]
        mod rot2;
        pub use rot2::*;

        #[path = "repr/mrp.rs"]
        mod mrp;

        #[path = "repr/davenport.rs"]
        mod davenport;
        pub use davenport::*;

        #[path = "repr/random.rs"]
        mod random;

        #[path = "repr/swing_twist.rs"]
        mod swing_twist;
        pub use swing_twist::*;

        #[path = "repr/rigid.rs"]
        mod rigid;
        pub use rigid::*;

        #[path = "repr/dual_quat.rs"]
        mod dual_quat;
        pub use dual_quat::*;

        #[path = "repr/exp_coords.rs"]
        mod exp_coords;

        #[path = "interp/mod.rs"]
        mod interp;
        pub use interp::*;

        #[path = "frames/reexpress.rs"]
        mod reexpress;

        #[path = "time/mod.rs"]
        mod time;
        pub use time::*;

        #[path = "estimation/mod.rs"]
        mod estimation;
        pub use estimation::*;

        #[path = "batch/precision.rs"]
        pub mod batch;
    };
}
pub(crate) use shared_sources;

pub mod f32;
pub mod f64;

pub use crate::f32::*;

/// The README's examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;
