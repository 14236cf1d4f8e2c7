//! Conversions with other glam versions (features `glam-0_29` .. `glam-0_33`) and nalgebra
//! (`nalgebra-0_35`), both precisions from one source: views are rot's own views bit for bit,
//! checked conversions validate exactly as rot's own constructors (same value or same error, bit
//! for bit, on adversarial input), round trips through a foreign quaternion are the identity,
//! and the foreign crate reads the numbers as the same rotation (its own rotation of a vector
//! agrees with rot's).
//!
//! Run with the features, e.g.
//! `cargo test -p rot-core --features glam-0_33,nalgebra-0_35 --test interop`.
#![allow(dead_code, unused_imports, unused_macros)]

mod common;

/// The bits of a float, widened, so that one comparison serves both precisions.
trait Bits: Copy {
    fn bits(self) -> u64;
}
impl Bits for f32 {
    fn bits(self) -> u64 {
        u64::from(self.to_bits())
    }
}
impl Bits for f64 {
    fn bits(self) -> u64 {
        self.to_bits()
    }
}

fn bits<T: Bits, const N: usize>(a: [T; N]) -> [u64; N] {
    a.map(Bits::bits)
}

/// Deterministic uniform rotations (f64 components; cast, they are unit to rounding).
fn random_quats(n: usize, seed: u64) -> Vec<[f64; 4]> {
    let mut rng = common::Rng::new(seed);
    (0..n).map(|_| rng.quat()).collect()
}

/// Deterministic values in `[-1, 1)` for perturbing matrices and making vectors.
fn random_values(n: usize, seed: u64) -> Vec<f64> {
    let mut rng = common::Rng::new(seed);
    (0..n).map(|_| rng.sym()).collect()
}

/// What every suite shares, for one precision `$p` of rot: adversarial inputs, written once.
macro_rules! inputs {
    ($p:ident) => {
        use rot_core::$p::{Mat2, Mat3, Quat, Real, Rotation, Rotation2, Vec2, Vec3};
        use rot_core::Error;

        const EPS: Real = Real::EPSILON;

        /// `Ok(bits of the quaternion)` or the error: equality is bit-for-bit equality.
        fn rot_bits(r: Result<Rotation, Error>) -> Result<[u64; 4], Error> {
            r.map(|r| crate::bits(r.to_xyzw()))
        }

        fn rot2_bits(r: Result<Rotation2, Error>) -> Result<[u64; 2], Error> {
            r.map(|r| {
                let (c, s) = r.cos_sin();
                crate::bits([c, s])
            })
        }

        /// Rotations: uniform ones, and the identity, half turns (`w = 0`), tiny angles,
        /// negative `w`, near-antipodal pairs.
        fn rotations() -> Vec<Rotation> {
            let mut out: Vec<Rotation> = crate::random_quats(500, 0x1_7e09)
                .into_iter()
                .map(|q| Rotation::from_quat(Quat::from_array(q.map(|c| c as Real))).unwrap())
                .collect();
            for q in [
                [0.0, 0.0, 0.0, 1.0],
                [0.0, 0.0, 0.0, -1.0],
                [1.0, 0.0, 0.0, 0.0],
                [0.0, -1.0, 0.0, 0.0],
                [0.6, 0.0, -0.8, 0.0],
                [1e-20, -3e-21, 2e-20, 1.0],
                [0.5, -0.5, 0.5, -0.5],
            ] {
                out.push(Rotation::from_quat(Quat::from_array(q)).unwrap());
            }
            out.push(Rotation::from_rotation_x(1e-30));
            out.push(Rotation::from_rotation_y(core::$p::consts::PI));
            out.push(-Rotation::from_rotation_z(2.0));
            out
        }

        /// Quaternions as anybody might hand them over: non-unit, huge, subnormal, zero,
        /// NaN and infinite components, next to unit ones.
        fn raw_quats() -> Vec<[Real; 4]> {
            let mut out: Vec<[Real; 4]> = rotations().into_iter().map(|r| r.to_xyzw()).collect();
            for q in crate::random_quats(100, 0xbad_9) {
                let q = q.map(|c| c as Real);
                out.extend([
                    q.map(|c| 2.0 * c),
                    q.map(|c| c * 1e-30),
                    q.map(|c| c * 1e30),
                ]);
                out.push([q[0], q[1] * (1.0 + 8.0 * EPS), q[2], q[3]]);
            }
            let (max, tiny) = (Real::MAX, Real::from_bits(1));
            out.extend([
                [max, max, max, max],
                [max, 0.0, 0.0, -max],
                [tiny, 0.0, 0.0, 0.0],
                [tiny, -tiny, tiny, tiny],
                [0.0, 0.0, 0.0, 0.0],
                [-0.0, 0.0, -0.0, 0.0],
            ]);
            for i in 0..4 {
                for bad in [Real::NAN, Real::INFINITY, Real::NEG_INFINITY] {
                    let mut q = [0.0, 0.0, 0.0, 1.0];
                    q[i] = bad;
                    out.push(q);
                }
            }
            out
        }

        /// 3x3 matrices: rotations, rotations perturbed within and beyond the tolerance,
        /// reflections, singular, NaN and infinite ones (glam's column order).
        fn raw_mat3s() -> Vec<[Real; 9]> {
            let noise = crate::random_values(9 * 600, 0x3a7);
            let mut out = Vec::new();
            for (k, r) in rotations().into_iter().enumerate() {
                let m = r.to_matrix().to_cols_array();
                out.push(m);
                let scale = [0.1, 1.0, 3.0, 100.0][k % 4] * Rotation::ORTHONORMAL_TOLERANCE;
                let n = &noise[9 * (k % 600)..9 * (k % 600) + 9];
                out.push(core::array::from_fn(|i| m[i] + scale * n[i] as Real));
                out.push(m.map(|c| -c));
            }
            out.push([0.0; 9]);
            out.push([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
            for bad in [Real::NAN, Real::INFINITY] {
                let mut m = Mat3::IDENTITY.to_cols_array();
                m[4] = bad;
                out.push(m);
            }
            out
        }

        /// 2x2 matrices, in the same spirit as [`raw_mat3s`].
        fn raw_mat2s() -> Vec<[Real; 4]> {
            let noise = crate::random_values(4 * 300, 0x2a2);
            let mut out = Vec::new();
            for k in 0..300 {
                let m = Rotation2::from_angle(noise[4 * k] as Real * 4.0)
                    .to_matrix()
                    .to_cols_array();
                out.push(m);
                let scale = [0.1, 3.0][k % 2] * Rotation::ORTHONORMAL_TOLERANCE;
                out.push(core::array::from_fn(|i| {
                    m[i] + scale * noise[4 * k + i] as Real
                }));
                out.push([m[0], m[1], -m[2], -m[3]]);
            }
            out.extend([
                [0.0; 4],
                [Real::NAN, 0.0, 0.0, 1.0],
                [1.0, 0.0, 0.0, Real::INFINITY],
            ]);
            out
        }

        /// Vectors of every scale, finite ones (rot's `rotate` is finite on them).
        fn vectors() -> Vec<[Real; 3]> {
            let v = crate::random_values(3 * 200, 0x7ec);
            let mut out: Vec<[Real; 3]> = (0..200)
                .map(|k| {
                    let s = [1.0, 1e-30, 1e30, 1e3][k % 4];
                    [v[3 * k], v[3 * k + 1], v[3 * k + 2]].map(|c| c as Real * s)
                })
                .collect();
            out.extend([
                [0.0; 3],
                [Real::MAX, -Real::MAX, Real::MAX],
                [Real::from_bits(1), 0.0, 0.0],
            ]);
            out
        }

        /// The worst `|a − b| / max(|b|, 1)`, for comparing a foreign rotation of a vector with
        /// rot's.
        fn rel_err(a: [Real; 3], b: [Real; 3]) -> Real {
            let d = Vec3::from_array(a) - Vec3::from_array(b);
            d.length() / Vec3::from_array(b).length().max(1.0)
        }
    };
}

/// The tests for one glam version (`$glam`) and precision (`$p` of rot, and that glam's type
/// names).
macro_rules! glam_suite {
    ($name:ident, $glam:ident, $p:ident: $Quat:ident, $Mat2:ident, $Mat3:ident, $Mat4:ident,
     $Vec2:ident, $Vec3:ident, agrees: $agrees:expr) => {
        mod $name {
            inputs!($p);
            use ::$glam::{$Mat2 as GMat2, $Mat3 as GMat3, $Mat4 as GMat4, $Quat as GQuat};
            use ::$glam::{$Vec2 as GVec2, $Vec3 as GVec3};

            #[test]
            fn quaternion_round_trip_is_bit_exact() {
                for r in rotations() {
                    let g = GQuat::from(r);
                    assert_eq!(crate::bits(g.to_array()), crate::bits(r.to_xyzw()), "{r:?}");
                    assert_eq!(rot_bits(Rotation::try_from(g)), rot_bits(Ok(r)), "{r:?}");
                }
            }

            #[test]
            fn quaternion_is_checked_exactly_as_from_quat() {
                for q in raw_quats() {
                    let theirs = Rotation::try_from(GQuat::from_array(q));
                    let ours = Rotation::from_quat(Quat::from_array(q));
                    assert_eq!(rot_bits(theirs), rot_bits(ours), "{q:?}");
                }
                let zero = GQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
                assert_eq!(Rotation::try_from(zero), Err(Error::ZeroNorm));
                let nan = GQuat::from_xyzw(0.0, Real::NAN, 0.0, 1.0);
                assert_eq!(Rotation::try_from(nan), Err(Error::NonFinite));
                let inf = GQuat::from_xyzw(0.0, 0.0, 0.0, Real::INFINITY);
                assert_eq!(Rotation::try_from(inf), Err(Error::NonFinite));
            }

            #[test]
            fn matrix_views_are_to_matrix_and_to_mat4_bit_for_bit() {
                for r in rotations() {
                    let m3 = GMat3::from(r).to_cols_array();
                    assert_eq!(crate::bits(m3), crate::bits(r.to_matrix().to_cols_array()));
                    let m4 = GMat4::from(r).to_cols_array();
                    assert_eq!(crate::bits(m4), crate::bits(r.to_mat4().to_cols_array()));
                }
            }

            #[test]
            fn matrix_is_checked_exactly_as_from_matrix() {
                let mut refused = [0usize; 3];
                for m in raw_mat3s() {
                    let theirs = Rotation::try_from(GMat3::from_cols_array(&m));
                    let ours = Rotation::from_matrix(Mat3::from_cols_array(&m));
                    match ours {
                        Err(Error::NotOrthonormal { .. }) => refused[0] += 1,
                        Err(Error::Reflection) => refused[1] += 1,
                        Err(Error::NonFinite) => refused[2] += 1,
                        _ => {}
                    }
                    assert_eq!(rot_bits(theirs), rot_bits(ours), "{m:?}");
                }
                // The inputs exercise every refusal.
                assert!(refused.iter().all(|&n| n > 0), "{refused:?}");
                let flip = GMat3::from_diagonal(GVec3::new(1.0, 1.0, -1.0));
                assert_eq!(Rotation::try_from(flip), Err(Error::Reflection));
                let shear = [1.0, 0.0, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0, 1.0];
                let sheared = GMat3::from_cols_array(&shear);
                assert!(matches!(
                    Rotation::try_from(sheared),
                    Err(Error::NotOrthonormal { .. })
                ));
            }

            #[test]
            fn rotating_a_glam_vector_is_rotate_bit_for_bit() {
                for (r, v) in rotations().into_iter().zip(vectors().into_iter().cycle()) {
                    let theirs = r * GVec3::from_array(v);
                    let ours = r * Vec3::from_array(v);
                    assert_eq!(crate::bits(theirs.to_array()), crate::bits(ours.to_array()));
                }
            }

            #[test]
            fn glam_reads_the_same_rotation() {
                // Its own quaternion and matrix products with a vector agree with rot's, and
                // its own constructor gives rot's rotation: the order of the numbers is right.
                let mut worst: Real = 0.0;
                for (r, v) in rotations().into_iter().zip(vectors().into_iter().cycle()) {
                    let ours = (r * Vec3::from_array(v)).to_array();
                    if !Vec3::from_array(ours).is_finite() || Vec3::from_array(v).length() > 1e30 {
                        continue; // glam's products overflow where rot's do not
                    }
                    let by_quat = (GQuat::from(r) * GVec3::from_array(v)).to_array();
                    let by_matrix = (GMat3::from(r) * GVec3::from_array(v)).to_array();
                    worst = worst.max(rel_err(by_quat, ours)).max(rel_err(by_matrix, ours));
                }
                let here = module_path!();
                println!("measured {here}: glam's rotation of a vector vs rot's, {worst:.2e}");
                assert!(worst <= $agrees, "{worst:e}");
                let g = GQuat::from_rotation_y(0.75);
                let r = Rotation::try_from(g).unwrap();
                assert!(r.approx_eq(Rotation::from_rotation_y(0.75), 4.0 * EPS));
            }

            #[test]
            fn rotation2_views_checks_and_vectors() {
                for m in raw_mat2s() {
                    let theirs = Rotation2::try_from(GMat2::from_cols_array(&m));
                    let ours = Rotation2::from_matrix(Mat2::from_cols_array(&m));
                    assert_eq!(rot2_bits(theirs), rot2_bits(ours), "{m:?}");
                    if let Ok(r) = ours {
                        let view = GMat2::from(r).to_cols_array();
                        assert_eq!(crate::bits(view), crate::bits(r.to_matrix().to_cols_array()));
                        let v = [m[0] * 3.0, -m[1]];
                        let theirs = (r * GVec2::from_array(v)).to_array();
                        let ours = (r * Vec2::from_array(v)).to_array();
                        assert_eq!(crate::bits(theirs), crate::bits(ours));
                    }
                }
                let flip = GMat2::from_cols_array(&[1.0, 0.0, 0.0, -1.0]);
                assert_eq!(Rotation2::try_from(flip), Err(Error::Reflection));
                let nan = GMat2::from_cols_array(&[Real::NAN, 0.0, 0.0, 1.0]);
                assert_eq!(Rotation2::try_from(nan), Err(Error::NonFinite));
            }
        }
    };
    ($glam:ident) => {
        mod $glam {
            glam_suite!(single, $glam, f32: Quat, Mat2, Mat3, Mat4, Vec2, Vec3,
                        agrees: 3.0e-7);
            glam_suite!(double, $glam, f64: DQuat, DMat2, DMat3, DMat4, DVec2, DVec3,
                        agrees: 7.5e-16);
        }
    };
}

#[cfg(feature = "glam-0_29")]
glam_suite!(glam_0_29);
#[cfg(feature = "glam-0_30")]
glam_suite!(glam_0_30);
#[cfg(feature = "glam-0_31")]
glam_suite!(glam_0_31);
#[cfg(feature = "glam-0_32")]
glam_suite!(glam_0_32);
#[cfg(feature = "glam-0_33")]
glam_suite!(glam_0_33);

/// The tests for nalgebra in one precision.
macro_rules! nalgebra_suite {
    ($name:ident, $p:ident, agrees: $agrees:expr, complex_ulps: $complex:expr) => {
        mod $name {
            inputs!($p);
            use ::nalgebra_0_35 as na;

            fn na_quat(q: [Real; 4]) -> na::Quaternion<Real> {
                na::Quaternion::new(q[3], q[0], q[1], q[2])
            }

            fn xyzw(q: &na::Quaternion<Real>) -> [Real; 4] {
                [q.i, q.j, q.k, q.w]
            }

            fn cols3(m: &na::Matrix3<Real>) -> [Real; 9] {
                core::array::from_fn(|i| m[(i % 3, i / 3)])
            }

            fn cols2(m: &na::Matrix2<Real>) -> [Real; 4] {
                core::array::from_fn(|i| m[(i % 2, i / 2)])
            }

            #[test]
            fn quaternion_round_trips_are_bit_exact() {
                for r in rotations() {
                    let unit = na::UnitQuaternion::from(r);
                    assert_eq!(
                        crate::bits(xyzw(unit.quaternion())),
                        crate::bits(r.to_xyzw())
                    );
                    assert_eq!(rot_bits(Rotation::try_from(unit)), rot_bits(Ok(r)), "{r:?}");
                    let plain = na::Quaternion::from(r);
                    assert_eq!(crate::bits(xyzw(&plain)), crate::bits(r.to_xyzw()));
                    assert_eq!(
                        rot_bits(Rotation::try_from(plain)),
                        rot_bits(Ok(r)),
                        "{r:?}"
                    );
                }
            }

            #[test]
            fn quaternions_are_checked_exactly_as_from_quat() {
                for q in raw_quats() {
                    let ours = rot_bits(Rotation::from_quat(Quat::from_array(q)));
                    assert_eq!(rot_bits(Rotation::try_from(na_quat(q))), ours, "{q:?}");
                    let unit = na::UnitQuaternion::new_unchecked(na_quat(q));
                    assert_eq!(rot_bits(Rotation::try_from(unit)), ours, "{q:?}");
                }
                let zero = na::UnitQuaternion::new_unchecked(na_quat([0.0; 4]));
                assert_eq!(Rotation::try_from(zero), Err(Error::ZeroNorm));
                let nan = na_quat([0.0, 0.0, Real::NAN, 1.0]);
                assert_eq!(Rotation::try_from(nan), Err(Error::NonFinite));
            }

            #[test]
            fn matrix_views_are_to_matrix_bit_for_bit() {
                for r in rotations() {
                    let ours = crate::bits(r.to_matrix().to_cols_array());
                    assert_eq!(crate::bits(cols3(&na::Matrix3::from(r))), ours);
                    assert_eq!(crate::bits(cols3(na::Rotation3::from(r).matrix())), ours);
                }
            }

            #[test]
            fn matrices_are_checked_exactly_as_from_matrix() {
                for m in raw_mat3s() {
                    let ours = rot_bits(Rotation::from_matrix(Mat3::from_cols_array(&m)));
                    let matrix = na::Matrix3::from_column_slice(&m);
                    assert_eq!(rot_bits(Rotation::try_from(matrix)), ours, "{m:?}");
                    let rotation = na::Rotation3::from_matrix_unchecked(matrix);
                    assert_eq!(rot_bits(Rotation::try_from(rotation)), ours, "{m:?}");
                }
                let flip = na::Rotation3::from_matrix_unchecked(na::Matrix3::from_diagonal(
                    &na::Vector3::new(-1.0, 1.0, 1.0),
                ));
                assert_eq!(Rotation::try_from(flip), Err(Error::Reflection));
            }

            #[test]
            fn rotating_a_nalgebra_vector_is_rotate_bit_for_bit() {
                for (r, v) in rotations().into_iter().zip(vectors().into_iter().cycle()) {
                    let theirs = r * na::Vector3::new(v[0], v[1], v[2]);
                    let ours = (r * Vec3::from_array(v)).to_array();
                    assert_eq!(
                        crate::bits([theirs.x, theirs.y, theirs.z]),
                        crate::bits(ours)
                    );
                }
            }

            #[test]
            fn nalgebra_reads_the_same_rotation() {
                let mut worst: Real = 0.0;
                for (r, v) in rotations().into_iter().zip(vectors().into_iter().cycle()) {
                    let ours = (r * Vec3::from_array(v)).to_array();
                    if Vec3::from_array(v).length() > 1e30 || !Vec3::from_array(ours).is_finite() {
                        continue; // nalgebra's products overflow where rot's do not
                    }
                    let nv = na::Vector3::new(v[0], v[1], v[2]);
                    let q = na::UnitQuaternion::from(r) * nv;
                    let m = na::Rotation3::from(r) * nv;
                    worst = worst
                        .max(rel_err([q.x, q.y, q.z], ours))
                        .max(rel_err([m.x, m.y, m.z], ours));
                }
                println!(
                    "measured {}: nalgebra's rotation of a vector vs rot's, {worst:.2e}",
                    module_path!()
                );
                assert!(worst <= $agrees, "{worst:e}");
                let q = na::UnitQuaternion::from_axis_angle(&na::Vector3::z_axis(), 0.75);
                let r = Rotation::try_from(q).unwrap();
                assert!(r.approx_eq(Rotation::from_rotation_z(0.75), 4.0 * EPS));
                let c = Rotation2::try_from(na::UnitComplex::new(0.75)).unwrap();
                assert!((c.angle() - 0.75).abs() <= 2.0 * EPS);
            }

            #[test]
            fn rotation2_views_checks_and_vectors() {
                let mut worst_ulps: Real = 0.0;
                for m in raw_mat2s() {
                    let ours = Rotation2::from_matrix(Mat2::from_cols_array(&m));
                    let matrix = na::Matrix2::from_column_slice(&m);
                    assert_eq!(
                        rot2_bits(Rotation2::try_from(matrix)),
                        rot2_bits(ours),
                        "{m:?}"
                    );
                    let rotation = na::Rotation2::from_matrix_unchecked(matrix);
                    assert_eq!(rot2_bits(Rotation2::try_from(rotation)), rot2_bits(ours));
                    let Ok(r) = ours else { continue };
                    let view = crate::bits(r.to_matrix().to_cols_array());
                    assert_eq!(crate::bits(cols2(&na::Matrix2::from(r))), view);
                    assert_eq!(crate::bits(cols2(na::Rotation2::from(r).matrix())), view);
                    // UnitComplex: the view is (cos, sin) bit for bit; back, it is checked as
                    // `from_cos_sin`, which normalises, so the round trip moves by rounding only.
                    let (cos, sin) = r.cos_sin();
                    let c = na::UnitComplex::from(r);
                    assert_eq!(crate::bits([c.re, c.im]), crate::bits([cos, sin]));
                    let back = Rotation2::try_from(c);
                    assert_eq!(
                        rot2_bits(back),
                        rot2_bits(Rotation2::from_cos_sin(cos, sin))
                    );
                    let (c2, s2) = back.unwrap().cos_sin();
                    worst_ulps = worst_ulps.max((c2 - cos).abs().max((s2 - sin).abs()) / EPS);
                    let v = [m[0] * 3.0, -m[1]];
                    let theirs = r * na::Vector2::new(v[0], v[1]);
                    let ours = (r * Vec2::from_array(v)).to_array();
                    assert_eq!(crate::bits([theirs.x, theirs.y]), crate::bits(ours));
                }
                println!(
                    "measured {}: UnitComplex round trip moves (cos, sin) by {worst_ulps} ε",
                    module_path!()
                );
                assert!(worst_ulps <= $complex, "{worst_ulps}");
                let zero = na::UnitComplex::from_cos_sin_unchecked(0.0, 0.0);
                assert_eq!(Rotation2::try_from(zero), Err(Error::ZeroNorm));
                let inf = na::UnitComplex::from_cos_sin_unchecked(Real::INFINITY, 0.0);
                assert_eq!(Rotation2::try_from(inf), Err(Error::NonFinite));
                let flip = na::Matrix2::new(1.0, 0.0, 0.0, -1.0);
                assert_eq!(Rotation2::try_from(flip), Err(Error::Reflection));
            }
        }
    };
}

#[cfg(feature = "nalgebra-0_35")]
mod nalgebra_0_35 {
    nalgebra_suite!(single, f32, agrees: 3.0e-7, complex_ulps: 0.5);
    nalgebra_suite!(double, f64, agrees: 7.5e-16, complex_ulps: 1.0);
}
