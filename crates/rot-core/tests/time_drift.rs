//! Drift of the gyroscope integrators, measured on a coning motion whose attitude is known in
//! closed form (derivation: `docs/derivations.md#a-coning-motion-in-closed-form`):
//!
//! `q(t) = (sin(β/2)·(cos Ωt, sin Ωt, 0), cos(β/2))`, the rotation by `β` about an axis that
//! turns in the x-y plane at `Ω`, with body rate
//! `ω(t) = Ω·(−sin β sin Ωt, sin β cos Ωt, cos β − 1)` and delta angles the exact integrals of
//! `ω` over each sample interval.
//!
//! Every method (and the first-order `q += q̇·dt; normalise` that the documentation shows as
//! what not to do) integrates the same samples from `q(0)`; the error is the angle between the
//! integrated and the exact attitude, at the end and the worst along the way, in f64 and f32.
//! The default run takes 10⁵ steps at 1 kHz; the 10⁶-step table of the documentation is
//! `cargo test --release -p rot-core --test time_drift -- --ignored --nocapture`.
//!
//! Two kinds of assertion, so that a wrong formula fails: each measured error is within a
//! factor 1.25 of the value in the documented table (measured once with this test), and the
//! order of each method (the worst-error ratio between 50 Hz and 100 Hz sampling) is the stated
//! one: over 2 s for the first-order methods (whose error is mostly a lag of half a step), over
//! 100 s for the others (a steady drift).

use rot_core::{DeltaAngleMethod, RateFrame, RateMethod};

/// Coning half-cone angle β and angular frequency Ω of the axis.
const BETA: f64 = 0.1;
const OMEGA: f64 = 2.0 * core::f64::consts::PI * 2.0;

/// The exact attitude at `t` as `[x, y, z, w]`.
fn exact(t: f64) -> [f64; 4] {
    let (s, c) = (0.5 * BETA).sin_cos();
    let (so, co) = (OMEGA * t).sin_cos();
    [s * co, s * so, 0.0, c]
}

/// The exact body rate at `t`.
fn rate(t: f64) -> [f64; 3] {
    let (sb, cb) = BETA.sin_cos();
    let (so, co) = (OMEGA * t).sin_cos();
    [-OMEGA * sb * so, OMEGA * sb * co, OMEGA * (cb - 1.0)]
}

/// The exact delta angle `∫ω` over `[t0, t1]`, with the differences of cosines and sines
/// written as products (no cancellation).
fn delta(t0: f64, t1: f64) -> [f64; 3] {
    let (sb, cb) = BETA.sin_cos();
    let m = 0.5 * OMEGA * (t0 + t1);
    let s = (0.5 * OMEGA * (t1 - t0)).sin();
    // ∫ −Ω sinβ sin Ωt = sinβ (cos Ωt1 − cos Ωt0) = −2 sinβ sin m sin s
    // ∫  Ω sinβ cos Ωt = sinβ (sin Ωt1 − sin Ωt0) =  2 sinβ cos m sin s
    [
        -2.0 * sb * m.sin() * s,
        2.0 * sb * m.cos() * s,
        OMEGA * (cb - 1.0) * (t1 - t0),
    ]
}

/// The angle between two attitudes `[x, y, z, w]`, in f64.
fn angle(a: [f64; 4], b: [f64; 4]) -> f64 {
    let qa = rot_core::f64::Rotation::from_xyzw(a[0], a[1], a[2], a[3]).unwrap();
    let qb = rot_core::f64::Rotation::from_xyzw(b[0], b[1], b[2], b[3]).unwrap();
    qa.angle_to(qb)
}

/// The methods of the table, in its order.
const METHODS: [&str; 5] = [
    "first order q += q̇·dt; normalise (rate samples)",
    "exact step, zero-order hold (rate samples)",
    "exact step, second order (rate samples)",
    "exact step, uncorrected (delta angles)",
    "exact step, coning correction (delta angles)",
];

macro_rules! drift {
    ($name:ident, $p:path, $real:ty) => {
        /// Runs every method for `steps` steps of `1/hz` seconds; returns the final and the
        /// worst error of each.
        fn $name(steps: usize, hz: f64) -> [(f64, f64); 5] {
            use p::{DeltaAngleIntegrator, Quat, RateIntegrator, Rotation, Vec3};
            use $p as p;
            type Real = $real;
            let h = 1.0 / hz;
            let q0 = exact(0.0);
            let start =
                Rotation::from_xyzw(q0[0] as Real, q0[1] as Real, q0[2] as Real, q0[3] as Real)
                    .unwrap();
            let v = |a: [f64; 3]| Vec3::new(a[0] as Real, a[1] as Real, a[2] as Real);
            let dt = h as Real;
            let mut naive: Quat = start.to_quat();
            let mut zoh = RateIntegrator::new(start, RateMethod::ZeroOrderHold);
            let mut second = RateIntegrator::new(start, RateMethod::SecondOrder);
            let mut plain = DeltaAngleIntegrator::new(start, DeltaAngleMethod::Uncorrected);
            let mut coning = DeltaAngleIntegrator::new(start, DeltaAngleMethod::Coning);
            second.update(v(rate(0.0)), dt).unwrap();
            let mut out = [(0.0f64, 0.0f64); 5];
            let arr = |q: Quat| [q.x as f64, q.y as f64, q.z as f64, q.w as f64];
            for k in 0..steps {
                let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
                let w0 = v(rate(t0));
                // q += q̇·dt with q̇ = ½ q ω₀, then normalise.
                let qdot = Rotation::from_quat_unchecked(naive).derivative(w0, RateFrame::Body);
                naive = (naive + qdot * dt).normalize();
                zoh.update(w0, dt).unwrap();
                second.update(v(rate(t1)), dt).unwrap();
                let d = v(delta(t0, t1));
                plain.update(d).unwrap();
                coning.update(d).unwrap();
                let want = exact(t1);
                let got = [
                    arr(naive),
                    arr(zoh.attitude().to_quat()),
                    arr(second.attitude().to_quat()),
                    arr(plain.attitude().to_quat()),
                    arr(coning.attitude().to_quat()),
                ];
                for (o, g) in out.iter_mut().zip(got) {
                    let e = angle(g, want);
                    *o = (e, o.1.max(e));
                }
            }
            out
        }
    };
}
drift!(drift_f64, rot_core::f64, f64);
drift!(drift_f32, rot_core, f32);

fn print(title: &str, r: &[(f64, f64); 5]) {
    eprintln!("{title}");
    eprintln!("| method | final error (rad) | worst error (rad) |");
    eprintln!("|---|---|---|");
    for (m, (f, w)) in METHODS.iter().zip(r) {
        eprintln!("| {m} | {f:.2e} | {w:.2e} |");
    }
}

/// Each measured (final, worst) error within a factor 1.25 of the documented one.
fn check(measured: &[(f64, f64); 5], documented: &[(f64, f64); 5]) {
    for ((m, d), name) in measured.iter().zip(documented).zip(METHODS) {
        for (got, want) in [(m.0, d.0), (m.1, d.1)] {
            assert!(
                got <= 1.25 * want && got >= want / 1.25,
                "{name}: measured {got:.3e}, documented {want:.3e}"
            );
        }
    }
}

/// The documented tables (`docs/derivations.md#gyro-drift-on-a-coning-motion`): (final, worst)
/// per method, in the order of [`METHODS`].
const F64_1E5: [(f64, f64); 5] = [
    (8.32e-5, 1.26e-3),
    (8.24e-5, 1.26e-3),
    (1.65e-4, 1.65e-4),
    (1.65e-4, 1.65e-4),
    (6.85e-9, 6.85e-9),
];
const F32_1E5: [(f64, f64); 5] = [
    (8.30e-5, 1.26e-3),
    (8.47e-5, 1.26e-3),
    (1.64e-4, 1.64e-4),
    (1.65e-4, 1.65e-4),
    (1.64e-6, 1.68e-6),
];
const F64_1E6: [(f64, f64); 5] = [
    (8.32e-4, 1.51e-3),
    (8.24e-4, 1.50e-3),
    (1.65e-3, 1.65e-3),
    (1.65e-3, 1.65e-3),
    (5.37e-8, 5.37e-8),
];
const F32_1E6: [(f64, f64); 5] = [
    (8.32e-4, 1.52e-3),
    (8.27e-4, 1.55e-3),
    (1.65e-3, 1.65e-3),
    (1.66e-3, 1.66e-3),
    (4.78e-6, 4.79e-6),
];

#[test]
fn drift_on_coning_motion_1e5_steps_at_1khz() {
    let f64_errors = drift_f64(100_000, 1000.0);
    print("measured drift, 1e5 steps at 1 kHz, f64", &f64_errors);
    let f32_errors = drift_f32(100_000, 1000.0);
    print("measured drift, 1e5 steps at 1 kHz, f32", &f32_errors);
    check(&f64_errors, &F64_1E5);
    check(&f32_errors, &F32_1E5);
}

#[test]
#[ignore = "10⁶ steps: run with --release -- --ignored"]
fn drift_on_coning_motion_1e6_steps_at_1khz() {
    let f64_errors = drift_f64(1_000_000, 1000.0);
    print("measured drift, 1e6 steps at 1 kHz, f64", &f64_errors);
    let f32_errors = drift_f32(1_000_000, 1000.0);
    print("measured drift, 1e6 steps at 1 kHz, f32", &f32_errors);
    check(&f64_errors, &F64_1E6);
    check(&f32_errors, &F32_1E6);
}

#[test]
fn integrators_have_their_stated_orders() {
    // (span in seconds, expected order): the stated orders of `RateMethod` and
    // `DeltaAngleMethod`; the coning correction is third order in general and fourth on this
    // pure coning motion.
    let expected = [
        (2.0, 1.0),
        (2.0, 1.0),
        (100.0, 2.0),
        (100.0, 2.0),
        (100.0, 4.0),
    ];
    for (i, (name, (span, order))) in METHODS.iter().zip(expected).enumerate() {
        let coarse = drift_f64((span * 50.0) as usize, 50.0)[i];
        let fine = drift_f64((span * 100.0) as usize, 100.0)[i];
        let p = (coarse.1 / fine.1).log2();
        eprintln!(
            "measured order {name}: {p:.3} ({:.3e} → {:.3e})",
            coarse.1, fine.1
        );
        assert!(
            (p - order).abs() <= 0.1,
            "{name}: order {p:.3}, stated {order}"
        );
    }
}
