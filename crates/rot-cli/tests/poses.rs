//! Poses (rigid transforms, `p ↦ R p + t`) in `rot`: `pose-xyzw`, `pose-wxyz`, `matrix4` and
//! `exp6` in `convert`, `inverse`, `compose` and `apply`, against scipy's `RigidTransform`
//! (tests/data/generate_poses.py), on real-shaped exports, and on hostile input.

mod common;
use common::*;

/// The rows of `poses.csv`: pose-xyzw (0..7), matrix4 (7..23), exp6 (23..29).
fn poses() -> Vec<Vec<f64>> {
    read_csv("poses.csv")
}

/// `(rotation error, translation error relative to max(1, |t|))` of two `pose-xyzw` rows, the
/// quaternions compared up to sign.
fn pose_err(got: &[f64], want: &[f64]) -> (f64, f64) {
    let scale = want[..3].iter().fold(1.0f64, |m, x| m.max(x.abs()));
    (
        quat_diff(&got[3..7], &want[3..7]),
        max_diff(&got[..3], &want[..3]) / scale,
    )
}

/// `(rotation block error, translation column error relative to max(1, |t|))` of two
/// row-major 4x4 matrices; the last row must be exactly `0 0 0 1`.
fn matrix4_err(got: &[f64], want: &[f64]) -> (f64, f64) {
    assert_eq!(got[12..], [0.0, 0.0, 0.0, 1.0], "the last row is exact");
    let (mut r, mut t) = (0.0f64, 0.0f64);
    let scale = [3, 7, 11].iter().fold(1.0f64, |m, &k| m.max(want[k].abs()));
    for k in 0..12 {
        let d = (got[k] - want[k]).abs();
        if k % 4 == 3 {
            t = t.max(d / scale);
        } else {
            r = r.max(d);
        }
    }
    (r, t)
}

/// The worst `(rotation, translation)` errors over rows.
fn worst2(
    got: &[Vec<f64>],
    want: &[Vec<f64>],
    f: impl Fn(&[f64], &[f64]) -> (f64, f64),
) -> (f64, f64) {
    assert_eq!(got.len(), want.len(), "one output row per input row");
    got.iter().zip(want).fold((0.0, 0.0), |(a, b), (g, w)| {
        let (x, y) = f(g, w);
        (a.max(x), b.max(y))
    })
}

/// The columns `cols` of each row.
fn cols(rows: &[Vec<f64>], cols: std::ops::Range<usize>) -> Vec<Vec<f64>> {
    rows.iter().map(|r| r[cols.clone()].to_vec()).collect()
}

/// Runs `rot ARGS` on `input` and parses the output rows.
fn run_rows(args: &str, input: &str) -> Vec<Vec<f64>> {
    parse_rows(&rot_ok(&argv(args), input))
}

#[test]
fn pose_to_matrix4_and_exp6_agree_with_scipy() {
    let rows = poses();
    let input = lines_of(&rows, 0..7);
    let m = run_rows("convert --from pose-xyzw --to matrix4", &input);
    let (r, t) = worst2(&m, &cols(&rows, 7..23), matrix4_err);
    eprintln!("pose-xyzw -> matrix4: rotation {r:e}, translation (relative) {t:e}");
    assert!(r <= 4.5e-16 && t == 0.0, "{r:e} {t:e}"); // measured 3.3e-16; t is copied

    let e = run_rows("convert --from pose-xyzw --to exp6", &input);
    let want = cols(&rows, 23..29);
    let (mut wr, mut wt) = (0.0f64, 0.0f64);
    for (k, (g, w)) in e.iter().zip(&want).enumerate() {
        let angle = w[..3].iter().map(|x| x * x).sum::<f64>().sqrt();
        if (angle - std::f64::consts::PI).abs() < 1e-12 {
            // At a half turn φ and −φ are both logarithms (with different ρ): the one
            // written must give the same pose back.
            let back = run_rows(
                "convert --from exp6 --to pose-xyzw",
                &lines_of(&e[k..=k], 0..6),
            );
            let (r, t) = pose_err(&back[0], &rows[k][..7]);
            assert!(r <= 4.5e-16 && t <= 4.5e-16, "row {k}: {r:e} {t:e}");
            continue;
        }
        let scale = w[3..].iter().fold(1.0f64, |m, x| m.max(x.abs()));
        wr = wr.max(max_diff(&g[..3], &w[..3]));
        wt = wt.max(max_diff(&g[3..], &w[3..]) / scale);
    }
    eprintln!("pose-xyzw -> exp6: rotation vector {wr:e}, translation part (relative) {wt:e}");
    assert!(wr <= 6.7e-16 && wt <= 4.5e-16, "{wr:e} {wt:e}"); // measured 4.4e-16, 3.3e-16
}

#[test]
fn matrix4_and_exp6_read_back_as_scipy_poses() {
    let rows = poses();
    let want = cols(&rows, 0..7);
    let from_m = run_rows(
        "convert --from matrix4 --to pose-xyzw",
        &lines_of(&rows, 7..23),
    );
    let (r, t) = worst2(&from_m, &want, pose_err);
    eprintln!("matrix4 -> pose-xyzw: rotation {r:e}, translation (relative) {t:e}");
    assert!(r <= 4.5e-16 && t == 0.0, "{r:e} {t:e}"); // the translation is copied
    let from_e = run_rows(
        "convert --from exp6 --to pose-xyzw",
        &lines_of(&rows, 23..29),
    );
    let (r, t) = worst2(&from_e, &want, pose_err);
    eprintln!("exp6 -> pose-xyzw: rotation {r:e}, translation (relative) {t:e}");
    assert!(r <= 5.6e-16 && t <= 4.5e-16, "{r:e} {t:e}"); // measured 4.5e-16, 3.3e-16
}

#[test]
fn compose_inverse_and_apply_agree_with_scipy() {
    let rows = read_csv("pose-ops.csv");
    // a (0..7), b (7..14), p (14..17); a·b (17..24), a⁻¹ (24..31), R p + t (31..34), R p (34..37).
    let ab = run_rows("compose --from pose-xyzw", &lines_of(&rows, 0..14));
    let (r, t) = worst2(&ab, &cols(&rows, 17..24), pose_err);
    eprintln!("compose: rotation {r:e}, translation (relative) {t:e}");
    assert!(r <= 5.6e-16 && t <= 5.6e-16, "{r:e} {t:e}"); // measured 4.4e-16, 4.2e-16

    // The same products from 4x4 matrices (32 numbers a line).
    let ma = run_rows(
        "convert --from pose-xyzw --to matrix4",
        &lines_of(&rows, 0..7),
    );
    let mb = run_rows(
        "convert --from pose-xyzw --to matrix4",
        &lines_of(&rows, 7..14),
    );
    let both: Vec<Vec<f64>> = ma
        .iter()
        .zip(&mb)
        .map(|(a, b)| [&a[..], b].concat())
        .collect();
    let ab4 = run_rows(
        "compose --from matrix4 --to pose-xyzw",
        &lines_of(&both, 0..32),
    );
    let (r, t) = worst2(&ab4, &cols(&rows, 17..24), pose_err);
    eprintln!("compose of matrix4: rotation {r:e}, translation (relative) {t:e}");
    assert!(r <= 5.6e-16 && t <= 1e-15, "{r:e} {t:e}"); // measured 4.4e-16, 8.5e-16

    let inv = run_rows("inverse --from pose-xyzw", &lines_of(&rows, 0..7));
    let (r, t) = worst2(&inv, &cols(&rows, 24..31), pose_err);
    eprintln!("inverse: rotation {r:e}, translation (relative) {t:e}");
    assert!(r == 0.0 && t <= 5.6e-16, "{r:e} {t:e}"); // measured 0 (a conjugate), 4.5e-16

    // apply reads the vector first, then the pose.
    let mut input = String::new();
    for row in &rows {
        let f: Vec<String> = row[14..17]
            .iter()
            .chain(&row[0..7])
            .map(|x| format!("{x:?}"))
            .collect();
        input.push_str(&f.join(","));
        input.push('\n');
    }
    let rel = |g: &[f64], w: &[f64]| {
        let scale = w.iter().fold(1.0f64, |m, x| m.max(x.abs()));
        max_diff(g, w) / scale
    };
    let points = run_rows("apply --from pose-xyzw", &input);
    let w = worst(&points, &cols(&rows, 31..34), rel);
    eprintln!("apply (points): relative {w:e}");
    assert!(w <= 8e-16, "{w:e}"); // measured 6.5e-16
    let dirs = run_rows("apply --from pose-xyzw --directions", &input);
    let w = worst(&dirs, &cols(&rows, 34..37), rel);
    eprintln!("apply --directions: relative {w:e}");
    assert!(w <= 4.5e-16, "{w:e}"); // measured 3.7e-16
}

#[test]
fn f32_poses_agree_with_scipy_to_single_precision() {
    let rows = read_csv("pose-ops.csv");
    let ab = run_rows("compose --f32 --from pose-xyzw", &lines_of(&rows, 0..14));
    let (r, t) = worst2(&ab, &cols(&rows, 17..24), pose_err);
    eprintln!("f32 compose: rotation {r:e}, translation (relative) {t:e}");
    assert!(r <= 1.5e-7 && t <= 4e-7, "{r:e} {t:e}"); // measured 1.1e-7, 3.4e-7
    let p = poses();
    let m = run_rows(
        "convert --f32 --from pose-xyzw --to matrix4",
        &lines_of(&p, 0..7),
    );
    let (r, t) = worst2(&m, &cols(&p, 7..23), matrix4_err);
    eprintln!("f32 matrix4: rotation {r:e}, translation (relative) {t:e}");
    // The translation is only rounded to f32 (2⁻²⁴ relative).
    assert!(r <= 1.5e-7 && t <= 6e-8, "{r:e} {t:e}"); // measured 1.1e-7, 4.6e-8
}

#[test]
fn pose_wxyz_is_the_same_pose_scalar_first_and_headers_name_the_columns() {
    let line = "1,2,3,0,0,0.6,0.8\n";
    let out = rot_ok(
        &argv("convert --header --from pose-xyzw --to pose-wxyz"),
        &format!("h\n{line}"),
    );
    assert_eq!(out, "x,y,z,qw,qx,qy,qz\n1.0,2.0,3.0,0.8,0.0,0.0,0.6\n");
    let back = rot_ok(
        &argv("convert --from pose-wxyz --to pose-xyzw"),
        "1,2,3,0.8,0,0,0.6\n",
    );
    assert_eq!(back, "1.0,2.0,3.0,0.0,0.0,0.6,0.8\n");
    // Normalised on input, as quat-xyzw is (RigidTransform::from_pose_xyzw's rule).
    let unit = rot_ok(
        &argv("convert --from pose-xyzw --to pose-xyzw"),
        "1,2,3,0,0,3,4\n",
    );
    assert_eq!(unit, "1.0,2.0,3.0,0.0,0.0,0.6,0.8\n");
    // Written with qw >= 0, as quaternions are.
    let neg = rot_ok(
        &argv("convert --from pose-xyzw --to pose-xyzw"),
        "1,2,3,0,0,-0.6,-0.8\n",
    );
    assert_eq!(neg, "1.0,2.0,3.0,0.0,0.0,0.6,0.8\n");
    let names = |to: &str| {
        let out = rot_ok(
            &argv(&format!("convert --header --from pose-xyzw --to {to}")),
            "h\n",
        );
        out.trim_end().to_string()
    };
    assert_eq!(names("pose-xyzw"), "x,y,z,qx,qy,qz,qw");
    assert_eq!(
        names("matrix4"),
        "m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34,m41,m42,m43,m44"
    );
    assert_eq!(names("exp6"), "rx,ry,rz,vx,vy,vz");
    // R_z(90°) then 5 along x, on paper: the point (1, 0, 0) goes to (5, 1, 0).
    let m = "0,-1,0,5, 1,0,0,0, 0,0,1,0, 0,0,0,1";
    let p = rot_ok(&argv("apply --from matrix4"), &format!("1,0,0,{m}\n"));
    assert_eq!(p, "5.0,1.0,0.0\n");
    // A half turn about z while moving 1 along z (a screw): exp6 [0, 0, π, 0, 0, 1].
    let screw = rot_ok(
        &argv("convert --from exp6 --to pose-xyzw --precision 12"),
        "0,0,3.141592653589793,0,0,1\n",
    );
    // qw is cos(π/2) of the rounded π/2: zero to rounding (6.1e-17 exactly; the polynomial
    // exponential gives 2.8e-17, the same rotation within 1e-16 rad).
    let (pose, qw) = screw.trim_end().rsplit_once(',').unwrap();
    assert_eq!(pose, "0,0,1,0,0,1");
    assert!(qw.parse::<f64>().unwrap().abs() <= 1e-16, "{screw}");
    // --degrees turns exp6's rotation vector only.
    let deg = rot_ok(
        &argv("convert --from exp6 --to exp6 --degrees --precision 12"),
        "0,0,90,1,2,3\n",
    );
    assert_eq!(deg, "0,0,90,1,2,3\n");
}

#[test]
fn ros_posestamped_export_to_matrix4_keeps_stamps() {
    let out = rot_ok(
        &[
            "convert",
            "--header",
            "--columns",
            "field.pose.position.x..field.pose.orientation.w",
            "--from",
            "pose-xyzw",
            "--to",
            "matrix4",
            data_path("ros-pose.csv").to_str().unwrap(),
        ],
        "",
    );
    let (header, body) = out.split_once('\n').unwrap();
    assert_eq!(
        header,
        "%time,field.header.seq,field.header.stamp,field.header.frame_id,\
         m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34,m41,m42,m43,m44"
    );
    let input = data("ros-pose.csv");
    let want = read_csv("ros-pose.matrix4.csv");
    let mut got = Vec::new();
    for (i, o) in input.lines().skip(1).zip(body.lines()) {
        let fi: Vec<&str> = i.split(',').collect();
        let fo: Vec<&str> = o.split(',').collect();
        assert_eq!(fo[..4], fi[..4], "stamps, seq and frame id byte for byte");
        got.push(
            fo[4..]
                .iter()
                .map(|x| x.parse().unwrap())
                .collect::<Vec<f64>>(),
        );
    }
    let (r, t) = worst2(&got, &want, matrix4_err);
    eprintln!("ROS PoseStamped export, matrix4: rotation {r:e}, translation {t:e}");
    assert!(r <= 5.6e-16 && t == 0.0, "{r:e} {t:e}"); // measured 4.4e-16; t is copied
    assert!(body.starts_with("1700000000158024689,0,1700000000156790122,map,"));
    // And back, to the same poses.
    let back = rot_ok(
        &argv("convert --header --columns m11..m44 --from matrix4 --to pose-xyzw"),
        &out,
    );
    let first = back.lines().nth(1).unwrap();
    let orig = input.lines().nth(1).unwrap();
    let (g, w): (Vec<f64>, Vec<f64>) = (
        first
            .split(',')
            .skip(4)
            .map(|x| x.parse().unwrap())
            .collect(),
        orig.split(',')
            .skip(4)
            .map(|x| x.parse().unwrap())
            .collect(),
    );
    let (r, t) = pose_err(&g, &w);
    assert!(r <= 4.5e-16 && t == 0.0, "{r:e} {t:e}");
}

#[test]
fn mocap_export_inverse_by_quoted_names_in_any_order() {
    // The export has the quaternion first, then the position: the columns are listed in the
    // pose's order (position, then quaternion).
    let out = rot_ok(
        &[
            "inverse",
            "--header",
            "--columns",
            r#""Hand, L:X".."Hand, L:Z","Hand, L:qx".."Hand, L:qw""#,
            "--from",
            "pose-xyzw",
            data_path("mocap.csv").to_str().unwrap(),
        ],
        "",
    );
    let mut lines = out.lines();
    assert_eq!(
        lines.next().unwrap(),
        r#"Frame,Time (Seconds),Name,x,y,z,qx,qy,qz,qw,Marker "quality""#
    );
    let first = lines.next().unwrap();
    assert!(
        first.starts_with(r#"1,0.000000,"Hand ""L"", left","#),
        "{first}"
    );
    assert!(
        first.ends_with(','),
        "the empty last field is kept: {first}"
    );
    let got: Vec<Vec<f64>> = out
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.rsplitn(9, ',').collect();
            // The 7 numbers sit before the last field.
            f[1..8].iter().rev().map(|x| x.parse().unwrap()).collect()
        })
        .collect();
    let (r, t) = worst2(&got, &read_csv("mocap.inverse.csv"), pose_err);
    eprintln!("mocap export, inverse: rotation {r:e}, translation (relative) {t:e}");
    assert!(r <= 2.3e-16 && t <= 4.5e-16, "{r:e} {t:e}"); // measured 1.1e-16, 3.5e-16
}

#[test]
fn a_rotation_is_a_pose_without_translation_and_a_pose_is_not_a_rotation() {
    assert_eq!(
        rot_ok(
            &argv("convert --from quat-xyzw --to pose-xyzw"),
            "0,0,0.6,0.8\n"
        ),
        "0.0,0.0,0.0,0.0,0.0,0.6,0.8\n"
    );
    // A pose and a rotation on each line: the rotation applied first turns the pose.
    let p = "1,2,3,0,0,0,1";
    let out = rot_ok(
        &argv("compose --from pose-xyzw --from2 euler:ZYX --degrees"),
        &format!("{p},90,0,0\n"),
    );
    assert_eq!(
        out,
        "1.0,2.0,3.0,0.0,0.0,0.7071067811865475,0.7071067811865476\n"
    );
    // The rotation after the pose turns its translation too; the output is a pose.
    let out = rot_ok(
        &argv("compose --from ypr --from2 pose-xyzw --degrees --precision 12"),
        &format!("90,0,0,{p}\n"),
    );
    assert_eq!(out, "-2,1,3,0,0,0.707106781187,0.707106781187\n");
    // --by a rotation on poses, before and after.
    let after = rot_ok(
        &argv("compose --from pose-xyzw --by ypr:90,0,0 --degrees --precision 12"),
        &format!("{p}\n"),
    );
    assert_eq!(after, "-2,1,3,0,0,0.707106781187,0.707106781187\n");
    let before = rot_ok(
        &argv("compose --from pose-xyzw --by ypr:90,0,0 --order before --degrees --precision 12"),
        &format!("{p}\n"),
    );
    assert_eq!(before, "1,2,3,0,0,0.707106781187,0.707106781187\n");
    // --by a pose on rotations: the output is a pose (its representation by default).
    let out = rot_ok(
        &argv("compose --from quat-xyzw --by pose-xyzw:1,2,3,0,0,0,1"),
        "0,0,0.6,0.8\n",
    );
    assert_eq!(out, "1.0,2.0,3.0,0.0,0.0,0.6,0.8\n");
    // A pose written as a rotation is refused before anything is read.
    for cmd in [
        "convert --from pose-xyzw --to quat-xyzw",
        "inverse --from matrix4 --to matrix",
        "compose --from quat-xyzw --from2 pose-xyzw --to quat-xyzw",
        "compose --from quat-xyzw --by pose-xyzw:1,2,3,0,0,0,1 --to rotvec",
    ] {
        let (out, err) = fails(&argv(cmd), "1,2,3,4,5,6,7\n");
        assert_eq!(out, "");
        assert!(
            err.contains("the translation would be lost"),
            "{cmd}: {err}"
        );
        assert!(err.contains("pose-xyzw, pose-wxyz, matrix4, exp6"), "{err}");
    }
    let (_, err) = fails(&argv("mean --from exp6 --to ypr"), "");
    assert!(err.contains("the translation would be lost"), "{err}");
    let (_, err) = fails(&argv("angle --from pose-xyzw"), "");
    assert!(
        err.contains("is a pose; this command reads rotations"),
        "{err}"
    );
    let (_, err) = fails(&argv("convert --from pose --to matrix4"), "");
    assert!(err.contains("pose-xyzw (x, y, z, qx, qy, qz, qw"), "{err}");
}

#[test]
fn frames_reexpress_the_rotation_as_rotations_and_the_translation_as_a_position() {
    let rows = poses();
    let input = lines_of(&rows, 0..7);
    let frames = "--from-frame NED/FRD --to-frame ENU/FLU";
    let got = run_rows(
        &format!("convert --from pose-xyzw --to pose-xyzw {frames}"),
        &input,
    );
    // The rotation as `rot convert` re-expresses quaternions; the position NED -> ENU:
    // (north, east, down) -> (east, north, up).
    let q = run_rows(
        &format!("convert --from quat-xyzw --to quat-xyzw {frames}"),
        &lines_of(&rows, 3..7),
    );
    for ((g, q), w) in got.iter().zip(&q).zip(&rows) {
        assert_eq!(g[3..], q[..], "the rotation as the rotation path gives it");
        assert_eq!(g[..3], [w[1], w[0], -w[2]], "exact, a signed permutation");
    }
    // apply: the transformed point in the target world axes, C_w (R p + t).
    let line = "1,0,0,10,20,30,0,0,0.7071067811865476,0.7071067811865476\n";
    let p = rot_ok(&argv(&format!("apply --from pose-xyzw {frames}")), line);
    let plain = parse_rows(&rot_ok(&argv("apply --from pose-xyzw"), line));
    let w = &plain[0];
    assert_eq!(parse_rows(&p)[0], [w[1], w[0], -w[2]]);
    // Compose: the product re-expressed (as for rotations: a pair of frames re-expresses a
    // pose from the body to the world, and so the product of a chain).
    let ops = read_csv("pose-ops.csv");
    let two = lines_of(&ops, 0..14);
    let product = run_rows(&format!("compose --from pose-xyzw {frames}"), &two);
    let plain = rot_ok(&argv("compose --from pose-xyzw"), &two);
    let then = run_rows(
        &format!("convert --from pose-xyzw --to pose-xyzw {frames}"),
        &plain,
    );
    assert_eq!(product, then);
    // One frame a side (an operator, C T Cᵀ): the product of the re-expressed poses, to
    // rounding.
    let ops_frames = "--from-frame ENU --to-frame Unity";
    let product = run_rows(&format!("compose --from pose-xyzw {ops_frames}"), &two);
    let each = |range| {
        let text = lines_of(&ops, range);
        run_rows(
            &format!("convert --from pose-xyzw --to pose-xyzw {ops_frames}"),
            &text,
        )
    };
    let (a, b) = (each(0..7), each(7..14));
    let mut ab_in = String::new();
    for (x, y) in a.iter().zip(&b) {
        let f: Vec<String> = x.iter().chain(y).map(|v| format!("{v:?}")).collect();
        ab_in.push_str(&f.join(","));
        ab_in.push('\n');
    }
    let ab = run_rows("compose --from pose-xyzw", &ab_in);
    let (r, t) = worst2(&product, &ab, pose_err);
    eprintln!("operator frames, compose vs composed re-expressions: {r:e}, {t:e}");
    assert!(r <= 4.5e-16 && t <= 1e-15, "{r:e} {t:e}");
    // Operator frames: one frame a side.
    let op = rot_ok(
        &argv("convert --from pose-xyzw --to pose-xyzw --from-frame ENU --to-frame NED"),
        "1,2,3,0,0,0,1\n",
    );
    assert_eq!(op, "2.0,1.0,-3.0,0.0,0.0,0.0,1.0\n");
}

#[test]
fn bad_pose_lines_are_located_with_their_column() {
    let cases: &[(&str, &str, &str)] = &[
        (
            "convert --from matrix4 --to pose-xyzw",
            "1,0,0,5, 0,1,0,0, 0,0,1,0, 0,0,0.5,1\n",
            "line 1, column 32: the last row of a matrix4 must be 0 0 0 1: it is off by 5.000e-1",
        ),
        (
            "convert --from matrix4 --to pose-xyzw",
            "1,0,0,5,0,1,0,0,0,0,1,0,0,0,0,2\n",
            "line 1, column 31: the last row of a matrix4 must be 0 0 0 1: it is off by 1.000e0",
        ),
        (
            "convert --from matrix4 --to pose-xyzw",
            "1,0,0,5,0,1,0,0,0,0,-1,0,0,0,0,1\n",
            "line 1, column 1: matrix is a reflection (determinant < 0), not a rotation",
        ),
        (
            "convert --from matrix4 --to pose-xyzw",
            "1,0.1,0,5,0,1,0,0,0,0,1,0,0,0,0,1\n",
            "line 1, column 1: matrix is not orthonormal: max |M^T M - I| = 1.000e-1",
        ),
        (
            "convert --from pose-xyzw --to matrix4",
            "0 0 0 1\n1,2,3,0,0,0,0\n",
            "line 1, column 8: expected 7 numbers (pose-xyzw: x, y, z, qx, qy, qz, qw), found 4",
        ),
        (
            "convert --from pose-xyzw --to matrix4",
            "1,2,3,0,0,0,0\n",
            "line 1, column 7: quaternion is zero, it has no rotation",
        ),
        (
            "convert --from pose-wxyz --to matrix4",
            "1,2,3,0,0,0,0\n",
            "line 1, column 7: quaternion is zero, it has no rotation",
        ),
        (
            "convert --from pose-xyzw --to matrix4",
            "1,2,nan,0,0,0,1\n",
            "line 1, column 5: \"nan\" is not a finite number",
        ),
        (
            "convert --from pose-xyzw --to matrix4",
            "1,2,3,0,0,0,1,8\n",
            "line 1, column 15: expected 7 numbers (pose-xyzw: x, y, z, qx, qy, qz, qw), found 8",
        ),
        (
            "compose --from pose-xyzw",
            "1,2,3,0,0,0,1,4,5,6,0,0,0,0\n",
            "line 1, column 21: quaternion is zero, it has no rotation",
        ),
        (
            "compose --from pose-xyzw",
            "1e308,0,0,0,0,0,1,1e308,0,0,0,0,0,1\n",
            "line 1, column 1: the result is not finite: its translation overflows",
        ),
        (
            "apply --from pose-xyzw",
            "1e308,0,0,1e308,0,0,0,0,0,1\n",
            "line 1, column 1: the point is not finite after the translation: it overflows",
        ),
        (
            "apply --from matrix4",
            "1,0,0,1,0,0,0,0,1,0,0,0,0,1,0,0,0,1,1\n",
            "line 1, column 35: the last row of a matrix4 must be 0 0 0 1",
        ),
        (
            "convert --f32 --from pose-xyzw --to matrix4",
            "1e39,0,0,0,0,0,1\n",
            "line 1, column 1: \"1e39\" is too large for f32",
        ),
    ];
    for (cmd, input, want) in cases {
        let (_, err) = fails(&argv(cmd), input);
        assert!(err.starts_with(&format!("error: {want}")), "{cmd}: {err}");
    }
    // --orthonormalize takes the nearest rotation for matrix4's block too (not its last row).
    let m = "1,1e-4,0,5, 0,1,0,0, 0,0,1,0, 0,0,0,1\n";
    let (_, err) = fails(&argv("convert --from matrix4 --to pose-xyzw"), m);
    assert!(err.contains("matrix is not orthonormal"), "{err}");
    let out = rot_ok(
        &argv("convert --from matrix4 --to pose-xyzw --orthonormalize --precision 6"),
        m,
    );
    assert_eq!(out, "5,0,0,0,0,-2.5e-5,1\n");
    let (_, err) = fails(
        &argv("convert --from matrix4 --to pose-xyzw --orthonormalize"),
        "1,0,0,5, 0,1,0,0, 0,0,1,0, 0,0,1e-3,1\n",
    );
    assert!(
        err.contains("column 32: the last row of a matrix4"),
        "{err}"
    );
    // The rows before a bad one are written; --skip-invalid goes on.
    let input = "1,2,3,0,0,0,1\n1,2,3,0,0,0,0\n4,5,6,0,0,0,1\n";
    let (out, _) = fails(&argv("convert --from pose-xyzw --to pose-wxyz"), input);
    assert_eq!(out, "1.0,2.0,3.0,1.0,0.0,0.0,0.0\n");
    let r = rot(
        &argv("convert --from pose-xyzw --to pose-wxyz --skip-invalid"),
        input.as_bytes(),
    );
    assert_eq!(r.status, 0);
    assert_eq!(
        r.stdout,
        "1.0,2.0,3.0,1.0,0.0,0.0,0.0\n4.0,5.0,6.0,1.0,0.0,0.0,0.0\n"
    );
    assert!(
        r.stderr.contains("line 2, column 7: quaternion is zero"),
        "{}",
        r.stderr
    );
    // --by is checked before anything is read.
    for (by, want) in [
        (
            "pose-xyzw:1,2,3",
            "expected 7 finite numbers after \"pose-xyzw:\"",
        ),
        (
            "matrix4:1,0,0,0,0,1,0,0,0,0,1,0,0,0,1,1",
            "the last row of a matrix4 must be 0 0 0 1",
        ),
        ("pose-xyzw:1,2,3,0,0,0,0", "quaternion is zero"),
        ("pose-xyzw", "expected REPR:NUMBERS"),
    ] {
        let (_, err) = fails(&["compose", "--from", "pose-xyzw", "--by", by], "");
        assert!(err.contains(want), "{by}: {err}");
    }
}

#[test]
fn tables_formats_precision_and_threads_work_for_poses() {
    // JSON lines keyed by the output's names.
    let out = rot_ok(
        &argv("convert --header --columns 2-8 --from pose-xyzw --to exp6 --format jsonl --precision 4"),
        "t,x,y,z,qx,qy,qz,qw\n17,1,2,3,0,0,0,1\n",
    );
    assert_eq!(
        out,
        "{\"t\":17,\"rx\":0,\"ry\":0,\"rz\":0,\"vx\":1,\"vy\":2,\"vz\":3}\n"
    );
    // TSV out of a CSV table, a point's columns and a pose's by name.
    let out = rot_ok(
        &argv("apply --header --vectors px,py,pz --columns x..qw --from pose-xyzw --format tsv"),
        "id,px,py,pz,x,y,z,qx,qy,qz,qw\na,1,0,0,0,0,1,0,0,0,1\n",
    );
    assert_eq!(out, "id\tx\ty\tz\na\t1.0\t0.0\t1.0\n");
    // --names for a matrix4's 16 columns.
    let (_, err) = fails(
        &argv("convert --header --names a,b --from pose-xyzw --to matrix4"),
        "",
    );
    assert!(
        err.contains("--names gives 2 names; the output has 16 columns"),
        "{err}"
    );
    // Many blocks, one thread or two: the same bytes.
    let rows = read_csv("pose-ops.csv");
    let one = lines_of(&rows, 0..14);
    let input = one.repeat(100);
    let a = rot_ok(
        &argv("compose --from pose-xyzw --to matrix4 --threads 1"),
        &input,
    );
    let b = rot_ok(
        &argv("compose --from pose-xyzw --to matrix4 --threads 2"),
        &input,
    );
    assert_eq!(a.lines().count(), 100 * rows.len());
    assert_eq!(a, b);
    let first = rot_ok(&argv("compose --from pose-xyzw --to matrix4"), &one);
    assert_eq!(
        a,
        first.repeat(100),
        "a row's result does not depend on its block"
    );
}

#[test]
fn weighted_mean_of_poses_per_group_agrees_with_scipy() {
    let file = data_path("pose-mean.csv");
    let args = "mean --header --columns x..qw --weights weight --group-by group --from pose-xyzw";
    let mut a = argv(args);
    a.push(file.to_str().unwrap());
    let out = rot_ok(&a, "");
    let mut lines = out.lines();
    assert_eq!(lines.next().unwrap(), "group,x,y,z,qx,qy,qz,qw");
    let (names, got): (Vec<&str>, Vec<Vec<f64>>) = lines
        .map(|l| {
            let (g, rest) = l.split_once(',').unwrap();
            (g, rest.split(',').map(|x| x.parse().unwrap()).collect())
        })
        .unzip();
    assert_eq!(names, ["near", "wide", "far", "one"]);
    let (r, t) = worst2(&got, &read_csv("pose-mean.expected.csv"), pose_err);
    eprintln!("mean of poses: rotation {r:e}, translation (relative) {t:e}");
    assert!(r <= 6.7e-16 && t <= 2.3e-16, "{r:e} {t:e}"); // measured 5.0e-16, 1.5e-16
                                                          // Re-expressed: the mean of the re-expressed poses is the re-expressed mean.
    let frames = "--from-frame NED/FRD --to-frame ENU/FLU";
    let framed_args = format!("{args} {frames}");
    let mut a = argv(&framed_args);
    a.push(file.to_str().unwrap());
    let framed = rot_ok(&a, "");
    let each = rot_ok(
        &argv(&format!(
            "convert --header --columns x..qw --from pose-xyzw --to pose-xyzw {frames}"
        )),
        &data("pose-mean.csv"),
    );
    let of_each = rot_ok(&argv(args), &each);
    let rows = |t: &str| -> Vec<Vec<f64>> {
        t.lines()
            .skip(1)
            .map(|l| l.split(',').skip(1).map(|x| x.parse().unwrap()).collect())
            .collect()
    };
    let (r, t) = worst2(&rows(&framed), &rows(&of_each), pose_err);
    eprintln!("mean of poses, re-expressed: rotation {r:e}, translation (relative) {t:e}");
    // The translations' sums are the same numbers permuted and negated: exact.
    assert!(r <= 3.4e-16 && t == 0.0, "{r:e} {t:e}"); // measured 2.2e-16
                                                      // Weights that sum to zero, a negative weight.
    let (_, err) = fails(
        &argv("mean --columns 1-7 --weights 8 --from pose-xyzw"),
        "1,2,3,0,0,0,1,0\n",
    );
    assert!(err.contains("the weights sum to zero"), "{err}");
    let (_, err) = fails(
        &argv("mean --columns 1-7 --weights 8 --from pose-xyzw"),
        "1,2,3,0,0,0,1,1\n1,2,3,0,0,0,1,-1\n",
    );
    assert!(
        err.contains("line 2, column 15: weight is negative"),
        "{err}"
    );
}
