//! Double precision: every rotation type over glam's `f64` types (`DQuat`, `DMat3`, ...).
//!
//! The same API as the crate root, where the `f32` versions live; the source is shared (see
//! `lib.rs`), so the two can never drift apart.

/// The scalar type of this precision, so code can be written once for both.
pub type Real = f64;
pub(crate) use core::f64::consts;
/// glam's types of this precision (`Quat`, `Vec3`, ... are `DQuat`, `DVec3`, ... in `f64`).
pub use glam::{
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
    /// `i = 1..=16`: the exact Taylor coefficients `1/(i(2i+1))`, `i/(2i+1)`, the last pair
    /// scaled by [`MU16`] (Eberly's end correction, refit for the half arc `φ ∈ [0, π/4]`):
    /// the approximation error is 1.9e-17, a tenth of an f64 ulp of 1.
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
