//! The Euler kernels: the quaternion of three half angles and the direct method of Bernardes &
//! Viollet (2022) from the quaternion back to the angles, for all 24 conventions, in scalars or
//! SIMD lanes. Derivation: `docs/derivations.md#quaternion-to-euler-angles`.

use super::{consts, params, Real};
use crate::simd::Lanes;
use crate::{Convention, EulerFrame};

/// `(tan(τ/2))²` for the threshold `τ`: the lock test is `|v|² ≤ (τ/2)²·|u|²`
/// (`tan(τ/2) = τ/2` to far below an ulp for `τ` this small).
const LOCK_RATIO_SQ: Real =
    (0.5 * params::GIMBAL_LOCK_THRESHOLD) * (0.5 * params::GIMBAL_LOCK_THRESHOLD);

/// How one convention maps onto the extrinsic form of the direct method.
#[derive(Clone, Copy)]
pub(crate) struct Layout {
    /// Quaternion component (0 = x, 1 = y, 2 = z) of the first extrinsic axis.
    i: usize,
    /// Component of the middle axis.
    j: usize,
    /// Component of the remaining axis (`3 − i − j`; the third axis of a Tait-Bryan sequence).
    k: usize,
    /// `(i, j, k)` is an odd permutation of `(x, y, z)`: `ε = −1`.
    odd: bool,
    /// Three distinct axes (else proper Euler, first axis repeated).
    tait_bryan: bool,
    /// Intrinsic: the named order is the reverse of the extrinsic computation order.
    intrinsic: bool,
}

/// The layout of `c`: intrinsic sequences are reversed into their extrinsic equivalent.
const fn layout(c: Convention) -> Layout {
    let a = c.axes();
    let intrinsic = matches!(c.frame, EulerFrame::Intrinsic);
    let (first, second, last) = if intrinsic {
        (a[2], a[1], a[0])
    } else {
        (a[0], a[1], a[2])
    };
    let i = first.index();
    let j = second.index();
    Layout {
        i,
        j,
        k: 3 - i - j,
        odd: j != (i + 1) % 3,
        tait_bryan: last.index() != i,
        intrinsic,
    }
}

/// The 24 layouts, indexed like [`Convention::ALL`].
const LAYOUTS: [Layout; 24] = {
    let mut t = [layout(Convention::ALL[0]); 24];
    let mut n = 0;
    while n < 24 {
        t[n] = layout(Convention::ALL[n]);
        n += 1;
    }
    t
};

/// The layout of `c`, from the table (a single load).
#[inline(always)]
pub(crate) fn layout_of(c: Convention) -> Layout {
    let index = c.sequence as usize
        + match c.frame {
            EulerFrame::Intrinsic => 0,
            EulerFrame::Extrinsic => 12,
        };
    LAYOUTS[index % 24]
}

/// `−x` if `negate`, else `x` (multiplication by `ε = ±1`, exactly).
#[inline(always)]
fn sign<L: Lanes>(negate: bool, x: L) -> L {
    if negate {
        -x
    } else {
        x
    }
}

/// The quaternion `[x, y, z, w]` of the convention with the given HALF angles (radians, named
/// order). Written once for scalars and SIMD lanes (`batch`).
///
/// Extrinsic `i j k` (Tait-Bryan) is `q = q_k(θ₃)·q_j(θ₂)·q_i(θ₁)`, whose components are
/// products of the half-angle sines and cosines `sₙ, cₙ`:
/// `w = c₁c₂c₃ + ε s₁s₂s₃`, `q_i = s₁c₂c₃ − ε c₁s₂s₃`, `q_j = c₁s₂c₃ + ε s₁c₂s₃`,
/// `q_k = c₁c₂s₃ − ε s₁s₂c₃`. Extrinsic `i j i` (proper) is `q = q_i(θ₃)·q_j(θ₂)·q_i(θ₁)`:
/// `w = c₂(c₁c₃ − s₁s₃)`, `q_i = c₂(c₁s₃ + s₁c₃)`, `q_j = s₂(c₁c₃ + s₁s₃)`,
/// `q_k = ε s₂(c₁s₃ − s₁c₃)`. Intrinsic sequences use the reversed axes and angles.
#[inline(always)]
pub(crate) fn quat_from_half_angles<L: Lanes<Elem = Real>>(l: Layout, half: [L; 3]) -> [L; 4] {
    quat_from_half_angles_checked(l, half).0
}

/// [`quat_from_half_angles`], and whether every half angle is finite.
#[inline(always)]
pub(crate) fn quat_from_half_angles_checked<L: Lanes<Elem = Real>>(
    l: Layout,
    half: [L; 3],
) -> ([L; 4], bool) {
    let [h1, h2, h3] = if l.intrinsic {
        [half[2], half[1], half[0]]
    } else {
        half
    };
    let ([(s1, c1), (s2, c2), (s3, c3)], finite) = L::sin_cos_3([h1, h2, h3]);
    let e = l.odd;
    let cc = c1 * c3;
    let ss = s1 * s3;
    let cs = c1 * s3;
    let sc = s1 * c3;
    let (w, qi, qj, qk) = if l.tait_bryan {
        (
            c2 * cc + sign(e, s2 * ss),
            c2 * sc - sign(e, s2 * cs),
            s2 * cc + sign(e, c2 * ss),
            c2 * cs - sign(e, s2 * sc),
        )
    } else {
        (
            c2 * (cc - ss),
            c2 * (cs + sc),
            s2 * (cc + ss),
            sign(e, s2 * (cs - sc)),
        )
    };
    let mut v = [w; 4];
    v[l.i & 3] = qi;
    v[l.j & 3] = qj;
    v[l.k & 3] = qk;
    v[3] = w;
    (v, finite)
}

/// The direct method of Bernardes & Viollet on the quaternion `[x, y, z, w]`: the
/// angles (radians, named order) and the gimbal-lock mask. Written once for scalars and SIMD
/// lanes (`batch`); the lock cases are selects, so every lane computes the same way.
#[inline(always)]
pub(crate) fn euler_from_quat<L: Lanes<Elem = Real>>(l: Layout, q: [L; 4]) -> ([L; 3], L::Mask) {
    let e = l.odd;
    let w = q[3];
    let xi = q[l.i & 3];
    let xj = q[l.j & 3];
    let xk = sign(e, q[l.k & 3]);
    // Step 1 of Bernardes & Viollet: permute (proper) or turn by 90° about j (Tait-Bryan).
    let (a, b, c, d) = if l.tait_bryan {
        (w - xj, xi + xk, w + xj, xk - xi)
    } else {
        (w, xi, xj, xk)
    };
    // |u|² and |v|² with u = a + ib, v = c + id.
    let nu = a * a + b * b;
    let nv = c * c + d * d;
    // Step 2: the middle angle, and whether it is within the threshold of a singularity
    // (θ₂' = 0 when v vanishes, θ₂' = π when u does).
    let ratio = L::splat(LOCK_RATIO_SQ);
    let at_zero = nv.le(ratio * nu);
    let at_pi = !at_zero & nu.le(ratio * nv);
    let lock = at_zero | at_pi;
    let uv = (nu * nv).sqrt();
    let two = L::splat(2.0);
    // The middle angle's atan2 arguments (its value is replaced at lock).
    let (my, mx) = if l.tait_bryan {
        (two * (w * xj - xi * xk), uv)
    } else {
        (two * uv, nu - nv)
    };
    // Step 3: first = arg(u v̄), third = arg(u v). At lock the negligible factor is replaced by
    // the other one (conjugated for extrinsic), so that the computation's third angle
    // (extrinsic) or first angle (intrinsic), which is the named third angle either way, is
    // exactly 0 and the other carries the whole free angle: arg(u²), arg(v̄²) or arg(v²).
    let extrinsic = !l.intrinsic;
    let (a, b, c, d) = (
        L::select(at_pi, c, a),
        L::select(at_pi, sign(extrinsic, d), b),
        L::select(at_zero, a, c),
        L::select(at_zero, sign(extrinsic, b), d),
    );
    let zero = L::splat(0.0);
    // first = atan2(b c − a d, a c + b d), third = atan2(±(a d + b c), a c − b d), the three
    // atan2 at once. `+ 0.0` turns a −0 into +0: in the results, and in the sines, whose zeros
    // can carry either sign (a Tait-Bryan `a = w − q_j` is +0 for `q` and `−q` alike while the
    // other factors flip), so that `atan2(±0, x < 0)` cannot give `−π` for `q` and `π` for `−q`.
    let [m, first, third] = L::atan2_3(
        [
            my,
            (b * c - a * d) + zero,
            sign(l.tait_bryan && e, a * d + b * c) + zero,
        ],
        [mx, a * c + b * d, a * c - b * d],
    );
    let (first, third) = (first + zero, third + zero);
    let middle = if l.tait_bryan {
        let pole = L::select(
            at_zero,
            L::splat(-consts::FRAC_PI_2),
            L::splat(consts::FRAC_PI_2),
        );
        L::select(lock, pole, m)
    } else {
        L::select(
            at_zero,
            L::splat(0.0),
            L::select(at_pi, L::splat(consts::PI), m),
        )
    };
    let angles = if l.intrinsic {
        [third, middle, first]
    } else {
        [first, middle, third]
    };
    (angles, lock)
}
