//! Shared parts of rot's test firmware: the expected values computed on the host (see
//! `build.rs`), a small worst-case tracker and its report, and the no-panic proofs' panic
//! handler. `no_std`, no heap.
#![no_std]

/// An Euler-angle case: convention text, angles (rad), the host's quaternion `[x, y, z, w]`.
pub struct EulerCase {
    /// scipy-style convention text, e.g. `"ZYX"` (intrinsic) or `"zxz"` (extrinsic).
    pub conv: &'static str,
    /// The angles in the order the axes are named, radians.
    pub angles: [f64; 3],
    /// The host's `from_euler` quaternion, `[x, y, z, w]`.
    pub quat: [f64; 4],
}

/// A rotation and its other representations, as the host computed them.
pub struct RotCase {
    /// Unit quaternion `[x, y, z, w]`.
    pub quat: [f64; 4],
    /// Matrix rows (row-major).
    pub rows: [[f64; 3]; 3],
    /// Rotation vector.
    pub rotvec: [f64; 3],
    /// Unit axis.
    pub axis: [f64; 3],
    /// Angle in `[0, π]`.
    pub angle: f64,
}

/// A slerp case: ends `a`, `b`, parameter `t`, the host's result.
pub struct SlerpCase {
    /// Start quaternion.
    pub a: [f64; 4],
    /// End quaternion.
    pub b: [f64; 4],
    /// Parameter.
    pub t: f64,
    /// Host's `a.slerp(b, t)`.
    pub quat: [f64; 4],
}

/// A squad case: four consecutive keys, the parameter between the middle two, the result.
pub struct SquadCase {
    /// Keys `k0..k3`; squad runs from `k1` to `k2` with helpers from the neighbours.
    pub keys: [[f64; 4]; 4],
    /// Parameter in `[0, 1]`.
    pub t: f64,
    /// Host's `k1.squad(s1, s2, k2, t)`.
    pub quat: [f64; 4],
}

/// A rotation re-expressed in other frames, as the host computed it.
pub struct FrameCase {
    /// The rotation, `[x, y, z, w]`.
    pub quat: [f64; 4],
    /// Its matrix rows (row-major).
    pub rows: [[f64; 3]; 3],
    /// As an attitude of FRD body axes in NED world axes (PX4), re-expressed as one of FLU body
    /// axes in ENU world axes (ROS): `C_w R C_bᵀ`.
    pub ned_frd_to_enu_flu: [f64; 4],
    /// As an operator in ENU axes, re-expressed in Unity's (left-handed) axes: `C R Cᵀ`.
    pub enu_to_unity: [f64; 4],
}

/// A swing-twist case: a rotation, an axis (not unit), the host's decompositions.
pub struct SwingCase {
    /// The rotation, `[x, y, z, w]`.
    pub quat: [f64; 4],
    /// The decomposition axis, not normalised.
    pub axis: [f64; 3],
    /// The swing of `q = swing · twist`.
    pub swing_twist: [f64; 4],
    /// The swing of `q = twist · swing`.
    pub twist_swing: [f64; 4],
    /// The twist (the same in both orders).
    pub twist: [f64; 4],
    /// The twist's angle about the normalised axis.
    pub twist_angle: f64,
    /// The host found the axis turned by π (the twist undefined, reported as the identity).
    pub degenerate: bool,
    /// The twist is well-conditioned here (its norm part `√(w² + (v·n)²)` is at least 0.1), so
    /// a result in f32 can be held to the host's value; elsewhere only to its own invariants.
    pub conditioned: bool,
}

/// A rigid-transform case: two poses, a point, and the host's compose, inverse and apply.
pub struct RigidCase {
    /// The first transform, `[x, y, z, qx, qy, qz, qw]` (f32-exact).
    pub a: [f64; 7],
    /// The second transform, the same layout.
    pub b: [f64; 7],
    /// A point (f32-exact).
    pub point: [f64; 3],
    /// The host's `a * b` (`b` applied first), as a pose.
    pub compose: [f64; 7],
    /// The host's `a.inverse()`, as a pose.
    pub inverse: [f64; 7],
    /// The host's `a.transform_point(point)`.
    pub apply: [f64; 3],
}

/// An exact integration step and an angular velocity, as the host computed them.
pub struct StepCase {
    /// The start attitude, `[x, y, z, w]`.
    pub quat: [f64; 4],
    /// The constant angular velocity (rad/s), f32-exact.
    pub omega: [f64; 3],
    /// The step's duration (s), f32-exact.
    pub dt: f64,
    /// `integrate(omega, dt, Body)`: `q · exp(ω dt / 2)`.
    pub body: [f64; 4],
    /// `integrate(omega, dt, World)`: `exp(ω dt / 2) · q`.
    pub world: [f64; 4],
    /// Another attitude, less than a half turn from `quat`.
    pub other: [f64; 4],
    /// `angular_velocity(quat, other, dt, Body)`.
    pub rate_body: [f64; 3],
    /// `angular_velocity(quat, other, dt, World)`.
    pub rate_world: [f64; 3],
}

/// The C2 rotation spline through `SPLINE_KEYS` at `SPLINE_TIMES`, evaluated at one time.
pub struct SplineCase {
    /// The time (f32-exact; before the first and after the last key the end cubics extrapolate).
    pub t: f64,
    /// The rotation, `[x, y, z, w]`.
    pub quat: [f64; 4],
    /// The body angular rate.
    pub rate: [f64; 3],
    /// The body angular acceleration.
    pub acceleration: [f64; 3],
}

/// An `align_vectors` case: targets `a`, sources `b`, optional weights, the host's result.
pub struct AlignCase {
    /// The targets (f32-exact): the rotation takes each `b[i]` near `a[i]`.
    pub a: &'static [[f64; 3]],
    /// The sources (f32-exact).
    pub b: &'static [[f64; 3]],
    /// The weights (f32-exact; at most one infinite), or all 1.
    pub weights: Option<&'static [f64]>,
    /// The host's rotation, `[x, y, z, w]`.
    pub quat: [f64; 4],
    /// The host's root-sum-square distance.
    pub rssd: f64,
    /// The host's sensitivity matrix (column-major), where scipy defines one.
    pub sensitivity: Option<[f64; 9]>,
    /// The rotation's conditioning: its attainable error is about `cond · ε` (rot-core's
    /// documented bound; `σ₁/(σ₂+σ₃)` of the attitude profile matrix for finite weights).
    pub cond: f64,
    /// The RSSD's relative conditioning: its attainable relative error is about
    /// `rssd_cond[0] · ε + rssd_cond[1] · ε²` (the residuals' rounding, and the rotation's
    /// error at second order).
    pub rssd_cond: [f64; 2],
}

/// A TRIAD case: the readings of a known attitude and the host's attitude from them.
pub struct TriadCase {
    /// The attitude (body → world) the readings were made from, `[x, y, z, w]`.
    pub truth: [f64; 4],
    /// World axes ENU (`true`) or NED (`false`).
    pub enu: bool,
    /// Magnetic declination (rad, east positive), f32-exact.
    pub declination: f64,
    /// Accelerometer reading, specific force in body axes (+g up at rest), f32-exact.
    pub accel: [f64; 3],
    /// Magnetometer reading in body axes, f32-exact.
    pub mag: [f64; 3],
    /// The host's `from_gravity_and_field`, `[x, y, z, w]`.
    pub quat: [f64; 4],
}

/// One update of each filter from one start, as the host computed it (f32-exact inputs).
pub struct FilterCase {
    /// The start attitude, `[x, y, z, w]`.
    pub start: [f64; 4],
    /// Gyroscope reading (rad/s).
    pub gyr: [f64; 3],
    /// Accelerometer reading.
    pub acc: [f64; 3],
    /// Magnetometer reading.
    pub mag: [f64; 3],
    /// Mahony's starting bias estimate (rad/s).
    pub bias: [f64; 3],
    /// The sample period (s).
    pub dt: f64,
    /// Madgwick `update` (gyroscope and accelerometer), first-order step.
    pub madgwick_imu: [f64; 4],
    /// Madgwick `update_marg`, first-order step.
    pub madgwick_marg: [f64; 4],
    /// Madgwick `update_marg`, the exact step.
    pub madgwick_marg_exact: [f64; 4],
    /// Mahony `update`, first-order step.
    pub mahony_imu: [f64; 4],
    /// Mahony's bias after `update`.
    pub mahony_imu_bias: [f64; 3],
    /// Mahony `update_marg`, first-order step.
    pub mahony_marg: [f64; 4],
    /// Mahony's bias after `update_marg`.
    pub mahony_marg_bias: [f64; 3],
    /// Mahony `update_marg`, the exact step.
    pub mahony_marg_exact: [f64; 4],
}

// Generated data: exact float literals (some happen to equal π).
#[allow(clippy::approx_constant)]
mod expected {
    use super::{
        AlignCase, EulerCase, FilterCase, FrameCase, RigidCase, RotCase, SlerpCase, SplineCase,
        SquadCase, StepCase, SwingCase, TriadCase,
    };
    include!(concat!(env!("OUT_DIR"), "/expected.rs"));
}
pub use expected::{
    ALIGN, FILTER_STEPS, MADGWICK_GAIN, MAHONY_GAINS, RECORDING_ACC, RECORDING_DT, RECORDING_GYR,
    RECORDING_MADGWICK_IMU, RECORDING_MADGWICK_MARG, RECORDING_MAG, RECORDING_MAHONY_IMU,
    RECORDING_MAHONY_IMU_BIAS, RECORDING_MAHONY_MARG, RECORDING_MAHONY_MARG_BIAS, RECORDING_START,
    TRIAD,
};
pub use expected::{
    EULER, FRAMES, GYRO_RATES, GYRO_SECOND_ORDER, GYRO_START, GYRO_ZERO_ORDER_HOLD, RIGID, ROTS,
    SLERP, SPLINE, SPLINE_KEYS, SPLINE_TIMES, SQUAD, STEPS, SWING,
};

/// The worst error seen by one named check, against its bound.
pub struct Check {
    /// What is checked, e.g. `"f32 from_euler"`.
    pub name: &'static str,
    /// The bound every error must meet.
    pub bound: f64,
    /// The largest error seen (NaN counts as a failure).
    pub worst: f64,
    /// How many cases failed.
    pub failures: u32,
    /// How many cases ran.
    pub cases: u32,
}

impl Check {
    /// A new check with no cases yet.
    pub const fn new(name: &'static str, bound: f64) -> Check {
        Check {
            name,
            bound,
            worst: 0.0,
            failures: 0,
            cases: 0,
        }
    }

    /// Records one case's error.
    pub fn record(&mut self, err: f64) {
        self.cases += 1;
        let within = err <= self.bound; // false for NaN
        if !within {
            self.failures += 1;
        }
        if err > self.worst || err.is_nan() {
            self.worst = err;
        }
    }

    /// Records a case that must simply hold.
    pub fn require(&mut self, ok: bool) {
        self.record(if ok { 0.0 } else { f64::INFINITY });
    }

    /// `worst` in units of 1e-18 (for printing without float formatting), saturating.
    pub fn worst_atto(&self) -> u64 {
        if self.worst.is_nan() {
            u64::MAX
        } else {
            (self.worst * 1e18) as u64
        }
    }
}

/// Angle between a target-computed quaternion (any precision, cast to f64, renormalised) and
/// a host quaternion.
pub fn quat_err(got: [f64; 4], want: [f64; 4]) -> f64 {
    use rot_core::{f64::Rotation, glam::DQuat};
    match Rotation::from_quat(DQuat::from_array(got)) {
        Ok(g) => g.angle_to(Rotation::from_quat_unchecked(DQuat::from_array(want))),
        Err(_) => f64::INFINITY,
    }
}

/// Largest component-wise difference of two 3-vectors.
pub fn vec_err(a: [f64; 3], b: [f64; 3]) -> f64 {
    let mut worst = 0.0f64;
    for (x, y) in a.iter().zip(b.iter()) {
        let d = (x - y).abs();
        if d > worst || d.is_nan() {
            worst = d;
        }
    }
    worst
}

/// Prints one check's line over semihosting; returns 1 if it failed.
pub fn report(c: &Check) -> u32 {
    let ok = c.failures == 0;
    cortex_m_semihosting::hprintln!(
        "{:<34} {:>4} cases  worst {:>20} e-18  bound {:>20} e-18  {}",
        c.name,
        c.cases,
        c.worst_atto(),
        (c.bound * 1e18) as u64,
        if ok { "ok" } else { "FAIL" }
    );
    u32::from(!ok)
}

/// The panic handler of the no-panic proofs (`nopanic`, `nopanic_estimation`, `nopanic_time`):
/// it refers to a symbol that does not exist, so a firmware links only if no panic is
/// reachable. With the `find-panics` feature it links (a spin loop), so the call sites can be
/// listed.
#[macro_export]
macro_rules! link_time_panic_check {
    () => {
        #[cfg(feature = "find-panics")]
        #[panic_handler]
        fn panic(_: &core::panic::PanicInfo) -> ! {
            // Diagnostic build only (`--features find-panics`): links, so the panic call sites
            // can be listed with `llvm-objdump -d` (see scripts/firmware.sh find-panics).
            loop {
                core::hint::spin_loop();
            }
        }

        #[cfg(not(feature = "find-panics"))]
        #[panic_handler]
        fn panic(_: &core::panic::PanicInfo) -> ! {
            extern "C" {
                // Deliberately undefined: referencing it fails the link.
                fn rot_core_has_a_reachable_panic() -> !;
            }
            // SAFETY: never executes; the build fails first if this handler is reachable at all.
            unsafe { rot_core_has_a_reachable_panic() }
        }
    };
}
