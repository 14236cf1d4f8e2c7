//! Single precision: every rotation type over glam's `f32` types.
//!
//! These are also re-exported at the crate root, so `rot_core::Rotation` is
//! `rot_core::f32::Rotation`. The source is shared with [`crate::f64`]; see `lib.rs`.

pub(crate) type Real = f32;
pub(crate) use core::f32::consts;
pub(crate) use glam::{Mat2, Mat3, Mat4, Quat, Vec2, Vec3, Vec4};

/// Precision-specific tolerances and thresholds used by the shared algorithms.
pub(crate) mod params {
    use super::Real;
    /// Below this half angle (`|ln q|`, or `|v|` of a unit quaternion `(v, w)`), the small-angle
    /// series of `axis_angle.rs` replace the closed forms: 2⁻⁵. The first dropped terms (`x⁶/7` for
    /// atan, `x⁶/720` for cos, `x⁶/5040` for sinc) are then below 1.4e-10 relative (under ε/800), so
    /// the series are exact to rounding, while the closed forms used above the cutoff stay
    /// accurate far below it (their squares underflow only near 1e-19).
    pub const SMALL_ANGLE_SERIES_CUTOFF: Real = 3.125e-2;
    /// Default `from_matrix` tolerance on `max |MᵀM − I|`: about 80 ulp of 1.
    pub const ORTHONORMAL_TOLERANCE: Real = 1e-5;
    /// Default tolerance on the length and mutual dot products of a basis.
    pub const BASIS_TOLERANCE: Real = 1e-5;
}

crate::shared_sources!();
