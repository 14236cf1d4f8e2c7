//! The streaming loop shared by every subcommand: read lines, parse their numbers into a block,
//! hand the block to a [`Job`] (which converts it with `rot_core::batch`), write its rows;
//! report bad lines with their line and column, in line order.

use std::io::{self, BufRead, Write};
use std::time::{Duration, Instant};

use crate::input::{self, FieldError, Line, LineReader, MAX_LINE};
use crate::precision::{Precision, Real};

/// Exit status for bad input (and usage errors, as clap uses).
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit status for a failure to read or write.
pub const EXIT_IO: u8 = 1;

/// A row of a block that is not a valid rotation.
pub struct Fault {
    /// The row's index in the block.
    pub row: usize,
    /// The index of the first number at fault (0 when the whole row is).
    pub field: usize,
    /// Why.
    pub message: String,
}

/// A block of rows converted by a [`Job`], and the job's scratch space (reused from block to
/// block, so a run allocates only while its first blocks grow the buffers).
pub struct Block<F> {
    /// The output numbers: for each input row, [`Job::output_shape`]'s rows one after the other.
    pub values: Vec<F>,
    /// Per input row: whether its Euler angles are gimbal-locked (the runner warns).
    pub locked: Vec<bool>,
    /// The rows that are not rotations, in ascending order; their output is not written.
    pub faults: Vec<Fault>,
    /// Scratch: one quaternion `[x, y, z, w]` per row.
    pub quats: Vec<F>,
    /// Scratch: more numbers per row.
    pub scratch: Vec<F>,
    /// Scratch: more numbers per row.
    pub scratch2: Vec<F>,
}

impl<F: Real> Block<F> {
    /// An empty block.
    pub fn new() -> Self {
        Block {
            values: Vec::new(),
            locked: Vec::new(),
            faults: Vec::new(),
            quats: Vec::new(),
            scratch: Vec::new(),
            scratch2: Vec::new(),
        }
    }

    /// Empties the results and sizes `values` (`values_per_row` each) and `locked` for `rows`
    /// rows (all false).
    pub fn reset(&mut self, rows: usize, values_per_row: usize) {
        self.values.clear();
        self.values.resize(rows * values_per_row, F::default());
        self.locked.clear();
        self.locked.resize(rows, false);
        self.faults.clear();
    }
}

impl<F: Real> Default for Block<F> {
    fn default() -> Self {
        Block::new()
    }
}

/// `v` resized to `n` values (contents unspecified, to be overwritten) and borrowed.
pub fn sized<F: Real>(v: &mut Vec<F>, n: usize) -> &mut [F] {
    v.resize(n, F::default());
    &mut v[..n]
}

/// One subcommand's work on blocks of rows of numbers.
pub trait Job<P: Precision> {
    /// How many numbers a line holds.
    fn arity(&self) -> usize;
    /// What a line must hold, for messages, e.g. `"4 numbers (quat-xyzw: x, y, z, w)"`.
    fn describe(&self) -> String;
    /// How many output rows one input row gives, and how many numbers each holds.
    fn output_shape(&self) -> (usize, usize);
    /// Converts the rows of `input` (`arity` finite numbers each, one row after the other):
    /// fills `block` (after [`Block::reset`] for as many rows) with their output numbers,
    /// gimbal-lock flags and faults. A row's result does not depend on the other rows of the
    /// block.
    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>);
}

/// Buffered output of comma-separated rows in shortest round-trip text.
pub struct Output<W: Write> {
    w: io::BufWriter<W>,
    line: Vec<u8>,
    fmt: zmij::Buffer,
}

impl<W: Write> Output<W> {
    /// Output to `w`, buffered.
    pub fn new(w: W) -> Self {
        Output {
            w: io::BufWriter::with_capacity(64 * 1024, w),
            line: Vec::with_capacity(256),
            fmt: zmij::Buffer::new(),
        }
    }

    /// Writes one row: the numbers separated by commas, then `\n`. The numbers are finite;
    /// a negative zero is written as `0.0`.
    #[inline]
    pub fn row<F: Real>(&mut self, values: &[F]) -> io::Result<()> {
        self.line.clear();
        for (i, &v) in values.iter().enumerate() {
            if i > 0 {
                self.line.push(b',');
            }
            let text = self.fmt.format_finite(v.without_negative_zero());
            self.line.extend_from_slice(text.as_bytes());
        }
        self.line.push(b'\n');
        self.w.write_all(&self.line)
    }

    /// Flushes everything written so far.
    pub fn flush(&mut self) -> io::Result<()> {
        self.w.flush()
    }
}

/// How a run is set up.
pub struct Settings {
    /// Skip the first line.
    pub header: bool,
    /// Report bad lines, skip them, go on.
    pub skip_invalid: bool,
    /// Draw a progress bar on stderr for an input of this many bytes.
    pub progress_total: Option<u64>,
    /// Where the input comes from, for messages.
    pub input_name: String,
}

/// The progress bar: redrawn at most every 150 ms, erased at the end.
struct Progress {
    total: u64,
    start: Instant,
    last: Instant,
    shown: bool,
}

impl Progress {
    fn new(total: u64) -> Progress {
        let now = Instant::now();
        Progress {
            total,
            start: now,
            last: now,
            shown: false,
        }
    }

    fn draw(&mut self, err: &mut impl Write, done: u64, rows: u64) {
        let now = Instant::now();
        if now.duration_since(self.last) < Duration::from_millis(150) {
            return;
        }
        self.last = now;
        self.shown = true;
        let frac = if self.total == 0 {
            1.0
        } else {
            (done as f64 / self.total as f64).min(1.0)
        };
        const WIDTH: usize = 30;
        let filled = (frac * WIDTH as f64) as usize;
        let secs = now.duration_since(self.start).as_secs_f64().max(1e-9);
        let mib = |b: u64| b as f64 / (1024.0 * 1024.0);
        let _ = write!(
            err,
            "\r\x1b[2K[{}{}] {:3.0}%  {:.1}/{:.1} MiB  {} rows  {:.0} rows/s",
            "=".repeat(filled),
            " ".repeat(WIDTH - filled),
            frac * 100.0,
            mib(done),
            mib(self.total),
            rows,
            rows as f64 / secs
        );
        let _ = err.flush();
    }

    fn clear(&mut self, err: &mut impl Write) {
        if self.shown {
            let _ = err.write_all(b"\r\x1b[2K");
            self.shown = false;
        }
    }
}

/// How a run ended.
enum Stop {
    /// Bad input (exit 2); the message is already on stderr.
    BadInput,
    /// Output closed by the reader (e.g. `| head`): stop quietly.
    BrokenPipe,
    /// A read or write failure; the message is already on stderr.
    Io,
}

/// Runs `job` over every line of `input`, writing to `stdout`, diagnostics to `stderr`.
/// Returns the exit status.
pub fn run<P, J, R, W, E>(job: &mut J, input: R, stdout: W, stderr: E, settings: &Settings) -> u8
where
    P: Precision,
    J: Job<P>,
    R: BufRead,
    W: Write,
    E: Write,
{
    let mut runner = Runner {
        out: Output::new(stdout),
        err: io::BufWriter::new(stderr),
        progress: settings.progress_total.map(Progress::new),
        skip_invalid: settings.skip_invalid,
        skipped: 0,
        rows: 0,
    };
    let result = runner.stream::<P, J, R>(job, input, settings);
    let flushed = runner.out.flush();
    if let Some(p) = runner.progress.as_mut() {
        p.clear(&mut runner.err);
    }
    let status = match (result, flushed) {
        (Err(Stop::BrokenPipe), _) => 0,
        (_, Err(e)) if e.kind() == io::ErrorKind::BrokenPipe => 0,
        (_, Err(e)) => {
            let _ = writeln!(runner.err, "error: writing output: {e}");
            EXIT_IO
        }
        (Err(Stop::BadInput), Ok(())) => EXIT_BAD_INPUT,
        (Err(Stop::Io), Ok(())) => EXIT_IO,
        (Ok(()), Ok(())) => {
            if runner.skipped > 0 {
                let s = if runner.skipped == 1 { "" } else { "s" };
                let _ = writeln!(
                    runner.err,
                    "warning: skipped {} invalid line{s}, {} rows converted",
                    runner.skipped, runner.rows
                );
            }
            0
        }
    };
    let _ = runner.err.flush();
    status
}

struct Runner<W: Write, E: Write> {
    out: Output<W>,
    err: io::BufWriter<E>,
    progress: Option<Progress>,
    skip_invalid: bool,
    skipped: u64,
    rows: u64,
}

/// Rows per block at most.
const BLOCK_ROWS: usize = 2048;
/// Output numbers per block at most: fewer rows when one row gives many numbers (`slerp`
/// with many `t`), so memory stays bounded.
const BLOCK_VALUES: usize = 1 << 15;

/// Parsed rows waiting for their block to be converted.
struct Pending<F> {
    /// `arity` numbers per row.
    values: Vec<F>,
    /// Each row's line number.
    lines: Vec<u64>,
    /// Each row's fields' byte offsets in its line (`arity` per row).
    starts: Vec<u32>,
}

impl<F> Pending<F> {
    fn clear(&mut self) {
        self.values.clear();
        self.lines.clear();
        self.starts.clear();
    }
}

impl<W: Write, E: Write> Runner<W, E> {
    /// Reads, parses and buffers rows; converts and writes them a block at a time. Every
    /// message about a line goes out after the rows before it are converted (and their
    /// warnings given), so the messages come in line order and a fault loses nothing before it.
    fn stream<P: Precision, J: Job<P>, R: BufRead>(
        &mut self,
        job: &mut J,
        input: R,
        settings: &Settings,
    ) -> Result<(), Stop> {
        let arity = job.arity();
        let (per_row, width) = job.output_shape();
        let cap = (BLOCK_VALUES / (per_row * width).max(1)).clamp(1, BLOCK_ROWS);
        let mut reader = LineReader::new(input, MAX_LINE);
        let mut block = Block::new();
        let mut pending = Pending {
            values: Vec::with_capacity(cap * arity),
            lines: Vec::with_capacity(cap),
            starts: Vec::with_capacity(cap * arity),
        };
        let mut vals = [P::Real::default(); 9];
        let mut starts = [0usize; 9];
        let mut line_no: u64 = 0;
        loop {
            if line_no.is_multiple_of(4096) {
                if let Some(p) = self.progress.as_mut() {
                    p.draw(&mut self.err, reader.consumed(), self.rows);
                }
            }
            let line = match reader.next_line() {
                Ok(Some(line)) => line,
                Ok(None) => return self.convert_block(job, &mut block, &mut pending),
                Err(e) => {
                    self.convert_block(job, &mut block, &mut pending)?;
                    self.diag(format_args!("error: reading {}: {e}", settings.input_name));
                    return Err(Stop::Io);
                }
            };
            line_no += 1;
            let text = match line {
                Line::Text(t) => t,
                Line::TooLong(len) => {
                    self.convert_block(job, &mut block, &mut pending)?;
                    self.bad(
                        line_no,
                        1,
                        format_args!(
                            "line is {len} bytes long, more than the limit of {MAX_LINE} \
                             bytes (1 MiB)"
                        ),
                    )?;
                    continue;
                }
            };
            let text = if line_no == 1 {
                if settings.header {
                    continue;
                }
                input::strip_bom(text)
            } else {
                text
            };
            let body = input::strip_comment(text);
            match input::parse_numbers(body, &mut vals[..arity], &mut starts[..arity]) {
                Ok(false) => continue,
                Ok(true) => {
                    pending.values.extend_from_slice(&vals[..arity]);
                    pending.lines.push(line_no);
                    // Lines are at most MAX_LINE (1 MiB) long: offsets fit.
                    pending
                        .starts
                        .extend(starts[..arity].iter().map(|&s| s as u32));
                    if pending.lines.len() == cap {
                        self.convert_block(job, &mut block, &mut pending)?;
                    }
                }
                Err(e) => {
                    let (pos, msg) = describe_field_error::<P::Real>(&e, body, || job.describe());
                    let column = input::column(text, pos);
                    self.convert_block(job, &mut block, &mut pending)?;
                    self.bad(line_no, column, format_args!("{msg}"))?;
                }
            }
        }
    }

    /// Converts the pending rows and writes them (faults reported, gimbal locks warned, in
    /// line order); empties `pending`.
    fn convert_block<P: Precision, J: Job<P>>(
        &mut self,
        job: &mut J,
        block: &mut Block<P::Real>,
        pending: &mut Pending<P::Real>,
    ) -> Result<(), Stop> {
        let n = pending.lines.len();
        if n == 0 {
            return Ok(());
        }
        let arity = job.arity();
        let (per_row, width) = job.output_shape();
        block.reset(n, per_row * width);
        job.convert(&pending.values, block);
        let mut faults = block.faults.iter().peekable();
        let rows = block.values.chunks_exact(per_row * width).take(n);
        for (i, out) in rows.enumerate() {
            let line_no = pending.lines[i];
            if let Some(f) = faults.next_if(|f| f.row == i) {
                // Everything before a parsed field is ASCII (separators and numbers), so its
                // column is its byte offset + 1.
                let pos = pending.starts[i * arity + f.field.min(arity - 1)] as usize;
                self.bad(line_no, pos + 1, format_args!("{}", f.message))?;
                continue;
            }
            for row in out.chunks_exact(width) {
                if let Err(e) = self.out.row(row) {
                    return Err(self.write_failed(e));
                }
            }
            self.rows += 1;
            if block.locked[i] {
                self.diag(format_args!(
                    "warning: line {line_no}: gimbal lock, third angle set to 0"
                ));
            }
        }
        pending.clear();
        Ok(())
    }

    /// A line on stderr, erasing the progress bar first.
    fn diag(&mut self, msg: std::fmt::Arguments<'_>) {
        if let Some(p) = self.progress.as_mut() {
            p.clear(&mut self.err);
        }
        let _ = self.err.write_fmt(msg);
        let _ = self.err.write_all(b"\n");
    }

    /// A bad line: skipped with a warning under `--skip-invalid`, else the end of the run
    /// (everything before it flushed to stdout first).
    fn bad(&mut self, line: u64, column: usize, msg: std::fmt::Arguments<'_>) -> Result<(), Stop> {
        if self.skip_invalid {
            self.skipped += 1;
            self.diag(format_args!(
                "warning: line {line}, column {column}: {msg} (line skipped)"
            ));
            Ok(())
        } else {
            if let Err(e) = self.out.flush() {
                return Err(self.write_failed(e));
            }
            self.diag(format_args!("error: line {line}, column {column}: {msg}"));
            Err(Stop::BadInput)
        }
    }

    fn write_failed(&mut self, e: io::Error) -> Stop {
        if e.kind() == io::ErrorKind::BrokenPipe {
            Stop::BrokenPipe
        } else {
            self.diag(format_args!("error: writing output: {e}"));
            Stop::Io
        }
    }
}

/// The byte offset and message for a tokenizer error.
fn describe_field_error<F: Real>(
    e: &FieldError,
    line: &[u8],
    what: impl FnOnce() -> String,
) -> (usize, String) {
    let field = |pos: usize, len: usize| input::quote(&line[pos..pos + len]);
    match *e {
        FieldError::NotANumber { pos, len } => {
            (pos, format!("{} is not a number", field(pos, len)))
        }
        FieldError::NotFinite { pos, len } => {
            (pos, format!("{} is not a finite number", field(pos, len)))
        }
        FieldError::Overflow { pos, len } => (
            pos,
            format!("{} is too large for {}", field(pos, len), F::NAME),
        ),
        FieldError::Empty { pos } => (pos, "empty field (a number is missing)".to_string()),
        FieldError::TooMany { pos, found } | FieldError::TooFew { pos, found } => {
            (pos, format!("expected {}, found {found}", what()))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn progress_bar_draws_on_one_line_and_erases_itself() {
        let past = Instant::now() - Duration::from_secs(1);
        let mut p = Progress {
            total: 200,
            start: past,
            last: past,
            shown: false,
        };
        let mut err = Vec::new();
        p.draw(&mut err, 100, 7);
        let text = String::from_utf8(err.clone()).unwrap();
        assert!(text.starts_with("\r\x1b[2K[==============="), "{text:?}");
        assert!(
            text.contains(" 50%") && text.contains(" 7 rows"),
            "{text:?}"
        );
        assert!(!text.contains('\n'));
        // A second draw within 150 ms is skipped.
        p.draw(&mut err, 150, 8);
        assert_eq!(err.len(), text.len());
        p.clear(&mut err);
        assert!(err.ends_with(b"\r\x1b[2K"));
    }
}
