//! Matrix kernels: the rotation matrix of a quaternion and the quaternion of a rotation matrix
//! (Shepperd's largest pivot in Markley's form), in scalars or SIMD lanes, and `M v` from the
//! matrix's parts. Derivation: `docs/derivations.md#rotation-matrix-of-a-quaternion`.

use super::quat::dot4;
use super::{Mat3, Quat, Real, Vec3, Vec4};
use crate::simd::{Elem, Lanes};

/// The unnormalised Shepperd/Markley quaternion `[x, y, z, w]` of the matrix with row-major
/// entries `m`: the candidate built on the largest of `4w², 4x², 4y²,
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
/// bit. Written out rather than instantiated from the lanes code, whose form lets LLVM pair two
/// entries into one 8-byte load across an 8-byte boundary, which a just-stored matrix cannot
/// forward (a store-forwarding stall).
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
/// and four products would add an ulp to `||q| − 1|` (a bound of 1.8e-7 where the divisions
/// keep 1.2e-7, f32). SIMD lanes (batch): the reciprocal and four products, since four vector
/// divisions would dominate the kernel's work; `||q| − 1|` stays within the batch bound
/// (`tests/batch.rs`).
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

/// `M v` for the rotation matrix `M` of the unit quaternion `q`, and whether it is finite
/// (`Rotation::rotate`): in `f32` from [`parts_of_quat`] without assembling `M`, as
/// `(d∘v + (m₀₁, m₁₂, m₂₀)∘v.yzx) + (m₀₂, m₁₀, m₂₁)∘v.zxy` (every partial sum two entries of
/// one row times the matching components of `v`, so within `|v|`); else as `to_matrix() * v`.
/// Derivation: `docs/derivations.md#rotating-a-vector-by-the-matrix`.
#[inline(always)]
pub(crate) fn matrix_times(q: Quat, v: Vec3) -> (Vec3, bool) {
    if <Real as Elem>::DOT_PAIRWISE {
        use glam::swizzles::*;
        let [d, p, m] = parts_of_quat(Vec4::from(q));
        let v = v.extend(0.0);
        let s = (d * v + m.xzyw() * v.yzxw()) + p.yxzw() * v.zxyw();
        return (s.truncate(), s.is_finite());
    }
    let s = matrix_of_quat(q) * v;
    (s, s.is_finite())
}

/// The matrix of [`rows_of_quat`] for one quaternion in 4-lane vectors (glam's `Vec4`, SIMD
/// for `f32`), assembled column-major: the operations of [`parts_of_quat`] on the same
/// operands, hence the same bits, with the off-diagonal products laid out so that the matrix
/// is stored as two 4-lane vectors (`[m00, m10, m20, m01]`, `[m11, m21, m02, m12]`) and `m22`.
///
/// With `u = [xy, xz, yz, xz]·s` and `v = [wz, wy, wx, −wy]·s`, `u + v` is
/// `[m10, m02, m21, m20]` and `u − v` is `[m01, m20, m12, m02]`; its `m02` is
/// `xz·s − (w·(−y))·s`, which is `xz·s + (w·y)·s` to the bit (negation is exact).
#[inline(always)]
fn cols_of_quat(q: Vec4) -> Mat3 {
    use glam::swizzles::*;
    let sq = q * q;
    // (x² + z²) + (y² + w²) in every lane, as `parts_of_quat` sums it.
    let pairs = sq + sq.zwxy();
    let inv = Vec4::splat(2.0) - (pairs + pairs.yxwz());
    let s = inv + inv;
    // [m00, m11, m22, _]
    let diag = ((sq.wwww() + sq) - (sq.yxxw() + sq.zzyw())) * inv;
    let u = (q.xxyx() * q.yzzz()) * s; // [xy, xz, yz, xz]·s
    let t = q.zyxy();
    let v = (q.wwww() * Vec4::new(t.x, t.y, t.z, -t.w)) * s; // [wz, wy, wx, −wy]·s
    let plus = u + v; // [m10, m02, m21, m20]
    let minus = u - v; // [m01, m20, m12, m02]
    let a = [diag.x, plus.x, minus.y, minus.x];
    let b = [diag.y, plus.z, minus.w, minus.z];
    Mat3::from_cols_array(&[a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], diag.z])
}

/// The rotation matrix of the unit quaternion `q` (`Rotation::to_matrix`): in `f32` by
/// [`cols_of_quat`] (glam's 4-lane vectors), else from [`rows_of_quat`]; the same bits either
/// way.
#[inline(always)]
pub(crate) fn matrix_of_quat(q: Quat) -> Mat3 {
    if <Real as Elem>::DOT_PAIRWISE {
        return cols_of_quat(Vec4::from(q));
    }
    let r = rows_of_quat::<Real>(q.to_array());
    Mat3::from_cols(
        Vec3::new(r[0], r[3], r[6]),
        Vec3::new(r[1], r[4], r[7]),
        Vec3::new(r[2], r[5], r[8]),
    )
}
