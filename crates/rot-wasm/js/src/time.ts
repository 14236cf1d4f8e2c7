// Whole recordings over time on typed arrays: gyroscope rate samples and delta-angle increments
// integrated into attitudes, and Euler-angle series unwrapped (made continuous) or wrapped back
// into the canonical ranges. rot-core computes everything; Float32Array runs its f32 code,
// Float64Array its f64 code.
import * as raw from '#glue';
import { convention, DEG_OPTS, DELTAS_OPTS, options, RATES_OPTS } from './checks.js';
import { refused } from './errors.js';
import { Rotation, rotation } from './rotation.js';
import { floatsCtor, putSlot, series, takeSlot } from './series.js';
import type { DegreesOptions, Floats } from './types.js';

/**
 * How rate samples ω₀, ω₁ at the ends of a step are integrated: `'zeroOrderHold'` holds each
 * sample for its step (`φ = ω₀ dt`, first order, no latency); `'secondOrder'` uses both ends
 * (`φ = ½(ω₀+ω₁) dt + (dt²/12) ω₀×ω₁`, second order; the step needs the next sample).
 */
export type RateMethodName = 'zeroOrderHold' | 'secondOrder';
/**
 * How delta-angle increments Δθₖ are integrated: `'uncorrected'` (`φ = Δθₖ`) or `'coning'`
 * (Bortz/Savage: `φ = Δθₖ + (1/12) Δθₖ₋₁×Δθₖ`, the first increment's predecessor taken as 0).
 */
export type DeltaAngleMethodName = 'uncorrected' | 'coning';

/** Options of {@link integrateRates}: a method and exactly one of `rate`, `period`, `times`. */
export interface IntegrateRatesOptions {
  /** The integration method (rot-core's `RateMethod`). */
  method: RateMethodName;
  /** A fixed sample rate, Hz. */
  rate?: number;
  /** A fixed sample period, seconds. */
  period?: number;
  /** The time of every sample (seconds, strictly increasing), the same array type as the rates. */
  times?: Floats;
  /** The attitude at the first sample (default the identity). */
  initial?: Rotation;
}

/** Options of {@link integrateDeltaAngles}. */
export interface IntegrateDeltaAnglesOptions {
  /** The integration method (rot-core's `DeltaAngleMethod`). */
  method: DeltaAngleMethodName;
  /** The attitude before the first increment (default the identity). */
  initial?: Rotation;
}

/** The index of a method name in `names`, checked. */
function method(where: string, m: unknown, names: readonly string[]): number {
  const i = names.indexOf(m as string);
  if (i >= 0) return i;
  const list = names.map((n) => `'${n}'`).join(' or ');
  if (m === undefined) throw new TypeError(`${where}: the method is required: { method: ${list} }`);
  throw new RangeError(`${where}: method must be ${list}, got ${JSON.stringify(m)}`);
}

/** The quaternion of `initial` (the identity if not given), checked. */
function initialQuat(where: string, initial: unknown): [number, number, number, number] {
  if (initial === undefined) return [0, 0, 0, 1];
  const [x, y, z, w] = rotation(where, 'initial', initial).asQuat();
  return [x, y, z, w];
}

/**
 * Integrates a gyroscope recording of body angular rates (rad/s, 3 numbers `[x, y, z]` per
 * sample) from the attitude `initial` at the first sample: the attitude at every sample, as
 * quaternions `[x, y, z, w]` (4 per sample; the first is `initial`) in a new array of the
 * rates' type (or `out`). Each step is exact for its rotation vector φ (`q ← q·exp(φ/2)`),
 * with φ from `method`. The samples are `1 / rate` or `period` seconds apart, or at `times`.
 * @throws TypeError for a missing method or a non-typed array; RangeError for not exactly one
 * of `rate`, `period`, `times`, a period or rate that is not finite and positive, times that
 * are not strictly increasing, lengths that differ, or non-finite samples.
 * @example
 * const q = integrateRates(gyro, { rate: 1000, method: 'secondOrder' });
 */
export function integrateRates<T extends Floats>(rates: T, opts: IntegrateRatesOptions, out?: T): T {
  const where = 'integrateRates';
  series(where, 'rates', rates, 3, 'rate samples');
  const o = options(where, opts, RATES_OPTS);
  const m = method(where, o.method, ['zeroOrderHold', 'secondOrder']);
  const given = ['rate', 'period', 'times'].filter((k) => o[k] !== undefined);
  if (given.length !== 1) {
    throw new RangeError(`${where}: give exactly one of rate (Hz), period (s) or times, got ${given.length ? given.join(' and ') : 'none'}`);
  }
  const f32 = rates instanceof Float32Array;
  const n = rates.length / 3;
  let period = 0;
  if (o.times !== undefined) {
    const t = series(where, 'times', o.times, 1, 'times');
    if (!(t instanceof rates.constructor)) throw new TypeError(`${where}: times must be a ${rates.constructor.name} like the rates`);
    if (t.length !== n) throw new RangeError(`${where}: times must hold one time per sample (${n}), got ${t.length}`);
    putSlot(where, 'times', t, 1, f32);
  } else {
    period = o.rate !== undefined ? 1 / (o.rate as number) : (o.period as number);
    if (!(period > 0 && Number.isFinite(period))) {
      throw new RangeError(`${where}: ${o.rate !== undefined ? `rate must be finite and > 0, got ${o.rate}` : `period must be finite and > 0, got ${o.period}`}`);
    }
  }
  const [x, y, z, w] = initialQuat(where, o.initial);
  putSlot(where, 'rates', rates, 0, f32);
  const fn = f32 ? raw.integrate_rates_f32 : raw.integrate_rates_f64;
  if (fn(n, x, y, z, w, m, o.times !== undefined, period) !== 0) throw refused(where, `${n} samples`);
  return takeSlot(where, floatsCtor(rates), 4 * n, out, f32);
}

/**
 * Integrates delta-angle increments (radians about the body axes, 3 numbers per interval, as
 * IMU FIFOs output them) from the attitude `initial`: the attitude at the end of every
 * interval as quaternions `[x, y, z, w]` (4 per increment) in a new array of the increments'
 * type (or `out`).
 * @throws TypeError for a missing method; RangeError for non-finite increments.
 */
export function integrateDeltaAngles<T extends Floats>(deltas: T, opts: IntegrateDeltaAnglesOptions, out?: T): T {
  const where = 'integrateDeltaAngles';
  series(where, 'deltas', deltas, 3, 'increments');
  const o = options(where, opts, DELTAS_OPTS);
  const m = method(where, o.method, ['uncorrected', 'coning']);
  const [x, y, z, w] = initialQuat(where, o.initial);
  const f32 = deltas instanceof Float32Array;
  const n = deltas.length / 3;
  putSlot(where, 'deltas', deltas, 0, f32);
  const fn = f32 ? raw.integrate_deltas_f32 : raw.integrate_deltas_f64;
  if (fn(n, x, y, z, w, m) !== 0) throw refused(where, `${n} increments`);
  return takeSlot(where, floatsCtor(deltas), 4 * n, out, f32);
}

/**
 * Unwraps a series of Euler triples in the convention `seq` (3 numbers per sample, radians
 * unless `degrees`) so that the angles change continuously: each triple becomes the one of
 * the same rotation (±2π on single angles, or the other triple `(a+π, π−b, c+π)` Tait-Bryan /
 * `(a+π, −b, c+π)` proper Euler) nearest the previous sample; at gimbal lock the previous
 * split between the first and third angle is kept. A new array of the input's type (or `out`;
 * `out` may be `angles` itself).
 * @throws RangeError for an unknown sequence or non-finite angles.
 */
export function unwrapEuler<T extends Floats>(seq: string, angles: T, opts?: DegreesOptions, out?: T): T {
  return euler('unwrapEuler', seq, angles, opts, out, false);
}

/**
 * Wraps Euler triples (as {@link unwrapEuler} takes them) back into the canonical ranges:
 * first and third angle in `[−π, π]`, the middle one in `[−π/2, π/2]` (Tait-Bryan) or `[0, π]`
 * (proper Euler). The inverse of {@link unwrapEuler}.
 * @throws RangeError for an unknown sequence or non-finite angles.
 */
export function wrapEuler<T extends Floats>(seq: string, angles: T, opts?: DegreesOptions, out?: T): T {
  return euler('wrapEuler', seq, angles, opts, out, true);
}

function euler<T extends Floats>(where: string, seq: string, angles: T, opts: unknown, out: unknown, wrap: boolean): T {
  const c = convention(where, seq);
  series(where, 'angles', angles, 3, 'Euler triples');
  const o = options(where, opts, DEG_OPTS);
  const f32 = angles instanceof Float32Array;
  const n = angles.length / 3;
  putSlot(where, 'angles', angles, 0, f32);
  const fn = f32 ? raw.unwrap_euler_f32 : raw.unwrap_euler_f64;
  if (fn(n, c, o.degrees === true, wrap) !== 0) throw refused(where, `${seq}, ${n} triples`);
  return takeSlot(where, floatsCtor(angles), 3 * n, out, f32);
}
