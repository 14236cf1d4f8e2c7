//! Double precision: every rotation type over glam's `f64` types (`DQuat`, `DMat3`, ...).
//!
//! The same API as the crate root, where the `f32` versions live; both are compiled from one
//! source, so the two cannot drift apart.

pub(crate) use core::f64::consts;
/// The scalar type of this precision (`f64`), so code can be written once for both.
pub use core::primitive::f64 as Real;
/// glam's types of this precision (`Quat`, `Vec3`, ... are `DQuat`, `DVec3`, ... in `f64`).
pub use glam::{
    DMat2 as Mat2, DMat3 as Mat3, DMat4 as Mat4, DQuat as Quat, DVec2 as Vec2, DVec3 as Vec3,
    DVec4 as Vec4,
};

/// glam's affine transform of this precision (a 3x3 matrix and a translation).
pub(crate) use glam::DAffine3 as Affine3;

/// The values of the public constants of this precision, as literals, so that the
/// documentation shows the number (`Rotation::ORTHONORMAL_TOLERANCE`, ...).
macro_rules! public_value {
    (ORTHONORMAL_TOLERANCE) => {
        1e-6
    };
    (BASIS_TOLERANCE) => {
        1e-6
    };
    (GIMBAL_LOCK_THRESHOLD) => {
        8.881_784_197_001_252e-16 // 4·ε
    };
}

/// Precision-specific tolerances and thresholds used by the shared algorithms.
pub(crate) mod params {
    use super::Real;
    /// Below this half angle (`|ln q|`, or `|v|` of a unit quaternion `(v, w)`), the small-angle
    /// series of `kernels/rotvec.rs` replace the closed forms: 2⁻¹⁰, the largest power of two at
    /// which the first dropped term is under ε/800 relative.
    /// Derivation: `docs/derivations.md#small-angle-series`.
    pub const SMALL_ANGLE_SERIES_CUTOFF: Real = 9.765_625e-4;
    /// See `EulerAngles::GIMBAL_LOCK_THRESHOLD`, where the choice is explained.
    pub const GIMBAL_LOCK_THRESHOLD: Real = public_value!(GIMBAL_LOCK_THRESHOLD);
    const _: () = assert!(GIMBAL_LOCK_THRESHOLD == 4.0 * Real::EPSILON);
    /// Slerp polynomial (`kernels/arc.rs`): `u_i`, `v_i` of the factors `u_i s² − v_i`,
    /// `i = 1..=16`: the exact Taylor coefficients `1/(i(2i+1))`, `i/(2i+1)`, the last pair
    /// scaled by [`MU16`] (Eberly's end correction, fit for the half arc `φ ∈ [0, π/4]`):
    /// the approximation error is 1.9e-17, a tenth of an f64 ulp of 1.
    /// Derivation: `docs/derivations.md#slerp-polynomial`.
    pub const SLERP_U: [Real; 16] = [
        1.0 / 3.0,
        1.0 / 10.0,
        1.0 / 21.0,
        1.0 / 36.0,
        1.0 / 55.0,
        1.0 / 78.0,
        1.0 / 105.0,
        1.0 / 136.0,
        1.0 / 171.0,
        1.0 / 210.0,
        1.0 / 253.0,
        1.0 / 300.0,
        1.0 / 351.0,
        1.0 / 406.0,
        1.0 / 465.0,
        MU16 / 528.0,
    ];
    /// See [`SLERP_U`].
    pub const SLERP_V: [Real; 16] = [
        1.0 / 3.0,
        2.0 / 5.0,
        3.0 / 7.0,
        4.0 / 9.0,
        5.0 / 11.0,
        6.0 / 13.0,
        7.0 / 15.0,
        8.0 / 17.0,
        9.0 / 19.0,
        10.0 / 21.0,
        11.0 / 23.0,
        12.0 / 25.0,
        13.0 / 27.0,
        14.0 / 29.0,
        15.0 / 31.0,
        MU16 * 16.0 / 33.0,
    ];
    /// End correction of the last slerp term (minimax-fit, see [`SLERP_U`]).
    pub const MU16: Real = 1.162_530_624_483_694_4;
}

crate::shared_sources!();
