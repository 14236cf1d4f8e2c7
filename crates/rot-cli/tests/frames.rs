//! `--from-frame` / `--to-frame` and `rot frames`: every command's result against rot-core's
//! re-expression computed here (`Rotation::reexpress` with `Attitude::parse`), hand-checked
//! cases (PX4 NED/FRD to ROS ENU/FLU, ENU to Unity), pass-through of tables, f64 and `--f32`,
//! and every error.

mod common;
use common::*;

use rot_core::f64::Rotation;
use rot_core::glam::DVec3;
use rot_core::{Attitude, Axes};

/// Attitude pairs (world/body) and operator frames, `(from, to)`: proper changes, mirroring
/// ones, and a non-trivial body offset.
const PAIRS: [(&str, &str); 6] = [
    ("NED/FRD", "ENU/FLU"),
    ("ENU/FLU", "NED/FRD"),
    ("ENU/FLU", "Unity/Unity"),
    ("NWU/RDF", "Blender/glTF"),
    ("ENU", "Unity"),
    ("glTF", "Unreal"),
];

/// `n` rotations spread over the sphere of quaternions, deterministic, unit in f64.
fn rotations(n: usize) -> Vec<Rotation> {
    let mut s: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    (0..n)
        .map(|_| loop {
            let q = [next(), next(), next(), next()];
            let n2: f64 = q.iter().map(|x| x * x).sum();
            if n2 > 0.01 && n2 <= 1.0 {
                break Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap();
            }
        })
        .collect()
}

fn xyzw(r: Rotation) -> Vec<f64> {
    r.to_xyzw().to_vec()
}

fn text(rows: &[Vec<f64>]) -> String {
    lines_of(rows, 0..rows[0].len())
}

/// The worst difference of `got` against `want`, row by row.
fn worst(got: &[Vec<f64>], want: &[Vec<f64>], diff: fn(&[f64], &[f64]) -> f64) -> f64 {
    assert_eq!(got.len(), want.len(), "one output row per input row");
    let w = got
        .iter()
        .zip(want)
        .map(|(g, w)| diff(g, w))
        .fold(0.0, f64::max);
    eprintln!("worst {w:e}");
    w
}

/// `rot ARGS --from-frame FROM --to-frame TO [--f32]` on `input`, as rows of numbers.
fn run(args: &[&str], from: &str, to: &str, f32: bool, input: &str) -> Vec<Vec<f64>> {
    let mut a = args.to_vec();
    a.extend(["--from-frame", from, "--to-frame", to]);
    if f32 {
        a.push("--f32");
    }
    parse_rows(&rot_ok(&a, input))
}

/// The largest quaternion component error of a re-expressed rotation: one ulp at 1 in f64
/// (measured: 0, the CLI and rot-core round alike), and in f32 against f64 (measured 1.0e-7,
/// the input's rounding to f32 included).
fn bound(f32: bool) -> f64 {
    if f32 {
        1.5e-7
    } else {
        2.3e-16
    }
}

#[test]
fn convert_reexpresses_as_rot_core_does_for_every_pair() {
    let rs = rotations(64);
    let input = text(&rs.iter().map(|&r| xyzw(r)).collect::<Vec<_>>());
    for (from, to) in PAIRS {
        let a = Attitude::parse(from, to).unwrap();
        let want: Vec<Vec<f64>> = rs.iter().map(|r| xyzw(r.reexpress(a))).collect();
        for f32 in [false, true] {
            let got = run(
                &["convert", "--from", "quat-xyzw", "--to", "quat-xyzw"],
                from,
                to,
                f32,
                &input,
            );
            let w = worst(&got, &want, quat_diff);
            assert!(w <= bound(f32), "{from} -> {to}, f32 {f32}: {w:e}");
        }
    }
}

#[test]
fn convert_f32_matches_rot_core_f32() {
    let rs = rotations(64);
    let input = text(&rs.iter().map(|&r| xyzw(r)).collect::<Vec<_>>());
    for (from, to) in PAIRS {
        let a = Attitude::parse(from, to).unwrap();
        let want: Vec<Vec<f64>> = rs
            .iter()
            .map(|r| {
                let q = r.to_xyzw().map(|x| x as f32);
                let r32 = rot_core::Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap();
                r32.reexpress(a).to_xyzw().map(f64::from).to_vec()
            })
            .collect();
        let got = run(
            &["convert", "--from", "quat-xyzw", "--to", "quat-xyzw"],
            from,
            to,
            true,
            &input,
        );
        let w = worst(&got, &want, quat_diff);
        // Measured 3.0e-8: the same rounding as rot-core's f32, to half an ulp.
        assert!(w <= 6e-8, "{from} -> {to}: {w:e}");
    }
}

#[test]
fn operators_between_every_pair_of_named_frames_match_the_matrix_form() {
    // C R Cᵀ from the matrix input, written as a matrix, against Attitude::matrix.
    let rs = rotations(8);
    let input = text(&rs.iter().map(|r| r.to_rows().concat()).collect::<Vec<_>>());
    for f in Axes::ALL_NAMED {
        for t in Axes::ALL_NAMED {
            let (fs, ts) = (f.to_string(), t.to_string());
            let a = Attitude::operator(f.to(t));
            let want: Vec<Vec<f64>> = rs.iter().map(|r| a.matrix(r.to_rows()).concat()).collect();
            let got = run(
                &["convert", "--from", "matrix", "--to", "matrix"],
                &fs,
                &ts,
                false,
                &input,
            );
            let w = worst(&got, &want, max_diff);
            // Measured 3.3e-16: to_matrix's rounding of the permuted quaternion.
            assert!(w <= 4.5e-16, "{fs} -> {ts}: {w:e}");
        }
    }
}

#[test]
fn px4_ned_frd_attitude_to_ros_enu_flu_by_hand() {
    // Yaw counts from north clockwise in NED, from east counter-clockwise in ENU; FLU's pitch
    // is about left, so a nose up is negative; roll (about forward) keeps its sign.
    let input = "30,10,20\n90,0,0\n0,0,0\n";
    let got = run(
        &[
            "convert",
            "--from",
            "ypr",
            "--to",
            "ypr",
            "--degrees",
            "--precision",
            "12",
        ],
        "NED/FRD",
        "ENU/FLU",
        false,
        input,
    );
    let want = [[60.0, -10.0, 20.0], [0.0, 0.0, 0.0], [90.0, 0.0, 0.0]];
    for (g, w) in got.iter().zip(want) {
        assert!(max_diff(g, &w) <= 1e-9, "{g:?} vs {w:?}");
    }
    // And back.
    let back = run(
        &["convert", "--from", "ypr", "--to", "ypr", "--degrees"],
        "ENU/FLU",
        "NED/FRD",
        false,
        "60,-10,20\n",
    );
    assert!(max_diff(&back[0], &[30.0, 10.0, 20.0]) <= 1e-12, "{back:?}");
}

#[test]
fn enu_operator_to_unity_by_hand() {
    // A turn about ENU's up (counter-clockwise from above) is about Unity's up (+y) with the
    // opposite sign, Unity being left-handed; a turn about east is about Unity +x, negated.
    let got = run(
        &["convert", "--from", "rotvec", "--to", "rotvec"],
        "ENU",
        "Unity",
        false,
        "0,0,1.5\n0.5,0,0\n0,0.25,0\n",
    );
    assert_eq!(
        got,
        [[0.0, -1.5, 0.0], [-0.5, 0.0, 0.0], [0.0, 0.0, -0.25]].map(|r| r.to_vec())
    );
    // Unity's pseudovectors are det(C)·C v, exact: the same text back.
    let back = rot_ok(
        &[
            "convert",
            "--from",
            "rotvec",
            "--to",
            "rotvec",
            "--from-frame",
            "Unity",
            "--to-frame",
            "ENU",
        ],
        "0.0,-1.5,0.0\n",
    );
    assert_eq!(back, "0.0,0.0,1.5\n");
}

#[test]
fn inverse_inverts_the_reexpressed_rotation() {
    let rs = rotations(32);
    let input = text(&rs.iter().map(|&r| xyzw(r)).collect::<Vec<_>>());
    for (from, to) in PAIRS {
        let a = Attitude::parse(from, to).unwrap();
        let want: Vec<Vec<f64>> = rs.iter().map(|r| xyzw(r.reexpress(a).inverse())).collect();
        for f32 in [false, true] {
            let got = run(&["inverse", "--from", "quat-xyzw"], from, to, f32, &input);
            let w = worst(&got, &want, quat_diff);
            assert!(w <= bound(f32), "{from} -> {to}, f32 {f32}: {w:e}");
        }
    }
}

#[test]
fn compose_reexpresses_the_product() {
    let rs = rotations(64);
    let (a_s, b_s) = rs.split_at(32);
    let input: String = a_s
        .iter()
        .zip(b_s)
        .map(|(a, b)| [xyzw(*a), xyzw(*b)].concat())
        .map(|r| text(&[r]))
        .collect();
    let by = Rotation::from_xyzw(0.1, -0.3, 0.5, 0.8).unwrap();
    let by_text = format!("--by=quat-xyzw:{}", {
        let q = by.to_xyzw();
        format!("{:?},{:?},{:?},{:?}", q[0], q[1], q[2], q[3])
    });
    let single = text(&a_s.iter().map(|&r| xyzw(r)).collect::<Vec<_>>());
    for (from, to) in PAIRS {
        let att = Attitude::parse(from, to).unwrap();
        for f32 in [false, true] {
            let want: Vec<Vec<f64>> = a_s
                .iter()
                .zip(b_s)
                .map(|(a, b)| xyzw((*a * *b).reexpress(att)))
                .collect();
            let got = run(&["compose", "--from", "quat-xyzw"], from, to, f32, &input);
            let w = worst(&got, &want, quat_diff);
            assert!(w <= 2.0 * bound(f32), "{from} -> {to}, f32 {f32}: {w:e}");
            // A fixed rotation after (a turn of the world) and before (a turn of the body).
            for (order, f) in [
                (
                    "after",
                    (|q, by| by * q) as fn(Rotation, Rotation) -> Rotation,
                ),
                ("before", |q, by| q * by),
            ] {
                let want: Vec<Vec<f64>> =
                    a_s.iter().map(|&q| xyzw(f(q, by).reexpress(att))).collect();
                let got = run(
                    &["compose", "--from", "quat-xyzw", &by_text, "--order", order],
                    from,
                    to,
                    f32,
                    &single,
                );
                let w = worst(&got, &want, quat_diff);
                assert!(
                    w <= 2.0 * bound(f32),
                    "{from} -> {to} {order}, f32 {f32}: {w:e}"
                );
            }
        }
    }
    // By hand: a PX4 attitude (yaw 90°, nose east) turned by a body-fixed pitch of 10° nose
    // up (FRD: +pitch), as ROS sees it: nose east and up, ENU yaw 0, FLU pitch −10°.
    let got = rot_ok(
        &[
            "compose",
            "--from",
            "ypr",
            "--to",
            "ypr",
            "--degrees",
            "--by",
            "ypr:0,10,0",
            "--order",
            "before",
            "--from-frame",
            "NED/FRD",
            "--to-frame",
            "ENU/FLU",
            "--precision",
            "12",
        ],
        "90,0,0\n",
    );
    assert!(
        max_diff(&parse_rows(&got)[0], &[0.0, -10.0, 0.0]) <= 1e-9,
        "{got}"
    );
}

#[test]
fn apply_writes_vectors_as_positions_in_the_target_world() {
    let rs = rotations(32);
    let vs: Vec<[f64; 3]> = rotations(32)
        .iter()
        .map(|r| {
            let q = r.to_xyzw();
            [3.0 * q[0], -2.0 * q[1], q[2]]
        })
        .collect();
    let input = text(
        &vs.iter()
            .zip(&rs)
            .map(|(v, r)| [v.to_vec(), xyzw(*r)].concat())
            .collect::<Vec<_>>(),
    );
    let by = Rotation::from_xyzw(0.1, -0.3, 0.5, 0.8).unwrap();
    let q = by.to_xyzw();
    let by_text = format!("--by=quat-xyzw:{:?},{:?},{:?},{:?}", q[0], q[1], q[2], q[3]);
    let vectors = text(&vs.iter().map(|v| v.to_vec()).collect::<Vec<_>>());
    for (from, to) in PAIRS {
        let a = Attitude::parse(from, to).unwrap();
        // The re-expressed rotation applied to the vector's body coordinates C_b v.
        let turn = |r: Rotation, v: [f64; 3]| {
            (r.reexpress(a) * DVec3::from_array(a.body().vector(v)))
                .to_array()
                .to_vec()
        };
        for f32 in [false, true] {
            // |v| up to 3; measured 1.6e-15 (f64) and 4.4e-7 (f32).
            let tol = if f32 { 6e-7 } else { 3.3e-15 };
            let want: Vec<Vec<f64>> = rs.iter().zip(&vs).map(|(r, v)| turn(*r, *v)).collect();
            let got = run(&["apply", "--from", "quat-xyzw"], from, to, f32, &input);
            let w = worst(&got, &want, max_diff);
            assert!(w <= tol, "{from} -> {to}, f32 {f32}: {w:e}");
            let want: Vec<Vec<f64>> = vs.iter().map(|v| turn(by, *v)).collect();
            let got = run(&["apply", &by_text], from, to, f32, &vectors);
            let w = worst(&got, &want, max_diff);
            assert!(w <= tol, "{from} -> {to} --by, f32 {f32}: {w:e}");
        }
    }
    // By hand: a PX4 vehicle at yaw 90° (nose east); its nose (FRD 1,0,0) is ENU east, its
    // right wing (FRD 0,1,0) points south, ENU (0,-1,0).
    let got = rot_ok(
        &[
            "apply",
            "--by",
            "ypr:90,0,0",
            "--degrees",
            "--from-frame",
            "NED/FRD",
            "--to-frame",
            "ENU/FLU",
            "--precision",
            "12",
        ],
        "1,0,0\n0,1,0\n",
    );
    let got = parse_rows(&got);
    assert!(max_diff(&got[0], &[1.0, 0.0, 0.0]) <= 1e-12, "{got:?}");
    assert!(max_diff(&got[1], &[0.0, -1.0, 0.0]) <= 1e-12, "{got:?}");
}

#[test]
fn angle_is_the_same_in_every_frame() {
    let rs = rotations(64);
    let input: String = rs
        .chunks(2)
        .map(|p| text(&[[xyzw(p[0]), xyzw(p[1])].concat()]))
        .collect();
    for f32 in [false, true] {
        let mut args = vec!["angle", "--from", "quat-xyzw"];
        if f32 {
            args.push("--f32");
        }
        let plain = rot_ok(&args, &input);
        for (from, to) in PAIRS {
            let got = run(&["angle", "--from", "quat-xyzw"], from, to, f32, &input);
            assert_eq!(got, parse_rows(&plain), "{from} -> {to}");
        }
    }
}

#[test]
fn mean_is_the_mean_of_the_reexpressed_rotations() {
    // A cluster, so that the mean is well defined.
    let base = Rotation::from_xyzw(0.2, 0.4, -0.1, 0.9).unwrap();
    let rs: Vec<Rotation> = rotations(40)
        .into_iter()
        .map(|r| base * Rotation::IDENTITY.slerp(r, 0.2))
        .collect();
    let ws: Vec<f64> = (0..rs.len()).map(|i| 1.0 + (i % 5) as f64).collect();
    let input = text(
        &rs.iter()
            .zip(&ws)
            .map(|(r, w)| [xyzw(*r), vec![*w]].concat())
            .collect::<Vec<_>>(),
    );
    for (from, to) in PAIRS {
        let a = Attitude::parse(from, to).unwrap();
        let re: Vec<Rotation> = rs.iter().map(|r| r.reexpress(a)).collect();
        let want = vec![xyzw(Rotation::weighted_mean(&re, &ws).unwrap())];
        for f32 in [false, true] {
            let got = run(
                &["mean", "--from", "quat-xyzw", "--weights", "5"],
                from,
                to,
                f32,
                &input,
            );
            let w = worst(&got, &want, quat_diff);
            // Measured 2.2e-16 (f64) and 3.2e-8 (f32).
            let tol = if f32 { 1e-7 } else { 4.5e-16 };
            assert!(w <= tol, "{from} -> {to}, f32 {f32}: {w:e}");
        }
    }
}

#[test]
fn slerp_interpolates_the_reexpressed_quaternions() {
    let rs = rotations(32);
    let input: String = rs
        .chunks(2)
        .map(|p| text(&[[xyzw(p[0]), xyzw(p[1])].concat()]))
        .collect();
    let ts = [0.0, 0.3, 1.0];
    for (from, to) in PAIRS {
        let a = Attitude::parse(from, to).unwrap();
        let want: Vec<Vec<f64>> = rs
            .chunks(2)
            .flat_map(|p| {
                let (x, y) = (p[0].reexpress(a), p[1].reexpress(a));
                ts.map(|t| xyzw(x.slerp(y, t)))
            })
            .collect();
        for f32 in [false, true] {
            let got = run(&["slerp", "--t", "0,0.3,1"], from, to, f32, &input);
            let w = worst(&got, &want, quat_diff);
            assert!(w <= 2.0 * bound(f32), "{from} -> {to}, f32 {f32}: {w:e}");
        }
    }
}

#[test]
fn tables_keep_every_other_field() {
    let rs = rotations(5);
    let mut table = String::from("stamp,name,qx,qy,qz,qw,note\n");
    let mut plain = String::new();
    for (i, r) in rs.iter().enumerate() {
        let q = r.to_xyzw();
        let nums = format!("{:?},{:?},{:?},{:?}", q[0], q[1], q[2], q[3]);
        table.push_str(&format!(
            "17000000001234567{i:02},\"uav, {i}\",{nums}, kept \"\" \n"
        ));
        plain.push_str(&nums);
        plain.push('\n');
    }
    let args = [
        "convert",
        "--header",
        "--columns",
        "qx..qw",
        "--from",
        "quat-xyzw",
        "--to",
        "ypr",
        "--degrees",
        "--from-frame",
        "NED/FRD",
        "--to-frame",
        "ENU/FLU",
    ];
    let out = rot_ok(&args, &table);
    let rows = rot_ok(
        &[
            "convert",
            "--from",
            "quat-xyzw",
            "--to",
            "ypr",
            "--degrees",
            "--from-frame",
            "NED/FRD",
            "--to-frame",
            "ENU/FLU",
        ],
        &plain,
    );
    let mut want = String::from("stamp,name,yaw,pitch,roll,note\n");
    for (i, row) in rows.lines().enumerate() {
        want.push_str(&format!(
            "17000000001234567{i:02},\"uav, {i}\",{row}, kept \"\" \n"
        ));
    }
    assert_eq!(out, want);
}

#[test]
fn frames_prints_every_named_frame() {
    let out = rot_ok(&["frames"], "");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "name     x        y        z        handed");
    for (line, a) in lines[1..].iter().zip(Axes::ALL_NAMED) {
        let f: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(f[0], a.to_string());
        assert_eq!(f[4], if a.is_left_handed() { "left" } else { "right" });
        // The named frame parses back from its row's three directions.
        let letters: String = f[1..4]
            .iter()
            .map(|w| w.chars().next().unwrap().to_ascii_uppercase())
            .collect();
        assert_eq!(letters.parse::<Axes>(), Ok(a), "{line}");
    }
    assert!(out.contains("ENU      east     north    up       right\n"));
    assert!(out.contains("Unity    right    up       forward  left\n"));
    assert!(out.contains("Unreal   forward  right    up       left\n"));
}

/// The commands that take rotations, each with arguments that would run.
const COMMANDS: [&[&str]; 7] = [
    &["convert", "--from", "quat-xyzw", "--to", "ypr"],
    &["inverse", "--from", "quat-xyzw"],
    &["compose", "--from", "quat-xyzw"],
    &["apply", "--from", "quat-xyzw"],
    &["angle", "--from", "quat-xyzw"],
    &["mean", "--from", "quat-xyzw"],
    &["slerp", "--t", "0.5"],
];

fn rot_err(args: &[&str], extra: &[&str]) -> String {
    let mut a = args.to_vec();
    a.extend(extra);
    let r = rot(&a, b"0,0,0,1,0,0,0,1\n");
    assert_eq!(r.status, 2, "rot {a:?}: {}", r.stderr);
    assert_eq!(r.stdout, "", "rot {a:?} wrote rows");
    r.stderr
}

#[test]
fn every_command_takes_the_frames_and_refuses_a_bad_name() {
    for cmd in COMMANDS {
        for (option, other) in [
            ("--from-frame", "--to-frame"),
            ("--to-frame", "--from-frame"),
        ] {
            let err = rot_err(cmd, &[option, "ENX", other, "ENU"]);
            assert!(
                err.contains(&format!("'{option} <FRAME>'"))
                    && err.contains("\"ENX\" is not a frame"),
                "{cmd:?}: {err}"
            );
            for name in [
                "ENU", "NED", "NWU", "FLU", "FRD", "RDF", "RUB", "Unity", "Unreal", "glTF",
                "Blender",
            ] {
                assert!(err.contains(name), "{cmd:?}: {name} not listed: {err}");
            }
            assert!(err.contains("rot frames"), "{err}");
            // A bad body frame, an empty one, three parts.
            for bad in ["NED/XYZ", "", "NED/FRD/FLU", "Unityy"] {
                let err = rot_err(cmd, &[option, bad, other, "ENU/FLU"]);
                assert!(
                    err.contains(&format!("'{option} <FRAME>'")),
                    "{cmd:?} {bad:?}: {err}"
                );
            }
        }
        // Every command runs with them (a valid line of quaternions for each).
        let mut a = cmd.to_vec();
        a.extend(["--from-frame", "NED/FRD", "--to-frame", "ENU/FLU"]);
        let input = match cmd[0] {
            "apply" => "1,0,0,0,0,0,1\n",
            "convert" | "inverse" | "mean" => "0,0,0,1\n",
            _ => "0,0,0,1,0,0,0,1\n",
        };
        let r = rot(&a, input.as_bytes());
        assert_eq!(r.status, 0, "{a:?}: {}", r.stderr);
    }
}

#[test]
fn one_frame_option_without_the_other_is_refused() {
    for cmd in COMMANDS {
        let err = rot_err(cmd, &["--from-frame", "NED/FRD"]);
        assert!(err.contains("--to-frame <FRAME>"), "{err}");
        let err = rot_err(cmd, &["--to-frame", "ENU"]);
        assert!(err.contains("--from-frame <FRAME>"), "{err}");
    }
}

#[test]
fn a_pair_against_one_frame_is_refused() {
    for cmd in COMMANDS {
        let err = rot_err(cmd, &["--from-frame", "NED/FRD", "--to-frame", "ENU"]);
        assert_eq!(
            err,
            "error: --from-frame NED/FRD --to-frame ENU: give both as WORLD/BODY pairs (an \
             attitude, such as NED/FRD and ENU/FLU) or both as one frame (a rotation within one \
             space, such as ENU and Unity)\n"
        );
        let err = rot_err(cmd, &["--from-frame", "ENU", "--to-frame", "Unity/Unity"]);
        assert!(err.contains("give both as WORLD/BODY pairs"), "{err}");
    }
}

#[test]
fn a_reflection_is_refused() {
    // ENU to Unity mirrors, FLU to FLU does not: C_w R C_bᵀ would be a reflection.
    for cmd in COMMANDS {
        let err = rot_err(cmd, &["--from-frame", "ENU/FLU", "--to-frame", "Unity/FLU"]);
        assert_eq!(
            err,
            "error: --from-frame ENU/FLU --to-frame Unity/FLU: the world change (ENU to Unity) \
             changes the handedness and the body change (FLU to FLU) keeps the handedness: the \
             result would be a reflection, not a rotation\n"
        );
    }
}

#[test]
fn letters_and_any_case_name_the_same_frames() {
    let rs = rotations(4);
    let input = text(&rs.iter().map(|&r| xyzw(r)).collect::<Vec<_>>());
    let by_name = run(
        &["convert", "--from", "quat-xyzw", "--to", "quat-xyzw"],
        "NED/FRD",
        "unity/UNITY",
        false,
        &input,
    );
    // Unity's axes are right, up, forward (left-handed), NED's north, east, down.
    let by_letters = run(
        &["convert", "--from", "quat-xyzw", "--to", "quat-xyzw"],
        "NED/FRD",
        "RUF/RUF",
        false,
        &input,
    );
    assert_eq!(by_name, by_letters);
    // The same frame on both sides changes nothing, to the bit.
    let same = run(
        &["convert", "--from", "quat-xyzw", "--to", "quat-xyzw"],
        "NED/FRD",
        "NED/FRD",
        false,
        &input,
    );
    let plain = parse_rows(&rot_ok(
        &["convert", "--from", "quat-xyzw", "--to", "quat-xyzw"],
        &input,
    ));
    assert_eq!(same, plain);
}
