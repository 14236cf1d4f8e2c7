//! Target `spline`: `Spline::new`, `times`, `keys`, `locate`, `helper`, `squad`, `slerp`;
//! `Rotation::mean`, `Rotation::weighted_mean`, `align_hemispheres`.
//!
//! Input: a mode byte (bit 0: `f32` with the `f64` comparison, or `f64` alone; bit 1: the key
//! times are the raw numbers, or increasing (each the previous plus `|time|`); bit 2: the keys
//! are the raw quaternions, or a cluster around the first (turned by rotation vectors of
//! length up to `√3·2^-(k % 32)` rad)), a byte `k`, a byte `n` (`n % 8 + 1` keys), then the
//! numbers `times[8]`, `keys[8][4]` (`[x, y, z, w]`), `weights[8]`, `ts[3]` (query times).

use crate::{angle, within, Bytes, Num, VS_F64};

/// The number of keys read (the spline uses the first `n`).
const N: usize = 8;

/// The inputs in one precision.
pub struct In<T> {
    mode: u8,
    k: u8,
    n: usize,
    times: [T; N],
    keys: [[T; 4]; N],
    weights: [T; N],
    ts: [T; 3],
}

/// What one precision computed, for the comparison.
pub struct Out {
    times: Vec<f64>,
    keys: Vec<[f64; 4]>,
    /// `(slerp, squad)` at each query time, if the spline was valid.
    samples: Option<Vec<([f64; 4], [f64; 4])>>,
    mean: Option<[f64; 4]>,
}

fn read<T: Num>(b: &mut Bytes) -> In<T> {
    In {
        mode: b.u8(),
        k: b.u8(),
        n: usize::from(b.u8()) % N + 1,
        times: crate::reals(b),
        keys: std::array::from_fn(|_| crate::reals(b)),
        weights: crate::reals(b),
        ts: crate::reals(b),
    }
}

macro_rules! checks {
    ($m:ident, $p:ident, $pn:literal, $tol:expr) => {
        pub mod $m {
            use super::{In, Out, N};
            use crate::{finite, within, Num};
            use rot_core::$p::{align_hemispheres, Quat, Real, Rotation, Spline, Vec3};
            use rot_core::Error;

            const T: crate::Tol = $tol;

            fn arr(r: Rotation) -> [f64; 4] {
                r.to_xyzw().map(f64::from)
            }

            /// Times and keys of the mode (see the module documentation).
            pub fn prepare(x: &In<Real>) -> ([Real; N], [Rotation; N]) {
                let mut times = x.times;
                if x.mode & 2 != 0 {
                    let mut acc: Real = 0.0;
                    for t in times.iter_mut() {
                        acc += if t.is_finite() { t.abs() } else { 1.0 };
                        *t = acc;
                    }
                }
                let rot = |q: [Real; 4]| {
                    Rotation::from_quat(Quat::from_array(q)).unwrap_or(Rotation::IDENTITY)
                };
                let first = rot(x.keys[0]);
                let rho = 2f64.powi(-i32::from(x.k % 32));
                let keys = std::array::from_fn(|i| {
                    if x.mode & 4 == 0 || i == 0 {
                        rot(x.keys[i])
                    } else {
                        let q = x.keys[i];
                        let v = Vec3::new(q[0], q[1], q[2])
                            .to_array()
                            .map(|c| (c.bits_unit() * rho) as Real);
                        // Signs alternate with the fourth number: signs must not matter.
                        let r = first * Rotation::from_rotvec(Vec3::from_array(v)).unwrap();
                        if q[3].is_sign_negative() {
                            -r
                        } else {
                            r
                        }
                    }
                });
                (times, keys)
            }

            pub fn run(x: &In<Real>) -> Out {
                let (times_all, keys_all) = prepare(x);
                let n = x.n;
                let (times, keys) = (&times_all[..n], &keys_all[..n]);
                let tf: Vec<f64> = times.iter().map(|&t| f64::from(t)).collect();
                let mut out = Out {
                    times: tf.clone(),
                    keys: keys.iter().map(|&r| arr(r)).collect(),
                    samples: None,
                    mean: None,
                };
                assert_eq!(
                    Spline::new(times, &keys[..n - 1]),
                    Err(Error::LengthMismatch {
                        expected: n,
                        found: n - 1
                    })
                );
                assert!(matches!(
                    Spline::new(&[], &[]),
                    Err(Error::OutOfRange { .. })
                ));
                match Spline::new(times, keys) {
                    Err(Error::NonFinite) => assert!(!finite(&tf)),
                    Err(Error::OutOfRange { .. }) => {
                        assert!(finite(&tf));
                        assert!(times
                            .windows(2)
                            .any(|w| !(w[1] - w[0] > 0.0 && (w[1] - w[0]).is_finite())));
                    }
                    Err(e) => panic!("Spline::new: unexpected {e:?}"),
                    Ok(s) => out.samples = Some(spline(s, &x.ts)),
                }
                out.mean = means(keys, &x.weights[..n], x.mode & 4 != 0);
                let mut aligned = keys.to_vec();
                align_hemispheres(&mut aligned);
                for (i, (a, k)) in aligned.iter().zip(keys).enumerate() {
                    assert!(a == k || *a == -*k);
                    if i > 0 {
                        let d: f64 = arr(aligned[i - 1])
                            .iter()
                            .zip(&arr(*a))
                            .map(|(p, q)| p * q)
                            .sum();
                        // (Within rounding of 0 the sign is a free choice.)
                        assert!(d >= -8.0 * T.eps, "{aligned:?}");
                    }
                }
                out
            }

            fn spline(s: Spline, ts: &[Real; 3]) -> Vec<([f64; 4], [f64; 4])> {
                let (times, keys) = (s.times(), s.keys());
                let n = times.len();
                let (first, last) = (times[0], times[n - 1]);
                for i in 0..n + 2 {
                    match s.helper(i) {
                        Some(h) => {
                            assert!(i < n);
                            // A product q·exp(s), as Rotation::squad_intermediate_timed: twice the unit bound.
                            within!(
                                concat!("spline/", $pn, "/helper unit"),
                                crate::unit_err(&arr(h)),
                                2.0 * T.unit,
                                times,
                                keys,
                                i
                            );
                        }
                        None => assert!(i >= n),
                    }
                }
                // Keys are hit exactly; outside the times the spline is clamped.
                for (t, k) in times.iter().zip(keys) {
                    assert_eq!(s.squad(*t), *k);
                    assert_eq!(s.slerp(*t), *k);
                }
                for t in [first - 1.0, Real::NEG_INFINITY, Real::NAN, -Real::MAX] {
                    if !(t >= first) {
                        assert_eq!(s.squad(t), keys[0]);
                        assert_eq!(s.slerp(t), keys[0]);
                        assert_eq!(s.locate(t), (0, 0.0));
                    }
                }
                for t in [last + 1.0, Real::INFINITY, Real::MAX] {
                    if t >= last {
                        assert_eq!(s.squad(t), keys[n - 1]);
                        assert_eq!(s.locate(t), (n - 1, 0.0));
                    }
                }
                // Results at a key are the key itself, as unit as it is; slerp does not
                // renormalise (crate::slerp_unit); squad does, except at keys.
                let key_dev = keys
                    .iter()
                    .map(|k| crate::unit_err(&arr(*k)))
                    .fold(0.0, f64::max);
                let mut samples = Vec::new();
                for &t in ts {
                    let (i, h) = s.locate(t);
                    assert!(
                        i < n && (0.0..=1.0).contains(&h),
                        "locate({t}) = ({i}, {h})"
                    );
                    if i + 1 < n && h > 0.0 {
                        assert!(times[i] <= t && t <= times[i + 1]);
                    }
                    let sl = s.slerp(t);
                    let sq = s.squad(t);
                    within!(
                        concat!("spline/", $pn, "/slerp unit"),
                        crate::unit_err(&arr(sl)),
                        crate::slerp_unit(&T, key_dev),
                        times,
                        keys,
                        t
                    );
                    within!(
                        concat!("spline/", $pn, "/squad unit"),
                        crate::unit_err(&arr(sq)),
                        T.unit.max(key_dev),
                        times,
                        keys,
                        t
                    );
                    if i + 1 < n && h > 0.0 {
                        assert_eq!(sl, keys[i].slerp(keys[i + 1], h));
                        // The hot-loop form of the documentation: the same rotation (unless a
                        // key or helper is a half turn from its neighbour, where the
                        // hemispheres are a free choice).
                        let (h0, h1) = (s.helper(i).unwrap(), s.helper(i + 1).unwrap());
                        let dot = |a: Rotation, b: Rotation| {
                            f64::from(a.to_quat().dot(b.to_quat()).abs())
                        };
                        let clear = keys.windows(2).all(|w| dot(w[0], w[1]) > 8.0 * T.eps)
                            && dot(h0, keys[i]) > 8.0 * T.eps
                            && dot(h1, keys[i + 1]) > 8.0 * T.eps;
                        if clear {
                            within!(
                                concat!(
                                    "spline/",
                                    $pn,
                                    "/squad = keys[i].squad(helper(i), helper(i+1), keys[i+1], h)"
                                ),
                                sq.angle_to(keys[i].squad(h0, h1, keys[i + 1], h)) as f64,
                                T.angle,
                                times,
                                keys,
                                t
                            );
                        }
                    }
                    samples.push((arr(sl), arr(sq)));
                }
                samples
            }

            fn means(keys: &[Rotation], weights: &[Real], cluster: bool) -> Option<[f64; 4]> {
                let n = keys.len();
                let m = Rotation::mean(keys).expect("at least one key");
                within!(
                    concat!("spline/", $pn, "/mean unit"),
                    crate::unit_err(&arr(m)),
                    T.unit,
                    keys
                );
                let same = vec![keys[0]; n];
                within!(
                    concat!("spline/", $pn, "/mean of equal rotations"),
                    Rotation::mean(&same).unwrap().angle_to(keys[0]) as f64,
                    T.angle,
                    keys[0]
                );
                if cluster {
                    // The mean of a cluster lies within it.
                    let spread = keys
                        .iter()
                        .map(|k| f64::from(k.angle_to(keys[0])))
                        .fold(0.0, f64::max);
                    within!(
                        concat!("spline/", $pn, "/mean of a cluster, minus its spread"),
                        f64::from(m.angle_to(keys[0])) - spread,
                        T.angle,
                        keys
                    );
                }
                assert_eq!(
                    Rotation::weighted_mean(keys, &weights[..n - 1]),
                    Err(Error::LengthMismatch {
                        expected: n,
                        found: n - 1
                    })
                );
                let wf: Vec<f64> = weights.iter().map(|&w| f64::from(w)).collect();
                match Rotation::weighted_mean(keys, weights) {
                    Err(Error::NonFinite) => assert!(!finite(&wf)),
                    Err(Error::OutOfRange { .. }) => {
                        assert!(
                            wf.iter().any(|&w| w < 0.0) || wf.iter().all(|&w| w <= 0.0),
                            "{wf:?}"
                        )
                    }
                    Err(e) => panic!("weighted_mean: unexpected {e:?}"),
                    Ok(r) => {
                        assert!(
                            finite(&wf)
                                && wf.iter().all(|&w| w >= 0.0)
                                && wf.iter().any(|&w| w > 0.0)
                        );
                        within!(
                            concat!("spline/", $pn, "/weighted_mean unit"),
                            crate::unit_err(&arr(r)),
                            T.unit,
                            keys,
                            wf
                        );
                        // Only one key weighs: that key.
                        let heavy: Vec<usize> = (0..n).filter(|&i| wf[i] > 0.0).collect();
                        if heavy.len() == 1 {
                            within!(
                                concat!("spline/", $pn, "/weighted_mean of one weighed key"),
                                r.angle_to(keys[heavy[0]]) as f64,
                                T.angle,
                                keys,
                                wf
                            );
                        }
                    }
                }
                cluster.then_some(arr(m))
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
    // The f64 path on the same times and keys (raw mode: the keys as the f32 path made them).
    let mut keys = [[0.0; 4]; N];
    keys[..x.n].copy_from_slice(&o32.keys);
    let mut times = [0.0; N];
    times[..x.n].copy_from_slice(&o32.times);
    let x64 = In {
        mode: 0,
        k: x.k,
        n: x.n,
        times,
        keys,
        weights: crate::widen(x.weights),
        ts: crate::widen(x.ts),
    };
    let o64 = double::run(&x64);
    // A tight cluster: every segment and helper is far from the quaternion-at-90° ambiguity.
    let tight = x.mode & 4 != 0 && x.k % 32 >= 1;
    if let (true, Some(p), Some(q)) = (tight, &o32.samples, &o64.samples) {
        for ((s32, q32), (s64, q64)) in p.iter().zip(q) {
            within!(
                "spline/slerp f32 vs f64",
                angle(*s32, *s64),
                VS_F64,
                o32.times,
                o32.keys
            );
            within!(
                "spline/squad f32 vs f64",
                angle(*q32, *q64),
                VS_F64,
                o32.times,
                o32.keys
            );
        }
    }
    if let (true, Some(p)) = (tight, o32.mean) {
        let q = rot_core::f64::Rotation::mean(
            &o32.keys
                .iter()
                .map(|k| {
                    rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(
                        *k,
                    ))
                })
                .collect::<Vec<_>>(),
        )
        .unwrap();
        within!(
            "spline/mean f32 vs f64",
            angle(p, q.to_xyzw()),
            VS_F64,
            o32.keys
        );
    }
}
