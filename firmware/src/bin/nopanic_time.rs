//! The no-panic proof of rot-core's orientation over time: a release build that calls every
//! checked API of the exact step, angular velocity, the quaternion derivative, the gyro
//! integrators, Euler unwrapping and the C2 spline (f32 and f64) on inputs the optimiser cannot
//! see, with the panic handler of `nopanic.rs` (an undefined symbol: any reachable panic fails
//! the link). A separate image from `nopanic` so that each fits the Cortex-M0 board's 256 KiB.
//! Built by `scripts/firmware.sh`; never run.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
use rot_core::Convention;

macro_rules! exercise {
    ($m:ident, $t:ty) => {{
        use rot_core::$m::{Rotation, Vec3};
        let x: [$t; 16] = black_box([0.0; 16]);
        let text = black_box("ZYX");
        let conv = Convention::parse(text).unwrap_or(Convention::YAW_PITCH_ROLL);
        let mut acc: $t = 0.0;
        let v = Vec3::new(x[4], x[5], x[6]);
        let w = Vec3::new(x[7], x[8], x[9]);
        let u = Vec3::new(x[10], x[11], x[12]);
        let ra = Rotation::from_xyzw(x[0], x[1], x[2], x[3]).unwrap_or(Rotation::IDENTITY);
        // Orientation over time: the exact step, angular velocity, the quaternion derivative,
        // both gyro integrators streaming and over slices (matching and mismatched lengths),
        // Euler unwrapping; the C2 spline in caller storage (too small as well).
        use rot_core::{DeltaAngleMethod, RateFrame, RateMethod};
        let frame = if x[0] > 0.0 {
            RateFrame::Body
        } else {
            RateFrame::World
        };
        let t1 = ra.integrate(v, x[1], frame).unwrap_or(ra);
        let t1 = t1.integrate_unchecked(w, x[2], frame);
        if let Ok(om) = Rotation::angular_velocity(ra, t1, x[3], frame) {
            acc += om.x;
        }
        let qdot = t1.derivative(u, frame);
        acc += t1.angular_velocity_from_derivative(qdot, frame).y;
        let method = if x[4] > 0.0 {
            RateMethod::SecondOrder
        } else {
            RateMethod::ZeroOrderHold
        };
        let mut imu = rot_core::$m::RateIntegrator::new(t1, method);
        let t1 = imu
            .update(v, x[5])
            .and_then(|_| imu.update(w, x[6]))
            .unwrap_or(t1);
        let dmethod = if x[7] > 0.0 {
            DeltaAngleMethod::Coning
        } else {
            DeltaAngleMethod::Uncorrected
        };
        let mut dimu = rot_core::$m::DeltaAngleIntegrator::new(t1, dmethod);
        let t1 = dimu.update(u).unwrap_or(t1);
        let samples: [Vec3; 5] = black_box([v; 5]);
        let stamps: [$t; 5] = black_box([x[0]; 5]);
        let mut path = [Rotation::IDENTITY; 5];
        let sampling = if x[8] > 0.0 {
            rot_core::$m::Sampling::Period(x[9])
        } else {
            rot_core::$m::Sampling::Times(stamps.get(..black_box(4)).unwrap_or(&stamps))
        };
        let _ = black_box(rot_core::$m::integrate_rates(
            t1, &samples, sampling, method, &mut path,
        ));
        let _ = black_box(rot_core::$m::integrate_delta_angles(
            t1,
            &samples,
            dmethod,
            path.get_mut(..black_box(3)).unwrap_or(&mut []),
        ));
        let mut rates = [Vec3::ZERO; 5];
        let _ = black_box(rot_core::$m::angular_velocities(
            &stamps, &path, frame, &mut rates,
        ));
        let mut series: [[$t; 3]; 4] = black_box([[x[1], x[2], x[3]]; 4]);
        let _ = black_box(rot_core::$m::unwrap_euler(conv, &mut series));
        let _ = black_box(rot_core::$m::wrap_euler(
            conv,
            series.get_mut(..black_box(2)).unwrap_or(&mut []),
        ));
        let mut storage = [rot_core::$m::SegmentCoeffs::ZERO; 4];
        let ends = if x[10] > 0.0 {
            rot_core::$m::EndRates::Mean
        } else {
            rot_core::$m::EndRates::Clamped { first: v, last: w }
        };
        let n_keys = black_box(5usize).min(path.len());
        if let Ok(sp) = rot_core::$m::RotationSpline::with_ends(
            &stamps[..n_keys],
            &path[..n_keys],
            ends,
            &mut storage,
        ) {
            let st = sp.state(x[11]);
            // (`angular_rate` and `angular_acceleration` are fields of `state`.)
            acc += sp.at(x[12]).angle() + st.rate.x + st.acceleration.y;
            acc += sp.residual() + sp.iterations() as $t;
            if let (Some(s), Some(kr)) = (
                sp.segment_state(sp.segment(x[15]), x[15]),
                sp.key_rate(black_box(2)),
            ) {
                acc += s.rotation.angle() + kr.x;
            }
        }
        acc += black_box(series)[0][0] + black_box(rates)[1].z + black_box(t1).angle();
        // Proof that the check can fail: an index the optimiser cannot bound.
        #[cfg(feature = "deliberate-panic")]
        {
            acc += x[black_box(16usize)];
        }
        black_box(acc);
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
