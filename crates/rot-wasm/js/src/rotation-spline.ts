// RotationSpline: scipy's C2 rotation spline through keyframes (continuous angular rate and
// acceleration); rot-core solves its equations to convergence on the wasm side, which keeps the
// coefficients (freed when the spline is collected).
import * as raw from '#glue';
import { END_RATES_OPTS, isNumbers, number, numbers, options, outArrayFor, ROTATION_SPLINE_OPTS } from './checks.js';
import { refused, show, typeName } from './errors.js';
import { h64, IN, OUT, writeNumbers } from './memory.js';
import { Rotation, scratchRotation, writeRotations } from './rotation.js';
import { BLOCK, floatsCtor, putSlot, series, takeSlot } from './series.js';
import type { Floats, Numbers, Vec3 } from './types.js';

/** The end condition of a {@link RotationSpline}: given angular rates at the first and last key. */
export interface EndRates {
  /** The body angular rate (rad/s, 3 numbers) at the first key. */
  first: Numbers;
  /** The body angular rate (rad/s, 3 numbers) at the last key. */
  last: Numbers;
}

/** Options of {@link RotationSpline}'s constructor. */
export interface RotationSplineOptions {
  /**
   * Clamped ends: these body rates at the first and last key. By default scipy's end
   * condition: the mean rates of the first and the last segment.
   */
  endRates?: EndRates;
}

/**
 * The C2 rotation spline through `keys[i]` at strictly increasing `times[i]` (at least two), as
 * scipy's `RotationSpline` defines it: per segment a cubic in the rotation vector relative to
 * the segment's first key, with the key rates chosen so that the angular rate and acceleration
 * are continuous at every key. rot-core solves these equations by Newton's method to a relative
 * residual of 64 ε (where scipy stops after 10 fixed-point iterations, sometimes far from its
 * own curve) and refuses keys for which they do not converge.
 *
 * Rates and accelerations are in the **body** frame (as scipy returns them), rad/s and rad/s².
 * Outside `[times[0], times[n − 1]]` the end cubics extrapolate, as scipy's do. Evaluated in
 * f64; the batch methods take and return `Float32Array`s too (rounded from the f64 results).
 */
export class RotationSpline {
  readonly #raw: raw.RawRotationSpline;
  readonly #n: number;

  /**
   * @throws TypeError if `keys` are not Rotations or an option is unknown; RangeError for
   * different lengths, fewer than two keys, times that are not finite and strictly
   * increasing, non-finite end rates, or equations that do not converge (the message gives
   * the residual).
   */
  constructor(times: Numbers, keys: readonly Rotation[], opts?: RotationSplineOptions) {
    const where = 'new RotationSpline';
    if (!Array.isArray(keys)) throw new TypeError(`${where}: keys must be an array of Rotation, got ${typeName(keys)}`);
    if (!isNumbers(times)) throw new TypeError(`${where}: times must be an array of numbers, got ${typeName(times)}`);
    numbers(where, 'times', times, times.length);
    if (times.length !== keys.length) {
      throw new RangeError(`${where}: times and keys must have the same length, got ${times.length} and ${keys.length}`);
    }
    const o = options(where, opts, ROTATION_SPLINE_OPTS);
    const ends = o.endRates as EndRates | undefined;
    let first: Numbers = [];
    let last: Numbers = [];
    if (ends !== undefined) {
      if (ends === null || Array.isArray(ends)) {
        throw new TypeError(`${where}: endRates must be an object like { first: [x, y, z], last: [x, y, z] }, got ${typeName(ends)}`);
      }
      options(`${where}: endRates`, ends, END_RATES_OPTS);
      first = numbers(where, 'endRates.first', ends.first, 3);
      last = numbers(where, 'endRates.last', ends.last, 3);
    }
    writeNumbers(where, 'times', times, 0);
    writeRotations(where, 'keys', keys, 1);
    if (ends !== undefined) {
      const h = h64();
      for (let i = 0; i < 3; i++) {
        h[IN + i] = first[i];
        h[IN + 3 + i] = last[i];
      }
    }
    const s = raw.RawRotationSpline.create(keys.length, ends !== undefined);
    if (s === undefined) throw refused(where, `times ${show(times)}`);
    this.#raw = s;
    this.#n = keys.length;
  }

  /** The number of keys. */
  get length(): number {
    return this.#n;
  }

  /** The relative residual to which the key rates were solved (at most 64 ε). */
  get residual(): number {
    return this.#raw.residual();
  }

  /** The Newton iterations the key rates took. */
  get iterations(): number {
    return this.#raw.iterations();
  }

  /** The rotation at time `t` (the key itself at a key's time). @throws RangeError for a non-finite `t`. */
  at(t: number): Rotation {
    this.#state('RotationSpline.at', t);
    return scratchRotation();
  }

  /** The body angular rate (rad/s) at time `t`. @throws RangeError for a non-finite `t`. */
  angularRate(t: number): Vec3 {
    this.#state('RotationSpline.angularRate', t);
    const h = h64();
    const at = OUT + 4;
    return [h[at], h[at + 1], h[at + 2]];
  }

  /** The body angular acceleration (rad/s²) at time `t`. @throws RangeError for a non-finite `t`. */
  angularAcceleration(t: number): Vec3 {
    this.#state('RotationSpline.angularAcceleration', t);
    const h = h64();
    const at = OUT + 7;
    return [h[at], h[at + 1], h[at + 2]];
  }

  #state(where: string, t: number): void {
    number(where, 't', t);
    if (this.#raw.state(t) !== 0) throw refused(where, `t = ${t}`);
  }

  /**
   * The rotations at many times: quaternions `[x, y, z, w]` (4 per time) in a new typed array
   * of the type of `times` (or `out`).
   * @throws RangeError for a non-finite time (named by its index).
   */
  sample<T extends Floats>(times: T, out?: T): T {
    return this.#many('RotationSpline.sample', times, 0, 4, out);
  }

  /** The body angular rates at many times (3 per time), as {@link RotationSpline.sample}. */
  angularRates<T extends Floats>(times: T, out?: T): T {
    return this.#many('RotationSpline.angularRates', times, 1, 3, out);
  }

  /** The body angular accelerations at many times (3 per time), as {@link RotationSpline.sample}. */
  angularAccelerations<T extends Floats>(times: T, out?: T): T {
    return this.#many('RotationSpline.angularAccelerations', times, 2, 3, out);
  }

  #many<T extends Floats>(where: string, times: T, what: number, k: number, out: unknown): T {
    series(where, 'times', times, 1, 'times');
    const n = times.length;
    const result = outArrayFor(where, out, floatsCtor(times), k * n, 'out');
    // Block by block, so that wasm memory stays small for long arrays.
    for (let at = 0; at < n || at === 0; at += BLOCK) {
      const m = Math.min(BLOCK, n - at);
      putSlot(where, 'times', times.subarray(at, at + m), 0, false);
      if (this.#raw.sample(m, what) !== 0) {
        const i = raw.error_index();
        throw refused(where, i >= 0 ? `times[${at + i}] = ${times[at + i]}` : `${n} times`);
      }
      result.set(takeSlot(where, Float64Array, k * m, undefined, false), k * at);
      if (n === 0) break;
    }
    return result;
  }
}

