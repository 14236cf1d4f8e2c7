//! Size probe: a minimal firmware that uses only the rot-core APIs its cargo features name
//! (`size-from-euler`, `size-to-euler`, `size-to-matrix`, `size-mul`, `size-slerp`,
//! `size-slerp-fast`, `size-reexpress`, `size-reexpress-operator`, `size-swing-twist`,
//! `size-rigid-compose`, `size-rigid-inverse`, `size-rigid-apply`, `size-integrate`,
//! `size-rate-integrator`, `size-angular-velocity`, `size-rotation-spline`,
//! `size-align-vectors`, `size-triad`, `size-madgwick-imu`, `size-madgwick-marg`,
//! `size-mahony-imu`, `size-mahony-marg`, `size-filter-step`), f32 only. The frames of the
//! re-expressions are chosen at run time (hidden from the optimiser), so their general code is
//! measured; with frames fixed at compile time it folds to less. The filters run with their default (first-order) step; with
//! `size-filter-step` the step is chosen at run time (the exact step brings `sinf`/`cosf`).
//! `scripts/firmware.sh` reports `.text + .rodata` for each, at opt-level "s" with LTO. Its
//! panic handler cannot link, so it is also a no-panic proof for those APIs.
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m_rt::entry;
#[allow(unused_imports)]
use rot_core::{glam::Vec3, Attitude, Axes, Convention, RigidTransform, Rotation};

#[entry]
fn main() -> ! {
    loop {
        #[allow(unused_variables, unused_mut)]
        let mut r = black_box(Rotation::IDENTITY);
        #[allow(unused_variables)]
        let x: [f32; 4] = black_box([0.0; 4]);
        #[cfg(feature = "size-from-euler")]
        {
            r = Rotation::from_euler(Convention::YAW_PITCH_ROLL, [x[0], x[1], x[2]]).unwrap_or(r);
        }
        #[cfg(feature = "size-to-euler")]
        {
            black_box(r.to_euler(Convention::YAW_PITCH_ROLL));
        }
        #[cfg(feature = "size-to-matrix")]
        {
            black_box(r.to_matrix());
        }
        #[cfg(feature = "size-mul")]
        {
            r = r * black_box(r);
        }
        #[cfg(feature = "size-slerp")]
        {
            r = r.slerp(black_box(Rotation::IDENTITY), x[3]);
        }
        #[cfg(feature = "size-slerp-fast")]
        {
            r = r.slerp_fast(black_box(Rotation::IDENTITY), x[3]);
        }
        #[cfg(feature = "size-reexpress")]
        {
            let ned_frd_to_enu_flu = Attitude::new(Axes::NED, Axes::FRD, Axes::ENU, Axes::FLU);
            if let Ok(a) = black_box(ned_frd_to_enu_flu) {
                r = r.reexpress(a);
            }
        }
        #[cfg(feature = "size-reexpress-operator")]
        {
            r = r.reexpress_operator(black_box(Axes::ENU.to(Axes::UNITY)));
        }
        #[cfg(feature = "size-swing-twist")]
        {
            if let Ok(st) = r.swing_twist(black_box(rot_core::glam::Vec3::Z)) {
                r = st.swing;
            }
        }
        #[cfg(any(
            feature = "size-rigid-compose",
            feature = "size-rigid-inverse",
            feature = "size-rigid-apply"
        ))]
        {
            #[allow(unused_mut)]
            let mut t = black_box(RigidTransform::IDENTITY);
            #[cfg(feature = "size-rigid-compose")]
            {
                t = t * black_box(t);
            }
            #[cfg(feature = "size-rigid-inverse")]
            {
                t = t.inverse();
            }
            #[cfg(feature = "size-rigid-apply")]
            {
                black_box(t.transform_point(black_box(rot_core::glam::Vec3::X)));
            }
            black_box(t);
        }
        #[cfg(feature = "size-integrate")]
        {
            let frame = black_box(rot_core::RateFrame::Body);
            r = r.integrate(black_box(Vec3::Z), x[0], frame).unwrap_or(r);
        }
        #[cfg(feature = "size-rate-integrator")]
        {
            let mut imu =
                rot_core::RateIntegrator::new(r, black_box(rot_core::RateMethod::SecondOrder));
            r = imu.update(black_box(Vec3::X), x[1]).unwrap_or(r);
            r = imu.update(black_box(Vec3::Y), x[1]).unwrap_or(r);
        }
        #[cfg(feature = "size-angular-velocity")]
        {
            let frame = black_box(rot_core::RateFrame::Body);
            if let Ok(w) = Rotation::angular_velocity(r, black_box(Rotation::IDENTITY), x[2], frame)
            {
                black_box(w);
            }
        }
        #[cfg(feature = "size-rotation-spline")]
        {
            let times: [f32; 4] = black_box([0.0, 1.0, 2.5, 3.0]);
            let keys = black_box([r; 4]);
            let mut storage = [rot_core::SegmentCoeffs::ZERO; 3];
            if let Ok(spline) = rot_core::RotationSpline::new(&times, &keys, &mut storage) {
                black_box(spline.state(x[3]));
            }
        }
        #[cfg(feature = "size-align-vectors")]
        {
            let a = black_box([Vec3::X, Vec3::Y, Vec3::Z, Vec3::ONE]);
            let b = black_box([Vec3::Y, Vec3::Z, Vec3::X, Vec3::ONE]);
            let w = black_box([1.0, 2.0, 0.5, 1.0]);
            if let Ok(al) = Rotation::align_vectors(&a, &b, Some(&w)) {
                r = al.rotation;
                black_box((al.rssd, al.sensitivity));
            }
        }
        #[cfg(feature = "size-triad")]
        {
            let (g, m) = black_box((Vec3::Z, Vec3::X));
            r = Rotation::from_gravity_and_field(g, m, black_box(Axes::NED), x[0]).unwrap_or(r);
        }
        // One update of a filter: the gains, the start and the readings hidden from the
        // optimiser; the step the default first-order one (or, with `size-filter-step`, chosen
        // at run time).
        #[cfg(any(feature = "size-madgwick-imu", feature = "size-madgwick-marg"))]
        {
            if let Ok(f) = rot_core::Madgwick::new(x[1]) {
                let mut f = f.with_attitude(r);
                #[cfg(feature = "size-filter-step")]
                {
                    f = f.with_step(black_box(rot_core::FilterStep::Exact));
                }
                let (g, a) = black_box((Vec3::X, Vec3::Z));
                #[cfg(feature = "size-madgwick-imu")]
                {
                    r = f.update(g, a, x[2]).unwrap_or(r);
                }
                #[cfg(feature = "size-madgwick-marg")]
                {
                    r = f.update_marg(g, a, black_box(Vec3::Y), x[2]).unwrap_or(r);
                }
            }
        }
        #[cfg(any(feature = "size-mahony-imu", feature = "size-mahony-marg"))]
        {
            if let Ok(f) = rot_core::Mahony::new(x[1], x[2]) {
                let mut f = f.with_attitude(r);
                #[cfg(feature = "size-filter-step")]
                {
                    f = f.with_step(black_box(rot_core::FilterStep::Exact));
                }
                let (g, a) = black_box((Vec3::X, Vec3::Z));
                #[cfg(feature = "size-mahony-imu")]
                {
                    r = f.update(g, a, x[3]).unwrap_or(r);
                }
                #[cfg(feature = "size-mahony-marg")]
                {
                    r = f.update_marg(g, a, black_box(Vec3::Y), x[3]).unwrap_or(r);
                }
                black_box(f.bias());
            }
        }
        black_box(r);
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    extern "C" {
        // Deliberately undefined: referencing it fails the link.
        fn rot_core_has_a_reachable_panic() -> !;
    }
    // SAFETY: never executes; the build fails first if this handler is reachable at all.
    unsafe { rot_core_has_a_reachable_panic() }
}
