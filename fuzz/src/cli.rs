//! Target `cli`: the `rot` CLI's streaming pipeline (`rot_cli::run::run`: line reader,
//! tokenizer, `convert` of rotations and of poses and `slerp` jobs, output and messages) on
//! in-memory input.
//!
//! Input: a flags byte (bit 0 `--f32`, 1 `--skip-invalid`, 2 `--header`, 3 `--degrees`,
//! 4 `--orthonormalize`, 5 the `slerp` job instead of `convert`, 6 `--quat-order wxyz`, 7 a
//! table: `--columns` by index after `conv / 24 % 3` pass-through columns, the delimiter
//! detected), the `--from` and `--to` representations (`b % 12`: quat-xyzw, quat-wxyz, matrix,
//! matrix-colmajor, rotvec, axis-angle, euler, ypr, pose-xyzw, pose-wxyz, matrix4, exp6; a
//! pose on either side runs the pose job, writing a pose: pose-xyzw in place of a rotation),
//! the Euler convention
//! (`Convention::ALL[b % 24]`), the number of slerp parameters (`b % 3 + 1`; `b / 3` odd: read
//! on a second thread) and three bytes for them (`b / 255`), then the input text.
//!
//! Asserted: exit status 0 or 2; stdout is rows of finite numbers, as many as the output
//! holds (unit quaternions for quaternion and pose output, a matrix4's last row exactly
//! `0 0 0 1`; tables: any bytes, their fields passed through); stderr is UTF-8 made of `error: line L,
//! column C: …` (last, with L and C inside the input) and warnings; every valid row before the
//! fault is written (the input cut before line L converts to the same stdout, exit 0); under
//! `--skip-invalid` exit 0 and the count is right; a missing final newline, and CRLF line ends
//! instead of LF, change nothing.

use rot_cli::jobs::{Convert, QuatOrder, Slerp};
use rot_cli::poses::{PoseOp, PoseUnary};
use rot_cli::precision::{Precision, F32, F64};
use rot_cli::repr::{AnyRepr, Options, PoseRepr, Repr};
use rot_cli::run::{self, ColumnSet, Settings, TableSettings};
use rot_cli::table::ColumnSpec;
use rot_core::Convention;

/// One configuration of `rot`.
#[derive(Clone, Copy)]
struct Config {
    f32: bool,
    skip: bool,
    header: bool,
    options: Options,
    slerp: bool,
    order: QuatOrder,
    from: AnyRepr,
    to: AnyRepr,
    ts: [u8; 3],
    nts: usize,
    /// Tables: the pass-through columns before the rotation's.
    table: Option<usize>,
    /// Read and parse on a second thread.
    threads: bool,
}

/// What a run produced.
#[derive(Debug, PartialEq)]
struct Run {
    status: u8,
    out: Vec<u8>,
    err: String,
}

fn repr(b: u8, c: Convention) -> AnyRepr {
    match b % 12 {
        0 => Repr::QuatXyzw.into(),
        1 => Repr::QuatWxyz.into(),
        2 => Repr::Matrix.into(),
        3 => Repr::MatrixColMajor.into(),
        4 => Repr::Rotvec.into(),
        5 => Repr::AxisAngle.into(),
        6 => Repr::Euler(c).into(),
        7 => Repr::Euler(Convention::YAW_PITCH_ROLL).into(),
        8 => PoseRepr::PoseXyzw.into(),
        9 => PoseRepr::PoseWxyz.into(),
        10 => PoseRepr::Matrix4.into(),
        _ => PoseRepr::Exp6.into(),
    }
}

fn exec_in<P: Precision>(cfg: &Config, input: &[u8]) -> Run {
    let arity = if cfg.slerp { 8 } else { cfg.from.arity() };
    let table = cfg.table.map(|off| TableSettings {
        sets: vec![ColumnSet {
            spec: ColumnSpec::parse("--columns", &format!("{}-{}", off + 1, off + arity))
                .expect("a column range"),
            count: arity,
            what: "the rotation".into(),
        }],
        out_set: 0,
        delimiter: None,
        group_by: None,
        time: None,
    });
    let settings = Settings {
        header: cfg.header,
        skip_invalid: cfg.skip,
        table,
        threads: cfg.threads,
        ..Settings::plain("fuzz input")
    };
    let (mut out, mut err) = (Vec::new(), Vec::new());
    let status = if cfg.slerp {
        let texts: Vec<String> = cfg.ts[..cfg.nts]
            .iter()
            .map(|&b| format!("{}", f64::from(b) / 255.0))
            .collect();
        let ts = rot_cli::jobs::parse_ts::<P::Real>(&texts).expect("t in [0, 1]");
        let mut job = Slerp {
            ts,
            order: cfg.order,
            frames: None,
        };
        run::run::<P, _, _, _, _>(&mut job, input, &mut out, &mut err, &settings)
    } else if let (AnyRepr::Rot(from), AnyRepr::Rot(to)) = (cfg.from, cfg.to) {
        let mut job = Convert {
            from,
            to,
            options: cfg.options,
        };
        run::run::<P, _, _, _, _>(&mut job, input, &mut out, &mut err, &settings)
    } else {
        let mut job = PoseUnary::<P::Pose> {
            from: cfg.from,
            to: cfg.to.pose().unwrap_or(PoseRepr::PoseXyzw),
            options: cfg.options,
            op: PoseOp::Nothing,
            frames: None,
        };
        run::run::<P, _, _, _, _>(&mut job, input, &mut out, &mut err, &settings)
    };
    Run {
        status,
        out,
        err: String::from_utf8(err).expect("stderr is UTF-8"),
    }
}

fn exec(cfg: &Config, input: &[u8]) -> Run {
    if cfg.f32 {
        exec_in::<F32>(cfg, input)
    } else {
        exec_in::<F64>(cfg, input)
    }
}

/// `error: line L, column C: …` → `(L, C)`.
fn location(msg: &str, prefix: &str) -> Option<(usize, usize)> {
    let rest = msg.strip_prefix(prefix)?;
    let (line, rest) = rest.split_once(", column ")?;
    let (col, _) = rest.split_once(": ")?;
    Some((line.parse().ok()?, col.parse().ok()?))
}

/// The checks on one run's output.
fn check_output(cfg: &Config, input: &[u8], r: &Run) {
    assert!(r.status == 0 || r.status == 2, "exit status {}", r.status);
    let lines: Vec<&[u8]> = input.split(|&b| b == b'\n').collect();
    assert!(r.out.is_empty() || r.out.ends_with(b"\n"));
    if cfg.table.is_some() {
        // Pass-through fields are the input's bytes: only the messages are checked.
        check_messages(cfg, &lines, r);
        return;
    }
    // stdout: rows of finite numbers.
    let out = std::str::from_utf8(&r.out).expect("stdout is UTF-8");
    let header = cfg.header && !out.is_empty();
    let width = if cfg.slerp { 4 } else { cfg.to.arity() };
    let quat_out = cfg.slerp || matches!(cfg.to, AnyRepr::Rot(Repr::QuatXyzw | Repr::QuatWxyz));
    let pose_quat = !cfg.slerp
        && matches!(
            cfg.to,
            AnyRepr::Pose(PoseRepr::PoseXyzw | PoseRepr::PoseWxyz)
        );
    let matrix4 = !cfg.slerp && cfg.to == AnyRepr::Pose(PoseRepr::Matrix4);
    let tol = if cfg.f32 { crate::TOL32 } else { crate::TOL64 };
    for row in out.lines().skip(usize::from(header)) {
        let v: Vec<f64> = row
            .split(',')
            .map(|x| {
                x.parse()
                    .unwrap_or_else(|_| panic!("bad number {x:?} in {row:?}"))
            })
            .collect();
        assert_eq!(v.len(), width, "{row:?}");
        assert!(crate::finite(&v), "{row:?}");
        if quat_out {
            crate::within!(
                "cli/quaternion output unit",
                crate::unit_err(&v),
                tol.unit,
                row
            );
        }
        if pose_quat {
            crate::within!(
                "cli/pose quaternion output unit",
                crate::unit_err(&v[3..]),
                tol.unit,
                row
            );
        }
        if matrix4 {
            assert_eq!(v[12..], [0.0, 0.0, 0.0, 1.0], "{row:?}");
        }
    }
    check_messages(cfg, &lines, r);
}

/// stderr: located errors and warnings, inside the input.
fn check_messages(cfg: &Config, lines: &[&[u8]], r: &Run) {
    let msgs: Vec<&str> = r.err.lines().collect();
    let header_table = cfg.table.is_some() && cfg.header;
    for (k, m) in msgs.iter().enumerate() {
        let last = k + 1 == msgs.len();
        let loc = if let Some(loc) = location(m, "error: line ") {
            // Under --skip-invalid only a table's header can end the run.
            assert!(last && r.status == 2 && (!cfg.skip || header_table), "{m}");
            Some(loc)
        } else if cfg.table.is_some() && last && r.status == 2 && m.starts_with("error: ") {
            // The columns do not fit the table's first line (or header): said without a
            // location, as an argument error.
            assert!(!m.starts_with("error: line "), "{m}");
            None
        } else if m.starts_with("warning: skipped ") {
            assert!(last && cfg.skip, "{m}");
            None
        } else if m.ends_with(": gimbal lock, third angle set to 0") {
            None
        } else {
            let loc = location(m, "warning: line ");
            assert!(
                loc.is_some() && cfg.skip && m.ends_with(" (line skipped)"),
                "{m}"
            );
            loc
        };
        if let Some((l, c)) = loc {
            assert!(
                l >= 1 && l <= lines.len(),
                "{m}: the input has {} lines",
                lines.len()
            );
            assert!(
                c >= 1 && c <= lines[l - 1].len() + 1,
                "{m}: line {l} is {:?}",
                String::from_utf8_lossy(lines[l - 1])
            );
        }
    }
    if r.status == 2 {
        assert!(
            msgs.last().is_some_and(|m| m.starts_with("error: ")),
            "{msgs:?}"
        );
    }
}

/// The fuzz target.
pub fn run(data: &[u8]) {
    let mut b = crate::Bytes::new(data);
    let flags = b.u8();
    let (from, to, conv, nts) = (b.u8(), b.u8(), b.u8(), b.u8());
    let ts = [b.u8(), b.u8(), b.u8()];
    let input = b.rest();
    let c = Convention::ALL[usize::from(conv) % 24];
    let cfg = Config {
        f32: flags & 1 != 0,
        skip: flags & 2 != 0,
        header: flags & 4 != 0,
        options: Options {
            degrees: flags & 8 != 0,
            orthonormalize: flags & 16 != 0,
        },
        slerp: flags & 32 != 0,
        order: if flags & 64 != 0 {
            QuatOrder::Wxyz
        } else {
            QuatOrder::Xyzw
        },
        from: repr(from, c),
        // A pose is written as a pose.
        to: match (repr(from, c), repr(to, c)) {
            (AnyRepr::Pose(_), AnyRepr::Rot(_)) => PoseRepr::PoseXyzw.into(),
            (_, to) => to,
        },
        ts,
        nts: usize::from(nts) % 3 + 1,
        table: (flags & 128 != 0).then_some(usize::from(conv / 24) % 3),
        threads: (nts / 3) % 2 == 1,
    };
    let r = exec(&cfg, input);
    check_output(&cfg, input, &r);

    // Every valid row before the fault is written: the input cut before the bad line gives
    // the same output, and no error.
    let last = r.err.lines().last().unwrap_or_default();
    let located = location(last, "error: line ");
    if r.status == 2 && located.is_none() {
        // The columns do not fit the table: nothing was written.
        assert!(cfg.table.is_some(), "{last}");
        assert!(r.out.is_empty());
    }
    if let (2, Some((l, _))) = (r.status, located) {
        let cut: usize = input
            .split(|&b| b == b'\n')
            .take(l - 1)
            .map(|line| line.len() + 1)
            .sum();
        let before = exec(&cfg, &input[..cut.min(input.len())]);
        assert_eq!(before.status, 0, "{:?}", before.err);
        assert_eq!(before.out, r.out, "rows before line {l}");
        let warnings: Vec<&str> = r
            .err
            .lines()
            .filter(|m| !m.starts_with("error: "))
            .collect();
        assert_eq!(before.err.lines().collect::<Vec<_>>(), warnings);
    }
    // One thread or two: the same run.
    assert_eq!(
        exec(
            &Config {
                threads: !cfg.threads,
                ..cfg
            },
            input
        ),
        r,
        "threads: {}",
        !cfg.threads
    );
    // --skip-invalid goes on where the plain run stopped, and counts.
    if cfg.skip && !(r.status == 2 && cfg.table.is_some() && cfg.header) {
        assert_eq!(r.status, 0, "{}", r.err);
        let plain = exec(&Config { skip: false, ..cfg }, input);
        assert!(r.out.starts_with(&plain.out));
        let skipped = r
            .err
            .lines()
            .filter(|m| m.ends_with(" (line skipped)"))
            .count();
        let header = usize::from(cfg.header && !r.out.is_empty());
        let rows = (r.out.iter().filter(|&&b| b == b'\n').count() - header)
            / if cfg.slerp { cfg.nts } else { 1 };
        match r.err.lines().last() {
            Some(m) if m.starts_with("warning: skipped ") => {
                let s = if skipped == 1 { "" } else { "s" };
                assert_eq!(
                    m,
                    format!("warning: skipped {skipped} invalid line{s}, {rows} rows converted")
                );
            }
            _ => assert_eq!(skipped, 0),
        }
    }
    // A truncated last line (no final newline) reads as if the newline were there (empty
    // input has no last line: a newline would add one, which --header reads).
    if !input.is_empty() && !input.ends_with(b"\n") {
        let mut full = input.to_vec();
        full.push(b'\n');
        assert_eq!(exec(&cfg, &full), r, "with a final newline");
    }
    // CRLF line ends change nothing (a table keeps a lone `\r` of its own as a field's text).
    if input.contains(&b'\n') && !(cfg.table.is_some() && input.contains(&b'\r')) {
        let mut crlf = Vec::with_capacity(input.len() * 2);
        for &b in input {
            if b == b'\n' {
                crlf.push(b'\r');
            }
            crlf.push(b);
        }
        assert_eq!(exec(&cfg, &crlf), r, "with CRLF line ends");
    }
}
