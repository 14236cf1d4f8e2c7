//! Rotation matrices: the lecture's Rx, Ry, Rz and basis matrix, quaternion ↔ matrix, checked
//! constructors, the nearest rotation, 4x4 matrices. Both precisions from one source.
//!
//! Bounds hold for both maths back ends (std and `--no-default-features --features libm`).
//! Measured worst cases are printed: `cargo test -p rot-core --test matrix -- --nocapture 2>&1 | grep measured`.

mod common;
use common::Rng;

/// Adversarial unit quaternions (f64, [x, y, z, w]): near 180° about random axes and axes a
/// hair from a coordinate axis, exactly 180°, tiny angles, and the identity.
#[allow(dead_code)]
fn adversarial_quats(rng: &mut Rng) -> Vec<[f64; 4]> {
    let deltas = [
        0.0, 1e-15, 1e-12, 1e-9, 3e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1,
    ];
    let mut axes: Vec<[f64; 3]> = (0..40).map(|_| rng.unit3()).collect();
    for i in 0..3 {
        for eps in [0.0, 1e-12, 1e-8, 1e-6, 1e-4, 1e-2] {
            for sign in [1.0, -1.0] {
                let mut a = [0.0; 3];
                a[i] = sign;
                a[(i + 1) % 3] += eps * rng.sym();
                a[(i + 2) % 3] += eps * rng.sym();
                let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
                axes.push([a[0] / n, a[1] / n, a[2] / n]);
            }
        }
    }
    // Equal components: the pivot choice is a tie.
    let s = 1.0 / 3f64.sqrt();
    axes.push([s, s, s]);
    axes.push([s, -s, s]);
    let mut out = vec![[0.0, 0.0, 0.0, 1.0]];
    for a in &axes {
        for d in deltas {
            for angle in [std::f64::consts::PI - d, d, std::f64::consts::FRAC_PI_2 + d] {
                let (sh, ch) = (0.5 * angle).sin_cos();
                out.push([a[0] * sh, a[1] * sh, a[2] * sh, ch]);
            }
        }
        // Exactly w = 0: a true half turn.
        out.push([a[0], a[1], a[2], 0.0]);
    }
    for t in [1e-30, 1e-20, 1e-10] {
        out.push([t, 0.0, 0.0, 1.0]);
        out.push([0.0, t, -t, 1.0]);
    }
    out
}

/// The angle between two quaternions `[x, y, z, w]`, measured in f64 after normalising both
/// (so a stored quaternion's own norm error is not counted as rotation).
#[allow(dead_code)]
fn angle_between(a: [f64; 4], b: [f64; 4]) -> f64 {
    let unit = |q: [f64; 4]| {
        let l = q.iter().map(|c| c * c).sum::<f64>().sqrt();
        q.map(|c| c / l)
    };
    let (p, mut q) = (unit(a), unit(b));
    if p.iter().zip(&q).map(|(x, y)| x * y).sum::<f64>() < 0.0 {
        q = q.map(|c| -c);
    }
    let d = p
        .iter()
        .zip(&q)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt();
    let s = p
        .iter()
        .zip(&q)
        .map(|(x, y)| (x + y) * (x + y))
        .sum::<f64>()
        .sqrt();
    4.0 * d.atan2(s)
}

macro_rules! matrix_tests {
    ($modname:ident, $p:ident, $R:ident, $V3:ident, $V4:ident, $M3:ident, $M4:ident, $Q:ident,
     bounds { $($bname:ident = $bval:expr),* $(,)? }) => {
        mod $modname {
            #![allow(clippy::excessive_precision, clippy::unreadable_literal)]
            use super::{adversarial_quats, angle_between, Rng};
            use proptest::prelude::*;
            use rot_core::$p::{rx, ry, rz, Rotation};
            use rot_core::glam::{$M3 as M3, $M4 as M4, $Q as Q, $V3 as V3, $V4 as V4};
            use rot_core::Error;
            type R = $R;
            const PREC: &str = stringify!($R);
            $(const $bname: f64 = $bval;)*

            fn rot(q: [f64; 4]) -> Rotation {
                Rotation::from_quat(Q::from_xyzw(q[0] as R, q[1] as R, q[2] as R, q[3] as R))
                    .unwrap()
            }

            /// Angle between two rotations, in f64 (see `angle_between`).
            fn ang(a: Rotation, b: Rotation) -> f64 {
                angle_between(a.to_xyzw().map(f64::from), b.to_xyzw().map(f64::from))
            }

            fn rows(m: M3) -> [[f64; 3]; 3] {
                let r = m.transpose().to_cols_array_2d();
                r.map(|row| row.map(f64::from))
            }

            /// max |MᵀM − I| computed in f64.
            fn orthonormality(m: M3) -> f64 {
                let m = rows(m);
                let mut worst: f64 = 0.0;
                for i in 0..3 {
                    for j in 0..3 {
                        let d: f64 = (0..3).map(|k| m[k][i] * m[k][j]).sum();
                        let e = if i == j { d - 1.0 } else { d };
                        worst = worst.max(e.abs());
                    }
                }
                worst
            }

            fn det(m: M3) -> f64 {
                let m = rows(m);
                m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                    - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                    + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
            }

            fn max_abs_diff(a: M3, b: M3) -> f64 {
                let (a, b) = (rows(a), rows(b));
                let mut worst: f64 = 0.0;
                for i in 0..3 {
                    for j in 0..3 {
                        worst = worst.max((a[i][j] - b[i][j]).abs());
                    }
                }
                worst
            }

            fn all_quats() -> Vec<[f64; 4]> {
                let mut rng = Rng(0x5eed_0001);
                let mut qs = adversarial_quats(&mut rng);
                qs.extend((0..20_000).map(|_| rng.ball_quat()));
                qs
            }

            fn v(x: f64, y: f64, z: f64) -> V3 {
                V3::new(x as R, y as R, z as R)
            }

            // ---- The lecture's matrices -------------------------------------------------

            #[test]
            fn rx_matches_lecture_equations() {
                let mut rng = Rng(1);
                for _ in 0..200 {
                    let t = (4.0 * rng.sym()) as R;
                    let p = v(rng.sym(), rng.sym(), rng.sym());
                    let (s, c) = t.sin_cos();
                    let want = V3::new(p.x, p.y * c - p.z * s, p.y * s + p.z * c);
                    assert!((rx(t) * p - want).abs().max_element() <= 2.0 * R::EPSILON);
                }
            }

            #[test]
            fn ry_matches_corrected_lecture_equations() {
                // DESIGN.md: x' = x cos θ + z sin θ, z' = −x sin θ + z cos θ (the matrix is right).
                let mut rng = Rng(2);
                for _ in 0..200 {
                    let t = (4.0 * rng.sym()) as R;
                    let p = v(rng.sym(), rng.sym(), rng.sym());
                    let (s, c) = t.sin_cos();
                    let want = V3::new(p.x * c + p.z * s, p.y, -p.x * s + p.z * c);
                    assert!((ry(t) * p - want).abs().max_element() <= 2.0 * R::EPSILON);
                }
            }

            #[test]
            fn rz_matches_lecture_equations() {
                let mut rng = Rng(3);
                for _ in 0..200 {
                    let t = (4.0 * rng.sym()) as R;
                    let p = v(rng.sym(), rng.sym(), rng.sym());
                    let (s, c) = t.sin_cos();
                    let want = V3::new(p.x * c - p.y * s, p.x * s + p.y * c, p.z);
                    assert!((rz(t) * p - want).abs().max_element() <= 2.0 * R::EPSILON);
                }
            }

            #[test]
            fn lecture_matrices_as_written_row_major() {
                let t: R = 0.3;
                let (s0, c0) = t.sin_cos();
                // cos and sin to an ulp (std or libm), then the exact layout of the lecture.
                let (c, s) = (rz(t).x_axis.x, rz(t).x_axis.y);
                assert!((c - c0).abs() <= R::EPSILON && (s - s0).abs() <= R::EPSILON);
                let (c, s) = (f64::from(c), f64::from(s));
                assert_eq!(rows(rx(t)), [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]);
                assert_eq!(rows(ry(t)), [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]);
                assert_eq!(rows(rz(t)), [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]);
            }

            #[test]
            fn right_hand_rule_ry_takes_z_to_x() {
                let h = core::f64::consts::FRAC_PI_2 as R;
                let tol = R::EPSILON;
                assert!((ry(h) * V3::Z - V3::X).length() <= tol);
                assert!((Rotation::from_rotation_y(h) * V3::Z - V3::X).length() <= tol);
                assert!((Rotation::from_rotation_y(h).to_matrix() * V3::Z - V3::X).length() <= tol);
            }

            #[test]
            fn right_hand_rule_rx_takes_y_to_z_and_rz_takes_x_to_y() {
                let h = core::f64::consts::FRAC_PI_2 as R;
                let tol = R::EPSILON;
                assert!((rx(h) * V3::Y - V3::Z).length() <= tol);
                assert!((rx(h) * V3::Z + V3::Y).length() <= tol);
                assert!((rz(h) * V3::X - V3::Y).length() <= tol);
                assert!((rz(h) * V3::Y + V3::X).length() <= tol);
            }

            #[test]
            fn rx_ry_rz_equal_the_quaternion_rotations() {
                let mut rng = Rng(4);
                let mut worst: f64 = 0.0;
                for _ in 0..2000 {
                    let t = (3.2 * rng.sym()) as R;
                    worst = worst.max(max_abs_diff(rx(t), Rotation::from_rotation_x(t).to_matrix()));
                    worst = worst.max(max_abs_diff(ry(t), Rotation::from_rotation_y(t).to_matrix()));
                    worst = worst.max(max_abs_diff(rz(t), Rotation::from_rotation_z(t).to_matrix()));
                }
                eprintln!("measured {PREC}: max |R_axis(t) − to_matrix(from_rotation_axis(t))| = {worst:e}");
                assert!(worst <= AXIS_MATRIX_DIFF, "{worst:e}");
            }

            #[test]
            fn lecture_xyz_sequence_matrix_applies_x_first() {
                // The lecture's closed form for the (x y z) sequence. It is printed as the
                // product "Rx Ry Rz", but its entries are those of Rz·Ry·Rx (x applied first,
                // column vectors): row 0 of Rx·Ry·Rz would be [cy cz, −cy sz, sy].
                let (x, y, z): (R, R, R) = (0.3, -1.1, 2.5);
                let (sx, cx) = x.sin_cos();
                let (sy, cy) = y.sin_cos();
                let (sz, cz) = z.sin_cos();
                let lecture = M3::from_cols_array_2d(&[
                    [cy * cz, sx * sy * cz - cx * sz, sx * sz + cx * sy * cz],
                    [cy * sz, cx * cz + sx * sy * sz, cx * sy * sz - sx * cz],
                    [-sy, sx * cy, cx * cy],
                ])
                .transpose();
                let product = rz(z) * ry(y) * rx(x);
                let e = max_abs_diff(product, lecture);
                eprintln!("measured {PREC}: |Rz·Ry·Rx − lecture's (x y z) matrix| = {e:e}");
                assert!(e <= 2.0 * f64::from(R::EPSILON), "{e:e}");
                assert!(max_abs_diff(rx(x) * ry(y) * rz(z), lecture) > 0.5);
                // The quaternion route agrees: Rz·Ry·Rx applies Rx first.
                let q = Rotation::from_rotation_z(z) * Rotation::from_rotation_y(y) * Rotation::from_rotation_x(x);
                let e = max_abs_diff(q.to_matrix(), lecture);
                assert!(e <= 4.0 * f64::from(R::EPSILON), "{e:e}");
            }

            // ---- quaternion → matrix ----------------------------------------------------

            #[test]
            fn to_matrix_is_orthonormal_with_det_one() {
                let (mut dev, mut d1): (f64, f64) = (0.0, 0.0);
                for q in all_quats() {
                    let m = rot(q).to_matrix();
                    dev = dev.max(orthonormality(m));
                    d1 = d1.max((det(m) - 1.0).abs());
                }
                eprintln!("measured {PREC}: to_matrix max |MᵀM − I| = {dev:e}, max |det − 1| = {d1:e}");
                assert!(dev <= TO_MATRIX_ORTHONORMALITY, "{dev:e}");
                assert!(d1 <= TO_MATRIX_DET, "{d1:e}");
            }

            #[test]
            fn to_matrix_rotates_like_the_quaternion() {
                let mut rng = Rng(5);
                let mut worst: f64 = 0.0;
                for q in all_quats() {
                    let r = rot(q);
                    let p = v(rng.sym(), rng.sym(), rng.sym());
                    // glam's sandwich product q v q* (`Rotation::rotate` is the matrix's own).
                    let d = (r.to_matrix() * p - r.to_quat() * p).abs().max_element();
                    worst = worst.max(f64::from(d));
                }
                eprintln!("measured {PREC}: |M v − q v q*| = {worst:e}");
                assert!(worst <= MATRIX_VS_QUAT_ROTATE, "{worst:e}");
            }

            #[test]
            fn q_and_minus_q_give_the_same_matrix() {
                for q in all_quats() {
                    let r = rot(q);
                    assert_eq!(r.to_matrix(), (-r).to_matrix());
                }
            }

            #[test]
            fn to_axes_are_the_columns_and_the_images_of_xyz() {
                let mut rng = Rng(6);
                for _ in 0..500 {
                    let r = rot(rng.ball_quat());
                    let m = r.to_matrix();
                    let [a, b, c] = r.to_axes();
                    assert_eq!([a, b, c], [m.x_axis, m.y_axis, m.z_axis]);
                    assert!((a - r * V3::X).length() <= 4.0 * R::EPSILON);
                    assert!((b - r * V3::Y).length() <= 4.0 * R::EPSILON);
                    assert!((c - r * V3::Z).length() <= 4.0 * R::EPSILON);
                }
            }

            #[test]
            fn to_rows_is_row_major() {
                let r = Rotation::from_rotation_z(core::f64::consts::FRAC_PI_2 as R);
                let want = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
                for (got, want) in r.to_rows().iter().zip(want) {
                    for (g, w) in got.iter().zip(want) {
                        assert!((f64::from(*g) - w).abs() <= f64::from(R::EPSILON));
                    }
                }
                let back = Rotation::from_rows(r.to_rows()).unwrap();
                assert!(back.angle_to(r) <= 2.0 * R::EPSILON);
                let typed = Rotation::from_rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
                assert!(typed.angle_to(r) <= 2.0 * R::EPSILON);
                assert!((typed * V3::X - V3::Y).length() <= R::EPSILON);
            }

            // ---- matrix → quaternion ----------------------------------------------------

            #[test]
            fn from_matrix_of_to_matrix_is_the_rotation() {
                let (mut worst, mut wq): (f64, f64) = (0.0, 0.0);
                let mut worst_q = [0.0; 4];
                for q in all_quats() {
                    let r = rot(q);
                    let back = Rotation::from_matrix(r.to_matrix()).unwrap();
                    let e = ang(back, r);
                    if e > worst {
                        worst = e;
                        worst_q = q;
                    }
                    wq = wq.max(f64::from((back.to_quat().length() - 1.0).abs()));
                    assert!(back.to_quat().w >= 0.0);
                    assert_eq!(back, Rotation::from_matrix_unchecked(r.to_matrix()));
                }
                eprintln!("measured {PREC}: quat → matrix → quat angle error = {worst:e} (at {worst_q:?}), | |q| − 1 | = {wq:e}");
                assert!(worst <= ROUND_TRIP_QMQ, "{worst:e}");
                assert!(wq <= UNIT_QUAT, "{wq:e}");
            }

            #[test]
            fn matrix_quat_matrix_round_trip() {
                let mut worst: f64 = 0.0;
                for q in all_quats() {
                    let m = rot(q).to_matrix();
                    let back = Rotation::from_matrix(m).unwrap().to_matrix();
                    worst = worst.max(max_abs_diff(m, back));
                }
                eprintln!("measured {PREC}: matrix → quat → matrix max entry error = {worst:e}");
                assert!(worst <= ROUND_TRIP_MQM, "{worst:e}");
            }

            #[test]
            fn from_matrix_near_half_turns_about_coordinate_axes() {
                // The classic failure of trace-only formulas: 180° about x, y, z.
                for m in [
                    M3::from_diagonal(V3::new(1.0, -1.0, -1.0)),
                    M3::from_diagonal(V3::new(-1.0, 1.0, -1.0)),
                    M3::from_diagonal(V3::new(-1.0, -1.0, 1.0)),
                ] {
                    let r = Rotation::from_matrix(m).unwrap();
                    assert!((r.angle() - core::f64::consts::PI as R).abs() <= 2.0 * R::EPSILON);
                    assert_eq!(r.to_matrix(), m);
                }
            }

            #[test]
            fn composition_equals_the_matrix_product() {
                let mut rng = Rng(7);
                let mut worst: f64 = 0.0;
                for _ in 0..5000 {
                    let (a, b) = (rot(rng.ball_quat()), rot(rng.ball_quat()));
                    worst = worst.max(max_abs_diff((a * b).to_matrix(), a.to_matrix() * b.to_matrix()));
                }
                eprintln!("measured {PREC}: max |M(a·b) − M(a)·M(b)| = {worst:e}");
                assert!(worst <= COMPOSITION, "{worst:e}");
            }

            proptest! {
                #[test]
                fn prop_to_matrix_orthonormal_det_one(x in -1.0f64..1.0, y in -1.0f64..1.0, z in -1.0f64..1.0, w in -1.0f64..1.0) {
                    prop_assume!(x * x + y * y + z * z + w * w > 1e-6);
                    let m = Rotation::from_xyzw(x as R, y as R, z as R, w as R).unwrap().to_matrix();
                    prop_assert!(orthonormality(m) <= TO_MATRIX_ORTHONORMALITY);
                    prop_assert!((det(m) - 1.0).abs() <= TO_MATRIX_DET);
                }

                #[test]
                fn prop_matrix_round_trip(x in -1.0f64..1.0, y in -1.0f64..1.0, z in -1.0f64..1.0, w in -1.0f64..1.0) {
                    prop_assume!(x * x + y * y + z * z + w * w > 1e-6);
                    let r = Rotation::from_xyzw(x as R, y as R, z as R, w as R).unwrap();
                    let back = Rotation::from_matrix(r.to_matrix()).unwrap();
                    prop_assert!(ang(back, r) <= ROUND_TRIP_QMQ);
                    prop_assert!(max_abs_diff(back.to_matrix(), r.to_matrix()) <= ROUND_TRIP_MQM);
                }

                #[test]
                fn prop_composition_is_matrix_product(a in proptest::array::uniform4(-1.0f64..1.0), b in proptest::array::uniform4(-1.0f64..1.0)) {
                    let (Ok(ra), Ok(rb)) = (Rotation::from_xyzw(a[0] as R, a[1] as R, a[2] as R, a[3] as R),
                                            Rotation::from_xyzw(b[0] as R, b[1] as R, b[2] as R, b[3] as R)) else { return Ok(()); };
                    prop_assert!(max_abs_diff((ra * rb).to_matrix(), ra.to_matrix() * rb.to_matrix()) <= COMPOSITION);
                }

                #[test]
                fn prop_q_and_minus_q_same_matrix(a in proptest::array::uniform4(-1.0f64..1.0)) {
                    if let Ok(r) = Rotation::from_xyzw(a[0] as R, a[1] as R, a[2] as R, a[3] as R) {
                        prop_assert_eq!(r.to_matrix(), (-r).to_matrix());
                        prop_assert_eq!(Rotation::from_matrix(r.to_matrix()), Rotation::from_matrix((-r).to_matrix()));
                    }
                }

                #[test]
                fn prop_from_matrix_unchecked_never_panics(e in proptest::array::uniform9(proptest::num::f64::ANY)) {
                    let m = M3::from_cols_array(&e.map(|x| x as R));
                    let _ = Rotation::from_matrix_unchecked(m);
                    let _ = Rotation::from_matrix(m);
                    let _ = Rotation::from_matrix_orthonormalize(m);
                    let _ = Rotation::from_matrix_with_tolerance(m, R::INFINITY);
                    let r = Rotation::from_matrix_unchecked(m);
                    if m.is_finite() {
                        // Any finite matrix gives a unit quaternion (the pivot is at least 1),
                        // unless its entries are so large that the pivot overflows.
                        let big = m.abs().to_cols_array().iter().fold(0.0 as R, |a, &b| a.max(b));
                        if big < 1e3 {
                            prop_assert!((r.to_quat().length() - 1.0).abs() <= 4.0 * R::EPSILON);
                        }
                    }
                }
            }

            // ---- checked constructors: errors -------------------------------------------

            #[test]
            fn from_matrix_rejects_non_finite_entries() {
                for i in 0..9 {
                    for bad in [R::NAN, R::INFINITY, R::NEG_INFINITY] {
                        let mut e = M3::IDENTITY.to_cols_array();
                        e[i] = bad;
                        let m = M3::from_cols_array(&e);
                        assert_eq!(Rotation::from_matrix(m), Err(Error::NonFinite));
                        assert_eq!(Rotation::from_matrix_orthonormalize(m), Err(Error::NonFinite));
                        assert_eq!(Rotation::from_matrix_with_tolerance(m, R::INFINITY), Err(Error::NonFinite));
                    }
                }
            }

            #[test]
            fn from_matrix_reports_the_deviation_of_a_non_orthonormal_matrix() {
                let h: R = 1e-3;
                let m = M3::from_diagonal(V3::new(1.0, 1.0, 1.0 + h));
                let s = f64::from(1.0 + h);
                let want = s * s - 1.0;
                match Rotation::from_matrix(m) {
                    Err(Error::NotOrthonormal { deviation }) => assert_eq!(deviation, want),
                    other => panic!("{other:?}"),
                }
                // A shear: MᵀM − I = [[0, s, 0], [s, s², 0], [0, 0, 0]].
                let s: R = 0.25;
                let shear = M3::from_cols(V3::X, V3::new(s, 1.0, 0.0), V3::Z);
                assert_eq!(Rotation::from_matrix(shear), Err(Error::NotOrthonormal { deviation: 0.25 }));
                // A rotation with one column scaled by 1.01: deviation 1.01² − 1.
                let r = rot([0.1, 0.7, -0.3, 0.6]).to_matrix();
                let k: R = 1.01;
                let scaled = M3::from_cols(r.x_axis, r.y_axis * k, r.z_axis);
                match Rotation::from_matrix(scaled) {
                    Err(Error::NotOrthonormal { deviation }) => {
                        let want = f64::from(k) * f64::from(k) - 1.0;
                        // r itself is orthonormal only to TO_MATRIX_ORTHONORMALITY.
                        assert!((deviation - want).abs() <= 3.0 * TO_MATRIX_ORTHONORMALITY, "{deviation} vs {want}");
                    }
                    other => panic!("{other:?}"),
                }
            }

            #[test]
            fn from_matrix_tolerance_boundary_is_inclusive() {
                let h: R = 1e-3;
                let m = M3::from_diagonal(V3::new(1.0, 1.0, 1.0 + h));
                let s = f64::from(1.0 + h);
                let dev = s * s - 1.0;
                let just_above = (dev * (1.0 + 1e-6)) as R;
                let just_below = (dev * (1.0 - 1e-6)) as R;
                let r = Rotation::from_matrix_with_tolerance(m, just_above).unwrap();
                assert!(r.angle() <= R::EPSILON);
                assert_eq!(
                    Rotation::from_matrix_with_tolerance(m, just_below),
                    Err(Error::NotOrthonormal { deviation: dev })
                );
            }

            #[test]
            fn from_matrix_accepts_within_default_tolerance() {
                // 7 significant digits, as a person types them: R_z(30°).
                let c = 0.8660254 as R;
                let m = M3::from_cols(V3::new(c, 0.5, 0.0), V3::new(-0.5, c, 0.0), V3::Z);
                let r = Rotation::from_matrix(m).unwrap();
                let want = Rotation::from_rotation_z((30.0f64).to_radians() as R);
                assert!(ang(r, want) <= 1e-7_f64.max(f64::from(R::EPSILON)), "{}", r.angle_to(want));
            }

            #[test]
            fn from_matrix_rejects_reflections() {
                let mut rng = Rng(8);
                assert_eq!(Rotation::from_matrix(-M3::IDENTITY), Err(Error::Reflection));
                assert_eq!(Rotation::from_matrix(M3::from_diagonal(V3::new(1.0, 1.0, -1.0))), Err(Error::Reflection));
                for _ in 0..200 {
                    let m = rot(rng.ball_quat()).to_matrix();
                    let mirrored = M3::from_cols(-m.x_axis, m.y_axis, m.z_axis);
                    assert_eq!(Rotation::from_matrix(mirrored), Err(Error::Reflection));
                    assert_eq!(Rotation::from_matrix_orthonormalize(mirrored), Err(Error::Reflection));
                    assert_eq!(Rotation::from_rows(rows_of(mirrored)), Err(Error::Reflection));
                }
                // A reflection that is not orthonormal is reported as not orthonormal.
                let m = M3::from_diagonal(V3::new(1.0, 1.0, -1.5));
                assert_eq!(Rotation::from_matrix(m), Err(Error::NotOrthonormal { deviation: 1.25 }));
            }

            fn rows_of(m: M3) -> [[R; 3]; 3] {
                m.transpose().to_cols_array_2d()
            }

            #[test]
            fn from_matrix_tolerance_argument_is_validated() {
                let what = "tolerance must be >= 0 (and not NaN)";
                assert_eq!(Rotation::from_matrix_with_tolerance(M3::IDENTITY, R::NAN), Err(Error::OutOfRange { what }));
                assert_eq!(Rotation::from_matrix_with_tolerance(M3::IDENTITY, -1e-6), Err(Error::OutOfRange { what }));
                assert_eq!(Rotation::from_matrix_with_tolerance(M3::IDENTITY, 0.0), Ok(Rotation::IDENTITY));
                assert_eq!(Rotation::from_matrix_with_tolerance(M3::IDENTITY, R::INFINITY), Ok(Rotation::IDENTITY));
                // A huge tolerance lets singular matrices through the test: they are Singular.
                assert_eq!(Rotation::from_matrix_with_tolerance(M3::ZERO, R::INFINITY), Err(Error::Singular));
                let flat = M3::from_diagonal(V3::new(1.0, 1.0, 0.0));
                assert_eq!(Rotation::from_matrix_with_tolerance(flat, 1.0), Err(Error::Singular));
                // Exactly singular, but its determinant rounds to a tiny non-zero of either sign
                // in working precision (found by the fuzzer): Singular, never Reflection.
                let (t, b, c): (R, R, R) = (4.881_987_5e-25, 0.747_056_4, 0.747_058_8);
                let rank2 = M3::from_cols(V3::new(t, t, t), V3::new(t, t, b), V3::new(c, c, c)).transpose(); // rows
                assert_eq!(Rotation::from_matrix_with_tolerance(rank2, 1.0), Err(Error::Singular));
                for s in [1.0, -1.0] {
                    let skew = M3::from_cols(V3::X, V3::new(0.0, 1e-3, 0.0), V3::new(0.0, 0.0, s));
                    let want = if s > 0.0 { Ok(()) } else { Err(Error::Reflection) };
                    assert_eq!(Rotation::from_matrix_with_tolerance(skew, 1.0).map(|_| ()), want);
                }
                // ... and far-off matrices with det > 0 still give a unit quaternion.
                let r = Rotation::from_matrix_with_tolerance(M3::from_diagonal(V3::new(3.0, 2.0, 1.0)), R::INFINITY).unwrap();
                assert!((r.to_quat().length() - 1.0).abs() <= 2.0 * R::EPSILON);
            }

            #[test]
            fn from_matrix_huge_entries_report_a_finite_or_infinite_deviation_never_nan() {
                let big = R::MAX / 2.0;
                let m = M3::from_cols(V3::new(big, -big, 0.0), V3::new(big, big, 0.0), V3::Z);
                for m in [m, m * 1e-10] {
                    match Rotation::from_matrix(m) {
                        Err(Error::NotOrthonormal { deviation }) => assert!(!deviation.is_nan() && deviation > 1e30),
                        other => panic!("{other:?}"),
                    }
                }
                // With an infinite tolerance: refused if the deviation overflows even in f64
                // (f64 input), else singular by the crate's one rule (its singular values are
                // `big·√2, big·√2, 1`: a reciprocal condition number far below 8ε).
                match Rotation::from_matrix_with_tolerance(m, R::INFINITY) {
                    Err(Error::NotOrthonormal { deviation }) => assert_eq!(deviation, f64::INFINITY),
                    Err(Error::Singular) => assert_eq!(core::mem::size_of::<R>(), 4),
                    other => panic!("{other:?}"),
                }
                // The same columns with a large third column: R_z(−45°) times a diagonal scale.
                let m = M3::from_cols(V3::new(big, -big, 0.0), V3::new(big, big, 0.0), V3::Z * big);
                let got = Rotation::from_matrix_orthonormalize(m).unwrap();
                let want = Rotation::from_rotation_z(-core::f64::consts::FRAC_PI_4 as R);
                assert!(got.angle_to(want) <= 2.0 * R::EPSILON, "{}", got.angle_to(want));
            }

            // ---- nearest rotation ---------------------------------------------------------

            /// `Rᵀ M` in f64 rows.
            fn rt_m(r: Rotation, m: M3) -> [[f64; 3]; 3] {
                let (a, b) = (rows(r.to_matrix()), rows(m));
                let mut out = [[0.0; 3]; 3];
                for i in 0..3 {
                    for j in 0..3 {
                        out[i][j] = (0..3).map(|k| a[k][i] * b[k][j]).sum();
                    }
                }
                out
            }

            /// The polar-factor property: Rᵀ M is symmetric (returns the asymmetry relative
            /// to ‖M‖) and positive definite (Sylvester's leading minors).
            fn polar_check(r: Rotation, m: M3) -> f64 {
                let s = rt_m(r, m);
                let norm = rows(m).iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
                let asym = [(0, 1), (0, 2), (1, 2)]
                    .iter()
                    .map(|&(i, j)| (s[i][j] - s[j][i]).abs())
                    .fold(0.0, f64::max);
                let m1 = s[0][0];
                let m2 = s[0][0] * s[1][1] - s[0][1] * s[1][0];
                let m3 = s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1])
                    - s[0][1] * (s[1][0] * s[2][2] - s[1][2] * s[2][0])
                    + s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0]);
                assert!(m1 > 0.0 && m2 > 0.0 && m3 > 0.0, "RᵀM not positive definite: {s:?}");
                asym / norm
            }

            /// A random symmetric positive definite matrix with eigenvalues in [1/k, k].
            fn spd(rng: &mut Rng, k: f64) -> M3 {
                let q = rot(rng.ball_quat()).to_matrix();
                let d = M3::from_diagonal(V3::new(
                    k.powf(rng.sym()) as R,
                    k.powf(rng.sym()) as R,
                    k.powf(rng.sym()) as R,
                ));
                let s = q * d * q.transpose();
                (s + s.transpose()) * 0.5
            }

            #[test]
            fn orthonormalize_recovers_r_from_r_times_spd() {
                // Against the exact R: includes the rounding of m = R·S itself, amplified by
                // the conditioning of the polar factor (up to ~cond(S)).
                let mut rng = Rng(9);
                for (k, bound) in [(1.001, ORTHO_K1), (10.0, ORTHO_K10)] {
                    let mut worst: f64 = 0.0;
                    for _ in 0..3000 {
                        let r = rot(rng.ball_quat());
                        let m = r.to_matrix() * spd(&mut rng, k);
                        let got = Rotation::from_matrix_orthonormalize(m).unwrap();
                        worst = worst.max(ang(got, r));
                    }
                    eprintln!("measured {PREC}: orthonormalize(R·S), cond(S) ≤ {:.0e}: angle error to R {worst:e}", k * k);
                    assert!(worst <= bound, "k = {k}: {worst:e}");
                }
            }

            #[test]
            fn orthonormalize_is_backward_stable_at_any_condition() {
                // Rᵀ m symmetric positive definite is what defines the polar factor; its
                // asymmetry relative to ‖m‖ is the backward error, ~ε whatever cond(m).
                let mut rng = Rng(15);
                let mut asym: f64 = 0.0;
                for k in [1.001, 10.0, 100.0, 300.0] {
                    for _ in 0..2000 {
                        let r = rot(rng.ball_quat());
                        let m = r.to_matrix() * spd(&mut rng, k);
                        let got = Rotation::from_matrix_orthonormalize(m).unwrap();
                        asym = asym.max(polar_check(got, m));
                    }
                }
                eprintln!("measured {PREC}: orthonormalize(R·S), cond(S) ≤ 9e4: asymmetry of RᵀM/‖M‖ {asym:e}");
                assert!(asym <= ORTHO_ASYM, "{asym:e}");
            }

            #[test]
            fn orthonormalize_gives_the_nearest_rotation_of_a_drifted_matrix() {
                let mut rng = Rng(10);
                let frob = |a: M3, b: M3| -> f64 {
                    rows(a).iter().flatten().zip(rows(b).iter().flatten()).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
                };
                let mut asym: f64 = 0.0;
                for i in 0..500 {
                    let r = rot(rng.ball_quat());
                    let noise = [1e-6, 1e-4, 1e-2, 0.2][i % 4];
                    let e = M3::from_cols(
                        v(rng.sym(), rng.sym(), rng.sym()),
                        v(rng.sym(), rng.sym(), rng.sym()),
                        v(rng.sym(), rng.sym(), rng.sym()),
                    ) * (noise as R);
                    let m = r.to_matrix() + e;
                    let got = Rotation::from_matrix_orthonormalize(m).unwrap();
                    asym = asym.max(polar_check(got, m));
                    // Brute force: every rotation near the answer is farther from m.
                    let d0 = frob(m, got.to_matrix());
                    for step in [1e-1f64, 1e-2, 1e-3] {
                        for _ in 0..8 {
                            let u = rng.unit3();
                            let (s, c) = (0.5 * step).sin_cos();
                            let p = Rotation::from_xyzw((u[0] * s) as R, (u[1] * s) as R, (u[2] * s) as R, c as R).unwrap();
                            let d = frob(m, (got * p).to_matrix());
                            assert!(d > d0, "noise {noise}, step {step}: {d} <= {d0}");
                        }
                    }
                }
                eprintln!("measured {PREC}: orthonormalize(R + E) asymmetry of RᵀM/‖M‖ {asym:e}");
                assert!(asym <= ORTHO_ASYM, "{asym:e}");
            }

            #[test]
            fn orthonormalize_of_a_rotation_is_that_rotation() {
                let mut worst: f64 = 0.0;
                for q in all_quats() {
                    let r = rot(q);
                    let got = Rotation::from_matrix_orthonormalize(r.to_matrix()).unwrap();
                    worst = worst.max(ang(got, r));
                    assert!(f64::from((got.to_quat().length() - 1.0).abs()) <= UNIT_QUAT);
                    assert!(got.to_quat().w >= 0.0);
                }
                eprintln!("measured {PREC}: orthonormalize(to_matrix(q)) angle error {worst:e}");
                assert!(worst <= ORTHO_OF_ROTATION, "{worst:e}");
            }

            #[test]
            fn orthonormalize_is_scale_invariant_huge_and_subnormal() {
                let mut rng = Rng(11);
                for _ in 0..200 {
                    let r = rot(rng.ball_quat());
                    let m = r.to_matrix();
                    let base = Rotation::from_matrix_orthonormalize(m).unwrap();
                    for s in [R::MAX / 2.0, 1e20 as R, 1e-20 as R, R::MIN_POSITIVE, R::MIN_POSITIVE * (1u64 << 20) as R * R::EPSILON] {
                        let got = Rotation::from_matrix_orthonormalize(m * s).unwrap();
                        // Subnormal entries carry only the bits above the smallest subnormal.
                        let quantum = f64::from(R::MIN_POSITIVE * R::EPSILON) / f64::from(s);
                        let tol = 4.0 * f64::from(R::EPSILON) + 8.0 * quantum;
                        assert!(ang(got, base) <= tol, "scale {s:e}: {}", got.angle_to(base));
                    }
                }
            }

            #[test]
            fn orthonormalize_errors() {
                assert_eq!(Rotation::from_matrix_orthonormalize(M3::ZERO), Err(Error::Singular));
                let rank2 = M3::from_diagonal(V3::new(1.0, 2.0, 0.0));
                assert_eq!(Rotation::from_matrix_orthonormalize(rank2), Err(Error::Singular));
                let rank1 = M3::from_cols(V3::new(1.0, 2.0, 3.0), V3::new(2.0, 4.0, 6.0), V3::new(-1.0, -2.0, -3.0));
                assert_eq!(Rotation::from_matrix_orthonormalize(rank1), Err(Error::Singular));
                let nearly = M3::from_diagonal(V3::new(1.0, 1.0, 4.0 * R::EPSILON));
                assert_eq!(Rotation::from_matrix_orthonormalize(nearly), Err(Error::Singular));
                assert_eq!(Rotation::from_matrix_orthonormalize(-M3::IDENTITY), Err(Error::Reflection));
                assert_eq!(Rotation::from_matrix_orthonormalize(M3::from_diagonal(V3::new(2.0, 3.0, -0.5))), Err(Error::Reflection));
            }

            #[test]
            fn orthonormalize_ill_conditioned_but_accepted() {
                // rcond just above the 8ε threshold: still converges, still the polar factor.
                let mut rng = Rng(12);
                let mut worst: f64 = 0.0;
                for small in [1e-3, 1e4 * f64::from(R::EPSILON), 1e3 * f64::from(R::EPSILON), 100.0 * f64::from(R::EPSILON), 24.0 * f64::from(R::EPSILON)] {
                    for _ in 0..50 {
                        let r = rot(rng.ball_quat());
                        let q = rot(rng.ball_quat()).to_matrix();
                        let s = q * M3::from_diagonal(V3::new(1.0, 1.0, small as R)) * q.transpose();
                        let s = (s + s.transpose()) * 0.5;
                        let m = r.to_matrix() * s;
                        let got = Rotation::from_matrix_orthonormalize(m)
                            .unwrap_or_else(|e| panic!("small {small:e}: {e:?}"));
                        // One tiny singular value: the polar factor stays well conditioned.
                        worst = worst.max(ang(got, r));
                    }
                }
                eprintln!("measured {PREC}: orthonormalize(R·S), S with one singular value down to 24ε: angle error to R {worst:e}");
                assert!(worst <= ORTHO_ILL, "{worst:e}");
            }

            // ---- 4x4 ------------------------------------------------------------------------

            #[test]
            fn to_mat4_is_homogeneous_without_translation() {
                let mut rng = Rng(13);
                for _ in 0..200 {
                    let r = rot(rng.ball_quat());
                    let m4 = r.to_mat4();
                    let m3 = r.to_matrix();
                    assert_eq!(m4.x_axis, m3.x_axis.extend(0.0));
                    assert_eq!(m4.y_axis, m3.y_axis.extend(0.0));
                    assert_eq!(m4.z_axis, m3.z_axis.extend(0.0));
                    assert_eq!(m4.w_axis, V4::W);
                    assert_eq!(M4::from(r), m4);
                    assert_eq!(M3::from(r), m3);
                    assert_eq!(Rotation::from_mat4(m4), Rotation::from_matrix(m3));
                    assert_eq!(Rotation::try_from(m3), Rotation::from_matrix(m3));
                }
            }

            #[test]
            fn from_mat4_rejects_translation_projection_and_non_finite() {
                let r = rot([0.2, -0.4, 0.1, 0.8]);
                let m = r.to_mat4();
                let mut t = m;
                t.w_axis = V4::new(0.0, 0.0, 1.0, 1.0);
                assert_eq!(Rotation::from_mat4(t), Err(Error::NotRotationMat4));
                let mut p = m;
                p.z_axis.w = 0.1;
                assert_eq!(Rotation::from_mat4(p), Err(Error::NotRotationMat4));
                let mut h = m;
                h.w_axis.w = 2.0;
                assert_eq!(Rotation::from_mat4(h), Err(Error::NotRotationMat4));
                let mut tiny = m;
                tiny.w_axis = V4::new(1e-7, 0.0, 0.0, 1.0);
                assert_eq!(Rotation::from_mat4(tiny), Rotation::from_matrix(r.to_matrix()));
                for i in 0..16 {
                    let mut e = m.to_cols_array();
                    e[i] = R::NAN;
                    assert_eq!(Rotation::from_mat4(M4::from_cols_array(&e)), Err(Error::NonFinite));
                }
                let scaled = M4::from_mat3(r.to_matrix() * 2.0);
                assert!(matches!(Rotation::from_mat4(scaled), Err(Error::NotOrthonormal { .. })));
            }

            // ---- the lecture's basis matrix -------------------------------------------------

            #[test]
            fn lecture_basis_matrix_takes_abc_onto_xyz() {
                let mut rng = Rng(14);
                let mut worst: f64 = 0.0;
                for _ in 0..2000 {
                    let m = rot(rng.ball_quat()).to_matrix();
                    // Rows a, b, c of an orthonormal right-handed matrix.
                    let (a, b, c) = (m.row(0), m.row(1), m.row(2));
                    // The lecture's relations.
                    let t = 4.0 * R::EPSILON;
                    assert!((a - b.cross(c)).length() <= t && (b - c.cross(a)).length() <= t && (c - a.cross(b)).length() <= t);
                    let r = Rotation::from_basis(a, b, c).unwrap();
                    for (u, axis) in [(a, V3::X), (b, V3::Y), (c, V3::Z)] {
                        worst = worst.max(f64::from((r * u - axis).length()));
                    }
                    // Its matrix has rows a, b, c.
                    assert!(max_abs_diff(r.to_matrix(), m) <= BASIS_MATRIX);
                    // from_axes is the inverse; to_axes gives the columns back.
                    let f = Rotation::from_axes(a, b, c).unwrap();
                    assert!(f.angle_to(r.inverse()) <= 2.0 * R::EPSILON);
                    let [x, y, z] = f.to_axes();
                    assert!((x - a).length() <= 4.0 * R::EPSILON && (y - b).length() <= 4.0 * R::EPSILON && (z - c).length() <= 4.0 * R::EPSILON);
                }
                eprintln!("measured {PREC}: from_basis |R a − x| = {worst:e}");
                assert!(worst <= BASIS_MATRIX, "{worst:e}");
            }

            #[test]
            fn from_basis_rejects_bad_bases() {
                let (a, b, c) = (V3::X, V3::Y, V3::Z);
                assert_eq!(Rotation::from_basis(a, b, c), Ok(Rotation::IDENTITY));
                let k: R = 1.001;
                let want = f64::from(k) * f64::from(k) - 1.0;
                assert_eq!(Rotation::from_basis(a * k, b, c), Err(Error::NotOrthonormal { deviation: want }));
                assert_eq!(Rotation::from_axes(a, b, c * k), Err(Error::NotOrthonormal { deviation: want }));
                let skew = (b + a * 0.01).normalize();
                let want = f64::from(skew.x);
                assert_eq!(Rotation::from_basis(a, skew, c), Err(Error::NotOrthonormal { deviation: want }));
                assert_eq!(Rotation::from_basis(a, b, -c), Err(Error::Reflection));
                assert_eq!(Rotation::from_basis(b, a, c), Err(Error::Reflection));
                assert_eq!(Rotation::from_axes(a, c, b), Err(Error::Reflection));
                assert_eq!(Rotation::from_basis(a, b, V3::new(0.0, 0.0, R::NAN)), Err(Error::NonFinite));
                assert_eq!(Rotation::from_axes(V3::new(R::INFINITY, 0.0, 0.0), b, c), Err(Error::NonFinite));
                assert!(matches!(Rotation::from_basis(V3::ZERO, V3::ZERO, V3::ZERO), Err(Error::NotOrthonormal { deviation }) if deviation == 1.0));
                // Inside the tolerance: accepted (and normalised).
                let tiny = 0.4 * Rotation::BASIS_TOLERANCE;
                let r = Rotation::from_basis(a * (1.0 + tiny), b, c).unwrap();
                assert!((r.to_quat().length() - 1.0).abs() <= R::EPSILON);
            }

            #[test]
            fn lecture_basis_from_cross_products() {
                // Build c = a × b from two orthonormal vectors, as the lecture does.
                let a = V3::new(1.0, 1.0, 0.0).normalize();
                let b = V3::new(-1.0, 1.0, 0.0).normalize();
                let c = a.cross(b);
                assert!((c - V3::Z).length() <= R::EPSILON);
                let r = Rotation::from_basis(a, b, c).unwrap();
                // The rotation by −45° about z.
                let want = Rotation::from_rotation_z(-core::f64::consts::FRAC_PI_4 as R);
                assert!(r.angle_to(want) <= 2.0 * R::EPSILON);
            }
        }
    };
}

matrix_tests!(single, f32, f32, Vec3, Vec4, Mat3, Mat4, Quat, bounds {
    AXIS_MATRIX_DIFF = 1.5e-7,
    TO_MATRIX_ORTHONORMALITY = 4.5e-7,
    TO_MATRIX_DET = 5.5e-7,
    MATRIX_VS_QUAT_ROTATE = 7e-7,
    ROUND_TRIP_QMQ = 3.2e-7,
    ROUND_TRIP_MQM = 3e-7,
    UNIT_QUAT = 1.5e-7,
    COMPOSITION = 4.5e-7,
    ORTHO_K1 = 4.5e-7,
    ORTHO_K10 = 4e-6,
    ORTHO_ASYM = 5.5e-7,
    ORTHO_OF_ROTATION = 5e-7,
    ORTHO_ILL = 1e-5,
    BASIS_MATRIX = 5e-7,
});

matrix_tests!(double, f64, f64, DVec3, DVec4, DMat3, DMat4, DQuat, bounds {
    AXIS_MATRIX_DIFF = 3e-16,
    TO_MATRIX_ORTHONORMALITY = 1.1e-15,
    TO_MATRIX_DET = 1.4e-15,
    MATRIX_VS_QUAT_ROTATE = 1.1e-15,
    ROUND_TRIP_QMQ = 9e-16,
    ROUND_TRIP_MQM = 6e-16,
    UNIT_QUAT = 4.5e-16,
    COMPOSITION = 9e-16,
    ORTHO_K1 = 1.1e-15,
    ORTHO_K10 = 8e-15,
    ORTHO_ASYM = 1.3e-15,
    ORTHO_OF_ROTATION = 1.1e-15,
    ORTHO_ILL = 1e-13,
    BASIS_MATRIX = 9e-16,
});

/// f32 against the f64 path on the same input.
mod f32_vs_f64 {
    use super::{adversarial_quats, Rng};
    use rot_core::glam::{DMat3, DQuat, Mat3, Quat};

    fn all() -> Vec<[f64; 4]> {
        let mut rng = Rng(0xf32);
        let mut qs = adversarial_quats(&mut rng);
        qs.extend((0..20_000).map(|_| rng.ball_quat()));
        qs
    }

    fn f64_rot(q: [f64; 4]) -> rot_core::f64::Rotation {
        rot_core::f64::Rotation::from_quat(DQuat::from_xyzw(q[0], q[1], q[2], q[3])).unwrap()
    }

    /// The f32 rotation in f64, normalised there (its own norm error is not rotation).
    fn widen(r: rot_core::Rotation) -> rot_core::f64::Rotation {
        rot_core::f64::Rotation::from_quat(r.to_quat().as_dquat()).unwrap()
    }

    #[test]
    fn f32_from_matrix_of_rounded_f64_matrix() {
        // Matrices built in f64 and rounded to f32.
        let mut worst: f64 = 0.0;
        let mut worst_q = [0.0; 4];
        for q in all() {
            let r64 = f64_rot(q);
            let m32: Mat3 = r64.to_matrix().as_mat3();
            let got = rot_core::Rotation::from_matrix(m32).unwrap();
            // Reference: the f64 path on the same (rounded) matrix, its nearest rotation.
            let reference =
                rot_core::f64::Rotation::from_matrix_orthonormalize(m32.as_dmat3()).unwrap();
            let e = widen(got).angle_to(reference);
            if e > worst {
                worst = e;
                worst_q = q;
            }
            assert!(widen(got).angle_to(r64) <= 3e-7);
        }
        eprintln!("measured f32 vs f64: from_matrix(f32-rounded matrix) angle error {worst:e} at {worst_q:?}");
        assert!(worst <= 2.8e-7, "{worst:e}");
    }

    #[test]
    fn f32_to_matrix_against_f64() {
        let mut worst: f64 = 0.0;
        for q in all() {
            let q32 = Quat::from_xyzw(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32);
            let r32 = rot_core::Rotation::from_quat(q32).unwrap();
            let r64 = rot_core::f64::Rotation::from_quat(r32.to_quat().as_dquat()).unwrap();
            let d: DMat3 = r32.to_matrix().as_dmat3() - r64.to_matrix();
            let e = d.to_cols_array().iter().fold(0.0f64, |a, b| a.max(b.abs()));
            worst = worst.max(e);
        }
        eprintln!("measured f32 vs f64: to_matrix max entry error {worst:e}");
        assert!(worst <= 2.2e-7, "{worst:e}");
    }

    #[test]
    fn f32_rotate_against_f64() {
        // `Rotation::rotate` (M v) against the f64 rotation of the same stored quaternion,
        // relative to |v|; glam's q v q* on the same quaternion, for comparison.
        let mut rng = Rng(0x0707);
        let (mut worst, mut worst_glam): (f64, f64) = (0.0, 0.0);
        for q in all() {
            let q32 = Quat::from_xyzw(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32);
            let r32 = rot_core::Rotation::from_quat(q32).unwrap();
            let r64 = widen(r32);
            let u = [rng.sym(), rng.sym(), rng.sym()];
            for v in [u, [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]] {
                let v32 = rot_core::glam::Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32);
                let want = r64 * v32.as_dvec3();
                let len = v32.as_dvec3().length();
                worst = worst.max((r32.rotate(v32).as_dvec3() - want).length() / len);
                worst_glam =
                    worst_glam.max(((r32.to_quat() * v32).as_dvec3() - want).length() / len);
            }
        }
        eprintln!(
            "measured f32 vs f64: rotate error / |v| {worst:e} (glam's q v q*: {worst_glam:e})"
        );
        assert!(worst <= 2.2e-7, "{worst:e}");
    }

    #[test]
    fn f32_orthonormalize_against_f64() {
        // The f64 result on the same f32 matrix is the reference (its error is ~1e-16).
        let mut rng = Rng(0x0f32);
        let spd = |rng: &mut Rng, k: f64| -> DMat3 {
            let q = f64_rot(rng.ball_quat()).to_matrix();
            let d = DMat3::from_diagonal(rot_core::glam::DVec3::new(
                k.powf(rng.sym()),
                k.powf(rng.sym()),
                k.powf(rng.sym()),
            ));
            q * d * q.transpose()
        };
        for (k, bound) in [
            (1.0, 4.8e-7),
            (1.001, 4.8e-7),
            (10.0, 3.3e-6),
            (100.0, 2.6e-4),
        ] {
            let mut worst: f64 = 0.0;
            for _ in 0..5000 {
                let r = f64_rot(rng.ball_quat());
                let m32: Mat3 = (r.to_matrix() * spd(&mut rng, k)).as_mat3();
                let got = rot_core::Rotation::from_matrix_orthonormalize(m32).unwrap();
                let reference =
                    rot_core::f64::Rotation::from_matrix_orthonormalize(m32.as_dmat3()).unwrap();
                worst = worst.max(widen(got).angle_to(reference));
            }
            eprintln!(
                "measured f32 vs f64: orthonormalize(R·S), cond(S) ≤ {:.0e}: angle error {worst:e}",
                k * k
            );
            assert!(worst <= bound, "k = {k}: {worst:e}");
        }
    }

    #[test]
    fn f32_round_trip_against_f64() {
        let mut worst: f64 = 0.0;
        for q in all() {
            let q32 = Quat::from_xyzw(q[0] as f32, q[1] as f32, q[2] as f32, q[3] as f32);
            let r32 = rot_core::Rotation::from_quat(q32).unwrap();
            let back = rot_core::Rotation::from_matrix(r32.to_matrix()).unwrap();
            worst = worst.max(widen(back).angle_to(widen(r32)));
        }
        eprintln!("measured f32 vs f64: f32 quat → matrix → quat angle error {worst:e}");
        assert!(worst <= 3.3e-7, "{worst:e}");
    }
}
