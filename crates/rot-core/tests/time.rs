//! Angular velocity, the exact step, the gyro integrators and Euler unwrapping: invariants as
//! proptest properties, the typed errors, both precisions from one macro.

use proptest::prelude::*;

macro_rules! time_tests {
    ($name:ident, $p:path, $real:ty, eps: $eps:expr) => {
        mod $name {
            use super::*;
            use p::{
                angular_velocities, integrate_delta_angles, integrate_rates, unwrap_euler,
                wrap_euler, DeltaAngleIntegrator, Quat, RateIntegrator, Rotation, Sampling, Vec3,
            };
            use rot_core::{Convention, DeltaAngleMethod, Error, RateFrame, RateMethod};
            use $p as p;
            type Real = $real;
            /// The machine epsilon of this precision, as f64.
            const EPS: f64 = $eps;
            const FRAMES: [RateFrame; 2] = [RateFrame::Body, RateFrame::World];

            /// The angle between two rotations, measured in f64.
            fn ang(a: Rotation, b: Rotation) -> f64 {
                let w = |r: Rotation| {
                    let [x, y, z, w] = r.to_xyzw();
                    rot_core::f64::Rotation::from_xyzw(x as f64, y as f64, z as f64, w as f64)
                        .unwrap()
                };
                w(a).angle_to(w(b))
            }
            fn dist(a: Vec3, b: Vec3) -> f64 {
                (a - b).length() as f64
            }

            prop_compose! {
                fn rotation()(x in -1.0..1.0f64, y in -1.0..1.0f64, z in -1.0..1.0f64,
                              w in -1.0..1.0f64) -> Rotation {
                    let q = Quat::from_xyzw(x as Real, y as Real, z as Real, w as Real);
                    Rotation::from_quat(q).unwrap_or(Rotation::IDENTITY)
                }
            }
            prop_compose! {
                fn vector(r: f64)(x in -r..r, y in -r..r, z in -r..r) -> Vec3 {
                    Vec3::new(x as Real, y as Real, z as Real)
                }
            }
            prop_compose! {
                fn convention()(i in 0usize..24) -> Convention {
                    Convention::ALL[i]
                }
            }

            proptest! {
                #[test]
                fn two_exact_steps_of_dt_are_one_of_2dt(a in rotation(), w in vector(10.0),
                        dt in 0.001..0.5f64, f in 0usize..2) {
                    let (dt, f) = (dt as Real, FRAMES[f]);
                    let two = a.integrate(w, dt, f).unwrap().integrate(w, dt, f).unwrap();
                    let one = a.integrate(w, 2.0 * dt, f).unwrap();
                    let tol = 16.0 * EPS * (1.0 + (w.length() * dt) as f64);
                    prop_assert!(ang(two, one) <= tol, "{} > {tol}", ang(two, one));
                }

                #[test]
                fn angular_velocity_inverts_the_exact_step(a in rotation(), w in vector(3.0),
                        dt in 0.05..1.0f64, f in 0usize..2) {
                    let (dt, f) = (dt as Real, FRAMES[f]);
                    prop_assume!((w.length() * dt) < 3.0);
                    let b = a.integrate(w, dt, f).unwrap();
                    let back = Rotation::angular_velocity(a, b, dt, f).unwrap();
                    // The rotation vector of a⁻¹b is accurate to a few ε absolutely (more
                    // near a half turn, where its length is ill-conditioned in |v|).
                    let tol = 64.0 * EPS / (dt as f64);
                    prop_assert!(dist(back, w) <= tol, "{} > {tol}", dist(back, w));
                }

                #[test]
                fn angular_velocity_ignores_quaternion_signs(a in rotation(), b in rotation(),
                        f in 0usize..2) {
                    let f = FRAMES[f];
                    let w = Rotation::angular_velocity(a, b, 0.5, f).unwrap();
                    let flipped = Rotation::angular_velocity(-a, b, 0.5, f).unwrap();
                    prop_assert_eq!(w, flipped);
                    prop_assert!(w.length() as f64 * 0.5 <= core::f64::consts::PI + 1e-6);
                }

                #[test]
                fn world_rate_is_the_body_rate_turned_by_the_attitude(a in rotation(),
                        w in vector(5.0), dt in 0.01..1.0f64) {
                    let dt = dt as Real;
                    let world = a * w;
                    let b1 = a.integrate(w, dt, RateFrame::Body).unwrap();
                    let b2 = a.integrate(world, dt, RateFrame::World).unwrap();
                    prop_assert!(ang(b1, b2) <= 16.0 * EPS * (1.0 + (w.length() * dt) as f64));
                    let qb = a.derivative(w, RateFrame::Body);
                    let qw = a.derivative(world, RateFrame::World);
                    prop_assert!(((qb - qw).length() as f64) <= 8.0 * EPS * (1.0 + w.length() as f64));
                    let wb = Rotation::angular_velocity(a, b1, dt, RateFrame::Body).unwrap();
                    let ww = Rotation::angular_velocity(a, b1, dt, RateFrame::World).unwrap();
                    prop_assert!(dist(a * wb, ww) <= 64.0 * EPS / (dt as f64));
                }

                #[test]
                fn derivative_round_trips(a in rotation(), w in vector(100.0), f in 0usize..2) {
                    let f = FRAMES[f];
                    let qdot = a.derivative(w, f);
                    let tol = 8.0 * EPS * (1.0 + w.length() as f64);
                    prop_assert!(dist(a.angular_velocity_from_derivative(qdot, f), w) <= tol);
                    prop_assert!((qdot.dot(a.to_quat()) as f64).abs() <= tol);
                    // The sign of q does not matter when q̇ has the same sign.
                    let neg = (-a).angular_velocity_from_derivative(-qdot, f);
                    prop_assert!(dist(neg, w) <= tol);
                }

                #[test]
                fn second_order_step_solves_a_linearly_varying_rate(a in rotation(),
                        w0 in vector(20.0), w1 in vector(20.0)) {
                    // Against the midpoint rule on 400 substeps of the linear rate (error of
                    // the reference ~ h²|ω|²|Δω|/(400²), far below the step's own O(h⁵)).
                    let h: Real = 0.01;
                    let mut s = RateIntegrator::new(a, RateMethod::SecondOrder);
                    s.update(w0, h).unwrap();
                    let got = s.update(w1, h).unwrap();
                    let n = 400;
                    let mut want = a;
                    for i in 0..n {
                        let u = (i as Real + 0.5) / n as Real;
                        want = want.integrate(w0 + (w1 - w0) * u, h / n as Real, RateFrame::Body)
                            .unwrap();
                    }
                    // The dropped terms of the rotation-vector equation are of order
                    // h⁵|ω|⁴... and h⁴|ω|²|Δω|/h: at most ~1e-6 here; a wrong sign or factor
                    // of the coning term errs by h²|ω₀×ω₁|/12 (up to 3e-2).
                    let wm = w0.length().max(w1.length()) as f64;
                    let bound = (h as f64).powi(4) * wm * wm * wm * wm / 10.0 + 400.0 * EPS;
                    prop_assert!(ang(got, want) <= bound, "{} > {bound}", ang(got, want));
                }

                #[test]
                fn slice_integrators_match_the_streaming_ones(a in rotation(),
                        ws in proptest::collection::vec(vector(5.0), 1..20),
                        gaps in proptest::collection::vec(0.001..0.1f64, 20)) {
                    let n = ws.len();
                    let mut times = vec![0.0 as Real; n];
                    for i in 1..n {
                        times[i] = times[i - 1] + gaps[i] as Real;
                    }
                    for m in [RateMethod::ZeroOrderHold, RateMethod::SecondOrder] {
                        let mut out = vec![Rotation::IDENTITY; n];
                        integrate_rates(a, &ws, Sampling::Times(&times), m, &mut out).unwrap();
                        let mut s = RateIntegrator::new(a, m);
                        prop_assert_eq!(out[0], a);
                        for k in 0..n - 1 {
                            let got = match m {
                                RateMethod::ZeroOrderHold => s.update(ws[k], times[k + 1] - times[k]),
                                RateMethod::SecondOrder => {
                                    if k == 0 {
                                        s.update(ws[0], 1.0).unwrap();
                                    }
                                    s.update(ws[k + 1], times[k + 1] - times[k])
                                }
                            };
                            prop_assert_eq!(out[k + 1], got.unwrap());
                        }
                        let mut fixed = vec![Rotation::IDENTITY; n];
                        let mut even = vec![0.0 as Real; n];
                        for (i, t) in even.iter_mut().enumerate() {
                            *t = i as Real * 0.01;
                        }
                        integrate_rates(a, &ws, Sampling::Period(0.01), m, &mut fixed).unwrap();
                        integrate_rates(a, &ws, Sampling::Times(&even), m, &mut out).unwrap();
                        for (x, y) in fixed.iter().zip(&out) {
                            prop_assert!(ang(*x, *y) <= 64.0 * EPS);
                        }
                    }
                    for m in [DeltaAngleMethod::Uncorrected, DeltaAngleMethod::Coning] {
                        let mut out = vec![Rotation::IDENTITY; n];
                        integrate_delta_angles(a, &ws, m, &mut out).unwrap();
                        let mut s = DeltaAngleIntegrator::new(a, m);
                        for (d, o) in ws.iter().zip(&out) {
                            prop_assert_eq!(*o, s.update(*d).unwrap());
                        }
                    }
                }

                #[test]
                fn angular_velocities_of_a_constant_rate_are_that_rate(a in rotation(),
                        w in vector(3.0), gaps in proptest::collection::vec(0.01..0.3f64, 2..12),
                        flips in proptest::collection::vec(any::<bool>(), 12), f in 0usize..2) {
                    let f = FRAMES[f];
                    let n = gaps.len();
                    let mut times = vec![0.0 as Real; n];
                    for i in 1..n {
                        times[i] = times[i - 1] + gaps[i] as Real;
                    }
                    // q(t) = a·exp(ω t/2), each with a random sign.
                    let rots: Vec<Rotation> = times.iter().zip(&flips).map(|(&t, &flip)| {
                        let r = if t == 0.0 { a } else { a.integrate(w, t, RateFrame::Body).unwrap() };
                        if flip { -r } else { r }
                    }).collect();
                    let mut out = vec![Vec3::ZERO; n];
                    angular_velocities(&times, &rots, f, &mut out).unwrap();
                    for (r, o) in rots.iter().zip(&out) {
                        let want = match f { RateFrame::Body => w, RateFrame::World => *r * w };
                        prop_assert!(dist(*o, want) <= 64.0 * EPS / 0.01 * (1.0 + w.length() as f64));
                    }
                }

                #[test]
                fn unwrapped_triples_are_the_same_rotations_and_continuous(c in convention(),
                        start in vector(3.0), rate in vector(1.0), n in 2usize..200) {
                    // A straight path in Euler space (its middle angle may cross its limits),
                    // sampled every 0.02 s and given in canonical form.
                    let path: Vec<[Real; 3]> = (0..n).map(|k| {
                        let t = k as Real * 0.02;
                        (start + rate * t).to_array()
                    }).collect();
                    let rots: Vec<Rotation> =
                        path.iter().map(|e| Rotation::from_euler(c, *e).unwrap()).collect();
                    let canonical: Vec<[Real; 3]> = rots.iter().map(|r| r.to_euler(c).angles).collect();
                    let mut angles = canonical.clone();
                    unwrap_euler(c, &mut angles).unwrap();
                    for (r, e) in rots.iter().zip(&angles) {
                        let back = Rotation::from_euler(c, *e).unwrap();
                        prop_assert!(ang(*r, back) <= 64.0 * EPS * (1.0 + e[0].abs().max(e[2].abs()) as f64));
                    }
                    // Away from gimbal lock, consecutive triples differ as little as the path's
                    // (|rate|·0.02 ≤ 0.035 per angle), up to the conditioning of the first and
                    // third angles there.
                    let margin = |e: &[Real; 3]| {
                        let (s, co) = (e[1] as f64).sin_cos();
                        if c.is_proper() { s.abs() } else { co.abs() }
                    };
                    for (k, w) in angles.windows(2).enumerate() {
                        let m = margin(&w[0]).min(margin(&w[1]));
                        if m < 1e-3 {
                            continue;
                        }
                        let step = rate.abs().max_element() as f64 * 0.02;
                        for i in 0..3 {
                            let d = (w[1][i] - w[0][i]).abs() as f64;
                            prop_assert!(d <= step + 1e3 * EPS / m,
                                "sample {k}, angle {i}: jump {d} (path step {step}, margin {m})");
                        }
                    }
                    // Wrapping the unwrapped series gives the canonical one back (the ends of
                    // [−π, π] are one angle; at gimbal lock only the rotation is the same).
                    let mut wrapped = angles.clone();
                    wrap_euler(c, &mut wrapped).unwrap();
                    for (x, y) in wrapped.iter().zip(&canonical) {
                        if margin(y) < 1e-3 {
                            continue;
                        }
                        for i in 0..3 {
                            let d = ((x[i] - y[i]) as f64).rem_euclid(core::f64::consts::TAU);
                            let d = d.min(core::f64::consts::TAU - d);
                            prop_assert!(d <= 1e3 * EPS / margin(y), "{x:?} vs {y:?}");
                        }
                    }
                }

                #[test]
                fn wrap_gives_the_canonical_angles_of_to_euler(c in convention(),
                        e in vector(10.0)) {
                    let e = e.to_array();
                    let mut w = [e];
                    wrap_euler(c, &mut w).unwrap();
                    let r = Rotation::from_euler(c, e).unwrap();
                    let canon = r.to_euler(c);
                    prop_assert!(ang(Rotation::from_euler(c, w[0]).unwrap(), r) <= 64.0 * EPS);
                    let b = w[0][1];
                    if c.is_proper() {
                        prop_assert!((0.0..=core::f64::consts::PI as Real).contains(&b));
                    } else {
                        prop_assert!(b.abs() <= core::f64::consts::FRAC_PI_2 as Real);
                    }
                    let (s, co) = (b as f64).sin_cos();
                    let m = if c.is_proper() { s.abs() } else { co.abs() };
                    if m > 1e-3 {
                        for i in 0..3 {
                            prop_assert!(w[0][i].abs() <= core::f64::consts::PI as Real);
                            let d = ((w[0][i] - canon.angles[i]) as f64).rem_euclid(core::f64::consts::TAU);
                            let d = d.min(core::f64::consts::TAU - d);
                            prop_assert!(d <= 1e3 * EPS / m, "{:?} vs {:?}", w[0], canon.angles);
                        }
                    }
                }
            }

            #[test]
            fn unwrap_at_gimbal_lock_keeps_the_previous_split() {
                for c in Convention::ALL {
                    let lock = if c.is_proper() { [0.0, core::f64::consts::PI] } else {
                        [core::f64::consts::FRAC_PI_2, -core::f64::consts::FRAC_PI_2]
                    };
                    for b in lock {
                        let b = b as Real;
                        // A sample near lock, then one at lock (as to_euler reports it).
                        let prev = [0.4 as Real, b + if c.is_proper() && b == 0.0 { 0.01 } else { -0.01 * b.signum() }, 0.3];
                        let r = Rotation::from_euler(c, [0.45, b, 0.32]).unwrap();
                        let at = r.to_euler(c);
                        assert!(at.gimbal_lock, "{c}: not at lock");
                        let mut seq = [prev, at.angles];
                        unwrap_euler(c, &mut seq).unwrap();
                        let back = Rotation::from_euler(c, seq[1]).unwrap();
                        assert!(ang(back, r) <= 64.0 * EPS, "{c} b={b}: {:?} is another rotation", seq[1]);
                        // The split a ∓ c of the previous sample is kept, so the locked sample
                        // stays next to it (within the change of the defined combination).
                        for i in [0, 2] {
                            assert!((seq[1][i] - prev[i]).abs() <= 0.05, "{c} b={b}: {:?} after {prev:?}", seq[1]);
                        }
                    }
                }
            }

            #[test]
            fn exact_step_is_unit_for_any_angle() {
                let a = Rotation::from_rotation_x(0.3);
                let mut worst = 0.0f64;
                for e in -30..=30 {
                    let w = Vec3::new(1.0, -2.0, 0.5) * (10.0 as Real).powi(e);
                    for f in FRAMES {
                        for dt in [1e-3 as Real, 1.0, 1e3] {
                            if let Ok(b) = a.integrate(w, dt, f) {
                                worst = worst.max(((b.to_quat().length() - 1.0) as f64).abs());
                            }
                        }
                    }
                }
                eprintln!("[{}] exact step, worst | |q| − 1 |: {worst:.2e}", stringify!($name));
                assert!(worst <= 2.0 * EPS);
            }

            #[test]
            fn angular_velocity_keeps_its_accuracy_at_tiny_angles() {
                // Relative to the rate, from a key whose product with the step is exact
                // (the identity): no acos, which would lose half the digits.
                let mut worst = 0.0f64;
                for e in 1..30 {
                    let theta = (10.0 as Real).powi(-e);
                    if theta < Real::MIN_POSITIVE * 1e3 {
                        break;
                    }
                    let w = Vec3::new(0.6, -0.8, 0.0) * theta;
                    let b = Rotation::from_rotvec(w).unwrap();
                    let got = Rotation::angular_velocity(Rotation::IDENTITY, b, 1.0, RateFrame::Body).unwrap();
                    worst = worst.max(dist(got, w) / (w.length() as f64));
                }
                eprintln!("[{}] angular velocity at tiny angles, worst relative error {worst:.2e}", stringify!($name));
                assert!(worst <= 4.0 * EPS);
            }

            #[test]
            fn typed_errors_and_unchanged_state() {
                let a = Rotation::from_rotation_x(0.3);
                let w = Vec3::new(0.1, 0.2, 0.3);
                let nan = Real::NAN;
                assert_eq!(a.integrate(w, 0.0, RateFrame::Body), Err(Error::OutOfRange { what: "dt must be > 0" }));
                assert_eq!(a.integrate(w, -1.0, RateFrame::World).unwrap_err(), Error::OutOfRange { what: "dt must be > 0" });
                assert_eq!(a.integrate(w, nan, RateFrame::Body), Err(Error::NonFinite));
                assert_eq!(a.integrate(Vec3::new(nan, 0.0, 0.0), 0.1, RateFrame::Body), Err(Error::NonFinite));
                assert_eq!(a.integrate(Vec3::splat(Real::MAX), Real::MAX, RateFrame::Body), Err(Error::NonFinite));
                assert_eq!(Rotation::angular_velocity(a, a, 0.0, RateFrame::Body), Err(Error::OutOfRange { what: "dt must be > 0" }));
                assert_eq!(Rotation::angular_velocity(a, a, Real::INFINITY, RateFrame::Body), Err(Error::NonFinite));

                let rots = [a, a, a];
                let mut out = [Vec3::ONE; 3];
                assert_eq!(angular_velocities(&[0.0, 1.0, 1.0], &rots, RateFrame::Body, &mut out),
                    Err(Error::OutOfRange { what: "times must be strictly increasing" }));
                assert_eq!(angular_velocities(&[0.0, 2.0, 1.0], &rots, RateFrame::Body, &mut out),
                    Err(Error::OutOfRange { what: "times must be strictly increasing" }));
                assert_eq!(angular_velocities(&[0.0, 1.0], &rots, RateFrame::Body, &mut out),
                    Err(Error::LengthMismatch { expected: 2, found: 3 }));
                assert_eq!(angular_velocities(&[0.0, 1.0, 2.0], &rots, RateFrame::Body, &mut out[..2]),
                    Err(Error::LengthMismatch { expected: 3, found: 2 }));
                assert_eq!(angular_velocities(&[0.0], &rots[..1], RateFrame::Body, &mut out[..1]),
                    Err(Error::OutOfRange { what: "angular velocities need at least two samples" }));
                assert_eq!(angular_velocities(&[0.0, nan, 2.0], &rots, RateFrame::Body, &mut out), Err(Error::NonFinite));
                assert_eq!(out, [Vec3::ONE; 3]);

                for m in [RateMethod::ZeroOrderHold, RateMethod::SecondOrder] {
                    let mut s = RateIntegrator::new(a, m);
                    s.update(w, 0.01).unwrap();
                    let before = s;
                    assert_eq!(s.update(Vec3::new(0.0, Real::INFINITY, 0.0), 0.01), Err(Error::NonFinite));
                    assert_eq!(s.update(w, 0.0), Err(Error::OutOfRange { what: "dt must be > 0" }));
                    assert_eq!(s.update(w, nan), Err(Error::NonFinite));
                    assert_eq!(s, before);
                    let mut out = [Rotation::IDENTITY; 3];
                    let bad = [w, Vec3::new(nan, 0.0, 0.0), w];
                    assert_eq!(integrate_rates(a, &bad, Sampling::Period(0.1), m, &mut out), Err(Error::NonFinite));
                    assert_eq!(integrate_rates(a, &[w; 3], Sampling::Period(0.0), m, &mut out),
                        Err(Error::OutOfRange { what: "dt must be > 0" }));
                    assert_eq!(integrate_rates(a, &[w; 3], Sampling::Times(&[0.0, 0.1, 0.1]), m, &mut out),
                        Err(Error::OutOfRange { what: "times must be strictly increasing" }));
                    assert_eq!(integrate_rates(a, &[w; 3], Sampling::Times(&[0.0, 0.1]), m, &mut out),
                        Err(Error::LengthMismatch { expected: 3, found: 2 }));
                    assert_eq!(integrate_rates(a, &[w; 2], Sampling::Period(0.1), m, &mut out),
                        Err(Error::LengthMismatch { expected: 2, found: 3 }));
                    let huge = [Vec3::splat(Real::MAX), Vec3::splat(Real::MAX)];
                    assert_eq!(integrate_rates(a, &huge, Sampling::Period(10.0), m, &mut out[..2]), Err(Error::NonFinite));
                    assert_eq!(out, [Rotation::IDENTITY; 3]);
                    assert_eq!(integrate_rates(a, &[], Sampling::Period(0.1), m, &mut []), Ok(()));
                }
                for m in [DeltaAngleMethod::Uncorrected, DeltaAngleMethod::Coning] {
                    let mut s = DeltaAngleIntegrator::new(a, m);
                    s.update(w).unwrap();
                    let before = s;
                    assert_eq!(s.update(Vec3::new(0.0, 0.0, nan)), Err(Error::NonFinite));
                    assert_eq!(s, before);
                    let mut out = [Rotation::IDENTITY; 2];
                    assert_eq!(integrate_delta_angles(a, &[w, Vec3::splat(nan)], m, &mut out), Err(Error::NonFinite));
                    assert_eq!(integrate_delta_angles(a, &[w], m, &mut out), Err(Error::LengthMismatch { expected: 1, found: 2 }));
                    assert_eq!(out, [Rotation::IDENTITY; 2]);
                }
                let mut e = [[0.1 as Real, 0.2, 0.3], [nan, 0.0, 0.0]];
                let before = e;
                assert_eq!(unwrap_euler(Convention::YAW_PITCH_ROLL, &mut e), Err(Error::NonFinite));
                assert_eq!(wrap_euler(Convention::YAW_PITCH_ROLL, &mut e), Err(Error::NonFinite));
                assert_eq!(e[0], before[0]);
                assert!(e[1][0].is_nan());
                assert_eq!(unwrap_euler(Convention::YAW_PITCH_ROLL, &mut []), Ok(()));
            }

            #[test]
            fn angular_velocities_are_second_order_inside_and_first_at_the_ends() {
                // A coning motion (docs/derivations.md) at uneven times: interior errors fall
                // by 4 when the spacing halves, the one-sided ends by 2.
                let (beta, om) = (0.3f64, 2.0f64);
                let q = |t: f64| {
                    let (s, c) = (0.5 * beta).sin_cos();
                    Rotation::from_xyzw((s * (om * t).cos()) as Real, (s * (om * t).sin()) as Real, 0.0, c as Real).unwrap()
                };
                let rate = |t: f64| {
                    let (sb, cb) = beta.sin_cos();
                    Vec3::new((-om * sb * (om * t).sin()) as Real, (om * sb * (om * t).cos()) as Real, (om * (cb - 1.0)) as Real)
                };
                let errs = |h: f64| {
                    let times: Vec<Real> = (0..21).map(|k| (k as f64 * h * (1.0 + 0.3 * (k % 2) as f64 / (k as f64 + 1.0))) as Real).collect();
                    let rots: Vec<Rotation> = times.iter().map(|&t| q(t as f64)).collect();
                    let mut out = vec![Vec3::ZERO; 21];
                    angular_velocities(&times, &rots, RateFrame::Body, &mut out).unwrap();
                    let e: Vec<f64> = times.iter().zip(&out).map(|(&t, o)| dist(*o, rate(t as f64))).collect();
                    (e[0], e[1..20].iter().cloned().fold(0.0, f64::max))
                };
                let (end1, mid1) = errs(0.02);
                let (end2, mid2) = errs(0.01);
                eprintln!("[{}] angular_velocities: interior {mid1:.3e} → {mid2:.3e}, end {end1:.3e} → {end2:.3e}", stringify!($name));
                assert!((mid1 / mid2 - 4.0).abs() < 0.5, "interior ratio {}", mid1 / mid2);
                assert!((end1 / end2 - 2.0).abs() < 0.25, "end ratio {}", end1 / end2);
            }
        }
    };
}

time_tests!(f32_tests, rot_core, f32, eps: f32::EPSILON as f64);
time_tests!(f64_tests, rot_core::f64, f64, eps: f64::EPSILON);
