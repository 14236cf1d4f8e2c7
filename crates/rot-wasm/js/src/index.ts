/**
 * rot-wasm: 3D rotations for browsers and Node, computed by rot-core (Rust, compiled to
 * WebAssembly with SIMD).
 *
 * Conventions (the same as rot-core's, see the README): right-handed, active rotations
 * (`v' = R v`), Hamilton quaternions `[x, y, z, w]` (scalar last) unless `{ scalarFirst: true }`,
 * `a.mul(b)` applies `b` first, 9-number matrices row-major unless `{ columnMajor: true }`,
 * scipy's Euler text (`'ZYX'` intrinsic, `'zyx'` extrinsic), radians unless `{ degrees: true }`.
 *
 * What comes back:
 * - the object API (`Rotation`) returns plain arrays of numbers (`number[]`, typed as tuples);
 * - the batch functions (and `apply` on a typed array) return the typed array type they were
 *   given (`Float32Array` runs rot-core's f32 code, `Float64Array` its f64 code), or fill `out`.
 *
 * Bad input throws: `TypeError` for a wrong type (not an array, not a number, unknown option),
 * `RangeError` for a wrong value (wrong length, NaN, zero quaternion, non-orthonormal or
 * reflecting matrix, unknown Euler sequence), with a message that says what was wrong. The
 * module keeps working after an error. Nothing needs `free()`: a `Rotation` is a plain JS object
 * holding four numbers.
 *
 * This file only checks and moves numbers: every result is computed by rot-core.
 * @module
 */

import * as raw from '#glue';
import templates from '#messages';

// -------------------------------------------------------------------------------------------
// Memory views (re-created when wasm memory grows, which detaches the old ones).

let memory: WebAssembly.Memory | undefined;
let heap64 = new Float64Array(0);
let heap32 = new Float32Array(0);
/** Index in `heap64` of the scratch output and input areas. */
let OUT = 0;
let IN = 0;

function h64(): Float64Array {
  if (heap64.length === 0) {
    memory ??= raw.module_memory() as WebAssembly.Memory;
    heap64 = new Float64Array(memory.buffer);
    OUT = raw.scratch_ptr() / 8;
    IN = raw.scratch_in_ptr() / 8;
  }
  return heap64;
}

function h32(): Float32Array {
  if (heap32.length === 0) {
    memory ??= raw.module_memory() as WebAssembly.Memory;
    heap32 = new Float32Array(memory.buffer);
  }
  return heap32;
}

// -------------------------------------------------------------------------------------------
// Checks and messages

/** Numbers as given: a plain array or a typed array. */
export type Numbers = ArrayLike<number>;
/** The typed arrays of the batch functions: `Float32Array` → f32 path, `Float64Array` → f64. */
export type Floats = Float32Array | Float64Array;

function show(v: unknown): string {
  if (typeof v === 'string') return JSON.stringify(v);
  if (Array.isArray(v) || ArrayBuffer.isView(v)) {
    const a = Array.from(v as ArrayLike<unknown>);
    const items = a.slice(0, 16).map((x) => (Array.isArray(x) ? show(x) : String(x)));
    return `[${items.join(', ')}${a.length > 16 ? ', …' : ''}]`;
  }
  if (v === null) return 'null';
  if (typeof v === 'object') return `an object (${Object.prototype.toString.call(v)})`;
  return `${typeof v} ${String(v)}`;
}

function typeName(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  if (ArrayBuffer.isView(v)) return `a ${v.constructor.name}`;
  return typeof v === 'object' ? `an object (${Object.prototype.toString.call(v)})` : `${typeof v} ${String(v)}`;
}

/**
 * Why the wasm side refused its last call: rot-core's error text (the templates are printed
 * from its `Display` at build time) with the fields of this error filled in.
 */
function wasmMessage(): string {
  const kind = raw.error_kind();
  const template: string | undefined = (templates as Record<string, string>)[String(kind)];
  if (template === undefined) return `refused by rot-core (error kind ${kind})`;
  return template
    .replace('{e0}', raw.error_number(0).toExponential().replace('e+', 'e'))
    .replace('{0}', String(raw.error_number(0)))
    .replace('{1}', String(raw.error_number(1)))
    .replace('{detail}', raw.error_detail());
}

/** The last refusal of the wasm side, as a RangeError. */
function refused(where: string, what: string): RangeError {
  return new RangeError(`${where}: ${what}: ${wasmMessage()}`);
}

function isNumbers(v: unknown): v is Numbers {
  if (Array.isArray(v)) return true;
  return ArrayBuffer.isView(v) && !(v instanceof DataView) && !(v instanceof BigInt64Array) && !(v instanceof BigUint64Array);
}

/** Checks that `v` is an array (plain or typed) of `n` numbers. */
function numbers(where: string, name: string, v: unknown, n: number): Numbers {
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

function number(where: string, name: string, v: unknown): number {
  if (typeof v !== 'number') throw new TypeError(`${where}: ${name} must be a number, got ${typeName(v)}`);
  return v;
}

function rotation(where: string, name: string, v: unknown): Rotation {
  if (!(v instanceof Rotation)) throw new TypeError(`${where}: ${name} must be a Rotation, got ${typeName(v)}`);
  return v;
}

type OptionKind = 'boolean' | 'number';

/**
 * The options a function knows and their types: names and kinds in two arrays (a scan of one to
 * three names by identity is faster than a keyed lookup, which the many option sets make
 * megamorphic).
 */
interface Known {
  readonly names: readonly string[];
  readonly kinds: readonly OptionKind[];
}

function known(kinds: Record<string, OptionKind>): Known {
  return { names: Object.keys(kinds), kinds: Object.values(kinds) };
}

/**
 * Checks an options object: `undefined` or a plain object whose keys are all known and of the
 * right type (a misspelt option would otherwise be ignored quietly).
 */
function options(where: string, opts: unknown, known: Known): Record<string, unknown> {
  if (opts === undefined) return NO_OPTIONS;
  if (typeof opts !== 'object' || opts === null || Array.isArray(opts) || ArrayBuffer.isView(opts)) {
    throw new TypeError(`${where}: options must be an object like { ${known.names.join(', ')} }, got ${typeName(opts)}`);
  }
  const o = opts as Record<string, unknown>;
  const { names, kinds } = known;
  for (const key in o) {
    let i = names.length - 1;
    while (i >= 0 && names[i] !== key) i--;
    if (i < 0) {
      throw new TypeError(`${where}: unknown option ${JSON.stringify(key)} (known: ${names.length ? names.join(', ') : 'none'})`);
    }
    const value = o[key];
    if (value !== undefined && typeof value !== kinds[i]) {
      throw new TypeError(`${where}: option ${key} must be a ${kinds[i]}, got ${typeName(value)}`);
    }
  }
  return o;
}
const NO_OPTIONS: Record<string, unknown> = Object.freeze({}) as Record<string, unknown>;

const QUAT_OPTS = known({ scalarFirst: 'boolean' });
const AS_QUAT_OPTS = known({ scalarFirst: 'boolean', canonical: 'boolean' });
const DEG_OPTS = known({ degrees: 'boolean' });
const MATRIX_OPTS = known({ columnMajor: 'boolean' });
const FROM_MATRIX_OPTS = known({ columnMajor: 'boolean', orthonormalize: 'boolean', tolerance: 'number' });
const BATCH_EULER_OPTS = known({ degrees: 'boolean', scalarFirst: 'boolean' });
const SAMPLE_OPTS = known({ slerp: 'boolean' });
const BATCH_MATRIX_OPTS = known({ columnMajor: 'boolean', scalarFirst: 'boolean' });

/** Convention text → index in rot-core's `Convention::ALL` (parsed by rot-core, cached). */
const conventions = new Map<string, number>();

function convention(where: string, seq: unknown): number {
  if (typeof seq !== 'string') {
    throw new TypeError(`${where}: seq must be a string such as 'ZYX' (intrinsic) or 'zyx' (extrinsic), got ${typeName(seq)}`);
  }
  const known = conventions.get(seq);
  if (known !== undefined) return known;
  const index = raw.parse_convention(seq);
  if (index < 0) throw refused(where, `sequence ${JSON.stringify(seq)}`);
  if (conventions.size >= 256) conventions.clear();
  conventions.set(seq, index);
  return index;
}

// -------------------------------------------------------------------------------------------
// Rotation

const TOKEN = Symbol('rot-wasm');

/** A quaternion with the scalar last (`[x, y, z, w]`) or first (`[w, x, y, z]`). */
export type Quat = [number, number, number, number];
/** Three numbers. */
export type Vec3 = [number, number, number];
/** Nine numbers: a 3x3 matrix, row-major unless `columnMajor`. */
export type Matrix3 = [number, number, number, number, number, number, number, number, number];
/** Sixteen numbers: a 4x4 matrix, column-major (WebGL's layout). */
export type Matrix4 = [
  number, number, number, number, number, number, number, number,
  number, number, number, number, number, number, number, number,
];

/** Quaternion order of an input or output (default scalar last, `[x, y, z, w]`). */
export interface QuatOptions {
  /** `[w, x, y, z]` instead of `[x, y, z, w]`. */
  scalarFirst?: boolean;
}
/** Options of {@link Rotation.asQuat}. */
export interface AsQuatOptions extends QuatOptions {
  /** Return the sign with `w ≥ 0` (scipy's `canonical=True`); by default as stored. */
  canonical?: boolean;
}
/** Angle unit (default radians). */
export interface DegreesOptions {
  /** Angles in degrees instead of radians. */
  degrees?: boolean;
}
/** Matrix layout (default row-major, as matrices are written on paper). */
export interface MatrixOptions {
  /** The nine numbers are the columns one after the other (WebGL, gl-matrix, glam). */
  columnMajor?: boolean;
}
/** Options of {@link Rotation.fromMatrix}. */
export interface FromMatrixOptions extends MatrixOptions {
  /**
   * Accept any matrix with positive determinant and use its nearest rotation (polar
   * decomposition), for matrices that drifted or carry a scale. By default a matrix farther
   * than `tolerance` from orthonormal is refused.
   */
  orthonormalize?: boolean;
  /** Largest accepted `max |MᵀM − I|` (default 1e-6). */
  tolerance?: number;
}
/** Euler angles and whether they are at gimbal lock. */
export interface EulerResult {
  /** The three angles in the order the sequence names its axes, canonical ranges. */
  angles: Vec3;
  /**
   * True at gimbal lock (the middle angle at its singularity): then the third angle is 0 and
   * the first carries the whole free angle.
   */
  gimbalLock: boolean;
}
/** A unit axis and an angle. */
export interface AxisAngle {
  /** Unit axis (`[1, 0, 0]` for the identity). */
  axis: Vec3;
  /** Angle in `[0, π]` (or `[0, 180]` degrees). */
  angle: number;
}

/** A Rotation of a unit quaternion computed by rot-core (set in the class's static block). */
let make: (x: number, y: number, z: number, w: number) => Rotation;
/** Writes the quaternion of `r` to `h[at..at + 4]` (set in the class's static block). */
let store: (r: Rotation, h: Float64Array | Float32Array, at: number) => void;

/** Reads a quaternion [x, y, z, w] from the scratch output into a new Rotation. */
function out(): Rotation {
  const h = h64();
  return make(h[OUT], h[OUT + 1], h[OUT + 2], h[OUT + 3]);
}

/** A writable array of numbers (for `out` arguments of the views). */
export type NumberArray = number[] | Float32Array | Float64Array;

/** Checks an `out` argument of a view: an array or typed array of `n` numbers. */
function checkOut(where: string, out: unknown, n: number): void {
  if (!(Array.isArray(out) || out instanceof Float64Array || out instanceof Float32Array)) {
    throw new TypeError(`${where}: out must be an array, Float32Array or Float64Array of ${n} numbers, got ${typeName(out)}`);
  }
  if (out.length !== n) throw new RangeError(`${where}: out must have length ${n}, got ${out.length}`);
}

// Copies of the scratch output into a checked `out`, unrolled per size (each its own store
// sites, so a caller that always passes one array type stays monomorphic).
function fill3<T extends NumberArray>(out: T): T {
  const h = h64();
  const o = OUT;
  out[0] = h[o];
  out[1] = h[o + 1];
  out[2] = h[o + 2];
  return out;
}

function fill4<T extends NumberArray>(out: T): T {
  const h = h64();
  const o = OUT;
  out[0] = h[o];
  out[1] = h[o + 1];
  out[2] = h[o + 2];
  out[3] = h[o + 3];
  return out;
}

// Unrolled: a loop of 9 or 16 copies costs V8 about twice as much.
function fill9<T extends NumberArray>(out: T): T {
  const h = h64();
  const o = OUT;
  out[0] = h[o];
  out[1] = h[o + 1];
  out[2] = h[o + 2];
  out[3] = h[o + 3];
  out[4] = h[o + 4];
  out[5] = h[o + 5];
  out[6] = h[o + 6];
  out[7] = h[o + 7];
  out[8] = h[o + 8];
  return out;
}

function fill16<T extends NumberArray>(out: T): T {
  fill9(out);
  const h = h64();
  const o = OUT;
  out[9] = h[o + 9];
  out[10] = h[o + 10];
  out[11] = h[o + 11];
  out[12] = h[o + 12];
  out[13] = h[o + 13];
  out[14] = h[o + 14];
  out[15] = h[o + 15];
  return out;
}

function out3(): Vec3 {
  const h = h64();
  const o = OUT;
  return [h[o], h[o + 1], h[o + 2]];
}

function out4(): Quat {
  const h = h64();
  const o = OUT;
  return [h[o], h[o + 1], h[o + 2], h[o + 3]];
}

function out9(): Matrix3 {
  const h = h64();
  const o = OUT;
  return [h[o], h[o + 1], h[o + 2], h[o + 3], h[o + 4], h[o + 5], h[o + 6], h[o + 7], h[o + 8]];
}

function out16(): Matrix4 {
  const h = h64();
  const o = OUT;
  return [
    h[o], h[o + 1], h[o + 2], h[o + 3], h[o + 4], h[o + 5], h[o + 6], h[o + 7],
    h[o + 8], h[o + 9], h[o + 10], h[o + 11], h[o + 12], h[o + 13], h[o + 14], h[o + 15],
  ];
}

/**
 * A rotation of 3D space (scipy's `Rotation` model), stored as a unit quaternion of f64
 * numbers. Immutable; make one with the static constructors (`Rotation.fromQuat`, ...).
 */
export class Rotation {
  readonly #x: number;
  readonly #y: number;
  readonly #z: number;
  readonly #w: number;

  /** Use the static constructors (`Rotation.fromQuat(q)`, ...). */
  private constructor(token: symbol, x: number, y: number, z: number, w: number) {
    if (token !== TOKEN) {
      throw new TypeError('Rotation: use a static constructor such as Rotation.fromQuat(q), not new Rotation()');
    }
    this.#x = x;
    this.#y = y;
    this.#z = z;
    this.#w = w;
  }

  static {
    make = (x, y, z, w) => new Rotation(TOKEN, x, y, z, w);
    store = (r, h, at) => {
      h[at] = r.#x;
      h[at + 1] = r.#y;
      h[at + 2] = r.#z;
      h[at + 3] = r.#w;
    };
  }

  // ---------------------------------------------------------------------------- constructors

  /** The identity rotation. */
  static identity(): Rotation {
    return make(0, 0, 0, 1);
  }

  /**
   * The rotation of the quaternion `q` (4 numbers, `[x, y, z, w]` unless `scalarFirst`),
   * normalised (any non-zero length; huge and tiny lengths work). The sign is kept.
   * @throws RangeError for NaN, infinite or zero quaternions.
   */
  static fromQuat(q: Numbers, opts?: QuatOptions): Rotation {
    const where = 'Rotation.fromQuat';
    numbers(where, 'q', q, 4);
    const o = options(where, opts, QUAT_OPTS);
    const s = raw.from_quat(
      o.scalarFirst ? q[1] : q[0],
      o.scalarFirst ? q[2] : q[1],
      o.scalarFirst ? q[3] : q[2],
      o.scalarFirst ? q[0] : q[3],
    );
    if (s !== 0) throw refused(where, `q = ${show(q)}`);
    return out();
  }

  /**
   * The rotation of a 3x3 matrix: 9 numbers (row-major unless `columnMajor`) or 3 rows of 3.
   * Checked: `max |MᵀM − I|` at most `tolerance` (default 1e-6) and determinant +1; or with
   * `orthonormalize`, the nearest rotation of any matrix with positive determinant.
   * @throws RangeError for NaN, a non-orthonormal matrix (the message gives the deviation) or
   * a reflection (determinant −1).
   */
  static fromMatrix(m: Numbers | ArrayLike<Numbers>, opts?: FromMatrixOptions): Rotation {
    const where = 'Rotation.fromMatrix';
    const o = options(where, opts, FROM_MATRIX_OPTS);
    const h = h64();
    if (Array.isArray(m) && m.length === 3 && Array.isArray(m[0])) {
      for (let r = 0; r < 3; r++) {
        const row = numbers(where, `m[${r}]`, m[r], 3);
        for (let c = 0; c < 3; c++) h[IN + 3 * r + c] = row[c];
      }
    } else {
      if (isNumbers(m) && m.length !== 9) {
        throw new RangeError(`${where}: m must be 9 numbers or 3 rows of 3, got ${m.length} entries: ${show(m)}`);
      }
      const flat = numbers(where, 'm', m, 9);
      for (let i = 0; i < 9; i++) h[IN + i] = flat[i];
    }
    const s = raw.from_matrix(o.columnMajor === true, o.orthonormalize === true, o.tolerance as number | undefined);
    if (s !== 0) throw refused(where, `m = ${show(m)}`);
    return out();
  }

  /**
   * The rotation whose rotation vector is `v`: angle `|v|` about `v / |v|` (radians unless
   * `degrees`). The zero vector gives the identity.
   * @throws RangeError for NaN or infinite components.
   */
  static fromRotvec(v: Numbers, opts?: DegreesOptions): Rotation {
    const where = 'Rotation.fromRotvec';
    numbers(where, 'v', v, 3);
    const o = options(where, opts, DEG_OPTS);
    if (raw.from_rotvec(v[0], v[1], v[2], o.degrees === true) !== 0) throw refused(where, `v = ${show(v)}`);
    return out();
  }

  /**
   * The rotation by `angle` (radians unless `degrees`) about `axis` (normalised; right-handed:
   * counter-clockwise looking down the axis).
   * @throws RangeError for a zero axis, NaN or infinite input.
   */
  static fromAxisAngle(axis: Numbers, angle: number, opts?: DegreesOptions): Rotation {
    const where = 'Rotation.fromAxisAngle';
    numbers(where, 'axis', axis, 3);
    number(where, 'angle', angle);
    const o = options(where, opts, DEG_OPTS);
    if (raw.from_axis_angle(axis[0], axis[1], axis[2], angle, o.degrees === true) !== 0) {
      throw refused(where, `axis = ${show(axis)}, angle = ${angle}`);
    }
    return out();
  }

  /**
   * The rotation with Euler angles `angles` (3 numbers in the order `seq` names its axes,
   * radians unless `degrees`) in the convention `seq`: scipy's text, `'ZYX'` intrinsic (turns
   * about the rotated body axes), `'zyx'` extrinsic (fixed axes); all 24 conventions.
   * Intrinsic `'XYZ'` is `Rx(a)·Ry(b)·Rz(c)`.
   * @throws RangeError for an unknown sequence such as `'xyq'` or a NaN angle.
   */
  static fromEuler(seq: string, angles: Numbers, opts?: DegreesOptions): Rotation {
    const where = 'Rotation.fromEuler';
    const c = convention(where, seq);
    numbers(where, 'angles', angles, 3);
    const o = options(where, opts, DEG_OPTS);
    if (raw.from_euler(c, angles[0], angles[1], angles[2], o.degrees === true) !== 0) {
      throw refused(where, `${seq} angles ${show(angles)}`);
    }
    return out();
  }

  /**
   * The rotation that takes the orthonormal right-handed vectors `a, b, c` onto the x, y and
   * z axes (the lecture's basis matrix, whose rows are `a, b, c`).
   * @throws RangeError if the vectors are not orthonormal (to 1e-6) or are left-handed.
   */
  static fromBasis(a: Numbers, b: Numbers, c: Numbers): Rotation {
    const where = 'Rotation.fromBasis';
    const h = h64();
    for (const [k, v] of [a, b, c].entries()) {
      numbers(where, 'abc'[k], v, 3);
      for (let i = 0; i < 3; i++) h[IN + 3 * k + i] = v[i];
    }
    if (raw.from_basis() !== 0) throw refused(where, `a = ${show(a)}, b = ${show(b)}, c = ${show(c)}`);
    return out();
  }

  /**
   * A uniformly distributed random rotation (Shoemake's method) from three numbers of `rng`
   * (default `Math.random`; give a seeded generator for repeatable results).
   * @throws RangeError if `rng` returns a number outside `[0, 1]`.
   */
  static random(rng: () => number = Math.random): Rotation {
    const where = 'Rotation.random';
    if (typeof rng !== 'function') throw new TypeError(`${where}: rng must be a function returning numbers in [0, 1), got ${typeName(rng)}`);
    const u1 = number(where, 'rng()', rng());
    const u2 = number(where, 'rng()', rng());
    const u3 = number(where, 'rng()', rng());
    if (raw.random(u1, u2, u3) !== 0) throw refused(where, `rng() gave ${u1}, ${u2}, ${u3}`);
    return out();
  }

  // ----------------------------------------------------------------------------------- views

  /**
   * The unit quaternion, `[x, y, z, w]` unless `scalarFirst`; the sign as stored unless
   * `canonical`. With `out` (an array or typed array of 4), fills and returns it.
   */
  asQuat(opts?: AsQuatOptions): Quat;
  asQuat<T extends NumberArray>(opts: AsQuatOptions | undefined, out: T): T;
  asQuat(opts?: AsQuatOptions, out?: NumberArray): Quat | NumberArray {
    const o = options('Rotation.asQuat', opts, AS_QUAT_OPTS);
    if (o === NO_OPTIONS && out === undefined) return [this.#x, this.#y, this.#z, this.#w];
    if (out !== undefined) checkOut('Rotation.asQuat', out, 4);
    raw.as_quat(this.#x, this.#y, this.#z, this.#w, o.scalarFirst === true, o.canonical === true);
    return out === undefined ? out4() : fill4(out);
  }

  /**
   * The 3x3 rotation matrix as 9 numbers, row-major unless `columnMajor`. With `out` (an array
   * or typed array of 9), fills and returns it (no allocation).
   */
  asMatrix(opts?: MatrixOptions): Matrix3;
  asMatrix<T extends NumberArray>(opts: MatrixOptions | undefined, out: T): T;
  asMatrix(opts?: MatrixOptions, out?: NumberArray): Matrix3 | NumberArray {
    const o = options('Rotation.asMatrix', opts, MATRIX_OPTS);
    if (out !== undefined) checkOut('Rotation.asMatrix', out, 9);
    raw.as_matrix(this.#x, this.#y, this.#z, this.#w, o.columnMajor === true);
    return out === undefined ? out9() : fill9(out);
  }

  /**
   * The 4x4 homogeneous rotation matrix, 16 numbers column-major (for WebGL
   * `uniformMatrix4fv`). With `out` (an array or typed array of 16), fills and returns it.
   */
  asMatrix4(): Matrix4;
  asMatrix4<T extends NumberArray>(out: T): T;
  asMatrix4(out?: NumberArray): Matrix4 | NumberArray {
    if (out !== undefined) checkOut('Rotation.asMatrix4', out, 16);
    raw.as_matrix4(this.#x, this.#y, this.#z, this.#w);
    return out === undefined ? out16() : fill16(out);
  }

  /** The rotation vector (axis × angle, `|v| ≤ π`), radians unless `degrees`. */
  asRotvec(opts?: DegreesOptions): Vec3 {
    const o = options('Rotation.asRotvec', opts, DEG_OPTS);
    raw.as_rotvec(this.#x, this.#y, this.#z, this.#w, o.degrees === true);
    return out3();
  }

  /** The unit axis and the angle in `[0, π]` (or degrees). The identity gives axis `[1, 0, 0]`. */
  asAxisAngle(opts?: DegreesOptions): AxisAngle {
    const o = options('Rotation.asAxisAngle', opts, DEG_OPTS);
    raw.as_axis_angle(this.#x, this.#y, this.#z, this.#w, o.degrees === true);
    const [x, y, z, angle] = out4();
    return { axis: [x, y, z], angle };
  }

  /**
   * The canonical Euler angles in the convention `seq` (first and third in `[−π, π]`, middle
   * in `[−π/2, π/2]` or `[0, π]`). At gimbal lock the third angle is 0; use
   * {@link Rotation.asEulerChecked} to know when that happened.
   */
  asEuler(seq: string, opts?: DegreesOptions): Vec3 {
    return this.#euler('Rotation.asEuler', seq, opts).angles;
  }

  /** As {@link Rotation.asEuler}, with the gimbal-lock flag. */
  asEulerChecked(seq: string, opts?: DegreesOptions): EulerResult {
    return this.#euler('Rotation.asEulerChecked', seq, opts);
  }

  #euler(where: string, seq: string, opts: unknown): EulerResult {
    const c = convention(where, seq);
    const o = options(where, opts, DEG_OPTS);
    if (raw.as_euler(this.#x, this.#y, this.#z, this.#w, c, o.degrees === true) !== 0) throw refused(where, seq);
    const [a, b, d, lock] = out4();
    return { angles: [a, b, d], gimbalLock: lock === 1 };
  }

  // ------------------------------------------------------------------------------ operations

  /** The composition `this ∘ other`: applies `other` first, then `this` (scipy's `a * b`). */
  mul(other: Rotation): Rotation {
    const b = rotation('Rotation.mul', 'other', other);
    raw.mul(this.#x, this.#y, this.#z, this.#w, b.#x, b.#y, b.#z, b.#w);
    return out();
  }

  /** The inverse rotation. */
  inv(): Rotation {
    raw.inverse(this.#x, this.#y, this.#z, this.#w);
    return out();
  }

  /**
   * Rotates vectors. A plain array of 3 numbers gives a new array of 3 (or fills `out`, an
   * array of 3). A `Float32Array` or `Float64Array` of `3n` numbers (many vectors) gives a new
   * typed array of the same type (or fills `out`), through {@link rotateVectors}.
   * @throws RangeError for NaN components or a length that is not 3 (or a multiple of 3).
   */
  apply<T extends Floats>(v: T, out?: T): T;
  apply(v: Numbers): Vec3;
  apply(v: Numbers, out: number[]): number[];
  apply(v: Numbers, out?: NumberArray): Vec3 | NumberArray {
    const where = 'Rotation.apply';
    if (v instanceof Float64Array || v instanceof Float32Array) {
      const q = v instanceof Float32Array ? new Float32Array(4) : new Float64Array(4);
      store(this, q, 0);
      return rotateVectors(q, v, out as typeof v | undefined);
    }
    numbers(where, 'v', v, 3);
    if (out !== undefined) checkOut(where, out, 3);
    if (raw.apply(this.#x, this.#y, this.#z, this.#w, v[0], v[1], v[2]) !== 0) throw refused(where, `v = ${show(v)}`);
    return out === undefined ? out3() : fill3(out);
  }

  /** The rotation angle in `[0, π]` radians (scipy's `magnitude`). */
  magnitude(): number {
    return raw.magnitude(this.#x, this.#y, this.#z, this.#w);
  }

  /** The angle in `[0, π]` radians of the rotation between `this` and `other`. */
  angleTo(other: Rotation): number {
    const b = rotation('Rotation.angleTo', 'other', other);
    return raw.angle_to(this.#x, this.#y, this.#z, this.#w, b.#x, b.#y, b.#z, b.#w);
  }

  /**
   * True if `other` is the same rotation to within `tolerance` radians (default 1e-8, as
   * scipy's `approx_equal`); `q` and `−q` are equal.
   */
  equals(other: Rotation, tolerance = 1e-8): boolean {
    const where = 'Rotation.equals';
    number(where, 'tolerance', tolerance);
    if (!(tolerance >= 0)) throw new RangeError(`${where}: tolerance must be >= 0, got ${tolerance}`);
    return this.angleTo(rotation(where, 'other', other)) <= tolerance;
  }

  /** `this` raised to the power `t`: the rotation about the same axis by `t` times the angle. */
  pow(t: number): Rotation {
    const where = 'Rotation.pow';
    number(where, 't', t);
    if (raw.pow(this.#x, this.#y, this.#z, this.#w, t) !== 0) throw refused(where, `t = ${t}`);
    return out();
  }

  /**
   * `this` turned toward `target` by at most `maxAngle` radians, the short way; `target`
   * itself when it is within reach. Never overshoots.
   */
  rotateTowards(target: Rotation, maxAngle: number): Rotation {
    return Rotation.#between('Rotation.rotateTowards', 2, this, 'this', target, 'target', maxAngle, 'maxAngle');
  }


  /**
   * Spherical linear interpolation, the short way, at constant angular velocity: `a` at
   * `t = 0`, `b` at `t = 1` (exactly), extrapolating outside `[0, 1]`.
   * @throws RangeError for a non-finite `t`.
   */
  static slerp(a: Rotation, b: Rotation, t: number): Rotation {
    return Rotation.#between('Rotation.slerp', 0, a, 'a', b, 'b', t, 't');
  }


  /**
   * Normalised linear interpolation, the short way: the same path as slerp, not at constant
   * speed, cheaper.
   * @throws RangeError for a non-finite `t`.
   */
  static nlerp(a: Rotation, b: Rotation, t: number): Rotation {
    return Rotation.#between('Rotation.nlerp', 1, a, 'a', b, 'b', t, 't');
  }


  /** rot-core's slerp (`kind` 0), nlerp (1) or rotate_towards (2) between two rotations. */
  static #between(where: string, kind: number, a: unknown, an: string, b: unknown, bn: string, t: unknown, tn: string): Rotation {
    const p = rotation(where, an, a);
    const q = rotation(where, bn, b);
    number(where, tn, t);
    if (raw.interpolate(kind, p.#x, p.#y, p.#z, p.#w, q.#x, q.#y, q.#z, q.#w, t as number) !== 0) throw refused(where, `${tn} = ${t}`);
    return out();
  }

  /**
   * Shoemake's squad from `a` (`t = 0`) to `b` (`t = 1`) with the helper rotations `helperA`,
   * `helperB` (from {@link Rotation.squadIntermediate}; {@link RotationSpline} does all this
   * for keyframes).
   */
  static squad(a: Rotation, helperA: Rotation, helperB: Rotation, b: Rotation, t: number): Rotation {
    const where = 'Rotation.squad';
    const rs = [rotation(where, 'a', a), rotation(where, 'helperA', helperA), rotation(where, 'helperB', helperB), rotation(where, 'b', b)];
    number(where, 't', t);
    const h = h64();
    for (let k = 0; k < 4; k++) store(rs[k], h, IN + 4 * k);
    if (raw.squad(t) !== 0) throw refused(where, `t = ${t}`);
    return out();
  }

  /** Shoemake's squad helper rotation for the key `cur` between `prev` and `next` (equal spacing). */
  static squadIntermediate(prev: Rotation, cur: Rotation, next: Rotation): Rotation {
    const where = 'Rotation.squadIntermediate';
    const rs = [rotation(where, 'prev', prev), rotation(where, 'cur', cur), rotation(where, 'next', next)];
    const h = h64();
    for (let k = 0; k < 3; k++) store(rs[k], h, IN + 4 * k);
    raw.squad_intermediate();
    return out();
  }

  /**
   * The (weighted) chordal mean of rotations, as scipy's `Rotation.mean`: signs of the
   * quaternions do not matter.
   * @throws RangeError for no rotations, a weight count that differs, or negative / NaN weights.
   */
  static mean(rotations: readonly Rotation[], weights?: Numbers): Rotation {
    const where = 'Rotation.mean';
    if (!Array.isArray(rotations)) throw new TypeError(`${where}: rotations must be an array of Rotation, got ${typeName(rotations)}`);
    const n = rotations.length;
    if (weights !== undefined) numbers(where, 'weights', weights, n);
    writeRotations(where, 'rotations', rotations, 0);
    if (weights !== undefined) writeNumbers(where, 'weights', weights, 1);
    if (raw.mean(n, weights !== undefined) !== 0) throw refused(where, `${n} rotations`);
    return out();
  }

  /** `Rotation(quat-xyzw: [x, y, z, w])`. */
  toString(): string {
    return `Rotation(quat-xyzw: [${this.#x}, ${this.#y}, ${this.#z}, ${this.#w}])`;
  }

  /** `{ x, y, z, w }`, the quaternion (what `JSON.stringify` writes). */
  toJSON(): { x: number; y: number; z: number; w: number } {
    return { x: this.#x, y: this.#y, z: this.#z, w: this.#w };
  }

  /** How Node's `console.log` shows a rotation. */
  [Symbol.for('nodejs.util.inspect.custom')](): string {
    return this.toString();
  }
}

/** Writes the quaternions of the Rotations `rs` to f64 buffer `slot` (4 numbers each). */
function writeRotations(where: string, name: string, rs: readonly unknown[], slot: number): void {
  const n = rs.length;
  for (let i = 0; i < n; i++) rotation(where, `${name}[${i}]`, rs[i]);
  const ptr = raw.buffer_f64(slot, 4 * n);
  if (ptr === 0) throw refused(where, name);
  const h = h64();
  const at = ptr / 8;
  for (let i = 0; i < n; i++) store(rs[i] as Rotation, h, at + 4 * i);
}

/** Writes numbers to f64 buffer `slot`. */
function writeNumbers(where: string, name: string, v: Numbers, slot: number): void {
  const ptr = raw.buffer_f64(slot, v.length);
  if (ptr === 0) throw refused(where, name);
  h64().set(v, ptr / 8);
}

// -------------------------------------------------------------------------------------------
// Keyframe splines

/**
 * Keyframes `keys[i]` at strictly increasing `times[i]`, interpolated by squad (C1: passes
 * through every key with a continuous angular velocity, also for uneven times) or by scipy's
 * piecewise slerp. Clamped outside the key times.
 */
export class RotationSpline {
  readonly #raw: raw.RawSpline;
  readonly #n: number;

  /**
   * @throws TypeError if `keys` are not Rotations; RangeError for different lengths, no keys,
   * or times that are not finite and strictly increasing.
   */
  constructor(times: Numbers, keys: readonly Rotation[]) {
    const where = 'new RotationSpline';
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
    return this.#at('RotationSpline.at', t, true);
  }

  /** scipy's `Slerp` at time `t`: piecewise slerp between consecutive keys (clamped outside). */
  slerpAt(t: number): Rotation {
    return this.#at('RotationSpline.slerpAt', t, false);
  }

  #at(where: string, t: number, squad: boolean): Rotation {
    number(where, 't', t);
    if (this.#raw.at(t, squad) !== 0) throw refused(where, `t = ${t}`);
    return out();
  }

  /**
   * The spline at many times: quaternions `[x, y, z, w]` (4 per time) in a new Float64Array
   * (or `out`). `{ slerp: true }` gives the piecewise slerp instead of squad.
   */
  sample(times: Float64Array, opts?: { slerp?: boolean }, out?: Float64Array): Float64Array {
    const where = 'RotationSpline.sample';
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

// -------------------------------------------------------------------------------------------
// Spherical coordinates

/**
 * Where spherical coordinates are degenerate: `'pole'` on the polar axis (x = y = 0, r > 0: the
 * azimuth is undefined and reported as 0), `'origin'` at the origin (both angles reported as 0),
 * else `'none'`.
 */
export type SphericalSingularity = 'none' | 'pole' | 'origin';

/**
 * Spherical coordinates (ISO 80000-2, the physics convention): radius `r ≥ 0`, polar angle
 * `theta` from +z in `[0, π]`, azimuth `phi` from +x toward +y in `(−π, π]`.
 */
export interface Spherical {
  /** Distance from the origin. */
  r: number;
  /** Polar angle from +z, `[0, π]` (or `[0, 180]` degrees). */
  theta: number;
  /** Azimuth from +x toward +y, `(−π, π]` (or `(−180, 180]` degrees). */
  phi: number;
}

/** What {@link sphericalFromCartesian} returns: the coordinates and where they are degenerate. */
export interface SphericalResult extends Spherical {
  /** `'pole'` (then `phi` is 0), `'origin'` (then `theta` and `phi` are 0) or `'none'`. */
  singularity: SphericalSingularity;
}

const SINGULARITIES: readonly SphericalSingularity[] = ['none', 'pole', 'origin'];

/**
 * The Cartesian point `[r sinθ cosφ, r sinθ sinφ, r cosθ]` of the spherical coordinates
 * `(r, theta, phi)` (ISO 80000-2; angles in radians unless `degrees`). Angles outside their
 * canonical ranges are accepted and name the point they reach (rot-core's `Spherical::new`).
 * @throws TypeError for a non-number; RangeError for NaN or infinite input or `r < 0`.
 */
export function sphericalToCartesian(r: number, theta: number, phi: number, opts?: DegreesOptions): Vec3 {
  const where = 'sphericalToCartesian';
  number(where, 'r', r);
  number(where, 'theta', theta);
  number(where, 'phi', phi);
  const o = options(where, opts, DEG_OPTS);
  if (raw.spherical_to_cartesian(r, theta, phi, o.degrees === true) !== 0) {
    throw refused(where, `r = ${r}, theta = ${theta}, phi = ${phi}`);
  }
  return out3();
}

/**
 * The canonical spherical coordinates of the point `v` (3 numbers; ISO 80000-2, angles in
 * radians unless `degrees`): `r = |v|`, `theta = atan2(hypot(x, y), z)`, `phi = atan2(y, x)`
 * (rot-core's `Spherical::from_cartesian`: no overflow or underflow in `r`, `−π` reported as
 * `π`), and whether `v` is on the polar axis or at the origin.
 * @throws TypeError for a non-array; RangeError for a length other than 3, NaN or infinite
 * components, or `|v|` beyond the largest finite number.
 */
export function sphericalFromCartesian(v: Numbers, opts?: DegreesOptions): SphericalResult {
  const where = 'sphericalFromCartesian';
  numbers(where, 'v', v, 3);
  const o = options(where, opts, DEG_OPTS);
  if (raw.spherical_from_cartesian(v[0], v[1], v[2], o.degrees === true) !== 0) throw refused(where, `v = ${show(v)}`);
  const [r, theta, phi, flag] = out4();
  return { r, theta, phi, singularity: SINGULARITIES[flag] ?? 'none' };
}

// -------------------------------------------------------------------------------------------
// Batch functions over typed arrays

/** Options of {@link quatsFromEuler} and {@link quatsToEuler}. */
export interface BatchEulerOptions extends DegreesOptions, QuatOptions {}
/** Options of {@link quatsToMatrices} and {@link matricesToQuats}. */
export interface BatchMatrixOptions extends MatrixOptions, QuatOptions {}

type FloatsCtor = Float32ArrayConstructor | Float64ArrayConstructor;

/** What a batch function reads or fills: a typed array, or a {@link WasmArray} (no copy). */
export type BatchArray<T extends Floats> = T | WasmArray<T>;

/** The lend/return operation of a WasmArray (set in its static block). */
let swapInto: (w: WasmArray, slot: number) => boolean;

/**
 * Numbers that live in wasm memory. The batch functions read and write a WasmArray in place
 * (its numbers are handed to the kernel without a copy), so a program that keeps its data in
 * them saves the copies into and out of wasm memory that plain typed arrays cost.
 *
 * `array` is a `Float32Array` or `Float64Array` view of the numbers: read and write it like
 * any typed array. Take it afresh after calling into the module (a view goes stale — length 0
 * — when wasm memory grows). The memory is freed when the WasmArray is collected, or at once
 * with `free()`.
 */
export class WasmArray<T extends Floats = Floats> {
  readonly #raw: raw.RawF32 | raw.RawF64;
  readonly #f64: boolean;
  /** How many numbers. */
  readonly length: number;
  #view: T;

  private constructor(token: symbol, length: number, f64: boolean) {
    if (token !== TOKEN) throw new TypeError('WasmArray: use WasmArray.f32(length) or WasmArray.f64(length)');
    const where = f64 ? 'WasmArray.f64' : 'WasmArray.f32';
    if (!Number.isSafeInteger(length) || length < 0) throw new RangeError(`${where}: length must be an integer >= 0, got ${length}`);
    const r = f64 ? raw.RawF64.create(length) : raw.RawF32.create(length);
    if (r === undefined) throw refused(where, `length ${length}`);
    this.#raw = r;
    this.#f64 = f64;
    this.length = length;
    this.#view = this.#make();
  }

  /** `length` zeros as f32 (the batch functions run their f32 code on it). */
  static f32(length: number): WasmArray<Float32Array> {
    return new WasmArray<Float32Array>(TOKEN, length, false);
  }

  /** `length` zeros as f64. */
  static f64(length: number): WasmArray<Float64Array> {
    return new WasmArray<Float64Array>(TOKEN, length, true);
  }

  /** A fresh view of the numbers (the same numbers each time). */
  get array(): T {
    if (this.#view.length !== this.length || this.#view.byteOffset !== this.#raw.ptr()) this.#view = this.#make();
    return this.#view;
  }

  #make(): T {
    memory ??= raw.module_memory() as WebAssembly.Memory;
    const ctor = this.#f64 ? Float64Array : Float32Array;
    return new ctor(memory.buffer, this.#raw.ptr(), this.length) as T;
  }

  /** Frees the wasm memory now (the WasmArray must not be used afterwards). */
  free(): void {
    this.#raw.free();
  }

  static {
    swapInto = (w, slot) => w.#raw.swap(slot);
  }
}

/** The typed array of a batch argument, checked: `stride` numbers per element. */
function floats(where: string, name: string, v: unknown, stride: number, what: string): Floats {
  const a = v instanceof WasmArray ? v.array : v;
  if (!(a instanceof Float32Array || a instanceof Float64Array)) {
    throw new TypeError(`${where}: ${name} must be a Float32Array (f32 path), Float64Array (f64 path) or WasmArray of ${what}, got ${typeName(v)}`);
  }
  if (a.length % stride !== 0) {
    throw new RangeError(`${where}: ${name} must hold ${stride} numbers per ${what.replace(/s$/, '')}, got length ${a.length} (not a multiple of ${stride})`);
  }
  return a;
}

function sameType(where: string, name: string, v: Floats, ctor: FloatsCtor): void {
  if (!(v instanceof ctor)) {
    throw new TypeError(`${where}: ${name} must be a ${ctor.name} like the first input (one precision per call), got ${typeName(v)}`);
  }
}

/** `out` checked (a `ctor` of `len` numbers), or a new one. */
function outArrayFor<T extends Floats>(where: string, out: unknown, ctor: { new (n: number): T; name: string }, len: number, name: string): T {
  if (out === undefined) return new ctor(len);
  if (!(out instanceof (ctor as unknown as FloatsCtor))) {
    throw new TypeError(`${where}: ${name} must be a ${ctor.name}, got ${typeName(out)}`);
  }
  if ((out as T).length !== len) {
    throw new RangeError(`${where}: ${name} must have length ${len}, got ${(out as T).length}`);
  }
  return out as T;
}

/** The trailing `(opts?, out?)` of a batch call; `opts` may be left out. */
function optsOut(a: unknown, b: unknown): [unknown, unknown] {
  if (a instanceof Float32Array || a instanceof Float64Array || a instanceof WasmArray) return [undefined, a];
  return [a, b];
}

interface Input {
  name: string;
  /** The numbers (a WasmArray's view for a WasmArray). */
  data: Floats;
  /** The argument as given (a WasmArray is lent to the kernel instead of copied). */
  arg: unknown;
  stride: number;
  /** Elements in `data` (1 = broadcast). */
  count: number;
}

/**
 * Elements per block when typed arrays are copied in and out: each block is copied into the
 * wasm buffers, computed and copied out while it is still in the cache (the same size as the
 * wasm side's blocks, `BLOCK` in src/lib.rs).
 */
const BLOCK = 2048;

/**
 * A batch kernel call: precision, element count, and the element counts of inputs 0–2 (1 or
 * `n`; 0 for an input that is not there).
 */
type BatchKernel = (double: boolean, n: number, c0: number, c1: number, c2: number) => number;

/** Element count of input `k` for a call on `bn` of the `n` elements (1 stays 1). */
function countOf(inputs: Input[], k: number, n: number, bn: number): number {
  if (k >= inputs.length) return 0;
  const c = inputs[k].count;
  return c === n ? bn : c;
}

/** The refusal of the kernel call that covered the elements from `first` on. */
function batchFailure(where: string, inputs: Input[], n: number, first: number): RangeError {
  const e = raw.error_index();
  if (e < 0) return refused(where, `${n} elements`);
  const i = e + first;
  const parts = inputs.map((inp) => {
    const at = inp.count === 1 ? 0 : i;
    const s = inp.stride;
    const data = inp.arg instanceof WasmArray ? inp.arg.array : inp.data;
    return `${inp.name}[${at * s}..${at * s + s}] = ${show(data.subarray(at * s, at * s + s))}`;
  });
  return refused(where, `element ${i} (${parts.join(', ')})`);
}

/** How many times `w` is among the inputs' arguments and `outArg`. */
function uses(w: unknown, inputs: Input[], outArg: unknown): number {
  let k = outArg === w ? 1 : 0;
  for (let i = 0; i < inputs.length; i++) if (inputs[i].arg === w) k++;
  return k;
}

/**
 * Puts the inputs into slots 0.. (a WasmArray is lent, a typed array copied), runs `kernel`
 * (which returns a status), and puts slot 3 into the result (a WasmArray `out` is lent, so the
 * kernel writes it in place; a WasmArray given more than once, say as input and out, is copied,
 * not lent). Typed arrays of more than one block are copied in, computed and copied out block
 * by block (through buffers of one block). On a refusal, names the element and shows its
 * numbers in every input; `out` may then hold results of the elements before it.
 */
function runBatch<T extends Floats>(
  where: string,
  ctor: { new (n: number): T; name: string },
  inputs: Input[],
  outStride: number,
  n: number,
  outArg: unknown,
  kernel: BatchKernel,
): T {
  const len = outStride * n;
  const outView = outArg instanceof WasmArray ? (outArg.array as unknown) : outArg;
  if (outView !== undefined && !(outView instanceof (ctor as unknown as FloatsCtor))) {
    throw new TypeError(`${where}: out must be a ${ctor.name} (or a WasmArray of it) like the input, got ${typeName(outArg)}`);
  }
  if (outView !== undefined && (outView as T).length !== len) {
    throw new RangeError(`${where}: out must have length ${len}, got ${(outView as T).length}`);
  }
  const double = (ctor as unknown) === Float64Array;
  const reserve = double ? raw.buffer_f64 : raw.buffer_f32;
  const bytes = double ? 8 : 4;
  const m = inputs.length;
  let wasm = outArg instanceof WasmArray;
  for (let k = 0; k < m; k++) wasm ||= inputs[k].arg instanceof WasmArray;
  if (!wasm) {
    // Typed arrays only: copied, in blocks when there is more than one.
    const block = Math.min(n, BLOCK);
    const p0 = m > 0 ? reserve(0, (inputs[0].count === n ? block : inputs[0].count) * inputs[0].stride) : 1;
    const p1 = m > 1 ? reserve(1, (inputs[1].count === n ? block : inputs[1].count) * inputs[1].stride) : 1;
    const p2 = m > 2 ? reserve(2, (inputs[2].count === n ? block : inputs[2].count) * inputs[2].stride) : 1;
    if (p0 === 0 || p1 === 0 || p2 === 0) throw refused(where, inputs[p0 === 0 ? 0 : p1 === 0 ? 1 : 2].name);
    const op = reserve(3, block * outStride) / bytes;
    if (op === 0) throw refused(where, 'out');
    const ptrs = [p0 / bytes, p1 / bytes, p2 / bytes];
    const result = (outView as T | undefined) ?? new ctor(len);
    // Reserving may grow memory (and so may a kernel call): take the views after it.
    let heap = double ? h64() : h32();
    for (let k = 0; k < m; k++) if (inputs[k].count !== n || n <= BLOCK) copyIn(heap, inputs[k].data, ptrs[k]);
    for (let first = 0; first < n || first === 0; first += BLOCK) {
      const end = Math.min(n, first + BLOCK);
      const bn = end - first;
      if (n > BLOCK) {
        for (let k = 0; k < m; k++) {
          const inp = inputs[k];
          if (inp.count === n) copyIn(heap, inp.data.subarray(first * inp.stride, end * inp.stride), ptrs[k]);
        }
      }
      if (kernel(double, bn, countOf(inputs, 0, n, bn), countOf(inputs, 1, n, bn), countOf(inputs, 2, n, bn)) !== 0) {
        throw batchFailure(where, inputs, n, first);
      }
      heap = double ? h64() : h32();
      copyOut(result, first * outStride, heap, op, bn * outStride);
      if (end >= n) break;
    }
    return result;
  }
  // WasmArrays are lent (swapped into the slots, no copy), typed arrays copied, all at once.
  const lent: [WasmArray, number][] = [];
  const lend = (w: WasmArray, slot: number) => {
    if (!swapInto(w, slot)) throw new RangeError(`${where}: the batch buffers are in use (re-entrant call)`);
    lent.push([w, slot]);
  };
  const lendable = (w: unknown) => w instanceof WasmArray && uses(w, inputs, outArg) === 1;
  try {
    const ptrs: number[] = [];
    for (let k = 0; k < m; k++) {
      if (lendable(inputs[k].arg)) {
        ptrs.push(-1);
        continue;
      }
      const p = reserve(k, inputs[k].data.length);
      if (p === 0) throw refused(where, inputs[k].name);
      ptrs.push(p);
    }
    const outLent = lendable(outArg);
    if (!outLent && reserve(3, len) === 0) throw refused(where, 'out');
    // Reserving may grow memory: take the views after it.
    const heap = double ? h64() : h32();
    for (let k = 0; k < m; k++) {
      if (ptrs[k] >= 0) copyIn(heap, inputs[k].data, ptrs[k] / bytes);
    }
    for (let k = 0; k < m; k++) if (ptrs[k] < 0) lend(inputs[k].arg as WasmArray, k);
    if (outLent) lend(outArg as WasmArray, 3);
    const status = kernel(double, n, countOf(inputs, 0, n, n), countOf(inputs, 1, n, n), countOf(inputs, 2, n, n));
    while (lent.length > 0) {
      const [w, slot] = lent.pop() as [WasmArray, number];
      swapInto(w, slot);
    }
    if (status !== 0) throw batchFailure(where, inputs, n, 0);
    if (outLent) return (outArg as WasmArray<T>).array;
    const result = (outView as T | undefined) ?? new ctor(len);
    const from = reserve(3, len) / bytes;
    copyOut(result, 0, double ? h64() : h32(), from, len);
    return result;
  } finally {
    for (const [w, slot] of lent.reverse()) swapInto(w, slot);
  }
}

/** Below this many numbers a loop copies faster than `TypedArray.set` (a call of ~30 ns). */
const SMALL = 32;

/** `dst[at..] = src` (a loop for a few numbers, else `set`). */
function copyIn(dst: Floats, src: Floats, at: number): void {
  const n = src.length;
  if (n > SMALL) {
    dst.set(src, at);
    return;
  }
  for (let i = 0; i < n; i++) dst[at + i] = src[i];
}

/** `dst[at..at + len] = src[from..from + len]` (a loop for a few numbers, else `set`). */
function copyOut(dst: Floats, at: number, src: Floats, from: number, len: number): void {
  if (len > SMALL) {
    dst.set(src.subarray(from, from + len), at);
    return;
  }
  for (let i = 0; i < len; i++) dst[at + i] = src[from + i];
}

/** The count of a broadcastable quaternion input (1 or `n`). */
function quatCount(where: string, name: string, q: Floats, n: number, other: string): number {
  const c = q.length / 4;
  if (c !== 1 && c !== n) {
    throw new RangeError(`${where}: ${name} must hold one quaternion or one per ${other} (${n}), got ${c}`);
  }
  return c;
}

function ctorOf<T extends Floats>(v: T): { new (n: number): T; name: string } {
  return v.constructor as unknown as { new (n: number): T; name: string };
}

/** A batch function of one input array (`stride` numbers per element) and the options `known`. */
function oneInput<T extends Floats>(
  where: string,
  arg: BatchArray<T>,
  name: string,
  stride: number,
  what: string,
  outStride: number,
  optsOrOut: unknown,
  maybeOut: unknown,
  known: Known,
  conv: number,
  kernel: (double: boolean, n: number, conv: number, o: Record<string, unknown>) => number,
): T {
  const data = floats(where, name, arg, stride, what) as T;
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, known);
  const n = data.length / stride;
  return runBatch(where, ctorOf(data), [{ name, data, arg, stride, count: n }], outStride, n, out, (d, bn) => kernel(d, bn, conv, o));
}

/**
 * Euler angles (3 per rotation, in the order `seq` names its axes) → quaternions (4 per
 * rotation, `[x, y, z, w]` unless `scalarFirst`).
 * @throws RangeError for an unknown sequence, a length not a multiple of 3, or NaN angles.
 */
export function quatsFromEuler<T extends Floats>(seq: string, angles: BatchArray<T>, opts?: BatchEulerOptions, out?: BatchArray<T>): T;
export function quatsFromEuler<T extends Floats>(seq: string, angles: BatchArray<T>, out?: BatchArray<T>): T;
export function quatsFromEuler<T extends Floats>(seq: string, angles: BatchArray<T>, optsOrOut?: unknown, maybeOut?: BatchArray<T>): T {
  return oneInput('quatsFromEuler', angles, 'angles', 3, 'angles', 4, optsOrOut, maybeOut, BATCH_EULER_OPTS, convention('quatsFromEuler', seq),
    (d, n, c, o) => raw.quats_from_euler(d, n, c, o.degrees === true, o.scalarFirst === true));
}

/**
 * Quaternions (4 per rotation, normalised first) → canonical Euler angles in `seq` (3 per
 * rotation; at gimbal lock the third angle is 0).
 * @throws RangeError for an unknown sequence, a length not a multiple of 4, NaN or zero quaternions.
 */
export function quatsToEuler<T extends Floats>(seq: string, quats: BatchArray<T>, opts?: BatchEulerOptions, out?: BatchArray<T>): T;
export function quatsToEuler<T extends Floats>(seq: string, quats: BatchArray<T>, out?: BatchArray<T>): T;
export function quatsToEuler<T extends Floats>(seq: string, quats: BatchArray<T>, optsOrOut?: unknown, maybeOut?: BatchArray<T>): T {
  return oneInput('quatsToEuler', quats, 'quats', 4, 'quaternions', 3, optsOrOut, maybeOut, BATCH_EULER_OPTS, convention('quatsToEuler', seq),
    (d, n, c, o) => raw.quats_to_euler(d, n, c, o.degrees === true, o.scalarFirst === true));
}

/**
 * Quaternions (4 per rotation, normalised first) → 3x3 matrices (9 per rotation, row-major
 * unless `columnMajor`).
 * @throws RangeError for a length not a multiple of 4, NaN or zero quaternions.
 */
export function quatsToMatrices<T extends Floats>(quats: BatchArray<T>, opts?: BatchMatrixOptions, out?: BatchArray<T>): T;
export function quatsToMatrices<T extends Floats>(quats: BatchArray<T>, out?: BatchArray<T>): T;
export function quatsToMatrices<T extends Floats>(quats: BatchArray<T>, optsOrOut?: unknown, maybeOut?: BatchArray<T>): T {
  return oneInput('quatsToMatrices', quats, 'quats', 4, 'quaternions', 9, optsOrOut, maybeOut, BATCH_MATRIX_OPTS, 0,
    (d, n, _, o) => raw.quats_to_matrices(d, n, o.columnMajor === true, o.scalarFirst === true));
}

/**
 * 3x3 rotation matrices (9 per rotation, row-major unless `columnMajor`) → quaternions (4 per
 * rotation, `w ≥ 0`). Each matrix is checked as by {@link Rotation.fromMatrix}.
 * @throws RangeError for a length not a multiple of 9, NaN, non-orthonormal or reflecting matrices.
 */
export function matricesToQuats<T extends Floats>(matrices: BatchArray<T>, opts?: BatchMatrixOptions, out?: BatchArray<T>): T;
export function matricesToQuats<T extends Floats>(matrices: BatchArray<T>, out?: BatchArray<T>): T;
export function matricesToQuats<T extends Floats>(matrices: BatchArray<T>, optsOrOut?: unknown, maybeOut?: BatchArray<T>): T {
  return oneInput('matricesToQuats', matrices, 'matrices', 9, 'matrices', 4, optsOrOut, maybeOut, BATCH_MATRIX_OPTS, 0,
    (d, n, _, o) => raw.matrices_to_quats(d, n, o.columnMajor === true, o.scalarFirst === true));
}

/**
 * Quaternion products `a[i] * b[i]` (applies `b[i]` first). Either input may hold a single
 * quaternion, which is used for every element.
 * @throws RangeError for lengths that do not fit, NaN or zero quaternions.
 */
export function mulQuats<T extends Floats>(a: BatchArray<T>, b: BatchArray<T>, opts?: QuatOptions, out?: BatchArray<T>): T;
export function mulQuats<T extends Floats>(a: BatchArray<T>, b: BatchArray<T>, out?: BatchArray<T>): T;
export function mulQuats<T extends Floats>(a: BatchArray<T>, b: BatchArray<T>, optsOrOut?: unknown, maybeOut?: BatchArray<T>): T {
  const where = 'mulQuats';
  const av = floats(where, 'a', a, 4, 'quaternions') as T;
  const bv = floats(where, 'b', b, 4, 'quaternions');
  sameType(where, 'b', bv, ctorOf(av) as unknown as FloatsCtor);
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, QUAT_OPTS);
  const n = Math.max(av.length, bv.length) / 4;
  const na = quatCount(where, 'a', av, n, 'element');
  const nb = quatCount(where, 'b', bv, n, 'element');
  return runBatch(
    where,
    ctorOf(av),
    [
      { name: 'a', data: av, arg: a, stride: 4, count: na },
      { name: 'b', data: bv, arg: b, stride: 4, count: nb },
    ],
    4,
    n,
    out,
    (d, bn, ca, cb) => raw.mul_quats(d, bn, ca, cb, o.scalarFirst === true),
  );
}

/**
 * Rotates vectors: `quats[i]` applied to `vectors[i]` (3 numbers each); `quats` may hold a
 * single quaternion for all vectors.
 * @throws RangeError for lengths that do not fit, NaN vectors, NaN or zero quaternions.
 */
export function rotateVectors<T extends Floats>(quats: BatchArray<T>, vectors: BatchArray<T>, opts?: QuatOptions, out?: BatchArray<T>): T;
export function rotateVectors<T extends Floats>(quats: BatchArray<T>, vectors: BatchArray<T>, out?: BatchArray<T>): T;
export function rotateVectors<T extends Floats>(quats: BatchArray<T>, vectors: BatchArray<T>, optsOrOut?: unknown, maybeOut?: BatchArray<T>): T {
  const where = 'rotateVectors';
  const qv = floats(where, 'quats', quats, 4, 'quaternions') as T;
  const vv = floats(where, 'vectors', vectors, 3, 'vectors');
  sameType(where, 'vectors', vv, ctorOf(qv) as unknown as FloatsCtor);
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, QUAT_OPTS);
  const n = vv.length / 3;
  const nq = quatCount(where, 'quats', qv, n, 'vector');
  return runBatch(
    where,
    ctorOf(qv),
    [
      { name: 'quats', data: qv, arg: quats, stride: 4, count: nq },
      { name: 'vectors', data: vv, arg: vectors, stride: 3, count: n },
    ],
    3,
    n,
    out,
    (d, bn, cq) => raw.rotate_vectors(d, bn, cq, o.scalarFirst === true),
  );
}

/**
 * Short-way slerp from `a[i]` to `b[i]` at `t` (one number for all, or a typed array of one
 * per element). Either quaternion input may hold a single quaternion.
 * @throws RangeError for lengths that do not fit, NaN or zero quaternions, non-finite `t`.
 */
export function slerpQuats<T extends Floats>(a: BatchArray<T>, b: BatchArray<T>, t: number | BatchArray<T>, opts?: QuatOptions, out?: BatchArray<T>): T;
export function slerpQuats<T extends Floats>(a: BatchArray<T>, b: BatchArray<T>, t: number | BatchArray<T>, out?: BatchArray<T>): T;
export function slerpQuats<T extends Floats>(a: BatchArray<T>, b: BatchArray<T>, t: number | BatchArray<T>, optsOrOut?: unknown, maybeOut?: BatchArray<T>): T {
  const where = 'slerpQuats';
  const av = floats(where, 'a', a, 4, 'quaternions') as T;
  const bv = floats(where, 'b', b, 4, 'quaternions');
  const ctor = ctorOf(av);
  sameType(where, 'b', bv, ctor as unknown as FloatsCtor);
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, QUAT_OPTS);
  let n = Math.max(av.length, bv.length) / 4;
  const inputs: Input[] = [];
  let nt = 0;
  let ts = 0;
  let tv: Floats | undefined;
  if (typeof t === 'number') {
    ts = t;
  } else {
    tv = floats(where, 't', t, 1, 'numbers');
    sameType(where, 't', tv, ctor as unknown as FloatsCtor);
    nt = tv.length;
    if (n === 1) n = nt;
    if (nt !== n) throw new RangeError(`${where}: t must hold one number per element (${n}), got ${nt}`);
  }
  const na = quatCount(where, 'a', av, n, 'element');
  const nb = quatCount(where, 'b', bv, n, 'element');
  inputs.push({ name: 'a', data: av, arg: a, stride: 4, count: na }, { name: 'b', data: bv, arg: b, stride: 4, count: nb });
  if (tv !== undefined) inputs.push({ name: 't', data: tv, arg: t, stride: 1, count: nt });
  return runBatch(where, ctor, inputs, 4, n, out, (d, bn, ca, cb, ct) => raw.slerp_quats(d, bn, ca, cb, ct, ts, o.scalarFirst === true));
}

// -------------------------------------------------------------------------------------------
// Module facts

/** The package version (the same as the Rust crate's). */
export function version(): string {
  return raw.version();
}

/** True if the WebAssembly module was built with SIMD (`+simd128`), as the package is. */
export function simd(): boolean {
  return raw.simd128();
}

/** The bytes of wasm memory in use by the module (it grows for large batches, never per rotation). */
export function wasmMemoryBytes(): number {
  memory ??= raw.module_memory() as WebAssembly.Memory;
  return memory.buffer.byteLength;
}
