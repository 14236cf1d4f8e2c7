//! glTF 2.0 animation samplers for rotations (the specification's § 3.11 "Animations" and
//! Appendix C "Animation Sampler Interpolation Modes"), over keyframe data as a glTF buffer
//! stores it.

use super::{Error, Quat, Real, Rotation, Vec4};

/// A glTF animation sampler's `interpolation`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GltfInterpolation {
    /// `STEP`: the value of the key at or before the time.
    Step,
    /// `LINEAR`: for rotations, the specification's spherical linear interpolation.
    Linear,
    /// `CUBICSPLINE`: a cubic Hermite spline with the stored tangents.
    CubicSpline,
}

impl GltfInterpolation {
    /// The mode of the glTF JSON name `"STEP"`, `"LINEAR"` or `"CUBICSPLINE"` (exact, upper case,
    /// as the specification spells them).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for any other text.
    ///
    /// ```
    /// use rot_core::GltfInterpolation;
    /// assert_eq!(GltfInterpolation::from_name("CUBICSPLINE"), Ok(GltfInterpolation::CubicSpline));
    /// assert!(GltfInterpolation::from_name("linear").is_err());
    /// ```
    pub fn from_name(name: &str) -> Result<GltfInterpolation, Error> {
        match name {
            "STEP" => Ok(GltfInterpolation::Step),
            "LINEAR" => Ok(GltfInterpolation::Linear),
            "CUBICSPLINE" => Ok(GltfInterpolation::CubicSpline),
            _ => Err(Error::OutOfRange {
                what: "glTF interpolation must be STEP, LINEAR or CUBICSPLINE",
            }),
        }
    }
}

/// The output accessor of a rotation sampler as it lies in the buffer: quaternions `x, y, z, w`
/// (for `CUBICSPLINE`, per key the in-tangent, the value and the out-tangent, 12 components),
/// as floats or as normalized signed integers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GltfOutput<'a> {
    /// `componentType` FLOAT (5126).
    Float(&'a [f32]),
    /// `componentType` BYTE (5120), `normalized`: `c` reads as `max(c / 127, −1)`.
    Byte(&'a [i8]),
    /// `componentType` SHORT (5122), `normalized`: `c` reads as `max(c / 32767, −1)`.
    Short(&'a [i16]),
}

impl GltfOutput<'_> {
    fn len(&self) -> usize {
        match self {
            GltfOutput::Float(v) => v.len(),
            GltfOutput::Byte(v) => v.len(),
            GltfOutput::Short(v) => v.len(),
        }
    }

    /// Component `i` as the specification reads it (0 out of range, which callers never ask).
    #[inline]
    #[allow(clippy::useless_conversion)] // `Real::from(f32)` widens in f64 only
    fn get(&self, i: usize) -> Real {
        match self {
            GltfOutput::Float(v) => v.get(i).map_or(0.0, |&c| Real::from(c)),
            GltfOutput::Byte(v) => v.get(i).map_or(0.0, |&c| (Real::from(c) / 127.0).max(-1.0)),
            GltfOutput::Short(v) => v
                .get(i)
                .map_or(0.0, |&c| (Real::from(c) / 32767.0).max(-1.0)),
        }
    }

    /// The 4 components from `4·i` on, as a quaternion vector `(x, y, z, w)`.
    #[inline]
    fn quat(&self, i: usize) -> Vec4 {
        let b = 4 * i;
        Vec4::new(
            self.get(b),
            self.get(b + 1),
            self.get(b + 2),
            self.get(b + 3),
        )
    }
}

/// A glTF 2.0 animation sampler targeting a node's `rotation`, over borrowed keyframe data:
/// `times` as the input accessor stores them (seconds, `f32`), the output accessor as
/// [`GltfOutput`]. Evaluated exactly as the specification's Appendix C defines the modes, in
/// this module's precision.
///
/// * **`STEP`**: the key at or before the time.
/// * **`LINEAR`**: the specification's slerp,
///   `v = sin(a(1 − t))/sin a · v_k + s · sin(a t)/sin a · v_k+1` with `a = acos|v_k · v_k+1|` and `s` the sign of the dot product (so it takes the
///   **short way**, as its implementation note says), between the keys normalised
///   ([`Rotation::slerp`], the same formula in a form accurate for small and large `a`; `s = +1`
///   for a dot product of 0).
/// * **`CUBICSPLINE`**: the Hermite cubic in R⁴,
///   `v = (2t³ − 3t² + 1) v_k + t_d (t³ − 2t² + t) b_k + (−2t³ + 3t²) v_k+1 + t_d (t³ − t²) a_k+1`
///   (`t_d` the key interval, `a`, `b` the in- and out-tangents), on the stored components as they are, and only the result normalised (the
///   specification's "MUST be normalized"): no key or tangent is flipped or normalised first.
///
/// Here `t = (t_c − t_k)/t_d` for `t_k < t_c < t_k+1`. At a key's time the key is returned (as
/// the specification says, "used as-is"; normalised, to be a rotation). Before the first and
/// after the last key the first or the last key is returned (clamped); a NaN time gives the
/// first key.
///
/// ```
/// use rot_core::{GltfInterpolation, GltfOutput, GltfSampler, Rotation};
/// let times = [0.0f32, 1.0];
/// let h = core::f32::consts::FRAC_1_SQRT_2;
/// let xyzw = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, h, h]; // identity, then 90° about z
/// let s = GltfSampler::new(GltfInterpolation::Linear, &times, GltfOutput::Float(&xyzw))?;
/// assert!(s.sample(0.5)?.approx_eq(Rotation::from_rotation_z(0.785_398_2), 1e-6));
/// assert!(s.sample(7.0)?.approx_eq(Rotation::from_rotation_z(1.570_796_3), 1e-6)); // clamped
/// # Ok::<(), rot_core::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GltfSampler<'a> {
    interpolation: GltfInterpolation,
    times: &'a [f32],
    output: GltfOutput<'a>,
}

impl<'a> GltfSampler<'a> {
    /// A sampler over `times` and `output` (borrowed, not copied).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] if `output` does not hold 4 components per key (12 for
    /// `CUBICSPLINE`; `expected` is that count); [`Error::OutOfRange`] for no keys, fewer than
    /// two keys with `CUBICSPLINE`, or times not strictly increasing; [`Error::NonFinite`] for a
    /// NaN or infinite time or output component; [`Error::ZeroNorm`] for a key value whose four
    /// components are zero (it is no rotation).
    ///
    /// ```
    /// use rot_core::{Error, GltfInterpolation, GltfOutput, GltfSampler};
    /// let values = [0i16, 0, 0, 32767, 0, 0, 0, 32767];
    /// let bad_times = [1.0f32, 1.0];
    /// assert!(matches!(
    ///     GltfSampler::new(GltfInterpolation::Step, &bad_times, GltfOutput::Short(&values)),
    ///     Err(Error::OutOfRange { .. })
    /// ));
    /// ```
    pub fn new(
        interpolation: GltfInterpolation,
        times: &'a [f32],
        output: GltfOutput<'a>,
    ) -> Result<GltfSampler<'a>, Error> {
        let n = times.len();
        let per_key = match interpolation {
            GltfInterpolation::CubicSpline => 12,
            _ => 4,
        };
        if n == 0 {
            return Err(Error::OutOfRange {
                what: "a glTF sampler needs at least one key",
            });
        }
        if interpolation == GltfInterpolation::CubicSpline && n < 2 {
            return Err(Error::OutOfRange {
                what: "a CUBICSPLINE glTF sampler needs at least two keys",
            });
        }
        let expected = n.saturating_mul(per_key);
        if output.len() != expected {
            return Err(Error::LengthMismatch {
                expected,
                found: output.len(),
            });
        }
        if times.iter().any(|t| !t.is_finite()) {
            return Err(Error::NonFinite);
        }
        if let GltfOutput::Float(v) = output {
            if v.iter().any(|c| !c.is_finite()) {
                return Err(Error::NonFinite);
            }
        }
        // The times are finite here, so `≤` is the negation of `>`.
        if times.windows(2).any(|w| w[1] <= w[0]) {
            return Err(Error::OutOfRange {
                what: "glTF key times must be strictly increasing",
            });
        }
        let sampler = GltfSampler {
            interpolation,
            times,
            output,
        };
        for k in 0..n {
            if sampler.value(k) == Vec4::ZERO {
                return Err(Error::ZeroNorm);
            }
        }
        Ok(sampler)
    }

    /// The interpolation mode.
    #[inline]
    #[must_use]
    pub fn interpolation(&self) -> GltfInterpolation {
        self.interpolation
    }

    /// The key times.
    #[inline]
    #[must_use]
    pub fn times(&self) -> &'a [f32] {
        self.times
    }

    /// The output data.
    #[inline]
    #[must_use]
    pub fn output(&self) -> GltfOutput<'a> {
        self.output
    }

    /// Key `k`'s value as stored (decoded, not normalised).
    fn value(&self, k: usize) -> Vec4 {
        match self.interpolation {
            GltfInterpolation::CubicSpline => self.output.quat(3 * k + 1),
            _ => self.output.quat(k),
        }
    }

    /// Key `k`'s value normalised (the keys are checked non-zero and finite).
    fn key(&self, k: usize) -> Result<Rotation, Error> {
        Rotation::from_quat(Quat::from_vec4(self.value(k)))
    }

    /// The sampler's rotation at time `t` (seconds, as the key times).
    ///
    /// # Errors
    /// [`Error::ZeroNorm`] (or [`Error::NonFinite`]) if a `CUBICSPLINE` cubic passes through
    /// the zero quaternion (or overflows) at `t`, where the specification's result has no
    /// direction to normalise; `STEP` and `LINEAR` samplers never fail.
    #[allow(clippy::useless_conversion)] // `Real::from(f32)` widens in f64 only
    pub fn sample(&self, t: Real) -> Result<Rotation, Error> {
        let n = self.times.len();
        let time = |k: usize| self.times.get(k).map_or(0.0, |&x| Real::from(x));
        // Number of key times ≤ t (0 before the first key or for NaN).
        let count = self.times.partition_point(|&x| Real::from(x) <= t);
        if count == 0 {
            return self.key(0);
        }
        let k = count - 1;
        if k + 1 >= n || time(k) == t {
            return self.key(k);
        }
        let (t0, t1) = (time(k), time(k + 1));
        let td = t1 - t0;
        let u = (t - t0) / td;
        match self.interpolation {
            GltfInterpolation::Step => self.key(k),
            GltfInterpolation::Linear => Ok(self.key(k)?.slerp(self.key(k + 1)?, u)),
            GltfInterpolation::CubicSpline => {
                let vk = self.output.quat(3 * k + 1);
                let bk = self.output.quat(3 * k + 2);
                let vn = self.output.quat(3 * k + 4);
                let an = self.output.quat(3 * k + 3);
                let (u2, u3) = (u * u, u * u * u);
                let v = (2.0 * u3 - 3.0 * u2 + 1.0) * vk
                    + td * (u3 - 2.0 * u2 + u) * bk
                    + (-2.0 * u3 + 3.0 * u2) * vn
                    + td * (u3 - u2) * an;
                Rotation::from_quat(Quat::from_vec4(v))
            }
        }
    }
}
