//! The checks behind rot's fuzz targets (`fuzz_targets/*.rs` call `rot_fuzz::<target>::run`).
//!
//! Every target reads its input as a mode byte followed by a stream of numbers (`f32` or `f64`,
//! little-endian, zero-padded when the input runs out), so the fuzzer mutates the bit patterns
//! themselves: NaN payloads, subnormals, ±0, ±inf and `MAX` are one bit flip away. The layout of
//! each target is in its module's documentation; `fuzz/seeds.py` writes seed inputs with the
//! special values in that layout.
//!
//! Each check module compiles one body twice (`single` over `rot_core::f32`, `double` over
//! `rot_core::f64`). The body asserts what holds in its precision (no panic, the documented
//! error for bad input, finite unit results, round trips within the accuracy bounds of issue 2)
//! and returns its results in `f64`. In `f32` mode the same input, widened exactly to `f64`,
//! also runs through the `f64` body, and the two results are compared: the `f32` path must be
//! within [`VS_F64`] rad of the `f64` path on the same input.
//!
//! With `ROT_FUZZ_WORST=1` in the environment, every bound prints its worst case so far
//! whenever it grows (`worst <name>: <value> of <limit> (<percent>%)`, the largest fraction of
//! the limit used), so a long run reports measured worst cases.

// `!(x >= 0.0)` is true for NaN: the checks say so on purpose.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::OnceLock;

use rot_core::glam::DQuat;

pub mod axis_angle;
pub mod batch;
pub mod cli;
pub mod estimation;
pub mod euler;
pub mod frames;
pub mod interp;
pub mod matrix;
pub mod parse;
pub mod plane;
pub mod quat;
pub mod rigid;
pub mod spline;

/// Reads bytes, numbers and small integers off the front of a fuzz input.
pub struct Bytes<'a> {
    data: &'a [u8],
}

impl<'a> Bytes<'a> {
    /// A reader over `data`.
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data }
    }

    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut b = [0u8; N];
        let n = N.min(self.data.len());
        b[..n].copy_from_slice(&self.data[..n]);
        self.data = &self.data[n..];
        b
    }

    /// The next byte (0 past the end).
    pub fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }

    /// What is left.
    pub fn rest(&self) -> &'a [u8] {
        self.data
    }
}

/// The precision a target's input picks, as every target reads it: with the first byte of
/// `data` odd, `f64_only` runs on a reader over `data` (the `f64` checks alone; what it returns
/// is dropped) and the answer is `None`; otherwise the reader over `data`, for the `f32` checks (and their comparison
/// with `f64`).
pub fn f32_input<R>(data: &[u8], f64_only: impl FnOnce(&mut Bytes) -> R) -> Option<Bytes<'_>> {
    let mut b = Bytes::new(data);
    if data.first().copied().unwrap_or(0) & 1 == 1 {
        f64_only(&mut b);
        return None;
    }
    Some(b)
}

/// `f32` or `f64` as read from fuzz bytes.
pub trait Num: Copy + Into<f64> + PartialEq + PartialOrd {
    /// The next number (its raw bit pattern, little-endian).
    fn read(b: &mut Bytes) -> Self;
    /// This number's bits mapped uniformly onto `[-1, 1)` (for perturbations).
    fn bits_unit(self) -> f64;
}

impl Num for f32 {
    fn read(b: &mut Bytes) -> f32 {
        f32::from_le_bytes(b.take())
    }
    fn bits_unit(self) -> f64 {
        f64::from(self.to_bits() as i32) / 2f64.powi(31)
    }
}

impl Num for f64 {
    fn read(b: &mut Bytes) -> f64 {
        f64::from_le_bytes(b.take())
    }
    fn bits_unit(self) -> f64 {
        ((self.to_bits() as i64) >> 11) as f64 / 2f64.powi(52)
    }
}

/// `N` numbers.
pub fn reals<T: Num, const N: usize>(b: &mut Bytes) -> [T; N] {
    std::array::from_fn(|_| T::read(b))
}

/// Exactly widened to `f64`.
pub fn widen<T: Num, const N: usize>(a: [T; N]) -> [f64; N] {
    a.map(Into::into)
}

/// The bounds one precision is held to (issue 2: f32 ≤ 1e-6 rad for every conversion and round
/// trip, returned quaternions unit to ≤ 3e-7; f64 ≤ 1e-13 rad).
#[derive(Clone, Copy)]
pub struct Tol {
    /// `| |q| − 1 |` of a returned quaternion.
    pub unit: f64,
    /// Angle (rad) of a round trip or of two computations of one rotation.
    pub angle: f64,
    /// Machine epsilon.
    pub eps: f64,
    /// The smallest positive subnormal (absolute rounding of results near 0).
    pub tiny: f64,
    /// The largest finite number.
    pub max: f64,
    /// `"f32"` or `"f64"`, for names in messages.
    pub name: &'static str,
}

/// The `f32` bounds.
pub const TOL32: Tol = Tol {
    unit: 3e-7,
    angle: 1e-6,
    eps: f32::EPSILON as f64,
    tiny: 1.401_298_5e-45,
    max: f32::MAX as f64,
    name: "f32",
};

/// The `f64` bounds.
pub const TOL64: Tol = Tol {
    unit: 1e-15,
    angle: 1e-13,
    eps: f64::EPSILON,
    tiny: 5e-324,
    max: f64::MAX,
    name: "f64",
};

/// The largest angle (rad) between an `f32` result and the `f64` path on the same input.
pub const VS_F64: f64 = 1e-6;

/// The angle (rad) between the rotations of two quaternions `[x, y, z, w]` of any non-zero
/// length (rot-core's `angle_to`, which sees only ratios).
pub fn angle(a: [f64; 4], b: [f64; 4]) -> f64 {
    let r = |q: [f64; 4]| rot_core::f64::Rotation::from_quat_unchecked(DQuat::from_array(q));
    r(a).angle_to(r(b))
}

/// Largest absolute component.
pub fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Euclidean length without overflow or underflow.
pub fn norm(v: &[f64]) -> f64 {
    let m = max_abs(v);
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    v.iter().map(|x| (x / m) * (x / m)).sum::<f64>().sqrt() * m
}

/// `v / |v|`, or `None` for zero or non-finite `v`.
pub fn unit<const N: usize>(v: [f64; N]) -> Option<[f64; N]> {
    let m = max_abs(&v);
    if m == 0.0 || !m.is_finite() {
        return None;
    }
    let s = v.map(|x| x / m);
    let l = norm(&s);
    Some(s.map(|x| x / l))
}

/// `| |q| − 1 |`.
pub fn unit_err(q: &[f64]) -> f64 {
    (norm(q) - 1.0).abs()
}

/// The unit bound of a slerp result: slerp's documented bound (3.5e-7 in f32, a sixth above
/// the conversions'), or, if larger, the inputs' own distance from unit plus 1.5ε: slerp does not
/// renormalise, and a `Rotation` may be up to 2ε off unit (`from_quat` keeps such input as it is).
pub fn slerp_unit(t: &Tol, input_dev: f64) -> f64 {
    (t.unit * 7.0 / 6.0).max(input_dev + 1.5 * t.eps)
}

/// True if every number is finite.
pub fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// The distance of two angles on the circle, in `[0, π]`.
pub fn circular(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

/// The worst value a bound has seen, printed as it grows when `ROT_FUZZ_WORST` is set.
pub struct Worst {
    name: &'static str,
    bits: AtomicU64,
}

fn report_worst() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| std::env::var_os("ROT_FUZZ_WORST").is_some())
}

impl Worst {
    /// A record that has seen nothing.
    pub const fn new(name: &'static str) -> Worst {
        Worst {
            name,
            bits: AtomicU64::new(0),
        }
    }

    /// Records `x` (≥ 0) against its `limit`: the worst is the largest fraction of the limit
    /// used (so bounds with an allowance for subnormal rounding report that fairly).
    pub fn see(&self, x: f64, limit: f64) {
        if !report_worst() {
            return;
        }
        let ratio = if limit > 0.0 && limit.is_finite() {
            x / limit
        } else {
            x
        };
        let old = f64::from_bits(self.bits.load(Ordering::Relaxed));
        if ratio > old {
            self.bits.store(ratio.to_bits(), Ordering::Relaxed);
            eprintln!(
                "worst {}: {x:.3e} of {limit:.3e} ({:.0}%)",
                self.name,
                100.0 * ratio
            );
        }
    }
}

/// `within!(name, value, limit, context...)`: records `value` as a measured worst case of
/// `name` and asserts `value <= limit` (NaN fails), printing the context on failure.
#[macro_export]
macro_rules! within {
    ($name:expr, $value:expr, $limit:expr $(, $ctx:expr)* $(,)?) => {{
        let value: f64 = $value;
        let limit: f64 = $limit;
        static WORST: $crate::Worst = $crate::Worst::new($name);
        WORST.see(value, limit);
        assert!(
            value <= limit,
            "{}: {:e} exceeds the bound {:e}{}",
            $name,
            value,
            limit,
            {
                #[allow(unused_mut)]
                let mut s = String::new();
                $( s.push_str(&format!("\n  {} = {:?}", stringify!($ctx), $ctx)); )*
                s
            }
        );
    }};
}
