//! Self-test of rot-core's estimation layer on a Cortex-M board under QEMU: Wahba's problem,
//! TRIAD and the Madgwick and Mahony filters, in f32 and in (soft-float) f64, against values
//! the host computed at build time (`build.rs`) and against the attitudes the readings were
//! made from. A separate image from `selftest` (the two together would not fit the Cortex-M0
//! board's 256 KiB of flash); the same output: one line per check over semihosting, exit
//! status 0 if all hold, 1 otherwise.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use rot_core::glam::{DQuat, DVec3};
use rot_core::{Axes, Error};
use rot_firmware::{quat_err, report, vec_err, Check};

/// `q + ½ q ⊗ (ω, 0) dt`, normalised: the filters' first-order step with no correction, in
/// f64 from the case's own inputs (the attitude a filter must give when its correction is
/// skipped).
fn gyro_step(q: [f64; 4], w: [f64; 3], dt: f64) -> [f64; 4] {
    let q = DQuat::from_array(q);
    let qdot = q * DQuat::from_xyzw(w[0], w[1], w[2], 0.0) * 0.5;
    (q + qdot * dt).normalize().to_array()
}

/// Orientation from measurements in one precision, against the host's values (`build.rs`)
/// and against the attitudes the readings were made from: `align_vectors` (rotation, RSSD,
/// sensitivity), TRIAD in NED and ENU, one update of Madgwick and of Mahony (IMU and MARG,
/// both steps), a 32-sample recording through each, the filters' guards and typed errors.
///
/// Bounds, in units of the precision's `ε`, each about twice the worst seen on both boards:
/// `$align` (the rotation's error in rad divided by the case's conditioning, rot-core's
/// documented `ε·σ₁/(σ₂+σ₃)` form), `$rssd` and `$sens` (their relative errors divided by
/// their own conditioning, computed by the host), `$triad` (rad), `$update` (one filter
/// update, rad; Mahony's bias, relative; the guards against the plain gyro step), `$run` (the
/// attitudes after the 32-sample recording, rad, and Mahony's bias, relative: ε per sample).
/// The TRIAD readings are the f32 roundings of exact ones (`ε/2` per component, the heading
/// amplified by `1/sin θ = 2` for the field's 30° from gravity), so TRIAD is held to the
/// attitude they were made from to 4 ε of f32 in both precisions.
macro_rules! estimation_checks {
    (
        $m:ident, $t:ty, $align:expr, $rssd:expr, $sens:expr, $triad:expr, $update:expr,
        $run:expr
    ) => {{
        use rot_core::$m::{Madgwick, Mahony, Mat3, Rotation, Vec3};
        use rot_core::FilterStep;
        use rot_firmware::{ALIGN, FILTER_STEPS, MADGWICK_GAIN, MAHONY_GAINS, TRIAD};
        use rot_firmware::{RECORDING_ACC, RECORDING_DT, RECORDING_GYR, RECORDING_MAG};
        use rot_firmware::{RECORDING_MADGWICK_IMU, RECORDING_MADGWICK_MARG, RECORDING_START};
        use rot_firmware::{RECORDING_MAHONY_IMU, RECORDING_MAHONY_IMU_BIAS};
        use rot_firmware::{RECORDING_MAHONY_MARG, RECORDING_MAHONY_MARG_BIAS};
        let eps = <$t>::EPSILON as f64;
        let to64 = |q: [$t; 4]| q.map(|c| c as f64);
        let v64 = |v: Vec3| [v.x as f64, v.y as f64, v.z as f64];
        let quat = |q: [f64; 4]| rot_core::$m::Quat::from_array(q.map(|c| c as $t));
        let vec3 = |v: [f64; 3]| Vec3::from_array(v.map(|c| c as $t));
        let norm3 = |v: [f64; 3]| DVec3::from_array(v).length();

        // align_vectors.
        let mut align = Check::new(
            concat!(stringify!($m), " align_vectors rotation / cond"),
            $align * eps,
        );
        let mut rssd = Check::new(
            concat!(stringify!($m), " align_vectors rssd / cond"),
            $rssd * eps,
        );
        let mut sens = Check::new(
            concat!(stringify!($m), " align sensitivity / cond"),
            $sens * eps,
        );
        let mut errors = Check::new(concat!(stringify!($m), " estimation typed errors"), 0.0);
        for case in ALIGN {
            let mut a = [Vec3::ZERO; 8];
            let mut b = [Vec3::ZERO; 8];
            let mut w = [0.0 as $t; 8];
            let n = case.a.len().min(a.len());
            for i in 0..n {
                a[i] = vec3(case.a[i]);
                b[i] = vec3(case.b[i]);
                w[i] = case.weights.map_or(1.0, |ws| ws[i] as $t);
            }
            let weights = case.weights.map(|_| &w[..n]);
            match Rotation::align_vectors(&a[..n], &b[..n], weights) {
                Ok(al) => {
                    align.record(quat_err(to64(al.rotation.to_xyzw()), case.quat) / case.cond);
                    let rel = (al.rssd as f64 - case.rssd).abs() / case.rssd;
                    rssd.record(rel / (case.rssd_cond[0] + case.rssd_cond[1] * eps));
                    match (al.sensitivity, case.sensitivity) {
                        (Some(got), Some(want)) => {
                            let got: [$t; 9] = Mat3::to_cols_array(&got);
                            let scale = want.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                            let mut worst = 0.0f64;
                            for (g, w) in got.iter().zip(want.iter()) {
                                worst = worst.max((*g as f64 - w).abs());
                            }
                            sens.record(worst / scale / case.cond);
                        }
                        (None, None) => {}
                        _ => sens.require(false),
                    }
                }
                Err(_) => align.require(false),
            }
        }
        let (a3, b3) = ([Vec3::X, Vec3::Y, Vec3::Z], [Vec3::Y, Vec3::Z, Vec3::X]);
        errors.require(matches!(
            Rotation::align_vectors(&a3, &b3[..2], None),
            Err(Error::LengthMismatch { .. })
        ));
        errors.require(matches!(
            Rotation::align_vectors(&a3[..0], &b3[..0], None),
            Err(Error::Degenerate { .. })
        ));
        errors.require(
            Rotation::align_vectors(
                &a3,
                &[Vec3::new(<$t>::NAN, 0.0, 0.0), Vec3::Y, Vec3::Z],
                None,
            ) == Err(Error::NonFinite),
        );
        let two_inf = [<$t>::INFINITY, <$t>::INFINITY, 1.0];
        errors.require(matches!(
            Rotation::align_vectors(&a3, &b3, Some(&two_inf)),
            Err(Error::OutOfRange { .. })
        ));
        // All pairs along one line: the rotation about it is free.
        errors.require(matches!(
            Rotation::align_vectors(&[Vec3::X, Vec3::X * 2.0], &[Vec3::Y, Vec3::Y * 3.0], None),
            Err(Error::Degenerate { .. })
        ));

        // TRIAD.
        let mut triad = Check::new(
            concat!(stringify!($m), " from_gravity_and_field"),
            $triad * eps,
        );
        let mut triad_truth = Check::new(
            concat!(stringify!($m), " gravity+field = truth"),
            4.0 * f32::EPSILON as f64,
        );
        for case in TRIAD {
            let world = if case.enu { Axes::ENU } else { Axes::NED };
            match Rotation::from_gravity_and_field(
                vec3(case.accel),
                vec3(case.mag),
                world,
                case.declination as $t,
            ) {
                Ok(q) => {
                    triad.record(quat_err(to64(q.to_xyzw()), case.quat));
                    triad_truth.record(quat_err(to64(q.to_xyzw()), case.truth));
                }
                Err(_) => triad.require(false),
            }
        }
        let (g, m) = (vec3(TRIAD[0].accel), vec3(TRIAD[0].mag));
        errors.require(matches!(
            Rotation::from_gravity_and_field(g, g * 3.0, Axes::NED, 0.0),
            Err(Error::Degenerate { .. })
        ));
        errors.require(
            Rotation::from_gravity_and_field(Vec3::ZERO, m, Axes::NED, 0.0) == Err(Error::ZeroNorm),
        );
        errors.require(
            Rotation::from_gravity_and_field(g, Vec3::ZERO, Axes::ENU, 0.0) == Err(Error::ZeroNorm),
        );
        errors.require(matches!(
            Rotation::from_gravity_and_field(g, m, Axes::UNITY, 0.0),
            Err(Error::InvalidAxes { .. })
        ));
        errors.require(
            Rotation::from_gravity_and_field(g, Vec3::new(<$t>::NAN, 0.0, 1.0), Axes::ENU, 0.0)
                == Err(Error::NonFinite),
        );

        // One update of each filter.
        let gain = MADGWICK_GAIN as $t;
        let (k_p, k_i) = (MAHONY_GAINS[0] as $t, MAHONY_GAINS[1] as $t);
        let mut madgwick = Check::new(
            concat!(stringify!($m), " Madgwick update IMU/MARG"),
            $update * eps,
        );
        let mut mahony = Check::new(
            concat!(stringify!($m), " Mahony update IMU/MARG"),
            $update * eps,
        );
        let mut mahony_bias = Check::new(
            concat!(stringify!($m), " Mahony bias (relative)"),
            $update * eps,
        );
        let mut guards = Check::new(
            concat!(stringify!($m), " filter guards = gyro step"),
            $update * eps,
        );
        let mut same = Check::new(concat!(stringify!($m), " filter run = stream"), 0.0);
        let (Ok(m0), Ok(h0)) = (Madgwick::new(gain), Mahony::new(k_p, k_i)) else {
            errors.require(false);
            report(&errors);
            return 1;
        };
        for case in FILTER_STEPS {
            let start = Rotation::from_quat_unchecked(quat(case.start));
            let (gyr, acc, mag) = (vec3(case.gyr), vec3(case.acc), vec3(case.mag));
            let dt = case.dt as $t;
            let mg = |step| m0.with_attitude(start).with_step(step);
            let mh = |step| {
                h0.with_attitude(start)
                    .with_bias(vec3(case.bias))
                    .with_step(step)
            };
            let first = FilterStep::FirstOrder;
            let mut f = mg(first);
            match f.update(gyr, acc, dt) {
                Ok(q) => {
                    madgwick.record(quat_err(to64(q.to_xyzw()), case.madgwick_imu));
                    same.require(q == f.attitude());
                }
                Err(_) => madgwick.require(false),
            }
            for (step, want) in [
                (first, case.madgwick_marg),
                (FilterStep::Exact, case.madgwick_marg_exact),
            ] {
                match mg(step).update_marg(gyr, acc, mag, dt) {
                    Ok(q) => madgwick.record(quat_err(to64(q.to_xyzw()), want)),
                    Err(_) => madgwick.require(false),
                }
            }
            let mut h = mh(first);
            match h.update(gyr, acc, dt) {
                Ok(q) => {
                    mahony.record(quat_err(to64(q.to_xyzw()), case.mahony_imu));
                    let d = vec_err(v64(h.bias()), case.mahony_imu_bias);
                    mahony_bias.record(d / norm3(case.mahony_imu_bias));
                }
                Err(_) => mahony.require(false),
            }
            let mut h = mh(first);
            match h.update_marg(gyr, acc, mag, dt) {
                Ok(q) => {
                    mahony.record(quat_err(to64(q.to_xyzw()), case.mahony_marg));
                    let d = vec_err(v64(h.bias()), case.mahony_marg_bias);
                    mahony_bias.record(d / norm3(case.mahony_marg_bias));
                }
                Err(_) => mahony.require(false),
            }
            match mh(FilterStep::Exact).update_marg(gyr, acc, mag, dt) {
                Ok(q) => mahony.record(quat_err(to64(q.to_xyzw()), case.mahony_marg_exact)),
                Err(_) => mahony.require(false),
            }

            // The guards (ahrs'): a gyroscope reading of exactly zero leaves the attitude as it
            // is; a zero accelerometer reading skips the correction (the plain gyro step); a
            // zero magnetometer reading makes the MARG update the IMU one.
            let still = Vec3::ZERO;
            for r in [
                mg(first).update(still, acc, dt),
                mg(first).update_marg(still, acc, mag, dt),
                mh(first).update(still, acc, dt),
                mh(first).update_marg(still, acc, mag, dt),
            ] {
                guards.require(r == Ok(start));
            }
            let plain = gyro_step(to64(start.to_xyzw()), v64(gyr), dt as f64);
            // (Mahony from a zero bias: ahrs adds no bias to the plain step.)
            let h_plain = || h0.with_attitude(start);
            for r in [
                mg(first).update(gyr, still, dt),
                mg(first).update_marg(gyr, still, mag, dt),
                h_plain().update(gyr, still, dt),
                h_plain().update_marg(gyr, still, mag, dt),
            ] {
                match r {
                    Ok(q) => guards.record(quat_err(to64(q.to_xyzw()), plain)),
                    Err(_) => guards.require(false),
                }
            }
            match mg(first).update_marg(gyr, acc, still, dt) {
                Ok(q) => madgwick.record(quat_err(to64(q.to_xyzw()), case.madgwick_imu)),
                Err(_) => madgwick.require(false),
            }
            match mh(first).update_marg(gyr, acc, still, dt) {
                Ok(q) => mahony.record(quat_err(to64(q.to_xyzw()), case.mahony_imu)),
                Err(_) => mahony.require(false),
            }

            // A rejected sample is a typed error and changes nothing.
            let nan = <$t>::NAN;
            let mut f = mg(first);
            let mut h = mh(first);
            errors.require(f.update(Vec3::new(nan, 0.0, 0.0), acc, dt) == Err(Error::NonFinite));
            errors.require(
                f.update_marg(gyr, acc, Vec3::new(0.0, <$t>::INFINITY, 0.0), dt)
                    == Err(Error::NonFinite),
            );
            errors.require(matches!(
                f.update(gyr, acc, 0.0),
                Err(Error::OutOfRange { .. })
            ));
            errors.require(matches!(
                h.update(gyr, acc, -dt),
                Err(Error::OutOfRange { .. })
            ));
            errors.require(h.update(gyr, Vec3::new(0.0, nan, 0.0), dt) == Err(Error::NonFinite));
            errors.require(f.update(gyr, acc, nan) == Err(Error::NonFinite));
            errors.require(f.attitude() == start && h.attitude() == start);
            errors.require(h.bias() == vec3(case.bias));
        }
        errors.require(matches!(Madgwick::new(-1.0), Err(Error::OutOfRange { .. })));
        errors.require(matches!(
            Madgwick::new(<$t>::NAN),
            Err(Error::OutOfRange { .. })
        ));
        errors.require(matches!(
            Mahony::new(1.0, -0.5),
            Err(Error::OutOfRange { .. })
        ));
        errors.require(matches!(
            Mahony::new(<$t>::INFINITY, 0.0),
            Err(Error::OutOfRange { .. })
        ));
        errors.require(m0.gain() == gain && h0.k_p() == k_p && h0.k_i() == k_i);
        errors.require(m0.attitude() == Rotation::IDENTITY && h0.bias() == Vec3::ZERO);
        errors.require(m0.step() == FilterStep::FirstOrder && h0.step() == FilterStep::FirstOrder);
        let exact = FilterStep::Exact;
        errors.require(m0.with_step(exact).step() == exact && h0.with_step(exact).step() == exact);
        // A non-finite bias is replaced by zero (the state is never NaN).
        let nan_bias = Vec3::new(<$t>::NAN, 0.0, 0.0);
        errors.require(h0.with_bias(Vec3::X).with_bias(nan_bias).bias() == Vec3::ZERO);

        // The recording, by `run` and one sample at a time (the same to the bit).
        let mut run = Check::new(
            concat!(stringify!($m), " filters, 32-sample run"),
            $run * eps,
        );
        const N: usize = RECORDING_GYR.len();
        let (gyr, mut acc, mag) = (
            RECORDING_GYR.map(vec3),
            RECORDING_ACC.map(vec3),
            RECORDING_MAG.map(vec3),
        );
        let dt = RECORDING_DT as $t;
        let start = Rotation::from_quat_unchecked(quat(RECORDING_START));
        let mut out = [Rotation::IDENTITY; N];
        for (marg, m_want, h_want, h_bias) in [
            (
                false,
                RECORDING_MADGWICK_IMU,
                RECORDING_MAHONY_IMU,
                RECORDING_MAHONY_IMU_BIAS,
            ),
            (
                true,
                RECORDING_MADGWICK_MARG,
                RECORDING_MAHONY_MARG,
                RECORDING_MAHONY_MARG_BIAS,
            ),
        ] {
            let mags = if marg { Some(&mag[..]) } else { None };
            let mut f = m0.with_attitude(start);
            let mut stream = f;
            match f.run(&gyr, &acc, mags, dt, &mut out) {
                Ok(()) => run.record(quat_err(to64(out[N - 1].to_xyzw()), m_want)),
                Err(_) => run.require(false),
            }
            for k in 0..N {
                let q = if marg {
                    stream.update_marg(gyr[k], acc[k], mag[k], dt)
                } else {
                    stream.update(gyr[k], acc[k], dt)
                };
                same.require(q == Ok(out[k]));
            }
            same.require(f.attitude() == out[N - 1] && stream.attitude() == out[N - 1]);
            let mut h = h0.with_attitude(start);
            let mut stream = h;
            match h.run(&gyr, &acc, mags, dt, &mut out) {
                Ok(()) => {
                    run.record(quat_err(to64(out[N - 1].to_xyzw()), h_want));
                    run.record(vec_err(v64(h.bias()), h_bias) / norm3(h_bias));
                }
                Err(_) => run.require(false),
            }
            for k in 0..N {
                let q = if marg {
                    stream.update_marg(gyr[k], acc[k], mag[k], dt)
                } else {
                    stream.update(gyr[k], acc[k], dt)
                };
                same.require(q == Ok(out[k]));
            }
            same.require(stream.bias() == h.bias());
        }
        // Everything is checked before anything is written: a bad sample late in the recording
        // or a short output leaves the output and the state as they were.
        let good = acc[N - 2];
        acc[N - 2] = Vec3::new(0.0, <$t>::NAN, 0.0);
        let mut f = m0.with_attitude(start);
        let mut h = h0.with_attitude(start);
        out = [Rotation::IDENTITY; N];
        errors.require(f.run(&gyr, &acc, None, dt, &mut out) == Err(Error::NonFinite));
        errors.require(h.run(&gyr, &acc, Some(&mag[..]), dt, &mut out) == Err(Error::NonFinite));
        acc[N - 2] = good;
        errors.require(matches!(
            f.run(&gyr, &acc, Some(&mag[..N - 1]), dt, &mut out),
            Err(Error::LengthMismatch { .. })
        ));
        errors.require(matches!(
            h.run(&gyr, &acc, None, dt, &mut out[..N - 1]),
            Err(Error::LengthMismatch { .. })
        ));
        errors.require(out.iter().all(|q| *q == Rotation::IDENTITY));
        errors.require(f.attitude() == start && h.attitude() == start && h.bias() == Vec3::ZERO);

        let mut failed = 0;
        for c in [
            &align,
            &rssd,
            &sens,
            &triad,
            &triad_truth,
            &madgwick,
            &mahony,
            &mahony_bias,
            &guards,
            &run,
            &same,
            &errors,
        ] {
            failed += report(c);
        }
        failed
    }};
}

/// Orientation from measurements in f32 (each precision in its own stack frame: the Cortex-M0
/// board has 16 KiB of RAM).
#[inline(never)]
fn estimation_f32() -> u32 {
    estimation_checks!(f32, f32, 2.0, 1.0, 4.0, 4.0, 2.0, 32.0)
}

/// Orientation from measurements in (soft-float) f64.
#[inline(never)]
fn estimation_f64() -> u32 {
    estimation_checks!(f64, f64, 2.0, 1.0, 4.0, 4.0, 2.0, 32.0)
}

#[entry]
fn main() -> ! {
    hprintln!(
        "rot-core estimation self-test on {}",
        if cfg!(target_has_atomic = "32") {
            "Cortex-M3/M4"
        } else {
            "Cortex-M0"
        }
    );
    let failed = estimation_f32() + estimation_f64();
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
