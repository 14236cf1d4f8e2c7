//! Squad, the keyframe `Spline`, hemisphere alignment and the weighted mean, both precisions.
//! Print the measured C1 jumps with
//! `cargo test -p rot-core --test interp_spline -- --nocapture`.

mod common;
use common::Rng;

macro_rules! spline_tests {
    ($name:ident, $prec:path, $real:ty, $vec3:ty, $quat:ty,
     c1: $c1_bound:expr, c1_step: $step:expr, tol: $tol:expr) => {
        mod $name {
            use super::*;
            use p::{Rotation, Spline};
            use rot_core::Error;
            use $prec as p;
            type Real = $real;
            type Vec3 = $vec3;
            const TOL: Real = $tol;

            fn random_axis(rng: &mut Rng) -> Vec3 {
                loop {
                    let v = Vec3::new(
                        rng.uniform(-1.0, 1.0) as Real,
                        rng.uniform(-1.0, 1.0) as Real,
                        rng.uniform(-1.0, 1.0) as Real,
                    );
                    let l = v.length();
                    if l > 0.1 && l <= 1.0 {
                        return v / l;
                    }
                }
            }
            fn turn(axis: Vec3, angle: Real) -> Rotation {
                let (s, c) = ((0.5 * angle).sin(), (0.5 * angle).cos());
                Rotation::from_quat(<$quat>::from_xyzw(axis.x * s, axis.y * s, axis.z * s, c))
                    .unwrap()
            }
            /// Random keys: each a turn of up to `max_step` rad from the one before, with
            /// random quaternion signs; random uneven times.
            fn keyframes(rng: &mut Rng, n: usize, max_step: f64) -> (Vec<Real>, Vec<Rotation>) {
                let mut times = vec![rng.uniform(-1.0, 1.0) as Real];
                let mut keys = vec![turn(random_axis(rng), rng.uniform(0.0, 3.0) as Real)];
                for _ in 1..n {
                    let last_t = *times.last().unwrap();
                    times.push(last_t + rng.uniform(0.1, 2.0) as Real);
                    let step = turn(random_axis(rng), rng.uniform(0.0, max_step) as Real);
                    let k = step * *keys.last().unwrap();
                    keys.push(if rng.unit() < 0.5 { -k } else { k });
                }
                (times, keys)
            }
            /// The rotation vector of `r` (angle ≤ π), by the test's own formula.
            fn rotvec(r: Rotation) -> Vec3 {
                let q = r.to_quat();
                let q = if q.w < 0.0 { -q } else { q };
                let v = Vec3::new(q.x, q.y, q.z);
                let s = v.length();
                if s == 0.0 {
                    return Vec3::ZERO;
                }
                v * (2.0 * s.atan2(q.w) / s)
            }
            fn from_rotvec(v: Vec3) -> Rotation {
                let angle = v.length();
                if angle == 0.0 {
                    return Rotation::IDENTITY;
                }
                turn(v / angle, angle)
            }
            /// Body angular velocity of `f` at `t` from the right (`h > 0`) or the left
            /// (`h < 0`): second-order one-sided differences of the rotation vector of
            /// `f(t)⁻¹ f(t + τ)`.
            fn one_sided_velocity(f: &dyn Fn(Real) -> Rotation, t: Real, h: Real) -> Vec3 {
                let base = f(t).inverse();
                let r1 = rotvec(base * f(t + h));
                let r2 = rotvec(base * f(t + 2.0 * h));
                (r1 * 4.0 - r2) / (2.0 * h)
            }

            #[test]
            fn spline_new_rejects_bad_input() {
                let k = [Rotation::IDENTITY, Rotation::from_rotation_x(1.0)];
                assert_eq!(
                    Spline::new(&[0.0], &k),
                    Err(Error::LengthMismatch {
                        expected: 1,
                        found: 2
                    })
                );
                assert!(matches!(
                    Spline::new(&[], &[]),
                    Err(Error::OutOfRange { .. })
                ));
                assert_eq!(Spline::new(&[0.0, Real::NAN], &k), Err(Error::NonFinite));
                assert_eq!(
                    Spline::new(&[0.0, Real::INFINITY], &k),
                    Err(Error::NonFinite)
                );
                for bad in [[1.0, 1.0], [1.0, 0.0], [-Real::MAX, Real::MAX]] {
                    assert!(
                        matches!(Spline::new(&bad, &k), Err(Error::OutOfRange { .. })),
                        "{bad:?}"
                    );
                }
                assert!(Spline::new(&[0.0], &k[..1]).is_ok());
            }

            #[test]
            fn spline_clamps_outside_its_time_range() {
                let times = [1.0, 2.0, 4.0];
                let keys = [0.1, 0.9, -0.5].map(Rotation::from_rotation_z);
                let s = Spline::new(&times, &keys).unwrap();
                for t in [-1e30, 0.0, 1.0, Real::NEG_INFINITY, Real::NAN] {
                    assert_eq!(s.squad(t), keys[0], "t={t}");
                    assert_eq!(s.slerp(t), keys[0], "t={t}");
                }
                for t in [4.0, 5.0, Real::INFINITY, Real::MAX] {
                    assert_eq!(s.squad(t), keys[2], "t={t}");
                    assert_eq!(s.slerp(t), keys[2], "t={t}");
                }
                assert_eq!(s.locate(3.0), (1, 0.5));
                assert_eq!(s.locate(4.0), (2, 0.0));
                // One key: that key everywhere.
                let one = Spline::new(&times[..1], &keys[..1]).unwrap();
                for t in [-3.0, 1.0, 7.0] {
                    assert_eq!(one.squad(t), keys[0]);
                }
            }

            #[test]
            fn squad_spline_passes_through_every_key() {
                let mut rng = Rng(0x5917);
                for _ in 0..200 {
                    let (times, keys) = keyframes(&mut rng, 7, 2.0);
                    let s = Spline::new(&times, &keys).unwrap();
                    for (t, k) in times.iter().zip(&keys) {
                        assert_eq!(s.squad(*t), *k);
                        assert_eq!(s.slerp(*t), *k);
                    }
                }
            }

            #[test]
            fn squad_spline_is_c1_across_keys() {
                // The jump of the angular velocity at each interior key, relative to its size.
                let mut rng = Rng(0xC1);
                let mut worst: f64 = 0.0;
                let mut worst_slerp: f64 = f64::INFINITY;
                for _ in 0..200 {
                    let (times, keys) = keyframes(&mut rng, 6, 1.5);
                    let s = Spline::new(&times, &keys).unwrap();
                    let squad = |t: Real| s.squad(t);
                    let slerp = |t: Real| s.slerp(t);
                    for k in 1..times.len() - 1 {
                        let t = times[k];
                        // Steps relative to the shorter neighbouring segment.
                        let h = $step * (times[k + 1] - t).min(t - times[k - 1]);
                        let right = one_sided_velocity(&squad, t, h);
                        let left = one_sided_velocity(&squad, t, -h);
                        let scale = right.length().max(left.length()).max(0.1);
                        worst = worst.max(((right - left).length() / scale) as f64);
                        // The piecewise slerp has a kink: the test does see one.
                        let r = one_sided_velocity(&slerp, t, h);
                        let l = one_sided_velocity(&slerp, t, -h);
                        let sc = r.length().max(l.length()).max(0.1);
                        worst_slerp = worst_slerp.min(((r - l).length() / sc) as f64);
                    }
                }
                println!(
                    "{}: squad velocity jump at keys ≤ {worst:.2e} (relative); \
                     piecewise slerp ≥ {worst_slerp:.2e}",
                    stringify!($name)
                );
                assert!(worst <= $c1_bound, "jump {worst:e}");
                assert!(worst_slerp >= 1e-4, "slerp kink not seen: {worst_slerp:e}");
            }

            #[test]
            fn squad_spline_is_continuous_and_smooth_inside_segments() {
                // Within a segment the velocity from both sides agrees as well.
                let mut rng = Rng(0x5E6);
                let mut worst: f64 = 0.0;
                for _ in 0..100 {
                    let (times, keys) = keyframes(&mut rng, 5, 1.5);
                    let s = Spline::new(&times, &keys).unwrap();
                    let squad = |t: Real| s.squad(t);
                    for w in times.windows(2) {
                        let t = w[0] + (w[1] - w[0]) * rng.uniform(0.1, 0.9) as Real;
                        let h = $step * (w[1] - w[0]);
                        let right = one_sided_velocity(&squad, t, h);
                        let left = one_sided_velocity(&squad, t, -h);
                        let scale = right.length().max(left.length()).max(0.1);
                        worst = worst.max(((right - left).length() / scale) as f64);
                    }
                }
                println!(
                    "{}: squad velocity jump inside segments ≤ {worst:.2e}",
                    stringify!($name)
                );
                assert!(worst <= $c1_bound, "jump {worst:e}");
            }

            #[test]
            fn precomputed_helpers_with_rotation_squad_reproduce_the_spline() {
                let mut rng = Rng(0x4E1);
                for _ in 0..50 {
                    let (times, keys) = keyframes(&mut rng, 6, 2.0);
                    let s = Spline::new(&times, &keys).unwrap();
                    let helpers: Vec<Rotation> = (0..6).map(|i| s.helper(i).unwrap()).collect();
                    assert_eq!(s.helper(6), None);
                    assert_eq!(helpers[0], keys[0]);
                    assert_eq!(helpers[5], keys[5]);
                    for _ in 0..10 {
                        let t = rng.uniform(times[0] as f64, times[5] as f64) as Real;
                        let (i, h) = s.locate(t);
                        let by_hand = keys[i].squad(helpers[i], helpers[i + 1], keys[i + 1], h);
                        assert_eq!(by_hand, s.squad(t), "t={t}");
                    }
                }
            }

            #[test]
            fn squad_with_two_keys_is_slerp() {
                let mut rng = Rng(0x2);
                for _ in 0..100 {
                    let (times, keys) = keyframes(&mut rng, 2, 3.0);
                    let s = Spline::new(&times, &keys).unwrap();
                    for h in [0.1, 0.5, 0.77] {
                        let t = times[0] + (times[1] - times[0]) * h;
                        let (i, hh) = s.locate(t);
                        assert_eq!(i, 0);
                        let want = keys[0].slerp(keys[1], hh);
                        assert!(s.squad(t).approx_eq(want, TOL));
                        assert!(s.slerp(t).approx_eq(want, TOL));
                    }
                }
            }

            #[test]
            fn squad_ignores_quaternion_signs() {
                let mut rng = Rng(0x516);
                for _ in 0..100 {
                    let (times, keys) = keyframes(&mut rng, 5, 2.0);
                    let flipped: Vec<Rotation> = keys
                        .iter()
                        .map(|&k| if rng.unit() < 0.5 { -k } else { k })
                        .collect();
                    let (a, b) = (
                        Spline::new(&times, &keys).unwrap(),
                        Spline::new(&times, &flipped).unwrap(),
                    );
                    for _ in 0..10 {
                        let t = rng.uniform(times[0] as f64, times[4] as f64) as Real;
                        assert!(a.squad(t).approx_eq(b.squad(t), TOL));
                    }
                    let (q, s0, s1, r) = (keys[0], keys[1], keys[2], keys[3]);
                    let x = q.squad(s0, s1, r, 0.3);
                    assert!(x.approx_eq((-q).squad(-s0, s1, -r, 0.3), TOL));
                }
            }

            #[test]
            fn piecewise_slerp_is_scipys_rotation_vector_interpolation() {
                // scipy's Slerp: r_i · exp(h · rotvec(r_i⁻¹ r_{i+1})).
                let mut rng = Rng(0x5C1);
                for _ in 0..100 {
                    let (times, keys) = keyframes(&mut rng, 5, 3.0);
                    let s = Spline::new(&times, &keys).unwrap();
                    for _ in 0..10 {
                        let t = rng.uniform(times[0] as f64, times[4] as f64) as Real;
                        let (i, h) = s.locate(t);
                        let rel = rotvec(keys[i].inverse() * keys[i + 1]);
                        let want = keys[i] * from_rotvec(rel * h);
                        assert!(s.slerp(t).approx_eq(want, 4.0 * TOL), "t={t}");
                    }
                }
            }

            #[test]
            fn squad_intermediate_is_shoemakes_formula() {
                // s = q exp(−(ln(q⁻¹ q_next) + ln(q⁻¹ q_prev)) / 4), with ln = rotvec / 2.
                let mut rng = Rng(0x1A7);
                for _ in 0..200 {
                    let (_, k) = keyframes(&mut rng, 3, 2.0);
                    let s = Rotation::squad_intermediate(k[0], k[1], k[2]);
                    let ln_next = rotvec(k[1].inverse() * k[2]) * 0.5;
                    let ln_prev = rotvec(k[1].inverse() * k[0]) * 0.5;
                    let want = k[1] * from_rotvec((ln_next + ln_prev) * -0.5);
                    assert!(s.approx_eq(want, 4.0 * TOL));
                    // Equal spacings of any size give the same helper.
                    let timed = Rotation::squad_intermediate_timed(k[0], k[1], k[2], 3.0, 3.0);
                    assert!(s.approx_eq(timed, TOL));
                }
            }

            #[test]
            fn align_hemispheres_makes_neighbours_agree_in_sign() {
                let mut rng = Rng(0xA11);
                let (_, mut keys) = keyframes(&mut rng, 20, 3.0);
                let before = keys.clone();
                p::align_hemispheres(&mut keys);
                for w in keys.windows(2) {
                    assert!(w[0].to_quat().dot(w[1].to_quat()) >= 0.0);
                }
                for (a, b) in keys.iter().zip(&before) {
                    assert!(*a == *b || *a == -*b);
                }
                assert_eq!(keys[0], before[0]);
            }

            #[test]
            fn mean_of_one_rotation_is_itself() {
                let r = Rotation::from_rotation_y(2.0) * Rotation::from_rotation_x(-1.0);
                let m = Rotation::mean(&[r]).unwrap();
                assert!(m.approx_eq(r, TOL));
                assert!(m.to_quat().dot(r.to_quat()) > 0.0);
                let m = Rotation::weighted_mean(&[-r], &[1e-30]).unwrap();
                assert!(m.approx_eq(r, TOL));
            }

            #[test]
            fn mean_of_a_symmetric_pair_is_the_midpoint() {
                let axis = Vec3::new(1.0, 2.0, -2.0) / 3.0;
                let c = Rotation::from_rotation_z(0.4);
                for a in [1e-6, 0.1, 1.0, 1.5] {
                    let rs = [c * turn(axis, a), -(c * turn(axis, -a))];
                    let m = Rotation::mean(&rs).unwrap();
                    assert!(m.approx_eq(c, 2.0 * TOL), "a={a}");
                }
                // ±3 rad are 2π − 6 rad apart the short way, around the half turn.
                let rs = [c * turn(axis, 3.0), c * turn(axis, -3.0)];
                let m = Rotation::mean(&rs).unwrap();
                let half = c * turn(axis, core::f64::consts::PI as Real);
                assert!(m.approx_eq(half, 2.0 * TOL));
            }

            #[test]
            fn weighted_mean_maximises_the_weighted_chordal_score() {
                // The mean q maximises Σ wᵢ (q·qᵢ)²: no nearby unit quaternion scores higher,
                // and q is an eigenvector of Σ wᵢ qᵢqᵢᵀ.
                let mut rng = Rng(0x3EA);
                for _ in 0..100 {
                    let (_, keys) = keyframes(&mut rng, 8, 1.0);
                    let w: Vec<Real> = (0..8).map(|_| rng.uniform(0.0, 5.0) as Real).collect();
                    let m = Rotation::weighted_mean(&keys, &w).unwrap();
                    let q = m.to_quat();
                    let score = |q: $quat| -> Real {
                        keys.iter()
                            .zip(&w)
                            .map(|(k, &wi)| wi * q.dot(k.to_quat()).powi(2))
                            .sum()
                    };
                    let best = score(q);
                    for _ in 0..50 {
                        let d = <$quat>::from_xyzw(
                            rng.uniform(-1.0, 1.0) as Real,
                            rng.uniform(-1.0, 1.0) as Real,
                            rng.uniform(-1.0, 1.0) as Real,
                            rng.uniform(-1.0, 1.0) as Real,
                        );
                        let other = (q + d * (1e-2 as Real)).normalize();
                        assert!(score(other) <= best * (1.0 + 4.0 * Real::EPSILON));
                    }
                    // Eigenvector residual |M q − λ q| with λ = qᵀ M q.
                    let mut mq = <$quat>::from_xyzw(0.0, 0.0, 0.0, 0.0);
                    for (k, &wi) in keys.iter().zip(&w) {
                        let kq = k.to_quat();
                        mq += kq * (wi * kq.dot(q));
                    }
                    let lambda = mq.dot(q);
                    let total: Real = w.iter().sum();
                    assert!((mq - q * lambda).length() <= 8.0 * TOL * total);
                }
            }

            #[test]
            fn weighted_mean_rejects_bad_weights() {
                let rs = [Rotation::IDENTITY, Rotation::from_rotation_x(1.0)];
                assert_eq!(
                    Rotation::weighted_mean(&rs, &[1.0]),
                    Err(Error::LengthMismatch {
                        expected: 2,
                        found: 1
                    })
                );
                assert!(matches!(Rotation::mean(&[]), Err(Error::OutOfRange { .. })));
                assert!(matches!(
                    Rotation::weighted_mean(&[], &[]),
                    Err(Error::OutOfRange { .. })
                ));
                for bad in [[1.0, -1.0], [0.0, 0.0], [-0.0, 0.0]] {
                    assert!(
                        matches!(
                            Rotation::weighted_mean(&rs, &bad),
                            Err(Error::OutOfRange { .. })
                        ),
                        "{bad:?}"
                    );
                }
                for bad in [[1.0, Real::NAN], [Real::INFINITY, 1.0]] {
                    assert_eq!(Rotation::weighted_mean(&rs, &bad), Err(Error::NonFinite));
                }
                // Huge finite weights are fine (scaled by the largest).
                let m = Rotation::weighted_mean(&rs, &[Real::MAX, Real::MAX]).unwrap();
                assert!(m.approx_eq(Rotation::from_rotation_x(0.5), 2.0 * TOL));
            }
        }
    };
}

spline_tests!(f32_spline, rot_core::f32, f32, rot_core::glam::Vec3, rot_core::glam::Quat,
    c1: 4e-3, c1_step: 5e-3, tol: 1e-6);
spline_tests!(f64_spline, rot_core::f64, f64, rot_core::glam::DVec3, rot_core::glam::DQuat,
    c1: 1e-8, c1_step: 1e-5, tol: 2e-15);

/// The f32 spline follows the f64 spline on the same keys (so the C1 property measured
/// precisely in f64 carries over, up to f32 rounding).
#[test]
fn f32_squad_spline_tracks_the_f64_one() {
    use rot_core::{f32, f64};
    let mut rng = Rng(0xF32);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let n = 6;
        let mut times32 = Vec::new();
        let mut keys32 = Vec::new();
        let mut t = 0.0f32;
        for _ in 0..n {
            t += rng.uniform(0.1, 2.0) as f32;
            times32.push(t);
            let q = rot_core::glam::Quat::from_xyzw(
                rng.uniform(-1.0, 1.0) as f32,
                rng.uniform(-1.0, 1.0) as f32,
                rng.uniform(-1.0, 1.0) as f32,
                rng.uniform(-1.0, 1.0) as f32,
            );
            keys32.push(f32::Rotation::from_quat(q).unwrap());
        }
        let times64: Vec<f64> = times32.iter().map(|&t| t as f64).collect();
        let keys64: Vec<f64::Rotation> = keys32
            .iter()
            .map(|r| {
                let [x, y, z, w] = r.to_xyzw().map(|c| c as f64);
                f64::Rotation::from_xyzw(x, y, z, w).unwrap()
            })
            .collect();
        let s32 = f32::Spline::new(&times32, &keys32).unwrap();
        let s64 = f64::Spline::new(&times64, &keys64).unwrap();
        for _ in 0..20 {
            let t = rng.uniform(times64[0], times64[n - 1]) as f32;
            let [x, y, z, w] = s32.squad(t).to_xyzw().map(|c| c as f64);
            let got = f64::Rotation::from_xyzw(x, y, z, w).unwrap();
            worst = worst.max(got.angle_to(s64.squad(t as f64)));
        }
    }
    println!("f32 squad spline vs f64: worst {worst:.2e} rad");
    assert!(worst <= 7e-7, "{worst:e}");
}

/// Found by the `spline` fuzz target: squad's outer slerp runs between two slerp results,
/// each unit only to the slerp bound, and added its own rounding (|q| − 1 = 3.6e-7 in f32);
/// squad renormalises, so it is unit to the plain bound of 3e-7.
#[test]
fn f32_squad_is_unit_on_keys_at_the_edge_of_unit() {
    use rot_core::f32::{Quat, Rotation, Spline};
    let keys = [
        [9.283875e-7, 0.0, 1.0, -9.319999e-7],
        [-0.5, -0.5, -0.5, -0.5],
        [-4.47e-43, 9.2283e-41, 1.0000001, 3.5172995e-38],
        [0.5, 0.5, 0.5, 0.5],
        [0.89401835, 0.0, 0.4480304, 0.0],
    ]
    .map(|[x, y, z, w]| Rotation::from_quat(Quat::from_xyzw(x, y, z, w)).unwrap());
    let times = [0.0, 1.0, 2.0, 4.0, 7.0];
    let s = Spline::new(&times, &keys).unwrap();
    let mut worst: f64 = 0.0;
    for i in 0..=2000 {
        let t = 1.999 + i as f32 * 1e-6;
        let q = s.squad(t).to_quat().to_array().map(f64::from);
        let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
        worst = worst.max((norm - 1.0).abs());
    }
    let q = s.squad(1.999_511_6).to_quat().to_array().map(f64::from);
    worst = worst.max((q.iter().map(|c| c * c).sum::<f64>().sqrt() - 1.0).abs());
    assert!(worst <= 3e-7, "squad |q| − 1 up to {worst:e}");
}
