//! Single precision: every rotation type over glam's `f32` types.
//!
//! These are also re-exported at the crate root, so `rot_core::Rotation` is
//! `rot_core::f32::Rotation`. The source is shared with [`crate::f64`](mod@crate::f64); see `lib.rs`.

/// The scalar type of this precision, so code can be written once for both.
pub type Real = f32;
pub(crate) use core::f32::consts;
/// glam's types of this precision (`Quat`, `Vec3`, ... are `DQuat`, `DVec3`, ... in `f64`).
pub use glam::{Mat2, Mat3, Mat4, Quat, Vec2, Vec3, Vec4};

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
    /// Gimbal-lock threshold of `to_euler` (radians): the middle Euler angle is reported locked
    /// when it is within `4·ε` of its singularity (`±π/2` Tait-Bryan, `0`/`π` proper).
    ///
    /// Why `4·ε`: the part of the quaternion that separates the first from the third angle has
    /// size `sin(δ/2) ≈ δ/2` at distance `δ` from the singularity, while every component of a
    /// stored unit quaternion (e.g. one built by `from_euler` from `FRAC_PI_2`, itself `0.4·ε`
    /// away from `π/2` in `f32`) carries rounding of ~`ε/2` to `ε`. At `δ ≤ 4ε` that part is at
    /// most ~2ε, so its phase (the separation) is rounding noise, and exact-lock inputs built in
    /// any convention land here (measured worst `δ` of such inputs: `0.73ε`). Setting the
    /// third angle to 0 there moves the rebuilt rotation by at most `δ ≤ 4ε` rad (within the
    /// accuracy target); anywhere above it the angles are computed, not forced.
    pub const GIMBAL_LOCK_THRESHOLD: Real = 4.0 * Real::EPSILON;
    /// Slerp polynomial (see `interp.rs`): `u_i`, `v_i` of the factors `u_i s² − v_i`,
    /// `i = 1..=5`. Terms 1..=3 are the exact Taylor coefficients `1/(i(2i+1))`, `i/(2i+1)`;
    /// terms 4 and 5 were refit (minimax over `s ∈ [0, 1]`, half-arc `φ ∈ [0, π/4]`): the
    /// approximation error is 2.3e-8, a fifth of an f32 ulp of 1.
    pub const SLERP_U: [Real; 5] = [1.0 / 3.0, 0.1, 1.0 / 21.0, 0.026_890_76, 0.027_572_911];
    /// See [`SLERP_U`].
    pub const SLERP_V: [Real; 5] = [1.0 / 3.0, 0.4, 3.0 / 7.0, 0.437_028_32, 0.591_938_2];
}

crate::shared_sources!();
