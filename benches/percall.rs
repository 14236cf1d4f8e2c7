//! Per-element calls of rot and glam timed per call, for a machine shared with other work:
//! each op is a non-inlined function on one input by reference, called 1000 times in a loop,
//! and the fastest of 200 such loops counts (a preempted or slowed loop only loses). rot and
//! glam alternate in the same process, three rounds. See `README.md`.
//!
//!     cargo bench -p rot-benches --bench percall

use std::hint::black_box;
use std::time::Instant;

use glam::{Affine3A, EulerRot, Mat3, Quat, Vec3};
use nalgebra as na;
use rot_core::{Convention, EulerAngles, Rotation};

#[allow(dead_code)] // the state fields are read by the criterion bench's check only
mod ahrs_glam;
#[allow(dead_code)] // the JSON record is the criterion bench's
mod machine;

const CALLS: u32 = 1000;
const LOOPS: u32 = 200;

/// The fastest of `LOOPS` loops of `CALLS` calls of `f`, in ns per call.
fn time<I, O>(f: fn(&I, &mut O), input: &I, out: &mut O) -> f64 {
    // Through black_box, so that the call stays an indirect call: never inlined into the loop.
    let f = black_box(f);
    let mut best = f64::MAX;
    for _ in 0..LOOPS {
        let t = Instant::now();
        for _ in 0..CALLS {
            f(black_box(input), black_box(&mut *out));
        }
        best = best.min(t.elapsed().as_secs_f64() * 1e9 / f64::from(CALLS));
    }
    best
}

const ZYX: Convention = Convention::YAW_PITCH_ROLL;

fn main() {
    let m = machine::Machine::detect();
    println!("{}\n", m.line());
    let q = Quat::from_xyzw(0.3, -0.5, 0.4, 0.7).normalize();
    let p = Quat::from_xyzw(-0.2, 0.6, 0.1, 0.75).normalize();
    let (r, s) = (
        Rotation::from_quat_unchecked(q),
        Rotation::from_quat_unchecked(p),
    );
    let mat = Mat3::from_quat(q);
    let v = Vec3::new(0.7, -1.3, 2.1);
    let e = [0.4f32, -0.3, 1.1];
    let mut rows = Vec::new();
    macro_rules! op {
        ($name:literal, $ri:expr, $ro:expr, $rf:expr, $gi:expr, $go:expr, $gf:expr) => {{
            let (ri, mut ro, gi, mut go) = ($ri, $ro, $gi, $go);
            let mut ratios = Vec::new();
            let (mut rt, mut gt) = (f64::MAX, f64::MAX);
            for _ in 0..3 {
                let a = time($rf, &ri, &mut ro);
                let b = time($gf, &gi, &mut go);
                ratios.push(a / b);
                rt = rt.min(a);
                gt = gt.min(b);
            }
            ratios.sort_by(f64::total_cmp);
            rows.push(($name, rt, gt, ratios));
        }};
    }
    op!(
        "quat_to_mat3",
        r,
        Mat3::ZERO,
        |r: &Rotation, o: &mut Mat3| *o = r.to_matrix(),
        q,
        Mat3::ZERO,
        |q: &Quat, o: &mut Mat3| *o = Mat3::from_quat(*q)
    );
    op!(
        "mat3_to_quat",
        mat,
        Rotation::IDENTITY,
        |m: &Mat3, o: &mut Rotation| *o = Rotation::from_matrix_unchecked(*m),
        mat,
        Quat::IDENTITY,
        |m: &Mat3, o: &mut Quat| *o = Quat::from_mat3(m)
    );
    op!(
        "euler_to_quat_zyx",
        e,
        Rotation::IDENTITY,
        |e: &[f32; 3], o: &mut Rotation| *o = Rotation::from_euler_unchecked(ZYX, *e),
        e,
        Quat::IDENTITY,
        |e: &[f32; 3], o: &mut Quat| *o = Quat::from_euler(EulerRot::ZYX, e[0], e[1], e[2])
    );
    op!(
        "quat_to_euler_zyx",
        r,
        r.to_euler(ZYX),
        |r: &Rotation, o: &mut EulerAngles| *o = r.to_euler(ZYX),
        q,
        (0.0, 0.0, 0.0),
        |q: &Quat, o: &mut (f32, f32, f32)| *o = q.to_euler(EulerRot::ZYX)
    );
    op!(
        "quat_mul",
        (r, s),
        Rotation::IDENTITY,
        |a: &(Rotation, Rotation), o: &mut Rotation| *o = a.0 * a.1,
        (q, p),
        Quat::IDENTITY,
        |a: &(Quat, Quat), o: &mut Quat| *o = a.0 * a.1
    );
    op!(
        "rotate_vec3",
        (r, v),
        Vec3::ZERO,
        |a: &(Rotation, Vec3), o: &mut Vec3| *o = a.0 * a.1,
        (q, v),
        Vec3::ZERO,
        |a: &(Quat, Vec3), o: &mut Vec3| *o = a.0 * a.1
    );
    op!(
        "slerp",
        (r, s),
        Rotation::IDENTITY,
        |a: &(Rotation, Rotation), o: &mut Rotation| *o = a.0.slerp(a.1, 0.3),
        (q, p),
        Quat::IDENTITY,
        |a: &(Quat, Quat), o: &mut Quat| *o = a.0.slerp(a.1, 0.3)
    );
    op!(
        "rotvec_to_quat",
        v,
        Rotation::IDENTITY,
        |v: &Vec3, o: &mut Rotation| *o = Rotation::from_rotvec_unchecked(*v),
        v,
        Quat::IDENTITY,
        |v: &Vec3, o: &mut Quat| *o = Quat::from_scaled_axis(*v)
    );
    let (t, u) = (
        rot_core::RigidTransform::from_components_unchecked(v, r),
        rot_core::RigidTransform::from_components_unchecked(Vec3::new(-0.4, 0.9, 1.7), s),
    );
    let (ga, gb) = (
        Affine3A::from_rotation_translation(q, v),
        Affine3A::from_rotation_translation(p, Vec3::new(-0.4, 0.9, 1.7)),
    );
    let w = Vec3::new(1.9, 0.2, -0.8);
    op!(
        "rigid_transform_point",
        (t, w),
        Vec3::ZERO,
        |a: &(rot_core::RigidTransform, Vec3), o: &mut Vec3| *o = a.0.transform_point(a.1),
        (ga, w),
        Vec3::ZERO,
        |a: &(Affine3A, Vec3), o: &mut Vec3| *o = a.0.transform_point3(a.1)
    );
    op!(
        "rigid_compose",
        (t, u),
        rot_core::RigidTransform::IDENTITY,
        |a: &(rot_core::RigidTransform, rot_core::RigidTransform),
         o: &mut rot_core::RigidTransform| *o = a.0 * a.1,
        (ga, gb),
        Affine3A::IDENTITY,
        |a: &(Affine3A, Affine3A), o: &mut Affine3A| *o = a.0 * a.1
    );
    // Orientation over time and from measurements: one exact step at 10 Hz (`|ω dt|` = 0.21
    // rad; beside nalgebra too, after the table), one filter update (the state carried from call
    // to call, the same sample each time: every call takes the full path).
    let w10 = Vec3::new(1.9, 0.2, -0.8);
    op!(
        "exact_step_10hz",
        (r, w10),
        Rotation::IDENTITY,
        |a: &(Rotation, Vec3), o: &mut Rotation| *o =
            a.0.integrate_unchecked(a.1, 0.1, rot_core::RateFrame::Body),
        (q, w10),
        Quat::IDENTITY,
        |a: &(Quat, Vec3), o: &mut Quat| *o = (a.0 * Quat::from_scaled_axis(a.1 * 0.1)).normalize()
    );
    let (gyr, acc, mag) = (
        Vec3::new(0.3, -0.2, 0.1),
        Vec3::new(0.5, -0.3, 9.7),
        Vec3::new(20.0, 3.0, -40.0),
    );
    let sample = (gyr, acc, mag);
    type Sample = (Vec3, Vec3, Vec3);
    let madgwick = rot_core::Madgwick::new(0.041).unwrap().with_attitude(r);
    let mahony = rot_core::Mahony::new(1.0, 0.3).unwrap().with_attitude(r);
    let port_madgwick = ahrs_glam::Madgwick { q, gain: 0.041 };
    let port_mahony = ahrs_glam::Mahony {
        q,
        b: Vec3::ZERO,
        k_p: 1.0,
        k_i: 0.3,
    };
    op!(
        "madgwick_imu",
        sample,
        madgwick,
        |s: &Sample, f: &mut rot_core::Madgwick| {
            let _ = f.update(s.0, s.1, 0.01);
        },
        sample,
        port_madgwick,
        |s: &Sample, f: &mut ahrs_glam::Madgwick| {
            f.update_imu(s.0, s.1, 0.01);
        }
    );
    op!(
        "madgwick_marg",
        sample,
        madgwick,
        |s: &Sample, f: &mut rot_core::Madgwick| {
            let _ = f.update_marg(s.0, s.1, s.2, 0.01);
        },
        sample,
        port_madgwick,
        |s: &Sample, f: &mut ahrs_glam::Madgwick| {
            f.update_marg(s.0, s.1, s.2, 0.01);
        }
    );
    op!(
        "mahony_imu",
        sample,
        mahony,
        |s: &Sample, f: &mut rot_core::Mahony| {
            let _ = f.update(s.0, s.1, 0.01);
        },
        sample,
        port_mahony,
        |s: &Sample, f: &mut ahrs_glam::Mahony| {
            f.update_imu(s.0, s.1, 0.01);
        }
    );
    op!(
        "mahony_marg",
        sample,
        mahony,
        |s: &Sample, f: &mut rot_core::Mahony| {
            let _ = f.update_marg(s.0, s.1, s.2, 0.01);
        },
        sample,
        port_mahony,
        |s: &Sample, f: &mut ahrs_glam::Mahony| {
            f.update_marg(s.0, s.1, s.2, 0.01);
        }
    );
    println!("| op | rot ns/call | glam ns/call | rot/glam (median of 3) | range |");
    println!("|---|---:|---:|---:|---|");
    for (name, rt, gt, r) in rows {
        println!(
            "| {name} | {rt:.2} | {gt:.2} | {:.2} | {:.2}–{:.2} |",
            r[1], r[0], r[2]
        );
    }

    // The exact step at 10 Hz beside nalgebra's `q * UnitQuaternion::from_scaled_axis(ω dt)`,
    // renormalised (three rounds alternating, as above).
    type Na = na::UnitQuaternion<f32>;
    let nq: Na = na::UnitQuaternion::new_unchecked(na::Quaternion::new(q.w, q.x, q.y, q.z));
    let nw = na::Vector3::new(w10.x, w10.y, w10.z);
    let (mut ro, mut no) = (Rotation::IDENTITY, Na::identity());
    let mut ratios = Vec::new();
    let (mut rt, mut nt) = (f64::MAX, f64::MAX);
    for _ in 0..3 {
        let a = time(
            |a: &(Rotation, Vec3), o: &mut Rotation| {
                *o = a.0.integrate_unchecked(a.1, 0.1, rot_core::RateFrame::Body)
            },
            &(r, w10),
            &mut ro,
        );
        let b = time(
            |a: &(Na, na::Vector3<f32>), o: &mut Na| {
                let mut p = a.0 * na::UnitQuaternion::from_scaled_axis(a.1 * 0.1);
                p.renormalize();
                *o = p;
            },
            &(nq, nw),
            &mut no,
        );
        ratios.push(a / b);
        rt = rt.min(a);
        nt = nt.min(b);
    }
    ratios.sort_by(f64::total_cmp);
    println!(
        "\n| op | rot ns/call | nalgebra ns/call | rot/nalgebra (median of 3) | range |\n|---|---:|---:|---:|---|\n| exact_step_10hz | {rt:.2} | {nt:.2} | {:.2} | {:.2}–{:.2} |",
        ratios[1], ratios[0], ratios[2]
    );
}
