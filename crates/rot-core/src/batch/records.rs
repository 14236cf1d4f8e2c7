//! The slices the batch kernels read and write: [`Records`], the element types that hold records
//! of `K` values, and the length checks.

use super::{Mat3, Quat, Real, RigidTransform, Rotation, Vec3};
use crate::Error;

mod sealed {
    pub trait Sealed<const K: usize> {}

    /// The crate's view of a [`Poses`](super::Poses) type.
    pub trait PoseSealed: Sized {
        /// How many elements hold one transform (7 for the flat scalar type, else 1).
        const PER: usize;
        /// The slice as flat `[x, y, z, qx, qy, qz, qw]` values, if that is its memory.
        fn as_flat(s: &[Self]) -> Option<&[super::Real]>;
        /// As [`PoseSealed::as_flat`], mutable.
        fn as_flat_mut(s: &mut [Self]) -> Option<&mut [super::Real]>;
        /// The pose values of element `i` (`None` past the end).
        fn pose(s: &[Self], i: usize) -> Option<[super::Real; 7]>;
        /// Sets element `i` (if there is one) to the pose `p`.
        fn set_pose(s: &mut [Self], i: usize, p: [super::Real; 7]);
    }
}

/// Element types of slices that hold records of `K` values: `K` = 4 for quaternions
/// `[x, y, z, w]`, 3 for vectors and Euler angles, 9 for 3x3 matrices, 7 for rigid transforms
/// `[x, y, z, qx, qy, qz, qw]` (see [`Poses`]), 2 for `[sin, cos]` pairs, 1 for scalars.
///
/// Implemented for the flat scalar type (`K` values per record, e.g. a `Float32Array`), for
/// arrays of `K` scalars, and for glam's `Quat` and [`Rotation`] (4), `Vec3` (3), `Mat3` and
/// arrays of three rows of three scalars (9). Matrices are row-major (an array of three
/// arrays is an array of rows), except glam's `Mat3`, whose memory is column-major and which
/// is read and written as such.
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
records!(7: Real => 1; [Real; 7] => 7;);
records!(9: Real => 1; [Real; 9] => 9; [[Real; 3]; 3] => 9; Mat3 => 9, col true;);

/// Element types of slices that hold rigid transforms: the flat scalar type (7 values per
/// transform), arrays `[Real; 7]`, both in the order `[x, y, z, qx, qy, qz, qw]` (the
/// translation, then the unit quaternion scalar last: ROS's `geometry_msgs/Pose`, as
/// [`RigidTransform::to_pose_xyzw`] writes it), and [`RigidTransform`] itself.
///
/// Sealed. The flat and array forms are read in place; [`RigidTransform`] slices (whose memory
/// is the quaternion first, with alignment padding) are copied through a small stack buffer,
/// 16 transforms at a time.
pub trait Poses: sealed::PoseSealed + Copy {}

impl Poses for Real {}
impl Poses for [Real; 7] {}
impl Poses for RigidTransform {}

impl sealed::PoseSealed for Real {
    const PER: usize = 7;
    #[inline(always)]
    fn as_flat(s: &[Real]) -> Option<&[Real]> {
        Some(s)
    }
    #[inline(always)]
    fn as_flat_mut(s: &mut [Real]) -> Option<&mut [Real]> {
        Some(s)
    }
    #[inline(always)]
    fn pose(s: &[Real], i: usize) -> Option<[Real; 7]> {
        let v = s.get(7 * i..7 * i + 7)?;
        Some([v[0], v[1], v[2], v[3], v[4], v[5], v[6]])
    }
    #[inline(always)]
    fn set_pose(s: &mut [Real], i: usize, p: [Real; 7]) {
        if let Some(v) = s.get_mut(7 * i..7 * i + 7) {
            v.copy_from_slice(&p);
        }
    }
}

impl sealed::PoseSealed for [Real; 7] {
    const PER: usize = 1;
    #[inline(always)]
    fn as_flat(s: &[[Real; 7]]) -> Option<&[Real]> {
        Some(flat::<7, _>(s))
    }
    #[inline(always)]
    fn as_flat_mut(s: &mut [[Real; 7]]) -> Option<&mut [Real]> {
        Some(flat_mut::<7, _>(s))
    }
    #[inline(always)]
    fn pose(s: &[[Real; 7]], i: usize) -> Option<[Real; 7]> {
        s.get(i).copied()
    }
    #[inline(always)]
    fn set_pose(s: &mut [[Real; 7]], i: usize, p: [Real; 7]) {
        if let Some(v) = s.get_mut(i) {
            *v = p;
        }
    }
}

impl sealed::PoseSealed for RigidTransform {
    const PER: usize = 1;
    #[inline(always)]
    fn as_flat(_: &[RigidTransform]) -> Option<&[Real]> {
        None
    }
    #[inline(always)]
    fn as_flat_mut(_: &mut [RigidTransform]) -> Option<&mut [Real]> {
        None
    }
    #[inline(always)]
    fn pose(s: &[RigidTransform], i: usize) -> Option<[Real; 7]> {
        s.get(i).map(|t| t.to_pose_xyzw())
    }
    #[inline(always)]
    fn set_pose(s: &mut [RigidTransform], i: usize, p: [Real; 7]) {
        if let Some(v) = s.get_mut(i) {
            let [x, y, z, qx, qy, qz, qw] = p;
            // The unit quaternion the kernel computed, kept as it is (as every batch output).
            let r = Rotation::from_quat_unchecked(Quat::from_xyzw(qx, qy, qz, qw));
            *v = RigidTransform::from_components_unchecked(Vec3::new(x, y, z), r);
        }
    }
}

/// How many transforms `s` holds, or the mismatch (in `s`'s own elements).
#[inline]
pub(crate) fn poses<T: Poses>(s: &[T]) -> Result<usize, Error> {
    if s.len().is_multiple_of(T::PER) {
        Ok(s.len() / T::PER)
    } else {
        Err(Error::LengthMismatch {
            expected: s.len() - s.len() % T::PER,
            found: s.len(),
        })
    }
}

/// `Ok` if `s` holds exactly `n` transforms (length in `s`'s own elements).
#[inline]
pub(crate) fn expect_poses<T: Poses>(s: &[T], n: usize) -> Result<(), Error> {
    let expected = n * T::PER;
    if s.len() == expected {
        Ok(())
    } else {
        Err(Error::LengthMismatch {
            expected,
            found: s.len(),
        })
    }
}

/// The values of `s` as one flat slice.
#[inline(always)]
pub(crate) fn flat<const K: usize, T: Records<K>>(s: &[T]) -> &[Real] {
    // SAFETY: every `Records` type is `FLOATS` consecutive `Real`s without padding (asserted
    // above for the size; they are `Real`, arrays of it, or glam's `repr(C)`/SIMD structs of
    // it), so the memory of `s` is `s.len() · FLOATS` initialised `Real`s, aligned for `Real`.
    unsafe { core::slice::from_raw_parts(s.as_ptr().cast::<Real>(), s.len() * T::FLOATS) }
}

/// The values of `s` as one flat mutable slice.
#[inline(always)]
pub(crate) fn flat_mut<const K: usize, T: Records<K>>(s: &mut [T]) -> &mut [Real] {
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

/// How many records `a` holds, if `b` and `out` hold as many (each in its own element type).
#[inline]
pub(crate) fn same_records<A, B, D, const KA: usize, const KB: usize, const KO: usize>(
    a: &[A],
    b: &[B],
    out: &[D],
) -> Result<usize, Error>
where
    A: Records<KA>,
    B: Records<KB>,
    D: Records<KO>,
{
    let n = records(a)?;
    expect(b, n)?;
    expect(out, n)?;
    Ok(n)
}
