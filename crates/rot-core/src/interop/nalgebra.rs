//! Conversions with nalgebra 0.35 (feature `nalgebra-0_35`): `UnitQuaternion`, `Quaternion`,
//! `Rotation3`, `Matrix3`, `Vector3` and, in 2D, `UnitComplex`, `Rotation2`, `Matrix2`,
//! `Vector2`.
//!
//! nalgebra's quaternion stores `[x, y, z, w]` as rot's does (its constructor takes `w` first),
//! and its matrices store columns as glam's do, so each conversion copies the numbers and hands
//! them to the rot API that rot's own glam type goes to. nalgebra's "unit" types can hold
//! anything (`new_unchecked`, `from_matrix_unchecked`, drift), so they are checked like the
//! others.

/// The conversions with nalgebra (`$na`, the name of the renamed dependency) for one precision:
/// rot's types of module `crate::$p`.
macro_rules! nalgebra_conversions {
    ($na:ident, $p:ident) => {
        const _: () = {
            use crate::$p::{Mat2, Mat3, Quat, Real, Rotation, Rotation2, Vec2, Vec3};
            use crate::Error;
            use core::ops::Mul;

            /// The quaternion `[x, y, z, w]` of nalgebra's quaternion.
            #[inline]
            fn quat(q: &$na::Quaternion<Real>) -> Quat {
                let c = &q.coords;
                Quat::from_xyzw(c.x, c.y, c.z, c.w)
            }

            /// nalgebra's quaternion of `r`, bit for bit.
            #[inline]
            fn quaternion(r: Rotation) -> $na::Quaternion<Real> {
                let [x, y, z, w] = r.to_xyzw();
                $na::Quaternion::new(w, x, y, z)
            }

            impl From<Rotation> for $na::UnitQuaternion<Real> {
                /// The unit quaternion, bit for bit [`Rotation::to_quat`].
                #[inline]
                fn from(r: Rotation) -> $na::UnitQuaternion<Real> {
                    $na::UnitQuaternion::new_unchecked(quaternion(r))
                }
            }

            impl TryFrom<$na::UnitQuaternion<Real>> for Rotation {
                type Error = Error;
                /// As [`Rotation::from_quat`]: normalises (a unit quaternion is kept bit for
                /// bit), refuses zero ([`Error::ZeroNorm`]) and NaN or infinite components
                /// ([`Error::NonFinite`]).
                #[inline]
                fn try_from(q: $na::UnitQuaternion<Real>) -> Result<Rotation, Error> {
                    Rotation::from_quat(quat(q.as_ref()))
                }
            }

            impl From<Rotation> for $na::Quaternion<Real> {
                /// The unit quaternion, bit for bit [`Rotation::to_quat`].
                #[inline]
                fn from(r: Rotation) -> $na::Quaternion<Real> {
                    quaternion(r)
                }
            }

            impl TryFrom<$na::Quaternion<Real>> for Rotation {
                type Error = Error;
                /// As [`Rotation::from_quat`]: normalises, refuses zero ([`Error::ZeroNorm`])
                /// and NaN or infinite components ([`Error::NonFinite`]).
                #[inline]
                fn try_from(q: $na::Quaternion<Real>) -> Result<Rotation, Error> {
                    Rotation::from_quat(quat(&q))
                }
            }

            impl From<Rotation> for $na::Matrix3<Real> {
                /// The rotation matrix, bit for bit [`Rotation::to_matrix`].
                #[inline]
                fn from(r: Rotation) -> $na::Matrix3<Real> {
                    $na::Matrix3::from(r.to_matrix().to_cols_array_2d())
                }
            }

            impl TryFrom<$na::Matrix3<Real>> for Rotation {
                type Error = Error;
                /// As [`Rotation::from_matrix`]: refuses matrices farther from orthonormal than
                /// [`Rotation::ORTHONORMAL_TOLERANCE`] ([`Error::NotOrthonormal`]), reflections
                /// ([`Error::Reflection`]) and non-finite entries ([`Error::NonFinite`]).
                #[inline]
                fn try_from(m: $na::Matrix3<Real>) -> Result<Rotation, Error> {
                    Rotation::from_matrix(Mat3::from_cols_array_2d(&m.into()))
                }
            }

            impl From<Rotation> for $na::Rotation3<Real> {
                /// The rotation matrix, bit for bit [`Rotation::to_matrix`].
                #[inline]
                fn from(r: Rotation) -> $na::Rotation3<Real> {
                    $na::Rotation3::from_matrix_unchecked(r.into())
                }
            }

            impl TryFrom<$na::Rotation3<Real>> for Rotation {
                type Error = Error;
                /// As [`Rotation::from_matrix`] of its matrix: refuses matrices farther from
                /// orthonormal than [`Rotation::ORTHONORMAL_TOLERANCE`]
                /// ([`Error::NotOrthonormal`]), reflections ([`Error::Reflection`]) and
                /// non-finite entries ([`Error::NonFinite`]).
                #[inline]
                fn try_from(m: $na::Rotation3<Real>) -> Result<Rotation, Error> {
                    Rotation::try_from(m.into_inner())
                }
            }

            impl Mul<$na::Vector3<Real>> for Rotation {
                type Output = $na::Vector3<Real>;
                /// Rotates a vector: `r * v` is `R v`, bit for bit [`Rotation::rotate`].
                #[inline]
                fn mul(self, v: $na::Vector3<Real>) -> $na::Vector3<Real> {
                    let w = self.rotate(Vec3::new(v.x, v.y, v.z));
                    $na::Vector3::new(w.x, w.y, w.z)
                }
            }

            impl From<Rotation2> for $na::UnitComplex<Real> {
                /// `cos θ + i sin θ`, bit for bit [`Rotation2::cos_sin`].
                #[inline]
                fn from(r: Rotation2) -> $na::UnitComplex<Real> {
                    let (cos, sin) = r.cos_sin();
                    $na::UnitComplex::from_cos_sin_unchecked(cos, sin)
                }
            }

            impl TryFrom<$na::UnitComplex<Real>> for Rotation2 {
                type Error = Error;
                /// As [`Rotation2::from_cos_sin`] of its real and imaginary parts: normalises,
                /// refuses zero ([`Error::ZeroNorm`]) and NaN or infinite parts
                /// ([`Error::NonFinite`]).
                #[inline]
                fn try_from(c: $na::UnitComplex<Real>) -> Result<Rotation2, Error> {
                    let c = c.into_inner();
                    Rotation2::from_cos_sin(c.re, c.im)
                }
            }

            impl From<Rotation2> for $na::Matrix2<Real> {
                /// The 2x2 rotation matrix, bit for bit [`Rotation2::to_matrix`].
                #[inline]
                fn from(r: Rotation2) -> $na::Matrix2<Real> {
                    $na::Matrix2::from(r.to_matrix().to_cols_array_2d())
                }
            }

            impl TryFrom<$na::Matrix2<Real>> for Rotation2 {
                type Error = Error;
                /// As [`Rotation2::from_matrix`]: refuses matrices farther from orthonormal than
                /// [`Rotation::ORTHONORMAL_TOLERANCE`] ([`Error::NotOrthonormal`]), reflections
                /// ([`Error::Reflection`]) and non-finite entries ([`Error::NonFinite`]).
                #[inline]
                fn try_from(m: $na::Matrix2<Real>) -> Result<Rotation2, Error> {
                    Rotation2::from_matrix(Mat2::from_cols_array_2d(&m.into()))
                }
            }

            impl From<Rotation2> for $na::Rotation2<Real> {
                /// The 2x2 rotation matrix, bit for bit [`Rotation2::to_matrix`].
                #[inline]
                fn from(r: Rotation2) -> $na::Rotation2<Real> {
                    $na::Rotation2::from_matrix_unchecked(r.into())
                }
            }

            impl TryFrom<$na::Rotation2<Real>> for Rotation2 {
                type Error = Error;
                /// As [`Rotation2::from_matrix`] of its matrix, with its errors (see the
                /// conversion from `Matrix2`).
                #[inline]
                fn try_from(m: $na::Rotation2<Real>) -> Result<Rotation2, Error> {
                    Rotation2::try_from(m.into_inner())
                }
            }

            impl Mul<$na::Vector2<Real>> for Rotation2 {
                type Output = $na::Vector2<Real>;
                /// Rotates a vector, bit for bit [`Rotation2::rotate`].
                #[inline]
                fn mul(self, v: $na::Vector2<Real>) -> $na::Vector2<Real> {
                    let w = self.rotate(Vec2::new(v.x, v.y));
                    $na::Vector2::new(w.x, w.y)
                }
            }
        };
    };
}

nalgebra_conversions!(nalgebra_0_35, f32);
nalgebra_conversions!(nalgebra_0_35, f64);
