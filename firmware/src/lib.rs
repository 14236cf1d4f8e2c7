//! Shared parts of rot's test firmware: the expected values computed on the host (see
//! `build.rs`) and a small worst-case tracker. `no_std`, no heap.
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

// Generated data: exact float literals (some happen to equal π).
#[allow(clippy::approx_constant)]
mod expected {
    use super::{EulerCase, RotCase, SlerpCase, SquadCase};
    include!(concat!(env!("OUT_DIR"), "/expected.rs"));
}
pub use expected::{EULER, ROTS, SLERP, SQUAD};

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
