//! The wasm-bindgen tests of rot-wasm's exports, run in a real wasm engine twice: under Node
//! (`tests/node.rs`) and in headless Chromium (`tests/browser.rs`), with `+simd128` as the
//! package is built (`bash scripts/wasm.sh test`).
//!
//! They check the calling convention the JS layer relies on: every export writes exactly what
//! rot-core computes (bit for bit), the batch kernels of both precisions agree with rot-core's
//! per-element API, scipy's reference vectors come out right in wasm, and every refusal is a
//! status with a message, never a trap, after which the module keeps working.

use rot_core::f64 as d;
use rot_core::glam::{DQuat, Quat, Vec3};
use rot_core::Convention;
use rot_wasm as w;
use wasm_bindgen_test::wasm_bindgen_test;

mod estimation;
mod rigid;
mod time;

const EULER_FROM: &str = include_str!("../../../rot-core/tests/reference/euler_from.csv");
const QUATERNIONS: &str = include_str!("../../../rot-core/tests/reference/quaternions.csv");

/// splitmix64, so every sweep is reproducible.
struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn rotation(&mut self) -> d::Rotation {
        assert_eq!(w::random(self.unit(), self.unit(), self.unit()), 0);
        out_rot()
    }
}

fn out<const N: usize>() -> [f64; N] {
    let s = w::scratch();
    core::array::from_fn(|i| s[i])
}

fn out_rot() -> d::Rotation {
    let [x, y, z, w] = out::<4>();
    d::Rotation::from_quat_unchecked(DQuat::from_xyzw(x, y, z, w))
}

fn conv(text: &str) -> u32 {
    let i = w::parse_convention(text);
    assert!(i >= 0, "{text}: {}", w::error_message());
    i as u32
}

/// CSV rows as (header → field) lookups.
fn rows(text: &'static str) -> (Vec<&'static str>, Vec<Vec<&'static str>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap_or_default().split(',').collect();
    let rows = lines
        .filter(|l| !l.is_empty())
        .map(|l| l.split(',').collect())
        .collect();
    (header, rows)
}

fn field<'a>(header: &[&str], row: &[&'a str], name: &str) -> &'a str {
    row[header.iter().position(|h| *h == name).expect(name)]
}

fn num(header: &[&str], row: &[&str], name: &str) -> f64 {
    field(header, row, name).parse().expect(name)
}

#[wasm_bindgen_test]
fn module_is_built_with_simd128() {
    assert!(
        w::simd128(),
        "build with CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS='-C target-feature=+simd128' (scripts/wasm.sh does)"
    );
}

#[wasm_bindgen_test]
fn scratch_layout_is_output_then_input() {
    assert_eq!(w::scratch_in_ptr() - w::scratch_ptr(), 8 * w::SCRATCH_OUT);
}

#[wasm_bindgen_test]
fn object_exports_write_what_rot_core_computes_bit_for_bit() {
    let mut rng = Rng(7);
    for _ in 0..200 {
        let a = rng.rotation();
        let b = rng.rotation();
        let [ax, ay, az, aw] = a.to_xyzw();
        let [bx, by, bz, bw] = b.to_xyzw();
        w::mul(ax, ay, az, aw, bx, by, bz, bw);
        assert_eq!(out::<4>(), (a * b).to_xyzw());
        w::inverse(ax, ay, az, aw);
        assert_eq!(out::<4>(), a.inverse().to_xyzw());
        w::as_matrix(ax, ay, az, aw, false);
        assert_eq!(out::<9>(), a.to_matrix().transpose().to_cols_array());
        w::as_matrix(ax, ay, az, aw, true);
        assert_eq!(out::<9>(), a.to_matrix().to_cols_array());
        w::as_matrix4(ax, ay, az, aw);
        assert_eq!(out::<16>(), a.to_mat4().to_cols_array());
        w::as_rotvec(ax, ay, az, aw, false);
        assert_eq!(out::<3>(), a.to_rotvec().to_array());
        assert_eq!(w::interpolate(0, ax, ay, az, aw, bx, by, bz, bw, 0.3), 0);
        assert_eq!(out::<4>(), a.slerp(b, 0.3).to_xyzw());
        assert_eq!(w::interpolate(1, ax, ay, az, aw, bx, by, bz, bw, 0.3), 0);
        assert_eq!(out::<4>(), a.nlerp(b, 0.3).to_xyzw());
        assert_eq!(w::interpolate(2, ax, ay, az, aw, bx, by, bz, bw, 0.1), 0);
        assert_eq!(out::<4>(), a.rotate_towards(b, 0.1).to_xyzw());
        assert_eq!(w::magnitude(ax, ay, az, aw), a.angle());
        assert_eq!(w::angle_to(ax, ay, az, aw, bx, by, bz, bw), a.angle_to(b));
        for text in ["ZYX", "zxz", "XYZ", "yxy"] {
            let c: Convention = text.parse().unwrap();
            assert_eq!(w::as_euler(ax, ay, az, aw, conv(text), false), 0);
            let e = a.to_euler(c);
            assert_eq!(out::<4>(), [e.angles[0], e.angles[1], e.angles[2], 0.0]);
            assert_eq!(w::from_euler(conv(text), 0.1, 0.2, 0.3, false), 0);
            assert_eq!(
                out_rot(),
                d::Rotation::from_euler(c, [0.1, 0.2, 0.3]).unwrap()
            );
        }
        w::set_scratch_input(&a.to_matrix().transpose().to_cols_array());
        assert_eq!(w::from_matrix(false, false, None), 0);
        assert_eq!(out_rot(), d::Rotation::from_matrix(a.to_matrix()).unwrap());
    }
}

#[wasm_bindgen_test]
fn gimbal_lock_flag_is_the_fourth_number() {
    assert_eq!(
        w::from_euler(conv("ZYX"), 0.5, core::f64::consts::FRAC_PI_2, 0.25, false),
        0
    );
    let [x, y, z, q] = out::<4>();
    assert_eq!(w::as_euler(x, y, z, q, conv("ZYX"), false), 0);
    let [a, _, c, lock] = out::<4>();
    assert_eq!((c, lock), (0.0, 1.0));
    assert!((a - 0.25).abs() < 1e-15);
}

/// scipy's `from_euler` vectors (all 24 conventions, at and near gimbal lock, degrees) through
/// the f64 object export and both batch precisions, in the wasm engine.
#[wasm_bindgen_test]
fn scipy_euler_vectors_come_out_right_in_wasm() {
    let (h, rows) = rows(EULER_FROM);
    let mut worst64: f64 = 0.0;
    let mut worst_b64: f64 = 0.0;
    let mut worst32: f64 = 0.0;
    for r in &rows {
        let c = conv(field(&h, r, "conv"));
        let deg = field(&h, r, "unit") == "deg";
        let [a, b, cc] = ["a", "b", "c"].map(|n| num(&h, r, n));
        let expect = d::Rotation::from_xyzw(
            num(&h, r, "x"),
            num(&h, r, "y"),
            num(&h, r, "z"),
            num(&h, r, "w"),
        )
        .unwrap();
        assert_eq!(w::from_euler(c, a, b, cc, deg), 0);
        worst64 = worst64.max(out_rot().angle_to(expect));
        // The batch path, f64 and (for rows exact in f32) f32.
        assert!(w::write_buffer_f64(0, &[a, b, cc]));
        assert_eq!(w::quats_from_euler(true, 1, c, deg, false), 0);
        let q = w::read_buffer_f64(3, 4);
        let got = d::Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap();
        worst_b64 = worst_b64.max(got.angle_to(expect));
        if field(&h, r, "f32") == "1" {
            assert!(w::write_buffer_f32(0, &[a as f32, b as f32, cc as f32]));
            assert_eq!(w::quats_from_euler(false, 1, c, deg, false), 0);
            let q = w::read_buffer_f32(3, 4);
            let got =
                d::Rotation::from_xyzw(q[0].into(), q[1].into(), q[2].into(), q[3].into()).unwrap();
            worst32 = worst32.max(got.angle_to(expect));
        }
    }
    wasm_bindgen_test::console_log!(
        "scipy from_euler in wasm ({} rows): worst f64 object {worst64:e}, f64 batch {worst_b64:e}, f32 batch {worst32:e} rad",
        rows.len()
    );
    // Measured here: object 4.7e-16 (as rot-core natively), f64 batch (SIMD lanes) 6.4e-16,
    // f32 batch 2.2e-7.
    assert!(worst64 <= 6e-16, "f64 {worst64:e}");
    assert!(worst_b64 <= 7e-16, "f64 batch {worst_b64:e}");
    assert!(worst32 <= 2.5e-7, "f32 {worst32:e}");
}

/// scipy's `from_quat` / `as_matrix` / `as_rotvec` vectors through the exports.
#[wasm_bindgen_test]
fn scipy_quaternion_vectors_come_out_right_in_wasm() {
    let (h, rows) = rows(QUATERNIONS);
    let mut worst: f64 = 0.0;
    for r in &rows {
        let [x, y, z, q] = ["in_x", "in_y", "in_z", "in_w"].map(|n| num(&h, r, n));
        assert_eq!(w::from_quat(x, y, z, q), 0);
        let [x, y, z, q] = out::<4>();
        let expect = ["x", "y", "z", "w"].map(|n| num(&h, r, n));
        for (g, e) in [x, y, z, q].iter().zip(expect) {
            worst = worst.max((g - e).abs());
        }
        w::as_matrix(x, y, z, q, false);
        let m = out::<9>();
        for (i, name) in [
            "m00", "m01", "m02", "m10", "m11", "m12", "m20", "m21", "m22",
        ]
        .iter()
        .enumerate()
        {
            worst = worst.max((m[i] - num(&h, r, name)).abs());
        }
    }
    wasm_bindgen_test::console_log!(
        "scipy from_quat/as_matrix in wasm: worst component {worst:e} ({} rows)",
        rows.len()
    );
    // Measured here: 4.4e-16 (2 ulp of 1).
    assert!(worst <= 5e-16, "{worst:e}");
}

/// The angle between the rotations of two quaternions given as numbers (any precision).
fn qangle<R: Copy + Into<f64>>(a: &[R], b: &[R]) -> f64 {
    let r = |q: &[R]| {
        d::Rotation::from_xyzw(q[0].into(), q[1].into(), q[2].into(), q[3].into()).unwrap()
    };
    r(a).angle_to(r(b))
}

/// The largest absolute difference of two lists of numbers.
fn maxdiff<R: Copy + Into<f64>>(a: &[R], b: &[R]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| ((*x).into() - (*y).into()).abs())
        .fold(0.0, f64::max)
}

/// Every batch export, both precisions: bit for bit what rot-core's batch API gives for the
/// same (normalised) input, and within the batch kernels' bounds of rot-core's per-element API.
#[wasm_bindgen_test]
fn batch_exports_are_rot_core_batch_kernels_within_bounds_of_per_element() {
    use rot_core::batch as b32;
    use rot_core::f64::batch as b64;
    let mut rng = Rng(11);
    let n = 67; // not a multiple of any lane count
    let a: Vec<d::Rotation> = (0..n).map(|_| rng.rotation()).collect();
    let b: Vec<d::Rotation> = (0..n).map(|_| rng.rotation()).collect();
    let qa64: Vec<f64> = a.iter().flat_map(|r| r.to_xyzw()).collect();
    let qb64: Vec<f64> = b.iter().flat_map(|r| r.to_xyzw()).collect();
    // f32 inputs: rounded, then normalised in f32 (what the f32 path reads back).
    let unit32 = |q: &[f64]| -> Vec<f32> {
        q.chunks(4)
            .flat_map(|c| {
                rot_core::Rotation::from_xyzw(c[0] as f32, c[1] as f32, c[2] as f32, c[3] as f32)
                    .unwrap()
                    .to_xyzw()
            })
            .collect()
    };
    let (qa32, qb32) = (unit32(&qa64), unit32(&qb64));
    let r32 = |q: &[f32], i: usize| {
        rot_core::Rotation::from_quat(Quat::from_slice(&q[4 * i..4 * i + 4])).unwrap()
    };
    let zxz: Convention = "zxz".parse().unwrap();
    let c = conv("zxz");
    let mut worst = [0.0f64; 8];

    // products
    assert!(w::write_buffer_f64(0, &qa64) && w::write_buffer_f64(1, &qb64));
    assert_eq!(w::mul_quats(true, n, n, n, false), 0);
    let got = w::read_buffer_f64(3, 4 * n);
    let mut want = vec![0.0; 4 * n];
    b64::quat_mul(&qa64, &qb64, &mut want).unwrap();
    assert_eq!(got, want);
    for i in 0..n {
        worst[0] = worst[0].max(qangle(&got[4 * i..4 * i + 4], &(a[i] * b[i]).to_xyzw()));
    }
    assert!(w::write_buffer_f32(0, &qa32) && w::write_buffer_f32(1, &qb32));
    assert_eq!(w::mul_quats(false, n, n, n, false), 0);
    let got = w::read_buffer_f32(3, 4 * n);
    for i in 0..n {
        let p = (r32(&qa32, i) * r32(&qb32, i)).to_xyzw();
        worst[1] = worst[1].max(qangle(&got[4 * i..4 * i + 4], &p));
    }
    // one quaternion broadcasts, on either side
    assert!(w::write_buffer_f32(0, &qa32[..4]));
    assert_eq!(w::mul_quats(false, n, 1, n, false), 0);
    let got = w::read_buffer_f32(3, 4 * n);
    for i in 0..n {
        let p = (r32(&qa32, 0) * r32(&qb32, i)).to_xyzw();
        worst[1] = worst[1].max(qangle(&got[4 * i..4 * i + 4], &p));
    }
    assert!(w::write_buffer_f32(0, &qa32) && w::write_buffer_f32(1, &qb32[..4]));
    assert_eq!(w::mul_quats(false, n, n, 1, false), 0);
    let got = w::read_buffer_f32(3, 4 * n);
    for i in 0..n {
        let p = (r32(&qa32, i) * r32(&qb32, 0)).to_xyzw();
        worst[1] = worst[1].max(qangle(&got[4 * i..4 * i + 4], &p));
    }

    // quaternion → Euler, → matrices, slerp, rotate (f32)
    assert!(w::write_buffer_f32(0, &qa32) && w::write_buffer_f32(1, &qb32));
    assert_eq!(w::quats_to_euler(false, n, c, false, false), 0);
    let got = w::read_buffer_f32(3, 3 * n);
    let mut want = vec![0.0f32; 3 * n];
    b32::quat_to_euler(zxz, &qa32, &mut want).unwrap();
    assert_eq!(got, want);
    for i in 0..n {
        let e = [got[3 * i], got[3 * i + 1], got[3 * i + 2]];
        let back = rot_core::Rotation::from_euler(zxz, e).unwrap();
        worst[2] = worst[2].max(qangle(&back.to_xyzw(), &qa32[4 * i..4 * i + 4]));
    }
    assert_eq!(w::quats_to_matrices(false, n, false, false), 0);
    let got = w::read_buffer_f32(3, 9 * n);
    for i in 0..n {
        let m = r32(&qa32, i).to_matrix().transpose().to_cols_array();
        worst[3] = worst[3].max(maxdiff(&got[9 * i..9 * i + 9], &m));
    }
    assert_eq!(w::slerp_quats(false, n, n, n, 0, 0.25, false), 0);
    let got = w::read_buffer_f32(3, 4 * n);
    for i in 0..n {
        let p = r32(&qa32, i).slerp(r32(&qb32, i), 0.25).to_xyzw();
        worst[4] = worst[4].max(qangle(&got[4 * i..4 * i + 4], &p));
    }
    let v: Vec<f32> = (0..3 * n).map(|i| i as f32 / 7.0 - 5.0).collect();
    assert!(w::write_buffer_f32(1, &v));
    assert_eq!(w::rotate_vectors(false, n, n, false), 0);
    let got = w::read_buffer_f32(3, 3 * n);
    for i in 0..n {
        let x = r32(&qa32, i) * Vec3::from_slice(&v[3 * i..3 * i + 3]);
        let scale = x.length().max(1.0) as f64;
        worst[5] = worst[5].max(maxdiff(&got[3 * i..3 * i + 3], &x.to_array()) / scale);
    }
    assert_eq!(w::rotate_vectors(false, n, 1, false), 0); // one rotation for all
    let got = w::read_buffer_f32(3, 3 * n);
    for i in 0..n {
        let x = r32(&qa32, 0) * Vec3::from_slice(&v[3 * i..3 * i + 3]);
        let scale = x.length().max(1.0) as f64;
        worst[5] = worst[5].max(maxdiff(&got[3 * i..3 * i + 3], &x.to_array()) / scale);
    }

    // matrices → quaternions (f64, per element: checked), scalar first in and out
    let m: Vec<f64> = a
        .iter()
        .flat_map(|r| r.to_matrix().to_cols_array())
        .collect();
    assert!(w::write_buffer_f64(0, &m));
    assert_eq!(w::matrices_to_quats(true, n, true, true), 0);
    let got = w::read_buffer_f64(3, 4 * n);
    for i in 0..n {
        let want = d::Rotation::from_matrix(a[i].to_matrix())
            .unwrap()
            .to_wxyz();
        assert_eq!(got[4 * i..4 * i + 4], want);
    }
    // Euler → quaternion, scalar first (f64)
    let e: Vec<f64> = a.iter().flat_map(|r| r.to_euler(zxz).angles).collect();
    assert!(w::write_buffer_f64(0, &e));
    assert_eq!(w::quats_from_euler(true, n, c, false, true), 0);
    let got = w::read_buffer_f64(3, 4 * n);
    for i in 0..n {
        let g = [got[4 * i + 1], got[4 * i + 2], got[4 * i + 3], got[4 * i]];
        worst[6] = worst[6].max(qangle(&g, &a[i].to_xyzw()));
    }
    // slerp with one t per element: one pair (batch kernel) and many pairs (per element), f64
    let ts: Vec<f64> = (0..n).map(|i| i as f64 / n as f64).collect();
    assert!(
        w::write_buffer_f64(0, &qa64)
            && w::write_buffer_f64(1, &qb64)
            && w::write_buffer_f64(2, &ts)
    );
    assert_eq!(w::slerp_quats(true, n, n, n, n, 0.0, false), 0);
    let got = w::read_buffer_f64(3, 4 * n);
    for i in 0..n {
        assert_eq!(got[4 * i..4 * i + 4], a[i].slerp(b[i], ts[i]).to_xyzw());
    }
    assert!(w::write_buffer_f64(0, &qa64[..4]) && w::write_buffer_f64(1, &qb64[..4]));
    assert_eq!(w::slerp_quats(true, n, 1, 1, n, 0.0, false), 0);
    let got = w::read_buffer_f64(3, 4 * n);
    for i in 0..n {
        let p = a[0].slerp(b[0], ts[i]).to_xyzw();
        worst[7] = worst[7].max(qangle(&got[4 * i..4 * i + 4], &p));
    }
    wasm_bindgen_test::console_log!(
        "batch exports vs per-element rot-core: mul f64 {:e}, mul f32 {:e}, to_euler f32 (rebuilt) {:e}, to_matrix f32 {:e}, slerp f32 {:e}, rotate f32 (relative) {:e}, from_euler f64 {:e}, slerp many t f64 {:e}",
        worst[0], worst[1], worst[2], worst[3], worst[4], worst[5], worst[6], worst[7]
    );
    // Measured here: 4.8e-16, 2.1e-7, 2.2e-7, 0 (identical), 1e-16 (identical f32 values),
    // 2.0e-7, 5.7e-16, 7.9e-17; the f32 references are rot-core's own f32 per-element results.
    let bounds = [
        5.5e-16, 2.5e-7, 2.5e-7, 1.2e-7, 1.2e-7, 2.5e-7, 6.5e-16, 2e-16,
    ];
    for (k, (got, bound)) in worst.iter().zip(bounds).enumerate() {
        assert!(*got <= bound, "kernel {k}: {got:e} > {bound:e}");
    }
}

/// Refusals are statuses with rot-core's message, never a trap; the module keeps working.
#[wasm_bindgen_test]
fn refusals_are_statuses_with_messages_never_traps() {
    assert_eq!(w::from_quat(0.0, 0.0, 0.0, 0.0), 1);
    assert!(
        w::error_message().contains("zero"),
        "{}",
        w::error_message()
    );
    assert_eq!(w::from_quat(f64::NAN, 0.0, 0.0, 1.0), 1);
    assert!(w::error_message().contains("NaN"));
    assert_eq!(w::parse_convention("xyq"), -1);
    assert!(w::error_message().contains("Euler sequence"));
    assert_eq!(w::from_euler(24, 0.0, 0.0, 0.0, false), 1);
    assert_eq!(w::as_euler(0.0, 0.0, 0.0, 1.0, 99, false), 1);
    w::set_scratch_input(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]);
    assert_eq!(w::from_matrix(false, false, None), 1);
    assert!(w::error_message().contains("reflection"));
    w::set_scratch_input(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.1]);
    assert_eq!(w::from_matrix(false, false, None), 1);
    assert!(w::error_message().contains("not orthonormal"));
    assert_eq!(w::from_matrix(false, false, Some(f64::NAN)), 1);
    assert_eq!(w::random(2.0, 0.0, 0.0), 1);
    assert_eq!(
        w::interpolate(0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, f64::NAN),
        1
    );
    assert_eq!(
        w::interpolate(3, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.5),
        1
    );
    assert_eq!(w::buffer_f64(4, 1), 0);
    assert_eq!(w::buffer_f32(0, usize::MAX / 2), 0);
    assert!(
        w::error_message().contains("cannot allocate"),
        "{}",
        w::error_message()
    );
    // Element counts beyond the buffers: a length error, not an out-of-bounds access.
    assert!(w::write_buffer_f64(0, &[0.0, 0.0, 0.0, 1.0]));
    assert_eq!(w::quats_to_matrices(true, usize::MAX / 4, false, false), 1);
    assert!(
        w::error_message().contains("length"),
        "{}",
        w::error_message()
    );
    assert_eq!(w::mul_quats(true, 3, 2, 3, false), 1);
    // A bad element names its index.
    assert!(w::write_buffer_f64(
        0,
        &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    ));
    assert_eq!(w::quats_to_euler(true, 2, conv("ZYX"), false, false), 1);
    assert_eq!(w::error_index(), 1.0);
    assert!(w::write_buffer_f64(1, &[1.0, 2.0, f64::NAN]));
    assert_eq!(w::rotate_vectors(true, 1, 1, false), 1);
    assert_eq!(w::error_index(), 0.0);
    assert!(w::write_buffer_f64(
        0,
        &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    ));
    assert_eq!(w::slerp_quats(true, 2, 2, 2, 0, f64::INFINITY, false), 1);
    assert!(w::RawSpline::create(0).is_none());
    // Still working.
    assert_eq!(w::from_quat(0.0, 0.0, 2.0, 2.0), 0);
    let [_, _, z, q] = out::<4>();
    assert!(
        z == q && (z - core::f64::consts::FRAC_1_SQRT_2).abs() <= 1.2e-16,
        "{z} {q}"
    );
}

#[wasm_bindgen_test]
fn spline_passes_through_its_keys_and_samples_in_batch() {
    let keys = [
        d::Rotation::IDENTITY,
        d::Rotation::from_rotation_z(1.0),
        d::Rotation::from_rotation_x(1.0),
    ];
    let times = [0.0, 1.0, 3.0];
    assert!(w::write_buffer_f64(0, &times));
    assert!(w::write_buffer_f64(
        1,
        &keys.iter().flat_map(|r| r.to_xyzw()).collect::<Vec<_>>()
    ));
    let s = w::RawSpline::create(3).expect("valid spline");
    assert_eq!(s.len(), 3);
    for (t, k) in times.iter().zip(&keys) {
        assert_eq!(s.at(*t, true), 0);
        assert_eq!(out_rot(), *k);
    }
    let spline = d::Spline::new(&times, &keys).unwrap();
    let ts = [0.25, 0.5, 2.0, 9.0];
    assert!(w::write_buffer_f64(0, &ts));
    assert_eq!(s.sample(4, true), 0);
    let got = w::read_buffer_f64(3, 16);
    for (i, t) in ts.iter().enumerate() {
        assert_eq!(got[4 * i..4 * i + 4], spline.squad(*t).to_xyzw());
    }
    assert_eq!(s.at(f64::NAN, true), 1);
    // Times not increasing.
    assert!(w::write_buffer_f64(0, &[0.0, 0.0, 1.0]));
    assert!(w::RawSpline::create(3).is_none());
    assert!(w::error_message().contains("increasing"));
}

#[wasm_bindgen_test]
fn mean_of_two_is_the_midpoint() {
    let a = d::Rotation::from_rotation_z(0.1);
    let b = d::Rotation::from_rotation_z(0.3);
    assert!(w::write_buffer_f64(0, &[a.to_xyzw(), b.to_xyzw()].concat()));
    assert_eq!(w::mean(2, false), 0);
    assert!(out_rot().angle_to(d::Rotation::from_rotation_z(0.2)) < 1e-15);
    assert!(w::write_buffer_f64(1, &[1.0, -1.0]));
    assert_eq!(w::mean(2, true), 1);
}

#[wasm_bindgen_test]
fn spherical_exports_write_what_rot_core_computes_bit_for_bit() {
    use rot_core::glam::DVec3;
    use rot_core::SphericalSingularity as S;
    let mut rng = Rng(11);
    let mut points: Vec<[f64; 3]> = (0..300)
        .map(|_| [rng.unit() - 0.5, rng.unit() - 0.5, rng.unit() - 0.5].map(|x| 8.0 * x))
        .collect();
    points.extend([
        [0.0, 0.0, 0.0],
        [0.0, 0.0, 2.5],
        [0.0, 0.0, -1.0],
        [-0.0, 0.0, -0.0],
        [-1.0, -0.0, 0.0],
        [1e-310, -3e-310, 2e-310],
        [1e300, 1e300, -1e300],
    ]);
    for p in points {
        let v = DVec3::from_array(p);
        let (s, flag) = d::Spherical::from_cartesian(v).unwrap();
        let want_flag = match flag {
            S::None => 0.0,
            S::Pole => 1.0,
            S::Origin => 2.0,
        };
        assert_eq!(w::spherical_from_cartesian(p[0], p[1], p[2], false), 0);
        assert_eq!(out::<4>(), [s.r, s.theta, s.phi, want_flag], "{p:?}");
        assert_eq!(w::spherical_from_cartesian(p[0], p[1], p[2], true), 0);
        assert_eq!(
            out::<4>(),
            [s.r, s.theta.to_degrees(), s.phi.to_degrees(), want_flag]
        );
        assert_eq!(w::spherical_to_cartesian(s.r, s.theta, s.phi, false), 0);
        assert_eq!(out::<3>(), s.to_cartesian().to_array());
        let (td, pd) = (s.theta.to_degrees(), s.phi.to_degrees());
        assert_eq!(w::spherical_to_cartesian(s.r, td, pd, true), 0);
        let back = d::Spherical::new(s.r, td.to_radians(), pd.to_radians()).unwrap();
        assert_eq!(out::<3>(), back.to_cartesian().to_array());
    }
    // The flags: on the polar axis and at the origin.
    assert_eq!(w::spherical_from_cartesian(0.0, 0.0, -3.0, false), 0);
    assert_eq!(out::<4>(), [3.0, core::f64::consts::PI, 0.0, 1.0]);
    assert_eq!(w::spherical_from_cartesian(0.0, 0.0, 0.0, true), 0);
    assert_eq!(out::<4>(), [0.0, 0.0, 0.0, 2.0]);
    // Refusals are statuses with rot-core's error, and the module keeps working.
    assert_eq!(w::spherical_to_cartesian(-1.0, 0.0, 0.0, false), 1);
    assert!(w::error_message().contains("radius must be >= 0"));
    assert_eq!(w::spherical_to_cartesian(1.0, f64::NAN, 0.0, false), 1);
    assert_eq!(w::error_kind(), 1);
    assert_eq!(
        w::spherical_from_cartesian(f64::INFINITY, 0.0, 0.0, false),
        1
    );
    assert_eq!(w::error_kind(), 1);
    assert_eq!(
        w::spherical_from_cartesian(f64::MAX, f64::MAX, 0.0, false),
        1
    );
    assert_eq!(w::error_kind(), 9);
    assert_eq!(w::spherical_to_cartesian(2.0, 0.0, 0.0, false), 0);
    assert_eq!(out::<3>(), [0.0, 0.0, 2.0]);
}

#[wasm_bindgen_test]
fn frame_swing_twist_davenport_mrp_exports_write_what_rot_core_computes_bit_for_bit() {
    use rot_core::f64::DavenportAxes;
    use rot_core::glam::DVec3;
    use rot_core::{Attitude, Axes, EulerFrame};
    let code = |text: &str| {
        let c = w::parse_axes(text);
        assert!(c >= 0, "{text}: {}", w::error_message());
        c as u32
    };
    let mut rng = Rng(19);
    let axes = [
        DVec3::new(0.0, 0.0, 1.0),
        DVec3::new(0.0, 1.0, 0.0),
        DVec3::new(1.0, 0.0, 1.0),
    ];
    for _ in 0..100 {
        let a = rng.rotation();
        let [x, y, z, q] = a.to_xyzw();
        for (fw, fb, tw, tb) in [
            ("NED", "FRD", "ENU", "FLU"),
            ("ENU", "FLU", "Unity", "Unity"),
            ("glTF", "glTF", "Unreal", "Unreal"),
            ("RDF", "ESD", "RUB", "NWU"),
        ] {
            let att = Attitude::new(
                fw.parse::<Axes>().unwrap(),
                fb.parse::<Axes>().unwrap(),
                tw.parse::<Axes>().unwrap(),
                tb.parse::<Axes>().unwrap(),
            );
            let status = w::reexpress(x, y, z, q, code(fw), code(fb), code(tw), code(tb));
            match att {
                Ok(att) => {
                    assert_eq!(status, 0);
                    assert_eq!(out::<4>(), a.reexpress(att).to_xyzw());
                }
                Err(_) => assert_eq!((status, w::error_kind()), (1, 12)),
            }
        }
        let n = DVec3::new(rng.unit() - 0.5, rng.unit() - 0.5, rng.unit() - 0.5);
        for swing_first in [true, false] {
            assert_eq!(
                w::swing_twist(x, y, z, q, n.x, n.y, n.z, swing_first, false),
                0
            );
            let st = if swing_first {
                a.swing_twist(n)
            } else {
                a.twist_swing(n)
            }
            .unwrap();
            let [sx, sy, sz, sw] = st.swing.to_xyzw();
            let [tx, ty, tz, tw] = st.twist.to_xyzw();
            let flag = f64::from(u8::from(st.degenerate));
            assert_eq!(
                out::<10>(),
                [sx, sy, sz, sw, tx, ty, tz, tw, st.twist_angle, flag]
            );
        }
        for frame in [EulerFrame::Intrinsic, EulerFrame::Extrinsic] {
            let d = DavenportAxes::new(axes, frame).unwrap();
            let intrinsic = frame == EulerFrame::Intrinsic;
            let flat: Vec<f64> = axes.iter().flat_map(|v| v.to_array()).collect();
            w::set_scratch_input(&flat);
            assert_eq!(w::as_davenport(x, y, z, q, intrinsic, false), 0);
            let e = a.to_davenport(&d);
            let lock = f64::from(u8::from(e.gimbal_lock));
            assert_eq!(out::<4>(), [e.angles[0], e.angles[1], e.angles[2], lock]);
            w::set_scratch_input(&flat);
            assert_eq!(w::from_davenport(intrinsic, 0.1, -0.2, 0.3, false), 0);
            assert_eq!(
                out_rot(),
                d::Rotation::from_davenport(&d, [0.1, -0.2, 0.3]).unwrap()
            );
        }
        assert_eq!(w::as_mrp(x, y, z, q, false), 0);
        assert_eq!(out::<3>(), a.to_mrp().to_array());
        assert_eq!(w::as_mrp(x, y, z, q, true), 0);
        assert_eq!(out::<3>(), a.to_mrp_shadow().unwrap().to_array());
        let p = a.to_mrp();
        assert_eq!(w::from_mrp(p.x, p.y, p.z), 0);
        assert_eq!(out_rot(), d::Rotation::from_mrp(p).unwrap());
    }
    // Refusals: statuses with rot-core's kind, never traps.
    assert_eq!(w::parse_axes("NSU"), -1);
    assert_eq!(w::error_kind(), 12);
    assert!(
        w::error_detail().contains("same line"),
        "{}",
        w::error_detail()
    );
    assert_eq!(w::reexpress(0.0, 0.0, 0.0, 1.0, 216, 0, 0, 0), 1);
    assert_eq!(w::error_kind(), 9);
    assert_eq!(w::reexpress(0.0, 0.0, 0.0, 1.0, 0, 0, 0, 0), 1); // forward thrice
    assert_eq!(w::error_kind(), 12);
    assert_eq!(
        w::swing_twist(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, true, false),
        1
    );
    assert_eq!(w::error_kind(), 2);
    w::set_scratch_input(&[0.0, 0.0, 1.0, 1.0, 0.0, 1.0, 1.0, 0.0, 0.0]);
    assert_eq!(w::from_davenport(false, 0.0, 0.0, 0.0, false), 1);
    assert_eq!(w::error_kind(), 12);
    assert_eq!(w::as_mrp(0.0, 0.0, 0.0, 1.0, true), 1);
    assert_eq!(w::error_kind(), 9);
    assert_eq!(w::from_mrp(f64::NAN, 0.0, 0.0), 1);
    assert_eq!(w::error_kind(), 1);
}

/// rot-core's batch kernels on the `simd128` backend (the package's) against its scalar
/// backend (the per-element code), for every record layout the wasm lanes transpose (1, 2, 3,
/// 4 and 9 values per record, one and two inputs), at lengths with and without a partial last
/// vector: the arithmetic kernels bit for bit, the ones with vector `sin_cos`/`atan2`
/// polynomials within `tol` of the library functions.
macro_rules! simd128_vs_scalar {
    ($name:ident, $prec:ident, $R:ty, tol: $tol:expr) => {
        #[wasm_bindgen_test]
        fn $name() {
            use rot_core::$prec::batch::{Backend, Batch};
            use rot_core::$prec::{Quat as Q, Rotation as Rot};
            let simd = Batch::with_backend(Backend::Simd128).expect("built with +simd128");
            let scalar = Batch::with_backend(Backend::Scalar).expect("scalar");
            let mut rng = Rng(0x51AD);
            let mut worst: f64 = 0.0;
            for n in [1usize, 2, 3, 4, 5, 7, 8, 37, 1000] {
                let unit = |rng: &mut Rng| -> Vec<$R> {
                    (0..n)
                        .flat_map(|_| {
                            let q = rng.rotation().to_xyzw();
                            q.map(|x| x as $R)
                        })
                        .collect()
                };
                let (qa, qb) = (unit(&mut rng), unit(&mut rng));
                let num = |rng: &mut Rng, k: usize, s: f64| -> Vec<$R> {
                    (0..n * k).map(|_| ((rng.unit() - 0.5) * s) as $R).collect()
                };
                let (e3, v3, t1) = (
                    num(&mut rng, 3, 7.0),
                    num(&mut rng, 3, 4.0),
                    num(&mut rng, 1, 3.0),
                );
                let mut m9 = vec![0.0 as $R; 9 * n];
                scalar.quat_to_mat3(&qa, &mut m9).unwrap();
                let one = Rot::from_quat_unchecked(Q::from_slice(&qa[..4]));
                let two = Rot::from_quat_unchecked(Q::from_slice(&qb[..4]));
                let conv = Convention::parse("zxz").unwrap();
                let ypr = Convention::YAW_PITCH_ROLL;
                // (what, output size per record, exact?, the call on a backend)
                #[allow(clippy::type_complexity)]
                let calls: Vec<(&str, usize, bool, Box<dyn Fn(Batch, &mut [$R])>)> = vec![
                    (
                        "quat_to_mat3",
                        9,
                        true,
                        Box::new(|b, o| b.quat_to_mat3(&qa, o).unwrap()),
                    ),
                    (
                        "quat_to_mat3_colmajor",
                        9,
                        true,
                        Box::new(|b, o| b.quat_to_mat3_colmajor(&qa, o).unwrap()),
                    ),
                    // Not bit for bit: the last bit differs between the backends (as before the
                    // wasm transposes).
                    (
                        "mat3_to_quat",
                        4,
                        false,
                        Box::new(|b, o| b.mat3_to_quat(&m9, o).unwrap()),
                    ),
                    (
                        "quat_mul",
                        4,
                        true,
                        Box::new(|b, o| b.quat_mul(&qa, &qb, o).unwrap()),
                    ),
                    (
                        "quat_mul_one_many",
                        4,
                        true,
                        Box::new(|b, o| b.quat_mul_one_many(one.to_quat(), &qb, o).unwrap()),
                    ),
                    (
                        "rotate",
                        3,
                        true,
                        Box::new(|b, o| b.rotate(&qa, &v3, o).unwrap()),
                    ),
                    (
                        "rotate_one",
                        3,
                        true,
                        Box::new(|b, o| b.rotate_one(one, &v3, o).unwrap()),
                    ),
                    (
                        "normalize",
                        4,
                        true,
                        Box::new(|b, o| {
                            b.normalize(&e3[..3 * n / 4 * 4], &mut o[..3 * n / 4 * 4])
                                .unwrap();
                        }),
                    ),
                    (
                        "nlerp",
                        4,
                        true,
                        Box::new(|b, o| b.nlerp(&qa, &qb, 0.3, o).unwrap()),
                    ),
                    (
                        "euler_to_quat",
                        4,
                        false,
                        Box::new(|b, o| b.euler_to_quat(conv, &e3, o).unwrap()),
                    ),
                    (
                        "quat_to_euler",
                        3,
                        false,
                        Box::new(|b, o| {
                            b.quat_to_euler(ypr, &qa, o).unwrap();
                        }),
                    ),
                    (
                        "slerp",
                        4,
                        false,
                        Box::new(|b, o| b.slerp(&qa, &qb, 0.3, o).unwrap()),
                    ),
                    (
                        "slerp_many_t",
                        4,
                        false,
                        Box::new(|b, o| b.slerp_many_t(one, two, &t1, o).unwrap()),
                    ),
                    (
                        "rotvec_to_quat",
                        4,
                        false,
                        Box::new(|b, o| b.rotvec_to_quat(&v3, o).unwrap()),
                    ),
                    (
                        "quat_to_rotvec",
                        3,
                        false,
                        Box::new(|b, o| b.quat_to_rotvec(&qa, o).unwrap()),
                    ),
                    (
                        "axis_angle_to_quat",
                        4,
                        false,
                        Box::new(|b, o| b.axis_angle_to_quat(&v3, &t1, o).unwrap()),
                    ),
                    (
                        "quat_to_axis_angle",
                        4,
                        false,
                        Box::new(|b, o| b.quat_to_axis_angle(&qa, o).unwrap()),
                    ),
                    (
                        "sin_cos",
                        2,
                        false,
                        Box::new(|b, o| b.sin_cos(&t1, o).unwrap()),
                    ),
                    (
                        "atan2",
                        1,
                        false,
                        Box::new(|b, o| b.atan2(&t1, &e3[..n], o).unwrap()),
                    ),
                ];
                for (what, k, exact, call) in &calls {
                    let (mut s, mut p) = (vec![0.0 as $R; k * n], vec![0.0 as $R; k * n]);
                    call(simd, &mut s);
                    call(scalar, &mut p);
                    if *exact {
                        let (sb, pb): (Vec<_>, Vec<_>) = (
                            s.iter().map(|x| x.to_bits()).collect(),
                            p.iter().map(|x| x.to_bits()).collect(),
                        );
                        assert_eq!(sb, pb, "{what} n = {n}: simd128 vs scalar, bit for bit");
                    } else {
                        for (i, (x, y)) in s.iter().zip(&p).enumerate() {
                            let d = (f64::from(*x) - f64::from(*y)).abs();
                            worst = worst.max(d);
                            assert!(d <= $tol, "{what} n = {n} [{i}]: simd128 {x} vs scalar {y}");
                        }
                    }
                }
            }
            wasm_bindgen_test::console_log!(
                "measured {} simd128 vs scalar (polynomial kernels): {worst:.2e}",
                stringify!($prec)
            );
        }
    };
}
simd128_vs_scalar!(simd128_f32_kernels_match_the_scalar_backend, f32, f32, tol: 2e-6);
simd128_vs_scalar!(simd128_f64_kernels_match_the_scalar_backend, f64, f64, tol: 4e-15);
