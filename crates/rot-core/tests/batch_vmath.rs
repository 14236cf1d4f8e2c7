//! The vectorised `sin_cos` and `atan2` of the batch backends, against the standard library
//! over dense samples of their whole domains: the ulp bounds stated in `rot_core::batch`.
//!
//! f32 results are compared with the f64 standard library on the same input (exact to far
//! below an f32 ulp), f64 results with the f64 standard library (within its own ulp). Print
//! the measured worst cases with
//! `cargo test -p rot-core --test batch_vmath -- --nocapture 2>&1 | grep measured`.

mod common;
use common::Rng;

/// Sample points for `sin_cos`: uniform over the reduced range and beyond the polynomial's
/// limit, small and tiny arguments, and every float within a few ulp of `k·π/2`.
fn sincos_points(limit: f64, near_ulp: impl Fn(f64, i32) -> f64) -> Vec<f64> {
    let mut rng = Rng::new(0x51C0);
    let mut v: Vec<f64> = Vec::new();
    for _ in 0..100_000 {
        v.push(rng.uniform(-4.0, 4.0));
        v.push(rng.uniform(-1.3 * limit, 1.3 * limit));
        v.push(rng.sym() * 10f64.powf(rng.uniform(-30.0, 3.0)));
    }
    let mut k = 1.0;
    while k < limit * 0.63 {
        let c = k * core::f64::consts::FRAC_PI_2;
        for d in -3..=3 {
            v.push(near_ulp(c, d));
            v.push(-near_ulp(c, d));
        }
        k = if k < 2000.0 {
            k + 1.0
        } else {
            (k * 1.01).round()
        };
    }
    v.extend([0.0, -0.0, 1e-40, -1e-40, 1e30, -1e30]);
    v
}

/// Sample points `(y, x)` for `atan2`: every direction at many radii, the axes and diagonals,
/// signed zeros, and ratios near the reduction's switch at `tan(π/8)`.
fn atan2_points() -> Vec<(f64, f64)> {
    let mut rng = Rng::new(0xA7A2);
    let mut v = Vec::new();
    for _ in 0..300_000 {
        let a = rng.uniform(-core::f64::consts::PI, core::f64::consts::PI);
        let r = 10f64.powf(rng.uniform(-30.0, 30.0));
        v.push((r * a.sin(), r * a.cos()));
    }
    for _ in 0..50_000 {
        let t = 0.414_213_562 * (1.0 + 1e-6 * rng.sym());
        let s = if rng.unit() < 0.5 { -1.0 } else { 1.0 };
        v.push((s * t, 1.0));
        v.push((1.0, s * t));
    }
    for (y, x) in [
        (0.0, 1.0),
        (-0.0, 1.0),
        (0.0, -1.0),
        (-0.0, -1.0),
        (1.0, 0.0),
        (-1.0, 0.0),
        (1.0, -0.0),
        (0.0, 0.0),
        (-0.0, 0.0),
        (0.0, -0.0),
        (-0.0, -0.0),
        (1.0, 1.0),
        (-1.0, 1.0),
        (1.0, -1.0),
        (-1.0, -1.0),
    ] {
        v.push((y, x));
    }
    v
}

macro_rules! vmath_suite {
    ($name:ident, $Real:ident, $module:ident,
     sin_ulp: $sin_ulp:expr, sin_ulp_any: $sin_ulp_any:expr, sin_abs: $sin_abs:expr, atan2_ulp: $atan2_ulp:expr,
     wide_sin_ulp: $wide_sin_ulp:expr, wide_abs: $wide_abs:expr) => {
        mod $name {
            use super::*;
            use rot_core::$module::batch::{Backend, Batch};
            type Real = $Real;

            /// One ulp of the value `r` (given exactly, in f64) in this precision.
            fn ulp(r: f64) -> f64 {
                let a = (r as Real).abs();
                if a == 0.0 {
                    return f64::from(Real::MIN_POSITIVE) * f64::from(Real::EPSILON);
                }
                f64::from(Real::from_bits(a.to_bits() + 1) - a)
            }

            fn near_ulp(c: f64, d: i32) -> f64 {
                let mut x = c as Real;
                for _ in 0..d.abs() {
                    // c > 0: the neighbouring floats by their bits.
                    x = Real::from_bits(if d > 0 {
                        x.to_bits() + 1
                    } else {
                        x.to_bits() - 1
                    });
                }
                f64::from(x)
            }

            fn backends() -> impl Iterator<Item = Batch> {
                Backend::available()
                    .filter(|b| *b != Backend::Scalar)
                    .filter_map(Batch::with_backend)
            }

            #[test]
            fn sin_cos_is_within_its_ulp_bound_of_the_standard_library() {
                let xs: Vec<Real> = sincos_points(6000.0, near_ulp)
                    .into_iter()
                    .map(|x| x as Real)
                    .collect();
                for b in backends() {
                    let mut out = vec![[0.0 as Real; 2]; xs.len()];
                    b.sin_cos(&xs, &mut out).unwrap();
                    // Worst ulp error for |x| <= 16 and anywhere, worst absolute error.
                    let (mut small, mut any, mut worst_abs, mut at) = (0.0f64, 0.0f64, 0.0f64, 0.0);
                    for (x, [s, c]) in xs.iter().zip(&out) {
                        let x64 = f64::from(*x);
                        for (got, want) in [(*s, x64.sin()), (*c, x64.cos())] {
                            let err = (f64::from(got) - want).abs();
                            worst_abs = worst_abs.max(err);
                            let u = err / ulp(want);
                            if x64.abs() <= 16.0 && u > small {
                                (small, at) = (u, x64);
                            }
                            any = any.max(u);
                        }
                    }
                    eprintln!(
                        "measured {} {}: sin_cos worst {small:.3} ulp for |x| <= 16 (at {at:e}), \
                         {any:.3} ulp anywhere, worst absolute {worst_abs:e}",
                        stringify!($Real),
                        b.backend().name()
                    );
                    assert!(small <= $sin_ulp, "{small} ulp at {at:e}");
                    assert!(any <= $sin_ulp_any, "{any} ulp");
                    assert!(worst_abs <= $sin_abs, "{worst_abs:e}");
                }
            }

            #[test]
            fn atan2_is_within_its_ulp_bound_of_the_standard_library() {
                let pts: Vec<(Real, Real)> = atan2_points()
                    .into_iter()
                    .map(|(y, x)| (y as Real, x as Real))
                    .collect();
                let y: Vec<Real> = pts.iter().map(|p| p.0).collect();
                let x: Vec<Real> = pts.iter().map(|p| p.1).collect();
                for b in backends() {
                    let mut out = vec![0.0 as Real; y.len()];
                    b.atan2(&y, &x, &mut out).unwrap();
                    let (mut worst, mut at) = (0.0f64, (0.0, 0.0));
                    for ((y, x), got) in y.iter().zip(&x).zip(&out) {
                        let want = f64::from(*y).atan2(f64::from(*x));
                        let u = (f64::from(*got) - want).abs() / ulp(want);
                        if u > worst {
                            (worst, at) = (u, (*y, *x));
                        }
                        // Signs of zero and the ends of the range as the standard library's.
                        if want == 0.0 || want.abs() == core::f64::consts::PI {
                            assert_eq!(f64::from(*got).to_bits(), (want as Real as f64).to_bits());
                        }
                        assert!(got.abs() <= core::$Real::consts::PI);
                    }
                    eprintln!(
                        "measured {} {}: atan2 worst {worst:.3} ulp (at y, x = {at:?})",
                        stringify!($Real),
                        b.backend().name()
                    );
                    assert!(worst <= $atan2_ulp, "{worst} ulp at {at:?}");
                }
            }

            /// The half-angle `sin_cos` of Euler → quaternion, whose polynomials cover
            /// `|h| ≤ WIDE_LIMIT` (a little above π/2) with no reduction: read back from the
            /// quaternion of the extrinsic `xyz` angles `[2h, 0, 0]`, `[sin h, 0, 0, cos h]`
            /// exactly (the other factors are sin 0 = 0 and cos 0 = 1). `sin` is held to ulps
            /// of its value, `cos` to absolute error (ulps of 1), which is what the products of a
            /// quaternion's components need. Beyond the interval the reduced `sin_cos` serves.
            #[test]
            fn euler_half_angle_sin_cos_over_the_wide_interval() {
                use rot_core::{Convention, EulerFrame, Sequence};
                let c = Convention::new(Sequence::XYZ, EulerFrame::Extrinsic);
                let mut rng = Rng::new(0x31DE);
                // The end of the wide interval (a little above π/2).
                #[allow(clippy::approx_constant)]
                let end = 1.570_8;
                let mut h: Vec<f64> = (0..200_000).map(|_| rng.uniform(-end, end)).collect();
                for _ in 0..20_000 {
                    h.push(rng.sym() * 10f64.powf(rng.uniform(-30.0, 0.0)));
                }
                let top = core::f64::consts::FRAC_PI_2;
                for d in -40..=40 {
                    h.push(near_ulp(top, d));
                    h.push(-near_ulp(top, d));
                }
                h.extend([0.0, -0.0, end, -end, end + 1e-4, -end - 1e-4, 3.0, -7.0, 6000.5]);
                let angles: Vec<[Real; 3]> = h.iter().map(|h| [(2.0 * h) as Real, 0.0, 0.0]).collect();
                for b in backends() {
                    let mut q = vec![[0.0 as Real; 4]; angles.len()];
                    b.euler_to_quat(c, &angles, &mut q).unwrap();
                    let (mut sin_ulp, mut cos_abs, mut at) = (0.0f64, 0.0f64, 0.0);
                    for (a, q) in angles.iter().zip(&q) {
                        let h = f64::from(a[0]) / 2.0;
                        assert_eq!((q[1], q[2]), (0.0, 0.0));
                        let u = (f64::from(q[0]) - h.sin()).abs() / ulp(h.sin());
                        if u > sin_ulp {
                            (sin_ulp, at) = (u, h);
                        }
                        cos_abs = cos_abs.max((f64::from(q[3]) - h.cos()).abs());
                    }
                    // The wide polynomials did run: their results differ from the reduced
                    // `sin_cos`'s (`batch::sin_cos`) for some of the points within the interval.
                    let inner: Vec<Real> = h.iter().take(1000).map(|h| *h as Real).collect();
                    let mut reduced = vec![[0.0 as Real; 2]; inner.len()];
                    b.sin_cos(&inner, &mut reduced).unwrap();
                    let differ = q.iter().zip(&reduced).filter(|(q, r)| q[0] != r[0] || q[3] != r[1]).count();
                    assert!(differ > 100, "{differ} of 1000 differ from the reduced sin_cos");
                    let cos_ulp1 = cos_abs / f64::from(Real::EPSILON);
                    eprintln!(
                        "measured {} {}: Euler half-angle sin_cos: sin {sin_ulp:.3} ulp (at {at:e}), \
                         cos {cos_abs:e} absolute ({cos_ulp1:.3} ulp of 1)",
                        stringify!($Real),
                        b.backend().name()
                    );
                    assert!(sin_ulp <= $wide_sin_ulp, "{sin_ulp} ulp at {at:e}");
                    assert!(cos_abs <= $wide_abs, "{cos_abs:e}");
                }
            }

            #[test]
            fn nan_in_gives_nan_out() {
                for b in backends() {
                    let mut sc = [[0.0 as Real; 2]; 3];
                    b.sin_cos(&[Real::NAN, Real::INFINITY, -Real::INFINITY], &mut sc)
                        .unwrap();
                    assert!(sc.iter().flatten().all(|v| v.is_nan()));
                    let mut out = [0.0 as Real; 2];
                    b.atan2(&[Real::NAN, 1.0], &[1.0, Real::NAN], &mut out)
                        .unwrap();
                    assert!(out.iter().all(|v| v.is_nan()));
                }
            }
        }
    };
}

vmath_suite!(single, f32, f32, sin_ulp: 0.9, sin_ulp_any: 2.25, sin_abs: 5.2e-8, atan2_ulp: 1.45,
    wide_sin_ulp: 2.1, wide_abs: 7.2e-8);
vmath_suite!(double, f64, f64, sin_ulp: 1.05, sin_ulp_any: 1.05, sin_abs: 1.12e-16, atan2_ulp: 1.05,
    wide_sin_ulp: 2.1, wide_abs: 1.2e-16);
