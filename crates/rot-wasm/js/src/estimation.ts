// Orientation from measurements: the rotation that best aligns two sets of vectors (Wahba's
// problem, scipy's `align_vectors`), the attitude from one accelerometer and one magnetometer
// reading (TRIAD), and the Madgwick and Mahony attitude filters, one sample at a time or over a
// whole recording. rot-core computes everything in f64; a filter object here only keeps the
// state (attitude, bias) between calls.
import * as raw from '#glue';
import { GRAVITY_FIELD_OPTS, isNumbers, MADGWICK_OPTS, MAHONY_OPTS, number, numbers, options, outArrayFor } from './checks.js';
import { refused, show, typeName } from './errors.js';
import { frameCode } from './frames.js';
import type { FrameName } from './frames.js';
import { h64, IN, OUT, writeNumbers } from './memory.js';
import { Rotation, rotation, scratchRotation } from './rotation.js';
import { putSlot, takeSlot } from './series.js';
import type { Numbers, Vec3 } from './types.js';

/**
 * A set of 3D vectors: an array of `[x, y, z]` (arrays or typed arrays of 3 numbers), or flat
 * numbers, 3 per vector (`[x0, y0, z0, x1, …]`, a plain array or any typed array).
 */
export type Vectors = Numbers | readonly Numbers[];

/** What {@link Rotation.alignVectors} finds. */
export interface Alignment {
  /** The rotation `R` that best maps the sources onto the targets: `R.apply(b[i]) ≈ a[i]`. */
  rotation: Rotation;
  /**
   * The root-sum-square distance after alignment, `√(Σᵢ wᵢ |a[i] − R b[i]|²)` (scipy's
   * `rssd`).
   */
  rssd: number;
  /**
   * scipy's sensitivity matrix (9 numbers, row-major): the covariance of the rotation vector
   * of the error per unit variance of the vectors' errors. `null` where scipy defines none:
   * with an infinite weight, and for a single pair.
   */
  sensitivity: Float64Array | null;
}

/** Options of {@link Rotation.fromGravityAndField}. */
export interface GravityFieldOptions {
  /**
   * The world axes of the attitude, always given: `'NED'` (x north, y east, z down) or `'ENU'`
   * (x east, y north, z up), or any {@link FrameName} (a world frame's forward is north).
   */
  world: FrameName;
  /** The magnetic declination, east positive (the angle from true north to magnetic north); default 0. */
  declination?: number;
  /** `declination` in degrees instead of radians. */
  degrees?: boolean;
}

/**
 * How a filter advances its attitude each sample: `'firstOrder'` (the default), the filters as
 * defined (ahrs, the C originals), `q ← normalise(q + q̇ dt)`; `'exact'`, the exact step of
 * {@link Rotation.integrate}, `q ← q·exp(ω dt/2)` (a deviation from the reference filters).
 */
export type FilterStepName = 'firstOrder' | 'exact';

/** Options of {@link Madgwick}'s constructor. */
export interface MadgwickOptions {
  /** The gain β (≥ 0, finite); default 0.033, ahrs' default for gyroscope + accelerometer (ahrs uses 0.041 with a magnetometer). */
  gain?: number;
  /** The attitude (body → world) before the first sample; default the identity. */
  attitude?: Rotation;
  /** How the attitude is advanced each sample; default `'firstOrder'`. */
  step?: FilterStepName;
}

/** Options of {@link Mahony}'s constructor. */
export interface MahonyOptions {
  /** The proportional gain k_P (≥ 0, finite); default 1, ahrs' default. */
  kp?: number;
  /** The integral gain k_I (≥ 0, finite); default 0.3, ahrs' default. */
  ki?: number;
  /** The attitude (body → world) before the first sample; default the identity. */
  attitude?: Rotation;
  /** The gyroscope bias estimate (rad/s, 3 numbers) before the first sample; default zero. */
  bias?: Numbers;
  /** How the attitude is advanced each sample; default `'firstOrder'`. */
  step?: FilterStepName;
}

/**
 * Copies the vectors `v` ({@link Vectors}) into f64 batch slot `slot`, checked: the number of
 * vectors.
 */
function putVectors(where: string, name: string, v: unknown, slot: number): number {
  if (Array.isArray(v) && v.length > 0 && typeof v[0] !== 'number') {
    const n = v.length;
    const ptr = raw.buffer_f64(slot, 3 * n);
    if (ptr === 0) throw refused(where, `${name} of ${n} vectors`);
    const h = h64();
    const at = ptr / 8;
    for (let i = 0; i < n; i++) {
      const p = numbers(where, `${name}[${i}]`, v[i], 3);
      h[at + 3 * i] = p[0];
      h[at + 3 * i + 1] = p[1];
      h[at + 3 * i + 2] = p[2];
    }
    return n;
  }
  if (!isNumbers(v)) {
    throw new TypeError(`${where}: ${name} must be an array of [x, y, z] vectors or of 3 numbers per vector, got ${typeName(v)}`);
  }
  if (v.length % 3 !== 0) {
    throw new RangeError(`${where}: ${name} must hold 3 numbers per vector, got ${v.length} numbers: ${show(v)}`);
  }
  numbers(where, name, v, v.length);
  writeNumbers(where, name, v, slot);
  return v.length / 3;
}

/** {@link Rotation.alignVectors}. */
export function alignVectors(a: unknown, b: unknown, weights: unknown): Alignment {
  const where = 'Rotation.alignVectors';
  const n = putVectors(where, 'a', a, 0);
  const m = putVectors(where, 'b', b, 1);
  if (m !== n) {
    throw new RangeError(`${where}: a (the targets) and b (the sources) must hold the same number of vectors, got ${n} and ${m}`);
  }
  const weighted = weights !== undefined && weights !== null;
  if (weighted) {
    if (!isNumbers(weights)) throw new TypeError(`${where}: weights must be an array of ${n} numbers (one per pair), got ${typeName(weights)}`);
    numbers(where, 'weights', weights, n);
    writeNumbers(where, 'weights', weights, 2);
  }
  if (raw.align_vectors(n, weighted) !== 0) throw refused(where, `${n} pairs of vectors`);
  const h = h64();
  const o = OUT;
  return {
    rotation: scratchRotation(),
    rssd: h[o + 4],
    sensitivity: h[o + 5] === 1 ? h.slice(o + 6, o + 15) : null,
  };
}

/** {@link Rotation.fromGravityAndField}. */
export function fromGravityAndField(acc: unknown, mag: unknown, opts: unknown): Rotation {
  const where = 'Rotation.fromGravityAndField';
  const a = numbers(where, 'acc', acc, 3);
  const m = numbers(where, 'mag', mag, 3);
  const o = options(where, opts, GRAVITY_FIELD_OPTS);
  if (o.world === undefined) {
    throw new TypeError(`${where}: the world axes are required: { world: 'NED' } or { world: 'ENU' } (or another frame name)`);
  }
  const world = frameCode(where, 'world', o.world);
  const d = o.declination === undefined ? 0 : (o.declination as number);
  if (raw.from_gravity_and_field(a[0], a[1], a[2], m[0], m[1], m[2], world, d, o.degrees === true) !== 0) {
    throw refused(where, `acc = ${show(acc)}, mag = ${show(mag)}, declination = ${d}`);
  }
  return scratchRotation();
}

/** The code of a filter step name (0 first order, 1 exact), checked. */
function stepCode(where: string, step: unknown): number {
  if (step === undefined || step === 'firstOrder') return 0;
  if (step === 'exact') return 1;
  throw new RangeError(`${where}: step must be 'firstOrder' or 'exact', got ${JSON.stringify(step)}`);
}

/** The attitude option of a filter (the identity if not given), checked. */
function initialAttitude(where: string, attitude: unknown): Rotation {
  return attitude === undefined ? Rotation.identity() : rotation(where, 'attitude', attitude);
}

/** rot-core's check of a filter's gains (kind 0 Madgwick, 1 Mahony). */
function checkGains(where: string, kind: number, g1: number, g2: number, step: number, what: string): void {
  if (raw.filter_check(kind, g1, g2, step) !== 0) throw refused(where, what);
}

/** Writes a filter's state (attitude, bias) to the scratch input. */
function putState(q: Rotation, bias: Vec3): Float64Array {
  const h = h64();
  const [x, y, z, w] = q.asQuat();
  h[IN] = x;
  h[IN + 1] = y;
  h[IN + 2] = z;
  h[IN + 3] = w;
  h[IN + 4] = bias[0];
  h[IN + 5] = bias[1];
  h[IN + 6] = bias[2];
  return h;
}

/** The bias of the state in the scratch output. */
function outBias(): Vec3 {
  const h = h64();
  return [h[OUT + 4], h[OUT + 5], h[OUT + 6]];
}

/**
 * One sample through a filter: `update(gyr, acc, mag, dt)` or `update(gyr, acc, dt)` (no
 * magnetometer), from the state (`q`, `bias`). The new state is in the scratch output.
 */
function filterUpdate(where: string, kind: number, g1: number, g2: number, step: number, q: Rotation, bias: Vec3, gyr: unknown, acc: unknown, magOrDt: unknown, dtArg: unknown): void {
  const imuOnly = typeof magOrDt === 'number' && dtArg === undefined;
  const mag = imuOnly ? undefined : magOrDt;
  const dt = imuOnly ? magOrDt : dtArg;
  const g = numbers(where, 'gyr', gyr, 3);
  const a = numbers(where, 'acc', acc, 3);
  const marg = mag !== undefined && mag !== null;
  const m = marg ? numbers(where, 'mag', mag, 3) : undefined;
  number(where, 'dt', dt);
  const h = putState(q, bias);
  for (let i = 0; i < 3; i++) {
    h[IN + 7 + i] = g[i];
    h[IN + 10 + i] = a[i];
    h[IN + 13 + i] = m === undefined ? 0 : m[i];
  }
  if (raw.filter_update(kind, g1, g2, step, marg, dt as number) !== 0) {
    throw refused(where, `gyr = ${show(gyr)}, acc = ${show(acc)}${marg ? `, mag = ${show(mag)}` : ''}, dt = ${dt}`);
  }
}

/** A Float64Array of 3 numbers per sample, checked. */
function samples(where: string, name: string, v: unknown, n: number): Float64Array {
  if (!(v instanceof Float64Array)) {
    throw new TypeError(`${where}: ${name} must be a Float64Array of 3 numbers per sample, got ${typeName(v)}`);
  }
  if (n < 0 ? v.length % 3 !== 0 : v.length !== 3 * n) {
    const want = n < 0 ? 'a multiple of 3' : `${3 * n} (3 for each of the ${n} samples of gyr)`;
    throw new RangeError(`${where}: ${name} must have length ${want}, got ${v.length}`);
  }
  return v;
}

/**
 * A recording through a filter: `run(gyr, acc, mag, dt, out?)` or `run(gyr, acc, dt, out?)`
 * (no magnetometer), from the state (`q`, `bias`): the attitudes (4 numbers each), and the
 * final state in the scratch output.
 */
function filterRun(where: string, kind: number, g1: number, g2: number, step: number, q: Rotation, bias: Vec3, gyr: unknown, acc: unknown, magOrDt: unknown, dtOrOut: unknown, outArg: unknown): Float64Array {
  const imuOnly = typeof magOrDt === 'number';
  const mag = imuOnly ? undefined : magOrDt;
  const dt = imuOnly ? magOrDt : dtOrOut;
  const out = imuOnly ? dtOrOut : outArg;
  const g = samples(where, 'gyr', gyr, -1);
  const n = g.length / 3;
  const a = samples(where, 'acc', acc, n);
  const marg = mag !== undefined && mag !== null;
  const m = marg ? samples(where, 'mag', mag, n) : undefined;
  number(where, 'dt', dt);
  const result = outArrayFor(where, out, Float64Array, 4 * n, 'out');
  putSlot(where, 'gyr', g, 0, false);
  putSlot(where, 'acc', a, 1, false);
  if (m !== undefined) putSlot(where, 'mag', m, 2, false);
  putState(q, bias);
  if (raw.filter_run(kind, g1, g2, step, n, marg, dt as number) !== 0) throw refused(where, `${n} samples, dt = ${dt}`);
  return takeSlot(where, Float64Array, 4 * n, result, false);
}

const NO_BIAS: Vec3 = [0, 0, 0];

/**
 * Madgwick's attitude filter (2010): gradient descent on the accelerometer's (and
 * magnetometer's) direction error, fused with the gyroscope, as the `ahrs` package (0.4.0)
 * implements it, in rot-core (f64). The attitude turns body (sensor) coordinates into world
 * coordinates, z up; with a magnetometer the earth field is taken as `[b_x, 0, b_z]` (x toward
 * magnetic north). ahrs' guards: a gyroscope reading of exactly zero leaves the attitude
 * unchanged; a zero accelerometer or magnetometer reading skips the correction.
 *
 * Units: gyroscope rad/s, accelerometer and magnetometer any units (only their directions
 * matter), `dt` seconds. Quaternions are `[x, y, z, w]` (ahrs writes `[w, x, y, z]`).
 * @example
 * const f = new Madgwick({ gain: 0.041 });
 * const q = f.update(gyr, acc, mag, 0.01);                    // one sample (mag: null for none)
 * const all = new Madgwick().run(gyrs, accs, null, 0.01);     // Float64Array, 4 per sample
 */
export class Madgwick {
  #attitude: Rotation;
  readonly #gain: number;
  readonly #step: number;

  /**
   * @throws TypeError for an unknown option or an attitude that is not a Rotation; RangeError
   * for a gain that is negative or not finite, or an unknown step.
   */
  constructor(opts?: MadgwickOptions) {
    const where = 'new Madgwick';
    const o = options(where, opts, MADGWICK_OPTS);
    this.#gain = o.gain === undefined ? 0.033 : (o.gain as number);
    this.#step = stepCode(where, o.step);
    this.#attitude = initialAttitude(where, o.attitude);
    checkGains(where, 0, this.#gain, 0, this.#step, `gain = ${this.#gain}`);
  }

  /** The attitude estimate (body → world) after the last sample. */
  get attitude(): Rotation {
    return this.#attitude;
  }

  /** The gain β. */
  get gain(): number {
    return this.#gain;
  }

  /** How the attitude is advanced each sample. */
  get step(): FilterStepName {
    return this.#step === 1 ? 'exact' : 'firstOrder';
  }

  /**
   * Advances the filter by one sample: the gyroscope reading `gyr` (rad/s), the accelerometer
   * reading `acc` and the magnetometer reading `mag` (3 numbers each, body axes; `mag` `null`
   * or `undefined`, or left out as in `update(gyr, acc, dt)`, for the gyroscope and
   * accelerometer alone), `dt` seconds after the previous one. Returns the new attitude.
   * @throws TypeError for readings that are not arrays of numbers; RangeError for a wrong
   * length, a non-finite reading, or `dt` not finite and > 0. A refused sample leaves the
   * filter unchanged.
   */
  update(gyr: Numbers, acc: Numbers, mag: Numbers | null | undefined, dt: number): Rotation;
  update(gyr: Numbers, acc: Numbers, dt: number): Rotation;
  update(gyr: Numbers, acc: Numbers, magOrDt: Numbers | number | null | undefined, dt?: number): Rotation {
    filterUpdate('Madgwick.update', 0, this.#gain, 0, this.#step, this.#attitude, NO_BIAS, gyr, acc, magOrDt, dt);
    this.#attitude = scratchRotation();
    return this.#attitude;
  }

  /**
   * Runs a whole recording through the filter: `gyr`, `acc` and `mag` (or `null`, or left
   * out as in `run(gyr, acc, dt)`) are `Float64Array`s of 3 numbers per sample, the samples
   * `dt` seconds apart. Returns the attitude after every sample as quaternions `[x, y, z, w]`
   * (4 numbers per sample) in a new `Float64Array` (or `out`); the filter then holds the last
   * one. The same numbers as {@link Madgwick.update} sample by sample.
   * @throws TypeError for arrays that are not `Float64Array`s; RangeError for lengths that
   * differ, a non-finite reading, or `dt` not finite and > 0 (every sample is checked before
   * any is used: a refused recording leaves the filter unchanged).
   */
  run(gyr: Float64Array, acc: Float64Array, mag: Float64Array | null | undefined, dt: number, out?: Float64Array): Float64Array;
  run(gyr: Float64Array, acc: Float64Array, dt: number, out?: Float64Array): Float64Array;
  run(gyr: Float64Array, acc: Float64Array, magOrDt: Float64Array | number | null | undefined, dtOrOut?: number | Float64Array, out?: Float64Array): Float64Array {
    const result = filterRun('Madgwick.run', 0, this.#gain, 0, this.#step, this.#attitude, NO_BIAS, gyr, acc, magOrDt, dtOrOut, out);
    this.#attitude = scratchRotation();
    return result;
  }
}

/**
 * Mahony's complementary attitude filter (explicit complementary filter, 2008): the
 * gyroscope corrected by a proportional and an integral term of the direction error of the
 * accelerometer (and magnetometer), as the `ahrs` package (0.4.0) implements it, in rot-core
 * (f64). The integral term is the gyroscope bias estimate, {@link Mahony.bias}. The attitude
 * turns body (sensor) coordinates into world coordinates, z up; ahrs' guards and units as
 * {@link Madgwick}'s.
 * @example
 * const f = new Mahony({ kp: 1, ki: 0.3 });
 * f.update(gyr, acc, null, 0.01);
 * f.bias;                                                     // [x, y, z] rad/s
 */
export class Mahony {
  #attitude: Rotation;
  #bias: Vec3;
  readonly #kp: number;
  readonly #ki: number;
  readonly #step: number;

  /**
   * @throws TypeError for an unknown option, an attitude that is not a Rotation or a bias that
   * is not 3 numbers; RangeError for gains that are negative or not finite, a non-finite bias,
   * or an unknown step.
   */
  constructor(opts?: MahonyOptions) {
    const where = 'new Mahony';
    const o = options(where, opts, MAHONY_OPTS);
    this.#kp = o.kp === undefined ? 1 : (o.kp as number);
    this.#ki = o.ki === undefined ? 0.3 : (o.ki as number);
    this.#step = stepCode(where, o.step);
    this.#attitude = initialAttitude(where, o.attitude);
    if (o.bias === undefined) {
      this.#bias = [0, 0, 0];
    } else {
      const b = numbers(where, 'bias', o.bias, 3);
      this.#bias = [b[0], b[1], b[2]];
      if (!this.#bias.every(Number.isFinite)) throw new RangeError(`${where}: bias must be finite, got ${show(o.bias)}`);
    }
    checkGains(where, 1, this.#kp, this.#ki, this.#step, `kp = ${this.#kp}, ki = ${this.#ki}`);
  }

  /** The attitude estimate (body → world) after the last sample. */
  get attitude(): Rotation {
    return this.#attitude;
  }

  /** The gyroscope bias estimate (rad/s, body axes): the integral term, as ahrs keeps it. */
  get bias(): Vec3 {
    return [this.#bias[0], this.#bias[1], this.#bias[2]];
  }

  /** The proportional gain k_P. */
  get kp(): number {
    return this.#kp;
  }

  /** The integral gain k_I. */
  get ki(): number {
    return this.#ki;
  }

  /** How the attitude is advanced each sample. */
  get step(): FilterStepName {
    return this.#step === 1 ? 'exact' : 'firstOrder';
  }

  /**
   * Advances the filter by one sample, as {@link Madgwick.update} (the bias estimate too).
   * @throws as {@link Madgwick.update}; a refused sample leaves the filter unchanged.
   */
  update(gyr: Numbers, acc: Numbers, mag: Numbers | null | undefined, dt: number): Rotation;
  update(gyr: Numbers, acc: Numbers, dt: number): Rotation;
  update(gyr: Numbers, acc: Numbers, magOrDt: Numbers | number | null | undefined, dt?: number): Rotation {
    filterUpdate('Mahony.update', 1, this.#kp, this.#ki, this.#step, this.#attitude, this.#bias, gyr, acc, magOrDt, dt);
    this.#attitude = scratchRotation();
    this.#bias = outBias();
    return this.#attitude;
  }

  /**
   * Runs a whole recording through the filter, as {@link Madgwick.run}; the filter then holds
   * the last attitude and bias.
   * @throws as {@link Madgwick.run}; a refused recording leaves the filter unchanged.
   */
  run(gyr: Float64Array, acc: Float64Array, mag: Float64Array | null | undefined, dt: number, out?: Float64Array): Float64Array;
  run(gyr: Float64Array, acc: Float64Array, dt: number, out?: Float64Array): Float64Array;
  run(gyr: Float64Array, acc: Float64Array, magOrDt: Float64Array | number | null | undefined, dtOrOut?: number | Float64Array, out?: Float64Array): Float64Array {
    const result = filterRun('Mahony.run', 1, this.#kp, this.#ki, this.#step, this.#attitude, this.#bias, gyr, acc, magOrDt, dtOrOut, out);
    this.#attitude = scratchRotation();
    this.#bias = outBias();
    return result;
  }
}
