//! The rigid transform exports (`rigid_*`, `apply_transforms`) in a real wasm engine: each writes
//! what rot-core's `RigidTransform` computes, bit for bit; scipy's compositions come out right;
//! refusals are statuses with messages (kinds 13 and 14 with their deviation).

use super::{num, out, rows, Rng};
use rot_core::f64 as d;
use rot_core::glam::{DVec3, Vec3};
use rot_core::{Attitude, Axes};
use rot_wasm as w;
use wasm_bindgen_test::wasm_bindgen_test;

const COMPOSE: &str = include_str!("../../../rot-core/tests/reference/rigid_compose.csv");

impl Rng {
    fn transform(&mut self) -> d::RigidTransform {
        let r = self.rotation();
        let s = 10f64.powf(6.0 * self.unit() - 3.0);
        let t = DVec3::new(self.unit() - 0.5, self.unit() - 0.5, self.unit() - 0.5) * s;
        d::RigidTransform::from_components(t, r).unwrap()
    }
}

/// The seven numbers of the scratch output, as a transform.
fn out_transform() -> d::RigidTransform {
    d::RigidTransform::from_pose_xyzw(out::<7>()).unwrap()
}

/// The frame code of `text` (`parse_axes`).
fn code(text: &str) -> u32 {
    let c = w::parse_axes(text);
    assert!(c >= 0, "{text}");
    c as u32
}

#[wasm_bindgen_test]
fn rigid_exports_write_what_rot_core_computes_bit_for_bit() {
    let mut rng = Rng(23);
    for _ in 0..100 {
        let a = rng.transform();
        let b = rng.transform();
        let [atx, aty, atz, aqx, aqy, aqz, aqw] = a.to_pose_xyzw();
        let [btx, bty, btz, bqx, bqy, bqz, bqw] = b.to_pose_xyzw();
        w::rigid_mul(
            atx, aty, atz, aqx, aqy, aqz, aqw, btx, bty, btz, bqx, bqy, bqz, bqw,
        );
        assert_eq!(out::<7>(), (a * b).to_pose_xyzw());
        w::rigid_inverse(atx, aty, atz, aqx, aqy, aqz, aqw);
        assert_eq!(out::<7>(), a.inverse().to_pose_xyzw());
        w::rigid_as_matrix(atx, aty, atz, aqx, aqy, aqz, aqw, true);
        assert_eq!(out::<16>(), a.to_mat4().to_cols_array());
        w::rigid_as_matrix(atx, aty, atz, aqx, aqy, aqz, aqw, false);
        let rows = a.to_rows4();
        assert_eq!(out::<16>(), core::array::from_fn(|i| rows[i / 4][i % 4]));
        w::set_scratch_input(&out::<16>());
        assert_eq!(w::rigid_from_matrix(false), 0);
        assert_eq!(
            out_transform(),
            d::RigidTransform::from_rows4(rows).unwrap()
        );
        w::rigid_as_exp_coords(atx, aty, atz, aqx, aqy, aqz, aqw);
        let e = a.to_exp_coords();
        assert_eq!(out::<6>(), e);
        assert_eq!(
            w::rigid_from_exp_coords(e[0], e[1], e[2], e[3], e[4], e[5]),
            0
        );
        assert_eq!(
            out_transform(),
            d::RigidTransform::from_exp_coords(e).unwrap()
        );
        w::rigid_as_dual_quat(atx, aty, atz, aqx, aqy, aqz, aqw, false);
        assert_eq!(out::<8>(), a.to_dual_quat().to_xyzw());
        w::rigid_as_dual_quat(atx, aty, atz, aqx, aqy, aqz, aqw, true);
        let dq = a.to_dual_quat().to_wxyz();
        assert_eq!(out::<8>(), dq);
        w::set_scratch_input(&dq);
        assert_eq!(w::rigid_from_dual_quat(true), 0);
        assert_eq!(
            out_transform(),
            d::RigidTransform::from_dual_quat(d::DualQuat::from_wxyz(dq)).unwrap()
        );
        let p = DVec3::new(rng.unit() - 0.5, 3.0, -40.0 * rng.unit());
        for (inverse, direction, want) in [
            (false, false, a.transform_point(p)),
            (true, false, a.inverse_transform_point(p)),
            (false, true, a.transform_direction(p)),
            (true, true, a.rotation().inverse().rotate(p)),
        ] {
            let s = w::rigid_apply(
                atx, aty, atz, aqx, aqy, aqz, aqw, p.x, p.y, p.z, inverse, direction,
            );
            assert_eq!(s, 0);
            assert_eq!(out::<3>(), want.to_array());
        }
        assert_eq!(w::rigid_pow(atx, aty, atz, aqx, aqy, aqz, aqw, 0.3), 0);
        assert_eq!(out_transform(), a.powf(0.3).unwrap());
        for (kind, want) in [(0, a.sclerp(b, 0.3)), (1, a.interpolate_decoupled(b, 0.3))] {
            let s = w::rigid_interpolate(
                kind, atx, aty, atz, aqx, aqy, aqz, aqw, btx, bty, btz, bqx, bqy, bqz, bqw, 0.3,
            );
            assert_eq!(s, 0);
            assert_eq!(out::<7>(), want.to_pose_xyzw());
        }
        let (fw, fb, tw, tb) = (code("NED"), code("FRD"), code("ENU"), code("FLU"));
        let s = w::rigid_reexpress(atx, aty, atz, aqx, aqy, aqz, aqw, fw, fb, tw, tb);
        assert_eq!(s, 0);
        let att = Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU).unwrap();
        assert_eq!(out::<7>(), a.reexpress(att).to_pose_xyzw());
        assert_eq!(
            w::rigid_approx_eq(
                atx, aty, atz, aqx, aqy, aqz, aqw, btx, bty, btz, bqx, bqy, bqz, bqw, 4.0, 1e12
            ),
            a.approx_eq(b, 4.0, 1e12)
        );
        assert_eq!(
            w::rigid_from_pose(true, atx, aty, atz, aqw, aqx, aqy, aqz),
            0
        );
        assert_eq!(out_transform(), a);
        w::set_scratch_input(&[atx, aty, atz, aqx, aqy, aqz, aqw, 1.0, 1.0, 1.0]);
        assert_eq!(w::rigid_from_gltf(), 0);
        assert_eq!(out_transform(), a);
        assert_eq!(
            w::rigid_from_components(atx, aty, atz, aqx, aqy, aqz, aqw),
            0
        );
        assert_eq!(out_transform(), a);
        // The mean of the two, weighted.
        assert!(w::write_buffer_f64(
            0,
            &[a.to_pose_xyzw(), b.to_pose_xyzw()].concat()
        ));
        assert!(w::write_buffer_f64(1, &[1.0, 3.0]));
        assert_eq!(w::rigid_mean(2, true), 0);
        assert_eq!(
            out_transform(),
            d::RigidTransform::weighted_mean(&[a, b], &[1.0, 3.0]).unwrap()
        );
    }
}

#[wasm_bindgen_test]
fn scipy_compositions_come_out_right_in_wasm() {
    let (h, rs) = rows(COMPOSE);
    let mut worst = 0.0f64;
    for r in &rs {
        let g = |p: &str| -> [f64; 7] {
            ["tx", "ty", "tz", "qx", "qy", "qz", "qw"].map(|c| num(&h, r, &format!("{p}{c}")))
        };
        let (a, b) = (g("a_"), g("b_"));
        assert_eq!(
            w::rigid_from_pose(false, a[0], a[1], a[2], a[3], a[4], a[5], a[6]),
            0
        );
        let a = out::<7>();
        assert_eq!(
            w::rigid_from_pose(false, b[0], b[1], b[2], b[3], b[4], b[5], b[6]),
            0
        );
        let b = out::<7>();
        w::rigid_mul(
            a[0], a[1], a[2], a[3], a[4], a[5], a[6], b[0], b[1], b[2], b[3], b[4], b[5], b[6],
        );
        let [tx, ty, tz, qx, qy, qz, qw] = out::<7>();
        w::rigid_as_matrix(tx, ty, tz, qx, qy, qz, qw, false);
        let m = out::<16>();
        let scale = [a, b]
            .iter()
            .map(|t| DVec3::new(t[0], t[1], t[2]).length())
            .fold(1e-300, f64::max);
        for (k, name) in [
            "m00", "m01", "m02", "m03", "m10", "m11", "m12", "m13", "m20", "m21", "m22", "m23",
        ]
        .iter()
        .enumerate()
        {
            let e = (m[k] - num(&h, r, name)).abs();
            worst = worst.max(if k % 4 == 3 { e / scale } else { e });
        }
    }
    // rot-core's f64 bound against scipy (tests/scipy_rigid.rs): 1.5e-15.
    assert!(worst <= 1.5e-15, "{worst:e}");
}

#[wasm_bindgen_test]
fn apply_transforms_is_rot_core_per_element_in_both_precisions() {
    let mut rng = Rng(29);
    let n = 37;
    let ts: Vec<d::RigidTransform> = (0..n).map(|_| rng.transform()).collect();
    let poses: Vec<f64> = ts.iter().flat_map(|t| t.to_pose_xyzw()).collect();
    let pts: Vec<f64> = (0..3 * n).map(|i| i as f64 - 50.0).collect();
    let p32: Vec<f32> = poses.iter().map(|&x| x as f32).collect();
    let v32: Vec<f32> = pts.iter().map(|&x| x as f32).collect();
    for (inverse, directions) in [(false, false), (true, false), (false, true), (true, true)] {
        assert!(w::write_buffer_f64(0, &poses) && w::write_buffer_f64(1, &pts));
        assert_eq!(
            w::apply_transforms(true, n, n, n, inverse, directions, false),
            0
        );
        let got = w::read_buffer_f64(3, 3 * n);
        assert!(w::write_buffer_f32(0, &p32) && w::write_buffer_f32(1, &v32));
        assert_eq!(
            w::apply_transforms(false, n, n, n, inverse, directions, false),
            0
        );
        let got32 = w::read_buffer_f32(3, 3 * n);
        for i in 0..n {
            let t = ts[i];
            let p = DVec3::from_slice(&pts[3 * i..]);
            let want = match (inverse, directions) {
                (false, false) => t.transform_point(p),
                (true, false) => t.inverse_transform_point(p),
                (false, true) => t.transform_direction(p),
                (true, true) => t.rotation().inverse().rotate(p),
            };
            assert_eq!(&got[3 * i..3 * i + 3], &want.to_array());
            let t32 =
                rot_core::RigidTransform::from_pose_xyzw(p32[7 * i..7 * i + 7].try_into().unwrap())
                    .unwrap();
            let q = Vec3::from_slice(&v32[3 * i..]);
            let want32 = match (inverse, directions) {
                (false, false) => t32.transform_point(q),
                (true, false) => t32.inverse_transform_point(q),
                (false, true) => t32.transform_direction(q),
                (true, true) => t32.rotation().inverse().rotate(q),
            };
            assert_eq!(&got32[3 * i..3 * i + 3], &want32.to_array());
        }
    }
}

#[wasm_bindgen_test]
fn rigid_refusals_are_statuses_with_messages_never_traps() {
    // A projective last row: kind 13 with its deviation.
    w::set_scratch_input(&[
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.25, 1.0,
    ]);
    assert_eq!(w::rigid_from_matrix(false), 1);
    assert_eq!((w::error_kind(), w::error_number(0)), (13, 0.25));
    assert!(w::error_message().contains("not homogeneous"));
    // A scale: kind 14.
    w::set_scratch_input(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 3.0, 1.0]);
    assert_eq!(w::rigid_from_gltf(), 1);
    assert_eq!((w::error_kind(), w::error_number(0)), (14, 2.0));
    w::set_scratch_input(&[0.0; 8]);
    assert_eq!(w::rigid_from_dual_quat(false), 1);
    assert!(w::error_message().contains("zero"));
    assert_eq!(
        w::rigid_from_pose(false, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        1
    );
    assert_eq!(
        w::rigid_from_components(f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0),
        1
    );
    assert_eq!(
        w::rigid_from_exp_coords(0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0),
        1
    );
    let id = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    let [tx, ty, tz, qx, qy, qz, qw] = id;
    assert_eq!(
        w::rigid_apply(tx, ty, tz, qx, qy, qz, qw, f64::NAN, 0.0, 0.0, false, false),
        1
    );
    assert_eq!(w::rigid_pow(tx, ty, tz, qx, qy, qz, qw, f64::NAN), 1);
    assert_eq!(
        w::rigid_interpolate(
            0,
            tx,
            ty,
            tz,
            qx,
            qy,
            qz,
            qw,
            tx,
            ty,
            tz,
            qx,
            qy,
            qz,
            qw,
            f64::NAN
        ),
        1
    );
    assert_eq!(
        w::rigid_interpolate(2, tx, ty, tz, qx, qy, qz, qw, tx, ty, tz, qx, qy, qz, qw, 0.5),
        1
    );
    assert_eq!(
        w::rigid_reexpress(tx, ty, tz, qx, qy, qz, qw, 216, 0, 0, 0),
        1
    );
    assert_eq!(w::rigid_mean(0, false), 1);
    assert_eq!(w::rigid_mean(usize::MAX / 7, false), 1);
    // Batch: counts that do not fit, and a bad element named.
    assert!(w::write_buffer_f64(0, &[id, id].concat()));
    assert!(w::write_buffer_f64(
        1,
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]
    ));
    assert_eq!(w::apply_transforms(true, 3, 2, 3, false, false, false), 1);
    assert!(w::error_message().contains("length"));
    let mut bad = [id, id, id].concat();
    bad[7 * 2 + 6] = 0.0;
    assert!(w::write_buffer_f64(0, &bad));
    assert_eq!(w::apply_transforms(true, 3, 3, 3, false, false, false), 1);
    assert_eq!(w::error_index(), 2.0);
    assert!(w::write_buffer_f64(0, &id));
    assert!(w::write_buffer_f64(1, &[1.0, 2.0, 3.0, 4.0, f64::NAN, 6.0]));
    assert_eq!(w::apply_transforms(true, 2, 1, 2, false, false, false), 1);
    assert_eq!(w::error_index(), 1.0);
    // Still working.
    assert!(w::write_buffer_f64(1, &[1.0, 2.0, 3.0]));
    assert_eq!(w::apply_transforms(true, 1, 1, 1, false, false, false), 0);
    assert_eq!(w::read_buffer_f64(3, 3), vec![1.0, 2.0, 3.0]);
}
