//! Flags shared by both precisions.

/// Where spherical coordinates are degenerate (the lecture's "longitude at the north pole").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SphericalSingularity {
    /// A regular point: `θ` and `φ` are both determined.
    None,
    /// On the polar axis (x = y = 0, r > 0): the azimuth is undefined and reported as 0.
    Pole,
    /// At the origin: both angles are undefined and reported as 0.
    Origin,
}

impl SphericalSingularity {
    /// True at a pole or at the origin, where at least one angle is undefined (reported as 0).
    #[inline]
    #[must_use]
    pub const fn is_singular(self) -> bool {
        !matches!(self, SphericalSingularity::None)
    }
}
