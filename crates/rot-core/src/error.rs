//! The one error type of rot-core.

use core::fmt;

/// Why a checked constructor or parser refused its input.
///
/// Every checked API of rot-core returns `Result<_, Error>`; none of them panics.
/// The variants say what was wrong, so a caller can report it to a person.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An input number was NaN or infinite.
    NonFinite,
    /// A quaternion, axis or vector that must have a direction was zero.
    ZeroNorm,
    /// A matrix (or basis) is farther from orthonormal than the tolerance allows.
    ///
    /// `deviation` is the largest entry of `|MᵀM − I|`, the measure the tolerance applies to.
    NotOrthonormal {
        /// Largest absolute entry of `MᵀM − I`.
        deviation: f64,
    },
    /// A matrix (or basis) is a reflection (determinant < 0), not a rotation; for a basis,
    /// the three vectors are left-handed.
    Reflection,
    /// A matrix is singular or too ill-conditioned to have a nearest rotation.
    Singular,
    /// A 4x4 matrix is not a pure rotation: its last row is not `(0, 0, 0, 1)` or it translates.
    NotRotationMat4,
    /// A 4x4 matrix is not an affine (homogeneous) transform: its last row is not
    /// `(0, 0, 0, 1)`.
    NotHomogeneous {
        /// Largest absolute entry of the last row minus `(0, 0, 0, 1)`.
        deviation: f64,
    },
    /// A scale that must be 1 (a rigid transform's, e.g. a glTF node's `scale`) is not.
    NotUnitScale {
        /// Largest `|sᵢ − 1|` of the scale factors.
        deviation: f64,
    },
    /// A text Euler sequence could not be parsed; `reason` says why.
    InvalidSequence {
        /// What is wrong with the text, e.g. `"expected three axis letters"`.
        reason: &'static str,
    },
    /// Slices given to a batch function have lengths that do not fit together.
    LengthMismatch {
        /// The length the function needed.
        expected: usize,
        /// The length it was given.
        found: usize,
    },
    /// Axes that must form a frame or an axis sequence do not: two frame axes on one line, a
    /// frame name or letter not known, world and body changes of different handedness, or
    /// Davenport axes whose middle one is not perpendicular to the others; `reason` says which.
    InvalidAxes {
        /// What is wrong, e.g. `"two axes point along the same line"`.
        reason: &'static str,
    },
    /// A numeric argument is out of its allowed range; `what` names it.
    OutOfRange {
        /// Which argument, and its allowed range, e.g. `"radius must be >= 0"`.
        what: &'static str,
    },
    /// Storage handed in by the caller is too short for the input (for example the
    /// coefficients of a rotation spline).
    StorageTooSmall {
        /// The number of entries the input needs.
        needed: usize,
        /// The number of entries given.
        found: usize,
    },
    /// An iterative solver did not reach its stated tolerance, so no result is returned
    /// (for example the rates of a C2 rotation spline through keys whose equations have no
    /// well-conditioned solution).
    NotConverged {
        /// The relative residual it stopped at (NaN or infinite if the iteration diverged).
        residual: f64,
    },
    /// The input does not determine a unique result: no vector pairs, every weight zero, all
    /// vectors along one line (so a rotation about that line is free), or a magnetic field
    /// parallel to gravity; `reason` says which.
    Degenerate {
        /// What is missing, e.g. `"all vector pairs are collinear"`.
        reason: &'static str,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite => f.write_str("input contains NaN or infinity"),
            Error::ZeroNorm => f.write_str("input has zero length (no direction)"),
            Error::NotOrthonormal { deviation } => write!(
                f,
                "matrix is not orthonormal (max |M^T M - I| = {deviation:e})"
            ),
            Error::Reflection => {
                f.write_str("matrix is a reflection (determinant < 0), not a rotation")
            }
            Error::Singular => f.write_str("matrix is singular, it has no nearest rotation"),
            Error::NotRotationMat4 => f.write_str(
                "4x4 matrix is not a pure rotation (last row must be 0,0,0,1, no translation)",
            ),
            Error::NotHomogeneous { deviation } => write!(
                f,
                "4x4 matrix is not homogeneous (last row off 0,0,0,1 by {deviation:e})"
            ),
            Error::NotUnitScale { deviation } => write!(
                f,
                "a rigid transform has no scale (scale off 1 by {deviation:e})"
            ),
            Error::InvalidSequence { reason } => write!(f, "invalid Euler sequence: {reason}"),
            Error::LengthMismatch { expected, found } => {
                write!(f, "length mismatch: expected {expected}, found {found}")
            }
            Error::InvalidAxes { reason } => write!(f, "invalid axes: {reason}"),
            Error::OutOfRange { what } => write!(f, "out of range: {what}"),
            Error::StorageTooSmall { needed, found } => {
                write!(
                    f,
                    "storage too small: needed {needed} entries, found {found}"
                )
            }
            Error::NotConverged { residual } => {
                write!(
                    f,
                    "solver did not converge (relative residual {residual:e})"
                )
            }
            Error::Degenerate { reason } => write!(f, "degenerate input: {reason}"),
        }
    }
}

impl core::error::Error for Error {}
