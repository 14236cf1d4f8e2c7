//! Helpers shared by the CLI tests: run the built `rot`, read the committed reference CSVs,
//! compare numbers.
#![allow(dead_code)]

use std::io::Write;
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};

use rot_core::f64::Rotation;
use rot_core::glam::DVec3;

/// What a run of `rot` produced.
pub struct Run {
    pub stdout: String,
    pub stderr: String,
    pub status: i32,
}

/// The arguments of a command line, split at white space (`"convert --from ypr"`).
pub fn argv(line: &str) -> Vec<&str> {
    line.split_whitespace().collect()
}

/// Starts `rot ARGS` with stdin, stdout and stderr piped.
pub fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_rot"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn rot")
}

/// The peak resident set of process `pid` in KiB (VmHWM in /proc/PID/status), if there is one.
pub fn peak_rss_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Runs `rot ARGS` with `input` on stdin.
pub fn rot(args: &[&str], input: &[u8]) -> Run {
    let mut child = spawn(args);
    let mut stdin = child.stdin.take().unwrap();
    let input = input.to_vec();
    let writer = std::thread::spawn(move || {
        // rot may stop reading early (bad input): a broken pipe is fine.
        let _ = stdin.write_all(&input);
    });
    let out = child.wait_with_output().expect("wait rot");
    writer.join().unwrap();
    Run {
        stdout: String::from_utf8(out.stdout).expect("stdout is UTF-8"),
        stderr: String::from_utf8(out.stderr).expect("stderr is UTF-8"),
        status: out.status.code().expect("exit status"),
    }
}

/// Runs `rot ARGS` and asserts exit status 0 and an empty stderr.
pub fn rot_ok(args: &[&str], input: &str) -> String {
    let r = rot(args, input.as_bytes());
    assert_eq!(r.status, 0, "rot {args:?} failed: {}", r.stderr);
    assert_eq!(r.stderr, "", "rot {args:?} wrote to stderr");
    r.stdout
}

/// Runs `rot ARGS` on `input`; asserts exit status 2 and returns (stdout, stderr).
pub fn fails(args: &[&str], input: impl AsRef<[u8]>) -> (String, String) {
    let r = rot(args, input.as_ref());
    assert_eq!(
        r.status, 2,
        "rot {args:?}: exit status 2; stderr: {}",
        r.stderr
    );
    (r.stdout, r.stderr)
}

/// The path of a file in tests/data.
pub fn data_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("data")
        .join(name)
}

/// The text of a file in tests/data.
pub fn data(name: &str) -> String {
    std::fs::read_to_string(data_path(name)).expect("test data file")
}

/// The rows of a reference CSV (lines starting with `#` skipped), all numeric.
pub fn read_csv(name: &str) -> Vec<Vec<f64>> {
    read_csv_text(name)
        .into_iter()
        .map(|row| row.iter().map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// The rows of a reference CSV as text fields.
pub fn read_csv_text(name: &str) -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(data_path(name)).expect("reference file");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

/// The output of `rot` as rows of numbers.
pub fn parse_rows(out: &str) -> Vec<Vec<f64>> {
    out.lines()
        .map(|l| {
            l.split(',')
                .map(|x| {
                    x.parse()
                        .unwrap_or_else(|_| panic!("bad number {x:?} in {l:?}"))
                })
                .collect()
        })
        .collect()
}

/// Input text with one row of numbers per line (shortest round-trip text of each f64).
pub fn lines_of(rows: &[Vec<f64>], cols: std::ops::Range<usize>) -> String {
    let mut s = String::new();
    for row in rows {
        let fields: Vec<String> = row[cols.clone()].iter().map(|x| format!("{x:?}")).collect();
        s.push_str(&fields.join(","));
        s.push('\n');
    }
    s
}

/// The largest `diff` of a row of `got` from the row of `want` beside it.
pub fn worst(got: &[Vec<f64>], want: &[Vec<f64>], diff: impl Fn(&[f64], &[f64]) -> f64) -> f64 {
    assert_eq!(got.len(), want.len(), "one output row per input row");
    got.iter()
        .zip(want)
        .map(|(g, w)| diff(g, w))
        .fold(0.0, f64::max)
}

/// Largest componentwise difference.
pub fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Largest componentwise difference of two quaternions, up to sign (`q` ≡ `−q`).
pub fn quat_diff(a: &[f64], b: &[f64]) -> f64 {
    let neg: Vec<f64> = b.iter().map(|x| -x).collect();
    max_diff(a, b).min(max_diff(a, &neg))
}

/// `x` wrapped into `(−period/2, period/2]`.
pub fn wrap(x: f64, period: f64) -> f64 {
    let h = period / 2.0;
    let mut y = x % period;
    if y > h {
        y -= period;
    } else if y <= -h {
        y += period;
    }
    y
}

/// Largest difference of Euler angles, the first and third compared modulo a full turn
/// (`π` and `−π` are the same canonical angle).
pub fn euler_diff(a: &[f64], b: &[f64], full_turn: f64) -> f64 {
    assert_eq!(a.len(), 3);
    let d0 = wrap(a[0] - b[0], full_turn).abs();
    let d1 = (a[1] - b[1]).abs();
    let d2 = wrap(a[2] - b[2], full_turn).abs();
    d0.max(d1).max(d2)
}

// ---------------------------------------------------------------------------------------
// Tables with a header, for the estimation tests (`ahrs.rs`, `align.rs`).

/// The fields of a CSV line (no quotes in these files).
pub fn fields(line: &str) -> Vec<&str> {
    line.split(',').collect()
}

/// A table read from CSV text with a header: the names and the rows of text fields.
pub struct Table {
    pub names: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    pub fn parse(text: &str) -> Table {
        let mut lines = text.lines();
        let names = fields(lines.next().unwrap())
            .iter()
            .map(|s| s.to_string())
            .collect();
        let rows = lines
            .map(|l| fields(l).iter().map(|s| s.to_string()).collect())
            .collect();
        Table { names, rows }
    }

    /// The index of column `name`.
    pub fn col(&self, name: &str) -> usize {
        self.names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.names))
    }

    /// Row `k`'s number in column `name`.
    pub fn num(&self, k: usize, name: &str) -> f64 {
        self.rows[k][self.col(name)].parse().unwrap()
    }

    /// Row `k`'s vector in the three columns `names`.
    pub fn vec3(&self, k: usize, names: [&str; 3]) -> DVec3 {
        DVec3::new(
            self.num(k, names[0]),
            self.num(k, names[1]),
            self.num(k, names[2]),
        )
    }

    /// Row `k`'s integer in column `name`.
    pub fn int(&self, k: usize, name: &str) -> i128 {
        self.rows[k][self.col(name)].parse().unwrap()
    }
}

/// Asserts that the output table keeps every input column not in `read`, byte for byte and in
/// order, with `width` new columns where the first read column was.
pub fn keeps_the_other_columns(input: &Table, output: &Table, read: &[usize], width: usize) {
    let first = *read.iter().min().unwrap();
    assert_eq!(
        input.rows.len(),
        output.rows.len(),
        "one output line per input line"
    );
    let kept = |row: &[String]| -> Vec<String> {
        (0..row.len())
            .filter(|i| !read.contains(i))
            .map(|i| row[i].clone())
            .collect()
    };
    assert_eq!(
        kept(&input.names)[..first],
        output.names[..first],
        "{:?}",
        output.names
    );
    for (i, o) in input.rows.iter().zip(&output.rows) {
        let mut o = o.clone();
        o.drain(first..first + width);
        assert_eq!(kept(i), o);
    }
}

/// The quaternion `[x, y, z, w]` with `w ≥ 0` (as rot writes quaternions).
pub fn canonical(r: Rotation) -> [f64; 4] {
    r.canonical().to_xyzw()
}

/// `[x, y, z, w]` from the fields `at..at + 4` of an output row in `w, x, y, z` order.
pub fn wxyz_at(t: &Table, k: usize, at: usize) -> [f64; 4] {
    let v: Vec<f64> = (at..at + 4)
        .map(|i| t.rows[k][i].parse().unwrap())
        .collect();
    [v[1], v[2], v[3], v[0]]
}

/// The angle between two quaternions' rotations (radians).
pub fn angle_between(a: [f64; 4], b: [f64; 4]) -> f64 {
    let ra = Rotation::from_xyzw(a[0], a[1], a[2], a[3]).unwrap();
    let rb = Rotation::from_xyzw(b[0], b[1], b[2], b[3]).unwrap();
    ra.angle_to(rb)
}
