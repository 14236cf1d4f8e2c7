//! Interpolation of vectors, rotations and rigid transforms: lerp, nlerp, slerp, squad, keyframe
//! splines, ScLERP, means.
//!
//! This file is compiled once per precision (see `lib.rs`). The user guide ("which one do I
//! use, and what does it cost") is the documentation of [`Spline`].
//!
//! - `lerp.rs`: vectors, `(1 − t)·a + t·b`;
//! - `slerp.rs`: slerp (Eberly's polynomial on the half arc), `slerp_long`, `nlerp`,
//!   `rotate_towards`;
//! - `squad.rs`: squad and its helpers (Shoemake);
//! - `spline.rs`: [`Spline`], keyframes over borrowed slices;
//! - `rotation_spline.rs`: [`RotationSpline`], scipy's C2 spline, solved by Newton's method;
//! - `gltf.rs`: [`GltfSampler`], glTF 2.0's STEP, LINEAR and CUBICSPLINE for rotations;
//! - `mean.rs`: the chordal mean (Markley et al.), and the mean of rigid transforms;
//! - `screw.rs`: rigid transforms, ScLERP (constant twist) and the decoupled slerp-and-lerp.

use super::kernels::arc::{align, arc_poly, nlerp_lanes};
use super::kernels::rotvec::exp_pure;
use super::{Quat, Real, RigidTransform, Rotation, Vec3, Vec4};
use crate::math;
use crate::Error;

mod gltf;
mod lerp;
mod mean;
mod rotation_spline;
mod screw;
mod slerp;
mod spline;
mod squad;

pub use gltf::*;
pub use lerp::*;
pub use rotation_spline::*;
pub use spline::*;

#[inline(always)]
fn v4(r: Rotation) -> Vec4 {
    Vec4::from(r.to_quat())
}

#[inline(always)]
fn rot(v: Vec4) -> Rotation {
    Rotation::from_quat_unchecked(Quat::from_vec4(v))
}

/// The logarithm of the unit quaternion `q` taken the short way (`w ≥ 0`): `(θ/2)·axis`.
/// One implementation serves the crate: `axis_angle::ln_unit`.
#[inline]
fn ln_short(q: Vec4) -> Vec3 {
    let q = if q.w < 0.0 { -q } else { q };
    super::kernels::rotvec::ln_unit(Quat::from_vec4(q))
}

/// `a⁻¹ b` for unit quaternions as 4-vectors.
#[inline]
fn rel(a: Vec4, b: Vec4) -> Vec4 {
    Vec4::from(Quat::from_vec4(a).conjugate() * Quat::from_vec4(b))
}

/// `a b` for quaternions as 4-vectors.
#[inline]
fn qmul(a: Vec4, b: Vec4) -> Vec4 {
    Vec4::from(Quat::from_vec4(a) * Quat::from_vec4(b))
}
