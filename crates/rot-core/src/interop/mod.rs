//! Conversions between rot's types and those of other mathematics crates, each behind an
//! optional feature named for the crate and version it converts with (see "Features" in
//! `lib.rs`): glam versions other than rot-core's own (`glam.rs`) and nalgebra (`nalgebra.rs`).
//!
//! Every conversion follows one rule, the one rot's own glam types follow:
//! - rot → foreign is a view (`From`), infallible and bit for bit what rot's own view returns
//!   (`to_quat`, `to_matrix`, `to_mat4`, ...);
//! - foreign → rot is a checked constructor (`TryFrom`, returning [`crate::Error`]) that calls
//!   the same constructor as rot's own glam type does (`from_quat`, `from_matrix`, ...), so it
//!   validates and normalises exactly as that does;
//! - `rotation * v` rotates the foreign vector, with the same result as for rot's own vector.
//!
//! Each file writes its conversions once, as a macro instantiated for both precisions (and, for
//! glam, for each version).

#[cfg(any(
    feature = "glam-0_29",
    feature = "glam-0_30",
    feature = "glam-0_31",
    feature = "glam-0_32",
    feature = "glam-0_33"
))]
mod glam;

#[cfg(feature = "nalgebra-0_35")]
mod nalgebra;
