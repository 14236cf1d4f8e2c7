// Checks of the arguments of the public functions: numbers, arrays of numbers, option objects
// (a misspelt option is an error), Euler sequences, typed-array `out` arguments.
import * as raw from '#glue';
import { refused, show, typeName } from './errors.js';
import type { Floats, Numbers } from './types.js';

/** True for a plain array or a typed array of numbers (not BigInt, not a DataView). */
export function isNumbers(v: unknown): v is Numbers {
  if (Array.isArray(v)) return true;
  return ArrayBuffer.isView(v) && !(v instanceof DataView) && !(v instanceof BigInt64Array) && !(v instanceof BigUint64Array);
}

/** Checks that `v` is an array (plain or typed) of `n` numbers. */
export function numbers(where: string, name: string, v: unknown, n: number): Numbers {
  if (!isNumbers(v)) {
    throw new TypeError(`${where}: ${name} must be an array of ${n} numbers, got ${typeName(v)}`);
  }
  if (v.length !== n) {
    throw new RangeError(`${where}: ${name} must have ${n} numbers, got ${v.length}: ${show(v)}`);
  }
  if (Array.isArray(v)) {
    for (let i = 0; i < n; i++) {
      if (typeof v[i] !== 'number') {
        throw new TypeError(`${where}: ${name}[${i}] must be a number, got ${typeName(v[i])}`);
      }
    }
  }
  return v;
}

/** Checks that `v` is a number. */
export function number(where: string, name: string, v: unknown): number {
  if (typeof v !== 'number') throw new TypeError(`${where}: ${name} must be a number, got ${typeName(v)}`);
  return v;
}

type OptionKind = 'boolean' | 'number' | 'string' | 'object';

/**
 * The options a function knows and their types: names and kinds in two arrays (a scan of one to
 * three names by identity is faster than a keyed lookup, which the many option sets make
 * megamorphic).
 */
export interface Known {
  readonly names: readonly string[];
  readonly kinds: readonly OptionKind[];
}

/** The option set of these names and kinds. */
function known(kinds: Record<string, OptionKind>): Known {
  return { names: Object.keys(kinds), kinds: Object.values(kinds) };
}

/**
 * Checks an options object: `undefined` or a plain object whose keys are all known and of the
 * right type (a misspelt option would otherwise be ignored quietly).
 */
export function options(where: string, opts: unknown, known: Known): Record<string, unknown> {
  if (opts === undefined) return NO_OPTIONS;
  if (isOptionsObject(opts) && knownOptions(opts, known)) return opts as Record<string, unknown>;
  throw optionsError(where, opts, known);
}

/**
 * True for what can be an options object: an object, not null, not an array, not a typed array
 * or DataView. What an object is never changes, so the last object that passed is remembered and
 * passes again at once (`ArrayBuffer.isView` is a call the engine does not inline); its keys are
 * checked on every call.
 */
function isOptionsObject(opts: unknown): opts is object {
  return opts === lastOptions || isNewOptionsObject(opts);
}

/** {@link isOptionsObject} for an object other than the last one. */
function isNewOptionsObject(opts: unknown): opts is object {
  if (typeof opts !== 'object' || opts === null || Array.isArray(opts) || ArrayBuffer.isView(opts)) return false;
  lastOptions = opts;
  return true;
}

/** The last object that {@link isOptionsObject} accepted (at first an object of its own). */
let lastOptions: object = {};

/**
 * True if every key of `o` (own and inherited enumerable, as `for…in` lists them) is one of
 * `known`'s names and its value `undefined` or of its kind. Small and without the messages, so
 * that the engine inlines it into the calls that check options.
 */
function knownOptions(o: object, known: Known): boolean {
  const { names, kinds } = known;
  for (const key in o) {
    let i = names.length - 1;
    while (i >= 0 && names[i] !== key) i--;
    if (i < 0) return false;
    const value = (o as Record<string, unknown>)[key];
    if (value !== undefined && typeof value !== kinds[i]) return false;
  }
  return true;
}

/**
 * {@link options} for {@link MATRIX_OPTS} (`{ columnMajor, reexpress }`, the matrix view's): the
 * same check and the same errors, with the names written out, which the engine compares
 * faster than those of a {@link Known}, and checks of their own, which see only the options
 * objects of their calls.
 */
export function matrixOptions(where: string, opts: unknown): Record<string, unknown> {
  if (opts === undefined) return NO_OPTIONS;
  if (isOptionsObject(opts) && matrixKeys(opts)) return opts as Record<string, unknown>;
  throw optionsError(where, opts, MATRIX_OPTS);
}

function matrixKeys(o: object): boolean {
  for (const key in o) {
    const value = (o as Record<string, unknown>)[key];
    if (key === 'columnMajor') {
      if (value !== undefined && typeof value !== 'boolean') return false;
    } else if (key === 'reexpress') {
      if (value !== undefined && typeof value !== 'object') return false;
    } else {
      return false;
    }
  }
  return true;
}

/** {@link options} for {@link DEG_FRAME_OPTS} (`{ degrees, reexpress }`), as {@link matrixOptions}. */
export function degFrameOptions(where: string, opts: unknown): Record<string, unknown> {
  if (opts === undefined) return NO_OPTIONS;
  if (isOptionsObject(opts) && degFrameKeys(opts)) return opts as Record<string, unknown>;
  throw optionsError(where, opts, DEG_FRAME_OPTS);
}

function degFrameKeys(o: object): boolean {
  for (const key in o) {
    const value = (o as Record<string, unknown>)[key];
    if (key === 'degrees') {
      if (value !== undefined && typeof value !== 'boolean') return false;
    } else if (key === 'reexpress') {
      if (value !== undefined && typeof value !== 'object') return false;
    } else {
      return false;
    }
  }
  return true;
}

/** The error for options that {@link options} refused: what is wrong with the first bad key. */
function optionsError(where: string, opts: unknown, known: Known): TypeError {
  const { names, kinds } = known;
  if (!isOptionsObject(opts)) {
    return new TypeError(`${where}: options must be an object like { ${names.join(', ')} }, got ${typeName(opts)}`);
  }
  const o = opts as Record<string, unknown>;
  for (const key in o) {
    const i = names.indexOf(key);
    if (i < 0) {
      return new TypeError(`${where}: unknown option ${JSON.stringify(key)} (known: ${names.length ? names.join(', ') : 'none'})`);
    }
    const value = o[key];
    if (value !== undefined && typeof value !== kinds[i]) {
      return new TypeError(`${where}: option ${key} must be ${kinds[i] === 'object' ? 'an' : 'a'} ${kinds[i]}, got ${typeName(value)}`);
    }
  }
  // Only if a getter or a proxy answered differently the second time.
  return new TypeError(`${where}: options changed while they were read`);
}

/** The options of a call that gave none (one object, so that a fast path can tell). */
export const NO_OPTIONS: Record<string, unknown> = Object.freeze({}) as Record<string, unknown>;

/** `{ scalarFirst }`: the quaternion order of an input or output. */
export const QUAT_OPTS = known({ scalarFirst: 'boolean' });
/** `{ scalarFirst, reexpress }`: `Rotation.fromQuat`'s options. */
export const FROM_QUAT_OPTS = known({ scalarFirst: 'boolean', reexpress: 'object' });
/** `{ scalarFirst, canonical, reexpress }`: `Rotation.asQuat`'s options. */
export const AS_QUAT_OPTS = known({ scalarFirst: 'boolean', canonical: 'boolean', reexpress: 'object' });
/** `{ degrees }`: the angle unit. */
export const DEG_OPTS = known({ degrees: 'boolean' });
/** `{ degrees, reexpress }`: the angle unit and a change of frames (`Rotation`'s). */
export const DEG_FRAME_OPTS = known({ degrees: 'boolean', reexpress: 'object' });
/** `{ reexpress }`: a change of frames. */
export const FRAME_OPTS = known({ reexpress: 'object' });
/** `{ columnMajor, reexpress }`: `Rotation.asMatrix`'s options. */
export const MATRIX_OPTS = known({ columnMajor: 'boolean', reexpress: 'object' });
/** `{ columnMajor, orthonormalize, tolerance, reexpress }`: `Rotation.fromMatrix`'s options. */
export const FROM_MATRIX_OPTS = known({ columnMajor: 'boolean', orthonormalize: 'boolean', tolerance: 'number', reexpress: 'object' });
/** `{ shadow, reexpress }`: `Rotation.asMrp`'s options. */
export const MRP_OPTS = known({ shadow: 'boolean', reexpress: 'object' });
/** `{ order, degrees }`: `Rotation.swingTwist`'s options. */
export const SWING_TWIST_OPTS = known({ order: 'string', degrees: 'boolean' });
/** `{ degrees, scalarFirst }`: the batch Euler functions' options. */
export const BATCH_EULER_OPTS = known({ degrees: 'boolean', scalarFirst: 'boolean' });
/** `{ slerp }`: `SquadSpline.sample`'s options. */
export const SAMPLE_OPTS = known({ slerp: 'boolean' });
/** `{ frame }`: the frame of an angular velocity. */
export const RATE_OPTS = known({ frame: 'string' });
/** `{ frame, scalarFirst }`: the quaternion derivative's options. */
export const DERIVATIVE_OPTS = known({ frame: 'string', scalarFirst: 'boolean' });
/** `{ endRates }`: `new RotationSpline`'s options. */
export const ROTATION_SPLINE_OPTS = known({ endRates: 'object' });
/** `{ first, last }`: the clamped end rates of a `RotationSpline`. */
export const END_RATES_OPTS = known({ first: 'object', last: 'object' });
/** `{ method, rate, period, times, initial }`: `integrateRates`'s options. */
export const RATES_OPTS = known({ method: 'string', rate: 'number', period: 'number', times: 'object', initial: 'object' });
/** `{ method, initial }`: `integrateDeltaAngles`'s options. */
export const DELTAS_OPTS = known({ method: 'string', initial: 'object' });
/** `{ world, declination, degrees }`: `Rotation.fromGravityAndField`'s options. */
export const GRAVITY_FIELD_OPTS = known({ world: 'string', declination: 'number', degrees: 'boolean' });
/** `{ gain, attitude, step }`: `new Madgwick`'s options. */
export const MADGWICK_OPTS = known({ gain: 'number', attitude: 'object', step: 'string' });
/** `{ kp, ki, attitude, bias, step }`: `new Mahony`'s options. */
export const MAHONY_OPTS = known({ kp: 'number', ki: 'number', attitude: 'object', bias: 'object', step: 'string' });

/**
 * True for `{ frame: 'world' }`, false for `{ frame: 'body' }`: the frame of an angular
 * velocity is never implied (`ω_body = R⁻¹ ω_world`).
 */
export function rateFrame(where: string, o: Record<string, unknown>): boolean {
  const f = o.frame;
  if (f === 'world') return true;
  if (f === 'body') return false;
  if (f === undefined) throw new TypeError(`${where}: the frame of the angular velocity is required: { frame: 'body' } or { frame: 'world' }`);
  throw new RangeError(`${where}: frame must be 'body' or 'world', got ${JSON.stringify(f)}`);
}

/** `{ columnMajor, scalarFirst }`: the batch matrix functions' options. */
export const BATCH_MATRIX_OPTS = known({ columnMajor: 'boolean', scalarFirst: 'boolean' });

/** Convention text → index in rot-core's `Convention::ALL` (parsed by rot-core, cached). */
const conventions = new Map<string, number>();

/** The index of the convention `seq` (scipy's text), checked by rot-core. */
export function convention(where: string, seq: unknown): number {
  if (typeof seq !== 'string') {
    throw new TypeError(`${where}: seq must be a string such as 'ZYX' (intrinsic) or 'zyx' (extrinsic), got ${typeName(seq)}`);
  }
  if (seq === lastSeq) return lastIndex;
  let index = conventions.get(seq);
  if (index === undefined) {
    index = raw.parse_convention(seq);
    if (index < 0) throw refused(where, `sequence ${JSON.stringify(seq)}`);
    if (conventions.size >= 256) conventions.clear();
    conventions.set(seq, index);
  }
  lastSeq = seq;
  lastIndex = index;
  return index;
}

/** The last convention looked up and its index (a program mostly uses one). */
let lastSeq: string | undefined;
let lastIndex = 0;


/** `out` checked (a `ctor` of `len` numbers), or a new one. */
export function outArrayFor<T extends Floats>(where: string, out: unknown, ctor: { new (n: number): T; name: string }, len: number, name: string): T {
  if (out === undefined) return new ctor(len);
  if (!(out instanceof (ctor as unknown as Float32ArrayConstructor | Float64ArrayConstructor))) {
    throw new TypeError(`${where}: ${name} must be a ${ctor.name}, got ${typeName(out)}`);
  }
  if ((out as T).length !== len) {
    throw new RangeError(`${where}: ${name} must have length ${len}, got ${(out as T).length}`);
  }
  return out as T;
}
