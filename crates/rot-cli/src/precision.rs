//! The two precisions behind one trait, so the pipeline is written once.
//!
//! [`Precision`] maps the handful of rot-core calls the CLI needs onto plain arrays of
//! [`Real`]; `impl_precision!` implements it for `rot_core::f32` and `rot_core::f64` from a
//! single body.

use std::fmt::Display;
use std::str::FromStr;

use rot_core::{
    Attitude, AttitudeFilter, Axes, Convention, DeltaAngleMethod, Error, FilterStep, RateFrame,
    RateMethod,
};

/// A float type the CLI parses, converts and prints.
pub trait Real:
    Copy
    + Default
    + PartialOrd
    + FromStr
    + Display
    + std::ops::Neg<Output = Self>
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Div<Output = Self>
    + zmij::Float
    + Send
    + Sync
    + 'static
{
    /// `"f32"` or `"f64"`, for messages.
    const NAME: &'static str;
    /// True unless NaN or infinite.
    fn is_finite(self) -> bool;
    /// Degrees to radians (`x · π/180`, as numpy's `deg2rad`).
    fn to_radians(self) -> Self;
    /// Radians to degrees (`x · 180/π`, as numpy's `rad2deg`).
    fn to_degrees(self) -> Self;
    /// The nearest value of this type.
    fn from_f64(x: f64) -> Self;
    /// `+0.0` for `-0.0`, every other value unchanged.
    fn without_negative_zero(self) -> Self;
    /// The same value as f64 (exact).
    fn to_f64(self) -> f64;
    /// The number at the start of `text` (Rust's float syntax, correctly rounded to this
    /// type) and how many bytes it takes; `None` if `text` does not start with one.
    fn parse_prefix(text: &[u8]) -> Option<(Self, usize)>;
}

macro_rules! impl_real {
    ($t:ident) => {
        impl Real for $t {
            const NAME: &'static str = stringify!($t);
            #[inline]
            fn is_finite(self) -> bool {
                $t::is_finite(self)
            }
            #[inline]
            fn to_radians(self) -> Self {
                $t::to_radians(self)
            }
            #[inline]
            fn to_degrees(self) -> Self {
                $t::to_degrees(self)
            }
            #[inline]
            fn from_f64(x: f64) -> Self {
                x as $t
            }
            #[inline]
            fn without_negative_zero(self) -> Self {
                self + 0.0
            }
            #[inline]
            fn to_f64(self) -> f64 {
                f64::from(self)
            }
            #[inline]
            fn parse_prefix(text: &[u8]) -> Option<(Self, usize)> {
                fast_float2::parse_partial::<$t, _>(text).ok()
            }
        }
    };
}
impl_real!(f32);
impl_real!(f64);

/// The rot-core API of one precision, on plain arrays (row-major matrices, `[x, y, z, w]`).
pub trait Precision {
    /// `f32` or `f64`.
    type Real: Real;
    /// `rot_core::Rotation` or `rot_core::f64::Rotation`.
    type Rot: Copy;
    /// `rot_core::RigidTransform` or `rot_core::f64::RigidTransform`.
    type Pose: Copy;

    /// Normalises `[x, y, z, w]`.
    fn from_xyzw(q: [Self::Real; 4]) -> Result<Self::Rot, Error>;
    /// The canonical quaternion (`w ≥ 0`) as `[x, y, z, w]`.
    fn to_xyzw_canonical(r: Self::Rot) -> [Self::Real; 4];
    /// The stored quaternion as `[x, y, z, w]`, sign as computed.
    fn to_xyzw(r: Self::Rot) -> [Self::Real; 4];
    /// A row-major matrix: checked with `tolerance` on `max |MᵀM − I|`, or the nearest rotation.
    fn from_rows(
        rows: [[Self::Real; 3]; 3],
        orthonormalize: bool,
        tolerance: Self::Real,
    ) -> Result<Self::Rot, Error>;
    /// The row-major matrix.
    fn to_rows(r: Self::Rot) -> [[Self::Real; 3]; 3];
    /// From a rotation vector (radians).
    fn from_rotvec(v: [Self::Real; 3]) -> Result<Self::Rot, Error>;
    /// The rotation vector (radians, `|v| ≤ π`).
    fn to_rotvec(r: Self::Rot) -> [Self::Real; 3];
    /// From an axis (normalised) and an angle (radians).
    fn from_axis_angle(axis: [Self::Real; 3], angle: Self::Real) -> Result<Self::Rot, Error>;
    /// The unit axis and the angle in `[0, π]`.
    fn to_axis_angle(r: Self::Rot) -> ([Self::Real; 3], Self::Real);
    /// From Euler angles (radians).
    fn from_euler(c: Convention, angles: [Self::Real; 3]) -> Result<Self::Rot, Error>;
    /// Canonical Euler angles (radians) and the gimbal-lock flag.
    fn to_euler(r: Self::Rot, c: Convention) -> ([Self::Real; 3], bool);
    /// Spherical linear interpolation (rot-core's `Rotation::slerp`), the short way, `t` in `[0, 1]`.
    fn slerp(a: Self::Rot, b: Self::Rot, t: Self::Real) -> Self::Rot;
    /// The rotation of a unit quaternion `[x, y, z, w]`, unchecked.
    fn from_unit_xyzw(q: [Self::Real; 4]) -> Self::Rot;

    // Blocks of records through `rot_core::batch` (SIMD lanes). Flat slices of records (4 numbers
    // per quaternion, 9 per matrix, 3 per vector or triple of angles); lengths are the
    // caller's to match (one output record per input record), a mismatch panics.

    /// Normalises each quaternion as [`Precision::from_xyzw`]; a zero one gives NaN.
    /// Returns how many were zero.
    fn normalize_block(q: &[Self::Real], out: &mut [Self::Real]) -> usize;
    /// The quaternions of Euler angles (radians).
    fn euler_block(c: Convention, angles: &[Self::Real], out: &mut [Self::Real]);
    /// The quaternions of rotation vectors (radians).
    fn rotvec_block(v: &[Self::Real], out: &mut [Self::Real]);
    /// The matrices of unit quaternions, row-major or column-major.
    fn matrix_block(q: &[Self::Real], out: &mut [Self::Real], col_major: bool);
    /// The rotation vectors (radians) of unit quaternions.
    fn to_rotvec_block(q: &[Self::Real], out: &mut [Self::Real]);
    /// The axes and angles (radians) of unit quaternions.
    fn to_axis_angle_block(q: &[Self::Real], out: &mut [Self::Real]);
    /// Canonical Euler angles (radians) of unit quaternions, and the gimbal-lock flags.
    fn to_euler_block(q: &[Self::Real], c: Convention, out: &mut [Self::Real], lock: &mut [bool]);
    /// Pairwise slerp at one `t` in `[0, 1]`, as [`Precision::slerp`].
    fn slerp_block(a: &[Self::Real], b: &[Self::Real], t: Self::Real, out: &mut [Self::Real]);
    /// Pairwise products `a[i] · b[i]` of unit quaternions (`b[i]` applied first).
    fn mul_block(a: &[Self::Real], b: &[Self::Real], out: &mut [Self::Real]);
    /// `one · b[i]` (`left`) or `b[i] · one` for each unit quaternion `b[i]`.
    fn mul_one_block(one: Self::Rot, left: bool, b: &[Self::Real], out: &mut [Self::Real]);
    /// Rotates each vector `v[i]` by the unit quaternion `q[i]`.
    fn rotate_block(q: &[Self::Real], v: &[Self::Real], out: &mut [Self::Real]);
    /// Rotates each vector by one rotation.
    fn rotate_one_block(r: Self::Rot, v: &[Self::Real], out: &mut [Self::Real]);
    /// The angle in `[0, π]` between two unit quaternions' rotations (`Rotation::angle_to`).
    fn angle_between(a: [Self::Real; 4], b: [Self::Real; 4]) -> Self::Real;
    /// Re-expresses each unit quaternion `[x, y, z, w]` in place (`Rotation::reexpress`:
    /// `C_w R C_bᵀ`, exact for an operator's `C R Cᵀ`).
    fn reexpress_block(a: Attitude, q: &mut [Self::Real]);

    // Poses (`RigidTransform`: `p ↦ R p + t`), one at a time.

    /// The pose that rotates by `r`, then translates by `t` (finite: the caller's to check).
    fn pose(t: [Self::Real; 3], r: Self::Rot) -> Self::Pose;
    /// The pose with rotation `r` and no translation.
    fn pose_from_rotation(r: Self::Rot) -> Self::Pose;
    /// The translation and the rotation.
    fn pose_parts(p: Self::Pose) -> ([Self::Real; 3], Self::Rot);
    /// From exponential coordinates `[φ, ρ]` (radians), as scipy's `from_exp_coords`.
    fn pose_from_exp(c: [Self::Real; 6]) -> Result<Self::Pose, Error>;
    /// The exponential coordinates `[φ, ρ]` (`|φ| ≤ π`), as scipy's `as_exp_coords`.
    fn pose_to_exp(p: Self::Pose) -> [Self::Real; 6];
    /// The 4x4 homogeneous matrix, row by row.
    fn pose_rows4(p: Self::Pose) -> [[Self::Real; 4]; 4];
    /// `a · b`: `b` applied first.
    fn pose_mul(a: Self::Pose, b: Self::Pose) -> Self::Pose;
    /// The inverse pose `(Rᵀ, −Rᵀ t)`.
    fn pose_inverse(p: Self::Pose) -> Self::Pose;
    /// `R v + t` (a point).
    fn pose_point(p: Self::Pose, v: [Self::Real; 3]) -> [Self::Real; 3];
    /// `R v` (a direction).
    fn pose_direction(p: Self::Pose, v: [Self::Real; 3]) -> [Self::Real; 3];
    /// `RigidTransform::reexpress`: `R′ = C_w R C_bᵀ`, `t′ = C_w t`.
    fn pose_reexpress(p: Self::Pose, a: Attitude) -> Self::Pose;

    // Orientation over time (rot-core's time layer), one sample at a time.

    /// `rot_core::RateIntegrator` of this precision.
    type RateState: Copy;
    /// `rot_core::DeltaAngleIntegrator` of this precision.
    type DeltaState: Copy;
    /// The rotation `r` applied to the vector `v`.
    fn rotate(r: Self::Rot, v: [Self::Real; 3]) -> [Self::Real; 3];
    /// `Rotation::angular_velocity(a, b, dt, RateFrame::Body)`: the constant body rate that
    /// carries `a` to `b` in `dt` seconds.
    fn interval_rate(a: Self::Rot, b: Self::Rot, dt: Self::Real) -> Result<[Self::Real; 3], Error>;
    /// `Rotation::integrate`: `r` turned at the constant rate `omega` (in `frame`) for `dt`.
    fn step(
        r: Self::Rot,
        omega: [Self::Real; 3],
        dt: Self::Real,
        frame: RateFrame,
    ) -> Result<Self::Rot, Error>;
    /// `RateIntegrator::new`.
    fn rate_integrator(initial: Self::Rot, method: RateMethod) -> Self::RateState;
    /// `RateIntegrator::update`.
    fn rate_update(
        s: &mut Self::RateState,
        omega: [Self::Real; 3],
        dt: Self::Real,
    ) -> Result<Self::Rot, Error>;
    /// `DeltaAngleIntegrator::new`.
    fn delta_integrator(initial: Self::Rot, method: DeltaAngleMethod) -> Self::DeltaState;
    /// `DeltaAngleIntegrator::update`.
    fn delta_update(s: &mut Self::DeltaState, delta: [Self::Real; 3]) -> Result<Self::Rot, Error>;
    /// `unwrap_euler`: the triples (radians) made continuous, in place.
    fn unwrap_euler(c: Convention, angles: &mut [[Self::Real; 3]]) -> Result<(), Error>;
    /// `wrap_euler`: the triples (radians) back in the canonical ranges, in place.
    fn wrap_euler(c: Convention, angles: &mut [[Self::Real; 3]]) -> Result<(), Error>;

    // Attitude from measurements (rot-core's estimation layer).

    /// `rot_core::Madgwick` of this precision.
    type Madgwick: AttitudeFilter<
        Real = Self::Real,
        Rotation = Self::Rot,
        Vec3: From<[Self::Real; 3]>,
    >;
    /// `rot_core::Mahony` of this precision.
    type Mahony: AttitudeFilter<
        Real = Self::Real,
        Rotation = Self::Rot,
        Vec3: From<[Self::Real; 3]>,
    >;
    /// `Rotation::align_vectors(a, b, weights)` (scipy's order: `rotation · b[i] ≈ a[i]`):
    /// the rotation, the root-sum-square distance, and the sensitivity matrix (row by row)
    /// where it is defined.
    #[allow(clippy::type_complexity)]
    fn align(
        a: &[[Self::Real; 3]],
        b: &[[Self::Real; 3]],
        weights: Option<&[Self::Real]>,
    ) -> Result<(Self::Rot, Self::Real, Option<[[Self::Real; 3]; 3]>), Error>;
    /// `Rotation::from_gravity_and_field`: the attitude (body to `world`) from one
    /// accelerometer and one magnetometer reading, `declination` in radians.
    fn gravity_and_field(
        acc: [Self::Real; 3],
        mag: [Self::Real; 3],
        world: Axes,
        declination: Self::Real,
    ) -> Result<Self::Rot, Error>;
    /// `Madgwick::new(gain)` at the attitude `initial`, stepping by `step`.
    fn madgwick(
        gain: Self::Real,
        initial: Self::Rot,
        step: FilterStep,
    ) -> Result<Self::Madgwick, Error>;
    /// `Mahony::new(k_p, k_i)` at the attitude `initial` with the bias estimate `bias`,
    /// stepping by `step`.
    fn mahony(
        k_p: Self::Real,
        k_i: Self::Real,
        initial: Self::Rot,
        bias: [Self::Real; 3],
        step: FilterStep,
    ) -> Result<Self::Mahony, Error>;
    /// `Mahony::bias`: the gyroscope-bias (integral) estimate.
    fn mahony_bias(s: &Self::Mahony) -> [Self::Real; 3];
}

/// Marker for the single-precision path (`--f32`).
pub struct F32;
/// Marker for the double-precision path (default).
pub struct F64;

macro_rules! impl_precision {
    ($marker:ident, $real:ident, $mat3:ident, $vec3:ident) => {
        impl Precision for $marker {
            type Real = $real;
            type Rot = Rot;
            type Pose = Pose;

            #[inline]
            fn from_xyzw([x, y, z, w]: [$real; 4]) -> Result<Rot, Error> {
                Rot::from_xyzw(x, y, z, w)
            }
            #[inline]
            fn to_xyzw_canonical(r: Rot) -> [$real; 4] {
                r.canonical().to_xyzw()
            }
            #[inline]
            fn to_xyzw(r: Rot) -> [$real; 4] {
                r.to_xyzw()
            }
            #[inline]
            fn from_rows(
                rows: [[$real; 3]; 3],
                orthonormalize: bool,
                tolerance: $real,
            ) -> Result<Rot, Error> {
                // `from_cols_array_2d` reads each inner array as a column: transpose to rows.
                let m = $mat3::from_cols_array_2d(&rows).transpose();
                if orthonormalize {
                    Rot::from_matrix_orthonormalize(m)
                } else {
                    Rot::from_matrix_with_tolerance(m, tolerance)
                }
            }
            #[inline]
            fn to_rows(r: Rot) -> [[$real; 3]; 3] {
                r.to_rows()
            }
            #[inline]
            fn from_rotvec(v: [$real; 3]) -> Result<Rot, Error> {
                Rot::from_rotvec($vec3::from_array(v))
            }
            #[inline]
            fn to_rotvec(r: Rot) -> [$real; 3] {
                r.to_rotvec().to_array()
            }
            #[inline]
            fn from_axis_angle(axis: [$real; 3], angle: $real) -> Result<Rot, Error> {
                Rot::from_axis_angle($vec3::from_array(axis), angle)
            }
            #[inline]
            fn to_axis_angle(r: Rot) -> ([$real; 3], $real) {
                let (axis, angle) = r.to_axis_angle();
                (axis.to_array(), angle)
            }
            #[inline]
            fn from_euler(c: Convention, angles: [$real; 3]) -> Result<Rot, Error> {
                Rot::from_euler(c, angles)
            }
            #[inline]
            fn to_euler(r: Rot, c: Convention) -> ([$real; 3], bool) {
                let e = r.to_euler(c);
                (e.angles, e.gimbal_lock)
            }
            #[inline]
            fn slerp(a: Rot, b: Rot, t: $real) -> Rot {
                a.slerp(b, t)
            }
            #[inline]
            fn from_unit_xyzw(q: [$real; 4]) -> Rot {
                Rot::from_quat_unchecked(Quat::from_array(q))
            }
            fn normalize_block(q: &[$real], out: &mut [$real]) -> usize {
                batch::normalize(q, out).expect("one output per record")
            }
            fn euler_block(c: Convention, angles: &[$real], out: &mut [$real]) {
                batch::euler_to_quat(c, angles, out).expect("one output per record")
            }
            fn rotvec_block(v: &[$real], out: &mut [$real]) {
                batch::rotvec_to_quat(v, out).expect("one output per record")
            }
            fn matrix_block(q: &[$real], out: &mut [$real], col_major: bool) {
                if col_major {
                    batch::quat_to_mat3_colmajor(q, out)
                } else {
                    batch::quat_to_mat3(q, out)
                }
                .expect("one output per record")
            }
            fn to_rotvec_block(q: &[$real], out: &mut [$real]) {
                batch::quat_to_rotvec(q, out).expect("one output per record")
            }
            fn to_axis_angle_block(q: &[$real], out: &mut [$real]) {
                batch::quat_to_axis_angle(q, out).expect("one output per record")
            }
            fn to_euler_block(q: &[$real], c: Convention, out: &mut [$real], lock: &mut [bool]) {
                batch::quat_to_euler_with_flags(c, q, out, lock).expect("one output per record");
            }
            fn slerp_block(a: &[$real], b: &[$real], t: $real, out: &mut [$real]) {
                batch::slerp(a, b, t, out).expect("one output per record")
            }
            fn mul_block(a: &[$real], b: &[$real], out: &mut [$real]) {
                batch::quat_mul(a, b, out).expect("one output per record")
            }
            fn mul_one_block(one: Rot, left: bool, b: &[$real], out: &mut [$real]) {
                if left {
                    batch::quat_mul_one_many(one.to_quat(), b, out)
                } else {
                    batch::quat_mul_many_one(b, one.to_quat(), out)
                }
                .expect("one output per record")
            }
            fn rotate_block(q: &[$real], v: &[$real], out: &mut [$real]) {
                batch::rotate(q, v, out).expect("one output per record")
            }
            fn rotate_one_block(r: Rot, v: &[$real], out: &mut [$real]) {
                batch::rotate_one(r, v, out).expect("one output per record")
            }
            #[inline]
            fn angle_between(a: [$real; 4], b: [$real; 4]) -> $real {
                let (a, b) = (Self::from_unit_xyzw(a), Self::from_unit_xyzw(b));
                a.angle_to(b)
            }
            fn reexpress_block(a: Attitude, q: &mut [$real]) {
                for v in q.chunks_exact_mut(4) {
                    let r = Self::from_unit_xyzw([v[0], v[1], v[2], v[3]]).reexpress(a);
                    v.copy_from_slice(&r.to_xyzw());
                }
            }
            #[inline]
            fn pose(t: [$real; 3], r: Rot) -> Pose {
                Pose::from_components_unchecked($vec3::from_array(t), r)
            }
            #[inline]
            fn pose_from_rotation(r: Rot) -> Pose {
                Pose::from_rotation(r)
            }
            #[inline]
            fn pose_parts(p: Pose) -> ([$real; 3], Rot) {
                (p.translation().to_array(), p.rotation())
            }
            #[inline]
            fn pose_from_exp(c: [$real; 6]) -> Result<Pose, Error> {
                Pose::from_exp_coords(c)
            }
            #[inline]
            fn pose_to_exp(p: Pose) -> [$real; 6] {
                p.to_exp_coords()
            }
            #[inline]
            fn pose_rows4(p: Pose) -> [[$real; 4]; 4] {
                p.to_rows4()
            }
            #[inline]
            fn pose_mul(a: Pose, b: Pose) -> Pose {
                a * b
            }
            #[inline]
            fn pose_inverse(p: Pose) -> Pose {
                p.inverse()
            }
            #[inline]
            fn pose_point(p: Pose, v: [$real; 3]) -> [$real; 3] {
                p.transform_point($vec3::from_array(v)).to_array()
            }
            #[inline]
            fn pose_direction(p: Pose, v: [$real; 3]) -> [$real; 3] {
                p.transform_direction($vec3::from_array(v)).to_array()
            }
            #[inline]
            fn pose_reexpress(p: Pose, a: Attitude) -> Pose {
                p.reexpress(a)
            }

            type RateState = time::RateIntegrator;
            type DeltaState = time::DeltaAngleIntegrator;
            #[inline]
            fn rotate(r: Rot, v: [$real; 3]) -> [$real; 3] {
                (r * $vec3::from_array(v)).to_array()
            }
            #[inline]
            fn interval_rate(a: Rot, b: Rot, dt: $real) -> Result<[$real; 3], Error> {
                Rot::angular_velocity(a, b, dt, RateFrame::Body).map(|w| w.to_array())
            }
            #[inline]
            fn step(r: Rot, omega: [$real; 3], dt: $real, frame: RateFrame) -> Result<Rot, Error> {
                r.integrate($vec3::from_array(omega), dt, frame)
            }
            #[inline]
            fn rate_integrator(initial: Rot, method: RateMethod) -> Self::RateState {
                time::RateIntegrator::new(initial, method)
            }
            #[inline]
            fn rate_update(
                s: &mut Self::RateState,
                omega: [$real; 3],
                dt: $real,
            ) -> Result<Rot, Error> {
                s.update($vec3::from_array(omega), dt)
            }
            #[inline]
            fn delta_integrator(initial: Rot, method: DeltaAngleMethod) -> Self::DeltaState {
                time::DeltaAngleIntegrator::new(initial, method)
            }
            #[inline]
            fn delta_update(s: &mut Self::DeltaState, delta: [$real; 3]) -> Result<Rot, Error> {
                s.update($vec3::from_array(delta))
            }
            fn unwrap_euler(c: Convention, angles: &mut [[$real; 3]]) -> Result<(), Error> {
                time::unwrap_euler(c, angles)
            }
            fn wrap_euler(c: Convention, angles: &mut [[$real; 3]]) -> Result<(), Error> {
                time::wrap_euler(c, angles)
            }

            type Madgwick = time::Madgwick;
            type Mahony = time::Mahony;
            fn align(
                a: &[[$real; 3]],
                b: &[[$real; 3]],
                weights: Option<&[$real]>,
            ) -> Result<(Rot, $real, Option<[[$real; 3]; 3]>), Error> {
                let a: Vec<$vec3> = a.iter().map(|v| $vec3::from_array(*v)).collect();
                let b: Vec<$vec3> = b.iter().map(|v| $vec3::from_array(*v)).collect();
                let r = Rot::align_vectors(&a, &b, weights)?;
                let rows = r.sensitivity.map(|m| m.transpose().to_cols_array_2d());
                Ok((r.rotation, r.rssd, rows))
            }
            fn gravity_and_field(
                acc: [$real; 3],
                mag: [$real; 3],
                world: Axes,
                declination: $real,
            ) -> Result<Rot, Error> {
                Rot::from_gravity_and_field(
                    $vec3::from_array(acc),
                    $vec3::from_array(mag),
                    world,
                    declination,
                )
            }
            fn madgwick(
                gain: $real,
                initial: Rot,
                step: FilterStep,
            ) -> Result<time::Madgwick, Error> {
                Ok(time::Madgwick::new(gain)?
                    .with_attitude(initial)
                    .with_step(step))
            }
            fn mahony(
                k_p: $real,
                k_i: $real,
                initial: Rot,
                bias: [$real; 3],
                step: FilterStep,
            ) -> Result<time::Mahony, Error> {
                Ok(time::Mahony::new(k_p, k_i)?
                    .with_attitude(initial)
                    .with_bias($vec3::from_array(bias))
                    .with_step(step))
            }
            fn mahony_bias(s: &time::Mahony) -> [$real; 3] {
                s.bias().to_array()
            }
        }
    };
}

mod single {
    use super::*;
    use rot_core::f32 as time;
    use rot_core::f32::{batch, RigidTransform as Pose, Rotation as Rot};
    use rot_core::glam::{Mat3, Quat, Vec3};
    impl_precision!(F32, f32, Mat3, Vec3);
}

mod double {
    use super::*;
    use rot_core::f64 as time;
    use rot_core::f64::{batch, RigidTransform as Pose, Rotation as Rot};
    use rot_core::glam::{DMat3, DQuat as Quat, DVec3};
    impl_precision!(F64, f64, DMat3, DVec3);
}
