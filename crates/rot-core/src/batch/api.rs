//! Batch kernels of this precision: slice in, slice out, in SIMD lanes.
//!
//! This file is compiled once per precision (see `lib.rs`); the module documentation of
//! [`crate::batch`] describes the layouts, backends and accuracy. The free functions run on
//! [`Backend::best`]; [`Batch`] runs the same kernels on a chosen backend.

use super::kernels::arc::{align, arc_poly, nlerp_lanes};
use super::kernels::euler::{euler_from_quat, layout_of, quat_from_half_angles_checked, Layout};
use super::kernels::matrix::{quat_of_rows, rows_of_quat};
use super::kernels::quat::non_canonical;
use super::kernels::quat::{normalize_lanes, quat_mul_lanes, rotate_lanes};
use super::kernels::rotvec::{
    axis_angle_lanes, exp_pure_lanes, ln_unit_lanes, quat_from_axis_angle_lanes,
};
use super::{Mat3, Quat, Real, Rotation, Vec3};
pub use crate::simd::Backend;
use crate::simd::Lanes;
use crate::simd::{map1, map2, run, Flags, Kernel, Rec1, Rec2};
use crate::{Convention, Error};

mod sealed {
    pub trait Sealed<const K: usize> {}
}

/// Element types of slices that hold records of `K` values: `K` = 4 for quaternions
/// `[x, y, z, w]`, 3 for vectors and Euler angles, 9 for 3x3 matrices, 2 for `[sin, cos]`
/// pairs, 1 for scalars.
///
/// Implemented for the flat scalar type (`K` values per record, e.g. a `Float32Array`), for
/// arrays `[Real; K]`, and for glam's `Quat` and [`Rotation`] (4), `Vec3` (3), `Mat3` and
/// `[[Real; 3]; 3]` (9). Matrices are row-major (`[[Real; 3]; 3]` is an array of rows),
/// except glam's `Mat3`, whose memory is column-major and which is read and written as such.
/// Sealed: the kernels rely on each type being exactly `FLOATS` values without padding.
pub trait Records<const K: usize>: sealed::Sealed<K> + Copy {
    /// How many scalars one element holds (`K`, or 1 for the flat scalar type).
    const FLOATS: usize;
    /// The 9 values of a matrix element are in column-major order (glam's `Mat3`).
    const COL_MAJOR: bool = false;
}

macro_rules! records {
    ($k:literal: $($t:ty => $floats:expr $(, col $col:expr)?;)*) => {
        $(
            impl sealed::Sealed<$k> for $t {}
            impl Records<$k> for $t {
                const FLOATS: usize = $floats;
                $(const COL_MAJOR: bool = $col;)?
            }
            const _: () = assert!(
                core::mem::size_of::<$t>() == $floats * core::mem::size_of::<Real>()
            );
        )*
    };
}
records!(4: Real => 1; [Real; 4] => 4; Quat => 4; Rotation => 4;);
records!(1: Real => 1;);
records!(2: Real => 1; [Real; 2] => 2;);
records!(3: Real => 1; [Real; 3] => 3; Vec3 => 3;);
records!(9: Real => 1; [Real; 9] => 9; [[Real; 3]; 3] => 9; Mat3 => 9, col true;);

/// The values of `s` as one flat slice.
#[inline(always)]
fn flat<const K: usize, T: Records<K>>(s: &[T]) -> &[Real] {
    // SAFETY: every `Records` type is `FLOATS` consecutive `Real`s without padding (asserted
    // above for the size; they are `Real`, arrays of it, or glam's `repr(C)`/SIMD structs of
    // it), so the memory of `s` is `s.len() · FLOATS` initialised `Real`s, aligned for `Real`.
    unsafe { core::slice::from_raw_parts(s.as_ptr().cast::<Real>(), s.len() * T::FLOATS) }
}

/// The values of `s` as one flat mutable slice.
#[inline(always)]
fn flat_mut<const K: usize, T: Records<K>>(s: &mut [T]) -> &mut [Real] {
    // SAFETY: as in `flat`; moreover every bit pattern of the `Real`s is a valid value of each
    // `Records` type (plain floats; `Rotation`'s unit length is not a safety invariant), so
    // writing any `Real`s leaves valid elements.
    unsafe { core::slice::from_raw_parts_mut(s.as_mut_ptr().cast::<Real>(), s.len() * T::FLOATS) }
}

/// How many records of `K` values `s` holds, or the mismatch.
#[inline]
pub(crate) fn records<const K: usize, T: Records<K>>(s: &[T]) -> Result<usize, Error> {
    let values = s.len() * T::FLOATS;
    if values.is_multiple_of(K) {
        Ok(values / K)
    } else {
        Err(Error::LengthMismatch {
            expected: s.len() - (values % K) / T::FLOATS.max(1),
            found: s.len(),
        })
    }
}

/// `Ok` if `s` holds exactly `n` records of `K` values (length in `s`'s own elements).
#[inline]
pub(crate) fn expect<const K: usize, T: Records<K>>(s: &[T], n: usize) -> Result<(), Error> {
    let expected = n * K / T::FLOATS;
    if s.len() == expected {
        Ok(())
    } else {
        Err(Error::LengthMismatch {
            expected,
            found: s.len(),
        })
    }
}

/// The row-major entries from the 9 values of a matrix record, or back (the same permutation).
#[inline(always)]
pub(crate) fn transpose_if<L: Copy>(col_major: bool, m: [L; 9]) -> [L; 9] {
    if col_major {
        [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]
    } else {
        m
    }
}

const IDENTITY: [Real; 4] = [0.0, 0.0, 0.0, 1.0];
const IDENTITY9: [Real; 9] = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
const ZERO3: [Real; 3] = [0.0; 3];

/// Defines a kernel: a struct of the borrowed inputs and outputs, and its generic body.
macro_rules! kernel {
    ($name:ident { $($f:ident: $t:ty),* $(,)? } -> $out:ty, |$k:ident, $L:ident| $body:block) => {
        struct $name<'a> {
            $($f: $t,)*
            _life: core::marker::PhantomData<&'a ()>,
        }
        impl Kernel<Real> for $name<'_> {
            type Output = $out;
            #[inline(always)]
            fn run<$L: Lanes<Elem = Real>>(self) -> $out {
                let $k = self;
                $body
            }
        }
    };
}

/// Defines the work on one vector of records of a one-input kernel ([`Rec1`]).
macro_rules! rec1 {
    ($name:ident { $($f:ident: $t:ty),* $(,)? }: $ki:literal -> $ko:literal,
     |$s:ident, $L:ident, $x:pat_param| $body:expr) => {
        #[derive(Clone, Copy)]
        struct $name {
            $($f: $t,)*
        }
        impl Rec1<Real, $ki, $ko> for $name {
            #[inline(always)]
            fn call<$L: Lanes<Elem = Real>>(&self, $x: [$L; $ki]) -> ([$L; $ko], u32) {
                #[allow(unused_variables)]
                let $s = self;
                $body
            }
        }
    };
}

/// Defines the work on one vector of records of a two-input kernel ([`Rec2`]).
macro_rules! rec2 {
    ($name:ident { $($f:ident: $t:ty),* $(,)? }: $ka:literal, $kb:literal -> $ko:literal,
     |$s:ident, $L:ident, $a:pat_param, $b:pat_param| $body:expr) => {
        #[derive(Clone, Copy)]
        struct $name {
            $($f: $t,)*
        }
        impl Rec2<Real, $ka, $kb, $ko> for $name {
            #[inline(always)]
            fn call<$L: Lanes<Elem = Real>>(&self, $a: [$L; $ka], $b: [$L; $kb]) -> [$L; $ko] {
                #[allow(unused_variables)]
                let $s = self;
                $body
            }
        }
    };
}

rec1!(QuatToMat3Rec { col: bool }: 4 -> 9, |s, L, q| (transpose_if(s.col, rows_of_quat(q)), 0));
kernel!(QuatToMat3 { q: &'a [Real], m: &'a mut [Real], col: bool } -> (), |k, L| {
    let f = QuatToMat3Rec { col: k.col };
    map1::<L, 4, 9>(k.q, k.m, IDENTITY, &mut Flags::new(None), &f);
});

rec1!(Mat3ToQuatRec { col: bool }: 9 -> 4, |s, L, m| (quat_of_rows(transpose_if(s.col, m)), 0));
kernel!(Mat3ToQuat { m: &'a [Real], q: &'a mut [Real], col: bool } -> (), |k, L| {
    let f = Mat3ToQuatRec { col: k.col };
    map1::<L, 9, 4>(k.m, k.q, IDENTITY9, &mut Flags::new(None), &f);
});

// Flags: the records whose angles are all finite (a whole vector's, or none).
rec1!(EulerToQuatRec { l: Layout, scale: Real }: 3 -> 4, |s, L, e| {
    let h = L::splat(s.scale);
    let (q, finite) = quat_from_half_angles_checked(s.l, [e[0] * h, e[1] * h, e[2] * h]);
    (q, if finite { u32::MAX } else { 0 })
});
// Returns whether every angle is finite.
kernel!(EulerToQuat { l: Layout, e: &'a [Real], q: &'a mut [Real], scale: Real } -> bool, |k, L| {
    let f = EulerToQuatRec { l: k.l, scale: k.scale };
    let mut flags = Flags::new(None);
    map1::<L, 3, 4>(k.e, k.q, ZERO3, &mut flags, &f);
    flags.count == k.e.len() / 3
});

rec1!(QuatToEulerRec { l: Layout, scale: Real }: 4 -> 3, |s, L, q| {
    let (a, lock) = scaled_euler_from_quat(s.l, q, s.scale);
    (a, L::bitmask(lock))
});

/// The Euler angles of the quaternion lanes `q` (radians times `scale`) and the gimbal-lock
/// mask: the work of [`Batch::quat_to_euler`]'s kernel and of `fused::quat_to_euler`'s.
#[inline(always)]
pub(crate) fn scaled_euler_from_quat<L: Lanes<Elem = Real>>(
    l: Layout,
    q: [L; 4],
    scale: Real,
) -> ([L; 3], L::Mask) {
    let (a, lock) = euler_from_quat(l, q);
    let k = L::splat(scale);
    ([a[0] * k, a[1] * k, a[2] * k], lock)
}
kernel!(QuatToEuler {
    l: Layout, q: &'a [Real], e: &'a mut [Real], flags: Option<&'a mut [bool]>, scale: Real
} -> usize, |k, L| {
    let mut flags = Flags::new(k.flags);
    let f = QuatToEulerRec { l: k.l, scale: k.scale };
    map1::<L, 4, 3>(k.q, k.e, IDENTITY, &mut flags, &f);
    flags.count
});

rec2!(QuatMulRec {}: 4, 4 -> 4, |s, L, a, b| quat_mul_lanes(a, b));
kernel!(QuatMul { a: &'a [Real], b: &'a [Real], out: &'a mut [Real] } -> (), |k, L| {
    map2::<L, 4, 4, 4>(k.a, k.b, k.out, (IDENTITY, IDENTITY), &QuatMulRec {});
});

rec1!(QuatMulOneRec { one: [Real; 4], one_left: bool }: 4 -> 4, |s, L, b| {
    let one = [L::splat(s.one[0]), L::splat(s.one[1]), L::splat(s.one[2]), L::splat(s.one[3])];
    let p = if s.one_left { quat_mul_lanes(one, b) } else { quat_mul_lanes(b, one) };
    (p, 0)
});
kernel!(QuatMulOne { one: [Real; 4], one_left: bool, b: &'a [Real], out: &'a mut [Real] }
    -> (), |k, L| {
    let f = QuatMulOneRec { one: k.one, one_left: k.one_left };
    map1::<L, 4, 4>(k.b, k.out, IDENTITY, &mut Flags::new(None), &f);
});

rec2!(RotateRec {}: 4, 3 -> 3, |s, L, q, v| rotate_lanes(q, v));
kernel!(Rotate { q: &'a [Real], v: &'a [Real], out: &'a mut [Real] } -> (), |k, L| {
    map2::<L, 4, 3, 3>(k.q, k.v, k.out, (IDENTITY, ZERO3), &RotateRec {});
});

rec1!(RotateOneRec { rows: [Real; 9] }: 3 -> 3, |s, L, v| {
    let m = |i: usize| L::splat(s.rows[i]);
    let [x, y, z] = v;
    let row = |r: usize| m(3 * r).mul_add(x, m(3 * r + 1).mul_add(y, m(3 * r + 2) * z));
    ([row(0), row(1), row(2)], 0)
});
kernel!(RotateOne { rows: [Real; 9], v: &'a [Real], out: &'a mut [Real] } -> (), |k, L| {
    let f = RotateOneRec { rows: k.rows };
    map1::<L, 3, 3>(k.v, k.out, ZERO3, &mut Flags::new(None), &f);
});

rec2!(SlerpRec { t: Real }: 4, 4 -> 4, |s, L, a, b| {
    arc_poly(a, align(a, b), L::splat(s.t))
});
kernel!(Slerp { a: &'a [Real], b: &'a [Real], t: Real, out: &'a mut [Real] } -> (), |k, L| {
    map2::<L, 4, 4, 4>(k.a, k.b, k.out, (IDENTITY, IDENTITY), &SlerpRec { t: k.t });
});

rec1!(SlerpManyTRec { a: [Real; 4], b: [Real; 4] }: 1 -> 4, |s, L, t| {
    let a = [L::splat(s.a[0]), L::splat(s.a[1]), L::splat(s.a[2]), L::splat(s.a[3])];
    let b = [L::splat(s.b[0]), L::splat(s.b[1]), L::splat(s.b[2]), L::splat(s.b[3])];
    (arc_poly(a, align(a, b), t[0]), 0)
});
kernel!(SlerpManyT { a: [Real; 4], b: [Real; 4], t: &'a [Real], out: &'a mut [Real] }
    -> (), |k, L| {
    let f = SlerpManyTRec { a: k.a, b: k.b };
    map1::<L, 1, 4>(k.t, k.out, [0.0], &mut Flags::new(None), &f);
});

rec2!(NlerpRec { t: Real }: 4, 4 -> 4, |s, L, a, b| {
    let (u, degenerate) = nlerp_lanes(a, align(a, b), L::splat(s.t));
    [
        L::select(degenerate, a[0], u[0]),
        L::select(degenerate, a[1], u[1]),
        L::select(degenerate, a[2], u[2]),
        L::select(degenerate, a[3], u[3]),
    ]
});
kernel!(Nlerp { a: &'a [Real], b: &'a [Real], t: Real, out: &'a mut [Real] } -> (), |k, L| {
    map2::<L, 4, 4, 4>(k.a, k.b, k.out, (IDENTITY, IDENTITY), &NlerpRec { t: k.t });
});

rec1!(RotvecToQuatRec {}: 3 -> 4, |s, L, v| {
    let half = L::splat(0.5);
    (exp_pure_lanes([v[0] * half, v[1] * half, v[2] * half]), 0)
});
kernel!(RotvecToQuat { v: &'a [Real], q: &'a mut [Real] } -> (), |k, L| {
    map1::<L, 3, 4>(k.v, k.q, ZERO3, &mut Flags::new(None), &RotvecToQuatRec {});
});

rec1!(QuatToRotvecRec {}: 4 -> 3, |s, L, q| {
    let flip = non_canonical(q);
    let two = L::splat(2.0);
    let h = ln_unit_lanes([q[0].neg_if(flip), q[1].neg_if(flip), q[2].neg_if(flip), q[3].neg_if(flip)]);
    ([h[0] * two, h[1] * two, h[2] * two], 0)
});
kernel!(QuatToRotvec { q: &'a [Real], v: &'a mut [Real] } -> (), |k, L| {
    map1::<L, 4, 3>(k.q, k.v, IDENTITY, &mut Flags::new(None), &QuatToRotvecRec {});
});

rec2!(AxisAngleToQuatRec {}: 3, 1 -> 4, |s, L, axis, angle| {
    quat_from_axis_angle_lanes(axis, angle[0])
});
kernel!(AxisAngleToQuat { axes: &'a [Real], angles: &'a [Real], q: &'a mut [Real] } -> (), |k, L| {
    let pad = ([1.0, 0.0, 0.0], [0.0]);
    map2::<L, 3, 1, 4>(k.axes, k.angles, k.q, pad, &AxisAngleToQuatRec {});
});

rec1!(QuatToAxisAngleRec {}: 4 -> 4, |s, L, q| (axis_angle_lanes(q), 0));
kernel!(QuatToAxisAngle { q: &'a [Real], out: &'a mut [Real] } -> (), |k, L| {
    map1::<L, 4, 4>(k.q, k.out, IDENTITY, &mut Flags::new(None), &QuatToAxisAngleRec {});
});

rec1!(SinCosRec {}: 1 -> 2, |s, L, x| {
    let (sin, cos) = x[0].sin_cos();
    ([sin, cos], 0)
});
kernel!(SinCos { x: &'a [Real], out: &'a mut [Real] } -> (), |k, L| {
    map1::<L, 1, 2>(k.x, k.out, [0.0], &mut Flags::new(None), &SinCosRec {});
});

rec2!(Atan2Rec {}: 1, 1 -> 1, |s, L, y, x| [y[0].atan2(x[0])]);
kernel!(Atan2 { y: &'a [Real], x: &'a [Real], out: &'a mut [Real] } -> (), |k, L| {
    map2::<L, 1, 1, 1>(k.y, k.x, k.out, ([0.0], [1.0]), &Atan2Rec {});
});

rec1!(NormalizeRec {}: 4 -> 4, |s, L, q| {
    let (u, bad) = normalize_lanes(q);
    (u, L::bitmask(bad))
});
kernel!(Normalize { q: &'a [Real], out: &'a mut [Real] } -> usize, |k, L| {
    let mut flags = Flags::new(None);
    map1::<L, 4, 4>(k.q, k.out, IDENTITY, &mut flags, &NormalizeRec {});
    flags.count
});

/// Runs the batch kernels on one [`Backend`].
///
/// The free functions of this module are `Batch::best()`'s methods.
///
/// ```
/// use rot_core::batch::{Backend, Batch};
/// for backend in Backend::available() {
///     let b = Batch::with_backend(backend).unwrap();
///     let mut m = [[0.0f32; 9]];
///     b.quat_to_mat3(&[rot_core::glam::Quat::IDENTITY], &mut m).unwrap();
///     assert_eq!(m[0], [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
/// }
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Batch {
    backend: Backend,
}

impl Default for Batch {
    /// [`Batch::best`].
    fn default() -> Batch {
        Batch::best()
    }
}

impl Batch {
    /// On the fastest backend available ([`Backend::best`]).
    #[must_use]
    pub fn best() -> Batch {
        Batch {
            backend: Backend::best(),
        }
    }

    /// On `backend`, or `None` if it is not available here.
    #[must_use]
    pub fn with_backend(backend: Backend) -> Option<Batch> {
        backend.is_available().then_some(Batch { backend })
    }

    /// The backend it runs on.
    #[must_use]
    pub fn backend(self) -> Backend {
        self.backend
    }

    /// The rotation matrices of unit quaternions (as [`Rotation::to_matrix`]), row-major
    /// (`Mat3` elements: glam's column-major).
    ///
    /// Assumes unit quaternions (within a few ulp, as a [`Rotation`] stores them; use
    /// [`Batch::normalize`] first otherwise); garbage in, garbage out, never a panic.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one matrix per quaternion.
    pub fn quat_to_mat3<Q: Records<4>, M: Records<9>>(
        self,
        q: &[Q],
        out: &mut [M],
    ) -> Result<(), Error> {
        self.quat_to_mat3_order(q, out, M::COL_MAJOR)
    }

    /// As [`Batch::quat_to_mat3`], writing each matrix column-major (as WebGL, glam and
    /// gl-matrix store them).
    ///
    /// # Errors
    /// As [`Batch::quat_to_mat3`].
    pub fn quat_to_mat3_colmajor<Q: Records<4>, M: Records<9>>(
        self,
        q: &[Q],
        out: &mut [M],
    ) -> Result<(), Error> {
        self.quat_to_mat3_order(q, out, true)
    }

    fn quat_to_mat3_order<Q: Records<4>, M: Records<9>>(
        self,
        q: &[Q],
        out: &mut [M],
        col: bool,
    ) -> Result<(), Error> {
        let n = records(q)?;
        expect(out, n)?;
        let (q, m) = (flat(q), flat_mut(out));
        run(
            self.backend,
            QuatToMat3 {
                q,
                m,
                col,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// The quaternions (`w ≥ 0`) of rotation matrices, row-major (`Mat3` elements: glam's
    /// column-major), by the largest-pivot method as [`Rotation::from_matrix_unchecked`].
    ///
    /// No checks: a matrix that is not a rotation gives a meaningless (unit) quaternion; use
    /// [`Rotation::from_matrix`] per element to validate input.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one quaternion per matrix.
    pub fn mat3_to_quat<M: Records<9>, Q: Records<4>>(
        self,
        m: &[M],
        out: &mut [Q],
    ) -> Result<(), Error> {
        self.mat3_to_quat_order(m, out, M::COL_MAJOR)
    }

    /// As [`Batch::mat3_to_quat`], reading each matrix column-major.
    ///
    /// # Errors
    /// As [`Batch::mat3_to_quat`].
    pub fn mat3_colmajor_to_quat<M: Records<9>, Q: Records<4>>(
        self,
        m: &[M],
        out: &mut [Q],
    ) -> Result<(), Error> {
        self.mat3_to_quat_order(m, out, true)
    }

    fn mat3_to_quat_order<M: Records<9>, Q: Records<4>>(
        self,
        m: &[M],
        out: &mut [Q],
        col: bool,
    ) -> Result<(), Error> {
        let n = records(m)?;
        expect(out, n)?;
        let (m, q) = (flat(m), flat_mut(out));
        run(
            self.backend,
            Mat3ToQuat {
                m,
                q,
                col,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// The quaternions of Euler angles (radians, in the order the axes are named), as
    /// [`Rotation::from_euler_unchecked`]: any of the 24 conventions.
    ///
    /// Non-finite angles give non-finite quaternions (no check, no panic).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one quaternion per triple of angles.
    pub fn euler_to_quat<E: Records<3>, Q: Records<4>>(
        self,
        convention: Convention,
        angles: &[E],
        out: &mut [Q],
    ) -> Result<(), Error> {
        self.euler_to_quat_scaled(convention, angles, out, 0.5)
    }

    /// As [`Batch::euler_to_quat`], angles in degrees.
    ///
    /// # Errors
    /// As [`Batch::euler_to_quat`].
    pub fn euler_degrees_to_quat<E: Records<3>, Q: Records<4>>(
        self,
        convention: Convention,
        angles: &[E],
        out: &mut [Q],
    ) -> Result<(), Error> {
        self.euler_to_quat_scaled(convention, angles, out, HALF_RAD_PER_DEG)
    }

    fn euler_to_quat_scaled<E: Records<3>, Q: Records<4>>(
        self,
        convention: Convention,
        angles: &[E],
        out: &mut [Q],
        scale: Real,
    ) -> Result<(), Error> {
        let n = records(angles)?;
        expect(out, n)?;
        euler_to_quat_finite(self.backend, convention, flat(angles), flat_mut(out), scale);
        Ok(())
    }

    /// The canonical Euler angles (radians) of quaternions in `convention`, as
    /// [`Rotation::to_euler`] (Bernardes & Viollet, the same gimbal-lock rule: at lock the
    /// third angle is 0). Returns how many were gimbal-locked.
    ///
    /// Scale-invariant: non-unit quaternions get the angles of their direction.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one triple per quaternion.
    pub fn quat_to_euler<Q: Records<4>, E: Records<3>>(
        self,
        convention: Convention,
        q: &[Q],
        out: &mut [E],
    ) -> Result<usize, Error> {
        self.quat_to_euler_scaled(convention, q, out, None, 1.0)
    }

    /// As [`Batch::quat_to_euler`], also setting `gimbal_lock[i]` for each locked rotation.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one triple and `gimbal_lock` one flag per
    /// quaternion.
    pub fn quat_to_euler_with_flags<Q: Records<4>, E: Records<3>>(
        self,
        convention: Convention,
        q: &[Q],
        out: &mut [E],
        gimbal_lock: &mut [bool],
    ) -> Result<usize, Error> {
        let n = records(q)?;
        if gimbal_lock.len() != n {
            return Err(Error::LengthMismatch {
                expected: n,
                found: gimbal_lock.len(),
            });
        }
        self.quat_to_euler_scaled(convention, q, out, Some(gimbal_lock), 1.0)
    }

    /// As [`Batch::quat_to_euler`], angles in degrees.
    ///
    /// # Errors
    /// As [`Batch::quat_to_euler`].
    pub fn quat_to_euler_degrees<Q: Records<4>, E: Records<3>>(
        self,
        convention: Convention,
        q: &[Q],
        out: &mut [E],
    ) -> Result<usize, Error> {
        self.quat_to_euler_scaled(convention, q, out, None, DEG_PER_RAD)
    }

    fn quat_to_euler_scaled<Q: Records<4>, E: Records<3>>(
        self,
        convention: Convention,
        q: &[Q],
        out: &mut [E],
        flags: Option<&mut [bool]>,
        scale: Real,
    ) -> Result<usize, Error> {
        let n = records(q)?;
        expect(out, n)?;
        let (q, e) = (flat(q), flat_mut(out));
        let l = layout_of(convention);
        Ok(run(
            self.backend,
            QuatToEuler {
                l,
                q,
                e,
                flags,
                scale,
                _life: Default::default(),
            },
        ))
    }

    /// Pairwise quaternion products `out[i] = a[i] · b[i]` (`b[i]` applied first).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices hold as many quaternions.
    pub fn quat_mul<A: Records<4>, B: Records<4>, Q: Records<4>>(
        self,
        a: &[A],
        b: &[B],
        out: &mut [Q],
    ) -> Result<(), Error> {
        let n = records(a)?;
        expect(b, n)?;
        expect(out, n)?;
        let (a, b, out) = (flat(a), flat(b), flat_mut(out));
        run(
            self.backend,
            QuatMul {
                a,
                b,
                out,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// One quaternion times many: `out[i] = a · b[i]`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds as many quaternions as `b`.
    pub fn quat_mul_one_many<B: Records<4>, Q: Records<4>>(
        self,
        a: Quat,
        b: &[B],
        out: &mut [Q],
    ) -> Result<(), Error> {
        self.quat_mul_one(a, true, b, out)
    }

    /// Many quaternions times one: `out[i] = a[i] · b`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds as many quaternions as `a`.
    pub fn quat_mul_many_one<A: Records<4>, Q: Records<4>>(
        self,
        a: &[A],
        b: Quat,
        out: &mut [Q],
    ) -> Result<(), Error> {
        self.quat_mul_one(b, false, a, out)
    }

    fn quat_mul_one<B: Records<4>, Q: Records<4>>(
        self,
        one: Quat,
        one_left: bool,
        b: &[B],
        out: &mut [Q],
    ) -> Result<(), Error> {
        let n = records(b)?;
        expect(out, n)?;
        let (b, out) = (flat(b), flat_mut(out));
        let one = one.to_array();
        run(
            self.backend,
            QuatMulOne {
                one,
                one_left,
                b,
                out,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// Rotates vectors pairwise: `out[i] = q[i] v[i] q[i]*` (unit quaternions assumed).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices hold as many records.
    pub fn rotate<Q: Records<4>, V: Records<3>, W: Records<3>>(
        self,
        q: &[Q],
        v: &[V],
        out: &mut [W],
    ) -> Result<(), Error> {
        let n = records(q)?;
        expect(v, n)?;
        expect(out, n)?;
        let (q, v, out) = (flat(q), flat(v), flat_mut(out));
        run(
            self.backend,
            Rotate {
                q,
                v,
                out,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// Rotates many vectors by one rotation: `out[i] = R v[i]` (through its matrix).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds as many vectors as `v`.
    pub fn rotate_one<V: Records<3>, W: Records<3>>(
        self,
        r: Rotation,
        v: &[V],
        out: &mut [W],
    ) -> Result<(), Error> {
        let n = records(v)?;
        expect(out, n)?;
        let (v, out) = (flat(v), flat_mut(out));
        let rows = rows_of_quat::<Real>(r.to_quat().to_array());
        run(
            self.backend,
            RotateOne {
                rows,
                v,
                out,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// Pairwise slerp at one `t`, as [`Rotation::slerp`] (the short way; Eberly's polynomial
    /// for `t` in `[0, 1]`, trigonometry per element outside it). Unit quaternions assumed.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices hold as many quaternions.
    pub fn slerp<A: Records<4>, B: Records<4>, Q: Records<4>>(
        self,
        a: &[A],
        b: &[B],
        t: Real,
        out: &mut [Q],
    ) -> Result<(), Error> {
        let n = records(a)?;
        expect(b, n)?;
        expect(out, n)?;
        let (a, b, out) = (flat(a), flat(b), flat_mut(out));
        if (0.0..=1.0).contains(&t) {
            run(
                self.backend,
                Slerp {
                    a,
                    b,
                    t,
                    out,
                    _life: Default::default(),
                },
            );
        } else {
            let pairs = a.chunks_exact(4).zip(b.chunks_exact(4));
            for ((a, b), o) in pairs.zip(out.chunks_exact_mut(4)) {
                let r = |c: &[Real]| Rotation::from_quat_unchecked(Quat::from_slice(c));
                o.copy_from_slice(&r(a).slerp(r(b), t).to_xyzw());
            }
        }
        Ok(())
    }

    /// One pair at many `t`: `out[i] = a.slerp(b, t[i])`, as [`Rotation::slerp`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one quaternion per `t`.
    pub fn slerp_many_t<Q: Records<4>>(
        self,
        a: Rotation,
        b: Rotation,
        t: &[Real],
        out: &mut [Q],
    ) -> Result<(), Error> {
        expect(out, t.len())?;
        let out = flat_mut(out);
        let (qa, qb) = (a.to_xyzw(), b.to_xyzw());
        run(
            self.backend,
            SlerpManyT {
                a: qa,
                b: qb,
                t,
                out,
                _life: Default::default(),
            },
        );
        // Outside [0, 1] (and NaN): the per-element trigonometric path.
        for (t, o) in t.iter().zip(out.chunks_exact_mut(4)) {
            if !(0.0..=1.0).contains(t) {
                o.copy_from_slice(&a.slerp(b, *t).to_xyzw());
            }
        }
        Ok(())
    }

    /// Pairwise normalised linear interpolation at one `t`, as [`Rotation::nlerp`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices hold as many quaternions.
    pub fn nlerp<A: Records<4>, B: Records<4>, Q: Records<4>>(
        self,
        a: &[A],
        b: &[B],
        t: Real,
        out: &mut [Q],
    ) -> Result<(), Error> {
        let n = records(a)?;
        expect(b, n)?;
        expect(out, n)?;
        let (a, b, out) = (flat(a), flat(b), flat_mut(out));
        if t.is_finite() {
            run(
                self.backend,
                Nlerp {
                    a,
                    b,
                    t,
                    out,
                    _life: Default::default(),
                },
            );
        } else {
            out.copy_from_slice(a);
        }
        Ok(())
    }

    /// The quaternions of rotation vectors (radians), as [`Rotation::from_rotvec_unchecked`]
    /// (Grassia's series for tiny angles).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one quaternion per vector.
    pub fn rotvec_to_quat<V: Records<3>, Q: Records<4>>(
        self,
        v: &[V],
        out: &mut [Q],
    ) -> Result<(), Error> {
        let n = records(v)?;
        expect(out, n)?;
        let (v, q) = (flat(v), flat_mut(out));
        run(
            self.backend,
            RotvecToQuat {
                v,
                q,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// The rotation vectors (`|v| ≤ π`) of unit quaternions, as [`Rotation::to_rotvec`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one vector per quaternion.
    pub fn quat_to_rotvec<Q: Records<4>, V: Records<3>>(
        self,
        q: &[Q],
        out: &mut [V],
    ) -> Result<(), Error> {
        let n = records(q)?;
        expect(out, n)?;
        let (q, v) = (flat(q), flat_mut(out));
        run(
            self.backend,
            QuatToRotvec {
                q,
                v,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// The quaternions of unit axes and angles (radians), as
    /// [`Rotation::from_axis_angle_unchecked`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the slices hold as many axes, angles and quaternions.
    pub fn axis_angle_to_quat<V: Records<3>, Q: Records<4>>(
        self,
        axes: &[V],
        angles: &[Real],
        out: &mut [Q],
    ) -> Result<(), Error> {
        let n = records(axes)?;
        expect::<1, Real>(angles, n)?;
        expect(out, n)?;
        let (axes, q) = (flat(axes), flat_mut(out));
        run(
            self.backend,
            AxisAngleToQuat {
                axes,
                angles,
                q,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// The unit axes and angles (in `[0, π]`) of unit quaternions, as
    /// [`Rotation::to_axis_angle`] (the identity gives `+x` and 0). `out[i]` is
    /// `[axis_x, axis_y, axis_z, angle]`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one record of 4 per quaternion.
    pub fn quat_to_axis_angle<Q: Records<4>, A: Records<4>>(
        self,
        q: &[Q],
        out: &mut [A],
    ) -> Result<(), Error> {
        let n = records(q)?;
        expect(out, n)?;
        let (q, out) = (flat(q), flat_mut(out));
        run(
            self.backend,
            QuatToAxisAngle {
                q,
                out,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// Quaternions scaled to unit length, as [`Rotation::from_quat`] (robust for huge and
    /// subnormal components; already-unit ones kept bit for bit). Zero and non-finite
    /// quaternions give NaN; returns how many there were.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds as many quaternions as `q`.
    pub fn normalize<Q: Records<4>, P: Records<4>>(
        self,
        q: &[Q],
        out: &mut [P],
    ) -> Result<usize, Error> {
        let n = records(q)?;
        expect(out, n)?;
        let (q, out) = (flat(q), flat_mut(out));
        Ok(run(
            self.backend,
            Normalize {
                q,
                out,
                _life: Default::default(),
            },
        ))
    }
}

impl Batch {
    /// `[sin x, cos x]` of each `x`: the polynomial of the SIMD lanes (scalar backend: the
    /// standard library's, or `libm`'s): within 1 ulp for `|x| ≤ 16` (f32: 2.2 ulp, 5.1e-8
    /// absolute, anywhere); see [`crate::batch`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one pair per `x`.
    pub fn sin_cos<S: Records<2>>(self, x: &[Real], out: &mut [S]) -> Result<(), Error> {
        expect(out, x.len())?;
        let out = flat_mut(out);
        run(
            self.backend,
            SinCos {
                x,
                out,
                _life: Default::default(),
            },
        );
        Ok(())
    }

    /// `atan2(y[i], x[i])` in `[−π, π]`: the polynomial of the SIMD lanes (scalar backend: the
    /// standard library's, or `libm`'s), within 1.42 ulp (f32) / 1 ulp (f64); see
    /// [`crate::batch`]. Infinite
    /// arguments give NaN on the vector backends.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices are equally long.
    pub fn atan2(self, y: &[Real], x: &[Real], out: &mut [Real]) -> Result<(), Error> {
        expect::<1, Real>(x, y.len())?;
        expect::<1, Real>(out, y.len())?;
        run(
            self.backend,
            Atan2 {
                y,
                x,
                out,
                _life: Default::default(),
            },
        );
        Ok(())
    }
}

/// Radians per degree, correctly rounded.
#[allow(clippy::excessive_precision)]
const RAD_PER_DEG: Real = 0.017_453_292_519_943_295_769_236_907_684_886_13;
/// Degrees per radian, correctly rounded.
#[allow(clippy::excessive_precision)]
pub(crate) const DEG_PER_RAD: Real = 57.295_779_513_082_320_876_798_154_814_105_17;

/// Euler → quaternion on flat slices (angles times `scale` are the half angles), and whether
/// every angle is finite: the kernel of [`Batch::euler_to_quat`] and of
/// `fused::euler_to_quat`, whose callers have checked that `q` holds a quaternion per triple.
pub(crate) fn euler_to_quat_finite(
    backend: Backend,
    convention: Convention,
    e: &[Real],
    q: &mut [Real],
    scale: Real,
) -> bool {
    let l = layout_of(convention);
    run(
        backend,
        EulerToQuat {
            l,
            e,
            q,
            scale,
            _life: Default::default(),
        },
    )
}

/// Half of [`RAD_PER_DEG`]: degrees to half angles in radians.
pub(crate) const HALF_RAD_PER_DEG: Real = 0.5 * RAD_PER_DEG;

/// Free functions: the methods of [`Batch::best`].
macro_rules! on_best {
    ($($name:ident[$($g:ident: $b:ident<$k:literal>),*]($($a:ident: $t:ty),*) -> $r:ty;)*) => {
        $(
            #[doc = concat!("[`Batch::", stringify!($name), "`] on the fastest backend.")]
            ///
            /// # Errors
            #[doc = concat!("As [`Batch::", stringify!($name), "`].")]
            #[inline]
            pub fn $name<$($g: $b<$k>),*>($($a: $t),*) -> $r {
                Batch::best().$name($($a),*)
            }
        )*
    };
}

on_best! {
    quat_to_mat3[Q: Records<4>, M: Records<9>](q: &[Q], out: &mut [M]) -> Result<(), Error>;
    quat_to_mat3_colmajor[Q: Records<4>, M: Records<9>](q: &[Q], out: &mut [M])
        -> Result<(), Error>;
    mat3_to_quat[M: Records<9>, Q: Records<4>](m: &[M], out: &mut [Q]) -> Result<(), Error>;
    mat3_colmajor_to_quat[M: Records<9>, Q: Records<4>](m: &[M], out: &mut [Q])
        -> Result<(), Error>;
    euler_to_quat[E: Records<3>, Q: Records<4>](convention: Convention, angles: &[E],
        out: &mut [Q]) -> Result<(), Error>;
    euler_degrees_to_quat[E: Records<3>, Q: Records<4>](convention: Convention, angles: &[E],
        out: &mut [Q]) -> Result<(), Error>;
    quat_to_euler[Q: Records<4>, E: Records<3>](convention: Convention, q: &[Q], out: &mut [E])
        -> Result<usize, Error>;
    quat_to_euler_with_flags[Q: Records<4>, E: Records<3>](convention: Convention, q: &[Q],
        out: &mut [E], gimbal_lock: &mut [bool]) -> Result<usize, Error>;
    quat_to_euler_degrees[Q: Records<4>, E: Records<3>](convention: Convention, q: &[Q],
        out: &mut [E]) -> Result<usize, Error>;
    quat_mul[A: Records<4>, B: Records<4>, Q: Records<4>](a: &[A], b: &[B], out: &mut [Q])
        -> Result<(), Error>;
    quat_mul_one_many[B: Records<4>, Q: Records<4>](a: Quat, b: &[B], out: &mut [Q])
        -> Result<(), Error>;
    quat_mul_many_one[A: Records<4>, Q: Records<4>](a: &[A], b: Quat, out: &mut [Q])
        -> Result<(), Error>;
    rotate[Q: Records<4>, V: Records<3>, W: Records<3>](q: &[Q], v: &[V], out: &mut [W])
        -> Result<(), Error>;
    rotate_one[V: Records<3>, W: Records<3>](r: Rotation, v: &[V], out: &mut [W])
        -> Result<(), Error>;
    slerp[A: Records<4>, B: Records<4>, Q: Records<4>](a: &[A], b: &[B], t: Real,
        out: &mut [Q]) -> Result<(), Error>;
    slerp_many_t[Q: Records<4>](a: Rotation, b: Rotation, t: &[Real], out: &mut [Q])
        -> Result<(), Error>;
    nlerp[A: Records<4>, B: Records<4>, Q: Records<4>](a: &[A], b: &[B], t: Real,
        out: &mut [Q]) -> Result<(), Error>;
    rotvec_to_quat[V: Records<3>, Q: Records<4>](v: &[V], out: &mut [Q]) -> Result<(), Error>;
    quat_to_rotvec[Q: Records<4>, V: Records<3>](q: &[Q], out: &mut [V]) -> Result<(), Error>;
    axis_angle_to_quat[V: Records<3>, Q: Records<4>](axes: &[V], angles: &[Real],
        out: &mut [Q]) -> Result<(), Error>;
    quat_to_axis_angle[Q: Records<4>, A: Records<4>](q: &[Q], out: &mut [A])
        -> Result<(), Error>;
    normalize[Q: Records<4>, P: Records<4>](q: &[Q], out: &mut [P]) -> Result<usize, Error>;
    sin_cos[S: Records<2>](x: &[Real], out: &mut [S]) -> Result<(), Error>;
}

/// [`Batch::atan2`] on the fastest backend.
///
/// # Errors
/// As [`Batch::atan2`].
#[inline]
pub fn atan2(y: &[Real], x: &[Real], out: &mut [Real]) -> Result<(), Error> {
    Batch::best().atan2(y, x, out)
}
