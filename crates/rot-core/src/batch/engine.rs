//! [`Batch`], and the two generic kernels every batch operation runs through: [`Map1`] (one
//! slice of records in) and [`Map2`] (two), each given the operation's work on one vector of
//! records (a [`Rec1`] or [`Rec2`]).

use super::records::{expect, flat, flat_mut, records, same_records, Records};
use super::Real;
use crate::simd::{map1, map2, run, Backend, Flags, Kernel, Lanes, Rec1, Rec2};
use crate::Error;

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
    pub(crate) backend: Backend,
}

impl Default for Batch {
    /// [`Batch::best`].
    #[inline]
    fn default() -> Batch {
        Batch::best()
    }
}

impl Batch {
    /// On the fastest backend available ([`Backend::best`]).
    #[inline]
    #[must_use]
    pub fn best() -> Batch {
        Batch {
            backend: Backend::best(),
        }
    }

    /// On `backend`, or `None` if it is not available here.
    #[inline]
    #[must_use]
    pub fn with_backend(backend: Backend) -> Option<Batch> {
        backend.is_available().then_some(Batch { backend })
    }

    /// The backend it runs on.
    #[inline]
    #[must_use]
    pub fn backend(self) -> Backend {
        self.backend
    }

    /// Runs `work` on every record of `src` (`KI` values each) into `out` (`KO` each), the
    /// partial last vector padded with the work's [`Work1::PAD`]; returns how many records
    /// `work` flagged, if `flags` counts them ([`NoFlags`]: 0), and writes each record's flag
    /// where `flags` says.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless the flags' slice (if any) and `out` hold one flag and
    /// one record per record of `src` (checked in that order).
    #[inline(always)]
    pub(crate) fn map1<'f, W, F, S, D, const KI: usize, const KO: usize>(
        self,
        work: W,
        src: &[S],
        out: &mut [D],
        flags: F,
    ) -> Result<usize, Error>
    where
        W: Work1<KI, KO>,
        F: Flagging<'f>,
        S: Records<KI>,
        D: Records<KO>,
    {
        let n = records(src)?;
        let flags = flags.slice();
        if let Some(f) = flags.as_deref().filter(|f| f.len() != n) {
            return Err(Error::LengthMismatch {
                expected: n,
                found: f.len(),
            });
        }
        expect(out, n)?;
        let (src, dst) = (flat(src), flat_mut(out));
        let k = Map1::<W, F, KI, KO> {
            work,
            src,
            dst,
            flags,
            mode: core::marker::PhantomData,
        };
        Ok(run(self.backend, k))
    }

    /// Runs `work` on every pair of records of `a` and `b` (`KA` and `KB` values each) into
    /// `out` (`KO` each), the partial last vectors padded with the work's [`Work2::PAD`].
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `b` and `out` hold one record per record of `a`.
    #[inline(always)]
    pub(crate) fn map2<W, A, B, D, const KA: usize, const KB: usize, const KO: usize>(
        self,
        work: W,
        a: &[A],
        b: &[B],
        out: &mut [D],
    ) -> Result<(), Error>
    where
        W: Work2<KA, KB, KO>,
        A: Records<KA>,
        B: Records<KB>,
        D: Records<KO>,
    {
        same_records(a, b, out)?;
        let (a, b, dst) = (flat(a), flat(b), flat_mut(out));
        let k = Map2 { work, a, b, dst };
        run(self.backend, k);
        Ok(())
    }
}

/// A one-input operation's work on one vector of records, and the records that pad a partial
/// last vector.
pub(crate) trait Work1<const KI: usize, const KO: usize>: Rec1<Real, KI, KO> {
    /// The values of the unused lanes of a partial last vector: a record on which the work
    /// computes nothing that can fail (the identity quaternion, the identity matrix, zero).
    const PAD: [Real; KI];
}

/// A two-input operation's work, and the records that pad partial last vectors.
pub(crate) trait Work2<const KA: usize, const KB: usize, const KO: usize>:
    Rec2<Real, KA, KB, KO>
{
    /// The values of the unused lanes of partial last vectors of each input.
    const PAD: ([Real; KA], [Real; KB]);
}

/// What [`Batch::map1`] makes of the flags an operation's work sets, decided at compile time,
/// so that a kernel that needs none does no work for them.
pub(crate) trait Flagging<'a> {
    /// The flags are counted.
    const COUNTS: bool;
    /// Where each record's flag goes, if anywhere.
    fn slice(self) -> Option<&'a mut [bool]>;
}

/// The flags are ignored.
pub(crate) struct NoFlags;
/// The flags are counted.
pub(crate) struct CountFlags;
/// The flags are counted, and written to the slice if there is one.
pub(crate) struct WriteFlags<'a>(pub(crate) Option<&'a mut [bool]>);

impl Flagging<'_> for NoFlags {
    const COUNTS: bool = false;
    #[inline(always)]
    fn slice(self) -> Option<&'static mut [bool]> {
        None
    }
}

impl Flagging<'_> for CountFlags {
    const COUNTS: bool = true;
    #[inline(always)]
    fn slice(self) -> Option<&'static mut [bool]> {
        None
    }
}

impl<'a> Flagging<'a> for WriteFlags<'a> {
    const COUNTS: bool = true;
    #[inline(always)]
    fn slice(self) -> Option<&'a mut [bool]> {
        self.0
    }
}

/// The kernel of a one-input operation: `work` over the records of `src` into `dst` (as many
/// records), and what `F` asks of the flags `work` sets.
struct Map1<'a, W, F, const KI: usize, const KO: usize> {
    /// The operation's work on one vector of records.
    work: W,
    /// `KI` values per record.
    src: &'a [Real],
    /// `KO` values per record.
    dst: &'a mut [Real],
    /// Where each record's flag goes, if anywhere (always `None` unless `F` writes them).
    flags: Option<&'a mut [bool]>,
    /// What is made of the flags.
    mode: core::marker::PhantomData<F>,
}

impl<'f, W: Work1<KI, KO>, F: Flagging<'f>, const KI: usize, const KO: usize> Kernel<Real>
    for Map1<'_, W, F, KI, KO>
{
    type Output = usize;
    #[inline(always)]
    fn run<L: Lanes<Elem = Real>>(self) -> usize {
        let mut flags = Flags::new(self.flags);
        map1::<L, KI, KO>(self.src, self.dst, W::PAD, &mut flags, &self.work);
        if F::COUNTS {
            flags.count
        } else {
            0
        }
    }
}

/// The kernel of a two-input operation: `work` over the pairs of records of `a` and `b` into
/// `dst` (as many records each).
pub(crate) struct Map2<'a, W, const KA: usize, const KB: usize, const KO: usize> {
    /// The operation's work on one vector of records of each input.
    pub(crate) work: W,
    /// `KA` values per record.
    pub(crate) a: &'a [Real],
    /// `KB` values per record.
    pub(crate) b: &'a [Real],
    /// `KO` values per record.
    pub(crate) dst: &'a mut [Real],
}

impl<W: Work2<KA, KB, KO>, const KA: usize, const KB: usize, const KO: usize> Kernel<Real>
    for Map2<'_, W, KA, KB, KO>
{
    type Output = ();
    #[inline(always)]
    fn run<L: Lanes<Elem = Real>>(self) {
        map2::<L, KA, KB, KO>(self.a, self.b, self.dst, W::PAD, &self.work);
    }
}
