//! Rotations of the plane: the lecture's `R(θ) = [[cos θ, −sin θ], [sin θ, cos θ]]`.
//!
//! [`Rotation2`] is a unit complex number `cos θ + i sin θ`; composition is complex
//! multiplication, rotating a vector is the lecture's `x' = x cos θ − y sin θ`,
//! `y' = x sin θ + y cos θ`. glam's `Mat2` is column-major: `to_matrix` fills its columns
//! `(cos θ, sin θ)` and `(−sin θ, cos θ)`; `from_rows`/`to_rows` use row-major arrays, as the
//! matrix is written on paper.

use core::ops::{Mul, MulAssign};

use super::matrix::to_f64;
use super::{consts, Mat2, Real, Vec2};
use crate::math;
use crate::Error;

/// A rotation of the plane, stored as the unit complex number `cos θ + i sin θ`.
///
/// Counter-clockwise for positive angles (+x turns toward +y). `b * a` applies `a` first
/// (for plane rotations the order does not matter).
///
/// ```
/// use rot_core::{glam::Vec2, Rotation2};
/// let r = Rotation2::from_angle(core::f32::consts::FRAC_PI_2);
/// assert!((r * Vec2::X - Vec2::Y).length() < 1e-7);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotation2 {
    cos: Real,
    sin: Real,
}

impl Default for Rotation2 {
    /// The identity.
    #[inline]
    fn default() -> Rotation2 {
        Rotation2::IDENTITY
    }
}

impl Rotation2 {
    /// The identity.
    pub const IDENTITY: Rotation2 = Rotation2 { cos: 1.0, sin: 0.0 };

    /// The counter-clockwise rotation by `angle` radians.
    ///
    /// A non-finite angle gives NaN components (use [`Rotation2::from_cos_sin`] for a checked
    /// constructor); it never panics.
    #[inline]
    #[must_use]
    pub fn from_angle(angle: Real) -> Rotation2 {
        let (sin, cos) = math::sin_cos(angle);
        Rotation2 { cos, sin }
    }

    /// The angle in `(−π, π]`, as `atan2(sin, cos)`; a result of `−π` (the half turn reached
    /// from below) is reported as `+π`.
    #[inline]
    #[must_use]
    pub fn angle(self) -> Real {
        let a = math::atan2(self.sin, self.cos);
        if a <= -consts::PI {
            consts::PI
        } else {
            a
        }
    }

    /// The rotation taking direction `(c, s)` from +x: `(c, s)` is normalised first, without
    /// overflow or underflow (scaled by its largest component before the norm is taken).
    ///
    /// ```
    /// use rot_core::{Error, Rotation2};
    /// let r = Rotation2::from_cos_sin(3.0, 4.0).unwrap();
    /// assert_eq!(r.cos_sin(), (0.6, 0.8));
    /// assert_eq!(Rotation2::from_cos_sin(0.0, 0.0), Err(Error::ZeroNorm));
    /// ```
    ///
    /// # Errors
    /// [`Error::ZeroNorm`], [`Error::NonFinite`].
    pub fn from_cos_sin(cos: Real, sin: Real) -> Result<Rotation2, Error> {
        if !(cos.is_finite() && sin.is_finite()) {
            return Err(Error::NonFinite);
        }
        let m = math::abs(cos).max(math::abs(sin));
        if m == 0.0 {
            return Err(Error::ZeroNorm);
        }
        let (c, s) = (cos / m, sin / m);
        let n = math::sqrt(c * c + s * s);
        Ok(Rotation2 {
            cos: c / n,
            sin: s / n,
        })
    }

    /// Wraps `(cos, sin)` without checking; assumes `cos² + sin² = 1` to within a few ulp.
    #[inline]
    #[must_use]
    pub const fn from_cos_sin_unchecked(cos: Real, sin: Real) -> Rotation2 {
        Rotation2 { cos, sin }
    }

    /// `(cos θ, sin θ)`.
    #[inline]
    #[must_use]
    pub fn cos_sin(self) -> (Real, Real) {
        (self.cos, self.sin)
    }

    /// The 2x2 matrix `[[cos θ, −sin θ], [sin θ, cos θ]]` (rows; glam stores it by columns).
    #[inline]
    #[must_use]
    pub fn to_matrix(self) -> Mat2 {
        Mat2::from_cols(
            Vec2::new(self.cos, self.sin),
            Vec2::new(-self.sin, self.cos),
        )
    }

    /// The matrix as row-major rows: `[[cos θ, −sin θ], [sin θ, cos θ]]`.
    #[inline]
    #[must_use]
    pub fn to_rows(self) -> [[Real; 2]; 2] {
        [[self.cos, -self.sin], [self.sin, self.cos]]
    }

    /// The rotation of a 2x2 matrix given as row-major rows, checked as
    /// [`Rotation2::from_matrix`].
    ///
    /// # Errors
    /// As [`Rotation2::from_matrix`].
    #[inline]
    pub fn from_rows(rows: [[Real; 2]; 2]) -> Result<Rotation2, Error> {
        Rotation2::from_matrix(Mat2::from_cols_array_2d(&rows).transpose())
    }

    /// The rotation of a 2x2 matrix, checked (orthonormal within
    /// [`Rotation::ORTHONORMAL_TOLERANCE`](super::Rotation::ORTHONORMAL_TOLERANCE) on
    /// `max |MᵀM − I|`, det > 0).
    ///
    /// The result is the normalised `(m00 + m11, m10 − m01)`: the rotation nearest to `m` in
    /// the Frobenius norm, so a matrix a hair off orthonormal gives its nearest rotation.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::NotOrthonormal`], [`Error::Reflection`] (an orthonormal
    /// matrix with det −1; a non-orthonormal one gives `NotOrthonormal`).
    #[inline]
    pub fn from_matrix(m: Mat2) -> Result<Rotation2, Error> {
        Rotation2::from_matrix_with_tolerance(m, super::Rotation::ORTHONORMAL_TOLERANCE)
    }

    /// As [`Rotation2::from_matrix`] with a caller-chosen tolerance on `max |MᵀM − I|`
    /// (computed in `f64`; a deviation that overflows is always refused).
    ///
    /// # Errors
    /// As [`Rotation2::from_matrix`]; [`Error::OutOfRange`] for a negative or NaN tolerance;
    /// [`Error::Singular`] when the tolerance lets through a matrix with no nearest rotation.
    pub fn from_matrix_with_tolerance(m: Mat2, tolerance: Real) -> Result<Rotation2, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        if tolerance.is_nan() || tolerance < 0.0 {
            return Err(Error::OutOfRange {
                what: "tolerance must be >= 0 (and not NaN)",
            });
        }
        let (a, b) = (m.x_axis, m.y_axis);
        let (a0, a1) = (to_f64(a.x), to_f64(a.y));
        let (b0, b1) = (to_f64(b.x), to_f64(b.y));
        let entries = [
            a0 * a0 + a1 * a1 - 1.0,
            b0 * b0 + b1 * b1 - 1.0,
            a0 * b0 + a1 * b1,
        ];
        let mut deviation: f64 = 0.0;
        for e in entries {
            let e = math::abs(e);
            if e.is_nan() {
                deviation = f64::INFINITY;
                break;
            }
            if e > deviation {
                deviation = e;
            }
        }
        // `deviation` is never NaN; `tolerance` is not NaN here.
        if deviation > to_f64(tolerance) || deviation.is_infinite() {
            return Err(Error::NotOrthonormal { deviation });
        }
        let det = m.determinant();
        if det < 0.0 {
            return Err(Error::Reflection);
        }
        Rotation2::from_cos_sin(a.x + b.y, a.y - b.x).map_err(|_| Error::Singular)
    }

    /// The rotation nearest to `m` in the Frobenius norm (the orthogonal polar factor when
    /// `det m > 0`): the normalised `(m00 + m11, m10 − m01)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::Reflection`] for `det m < 0` (the polar factor is a
    /// reflection); [`Error::Singular`] for `det m = 0`.
    pub fn from_matrix_orthonormalize(m: Mat2) -> Result<Rotation2, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        // Scale first so the determinant neither overflows nor underflows.
        let scale = m
            .x_axis
            .abs()
            .max_element()
            .max(m.y_axis.abs().max_element());
        if scale == 0.0 {
            return Err(Error::Singular);
        }
        let (a, b) = (m.x_axis / scale, m.y_axis / scale);
        let det = a.x * b.y - a.y * b.x;
        if det < 0.0 {
            return Err(Error::Reflection);
        }
        if det == 0.0 {
            return Err(Error::Singular);
        }
        Rotation2::from_cos_sin(a.x + b.y, a.y - b.x).map_err(|_| Error::Singular)
    }

    /// The inverse rotation (by `−θ`).
    #[inline]
    #[must_use]
    pub fn inverse(self) -> Rotation2 {
        Rotation2 {
            cos: self.cos,
            sin: -self.sin,
        }
    }

    /// Rotates `v`; the same as `self * v`.
    #[inline]
    #[must_use]
    pub fn rotate(self, v: Vec2) -> Vec2 {
        self * v
    }
}

impl Mul for Rotation2 {
    type Output = Rotation2;
    /// Composition (complex multiplication): angles add.
    #[inline]
    fn mul(self, rhs: Rotation2) -> Rotation2 {
        Rotation2 {
            cos: self.cos * rhs.cos - self.sin * rhs.sin,
            sin: self.sin * rhs.cos + self.cos * rhs.sin,
        }
    }
}

impl MulAssign for Rotation2 {
    /// `self = self * rhs`.
    #[inline]
    fn mul_assign(&mut self, rhs: Rotation2) {
        *self = *self * rhs;
    }
}

impl Mul<Vec2> for Rotation2 {
    type Output = Vec2;
    /// Rotates a vector: `x' = x cos θ − y sin θ`, `y' = x sin θ + y cos θ`.
    #[inline]
    fn mul(self, v: Vec2) -> Vec2 {
        Vec2::new(
            v.x * self.cos - v.y * self.sin,
            v.x * self.sin + v.y * self.cos,
        )
    }
}

impl From<Rotation2> for Mat2 {
    /// The rotation matrix.
    #[inline]
    fn from(r: Rotation2) -> Mat2 {
        r.to_matrix()
    }
}

impl TryFrom<Mat2> for Rotation2 {
    type Error = Error;
    /// As [`Rotation2::from_matrix`].
    #[inline]
    fn try_from(m: Mat2) -> Result<Rotation2, Error> {
        Rotation2::from_matrix(m)
    }
}
