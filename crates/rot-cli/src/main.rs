//! `rot`: converts streams of rotations between representations, one rotation per line.
//!
//! ```text
//! echo 30,45,60 | rot convert --from euler:ZYX --to quat-wxyz --degrees
//! rot slerp --t 0,0.5,1 pairs.csv
//! ```
//!
//! Exit status: 0 on success (also when `--skip-invalid` skipped lines), 2 on bad input or bad
//! arguments (every row before the bad line is already written), 1 when reading or writing
//! fails.

use std::fs::File;
use std::io::{self, BufRead, BufReader, IsTerminal};
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

use rot_cli::jobs::{self, Convert, QuatOrder, Slerp};
use rot_cli::precision::{Precision, F32, F64};
use rot_cli::repr::{Options, Repr};
use rot_cli::run::{self, Settings, EXIT_BAD_INPUT, EXIT_IO};

const AFTER_HELP: &str = "\
Input: one rotation per line; numbers separated by commas and/or whitespace. Blank lines and
everything after '#' are ignored; CRLF line ends and a UTF-8 byte-order mark are accepted.
Output: comma-separated, the shortest text that reads back as exactly the same number.

Exit status: 0 success (also when --skip-invalid skipped lines), 2 bad input or arguments
(every row before the bad line is written), 1 read or write failure.";

/// Convert streams of 3D rotations between representations.
///
/// Conventions: Hamilton quaternions, active rotations, right-handed axes, row-major matrices.
/// Angles are radians unless --degrees.
#[derive(Parser)]
#[command(name = "rot", version, after_help = AFTER_HELP)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Convert each line from one representation to another
    ///
    /// REPR is one of:
    ///   quat-xyzw        quaternion x, y, z, w (scalar last); normalised on input,
    ///                    written with w >= 0
    ///   quat-wxyz        quaternion w, x, y, z (scalar first); likewise
    ///   matrix           3x3 rotation matrix, 9 numbers row by row
    ///   matrix-colmajor  3x3 rotation matrix, 9 numbers column by column
    ///   rotvec           rotation vector x, y, z (axis times angle, |v| <= pi on output)
    ///   axis-angle       axis x, y, z, angle (axis normalised; angle in [0, pi] on output)
    ///   euler:SEQ        Euler angles, SEQ one of the 24 conventions: uppercase "ZYX" is
    ///                    intrinsic, lowercase "zyx" extrinsic (scipy's rule)
    ///   ypr              yaw, pitch, roll = euler:ZYX
    #[command(verbatim_doc_comment, after_help = AFTER_HELP)]
    Convert(ConvertArgs),
    /// Interpolate between two quaternions on each line (spherical, the short way).
    ///
    /// Each line holds two quaternions (8 numbers); for each t, one output line with the
    /// interpolated quaternion, in the same order as the input.
    #[command(after_help = AFTER_HELP)]
    Slerp(SlerpArgs),
}

#[derive(Args)]
struct ConvertArgs {
    /// Representation of the input lines.
    #[arg(long, value_name = "REPR", value_parser = parse_repr)]
    from: Repr,
    /// Representation of the output lines.
    #[arg(long, value_name = "REPR", value_parser = parse_repr)]
    to: Repr,
    /// Angles in and out in degrees (Euler angles, axis-angle angle, rotation-vector length).
    #[arg(long)]
    degrees: bool,
    /// Matrices: take the nearest rotation instead of refusing one farther than 1e-6 from
    /// orthonormal (a reflection is still refused).
    #[arg(long)]
    orthonormalize: bool,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct SlerpArgs {
    /// Interpolation parameters in [0, 1], comma-separated (0 gives the first quaternion).
    #[arg(
        long = "t",
        value_name = "T[,T...]",
        value_delimiter = ',',
        required = true,
        allow_hyphen_values = true
    )]
    t: Vec<String>,
    /// Order of the numbers of each quaternion, in and out.
    #[arg(long, value_enum, default_value = "xyzw")]
    quat_order: QuatOrder,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct CommonArgs {
    /// Compute in single precision (f32) instead of f64.
    #[arg(long = "f32")]
    f32: bool,
    /// Skip the first line (a header).
    #[arg(long)]
    header: bool,
    /// Report bad lines on stderr, skip them and go on; print a count at the end.
    #[arg(long)]
    skip_invalid: bool,
    /// Input file; standard input if absent or "-".
    #[arg(value_name = "FILE")]
    file: Option<PathBuf>,
}

fn parse_repr(s: &str) -> Result<Repr, String> {
    s.parse()
}

/// An opened input: the reader, its name for messages, its size when it is a regular file.
type Opened = (Box<dyn BufRead>, String, Option<u64>);

/// Opens FILE, or standard input for none or "-".
fn open(file: &Option<PathBuf>) -> Result<Opened, String> {
    match file {
        Some(path) if path.as_os_str() != "-" => {
            let name = path.display().to_string();
            let f = File::open(path).map_err(|e| format!("cannot open {name}: {e}"))?;
            let size = f.metadata().ok().filter(|m| m.is_file()).map(|m| m.len());
            Ok((
                Box::new(BufReader::with_capacity(128 * 1024, f)),
                name,
                size,
            ))
        }
        _ => Ok((
            Box::new(BufReader::with_capacity(128 * 1024, io::stdin().lock())),
            "standard input".into(),
            None,
        )),
    }
}

fn settings(common: &CommonArgs, name: String, size: Option<u64>) -> Settings {
    Settings {
        header: common.header,
        skip_invalid: common.skip_invalid,
        progress_total: size.filter(|_| io::stderr().is_terminal()),
        input_name: name,
    }
}

fn convert<P: Precision>(args: &ConvertArgs) -> u8 {
    let (input, name, size) = match open(&args.common.file) {
        Ok(x) => x,
        Err(msg) => return fail(EXIT_IO, &msg),
    };
    let mut job = Convert {
        from: args.from,
        to: args.to,
        options: Options {
            degrees: args.degrees,
            orthonormalize: args.orthonormalize,
        },
    };
    let settings = settings(&args.common, name, size);
    run::run::<P, _, _, _, _>(
        &mut job,
        input,
        io::stdout().lock(),
        io::stderr().lock(),
        &settings,
    )
}

fn slerp<P: Precision>(args: &SlerpArgs) -> u8 {
    let ts = match jobs::parse_ts::<P::Real>(&args.t) {
        Ok(ts) => ts,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let (input, name, size) = match open(&args.common.file) {
        Ok(x) => x,
        Err(msg) => return fail(EXIT_IO, &msg),
    };
    let mut job = Slerp {
        ts,
        order: args.quat_order,
    };
    let settings = settings(&args.common, name, size);
    run::run::<P, _, _, _, _>(
        &mut job,
        input,
        io::stdout().lock(),
        io::stderr().lock(),
        &settings,
    )
}

fn fail(status: u8, msg: &str) -> u8 {
    eprintln!("error: {msg}");
    status
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let status = match &cli.command {
        Command::Convert(a) if a.common.f32 => convert::<F32>(a),
        Command::Convert(a) => convert::<F64>(a),
        Command::Slerp(a) if a.common.f32 => slerp::<F32>(a),
        Command::Slerp(a) => slerp::<F64>(a),
    };
    ExitCode::from(status)
}
