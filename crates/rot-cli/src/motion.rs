//! The jobs that follow a stream through time: `integrate` (gyroscope samples to attitudes),
//! `velocity` (attitudes to angular velocities) and `unwrap` (Euler angles made continuous,
//! or wrapped back). Each keeps what it needs of the rows before a block; `velocity` also
//! needs the row after each one (central differences) and holds back the last row of a block
//! until the next arrives ([`Job::holds_back`]).

use rot_core::{Convention, DeltaAngleMethod, Error, RateFrame, RateMethod};

use crate::jobs::{decode_into, encode_block};
use crate::precision::{Precision, Real};
use crate::repr::{Options, Repr};
use crate::run::{Block, Fault, Job, TIME_FIELD};
use crate::stamps::{self, Stamp, TimeUnit};

/// When the samples were taken.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Timing {
    /// At a fixed rate: the sample period in seconds (`--rate HZ`: `1/HZ`).
    Period(f64),
    /// At the time stamps of a column (`--time`), in this unit (`--time-unit`).
    Stamps(TimeUnit),
}

/// The seconds from the previous sample (at `prev`) to the row `i` of `block` under `timing`;
/// `Err` (a fault) when its time is not after `prev`.
pub(crate) fn interval<F: Real>(
    timing: Timing,
    prev: Option<Stamp>,
    block: &Block<F>,
    i: usize,
) -> Result<Option<f64>, Fault> {
    match timing {
        Timing::Period(p) => Ok(prev.map(|_| p)),
        Timing::Stamps(unit) => {
            let t = block.times[i];
            match prev {
                None => Ok(None),
                Some(p) if t > p => Ok(Some(stamps::seconds_between(p, t, unit))),
                Some(p) => Err(Fault {
                    row: i,
                    field: TIME_FIELD,
                    message: format!(
                        "time {} is not after the previous sample's, {}: times must increase",
                        stamps::show(t),
                        stamps::show(p)
                    ),
                }),
            }
        }
    }
}

/// The stamp of row `i` (a stand-in `0` with a fixed rate, where only its presence counts).
pub(crate) fn stamp_of<F: Real>(timing: Timing, block: &Block<F>, i: usize) -> Stamp {
    match timing {
        Timing::Period(_) => 0,
        Timing::Stamps(_) => block.times[i],
    }
}

/// What the gyroscope delivers, and how it is integrated (rot-core's methods).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GyroInput {
    /// Rate samples `ω` (rad/s, or deg/s with `--degrees`), with their times.
    Rate(RateMethod),
    /// Delta-angle increments `Δθ` (radians, or degrees), each the rotation over its interval.
    DeltaAngle(DeltaAngleMethod),
}

/// `rot integrate`: a gyroscope stream (x, y, z per row) in, the attitude at each row out.
///
/// Rate samples: the first row's attitude is the initial one; each later row's is the one at
/// its time, integrated from the previous row's by the method (`ZeroOrderHold` holds the
/// previous row's rate over the interval, `SecondOrder` uses both rows' rates). Delta angles:
/// each row's attitude is the one at the end of its increment's interval.
pub struct Integrate<P: Precision> {
    /// The output representation.
    pub to: Repr,
    /// `--degrees` (rates in deg/s, increments in degrees, angles out in degrees).
    pub options: Options,
    /// Rates or increments, and the method.
    pub input: GyroInput,
    /// The frame of the rates (`World` only with `ZeroOrderHold`: the exact step
    /// `q ← exp(ω dt / 2) q`; the gyroscope integrators take body rates).
    pub frame: RateFrame,
    /// When the rate samples were taken (unused for increments).
    pub timing: Timing,
    attitude: P::Rot,
    rates: P::RateState,
    deltas: P::DeltaState,
    /// The previous sample taken: its time stamp and its rate.
    prev: Option<(Stamp, [P::Real; 3])>,
}

impl<P: Precision> Integrate<P> {
    /// The job that integrates from the attitude `initial`.
    pub fn new(
        to: Repr,
        options: Options,
        input: GyroInput,
        frame: RateFrame,
        timing: Timing,
        initial: P::Rot,
    ) -> Self {
        let method = match input {
            GyroInput::Rate(m) => m,
            GyroInput::DeltaAngle(_) => RateMethod::ZeroOrderHold,
        };
        let delta_method = match input {
            GyroInput::DeltaAngle(m) => m,
            GyroInput::Rate(_) => DeltaAngleMethod::Uncorrected,
        };
        Integrate {
            to,
            options,
            input,
            frame,
            timing,
            attitude: initial,
            rates: P::rate_integrator(initial, method),
            deltas: P::delta_integrator(initial, delta_method),
            prev: None,
        }
    }

    /// The attitude at the sample `w` of row `i`, or the fault that stops it.
    fn sample(
        &mut self,
        w: [P::Real; 3],
        block: &Block<P::Real>,
        i: usize,
    ) -> Result<P::Rot, Fault> {
        let what = match self.input {
            GyroInput::Rate(_) => "the rate times the time step is not finite",
            GyroInput::DeltaAngle(_) => "the corrected increment is not finite",
        };
        let overflow = |e: Error| Fault {
            row: i,
            field: 0,
            message: match e {
                Error::NonFinite => format!("the step overflows: {what}"),
                e => e.to_string(),
            },
        };
        let q = match self.input {
            GyroInput::DeltaAngle(_) => P::delta_update(&mut self.deltas, w).map_err(overflow)?,
            GyroInput::Rate(method) => {
                let dt = interval(self.timing, self.prev.map(|p| p.0), block, i)?;
                let dt = dt.map(P::Real::from_f64);
                match (method, dt, self.prev) {
                    (_, None, _) | (_, _, None) => {
                        if method == RateMethod::SecondOrder {
                            // Records the first sample (its time step is not used).
                            P::rate_update(&mut self.rates, w, P::Real::from_f64(1.0))
                                .map_err(overflow)?;
                        }
                        self.attitude
                    }
                    (RateMethod::ZeroOrderHold, Some(dt), Some((_, w0))) => match self.frame {
                        RateFrame::Body => {
                            P::rate_update(&mut self.rates, w0, dt).map_err(overflow)?
                        }
                        RateFrame::World => {
                            P::step(self.attitude, w0, dt, RateFrame::World).map_err(overflow)?
                        }
                    },
                    (RateMethod::SecondOrder, Some(dt), Some(_)) => {
                        P::rate_update(&mut self.rates, w, dt).map_err(overflow)?
                    }
                }
            }
        };
        self.prev = Some((stamp_of(self.timing, block, i), w));
        self.attitude = q;
        Ok(q)
    }
}

impl<P: Precision> Job<P> for Integrate<P> {
    fn arity(&self) -> usize {
        3
    }

    fn describe(&self) -> String {
        match self.input {
            GyroInput::Rate(_) => "3 numbers (a rate x, y, z)".into(),
            GyroInput::DeltaAngle(_) => "3 numbers (a delta angle x, y, z)".into(),
        }
    }

    fn output_shape(&self) -> (usize, usize) {
        (1, self.to.arity())
    }

    fn output_names(&self) -> Vec<String> {
        self.to.names()
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let n = input.len() / 3;
        block.quats.resize(4 * n, P::Real::default());
        for (i, row) in input.chunks_exact(3).enumerate() {
            let mut w = [row[0], row[1], row[2]];
            if self.options.degrees {
                w = w.map(|a| a.to_radians());
            }
            let q = match self.sample(w, block, i) {
                Ok(q) => P::to_xyzw(q),
                Err(f) => {
                    block.faults.push(f);
                    let (zero, one) = (P::Real::from_f64(0.0), P::Real::from_f64(1.0));
                    [zero, zero, zero, one]
                }
            };
            block.quats[4 * i..4 * i + 4].copy_from_slice(&q);
        }
        encode_block::<P>(self.to, self.options, n, block);
    }
}

/// `rot velocity`: a stream of attitudes in, the angular velocity at each row out (x, y, z in
/// rad/s, or deg/s with `--degrees`), in the body or the world frame.
///
/// As rot-core's `angular_velocities`: with `ω₋`, `ω₊` the constant body rates over the
/// intervals before and after a row (`Rotation::angular_velocity`, the log map taken the short
/// way) and `h₋`, `h₊` their lengths, `ω = (h₊ ω₋ + h₋ ω₊) / (h₋ + h₊)`; the first and last
/// rows take the rate of their one interval; world rates are `R ω_body`. A row's output needs
/// the next row, so the last row of each block waits for the next block.
pub struct Velocity<P: Precision> {
    /// The attitudes' representation.
    pub from: Repr,
    /// `--degrees`, `--orthonormalize`.
    pub options: Options,
    /// The frame of the output.
    pub frame: RateFrame,
    /// When the attitudes were taken.
    pub timing: Timing,
    /// `--skip-invalid`: a bad row is left out of the sequence; without it the sequence ends
    /// before the bad row (the row before it takes its one-sided rate).
    pub skip_invalid: bool,
    /// The last row written: its attitude and time stamp.
    before: Option<(P::Rot, Stamp)>,
    /// Rows held back by the last block.
    held: usize,
    /// No more rows come.
    ended: bool,
    /// Scratch: the good rows of a block (index, attitude, stamp).
    good: Vec<(usize, P::Rot, Stamp)>,
    /// Scratch: the faults of a block.
    faults: Vec<Fault>,
}

impl<P: Precision> Velocity<P> {
    /// The job for attitudes in `from`, rates in `frame`.
    pub fn new(
        from: Repr,
        options: Options,
        frame: RateFrame,
        timing: Timing,
        skip_invalid: bool,
    ) -> Self {
        Velocity {
            from,
            options,
            frame,
            timing,
            skip_invalid,
            before: None,
            held: 0,
            ended: false,
            good: Vec::new(),
            faults: Vec::new(),
        }
    }

    /// The seconds between two samples' stamps.
    fn seconds(&self, a: Stamp, b: Stamp) -> P::Real {
        P::Real::from_f64(match self.timing {
            Timing::Period(p) => p,
            Timing::Stamps(unit) => stamps::seconds_between(a, b, unit),
        })
    }
}

impl<P: Precision> Job<P> for Velocity<P> {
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
        (1, 3)
    }

    fn output_names(&self) -> Vec<String> {
        ["wx", "wy", "wz"].iter().map(|s| s.to_string()).collect()
    }

    fn holds_back(&self) -> usize {
        self.held
    }

    fn end_of_input(&mut self) {
        self.ended = true;
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let n = input.len() / self.from.arity();
        {
            let Block {
                quats,
                scratch,
                faults,
                ..
            } = &mut *block;
            decode_into::<P>(self.from, self.options, input, n, quats, scratch, faults, 0);
        }
        // The good rows, in order; a row whose time is not after the previous good row's is
        // at fault.
        self.good.clear();
        self.faults.clear();
        let mut decoded = std::mem::take(&mut block.faults).into_iter().peekable();
        let mut last = self.before.map(|b| b.1);
        for i in 0..n {
            if let Some(f) = decoded.next_if(|f| f.row == i) {
                self.faults.push(f);
                continue;
            }
            let prev = last;
            if let Err(f) = interval(self.timing, prev, block, i) {
                self.faults.push(f);
                continue;
            }
            let q = &block.quats[4 * i..4 * i + 4];
            let r = P::from_unit_xyzw([q[0], q[1], q[2], q[3]]);
            let t = stamp_of(self.timing, block, i);
            self.good.push((i, r, t));
            last = Some(t);
        }
        // Without --skip-invalid the stream ends at its first bad row.
        let mut ended = self.ended;
        if !self.skip_invalid {
            if let Some(first) = self.faults.first() {
                let stop = first.row;
                self.good.retain(|g| g.0 < stop);
                ended = true;
            }
        }
        self.held = 0;
        let mut written_before = self.before;
        let count = self.good.len();
        for k in 0..count {
            let (i, r, t) = self.good[k];
            let prev = if k > 0 {
                let (_, rp, tp) = self.good[k - 1];
                Some((rp, tp))
            } else {
                self.before
            };
            let next = self.good.get(k + 1).map(|&(_, rn, tn)| (rn, tn));
            if next.is_none() && !ended {
                // Waits for the next block: this row and every row after it.
                self.held = n - i;
                break;
            }
            let rate = |a: P::Rot, b: P::Rot, h: P::Real| {
                P::interval_rate(a, b, h).map_err(|e| Fault {
                    row: i,
                    field: 0,
                    message: format!("no angular velocity: {e}"),
                })
            };
            let omega = match (prev, next) {
                (Some((rp, tp)), Some((rn, tn))) => {
                    let (hl, h) = (self.seconds(tp, t), self.seconds(t, tn));
                    rate(rp, r, hl).and_then(|wl| {
                        rate(r, rn, h)
                            .map(|wr| std::array::from_fn(|c| (wl[c] * h + wr[c] * hl) / (hl + h)))
                    })
                }
                (None, Some((rn, tn))) => rate(r, rn, self.seconds(t, tn)),
                (Some((rp, tp)), None) => rate(rp, r, self.seconds(tp, t)),
                // The stream is one attitude; when it ends at a bad row, that row is the
                // error to report.
                (None, None) => Err(Fault {
                    row: i,
                    field: 0,
                    message: if self.ended {
                        "a single attitude: an angular velocity needs at least two".into()
                    } else {
                        String::new()
                    },
                }),
            };
            match omega {
                Ok(w) => {
                    let w = match self.frame {
                        RateFrame::Body => w,
                        RateFrame::World => P::rotate(r, w),
                    };
                    let w = if self.options.degrees {
                        w.map(|a| a.to_degrees())
                    } else {
                        w
                    };
                    block.values[3 * i..3 * i + 3].copy_from_slice(&w);
                }
                Err(f) => self.faults.push(f),
            }
            written_before = Some((r, t));
        }
        self.before = written_before;
        self.faults.sort_by_key(|f| f.row);
        block.faults.append(&mut self.faults);
    }
}

/// `rot unwrap`: Euler triples in, the same rotations as continuous angles out (rot-core's
/// `unwrap_euler`, continued from block to block), or each triple back in the canonical
/// ranges (`wrap_euler`).
pub struct Unwrap<F> {
    /// The triples' convention.
    pub convention: Convention,
    /// `--degrees`.
    pub options: Options,
    /// `--wrap`: back to the canonical ranges instead.
    pub wrap: bool,
    /// The last unwrapped triple of the block before (radians).
    prev: Option<[F; 3]>,
    /// Scratch: the triples in radians.
    work: Vec<[F; 3]>,
}

impl<F: Real> Unwrap<F> {
    /// The job for triples in `convention`.
    pub fn new(convention: Convention, options: Options, wrap: bool) -> Self {
        Unwrap {
            convention,
            options,
            wrap,
            prev: None,
            work: Vec::new(),
        }
    }
}

impl<P: Precision> Job<P> for Unwrap<P::Real> {
    fn arity(&self) -> usize {
        3
    }

    fn describe(&self) -> String {
        format!("3 numbers (euler:{}: three angles)", self.convention)
    }

    fn output_shape(&self) -> (usize, usize) {
        (1, 3)
    }

    fn output_names(&self) -> Vec<String> {
        Repr::Euler(self.convention).names()
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let n = input.len() / 3;
        let degrees = self.options.degrees;
        let radians = |a: P::Real| {
            if degrees {
                a.to_radians()
            } else {
                a
            }
        };
        self.work.clear();
        // The previous block's last triple goes first: unwrapping continues from it.
        let context = usize::from(!self.wrap && self.prev.is_some());
        self.work.extend(self.prev.filter(|_| !self.wrap));
        self.work.extend(
            input
                .chunks_exact(3)
                .map(|r| [r[0], r[1], r[2]].map(radians)),
        );
        let result = if self.wrap {
            P::wrap_euler(self.convention, &mut self.work)
        } else {
            P::unwrap_euler(self.convention, &mut self.work)
        };
        if let Err(e) = result {
            // Unreachable for finite input (the reader lets no other through).
            for row in 0..n {
                block.faults.push(Fault {
                    row,
                    field: 0,
                    message: e.to_string(),
                });
            }
            return;
        }
        if !self.wrap {
            self.prev = self.work.last().copied();
        }
        for (i, (out, row)) in self.work[context..]
            .iter()
            .zip(input.chunks_exact(3))
            .enumerate()
        {
            for c in 0..3 {
                // In degrees, the change is converted (a triple left as it was is written
                // back exactly as it was read).
                block.values[3 * i + c] = if degrees {
                    row[c] + (out[c] - radians(row[c])).to_degrees()
                } else {
                    out[c]
                };
            }
        }
    }
}
