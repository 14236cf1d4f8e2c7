//! The no-panic proof: a release build that calls every checked API of rot-core (f32 and f64)
//! on inputs the optimiser cannot see, and whose panic handler refers to a symbol that does not
//! exist. If any panic path in those APIs were reachable, the link would fail with
//! `undefined symbol: rot_core_has_a_reachable_panic`. Built by `scripts/firmware.sh`; never run.
//! The estimation layer (alignment, TRIAD, the attitude filters) and orientation over time
//! (the exact step, the gyro integrators, the C2 spline, unwrapping) have their own proofs,
//! `nopanic_estimation.rs` and `nopanic_time.rs`: all in one image would not fit the Cortex-M0
//! board's 256 KiB.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use rot_core::Convention;

macro_rules! exercise {
    ($m:ident, $t:ty) => {{
        use rot_core::$m::{Mat3, Mat4, Quat, Rotation, Rotation2, Spherical, Vec2, Vec3};
        let x: [$t; 16] = black_box([0.0; 16]);
        let text = black_box("ZYX");
        let conv = Convention::parse(text).unwrap_or(Convention::YAW_PITCH_ROLL);
        let mut acc: $t = 0.0;
        let q = Quat::from_xyzw(x[0], x[1], x[2], x[3]);
        let v = Vec3::new(x[4], x[5], x[6]);
        let w = Vec3::new(x[7], x[8], x[9]);
        let u = Vec3::new(x[10], x[11], x[12]);
        let r = Rotation::from_quat(q).unwrap_or(Rotation::IDENTITY);
        let s = Rotation::from_euler(conv, [x[4], x[5], x[6]]).unwrap_or(Rotation::IDENTITY);
        let e = r.to_euler(conv);
        acc += e.angles[0] + e.angles[1] + e.angles[2] + <$t>::from(u8::from(e.gimbal_lock));
        acc += r.to_euler_degrees(conv).angles[2];
        acc += r.to_yaw_pitch_roll().angles[1];
        let ypr = Rotation::from_yaw_pitch_roll(x[1], x[2], x[3]).unwrap_or(s);
        let m = Mat3::from_cols(v, w, u);
        let a = Rotation::from_matrix(m).unwrap_or(ypr);
        let b = Rotation::from_matrix_orthonormalize(m).unwrap_or(a);
        let c = Rotation::from_mat4(Mat4::from_mat3(m)).unwrap_or(b);
        let d = Rotation::from_basis(v, w, u).unwrap_or(c);
        let f = Rotation::from_axes(v, w, u).unwrap_or(d);
        let g = Rotation::from_axis_angle(v, x[13]).unwrap_or(f);
        let h = Rotation::from_rotvec(w).unwrap_or(g);
        let i = Rotation::from_rotation_arc(v, u).unwrap_or(h);
        let j = Rotation::exp(v).unwrap_or(i);
        let k = j.powf(x[14]).unwrap_or(j);
        let l = Rotation::from_rows([[x[0], x[1], x[2]], [x[3], x[4], x[5]], [x[6], x[7], x[8]]])
            .unwrap_or(k);
        let (axis, angle) = l.to_axis_angle();
        acc += axis.x + angle + l.to_rotvec().y + l.ln().z + l.angle() + l.angle_to(r);
        acc += l.to_matrix().x_axis.x + l.to_mat4().w_axis.w + l.to_rows()[1][2];
        acc += l.to_axes()[2].z;
        let z = l.slerp(r, x[15]) * s * l.inverse() * l.canonical();
        let z = z.slerp_long(l, x[1]) * z.slerp_fast(r, x[2]) * z.nlerp(s, x[3]);
        let z = z.rotate_towards(r, x[4]);
        let (h1, h2) = (
            Rotation::squad_intermediate(r, s, l),
            Rotation::squad_intermediate(s, l, z),
        );
        let z = s.squad(h1, h2, l, x[5]);
        let keys = [r, s, l, z];
        let times = [x[0], x[1], x[2], x[3]];
        if let Ok(spline) = rot_core::$m::Spline::new(&times, &keys) {
            acc += spline.squad(x[6]).angle() + spline.slerp(x[7]).angle();
        }
        if let Ok(mean) = Rotation::weighted_mean(&keys, &times) {
            acc += mean.angle();
        }
        if let Ok(mean) = Rotation::mean(&keys) {
            acc += mean.angle();
        }
        acc += rot_core::$m::lerp(v, w, x[8]).x + rot_core::$m::lerp_monotone(v, w, x[9]).y;
        acc += (z * v).x;
        if let Ok((sph, _flag)) = Spherical::from_cartesian(v) {
            acc += sph.r + sph.theta + sph.phi + sph.to_cartesian().z;
        }
        if let Ok(sph) = Spherical::new(x[0], x[1], x[2]) {
            acc += sph.to_cartesian().x;
        }
        let r2 = Rotation2::from_cos_sin(x[0], x[1]).unwrap_or(Rotation2::from_angle(x[2]));
        let r2 = Rotation2::from_matrix(r2.to_matrix()).unwrap_or(r2);
        acc += (r2 * r2.inverse() * Vec2::new(x[3], x[4])).x + r2.angle();
        acc += rot_core::$m::quat_exp(q).w + rot_core::$m::quat_ln(q).x;
        // Named frames chosen at run time: re-expression of attitudes and operators, rates,
        // the engines' Euler presets; swing-twist in both orders.
        use rot_core::{Attitude, Axes, Direction, SignedAxis};
        let dirs = black_box([Direction::Up, Direction::Right, Direction::Forward]);
        let user = Axes::new(dirs[0], dirs[1], dirs[2]).unwrap_or(Axes::ENU);
        let named = black_box("NED").parse::<Axes>().unwrap_or(user);
        let north = user
            .with_north(black_box(SignedAxis::NegY))
            .unwrap_or(named);
        let world = Axes::try_from(black_box(dirs)).unwrap_or(north);
        let att = Attitude::new(named, user, world, black_box(Axes::FLU))
            .unwrap_or(Attitude::operator(named.to(north)));
        let att = Attitude::parse(black_box("NED/FRD"), black_box("ENU/FLU")).unwrap_or(att);
        let att = Attitude::new(named, named, black_box(Axes::UNITY), Axes::UNITY)
            .and_then(|a| Attitude::from_changes(a.world(), att.body()))
            .unwrap_or(att);
        let ra = z.reexpress(att).reexpress_operator(att.inverse().offset());
        let change = north.to(world);
        acc += ra.angle() + att.matrix(ra.to_rows())[2][1] + change.matrix(l.to_rows())[1][0];
        acc += att.body_rate([x[0], x[1], x[2]])[0] + att.world_rate([x[3], x[4], x[5]])[1];
        acc += change.vector([x[6], x[7], x[8]])[2] + change.pseudovector([x[9], x[10], x[11]])[0];
        acc += <$t>::from(change.determinant() + i8::from(user.is_left_handed()));
        let unity = Rotation::from_unity_euler_degrees([x[0], x[1], x[2]]).unwrap_or(ra);
        let unreal = Rotation::from_unreal_rotator_degrees([x[3], x[4], x[5]]).unwrap_or(unity);
        acc +=
            unity.to_unity_euler_degrees().angles[0] + unreal.to_unreal_rotator_degrees().angles[2];
        if let Ok(st) = unreal.swing_twist(v) {
            acc += st.twist_angle + st.swing.angle() + st.twist.angle();
            acc += <$t>::from(u8::from(st.degenerate));
        }
        if let Ok(ts) = ra.twist_swing(w) {
            acc += ts.twist_angle + (ts.twist * ts.swing).angle();
        }

        // Batch kernels (their scalar path on thumbv*), with matching and mismatched lengths.
        let qs: [[$t; 4]; 5] = black_box([[x[0], x[1], x[2], x[3]]; 5]);
        let mut mats = [[0.0 as $t; 9]; 5];
        let mut short = [[0.0 as $t; 3]; 4];
        let _ = black_box(rot_core::$m::batch::quat_to_mat3(&qs[..], &mut mats[..]));
        let _ = black_box(rot_core::$m::batch::mat3_to_quat(
            &mats[..],
            &mut [[0.0 as $t; 4]; 5][..],
        ));
        let _ = black_box(rot_core::$m::batch::quat_to_euler(
            conv,
            &qs[..],
            &mut short[..],
        ));
        let _ = black_box(rot_core::$m::batch::slerp(
            &qs[..],
            &qs[..],
            x[5],
            &mut [[0.0 as $t; 4]; 5][..],
        ));
        black_box((mats, short));
        // Rigid transforms: the checked constructors, compose, inverse, apply, interpolation
        // and means, and their batch kernels (flat poses, records, mismatched lengths).
        use rot_core::$m::{DualQuat, RigidTransform};
        let ta = RigidTransform::from_pose_xyzw([x[0], x[1], x[2], x[3], x[4], x[5], x[6]])
            .unwrap_or(RigidTransform::IDENTITY);
        let tb = RigidTransform::from_pose_wxyz([x[7], x[8], x[9], x[10], x[11], x[12], x[13]])
            .unwrap_or(ta);
        let tc = RigidTransform::from_components(v, r).unwrap_or(tb);
        let td = RigidTransform::from_translation(w).unwrap_or(tc);
        let te = RigidTransform::from_mat4(Mat4::from_cols_array(&x)).unwrap_or(td);
        let tf = RigidTransform::from_rows4([
            [x[0], x[1], x[2], x[3]],
            [x[4], x[5], x[6], x[7]],
            [x[8], x[9], x[10], x[11]],
            [x[12], x[13], x[14], x[15]],
        ])
        .unwrap_or(te);
        let tg = RigidTransform::from_gltf_trs(
            [x[0], x[1], x[2]],
            [x[3], x[4], x[5], x[6]],
            [x[7], x[8], x[9]],
        )
        .unwrap_or(tf);
        let th =
            RigidTransform::from_exp_coords([x[0], x[1], x[2], x[3], x[4], x[5]]).unwrap_or(tg);
        let ti = th.powf(x[15]).unwrap_or(th);
        let dq = DualQuat::from_xyzw([x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]]);
        let tj = RigidTransform::from_dual_quat(dq).unwrap_or(ti);
        let tk = (ta * tb * tc * td).inverse() * te * tf * tg * th * ti * tj;
        let tl = tk.sclerp(ta, x[1]).interpolate_decoupled(tb, x[2]);
        let poses = [ta, tb, tc, tl];
        let tm = RigidTransform::mean(&poses).unwrap_or(tl);
        let tn = RigidTransform::weighted_mean(&poses, &times).unwrap_or(tm);
        let p = tn.transform_point(v) + tn.inverse_transform_point(w) + tn.transform_direction(u);
        acc += p.x + tn.to_exp_coords()[3] + tn.to_mat4().w_axis.x + tn.to_rows4()[0][3];
        acc += tn.to_dual_quat().dual.x + tn.to_pose_wxyz()[3] + tn.to_gltf_trs().1[0];
        acc += <$t>::from(u8::from(tn.approx_eq(tk, x[3], x[4])));
        let flat_poses: [$t; 14] = black_box([x[1]; 14]);
        let mut moved = [[0.0 as $t; 3]; 2];
        let _ = black_box(rot_core::$m::batch::transform_points(
            &flat_poses[..],
            &[v, w][..],
            &mut moved[..],
        ));
        let _ = black_box(rot_core::$m::batch::transform_points_one(
            tn,
            &[u; 3][..],
            &mut moved[..],
        ));
        let mut composed = [RigidTransform::IDENTITY; 2];
        let _ = black_box(rot_core::$m::batch::compose(
            &poses[..2],
            &flat_poses[..],
            &mut composed[..],
        ));
        let _ = black_box(rot_core::$m::batch::compose(
            &poses[..3],
            &poses[..2],
            &mut composed[..],
        ));
        black_box((moved, composed));
        // Proof that the check can fail: an index the optimiser cannot bound.
        #[cfg(feature = "deliberate-panic")]
        {
            acc += x[black_box(16usize)];
        }
        black_box(acc);
        black_box(z);
    }};
}

#[entry]
fn main() -> ! {
    loop {
        exercise!(f32, f32);
        exercise!(f64, f64);
    }
}

rot_firmware::link_time_panic_check!();
