//! The subcommands' work on blocks of rows: `convert`, `inverse`, `compose`, `apply`, `angle`,
//! `mean` and `slerp`.
//!
//! With `--from-frame`/`--to-frame` (`frames`: an [`Attitude`]) every job gives its result
//! re-expressed in the target frames: the rotations read are re-expressed (`inverse`, `slerp`),
//! or, where that is the same thing, the result (`convert`, `compose` — its product, so that a
//! fixed rotation applied after an attitude turns the world and one applied before turns the
//! body — `mean`); `apply` writes the rotated vector's coordinates in the target world frame
//! (`C_w (R v)`, a position); `angle` is the same in every frame.

use rot_core::{Attitude, Error};

use crate::precision::{Precision, Real};
use crate::repr::{self, Options, Repr};
use crate::run::{sized, Block, Fault, Job};

/// Re-expresses the `[x, y, z, w]` unit quaternions `q` by `frames`, if any.
fn reframe<P: Precision>(frames: Option<Attitude>, q: &mut [P::Real]) {
    if let Some(a) = frames {
        P::reexpress_block(a, q);
    }
}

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
    decode_into::<P>(repr, opt, input, n, quats, scratch, faults, 0);
}

/// The unit quaternions of `n` rows of `repr` (`input`, one row after the other) in `quats`;
/// the rows at fault get the identity and a [`Fault`] in `faults` naming number `field` of
/// their row.
#[allow(clippy::too_many_arguments)]
pub fn decode_into<P: Precision>(
    repr: Repr,
    opt: Options,
    input: &[P::Real],
    n: usize,
    quats: &mut Vec<P::Real>,
    scratch: &mut Vec<P::Real>,
    faults: &mut Vec<Fault>,
    field: usize,
) {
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
                            field,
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
                            field,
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
pub fn encode_block<P: Precision>(repr: Repr, opt: Options, n: usize, block: &mut Block<P::Real>) {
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
    /// `--from-frame`/`--to-frame`: both quaternions re-expressed before interpolating.
    pub frames: Option<Attitude>,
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

    fn output_names(&self) -> Vec<String> {
        match self.order {
            QuatOrder::Xyzw => Repr::QuatXyzw.names(),
            QuatOrder::Wxyz => Repr::QuatWxyz.names(),
        }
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
        reframe::<P>(self.frames, ua);
        reframe::<P>(self.frames, ub);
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

/// Copies rows of `widths[0] + widths[1] + …` numbers into one contiguous array per part.
fn split_parts<F: Real>(input: &[F], widths: &[usize], parts: &mut [Vec<F>]) {
    let total: usize = widths.iter().sum();
    let n = input.len() / total;
    for p in parts.iter_mut() {
        p.clear();
    }
    for row in input.chunks_exact(total).take(n) {
        let mut at = 0;
        for (p, &w) in parts.iter_mut().zip(widths) {
            p.extend_from_slice(&row[at..at + w]);
            at += w;
        }
    }
}

/// Merges two row-sorted fault lists into `out`, one fault per row (the first set's first).
fn merge_faults(a: &mut Vec<Fault>, b: &mut Vec<Fault>, out: &mut Vec<Fault>) {
    let mut all: Vec<Fault> = a.drain(..).chain(b.drain(..)).collect();
    all.sort_by_key(|f| (f.row, f.field));
    all.dedup_by_key(|f| f.row);
    out.extend(all);
}

/// What `rot convert`, `rot inverse` and `rot compose --by` do to each rotation.
#[derive(Clone, Copy)]
pub enum UnaryOp<R> {
    /// Nothing: convert.
    Nothing,
    /// The inverse rotation.
    Inverse,
    /// `by · q` (`after`: `by` applied after `q`) or `q · by`.
    ComposeWith {
        /// The fixed rotation.
        by: R,
        /// True for `by · q`.
        after: bool,
    },
}

/// One rotation in, one out: converted, inverted, or composed with a fixed rotation.
pub struct Unary<R> {
    /// Input representation.
    pub from: Repr,
    /// Output representation.
    pub to: Repr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
    /// What is done to the rotation.
    pub op: UnaryOp<R>,
    /// `--from-frame`/`--to-frame`: the input re-expressed before an inverse, the result
    /// otherwise (the product of `ComposeWith`).
    pub frames: Option<Attitude>,
}

impl<P: Precision> Job<P> for Unary<P::Rot> {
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

    fn output_names(&self) -> Vec<String> {
        self.to.names()
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let n = input.len() / self.from.arity();
        decode_block::<P>(self.from, self.options, input, n, block);
        match self.op {
            UnaryOp::Nothing => reframe::<P>(self.frames, &mut block.quats[..4 * n]),
            UnaryOp::Inverse => {
                reframe::<P>(self.frames, &mut block.quats[..4 * n]);
                for q in block.quats[..4 * n].chunks_exact_mut(4) {
                    let [x, y, z, w] = [q[0], q[1], q[2], q[3]];
                    q.copy_from_slice(&[-x, -y, -z, w]);
                }
            }
            UnaryOp::ComposeWith { by, after } => {
                let Block { quats, scratch, .. } = block;
                let out = sized(scratch, 4 * n);
                P::mul_one_block(by, after, &quats[..4 * n], out);
                quats[..4 * n].copy_from_slice(out);
                reframe::<P>(self.frames, &mut quats[..4 * n]);
            }
        }
        encode_block::<P>(self.to, self.options, n, block);
    }
}

impl Convert {
    /// The same conversion as a [`Unary`] job that does nothing to the rotation.
    fn unary<R>(&self) -> Unary<R> {
        Unary {
            from: self.from,
            to: self.to,
            options: self.options,
            op: UnaryOp::Nothing,
            frames: None,
        }
    }
}

impl<P: Precision> Job<P> for Convert {
    fn arity(&self) -> usize {
        Job::<P>::arity(&self.unary::<P::Rot>())
    }

    fn describe(&self) -> String {
        Job::<P>::describe(&self.unary::<P::Rot>())
    }

    fn output_shape(&self) -> (usize, usize) {
        Job::<P>::output_shape(&self.unary::<P::Rot>())
    }

    fn output_names(&self) -> Vec<String> {
        Job::<P>::output_names(&self.unary::<P::Rot>())
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        Job::<P>::convert(&mut self.unary::<P::Rot>(), input, block);
    }
}

/// What `rot compose` and `rot angle` compute from two rotations `a` (the first set) and `b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinaryOp {
    /// `a · b` (`b` applied first), in the output representation.
    Compose(Repr),
    /// The angle between them, in `[0, π]` (or degrees).
    Angle,
}

/// Two rotations on each line.
pub struct Binary<F> {
    /// The first rotation's representation.
    pub a: Repr,
    /// The second's.
    pub b: Repr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
    /// What is computed.
    pub op: BinaryOp,
    /// `--from-frame`/`--to-frame`: the product re-expressed (the angle needs nothing).
    pub frames: Option<Attitude>,
    parts: [Vec<F>; 2],
    quats_b: Vec<F>,
    faults: [Vec<Fault>; 2],
}

impl<F: Real> Binary<F> {
    /// The job for rotations in `a` and `b`.
    pub fn new(a: Repr, b: Repr, options: Options, op: BinaryOp) -> Self {
        Binary {
            a,
            b,
            options,
            op,
            frames: None,
            parts: [Vec::new(), Vec::new()],
            quats_b: Vec::new(),
            faults: [Vec::new(), Vec::new()],
        }
    }
}

impl<P: Precision> Job<P> for Binary<P::Real> {
    fn arity(&self) -> usize {
        self.a.arity() + self.b.arity()
    }

    fn describe(&self) -> String {
        format!(
            "{} numbers ({}: {}, then {}: {})",
            self.a.arity() + self.b.arity(),
            self.a,
            self.a.fields(),
            self.b,
            self.b.fields()
        )
    }

    fn output_shape(&self) -> (usize, usize) {
        match self.op {
            BinaryOp::Compose(to) => (1, to.arity()),
            BinaryOp::Angle => (1, 1),
        }
    }

    fn output_names(&self) -> Vec<String> {
        match self.op {
            BinaryOp::Compose(to) => to.names(),
            BinaryOp::Angle => vec!["angle".into()],
        }
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let (ka, kb) = (self.a.arity(), self.b.arity());
        let n = input.len() / (ka + kb);
        split_parts(input, &[ka, kb], &mut self.parts);
        let [fa, fb] = &mut self.faults;
        {
            let Block { quats, scratch, .. } = &mut *block;
            decode_into::<P>(
                self.a,
                self.options,
                &self.parts[0],
                n,
                quats,
                scratch,
                fa,
                0,
            );
            decode_into::<P>(
                self.b,
                self.options,
                &self.parts[1],
                n,
                &mut self.quats_b,
                scratch,
                fb,
                ka,
            );
        }
        merge_faults(fa, fb, &mut block.faults);
        let qb = &self.quats_b[..4 * n];
        match self.op {
            BinaryOp::Compose(to) => {
                let Block { quats, scratch, .. } = &mut *block;
                let out = sized(scratch, 4 * n);
                P::mul_block(&quats[..4 * n], qb, out);
                quats[..4 * n].copy_from_slice(out);
                reframe::<P>(self.frames, &mut quats[..4 * n]);
                encode_block::<P>(to, self.options, n, block);
            }
            BinaryOp::Angle => {
                let qa = &block.quats[..4 * n];
                for ((d, a), b) in block.values[..n]
                    .iter_mut()
                    .zip(qa.chunks_exact(4))
                    .zip(qb.chunks_exact(4))
                {
                    let angle =
                        P::angle_between([a[0], a[1], a[2], a[3]], [b[0], b[1], b[2], b[3]]);
                    *d = if self.options.degrees {
                        angle.to_degrees()
                    } else {
                        angle
                    };
                }
            }
        }
    }
}

/// `rot apply`: rotates a vector on each line by the line's rotation, or by a fixed one.
/// A row holds the vector's 3 numbers, then (without a fixed rotation) the rotation's.
pub struct Apply<R, F> {
    /// The rotation's representation (unused with a fixed rotation).
    pub from: Repr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
    /// The fixed rotation (`--by`).
    pub by: Option<R>,
    /// `--from-frame`/`--to-frame`: the rotated vector written in the target world frame
    /// (`C_w (R v)`: a position transforms by `C`).
    pub frames: Option<Attitude>,
    parts: [Vec<F>; 2],
}

impl<R, F: Real> Apply<R, F> {
    /// The job for rotations in `from` (or the fixed `by`).
    pub fn new(from: Repr, options: Options, by: Option<R>) -> Self {
        Apply {
            from,
            options,
            by,
            frames: None,
            parts: [Vec::new(), Vec::new()],
        }
    }
}

impl<P: Precision> Job<P> for Apply<P::Rot, P::Real> {
    fn arity(&self) -> usize {
        3 + if self.by.is_some() {
            0
        } else {
            self.from.arity()
        }
    }

    fn describe(&self) -> String {
        match self.by {
            Some(_) => "3 numbers (a vector x, y, z)".into(),
            None => format!(
                "{} numbers (a vector x, y, z, then {}: {})",
                3 + self.from.arity(),
                self.from,
                self.from.fields()
            ),
        }
    }

    fn output_shape(&self) -> (usize, usize) {
        (1, 3)
    }

    fn output_names(&self) -> Vec<String> {
        ["x", "y", "z"].iter().map(|s| s.to_string()).collect()
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        match self.by {
            Some(r) => {
                let n = input.len() / 3;
                P::rotate_one_block(r, input, &mut block.values[..3 * n]);
            }
            None => {
                let k = self.from.arity();
                let n = input.len() / (3 + k);
                split_parts(input, &[3, k], &mut self.parts);
                let Block {
                    quats,
                    scratch,
                    faults,
                    values,
                    ..
                } = block;
                decode_into::<P>(
                    self.from,
                    self.options,
                    &self.parts[1],
                    n,
                    quats,
                    scratch,
                    faults,
                    3,
                );
                P::rotate_block(&quats[..4 * n], &self.parts[0], &mut values[..3 * n]);
            }
        }
        if let Some(a) = self.frames {
            let n = input.len() / <Self as Job<P>>::arity(self);
            for v in block.values[..3 * n].chunks_exact_mut(3) {
                let w = a.world().vector([v[0], v[1], v[2]]);
                v.copy_from_slice(&w);
            }
        }
    }
}

/// `rot mean`: the weighted chordal L2 mean of the rotations of a stream, or of each group of
/// contiguous lines, in flat memory: `Σ wᵢ qᵢqᵢᵀ` is accumulated (in f64) and reduced at the
/// group's end. A row holds the rotation's numbers, then (with weights) its weight.
pub struct Mean<F> {
    /// Input representation.
    pub from: Repr,
    /// Output representation.
    pub to: Repr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
    /// Rows carry a weight after the rotation.
    pub weighted: bool,
    /// `--from-frame`/`--to-frame`: each mean re-expressed (the chordal mean commutes with
    /// re-expression, a rotation on each side).
    pub frames: Option<Attitude>,
    sum: [[f64; 4]; 4],
    first: Option<[f64; 4]>,
    rows: u64,
    out: Block<F>,
}

impl<F: Real> Mean<F> {
    /// The job for rotations in `from`, mean in `to`.
    pub fn new(from: Repr, to: Repr, options: Options, weighted: bool) -> Self {
        Mean {
            from,
            to,
            options,
            weighted,
            frames: None,
            sum: [[0.0; 4]; 4],
            first: None,
            rows: 0,
            out: Block::new(),
        }
    }
}

/// Unit quaternions `uⱼ` and weights `wⱼ` with `Σ wⱼ uⱼuⱼᵀ = m` for a symmetric positive
/// semi-definite `m` (to rounding): the columns of its Cholesky factor with full pivoting,
/// stopped when the remaining diagonal is below 16 ε of the trace.
fn psd_as_weighted_quats(mut m: [[f64; 4]; 4]) -> Vec<([f64; 4], f64)> {
    let trace: f64 = (0..4).map(|i| m[i][i]).sum();
    let mut out = Vec::new();
    for _ in 0..4 {
        let p = (0..4)
            .max_by(|&i, &j| m[i][i].total_cmp(&m[j][j]))
            .unwrap_or(0);
        let d = m[p][p];
        if d.is_nan() || d <= 16.0 * f64::EPSILON * trace {
            break;
        }
        let s = d.sqrt();
        let l: [f64; 4] = std::array::from_fn(|i| m[i][p] / s);
        for (i, row) in m.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x -= l[i] * l[j];
            }
        }
        let norm2: f64 = l.iter().map(|x| x * x).sum();
        let norm = norm2.sqrt();
        out.push((std::array::from_fn(|i| l[i] / norm), norm2));
    }
    out
}

/// The weighted chordal L2 mean `[x, y, z, w]` of the unit quaternions whose weighted sum of
/// outer products is `sum` (`Σ wᵢ qᵢqᵢᵀ`, `rot_core`'s `Rotation::weighted_mean` of the same
/// sum), with the sign that agrees with `first` (the group's first quaternion).
///
/// # Errors
/// A sum that overflowed, or weights that sum to zero.
pub fn chordal_mean(sum: [[f64; 4]; 4], first: [f64; 4]) -> Result<[f64; 4], String> {
    if !sum.iter().flatten().all(|x| x.is_finite()) {
        return Err("the weights are too large: their sum overflows".into());
    }
    let parts = psd_as_weighted_quats(sum);
    if parts.is_empty() {
        return Err("the weights sum to zero: the mean is undefined".into());
    }
    let rs: Vec<rot_core::f64::Rotation> = parts
        .iter()
        .map(|(u, _)| rot_core::f64::Rotation::from_xyzw(u[0], u[1], u[2], u[3]))
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let ws: Vec<f64> = parts.iter().map(|p| p.1).collect();
    let m = rot_core::f64::Rotation::weighted_mean(&rs, &ws).map_err(|e| e.to_string())?;
    let q = m.to_xyzw();
    if q.iter().zip(&first).map(|(a, b)| a * b).sum::<f64>() < 0.0 {
        Ok(q.map(|x| -x))
    } else {
        Ok(q)
    }
}

impl<P: Precision> Job<P> for Mean<P::Real> {
    fn arity(&self) -> usize {
        self.from.arity() + usize::from(self.weighted)
    }

    fn describe(&self) -> String {
        format!(
            "{} numbers ({}: {}{})",
            self.from.arity() + usize::from(self.weighted),
            self.from,
            self.from.fields(),
            if self.weighted { ", then a weight" } else { "" }
        )
    }

    fn output_shape(&self) -> (usize, usize) {
        (1, 5)
    }

    fn output_names(&self) -> Vec<String> {
        self.to.names()
    }

    fn reduces(&self) -> bool {
        true
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let k = self.from.arity();
        let w = usize::from(self.weighted);
        let n = input.len() / (k + w);
        let rot: Vec<P::Real>;
        let rows = if self.weighted {
            rot = input
                .chunks_exact(k + 1)
                .flat_map(|r| r[..k].iter().copied())
                .collect();
            &rot[..]
        } else {
            input
        };
        decode_block::<P>(self.from, self.options, rows, n, block);
        let mut extra = Vec::new();
        for i in 0..n {
            let weight = if self.weighted {
                input[i * (k + 1) + k]
            } else {
                P::Real::from_f64(1.0)
            };
            if weight < P::Real::from_f64(0.0) {
                extra.push(Fault {
                    row: i,
                    field: k,
                    message: "weight is negative".into(),
                });
            }
            let d = &mut block.values[5 * i..5 * i + 5];
            d[..4].copy_from_slice(&block.quats[4 * i..4 * i + 4]);
            d[4] = weight;
        }
        if !extra.is_empty() {
            let mut a = std::mem::take(&mut block.faults);
            merge_faults(&mut a, &mut extra, &mut block.faults);
        }
    }

    fn fold(&mut self, row: &[P::Real]) {
        let q: [f64; 4] = std::array::from_fn(|i| row[i].to_f64());
        let w = row[4].to_f64();
        for i in 0..4 {
            for j in 0..4 {
                self.sum[i][j] += w * q[i] * q[j];
            }
        }
        self.first.get_or_insert(q);
        self.rows += 1;
    }

    fn emit(&mut self) -> Result<(&[P::Real], bool), String> {
        let sum = std::mem::replace(&mut self.sum, [[0.0; 4]; 4]);
        let first = self.first.take().unwrap_or([0.0, 0.0, 0.0, 1.0]);
        self.rows = 0;
        let mut q = chordal_mean(sum, first)?;
        if let Some(a) = self.frames {
            // Re-expression is linear in the quaternion: the sign chosen above is kept.
            let r =
                rot_core::f64::Rotation::from_quat_unchecked(rot_core::glam::DQuat::from_array(q));
            q = r.reexpress(a).to_xyzw();
        }
        let out = &mut self.out;
        out.reset(1, self.to.arity());
        let qq = sized(&mut out.quats, 4);
        for (d, s) in qq.iter_mut().zip(q) {
            *d = P::Real::from_f64(s);
        }
        encode_block::<P>(self.to, self.options, 1, out);
        Ok((&out.values[..self.to.arity()], out.locked[0]))
    }
}
