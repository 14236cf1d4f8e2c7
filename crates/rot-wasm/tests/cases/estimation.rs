//! The estimation exports (`align_vectors`, `from_gravity_and_field`, `filter_check`,
//! `filter_update`, `filter_run`) in a real wasm engine: each writes what rot-core computes, bit
//! for bit; a recording run in one call equals its samples one by one; refusals are statuses
//! with messages and write nothing.

use super::{out, Rng};
use rot_core::f64 as d;
use rot_core::glam::DVec3;
use rot_core::{Axes, FilterStep};
use rot_wasm as w;
use wasm_bindgen_test::wasm_bindgen_test;

impl Rng {
    fn vector(&mut self) -> DVec3 {
        DVec3::new(self.unit() - 0.5, self.unit() - 0.5, self.unit() - 0.5) * 4.0
    }
}

fn flat(v: &[DVec3]) -> Vec<f64> {
    v.iter().flat_map(|v| v.to_array()).collect()
}

/// The frame code of `text` (`parse_axes`).
fn code(text: &str) -> u32 {
    let c = w::parse_axes(text);
    assert!(c >= 0, "{text}");
    c as u32
}

#[wasm_bindgen_test]
fn align_vectors_export_writes_what_rot_core_computes_bit_for_bit() {
    let mut rng = Rng(41);
    for n in [1usize, 2, 3, 7, 40] {
        let b: Vec<DVec3> = (0..n).map(|_| rng.vector()).collect();
        let r = rng.rotation();
        let a: Vec<DVec3> = b.iter().map(|v| r * *v + 0.01 * rng.vector()).collect();
        let weights: Vec<f64> = (0..n).map(|_| 0.1 + rng.unit()).collect();
        assert!(w::write_buffer_f64(0, &flat(&a)) && w::write_buffer_f64(1, &flat(&b)));
        assert!(w::write_buffer_f64(2, &weights));
        for weighted in [false, true] {
            assert_eq!(w::align_vectors(n, weighted), 0, "{}", w::error_message());
            let want =
                d::Rotation::align_vectors(&a, &b, weighted.then_some(&weights[..])).unwrap();
            let got = out::<15>();
            assert_eq!(got[..4], want.rotation.to_xyzw());
            assert_eq!(got[4], want.rssd);
            match want.sensitivity {
                Some(m) => {
                    assert_eq!(got[5], 1.0);
                    assert_eq!(got[6..], m.transpose().to_cols_array());
                }
                None => assert_eq!(got[5], 0.0),
            }
        }
    }
    // An infinite weight: the primary pair exactly, no sensitivity.
    let (a, b) = ([DVec3::Z, DVec3::X], [DVec3::Y, DVec3::new(0.2, 0.0, 1.0)]);
    assert!(w::write_buffer_f64(0, &flat(&a)) && w::write_buffer_f64(1, &flat(&b)));
    assert!(w::write_buffer_f64(2, &[f64::INFINITY, 1.0]));
    assert_eq!(w::align_vectors(2, true), 0);
    let want = d::Rotation::align_vectors(&a, &b, Some(&[f64::INFINITY, 1.0])).unwrap();
    assert_eq!(out::<4>(), want.rotation.to_xyzw());
    assert_eq!(out::<6>()[5], 0.0);
}

#[wasm_bindgen_test]
fn gravity_and_field_export_matches_rot_core_in_any_world_axes() {
    let mut rng = Rng(43);
    for name in ["NED", "ENU", "NWU", "FLU"] {
        let axes: Axes = name.parse().unwrap();
        for _ in 0..20 {
            let (acc, mag) = (rng.vector(), rng.vector());
            let dec = rng.unit() - 0.5;
            let want = d::Rotation::from_gravity_and_field(acc, mag, axes, dec);
            let status = w::from_gravity_and_field(
                acc.x,
                acc.y,
                acc.z,
                mag.x,
                mag.y,
                mag.z,
                code(name),
                dec,
                false,
            );
            match want {
                Ok(r) => {
                    assert_eq!(status, 0);
                    assert_eq!(out::<4>(), r.to_xyzw());
                }
                Err(_) => assert_eq!(status, 1),
            }
            // Degrees are converted with rot-core's `to_radians`.
            let deg = dec.to_degrees();
            let s = w::from_gravity_and_field(
                acc.x,
                acc.y,
                acc.z,
                mag.x,
                mag.y,
                mag.z,
                code(name),
                deg,
                true,
            );
            if let Ok(r) = d::Rotation::from_gravity_and_field(acc, mag, axes, deg.to_radians()) {
                assert_eq!(s, 0);
                assert_eq!(out::<4>(), r.to_xyzw());
            }
        }
    }
}

/// A recording of `n` samples: gyroscope, accelerometer, magnetometer.
fn recording(rng: &mut Rng, n: usize) -> [Vec<DVec3>; 3] {
    let gyr = (0..n).map(|_| 0.5 * rng.vector()).collect();
    let acc = (0..n)
        .map(|_| DVec3::new(0.0, 0.0, 9.8) + 0.2 * rng.vector())
        .collect();
    let mag = (0..n)
        .map(|_| DVec3::new(20.0, 0.0, -40.0) + rng.vector())
        .collect();
    [gyr, acc, mag]
}

/// Writes a filter state (attitude, bias) and one sample to the scratch input.
fn put_sample(q: d::Rotation, bias: DVec3, g: DVec3, a: DVec3, m: DVec3) {
    let mut v = q.to_xyzw().to_vec();
    for x in [bias, g, a, m] {
        v.extend(x.to_array());
    }
    w::set_scratch_input(&v);
}

#[wasm_bindgen_test]
fn filter_exports_match_rot_core_and_run_equals_update() {
    let mut rng = Rng(47);
    let n = 300;
    let [gyr, acc, mag] = recording(&mut rng, n);
    let q0 = rng.rotation();
    let b0 = DVec3::new(0.01, -0.02, 0.005);
    for (step_code, step) in [(0, FilterStep::FirstOrder), (1, FilterStep::Exact)] {
        for marg in [false, true] {
            // Madgwick, sample by sample through the export and through rot-core.
            let mut f = d::Madgwick::new(0.08)
                .unwrap()
                .with_attitude(q0)
                .with_step(step);
            let mut h = d::Mahony::new(0.9, 0.25)
                .unwrap()
                .with_attitude(q0)
                .with_bias(b0)
                .with_step(step);
            let (mut qf, mut qh, mut bh) = (q0, q0, b0);
            let mut by_update = [Vec::new(), Vec::new()];
            for k in 0..n {
                let (g, a, m) = (gyr[k], acc[k], mag[k]);
                put_sample(qf, DVec3::ZERO, g, a, m);
                assert_eq!(w::filter_update(0, 0.08, 0.0, step_code, marg, 0.01), 0);
                let want = if marg {
                    f.update_marg(g, a, m, 0.01)
                } else {
                    f.update(g, a, 0.01)
                }
                .unwrap();
                let got = out::<7>();
                assert_eq!(got[..4], want.to_xyzw());
                assert_eq!(got[4..], [0.0; 3]);
                qf = want;
                by_update[0].extend(want.to_xyzw());
                put_sample(qh, bh, g, a, m);
                assert_eq!(w::filter_update(1, 0.9, 0.25, step_code, marg, 0.01), 0);
                let want = if marg {
                    h.update_marg(g, a, m, 0.01)
                } else {
                    h.update(g, a, 0.01)
                }
                .unwrap();
                let got = out::<7>();
                assert_eq!(got[..4], want.to_xyzw());
                assert_eq!(got[4..], h.bias().to_array());
                (qh, bh) = (want, h.bias());
                by_update[1].extend(want.to_xyzw());
            }
            // The whole recording in one call: the same numbers, and the final state.
            assert!(w::write_buffer_f64(0, &flat(&gyr)) && w::write_buffer_f64(1, &flat(&acc)));
            assert!(w::write_buffer_f64(2, &flat(&mag)));
            for (kind, g1, g2, bias) in [(0, 0.08, 0.0, DVec3::ZERO), (1, 0.9, 0.25, b0)] {
                put_sample(q0, bias, DVec3::ZERO, DVec3::ZERO, DVec3::ZERO);
                assert_eq!(w::filter_run(kind, g1, g2, step_code, n, marg, 0.01), 0);
                assert_eq!(
                    w::read_buffer_f64(3, 4 * n),
                    by_update[kind as usize],
                    "kind {kind}, marg {marg}"
                );
                let last = out::<7>();
                assert_eq!(last[..4], by_update[kind as usize][4 * n - 4..]);
                if kind == 1 {
                    assert_eq!(last[4..], bh.to_array());
                }
            }
        }
    }
}

#[wasm_bindgen_test]
fn estimation_refusals_are_statuses_that_write_nothing() {
    // Gains: negative (out of range, 9), non-finite (1 or 9), unknown kind and step (9).
    assert_eq!(w::filter_check(0, 0.1, 0.0, 0), 0);
    assert_eq!(w::filter_check(1, 1.0, 0.3, 1), 0);
    assert_eq!(w::filter_check(0, -0.1, 0.0, 0), 1);
    assert_eq!(w::error_kind(), 9);
    assert_eq!(w::filter_check(1, 1.0, f64::NAN, 0), 1);
    assert_ne!(w::error_kind(), 0);
    assert_eq!(w::filter_check(2, 1.0, 0.3, 0), 1);
    assert_eq!(w::error_kind(), 9);
    assert_eq!(w::filter_check(0, 0.1, 0.0, 2), 1);
    assert_eq!(w::error_kind(), 9);
    // A non-finite sample or dt: refused, the scratch output untouched.
    w::set_scratch_input(&[0.0; 16]);
    let before = out::<7>();
    let q = d::Rotation::IDENTITY;
    put_sample(
        q,
        DVec3::ZERO,
        DVec3::new(f64::NAN, 0.0, 0.0),
        DVec3::Z,
        DVec3::X,
    );
    assert_eq!(w::filter_update(0, 0.1, 0.0, 0, true, 0.01), 1);
    assert_eq!(w::error_kind(), 1);
    put_sample(q, DVec3::ZERO, DVec3::X, DVec3::Z, DVec3::X);
    assert_eq!(w::filter_update(1, 1.0, 0.3, 0, false, 0.0), 1);
    assert_eq!(w::error_kind(), 9);
    assert_eq!(out::<7>(), before);
    // A recording with one bad sample: slot 3 and the scratch output untouched.
    let n = 50;
    let mut rng = Rng(53);
    let [gyr, acc, mag] = recording(&mut rng, n);
    let mut g = flat(&gyr);
    g[77] = f64::INFINITY;
    assert!(w::write_buffer_f64(0, &g) && w::write_buffer_f64(1, &flat(&acc)));
    assert!(w::write_buffer_f64(2, &flat(&mag)) && w::write_buffer_f64(3, &[7.0; 200]));
    put_sample(q, DVec3::ZERO, DVec3::ZERO, DVec3::ZERO, DVec3::ZERO);
    assert_eq!(w::filter_run(1, 1.0, 0.3, 0, n, true, 0.01), 1);
    assert_eq!(w::error_kind(), 1);
    assert_eq!(w::read_buffer_f64(3, 200), vec![7.0; 200]);
    assert_eq!(out::<7>(), before);
    // Lengths beyond the buffers: a length mismatch (8).
    assert_eq!(w::filter_run(0, 0.1, 0.0, 0, 1 << 20, false, 0.01), 1);
    assert_eq!(w::error_kind(), 8);
    assert_eq!(w::align_vectors(1 << 20, false), 1);
    assert_eq!(w::error_kind(), 8);
    // Alignment and TRIAD: zero and non-finite input.
    assert!(w::write_buffer_f64(0, &[0.0; 6]) && w::write_buffer_f64(1, &[1.0; 6]));
    assert_eq!(w::align_vectors(2, false), 1);
    assert_ne!(w::error_kind(), 0);
    let ned = code("NED");
    assert_eq!(
        w::from_gravity_and_field(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, ned, 0.0, false),
        1
    );
    assert_eq!(
        w::from_gravity_and_field(0.0, 0.0, -1.0, 0.0, 0.0, 2.0, ned, 0.0, false),
        1
    );
    assert_eq!(
        w::from_gravity_and_field(0.0, 0.0, -1.0, 1.0, 0.0, 0.0, 999, 0.0, false),
        1
    );
    assert_eq!(w::error_kind(), 9);
    // The module still works.
    assert_eq!(
        w::from_gravity_and_field(0.0, 0.0, -1.0, 1.0, 0.0, 0.5, ned, 0.0, false),
        0
    );
    let r = d::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(out::<4>()));
    assert!(r.angle_to(d::Rotation::IDENTITY) < 1e-15);
}
