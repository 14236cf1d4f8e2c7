//! Tables shaped like real exports (tests/data/generate_tables.py): the rotation's columns
//! picked by name, index or range, every other field passed through byte for byte, headers,
//! quoting, delimiters, and the errors of each; results against scipy's.

mod common;
use common::*;

use std::f64::consts::PI;

fn path(name: &str) -> String {
    data_path(name).to_str().unwrap().to_string()
}

/// Splits a CSV line into raw fields (quotes kept), as RFC 4180 reads it.
fn fields(line: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => {
                quoted = !quoted;
                out.last_mut().unwrap().push(c);
            }
            ',' if !quoted => out.push(String::new()),
            _ => out.last_mut().unwrap().push(c),
        }
    }
    out
}

/// Runs `rot ARGS FILE` (no stdin) and asserts success with an empty stderr.
fn run_file(args: &[&str], file: &str) -> String {
    let mut a = args.to_vec();
    let p = path(file);
    a.push(&p);
    rot_ok(&a, "")
}

/// Checks that output line `k` holds input line `k`'s fields except `taken` (0-based input
/// fields), byte for byte, with `width` numbers where the first taken field was; returns
/// the numbers of each line.
fn check_pass_through(input: &str, output: &str, taken: &[usize], width: usize) -> Vec<Vec<f64>> {
    let first = *taken.iter().min().unwrap();
    let mut rows = Vec::new();
    let (ins, outs): (Vec<&str>, Vec<&str>) = (input.lines().collect(), output.lines().collect());
    assert_eq!(ins.len(), outs.len(), "one output line per input line");
    for (i, o) in ins.iter().zip(&outs) {
        let fi = fields(i);
        let fo = fields(o);
        let kept: Vec<&String> = fi
            .iter()
            .enumerate()
            .filter(|(k, _)| !taken.contains(k))
            .map(|(_, f)| f)
            .collect();
        assert_eq!(fo.len(), kept.len() + width, "{o}");
        let before = kept.iter().take_while(|_| true).count().min(first);
        let mut expect: Vec<&str> = kept.iter().map(|s| s.as_str()).collect();
        let nums: Vec<String> = fo[before..before + width].to_vec();
        expect.splice(before..before, nums.iter().map(|s| s.as_str()));
        assert_eq!(fo, expect, "pass-through fields byte for byte");
        rows.push(nums.iter().map(|x| x.parse().unwrap()).collect());
    }
    rows
}

#[test]
fn flight_log_scalar_first_to_yaw_pitch_roll_degrees_keeps_timestamps() {
    let out = run_file(
        &argv("convert --header --columns q[0]..q[3] --from quat-wxyz --to ypr --degrees"),
        "flight-log.csv",
    );
    let input = data("flight-log.csv");
    let (header, body) = out.split_once('\n').unwrap();
    assert_eq!(
        header,
        "timestamp,yaw,pitch,roll,delta_q_reset[0],delta_q_reset[1],delta_q_reset[2],\
         delta_q_reset[3],quat_reset_counter"
    );
    let (_, in_body) = input.split_once('\n').unwrap();
    let got = check_pass_through(in_body, body, &[1, 2, 3, 4], 3);
    let w = worst(&got, &read_csv("flight-log.ypr-deg.csv"), |g, w| {
        euler_diff(g, w, 360.0)
    });
    eprintln!("flight log, ypr degrees: worst {w:e}");
    assert!(w <= 1e-13, "{w:e}"); // measured 6.4e-14
                                  // The same by index and by an index range.
    for cols in ["2-5", "2,3,4,5", "2..5"] {
        let args = format!("convert --header --columns {cols} --from quat-wxyz --to ypr --degrees");
        let again = run_file(&argv(&args), "flight-log.csv");
        assert_eq!(again, out, "--columns {cols}");
    }
}

#[test]
fn ros_export_by_field_names_keeps_nanosecond_stamps_exactly() {
    let out = run_file(
        &argv(
            "convert --header --columns field.pose.orientation.x..field.pose.orientation.w \
             --from quat-xyzw --to ypr",
        ),
        "ros-pose.csv",
    );
    let input = data("ros-pose.csv");
    let (header, body) = out.split_once('\n').unwrap();
    assert!(
        header.ends_with("field.pose.position.z,yaw,pitch,roll"),
        "{header}"
    );
    assert!(header.starts_with("%time,field.header.seq,field.header.stamp,"));
    let (_, in_body) = input.split_once('\n').unwrap();
    let got = check_pass_through(in_body, body, &[7, 8, 9, 10], 3);
    let w = worst(&got, &read_csv("ros-pose.ypr.csv"), |g, w| {
        euler_diff(g, w, 2.0 * PI)
    });
    eprintln!("ROS export, ypr: worst {w:e}");
    assert!(w <= 5e-16, "{w:e}"); // measured 3.3e-16
                                  // 19-digit stamps are text, never floats: the first one, exactly.
    assert!(body.starts_with("1700000000158024689,0,1700000000156790122,map,"));
}

#[test]
fn ros2_csv_without_header_by_index_to_matrix() {
    let out = run_file(
        &argv("convert --columns 7-10 --from quat-xyzw --to matrix"),
        "ros2-pose.csv",
    );
    let got = check_pass_through(&data("ros2-pose.csv"), &out, &[6, 7, 8, 9], 9);
    let w = worst(&got, &read_csv("ros2-pose.matrix.csv"), max_diff);
    eprintln!("ROS 2 export, matrix: worst {w:e}");
    assert!(w <= 4.5e-16, "{w:e}");
}

#[test]
fn mocap_names_with_commas_and_quotes_pass_through_exactly() {
    let out = run_file(
        &[
            "convert",
            "--header",
            "--columns",
            r#""Hand, L:qx".."Hand, L:qw""#,
            "--from",
            "quat-xyzw",
            "--to",
            "rotvec",
        ],
        "mocap.csv",
    );
    let input = data("mocap.csv");
    let (header, body) = out.split_once('\n').unwrap();
    assert_eq!(
        header,
        r#"Frame,Time (Seconds),Name,rx,ry,rz,"Hand, L:X","Hand, L:Y","Hand, L:Z",Marker "quality""#
    );
    let (_, in_body) = input.split_once('\n').unwrap();
    let got = check_pass_through(in_body, body, &[3, 4, 5, 6], 3);
    let w = worst(&got, &read_csv("mocap.rotvec.csv"), max_diff);
    eprintln!("mocap export, rotvec: worst {w:e}");
    assert!(w <= 4.5e-16, "{w:e}");
    assert!(body
        .lines()
        .next()
        .unwrap()
        .starts_with(r#"1,0.000000,"Hand ""L"", left","#));
    assert!(
        body.lines().next().unwrap().ends_with(",1.326127,"),
        "an empty last field is kept"
    );
    // The names one by one, quoted.
    let again = run_file(
        &[
            "convert",
            "--header",
            "--columns",
            r#""Hand, L:qx", "Hand, L:qy","Hand, L:qz","Hand, L:qw""#,
            "--from",
            "quat-xyzw",
            "--to",
            "rotvec",
        ],
        "mocap.csv",
    );
    assert_eq!(again, out);
}

#[test]
fn tab_semicolon_and_whitespace_delimiters_are_detected_or_given() {
    let csv = data("flight-log.csv");
    let args = argv("convert --header --columns 2-5 --from quat-wxyz --to ypr");
    let want = rot_ok(&args, &csv);
    for (sep, name) in [
        ("\t", "tab"),
        (";", "semicolon"),
        (" ", "space"),
        ("   ", "space"),
    ] {
        let input = csv.replace(',', sep);
        let out = rot_ok(&args, &input);
        let out_sep = if name == "space" { " " } else { sep };
        assert_eq!(out, want.replace(',', out_sep), "detected {name}");
        let mut given = args.to_vec();
        given.extend(["--delimiter", name]);
        assert_eq!(rot_ok(&given, &input), out, "--delimiter {name}");
        // --format csv writes commas whatever came in.
        let mut csv_out = args.to_vec();
        csv_out.extend(["--format", "csv"]);
        assert_eq!(rot_ok(&csv_out, &input), want, "{name} in, CSV out");
    }
    // A semicolon file with decimal points and a comma inside a quoted field.
    let out = rot_ok(
        &argv("convert --columns 2-5 --from quat-wxyz --to quat-wxyz"),
        "1;0;0;0;1;\"a;b, c\"\n",
    );
    assert_eq!(out, "1;0.0;0.0;0.0;1.0;\"a;b, c\"\n");
    // CRLF line ends: the same rows.
    assert_eq!(rot_ok(&args, &csv.replace('\n', "\r\n")), want);
}

#[test]
fn integer_time_columns_pass_through_as_their_exact_text() {
    // 19-digit nanoseconds, a leading zero, a sign, spaces, an empty field and a quoted stamp:
    // none is read as a number, each is written back as it was.
    let input = "1700000000123456789, 007 ,-5,,\"1700000000123456790\",0,0,0,1\n";
    let out = rot_ok(
        &argv("convert --columns 6-9 --from quat-xyzw --to quat-wxyz"),
        input,
    );
    assert_eq!(
        out,
        "1700000000123456789, 007 ,-5,,\"1700000000123456790\",1.0,0.0,0.0,0.0\n"
    );
    assert_eq!(
        rot_cli::input::parse_i64(b"1700000000123456789"),
        Some(1_700_000_000_123_456_789)
    );
}

#[test]
fn json_lines_keep_integer_stamps_as_numbers_and_names_as_keys() {
    let out = run_file(
        &argv(
            "convert --header --columns field.pose.orientation.x..field.pose.orientation.w \
             --from quat-xyzw --to quat-wxyz --format jsonl",
        ),
        "ros-pose.csv",
    );
    let first = out.lines().next().unwrap();
    assert!(
        first.starts_with(
            r#"{"%time":1700000000158024689,"field.header.seq":0,"field.header.stamp":1700000000156790122,"field.header.frame_id":"map","field.pose.position.x":-0.9558533134111782,"#
        ),
        "{first}"
    );
    assert!(
        first.contains(r#","qw":0.7521414608694811,"qx":0.10584909629804762,"#),
        "{first}"
    );
    assert!(first.ends_with('}'));
    assert_eq!(out.lines().count(), 16, "no header line in JSON lines");
    // Without a header: arrays; plain lines: objects keyed by the output's names.
    let out = rot_ok(
        &argv("convert --columns 2-5 --from quat-xyzw --to ypr --format jsonl"),
        "\"a\",0,0,0,1\n",
    );
    assert_eq!(out, "[\"a\",0.0,0.0,0.0]\n");
    let out = rot_ok(
        &argv("convert --from quat-xyzw --to ypr --format jsonl"),
        "0,0,0,1\n",
    );
    assert_eq!(out, "{\"yaw\":0.0,\"pitch\":0.0,\"roll\":0.0}\n");
}

#[test]
fn precision_and_tsv_and_names() {
    let out = rot_ok(
        &[
            "convert", "--header", "--columns", "2-5", "--from", "quat-wxyz", "--to", "ypr",
            "--degrees", "--precision", "6", "--format", "tsv", "--names", "psi,theta,phi",
        ],
        "t,qw,qx,qy,qz\n10,0.8223631719059994,0.3604234056503559,0.43967973954090955,0.022260026714733816\n",
    );
    assert_eq!(out, "t\tpsi\ttheta\tphi\n10\t30\t45\t60\n");
    let out = rot_ok(
        &argv("convert --from euler:ZYX --to quat-wxyz --degrees --precision 3"),
        "30,45,60\n",
    );
    assert_eq!(out, "0.822,0.36,0.44,0.0223\n");
}

#[test]
fn column_errors_say_what_is_wrong() {
    let q = ["convert", "--from", "quat-xyzw", "--to", "ypr"];
    let with = |extra: &[&'static str]| {
        let mut a = q.to_vec();
        a.extend_from_slice(extra);
        a
    };
    let header = "t,qx,qy,qz,qw\n1,0,0,0,1\n";
    for (args, input, want) in [
        (
            with(&["--header", "--columns", "x..w"]),
            header,
            "error: --columns 'x..w': no column named \"x\"; the header has 5 columns: \"t\", \"qx\", \"qy\", \"qz\", \"qw\"\n",
        ),
        (
            with(&["--header", "--columns", "2-4"]),
            header,
            "error: --columns '2-4' selects 3 columns; quat-xyzw (x, y, z, w) needs 4\n",
        ),
        (
            with(&["--columns", "qx..qw"]),
            header,
            "error: --columns 'qx..qw': column names need --header (or give 1-based column numbers)\n",
        ),
        (
            with(&["--columns", "3-6"]),
            "1,0,0,0,1\n",
            "error: --columns '3-6': there is no column 6, line 1 has 5\n",
        ),
        (
            with(&["--header", "--columns", "2-5"]),
            "t,qx,qy,qx,qw\n1,0,0,0,1\n",
            "error: line 1, column 9: the header repeats the name \"qx\" (columns 2 and 4)\n",
        ),
        (
            with(&["--columns", "2,2,3,4"]),
            "1,0,0,0,1\n",
            "error: column 2 is read twice\n",
        ),
        (
            with(&["--header", "--names", "a,b"]),
            header,
            "error: --names gives 2 names; the output has 3 columns (yaw,pitch,roll)\n",
        ),
        (
            with(&["--names", "a,b,c"]),
            header,
            "error: --names names the header's new columns: it needs --header\n",
        ),
        (
            with(&["--columns", "0-3"]),
            header,
            "error: --columns '0-3': columns are numbered from 1\n",
        ),
    ] {
        let (out, err) = fails(&args, input);
        assert_eq!(out, "", "{args:?}");
        assert_eq!(err, want, "{args:?}");
    }
}

#[test]
fn bad_table_lines_are_located_and_the_rows_before_written() {
    let args = argv("convert --header --columns qx..qw --from quat-xyzw --to quat-xyzw");
    let head = "name,qx,qy,qz,qw,note\n\"é, x\",0,0,0,1,ok\n";
    let good = "name,qx,qy,qz,qw,note\n\"é, x\",0.0,0.0,0.0,1.0,ok\n";
    for (bad, want) in [
        ("a,0,0,0,1", "line 3, column 10: expected 6 fields (as the header has), found 5"),
        ("a,0,0,0,1,x,y", "line 3, column 13: expected 6 fields (as the header has), found 7"),
        ("\"é, x\",0,0,z,1,ok", "line 3, column 12: \"z\" is not a number"),
        ("\"é, x\",0,0,,1,ok", "line 3, column 12: empty field (a number is missing)"),
        ("\"é, x\",0,0,0,0,ok", "line 3, column 8: quaternion is zero, it has no rotation"),
        ("\"é, x,0,0,0,1,ok", "line 3, column 1: quoted field is not closed on its line (a field may not span lines)"),
        ("\"é\" x,0,0,0,1,ok", "line 3, column 5: text after the closing quote of a quoted field (write a quote inside one as \"\")"),
        ("a,0,nan,0,1,ok", "line 3, column 5: \"nan\" is not a finite number"),
        ("a,0, \"0.5\" ,0,1e999,ok", "line 3, column 15: \"1e999\" is too large for f64"),
    ] {
        let input = format!("{head}{bad}\n\"é, x\",0,0,0,1,ok\n");
        let (out, err) = fails(&args, &input);
        assert_eq!(out, good, "{bad}");
        assert_eq!(err, format!("error: {want}\n"), "{bad}");
        // --skip-invalid goes on past it.
        let mut skip = args.to_vec();
        skip.push("--skip-invalid");
        let r = rot(&skip, input.as_bytes());
        assert_eq!(r.status, 0);
        assert_eq!(r.stdout, format!("{good}\"é, x\",0.0,0.0,0.0,1.0,ok\n"));
        assert_eq!(
            r.stderr,
            format!("warning: {want} (line skipped)\nwarning: skipped 1 invalid line, 2 rows converted\n")
        );
    }
    // Without a header the first line sets the count.
    let (out, err) = fails(
        &argv("convert --columns 1-4 --from quat-xyzw --to quat-xyzw"),
        "0,0,0,1,a\n0,0,0,1\n",
    );
    assert_eq!(out, "0.0,0.0,0.0,1.0,a\n");
    assert_eq!(
        err,
        "error: line 2, column 8: expected 5 fields (as the first line has), found 4\n"
    );
}

#[test]
fn f32_tables_read_the_same_columns() {
    let out = run_file(
        &argv("convert --f32 --header --columns q[0]..q[3] --from quat-wxyz --to ypr --degrees"),
        "flight-log.csv",
    );
    let (_, body) = out.split_once('\n').unwrap();
    let (_, in_body) = data("flight-log.csv")
        .split_once('\n')
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .unwrap();
    let got = check_pass_through(&in_body, body, &[1, 2, 3, 4], 3);
    let w = worst(&got, &read_csv("flight-log.ypr-deg.csv"), |g, w| {
        euler_diff(g, w, 360.0)
    });
    eprintln!("flight log --f32: worst {w:e} degrees");
    assert!(w <= 2e-5, "{w:e}"); // measured 1.4e-5 (2.5e-7 rad)
}

#[test]
fn slerp_and_inverse_read_tables_too() {
    // slerp: one output row per t, each with the pass-through fields.
    let out = rot_ok(
        &argv("slerp --header --t 0,1 --columns a1..b4 --quat-order wxyz"),
        "t,a1,a2,a3,a4,b1,b2,b3,b4,note\n5,1,0,0,0,0,0,0,1,\"x, y\"\n",
    );
    assert_eq!(
        out,
        "t,qw,qx,qy,qz,note\n5,1.0,0.0,0.0,0.0,\"x, y\"\n5,0.0,0.0,0.0,1.0,\"x, y\"\n"
    );
    let out = rot_ok(
        &["inverse", "--columns", "2-5", "--from", "quat-xyzw"],
        "a,0,0,0.6,0.8,b\n",
    );
    assert_eq!(out, "a,0.0,0.0,-0.6,0.8,b\n");
    let r = rot(
        &argv("mean --columns 1-4 --from quat-xyzw --group-by 4"),
        b"0,0,0,1\n",
    );
    assert_eq!(r.status, 2);
    assert_eq!(
        r.stderr,
        "error: column 4 is both read as a number and the group\n"
    );
}
