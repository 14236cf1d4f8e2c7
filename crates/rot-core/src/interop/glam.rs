//! Conversions with the glam versions that rot-core is not built on (features `glam-0_29` to
//! `glam-0_33`), so that a program pinned to one of them can pass its own glam types.
//!
//! Their types have the same layout and order as rot-core's glam types (quaternions
//! `[x, y, z, w]`, matrices by columns), so each conversion copies the numbers through an array
//! and hands them to the rot API that rot-core's own glam type goes to.

/// The conversions with one glam version (`$glam`, the name of the renamed dependency) for one
/// precision: rot's types of module `crate::$p` against that glam's `$Quat`, `$Mat2`, ...
macro_rules! glam_conversions {
    ($glam:ident, $p:ident:
     $Quat:ident, $Mat2:ident, $Mat3:ident, $Mat4:ident, $Vec2:ident, $Vec3:ident) => {
        const _: () = {
            use crate::$p::{Mat2, Mat3, Quat, Rotation, Rotation2, Vec2, Vec3};
            use crate::Error;
            use core::ops::Mul;

            impl From<Rotation> for $glam::$Quat {
                /// The unit quaternion, bit for bit [`Rotation::to_quat`].
                #[inline]
                fn from(r: Rotation) -> $glam::$Quat {
                    $glam::$Quat::from_array(r.to_xyzw())
                }
            }

            impl TryFrom<$glam::$Quat> for Rotation {
                type Error = Error;
                /// As [`Rotation::from_quat`]: normalises (a unit quaternion is kept bit for
                /// bit), refuses zero ([`Error::ZeroNorm`]) and NaN or infinite components
                /// ([`Error::NonFinite`]).
                #[inline]
                fn try_from(q: $glam::$Quat) -> Result<Rotation, Error> {
                    Rotation::from_quat(Quat::from_array(q.to_array()))
                }
            }

            impl From<Rotation> for $glam::$Mat3 {
                /// The rotation matrix, bit for bit [`Rotation::to_matrix`].
                #[inline]
                fn from(r: Rotation) -> $glam::$Mat3 {
                    $glam::$Mat3::from_cols_array(&r.to_matrix().to_cols_array())
                }
            }

            impl TryFrom<$glam::$Mat3> for Rotation {
                type Error = Error;
                /// As [`Rotation::from_matrix`]: refuses matrices farther from orthonormal than
                /// [`Rotation::ORTHONORMAL_TOLERANCE`] ([`Error::NotOrthonormal`]), reflections
                /// ([`Error::Reflection`]) and non-finite entries ([`Error::NonFinite`]).
                #[inline]
                fn try_from(m: $glam::$Mat3) -> Result<Rotation, Error> {
                    Rotation::from_matrix(Mat3::from_cols_array(&m.to_cols_array()))
                }
            }

            impl From<Rotation> for $glam::$Mat4 {
                /// The 4x4 homogeneous rotation matrix, bit for bit [`Rotation::to_mat4`].
                #[inline]
                fn from(r: Rotation) -> $glam::$Mat4 {
                    $glam::$Mat4::from_cols_array(&r.to_mat4().to_cols_array())
                }
            }

            impl Mul<$glam::$Vec3> for Rotation {
                type Output = $glam::$Vec3;
                /// Rotates a vector: `r * v` is `R v`, bit for bit [`Rotation::rotate`].
                #[inline]
                fn mul(self, v: $glam::$Vec3) -> $glam::$Vec3 {
                    $glam::$Vec3::from_array(self.rotate(Vec3::from_array(v.to_array())).to_array())
                }
            }

            impl From<Rotation2> for $glam::$Mat2 {
                /// The 2x2 rotation matrix, bit for bit [`Rotation2::to_matrix`].
                #[inline]
                fn from(r: Rotation2) -> $glam::$Mat2 {
                    $glam::$Mat2::from_cols_array(&r.to_matrix().to_cols_array())
                }
            }

            impl TryFrom<$glam::$Mat2> for Rotation2 {
                type Error = Error;
                /// As [`Rotation2::from_matrix`]: refuses matrices farther from orthonormal than
                /// [`Rotation::ORTHONORMAL_TOLERANCE`] ([`Error::NotOrthonormal`]), reflections
                /// ([`Error::Reflection`]) and non-finite entries ([`Error::NonFinite`]).
                #[inline]
                fn try_from(m: $glam::$Mat2) -> Result<Rotation2, Error> {
                    Rotation2::from_matrix(Mat2::from_cols_array(&m.to_cols_array()))
                }
            }

            impl Mul<$glam::$Vec2> for Rotation2 {
                type Output = $glam::$Vec2;
                /// Rotates a vector, bit for bit [`Rotation2::rotate`].
                #[inline]
                fn mul(self, v: $glam::$Vec2) -> $glam::$Vec2 {
                    $glam::$Vec2::from_array(self.rotate(Vec2::from_array(v.to_array())).to_array())
                }
            }
        };
    };
    ($glam:ident) => {
        glam_conversions!($glam, f32: Quat, Mat2, Mat3, Mat4, Vec2, Vec3);
        glam_conversions!($glam, f64: DQuat, DMat2, DMat3, DMat4, DVec2, DVec3);
    };
}

#[cfg(feature = "glam-0_29")]
glam_conversions!(glam_0_29);
#[cfg(feature = "glam-0_30")]
glam_conversions!(glam_0_30);
#[cfg(feature = "glam-0_31")]
glam_conversions!(glam_0_31);
#[cfg(feature = "glam-0_32")]
glam_conversions!(glam_0_32);
#[cfg(feature = "glam-0_33")]
glam_conversions!(glam_0_33);
