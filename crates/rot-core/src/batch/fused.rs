//! Batch kernels with the check of their quaternion inputs fused into the same pass.
//!
//! A caller that must refuse what [`Rotation::from_quat`](crate::f32::Rotation::from_quat)
//! refuses (zero, non-finite) and normalise what it normalises, such as the `rot-wasm` batch
//! functions, otherwise reads every input twice: once to see whether each quaternion is unit
//! already (then `from_quat` keeps it bit for bit and no copy is needed), once in the kernel.
//! These kernels do both in one pass: they compute the result of the unchecked batch kernel
//! and, from the quaternions already in the lanes, whether every input quaternion is unit by
//! `from_quat`'s own rule, `| |q|² − 1 | ≤ 4ε` with `|q|²` summed in glam's order (the same
//! test as [`batch::normalize`](crate::f32::batch::normalize), and the same code).
//!
//! Each returns `Ok(true)` when every input quaternion passes: `out` then holds exactly what
//! the kernel of [`crate::f32::batch`] (or [`crate::f64::batch`]) gives, which is exactly what
//! it gives after normalising the inputs first. `Ok(false)` means that some quaternion does
//! not pass (it is not unit, zero, or not finite) or that the call is outside the fused
//! kernel's range: `out` holds unspecified numbers, and the caller normalises the inputs (and
//! reports the bad ones) and calls the plain batch kernel. Lengths that do not fit are an
//! [`Error::LengthMismatch`]. Slices are flat (`[x, y, z, w]` per quaternion, 9 numbers per
//! matrix), as from a JS `Float32Array`; the kernels run on [`Backend::best`].
//!
//! ```
//! use rot_core::batch::fused;
//! let a = [0.0f32, 0.0, 0.6, 0.8];
//! let b = [0.6f32, 0.0, 0.0, 0.8];
//! let mut out = [0.0f32; 4];
//! assert!(fused::f32::quat_mul(&a, &b, &mut out)?); // unit inputs: out = a·b
//! let mut plain = [0.0f32; 4];
//! rot_core::batch::quat_mul(&a, &b, &mut plain)?;
//! assert_eq!(out, plain);
//! assert!(!fused::f32::quat_mul(&[0.0, 0.0, 0.0, 2.0], &b, &mut out)?); // not unit
//! # Ok::<(), rot_core::Error>(())
//! ```

#[cfg(doc)]
use crate::simd::Backend;
#[cfg(doc)]
use crate::Error;

/// The fused kernels of one precision over its crate module (`f32` or `f64`).
macro_rules! fused {
    ($p:ident) => {
        /// The fused kernels for this precision (see [the module](super)).
        pub mod $p {
            use core::cell::Cell;

            use crate::simd::Backend;
            use crate::simd::{all_lanes, Lanes};
            use crate::simd::{map1, map2, run, Flags, Kernel, Rec1, Rec2};
            use crate::$p::batch::{
                euler_to_quat_finite, expect, records, scaled_euler_from_quat, transpose_if,
                DEG_PER_RAD, HALF_RAD_PER_DEG,
            };
            use crate::$p::kernels::arc::{align, arc_poly};
            use crate::$p::kernels::euler::{layout_of, Layout};
            use crate::$p::kernels::matrix::rows_of_quat;
            use crate::$p::kernels::quat::{quat_mul_lanes, unit_lanes as unit};
            use crate::$p::Real;
            use crate::{Convention, Error};

            const IDENTITY: [Real; 4] = [0.0, 0.0, 0.0, 1.0];

            /// A two-input kernel's work, and whether its inputs pass the rule.
            struct Checked2<F> {
                f: F,
                /// The AND of the bit masks of the lanes whose inputs pass, so far.
                good: Cell<u32>,
            }

            impl<F: Rec2<Real, 4, 4, 4>> Rec2<Real, 4, 4, 4> for Checked2<F> {
                #[inline(always)]
                fn call<L: Lanes<Elem = Real>>(&self, a: [L; 4], b: [L; 4]) -> [L; 4] {
                    let ok = L::bitmask(unit(a) & unit(b));
                    self.good.set(self.good.get() & ok);
                    self.f.call(a, b)
                }
            }

            /// A kernel over two quaternion slices, checked.
            struct Pairs<'a, F> {
                a: &'a [Real],
                b: &'a [Real],
                out: &'a mut [Real],
                f: F,
            }

            impl<F: Rec2<Real, 4, 4, 4>> Kernel<Real> for Pairs<'_, F> {
                type Output = bool;
                #[inline(always)]
                fn run<L: Lanes<Elem = Real>>(self) -> bool {
                    let c = Checked2 {
                        f: self.f,
                        good: Cell::new(u32::MAX),
                    };
                    // The padded lanes of a partial last vector hold the identity: unit.
                    map2::<L, 4, 4, 4>(self.a, self.b, self.out, (IDENTITY, IDENTITY), &c);
                    c.good.get() & all_lanes::<L>() == all_lanes::<L>()
                }
            }

            fn pairs<F: Rec2<Real, 4, 4, 4>>(
                a: &[Real],
                b: &[Real],
                out: &mut [Real],
                f: F,
            ) -> Result<bool, Error> {
                pair_lengths(a, b, out)?;
                Ok(run(Backend::best(), Pairs { a, b, out, f }))
            }

            /// `Ok` if `b` and `out` hold as many quaternions as `a`.
            fn pair_lengths(a: &[Real], b: &[Real], out: &[Real]) -> Result<(), Error> {
                let n = records::<4, Real>(a)?;
                expect::<4, Real>(b, n)?;
                expect::<4, Real>(out, n)
            }

            struct MulRec;
            impl Rec2<Real, 4, 4, 4> for MulRec {
                #[inline(always)]
                fn call<L: Lanes<Elem = Real>>(&self, a: [L; 4], b: [L; 4]) -> [L; 4] {
                    quat_mul_lanes(a, b)
                }
            }

            struct SlerpRec {
                t: Real,
            }
            impl Rec2<Real, 4, 4, 4> for SlerpRec {
                #[inline(always)]
                fn call<L: Lanes<Elem = Real>>(&self, a: [L; 4], b: [L; 4]) -> [L; 4] {
                    arc_poly(a, align(a, b), L::splat(self.t))
                }
            }

            /// The products `a[i] · b[i]` (as `batch::quat_mul`), checked in the same pass.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] unless `b` and `out` are as long as `a`, a multiple
            /// of 4.
            pub fn quat_mul(a: &[Real], b: &[Real], out: &mut [Real]) -> Result<bool, Error> {
                pairs(a, b, out, MulRec)
            }

            /// Short-way slerp from `a[i]` to `b[i]` at `t` (as `batch::slerp`), checked in
            /// the same pass; `Ok(false)` also for `t` outside `[0, 1]` (where `batch::slerp`
            /// runs per element).
            ///
            /// # Errors
            /// As [`quat_mul`].
            pub fn slerp(a: &[Real], b: &[Real], t: Real, out: &mut [Real]) -> Result<bool, Error> {
                if !(0.0..=1.0).contains(&t) {
                    // Checked first, as the other kernels do, before answering.
                    pair_lengths(a, b, out)?;
                    return Ok(false);
                }
                pairs(a, b, out, SlerpRec { t })
            }

            /// The matrix kernel's work and the flags of the inputs that fail the rule.
            struct MatRec {
                col: bool,
            }
            impl Rec1<Real, 4, 9> for MatRec {
                #[inline(always)]
                fn call<L: Lanes<Elem = Real>>(&self, q: [L; 4]) -> ([L; 9], u32) {
                    (transpose_if(self.col, rows_of_quat(q)), L::bitmask(unit(q)))
                }
            }

            /// A kernel over one quaternion slice (`KO` numbers out per quaternion) whose work
            /// flags the inputs that pass the rule: checked when every one does.
            struct Singles<'a, F, const KO: usize> {
                q: &'a [Real],
                out: &'a mut [Real],
                f: F,
            }
            impl<F: Rec1<Real, 4, KO>, const KO: usize> Kernel<Real> for Singles<'_, F, KO> {
                type Output = bool;
                #[inline(always)]
                fn run<L: Lanes<Elem = Real>>(self) -> bool {
                    let len = self.q.len();
                    let mut flags = Flags::new(None);
                    map1::<L, 4, KO>(self.q, self.out, IDENTITY, &mut flags, &self.f);
                    // The flags count the quaternions that pass.
                    flags.count == len / 4
                }
            }

            /// The rotation matrices of the quaternions `q` (as `batch::quat_to_mat3` on flat
            /// slices, or `batch::quat_to_mat3_colmajor` with `col_major`), checked in the
            /// same pass.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] unless `q` holds 4 numbers per quaternion and `out`
            /// 9 per quaternion.
            pub fn quat_to_mat3(
                q: &[Real],
                out: &mut [Real],
                col_major: bool,
            ) -> Result<bool, Error> {
                let n = records::<4, Real>(q)?;
                expect::<9, Real>(out, n)?;
                let f = MatRec { col: col_major };
                Ok(run(Backend::best(), Singles::<_, 9> { q, out, f }))
            }

            /// The Euler kernel's work (radians times `scale`) and the flags of the inputs
            /// that pass the rule.
            struct EulerRec {
                l: Layout,
                scale: Real,
            }
            impl Rec1<Real, 4, 3> for EulerRec {
                #[inline(always)]
                fn call<L: Lanes<Elem = Real>>(&self, q: [L; 4]) -> ([L; 3], u32) {
                    let (a, _) = scaled_euler_from_quat(self.l, q, self.scale);
                    (a, L::bitmask(unit(q)))
                }
            }

            /// The canonical Euler angles of the quaternions `q` in `convention` (as
            /// `batch::quat_to_euler` on flat slices, or `batch::quat_to_euler_degrees` with
            /// `degrees`), checked in the same pass.
            ///
            /// # Errors
            /// [`Error::LengthMismatch`] unless `q` holds 4 numbers per quaternion and `out`
            /// 3 per quaternion.
            pub fn quat_to_euler(
                convention: Convention,
                q: &[Real],
                out: &mut [Real],
                degrees: bool,
            ) -> Result<bool, Error> {
                let n = records::<4, Real>(q)?;
                expect::<3, Real>(out, n)?;
                let scale = if degrees { DEG_PER_RAD } else { 1.0 };
                let f = EulerRec {
                    l: layout_of(convention),
                    scale,
                };
                Ok(run(Backend::best(), Singles::<_, 3> { q, out, f }))
            }

            /// The quaternions of Euler angles (radians, or degrees with `degrees`; as
            /// `batch::euler_to_quat` and `batch::euler_degrees_to_quat` on flat slices), with
            /// the check that every angle is finite in the same pass. Here `Ok(false)` means
            /// that some angle is not finite: `out` then holds the unchecked kernel's
            /// quaternions, non-finite for those records.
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
            /// [`Error::LengthMismatch`] unless `angles` holds 3 numbers per rotation and `out`
            /// 4 per rotation.
            pub fn euler_to_quat(
                convention: Convention,
                angles: &[Real],
                out: &mut [Real],
                degrees: bool,
            ) -> Result<bool, Error> {
                let n = records::<3, Real>(angles)?;
                expect::<4, Real>(out, n)?;
                let scale = if degrees { HALF_RAD_PER_DEG } else { 0.5 };
                Ok(euler_to_quat_finite(
                    Backend::best(),
                    convention,
                    angles,
                    out,
                    scale,
                ))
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
                    L::bitmask(unit(v))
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
                use super::*;
                use crate::$p::batch;
                use crate::$p::{Quat, Rotation};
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
                    assert!(euler_to_quat(
                        Convention::YAW_PITCH_ROLL,
                        &[0.0; 6],
                        &mut [0.0; 7],
                        false
                    )
                    .is_err());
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
                    use crate::$p::Vec4;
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
        }
    };
}

fused!(f32);
fused!(f64);
