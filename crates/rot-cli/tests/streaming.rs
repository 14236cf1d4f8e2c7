//! Memory stays flat whatever the input size: lines are generated into a pipe (no file), the
//! output is counted as it comes, and the peak resident set of `rot` is read from
//! /proc/PID/status (VmHWM) just before its input is closed.

mod common;
use common::*;

use std::io::{BufRead, BufReader, Write};

/// The generated line `k`: a quaternion that varies with `k` (never zero).
fn line(k: u64, out: &mut Vec<u8>) {
    let a = (k % 1000) as f64 * 1e-3;
    let b = ((k / 1000) % 1000) as f64 * -1e-3;
    writeln!(out, "{a},{b},0.25,0.75").unwrap();
}

/// A table line `k`: a time stamp, the quaternion, a quoted name.
fn table_line(k: u64, out: &mut Vec<u8>) {
    let a = (k % 1000) as f64 * 1e-3;
    writeln!(
        out,
        "{},{a},0.5,0.25,0.75,\"n {}\"",
        1_700_000_000_000_000_000 + k,
        k % 7
    )
    .unwrap();
}

/// A line `k` of group `k / 1000`: the group, the quaternion.
fn grouped_line(k: u64, out: &mut Vec<u8>) {
    let a = (k % 1000) as f64 * 1e-3;
    writeln!(out, "g{},{a},0.5,0.25,0.75", k / 1000).unwrap();
}

/// Streams `n` lines through `rot ARGS`; returns (output lines, peak RSS in KiB or None).
fn stream(n: u64, args: &[&str], fields: usize) -> (u64, Option<u64>) {
    stream_with(n, args, fields, line)
}

/// Streams `n` lines made by `gen` through `rot ARGS`; returns (output lines, peak RSS).
fn stream_with(
    n: u64,
    args: &[&str],
    fields: usize,
    gen: fn(u64, &mut Vec<u8>),
) -> (u64, Option<u64>) {
    let mut child = spawn(args);
    let pid = child.id();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        let mut chunk = Vec::with_capacity(1 << 16);
        for k in 0..n {
            gen(k, &mut chunk);
            if chunk.len() > 60_000 {
                stdin.write_all(&chunk).unwrap();
                chunk.clear();
            }
        }
        stdin.write_all(&chunk).unwrap();
        stdin.flush().unwrap();
        // All input is in (or in the pipe): the peak so far covers the whole run but the tail.
        let hwm = peak_rss_kib(pid);
        drop(stdin);
        hwm
    });
    let mut reader = BufReader::with_capacity(1 << 16, child.stdout.take().unwrap());
    let mut count = 0u64;
    let mut buf = String::new();
    loop {
        buf.clear();
        if reader.read_line(&mut buf).unwrap() == 0 {
            break;
        }
        assert_eq!(buf.matches(',').count() + 1, fields, "{buf:?}");
        count += 1;
    }
    let hwm = writer.join().unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (count, hwm)
}

#[test]
fn two_million_lines_stream_through_a_pipe_in_flat_memory() {
    // Flat memory: the peak for 2 million lines is that of a run of 200 000 lines (the
    // binary, the block buffers) plus at most 1 MiB, and far below the input's 48 MB.
    let n = 2_000_000;
    let small = 200_000;
    for threads in ["1", "2"] {
        let args = [
            "convert",
            "--from",
            "quat-xyzw",
            "--to",
            "quat-wxyz",
            "--threads",
            threads,
        ];
        let (count, hwm) = stream(n, &args, 4);
        assert_eq!(count, n, "one output line per input line");
        let (small_count, small_hwm) = stream(small, &args, 4);
        assert_eq!(small_count, small, "one output line per input line");
        if let (Some(kib), Some(base)) = (hwm, small_hwm) {
            eprintln!(
                "peak RSS, {threads} thread(s): {kib} KiB for {n} lines, {base} KiB for {small}"
            );
            assert!(
                kib <= base + 1024,
                "peak RSS {kib} KiB for {n} lines against {base} KiB for {small} \
                 (measured: at most 0.22 MiB more)"
            );
            assert!(kib < 16 * 1024, "peak RSS {kib} KiB");
        }
    }
}

#[test]
fn a_table_with_pass_through_and_a_grouped_mean_stream_in_flat_memory() {
    // Flat: ten times the lines, the same peak (blocks in flight between the reading and the
    // writing thread are bounded; measured 5.7 MiB in release, 8.6 MiB in debug builds).
    let table = argv("convert --columns 2-5 --from quat-xyzw --to ypr");
    let mean = argv("mean --columns 2-5 --from quat-xyzw --group-by 1");
    let (count, small) = stream_with(100_000, &table, 5, table_line);
    assert_eq!(count, 100_000);
    let n = 1_000_000;
    let (count, big) = stream_with(n, &table, 5, table_line);
    assert_eq!(count, n);
    let (count, grouped) = stream_with(n, &mean, 5, grouped_line);
    assert_eq!(count, n / 1000, "one row per group");
    if let (Some(small), Some(big), Some(grouped)) = (small, big, grouped) {
        eprintln!(
            "peak RSS: table of 100 000 lines {small} KiB, of {n} lines {big} KiB; mean of \
             {} groups {grouped} KiB",
            n / 1000
        );
        assert!(
            big < small + 1024,
            "peak RSS grows with the input: {small} -> {big} KiB"
        );
        assert!(
            big < 12 * 1024 && grouped < 12 * 1024,
            "{big} {grouped} KiB"
        );
    }
}

/// The streaming promise: 10 million lines in under 50 MB (run with `--ignored`, best in release).
#[test]
#[ignore = "10M lines: slow in debug builds; run with --release -- --ignored"]
fn ten_million_lines_to_zyx_euler_in_under_50_mb() {
    let n = 10_000_000;
    let (count, hwm) = stream(
        n,
        &["convert", "--from", "quat-xyzw", "--to", "euler:ZYX"],
        3,
    );
    assert_eq!(count, n);
    let kib = hwm.expect("/proc/PID/status");
    eprintln!("peak RSS for {n} lines: {kib} KiB");
    assert!(kib < 50 * 1000);
}
