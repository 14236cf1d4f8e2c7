//! `RotationSpline` against scipy 1.17.1's `RotationSpline`, on the vectors committed in
//! `tests/reference/` (`generate_spline.py` writes them): scipy's algorithm iterated to
//! convergence ("converged"), and scipy as shipped ("stock", 10 iterations or a relative change
//! of 1e-9), to show what scipy's early stop leaves.
//!
//! f64 must agree with the converged spline to 1e-12 rad (rotations) and 1e-10 relative (rates
//! and accelerations, relative to the largest of that case); f32 is measured against the same
//! reference and asserted to its measured bound. Print the tables with
//! `cargo test -p rot-core --test scipy_spline -- --nocapture --test-threads=1`.

use std::collections::BTreeMap;

const KEYS: &str = include_str!("reference/spline_keys.csv");
const EVAL: &str = include_str!("reference/spline_eval.csv");

/// One case: keys (times, quaternions xyzw) and evaluation rows (t, then 20 numbers).
struct Case {
    times: Vec<f64>,
    quats: Vec<[f64; 4]>,
    rows: Vec<(f64, [f64; 20])>,
}

fn parse(s: &str) -> f64 {
    s.parse().unwrap_or_else(|_| panic!("not a number: {s}"))
}

fn cases() -> BTreeMap<usize, Case> {
    let mut out: BTreeMap<usize, Case> = BTreeMap::new();
    for line in KEYS.lines().skip(1).filter(|l| !l.is_empty()) {
        let f: Vec<&str> = line.split(',').collect();
        let c = out.entry(f[0].parse().unwrap()).or_insert(Case {
            times: vec![],
            quats: vec![],
            rows: vec![],
        });
        c.times.push(parse(f[1]));
        c.quats
            .push([parse(f[2]), parse(f[3]), parse(f[4]), parse(f[5])]);
    }
    for line in EVAL.lines().skip(1).filter(|l| !l.is_empty()) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 22);
        let c = out
            .get_mut(&f[0].parse().unwrap())
            .expect("eval row of a known case");
        let mut v = [0.0; 20];
        for (i, x) in v.iter_mut().enumerate() {
            *x = parse(f[2 + i]);
        }
        c.rows.push((parse(f[1]), v));
    }
    assert!(out.len() > 60);
    out
}

fn quat_angle(a: [f64; 4], b: [f64; 4]) -> f64 {
    // Angle of a⁻¹ b, from the quaternion product's vector and scalar parts.
    let qa = rot_core::glam::DQuat::from_array(a).normalize();
    let qb = rot_core::glam::DQuat::from_array(b).normalize();
    let d = qa.conjugate() * qb;
    let v = rot_core::glam::DVec3::new(d.x, d.y, d.z).length();
    2.0 * v.atan2(d.w.abs())
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Worst errors of one precision over every case: rotation (rad), rate and acceleration
/// (relative to the case's largest reference value), against the converged reference, and
/// stock scipy's against it.
macro_rules! measure {
    ($prec:path, $real:ty) => {{
        use $prec as p;
        let mut worst = [0.0f64; 4];
        let mut worst_case = [0usize; 4];
        let mut stock_worst = [0.0f64; 3];
        let mut stock_far = 0;
        let mut table = Vec::new();
        let all = cases();
        for (&id, c) in &all {
            let times: Vec<$real> = c.times.iter().map(|&t| t as $real).collect();
            let keys: Vec<p::Rotation> = c
                .quats
                .iter()
                .map(|q| {
                    p::Rotation::from_xyzw(
                        q[0] as $real,
                        q[1] as $real,
                        q[2] as $real,
                        q[3] as $real,
                    )
                    .unwrap()
                })
                .collect();
            let mut storage =
                vec![p::SegmentCoeffs::ZERO; p::RotationSpline::coeffs_len(keys.len())];
            let s = p::RotationSpline::new(&times, &keys, &mut storage)
                .unwrap_or_else(|e| panic!("case {id}: {e}"));
            let rate_scale = c
                .rows
                .iter()
                .map(|(_, v)| max_abs(&v[4..7]))
                .fold(0.0, f64::max);
            // Accelerations relative to the largest of the case, or to the largest rate squared
            // where that is larger (with two keys the acceleration is 0 but for rounding).
            let acc_scale = c
                .rows
                .iter()
                .map(|(_, v)| max_abs(&v[7..10]))
                .fold(rate_scale * rate_scale, f64::max);
            let mut e = [0.0f64; 4];
            let mut se = [0.0f64; 3];
            for (t, v) in &c.rows {
                let st = s.state(*t as $real);
                let q = st.rotation.to_quat();
                let got_q = [q.x as f64, q.y as f64, q.z as f64, q.w as f64];
                let conv_q = [v[0], v[1], v[2], v[3]];
                let err = quat_angle(got_q, conv_q);
                let (lo, hi) = (c.times[0], c.times[c.times.len() - 1]);
                if *t >= lo && *t <= hi {
                    e[0] = e[0].max(err);
                } else {
                    // Extrapolated: the rotation vector of the end cubic grows as τ³ and its
                    // rounding with it; relative to 1 + |p|.
                    let i = s.segment(*t as $real);
                    let [ca, cb, cc] = s.coeffs()[i].cubic();
                    let tau = *t as $real - times[i];
                    let pv = ((ca * tau + cb) * tau + cc) * tau;
                    e[3] = e[3].max(err / (1.0 + pv.length() as f64));
                }
                let r = [st.rate.x as f64, st.rate.y as f64, st.rate.z as f64];
                let a = [
                    st.acceleration.x as f64,
                    st.acceleration.y as f64,
                    st.acceleration.z as f64,
                ];
                let dr: Vec<f64> = (0..3).map(|i| r[i] - v[4 + i]).collect();
                let da: Vec<f64> = (0..3).map(|i| a[i] - v[7 + i]).collect();
                e[1] = e[1].max(max_abs(&dr) / rate_scale);
                e[2] = e[2].max(max_abs(&da) / acc_scale);
                se[0] = se[0].max(quat_angle([v[10], v[11], v[12], v[13]], conv_q));
                let sr: Vec<f64> = (0..3).map(|i| v[14 + i] - v[4 + i]).collect();
                let sa: Vec<f64> = (0..3).map(|i| v[17 + i] - v[7 + i]).collect();
                se[1] = se[1].max(max_abs(&sr) / rate_scale);
                se[2] = se[2].max(max_abs(&sa) / acc_scale);
            }
            for i in 0..4 {
                if e[i] > worst[i] {
                    worst[i] = e[i];
                    worst_case[i] = id;
                }
            }
            for i in 0..3 {
                stock_worst[i] = stock_worst[i].max(se[i]);
            }
            if se[0] > 1e-6 {
                stock_far += 1;
            }
            table.push((id, keys.len(), s.iterations(), e, se));
        }
        (worst, worst_case, stock_worst, stock_far, table, all.len())
    }};
}

#[test]
fn f64_agrees_with_converged_scipy() {
    let (worst, case, stock, far, table, n) = measure!(rot_core::f64, f64);
    println!(
        "case keys newton | rot-core f64: rotation rad, extrapolated rad/(1+|p|), rate rel, \
         accel rel | stock scipy: rotation rad, rate rel, accel rel"
    );
    for (id, k, it, e, se) in &table {
        println!(
            "{id:4} {k:4} {it:6} | {:9.1e} {:9.1e} {:9.1e} {:9.1e} | {:9.1e} {:9.1e} {:9.1e}",
            e[0], e[3], e[1], e[2], se[0], se[1], se[2]
        );
    }
    println!(
        "measured f64 worst against converged scipy ({n} cases): rotation {:.2e} rad (case {}), \
         extrapolated {:.2e}·(1 + |p|) rad (case {}), rate {:.2e} rel (case {}), acceleration \
         {:.2e} rel (case {})",
        worst[0], case[0], worst[3], case[3], worst[1], case[1], worst[2], case[2]
    );
    println!(
        "measured stock scipy (10 iterations) against converged: rotation {:.2e} rad, rate {:.2e} \
         rel, acceleration {:.2e} rel; {far} of {n} cases more than 1e-6 rad away",
        stock[0], stock[1], stock[2]
    );
    assert!(worst[0] <= 1e-12, "rotation {:e}", worst[0]);
    assert!(worst[3] <= 1e-13, "extrapolated rotation {:e}", worst[3]);
    assert!(worst[1] <= 1e-10, "rate {:e}", worst[1]);
    assert!(worst[2] <= 1e-10, "acceleration {:e}", worst[2]);
}

#[test]
fn f32_against_converged_scipy() {
    let (worst, case, _, _, _, n) = measure!(rot_core, f32);
    println!(
        "measured f32 worst against converged scipy ({n} cases): rotation {:.2e} rad (case {}), \
         extrapolated {:.2e}·(1 + |p|) rad (case {}), rate {:.2e} rel (case {}), acceleration \
         {:.2e} rel (case {})",
        worst[0], case[0], worst[3], case[3], worst[1], case[1], worst[2], case[2]
    );
    // Measured 1.1e-4, 2.1e-5·(1 + |p|), 2.0e-5, 4.2e-6: the keys rounded to f32 and the
    // f32 arithmetic, amplified by the equations on the worst-conditioned cases.
    assert!(worst[0] <= 2e-4, "rotation {:e}", worst[0]);
    assert!(worst[3] <= 4e-5, "extrapolated rotation {:e}", worst[3]);
    assert!(worst[1] <= 4e-5, "rate {:e}", worst[1]);
    assert!(worst[2] <= 7e-6, "acceleration {:e}", worst[2]);
}

/// f32 against rot-core's f64 path on the same inputs (the keys and times rounded to f32):
/// the f32 arithmetic alone, without the rounding of the inputs that the comparison with scipy
/// above includes (the spline's equations amplify a change of the keys).
#[test]
fn f32_against_f64_on_the_same_input() {
    let mut worst = [0.0f64; 4];
    let mut worst_case = [0usize; 4];
    for (&id, c) in &cases() {
        let t32: Vec<f32> = c.times.iter().map(|&t| t as f32).collect();
        let k32: Vec<rot_core::Rotation> = c
            .quats
            .iter()
            .map(|q| {
                rot_core::Rotation::from_xyzw(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32)
                    .unwrap()
            })
            .collect();
        let t64: Vec<f64> = t32.iter().map(|&t| t as f64).collect();
        let k64: Vec<rot_core::f64::Rotation> = k32
            .iter()
            .map(|k| {
                let q = k.to_quat();
                rot_core::f64::Rotation::from_xyzw(q.x as f64, q.y as f64, q.z as f64, q.w as f64)
                    .unwrap()
            })
            .collect();
        let mut s32 = vec![rot_core::SegmentCoeffs::ZERO; k32.len() - 1];
        let mut s64 = vec![rot_core::f64::SegmentCoeffs::ZERO; k64.len() - 1];
        let a = rot_core::RotationSpline::new(&t32, &k32, &mut s32).unwrap();
        let b = rot_core::f64::RotationSpline::new(&t64, &k64, &mut s64).unwrap();
        let (lo, hi) = (t64[0], t64[t64.len() - 1]);
        let states: Vec<_> = c
            .rows
            .iter()
            .filter(|(t, _)| *t >= lo && *t <= hi)
            .map(|(t, _)| (a.state(*t as f32), b.state((*t as f32) as f64)))
            .collect();
        let rate_scale = states
            .iter()
            .map(|(_, y)| y.rate.abs().max_element())
            .fold(0.0, f64::max);
        let acc_scale = states
            .iter()
            .map(|(_, y)| y.acceleration.abs().max_element())
            .fold(rate_scale * rate_scale, f64::max);
        let mut e = [0.0f64; 4];
        for (x, y) in &states {
            let q = x.rotation.to_quat();
            let q = [q.x as f64, q.y as f64, q.z as f64, q.w as f64];
            e[0] = e[0].max(quat_angle(q, y.rotation.to_quat().to_array()));
            e[1] = e[1].max((x.rate.as_dvec3() - y.rate).abs().max_element() / rate_scale);
            e[2] = e[2].max(
                (x.acceleration.as_dvec3() - y.acceleration)
                    .abs()
                    .max_element()
                    / acc_scale,
            );
        }
        for i in 0..3 {
            if e[i] > worst[i] {
                worst[i] = e[i];
                worst_case[i] = id;
            }
        }
    }
    println!(
        "measured f32 worst against f64 on the same input: rotation {:.2e} rad (case {}), rate \
         {:.2e} rel (case {}), acceleration {:.2e} rel (case {})",
        worst[0], worst_case[0], worst[1], worst_case[1], worst[2], worst_case[2]
    );
    // Measured 1.1e-5 rad, 6.0e-7, 2.1e-6 (the worst-conditioned cases: intervals up to
    // 415:1).
    assert!(worst[0] <= 2e-5, "rotation {:e}", worst[0]);
    assert!(worst[1] <= 1.5e-6, "rate {:e}", worst[1]);
    assert!(worst[2] <= 4e-6, "acceleration {:e}", worst[2]);
}
