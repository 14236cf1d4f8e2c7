//! Keyframe splines over borrowed slices: squad through every key (C1), or scipy's piecewise
//! slerp; and aligning the keys' hemispheres.

use super::slerp::arc;
use super::squad::{helper, squad_blend};
use super::{align, arc_poly, rot, v4, Error, Real, Rotation, Vec4};

/// Takes every key onto the hemisphere of the one before it (`keys[i]·keys[i−1] ≥ 0`), in
/// place, so that a sequence of quaternions is continuous as 4-vectors. The rotations do not
/// change.
///
/// Interpolation does not need this ([`Spline`] and [`Rotation::slerp`] align as they go), but
/// quaternions sampled from an aligned spline then never change sign at a keyframe.
pub fn align_hemispheres(keys: &mut [Rotation]) {
    let mut prev: Option<Vec4> = None;
    for k in keys.iter_mut() {
        let q = v4(*k);
        let q = match prev {
            Some(p) => align(p, q),
            None => q,
        };
        *k = rot(q);
        prev = Some(q);
    }
}

/// Keyframe interpolation of rotations over borrowed slices: squad (smooth) or piecewise slerp
/// (scipy's `Slerp`), evaluated at any time with no heap and no precomputation.
///
/// # Choosing an interpolation (and what it costs)
///
/// | method | path | speed along it | at the keys | cost per sample |
/// |---|---|---|---|---|
/// | [`Rotation::nlerp`] | the great arc | uneven: 0.64×–1.27× the mean for a half turn, within 0.5 % for 20° | — | a blend of the two quaternions and a normalisation (one square root, divisions) |
/// | [`Rotation::slerp`], [`Rotation::slerp_fast`] | the great arc | constant | — | a dot product, a square root, a division, two polynomials of 5 terms (`f32`; 16 in `f64`) and a weighted sum; no trigonometry |
/// | [`Spline::slerp`] | great arcs through the keys | constant per segment | C0: the angular velocity jumps | a binary search over the key times and one slerp |
/// | [`Spline::squad`] | a smooth curve through the keys | smoothly varying | C1: continuous angular velocity | a binary search, 2 helpers (4 logarithms, 2 exponentials) and 3 slerps; with helpers precomputed by [`Spline::helper`], [`Rotation::squad`] costs 3 slerps |
/// | [`Rotation::mean`] | — | — | — | one pass accumulating `Σ wᵢ qᵢqᵢᵀ` (a 4x4 outer product per rotation, in `f64`) and a 4x4 Jacobi eigen solve |
///
/// * **nlerp** when the steps are small (per-frame blending, smoothing filters): within a
///   few degrees it is indistinguishable from slerp, and it is the cheapest.
/// * **slerp** for a transition between two orientations at constant angular speed (camera
///   moves; "turn to face" with [`Rotation::rotate_towards`]). `slerp_fast` is the same
///   kernel without the extrapolation branch, for batches and firmware.
/// * **[`Spline::slerp`]** to resample recorded keyframes as scipy's `Slerp` does (constant
///   speed on each segment, an abrupt change of angular velocity at each key).
/// * **[`Spline::squad`]** for animation through several keys: it passes through every key and
///   its angular velocity is continuous across keys, also for uneven key times.
/// * **[`Rotation::mean`]** to average noisy measurements of one orientation.
///
/// # Semantics
///
/// Keys are `(times[i], keys[i])` with strictly increasing finite times. At a key's time the
/// result is that key exactly. Outside `[times[0], times[last]]` the spline is **clamped**: it
/// returns the first or last key (a NaN time gives the first key). A single key gives that key
/// everywhere. The quaternion signs of the keys do not matter (each segment aligns its
/// neighbours), but the sign of the output follows the keys as given, so it can flip at a key;
/// call [`align_hemispheres`] on the keys first for a sign-continuous output.
///
/// Squad helpers come from [`Rotation::squad_intermediate_timed`] with the neighbouring keys'
/// times (so the spline is C1 in time, not only in the segment parameter); the first and last
/// key are their own helpers (the first and last segment start and end like a slerp between
/// their keys; with two keys the squad spline is the slerp).
///
/// ```
/// use rot_core::{Rotation, Spline};
/// let times = [0.0, 1.0, 3.0];
/// let keys = [
///     Rotation::IDENTITY,
///     Rotation::from_rotation_z(1.0),
///     Rotation::from_rotation_x(1.0),
/// ];
/// let spline = Spline::new(&times, &keys).unwrap();
/// assert_eq!(spline.squad(1.0), keys[1]);
/// assert_eq!(spline.squad(-5.0), keys[0]); // clamped
/// let halfway = spline.slerp(0.5); // scipy's Slerp
/// assert!(halfway.approx_eq(Rotation::from_rotation_z(0.5), 1e-6));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spline<'a> {
    times: &'a [Real],
    keys: &'a [Rotation],
}

impl<'a> Spline<'a> {
    /// A spline through the keys `keys[i]` at `times[i]` (borrowed, not copied).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if the slices differ in length (`expected` is
    /// `times.len()`); [`Error::OutOfRange`] for no keys or times that are not strictly
    /// increasing (or whose differences overflow); [`Error::NonFinite`] for a NaN or infinite
    /// time.
    pub fn new(times: &'a [Real], keys: &'a [Rotation]) -> Result<Spline<'a>, Error> {
        if times.len() != keys.len() {
            return Err(Error::LengthMismatch {
                expected: times.len(),
                found: keys.len(),
            });
        }
        if times.is_empty() {
            return Err(Error::OutOfRange {
                what: "a spline needs at least one key",
            });
        }
        if times.iter().any(|t| !t.is_finite()) {
            return Err(Error::NonFinite);
        }
        for w in times.windows(2) {
            let d = w[1] - w[0];
            if !(d > 0.0 && d.is_finite()) {
                return Err(Error::OutOfRange {
                    what: "key times must be strictly increasing (with finite differences)",
                });
            }
        }
        Ok(Spline { times, keys })
    }

    /// The key times.
    #[inline]
    #[must_use]
    pub fn times(&self) -> &'a [Real] {
        self.times
    }

    /// The keys.
    #[inline]
    #[must_use]
    pub fn keys(&self) -> &'a [Rotation] {
        self.keys
    }

    /// The segment containing time `t` and the position in it: `(i, h)` with
    /// `times[i] ≤ t ≤ times[i + 1]` and `h = (t − times[i]) / (times[i + 1] − times[i])` in
    /// `[0, 1]`. Clamped: before the first key `(0, 0.0)`; at or after the last key
    /// `(last, 0.0)` with `last = times.len() − 1` (there is no segment after it); NaN gives
    /// `(0, 0.0)`. Binary search, `O(log n)`.
    #[must_use]
    pub fn locate(&self, t: Real) -> (usize, Real) {
        let n = self.times.len();
        // Number of times ≤ t; 0 for t before the first key or NaN.
        let count = self.times.partition_point(|&x| x <= t);
        if count == 0 {
            return (0, 0.0);
        }
        let i = count - 1;
        if i + 1 >= n {
            return (n.saturating_sub(1), 0.0);
        }
        match (self.times.get(i), self.times.get(i + 1)) {
            (Some(&t0), Some(&t1)) => {
                let h = (t - t0) / (t1 - t0);
                #[allow(clippy::manual_clamp)]
                let h = h.max(0.0).min(1.0);
                (i, h)
            }
            _ => (i, 0.0),
        }
    }

    /// Key `i` as a 4-vector (the identity if out of range, which callers never ask for).
    fn key(&self, i: usize) -> Vec4 {
        self.keys.get(i).map_or(Vec4::W, |r| v4(*r))
    }

    fn time(&self, i: usize) -> Real {
        self.times.get(i).copied().unwrap_or(0.0)
    }

    /// The timed squad helper of key `i` given that key as the 4-vector `q` (possibly negated).
    fn helper_at(&self, i: usize, q: Vec4) -> Vec4 {
        let last = self.keys.len().saturating_sub(1);
        if i == 0 || i >= last {
            return q;
        }
        let p = align(q, self.key(i - 1));
        let n = align(q, self.key(i + 1));
        let dt_prev = self.time(i) - self.time(i - 1);
        let dt_next = self.time(i + 1) - self.time(i);
        helper(p, q, n, dt_prev, dt_next)
    }

    /// The squad helper ("intermediate") rotation of key `i`, as [`Spline::squad`] uses it, or
    /// `None` if `i` is out of range: [`Rotation::squad_intermediate_timed`] of the neighbours
    /// with their time spacings, and the key itself for the first and last key.
    ///
    /// For hot loops over a fixed spline, compute these once per key and call
    /// `keys[i].squad(helper[i], helper[i + 1], keys[i + 1], h)` with `(i, h)` from
    /// [`Spline::locate`]: the same result, without the helpers' logarithms and exponentials in
    /// every sample.
    #[inline]
    #[must_use]
    pub fn helper(&self, i: usize) -> Option<Rotation> {
        self.keys.get(i).map(|k| rot(self.helper_at(i, v4(*k))))
    }

    /// The squad spline at time `t` (C1 through every key; see the type's documentation).
    ///
    /// ```
    /// use rot_core::{Rotation, Spline};
    /// let times = [0.0, 0.5, 2.0, 2.5];
    /// let keys = [0.0, 1.0, 0.5, 2.0].map(Rotation::from_rotation_y);
    /// let s = Spline::new(&times, &keys).unwrap();
    /// for (t, k) in times.iter().zip(&keys) {
    ///     assert_eq!(s.squad(*t), *k);
    /// }
    /// ```
    #[must_use]
    pub fn squad(&self, t: Real) -> Rotation {
        let (i, h) = self.locate(t);
        let q0 = self.key(i);
        if h == 0.0 || i + 1 >= self.keys.len() {
            return rot(q0);
        }
        let q1 = align(q0, self.key(i + 1));
        let s0 = self.helper_at(i, q0);
        let s1 = align(q1, self.helper_at(i + 1, q1));
        let inner = arc(q0, q1, h);
        let outer = arc(align(q0, s0), s1, h);
        squad_blend(inner, outer, 2.0 * h * (1.0 - h))
    }

    /// Piecewise slerp between consecutive keys at time `t`: scipy's
    /// `scipy.spatial.transform.Slerp`, which interpolates the rotation vector of the relative
    /// rotation, `rᵢ · exp(h · rotvec(rᵢ⁻¹ rᵢ₊₁))` — the same rotation as the short-way
    /// [`Rotation::slerp`] used here. Continuous, constant angular velocity on each segment,
    /// clamped outside the key times (scipy raises an error there instead).
    #[inline]
    #[must_use]
    pub fn slerp(&self, t: Real) -> Rotation {
        let (i, h) = self.locate(t);
        let q0 = self.key(i);
        if h == 0.0 || i + 1 >= self.keys.len() {
            return rot(q0);
        }
        rot(arc_poly(q0, align(q0, self.key(i + 1)), h))
    }
}
