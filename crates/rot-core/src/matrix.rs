//! Rotation matrices: 3x3 and 4x4 homogeneous, the lecture's `Rx`, `Ry`, `Rz`, and the basis
//! matrix (rows `a, b, c` take `a, b, c` onto `x, y, z`).
//!
//! glam stores matrices column-major; `from_rows`/`to_rows` take and give row-major arrays, as
//! a matrix is written out (DESIGN.md).

use super::{Mat3, Mat4, Real, Rotation, Vec3};
use crate::Error;

/// The lecture's `R_x(θ)`: rows `[1, 0, 0]`, `[0, cos θ, −sin θ]`, `[0, sin θ, cos θ]`.
#[must_use]
pub fn rx(angle: Real) -> Mat3 {
    todo!("{angle}")
}

/// The lecture's `R_y(θ)`: rows `[cos θ, 0, sin θ]`, `[0, 1, 0]`, `[−sin θ, 0, cos θ]`.
/// Right-handed: `R_y(90°)` takes +z to +x.
#[must_use]
pub fn ry(angle: Real) -> Mat3 {
    todo!("{angle}")
}

/// The lecture's `R_z(θ)`: rows `[cos θ, −sin θ, 0]`, `[sin θ, cos θ, 0]`, `[0, 0, 1]`.
#[must_use]
pub fn rz(angle: Real) -> Mat3 {
    todo!("{angle}")
}

impl Rotation {
    /// The rotation of the 3x3 matrix `m`, checked: `max |MᵀM − I|` must be at most
    /// [`Rotation::ORTHONORMAL_TOLERANCE`] and `det M > 0`.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::NotOrthonormal`] (with the deviation), [`Error::Reflection`].
    pub fn from_matrix(m: Mat3) -> Result<Rotation, Error> {
        todo!("{m}")
    }

    /// As [`Rotation::from_matrix`] with a caller-chosen tolerance on `max |MᵀM − I|`.
    ///
    /// # Errors
    /// As [`Rotation::from_matrix`].
    pub fn from_matrix_with_tolerance(m: Mat3, tolerance: Real) -> Result<Rotation, Error> {
        todo!("{m}{tolerance}")
    }

    /// The rotation of `m`, assumed to be a rotation matrix (orthonormal, det +1); no checks.
    #[must_use]
    pub fn from_matrix_unchecked(m: Mat3) -> Rotation {
        todo!("{m}")
    }

    /// The rotation nearest to `m` (in the Frobenius norm): the orthogonal factor of its polar
    /// decomposition, for matrices that have drifted from orthonormal.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::Singular`], [`Error::Reflection`] (det < 0).
    pub fn from_matrix_orthonormalize(m: Mat3) -> Result<Rotation, Error> {
        todo!("{m}")
    }

    /// The rotation of a matrix given as row-major rows, checked as [`Rotation::from_matrix`].
    ///
    /// # Errors
    /// As [`Rotation::from_matrix`].
    pub fn from_rows(rows: [[Real; 3]; 3]) -> Result<Rotation, Error> {
        todo!("{rows:?}")
    }

    /// The rotation matrix.
    #[must_use]
    pub fn to_matrix(self) -> Mat3 {
        todo!()
    }

    /// The rotation matrix as row-major rows.
    #[must_use]
    pub fn to_rows(self) -> [[Real; 3]; 3] {
        todo!()
    }

    /// The rotation of a 4x4 homogeneous matrix: checked upper 3x3 as in
    /// [`Rotation::from_matrix`]; the last row must be `(0, 0, 0, 1)` and the translation zero.
    ///
    /// # Errors
    /// [`Error::NotRotationMat4`], or as [`Rotation::from_matrix`].
    pub fn from_mat4(m: Mat4) -> Result<Rotation, Error> {
        todo!("{m}")
    }

    /// The 4x4 homogeneous rotation matrix (no translation), as OpenGL uses.
    #[must_use]
    pub fn to_mat4(self) -> Mat4 {
        todo!()
    }

    /// The lecture's basis matrix: the rotation that takes the orthonormal, right-handed vectors
    /// `a, b, c` onto the x, y and z axes (its matrix has rows `a, b, c`).
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::NotOrthonormal`] (lengths or dot products off by more than
    /// [`Rotation::BASIS_TOLERANCE`]), [`Error::Reflection`] (left-handed: `a × b = −c`).
    pub fn from_basis(a: Vec3, b: Vec3, c: Vec3) -> Result<Rotation, Error> {
        todo!("{a}{b}{c}")
    }

    /// The inverse of [`Rotation::from_basis`]: the rotation that takes the x, y, z axes onto
    /// `a, b, c` (its matrix has columns `a, b, c`).
    ///
    /// # Errors
    /// As [`Rotation::from_basis`].
    pub fn from_axes(a: Vec3, b: Vec3, c: Vec3) -> Result<Rotation, Error> {
        todo!("{a}{b}{c}")
    }

    /// The images of the x, y and z axes: the columns of the matrix.
    #[must_use]
    pub fn to_axes(self) -> [Vec3; 3] {
        todo!()
    }
}

impl From<Rotation> for Mat3 {
    /// The rotation matrix.
    fn from(r: Rotation) -> Mat3 {
        r.to_matrix()
    }
}

impl From<Rotation> for Mat4 {
    /// The 4x4 homogeneous rotation matrix.
    fn from(r: Rotation) -> Mat4 {
        r.to_mat4()
    }
}

impl TryFrom<Mat3> for Rotation {
    type Error = Error;
    /// As [`Rotation::from_matrix`].
    fn try_from(m: Mat3) -> Result<Rotation, Error> {
        Rotation::from_matrix(m)
    }
}
