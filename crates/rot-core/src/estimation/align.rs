//! Wahba's problem: the rotation that best aligns two sets of vectors,
//! [`Rotation::align_vectors`], and its result [`Alignment`].

use super::super::kernels::norm::normalize3_robust;
use super::super::matrix::davenport_quat;
use super::super::{Mat3, Quat, Real, Rotation, Vec3, Vec4};
use crate::math;
use crate::Error;

/// Below this relative size the quantity that fixes the rotation is taken as zero, and
/// [`Rotation::align_vectors`] reports [`Error::Degenerate`]: `ζ/λ³` for a finite set, the
/// secondary pairs' lever `hypot(S, C) / Σ wᵢ|bᵢ||aᵢ|` with an infinite weight (see there).
const DEGENERATE: Real = 32.0 * Real::EPSILON;

/// What [`Rotation::align_vectors`] returns: the rotation, its root-sum-square distance and,
/// where scipy defines it, the sensitivity matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Alignment {
    /// The rotation `R` that minimises `½ Σ wᵢ ‖aᵢ − R bᵢ‖²`: `R * b[i] ≈ a[i]`.
    pub rotation: Rotation,
    /// The root-sum-square distance `sqrt(Σ wᵢ ‖aᵢ − R bᵢ‖²)` after alignment (the pair of
    /// infinite weight, aligned exactly, counts zero), with the vectors as given: their
    /// lengths act as weights.
    pub rssd: Real,
    /// scipy's sensitivity matrix `mean(w) / ζ · (κ I + B Bᵀ)` (Markley 1993), proportional
    /// to the covariance of the rotation error as a small rotation vector in the frame of `a`;
    /// `None` for one pair or with an infinite weight, where it has no meaning. Never NaN; for
    /// sets of tiny (or widely scaled) vectors its entries may overflow to `±∞`.
    pub sensitivity: Option<Mat3>,
}

/// The outer product `u vᵀ` (glam matrices are column-major: column `j` is `u vⱼ`).
#[inline(always)]
fn outer(u: Vec3, v: Vec3) -> Mat3 {
    Mat3::from_cols(u * v.x, u * v.y, u * v.z)
}

/// `tr(Aᵀ B)`, the sum of the products of corresponding entries.
#[inline(always)]
fn inner(a: Mat3, b: Mat3) -> Real {
    a.x_axis.dot(b.x_axis) + a.y_axis.dot(b.y_axis) + a.z_axis.dot(b.z_axis)
}

/// The smallest rotation that turns the unit vector `b` onto the unit vector `a`, from the
/// half-way vector `h = a + b` as the normalised `(b × h, |h|²/2)` (which is `(b × a, 1 + a·b)`
/// and keeps its relative accuracy near 180°). Antiparallel to rounding, the half turn is about
/// scipy's axis: `eᵢ × a` for the first `i` of smallest `|aᵢ|`.
fn minimal_rotation(b: Vec3, a: Vec3) -> Rotation {
    let sum = a + b;
    let w = 0.5 * sum.length_squared();
    let q = if w <= Real::EPSILON * Real::EPSILON {
        let m = a.abs();
        let e = if m.x <= m.y && m.x <= m.z {
            Vec3::X
        } else if m.y <= m.z {
            Vec3::Y
        } else {
            Vec3::Z
        };
        // |eᵢ × a| = sqrt(1 − aᵢ²) ≥ sqrt(2/3) for the smallest |aᵢ|.
        let axis = e.cross(a);
        let axis = axis / axis.length();
        Vec4::new(axis.x, axis.y, axis.z, 0.0)
    } else {
        let xyz = b.cross(sum);
        // |(b × h, |h|²/2)| = |h| ≥ √2 ε here.
        let v = Vec4::new(xyz.x, xyz.y, xyz.z, w);
        v / v.length()
    };
    Rotation::from_quat_unchecked(Quat::from_vec4(q))
}

/// The unit quaternion of the rotation `R` maximising `tr(Rᵀ B)`: the eigenvector of the
/// largest eigenvalue of Davenport's symmetric matrix `K(B)` (`qᵀ K q = tr(R(q)ᵀ B)`), by the
/// crate's Jacobi eigen solver; `w ≥ 0`.
fn davenport(m: Mat3) -> Rotation {
    Rotation::from_quat_unchecked(Quat::from_vec4(davenport_quat(m)))
}

/// The rotation of an infinitely weighted pair: the minimal rotation turning `bp` onto `ap`
/// (both non-zero and finite), then the turn about `ap` that best aligns the other pairs,
/// `(aᵢ, bᵢ, wᵢ)` with every component and weight at most 1 in size (so nothing overflows):
/// `atan2(S, C)` with `S = Σ wᵢ (R₁bᵢ × aᵢ)·â` and `C = Σ wᵢ (R₁bᵢ·aᵢ − (R₁bᵢ·â)(aᵢ·â))`,
/// the angle maximising `Σ wᵢ aᵢ·R bᵢ` among the rotations that keep the first pair aligned.
///
/// `Err(Degenerate)` if `hypot(S, C)` is at most `32ε` of the lever `Σ wᵢ|R₁bᵢ||aᵢ|`: every
/// other pair parallel to the first (or zero), which leaves the turn free.
pub(super) fn about_primary(
    ap: Vec3,
    bp: Vec3,
    others: impl Iterator<Item = (Vec3, Vec3, Real)>,
) -> Result<Rotation, Error> {
    let (ah, _) = normalize3_robust(ap)?;
    let (bh, _) = normalize3_robust(bp)?;
    let first = minimal_rotation(bh, ah);
    let (mut s, mut c, mut lever): (Real, Real, Real) = (0.0, 0.0, 0.0);
    for (ai, bi, w) in others {
        let ci = first * bi;
        s += w * ci.cross(ai).dot(ah);
        c += w * (ci.dot(ai) - ci.dot(ah) * ai.dot(ah));
        lever += w * ci.length() * ai.length();
    }
    // Finite: every term is a product of numbers of at most √3 and weights of at most 1.
    if math::hypot(s, c) <= DEGENERATE * lever {
        return Err(Error::Degenerate {
            reason: "every other pair is parallel to the infinitely weighted one (or zero)",
        });
    }
    Ok(Rotation::from_axis_angle_unchecked(ah, math::atan2(s, c)) * first)
}

/// `sqrt(Σ wᵢ ‖aᵢ − R bᵢ‖²)` over the pairs other than `skip`, computed on the vectors divided
/// by `scale` and the weights divided by `max_w` (so that nothing overflows), then scaled back.
fn rssd(
    r: Rotation,
    a: &[Vec3],
    b: &[Vec3],
    weight: impl Fn(usize) -> Real,
    skip: Option<usize>,
    scale: Real,
    max_w: Real,
) -> Real {
    if scale == 0.0 || max_w == 0.0 {
        return 0.0;
    }
    let mut sum = 0.0;
    for (i, (&ai, &bi)) in a.iter().zip(b).enumerate() {
        if Some(i) == skip {
            continue;
        }
        let d = ai / scale - r * (bi / scale);
        sum += weight(i) / max_w * d.length_squared();
    }
    if sum == 0.0 {
        return 0.0;
    }
    // The product of the three factors in an order whose intermediate overflows (or
    // underflows) only if the result does: a factor ≥ 1 meets one ≤ 1 first.
    let (t, f) = (math::sqrt(sum), math::sqrt(max_w));
    if (scale >= 1.0) == (f >= 1.0) {
        t * scale * f
    } else {
        scale * f * t
    }
}

impl Rotation {
    /// The rotation that best turns the vectors `b` onto the vectors `a` (Wahba's problem):
    /// `R` minimising `½ Σ wᵢ ‖aᵢ − R bᵢ‖²`, so `R * b[i] ≈ a[i]`. scipy's
    /// `Rotation.align_vectors` contract and argument order: `a` the targets, `b` the sources
    /// (the reverse of [`Rotation::from_rotation_arc`]'s `(from, to)`).
    ///
    /// - `weights`: `None` for all 1; otherwise one per pair, each `≥ 0`, at most one `+∞`.
    ///   The vectors' lengths act as weights too (normalise them for equal weighting).
    /// - **Several pairs, finite weights**: Davenport's q-method (P. B. Davenport, "A vector
    ///   approach to the algebra of rotations with applications", NASA TN D-4696, 1968; as
    ///   surveyed by Markley & Mortari, "Quaternion attitude estimation using vector
    ///   observations", J. Astronautical Sciences 48, 2000): the eigenvector of the largest
    ///   eigenvalue of the symmetric 4x4 matrix `K(B)` of the attitude profile matrix
    ///   `B = Σ wᵢ aᵢ bᵢᵀ`, by the crate's one symmetric eigen solver (cyclic Jacobi, backward
    ///   stable). Why not Markley's SVD method (Markley, "Attitude determination using vector
    ///   observations and the singular value decomposition", J. Astronautical Sciences 36,
    ///   1988), which scipy uses: the eigenvalue gap of `K` is `2(σ₂ + σ₃)` (`σ` the singular
    ///   values of `B`, `σ₃` carrying the sign of `det B`), so the q-method has the same
    ///   conditioning and meets the same bounds, without a 3x3 SVD that rot would have to add.
    ///   `sensitivity` is `Some`. Two pairs take this path too (`B` has rank 2, `σ₃ = 0`): the
    ///   rotation is unique unless the two are collinear.
    /// - **One infinite weight**: that (primary) pair is aligned exactly, its vectors
    ///   normalised, by the smallest rotation; the other pairs then only turn the result about
    ///   the primary target `â` by the angle `atan2(S, C)` that best aligns their components
    ///   perpendicular to it (`S = Σ wᵢ (cᵢ × aᵢ)·â`, `C = Σ wᵢ (cᵢ·aᵢ − (cᵢ·â)(aᵢ·â))`, `cᵢ`
    ///   the sources after the first rotation): scipy's construction, the limit of a large
    ///   weight. `rssd` leaves out the primary pair; `sensitivity` is `None`.
    /// - **One pair**: the smallest rotation between the two directions (whatever the
    ///   weight); antiparallel directions give the half turn about scipy's axis `eᵢ × â`, `i`
    ///   the first index of the smallest `|âᵢ|`. `rssd` is `sqrt(w)‖a − R b‖` (0 for an
    ///   infinite weight); `sensitivity` is `None`.
    ///
    /// `rssd` is computed from its definition, `sqrt(Σ wᵢ ‖aᵢ − R bᵢ‖²)`, so it stays accurate
    /// when it is small. scipy's sensitivity matrix is `mean(w)/ζ · (κ I + B Bᵀ)` with
    /// `κ = σ₁σ₂ + σ₂σ₃ + σ₃σ₁` and `ζ = (σ₁+σ₂)(σ₂+σ₃)(σ₃+σ₁)`; here from the invariants
    /// `λ = tr(Rᵀ B) = σ₁+σ₂+σ₃`, `κ = tr(Rᵀ cof B)` and `ζ = λκ − det B`, which need no SVD.
    /// Derivation: `docs/derivations.md#wahbas-problem`.
    ///
    /// **Accuracy.** The attainable rotation error is about `ε·σ₁/(σ₂ + σ₃)` (`ε` the machine
    /// epsilon, `σ` the singular values of `B`): rounding the data alone moves the optimum
    /// that much, and the eigenvector of `K` is accurate to `ε·‖K‖/(λ₁ − λ₂) =
    /// ε·(σ₁+σ₂+σ₃)/(2(σ₂+σ₃))`. Measured in both precisions: at most `4.9·ε·σ₁/(σ₂+σ₃)` on
    /// random exact sets, `1.5·ε·σ₁/(σ₂+σ₃)` on adversarial near-degenerate ones
    /// (`σ₁/(σ₂+σ₃)` up to 1e12 in `f64`). In `f64` well-conditioned sets agree with scipy within
    /// 1.7e-14 rad, the rssd within 7.5e-12 relative (scipy's `Σ wᵢ(|aᵢ|²+|bᵢ|²) − 2Σσ`
    /// cancels where the definition does not) and the sensitivity within 1.2e-14 relative.
    /// With an infinite weight the angle about the primary axis is accurate to about
    /// `ε·Σ wᵢ|aᵢ||bᵢ| / hypot(S, C)`.
    ///
    /// # Errors
    /// - [`Error::LengthMismatch`] if `b` (or `weights`) is not as long as `a`;
    /// - [`Error::NonFinite`] for a NaN or infinite vector component or a NaN weight;
    /// - [`Error::OutOfRange`] for a negative weight or a second infinite one;
    /// - [`Error::ZeroNorm`] for a zero vector in a single pair or in the primary pair;
    /// - [`Error::Degenerate`] when the data do not fix the rotation: no pairs; every weight
    ///   zero, or every pair zero; for a finite set `ζ ≤ 32ε·λ³` (all pairs collinear, or the set within rounding
    ///   of it; for `det B ≥ 0`, `ζ/λ³` lies between 1/27 and 4 times `(σ₂+σ₃)/σ₁`), where
    ///   scipy warns and returns one of the optimal rotations; with an
    ///   infinite weight `hypot(S, C) ≤ 32ε·Σ wᵢ|bᵢ||aᵢ|` (every other pair parallel to the
    ///   primary one, zero, or of zero weight), where scipy returns the primary pair's smallest
    ///   rotation.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let truth = Rotation::from_rotation_z(0.3) * Rotation::from_rotation_x(0.2);
    /// let b = [Vec3::X, Vec3::Y, Vec3::new(1.0, 1.0, 1.0)];
    /// let a = b.map(|v| truth * v);
    /// let fit = Rotation::align_vectors(&a, &b, None)?;
    /// assert!(fit.rotation.angle_to(truth) < 1e-6 && fit.rssd < 1e-6);
    /// assert!(fit.sensitivity.is_some());
    /// // The first pair exactly, the second only about it.
    /// let fit = Rotation::align_vectors(&a[..2], &b[..2], Some(&[f32::INFINITY, 1.0]))?;
    /// assert!((fit.rotation * b[0] - a[0]).length() < 1e-6);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    pub fn align_vectors(
        a: &[Vec3],
        b: &[Vec3],
        weights: Option<&[Real]>,
    ) -> Result<Alignment, Error> {
        let n = a.len();
        if b.len() != n {
            return Err(Error::LengthMismatch {
                expected: n,
                found: b.len(),
            });
        }
        if let Some(w) = weights {
            if w.len() != n {
                return Err(Error::LengthMismatch {
                    expected: n,
                    found: w.len(),
                });
            }
        }
        if n == 0 {
            return Err(Error::Degenerate {
                reason: "no vector pairs",
            });
        }
        // In bounds (the lengths are checked above); `get` keeps the code free of panics.
        let weight = |i: usize| weights.and_then(|w| w.get(i).copied()).unwrap_or(1.0);
        let (mut max_a, mut max_b, mut max_w): (Real, Real, Real) = (0.0, 0.0, 0.0);
        let mut primary = None;
        for (i, (&ai, &bi)) in a.iter().zip(b).enumerate() {
            let w = weight(i);
            if !ai.is_finite() || !bi.is_finite() || w.is_nan() {
                return Err(Error::NonFinite);
            }
            if w < 0.0 {
                return Err(Error::OutOfRange {
                    what: "weights must be >= 0",
                });
            }
            if w == Real::INFINITY {
                if primary.is_some() {
                    return Err(Error::OutOfRange {
                        what: "at most one weight may be infinite",
                    });
                }
                primary = Some((i, ai, bi));
            } else {
                max_w = max_w.max(w);
            }
            max_a = max_a.max(ai.abs().max_element());
            max_b = max_b.max(bi.abs().max_element());
        }
        let scale = max_a.max(max_b);
        // Every vector divided by the largest component of its set: R is unchanged, nothing
        // overflows.
        let (sa, sb) = (
            if max_a > 0.0 { max_a } else { 1.0 },
            if max_b > 0.0 { max_b } else { 1.0 },
        );
        if let ([a0], [b0]) = (a, b) {
            let (ah, _) = normalize3_robust(*a0)?;
            let (bh, _) = normalize3_robust(*b0)?;
            let rotation = minimal_rotation(bh, ah);
            let skip = primary.map(|(i, _, _)| i);
            return Ok(Alignment {
                rotation,
                rssd: rssd(rotation, a, b, weight, skip, scale, max_w),
                sensitivity: None,
            });
        }
        if let Some((p, ap, bp)) = primary {
            if max_w == 0.0 {
                return Err(Error::Degenerate {
                    reason: "every pair but the infinitely weighted one has zero weight",
                });
            }
            let others = a.iter().zip(b).enumerate().filter(|&(i, _)| i != p);
            let rotation = about_primary(
                ap,
                bp,
                others.map(|(i, (&ai, &bi))| (ai / sa, bi / sb, weight(i) / max_w)),
            )?;
            return Ok(Alignment {
                rotation,
                rssd: rssd(rotation, a, b, weight, Some(p), scale, max_w),
                sensitivity: None,
            });
        }
        if max_w == 0.0 {
            return Err(Error::Degenerate {
                reason: "every weight is zero",
            });
        }
        let mut bm = Mat3::ZERO;
        let mut sum_w = 0.0;
        for (i, (&ai, &bi)) in a.iter().zip(b).enumerate() {
            let w = weight(i) / max_w;
            sum_w += w;
            bm += outer(ai * (w / sa), bi / sb);
        }
        // B' divided by its largest entry too (it is small when the large vectors of `a` and
        // of `b` are in different pairs), so that its invariants neither underflow nor lose
        // the degeneracy test.
        let mb = bm
            .abs()
            .to_cols_array()
            .iter()
            .fold(0.0, |m: Real, &x| m.max(x));
        if mb == 0.0 {
            return Err(Error::Degenerate {
                reason: "every vector pair is zero or has zero weight",
            });
        }
        let bm = bm / mb;
        let rotation = davenport(bm);
        let r = rotation.to_matrix();
        let (c0, c1, c2) = (bm.x_axis, bm.y_axis, bm.z_axis);
        let cof = Mat3::from_cols(c1.cross(c2), c2.cross(c0), c0.cross(c1));
        let det = c0.dot(cof.x_axis);
        let lambda = inner(r, bm);
        let kappa = inner(r, cof);
        let zeta = lambda * kappa - det;
        if !(lambda > 0.0 && zeta > DEGENERATE * lambda * lambda * lambda) {
            return Err(Error::Degenerate {
                reason:
                    "the vector pairs are collinear (or zero): a rotation about their line is free",
            });
        }
        // B = max_w·sa·sb·mb·B'', and the sensitivity is homogeneous of degree −1 in B with
        // mean(w) = max_w·mean(w'): it is mean(w')/ζ''·(κ'' I + B''B''ᵀ) / (sa·sb·mb), divided
        // factor by factor so that a huge result is infinite, never 0·∞.
        let m = (Mat3::from_diagonal(Vec3::splat(kappa)) + bm * bm.transpose())
            * (sum_w / n as Real / zeta);
        let sensitivity = m / mb / sa / sb;
        Ok(Alignment {
            rotation,
            rssd: rssd(rotation, a, b, weight, None, scale, max_w),
            sensitivity: Some(sensitivity),
        })
    }
}
