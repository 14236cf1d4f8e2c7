//! Target `rigid`: rigid transforms — `RigidTransform::from_pose_xyzw`, `from_pose_wxyz`,
//! `from_gltf_trs`, `from_rows4`, `from_exp_coords`, `to_exp_coords`, `from_dual_quat`,
//! `to_dual_quat`, compose, `inverse`, `transform_point`, `inverse_transform_point`, `sclerp`,
//! `interpolate_decoupled`, `powf`, `weighted_mean`.
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone; bits 1-2: the
//! rotation vector of the exponential coordinates 0 as given, 1 scaled to length `2^-k` (tiny
//! angles), 2 scaled to `π − 2^-k` (a hair below a half turn)), a byte `k`, then the numbers
//! `a[7]`, `b[7]` (poses `[x, y, z, qx, qy, qz, qw]`), `rows[16]` (a 4x4 matrix, row-major),
//! `e[6]` (exponential coordinates), `dq[8]` (a dual quaternion, real then dual, `xyzw`),
//! `scale[3]` (glTF), `p[3]` (a point), `t` (interpolation and power), `w[2]` (weights).

use crate::{angle, finite, norm, within, Bytes, Num, VS_F64};

/// The inputs in one precision.
pub struct In<T> {
    mode: u8,
    k: u8,
    a: [T; 7],
    b: [T; 7],
    rows: [T; 16],
    e: [T; 6],
    dq: [T; 8],
    scale: [T; 3],
    p: [T; 3],
    t: T,
    w: [T; 2],
}

/// A transform in `f64`: `[tx, ty, tz, qx, qy, qz, qw]`.
type Pose = [f64; 7];

/// What one precision computed, for the comparison.
pub struct Out {
    /// The exponential coordinates used (after the mode was applied) and their transform.
    exp: Option<([f64; 6], Pose)>,
    /// `a * b`, when both poses were accepted.
    compose: Option<Pose>,
    /// The inputs' scale: the largest translation of `a` and `b`.
    scale: f64,
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    In {
        mode: b.u8(),
        k: b.u8(),
        a: crate::reals(b),
        b: crate::reals(b),
        rows: crate::reals(b),
        e: crate::reals(b),
        dq: crate::reals(b),
        scale: crate::reals(b),
        p: crate::reals(b),
        t: T::read(b),
        w: crate::reals(b),
    }
}

/// The translation distance of two poses relative to `scale` (absolute below `floor`).
fn rel_t(a: Pose, b: Pose, scale: f64, floor: f64) -> f64 {
    norm(&[a[0] - b[0], a[1] - b[1], a[2] - b[2]]) / scale.max(floor)
}

fn q_of(p: Pose) -> [f64; 4] {
    [p[3], p[4], p[5], p[6]]
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{q_of, rel_t, In, Out, Pose};
            use crate::{angle, finite, norm, unit_err, within};
            use rot_core::$p::{DualQuat, Real, RigidTransform, Rotation, Vec3};
            use rot_core::Error;

            const T: crate::Tol = $tol;
            /// Below this, translations are compared absolutely (subnormal rounding of the
            /// cross products).
            const FLOOR: f64 = T.tiny / (T.eps * T.eps);

            fn pose(t: RigidTransform) -> Pose {
                t.to_pose_xyzw().map(f64::from)
            }

            fn v3(v: Vec3) -> [f64; 3] {
                v.to_array().map(f64::from)
            }

            /// `| |q| − 1 |` of the rotation.
            fn dev(t: RigidTransform) -> f64 {
                unit_err(&t.rotation().to_xyzw().map(f64::from))
            }

            /// Checks a returned transform: a unit rotation.
            fn sound(name: &str, t: RigidTransform) {
                sound_within(name, t, T.unit);
            }

            /// As [`sound`], for a product of rotations: quaternion products do not
            /// renormalise, so the factors' distances from unit add (plus 2ε of rounding).
            fn sound_within(name: &str, t: RigidTransform, allowed: f64) {
                let q = t.rotation().to_xyzw().map(f64::from);
                assert!(finite(&q), "{name}: {q:?}");
                within!(
                    concat!("rigid/", $pn, "/unit"),
                    unit_err(&q),
                    allowed.max(T.unit),
                    name
                );
            }

            /// A pose checked as `from_pose_xyzw` documents it.
            fn from_pose(x: [Real; 7]) -> Option<RigidTransform> {
                let w = x.map(f64::from);
                let wxyz = [x[0], x[1], x[2], x[6], x[3], x[4], x[5]];
                let got = RigidTransform::from_pose_xyzw(x);
                assert_eq!(RigidTransform::from_pose_wxyz(wxyz), got);
                match got {
                    Ok(t) => {
                        sound("pose", t);
                        assert_eq!(v3(t.translation()), [w[0], w[1], w[2]]);
                        assert_eq!(RigidTransform::from_pose_xyzw(t.to_pose_xyzw()), Ok(t));
                        Some(t)
                    }
                    Err(e) => {
                        // The quaternion is checked first, then the translation.
                        let q = &w[3..];
                        let want = if finite(q) && q.iter().all(|c| *c == 0.0) {
                            Error::ZeroNorm
                        } else {
                            Error::NonFinite
                        };
                        assert!(!finite(&w) || want == Error::ZeroNorm, "{w:?}");
                        assert_eq!(e, want, "{w:?}");
                        None
                    }
                }
            }

            pub fn run(x: &In<Real>) -> Out {
                let mut out = Out {
                    exp: None,
                    compose: None,
                    scale: 0.0,
                };
                let a = from_pose(x.a);
                let b = from_pose(x.b);

                // glTF TRS: the scale is checked first, then as a pose.
                let trs = RigidTransform::from_gltf_trs(
                    [x.a[0], x.a[1], x.a[2]],
                    [x.a[3], x.a[4], x.a[5], x.a[6]],
                    x.scale,
                );
                let s = x.scale.map(f64::from);
                if !finite(&s) {
                    assert_eq!(trs, Err(Error::NonFinite));
                } else {
                    let dev = s.iter().fold(0.0f64, |m, c| m.max((c - 1.0).abs()));
                    if dev > f64::from(Rotation::ORTHONORMAL_TOLERANCE) {
                        assert!(matches!(trs, Err(Error::NotUnitScale { .. })), "{trs:?}");
                    } else {
                        assert_eq!(trs.ok(), a);
                    }
                }

                // 4x4 matrices.
                let r: [[Real; 4]; 4] =
                    core::array::from_fn(|i| core::array::from_fn(|j| x.rows[4 * i + j]));
                match RigidTransform::from_rows4(r) {
                    Ok(t) => {
                        sound("rows4", t);
                        let back = t.to_rows4();
                        assert_eq!(back[3], [0.0, 0.0, 0.0, 1.0]);
                        assert_eq!(
                            [back[0][3], back[1][3], back[2][3]],
                            [r[0][3], r[1][3], r[2][3]]
                        );
                    }
                    Err(e) => assert!(
                        matches!(
                            e,
                            Error::NonFinite
                                | Error::NotHomogeneous { .. }
                                | Error::NotOrthonormal { .. }
                                | Error::Reflection
                        ),
                        "{e:?}"
                    ),
                }

                // Exponential coordinates, with the mode's rotation vector.
                let mut e = x.e;
                let phi = Vec3::new(e[0], e[1], e[2]);
                let len = norm(&v3(phi));
                let target = match (x.mode >> 1) & 3 {
                    1 => Some(2f64.powi(-i32::from(x.k % 64))),
                    2 => Some(core::f64::consts::PI - 2f64.powi(-i32::from(x.k % 64))),
                    _ => None,
                };
                if let Some(target) = target {
                    if len > 0.0 && len.is_finite() {
                        let scaled = phi * ((target / len) as Real);
                        e[0] = scaled.x;
                        e[1] = scaled.y;
                        e[2] = scaled.z;
                    }
                }
                let ew = e.map(f64::from);
                match RigidTransform::from_exp_coords(e) {
                    Ok(t) => {
                        sound("exp", t);
                        out.exp = Some((ew, pose(t)));
                        let phi_len = norm(&ew[..3]);
                        let rho = norm(&ew[3..]);
                        // The logarithm is unique below a half turn; moderate sizes only (the
                        // rounding of huge translations is their own).
                        if phi_len < 3.1 && rho < T.max.sqrt() {
                            let back = t.to_exp_coords().map(f64::from);
                            let dphi = norm(&[back[0] - ew[0], back[1] - ew[1], back[2] - ew[2]]);
                            let drho = norm(&[back[3] - ew[3], back[4] - ew[4], back[5] - ew[5]]);
                            within!(
                                concat!("rigid/", $pn, "/log(exp) rotation vector"),
                                dphi,
                                8.0 * T.eps,
                                ew
                            );
                            within!(
                                concat!("rigid/", $pn, "/log(exp) translation part"),
                                drho / rho.max(FLOOR),
                                16.0 * T.eps,
                                ew
                            );
                        }
                    }
                    Err(err) => {
                        assert_eq!(err, Error::NonFinite);
                        // Refused only for non-finite input or an overflowing translation.
                        assert!(!finite(&ew) || norm(&ew[3..]) > T.max / 4.0, "{ew:?}");
                    }
                }

                // Dual quaternions.
                let dqw = x.dq.map(f64::from);
                match RigidTransform::from_dual_quat(DualQuat::from_xyzw(x.dq)) {
                    Ok(t) => {
                        sound("dual", t);
                        let s = norm(&v3(t.translation()));
                        if s < T.max / 4.0 {
                            let again = RigidTransform::from_dual_quat(t.to_dual_quat()).unwrap();
                            within!(
                                concat!("rigid/", $pn, "/dual round trip rotation"),
                                angle(q_of(pose(again)), q_of(pose(t))),
                                4.0 * T.eps
                            );
                            within!(
                                concat!("rigid/", $pn, "/dual round trip translation"),
                                rel_t(pose(again), pose(t), s, FLOOR),
                                8.0 * T.eps
                            );
                        }
                    }
                    Err(err) => {
                        let real_zero = dqw[..4].iter().all(|c| *c == 0.0);
                        if !finite(&dqw) {
                            assert_eq!(err, Error::NonFinite);
                        } else if real_zero {
                            assert_eq!(err, Error::ZeroNorm);
                        } else {
                            // The translation overflowed (a dual part huge against the real).
                            assert_eq!(err, Error::NonFinite);
                        }
                    }
                }

                // Compose, inverse, apply, interpolation, power, mean.
                if let (Some(a), Some(b)) = (a, b) {
                    let s = norm(&v3(a.translation())).max(norm(&v3(b.translation())));
                    out.scale = s;
                    let ab = a * b;
                    out.compose = Some(pose(ab));
                    let p = Vec3::from_array(x.p);
                    let ps = s.max(norm(&v3(p)));
                    let moderate = ps < T.max.sqrt();
                    if moderate {
                        sound_within("compose", ab, dev(a) + dev(b) + 2.0 * T.eps);
                        let one = v3(ab.transform_point(p));
                        let two = v3(a.transform_point(b.transform_point(p)));
                        let d = norm(&[one[0] - two[0], one[1] - two[1], one[2] - two[2]]);
                        within!(
                            concat!("rigid/", $pn, "/compose then apply"),
                            d / ps.max(FLOOR),
                            12.0 * T.eps
                        );
                        let back = v3(a.inverse_transform_point(a.transform_point(p)));
                        let d = norm(&[
                            back[0] - f64::from(p.x),
                            back[1] - f64::from(p.y),
                            back[2] - f64::from(p.z),
                        ]);
                        within!(
                            concat!("rigid/", $pn, "/inverse apply"),
                            d / ps.max(FLOOR),
                            8.0 * T.eps
                        );
                        let id = a.inverse() * a;
                        within!(
                            concat!("rigid/", $pn, "/inverse rotation"),
                            angle(q_of(pose(id)), [0.0, 0.0, 0.0, 1.0]),
                            4.0 * T.eps
                        );
                        within!(
                            concat!("rigid/", $pn, "/inverse translation"),
                            norm(&v3(id.translation())) / s.max(FLOOR),
                            4.0 * T.eps
                        );
                    }
                    let t = x.t;
                    let sc = a.sclerp(b, t);
                    let dc = a.interpolate_decoupled(b, t);
                    if t == 0.0 || !t.is_finite() {
                        assert_eq!(sc, a);
                        assert_eq!(dc, a);
                    } else if t == 1.0 {
                        assert_eq!(sc, b);
                    }
                    // Within rounding of a half turn apart, either way round is the short
                    // one, and the two paths may take different ones.
                    let dot: f64 = (0..4).map(|i| q_of(pose(a))[i] * q_of(pose(b))[i]).sum();
                    if moderate && (0.0..=1.0).contains(&t) && dot.abs() > 1e-3 {
                        sound_within("sclerp", sc, dev(a) + T.unit + 2.0 * T.eps);
                        sound_within("decoupled", dc, crate::slerp_unit(&T, dev(a).max(dev(b))));
                        // The rotations of the two paths agree (both are the slerp).
                        within!(
                            concat!("rigid/", $pn, "/sclerp rotation is the slerp"),
                            angle(q_of(pose(sc)), q_of(pose(dc))),
                            16.0 * T.eps
                        );
                        assert!(finite(&pose(sc)) && finite(&pose(dc)));
                    }
                    match a.powf(t) {
                        Ok(pw) => sound("powf", pw),
                        Err(err) => assert_eq!(err, Error::NonFinite),
                    }
                    let w = x.w;
                    match RigidTransform::weighted_mean(&[a, b], &w) {
                        Ok(m) => {
                            sound("mean", m);
                            assert!(
                                w.iter().all(|c| c.is_finite() && *c >= 0.0)
                                    && w.iter().any(|c| *c > 0.0)
                            );
                        }
                        Err(err) => assert!(
                            matches!(err, Error::NonFinite | Error::OutOfRange { .. }),
                            "{err:?}"
                        ),
                    }
                }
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
    // The same input widened: the f64 path applies the mode to the widened numbers, so the
    // exponential coordinates are compared as the f32 path used them (`o32.exp`), not re-derived.
    let wide = In::<f64> {
        mode: 0,
        k: x.k,
        a: crate::widen(x.a),
        b: crate::widen(x.b),
        rows: crate::widen(x.rows),
        e: o32.exp.map_or(crate::widen(x.e), |(e, _)| e),
        dq: crate::widen(x.dq),
        scale: crate::widen(x.scale),
        p: crate::widen(x.p),
        t: f64::from(x.t),
        w: crate::widen(x.w),
    };
    let o64 = double::run(&wide);
    if let (Some((e, p32)), Some((_, p64))) = (o32.exp, o64.exp) {
        // Rotation vectors up to 2π (beyond, |φ| itself is rounded in f32: ε·|φ|); moderate
        // translations (beyond, the f32 rounding is relative to |ρ| and V is ill-conditioned
        // near 2π).
        let phi = norm(&e[..3]);
        if phi <= std::f64::consts::TAU && finite(&p32) {
            within!(
                "rigid/f32 vs f64 exp rotation",
                angle(q_of(p32), q_of(p64)),
                VS_F64,
                e
            );
            let rho = norm(&e[3..]);
            if phi <= 3.1 && rho < 1e18 {
                within!(
                    "rigid/f32 vs f64 exp translation",
                    rel_t(p32, p64, rho, 1e-30),
                    VS_F64,
                    e
                );
            }
        }
    }
    if let (Some(c32), Some(c64)) = (o32.compose, o64.compose) {
        if o32.scale < 1e18 && finite(&c32) {
            within!(
                "rigid/f32 vs f64 compose rotation",
                angle(q_of(c32), q_of(c64)),
                VS_F64
            );
            within!(
                "rigid/f32 vs f64 compose translation",
                rel_t(c32, c64, o32.scale, 1e-30),
                VS_F64
            );
        }
    }
}
