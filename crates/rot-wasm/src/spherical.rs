//! Spherical coordinates (`f64`, ISO 80000-2: `r ≥ 0`, θ from +z, φ from +x toward +y), by
//! rot-core's `Spherical`. The results go to the scratch output.

use rot_core::f64::{Spherical, Vec3 as DVec3};
use rot_core::SphericalSingularity;
use wasm_bindgen::prelude::*;

use crate::error::{refuse, Fail};
use crate::scratch::put;

/// `Spherical::new(r, θ, φ)` (checked: finite, `r ≥ 0`; angles in radians, or degrees), then
/// `to_cartesian`: 3 numbers `[x, y, z]`.
#[wasm_bindgen]
pub fn spherical_to_cartesian(r: f64, theta: f64, phi: f64, degrees: bool) -> u32 {
    let (theta, phi) = if degrees {
        (theta.to_radians(), phi.to_radians())
    } else {
        (theta, phi)
    };
    match Spherical::new(r, theta, phi) {
        Ok(s) => {
            put(&s.to_cartesian().to_array());
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}

/// `Spherical::from_cartesian(x, y, z)`: 4 numbers `[r, θ, φ, flag]` (angles in radians, or
/// degrees), the flag `0` for a regular point, `1` on the polar axis (φ reported as 0), `2` at
/// the origin (θ and φ reported as 0).
#[wasm_bindgen]
pub fn spherical_from_cartesian(x: f64, y: f64, z: f64, degrees: bool) -> u32 {
    match Spherical::from_cartesian(DVec3::new(x, y, z)) {
        Ok((s, flag)) => {
            let flag = match flag {
                SphericalSingularity::None => 0.0,
                SphericalSingularity::Pole => 1.0,
                SphericalSingularity::Origin => 2.0,
            };
            let (theta, phi) = if degrees {
                (s.theta.to_degrees(), s.phi.to_degrees())
            } else {
                (s.theta, s.phi)
            };
            put(&[s.r, theta, phi, flag]);
            0
        }
        Err(e) => refuse(Fail::new(e)),
    }
}
