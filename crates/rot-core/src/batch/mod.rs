//! Batch kernels: the hot conversions over whole slices, in SIMD lanes.
//!
//! The functions here are the `f32` ones (the same as [`crate::f32::batch`]); the `f64` ones
//! are in [`crate::f64::batch`]. Each takes slices in the layouts users already have —
//! `&[Quat]`, `&[Rotation]`, `&[[f32; 4]]`, or a flat `&[f32]` as from a JS `Float32Array`;
//! matrices as `[f32; 9]`, `[[f32; 3]; 3]` or 9 flat values, row-major, or glam's
//! (column-major) `Mat3`, and the `_colmajor` variants for column-major arrays (WebGL) — and
//! fills an output slice of the same number of records. Any length works; mismatched lengths
//! are an [`Error::LengthMismatch`], never a panic.
//!
//! Rigid transforms ([`transform_points`], [`transform_points_one`], [`compose`]) take
//! [`Poses`]: 7 numbers per transform, `[x, y, z, qx, qy, qz, qw]` (the translation, then the
//! unit quaternion scalar last, as ROS's `geometry_msgs/Pose` and
//! [`RigidTransform::to_pose_xyzw`](crate::RigidTransform::to_pose_xyzw)), flat or as
//! `[f32; 7]`, or [`RigidTransform`](crate::RigidTransform)s themselves (copied through the
//! stack 16 at a time: the flat layouts are the faster).
//!
//! ```
//! use rot_core::{batch, glam::Quat, Convention};
//! let q = [Quat::from_rotation_z(0.5), Quat::from_rotation_x(1.0), Quat::IDENTITY];
//! let mut m = [[0.0f32; 9]; 3];
//! batch::quat_to_mat3(&q, &mut m)?;
//! assert!((m[0][1] + 0.5f32.sin()).abs() < 1e-6); // row-major: m01 = −sin θ
//!
//! let mut angles = vec![0.0f32; 3 * 3]; // flat, three values per rotation
//! let locked = batch::quat_to_euler(Convention::YAW_PITCH_ROLL, &q, &mut angles)?;
//! assert_eq!(locked, 0);
//! assert!((angles[0] - 0.5).abs() < 1e-6);
//! # Ok::<(), rot_core::Error>(())
//! ```
//!
//! # How
//!
//! Inside, records are transposed into structure-of-arrays lanes (2 to 16 at a time) and every
//! kernel is written once, generic over a small lane trait, and instantiated for each backend:
//! SSE2 on x86_64 (always there), AVX2+FMA and AVX-512 (F, DQ) chosen at run time when the
//! `std` feature is on (`is_x86_feature_detected!`; AVX-512 first), NEON on aarch64,
//! `simd128` on wasm32 when compiled with that target feature, and plain scalars elsewhere
//! (`thumbv*`). The per-element API of this crate is the one-lane instance of the same kernels
//! (except `Rotation::rotate`, the product with the rotation's matrix, where the batch kernels
//! use `v + w·t + u × t`), so batch and per-element results follow the same formulas: they
//! differ only by FMA contraction (AVX2, AVX-512) and by the polynomial `sin`, `cos`, `atan2`
//! of the vector lanes (bounds in the table below), and records at the end of a slice are
//! computed in the same vector code as the others (padded), so a record's result does not
//! depend on where it sits.
//!
//! # Accuracy (measured, `tests/batch.rs` and `tests/batch_vmath.rs`, every backend)
//!
//! | | f32 | f64 |
//! |---|---|---|
//! | `sin_cos` lanes (`\|x\| ≤ 16`; anywhere) | 0.86 ulp; 2.2 ulp or 5.1e-8 absolute | 1.0 ulp |
//! | `atan2` lanes | 1.42 ulp | 1.0 ulp |
//! | Euler → quaternion's half-angle `sin_cos` (`\|h\| ≤ 1.5708`: no reduction; beyond, the above) | sin 1.93 ulp, cos 0.56 ulp of 1 (absolute) | sin 2.0 ulp, cos 0.53 ulp of 1 |
//! | Euler → quaternion, all 24 conventions (to the f64 result) | 2.6e-7 rad | 6.1e-16 rad |
//! | quaternion → Euler → rebuilt rotation, near and at lock included | 4.9e-7 rad | 6.7e-16 rad |
//! | rotation vector / axis-angle round trips | 3.5e-7 rad | 8.8e-16 rad |
//! | quaternion ↔ matrix, products, rotations, slerp, nlerp, normalise | as the per-element path (bit for bit without FMA, else within 1e-6 / 1e-15) | |
//! | `transform_points`, `transform_points_one` (to the f64 result, relative to \|p\| + \|t\|) | 3.3e-7, 1.3e-7 | 7.0e-16, 2.1e-16 |
//! | `compose`: rotation; translation (relative to \|t_a\| + \|t_b\|) | 1.7e-7 rad; 2.9e-7 | 4.1e-16 rad; 6.1e-16 |
//! | returned quaternions, \|\|q\| − 1\| | 1.4e-7 | 3.3e-16 |
//!
//! The asserted bounds are the crate's: 1e-6 rad and 3e-7 (f32), 1e-13 rad (f64). Print the
//! measured values with
//! `cargo test -p rot-core --test batch --test batch_vmath -- --nocapture 2>&1 | grep measured`.

#[cfg(doc)]
use crate::Error;

pub use crate::f32::batch::*;
pub use crate::simd::Backend;

/// Batch kernels with the check of their quaternion inputs fused into the same pass.
///
/// A caller that must refuse what [`Rotation::from_quat`](crate::f32::Rotation::from_quat)
/// refuses (zero, non-finite) and normalise what it normalises, such as the `rot-wasm` batch
/// functions, otherwise reads every input twice: once to see whether each quaternion is unit
/// already (then `from_quat` keeps it bit for bit and no copy is needed), once in the kernel.
/// These kernels do both in one pass: they compute the result of the unchecked batch kernel
/// and, from the quaternions already in the lanes, whether every input quaternion is unit by
/// `from_quat`'s own rule, `| |q|² − 1 | ≤ 4ε` with `|q|²` summed in glam's order (the same
/// test as [`batch::normalize`](crate::f32::batch::normalize), and the same code).
///
/// Each returns `Ok(true)` when every input quaternion passes: `out` then holds exactly what
/// the kernel of [`crate::f32::batch`] (or [`crate::f64::batch`]) gives, which is exactly what
/// it gives after normalising the inputs first. `Ok(false)` means that some quaternion does
/// not pass (it is not unit, zero, or not finite) or that the call is outside the fused
/// kernel's range: `out` holds unspecified numbers, and the caller normalises the inputs (and
/// reports the bad ones) and calls the plain batch kernel. Lengths that do not fit are an
/// [`Error::LengthMismatch`]. Slices are flat (`[x, y, z, w]` per quaternion, 9 numbers per
/// matrix), as from a JS `Float32Array`; the kernels run on [`Backend::best`].
///
/// ```
/// use rot_core::batch::fused;
/// let a = [0.0f32, 0.0, 0.6, 0.8];
/// let b = [0.6f32, 0.0, 0.0, 0.8];
/// let mut out = [0.0f32; 4];
/// assert!(fused::f32::quat_mul(&a, &b, &mut out)?); // unit inputs: out = a·b
/// let mut plain = [0.0f32; 4];
/// rot_core::batch::quat_mul(&a, &b, &mut plain)?;
/// assert_eq!(out, plain);
/// assert!(!fused::f32::quat_mul(&[0.0, 0.0, 0.0, 2.0], &b, &mut out)?); // not unit
/// # Ok::<(), rot_core::Error>(())
/// ```
pub mod fused {
    /// The fused kernels in `f32` (see [the module](super)).
    pub mod f32 {
        pub use crate::f32::batch::fused::{
            all_unit, euler_to_quat, quat_mul, quat_to_euler, quat_to_mat3, slerp,
        };
    }
    /// The fused kernels in `f64` (see [the module](super)).
    pub mod f64 {
        pub use crate::f64::batch::fused::{
            all_unit, euler_to_quat, quat_mul, quat_to_euler, quat_to_mat3, slerp,
        };
    }
}
