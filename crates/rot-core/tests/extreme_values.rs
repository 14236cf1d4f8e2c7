//! Extreme values at every entry point: components near `Real::MAX`, subnormal ones, ±0, and
//! non-finite ones. Each checked API either gives a finite, unit (and correct) result or a
//! clear error; no API gives a silent NaN. Both precisions from one source.
//!
//! Measured worst cases print with
//! `cargo test -p rot-core --test extreme_values -- --nocapture 2>&1 | grep measured`.

macro_rules! extreme_suite {
    ($name:ident, $m:ident, $t:ty, unit: $unit:expr, angle: $angle:expr) => {
        mod $name {
            use rot_core::$m::{
                lerp, lerp_monotone, quat_exp, quat_ln, Mat2, Mat3, Mat4, Quat, Rotation,
                Rotation2, Spherical, Spline, Vec2, Vec3, Vec4,
            };
            use rot_core::{Convention, Error, SphericalSingularity};

            type Real = $t;
            const MAX: Real = Real::MAX;
            const EPS: f64 = Real::EPSILON as f64;
            const PI: Real = core::$m::consts::PI;
            /// `| |q| − 1 |` allowed for returned quaternions.
            const UNIT: f64 = $unit;
            /// Angle (rad) allowed between a result and the exact rotation of the same input.
            const ANGLE: f64 = $angle;

            /// The smallest positive subnormal.
            fn tiny() -> Real {
                Real::from_bits(1)
            }

            /// The largest subnormal.
            fn max_subnormal() -> Real {
                Real::from_bits(Real::MIN_POSITIVE.to_bits() - 1)
            }

            /// Finite magnitudes across the whole range, with signs.
            fn extremes() -> Vec<Real> {
                vec![
                    0.0,
                    -0.0,
                    1.0,
                    MAX,
                    -MAX,
                    0.5 * MAX,
                    Real::MIN_POSITIVE,
                    tiny(),
                    -tiny(),
                    max_subnormal(),
                ]
            }

            /// NaN with payloads and both infinities.
            fn non_finite() -> Vec<Real> {
                let nan_bits = Real::NAN.to_bits();
                vec![
                    Real::NAN,
                    -Real::NAN,
                    Real::from_bits(nan_bits | 1),
                    Real::from_bits(Real::INFINITY.to_bits() | 1), // signalling NaN
                    Real::INFINITY,
                    Real::NEG_INFINITY,
                ]
            }

            fn f(x: Real) -> f64 {
                x as f64
            }

            fn unit_err(r: Rotation) -> f64 {
                let q = r.to_xyzw().map(f);
                ((q.iter().map(|c| c * c).sum::<f64>()).sqrt() - 1.0).abs()
            }

            fn finite_q(r: Rotation) -> bool {
                r.to_quat().is_finite()
            }

            /// `v / |v|` in f64, scaled first (exact for f32 input, ε for f64 input).
            fn unit64<const N: usize>(v: [f64; N]) -> [f64; N] {
                let m = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
                let s = v.map(|x| x / m);
                let l = s.iter().map(|x| x * x).sum::<f64>().sqrt();
                s.map(|x| x / l)
            }

            /// The angle between a rotation and the quaternion `q` (any length), in f64.
            fn angle_to64(r: Rotation, q: [f64; 4]) -> f64 {
                let a = r.to_xyzw().map(f);
                let p = rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(a));
                p.angle_to(rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(q)))
            }

            fn measured(what: &str, x: f64) {
                eprintln!("measured {} {what}: {x:.3e}", stringify!($m));
            }

            #[test]
            fn quaternions_at_any_scale_normalise_to_unit_or_are_refused_as_zero() {
                let xs = extremes();
                let (mut worst_unit, mut worst_dir) = (0.0f64, 0.0f64);
                for &x in &xs {
                    for &y in &xs {
                        for &z in &xs {
                            for &w in &xs {
                                let q = [x, y, z, w];
                                let r = Rotation::from_quat(Quat::from_array(q));
                                assert_eq!(r, Rotation::from_xyzw(x, y, z, w));
                                assert_eq!(r, Rotation::from_wxyz(w, x, y, z));
                                assert_eq!(r, Rotation::try_from(Quat::from_array(q)));
                                if q.iter().all(|&c| c == 0.0) {
                                    assert_eq!(r, Err(Error::ZeroNorm));
                                    assert_eq!(r.unwrap_err().to_string(), "input has zero length (no direction)");
                                    continue;
                                }
                                let r = r.unwrap();
                                assert!(finite_q(r), "{q:?} -> {r:?}");
                                worst_unit = worst_unit.max(unit_err(r));
                                worst_dir = worst_dir.max(angle_to64(r, unit64(q.map(f))));
                                // The same direction, not only the same rotation.
                                let d: f64 = r.to_xyzw().map(f).iter().zip(unit64(q.map(f))).map(|(a, b)| a * b).sum();
                                assert!(d > 0.0, "{q:?} -> {r:?}");
                            }
                        }
                    }
                }
                measured("from_quat at extreme scales: | |q| - 1 |", worst_unit);
                measured("from_quat at extreme scales: angle to q/|q|", worst_dir);
                // Measured 0.62ε / 0.50ε (f32), 1.0ε / 0.50ε (f64).
                assert!(worst_unit <= 1.5 * EPS && worst_dir <= EPS);
            }

            #[test]
            fn non_finite_input_is_refused_with_non_finite_by_every_checked_constructor() {
                let msg = "input contains NaN or infinity";
                for bad in non_finite() {
                    let err = |r: Result<Rotation, Error>| {
                        assert_eq!(r, Err(Error::NonFinite), "{bad}");
                        assert_eq!(r.unwrap_err().to_string(), msg);
                    };
                    for i in 0..4 {
                        let mut q = [0.0, 0.0, 0.0, 1.0];
                        q[i] = bad;
                        err(Rotation::from_quat(Quat::from_array(q)));
                    }
                    let v = Vec3::new(bad, 0.0, 1.0);
                    err(Rotation::from_axis_angle(v, 1.0));
                    err(Rotation::from_axis_angle(Vec3::Z, bad));
                    err(Rotation::from_rotvec(v));
                    err(Rotation::from_rotvec_degrees(v));
                    err(Rotation::exp(v));
                    err(Rotation::from_rotation_arc(v, Vec3::X));
                    err(Rotation::from_rotation_arc(Vec3::X, v));
                    err(Rotation::IDENTITY.powf(bad));
                    for c in Convention::ALL {
                        err(Rotation::from_euler(c, [0.0, bad, 0.0]));
                        err(Rotation::from_euler_degrees(c, [bad, 0.0, 0.0]));
                    }
                    let mut m = Mat3::IDENTITY;
                    m.y_axis.z = bad;
                    err(Rotation::from_matrix(m));
                    err(Rotation::from_matrix_with_tolerance(m, 1.0));
                    err(Rotation::from_matrix_orthonormalize(m));
                    err(Rotation::from_rows([[1.0, 0.0, 0.0], [0.0, bad, 0.0], [0.0, 0.0, 1.0]]));
                    let mut m4 = Mat4::IDENTITY;
                    m4.w_axis.x = bad;
                    err(Rotation::from_mat4(m4));
                    err(Rotation::from_basis(Vec3::X, Vec3::Y, Vec3::new(0.0, 0.0, bad)));
                    err(Rotation::from_axes(Vec3::new(bad, 0.0, 0.0), Vec3::Y, Vec3::Z));
                    assert_eq!(Spherical::new(1.0, bad, 0.0), Err(Error::NonFinite));
                    assert_eq!(Spherical::from_cartesian(v), Err(Error::NonFinite));
                    assert_eq!(Rotation2::from_cos_sin(bad, 1.0), Err(Error::NonFinite));
                    let m2 = Mat2::from_cols(Vec2::new(1.0, bad), Vec2::new(0.0, 1.0));
                    assert_eq!(Rotation2::from_matrix(m2), Err(Error::NonFinite));
                    assert_eq!(Rotation2::from_matrix_orthonormalize(m2), Err(Error::NonFinite));
                    let keys = [Rotation::IDENTITY; 2];
                    assert_eq!(Spline::new(&[0.0, bad], &keys), Err(Error::NonFinite));
                    assert_eq!(Rotation::weighted_mean(&keys, &[1.0, bad]), Err(Error::NonFinite));
                }
            }

            #[test]
            fn huge_and_subnormal_directions_give_unit_rotations_about_them() {
                let xs = extremes();
                let (mut worst_unit, mut worst_axis, mut worst_arc) = (0.0f64, 0.0f64, 0.0f64);
                for &x in &xs {
                    for &y in &xs {
                        for &z in &xs {
                            let v = Vec3::new(x, y, z);
                            let zero = x == 0.0 && y == 0.0 && z == 0.0;
                            for angle in [1.0, -2.5, MAX, -MAX, tiny()] {
                                let r = Rotation::from_axis_angle(v, angle);
                                if zero {
                                    assert_eq!(r, Err(Error::ZeroNorm));
                                    continue;
                                }
                                let r = r.unwrap();
                                assert!(finite_q(r));
                                worst_unit = worst_unit.max(unit_err(r));
                                if angle == 1.0 {
                                    // About the direction of v: the vector part is sin(1/2)·v̂.
                                    let q = r.to_xyzw().map(f);
                                    let n = unit64([f(x), f(y), f(z)]);
                                    let s = (0.5f64).sin();
                                    let e = (0..3).map(|i| (q[i] - s * n[i]).abs()).fold(0.0, f64::max);
                                    worst_axis = worst_axis.max(e);
                                }
                            }
                            for r in [
                                Rotation::from_rotvec(v),
                                Rotation::from_rotvec_degrees(v),
                                Rotation::exp(v),
                            ] {
                                let r = r.unwrap();
                                assert!(finite_q(r), "{v:?}");
                                worst_unit = worst_unit.max(unit_err(r));
                            }
                            // The smallest rotation onto extreme directions.
                            for &to in &[Vec3::new(y, z, x), Vec3::new(-x, -y, -z), Vec3::new(MAX, -tiny(), 0.0)] {
                                let to_zero = to.x == 0.0 && to.y == 0.0 && to.z == 0.0;
                                let r = Rotation::from_rotation_arc(v, to);
                                if zero || to_zero {
                                    assert_eq!(r, Err(Error::ZeroNorm));
                                    continue;
                                }
                                let r = r.unwrap();
                                worst_unit = worst_unit.max(unit_err(r));
                                let a = unit64([f(x), f(y), f(z)]);
                                let b = unit64([f(to.x), f(to.y), f(to.z)]);
                                let p = rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(r.to_xyzw().map(f)));
                                let ra = p * rot_core::glam::DVec3::from_array(a);
                                worst_arc = worst_arc.max((ra - rot_core::glam::DVec3::from_array(b)).length());
                            }
                        }
                    }
                }
                measured("axis-angle, rotvec, exp, arc at extreme scales: | |q| - 1 |", worst_unit);
                measured("from_axis_angle at extreme scales: axis error", worst_axis);
                measured("from_rotation_arc at extreme scales: residual |R a - b|", worst_arc);
                // Measured 0.64ε, 0.20ε, 1.6ε (f32); 1.0ε, 0, 2.1ε (f64).
                assert!(worst_unit <= 1.5 * EPS && worst_axis <= 0.5 * EPS && worst_arc <= 3.0 * EPS);
            }

            #[test]
            fn rotating_a_vector_near_max_stays_finite_and_keeps_its_length() {
                let mut rs = vec![Rotation::IDENTITY];
                for axis in [Vec3::X, Vec3::Y, Vec3::Z, Vec3::new(1.0, 1.0, 0.0), Vec3::new(1.0, -1.0, 1.0)] {
                    for angle in [PI, 0.5 * PI, 2.0, 1e-3] {
                        rs.push(Rotation::from_axis_angle(axis, angle).unwrap());
                    }
                }
                // |R v| = |v|: finite up to |v| within rounding of MAX (at |v| = MAX itself the
                // few-ulp norm error of q may round a component past MAX, to inf, never NaN).
                let big = [(1.0 - 8.0 * Real::EPSILON) * MAX, 0.9 * MAX, 0.5 * MAX, 0.3 * MAX];
                for r in &rs {
                    for v in [Vec3::new(MAX, 0.0, 0.0), Vec3::new(0.0, MAX, -MAX)] {
                        assert!(!(*r * v).is_nan(), "{r:?} * {v:?}");
                    }
                }
                let mut vs = Vec::new();
                for &b in &big {
                    vs.extend([Vec3::new(b, 0.0, 0.0), Vec3::new(0.0, -b, 0.0), Vec3::new(0.0, 0.0, b)]);
                }
                let c = 0.57 * MAX; // |(c, c, c)| just under MAX
                vs.extend([Vec3::splat(c), Vec3::new(c, -c, c), Vec3::new(0.7 * MAX, 0.7 * MAX, 0.0)]);
                let t = tiny();
                vs.extend([Vec3::splat(t), Vec3::new(max_subnormal(), -t, 0.0), Vec3::splat(Real::MIN_POSITIVE)]);
                let mut worst = 0.0f64;
                for r in &rs {
                    for v in &vs {
                        let out = *r * *v;
                        assert_eq!(out.to_array().map(Real::to_bits), r.rotate(*v).to_array().map(Real::to_bits));
                        assert!(out.is_finite(), "{r:?} * {v:?} = {out:?}");
                        let (lin, lout) = (v.to_array().map(f), out.to_array().map(f));
                        let m = lin.iter().fold(0.0f64, |a, x| a.max(x.abs()));
                        let norm = |a: [f64; 3]| (a.iter().map(|x| (x / m) * (x / m)).sum::<f64>()).sqrt() * m;
                        let e = (norm(lout) - norm(lin)).abs();
                        if m >= 1.0 {
                            worst = worst.max(e / norm(lin));
                        } else {
                            // Subnormal: a few quanta of absolute rounding.
                            assert!(e <= 4.0 * f(tiny()), "{r:?} * {v:?} = {out:?}");
                        }
                    }
                }
                measured("|R v| - |v| relative, |v| near MAX", worst);
                // Measured 1.7ε (f32), 2.5ε (f64).
                assert!(worst <= 3.0 * EPS);
            }

            #[test]
            fn euler_angles_near_max_give_unit_rotations_and_canonical_angles() {
                let mut worst = 0.0f64;
                for c in Convention::ALL {
                    for a in [[MAX, -MAX, tiny()], [0.5 * MAX, MAX, -MAX], [tiny(), -tiny(), max_subnormal()]] {
                        for r in [Rotation::from_euler(c, a).unwrap(), Rotation::from_euler_degrees(c, a).unwrap()] {
                            assert!(finite_q(r));
                            worst = worst.max(unit_err(r));
                            let e = r.to_euler(c);
                            assert!(e.angles.iter().all(|x| x.is_finite() && x.abs() <= PI));
                            let back = Rotation::from_euler(c, e.angles).unwrap();
                            assert!(back.angle_to(r) as f64 <= ANGLE, "{c} {a:?}");
                        }
                    }
                }
                measured("from_euler with angles near MAX: | |q| - 1 |", worst);
                // Measured 0.57ε (f32), 0.50ε (f64).
                assert!(worst <= EPS);
            }

            #[test]
            fn matrices_with_huge_or_subnormal_entries_are_refused_or_orthonormalised() {
                let r = Rotation::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 2.0).unwrap();
                let m = r.to_matrix();
                // Scaled rotation matrices: refused by from_matrix with a finite deviation (or an
                // infinite one when its square overflows), taken back by orthonormalize.
                let mut worst = 0.0f64;
                for s in [0.5 * MAX, 1e30 as Real, Real::MIN_POSITIVE, 1024.0 * Real::MIN_POSITIVE] {
                    let ms = m * s;
                    assert!(ms.is_finite());
                    match Rotation::from_matrix(ms) {
                        Err(e @ Error::NotOrthonormal { deviation }) => {
                            assert!(!deviation.is_nan() && deviation > 0.5);
                            assert!(e.to_string().starts_with("matrix is not orthonormal (max |M^T M - I| = "));
                        }
                        other => panic!("scale {s}: {other:?}"),
                    }
                    let n = Rotation::from_matrix_orthonormalize(ms).unwrap();
                    worst = worst.max(n.angle_to(r) as f64);
                    let t = Rotation::from_matrix_with_tolerance(ms, MAX);
                    assert!(t.map_or(true, |t| finite_q(t) && unit_err(t) <= UNIT), "{t:?}");
                    let b = Rotation::from_basis(ms.x_axis, ms.y_axis, ms.z_axis);
                    assert!(matches!(b, Err(Error::NotOrthonormal { deviation }) if !deviation.is_nan()), "{b:?}");
                }
                measured("orthonormalize of a rotation scaled to MAX or MIN_POSITIVE: angle", worst);
                // Measured 1.5ε (f32), 1.7ε (f64).
                assert!(worst <= 2.5 * EPS);
                // Subnormal entries: the matrix itself has lost precision, but is still a
                // rotation in direction.
                let ms = m * (64.0 * tiny());
                let n = Rotation::from_matrix_orthonormalize(ms).unwrap();
                assert!(finite_q(n) && unit_err(n) <= UNIT);
                assert!((n.angle_to(r) as f64) < 0.1, "{n:?}");
                // Zero and rank-deficient: singular, with the message.
                for z in [Mat3::ZERO, Mat3::from_diagonal(Vec3::new(MAX, tiny(), 0.0))] {
                    let e = Rotation::from_matrix_orthonormalize(z).unwrap_err();
                    assert_eq!(e, Error::Singular);
                    assert_eq!(e.to_string(), "matrix is singular, it has no nearest rotation");
                }
                // A huge diagonal: the deviation overflows even in f64 only for f64 input; never NaN.
                match Rotation::from_matrix(Mat3::from_diagonal(Vec3::splat(MAX))) {
                    Err(Error::NotOrthonormal { deviation }) => assert!(!deviation.is_nan() && deviation > 1.0),
                    other => panic!("{other:?}"),
                }
                // Translations near MAX: not a rotation.
                let mut m4 = Mat4::IDENTITY;
                m4.w_axis = Vec4::new(MAX, -MAX, tiny(), 1.0);
                let e = Rotation::from_mat4(m4).unwrap_err();
                assert_eq!(e, Error::NotRotationMat4);
                assert!(e.to_string().contains("not a pure rotation"));
                // A subnormal basis has lengths ≈ 0: refused with deviation 1.
                let t = tiny();
                assert_eq!(
                    Rotation::from_basis(Vec3::new(t, 0.0, 0.0), Vec3::new(0.0, t, 0.0), Vec3::new(0.0, 0.0, t)),
                    Err(Error::NotOrthonormal { deviation: 1.0 })
                );
            }

            #[test]
            fn spherical_coordinates_of_extreme_points_are_exact_or_refused() {
                // |v| overflows: refused, with the reason.
                let e = Spherical::from_cartesian(Vec3::new(MAX, MAX, 0.0)).unwrap_err();
                assert_eq!(e, Error::OutOfRange { what: "radius |v| overflows the largest finite number" });
                assert!(e.to_string().contains("overflows"));
                let (s, flag) = Spherical::from_cartesian(Vec3::new(MAX, 0.0, 0.0)).unwrap();
                assert_eq!((s.r, s.theta, s.phi, flag), (MAX, 0.5 * PI, 0.0, SphericalSingularity::None));
                let (s, flag) = Spherical::from_cartesian(Vec3::new(0.0, 0.0, -MAX)).unwrap();
                assert_eq!((s.r, s.theta, s.phi, flag), (MAX, PI, 0.0, SphericalSingularity::Pole));
                // Subnormal points keep their angles to full precision.
                let t = tiny();
                let mut worst = 0.0f64;
                for v in [Vec3::new(t, t, t), Vec3::new(3.0 * t, -t, 2.0 * t), Vec3::new(max_subnormal(), t, -t)] {
                    let (s, flag) = Spherical::from_cartesian(v).unwrap();
                    assert_eq!(flag, SphericalSingularity::None);
                    // The reference in f64 on the point scaled by 2^600 (exact, and normal).
                    let k = 2f64.powi(600);
                    let (x, y, z) = (f(v.x) * k, f(v.y) * k, f(v.z) * k);
                    let theta = x.hypot(y).atan2(z);
                    let phi = y.atan2(x);
                    worst = worst.max((f(s.theta) - theta).abs()).max((f(s.phi) - phi).abs());
                    assert!(s.r > 0.0 && s.r.is_finite());
                }
                measured("spherical angles of subnormal points", worst);
                // Measured 0.63ε (f32), 0 (f64; 1.0ε with libm).
                assert!(worst <= 1.5 * EPS);
                let s = Spherical::new(MAX, 1.0, 2.0).unwrap();
                assert!(s.to_cartesian().is_finite());
                assert_eq!(Spherical::new(-tiny(), 0.0, 0.0), Err(Error::OutOfRange { what: "radius must be >= 0" }));
            }

            #[test]
            fn plane_rotations_of_extreme_numbers_are_unit() {
                let h = core::$m::consts::FRAC_1_SQRT_2;
                for (c, s) in [(MAX, MAX), (tiny(), tiny()), (MAX, tiny()), (-MAX, 0.5 * MAX)] {
                    let r = Rotation2::from_cos_sin(c, s).unwrap();
                    let (rc, rs) = r.cos_sin();
                    assert!(((f(rc).powi(2) + f(rs).powi(2)).sqrt() - 1.0).abs() <= UNIT);
                    if c == s {
                        assert!((rc - h).abs() <= Real::EPSILON && (rs - h).abs() <= Real::EPSILON);
                    }
                }
                assert_eq!(Rotation2::from_cos_sin(0.0, -0.0), Err(Error::ZeroNorm));
                let base = Rotation2::from_angle(0.7).to_matrix();
                for s in [0.5 * MAX, Real::MIN_POSITIVE, 16.0 * tiny()] {
                    let r = Rotation2::from_matrix_orthonormalize(base * s).unwrap();
                    assert!((r.angle() - 0.7).abs() <= 4.0 * Real::EPSILON || s < Real::MIN_POSITIVE);
                    assert!(matches!(Rotation2::from_matrix(base * s), Err(Error::NotOrthonormal { deviation }) if !deviation.is_nan()));
                }
                let r = Rotation2::from_angle(MAX);
                let (c, s) = r.cos_sin();
                assert!(((f(c).powi(2) + f(s).powi(2)).sqrt() - 1.0).abs() <= UNIT);
                let v = Rotation2::from_angle(PI / 4.0) * Vec2::new(0.7 * MAX, 0.7 * MAX);
                assert!(v.is_finite());
            }

            #[test]
            fn interpolation_with_extreme_parameters_stays_unit() {
                let pairs = [
                    (Rotation::from_rotation_z(3.0), Rotation::IDENTITY),
                    (Rotation::from_rotation_x(0.1), Rotation::from_rotation_y(3.1)),
                    (Rotation::IDENTITY, -Rotation::IDENTITY),
                    (Rotation::from_rotation_z(1.0), Rotation::from_rotation_z(1.0)),
                ];
                let ts = [MAX, -MAX, 0.5 * MAX, 1e19 as Real, -1e20 as Real, tiny(), -tiny(), Real::MIN_POSITIVE];
                let mut worst = 0.0f64;
                for (a, b) in pairs {
                    for &t in &ts {
                        for r in [
                            a.slerp(b, t),
                            a.slerp_fast(b, t),
                            a.slerp_long(b, t),
                            a.nlerp(b, t),
                            a.squad(b, a, b, t),
                            a.rotate_towards(b, t),
                        ] {
                            assert!(finite_q(r), "{a:?} {b:?} t = {t}: {r:?}");
                            worst = worst.max(unit_err(r));
                        }
                    }
                }
                measured("slerp, nlerp, squad with t near MAX: | |q| - 1 |", worst);
                // Measured 1.4ε (f32), 0.50ε (f64).
                assert!(worst <= 2.0 * EPS);
            }

            #[test]
            fn powers_with_extreme_exponents_are_unit() {
                let mut worst = 0.0f64;
                for r in [Rotation::from_rotation_z(3.0), Rotation::from_rotation_x(1e-3), -Rotation::from_rotation_y(PI)] {
                    for t in [MAX, -MAX, tiny(), -tiny(), 1e30 as Real] {
                        let p = r.powf(t).unwrap();
                        assert!(finite_q(p), "{r:?}^{t}");
                        worst = worst.max(unit_err(p));
                    }
                }
                measured("powf with |t| up to MAX: | |q| - 1 |", worst);
                // Measured 0.24ε (f32), 0 (f64).
                assert!(worst <= 0.5 * EPS);
            }

            #[test]
            fn exp_and_ln_of_extreme_quaternions_have_no_nan() {
                let xs = extremes();
                let mut worst = 0.0f64;
                for &x in &xs {
                    for &w in &xs {
                        for q in [Quat::from_xyzw(x, -x, 0.0, w), Quat::from_xyzw(w, x, x, x)] {
                            let l = quat_ln(q);
                            assert!(!l.is_nan(), "ln {q:?} = {l:?}");
                            let e = quat_exp(q);
                            assert!(!e.is_nan(), "exp {q:?} = {e:?}");
                            if q.length_squared() == 0.0 && q.to_array().iter().all(|&c| c == 0.0) {
                                assert_eq!(l.w, Real::NEG_INFINITY);
                                continue;
                            }
                            assert!(l.is_finite());
                            // exp(ln q) = q, relative to |q| (a component within rounding of MAX
                            // may round past it: read inf as MAX).
                            let back = quat_exp(l).to_array().map(|c| f(c).clamp(-f(MAX), f(MAX)));
                            let qa = q.to_array().map(f);
                            let m = qa.iter().fold(0.0f64, |a, c| a.max(c.abs()));
                            let err = back.iter().zip(&qa).map(|(a, b)| ((a - b) / m).abs()).fold(0.0, f64::max);
                            if m >= f(Real::MIN_POSITIVE) {
                                worst = worst.max(err / (1.0 + f(l.w).abs()));
                            }
                        }
                    }
                }
                measured("exp(ln q) = q for extreme q, relative, /(1 + |ln|q||)", worst);
                // Measured 1.7ε (f32), 0.65ε (f64); the documented bound is 3.7ε.
                assert!(worst <= 2.5 * EPS);
            }

            #[test]
            fn means_and_splines_with_extreme_weights_and_times() {
                let keys = [Rotation::from_rotation_x(0.2), Rotation::from_rotation_y(0.4), Rotation::from_rotation_z(0.6)];
                for w in [[MAX, MAX, MAX], [tiny(), tiny(), 0.0], [MAX, tiny(), 0.0]] {
                    let m = Rotation::weighted_mean(&keys, &w).unwrap();
                    assert!(finite_q(m) && unit_err(m) <= UNIT, "{w:?}");
                }
                let e = Rotation::weighted_mean(&keys, &[0.0, -0.0, 0.0]).unwrap_err();
                assert_eq!(e, Error::OutOfRange { what: "total weight must be > 0" });
                let e = Rotation::weighted_mean(&keys, &[1.0, -tiny(), 0.0]).unwrap_err();
                assert_eq!(e, Error::OutOfRange { what: "weights must be >= 0" });
                // Key times whose differences overflow are refused; subnormal spacings work.
                let e = Spline::new(&[-MAX, MAX], &keys[..2]).unwrap_err();
                assert!(e.to_string().contains("strictly increasing"), "{e}");
                let t = tiny();
                for times in [[0.0, t, 2.0 * t], [0.0, 0.5 * MAX, MAX], [-MAX, -0.5 * MAX, 0.0]] {
                    let s = Spline::new(&times, &keys).unwrap();
                    for q in [0.5 * (times[0] + times[1]), times[1] + 0.5 * (times[2] - times[1]), times[2]] {
                        for r in [s.squad(q), s.slerp(q)] {
                            assert!(finite_q(r) && unit_err(r) <= UNIT, "{times:?} at {q}");
                        }
                    }
                }
            }

            #[test]
            fn lerp_of_extreme_vectors_has_no_nan() {
                let pairs = [
                    (Vec3::splat(MAX), Vec3::splat(-MAX)),
                    (Vec3::new(MAX, -MAX, tiny()), Vec3::new(-MAX, MAX, -tiny())),
                    (Vec3::splat(tiny()), Vec3::splat(-tiny())),
                ];
                for (a, b) in pairs {
                    assert_eq!(lerp(a, b, 0.0), a);
                    assert_eq!(lerp(a, b, 1.0), b);
                    assert_eq!(lerp_monotone(a, b, 0.0), a);
                    for t in [0.0, 0.25, 0.5, 1.0, tiny()] {
                        let (l, m) = (lerp(a, b, t), lerp_monotone(a, b, t));
                        assert!(l.is_finite() && m.is_finite(), "{a:?} {b:?} {t}: {l:?} {m:?}");
                    }
                }
            }
        }
    };
}

extreme_suite!(single, f32, f32, unit: 3e-7, angle: 1e-6);
extreme_suite!(double, f64, f64, unit: 1e-15, angle: 1e-13);
