// The Estimation tab's numbers: a synthetic IMU recording whose true attitude is known, replayed
// through the package's Madgwick and Mahony filters, and their attitude error against the truth.
// Every rotation comes from the rot-wasm package: the truth is `integrateRates` (the exact step
// of a rate held over each sample period), the ideal readings are `rotateVectors`, the filters are
// `Madgwick.run` and `Mahony.update`, the filters' world axes are `reexpress`, the errors are
// `angleTo` and `apply`. This file evaluates the
// smooth body-rate trajectory, draws the seeded noise and adds it. Shared with the test (Node
// imports it).
import { Rotation, Madgwick, Mahony, integrateRates, rotateVectors } from './rot.js';
import { seeded } from './time.js';

const RAD = Math.PI / 180;

/** Standard normal numbers from a uniform generator in [0, 1) (Box–Muller, both outputs used). */
export function normals(rng) {
  let spare = null;
  return () => {
    if (spare !== null) {
      const s = spare;
      spare = null;
      return s;
    }
    const u = 1 - rng(); // (0, 1]: log(u) is finite
    const v = rng();
    const r = Math.sqrt(-2 * Math.log(u));
    spare = r * Math.sin(2 * Math.PI * v);
    return r * Math.cos(2 * Math.PI * v);
  };
}

/** Standard gravity, m/s²: the accelerometer reads +G along the world's up axis at rest. */
export const G = 9.80665;

/**
 * The world's magnetic field in the filters' world axes (x toward magnetic north, y west, z up:
 * NWU, the axes the 3D view draws): 50 µT, inclination 60° (the field points down into the
 * ground in the northern hemisphere), no east component — the earth field `[b_x, 0, b_z]` that
 * Madgwick's MARG filter assumes.
 */
export const FIELD = Object.freeze([50 * Math.cos(60 * RAD), 0, -50 * Math.sin(60 * RAD)]);

/** Up in the world axes: gravity is −G along it, so specific force at rest is +G along it. */
const UP = [0, 0, 1];

/**
 * A smooth body-rate trajectory from a seed: each axis the sum of three sines with amplitudes
 * in [0.2, 0.9) rad/s, frequencies in [0.03, 0.4) Hz and random phases, so the body turns about
 * every axis at up to ~2 rad/s and every derivative of ω is continuous. Returns `rate(t)`, the
 * body angular velocity (rad/s, body axes) at `t` seconds.
 */
export function bodyRateTrajectory(seed) {
  const rng = seeded(0x9e3779b9 ^ seed);
  const terms = [0, 1, 2].map(() => [0, 1, 2].map(() => ({
    a: 0.2 + 0.7 * rng(),
    f: 2 * Math.PI * (0.03 + 0.37 * rng()),
    p: 2 * Math.PI * rng(),
  })));
  return (t) => terms.map((axis) => axis.reduce((s, { a, f, p }) => s + a * Math.sin(f * t + p), 0));
}

/** The default recording: 60 s at 100 Hz, noise and a gyro bias of a consumer-grade MEMS IMU. */
export const RECORDING_DEFAULTS = Object.freeze({
  seed: 1,
  hz: 100,
  seconds: 60,
  gyroNoise: 0.5 * RAD, // rad/s, standard deviation per sample
  gyroBias: 2 * RAD, // rad/s, magnitude of a constant bias in a seeded direction
  accNoise: 0.02, // standard deviation per component, as a fraction of G
  magNoise: 0.02, // standard deviation per component, as a fraction of |FIELD|
  // the true attitude at t = 0: yaw 120°, pitch 20°, roll −30° (intrinsic ZYX, NWU world)
  initial: Object.freeze([120 * RAD, 20 * RAD, -30 * RAD]),
});

/**
 * A synthetic IMU recording of the trajectory of `seed`: `n = hz·seconds` samples, sample `k`
 * at `t = (k + 1)/hz`. The body rate is held over each sample period at its value at the middle
 * of the period, `ωₖ = rate((k + ½)/hz)`, and the true attitude is the package's exact step of
 * that held rate, `qₖ = qₖ₋₁·exp(ωₖ dt/2)` from the attitude `initial` (ZYX angles) at t = 0
 * (`integrateRates`, zero-order hold): a filter with the exact step, no gain and no noise
 * reproduces it to rounding. The ideal readings at sample k are in the body axes of `qₖ`
 * (body → world, world NWU): the gyroscope `ωₖ`, the accelerometer the specific force of a body
 * turning about a fixed point, `qₖ⁻¹·(0, 0, +G)`, and the magnetometer `qₖ⁻¹·FIELD`.
 *
 * The measured readings add seeded white Gaussian noise (standard deviations `gyroNoise` rad/s,
 * `accNoise`·G, `magNoise`·|FIELD|, each sensor its own stream, so changing one level keeps the
 * others' draws) and a constant gyro bias of magnitude `gyroBias` rad/s along a direction drawn
 * from the seed. Returns Float64Arrays: `t` (n), `truth` (4n, [x, y, z, w]), `gyr`, `acc`,
 * `mag` (3n each), `ideal: { gyr, acc, mag }`, and `bias` ([x, y, z]), `dt`, `n`, the options.
 */
export function syntheticRecording(opts = {}) {
  const o = { ...RECORDING_DEFAULTS, ...opts };
  const { seed, hz } = o;
  const n = Math.round(hz * o.seconds);
  const dt = 1 / hz;
  const rate = bodyRateTrajectory(seed);
  // n held rates, and one more sample so that integrateRates returns the attitude after the last
  const held = new Float64Array(3 * (n + 1));
  for (let k = 0; k < n; k++) held.set(rate((k + 0.5) * dt), 3 * k);
  const start = Rotation.fromEuler('ZYX', o.initial);
  const truth = integrateRates(held, { rate: hz, method: 'zeroOrderHold', initial: start }).slice(4);
  // qₖ⁻¹ of unit quaternions: the conjugates
  const inverse = truth.slice();
  for (let k = 0; k < n; k++) for (let i = 0; i < 3; i++) inverse[4 * k + i] = -inverse[4 * k + i];
  const repeat = (v) => {
    const a = new Float64Array(3 * n);
    for (let k = 0; k < n; k++) a.set(v, 3 * k);
    return a;
  };
  const ideal = {
    gyr: held.slice(0, 3 * n),
    acc: rotateVectors(inverse, repeat(UP.map((c) => c * G))),
    mag: rotateVectors(inverse, repeat(FIELD)),
  };
  const dir = normals(seeded(0x51ed2701 ^ seed));
  const b = [dir(), dir(), dir()];
  const bn = Math.hypot(...b);
  const bias = b.map((c) => (c / bn) * o.gyroBias);
  const noisy = (clean, sigma, stream, offset = [0, 0, 0]) => {
    const z = normals(seeded(stream ^ seed));
    return clean.map((c, i) => c + offset[i % 3] + sigma * z());
  };
  const fieldNorm = Math.hypot(...FIELD);
  const t = new Float64Array(n);
  for (let k = 0; k < n; k++) t[k] = (k + 1) * dt;
  return {
    ...o,
    n,
    dt,
    t,
    start,
    truth,
    ideal,
    bias,
    gyr: noisy(ideal.gyr, o.gyroNoise, 0x6a09e667, bias),
    acc: noisy(ideal.acc, o.accNoise * G, 0xbb67ae85),
    mag: noisy(ideal.mag, o.magNoise * fieldNorm, 0x3c6ef372),
  };
}

/** The filters of the tab, in drawing order. */
export const FILTERS = {
  madgwick: { name: 'Madgwick', css: '#5ad1ff', color: 0x5ad1ff, desc: 'gradient descent on the gravity (and field) error, gain β' },
  mahony: { name: 'Mahony', css: '#ffb347', color: 0xffb347, desc: 'complementary filter: proportional k_P and integral k_I (the gyro-bias estimate)' },
};

/** The default filter settings: ahrs' Mahony gains, a Madgwick gain that converges in seconds. */
export const FILTER_DEFAULTS = Object.freeze({
  gain: 0.1, // Madgwick's β
  kp: 1, // Mahony's k_P
  ki: 0.3, // Mahony's k_I
  marg: true, // use the magnetometer
  step: 'firstOrder', // or 'exact'
  start: 'identity', // or 'truth': the filters' attitude before the first sample
});

/** Quaternion `k` of a flat array of quaternions [x, y, z, w] as a Rotation. */
const quatAt = (a, k) => Rotation.fromQuat(a.subarray(4 * k, 4 * k + 4));
const vecAt = (a, k) => a.subarray(3 * k, 3 * k + 3);

/**
 * The angle (rad) between the true and the estimated up direction in the body axes,
 * `qₜ⁻¹·z` and `qₑ⁻¹·z`: the tilt (roll and pitch) part of the attitude error, blind to heading.
 */
export function tiltError(truth, estimate) {
  const a = truth.inv().apply(UP);
  const b = estimate.inv().apply(UP);
  const cross = Math.hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
  return Math.atan2(cross, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

/**
 * The world axes each filter estimates its attitude in, as the `ahrs` package (and rot after it)
 * defines the filters: z up for both; with a magnetometer, Madgwick's earth field is
 * `[b_x, 0, b_z]` (north along x: NWU, the recording's own world) and Mahony's is
 * `[0, b_y, b_z]` (north along y: ENU). Without one neither sees north, and both keep the
 * heading they start with, in the recording's world.
 */
export function filterWorld(id, marg) {
  return id === 'mahony' && marg ? 'ENU' : 'NWU';
}

/** An attitude (body → world) from the recording's world (NWU) into `world`, body unchanged. */
const intoWorld = (r, world) => (world === 'NWU' ? r : r.reexpress({ world: ['NWU', world], body: ['FLU', 'FLU'] }));
/** An attitude from `world` back into the recording's world (NWU): what the 3D view draws. */
export const fromWorld = (r, world) => (world === 'NWU' ? r : r.reexpress({ world: [world, 'NWU'], body: ['FLU', 'FLU'] }));

/**
 * Runs both filters over the recording `rec` with the settings `opts` (see FILTER_DEFAULTS),
 * from the identity or from the true attitude at t = 0 (in the filter's world, see
 * {@link filterWorld}): Madgwick through `run` on the whole recording, Mahony one `update` per
 * sample (its gyro-bias estimate after every sample is plotted). Returns, per filter, `world`,
 * `q` (Float64Array 4n, the attitude after each sample, in `world`), `error` and `tilt`
 * (Float64Array n, rad: `angleTo` the truth re-expressed in `world`, and {@link tiltError}), and
 * for Mahony `bias` (Float64Array 3n, rad/s).
 */
export function runFilters(rec, opts = {}) {
  const o = { ...FILTER_DEFAULTS, ...opts };
  const mag = o.marg ? rec.mag : null;
  const start = (world) => (o.start === 'truth' ? intoWorld(rec.start, world) : Rotation.identity());
  const out = {};
  let world = filterWorld('madgwick', o.marg);
  const madgwick = new Madgwick({ gain: o.gain, attitude: start(world), step: o.step });
  out.madgwick = { world, q: madgwick.run(rec.gyr, rec.acc, mag, rec.dt) };
  world = filterWorld('mahony', o.marg);
  const mahony = new Mahony({ kp: o.kp, ki: o.ki, attitude: start(world), step: o.step });
  const q = new Float64Array(4 * rec.n);
  const bias = new Float64Array(3 * rec.n);
  for (let k = 0; k < rec.n; k++) {
    const r = mahony.update(vecAt(rec.gyr, k), vecAt(rec.acc, k), mag ? vecAt(mag, k) : null, rec.dt);
    q.set(r.asQuat(), 4 * k);
    bias.set(mahony.bias, 3 * k);
  }
  out.mahony = { world, q, bias };
  for (const f of Object.values(out)) {
    f.error = new Float64Array(rec.n);
    f.tilt = new Float64Array(rec.n);
    for (let k = 0; k < rec.n; k++) {
      const truth = intoWorld(quatAt(rec.truth, k), f.world);
      const est = quatAt(f.q, k);
      f.error[k] = truth.angleTo(est);
      f.tilt[k] = tiltError(truth, est);
    }
  }
  return out;
}

/**
 * Summary numbers of an error curve `e` (rad) at times `t`: `initial` (after the first sample),
 * `final`, `rms` and `max` over the second half of the recording, and `settle`, the first time
 * after which the error stays below `threshold` rad to the end (null if it ends above it).
 */
export function errorStats(t, e, threshold = 5 * RAD) {
  const n = e.length;
  let sum = 0;
  let max = 0;
  const half = Math.floor(n / 2);
  for (let k = half; k < n; k++) {
    sum += e[k] * e[k];
    max = Math.max(max, e[k]);
  }
  let last = n - 1;
  while (last >= 0 && e[last] < threshold) last--;
  return {
    initial: e[0],
    final: e[n - 1],
    rms: Math.sqrt(sum / (n - half)),
    max,
    settle: last === n - 1 ? null : last < 0 ? 0 : t[last + 1],
    threshold,
  };
}

/**
 * The whole computation of the tab for one setting: the recording, both filters, the summary
 * numbers of each filter's attitude error and tilt error, and Mahony's final bias estimate.
 */
export function estimationRun(recording = {}, filters = {}) {
  const rec = syntheticRecording(recording);
  const runs = runFilters(rec, filters);
  const stats = {};
  for (const [id, f] of Object.entries(runs)) stats[id] = { error: errorStats(rec.t, f.error), tilt: errorStats(rec.t, f.tilt) };
  const b = runs.mahony.bias;
  return { rec, runs, stats, biasEstimate: Array.from(b.subarray(b.length - 3)) };
}
