//! Rotation matrices: 3x3 and 4x4 homogeneous, the lecture's `Rx`, `Ry`, `Rz`, and the basis
//! matrix (rows `a, b, c` take `a, b, c` onto `x, y, z`).
//!
//! glam stores matrices column-major; `from_rows`/`to_rows` take and give row-major arrays, as
//! a matrix is written out (DESIGN.md).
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

use super::rotation::{dot4, normalize_robust};
use super::{Mat3, Mat4, Quat, Real, Rotation, Vec3, Vec4};
use crate::simd::{Elem, Lanes};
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

/// The determinant of `m` with each column scaled to unit length, in `f64`: the sign of
/// `det m`, and how far `m` is from singular whatever the lengths of its columns (no overflow
/// or underflow for any finite input; a zero column gives 0).
fn unit_column_det(m: Mat3) -> f64 {
    let unit = |v: Vec3| {
        let v = glam::DVec3::new(to_f64(v.x), to_f64(v.y), to_f64(v.z));
        let big = v.abs().max_element();
        if big == 0.0 {
            glam::DVec3::ZERO
        } else {
            (v / big).normalize()
        }
    };
    let (a, b, c) = (unit(m.x_axis), unit(m.y_axis), unit(m.z_axis));
    a.dot(b.cross(c))
}

/// The unnormalised Shepperd/Markley quaternion `[x, y, z, w]` of the matrix with row-major
/// entries `m` (see the module doc): the candidate built on the largest of `4w², 4x², 4y²,
/// 4z²`, which is at least 1 for a rotation matrix (the four sum to 4), with `w ≥ 0`.
///
/// Written once for scalars and SIMD lanes (`batch`): the four candidates are formed and the
/// pivot's is selected, with the same comparisons (and so the same choice, NaN included) as the
/// chain "w if the trace is largest, else x if `m00` is, else y if `m11 ≥ m22`, else z".
#[inline(always)]
pub(crate) fn pivot_quat<L: Lanes<Elem = Real>>(m: [L; 9]) -> [L; 4] {
    let [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m;
    let one = L::splat(1.0);
    let trace = m00 + m11 + m22;
    // 4w² = 1 + tr, 4x² = 1 + 2 m00 − tr, ...: the largest of them is the largest of
    // (tr, m00, m11, m22).
    let use_w = trace.ge(m00) & trace.ge(m11) & trace.ge(m22);
    let use_x = !use_w & m00.ge(m11) & m00.ge(m22);
    let use_y = !use_w & !use_x & m11.ge(m22);
    // 4w·(x, y, z, w), 4x·(x, y, z, w), 4y·(…), 4z·(…).
    let cw = || [m21 - m12, m02 - m20, m10 - m01, one + trace];
    let cx = || [one + m00 - m11 - m22, m01 + m10, m02 + m20, m21 - m12];
    let cy = || [m01 + m10, one - m00 + m11 - m22, m12 + m21, m02 - m20];
    let cz = || [m02 + m20, m12 + m21, one - m00 - m11 + m22, m10 - m01];
    let v = if L::LANES == 1 {
        // One lane: the plain scalar code of `pivot_quat_scalar` (the same arithmetic).
        let e = |x: L| x.lane(0);
        let v = pivot_quat_scalar([
            e(m00),
            e(m01),
            e(m02),
            e(m10),
            e(m11),
            e(m12),
            e(m20),
            e(m21),
            e(m22),
        ]);
        return [L::splat(v.x), L::splat(v.y), L::splat(v.z), L::splat(v.w)];
    } else {
        let (w, x, y, z) = (cw(), cx(), cy(), cz());
        let pick = |i: usize| {
            L::select(
                use_w,
                w[i],
                L::select(use_x, x[i], L::select(use_y, y[i], z[i])),
            )
        };
        [pick(0), pick(1), pick(2), pick(3)]
    };
    let flip = v[3].lt(L::splat(0.0));
    [
        v[0].neg_if(flip),
        v[1].neg_if(flip),
        v[2].neg_if(flip),
        v[3].neg_if(flip),
    ]
}

/// [`pivot_quat`] on one matrix, as plain scalar code: branches that form only the chosen
/// candidate, the same comparisons (NaN included) and the same sums, so the same result bit for
/// bit. Written out rather than instantiated from the lanes code: that form let LLVM pair two
/// entries into one 8-byte load across an 8-byte boundary, which a just-stored matrix cannot
/// forward (a store-forwarding stall that tripled the per-element time).
#[inline(always)]
fn pivot_quat_scalar(m: [Real; 9]) -> Vec4 {
    let [m00, m01, m02, m10, m11, m12, m20, m21, m22] = m;
    let trace = m00 + m11 + m22;
    let v = if trace >= m00 && trace >= m11 && trace >= m22 {
        Vec4::new(m21 - m12, m02 - m20, m10 - m01, 1.0 + trace)
    } else if m00 >= m11 && m00 >= m22 {
        Vec4::new(1.0 + m00 - m11 - m22, m01 + m10, m02 + m20, m21 - m12)
    } else if m11 >= m22 {
        Vec4::new(m01 + m10, 1.0 - m00 + m11 - m22, m12 + m21, m02 - m20)
    } else {
        Vec4::new(m02 + m20, m12 + m21, 1.0 - m00 - m11 + m22, m10 - m01)
    };
    if v.w < 0.0 {
        -v
    } else {
        v
    }
}

/// `v / |v|` for a pivot quaternion (`|v| ≥ 1` for a rotation matrix, so neither overflow nor
/// underflow for entries of moderate size).
///
/// One lane (the per-element API): four divisions, in one glam `Vec4` division; one reciprocal
/// and four products would add an ulp to `||q| − 1|` (1.8e-7 instead of 1.2e-7 in f32). SIMD
/// lanes (batch): the reciprocal, since four vector divisions would take most of the kernel's
/// time; `||q| − 1|` stays within the batch bound (`tests/batch.rs`).
#[inline(always)]
pub(crate) fn scale_to_unit<L: Lanes<Elem = Real>>(v: [L; 4]) -> [L; 4] {
    if L::LANES == 1 {
        let v = Vec4::new(v[0].lane(0), v[1].lane(0), v[2].lane(0), v[3].lane(0));
        let q = v / v.length();
        return [L::splat(q.x), L::splat(q.y), L::splat(q.z), L::splat(q.w)];
    }
    let inv = L::splat(1.0) / dot4(v, v).sqrt();
    [v[0] * inv, v[1] * inv, v[2] * inv, v[3] * inv]
}

/// The unit quaternion `[x, y, z, w]` (`w ≥ 0`) of the rotation matrix with row-major entries
/// `m`: [`pivot_quat`], then [`scale_to_unit`]. One source for `from_matrix_unchecked` and the
/// batch kernels.
#[inline(always)]
pub(crate) fn quat_of_rows<L: Lanes<Elem = Real>>(m: [L; 9]) -> [L; 4] {
    scale_to_unit(pivot_quat(m))
}

/// The row-major entries of the rotation matrix of the quaternion `[x, y, z, w]`, in the
/// homogeneous form `m00 = (w² + x² − y² − z²)/|q|²`, `m01 = 2(xy − wz)/|q|²`, ... with
/// `1/|q|²` taken to first order as `2 − |q|²` (exactly 1 for an exactly unit quaternion).
/// One source for [`Rotation::to_matrix`] and the batch kernels.
#[inline(always)]
pub(crate) fn rows_of_quat<L: Lanes<Elem = Real>>(q: [L; 4]) -> [L; 9] {
    let [x, y, z, w] = q;
    let (ww, xx, yy, zz) = (w * w, x * x, y * y, z * z);
    // 1/|q|² to first order: the stored quaternion is unit only to a few ulp, and this keeps
    // that error out of the matrix (exactly 1 for an exactly unit quaternion).
    let inv = L::splat(2.0) - dot4(q, q);
    let s = inv + inv;
    let (xy, xz, yz) = (x * y * s, x * z * s, y * z * s);
    let (wx, wy, wz) = (w * x * s, w * y * s, w * z * s);
    [
        ((ww + xx) - (yy + zz)) * inv,
        xy - wz,
        xz + wy,
        xy + wz,
        ((ww + yy) - (xx + zz)) * inv,
        yz - wx,
        xz - wy,
        yz + wx,
        ((ww + zz) - (xx + yy)) * inv,
    ]
}

/// [`rows_of_quat`] for one quaternion in 4-lane vectors (glam's `Vec4`, SIMD for `f32`):
/// the same operations on the same operands, hence the same bits, where the dot product is
/// summed pairwise as [`dot4`] sums it (`f32`). Returns `[m00, m11, m22, _]`,
/// `[m10, m02, m21, _]` and `[m01, m20, m12, _]`.
#[inline(always)]
fn parts_of_quat(q: Vec4) -> [Vec4; 3] {
    use glam::swizzles::*;
    let sq = q * q;
    // (x² + z²) + (y² + w²) in every lane.
    let pairs = sq + sq.zwxy();
    let inv = Vec4::splat(2.0) - (pairs + pairs.yxwz());
    let s = inv + inv;
    let u = (q.xxyw() * q.yzzw()) * s; // [xy, xz, yz]·s
    let v = ((q.wwww() * q) * s).zyxw(); // [wz, wy, wx]·s
    let diag = ((sq.wwww() + sq) - (sq.yxxw() + sq.zzyw())) * inv;
    [diag, u + v, u - v]
}

/// `M v` for the rotation matrix `M` of `r`, and whether it is finite ([`Rotation::rotate`]):
/// in `f32` from [`parts_of_quat`] without assembling `M`, as
/// `d∘v + (m₀₁, m₁₂, m₂₀)∘v.yzx + (m₀₂, m₁₀, m₂₁)∘v.zxy` (every partial sum two entries of one
/// row times the matching components of `v`, so within `|v|`); else as `to_matrix() * v`.
#[inline(always)]
pub(crate) fn matrix_times(r: Rotation, v: Vec3) -> (Vec3, bool) {
    if <Real as Elem>::DOT_PAIRWISE {
        use glam::swizzles::*;
        let [d, p, m] = parts_of_quat(Vec4::from(r.to_quat()));
        let v = v.extend(0.0);
        let s = (d * v + m.xzyw() * v.yzxw()) + p.yxzw() * v.zxyw();
        return (s.truncate(), s.is_finite());
    }
    let s = r.to_matrix() * v;
    (s, s.is_finite())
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
fn davenport_quat(m: Mat3) -> Vec4 {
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
    let [x, y, z, w] = crate::eigen::top_eigenvector4(a);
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
    /// The quaternion comes from the largest-pivot method of Shepperd and Markley (see the
    /// module documentation) followed by normalisation, so a matrix a hair off orthonormal (as
    /// typed with 7 digits, or accumulated in floating point) is accepted and gives a rotation
    /// within about `max |MᵀM − I|` radians of the nearest one. For matrices that have drifted
    /// further use [`Rotation::from_matrix_orthonormalize`]. The quaternion has `w ≥ 0`.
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
    /// NaN. [`Error::Singular`] for a singular `M`: the determinant of `M` with its columns
    /// scaled to unit length within 8ε of 0 (possible only with a tolerance of 1/3 or more:
    /// `MᵀM − I` of a singular `M` has the eigenvalue −1, so an entry of at least 1/3).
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
        // (Gershgorin), so `det M` is far from 0 and its sign is sure. Above, rounding can flip
        // the sign of a nearly singular determinant: the column-normalised one decides, and
        // within 8ε of 0 the matrix is singular.
        let det = if to_f64(tolerance) < 1.0 / 3.0 {
            to_f64(m.determinant())
        } else {
            unit_column_det(m)
        };
        if math::abs(det) <= 8.0 * to_f64(Real::EPSILON) {
            return Err(Error::Singular);
        }
        if det < 0.0 {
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
    /// Largest-pivot method of Shepperd and Markley (module documentation), then normalised;
    /// the quaternion has `w ≥ 0`. Finite input with entries of moderate size gives a unit
    /// quaternion (the pivot is at least 1), meaningless if `m` is not near a rotation; entries
    /// beyond about `√Real::MAX` or non-finite ones give NaN or zero components. Never panics.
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
        if det < 0.0 {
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
    pub fn from_rows(rows: [[Real; 3]; 3]) -> Result<Rotation, Error> {
        Rotation::from_matrix(mat3_from_rows(rows))
    }

    /// The rotation matrix, in the homogeneous form `m00 = (w² + x² − y² − z²)/|q|²`,
    /// `m01 = 2(xy − wz)/|q|²`, ... with `1/|q|²` taken to first order as `2 − |q|²` (exactly 1
    /// for an exactly unit quaternion), so the few-ulp norm error of a stored quaternion does
    /// not reach the matrix; the homogeneous diagonal also avoids the cancellation of
    /// `1 − 2(y² + z²)`. Measured: f32 entries within 1.7e-7 of the f64 matrix of the same
    /// rotation; `max |MᵀM − I|` at most 3.8e-7 (f32) and 8.9e-16 (f64). In `f32` the same
    /// operations run in the quaternion's own 4-lane vector (the batch kernels' results, bit
    /// for bit).
    #[inline]
    #[must_use]
    pub fn to_matrix(self) -> Mat3 {
        if <Real as Elem>::DOT_PAIRWISE {
            let [d, p, m] = parts_of_quat(Vec4::from(self.to_quat()));
            return Mat3::from_cols(
                Vec3::new(d.x, p.x, m.y),
                Vec3::new(m.x, d.y, p.z),
                Vec3::new(p.y, m.z, d.z),
            );
        }
        let r = rows_of_quat::<Real>(self.to_quat().to_array());
        Mat3::from_cols(
            Vec3::new(r[0], r[3], r[6]),
            Vec3::new(r[1], r[4], r[7]),
            Vec3::new(r[2], r[5], r[8]),
        )
    }

    /// The rotation matrix as row-major rows (`rows[i][j]` is row `i`, column `j`).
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
