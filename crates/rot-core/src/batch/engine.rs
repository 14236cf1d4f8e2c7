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
    /// partial last vector padded with `pad`; returns how many records `work` flagged, and
    /// writes each record's flag to `flags` if given.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `flags` (if given) and `out` hold one flag and one
    /// record per record of `src` (checked in that order).
    #[inline(always)]
    pub(crate) fn map1<W, S, D, const KI: usize, const KO: usize>(
        self,
        work: W,
        pad: [Real; KI],
        src: &[S],
        out: &mut [D],
        flags: Option<&mut [bool]>,
    ) -> Result<usize, Error>
    where
        W: Rec1<Real, KI, KO>,
        S: Records<KI>,
        D: Records<KO>,
    {
        let n = records(src)?;
        if let Some(f) = flags.as_deref().filter(|f| f.len() != n) {
            return Err(Error::LengthMismatch {
                expected: n,
                found: f.len(),
            });
        }
        expect(out, n)?;
        let (src, dst) = (flat(src), flat_mut(out));
        let k = Map1 {
            work,
            src,
            dst,
            pad,
            flags,
        };
        Ok(run(self.backend, k))
    }

    /// Runs `work` on every pair of records of `a` and `b` (`KA` and `KB` values each) into
    /// `out` (`KO` each), the partial last vectors padded with `pad`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] unless `b` and `out` hold one record per record of `a`.
    #[inline(always)]
    pub(crate) fn map2<W, A, B, D, const KA: usize, const KB: usize, const KO: usize>(
        self,
        work: W,
        pad: ([Real; KA], [Real; KB]),
        a: &[A],
        b: &[B],
        out: &mut [D],
    ) -> Result<(), Error>
    where
        W: Rec2<Real, KA, KB, KO>,
        A: Records<KA>,
        B: Records<KB>,
        D: Records<KO>,
    {
        same_records(a, b, out)?;
        let (a, b, dst) = (flat(a), flat(b), flat_mut(out));
        let k = Map2 {
            work,
            a,
            b,
            dst,
            pad,
        };
        run(self.backend, k);
        Ok(())
    }
}

/// The kernel of a one-input operation: `work` over the records of `src` into `dst` (as many
/// records), counting the flags `work` sets.
struct Map1<'a, W, const KI: usize, const KO: usize> {
    /// The operation's work on one vector of records.
    work: W,
    /// `KI` values per record.
    src: &'a [Real],
    /// `KO` values per record.
    dst: &'a mut [Real],
    /// The values of the unused lanes of a partial last vector.
    pad: [Real; KI],
    /// Where each record's flag goes, if anywhere.
    flags: Option<&'a mut [bool]>,
}

impl<W: Rec1<Real, KI, KO>, const KI: usize, const KO: usize> Kernel<Real> for Map1<'_, W, KI, KO> {
    type Output = usize;
    #[inline(always)]
    fn run<L: Lanes<Elem = Real>>(self) -> usize {
        let mut flags = Flags::new(self.flags);
        map1::<L, KI, KO>(self.src, self.dst, self.pad, &mut flags, &self.work);
        flags.count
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
    /// The values of the unused lanes of partial last vectors.
    pub(crate) pad: ([Real; KA], [Real; KB]),
}

impl<W: Rec2<Real, KA, KB, KO>, const KA: usize, const KB: usize, const KO: usize> Kernel<Real>
    for Map2<'_, W, KA, KB, KO>
{
    type Output = ();
    #[inline(always)]
    fn run<L: Lanes<Elem = Real>>(self) {
        map2::<L, KA, KB, KO>(self.a, self.b, self.dst, self.pad, &self.work);
    }
}
