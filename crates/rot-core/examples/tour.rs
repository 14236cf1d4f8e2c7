//! A tour of the lecture "Rotations and Orientation", computed with rot-core.
//!
//! Run it with `cargo run -p rot-core --example tour`. It prints one orientation in every
//! representation, the intrinsic/extrinsic correspondence, a gimbal-lock case, and positions in
//! Cartesian and spherical coordinates.

use rot_core::f64::{rx, ry, rz, Rotation, Rotation2, Spherical};
use rot_core::glam::{DVec2, DVec3};
use rot_core::{Convention, Error};

fn deg(x: f64) -> f64 {
    x.to_degrees()
}

fn main() -> Result<(), Error> {
    println!("rot tour: the lecture's examples (angles in degrees where labelled)\n");

    // --- Positions -----------------------------------------------------------------------------
    let p = DVec3::new(1.0, 1.0, 2.0_f64.sqrt());
    let (s, flag) = Spherical::from_cartesian(p)?;
    println!("Position (x, y, z) = ({}, {}, {:.6})", p.x, p.y, p.z);
    println!(
        "  spherical (ISO 80000-2): r = {:.6}, polar θ = {:.3}°, azimuth φ = {:.3}° (singularity: {flag:?})",
        s.r,
        deg(s.theta),
        deg(s.phi)
    );
    let (pole, flag) = Spherical::from_cartesian(DVec3::new(0.0, 0.0, 3.0))?;
    println!(
        "  the north pole (0, 0, 3): r = {}, θ = {}°, φ = {}° ({flag:?}: no longitude there)\n",
        pole.r,
        deg(pole.theta),
        deg(pole.phi)
    );

    // --- 2D and 3D rotation matrices --------------------------------------------------------------
    let r2 = Rotation2::from_angle(30f64.to_radians());
    let v2 = r2 * DVec2::new(1.0, 0.0);
    println!("2D: R(30°)·(1, 0) = ({:.6}, {:.6})", v2.x, v2.y);
    let q90 = 90f64.to_radians();
    let right_hand = ry(q90) * DVec3::Z;
    println!(
        "3D: Rx(90°)·y = {:?}, Ry(90°)·z = {:?} (right-hand rule), Rz(90°)·x = {:?}\n",
        round3(rx(q90) * DVec3::Y),
        round3(right_hand),
        round3(rz(q90) * DVec3::X)
    );

    // --- One orientation in every representation ---------------------------------------------------
    let ypr = Convention::YAW_PITCH_ROLL;
    let r = Rotation::from_euler_degrees(ypr, [30.0, 45.0, 60.0])?;
    println!("One orientation: yaw 30°, pitch 45°, roll 60° (intrinsic ZYX):");
    let [x, y, z, w] = r.to_xyzw();
    println!("  quaternion  [x, y, z, w] = [{x:.9}, {y:.9}, {z:.9}, {w:.9}]");
    println!("  quaternion  [w, x, y, z] = [{w:.9}, {x:.9}, {y:.9}, {z:.9}]");
    println!("  matrix (row-major):");
    for row in r.to_rows() {
        println!("      [{:>12.9} {:>12.9} {:>12.9}]", row[0], row[1], row[2]);
    }
    let (axis, angle) = r.to_axis_angle();
    println!(
        "  axis-angle  axis = ({:.9}, {:.9}, {:.9}), angle = {:.9}°",
        axis.x,
        axis.y,
        axis.z,
        deg(angle)
    );
    let v = r.to_rotvec();
    println!(
        "  rotation vector (rad)   = ({:.9}, {:.9}, {:.9})",
        v.x, v.y, v.z
    );
    for text in ["ZYX", "XYZ", "zyx", "ZXZ", "zxz"] {
        let c: Convention = text.parse()?;
        let e = r.to_euler_degrees(c);
        println!(
            "  Euler {text}   = [{:.9}, {:.9}, {:.9}]°",
            e.angles[0], e.angles[1], e.angles[2]
        );
    }
    let basis = r.to_axes();
    println!(
        "  body axes (images of x, y, z): {:?} {:?} {:?}",
        round3(basis[0]),
        round3(basis[1]),
        round3(basis[2])
    );
    let back = Rotation::from_basis(basis[0], basis[1], basis[2])?;
    println!(
        "  the lecture's basis matrix (rows = body axes) undoes it: angle of basis·R = {:.1e} rad\n",
        (back * r).angle()
    );

    // --- Intrinsic vs extrinsic -----------------------------------------------------------------
    let angles = [10f64.to_radians(), 20f64.to_radians(), 30f64.to_radians()];
    let intrinsic: Convention = "XYZ".parse()?;
    let (extrinsic, reversed) = intrinsic.equivalent(angles);
    let a = Rotation::from_euler(intrinsic, angles)?;
    let b = Rotation::from_euler(extrinsic, reversed)?;
    println!(
        "Intrinsic {intrinsic} (10°, 20°, 30°) equals extrinsic {extrinsic} (30°, 20°, 10°): \
         they differ by {:.1e} rad",
        a.angle_to(b)
    );
    let same_order = Rotation::from_euler("xyz".parse()?, angles)?;
    println!(
        "  but extrinsic xyz with the same angles is another rotation ({:.3}° away)\n",
        deg(a.angle_to(same_order))
    );

    // --- Gimbal lock ----------------------------------------------------------------------------------
    let locked = Rotation::from_euler_degrees(ypr, [40.0, 90.0, 25.0])?;
    let e = locked.to_euler_degrees(ypr);
    println!("Gimbal lock: yaw 40°, pitch 90°, roll 25° (intrinsic ZYX)");
    println!(
        "  to_euler gives [{:.6}, {:.6}, {:.6}]°, gimbal_lock = {}",
        e.angles[0], e.angles[1], e.angles[2], e.gimbal_lock
    );
    println!("  (at pitch 90° only yaw − roll is defined: the third angle is set to 0)");
    let rebuilt = Rotation::from_euler_degrees(ypr, e.angles)?;
    println!(
        "  rebuilt rotation differs from the input by {:.1e} rad\n",
        rebuilt.angle_to(locked)
    );
    let near = Rotation::from_euler(ypr, [0.7, q90 - 1e-6, 0.4])?;
    let e = near.to_euler(ypr);
    println!(
        "A hair away (pitch = 90° − 1e-6 rad): angles [{:.9}, {:.9}, {:.9}] rad, gimbal_lock = {}",
        e.angles[0], e.angles[1], e.angles[2], e.gimbal_lock
    );

    // --- Quaternions ------------------------------------------------------------------------------------
    let qa = Rotation::from_rotation_z(q90);
    let qb = Rotation::from_rotation_x(q90);
    let ab = qa * qb;
    println!(
        "\nQuaternion product: qz(90°)·qx(90°) = {:?} (w, x, y, z); applies x first, then z",
        ab.to_wxyz().map(|c| (c * 1e6).round() / 1e6)
    );
    Ok(())
}

fn round3(v: DVec3) -> [f64; 3] {
    [v.x, v.y, v.z].map(|c| {
        let r = (c * 1e3).round() / 1e3;
        if r == 0.0 {
            0.0
        } else {
            r
        }
    })
}
