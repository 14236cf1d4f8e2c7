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
use rot_core::glam::DQuat;
use rot_core::{Convention, Error};
use rot_firmware::{Check, EULER, ROTS, SLERP, SQUAD};

/// Angle between a target-computed quaternion (any precision, cast to f64, renormalised) and
/// a host quaternion.
fn quat_err(got: [f64; 4], want: [f64; 4]) -> f64 {
    match R64::from_quat(DQuat::from_array(got)) {
        Ok(g) => g.angle_to(R64::from_quat_unchecked(DQuat::from_array(want))),
        Err(_) => f64::INFINITY,
    }
}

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
/// rad, unit-norm error, matrix entry error, slerp error).
macro_rules! precision_checks {
    ($m:ident, $t:ty, $rot:expr, $unit:expr, $entry:expr, $slerp:expr) => {{
        use rot_core::$m::{Quat, Rotation, Vec3};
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

        let mut errors = Check::new(concat!(stringify!($m), " typed errors"), 0.0);
        errors.require(Rotation::from_xyzw(0.0, 0.0, 0.0, 0.0) == Err(Error::ZeroNorm));
        errors.require(Rotation::from_xyzw(<$t>::NAN, 0.0, 0.0, 1.0) == Err(Error::NonFinite));
        errors.require(
            Rotation::from_rows([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]])
                == Err(Error::Reflection),
        );
        errors.require(Rotation::from_axis_angle(Vec3::ZERO, 1.0) == Err(Error::ZeroNorm));
        errors.require(Convention::parse("xyq").is_err());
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
            &errors,
        ] {
            failed += report(c);
        }
        failed
    }};
}

/// Prints one check's line; returns 1 if it failed.
fn report(c: &Check) -> u32 {
    let ok = c.failures == 0;
    hprintln!(
        "{:<32} {:>4} cases  worst {:>20} e-18  bound {:>20} e-18  {}",
        c.name,
        c.cases,
        c.worst_atto(),
        (c.bound * 1e18) as u64,
        if ok { "ok" } else { "FAIL" }
    );
    u32::from(!ok)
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
    let failed = precision_checks!(f32, f32, 1e-6, 3e-7, 3e-7, 3.5e-7)
        + precision_checks!(f64, f64, 1e-13, 1e-15, 1e-14, 1e-14);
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
