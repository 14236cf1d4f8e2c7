//! The kernels of this precision: crate-private building blocks that the representations
//! (per element, one lane) and `batch` (many lanes) share, so that both run the same formulas.
//! Most are written once over [`Lanes`](crate::simd::Lanes) and instantiated for scalars and
//! for every SIMD backend.
//!
//! Like the representation files, these files are compiled once per precision; they assume
//! the names imported here from the precision module (`Real`, the glam types, `params`).

#[allow(unused_imports)]
use super::{consts, params, Mat3, Quat, Real, Vec3, Vec4};

pub(crate) mod angle;
pub(crate) mod arc;
pub(crate) mod euler;
pub(crate) mod matrix;
pub(crate) mod norm;
pub(crate) mod quat;
pub(crate) mod rigid;
pub(crate) mod rotvec;
