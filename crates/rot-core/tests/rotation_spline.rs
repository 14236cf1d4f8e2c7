//! The C2 `RotationSpline`, both precisions: it passes through the keys, its rate and
//! acceleration are continuous at the keys (left and right limits measured), key signs do not
//! change it, the end conditions hold, it extrapolates with the end cubics, and bad input is a
//! typed error. Print the measured jumps with
//! `cargo test -p rot-core --test rotation_spline -- --nocapture --test-threads=1`.

mod common;
use common::Rng as R;

const DIVERGED: &str = include_str!("reference/spline_diverged_keys.csv");

macro_rules! rotation_spline_tests {
    ($name:ident, $prec:path, $real:ty, $vec3:ty,
     keys: $key_bound:expr, c1: $c1:expr, c2: $c2:expr) => {
        mod $name {
            use super::*;
            use p::{EndRates, Rotation, RotationSpline, SegmentCoeffs};
            use proptest::prelude::*;
            use rot_core::Error;
            use $prec as p;
            type Real = $real;
            type Vec3 = $vec3;
            const EPS: f64 = Real::EPSILON as f64;

            fn rotation(rng: &mut R) -> Rotation {
                let q = rng.quat();
                Rotation::from_xyzw(q[0] as Real, q[1] as Real, q[2] as Real, q[3] as Real).unwrap()
            }

            /// Random keys (uniform rotations, so turns up to π between keys) at uneven times.
            fn keyframes(rng: &mut R, n: usize) -> (Vec<Real>, Vec<Rotation>) {
                let mut times = vec![rng.uniform(-2.0, 2.0) as Real];
                for _ in 1..n {
                    let last = *times.last().unwrap();
                    times.push(last + rng.uniform(0.2, 1.5) as Real);
                }
                (times, (0..n).map(|_| rotation(rng)).collect())
            }

            fn angle(a: Rotation, b: Rotation) -> f64 {
                a.angle_to(b) as f64
            }

            fn max3(v: Vec3) -> f64 {
                v.abs().max_element() as f64
            }

            /// The largest jumps at the interior keys of the rate and the acceleration (relative
            /// to the largest rate, and to the largest acceleration or squared rate), and the
            /// largest distance of a key to the curve from either side.
            fn jumps(s: &RotationSpline) -> (f64, f64, f64) {
                let (times, keys) = (s.times(), s.keys());
                let n = times.len();
                let (mut c1, mut c2, mut at_keys): (f64, f64, f64) = (0.0, 0.0, 0.0);
                let (mut rate, mut acc): (f64, f64) = (0.0, 0.0);
                for k in 0..n {
                    let right = s.state(times[k]);
                    rate = rate.max(max3(right.rate));
                    acc = acc.max(max3(right.acceleration));
                    at_keys = at_keys.max(angle(right.rotation, keys[k]));
                    if k > 0 {
                        let left = s.segment_state(k - 1, times[k]).unwrap();
                        at_keys = at_keys.max(angle(left.rotation, keys[k]));
                        if k + 1 < n {
                            c1 = c1.max(max3(left.rate - right.rate));
                            c2 = c2.max(max3(left.acceleration - right.acceleration));
                        }
                    }
                }
                (c1 / rate, c2 / acc.max(rate * rate), at_keys)
            }

            #[test]
            fn passes_through_the_keys_with_continuous_rate_and_acceleration() {
                let mut rng = R::new(0x5EED_C2);
                let (mut c1, mut c2, mut at_keys): (f64, f64, f64) = (0.0, 0.0, 0.0);
                for case in 0..300 {
                    let n = 2 + case % 12;
                    let (times, keys) = keyframes(&mut rng, n);
                    let mut storage = vec![SegmentCoeffs::ZERO; RotationSpline::coeffs_len(n)];
                    let s = RotationSpline::new(&times, &keys, &mut storage).unwrap();
                    assert!(s.residual() <= RotationSpline::RESIDUAL_TOLERANCE as Real);
                    // Keys other than the last are the start of their segment: exact.
                    for k in 0..n - 1 {
                        assert_eq!(s.at(times[k]), keys[k], "case {case} key {k}");
                    }
                    let (a, b, c) = jumps(&s);
                    c1 = c1.max(a);
                    c2 = c2.max(b);
                    at_keys = at_keys.max(c);
                }
                println!(
                    "measured {}: rate jump {:.1}ε, acceleration jump {:.1}ε (relative), keys \
                     within {:.1}ε rad of the curve from both sides",
                    stringify!($name),
                    c1 / EPS,
                    c2 / EPS,
                    at_keys / EPS
                );
                assert!(at_keys <= $key_bound * EPS, "keys {at_keys:e}");
                assert!(c1 <= $c1 * EPS, "rate jump {c1:e}");
                assert!(c2 <= $c2 * EPS, "acceleration jump {c2:e}");
            }

            #[test]
            fn converges_where_scipys_fixed_point_diverges() {
                let mut cases: Vec<(Vec<Real>, Vec<Rotation>)> = Vec::new();
                let mut last_id = String::new();
                for line in DIVERGED.lines().skip(1).filter(|l| !l.is_empty()) {
                    let f: Vec<&str> = line.split(',').collect();
                    if f[0] != last_id {
                        cases.push((vec![], vec![]));
                        last_id = f[0].to_string();
                    }
                    let v: Vec<f64> = f[1..].iter().map(|x| x.parse().unwrap()).collect();
                    let c = cases.last_mut().unwrap();
                    c.0.push(v[0] as Real);
                    c.1.push(
                        Rotation::from_xyzw(v[1] as Real, v[2] as Real, v[3] as Real, v[4] as Real)
                            .unwrap(),
                    );
                }
                assert!(!cases.is_empty());
                for (times, keys) in &cases {
                    let mut storage = vec![SegmentCoeffs::ZERO; keys.len()];
                    let s = RotationSpline::new(times, keys, &mut storage).unwrap();
                    let (c1, c2, at_keys) = jumps(&s);
                    println!(
                        "measured {} on a case where scipy diverges: {} Newton steps, residual \
                         {:.1}ε; rate jump {:.1}ε, acceleration jump {:.1}ε, keys {:.1}ε",
                        stringify!($name),
                        s.iterations(),
                        s.residual() as f64 / EPS,
                        c1 / EPS,
                        c2 / EPS,
                        at_keys / EPS
                    );
                    assert!(c1 <= $c1 * EPS && c2 <= $c2 * EPS && at_keys <= $key_bound * EPS);
                }
            }

            #[test]
            fn two_keys_turn_at_a_constant_rate() {
                let a = Rotation::from_rotation_x(0.3);
                let b = Rotation::from_rotation_y(2.0) * a;
                let times = [1.0, 3.0];
                let mut storage = [SegmentCoeffs::ZERO; 1];
                let keys = [a, b];
                let s = RotationSpline::new(&times, &keys, &mut storage).unwrap();
                for i in 0..=10 {
                    let u = i as Real / 10.0;
                    let t = 1.0 + 2.0 * u;
                    assert!(angle(s.at(t), a.slerp(b, u)) <= 8.0 * EPS, "u={u}");
                    // The rotation vector of a⁻¹ b over the duration, in the body frame.
                    let w = (a.inverse() * b).to_rotvec() / 2.0;
                    assert!(max3(s.angular_rate(t) - w) <= 8.0 * EPS);
                    assert!(max3(s.angular_acceleration(t)) <= 8.0 * EPS);
                }
            }

            #[test]
            fn clamped_end_rates_are_the_rates_at_the_end_keys() {
                let mut rng = R::new(7);
                for _ in 0..50 {
                    let (times, keys) = keyframes(&mut rng, 5);
                    let first = Vec3::new(0.5, -1.0, 0.25);
                    let last = Vec3::new(-0.2, 0.0, 1.5);
                    let mut storage = [SegmentCoeffs::ZERO; 4];
                    let ends = EndRates::Clamped { first, last };
                    let s = RotationSpline::with_ends(&times, &keys, ends, &mut storage).unwrap();
                    assert_eq!(s.angular_rate(times[0]), first);
                    assert_eq!(s.key_rate(0), Some(first));
                    assert_eq!(s.key_rate(4), Some(last));
                    assert_eq!(s.key_rate(5), None);
                    let end = s.segment_state(3, times[4]).unwrap();
                    assert!(max3(end.rate - last) <= 64.0 * EPS * 1.5, "{:?}", end.rate);
                    let (c1, c2, _) = jumps(&s);
                    assert!(c1 <= $c1 * EPS && c2 <= $c2 * EPS);
                }
            }

            #[test]
            fn mean_end_rates_are_the_first_and_last_segments_mean_rates() {
                let mut rng = R::new(8);
                let (times, keys) = keyframes(&mut rng, 6);
                let mut storage = [SegmentCoeffs::ZERO; 5];
                let s = RotationSpline::new(&times, &keys, &mut storage).unwrap();
                let mean = |i: usize| {
                    (keys[i].inverse() * keys[i + 1]).to_rotvec() / (times[i + 1] - times[i])
                };
                assert!(max3(s.key_rate(0).unwrap() - mean(0)) <= 4.0 * EPS * max3(mean(0)));
                assert!(max3(s.key_rate(5).unwrap() - mean(4)) <= 4.0 * EPS * max3(mean(4)));
            }

            #[test]
            fn extrapolates_with_the_end_cubics() {
                let mut rng = R::new(9);
                let (times, keys) = keyframes(&mut rng, 4);
                let mut storage = [SegmentCoeffs::ZERO; 3];
                let s = RotationSpline::new(&times, &keys, &mut storage).unwrap();
                for dt in [0.01, 0.5, 3.0] {
                    assert_eq!(
                        s.state(times[0] - dt),
                        s.segment_state(0, times[0] - dt).unwrap()
                    );
                    assert_eq!(
                        s.state(times[3] + dt),
                        s.segment_state(2, times[3] + dt).unwrap()
                    );
                }
                assert_eq!(s.segment(Real::NAN), 0);
                assert_eq!(s.state(Real::NAN), s.state(times[0]));
                assert_eq!(s.at(Real::NAN), keys[0]);
                assert_eq!(s.segment(times[3]), 2);
                assert_eq!(s.segment(times[1]), 1);
                assert!(s.segment_state(3, 0.0).is_none());
            }

            #[test]
            fn rejects_bad_input_with_typed_errors() {
                let k = [
                    Rotation::IDENTITY,
                    Rotation::from_rotation_x(1.0),
                    Rotation::IDENTITY,
                ];
                let mut st = [SegmentCoeffs::ZERO; 4];
                assert_eq!(
                    RotationSpline::new(&[0.0, 1.0], &k, &mut st),
                    Err(Error::LengthMismatch {
                        expected: 2,
                        found: 3
                    })
                );
                assert!(matches!(
                    RotationSpline::new(&[0.0], &k[..1], &mut st),
                    Err(Error::OutOfRange { .. })
                ));
                assert!(matches!(
                    RotationSpline::new(&[], &[], &mut st),
                    Err(Error::OutOfRange { .. })
                ));
                for bad in [
                    [0.0, 1.0, 1.0],
                    [0.0, 2.0, 1.0],
                    [-Real::MAX, Real::MAX, Real::MAX],
                ] {
                    assert!(
                        matches!(
                            RotationSpline::new(&bad, &k, &mut st),
                            Err(Error::OutOfRange { .. })
                        ),
                        "{bad:?}"
                    );
                }
                assert_eq!(
                    RotationSpline::new(&[0.0, Real::NAN, 2.0], &k, &mut st),
                    Err(Error::NonFinite)
                );
                assert_eq!(
                    RotationSpline::new(&[0.0, 1.0, Real::INFINITY], &k, &mut st),
                    Err(Error::NonFinite)
                );
                let nan =
                    Rotation::from_quat_unchecked(p::Quat::from_xyzw(Real::NAN, 0.0, 0.0, 1.0));
                assert_eq!(
                    RotationSpline::new(&[0.0, 1.0, 2.0], &[k[0], nan, k[2]], &mut st),
                    Err(Error::NonFinite)
                );
                let ends = EndRates::Clamped {
                    first: Vec3::ZERO,
                    last: Vec3::new(0.0, Real::NAN, 0.0),
                };
                assert_eq!(
                    RotationSpline::with_ends(&[0.0, 1.0, 2.0], &k, ends, &mut st),
                    Err(Error::NonFinite)
                );
                assert_eq!(
                    RotationSpline::new(&[0.0, 1.0, 2.0], &k, &mut st[..1]),
                    Err(Error::StorageTooSmall {
                        needed: 2,
                        found: 1
                    })
                );
                // Longer storage is fine; only the first `coeffs_len` entries are used.
                let s = RotationSpline::new(&[0.0, 1.0, 2.0], &k, &mut st).unwrap();
                assert_eq!(s.coeffs().len(), 2);
                assert_eq!(RotationSpline::coeffs_len(0), 0);
                assert_eq!(RotationSpline::coeffs_len(1), 0);
                assert_eq!(RotationSpline::coeffs_len(9), 8);
            }

            #[test]
            fn wildly_uneven_times_give_a_c2_curve_or_not_converged() {
                // Keys half a turn apart at tiny, wildly uneven intervals: whatever Newton
                // returns is either an error or a curve that meets its residual.
                let mut rng = R::new(10);
                let (mut converged, mut worst) = (0, 0.0f64);
                let mut refused = Vec::new();
                for _ in 0..50 {
                    let n = 8;
                    let mut times = vec![0.0 as Real];
                    for _ in 1..n {
                        let dt = (10.0f64).powf(rng.uniform(-4.0, 1.0)) as Real;
                        times.push(times.last().unwrap() + dt);
                    }
                    let keys: Vec<Rotation> = (0..n).map(|_| rotation(&mut rng)).collect();
                    let mut storage = vec![SegmentCoeffs::ZERO; n - 1];
                    match RotationSpline::new(&times, &keys, &mut storage) {
                        Ok(s) => {
                            let (c1, c2, at_keys) = jumps(&s);
                            converged += 1;
                            worst = worst.max(c2);
                            assert!(s.residual() <= RotationSpline::RESIDUAL_TOLERANCE);
                            assert!(
                                // The residual is relative to the largest term of the
                                // equations (6|r|/h² for the shortest h), which exceeds the
                                // largest acceleration here: the jump relative to that is
                                // larger than on even times (measured 132ε in f32).
                                c1 <= $c1 * EPS
                                    && c2 <= 4.0 * $c2 * EPS
                                    && at_keys <= $key_bound * EPS,
                                "{:.1}ε {:.1}ε {:.1}ε",
                                c1 / EPS,
                                c2 / EPS,
                                at_keys / EPS
                            );
                        }
                        Err(Error::NotConverged { residual }) => {
                            assert!(
                                residual > RotationSpline::RESIDUAL_TOLERANCE as f64
                                    || residual.is_nan()
                            );
                            refused.push(residual);
                        }
                        Err(e) => panic!("{e}"),
                    }
                }
                println!(
                    "measured {}: {converged} of 50 splines with intervals 1e-4 .. 10 converged, \
                     acceleration jump up to {:.1}ε; NotConverged residuals {:?}",
                    stringify!($name),
                    worst / EPS,
                    refused
                );
            }

            #[test]
            fn equations_that_overflow_are_not_converged_never_a_curve() {
                // Intervals so short that 6r/h² overflows: no residual can be computed.
                let h = Real::MIN_POSITIVE * 1e3;
                let times = [0.0, h, 2.0 * h, 3.0 * h];
                let keys = [0.0, 1.0, 2.0, 3.0].map(Rotation::from_rotation_x);
                let mut st = [SegmentCoeffs::ZERO; 3];
                match RotationSpline::new(&times, &keys, &mut st) {
                    Err(Error::NotConverged { residual }) => assert!(!residual.is_finite()),
                    other => panic!("{other:?}"),
                }
                let e = RotationSpline::new(&times, &keys, &mut st).unwrap_err();
                assert!(e.to_string().starts_with("solver did not converge"), "{e}");
            }

            #[cfg(feature = "alloc")]
            #[test]
            fn the_owned_spline_is_the_borrowed_one() {
                let mut rng = R::new(11);
                let (times, keys) = keyframes(&mut rng, 7);
                let mut storage = [SegmentCoeffs::ZERO; 6];
                let s = RotationSpline::new(&times, &keys, &mut storage).unwrap();
                let o = p::OwnedRotationSpline::new(&times, &keys).unwrap();
                assert_eq!(o.as_spline(), s);
                for i in 0..40 {
                    let t = times[0] - 1.0 + i as Real * 0.25;
                    assert_eq!(o.state(t), s.state(t));
                    assert_eq!(o.at(t), s.at(t));
                    assert_eq!(o.angular_rate(t), s.angular_rate(t));
                    assert_eq!(o.angular_acceleration(t), s.angular_acceleration(t));
                }
                assert_eq!(
                    p::OwnedRotationSpline::new(&times[..2], &keys),
                    Err(Error::LengthMismatch {
                        expected: 2,
                        found: 7
                    })
                );
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(64))]
                #[test]
                fn key_signs_do_not_change_the_curve(seed in any::<u64>(), n in 2usize..9,
                        flips in any::<u16>(), u in 0.0..1.0f64) {
                    let mut rng = R::new(seed);
                    let (times, keys) = keyframes(&mut rng, n);
                    let flipped: Vec<Rotation> = keys
                        .iter()
                        .enumerate()
                        .map(|(i, k)| if flips & (1 << i) != 0 {
                            Rotation::from_quat_unchecked(-k.to_quat())
                        } else {
                            *k
                        })
                        .collect();
                    let mut s1 = vec![SegmentCoeffs::ZERO; n - 1];
                    let mut s2 = vec![SegmentCoeffs::ZERO; n - 1];
                    let a = RotationSpline::new(&times, &keys, &mut s1).unwrap();
                    let b = RotationSpline::new(&times, &flipped, &mut s2).unwrap();
                    let span = times[n - 1] - times[0];
                    let t = times[0] - 0.2 * span + (1.4 * u) as Real * span;
                    let (x, y) = (a.state(t), b.state(t));
                    prop_assert_eq!(x.rate, y.rate);
                    prop_assert_eq!(x.acceleration, y.acceleration);
                    let (qx, qy) = (x.rotation.to_quat(), y.rotation.to_quat());
                    prop_assert!(qx == qy || qx == -qy, "{:?} {:?}", qx, qy);
                }

                #[test]
                fn the_spline_passes_through_every_key(seed in any::<u64>(), n in 2usize..12) {
                    let mut rng = R::new(seed);
                    let (times, keys) = keyframes(&mut rng, n);
                    let mut st = vec![SegmentCoeffs::ZERO; n - 1];
                    let s = RotationSpline::new(&times, &keys, &mut st).unwrap();
                    let (c1, c2, at_keys) = jumps(&s);
                    prop_assert!(at_keys <= $key_bound * EPS, "keys {:e}", at_keys);
                    prop_assert!(c1 <= $c1 * EPS, "rate jump {:e}", c1);
                    prop_assert!(c2 <= $c2 * EPS, "acceleration jump {:e}", c2);
                }
            }
        }
    };
}

rotation_spline_tests!(f32, rot_core, f32, rot_core::glam::Vec3, keys: 8.0, c1: 8.0, c2: 64.0);
rotation_spline_tests!(f64, rot_core::f64, f64, rot_core::glam::DVec3, keys: 8.0, c1: 8.0, c2: 64.0);
