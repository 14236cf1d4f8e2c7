//! The plain scalars `f32` and `f64` as one-lane [`Lanes`]: the per-element API, `thumbv*` and
//! wasm without `simd128` run the kernels on them.

use super::lanes::{Elem, Lanes};
use super::vmath;

macro_rules! scalar_lanes {
    ($t:ident, poly_atan2: $poly_atan2:expr) => {
        impl Lanes for $t {
            type Elem = $t;
            type Mask = bool;
            const LANES: usize = 1;
            #[inline(always)]
            fn splat(x: $t) -> $t {
                x
            }
            #[inline(always)]
            fn from_fn(mut f: impl FnMut(usize) -> $t) -> $t {
                f(0)
            }
            #[inline(always)]
            fn lane(self, _i: usize) -> $t {
                self
            }
            #[inline(always)]
            fn mul_add(self, b: $t, c: $t) -> $t {
                // Not fused: `f32::mul_add` is a slow library call without hardware FMA.
                self * b + c
            }
            #[inline(always)]
            fn sqrt(self) -> $t {
                crate::math::sqrt(self)
            }
            #[inline(always)]
            fn abs(self) -> $t {
                crate::math::abs(self)
            }
            #[inline(always)]
            fn min(self, o: $t) -> $t {
                if o < self {
                    o
                } else {
                    self
                }
            }
            #[inline(always)]
            fn max(self, o: $t) -> $t {
                if o > self {
                    o
                } else {
                    self
                }
            }
            #[inline(always)]
            fn lt(self, o: $t) -> bool {
                self < o
            }
            #[inline(always)]
            fn le(self, o: $t) -> bool {
                self <= o
            }
            #[inline(always)]
            fn eq(self, o: $t) -> bool {
                self == o
            }
            #[inline(always)]
            fn sign_negative(self) -> bool {
                self.is_sign_negative()
            }
            #[inline(always)]
            fn select(m: bool, a: $t, b: $t) -> $t {
                if m {
                    a
                } else {
                    b
                }
            }
            #[inline(always)]
            fn any(m: bool) -> bool {
                m
            }
            #[inline(always)]
            fn bitmask(m: bool) -> u32 {
                u32::from(m)
            }
            #[inline(always)]
            fn shl_bits(self, n: u32) -> $t {
                $t::from_bits(self.to_bits().wrapping_shl(n))
            }
            #[inline(always)]
            fn sin_cos(self) -> ($t, $t) {
                crate::math::sin_cos(self)
            }
            #[inline(always)]
            fn atan2(self, x: $t) -> $t {
                if $poly_atan2 {
                    // The polynomial of the vector lanes (1.42 ulp, `vmath.rs`): no library
                    // call, and the scalar and SIMD paths agree.
                    vmath::atan2(self, x)
                } else {
                    crate::math::atan2(self, x)
                }
            }
            #[inline(always)]
            fn atan2_3(y: [$t; 3], x: [$t; 3]) -> [$t; 3] {
                type P = <$t as Elem>::Pair;
                if $poly_atan2 && P::LANES >= 4 {
                    let yv = P::from_fn(|i| if i < 3 { y[i % 3] } else { 0.0 });
                    let xv = P::from_fn(|i| if i < 3 { x[i % 3] } else { 1.0 });
                    let r = vmath::atan2(yv, xv);
                    [r.lane(0), r.lane(1), r.lane(2)]
                } else {
                    [
                        Lanes::atan2(y[0], x[0]),
                        Lanes::atan2(y[1], x[1]),
                        Lanes::atan2(y[2], x[2]),
                    ]
                }
            }
            #[inline(always)]
            fn load_aos<const K: usize>(src: &[$t]) -> [$t; K] {
                core::array::from_fn(|c| src.get(c).copied().unwrap_or(0.0))
            }
            #[inline(always)]
            fn store_aos<const K: usize>(v: &[$t; K], dst: &mut [$t]) {
                for (d, s) in dst.iter_mut().zip(v) {
                    *d = *s;
                }
            }
        }
    };
}
// f32 scalars use the polynomial `atan2` (no library call, and the same results as the SIMD
// lanes); f64 scalars keep the library's (correctly rounded to 0.5 ulp, which `to_rotvec`'s
// `|v| ≤ π` bound relies on).
scalar_lanes!(f32, poly_atan2: true);
scalar_lanes!(f64, poly_atan2: false);
