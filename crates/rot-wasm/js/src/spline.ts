// SquadSpline: keyframes interpolated by squad or piecewise slerp; the keys live on the wasm
// side (freed when the spline is collected).
import * as raw from '#glue';
import { isNumbers, number, numbers, options, outArrayFor, SAMPLE_OPTS } from './checks.js';
import { refused, show, typeName } from './errors.js';
import { h64, writeNumbers } from './memory.js';
import { Rotation, scratchRotation, writeRotations } from './rotation.js';
import type { Numbers } from './types.js';

/**
 * Keyframes `keys[i]` at strictly increasing `times[i]`, interpolated by squad (C1: passes
 * through every key with a continuous angular velocity, also for uneven times) or by scipy's
 * piecewise slerp. Clamped outside the key times. Not scipy's `RotationSpline`, which is
 * the C2 spline {@link RotationSpline} (continuous angular acceleration too).
 */
export class SquadSpline {
  readonly #raw: raw.RawSpline;
  readonly #n: number;

  /**
   * @throws TypeError if `keys` are not Rotations; RangeError for different lengths, no keys,
   * or times that are not finite and strictly increasing.
   */
  constructor(times: Numbers, keys: readonly Rotation[]) {
    const where = 'new SquadSpline';
    if (!Array.isArray(keys)) throw new TypeError(`${where}: keys must be an array of Rotation, got ${typeName(keys)}`);
    if (!isNumbers(times)) throw new TypeError(`${where}: times must be an array of numbers, got ${typeName(times)}`);
    numbers(where, 'times', times, times.length);
    if (times.length !== keys.length) {
      throw new RangeError(`${where}: times and keys must have the same length, got ${times.length} and ${keys.length}`);
    }
    writeNumbers(where, 'times', times, 0);
    writeRotations(where, 'keys', keys, 1);
    const s = raw.RawSpline.create(keys.length);
    if (s === undefined) throw refused(where, `times ${show(times)}`);
    this.#raw = s;
    this.#n = keys.length;
  }

  /** The number of keys. */
  get length(): number {
    return this.#n;
  }

  /** The squad spline at time `t` (the key itself at a key's time; clamped outside). */
  at(t: number): Rotation {
    return this.#at('SquadSpline.at', t, true);
  }

  /** scipy's `Slerp` at time `t`: piecewise slerp between consecutive keys (clamped outside). */
  slerpAt(t: number): Rotation {
    return this.#at('SquadSpline.slerpAt', t, false);
  }

  #at(where: string, t: number, squad: boolean): Rotation {
    number(where, 't', t);
    if (this.#raw.at(t, squad) !== 0) throw refused(where, `t = ${t}`);
    return scratchRotation();
  }

  /**
   * The spline at many times: quaternions `[x, y, z, w]` (4 per time) in a new Float64Array
   * (or `out`). `{ slerp: true }` gives the piecewise slerp instead of squad.
   */
  sample(times: Float64Array, opts?: { slerp?: boolean }, out?: Float64Array): Float64Array {
    const where = 'SquadSpline.sample';
    if (!(times instanceof Float64Array)) throw new TypeError(`${where}: times must be a Float64Array, got ${typeName(times)}`);
    const o = options(where, opts, SAMPLE_OPTS);
    const n = times.length;
    const result = outArrayFor(where, out, Float64Array, 4 * n, 'out');
    const tp = raw.buffer_f64(0, n);
    if (tp === 0 || raw.buffer_f64(3, 4 * n) === 0) throw refused(where, `${n} times`);
    const h = h64();
    h.set(times, tp / 8);
    if (this.#raw.sample(n, o.slerp !== true) !== 0) {
      const i = raw.error_index();
      throw refused(where, i >= 0 ? `times[${i}] = ${times[i]}` : `${n} times`);
    }
    const op = raw.buffer_f64(3, 4 * n) / 8;
    result.set(h64().subarray(op, op + 4 * n));
    return result;
  }
}
