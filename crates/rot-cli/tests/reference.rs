//! Every representation into and out of quaternions, against committed scipy reference
//! vectors (tests/data/generate.py), through the built binary.
//!
//! Bounds are the measured worst cases (printed with `--nocapture`), rounded up.

mod common;
use common::*;

use std::f64::consts::PI;

/// f64 bound on quaternion components (measured 4.4e-16).
const QUAT_TOL: f64 = 1e-15;
/// f64 bound on Euler angles, radians (measured 1.4e-14, on rows 1e-3 rad from gimbal lock,
/// where the first and third angles are ill-conditioned in scipy and here alike).
const EULER_TOL: f64 = 3e-14;
/// The same in degrees (measured 7.9e-13).
const EULER_TOL_DEG: f64 = 2e-12;
/// f64 bound on rotation vectors and axis-angle (measured 5.0e-16 rad, 2.9e-14 degrees).
const ROTVEC_TOL: f64 = 1e-15;
const ROTVEC_TOL_DEG: f64 = 6e-14;
/// f64 bound on matrix entries.
const MATRIX_TOL: f64 = 1e-15;
/// f32 bounds against the f64 reference, inputs rounded to f32 (measured: see the test; into
/// quaternions 2.0e-7 for `zxz`, the input rounding plus the batch kernel's half-angle `sin`,
/// within 1.93 ulp).
const F32_QUAT_TOL: f64 = 2.5e-7;
const F32_TOL: f64 = 4e-7;

/// Runs `rot convert --from REPR --to quat-xyzw` on the repr columns of `file` and returns the
/// worst difference (up to sign) from the quaternion columns; checks `w ≥ 0` on the way.
fn into_quat(file: &str, from: &str, extra: &[&str]) -> f64 {
    let tol = QUAT_TOL;
    let rows = read_csv(file);
    let n = rows[0].len() - 4;
    let mut args = vec!["convert", "--from", from, "--to", "quat-xyzw"];
    args.extend_from_slice(extra);
    let out = parse_rows(&rot_ok(&args, &lines_of(&rows, 0..n)));
    assert_eq!(
        out.len(),
        rows.len(),
        "{file}: one output row per input row"
    );
    let mut worst = 0.0f64;
    for (got, want) in out.iter().zip(&rows) {
        assert!(
            got[3] >= 0.0,
            "{file}: quaternion output is canonical (w >= 0): {got:?}"
        );
        let d = quat_diff(got, &want[n..]);
        assert!(
            d <= tol,
            "{file} {from}: {got:?} vs {:?} ({d:e})",
            &want[n..]
        );
        worst = worst.max(d);
    }
    worst
}

/// Runs `rot convert --from quat-xyzw --to REPR` on the quaternion columns of `file` and
/// returns the worst `diff(got, expected)`.
fn out_of_quat(
    file: &str,
    to: &str,
    extra: &[&str],
    tol: f64,
    diff: impl Fn(&[f64], &[f64]) -> f64,
) -> f64 {
    let rows = read_csv(file);
    let n = rows[0].len() - 4;
    let mut args = vec!["convert", "--from", "quat-xyzw", "--to", to];
    args.extend_from_slice(extra);
    let out = parse_rows(&rot_ok(&args, &lines_of(&rows, n..n + 4)));
    assert_eq!(out.len(), rows.len());
    let mut worst = 0.0f64;
    for (got, want) in out.iter().zip(&rows) {
        let d = diff(got, &want[..n]);
        assert!(d <= tol, "{file} {to}: {got:?} vs {:?} ({d:e})", &want[..n]);
        worst = worst.max(d);
    }
    worst
}

/// Rotation vectors near a half turn may come out as `v` or `−v`.
fn rotvec_diff(got: &[f64], want: &[f64], half_turn: f64) -> f64 {
    let len = want.iter().map(|x| x * x).sum::<f64>().sqrt();
    if len > half_turn * (1.0 - 1e-9) {
        quat_diff(got, want)
    } else {
        max_diff(got, want)
    }
}

/// Axis-angle: at a half turn the axis may come out as `a` or `−a`.
fn axis_angle_diff(got: &[f64], want: &[f64], half_turn: f64, angle_tol_scale: f64) -> f64 {
    let angle = (got[3] - want[3]).abs() / angle_tol_scale;
    let axis = if want[3] > half_turn * (1.0 - 1e-9) {
        quat_diff(&got[..3], &want[..3])
    } else {
        max_diff(&got[..3], &want[..3])
    };
    angle.max(axis)
}

#[test]
fn quaternions_are_normalised_as_scipy_does() {
    let rows = read_csv("quat-nonunit.csv");
    let out = parse_rows(&rot_ok(
        &["convert", "--from", "quat-xyzw", "--to", "quat-xyzw"],
        &lines_of(&rows, 0..4),
    ));
    let mut worst = 0.0f64;
    for (got, want) in out.iter().zip(&rows) {
        worst = worst.max(quat_diff(got, &want[4..]));
    }
    eprintln!("quat-xyzw normalisation: worst {worst:e}");
    assert!(worst <= 2.3e-16);
}

#[test]
fn quat_wxyz_is_scalar_first_in_and_out() {
    let rows = read_csv("quats.csv");
    let wxyz: Vec<Vec<f64>> = rows.iter().map(|q| vec![q[3], q[0], q[1], q[2]]).collect();
    let out = parse_rows(&rot_ok(
        &["convert", "--from", "quat-wxyz", "--to", "quat-xyzw"],
        &lines_of(&wxyz, 0..4),
    ));
    for (got, want) in out.iter().zip(&rows) {
        assert!(quat_diff(got, want) <= 2.3e-16, "{got:?} vs {want:?}");
    }
    let back = parse_rows(&rot_ok(
        &["convert", "--from", "quat-xyzw", "--to", "quat-wxyz"],
        &lines_of(&rows, 0..4),
    ));
    for (got, want) in back.iter().zip(&wxyz) {
        assert!(got[0] >= 0.0, "scalar first and non-negative: {got:?}");
        assert!(quat_diff(got, want) <= 2.3e-16, "{got:?} vs {want:?}");
    }
}

#[test]
fn matrix_into_and_out_of_quaternions_matches_scipy() {
    let a = into_quat("matrix.csv", "matrix", &[]);
    let b = out_of_quat("matrix.csv", "matrix", &[], MATRIX_TOL, max_diff);
    eprintln!("matrix: into quat {a:e}, out of quat {b:e}");
}

#[test]
fn matrix_colmajor_is_the_transpose_of_row_major() {
    let rows = read_csv("matrix.csv");
    let transposed: Vec<Vec<f64>> = rows
        .iter()
        .map(|r| {
            let mut t: Vec<f64> = (0..9).map(|k| r[3 * (k % 3) + k / 3]).collect();
            t.extend_from_slice(&r[9..]);
            t
        })
        .collect();
    let input = lines_of(&transposed, 0..9);
    let out = parse_rows(&rot_ok(
        &["convert", "--from", "matrix-colmajor", "--to", "quat-xyzw"],
        &input,
    ));
    for (got, want) in out.iter().zip(&rows) {
        assert!(quat_diff(got, &want[9..]) <= QUAT_TOL);
    }
    let out = parse_rows(&rot_ok(
        &["convert", "--from", "quat-xyzw", "--to", "matrix-colmajor"],
        &lines_of(&rows, 9..13),
    ));
    for (got, want) in out.iter().zip(&transposed) {
        assert!(max_diff(got, &want[..9]) <= MATRIX_TOL);
    }
}

#[test]
fn rotvec_into_and_out_of_quaternions_matches_scipy() {
    let a = into_quat("rotvec.csv", "rotvec", &[]);
    let b = out_of_quat("rotvec.csv", "rotvec", &[], ROTVEC_TOL, |g, w| {
        rotvec_diff(g, w, PI)
    });
    eprintln!("rotvec: into quat {a:e}, out of quat {b:e}");
}

#[test]
fn rotvec_degrees_scales_the_magnitude() {
    let a = into_quat("rotvec-deg.csv", "rotvec", &["--degrees"]);
    let b = out_of_quat(
        "rotvec-deg.csv",
        "rotvec",
        &["--degrees"],
        ROTVEC_TOL_DEG,
        |g, w| rotvec_diff(g, w, 180.0),
    );
    eprintln!("rotvec --degrees: into quat {a:e}, out of quat {b:e} deg");
}

#[test]
fn axis_angle_into_and_out_of_quaternions_matches_scipy() {
    let a = into_quat("axis-angle.csv", "axis-angle", &[]);
    let b = out_of_quat("axis-angle.csv", "axis-angle", &[], ROTVEC_TOL, |g, w| {
        axis_angle_diff(g, w, PI, 1.0)
    });
    eprintln!("axis-angle: into quat {a:e}, out of quat {b:e}");
}

#[test]
fn axis_angle_degrees_converts_the_angle_only() {
    let a = into_quat("axis-angle-deg.csv", "axis-angle", &["--degrees"]);
    let b = out_of_quat(
        "axis-angle-deg.csv",
        "axis-angle",
        &["--degrees"],
        ROTVEC_TOL,
        |g, w| axis_angle_diff(g, w, 180.0, 180.0 / PI),
    );
    eprintln!("axis-angle --degrees: into quat {a:e}, out of quat {b:e}");
}

fn euler_file(seq: &str, deg: bool) -> String {
    let frame = if seq.chars().all(|c| c.is_ascii_uppercase()) {
        "intrinsic"
    } else {
        "extrinsic"
    };
    format!("euler-{frame}-{seq}{}.csv", if deg { "-deg" } else { "" })
}

const SEQUENCES: [&str; 12] = [
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
];

#[test]
fn every_euler_convention_into_and_out_of_quaternions_matches_scipy() {
    let (mut worst_in, mut worst_out) = (0.0f64, 0.0f64);
    for base in SEQUENCES {
        for seq in [base.to_string(), base.to_lowercase()] {
            let file = euler_file(&seq, false);
            let repr = format!("euler:{seq}");
            worst_in = worst_in.max(into_quat(&file, &repr, &[]));
            worst_out = worst_out.max(out_of_quat(&file, &repr, &[], EULER_TOL, |g, w| {
                euler_diff(g, w, 2.0 * PI)
            }));
        }
    }
    eprintln!("euler (24 conventions): into quat {worst_in:e}, out of quat {worst_out:e} rad");
}

#[test]
fn euler_degrees_matches_scipy() {
    for seq in ["ZYX", "zxz"] {
        let file = euler_file(seq, true);
        let repr = format!("euler:{seq}");
        let a = into_quat(&file, &repr, &["--degrees"]);
        let b = out_of_quat(&file, &repr, &["--degrees"], EULER_TOL_DEG, |g, w| {
            euler_diff(g, w, 360.0)
        });
        eprintln!("euler:{seq} --degrees: into quat {a:e}, out of quat {b:e} deg");
    }
}

#[test]
fn ypr_is_intrinsic_zyx() {
    let rows = read_csv("quats.csv");
    let input = lines_of(&rows, 0..4);
    // quats.csv holds half turns that lock ZYX: both warn alike.
    let ypr = rot(
        &["convert", "--from", "quat-xyzw", "--to", "ypr"],
        input.as_bytes(),
    );
    let zyx = rot(
        &["convert", "--from", "quat-xyzw", "--to", "euler:ZYX"],
        input.as_bytes(),
    );
    assert_eq!((&ypr.stdout, &ypr.stderr), (&zyx.stdout, &zyx.stderr));
    let zyx = zyx.stdout;
    let back = rot_ok(&["convert", "--from", "ypr", "--to", "quat-xyzw"], &zyx);
    let back2 = rot_ok(
        &["convert", "--from", "euler:ZYX", "--to", "quat-xyzw"],
        &zyx,
    );
    assert_eq!(back, back2);
}

#[test]
fn thirty_45_60_degrees_zyx_is_the_readme_example() {
    // scipy: R.from_euler('ZYX', [30, 45, 60], degrees=True).as_quat(scalar_first=True)
    let out = rot_ok(
        &argv("convert --from euler:ZYX --to quat-wxyz --degrees"),
        "30,45,60\n",
    );
    let got = &parse_rows(&out)[0];
    let want = [
        0.8223631719059994,
        0.3604234056503559,
        0.43967973954090955,
        0.022260026714733816,
    ];
    assert!(max_diff(got, &want) <= 2.3e-16, "{got:?}");
}

#[test]
fn gimbal_lock_sets_third_angle_to_zero_and_warns_with_the_line_number() {
    let rows = read_csv_text("gimbal.csv");
    let mut worst = 0.0f64;
    for base in SEQUENCES {
        for seq in [base.to_string(), base.to_lowercase()] {
            let locked: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == seq).collect();
            assert_eq!(locked.len(), 4, "{seq}");
            // A non-locked rotation between the locked ones, and a comment line: warnings
            // name the physical line numbers.
            let mut input = String::from("# locked rotations\n");
            let mut locked_lines = vec![];
            for (k, r) in locked.iter().enumerate() {
                input.push_str(&r[1..5].join(","));
                input.push('\n');
                locked_lines.push(k * 2 + 2);
                input.push_str("0.1,0.2,0.3,0.9\n");
            }
            let r = rot(
                &[
                    "convert",
                    "--from",
                    "quat-xyzw",
                    "--to",
                    &format!("euler:{seq}"),
                ],
                input.as_bytes(),
            );
            assert_eq!(r.status, 0, "{}", r.stderr);
            let expected: String = locked_lines
                .iter()
                .map(|n| format!("warning: line {n}: gimbal lock, third angle set to 0\n"))
                .collect();
            assert_eq!(r.stderr, expected, "{seq}");
            let out = parse_rows(&r.stdout);
            assert_eq!(out.len(), 8);
            for (k, want) in locked.iter().enumerate() {
                let got = &out[2 * k];
                let want: Vec<f64> = want[5..8].iter().map(|x| x.parse().unwrap()).collect();
                assert_eq!(got[2], 0.0, "{seq}: third angle is exactly 0");
                let d = euler_diff(got, &want, 2.0 * PI);
                assert!(d <= 1e-15, "{seq}: {got:?} vs {want:?}");
                worst = worst.max(d);
            }
        }
    }
    eprintln!("gimbal-locked angles: worst {worst:e}");
}

#[test]
fn f32_path_matches_scipy_to_single_precision() {
    // Inputs are the f64 reference texts, rounded to f32 on reading (≤ 6e-8 each).
    type Diff = fn(&[f64], &[f64]) -> f64;
    let cases: [(&str, &str, Diff); 4] = [
        ("euler-intrinsic-ZYX.csv", "euler:ZYX", |g, w| {
            euler_diff(g, w, 2.0 * PI)
        }),
        ("matrix.csv", "matrix", max_diff),
        ("rotvec.csv", "rotvec", |g, w| rotvec_diff(g, w, PI)),
        ("euler-extrinsic-zxz.csv", "euler:zxz", |g, w| {
            euler_diff(g, w, 2.0 * PI)
        }),
    ];
    for (file, repr, diff) in cases {
        let rows = read_csv(file);
        let n = rows[0].len() - 4;
        // Rows near gimbal lock amplify the input rounding: keep the well-conditioned ones.
        let rows: Vec<Vec<f64>> = rows
            .into_iter()
            .filter(|r| !repr.starts_with("euler") || well_conditioned(repr, r[1]))
            .collect();
        let a = into_quat_f32(&rows, n, repr);
        let out = parse_rows(&rot_ok(
            &["convert", "--f32", "--from", "quat-xyzw", "--to", repr],
            &lines_of(&rows, n..n + 4),
        ));
        let mut b = 0.0f64;
        for (got, want) in out.iter().zip(&rows) {
            let d = diff(got, &want[..n]);
            assert!(
                d <= F32_TOL,
                "{file} --f32: {got:?} vs {:?} ({d:e})",
                &want[..n]
            );
            b = b.max(d);
        }
        eprintln!("--f32 {repr}: into quat {a:e}, out of quat {b:e}");
    }
}

fn well_conditioned(repr: &str, middle: f64) -> bool {
    if repr == "euler:zxz" {
        middle > 0.05 && middle < PI - 0.05
    } else {
        middle.abs() < PI / 2.0 - 0.05
    }
}

fn into_quat_f32(rows: &[Vec<f64>], n: usize, repr: &str) -> f64 {
    let out = parse_rows(&rot_ok(
        &["convert", "--f32", "--from", repr, "--to", "quat-xyzw"],
        &lines_of(rows, 0..n),
    ));
    let mut worst = 0.0f64;
    for (got, want) in out.iter().zip(rows) {
        let d = quat_diff(got, &want[n..]);
        assert!(
            d <= F32_QUAT_TOL,
            "{repr} --f32: {got:?} vs {:?} ({d:e})",
            &want[n..]
        );
        worst = worst.max(d);
    }
    worst
}

#[test]
fn f32_output_is_the_shortest_f32_text() {
    let rows = read_csv("quats.csv");
    let out = rot_ok(
        &argv("convert --f32 --from quat-xyzw --to axis-angle"),
        &lines_of(&rows, 0..4),
    );
    for field in out.lines().flat_map(|l| l.split(',')) {
        let x: f32 = field.parse().unwrap();
        // Rust's Display prints the shortest text that reads back as the same f32.
        let shortest = format!("{x:?}");
        // Significant digits: the mantissa without sign, point, leading and trailing zeros.
        let digits = |s: &str| {
            let mantissa = s.split(['e', 'E']).next().unwrap().replace(['-', '.'], "");
            mantissa.trim_matches('0').len()
        };
        assert!(
            digits(field) <= digits(&shortest),
            "{field} is longer than the shortest f32 text {shortest}"
        );
        assert_eq!(
            field.parse::<f32>().unwrap(),
            shortest.parse::<f32>().unwrap()
        );
    }
}

#[test]
fn f64_output_reads_back_exactly() {
    let rows = read_csv("quats.csv");
    let input = lines_of(&rows, 0..4);
    let once = rot_ok(
        &["convert", "--from", "quat-xyzw", "--to", "quat-xyzw"],
        &input,
    );
    for field in once.lines().flat_map(|l| l.split(',')) {
        let x: f64 = field.parse().unwrap();
        assert_eq!(format!("{x:?}").parse::<f64>().unwrap(), x);
        assert!(field.len() <= format!("{x:?}").len() + 1, "{field}");
    }
}

#[test]
fn f32_matrices_written_by_rot_read_back_under_the_1e_6_tolerance() {
    let rows = read_csv("quats.csv");
    let matrices = rot_ok(
        &["convert", "--f32", "--from", "quat-xyzw", "--to", "matrix"],
        &lines_of(&rows, 0..4),
    );
    let back = parse_rows(&rot_ok(
        &["convert", "--f32", "--from", "matrix", "--to", "quat-xyzw"],
        &matrices,
    ));
    for (got, want) in back.iter().zip(&rows) {
        assert!(quat_diff(got, want) <= F32_QUAT_TOL, "{got:?} vs {want:?}");
    }
}
