//! Uniformly distributed random rotations (Shoemake's subgroup algorithm).
//!
//! Shoemake (1992), "Uniform random rotations", Graphics Gems III, pp. 124–132: three numbers
//! `u₁, u₂, u₃` uniform in `[0, 1)` give the unit quaternion
//! `(√(1−u₁) sin 2πu₂, √(1−u₁) cos 2πu₂, √u₁ sin 2πu₃, √u₁ cos 2πu₃)` (`[x, y, z, w]`), uniform
//! on the 3-sphere, so the rotation is uniform (Haar measure): its angle `θ` has the density
//! `(1 − cos θ)/π` on `[0, π]` and its axis is uniform on the sphere.
//!
//! This file is compiled once per precision (see `lib.rs`).

use super::{consts, Quat, Real, Rotation};
use crate::math;
use crate::Error;

impl Rotation {
    /// The uniformly distributed rotation of three numbers uniform in `[0, 1)` (Shoemake 1992).
    ///
    /// Deterministic: the same numbers give the same rotation, so any source of uniform numbers
    /// (a quasi-random sequence, a seeded generator of one's own) can drive it. The quaternion
    /// is unit to rounding (`|‖q‖ − 1| ≤ 2ε`). `tests/random.rs` checks the distribution by
    /// Kolmogorov-Smirnov tests of the angle and the axis.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN or infinite input, [`Error::OutOfRange`] for numbers outside
    /// `[0, 1)`.
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Rotation};
    /// let r = Rotation::from_uniform(0.0, 0.25, 0.0).unwrap(); // u₁ = 0: a half-turn in x-y
    /// assert!((r * Vec3::Z + Vec3::Z).length() < 1e-6);
    /// assert!(Rotation::from_uniform(1.0, 0.5, 0.5).is_err());
    /// ```
    pub fn from_uniform(u1: Real, u2: Real, u3: Real) -> Result<Rotation, Error> {
        for u in [u1, u2, u3] {
            if !u.is_finite() {
                return Err(Error::NonFinite);
            }
            if !(0.0..1.0).contains(&u) {
                return Err(Error::OutOfRange {
                    what: "uniform numbers must be in [0, 1)",
                });
            }
        }
        let (a, b) = (math::sqrt(1.0 - u1), math::sqrt(u1));
        let (s2, c2) = math::sin_cos(consts::TAU * u2);
        let (s3, c3) = math::sin_cos(consts::TAU * u3);
        Ok(Rotation::from_quat_unchecked(Quat::from_xyzw(
            a * s2,
            a * c2,
            b * s3,
            b * c3,
        )))
    }

    /// A uniformly distributed random rotation from `rng` (rand_core 0.10's `Rng`; feature
    /// `rand_core-0_10`): three `next_u64` draws, each turned into a number uniform in `[0, 1)`
    /// on the grid of this precision (`2⁻²⁴` in `f32`, `2⁻⁵³` in `f64`), then
    /// [`Rotation::from_uniform`].
    ///
    /// ```
    /// # #[cfg(feature = "rand_core-0_10")] {
    /// use rand_core_0_10 as rand_core;
    /// struct Counter(u64); // a toy generator; use a real one
    /// impl rand_core::TryRng for Counter {
    ///     type Error = core::convert::Infallible;
    ///     fn try_next_u32(&mut self) -> Result<u32, Self::Error> { Ok(self.try_next_u64()? as u32) }
    ///     fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
    ///         self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
    ///         Ok(self.0)
    ///     }
    ///     fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
    ///         for b in dst { *b = self.try_next_u64()? as u8 }
    ///         Ok(())
    ///     }
    /// }
    /// let r = rot_core::Rotation::random(&mut Counter(1));
    /// assert!((r.to_quat().length() - 1.0).abs() < 1e-6);
    /// # }
    /// ```
    #[cfg(feature = "rand_core-0_10")]
    #[must_use]
    pub fn random<R: rand_core_0_10::Rng + ?Sized>(rng: &mut R) -> Rotation {
        let bits = Real::MANTISSA_DIGITS;
        let scale = 1.0 / ((1u64 << bits) as Real);
        let mut u = || ((rng.next_u64() >> (64 - bits)) as Real) * scale;
        let (u1, u2, u3) = (u(), u(), u());
        // Each is an integer below 2^bits times 2^-bits: exactly in [0, 1).
        Rotation::from_uniform(u1, u2, u3).unwrap_or(Rotation::IDENTITY)
    }
}
