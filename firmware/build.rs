//! Picks the board's memory map and computes the expected values the self-test checks.
//!
//! The expected values come from rot-core on the host in f64 with std maths (itself checked
//! against scipy's reference vectors in rot-core's tests); the firmware recomputes them on the
//! target (f32 and soft-float f64, libm maths) and compares.

use std::fmt::Write as _;
use std::{env, fs, path::PathBuf};

use rot_core::f64::{RateIntegrator, RigidTransform, Rotation, RotationSpline, SegmentCoeffs};
use rot_core::glam::DVec3;
use rot_core::{Attitude, Axes, Convention, RateFrame, RateMethod};

/// Small deterministic generator (64-bit LCG), so the cases are the same on every build.
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn angle(&mut self) -> f64 {
        (self.next() * 2.0 - 1.0) * std::f64::consts::PI
    }
}

fn arr(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
    format!("[{}]", items.join(", "))
}

fn main() {
    let out = PathBuf::from(env::var("OUT_DIR").unwrap());
    let target = env::var("TARGET").unwrap_or_default();
    let board = if target.starts_with("thumbv6m") {
        "microbit"
    } else if target.starts_with("thumbv7m") {
        "lm3s6965evb"
    } else {
        "mps2-an386"
    };
    let memory = PathBuf::from(format!("boards/{board}/memory.x"));
    fs::copy(&memory, out.join("memory.x")).expect("board memory.x");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rerun-if-changed=boards");
    println!("cargo:rerun-if-changed=build.rs");

    let mut rng = Lcg(0x5eed_2026_1213);
    let mut s = String::new();
    let half_pi = std::f64::consts::FRAC_PI_2;

    // Euler cases: several conventions, random angles plus angles a hair from and at gimbal lock.
    s.push_str("pub const EULER: &[EulerCase] = &[\n");
    for text in ["ZYX", "XYZ", "zyx", "yxz", "ZXZ", "zxz", "YZY", "xyx"] {
        let conv: Convention = text.parse().unwrap();
        let lock_mid = if conv.is_proper() { 0.0 } else { half_pi };
        let mut cases: Vec<[f64; 3]> = (0..6)
            .map(|_| [rng.angle(), rng.angle() * 0.5, rng.angle()])
            .collect();
        if conv.is_proper() {
            for c in &mut cases {
                c[1] = c[1].abs() * 2.0;
            }
        }
        for off in [0.0, 1e-7, 1e-5, 1e-3] {
            cases.push([rng.angle(), lock_mid - off, rng.angle()]);
            cases.push([rng.angle(), -lock_mid + off, rng.angle()]);
        }
        for angles in cases {
            // Inputs exactly representable in f32, so both precisions see the same numbers.
            let angles = angles.map(|a| a as f32 as f64);
            let q = Rotation::from_euler(conv, angles).unwrap().to_xyzw();
            writeln!(
                s,
                "    EulerCase {{ conv: {text:?}, angles: {}, quat: {} }},",
                arr(&angles),
                arr(&q)
            )
            .unwrap();
        }
    }
    s.push_str("];\n");

    // Rotations: random, near identity, near half turns; their matrix, rotation vector, axis-angle.
    s.push_str("pub const ROTS: &[RotCase] = &[\n");
    let mut rots = Vec::new();
    for _ in 0..12 {
        let v = DVec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5);
        rots.push(Rotation::from_axis_angle(v, rng.next() * std::f64::consts::PI).unwrap());
    }
    for angle in [
        1e-8,
        1e-4,
        std::f64::consts::PI - 1e-6,
        std::f64::consts::PI,
    ] {
        let v = DVec3::new(rng.next(), rng.next() - 0.5, 0.3);
        rots.push(Rotation::from_axis_angle(v, angle).unwrap());
    }
    let rots: Vec<Rotation> = rots
        .iter()
        .map(|r| {
            let [x, y, z, w] = r.to_xyzw().map(|c| c as f32 as f64);
            Rotation::from_xyzw(x, y, z, w).unwrap()
        })
        .collect();
    for r in &rots {
        let rows = r.to_rows();
        let (axis, angle) = r.to_axis_angle();
        writeln!(
            s,
            "    RotCase {{ quat: {}, rows: [{}, {}, {}], rotvec: {}, axis: {}, angle: {angle:?} }},",
            arr(&r.to_xyzw()),
            arr(&rows[0]),
            arr(&rows[1]),
            arr(&rows[2]),
            arr(&r.to_rotvec().to_array()),
            arr(&axis.to_array()),
        )
        .unwrap();
    }
    s.push_str("];\n");

    // Slerp: pairs (random, close, near-antipodal) at several t.
    s.push_str("pub const SLERP: &[SlerpCase] = &[\n");
    for (i, a) in rots.iter().enumerate() {
        let b = rots[(i * 7 + 3) % rots.len()];
        let f32_exact = |r: Rotation| {
            let [x, y, z, w] = r.to_xyzw().map(|c| c as f32 as f64);
            Rotation::from_xyzw(x, y, z, w).unwrap()
        };
        let close = f32_exact(*a * Rotation::from_rotation_x(1e-6));
        let anti = f32_exact(-(*a * Rotation::from_rotation_y(1e-4)));
        for (bb, t) in [
            (b, 0.3),
            (b, 0.75),
            (close, 0.5),
            (anti, 0.4),
            (b, 0.0),
            (b, 1.0),
        ] {
            let q = a.slerp(bb, t).to_xyzw();
            writeln!(
                s,
                "    SlerpCase {{ a: {}, b: {}, t: {t:?}, quat: {} }},",
                arr(&a.to_xyzw()),
                arr(&bb.to_xyzw()),
                arr(&q)
            )
            .unwrap();
        }
    }
    s.push_str("];\n");

    // Squad: consecutive keys of the rotations above, helpers from their neighbours.
    s.push_str("pub const SQUAD: &[SquadCase] = &[\n");
    for w in rots.windows(4).step_by(3) {
        let (k0, k1, k2, k3) = (w[0], w[1], w[2], w[3]);
        let s1 = Rotation::squad_intermediate(k0, k1, k2);
        let s2 = Rotation::squad_intermediate(k1, k2, k3);
        for t in [0.0, 0.25, 0.5, 0.9, 1.0] {
            let q = k1.squad(s1, s2, k2, t).to_xyzw();
            writeln!(
                s,
                "    SquadCase {{ keys: [{}, {}, {}, {}], t: {t:?}, quat: {} }},",
                arr(&k0.to_xyzw()),
                arr(&k1.to_xyzw()),
                arr(&k2.to_xyzw()),
                arr(&k3.to_xyzw()),
                arr(&q)
            )
            .unwrap();
        }
    }
    s.push_str("];\n");

    // Frames: each rotation above as a PX4 attitude (FRD body in NED world) re-expressed for
    // ROS (FLU body in ENU world), and as an operator in ENU axes re-expressed in Unity's. Plus
    // PX4 yaw-pitch-roll attitudes (yaw 90°: nose east, which is ROS's yaw 0).
    let px4_to_ros = Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU).unwrap();
    let enu_to_unity = Axes::ENU.to(Axes::UNITY);
    let mut frame_rots = rots.clone();
    for ypr in [[half_pi, 0.0, 0.0], [0.5, 0.2, -0.1], [-2.0, 1.2, 3.0]] {
        let r = Rotation::from_yaw_pitch_roll(ypr[0], ypr[1], ypr[2]).unwrap();
        let [x, y, z, w] = r.to_xyzw().map(|c| c as f32 as f64);
        frame_rots.push(Rotation::from_xyzw(x, y, z, w).unwrap());
    }
    s.push_str("pub const FRAMES: &[FrameCase] = &[\n");
    for r in &frame_rots {
        writeln!(
            s,
            "    FrameCase {{ quat: {}, rows: [{}, {}, {}], ned_frd_to_enu_flu: {}, enu_to_unity: {} }},",
            arr(&r.to_xyzw()),
            arr(&r.to_rows()[0]),
            arr(&r.to_rows()[1]),
            arr(&r.to_rows()[2]),
            arr(&r.reexpress(px4_to_ros).to_xyzw()),
            arr(&r.reexpress_operator(enu_to_unity).to_xyzw()),
        )
        .unwrap();
    }
    s.push_str("];\n");

    // Swing-twist: the rotations above about a random axis (not unit) and about z; tiny twists
    // and tiny swings; the axis turned by π (degenerate) and a little less. `conditioned` marks
    // the cases where the twist is well-conditioned (r = √(w² + p²) ≥ 0.1), so that an f32
    // result can be held to the host's value.
    s.push_str("pub const SWING: &[SwingCase] = &[\n");
    let f32_vec = |v: DVec3| DVec3::from_array(v.to_array().map(|c| c as f32 as f64));
    let f32_rot = |r: Rotation| {
        let [x, y, z, w] = r.to_xyzw().map(|c| c as f32 as f64);
        Rotation::from_xyzw(x, y, z, w).unwrap()
    };
    let mut swing_cases: Vec<(Rotation, DVec3)> = Vec::new();
    for r in &rots {
        let n = DVec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * 3.0;
        swing_cases.push((*r, f32_vec(n)));
        swing_cases.push((*r, DVec3::Z));
    }
    for tiny in [1e-30, 1e-12, 1e-6] {
        let big = rng.angle();
        // A tiny twist under a big swing, a big twist under a tiny swing.
        let a = Rotation::from_rotation_x(big) * Rotation::from_rotation_z(tiny);
        let b = Rotation::from_rotation_x(tiny) * Rotation::from_rotation_z(big);
        swing_cases.push((f32_rot(a), DVec3::Z));
        swing_cases.push((f32_rot(b), DVec3::Z));
    }
    // The axis turned by exactly π (degenerate: w = p = 0), and by π − 2e-3 (r = 1e-3).
    swing_cases.push((Rotation::from_xyzw(1.0, 0.0, 0.0, 0.0).unwrap(), DVec3::Z));
    let near =
        Rotation::from_rotation_x(std::f64::consts::PI - 2e-3) * Rotation::from_rotation_z(0.4);
    swing_cases.push((f32_rot(near), DVec3::Z));
    for (r, n) in swing_cases {
        let st = r.swing_twist(n).unwrap();
        let ts = r.twist_swing(n).unwrap();
        let [x, y, z, w] = r.to_xyzw();
        let unit = n.normalize();
        let p = DVec3::new(x, y, z).dot(unit);
        let conditioned = (w * w + p * p).sqrt() >= 0.1;
        writeln!(
            s,
            "    SwingCase {{ quat: {}, axis: {}, swing_twist: {}, twist_swing: {}, twist: {}, \
             twist_angle: {:?}, degenerate: {}, conditioned: {conditioned} }},",
            arr(&r.to_xyzw()),
            arr(&n.to_array()),
            arr(&st.swing.to_xyzw()),
            arr(&ts.swing.to_xyzw()),
            arr(&st.twist.to_xyzw()),
            st.twist_angle,
            st.degenerate,
        )
        .unwrap();
    }
    s.push_str("];\n");

    // Rigid transforms: the rotations above (f32-exact quaternions, taken as the target takes
    // them) with translations from 1e-3 to 1e3 (f32-exact), composed, inverted and applied to a
    // point, by the host in f64.
    s.push_str("pub const RIGID: &[RigidCase] = &[\n");
    let f32_pose = |r: Rotation, t: DVec3| -> [f64; 7] {
        let [x, y, z, w] = r.to_xyzw().map(|c| c as f32 as f64);
        let t = t.to_array().map(|c| c as f32 as f64);
        [t[0], t[1], t[2], x, y, z, w]
    };
    for (i, r) in rots.iter().enumerate() {
        let scale = 10f64.powf(-3.0 + 6.0 * rng.next());
        let v = |rng: &mut Lcg, s: f64| {
            DVec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * s
        };
        let a = f32_pose(*r, v(&mut rng, scale));
        let b = f32_pose(rots[(i * 7 + 3) % rots.len()], v(&mut rng, 10.0));
        let point = v(&mut rng, 20.0).to_array().map(|c| c as f32 as f64);
        let (ta, tb) = (
            RigidTransform::from_pose_xyzw(a).unwrap(),
            RigidTransform::from_pose_xyzw(b).unwrap(),
        );
        writeln!(
            s,
            "    RigidCase {{ a: {}, b: {}, point: {}, compose: {}, inverse: {}, apply: {} }},",
            arr(&a),
            arr(&b),
            arr(&point),
            arr(&(ta * tb).to_pose_xyzw()),
            arr(&ta.inverse().to_pose_xyzw()),
            arr(&ta.transform_point(DVec3::from_array(point)).to_array()),
        )
        .unwrap();
    }
    s.push_str("];\n");

    // Time: the exact step for a constant rate in both frames (|ω dt| from tiny to several
    // turns), and the angular velocity back from the two attitudes (|ω dt| below π).
    s.push_str("pub const STEPS: &[StepCase] = &[\n");
    for (i, r) in rots.iter().enumerate() {
        let scale = [1e-6, 0.3, 2.0, 9.0][i % 4];
        let omega =
            f32_vec(DVec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * scale);
        let dt = (0.01 + rng.next() * 0.5) as f32 as f64;
        let body = r.integrate(omega, dt, RateFrame::Body).unwrap();
        let world = r.integrate(omega, dt, RateFrame::World).unwrap();
        // The angular velocity between `r` and an f32-exact end attitude a relative turn of
        // less than π away.
        let other = f32_rot(
            Rotation::from_rotvec(omega.normalize_or_zero() * (rng.next() * 3.0)).unwrap() * *r,
        );
        let w_body = Rotation::angular_velocity(*r, other, dt, RateFrame::Body).unwrap();
        let w_world = Rotation::angular_velocity(*r, other, dt, RateFrame::World).unwrap();
        writeln!(
            s,
            "    StepCase {{ quat: {}, omega: {}, dt: {dt:?}, body: {}, world: {}, other: {}, \
             rate_body: {}, rate_world: {} }},",
            arr(&r.to_xyzw()),
            arr(&omega.to_array()),
            arr(&body.to_xyzw()),
            arr(&world.to_xyzw()),
            arr(&other.to_xyzw()),
            arr(&w_body.to_array()),
            arr(&w_world.to_array()),
        )
        .unwrap();
    }
    s.push_str("];\n");

    // A gyroscope stream: 40 body-rate samples 10 ms apart of a rate that turns and grows
    // (f32-exact), integrated sample by sample from the first rotation above, by each method.
    s.push_str("pub const GYRO_RATES: &[[f64; 3]] = &[\n");
    let mut rates = Vec::new();
    for k in 0..40 {
        let t = k as f64 * 0.01;
        let w = f32_vec(DVec3::new(
            3.0 * (5.0 * t).cos(),
            3.0 * (5.0 * t).sin(),
            0.5 + 4.0 * t,
        ));
        writeln!(s, "    {},", arr(&w.to_array())).unwrap();
        rates.push(w);
    }
    s.push_str("];\n");
    let start = rots[0];
    for (name, method) in [
        ("GYRO_ZERO_ORDER_HOLD", RateMethod::ZeroOrderHold),
        ("GYRO_SECOND_ORDER", RateMethod::SecondOrder),
    ] {
        let mut imu = RateIntegrator::new(start, method);
        let mut last = start;
        for w in &rates {
            last = imu.update(*w, 0.01).unwrap();
        }
        writeln!(s, "pub const {name}: [f64; 4] = {};", arr(&last.to_xyzw())).unwrap();
    }
    writeln!(
        s,
        "pub const GYRO_START: [f64; 4] = {};",
        arr(&start.to_xyzw())
    )
    .unwrap();

    // The C2 rotation spline through 6 keys at uneven times (keys and times f32-exact),
    // sampled inside, at the keys and beyond both ends (extrapolated): rotation, body rate and acceleration.
    let spline_times: Vec<f64> = [0.0, 0.375, 1.125, 1.5, 2.625, 3.0].to_vec();
    let spline_keys: Vec<Rotation> = rots[1..7].to_vec();
    let mut storage = [SegmentCoeffs::ZERO; 5];
    let spline = RotationSpline::new(&spline_times, &spline_keys, &mut storage).unwrap();
    writeln!(
        s,
        "pub const SPLINE_TIMES: [f64; 6] = {};",
        arr(&spline_times)
    )
    .unwrap();
    s.push_str("pub const SPLINE_KEYS: [[f64; 4]; 6] = [\n");
    for k in &spline_keys {
        writeln!(s, "    {},", arr(&k.to_xyzw())).unwrap();
    }
    s.push_str("];\n");
    s.push_str("pub const SPLINE: &[SplineCase] = &[\n");
    for t in [
        -0.25, 0.0, 0.125, 0.375, 0.75, 1.125, 1.3125, 2.0, 2.625, 2.9375, 3.0, 3.25,
    ] {
        let st = spline.state(t);
        writeln!(
            s,
            "    SplineCase {{ t: {t:?}, quat: {}, rate: {}, acceleration: {} }},",
            arr(&st.rotation.to_xyzw()),
            arr(&st.rate.to_array()),
            arr(&st.acceleration.to_array()),
        )
        .unwrap();
    }
    s.push_str("];\n");

    fs::write(out.join("expected.rs"), s).unwrap();
}
