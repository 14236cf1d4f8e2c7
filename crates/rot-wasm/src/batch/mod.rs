//! The batch functions over flat typed arrays, in both precisions (`double` picks the `f64`
//! buffers and kernels, else the `f32` ones): rot-core's batch kernels (SIMD lanes, `simd128`
//! in the package) after the checks that make them refuse what the object API refuses, and
//! rot-core's per-element API where no batch kernel fits (checked matrices, slerp of many
//! pairs at many `t`).
//!
//! Each export is one entry of the table below: its arguments, the layout of its slots
//! ([`Input`], [`Output`]), the values its kernels need, and its kernels on a [`Block`]. The
//! rest is the same for all and written once in `run.rs`: the length checks, the blocks, the
//! fused kernel on the inputs as given, the checks (`checks.rs`) and the kernel again only
//! when an input needs them, and the reordering of scalar-first quaternions. `precision.rs`
//! gives the kernels of both precisions to the same code.

mod checks;
mod precision;
mod run;

use rot_core::{Convention, Error};
use wasm_bindgen::prelude::*;

use self::checks::{finite, quat_at, repeat};
use self::precision::Precision;
pub use self::run::BLOCK;
use self::run::{run, Block, Input, Operation, Output, Shape};
use crate::convention::convention;
use crate::error::Fail;
use crate::rigid::Apply;

/// Declares batch exports, one entry each:
///
/// ```text
/// /// doc comment
/// name(n, arg: Type, …) {
///     shape: [input slot 0, …] => output,        // Input::quats(count), Output::Quat, …
///     op: { field: Type = value, field: Type },  // per block, from the arguments (`?` refuses)
///     fused: |op, block| …,                      // optional: Result<bool, Fail>, see Operation
///     kernel: |op, block| …,                     // optional: Result<(), Fail>, see Operation
/// }
/// ```
///
/// Each becomes `#[wasm_bindgen] pub fn name(double: bool, n: usize, arg: Type, …,
/// scalar_first: bool) -> u32`, returning the status `0` or `1` (see
/// [`error_kind`](crate::error_kind)). The kernels are generic over `R:` [`Precision`].
macro_rules! batch_exports {
    ($(
        $(#[doc = $doc:literal])*
        $name:ident($n:ident $(, $arg:ident: $ty:ty)*) {
            shape: [$($input:expr),*] => $output:expr,
            op: { $($field:ident: $fty:ty $(= $init:expr)?),* },
            $(fused: |$fop:pat_param, $fb:ident| $fused:expr,)?
            $(kernel: |$kop:pat_param, $kb:ident| $kernel:expr,)?
        }
    )*) => {$(
        $(#[doc = $doc])*
        #[wasm_bindgen]
        #[allow(clippy::too_many_arguments)]
        pub fn $name(double: bool, $n: usize, $($arg: $ty,)* scalar_first: bool) -> u32 {
            /// The values this export's kernels need, made for each block.
            struct Op {
                $($field: $fty),*
            }
            impl Operation for Op {
                $(fn fused<R: Precision>(&self, $fb: &mut Block<'_, R>) -> Result<bool, Fail> {
                    let $fop = self;
                    $fused
                })?
                $(fn kernel<R: Precision>(&self, $kb: &mut Block<'_, R>) -> Result<(), Fail> {
                    let $kop = self;
                    $kernel
                })?
            }
            let shape = Shape::new([$($input),*], $output);
            run(double, $n, shape, scalar_first, || {
                Ok(Op {
                    $($field: field_value!($field $(, $init)?)),*
                })
            })
        }
    )*};
}

/// A field of an operation: its value if the entry gives one, else the argument of its name.
macro_rules! field_value {
    ($field:ident) => {
        $field
    };
    ($field:ident, $init:expr) => {
        $init
    };
}

batch_exports! {
    /// Euler angles (slot 0, `3n`) in the convention of index `conv` → quaternions (slot 3, `4n`).
    quats_from_euler(n, conv: u32, degrees: bool) {
        shape: [Input::finite(3, n)] => Output::Quat,
        op: { conv: Convention = convention(conv)?, degrees: bool },
        fused: |op, b| Ok(R::fused_euler_to_quat(op.conv, b.ins[0], b.out, op.degrees)?),
    }

    /// Quaternions (slot 0, `4n`) → canonical Euler angles (slot 3, `3n`).
    quats_to_euler(n, conv: u32, degrees: bool) {
        shape: [Input::quats(n)] => Output::Numbers(3),
        op: { conv: Convention = convention(conv)?, degrees: bool },
        fused: |op, b| Ok(R::fused_quat_to_euler(op.conv, b.ins[0], b.out, op.degrees)?),
    }

    /// Quaternions (slot 0, `4n`) → 3x3 matrices (slot 3, `9n`, row-major or column-major).
    quats_to_matrices(n, column_major: bool) {
        shape: [Input::quats(n)] => Output::Numbers(9),
        op: { column_major: bool },
        fused: |op, b| Ok(R::fused_quat_to_mat3(b.ins[0], b.out, op.column_major)?),
    }

    /// 3x3 matrices (slot 0, `9n`), checked by `from_matrix` → quaternions (slot 3, `4n`).
    matrices_to_quats(n, column_major: bool) {
        shape: [Input::unchecked(9, n)] => Output::Numbers(4),
        op: { column_major: bool },
        kernel: |op, b| from_matrices(b, op.column_major),
    }

    /// `a[i] * b[i]` for quaternions in slots 0 and 1 (`na`, `nb` each 1 or `n`) → slot 3.
    mul_quats(n, na: usize, nb: usize) {
        shape: [Input::quats(na), Input::quats(nb)] => Output::Quat,
        op: {},
        fused: |_, b| Ok(pairwise(b) && R::fused_quat_mul(b.ins[0], b.ins[1], b.out)?),
        kernel: |_, b| {
            // A single quaternion repeated: the one product kernel (normalised quaternions pass
            // its unit check), rather than a copy of it per broadcast.
            let (ra, rb);
            let x = if b.counts[0] == b.n {
                b.ins[0]
            } else {
                ra = repeat(b.ins[0], b.n)?;
                &ra
            };
            let y = if b.counts[1] == b.n {
                b.ins[1]
            } else {
                rb = repeat(b.ins[1], b.n)?;
                &rb
            };
            R::fused_quat_mul(x, y, b.out)?;
            Ok(())
        },
    }

    /// `q[i] v[i]` for quaternions in slot 0 (`nq` = 1 or `n`) and vectors in slot 1 → slot 3.
    rotate_vectors(n, nq: usize) {
        shape: [Input::quats(nq), Input::finite(3, n)] => Output::Numbers(3),
        op: {},
        kernel: |_, b| {
            if b.counts[0] == b.n {
                R::rotate(b.ins[0], b.ins[1], b.out)?;
            } else {
                R::rotate_one(quat_at(b.ins[0], 0), b.ins[1], b.out)?;
            }
            Ok(())
        },
    }

    /// Short-way slerp of slots 0 and 1 (`na`, `nb` each 1 or `n`) at `t` (one number, `nt = 0`)
    /// or at the `n` numbers of slot 2 → slot 3.
    slerp_quats(n, na: usize, nb: usize, nt: usize, t: f64) {
        shape: [
            Input::quats(na),
            Input::quats(nb),
            Input::unchecked(usize::from(nt != 0), nt)
        ] => Output::Quat,
        op: { t: f64 },
        fused: |op, b| {
            // The f32 kernel takes `t` rounded to f32 (identity for f64).
            let t = R::from_f64(op.t);
            Ok(b.counts[2] == 0
                && pairwise(b)
                && t.is_finite()
                && R::fused_slerp(b.ins[0], b.ins[1], t, b.out)?)
        },
        kernel: |op, b| slerp_normalized(b, R::from_f64(op.t)),
    }

    /// Rigid transforms (slot 0, `nt` = 1 or `n` ROS poses `[x, y, z, qx, qy, qz, qw]`, or
    /// `[x, y, z, qw, qx, qy, qz]` if scalar-first, checked as `from_pose_xyzw`) applied to
    /// points, or with `directions` to directions (slot 1, `np` = 1 or `n`, finite), by each
    /// transform or with `inverse` its inverse → slot 3 (`3n`). Per element, through rot-core's
    /// `RigidTransform` (the object API's operations).
    apply_transforms(n, nt: usize, np: usize, inverse: bool, directions: bool) {
        shape: [Input::unchecked(7, nt), Input::finite(3, np)] => Output::Numbers(3),
        op: { mode: Apply = Apply::new(inverse, directions) },
        kernel: |op, b| R::apply_poses(b.ins[0], b.ins[1], b.n, b.out, b.scalar_first, op.mode),
    }
}

/// True if both quaternion inputs hold one element per element of the block.
fn pairwise<R>(b: &Block<'_, R>) -> bool {
    b.counts[0] == b.n && b.counts[1] == b.n
}

/// `matrices_to_quats`' kernel: each matrix checked by `Rotation::from_matrix` (orthonormality
/// and determinant), its quaternion written in the call's order.
fn from_matrices<R: Precision>(b: &mut Block<'_, R>, column_major: bool) -> Result<(), Fail> {
    let m = b.ins[0].chunks_exact(9);
    for (i, (m, o)) in m.zip(b.out.chunks_exact_mut(4)).enumerate() {
        let Ok(cols) = <[R; 9]>::try_from(m) else {
            continue;
        };
        let q = R::quat_from_matrix(cols, column_major).map_err(|e| Fail::at(e, i))?;
        for (d, v) in o.iter_mut().zip(q) {
            *d = v;
        }
        if b.scalar_first {
            o.rotate_right(1);
        }
    }
    Ok(())
}

/// `slerp_quats`' kernel on normalised quaternions: one `t` (slot 2 unused) by the fused
/// pairwise kernel (a single quaternion repeated; normalised quaternions pass its unit check),
/// per element where it declines (`t` outside `[0, 1]`, where rot-core's slerp is per element
/// anyway), and many `t` per element. One SIMD slerp kernel per precision, the one the fused
/// path runs: each further copy would cost the package more than it gains.
fn slerp_normalized<R: Precision>(b: &mut Block<'_, R>, t: R) -> Result<(), Fail> {
    let ([a, q, ts], [na, nb, nt], n) = (b.ins, b.counts, b.n);
    if nt == 0 {
        if !t.is_finite() {
            return Err(Fail::at(Error::NonFinite, 0));
        }
        let (ra, rb);
        let pa = if na == n {
            a
        } else {
            ra = repeat(a, n)?;
            &ra
        };
        let pq = if nb == n {
            q
        } else {
            rb = repeat(q, n)?;
            &rb
        };
        if R::fused_slerp(pa, pq, t, b.out)? {
            return Ok(());
        }
    } else {
        if nt != n {
            return Err(Fail::length(n, nt));
        }
        finite(ts, 1)?;
    }
    for (i, o) in b.out.chunks_exact_mut(4).enumerate() {
        let (ia, ib) = (if na == 1 { 0 } else { i }, if nb == 1 { 0 } else { i });
        let t = ts.get(i).copied().unwrap_or(t);
        for (d, v) in o
            .iter_mut()
            .zip(R::slerp_one(quat_at(a, ia), quat_at(q, ib), t))
        {
            *d = v;
        }
    }
    Ok(())
}
