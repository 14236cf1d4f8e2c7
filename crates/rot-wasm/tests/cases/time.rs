//! The exports over time (`angular_velocity`, `integrate`, `derivative`, the gyro integrators,
//! Euler unwrapping, `RawRotationSpline`, `sample_gltf`) in a real wasm engine: each writes what
//! rot-core computes, bit for bit, in both precisions; scipy's C2 spline comes out right; and
//! refusals are statuses with messages (kinds 15 and 16 among them), never traps.

use super::{num, out, out_rot, rows, Rng};
use rot_core::f64 as d;
use rot_core::glam::{DQuat, DVec3, Vec3};
use rot_core::{Convention, DeltaAngleMethod, RateFrame, RateMethod};
use rot_wasm as w;
use wasm_bindgen_test::wasm_bindgen_test;

const KEYS: &str = include_str!("../../../rot-core/tests/reference/spline_keys.csv");
const EVAL: &str = include_str!("../../../rot-core/tests/reference/spline_eval.csv");

fn q(r: d::Rotation) -> [f64; 4] {
    r.to_xyzw()
}

#[wasm_bindgen_test]
fn time_exports_write_what_rot_core_computes_bit_for_bit() {
    let mut rng = Rng(31);
    for _ in 0..100 {
        let (a, b) = (rng.rotation(), rng.rotation());
        let v = DVec3::new(rng.unit() - 0.5, rng.unit() - 0.5, rng.unit() - 0.5);
        let dt = 0.01 + rng.unit();
        let [ax, ay, az, aw] = q(a);
        let [bx, by, bz, bw] = q(b);
        for (world, frame) in [(false, RateFrame::Body), (true, RateFrame::World)] {
            assert_eq!(
                w::angular_velocity(ax, ay, az, aw, bx, by, bz, bw, dt, world),
                0
            );
            let want = d::Rotation::angular_velocity(a, b, dt, frame).unwrap();
            assert_eq!(out::<3>(), want.to_array());
            assert_eq!(w::integrate(ax, ay, az, aw, v.x, v.y, v.z, dt, world), 0);
            assert_eq!(q(out_rot()), q(a.integrate(v, dt, frame).unwrap()));
            assert_eq!(w::derivative(ax, ay, az, aw, v.x, v.y, v.z, world), 0);
            let qdot = a.derivative(v, frame);
            assert_eq!(out::<4>(), qdot.to_array());
            let [dx, dy, dz, dw] = qdot.to_array();
            assert_eq!(
                w::angular_velocity_from_derivative(ax, ay, az, aw, dx, dy, dz, dw, world),
                0
            );
            assert_eq!(
                out::<3>(),
                a.angular_velocity_from_derivative(qdot, frame).to_array()
            );
        }
    }
}

#[wasm_bindgen_test]
fn gyro_and_unwrap_exports_match_rot_core_in_both_precisions() {
    let mut rng = Rng(37);
    let n = 300;
    let rates: Vec<f64> = (0..3 * n).map(|_| 4.0 * rng.unit() - 2.0).collect();
    let times: Vec<f64> = (0..n)
        .map(|k| k as f64 * 0.01 + 0.003 * rng.unit())
        .collect();
    let a = rng.rotation();
    let [x, y, z, wq] = q(a);
    let v64: Vec<DVec3> = rates
        .chunks(3)
        .map(|c| DVec3::new(c[0], c[1], c[2]))
        .collect();
    let v32: Vec<Vec3> = v64.iter().map(|v| v.as_vec3()).collect();
    let a32 = rot_core::Rotation::from_xyzw(x as f32, y as f32, z as f32, wq as f32).unwrap();
    let r32: Vec<f32> = rates.iter().map(|&r| r as f32).collect();
    let t32: Vec<f32> = times.iter().map(|&t| t as f32).collect();
    for (code, method) in [(0, RateMethod::ZeroOrderHold), (1, RateMethod::SecondOrder)] {
        // f64, fixed period and times
        assert!(w::write_buffer_f64(0, &rates) && w::write_buffer_f64(1, &times));
        let mut want = vec![d::Rotation::IDENTITY; n];
        assert_eq!(w::integrate_rates_f64(n, x, y, z, wq, code, false, 0.01), 0);
        d::integrate_rates(a, &v64, d::Sampling::Period(0.01), method, &mut want).unwrap();
        let flat: Vec<f64> = want.iter().flat_map(|r| r.to_xyzw()).collect();
        assert_eq!(w::read_buffer_f64(3, 4 * n), flat);
        assert_eq!(w::integrate_rates_f64(n, x, y, z, wq, code, true, 0.0), 0);
        d::integrate_rates(a, &v64, d::Sampling::Times(&times), method, &mut want).unwrap();
        let flat: Vec<f64> = want.iter().flat_map(|r| r.to_xyzw()).collect();
        assert_eq!(w::read_buffer_f64(3, 4 * n), flat);
        // f32
        assert!(w::write_buffer_f32(0, &r32) && w::write_buffer_f32(1, &t32));
        let mut want = vec![rot_core::Rotation::IDENTITY; n];
        assert_eq!(w::integrate_rates_f32(n, x, y, z, wq, code, true, 0.0), 0);
        rot_core::integrate_rates(
            a32,
            &v32,
            rot_core::Sampling::Times(&t32),
            method,
            &mut want,
        )
        .unwrap();
        let flat: Vec<f32> = want.iter().flat_map(|r| r.to_xyzw()).collect();
        assert_eq!(w::read_buffer_f32(3, 4 * n), flat);
    }
    for (code, method) in [
        (0, DeltaAngleMethod::Uncorrected),
        (1, DeltaAngleMethod::Coning),
    ] {
        let deltas: Vec<f64> = rates.iter().map(|r| r * 0.01).collect();
        let d64: Vec<DVec3> = deltas
            .chunks(3)
            .map(|c| DVec3::new(c[0], c[1], c[2]))
            .collect();
        assert!(w::write_buffer_f64(0, &deltas));
        assert_eq!(w::integrate_deltas_f64(n, x, y, z, wq, code), 0);
        let mut want = vec![d::Rotation::IDENTITY; n];
        d::integrate_delta_angles(a, &d64, method, &mut want).unwrap();
        let flat: Vec<f64> = want.iter().flat_map(|r| r.to_xyzw()).collect();
        assert_eq!(w::read_buffer_f64(3, 4 * n), flat);
    }
    // Euler series: a yaw sweep through ±π, canonical angles in, unwrapped out.
    let conv = Convention::ALL
        .iter()
        .position(|c| *c == Convention::YAW_PITCH_ROLL)
        .unwrap();
    let c = Convention::YAW_PITCH_ROLL;
    let mut angles: Vec<[f64; 3]> = (0..n)
        .map(|k| {
            let r = d::Rotation::from_euler(c, [0.05 * k as f64, 0.3, -0.2]).unwrap();
            r.to_euler(c).angles
        })
        .collect();
    let flat: Vec<f64> = angles.iter().flatten().copied().collect();
    assert!(w::write_buffer_f64(0, &flat));
    assert_eq!(w::unwrap_euler_f64(n, conv as u32, false, false), 0);
    d::unwrap_euler(c, &mut angles).unwrap();
    let want: Vec<f64> = angles.iter().flatten().copied().collect();
    assert_eq!(w::read_buffer_f64(3, 3 * n), want);
    assert!(want[3 * (n - 1)] > 14.0, "yaw continues past π");
    // Back with wrap.
    assert!(w::write_buffer_f64(0, &want));
    assert_eq!(w::unwrap_euler_f64(n, conv as u32, false, true), 0);
    let back = w::read_buffer_f64(3, 3 * n);
    for (b, f) in back.iter().zip(&flat) {
        assert!((b - f).abs() < 1e-12, "{b} vs {f}");
    }
}

#[wasm_bindgen_test]
fn rotation_spline_matches_converged_scipy_in_wasm() {
    let (kh, krows) = rows(KEYS);
    let (eh, erows) = rows(EVAL);
    let mut worst = 0.0f64;
    for case in ["0", "1", "2", "3"] {
        let keys: Vec<_> = krows.iter().filter(|r| r[0] == case).collect();
        let times: Vec<f64> = keys.iter().map(|r| num(&kh, r, "t")).collect();
        let quats: Vec<f64> = keys
            .iter()
            .flat_map(|r| ["x", "y", "z", "w"].map(|c| num(&kh, r, c)))
            .collect();
        assert!(w::write_buffer_f64(0, &times) && w::write_buffer_f64(1, &quats));
        let s = w::RawRotationSpline::create(times.len(), false).expect("spline");
        assert_eq!(s.len(), times.len());
        let key_rot: Vec<d::Rotation> = quats
            .chunks(4)
            .map(|c| d::Rotation::from_quat_unchecked(DQuat::from_slice(c)))
            .collect();
        let own = d::OwnedRotationSpline::new(&times, &key_rot).unwrap();
        for r in erows.iter().filter(|r| r[0] == case) {
            let t = num(&eh, r, "t");
            assert_eq!(s.state(t), 0);
            let st = own.state(t);
            let got = out::<10>();
            assert_eq!(got[..4], st.rotation.to_xyzw());
            assert_eq!(got[4..7], st.rate.to_array());
            assert_eq!(got[7..], st.acceleration.to_array());
            if t >= times[0] && t <= times[times.len() - 1] {
                let want = d::Rotation::from_xyzw(
                    num(&eh, r, "x"),
                    num(&eh, r, "y"),
                    num(&eh, r, "z"),
                    num(&eh, r, "w"),
                )
                .unwrap();
                worst = worst.max(st.rotation.angle_to(want));
            }
        }
        // Batch sampling agrees with the per-time state.
        let ts = [
            times[0],
            0.5 * (times[0] + times[1]),
            times[times.len() - 1],
        ];
        assert!(w::write_buffer_f64(0, &ts));
        assert_eq!(s.sample(3, 1), 0);
        let rates: Vec<f64> = ts
            .iter()
            .flat_map(|&t| own.angular_rate(t).to_array())
            .collect();
        assert_eq!(w::read_buffer_f64(3, 9), rates);
    }
    assert!(worst <= 1e-12, "{worst}");
}

#[wasm_bindgen_test]
fn gltf_sampler_export_matches_rot_core() {
    let times = [0.0f32, 1.0, 3.0];
    let values = [
        0.0f32, 0.0, 0.0, 1.0, 0.0, 0.6, 0.0, 0.8, 0.6, 0.0, 0.0, 0.8,
    ];
    let ts = [-1.0f32, 0.25, 1.0, 2.0, 5.0];
    for (code, mode) in [
        (0, rot_core::GltfInterpolation::Step),
        (1, rot_core::GltfInterpolation::Linear),
    ] {
        assert!(w::write_buffer_f32(0, &times) && w::write_buffer_f32(1, &values));
        assert!(w::write_buffer_f32(2, &ts));
        assert_eq!(w::sample_gltf(code, 3, 0, 12, 5), 0);
        let s =
            rot_core::GltfSampler::new(mode, &times, rot_core::GltfOutput::Float(&values)).unwrap();
        let want: Vec<f32> = ts
            .iter()
            .flat_map(|&t| s.sample(t).unwrap().to_xyzw())
            .collect();
        assert_eq!(w::read_buffer_f32(3, 20), want);
    }
}

#[wasm_bindgen_test]
fn time_refusals_are_statuses_with_messages() {
    let i = [0.0, 0.0, 0.0, 1.0];
    // dt = 0: out of range (9).
    assert_eq!(
        w::angular_velocity(i[0], i[1], i[2], i[3], i[0], i[1], i[2], i[3], 0.0, false),
        1
    );
    assert_eq!(w::error_kind(), 9);
    assert_eq!(
        w::integrate(0.0, 0.0, 0.0, 1.0, f64::NAN, 0.0, 0.0, 0.1, true),
        1
    );
    assert_eq!(w::error_kind(), 1);
    // Too few keys, times not increasing: out of range; unconverged would be kind 16.
    assert!(w::write_buffer_f64(0, &[0.0, 0.0]) && w::write_buffer_f64(1, &[i, i].concat()));
    assert!(w::RawRotationSpline::create(2, false).is_none());
    assert_eq!(w::error_kind(), 9);
    assert!(w::RawRotationSpline::create(1_000_000, false).is_none());
    assert_eq!(w::error_kind(), 8);
    // Integrators: lengths beyond the buffers, unknown methods, non-finite samples.
    assert_eq!(
        w::integrate_rates_f32(1 << 30, 0.0, 0.0, 0.0, 1.0, 0, false, 0.01),
        1
    );
    assert_eq!(w::error_kind(), 8);
    assert_eq!(w::integrate_deltas_f64(0, 0.0, 0.0, 0.0, 1.0, 7), 1);
    assert_eq!(w::error_kind(), 9);
    assert!(w::write_buffer_f64(0, &[0.0, f64::INFINITY, 0.0]));
    assert_eq!(w::integrate_deltas_f64(1, 0.0, 0.0, 0.0, 1.0, 1), 1);
    assert_eq!(w::error_kind(), 1);
    assert_eq!(w::unwrap_euler_f64(1, 99, false, false), 1);
    assert_eq!(w::error_kind(), 9);
    // glTF: zero key (2), bad mode (9), integer buffer kinds.
    assert!(w::write_buffer_f32(0, &[0.0, 1.0]) && w::write_buffer_f32(1, &[0.0; 8]));
    assert!(w::write_buffer_f32(2, &[0.5]));
    assert_eq!(w::sample_gltf(1, 2, 0, 8, 1), 1);
    assert_eq!(w::error_kind(), 2);
    assert_eq!(w::sample_gltf(5, 2, 0, 8, 1), 1);
    assert_eq!(w::error_kind(), 9);
    assert_eq!(w::gltf_ints(3, 8), 0);
    assert_ne!(w::gltf_ints(2, 8), 0);
    // The module still works.
    assert_eq!(
        w::integrate(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.5, false),
        0
    );
    assert_eq!(
        q(out_rot()),
        q(d::Rotation::IDENTITY
            .integrate(DVec3::Z, 0.5, RateFrame::Body)
            .unwrap())
    );
}
