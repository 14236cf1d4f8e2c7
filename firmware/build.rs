//! Picks the board's memory map and computes the expected values the self-test checks.
//!
//! The expected values come from rot-core on the host in f64 with std maths (itself checked
//! against scipy's reference vectors in rot-core's tests); the firmware recomputes them on the
//! target (f32 and soft-float f64, libm maths) and compares.

use std::fmt::Write as _;
use std::{env, fs, path::PathBuf};

use rot_core::f64::{
    Madgwick, Mahony, RateIntegrator, RigidTransform, Rotation, RotationSpline, SegmentCoeffs,
};
use rot_core::glam::{DMat3, DVec3};
use rot_core::{Attitude, Axes, Convention, FilterStep, RateFrame, RateMethod};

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

    estimation(&mut s, &mut rng, &rots);

    fs::write(out.join("expected.rs"), s).unwrap();
}

/// The singular values of `m`, largest first, the last carrying the sign of `det m` (the
/// square roots of the eigenvalues of `mᵀm`, by cyclic Jacobi rotations).
fn singular_values(m: DMat3) -> [f64; 3] {
    let mut a = (m.transpose() * m).to_cols_array_2d();
    for _ in 0..50 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        if off <= 1e-300 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for row in a.iter_mut() {
                let (x, y) = (row[p], row[q]);
                row[p] = c * x - s * y;
                row[q] = s * x + c * y;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = std::array::from_fn(|k| c * rp[k] - s * rq[k]);
            a[q] = std::array::from_fn(|k| s * rp[k] + c * rq[k]);
        }
    }
    let mut sv = [a[0][0], a[1][1], a[2][2]].map(|e| e.max(0.0).sqrt());
    sv.sort_by(|x, y| y.total_cmp(x));
    sv[2] *= m.determinant().signum();
    sv
}

/// A vector of random components in `[-scale/2, scale/2)`.
fn rand_vec(rng: &mut Lcg, scale: f64) -> DVec3 {
    DVec3::new(rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5) * scale
}

/// A float as a Rust literal (`f64::INFINITY` for an infinite weight).
fn lit(x: f64) -> String {
    if x == f64::INFINITY {
        "f64::INFINITY".into()
    } else {
        format!("{x:?}")
    }
}

/// `[f64; 3]` literals of vectors.
fn vecs(v: &[DVec3]) -> String {
    let items: Vec<String> = v.iter().map(|x| arr(&x.to_array())).collect();
    format!("[{}]", items.join(", "))
}

/// Orientation from measurements: `align_vectors`, TRIAD and one update of each filter (IMU and
/// MARG, both steps), and a short recording through each filter. Every input is f32-exact, so
/// that both precisions see the same numbers; the readings are those of a known attitude, made
/// inconsistent on purpose where the filters' corrections must act.
fn estimation(s: &mut String, rng: &mut Lcg, rots: &[Rotation]) {
    let f32_vec = |v: DVec3| DVec3::from_array(v.to_array().map(|c| c as f32 as f64));
    let f32_rot = |r: Rotation| {
        let [x, y, z, w] = r.to_xyzw().map(|c| c as f32 as f64);
        Rotation::from_xyzw(x, y, z, w).unwrap()
    };
    let f32_of = |x: f64| x as f32 as f64;

    // align_vectors: sources turned by a rotation, then disturbed, so the fit is not exact;
    // weights of several sizes, one infinite weight (the primary pair), two pairs, one pair,
    // and two sets nearly collinear (ill-conditioned: `σ₁/(σ₂+σ₃)` of 30 and 200).
    s.push_str("pub const ALIGN: &[AlignCase] = &[\n");
    for (i, r) in rots.iter().take(10).enumerate() {
        let n = [4, 6, 3, 2, 5, 1, 4, 3, 5, 4][i];
        let spread = [4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 1.0, 0.3][i];
        let axis = DVec3::new(2.0, -1.0, 0.5);
        let b: Vec<DVec3> = (0..n)
            .map(|_| {
                let v = rand_vec(rng, spread);
                f32_vec(if spread < 2.0 {
                    axis * (1.0 + rng.next()) + v
                } else {
                    v
                })
            })
            .collect();
        let noise = if spread < 2.0 { 0.05 } else { 0.2 };
        let a: Vec<DVec3> = b
            .iter()
            .map(|v| f32_vec(*r * *v + rand_vec(rng, noise)))
            .collect();
        let weights: Option<Vec<f64>> = match i % 4 {
            0 => None,
            3 if n > 1 => {
                let mut w: Vec<f64> = (0..n).map(|_| f32_of(0.5 + rng.next())).collect();
                w[1] = f64::INFINITY;
                Some(w)
            }
            _ => Some((0..n).map(|_| f32_of(0.1 + 2.0 * rng.next())).collect()),
        };
        let al = Rotation::align_vectors(&a, &b, weights.as_deref()).unwrap();
        let w = |k: usize| weights.as_ref().map_or(1.0, |w| w[k]);
        let primary = (0..n).find(|&k| w(k) == f64::INFINITY);
        // The conditioning of the rotation (rot-core's documented accuracy): `σ₁/(σ₂+σ₃)` of
        // `B = Σ wᵢ aᵢ bᵢᵀ`; with a primary pair, 1 for its exact alignment plus
        // `Σ wᵢ|aᵢ||bᵢ| / hypot(S, C)` for the angle about it; 1 for a single pair.
        let cond = if n == 1 {
            1.0
        } else if let Some(p) = primary {
            let ap = a[p].normalize();
            let first = Rotation::from_rotation_arc(b[p].normalize(), ap).unwrap();
            let (mut sum_s, mut sum_c, mut scale) = (0.0, 0.0, 0.0);
            for k in (0..n).filter(|&k| k != p) {
                let c = first * b[k];
                sum_s += w(k) * c.cross(a[k]).dot(ap);
                sum_c += w(k) * (c.dot(a[k]) - c.dot(ap) * a[k].dot(ap));
                scale += w(k) * a[k].length() * b[k].length();
            }
            1.0 + scale / sum_s.hypot(sum_c)
        } else {
            let mut bm = DMat3::ZERO;
            for k in 0..n {
                bm += DMat3::from_cols(b[k] * a[k].x, b[k] * a[k].y, b[k] * a[k].z).transpose()
                    * w(k);
            }
            let sv = singular_values(bm);
            sv[0] / (sv[1] + sv[2])
        };
        // The RSSD's relative conditioning: the rounding of each residual `dᵢ = aᵢ − R bᵢ`
        // reaches it as `Σ wᵢ |dᵢ| (|aᵢ| + |bᵢ|) / rssd²` (in units of ε); the rotation's error
        // `cond · ε` only at second order (the RSSD is least at the optimum), as
        // `Σ wᵢ |bᵢ|² cond² / rssd²` (in units of ε²).
        let (mut first_order, mut second_order) = (0.0, 0.0);
        for k in (0..n).filter(|&k| Some(k) != primary) {
            let d = a[k] - al.rotation * b[k];
            first_order += w(k) * d.length() * (a[k].length() + b[k].length());
            second_order += w(k) * b[k].length_squared() * cond * cond;
        }
        let rssd_cond = [first_order, second_order].map(|c| c / (al.rssd * al.rssd));
        let w_text = match &weights {
            None => "None".to_string(),
            Some(w) => {
                let items: Vec<String> = w.iter().map(|x| lit(*x)).collect();
                format!("Some(&[{}])", items.join(", "))
            }
        };
        let sens = match al.sensitivity {
            None => "None".to_string(),
            Some(m) => format!("Some({})", arr(&m.to_cols_array())),
        };
        writeln!(
            s,
            "    AlignCase {{ a: &{}, b: &{}, weights: {w_text}, quat: {}, rssd: {:?}, \
             sensitivity: {sens}, cond: {cond:?}, rssd_cond: {} }},",
            vecs(&a),
            vecs(&b),
            arr(&al.rotation.to_xyzw()),
            al.rssd,
            arr(&rssd_cond),
        )
        .unwrap();
    }
    s.push_str("];\n");

    // TRIAD: the readings of a known attitude (body → world) in NED and ENU, a field of
    // inclination 60° (pointing down) with a declination, as the sensors would give them:
    // specific force (+g up at rest), the field in body axes, at any scale.
    let (inc_cos, inc_sin) = (60f64.to_radians().cos(), 60f64.to_radians().sin());
    s.push_str("pub const TRIAD: &[TriadCase] = &[\n");
    for (i, r) in rots.iter().enumerate() {
        let enu = i % 2 == 1;
        let declination = f32_of([0.0, 0.2, -0.35, 1.1][i % 4]);
        let (ds, dc) = declination.sin_cos();
        // Up and the field (north component, east component, down component) in world axes.
        let (up, field) = if enu {
            (DVec3::Z, DVec3::new(inc_cos * ds, inc_cos * dc, -inc_sin))
        } else {
            (
                DVec3::new(0.0, 0.0, -1.0),
                DVec3::new(inc_cos * dc, inc_cos * ds, inc_sin),
            )
        };
        let accel = f32_vec(r.inverse() * (up * 9.80665));
        let mag = f32_vec(r.inverse() * (field * 48.0));
        let world = if enu { Axes::ENU } else { Axes::NED };
        let q = Rotation::from_gravity_and_field(accel, mag, world, declination).unwrap();
        writeln!(
            s,
            "    TriadCase {{ truth: {}, enu: {enu}, declination: {declination:?}, accel: {}, \
             mag: {}, quat: {} }},",
            arr(&r.to_xyzw()),
            arr(&accel.to_array()),
            arr(&mag.to_array()),
            arr(&q.to_xyzw()),
        )
        .unwrap();
    }
    s.push_str("];\n");

    // The filters' own reference: world z up, the field in the x-z plane (its north component
    // along x, pointing down).
    let up = DVec3::Z;
    let field = DVec3::new(inc_cos, 0.0, -inc_sin);
    let (gain, k_p, k_i) = (f32_of(0.1), f32_of(1.0), f32_of(0.3));
    writeln!(s, "pub const MADGWICK_GAIN: f64 = {gain:?};").unwrap();
    writeln!(s, "pub const MAHONY_GAINS: [f64; 2] = [{k_p:?}, {k_i:?}];").unwrap();
    let madgwick = |q: Rotation, step: FilterStep| {
        Madgwick::new(gain)
            .unwrap()
            .with_attitude(q)
            .with_step(step)
    };
    let mahony = |q: Rotation, bias: DVec3, step: FilterStep| {
        Mahony::new(k_p, k_i)
            .unwrap()
            .with_attitude(q)
            .with_bias(bias)
            .with_step(step)
    };

    // One update from a start attitude, of readings of an attitude 0.05–0.3 rad away (so the
    // corrections act), the gyro a fast turn, the bias already non-zero for Mahony.
    s.push_str("pub const FILTER_STEPS: &[FilterCase] = &[\n");
    for (i, r) in rots.iter().take(12).enumerate() {
        let start = f32_rot(*r);
        let off = Rotation::from_rotvec(rand_vec(rng, 0.6)).unwrap();
        let seen = *r * off;
        let gyr = f32_vec(rand_vec(rng, [0.2, 2.0, 8.0][i % 3]));
        let acc = f32_vec(seen.inverse() * (up * 9.80665));
        let mag = f32_vec(seen.inverse() * (field * 48.0));
        let bias = f32_vec(rand_vec(rng, 0.05));
        let dt = f32_of([0.01, 0.002, 0.0125][i % 3]);
        let first = FilterStep::FirstOrder;
        let m_imu = madgwick(start, first).update(gyr, acc, dt).unwrap();
        let m_marg = madgwick(start, first)
            .update_marg(gyr, acc, mag, dt)
            .unwrap();
        let m_exact = madgwick(start, FilterStep::Exact)
            .update_marg(gyr, acc, mag, dt)
            .unwrap();
        let mut h_imu = mahony(start, bias, first);
        let h_imu_q = h_imu.update(gyr, acc, dt).unwrap();
        let mut h_marg = mahony(start, bias, first);
        let h_marg_q = h_marg.update_marg(gyr, acc, mag, dt).unwrap();
        let h_exact = mahony(start, bias, FilterStep::Exact)
            .update_marg(gyr, acc, mag, dt)
            .unwrap();
        writeln!(
            s,
            "    FilterCase {{ start: {}, gyr: {}, acc: {}, mag: {}, bias: {}, dt: {dt:?}, \
             madgwick_imu: {}, madgwick_marg: {}, madgwick_marg_exact: {}, mahony_imu: {}, \
             mahony_imu_bias: {}, mahony_marg: {}, mahony_marg_bias: {}, \
             mahony_marg_exact: {} }},",
            arr(&start.to_xyzw()),
            arr(&gyr.to_array()),
            arr(&acc.to_array()),
            arr(&mag.to_array()),
            arr(&bias.to_array()),
            arr(&m_imu.to_xyzw()),
            arr(&m_marg.to_xyzw()),
            arr(&m_exact.to_xyzw()),
            arr(&h_imu_q.to_xyzw()),
            arr(&h_imu.bias().to_array()),
            arr(&h_marg_q.to_xyzw()),
            arr(&h_marg.bias().to_array()),
            arr(&h_exact.to_xyzw()),
        )
        .unwrap();
    }
    s.push_str("];\n");

    // A recording: 32 samples 10 ms apart of a turning body, its gyro with a bias of 0.02 rad/s
    // and its accelerometer and magnetometer with small errors; each filter started 0.2 rad off.
    let n = 32;
    let dt = f32_of(0.01);
    let mut truth = rots[3];
    let (mut gyr, mut acc, mut mag) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..n {
        let t = k as f64 * dt;
        let w = DVec3::new(1.5 * (3.0 * t).cos(), 0.8, 2.0 * (2.0 * t).sin());
        gyr.push(f32_vec(w + DVec3::new(0.02, -0.02, 0.01)));
        truth = truth.integrate(w, dt, RateFrame::Body).unwrap();
        acc.push(f32_vec(
            truth.inverse() * (up * 9.80665) + rand_vec(rng, 0.05),
        ));
        mag.push(f32_vec(
            truth.inverse() * (field * 48.0) + rand_vec(rng, 0.5),
        ));
    }
    let start = f32_rot(rots[3] * Rotation::from_rotation_y(0.2));
    writeln!(s, "pub const RECORDING_DT: f64 = {dt:?};").unwrap();
    writeln!(
        s,
        "pub const RECORDING_START: [f64; 4] = {};",
        arr(&start.to_xyzw())
    )
    .unwrap();
    writeln!(
        s,
        "pub const RECORDING_GYR: [[f64; 3]; {n}] = {};",
        vecs(&gyr)
    )
    .unwrap();
    writeln!(
        s,
        "pub const RECORDING_ACC: [[f64; 3]; {n}] = {};",
        vecs(&acc)
    )
    .unwrap();
    writeln!(
        s,
        "pub const RECORDING_MAG: [[f64; 3]; {n}] = {};",
        vecs(&mag)
    )
    .unwrap();
    let mut out = vec![Rotation::IDENTITY; n];
    for (name, marg) in [("IMU", false), ("MARG", true)] {
        let mags = marg.then_some(&mag[..]);
        let mut f = madgwick(start, FilterStep::FirstOrder);
        f.run(&gyr, &acc, mags, dt, &mut out).unwrap();
        writeln!(
            s,
            "pub const RECORDING_MADGWICK_{name}: [f64; 4] = {};",
            arr(&out[n - 1].to_xyzw())
        )
        .unwrap();
        let mut h = mahony(start, DVec3::ZERO, FilterStep::FirstOrder);
        h.run(&gyr, &acc, mags, dt, &mut out).unwrap();
        writeln!(
            s,
            "pub const RECORDING_MAHONY_{name}: [f64; 4] = {};",
            arr(&out[n - 1].to_xyzw())
        )
        .unwrap();
        writeln!(
            s,
            "pub const RECORDING_MAHONY_{name}_BIAS: [f64; 3] = {};",
            arr(&h.bias().to_array())
        )
        .unwrap();
    }
}
