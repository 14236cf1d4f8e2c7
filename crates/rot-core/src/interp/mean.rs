//! The chordal L2 mean of rotations, plain and weighted (Markley et al. 2007), and the mean of
//! rigid transforms built on it.

use super::{Error, Quat, Real, RigidTransform, Rotation, Vec3, Vec4};

impl Rotation {
    /// The chordal L2 mean of rotations: the unit quaternion `q` maximising `Σ (q·qᵢ)²`, the
    /// top eigenvector of `Σ qᵢqᵢᵀ` (as scipy's `Rotation.mean`; F. L. Markley et al.,
    /// "Averaging Quaternions", J. Guidance, Control, and Dynamics 30(4), 2007).
    ///
    /// Signs of the inputs do not matter. The result is on the hemisphere of the first input.
    /// When the top eigenvalue is repeated the mean is not unique (e.g. two rotations a half
    /// turn apart); one of the candidates is returned, deterministically.
    ///
    /// # Errors
    /// As [`Rotation::weighted_mean`] (empty input).
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let rs = [Rotation::from_rotation_z(0.1), Rotation::from_rotation_z(0.3)];
    /// assert!(Rotation::mean(&rs).unwrap().approx_eq(Rotation::from_rotation_z(0.2), 1e-6));
    /// ```
    #[inline]
    pub fn mean(rotations: &[Rotation]) -> Result<Rotation, Error> {
        chordal_mean(rotations.iter().copied(), None)
    }

    /// The weighted chordal L2 mean: the top eigenvector of `Σ wᵢ qᵢqᵢᵀ` (see
    /// [`Rotation::mean`]).
    ///
    /// The 4x4 sum is accumulated in f64 (also in the f32 build) and diagonalised by cyclic
    /// Jacobi rotations (at most 16 sweeps; a 4x4 matrix needs 3 to 5). Weights are scaled by
    /// their largest, so any finite weights work. No heap.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if `weights.len() != rotations.len()`; [`Error::OutOfRange`]
    /// for an empty input, a negative weight, or a total weight of zero; [`Error::NonFinite`]
    /// for a NaN or infinite weight.
    ///
    /// ```
    /// use rot_core::Rotation;
    /// let rs = [Rotation::from_rotation_x(0.0), Rotation::from_rotation_x(1.0)];
    /// let m = Rotation::weighted_mean(&rs, &[1.0, 0.0]).unwrap();
    /// assert!(m.approx_eq(rs[0], 1e-6));
    /// assert!(Rotation::weighted_mean(&rs, &[1.0, -1.0]).is_err());
    /// ```
    pub fn weighted_mean(rotations: &[Rotation], weights: &[Real]) -> Result<Rotation, Error> {
        if weights.len() != rotations.len() {
            return Err(Error::LengthMismatch {
                expected: rotations.len(),
                found: weights.len(),
            });
        }
        chordal_mean(rotations.iter().copied(), Some(weights))
    }
}

impl RigidTransform {
    /// The mean of rigid transforms as scipy's `RigidTransform.mean` defines it: the rotation
    /// is the chordal L2 mean of the rotations ([`Rotation::mean`]), the translation the
    /// arithmetic mean of the translations.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for an empty input.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RigidTransform, Rotation};
    /// let a = RigidTransform::from_components(Vec3::new(0.0, 0.0, 0.0), Rotation::from_rotation_z(0.1))?;
    /// let b = RigidTransform::from_components(Vec3::new(2.0, 4.0, 0.0), Rotation::from_rotation_z(0.3))?;
    /// let m = RigidTransform::mean(&[a, b])?;
    /// assert!((m.translation() - Vec3::new(1.0, 2.0, 0.0)).length() < 1e-6);
    /// assert!(m.rotation().approx_eq(Rotation::from_rotation_z(0.2), 1e-6));
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    #[inline]
    pub fn mean(transforms: &[RigidTransform]) -> Result<RigidTransform, Error> {
        transform_mean(transforms, None)
    }

    /// The weighted mean of rigid transforms (scipy's `RigidTransform.mean(weights)`): the
    /// weighted chordal mean of the rotations ([`Rotation::weighted_mean`]) and the weighted
    /// mean `Σ wᵢ tᵢ / Σ wᵢ` of the translations.
    ///
    /// The translations are summed in `f64` (also in the `f32` build) as the convex
    /// combination `Σ (wᵢ/Σw) tᵢ`, so no partial sum exceeds the largest `|tᵢ|`.
    ///
    /// # Errors
    /// As [`Rotation::weighted_mean`]: [`Error::LengthMismatch`] if the lengths differ,
    /// [`Error::OutOfRange`] for an empty input, a negative weight or a total weight of zero,
    /// [`Error::NonFinite`] for a NaN or infinite weight.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, RigidTransform};
    /// let a = RigidTransform::from_translation(Vec3::new(0.0, 0.0, 0.0))?;
    /// let b = RigidTransform::from_translation(Vec3::new(4.0, 0.0, 0.0))?;
    /// let m = RigidTransform::weighted_mean(&[a, b], &[3.0, 1.0])?;
    /// assert_eq!(m.translation(), Vec3::new(1.0, 0.0, 0.0));
    /// assert!(RigidTransform::weighted_mean(&[a, b], &[0.0, 0.0]).is_err());
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    pub fn weighted_mean(
        transforms: &[RigidTransform],
        weights: &[Real],
    ) -> Result<RigidTransform, Error> {
        if weights.len() != transforms.len() {
            return Err(Error::LengthMismatch {
                expected: transforms.len(),
                found: weights.len(),
            });
        }
        transform_mean(transforms, Some(weights))
    }
}

/// The mean of transforms: [`chordal_mean`] of the rotations, the weighted mean of the
/// translations.
#[allow(clippy::useless_conversion, clippy::unnecessary_cast)]
fn transform_mean(
    transforms: &[RigidTransform],
    weights: Option<&[Real]>,
) -> Result<RigidTransform, Error> {
    let rotation = chordal_mean(transforms.iter().map(|t| t.rotation()), weights)?;
    // The weights are valid here (`chordal_mean` checked them): finite, >= 0, some > 0;
    // divided by the largest, their sum cannot overflow.
    let wmax = weights.map_or(1.0, |ws| ws.iter().fold(0.0, |m: Real, &w| m.max(w)));
    let weight = |i: usize| match weights {
        Some(ws) => ws.get(i).map_or(0.0, |&w| f64::from(w / wmax)),
        None => 1.0,
    };
    let total: f64 = (0..transforms.len()).map(weight).sum();
    let mut sum = [0.0f64; 3];
    for (i, t) in transforms.iter().enumerate() {
        let w = weight(i) / total;
        for (s, c) in sum.iter_mut().zip(t.translation().to_array()) {
            *s += w * f64::from(c);
        }
    }
    let translation = Vec3::new(sum[0] as Real, sum[1] as Real, sum[2] as Real);
    Ok(RigidTransform::from_components_unchecked(
        translation,
        rotation,
    ))
}

/// The weighted chordal L2 mean of `rotations` (weights checked here, the one place): the top
/// eigenvector of `Σ wᵢ qᵢqᵢᵀ`, on the hemisphere of the first rotation of non-zero weight.
#[allow(clippy::useless_conversion, clippy::unnecessary_cast)]
fn chordal_mean(
    rotations: impl ExactSizeIterator<Item = Rotation>,
    weights: Option<&[Real]>,
) -> Result<Rotation, Error> {
    if rotations.len() == 0 {
        return Err(Error::OutOfRange {
            what: "mean needs at least one rotation",
        });
    }
    let mut wmax: Real = 0.0;
    if let Some(ws) = weights {
        for &w in ws {
            if !w.is_finite() {
                return Err(Error::NonFinite);
            }
            if w < 0.0 {
                return Err(Error::OutOfRange {
                    what: "weights must be >= 0",
                });
            }
            wmax = wmax.max(w);
        }
        if wmax <= 0.0 {
            return Err(Error::OutOfRange {
                what: "total weight must be > 0",
            });
        }
    }
    let mut m = [[0.0f64; 4]; 4];
    let mut first: Option<[f64; 4]> = None;
    for (i, r) in rotations.enumerate() {
        let w = match weights {
            Some(ws) => match ws.get(i) {
                Some(&w) => f64::from(w / wmax),
                None => 0.0,
            },
            None => 1.0,
        };
        if w == 0.0 {
            continue;
        }
        let [x, y, z, qw] = r.to_xyzw();
        let q = [f64::from(x), f64::from(y), f64::from(z), f64::from(qw)];
        if first.is_none() {
            first = Some(q);
        }
        for (row, &qa) in m.iter_mut().zip(q.iter()) {
            for (cell, &qb) in row.iter_mut().zip(q.iter()) {
                *cell += w * qa * qb;
            }
        }
    }
    let v = crate::math::eigen::top_eigenvector4(m);
    let f = first.unwrap_or([0.0, 0.0, 0.0, 1.0]);
    let dot = v[0] * f[0] + v[1] * f[1] + v[2] * f[2] + v[3] * f[3];
    let sign = if dot < 0.0 { -1.0 } else { 1.0 };
    let q = Vec4::new(
        (sign * v[0]) as Real,
        (sign * v[1]) as Real,
        (sign * v[2]) as Real,
        (sign * v[3]) as Real,
    );
    Rotation::from_quat(Quat::from_vec4(q))
}
