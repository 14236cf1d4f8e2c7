//! Target `frames`: named frames and the representations that came with them — `Axes`
//! (`FromStr`, `Display`, `new`, `with_north`, `to`), `BasisChange`, `Attitude`
//! (`new`, `parse`), `Rotation::reexpress_operator`, `Rotation::reexpress`, `swing_twist`,
//! `twist_swing`, `DavenportAxes`, `from_davenport`, `to_davenport`, `from_mrp`, `to_mrp`,
//! `to_mrp_shadow`, `from_uniform`.
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone; bit 1: the
//! Davenport axes made perpendicular, else taken raw), four bytes picking frames (a signed
//! permutation each: byte mod 48) and a signed axis, then the numbers `q[4]` (`[x, y, z, w]`),
//! `axis[3]` (swing-twist), `dav[9]` (three Davenport axes), `angles[3]`, `p[3]` (MRP),
//! `u[3]` (uniform numbers); the rest of the input, as text, is parsed as a frame.

use crate::{angle, within, Bytes, Num, VS_F64};
use rot_core::{Attitude, Axes, Direction, Error};

/// The inputs in one precision.
pub struct In<T> {
    mode: u8,
    frames: [u8; 4],
    axis_pick: u8,
    q: [T; 4],
    axis: [T; 3],
    dav: [T; 9],
    angles: [T; 3],
    p: [T; 3],
    u: [T; 3],
}

/// What one precision computed, in `f64`, for the comparison.
pub struct Out {
    reexpressed: Option<[f64; 4]>,
    mrp: Option<[f64; 4]>,
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    In {
        mode: b.u8(),
        frames: [b.u8(), b.u8(), b.u8(), b.u8()],
        axis_pick: b.u8(),
        q: crate::reals(b),
        axis: crate::reals(b),
        dav: crate::reals(b),
        angles: crate::reals(b),
        p: crate::reals(b),
        u: crate::reals(b),
    }
}

/// The signed permutation frame of byte `b` (48 of them; the named ones among them).
pub(crate) fn frame(b: u8) -> Axes {
    use Direction::*;
    let dirs = [Forward, Back, Left, Right, Up, Down];
    let perms = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    let i = usize::from(b) % 48;
    let (perm, signs) = (perms[i / 8], i % 8);
    let d = |k: usize| dirs[2 * perm[k] + (signs >> k & 1)];
    Axes::new(d(0), d(1), d(2)).expect("a signed permutation is a frame")
}

fn text(data: &[u8]) {
    let s = String::from_utf8_lossy(data);
    match s.parse::<Axes>() {
        Ok(a) => {
            assert_eq!(a.to_string().parse::<Axes>(), Ok(a), "{s:?}");
            assert_eq!(a.to(a).rows(), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
        }
        Err(e) => assert!(matches!(e, Error::InvalidAxes { .. }), "{s:?}: {e:?}"),
    }
    let half = s.len() / 2;
    if s.is_char_boundary(half) {
        match Attitude::parse(&s[..half], &s[half..]) {
            Ok(a) => assert_eq!(a.inverse().inverse(), a),
            Err(e) => assert!(matches!(e, Error::InvalidAxes { .. })),
        }
    }
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{frame, In, Out};
            use crate::{finite, within};
            use rot_core::$p::{DavenportAxes, Quat, Real, Rotation, Vec3};
            use rot_core::{Attitude, Error, EulerFrame, SignedAxis};

            const T: crate::Tol = $tol;

            fn arr(r: Rotation) -> [f64; 4] {
                r.to_xyzw().map(f64::from)
            }

            fn sorted_bits(r: Rotation) -> [u64; 4] {
                let mut b = r.to_xyzw().map(|c| u64::from(c.abs().to_bits()));
                b.sort_unstable();
                b
            }

            pub fn run(x: &In<Real>) -> Out {
                let mut out = Out {
                    reexpressed: None,
                    mrp: None,
                };
                let [a, b, c, d] = x.frames.map(frame);
                let pick = [
                    SignedAxis::PosX,
                    SignedAxis::NegX,
                    SignedAxis::PosY,
                    SignedAxis::NegY,
                    SignedAxis::PosZ,
                    SignedAxis::NegZ,
                ][usize::from(x.axis_pick) % 6];
                match a.with_north(pick) {
                    Ok(t) => assert_eq!(t.is_left_handed(), a.is_left_handed()),
                    Err(e) => assert!(matches!(e, Error::InvalidAxes { .. })),
                }
                let att = Attitude::new(a, b, c, d);
                assert_eq!(att.is_ok(), a.to(c).determinant() == b.to(d).determinant());
                let r = match Rotation::from_quat(Quat::from_array(x.q)) {
                    Ok(r) => r,
                    Err(e) => {
                        assert!(matches!(e, Error::ZeroNorm | Error::NonFinite));
                        Rotation::IDENTITY
                    }
                };
                // The operator form is exact: a permutation of the components, and back.
                let op = r.reexpress_operator(a.to(c));
                assert_eq!(sorted_bits(op), sorted_bits(r));
                assert_eq!(op.reexpress_operator(c.to(a)), r);
                if let Ok(att) = att {
                    let re = r.reexpress(att);
                    within!(
                        concat!("frames/", $pn, "/reexpress unit"),
                        crate::unit_err(&arr(re)),
                        T.unit
                    );
                    let back = re.reexpress(att.inverse());
                    within!(
                        concat!("frames/", $pn, "/reexpress back"),
                        crate::angle(arr(back), arr(r)),
                        4.0 * T.eps
                    );
                    out.reexpressed = Some(arr(re));
                }

                // Swing-twist.
                for swing_first in [true, false] {
                    let res = if swing_first {
                        r.swing_twist(Vec3::from_array(x.axis))
                    } else {
                        r.twist_swing(Vec3::from_array(x.axis))
                    };
                    match res {
                        Ok(st) => {
                            let rebuilt = if swing_first {
                                st.swing * st.twist
                            } else {
                                st.twist * st.swing
                            };
                            within!(
                                concat!("frames/", $pn, "/swing-twist rebuild"),
                                crate::angle(arr(rebuilt), arr(r)),
                                4.0 * T.eps
                            );
                            within!(
                                concat!("frames/", $pn, "/swing unit"),
                                crate::unit_err(&arr(st.swing)),
                                T.unit
                            );
                            within!(
                                concat!("frames/", $pn, "/twist unit"),
                                crate::unit_err(&arr(st.twist)),
                                T.unit
                            );
                            assert!(st.twist_angle.abs() <= core::$p::consts::PI);
                            let n = crate::unit(x.axis.map(f64::from)).expect("a valid axis");
                            let s = arr(st.swing);
                            let axial = (s[0] * n[0] + s[1] * n[1] + s[2] * n[2]).abs();
                            within!(concat!("frames/", $pn, "/swing axial"), axial, 8.0 * T.eps);
                        }
                        Err(e) => {
                            assert!(
                                !finite(&x.axis.map(f64::from)) || x.axis.iter().all(|c| *c == 0.0),
                                "{e:?}"
                            );
                            assert!(matches!(e, Error::ZeroNorm | Error::NonFinite));
                        }
                    }
                }

                // Davenport angles.
                let raw = [
                    Vec3::new(x.dav[0], x.dav[1], x.dav[2]),
                    Vec3::new(x.dav[3], x.dav[4], x.dav[5]),
                    Vec3::new(x.dav[6], x.dav[7], x.dav[8]),
                ];
                let axes = if x.mode & 2 != 0 {
                    // Perpendicular by construction (when the raw vectors allow it).
                    let n2 = raw[1].normalize_or(Vec3::Y);
                    let perp = |v: Vec3| {
                        let v = v - n2 * v.dot(n2);
                        let v = v.normalize_or(n2.any_orthonormal_vector());
                        (v - n2 * v.dot(n2)).normalize_or(n2.any_orthonormal_vector())
                    };
                    [perp(raw[0]), n2, perp(raw[2])]
                } else {
                    raw
                };
                for frame in [EulerFrame::Extrinsic, EulerFrame::Intrinsic] {
                    match DavenportAxes::new(axes, frame) {
                        Ok(dav) => {
                            match Rotation::from_davenport(&dav, x.angles) {
                                Ok(q) => within!(
                                    concat!("frames/", $pn, "/from_davenport unit"),
                                    crate::unit_err(&arr(q)),
                                    T.unit
                                ),
                                Err(e) => assert_eq!(e, Error::NonFinite),
                            }
                            let e = r.to_davenport(&dav);
                            let [lo, hi] = dav.middle_range();
                            assert!(lo <= e.angles[1] && e.angles[1] <= hi, "{e:?} {lo} {hi}");
                            let back =
                                Rotation::from_davenport(&dav, e.angles).expect("finite angles");
                            // The reduction assumes perpendicular axes: within the tolerance
                            // they may be off, which costs up to that much.
                            let slack = 4.0 * f64::from(DavenportAxes::ORTHOGONALITY_TOLERANCE);
                            within!(
                                concat!("frames/", $pn, "/davenport rebuild"),
                                crate::angle(arr(back), arr(r)),
                                T.angle + slack
                            );
                        }
                        Err(e) => assert!(matches!(
                            e,
                            Error::ZeroNorm | Error::NonFinite | Error::InvalidAxes { .. }
                        )),
                    }
                }

                // MRP.
                match Rotation::from_mrp(Vec3::from_array(x.p)) {
                    Ok(m) => {
                        within!(
                            concat!("frames/", $pn, "/from_mrp unit"),
                            crate::unit_err(&arr(m)),
                            T.unit
                        );
                        let p = m.to_mrp();
                        assert!(p.length() <= 1.0 + 4.0 * Real::EPSILON);
                        let back = Rotation::from_mrp(p).expect("finite");
                        within!(
                            concat!("frames/", $pn, "/mrp rebuild"),
                            crate::angle(arr(back), arr(m)),
                            4.0 * T.eps
                        );
                        if let Some(s) = m.to_mrp_shadow() {
                            let b = Rotation::from_mrp(s).expect("finite");
                            within!(
                                concat!("frames/", $pn, "/mrp shadow"),
                                crate::angle(arr(b), arr(m)),
                                8.0 * T.eps
                            );
                        }
                        out.mrp = Some(arr(m));
                    }
                    Err(e) => {
                        assert_eq!(e, Error::NonFinite);
                        assert!(!finite(&x.p.map(f64::from)));
                    }
                }
                let _ = r.to_mrp_shadow();

                // Uniform rotations.
                let [u1, u2, u3] = x.u;
                match Rotation::from_uniform(u1, u2, u3) {
                    Ok(q) => {
                        assert!(x.u.iter().all(|u| (0.0..1.0).contains(u)));
                        within!(
                            concat!("frames/", $pn, "/from_uniform unit"),
                            crate::unit_err(&arr(q)),
                            2.0 * T.eps
                        );
                    }
                    Err(Error::NonFinite) => assert!(!finite(&x.u.map(f64::from))),
                    Err(e) => {
                        assert!(matches!(e, Error::OutOfRange { .. }));
                        assert!(x.u.iter().any(|u| !(0.0..1.0).contains(u)));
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
    let f64_only = |b: &mut Bytes| {
        double::run(&read::<f64>(b));
        text(b.rest());
    };
    let Some(mut b) = crate::f32_input(data, f64_only) else {
        return;
    };
    let x = read::<f32>(&mut b);
    text(b.rest());
    let o32 = single::run(&x);
    let wide = In::<f64> {
        mode: x.mode,
        frames: x.frames,
        axis_pick: x.axis_pick,
        q: crate::widen(x.q),
        axis: crate::widen(x.axis),
        dav: crate::widen(x.dav),
        angles: crate::widen(x.angles),
        p: crate::widen(x.p),
        u: crate::widen(x.u),
    };
    let o64 = double::run(&wide);
    // The f32 path against the f64 path on the same input (the twist is left out: it is
    // ill-conditioned near its degenerate case, by about eps / r).
    for (a, b) in [(o32.reexpressed, o64.reexpressed), (o32.mrp, o64.mrp)] {
        if let (Some(a), Some(b)) = (a, b) {
            within!("frames/f32 vs f64", angle(a, b), VS_F64);
        }
    }
}
