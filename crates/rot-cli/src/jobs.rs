//! The subcommands' work on one row: `convert` and `slerp`.

use rot_core::Error;

use crate::precision::{Precision, Real};
use crate::repr::{self, Options, Repr};
use crate::run::{sized, Block, Fault, Job};

/// The identity `[x, y, z, w]`, put in place of the rows at fault so that every kernel input
/// is a rotation.
fn identity<F: Real>() -> [F; 4] {
    let (zero, one) = (F::from_f64(0.0), F::from_f64(1.0));
    [zero, zero, zero, one]
}

/// `rot convert`: one rotation in, the same rotation in another representation out.
pub struct Convert {
    /// Input representation.
    pub from: Repr,
    /// Output representation.
    pub to: Repr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
}

impl<P: Precision> Job<P> for Convert {
    fn arity(&self) -> usize {
        self.from.arity()
    }

    fn describe(&self) -> String {
        format!(
            "{} numbers ({}: {})",
            self.from.arity(),
            self.from,
            self.from.fields()
        )
    }

    fn output_shape(&self) -> (usize, usize) {
        (1, self.to.arity())
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let n = input.len() / self.from.arity();
        decode_block::<P>(self.from, self.options, input, n, block);
        encode_block::<P>(self.to, self.options, n, block);
    }
}

/// The unit quaternions of `n` rows of `repr` in `block.quats` (the identity for the rows at
/// fault, which go to `block.faults`).
fn decode_block<P: Precision>(
    repr: Repr,
    opt: Options,
    input: &[P::Real],
    n: usize,
    block: &mut Block<P::Real>,
) {
    let Block {
        quats,
        scratch,
        faults,
        ..
    } = block;
    let q = sized(quats, 4 * n);
    match repr {
        Repr::QuatXyzw | Repr::QuatWxyz => {
            let zero = if repr == Repr::QuatXyzw {
                P::normalize_block(input, q)
            } else {
                let xyzw = sized(scratch, 4 * n);
                for (d, s) in xyzw.chunks_exact_mut(4).zip(input.chunks_exact(4)) {
                    d.copy_from_slice(&[s[1], s[2], s[3], s[0]]);
                }
                P::normalize_block(xyzw, q)
            };
            if zero > 0 {
                for (row, v) in q.chunks_exact_mut(4).enumerate() {
                    if !v[0].is_finite() {
                        v.copy_from_slice(&identity());
                        faults.push(Fault {
                            row,
                            field: 0,
                            message: repr::describe_error(repr, Error::ZeroNorm),
                        });
                    }
                }
            }
        }
        Repr::Rotvec | Repr::Euler(_) => {
            let angles = if opt.degrees {
                let a = sized(scratch, 3 * n);
                for (d, &s) in a.iter_mut().zip(input) {
                    *d = s.to_radians();
                }
                &*a
            } else {
                input
            };
            match repr {
                Repr::Euler(c) => P::euler_block(c, angles, q),
                _ => P::rotvec_block(angles, q),
            }
        }
        Repr::Matrix | Repr::MatrixColMajor | Repr::AxisAngle => {
            // Validated one by one (orthonormality, determinant; a robust axis length).
            let k = repr.arity();
            for (row, (v, d)) in input.chunks_exact(k).zip(q.chunks_exact_mut(4)).enumerate() {
                match repr::decode::<P>(repr, v, opt) {
                    Ok(r) => d.copy_from_slice(&P::to_xyzw(r)),
                    Err(e) => {
                        d.copy_from_slice(&identity());
                        faults.push(Fault {
                            row,
                            field: 0,
                            message: repr::describe_error(repr, e),
                        });
                    }
                }
            }
        }
    }
}

/// The numbers of `repr` of the `n` quaternions in `block.quats`, into `block.values` (and
/// the gimbal-lock flags into `block.locked`). Quaternions are written canonical (`w ≥ 0`).
fn encode_block<P: Precision>(repr: Repr, opt: Options, n: usize, block: &mut Block<P::Real>) {
    let degrees = |v: &mut [P::Real]| {
        if opt.degrees {
            for a in v {
                *a = a.to_degrees();
            }
        }
    };
    let q = &block.quats[..4 * n];
    let out = &mut block.values[..repr.arity() * n];
    match repr {
        Repr::QuatXyzw | Repr::QuatWxyz => {
            for (d, s) in out.chunks_exact_mut(4).zip(q.chunks_exact(4)) {
                let [x, y, z, w] =
                    P::to_xyzw_canonical(P::from_unit_xyzw([s[0], s[1], s[2], s[3]]));
                if repr == Repr::QuatXyzw {
                    d.copy_from_slice(&[x, y, z, w]);
                } else {
                    d.copy_from_slice(&[w, x, y, z]);
                }
            }
        }
        Repr::Matrix | Repr::MatrixColMajor => {
            P::matrix_block(q, out, repr == Repr::MatrixColMajor);
        }
        Repr::Rotvec => {
            P::to_rotvec_block(q, out);
            degrees(out);
        }
        Repr::AxisAngle => {
            P::to_axis_angle_block(q, out);
            if opt.degrees {
                for d in out.chunks_exact_mut(4) {
                    d[3] = d[3].to_degrees();
                }
            }
        }
        Repr::Euler(c) => {
            P::to_euler_block(q, c, out, &mut block.locked[..n]);
            degrees(out);
        }
    }
}

/// The order of a quaternion's four numbers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum QuatOrder {
    /// Scalar last: x, y, z, w.
    Xyzw,
    /// Scalar first: w, x, y, z.
    Wxyz,
}

/// `rot slerp`: two quaternions in, one interpolated quaternion out per `t`.
pub struct Slerp<F> {
    /// The interpolation parameters, each in `[0, 1]`.
    pub ts: Vec<F>,
    /// The order of both input quaternions and of the output.
    pub order: QuatOrder,
}

/// Parses the `--t` list: finite numbers in `[0, 1]`.
pub fn parse_ts<F: Real>(texts: &[String]) -> Result<Vec<F>, String> {
    texts
        .iter()
        .map(|s| {
            let t: F = s
                .trim()
                .parse()
                .map_err(|_| format!("--t: \"{s}\" is not a number"))?;
            if t.is_finite() && t >= F::from_f64(0.0) && t <= F::from_f64(1.0) {
                Ok(t)
            } else {
                Err(format!("--t: {s} is outside [0, 1]"))
            }
        })
        .collect()
}

impl<P: Precision> Job<P> for Slerp<P::Real> {
    fn arity(&self) -> usize {
        8
    }

    fn describe(&self) -> String {
        let q = match self.order {
            QuatOrder::Xyzw => "x, y, z, w",
            QuatOrder::Wxyz => "w, x, y, z",
        };
        format!("8 numbers (two quaternions {q})")
    }

    fn output_shape(&self) -> (usize, usize) {
        (self.ts.len(), 4)
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let n = input.len() / 8;
        let Block {
            values,
            faults,
            quats,
            scratch,
            scratch2,
            ..
        } = block;
        // Both quaternions of each row as [x, y, z, w] (all first ones, then all second
        // ones), then normalised.
        let raw = sized(scratch, 8 * n);
        let (a, b) = raw.split_at_mut(4 * n);
        let halves = input.chunks_exact(4);
        let dst = a
            .chunks_exact_mut(4)
            .zip(b.chunks_exact_mut(4))
            .flat_map(|(a, b)| [a, b]);
        for (d, s) in dst.zip(halves) {
            match self.order {
                QuatOrder::Xyzw => d.copy_from_slice(s),
                QuatOrder::Wxyz => d.copy_from_slice(&[s[1], s[2], s[3], s[0]]),
            }
        }
        let ua = sized(quats, 4 * n);
        let ub = sized(scratch2, 8 * n);
        let (ub, out) = ub.split_at_mut(4 * n);
        let zero = P::normalize_block(a, ua) + P::normalize_block(b, ub);
        if zero > 0 {
            for row in 0..n {
                let bad = |q: &[P::Real]| !q[4 * row].is_finite();
                let k = if bad(ua) {
                    0
                } else if bad(ub) {
                    1
                } else {
                    continue;
                };
                ua[4 * row..4 * row + 4].copy_from_slice(&identity());
                ub[4 * row..4 * row + 4].copy_from_slice(&identity());
                faults.push(Fault {
                    row,
                    field: 4 * k,
                    message: format!(
                        "{} quaternion is zero, it has no rotation",
                        ["first", "second"][k]
                    ),
                });
            }
        }
        let nt = self.ts.len();
        for (j, &t) in self.ts.iter().enumerate() {
            P::slerp_block(ua, ub, t, out);
            for (row, q) in out.chunks_exact(4).enumerate() {
                let d = &mut values[4 * (row * nt + j)..][..4];
                match self.order {
                    QuatOrder::Xyzw => d.copy_from_slice(q),
                    QuatOrder::Wxyz => d.copy_from_slice(&[q[3], q[0], q[1], q[2]]),
                }
            }
        }
    }
}
