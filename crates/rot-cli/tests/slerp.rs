//! `rot slerp` against scipy's `Slerp` (tests/data/slerp.csv), and its error rules.

mod common;
use common::*;

const TS: &str = "0,0.25,0.5,0.75,1";

fn check(order: &str, f32: bool, tol: f64) -> f64 {
    let rows = read_csv("slerp.csv");
    let reorder = |q: &[f64]| -> Vec<f64> {
        if order == "wxyz" {
            vec![q[3], q[0], q[1], q[2]]
        } else {
            q.to_vec()
        }
    };
    let input: Vec<Vec<f64>> = rows
        .iter()
        .map(|r| [reorder(&r[0..4]), reorder(&r[4..8])].concat())
        .collect();
    let mut args = vec!["slerp", "--t", TS, "--quat-order", order];
    if f32 {
        args.push("--f32");
    }
    let out = parse_rows(&rot_ok(&args, &lines_of(&input, 0..8)));
    assert_eq!(
        out.len(),
        5 * rows.len(),
        "one output line per t per input line"
    );
    let mut worst = 0.0f64;
    for (k, row) in rows.iter().enumerate() {
        for j in 0..5 {
            let got = &out[5 * k + j];
            let want = reorder(&row[8 + 4 * j..12 + 4 * j]);
            let d = quat_diff(got, &want);
            assert!(d <= tol, "pair {k}, t #{j}: {got:?} vs {want:?} ({d:e})");
            worst = worst.max(d);
        }
    }
    worst
}

#[test]
fn slerp_matches_scipy_slerp_scalar_last() {
    let w = check("xyzw", false, 1e-15);
    eprintln!("slerp f64 xyzw: worst {w:e}");
}

#[test]
fn slerp_matches_scipy_slerp_scalar_first() {
    let w = check("wxyz", false, 1e-15);
    eprintln!("slerp f64 wxyz: worst {w:e}");
}

#[test]
fn slerp_f32_matches_scipy_to_single_precision() {
    let w = check("xyzw", true, 2e-7);
    eprintln!("slerp f32: worst {w:e}");
}

#[test]
fn slerp_starts_at_the_first_quaternion_and_takes_the_short_way() {
    // Second end on the other hemisphere: the short way is a quarter turn, not three.
    let out = rot_ok(
        &["slerp", "--t", "0,0.5"],
        "0,0,0,1, 0,0,-0.7071067811865476,-0.7071067811865476\n",
    );
    let rows = parse_rows(&out);
    assert_eq!(rows[0], vec![0.0, 0.0, 0.0, 1.0]);
    let want = [
        0.0,
        0.0,
        (std::f64::consts::PI / 8.0).sin(),
        (std::f64::consts::PI / 8.0).cos(),
    ];
    assert!(quat_diff(&rows[1], &want) <= 2.3e-16, "{:?}", rows[1]);
}

#[test]
fn slerp_bad_input_follows_the_convert_rules() {
    let r = rot(
        &["slerp", "--t", "0.5"],
        b"0,0,0,1,0,0,0,1\n0,0,0,1,0,0,0,0\n0,0,0,1,0,0,0,1\n",
    );
    assert_eq!(r.status, 2);
    assert_eq!(r.stdout.lines().count(), 1);
    assert_eq!(
        r.stderr,
        "error: line 2, column 9: second quaternion is zero, it has no rotation\n"
    );
    let r = rot(&["slerp", "--t", "0.5"], b"0,0,0,1,0,0,0\n");
    assert_eq!(r.status, 2);
    assert_eq!(
        r.stderr,
        "error: line 1, column 14: expected 8 numbers (two quaternions x, y, z, w), found 7\n"
    );
    let r = rot(
        &["slerp", "--t", "0.5", "--skip-invalid"],
        b"0,0,0,1,0,0,0\n0,0,0,1,0,0,0,1\n",
    );
    assert_eq!(r.status, 0);
    assert_eq!(r.stdout, "0.0,0.0,0.0,1.0\n");
    assert!(r
        .stderr
        .ends_with("warning: skipped 1 invalid line, 1 rows converted\n"));
}

#[test]
fn slerp_t_must_be_numbers_in_0_1() {
    for t in ["1.5", "-0.1", "nan", "x", "0.5,"] {
        let r = rot(&["slerp", "--t", t], b"0,0,0,1,0,0,0,1\n");
        assert_eq!(r.status, 2, "--t {t}");
        assert!(r.stderr.starts_with("error: --t"), "{}", r.stderr);
    }
    let r = rot(&["slerp"], b"");
    assert_eq!(r.status, 2, "--t is required");
}
