//! # rot-core
//!
//! 3D rotations and orientation, exact in `f32` and `f64`, `no_std`.
//!
//! (Crate documentation: see the end of this file's doc, written with the API.)
#![no_std]
#![deny(missing_docs)]
#![forbid(unsafe_op_in_unsafe_fn)]

#[cfg(feature = "std")]
extern crate std;

#[cfg(not(any(feature = "std", feature = "libm")))]
compile_error!("rot-core needs its maths from `std` (default feature) or `libm`: enable one");

pub use glam;

mod convention;
mod error;
mod math;
mod singularity;

pub use convention::{Axis, Convention, Frame, Sequence};
pub use error::Error;
pub use singularity::SphericalSingularity;

/// The sources shared by both precisions. Each precision module (`f32.rs`, `f64.rs`) defines
/// `Real`, the glam types and `params`, then compiles these same files against them: one
/// source, two precisions, no copies.
macro_rules! shared_sources {
    () => {
        #[path = "rotation.rs"]
        mod rotation;
        pub use rotation::*;

        #[path = "matrix.rs"]
        mod matrix;
        pub use matrix::*;

        #[path = "euler.rs"]
        mod euler;
        pub use euler::*;

        #[path = "axis_angle.rs"]
        mod axis_angle;
        pub use axis_angle::*;

        #[path = "spherical.rs"]
        mod spherical;
        pub use spherical::*;

        #[path = "rot2.rs"]
        mod rot2;
        pub use rot2::*;

        #[path = "interp.rs"]
        mod interp;
        pub use interp::*;
    };
}
pub(crate) use shared_sources;

pub mod f32;
pub mod f64;

pub use crate::f32::*;
