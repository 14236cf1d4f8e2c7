//! Target `estimation`: orientation from measurements — `Rotation::align_vectors` (with and
//! without weights, one infinite weight), `Rotation::from_gravity_and_field`, and the Madgwick and
//! Mahony filters (`new`, `with_attitude`, `with_bias`, `with_step`, `update`, `update_marg`,
//! `run`).
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone; bit 1: weights
//! given; bit 2: one weight made infinite; bit 3: the filters take the exact step), a byte `n`
//! (1 + `n % 6` vector pairs), a byte `k` (the pair with the infinite weight, `k % n`), a byte
//! naming the world axes of `from_gravity_and_field` (one of the 48 signed permutations, the
//! left-handed among them refused), then the numbers `a[18]`, `b[18]` (six pairs, the first `n`
//! used), `w[6]`, `accel[3]`, `mag[3]`, `declination`, `gains[3]` (Madgwick's gain, Mahony's
//! `k_p`, `k_i`), `q[4]` (an initial attitude, normalised when it can be), `bias[3]`, `dt`, and
//! four samples of `gyr[3]`, `acc[3]`, `mag[3]`.
//!
//! Checks: no panic; every rotation unit; errors typed and the ones documented for the input
//! (a non-finite number is `NonFinite`, a negative weight or a second infinite one
//! `OutOfRange`, a non-positive `dt` `OutOfRange`, a bad gain `OutOfRange`); the infinitely
//! weighted pair aligned exactly and the accelerometer turned onto the world's up exactly (for
//! moderate magnitudes); a rejected filter sample leaves the state unchanged, an exactly zero
//! gyroscope reading leaves the attitude unchanged; `run` gives the attitudes of the updates one
//! by one, or an error with nothing written and the state unchanged. In `f32` mode, the
//! TRIAD attitude is also compared with the `f64` path on the same (widened) input, away from a
//! field nearly parallel to gravity.

use crate::{angle, finite, within, Bytes, Num, VS_F64};
use rot_core::{Axes, Direction};

/// Pairs at most.
const PAIRS: usize = 6;
/// Filter samples.
const SAMPLES: usize = 4;

/// The inputs in one precision.
pub struct In<T> {
    mode: u8,
    n: u8,
    k: u8,
    world: u8,
    a: [T; 3 * PAIRS],
    b: [T; 3 * PAIRS],
    w: [T; PAIRS],
    accel: [T; 3],
    mag: [T; 3],
    declination: T,
    gains: [T; 3],
    q: [T; 4],
    bias: [T; 3],
    dt: T,
    samples: [[T; 9]; SAMPLES],
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    In {
        mode: b.u8(),
        n: b.u8(),
        k: b.u8(),
        world: b.u8(),
        a: crate::reals(b),
        b: crate::reals(b),
        w: crate::reals(b),
        accel: crate::reals(b),
        mag: crate::reals(b),
        declination: T::read(b),
        gains: crate::reals(b),
        q: crate::reals(b),
        bias: crate::reals(b),
        dt: T::read(b),
        samples: core::array::from_fn(|_| crate::reals(b)),
    }
}

/// The components, in `world`, of the unit vector pointing in direction `d`.
fn unit_in(world: Axes, d: Direction) -> [f64; 3] {
    let mut v = [0.0; 3];
    for (k, dk) in world.directions().into_iter().enumerate() {
        if dk == d {
            v[k] = 1.0;
        } else if dk == d.opposite() {
            v[k] = -1.0;
        }
    }
    v
}

/// What one precision computed, for the comparison: the TRIAD attitude `[x, y, z, w]` and the
/// sine of the angle between the field and gravity.
pub struct Out {
    triad: Option<([f64; 4], f64)>,
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{unit_in, In, Out, PAIRS, SAMPLES};
            use crate::{finite, norm, unit_err, within};
            use rot_core::$p::{Madgwick, Mahony, Quat, Real, Rotation, Vec3};
            use rot_core::{Error, FilterStep};

            const T: crate::Tol = $tol;

            fn q4(r: Rotation) -> [f64; 4] {
                r.to_quat().to_array().map(f64::from)
            }

            fn v3(v: Vec3) -> [f64; 3] {
                v.to_array().map(f64::from)
            }

            /// A returned rotation is finite and unit.
            fn sound(name: &str, r: Rotation) {
                let q = q4(r);
                assert!(finite(&q), "{name}: {q:?}");
                within!(
                    concat!("estimation/", $pn, "/unit"),
                    unit_err(&q),
                    T.unit,
                    name
                );
            }

            /// The angle between two non-zero vectors (`f64`).
            fn between(u: [f64; 3], v: [f64; 3]) -> f64 {
                let (nu, nv) = (norm(&u), norm(&v));
                let u = u.map(|x| x / nu);
                let v = v.map(|x| x / nv);
                let c = [
                    u[1] * v[2] - u[2] * v[1],
                    u[2] * v[0] - u[0] * v[2],
                    u[0] * v[1] - u[1] * v[0],
                ];
                let d: f64 = (0..3).map(|i| u[i] * v[i]).sum();
                norm(&c).atan2(d)
            }

            /// Magnitudes whose rounding is ordinary (no subnormal or overflowing products).
            fn moderate(v: [f64; 3]) -> bool {
                let n = norm(&v);
                n > 1e-15 && n < 1e15
            }

            fn vecs(x: &[Real], n: usize) -> Vec<Vec3> {
                (0..n)
                    .map(|i| Vec3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]))
                    .collect()
            }

            fn align(x: &In<Real>) {
                let n = 1 + usize::from(x.n) % PAIRS;
                let (a, b) = (vecs(&x.a, n), vecs(&x.b, n));
                let mut w: Vec<Real> = x.w[..n].to_vec();
                let primary = (x.mode & 4 != 0).then(|| usize::from(x.k) % n);
                if let Some(p) = primary {
                    w[p] = Real::INFINITY;
                }
                let weighted = x.mode & 2 != 0 || primary.is_some();
                let weights = weighted.then_some(&w[..]);
                let got = Rotation::align_vectors(&a, &b, weights);
                let nums: Vec<f64> = x.a[..3 * n]
                    .iter()
                    .chain(&x.b[..3 * n])
                    .map(|v| f64::from(*v))
                    .collect();
                let ws: Vec<f64> = if weighted {
                    w.iter().map(|v| f64::from(*v)).collect()
                } else {
                    vec![1.0; n]
                };
                let non_finite = !finite(&nums) || ws.iter().any(|v| v.is_nan());
                let out_of_range = ws.iter().any(|v| *v < 0.0)
                    || ws.iter().filter(|v| **v == f64::INFINITY).count() > 1;
                match got {
                    Ok(al) => {
                        assert!(!non_finite && !out_of_range, "{nums:?} {ws:?}");
                        sound("align_vectors", al.rotation);
                        assert!(!al.rssd.is_nan() && al.rssd >= 0.0, "rssd {}", al.rssd);
                        let inf = ws.iter().any(|v| *v == f64::INFINITY);
                        if n == 1 || inf {
                            assert!(al.sensitivity.is_none());
                        } else if let Some(s) = al.sensitivity {
                            let s: Vec<f64> =
                                s.to_cols_array().iter().map(|v| f64::from(*v)).collect();
                            assert!(!s.iter().any(|v| v.is_nan()), "{s:?}");
                        }
                        // The primary pair (or the single pair) is aligned exactly.
                        let p = primary.or((n == 1).then_some(0));
                        if let Some(p) = p {
                            let (ap, bp) = (v3(a[p]), v3(b[p]));
                            if moderate(ap) && moderate(bp) {
                                let turned = v3(al.rotation * b[p]);
                                within!(
                                    concat!("estimation/", $pn, "/primary pair aligned"),
                                    between(turned, ap),
                                    16.0 * T.eps,
                                    ap,
                                    bp
                                );
                            }
                        }
                    }
                    Err(e) => {
                        if non_finite || out_of_range {
                            assert!(
                                matches!(e, Error::NonFinite | Error::OutOfRange { .. }),
                                "{e:?}"
                            );
                            if non_finite && !out_of_range {
                                assert_eq!(e, Error::NonFinite);
                            }
                            if out_of_range && !non_finite {
                                assert!(matches!(e, Error::OutOfRange { .. }), "{e:?}");
                            }
                        } else {
                            assert!(
                                matches!(e, Error::Degenerate { .. } | Error::ZeroNorm),
                                "{e:?}"
                            );
                        }
                    }
                }
                // The unweighted call is the all-ones weights (compared after the checks
                // above: no NaN).
                if !weighted {
                    assert_eq!(
                        got,
                        Rotation::align_vectors(
                            &a,
                            &b,
                            Some(&w.iter().map(|_| 1.0).collect::<Vec<Real>>())
                        )
                    );
                }
            }

            fn triad(x: &In<Real>) -> Option<([f64; 4], f64)> {
                let world = crate::frames::frame(x.world);
                let (acc, mag) = (Vec3::from_array(x.accel), Vec3::from_array(x.mag));
                let got = Rotation::from_gravity_and_field(acc, mag, world, x.declination);
                let (aw, mw) = (v3(acc), v3(mag));
                let d = f64::from(x.declination);
                match got {
                    Ok(r) => {
                        assert!(finite(&aw) && finite(&mw) && d.is_finite());
                        assert!(!world.is_left_handed());
                        sound("from_gravity_and_field", r);
                        if moderate(aw) && moderate(mw) {
                            let up = unit_in(world, rot_core::Direction::Up);
                            within!(
                                concat!("estimation/", $pn, "/accelerometer turned onto up"),
                                between(v3(r * acc), up),
                                16.0 * T.eps,
                                aw
                            );
                            let sin = between(aw, mw).sin();
                            return Some((q4(r), sin));
                        }
                        None
                    }
                    Err(e) => {
                        // In the documented order: non-finite, zero, left-handed, degenerate.
                        if !(finite(&aw) && finite(&mw) && d.is_finite()) {
                            assert_eq!(e, Error::NonFinite);
                        } else if acc == Vec3::ZERO || mag == Vec3::ZERO {
                            assert_eq!(e, Error::ZeroNorm);
                        } else if world.is_left_handed() {
                            assert!(matches!(e, Error::InvalidAxes { .. }), "{e:?}");
                        } else {
                            assert!(
                                matches!(e, Error::ZeroNorm | Error::Degenerate { .. }),
                                "{e:?}"
                            );
                            if moderate(aw) && moderate(mw) {
                                // Refused only for a field (nearly) parallel to gravity.
                                let s = between(aw, mw).sin();
                                assert!(s < 1e3 * T.eps, "refused at sin {s:e}: {aw:?} {mw:?}");
                            }
                        }
                        None
                    }
                }
            }

            /// The error `run` reports when the updates one by one first fail with `first`:
            /// `run` checks `dt` before any sample.
            fn run_error(dt: Real, first: Error) -> Error {
                if !dt.is_finite() {
                    Error::NonFinite
                } else if dt <= 0.0 {
                    Error::OutOfRange {
                        what: "dt must be > 0",
                    }
                } else {
                    first
                }
            }

            fn gain_ok(g: Real) -> bool {
                g.is_finite() && g >= 0.0
            }

            /// One sample's readings.
            fn sample(s: &[Real; 9]) -> (Vec3, Vec3, Vec3) {
                (
                    Vec3::new(s[0], s[1], s[2]),
                    Vec3::new(s[3], s[4], s[5]),
                    Vec3::new(s[6], s[7], s[8]),
                )
            }

            /// The outcome of one update checked against the documented contract; `before`
            /// and `after` the attitudes (and biases) around it.
            fn update_outcome(
                name: &str,
                res: Result<Rotation, Error>,
                readings: &[Vec3],
                dt: Real,
                before: (Rotation, Vec3),
                after: (Rotation, Vec3),
            ) {
                let nums: Vec<f64> = readings.iter().flat_map(|v| v3(*v)).collect();
                let bad = !finite(&nums) || !dt.is_finite();
                match res {
                    Ok(r) => {
                        assert!(!bad && dt > 0.0, "{name}: accepted {nums:?} dt {dt}");
                        sound(name, r);
                        assert_eq!(r, after.0);
                        assert!(finite(&v3(after.1)), "{name}: bias {:?}", after.1);
                        if readings[0] == Vec3::ZERO {
                            assert_eq!(r, before.0, "{name}: a zero gyroscope reading turned");
                        }
                    }
                    Err(e) => {
                        assert_eq!(after, before, "{name}: a rejected sample changed the state");
                        if bad {
                            assert_eq!(e, Error::NonFinite, "{name}");
                        } else if dt <= 0.0 {
                            assert!(matches!(e, Error::OutOfRange { .. }), "{name}: {e:?}");
                        } else {
                            // Finite readings whose arithmetic overflowed.
                            assert_eq!(e, Error::NonFinite, "{name}");
                        }
                    }
                }
            }

            fn filters(x: &In<Real>) {
                let step = if x.mode & 8 != 0 {
                    FilterStep::Exact
                } else {
                    FilterStep::FirstOrder
                };
                let q = Quat::from_array(x.q);
                let start =
                    if q.is_finite() && q.length_squared() > 1e-6 && q.length_squared() < 1e6 {
                        Rotation::from_quat(q).unwrap_or(Rotation::IDENTITY)
                    } else {
                        Rotation::IDENTITY
                    };
                let bias = Vec3::from_array(x.bias);
                let bias = if bias.is_finite() { bias } else { Vec3::ZERO };
                let [g, kp, ki] = x.gains;
                let madgwick = Madgwick::new(g);
                assert_eq!(madgwick.is_ok(), gain_ok(g), "gain {g}");
                if let Err(e) = madgwick {
                    assert!(matches!(e, Error::OutOfRange { .. }), "{e:?}");
                }
                let mahony = Mahony::new(kp, ki);
                assert_eq!(
                    mahony.is_ok(),
                    gain_ok(kp) && gain_ok(ki),
                    "k_p {kp}, k_i {ki}"
                );
                let dt = x.dt;
                let samples: Vec<(Vec3, Vec3, Vec3)> = x.samples.iter().map(sample).collect();

                if let Ok(f) = madgwick {
                    let f0 = f.with_attitude(start).with_step(step);
                    assert_eq!(f0.gain(), g);
                    let api = Api {
                        name: "madgwick",
                        state: |f: &Madgwick| (f.attitude(), Vec3::ZERO),
                        update: Madgwick::update,
                        update_marg: Madgwick::update_marg,
                        run: Madgwick::run,
                    };
                    updates_and_run(&api, f0, &samples, dt);
                }

                if let Ok(f) = mahony {
                    let f0 = f.with_attitude(start).with_bias(bias).with_step(step);
                    assert_eq!((f0.k_p(), f0.k_i(), f0.bias()), (kp, ki, bias));
                    let api = Api {
                        name: "mahony",
                        state: |f: &Mahony| (f.attitude(), f.bias()),
                        update: Mahony::update,
                        update_marg: Mahony::update_marg,
                        run: Mahony::run,
                    };
                    updates_and_run(&api, f0, &samples, dt);
                }
            }

            /// A filter's calls, for the checks both filters share.
            #[allow(clippy::type_complexity)]
            struct Api<F> {
                name: &'static str,
                /// The attitude and the bias (zero for a filter without one).
                state: fn(&F) -> (Rotation, Vec3),
                update: fn(&mut F, Vec3, Vec3, Real) -> Result<Rotation, Error>,
                update_marg: fn(&mut F, Vec3, Vec3, Vec3, Real) -> Result<Rotation, Error>,
                run: fn(
                    &mut F,
                    &[Vec3],
                    &[Vec3],
                    Option<&[Vec3]>,
                    Real,
                    &mut [Rotation],
                ) -> Result<(), Error>,
            }

            /// The IMU and the MARG updates from `f0`, sample by sample against the contract,
            /// then `run` over the same samples against them: the same attitudes and final
            /// state, or the first error with nothing written and the state unchanged.
            fn updates_and_run<F: Copy + PartialEq + core::fmt::Debug>(
                api: &Api<F>,
                f0: F,
                samples: &[(Vec3, Vec3, Vec3)],
                dt: Real,
            ) {
                let name = api.name;
                for marg in [false, true] {
                    let mut f = f0;
                    let mut expected = Vec::new();
                    let mut failed = None;
                    for (k, &(gy, ac, mg)) in samples.iter().enumerate() {
                        let before = (api.state)(&f);
                        let res = if marg {
                            (api.update_marg)(&mut f, gy, ac, mg, dt)
                        } else {
                            (api.update)(&mut f, gy, ac, dt)
                        };
                        let readings: &[Vec3] = if marg { &[gy, ac, mg] } else { &[gy, ac] };
                        update_outcome(name, res, readings, dt, before, (api.state)(&f));
                        match res {
                            Ok(r) => expected.push(r),
                            Err(e) => {
                                failed.get_or_insert((k, e));
                            }
                        }
                    }
                    let mut r = f0;
                    let mut out = [Rotation::IDENTITY; SAMPLES];
                    let (gy, ac, mg): (Vec<Vec3>, Vec<Vec3>, Vec<Vec3>) = (
                        samples.iter().map(|s| s.0).collect(),
                        samples.iter().map(|s| s.1).collect(),
                        samples.iter().map(|s| s.2).collect(),
                    );
                    let res = (api.run)(&mut r, &gy, &ac, marg.then_some(&mg[..]), dt, &mut out);
                    match failed {
                        None => {
                            assert_eq!(res, Ok(()));
                            assert_eq!(&out[..], &expected[..]);
                            assert_eq!((api.state)(&r), (api.state)(&f));
                        }
                        Some((_, e)) => {
                            assert_eq!(res, Err(run_error(dt, e)), "run: the first error");
                            assert_eq!(out, [Rotation::IDENTITY; SAMPLES], "run wrote on error");
                            assert_eq!(r, f0, "run changed the state on error");
                        }
                    }
                }
            }

            pub fn run(x: &In<Real>) -> Out {
                align(x);
                let triad = triad(x);
                filters(x);
                Out { triad }
            }
        }
    };
}

checks!(single, f32, "f32", crate::TOL32);
checks!(double, f64, "f64", crate::TOL64);

/// The fuzz target.
pub fn run(data: &[u8]) {
    let Some(mut b) = crate::f32_input(data, |b| double::run(&read::<f64>(b))) else {
        return;
    };
    let x = read::<f32>(&mut b);
    let o32 = single::run(&x);
    let wide = In::<f64> {
        mode: x.mode,
        n: x.n,
        k: x.k,
        world: x.world,
        a: crate::widen(x.a),
        b: crate::widen(x.b),
        w: crate::widen(x.w),
        accel: crate::widen(x.accel),
        mag: crate::widen(x.mag),
        declination: f64::from(x.declination),
        gains: crate::widen(x.gains),
        q: crate::widen(x.q),
        bias: crate::widen(x.bias),
        dt: f64::from(x.dt),
        samples: x.samples.map(crate::widen),
    };
    let o64 = double::run(&wide);
    if let (Some((q32, sin)), Some((q64, _))) = (o32.triad, o64.triad) {
        // The heading's error grows like ε / sin θ (θ the angle between field and gravity).
        if sin > 1e-2 && finite(&q32) {
            within!(
                "estimation/f32 vs f64 from_gravity_and_field",
                angle(q32, q64),
                VS_F64.max(8.0 * crate::TOL32.eps / sin),
                sin
            );
        }
    }
}
