//! Target `axis_angle`: `from_axis_angle`, `to_axis_angle`, `from_rotvec`,
//! `from_rotvec_degrees`, `to_rotvec`, `to_rotvec_degrees`, `ln`, `exp`, `powf`.
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone; bits 1-2: 0 the
//! raw numbers, 1 the angle and `|v|` a hair (`2^-k`) below π, 2 the angle and `v` scaled to
//! `2^-k` (tiny angles), 3 the rotation is the quaternion `q`), a byte `k`, then the numbers
//! `axis[3]`, `angle`, `v[3]` (a rotation vector), `t` (the power), `q[4]` (`[x, y, z, w]`).

use crate::{angle, norm, within, Bytes, Num, VS_F64};

/// The inputs in one precision.
pub struct In<T> {
    mode: u8,
    k: u8,
    axis: [T; 3],
    angle: T,
    v: [T; 3],
    t: T,
    q: [T; 4],
}

/// A rotation, its rotation vector and its power `t` (if `t` is finite).
type Views = ([f64; 4], [f64; 3], Option<[f64; 4]>);

/// What one precision computed, for the comparison.
pub struct Out {
    /// The inputs after the mode was applied.
    axis: [f64; 3],
    angle: f64,
    v: [f64; 3],
    from_axis_angle: Option<[f64; 4]>,
    from_rotvec: Option<[f64; 4]>,
    /// The rotation used for the views, its rotation vector, and its power `t`.
    rot: Option<Views>,
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    In {
        mode: b.u8(),
        k: b.u8(),
        axis: crate::reals(b),
        angle: T::read(b),
        v: crate::reals(b),
        t: T::read(b),
        q: crate::reals(b),
    }
}

/// `|a|` folded onto `[0, π]` (the rotation angle of a turn by `a`), for moderate `a`.
fn fold(a: f64) -> f64 {
    crate::circular(a, 0.0)
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{fold, In, Out};
            use crate::{finite, max_abs, norm, within};
            use core::$p::consts::PI;
            use rot_core::$p::{Quat, Real, Rotation, Vec3};
            use rot_core::Error;

            const T: crate::Tol = $tol;

            fn arr(r: Rotation) -> [f64; 4] {
                r.to_xyzw().map(f64::from)
            }

            /// The inputs after the mode (see the module documentation).
            pub fn prepare(x: &In<Real>) -> ([Real; 3], Real, [Real; 3]) {
                let d = (2.0 as Real).powi(-i32::from(x.k % 64));
                let (mut a, mut v) = (x.angle, x.v);
                match x.mode >> 1 & 3 {
                    1 => {
                        a = PI - d;
                        if let Some(u) = crate::unit(v.map(f64::from)) {
                            v = u.map(|c| c as Real * (PI - d));
                        }
                    }
                    2 => {
                        a = if a < 0.0 { -d } else { d };
                        if let Some(u) = crate::unit(v.map(f64::from)) {
                            v = u.map(|c| c as Real * d);
                        }
                    }
                    _ => {}
                }
                (x.axis, a, v)
            }

            pub fn run(x: &In<Real>) -> Out {
                let (axis, a, v) = prepare(x);
                let (axf, af, vf) = (axis.map(f64::from), f64::from(a), v.map(f64::from));
                let mut out = Out {
                    axis: axf,
                    angle: af,
                    v: vf,
                    from_axis_angle: None,
                    from_rotvec: None,
                    rot: None,
                };
                let raa = Rotation::from_axis_angle(Vec3::from_array(axis), a);
                match raa {
                    Err(Error::NonFinite) => assert!(!finite(&axf) || !af.is_finite()),
                    Err(Error::ZeroNorm) => assert!(finite(&axf) && max_abs(&axf) == 0.0),
                    Err(e) => panic!("from_axis_angle: unexpected {e:?}"),
                    Ok(r) => {
                        assert!(finite(&axf) && af.is_finite() && max_abs(&axf) > 0.0);
                        within!(
                            concat!("axis_angle/", $pn, "/from_axis_angle unit"),
                            crate::unit_err(&arr(r)),
                            T.unit,
                            axf,
                            af
                        );
                        if af.abs() <= 1e6 {
                            within!(
                                concat!("axis_angle/", $pn, "/from_axis_angle angle"),
                                // (fold reduces mod 2π in f64: 4ε·|a| of its own.)
                                (f64::from(r.angle()) - fold(af)).abs()
                                    - 4.0 * f64::EPSILON * af.abs(),
                                T.angle,
                                axf,
                                af
                            );
                        }
                        out.from_axis_angle = Some(arr(r));
                    }
                }
                let rv = Rotation::from_rotvec(Vec3::from_array(v));
                match rv {
                    Err(Error::NonFinite) => assert!(!finite(&vf)),
                    Err(e) => panic!("from_rotvec: unexpected {e:?}"),
                    Ok(r) => {
                        assert!(finite(&vf));
                        assert_eq!(r, Rotation::from_rotvec_unchecked(Vec3::from_array(v)));
                        within!(
                            concat!("axis_angle/", $pn, "/from_rotvec unit"),
                            crate::unit_err(&arr(r)),
                            T.unit,
                            vf
                        );
                        let len = norm(&vf);
                        if len <= 1e6 {
                            within!(
                                concat!("axis_angle/", $pn, "/from_rotvec angle, minus 2ε|v|"),
                                (f64::from(r.angle()) - fold(len)).abs()
                                    - 2.0 * T.eps * len
                                    - 4.0 * f64::EPSILON * len,
                                T.angle,
                                vf
                            );
                        }
                        // exp of half the rotation vector is the same rotation.
                        let e = Rotation::exp(Vec3::from_array(v) * 0.5).unwrap();
                        within!(
                            concat!("axis_angle/", $pn, "/exp(v/2) = from_rotvec(v)"),
                            e.angle_to(r) as f64,
                            T.angle,
                            vf
                        );
                        // Degrees.
                        let dr = Rotation::from_rotvec_degrees(Vec3::from_array(v));
                        let rad = v.map(|c| c.to_radians());
                        if let (Ok(dr), true) = (dr, rad.iter().all(|c| c.is_finite())) {
                            let rr = Rotation::from_rotvec(Vec3::from_array(rad)).unwrap();
                            let lr = norm(&rad.map(f64::from));
                            within!(
                                concat!(
                                    "axis_angle/",
                                    $pn,
                                    "/from_rotvec_degrees vs radians, minus 2ε|v|"
                                ),
                                dr.angle_to(rr) as f64 - 2.0 * T.eps * lr,
                                T.angle,
                                vf
                            );
                        }
                        out.from_rotvec = Some(arr(r));
                    }
                }
                let r = if x.mode >> 1 & 3 == 3 {
                    Rotation::from_quat(Quat::from_array(x.q)).ok()
                } else {
                    raa.ok().or(rv.ok())
                };
                if let Some(r) = r {
                    let (w, p) = views(r, x.t);
                    out.rot = Some((arr(r), w, p));
                }
                out
            }

            /// The views of `r` and their round trips; returns the rotation vector and `r^t`.
            fn views(r: Rotation, t: Real) -> ([f64; 3], Option<[f64; 4]>) {
                let (n, th) = r.to_axis_angle();
                let (nf, thf) = (n.to_array().map(f64::from), f64::from(th));
                assert!((0.0..=PI).contains(&th), "to_axis_angle angle {th}");
                within!(
                    concat!("axis_angle/", $pn, "/to_axis_angle axis unit"),
                    crate::unit_err(&nf),
                    T.unit,
                    r
                );
                within!(
                    concat!(
                        "axis_angle/",
                        $pn,
                        "/to_axis_angle angle = angle() (relative)"
                    ),
                    (thf - f64::from(r.angle())).abs() / (thf + T.tiny),
                    4.0 * T.eps,
                    r
                );
                let back = Rotation::from_axis_angle(n, th).unwrap();
                within!(
                    concat!("axis_angle/", $pn, "/axis-angle round trip"),
                    r.angle_to(back) as f64,
                    T.angle,
                    r,
                    nf,
                    thf
                );
                let w = r.to_rotvec();
                let wf = w.to_array().map(f64::from);
                assert_eq!(w, 2.0 * r.ln());
                assert!(
                    norm(&wf) <= f64::from(PI) * (1.0 + 2.0 * T.eps),
                    "|rotvec| > π: {wf:?}"
                );
                let back = Rotation::from_rotvec(w).unwrap();
                within!(
                    concat!("axis_angle/", $pn, "/rotvec round trip"),
                    r.angle_to(back) as f64,
                    T.angle,
                    r,
                    wf
                );
                let back = Rotation::exp(r.ln()).unwrap();
                within!(
                    concat!("axis_angle/", $pn, "/exp(ln r) = r"),
                    r.angle_to(back) as f64,
                    T.angle,
                    r
                );
                let wd = r.to_rotvec_degrees().to_array().map(f64::from);
                for (d, rad) in wd.iter().zip(&wf) {
                    within!(
                        concat!(
                            "axis_angle/",
                            $pn,
                            "/to_rotvec_degrees = to_rotvec · 180/π (relative)"
                        ),
                        (d - rad.to_degrees()).abs() / (d.abs() + 1e-300),
                        2.0 * T.eps + T.tiny / (d.abs() + 1e-300)
                    );
                }
                // Powers.
                let p = r.powf(t);
                let tf = f64::from(t);
                if !t.is_finite() {
                    assert_eq!(p, Err(Error::NonFinite));
                    return (wf, None);
                }
                let p = p.expect("finite power");
                within!(
                    concat!("axis_angle/", $pn, "/powf unit"),
                    crate::unit_err(&arr(p)),
                    T.unit,
                    r,
                    tf
                );
                if t == 0.0 {
                    assert_eq!(p, Rotation::IDENTITY);
                } else if t == 1.0 {
                    assert_eq!(p, r);
                }
                if tf.abs() <= 4.0 {
                    within!(
                        concat!(
                            "axis_angle/",
                            $pn,
                            "/angle of r^t = |t| · angle of r, /(1 + |t|)"
                        ),
                        (f64::from(p.angle()) - fold(tf * thf)).abs() / (1.0 + tf.abs()),
                        T.angle,
                        r,
                        tf
                    );
                    // r^t · r^(1−t) = r.
                    let q = r.powf(1.0 - t).unwrap();
                    within!(
                        concat!("axis_angle/", $pn, "/r^t r^(1-t) = r, /(1 + |t|)"),
                        (p * q).angle_to(r) as f64 / (1.0 + tf.abs()),
                        2.0 * T.angle,
                        r,
                        tf
                    );
                }
                (wf, Some(arr(p)))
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
    // The f64 path on exactly the numbers the f32 path used.
    let x64 = In {
        mode: if x.mode >> 1 & 3 == 3 { 3 << 1 } else { 0 },
        k: x.k,
        axis: o32.axis,
        angle: o32.angle,
        v: o32.v,
        t: f64::from(x.t),
        q: crate::widen(x.q),
    };
    let o64 = double::run(&x64);
    if let (Some(p), Some(q)) = (o32.from_axis_angle, o64.from_axis_angle) {
        within!(
            "axis_angle/from_axis_angle f32 vs f64",
            angle(p, q),
            VS_F64,
            o32.axis,
            o32.angle
        );
    }
    if let (Some(p), Some(q)) = (o32.from_rotvec, o64.from_rotvec) {
        // Beyond 2π, |v| itself is rounded (about ε·|v|).
        within!(
            "axis_angle/from_rotvec f32 vs f64, minus 2ε|v|",
            angle(p, q) - 2.0 * crate::TOL32.eps * norm(&o32.v),
            VS_F64,
            o32.v
        );
    }
    if let Some((q, w, p32)) = o32.rot {
        // The f32 rotation vector of the f32 rotation, rebuilt by the f64 path.
        let back =
            rot_core::f64::Rotation::from_rotvec(rot_core::glam::DVec3::from_array(w)).unwrap();
        let r = rot_core::glam::DQuat::from_array(q);
        within!(
            "axis_angle/to_rotvec f32, rebuilt in f64",
            angle(q, back.to_xyzw()),
            VS_F64,
            r,
            w
        );
        // Powers: the same rotation raised in f64 (away from a half turn, where the short
        // way, and so the axis of the power, flips with the last bit of w).
        let t = f64::from(x.t);
        if let (Some(p32), true) = (p32, t.abs() <= 4.0 && q[3].abs() > 1e-3) {
            let r64 = rot_core::f64::Rotation::from_quat_unchecked(r);
            let p64 = r64.powf(t).unwrap();
            within!(
                "axis_angle/powf f32 vs f64, /(1 + |t|)",
                angle(p32, p64.to_xyzw()) / (1.0 + t.abs()),
                VS_F64,
                q,
                t
            );
        }
    }
}
