//! The batch kernels with the check of their quaternion inputs fused into the same pass, for
//! this precision: see [`crate::batch::fused`].

use core::cell::Cell;

use super::engine::{Batch, CountFlags, Map2, Work1, Work2};
use super::kernels::angle::{DEG_PER_RAD, HALF_RAD_PER_DEG};
use super::kernels::euler::layout_of;
use super::kernels::quat::unit_lanes;
use super::ops::{QuatMul, QuatToEuler, QuatToMat3, Slerp};
use super::records::{records, same_records, Records};
use super::Real;
use crate::simd::{all_lanes, run, Backend, Kernel, Lanes, Rec1, Rec2};
use crate::{Convention, Error};

/// A one-input operation's work on quaternions, its flags replaced by those of the inputs
/// that pass `from_quat`'s rule.
#[derive(Clone, Copy)]
struct Checked1<W>(W);

impl<W: Work1<4, KO>, const KO: usize> Work1<4, KO> for Checked1<W> {
    const PAD: [Real; 4] = W::PAD;
}

impl<W: Rec1<Real, 4, KO>, const KO: usize> Rec1<Real, 4, KO> for Checked1<W> {
    #[inline(always)]
    fn call<L: Lanes<Elem = Real>>(&self, q: [L; 4]) -> ([L; KO], u32) {
        (self.0.call(q).0, L::bitmask(unit_lanes(q)))
    }
}

/// A two-input operation's work on quaternions, and whether its inputs pass the rule.
struct Checked2<W> {
    work: W,
    /// The AND of the bit masks of the lanes whose inputs pass, so far.
    good: Cell<u32>,
}

impl<W: Rec2<Real, 4, 4, 4>> Rec2<Real, 4, 4, 4> for Checked2<W> {
    #[inline(always)]
    fn call<L: Lanes<Elem = Real>>(&self, a: [L; 4], b: [L; 4]) -> [L; 4] {
        let ok = L::bitmask(unit_lanes(a) & unit_lanes(b));
        self.good.set(self.good.get() & ok);
        self.work.call(a, b)
    }
}

/// The kernel of a checked two-input operation: true if every input passes.
struct Pairs<'a, W>(Map2<'a, W, 4, 4, 4>);

impl<W: Work2<4, 4, 4>> Kernel<Real> for Pairs<'_, W> {
    type Output = bool;
    #[inline(always)]
    fn run<L: Lanes<Elem = Real>>(self) -> bool {
        let m = self.0;
        let work = Checked2 {
            work: m.work,
            good: Cell::new(u32::MAX),
        };
        // The padded lanes of a partial last vector hold the identity: unit.
        crate::simd::map2::<L, 4, 4, 4>(m.a, m.b, m.dst, W::PAD, &work);
        work.good.get() & all_lanes::<L>() == all_lanes::<L>()
    }
}

/// `work` over the pairs of quaternions of `a` and `b`, checked.
fn pairs<W: Work2<4, 4, 4>>(
    work: W,
    a: &[Real],
    b: &[Real],
    dst: &mut [Real],
) -> Result<bool, Error> {
    same_records::<_, _, _, 4, 4, 4>(a, b, dst)?;
    let m = Map2 { work, a, b, dst };
    Ok(run(Backend::best(), Pairs(m)))
}

/// `work` over the quaternions of `q`, checked: true if every one passes.
fn singles<W: Work1<4, KO>, const KO: usize>(
    work: W,
    q: &[Real],
    out: &mut [Real],
) -> Result<bool, Error>
where
    Real: Records<KO>,
{
    let n = records::<4, Real>(q)?;
    Ok(Batch::best().map1(Checked1(work), q, out, CountFlags)? == n)
}

/// The products `a[i] · b[i]` (as `batch::quat_mul`), checked in the same pass.
///
/// # Errors
/// [`Error::LengthMismatch`] unless `b` and `out` are as long as `a`, a multiple of 4.
pub fn quat_mul(a: &[Real], b: &[Real], out: &mut [Real]) -> Result<bool, Error> {
    pairs(QuatMul {}, a, b, out)
}

/// Short-way slerp from `a[i]` to `b[i]` at `t` (as `batch::slerp`), checked in the same pass;
/// `Ok(false)` also for `t` outside `[0, 1]` (where `batch::slerp` runs per element).
///
/// # Errors
/// As [`quat_mul`].
pub fn slerp(a: &[Real], b: &[Real], t: Real, out: &mut [Real]) -> Result<bool, Error> {
    if !(0.0..=1.0).contains(&t) {
        // Checked first, as the other kernels do, before answering.
        same_records::<_, _, _, 4, 4, 4>(a, b, out)?;
        return Ok(false);
    }
    pairs(Slerp { t }, a, b, out)
}

/// The rotation matrices of the quaternions `q` (as `batch::quat_to_mat3` on flat slices, or
/// `batch::quat_to_mat3_colmajor` with `col_major`), checked in the same pass.
///
/// # Errors
/// [`Error::LengthMismatch`] unless `q` holds 4 numbers per quaternion and `out` 9 per
/// quaternion.
pub fn quat_to_mat3(q: &[Real], out: &mut [Real], col_major: bool) -> Result<bool, Error> {
    singles::<_, 9>(QuatToMat3 { col: col_major }, q, out)
}

/// The canonical Euler angles of the quaternions `q` in `convention` (as `batch::quat_to_euler`
/// on flat slices, or `batch::quat_to_euler_degrees` with `degrees`), checked in the same pass.
///
/// # Errors
/// [`Error::LengthMismatch`] unless `q` holds 4 numbers per quaternion and `out` 3 per
/// quaternion.
pub fn quat_to_euler(
    convention: Convention,
    q: &[Real],
    out: &mut [Real],
    degrees: bool,
) -> Result<bool, Error> {
    let scale = if degrees { DEG_PER_RAD } else { 1.0 };
    let work = QuatToEuler {
        l: layout_of(convention),
        scale,
    };
    singles::<_, 3>(work, q, out)
}

/// The quaternions of Euler angles (radians, or degrees with `degrees`; as
/// `batch::euler_to_quat` and `batch::euler_degrees_to_quat` on flat slices), with the check
/// that every angle is finite in the same pass. Here `Ok(false)` means that some angle is not
/// finite: `out` then holds the unchecked kernel's quaternions, non-finite for those records.
///
/// ```
/// use rot_core::{batch::fused, Convention};
/// let mut q = [0.0f32; 4];
/// let c = Convention::YAW_PITCH_ROLL;
/// assert!(fused::f32::euler_to_quat(c, &[90.0, 0.0, 0.0], &mut q, true)?);
/// assert!((q[2] - 0.5f32.sqrt()).abs() < 1e-6);
/// assert!(!fused::f32::euler_to_quat(c, &[f32::NAN, 0.0, 0.0], &mut q, false)?);
/// # Ok::<(), rot_core::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`] unless `angles` holds 3 numbers per rotation and `out` 4 per
/// rotation.
pub fn euler_to_quat(
    convention: Convention,
    angles: &[Real],
    out: &mut [Real],
    degrees: bool,
) -> Result<bool, Error> {
    let scale = if degrees { HALF_RAD_PER_DEG } else { 0.5 };
    Batch::best().euler_to_quat_finite(convention, angles, out, scale)
}

/// The check alone, for kernels without a fused form.
struct AllUnit<'a> {
    q: &'a [Real],
    scalar_first: bool,
}
impl AllUnit<'_> {
    /// The bit mask of the lanes whose quaternion passes, read as `[x, y, z, w]`.
    #[inline(always)]
    fn passing<L: Lanes<Elem = Real>>(&self, v: [L; 4]) -> u32 {
        let v = if self.scalar_first {
            [v[1], v[2], v[3], v[0]]
        } else {
            v
        };
        L::bitmask(unit_lanes(v))
    }
}
impl Kernel<Real> for AllUnit<'_> {
    type Output = bool;
    #[inline(always)]
    fn run<L: Lanes<Elem = Real>>(self) -> bool {
        let n = L::LANES;
        let mut good = all_lanes::<L>();
        let mut blocks = self.q.chunks_exact(4 * n);
        for c in &mut blocks {
            good &= self.passing(L::load_aos::<4>(c));
        }
        // The last, partial vector padded with (½, ½, ½, ½): unit in any order.
        let rest = blocks.remainder();
        if !rest.is_empty() {
            let mut buf = [0.5; 4 * 16];
            for (b, x) in buf.iter_mut().zip(rest) {
                *b = *x;
            }
            good &= self.passing(L::load_aos::<4>(&buf[..(4 * n).min(buf.len())]));
        }
        good == all_lanes::<L>()
    }
}

/// Whether every quaternion of `q` passes `from_quat`'s rule (the check of the
/// kernels above, without a kernel): `q` holds `[x, y, z, w]` per quaternion, or
/// `[w, x, y, z]` with `scalar_first` (judged as the `[x, y, z, w]` it becomes).
///
/// ```
/// use rot_core::batch::fused;
/// assert!(fused::f32::all_unit(&[0.0, 0.0, 0.6, 0.8], false)?);
/// assert!(!fused::f32::all_unit(&[0.0, 0.0, 0.0, 2.0], false)?);
/// assert!(fused::f64::all_unit(&[1.0, 0.0, 0.0, 0.0], true)?);
/// # Ok::<(), rot_core::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`] unless `q` holds 4 numbers per quaternion.
pub fn all_unit(q: &[Real], scalar_first: bool) -> Result<bool, Error> {
    records::<4, Real>(q)?;
    Ok(run(Backend::best(), AllUnit { q, scalar_first }))
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::super as batch;
    use super::super::super::{Quat, Rotation};
    use super::*;
    use std::vec;

    /// Unit quaternions of many rotations, and some that fail the rule.
    fn inputs(n: usize, bad_at: Option<(usize, [Real; 4])>) -> std::vec::Vec<Real> {
        let mut v = std::vec::Vec::new();
        for i in 0..n {
            let f = i as Real;
            let r = Rotation::from_quat(Quat::from_xyzw(
                (0.37 * f).sin(),
                (0.11 * f + 1.0).cos(),
                (0.23 * f).sin() - 0.2,
                0.5,
            ))
            .unwrap();
            v.extend_from_slice(&r.to_xyzw());
        }
        if let Some((i, q)) = bad_at {
            v[4 * i..4 * i + 4].copy_from_slice(&q);
        }
        v
    }

    #[test]
    fn unit_inputs_give_the_plain_kernels_results_bit_for_bit() {
        for n in [0, 1, 3, 4, 7, 64, 1001] {
            let (a, b) = (inputs(n, None), inputs(n + 5, None)[20..].to_vec());
            let (mut f, mut p) = (vec![0.0; 4 * n], vec![0.0; 4 * n]);
            assert!(quat_mul(&a, &b, &mut f).unwrap());
            batch::quat_mul(&a, &b, &mut p).unwrap();
            assert_eq!(f, p);
            for t in [0.0, 0.3, 1.0] {
                assert!(slerp(&a, &b, t, &mut f).unwrap());
                batch::slerp(&a, &b, t, &mut p).unwrap();
                assert_eq!(f, p);
            }
            let (mut f, mut p) = (vec![0.0; 9 * n], vec![0.0; 9 * n]);
            assert!(quat_to_mat3(&a, &mut f, false).unwrap());
            batch::quat_to_mat3(&a, &mut p).unwrap();
            assert_eq!(f, p);
            assert!(quat_to_mat3(&a, &mut f, true).unwrap());
            batch::quat_to_mat3_colmajor(&a, &mut p).unwrap();
            assert_eq!(f, p);
            // Within [−π, π] (the wide polynomials) and, every fifth, beyond.
            let angles: std::vec::Vec<Real> = (0..3 * n)
                .map(|i| (i as Real * 0.77).sin() * if i % 5 == 0 { 9.0 } else { 3.0 })
                .collect();
            let (mut f, mut p) = (vec![0.0; 4 * n], vec![0.0; 4 * n]);
            for c in Convention::ALL {
                assert!(euler_to_quat(c, &angles, &mut f, false).unwrap());
                batch::euler_to_quat(c, &angles, &mut p).unwrap();
                assert_eq!(f, p);
                assert!(euler_to_quat(c, &angles, &mut f, true).unwrap());
                batch::euler_degrees_to_quat(c, &angles, &mut p).unwrap();
                assert_eq!(f, p);
            }
            let (mut f, mut p) = (vec![0.0; 3 * n], vec![0.0; 3 * n]);
            for c in Convention::ALL {
                assert!(quat_to_euler(c, &a, &mut f, false).unwrap());
                batch::quat_to_euler(c, &a, &mut p).unwrap();
                assert_eq!(f, p);
                assert!(quat_to_euler(c, &a, &mut f, true).unwrap());
                batch::quat_to_euler_degrees(c, &a, &mut p).unwrap();
                assert_eq!(f, p);
            }
        }
    }

    #[test]
    fn any_quaternion_off_the_rule_anywhere_is_reported() {
        let off = 1.0 + 8.0 * Real::EPSILON;
        let bad: [[Real; 4]; 5] = [
            [0.0; 4],
            [0.0, 0.0, 0.0, Real::NAN],
            [Real::INFINITY, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, off],
            [0.0, 0.0, 0.0, 2.0],
        ];
        for n in [1, 5, 8, 33] {
            for at in [0, n / 2, n - 1] {
                for q in bad {
                    let (a, b) = (inputs(n, Some((at, q))), inputs(n, None));
                    let mut o = vec![0.0; 4 * n];
                    assert!(!quat_mul(&a, &b, &mut o).unwrap());
                    assert!(!quat_mul(&b, &a, &mut o).unwrap());
                    assert!(!slerp(&a, &b, 0.5, &mut o).unwrap());
                    assert!(!slerp(&b, &a, 0.5, &mut o).unwrap());
                    let mut m = vec![0.0; 9 * n];
                    assert!(!quat_to_mat3(&a, &mut m, true).unwrap());
                    let mut e = vec![0.0; 3 * n];
                    let c = Convention::YAW_PITCH_ROLL;
                    assert!(!quat_to_euler(c, &a, &mut e, false).unwrap());
                }
            }
        }
        // A non-finite angle anywhere, in a vector of small angles or of large ones.
        for n in [1, 5, 8, 33] {
            for at in [0, n / 2, 3 * n - 1] {
                for bad in [Real::NAN, Real::INFINITY, -Real::INFINITY] {
                    for big in [0.1, 7.0] {
                        let mut e: std::vec::Vec<Real> =
                            (0..3 * n).map(|i| big * (i as Real).cos()).collect();
                        e[at] = bad;
                        let mut q = vec![0.0; 4 * n];
                        let c = Convention::YAW_PITCH_ROLL;
                        assert!(!euler_to_quat(c, &e, &mut q, false).unwrap());
                    }
                }
            }
        }
        assert!(
            euler_to_quat(Convention::YAW_PITCH_ROLL, &[0.0; 6], &mut [0.0; 7], false).is_err()
        );
        // Unit to the rule (4ε) passes.
        let near = [0.0, 0.0, 0.0, 1.0 + Real::EPSILON];
        let (a, b) = (inputs(5, Some((2, near))), inputs(5, None));
        assert!(quat_mul(&a, &b, &mut [0.0; 20]).unwrap());
        let c = Convention::YAW_PITCH_ROLL;
        assert!(quat_to_euler(c, &a, &mut [0.0; 15], true).unwrap());
        assert!(quat_to_euler(c, &a, &mut [0.0; 14], true).is_err());
    }

    #[test]
    fn all_unit_finds_a_bad_quaternion_anywhere_in_either_order() {
        let bad = [[0.0, 0.0, 0.0, 2.0], [0.0; 4], [Real::NAN, 0.0, 0.0, 1.0]];
        for n in [1, 3, 16, 17, 33, 100] {
            let q = inputs(n, None);
            let wxyz: std::vec::Vec<Real> = q
                .chunks_exact(4)
                .flat_map(|c| [c[3], c[0], c[1], c[2]])
                .collect();
            assert!(all_unit(&q, false).unwrap(), "{n}");
            assert!(all_unit(&wxyz, true).unwrap(), "{n}");
            for i in [0, n / 2, n - 1] {
                for b in bad {
                    assert!(
                        !all_unit(&inputs(n, Some((i, b))), false).unwrap(),
                        "{n} {i}"
                    );
                }
            }
        }
        assert!(all_unit(&[], false).unwrap());
    }

    #[test]
    fn the_check_is_from_quats_rule_at_its_boundary() {
        use super::super::super::Vec4;
        let one = [0.0, 0.0, 0.0, 1.0];
        let mut seen = [0usize; 2];
        for (i, q) in inputs(200, None).chunks_exact(4).enumerate() {
            for k in -14i32..=14 {
                let s = 1.0 + (k as Real) * Real::EPSILON / 4.0;
                let q: std::vec::Vec<Real> = q.iter().map(|c| c * s).collect();
                let n2 = Vec4::from_slice(&q).length_squared();
                let rule = (n2 - 1.0).abs() <= 4.0 * Real::EPSILON;
                seen[usize::from(rule)] += 1;
                let mut o = [0.0; 4];
                assert_eq!(quat_mul(&q, &one, &mut o).unwrap(), rule, "{i} {k}");
                assert_eq!(slerp(&one, &q, 0.5, &mut o).unwrap(), rule, "{i} {k}");
                let mut m = [0.0; 9];
                assert_eq!(quat_to_mat3(&q, &mut m, false).unwrap(), rule, "{i} {k}");
                assert_eq!(all_unit(&q, false).unwrap(), rule, "{i} {k}");
                let wxyz = [q[3], q[0], q[1], q[2]];
                assert_eq!(all_unit(&wxyz, true).unwrap(), rule, "{i} {k}");
            }
        }
        // Both sides of the boundary were tried.
        assert!(seen[0] > 100 && seen[1] > 100, "{seen:?}");
    }

    #[test]
    fn lengths_that_do_not_fit_are_errors_and_t_out_of_range_is_declined() {
        let (a, b) = (inputs(3, None), inputs(2, None));
        let mismatch = |r: Result<bool, Error>| {
            assert!(matches!(r, Err(Error::LengthMismatch { .. })), "{r:?}");
        };
        mismatch(quat_mul(&a, &b, &mut [0.0; 12]));
        mismatch(quat_mul(&a, &a, &mut [0.0; 8]));
        mismatch(quat_mul(&a[..5], &a[..5], &mut [0.0; 5]));
        mismatch(slerp(&a, &b, 0.5, &mut [0.0; 12]));
        mismatch(slerp(&a, &b, 2.0, &mut [0.0; 12]));
        mismatch(quat_to_mat3(&a, &mut [0.0; 26], false));
        mismatch(all_unit(&a[..5], false));
        assert!(!slerp(&a, &a, 1.5, &mut [0.0; 12]).unwrap());
        assert!(!slerp(&a, &a, Real::NAN, &mut [0.0; 12]).unwrap());
    }
}
