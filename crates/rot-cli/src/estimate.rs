//! The jobs that estimate attitudes from measurements: `align` (Wahba's problem, rot-core's
//! `Rotation::align_vectors`: the rotation that best maps one set of vectors onto another,
//! one per line or one per group of lines) and `ahrs` (rot-core's Madgwick and Mahony filters
//! along a stream of gyroscope, accelerometer and magnetometer readings).

use rot_core::{AttitudeFilter, Axes, Error, FilterStep};

use crate::jobs::encode_block;
use crate::motion::{interval, stamp_of, Timing};
use crate::precision::{Precision, Real};
use crate::repr::{Options, Repr};
use crate::run::{sized, Block, Fault, Job};
use crate::stamps::Stamp;

/// The identity `[x, y, z, w]`.
fn identity<F: Real>() -> [F; 4] {
    let (zero, one) = (F::from_f64(0.0), F::from_f64(1.0));
    [zero, zero, zero, one]
}

/// The three numbers of `v` from `at`.
fn vec3<F: Real>(v: &[F], at: usize) -> [F; 3] {
    [v[at], v[at + 1], v[at + 2]]
}

/// What `rot align` writes for each rotation.
#[derive(Clone, Copy, Debug)]
pub struct AlignOutput {
    /// The rotation's representation.
    pub to: Repr,
    /// `--degrees`.
    pub options: Options,
    /// `--rssd`: the root-sum-square distance after the rotation.
    pub rssd: bool,
    /// `--sensitivity`: scipy's sensitivity matrix, row by row.
    pub sensitivity: bool,
}

impl AlignOutput {
    /// Numbers per output row.
    fn width(&self) -> usize {
        self.to.arity() + usize::from(self.rssd) + 9 * usize::from(self.sensitivity)
    }

    /// The names of an output row's numbers.
    fn names(&self) -> Vec<String> {
        let mut n = self.to.names();
        if self.rssd {
            n.push("rssd".into());
        }
        if self.sensitivity {
            n.extend((0..9).map(|k| format!("s{}{}", k / 3 + 1, k % 3 + 1)));
        }
        n
    }
}

/// Why a set has no sensitivity matrix, for messages.
const NO_SENSITIVITY: &str = "no sensitivity matrix: scipy defines it for two pairs or more, \
                              none weighted infinitely";

/// `rot align`: sets of vector pairs in, the rotation that best maps the sources `b` onto the
/// targets `a` out (`rotation · b[i] ≈ a[i]` in the weighted least-squares sense, scipy's
/// order), each written in [`AlignOutput::to`], with the RSSD and sensitivity if asked.
///
/// With `pairs: Some(k)` each line holds a set: `k` targets (`3k` numbers), `k` sources,
/// then (weighted) `k` weights; one rotation per line. With `None` each line holds one pair
/// (a target, a source, then a weight if weighted) and the pairs of a group of lines (the
/// whole input, or each run of one `--group-by` value) give one rotation: the job reduces.
/// With `primary` the first pair of each set is aligned exactly (scipy's infinite weight;
/// its weight, if read, is not used).
pub struct Align<P: Precision> {
    /// What is written.
    pub output: AlignOutput,
    /// Pairs per line (`--pairs K`), or `None`: a pair per line, grouped.
    pub pairs: Option<usize>,
    /// A weight per pair is read.
    pub weighted: bool,
    /// `--primary`: the first pair of each set is aligned exactly.
    pub primary: bool,
    /// Scratch: the set being solved.
    a: Vec<[P::Real; 3]>,
    b: Vec<[P::Real; 3]>,
    w: Vec<P::Real>,
    /// Scratch: each row's RSSD and sensitivity matrix (10 numbers).
    extras: Vec<P::Real>,
    /// Scratch: the encoded rotations.
    enc: Block<P::Real>,
    /// The last group's output row.
    row: Vec<P::Real>,
}

impl<P: Precision> Align<P> {
    /// The job: `pairs` per line (or grouped lines), `weighted` rows.
    pub fn new(output: AlignOutput, pairs: Option<usize>, weighted: bool, primary: bool) -> Self {
        Align {
            output,
            pairs,
            weighted,
            primary,
            a: Vec::new(),
            b: Vec::new(),
            w: Vec::new(),
            extras: Vec::new(),
            enc: Block::new(),
            row: Vec::new(),
        }
    }

    /// Pairs read per line.
    fn per_line(&self) -> usize {
        self.pairs.unwrap_or(1)
    }

    /// Solves the set in `self.a`, `self.b`, `self.w` (`w` unused when unweighted and not
    /// primary): the rotation as `[x, y, z, w]` and the RSSD and sensitivity (10 numbers,
    /// written to `extras`), or why not.
    fn solve(&mut self, extras: &mut [P::Real]) -> Result<[P::Real; 4], String> {
        if self.primary {
            if !self.weighted {
                self.w.clear();
                self.w.resize(self.a.len(), P::Real::from_f64(1.0));
            }
            self.w[0] = P::Real::from_f64(f64::INFINITY);
        }
        let weights = (self.weighted || self.primary).then_some(&self.w[..]);
        let (r, rssd, sens) = P::align(&self.a, &self.b, weights).map_err(|e| e.to_string())?;
        if self.output.rssd && !rssd.is_finite() {
            return Err(format!(
                "the RSSD overflows {} (the vectors or weights are too large)",
                P::Real::NAME
            ));
        }
        extras[0] = rssd;
        match sens {
            Some(m) => {
                for (d, s) in extras[1..10].iter_mut().zip(m.iter().flatten()) {
                    *d = *s;
                }
                if self.output.sensitivity && !extras[1..10].iter().all(|x| x.is_finite()) {
                    return Err(format!(
                        "the sensitivity matrix overflows {} (the set is too close to \
                         degenerate, or its vectors too small)",
                        P::Real::NAME
                    ));
                }
            }
            None if self.output.sensitivity => return Err(NO_SENSITIVITY.into()),
            None => {}
        }
        Ok(P::to_xyzw(r))
    }

    /// The output rows of the `n` rotations in `self.enc.quats` and their `extras` into
    /// `values` (`width` numbers each), the gimbal-lock flags into `locked`.
    fn write_rows(&mut self, n: usize, values: &mut [P::Real], locked: &mut [bool]) {
        let AlignOutput { to, options, .. } = self.output;
        self.enc.reset(n, to.arity());
        encode_block::<P>(to, options, n, &mut self.enc);
        let (k, width) = (to.arity(), self.output.width());
        for i in 0..n {
            let d = &mut values[width * i..width * (i + 1)];
            d[..k].copy_from_slice(&self.enc.values[k * i..k * (i + 1)]);
            let mut at = k;
            if self.output.rssd {
                d[at] = self.extras[10 * i];
                at += 1;
            }
            if self.output.sensitivity {
                d[at..at + 9].copy_from_slice(&self.extras[10 * i + 1..10 * i + 10]);
            }
            locked[i] = self.enc.locked[i];
        }
    }
}

impl<P: Precision> Job<P> for Align<P> {
    fn arity(&self) -> usize {
        self.per_line() * (6 + usize::from(self.weighted))
    }

    fn describe(&self) -> String {
        let k = self.per_line();
        let w = if self.weighted {
            format!(", then {k} weight{}", if k == 1 { "" } else { "s" })
        } else {
            String::new()
        };
        match k {
            1 => format!(
                "{} numbers (a target x, y, z, then a source x, y, z{w})",
                <Self as Job<P>>::arity(self)
            ),
            _ => format!(
                "{} numbers ({k} targets x, y, z, then {k} sources{w})",
                <Self as Job<P>>::arity(self)
            ),
        }
    }

    fn output_shape(&self) -> (usize, usize) {
        match self.pairs {
            Some(_) => (1, self.output.width()),
            // Each pair is folded into its group as it was read (7 numbers: a, b, weight).
            None => (1, 7),
        }
    }

    fn output_names(&self) -> Vec<String> {
        self.output.names()
    }

    fn reduces(&self) -> bool {
        self.pairs.is_none()
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let k = self.per_line();
        let arity = <Self as Job<P>>::arity(self);
        let n = input.len() / arity;
        let (zero, weighted) = (P::Real::from_f64(0.0), self.weighted);
        // A negative weight is pointed at (its field), before the set is solved.
        let negative =
            |row: &[P::Real]| (0..k).filter(|_| weighted).find(|&j| row[6 * k + j] < zero);
        if self.pairs.is_none() {
            for (i, row) in input.chunks_exact(arity).enumerate() {
                if let Some(j) = negative(row) {
                    block.faults.push(Fault {
                        row: i,
                        field: 6 + j,
                        message: "weight is negative".into(),
                    });
                    continue;
                }
                let d = &mut block.values[7 * i..7 * i + 7];
                d[..6].copy_from_slice(&row[..6]);
                d[6] = if self.weighted {
                    row[6]
                } else {
                    P::Real::from_f64(1.0)
                };
            }
            return;
        }
        let mut quats = std::mem::take(&mut self.enc.quats);
        let q = sized(&mut quats, 4 * n);
        let mut extras = std::mem::take(&mut self.extras);
        let ex = sized(&mut extras, 10 * n);
        for (i, row) in input.chunks_exact(arity).enumerate() {
            let fault = |field, message| Fault {
                row: i,
                field,
                message,
            };
            let result = match negative(row) {
                Some(j) => Err(fault(6 * k + j, "weight is negative".into())),
                None => {
                    self.a.clear();
                    self.b.clear();
                    self.w.clear();
                    self.a.extend((0..k).map(|j| vec3(row, 3 * j)));
                    self.b.extend((0..k).map(|j| vec3(row, 3 * (k + j))));
                    if self.weighted {
                        self.w.extend_from_slice(&row[6 * k..7 * k]);
                    }
                    self.solve(&mut ex[10 * i..10 * i + 10])
                        .map_err(|m| fault(0, format!("no rotation for these pairs: {m}")))
                }
            };
            match result {
                Ok(r) => q[4 * i..4 * i + 4].copy_from_slice(&r),
                Err(f) => {
                    q[4 * i..4 * i + 4].copy_from_slice(&identity());
                    block.faults.push(f);
                }
            }
        }
        self.enc.quats = quats;
        self.extras = extras;
        let Block { values, locked, .. } = block;
        self.write_rows(n, values, locked);
    }

    fn fold(&mut self, row: &[P::Real]) {
        self.a.push(vec3(row, 0));
        self.b.push(vec3(row, 3));
        self.w.push(row[6]);
    }

    fn emit(&mut self) -> Result<(&[P::Real], bool), String> {
        let mut extras = [P::Real::from_f64(0.0); 10];
        let result = self.solve(&mut extras);
        self.a.clear();
        self.b.clear();
        self.w.clear();
        let q = result.map_err(|m| format!("no rotation for this group's pairs: {m}"))?;
        sized(&mut self.enc.quats, 4).copy_from_slice(&q);
        sized(&mut self.extras, 10).copy_from_slice(&extras);
        let width = self.output.width();
        let mut row = std::mem::take(&mut self.row);
        let mut locked = [false];
        self.write_rows(1, sized(&mut row, width), &mut locked);
        self.row = row;
        Ok((&self.row[..width], locked[0]))
    }
}

/// Which filter `rot ahrs` runs, with its gains (checked by [`Ahrs::new`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FilterSpec<F> {
    /// Madgwick's gradient-descent filter with gain `β`.
    Madgwick {
        /// `β`.
        gain: F,
    },
    /// Mahony's complementary filter.
    Mahony {
        /// The proportional gain.
        k_p: F,
        /// The integral gain.
        k_i: F,
        /// The initial gyroscope-bias estimate (rad/s).
        bias: [F; 3],
    },
}

/// The attitude `rot ahrs` starts from.
#[derive(Clone, Copy, Debug)]
pub enum Initial<R> {
    /// A given attitude (`--initial REPR:NUMBERS`, or the identity).
    Fixed(R),
    /// The TRIAD attitude of the first line's accelerometer and magnetometer readings, in
    /// the filter's world axes ([`FilterSpec::world`]).
    Triad,
}

impl<F> FilterSpec<F> {
    /// The world axes the filter settles in (z up, along the specific force at rest; the
    /// horizontal part of the magnetic field along x for Madgwick, along y for Mahony, as
    /// ahrs writes their reference fields): north-west-up for Madgwick, east-north-up for
    /// Mahony. Without a magnetometer only z is fixed.
    pub fn world(&self) -> Axes {
        match self {
            FilterSpec::Madgwick { .. } => Axes::NWU,
            FilterSpec::Mahony { .. } => Axes::ENU,
        }
    }
}

/// A running filter.
enum Filter<P: Precision> {
    Madgwick(P::Madgwick),
    Mahony(P::Mahony),
}

/// One sample through either filter (rot-core's `AttitudeFilter::update_with`): the readings
/// as the rows give them, the magnetometer's if the rows have one.
fn update<F>(
    s: &mut F,
    gyr: [F::Real; 3],
    acc: [F::Real; 3],
    mag: Option<[F::Real; 3]>,
    dt: F::Real,
) -> Result<F::Rotation, Error>
where
    F: AttitudeFilter<Vec3: From<[F::Real; 3]>>,
{
    s.update_with(gyr.into(), acc.into(), mag.map(Into::into), dt)
}

impl<P: Precision> Clone for Filter<P> {
    fn clone(&self) -> Self {
        match self {
            Filter::Madgwick(s) => Filter::Madgwick(*s),
            Filter::Mahony(s) => Filter::Mahony(*s),
        }
    }
}

/// `rot ahrs`: gyroscope, accelerometer (and magnetometer) readings in, six (or nine)
/// numbers a row, the filter's attitude at each row out, written in `to` (then, with
/// `bias`, Mahony's bias estimate).
///
/// As ahrs runs a recording: the first row's attitude is the initial one (its readings are
/// only used for [`Initial::Triad`]); each later row's is the filter updated with that row's
/// readings over the interval since the row before. A row at fault leaves the filter as it
/// was (the next interval starts at the last row taken).
pub struct Ahrs<P: Precision> {
    /// The output representation.
    pub to: Repr,
    /// `--degrees`: rates in deg/s (and the bias out), angles out in degrees.
    pub options: Options,
    /// When the samples were taken.
    pub timing: Timing,
    /// Rows carry a magnetometer reading (the MARG updates).
    pub mag: bool,
    /// `--bias`: Mahony's bias estimate written after the attitude.
    pub bias: bool,
    spec: FilterSpec<P::Real>,
    step: FilterStep,
    initial: Initial<P::Rot>,
    filter: Option<Filter<P>>,
    /// The time stamp of the last row taken.
    prev: Option<Stamp>,
    /// Scratch: each row's bias.
    biases: Vec<P::Real>,
    enc: Block<P::Real>,
}

impl<P: Precision> Ahrs<P> {
    /// The job, or why the gains are refused.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        to: Repr,
        options: Options,
        timing: Timing,
        spec: FilterSpec<P::Real>,
        step: FilterStep,
        initial: Initial<P::Rot>,
        mag: bool,
        bias: bool,
    ) -> Result<Self, String> {
        let job = Ahrs {
            to,
            options,
            timing,
            mag,
            bias,
            spec,
            step,
            initial,
            filter: None,
            prev: None,
            biases: Vec::new(),
            enc: Block::new(),
        };
        // The gains are checked once, before any line is read.
        job.start(P::from_unit_xyzw(identity()))?;
        Ok(job)
    }

    /// The filter at attitude `q`.
    fn start(&self, q: P::Rot) -> Result<Filter<P>, String> {
        match self.spec {
            FilterSpec::Madgwick { gain } => P::madgwick(gain, q, self.step)
                .map(Filter::Madgwick)
                .map_err(|e| format!("--gain {gain}: {e}")),
            FilterSpec::Mahony { k_p, k_i, bias } => P::mahony(k_p, k_i, q, bias, self.step)
                .map(Filter::Mahony)
                .map_err(|e| format!("--kp {k_p} --ki {k_i}: {e}")),
        }
    }

    /// The attitude after row `i` (readings `row`), or the fault that stops it.
    fn sample(
        &mut self,
        row: &[P::Real],
        block: &Block<P::Real>,
        i: usize,
    ) -> Result<P::Rot, Fault> {
        let mut gyr = vec3(row, 0);
        if self.options.degrees {
            gyr = gyr.map(|a| a.to_radians());
        }
        let acc = vec3(row, 3);
        let mag = self.mag.then(|| vec3(row, 6));
        let fault = |field, message| Fault {
            row: i,
            field,
            message,
        };
        let stamp = stamp_of(self.timing, block, i);
        let Some(filter) = self.filter.as_mut() else {
            let q = match self.initial {
                Initial::Fixed(q) => q,
                Initial::Triad => {
                    let m = mag.unwrap_or([P::Real::from_f64(0.0); 3]);
                    P::gravity_and_field(acc, m, self.spec.world(), P::Real::from_f64(0.0))
                        .map_err(|e| {
                            fault(
                                3,
                                format!("no initial attitude from these readings (TRIAD): {e}"),
                            )
                        })?
                }
            };
            let f = self.start(q).map_err(|m| fault(0, m))?;
            self.filter = Some(f);
            self.prev = Some(stamp);
            return Ok(q);
        };
        let dt = interval(self.timing, self.prev, block, i)?
            .map(P::Real::from_f64)
            .unwrap_or(P::Real::from_f64(0.0));
        let q = match filter {
            Filter::Madgwick(s) => update(s, gyr, acc, mag, dt),
            Filter::Mahony(s) => update(s, gyr, acc, mag, dt),
        }
        .map_err(|e| fault(0, format!("the filter refused this sample: {e}")))?;
        self.prev = Some(stamp);
        Ok(q)
    }

    /// Mahony's bias estimate now (zero for Madgwick).
    fn bias_now(&self) -> [P::Real; 3] {
        match &self.filter {
            Some(Filter::Mahony(s)) => P::mahony_bias(s),
            _ => match self.spec {
                FilterSpec::Mahony { bias, .. } => bias,
                FilterSpec::Madgwick { .. } => [P::Real::from_f64(0.0); 3],
            },
        }
    }
}

impl<P: Precision> Job<P> for Ahrs<P> {
    fn arity(&self) -> usize {
        if self.mag {
            9
        } else {
            6
        }
    }

    fn describe(&self) -> String {
        if self.mag {
            "9 numbers (gyroscope x, y, z, accelerometer x, y, z, magnetometer x, y, z)".into()
        } else {
            "6 numbers (gyroscope x, y, z, accelerometer x, y, z)".into()
        }
    }

    fn output_shape(&self) -> (usize, usize) {
        (1, self.to.arity() + 3 * usize::from(self.bias))
    }

    fn output_names(&self) -> Vec<String> {
        let mut n = self.to.names();
        if self.bias {
            n.extend(["bx", "by", "bz"].map(String::from));
        }
        n
    }

    fn convert(&mut self, input: &[P::Real], block: &mut Block<P::Real>) {
        let arity = <Self as Job<P>>::arity(self);
        let n = input.len() / arity;
        let mut quats = std::mem::take(&mut self.enc.quats);
        let q = sized(&mut quats, 4 * n);
        let mut biases = std::mem::take(&mut self.biases);
        let bs = sized(&mut biases, 3 * n);
        for (i, row) in input.chunks_exact(arity).enumerate() {
            let mut b = [P::Real::from_f64(0.0); 3];
            // A row refused here, after the filter took it, leaves the filter as it was.
            let saved = (self.filter.clone(), self.prev);
            let result = self.sample(row, block, i).and_then(|r| {
                b = self.bias_now();
                if self.options.degrees {
                    b = b.map(|x| x.to_degrees());
                }
                if self.bias && !b.iter().all(|x| x.is_finite()) {
                    return Err(Fault {
                        row: i,
                        field: 0,
                        message: format!("the bias estimate overflows {}", P::Real::NAME),
                    });
                }
                Ok(r)
            });
            match result {
                Ok(r) => q[4 * i..4 * i + 4].copy_from_slice(&P::to_xyzw(r)),
                Err(f) => {
                    (self.filter, self.prev) = saved;
                    q[4 * i..4 * i + 4].copy_from_slice(&identity());
                    block.faults.push(f);
                }
            }
            bs[3 * i..3 * i + 3].copy_from_slice(&b);
        }
        self.enc.quats = quats;
        self.enc.reset(n, self.to.arity());
        encode_block::<P>(self.to, self.options, n, &mut self.enc);
        let (k, width) = (
            self.to.arity(),
            self.to.arity() + 3 * usize::from(self.bias),
        );
        for i in 0..n {
            let d = &mut block.values[width * i..width * (i + 1)];
            d[..k].copy_from_slice(&self.enc.values[k * i..k * (i + 1)]);
            if self.bias {
                d[k..].copy_from_slice(&biases[3 * i..3 * i + 3]);
            }
            block.locked[i] = self.enc.locked[i];
        }
        self.biases = biases;
    }
}
