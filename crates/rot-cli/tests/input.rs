//! Input format and bad input: CRLF, BOM, comments, header, separators; every bad-input case
//! with its message, line, column and exit status, and nothing lost before it.

mod common;
use common::*;

const Q2W: [&str; 5] = ["convert", "--from", "quat-xyzw", "--to", "quat-wxyz"];

#[test]
fn crlf_bom_comments_blank_lines_and_separators_are_accepted() {
    let input = "\u{feff}0,0,0,1\r\n# a comment\r\n\r\n   \t\n0 0 1 1 # trailing comment\r\n\
                 0,\t0 , 1, 1\n0\t0\t1\t1\r\n 0, 0 0,1";
    let out = rot_ok(&Q2W, input);
    let half = "0.7071067811865475,0.0,0.0,0.7071067811865475\n";
    assert_eq!(
        out,
        format!("1.0,0.0,0.0,0.0\n{half}{half}{half}1.0,0.0,0.0,0.0\n")
    );
}

#[test]
fn header_reads_the_first_line_and_writes_the_output_names_even_with_a_bom() {
    let out = rot_ok(
        &argv("convert --from quat-xyzw --to quat-wxyz --header"),
        "\u{feff}x,y,z,w\r\n0,0,0,1\r\n",
    );
    assert_eq!(out, "qw,qx,qy,qz\n1.0,0.0,0.0,0.0\n");
    // Without --header the header is bad input at line 1, column 1 (the BOM is not counted).
    let (out, err) = fails(&Q2W, "\u{feff}x,y,z,w\n0,0,0,1\n".as_bytes());
    assert_eq!(out, "");
    assert_eq!(err, "error: line 1, column 1: \"x\" is not a number\n");
}

#[test]
fn empty_input_gives_empty_output_and_exit_0() {
    for input in ["", "\n", "# only a comment\n\n", "\u{feff}", "\r\n"] {
        let r = rot(&Q2W, input.as_bytes());
        assert_eq!(
            (r.status, r.stdout.as_str(), r.stderr.as_str()),
            (0, "", ""),
            "{input:?}"
        );
    }
    let r = rot(&["convert", "--from", "x", "--to", "matrix"], b"");
    assert_eq!(r.status, 2);
}

#[test]
fn columns_are_character_positions_after_the_bom() {
    let (_, err) = fails(&Q2W, "\u{feff}0,0,x,1\n".as_bytes());
    assert_eq!(err, "error: line 1, column 5: \"x\" is not a number\n");
    let (_, err) = fails(&Q2W, "0,ü,0,1\n".as_bytes());
    assert_eq!(err, "error: line 1, column 3: \"ü\" is not a number\n");
}

/// Each bad-input case: (input line, args, expected stderr after "error: line 2, ").
fn bad_cases() -> Vec<(&'static [u8], Vec<&'static str>, &'static str)> {
    let q = Q2W.to_vec();
    let m = vec!["convert", "--from", "matrix", "--to", "quat-xyzw"];
    let aa = vec!["convert", "--from", "axis-angle", "--to", "quat-xyzw"];
    vec![
        (b"0,0,abc,1", q.clone(), "column 5: \"abc\" is not a number"),
        (b"0,0,1", q.clone(), "column 6: expected 4 numbers (quat-xyzw: x, y, z, w), found 3"),
        (b"1 2 3 4 5 ", q.clone(), "column 9: expected 4 numbers (quat-xyzw: x, y, z, w), found 5"),
        (b"0,nan,0,1", q.clone(), "column 3: \"nan\" is not a finite number"),
        (b"0,0,-inf,1", q.clone(), "column 5: \"-inf\" is not a finite number"),
        (b"0,0,1e999,1", q.clone(), "column 5: \"1e999\" is too large for f64"),
        (b"0,0,,1", q.clone(), "column 5: empty field (a number is missing)"),
        (b",0,0,0,1", q.clone(), "column 1: empty field (a number is missing)"),
        (b"0,0,0,1,", q.clone(), "column 9: empty field (a number is missing)"),
        (b"0,0,0,0", q.clone(), "column 1: quaternion is zero, it has no rotation"),
        (b"  0 0 0 0", q.clone(), "column 3: quaternion is zero, it has no rotation"),
        (b"0,0,\x00\x01\xff,1", q.clone(), "column 5: \"\\0\\u{1}\u{fffd}\" is not a number"),
        (b"0x1p3,0,0,1", q.clone(), "column 1: \"0x1p3\" is not a number"),
        (b"0,1,0,0,1,0,0,0,1", m.clone(), "column 1: matrix is not orthonormal: max |M^T M - I| = 1.000e0 exceeds the tolerance 1e-6 (--orthonormalize takes the nearest rotation)"),
        (b"-1,0,0,0,1,0,0,0,1", m.clone(), "column 1: matrix is a reflection (determinant < 0), not a rotation"),
        (b"0,0,0,1", aa, "column 1: axis is zero, it has no direction"),
    ]
}

#[test]
fn each_bad_input_reports_line_column_and_exits_2_after_writing_every_row_before() {
    for (bad, args, expected) in bad_cases() {
        let valid = if args[2] == "matrix" {
            "1,0,0,0,1,0,0,0,1\n"
        } else if args[2] == "axis-angle" {
            "0,0,1,0\n"
        } else {
            "0,0,0,1\n"
        };
        let mut input = valid.as_bytes().to_vec();
        input.extend_from_slice(bad);
        input.extend_from_slice(b"\n");
        input.extend_from_slice(valid.as_bytes());
        let (out, err) = fails(&args, &input);
        assert_eq!(
            out.lines().count(),
            1,
            "the row before the bad line is written: {expected}"
        );
        assert_eq!(err, format!("error: line 2, {expected}\n"));
    }
}

#[test]
fn f32_overflow_is_reported_for_f32() {
    let mut args = Q2W.to_vec();
    args.push("--f32");
    let (_, err) = fails(&args, b"0,0,1e39,1\n");
    assert_eq!(
        err,
        "error: line 1, column 5: \"1e39\" is too large for f32\n"
    );
}

#[test]
fn skip_invalid_reports_each_bad_line_and_converts_the_rest() {
    let mut input = Vec::new();
    let mut expected_err = String::new();
    let mut good = 0;
    for (k, (bad, _, msg)) in bad_cases()
        .into_iter()
        .filter(|c| c.1[2] == "quat-xyzw")
        .enumerate()
    {
        input.extend_from_slice(bad);
        input.push(b'\n');
        input.extend_from_slice(b"0,0,1,1\n");
        good += 1;
        expected_err.push_str(&format!(
            "warning: line {}, {msg} (line skipped)\n",
            2 * k + 1
        ));
    }
    let skipped = expected_err.lines().count();
    expected_err.push_str(&format!(
        "warning: skipped {skipped} invalid lines, {good} rows converted\n"
    ));
    let mut args = Q2W.to_vec();
    args.push("--skip-invalid");
    let r = rot(&args, &input);
    assert_eq!(r.status, 0);
    assert_eq!(r.stderr, expected_err);
    assert_eq!(
        r.stdout,
        "0.7071067811865475,0.0,0.0,0.7071067811865475\n".repeat(good)
    );
}

#[test]
fn a_line_longer_than_1_mib_is_an_error_and_skip_invalid_goes_past_10_mb() {
    let mut input = b"0,0,0,1\n".to_vec();
    input.extend(std::iter::repeat_n(b'7', 10 << 20));
    input.extend_from_slice(b"\n0,0,1,1\n");
    let (out, err) = fails(&Q2W, &input);
    assert_eq!(out, "1.0,0.0,0.0,0.0\n");
    assert_eq!(
        err,
        "error: line 2, column 1: line is 10485760 bytes long, more than the limit of \
         1048576 bytes (1 MiB)\n"
    );
    let mut args = Q2W.to_vec();
    args.push("--skip-invalid");
    let r = rot(&args, &input);
    assert_eq!(r.status, 0);
    assert_eq!(
        r.stdout,
        "1.0,0.0,0.0,0.0\n0.7071067811865475,0.0,0.0,0.7071067811865475\n"
    );
    assert!(r
        .stderr
        .starts_with("warning: line 2, column 1: line is 10485760 bytes long"));
    // Exactly at the limit is fine (it is a bad number, not a too-long line).
    let mut input = vec![b'1'; 1 << 20];
    input.push(b'\n');
    let (_, err) = fails(&Q2W, &input);
    assert!(err.starts_with("error: line 1, column 1: \"1111"), "{err}");
}

#[test]
fn nothing_is_lost_before_an_error_deep_in_the_stream() {
    let n = 50_000;
    let mut input = "0.1,0.2,0.3,0.4\n".repeat(n);
    input.push_str("0.1,0.2,0.3\n0.1,0.2,0.3,0.4\n");
    let (out, err) = fails(&Q2W, input.as_bytes());
    assert_eq!(out.lines().count(), n);
    assert!(out.ends_with('\n'));
    assert_eq!(
        err,
        format!(
            "error: line {}, column 12: expected 4 numbers (quat-xyzw: x, y, z, w), found 3\n",
            n + 1
        )
    );
}

#[test]
fn unknown_representations_and_sequences_exit_2() {
    for (from, msg) in [
        ("quaternion", "quat-xyzw (scalar last) or quat-wxyz"),
        ("euler:ZZY", "consecutive axes must differ"),
        ("euler:ZyX", "mixed case"),
        ("euler:ZYXZ", "exactly three axis letters"),
        ("mat4", "unknown representation \"mat4\""),
        ("mat4", "or pose-xyzw, pose-wxyz, matrix4, exp6 (poses)"),
    ] {
        let r = rot(
            &["convert", "--from", from, "--to", "quat-xyzw"],
            b"0,0,0,1\n",
        );
        assert_eq!(r.status, 2, "{from}");
        assert_eq!(r.stdout, "");
        assert!(r.stderr.starts_with("error: invalid value"), "{}", r.stderr);
        assert!(r.stderr.contains(msg), "{from}: {}", r.stderr);
    }
}

#[test]
fn a_file_argument_reads_the_file_and_dash_reads_stdin() {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("rot-cli-input.csv");
    std::fs::write(&path, "0,0,1,1\n0,0,0,1\n").unwrap();
    let mut args = Q2W.to_vec();
    let p = path.to_str().unwrap();
    args.push(p);
    // stderr is not a terminal here, so no progress bar: stderr stays empty.
    let out = rot_ok(&args, "");
    assert_eq!(
        out,
        "0.7071067811865475,0.0,0.0,0.7071067811865475\n1.0,0.0,0.0,0.0\n"
    );
    let mut args = Q2W.to_vec();
    args.push("-");
    assert_eq!(rot_ok(&args, "0,0,0,1\n"), "1.0,0.0,0.0,0.0\n");
    let mut args = Q2W.to_vec();
    args.push("/nonexistent/rot-input.csv");
    let r = rot(&args, b"");
    assert_eq!(r.status, 1);
    assert!(r
        .stderr
        .starts_with("error: cannot open /nonexistent/rot-input.csv"));
}

#[test]
fn orthonormalize_takes_the_nearest_rotation_but_still_refuses_reflections() {
    let drifted = "1.001,0.002,0,-0.001,0.999,0,0,0,1.0005\n";
    let r = rot(
        &["convert", "--from", "matrix", "--to", "quat-xyzw"],
        drifted.as_bytes(),
    );
    assert_eq!(r.status, 2);
    let out = rot_ok(
        &argv("convert --from matrix --to matrix --orthonormalize"),
        drifted,
    );
    let m = &parse_rows(&out)[0];
    // The nearest rotation (polar factor) is a turn about z by atan2(-0.003, 2.0) ≈ -1.5e-3.
    for (i, j) in [(0, 0), (1, 1), (2, 2)] {
        assert!((m[3 * i + j] - 1.0).abs() < 2e-6);
    }
    assert!(
        (m[1] + m[3]).abs() < 1e-15,
        "antisymmetric part only: {m:?}"
    );
    let r = rot(
        &argv("convert --from matrix --to quat-xyzw --orthonormalize"),
        b"-1,0,0,0,1,0,0,0,1\n",
    );
    assert_eq!(r.status, 2);
    assert!(r.stderr.contains("reflection"), "{}", r.stderr);
}
