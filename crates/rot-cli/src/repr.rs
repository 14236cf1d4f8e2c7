//! The representations a line can hold, their text names, and the conversions to and from a
//! rotation (generic over the precision).

use std::fmt;
use std::str::FromStr;

use rot_core::{Convention, Error};

use crate::precision::{Precision, Real};

/// The text names of the rotation representations, for help and error messages.
pub const REPR_NAMES: &str =
    "quat-xyzw, quat-wxyz, matrix, matrix-colmajor, rotvec, axis-angle, euler:SEQ, ypr";

/// The text names of the pose representations, for help and error messages.
pub const POSE_NAMES: &str = "pose-xyzw, pose-wxyz, matrix4, exp6";

/// One way of writing a rotation as numbers on a line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Repr {
    /// Quaternion `x, y, z, w` (scalar last; scipy's and glam's order).
    QuatXyzw,
    /// Quaternion `w, x, y, z` (scalar first).
    QuatWxyz,
    /// 3x3 rotation matrix, 9 numbers row by row.
    Matrix,
    /// 3x3 rotation matrix, 9 numbers column by column.
    MatrixColMajor,
    /// Rotation vector `x, y, z`: axis times angle.
    Rotvec,
    /// Unit axis and angle: `x, y, z, angle`.
    AxisAngle,
    /// Euler angles in the convention, listed in the order the axes are named.
    Euler(Convention),
}

impl Repr {
    /// How many numbers a line of this representation holds.
    pub const fn arity(self) -> usize {
        match self {
            Repr::QuatXyzw | Repr::QuatWxyz | Repr::AxisAngle => 4,
            Repr::Matrix | Repr::MatrixColMajor => 9,
            Repr::Rotvec | Repr::Euler(_) => 3,
        }
    }

    /// What the numbers are, for messages.
    pub const fn fields(self) -> &'static str {
        match self {
            Repr::QuatXyzw => "x, y, z, w",
            Repr::QuatWxyz => "w, x, y, z",
            Repr::Matrix => "3x3 row-major",
            Repr::MatrixColMajor => "3x3 column-major",
            Repr::Rotvec => "x, y, z",
            Repr::AxisAngle => "axis x, y, z, angle",
            Repr::Euler(_) => "three angles",
        }
    }
}

impl Repr {
    /// The names of the numbers, for a header: `qx,qy,qz,qw`, `m11…m33` (row `i`, column `j`),
    /// `rx,ry,rz`, `ax,ay,az,angle`, `yaw,pitch,roll` for intrinsic ZYX, else the axes with
    /// their place (`Z1,X2,Z3` intrinsic, `z1,x2,z3` extrinsic).
    pub fn names(self) -> Vec<String> {
        let v = |n: &[&str]| n.iter().map(|s| s.to_string()).collect();
        match self {
            Repr::QuatXyzw => v(&["qx", "qy", "qz", "qw"]),
            Repr::QuatWxyz => v(&["qw", "qx", "qy", "qz"]),
            Repr::Matrix => (0..9)
                .map(|k| format!("m{}{}", k / 3 + 1, k % 3 + 1))
                .collect(),
            Repr::MatrixColMajor => (0..9)
                .map(|k| format!("m{}{}", k % 3 + 1, k / 3 + 1))
                .collect(),
            Repr::Rotvec => v(&["rx", "ry", "rz"]),
            Repr::AxisAngle => v(&["ax", "ay", "az", "angle"]),
            Repr::Euler(c) if c == Convention::YAW_PITCH_ROLL => v(&["yaw", "pitch", "roll"]),
            Repr::Euler(c) => c
                .to_string()
                .chars()
                .enumerate()
                .map(|(k, a)| format!("{a}{}", k + 1))
                .collect(),
        }
    }
}

impl fmt::Display for Repr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Repr::QuatXyzw => f.write_str("quat-xyzw"),
            Repr::QuatWxyz => f.write_str("quat-wxyz"),
            Repr::Matrix => f.write_str("matrix"),
            Repr::MatrixColMajor => f.write_str("matrix-colmajor"),
            Repr::Rotvec => f.write_str("rotvec"),
            Repr::AxisAngle => f.write_str("axis-angle"),
            Repr::Euler(c) => write!(f, "euler:{c}"),
        }
    }
}

impl FromStr for Repr {
    type Err = String;
    fn from_str(s: &str) -> Result<Repr, String> {
        Ok(match s {
            "quat-xyzw" => Repr::QuatXyzw,
            "quat-wxyz" => Repr::QuatWxyz,
            "matrix" => Repr::Matrix,
            "matrix-colmajor" => Repr::MatrixColMajor,
            "rotvec" => Repr::Rotvec,
            "axis-angle" => Repr::AxisAngle,
            "ypr" => Repr::Euler(Convention::YAW_PITCH_ROLL),
            "quat" | "quaternion" => {
                return Err(
                    "say which order the quaternion is in: quat-xyzw (scalar last) or quat-wxyz \
                     (scalar first)"
                        .into(),
                )
            }
            _ => match s.strip_prefix("euler:") {
                Some(seq) => Repr::Euler(Convention::parse(seq).map_err(|e| {
                    format!(
                        "{e} in \"{s}\" (uppercase \"ZYX\" is intrinsic, lowercase \"zyx\" \
                         extrinsic)"
                    )
                })?),
                None => {
                    return Err(format!(
                        "unknown representation \"{s}\"; expected one of {REPR_NAMES} \
                         (rotations) or {POSE_NAMES} (poses)"
                    ))
                }
            },
        })
    }
}

/// One way of writing a pose (a rigid transform: a rotation, then a translation) as numbers
/// on a line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PoseRepr {
    /// Position `x, y, z`, then the quaternion `qx, qy, qz, qw` (scalar last; ROS's
    /// `geometry_msgs/Pose`).
    PoseXyzw,
    /// Position `x, y, z`, then the quaternion `qw, qx, qy, qz` (scalar first).
    PoseWxyz,
    /// The 4x4 homogeneous matrix `[[R, t], [0, 0, 0, 1]]`, 16 numbers row by row.
    Matrix4,
    /// Exponential coordinates (scipy's `as_exp_coords`): the rotation vector, then the
    /// translation part of the twist.
    Exp6,
}

impl PoseRepr {
    /// How many numbers a line of this representation holds.
    pub const fn arity(self) -> usize {
        match self {
            PoseRepr::PoseXyzw | PoseRepr::PoseWxyz => 7,
            PoseRepr::Matrix4 => 16,
            PoseRepr::Exp6 => 6,
        }
    }

    /// What the numbers are, for messages.
    pub const fn fields(self) -> &'static str {
        match self {
            PoseRepr::PoseXyzw => "x, y, z, qx, qy, qz, qw",
            PoseRepr::PoseWxyz => "x, y, z, qw, qx, qy, qz",
            PoseRepr::Matrix4 => "4x4 row-major",
            PoseRepr::Exp6 => "rotation vector x, y, z, translation part x, y, z",
        }
    }

    /// The names of the numbers, for a header: `x,y,z,qx,qy,qz,qw`, `x,y,z,qw,qx,qy,qz`,
    /// `m11…m44` (row `i`, column `j`), `rx,ry,rz,vx,vy,vz` (the rotation vector, then the
    /// translation part of the twist).
    pub fn names(self) -> Vec<String> {
        let v = |n: &[&str]| n.iter().map(|s| s.to_string()).collect();
        match self {
            PoseRepr::PoseXyzw => v(&["x", "y", "z", "qx", "qy", "qz", "qw"]),
            PoseRepr::PoseWxyz => v(&["x", "y", "z", "qw", "qx", "qy", "qz"]),
            PoseRepr::Matrix4 => (0..16)
                .map(|k| format!("m{}{}", k / 4 + 1, k % 4 + 1))
                .collect(),
            PoseRepr::Exp6 => v(&["rx", "ry", "rz", "vx", "vy", "vz"]),
        }
    }
}

impl fmt::Display for PoseRepr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            PoseRepr::PoseXyzw => "pose-xyzw",
            PoseRepr::PoseWxyz => "pose-wxyz",
            PoseRepr::Matrix4 => "matrix4",
            PoseRepr::Exp6 => "exp6",
        })
    }
}

/// A rotation or a pose representation: what `--from`, `--to` and `--by` name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AnyRepr {
    /// A rotation.
    Rot(Repr),
    /// A pose.
    Pose(PoseRepr),
}

impl AnyRepr {
    /// How many numbers a line of this representation holds.
    pub const fn arity(self) -> usize {
        match self {
            AnyRepr::Rot(r) => r.arity(),
            AnyRepr::Pose(p) => p.arity(),
        }
    }

    /// What the numbers are, for messages.
    pub const fn fields(self) -> &'static str {
        match self {
            AnyRepr::Rot(r) => r.fields(),
            AnyRepr::Pose(p) => p.fields(),
        }
    }

    /// The names of the numbers, for a header.
    pub fn names(self) -> Vec<String> {
        match self {
            AnyRepr::Rot(r) => r.names(),
            AnyRepr::Pose(p) => p.names(),
        }
    }

    /// The pose representation, if it is one.
    pub const fn pose(self) -> Option<PoseRepr> {
        match self {
            AnyRepr::Pose(p) => Some(p),
            AnyRepr::Rot(_) => None,
        }
    }
}

impl fmt::Display for AnyRepr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnyRepr::Rot(r) => r.fmt(f),
            AnyRepr::Pose(p) => p.fmt(f),
        }
    }
}

impl From<Repr> for AnyRepr {
    fn from(r: Repr) -> AnyRepr {
        AnyRepr::Rot(r)
    }
}

impl From<PoseRepr> for AnyRepr {
    fn from(p: PoseRepr) -> AnyRepr {
        AnyRepr::Pose(p)
    }
}

impl FromStr for AnyRepr {
    type Err = String;
    fn from_str(s: &str) -> Result<AnyRepr, String> {
        Ok(AnyRepr::Pose(match s {
            "pose-xyzw" => PoseRepr::PoseXyzw,
            "pose-wxyz" => PoseRepr::PoseWxyz,
            "matrix4" => PoseRepr::Matrix4,
            "exp6" => PoseRepr::Exp6,
            "pose" => {
                return Err(
                    "say which order the pose's quaternion is in: pose-xyzw (x, y, z, qx, qy, \
                     qz, qw: ROS's) or pose-wxyz (x, y, z, qw, qx, qy, qz)"
                        .into(),
                )
            }
            _ => return s.parse().map(AnyRepr::Rot),
        }))
    }
}

/// Options that change how numbers are read and written.
#[derive(Clone, Copy, Debug, Default)]
pub struct Options {
    /// Angles in degrees (Euler angles, axis-angle angle, rotation-vector magnitude).
    pub degrees: bool,
    /// Matrices: take the nearest rotation instead of refusing a non-orthonormal one.
    pub orthonormalize: bool,
}

/// The largest `max |MᵀM − I|` a matrix may have without `--orthonormalize`.
pub const MATRIX_TOLERANCE: f64 = 1e-6;

/// Why a line's numbers are not a rotation: the message (the whole row is at fault).
pub fn describe_error(repr: Repr, e: Error) -> String {
    match e {
        Error::ZeroNorm => match repr {
            Repr::QuatXyzw | Repr::QuatWxyz => "quaternion is zero, it has no rotation".into(),
            Repr::AxisAngle => "axis is zero, it has no direction".into(),
            _ => e.to_string(),
        },
        Error::NonFinite => "numbers are too large: the conversion overflows".into(),
        Error::NotOrthonormal { deviation } => format!(
            "matrix is not orthonormal: max |M^T M - I| = {deviation:.3e} exceeds the tolerance \
             {MATRIX_TOLERANCE:e} (--orthonormalize takes the nearest rotation)"
        ),
        Error::Reflection => "matrix is a reflection (determinant < 0), not a rotation".into(),
        Error::Singular => "matrix is singular, it has no nearest rotation".into(),
        _ => e.to_string(),
    }
}

/// The rotation the numbers `v` (exactly `repr.arity()` of them, all finite) describe, one row
/// at a time (the jobs convert blocks with `rot_core::batch`, and use this for the
/// representations validated row by row: matrices and axis-angle).
#[inline]
pub fn decode<P: Precision>(repr: Repr, v: &[P::Real], opt: Options) -> Result<P::Rot, Error> {
    let angle = |a: P::Real| if opt.degrees { a.to_radians() } else { a };
    match repr {
        Repr::QuatXyzw => P::from_xyzw([v[0], v[1], v[2], v[3]]),
        Repr::QuatWxyz => P::from_xyzw([v[1], v[2], v[3], v[0]]),
        Repr::Matrix => P::from_rows(
            [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]],
            opt.orthonormalize,
            P::Real::from_f64(MATRIX_TOLERANCE),
        ),
        Repr::MatrixColMajor => P::from_rows(
            [[v[0], v[3], v[6]], [v[1], v[4], v[7]], [v[2], v[5], v[8]]],
            opt.orthonormalize,
            P::Real::from_f64(MATRIX_TOLERANCE),
        ),
        Repr::Rotvec => P::from_rotvec([angle(v[0]), angle(v[1]), angle(v[2])]),
        Repr::AxisAngle => P::from_axis_angle([v[0], v[1], v[2]], angle(v[3])),
        Repr::Euler(c) => P::from_euler(c, [angle(v[0]), angle(v[1]), angle(v[2])]),
    }
}

/// Why a line's numbers are not a pose: the index of the first number at fault in the row and
/// the message.
pub type PoseFault = (usize, String);

/// The pose the numbers `v` (exactly `repr.arity()` of them, all finite) describe; a rotation
/// representation gives the pose with that rotation and no translation (scipy's
/// `RigidTransform.from_rotation`).
///
/// Quaternions are normalised as for `quat-xyzw` (a zero one is refused); a `matrix4` must end
/// in the row `0 0 0 1` to within [`MATRIX_TOLERANCE`] per entry, and its 3x3 block is checked
/// (or orthonormalised) as a `matrix`; `exp6`'s rotation vector is in degrees with
/// `--degrees`, its translation part as it is.
pub fn decode_pose<P: Precision>(
    repr: AnyRepr,
    v: &[P::Real],
    opt: Options,
) -> Result<P::Pose, PoseFault> {
    let repr = match repr {
        AnyRepr::Rot(r) => {
            return decode::<P>(r, v, opt)
                .map(P::pose_from_rotation)
                .map_err(|e| (0, describe_error(r, e)));
        }
        AnyRepr::Pose(p) => p,
    };
    let t = |a: usize| [v[a], v[a + 1], v[a + 2]];
    let quat =
        |q: [P::Real; 4]| P::from_xyzw(q).map_err(|e| (3, describe_error(Repr::QuatXyzw, e)));
    let pose = match repr {
        PoseRepr::PoseXyzw => P::pose(t(0), quat([v[3], v[4], v[5], v[6]])?),
        PoseRepr::PoseWxyz => P::pose(t(0), quat([v[4], v[5], v[6], v[3]])?),
        PoseRepr::Matrix4 => {
            // Checked in f64 for both precisions.
            let last = [v[12], v[13], v[14], v[15]].map(|x| x.to_f64());
            let last = [last[0], last[1], last[2], last[3] - 1.0];
            let off = |x: f64| x.abs() > MATRIX_TOLERANCE;
            if let Some(k) = last.iter().position(|&x| off(x)) {
                let dev = last.iter().map(|x| x.abs()).fold(0.0, f64::max);
                return Err((
                    12 + k,
                    format!(
                        "the last row of a matrix4 must be 0 0 0 1: it is off by {dev:.3e}, \
                         more than the tolerance {MATRIX_TOLERANCE:e} (a rigid transform's \
                         homogeneous matrix; a projective one is not a pose)"
                    ),
                ));
            }
            let rows = [[v[0], v[1], v[2]], [v[4], v[5], v[6]], [v[8], v[9], v[10]]];
            let tol = P::Real::from_f64(MATRIX_TOLERANCE);
            let r = P::from_rows(rows, opt.orthonormalize, tol)
                .map_err(|e| (0, describe_error(Repr::Matrix, e)))?;
            P::pose([v[3], v[7], v[11]], r)
        }
        PoseRepr::Exp6 => {
            let a = |x: P::Real| if opt.degrees { x.to_radians() } else { x };
            P::pose_from_exp([a(v[0]), a(v[1]), a(v[2]), v[3], v[4], v[5]])
                .map_err(|e| (0, describe_error(Repr::Rotvec, e)))?
        }
    };
    Ok(pose)
}

/// The numbers of `repr` of the pose `p` into `out` (`repr.arity()` of them): quaternions
/// canonical (`w ≥ 0`), a `matrix4`'s last row exactly `0 0 0 1`, `exp6`'s rotation vector
/// with `|φ| ≤ π` (in degrees with `--degrees`). False if a number is not finite (a
/// translation that overflowed).
pub fn encode_pose<P: Precision>(
    repr: PoseRepr,
    p: P::Pose,
    opt: Options,
    out: &mut [P::Real],
) -> bool {
    let (t, r) = P::pose_parts(p);
    match repr {
        PoseRepr::PoseXyzw | PoseRepr::PoseWxyz => {
            let [x, y, z, w] = P::to_xyzw_canonical(r);
            out[..3].copy_from_slice(&t);
            if repr == PoseRepr::PoseXyzw {
                out[3..7].copy_from_slice(&[x, y, z, w]);
            } else {
                out[3..7].copy_from_slice(&[w, x, y, z]);
            }
        }
        PoseRepr::Matrix4 => {
            for (d, row) in out.chunks_exact_mut(4).zip(P::pose_rows4(p)) {
                d.copy_from_slice(&row);
            }
        }
        PoseRepr::Exp6 => {
            let e = P::pose_to_exp(p);
            out[..6].copy_from_slice(&e);
            if opt.degrees {
                for a in &mut out[..3] {
                    *a = a.to_degrees();
                }
            }
        }
    }
    out[..repr.arity()].iter().all(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_round_trips_through_display() {
        for name in [
            "quat-xyzw",
            "quat-wxyz",
            "matrix",
            "matrix-colmajor",
            "rotvec",
            "axis-angle",
            "euler:ZYX",
            "euler:zxz",
        ] {
            assert_eq!(name.parse::<Repr>().unwrap().to_string(), name);
        }
        assert_eq!(
            "ypr".parse::<Repr>().unwrap(),
            Repr::Euler(Convention::YAW_PITCH_ROLL)
        );
        for c in Convention::ALL {
            let r: Repr = format!("euler:{c}").parse().unwrap();
            assert_eq!(r, Repr::Euler(c));
        }
    }

    #[test]
    fn header_names_follow_the_representation() {
        let n = |s: &str| s.parse::<Repr>().unwrap().names().join(",");
        assert_eq!(n("quat-wxyz"), "qw,qx,qy,qz");
        assert_eq!(n("matrix"), "m11,m12,m13,m21,m22,m23,m31,m32,m33");
        assert_eq!(n("matrix-colmajor"), "m11,m21,m31,m12,m22,m32,m13,m23,m33");
        assert_eq!(n("ypr"), "yaw,pitch,roll");
        assert_eq!(n("euler:ZXZ"), "Z1,X2,Z3");
        assert_eq!(n("euler:zyx"), "z1,y2,x3");
    }

    #[test]
    fn unknown_names_and_sequences_are_refused() {
        assert!("quat".parse::<Repr>().unwrap_err().contains("quat-xyzw"));
        assert!("euler:ZZY".parse::<Repr>().unwrap_err().contains("differ"));
        assert!("euler:ZyX"
            .parse::<Repr>()
            .unwrap_err()
            .contains("mixed case"));
        assert!("foo"
            .parse::<Repr>()
            .unwrap_err()
            .contains("unknown representation"));
    }
}
