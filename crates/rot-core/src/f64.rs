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
    /// Below this half angle (`|ln q|`, or `|v|` of a unit quaternion `(v, w)`), the small-angle
    /// series of `axis_angle.rs` replace the closed forms: 2⁻¹⁰. The first dropped terms (`x⁶/7` for
    /// atan, `x⁶/720` for cos, `x⁶/5040` for sinc) are then below 1.3e-19 relative (under ε/800), so
    /// the series are exact to rounding, while the closed forms used above the cutoff stay
    /// accurate far below it (their squares underflow only near 1e-154).
    pub const SMALL_ANGLE_SERIES_CUTOFF: Real = 9.765_625e-4;
    /// Default `from_matrix` tolerance on `max |MᵀM − I|`: far above rounding, for matrices typed with ~7 digits.
    pub const ORTHONORMAL_TOLERANCE: Real = 1e-6;
    /// Default tolerance on the length and mutual dot products of a basis.
    pub const BASIS_TOLERANCE: Real = 1e-6;
}

crate::shared_sources!();
