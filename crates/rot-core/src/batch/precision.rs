//! Batch kernels of this precision: slice in, slice out, in SIMD lanes.
//!
//! [`crate::batch`] describes the layouts, backends and accuracy. The free functions run on
//! [`Backend::best`]; [`Batch`] runs the same kernels on a chosen backend.

// This file is compiled once per precision (see `shared_sources!` in `lib.rs`):
// - `records.rs`: [`Records`], the element types of the slices, and the length checks;
// - `engine.rs`: [`Batch`] and the two generic kernels every operation runs through;
// - `ops.rs`: the operations, one entry each in one table;
// - `fused.rs`: the checked twins (`crate::batch::fused`).

use super::{kernels, Quat, Real, RigidTransform, Rotation};
#[allow(unused_imports)]
use super::{Mat3, Vec3};

mod engine;
pub(crate) mod fused;
mod ops;
mod records;

pub use crate::simd::Backend;
pub use engine::Batch;
pub use ops::*;
pub use records::{Poses, Records};
