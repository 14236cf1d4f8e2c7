//! Target `euler`: `from_euler`, `from_euler_degrees`, `from_euler_unchecked`,
//! `from_yaw_pitch_roll`, `to_euler`, `to_euler_degrees`, `to_yaw_pitch_roll` in all 24
//! conventions, `Convention::equivalent` / `in_other_frame` and the glam `EulerRot` mapping.
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone; bits 1-2: the
//! angles are 0 the raw numbers, 1 the raw numbers with the middle angle exactly at gimbal lock,
//! 2 a hair from it (`2^-k` rad, `k = 1..=63`), 3 the rotation is the quaternion `q` instead),
//! a convention byte (`Convention::ALL[b % 24]`), a byte `k`, then the numbers `angles[3]`,
//! `q[4]` (`[x, y, z, w]`).

use rot_core::Convention;

use crate::{angle, within, Bytes, Num, VS_F64};

/// The inputs in one precision.
pub struct In<T> {
    mode: u8,
    conv: u8,
    k: u8,
    angles: [T; 3],
    q: [T; 4],
}

/// What one precision computed, for the comparison.
pub struct Out {
    /// The angles the checks used.
    angles: [f64; 3],
    from_euler: Option<[f64; 4]>,
    from_degrees: Option<[f64; 4]>,
    /// The rotation converted back, and its Euler angles.
    rot: Option<([f64; 4], [f64; 3])>,
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    In {
        mode: b.u8(),
        conv: b.u8(),
        k: b.u8(),
        angles: crate::reals(b),
        q: crate::reals(b),
    }
}

fn convention(x: u8) -> Convention {
    Convention::ALL[usize::from(x) % 24]
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{convention, In, Out};
            use crate::{finite, within};
            use core::$p::consts::{FRAC_PI_2, PI};
            use rot_core::glam::EulerRot;
            use rot_core::$p::{Quat, Real, Rotation};
            use rot_core::{Axis, Convention, Error, EulerFrame};

            const T: crate::Tol = $tol;

            fn arr(r: Rotation) -> [f64; 4] {
                r.to_xyzw().map(f64::from)
            }

            /// The angles of the mode (see the module documentation).
            pub fn angles(x: &In<Real>) -> [Real; 3] {
                let c = convention(x.conv);
                let mut a = x.angles;
                let lock: Real = if c.is_proper() {
                    if x.k & 1 == 0 {
                        0.0
                    } else {
                        PI
                    }
                } else if x.k & 1 == 0 {
                    FRAC_PI_2
                } else {
                    -FRAC_PI_2
                };
                match x.mode >> 1 & 3 {
                    1 => a[1] = lock,
                    2 => {
                        let d = (2.0 as Real).powi(-i32::from(x.k % 63 + 1));
                        // Toward the inside of the canonical range.
                        a[1] = if lock > 0.0 { lock - d } else { lock + d };
                    }
                    _ => {}
                }
                a
            }

            /// The rotation `R_axis(angle)`.
            fn elementary(axis: Axis, angle: Real) -> Rotation {
                match axis {
                    Axis::X => Rotation::from_rotation_x(angle),
                    Axis::Y => Rotation::from_rotation_y(angle),
                    Axis::Z => Rotation::from_rotation_z(angle),
                }
            }

            fn canonical_ranges(c: Convention, a: [f64; 3], half: f64) {
                let full = 2.0 * half;
                assert!(a[0].abs() <= full && a[2].abs() <= full, "{c}: {a:?}");
                if c.is_proper() {
                    assert!((0.0..=full).contains(&a[1]), "{c}: {a:?}");
                } else {
                    assert!(a[1].abs() <= half, "{c}: {a:?}");
                }
            }

            pub fn run(x: &In<Real>) -> Out {
                let c = convention(x.conv);
                let a = angles(x);
                let af = a.map(f64::from);
                let mut out = Out {
                    angles: af,
                    from_euler: None,
                    from_degrees: None,
                    rot: None,
                };
                assert_eq!(c.in_other_frame().in_other_frame(), c);
                assert_eq!(Convention::from(EulerRot::from(c)), c);
                assert_eq!(c.to_string().parse::<Convention>(), Ok(c));
                let res = Rotation::from_euler(c, a);
                let deg = Rotation::from_euler_degrees(c, a);
                if c == Convention::YAW_PITCH_ROLL {
                    assert_eq!(res, Rotation::from_yaw_pitch_roll(a[0], a[1], a[2]));
                }
                if !finite(&af) {
                    assert_eq!(res, Err(Error::NonFinite));
                    assert_eq!(deg, Err(Error::NonFinite));
                } else {
                    let r = res.expect("finite angles");
                    let d = deg.expect("finite angles");
                    assert_eq!(r, Rotation::from_euler_unchecked(c, a));
                    within!(
                        concat!("euler/", $pn, "/from_euler unit"),
                        crate::unit_err(&arr(r)),
                        T.unit,
                        c,
                        af
                    );
                    within!(
                        concat!("euler/", $pn, "/from_euler_degrees unit"),
                        crate::unit_err(&arr(d)),
                        T.unit,
                        c,
                        af
                    );
                    // The convention's meaning: a product of elementary rotations (intrinsic:
                    // in the named order; extrinsic: the reverse).
                    let ax = c.axes();
                    let e = [0, 1, 2].map(|i| elementary(ax[i], a[i]));
                    let product = match c.frame {
                        EulerFrame::Intrinsic => e[0] * e[1] * e[2],
                        EulerFrame::Extrinsic => e[2] * e[1] * e[0],
                    };
                    within!(
                        concat!(
                            "euler/",
                            $pn,
                            "/from_euler = product of elementary rotations"
                        ),
                        r.angle_to(product) as f64,
                        T.angle,
                        c,
                        af
                    );
                    // An independent implementation: glam's.
                    let g = Quat::from_euler(EulerRot::from(c), a[0], a[1], a[2]);
                    within!(
                        concat!("euler/", $pn, "/from_euler vs glam"),
                        crate::angle(arr(r), g.to_array().map(f64::from)),
                        T.angle,
                        c,
                        af
                    );
                    let (c2, a2) = c.equivalent(a);
                    let r2 = Rotation::from_euler(c2, a2).unwrap();
                    within!(
                        concat!("euler/", $pn, "/intrinsic = extrinsic reversed"),
                        r.angle_to(r2) as f64,
                        T.angle,
                        c,
                        af
                    );
                    // Degrees: the same rotation as radians, up to the rounding of the
                    // conversion (ε of each angle in radians).
                    let rad = a.map(|d| d.to_radians());
                    let sum: f64 = rad.iter().map(|x| f64::from(*x).abs()).sum();
                    if rad.iter().all(|x| x.is_finite()) {
                        let rr = Rotation::from_euler(c, rad).unwrap();
                        within!(
                            concat!(
                                "euler/",
                                $pn,
                                "/from_euler_degrees vs radians, minus 2ε·Σ|a|"
                            ),
                            d.angle_to(rr) as f64 - 2.0 * T.eps * sum,
                            T.angle,
                            c,
                            af
                        );
                    }
                    out.from_euler = Some(arr(r));
                    out.from_degrees = Some(arr(d));
                }
                // The rotation to convert back.
                let r = if x.mode >> 1 & 3 == 3 {
                    Rotation::from_quat(Quat::from_array(x.q)).ok()
                } else {
                    res.ok()
                };
                if let Some(r) = r {
                    out.rot = Some((arr(r), to_euler(c, r, x.mode >> 1 & 3 == 1)));
                }
                out
            }

            fn to_euler(c: Convention, r: Rotation, exact_lock: bool) -> [f64; 3] {
                let e = r.to_euler(c);
                let af = e.angles.map(f64::from);
                assert!(finite(&af), "{c} {r:?}: {af:?}");
                canonical_ranges(c, af, f64::from(FRAC_PI_2));
                assert_eq!((-r).to_euler(c), e, "q and -q give the same angles");
                if c == Convention::YAW_PITCH_ROLL {
                    assert_eq!(r.to_yaw_pitch_roll(), e);
                }
                if e.gimbal_lock {
                    let m = e.angles[1];
                    assert_eq!(e.angles[2], 0.0, "{c}: {af:?}");
                    assert!(
                        if c.is_proper() {
                            m == 0.0 || m == PI
                        } else {
                            m.abs() == FRAC_PI_2
                        },
                        "{c}: locked middle angle {m}"
                    );
                }
                if exact_lock {
                    assert!(
                        e.gimbal_lock,
                        "{c} {r:?}: built at gimbal lock, not reported: {af:?}"
                    );
                }
                let back = Rotation::from_euler(c, e.angles).unwrap();
                within!(
                    concat!("euler/", $pn, "/quat -> euler -> quat"),
                    r.angle_to(back) as f64,
                    T.angle,
                    c,
                    r,
                    af
                );
                let d = r.to_euler_degrees(c);
                assert_eq!(d.gimbal_lock, e.gimbal_lock);
                let df = d.angles.map(f64::from);
                canonical_ranges(c, df, 90.0);
                for (deg, rad) in df.iter().zip(&af) {
                    within!(
                        concat!(
                            "euler/",
                            $pn,
                            "/to_euler_degrees = to_euler · 180/π (relative)"
                        ),
                        (deg - rad.to_degrees()).abs() / (deg.abs() + 1e-300),
                        2.0 * T.eps + T.tiny / (deg.abs() + 1e-300)
                    );
                }
                af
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
    // The f64 path on exactly the angles (and quaternion) the f32 path used.
    let x64 = In {
        mode: x.mode & !(3 << 1) | if x.mode >> 1 & 3 == 3 { 3 << 1 } else { 0 },
        conv: x.conv,
        k: x.k,
        angles: o32.angles,
        q: crate::widen(x.q),
    };
    let o64 = double::run(&x64);
    let c = convention(x.conv);
    if let (Some(p), Some(q)) = (o32.from_euler, o64.from_euler) {
        within!(
            "euler/from_euler f32 vs f64",
            angle(p, q),
            VS_F64,
            c,
            o32.angles
        );
    }
    if let (Some(p), Some(q)) = (o32.from_degrees, o64.from_degrees) {
        let sum: f64 = o32.angles.iter().map(|a| a.to_radians().abs()).sum();
        within!(
            "euler/from_euler_degrees f32 vs f64, minus ε·Σ|a|",
            angle(p, q) - crate::TOL32.eps * sum,
            VS_F64,
            c,
            o32.angles
        );
    }
    // The f32 angles of the f32 rotation, rebuilt by the f64 path.
    if let Some((q, e)) = o32.rot {
        let r = rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(q));
        let back = rot_core::f64::Rotation::from_euler(c, e).unwrap();
        within!(
            "euler/to_euler f32, rebuilt in f64",
            r.angle_to(back),
            VS_F64,
            c,
            q,
            e
        );
    }
}
