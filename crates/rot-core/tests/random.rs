//! Uniform random rotations: Kolmogorov-Smirnov tests of the distribution (the rotation angle
//! against `(θ − sin θ)/π`, the axis and a rotated vector uniform on the sphere), input
//! checks, and `Rotation::random` (feature `rand_core-0_10`) — both precisions from one macro.
//!
//! The statistics print with
//! `cargo test -p rot-core --test random --features rand_core-0_10 -- --nocapture 2>&1 | grep KS`.

mod common;

/// Samples per test.
const N: usize = 200_000;
/// The Kolmogorov-Smirnov critical value of `√n·D` at significance 0.001:
/// `√(−ln(0.001/2)/2) = 1.9495` (asymptotic, accurate for n this large).
const KS_CRITICAL: f64 = 1.9495;

/// `√n · sup |F_n(x) − F(x)|` of the samples against the continuous CDF `cdf`.
fn ks(mut xs: Vec<f64>, cdf: impl Fn(f64) -> f64) -> f64 {
    xs.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let n = xs.len() as f64;
    let mut d = 0.0f64;
    for (i, x) in xs.iter().enumerate() {
        let f = cdf(*x);
        d = d.max((i as f64 + 1.0) / n - f).max(f - i as f64 / n);
    }
    d * n.sqrt()
}

macro_rules! random_suite {
    ($name:ident, $m:ident, $t:ty) => {
        mod $name {
            use super::*;
            use rot_core::$m::{Rotation, Vec3};
            use rot_core::Error;
            use std::f64::consts::PI;
            type Real = $t;

            /// The KS statistics of (angle, axis z, axis azimuth, R·x's z) over `rs`.
            fn statistics(rs: &[Rotation]) -> [f64; 4] {
                let angle: Vec<f64> = rs.iter().map(|r| r.angle() as f64).collect();
                let axes: Vec<Vec3> = rs.iter().map(|r| r.to_axis_angle().0).collect();
                let z: Vec<f64> = axes.iter().map(|a| a.z as f64).collect();
                let phi: Vec<f64> = axes.iter().map(|a| (a.y as f64).atan2(a.x as f64)).collect();
                let rz: Vec<f64> = rs.iter().map(|r| (*r * Vec3::X).z as f64).collect();
                [
                    ks(angle, |t| (t - t.sin()) / PI),
                    ks(z, |z| (z + 1.0) / 2.0),
                    ks(phi, |p| (p + PI) / (2.0 * PI)),
                    ks(rz, |z| (z + 1.0) / 2.0),
                ]
            }

            fn report(what: &str, s: [f64; 4]) {
                println!(
                    "KS {what} ({}, n = {N}): sqrt(n)·D angle {:.3}, axis z {:.3}, axis azimuth {:.3}, R·x z {:.3} (critical {KS_CRITICAL} at 0.001)",
                    stringify!($t), s[0], s[1], s[2], s[3]
                );
                for v in s {
                    assert!(v < KS_CRITICAL, "{s:?}");
                }
            }

            #[test]
            fn from_uniform_is_uniform() {
                let mut rng = common::Rng::new(20261219);
                let rs: Vec<Rotation> = (0..N)
                    .map(|_| {
                        let mut u = || rng.unit() as Real;
                        // Rounding to f32 can give exactly 1: clamp below it.
                        let f = |x: Real| if x >= 1.0 { 1.0 - Real::EPSILON / 2.0 } else { x };
                        Rotation::from_uniform(f(u()), f(u()), f(u())).unwrap()
                    })
                    .collect();
                for r in &rs {
                    assert!(((r.to_quat().length() - 1.0).abs()) <= 2.0 * Real::EPSILON);
                }
                report("from_uniform", statistics(&rs));
            }

            #[test]
            fn a_biased_sampler_fails_the_test() {
                // Uniform quaternion components in a cube (normalised) are not uniform rotations:
                // the test must see it, or it proves nothing.
                let mut rng = common::Rng::new(5);
                let rs: Vec<Rotation> = (0..N)
                    .map(|_| {
                        let q = [rng.sym(), rng.sym(), rng.sym(), rng.sym()].map(|c| c as Real);
                        Rotation::from_xyzw(q[0], q[1], q[2], q[3]).unwrap()
                    })
                    .collect();
                let s = statistics(&rs);
                println!("KS cube-normalised quaternions ({}): angle {:.1}", stringify!($t), s[0]);
                assert!(s[0] > 5.0 * KS_CRITICAL, "{s:?}");
            }

            #[test]
            fn inputs_are_checked() {
                for bad in [1.0, -0.0 - Real::EPSILON, 2.0, -1.0] {
                    assert!(matches!(Rotation::from_uniform(bad, 0.5, 0.5), Err(Error::OutOfRange { .. })));
                    assert!(matches!(Rotation::from_uniform(0.5, 0.5, bad), Err(Error::OutOfRange { .. })));
                }
                for bad in [Real::NAN, Real::INFINITY] {
                    assert_eq!(Rotation::from_uniform(0.5, bad, 0.5), Err(Error::NonFinite));
                }
                let edge = 1.0 - Real::EPSILON / 2.0;
                for u in [[0.0, 0.0, 0.0], [edge, edge, edge], [-0.0, 0.5, edge]] {
                    let r = Rotation::from_uniform(u[0], u[1], u[2]).unwrap();
                    assert!(((r.to_quat().length() - 1.0).abs()) <= 2.0 * Real::EPSILON);
                }
            }

            #[cfg(feature = "rand_core-0_10")]
            #[test]
            fn random_from_an_rng_is_uniform() {
                use rand_core_0_10 as rand_core;
                struct SplitMix(common::Rng);
                impl rand_core::TryRng for SplitMix {
                    type Error = core::convert::Infallible;
                    fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
                        Ok((self.0.next_u64() >> 32) as u32)
                    }
                    fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
                        Ok(self.0.next_u64())
                    }
                    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
                        for b in dst {
                            *b = self.0.next_u64() as u8;
                        }
                        Ok(())
                    }
                }
                let mut g = SplitMix(common::Rng::new(99));
                let rs: Vec<Rotation> = (0..N).map(|_| Rotation::random(&mut g)).collect();
                report("random", statistics(&rs));
                // The same seed, the same rotations.
                let mut h = SplitMix(common::Rng::new(99));
                assert_eq!(Rotation::random(&mut h), rs[0]);
                // Through a trait object too.
                let dynamic: &mut dyn rand_core::Rng = &mut h;
                let _ = Rotation::random(dynamic);
            }
        }
    };
}

random_suite!(f32_random, f32, f32);
random_suite!(f64_random, f64, f64);
