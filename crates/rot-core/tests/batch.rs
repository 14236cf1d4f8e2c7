//! The batch kernels on every available backend, against the per-element API (the scalar path)
//! and against f64 references: the accuracy bounds of the crate hold for batch results, tails
//! and layouts give the same values, mismatched lengths are errors.
//!
//! Print the measured worst cases with
//! `cargo test -p rot-core --test batch -- --nocapture 2>&1 | grep measured`.

#![allow(clippy::unnecessary_cast, clippy::useless_conversion)]

mod common;
use common::Rng;

macro_rules! batch_suite {
    ($name:ident, $prec:ident, $Real:ident, $Quat:ident, $Vec3:ident, $Vec4:ident, $Mat3:ident,
     // Worst angle (rad) of a batch result against the f64 reference.
     accuracy: $acc:expr,
     // Worst ||q| − 1| of returned quaternions.
     unit: $unit:expr,
     // Worst angle between a polynomial (sin/cos/atan2) batch result and the per-element one.
     vs_scalar: $vs:expr,
     // Worst |component| difference of FMA-contracted products against glam's.
     fma: $fma:expr,
     // Worst error of transformed points and composed translations against the f64 path, and
     // against the per-element path, relative to the sizes of the inputs.
     pose_acc: $pose_acc:expr, pose_vs: $pose_vs:expr) => {
        mod $name {
            use super::Rng;
            use rot_core::glam::{DQuat, DVec3};
            use rot_core::glam::{$Mat3 as Mat3, $Quat as Quat, $Vec3 as Vec3};
            use rot_core::$prec::batch::{self, Backend, Batch};
            use rot_core::$prec::{RigidTransform, Rotation};
            use rot_core::{Convention, Error};

            type Real = $Real;

            fn backends() -> Vec<Batch> {
                Backend::available().filter_map(Batch::with_backend).collect()
            }

            /// Whether slerp's results are bit for bit the per-element ones: neither side fuses
            /// multiply-adds (on x86_64 without AVX2 or AVX-512; on aarch64 the per-element path itself runs
            /// its polynomial in NEON lanes, with FMA).
            fn exact(b: Backend) -> bool {
                cfg!(target_arch = "x86_64") && !matches!(b, Backend::Avx2Fma | Backend::Avx512)
            }

            fn q64(q: Quat) -> DQuat {
                let [x, y, z, w] = q.to_array();
                DQuat::from_xyzw(x as f64, y as f64, z as f64, w as f64).normalize()
            }

            /// Angle between two f64 quaternions (either sign).
            fn ang(a: DQuat, b: DQuat) -> f64 {
                let d = a.conjugate() * b;
                2.0 * d.xyz().length().atan2(d.w.abs())
            }

            /// Random and adversarial unit quaternions: near 0° and 180°, axes a hair off the
            /// coordinate axes, negative w.
            fn quats(n: usize) -> Vec<Rotation> {
                let mut rng = Rng::new(0xBA7C);
                let mut v = Vec::new();
                for i in 0..n {
                    let q = match i % 4 {
                        0 | 1 => rng.quat(),
                        2 => {
                            let e = 10f64.powf(rng.uniform(-9.0, -1.0));
                            let a = rng.unit3();
                            [a[0] * e, a[1] * e, a[2] * e, if rng.unit() < 0.5 { 1.0 } else { -1.0 }]
                        }
                        _ => {
                            let e = 10f64.powf(rng.uniform(-9.0, -1.0));
                            let k = (rng.next_u64() % 3) as usize;
                            let mut q = [e * rng.sym(), e * rng.sym(), e * rng.sym(), e * rng.sym()];
                            q[k] = 1.0;
                            q
                        }
                    };
                    let q = q.map(|c| c as Real);
                    v.push(Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap());
                }
                v
            }

            fn rq(r: &[Rotation]) -> Vec<Quat> {
                r.iter().map(|r| r.to_quat()).collect()
            }

            fn unit_err(q: Quat) -> f64 {
                (q64_raw(q).length() - 1.0).abs()
            }

            fn q64_raw(q: Quat) -> DQuat {
                let [x, y, z, w] = q.to_array();
                DQuat::from_xyzw(x as f64, y as f64, z as f64, w as f64)
            }

            #[test]
            fn quat_to_mat3_equals_to_matrix_in_every_layout() {
                let r = quats(203);
                let q = rq(&r);
                for b in backends() {
                    let mut rows = vec![[0.0 as Real; 9]; q.len()];
                    b.quat_to_mat3(&q, &mut rows).unwrap();
                    let mut glam = vec![Mat3::ZERO; q.len()];
                    b.quat_to_mat3(&r, &mut glam).unwrap();
                    let mut flat_col = vec![0.0 as Real; 9 * q.len()];
                    b.quat_to_mat3_colmajor(&q, &mut flat_col).unwrap();
                    let mut rows2 = vec![[[0.0 as Real; 3]; 3]; q.len()];
                    let flat_q: Vec<Real> = q.iter().flat_map(|q| q.to_array()).collect();
                    b.quat_to_mat3(&flat_q, &mut rows2).unwrap();
                    for i in 0..q.len() {
                        let m = r[i].to_matrix();
                        // The same formula, no contraction: bit for bit.
                        assert_eq!(glam[i], m, "{:?}", b.backend());
                        assert_eq!(rows2[i], r[i].to_rows());
                        assert_eq!(rows[i], *bytemuck_rows(&r[i].to_rows()));
                        assert_eq!(&flat_col[9 * i..9 * i + 9], &m.to_cols_array());
                    }
                }
            }

            fn bytemuck_rows(r: &[[Real; 3]; 3]) -> &[Real; 9] {
                // A row-major [[Real; 3]; 3] is the row-major [Real; 9].
                // SAFETY: same size, alignment and layout.
                unsafe { &*(r as *const [[Real; 3]; 3]).cast::<[Real; 9]>() }
            }

            #[test]
            fn mat3_to_quat_equals_from_matrix_unchecked() {
                let r = quats(203);
                let m: Vec<Mat3> = r.iter().map(|r| r.to_matrix()).collect();
                let rows: Vec<[Real; 9]> = m.iter().map(|m| m.transpose().to_cols_array()).collect();
                let cols: Vec<[Real; 9]> = m.iter().map(|m| m.to_cols_array()).collect();
                for b in backends() {
                    let mut a = vec![Quat::IDENTITY; m.len()];
                    let mut c = vec![[0.0 as Real; 4]; m.len()];
                    let mut d = vec![Rotation::IDENTITY; m.len()];
                    b.mat3_to_quat(&m, &mut a).unwrap();
                    b.mat3_to_quat(&rows, &mut c).unwrap();
                    b.mat3_colmajor_to_quat(&cols, &mut d).unwrap();
                    let mut worst_unit = 0.0f64;
                    for i in 0..m.len() {
                        let want = Rotation::from_matrix_unchecked(m[i]).to_quat();
                        // The same pivot; the vector lanes scale by one reciprocal (an ulp).
                        let diff = rot_core::glam::$Vec4::from(a[i] - want).abs().max_element();
                        assert!(f64::from(diff) <= 2.0 * f64::from(Real::EPSILON), "{:?}", b.backend());
                        assert_eq!(c[i], a[i].to_array());
                        assert_eq!(d[i].to_quat(), a[i]);
                        worst_unit = worst_unit.max(unit_err(a[i]));
                    }
                    eprintln!("measured {} {}: mat3_to_quat unit {worst_unit:e}", stringify!($Real), b.backend().name());
                    assert!(worst_unit <= $unit, "{worst_unit:e}");
                }
            }

            /// Euler angles in every convention, near and at gimbal lock included.
            fn euler_inputs(c: Convention, rng: &mut Rng, n: usize) -> Vec<[Real; 3]> {
                let tb = c.sequence.is_tait_bryan();
                (0..n)
                    .map(|i| {
                        let pi = core::f64::consts::PI;
                        let (a, cc) = (rng.uniform(-pi, pi), rng.uniform(-pi, pi));
                        let sing = if tb {
                            if rng.unit() < 0.5 { pi / 2.0 } else { -pi / 2.0 }
                        } else if rng.unit() < 0.5 {
                            0.0
                        } else {
                            pi
                        };
                        let mid = match i % 3 {
                            0 => if tb { rng.uniform(-pi / 2.0, pi / 2.0) } else { rng.uniform(0.0, pi) },
                            1 => sing - sing.signum() * 10f64.powf(rng.uniform(-9.0, -3.0)),
                            _ => sing,
                        };
                        [a as Real, mid as Real, cc as Real]
                    })
                    .collect()
            }

            #[test]
            fn euler_to_quat_is_accurate_in_all_24_conventions() {
                let mut rng = Rng::new(0xE7);
                let (mut worst, mut worst_scalar, mut worst_unit) = (0.0f64, 0.0f64, 0.0f64);
                for c in Convention::ALL {
                    let mut e = euler_inputs(c, &mut rng, 300);
                    // Angles beyond [−π, π] too (half angles beyond the wide polynomials'
                    // interval: the reduced `sin_cos`), in a run of their own and mixed in.
                    let tau = core::f64::consts::TAU as Real;
                    let far: Vec<[Real; 3]> =
                        e.iter().take(60).map(|a| [a[0] + tau, a[1] - 2.0 * tau, a[2] + 3.0 * tau]).collect();
                    e.extend(far);
                    e[7][0] += tau;
                    for b in backends() {
                        let mut q = vec![Quat::IDENTITY; e.len()];
                        b.euler_to_quat(c, &e, &mut q).unwrap();
                        for (a, q) in e.iter().zip(&q) {
                            let want = rot_core::f64::Rotation::from_euler(
                                c, a.map(|x| x as f64)).unwrap().to_quat();
                            worst = worst.max(ang(q64(*q), want));
                            let scalar = Rotation::from_euler_unchecked(c, *a).to_quat();
                            worst_scalar = worst_scalar.max(ang(q64(*q), q64(scalar)));
                            worst_unit = worst_unit.max(unit_err(*q));
                        }
                    }
                }
                eprintln!("measured {}: euler_to_quat {worst:e} rad (vs per-element {worst_scalar:e}), unit {worst_unit:e}", stringify!($Real));
                assert!(worst <= $acc, "{worst:e}");
                assert!(worst_scalar <= $vs, "{worst_scalar:e}");
                assert!(worst_unit <= $unit, "{worst_unit:e}");
            }

            /// A rotation vector's quaternion is the per-element one, whatever its neighbours: bit
            /// for bit on every backend within the polynomials' interval (half angles tiny or
            /// subnormal, at their switches `π/4` and `WIDE_LIMIT` = 1.5708, within: the same
            /// polynomials, no contraction) and on the scalar backend beyond (huge and not finite
            /// too); beyond, the vector `sin_cos` within `vs_scalar` of the library's.
            #[test]
            fn rotvec_to_quat_is_from_rotvec_bit_for_bit_on_every_backend() {
                let mut rng = Rng::new(0x5EC7);
                let pi = core::f64::consts::PI;
                // The end of the wide polynomials' interval (`WIDE_LIMIT`), not π/2.
                #[allow(clippy::approx_constant)]
                const WIDE: f64 = 1.5708;
                let mut v: Vec<Vec3> = (0..1031)
                    .map(|i| {
                        let a = rng.unit3();
                        let near = |rng: &mut Rng, x: f64| x * (1.0 + 1e-6 * rng.sym());
                        let phi = match i % 8 {
                            0 => 10f64.powf(rng.uniform(-45.0, -2.0)),
                            1 => near(&mut rng, pi / 4.0),
                            2 => near(&mut rng, pi / 2.0),
                            3 => near(&mut rng, WIDE),
                            4 => rng.uniform(0.0, WIDE),
                            5 => rng.uniform(WIDE, 40.0),
                            6 => 0.4 * Real::MAX as f64 * rng.unit(),
                            _ => rng.uniform(0.0, 2.0 * pi),
                        };
                        Vec3::new((2.0 * phi * a[0]) as Real, (2.0 * phi * a[1]) as Real, (2.0 * phi * a[2]) as Real)
                    })
                    .collect();
                v[100].y = Real::NAN;
                v[513].x = Real::INFINITY;
                let same = |a: Real, b: Real| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
                for b in backends() {
                    let mut q = vec![Quat::IDENTITY; v.len()];
                    b.rotvec_to_quat(&v, &mut q).unwrap();
                    for (v, q) in v.iter().zip(&q) {
                        let want = Rotation::from_rotvec_unchecked(*v).to_quat();
                        let (got, want) = (q.to_array(), want.to_array());
                        // |h|² of h = v/2 as the kernel sums it: within, or overflowing (or NaN).
                        let h = *v * 0.5;
                        let h2 = h.x * h.x + h.y * h.y + h.z * h.z;
                        let wide = WIDE as Real;
                        let (inside, huge) = (h2 <= wide * wide, h2.is_nan() || h2 > Real::MAX);
                        if inside || huge || b.backend() == Backend::Scalar {
                            assert!((0..4).all(|k| same(got[k], want[k])), "{:?} {v:?}: {got:?} {want:?}", b.backend());
                        } else {
                            let d = ang(q64(*q), q64(Quat::from_array(want)));
                            assert!(d <= $vs, "{:?} {v:?}: {d:e}", b.backend());
                        }
                    }
                }
            }

            /// A record's quaternion does not depend on its neighbours in the vector: half angles
            /// within and beyond the wide polynomials' interval (and a non-finite one) mixed in
            /// every position give each record the bits it gets alone.
            #[test]
            fn euler_to_quat_of_a_record_does_not_depend_on_its_neighbours() {
                let mut rng = Rng::new(0xE9);
                let pi = core::f64::consts::PI;
                let e: Vec<[Real; 3]> = (0..101)
                    .map(|i| {
                        let r = |rng: &mut Rng| {
                            let a = rng.uniform(-pi, pi);
                            (if i % 3 == 0 { 2.5 * a } else { a }) as Real
                        };
                        [r(&mut rng), r(&mut rng), r(&mut rng)]
                    })
                    .collect();
                let mut e = e;
                e[50][1] = Real::NAN;
                for c in [Convention::YAW_PITCH_ROLL, Convention::ALL[18]] {
                    for b in backends() {
                        let mut all = vec![[0.0 as Real; 4]; e.len()];
                        b.euler_to_quat(c, &e, &mut all).unwrap();
                        for (a, q) in e.iter().zip(&all) {
                            let mut one = [[0.0 as Real; 4]];
                            b.euler_to_quat(c, &[*a], &mut one).unwrap();
                            assert_eq!(one[0].map(Real::to_bits), q.map(Real::to_bits), "{c} {:?} {a:?}", b.backend());
                        }
                    }
                }
            }

            #[test]
            fn quat_to_euler_rebuilds_the_rotation_and_flags_gimbal_lock_as_to_euler() {
                let mut rng = Rng::new(0xE8);
                let (mut worst, mut worst_lock) = (0.0f64, 0usize);
                for c in Convention::ALL {
                    let e = euler_inputs(c, &mut rng, 300);
                    let r: Vec<Rotation> =
                        e.iter().map(|a| Rotation::from_euler(c, *a).unwrap()).collect();
                    for b in backends() {
                        let mut out = vec![Vec3::ZERO; r.len()];
                        let mut flags = vec![false; r.len()];
                        let n = b.quat_to_euler_with_flags(c, &r, &mut out, &mut flags).unwrap();
                        let mut flat = vec![0.0 as Real; 3 * r.len()];
                        assert_eq!(b.quat_to_euler(c, &r, &mut flat).unwrap(), n);
                        assert_eq!(n, flags.iter().filter(|f| **f).count());
                        worst_lock = worst_lock.max(n);
                        for i in 0..r.len() {
                            let s = r[i].to_euler(c);
                            assert_eq!(flags[i], s.gimbal_lock, "{c} {:?}", b.backend());
                            assert_eq!(&flat[3 * i..3 * i + 3], &out[i].to_array());
                            if s.gimbal_lock {
                                assert_eq!(out[i].z, 0.0);
                            }
                            let rebuilt = rot_core::f64::Rotation::from_euler(
                                c, out[i].to_array().map(|x| x as f64)).unwrap().to_quat();
                            worst = worst.max(ang(rebuilt, q64(r[i].to_quat())));
                        }
                    }
                }
                eprintln!("measured {}: quat_to_euler rebuild {worst:e} rad", stringify!($Real));
                assert!(worst <= $acc, "{worst:e}");
                assert!(worst_lock > 0);
            }

            #[test]
            fn products_and_rotations_match_glam() {
                let r = quats(131);
                let q = rq(&r);
                let p: Vec<Quat> = q.iter().rev().copied().collect();
                let mut rng = Rng::new(0x7E);
                let v: Vec<Vec3> = (0..q.len())
                    .map(|_| Vec3::from_array(rng.unit3().map(|c| (3.0 * c) as Real)))
                    .collect();
                for b in backends() {
                    let mut m = vec![Quat::IDENTITY; q.len()];
                    b.quat_mul(&q, &p, &mut m).unwrap();
                    let mut m1 = vec![Quat::IDENTITY; q.len()];
                    b.quat_mul_one_many(q[3], &p, &mut m1).unwrap();
                    let mut m2 = vec![Quat::IDENTITY; q.len()];
                    b.quat_mul_many_one(&q, p[5], &mut m2).unwrap();
                    let mut w = vec![Vec3::ZERO; q.len()];
                    b.rotate(&q, &v, &mut w).unwrap();
                    let mut w1 = vec![Vec3::ZERO; q.len()];
                    b.rotate_one(r[7], &v, &mut w1).unwrap();
                    let mut worst = 0.0f64;
                    for i in 0..q.len() {
                        for (got, want) in [(m[i], q[i] * p[i]), (m1[i], q[3] * p[i]), (m2[i], q[i] * p[5])] {
                            worst = worst.max(f64::from(rot_core::glam::$Vec4::from(got - want).abs().max_element()));
                        }
                        for (got, want) in [(w[i], q[i] * v[i]), (w1[i], q[7] * v[i])] {
                            worst = worst.max(f64::from((got - want).abs().max_element()) / 3.0);
                        }
                    }
                    assert!(worst <= $fma, "{worst:e} {:?}", b.backend());
                }
            }

            #[test]
            fn slerp_and_nlerp_equal_the_per_element_ones() {
                let r = quats(97);
                let s: Vec<Rotation> = r.iter().rev().copied().collect();
                let ts: Vec<Real> = (0..=40).map(|i| i as Real / 40.0)
                    .chain([-0.5, 1.5, Real::NAN]).collect();
                for b in backends() {
                    for &t in &[0.0, 0.3, 0.5, 0.77, 1.0, -0.25, 1.5] {
                        let mut o = vec![Rotation::IDENTITY; r.len()];
                        b.slerp(&r, &s, t, &mut o).unwrap();
                        let mut n = vec![Rotation::IDENTITY; r.len()];
                        b.nlerp(&r, &s, t, &mut n).unwrap();
                        for i in 0..r.len() {
                            // Bit for bit without FMA (see `exact`), else within rounding.
                            let want = r[i].slerp(s[i], t);
                            assert!(ang(q64(o[i].to_quat()), q64(want.to_quat())) <= $fma,
                                "{t} {:?}", b.backend());
                            if exact(b.backend()) {
                                assert_eq!(o[i], want, "{t} {:?}", b.backend());
                            }
                            assert!(unit_err(o[i].to_quat()) <= $unit);
                            assert_eq!(n[i], r[i].nlerp(s[i], t));
                        }
                    }
                    let mut o = vec![[0.0 as Real; 4]; ts.len()];
                    b.slerp_many_t(r[1], r[2], &ts, &mut o).unwrap();
                    for (t, o) in ts.iter().zip(&o) {
                        let want = r[1].slerp(r[2], *t).to_quat();
                        assert!(ang(q64(Quat::from_array(*o)), q64(want)) <= $fma);
                        if exact(b.backend()) {
                            assert_eq!(*o, want.to_array());
                        }
                    }
                }
            }

            #[test]
            fn rotation_vectors_and_axis_angle_round_trip_accurately() {
                let r = quats(401);
                let (mut worst, mut worst_scalar, mut worst_unit) = (0.0f64, 0.0f64, 0.0f64);
                for b in backends() {
                    let mut v = vec![Vec3::ZERO; r.len()];
                    b.quat_to_rotvec(&r, &mut v).unwrap();
                    let mut back = vec![Quat::IDENTITY; r.len()];
                    b.rotvec_to_quat(&v, &mut back).unwrap();
                    let mut aa = vec![[0.0 as Real; 4]; r.len()];
                    b.quat_to_axis_angle(&r, &mut aa).unwrap();
                    let axes: Vec<[Real; 3]> = aa.iter().map(|a| [a[0], a[1], a[2]]).collect();
                    let angles: Vec<Real> = aa.iter().map(|a| a[3]).collect();
                    let mut back2 = vec![Quat::IDENTITY; r.len()];
                    b.axis_angle_to_quat(&axes, &angles, &mut back2).unwrap();
                    for i in 0..r.len() {
                        let want = q64(r[i].to_quat());
                        // The f64 path on the f32 rotation vector, and the round trips.
                        let v64 = DVec3::new(v[i].x as f64, v[i].y as f64, v[i].z as f64);
                        let from64 = rot_core::f64::Rotation::from_rotvec(v64).unwrap().to_quat();
                        for got in [from64, q64(back[i]), q64(back2[i])] {
                            worst = worst.max(ang(got, want));
                        }
                        worst_unit = worst_unit.max(unit_err(back[i])).max(unit_err(back2[i]));
                        let sv = r[i].to_rotvec();
                        worst_scalar = worst_scalar.max(f64::from((sv - v[i]).abs().max_element()));
                        let (axis, angle) = r[i].to_axis_angle();
                        worst_scalar = worst_scalar.max(f64::from((angle - angles[i]).abs()));
                        worst_scalar = worst_scalar.max(f64::from((axis - Vec3::from_array(axes[i])).abs().max_element()));
                    }
                }
                eprintln!("measured {}: rotvec/axis-angle round trips {worst:e} rad (vs per-element {worst_scalar:e}), unit {worst_unit:e}", stringify!($Real));
                assert!(worst <= $acc, "{worst:e}");
                assert!(worst_scalar <= $vs, "{worst_scalar:e}");
                assert!(worst_unit <= $unit, "{worst_unit:e}");
            }

            #[test]
            fn normalize_equals_from_quat_and_counts_invalid_quaternions() {
                let mut rng = Rng::new(0x40);
                let mut q: Vec<[Real; 4]> = (0..101)
                    .map(|_| rng.ball_quat().map(|c| (c * 10f64.powf(rng.uniform(-20.0, 20.0))) as Real))
                    .collect();
                q[3] = [0.0; 4];
                q[10] = [Real::NAN, 0.0, 0.0, 1.0];
                q[20] = [Real::INFINITY, 0.0, 0.0, 1.0];
                q[30] = [0.0, 0.0, 0.0, 1.0];
                for b in backends() {
                    let mut out = vec![[0.0 as Real; 4]; q.len()];
                    assert_eq!(b.normalize(&q, &mut out).unwrap(), 3);
                    for (q, o) in q.iter().zip(&out) {
                        match Rotation::from_quat(Quat::from_array(*q)) {
                            Ok(r) => assert_eq!(r.to_xyzw(), *o, "{q:?} {:?}", b.backend()),
                            Err(_) => assert!(o.iter().all(|c| c.is_nan())),
                        }
                    }
                }
            }

            #[test]
            fn every_length_gives_the_same_records_wherever_they_sit() {
                let r = quats(40);
                for b in backends() {
                    let mut full = vec![[0.0 as Real; 3]; r.len()];
                    b.quat_to_euler(Convention::YAW_PITCH_ROLL, &r, &mut full).unwrap();
                    for start in 0..9 {
                        for len in 0..(r.len() - start) {
                            let mut part = vec![[0.0 as Real; 3]; len];
                            b.quat_to_euler(Convention::YAW_PITCH_ROLL, &r[start..start + len], &mut part)
                                .unwrap();
                            assert_eq!(&part[..], &full[start..start + len], "{:?}", b.backend());
                        }
                    }
                }
            }

            #[test]
            fn outputs_beyond_the_caches_are_streamed_with_the_same_values() {
                // ≥ 8 MiB of output: written with non-temporal stores (when 16-byte aligned).
                let n = (9 << 20) / (9 * core::mem::size_of::<Real>()) + 3;
                let r: Vec<Rotation> = quats(64).into_iter().cycle().take(n).collect();
                for b in backends() {
                    let mut m = vec![[0.0 as Real; 9]; n];
                    b.quat_to_mat3(&r, &mut m).unwrap();
                    let mut p = vec![Quat::IDENTITY; n];
                    b.quat_mul(&r, &r, &mut p).unwrap();
                    for i in (0..n).step_by(97).chain(n - 9..n) {
                        assert_eq!(&m[i], bytemuck_rows(&r[i].to_rows()), "{:?}", b.backend());
                        let want = r[i].to_quat() * r[i].to_quat();
                        let d = rot_core::glam::$Vec4::from(p[i] - want).abs().max_element();
                        assert!(f64::from(d) <= $fma);
                    }
                }
            }

            #[test]
            fn mismatched_lengths_are_errors_not_panics() {
                let q = [Quat::IDENTITY; 5];
                let mut m = [[0.0 as Real; 9]; 4];
                assert_eq!(
                    batch::quat_to_mat3(&q, &mut m),
                    Err(Error::LengthMismatch { expected: 5, found: 4 })
                );
                let flat = [0.0 as Real; 7];
                let mut out = [Quat::IDENTITY; 2];
                assert!(matches!(batch::normalize(&flat[..], &mut out), Err(Error::LengthMismatch { .. })));
                let mut v = [[0.0 as Real; 3]; 5];
                let mut flags = [false; 4];
                assert!(batch::quat_to_euler_with_flags(Convention::YAW_PITCH_ROLL, &q, &mut v, &mut flags).is_err());
                assert!(batch::rotate(&q, &[[0.0 as Real; 3]; 4], &mut v).is_err());
                assert!(batch::atan2(&[1.0], &[1.0, 2.0], &mut [0.0]).is_err());
                // Empty slices are fine.
                let mut none: [Quat; 0] = [];
                assert_eq!(batch::mat3_to_quat(&[] as &[Mat3], &mut none), Ok(()));
            }

            /// Random transforms: the adversarial rotations of [`quats`], translations from
            /// 1e-3 to 1e3 in size; and points up to 10 (one in 7 up to 1e4).
            fn transforms_and_points(n: usize) -> (Vec<RigidTransform>, Vec<Vec3>) {
                let mut rng = Rng::new(0x7F0);
                let r = quats(n);
                let t: Vec<RigidTransform> = r
                    .iter()
                    .map(|r| {
                        let s = 10f64.powf(rng.uniform(-3.0, 3.0));
                        let t = Vec3::from_array(rng.unit3().map(|c| (s * c) as Real));
                        RigidTransform::from_components(t, *r).unwrap()
                    })
                    .collect();
                let p = (0..n)
                    .map(|i| {
                        let s = if i % 7 == 3 { 1e4 } else { 10.0 * rng.unit() };
                        Vec3::from_array(rng.unit3().map(|c| (s * c) as Real))
                    })
                    .collect();
                (t, p)
            }

            fn t64(t: RigidTransform) -> rot_core::f64::RigidTransform {
                rot_core::f64::RigidTransform::from_pose_xyzw(t.to_pose_xyzw().map(|c| c as f64)).unwrap()
            }

            fn v64(v: Vec3) -> DVec3 {
                DVec3::new(v.x as f64, v.y as f64, v.z as f64)
            }

            /// `|got − want| / scale` for points.
            fn rel(got: Vec3, want: DVec3, scale: f64) -> f64 {
                (v64(got) - want).length() / scale
            }

            #[test]
            fn transform_points_equals_transform_point_in_every_layout() {
                let (t, p) = transforms_and_points(203);
                let poses: Vec<[Real; 7]> = t.iter().map(|t| t.to_pose_xyzw()).collect();
                let flat: Vec<Real> = poses.iter().flatten().copied().collect();
                let (mut worst, mut worst_one, mut worst_scalar) = (0.0f64, 0.0f64, 0.0f64);
                for b in backends() {
                    let mut a = vec![Vec3::ZERO; p.len()];
                    b.transform_points(&t, &p, &mut a).unwrap();
                    let mut c = vec![[0.0 as Real; 3]; p.len()];
                    b.transform_points(&poses, &p, &mut c).unwrap();
                    let flat_p: Vec<Real> = p.iter().flat_map(|p| p.to_array()).collect();
                    let mut d = vec![0.0 as Real; 3 * p.len()];
                    b.transform_points(&flat, &flat_p, &mut d).unwrap();
                    let mut one = vec![Vec3::ZERO; p.len()];
                    b.transform_points_one(t[5], &p, &mut one).unwrap();
                    let mut one_flat = vec![0.0 as Real; 3 * p.len()];
                    b.transform_points_one(t[5], &flat_p, &mut one_flat).unwrap();
                    for i in 0..p.len() {
                        // The same kernel on every layout: bit for bit.
                        assert_eq!(a[i].to_array(), c[i], "{:?}", b.backend());
                        assert_eq!(&d[3 * i..3 * i + 3], &c[i]);
                        assert_eq!(&one_flat[3 * i..3 * i + 3], &one[i].to_array());
                        for (k, got) in [(i, a[i]), (5, one[i])] {
                            let scale = f64::from(p[i].length() + t[k].translation().length());
                            let want = t64(t[k]).transform_point(v64(p[i]));
                            let e = rel(got, want, scale);
                            if k == i { worst = worst.max(e) } else { worst_one = worst_one.max(e) }
                            let scalar = t[k].transform_point(p[i]);
                            worst_scalar = worst_scalar.max(rel(got, v64(scalar), scale));
                        }
                    }
                }
                eprintln!("measured {}: transform_points {worst:e}, transform_points_one {worst_one:e} (relative to |p| + |t|; vs per-element {worst_scalar:e})", stringify!($Real));
                assert!(worst <= $pose_acc && worst_one <= $pose_acc, "{worst:e} {worst_one:e}");
                assert!(worst_scalar <= $pose_vs, "{worst_scalar:e}");
            }

            #[test]
            fn compose_equals_mul_in_every_layout() {
                let (t, _) = transforms_and_points(203);
                let u: Vec<RigidTransform> = t.iter().rev().copied().collect();
                let poses: Vec<[Real; 7]> = t.iter().map(|t| t.to_pose_xyzw()).collect();
                let flat_u: Vec<Real> = u.iter().flat_map(|t| t.to_pose_xyzw()).collect();
                let (mut worst_r, mut worst_t, mut worst_scalar, mut worst_unit) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
                for b in backends() {
                    let mut a = vec![RigidTransform::IDENTITY; t.len()];
                    b.compose(&t, &u, &mut a).unwrap();
                    let mut c = vec![[0.0 as Real; 7]; t.len()];
                    b.compose(&poses, &flat_u, &mut c).unwrap();
                    let mut d = vec![0.0 as Real; 7 * t.len()];
                    b.compose(&t, &flat_u, &mut d).unwrap();
                    let mut e = vec![RigidTransform::IDENTITY; t.len()];
                    b.compose(&poses, &flat_u, &mut e).unwrap();
                    for i in 0..t.len() {
                        assert_eq!(a[i].to_pose_xyzw(), c[i], "{:?}", b.backend());
                        assert_eq!(&d[7 * i..7 * i + 7], &c[i]);
                        assert_eq!(e[i], a[i]);
                        let want = t64(t[i]) * t64(u[i]);
                        let (wt, wr) = want.to_components();
                        let (gt, gr) = a[i].to_components();
                        let scale = f64::from(t[i].translation().length() + u[i].translation().length());
                        worst_r = worst_r.max(ang(q64(gr.to_quat()), wr.to_quat()));
                        worst_t = worst_t.max(rel(gt, wt, scale));
                        worst_unit = worst_unit.max(unit_err(gr.to_quat()));
                        let (st, sr) = (t[i] * u[i]).to_components();
                        worst_scalar = worst_scalar
                            .max(ang(q64(gr.to_quat()), q64(sr.to_quat())))
                            .max(rel(gt, v64(st), scale));
                    }
                }
                eprintln!("measured {}: compose {worst_r:e} rad, translation {worst_t:e} (relative to |t_a| + |t_b|; vs per-element {worst_scalar:e}), unit {worst_unit:e}", stringify!($Real));
                assert!(worst_r <= $acc && worst_t <= $pose_acc, "{worst_r:e} {worst_t:e}");
                assert!(worst_scalar <= $pose_vs, "{worst_scalar:e}");
                assert!(worst_unit <= $unit, "{worst_unit:e}");
            }

            #[test]
            fn transform_records_do_not_depend_on_where_they_sit() {
                let (t, p) = transforms_and_points(90);
                for b in backends() {
                    let mut full = vec![Vec3::ZERO; t.len()];
                    b.transform_points(&t, &p, &mut full).unwrap();
                    let mut full_c = vec![[0.0 as Real; 7]; t.len()];
                    b.compose(&t, &t, &mut full_c).unwrap();
                    for start in [0, 1, 5, 31, 33] {
                        for len in [0, 1, 7, 15, 16, 17, 33, 40, 57] {
                            let r = start..start + len;
                            let mut part = vec![Vec3::ZERO; len];
                            b.transform_points(&t[r.clone()], &p[r.clone()], &mut part).unwrap();
                            assert_eq!(&part[..], &full[r.clone()], "{:?}", b.backend());
                            let mut part_c = vec![RigidTransform::IDENTITY; len];
                            b.compose(&t[r.clone()], &t[r.clone()], &mut part_c).unwrap();
                            for (got, want) in part_c.iter().zip(&full_c[r]) {
                                assert_eq!(got.to_pose_xyzw(), *want);
                            }
                        }
                    }
                }
            }

            #[test]
            fn transform_lengths_that_do_not_fit_are_errors() {
                let t = [RigidTransform::IDENTITY; 3];
                let p = [Vec3::X; 3];
                let mut out = [Vec3::ZERO; 3];
                let mismatch = |expected, found| Err(Error::LengthMismatch { expected, found });
                assert_eq!(batch::transform_points(&t, &p[..2], &mut out), mismatch(3, 2));
                assert_eq!(batch::transform_points(&t, &p, &mut out[..1]), mismatch(3, 1));
                // Flat poses: 7 values each; flat points: 3 each.
                let flat = [0.0 as Real; 13];
                assert_eq!(batch::transform_points(&flat[..], &p[..1], &mut out[..1]), mismatch(7, 13));
                assert_eq!(batch::transform_points(&flat[..7], &[0.0 as Real; 4][..], &mut out[..1]), mismatch(3, 4));
                assert_eq!(batch::transform_points_one(t[0], &p, &mut out[..2]), mismatch(3, 2));
                let mut poses = [[0.0 as Real; 7]; 2];
                assert_eq!(batch::compose(&t, &t[..2], &mut poses), mismatch(3, 2));
                assert_eq!(batch::compose(&t[..2], &t[..2], &mut poses[..1]), mismatch(2, 1));
                assert_eq!(batch::compose(&flat[..], &t[..1], &mut poses[..1]), mismatch(7, 13));
                // Empty slices are fine.
                let mut none: [RigidTransform; 0] = [];
                assert_eq!(batch::compose(&[] as &[Real], &none.clone(), &mut none), Ok(()));
            }

            #[test]
            fn the_best_backend_is_available() {
                assert!(Backend::best().is_available());
                assert!(Backend::Scalar.is_available());
                #[cfg(target_arch = "x86_64")]
                assert!(Backend::Sse2.is_available());
            }
        }
    };
}

batch_suite!(single, f32, f32, Quat, Vec3, Vec4, Mat3,
    accuracy: 1e-6, unit: 3e-7, vs_scalar: 1e-6, fma: 1e-6, pose_acc: 5e-7, pose_vs: 6e-7);
batch_suite!(double, f64, f64, DQuat, DVec3, DVec4, DMat3,
    accuracy: 1e-13, unit: 1e-15, vs_scalar: 1e-13, fma: 1e-15, pose_acc: 1e-15, pose_vs: 1e-15);

/// `Rotation::to_matrix` (f32: glam's 4-lane vectors) against the scalar backend's lane code
/// (`f32` lanes of one) on 4 194 304 quaternions: random unit ones, ones off unit by up to
/// 1e-3, ones with tiny or huge components, and random bit patterns (NaN, infinities and
/// subnormals included). Bit for bit, every entry (any NaN matches any NaN).
#[test]
fn f32_to_matrix_is_the_lane_formula_bit_for_bit_on_four_million_inputs() {
    use rot_core::batch::{Backend, Batch};
    use rot_core::glam::{Mat3, Quat};
    use rot_core::Rotation;
    let mut rng = Rng::new(0x4D33);
    let n = 1 << 22;
    let q: Vec<Quat> = (0..n)
        .map(|i| {
            let c = match i % 4 {
                0 => rng.quat().map(|c| c as f32),
                1 => {
                    let s = 1.0 + 1e-3 * rng.sym();
                    rng.quat().map(|c| (c * s) as f32)
                }
                2 => {
                    let e = 10f64.powf(rng.uniform(-30.0, 18.0));
                    let mut q = rng.quat().map(|c| (c * e) as f32);
                    q[(rng.next_u64() % 4) as usize] = rng.sym() as f32;
                    q
                }
                _ => [0; 4].map(|_| f32::from_bits(rng.next_u64() as u32)),
            };
            Quat::from_array(c)
        })
        .collect();
    let b = Batch::with_backend(Backend::Scalar).unwrap();
    let mut lanes = vec![Mat3::ZERO; n];
    b.quat_to_mat3(&q, &mut lanes).unwrap();
    let mut mismatches = 0usize;
    for (q, m) in q.iter().zip(&lanes) {
        let a = Rotation::from_quat_unchecked(*q)
            .to_matrix()
            .to_cols_array();
        let same = |(x, y): (&f32, f32)| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan());
        if !a.iter().zip(m.to_cols_array()).all(same) {
            mismatches += 1;
        }
    }
    assert_eq!(mismatches, 0, "of {n}");
}
