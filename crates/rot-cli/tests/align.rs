//! `rot align` on motion-capture marker sets, one set per line (wide form) and one marker
//! per line grouped by frame (long form; `tests/data/generate_estimation.py` writes them and
//! scipy's `align_vectors` results on them): against rot-core's `Rotation::align_vectors`
//! called directly (bit for bit) and scipy, and hostile input (line and column in every
//! error, exit 2).

mod common;

use common::*;
use rot_core::f64::Rotation;
use rot_core::glam::DVec3;

/// The vectors of row `k` in the columns `prefix1:X` ... `prefixN:Z`.
fn markers(t: &Table, k: usize, prefix: &str, n: usize) -> Vec<DVec3> {
    (1..=n)
        .map(|i| {
            let c = |a: &str| format!("{prefix}{i}:{a}");
            t.vec3(k, [&c("X"), &c("Y"), &c("Z")])
        })
        .collect()
}

#[test]
fn mocap_marker_sets_align_as_scipy_and_rot_core_one_rotation_per_frame() {
    let input = data("mocap-markers.csv");
    let reference = read_csv("mocap-markers.align.csv");
    let out = rot_ok(
        &argv(
            "align --header --pairs 4 --a Marker1:X..Marker4:Z --b Model1:X..Model4:Z \
             --weights Weight1..Weight4 --to quat-xyzw --rssd --sensitivity",
        ),
        &input,
    );
    let (tin, tout) = (Table::parse(&input), Table::parse(&out));
    let mut names = vec!["Frame", "Time (Seconds)", "qx", "qy", "qz", "qw", "rssd"];
    let s: Vec<String> = (0..9)
        .map(|k| format!("s{}{}", k / 3 + 1, k % 3 + 1))
        .collect();
    names.extend(s.iter().map(String::as_str));
    assert_eq!(tout.names, names);
    keeps_the_other_columns(&tin, &tout, &(2..30).collect::<Vec<_>>(), 14);
    let (mut dq, mut drssd, mut dsens) = (0.0f64, 0.0f64, 0.0f64);
    assert_eq!(reference.len(), tin.rows.len());
    for (k, r) in reference.iter().enumerate() {
        let a = markers(&tin, k, "Marker", 4);
        let b = markers(&tin, k, "Model", 4);
        let w: Vec<f64> = (1..=4).map(|i| tin.num(k, &format!("Weight{i}"))).collect();
        let al = Rotation::align_vectors(&a, &b, Some(&w)).unwrap();
        let got: Vec<f64> = (2..16).map(|i| tout.rows[k][i].parse().unwrap()).collect();
        assert_eq!(got[..4], canonical(al.rotation), "row {k}");
        assert_eq!(got[4], al.rssd, "row {k}");
        let m = al.sensitivity.unwrap().transpose().to_cols_array();
        assert_eq!(got[5..], m, "row {k}");
        dq = dq.max(angle_between(
            [got[0], got[1], got[2], got[3]],
            [r[0], r[1], r[2], r[3]],
        ));
        drssd = drssd.max((got[4] - r[4]).abs() / r[4]);
        let scale = r[5..14].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        dsens = dsens.max(max_diff(&got[5..], &r[5..14]) / scale);
    }
    println!(
        "align (mocap, 4 markers): worst rotation to scipy {dq:.2e} rad, rssd {drssd:.2e} rel, \
         sensitivity {dsens:.2e} rel"
    );
    assert!(
        dq < 1e-12 && drssd < 1e-10 && dsens < 1e-10,
        "{dq:e} {drssd:e} {dsens:e}"
    );
}

#[test]
fn a_primary_marker_is_aligned_exactly_and_the_others_turn_about_it() {
    let input = data("mocap-markers.csv");
    let reference = read_csv("mocap-markers.align.csv");
    let out = rot_ok(
        &argv(
            "align --header --pairs 4 --a Marker1:X..Marker4:Z --b Model1:X..Model4:Z \
             --weights Weight1..Weight4 --primary --to quat-xyzw --rssd",
        ),
        &input,
    );
    let (tin, tout) = (Table::parse(&input), Table::parse(&out));
    let mut worst = 0.0f64;
    assert_eq!(reference.len(), tin.rows.len());
    for (k, r) in reference.iter().enumerate() {
        let (a, b) = (markers(&tin, k, "Marker", 4), markers(&tin, k, "Model", 4));
        let mut w: Vec<f64> = (1..=4).map(|i| tin.num(k, &format!("Weight{i}"))).collect();
        w[0] = f64::INFINITY;
        let al = Rotation::align_vectors(&a, &b, Some(&w)).unwrap();
        assert!(al.sensitivity.is_none());
        let got: Vec<f64> = (2..7).map(|i| tout.rows[k][i].parse().unwrap()).collect();
        assert_eq!(got[..4], canonical(al.rotation), "row {k}");
        assert_eq!(got[4], al.rssd);
        let r = &r[14..];
        worst = worst.max(angle_between(
            [got[0], got[1], got[2], got[3]],
            [r[0], r[1], r[2], r[3]],
        ));
        // The primary pair's directions agree.
        let turned = al.rotation * b[0];
        let d = (turned.normalize() - a[0].normalize()).length();
        assert!(d < 1e-15, "row {k}: {d:e}");
    }
    println!("align --primary (mocap): worst rotation to scipy {worst:.2e} rad");
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn mocap_long_form_groups_by_frame_one_rotation_per_frame() {
    let input = data("mocap-long.csv");
    let reference = read_csv("mocap-long.align.csv");
    let out = rot_ok(
        &argv(
            "align --header --group-by frame --a x..z --b model_x..model_z --weights weight \
             --to quat-xyzw --rssd --sensitivity",
        ),
        &input,
    );
    let tout = Table::parse(&out);
    assert_eq!(
        tout.names[..7],
        ["frame", "qx", "qy", "qz", "qw", "rssd", "s11"]
    );
    assert_eq!(tout.rows.len(), reference.len());
    let tin = Table::parse(&input);
    let (mut dq, mut drssd) = (0.0f64, 0.0f64);
    for (k, r) in reference.iter().enumerate() {
        let frame = tout.rows[k][0].clone();
        assert_eq!(frame.parse::<f64>().unwrap(), r[0]);
        let rows: Vec<usize> = (0..tin.rows.len())
            .filter(|&i| tin.rows[i][0] == frame)
            .collect();
        let a: Vec<DVec3> = rows.iter().map(|&i| tin.vec3(i, ["x", "y", "z"])).collect();
        let b: Vec<DVec3> = rows
            .iter()
            .map(|&i| tin.vec3(i, ["model_x", "model_y", "model_z"]))
            .collect();
        let w: Vec<f64> = rows.iter().map(|&i| tin.num(i, "weight")).collect();
        let al = Rotation::align_vectors(&a, &b, Some(&w)).unwrap();
        let got: Vec<f64> = (1..15).map(|i| tout.rows[k][i].parse().unwrap()).collect();
        assert_eq!(got[..4], canonical(al.rotation), "frame {frame}");
        assert_eq!(got[4], al.rssd, "frame {frame}");
        assert_eq!(
            got[5..],
            al.sensitivity.unwrap().transpose().to_cols_array()
        );
        dq = dq.max(angle_between(
            [got[0], got[1], got[2], got[3]],
            [r[1], r[2], r[3], r[4]],
        ));
        drssd = drssd.max((got[4] - r[5]).abs() / r[5]);
    }
    // Frames with a marker missing, and one with only two, are among them.
    let sizes: Vec<usize> = reference
        .iter()
        .map(|r| {
            tin.rows
                .iter()
                .filter(|x| x[0].parse::<f64>().unwrap() == r[0])
                .count()
        })
        .collect();
    assert!(
        sizes.contains(&2) && sizes.contains(&4) && sizes.contains(&5),
        "{sizes:?}"
    );
    println!("align --group-by (mocap long form): worst rotation to scipy {dq:.2e} rad, rssd {drssd:.2e} rel");
    assert!(dq < 1e-12 && drssd < 1e-10, "{dq:e} {drssd:e}");
}

#[test]
fn without_groups_the_whole_input_is_one_set() {
    // Plain lines: a target, then a source; R = 90 degrees about z takes x to y, y to -x.
    let out = rot_ok(
        &argv("align --to rotvec --rssd"),
        "0 1 0   1 0 0\n-1 0 0   0 1 0\n0 0 2   0 0 2\n",
    );
    let a = [DVec3::Y, -DVec3::X, DVec3::Z * 2.0];
    let b = [DVec3::X, DVec3::Y, DVec3::Z * 2.0];
    let al = Rotation::align_vectors(&a, &b, None).unwrap();
    let got = parse_rows(&out);
    assert_eq!(got.len(), 1);
    let rv = al.rotation.to_rotvec();
    assert_eq!(got[0], [rv.x, rv.y, rv.z, al.rssd]);
    assert!((rv.z - std::f64::consts::FRAC_PI_2).abs() < 1e-15, "{rv:?}");
    // One pair is the minimal rotation between its vectors; Euler angles in degrees.
    let out = rot_ok(&argv("align --pairs 1 --to ypr --degrees"), "0 1 0 1 0 0\n");
    let ypr = parse_rows(&out);
    assert!(max_diff(&ypr[0], &[90.0, 0.0, 0.0]) < 1e-12, "{ypr:?}");
}

#[test]
fn align_errors_name_the_line_and_the_column() {
    // A negative weight: its field.
    let (out, err) = fails(
        &argv("align --pairs 2 --weights 13-14 --to quat-xyzw"),
        "1,0,0,0,1,0,1,0,0,0,1,0,1,1\n1,0,0,0,1,0,1,0,0,0,1,0,1,-2\n",
    );
    assert_eq!(out.lines().count(), 1);
    assert_eq!(err.trim(), "error: line 2, column 27: weight is negative");
    // A zero vector has no direction: the line is refused.
    let (_, err) = fails(
        &argv("align --pairs 2 --to quat-xyzw"),
        "1 0 0 0 0 0 1 0 0 0 1 0\n",
    );
    assert!(
        err.starts_with("error: line 1, column 1: no rotation for these pairs: "),
        "{err}"
    );
    // A non-finite number, as everywhere.
    let (_, err) = fails(&argv("align --pairs 1 --to quat-xyzw"), "1 0 0 NaN 1 0\n");
    assert_eq!(
        err.trim(),
        "error: line 1, column 7: \"NaN\" is not a finite number"
    );
    // A group of one pair has no sensitivity matrix: the group's last line.
    let (out, err) = fails(
        &argv("align --group-by 1 --a 2-4 --b 5-7 --to quat-xyzw --sensitivity"),
        "1,1,0,0,0,1,0\n1,0,1,0,-1,0,0\n2,1,0,0,0,0,1\n",
    );
    assert_eq!(out.lines().count(), 1, "{out}");
    assert!(
        err.starts_with(
            "error: line 3, column 1: no rotation for this group's pairs: no sensitivity"
        ),
        "{err}"
    );
    // A group that comes back.
    let (_, err) = fails(
        &argv("align --group-by 1 --a 2-4 --b 5-7 --to quat-xyzw"),
        "1,1,0,0,0,1,0\n2,1,0,0,0,0,1\n1,0,1,0,-1,0,0\n",
    );
    assert!(
        err.contains("line 3, column 1: group \"1\" comes back"),
        "{err}"
    );
    // Arguments.
    let (_, err) = fails(&argv("align --pairs 1 --sensitivity --to quat-xyzw"), "");
    assert!(
        err.contains("one pair a line has no sensitivity matrix"),
        "{err}"
    );
    let r = rot(&argv("align --pairs 10 --to quat-xyzw"), b"");
    assert_eq!(r.status, 2);
    let r = rot(&argv("align --primary --sensitivity --to quat-xyzw"), b"");
    assert_eq!(r.status, 2);
}

#[test]
fn align_help_says_scipys_order_and_the_layouts() {
    let help = rot_ok(&["align", "--help"], "");
    for needle in [
        "a the targets, b the sources",
        "--pairs",
        "--group-by",
        "blank lines",
        "--primary",
        "--sensitivity",
        "--targets",
        "--sources",
    ] {
        assert!(help.contains(needle), "{needle}: {help}");
    }
}

#[test]
fn groups_and_sets_across_block_boundaries_are_rot_cores_bit_for_bit() {
    // 3000 frames of three pairs: as sets of one line (--pairs 3) and as groups of three
    // lines (9000 lines: groups straddle the blocks of 2048 rows).
    let mut s = 5u64;
    let mut next = move || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    };
    let frames = 3000;
    let mut wide = String::new();
    let mut long = String::new();
    let mut want = Vec::new();
    for f in 0..frames {
        let truth = Rotation::from_rotvec(DVec3::new(next(), next(), next()) * 2.0).unwrap();
        let b: Vec<DVec3> = (0..3).map(|_| DVec3::new(next(), next(), next())).collect();
        let a: Vec<DVec3> = b
            .iter()
            .map(|v| truth * *v + DVec3::new(next(), next(), next()) * 0.01)
            .collect();
        let w: Vec<f64> = (0..3).map(|_| 1.5 + next()).collect();
        let nums = |v: &DVec3| format!("{:?},{:?},{:?}", v.x, v.y, v.z);
        let row: Vec<String> = a.iter().chain(&b).map(nums).collect();
        let ws: Vec<String> = w.iter().map(|x| format!("{x:?}")).collect();
        wide.push_str(&format!("{},{}\n", row.join(","), ws.join(",")));
        for i in 0..3 {
            long.push_str(&format!("{f},{},{},{:?}\n", nums(&a[i]), nums(&b[i]), w[i]));
        }
        let al = Rotation::align_vectors(&a, &b, Some(&w)).unwrap();
        let mut r = canonical(al.rotation).to_vec();
        r.push(al.rssd);
        want.push(r);
    }
    for (args, input) in [
        ("--pairs 3 --weights 19-21", &wide),
        ("--group-by 1 --a 2-4 --b 5-7 --weights 8", &long),
    ] {
        let line = format!("align --to quat-xyzw --rssd {args}");
        let one = rot_ok(&argv(&format!("{line} --threads 1")), input);
        let two = rot_ok(&argv(&format!("{line} --threads 2")), input);
        assert_eq!(one, two, "{line}");
        let got = parse_rows(&one);
        assert_eq!(got.len(), frames, "{line}");
        let skip = usize::from(args.contains("group-by"));
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            assert_eq!(g[skip..], w[..], "{line}: frame {k}");
            if skip == 1 {
                assert_eq!(g[0], k as f64);
            }
        }
    }
}

/// Lines of `width` numbers drawn from extreme values (zeros, subnormals, huge magnitudes).
fn extreme_lines(n: usize, width: usize, seed: u64) -> String {
    const VALUES: [&str; 12] = [
        "0",
        "-0",
        "1",
        "-1",
        "5e-324",
        "-2.2e-308",
        "1e-160",
        "1e154",
        "1.7e308",
        "-1.7e308",
        "3.4e38",
        "0.5",
    ];
    let mut s = seed;
    let mut out = String::new();
    for _ in 0..n {
        let row: Vec<&str> = (0..width)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                VALUES[(s >> 33) as usize % VALUES.len()]
            })
            .collect();
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

#[test]
fn extreme_numbers_give_rotations_or_located_errors_never_a_panic() {
    for (args, width) in [
        ("align --pairs 3 --to quat-xyzw --rssd --sensitivity", 18),
        (
            "align --pairs 2 --weights 13-14 --primary --to matrix --rssd",
            14,
        ),
        ("align --to ypr --rssd", 6),
        (
            "ahrs --filter madgwick --rate 1e6 --mag 7-9 --to quat-wxyz",
            9,
        ),
        (
            "ahrs --filter mahony --rate 0.001 --mag 7-9 --initial triad --bias --to rotvec",
            9,
        ),
        (
            "ahrs --filter madgwick --rate 100 --step exact --to euler:zxz",
            6,
        ),
    ] {
        for seed in 0..8 {
            let input = extreme_lines(200, width, seed);
            for extra in ["", " --skip-invalid"] {
                if extra.is_empty() || !args.contains("--rate") {
                    let r = rot(&argv(&format!("{args}{extra}")), input.as_bytes());
                    assert!(r.status == 0 || r.status == 2, "{args}: {}", r.stderr);
                    for line in r.stderr.lines() {
                        assert!(
                            line.starts_with("error: line ")
                                || line.starts_with("warning: line ")
                                || line.starts_with("warning: skipped "),
                            "{args} (seed {seed}): {line}"
                        );
                    }
                    for row in r.stdout.lines() {
                        assert!(
                            row.split(',')
                                .all(|x| x.parse::<f64>().is_ok_and(f64::is_finite)),
                            "{args} (seed {seed}): {row}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn f32_sets_are_rot_cores_f32_align_vectors_bit_for_bit() {
    let input = data("mocap-markers.csv");
    let out = rot_ok(
        &argv(
            "align --f32 --header --pairs 4 --a Marker1:X..Marker4:Z --b Model1:X..Model4:Z \
             --weights Weight1..Weight4 --to quat-xyzw --rssd",
        ),
        &input,
    );
    let (tin, tout) = (Table::parse(&input), Table::parse(&out));
    use rot_core::glam::Vec3;
    // The numbers as the CLI reads them: the text, correctly rounded to f32.
    let f = |k: usize, name: &str| -> f32 { tin.rows[k][tin.col(name)].parse().unwrap() };
    let v = |k: usize, p: &str, i: usize| {
        Vec3::new(
            f(k, &format!("{p}{i}:X")),
            f(k, &format!("{p}{i}:Y")),
            f(k, &format!("{p}{i}:Z")),
        )
    };
    for k in 0..tin.rows.len() {
        let a: Vec<Vec3> = (1..=4).map(|i| v(k, "Marker", i)).collect();
        let b: Vec<Vec3> = (1..=4).map(|i| v(k, "Model", i)).collect();
        let w: Vec<f32> = (1..=4).map(|i| f(k, &format!("Weight{i}"))).collect();
        let al = rot_core::Rotation::align_vectors(&a, &b, Some(&w)).unwrap();
        let got: Vec<f32> = (2..7).map(|i| tout.rows[k][i].parse().unwrap()).collect();
        assert_eq!(got[..4], al.rotation.canonical().to_xyzw(), "row {k}");
        assert_eq!(got[4], al.rssd, "row {k}");
    }
}
