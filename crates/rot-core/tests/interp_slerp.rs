//! Accuracy of slerp, slerp_fast, slerp_long, nlerp against an f64 reference of the exact
//! great arc, both precisions. Print the measured worst cases with
//! `cargo test -p rot-core --test interp_slerp -- --nocapture`.

mod common;
use common::Rng;

fn dot4(a: [f64; 4], b: [f64; 4]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}
fn norm4(a: [f64; 4]) -> f64 {
    dot4(a, a).sqrt()
}
fn scale4(a: [f64; 4], s: f64) -> [f64; 4] {
    [a[0] * s, a[1] * s, a[2] * s, a[3] * s]
}
fn add4(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
}
fn sub4(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
}
/// Hamilton product of [x, y, z, w] quaternions.
fn mul4(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}
/// The quaternion of the rotation by `angle` about the unit `axis`.
fn axis_angle4(axis: [f64; 3], angle: f64) -> [f64; 4] {
    let (s, c) = (0.5 * angle).sin_cos();
    [axis[0] * s, axis[1] * s, axis[2] * s, c]
}
/// The angle between the rotations of two (not necessarily unit) quaternions.
fn rot_angle(a: [f64; 4], b: [f64; 4]) -> f64 {
    let a = scale4(a, 1.0 / norm4(a));
    let mut b = scale4(b, 1.0 / norm4(b));
    if dot4(a, b) < 0.0 {
        b = scale4(b, -1.0);
    }
    4.0 * norm4(sub4(a, b)).atan2(norm4(add4(a, b)))
}
/// The exact point at `t` on the great arc through the directions of `a` and `b`, evaluated in
/// f64 as `cos(tθ)·â + sin(tθ)·ê`, `ê` the unit part of `b` orthogonal to `a`. `ê` is formed
/// from `δ = b ∓ a` (exact for nearly (anti)parallel inputs, by Sterbenz) without normalising
/// `a` and `b` first (which would round each component and perturb the tiny `δ`), so the
/// reference stays accurate where `sin θ → 0`.
fn great_arc(a: [f64; 4], b: [f64; 4], t: f64) -> [f64; 4] {
    let d = dot4(a, b);
    let sigma = if d < 0.0 { -1.0 } else { 1.0 };
    let delta = sub4(b, scale4(a, sigma));
    let e = sub4(delta, scale4(a, dot4(a, delta) / dot4(a, a)));
    let s = norm4(e);
    let na = norm4(a);
    if s == 0.0 {
        return scale4(a, 1.0 / na);
    }
    let theta = (s * na).atan2(d);
    add4(
        scale4(a, (t * theta).cos() / na),
        scale4(e, (t * theta).sin() / s),
    )
}

/// The test pairs: (a, b) as f64 quaternions, unit, in five families.
fn pairs(rng: &mut Rng) -> Vec<(&'static str, [f64; 4], [f64; 4])> {
    let mut v = Vec::new();
    for _ in 0..3000 {
        v.push(("random", rng.quat(), rng.quat()));
    }
    for _ in 0..300 {
        let a = rng.quat();
        v.push(("identical", a, a));
        v.push(("identical", a, scale4(a, -1.0)));
    }
    for &angle in &[1e-7, 3e-7, 1e-6, 1e-5, 1e-3] {
        for _ in 0..200 {
            let a = rng.quat();
            let b = mul4(a, axis_angle4(rng.unit3(), angle));
            v.push(("1e-7 apart", a, b));
            v.push(("1e-7 apart", a, scale4(b, -1.0)));
        }
    }
    // Quaternions nearly antipodal (the same rotation up to a small angle) and rotations
    // nearly a half turn apart (quaternions nearly orthogonal, dot ≈ 0).
    for &eps in &[0.0, 1e-9, 1e-7, 1e-6, 1e-4, 1e-2, 0.1] {
        for _ in 0..200 {
            let a = rng.quat();
            let b = mul4(a, axis_angle4(rng.unit3(), eps));
            v.push(("near-antipodal", a, scale4(b, -1.0)));
            let c = mul4(a, axis_angle4(rng.unit3(), core::f64::consts::PI - eps));
            v.push(("near-half-turn", a, c));
            v.push(("near-half-turn", a, scale4(c, -1.0)));
        }
    }
    v
}

fn ts(rng: &mut Rng) -> Vec<f64> {
    let mut t = vec![
        0.0,
        1.0,
        0.5,
        1e-7,
        1.0 - 1e-7,
        0.25,
        0.75,
        0.5 - 1e-7,
        0.5 + 1e-7,
    ];
    for _ in 0..12 {
        t.push(rng.unit());
    }
    t
}

macro_rules! slerp_accuracy {
    ($name:ident, $prec:path, $real:ty, $vec4:ty,
     angle: $angle_bound:expr, unit: $unit_bound:expr, long: $long_bound:expr,
     extrapolate: $ext_bound:expr, nlerp: $nlerp_bound:expr) => {
        mod $name {
            use super::*;
            use p::Rotation;
            use $prec as p;
            type Real = $real;

            fn rot(q: [f64; 4]) -> Rotation {
                Rotation::from_xyzw(q[0] as Real, q[1] as Real, q[2] as Real, q[3] as Real).unwrap()
            }
            fn q64(r: Rotation) -> [f64; 4] {
                let [x, y, z, w] = r.to_xyzw();
                [x as f64, y as f64, z as f64, w as f64]
            }
            /// The sign decision slerp makes, replicated in the tested precision.
            fn flips(a: Rotation, b: Rotation) -> bool {
                <$vec4>::from(a.to_quat()).dot(<$vec4>::from(b.to_quat())) < 0.0
            }

            struct Worst {
                angle: f64,
                unit: f64,
                what: String,
            }
            impl Worst {
                fn new() -> Worst {
                    Worst {
                        angle: 0.0,
                        unit: 0.0,
                        what: String::new(),
                    }
                }
                fn see(&mut self, family: &str, t: f64, got: [f64; 4], want: [f64; 4]) {
                    let e = rot_angle(got, want);
                    let u = (norm4(got) - 1.0).abs();
                    assert!(e.is_finite() && u.is_finite(), "{family} t={t}: {got:?}");
                    if e > self.angle {
                        self.angle = e;
                        self.what = format!("{family} t={t}");
                    }
                    self.unit = self.unit.max(u);
                }
                /// Prints the worst cases of `what` and asserts them within the bounds.
                fn report(&self, what: &str, angle_bound: f64, unit_bound: f64) {
                    println!(
                        "{}: {what} worst angle {:.3e} rad ({}), unit {:.3e}",
                        stringify!($name),
                        self.angle,
                        self.what,
                        self.unit
                    );
                    assert!(
                        self.angle <= angle_bound,
                        "angle {:e} at {}",
                        self.angle,
                        self.what
                    );
                    assert!(self.unit <= unit_bound, "unit {:e}", self.unit);
                }
            }

            /// Runs `f` over every pair and t, compares with the exact short-way arc.
            fn sweep(f: impl Fn(Rotation, Rotation, Real) -> Rotation, short: bool) -> Worst {
                let mut rng = Rng(0x5EED);
                let mut w = Worst::new();
                let tv = ts(&mut rng);
                for (family, a, b) in pairs(&mut rng) {
                    let (ra, rb) = (rot(a), rot(b));
                    let (a, mut b) = (q64(ra), q64(rb));
                    if short && flips(ra, rb) {
                        b = scale4(b, -1.0);
                    }
                    for &t in &tv {
                        let t = t as Real;
                        let got = q64(f(ra, rb, t));
                        w.see(family, t as f64, got, great_arc(a, b, t as f64));
                    }
                }
                w
            }

            #[test]
            fn slerp_is_within_bound_of_the_exact_great_arc() {
                let w = sweep(|a, b, t| a.slerp(b, t), true);
                w.report("slerp", $angle_bound, $unit_bound);
            }

            #[test]
            fn slerp_fast_is_within_bound_of_the_exact_great_arc() {
                let w = sweep(|a, b, t| a.slerp_fast(b, t), true);
                w.report("slerp_fast", $angle_bound, $unit_bound);
            }

            #[test]
            fn slerp_long_follows_the_arc_through_the_quaternions_as_given() {
                // Excluding exactly antipodal quaternions, where the arc is undefined.
                let mut rng = Rng(0x10A6);
                let mut w = Worst::new();
                let tv = ts(&mut rng);
                for (family, a, b) in pairs(&mut rng) {
                    let (ra, rb) = (rot(a), rot(b));
                    let (a, b) = (q64(ra), q64(rb));
                    if norm4(add4(a, b)) == 0.0 {
                        continue;
                    }
                    for &t in &tv {
                        let t = t as Real;
                        let got = q64(ra.slerp_long(rb, t));
                        w.see(family, t as f64, got, great_arc(a, b, t as f64));
                    }
                }
                w.report("slerp_long", $long_bound, $long_bound);
            }

            #[test]
            fn slerp_extrapolates_along_the_same_arc() {
                let mut rng = Rng(0xE7);
                let mut w = Worst::new();
                for (family, a, b) in pairs(&mut rng) {
                    let (ra, rb) = (rot(a), rot(b));
                    let (a, mut b) = (q64(ra), q64(rb));
                    if flips(ra, rb) {
                        b = scale4(b, -1.0);
                    }
                    for &t in &[-1.0, -0.25, -1e-6, 1.0 + 1e-6, 1.5, 2.0] {
                        let got = q64(ra.slerp(rb, t as Real));
                        w.see(family, t, got, great_arc(a, b, t));
                    }
                }
                // Extrapolation to |t| ≤ 2 amplifies the rounding of the inputs.
                w.report("slerp extrapolation", $ext_bound, $unit_bound);
            }

            #[test]
            fn slerp_hits_both_endpoints_exactly() {
                let mut rng = Rng(0xE0);
                for (_, a, b) in pairs(&mut rng) {
                    let (ra, rb) = (rot(a), rot(b));
                    let rb_short = if flips(ra, rb) { -rb } else { rb };
                    for f in [Rotation::slerp, Rotation::slerp_fast] {
                        assert_eq!(f(ra, rb, 0.0), ra);
                        assert_eq!(f(ra, rb, 1.0), rb_short);
                    }
                    assert_eq!(ra.slerp_long(rb, 0.0), ra);
                    assert_eq!(ra.slerp_long(rb, 1.0), rb);
                }
            }

            #[test]
            fn nlerp_follows_the_same_path_as_slerp() {
                // nlerp(t) lies on the slerp arc; its parameter differs, its path does not.
                let mut rng = Rng(0x41);
                let mut worst: f64 = 0.0;
                for (_, a, b) in pairs(&mut rng) {
                    let (ra, rb) = (rot(a), rot(b));
                    let (a, mut b) = (q64(ra), q64(rb));
                    if flips(ra, rb) {
                        b = scale4(b, -1.0);
                    }
                    for &t in &[0.0, 0.2, 0.5, 0.9, 1.0] {
                        let got = q64(ra.nlerp(rb, t as Real));
                        let lerp = add4(scale4(a, 1.0 - t), scale4(b, t));
                        worst = worst.max(rot_angle(got, lerp));
                        assert!((norm4(got) - 1.0).abs() <= $unit_bound);
                    }
                }
                println!("{}: nlerp worst angle {worst:.3e} rad", stringify!($name));
                assert!(worst <= $nlerp_bound);
            }
        }
    };
}

slerp_accuracy!(f32_accuracy, rot_core::f32, f32, rot_core::glam::Vec4,
    angle: 3.5e-7, unit: 3.5e-7, long: 6e-7, extrapolate: 5e-7, nlerp: 3e-7);
slerp_accuracy!(f64_accuracy, rot_core::f64, f64, rot_core::glam::DVec4,
    angle: 1.3e-15, unit: 1e-15, long: 2e-15, extrapolate: 2e-15, nlerp: 1.2e-15);

/// Ends that differ only by rounding (one a scaled copy of the other), extrapolated to huge
/// `|t|`: the arc's direction is rounding noise and was far from orthogonal to the start, so
/// the result came out up to 0.3 off unit (found by the `interp` fuzz target at t = −4e31).
#[test]
fn extrapolating_between_ends_equal_to_rounding_stays_unit() {
    use rot_core::glam::Quat;
    let a = rot_core::f32::Rotation::from_quat(Quat::from_xyzw(
        0.3779645, 0.755929, 0.3779645, 0.3779645,
    ))
    .unwrap();
    let b = rot_core::f32::Rotation::from_quat(Quat::from_xyzw(
        0.37796453, 0.75592905, 0.37796453, 0.37796453,
    ))
    .unwrap();
    for t in [-4.056_482e31f32, -1e30, -1e20, -1e10, -1e5, 1e5, 1e20, 1e30] {
        let q = a.slerp(b, t).to_quat();
        assert!(
            (q.length() - 1.0).abs() <= 3.5e-7,
            "t = {t:e}: |q| = {}",
            q.length()
        );
    }
}
