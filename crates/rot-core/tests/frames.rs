//! Named frames: the table of axes, text names, the exact change of basis, and the two
//! re-expressions (operator `C R Cᵀ`, attitude `C_w R C_bᵀ`) against the matrix form for every
//! pair of named frames and every representation — both precisions from one macro.
//!
//! Measured worst cases print with
//! `cargo test -p rot-core --test frames -- --nocapture 2>&1 | grep measured`.

use rot_core::{Attitude, Axes, BasisChange, Direction, Error, SignedAxis};

mod common;

/// Every named frame and a few user-defined ones (a turned Unity, an odd left-handed one).
fn frames() -> Vec<Axes> {
    let mut v = Axes::ALL_NAMED.to_vec();
    v.push(Axes::UNITY.with_north(SignedAxis::PosX).unwrap());
    v.push(Axes::new(Direction::Down, Direction::Back, Direction::Right).unwrap());
    v.push("ESD".parse().unwrap());
    v
}

/// The reference vector of a direction.
fn dir_vec(d: Direction) -> [i8; 3] {
    let mut v = [0; 3];
    v[d.axis_index()] = if d.is_negative() { -1 } else { 1 };
    v
}

/// `M_F`: columns are where the frame's axes point in the reference.
fn to_ref(a: Axes) -> [[i8; 3]; 3] {
    let c = a.directions().map(dir_vec);
    [0, 1, 2].map(|i| [c[0][i], c[1][i], c[2][i]])
}

fn mul(a: [[i8; 3]; 3], b: [[i8; 3]; 3]) -> [[i8; 3]; 3] {
    let mut m = [[0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

fn transpose(a: [[i8; 3]; 3]) -> [[i8; 3]; 3] {
    [0, 1, 2].map(|i| [a[0][i], a[1][i], a[2][i]])
}

fn det(m: [[i8; 3]; 3]) -> i8 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

#[test]
fn table_of_named_frames() {
    use Direction::*;
    let table: [(&str, [Direction; 3], bool); 11] = [
        ("ENU", [Right, Forward, Up], false),
        ("NED", [Forward, Right, Down], false),
        ("NWU", [Forward, Left, Up], false),
        ("FLU", [Forward, Left, Up], false),
        ("FRD", [Forward, Right, Down], false),
        ("RDF", [Right, Down, Forward], false),
        ("RUB", [Right, Up, Back], false),
        ("Unity", [Right, Up, Forward], true),
        ("Unreal", [Forward, Right, Up], true),
        ("glTF", [Left, Up, Forward], false),
        ("Blender", [Left, Back, Up], false),
    ];
    for (a, (name, dirs, left)) in Axes::ALL_NAMED.iter().zip(table) {
        assert_eq!(a.to_string(), name);
        assert_eq!(a.directions(), dirs, "{name}");
        assert_eq!(a.is_left_handed(), left, "{name}");
        assert_eq!(det(to_ref(*a)) < 0, left, "{name}");
        let parsed: Axes = name.parse().unwrap();
        assert_eq!(parsed, *a);
        assert_eq!(parsed.name(), Some(name));
        assert_eq!(name.to_lowercase().parse::<Axes>().unwrap(), *a);
    }
    assert_eq!(Direction::NORTH, Forward);
    assert_eq!(Direction::EAST, Right);
    assert_eq!("three.js".parse::<Axes>().unwrap(), Axes::GLTF);
    // NWU and FLU have the same axes: equal, with their own names.
    assert_eq!(Axes::NWU, Axes::FLU);
    assert_eq!(Axes::NWU.to_string(), "NWU");
}

#[test]
fn every_signed_permutation_is_a_frame_and_round_trips_as_text() {
    use Direction::*;
    let all = [Forward, Back, Left, Right, Up, Down];
    let mut frames = 0;
    for x in all {
        for y in all {
            for z in all {
                match Axes::new(x, y, z) {
                    Ok(a) => {
                        frames += 1;
                        assert_eq!(a.to_string().parse::<Axes>().unwrap(), a);
                        assert_eq!(a.directions(), [x, y, z]);
                    }
                    Err(e) => {
                        assert!(matches!(e, Error::InvalidAxes { .. }));
                        assert!(
                            x.axis_index() == y.axis_index()
                                || y.axis_index() == z.axis_index()
                                || x.axis_index() == z.axis_index()
                        );
                    }
                }
            }
        }
    }
    assert_eq!(frames, 48);
}

#[test]
fn frames_from_directions_and_serde() {
    use Direction::*;
    assert_eq!(
        Axes::try_from([Right, Forward, Up]).unwrap().name(),
        Some("ENU")
    );
    let flu = Axes::try_from([Forward, Left, Up]).unwrap();
    assert_eq!((flu.name(), flu.to_string().as_str()), (None, "FLU")); // NWU has these axes too
    assert_eq!(
        Axes::try_from([Forward, Right, Down]).unwrap().to_string(),
        "FRD"
    );
    assert!(matches!(
        Axes::try_from([Up, Up, Left]),
        Err(Error::InvalidAxes { .. })
    ));
    assert_eq!(<[Direction; 3]>::from(Axes::NED), [Forward, Right, Down]);
    #[cfg(feature = "serde")]
    {
        let json = serde_json::to_string(&Axes::UNITY).unwrap();
        assert_eq!(json, r#"["Right","Up","Forward"]"#);
        assert_eq!(
            serde_json::from_str::<Axes>(&json).unwrap().name(),
            Some("Unity")
        );
        assert!(serde_json::from_str::<Axes>(r#"["Up","Up","Left"]"#).is_err());
    }
}

#[test]
fn bad_frame_text_is_a_typed_error() {
    for s in ["", "EN", "ENUU", "ENX", "NSU", "FNU", "UUU", "unity!", "Ｅ"] {
        let e = s.parse::<Axes>().unwrap_err();
        assert!(matches!(e, Error::InvalidAxes { .. }), "{s:?}: {e:?}");
        assert!(e.to_string().starts_with("invalid axes"));
    }
    assert_eq!("enu".parse::<Axes>().unwrap(), Axes::ENU);
}

#[test]
fn change_of_basis_is_the_product_of_the_reference_matrices() {
    for a in frames() {
        for b in frames() {
            let c = a.to(b);
            let expect = mul(transpose(to_ref(b)), to_ref(a));
            assert_eq!(c.rows(), expect, "{a} -> {b}");
            assert_eq!(c.determinant(), det(expect));
            assert_eq!(c.transpose().rows(), transpose(expect));
            assert_eq!(b.to(a), c.transpose());
            // Each axis of `a`, re-expressed, is the `b` vector pointing the same way.
            for j in 0..3 {
                let mut e = [0.0f64; 3];
                e[j] = 1.0;
                let v = c.vector(e);
                let d = a.directions()[j];
                let mut in_ref = [0i8; 3];
                for (vi, bd) in v.iter().zip(b.directions()) {
                    let r = dir_vec(bd);
                    for k in 0..3 {
                        in_ref[k] += (*vi as i8) * r[k];
                    }
                }
                assert_eq!(in_ref, dir_vec(d), "{a} -> {b}, axis {j}");
            }
            for c2 in frames() {
                assert_eq!(b.to(c2).then_after(a.to(b)), a.to(c2));
            }
        }
    }
    assert_eq!(Axes::ENU.to(Axes::ENU), BasisChange::IDENTITY);
}

#[test]
fn change_of_basis_is_const() {
    const C: BasisChange = Axes::NED.to(Axes::ENU);
    const ROWS: [[i8; 3]; 3] = C.rows();
    const PX4: Result<Attitude, Error> = Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU);
    assert_eq!(ROWS, [[0, 1, 0], [1, 0, 0], [0, 0, -1]]);
    assert!(PX4.is_ok());
}

#[test]
fn ros_unity_connector_conventions() {
    // Unity's ROS connector: FLU (x, y, z) → Unity (−y, z, x); ENU (x, y, z) → Unity (x, z, y);
    // quaternions FLU → Unity (−y, z, x, −w).
    let flu = Axes::FLU.to(Axes::UNITY);
    assert_eq!(flu.vector([1.0, 2.0, 3.0]), [-2.0, 3.0, 1.0]);
    let enu = Axes::ENU.to(Axes::UNITY);
    assert_eq!(enu.vector([1.0, 2.0, 3.0]), [1.0, 3.0, 2.0]);
    let q = rot_core::f64::Rotation::from_xyzw(0.1, 0.2, 0.3, 0.9).unwrap();
    let u = q.reexpress_operator(flu).to_xyzw();
    let [x, y, z, w] = q.to_xyzw();
    assert_eq!(u.map(|c| -c), [-y, z, x, -w]);
    // "Unity x is north" turns the ENU mapping a quarter turn.
    let north_x = Axes::UNITY.with_north(SignedAxis::PosX).unwrap();
    assert_eq!(
        Axes::ENU.to(north_x).vector([0.0, 1.0, 0.0]),
        [1.0, 0.0, 0.0]
    );
    assert_eq!(
        Axes::ENU.to(north_x).vector([1.0, 0.0, 0.0]),
        [0.0, 0.0, -1.0]
    );
    assert!(north_x.is_left_handed() && north_x.name().is_none());
    assert!(matches!(
        Axes::UNITY.with_north(SignedAxis::NegY),
        Err(Error::InvalidAxes { .. })
    ));
    for a in frames() {
        for s in [
            SignedAxis::PosX,
            SignedAxis::NegX,
            SignedAxis::PosY,
            SignedAxis::NegY,
            SignedAxis::PosZ,
            SignedAxis::NegZ,
        ] {
            if let Ok(t) = a.with_north(s) {
                let d = t.directions()[s.index()];
                let d = if s.is_negative() { d.opposite() } else { d };
                assert_eq!(d, Direction::NORTH);
                assert_eq!(t.is_left_handed(), a.is_left_handed());
                assert_eq!(
                    t.directions()[0].axis_index() == 2,
                    a.directions()[0].axis_index() == 2
                );
            }
        }
    }
}

#[test]
fn attitude_from_text() {
    let a = Attitude::parse("NED/FRD", "ENU/FLU").unwrap();
    assert_eq!(
        a,
        Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU).unwrap()
    );
    assert_eq!(Attitude::parse(" ned / frd", "ENU/FLU").unwrap(), a);
    assert_eq!(
        Attitude::parse("ENU/FLU", "Unity").unwrap(),
        Attitude::new(Axes::ENU, Axes::FLU, Axes::UNITY, Axes::UNITY).unwrap()
    );
    for (f, t) in [
        ("NED/FRD/X", "ENU"),
        ("NED/", "ENU"),
        ("", "ENU"),
        ("NED", "ENU/XYZ"),
        ("ENU", "Unity/FLU"),
    ] {
        assert!(
            matches!(Attitude::parse(f, t), Err(Error::InvalidAxes { .. })),
            "{f} {t}"
        );
    }
}

#[test]
fn attitude_rejects_mixed_handedness() {
    for (w0, b0, w1, b1) in [
        (Axes::ENU, Axes::FLU, Axes::UNITY, Axes::FLU),
        (Axes::ENU, Axes::FLU, Axes::ENU, Axes::UNREAL),
    ] {
        assert!(matches!(
            Attitude::new(w0, b0, w1, b1),
            Err(Error::InvalidAxes { .. })
        ));
    }
    let ok = Attitude::new(Axes::ENU, Axes::FLU, Axes::UNITY, Axes::UNREAL).unwrap();
    assert_eq!(ok.inverse().inverse(), ok);
    assert_eq!(
        Attitude::operator(Axes::GLTF.to(Axes::UNREAL)).offset(),
        BasisChange::IDENTITY
    );
}

macro_rules! frames_suite {
    ($name:ident, $m:ident, $t:ty, attitude: $att:expr) => {
        mod $name {
            use super::*;
            use rot_core::$m::{Mat3, Quat, Rotation, Vec3};
            use rot_core::Convention;
            type Real = $t;
            const EPS: f64 = <$t>::EPSILON as f64;

            fn random(n: usize, seed: u64) -> Vec<Rotation> {
                let mut rng = common::Rng::new(seed);
                let mut v: Vec<Rotation> = (0..n)
                    .map(|_| {
                        let q = rng.quat().map(|c| c as Real);
                        Rotation::from_quat(Quat::from_array(q)).unwrap()
                    })
                    .collect();
                // Adversarial: identity, half-turns, near 0° and 180°, antipodal.
                let tiny = 1e-6 as Real;
                v.push(Rotation::IDENTITY);
                v.push(-Rotation::IDENTITY);
                v.push(Rotation::from_rotation_x(core::$m::consts::PI));
                v.push(Rotation::from_xyzw(0.0, 0.6, 0.8, 0.0).unwrap());
                v.push(Rotation::from_rotvec(Vec3::new(tiny, -tiny, 2.0 * tiny)).unwrap());
                v.push(Rotation::from_xyzw(0.3, -0.4, 0.866, tiny).unwrap());
                let neg: Vec<Rotation> = v.iter().take(8).map(|r| -*r).collect();
                v.extend(neg);
                v
            }

            fn mat(rows: [[i8; 3]; 3]) -> Mat3 {
                Mat3::from_cols_array_2d(&transpose(rows).map(|r| r.map(Real::from)))
            }

            /// The f64 rotation of the same stored quaternion (the reference input).
            fn as64(r: Rotation) -> rot_core::f64::Rotation {
                let a = r.to_xyzw().map(|c| c as f64);
                rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(a))
            }

            /// The exact matrix form `A M Bᵀ` in f64, as a rotation.
            fn matrix_form(r: Rotation, a: BasisChange, b: BasisChange) -> rot_core::f64::Rotation {
                let m = as64(r).to_matrix();
                let a64 = rot_core::glam::DMat3::from_cols_array_2d(&transpose(a.rows()).map(|r| r.map(f64::from)));
                let b64 = rot_core::glam::DMat3::from_cols_array_2d(&transpose(b.rows()).map(|r| r.map(f64::from)));
                rot_core::f64::Rotation::from_matrix_unchecked(a64 * m * b64.transpose())
            }

            fn angle64(a: rot_core::f64::Rotation, b: rot_core::f64::Rotation) -> f64 {
                a.angle_to(b)
            }

            #[test]
            fn operator_quaternion_is_a_signed_permutation_and_matches_the_matrix_form() {
                let rs = random(40, 11);
                let mut worst_matrix_ulps = 0.0f64;
                let mut worst_angle = 0.0f64;
                for a in frames() {
                    for b in frames() {
                        let c = a.to(b);
                        let cm = mat(c.rows());
                        for r in &rs {
                            let got = r.reexpress_operator(c);
                            // Exact: the components are the input's, permuted, signs changed.
                            let mut x: Vec<u64> = r.to_xyzw().iter().map(|v| v.abs().to_bits() as u64).collect();
                            let mut y: Vec<u64> = got.to_xyzw().iter().map(|v| v.abs().to_bits() as u64).collect();
                            assert_eq!(got.to_xyzw()[3].to_bits(), r.to_xyzw()[3].to_bits());
                            x.sort();
                            y.sort();
                            assert_eq!(x, y, "{a} -> {b}");
                            // The matrix form, exact in this precision (entries 0 and ±1).
                            let m = cm * r.to_matrix() * cm.transpose();
                            let gm = got.to_matrix();
                            for (p, q) in m.to_cols_array().iter().zip(gm.to_cols_array()) {
                                worst_matrix_ulps = worst_matrix_ulps.max(((p - q) as f64).abs() / EPS);
                            }
                            // The rows API does the same exactly.
                            let rows = c.matrix(r.to_rows());
                            assert_eq!(Mat3::from_cols_array_2d(&rows).transpose(), m);
                            // ... and the f64 matrix form of the same input rotation.
                            worst_angle = worst_angle.max(angle64(as64(got), matrix_form(*r, c, c)));
                            // The inverse change brings it back, bit for bit.
                            assert_eq!(got.reexpress_operator(c.transpose()), *r);
                        }
                    }
                }
                println!("measured operator: matrix of the permuted quaternion vs C M Cᵀ: {worst_matrix_ulps} ulp; angle vs f64 matrix form {worst_angle:.2e}");
                assert!(worst_matrix_ulps <= 1.5, "{worst_matrix_ulps}");
                assert!(worst_angle <= 8.0 * f64::EPSILON, "{worst_angle}");
            }

            #[test]
            fn operator_rotation_vectors_and_angular_velocities_are_pseudovectors() {
                let rs = random(20, 12);
                let mut worst = 0.0f64;
                for a in frames() {
                    for b in frames() {
                        let c = a.to(b);
                        let cm = mat(c.rows());
                        for r in &rs {
                            let v = r.to_rotvec();
                            let got = r.reexpress_operator(c).to_rotvec();
                            let want = Vec3::from_array(c.pseudovector(v.to_array()));
                            // At a half-turn `v` and `−v` are the same rotation; `to_rotvec` picks
                            // one by the canonical quaternion, which the permutation can change.
                            let d = (got - want).length().min((got + want).length() * Real::from(v.length() > 3.0));
                            worst = worst.max((d / (1.0 + v.length())) as f64 / EPS);
                            // from_rotvec of the re-expressed vector is the re-expressed rotation.
                            let back = Rotation::from_rotvec(want).unwrap();
                            assert!(back.approx_eq(r.reexpress_operator(c), (8.0 * EPS) as Real));
                        }
                        // Angular velocity ω: [ω']× = C [ω]× Cᵀ, exactly.
                        let w = Vec3::new(0.25, -1.5, 3.0);
                        let skew = |w: Vec3| Mat3::from_cols(Vec3::new(0.0, w.z, -w.y), Vec3::new(-w.z, 0.0, w.x), Vec3::new(w.y, -w.x, 0.0));
                        let w2 = Vec3::from_array(c.pseudovector(w.to_array()));
                        assert_eq!(skew(w2), cm * skew(w) * cm.transpose(), "{a} -> {b}");
                        let att = Attitude::operator(c);
                        assert_eq!(att.body_rate(w.to_array()), w2.to_array());
                        assert_eq!(att.world_rate(w.to_array()), w2.to_array());
                        // Positions by C.
                        assert_eq!(cm * w, Vec3::from_array(c.vector(w.to_array())));
                    }
                }
                println!("measured operator: rotation vector vs det(C)·C v: {worst:.2} ulp (relative to 1 + |v|)");
                assert!(worst <= 2.0, "{worst}");
            }

            #[test]
            fn operator_euler_angles_in_the_target_sequence() {
                let rs = random(10, 13);
                let mut worst = 0.0f64;
                for a in frames() {
                    for b in frames() {
                        let c = a.to(b);
                        for r in &rs {
                            let want = matrix_form(*r, c, c);
                            for conv in Convention::ALL {
                                let e = r.reexpress_operator(c).to_euler(conv);
                                let back = Rotation::from_euler(conv, e.angles).unwrap();
                                worst = worst.max(angle64(as64(back), want));
                            }
                        }
                    }
                }
                println!("measured operator: Euler angles in any target sequence, rebuilt vs matrix form: {worst:.2e}");
                assert!(worst <= 12.0 * EPS, "{worst}");
            }

            #[test]
            fn attitude_matches_the_matrix_form_for_every_world_pair_and_body_pair() {
                let rs = random(6, 14);
                let fs = frames();
                let mut worst = 0.0f64;
                let mut exact = 0usize;
                let mut total = 0usize;
                let mut worst_euler = 0.0f64;
                for w0 in &fs {
                    for w1 in &fs {
                        for b0 in &fs {
                            for b1 in &fs {
                                let Ok(att) = Attitude::new(*w0, *b0, *w1, *b1) else {
                                    assert_ne!(w0.to(*w1).determinant(), b0.to(*b1).determinant());
                                    continue;
                                };
                                total += 1;
                                let d = att.offset().rows();
                                let half_turn = (0..3).all(|i| d[i][i] != 0);
                                for r in &rs {
                                    let got = r.reexpress(att);
                                    let want = matrix_form(*r, att.world(), att.body());
                                    let e = angle64(as64(got), want);
                                    worst = worst.max(e);
                                    // The rows API is the matrix form, exactly.
                                    let rows = att.matrix(r.to_rows());
                                    let m = mat(att.world().rows()) * r.to_matrix() * mat(att.body().rows()).transpose();
                                    assert_eq!(Mat3::from_cols_array_2d(&rows).transpose(), m);
                                    if half_turn {
                                        // D is the identity or a half-turn: q' is q's components permuted.
                                        let mut x: Vec<u64> = r.to_xyzw().iter().map(|v| v.abs().to_bits() as u64).collect();
                                        let mut y: Vec<u64> = got.to_xyzw().iter().map(|v| v.abs().to_bits() as u64).collect();
                                        x.sort();
                                        y.sort();
                                        assert_eq!(x, y, "{w0}/{b0} -> {w1}/{b1}");
                                        exact += 1;
                                    }
                                    // Body and world angular velocities: an increment on
                                    // either side re-expresses as the rate re-expressed.
                                    let w = Vec3::new(0.3, -0.2, 0.7);
                                    let step = |v: [Real; 3]| Rotation::from_rotvec(Vec3::from_array(v)).unwrap();
                                    let body = (*r * step(w.to_array())).reexpress(att);
                                    assert!(body.approx_eq(got * step(att.body_rate(w.to_array())), (16.0 * EPS) as Real));
                                    let world = (step(w.to_array()) * *r).reexpress(att);
                                    assert!(world.approx_eq(step(att.world_rate(w.to_array())) * got, (16.0 * EPS) as Real));
                                    // Euler angles in a target sequence (one per combination).
                                    let conv = Convention::ALL[total % 24];
                                    let e = got.to_euler(conv);
                                    let back = Rotation::from_euler(conv, e.angles).unwrap();
                                    worst_euler = worst_euler.max(angle64(as64(back), want));
                                    // And back.
                                    assert!(got.reexpress(att.inverse()).approx_eq(*r, (4.0 * EPS) as Real));
                                }
                            }
                        }
                    }
                }
                println!("measured attitude: {total} frame combinations, worst angle vs f64 matrix form {worst:.2e} ({exact} exact cases); Euler angles in the target sequence, rebuilt: {worst_euler:.2e}");
                assert!(worst <= $att, "{worst}");
                assert!(worst_euler <= 12.0 * EPS, "{worst_euler}");
            }

            #[test]
            fn unity_and_unreal_euler_presets() {
                let mut rng = common::Rng::new(15);
                let d = |x: Real| x.to_radians();
                for _ in 0..500 {
                    let a = [rng.uniform(-89.0, 89.0), rng.uniform(-179.0, 179.0), rng.uniform(-179.0, 179.0)].map(|x| x as Real);
                    // Unity: R = Ry(y) Rx(x) Rz(z).
                    let u = Rotation::from_unity_euler_degrees(a).unwrap();
                    let q = Rotation::from_rotation_y(d(a[1])) * Rotation::from_rotation_x(d(a[0])) * Rotation::from_rotation_z(d(a[2]));
                    assert!(u.approx_eq(q, (8.0 * EPS) as Real));
                    let back = u.to_unity_euler_degrees();
                    for i in 0..3 {
                        assert!((back.angles[i] - a[i]).abs() <= (2e3 * EPS) as Real, "{back:?} {a:?}");
                    }
                    // Unreal: FRotator::Quaternion's formula.
                    let [p, y, r] = [d(a[0]) / 2.0, d(a[1]) / 2.0, d(a[2]) / 2.0];
                    let (sp, cp, sy, cy, sr, cr) = (p.sin(), p.cos(), y.sin(), y.cos(), r.sin(), r.cos());
                    let ue = Quat::from_xyzw(
                        cr * sp * sy - sr * cp * cy,
                        -cr * sp * cy - sr * cp * sy,
                        cr * cp * sy - sr * sp * cy,
                        cr * cp * cy + sr * sp * sy,
                    );
                    let got = Rotation::from_unreal_rotator_degrees(a).unwrap();
                    assert!(got.approx_eq(Rotation::from_quat(ue).unwrap(), (8.0 * EPS) as Real));
                    let back = got.to_unreal_rotator_degrees();
                    for i in 0..3 {
                        assert!((back.angles[i] - a[i]).abs() <= (2e3 * EPS) as Real, "{back:?} {a:?}");
                    }
                }
                let lock = Rotation::from_unreal_rotator_degrees([90.0, 10.0, 20.0]).unwrap().to_unreal_rotator_degrees();
                assert!(lock.gimbal_lock && lock.angles[2] == 0.0 && lock.angles[2].is_sign_positive());
                assert_eq!(Rotation::from_unity_euler_degrees([Real::NAN, 0.0, 0.0]), Err(Error::NonFinite));
            }

            #[test]
            fn worked_examples() {
                use core::$m::consts::FRAC_PI_2;
                // PX4 (NED/FRD) to ROS (ENU/FLU): yaw 0 in NED (nose north) is yaw 90° in ENU.
                let px4_to_ros = Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU).unwrap();
                let ros = Rotation::IDENTITY.reexpress(px4_to_ros);
                assert!(ros.approx_eq(Rotation::from_rotation_z(FRAC_PI_2), (2.0 * EPS) as Real));
                // Pitch up 0.3 in PX4 (nose up) is a pitch up in ROS: ROS pitch is about +y (left),
                // nose up is a negative turn about left.
                let px4 = Rotation::from_yaw_pitch_roll(0.0, 0.3, 0.0).unwrap();
                let ros = px4.reexpress(px4_to_ros);
                let e = ros.to_yaw_pitch_roll().angles;
                assert!((e[0] - FRAC_PI_2).abs() < 1e-6 && (e[1] + 0.3).abs() < 1e-6 && e[2].abs() < 1e-6);
                // ROS ENU/FLU facing north to Unity (object axes in Unity's world): identity.
                let to_unity = Attitude::new(Axes::ENU, Axes::FLU, Axes::UNITY, Axes::UNITY).unwrap();
                let unity = Rotation::from_rotation_z(FRAC_PI_2).reexpress(to_unity);
                assert!(unity.approx_eq(Rotation::IDENTITY, (2.0 * EPS) as Real));
                // The body's forward (FLU +x) ends up along Unity's forward (+z) for any attitude.
                let r = Rotation::from_yaw_pitch_roll(0.4, -0.2, 0.9).unwrap();
                let fwd_world_enu = r * Vec3::X;
                let u = r.reexpress(to_unity);
                let fwd_unity = u * Vec3::Z;
                let expect = Vec3::from_array(Axes::ENU.to(Axes::UNITY).vector(fwd_world_enu.to_array()));
                assert!((fwd_unity - expect).length() < (4.0 * EPS) as Real);
                // glTF node rotation to Unreal: about glTF up (+y) becomes about Unreal up (+z),
                // with the sign flipped by the change of handedness.
                let node = Rotation::from_rotation_y(0.5);
                let ue = node.reexpress_operator(Axes::GLTF.to(Axes::UNREAL));
                assert!(ue.approx_eq(Rotation::from_rotation_z(-0.5), (2.0 * EPS) as Real));
            }
        }
    };
}

frames_suite!(f32_frames, f32, f32, attitude: 1.3e-7);
frames_suite!(f64_frames, f64, f64, attitude: 6.2e-16);
