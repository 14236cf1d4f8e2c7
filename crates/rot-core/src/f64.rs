//! Double precision: every rotation type over glam's `f64` types (`DQuat`, `DMat3`, ...).
//!
//! The same API as the crate root, where the `f32` versions live; the source is shared (see
//! `lib.rs`), so the two can never drift apart.

pub(crate) type Real = f64;
pub(crate) use core::f64::consts;
pub(crate) use glam::{
    DMat2 as Mat2, DMat3 as Mat3, DMat4 as Mat4, DQuat as Quat, DVec2 as Vec2, DVec3 as Vec3,
    DVec4 as Vec4,
};

/// Precision-specific tolerances and thresholds used by the shared algorithms.
pub(crate) mod params {
    use super::Real;
    /// Default `from_matrix` tolerance on `max |MᵀM − I|`: far above rounding, for matrices typed with ~7 digits.
    pub const ORTHONORMAL_TOLERANCE: Real = 1e-6;
    /// Default tolerance on the length and mutual dot products of a basis.
    pub const BASIS_TOLERANCE: Real = 1e-6;
}

crate::shared_sources!();
