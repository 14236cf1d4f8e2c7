//! The subcommands' work on poses (rigid transforms, `p ↦ R p + t`): `convert`, `inverse`,
//! `compose`, `apply` and `mean` when a pose representation (`pose-xyzw`, `pose-wxyz`, `matrix4`,
//! `exp6`) is read or written.
//!
//! A rotation read where a pose is expected is the pose with that rotation and no
//! translation (scipy's `RigidTransform.from_rotation`), so `compose` takes a pose and a
//! rotation, `--by` a rotation for poses, and `convert` a rotation to a pose. A pose is never
//! written as a rotation: the translation would be lost (the command line refuses it before
//! reading).
//!
//! With `--from-frame`/`--to-frame` poses are re-expressed as rotations are (see
//! [`crate::jobs`]): the pose read (`convert`, `inverse` before inverting) or the product
//! (`compose`) or the mean (`mean`), by `R′ = C_w R C_bᵀ`, `t′ = C_w t`; `apply` writes the point (or direction)
//! in the target world axes, `C_w (R p + t)`.

use rot_core::Attitude;

use crate::precision::{Precision, Real};
use crate::repr::{self, AnyRepr, Options, PoseRepr};
use crate::run::{Block, Fault, Job};

/// What `rot convert`, `rot inverse` and `rot compose --by` do to each pose.
#[derive(Clone, Copy)]
pub enum PoseOp<T> {
    /// Nothing: convert.
    Nothing,
    /// The inverse pose.
    Inverse,
    /// `by · p` (`after`: `by` applied after `p`) or `p · by`.
    ComposeWith {
        /// The fixed pose.
        by: T,
        /// True for `by · p`.
        after: bool,
    },
}

/// The message of a row whose result does not fit the precision.
const OVERFLOW: &str = "the result is not finite: its translation overflows";

/// Writes the pose `p` of row `row` as `to` into `block.values`, or a fault if a number of it
/// is not finite.
fn put<P: Precision>(
    to: PoseRepr,
    p: P::Pose,
    opt: Options,
    row: usize,
    block: &mut Block<P::Real>,
) {
    let m = to.arity();
    if !repr::encode_pose::<P>(to, p, opt, &mut block.values[row * m..(row + 1) * m]) {
        block.faults.push(Fault {
            row,
            field: 0,
            message: OVERFLOW.into(),
        });
    }
}

/// The fault of row `row` from a [`repr::PoseFault`], its field offset by `at`.
fn fault(row: usize, at: usize, (field, message): repr::PoseFault) -> Fault {
    Fault {
        row,
        field: at + field,
        message,
    }
}

/// One pose in (or a rotation, as a pose), one pose out: converted, inverted, or composed
/// with a fixed pose.
pub struct PoseUnary<T> {
    /// Input representation.
    pub from: AnyRepr,
    /// Output representation.
    pub to: PoseRepr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
    /// What is done to the pose.
    pub op: PoseOp<T>,
    /// `--from-frame`/`--to-frame`: the input re-expressed before an inverse, the result
    /// otherwise (the product of `ComposeWith`).
    pub frames: Option<Attitude>,
}

impl<P: Precision> Job<P> for PoseUnary<P::Pose> {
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
        let reframe = |p| match self.frames {
            Some(a) => P::pose_reexpress(p, a),
            None => p,
        };
        for (row, v) in input.chunks_exact(self.from.arity()).enumerate() {
            let p = match repr::decode_pose::<P>(self.from, v, self.options) {
                Ok(p) => p,
                Err(e) => {
                    block.faults.push(fault(row, 0, e));
                    continue;
                }
            };
            let out = match self.op {
                PoseOp::Nothing => reframe(p),
                PoseOp::Inverse => P::pose_inverse(reframe(p)),
                PoseOp::ComposeWith { by, after: true } => reframe(P::pose_mul(by, p)),
                PoseOp::ComposeWith { by, after: false } => reframe(P::pose_mul(p, by)),
            };
            put::<P>(self.to, out, self.options, row, block);
        }
    }
}

/// Two poses (or a pose and a rotation) on each line: their product `a · b` (`b` applied
/// first).
pub struct PoseCompose {
    /// The first pose's representation.
    pub a: AnyRepr,
    /// The second's.
    pub b: AnyRepr,
    /// The output representation.
    pub to: PoseRepr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
    /// `--from-frame`/`--to-frame`: the product re-expressed.
    pub frames: Option<Attitude>,
}

impl<P: Precision> Job<P> for PoseCompose {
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
        (1, self.to.arity())
    }

    fn output_names(&self) -> Vec<String> {
        self.to.names()
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let ka = self.a.arity();
        let rows = input.chunks_exact(ka + self.b.arity());
        for (row, v) in rows.enumerate() {
            let (va, vb) = v.split_at(ka);
            let decoded = repr::decode_pose::<P>(self.a, va, self.options)
                .map_err(|e| fault(row, 0, e))
                .and_then(|a| {
                    repr::decode_pose::<P>(self.b, vb, self.options)
                        .map(|b| (a, b))
                        .map_err(|e| fault(row, ka, e))
                });
            match decoded {
                Ok((a, b)) => {
                    let mut p = P::pose_mul(a, b);
                    if let Some(f) = self.frames {
                        p = P::pose_reexpress(p, f);
                    }
                    put::<P>(self.to, p, self.options, row, block);
                }
                Err(f) => block.faults.push(f),
            }
        }
    }
}

/// `rot apply` of poses: transforms the point on each line (`R p + t`), or the direction
/// (`R v`), by the line's pose or a fixed one. A row holds the vector's 3 numbers, then
/// (without a fixed pose) the pose's.
pub struct PoseApply<T> {
    /// The pose's representation (unused with a fixed pose).
    pub from: AnyRepr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
    /// The fixed pose (`--by`).
    pub by: Option<T>,
    /// `--directions`: the vectors are directions, turned by the rotation only.
    pub directions: bool,
    /// `--from-frame`/`--to-frame`: the result written in the target world frame (`C_w`).
    pub frames: Option<Attitude>,
}

impl<P: Precision> Job<P> for PoseApply<P::Pose> {
    fn arity(&self) -> usize {
        3 + if self.by.is_some() {
            0
        } else {
            self.from.arity()
        }
    }

    fn describe(&self) -> String {
        let what = if self.directions {
            "a direction"
        } else {
            "a point"
        };
        match self.by {
            Some(_) => format!("3 numbers ({what} x, y, z)"),
            None => format!(
                "{} numbers ({what} x, y, z, then {}: {})",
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
        let k = <Self as Job<P>>::arity(self);
        for (row, v) in input.chunks_exact(k).enumerate() {
            let p = match self.by {
                Some(p) => p,
                None => match repr::decode_pose::<P>(self.from, &v[3..], self.options) {
                    Ok(p) => p,
                    Err(e) => {
                        block.faults.push(fault(row, 3, e));
                        continue;
                    }
                },
            };
            let x = [v[0], v[1], v[2]];
            let mut w = if self.directions {
                P::pose_direction(p, x)
            } else {
                P::pose_point(p, x)
            };
            if let Some(a) = self.frames {
                w = a.world().vector(w);
            }
            if w.iter().all(|x| x.is_finite()) {
                block.values[3 * row..3 * row + 3].copy_from_slice(&w);
            } else {
                block.faults.push(Fault {
                    row,
                    field: 0,
                    message: "the point is not finite after the translation: it overflows".into(),
                });
            }
        }
    }
}

/// `rot mean` of poses: the weighted chordal L2 mean of the rotations and the weighted mean
/// of the translations (scipy's `RigidTransform.mean`), of a stream or of each group of
/// contiguous lines, in flat memory (`Σ wᵢ qᵢqᵢᵀ`, `Σ wᵢ tᵢ` and `Σ wᵢ`, in f64). A row holds
/// the pose's numbers, then (with weights) its weight.
pub struct PoseMean<F> {
    /// Input representation.
    pub from: AnyRepr,
    /// Output representation.
    pub to: PoseRepr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
    /// Rows carry a weight after the pose.
    pub weighted: bool,
    /// `--from-frame`/`--to-frame`: each mean re-expressed (the mean commutes with
    /// re-expression: a rotation on each side of the rotations, one rotation of the
    /// translations).
    pub frames: Option<Attitude>,
    sum: [[f64; 4]; 4],
    tsum: [f64; 3],
    wsum: f64,
    first: Option<[f64; 4]>,
    out: Vec<F>,
}

impl<F> PoseMean<F> {
    /// The job for poses in `from`, mean in `to`.
    pub fn new(from: AnyRepr, to: PoseRepr, options: Options, weighted: bool) -> Self {
        PoseMean {
            from,
            to,
            options,
            weighted,
            frames: None,
            sum: [[0.0; 4]; 4],
            tsum: [0.0; 3],
            wsum: 0.0,
            first: None,
            out: Vec::new(),
        }
    }
}

impl<P: Precision> Job<P> for PoseMean<P::Real> {
    fn arity(&self) -> usize {
        self.from.arity() + usize::from(self.weighted)
    }

    fn describe(&self) -> String {
        format!(
            "{} numbers ({}: {}{})",
            <Self as Job<P>>::arity(self),
            self.from,
            self.from.fields(),
            if self.weighted { ", then a weight" } else { "" }
        )
    }

    /// A converted row: the quaternion `[x, y, z, w]`, the translation, the weight.
    fn output_shape(&self) -> (usize, usize) {
        (1, 8)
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
        for (row, v) in input.chunks_exact(k + w).enumerate() {
            let p = match repr::decode_pose::<P>(self.from, &v[..k], self.options) {
                Ok(p) => p,
                Err(e) => {
                    block.faults.push(fault(row, 0, e));
                    continue;
                }
            };
            let weight = if self.weighted {
                v[k]
            } else {
                P::Real::from_f64(1.0)
            };
            if weight < P::Real::from_f64(0.0) {
                block.faults.push(Fault {
                    row,
                    field: k,
                    message: "weight is negative".into(),
                });
                continue;
            }
            let (t, r) = P::pose_parts(p);
            let d = &mut block.values[8 * row..8 * row + 8];
            d[..4].copy_from_slice(&P::to_xyzw(r));
            d[4..7].copy_from_slice(&t);
            d[7] = weight;
        }
    }

    fn fold(&mut self, row: &[P::Real]) {
        let q: [f64; 4] = std::array::from_fn(|i| row[i].to_f64());
        let w = row[7].to_f64();
        for i in 0..4 {
            for j in 0..4 {
                self.sum[i][j] += w * q[i] * q[j];
            }
        }
        for i in 0..3 {
            self.tsum[i] += w * row[4 + i].to_f64();
        }
        self.wsum += w;
        self.first.get_or_insert(q);
    }

    fn emit(&mut self) -> Result<(&[P::Real], bool), String> {
        let sum = std::mem::replace(&mut self.sum, [[0.0; 4]; 4]);
        let tsum = std::mem::replace(&mut self.tsum, [0.0; 3]);
        let wsum = std::mem::replace(&mut self.wsum, 0.0);
        let first = self.first.take().unwrap_or([0.0, 0.0, 0.0, 1.0]);
        let q = crate::jobs::chordal_mean(sum, first)?;
        if !(tsum.iter().all(|x| x.is_finite()) && wsum.is_finite()) {
            return Err("the weighted translations are too large: their sum overflows".into());
        }
        let t = tsum.map(|x| P::Real::from_f64(x / wsum));
        let r = P::from_unit_xyzw(q.map(P::Real::from_f64));
        let mut p = P::pose(t, r);
        if let Some(a) = self.frames {
            p = P::pose_reexpress(p, a);
        }
        self.out.resize(self.to.arity(), P::Real::from_f64(0.0));
        if !repr::encode_pose::<P>(self.to, p, self.options, &mut self.out) {
            return Err(OVERFLOW.into());
        }
        Ok((&self.out, false))
    }
}
