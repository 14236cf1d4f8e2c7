//! The Madgwick and Mahony filters against the reference runs of the `ahrs` package (0.4.0),
//! written by `tests/reference/generate_ahrs.py`: the f64 attitude (and Mahony's bias) along
//! whole runs of 3000 samples, IMU and MARG, two gain settings each, identity and tilted initial
//! states, fixed and jittered sample rates, with the guarded samples (zero gyroscope,
//! accelerometer and magnetometer readings) inside. The f32 path is measured against the f64
//! path on the same readings.

use rot_core::f64 as d;

const INPUTS: &str = include_str!("reference/ahrs_inputs.csv");
const RUNS: &str = include_str!("reference/ahrs_runs.csv");
const ATTITUDES: &str = include_str!("reference/ahrs_attitudes.csv");

/// One sample of a recording.
#[derive(Clone, Copy)]
struct Sample {
    dt: f64,
    gyr: [f64; 3],
    acc: [f64; 3],
    mag: [f64; 3],
}

/// One run: the filter, its mode, recording, gains and initial state.
struct Run {
    filter: String,
    marg: bool,
    recording: usize,
    gains: [f64; 2],
    q0_wxyz: [f64; 4],
    b0: [f64; 3],
}

/// The ahrs state after sample `k` of a run.
struct Expected {
    run: usize,
    k: usize,
    q_wxyz: [f64; 4],
    b: [f64; 3],
}

fn fields(line: &str) -> Vec<&str> {
    line.split(',').collect()
}
fn num(s: &str) -> f64 {
    s.parse().unwrap()
}
fn v3(f: &[&str]) -> [f64; 3] {
    [num(f[0]), num(f[1]), num(f[2])]
}

fn recordings() -> Vec<Vec<Sample>> {
    let mut out: Vec<Vec<Sample>> = Vec::new();
    for line in INPUTS.lines().skip(1) {
        let f = fields(line);
        let r: usize = f[0].parse().unwrap();
        let k: usize = f[1].parse().unwrap();
        if out.len() <= r {
            out.push(Vec::new());
        }
        assert_eq!(out[r].len(), k);
        out[r].push(Sample {
            dt: num(f[2]),
            gyr: v3(&f[3..6]),
            acc: v3(&f[6..9]),
            mag: v3(&f[9..12]),
        });
    }
    out
}

fn runs() -> Vec<Run> {
    RUNS.lines()
        .skip(1)
        .map(|line| {
            let f = fields(line);
            Run {
                filter: f[1].to_string(),
                marg: f[2] == "marg",
                recording: f[3].parse().unwrap(),
                gains: [num(f[4]), num(f[5])],
                q0_wxyz: [num(f[6]), num(f[7]), num(f[8]), num(f[9])],
                b0: v3(&f[10..13]),
            }
        })
        .collect()
}

fn expected() -> Vec<Expected> {
    ATTITUDES
        .lines()
        .skip(1)
        .map(|line| {
            let f = fields(line);
            Expected {
                run: f[0].parse().unwrap(),
                k: f[1].parse().unwrap(),
                q_wxyz: [num(f[2]), num(f[3]), num(f[4]), num(f[5])],
                b: v3(&f[6..9]),
            }
        })
        .collect()
}

/// One filter of either kind and precision, stepped sample by sample.
macro_rules! filter_kind {
    ($name:ident, $p:path, $real:ty) => {
        mod $name {
            use p::{Madgwick, Mahony, Rotation, Vec3};
            use rot_core::FilterStep;
            use $p as p;

            pub enum Filter {
                Madgwick(Madgwick),
                Mahony(Mahony),
            }

            fn v(a: [f64; 3]) -> Vec3 {
                Vec3::new(a[0] as $real, a[1] as $real, a[2] as $real)
            }

            impl Filter {
                pub fn new(run: &super::Run, step: FilterStep) -> Filter {
                    let [w, x, y, z] = run.q0_wxyz;
                    let q0 = Rotation::from_wxyz(w as $real, x as $real, y as $real, z as $real)
                        .unwrap();
                    match run.filter.as_str() {
                        "madgwick" => Filter::Madgwick(
                            Madgwick::new(run.gains[0] as $real)
                                .unwrap()
                                .with_attitude(q0)
                                .with_step(step),
                        ),
                        _ => Filter::Mahony(
                            Mahony::new(run.gains[0] as $real, run.gains[1] as $real)
                                .unwrap()
                                .with_attitude(q0)
                                .with_bias(v(run.b0))
                                .with_step(step),
                        ),
                    }
                }

                /// One update; the attitude `[w, x, y, z]` and the bias (0 for Madgwick), in f64.
                pub fn update(&mut self, s: &super::Sample, marg: bool) -> ([f64; 4], [f64; 3]) {
                    let (g, a, m, dt) = (v(s.gyr), v(s.acc), v(s.mag), s.dt as $real);
                    let (q, b) = match self {
                        Filter::Madgwick(f) => {
                            let q = if marg {
                                f.update_marg(g, a, m, dt)
                            } else {
                                f.update(g, a, dt)
                            };
                            (q.unwrap(), Vec3::ZERO)
                        }
                        Filter::Mahony(f) => {
                            let q = if marg {
                                f.update_marg(g, a, m, dt)
                            } else {
                                f.update(g, a, dt)
                            };
                            (q.unwrap(), f.bias())
                        }
                    };
                    let q = q.to_wxyz();
                    (
                        [q[0] as f64, q[1] as f64, q[2] as f64, q[3] as f64],
                        [b.x as f64, b.y as f64, b.z as f64],
                    )
                }
            }
        }
    };
}
filter_kind!(single, rot_core::f32, f32);
filter_kind!(double, rot_core::f64, f64);

fn rotation(q: [f64; 4]) -> d::Rotation {
    d::Rotation::from_wxyz(q[0], q[1], q[2], q[3]).unwrap()
}
fn max_abs_diff<const N: usize>(a: [f64; N], b: [f64; N]) -> f64 {
    a.iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The worst differences of rot's f64 filters from ahrs, per run: (largest quaternion component
/// difference, largest rotation angle between them, largest bias component difference).
fn worst_against_ahrs() -> Vec<(f64, f64, f64)> {
    let recs = recordings();
    let all = expected();
    runs()
        .iter()
        .enumerate()
        .map(|(i, run)| {
            let rec = &recs[run.recording];
            let mut f = double::Filter::new(run, rot_core::FilterStep::FirstOrder);
            let mut states = Vec::with_capacity(rec.len());
            for s in rec {
                states.push(f.update(s, run.marg));
            }
            let mut worst = (0.0f64, 0.0f64, 0.0f64);
            let mut checked = 0;
            for e in all.iter().filter(|e| e.run == i) {
                let (q, b) = states[e.k];
                worst.0 = worst.0.max(max_abs_diff(q, e.q_wxyz));
                worst.1 = worst.1.max(rotation(q).angle_to(rotation(e.q_wxyz)));
                worst.2 = worst.2.max(max_abs_diff(b, e.b));
                checked += 1;
            }
            assert!(checked > 700, "run {i}: only {checked} reference attitudes");
            worst
        })
        .collect()
}

#[test]
fn f64_filters_agree_with_ahrs_along_whole_runs() {
    let worst = worst_against_ahrs();
    let mut overall = (0.0f64, 0.0f64, 0.0f64);
    for (i, (run, w)) in runs().iter().zip(&worst).enumerate() {
        println!(
            "measured ahrs run {i} ({} {}, gains {:?}): worst |q - q_ahrs| {:.1e}, angle {:.1e} rad, bias {:.1e} rad/s",
            run.filter,
            if run.marg { "MARG" } else { "IMU" },
            run.gains,
            w.0,
            w.1,
            w.2
        );
        overall = (overall.0.max(w.0), overall.1.max(w.1), overall.2.max(w.2));
    }
    println!(
        "measured ahrs worst over all runs: |q - q_ahrs| {:.1e}, angle {:.1e} rad, bias {:.1e} rad/s",
        overall.0, overall.1, overall.2
    );
    // Measured 1.8e-14 rad, 7.4e-15 per component, 3.2e-15 rad/s in the bias (the bounds are
    // twice the first version's 1.5e-14, 6.1e-15, 2.5e-15): rounding-level agreement.
    assert!(
        overall.0 < 1.2e-14,
        "quaternion components: {:e}",
        overall.0
    );
    assert!(overall.1 < 3e-14, "angle: {:e}", overall.1);
    assert!(overall.2 < 5e-15, "bias: {:e}", overall.2);
}

/// The f32 filters against the f64 filters on the same readings (rounded to f32), along the
/// same runs, both steps: the rounding of f32 arithmetic, which the filters' corrections keep
/// from growing along the run.
#[test]
fn f32_filters_track_the_f64_path() {
    let recs = recordings();
    let mut overall = 0.0f64;
    for step in [
        rot_core::FilterStep::FirstOrder,
        rot_core::FilterStep::Exact,
    ] {
        let mut worst_step = 0.0f64;
        for run in runs() {
            let rec = &recs[run.recording];
            let mut hi = double::Filter::new(&run, step);
            let mut lo = single::Filter::new(&run, step);
            let mut worst = 0.0f64;
            for s in rec {
                // The f64 path on the f32-rounded readings, so only the arithmetic differs.
                let r = |a: [f64; 3]| a.map(|x| x as f32 as f64);
                let s32 = Sample {
                    dt: s.dt as f32 as f64,
                    gyr: r(s.gyr),
                    acc: r(s.acc),
                    mag: r(s.mag),
                };
                let (qh, _) = hi.update(&s32, run.marg);
                let (ql, _) = lo.update(&s32, run.marg);
                worst = worst.max(rotation(qh).angle_to(rotation(ql)));
            }
            worst_step = worst_step.max(worst);
        }
        println!("measured f32 against f64 ({step:?}): worst angle {worst_step:.1e} rad");
        overall = overall.max(worst_step);
    }
    // Measured 4.0e-6 (first order) and 8.1e-6 rad (exact) over 3000-sample runs.
    assert!(overall < 1.2e-5, "f32 against f64: {overall:e}");
}

/// The exact step is a documented deviation from the reference: how far it takes the filters
/// from ahrs' first-order runs (the first-order step's truncation, which the corrections keep
/// bounded).
#[test]
fn exact_step_deviates_from_ahrs_by_the_first_order_truncation() {
    let recs = recordings();
    let all = expected();
    let mut worst = 0.0f64;
    for (i, run) in runs().iter().enumerate() {
        let mut f = double::Filter::new(run, rot_core::FilterStep::Exact);
        let states: Vec<_> = recs[run.recording]
            .iter()
            .map(|s| f.update(s, run.marg))
            .collect();
        for e in all.iter().filter(|e| e.run == i) {
            worst = worst.max(rotation(states[e.k].0).angle_to(rotation(e.q_wxyz)));
        }
    }
    println!("measured ahrs against FilterStep::Exact: worst angle {worst:.1e} rad");
    // Measured 6.9e-4 rad: a real difference (the step is not the reference's), kept small.
    assert!(worst > 1e-4 && worst < 1e-3, "{worst:e}");
}
