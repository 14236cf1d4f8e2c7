//! `rot compose`, `inverse`, `apply`, `angle` and `mean` against scipy (tests/data/ops.csv,
//! mean.csv and their `.expected.csv`, from generate_tables.py), on plain lines and tables,
//! f64 and f32, and their error rules.

// `cut(&text, &[0..4])` lists the column ranges to keep, here often one.
#![allow(clippy::single_range_in_vec_init)]

mod common;
use common::*;

/// The columns `cols` of each row of a plain CSV, as text lines.
fn cut(text: &str, cols: &[std::ops::Range<usize>]) -> String {
    let mut s = String::new();
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<&str> = line.split(',').collect();
        let picked: Vec<&str> = cols
            .iter()
            .flat_map(|r| f[r.clone()].iter().copied())
            .collect();
        s.push_str(&picked.join(","));
        s.push('\n');
    }
    s
}

fn expected(cols: std::ops::Range<usize>) -> Vec<Vec<f64>> {
    read_csv("ops.expected.csv")
        .into_iter()
        .map(|r| r[cols.clone()].to_vec())
        .collect()
}

#[test]
fn compose_of_two_rotations_per_line_matches_scipy() {
    let ops = data("ops.csv");
    let out = rot_ok(&["compose", "--from", "quat-xyzw"], &cut(&ops, &[0..8]));
    let w = worst(&parse_rows(&out), &expected(0..4), quat_diff);
    eprintln!("compose a·b: worst {w:e}");
    assert!(w <= 4.5e-16, "{w:e}");
    // As a table: the second rotation's columns are read too; the vector passes through.
    let table = rot_ok(
        &argv("compose --from quat-xyzw --columns 1-4 --columns2 5-8"),
        &ops,
    );
    let want: String = out
        .lines()
        .zip(ops.lines())
        .map(|(o, i)| {
            let v: Vec<&str> = i.split(',').skip(8).collect();
            format!("{o},{}\n", v.join(","))
        })
        .collect();
    assert_eq!(table, want);
    // The second in another representation: the same products.
    let m = rot_ok(
        &["convert", "--from", "quat-xyzw", "--to", "matrix"],
        &cut(&ops, &[4..8]),
    );
    let mixed: String = cut(&ops, &[0..4])
        .lines()
        .zip(m.lines())
        .map(|(a, b)| format!("{a},{b}\n"))
        .collect();
    let out2 = rot_ok(
        &argv("compose --from quat-xyzw --from2 matrix --to quat-xyzw"),
        &mixed,
    );
    let w = worst(&parse_rows(&out2), &expected(0..4), quat_diff);
    assert!(w <= 1e-15, "{w:e}");
}

#[test]
fn compose_with_a_fixed_rotation_before_or_after() {
    // A yaw of 90° after the identity, and after / before a roll of 90°.
    let out = rot_ok(
        &argv("compose --from euler:ZYX --to euler:ZYX --degrees --by euler:ZYX:90,0,0"),
        "0,0,0\n0,0,90\n",
    );
    let rows = parse_rows(&out);
    assert!(max_diff(&rows[0], &[90.0, 0.0, 0.0]) <= 1.5e-14, "{rows:?}");
    assert!(
        max_diff(&rows[1], &[90.0, 0.0, 90.0]) <= 1.5e-14,
        "{rows:?}"
    );
    // by·q against the two-rotation form with the fixed one first; q·by with it second.
    let ops = data("ops.csv");
    let qs = cut(&ops, &[0..4]);
    let by = "0.1,0.2,0.3,0.9";
    for (order, first) in [("after", true), ("before", false)] {
        let out = rot_ok(
            &[
                "compose",
                "--from",
                "quat-xyzw",
                "--by",
                &format!("quat-xyzw:{by}"),
                "--order",
                order,
            ],
            &qs,
        );
        let pairs: String = qs
            .lines()
            .map(|q| {
                if first {
                    format!("{by},{q}\n")
                } else {
                    format!("{q},{by}\n")
                }
            })
            .collect();
        let two = rot_ok(&["compose", "--from", "quat-xyzw"], &pairs);
        let w = worst(&parse_rows(&out), &parse_rows(&two), quat_diff);
        assert!(w <= 2.3e-16, "--order {order}: {w:e}");
    }
    for (by, msg) in [
        ("euler:ZYX", "expected REPR:NUMBERS"),
        ("euler:ZYX:1,2", "expected 3 finite numbers"),
        ("quat-xyzw:0,0,0,0", "quaternion is zero"),
        ("quat:0,0,0,1", "quat-xyzw (scalar last)"),
    ] {
        let r = rot(
            &["compose", "--from", "quat-xyzw", "--by", by],
            b"0,0,0,1\n",
        );
        assert_eq!(r.status, 2, "{by}");
        assert!(
            r.stderr.starts_with("error: --by") && r.stderr.contains(msg),
            "{}",
            r.stderr
        );
    }
}

#[test]
fn inverse_matches_scipy_and_is_its_own_inverse() {
    let ops = data("ops.csv");
    let qs = cut(&ops, &[0..4]);
    let out = rot_ok(&["inverse", "--from", "quat-xyzw"], &qs);
    let w = worst(&parse_rows(&out), &expected(4..8), quat_diff);
    eprintln!("inverse: worst {w:e}");
    assert!(w <= 2.3e-16, "{w:e}");
    // Into another representation: the transposed matrix.
    let m = parse_rows(&rot_ok(
        &["inverse", "--from", "quat-xyzw", "--to", "matrix"],
        &qs,
    ));
    let mt = parse_rows(&rot_ok(
        &["convert", "--from", "quat-xyzw", "--to", "matrix"],
        &qs,
    ));
    for (a, b) in m.iter().zip(&mt) {
        let t: Vec<f64> = (0..9).map(|k| b[3 * (k % 3) + k / 3]).collect();
        assert_eq!(a, &t, "the inverse's matrix is the transpose");
    }
    let back = rot_ok(&["inverse", "--from", "quat-xyzw"], &out);
    let canon = rot_ok(
        &["convert", "--from", "quat-xyzw", "--to", "quat-xyzw"],
        &qs,
    );
    assert_eq!(back, canon);
}

#[test]
fn apply_rotates_vectors_as_scipy_does() {
    let ops = data("ops.csv");
    // Plain lines: the vector, then the rotation.
    let out = rot_ok(
        &["apply", "--from", "quat-xyzw"],
        &cut(&ops, &[8..11, 0..4]),
    );
    let want = expected(8..11);
    let rel = |g: &[f64], w: &[f64]| {
        let n = w.iter().map(|x| x * x).sum::<f64>().sqrt();
        max_diff(g, w) / n
    };
    let w = worst(&parse_rows(&out), &want, rel);
    eprintln!("apply: worst {w:e} of |v|");
    assert!(w <= 4.5e-16, "{w:e}");
    // A table: the vector's columns get the result, the rotation's are read and dropped,
    // the second rotation passes through.
    let table = rot_ok(
        &argv("apply --from quat-xyzw --vectors 9-11 --columns 1-4"),
        &ops,
    );
    for ((t, o), i) in table.lines().zip(out.lines()).zip(ops.lines()) {
        let b: Vec<&str> = i.split(',').skip(4).take(4).collect();
        assert_eq!(t, format!("{},{o}", b.join(",")));
    }
    // A fixed rotation: a quarter turn about z takes x to y.
    let out = rot_ok(
        &["apply", "--by", "euler:ZYX:90,0,0", "--degrees"],
        "1,0,0\n0,0,2\n",
    );
    let rows = parse_rows(&out);
    // cos 90° through the quaternion: 1 − 2 sin²45° = 2.2e-16.
    assert!(max_diff(&rows[0], &[0.0, 1.0, 0.0]) <= 2.3e-16, "{rows:?}");
    assert!(max_diff(&rows[1], &[0.0, 0.0, 2.0]) <= 2.3e-16, "{rows:?}");
    let r = rot(&["apply"], b"1,0,0\n");
    assert_eq!(r.status, 2);
    assert!(r.stderr.contains("needs --from REPR"), "{}", r.stderr);
}

#[test]
fn angle_between_two_estimators_matches_scipy_down_to_tiny_angles() {
    let ops = data("ops.csv");
    let out = parse_rows(&rot_ok(
        &["angle", "--from", "quat-xyzw"],
        &cut(&ops, &[0..8]),
    ));
    let want = expected(11..12);
    // Relative to the angle, which goes down to 1e-9 rad (and up to a hair from π).
    let mut worst_abs = 0.0f64;
    let mut worst_rel = 0.0f64;
    for (g, w) in out.iter().zip(&want) {
        let d = (g[0] - w[0]).abs();
        worst_abs = worst_abs.max(d);
        worst_rel = worst_rel.max(d / w[0]);
    }
    eprintln!("angle: worst {worst_abs:e} rad, {worst_rel:e} relative");
    assert!(
        worst_abs <= 1e-15 && worst_rel <= 2e-8,
        "{worst_abs:e} {worst_rel:e}"
    );
    let deg = parse_rows(&rot_ok(
        &["angle", "--from", "quat-xyzw", "--degrees"],
        &cut(&ops, &[0..8]),
    ));
    for (d, r) in deg.iter().zip(&out) {
        assert_eq!(d[0], r[0].to_degrees());
    }
    let table = rot_ok(
        &argv("angle --header --from quat-xyzw --columns a1..a4 --columns2 b1..b4"),
        "t,a1,a2,a3,a4,b1,b2,b3,b4\n7,0,0,0,1,0,0,1,0\n",
    );
    assert_eq!(table, format!("t,angle\n7,{:?}\n", std::f64::consts::PI));
    let r = rot(&["angle", "--from", "quat-xyzw"], b"0,0,0,1,0,0,0,0\n");
    assert_eq!(r.status, 2);
    assert_eq!(
        r.stderr,
        "error: line 1, column 9: quaternion is zero, it has no rotation\n"
    );
}

#[test]
fn mean_per_group_with_weights_matches_scipy() {
    let want = read_csv("mean.expected.csv");
    let input = data("mean.csv");
    let out = rot_ok(
        &argv("mean --header --from quat-xyzw --columns qx..qw --weights weight --group-by group"),
        &input,
    );
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "group,qx,qy,qz,qw");
    let groups: Vec<&str> = lines[1..]
        .iter()
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(groups, ["walk", "run", "turn", "still"]);
    let got: Vec<Vec<f64>> = lines[1..]
        .iter()
        .map(|l| l.split(',').skip(1).map(|x| x.parse().unwrap()).collect())
        .collect();
    let w = got
        .iter()
        .zip(&want)
        .map(|(g, w)| quat_diff(g, &w[0..4]))
        .fold(0.0, f64::max);
    eprintln!("weighted mean per group: worst {w:e}");
    assert!(w <= 1e-15, "{w:e}");
    // Unweighted.
    let out = rot_ok(
        &argv("mean --header --from quat-xyzw --columns 3-6 --group-by 1"),
        &input,
    );
    let w = out
        .lines()
        .skip(1)
        .zip(&want)
        .map(|(l, w)| {
            let g: Vec<f64> = l.split(',').skip(1).map(|x| x.parse().unwrap()).collect();
            quat_diff(&g, &w[4..8])
        })
        .fold(0.0, f64::max);
    eprintln!("unweighted mean per group: worst {w:e}");
    assert!(w <= 1e-15, "{w:e}");
    // The whole stream, plain lines, into ZYX Euler angles; and --f32.
    let qs: String = input
        .lines()
        .skip(1)
        .map(|l| l.split(',').skip(2).collect::<Vec<_>>().join(",") + "\n")
        .collect();
    let all = parse_rows(&rot_ok(&["mean", "--from", "quat-xyzw"], &qs));
    assert_eq!(all.len(), 1);
    let w = quat_diff(&all[0], &want[4][0..4]);
    assert!(w <= 1e-15, "{w:e}");
    let all32 = parse_rows(&rot_ok(&["mean", "--f32", "--from", "quat-xyzw"], &qs));
    let w = quat_diff(&all32[0], &want[4][0..4]);
    eprintln!("mean --f32: {w:e}");
    assert!(w <= 6e-8, "{w:e}"); // measured 2.4e-8
}

#[test]
fn mean_refuses_a_group_that_comes_back_and_bad_weights() {
    let args = argv("mean --from quat-xyzw --columns 2-5 --weights 6 --group-by 1");
    let (out, err) = fails(&args, b"a,0,0,0,1,1\nb,0,0,0,1,1\na,0,0,0,1,1\n");
    assert_eq!(out, "a,0.0,0.0,0.0,1.0\nb,0.0,0.0,0.0,1.0\n");
    assert_eq!(
        err,
        "error: line 3, column 1: group \"a\" comes back after other groups (groups must be \
         contiguous lines; sort the input by this column first)\n"
    );
    let (_, err) = fails(&args, b"a,0,0,0,1,1\na,0,0,1,1,-2\n");
    assert_eq!(err, "error: line 2, column 11: weight is negative\n");
    let (out, err) = fails(&args, b"a,0,0,0,1,0\na,0,0,1,1,0\nb,0,0,0,1,1\n");
    assert_eq!(out, "");
    assert_eq!(
        err,
        "error: line 2, column 1: the weights sum to zero: the mean is undefined\n"
    );
    // Empty input: nothing to average, nothing written.
    assert_eq!(rot_ok(&args, ""), "");
}

#[test]
fn f32_compose_inverse_apply_and_angle_match_scipy_to_single_precision() {
    let ops = data("ops.csv");
    let pairs = cut(&ops, &[0..8]);
    let f32_run = |args: &[&str], input: &str| {
        let mut a = args.to_vec();
        a.push("--f32");
        parse_rows(&rot_ok(&a, input))
    };
    let w = worst(
        &f32_run(&["compose", "--from", "quat-xyzw"], &pairs),
        &expected(0..4),
        quat_diff,
    );
    eprintln!("--f32 compose: worst {w:e}");
    assert!(w <= 1e-7, "{w:e}"); // measured 6.2e-8
    let w = worst(
        &f32_run(&["inverse", "--from", "quat-xyzw"], &cut(&ops, &[0..4])),
        &expected(4..8),
        quat_diff,
    );
    eprintln!("--f32 inverse: worst {w:e}");
    assert!(w <= 6e-8, "{w:e}"); // measured 5.0e-8 (the inputs rounded to f32)
    let got = f32_run(
        &["apply", "--from", "quat-xyzw"],
        &cut(&ops, &[8..11, 0..4]),
    );
    let w = worst(&got, &expected(8..11), |g, w| {
        max_diff(g, w) / w.iter().map(|x| x * x).sum::<f64>().sqrt()
    });
    eprintln!("--f32 apply: worst {w:e} of |v|");
    assert!(w <= 2.5e-7, "{w:e}"); // measured 1.9e-7
    let got = f32_run(&["angle", "--from", "quat-xyzw"], &pairs);
    let w = worst(&got, &expected(11..12), max_diff);
    eprintln!("--f32 angle: worst {w:e} rad");
    // Measured 1.7e-7: the quaternions' rounding to f32 moves the angle by up to about 2 ε.
    assert!(w <= 2.5e-7, "{w:e}");
}
