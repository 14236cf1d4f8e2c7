//! Target `quat`: the quaternion constructors and views of `Rotation` — `from_quat`,
//! `from_xyzw`, `from_wxyz`, `TryFrom<Quat>`, `to_quat`, `to_xyzw`, `to_wxyz`, `canonical`,
//! `inverse`, `angle`, `angle_to`, `approx_eq`, composition, rotating vectors,
//! `from_rotation_x/y/z`, `from_rotation_arc` — and the general `quat_exp`, `quat_ln`.
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone), then the
//! numbers `q[4]` (the quaternion, `[x, y, z, w]`), `p[4]` (a second one), `v[3]` (a vector to
//! rotate), `a` (an angle), `u[3]`, `w[3]` (the vectors of `from_rotation_arc`).

use crate::{angle, norm, unit, within, Bytes, Num, VS_F64};

/// What one precision computed, in `f64`, for the comparison.
pub struct Out {
    /// `from_quat(q)`.
    rot: Option<[f64; 4]>,
    /// `from_quat(p) * from_quat(q)`.
    prod: Option<[f64; 4]>,
    /// `from_quat(q) * v`.
    rotated: Option<[f64; 3]>,
    /// `from_rotation_x/y/z(a)`.
    axes: Option<[[f64; 4]; 3]>,
    /// `from_rotation_arc(u, w)`.
    arc: Option<[f64; 4]>,
}

/// The inputs, in one precision.
pub struct In<T> {
    q: [T; 4],
    p: [T; 4],
    v: [T; 3],
    a: T,
    u: [T; 3],
    w: [T; 3],
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    In {
        q: crate::reals(b),
        p: crate::reals(b),
        v: crate::reals(b),
        a: T::read(b),
        u: crate::reals(b),
        w: crate::reals(b),
    }
}

fn widen(x: &In<f32>) -> In<f64> {
    In {
        q: crate::widen(x.q),
        p: crate::widen(x.p),
        v: crate::widen(x.v),
        a: f64::from(x.a),
        u: crate::widen(x.u),
        w: crate::widen(x.w),
    }
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{In, Out};
            use crate::{angle, finite, max_abs, norm, unit, unit_err, within};
            use rot_core::$p::{quat_exp, quat_ln, Quat, Real, Rotation, Vec3};
            use rot_core::Error;

            const T: crate::Tol = $tol;

            fn arr(r: Rotation) -> [f64; 4] {
                r.to_xyzw().map(f64::from)
            }

            /// Checks `from_quat` and its twins on `q`; the rotation if `q` is one.
            fn constructors(q: [Real; 4]) -> Option<Rotation> {
                let qf = q.map(f64::from);
                let res = Rotation::from_quat(Quat::from_array(q));
                let [x, y, z, w] = q;
                assert_eq!(res, Rotation::from_xyzw(x, y, z, w));
                assert_eq!(res, Rotation::from_wxyz(w, x, y, z));
                assert_eq!(res, Rotation::try_from(Quat::from_array(q)));
                match res {
                    Err(e) => {
                        let expected = if !finite(&qf) {
                            Error::NonFinite
                        } else {
                            Error::ZeroNorm
                        };
                        assert_eq!(e, expected, "from_quat({qf:?})");
                        assert!(expected == Error::NonFinite || max_abs(&qf) == 0.0);
                        None
                    }
                    Ok(r) => {
                        let got = arr(r);
                        assert!(finite(&qf) && max_abs(&qf) > 0.0, "{qf:?} accepted");
                        assert!(finite(&got), "from_quat({qf:?}) = {got:?}");
                        within!(
                            concat!("quat/", $pn, "/from_quat unit"),
                            unit_err(&got),
                            T.unit,
                            qf
                        );
                        // The same direction (and sign) as q.
                        let dir = unit(qf).unwrap();
                        let dot: f64 = dir.iter().zip(&got).map(|(a, b)| a * b).sum();
                        assert!(dot > 0.0, "from_quat flipped the sign: {qf:?} -> {got:?}");
                        within!(
                            concat!("quat/", $pn, "/from_quat direction"),
                            angle(dir, got),
                            T.angle,
                            qf
                        );
                        // The views.
                        assert_eq!(r.to_quat().to_array(), r.to_xyzw());
                        assert_eq!(r.to_wxyz(), [r.to_xyzw()[3], x_of(r), y_of(r), z_of(r)]);
                        assert_eq!(Quat::from(r), r.to_quat());
                        assert_eq!(*r.as_ref(), r.to_quat());
                        Some(r)
                    }
                }
            }

            fn x_of(r: Rotation) -> Real {
                r.to_quat().x
            }
            fn y_of(r: Rotation) -> Real {
                r.to_quat().y
            }
            fn z_of(r: Rotation) -> Real {
                r.to_quat().z
            }

            /// `canonical`, `inverse`, `angle`, `angle_to`, `approx_eq` of a valid rotation.
            fn views(r: Rotation) {
                let c = r.canonical();
                assert!(c == r || c == -r);
                let cq = c.to_quat();
                let first = [cq.w, cq.x, cq.y, cq.z].into_iter().find(|&x| x != 0.0);
                assert!(first.is_none_or(|x| x > 0.0), "canonical {cq:?}");
                assert_eq!(c.canonical(), c);
                let a = r.angle();
                assert!(
                    (0.0..=core::f64::consts::PI as Real).contains(&a),
                    "angle {a}"
                );
                assert_eq!(a, (-r).angle());
                assert_eq!(a, r.inverse().angle());
                within!(
                    concat!("quat/", $pn, "/inverse * r"),
                    (r.inverse() * r).angle() as f64,
                    T.angle
                );
                within!(
                    concat!("quat/", $pn, "/angle_to self"),
                    r.angle_to(r) as f64,
                    T.angle
                );
                assert!(r.approx_eq(-r, T.angle as Real));
                assert_eq!(r.angle_to(Rotation::IDENTITY), a);
            }

            pub fn run(x: &In<Real>) -> Out {
                let r = constructors(x.q);
                let s = constructors(x.p);
                let mut out = Out {
                    rot: r.map(arr),
                    prod: None,
                    rotated: None,
                    axes: None,
                    arc: None,
                };
                if let Some(r) = r {
                    views(r);
                    let v = Vec3::from_array(x.v);
                    let rv = r * v;
                    assert_eq!(
                        rv.to_array().map(Real::to_bits),
                        r.rotate(v).to_array().map(Real::to_bits)
                    );
                    let vf = x.v.map(f64::from);
                    let len = norm(&vf);
                    // Each component of R v is at most |v|: finite input with |v| below MAX
                    // (by more than the rounding of |q|) gives finite output; an overflow to
                    // inf or NaN would be a silent failure.
                    if finite(&vf) && !rv.is_nan() || !finite(&vf) {
                    } else {
                        panic!("{r:?} * {vf:?} is NaN");
                    }
                    if finite(&vf) && len <= T.max * (1.0 - 8.0 * T.eps) {
                        let got = rv.to_array().map(f64::from);
                        assert!(finite(&got), "{r:?} * {vf:?} = {got:?}");
                        // |R v| = |q|²|v| (|q|² within 4ε of 1, from_quat keeps such q as they
                        // are), plus the relative rounding and that of subnormals.
                        within!(
                            concat!("quat/", $pn, "/|R v| - |v| (relative)"),
                            (norm(&got) - len).abs() / (len + 1e-300),
                            8.0 * T.eps + 16.0 * T.tiny / (len + 1e-300),
                            r,
                            vf,
                            got
                        );
                        out.rotated = Some(got);
                    }
                }
                if let (Some(r), Some(s)) = (r, s) {
                    let sr = s * r;
                    let mut t = s;
                    t *= r;
                    assert_eq!(sr, t);
                    let got = arr(sr);
                    within!(
                        concat!("quat/", $pn, "/product unit"),
                        unit_err(&got),
                        2.0 * T.unit
                    );
                    within!(
                        concat!("quat/", $pn, "/(s r) r^-1 = s"),
                        (sr * r.inverse()).angle_to(s) as f64,
                        T.angle
                    );
                    out.prod = Some(got);
                }
                if x.a.is_finite() {
                    let rs = [
                        Rotation::from_rotation_x(x.a),
                        Rotation::from_rotation_y(x.a),
                        Rotation::from_rotation_z(x.a),
                    ];
                    for (k, r) in rs.iter().enumerate() {
                        let mut axis = [0.0; 3];
                        axis[k] = 1.0;
                        assert_eq!(
                            Ok(*r),
                            Rotation::from_axis_angle(Vec3::from_array(axis), x.a)
                        );
                        within!(
                            concat!("quat/", $pn, "/from_rotation_xyz unit"),
                            unit_err(&arr(*r)),
                            T.unit
                        );
                    }
                    out.axes = Some(rs.map(arr));
                }
                arc(x, &mut out);
                exp_ln(x.q);
                exp_ln(x.p);
                out
            }

            fn arc(x: &In<Real>, out: &mut Out) {
                let (uf, wf) = (x.u.map(f64::from), x.w.map(f64::from));
                let res = Rotation::from_rotation_arc(Vec3::from_array(x.u), Vec3::from_array(x.w));
                let (du, dw) = (unit(uf), unit(wf));
                match res {
                    Err(Error::NonFinite) => assert!(!finite(&uf) || !finite(&wf)),
                    Err(Error::ZeroNorm) => assert!(max_abs(&uf) == 0.0 || max_abs(&wf) == 0.0),
                    Err(e) => panic!("from_rotation_arc: unexpected {e:?}"),
                    Ok(r) => {
                        let (du, dw) = (du.unwrap(), dw.unwrap());
                        let got = arr(r);
                        within!(
                            concat!("quat/", $pn, "/from_rotation_arc unit"),
                            unit_err(&got),
                            T.unit,
                            uf,
                            wf
                        );
                        // The residual |R û − ŵ|, in f64.
                        let q = rot_core::f64::Rotation::from_quat_unchecked(
                            rot_core::glam::DQuat::from_array(got),
                        );
                        let ru = (q * rot_core::glam::DVec3::from_array(du)).to_array();
                        let res: Vec<f64> = ru.iter().zip(&dw).map(|(a, b)| a - b).collect();
                        within!(
                            concat!("quat/", $pn, "/from_rotation_arc residual"),
                            norm(&res),
                            T.angle,
                            uf,
                            wf,
                            got
                        );
                        // Smallest: the axis is perpendicular to both (angle = the angle between).
                        let cos: f64 = du.iter().zip(&dw).map(|(a, b)| a * b).sum();
                        let sum: Vec<f64> = du.iter().zip(&dw).map(|(a, b)| a + b).collect();
                        let diff: Vec<f64> = du.iter().zip(&dw).map(|(a, b)| a - b).collect();
                        let between = 2.0 * norm(&diff).atan2(norm(&sum));
                        within!(
                            concat!("quat/", $pn, "/from_rotation_arc is smallest"),
                            (r.angle() as f64 - between).abs(),
                            T.angle,
                            uf,
                            wf,
                            cos
                        );
                        out.arc = Some(got);
                    }
                }
            }

            /// `quat_exp(quat_ln(q)) = q` for every non-zero finite quaternion; neither
            /// gives NaN for finite input.
            fn exp_ln(q: [Real; 4]) {
                let qf = q.map(f64::from);
                let e = quat_exp(Quat::from_array(q)).to_array().map(f64::from);
                if finite(&qf) {
                    assert!(e.iter().all(|x| !x.is_nan()), "quat_exp({qf:?}) = {e:?}");
                }
                let l = quat_ln(Quat::from_array(q));
                let lf = l.to_array().map(f64::from);
                if !finite(&qf) {
                    return;
                }
                if max_abs(&qf) == 0.0 {
                    assert_eq!(lf, [0.0, 0.0, 0.0, f64::NEG_INFINITY]);
                    return;
                }
                assert!(finite(&lf), "quat_ln({qf:?}) = {lf:?}");
                assert!(norm(&lf[..3]) <= core::f64::consts::PI * (1.0 + 2.0 * T.eps));
                // A component within the error bound of MAX may round past it: read inf as MAX.
                let back = quat_exp(l)
                    .to_array()
                    .map(|c| f64::from(c).clamp(-T.max, T.max));
                let n = norm(&qf);
                let diff: Vec<f64> = back.iter().zip(&qf).map(|(a, b)| a - b).collect();
                // Documented: within 2.2ε·(1 + |ln|q||) relative in f64 (3.0ε with libm),
                // 3.7ε in f32; plus the absolute rounding of subnormal components.
                // The angle of the vector part (up to π) is rounded too: near the negative
                // real axis its ulp dominates, so the scale is 1 + |ln q| (all four parts).
                within!(
                    concat!("quat/", $pn, "/exp(ln q) = q (relative, /(1 + |ln q|))"),
                    norm(&diff) / n / (1.0 + norm(&lf)),
                    4.0 * T.eps + 16.0 * T.tiny / n,
                    qf,
                    lf,
                    back
                );
            }
        }
    };
}

checks!(single, f32, "f32", crate::TOL32);
checks!(double, f64, "f64", crate::TOL64);

/// The fuzz target.
pub fn run(data: &[u8]) {
    let mut b = Bytes::new(data);
    if b.u8() & 1 == 1 {
        double::run(&read::<f64>(&mut b));
        return;
    }
    let x = read::<f32>(&mut b);
    let o32 = single::run(&x);
    let x64 = widen(&x);
    let o64 = double::run(&x64);
    compare(&o32, &o64, &x64);
}

fn compare(a: &Out, b: &Out, x: &In<f64>) {
    assert_eq!(
        a.rot.is_some(),
        b.rot.is_some(),
        "from_quat: f32 and f64 disagree"
    );
    if let (Some(p), Some(q)) = (a.rot, b.rot) {
        within!("quat/from_quat f32 vs f64", angle(p, q), VS_F64, x.q);
    }
    if let (Some(p), Some(q)) = (a.prod, b.prod) {
        within!("quat/product f32 vs f64", angle(p, q), VS_F64, x.q, x.p);
    }
    if let (Some(p), Some(q)) = (a.rotated, b.rotated) {
        let d: Vec<f64> = p.iter().zip(&q).map(|(a, b)| a - b).collect();
        let len = norm(&x.v);
        within!(
            "quat/rotate f32 vs f64 (relative)",
            norm(&d) / (len + 1e-300),
            VS_F64 + 16.0 * crate::TOL32.tiny / (len + 1e-300),
            x.q,
            x.v
        );
    }
    if let (Some(p), Some(q)) = (a.axes, b.axes) {
        for k in 0..3 {
            within!(
                "quat/from_rotation_xyz f32 vs f64",
                angle(p[k], q[k]),
                VS_F64,
                x.a
            );
        }
    }
    assert_eq!(a.arc.is_some(), b.arc.is_some());
    if let (Some(p), Some(q)) = (a.arc, b.arc) {
        // Near 180° the smallest rotation is ill-conditioned: the axis moves by the inputs'
        // rounding (f32's normalisation, up to ~1.5ε per vector) divided by |û + ŵ|; at 180°
        // any perpendicular axis is right.
        let (du, dw) = (unit(x.u).unwrap(), unit(x.w).unwrap());
        let s: Vec<f64> = du.iter().zip(&dw).map(|(a, b)| a + b).collect();
        let h = norm(&s);
        if h > 1e-2 {
            within!(
                "quat/from_rotation_arc f32 vs f64, minus 8ε/|u+w|",
                angle(p, q) - 8.0 * crate::TOL32.eps / h,
                VS_F64,
                x.u,
                x.w
            );
        }
    }
}
