//! `rot`: converts streams of rotations (and poses) between representations, one per line,
//! or the rotation's columns of a table (CSV, TSV, whitespace) with every other column kept.
//!
//! ```text
//! echo 30,45,60 | rot convert --from euler:ZYX --to quat-wxyz --degrees
//! rot convert --header --columns 'q[0]..q[3]' --from quat-wxyz --to ypr --degrees log.csv
//! rot slerp --t 0,0.5,1 pairs.csv
//! rot convert --from quat-wxyz --to quat-xyzw --from-frame NED/FRD --to-frame ENU/FLU px4.csv
//! rot convert --header --columns x..qw --from pose-xyzw --to matrix4 poses.csv
//! rot integrate --header --time timestamp --time-unit us --columns 2-4 --to quat-wxyz px4.csv
//! rot velocity --header --time %time --time-unit ns --columns 5-8 --from quat-xyzw --frame body imu.csv
//! rot align --header --pairs 4 --a 'M1:X..M4:Z' --b 'B1:X..B4:Z' --to quat-xyzw --rssd markers.csv
//! rot ahrs --filter madgwick --header --time timestamp --time-unit us \
//!     --gyro 'gyro_rad[0]..gyro_rad[2]' --accel 'accelerometer_m_s2[0]..accelerometer_m_s2[2]' \
//!     --to quat-wxyz px4.csv
//! ```
//!
//! Exit status: 0 on success (also when `--skip-invalid` skipped lines), 2 on bad input or bad
//! arguments (every row before the bad line is already written), 1 when reading or writing
//! fails.

use std::fs::File;
use std::io::{self, BufRead, BufReader, IsTerminal};
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};
use rot_core::{Attitude, DeltaAngleMethod, FilterStep, RateFrame, RateMethod};

use rot_cli::estimate::{Ahrs, Align, AlignOutput, FilterSpec, Initial};
use rot_cli::frames::{self, FrameSpec};
use rot_cli::input::{self, Delim};
use rot_cli::jobs::{self, Apply, Binary, BinaryOp, Mean, QuatOrder, Slerp, Unary, UnaryOp};
use rot_cli::motion::{GyroInput, Integrate, Timing, Unwrap, Velocity};
use rot_cli::output::{Format, NumberStyle};
use rot_cli::poses::{PoseApply, PoseCompose, PoseMean, PoseOp, PoseUnary};
use rot_cli::precision::{Precision, Real, F32, F64};
use rot_cli::repr::{self, AnyRepr, Options, PoseRepr, Repr, POSE_NAMES, REPR_NAMES};
use rot_cli::run::{self, ColumnSet, Job, Settings, TableSettings, EXIT_BAD_INPUT, EXIT_IO};
use rot_cli::stamps::TimeUnit;
use rot_cli::table::ColumnSpec;

const AFTER_HELP: &str = "\
Input without --columns: one rotation per line; numbers separated by commas and/or whitespace;
blank lines and everything after '#' are ignored.
Input with --columns (or --delimiter): a table. Fields are separated by the delimiter found on
the first line (comma, tab, semicolon, or whitespace; --delimiter to say), RFC 4180 quotes
allowed; every line has as many fields as the first. The columns read are replaced by the
output, written where the first of them was; every other field passes through byte for byte.
COLUMNS lists header names (with --header), 1-based numbers, or ranges: 'q[0]..q[3]', 2-5,
qw,qx,qy,qz. A name with a comma is written in double quotes.
CRLF line ends and a UTF-8 byte-order mark are accepted. Output: the shortest text that reads
back as exactly the same number (--precision N: N significant digits).

Exit status: 0 success (also when --skip-invalid skipped lines), 2 bad input or arguments
(every row before the bad line is written), 1 read or write failure.";

/// Convert and combine streams of 3D rotations and poses.
///
/// Conventions: Hamilton quaternions, active rotations, right-handed axes, row-major matrices;
/// a pose (rigid transform) maps a point p to R p + t. Angles are radians unless --degrees.
#[derive(Parser)]
#[command(name = "rot", version, after_help = AFTER_HELP)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Convert each rotation (or pose) from one representation to another
    ///
    /// REPR is a rotation:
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
    /// or a pose (a rigid transform: the rotation R, then the translation t):
    ///   pose-xyzw        position x, y, z, then quaternion qx, qy, qz, qw (ROS's Pose);
    ///                    the quaternion normalised on input, written with qw >= 0
    ///   pose-wxyz        position x, y, z, then quaternion qw, qx, qy, qz; likewise
    ///   matrix4          4x4 homogeneous matrix [[R, t], [0 0 0 1]], 16 numbers row by
    ///                    row; the last row must be 0 0 0 1 (to 1e-6)
    ///   exp6             exponential coordinates (scipy's): rotation vector x, y, z, then
    ///                    the translation part of the twist x, y, z
    /// A rotation converts to a pose with no translation; a pose does not convert to a
    /// rotation (the translation would be lost: read the rotation's columns instead).
    #[command(verbatim_doc_comment, after_help = AFTER_HELP)]
    Convert(ConvertArgs),
    /// The inverse of each rotation (the transpose of its matrix) or pose (R^T, -R^T t)
    #[command(after_help = AFTER_HELP)]
    Inverse(InverseArgs),
    /// Compose two rotations or poses on each line (a·b: b first, then a), or each with a
    /// fixed one (--by)
    ///
    /// A rotation composed with a pose is the pose with that rotation and no translation;
    /// the result is then a pose.
    #[command(after_help = AFTER_HELP)]
    Compose(ComposeArgs),
    /// Rotate the vector on each line by the line's rotation (or a fixed one, --by), or
    /// transform the point by the line's pose: R p + t (R v with --directions)
    ///
    /// Without --columns a line holds the vector x, y, z, then the rotation or pose.
    #[command(after_help = AFTER_HELP)]
    Apply(ApplyArgs),
    /// The angle between the two rotations on each line, in [0, pi] (or degrees)
    #[command(after_help = AFTER_HELP)]
    Angle(AngleArgs),
    /// The weighted chordal mean of the rotations (scipy's Rotation.mean), or of poses (the
    /// rotations' and the mean translation, scipy's RigidTransform.mean), of the whole input
    /// or of each group of contiguous lines (--group-by); memory stays flat
    #[command(after_help = AFTER_HELP)]
    Mean(MeanArgs),
    /// Interpolate between two quaternions on each line (spherical, the short way).
    ///
    /// Each line holds two quaternions (8 numbers); for each t, one output line with the
    /// interpolated quaternion, in the same order as the input.
    #[command(after_help = AFTER_HELP)]
    Slerp(SlerpArgs),
    /// Integrate a gyroscope stream (x, y, z per line) into the attitude at each line
    ///
    /// Rate samples (--input rate, rad/s or deg/s with --degrees) at a fixed --rate HZ or at
    /// the times of a --time column: the first line's attitude is --initial (default: the
    /// identity), each later line's the attitude at its time. Delta angles (--input
    /// delta-angle, the rotation vector of each sample interval, as IMU FIFOs deliver them):
    /// each line's attitude is the one at the end of its interval.
    ///
    /// Methods (rot-core's RateMethod and DeltaAngleMethod):
    ///   zero-order-hold  rates: each line's rate held until the next line, phi = w0 dt
    ///                    (first order, no latency)
    ///   second-order     rates: phi = (w0 + w1) dt / 2 + dt^2/12 w0 x w1 (second order;
    ///                    needs the next sample: one sample of latency) [default for rates]
    ///   uncorrected      delta angles: phi = dtheta (second order)
    ///   coning           delta angles: phi = dtheta_k + 1/12 dtheta_(k-1) x dtheta_k
    ///                    (Bortz, Savage; third order, no latency) [default for delta angles]
    /// Each step is applied exactly: q <- q exp(phi / 2). Rates are body rates (what a
    /// gyroscope strapped to the body measures) unless --frame world.
    #[command(verbatim_doc_comment, after_help = TIME_HELP)]
    Integrate(IntegrateArgs),
    /// The angular velocity at each line of a stream of attitudes (x, y, z in rad/s, or
    /// deg/s with --degrees)
    ///
    /// Central differences on the log map (rot-core's angular_velocities): with w- and w+ the
    /// constant rates over the intervals before and after a line, of lengths h- and h+,
    /// w = (h+ w- + h- w+) / (h- + h+), second order for uneven spacing; the first and last
    /// lines take the rate of their one interval. q and -q between lines change nothing; the
    /// motion between two lines must be less than a half turn. --frame is required: body
    /// (the attitude's own axes, what a gyroscope measures) or world (w_world = R w_body).
    #[command(verbatim_doc_comment, after_help = TIME_HELP)]
    Velocity(VelocityArgs),
    /// Unwrap Euler angles into continuous ones (no jumps of 360 degrees, no flips where the
    /// middle angle passes its limit), or wrap them back into the canonical ranges (--wrap)
    ///
    /// Each triple becomes the triple of the same rotation nearest the line before's (rot-core's
    /// unwrap_euler): each angle moved by a multiple of 2 pi, or the other triple of the same
    /// rotation, (a + pi, pi - b, c + pi) for Tait-Bryan sequences and (a + pi, -b, c + pi) for
    /// proper Euler ones, whichever is nearer; at gimbal lock the split between the first
    /// and third angles is kept from the line before. The first line is left as it is.
    #[command(verbatim_doc_comment, after_help = AFTER_HELP)]
    Unwrap(UnwrapArgs),
    /// The rotation that best maps vectors b onto vectors a (Wahba's problem, scipy's
    /// Rotation.align_vectors(a, b, weights)), one per line or one per group of lines
    ///
    /// scipy's argument order: a the targets, b the sources. The rotation R minimises
    /// sum_i w_i |a_i - R b_i|^2, so R b_i is close to a_i (rot-core's
    /// Rotation::align_vectors). Any unit; a vector's length weighs like its weight
    /// (normalise the vectors to align directions only).
    ///
    /// Layout:
    ///   --pairs K    each line holds one set: K targets (x, y, z each), then K sources,
    ///                then (with --weights, K columns) K weights; one rotation per line,
    ///                written where the first target was (1 <= K <= 9)
    ///   otherwise    each line holds one pair: a target x, y, z, then a source x, y, z
    ///                (with --weights, one column: its weight); the pairs of the whole input,
    ///                or of each group of contiguous lines with the same --group-by value (a
    ///                frame number), give one rotation, written after the group's value.
    ///                A group's pairs are held in memory until it ends.
    /// Groups are marked by a column, not by blank lines: blank lines are ignored everywhere
    /// in rot, and a column survives sorting, filtering and CSV tools.
    ///
    /// Output: the rotation in --to; --rssd adds the root-sum-square distance
    /// sqrt(sum_i w_i |a_i - R b_i|^2); --sensitivity adds scipy's sensitivity matrix (9
    /// numbers, row by row), defined for two pairs or more, none weighted infinitely.
    /// --primary aligns the first pair of each set exactly (scipy's infinite weight) and the
    /// others only turn about it. One pair gives the minimal rotation between its two
    /// vectors; sets with no unique answer (zero vectors, all vectors on one line, weights
    /// all zero) are errors at their line.
    #[command(verbatim_doc_comment, after_help = AFTER_HELP)]
    Align(AlignArgs),
    /// Estimate the attitude along a stream of gyroscope, accelerometer (and magnetometer)
    /// readings with the Madgwick or the Mahony filter
    ///
    /// Each line holds a gyroscope reading (rad/s, deg/s with --degrees), an accelerometer
    /// reading (specific force, +g upward at rest as accelerometers read it, any unit) and,
    /// with --mag, a magnetometer reading (any unit); --gyro, --accel and --mag name their
    /// columns (without --gyro and --accel: the next six columns, or beside a --time column
    /// the ones nothing else reads, in that order). As the ahrs package runs a recording:
    /// the first line's attitude is --initial; each later line's is the filter updated with
    /// that line's readings over the time since the line before (--rate HZ, or a --time
    /// column).
    ///
    /// The attitude maps the sensor's axes to the filter's world axes, z up: Madgwick's
    /// x = magnetic north, y = west (NWU), Mahony's x = east, y = magnetic north (ENU), as
    /// ahrs writes their reference fields (without a magnetometer the heading is only
    /// integrated). For PX4's axes, `rot convert --from-frame NWU/FRD --to-frame NED/FRD`
    /// re-expresses Madgwick's.
    ///
    /// Filters (rot-core's Madgwick and Mahony, as the ahrs package, version 0.4.0, has them):
    ///   madgwick   Madgwick's gradient-descent filter (2010): --gain beta [default 0.033,
    ///              0.041 with --mag, as ahrs]
    ///   mahony     Mahony's complementary filter: --kp [default 1], --ki [default 0.3],
    ///              --initial-bias; --bias writes its gyroscope-bias estimate
    /// Steps (--step):
    ///   first-order  q <- normalise(q + dq/dt dt), the filters as defined [default]
    ///   exact        q <- q exp(w dt / 2) with the corrected rate w, the exact step of
    ///                rot integrate (a deviation from ahrs)
    /// --initial REPR:NUMBERS (default: the identity), or --initial triad: the attitude of
    /// the first line's accelerometer and magnetometer readings (needs --mag; rot-core's
    /// Rotation::from_gravity_and_field in the filter's world axes, no declination).
    #[command(verbatim_doc_comment, after_help = TIME_HELP)]
    Ahrs(AhrsArgs),
    /// Print the named frames of --from-frame and --to-frame: where x, y, z point, handedness
    Frames,
}

const TIME_HELP: &str = "\
Times: --rate HZ (a fixed period of 1/HZ seconds), or --time COLUMN with --time-unit s, ms,
us or ns: integer microseconds as PX4 logs write them, 19-digit nanoseconds as ROS writes
them, or decimal seconds. Time stamps are read exactly (never through a float: an f64
cannot hold 1.7e18 ns to the nanosecond) and two stamps are differenced as integers before
the difference is converted to seconds. They must increase strictly from line to line. The
time column passes through unchanged; without --columns the rotation's (or rate's) columns
are the other columns.

Input without --columns or --time: one sample per line; numbers separated by commas and/or
whitespace; blank lines and everything after '#' are ignored. With --columns (or --time, or
--delimiter): a table, read as by the other commands; the columns read are replaced by the
output, written where the first of them was; every other field passes through byte for byte.

Exit status: 0 success (also when --skip-invalid skipped lines), 2 bad input or arguments
(every row before the bad line is written), 1 read or write failure.";

#[derive(Args)]
struct RotationArgs {
    /// Angles in and out in degrees (Euler angles, axis-angle angle, rotation-vector length,
    /// exp6's rotation vector, the angle of `rot angle`, and --by).
    #[arg(long)]
    degrees: bool,
    /// Matrices (and matrix4's 3x3 block): take the nearest rotation instead of refusing one
    /// farther than 1e-6 from orthonormal (a reflection is still refused).
    #[arg(long)]
    orthonormalize: bool,
}

impl RotationArgs {
    fn options(&self) -> Options {
        Options {
            degrees: self.degrees,
            orthonormalize: self.orthonormalize,
        }
    }
}

#[derive(Args)]
struct ConvertArgs {
    /// Representation of the input rotations (or poses).
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    from: AnyRepr,
    /// Representation of the output rotations (or poses).
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    to: AnyRepr,
    /// The rotation's (or pose's) columns.
    #[arg(long, value_name = "COLUMNS")]
    columns: Option<String>,
    #[command(flatten)]
    rot: RotationArgs,
    #[command(flatten)]
    frames: FrameArgs,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct InverseArgs {
    /// Representation of the input rotations (or poses).
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    from: AnyRepr,
    /// Representation of the output (default: --from).
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    to: Option<AnyRepr>,
    /// The rotation's (or pose's) columns.
    #[arg(long, value_name = "COLUMNS")]
    columns: Option<String>,
    #[command(flatten)]
    rot: RotationArgs,
    #[command(flatten)]
    frames: FrameArgs,
    #[command(flatten)]
    common: CommonArgs,
}

/// `--order` of `rot compose --by`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Order {
    /// by · q: the fixed rotation is applied after the line's (a turn of the world frame).
    After,
    /// q · by: the fixed rotation is applied first (a turn of the body frame).
    Before,
}

#[derive(Args)]
struct ComposeArgs {
    /// Representation of the first rotation (or pose).
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    from: AnyRepr,
    /// Representation of the second rotation or pose (default: --from).
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    from2: Option<AnyRepr>,
    /// Representation of the output (default: --from, or the pose representation read if
    /// one of the two is a pose).
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    to: Option<AnyRepr>,
    /// The first rotation's (or pose's) columns.
    #[arg(long, value_name = "COLUMNS")]
    columns: Option<String>,
    /// The second rotation's (or pose's) columns.
    #[arg(long, value_name = "COLUMNS", conflicts_with = "by")]
    columns2: Option<String>,
    /// A fixed rotation or pose instead of a second one on each line: REPR:NUMBERS, such as
    /// euler:ZYX:30,0,0 (with --degrees), quat-xyzw:0,0,0.7071,0.7071 or
    /// pose-xyzw:1,0,0,0,0,0,1.
    #[arg(long, value_name = "REPR:NUMBERS", allow_hyphen_values = true)]
    by: Option<String>,
    /// With --by: apply the fixed rotation after the line's (by·q) or before it (q·by).
    #[arg(long, value_enum, default_value = "after", requires = "by")]
    order: Order,
    #[command(flatten)]
    rot: RotationArgs,
    #[command(flatten)]
    frames: FrameArgs,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct ApplyArgs {
    /// Representation of the rotation or pose.
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    from: Option<AnyRepr>,
    /// The vector's columns (3).
    #[arg(long, value_name = "COLUMNS")]
    vectors: Option<String>,
    /// The rotation's (or pose's) columns.
    #[arg(long, value_name = "COLUMNS", conflicts_with = "by")]
    columns: Option<String>,
    /// A fixed rotation or pose for every vector: REPR:NUMBERS, such as euler:ZYX:90,0,0 or
    /// pose-xyzw:1,2,3,0,0,0,1.
    #[arg(long, value_name = "REPR:NUMBERS", allow_hyphen_values = true)]
    by: Option<String>,
    /// The vectors are directions: a pose turns them by its rotation only (R v, no
    /// translation). A rotation turns points and directions alike.
    #[arg(long)]
    directions: bool,
    #[command(flatten)]
    rot: RotationArgs,
    #[command(flatten)]
    frames: FrameArgs,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct AngleArgs {
    /// Representation of the first rotation.
    #[arg(long, value_name = "REPR", value_parser = parse_rotation)]
    from: Repr,
    /// Representation of the second rotation (default: --from).
    #[arg(long, value_name = "REPR", value_parser = parse_rotation)]
    from2: Option<Repr>,
    /// The first rotation's columns.
    #[arg(long, value_name = "COLUMNS")]
    columns: Option<String>,
    /// The second rotation's columns.
    #[arg(long, value_name = "COLUMNS")]
    columns2: Option<String>,
    #[command(flatten)]
    rot: RotationArgs,
    #[command(flatten)]
    frames: FrameArgs,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct MeanArgs {
    /// Representation of the input rotations (or poses).
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    from: AnyRepr,
    /// Representation of the mean (default: --from).
    #[arg(long, value_name = "REPR", value_parser = parse_any)]
    to: Option<AnyRepr>,
    /// The rotation's (or pose's) columns.
    #[arg(long, value_name = "COLUMNS")]
    columns: Option<String>,
    /// The column holding each rotation's weight (>= 0).
    #[arg(long, value_name = "COLUMN")]
    weights: Option<String>,
    /// One mean per group of contiguous lines with the same value in this column (written
    /// first on each output row); a value that comes back after another group is an error.
    #[arg(long, value_name = "COLUMN")]
    group_by: Option<String>,
    #[command(flatten)]
    rot: RotationArgs,
    #[command(flatten)]
    frames: FrameArgs,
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
    /// The two quaternions' columns (8).
    #[arg(long, value_name = "COLUMNS")]
    columns: Option<String>,
    #[command(flatten)]
    frames: FrameArgs,
    #[command(flatten)]
    common: CommonArgs,
}

/// `--input` of `rot integrate`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum InputKind {
    /// Rate samples (rad/s; deg/s with --degrees).
    Rate,
    /// Delta-angle increments (radians; degrees with --degrees).
    DeltaAngle,
}

/// `--method` of `rot integrate`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum MethodArg {
    /// Rates: the rate held over each interval (first order).
    ZeroOrderHold,
    /// Rates: trapezoid plus the coning term (second order, one sample of latency).
    SecondOrder,
    /// Delta angles: each increment as the rotation vector.
    Uncorrected,
    /// Delta angles: with the coning correction (Bortz, Savage).
    Coning,
}

/// The frame of an angular velocity (`--frame`).
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum FrameArg {
    /// The body's own axes (what a strapped-down gyroscope measures): w_body = R^-1 w_world.
    Body,
    /// The fixed world axes.
    World,
}

impl FrameArg {
    fn rate_frame(self) -> RateFrame {
        match self {
            FrameArg::Body => RateFrame::Body,
            FrameArg::World => RateFrame::World,
        }
    }
}

#[derive(Args)]
struct TimingArgs {
    /// The samples' fixed rate in Hz (a period of 1/HZ seconds between lines).
    #[arg(long, value_name = "HZ", conflicts_with = "time")]
    rate: Option<f64>,
    /// The column of each line's time stamp (header name with --header, or 1-based number);
    /// needs --time-unit. Passed through unchanged.
    #[arg(long, value_name = "COLUMN", requires = "time_unit")]
    time: Option<String>,
    /// The unit of --time: s (decimal seconds), ms, us (PX4's integer microseconds) or ns
    /// (ROS's 19-digit nanoseconds).
    #[arg(long, value_enum, value_name = "UNIT", requires = "time")]
    time_unit: Option<TimeUnit>,
}

impl TimingArgs {
    /// The timing asked for; a fixed rate refuses --skip-invalid (a skipped line's time
    /// would be lost).
    fn timing(&self, skip_invalid: bool) -> Result<Timing, String> {
        match (self.rate, self.time_unit) {
            (Some(hz), _) => {
                let period = 1.0 / hz;
                if !(hz.is_finite() && hz > 0.0 && period.is_finite()) {
                    return Err(format!(
                        "--rate {hz}: the rate must be a finite number of Hz above 0"
                    ));
                }
                if skip_invalid {
                    return Err("--skip-invalid with --rate would lose the time of each \
                                skipped line: give the times in a column (--time)"
                        .into());
                }
                Ok(Timing::Period(period))
            }
            (None, Some(unit)) => Ok(Timing::Stamps(unit)),
            (None, None) => Err("give the samples' times: --rate HZ (a fixed rate), or \
                                 --time COLUMN --time-unit s|ms|us|ns"
                .into()),
        }
    }
}

#[derive(Args)]
struct IntegrateArgs {
    /// Representation of the output attitudes.
    #[arg(long, value_name = "REPR", value_parser = parse_rotation)]
    to: Repr,
    /// The three columns of each sample (x, y, z).
    #[arg(long, value_name = "COLUMNS")]
    columns: Option<String>,
    /// What each line holds: rate samples or delta-angle increments.
    #[arg(long, value_enum, default_value = "rate")]
    input: InputKind,
    /// The integration method [default: second-order for rates, coning for delta angles].
    #[arg(long, value_enum)]
    method: Option<MethodArg>,
    /// The attitude at the first sample (before the first increment): REPR:NUMBERS, such
    /// as quat-wxyz:1,0,0,0 or ypr:90,0,0 (with --degrees). Default: the identity.
    #[arg(long, value_name = "REPR:NUMBERS", allow_hyphen_values = true)]
    initial: Option<String>,
    /// The frame of the rates: body (default: what a gyroscope measures) or world (with
    /// --method zero-order-hold only: the exact step exp(w dt / 2) q).
    #[arg(long, value_enum, default_value = "body")]
    frame: FrameArg,
    #[command(flatten)]
    timing: TimingArgs,
    #[command(flatten)]
    rot: RotationArgs,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct VelocityArgs {
    /// Representation of the input attitudes.
    #[arg(long, value_name = "REPR", value_parser = parse_rotation)]
    from: Repr,
    /// The attitude's columns.
    #[arg(long, value_name = "COLUMNS")]
    columns: Option<String>,
    /// The frame of the output (required): body (the attitude's own axes) or world.
    #[arg(long, value_enum, required = true)]
    frame: Option<FrameArg>,
    #[command(flatten)]
    timing: TimingArgs,
    #[command(flatten)]
    rot: RotationArgs,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct UnwrapArgs {
    /// The Euler convention of the triples: euler:SEQ or ypr.
    #[arg(long, value_name = "REPR", value_parser = parse_euler)]
    from: Repr,
    /// The triple's columns.
    #[arg(long, value_name = "COLUMNS")]
    columns: Option<String>,
    /// Wrap each triple into the canonical ranges instead (first and third angle in
    /// [-pi, pi], the middle in [-pi/2, pi/2] or [0, pi]).
    #[arg(long)]
    wrap: bool,
    /// Angles in and out in degrees.
    #[arg(long)]
    degrees: bool,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct AlignArgs {
    /// Representation of the output rotations.
    #[arg(long, value_name = "REPR", value_parser = parse_rotation)]
    to: Repr,
    /// Each line holds K pairs (K targets, then K sources) and gives one rotation; without
    /// it, each line holds one pair and a group of lines gives one rotation.
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u8).range(1..=9))]
    pairs: Option<u8>,
    /// The targets' columns (3 per pair; scipy's a).
    #[arg(long = "a", visible_alias = "targets", value_name = "COLUMNS")]
    a: Option<String>,
    /// The sources' columns (3 per pair; scipy's b).
    #[arg(long = "b", visible_alias = "sources", value_name = "COLUMNS")]
    b: Option<String>,
    /// The weights' columns (one per pair, each >= 0).
    #[arg(long, value_name = "COLUMNS")]
    weights: Option<String>,
    /// Align the first pair of each set exactly (scipy's infinite weight; its weight column,
    /// if any, is read but not used).
    #[arg(long)]
    primary: bool,
    /// One rotation per group of contiguous lines with the same value in this column (written
    /// first on each output row); a value that comes back after another group is an error.
    #[arg(long, value_name = "COLUMN", conflicts_with = "pairs")]
    group_by: Option<String>,
    /// Write the root-sum-square distance after the rotation.
    #[arg(long)]
    rssd: bool,
    /// Write scipy's sensitivity matrix (9 numbers, row by row) after the rotation (and the
    /// RSSD).
    #[arg(long, conflicts_with = "primary")]
    sensitivity: bool,
    /// Angles out in degrees (Euler angles, axis-angle angle, rotation-vector length).
    #[arg(long)]
    degrees: bool,
    #[command(flatten)]
    common: CommonArgs,
}

/// `--filter` of `rot ahrs`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum FilterArg {
    /// Madgwick's gradient-descent filter (gain --gain).
    Madgwick,
    /// Mahony's complementary filter (gains --kp, --ki).
    Mahony,
}

/// `--step` of `rot ahrs`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
enum StepArg {
    /// q <- normalise(q + dq/dt dt): the filters as defined.
    FirstOrder,
    /// q <- q exp(w dt / 2): the exact step (a deviation from the reference).
    Exact,
}

#[derive(Args)]
struct AhrsArgs {
    /// The filter.
    #[arg(long, value_enum)]
    filter: FilterArg,
    /// Representation of the output attitudes.
    #[arg(long, value_name = "REPR", value_parser = parse_rotation)]
    to: Repr,
    /// The gyroscope's columns (x, y, z).
    #[arg(long, value_name = "COLUMNS")]
    gyro: Option<String>,
    /// The accelerometer's columns (x, y, z).
    #[arg(long, value_name = "COLUMNS")]
    accel: Option<String>,
    /// Lines carry a magnetometer reading: its columns (x, y, z; 7-9 for plain lines of
    /// nine numbers).
    #[arg(long, value_name = "COLUMNS")]
    mag: Option<String>,
    /// Madgwick's gain beta [default: 0.033, or 0.041 with --mag].
    #[arg(long, value_name = "BETA", allow_hyphen_values = true)]
    gain: Option<f64>,
    /// Mahony's proportional gain [default: 1].
    #[arg(long, value_name = "KP", allow_hyphen_values = true)]
    kp: Option<f64>,
    /// Mahony's integral gain [default: 0.3].
    #[arg(long, value_name = "KI", allow_hyphen_values = true)]
    ki: Option<f64>,
    /// How the attitude advances each sample.
    #[arg(long, value_enum, default_value = "first-order")]
    step: StepArg,
    /// The attitude at the first line: REPR:NUMBERS, such as quat-wxyz:1,0,0,0 or
    /// ypr:90,0,0 (with --degrees), or triad (from the first line's accelerometer and
    /// magnetometer). Default: the identity.
    #[arg(long, value_name = "REPR:NUMBERS|triad", allow_hyphen_values = true)]
    initial: Option<String>,
    /// Mahony's initial gyroscope-bias estimate x,y,z (rad/s, deg/s with --degrees).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    initial_bias: Option<String>,
    /// Write Mahony's gyroscope-bias estimate (bx, by, bz) after the attitude.
    #[arg(long)]
    bias: bool,
    #[command(flatten)]
    timing: TimingArgs,
    /// Gyroscope rates (and --initial-bias, the bias out) in deg/s, angles in and out in
    /// degrees.
    #[arg(long)]
    degrees: bool,
    #[command(flatten)]
    common: CommonArgs,
}

#[derive(Args)]
struct FrameArgs {
    /// The frames of the rotations read: WORLD/BODY for attitudes (body axes to world axes,
    /// such as NED/FRD), one frame for rotations within one space (such as ENU); with
    /// --to-frame. `rot frames` lists the names.
    #[arg(long, value_name = "FRAME", value_parser = parse_frame, requires = "to_frame")]
    from_frame: Option<FrameSpec>,
    /// The frames of the output, as --from-frame (a pair for a pair, one frame for one):
    /// C_w R C_bᵀ for attitudes, C R Cᵀ for one frame (a pose's translation as a position:
    /// C_w t); `apply` writes the rotated vector (or transformed point) in the target's world
    /// axes.
    #[arg(long, value_name = "FRAME", value_parser = parse_frame, requires = "from_frame")]
    to_frame: Option<FrameSpec>,
}

impl FrameArgs {
    /// The re-expression asked for, if any.
    fn attitude(&self) -> Result<Option<Attitude>, String> {
        match (self.from_frame, self.to_frame) {
            (Some(f), Some(t)) => frames::attitude(f, t).map(Some),
            _ => Ok(None),
        }
    }
}

#[derive(Args)]
struct CommonArgs {
    /// Compute in single precision (f32) instead of f64.
    #[arg(long = "f32")]
    f32: bool,
    /// The first line holds column names: read them (for COLUMNS) and write a header with
    /// names for the output's columns.
    #[arg(long)]
    header: bool,
    /// Names for the output's columns in the header (and JSON keys), comma-separated.
    #[arg(long, value_name = "A,B,...")]
    names: Option<String>,
    /// Field delimiter of a table: comma, tab, semicolon or space (runs of whitespace);
    /// detected on the first line if absent.
    #[arg(long, value_name = "DELIM", value_parser = parse_delim)]
    delimiter: Option<Delim>,
    /// Output format (default: CSV; a table keeps its own delimiter).
    #[arg(long, value_enum)]
    format: Option<Format>,
    /// Write numbers with N significant digits (1 to 17) instead of the shortest text that
    /// reads back exactly.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(1..=17))]
    precision: Option<u8>,
    /// Report bad lines on stderr, skip them and go on; print a count at the end.
    #[arg(long)]
    skip_invalid: bool,
    /// 2: read and parse on a second thread while the first converts and writes; 1: one
    /// thread.
    #[arg(long, value_name = "N", default_value = "2", value_parser = clap::value_parser!(u8).range(1..=2))]
    threads: u8,
    /// Input file; standard input if absent or "-".
    #[arg(value_name = "FILE")]
    file: Option<PathBuf>,
}

fn parse_any(s: &str) -> Result<AnyRepr, String> {
    s.parse()
}

/// A rotation representation, for the commands that read rotations only.
fn parse_rotation(s: &str) -> Result<Repr, String> {
    match s.parse::<AnyRepr>()? {
        AnyRepr::Rot(r) => Ok(r),
        AnyRepr::Pose(p) => Err(format!(
            "{p} is a pose; this command reads rotations: {REPR_NAMES} (convert, inverse, \
             compose, apply and mean read poses)"
        )),
    }
}

/// Euler angles (`euler:SEQ` or `ypr`), for `rot unwrap`.
fn parse_euler(s: &str) -> Result<Repr, String> {
    match parse_rotation(s)? {
        r @ Repr::Euler(_) => Ok(r),
        r => Err(format!(
            "{r} is not Euler angles; unwrap reads euler:SEQ (24 conventions) or ypr"
        )),
    }
}

fn parse_frame(s: &str) -> Result<FrameSpec, String> {
    s.parse()
}

fn parse_delim(s: &str) -> Result<Delim, String> {
    Delim::parse(s)
}

/// An opened input: the reader, its name for messages, its size when it is a regular file.
type Opened = (Box<dyn BufRead + Send>, String, Option<u64>);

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
            Box::new(BufReader::with_capacity(128 * 1024, io::stdin())),
            "standard input".into(),
            None,
        )),
    }
}

/// One column set of a command: its option's text (or the default range), count and what.
struct Set<'a> {
    option: &'static str,
    spec: Option<&'a str>,
    count: usize,
    what: String,
}

fn set<'a>(option: &'static str, spec: &'a Option<String>, count: usize, what: String) -> Set<'a> {
    Set {
        option,
        spec: spec.as_deref(),
        count,
        what,
    }
}

/// The set of `option` (`spec`) that holds a rotation in `r`.
fn rotation_set<'a>(
    option: &'static str,
    spec: &'a Option<String>,
    r: impl Into<AnyRepr>,
) -> Set<'a> {
    let r = r.into();
    set(option, spec, r.arity(), format!("{r} ({})", r.fields()))
}

/// The run's settings: a table when any column option or --delimiter is given (each set
/// without its option takes the next columns in order: 1-4, 5-8, ...).
fn settings(
    common: &CommonArgs,
    sets: Vec<Set<'_>>,
    out_set: usize,
    extra: &[(&'static str, &Option<String>)],
    group_by: Option<&str>,
) -> Result<Settings, String> {
    settings_with(common, sets, out_set, extra, group_by, None)
}

/// [`settings`] with a time column (`--time`): a table, whose sets without their option
/// take the columns that nothing else reads.
fn settings_with(
    common: &CommonArgs,
    sets: Vec<Set<'_>>,
    out_set: usize,
    extra: &[(&'static str, &Option<String>)],
    group_by: Option<&str>,
    time: Option<&str>,
) -> Result<Settings, String> {
    let any = sets.iter().any(|s| s.spec.is_some())
        || extra.iter().any(|(_, s)| s.is_some())
        || group_by.is_some()
        || time.is_some()
        || common.delimiter.is_some();
    let table = if any {
        let mut next = 1;
        let mut out = Vec::new();
        let mut parse = |option: &str, spec: Option<&str>, count: usize| {
            let text = match spec {
                Some(s) => s.to_string(),
                None if time.is_some() => return Ok(ColumnSpec::others(option)),
                None => format!("{next}-{}", next + count - 1),
            };
            next += count;
            ColumnSpec::parse(option, &text)
        };
        for s in &sets {
            out.push(ColumnSet {
                spec: parse(s.option, s.spec, s.count)?,
                count: s.count,
                what: s.what.clone(),
            });
        }
        for (option, spec) in extra {
            if let Some(spec) = spec {
                out.push(ColumnSet {
                    spec: parse(option, Some(spec), 1)?,
                    count: 1,
                    what: "a weight".into(),
                });
            }
        }
        let group_by = group_by
            .map(|g| ColumnSpec::parse("--group-by", g))
            .transpose()?;
        let time = time.map(|t| ColumnSpec::parse("--time", t)).transpose()?;
        let specs = out
            .iter()
            .map(|s| &s.spec)
            .chain(group_by.as_ref())
            .chain(time.as_ref());
        for spec in specs {
            if spec.uses_names() && !common.header {
                return Err(format!(
                    "{}: column names need --header (or give 1-based column numbers)",
                    spec.what
                ));
            }
        }
        Some(TableSettings {
            sets: out,
            out_set,
            delimiter: common.delimiter,
            group_by,
            time,
        })
    } else {
        None
    };
    if common.names.is_some() && !common.header && common.format != Some(Format::Jsonl) {
        return Err("--names names the header's new columns: it needs --header".into());
    }
    Ok(Settings {
        header: common.header,
        skip_invalid: common.skip_invalid,
        progress_total: None,
        input_name: String::new(),
        table,
        names: common
            .names
            .as_ref()
            .map(|n| n.split(',').map(|s| s.trim().to_string()).collect()),
        format: common.format,
        style: NumberStyle {
            precision: common.precision.map(usize::from),
        },
        threads: common.threads > 1,
    })
}

/// A fixed rotation or pose (`--by`).
enum By<R, T> {
    Rot(R),
    Pose(T),
}

/// `--by` in the precision `P`.
type FixedBy<P> = By<<P as Precision>::Rot, <P as Precision>::Pose>;

/// Parses `--by REPR:NUMBERS` into a rotation or a pose, and its representation.
fn parse_by<P: Precision>(text: &str, options: Options) -> Result<(FixedBy<P>, AnyRepr), String> {
    let form = || format!("--by \"{text}\": expected REPR:NUMBERS, such as euler:ZYX:30,0,0");
    if text.parse::<AnyRepr>().is_ok() {
        return Err(form());
    }
    let (repr, nums) = text.rsplit_once(':').ok_or_else(form)?;
    let repr: AnyRepr = repr.parse().map_err(|e| format!("--by \"{text}\": {e}"))?;
    let mut v = vec![P::Real::default(); repr.arity()];
    let mut starts = vec![0; repr.arity()];
    match input::parse_numbers(nums.as_bytes(), &mut v, &mut starts) {
        Ok(true) => {}
        _ => {
            return Err(format!(
                "--by \"{text}\": expected {} finite numbers after \"{repr}:\" ({})",
                repr.arity(),
                repr.fields()
            ))
        }
    }
    let by = match repr {
        AnyRepr::Rot(r) => repr::decode::<P>(r, &v, options)
            .map(By::Rot)
            .map_err(|e| format!("--by \"{text}\": {}", repr::describe_error(r, e))),
        AnyRepr::Pose(_) => repr::decode_pose::<P>(repr, &v, options)
            .map(By::Pose)
            .map_err(|(_, msg)| format!("--by \"{text}\": {msg}")),
    }?;
    Ok((by, repr))
}

/// `--by` as a pose (a rotation is the pose with no translation).
fn by_pose<P: Precision>(by: By<P::Rot, P::Pose>) -> P::Pose {
    match by {
        By::Rot(r) => P::pose_from_rotation(r),
        By::Pose(p) => p,
    }
}

/// The output representation of a command whose result is a pose (`why` says which input
/// is one): `to`, which must be a pose representation.
fn pose_output(to: AnyRepr, why: &str) -> Result<PoseRepr, String> {
    match to {
        AnyRepr::Pose(p) => Ok(p),
        AnyRepr::Rot(r) => Err(format!(
            "--to {r}: {why}, and {r} is a rotation: the translation would be lost. Write a \
             pose ({POSE_NAMES}), or read only the rotation's columns as a rotation (such as \
             --columns 4-7 --from quat-xyzw for pose-xyzw)"
        )),
    }
}

/// Opens the input and runs `job`.
fn go<P: Precision, J: Job<P>>(
    job: &mut J,
    common: &CommonArgs,
    settings: Result<Settings, String>,
) -> u8 {
    let mut settings = match settings {
        Ok(s) => s,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    if let Some(names) = &settings.names {
        let want = job.output_names().len();
        if names.len() != want {
            return fail(
                EXIT_BAD_INPUT,
                &format!(
                    "--names gives {} names; the output has {want} columns ({})",
                    names.len(),
                    job.output_names().join(",")
                ),
            );
        }
    }
    let (input, name, size) = match open(&common.file) {
        Ok(x) => x,
        Err(msg) => return fail(EXIT_IO, &msg),
    };
    settings.input_name = name;
    settings.progress_total = size.filter(|_| io::stderr().is_terminal());
    run::run::<P, _, _, _, _>(
        job,
        input,
        io::stdout().lock(),
        io::stderr().lock(),
        &settings,
    )
}

/// What `rot convert`, `rot inverse` and `rot compose --by` do, to rotations or poses.
enum Op<R, T> {
    Nothing,
    Inverse,
    With { by: By<R, T>, after: bool },
}

/// Runs a [`Unary`] job on the rotations of `columns` (all of a plain line), or a
/// [`PoseUnary`] job when a pose is read or written (also a rotation fixed by a pose, whose
/// result is a pose), re-expressed by the frames of `frames` if given.
#[allow(clippy::too_many_arguments)]
fn unary<P: Precision>(
    from: AnyRepr,
    to: AnyRepr,
    options: Options,
    op: Op<P::Rot, P::Pose>,
    columns: &Option<String>,
    frames: &FrameArgs,
    common: &CommonArgs,
) -> u8 {
    let frames = match frames.attitude() {
        Ok(f) => f,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let sets = vec![rotation_set("--columns", columns, from)];
    let rotation_op = match op {
        Op::Nothing => Some(UnaryOp::Nothing),
        Op::Inverse => Some(UnaryOp::Inverse),
        Op::With {
            by: By::Rot(by),
            after,
        } => Some(UnaryOp::ComposeWith { by, after }),
        Op::With {
            by: By::Pose(_), ..
        } => None,
    };
    if let (AnyRepr::Rot(from), AnyRepr::Rot(to), Some(op)) = (from, to, rotation_op) {
        let mut job = Unary::<P::Rot> {
            from,
            to,
            options,
            op,
            frames,
        };
        return go::<P, _>(&mut job, common, settings(common, sets, 0, &[], None));
    }
    let why = match from {
        AnyRepr::Pose(p) => format!("the input is a pose ({p})"),
        AnyRepr::Rot(_) => "--by is a pose, and so is the result".into(),
    };
    let to = match pose_output(to, &why) {
        Ok(t) => t,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let op = match op {
        Op::Nothing => PoseOp::Nothing,
        Op::Inverse => PoseOp::Inverse,
        Op::With { by, after } => PoseOp::ComposeWith {
            by: by_pose::<P>(by),
            after,
        },
    };
    let mut job = PoseUnary::<P::Pose> {
        from,
        to,
        options,
        op,
        frames,
    };
    go::<P, _>(&mut job, common, settings(common, sets, 0, &[], None))
}

fn convert<P: Precision>(a: &ConvertArgs) -> u8 {
    unary::<P>(
        a.from,
        a.to,
        a.rot.options(),
        Op::Nothing,
        &a.columns,
        &a.frames,
        &a.common,
    )
}

fn inverse<P: Precision>(a: &InverseArgs) -> u8 {
    unary::<P>(
        a.from,
        a.to.unwrap_or(a.from),
        a.rot.options(),
        Op::Inverse,
        &a.columns,
        &a.frames,
        &a.common,
    )
}

fn compose<P: Precision>(a: &ComposeArgs) -> u8 {
    let frames = match a.frames.attitude() {
        Ok(f) => f,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let options = a.rot.options();
    if let Some(text) = &a.by {
        let (by, by_repr) = match parse_by::<P>(text, options) {
            Ok(r) => r,
            Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
        };
        // The output defaults to the pose representation read, if any.
        let to = a.to.unwrap_or(match (a.from, by_repr) {
            (AnyRepr::Rot(_), AnyRepr::Pose(_)) => by_repr,
            _ => a.from,
        });
        let after = a.order == Order::After;
        let op = Op::With { by, after };
        return unary::<P>(a.from, to, options, op, &a.columns, &a.frames, &a.common);
    }
    let b = a.from2.unwrap_or(a.from);
    let to = a.to.unwrap_or(match (a.from, b) {
        (AnyRepr::Rot(_), AnyRepr::Pose(_)) => b,
        _ => a.from,
    });
    let first = rotation_set("--columns", &a.columns, a.from);
    let second = rotation_set("--columns2", &a.columns2, b);
    let s = settings(&a.common, vec![first, second], 0, &[], None);
    if let (AnyRepr::Rot(ra), AnyRepr::Rot(rb), AnyRepr::Rot(to)) = (a.from, b, to) {
        let mut job = Binary::<P::Real>::new(ra, rb, options, BinaryOp::Compose(to));
        job.frames = frames;
        return go::<P, _>(&mut job, &a.common, s);
    }
    let why = match (a.from, b) {
        (AnyRepr::Pose(p), _) => format!("the first input is a pose ({p})"),
        (_, AnyRepr::Pose(p)) => format!("the second input is a pose ({p})"),
        _ => "the result is a pose".into(),
    };
    let to = match pose_output(to, &why) {
        Ok(t) => t,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let mut job = PoseCompose {
        a: a.from,
        b,
        to,
        options,
        frames,
    };
    go::<P, _>(&mut job, &a.common, s)
}

fn apply<P: Precision>(a: &ApplyArgs) -> u8 {
    let frames = match a.frames.attitude() {
        Ok(f) => f,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let options = a.rot.options();
    let what = if a.directions {
        "a direction (x, y, z)"
    } else {
        "a vector (x, y, z)"
    };
    let vectors = set("--vectors", &a.vectors, 3, what.into());
    if let Some(by) = &a.by {
        let by = match parse_by::<P>(by, options) {
            Ok((r, _)) => r,
            Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
        };
        let s = settings(&a.common, vec![vectors], 0, &[], None);
        return match by {
            By::Rot(by) => {
                let mut job = Apply::<P::Rot, P::Real>::new(Repr::QuatXyzw, options, Some(by));
                job.frames = frames;
                go::<P, _>(&mut job, &a.common, s)
            }
            By::Pose(by) => {
                let mut job = PoseApply::<P::Pose> {
                    from: AnyRepr::Pose(PoseRepr::PoseXyzw),
                    options,
                    by: Some(by),
                    directions: a.directions,
                    frames,
                };
                go::<P, _>(&mut job, &a.common, s)
            }
        };
    }
    let Some(from) = a.from else {
        return fail(
            EXIT_BAD_INPUT,
            "rot apply needs --from REPR (the rotation or pose on each line) or --by \
             REPR:NUMBERS",
        );
    };
    let rotation = rotation_set("--columns", &a.columns, from);
    let s = settings(&a.common, vec![vectors, rotation], 0, &[], None);
    match from {
        AnyRepr::Rot(from) => {
            let mut job = Apply::<P::Rot, P::Real>::new(from, options, None);
            job.frames = frames;
            go::<P, _>(&mut job, &a.common, s)
        }
        AnyRepr::Pose(_) => {
            let mut job = PoseApply::<P::Pose> {
                from,
                options,
                by: None,
                directions: a.directions,
                frames,
            };
            go::<P, _>(&mut job, &a.common, s)
        }
    }
}

fn angle<P: Precision>(a: &AngleArgs) -> u8 {
    let frames = match a.frames.attitude() {
        Ok(f) => f,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let b = a.from2.unwrap_or(a.from);
    // The angle between two rotations is the same in every frame: the frames are only checked.
    let _ = frames;
    let mut job = Binary::<P::Real>::new(a.from, b, a.rot.options(), BinaryOp::Angle);
    let sets = vec![
        rotation_set("--columns", &a.columns, a.from),
        rotation_set("--columns2", &a.columns2, b),
    ];
    go::<P, _>(&mut job, &a.common, settings(&a.common, sets, 0, &[], None))
}

fn mean<P: Precision>(a: &MeanArgs) -> u8 {
    let frames = match a.frames.attitude() {
        Ok(f) => f,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let to = a.to.unwrap_or(a.from);
    let (options, weighted) = (a.rot.options(), a.weights.is_some());
    let sets = vec![rotation_set("--columns", &a.columns, a.from)];
    let s = settings(
        &a.common,
        sets,
        0,
        &[("--weights", &a.weights)],
        a.group_by.as_deref(),
    );
    if let (AnyRepr::Rot(from), AnyRepr::Rot(to)) = (a.from, to) {
        let mut job = Mean::<P::Real>::new(from, to, options, weighted);
        job.frames = frames;
        return go::<P, _>(&mut job, &a.common, s);
    }
    let why = format!("the input is a pose ({})", a.from);
    let to = match pose_output(to, &why) {
        Ok(t) => t,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let mut job = PoseMean::<P::Real>::new(a.from, to, options, weighted);
    job.frames = frames;
    go::<P, _>(&mut job, &a.common, s)
}

fn slerp<P: Precision>(a: &SlerpArgs) -> u8 {
    let frames = match a.frames.attitude() {
        Ok(f) => f,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let ts = match jobs::parse_ts::<P::Real>(&a.t) {
        Ok(ts) => ts,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let mut job = Slerp {
        ts,
        order: a.quat_order,
        frames,
    };
    let what = match a.quat_order {
        QuatOrder::Xyzw => "two quaternions (x, y, z, w)",
        QuatOrder::Wxyz => "two quaternions (w, x, y, z)",
    };
    let sets = vec![set("--columns", &a.columns, 8, what.into())];
    go::<P, _>(&mut job, &a.common, settings(&a.common, sets, 0, &[], None))
}

fn integrate<P: Precision>(a: &IntegrateArgs) -> u8 {
    let options = a.rot.options();
    let input = match (a.input, a.method) {
        (InputKind::Rate, None | Some(MethodArg::SecondOrder)) => {
            GyroInput::Rate(RateMethod::SecondOrder)
        }
        (InputKind::Rate, Some(MethodArg::ZeroOrderHold)) => {
            GyroInput::Rate(RateMethod::ZeroOrderHold)
        }
        (InputKind::DeltaAngle, None | Some(MethodArg::Coning)) => {
            GyroInput::DeltaAngle(DeltaAngleMethod::Coning)
        }
        (InputKind::DeltaAngle, Some(MethodArg::Uncorrected)) => {
            GyroInput::DeltaAngle(DeltaAngleMethod::Uncorrected)
        }
        (InputKind::Rate, Some(_)) => {
            return fail(
                EXIT_BAD_INPUT,
                "--method: rate samples take zero-order-hold or second-order (uncorrected \
                 and coning are for --input delta-angle)",
            )
        }
        (InputKind::DeltaAngle, Some(_)) => {
            return fail(
                EXIT_BAD_INPUT,
                "--method: delta angles take uncorrected or coning (zero-order-hold and \
                 second-order are for --input rate)",
            )
        }
    };
    let timing = match input {
        GyroInput::DeltaAngle(_) => {
            if a.timing.rate.is_some() || a.timing.time.is_some() {
                return fail(
                    EXIT_BAD_INPUT,
                    "--input delta-angle: each increment is the rotation over its own \
                     interval, so no --rate or --time is used (a time column passes through \
                     as any other column)",
                );
            }
            Timing::Period(1.0)
        }
        GyroInput::Rate(_) => match a.timing.timing(a.common.skip_invalid) {
            Ok(t) => t,
            Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
        },
    };
    let frame = a.frame.rate_frame();
    if frame == RateFrame::World && input != GyroInput::Rate(RateMethod::ZeroOrderHold) {
        return fail(
            EXIT_BAD_INPUT,
            "--frame world: world rates are integrated by the exact step only (--input rate \
             --method zero-order-hold); gyroscope rates and increments are body rates",
        );
    }
    let initial = match &a.initial {
        None => P::from_unit_xyzw([0.0, 0.0, 0.0, 1.0].map(<P::Real as Real>::from_f64)),
        Some(text) => match parse_by::<P>(text, options) {
            Ok((By::Rot(r), _)) => r,
            Ok((By::Pose(_), repr)) => {
                return fail(
                    EXIT_BAD_INPUT,
                    &format!("--initial \"{text}\": {repr} is a pose; the attitude is a rotation"),
                )
            }
            Err(msg) => return fail(EXIT_BAD_INPUT, &msg.replacen("--by", "--initial", 1)),
        },
    };
    let mut job = Integrate::<P>::new(a.to, options, input, frame, timing, initial);
    let what = match input {
        GyroInput::Rate(_) => "a rate (x, y, z)",
        GyroInput::DeltaAngle(_) => "a delta angle (x, y, z)",
    };
    let sets = vec![set("--columns", &a.columns, 3, what.into())];
    let s = settings_with(&a.common, sets, 0, &[], None, a.timing.time.as_deref());
    go::<P, _>(&mut job, &a.common, s)
}

fn velocity<P: Precision>(a: &VelocityArgs) -> u8 {
    let timing = match a.timing.timing(a.common.skip_invalid) {
        Ok(t) => t,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let Some(frame) = a.frame else {
        return fail(EXIT_BAD_INPUT, "--frame body|world is required");
    };
    let mut job = Velocity::<P>::new(
        a.from,
        a.rot.options(),
        frame.rate_frame(),
        timing,
        a.common.skip_invalid,
    );
    let sets = vec![rotation_set("--columns", &a.columns, a.from)];
    let s = settings_with(&a.common, sets, 0, &[], None, a.timing.time.as_deref());
    go::<P, _>(&mut job, &a.common, s)
}

fn unwrap<P: Precision>(a: &UnwrapArgs) -> u8 {
    let Repr::Euler(c) = a.from else {
        return fail(EXIT_BAD_INPUT, "--from: unwrap reads Euler angles");
    };
    let options = Options {
        degrees: a.degrees,
        orthonormalize: false,
    };
    let mut job = Unwrap::<P::Real>::new(c, options, a.wrap);
    let sets = vec![rotation_set("--columns", &a.columns, a.from)];
    go::<P, _>(&mut job, &a.common, settings(&a.common, sets, 0, &[], None))
}

fn align<P: Precision>(a: &AlignArgs) -> u8 {
    let pairs = a.pairs.map(usize::from);
    let k = pairs.unwrap_or(1);
    if a.sensitivity && pairs == Some(1) {
        return fail(
            EXIT_BAD_INPUT,
            "--sensitivity: one pair a line has no sensitivity matrix (scipy defines it for \
             two pairs or more)",
        );
    }
    let output = AlignOutput {
        to: a.to,
        options: Options {
            degrees: a.degrees,
            orthonormalize: false,
        },
        rssd: a.rssd,
        sensitivity: a.sensitivity,
    };
    let plural = |n: usize, what: &str| {
        if n == 1 {
            format!("a {what} (x, y, z)")
        } else {
            format!("{n} {what}s (x, y, z each)")
        }
    };
    let mut sets = vec![
        set("--a", &a.a, 3 * k, plural(k, "target")),
        set("--b", &a.b, 3 * k, plural(k, "source")),
    ];
    if a.weights.is_some() {
        let what = if k == 1 {
            "a weight".to_string()
        } else {
            format!("{k} weights")
        };
        sets.push(set("--weights", &a.weights, k, what));
    }
    let mut job = Align::<P>::new(output, pairs, a.weights.is_some(), a.primary);
    let s = settings(&a.common, sets, 0, &[], a.group_by.as_deref());
    go::<P, _>(&mut job, &a.common, s)
}

fn ahrs<P: Precision>(a: &AhrsArgs) -> u8 {
    let options = Options {
        degrees: a.degrees,
        orthonormalize: false,
    };
    let timing = match a.timing.timing(a.common.skip_invalid) {
        Ok(t) => t,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let real = <P::Real as Real>::from_f64;
    let mag = a.mag.is_some();
    let spec = match a.filter {
        FilterArg::Madgwick => {
            if a.kp.is_some() || a.ki.is_some() || a.initial_bias.is_some() || a.bias {
                return fail(
                    EXIT_BAD_INPUT,
                    "--kp, --ki, --initial-bias and --bias are Mahony's (--filter mahony); \
                     Madgwick's one gain is --gain",
                );
            }
            let gain = a.gain.unwrap_or(if mag { 0.041 } else { 0.033 });
            FilterSpec::Madgwick { gain: real(gain) }
        }
        FilterArg::Mahony => {
            if a.gain.is_some() {
                return fail(
                    EXIT_BAD_INPUT,
                    "--gain is Madgwick's (--filter madgwick); Mahony's gains are --kp and --ki",
                );
            }
            let bias = match &a.initial_bias {
                None => [real(0.0); 3],
                Some(text) => {
                    let mut v = [<P::Real>::default(); 3];
                    let mut starts = [0; 3];
                    match input::parse_numbers(text.as_bytes(), &mut v, &mut starts) {
                        Ok(true) if a.degrees => v.map(|x| x.to_radians()),
                        Ok(true) => v,
                        _ => {
                            return fail(
                                EXIT_BAD_INPUT,
                                &format!(
                                    "--initial-bias \"{text}\": expected 3 finite numbers x,y,z"
                                ),
                            )
                        }
                    }
                }
            };
            FilterSpec::Mahony {
                k_p: real(a.kp.unwrap_or(1.0)),
                k_i: real(a.ki.unwrap_or(0.3)),
                bias,
            }
        }
    };
    let step = match a.step {
        StepArg::FirstOrder => FilterStep::FirstOrder,
        StepArg::Exact => FilterStep::Exact,
    };
    let initial = match a.initial.as_deref() {
        None => Initial::Fixed(P::from_unit_xyzw([0.0, 0.0, 0.0, 1.0].map(real))),
        Some("triad") if !mag => {
            return fail(
                EXIT_BAD_INPUT,
                "--initial triad needs a magnetometer reading on each line (--mag)",
            )
        }
        Some("triad") => Initial::Triad,
        Some(text) => match parse_by::<P>(text, options) {
            Ok((By::Rot(r), _)) => Initial::Fixed(r),
            Ok((By::Pose(_), repr)) => {
                return fail(
                    EXIT_BAD_INPUT,
                    &format!("--initial \"{text}\": {repr} is a pose; the attitude is a rotation"),
                )
            }
            Err(msg) => return fail(EXIT_BAD_INPUT, &msg.replacen("--by", "--initial", 1)),
        },
    };
    let mut job = match Ahrs::<P>::new(a.to, options, timing, spec, step, initial, mag, a.bias) {
        Ok(j) => j,
        Err(msg) => return fail(EXIT_BAD_INPUT, &msg),
    };
    let mut sets = vec![
        set("--gyro", &a.gyro, 3, "a gyroscope reading (x, y, z)".into()),
        set(
            "--accel",
            &a.accel,
            3,
            "an accelerometer reading (x, y, z)".into(),
        ),
    ];
    if mag {
        sets.push(set(
            "--mag",
            &a.mag,
            3,
            "a magnetometer reading (x, y, z)".into(),
        ));
    }
    let s = settings_with(&a.common, sets, 0, &[], None, a.timing.time.as_deref());
    go::<P, _>(&mut job, &a.common, s)
}

fn fail(status: u8, msg: &str) -> u8 {
    eprintln!("error: {msg}");
    status
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    macro_rules! both {
        ($f:ident, $a:expr) => {
            if $a.common.f32 {
                $f::<F32>($a)
            } else {
                $f::<F64>($a)
            }
        };
    }
    let status = match &cli.command {
        Command::Convert(a) => both!(convert, a),
        Command::Inverse(a) => both!(inverse, a),
        Command::Compose(a) => both!(compose, a),
        Command::Apply(a) => both!(apply, a),
        Command::Angle(a) => both!(angle, a),
        Command::Mean(a) => both!(mean, a),
        Command::Slerp(a) => both!(slerp, a),
        Command::Integrate(a) => both!(integrate, a),
        Command::Velocity(a) => both!(velocity, a),
        Command::Unwrap(a) => both!(unwrap, a),
        Command::Align(a) => both!(align, a),
        Command::Ahrs(a) => both!(ahrs, a),
        Command::Frames => {
            print!("{}", frames::table());
            0
        }
    };
    ExitCode::from(status)
}
