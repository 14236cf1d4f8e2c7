//! Hostile input the other tests do not cover: whole files of binary junk, a 10 MB line in
//! bounded memory, truncated last lines, separators that are not separators, CR-only and
//! CRLF line ends in error positions, a closed output pipe. Each gets a clear message with
//! line and column (or a clean result), and every valid row before the fault is written.

mod common;
use common::*;

use std::io::{Read, Write};

const Q2W: [&str; 5] = ["convert", "--from", "quat-xyzw", "--to", "quat-wxyz"];
const ID_WXYZ: &str = "1.0,0.0,0.0,0.0\n";

/// Pseudo-random bytes (splitmix64), all 256 values.
fn junk(n: usize, seed: u64) -> Vec<u8> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (z ^ (z >> 31)) as u8
        })
        .collect()
}

/// `error: line L, column C: MSG` → (L, C, MSG).
fn located(err: &str) -> (usize, usize, String) {
    let rest = err.strip_prefix("error: line ").expect(err);
    let (l, rest) = rest.split_once(", column ").expect(err);
    let (c, msg) = rest.split_once(": ").expect(err);
    (
        l.parse().unwrap(),
        c.parse().unwrap(),
        msg.trim_end().to_string(),
    )
}

#[test]
fn binary_junk_gets_one_located_message_and_the_rows_before_it() {
    for seed in 0..20 {
        let mut input = b"0,0,0,1\n0 0 0 1\n".to_vec();
        input.extend(junk(64 << 10, seed));
        let r = rot(&Q2W, &input);
        assert_eq!(r.status, 2, "seed {seed}");
        assert_eq!(r.stdout, ID_WXYZ.repeat(2), "seed {seed}");
        // One line, located on the junk (line 3 or later), UTF-8 (the field is quoted
        // with replacement characters and escapes).
        assert_eq!(r.stderr.lines().count(), 1, "{}", r.stderr);
        let (line, col, msg) = located(&r.stderr);
        assert!(line >= 3, "{}", r.stderr);
        assert!(col >= 1);
        assert!(
            msg.ends_with("is not a number")
                || msg.starts_with("expected 4 numbers")
                || msg.starts_with("empty field")
                || msg.ends_with("is not a finite number"),
            "{msg}"
        );
        // The quoted field is at most 40 characters (and an ellipsis).
        assert!(msg.chars().count() < 120, "{msg}");
    }
}

#[test]
fn utf16_and_nul_filled_input_is_refused_at_line_1_column_1() {
    // "0,0,0,1" in UTF-16LE with its byte-order mark: not a UTF-8 BOM, not numbers.
    let mut utf16 = vec![0xFF, 0xFE];
    for b in b"0,0,0,1\n" {
        utf16.extend([*b, 0]);
    }
    let r = rot(&Q2W, &utf16);
    assert_eq!(r.status, 2);
    assert_eq!(r.stdout, "");
    let (line, col, msg) = located(&r.stderr);
    assert_eq!((line, col), (1, 1));
    assert!(msg.ends_with("is not a number"), "{msg}");
    let r = rot(&Q2W, &[0u8; 1000]);
    assert_eq!(r.status, 2);
    assert!(
        r.stderr.starts_with("error: line 1, column 1: \"\\0\\0\\0"),
        "{}",
        r.stderr
    );
}

/// Streams `input` into `rot ARGS` through a pipe; returns (status, stdout, stderr, peak RSS
/// in KiB from /proc, read once all input is in).
fn piped(args: &[&str], input: Vec<u8>) -> (i32, String, String, Option<u64>) {
    let mut child = spawn(args);
    let pid = child.id();
    let mut stdin = child.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || {
        for chunk in input.chunks(1 << 16) {
            if stdin.write_all(chunk).is_err() {
                break;
            }
        }
        let hwm = peak_rss_kib(pid);
        drop(stdin);
        hwm
    });
    let out = read_text(child.stdout.take().unwrap());
    let err = read_text(child.stderr.take().unwrap());
    let status = child.wait().unwrap().code().unwrap();
    (status, out, err, feeder.join().unwrap())
}

/// All that `pipe` gives until it closes, as UTF-8.
fn read_text(mut pipe: impl Read) -> String {
    let mut text = String::new();
    pipe.read_to_string(&mut text).unwrap();
    text
}

#[test]
fn a_10_mb_single_line_is_refused_in_bounded_memory_with_or_without_a_final_newline() {
    // Numbers that would parse (no early "not a number"): the line-length limit must fire.
    let field = b"0.5,";
    let mut long = Vec::with_capacity(10 << 20);
    while long.len() < 10 << 20 {
        long.extend_from_slice(field);
    }
    for newline in [true, false] {
        let mut input = b"0,0,0,1\n".to_vec();
        input.extend_from_slice(&long);
        if newline {
            input.push(b'\n');
        }
        let (status, out, err, hwm) = piped(&Q2W, input);
        assert_eq!(status, 2);
        assert_eq!(out, ID_WXYZ);
        assert_eq!(
            err,
            format!(
                "error: line 2, column 1: line is {} bytes long, more than the limit of \
                 1048576 bytes (1 MiB)\n",
                long.len()
            )
        );
        if let Some(kib) = hwm {
            eprintln!("peak RSS with a 10 MB line (newline {newline}): {kib} KiB");
            // The line buffer stops at 1 MiB; the rest is skipped as it streams by. The debug
            // binary alone peaks at 7.3-8.4 MiB (one short line, measured), so a run that held
            // the 10 MB line would pass 17 MiB; 12 MiB leaves room for the buffer only.
            assert!(kib < 12 * 1024, "peak RSS {kib} KiB");
        }
    }
}

#[test]
fn a_truncated_last_line_is_converted_or_located_like_any_other() {
    // Complete but unterminated: converted.
    let out = rot_ok(&Q2W, "0,0,0,1\n0,0,1,1");
    assert_eq!(
        out,
        format!("{ID_WXYZ}0.7071067811865475,0.0,0.0,0.7071067811865475\n")
    );
    // Cut inside a number, after a separator, inside a UTF-8 sequence, after a CR.
    for (tail, expected) in [
        (
            &b"0,0,0.7"[..],
            "line 2, column 8: expected 4 numbers (quat-xyzw: x, y, z, w), found 3",
        ),
        (
            b"0,0,1,",
            "line 2, column 7: empty field (a number is missing)",
        ),
        (
            b"0,0,1,\r",
            "line 2, column 7: empty field (a number is missing)",
        ),
        (b"0,0,1,1e", "line 2, column 7: \"1e\" is not a number"),
        (
            b"0,0,1,\xC3",
            "line 2, column 7: \"\u{fffd}\" is not a number",
        ),
        (b"0,0,1,-", "line 2, column 7: \"-\" is not a number"),
    ] {
        let mut input = b"0,0,0,1\n".to_vec();
        input.extend_from_slice(tail);
        let r = rot(&Q2W, &input);
        assert_eq!(r.status, 2, "{tail:?}");
        assert_eq!(r.stdout, ID_WXYZ, "{tail:?}");
        assert_eq!(r.stderr, format!("error: {expected}\n"), "{tail:?}");
    }
    assert_eq!(rot_ok(&Q2W, "0,0,0,1\n0,0,0,1\r"), ID_WXYZ.repeat(2));
}

#[test]
fn characters_that_are_not_separators_are_named_with_their_column() {
    for (line, expected) in [
        ("0;0;0;1", "column 1: \"0;0;0;1\" is not a number"),
        ("0|0|0|1", "column 1: \"0|0|0|1\" is not a number"),
        // A no-break space (U+00A0) is not whitespace here; the message shows it escaped,
        // and the column counts characters.
        ("0,\u{a0}0,0,1", "column 3: \"\\u{a0}0\" is not a number"),
        ("é,0,0,1", "column 1: \"é\" is not a number"),
        ("0, ,0,1", "column 4: empty field (a number is missing)"),
        ("0 ,, 0,1", "column 4: empty field (a number is missing)"),
        (
            "0,0,0,1,2",
            "column 9: expected 4 numbers (quat-xyzw: x, y, z, w), found 5",
        ),
    ] {
        let r = rot(&Q2W, format!("0\t0 , 0,1\n{line}\n").as_bytes());
        assert_eq!(r.status, 2, "{line:?}");
        assert_eq!(r.stdout, ID_WXYZ, "{line:?}");
        assert_eq!(r.stderr, format!("error: line 2, {expected}\n"), "{line:?}");
    }
}

#[test]
fn crlf_line_ends_give_the_same_messages_as_lf_and_cr_alone_is_not_a_line_end() {
    for bad in ["0,0,0,", "0,0,0", "0,0,x,1", "0,0,0,0", "1,2,3,4,5"] {
        let lf = rot(&Q2W, format!("0,0,0,1\n{bad}\n").as_bytes());
        let crlf = rot(&Q2W, format!("0,0,0,1\r\n{bad}\r\n").as_bytes());
        assert_eq!(lf.status, 2);
        assert_eq!(
            (crlf.status, &crlf.stdout, &crlf.stderr),
            (lf.status, &lf.stdout, &lf.stderr),
            "{bad:?}"
        );
    }
    // Old Mac line ends: one line of eight numbers, said so.
    let (out, err) = fails(&Q2W, b"0,0,0,1\r0,0,1,1\r");
    assert_eq!(out, "");
    assert_eq!(
        err,
        "error: line 1, column 9: expected 4 numbers (quat-xyzw: x, y, z, w), found 8\n"
    );
}

#[test]
fn empty_and_header_only_inputs_give_empty_output() {
    let mut header = Q2W.to_vec();
    header.push("--header");
    let mut table = header.clone();
    table.extend(["--columns", "x..w"]);
    for (args, input, out) in [
        (&Q2W[..], "\u{feff}\r\n", ""),
        (&Q2W[..], "  \t \r\n\n# x,y,z,w\n", ""),
        (&header[..], "", ""),
        // A header alone gives the output's header alone.
        (&header[..], "x,y,z,w", "qw,qx,qy,qz\n"),
        (&header[..], "\u{feff}x,y,z,w\r\n\r\n", "qw,qx,qy,qz\n"),
        (&table[..], "", ""),
        (&table[..], "\u{feff}x,y,z,w\r\n\r\n", "qw,qx,qy,qz\n"),
    ] {
        let r = rot(args, input.as_bytes());
        assert_eq!(
            (r.status, r.stdout.as_str(), r.stderr.as_str()),
            (0, out, ""),
            "{input:?}"
        );
    }
    // Slerp, too.
    let r = rot(&["slerp", "--t", "0.5"], b"");
    assert_eq!(
        (r.status, r.stdout.as_str(), r.stderr.as_str()),
        (0, "", "")
    );
}

#[test]
fn slerp_on_junk_is_located_and_keeps_the_rows_before() {
    let mut input = b"0,0,0,1,0,0,0,1\n".to_vec();
    input.extend(junk(4096, 7));
    let r = rot(&["slerp", "--t", "0,1"], &input);
    assert_eq!(r.status, 2);
    assert_eq!(r.stdout, "0.0,0.0,0.0,1.0\n".repeat(2));
    let (line, _, _) = located(&r.stderr);
    assert!(line >= 2);
}

#[test]
fn a_closed_output_pipe_ends_the_run_quietly() {
    // `rot ... | head -1`: the reader goes away; rot stops without an error message.
    let mut child = spawn(&Q2W);
    let mut stdin = child.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || {
        let chunk = "0,0,0,1\n".repeat(8192);
        for _ in 0..200 {
            if stdin.write_all(chunk.as_bytes()).is_err() {
                break;
            }
        }
    });
    let mut first = [0u8; 16];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    assert_eq!(&first, ID_WXYZ.as_bytes());
    // stdout is dropped here: the pipe is closed.
    let err = read_text(child.stderr.take().unwrap());
    let status = child.wait().unwrap();
    feeder.join().unwrap();
    assert_eq!(status.code(), Some(0), "{err}");
    assert_eq!(err, "");
}

#[test]
fn a_result_that_overflows_is_an_error_at_its_line_never_garbage_text() {
    // Turning (1.7e308, 1.7e308, 0) overflows in the rotation's products: the writer, which
    // prints finite numbers only, refuses the row at its line.
    let input = "1,0,0,0,0,0,1\n1.7e308,1.7e308,0,0,0,0.7071067811865476,0.7071067811865476\n";
    let (out, err) = fails(&["apply", "--from", "quat-xyzw"], input);
    assert_eq!(out, "1.0,0.0,0.0\n");
    assert_eq!(
        err.trim(),
        "error: line 2, column 1: the result is not a finite f64 number (it overflows: the \
         input's magnitudes are too large)"
    );
    // With --skip-invalid the row is left out and the run goes on.
    let r = rot(
        &["apply", "--from", "quat-xyzw", "--skip-invalid"],
        format!("{input}0,1,0,0,0,0,1\n").as_bytes(),
    );
    assert_eq!(r.status, 0);
    assert_eq!(r.stdout, "1.0,0.0,0.0\n0.0,1.0,0.0\n");
    assert!(r.stderr.contains("line 2, column 1"), "{}", r.stderr);
    // In a table, the column is the first number's.
    let (_, err) = fails(
        &[
            "apply",
            "--from",
            "quat-xyzw",
            "--vectors",
            "2-4",
            "--columns",
            "5-8",
        ],
        "a,1.7e308,1.7e308,0,0,0,0.7071067811865476,0.7071067811865476\n",
    );
    assert!(
        err.starts_with("error: line 1, column 3: the result is not"),
        "{err}"
    );
}
