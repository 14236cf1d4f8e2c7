//! Single precision: every rotation type over glam's `f32` types.
//!
//! These are also re-exported at the crate root, so `rot_core::Rotation` is
//! `rot_core::f32::Rotation`. [`crate::f64`](mod@crate::f64) has the same API, compiled from the
//! same source.

pub(crate) use core::f32::consts;
/// The scalar type of this precision (`f32`), so code can be written once for both.
pub use core::primitive::f32 as Real;
/// glam's types of this precision (`Quat`, `Vec3`, ... are `DQuat`, `DVec3`, ... in `f64`).
pub use glam::{Mat2, Mat3, Mat4, Quat, Vec2, Vec3, Vec4};

/// glam's affine transform of this precision (a 3x3 matrix and a translation).
pub(crate) use glam::Affine3A as Affine3;

/// The values of the public constants of this precision, as literals, so that the
/// documentation shows the number (`Rotation::ORTHONORMAL_TOLERANCE`, ...).
macro_rules! public_value {
    (ORTHONORMAL_TOLERANCE) => {
        1e-5
    };
    (BASIS_TOLERANCE) => {
        1e-5
    };
    (GIMBAL_LOCK_THRESHOLD) => {
        4.768_371_6e-7 // 4·ε
    };
}

/// Precision-specific tolerances and thresholds used by the shared algorithms.
pub(crate) mod params {
    use super::Real;
    /// Below this half angle (`|ln q|`, or `|v|` of a unit quaternion `(v, w)`), the small-angle
    /// series of `kernels/rotvec.rs` replace the closed forms: 2⁻⁵, the largest power of two at
    /// which the first dropped term is under ε/800 relative.
    /// Derivation: `docs/derivations.md#small-angle-series`.
    pub const SMALL_ANGLE_SERIES_CUTOFF: Real = 3.125e-2;
    /// See `EulerAngles::GIMBAL_LOCK_THRESHOLD`, where the choice is explained.
    pub const GIMBAL_LOCK_THRESHOLD: Real = public_value!(GIMBAL_LOCK_THRESHOLD);
    const _: () = assert!(GIMBAL_LOCK_THRESHOLD == 4.0 * Real::EPSILON);
    /// Slerp polynomial (`kernels/arc.rs`): `u_i`, `v_i` of the factors `u_i s² − v_i`,
    /// `i = 1..=5`. Terms 1..=3 are the exact Taylor coefficients `1/(i(2i+1))`, `i/(2i+1)`;
    /// terms 4 and 5 are refit (minimax over `s ∈ [0, 1]`, half-arc `φ ∈ [0, π/4]`): the
    /// approximation error is 2.3e-8, a fifth of an f32 ulp of 1.
    /// Derivation: `docs/derivations.md#slerp-polynomial`.
    pub const SLERP_U: [Real; 5] = [1.0 / 3.0, 0.1, 1.0 / 21.0, 0.026_890_76, 0.027_572_911];
    /// See [`SLERP_U`].
    pub const SLERP_V: [Real; 5] = [1.0 / 3.0, 0.4, 3.0 / 7.0, 0.437_028_32, 0.591_938_2];
}

crate::shared_sources!();
