//! Euler angles: the lecture's formulas, all 24 conventions, gimbal lock, canonical ranges,
//! round trips, and the comparison with glam. Both precisions from one source (`euler_suite!`).
//!
//! Errors are angles (radians) between rotations, measured in f64. Print the measured worst
//! cases with `cargo test -p rot-core --test euler -- --nocapture measured`.

#![allow(clippy::unnecessary_cast, clippy::useless_conversion)]

mod common;
use common::Rng;

/// `n` values spaced logarithmically from `lo` to `hi` (both included).
pub fn logspace(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    let (a, b) = (lo.ln(), hi.ln());
    (0..n).map(move |t| (a + (b - a) * t as f64 / (n - 1) as f64).exp())
}

macro_rules! euler_suite {
    (
        $name:ident, $prec:ident, $Real:ident, $Quat:ident, $Vec3:ident,
        // Worst angle between a rotation and the one rebuilt from its Euler angles, anywhere.
        rebuild: $rebuild:expr,
        // Worst rebuild error of the dense sweep 1e-9..1e-3 rad from lock.
        sweep: $sweep:expr,
        // Worst rebuild error at exact gimbal lock.
        lock: $lock:expr,
        // Worst |matrix entry − lecture's closed form|.
        lecture_matrix: $lecture_matrix:expr,
        // Worst |angle − lecture's inverse formula| away from lock (|pitch| <= 1.3).
        lecture_inverse: $lecture_inverse:expr,
        // Worst ||q| − 1| of from_euler.
        unit: $unit:expr,
        // Worst |angle − glam's angle| away from lock.
        glam_angles: $glam_angles:expr,
    ) => {
        mod $name {
            use super::{logspace, Rng};
            use proptest::prelude::*;
            use rot_core::glam::{DQuat, EulerRot};
            use rot_core::glam::{$Quat as Quat, $Vec3 as Vec3};
            use rot_core::$prec::{EulerAngles, Rotation};
            use rot_core::{Convention, Error, EulerFrame, Sequence};

            type Real = $Real;
            const PI: Real = core::$Real::consts::PI;
            const FRAC_PI_2: Real = core::$Real::consts::FRAC_PI_2;
            const EPS: Real = Real::EPSILON;

            const REBUILD: f64 = $rebuild;
            const SWEEP: f64 = $sweep;
            const LOCK: f64 = $lock;
            const LECTURE_MATRIX: f64 = $lecture_matrix;
            const LECTURE_INVERSE: f64 = $lecture_inverse;
            const UNIT: f64 = $unit;
            const GLAM_ANGLES: f64 = $glam_angles;

            fn q64(q: Quat) -> DQuat {
                let [x, y, z, w] = q.to_array();
                DQuat::from_xyzw(f64::from(x), f64::from(y), f64::from(z), f64::from(w))
            }

            fn r64(r: Rotation) -> rot_core::f64::Rotation {
                rot_core::f64::Rotation::from_quat(q64(r.to_quat())).unwrap()
            }

            /// Angle between two rotations, computed in f64.
            fn err(a: Rotation, b: Rotation) -> f64 {
                r64(a).angle_to(r64(b))
            }

            fn from_f64_quat(q: DQuat) -> Rotation {
                Rotation::from_xyzw(q.x as Real, q.y as Real, q.z as Real, q.w as Real).unwrap()
            }

            fn rebuild(r: Rotation, c: Convention) -> Rotation {
                Rotation::from_euler(c, r.to_euler(c).angles).unwrap()
            }

            fn arb_angle() -> impl Strategy<Value = Real> {
                -4.0 as Real..4.0 as Real
            }

            fn arb_rotation() -> impl Strategy<Value = Rotation> {
                (-1.0 as Real..1.0, -1.0 as Real..1.0, -1.0 as Real..1.0, -1.0 as Real..1.0)
                    .prop_filter("nonzero", |(x, y, z, w)| x * x + y * y + z * z + w * w > 0.01)
                    .prop_map(|(x, y, z, w)| Rotation::from_xyzw(x, y, z, w).unwrap())
            }

            fn arb_convention() -> impl Strategy<Value = Convention> {
                (0usize..24).prop_map(|i| Convention::ALL[i])
            }

            /// The angles of the gimbal-lock singularities of a convention's middle angle.
            fn singular_middles(c: Convention) -> [Real; 2] {
                if c.is_proper() {
                    [0.0, PI]
                } else {
                    [-FRAC_PI_2, FRAC_PI_2]
                }
            }

            /// The singular middle angles, exactly (to f64 precision).
            fn singular_middles_f64(c: Convention) -> [f64; 2] {
                use core::f64::consts;
                if c.is_proper() {
                    [0.0, consts::PI]
                } else {
                    [-consts::FRAC_PI_2, consts::FRAC_PI_2]
                }
            }

            fn check_canonical(c: Convention, e: EulerAngles) {
                let [a, b, g] = e.angles;
                assert!((-PI..=PI).contains(&a), "{c} first {a}");
                assert!((-PI..=PI).contains(&g), "{c} third {g}");
                if c.is_proper() {
                    assert!((0.0..=PI).contains(&b), "{c} middle {b}");
                } else {
                    assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&b), "{c} middle {b}");
                }
                if e.gimbal_lock {
                    assert_eq!(g, 0.0, "{c}: locked, third angle must be 0");
                    assert!(singular_middles(c).contains(&b), "{c}: locked middle {b}");
                }
            }

            // ---- the lecture --------------------------------------------------------------

            /// The lecture's closed-form "matrix for (x y z)": it is `Rz·Ry·Rx`, the lecture's
            /// extrinsic (x y z), i.e. our `"xyz"` and intrinsic `"ZYX"` with `[z, y, x]`.
            fn lecture_closed_form(x: f64, y: f64, z: f64) -> [[f64; 3]; 3] {
                let (sx, cx) = x.sin_cos();
                let (sy, cy) = y.sin_cos();
                let (sz, cz) = z.sin_cos();
                [
                    [cy * cz, sx * sy * cz - cx * sz, sx * sz + cx * sy * cz],
                    [cy * sz, cx * cz + sx * sy * sz, cx * sy * sz - sx * cz],
                    [-sy, sx * cy, cx * cy],
                ]
            }

            fn lecture_rx(t: f64) -> [[f64; 3]; 3] {
                let (s, c) = t.sin_cos();
                [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
            }
            fn lecture_ry(t: f64) -> [[f64; 3]; 3] {
                let (s, c) = t.sin_cos();
                [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
            }
            fn lecture_rz(t: f64) -> [[f64; 3]; 3] {
                let (s, c) = t.sin_cos();
                [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
            }
            fn mat_mul(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
                let mut m = [[0.0; 3]; 3];
                for (i, row) in m.iter_mut().enumerate() {
                    for (j, e) in row.iter_mut().enumerate() {
                        *e = (0..3).map(|k| a[i][k] * b[k][j]).sum();
                    }
                }
                m
            }

            /// Largest |entry| difference between `r`'s matrix (its images of the basis
            /// vectors as columns) and `m`.
            fn matrix_deviation(r: Rotation, m: [[f64; 3]; 3]) -> f64 {
                let mut worst: f64 = 0.0;
                for (j, e) in [Vec3::X, Vec3::Y, Vec3::Z].into_iter().enumerate() {
                    let col = (r * e).to_array();
                    for i in 0..3 {
                        worst = worst.max((f64::from(col[i]) - m[i][j]).abs());
                    }
                }
                worst
            }

            fn lecture_angles(rng: &mut Rng) -> [Real; 3] {
                [
                    rng.uniform(-3.2, 3.2) as Real,
                    rng.uniform(-3.2, 3.2) as Real,
                    rng.uniform(-3.2, 3.2) as Real,
                ]
            }

            #[test]
            fn lecture_closed_form_matrix_is_extrinsic_xyz() {
                let xyz: Convention = "xyz".parse().unwrap();
                let zyx: Convention = "ZYX".parse().unwrap();
                let mut rng = Rng::new(1);
                let mut worst: f64 = 0.0;
                for _ in 0..2000 {
                    let [x, y, z] = lecture_angles(&mut rng);
                    let m = lecture_closed_form(x.into(), y.into(), z.into());
                    let r = Rotation::from_euler(xyz, [x, y, z]).unwrap();
                    worst = worst.max(matrix_deviation(r, m));
                    let r = Rotation::from_euler(zyx, [z, y, x]).unwrap();
                    worst = worst.max(matrix_deviation(r, m));
                }
                println!("measured {}: lecture closed-form matrix, worst entry error {worst:.2e}", stringify!($name));
                assert!(worst <= LECTURE_MATRIX, "{worst:e}");
            }

            #[test]
            fn lecture_product_rx_ry_rz_is_intrinsic_xyz() {
                // The product of the lecture's three matrices in the order it writes them,
                // `Rx(x)·Ry(y)·Rz(z)`, is intrinsic "XYZ" (and extrinsic "zyx" reversed).
                let xyz: Convention = "XYZ".parse().unwrap();
                let zyx: Convention = "zyx".parse().unwrap();
                let mut rng = Rng::new(2);
                let mut worst: f64 = 0.0;
                for _ in 0..2000 {
                    let [x, y, z] = lecture_angles(&mut rng);
                    let m = mat_mul(
                        mat_mul(lecture_rx(x.into()), lecture_ry(y.into())),
                        lecture_rz(z.into()),
                    );
                    let r = Rotation::from_euler(xyz, [x, y, z]).unwrap();
                    worst = worst.max(matrix_deviation(r, m));
                    let r = Rotation::from_euler(zyx, [z, y, x]).unwrap();
                    worst = worst.max(matrix_deviation(r, m));
                }
                assert!(worst <= LECTURE_MATRIX, "{worst:e}");
            }

            #[test]
            fn right_hand_rule_intrinsic_xyz_single_turns() {
                let c: Convention = "XYZ".parse().unwrap();
                let q = FRAC_PI_2;
                let ry = Rotation::from_euler(c, [0.0, q, 0.0]).unwrap();
                assert!((ry * Vec3::Z - Vec3::X).length() < 4.0 * EPS, "Ry(90) z -> x");
                let rx = Rotation::from_euler(c, [q, 0.0, 0.0]).unwrap();
                assert!((rx * Vec3::Y - Vec3::Z).length() < 4.0 * EPS, "Rx(90) y -> z");
                let rz = Rotation::from_euler(c, [0.0, 0.0, q]).unwrap();
                assert!((rz * Vec3::X - Vec3::Y).length() < 4.0 * EPS, "Rz(90) x -> y");
                // Intrinsic: the second turn is about the body's new axis. Rx(90) then the
                // body y (now world z) by 90: world x goes to world y.
                let r = Rotation::from_euler(c, [q, q, 0.0]).unwrap();
                assert!((r * Vec3::Z - Vec3::X).length() < 4.0 * EPS);
            }

            #[test]
            fn yaw_pitch_roll_is_q_yaw_q_pitch_q_roll() {
                let mut rng = Rng::new(3);
                let mut worst: f64 = 0.0;
                for _ in 0..2000 {
                    let [g, b, a] = lecture_angles(&mut rng); // yaw γ, pitch β, roll α
                    let (g2, b2, a2) = (f64::from(g) / 2.0, f64::from(b) / 2.0, f64::from(a) / 2.0);
                    // The lecture's ⟨s, [q1, q2, q3]⟩ factors, multiplied in f64.
                    let q_yaw = DQuat::from_xyzw(0.0, 0.0, g2.sin(), g2.cos());
                    let q_pitch = DQuat::from_xyzw(0.0, b2.sin(), 0.0, b2.cos());
                    let q_roll = DQuat::from_xyzw(a2.sin(), 0.0, 0.0, a2.cos());
                    let expected = rot_core::f64::Rotation::from_quat(q_yaw * q_pitch * q_roll).unwrap();
                    let r = Rotation::from_yaw_pitch_roll(g, b, a).unwrap();
                    worst = worst.max(r64(r).angle_to(expected));
                    let same = Rotation::from_euler(Convention::YAW_PITCH_ROLL, [g, b, a]).unwrap();
                    assert_eq!(r, same);
                    let zyx = Rotation::from_euler("ZYX".parse().unwrap(), [g, b, a]).unwrap();
                    assert_eq!(r, zyx);
                }
                println!("measured {}: yaw-pitch-roll vs q_yaw q_pitch q_roll {worst:.2e}", stringify!($name));
                assert!(worst <= REBUILD, "{worst:e}");
            }

            #[test]
            fn lecture_inverse_formulas_agree_with_to_yaw_pitch_roll() {
                let mut rng = Rng::new(4);
                let mut worst: f64 = 0.0;
                for _ in 0..5000 {
                    let r = Rotation::from_yaw_pitch_roll(
                        rng.uniform(-3.1, 3.1) as Real,
                        rng.uniform(-1.3, 1.3) as Real,
                        rng.uniform(-3.1, 3.1) as Real,
                    )
                    .unwrap();
                    let q = q64(r.to_quat());
                    let (s, q1, q2, q3) = (q.w, q.x, q.y, q.z);
                    let alpha = (2.0 * (s * q1 + q2 * q3)).atan2(1.0 - 2.0 * (q1 * q1 + q2 * q2));
                    let beta = (2.0 * (s * q2 - q1 * q3)).asin();
                    let gamma = (2.0 * (s * q3 + q1 * q2)).atan2(1.0 - 2.0 * (q2 * q2 + q3 * q3));
                    let e = r.to_yaw_pitch_roll();
                    assert!(!e.gimbal_lock);
                    assert_eq!(e, r.to_euler(Convention::YAW_PITCH_ROLL));
                    let [yaw, pitch, roll] = e.angles.map(f64::from);
                    for (got, want) in [(yaw, gamma), (pitch, beta), (roll, alpha)] {
                        // The same angle, possibly ±π apart only at the wrap of ±π.
                        let mut d = (got - want).abs();
                        if d > 6.0 {
                            d = (d - 2.0 * core::f64::consts::PI).abs();
                        }
                        worst = worst.max(d);
                    }
                }
                println!("measured {}: lecture's inverse formulas vs ours {worst:.2e}", stringify!($name));
                assert!(worst <= LECTURE_INVERSE, "{worst:e}");
            }

            // ---- conventions --------------------------------------------------------------

            #[test]
            fn intrinsic_xyz_equals_extrinsic_zyx() {
                let mut rng = Rng::new(5);
                for c in Convention::ALL {
                    let (e, _) = c.equivalent([0.0; 3]);
                    assert_ne!(c.frame, e.frame);
                    for _ in 0..200 {
                        let angles = lecture_angles(&mut rng);
                        let (e, rev) = c.equivalent(angles);
                        let a = Rotation::from_euler(c, angles).unwrap();
                        let b = Rotation::from_euler(e, rev).unwrap();
                        // One computation serves both: bit for bit the same quaternion.
                        assert_eq!(a, b, "{c} vs {e}");
                        // Also as the product of elementary turns, in the frame's order.
                        let axes = c.axes();
                        let turn = |k: usize| {
                            let v = [Vec3::X, Vec3::Y, Vec3::Z][axes[k].index()];
                            Rotation::from_quat(Quat::from_axis_angle(v, angles[k])).unwrap()
                        };
                        let product = match c.frame {
                            EulerFrame::Intrinsic => turn(0) * turn(1) * turn(2),
                            EulerFrame::Extrinsic => turn(2) * turn(1) * turn(0),
                        };
                        assert!(err(a, product) <= REBUILD, "{c}: {:e}", err(a, product));
                        // And the angles read back agree, reversed, away from lock.
                        let ea = a.to_euler(c);
                        let eb = a.to_euler(e);
                        assert_eq!(ea.gimbal_lock, eb.gimbal_lock);
                        if !ea.gimbal_lock {
                            assert_eq!(c.equivalent(ea.angles).1, eb.angles, "{c} vs {e}");
                        }
                    }
                }
            }

            #[test]
            fn yaw_pitch_roll_helpers_are_intrinsic_zyx() {
                assert_eq!(Convention::YAW_PITCH_ROLL, Convention::intrinsic(Sequence::ZYX));
                let r = Rotation::from_yaw_pitch_roll(0.7, -0.4, 2.0).unwrap();
                assert_eq!(r.to_yaw_pitch_roll(), r.to_euler(Convention::YAW_PITCH_ROLL));
                let e = r.to_yaw_pitch_roll().angles;
                assert!((e[0] - 0.7).abs() <= 4.0 * EPS);
                assert!((e[1] + 0.4).abs() <= 4.0 * EPS);
                assert!((e[2] - 2.0).abs() <= 8.0 * EPS);
            }

            #[test]
            fn elementary_rotations_read_back_exactly() {
                // A single turn about the first, middle or last axis reads back as that angle.
                for c in Convention::ALL {
                    let axes = c.axes();
                    for (slot, t) in [(0usize, 0.5 as Real), (1, 0.25), (2, -1.0)] {
                        let mut angles = [0.0; 3];
                        angles[slot] = t;
                        if c.is_proper() && slot != 1 {
                            // middle 0 is the lock: the free angle goes to the first slot
                            angles = [t, 0.0, 0.0];
                        }
                        let r = Rotation::from_euler(c, angles).unwrap();
                        let v = [Vec3::X, Vec3::Y, Vec3::Z][axes[slot].index()];
                        let elementary = Rotation::from_quat(Quat::from_axis_angle(v, t)).unwrap();
                        assert!(err(r, elementary) <= REBUILD);
                        let got = r.to_euler(c);
                        for k in 0..3 {
                            assert!((got.angles[k] - angles[k]).abs() <= 2.0 * EPS, "{c} {angles:?} {got:?}");
                        }
                    }
                }
            }

            // ---- gimbal lock --------------------------------------------------------------

            #[test]
            fn gimbal_lock_sets_third_angle_to_zero() {
                let mut rng = Rng::new(6);
                let mut worst: f64 = 0.0;
                let mut worst_distance: f64 = 0.0;
                for c in Convention::ALL {
                    for middle in singular_middles(c) {
                        for _ in 0..300 {
                            let a = rng.uniform(-3.2, 3.2) as Real;
                            let g = rng.uniform(-3.2, 3.2) as Real;
                            let r = Rotation::from_euler(c, [a, middle, g]).unwrap();
                            let e = r.to_euler(c);
                            assert!(e.gimbal_lock, "{c} {a} {middle} {g}: {e:?}");
                            assert_eq!(e.angles[2], 0.0, "{c}");
                            assert_eq!(e.angles[1], middle, "{c}");
                            check_canonical(c, e);
                            // The first angle carries the whole free angle: the angles
                            // reproduce the rotation.
                            worst = worst.max(err(r, rebuild(r, c)));
                            // How far from the singularity the (rounded) input really is.
                            let c64 = r64(r).to_euler(c);
                            let d = if c64.gimbal_lock {
                                0.0
                            } else {
                                singular_middles_f64(c)
                                    .map(|s| (c64.angles[1] - s).abs())
                                    .into_iter()
                                    .fold(f64::MAX, f64::min)
                            };
                            worst_distance = worst_distance.max(d);
                            // Same as elementary products: both sides, all conventions.
                            let axes = c.axes();
                            let turn = |k: usize, t: Real| {
                                let v = [Vec3::X, Vec3::Y, Vec3::Z][axes[k].index()];
                                Rotation::from_quat(Quat::from_axis_angle(v, t)).unwrap()
                            };
                            let p = match c.frame {
                                EulerFrame::Intrinsic => turn(0, a) * turn(1, middle) * turn(2, g),
                                EulerFrame::Extrinsic => turn(2, g) * turn(1, middle) * turn(0, a),
                            };
                            let ep = p.to_euler(c);
                            assert!(ep.gimbal_lock, "{c} product {ep:?}");
                            assert_eq!(ep.angles[2], 0.0);
                            worst = worst.max(err(p, rebuild(p, c)));
                        }
                    }
                }
                println!(
                    "measured {}: exact lock rebuild {worst:.2e}, input distance from singularity {:.2} eps",
                    stringify!($name),
                    worst_distance / f64::from(EPS),
                );
                assert!(worst_distance < 0.5 * f64::from(EulerAngles::GIMBAL_LOCK_THRESHOLD));
                assert!(worst <= LOCK, "{worst:e}");
            }

            #[test]
            fn gimbal_lock_free_angle_is_the_sum_or_difference() {
                // Intrinsic ZYX at pitch +90°: only yaw − roll is defined; at −90°, yaw + roll.
                let ypr = Convention::YAW_PITCH_ROLL;
                let r = Rotation::from_euler(ypr, [0.5, FRAC_PI_2, 0.25]).unwrap();
                let e = r.to_euler(ypr);
                assert!(e.gimbal_lock);
                assert!((e.angles[0] - 0.25).abs() <= 4.0 * EPS, "{e:?}");
                let r = Rotation::from_euler(ypr, [0.5, -FRAC_PI_2, 0.25]).unwrap();
                let e = r.to_euler(ypr);
                assert!((e.angles[0] - 0.75).abs() <= 4.0 * EPS, "{e:?}");
                // Proper zxz at 0: the first and third angles add.
                let zxz: Convention = "zxz".parse().unwrap();
                let r = Rotation::from_euler(zxz, [0.5, 0.0, 0.25]).unwrap();
                let e = r.to_euler(zxz);
                assert!(e.gimbal_lock);
                assert!((e.angles[0] - 0.75).abs() <= 4.0 * EPS, "{e:?}");
            }

            #[test]
            fn near_lock_sweep_rebuilds_input() {
                // Middle angle 1e-9..1e-3 rad from its singularity (both sides of each
                // singularity, both singularities), in every convention; first and third
                // angles random. The input rotation is built in f64 and rounded to this
                // precision, then read back and rebuilt.
                let mut rng = Rng::new(7);
                let mut worst: f64 = 0.0;
                let mut worst_at = (Convention::YAW_PITCH_ROLL, 0.0);
                let mut locked = 0usize;
                let mut total = 0usize;
                for c in Convention::ALL {
                    for middle in singular_middles(c) {
                        for delta in logspace(1e-9, 1e-3, 49) {
                            for side in [-1.0, 1.0] {
                                for _ in 0..12 {
                                    let a = rng.uniform(-3.2, 3.2);
                                    let g = rng.uniform(-3.2, 3.2);
                                    let m = f64::from(middle) + side * delta;
                                    let q = rot_core::f64::Rotation::from_euler(c, [a, m, g]).unwrap();
                                    let r = from_f64_quat(q.to_quat());
                                    let e = r.to_euler(c);
                                    check_canonical(c, e);
                                    locked += usize::from(e.gimbal_lock);
                                    total += 1;
                                    let d = err(r, Rotation::from_euler(c, e.angles).unwrap());
                                    if d > worst {
                                        worst = d;
                                        worst_at = (c, side * delta);
                                    }
                                }
                            }
                        }
                    }
                }
                println!(
                    "measured {}: near-lock sweep ({total} points, {locked} locked) worst rebuild {worst:.2e} at {} delta {:.1e}",
                    stringify!($name), worst_at.0, worst_at.1,
                );
                assert!(worst <= SWEEP, "{worst:e} at {worst_at:?}");
            }

            #[test]
            fn lock_is_reported_only_within_the_threshold() {
                // Built in f64 at distance delta from the singularity: locked iff delta is
                // below the threshold (up to the rounding of the input to this precision).
                let tau = f64::from(EulerAngles::GIMBAL_LOCK_THRESHOLD);
                let mut rng = Rng::new(8);
                for c in Convention::ALL {
                    for middle in singular_middles(c) {
                        for _ in 0..100 {
                            let a = rng.uniform(-3.0, 3.0);
                            let g = rng.uniform(-3.0, 3.0);
                            for (delta, want) in [(0.25 * tau, true), (4.0 * tau, false)] {
                                let m = f64::from(middle) + if middle > 0.0 { -delta } else { delta };
                                let q = rot_core::f64::Rotation::from_euler(c, [a, m, g]).unwrap();
                                let r = from_f64_quat(q.to_quat());
                                assert_eq!(r.to_euler(c).gimbal_lock, want, "{c} {delta:e}");
                            }
                        }
                    }
                }
            }

            // ---- invariants ---------------------------------------------------------------

            proptest! {
                #![proptest_config(ProptestConfig { failure_persistence: None, ..ProptestConfig::default() })]

                #[test]
                fn canonical_ranges(r in arb_rotation(), c in arb_convention()) {
                    check_canonical(c, r.to_euler(c));
                    check_canonical(c, (-r).to_euler(c));
                }

                #[test]
                fn round_trip_angles_rotation_angles(
                    a in arb_angle(), b in arb_angle(), g in arb_angle(), c in arb_convention(),
                ) {
                    let r = Rotation::from_euler(c, [a, b, g]).unwrap();
                    let e = r.to_euler(c);
                    check_canonical(c, e);
                    let back = Rotation::from_euler(c, e.angles).unwrap();
                    prop_assert!(err(r, back) <= REBUILD, "{}", err(r, back));
                    // The canonical angles are a fixed point (up to rounding).
                    let again = back.to_euler(c);
                    prop_assert_eq!(again.gimbal_lock, e.gimbal_lock);
                    let back2 = Rotation::from_euler(c, again.angles).unwrap();
                    prop_assert!(err(r, back2) <= 2.0 * REBUILD);
                }

                #[test]
                fn round_trip_rotation_angles_rotation(r in arb_rotation(), c in arb_convention()) {
                    let d = err(r, rebuild(r, c));
                    prop_assert!(d <= REBUILD, "{c}: {d:e}");
                }

                #[test]
                fn negated_quaternion_gives_same_angles(r in arb_rotation(), c in arb_convention()) {
                    prop_assert_eq!(r.to_euler(c), (-r).to_euler(c));
                }

                #[test]
                fn from_euler_is_unit(a in arb_angle(), b in arb_angle(), g in arb_angle(), c in arb_convention()) {
                    let q = q64(Rotation::from_euler(c, [a, b, g]).unwrap().to_quat());
                    prop_assert!((q.length() - 1.0).abs() <= UNIT, "{:e}", q.length() - 1.0);
                }

                #[test]
                fn degrees_agree_with_radians(
                    a in -360.0 as Real..360.0, b in -360.0 as Real..360.0, g in -360.0 as Real..360.0,
                    c in arb_convention(),
                ) {
                    let deg = Rotation::from_euler_degrees(c, [a, b, g]).unwrap();
                    let rad = Rotation::from_euler(c, [a.to_radians(), b.to_radians(), g.to_radians()]).unwrap();
                    prop_assert!(err(deg, rad) <= REBUILD);
                    let ed = deg.to_euler_degrees(c);
                    let er = deg.to_euler(c);
                    prop_assert_eq!(ed.gimbal_lock, er.gimbal_lock);
                    for k in 0..3 {
                        prop_assert!((ed.angles[k] - er.angles[k].to_degrees()).abs() <= 180.0 * EPS);
                        prop_assert!((-180.0..=180.0).contains(&ed.angles[k]));
                    }
                }
            }

            #[test]
            fn measured_worst_round_trip() {
                // The dense version of the round-trip properties, for the documented bound.
                let mut rng = Rng::new(9);
                let mut worst: f64 = 0.0;
                let mut worst_unit: f64 = 0.0;
                for c in Convention::ALL {
                    for _ in 0..2000 {
                        let q = DQuat::from_xyzw(
                            rng.uniform(-1.0, 1.0),
                            rng.uniform(-1.0, 1.0),
                            rng.uniform(-1.0, 1.0),
                            rng.uniform(-1.0, 1.0),
                        );
                        let r = from_f64_quat(q.normalize());
                        let back = rebuild(r, c);
                        worst = worst.max(err(r, back));
                        worst_unit = worst_unit.max((q64(back.to_quat()).length() - 1.0).abs());
                    }
                }
                println!(
                    "measured {}: random rotations, worst rebuild {worst:.2e}, worst | |q| - 1 | {worst_unit:.2e}",
                    stringify!($name),
                );
                assert!(worst <= REBUILD, "{worst:e}");
                assert!(worst_unit <= UNIT, "{worst_unit:e}");
            }

            #[test]
            fn degrees_lock_is_exactly_90() {
                let ypr = Convention::YAW_PITCH_ROLL;
                let r = Rotation::from_euler_degrees(ypr, [30.0, 90.0, 10.0]).unwrap();
                let e = r.to_euler_degrees(ypr);
                assert!(e.gimbal_lock);
                assert_eq!(e.angles[1], 90.0);
                assert_eq!(e.angles[2], 0.0);
                assert!((e.angles[0] - 20.0).abs() <= 64.0 * EPS, "{e:?}");
                let zyz: Convention = "ZYZ".parse().unwrap();
                let e = Rotation::from_euler_degrees(zyz, [30.0, 180.0, 10.0]).unwrap().to_euler_degrees(zyz);
                assert!(e.gimbal_lock);
                assert_eq!(e.angles[1], 180.0);
                let e = Rotation::from_rotation_z(PI).to_euler_degrees(Convention::YAW_PITCH_ROLL);
                assert_eq!(e.angles[0].abs(), 180.0);
            }

            #[test]
            fn non_unit_and_antipodal_inputs() {
                let mut rng = Rng::new(10);
                let tiny = (2.0 as Real).powi(-100);
                let scales: [Real; 7] = [1.0, -1.0, 3.0, -7.5, tiny, -tiny, 1.0 / tiny];
                for c in Convention::ALL {
                    for _ in 0..100 {
                        let q = Quat::from_xyzw(
                            rng.uniform(-1.0, 1.0) as Real,
                            rng.uniform(-1.0, 1.0) as Real,
                            rng.uniform(-1.0, 1.0) as Real,
                            rng.uniform(-1.0, 1.0) as Real,
                        );
                        let unit = Rotation::from_quat(q).unwrap();
                        let e = unit.to_euler(c);
                        for s in scales {
                            let r = Rotation::from_quat(q * s).unwrap();
                            let d = err(r, rebuild(r, c));
                            assert!(d <= REBUILD, "{c} scale {s:e}: {d:e}");
                            // Power-of-two scales (and −1) normalise to the same bits, and the
                            // angles are bit for bit those of the unit input; other scales
                            // differ by rounding, so only the rotations are compared (the
                            // angles near lock are ill-conditioned, as the rotation is not).
                            if s.abs().log2().fract() == 0.0 {
                                assert_eq!(r.to_euler(c), e, "{c} scale {s:e}");
                            } else {
                                assert!(err(r, unit) <= 8.0 * f64::from(EPS));
                            }
                        }
                    }
                    // Exactly antipodal inputs (w = 0: half turns) and their negatives.
                    for axis in [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(1.0, 1.0, 0.0), Vec3::new(1.0, -2.0, 3.0)] {
                        let a = axis.normalize();
                        for s in [1.0 as Real, -1.0] {
                            let r = Rotation::from_xyzw(s * a.x, s * a.y, s * a.z, 0.0).unwrap();
                            let e = r.to_euler(c);
                            check_canonical(c, e);
                            let d = err(r, rebuild(r, c));
                            assert!(d <= LOCK.max(REBUILD), "{c} half turn {axis:?}: {d:e}");
                        }
                    }
                }
                // Subnormal components: the normalisation scales them first.
                let sub = Real::MIN_POSITIVE / 4.0;
                let r = Rotation::from_xyzw(sub, 0.0, sub, sub).unwrap();
                for c in Convention::ALL {
                    assert!(err(r, rebuild(r, c)) <= REBUILD);
                }
            }

            #[test]
            fn non_finite_angles_are_rejected() {
                for c in Convention::ALL {
                    for bad in [Real::NAN, Real::INFINITY, Real::NEG_INFINITY] {
                        for k in 0..3 {
                            let mut a = [0.1, 0.2, 0.3];
                            a[k] = bad;
                            assert_eq!(Rotation::from_euler(c, a), Err(Error::NonFinite));
                            assert_eq!(Rotation::from_euler_degrees(c, a), Err(Error::NonFinite));
                            // Unchecked: garbage, but no panic.
                            let _ = Rotation::from_euler_unchecked(c, a).to_euler(c);
                        }
                    }
                }
                assert_eq!(Rotation::from_yaw_pitch_roll(0.0, Real::NAN, 0.0), Err(Error::NonFinite));
                // Garbage quaternions in to_euler never panic.
                for q in [Quat::from_xyzw(0.0, 0.0, 0.0, 0.0), Quat::from_xyzw(Real::NAN, 0.0, 0.0, 1.0)] {
                    for c in Convention::ALL {
                        let _ = Rotation::from_quat_unchecked(q).to_euler(c);
                    }
                }
            }

            // ---- glam ---------------------------------------------------------------------

            /// glam's angles made canonical: for the proper sequences of even parity (`XYX`,
            /// `YZY`, `ZXZ` and their extrinsic twins) glam returns a middle angle in `[−π, 0]`;
            /// `(α, −β, γ)` is the same rotation as `(α + π, β, γ + π)`.
            fn glam_canonical(c: Convention, (a, b, g): (Real, Real, Real)) -> [Real; 3] {
                let wrap = |x: Real| if x > PI { x - 2.0 * PI } else { x };
                if c.is_proper() && b < 0.0 {
                    [wrap(a + PI), -b, wrap(g + PI)]
                } else {
                    [a, b, g]
                }
            }

            #[test]
            fn agrees_with_glam_away_from_lock() {
                let mut rng = Rng::new(11);
                let mut worst_angles: f64 = 0.0;
                for c in Convention::ALL {
                    let g: EulerRot = c.into();
                    assert_eq!(Convention::from(g), c);
                    let [lo, _] = singular_middles(c);
                    for _ in 0..500 {
                        let a = rng.uniform(-3.1, 3.1) as Real;
                        let m = (f64::from(lo) + rng.uniform(0.1, core::f64::consts::PI - 0.1)) as Real;
                        let t = rng.uniform(-3.1, 3.1) as Real;
                        let ours = Rotation::from_euler(c, [a, m, t]).unwrap();
                        let theirs = Rotation::from_quat(Quat::from_euler(g, a, m, t)).unwrap();
                        assert!(err(ours, theirs) <= REBUILD, "{c}: {:e}", err(ours, theirs));
                        let e = ours.to_euler(c);
                        let glam_angles = glam_canonical(c, ours.to_quat().to_euler(g));
                        assert!(!e.gimbal_lock);
                        for (x, y) in e.angles.into_iter().zip(glam_angles) {
                            let mut d = f64::from((x - y).abs());
                            if d > 6.0 {
                                d = (d - 2.0 * core::f64::consts::PI).abs();
                            }
                            worst_angles = worst_angles.max(d);
                        }
                    }
                }
                println!("measured {}: angles vs glam away from lock {worst_angles:.2e}", stringify!($name));
                assert!(worst_angles <= GLAM_ANGLES, "{worst_angles:e}");
            }

            /// Worst extraction error within 1e-9..1e-3 rad of pitch ±90° (intrinsic ZYX) of
            /// ours and glam's: the angles are rebuilt in f64, so only the extraction counts.
            pub fn near_pitch_90_worst() -> (f64, f64) {
                let c = Convention::YAW_PITCH_ROLL;
                let g: EulerRot = c.into();
                let mut rng = Rng::new(12);
                let (mut ours, mut glam): (f64, f64) = (0.0, 0.0);
                for delta in logspace(1e-9, 1e-3, 400) {
                    for pitch in [core::f64::consts::FRAC_PI_2 - delta, -core::f64::consts::FRAC_PI_2 + delta] {
                        for _ in 0..10 {
                            let a = rng.uniform(-3.1, 3.1);
                            let t = rng.uniform(-3.1, 3.1);
                            let q = rot_core::f64::Rotation::from_euler(c, [a, pitch, t]).unwrap();
                            let r = from_f64_quat(q.to_quat());
                            let exact = r64(r);
                            let rb = |x: Real, y: Real, z: Real| {
                                rot_core::f64::Rotation::from_euler(c, [f64::from(x), f64::from(y), f64::from(z)]).unwrap()
                            };
                            let [x, y, z] = r.to_euler(c).angles;
                            ours = ours.max(exact.angle_to(rb(x, y, z)));
                            let (x, y, z) = r.to_quat().to_euler(g);
                            glam = glam.max(exact.angle_to(rb(x, y, z)));
                        }
                    }
                }
                (ours, glam)
            }

            #[test]
            fn measured_near_pitch_90_against_glam() {
                let (ours, glam) = near_pitch_90_worst();
                println!(
                    "measured {}: within 1e-9..1e-3 rad of pitch ±90°, worst extraction error: ours {ours:.2e}, glam {glam:.2e} ({:.0}x)",
                    stringify!($name), glam / ours,
                );
                assert!(ours <= SWEEP, "{ours:e}");
                assert!(glam >= ours);
            }

            #[test]
            fn tiny_tait_bryan_middle_angle_keeps_relative_accuracy() {
                // The middle angle's sine is formed directly (the lecture's 2(s q2 - q1 q3)),
                // not as 2·atan2(|v|, |u|) - π/2, so a tiny pitch is not lost to cancellation.
                for c in Convention::ALL {
                    if c.is_proper() {
                        continue;
                    }
                    for t in [1e-30 as Real, -3e-20, 1e-12, -2.5e-8, 1e-4] {
                        let r = Rotation::from_euler(c, [0.0, t, 0.0]).unwrap();
                        let e = r.to_euler(c);
                        assert!((e.angles[1] - t).abs() <= 2.0 * EPS * t.abs(), "{c} {t:e}: {e:?}");
                        assert_eq!(e.angles[0], 0.0);
                        assert_eq!(e.angles[2], 0.0);
                    }
                }
            }
        }
    };
}

// Bounds: the measured worst case (dense deterministic sweeps, 10x denser runs included) plus
// ~10%; see the `measured` lines printed with --nocapture.
euler_suite!(
    single, f32, f32, Quat, Vec3,
    rebuild: 6.5e-7,        // measured 5.4e-7 random, 5.9e-7 near lock
    sweep: 6.5e-7,          // measured 5.9e-7 (5.7e-7 at the default density)
    lock: 3.6e-7,           // measured 3.2e-7
    lecture_matrix: 3.6e-7, // measured 3.2e-7
    lecture_inverse: 1.2e-6, // measured 1.05e-6 (|pitch| <= 1.3: asin's conditioning)
    unit: 1.9e-7,           // measured 1.7e-7
    glam_angles: 3.5e-6,    // measured 3.1e-6 (glam's own f32 error, middle >= 0.1 from lock)
);

euler_suite!(
    double, f64, f64, DQuat, DVec3,
    rebuild: 1.15e-15,      // measured 1.01e-15
    sweep: 1.15e-15,        // measured 1.01e-15
    lock: 1.0e-15,          // measured 9.2e-16
    lecture_matrix: 7.8e-16, // measured 6.7e-16
    lecture_inverse: 2.8e-15, // measured 2.4e-15
    unit: 4.5e-16,          // measured 3.3e-16
    glam_angles: 5.5e-15,   // measured 4.9e-15
);
