//! The Madgwick and Mahony filters against a known truth: a synthetic IMU (a smooth body-rate
//! trajectory, its attitude by fine exact integration, the ideal gyroscope, accelerometer
//! (specific force, with a small linear acceleration) and magnetometer readings, then the same
//! with deterministic white noise and a constant gyroscope bias). Prints and asserts the
//! attitude error over time for both filters, IMU and MARG, both steps.
//!
//! `cargo test -p rot-core --test filter_truth -- --nocapture`

mod common;

use common::Rng;
use rot_core::f64::{Madgwick, Mahony, Rotation, Vec3 as DVec3};
use rot_core::{FilterStep, RateFrame};

const RATE_HZ: f64 = 100.0;
const SECONDS: f64 = 120.0;
const SUBSTEPS: usize = 40;
const G: f64 = 9.80665;
/// The world magnetic field, µT: 48 µT, dipping 64° below the horizon, its horizontal part
/// along world +x (Madgwick's world axes: x = magnetic north, y = west, z = up) or along +y
/// (Mahony's: x = east, y = magnetic north, z = up). Each filter is fed the same motion in its
/// own world axes: the same gyroscope and accelerometer readings, the magnetometer readings of
/// its field.
fn field(kind: Kind) -> DVec3 {
    let dip = 64f64.to_radians();
    let (h, v) = (48.0 * dip.cos(), -48.0 * dip.sin());
    match kind {
        Kind::Madgwick => DVec3::new(h, 0.0, v),
        Kind::Mahony => DVec3::new(0.0, h, v),
    }
}
const GYRO_BIAS: DVec3 = DVec3::new(0.01, -0.02, 0.015);
const GYRO_NOISE: f64 = 0.005; // rad/s, per sample
const ACC_NOISE: f64 = 0.05; // m/s²
const MAG_NOISE: f64 = 0.5; // µT

/// The body rate (rad/s) at time `t`: incommensurate sinusoids, up to about 1.5 rad/s.
fn rate(t: f64) -> DVec3 {
    DVec3::new(
        0.9 * (0.7 * t).sin() + 0.3 * (2.3 * t + 0.4).sin(),
        0.7 * (0.5 * t + 1.0).sin() + 0.25 * (1.9 * t).cos(),
        0.5 * (0.3 * t).cos() + 0.4 * (1.3 * t + 2.0).sin(),
    )
}

/// The linear acceleration (world axes, m/s²) at time `t`: the second derivative of a small
/// swaying position (0.3 m, 0.2 m, 0.1 m amplitudes).
fn linear_acceleration(t: f64) -> DVec3 {
    DVec3::new(
        -0.3 * 0.25 * (0.5 * t).sin(),
        -0.2 * 0.49 * (0.7 * t).sin(),
        -0.1 * 0.81 * (0.9 * t).sin(),
    )
}

/// The attitude at the start of the recording.
fn initial() -> Rotation {
    Rotation::from_rotation_z(1.0)
        * Rotation::from_rotation_y(-0.4)
        * Rotation::from_rotation_x(0.5)
}

/// One sample: the readings over the interval that ends at it, and the true attitude there.
#[derive(Clone, Copy)]
struct Sample {
    gyr: DVec3,
    acc: DVec3,
    /// The magnetometer reading in Madgwick's world axes, and in Mahony's.
    mag: [DVec3; 2],
    truth: Rotation,
}

/// The truth at the end of each sample interval, from `initial()` by `substeps` exact steps per
/// interval at the substep's midpoint rate (global error O(h²); the test checks it against twice
/// as many substeps), with the ideal readings: the gyroscope the mean rate over the interval (its
/// midpoint rate), the accelerometer the specific force `Rᵀ(a + g·up)`, the magnetometer `Rᵀ·B`.
fn ideal(substeps: usize) -> Vec<Sample> {
    let dt = 1.0 / RATE_HZ;
    let n = (SECONDS * RATE_HZ) as usize;
    let h = dt / substeps as f64;
    let mut q = initial();
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let t0 = k as f64 * dt;
        for j in 0..substeps {
            q = q
                .integrate(rate(t0 + (j as f64 + 0.5) * h), h, RateFrame::Body)
                .unwrap();
        }
        let t1 = t0 + dt;
        let inv = q.inverse();
        out.push(Sample {
            gyr: rate(t0 + 0.5 * dt),
            acc: inv * (linear_acceleration(t1) + DVec3::new(0.0, 0.0, G)),
            mag: [inv * field(Kind::Madgwick), inv * field(Kind::Mahony)],
            truth: q,
        });
    }
    out
}

/// A standard normal deviate (Box-Muller).
fn normal(rng: &mut Rng) -> f64 {
    let u = 1.0 - rng.unit();
    let v = rng.unit();
    (-2.0 * u.ln()).sqrt() * (core::f64::consts::TAU * v).cos()
}

/// The ideal readings with white noise and the constant gyroscope bias added.
fn noisy(ideal: &[Sample]) -> Vec<Sample> {
    let mut rng = Rng::new(0x5EED_1A25);
    let mut n3 = |s: f64| DVec3::new(normal(&mut rng), normal(&mut rng), normal(&mut rng)) * s;
    ideal
        .iter()
        .map(|s| Sample {
            gyr: s.gyr + GYRO_BIAS + n3(GYRO_NOISE),
            acc: s.acc + n3(ACC_NOISE),
            mag: s.mag.map(|m| m + n3(MAG_NOISE)),
            truth: s.truth,
        })
        .collect()
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Madgwick = 0,
    Mahony = 1,
}

/// The attitude (body → filter world) after every sample, from the identity.
fn estimates(kind: Kind, marg: bool, step: FilterStep, data: &[Sample]) -> Vec<Rotation> {
    let dt = 1.0 / RATE_HZ;
    let gyr: Vec<DVec3> = data.iter().map(|s| s.gyr).collect();
    let acc: Vec<DVec3> = data.iter().map(|s| s.acc).collect();
    let mag: Vec<DVec3> = data.iter().map(|s| s.mag[kind as usize]).collect();
    let mag = if marg { Some(&mag[..]) } else { None };
    let mut out = vec![Rotation::IDENTITY; data.len()];
    match kind {
        // ahrs's default gains.
        Kind::Madgwick => Madgwick::new(if marg { 0.041 } else { 0.033 })
            .unwrap()
            .with_step(step)
            .run(&gyr, &acc, mag, dt, &mut out)
            .unwrap(),
        Kind::Mahony => Mahony::new(1.0, 0.3)
            .unwrap()
            .with_step(step)
            .run(&gyr, &acc, mag, dt, &mut out)
            .unwrap(),
    }
    out
}

/// The errors of one run at 1, 10 and 60 s and the worst over 60..120 s: (attitude, tilt), in
/// radians. The attitude error is the angle between the estimate and the truth; the tilt error
/// is the angle between the true and estimated up directions in body axes (heading left out:
/// all an IMU can observe).
fn errors(est: &[Rotation], data: &[Sample]) -> [(f64, f64); 4] {
    let err = |k: usize| {
        let truth = data[k].truth;
        let attitude = est[k].angle_to(truth);
        let up = |r: Rotation| r.inverse() * DVec3::Z;
        let tilt = up(est[k]).angle_between(up(truth));
        (attitude, tilt)
    };
    let at = |s: f64| err((s * RATE_HZ) as usize - 1);
    let start = (60.0 * RATE_HZ) as usize;
    let worst = (start..data.len())
        .map(err)
        .fold((0.0f64, 0.0f64), |a, b| (a.0.max(b.0), a.1.max(b.1)));
    [at(1.0), at(10.0), at(60.0), worst]
}

#[test]
fn fine_truth_integration_is_converged() {
    let a = ideal(SUBSTEPS);
    let b = ideal(2 * SUBSTEPS);
    let worst = a
        .iter()
        .zip(&b)
        .map(|(x, y)| x.truth.angle_to(y.truth))
        .fold(0.0, f64::max);
    println!(
        "measured truth: {SUBSTEPS} against {} substeps: {worst:.1e} rad",
        2 * SUBSTEPS
    );
    // The midpoint steps' O(h²) error: far below every filter error below.
    assert!(worst < 1e-7, "{worst:e}");
}

/// One row of the table: which filter, and the bounds its measured errors must stay under
/// (the quantity asserted is the attitude error for MARG, the tilt error for IMU): at 1, 10,
/// 60 s and the worst over 60..120 s. Each bound is the measured value with a margin of about
/// 30%; the run is deterministic.
struct Row {
    kind: Kind,
    marg: bool,
    step: FilterStep,
    noisy: bool,
    bounds: [f64; 4],
}

#[test]
fn filters_against_the_truth_over_time() {
    use FilterStep::{Exact, FirstOrder};
    use Kind::{Madgwick as Mw, Mahony as Mh};
    let clean = ideal(SUBSTEPS);
    let dirty = noisy(&clean);
    let rows = [
        Row {
            kind: Mw,
            marg: false,
            step: FirstOrder,
            noisy: false,
            bounds: [0.75, 0.04, 0.021, 0.029],
        },
        Row {
            kind: Mw,
            marg: false,
            step: Exact,
            noisy: false,
            bounds: [0.75, 0.04, 0.02, 0.029],
        },
        Row {
            kind: Mw,
            marg: true,
            step: FirstOrder,
            noisy: false,
            bounds: [1.5, 1.05, 0.033, 0.048],
        },
        Row {
            kind: Mw,
            marg: true,
            step: Exact,
            noisy: false,
            bounds: [1.5, 1.05, 0.033, 0.048],
        },
        Row {
            kind: Mh,
            marg: false,
            step: FirstOrder,
            noisy: false,
            bounds: [0.26, 0.046, 0.016, 0.029],
        },
        Row {
            kind: Mh,
            marg: false,
            step: Exact,
            noisy: false,
            bounds: [0.26, 0.046, 0.016, 0.029],
        },
        Row {
            kind: Mh,
            marg: true,
            step: FirstOrder,
            noisy: false,
            bounds: [1.45, 0.8, 0.02, 0.04],
        },
        Row {
            kind: Mh,
            marg: true,
            step: Exact,
            noisy: false,
            bounds: [1.45, 0.8, 0.02, 0.04],
        },
        Row {
            kind: Mw,
            marg: false,
            step: FirstOrder,
            noisy: true,
            bounds: [0.7, 0.016, 0.021, 0.033],
        },
        Row {
            kind: Mw,
            marg: false,
            step: Exact,
            noisy: true,
            bounds: [0.7, 0.016, 0.021, 0.033],
        },
        Row {
            kind: Mw,
            marg: true,
            step: FirstOrder,
            noisy: true,
            bounds: [1.5, 1.15, 0.03, 0.062],
        },
        Row {
            kind: Mw,
            marg: true,
            step: Exact,
            noisy: true,
            bounds: [1.5, 1.15, 0.03, 0.062],
        },
        Row {
            kind: Mh,
            marg: false,
            step: FirstOrder,
            noisy: true,
            bounds: [0.25, 0.05, 0.016, 0.029],
        },
        Row {
            kind: Mh,
            marg: false,
            step: Exact,
            noisy: true,
            bounds: [0.25, 0.05, 0.016, 0.029],
        },
        Row {
            kind: Mh,
            marg: true,
            step: FirstOrder,
            noisy: true,
            bounds: [1.45, 0.83, 0.017, 0.039],
        },
        Row {
            kind: Mh,
            marg: true,
            step: Exact,
            noisy: true,
            bounds: [1.45, 0.83, 0.017, 0.039],
        },
    ];
    println!("| filter | readings | step | error | 1 s | 10 s | 60 s | worst 60–120 s |");
    println!("|---|---|---|---|---|---|---|---|");
    let mut failures = Vec::new();
    for r in &rows {
        let data = if r.noisy { &dirty } else { &clean };
        let est = estimates(r.kind, r.marg, r.step, data);
        let e = errors(&est, data);
        let pick = |x: (f64, f64)| if r.marg { x.0 } else { x.1 };
        let name = format!("{:?} {}", r.kind, if r.marg { "MARG" } else { "IMU" });
        let readings = if r.noisy { "noise + bias" } else { "ideal" };
        let what = if r.marg { "attitude" } else { "tilt" };
        println!(
            "| {name} | {readings} | {:?} | {what} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |",
            r.step,
            pick(e[0]),
            pick(e[1]),
            pick(e[2]),
            pick(e[3])
        );
        for (i, (got, &bound)) in e.map(pick).into_iter().zip(&r.bounds).enumerate() {
            if got.is_nan() || got >= bound {
                failures.push(format!(
                    "{name} {readings} {:?} column {i}: {got:e} >= {bound:e}",
                    r.step
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
