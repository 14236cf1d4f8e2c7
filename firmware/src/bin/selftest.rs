//! Self-test of rot-core on a Cortex-M board under QEMU.
//!
//! Recomputes, on the target, values the host computed at build time (`build.rs`), in f32 and
//! in (soft-float) f64, and compares them against the library's promised bounds. Prints one
//! line per check over semihosting and exits with status 0 if all hold, 1 otherwise.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use rot_core::f64::Rotation as R64;
use rot_core::glam::DVec3;
use rot_core::{Attitude, Axes, BasisChange, Convention, DeltaAngleMethod, Error};
use rot_core::{RateFrame, RateMethod};
use rot_firmware::{
    quat_err, report, vec_err, Check, EULER, FRAMES, RIGID, ROTS, SLERP, SQUAD, SWING,
};
use rot_firmware::{GYRO_RATES, GYRO_SECOND_ORDER, GYRO_START, GYRO_ZERO_ORDER_HOLD};
use rot_firmware::{SPLINE, SPLINE_KEYS, SPLINE_TIMES, STEPS};

/// A PX4 attitude (FRD body in NED world) to ROS (FLU body in ENU world), built at compile time.
const PX4_TO_ROS: Attitude = match Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU) {
    Ok(a) => a,
    Err(_) => panic!("NED/FRD to ENU/FLU keeps handedness on both sides"),
};

/// ENU axes to Unity's (left-handed, Unity +z north), built at compile time.
const ENU_TO_UNITY: BasisChange = Axes::ENU.to(Axes::UNITY);

/// Largest entry-wise difference of two 3x3 row arrays.
fn rows_err(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> f64 {
    let mut worst = 0.0f64;
    for (ra, rb) in a.iter().zip(b.iter()) {
        for (x, y) in ra.iter().zip(rb.iter()) {
            let d = (x - y).abs();
            if d > worst || d.is_nan() {
                worst = d;
            }
        }
    }
    worst
}

fn mat_mul(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    m
}

/// Runs every check in one precision. `$m` is `f32` or `f64`; bounds are (rotation error in
/// rad, unit-norm error, matrix entry error, slerp error, attitude re-expression error, swing-twist
/// rebuild error, swing axial component, tiny twist angle relative error, rigid-transform
/// rotation error, rigid-transform translation error relative to the inputs' size, C2 spline
/// rotation error, C2 spline rate and acceleration error relative to the largest). The frame,
/// swing-twist, rigid-transform and f32 spline bounds are rot-core's documented ones (its
/// `tests/frames.rs`, `tests/swing_twist.rs`, `RigidTransform`'s accuracy section and
/// `tests/scipy_spline.rs`, f32 against f64 on the same input); the f64 spline is held to the
/// rotation bound; a tiny twist's angle is held to 2 ulp. The time bounds are those of
/// rot-core's `tests/time.rs`, in units of the precision's `ε`.
macro_rules! precision_checks {
    (
        $m:ident, $t:ty, $rot:expr, $unit:expr, $entry:expr, $slerp:expr,
        $frame:expr, $rebuild:expr, $axial:expr, $tiny:expr, $prot:expr, $ptrans:expr,
        $spline_rot:expr, $spline_rel:expr
    ) => {{
        use rot_core::$m::{Quat, RigidTransform, Rotation, Vec3};
        let to64 = |q: [$t; 4]| q.map(|c| c as f64);
        let rows64 = |r: [[$t; 3]; 3]| r.map(|row| row.map(|c| c as f64));
        let quat = |q: [f64; 4]| Quat::from_array(q.map(|c| c as $t));
        let vec3 = |v: [f64; 3]| Vec3::from_array(v.map(|c| c as $t));

        let mut from_euler = Check::new(concat!(stringify!($m), " from_euler"), $rot);
        let mut unit = Check::new(concat!(stringify!($m), " unit quaternions"), $unit);
        let mut to_euler = Check::new(concat!(stringify!($m), " to_euler rebuild"), $rot);
        let mut ranges = Check::new(concat!(stringify!($m), " canonical Euler ranges"), 0.0);
        for case in EULER {
            let conv = match Convention::parse(case.conv) {
                Ok(c) => c,
                Err(_) => {
                    from_euler.require(false);
                    continue;
                }
            };
            let angles = case.angles.map(|a| a as $t);
            match Rotation::from_euler(conv, angles) {
                Ok(r) => {
                    from_euler.record(quat_err(to64(r.to_xyzw()), case.quat));
                    unit.record(((r.to_quat().length() as f64) - 1.0).abs());
                }
                Err(_) => from_euler.require(false),
            }
            match Rotation::from_quat(quat(case.quat)) {
                Ok(r) => {
                    let e = r.to_euler(conv);
                    let pi = core::$m::consts::PI;
                    let [a, b, c] = e.angles;
                    let mid_ok = if conv.is_proper() {
                        (0.0..=pi).contains(&b)
                    } else {
                        (-pi / 2.0..=pi / 2.0).contains(&b)
                    };
                    ranges.require(mid_ok && (-pi..=pi).contains(&a) && (-pi..=pi).contains(&c));
                    ranges.require(!e.gimbal_lock || c == 0.0);
                    match Rotation::from_euler(conv, e.angles) {
                        Ok(back) => to_euler.record(back.angle_to(r) as f64),
                        Err(_) => to_euler.require(false),
                    }
                }
                Err(_) => to_euler.require(false),
            }
        }

        let mut to_matrix = Check::new(concat!(stringify!($m), " to_matrix entries"), $entry);
        let mut from_matrix = Check::new(concat!(stringify!($m), " from_matrix"), $rot);
        let mut from_rotvec = Check::new(concat!(stringify!($m), " from_rotvec"), $rot);
        let mut to_rotvec = Check::new(concat!(stringify!($m), " to_rotvec rebuild"), $rot);
        let mut axis_angle = Check::new(concat!(stringify!($m), " axis-angle both ways"), $rot);
        let mut compose = Check::new(
            concat!(stringify!($m), " mul = matrix product"),
            2.0 * $entry,
        );
        for (i, case) in ROTS.iter().enumerate() {
            let r = match Rotation::from_quat(quat(case.quat)) {
                Ok(r) => r,
                Err(_) => {
                    to_matrix.require(false);
                    continue;
                }
            };
            to_matrix.record(rows_err(rows64(r.to_rows()), case.rows));
            match Rotation::from_rows(case.rows.map(|row| row.map(|c| c as $t))) {
                Ok(m) => from_matrix.record(quat_err(to64(m.to_xyzw()), case.quat)),
                Err(_) => from_matrix.require(false),
            }
            match Rotation::from_rotvec(vec3(case.rotvec)) {
                Ok(v) => from_rotvec.record(quat_err(to64(v.to_xyzw()), case.quat)),
                Err(_) => from_rotvec.require(false),
            }
            let v = r.to_rotvec();
            match R64::from_rotvec(rot_core::glam::DVec3::new(
                v.x as f64, v.y as f64, v.z as f64,
            )) {
                Ok(back) => to_rotvec.record(quat_err(back.to_xyzw(), case.quat)),
                Err(_) => to_rotvec.require(false),
            }
            match Rotation::from_axis_angle(vec3(case.axis), case.angle as $t) {
                Ok(a) => axis_angle.record(quat_err(to64(a.to_xyzw()), case.quat)),
                Err(_) => axis_angle.require(false),
            }
            let (axis, angle) = r.to_axis_angle();
            match Rotation::from_axis_angle(axis, angle) {
                Ok(a) => axis_angle.record(a.angle_to(r) as f64),
                Err(_) => axis_angle.require(false),
            }
            let other = &ROTS[(i * 5 + 1) % ROTS.len()];
            if let Ok(o) = Rotation::from_quat(quat(other.quat)) {
                compose.record(rows_err(
                    rows64((r * o).to_rows()),
                    mat_mul(case.rows, other.rows),
                ));
            }
        }

        let mut slerp = Check::new(concat!(stringify!($m), " slerp"), $slerp);
        for case in SLERP {
            match (
                Rotation::from_quat(quat(case.a)),
                Rotation::from_quat(quat(case.b)),
            ) {
                (Ok(a), Ok(b)) => {
                    let q = a.slerp(b, case.t as $t);
                    slerp.record(quat_err(to64(q.to_xyzw()), case.quat));
                    unit.record(((q.to_quat().length() as f64) - 1.0).abs());
                }
                _ => slerp.require(false),
            }
        }

        let mut squad = Check::new(concat!(stringify!($m), " squad with helpers"), $rot);
        for case in SQUAD {
            let k = case.keys.map(|q| Rotation::from_quat(quat(q)));
            match k {
                [Ok(k0), Ok(k1), Ok(k2), Ok(k3)] => {
                    let s1 = Rotation::squad_intermediate(k0, k1, k2);
                    let s2 = Rotation::squad_intermediate(k1, k2, k3);
                    let q = k1.squad(s1, s2, k2, case.t as $t);
                    squad.record(quat_err(to64(q.to_xyzw()), case.quat));
                    unit.record(((q.to_quat().length() as f64) - 1.0).abs());
                }
                _ => squad.require(false),
            }
        }

        // A batch kernel on its scalar path (thumbv* has no SIMD lanes): quaternion → matrix
        // and quaternion → Euler over the whole table at once, against the host values.
        let mut batch_mat = Check::new(concat!(stringify!($m), " batch quat_to_mat3"), $entry);
        let mut batch_euler = Check::new(concat!(stringify!($m), " batch quat_to_euler"), $rot);
        let mut qs = [[0.0 as $t; 4]; 32];
        let n = ROTS.len().min(qs.len());
        for (slot, case) in qs.iter_mut().zip(ROTS) {
            *slot = match Rotation::from_quat(quat(case.quat)) {
                Ok(r) => r.to_xyzw(),
                Err(_) => [0.0, 0.0, 0.0, 1.0],
            };
        }
        let mut mats = [[0.0 as $t; 9]; 32];
        let mut angles = [[0.0 as $t; 3]; 32];
        let conv = Convention::YAW_PITCH_ROLL;
        match (
            rot_core::$m::batch::quat_to_mat3(&qs[..n], &mut mats[..n]),
            rot_core::$m::batch::quat_to_euler(conv, &qs[..n], &mut angles[..n]),
        ) {
            (Ok(()), Ok(_locked)) => {
                for ((m9, e), case) in mats.iter().zip(angles.iter()).zip(ROTS) {
                    let rows = [
                        [m9[0], m9[1], m9[2]],
                        [m9[3], m9[4], m9[5]],
                        [m9[6], m9[7], m9[8]],
                    ];
                    batch_mat.record(rows_err(rows64(rows), case.rows));
                    match Rotation::from_euler(conv, *e) {
                        Ok(back) => batch_euler.record(quat_err(to64(back.to_xyzw()), case.quat)),
                        Err(_) => batch_euler.require(false),
                    }
                }
            }
            _ => {
                batch_mat.require(false);
                batch_euler.require(false);
            }
        }

        // Frames. The host's quaternions are f32-exact and unit, taken as they are, so that the
        // exact operator check sees the very components the host permuted.
        let mut attitude = Check::new(
            concat!(stringify!($m), " reexpress NED/FRD->ENU/FLU"),
            $frame,
        );
        let mut attitude_m = Check::new(
            concat!(stringify!($m), " reexpress = Cw M Cb^T"),
            2.0 * $entry,
        );
        let mut operator = Check::new(
            concat!(stringify!($m), " reexpress_op ENU->Unity exact"),
            0.0,
        );
        let mut operator_m = Check::new(
            concat!(stringify!($m), " reexpress_op = C M C^T"),
            2.0 * $entry,
        );
        for case in FRAMES {
            let r = Rotation::from_quat_unchecked(quat(case.quat));
            let a = r.reexpress(PX4_TO_ROS);
            attitude.record(quat_err(to64(a.to_xyzw()), case.ned_frd_to_enu_flu));
            attitude_m.record(rows_err(rows64(a.to_rows()), PX4_TO_ROS.matrix(case.rows)));
            // ... and back.
            let back = a.reexpress(PX4_TO_ROS.inverse());
            attitude.record(quat_err(to64(back.to_xyzw()), case.quat));
            let o = r.reexpress_operator(ENU_TO_UNITY);
            operator.require(o.to_xyzw() == case.enu_to_unity.map(|c| c as $t));
            operator.require(o.reexpress_operator(ENU_TO_UNITY.transpose()) == r);
            operator_m.record(rows_err(
                rows64(o.to_rows()),
                ENU_TO_UNITY.matrix(case.rows),
            ));
        }
        let mut tables = Check::new(concat!(stringify!($m), " frame changes"), 0.0);
        tables.require(ENU_TO_UNITY.determinant() == -1 && PX4_TO_ROS.offset().determinant() == 1);
        tables.require(Axes::NED.to(Axes::ENU).vector([1.0 as $t, 2.0, 3.0]) == [2.0, 1.0, -3.0]);
        tables.require(
            Axes::FLU
                .to(Axes::UNITY)
                .pseudovector([0.0 as $t, 0.0, 0.5])
                == [0.0, -0.5, 0.0],
        );
        tables.require(Attitude::parse("NED/FRD", "ENU/FLU") == Ok(PX4_TO_ROS));
        tables.require(matches!(
            Attitude::new(Axes::ENU, Axes::FLU, Axes::UNITY, Axes::FLU),
            Err(Error::InvalidAxes { .. })
        ));
        tables.require("RDF".parse::<Axes>() == Ok(Axes::RDF) && "ENX".parse::<Axes>().is_err());
        // PX4 yaw 90° (nose east) is ROS's yaw 0.
        let half_pi = core::$m::consts::FRAC_PI_2;
        tables.require(match Rotation::from_yaw_pitch_roll(half_pi, 0.0, 0.0) {
            Ok(east) => (east.reexpress(PX4_TO_ROS).angle_to(Rotation::IDENTITY) as f64) <= $rot,
            Err(_) => false,
        });

        // Swing-twist, both orders.
        let mut st_host = Check::new(concat!(stringify!($m), " swing-twist = host"), $rot);
        let mut st_rebuild = Check::new(concat!(stringify!($m), " swing-twist rebuild"), $rebuild);
        let mut st_axial = Check::new(concat!(stringify!($m), " swing axis perp. to axis"), $axial);
        let mut st_tiny = Check::new(
            concat!(stringify!($m), " tiny twist angle, relative"),
            $tiny,
        );
        let mut st_flags = Check::new(concat!(stringify!($m), " swing-twist degenerate flag"), 0.0);
        for case in SWING {
            let r = Rotation::from_quat_unchecked(quat(case.quat));
            let axis = vec3(case.axis);
            let (st, ts) = match (r.swing_twist(axis), r.twist_swing(axis)) {
                (Ok(st), Ok(ts)) => (st, ts),
                _ => {
                    st_flags.require(false);
                    continue;
                }
            };
            st_flags.require(
                st.degenerate == case.degenerate
                    && ts.degenerate == case.degenerate
                    && st.twist == ts.twist
                    && st.twist_angle == ts.twist_angle,
            );
            st_rebuild.record(quat_err(to64((st.swing * st.twist).to_xyzw()), case.quat));
            st_rebuild.record(quat_err(to64((ts.twist * ts.swing).to_xyzw()), case.quat));
            let n = DVec3::new(axis.x as f64, axis.y as f64, axis.z as f64).normalize();
            for s in [st.swing, ts.swing] {
                let [x, y, z, _] = to64(s.to_xyzw());
                st_axial.record(DVec3::new(x, y, z).dot(n).abs());
            }
            if case.conditioned {
                st_host.record(quat_err(to64(st.swing.to_xyzw()), case.swing_twist));
                st_host.record(quat_err(to64(ts.swing.to_xyzw()), case.twist_swing));
                st_host.record(quat_err(to64(st.twist.to_xyzw()), case.twist));
                st_host.record((st.twist_angle as f64 - case.twist_angle).abs());
            }
            if case.twist_angle != 0.0 && case.twist_angle.abs() < 1e-3 {
                st_tiny.record((st.twist_angle as f64 / case.twist_angle - 1.0).abs());
            }
        }
        // A zero or non-finite axis is a typed error.
        st_flags.require(matches!(
            Rotation::IDENTITY.swing_twist(Vec3::ZERO),
            Err(Error::ZeroNorm)
        ));
        st_flags.require(matches!(
            Rotation::IDENTITY.twist_swing(Vec3::new(<$t>::NAN, 0.0, 1.0)),
            Err(Error::NonFinite)
        ));

        // Rigid transforms: compose, inverse, apply, per element and in batch (the scalar path).
        let mut rigid_r = Check::new(concat!(stringify!($m), " rigid compose/inverse rot"), $prot);
        let mut rigid_t = Check::new(concat!(stringify!($m), " rigid compose/inverse t"), $ptrans);
        let mut rigid_p = Check::new(concat!(stringify!($m), " rigid apply"), $ptrans);
        let mut rigid_b = Check::new(
            concat!(stringify!($m), " batch rigid apply, compose"),
            $ptrans,
        );
        let pose = |p: [f64; 7]| p.map(|c| c as $t);
        let norm3 = |v: [f64; 3]| DVec3::from_array(v).length();
        let dist3 = |a: [f64; 3], b: [f64; 3]| norm3([a[0] - b[0], a[1] - b[1], a[2] - b[2]]);
        // Rotation error and relative translation error of a pose against the host's.
        let pose_err = |got: [$t; 7], want: [f64; 7], scale: f64| {
            let g = got.map(|c| c as f64);
            (
                quat_err(
                    [g[3], g[4], g[5], g[6]],
                    [want[3], want[4], want[5], want[6]],
                ),
                dist3([g[0], g[1], g[2]], [want[0], want[1], want[2]]) / scale,
            )
        };
        // The first 8 cases again in batch (small arrays: the Cortex-M0 board has 16 KB of RAM).
        let mut poses_a = [[0.0 as $t; 7]; 8];
        let mut poses_b = [RigidTransform::IDENTITY; 8];
        let mut points = [Vec3::ZERO; 8];
        let n = RIGID.len().min(poses_a.len());
        for (i, case) in RIGID.iter().enumerate() {
            let (a, b) = match (
                RigidTransform::from_pose_xyzw(pose(case.a)),
                RigidTransform::from_pose_xyzw(pose(case.b)),
            ) {
                (Ok(a), Ok(b)) => (a, b),
                _ => {
                    rigid_r.require(false);
                    continue;
                }
            };
            let p = vec3(case.point);
            let (na, nb) = (
                norm3([case.a[0], case.a[1], case.a[2]]),
                norm3([case.b[0], case.b[1], case.b[2]]),
            );
            let (er, et) = pose_err((a * b).to_pose_xyzw(), case.compose, na + nb);
            rigid_r.record(er);
            rigid_t.record(et);
            let (er, et) = pose_err(a.inverse().to_pose_xyzw(), case.inverse, na);
            rigid_r.record(er);
            rigid_t.record(et);
            let q = a.transform_point(p);
            let scale = na + norm3(case.point);
            rigid_p.record(dist3([q.x as f64, q.y as f64, q.z as f64], case.apply) / scale);
            // Back through the inverse.
            let back = a.inverse_transform_point(q);
            rigid_p
                .record(dist3([back.x as f64, back.y as f64, back.z as f64], case.point) / scale);
            if let (Some(pa), Some(pb), Some(pp)) =
                (poses_a.get_mut(i), poses_b.get_mut(i), points.get_mut(i))
            {
                (*pa, *pb, *pp) = (a.to_pose_xyzw(), b, p);
            }
        }
        let mut moved = [[0.0 as $t; 3]; 8];
        let mut composed = [RigidTransform::IDENTITY; 8];
        match (
            rot_core::$m::batch::transform_points(&poses_a[..n], &points[..n], &mut moved[..n]),
            rot_core::$m::batch::compose(&poses_a[..n], &poses_b[..n], &mut composed[..n]),
        ) {
            (Ok(()), Ok(())) => {
                for (i, case) in RIGID.iter().enumerate().take(n) {
                    let m = moved[i].map(|c| c as f64);
                    let scale = norm3([case.a[0], case.a[1], case.a[2]]) + norm3(case.point);
                    rigid_b.record(dist3(m, case.apply) / scale);
                    let scale = norm3([case.a[0], case.a[1], case.a[2]])
                        + norm3([case.b[0], case.b[1], case.b[2]]);
                    let (er, et) = pose_err(composed[i].to_pose_xyzw(), case.compose, scale);
                    rigid_r.record(er);
                    rigid_b.record(et);
                }
            }
            _ => rigid_b.require(false),
        }
        // Lengths that do not fit are typed errors.
        rigid_b.require(matches!(
            rot_core::$m::batch::compose(&poses_a[..2], &poses_b[..3], &mut composed[..2]),
            Err(Error::LengthMismatch {
                expected: 2,
                found: 3
            })
        ));

        // Time: the exact step in both frames (error per `1 + |ω dt|`, held to 16 ε as
        // rot-core's tests hold two steps against one), the angular velocity back (its error
        // times `dt`, the rotation vector's, held to 64 ε), the checked step equal to the
        // unchecked one bit for bit.
        let eps = <$t>::EPSILON as f64;
        let v64 = |v: Vec3| [v.x as f64, v.y as f64, v.z as f64];
        let mut step = Check::new(
            concat!(stringify!($m), " exact step, both frames"),
            16.0 * eps,
        );
        let mut velocity = Check::new(
            concat!(stringify!($m), " angular velocity x dt"),
            64.0 * eps,
        );
        for case in STEPS {
            let r = Rotation::from_quat_unchecked(quat(case.quat));
            let (omega, dt) = (vec3(case.omega), case.dt as $t);
            let phi = 1.0 + (omega.length() * dt) as f64;
            for (frame, want) in [(RateFrame::Body, case.body), (RateFrame::World, case.world)] {
                match r.integrate(omega, dt, frame) {
                    Ok(got) => {
                        step.record(quat_err(to64(got.to_xyzw()), want) / phi);
                        unit.record(((got.to_quat().length() as f64) - 1.0).abs());
                        step.require(got == r.integrate_unchecked(omega, dt, frame));
                    }
                    Err(_) => step.require(false),
                }
            }
            let other = Rotation::from_quat_unchecked(quat(case.other));
            for (frame, want) in [
                (RateFrame::Body, case.rate_body),
                (RateFrame::World, case.rate_world),
            ] {
                match Rotation::angular_velocity(r, other, dt, frame) {
                    Ok(w) => velocity.record(vec_err(v64(w), want) * case.dt),
                    Err(_) => velocity.require(false),
                }
            }
        }

        // A gyroscope stream, one sample at a time, by each rate method: the host's attitude
        // after 40 samples, to 2 ε of rounding per step (measured in all: 6.8 ε in f32, 0.25 ε
        // in f64; the two methods' attitudes differ by 2.5e-2 rad); the slice integrator gives the
        // streaming state's attitudes bit for bit; a rejected sample changes nothing.
        let n_rates = GYRO_RATES.len();
        let mut gyro = Check::new(
            concat!(stringify!($m), " gyro stream, 40 steps"),
            n_rates as f64 * 2.0 * eps,
        );
        let mut gyro_same = Check::new(
            concat!(stringify!($m), " gyro slices = stream, errors"),
            0.0,
        );
        let start = Rotation::from_quat_unchecked(quat(GYRO_START));
        let mut rates = [Vec3::ZERO; 40];
        for (slot, w) in rates.iter_mut().zip(GYRO_RATES) {
            *slot = vec3(*w);
        }
        for (method, want) in [
            (RateMethod::ZeroOrderHold, GYRO_ZERO_ORDER_HOLD),
            (RateMethod::SecondOrder, GYRO_SECOND_ORDER),
        ] {
            let mut imu = rot_core::$m::RateIntegrator::new(start, method);
            let mut slices = [Rotation::IDENTITY; 40];
            let sliced = rot_core::$m::integrate_rates(
                start,
                &rates,
                rot_core::$m::Sampling::Period(0.01),
                method,
                &mut slices,
            );
            gyro_same.require(sliced.is_ok());
            for (k, w) in rates.iter().enumerate() {
                match imu.update(*w, 0.01) {
                    Ok(q) => {
                        // The slices hold the attitude at each sample: after the k-th update
                        // for the second-order step, one sample later for the hold.
                        let at = if method == RateMethod::SecondOrder {
                            k
                        } else {
                            k + 1
                        };
                        if let Some(s) = slices.get(at) {
                            gyro_same.require(*s == q);
                        }
                    }
                    Err(_) => gyro_same.require(false),
                }
            }
            gyro.record(quat_err(to64(imu.attitude().to_xyzw()), want));
            let before = imu;
            gyro_same
                .require(imu.update(Vec3::new(<$t>::NAN, 0.0, 0.0), 0.01) == Err(Error::NonFinite));
            gyro_same.require(matches!(
                imu.update(rates[0], 0.0),
                Err(Error::OutOfRange { .. })
            ));
            gyro_same.require(imu == before);
        }
        // Delta angles (the rates times the period): the slices equal the streaming state.
        let mut deltas = [Vec3::ZERO; 40];
        for (d, w) in deltas.iter_mut().zip(rates.iter()) {
            *d = *w * 0.01;
        }
        let mut imu = rot_core::$m::DeltaAngleIntegrator::new(start, DeltaAngleMethod::Coning);
        let mut slices = [Rotation::IDENTITY; 40];
        gyro_same.require(
            rot_core::$m::integrate_delta_angles(
                start,
                &deltas,
                DeltaAngleMethod::Coning,
                &mut slices,
            )
            .is_ok(),
        );
        for (d, s) in deltas.iter().zip(slices.iter()) {
            gyro_same.require(imu.update(*d) == Ok(*s));
        }
        // Typed errors of the step.
        gyro_same.require(start.integrate(Vec3::X, 0.0, RateFrame::Body).is_err());
        gyro_same.require(
            start.integrate(Vec3::new(<$t>::NAN, 0.0, 0.0), 0.1, RateFrame::World)
                == Err(Error::NonFinite),
        );
        gyro_same.require(
            start.integrate(Vec3::splat(<$t>::MAX), 4.0, RateFrame::Body) == Err(Error::NonFinite),
        );

        // The C2 rotation spline in caller storage: built on the target, sampled against the
        // host (inside, at the keys, extrapolated beyond both ends).
        let mut spline_rot =
            Check::new(concat!(stringify!($m), " C2 spline rotation"), $spline_rot);
        let mut spline_rel = Check::new(
            concat!(stringify!($m), " C2 spline rate, accel. (rel.)"),
            $spline_rel,
        );
        let times = SPLINE_TIMES.map(|t| t as $t);
        let keys = SPLINE_KEYS.map(|q| Rotation::from_quat_unchecked(quat(q)));
        let mut storage = [rot_core::$m::SegmentCoeffs::ZERO; 5];
        match rot_core::$m::RotationSpline::new(&times, &keys, &mut storage) {
            Ok(spline) => {
                let norm = |v: [f64; 3]| DVec3::from_array(v).length();
                let mut rate_scale = 1.0f64;
                let mut acc_scale = 1.0f64;
                for case in SPLINE {
                    rate_scale = rate_scale.max(norm(case.rate));
                    acc_scale = acc_scale.max(norm(case.acceleration));
                }
                for case in SPLINE {
                    let st = spline.state(case.t as $t);
                    spline_rot.record(quat_err(to64(st.rotation.to_xyzw()), case.quat));
                    spline_rot.record(quat_err(to64(spline.at(case.t as $t).to_xyzw()), case.quat));
                    spline_rel.record(vec_err(v64(st.rate), case.rate) / rate_scale);
                    spline_rel.record(vec_err(v64(st.acceleration), case.acceleration) / acc_scale);
                }
                for (t, k) in times.iter().zip(keys.iter()) {
                    spline_rot.record(spline.at(*t).angle_to(*k) as f64);
                }
            }
            Err(_) => spline_rot.require(false),
        }
        let mut small = [rot_core::$m::SegmentCoeffs::ZERO; 4];
        spline_rel.require(matches!(
            rot_core::$m::RotationSpline::new(&times, &keys, &mut small),
            Err(Error::StorageTooSmall {
                needed: 5,
                found: 4
            })
        ));

        let mut errors = Check::new(concat!(stringify!($m), " typed errors"), 0.0);
        errors.require(Rotation::from_xyzw(0.0, 0.0, 0.0, 0.0) == Err(Error::ZeroNorm));
        errors.require(Rotation::from_xyzw(<$t>::NAN, 0.0, 0.0, 1.0) == Err(Error::NonFinite));
        errors.require(
            Rotation::from_rows([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]])
                == Err(Error::Reflection),
        );
        errors.require(Rotation::from_axis_angle(Vec3::ZERO, 1.0) == Err(Error::ZeroNorm));
        errors.require(Convention::parse("xyq").is_err());
        errors.require(
            RigidTransform::from_pose_xyzw([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
                == Err(Error::ZeroNorm),
        );
        errors.require(
            RigidTransform::from_pose_xyzw([<$t>::NAN, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
                == Err(Error::NonFinite),
        );
        errors.require(matches!(
            RigidTransform::from_rows4([
                [1.0, 0.0, 0.0, 0.0],
                [0.0, 1.0, 0.0, 0.0],
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, 0.5, 1.0],
            ]),
            Err(Error::NotHomogeneous { .. })
        ));
        errors.require(matches!(
            RigidTransform::from_gltf_trs([0.0; 3], [0.0, 0.0, 0.0, 1.0], [1.0, 2.0, 1.0]),
            Err(Error::NotUnitScale { .. })
        ));
        let huge = <$t>::MAX / 2.0;
        errors.require(match Rotation::from_xyzw(huge, huge, 0.0, 0.0) {
            Ok(r) => ((r.to_quat().length() as f64) - 1.0).abs() <= $unit,
            Err(_) => false,
        });

        let mut failed = 0;
        for c in [
            &from_euler,
            &unit,
            &to_euler,
            &ranges,
            &to_matrix,
            &from_matrix,
            &from_rotvec,
            &to_rotvec,
            &axis_angle,
            &compose,
            &slerp,
            &squad,
            &batch_mat,
            &batch_euler,
            &attitude,
            &attitude_m,
            &operator,
            &operator_m,
            &tables,
            &st_host,
            &st_rebuild,
            &st_axial,
            &st_tiny,
            &st_flags,
            &rigid_r,
            &rigid_t,
            &rigid_p,
            &rigid_b,
            &step,
            &velocity,
            &gyro,
            &gyro_same,
            &spline_rot,
            &spline_rel,
            &errors,
        ] {
            failed += report(c);
        }
        failed
    }};
}

#[entry]
fn main() -> ! {
    hprintln!(
        "rot-core self-test on {}",
        if cfg!(target_has_atomic = "32") {
            "Cortex-M3/M4"
        } else {
            "Cortex-M0"
        }
    );
    let failed = precision_checks!(
        f32, f32, 1e-6, 3e-7, 3e-7, 3.5e-7, 1.3e-7, 2.9e-7, 4.3e-7, 2.4e-7, 3.5e-7, 2.5e-7, 2e-5,
        2.5e-6
    ) + precision_checks!(
        f64, f64, 1e-13, 1e-15, 1e-14, 1e-14, 6.2e-16, 7.1e-16, 2.8e-16, 4.5e-16, 1.5e-15, 1.5e-15,
        1e-13, 1e-13
    );
    if failed == 0 {
        hprintln!("all checks passed");
        debug::exit(debug::EXIT_SUCCESS);
    } else {
        hprintln!("{} checks FAILED", failed);
        debug::exit(debug::EXIT_FAILURE);
    }
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("panic: {}", info);
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
