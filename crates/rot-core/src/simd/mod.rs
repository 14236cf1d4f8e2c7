//! The SIMD layer: lanes, vector maths, backends and run-time dispatch. It knows nothing of
//! rotations; the kernels above it (`kernels/`) are written once over [`Lanes`] and run on
//! every backend through [`run`].
//!
//! - `lanes.rs`: the [`Lanes`] trait (and [`Elem`], [`Mask`]) every kernel is written over;
//! - `elem.rs`: the scalar types' constants of the vector maths, and each target's baseline
//!   vector type;
//! - `scalar.rs`: `f32` and `f64` as one-lane [`Lanes`] (the per-element API, `thumbv*`);
//! - `vector.rs`: the one definition of a vector lane type (`simd_lanes!`), which `x86.rs`
//!   (SSE2, AVX2+FMA, AVX-512), `neon.rs` and `wasm.rs` (`simd128`) instantiate;
//! - `vmath.rs`: vectorised `sin`/`cos`/`atan2` polynomials with stated ulp bounds (`fit.py`
//!   fits their coefficients);
//! - `backend.rs`: [`Backend`] and run-time CPU detection; `dispatch.rs`: [`run`], which
//!   instantiates a [`Kernel`] for a backend inside a function compiled with its features;
//! - `map.rs`: [`map1`] and [`map2`], the loops that transpose records into lanes and back.

mod backend;
mod dispatch;
mod elem;
mod lanes;
mod map;
mod scalar;
mod vector;
pub(crate) mod vmath;

#[cfg(target_arch = "aarch64")]
mod neon;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod wasm;
#[cfg(target_arch = "x86_64")]
mod x86;

pub use backend::Backend;
pub(crate) use dispatch::{run, Kernel};
pub(crate) use lanes::{all_lanes, Elem, Lanes};
pub(crate) use map::{map1, map2, Flags, Rec1, Rec2};
