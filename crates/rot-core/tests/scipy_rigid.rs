//! rot-core's `RigidTransform` against scipy's `RigidTransform`, on the vectors committed in
//! `tests/reference/` (`generate_rigid.py`, `README.md` there): matrices, exponential
//! coordinates (both ways), dual quaternions (both ways), inverse, apply (forward and inverse),
//! compose and the (weighted) mean. Every input is exactly representable in f32, so both
//! precisions read the same inputs and scipy's f64 output is the reference for both.
//!
//! Errors: rotation entries and rotation vectors absolute (radians); translations relative to
//! the scale of the inputs (the largest input translation, point or `ρ` involved), so a
//! translation of 1e9 is held to the same relative bound as one of 1.
//!
//! Each test prints its measured worst case:
//! `cargo test -p rot-core --test scipy_rigid -- --nocapture 2>&1 | grep worst`

mod common;

use common::{f, rel, rows, Worst};

const TRANSFORMS: &str = include_str!("reference/rigid_transforms.csv");
const EXP: &str = include_str!("reference/rigid_exp.csv");
const COMPOSE: &str = include_str!("reference/rigid_compose.csv");
const DUAL: &str = include_str!("reference/rigid_dual.csv");
const MEAN: &str = include_str!("reference/rigid_mean.csv");

fn fs<const N: usize>(r: &impl Fn(&str) -> &'static str, names: [&str; N]) -> [f64; N] {
    names.map(|n| f(r, n))
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    norm([a[0] - b[0], a[1] - b[1], a[2] - b[2]])
}

/// The columns of the top three rows of a 4x4 matrix, row-major.
const M12: [&str; 12] = [
    "m00", "m01", "m02", "m03", "m10", "m11", "m12", "m13", "m20", "m21", "m22", "m23",
];

fn prefixed<const N: usize>(prefix: &str, names: [&str; N]) -> [String; N] {
    names.map(|n| format!("{prefix}{n}"))
}

macro_rules! scipy_rigid {
    ($name:ident, $p:ident, $R:ty, $V3:ident, $Q:ident, $M4:ident,
     bounds { rotation: $rot:expr, translation: $tr:expr, mean_rotation: $mrot:expr }) => {
        mod $name {
            use super::*;
            use rot_core::glam::{$M4 as M4, $Q as Q, $V3 as V3};
            use rot_core::$p::{DualQuat, RigidTransform, Rotation};
            type R = $R;
            const PREC: &str = stringify!($R);
            /// Bounds: rotation entries and rotation vectors (absolute), translations
            /// (relative to the inputs' scale), the mean's rotation (radians).
            const ROT: f64 = $rot;
            const TR: f64 = $tr;
            const MEAN_ROT: f64 = $mrot;

            fn v3(a: [f64; 3]) -> V3 {
                V3::new(a[0] as R, a[1] as R, a[2] as R)
            }

            fn back(v: V3) -> [f64; 3] {
                [v.x as f64, v.y as f64, v.z as f64]
            }

            /// The transform of the columns `prefix` + tx, ty, tz, qx, qy, qz, qw.
            fn components(r: &impl Fn(&str) -> &'static str, prefix: &str) -> RigidTransform {
                let c = prefixed(prefix, ["tx", "ty", "tz", "qx", "qy", "qz", "qw"]);
                let g = |i: usize| f(r, &c[i]) as R;
                let rot = Rotation::from_quat(Q::from_xyzw(g(3), g(4), g(5), g(6))).unwrap();
                RigidTransform::from_components(V3::new(g(0), g(1), g(2)), rot).unwrap()
            }

            /// (max rotation-entry error, translation error) of `got` against the scipy
            /// matrix in the columns `prefix` + m00 .. m23.
            fn matrix_error(
                got: RigidTransform,
                r: &impl Fn(&str) -> &'static str,
                prefix: &str,
            ) -> (f64, f64, [f64; 3]) {
                let names = prefixed(prefix, M12);
                let want: [f64; 12] = core::array::from_fn(|i| f(r, &names[i]));
                let rows = got.to_rows4();
                let mut rot = 0.0f64;
                for i in 0..3 {
                    for j in 0..3 {
                        rot = rot.max((rows[i][j] as f64 - want[4 * i + j]).abs());
                    }
                }
                let t_got = [rows[0][3] as f64, rows[1][3] as f64, rows[2][3] as f64];
                let t_want = [want[3], want[7], want[11]];
                assert_eq!(rows[3], [0.0, 0.0, 0.0, 1.0]);
                (rot, dist(t_got, t_want), t_want)
            }

            #[test]
            fn matrices_inverse_and_apply_match_scipy() {
                let (mut m_rot, mut m_tr) = (Worst::default(), Worst::default());
                let (mut i_rot, mut i_tr) = (Worst::default(), Worst::default());
                let (mut ap, mut ap_inv) = (Worst::default(), Worst::default());
                for r in rows(TRANSFORMS) {
                    let tf = components(&r, "");
                    let scale = norm(fs(&r, ["tx", "ty", "tz"]));
                    let at = || {
                        format!(
                            "{} t={} q=({}, {}, {}, {})",
                            r("kind"),
                            r("tx"),
                            r("qx"),
                            r("qy"),
                            r("qz"),
                            r("qw")
                        )
                    };
                    let (e_rot, e_tr, _) = matrix_error(tf, &r, "");
                    m_rot.see(e_rot, at);
                    m_tr.see(rel(e_tr, scale), at);
                    // The matrix read back is the same transform.
                    let again = RigidTransform::from_mat4(tf.to_mat4()).unwrap();
                    assert!(again.approx_eq(tf, 8.0 * R::EPSILON, 4.0 * R::EPSILON * scale as R));
                    let (e_rot, e_tr, _) = matrix_error(tf.inverse(), &r, "inv_");
                    i_rot.see(e_rot, at);
                    i_tr.see(rel(e_tr, scale), at);
                    let p = fs(&r, ["px", "py", "pz"]);
                    let s = scale.max(norm(p));
                    ap.see(
                        rel(
                            dist(back(tf.transform_point(v3(p))), fs(&r, ["ax", "ay", "az"])),
                            s,
                        ),
                        at,
                    );
                    ap_inv.see(
                        rel(
                            dist(
                                back(tf.inverse_transform_point(v3(p))),
                                fs(&r, ["bx", "by", "bz"]),
                            ),
                            s,
                        ),
                        at,
                    );
                }
                for (what, w, bound) in [
                    ("matrix rotation entries", &m_rot, ROT),
                    ("matrix translation (relative)", &m_tr, TR),
                    ("inverse rotation entries", &i_rot, ROT),
                    ("inverse translation (relative)", &i_tr, TR),
                    ("apply (relative)", &ap, TR),
                    ("apply inverse (relative)", &ap_inv, TR),
                ] {
                    println!("{PREC} {what}: worst {:.2e} at {}", w.value, w.at);
                    assert!(
                        w.value <= bound,
                        "{PREC} {what}: {:.3e} > {bound:e} at {}",
                        w.value,
                        w.at
                    );
                }
            }

            #[test]
            fn exp_coords_match_scipy() {
                let (mut phi_w, mut rho_w) = (Worst::default(), Worst::default());
                for r in rows(TRANSFORMS) {
                    let tf = components(&r, "");
                    let got = tf.to_exp_coords().map(|x| x as f64);
                    let want = fs(&r, ["exp0", "exp1", "exp2", "exp3", "exp4", "exp5"]);
                    let at = || {
                        format!(
                            "{} q=({}, {}, {}, {})",
                            r("kind"),
                            r("qx"),
                            r("qy"),
                            r("qz"),
                            r("qw")
                        )
                    };
                    let scale =
                        norm(fs(&r, ["tx", "ty", "tz"])).max(norm([want[3], want[4], want[5]]));
                    phi_w.see(
                        dist([got[0], got[1], got[2]], [want[0], want[1], want[2]]),
                        at,
                    );
                    rho_w.see(
                        rel(
                            dist([got[3], got[4], got[5]], [want[3], want[4], want[5]]),
                            scale,
                        ),
                        at,
                    );
                }
                println!(
                    "{PREC} as_exp_coords rotation vector: worst {:.2e} at {}",
                    phi_w.value, phi_w.at
                );
                println!(
                    "{PREC} as_exp_coords translation part (relative): worst {:.2e} at {}",
                    rho_w.value, rho_w.at
                );
                assert!(phi_w.value <= ROT, "{PREC} rotvec {:.3e}", phi_w.value);
                assert!(rho_w.value <= TR, "{PREC} rho {:.3e}", rho_w.value);

                let (mut e_rot, mut e_tr) = (Worst::default(), Worst::default());
                for r in rows(EXP) {
                    let e = fs(&r, ["e0", "e1", "e2", "e3", "e4", "e5"]);
                    let got = RigidTransform::from_exp_coords(e.map(|x| x as R)).unwrap();
                    let at = || {
                        format!(
                            "{} e=({}, {}, {} | {}, {}, {})",
                            r("kind"),
                            r("e0"),
                            r("e1"),
                            r("e2"),
                            r("e3"),
                            r("e4"),
                            r("e5")
                        )
                    };
                    let (er, et, t_want) = matrix_error(got, &r, "");
                    let scale = norm([e[3], e[4], e[5]]).max(norm(t_want));
                    e_rot.see(er, at);
                    e_tr.see(rel(et, scale), at);
                }
                println!(
                    "{PREC} from_exp_coords rotation entries: worst {:.2e} at {}",
                    e_rot.value, e_rot.at
                );
                println!(
                    "{PREC} from_exp_coords translation (relative): worst {:.2e} at {}",
                    e_tr.value, e_tr.at
                );
                assert!(
                    e_rot.value <= ROT,
                    "{PREC} from_exp rotation {:.3e}",
                    e_rot.value
                );
                assert!(
                    e_tr.value <= TR,
                    "{PREC} from_exp translation {:.3e}",
                    e_tr.value
                );
            }

            #[test]
            fn dual_quats_match_scipy() {
                let (mut real_w, mut dual_w) = (Worst::default(), Worst::default());
                for r in rows(TRANSFORMS) {
                    let tf = components(&r, "");
                    let got = tf.to_dual_quat().to_xyzw().map(|x| x as f64);
                    let want = fs(&r, ["dq0", "dq1", "dq2", "dq3", "dq4", "dq5", "dq6", "dq7"]);
                    // (q, d) and (−q, −d) are the same transform; scipy's sign is its matrix
                    // pivot's, rot's the stored quaternion's.
                    // scipy's sign, as the documentation of `to_dual_quat` states it: the
                    // largest of |x|, |y|, |z|, |w| of the real part is positive.
                    let big =
                        (0..4).fold(0, |b, i| if want[i].abs() > want[b].abs() { i } else { b });
                    assert!(want[big] > 0.0, "scipy's sign rule at {:?}", want);
                    let dot: f64 = (0..4).map(|i| got[i] * want[i]).sum();
                    let s = if dot < 0.0 { -1.0 } else { 1.0 };
                    let at = || {
                        format!(
                            "{} q=({}, {}, {}, {})",
                            r("kind"),
                            r("qx"),
                            r("qy"),
                            r("qz"),
                            r("qw")
                        )
                    };
                    let real = (0..4)
                        .map(|i| (s * got[i] - want[i]).abs())
                        .fold(0.0, f64::max);
                    let dual = (4..8)
                        .map(|i| (s * got[i] - want[i]).abs())
                        .fold(0.0, f64::max);
                    real_w.see(real, at);
                    dual_w.see(rel(dual, 0.5 * norm(fs(&r, ["tx", "ty", "tz"]))), at);
                    // scalar first is the same numbers, rolled.
                    let sf = tf.to_dual_quat().to_wxyz();
                    let xyzw = tf.to_dual_quat().to_xyzw();
                    assert_eq!(
                        sf,
                        [xyzw[3], xyzw[0], xyzw[1], xyzw[2], xyzw[7], xyzw[4], xyzw[5], xyzw[6]]
                    );
                    assert_eq!(DualQuat::from_wxyz(sf), tf.to_dual_quat());
                }
                println!(
                    "{PREC} as_dual_quat real part: worst {:.2e} at {}",
                    real_w.value, real_w.at
                );
                println!(
                    "{PREC} as_dual_quat dual part (relative): worst {:.2e} at {}",
                    dual_w.value, dual_w.at
                );
                assert!(real_w.value <= ROT && dual_w.value <= TR);

                let (mut d_rot, mut d_tr) = (Worst::default(), Worst::default());
                for r in rows(DUAL) {
                    let dq = fs(&r, ["dq0", "dq1", "dq2", "dq3", "dq4", "dq5", "dq6", "dq7"]);
                    let got =
                        RigidTransform::from_dual_quat(DualQuat::from_xyzw(dq.map(|x| x as R)))
                            .unwrap();
                    let at = || format!("{} dq=({:?})", r("kind"), dq);
                    let (er, et, t_want) = matrix_error(got, &r, "");
                    d_rot.see(er, at);
                    d_tr.see(rel(et, norm(t_want)), at);
                }
                println!(
                    "{PREC} from_dual_quat rotation entries: worst {:.2e} at {}",
                    d_rot.value, d_rot.at
                );
                println!(
                    "{PREC} from_dual_quat translation (relative): worst {:.2e} at {}",
                    d_tr.value, d_tr.at
                );
                assert!(
                    d_rot.value <= ROT,
                    "{PREC} from_dual rotation {:.3e}",
                    d_rot.value
                );
                assert!(
                    d_tr.value <= TR,
                    "{PREC} from_dual translation {:.3e}",
                    d_tr.value
                );
            }

            #[test]
            fn compose_matches_scipy() {
                let (mut c_rot, mut c_tr) = (Worst::default(), Worst::default());
                for r in rows(COMPOSE) {
                    let (a, b) = (components(&r, "a_"), components(&r, "b_"));
                    let scale = norm(fs(&r, ["a_tx", "a_ty", "a_tz"]))
                        .max(norm(fs(&r, ["b_tx", "b_ty", "b_tz"])));
                    let at = || {
                        format!(
                            "{} a.q=({}, {}, {}, {})",
                            r("kind"),
                            r("a_qx"),
                            r("a_qy"),
                            r("a_qz"),
                            r("a_qw")
                        )
                    };
                    let (er, et, _) = matrix_error(a * b, &r, "");
                    c_rot.see(er, at);
                    c_tr.see(rel(et, scale), at);
                    // The product of the dual quaternions is the same transform.
                    let via_dq =
                        RigidTransform::from_dual_quat(a.to_dual_quat() * b.to_dual_quat())
                            .unwrap();
                    assert!(
                        via_dq.approx_eq(a * b, 16.0 * R::EPSILON, 16.0 * R::EPSILON * scale as R),
                        "{}",
                        at()
                    );
                }
                println!(
                    "{PREC} compose rotation entries: worst {:.2e} at {}",
                    c_rot.value, c_rot.at
                );
                println!(
                    "{PREC} compose translation (relative): worst {:.2e} at {}",
                    c_tr.value, c_tr.at
                );
                assert!(c_rot.value <= ROT && c_tr.value <= TR);
            }

            #[test]
            fn mean_matches_scipy() {
                let (mut m_rot, mut m_tr) = (Worst::default(), Worst::default());
                let all = rows(MEAN);
                let mut i = 0;
                while i < all.len() {
                    let group = all[i]("group");
                    let weighted = all[i]("weighted") == "1";
                    let mut members = Vec::new();
                    let mut weights = Vec::new();
                    let mut scale = 0.0f64;
                    while all[i]("role") == "in" {
                        members.push(components(&all[i], ""));
                        weights.push(f(&all[i], "weight") as R);
                        scale = scale.max(norm(fs(&all[i], ["tx", "ty", "tz"])));
                        i += 1;
                    }
                    let want = components(&all[i], "");
                    i += 1;
                    let got = if weighted {
                        RigidTransform::weighted_mean(&members, &weights).unwrap()
                    } else {
                        RigidTransform::mean(&members).unwrap()
                    };
                    let q = |r: Rotation| r.to_xyzw().map(|x| x as f64);
                    let angle = rot_core::f64::Rotation::from_quat(
                        rot_core::glam::DQuat::from_array(q(got.rotation())),
                    )
                    .unwrap()
                    .angle_to(
                        rot_core::f64::Rotation::from_quat(rot_core::glam::DQuat::from_array(q(
                            want.rotation(),
                        )))
                        .unwrap(),
                    );
                    let at =
                        || format!("group {group} (n = {}, weighted {weighted})", members.len());
                    m_rot.see(angle, at);
                    m_tr.see(
                        rel(
                            dist(back(got.translation()), back(want.translation())),
                            scale,
                        ),
                        at,
                    );
                }
                println!(
                    "{PREC} mean rotation (rad): worst {:.2e} at {}",
                    m_rot.value, m_rot.at
                );
                println!(
                    "{PREC} mean translation (relative): worst {:.2e} at {}",
                    m_tr.value, m_tr.at
                );
                assert!(
                    m_rot.value <= MEAN_ROT,
                    "{PREC} mean rotation {:.3e}",
                    m_rot.value
                );
                assert!(
                    m_tr.value <= TR,
                    "{PREC} mean translation {:.3e}",
                    m_tr.value
                );
            }

            #[test]
            fn rows4_are_the_transposed_mat4() {
                for r in rows(TRANSFORMS) {
                    let tf = components(&r, "");
                    let m: M4 = tf.into();
                    assert_eq!(m, tf.to_mat4());
                    assert_eq!(tf.to_rows4(), m.transpose().to_cols_array_2d());
                    assert_eq!(
                        RigidTransform::from_rows4(tf.to_rows4()),
                        RigidTransform::from_mat4(m)
                    );
                }
            }
        }
    };
}

// f64: measured at most 1.5e-15 (within the 1e-12 promised); asserted at 5e-15.
scipy_rigid!(
    f64_vs_scipy,
    f64,
    f64,
    DVec3,
    DQuat,
    DMat4,
    bounds {
        rotation: 5e-15,
        translation: 5e-15,
        mean_rotation: 5e-15
    }
);
// f32 on the same (f32-exact) inputs: rotation 9.3e-7 (from_exp_coords of rotation vectors up
// to |φ| = 12, whose f32 rounding is ε|φ|), 3.5e-7 elsewhere; translations 2.5e-7 relative.
scipy_rigid!(
    f32_vs_scipy,
    f32,
    f32,
    Vec3,
    Quat,
    Mat4,
    bounds {
        rotation: 1.0e-6,
        translation: 3e-7,
        mean_rotation: 2e-7
    }
);
