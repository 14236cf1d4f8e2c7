//! glTF 2.0 rotation samplers against the specification's formulas (Appendix C), written out
//! here independently in f64: STEP, LINEAR (the specification's slerp), CUBICSPLINE (Hermite in
//! R⁴ with tangents scaled by the key interval, only the result normalised), the normalized
//! integer conversions, clamping, and the typed errors. Both precisions. Print the measured
//! deviations with `cargo test -p rot-core --test gltf -- --nocapture --test-threads=1`.

mod common;
use common::Rng as R;

type Q = [f64; 4];

fn dot(a: Q, b: Q) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}
fn scale(a: Q, s: f64) -> Q {
    [a[0] * s, a[1] * s, a[2] * s, a[3] * s]
}
fn add(a: Q, b: Q) -> Q {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
}
fn normalize(a: Q) -> Q {
    scale(a, 1.0 / dot(a, a).sqrt())
}
/// The angle between the rotations of two quaternions (either sign):
/// `2·atan2(|a − s b|, |a + s b|)` for unit `a`, `b` and `s` the sign of `a·b`.
fn angle(a: Q, b: Q) -> f64 {
    let (a, b) = (normalize(a), normalize(b));
    let b = if dot(a, b) < 0.0 { scale(b, -1.0) } else { b };
    let (d, m) = (add(a, scale(b, -1.0)), add(a, b));
    2.0 * dot(d, d).sqrt().atan2(dot(m, m).sqrt())
}

/// The specification's spherical linear interpolation: `a = acos|d|`, `s = sign d`,
/// `v = sin(a(1 − t))/sin a · vk + s · sin(a t)/sin a · vk1`.
fn spec_slerp(vk: Q, vk1: Q, t: f64) -> Q {
    let d = dot(vk, vk1);
    let a = d.abs().min(1.0).acos();
    let s = if d < 0.0 { -1.0 } else { 1.0 };
    let (w0, w1) = ((a * (1.0 - t)).sin() / a.sin(), s * (a * t).sin() / a.sin());
    add(scale(vk, w0), scale(vk1, w1))
}

/// The specification's cubic spline: `(2t³ − 3t² + 1) vk + td (t³ − 2t² + t) bk + (−2t³ + 3t²)
/// vk1 + td (t³ − t²) ak1`, then normalised.
fn spec_cubic(vk: Q, bk: Q, vk1: Q, ak1: Q, td: f64, t: f64) -> Q {
    let (t2, t3) = (t * t, t * t * t);
    let v = add(
        add(
            scale(vk, 2.0 * t3 - 3.0 * t2 + 1.0),
            scale(bk, td * (t3 - 2.0 * t2 + t)),
        ),
        add(scale(vk1, -2.0 * t3 + 3.0 * t2), scale(ak1, td * (t3 - t2))),
    );
    normalize(v)
}

fn i8_value(c: i8) -> f64 {
    (c as f64 / 127.0).max(-1.0)
}
fn i16_value(c: i16) -> f64 {
    (c as f64 / 32767.0).max(-1.0)
}

fn times(rng: &mut R, n: usize) -> Vec<f32> {
    let mut t = vec![rng.uniform(-1.0, 1.0) as f32];
    for _ in 1..n {
        let last = *t.last().unwrap();
        t.push(last + rng.uniform(0.05, 2.0) as f32);
    }
    t
}

macro_rules! gltf_tests {
    ($name:ident, $prec:path, $real:ty, linear: $lin:expr, cubic: $cub:expr) => {
        mod $name {
            use super::*;
            use p::{GltfInterpolation as I, GltfOutput as O, GltfSampler, Rotation};
            use proptest::prelude::*;
            use rot_core::Error;
            use $prec as p;
            type Real = $real;
            const EPS: f64 = Real::EPSILON as f64;

            fn q(r: Rotation) -> Q {
                let v = r.to_quat();
                [v.x as f64, v.y as f64, v.z as f64, v.w as f64]
            }
            fn from(v: &[f32], i: usize) -> Q {
                [v[4 * i] as f64, v[4 * i + 1] as f64, v[4 * i + 2] as f64, v[4 * i + 3] as f64]
            }

            #[test]
            fn step_holds_each_key_until_the_next() {
                let mut rng = R::new(1);
                let t = times(&mut rng, 6);
                let v: Vec<f32> = (0..6).flat_map(|_| rng.quat()).map(|c| c as f32).collect();
                let s = GltfSampler::new(I::Step, &t, O::Float(&v)).unwrap();
                for k in 0..5 {
                    for u in [0.0, 0.3, 0.999] {
                        let tc = t[k] as Real + u * (t[k + 1] - t[k]) as Real;
                        assert!(angle(q(s.sample(tc).unwrap()), from(&v, k)) <= 4.0 * EPS);
                    }
                    assert!(angle(q(s.sample(t[k + 1] as Real).unwrap()), from(&v, k + 1)) <= 4.0 * EPS);
                }
                assert!(angle(q(s.sample(-100.0).unwrap()), from(&v, 0)) <= 4.0 * EPS);
                assert!(angle(q(s.sample(1e9).unwrap()), from(&v, 5)) <= 4.0 * EPS);
            }

            #[test]
            fn linear_is_the_specifications_slerp_the_short_way() {
                let mut rng = R::new(2);
                let mut worst: f64 = 0.0;
                let mut negative = 0;
                for _ in 0..200 {
                    let t = times(&mut rng, 4);
                    let v: Vec<f32> = (0..4).flat_map(|_| rng.quat()).map(|c| c as f32).collect();
                    let s = GltfSampler::new(I::Linear, &t, O::Float(&v)).unwrap();
                    for k in 0..3 {
                        let (a, b) = (normalize(from(&v, k)), normalize(from(&v, k + 1)));
                        if dot(a, b) < 0.0 {
                            negative += 1;
                        }
                        for i in 1..10 {
                            let u = i as f64 / 10.0;
                            let td = t[k + 1] as f64 - t[k] as f64;
                            let tc = (t[k] as f64 + u * td) as Real;
                            let u = (tc as f64 - t[k] as f64) / td; // the time as sampled
                            let want = spec_slerp(a, b, u);
                            worst = worst.max(angle(q(s.sample(tc).unwrap()), want));
                        }
                    }
                }
                println!(
                    "measured {}: LINEAR within {:.1}ε rad of the specification's slerp ({negative} \
                     segments with a negative dot product, taken the short way)",
                    stringify!($name),
                    worst / EPS
                );
                assert!(negative > 100);
                assert!(worst <= $lin * EPS, "{worst:e}");
            }

            #[test]
            fn cubicspline_is_the_hermite_cubic_in_r4_normalised() {
                let mut rng = R::new(3);
                let mut worst: f64 = 0.0;
                for case in 0..200 {
                    let n = 2 + case % 5;
                    let t = times(&mut rng, n);
                    // Keys of random signs (never flipped by the sampler), tangents of any size.
                    let v: Vec<f32> = (0..n)
                        .flat_map(|_| {
                            let a: Vec<f64> = (0..4).map(|_| rng.sym() * 2.0).collect();
                            let k = rng.quat();
                            let b: Vec<f64> = (0..4).map(|_| rng.sym() * 2.0).collect();
                            a.into_iter().chain(k).chain(b).collect::<Vec<_>>()
                        })
                        .map(|c| c as f32)
                        .collect();
                    let s = GltfSampler::new(I::CubicSpline, &t, O::Float(&v)).unwrap();
                    let part = |k: usize, j: usize| from(&v, 3 * k + j);
                    for k in 0..n - 1 {
                        let td = t[k + 1] as f64 - t[k] as f64;
                        for i in 1..10 {
                            let tc = (t[k] as f64 + i as f64 / 10.0 * td) as Real;
                            let u = (tc as f64 - t[k] as f64) / td;
                            let want = spec_cubic(part(k, 1), part(k, 2), part(k + 1, 1), part(k + 1, 0), td, u);
                            match s.sample(tc) {
                                Ok(r) => worst = worst.max(angle(q(r), want)),
                                Err(e) => panic!("{e}"),
                            }
                        }
                        // At the keys: the value, normalised; never the tangents.
                        assert!(angle(q(s.sample(t[k] as Real).unwrap()), part(k, 1)) <= 4.0 * EPS);
                    }
                    assert!(angle(q(s.sample(t[n - 1] as Real + 5.0).unwrap()), part(n - 1, 1)) <= 4.0 * EPS);
                }
                println!(
                    "measured {}: CUBICSPLINE within {:.1}ε rad of the specification's cubic",
                    stringify!($name),
                    worst / EPS
                );
                assert!(worst <= $cub * EPS, "{worst:e}");
            }

            #[test]
            fn cubicspline_scales_the_tangents_by_the_key_interval() {
                // One key interval of 4 s: the out-tangent's weight is 4·(t³ − 2t² + t).
                let t = [0.0f32, 4.0];
                let v = [
                    0.0, 0.0, 0.0, 0.0, /* value */ 0.0, 0.0, 0.0, 1.0, /* out */ 0.25, 0.0, 0.0, 0.0,
                    0.0, 0.0, 0.0, 0.0, /* value */ 0.0, 0.0, 0.0, 1.0, /* out */ 0.0, 0.0, 0.0, 0.0,
                ];
                let s = GltfSampler::new(I::CubicSpline, &t, O::Float(&v)).unwrap();
                let got = q(s.sample(2.0).unwrap());
                // t = 0.5: x = 4 · 0.125 · 0.25 = 0.125, w = 0.5 + 0.5 = 1.
                let want = normalize([0.125, 0.0, 0.0, 1.0]);
                assert!(angle(got, want) <= 4.0 * EPS, "{got:?}");
            }

            #[test]
            fn cubicspline_does_not_flip_opposite_keys() {
                // v1 = −v0 (the same rotation): the cubic in R⁴ passes through zero at the
                // middle, so the specification's result has no direction there.
                let t = [0.0f32, 1.0];
                let v = [
                    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0,
                    0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0,
                ];
                let s = GltfSampler::new(I::CubicSpline, &t, O::Float(&v)).unwrap();
                assert_eq!(s.sample(0.5), Err(Error::ZeroNorm));
                let r = q(s.sample(0.75).unwrap());
                assert!(r[3] < 0.0, "{r:?}"); // nearer the second key, w = −1: not flipped
            }

            #[test]
            fn normalized_integers_read_as_the_specification_converts_them() {
                let mut rng = R::new(4);
                let t = times(&mut rng, 5);
                let b: Vec<i8> = (0..20).map(|i| if i == 3 { -128 } else { (rng.sym() * 127.0) as i8 }).collect();
                let h: Vec<i16> = (0..20).map(|i| if i == 7 { i16::MIN } else { (rng.sym() * 32767.0) as i16 }).collect();
                for mode in [I::Step, I::Linear] {
                    let sb = GltfSampler::new(mode, &t, O::Byte(&b)).unwrap();
                    let sh = GltfSampler::new(mode, &t, O::Short(&h)).unwrap();
                    for k in 0..5 {
                        let kb = [0, 1, 2, 3].map(|j| i8_value(b[4 * k + j]));
                        let kh = [0, 1, 2, 3].map(|j| i16_value(h[4 * k + j]));
                        assert!(angle(q(sb.sample(t[k] as Real).unwrap()), kb) <= 4.0 * EPS);
                        assert!(angle(q(sh.sample(t[k] as Real).unwrap()), kh) <= 4.0 * EPS);
                    }
                    if mode == I::Linear {
                        let tc = (t[1] as f64 * 0.6 + t[2] as f64 * 0.4) as Real;
                        let u = (tc as f64 - t[1] as f64) / (t[2] as f64 - t[1] as f64);
                        let kb = |k: usize| normalize([0, 1, 2, 3].map(|j| i8_value(b[4 * k + j])));
                        let want = spec_slerp(kb(1), kb(2), u);
                        assert!(angle(q(sb.sample(tc).unwrap()), want) <= $lin * EPS);
                    }
                }
                assert_eq!(i8_value(-128), -1.0);
                assert_eq!(i16_value(i16::MIN), -1.0);
            }

            #[test]
            fn bad_keyframes_are_typed_errors() {
                let v = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
                assert!(matches!(GltfSampler::new(I::Linear, &[], O::Float(&[])), Err(Error::OutOfRange { .. })));
                assert!(matches!(GltfSampler::new(I::Linear, &[1.0, 1.0], O::Float(&v)), Err(Error::OutOfRange { .. })));
                assert!(matches!(GltfSampler::new(I::Step, &[2.0, 1.0], O::Float(&v)), Err(Error::OutOfRange { .. })));
                assert_eq!(GltfSampler::new(I::Linear, &[0.0, f32::NAN], O::Float(&v)), Err(Error::NonFinite));
                assert_eq!(
                    GltfSampler::new(I::Linear, &[0.0, 1.0, 2.0], O::Float(&v)),
                    Err(Error::LengthMismatch { expected: 12, found: 8 })
                );
                assert_eq!(
                    GltfSampler::new(I::CubicSpline, &[0.0, 1.0], O::Float(&v)),
                    Err(Error::LengthMismatch { expected: 24, found: 8 })
                );
                assert!(matches!(
                    GltfSampler::new(I::CubicSpline, &[0.0], O::Float(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0])),
                    Err(Error::OutOfRange { .. })
                ));
                let mut inf = v;
                inf[5] = f32::INFINITY;
                assert_eq!(GltfSampler::new(I::Step, &[0.0, 1.0], O::Float(&inf)), Err(Error::NonFinite));
                let zero = [0i8; 8];
                assert_eq!(GltfSampler::new(I::Step, &[0.0, 1.0], O::Byte(&zero)), Err(Error::ZeroNorm));
                assert_eq!(I::from_name("STEP"), Ok(I::Step));
                assert_eq!(I::from_name("LINEAR"), Ok(I::Linear));
                assert_eq!(I::from_name("CUBICSPLINE"), Ok(I::CubicSpline));
                assert!(matches!(I::from_name("SLERP"), Err(Error::OutOfRange { .. })));
                // One key: every time gives it.
                let one = GltfSampler::new(I::Linear, &[3.0], O::Float(&v[..4])).unwrap();
                assert_eq!(one.sample(-1.0), Ok(Rotation::IDENTITY));
                assert_eq!(one.sample(Real::NAN), Ok(Rotation::IDENTITY));
                assert_eq!(one.interpolation(), I::Linear);
                assert_eq!(one.times(), &[3.0]);
            }

            proptest! {
                #![proptest_config(ProptestConfig::with_cases(64))]
                #[test]
                fn samplers_return_the_keys_at_the_key_times(seed in any::<u64>(), n in 2usize..8, mode in 0u8..3, kind in 0u8..3) {
                    let mut rng = R::new(seed);
                    let t = times(&mut rng, n);
                    let mode = [I::Step, I::Linear, I::CubicSpline][mode as usize];
                    let per = if mode == I::CubicSpline { 12 } else { 4 };
                    let raw: Vec<f64> = (0..n * per / 4).flat_map(|_| rng.quat()).collect();
                    let f: Vec<f32> = raw.iter().map(|&c| c as f32).collect();
                    let b: Vec<i8> = raw.iter().map(|&c| (c * 127.0).round() as i8).collect();
                    let h: Vec<i16> = raw.iter().map(|&c| (c * 32767.0).round() as i16).collect();
                    let out = match kind { 0 => O::Float(&f), 1 => O::Byte(&b), _ => O::Short(&h) };
                    let value = |i: usize| -> f64 { match kind {
                        0 => f[i] as f64, 1 => i8_value(b[i]), _ => i16_value(h[i]) } };
                    let s = GltfSampler::new(mode, &t, out).unwrap();
                    for k in 0..n {
                        let base = if mode == I::CubicSpline { 12 * k + 4 } else { 4 * k };
                        let want = [value(base), value(base + 1), value(base + 2), value(base + 3)];
                        let got = q(s.sample(t[k] as Real).unwrap());
                        prop_assert!(angle(got, want) <= 4.0 * EPS, "key {}: {:?} {:?}", k, got, want);
                    }
                    let before = q(s.sample(t[0] as Real - 1.0).unwrap());
                    let first = if mode == I::CubicSpline { 4 } else { 0 };
                    prop_assert!(angle(before, [value(first), value(first + 1), value(first + 2), value(first + 3)]) <= 4.0 * EPS);
                }
            }
        }
    };
}

gltf_tests!(f32, rot_core, f32, linear: 4.0, cubic: 16.0);
gltf_tests!(f64, rot_core::f64, f64, linear: 4.0, cubic: 4.0);
