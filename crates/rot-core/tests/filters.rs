//! The Madgwick and Mahony filters: their guards (zero gyroscope, accelerometer and
//! magnetometer readings, a zero gradient), the typed errors (non-finite readings, `dt ≤ 0`,
//! gains, lengths) with the state unchanged, `run` against the per-sample updates, and unit
//! attitudes along long runs, as proptest properties; both precisions from one macro.

use proptest::prelude::*;

macro_rules! filter_tests {
    ($name:ident, $p:path, $real:ty, eps: $eps:expr, huge: $huge:expr) => {
        mod $name {
            use super::*;
            use p::{Madgwick, Mahony, Quat, Rotation, Vec3};
            use rot_core::{AttitudeFilter, Error, FilterStep, RateFrame};
            use $p as p;
            type Real = $real;
            const EPS: Real = $eps;
            /// A finite reading whose squared length overflows.
            const HUGE: Real = $huge;
            const STEPS: [FilterStep; 2] = [FilterStep::FirstOrder, FilterStep::Exact];

            /// Either filter, so each property runs on both.
            #[derive(Clone, Copy, Debug, PartialEq)]
            enum F {
                Madgwick(Madgwick),
                Mahony(Mahony),
            }
            impl F {
                fn update(&mut self, g: Vec3, a: Vec3, m: Option<Vec3>, dt: Real) -> Result<Rotation, Error> {
                    match (self, m) {
                        (F::Madgwick(f), None) => f.update(g, a, dt),
                        (F::Madgwick(f), Some(m)) => f.update_marg(g, a, m, dt),
                        (F::Mahony(f), None) => f.update(g, a, dt),
                        (F::Mahony(f), Some(m)) => f.update_marg(g, a, m, dt),
                    }
                }
                fn run(&mut self, g: &[Vec3], a: &[Vec3], m: Option<&[Vec3]>, dt: Real, out: &mut [Rotation]) -> Result<(), Error> {
                    match self {
                        F::Madgwick(f) => f.run(g, a, m, dt, out),
                        F::Mahony(f) => f.run(g, a, m, dt, out),
                    }
                }
                fn attitude(&self) -> Rotation {
                    match self {
                        F::Madgwick(f) => f.attitude(),
                        F::Mahony(f) => f.attitude(),
                    }
                }
            }
            /// Both filters with ahrs' default gains (Mahony with a non-zero bias), at `q`.
            fn both(q: Rotation, step: FilterStep) -> [F; 2] {
                [
                    F::Madgwick(Madgwick::new(0.041).unwrap().with_attitude(q).with_step(step)),
                    F::Mahony(
                        Mahony::new(1.0, 0.3)
                            .unwrap()
                            .with_attitude(q)
                            .with_bias(Vec3::new(0.01, -0.02, 0.03))
                            .with_step(step),
                    ),
                ]
            }
            /// Every filter of `both` with every step, at `q`.
            fn all(q: Rotation) -> Vec<F> {
                STEPS.iter().flat_map(|&s| both(q, s)).collect()
            }
            /// The filter of the same kind and step with no correction at all (gains 0, no bias).
            fn gyro_only(f: &F) -> F {
                match f {
                    F::Madgwick(x) => F::Madgwick(
                        Madgwick::new(0.0).unwrap().with_attitude(x.attitude()).with_step(x.step()),
                    ),
                    F::Mahony(x) => F::Mahony(
                        Mahony::new(0.0, 0.0).unwrap().with_attitude(x.attitude()).with_step(x.step()),
                    ),
                }
            }
            fn q0() -> Rotation {
                Rotation::from_rotation_z(0.7) * Rotation::from_rotation_x(-0.3)
            }
            const GYR: Vec3 = Vec3::new(0.3, -0.2, 0.5);
            const ACC: Vec3 = Vec3::new(0.5, 1.0, 9.5);
            const MAG: Vec3 = Vec3::new(20.0, -3.0, -40.0);

            #[test]
            fn zero_gyroscope_leaves_the_state_unchanged() {
                for f in all(q0()) {
                    for m in [None, Some(MAG), Some(Vec3::ZERO)] {
                        for acc in [ACC, Vec3::ZERO] {
                            let mut g = f;
                            assert_eq!(g.update(Vec3::ZERO, acc, m, 0.01), Ok(q0()));
                            assert_eq!(g, f, "the whole state, bias included");
                        }
                    }
                }
            }

            #[test]
            fn zero_accelerometer_skips_the_correction() {
                for f in all(q0()) {
                    for m in [None, Some(MAG)] {
                        let (mut a, mut b) = (f, gyro_only(&f));
                        // Mahony's bias is neither used nor updated without an accelerometer
                        // reading (as ahrs): the raw rate is integrated.
                        assert_eq!(a.update(GYR, Vec3::ZERO, m, 0.01), b.update(GYR, ACC, None, 0.01));
                        if let (F::Mahony(x), F::Mahony(y)) = (f, a) {
                            assert_eq!(x.bias(), y.bias());
                        }
                    }
                }
            }

            #[test]
            fn zero_magnetometer_is_the_imu_update() {
                for f in all(q0()) {
                    let (mut a, mut b) = (f, f);
                    assert_eq!(a.update(GYR, ACC, Some(Vec3::ZERO), 0.01), b.update(GYR, ACC, None, 0.01));
                    assert_eq!(a, b);
                }
            }

            #[test]
            fn madgwick_zero_gradient_skips_the_correction() {
                // At the identity, gravity measured straight down: f = [0, 0, 2] but Jᵀf = 0.
                for step in STEPS {
                    let f = Madgwick::new(0.5).unwrap().with_step(step);
                    let (mut a, mut b) = (F::Madgwick(f), gyro_only(&F::Madgwick(f)));
                    let down = Vec3::new(0.0, 0.0, -9.81);
                    let q = a.update(GYR, down, None, 0.01).unwrap();
                    assert_eq!(Ok(q), b.update(GYR, down, None, 0.01));
                    assert!(q.to_quat().is_finite());
                }
            }

            #[test]
            fn exact_step_without_correction_is_the_time_layers_step() {
                // Gravity exactly where a yawed attitude predicts it (f = 0 and ω_mes = 0
                // exactly, no bias): the step is q·exp(ω dt/2) bit for bit.
                let q = Rotation::from_rotation_z(0.7);
                let filters = [
                    F::Madgwick(Madgwick::new(0.041).unwrap().with_attitude(q).with_step(FilterStep::Exact)),
                    F::Mahony(Mahony::new(1.0, 0.3).unwrap().with_attitude(q).with_step(FilterStep::Exact)),
                ];
                let expected = q.integrate(GYR, 0.01, RateFrame::Body).unwrap();
                for mut f in filters {
                    assert_eq!(f.update(GYR, Vec3::new(0.0, 0.0, 9.81), None, 0.01), Ok(expected));
                }
            }

            /// At rest at the attitude `truth`, the filter started at the identity settles on
            /// `truth` when the field is modelled along `field_axis` in its world (z up).
            fn settles_on(f: F, truth: Rotation, field: Vec3) -> Real {
                let mut f = f;
                let acc = truth.inverse() * Vec3::new(0.0, 0.0, 9.81);
                let mag = truth.inverse() * field;
                // A gyroscope that reads a tiny rate (an exactly zero reading is a no-op).
                let gyr = Vec3::new(1e-6, 0.0, 0.0);
                for _ in 0..20_000 {
                    f.update(gyr, acc, Some(mag), 0.01).unwrap();
                }
                f.attitude().angle_to(truth)
            }

            #[test]
            fn madgwick_world_is_north_west_up() {
                // The field's horizontal part along world +x, down-dipping: x = north, z = up.
                let truth = Rotation::from_rotation_z(2.0) * Rotation::from_rotation_y(0.4);
                let field = Vec3::new(20.0, 0.0, -40.0);
                let f = F::Madgwick(Madgwick::new(0.1).unwrap());
                let e = settles_on(f, truth, field);
                assert!(e < 2e-3, "{e}");
                // The same readings do not bring Mahony there: its field is along +y.
                let h = F::Mahony(Mahony::new(1.0, 0.3).unwrap());
                assert!(settles_on(h, truth, field) > 1.5);
            }

            #[test]
            fn mahony_world_is_east_north_up() {
                let truth = Rotation::from_rotation_z(2.0) * Rotation::from_rotation_y(0.4);
                let field = Vec3::new(0.0, 20.0, -40.0);
                let h = F::Mahony(Mahony::new(1.0, 0.3).unwrap());
                let e = settles_on(h, truth, field);
                assert!(e < 1e-4, "{e}");
                let f = F::Madgwick(Madgwick::new(0.1).unwrap());
                assert!(settles_on(f, truth, field) > 1.5);
            }

            #[test]
            fn a_reading_whose_square_overflows_keeps_its_direction() {
                for f in all(q0()) {
                    let (mut a, mut b) = (f, f);
                    let qa = a.update(GYR, ACC * (HUGE / 10.0), Some(MAG * (HUGE / 40.0)), 0.01).unwrap();
                    let qb = b.update(GYR, ACC, Some(MAG), 0.01).unwrap();
                    assert!(qa.angle_to(qb) < 8.0 * EPS, "{qa:?} {qb:?}");
                }
            }

            #[test]
            fn non_finite_readings_and_dt_are_rejected_with_the_state_unchanged() {
                let bad = [Real::NAN, Real::INFINITY, -Real::INFINITY];
                for f in all(q0()) {
                    for &x in &bad {
                        let v = Vec3::new(0.1, x, 0.2);
                        let cases = [
                            (v, ACC, Some(MAG), 0.01),
                            (GYR, v, Some(MAG), 0.01),
                            (GYR, ACC, Some(v), 0.01),
                            (v, ACC, None, 0.01),
                            (GYR, v, None, 0.01),
                            (GYR, ACC, None, x),
                            (GYR, ACC, Some(MAG), x),
                            // Rejected before the zero-gyroscope guard.
                            (Vec3::ZERO, v, None, 0.01),
                        ];
                        for (g, a, m, dt) in cases {
                            let mut h = f;
                            assert_eq!(h.update(g, a, m, dt), Err(Error::NonFinite));
                            assert_eq!(h, f);
                        }
                    }
                }
            }

            #[test]
            fn dt_must_be_positive() {
                for f in all(q0()) {
                    for dt in [0.0, -0.0, -0.01, -Real::MAX] {
                        for m in [None, Some(MAG)] {
                            let mut h = f;
                            assert!(matches!(h.update(GYR, ACC, m, dt), Err(Error::OutOfRange { .. })));
                            assert_eq!(h, f);
                        }
                    }
                }
            }

            #[test]
            fn a_step_that_overflows_is_rejected_with_the_state_unchanged() {
                for f in all(q0()) {
                    let mut h = f;
                    let r = h.update(Vec3::new(Real::MAX, Real::MAX, 0.0), ACC, None, Real::MAX);
                    assert_eq!(r, Err(Error::NonFinite));
                    assert_eq!(h, f);
                }
            }

            #[test]
            fn gains_must_be_finite_and_non_negative() {
                for g in [-1.0, -Real::MIN_POSITIVE, Real::NAN, Real::INFINITY, -Real::INFINITY] {
                    assert!(matches!(Madgwick::new(g), Err(Error::OutOfRange { .. })));
                    assert!(matches!(Mahony::new(g, 0.3), Err(Error::OutOfRange { .. })));
                    assert!(matches!(Mahony::new(1.0, g), Err(Error::OutOfRange { .. })));
                }
                let m = Madgwick::new(0.0).unwrap();
                assert_eq!((m.gain(), m.attitude(), m.step()), (0.0, Rotation::IDENTITY, FilterStep::FirstOrder));
                let h = Mahony::new(2.0, 0.0).unwrap();
                assert_eq!((h.k_p(), h.k_i(), h.bias()), (2.0, 0.0, Vec3::ZERO));
                assert_eq!(FilterStep::default(), FilterStep::FirstOrder);
            }

            #[test]
            fn a_non_finite_bias_is_replaced_by_zero() {
                let h = Mahony::new(1.0, 0.3).unwrap().with_bias(Vec3::new(Real::NAN, 0.1, 0.2));
                assert_eq!(h.bias(), Vec3::ZERO);
                let h = h.with_bias(Vec3::new(0.1, 0.2, 0.3));
                assert_eq!(h.bias(), Vec3::new(0.1, 0.2, 0.3));
            }

            /// A short deterministic recording.
            fn recording(n: usize) -> (Vec<Vec3>, Vec<Vec3>, Vec<Vec3>) {
                let t = |k: usize| k as Real * 0.01;
                let g = (0..n).map(|k| Vec3::new((t(k)).sin(), 0.5 * (2.0 * t(k)).cos(), 0.3)).collect();
                let a = (0..n).map(|k| Vec3::new(0.3 * t(k).cos(), -0.2, 9.8)).collect();
                let m = (0..n).map(|k| Vec3::new(20.0, 5.0 * t(k).sin(), -40.0)).collect();
                (g, a, m)
            }

            #[test]
            fn run_is_the_updates_in_order() {
                let (g, a, m) = recording(300);
                for f in all(q0()) {
                    for marg in [false, true] {
                        let mags = if marg { Some(&m[..]) } else { None };
                        let mut out = vec![Rotation::IDENTITY; g.len()];
                        let mut ran = f;
                        ran.run(&g, &a, mags, 0.01, &mut out).unwrap();
                        let mut stepped = f;
                        for k in 0..g.len() {
                            let q = stepped.update(g[k], a[k], mags.map(|m| m[k]), 0.01).unwrap();
                            assert_eq!(out[k], q, "sample {k}");
                        }
                        assert_eq!(ran, stepped);
                    }
                }
            }

            #[test]
            fn run_checks_everything_before_writing() {
                let (g, a, m) = recording(50);
                let sentinel = Rotation::from_rotation_y(1.0);
                for f in all(q0()) {
                    let mut out = vec![sentinel; g.len()];
                    let mut h = f;
                    let e = h.run(&g, &a[..49], None, 0.01, &mut out);
                    assert_eq!(e, Err(Error::LengthMismatch { expected: 50, found: 49 }));
                    let e = h.run(&g, &a, Some(&m[..10]), 0.01, &mut out);
                    assert_eq!(e, Err(Error::LengthMismatch { expected: 50, found: 10 }));
                    let e = h.run(&g, &a, None, 0.01, &mut out[..3]);
                    assert_eq!(e, Err(Error::LengthMismatch { expected: 50, found: 3 }));
                    assert!(matches!(h.run(&g, &a, None, 0.0, &mut out), Err(Error::OutOfRange { .. })));
                    assert_eq!(h.run(&g, &a, None, Real::NAN, &mut out), Err(Error::NonFinite));
                    // A bad reading in the last sample: nothing before it is written either.
                    let mut late = m.clone();
                    late[49].y = Real::NAN;
                    assert_eq!(h.run(&g, &a, Some(&late), 0.01, &mut out), Err(Error::NonFinite));
                    assert!(out.iter().all(|&q| q == sentinel));
                    assert_eq!(h, f);
                    // Empty recordings are fine.
                    assert_eq!(h.run(&[], &[], None, 0.01, &mut []), Ok(()));
                    assert_eq!(h, f);
                }
            }

            #[test]
            fn update_with_is_update_or_update_marg() {
                let (g, a, m) = recording(20);
                for f in all(q0()) {
                    let (mut x, mut y) = (f, f);
                    for k in 0..g.len() {
                        let mag = (k % 2 == 1).then_some(m[k]);
                        let by_trait = match &mut x {
                            F::Madgwick(h) => h.update_with(g[k], a[k], mag, 0.01),
                            F::Mahony(h) => h.update_with(g[k], a[k], mag, 0.01),
                        };
                        assert_eq!(by_trait, y.update(g[k], a[k], mag, 0.01));
                        let attitude = match &x {
                            F::Madgwick(h) => AttitudeFilter::attitude(h),
                            F::Mahony(h) => AttitudeFilter::attitude(h),
                        };
                        assert_eq!(attitude, y.attitude());
                    }
                    assert_eq!(x, y);
                    let mut z = x;
                    let refused = match &mut z {
                        F::Madgwick(h) => h.update_with(GYR, ACC, None, 0.0),
                        F::Mahony(h) => h.update_with(GYR, ACC, Some(MAG), -1.0),
                    };
                    assert_eq!(refused, Err(Error::OutOfRange { what: "dt must be > 0" }));
                    assert_eq!(z, x);
                }
            }

            /// The trait's `run` is the filter's.
            #[test]
            fn attitude_filter_runs_as_the_filter() {
                fn run_any<A: AttitudeFilter<Vec3 = Vec3, Rotation = Rotation, Real = Real>>(
                    mut f: A, g: &[Vec3], a: &[Vec3], m: Option<&[Vec3]>,
                ) -> (A, Vec<Rotation>) {
                    let mut out = vec![Rotation::IDENTITY; g.len()];
                    AttitudeFilter::run(&mut f, g, a, m, 0.01, &mut out).unwrap();
                    (f, out)
                }
                let (g, a, m) = recording(40);
                for f in all(q0()) {
                    for mags in [None, Some(&m[..])] {
                        let mut out = vec![Rotation::IDENTITY; g.len()];
                        let mut ran = f;
                        ran.run(&g, &a, mags, 0.01, &mut out).unwrap();
                        let (generic, generic_out) = match f {
                            F::Madgwick(h) => { let (h, o) = run_any(h, &g, &a, mags); (F::Madgwick(h), o) }
                            F::Mahony(h) => { let (h, o) = run_any(h, &g, &a, mags); (F::Mahony(h), o) }
                        };
                        assert_eq!((generic, generic_out), (ran, out));
                    }
                }
            }

            /// Filters whose `run` cannot prove the recording finite (a gain so large that
            /// Madgwick's `β·dt > 1/16`; a bias estimate so large that Mahony's bound fails)
            /// and so check every step on a copy first.
            fn unproven(q: Rotation) -> Vec<F> {
                STEPS
                    .iter()
                    .flat_map(|&s| {
                        [
                            F::Madgwick(Madgwick::new(10.0).unwrap().with_attitude(q).with_step(s)),
                            F::Mahony(
                                Mahony::new(1.0, 0.3)
                                    .unwrap()
                                    .with_attitude(q)
                                    .with_bias(Vec3::new(1e12, 0.0, 0.0))
                                    .with_step(s),
                            ),
                        ]
                    })
                    .collect()
            }

            #[test]
            fn run_is_the_updates_in_order_where_each_step_is_checked() {
                let (g, a, m) = recording(300);
                for f in unproven(q0()) {
                    for marg in [false, true] {
                        let mags = if marg { Some(&m[..]) } else { None };
                        let mut out = vec![Rotation::IDENTITY; g.len()];
                        let mut ran = f;
                        ran.run(&g, &a, mags, 0.01, &mut out).unwrap();
                        let mut stepped = f;
                        for k in 0..g.len() {
                            let q = stepped.update(g[k], a[k], mags.map(|m| m[k]), 0.01).unwrap();
                            assert_eq!(out[k], q, "sample {k}");
                        }
                        assert_eq!(ran, stepped);
                    }
                }
            }

            #[test]
            fn run_rejects_a_sample_at_the_start_the_middle_or_the_end_writing_nothing() {
                let (g, a, m) = recording(50);
                let sentinel = Rotation::from_rotation_y(1.0);
                for f in all(q0()).into_iter().chain(unproven(q0())) {
                    for k in [0, 25, 49] {
                        for bad in [Real::NAN, Real::INFINITY, -Real::INFINITY] {
                            for which in 0..3 {
                                let (mut g, mut a, mut m) = (g.clone(), a.clone(), m.clone());
                                match which {
                                    0 => g[k].x = bad,
                                    1 => a[k].y = bad,
                                    _ => m[k].z = bad,
                                }
                                for mags in [None, Some(&m[..])] {
                                    if which == 2 && mags.is_none() {
                                        continue; // the magnetometer is not read
                                    }
                                    let mut out = vec![sentinel; g.len()];
                                    let mut h = f;
                                    let e = h.run(&g, &a, mags, 0.01, &mut out);
                                    assert_eq!(e, Err(Error::NonFinite), "sample {k}, reading {which}");
                                    assert!(out.iter().all(|&q| q == sentinel));
                                    assert_eq!(h, f);
                                }
                            }
                        }
                    }
                }
            }

            #[test]
            fn run_rejects_a_step_that_overflows_at_the_start_the_middle_or_the_end_writing_nothing() {
                // Finite readings, but one gyroscope reading so large that its step overflows:
                // the bound fails, and the checked copy finds the step before anything is written.
                let (g, a, m) = recording(50);
                let sentinel = Rotation::from_rotation_y(1.0);
                for f in all(q0()).into_iter().chain(unproven(q0())) {
                    for k in [0, 25, 49] {
                        let mut g = g.clone();
                        g[k] = Vec3::new(Real::MAX, Real::MAX, 0.0);
                        for mags in [None, Some(&m[..])] {
                            let mut out = vec![sentinel; g.len()];
                            let mut h = f;
                            assert_eq!(h.run(&g, &a, mags, 2.0, &mut out), Err(Error::NonFinite), "sample {k}");
                            assert!(out.iter().all(|&q| q == sentinel));
                            assert_eq!(h, f);
                        }
                    }
                }
            }

            #[test]
            fn run_with_large_finite_readings_is_the_updates_in_order() {
                // Readings far from unit size (the directions are what count) and a gyroscope
                // whose steps are long but finite: inside the bound, one unchecked pass.
                let (g, a, m) = recording(100);
                let scale = |v: &[Vec3], s: Real| v.iter().map(|&x| x * s).collect::<Vec<_>>();
                let (g, a, m) = (scale(&g, 1e3), scale(&a, HUGE), scale(&m, 1e-20));
                for f in all(q0()) {
                    for marg in [false, true] {
                        let mags = if marg { Some(&m[..]) } else { None };
                        let mut out = vec![Rotation::IDENTITY; g.len()];
                        let mut ran = f;
                        ran.run(&g, &a, mags, 0.01, &mut out).unwrap();
                        let mut stepped = f;
                        for k in 0..g.len() {
                            let q = stepped.update(g[k], a[k], mags.map(|m| m[k]), 0.01).unwrap();
                            assert_eq!(out[k], q, "sample {k}");
                            assert!((q.to_quat().length() - 1.0).abs() <= 4.0 * EPS);
                        }
                        assert_eq!(ran, stepped);
                    }
                }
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

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(48))]

                /// Long runs of arbitrary (finite, moderate) readings at arbitrary rates keep the
                /// attitude unit to a few ulp and the bias finite, for every filter and step.
                #[test]
                fn long_runs_stay_unit(q in rotation(), seed in 0u64..1_000_000, dt in 1e-4..0.05f64,
                                       w in vector(20.0), a in vector(20.0), m in vector(60.0)) {
                    let mut s = seed;
                    let mut next = || {
                        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                        ((s >> 40) as f64 / (1u64 << 24) as f64 * 2.0 - 1.0) as Real
                    };
                    for f in all(q) {
                        for marg in [false, true] {
                            let mut h = f;
                            for _ in 0..2000 {
                                let g = w * next();
                                let acc = a + Vec3::new(next(), next(), next());
                                let mag = m + Vec3::new(next(), next(), next()) * 5.0;
                                let q = h.update(g, acc, marg.then_some(mag), dt as Real).unwrap();
                                prop_assert!((q.to_quat().length() - 1.0).abs() <= 4.0 * EPS);
                            }
                            if let F::Mahony(x) = h {
                                prop_assert!(x.bias().is_finite());
                            }
                        }
                    }
                }

                /// Any finite readings and step, however large: the update either succeeds with a
                /// unit attitude or is rejected with the state unchanged, never NaN.
                #[test]
                fn any_finite_input_gives_a_unit_attitude_or_an_error(
                    q in rotation(), ge in -40i32..40, ae in -40i32..40, de in -30i32..30,
                    g in vector(1.0), a in vector(1.0), m in vector(1.0)
                ) {
                    let p = |e: i32| (2.0 as Real).powi(e * 3);
                    let dt = p(de);
                    for f in all(q) {
                        for mag in [None, Some(m * p(ae))] {
                            let mut h = f;
                            match h.update(g * p(ge), a * p(ae), mag, dt) {
                                Ok(r) => {
                                    prop_assert!((r.to_quat().length() - 1.0).abs() <= 4.0 * EPS);
                                    prop_assert_eq!(r, h.attitude());
                                }
                                Err(e) => {
                                    prop_assert_eq!(e, Error::NonFinite);
                                    prop_assert_eq!(h, f);
                                }
                            }
                        }
                    }
                }

                /// `run` over any finite readings and step, however large, is the updates in
                /// order where they all succeed, and otherwise `NonFinite` with nothing written:
                /// whichever of its two ways it takes (one pass where it proves every step
                /// finite, a checked copy first where it cannot).
                #[test]
                fn run_of_any_finite_recording_is_the_updates_or_an_error(
                    q in rotation(), ge in -40i32..40, ae in -40i32..40, de in -30i32..30,
                    seed in 0u64..1_000_000, g in vector(1.0), a in vector(1.0), m in vector(1.0)
                ) {
                    let p = |e: i32| (2.0 as Real).powi(e * 3);
                    let dt = p(de);
                    let mut s = seed;
                    let mut next = || {
                        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                        ((s >> 40) as f64 / (1u64 << 24) as f64 * 2.0 - 1.0) as Real
                    };
                    let n = 12;
                    let mut noisy = |v: Vec3| -> Vec<Vec3> {
                        (0..n).map(|_| v + Vec3::new(next(), next(), next()) * v.length() * 0.1).collect()
                    };
                    let (gs, acs, ms) = (noisy(g * p(ge)), noisy(a * p(ae)), noisy(m * p(ae)));
                    for f in all(q).into_iter().chain(unproven(q)) {
                        for mags in [None, Some(&ms[..])] {
                            let mut stepped = f;
                            let each: Result<Vec<Rotation>, Error> = (0..n)
                                .map(|k| stepped.update(gs[k], acs[k], mags.map(|m| m[k]), dt))
                                .collect();
                            let sentinel = Rotation::from_rotation_y(1.0);
                            let mut out = vec![sentinel; n];
                            let mut ran = f;
                            match (ran.run(&gs, &acs, mags, dt, &mut out), each) {
                                (Ok(()), Ok(each)) => {
                                    prop_assert_eq!(out, each);
                                    prop_assert_eq!(ran, stepped);
                                }
                                (Err(e), Err(first)) => {
                                    prop_assert_eq!(e, first);
                                    prop_assert!(out.iter().all(|&q| q == sentinel));
                                    prop_assert_eq!(ran, f);
                                }
                                (r, each) => prop_assert!(false, "run {:?}, updates {:?}", r, each.map(|_| ())),
                            }
                        }
                    }
                }

                /// Gravity cannot see heading: turning the IMU filters' world about up (their
                /// attitude `q` to `Rz(ψ)·q`) turns every later estimate the same way.
                #[test]
                fn imu_updates_commute_with_a_turn_about_up(q in rotation(), psi in -3.0..3.0f64,
                                                            w in vector(3.0), a in vector(10.0)) {
                    let turn = Rotation::from_rotation_z(psi as Real);
                    for (x, y) in all(q).into_iter().zip(all(turn * q)) {
                        let (mut x, mut y) = (x, y);
                        for _ in 0..50 {
                            x.update(w, a, None, 0.01).unwrap();
                            y.update(w, a, None, 0.01).unwrap();
                        }
                        let d = (turn * x.attitude()).angle_to(y.attitude());
                        prop_assert!(d < 400.0 * EPS, "{}", d);
                    }
                }

                /// The two steps differ by the first-order step's truncation only: for small
                /// steps the one-sample difference is O(|ω dt|²).
                #[test]
                fn the_two_steps_agree_to_second_order(q in rotation(), w in vector(3.0), a in vector(10.0),
                                                        dt in 1e-4..1e-2f64) {
                    let dt = dt as Real;
                    for (x, y) in both(q, FilterStep::FirstOrder).into_iter().zip(both(q, FilterStep::Exact)) {
                        let (mut x, mut y) = (x, y);
                        let qx = x.update(w, a, None, dt).unwrap();
                        let qy = y.update(w, a, None, dt).unwrap();
                        // |ω_eff| ≤ |ω| + 2·(gain-term): the correction's rate is bounded by the
                        // gains (2β for Madgwick; k_P·|ω_mes| + |b| for Mahony, here ≤ 2 + 0.04).
                        let rate = w.length() + 2.1;
                        let bound = 0.1 * (rate * dt) * (rate * dt) + 8.0 * EPS;
                        prop_assert!(qx.angle_to(qy) <= bound, "{} > {}", qx.angle_to(qy), bound);
                    }
                }
            }
        }
    };
}

filter_tests!(single, rot_core::f32, f32, eps: f32::EPSILON, huge: 1e30);
filter_tests!(double, rot_core::f64, f64, eps: f64::EPSILON, huge: 1e200);
