//! [`simd_lanes!`]: the one definition of a vector lane type, which every SIMD backend
//! instantiates with its intrinsics.

/// Defines a vector lane type `$t` over the register `$reg`, its mask type `$m` over `$mreg`,
/// and their operators and [`Lanes`] implementation, from the backend's intrinsics (each given
/// as a function or closure, called inside `unsafe`); `extra` adds or overrides methods
/// (transposes, streaming stores). One definition for every backend: the backends differ only
/// in the intrinsics named at the invocation.
///
/// Every `unsafe` block in the expansion relies on the invariant stated by the backend's
/// module: its instructions are available wherever a value of its types exists.
#[allow(unused_macros)]
macro_rules! simd_lanes {
    (
        $t:ident($reg:ty), $m:ident($mreg:ty), $elem:ty, $n:expr,
        splat: $splat:expr, load: $load:expr, store: $store:expr,
        add: $add:expr, sub: $sub:expr, mul: $mul:expr, div: $div:expr, neg: $neg:expr,
        fma: $fma:expr, sqrt: $sqrt:expr, abs: $abs:expr, min: $min:expr, max: $max:expr,
        lt: $lt:expr, le: $le:expr, eq: $eq:expr, sign: $sign:expr, select: $select:expr,
        and: $and:expr, or: $or:expr, not: $not:expr, any: $any:expr, bits: $bits:expr,
        shl: $shl:expr, extra: { $($extra:tt)* }
    ) => {
        #[derive(Clone, Copy, Debug)]
        #[repr(transparent)]
        pub(crate) struct $t(pub(crate) $reg);

        #[derive(Clone, Copy, Debug)]
        #[repr(transparent)]
        pub(crate) struct $m(pub(crate) $mreg);

        $crate::simd::vector::simd_lanes!(@bin $t, Add, add, $add);
        $crate::simd::vector::simd_lanes!(@bin $t, Sub, sub, $sub);
        $crate::simd::vector::simd_lanes!(@bin $t, Mul, mul, $mul);
        $crate::simd::vector::simd_lanes!(@bin $t, Div, div, $div);
        $crate::simd::vector::simd_lanes!(@bin $m, BitAnd, bitand, $and);
        $crate::simd::vector::simd_lanes!(@bin $m, BitOr, bitor, $or);

        impl core::ops::Neg for $t {
            type Output = $t;
            #[inline(always)]
            fn neg(self) -> $t {
                // SAFETY: the backend's instructions are available (see above).
                $t(unsafe { ($neg)(self.0) })
            }
        }
        impl core::ops::Not for $m {
            type Output = $m;
            #[inline(always)]
            fn not(self) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($not)(self.0) })
            }
        }
        impl $crate::simd::lanes::Mask for $m {}

        impl $crate::simd::lanes::Lanes for $t {
            type Elem = $elem;
            type Mask = $m;
            const LANES: usize = $n;

            #[inline(always)]
            fn splat(x: $elem) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($splat)(x) })
            }
            #[inline(always)]
            fn from_fn(f: impl FnMut(usize) -> $elem) -> $t {
                let a: [$elem; $n] = core::array::from_fn(f);
                // SAFETY: `a` holds exactly one vector's worth of values; instructions as above.
                $t(unsafe { ($load)(a.as_ptr()) })
            }
            #[inline(always)]
            fn lane(self, i: usize) -> $elem {
                let mut a = [0.0; $n];
                // SAFETY: `a` has room for exactly one vector; instructions as above.
                unsafe { ($store)(a.as_mut_ptr(), self.0) };
                a[i % $n]
            }
            #[inline(always)]
            fn mul_add(self, b: $t, c: $t) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($fma)(self.0, b.0, c.0) })
            }
            #[inline(always)]
            fn sqrt(self) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($sqrt)(self.0) })
            }
            #[inline(always)]
            fn abs(self) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($abs)(self.0) })
            }
            #[inline(always)]
            fn min(self, o: $t) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($min)(self.0, o.0) })
            }
            #[inline(always)]
            fn max(self, o: $t) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($max)(self.0, o.0) })
            }
            #[inline(always)]
            fn lt(self, o: $t) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($lt)(self.0, o.0) })
            }
            #[inline(always)]
            fn le(self, o: $t) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($le)(self.0, o.0) })
            }
            #[inline(always)]
            fn eq(self, o: $t) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($eq)(self.0, o.0) })
            }
            #[inline(always)]
            fn sign_negative(self) -> $m {
                // SAFETY: the backend's instructions are available.
                $m(unsafe { ($sign)(self.0) })
            }
            #[inline(always)]
            fn select(m: $m, a: $t, b: $t) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($select)(m.0, a.0, b.0) })
            }
            #[inline(always)]
            fn any(m: $m) -> bool {
                // SAFETY: the backend's instructions are available.
                unsafe { ($any)(m.0) }
            }
            #[inline(always)]
            fn bitmask(m: $m) -> u32 {
                // SAFETY: the backend's instructions are available.
                unsafe { ($bits)(m.0) }
            }
            #[inline(always)]
            fn shl_bits(self, n: u32) -> $t {
                // SAFETY: the backend's instructions are available.
                $t(unsafe { ($shl)(self.0, n) })
            }
            #[inline(always)]
            fn sin_cos(self) -> ($t, $t) {
                $crate::simd::vmath::sin_cos(self)
            }
            #[inline(always)]
            fn sin_cos_3(x: [$t; 3]) -> ([($t, $t); 3], bool) {
                $crate::simd::vmath::sin_cos_3(x)
            }
            #[inline(always)]
            fn atan2(self, x: $t) -> $t {
                $crate::simd::vmath::atan2(self, x)
            }
            $($extra)*
        }
    };
    (@bin $t:ident, $tr:ident, $f:ident, $op:expr) => {
        impl core::ops::$tr for $t {
            type Output = $t;
            #[inline(always)]
            fn $f(self, o: $t) -> $t {
                // SAFETY: the backend's instructions are available (see `simd_lanes!`).
                $t(unsafe { ($op)(self.0, o.0) })
            }
        }
    };
}
#[allow(unused_imports)]
pub(crate) use simd_lanes;
