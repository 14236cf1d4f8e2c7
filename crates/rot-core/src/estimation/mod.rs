//! Orientation from measurements: the rotation that best aligns two sets of vectors (Wahba's
//! problem), the attitude from gravity and a magnetic field (TRIAD), and the Madgwick and
//! Mahony attitude filters.
//!
//! This file is compiled once per precision (see `lib.rs`); [`FilterStep`](crate::FilterStep),
//! which carries no numbers, is shared (`vocabulary.rs`).
//!
//! - `align.rs`: [`Rotation::align_vectors`] and its result [`Alignment`];
//! - `triad.rs`: [`Rotation::from_gravity_and_field`], built on `align_vectors`;
//! - `madgwick.rs`: the [`Madgwick`] filter;
//! - `mahony.rs`: the [`Mahony`] filter.
//!
//! Every attitude here is read as every [`Rotation`] of rot is when it describes an
//! orientation: it turns body (sensor) coordinates into world coordinates.

use super::{Quat, Real, Rotation, Vec3, Vec4};

mod align;
mod madgwick;
mod mahony;
mod triad;

pub use align::*;
pub use madgwick::*;
pub use mahony::*;
