//! `Rotation::align_vectors` (Wahba's problem) and `Rotation::from_gravity_and_field` (TRIAD):
//! scipy's documented examples, the special cases, every typed error, proptest invariants,
//! the measured error near degeneracy against `ε·σ₁/(σ₂+σ₃)`, and the attitude from gravity and
//! a field in any world axes against the analytic one. Both precisions from one macro.

mod common;

use common::Rng;
use proptest::prelude::*;
use rot_core::glam::{DMat3, DVec3};

/// The singular values of `m`, largest first, the last carrying the sign of `det m` (the
/// signed singular values of Wahba's problem), by one-sided Jacobi (Hestenes), which keeps the
/// small ones to high relative accuracy.
fn signed_singular_values(m: DMat3) -> [f64; 3] {
    let mut c = [m.x_axis, m.y_axis, m.z_axis];
    for _ in 0..60 {
        let mut rotated = false;
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let (alpha, beta, gamma) =
                (c[i].length_squared(), c[j].length_squared(), c[i].dot(c[j]));
            if gamma == 0.0 || gamma.abs() <= 1e-17 * (alpha * beta).sqrt() {
                continue;
            }
            rotated = true;
            let zeta = (beta - alpha) / (2.0 * gamma);
            let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
            let cs = 1.0 / (1.0 + t * t).sqrt();
            let sn = cs * t;
            let (ci, cj) = (c[i], c[j]);
            c[i] = ci * cs - cj * sn;
            c[j] = ci * sn + cj * cs;
        }
        if !rotated {
            break;
        }
    }
    let mut s = c.map(|v| v.length());
    s.sort_by(|x, y| y.total_cmp(x));
    if m.determinant() < 0.0 {
        s[2] = -s[2];
    }
    s
}

/// `B = Σ wᵢ aᵢ bᵢᵀ` in f64.
fn profile(a: &[DVec3], b: &[DVec3], w: &[f64]) -> DMat3 {
    let mut m = DMat3::ZERO;
    for i in 0..a.len() {
        let u = a[i] * w[i];
        m += DMat3::from_cols(u * b[i].x, u * b[i].y, u * b[i].z);
    }
    m
}

/// `σ₁/(σ₂+σ₃)` of the attitude profile matrix of a set.
fn conditioning(a: &[DVec3], b: &[DVec3], w: &[f64]) -> f64 {
    let s = signed_singular_values(profile(a, b, w));
    s[0] / (s[1] + s[2])
}

fn random_unit(rng: &mut Rng) -> DVec3 {
    loop {
        let v = DVec3::new(rng.sym(), rng.sym(), rng.sym());
        let l = v.length();
        if l > 0.1 && l <= 1.0 {
            return v / l;
        }
    }
}

macro_rules! align_tests {
    ($name:ident, $p:path, $real:ty, eps: $eps:expr) => {
        mod $name {
            use super::*;
            use p::{Mat3, Quat, Rotation, Vec3};
            use rot_core::{Axes, Error};
            use $p as p;
            type Real = $real;
            /// The machine epsilon of this precision, as f64.
            const EPS: f64 = $eps;
            const INF: Real = Real::INFINITY;

            /// The angle between two rotations, measured in f64.
            fn ang(a: Rotation, b: Rotation) -> f64 {
                f64r(a).angle_to(f64r(b))
            }
            fn f64r(r: Rotation) -> rot_core::f64::Rotation {
                let [x, y, z, w] = r.to_xyzw();
                rot_core::f64::Rotation::from_xyzw(x as f64, y as f64, z as f64, w as f64)
                    .unwrap()
            }
            fn v(x: f64, y: f64, z: f64) -> Vec3 {
                Vec3::new(x as Real, y as Real, z as Real)
            }
            fn d(u: Vec3) -> DVec3 {
                DVec3::new(u.x as f64, u.y as f64, u.z as f64)
            }
            fn rot(q: [f64; 4]) -> Rotation {
                Rotation::from_xyzw(q[0] as Real, q[1] as Real, q[2] as Real, q[3] as Real)
                    .unwrap()
            }
            fn align(a: &[Vec3], b: &[Vec3], w: Option<&[Real]>) -> p::Alignment {
                Rotation::align_vectors(a, b, w).unwrap()
            }
            /// Row-major entries of a matrix, as f64.
            fn rows(m: Mat3) -> [f64; 9] {
                let c = m.to_cols_array();
                [c[0], c[3], c[6], c[1], c[4], c[7], c[2], c[5], c[8]].map(|x| x as f64)
            }
            fn close9(got: [f64; 9], want: [f64; 9], tol: f64) -> bool {
                got.iter().zip(want).all(|(g, w)| (g - w).abs() <= tol)
            }

            #[test]
            fn scipy_docstring_example_noisy_pairs() {
                let a = [v(0., 1., 0.), v(0., 1., 1.), v(0., 1., 1.)];
                let b = [v(1., 0., 0.), v(1., 1.1, 0.), v(1., 0.9, 0.)];
                let fit = align(&a, &b, None);
                let m = rows(fit.rotation.to_matrix());
                assert!(close9(m, [0., 0., 1., 1., 0., 0., 0., 1., 0.], 16.0 * EPS), "{m:?}");
                let want = 0.141421356237308;
                assert!((fit.rssd as f64 - want).abs() <= 64.0 * EPS, "{}", fit.rssd);
                let s = rows(fit.sensitivity.unwrap());
                assert!(close9(s, [0.2, 0., 0., 0., 1.5, 1., 0., 1., 1.], 64.0 * EPS), "{s:?}");
            }

            #[test]
            fn scipy_docstring_example_single_pair() {
                let fit = align(&[Vec3::X], &[Vec3::Y], None);
                let m = rows(fit.rotation.to_matrix());
                assert!(close9(m, [0., 1., 0., -1., 0., 0., 0., 0., 1.], 4.0 * EPS), "{m:?}");
                assert_eq!(fit.sensitivity, None);
                // rssd = |a − R b| with the lengths as given.
                let fit = align(&[Vec3::X], &[2.0 * Vec3::Y], Some(&[4.0]));
                assert!((fit.rssd as f64 - 2.0).abs() <= 8.0 * EPS, "{}", fit.rssd);
            }

            #[test]
            fn scipy_docstring_examples_infinite_weight() {
                let want = [0., 0., 1., 1., 0., 0., 0., 1., 0.];
                let a = [v(0., 1., 0.), v(0., 1., 1.)];
                let fit = align(&a, &[v(1., 0., 0.), v(1., 1., 0.)], Some(&[INF, 1.0]));
                assert!(close9(rows(fit.rotation.to_matrix()), want, 8.0 * EPS));
                assert!(fit.rssd as f64 <= 8.0 * EPS && fit.sensitivity.is_none());
                // The secondary pair best-fit about the primary one: it is off by 1.
                let fit = align(&a, &[v(1., 0., 0.), v(1., 2., 0.)], Some(&[INF, 1.0]));
                assert!(close9(rows(fit.rotation.to_matrix()), want, 8.0 * EPS));
                assert!((fit.rssd as f64 - 1.0).abs() <= 8.0 * EPS, "{}", fit.rssd);
            }

            #[test]
            fn infinite_weight_aligns_its_pair_exactly_whatever_the_others() {
                let mut rng = Rng::new(7);
                for _ in 0..200 {
                    let n = 2 + (rng.next_u64() % 6) as usize;
                    let a: Vec<Vec3> =
                        (0..n).map(|_| v(rng.sym(), rng.sym(), rng.sym()) * 3.0).collect();
                    let b: Vec<Vec3> =
                        (0..n).map(|_| v(rng.sym(), rng.sym(), rng.sym()) * 3.0).collect();
                    let k = (rng.next_u64() % n as u64) as usize;
                    let mut w: Vec<Real> = (0..n).map(|_| rng.uniform(0.1, 2.0) as Real).collect();
                    w[k] = INF;
                    let fit = align(&a, &b, Some(&w));
                    let got = (fit.rotation * b[k].normalize()).normalize();
                    let err = d(got - a[k].normalize()).length();
                    assert!(err <= 8.0 * EPS, "{err}");
                }
            }

            #[test]
            fn huge_and_tiny_vectors_and_weights_give_the_same_rotation() {
                // Lengths act as weights only relatively: scaling every a, every b or every
                // weight by a constant leaves the rotation, and nothing overflows.
                let mut rng = Rng::new(23);
                let big = (Real::MAX as f64).sqrt() * 64.0;
                let small = (Real::MIN_POSITIVE as f64) * 1e3;
                let mut worst: f64 = 0.0;
                for k in 0..200 {
                    let n = 1 + k % 6;
                    let (_, a, b, w) = exact_set(&mut rng, n);
                    let mut w = w;
                    if k % 3 == 0 && n > 1 {
                        w[0] = INF;
                    }
                    let Ok(plain) = Rotation::align_vectors(&a, &b, Some(&w)) else {
                        continue;
                    };
                    for (sa, sb, sw) in [(big, small, 1.0), (small, big, big), (big, big, small)] {
                        let a2: Vec<Vec3> = a.iter().map(|&u| u * sa as Real).collect();
                        let b2: Vec<Vec3> = b.iter().map(|&u| u * sb as Real).collect();
                        let w2: Vec<Real> = w.iter().map(|&x| x * sw as Real).collect();
                        let fit = align(&a2, &b2, Some(&w2));
                        let (da, db): (Vec<DVec3>, Vec<DVec3>) =
                            (a.iter().map(|&u| d(u)).collect(), b.iter().map(|&u| d(u)).collect());
                        let wf: Vec<f64> = w.iter().map(|&x| if x.is_finite() { x as f64 } else { 1e3 }).collect();
                        let cond = if n == 1 { 1.0 } else { conditioning(&da, &db, &wf).max(1.0) };
                        worst = worst.max(ang(fit.rotation, plain.rotation) / (EPS * cond));
                        assert!(fit.rssd.is_finite() && fit.rssd >= 0.0);
                        if sa == sb {
                            // Both sets scaled alike: the rssd scales with them (and √w).
                            let want = plain.rssd as f64 * sa * sw.sqrt();
                            let scale = sa * sw.sqrt() * b.iter().map(|u| u.length() as f64).sum::<f64>();
                            assert!((fit.rssd as f64 - want).abs() <= 16.0 * EPS * scale, "{} {want}", fit.rssd);
                        }
                    }
                }
                println!("{}: scaled sets, worst change {worst:.2} ε·cond", stringify!($name));
                assert!(worst <= 8.0, "{worst}"); // measured 3.53 (f32), 3.58 (f64)
            }

            #[test]
            fn huge_inputs_give_a_zero_or_infinite_rssd_never_nan() {
                // A zero residual of huge vectors and weights is 0; one whose true value
                // overflows is +∞.
                let h = Real::MAX / 2.0;
                let big = Vec3::splat(h);
                let fit = align(&[big], &[big], Some(&[h]));
                assert_eq!(fit.rssd, 0.0);
                let fit = align(&[big, big.cross(Vec3::X)], &[big, big.cross(Vec3::X)], Some(&[h, h]));
                assert_eq!(fit.rssd, 0.0);
                let fit = align(&[h * Vec3::X], &[0.5 * h * Vec3::X], Some(&[h]));
                assert_eq!(fit.rssd, INF);
                // Finite though the factors are huge and tiny: √w·|a − R b| = 1e-3·√w·h.
                let w = Real::MIN_POSITIVE;
                let fit = align(&[h * Vec3::X], &[(1.0 - 1e-3) * h * Vec3::Y], Some(&[w]));
                let want = 1e-3 * (w as f64).sqrt() * h as f64;
                assert!((fit.rssd as f64 - want).abs() <= 1e4 * EPS * want, "{} {want}", fit.rssd);
            }

            #[test]
            fn large_vectors_of_a_and_b_in_different_pairs_are_not_degenerate() {
                // aᵢ = sᵢ R eᵢ, bᵢ = eᵢ / sᵢ: B = R whatever the sᵢ, but divided by the largest
                // components of a and of b it is tiny (its cube underflows).
                let k = (if EPS > 1e-10 { 1e10 } else { 1e100 }) as Real;
                let truth = Rotation::from_rotation_z(0.7) * Rotation::from_rotation_x(-0.4);
                let e = [Vec3::X, Vec3::Y, Vec3::Z];
                let sc = [k, 1.0, 1.0 / k];
                let a: Vec<Vec3> = (0..3).map(|i| truth * e[i] * sc[i]).collect();
                let b: Vec<Vec3> = (0..3).map(|i| e[i] / sc[i]).collect();
                let a1: Vec<Vec3> = e.iter().map(|&u| truth * u).collect();
                let (fit, unit) = (align(&a, &b, None), align(&a1, &e, None));
                assert!(ang(fit.rotation, truth) <= 8.0 * EPS, "{}", ang(fit.rotation, truth));
                let (sf, su) = (rows(fit.sensitivity.unwrap()), rows(unit.sensitivity.unwrap()));
                assert!(close9(sf, su, 64.0 * EPS), "{sf:?} {su:?}");
                // Tiny vectors: the sensitivity overflows to +∞ where it is not zero, never NaN.
                let tiny: Vec<Vec3> = e.iter().map(|&u| u * Real::MIN_POSITIVE).collect();
                let fit = align(&tiny, &tiny, None);
                assert!(rows(fit.sensitivity.unwrap()).iter().all(|x| !x.is_nan()));
                // Near-subnormal and widely scaled (a set a fuzzer found).
                let a = [v(2.41e-35, 0.0, 1.0), v(0.0, -1.0, 0.0)];
                let b = [v(7.35e-40, -0.0, 9.17e-41), v(-0.0, 2.68e-43, 0.0)];
                let fit = align(&a, &b, None);
                assert!(rows(fit.sensitivity.unwrap()).iter().all(|x| !x.is_nan()));
            }

            #[test]
            fn one_pair_is_the_smallest_rotation() {
                let mut rng = Rng::new(3);
                for _ in 0..500 {
                    let a = v(rng.sym(), rng.sym(), rng.sym());
                    let b = v(rng.sym(), rng.sym(), rng.sym()) * 5.0;
                    let fit = align(&[a], &[b], None);
                    let arc = Rotation::from_rotation_arc(b, a).unwrap();
                    assert!(ang(fit.rotation, arc) <= 16.0 * EPS, "{}", ang(fit.rotation, arc));
                }
            }

            #[test]
            fn antiparallel_single_pair_turns_half_about_scipys_axis() {
                // |a_y| is the smallest component: the axis is e_y × â.
                let a = v(0.3, -0.1, 0.9);
                let fit = align(&[a], &[-2.0 * a], None);
                let axis = Vec3::Y.cross(a).normalize();
                let want = Rotation::from_quat(Quat::from_xyzw(axis.x, axis.y, axis.z, 0.0)).unwrap();
                assert!(ang(fit.rotation, want) <= 4.0 * EPS);
                assert!(d(fit.rotation * (-a) - a).length() <= 8.0 * EPS);
                // Ties go to the first axis: Z onto −Z turns about e_x × z = −y.
                let fit = align(&[Vec3::Z], &[-Vec3::Z], None);
                let want = Rotation::from_quat(Quat::from_xyzw(0.0, -1.0, 0.0, 0.0)).unwrap();
                assert!(ang(fit.rotation, want) <= 4.0 * EPS);
            }

            #[test]
            fn errors_are_typed() {
                let (x, y, z) = (Vec3::X, Vec3::Y, Vec3::Z);
                let e = |a: &[Vec3], b: &[Vec3], w: Option<&[Real]>| {
                    Rotation::align_vectors(a, b, w).unwrap_err()
                };
                assert_eq!(
                    e(&[x, y], &[x], None),
                    Error::LengthMismatch { expected: 2, found: 1 }
                );
                assert_eq!(
                    e(&[x, y], &[x, y], Some(&[1.0])),
                    Error::LengthMismatch { expected: 2, found: 1 }
                );
                assert_eq!(e(&[x], &[x], Some(&[1.0, 2.0])), Error::LengthMismatch { expected: 1, found: 2 });
                assert!(matches!(e(&[], &[], None), Error::Degenerate { .. }));
                assert_eq!(e(&[v(f64::NAN, 0., 0.), y], &[x, y], None), Error::NonFinite);
                assert_eq!(e(&[x, y], &[x, v(0., f64::INFINITY, 0.)], None), Error::NonFinite);
                assert_eq!(e(&[x, y], &[x, y], Some(&[1.0, Real::NAN])), Error::NonFinite);
                assert!(matches!(e(&[x, y], &[x, y], Some(&[1.0, -1.0])), Error::OutOfRange { .. }));
                assert!(matches!(e(&[x, y], &[x, y], Some(&[1.0, -INF])), Error::OutOfRange { .. }));
                assert!(matches!(e(&[x, y, z], &[x, y, z], Some(&[INF, 1.0, INF])), Error::OutOfRange { .. }));
                assert_eq!(e(&[Vec3::ZERO], &[x], None), Error::ZeroNorm);
                assert_eq!(e(&[x], &[Vec3::ZERO], Some(&[0.0])), Error::ZeroNorm);
                assert_eq!(e(&[x, y], &[Vec3::ZERO, y], Some(&[INF, 1.0])), Error::ZeroNorm);
                // Degenerate: zero weights, zero vectors, collinear pairs.
                assert!(matches!(e(&[x, y], &[x, y], Some(&[0.0, 0.0])), Error::Degenerate { .. }));
                assert!(matches!(e(&[x, y], &[x, y], Some(&[INF, 0.0])), Error::Degenerate { .. }));
                assert!(matches!(e(&[x, y], &[Vec3::ZERO, Vec3::ZERO], None), Error::Degenerate { .. }));
                assert!(matches!(e(&[x, 2.0 * x], &[y, 2.0 * y], None), Error::Degenerate { .. }));
                assert!(matches!(e(&[x, -x], &[y, -y], None), Error::Degenerate { .. }));
                assert!(matches!(e(&[x, 2.0 * x], &[y, 3.0 * y], Some(&[INF, 1.0])), Error::Degenerate { .. }));
                assert!(matches!(e(&[x, y], &[y, Vec3::ZERO], Some(&[INF, 1.0])), Error::Degenerate { .. }));
                // The errors print.
                assert!(e(&[x, 2.0 * x], &[y, 2.0 * y], None).to_string().starts_with("degenerate input"));
            }

            #[test]
            fn collinear_sets_are_degenerate_to_rounding() {
                // Pairs along one line each, with lengths that round: the profile matrix is
                // rank one to rounding, and the rotation about the line is free.
                let mut rng = Rng::new(11);
                for _ in 0..2000 {
                    let (ua, ub) = (random_unit(&mut rng), random_unit(&mut rng));
                    let n = 2 + (rng.next_u64() % 9) as usize;
                    let mut a = Vec::new();
                    let mut b = Vec::new();
                    let mut w = Vec::new();
                    for _ in 0..n {
                        let s = rng.uniform(0.2, 3.0);
                        a.push(v(ua.x * s, ua.y * s, ua.z * s));
                        let t = rng.uniform(0.2, 3.0);
                        b.push(v(ub.x * t, ub.y * t, ub.z * t));
                        w.push(rng.uniform(0.1, 2.0) as Real);
                    }
                    let r = Rotation::align_vectors(&a, &b, Some(&w));
                    assert!(matches!(r, Err(Error::Degenerate { .. })), "{r:?}");
                    w[0] = INF;
                    let r = Rotation::align_vectors(&a, &b, Some(&w));
                    assert!(matches!(r, Err(Error::Degenerate { .. })), "{r:?}");
                }
            }

            /// A random set of `n` unit-ish vectors `b`, `a = R b` exactly in f64 then rounded.
            fn exact_set(rng: &mut Rng, n: usize) -> (Rotation, Vec<Vec3>, Vec<Vec3>, Vec<Real>) {
                let q = rng.quat();
                let truth = rot_core::f64::Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap();
                let mut a = Vec::new();
                let mut b = Vec::new();
                let mut w = Vec::new();
                for _ in 0..n {
                    let u = DVec3::new(rng.sym(), rng.sym(), rng.sym()) * 2.0;
                    let bu = v(u.x, u.y, u.z);
                    let au = truth * d(bu);
                    b.push(bu);
                    a.push(v(au.x, au.y, au.z));
                    w.push(rng.uniform(0.1, 3.0) as Real);
                }
                (rot(q), a, b, w)
            }

            #[test]
            fn exact_sets_are_recovered_within_the_conditioning_bound() {
                // Worst error / (ε·σ₁/(σ₂+σ₃)) over random exact sets, with and without weights.
                let mut rng = Rng::new(5);
                let mut worst: f64 = 0.0;
                for k in 0..3000 {
                    let n = 2 + k % 12;
                    let (truth, a, b, w) = exact_set(&mut rng, n);
                    let weights = if k % 2 == 0 { None } else { Some(&w[..]) };
                    let fit = align(&a, &b, weights);
                    let (da, db): (Vec<DVec3>, Vec<DVec3>) =
                        (a.iter().map(|&u| d(u)).collect(), b.iter().map(|&u| d(u)).collect());
                    let wd: Vec<f64> = match weights {
                        None => vec![1.0; n],
                        Some(w) => w.iter().map(|&x| x as f64).collect(),
                    };
                    let ratio = ang(fit.rotation, truth) / (EPS * conditioning(&da, &db, &wd));
                    worst = worst.max(ratio);
                }
                println!("{}: exact sets, worst error / (ε·σ₁/(σ₂+σ₃)) = {worst:.3}", stringify!($name));
                assert!(worst <= BOUND_WELL, "{worst}");
            }

            #[test]
            fn near_degenerate_sets_meet_the_conditioning_bound() {
                // Adversarial sets with known conditioning: three orthogonal directions (a
                // random frame) weighted (1, t, t·s) with s ∈ {0, 1}, so σ = (1, t, t·s); and
                // pairs bunched within t of one line. Measured: error / (ε·σ₁/(σ₂+σ₃)).
                let mut rng = Rng::new(13);
                let mut worst: f64 = 0.0;
                for k in 0..4000 {
                    let t = (10.0 as f64).powf(-rng.uniform(1.0, if EPS > 1e-10 { 5.0 } else { 12.0 }));
                    let q = rng.quat();
                    let truth = rot_core::f64::Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap();
                    let f = rot_core::f64::Rotation::from_xyzw(rng.sym(), rng.sym(), rng.sym(), rng.sym()).unwrap();
                    let (mut a, mut b, mut w) = (Vec::new(), Vec::new(), Vec::new());
                    if k % 2 == 0 {
                        let s = if k % 4 == 0 { 0.0 } else { 1.0 };
                        for (e, wt) in [(DVec3::X, 1.0), (DVec3::Y, t), (DVec3::Z, t * s)] {
                            let bu = f * e;
                            b.push(v(bu.x, bu.y, bu.z));
                            w.push(wt);
                        }
                    } else {
                        let axis = random_unit(&mut rng);
                        for _ in 0..(3 + k % 8) {
                            let bu = axis + random_unit(&mut rng) * t;
                            b.push(v(bu.x, bu.y, bu.z));
                            w.push(1.0);
                        }
                    }
                    for bu in &b {
                        let au = truth * d(*bu);
                        a.push(v(au.x, au.y, au.z));
                    }
                    let wr: Vec<Real> = w.iter().map(|&x| x as Real).collect();
                    let wd: Vec<f64> = wr.iter().map(|&x| x as f64).collect();
                    let (da, db): (Vec<DVec3>, Vec<DVec3>) =
                        (a.iter().map(|&u| d(u)).collect(), b.iter().map(|&u| d(u)).collect());
                    let cond = conditioning(&da, &db, &wd);
                    match Rotation::align_vectors(&a, &b, Some(&wr)) {
                        Ok(fit) => {
                            let ratio = ang(fit.rotation, rot(q)) / (EPS * cond);
                            worst = worst.max(ratio);
                        }
                        Err(Error::Degenerate { .. }) => {
                            // Refused only where the rotation is lost anyway.
                            assert!(EPS * cond > 1e-3, "refused at σ₁/(σ₂+σ₃) = {cond:e}");
                        }
                        Err(e) => panic!("{e}"),
                    }
                }
                println!("{}: near-degenerate sets, worst error / (ε·σ₁/(σ₂+σ₃)) = {worst:.3}", stringify!($name));
                assert!(worst <= BOUND_NEAR, "{worst}");
            }

            prop_compose! {
                fn rotation()(x in -1.0..1.0f64, y in -1.0..1.0f64, z in -1.0..1.0f64,
                              w in -1.0..1.0f64) -> Rotation {
                    Rotation::from_xyzw(x as Real, y as Real, z as Real, w as Real)
                        .unwrap_or(Rotation::IDENTITY)
                }
            }
            prop_compose! {
                fn vectors(n: std::ops::Range<usize>)(vs in prop::collection::vec(
                        (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64), n)) -> Vec<Vec3> {
                    vs.into_iter().map(|(x, y, z)| v(x, y, z)).collect()
                }
            }

            proptest! {
                #[test]
                fn exact_set_gives_back_its_rotation(r in rotation(), b in vectors(3..12)) {
                    let a: Vec<Vec3> = b.iter().map(|&u| r * u).collect();
                    let (da, db): (Vec<DVec3>, Vec<DVec3>) =
                        (a.iter().map(|&u| d(u)).collect(), b.iter().map(|&u| d(u)).collect());
                    let cond = conditioning(&da, &db, &vec![1.0; a.len()]);
                    prop_assume!(cond < 1e3);
                    let fit = align(&a, &b, None);
                    // a = R b is exact only to the rounding of R * b: the same bound as the sweep above.
                    prop_assert!(ang(fit.rotation, r) <= BOUND_WELL * EPS * cond,
                        "{} (cond {cond})", ang(fit.rotation, r));
                }

                #[test]
                fn scaling_the_weights_leaves_the_rotation(a in vectors(3..8), b0 in vectors(8..9),
                        k in -20i32..20) {
                    let b = &b0[..a.len()];
                    let w: Vec<Real> = (0..a.len()).map(|i| 0.5 + i as Real).collect();
                    let (da, db): (Vec<DVec3>, Vec<DVec3>) =
                        (a.iter().map(|&u| d(u)).collect(), b.iter().map(|&u| d(u)).collect());
                    let cond = conditioning(&da, &db, &w.iter().map(|&x| x as f64).collect::<Vec<_>>());
                    prop_assume!(cond < 1e3);
                    let s = (2.0 as Real).powi(k) * 1.3;
                    let ws: Vec<Real> = w.iter().map(|&x| x * s).collect();
                    let (one, scaled) = (align(&a, b, Some(&w)), align(&a, b, Some(&ws)));
                    prop_assert!(ang(one.rotation, scaled.rotation) <= 2.0 * BOUND_WELL * EPS * cond);
                    let rs = (one.rssd * s.sqrt()) as f64;
                    prop_assert!((scaled.rssd as f64 - rs).abs() <= 64.0 * EPS * (rs + 1.0));
                }

                #[test]
                fn the_order_of_the_pairs_does_not_matter(a in vectors(3..8), b0 in vectors(8..9),
                        shift in 1usize..7) {
                    let b = &b0[..a.len()];
                    let (da, db): (Vec<DVec3>, Vec<DVec3>) =
                        (a.iter().map(|&u| d(u)).collect(), b.iter().map(|&u| d(u)).collect());
                    let cond = conditioning(&da, &db, &vec![1.0; a.len()]);
                    prop_assume!(cond < 1e3);
                    let (mut ar, mut br) = (a.clone(), b.to_vec());
                    ar.rotate_left(shift % a.len());
                    br.rotate_left(shift % a.len());
                    ar.reverse();
                    br.reverse();
                    let (one, other) = (align(&a, b, None), align(&ar, &br, None));
                    prop_assert!(ang(one.rotation, other.rotation) <= 2.0 * BOUND_WELL * EPS * cond);
                    prop_assert!((one.rssd - other.rssd).abs() as f64 <= 64.0 * EPS * (one.rssd as f64 + 1.0));
                }

                #[test]
                fn extreme_inputs_give_no_nan(raw in prop::collection::vec(
                        (any::<u32>(), 0.0..1.0f64), 18), n in 1usize..4, w in 0usize..4,
                        inf in 0usize..6) {
                    // Components of every magnitude the precision has (and zeros).
                    let c: Vec<Real> = raw.iter().map(|&(bits, e)| {
                        let m = (bits % 2001) as f64 / 1000.0 - 1.0;
                        let (lo, hi) = if EPS > 1e-10 { (-150.0, 128.0) } else { (-1075.0, 1024.0) };
                        let e = lo + (hi - lo) * e;
                        (m * e.exp2()) as Real
                    }).collect();
                    let vecs: Vec<Vec3> = c.chunks(3).map(|u| Vec3::new(u[0], u[1], u[2])).collect();
                    let (a, b) = (&vecs[..n], &vecs[3..3 + n]);
                    let mut ws: Vec<Real> = c[12..12 + n].iter().map(|x| x.abs()).collect();
                    if inf < n {
                        ws[inf] = INF;
                    }
                    let weights = if w == 0 { None } else { Some(&ws[..]) };
                    match Rotation::align_vectors(a, b, weights) {
                        Ok(fit) => {
                            let q = fit.rotation.to_quat().length() as f64;
                            prop_assert!((q - 1.0).abs() <= 4.0 * EPS, "{q}");
                            prop_assert!(!fit.rssd.is_nan() && fit.rssd >= 0.0);
                            if let Some(m) = fit.sensitivity {
                                prop_assert!(rows(m).iter().all(|x| !x.is_nan()), "{m:?}");
                            }
                        }
                        Err(e) => prop_assert!(matches!(e, Error::NonFinite | Error::ZeroNorm
                            | Error::Degenerate { .. }), "{e}"),
                    }
                }

                #[test]
                fn the_result_is_unit(a in vectors(1..8), b0 in vectors(8..9), inf in 0usize..10) {
                    let b = &b0[..a.len()];
                    let mut w: Vec<Real> = vec![1.0; a.len()];
                    if inf < a.len() {
                        w[inf] = INF;
                    }
                    if let Ok(fit) = Rotation::align_vectors(&a, b, Some(&w)) {
                        let n = fit.rotation.to_quat().length() as f64;
                        prop_assert!((n - 1.0).abs() <= 4.0 * EPS, "{n}");
                        prop_assert!(fit.rssd >= 0.0 && fit.rssd.is_finite());
                    }
                }
            }

            // ---- from_gravity_and_field ----

            /// Readings of a body at attitude `truth` (body → world in `world` axes): specific
            /// force `+g` up, and a field of horizontal strength `h` toward magnetic north
            /// (`declination` east of true north) with a vertical part `vdown` downward.
            fn readings(truth: rot_core::f64::Rotation, world: Axes, declination: f64, vdown: f64) -> (Vec3, Vec3) {
                let unit = |dir: rot_core::Direction| {
                    let c = world.directions().map(|a| {
                        if a == dir { 1.0 } else if a == dir.opposite() { -1.0 } else { 0.0 }
                    });
                    DVec3::new(c[0], c[1], c[2])
                };
                let up = unit(rot_core::Direction::Up);
                let north = unit(rot_core::Direction::NORTH) * declination.cos()
                    + unit(rot_core::Direction::EAST) * declination.sin();
                let field = north * 0.21 - up * vdown;
                let (acc, mag) = (truth.inverse() * (up * 9.81), truth.inverse() * field);
                (v(acc.x, acc.y, acc.z), v(mag.x, mag.y, mag.z))
            }

            #[test]
            fn gravity_and_field_give_the_attitude_in_every_right_handed_world() {
                let mut rng = Rng::new(17);
                let mut worst: f64 = 0.0;
                // Every right-handed world: the 24 right-handed triples of directions, named
                // or not (NED and ENU among them).
                use rot_core::Direction::*;
                let all = [Forward, Back, Left, Right, Up, Down];
                let mut worlds: Vec<Axes> = Vec::new();
                for x in all {
                    for y in all {
                        for z in all {
                            if let Ok(w) = Axes::new(x, y, z) {
                                if !w.is_left_handed() {
                                    worlds.push(w);
                                }
                            }
                        }
                    }
                }
                assert_eq!(worlds.len(), 24);
                assert!(worlds.contains(&Axes::NED) && worlds.contains(&Axes::ENU));
                for world in worlds {
                    for _ in 0..150 {
                        let q = rng.quat();
                        let truth = rot_core::f64::Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap();
                        let dec = rng.uniform(-0.5, 0.5);
                        let dip = rng.uniform(-0.6, 0.6);
                        let (acc, mag) = readings(truth, world, dec, dip);
                        let r = Rotation::from_gravity_and_field(acc, mag, world, dec as Real).unwrap();
                        worst = worst.max(ang(r, rot(q)) / EPS);
                    }
                }
                println!("{}: TRIAD worst error = {worst:.2} ε", stringify!($name));
                assert!(worst <= 8.0, "{worst}"); // measured 4.46 (f32), 5.55 (f64)
            }

            #[test]
            fn gravity_and_field_level_and_facing_east() {
                // NED: level, nose east is a yaw of +90° about down; ENU: about up.
                let yaw = core::f64::consts::FRAC_PI_2 as Real;
                let east_ned = Rotation::from_rotation_z(yaw);
                let (acc, mag) = (v(0., 0., -9.81), east_ned.inverse() * v(0.2, 0., 0.4));
                let r = Rotation::from_gravity_and_field(acc, mag, Axes::NED, 0.0).unwrap();
                assert!(ang(r, east_ned) <= 8.0 * EPS);
                // ENU: a body whose x points east is the identity; a reading of the field
                // toward +y (north) then.
                let r = Rotation::from_gravity_and_field(v(0., 0., 9.81), v(0., 0.2, -0.4), Axes::ENU, 0.0)
                    .unwrap();
                assert!(ang(r, Rotation::IDENTITY) <= 8.0 * EPS);
                // Declination east positive: the compass needle points 10° east of north, so a
                // body whose x axis follows the needle is turned 10° east (clockwise seen from
                // above: +10° about down in NED).
                let dec = (10.0f64).to_radians() as Real;
                let r = Rotation::from_gravity_and_field(v(0., 0., -9.81), v(0.2, 0., 0.4), Axes::NED, dec)
                    .unwrap();
                assert!(ang(r, Rotation::from_rotation_z(dec)) <= 8.0 * EPS);
                let r = Rotation::from_gravity_and_field(v(0., 0., 9.81), v(0., 0.2, -0.4), Axes::ENU, dec)
                    .unwrap();
                assert!(ang(r, Rotation::from_rotation_z(-dec)) <= 8.0 * EPS);
            }

            #[test]
            fn gravity_and_field_is_align_vectors_with_an_infinite_weight() {
                // The same rotation, bit for bit, as `align_vectors([up, north], [acc, mag],
                // [∞, 1])`, for readings of any scale. TRIAD is called with no declination, so
                // that `north` is exact here too (the test's `sin`/`cos` may be another
                // library's than rot's); the readings are made with a random one.
                let mut rng = Rng::new(23);
                for world in [Axes::NED, Axes::ENU, Axes::NWU] {
                    for k in 0..400 {
                        let q = rng.quat();
                        let truth = rot_core::f64::Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap();
                        let dec = rng.uniform(-3.0, 3.0);
                        let (acc, mag) = readings(truth, world, dec, rng.uniform(-0.6, 0.6));
                        // Units of every kind: m/s² and µT, g and gauss, counts, tesla.
                        let (sa, sm) = [(1.0, 1.0), (1e-6, 1e6), (1e6, 1e-6), (3.7, 5e-5)][k % 4];
                        let (acc, mag) = (acc * sa as Real, mag * sm as Real);
                        let up = world_unit(world, rot_core::Direction::Up);
                        let north = world_unit(world, rot_core::Direction::NORTH);
                        let dec: Real = 0.0;
                        let fit = Rotation::align_vectors(&[up, north], &[acc, mag], Some(&[Real::INFINITY, 1.0]))
                            .unwrap();
                        let r = Rotation::from_gravity_and_field(acc, mag, world, dec).unwrap();
                        assert_eq!(r.to_quat().to_array(), fit.rotation.to_quat().to_array());
                    }
                }
            }

            /// The unit vector of the direction `d` in the axes `world`.
            fn world_unit(world: Axes, d: rot_core::Direction) -> Vec3 {
                let c = world.directions().map(|a| {
                    if a == d { 1.0 } else if a == d.opposite() { -1.0 } else { 0.0 }
                });
                v(c[0], c[1], c[2])
            }

            #[test]
            fn gravity_and_field_errors_are_typed() {
                let (acc, mag) = (v(0., 0., -9.8), v(0.2, 0., 0.4));
                let f = |a: Vec3, m: Vec3, w: Axes, dec: Real| {
                    Rotation::from_gravity_and_field(a, m, w, dec).unwrap_err()
                };
                assert_eq!(f(Vec3::ZERO, mag, Axes::NED, 0.0), Error::ZeroNorm);
                assert_eq!(f(acc, Vec3::ZERO, Axes::NED, 0.0), Error::ZeroNorm);
                assert_eq!(f(v(f64::NAN, 0., 1.), mag, Axes::NED, 0.0), Error::NonFinite);
                assert_eq!(f(acc, v(0., f64::INFINITY, 1.), Axes::NED, 0.0), Error::NonFinite);
                assert_eq!(f(acc, mag, Axes::NED, Real::NAN), Error::NonFinite);
                assert!(matches!(f(acc, mag, Axes::UNITY, 0.0), Error::InvalidAxes { .. }));
                // A field along gravity (either way, any length) leaves the heading free.
                for m in [v(0., 0., 0.4), v(0., 0., -3.0), acc * 0.1] {
                    assert!(matches!(f(acc, m, Axes::NED, 0.0), Error::Degenerate { .. }));
                }
                let mut rng = Rng::new(19);
                for _ in 0..500 {
                    let u = random_unit(&mut rng);
                    let a = v(u.x, u.y, u.z) * 9.81;
                    let m = a * rng.uniform(-2.0, 2.0) as Real;
                    if m != Vec3::ZERO {
                        assert!(matches!(f(a, m, Axes::ENU, 0.3), Error::Degenerate { .. }));
                    }
                }
            }
        }
    };
}

align_tests!(f32, rot_core, f32, eps: f32::EPSILON as f64);
align_tests!(f64, rot_core::f64, f64, eps: f64::EPSILON);

/// Measured worst `error / (ε·σ₁/(σ₂+σ₃))` on well-conditioned exact sets (4.82 in f64, 4.75
/// in f32), with headroom.
const BOUND_WELL: f64 = 8.0;
/// The same on adversarial near-degenerate sets (1.43 in f64, 1.36 in f32).
const BOUND_NEAR: f64 = 3.0;
