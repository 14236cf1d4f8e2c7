//! The chordal L2 mean of rotations, plain and weighted (Markley et al. 2007).

use super::{Error, Quat, Real, Rotation, Vec4};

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
        weighted_mean_impl(rotations, None)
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
        weighted_mean_impl(rotations, Some(weights))
    }
}

#[allow(clippy::useless_conversion, clippy::unnecessary_cast)]
fn weighted_mean_impl(rotations: &[Rotation], weights: Option<&[Real]>) -> Result<Rotation, Error> {
    if rotations.is_empty() {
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
    for (i, r) in rotations.iter().enumerate() {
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
