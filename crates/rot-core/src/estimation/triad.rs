//! The attitude from one accelerometer and one magnetometer reading (TRIAD),
//! [`Rotation::from_gravity_and_field`], as [`Rotation::align_vectors`] with an infinite weight
//! on gravity (its infinitely weighted branch, called directly).

use super::super::{Real, Rotation, Vec3};
use super::align::about_primary;
use crate::math;
use crate::{Axes, Direction, Error};

/// The components, in the axes `world`, of the unit vector pointing in the direction `d`.
fn unit_in(world: Axes, d: Direction) -> Vec3 {
    let c = world.directions().map(|axis| {
        if axis == d {
            1.0
        } else if axis == d.opposite() {
            -1.0
        } else {
            0.0
        }
    });
    Vec3::new(c[0], c[1], c[2])
}

impl Rotation {
    /// The attitude (body → world) from one accelerometer and one magnetometer reading, both in
    /// body axes, with the world expressed in the axes `world` ([`Axes::NED`], [`Axes::ENU`], or
    /// any other right-handed world [`Axes`]); `declination` in radians, east positive (the
    /// angle from true north to magnetic north, turning toward east).
    ///
    /// The accelerometer reads **specific force**: at rest it measures `+g` pointing **up**
    /// (an accelerometer lying flat reads `+9.81` on its upward axis). Only directions matter,
    /// so the units of both readings are free. The result `R` turns the reading `accel` onto
    /// the world's up direction exactly, and then turns about up so that the horizontal part of
    /// `mag` points to magnetic north (`cos D·north + sin D·east`); the vertical part of the
    /// field (the dip) does not enter. This is TRIAD (Black, 1964) computed as
    /// [`Rotation::align_vectors`]`([up, magnetic north], [accel, mag], [∞, 1])`: one code
    /// path. A reading taken while accelerating gives the attitude of the apparent vertical.
    ///
    /// Accuracy: the tilt within a few `ε`; the heading within about `ε / sin θ`, `θ` the
    /// angle between the field and gravity.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN or infinite reading or declination; [`Error::ZeroNorm`]
    /// for a zero reading; [`Error::Degenerate`] for a field parallel to gravity (its part
    /// perpendicular to `accel` at most `32ε·|mag|`), which leaves the heading free;
    /// [`Error::InvalidAxes`] for left-handed `world` axes (no rotation takes right-handed body
    /// axes to them; re-express the attitude afterwards with [`Rotation::reexpress`]).
    ///
    /// ```
    /// use rot_core::{glam::Vec3, Axes, Rotation};
    /// // Level, facing east, in NED: the body's x axis (forward) points east.
    /// let truth = Rotation::from_rotation_z(core::f32::consts::FRAC_PI_2);
    /// let up_ned = Vec3::new(0.0, 0.0, -1.0);
    /// let field_ned = Vec3::new(0.6, 0.0, 0.8); // north and downward
    /// let accel = truth.inverse() * (9.81 * up_ned);
    /// let mag = truth.inverse() * field_ned;
    /// let r = Rotation::from_gravity_and_field(accel, mag, Axes::NED, 0.0)?;
    /// assert!(r.angle_to(truth) < 1e-6);
    /// # Ok::<(), rot_core::Error>(())
    /// ```
    pub fn from_gravity_and_field(
        accel: Vec3,
        mag: Vec3,
        world: Axes,
        declination: Real,
    ) -> Result<Rotation, Error> {
        if !accel.is_finite() || !mag.is_finite() || !declination.is_finite() {
            return Err(Error::NonFinite);
        }
        if accel == Vec3::ZERO || mag == Vec3::ZERO {
            return Err(Error::ZeroNorm);
        }
        if world.is_left_handed() {
            return Err(Error::InvalidAxes {
                reason: "the world axes must be right-handed",
            });
        }
        let up = unit_in(world, Direction::Up);
        let (s, c) = math::sin_cos(declination);
        let north = unit_in(world, Direction::NORTH) * c + unit_in(world, Direction::EAST) * s;
        // `align_vectors`' infinitely weighted branch, reached directly: the targets are unit
        // vectors with a component of 1 (`up`), the sources are divided by their largest
        // component, as `align_vectors` divides them.
        let sb = accel.abs().max_element().max(mag.abs().max_element());
        match about_primary(up, accel, core::iter::once((north, mag / sb, 1.0))) {
            Err(Error::Degenerate { .. }) => Err(Error::Degenerate {
                reason: "the magnetic field is parallel to gravity",
            }),
            result => result,
        }
    }
}
