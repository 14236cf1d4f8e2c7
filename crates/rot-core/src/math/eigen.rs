//! The one symmetric 4x4 eigen solver of the crate, generic over `f32` and `f64`.
//!
//! Two quaternion problems reduce to "the eigenvector of the largest eigenvalue of a symmetric
//! 4x4 matrix": the nearest rotation to a matrix (Davenport's q-method, `repr/matrix.rs`) and the
//! chordal mean of rotations (`interp/mean.rs`). Both call [`top_eigenvector4`].

use crate::math::{self, Float};

/// At most this many cyclic Jacobi sweeps (4x4 symmetric matrices need 3 to 5; each sweep is six
/// plane rotations), so the loop always ends.
const MAX_SWEEPS: usize = 16;

/// One Jacobi plane rotation in the `(P, Q)` plane that zeroes `a[P][Q]` (Rutishauser's stable
/// form, Golub & Van Loan §8.5), applied to `a` and accumulated into `v`. The indices are
/// compile-time constants, so no access can be out of bounds. Returns whether it rotated.
#[inline(always)]
fn rotate<T: Float, const P: usize, const Q: usize>(
    a: &mut [[T; 4]; 4],
    v: &mut [[T; 4]; 4],
    negligible: T,
) -> bool {
    let apq = a[P][Q];
    if math::abs(apq) <= negligible {
        a[P][Q] = T::ZERO;
        a[Q][P] = T::ZERO;
        return false;
    }
    let two = T::ONE + T::ONE;
    let theta = (a[Q][Q] - a[P][P]) / (two * apq);
    // |θ| ≤ 2‖A‖ / (2·negligible) = 64/ε, so θ² + 1 cannot overflow.
    let t = math::copysign(T::ONE, theta) / (math::abs(theta) + math::sqrt(theta * theta + T::ONE));
    let c = T::ONE / math::sqrt(t * t + T::ONE);
    let s = t * c;
    let tau = s / (T::ONE + c);
    a[P][P] = a[P][P] - t * apq;
    a[Q][Q] = a[Q][Q] + t * apq;
    a[P][Q] = T::ZERO;
    a[Q][P] = T::ZERO;
    for r in 0..4 {
        if r != P && r != Q {
            let (g, h) = (a[r][P], a[r][Q]);
            a[r][P] = g - s * (h + g * tau);
            a[P][r] = a[r][P];
            a[r][Q] = h + s * (g - h * tau);
            a[Q][r] = a[r][Q];
        }
        let (g, h) = (v[r][P], v[r][Q]);
        v[r][P] = g - s * (h + g * tau);
        v[r][Q] = h + s * (g - h * tau);
    }
    true
}

/// The unit eigenvector of the largest eigenvalue of the symmetric matrix `a`, by the cyclic
/// Jacobi method (Golub & Van Loan, "Matrix Computations", §8.5), which is backward stable: the
/// eigenvector's error is about `ε·‖A‖/(λ₁ − λ₂)`, the conditioning of the problem itself.
///
/// Never panics and always stops (at most `MAX_SWEEPS` sweeps). Entries of order 1 are best;
/// a zero matrix gives the first basis vector. The sign of the result is arbitrary.
pub(crate) fn top_eigenvector4<T: Float>(mut a: [[T; 4]; 4]) -> [T; 4] {
    let mut v = [[T::ZERO; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = T::ONE;
    }
    let mut norm2 = T::ZERO;
    for row in &a {
        for &e in row {
            norm2 = norm2 + e * e;
        }
    }
    // An off-diagonal entry below this moves the top eigenvector by far less than rounding.
    let negligible = math::sqrt(norm2) * T::EPSILON * T::ONE_64TH;
    for _ in 0..MAX_SWEEPS {
        // `|` (not `||`): every rotation of the sweep runs.
        let rotated = rotate::<T, 0, 1>(&mut a, &mut v, negligible)
            | rotate::<T, 0, 2>(&mut a, &mut v, negligible)
            | rotate::<T, 0, 3>(&mut a, &mut v, negligible)
            | rotate::<T, 1, 2>(&mut a, &mut v, negligible)
            | rotate::<T, 1, 3>(&mut a, &mut v, negligible)
            | rotate::<T, 2, 3>(&mut a, &mut v, negligible);
        if !rotated {
            break;
        }
    }
    let mut q = [v[0][0], v[1][0], v[2][0], v[3][0]];
    let mut largest = a[0][0];
    for i in 1..4 {
        if a[i][i] > largest {
            largest = a[i][i];
            q = [v[0][i], v[1][i], v[2][i], v[3][i]];
        }
    }
    let n = math::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    q.map(|c| c / n)
}
