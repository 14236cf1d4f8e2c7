//! Euler angles in all 24 conventions, converted directly from the quaternion.
//!
//! quaternion → Euler follows Bernardes & Viollet (2022), "Quaternion to Euler angles
//! conversion: A direct, general and computationally efficient method", PLoS ONE 17(11)
//! e0276302. Their method is stated for extrinsic sequences; intrinsic sequences are handled as
//! scipy does, by reversing the axis order and swapping the first and third angles (intrinsic
//! `XYZ` with `[a, b, c]` is extrinsic `zyx` with `[c, b, a]`).
//!
//! # How the direct method works here
//!
//! For an extrinsic sequence with axes `i, j` (and `k`, the remaining axis, `ε = ±1` the parity
//! of the permutation `(i, j, k)`), the quaternion components are permuted into
//! `(a, b, c, d) = (w, q_i, q_j, ε q_k)` for a proper sequence (`i j i`), or
//! `(w − q_j, q_i + ε q_k, w + q_j, ε q_k − q_i)` for a Tait-Bryan one (`i j k`; this is the
//! quaternion turned by 90° about `j`, scaled by `√2`). Then, with `u = a + ib`, `v = c + id`:
//! `|u| = cos(θ₂'/2)`, `|v| = sin(θ₂'/2)`, `arg u = (θ₁ + θ₃)/2`, `arg v = (θ₃ − θ₁)/2`, where
//! `θ₂' = θ₂` (proper) or `θ₂ + π/2` (Tait-Bryan, whose third angle also picks up `ε`).
//!
//! This implementation evaluates those relations without any cancellation that costs accuracy:
//!
//! * the middle angle is `atan2(2|u||v|, |u|² − |v|²)` (proper) or
//!   `atan2(2(w q_j − ε q_i q_k), |u||v|)` (Tait-Bryan; the sine is the lecture's
//!   `2(s q₂ − q₁ q₃)` for `ZYX`). Both equal the paper's `2·atan2(|v|, |u|)` (minus `π/2`), but
//!   need one square root instead of two, and a tiny Tait-Bryan middle angle keeps its relative
//!   accuracy instead of being the difference of two numbers near `π/2`;
//! * the first and third angles are `arg(u·v̄)` and `arg(u·v)`, one `atan2` each, already in
//!   `[−π, π]` (no wrapping of `arg u ∓ arg v`).
//!
//! Near gimbal lock `w ≈ ±q_j` and `q_i ≈ ∓ε q_k`, so the Tait-Bryan sums and differences are
//! exact (Sterbenz), and the angles are as accurate as the stored quaternion allows. The lock
//! test compares `|v|` with `|u|` (the distance `2·atan2(|v|, |u|)` of `θ₂'` from 0, or
//! `2·atan2(|u|, |v|)` from `π`) against [`EulerAngles::GIMBAL_LOCK_THRESHOLD`], squared, so it
//! costs no trigonometry and no square root.

use super::{consts, params, Quat, Real, Rotation};
use crate::simd::Lanes;
use crate::{Convention, Error, Frame};

/// Euler angles as returned by [`Rotation::to_euler`]: canonical angles and the gimbal flag.
///
/// Canonical: first and third angle in `[−π, π]`; the middle one in `[−π/2, π/2]`
/// (Tait-Bryan) or `[0, π]` (proper Euler). At gimbal lock the third angle is 0, the middle
/// one is exactly at the singularity (`±π/2`, or `0` / `π`) and the first carries the whole
/// free angle, so that the angles still reproduce the rotation.
///
/// ```
/// use rot_core::{Convention, Rotation};
/// let c: Convention = "ZYX".parse().unwrap();
/// let r = Rotation::from_euler(c, [0.3, 0.2, 0.1]).unwrap();
/// let e = r.to_euler(c);
/// assert!(!e.gimbal_lock);
/// assert!((e.angles[0] - 0.3).abs() < 1e-6);
/// assert!((e.angles[1] - 0.2).abs() < 1e-6);
/// assert!((e.angles[2] - 0.1).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles {
    /// The three angles (radians), in the order the convention names its axes.
    pub angles: [Real; 3],
    /// True if the middle angle is at the singularity, where only the sum (or difference) of
    /// the first and third angles is defined.
    pub gimbal_lock: bool,
}

impl EulerAngles {
    /// How close (radians) the middle angle must be to its singularity (`±π/2` Tait-Bryan,
    /// `0` or `π` proper) for [`Rotation::to_euler`] to report gimbal lock: a few ulp of 1
    /// (`4·ε`: `4.8e-7` in `f32`, `8.9e-16` in `f64`).
    ///
    /// Below it the first and third angles cannot be told apart at working precision, and
    /// setting the third one to 0 changes the rotation by at most this angle. Above it they
    /// are separated, and the returned angles rebuild the rotation to working precision.
    pub const GIMBAL_LOCK_THRESHOLD: Real = params::GIMBAL_LOCK_THRESHOLD;
}

/// `(tan(τ/2))²` for the threshold `τ`: the lock test is `|v|² ≤ (τ/2)²·|u|²`
/// (`tan(τ/2) = τ/2` to far below an ulp for `τ` this small).
const LOCK_RATIO_SQ: Real =
    (0.5 * params::GIMBAL_LOCK_THRESHOLD) * (0.5 * params::GIMBAL_LOCK_THRESHOLD);

/// Radians per degree, correctly rounded (`PI / 180.0` in `f32` arithmetic is not).
#[allow(clippy::excessive_precision)]
const RAD_PER_DEG: Real = 0.017_453_292_519_943_295_769_236_907_684_886_13;
/// Degrees per radian, correctly rounded (`180.0 / PI` in `f32` arithmetic is 1 ulp low, which
/// would turn `π` into `179.99998°`); with it `PI` maps to exactly `180` and `FRAC_PI_2` to `90`.
#[allow(clippy::excessive_precision)]
const DEG_PER_RAD: Real = 57.295_779_513_082_320_876_798_154_814_105_17;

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
    let intrinsic = matches!(c.frame, Frame::Intrinsic);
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
            Frame::Intrinsic => 0,
            Frame::Extrinsic => 12,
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

/// The direct method (see the module documentation) on the quaternion `[x, y, z, w]`: the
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

/// `Err(NonFinite)` unless all three angles are finite.
#[inline(always)]
fn check_finite(angles: [Real; 3]) -> Result<(), Error> {
    if angles[0].is_finite() && angles[1].is_finite() && angles[2].is_finite() {
        Ok(())
    } else {
        Err(Error::NonFinite)
    }
}

impl Rotation {
    /// The rotation with these Euler angles (radians, in the order the axes are named).
    ///
    /// Intrinsic `XYZ` with `[a, b, c]` is `Rx(a)·Ry(b)·Rz(c)` (`q = q_x(a)·q_y(b)·q_z(c)`);
    /// extrinsic `xyz` is `Rz(c)·Ry(b)·Rx(a)`. The quaternion is formed directly from products
    /// of the half-angle sines and cosines (no quaternion products): unit to a few ulp.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an angle is NaN or infinite.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Convention, Rotation};
    /// use core::f32::consts::FRAC_PI_2;
    /// let c: Convention = "XYZ".parse().unwrap();
    /// let r = Rotation::from_euler(c, [0.0, FRAC_PI_2, 0.0]).unwrap();
    /// assert!((r * Vec3::Z - Vec3::X).length() < 1e-6); // Ry(90°) takes +z to +x
    /// assert!(Rotation::from_euler(c, [f32::NAN, 0.0, 0.0]).is_err());
    /// ```
    #[inline]
    pub fn from_euler(convention: Convention, angles: [Real; 3]) -> Result<Rotation, Error> {
        check_finite(angles)?;
        Ok(Rotation::from_euler_unchecked(convention, angles))
    }

    /// As [`Rotation::from_euler`], angles in degrees.
    ///
    /// # Errors
    /// As [`Rotation::from_euler`].
    #[inline]
    pub fn from_euler_degrees(
        convention: Convention,
        angles: [Real; 3],
    ) -> Result<Rotation, Error> {
        check_finite(angles)?;
        let h = 0.5 * RAD_PER_DEG;
        let q = quat_from_half_angles::<Real>(
            layout_of(convention),
            [angles[0] * h, angles[1] * h, angles[2] * h],
        );
        Ok(Rotation::from_quat_unchecked(Quat::from_array(q)))
    }

    /// As [`Rotation::from_euler`], unchecked: non-finite angles give a non-finite quaternion.
    #[inline]
    #[must_use]
    pub fn from_euler_unchecked(convention: Convention, angles: [Real; 3]) -> Rotation {
        let q = quat_from_half_angles::<Real>(
            layout_of(convention),
            [0.5 * angles[0], 0.5 * angles[1], 0.5 * angles[2]],
        );
        Rotation::from_quat_unchecked(Quat::from_array(q))
    }

    /// The canonical Euler angles of this rotation in `convention`, and whether it is
    /// gimbal-locked.
    ///
    /// Direct method of Bernardes & Viollet (2022) for all 24 conventions (intrinsic ones by
    /// reversing the axes, as scipy does); see the module documentation for the formulas.
    /// `q` and `−q` give identical angles. Gimbal lock is reported only when the middle angle
    /// is within [`EulerAngles::GIMBAL_LOCK_THRESHOLD`] of its singularity; then the third
    /// angle is 0, the middle one exactly singular, the first carries the free angle.
    ///
    /// Accuracy (measured by `tests/euler.rs`, angle between the input rotation and the one
    /// rebuilt with [`Rotation::from_euler`], including the rebuild's own rounding, over all
    /// 24 conventions, random rotations and dense sweeps from `1e-9` to `1e-3` rad of lock):
    /// at most `5.9e-7` rad in `f32`, `1.0e-15` rad in `f64`. At lock the extra error of setting
    /// the third angle to 0 is at most the distance from the singularity, below the threshold.
    ///
    /// The method is scale-invariant, so even a non-unit quaternion (via
    /// [`Rotation::from_quat_unchecked`]) gets the angles of its direction. Cost: one square
    /// root and three `atan2`, no other branch than the convention's layout and the lock test.
    ///
    /// ```
    /// use rot_core::{Convention, Rotation};
    /// use core::f32::consts::FRAC_PI_2;
    /// let ypr = Convention::YAW_PITCH_ROLL;
    /// let r = Rotation::from_euler(ypr, [0.5, FRAC_PI_2, 0.25]).unwrap();
    /// let e = r.to_euler(ypr);
    /// assert!(e.gimbal_lock);
    /// assert_eq!(e.angles[2], 0.0); // third angle 0, the first carries yaw − roll
    /// assert!((e.angles[0] - 0.25).abs() < 1e-6);
    /// assert!(Rotation::from_euler(ypr, e.angles).unwrap().approx_eq(r, 1e-6));
    /// ```
    // Always inlined: with the convention a constant at the call site (the usual case) its
    // layout folds away (no table load, no branches on it, no indexed lane reads): per call
    // 15–20 ns instead of 23–26 ns (f32, `scalar/quat_to_euler_zyx`).
    #[inline(always)]
    #[must_use]
    pub fn to_euler(self, convention: Convention) -> EulerAngles {
        let (angles, gimbal_lock) =
            euler_from_quat::<Real>(layout_of(convention), self.to_quat().to_array());
        EulerAngles {
            angles,
            gimbal_lock,
        }
    }

    /// As [`Rotation::to_euler`], angles in degrees (first and third in `[−180, 180]`, middle
    /// in `[−90, 90]` or `[0, 180]`).
    #[inline]
    #[must_use]
    pub fn to_euler_degrees(self, convention: Convention) -> EulerAngles {
        let r = self.to_euler(convention);
        let [a, b, c] = r.angles;
        // PI·DEG_PER_RAD rounds to exactly 180 (FRAC_PI_2 to 90) in both precisions, and the
        // product is monotonic, so the ranges stay canonical.
        EulerAngles {
            angles: [a * DEG_PER_RAD, b * DEG_PER_RAD, c * DEG_PER_RAD],
            gimbal_lock: r.gimbal_lock,
        }
    }

    /// Yaw (about z), pitch (about the new y), roll (about the newest x): intrinsic `ZYX`,
    /// `q = q_yaw · q_pitch · q_roll`.
    ///
    /// # Errors
    /// As [`Rotation::from_euler`].
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let r = Rotation::from_yaw_pitch_roll(0.3, 0.2, 0.1).unwrap();
    /// let q = Rotation::from_rotation_z(0.3) * Rotation::from_rotation_y(0.2)
    ///     * Rotation::from_rotation_x(0.1);
    /// assert!(r.approx_eq(q, 1e-6));
    /// ```
    #[inline]
    pub fn from_yaw_pitch_roll(yaw: Real, pitch: Real, roll: Real) -> Result<Rotation, Error> {
        Rotation::from_euler(Convention::YAW_PITCH_ROLL, [yaw, pitch, roll])
    }

    /// `[yaw, pitch, roll]` (intrinsic `ZYX`) and the gimbal flag (pitch at ±90°).
    #[inline]
    #[must_use]
    pub fn to_yaw_pitch_roll(self) -> EulerAngles {
        self.to_euler(Convention::YAW_PITCH_ROLL)
    }
}
