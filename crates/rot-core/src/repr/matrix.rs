//! Rotation matrices: 3x3 and 4x4 homogeneous, the lecture's `Rx`, `Ry`, `Rz`, and the basis
//! matrix (rows `a, b, c` take `a, b, c` onto `x, y, z`).
//!
//! glam stores matrices column-major; `from_rows`/`to_rows` take and give row-major arrays, as
//! a matrix is written out.
//!
//! Algorithms:
//! - matrix → quaternion: largest-pivot selection of Shepperd (1978, "Quaternion from rotation
//!   matrix", J. Guidance and Control 1(3)) in the form given by Markley (2008, "Unit
//!   quaternion from rotation matrix", J. Guidance, Control, and Dynamics 31(2)): of `4w²`,
//!   `4x²`, `4y²`, `4z²` (read off the trace and the diagonal) the largest is taken as pivot,
//!   the other three components come from sums and differences of off-diagonal pairs, and the
//!   4-vector is normalised. No square root of a small number is ever taken, so the result is
//!   accurate at every angle, 180° included.
//! - nearest rotation: Davenport's q-method in the form of Bar-Itzhack (2000, "New method for
//!   extracting the quaternion from a rotation matrix", J. Guidance, Control, and Dynamics
//!   23(6)): the quaternion of the rotation maximising `tr(Rᵀ M)` is the top eigenvector of a
//!   symmetric 4x4 matrix, found by the cyclic Jacobi method (backward stable, no inversion).
//!   (Shepperd's pivot is this method's shortcut for an exact rotation matrix, where the 4x4
//!   matrix plus the identity is `4qqᵀ` and any of its rows is a multiple of `q`.)

use super::kernels::matrix::{matrix_of_quat, pivot_quat, quat_of_rows, scale_to_unit};
use super::kernels::norm::normalize_robust;
use super::{Mat3, Mat4, Quat, Real, Rotation, Vec3, Vec4};
use crate::math;
use crate::Error;

/// The lecture's `R_x(θ)`: rows `[1, 0, 0]`, `[0, cos θ, −sin θ]`, `[0, sin θ, cos θ]`.
///
/// Right-handed: `R_x(90°)` takes +y to +z.
///
/// ```
/// use rot_core::{glam::Vec3, rx};
/// let v = rx(core::f32::consts::FRAC_PI_2) * Vec3::Y;
/// assert!((v - Vec3::Z).length() < 1e-7);
/// ```
#[inline]
#[must_use]
pub fn rx(angle: Real) -> Mat3 {
    let (s, c) = math::sin_cos(angle);
    Mat3::from_cols(
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.0, c, s),
        Vec3::new(0.0, -s, c),
    )
}

/// The lecture's `R_y(θ)`: rows `[cos θ, 0, sin θ]`, `[0, 1, 0]`, `[−sin θ, 0, cos θ]`.
/// Right-handed: `R_y(90°)` takes +z to +x.
///
/// ```
/// use rot_core::{glam::Vec3, ry};
/// let v = ry(core::f32::consts::FRAC_PI_2) * Vec3::Z;
/// assert!((v - Vec3::X).length() < 1e-7);
/// ```
#[inline]
#[must_use]
pub fn ry(angle: Real) -> Mat3 {
    let (s, c) = math::sin_cos(angle);
    Mat3::from_cols(
        Vec3::new(c, 0.0, -s),
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(s, 0.0, c),
    )
}

/// The lecture's `R_z(θ)`: rows `[cos θ, −sin θ, 0]`, `[sin θ, cos θ, 0]`, `[0, 0, 1]`.
///
/// Right-handed: `R_z(90°)` takes +x to +y.
///
/// ```
/// use rot_core::{glam::Vec3, rz};
/// let v = rz(core::f32::consts::FRAC_PI_2) * Vec3::X;
/// assert!((v - Vec3::Y).length() < 1e-7);
/// ```
#[inline]
#[must_use]
pub fn rz(angle: Real) -> Mat3 {
    let (s, c) = math::sin_cos(angle);
    Mat3::from_cols(
        Vec3::new(c, s, 0.0),
        Vec3::new(-s, c, 0.0),
        Vec3::new(0.0, 0.0, 1.0),
    )
}

/// `x` in `f64` (the identity in the `f64` build).
#[inline]
#[allow(clippy::useless_conversion)]
pub(super) fn to_f64(x: Real) -> f64 {
    f64::from(x)
}

/// `max |GᵀG − I|` for the Gram matrix of the vectors `a, b, c` (the columns of `G`), computed
/// in `f64` (exact enough for any `f32` input, no overflow for it). A deviation that overflows
/// (`f64` input near `f64::MAX`) is reported as infinity, never NaN.
fn gram_deviation(a: Vec3, b: Vec3, c: Vec3) -> f64 {
    let a = [to_f64(a.x), to_f64(a.y), to_f64(a.z)];
    let b = [to_f64(b.x), to_f64(b.y), to_f64(b.z)];
    let c = [to_f64(c.x), to_f64(c.y), to_f64(c.z)];
    let dot = |u: [f64; 3], v: [f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let entries = [
        dot(a, a) - 1.0,
        dot(b, b) - 1.0,
        dot(c, c) - 1.0,
        dot(a, b),
        dot(a, c),
        dot(b, c),
    ];
    let mut worst: f64 = 0.0;
    for e in entries {
        let e = math::abs(e);
        if e.is_nan() {
            return f64::INFINITY;
        }
        if e > worst {
            worst = e;
        }
    }
    worst
}

/// The crate's one singularity rule for 3x3 matrices: whether `det m` is positive, or
/// [`Error::Singular`] when `m` is singular to working precision.
///
/// `m` is first divided by its largest entry (so nothing overflows or underflows), giving `x`;
/// the test is the reciprocal condition number `|det x| / (‖x‖_F ‖cof x‖_F)` (1/3 for a
/// rotation matrix, 0 for a singular one, independent of the scale of `m`) against `8ε`: at or
/// below it not even the sign of the determinant is reliable, since the determinant and the
/// cofactors of a nearly rank-deficient matrix lose most of their digits. The zero matrix, and
/// any `m` whose estimate is NaN, are singular. `m` must be finite.
///
/// Both [`Rotation::from_matrix_with_tolerance`] (when a tolerance of 1/3 or more lets a
/// nearly singular matrix through its orthonormality test) and
/// [`Rotation::from_matrix_orthonormalize`] decide with it; it returns `x` and its cofactor
/// matrix and determinant for the latter's use.
fn determinant_sign(m: Mat3) -> Result<(bool, Mat3, Real), Error> {
    let scale = m
        .x_axis
        .abs()
        .max_element()
        .max(m.y_axis.abs().max_element())
        .max(m.z_axis.abs().max_element());
    if scale == 0.0 {
        return Err(Error::Singular);
    }
    // Division (not multiplication by 1/scale, which overflows for subnormal scales).
    let x = Mat3::from_cols(m.x_axis / scale, m.y_axis / scale, m.z_axis / scale);
    let (cof, det) = cofactor_det(x);
    let rcond = math::abs(det) / math::sqrt(frobenius_sq(x) * frobenius_sq(cof));
    if rcond.is_nan() || rcond <= 8.0 * Real::EPSILON {
        return Err(Error::Singular);
    }
    Ok((det > 0.0, x, det))
}

/// The row-major entries of a glam (column-major) matrix.
#[inline(always)]
fn entries(m: Mat3) -> [Real; 9] {
    let c = m.to_cols_array();
    [c[0], c[3], c[6], c[1], c[4], c[7], c[2], c[5], c[8]]
}

/// Frobenius norm squared.
#[inline]
fn frobenius_sq(m: Mat3) -> Real {
    m.x_axis.length_squared() + m.y_axis.length_squared() + m.z_axis.length_squared()
}

/// The cofactor matrix (columns `b×c, c×a, a×b` for `m = [a b c]`) and the determinant.
/// `m⁻ᵀ = cof / det`.
#[inline]
fn cofactor_det(m: Mat3) -> (Mat3, Real) {
    let (a, b, c) = (m.x_axis, m.y_axis, m.z_axis);
    let cof = Mat3::from_cols(b.cross(c), c.cross(a), a.cross(b));
    (cof, a.dot(cof.x_axis))
}

/// The unit quaternion `[x, y, z, w]` of the rotation `R` that maximises `tr(Rᵀ m)` (the
/// rotation nearest to `m` in the Frobenius norm): the eigenvector of the largest eigenvalue of
/// Davenport's symmetric 4x4 matrix `K(m)` (Davenport's q-method, in the matrix form of
/// Bar-Itzhack, "New method for extracting the quaternion from a rotation matrix", J.
/// Guidance, Control, and Dynamics 23(6), 2000), found by the crate's cyclic Jacobi eigen
/// solver (`eigen.rs`, Golub & Van Loan §8.5), which is backward stable: the error is
/// about `ε·λ₁/(λ₁ − λ₂) = ε·(σ₁+σ₂+σ₃)/(2(σ₂+σ₃))` for the singular values `σ` of `m` (for
/// `det m > 0`), the conditioning of the problem itself. `m` should have entries of order 1.
pub(super) fn davenport_quat(m: Mat3) -> Vec4 {
    let (m00, m10, m20) = (m.x_axis.x, m.x_axis.y, m.x_axis.z);
    let (m01, m11, m21) = (m.y_axis.x, m.y_axis.y, m.y_axis.z);
    let (m02, m12, m22) = (m.z_axis.x, m.z_axis.y, m.z_axis.z);
    // qᵀ K q = tr(R(q)ᵀ m) for q = (x, y, z, w).
    let a: [[Real; 4]; 4] = [
        [m00 - m11 - m22, m01 + m10, m02 + m20, m21 - m12],
        [m01 + m10, m11 - m00 - m22, m12 + m21, m02 - m20],
        [m02 + m20, m12 + m21, m22 - m00 - m11, m10 - m01],
        [m21 - m12, m02 - m20, m10 - m01, m00 + m11 + m22],
    ];
    let [x, y, z, w] = crate::math::eigen::top_eigenvector4(a);
    let q = Vec4::new(x, y, z, w);
    if q.w < 0.0 {
        -q
    } else {
        q
    }
}

impl Rotation {
    /// The rotation of the 3x3 matrix `m`, checked: `max |MᵀM − I|` must be at most
    /// [`Rotation::ORTHONORMAL_TOLERANCE`] and `det M > 0`.
    ///
    /// The quaternion comes from the largest-pivot method of Shepperd (1978) in Markley's (2008)
    /// form (`docs/derivations.md#matrix-to-quaternion`) followed by normalisation, so a matrix
    /// a hair off orthonormal (as typed with 7 digits, or accumulated in floating point) is
    /// accepted and gives a rotation within about `max |MᵀM − I|` radians of the nearest one.
    /// For matrices that have drifted further use [`Rotation::from_matrix_orthonormalize`]. The
    /// quaternion has `w ≥ 0`.
    ///
    /// Measured (adversarial sweeps near 0°, 90° and 180°, axes a hair from the coordinate
    /// axes): quaternion → matrix → quaternion within 2.7e-7 rad (f32) and 6.8e-16 rad (f64);
    /// an f64 rotation matrix rounded to f32 gives a rotation within 2.2e-7 rad of its nearest
    /// rotation.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::NotOrthonormal`] (with the deviation), [`Error::Reflection`].
    /// A non-orthonormal matrix gives `NotOrthonormal` whatever its determinant; an orthonormal
    /// one with `det = −1` gives `Reflection`.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, rz, Error, Rotation};
    /// let r = Rotation::from_matrix(rz(0.5)).unwrap();
    /// assert!((r.angle() - 0.5).abs() < 1e-6);
    /// let mirror = rot_core::glam::Mat3::from_diagonal(Vec3::new(1.0, 1.0, -1.0));
    /// assert_eq!(Rotation::from_matrix(mirror), Err(Error::Reflection));
    /// ```
    #[inline]
    pub fn from_matrix(m: Mat3) -> Result<Rotation, Error> {
        Rotation::from_matrix_with_tolerance(m, Rotation::ORTHONORMAL_TOLERANCE)
    }

    /// As [`Rotation::from_matrix`] with a caller-chosen tolerance on `max |MᵀM − I|`.
    ///
    /// The deviation is computed in `f64`; a matrix whose deviation overflows even there is
    /// refused whatever the tolerance. With a tolerance of 1/3 or more a singular matrix can pass
    /// the test; it gives [`Error::Singular`].
    ///
    /// # Errors
    /// As [`Rotation::from_matrix`], and [`Error::OutOfRange`] if `tolerance` is negative or
    /// NaN. [`Error::Singular`] for a matrix that is singular to working precision, by the
    /// crate's one rule (its reciprocal condition number `|det x| / (‖x‖_F ‖cof x‖_F)`, for `m`
    /// scaled to a largest entry of 1, at most `8ε`; the same rule as
    /// [`Rotation::from_matrix_orthonormalize`]). Only a tolerance of 1/3 or more lets such a
    /// matrix through the orthonormality test (`MᵀM − I` of a singular `M` has the eigenvalue
    /// −1, so an entry of at least 1/3).
    pub fn from_matrix_with_tolerance(m: Mat3, tolerance: Real) -> Result<Rotation, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        if tolerance.is_nan() || tolerance < 0.0 {
            return Err(Error::OutOfRange {
                what: "tolerance must be >= 0 (and not NaN)",
            });
        }
        let deviation = gram_deviation(m.x_axis, m.y_axis, m.z_axis);
        // `gram_deviation` is never NaN; `tolerance` is not NaN here.
        if deviation > to_f64(tolerance) || deviation.is_infinite() {
            return Err(Error::NotOrthonormal { deviation });
        }
        // Below a tolerance of 1/3 every eigenvalue of MᵀM is at least 1 − 3·deviation > 0
        // (Gershgorin), so M is far from singular and the sign of its determinant is sure;
        // a larger tolerance can let a nearly singular M through, which the one rule refuses.
        if !determinant_sign(m)?.0 {
            return Err(Error::Reflection);
        }
        // The same arithmetic as `from_matrix_unchecked` (so the two agree bit for bit); a
        // huge tolerance can let through entries whose candidate overflows the plain norm:
        // then the robust normalisation, and if even the candidate overflowed, refusal.
        let v = pivot_quat::<Real>(entries(m));
        let q = if Vec4::from_array(v).length_squared().is_finite() {
            Vec4::from_array(scale_to_unit(v))
        } else {
            normalize_robust(Vec4::from_array(v))
                .map_err(|_| Error::NotOrthonormal { deviation })?
        };
        Ok(Rotation::from_quat_unchecked(Quat::from_vec4(q)))
    }

    /// The rotation of `m`, assumed to be a rotation matrix (orthonormal, det +1); no checks.
    ///
    /// Largest-pivot method of Shepperd (1978) and Markley (2008), then normalised;
    /// the quaternion has `w ≥ 0`. Finite input with entries of moderate size gives a unit
    /// quaternion (the pivot is at least 1), meaningless if `m` is not near a rotation; entries
    /// beyond about the square root of the largest finite value, or non-finite ones, give NaN or
    /// zero components. Never panics.
    #[inline]
    #[must_use]
    pub fn from_matrix_unchecked(m: Mat3) -> Rotation {
        let q = quat_of_rows::<Real>(entries(m));
        Rotation::from_quat_unchecked(Quat::from_array(q))
    }

    /// The rotation nearest to `m` (in the Frobenius norm): the orthogonal factor of its polar
    /// decomposition, for matrices that have drifted from orthonormal (or carry a scale or a
    /// shear: `m = R·S` with `S` symmetric positive definite gives `R`).
    ///
    /// Method: Davenport's q-method in Bar-Itzhack's (2000) form — the rotation maximising
    /// `tr(Rᵀm)` has the quaternion of the largest eigenvalue of a symmetric 4x4 matrix linear
    /// in `m` — solved by the cyclic Jacobi eigenvalue method (at most 16 sweeps, 3 to 5 in
    /// practice) on `m` divided by its largest entry (so no scale overflows or underflows).
    /// No matrix is inverted, and the method is backward stable: measured, `Rᵀm` is symmetric
    /// to 4.4e-7 (f32) / 1.0e-15 (f64) relative to `‖m‖` for condition numbers up to 1e5, so
    /// the error is the conditioning of the problem times ε: about `ε·(σ₁+σ₂+σ₃)/(2(σ₂+σ₃))`
    /// for the singular values `σ₁ ≥ σ₂ ≥ σ₃` of `m` (one tiny singular value costs nothing).
    /// Measured against the exact nearest rotation: 4.1e-7 rad (f32) and 8.2e-16 rad (f64) for
    /// rotation matrices; f32 against the f64 result on the same input, `m = R·S`: 4.0e-7 rad
    /// for `cond(S) ≈ 1`, 2.6e-6 for `cond(S) ≤ 100`, 2.0e-4 for `cond(S) ≤ 1e4`.
    ///
    /// # Errors
    /// [`Error::NonFinite`]; [`Error::Reflection`] for `det m < 0` (the polar factor is then a
    /// reflection); [`Error::Singular`] for the zero matrix and whenever the reciprocal
    /// condition number `|det m| / (‖m‖_F ‖cof m‖_F)` (1/3 for a rotation) is at most `8ε`, so
    /// that not even the sign of the determinant is reliable.
    ///
    /// ```
    /// use rot_core::{glam::Mat3, rz, Rotation};
    /// let drifted = rz(0.5) * 1.01 + Mat3::from_cols_array(&[0.0, 0.002, 0.0, 0.001, 0.0, 0.0, 0.0, 0.0, 0.0]);
    /// let r = Rotation::from_matrix_orthonormalize(drifted).unwrap();
    /// assert!((r.angle() - 0.5).abs() < 2e-3);
    /// ```
    pub fn from_matrix_orthonormalize(m: Mat3) -> Result<Rotation, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        let (positive, x, _) = determinant_sign(m)?;
        if !positive {
            return Err(Error::Reflection);
        }
        let q = davenport_quat(x);
        if !q.is_finite() {
            return Err(Error::Singular);
        }
        Ok(Rotation::from_quat_unchecked(Quat::from_vec4(q)))
    }

    /// The rotation of a matrix given as row-major rows, checked as [`Rotation::from_matrix`].
    ///
    /// ```
    /// use rot_core::Rotation;
    /// // R_z(90°) as written on paper.
    /// let r = Rotation::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
    /// assert!((r.angle() - core::f32::consts::FRAC_PI_2).abs() < 1e-6);
    /// ```
    ///
    /// # Errors
    /// As [`Rotation::from_matrix`].
    #[inline]
    pub fn from_rows(rows: [[Real; 3]; 3]) -> Result<Rotation, Error> {
        Rotation::from_matrix(mat3_from_rows(rows))
    }

    /// The rotation matrix, in the homogeneous form `m00 = (w² + x² − y² − z²)/|q|²`,
    /// `m01 = 2(xy − wz)/|q|²`, ... with `1/|q|²` taken to first order as `2 − |q|²` (exactly 1
    /// for an exactly unit quaternion), so the few-ulp norm error of a stored quaternion does
    /// not reach the matrix. In `f32` the same operations run in the quaternion's own 4-lane
    /// vector: the result is the batch kernels' (`batch::quat_to_mat3`), bit for bit.
    ///
    /// Measured: f32 entries within 1.7e-7 of the f64 matrix of the same rotation;
    /// `max |MᵀM − I|` at most 3.8e-7 (f32) and 8.9e-16 (f64) (`tests/matrix.rs`).
    /// Derivation: `docs/derivations.md#rotation-matrix-of-a-quaternion`.
    #[inline]
    #[must_use]
    pub fn to_matrix(self) -> Mat3 {
        matrix_of_quat(self.to_quat())
    }

    /// The rotation matrix as row-major rows (`rows[i][j]` is row `i`, column `j`).
    #[inline]
    #[must_use]
    pub fn to_rows(self) -> [[Real; 3]; 3] {
        self.to_matrix().transpose().to_cols_array_2d()
    }

    /// The rotation of a 4x4 homogeneous matrix: checked upper 3x3 as in
    /// [`Rotation::from_matrix`]; the last row must be `(0, 0, 0, 1)` and the translation zero,
    /// each entry to within [`Rotation::ORTHONORMAL_TOLERANCE`].
    ///
    /// # Errors
    /// [`Error::NonFinite`] (any of the 16 entries), [`Error::NotRotationMat4`], or as
    /// [`Rotation::from_matrix`].
    pub fn from_mat4(m: Mat4) -> Result<Rotation, Error> {
        if !m.is_finite() {
            return Err(Error::NonFinite);
        }
        let tol = Rotation::ORTHONORMAL_TOLERANCE;
        let last_row = Vec4::new(m.x_axis.w, m.y_axis.w, m.z_axis.w, m.w_axis.w - 1.0);
        let translation = m.w_axis.truncate();
        if last_row.abs().max_element() > tol || translation.abs().max_element() > tol {
            return Err(Error::NotRotationMat4);
        }
        Rotation::from_matrix(Mat3::from_cols(
            m.x_axis.truncate(),
            m.y_axis.truncate(),
            m.z_axis.truncate(),
        ))
    }

    /// The 4x4 homogeneous rotation matrix (no translation), as OpenGL uses.
    #[inline]
    #[must_use]
    pub fn to_mat4(self) -> Mat4 {
        Mat4::from_mat3(self.to_matrix())
    }

    /// The lecture's basis matrix: the rotation that takes the orthonormal, right-handed vectors
    /// `a, b, c` onto the x, y and z axes (its matrix has rows `a, b, c`).
    ///
    /// The checks are on the Gram matrix `G` of `a, b, c` (`G_ij` = dot product of the i-th and
    /// j-th vector): `max |G − I|` (squared lengths off 1, dot products off 0) must be at most
    /// [`Rotation::BASIS_TOLERANCE`], and `(a × b)·c > 0`.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let (a, b) = (Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 0.0, 1.0));
    /// let r = Rotation::from_basis(a, b, a.cross(b)).unwrap();
    /// assert!((r * a - Vec3::X).length() < 1e-6);
    /// assert!((r * b - Vec3::Y).length() < 1e-6);
    /// ```
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::NotOrthonormal`] (squared lengths off 1 or dot products
    /// off 0 by more than [`Rotation::BASIS_TOLERANCE`]; `deviation` is the largest of them),
    /// [`Error::Reflection`] (left-handed: `a × b = −c`).
    #[inline]
    pub fn from_basis(a: Vec3, b: Vec3, c: Vec3) -> Result<Rotation, Error> {
        Rotation::from_axes(a, b, c).map(Rotation::inverse)
    }

    /// The inverse of [`Rotation::from_basis`]: the rotation that takes the x, y, z axes onto
    /// `a, b, c` (its matrix has columns `a, b, c`). Checked as [`Rotation::from_basis`].
    ///
    /// # Errors
    /// As [`Rotation::from_basis`].
    pub fn from_axes(a: Vec3, b: Vec3, c: Vec3) -> Result<Rotation, Error> {
        if !(a.is_finite() && b.is_finite() && c.is_finite()) {
            return Err(Error::NonFinite);
        }
        let deviation = gram_deviation(a, b, c);
        if deviation > to_f64(Rotation::BASIS_TOLERANCE) {
            return Err(Error::NotOrthonormal { deviation });
        }
        // Finite input and a deviation within tolerance: the triple product is near ±1.
        if a.cross(b).dot(c) <= 0.0 {
            return Err(Error::Reflection);
        }
        Ok(Rotation::from_matrix_unchecked(Mat3::from_cols(a, b, c)))
    }

    /// The images of the x, y and z axes: the columns of the matrix.
    #[inline]
    #[must_use]
    pub fn to_axes(self) -> [Vec3; 3] {
        let m = self.to_matrix();
        [m.x_axis, m.y_axis, m.z_axis]
    }
}

/// The glam (column-major) matrix of row-major rows.
#[inline]
fn mat3_from_rows(r: [[Real; 3]; 3]) -> Mat3 {
    Mat3::from_cols_array_2d(&r).transpose()
}

impl From<Rotation> for Mat3 {
    /// The rotation matrix.
    #[inline]
    fn from(r: Rotation) -> Mat3 {
        r.to_matrix()
    }
}

impl From<Rotation> for Mat4 {
    /// The 4x4 homogeneous rotation matrix.
    #[inline]
    fn from(r: Rotation) -> Mat4 {
        r.to_mat4()
    }
}

impl TryFrom<Mat3> for Rotation {
    type Error = Error;
    /// As [`Rotation::from_matrix`].
    #[inline]
    fn try_from(m: Mat3) -> Result<Rotation, Error> {
        Rotation::from_matrix(m)
    }
}
