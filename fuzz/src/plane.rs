//! Target `plane`: spherical coordinates (`Spherical::new`, `from_cartesian`, `to_cartesian`,
//! `direction`) and 2D rotations (`Rotation2::from_angle`, `angle`, `from_cos_sin`,
//! `cos_sin`, `from_matrix`, `from_matrix_with_tolerance`, `from_matrix_orthonormalize`,
//! `from_rows`, `to_matrix`, `to_rows`, `inverse`, `rotate`).
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone; bits 1-2: 0 the
//! raw numbers, 1 `v` on the polar axis, 2 `v` scaled by `2^-k`, 3 the 2x2 matrix a rotation
//! by `a` plus a perturbation of `2^-k`), a byte `k`, then the numbers `v[3]`, `r`, `theta`,
//! `phi`, `c`, `s`, `m[4]` (row-major), `tol`, `a`, `u[2]` (a vector to rotate).

use crate::{circular, within, Bytes, Num, VS_F64};

/// The inputs in one precision.
pub struct In<T> {
    mode: u8,
    k: u8,
    v: [T; 3],
    sph: [T; 3],
    cs: [T; 2],
    m: [T; 4],
    tol: T,
    a: T,
    u: [T; 2],
}

/// What one precision computed, for the comparison.
pub struct Out {
    v: [f64; 3],
    m: [f64; 4],
    /// `(r, θ, φ)` of `from_cartesian(v)`.
    spherical: Option<[f64; 3]>,
    /// The angle of `from_cos_sin(c, s)`.
    cos_sin: Option<f64>,
    /// The angle of `from_matrix_orthonormalize(m)`.
    nearest: Option<f64>,
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    In {
        mode: b.u8(),
        k: b.u8(),
        v: crate::reals(b),
        sph: crate::reals(b),
        cs: crate::reals(b),
        m: crate::reals(b),
        tol: T::read(b),
        a: T::read(b),
        u: crate::reals(b),
    }
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{In, Out};
            use crate::{circular, finite, max_abs, norm, within, Num};
            use core::$p::consts::PI;
            use rot_core::$p::{Mat2, Real, Rotation, Rotation2, Spherical, Vec2, Vec3};
            use rot_core::{Error, SphericalSingularity};

            const T: crate::Tol = $tol;

            /// `v` and the 2x2 matrix after the mode (see the module documentation).
            pub fn prepare(x: &In<Real>) -> ([Real; 3], [Real; 4]) {
                let scale = (2.0 as Real).powi(-i32::from(x.k % 64));
                let (mut v, mut m) = (x.v, x.m);
                match x.mode >> 1 & 3 {
                    1 => {
                        v[0] = 0.0;
                        v[1] = if x.k & 1 == 0 { 0.0 } else { -0.0 };
                    }
                    2 => v = v.map(|c| c * scale),
                    3 => {
                        let r = Rotation2::from_angle(if x.a.is_finite() { x.a } else { 0.0 });
                        let rows = r.to_rows();
                        for (i, e) in m.iter_mut().enumerate() {
                            *e = rows[i / 2][i % 2] + (x.m[i].bits_unit() as Real) * scale;
                        }
                    }
                    _ => {}
                }
                (v, m)
            }

            fn unit2(r: Rotation2) -> f64 {
                let (c, s) = r.cos_sin();
                crate::unit_err(&[f64::from(c), f64::from(s)])
            }

            fn spherical(v: [Real; 3], out: &mut Out) {
                let vf = v.map(f64::from);
                let res = Spherical::from_cartesian(Vec3::from_array(v));
                let len = norm(&vf);
                match res {
                    Err(Error::NonFinite) => assert!(!finite(&vf)),
                    Err(Error::OutOfRange { .. }) => {
                        assert!(finite(&vf) && len >= T.max * (1.0 - 4.0 * T.eps), "{vf:?}")
                    }
                    Err(e) => panic!("from_cartesian: unexpected {e:?}"),
                    Ok((s, flag)) => {
                        assert!(finite(&vf) && len <= T.max * (1.0 + 4.0 * T.eps), "{vf:?}");
                        let (r, th, ph) = (f64::from(s.r), f64::from(s.theta), f64::from(s.phi));
                        assert!(r >= 0.0 && (0.0..=f64::from(PI)).contains(&th));
                        assert!(ph > -f64::from(PI) && ph <= f64::from(PI), "phi {ph}");
                        let expected = if max_abs(&vf) == 0.0 {
                            SphericalSingularity::Origin
                        } else if vf[0] == 0.0 && vf[1] == 0.0 {
                            SphericalSingularity::Pole
                        } else {
                            SphericalSingularity::None
                        };
                        assert_eq!(flag, expected, "{vf:?}");
                        if flag.is_singular() {
                            assert_eq!(s.phi, 0.0);
                        }
                        if flag == SphericalSingularity::Origin {
                            assert_eq!((s.r, s.theta), (0.0, 0.0));
                        }
                        within!(
                            concat!("plane/", $pn, "/from_cartesian r (relative)"),
                            (r - len).abs() / (len + 1e-300),
                            2.0 * T.eps + T.tiny / (len + 1e-300),
                            vf
                        );
                        within!(
                            concat!("plane/", $pn, "/direction unit"),
                            crate::unit_err(&s.direction().to_array().map(f64::from)),
                            T.unit,
                            vf
                        );
                        // Back to Cartesian: the point itself, to the angles' rounding.
                        let back = s.to_cartesian().to_array().map(f64::from);
                        assert!(finite(&back), "{vf:?} -> {back:?}");
                        let d: Vec<f64> = back.iter().zip(&vf).map(|(a, b)| a - b).collect();
                        within!(
                            concat!("plane/", $pn, "/to_cartesian(from_cartesian(v)) (relative)"),
                            norm(&d) / (len + 1e-300),
                            T.angle + 16.0 * T.tiny / (len + 1e-300),
                            vf
                        );
                        out.spherical = Some([r, th, ph]);
                    }
                }
            }

            fn spherical_new(p: [Real; 3]) {
                let pf = p.map(f64::from);
                match Spherical::new(p[0], p[1], p[2]) {
                    Err(Error::NonFinite) => assert!(!finite(&pf)),
                    Err(Error::OutOfRange { .. }) => assert!(finite(&pf) && pf[0] < 0.0),
                    Err(e) => panic!("Spherical::new: unexpected {e:?}"),
                    Ok(s) => {
                        assert!(finite(&pf) && pf[0] >= 0.0);
                        assert_eq!([s.r, s.theta, s.phi], p);
                        let dir = s.direction().to_array().map(f64::from);
                        within!(
                            concat!("plane/", $pn, "/direction unit"),
                            crate::unit_err(&dir),
                            T.unit,
                            pf
                        );
                        let c = s.to_cartesian().to_array().map(f64::from);
                        assert!(finite(&c), "{pf:?} -> {c:?}");
                        // The canonical form of the same point.
                        if pf[0] >= f64::from(Real::MIN_POSITIVE) / T.eps && pf[0] <= T.max / 2.0 {
                            let (t, _) = Spherical::from_cartesian(s.to_cartesian()).unwrap();
                            let d2 = t.direction().to_array().map(f64::from);
                            let diff: Vec<f64> = d2.iter().zip(&dir).map(|(a, b)| a - b).collect();
                            within!(
                                concat!("plane/", $pn, "/canonical form: same direction"),
                                norm(&diff),
                                2.0 * T.angle,
                                pf
                            );
                        }
                    }
                }
            }

            fn rot2_views(r: Rotation2, u: [Real; 2]) {
                within!(
                    concat!("plane/", $pn, "/Rotation2 unit"),
                    unit2(r),
                    T.unit,
                    r
                );
                let a = r.angle();
                assert!(a > -PI && a <= PI, "{r:?}: angle {a}");
                let (c, s) = r.cos_sin();
                assert_eq!(r.to_rows(), [[c, -s], [s, c]]);
                assert_eq!(
                    r.to_matrix(),
                    Mat2::from_cols(Vec2::new(c, s), Vec2::new(-s, c))
                );
                assert_eq!(Mat2::from(r), r.to_matrix());
                let i = r.inverse() * r;
                within!(
                    concat!("plane/", $pn, "/Rotation2 inverse * r"),
                    f64::from(i.angle()).abs(),
                    T.angle,
                    r
                );
                let mut t = r;
                t *= r.inverse();
                assert_eq!(t, r * r.inverse());
                let uf = u.map(f64::from);
                let ru = r * Vec2::from_array(u);
                assert_eq!(
                    ru.to_array().map(Real::to_bits),
                    r.rotate(Vec2::from_array(u)).to_array().map(Real::to_bits)
                );
                let len = norm(&uf);
                if finite(&uf) && len <= T.max * (1.0 - 4.0 * T.eps) {
                    let got = ru.to_array().map(f64::from);
                    assert!(finite(&got), "{r:?} * {uf:?} = {got:?}");
                    within!(
                        concat!("plane/", $pn, "/|R u| = |u| (relative)"),
                        (norm(&got) - len).abs() / (len + 1e-300),
                        4.0 * T.eps + 8.0 * T.tiny / (len + 1e-300),
                        r,
                        uf
                    );
                }
                let back = Rotation2::from_matrix(r.to_matrix()).expect("a rotation matrix");
                within!(
                    concat!("plane/", $pn, "/Rotation2 matrix round trip"),
                    circular(f64::from(back.angle()), f64::from(a)),
                    T.angle,
                    r
                );
            }

            /// Checks the 2x2 matrix constructors; returns the angle of the nearest rotation.
            fn matrices(m: [Real; 4], tol: Real, u: [Real; 2]) -> Option<f64> {
                let mf = m.map(f64::from);
                let mat = Mat2::from_cols_array(&[m[0], m[2], m[1], m[3]]);
                let fin = finite(&mf);
                let dev = {
                    let (a0, a1, b0, b1) = (mf[0], mf[2], mf[1], mf[3]);
                    let e = [
                        a0 * a0 + a1 * a1 - 1.0,
                        b0 * b0 + b1 * b1 - 1.0,
                        a0 * b0 + a1 * b1,
                    ];
                    let d = max_abs(&e);
                    if d.is_nan() {
                        f64::INFINITY
                    } else {
                        d
                    }
                };
                let det = mf[0] * mf[3] - mf[1] * mf[2];
                // The determinant of m scaled to its largest entry (no underflow, no overflow).
                let sdet = {
                    let sc = max_abs(&mf);
                    let s = mf.map(|e| e / sc);
                    s[0] * s[3] - s[1] * s[2]
                };
                let res = Rotation2::from_matrix(mat);
                assert_eq!(res, Rotation2::from_rows([[m[0], m[1]], [m[2], m[3]]]));
                assert_eq!(res, Rotation2::try_from(mat));
                let tol0 = f64::from(Rotation::ORTHONORMAL_TOLERANCE);
                match res {
                    Err(Error::NonFinite) => assert!(!fin),
                    Err(Error::NotOrthonormal { deviation }) => {
                        assert!(fin && deviation > tol0 && dev >= tol0 * (1.0 - 1e-9))
                    }
                    Err(Error::Reflection) => assert!(det < 0.0),
                    Err(e) => panic!("Rotation2::from_matrix: unexpected {e:?}"),
                    Ok(r) => {
                        assert!(fin && dev <= tol0 * (1.0 + 1e-9) && det > 0.0, "{mf:?}");
                        rot2_views(r, u);
                    }
                }
                let tf = f64::from(tol);
                match Rotation2::from_matrix_with_tolerance(mat, tol) {
                    Err(Error::NonFinite) => assert!(!fin),
                    Err(Error::OutOfRange { .. }) => assert!(fin && !(tf >= 0.0)),
                    Err(Error::NotOrthonormal { deviation }) => {
                        assert!(deviation > tf || deviation.is_infinite())
                    }
                    Err(Error::Reflection) => assert!(det < 0.0 || dev > 1.0),
                    Err(Error::Singular) => assert!(tf >= 1.0 - 1e-9),
                    Err(e) => panic!("Rotation2::from_matrix_with_tolerance: unexpected {e:?}"),
                    Ok(r) => within!(
                        concat!("plane/", $pn, "/Rotation2 with tolerance unit"),
                        unit2(r),
                        T.unit,
                        mf,
                        tf
                    ),
                }
                match Rotation2::from_matrix_orthonormalize(mat) {
                    Err(Error::NonFinite) => {
                        assert!(!fin);
                        None
                    }
                    Err(Error::Singular) => {
                        // det = 0 (of the scaled matrix), or the nearest-rotation vector is 0.
                        None
                    }
                    Err(Error::Reflection) => {
                        assert!(sdet < 0.0 || sdet.abs() <= 4.0 * T.eps, "{mf:?}");
                        None
                    }
                    Err(e) => panic!("Rotation2::from_matrix_orthonormalize: unexpected {e:?}"),
                    Ok(r) => {
                        rot2_views(r, u);
                        // The nearest rotation: the direction of (m00 + m11, m10 − m01).
                        let sc = max_abs(&mf);
                        let (c, s) = (mf[0] / sc + mf[3] / sc, mf[2] / sc - mf[1] / sc);
                        within!(
                            concat!(
                                "plane/",
                                $pn,
                                "/Rotation2 nearest rotation, /(|m| / |(m00+m11, m10-m01)|)"
                            ),
                            circular(f64::from(r.angle()), s.atan2(c)) * norm(&[c, s])
                                / norm(&mf.map(|e| e / sc)),
                            T.angle,
                            mf
                        );
                        Some(f64::from(r.angle()))
                    }
                }
            }

            pub fn run(x: &In<Real>) -> Out {
                let (v, m) = prepare(x);
                let mut out = Out {
                    v: v.map(f64::from),
                    m: m.map(f64::from),
                    spherical: None,
                    cos_sin: None,
                    nearest: None,
                };
                spherical(v, &mut out);
                spherical_new(x.sph);
                // Rotation2 from an angle and from (cos, sin).
                if x.a.is_finite() {
                    let r = Rotation2::from_angle(x.a);
                    rot2_views(r, x.u);
                    let af = f64::from(x.a);
                    if af.abs() <= 1e6 {
                        // (The reference reduces a mod 2π in f64: 4ε·|a| of its own.)
                        within!(
                            concat!("plane/", $pn, "/Rotation2 angle"),
                            circular(f64::from(r.angle()), af) - 4.0 * f64::EPSILON * af.abs(),
                            T.angle,
                            af
                        );
                    }
                }
                let [c, s] = x.cs;
                let cf = x.cs.map(f64::from);
                match Rotation2::from_cos_sin(c, s) {
                    Err(Error::NonFinite) => assert!(!finite(&cf)),
                    Err(Error::ZeroNorm) => assert!(finite(&cf) && max_abs(&cf) == 0.0),
                    Err(e) => panic!("from_cos_sin: unexpected {e:?}"),
                    Ok(r) => {
                        rot2_views(r, x.u);
                        within!(
                            concat!("plane/", $pn, "/from_cos_sin angle"),
                            circular(f64::from(r.angle()), cf[1].atan2(cf[0])),
                            T.angle,
                            cf
                        );
                        out.cos_sin = Some(f64::from(r.angle()));
                    }
                }
                out.nearest = matrices(m, x.tol, x.u);
                out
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
    let x64 = In {
        mode: 0,
        k: x.k,
        v: o32.v,
        sph: crate::widen(x.sph),
        cs: crate::widen(x.cs),
        m: o32.m,
        tol: f64::from(x.tol),
        a: f64::from(x.a),
        u: crate::widen(x.u),
    };
    let o64 = double::run(&x64);
    if let (Some(p), Some(q)) = (o32.spherical, o64.spherical) {
        within!(
            "plane/from_cartesian r f32 vs f64 (relative)",
            (p[0] - q[0]).abs() / (q[0] + 1e-300),
            3e-7 + crate::TOL32.tiny / (q[0] + 1e-300),
            o32.v
        );
        within!(
            "plane/from_cartesian theta f32 vs f64",
            (p[1] - q[1]).abs(),
            VS_F64,
            o32.v
        );
        within!(
            "plane/from_cartesian phi f32 vs f64",
            circular(p[2], q[2]),
            VS_F64,
            o32.v
        );
    }
    if let (Some(p), Some(q)) = (o32.cos_sin, o64.cos_sin) {
        within!(
            "plane/from_cos_sin f32 vs f64",
            circular(p, q),
            VS_F64,
            x.cs
        );
    }
    if let (Some(p), Some(q)) = (o32.nearest, o64.nearest) {
        // Well-conditioned when (m00 + m11, m10 − m01) is not small against |m|.
        let m = o32.m;
        let sc = crate::max_abs(&m);
        let (c, s) = ((m[0] + m[3]) / sc, (m[2] - m[1]) / sc);
        if crate::norm(&[c, s]) > 0.1 {
            within!(
                "plane/Rotation2 nearest rotation f32 vs f64",
                circular(p, q),
                VS_F64,
                m
            );
        }
    }
}
