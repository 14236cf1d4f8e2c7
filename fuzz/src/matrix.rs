//! Target `matrix`: `from_matrix`, `from_matrix_with_tolerance`, `from_matrix_orthonormalize`,
//! `from_rows`, `TryFrom<Mat3>`, `from_mat4`, `from_basis`, `from_axes`, the views `to_matrix`,
//! `to_rows`, `to_mat4`, `to_axes` (and `From` for glam's matrices), and `rx`, `ry`, `rz`.
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone; bits 1-2: the
//! matrix is 0 the raw numbers, 1 a rotation matrix plus a perturbation, 2 the same with a
//! column negated (a reflection), 3 the same scaled by `s`), a byte `k` (the perturbation is
//! the raw numbers' bits mapped to `[-1, 1)` times `2^-k`), then the numbers `q[4]` (the
//! rotation, `[x, y, z, w]`), `m[9]` (row-major), `s`, `tol`, `t[3]` (a translation for the
//! 4x4 matrix).

use crate::{angle, within, Bytes, Num, VS_F64};

/// The inputs in one precision.
pub struct In<T> {
    mode: u8,
    k: u8,
    q: [T; 4],
    m: [T; 9],
    s: T,
    tol: T,
    t: [T; 3],
}

/// What one precision computed, for the comparison.
pub struct Out {
    /// The matrix the checks ran on (row-major), and its `max |MᵀM − I|`.
    m: [f64; 9],
    dev: f64,
    from_matrix: Option<[f64; 4]>,
    orthonormalize: Option<[f64; 4]>,
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    let mode = b.u8();
    In {
        mode,
        k: b.u8(),
        q: crate::reals(b),
        m: crate::reals(b),
        s: T::read(b),
        tol: T::read(b),
        t: crate::reals(b),
    }
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{In, Out};
            use crate::{angle, finite, max_abs, norm, within, Num};
            use rot_core::glam::{DMat3, DVec3};
            use rot_core::$p::{rx, ry, rz, Mat3, Mat4, Real, Rotation, Vec3, Vec4};
            use rot_core::Error;

            const T: crate::Tol = $tol;

            /// Within this many ε of singular (reciprocal condition number, computed here in
            /// f64), rot-core's own estimate in working precision may fall under its threshold
            /// of 8ε (a nearly rank-deficient determinant and cofactors lose most of their
            /// digits), so `Singular` and the sign of the determinant are not checked there.
            const NEAR_SINGULAR: f64 = 1024.0;

            fn arr(r: Rotation) -> [f64; 4] {
                r.to_xyzw().map(f64::from)
            }

            fn mat(m: &[Real; 9]) -> Mat3 {
                Mat3::from_cols_array(m).transpose()
            }

            fn dmat(m: &[f64; 9]) -> DMat3 {
                DMat3::from_cols_array(m).transpose()
            }

            /// `max |MᵀM − I|` in f64 (infinite when it overflows).
            fn deviation(m: &[f64; 9]) -> f64 {
                let d = dmat(m);
                let g = d.transpose() * d - DMat3::IDENTITY;
                let e = max_abs(&g.to_cols_array());
                if e.is_nan() {
                    f64::INFINITY
                } else {
                    e
                }
            }

            /// The matrix of the mode (see the module documentation), and for a perturbed
            /// rotation matrix the rotation and the size of the perturbation.
            pub fn build(x: &In<Real>) -> ([Real; 9], Option<([f64; 4], f64)>) {
                let mode = x.mode >> 1 & 3;
                if mode == 0 {
                    return (x.m, None);
                }
                let r = Rotation::from_quat(rot_core::$p::Quat::from_array(x.q))
                    .unwrap_or(Rotation::IDENTITY);
                let rows = r.to_rows();
                let scale = 2f64.powi(-i32::from(x.k % 64));
                let mut m = [0.0; 9];
                for (i, e) in m.iter_mut().enumerate() {
                    let d = x.m[i].bits_unit() * scale;
                    *e = rows[i / 3][i % 3] + d as Real;
                }
                // The entries of `rows` and the sums are rounded: part of the perturbation.
                let size = scale + 2.0 * T.eps;
                match mode {
                    2 => {
                        for i in 0..3 {
                            m[3 * i + 2] = -m[3 * i + 2];
                        }
                        (m, None)
                    }
                    3 if x.s.is_finite() && x.s != 0.0 => {
                        for e in m.iter_mut() {
                            *e *= x.s;
                        }
                        // A negative scale is a reflection; a tiny one rounds the entries
                        // (absolute rounding of subnormals, relative to the scale).
                        let s = f64::from(x.s);
                        (m, (s > 0.0).then_some((arr(r), size + 4.0 * T.tiny / s)))
                    }
                    _ => (m, Some((arr(r), size))),
                }
            }

            /// Every view of a valid rotation, and the round trips through them.
            fn views(r: Rotation) {
                let m = r.to_matrix();
                let mf: [f64; 9] = m.transpose().to_cols_array().map(f64::from);
                assert!(finite(&mf));
                within!(
                    concat!("matrix/", $pn, "/to_matrix orthonormal"),
                    deviation(&mf),
                    2.0 * T.unit,
                    r
                );
                within!(
                    concat!("matrix/", $pn, "/to_matrix det"),
                    (dmat(&mf).determinant() - 1.0).abs(),
                    4.0 * T.unit,
                    r
                );
                assert_eq!(r.to_rows(), m.transpose().to_cols_array_2d());
                assert_eq!(r.to_mat4(), Mat4::from_mat3(m));
                assert_eq!(Mat3::from(r), m);
                assert_eq!(Mat4::from(r), r.to_mat4());
                assert_eq!(r.to_axes(), [m.x_axis, m.y_axis, m.z_axis]);
                let back = Rotation::from_matrix(m).expect("to_matrix is a rotation matrix");
                within!(
                    concat!("matrix/", $pn, "/quat -> matrix -> quat"),
                    r.angle_to(back) as f64,
                    T.angle,
                    r
                );
                assert_eq!(Rotation::from_mat4(r.to_mat4()), Ok(back));
                assert_eq!(Rotation::from_rows(r.to_rows()), Ok(back));
            }

            /// The sanity bound of a nearest rotation: `tr(Rᵀ M)` is at least that of the
            /// identity and of the three half turns about the axes.
            fn check_nearest(r: Rotation, mf: &[f64; 9]) {
                let rq = rot_core::f64::Rotation::from_quat_unchecked(
                    rot_core::glam::DQuat::from_array(arr(r)),
                );
                // Homogeneous in M: take it scaled to its largest entry (no overflow).
                let sc = max_abs(mf);
                let mf = &mf.map(|e| e / sc);
                let a = rq.to_matrix().transpose() * dmat(mf);
                let tr = a.x_axis.x + a.y_axis.y + a.z_axis.z;
                // tr(Cᵀ M) for C the identity or a half turn about an axis: ± sums of M's diagonal.
                let dm = dmat(mf);
                let e = [dm.x_axis.x, dm.y_axis.y, dm.z_axis.z];
                let cand = [
                    e[0] + e[1] + e[2],
                    e[0] - e[1] - e[2],
                    -e[0] + e[1] - e[2],
                    -e[0] - e[1] + e[2],
                ]
                .into_iter()
                .fold(f64::NEG_INFINITY, f64::max);
                let fro = norm(mf);
                within!(
                    concat!("matrix/", $pn, "/nearest rotation: tr(R^T M) deficit / |M|"),
                    (cand - tr) / fro,
                    16.0 * T.eps,
                    mf,
                    r
                );
            }

            /// `base`: for a perturbed rotation matrix, the rotation and the largest entry of the
            /// perturbation (including the rounding of the rotation's entries).
            pub fn run(x: &In<Real>, m: [Real; 9], base: Option<([f64; 4], f64)>) -> Out {
                let mf = m.map(f64::from);
                let fin = finite(&mf);
                let dev = deviation(&mf);
                let mut out = Out {
                    m: mf,
                    dev,
                    from_matrix: None,
                    orthonormalize: None,
                };
                let det = dmat(&mf).determinant();
                let tol = f64::from(Rotation::ORTHONORMAL_TOLERANCE);
                let res = Rotation::from_matrix(mat(&m));
                let rows = [[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]];
                assert_eq!(res, Rotation::from_rows(rows));
                assert_eq!(res, Rotation::try_from(mat(&m)));
                assert_eq!(
                    res,
                    Rotation::from_matrix_with_tolerance(mat(&m), Rotation::ORTHONORMAL_TOLERANCE)
                );
                // The deviation is computed in f64 by both sides; only its last bits differ.
                let near_tol = (dev - tol).abs() <= 1e-9 * tol;
                match res {
                    Err(Error::NonFinite) => assert!(!fin),
                    Err(Error::NotOrthonormal { deviation }) => {
                        assert!(
                            fin && (dev > tol || near_tol),
                            "{mf:?}: dev {dev:e} refused"
                        );
                        assert!(deviation > tol && !deviation.is_nan());
                        if dev.is_finite() {
                            within!(
                                concat!("matrix/", $pn, "/reported deviation (relative)"),
                                (deviation - dev).abs() / dev,
                                1e-9
                            );
                        }
                    }
                    Err(Error::Reflection) => {
                        assert!(fin && dev <= tol * (1.0 + 1e-9) && det < 0.0, "{mf:?}")
                    }
                    Err(e) => panic!("from_matrix({mf:?}): unexpected {e:?}"),
                    Ok(r) => {
                        assert!(
                            fin && dev <= tol * (1.0 + 1e-9) && det > 0.0,
                            "{mf:?} accepted"
                        );
                        let got = arr(r);
                        within!(
                            concat!("matrix/", $pn, "/from_matrix unit"),
                            crate::unit_err(&got),
                            T.unit,
                            mf
                        );
                        assert!(got[3] >= 0.0);
                        // Within about the deviation of the nearest rotation.
                        let nearest =
                            Rotation::from_matrix_orthonormalize(mat(&m)).expect("nearest");
                        let gap = r.angle_to(nearest) as f64;
                        within!(
                            concat!(
                                "matrix/",
                                $pn,
                                "/from_matrix vs nearest rotation, minus 4 x the deviation"
                            ),
                            gap - 4.0 * dev,
                            T.angle,
                            mf,
                            dev
                        );
                        // Measured only: the constant of "within about the deviation".
                        if dev > 1e3 * T.eps {
                            within!(
                                concat!(
                                    "matrix/",
                                    $pn,
                                    "/from_matrix vs nearest rotation / deviation"
                                ),
                                gap / dev,
                                f64::INFINITY
                            );
                        }
                        views(r);
                        out.from_matrix = Some(got);
                    }
                }
                // 4x4: the same matrix, with the translation of the input.
                let m4 = Mat4::from_mat3(mat(&m));
                assert_eq!(Rotation::from_mat4(m4), res);
                let mut m4t = m4;
                m4t.w_axis = Vec4::new(x.t[0], x.t[1], x.t[2], 1.0);
                let tf = x.t.map(f64::from);
                let r4 = Rotation::from_mat4(m4t);
                if !(fin && finite(&tf)) {
                    assert_eq!(r4, Err(Error::NonFinite));
                } else if max_abs(&tf) > tol {
                    assert_eq!(r4, Err(Error::NotRotationMat4));
                } else {
                    assert_eq!(r4, res);
                }
                with_tolerance(&m, &mf, x.tol, dev, det);
                out.orthonormalize = orthonormalize(base, &m, &mf, det);
                basis(&m, &mf);
                // The lecture's Rx, Ry, Rz, against the quaternion path.
                if x.s.is_finite() {
                    let ms = [rx(x.s), ry(x.s), rz(x.s)];
                    let rs = [
                        Rotation::from_rotation_x(x.s),
                        Rotation::from_rotation_y(x.s),
                        Rotation::from_rotation_z(x.s),
                    ];
                    for (a, r) in ms.iter().zip(rs) {
                        let af = a.to_cols_array().map(f64::from);
                        let bf = r.to_matrix().to_cols_array().map(f64::from);
                        let d: Vec<f64> = af.iter().zip(&bf).map(|(p, q)| p - q).collect();
                        within!(
                            concat!("matrix/", $pn, "/rx ry rz vs quaternion"),
                            max_abs(&d),
                            T.angle,
                            x.s
                        );
                        within!(
                            concat!("matrix/", $pn, "/rx ry rz orthonormal"),
                            deviation(&a.transpose().to_cols_array().map(f64::from)),
                            2.0 * T.unit
                        );
                    }
                }
                out
            }

            /// The reciprocal condition number `|det| / (|M|_F |cof M|_F)` of M (row-major `mf`)
            /// scaled by its largest entry, and that determinant: rot-core's one singularity
            /// rule, computed here in f64 (0 for a zero or non-finite M).
            fn rcond_det(mf: &[f64; 9], det: f64) -> (f64, f64) {
                let sc = max_abs(mf);
                if !(finite(mf) && sc > 0.0) {
                    return (0.0, det);
                }
                let d = dmat(&mf.map(|e| e / sc));
                let (a, b, c) = (d.x_axis, d.y_axis, d.z_axis);
                let cof = DMat3::from_cols(b.cross(c), c.cross(a), a.cross(b));
                let fro = |m: DMat3| norm(&m.to_cols_array());
                let rc = d.determinant().abs() / (fro(d) * fro(cof));
                (if rc.is_nan() { 0.0 } else { rc }, d.determinant())
            }

            fn with_tolerance(m: &[Real; 9], mf: &[f64; 9], tol: Real, dev: f64, det: f64) {
                let res = Rotation::from_matrix_with_tolerance(mat(m), tol);
                let tf = f64::from(tol);
                match res {
                    Err(Error::NonFinite) => assert!(!finite(mf)),
                    Err(Error::OutOfRange { .. }) => assert!(finite(mf) && !(tf >= 0.0)),
                    Err(Error::NotOrthonormal { deviation }) => {
                        assert!(finite(mf) && tf >= 0.0);
                        // Refused over the tolerance, or (a huge tolerance letting through a
                        // matrix whose quaternion candidate overflows) with a finite deviation.
                        assert!(
                            deviation > tf || deviation.is_infinite() || dev > 1.0,
                            "{mf:?} tol {tf:e}"
                        );
                    }
                    // Whether M is singular, and the sign of det M when it is nearly so, are
                    // decided by the one rule (the reciprocal condition number).
                    Err(Error::Reflection) => {
                        let (rcond, det) = rcond_det(mf, det);
                        assert!(det < 0.0 || rcond <= NEAR_SINGULAR * T.eps, "{mf:?}")
                    }
                    // Only a tolerance near 1/3 or above lets a nearly singular M through
                    // (MᵀM − I of a singular M has the eigenvalue −1: an entry ≥ 1/3).
                    Err(Error::Singular) => {
                        let (rcond, _) = rcond_det(mf, det);
                        assert!(
                            tf >= 0.3 && rcond <= NEAR_SINGULAR * T.eps,
                            "{mf:?} tol {tf:e}: rcond {rcond:e} called singular"
                        )
                    }
                    Err(e) => panic!("from_matrix_with_tolerance: unexpected {e:?}"),
                    Ok(r) => {
                        assert!(tf >= 0.0 && (dev <= tf * (1.0 + 1e-9) || dev.is_nan()));
                        let got = arr(r);
                        assert!(finite(&got), "{mf:?} tol {tf:e}: {got:?}");
                        // Any tolerance: the pivot quaternion is normalised.
                        within!(
                            concat!("matrix/", $pn, "/from_matrix_with_tolerance unit"),
                            crate::unit_err(&got),
                            T.unit,
                            mf,
                            tf
                        );
                    }
                }
            }

            fn orthonormalize(
                base: Option<([f64; 4], f64)>,
                m: &[Real; 9],
                mf: &[f64; 9],
                det: f64,
            ) -> Option<[f64; 4]> {
                let res = Rotation::from_matrix_orthonormalize(mat(m));
                let (rcond, det) = rcond_det(mf, det);
                match res {
                    Err(Error::NonFinite) => {
                        assert!(!finite(mf));
                        None
                    }
                    Err(Error::Singular) => {
                        assert!(
                            rcond <= NEAR_SINGULAR * T.eps,
                            "{mf:?}: rcond {rcond:e} called singular"
                        );
                        None
                    }
                    Err(Error::Reflection) => {
                        assert!(det < 0.0 || rcond <= NEAR_SINGULAR * T.eps, "{mf:?}");
                        None
                    }
                    Err(e) => panic!("from_matrix_orthonormalize: unexpected {e:?}"),
                    Ok(r) => {
                        assert!(det > 0.0 || rcond <= NEAR_SINGULAR * T.eps, "{mf:?}");
                        let got = arr(r);
                        assert!(finite(&got));
                        within!(
                            concat!("matrix/", $pn, "/orthonormalize unit"),
                            crate::unit_err(&got),
                            T.unit,
                            mf
                        );
                        check_nearest(r, mf);
                        // A rotation perturbed by E (then scaled): within |E| of the rotation.
                        if let Some((base, e)) = base {
                            if e <= 0.1 {
                                within!(
                                    concat!(
                                        "matrix/",
                                        $pn,
                                        "/orthonormalize of a perturbed rotation, minus 2|E|"
                                    ),
                                    angle(base, got) - 2.0 * 3.0 * e,
                                    T.angle,
                                    mf
                                );
                            }
                        }
                        views(r);
                        Some(got)
                    }
                }
            }

            /// `from_basis` / `from_axes` on the rows of M.
            fn basis(m: &[Real; 9], mf: &[f64; 9]) {
                let v = |i: usize| Vec3::new(m[3 * i], m[3 * i + 1], m[3 * i + 2]);
                let (a, b, c) = (v(0), v(1), v(2));
                let res = Rotation::from_basis(a, b, c);
                assert_eq!(res, Rotation::from_axes(a, b, c).map(Rotation::inverse));
                let tol = f64::from(Rotation::BASIS_TOLERANCE);
                // The Gram matrix of the rows: M Mᵀ.
                let d = dmat(mf);
                let g = d * d.transpose() - DMat3::IDENTITY;
                let dev = max_abs(&g.to_cols_array());
                let dev = if dev.is_nan() { f64::INFINITY } else { dev };
                let near_tol = (dev - tol).abs() <= 1e-9 * tol;
                match res {
                    Err(Error::NonFinite) => assert!(!finite(mf)),
                    Err(Error::NotOrthonormal { deviation }) => {
                        assert!(finite(mf) && (dev > tol || near_tol) && deviation > tol)
                    }
                    Err(Error::Reflection) => assert!(d.determinant() < 0.0),
                    Err(e) => panic!("from_basis: unexpected {e:?}"),
                    Ok(r) => {
                        assert!(dev <= tol * (1.0 + 1e-9) && d.determinant() > 0.0);
                        within!(
                            concat!("matrix/", $pn, "/from_basis unit"),
                            crate::unit_err(&arr(r)),
                            T.unit,
                            mf
                        );
                        // r takes a, b, c onto x, y, z (to within the deviation).
                        let rq = rot_core::f64::Rotation::from_quat_unchecked(
                            rot_core::glam::DQuat::from_array(arr(r)),
                        );
                        for (i, e) in [DVec3::X, DVec3::Y, DVec3::Z].into_iter().enumerate() {
                            let row = DVec3::new(mf[3 * i], mf[3 * i + 1], mf[3 * i + 2]);
                            within!(
                                concat!(
                                    "matrix/",
                                    $pn,
                                    "/from_basis takes a, b, c to x, y, z, minus 4 x the deviation"
                                ),
                                (rq * row - e).length() - 4.0 * dev,
                                T.angle,
                                mf
                            );
                        }
                    }
                }
            }
        }
    };
}

checks!(single, f32, "f32", crate::TOL32);
checks!(double, f64, "f64", crate::TOL64);

/// The fuzz target.
pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    let mode = data.first().copied().unwrap_or(0);
    if mode & 1 == 1 {
        let x = read::<f64>(&mut b);
        let (m, base) = double::build(&x);
        double::run(&x, m, base);
        return;
    }
    let x = read::<f32>(&mut b);
    let (m, base) = single::build(&x);
    let o32 = single::run(&x, m, base);
    let x64 = In {
        mode: x.mode,
        k: x.k,
        q: crate::widen(x.q),
        m: crate::widen(x.m),
        s: f64::from(x.s),
        tol: f64::from(x.tol),
        t: crate::widen(x.t),
    };
    let o64 = double::run(&x64, crate::widen(m), base);
    if let (Some(p), Some(q)) = (o32.from_matrix, o64.from_matrix) {
        // A matrix off orthonormal has no exact rotation: when the largest pivots are close, the
        // two precisions may pick different ones, whose estimates differ by about the deviation.
        within!(
            "matrix/from_matrix f32 vs f64, minus 2 x the deviation",
            angle(p, q) - 2.0 * o64.dev,
            VS_F64,
            o32.m
        );
    }
    // The nearest rotation is well-conditioned for a slightly perturbed rotation matrix.
    let perturbed = x.mode >> 1 & 3 == 1 || x.mode >> 1 & 3 == 3;
    if let (true, Some(p), Some(q)) = (
        perturbed && x.k % 64 >= 4,
        o32.orthonormalize,
        o64.orthonormalize,
    ) {
        within!(
            "matrix/orthonormalize f32 vs f64",
            angle(p, q),
            VS_F64,
            o32.m
        );
    }
}
