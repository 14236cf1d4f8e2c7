//! rot-core against scipy's `Rotation` for Davenport angles and modified Rodrigues parameters,
//! on the vectors committed in `tests/reference/` (`generate_frames.py`, `README.md` there).
//! f64 only: the f32 paths are checked against f64 in `tests/davenport.rs` and `tests/mrp.rs`.
//!
//! Each test prints its measured worst case:
//! `cargo test -p rot-core --test scipy_frames -- --nocapture 2>&1 | grep worst`

mod common;

use common::{f, rows};
use rot_core::f64::{DavenportAxes, Rotation};
use rot_core::glam::{DQuat, DVec3};
use rot_core::EulerFrame;
use std::f64::consts::PI;

const MRP_FROM: &str = include_str!("reference/mrp_from.csv");
const MRP_TO: &str = include_str!("reference/mrp_to.csv");
const DAV_FROM: &str = include_str!("reference/davenport_from.csv");
const DAV_TO: &str = include_str!("reference/davenport_to.csv");

fn v3(r: &impl Fn(&str) -> &'static str, n: [&str; 3]) -> DVec3 {
    DVec3::new(f(r, n[0]), f(r, n[1]), f(r, n[2]))
}

fn quat(r: &impl Fn(&str) -> &'static str, n: [&str; 4]) -> Rotation {
    Rotation::from_quat(DQuat::from_xyzw(
        f(r, n[0]),
        f(r, n[1]),
        f(r, n[2]),
        f(r, n[3]),
    ))
    .unwrap()
}

fn axes(r: &impl Fn(&str) -> &'static str) -> DavenportAxes {
    let frame = if r("order") == "e" {
        EulerFrame::Extrinsic
    } else {
        EulerFrame::Intrinsic
    };
    let a = [
        v3(r, ["a1x", "a1y", "a1z"]),
        v3(r, ["a2x", "a2y", "a2z"]),
        v3(r, ["a3x", "a3y", "a3z"]),
    ];
    DavenportAxes::new(a, frame).unwrap()
}

/// `a − b` wrapped into `[−π, π]`.
fn wrap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}

#[test]
fn from_mrp_matches_scipy() {
    let mut worst = 0.0f64;
    let mut n = 0;
    for r in rows(MRP_FROM) {
        let p = v3(&r, ["px", "py", "pz"]);
        let got = Rotation::from_mrp(p).unwrap();
        let want = quat(&r, ["x", "y", "z", "w"]);
        worst = worst.max(got.angle_to(want));
        assert!((got.to_quat().length() - 1.0).abs() <= 2.0 * f64::EPSILON);
        n += 1;
    }
    println!("worst from_mrp vs scipy over {n} rows: {worst:.2e} rad");
    assert!(worst <= 4.5e-16, "{worst}");
}

#[test]
fn to_mrp_matches_scipy_with_ties_equal() {
    let mut worst = 0.0f64;
    let mut ties = 0;
    for r in rows(MRP_TO) {
        let q = quat(&r, ["in_x", "in_y", "in_z", "in_w"]);
        let got = q.to_mrp();
        let want = v3(&r, ["px", "py", "pz"]);
        assert!(got.length() <= 1.0 + 2.0 * f64::EPSILON);
        let mut e = (got - want).length();
        if q.to_quat().w == 0.0 {
            // The tie at exactly π: both sets have norm 1, scipy follows the stored sign of w.
            e = e.min((got + want).length());
            ties += 1;
        }
        worst = worst.max(e);
        // The shadow is the same rotation.
        if let Some(s) = q.to_mrp_shadow() {
            assert!(Rotation::from_mrp(s).unwrap().approx_eq(q, 1e-15), "{s}");
        } else {
            assert_eq!(got, DVec3::ZERO);
        }
    }
    println!("worst to_mrp vs scipy: {worst:.2e} (|Δp|, {ties} ties at π compared up to sign)");
    assert!(ties >= 3);
    assert!(worst <= 3.4e-16, "{worst}");
}

#[test]
fn from_davenport_matches_scipy() {
    let mut worst = 0.0f64;
    for r in rows(DAV_FROM) {
        let a = axes(&r);
        let t = [f(&r, "t1"), f(&r, "t2"), f(&r, "t3")];
        let got = Rotation::from_davenport(&a, t).unwrap();
        let want = quat(&r, ["x", "y", "z", "w"]);
        worst = worst.max(got.angle_to(want));
    }
    println!("worst from_davenport vs scipy: {worst:.2e} rad");
    assert!(worst <= 2.3e-15, "{worst}");
}

#[test]
fn to_davenport_matches_scipy_away_from_lock() {
    let (mut worst_angles, mut worst_rot) = (0.0f64, 0.0f64);
    for r in rows(DAV_TO) {
        let a = axes(&r);
        let q = quat(&r, ["in_x", "in_y", "in_z", "in_w"]);
        let e = q.to_davenport(&a);
        assert!(!e.gimbal_lock);
        let want = [f(&r, "t1"), f(&r, "t2"), f(&r, "t3")];
        for (got, want) in e.angles.iter().zip(want) {
            worst_angles = worst_angles.max(wrap(*got, want));
        }
        let [lo, hi] = a.middle_range();
        assert!(
            lo <= e.angles[1] && e.angles[1] <= hi,
            "{:?} {lo} {hi}",
            e.angles
        );
        let mine = Rotation::from_davenport(&a, e.angles).unwrap();
        let theirs = Rotation::from_davenport(&a, want).unwrap();
        worst_rot = worst_rot.max(mine.angle_to(theirs));
    }
    println!(
        "worst to_davenport vs scipy: angles {worst_angles:.2e} rad, rotations {worst_rot:.2e} rad"
    );
    // 5.6e-15 with std's maths, 8.0e-15 with libm's (its atan2).
    assert!(worst_angles <= 8.0e-15, "{worst_angles}");
    assert!(worst_rot <= 1.5e-15, "{worst_rot}");
}

#[test]
fn to_davenport_rebuilds_scipy_rotations_near_lock() {
    // Near lock scipy's own angles are off by up to its 1e-7 threshold, so the reference is the
    // rotation (scipy's from_davenport is exact to rounding there): rot's angles rebuild it.
    let (mut worst, mut worst_lock, mut locked) = (0.0f64, 0.0f64, 0);
    for r in rows(DAV_FROM) {
        let a = axes(&r);
        let q = quat(&r, ["x", "y", "z", "w"]);
        let e = q.to_davenport(&a);
        locked += e.gimbal_lock as usize;
        let err = Rotation::from_davenport(&a, e.angles).unwrap().angle_to(q);
        worst = worst.max(err);
        if r("kind") == "near_lock" {
            worst_lock = worst_lock.max(err);
        }
    }
    println!("worst to_davenport rebuild of scipy's rotations: {worst:.2e} rad, within 1e-15..1e-3 of lock {worst_lock:.2e} rad ({locked} locked)");
    assert!(locked > 0);
    assert!(worst <= 1.2e-15, "{worst}");
}
