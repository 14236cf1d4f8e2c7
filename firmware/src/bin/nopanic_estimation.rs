//! The no-panic proof of rot-core's estimation layer: a release build that calls every checked
//! API of alignment, TRIAD and the Madgwick and Mahony filters (f32 and f64) on inputs the
//! optimiser cannot see, with the panic handler of `nopanic.rs` (an undefined symbol: any
//! reachable panic fails the link). A separate image from `nopanic` so that each fits the
//! Cortex-M0 board's 256 KiB. Built by `scripts/firmware.sh`; never run.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;

macro_rules! exercise {
    ($m:ident, $t:ty) => {{
        use rot_core::$m::{Madgwick, Mahony, Rotation, Vec3};
        use rot_core::{Axes, FilterStep};
        let x: [$t; 16] = black_box([0.0; 16]);
        let mut acc: $t = 0.0;
        let v = Vec3::new(x[0], x[1], x[2]);
        let w = Vec3::new(x[3], x[4], x[5]);
        let u = Vec3::new(x[6], x[7], x[8]);
        let r = Rotation::from_xyzw(x[9], x[10], x[11], x[12]).unwrap_or(Rotation::IDENTITY);
        // Wahba's problem: any number of pairs (a length the optimiser cannot see), with and
        // without weights, mismatched lengths.
        let a: [Vec3; 5] = black_box([v, w, u, v, w]);
        let b: [Vec3; 5] = black_box([w, u, v, u, v]);
        let weights: [$t; 5] = black_box([x[13], x[14], x[15], x[0], x[1]]);
        let n = black_box(4usize).min(a.len());
        let (one, two) = (black_box(1usize).min(n), black_box(2usize).min(n));
        for (pairs, wts) in [
            (n, None),
            (n, Some(&weights[..n])),
            (one, Some(&weights[..one])),
            (two, None),
            (n, Some(&weights[..])),
        ] {
            let (a, b) = (a.get(..pairs).unwrap_or(&[]), b.get(..pairs).unwrap_or(&[]));
            if let Ok(al) = Rotation::align_vectors(a, b, wts) {
                acc += al.rotation.angle() + al.rssd;
                if let Some(s) = al.sensitivity {
                    acc += s.x_axis.x + s.z_axis.y;
                }
            }
        }
        // TRIAD, the world axes and declination chosen at run time.
        let world = if x[0] > 0.0 {
            Axes::NED
        } else if x[1] > 0.0 {
            Axes::ENU
        } else {
            black_box(Axes::NWU)
        };
        let t = Rotation::from_gravity_and_field(v, w, world, x[2]).unwrap_or(r);
        // The filters: gains, start attitude, bias and step chosen at run time; IMU and MARG
        // updates, whole recordings (matching and mismatched lengths).
        let step = if x[3] > 0.0 {
            FilterStep::Exact
        } else {
            FilterStep::FirstOrder
        };
        let gyr: [Vec3; 5] = black_box([v; 5]);
        let accs: [Vec3; 5] = black_box([w; 5]);
        let mags: [Vec3; 5] = black_box([u; 5]);
        let mut out = [Rotation::IDENTITY; 5];
        let m = black_box(3usize).min(out.len());
        if let Ok(f) = Madgwick::new(x[4]) {
            let mut f = f.with_attitude(t).with_step(step);
            let q = f.update(v, w, x[5]).unwrap_or(t);
            let q = f.update_marg(v, w, u, x[6]).unwrap_or(q);
            let _ = black_box(f.run(&gyr, &accs, Some(&mags[..]), x[7], &mut out));
            let _ = black_box(f.run(&gyr[..m], &accs[..m], None, x[8], &mut out[..m]));
            let _ = black_box(f.run(&gyr, &accs[..m], Some(&mags[..]), x[8], &mut out));
            acc += q.angle() + f.attitude().angle() + f.gain();
            acc += <$t>::from(u8::from(f.step() == FilterStep::Exact));
        }
        if let Ok(h) = Mahony::new(x[9], x[10]) {
            let mut h = h.with_attitude(t).with_bias(u).with_step(step);
            let q = h.update(v, w, x[11]).unwrap_or(t);
            let q = h.update_marg(v, w, u, x[12]).unwrap_or(q);
            let _ = black_box(h.run(&gyr, &accs, Some(&mags[..]), x[13], &mut out));
            let _ = black_box(h.run(&gyr[..m], &accs[..m], None, x[14], &mut out[..m]));
            let _ = black_box(h.run(&gyr, &accs, Some(&mags[..m]), x[14], &mut out));
            acc += q.angle() + h.attitude().angle() + h.bias().x + h.k_p() + h.k_i();
            acc += <$t>::from(u8::from(h.step() == FilterStep::Exact));
        }
        acc += black_box(out)[1].angle();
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
