//! The batch operations of this precision, one entry each in the table of [`ops!`]: a
//! method of [`Batch`] and a free function of the same name on [`Batch::best`]. Each
//! operation's work on one vector of records is a [`Rec1`] or [`Rec2`] defined just above the
//! table by [`work1!`] or [`work2!`], from the kernels of `kernels/`; the checked twins of
//! `fused.rs` reuse the same work.
//!
//! To add an operation: define its work, add its entry (doc comment, signature, a body that
//! calls [`Batch::map1`] or [`Batch::map2`]), and, if rot-wasm exports it, its row in
//! rot-wasm's table.

use super::engine::{Batch, CountFlags, NoFlags, Work1, Work2, WriteFlags};
use super::kernels::angle::{DEG_PER_RAD, HALF_RAD_PER_DEG};
use super::kernels::arc::{align, arc_poly, nlerp_lanes};
use super::kernels::euler::{euler_from_quat, layout_of, quat_from_half_angles_checked, Layout};
use super::kernels::matrix::{quat_of_rows, rows_of_quat};
use super::kernels::quat::{non_canonical, normalize_lanes, quat_mul_lanes, rotate_lanes};
use super::kernels::rigid::{affine_point_lanes, compose_lanes, transform_point_lanes};
use super::kernels::rotvec::{
    axis_angle_lanes, exp_pure_lanes, ln_unit_lanes, quat_from_axis_angle_lanes,
};
use super::records::{
    expect, expect_poses, flat, flat_mut, poses, records, same_records, transpose_if, Poses,
    Records,
};
use super::{Quat, Real, RigidTransform, Rotation};
use crate::simd::{Lanes, Rec1, Rec2};
use crate::{Convention, Error};

/// Padding of partial last vectors: the identity quaternion.
const IDENTITY: [Real; 4] = [0.0, 0.0, 0.0, 1.0];
/// Padding: the identity matrix.
const IDENTITY9: [Real; 9] = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
/// Padding: the zero vector.
const ZERO3: [Real; 3] = [0.0; 3];
/// Padding: the identity transform `[x, y, z, qx, qy, qz, qw]`.
const IDENTITY7: [Real; 7] = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
/// How many transforms of a [`RigidTransform`] slice are copied to the stack at a time (a
/// multiple of every backend's lane count, so that only the last run has a partial vector).
const STAGE: usize = 16;

/// Defines the work of a one-input operation on one vector of records ([`Rec1`]): `KI` values
/// in, `KO` values and a bit mask of flags out.
macro_rules! work1 {
    ($name:ident { $($f:ident: $t:ty),* $(,)? }: $ki:literal -> $ko:literal, pad $pad:expr,
     |$s:ident, $L:ident, $x:pat_param| $body:expr) => {
        #[derive(Clone, Copy)]
        pub(crate) struct $name {
            $(pub(crate) $f: $t,)*
        }
        impl Rec1<Real, $ki, $ko> for $name {
            #[inline(always)]
            fn call<$L: Lanes<Elem = Real>>(&self, $x: [$L; $ki]) -> ([$L; $ko], u32) {
                #[allow(unused_variables)]
                let $s = self;
                $body
            }
        }
        impl Work1<$ki, $ko> for $name {
            const PAD: [Real; $ki] = $pad;
        }
    };
}

/// Defines the work of a two-input operation on one vector of records of each ([`Rec2`]).
macro_rules! work2 {
    ($name:ident { $($f:ident: $t:ty),* $(,)? }: $ka:literal, $kb:literal -> $ko:literal,
     pad $pa:expr, $pb:expr,
     |$s:ident, $L:ident, $a:pat_param, $b:pat_param| $body:expr) => {
        #[derive(Clone, Copy)]
        pub(crate) struct $name {
            $(pub(crate) $f: $t,)*
        }
        impl Rec2<Real, $ka, $kb, $ko> for $name {
            #[inline(always)]
            fn call<$L: Lanes<Elem = Real>>(&self, $a: [$L; $ka], $b: [$L; $kb]) -> [$L; $ko] {
                #[allow(unused_variables)]
                let $s = self;
                $body
            }
        }
        impl Work2<$ka, $kb, $ko> for $name {
            const PAD: ([Real; $ka], [Real; $kb]) = ($pa, $pb);
        }
    };
}

/// The table of operations: each entry becomes a method of [`Batch`] and a free function of
/// the same name, with the same documentation, that runs it on [`Batch::best`].
macro_rules! ops {
    ($(
        $(#[$doc:meta])*
        fn $name:ident $([$($g:ident: $b:ident $(<$k:literal>)?),*])?
            ($s:ident $(, $a:ident: $t:ty)*) -> $r:ty $body:block
    )*) => {
        impl Batch {
            $(
                $(#[$doc])*
                pub fn $name $(<$($g: $b $(<$k>)?),*>)? ($s $(, $a: $t)*) -> $r $body
            )*
        }
        $(
            $(#[$doc])*
            ///
            #[doc = concat!("On the fastest backend: [`Batch::", stringify!($name), "`] of [`Batch::best`].")]
            #[inline]
            pub fn $name $(<$($g: $b $(<$k>)?),*>)? ($($a: $t),*) -> $r {
                Batch::best().$name($($a),*)
            }
        )*
    };
}

work1!(QuatToMat3 { col: bool }: 4 -> 9, pad IDENTITY, |s, L, q| (transpose_if(s.col, rows_of_quat(q)), 0));
work1!(Mat3ToQuat { col: bool }: 9 -> 4, pad IDENTITY9, |s, L, m| (quat_of_rows(transpose_if(s.col, m)), 0));
// Flags: the records whose angles are all finite (a whole vector's, or none).
work1!(EulerToQuat { l: Layout, scale: Real }: 3 -> 4, pad ZERO3, |s, L, e| {
    let h = L::splat(s.scale);
    let (q, finite) = quat_from_half_angles_checked(s.l, [e[0] * h, e[1] * h, e[2] * h]);
    (q, if finite { u32::MAX } else { 0 })
});
// Flags: the gimbal-locked records.
work1!(QuatToEuler { l: Layout, scale: Real }: 4 -> 3, pad IDENTITY, |s, L, q| {
    let (a, lock) = euler_from_quat(s.l, q);
    let k = L::splat(s.scale);
    ([a[0] * k, a[1] * k, a[2] * k], L::bitmask(lock))
});
work2!(QuatMul {}: 4, 4 -> 4, pad IDENTITY, IDENTITY, |s, L, a, b| quat_mul_lanes(a, b));
work1!(QuatMulOne { one: [Real; 4], one_left: bool }: 4 -> 4, pad IDENTITY, |s, L, b| {
    let one = s.one.map(L::splat);
    let p = if s.one_left { quat_mul_lanes(one, b) } else { quat_mul_lanes(b, one) };
    (p, 0)
});
work2!(Rotate {}: 4, 3 -> 3, pad IDENTITY, ZERO3, |s, L, q, v| rotate_lanes(q, v));
work1!(RotateOne { rows: [Real; 9] }: 3 -> 3, pad ZERO3, |s, L, v| {
    let m = |i: usize| L::splat(s.rows[i]);
    let [x, y, z] = v;
    let row = |r: usize| m(3 * r).mul_add(x, m(3 * r + 1).mul_add(y, m(3 * r + 2) * z));
    ([row(0), row(1), row(2)], 0)
});
work2!(Slerp { t: Real }: 4, 4 -> 4, pad IDENTITY, IDENTITY, |s, L, a, b| arc_poly(a, align(a, b), L::splat(s.t)));
work1!(SlerpManyT { a: [Real; 4], b: [Real; 4] }: 1 -> 4, pad [0.0], |s, L, t| {
    let (a, b) = (s.a.map(L::splat), s.b.map(L::splat));
    (arc_poly(a, align(a, b), t[0]), 0)
});
work2!(Nlerp { t: Real }: 4, 4 -> 4, pad IDENTITY, IDENTITY, |s, L, a, b| {
    let (u, degenerate) = nlerp_lanes(a, align(a, b), L::splat(s.t));
    [
        L::select(degenerate, a[0], u[0]),
        L::select(degenerate, a[1], u[1]),
        L::select(degenerate, a[2], u[2]),
        L::select(degenerate, a[3], u[3]),
    ]
});
work1!(RotvecToQuat {}: 3 -> 4, pad ZERO3, |s, L, v| {
    let half = L::splat(0.5);
    (exp_pure_lanes([v[0] * half, v[1] * half, v[2] * half]), 0)
});
work1!(QuatToRotvec {}: 4 -> 3, pad IDENTITY, |s, L, q| {
    let flip = non_canonical(q);
    let two = L::splat(2.0);
    let h = ln_unit_lanes(q.map(|c| c.neg_if(flip)));
    ([h[0] * two, h[1] * two, h[2] * two], 0)
});
work2!(AxisAngleToQuat {}: 3, 1 -> 4, pad [1.0, 0.0, 0.0], [0.0], |s, L, axis, angle| {
    quat_from_axis_angle_lanes(axis, angle[0])
});
work1!(QuatToAxisAngle {}: 4 -> 4, pad IDENTITY, |s, L, q| (axis_angle_lanes(q), 0));
work1!(SinCos {}: 1 -> 2, pad [0.0], |s, L, x| {
    let (sin, cos) = x[0].sin_cos();
    ([sin, cos], 0)
});
work2!(Atan2 {}: 1, 1 -> 1, pad [0.0], [1.0], |s, L, y, x| [y[0].atan2(x[0])]);
// Flags: the zero or non-finite quaternions.
work1!(Normalize {}: 4 -> 4, pad IDENTITY, |s, L, q| {
    let (u, bad) = normalize_lanes(q);
    (u, L::bitmask(bad))
});
// Rigid transforms: poses are `[x, y, z, qx, qy, qz, qw]` (see `Poses`).
work2!(TransformPoints {}: 7, 3 -> 3, pad IDENTITY7, ZERO3, |s, L, pose, p| transform_point_lanes(pose, p));
work1!(TransformPointsOne { rows: [Real; 9], t: [Real; 3] }: 3 -> 3, pad ZERO3, |s, L, p| {
    (affine_point_lanes(s.rows.map(L::splat), s.t.map(L::splat), p), 0)
});
work2!(Compose {}: 7, 7 -> 7, pad IDENTITY7, IDENTITY7, |s, L, a, b| compose_lanes(a, b));

ops! {
    /// The rotation matrices of unit quaternions (as [`Rotation::to_matrix`]), row-major
    /// (`Mat3` elements: glam's column-major).
    ///
    /// Assumes unit quaternions (within a few ulp, as a [`Rotation`] stores them; use
    /// [`Batch::normalize`] first otherwise); garbage in, garbage out, never a panic.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one matrix per quaternion.
    fn quat_to_mat3[Q: Records<4>, M: Records<9>](self, q: &[Q], out: &mut [M])
        -> Result<(), Error>
    {
        let work = QuatToMat3 { col: M::COL_MAJOR };
        self.map1(work, q, out, NoFlags).map(drop)
    }

    /// As [`Batch::quat_to_mat3`], writing each matrix column-major (as WebGL, glam and
    /// gl-matrix store them).
    ///
    /// # Errors
    /// As [`Batch::quat_to_mat3`].
    fn quat_to_mat3_colmajor[Q: Records<4>, M: Records<9>](self, q: &[Q], out: &mut [M])
        -> Result<(), Error>
    {
        self.map1(QuatToMat3 { col: true }, q, out, NoFlags).map(drop)
    }

    /// The quaternions (`w ≥ 0`) of rotation matrices, row-major (`Mat3` elements: glam's
    /// column-major), by the largest-pivot method as [`Rotation::from_matrix_unchecked`].
    ///
    /// No checks: a matrix that is not a rotation gives a meaningless (unit) quaternion; use
    /// [`Rotation::from_matrix`] per element to validate input.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one quaternion per matrix.
    fn mat3_to_quat[M: Records<9>, Q: Records<4>](self, m: &[M], out: &mut [Q])
        -> Result<(), Error>
    {
        let work = Mat3ToQuat { col: M::COL_MAJOR };
        self.map1(work, m, out, NoFlags).map(drop)
    }

    /// As [`Batch::mat3_to_quat`], reading each matrix column-major.
    ///
    /// # Errors
    /// As [`Batch::mat3_to_quat`].
    fn mat3_colmajor_to_quat[M: Records<9>, Q: Records<4>](self, m: &[M], out: &mut [Q])
        -> Result<(), Error>
    {
        self.map1(Mat3ToQuat { col: true }, m, out, NoFlags).map(drop)
    }

    /// The quaternions of Euler angles (radians, in the order the axes are named), as
    /// [`Rotation::from_euler_unchecked`]: any of the 24 conventions.
    ///
    /// Non-finite angles give non-finite quaternions (no check, no panic).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one quaternion per triple of angles.
    fn euler_to_quat[E: Records<3>, Q: Records<4>](
        self, convention: Convention, angles: &[E], out: &mut [Q]
    ) -> Result<(), Error> {
        self.euler_to_quat_finite(convention, angles, out, 0.5).map(drop)
    }

    /// As [`Batch::euler_to_quat`], angles in degrees.
    ///
    /// # Errors
    /// As [`Batch::euler_to_quat`].
    fn euler_degrees_to_quat[E: Records<3>, Q: Records<4>](
        self, convention: Convention, angles: &[E], out: &mut [Q]
    ) -> Result<(), Error> {
        self.euler_to_quat_finite(convention, angles, out, HALF_RAD_PER_DEG).map(drop)
    }

    /// The canonical Euler angles (radians) of quaternions in `convention`, as
    /// [`Rotation::to_euler`] (Bernardes & Viollet, the same gimbal-lock rule: at lock the
    /// third angle is 0). Returns how many were gimbal-locked.
    ///
    /// Scale-invariant: non-unit quaternions get the angles of their direction.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one triple per quaternion.
    fn quat_to_euler[Q: Records<4>, E: Records<3>](
        self, convention: Convention, q: &[Q], out: &mut [E]
    ) -> Result<usize, Error> {
        let work = QuatToEuler { l: layout_of(convention), scale: 1.0 };
        self.map1(work, q, out, WriteFlags(None))
    }

    /// As [`Batch::quat_to_euler`], also setting `gimbal_lock[i]` for each locked rotation.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one triple and `gimbal_lock` one flag per
    /// quaternion.
    fn quat_to_euler_with_flags[Q: Records<4>, E: Records<3>](
        self, convention: Convention, q: &[Q], out: &mut [E], gimbal_lock: &mut [bool]
    ) -> Result<usize, Error> {
        let work = QuatToEuler { l: layout_of(convention), scale: 1.0 };
        self.map1(work, q, out, WriteFlags(Some(gimbal_lock)))
    }

    /// As [`Batch::quat_to_euler`], angles in degrees.
    ///
    /// # Errors
    /// As [`Batch::quat_to_euler`].
    fn quat_to_euler_degrees[Q: Records<4>, E: Records<3>](
        self, convention: Convention, q: &[Q], out: &mut [E]
    ) -> Result<usize, Error> {
        let work = QuatToEuler { l: layout_of(convention), scale: DEG_PER_RAD };
        self.map1(work, q, out, WriteFlags(None))
    }

    /// Pairwise quaternion products `out[i] = a[i] · b[i]` (`b[i]` applied first).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices hold as many quaternions.
    fn quat_mul[A: Records<4>, B: Records<4>, Q: Records<4>](
        self, a: &[A], b: &[B], out: &mut [Q]
    ) -> Result<(), Error> {
        self.map2(QuatMul {}, a, b, out)
    }

    /// One quaternion times many: `out[i] = a · b[i]`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds as many quaternions as `b`.
    fn quat_mul_one_many[B: Records<4>, Q: Records<4>](self, a: Quat, b: &[B], out: &mut [Q])
        -> Result<(), Error>
    {
        let work = QuatMulOne { one: a.to_array(), one_left: true };
        self.map1(work, b, out, NoFlags).map(drop)
    }

    /// Many quaternions times one: `out[i] = a[i] · b`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds as many quaternions as `a`.
    fn quat_mul_many_one[A: Records<4>, Q: Records<4>](self, a: &[A], b: Quat, out: &mut [Q])
        -> Result<(), Error>
    {
        let work = QuatMulOne { one: b.to_array(), one_left: false };
        self.map1(work, a, out, NoFlags).map(drop)
    }

    /// Rotates vectors pairwise: `out[i] = q[i] v[i] q[i]*` (unit quaternions assumed).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices hold as many records.
    fn rotate[Q: Records<4>, V: Records<3>, W: Records<3>](
        self, q: &[Q], v: &[V], out: &mut [W]
    ) -> Result<(), Error> {
        self.map2(Rotate {}, q, v, out)
    }

    /// Rotates many vectors by one rotation: `out[i] = R v[i]` (through its matrix).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds as many vectors as `v`.
    fn rotate_one[V: Records<3>, W: Records<3>](self, r: Rotation, v: &[V], out: &mut [W])
        -> Result<(), Error>
    {
        let work = RotateOne { rows: rows_of_quat::<Real>(r.to_quat().to_array()) };
        self.map1(work, v, out, NoFlags).map(drop)
    }

    /// Pairwise slerp at one `t`, as [`Rotation::slerp`] (the short way; Eberly's polynomial
    /// for `t` in `[0, 1]`, trigonometry per element outside it). Unit quaternions assumed.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices hold as many quaternions.
    fn slerp[A: Records<4>, B: Records<4>, Q: Records<4>](
        self, a: &[A], b: &[B], t: Real, out: &mut [Q]
    ) -> Result<(), Error> {
        if (0.0..=1.0).contains(&t) {
            return self.map2(Slerp { t }, a, b, out);
        }
        same_records(a, b, out)?;
        let (a, b, out) = (flat(a), flat(b), flat_mut(out));
        let pairs = a.chunks_exact(4).zip(b.chunks_exact(4));
        for ((a, b), o) in pairs.zip(out.chunks_exact_mut(4)) {
            let r = |c: &[Real]| Rotation::from_quat_unchecked(Quat::from_slice(c));
            o.copy_from_slice(&r(a).slerp(r(b), t).to_xyzw());
        }
        Ok(())
    }

    /// One pair at many `t`: `out[i] = a.slerp(b, t[i])`, as [`Rotation::slerp`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one quaternion per `t`.
    fn slerp_many_t[Q: Records<4>](self, a: Rotation, b: Rotation, t: &[Real], out: &mut [Q])
        -> Result<(), Error>
    {
        let work = SlerpManyT { a: a.to_xyzw(), b: b.to_xyzw() };
        self.map1(work, t, out, NoFlags)?;
        // Outside [0, 1] (and NaN): the per-element trigonometric path.
        for (t, o) in t.iter().zip(flat_mut(out).chunks_exact_mut(4)) {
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
    fn nlerp[A: Records<4>, B: Records<4>, Q: Records<4>](
        self, a: &[A], b: &[B], t: Real, out: &mut [Q]
    ) -> Result<(), Error> {
        if t.is_finite() {
            return self.map2(Nlerp { t }, a, b, out);
        }
        same_records(a, b, out)?;
        flat_mut(out).copy_from_slice(flat(a));
        Ok(())
    }

    /// The quaternions of rotation vectors (radians), as [`Rotation::from_rotvec_unchecked`]
    /// (Grassia's series for tiny angles).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one quaternion per vector.
    fn rotvec_to_quat[V: Records<3>, Q: Records<4>](self, v: &[V], out: &mut [Q])
        -> Result<(), Error>
    {
        self.map1(RotvecToQuat {}, v, out, NoFlags).map(drop)
    }

    /// The rotation vectors (`|v| ≤ π`) of unit quaternions, as [`Rotation::to_rotvec`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one vector per quaternion.
    fn quat_to_rotvec[Q: Records<4>, V: Records<3>](self, q: &[Q], out: &mut [V])
        -> Result<(), Error>
    {
        self.map1(QuatToRotvec {}, q, out, NoFlags).map(drop)
    }

    /// The quaternions of unit axes and angles (radians), as
    /// [`Rotation::from_axis_angle_unchecked`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the slices hold as many axes, angles and quaternions.
    fn axis_angle_to_quat[V: Records<3>, Q: Records<4>](
        self, axes: &[V], angles: &[Real], out: &mut [Q]
    ) -> Result<(), Error> {
        self.map2(AxisAngleToQuat {}, axes, angles, out)
    }

    /// The unit axes and angles (in `[0, π]`) of unit quaternions, as
    /// [`Rotation::to_axis_angle`] (the identity gives `+x` and 0). `out[i]` is
    /// `[axis_x, axis_y, axis_z, angle]`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one record of 4 per quaternion.
    fn quat_to_axis_angle[Q: Records<4>, A: Records<4>](self, q: &[Q], out: &mut [A])
        -> Result<(), Error>
    {
        self.map1(QuatToAxisAngle {}, q, out, NoFlags).map(drop)
    }

    /// Quaternions scaled to unit length, as [`Rotation::from_quat`] (robust for huge and
    /// subnormal components; already-unit ones kept bit for bit). Zero and non-finite
    /// quaternions give NaN; returns how many there were.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds as many quaternions as `q`.
    fn normalize[Q: Records<4>, P: Records<4>](self, q: &[Q], out: &mut [P])
        -> Result<usize, Error>
    {
        self.map1(Normalize {}, q, out, CountFlags)
    }

    /// Applies transforms to points pairwise: `out[i] = R_i p[i] + t_i`, as
    /// [`RigidTransform::transform_point`] (to rounding: `R p` here is the norm-corrected
    /// quaternion form, where the per-element method multiplies by the matrix). The rotations
    /// are assumed unit (to a few ulp).
    ///
    /// Transforms are [`Poses`]: `[x, y, z, qx, qy, qz, qw]` per transform (flat, as from a
    /// `Float32Array`, or `[Real; 7]`) or [`RigidTransform`]s.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices hold as many transforms, points and
    /// outputs.
    ///
    /// ```
    /// use rot_core::{batch, glam::Vec3};
    /// // 1 along x, then a quarter turn about z; 2 along y, no rotation.
    /// let h = core::f32::consts::FRAC_1_SQRT_2;
    /// let poses = [1.0, 0.0, 0.0, 0.0, 0.0, h, h, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    /// let mut out = [Vec3::ZERO; 2];
    /// batch::transform_points(&poses, &[Vec3::X, Vec3::X], &mut out)?;
    /// assert!((out[0] - Vec3::new(1.0, 1.0, 0.0)).length() < 1e-6);
    /// assert_eq!(out[1], Vec3::new(1.0, 2.0, 0.0));
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    fn transform_points[T: Poses, P: Records<3>, Q: Records<3>](
        self, transforms: &[T], points: &[P], out: &mut [Q]
    ) -> Result<(), Error> {
        let n = poses(transforms)?;
        expect(points, n)?;
        expect(out, n)?;
        let (p, o) = (flat(points), flat_mut(out));
        if let Some(t) = T::as_flat(transforms) {
            return self.map2(TransformPoints {}, t, p, o);
        }
        let mut buf = [0.0; 7 * STAGE];
        for (i, (p, o)) in p.chunks(3 * STAGE).zip(o.chunks_mut(3 * STAGE)).enumerate() {
            let t = stage(transforms, i * STAGE, p.len() / 3, &mut buf);
            self.map2(TransformPoints {}, t, p, o)?;
        }
        Ok(())
    }

    /// Applies one transform to many points: `out[i] = R p[i] + t`, through the rotation's
    /// matrix (computed once, as [`Rotation::to_matrix`]; then 9 multiply-adds a point), equal
    /// to [`RigidTransform::transform_point`] to rounding.
    ///
    /// This is the fast path for many points: the per-element method forms the matrix from the
    /// quaternion at every call, a stored matrix (as here) does not.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds as many points as `points`.
    ///
    /// ```
    /// use rot_core::{batch, glam::Vec3, RigidTransform, Rotation};
    /// let t = RigidTransform::from_components(Vec3::Z, Rotation::from_rotation_z(0.5))?;
    /// let points = [0.0f32, 1.0, 2.0, 3.0, 4.0, 5.0]; // flat, three values a point
    /// let mut out = [[0.0f32; 3]; 2];
    /// batch::transform_points_one(t, &points, &mut out)?;
    /// let want = t.transform_point(Vec3::new(3.0, 4.0, 5.0));
    /// assert!((Vec3::from_array(out[1]) - want).length() < 1e-5);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    fn transform_points_one[P: Records<3>, Q: Records<3>](
        self, transform: RigidTransform, points: &[P], out: &mut [Q]
    ) -> Result<(), Error> {
        let (t, r) = transform.to_components();
        let work = TransformPointsOne {
            rows: rows_of_quat::<Real>(r.to_quat().to_array()),
            t: t.to_array(),
        };
        self.map1(work, points, out, NoFlags).map(drop)
    }

    /// Composes transforms pairwise: `out[i] = a[i] * b[i]` (`b[i]` applied first), as
    /// [`RigidTransform`]'s `Mul` (to rounding): rotation `q_a q_b`, translation `R_a t_b + t_a`.
    /// The rotations are assumed unit; the products are kept as computed (not renormalised).
    ///
    /// Each slice may be of any [`Poses`] type (flat `[x, y, z, qx, qy, qz, qw]` values,
    /// `[Real; 7]`, or [`RigidTransform`]).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices hold as many transforms.
    ///
    /// ```
    /// use rot_core::{batch, glam::Vec3, RigidTransform, Rotation};
    /// let a = [RigidTransform::from_components(Vec3::X, Rotation::from_rotation_z(1.0))?];
    /// let b = [RigidTransform::from_components(Vec3::Y, Rotation::from_rotation_x(0.5))?];
    /// let mut out = [[0.0f32; 7]];
    /// batch::compose(&a, &b, &mut out)?;
    /// let want = a[0] * b[0];
    /// assert!(RigidTransform::from_pose_xyzw(out[0])?.approx_eq(want, 1e-6, 1e-6));
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    fn compose[A: Poses, B: Poses, C: Poses](self, a: &[A], b: &[B], out: &mut [C])
        -> Result<(), Error>
    {
        let n = poses(a)?;
        expect_poses(b, n)?;
        expect_poses(out, n)?;
        if let (Some(fa), Some(fb)) = (A::as_flat(a), B::as_flat(b)) {
            if let Some(fo) = C::as_flat_mut(out) {
                return self.map2(Compose {}, fa, fb, fo);
            }
        }
        let (mut ab, mut bb, mut ob) = ([0.0; 7 * STAGE], [0.0; 7 * STAGE], [0.0; 7 * STAGE]);
        for first in (0..n).step_by(STAGE) {
            let k = STAGE.min(n - first);
            let (fa, fb) = (stage(a, first, k, &mut ab), stage(b, first, k, &mut bb));
            match C::as_flat_mut(out).and_then(|o| o.get_mut(7 * first..7 * (first + k))) {
                Some(fo) => self.map2(Compose {}, fa, fb, fo)?,
                None => {
                    let fo = ob.get_mut(..7 * k).unwrap_or_default();
                    self.map2(Compose {}, fa, fb, fo)?;
                    for (j, p) in fo.chunks_exact(7).enumerate() {
                        let p = [p[0], p[1], p[2], p[3], p[4], p[5], p[6]];
                        C::set_pose(out, first + j, p);
                    }
                }
            }
        }
        Ok(())
    }

    /// `[sin x, cos x]` of each `x`: the polynomial of the SIMD lanes (scalar backend: the
    /// standard library's, or `libm`'s): within 1 ulp for `|x| ≤ 16` (f32: 2.2 ulp, 5.1e-8
    /// absolute, anywhere); see [`crate::batch`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `out` holds one pair per `x`.
    fn sin_cos[S: Records<2>](self, x: &[Real], out: &mut [S]) -> Result<(), Error> {
        self.map1(SinCos {}, x, out, NoFlags).map(drop)
    }

    /// `atan2(y[i], x[i])` in `[−π, π]`: the polynomial of the SIMD lanes (scalar backend: the
    /// standard library's, or `libm`'s), within 1.42 ulp (f32) / 1 ulp (f64); see
    /// [`crate::batch`]. Infinite arguments give NaN on the vector backends.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the three slices are equally long.
    fn atan2(self, y: &[Real], x: &[Real], out: &mut [Real]) -> Result<(), Error> {
        self.map2(Atan2 {}, y, x, out)
    }
}

impl Batch {
    /// Euler → quaternion (angles times `scale` are the half angles), and whether every angle
    /// is finite: the work of [`Batch::euler_to_quat`] and of `fused::euler_to_quat`.
    ///
    /// # Errors
    /// As [`Batch::euler_to_quat`].
    #[inline(always)]
    pub(crate) fn euler_to_quat_finite<E: Records<3>, Q: Records<4>>(
        self,
        convention: Convention,
        angles: &[E],
        out: &mut [Q],
        scale: Real,
    ) -> Result<bool, Error> {
        let n = records(angles)?;
        let work = EulerToQuat {
            l: layout_of(convention),
            scale,
        };
        Ok(self.map1(work, angles, out, CountFlags)? == n)
    }
}

/// The flat pose values of the transforms `first..first + k` of `s`: a sub-slice where the
/// memory is flat already, else copied into `buf` (empty if the range is out of bounds, which
/// the callers' length checks exclude; the kernel's own check then reports it).
#[inline(always)]
fn stage<'a, T: Poses>(
    s: &'a [T],
    first: usize,
    k: usize,
    buf: &'a mut [Real; 7 * STAGE],
) -> &'a [Real] {
    if let Some(f) = T::as_flat(s) {
        return f.get(7 * first..7 * (first + k)).unwrap_or_default();
    }
    for (j, slot) in buf.chunks_exact_mut(7).take(k).enumerate() {
        if let Some(p) = T::pose(s, first + j) {
            slot.copy_from_slice(&p);
        }
    }
    buf.get(..7 * k).unwrap_or_default()
}
