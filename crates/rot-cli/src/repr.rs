//! The representations a line can hold, their text names, and the conversions to and from a
//! rotation (generic over the precision).

use std::fmt;
use std::str::FromStr;

use rot_core::{Convention, Error};

use crate::precision::{Precision, Real};

/// The text names accepted by `--from` / `--to`, for help and error messages.
pub const REPR_NAMES: &str =
    "quat-xyzw, quat-wxyz, matrix, matrix-colmajor, rotvec, axis-angle, euler:SEQ, ypr";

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
                        "unknown representation \"{s}\"; expected one of {REPR_NAMES}"
                    ))
                }
            },
        })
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
