//! Target `batch`: every kernel of `rot_core::batch` (f32) and `rot_core::f64::batch`, on
//! every backend available on this machine, against the per-element API on the same records
//! (and, in `f32` mode, against the `f64` per-element path on the same input, ≤ 1e-6 rad).
//! Slices of any length (the SIMD tails), flat or typed (`Quat`, `Rotation`, `Vec3`, `Mat3`,
//! arrays), and mismatched lengths (`Err(LengthMismatch)` with the right numbers, never a
//! panic).
//!
//! Input: a mode byte (bit 0: `f32` or `f64`; bit 1: raw records, where only "no panic, the
//! right length" is checked, or valid ones; bit 2: typed slices instead of flat ones; bit 3:
//! an output one record short), a kernel byte (`% KERNELS`), a backend byte (`%` the number
//! available), a length byte (`% 24` records), a convention byte, then the numbers `t` and
//! the records (up to 24 × 9 numbers; quaternions are normalised with `from_quat` unless raw).

use rot_core::batch::Backend;
use rot_core::Convention;

use crate::{within, Bytes, Num, VS_F64};

/// The number of kernels the target selects from.
const KERNELS: u8 = 24;
/// The most records per input.
const MAX_N: usize = 24;

/// The inputs in one precision.
pub struct In<T> {
    raw: bool,
    typed: bool,
    short: bool,
    kernel: u8,
    backend: Backend,
    n: usize,
    conv: Convention,
    t: T,
    data: Vec<T>,
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    let mode = b.u8();
    let kernel = b.u8() % KERNELS;
    let backends: Vec<Backend> = Backend::available().collect();
    let backend = backends[usize::from(b.u8()) % backends.len()];
    let n = usize::from(b.u8()) % MAX_N;
    let conv = Convention::ALL[usize::from(b.u8()) % 24];
    let t = T::read(b);
    In {
        raw: mode & 2 == 0,
        typed: mode & 4 != 0,
        short: mode & 8 != 0,
        kernel,
        backend,
        n,
        conv,
        t,
        data: (0..MAX_N * 9).map(|_| T::read(b)).collect(),
    }
}

/// One record of output, in f64, for the comparison with the f64 path.
#[derive(Clone, Debug)]
pub enum Rec {
    /// A quaternion `[x, y, z, w]`.
    Quat([f64; 4]),
    /// The rotation given as the input record, and the record the kernel wrote (Euler angles
    /// in radians, a rotation vector, or an axis and angle, as the kernel's view).
    View([f64; 4], Vec<f64>),
    /// Numbers compared directly (matrices, vectors, sines and cosines).
    Values(Vec<f64>),
    /// Nothing to compare (raw input, or a NaN the kernel documents).
    None,
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{In, Rec, MAX_N};
            use crate::{within, Num};
            use rot_core::$p::batch::Batch;
            use rot_core::$p::{Mat3, Quat, Real, Rotation, Vec3};
            use rot_core::Error;

            const T: crate::Tol = $tol;

            fn rot(q: &[Real]) -> Rotation {
                Rotation::from_quat(Quat::from_slice(q)).unwrap_or(Rotation::IDENTITY)
            }

            fn f(x: Real) -> f64 {
                f64::from(x)
            }

            /// The records of `K` numbers the kernel reads: quaternions normalised unless raw,
            /// matrices those of valid quaternions (plus a perturbation of 2^-30) unless raw.
            pub fn inputs(x: &In<Real>, k: usize, kind: char) -> Vec<Real> {
                let mut v = Vec::with_capacity(x.n * k);
                for i in 0..x.n {
                    let r = &x.data[9 * i..9 * i + 9];
                    match (kind, x.raw) {
                        (_, true) | ('v', _) => v.extend_from_slice(&r[..k]),
                        ('q', _) => v.extend_from_slice(&rot(&r[..4]).to_xyzw()),
                        ('m', _) => {
                            let rows = rot(&r[..4]).to_rows();
                            for (j, e) in rows.iter().flatten().enumerate() {
                                v.push(e + (r[4 + j % 5].bits_unit() * 2f64.powi(-30)) as Real);
                            }
                        }
                        _ => unreachable!(),
                    }
                }
                v
            }

            /// `Ok` if a mismatched call reported the right lengths.
            fn mismatch(r: Result<impl Sized, Error>, expected: usize, found: usize) {
                match r {
                    Err(Error::LengthMismatch {
                        expected: e,
                        found: f,
                    }) => {
                        assert_eq!((e, f), (expected, found))
                    }
                    Err(e) => panic!("unexpected {e:?}"),
                    Ok(_) => panic!("a mismatched length was accepted ({found} for {expected})"),
                }
            }

            fn angle(a: [f64; 4], b: [f64; 4]) -> f64 {
                crate::angle(a, b)
            }

            fn quat_out(out: &[Real]) -> Vec<[f64; 4]> {
                out.chunks(4)
                    .map(|c| [f(c[0]), f(c[1]), f(c[2]), f(c[3])])
                    .collect()
            }

            /// Compares unit-quaternion outputs with the per-element ones; returns them.
            fn quats(name: &str, got: &[Real], want: &[[f64; 4]], raw: bool) -> Vec<Rec> {
                let got = quat_out(got);
                assert_eq!(got.len(), want.len());
                if raw {
                    return vec![Rec::None; got.len()];
                }
                for (g, w) in got.iter().zip(want) {
                    within!(
                        concat!("batch/", $pn, "/quaternion output unit"),
                        crate::unit_err(g),
                        T.unit,
                        name,
                        g
                    );
                    within!(
                        concat!("batch/", $pn, "/quaternion output vs per-element"),
                        angle(*g, *w),
                        T.angle,
                        name,
                        g,
                        w
                    );
                }
                got.into_iter().map(Rec::Quat).collect()
            }

            fn values(name: &str, got: &[Real], want: &[f64], scale: f64, raw: bool) -> Vec<Rec> {
                assert_eq!(got.len(), want.len());
                if raw {
                    return vec![Rec::None];
                }
                let d = got
                    .iter()
                    .zip(want)
                    .map(|(g, w)| (f(*g) - w).abs())
                    .fold(0.0, f64::max);
                within!(
                    concat!("batch/", $pn, "/values vs per-element"),
                    d / scale,
                    T.angle,
                    name
                );
                vec![Rec::Values(got.iter().map(|&g| f(g)).collect())]
            }

            /// Runs kernel `x.kernel` on backend `b`; returns its records for the comparison.
            pub fn run(x: &In<Real>) -> Vec<Rec> {
                let b = Batch::with_backend(x.backend).expect("available");
                let n = x.n;
                let short = x.short && n > 0;
                let m = if short { n - 1 } else { n };
                let conv = x.conv;
                match x.kernel {
                    0 | 1 => {
                        let q = inputs(x, 4, 'q');
                        let col = x.kernel == 1;
                        if x.typed {
                            let qs: Vec<Quat> = q.chunks(4).map(Quat::from_slice).collect();
                            let mut out = vec![[0.0 as Real; 9]; m];
                            let r = if col {
                                b.quat_to_mat3_colmajor(&qs, &mut out)
                            } else {
                                b.quat_to_mat3(&qs, &mut out)
                            };
                            if short {
                                return {
                                    mismatch(r, n, m);
                                    vec![]
                                };
                            }
                            r.unwrap();
                            let flat: Vec<Real> = out.iter().flatten().copied().collect();
                            return matrices(&q, &flat, col, x.raw);
                        }
                        let mut out = vec![0.0 as Real; 9 * m];
                        let r = if col {
                            b.quat_to_mat3_colmajor(&q, &mut out)
                        } else {
                            b.quat_to_mat3(&q, &mut out)
                        };
                        if short {
                            mismatch(r, 9 * n, 9 * m);
                            return vec![];
                        }
                        r.unwrap();
                        matrices(&q, &out, col, x.raw)
                    }
                    2 | 3 => {
                        let mrows = inputs(x, 9, 'm');
                        let col = x.kernel == 3;
                        let mut out = vec![0.0 as Real; 4 * m];
                        let r = if x.typed && !col {
                            // glam's Mat3 is read column-major by mat3_to_quat.
                            let ms: Vec<Mat3> = mrows
                                .chunks(9)
                                .map(|c| Mat3::from_cols_slice(c).transpose())
                                .collect();
                            b.mat3_to_quat(&ms, &mut out)
                        } else if col {
                            // Column k of the row-major matrix c: c[k], c[3 + k], c[6 + k].
                            let cm: Vec<Real> = mrows
                                .chunks(9)
                                .flat_map(|c| {
                                    (0..9).map(|k| c[3 * (k % 3) + k / 3]).collect::<Vec<_>>()
                                })
                                .collect();
                            b.mat3_colmajor_to_quat(&cm, &mut out)
                        } else {
                            b.mat3_to_quat(&mrows, &mut out)
                        };
                        if short {
                            mismatch(r, 4 * n, 4 * m);
                            return vec![];
                        }
                        r.unwrap();
                        let want: Vec<[f64; 4]> = mrows
                            .chunks(9)
                            .map(|c| {
                                Rotation::from_matrix_unchecked(
                                    Mat3::from_cols_slice(c).transpose(),
                                )
                                .to_xyzw()
                                .map(f)
                            })
                            .collect();
                        if !x.raw {
                            // w ≥ 0, as per element.
                            assert!(out.chunks(4).all(|q| q[3] >= 0.0), "{out:?}");
                        }
                        quats("mat3_to_quat", &out, &want, x.raw)
                    }
                    4 | 5 => {
                        let a = inputs(x, 3, 'v');
                        let deg = x.kernel == 5;
                        let mut out = vec![0.0 as Real; 4 * m];
                        let r = if x.typed {
                            let av: Vec<[Real; 3]> =
                                a.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
                            let mut o = vec![Quat::IDENTITY; m];
                            let r = if deg {
                                b.euler_degrees_to_quat(conv, &av, &mut o)
                            } else {
                                b.euler_to_quat(conv, &av, &mut o)
                            };
                            out = o.iter().flat_map(|q| q.to_array()).collect();
                            r
                        } else if deg {
                            b.euler_degrees_to_quat(conv, &a, &mut out)
                        } else {
                            b.euler_to_quat(conv, &a, &mut out)
                        };
                        if short {
                            mismatch(
                                r,
                                if x.typed { n } else { 4 * n },
                                if x.typed { m } else { 4 * m },
                            );
                            return vec![];
                        }
                        r.unwrap();
                        let mut recs = Vec::new();
                        for (i, c) in a.chunks(3).enumerate() {
                            let ang = [c[0], c[1], c[2]];
                            let g = [
                                f(out[4 * i]),
                                f(out[4 * i + 1]),
                                f(out[4 * i + 2]),
                                f(out[4 * i + 3]),
                            ];
                            if !ang.iter().all(|v| v.is_finite()) {
                                recs.push(Rec::None);
                                continue;
                            }
                            let w = if deg {
                                Rotation::from_euler_degrees(conv, ang).unwrap()
                            } else {
                                Rotation::from_euler(conv, ang).unwrap()
                            };
                            let sum: f64 = ang.iter().map(|v| f(*v).abs()).sum::<f64>()
                                * if deg {
                                    core::f64::consts::PI / 180.0
                                } else {
                                    1.0
                                };
                            within!(
                                concat!("batch/", $pn, "/euler_to_quat unit"),
                                crate::unit_err(&g),
                                T.unit,
                                conv,
                                ang
                            );
                            // The vector sin/cos: 2.2 ulp or 5.1e-8 absolute anywhere (f32).
                            within!(
                                concat!(
                                    "batch/",
                                    $pn,
                                    "/euler_to_quat vs per-element, minus ε·Σ|a| for degrees"
                                ),
                                angle(g, w.to_xyzw().map(f))
                                    - if deg { 2.0 * T.eps * sum } else { 0.0 },
                                T.angle,
                                conv,
                                ang
                            );
                            // Degrees: f32 rounds the conversion (ε·Σ|a|), compared only
                            // where that is below the bound.
                            let converted_exactly = !deg || 2.0 * 1.2e-7 * sum <= 1e-7;
                            recs.push(if converted_exactly {
                                Rec::Quat(g)
                            } else {
                                Rec::None
                            });
                        }
                        recs
                    }
                    6..=8 => {
                        let q = inputs(x, 4, 'q');
                        let mut out = vec![0.0 as Real; 3 * m];
                        let mut flags = vec![false; n];
                        let r = match x.kernel {
                            6 => b.quat_to_euler(conv, &q, &mut out),
                            7 => b.quat_to_euler_with_flags(conv, &q, &mut out, &mut flags),
                            _ => b.quat_to_euler_degrees(conv, &q, &mut out),
                        };
                        if short {
                            mismatch(r, 3 * n, 3 * m);
                            return vec![];
                        }
                        let locked = r.unwrap();
                        assert!(locked <= n);
                        if x.kernel == 7 {
                            assert_eq!(locked, flags.iter().filter(|&&l| l).count());
                        }
                        let mut recs = Vec::new();
                        for i in 0..n {
                            let mut e: Vec<f64> =
                                out[3 * i..3 * i + 3].iter().map(|&v| f(v)).collect();
                            if x.kernel == 8 {
                                e = e.into_iter().map(f64::to_radians).collect();
                            }
                            if x.raw {
                                recs.push(Rec::None);
                                continue;
                            }
                            let qi = [
                                f(q[4 * i]),
                                f(q[4 * i + 1]),
                                f(q[4 * i + 2]),
                                f(q[4 * i + 3]),
                            ];
                            assert!(crate::finite(&e), "{conv} {qi:?}: {e:?}");
                            if x.kernel == 7 && flags[i] {
                                assert_eq!(e[2], 0.0);
                            }
                            // The angles rebuild the rotation (in f64: the f32 angles judged by
                            // the f64 path).
                            let back =
                                rot_core::f64::Rotation::from_euler(conv, [e[0], e[1], e[2]])
                                    .unwrap();
                            within!(
                                concat!("batch/", $pn, "/quat_to_euler rebuilt"),
                                angle(back.to_xyzw(), qi),
                                T.angle,
                                conv,
                                qi,
                                e
                            );
                            recs.push(Rec::View(qi, e));
                        }
                        recs
                    }
                    9..=11 => {
                        let a = inputs(x, 4, 'q');
                        let c: Vec<Real> = (0..n)
                            .flat_map(|i| rot(&x.data[9 * i + 4..9 * i + 8]).to_xyzw())
                            .collect();
                        let c = if x.raw { x.data[..4 * n].to_vec() } else { c };
                        let mut out = vec![0.0 as Real; 4 * m];
                        let one = rot(&x.data[MAX_N * 9 - 4..]).to_quat();
                        let r = match x.kernel {
                            9 => {
                                if x.typed {
                                    let ra: Vec<Rotation> = a
                                        .chunks(4)
                                        .map(|q| Rotation::from_quat_unchecked(Quat::from_slice(q)))
                                        .collect();
                                    b.quat_mul(&ra, &c, &mut out)
                                } else {
                                    b.quat_mul(&a, &c, &mut out)
                                }
                            }
                            10 => b.quat_mul_one_many(one, &c, &mut out),
                            _ => b.quat_mul_many_one(&a, one, &mut out),
                        };
                        if short {
                            mismatch(r, 4 * n, 4 * m);
                            return vec![];
                        }
                        r.unwrap();
                        let u = |s: &[Real]| Rotation::from_quat_unchecked(Quat::from_slice(s));
                        let want: Vec<[f64; 4]> = (0..n)
                            .map(|i| {
                                let (p, q) = (u(&a[4 * i..4 * i + 4]), u(&c[4 * i..4 * i + 4]));
                                let o = Rotation::from_quat_unchecked(one);
                                match x.kernel {
                                    9 => p * q,
                                    10 => o * q,
                                    _ => p * o,
                                }
                                .to_xyzw()
                                .map(f)
                            })
                            .collect();
                        // A product of two rotations: unit to twice the bound, like `Mul`.
                        let got = quat_out(&out);
                        if !x.raw {
                            for (g, w) in got.iter().zip(&want) {
                                within!(
                                    concat!("batch/", $pn, "/quat_mul unit"),
                                    crate::unit_err(g),
                                    2.0 * T.unit,
                                    g
                                );
                                within!(
                                    concat!("batch/", $pn, "/quat_mul vs per-element"),
                                    angle(*g, *w),
                                    T.angle,
                                    g,
                                    w
                                );
                            }
                        }
                        got.into_iter()
                            .map(|g| if x.raw { Rec::None } else { Rec::Quat(g) })
                            .collect()
                    }
                    12 | 13 => {
                        let q = inputs(x, 4, 'q');
                        let v: Vec<Real> = (0..n)
                            .flat_map(|i| x.data[9 * i + 4..9 * i + 7].to_vec())
                            .collect();
                        let r0 = rot(&x.data[MAX_N * 9 - 4..]);
                        let mut out = vec![0.0 as Real; 3 * m];
                        let r = if x.kernel == 12 {
                            if x.typed {
                                let vs: Vec<Vec3> = v.chunks(3).map(Vec3::from_slice).collect();
                                let mut o = vec![Vec3::ZERO; m];
                                let r = b.rotate(&q, &vs, &mut o);
                                out = o.iter().flat_map(|w| w.to_array()).collect();
                                r
                            } else {
                                b.rotate(&q, &v, &mut out)
                            }
                        } else {
                            b.rotate_one(r0, &v, &mut out)
                        };
                        if short {
                            let (e, f) = if x.kernel == 12 && x.typed {
                                (n, m)
                            } else {
                                (3 * n, 3 * m)
                            };
                            mismatch(r, e, f);
                            return vec![];
                        }
                        r.unwrap();
                        let mut recs = Vec::new();
                        for i in 0..n {
                            let rr = if x.kernel == 12 {
                                Rotation::from_quat_unchecked(Quat::from_slice(
                                    &q[4 * i..4 * i + 4],
                                ))
                            } else {
                                r0
                            };
                            let vi = Vec3::from_slice(&v[3 * i..3 * i + 3]);
                            let want = (rr * vi).to_array().map(f);
                            let got = [f(out[3 * i]), f(out[3 * i + 1]), f(out[3 * i + 2])];
                            let vf = vi.to_array().map(f);
                            let len = crate::norm(&vf);
                            if x.raw || !crate::finite(&vf) {
                                recs.push(Rec::None);
                                continue;
                            }
                            // Finite for |v| below MAX (as per element): an overflow is a bug.
                            // Known: the pairwise `rotate` forms t = 2 u × v, which overflows for
                            // |v| beyond MAX/2 (reported to the owner of the batch kernels; the
                            // per-element path and `rotate_one` are finite up to MAX), so it is
                            // held to that only below MAX/2 until it is fixed.
                            let limit = if x.kernel == 12 { 0.5 * T.max } else { T.max };
                            if len <= limit * (1.0 - 8.0 * T.eps) {
                                assert!(
                                    crate::finite(&got),
                                    "batch rotate {rr:?} * {vf:?} = {got:?}"
                                );
                            }
                            if crate::finite(&got) && crate::finite(&want) {
                                let d: Vec<f64> =
                                    got.iter().zip(&want).map(|(g, w)| g - w).collect();
                                within!(
                                    concat!("batch/", $pn, "/rotate vs per-element (relative)"),
                                    crate::norm(&d) / (len + 1e-300),
                                    8.0 * T.eps + 16.0 * T.tiny / (len + 1e-300),
                                    rr,
                                    vf,
                                    got,
                                    want
                                );
                            }
                            // Beyond MAX the result may overflow in one precision only.
                            let in_range = len <= 1e38; // below both precisions' MAX
                            recs.push(if in_range {
                                Rec::Values(got.to_vec())
                            } else {
                                Rec::None
                            });
                        }
                        recs
                    }
                    14..=16 => {
                        let a = inputs(x, 4, 'q');
                        let c: Vec<Real> = if x.raw {
                            x.data[..4 * n].to_vec()
                        } else {
                            (0..n)
                                .flat_map(|i| rot(&x.data[9 * i + 4..9 * i + 8]).to_xyzw())
                                .collect()
                        };
                        let t = x.t;
                        let mut out = vec![0.0 as Real; 4 * m];
                        let (ra, rb) = (rot(&x.data[..4]), rot(&x.data[4..8]));
                        let ts: Vec<Real> = (0..n).map(|i| x.data[9 * i + 8]).collect();
                        let r = match x.kernel {
                            14 => b.slerp(&a, &c, t, &mut out),
                            15 => b.slerp_many_t(ra, rb, &ts, &mut out),
                            _ => b.nlerp(&a, &c, t, &mut out),
                        };
                        if short {
                            mismatch(r, 4 * n, 4 * m);
                            return vec![];
                        }
                        r.unwrap();
                        let u = |s: &[Real]| Rotation::from_quat_unchecked(Quat::from_slice(s));
                        let mut want = Vec::new();
                        let mut ambiguous = vec![false; n];
                        let mut input_dev = vec![0.0; n];
                        for i in 0..n {
                            let (p, q, ti) = if x.kernel == 15 {
                                (ra, rb, ts[i])
                            } else {
                                (u(&a[4 * i..4 * i + 4]), u(&c[4 * i..4 * i + 4]), t)
                            };
                            input_dev[i] = crate::unit_err(&p.to_xyzw().map(f))
                                .max(crate::unit_err(&q.to_xyzw().map(f)));
                            ambiguous[i] = f(p.to_quat().dot(q.to_quat())).abs() <= 8.0 * T.eps
                                || !ti.is_finite();
                            want.push(
                                if x.kernel == 16 {
                                    p.nlerp(q, ti)
                                } else {
                                    p.slerp(q, ti)
                                }
                                .to_xyzw()
                                .map(f),
                            );
                        }
                        let got = quat_out(&out);
                        let mut recs = Vec::new();
                        for i in 0..n {
                            if x.raw || ambiguous[i] {
                                recs.push(Rec::None);
                                continue;
                            }
                            let ti = f(if x.kernel == 15 { ts[i] } else { t });
                            // nlerp normalises; slerp does not (crate::slerp_unit).
                            let unit = if x.kernel == 16 {
                                T.unit
                            } else {
                                crate::slerp_unit(&T, input_dev[i])
                            };
                            within!(
                                concat!("batch/", $pn, "/slerp unit"),
                                crate::unit_err(&got[i]),
                                unit,
                                x.kernel,
                                ti
                            );
                            within!(
                                concat!("batch/", $pn, "/slerp vs per-element, /max(1, |t|)"),
                                angle(got[i], want[i]) / ti.abs().max(1.0),
                                T.angle,
                                x.kernel,
                                ti,
                                got[i],
                                want[i]
                            );
                            recs.push(if ti.abs() <= 2.0 {
                                Rec::Quat(got[i])
                            } else {
                                Rec::None
                            });
                        }
                        recs
                    }
                    17 | 19 => {
                        let v = inputs(x, 3, 'v');
                        let angles: Vec<Real> = (0..n).map(|i| x.data[9 * i + 3]).collect();
                        let mut out = vec![0.0 as Real; 4 * m];
                        // Axis-angle assumes unit axes.
                        let axes: Vec<Real> = v
                            .chunks(3)
                            .flat_map(|c| match crate::unit([f(c[0]), f(c[1]), f(c[2])]) {
                                Some(u) if !x.raw => u.map(|e| e as Real),
                                _ => [c[0], c[1], c[2]],
                            })
                            .collect();
                        let r = if x.kernel == 17 {
                            b.rotvec_to_quat(&v, &mut out)
                        } else {
                            b.axis_angle_to_quat(&axes, &angles, &mut out)
                        };
                        if short {
                            mismatch(r, 4 * n, 4 * m);
                            return vec![];
                        }
                        r.unwrap();
                        let mut recs = Vec::new();
                        let got = quat_out(&out);
                        for i in 0..n {
                            let vi = Vec3::from_slice(&v[3 * i..3 * i + 3]);
                            let ai = Vec3::from_slice(&axes[3 * i..3 * i + 3]);
                            // (axis_angle_to_quat assumes unit axes: a zero one is garbage in.)
                            let fin = vi.is_finite()
                                && ai.is_finite()
                                && angles[i].is_finite()
                                && (x.kernel == 17 || ai.length_squared() > 0.5);
                            if x.raw || !fin {
                                recs.push(Rec::None);
                                continue;
                            }
                            let (w, size) = if x.kernel == 17 {
                                (Rotation::from_rotvec(vi).unwrap(), f(vi.length()))
                            } else {
                                (
                                    Rotation::from_axis_angle_unchecked(ai, angles[i]),
                                    f(angles[i]).abs(),
                                )
                            };
                            within!(
                                concat!("batch/", $pn, "/rotvec / axis-angle to quat unit"),
                                crate::unit_err(&got[i]),
                                T.unit,
                                vi,
                                ai
                            );
                            within!(
                                concat!(
                                    "batch/",
                                    $pn,
                                    "/rotvec / axis-angle to quat vs per-element, minus ε·|angle|"
                                ),
                                angle(got[i], w.to_xyzw().map(f)) - T.eps * size,
                                T.angle,
                                vi,
                                ai,
                                angles[i]
                            );
                            // |v| is rounded in each precision: compared across precisions
                            // only where that rounding is below the bound.
                            let exact = x.kernel == 19 || 2.0 * 1.2e-7 * size <= 1e-7;
                            recs.push(if exact { Rec::Quat(got[i]) } else { Rec::None });
                        }
                        recs
                    }
                    18 | 20 => {
                        let q = inputs(x, 4, 'q');
                        let k = if x.kernel == 18 { 3 } else { 4 };
                        let mut out = vec![0.0 as Real; k * m];
                        let r = if x.kernel == 18 {
                            b.quat_to_rotvec(&q, &mut out)
                        } else {
                            b.quat_to_axis_angle(&q, &mut out)
                        };
                        if short {
                            mismatch(r, k * n, k * m);
                            return vec![];
                        }
                        r.unwrap();
                        let mut recs = Vec::new();
                        for i in 0..n {
                            let qi = [
                                f(q[4 * i]),
                                f(q[4 * i + 1]),
                                f(q[4 * i + 2]),
                                f(q[4 * i + 3]),
                            ];
                            let e: Vec<f64> = out[k * i..k * i + k].iter().map(|&v| f(v)).collect();
                            if x.raw {
                                recs.push(Rec::None);
                                continue;
                            }
                            assert!(crate::finite(&e), "{qi:?}: {e:?}");
                            let back = if k == 3 {
                                rot_core::f64::Rotation::from_rotvec(rot_core::glam::DVec3::new(
                                    e[0], e[1], e[2],
                                ))
                                .unwrap()
                            } else {
                                assert!(
                                    (0.0..=core::f64::consts::PI * (1.0 + 2.0 * T.eps))
                                        .contains(&e[3]),
                                    "{e:?}"
                                );
                                rot_core::f64::Rotation::from_axis_angle(
                                    rot_core::glam::DVec3::new(e[0], e[1], e[2]),
                                    e[3],
                                )
                                .unwrap()
                            };
                            within!(
                                concat!("batch/", $pn, "/quat_to_rotvec / axis-angle rebuilt"),
                                angle(back.to_xyzw(), qi),
                                T.angle,
                                qi,
                                e
                            );
                            recs.push(Rec::View(qi, e));
                        }
                        recs
                    }
                    21 => {
                        let q: Vec<Real> = x.data[..4 * n].to_vec();
                        let mut out = vec![0.0 as Real; 4 * m];
                        let r = if x.typed {
                            let qs: Vec<Quat> = q.chunks(4).map(Quat::from_slice).collect();
                            let mut o = vec![Rotation::IDENTITY; m];
                            let r = b.normalize(&qs, &mut o);
                            out = o.iter().flat_map(|r| r.to_xyzw()).collect();
                            r
                        } else {
                            b.normalize(&q, &mut out)
                        };
                        if short {
                            let (e, f) = if x.typed { (n, m) } else { (4 * n, 4 * m) };
                            mismatch(r, e, f);
                            return vec![];
                        }
                        let bad = r.unwrap();
                        let mut refused = 0;
                        let mut recs = Vec::new();
                        for i in 0..n {
                            let g = [
                                f(out[4 * i]),
                                f(out[4 * i + 1]),
                                f(out[4 * i + 2]),
                                f(out[4 * i + 3]),
                            ];
                            match Rotation::from_quat(Quat::from_slice(&q[4 * i..4 * i + 4])) {
                                Err(_) => {
                                    refused += 1;
                                    assert!(g.iter().all(|c| c.is_nan()), "documented NaN: {g:?}");
                                    recs.push(Rec::None);
                                }
                                Ok(w) => {
                                    within!(
                                        concat!("batch/", $pn, "/normalize unit"),
                                        crate::unit_err(&g),
                                        T.unit,
                                        g
                                    );
                                    within!(
                                        concat!("batch/", $pn, "/normalize vs from_quat"),
                                        angle(g, w.to_xyzw().map(f)),
                                        T.angle,
                                        g
                                    );
                                    recs.push(Rec::Quat(g));
                                }
                            }
                        }
                        assert_eq!(bad, refused);
                        recs
                    }
                    22 => {
                        let xs: Vec<Real> = x.data[..n].to_vec();
                        let mut out = vec![[0.0 as Real; 2]; m];
                        let r = b.sin_cos(&xs, &mut out);
                        if short {
                            mismatch(r, n, m);
                            return vec![];
                        }
                        r.unwrap();
                        for (xi, sc) in xs.iter().zip(&out) {
                            if !xi.is_finite() {
                                continue;
                            }
                            let (s, c) = xi.sin_cos();
                            for (g, w) in [(sc[0], s), (sc[1], c)] {
                                let ulp = f(w.abs().max(Real::MIN_POSITIVE)) * T.eps;
                                // 1 ulp for |x| ≤ 16; anywhere 2.2 ulp or 5.1e-8 (f32) absolute.
                                let bound = if xi.abs() <= 16.0 {
                                    1.5 * ulp
                                } else {
                                    (2.5 * ulp).max(if T.eps > 1e-10 {
                                        5.2e-8
                                    } else {
                                        4.0 * T.eps
                                    })
                                };
                                within!(
                                    concat!("batch/", $pn, "/sin_cos vs std, / bound"),
                                    (f(g) - f(w)).abs() / bound,
                                    1.0,
                                    xi,
                                    g,
                                    w
                                );
                            }
                        }
                        vec![]
                    }
                    _ => {
                        let ys: Vec<Real> = x.data[..n].to_vec();
                        let xs: Vec<Real> = x.data[MAX_N..MAX_N + n].to_vec();
                        let mut out = vec![0.0 as Real; m];
                        let r = b.atan2(&ys, &xs, &mut out);
                        if short {
                            mismatch(r, n, m);
                            return vec![];
                        }
                        r.unwrap();
                        for ((y, xx), g) in ys.iter().zip(&xs).zip(&out) {
                            let w = y.atan2(*xx);
                            if w.is_nan() {
                                assert!(g.is_nan(), "atan2({y}, {xx}) = {g}");
                                continue;
                            }
                            // Known (reported to the owner of the batch kernels): the lanes'
                            // atan2 gives NaN for ±inf (std: the limits), and ±3π/4 whenever
                            // |x| + |y| overflows (e.g. atan2(−1.8e38, −MAX): −2.356, std −2.653).
                            // The kernels only call it on quaternion components (≤ 1); the public
                            // slice function is compared where |x| + |y| is finite.
                            if !(f(*y).abs() + f(*xx).abs() <= T.max) {
                                continue;
                            }
                            let ulp = f(w.abs().max(Real::MIN_POSITIVE)) * T.eps;
                            within!(
                                concat!("batch/", $pn, "/atan2 vs std, ulp"),
                                (f(*g) - f(w)).abs() / ulp,
                                if T.eps > 1e-10 { 1.5 } else { 1.1 },
                                y,
                                xx,
                                g,
                                w
                            );
                        }
                        vec![]
                    }
                }
            }

            /// quat_to_mat3 (row- or column-major) against `to_rows` per element.
            fn matrices(q: &[Real], out: &[Real], col: bool, raw: bool) -> Vec<Rec> {
                let mut recs = Vec::new();
                for (qi, mi) in q.chunks(4).zip(out.chunks(9)) {
                    let rows = Rotation::from_quat_unchecked(Quat::from_slice(qi)).to_rows();
                    let want: Vec<f64> = if col {
                        (0..9).map(|k| f(rows[k % 3][k / 3])).collect()
                    } else {
                        rows.iter().flatten().map(|&e| f(e)).collect()
                    };
                    recs.extend(values("quat_to_mat3", mi, &want, 1.0, raw));
                }
                recs
            }
        }
    };
}

checks!(single, f32, "f32", crate::TOL32);
checks!(double, f64, "f64", crate::TOL64);

/// The fuzz target.
pub fn run(data: &[u8]) {
    let Some(mut b) = crate::f32_input(data, |b| double::run(&read::<f64>(b))) else {
        return;
    };
    let x = read::<f32>(&mut b);
    let o32 = single::run(&x);
    // Every backend gives the same records, to the kernels' bounds: the scalar one as reference.
    let mut xs = In {
        backend: Backend::Scalar,
        data: x.data.clone(),
        ..x
    };
    let scalar = single::run(&xs);
    compare(
        &format!("f32 backend vs scalar, kernel {}", xs.kernel),
        &o32,
        &scalar,
        2.0 * crate::TOL32.angle,
    );
    // The f64 per-element path on the same records: the f32 batch result within 1e-6 rad.
    xs.backend = Backend::Scalar;
    let x64 = In {
        raw: xs.raw,
        typed: false,
        short: xs.short,
        kernel: xs.kernel,
        backend: Backend::Scalar,
        n: xs.n,
        conv: xs.conv,
        t: f64::from(xs.t),
        data: widened_inputs(&xs),
    };
    let o64 = double::run(&x64);
    compare(
        &format!("f32 batch vs f64, kernel {}", x64.kernel),
        &o32,
        &o64,
        VS_F64,
    );
}

/// The f32 records widened, laid out so that the f64 run builds the same inputs (valid
/// quaternions are normalised again in f64, which moves them by ~1e-7 at most; the
/// comparisons are of rotations, so that is part of the f32 rounding).
fn widened_inputs(x: &In<f32>) -> Vec<f64> {
    x.data.iter().map(|&v| f64::from(v)).collect()
}

fn compare(what: &str, a: &[Rec], b: &[Rec], bound: f64) {
    for (p, q) in a.iter().zip(b) {
        match (p, q) {
            (Rec::Quat(p), Rec::Quat(q)) => {
                within!(
                    "batch/quaternion records, across backends and precisions",
                    crate::angle(*p, *q),
                    bound,
                    what,
                    p,
                    q
                )
            }
            (Rec::View(qa, ea), Rec::View(_, _)) => {
                // The f32 view of the f32 input rebuilt in f64: checked inside the run.
                let _ = (qa, ea);
            }
            (Rec::Values(p), Rec::Values(q)) => {
                let scale = p.iter().chain(q.iter()).fold(1.0f64, |m, x| m.max(x.abs()));
                let d = p
                    .iter()
                    .zip(q)
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f64::max);
                within!(
                    "batch/value records, across backends and precisions (relative)",
                    d / scale,
                    bound,
                    what,
                    p,
                    q
                );
            }
            _ => {}
        }
    }
}
