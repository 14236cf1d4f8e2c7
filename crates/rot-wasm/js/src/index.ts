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

/** The last refusal of the wasm side, as a RangeError. */
function refused(where: string, what: string): RangeError {
  return new RangeError(`${where}: ${what}: ${raw.error_message()}`);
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
 * Checks an options object: `undefined` or a plain object whose keys are all known and of the
 * right type (a misspelt option would otherwise be ignored quietly).
 */
function options(where: string, opts: unknown, known: Record<string, OptionKind>): Record<string, unknown> {
  if (opts === undefined) return NO_OPTIONS;
  if (opts === null || typeof opts !== 'object' || Array.isArray(opts) || ArrayBuffer.isView(opts)) {
    throw new TypeError(`${where}: options must be an object like { ${Object.keys(known).join(', ')} }, got ${typeName(opts)}`);
  }
  const o = opts as Record<string, unknown>;
  for (const key in o) {
    const kind = known[key];
    if (kind === undefined) {
      const names = Object.keys(known);
      throw new TypeError(`${where}: unknown option ${JSON.stringify(key)} (known: ${names.length ? names.join(', ') : 'none'})`);
    }
    const value = o[key];
    if (value !== undefined && typeof value !== kind) {
      throw new TypeError(`${where}: option ${key} must be a ${kind}, got ${typeName(value)}`);
    }
  }
  return o;
}
const NO_OPTIONS: Record<string, unknown> = Object.freeze({}) as Record<string, unknown>;

const QUAT_OPTS = { scalarFirst: 'boolean' } as const;
const AS_QUAT_OPTS = { scalarFirst: 'boolean', canonical: 'boolean' } as const;
const DEG_OPTS = { degrees: 'boolean' } as const;
const MATRIX_OPTS = { columnMajor: 'boolean' } as const;
const FROM_MATRIX_OPTS = { columnMajor: 'boolean', orthonormalize: 'boolean', tolerance: 'number' } as const;
const BATCH_EULER_OPTS = { degrees: 'boolean', scalarFirst: 'boolean' } as const;
const BATCH_MATRIX_OPTS = { columnMajor: 'boolean', scalarFirst: 'boolean' } as const;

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

function outArray(n: number): number[] {
  const h = h64();
  const r = new Array<number>(n);
  for (let i = 0; i < n; i++) r[i] = h[OUT + i];
  return r;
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

  /** The unit quaternion, `[x, y, z, w]` unless `scalarFirst`; the sign as stored unless `canonical`. */
  asQuat(opts?: AsQuatOptions): Quat {
    const o = options('Rotation.asQuat', opts, AS_QUAT_OPTS);
    if (o === NO_OPTIONS) return [this.#x, this.#y, this.#z, this.#w];
    raw.as_quat(this.#x, this.#y, this.#z, this.#w, o.scalarFirst === true, o.canonical === true);
    return outArray(4) as Quat;
  }

  /** The 3x3 rotation matrix as 9 numbers, row-major unless `columnMajor`. */
  asMatrix(opts?: MatrixOptions): Matrix3 {
    const o = options('Rotation.asMatrix', opts, MATRIX_OPTS);
    raw.as_matrix(this.#x, this.#y, this.#z, this.#w, o.columnMajor === true);
    return outArray(9) as Matrix3;
  }

  /** The 4x4 homogeneous rotation matrix, 16 numbers column-major (for WebGL `uniformMatrix4fv`). */
  asMatrix4(): Matrix4 {
    raw.as_matrix4(this.#x, this.#y, this.#z, this.#w);
    return outArray(16) as Matrix4;
  }

  /** The rotation vector (axis × angle, `|v| ≤ π`), radians unless `degrees`. */
  asRotvec(opts?: DegreesOptions): Vec3 {
    const o = options('Rotation.asRotvec', opts, DEG_OPTS);
    raw.as_rotvec(this.#x, this.#y, this.#z, this.#w, o.degrees === true);
    return outArray(3) as Vec3;
  }

  /** The unit axis and the angle in `[0, π]` (or degrees). The identity gives axis `[1, 0, 0]`. */
  asAxisAngle(opts?: DegreesOptions): AxisAngle {
    const o = options('Rotation.asAxisAngle', opts, DEG_OPTS);
    raw.as_axis_angle(this.#x, this.#y, this.#z, this.#w, o.degrees === true);
    const [x, y, z, angle] = outArray(4);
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
    const [a, b, d, lock] = outArray(4);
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
   * Rotates vectors: 3 numbers give a new array of 3; a `Float32Array` or `Float64Array` of
   * `3n` numbers (many vectors) gives a new typed array of the same type (or fills `out`).
   * @throws RangeError for NaN components or a length that is not 3 (or a multiple of 3).
   */
  apply<T extends Floats>(v: T, out?: T): T;
  apply(v: Numbers): Vec3;
  apply(v: Numbers, out?: Floats): Vec3 | Floats {
    const where = 'Rotation.apply';
    if (v instanceof Float64Array || v instanceof Float32Array) {
      const q = v instanceof Float32Array ? new Float32Array(4) : new Float64Array(4);
      store(this, q, 0);
      return rotateVectors(q, v, out as typeof v | undefined);
    }
    numbers(where, 'v', v, 3);
    if (raw.apply(this.#x, this.#y, this.#z, this.#w, v[0], v[1], v[2]) !== 0) throw refused(where, `v = ${show(v)}`);
    return outArray(3) as Vec3;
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
    const where = 'Rotation.rotateTowards';
    const b = rotation(where, 'target', target);
    number(where, 'maxAngle', maxAngle);
    if (raw.rotate_towards(this.#x, this.#y, this.#z, this.#w, b.#x, b.#y, b.#z, b.#w, maxAngle) !== 0) {
      throw refused(where, `maxAngle = ${maxAngle}`);
    }
    return out();
  }

  /**
   * Spherical linear interpolation, the short way, at constant angular velocity: `a` at
   * `t = 0`, `b` at `t = 1` (exactly), extrapolating outside `[0, 1]`.
   * @throws RangeError for a non-finite `t`.
   */
  static slerp(a: Rotation, b: Rotation, t: number): Rotation {
    const where = 'Rotation.slerp';
    const p = rotation(where, 'a', a);
    const q = rotation(where, 'b', b);
    number(where, 't', t);
    if (raw.slerp(p.#x, p.#y, p.#z, p.#w, q.#x, q.#y, q.#z, q.#w, t) !== 0) throw refused(where, `t = ${t}`);
    return out();
  }

  /**
   * Normalised linear interpolation, the short way: the same path as slerp, not at constant
   * speed, cheaper.
   * @throws RangeError for a non-finite `t`.
   */
  static nlerp(a: Rotation, b: Rotation, t: number): Rotation {
    const where = 'Rotation.nlerp';
    const p = rotation(where, 'a', a);
    const q = rotation(where, 'b', b);
    number(where, 't', t);
    if (raw.nlerp(p.#x, p.#y, p.#z, p.#w, q.#x, q.#y, q.#z, q.#w, t) !== 0) throw refused(where, `t = ${t}`);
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
    const o = options(where, opts, { slerp: 'boolean' });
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
// Batch functions over typed arrays

/** Options of {@link quatsFromEuler} and {@link quatsToEuler}. */
export interface BatchEulerOptions extends DegreesOptions, QuatOptions {}
/** Options of {@link quatsToMatrices} and {@link matricesToQuats}. */
export interface BatchMatrixOptions extends MatrixOptions, QuatOptions {}

type FloatsCtor = Float32ArrayConstructor | Float64ArrayConstructor;

function floats(where: string, name: string, v: unknown, stride: number, what: string): Floats {
  if (!(v instanceof Float32Array || v instanceof Float64Array)) {
    throw new TypeError(`${where}: ${name} must be a Float32Array (f32 path) or Float64Array (f64 path) of ${what}, got ${typeName(v)}`);
  }
  if (v.length % stride !== 0) {
    throw new RangeError(`${where}: ${name} must hold ${stride} numbers per ${what.replace(/s$/, '')}, got length ${v.length} (not a multiple of ${stride})`);
  }
  return v;
}

function sameType(where: string, name: string, v: Floats, ctor: FloatsCtor): void {
  if (!(v instanceof ctor)) {
    throw new TypeError(`${where}: ${name} must be a ${ctor.name} like the first input (one precision per call), got ${typeName(v)}`);
  }
}

function outArrayFor<T extends Floats>(where: string, out: unknown, ctor: { new (n: number): T; name: string }, len: number, name: string): T {
  if (out === undefined) return new ctor(len);
  if (!(out instanceof (ctor as unknown as FloatsCtor))) {
    throw new TypeError(`${where}: ${name} must be a ${ctor.name} like the input, got ${typeName(out)}`);
  }
  if ((out as T).length !== len) {
    throw new RangeError(`${where}: ${name} must have length ${len}, got ${(out as T).length}`);
  }
  return out as T;
}

/** The trailing `(opts?, out?)` of a batch call; `opts` may be left out. */
function optsOut(a: unknown, b: unknown): [unknown, unknown] {
  if (a instanceof Float32Array || a instanceof Float64Array) return [undefined, a];
  return [a, b];
}

interface Input {
  name: string;
  data: Floats;
  stride: number;
  /** Elements in `data` (1 = broadcast). */
  count: number;
}

/**
 * Copies the inputs into slots 0.., runs `kernel` (which returns a status), copies slot 3 into
 * the result. On a refusal, names the element and shows its numbers in every input.
 */
function runBatch<T extends Floats>(
  where: string,
  ctor: { new (n: number): T; name: string },
  inputs: Input[],
  outStride: number,
  n: number,
  outArg: unknown,
  kernel: (double: boolean) => number,
): T {
  const result = outArrayFor(where, outArg, ctor, outStride * n, 'out');
  const double = (ctor as unknown) === Float64Array;
  const reserve = double ? raw.buffer_f64 : raw.buffer_f32;
  const ptrs: number[] = [];
  for (let k = 0; k < inputs.length; k++) {
    const p = reserve(k, inputs[k].data.length);
    if (p === 0) throw refused(where, inputs[k].name);
    ptrs.push(p);
  }
  if (reserve(3, outStride * n) === 0) throw refused(where, 'out');
  // Reserving may grow memory: take the views after it.
  const heap = double ? h64() : h32();
  const bytes = double ? 8 : 4;
  for (let k = 0; k < inputs.length; k++) heap.set(inputs[k].data, ptrs[k] / bytes);
  if (kernel(double) !== 0) {
    const i = raw.error_index();
    if (i < 0) throw refused(where, `${n} elements`);
    const parts = inputs.map((inp) => {
      const at = inp.count === 1 ? 0 : i;
      const s = inp.stride;
      return `${inp.name}[${at * s}..${at * s + s}] = ${show(inp.data.subarray(at * s, at * s + s))}`;
    });
    throw refused(where, `element ${i} (${parts.join(', ')})`);
  }
  const from = reserve(3, outStride * n) / bytes;
  result.set((double ? h64() : h32()).subarray(from, from + outStride * n));
  return result;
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

/**
 * Euler angles (3 per rotation, in the order `seq` names its axes) → quaternions (4 per
 * rotation, `[x, y, z, w]` unless `scalarFirst`).
 * @throws RangeError for an unknown sequence, a length not a multiple of 3, or NaN angles.
 */
export function quatsFromEuler<T extends Floats>(seq: string, angles: T, opts?: BatchEulerOptions, out?: T): T;
export function quatsFromEuler<T extends Floats>(seq: string, angles: T, out?: T): T;
export function quatsFromEuler<T extends Floats>(seq: string, angles: T, optsOrOut?: BatchEulerOptions | T, maybeOut?: T): T {
  const where = 'quatsFromEuler';
  const c = convention(where, seq);
  floats(where, 'angles', angles, 3, 'angles');
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, BATCH_EULER_OPTS);
  const n = angles.length / 3;
  return runBatch(where, ctorOf(angles), [{ name: 'angles', data: angles, stride: 3, count: n }], 4, n, out, (d) =>
    raw.quats_from_euler(d, n, c, o.degrees === true, o.scalarFirst === true),
  );
}

/**
 * Quaternions (4 per rotation, normalised first) → canonical Euler angles in `seq` (3 per
 * rotation; at gimbal lock the third angle is 0).
 * @throws RangeError for an unknown sequence, a length not a multiple of 4, NaN or zero quaternions.
 */
export function quatsToEuler<T extends Floats>(seq: string, quats: T, opts?: BatchEulerOptions, out?: T): T;
export function quatsToEuler<T extends Floats>(seq: string, quats: T, out?: T): T;
export function quatsToEuler<T extends Floats>(seq: string, quats: T, optsOrOut?: BatchEulerOptions | T, maybeOut?: T): T {
  const where = 'quatsToEuler';
  const c = convention(where, seq);
  floats(where, 'quats', quats, 4, 'quaternions');
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, BATCH_EULER_OPTS);
  const n = quats.length / 4;
  return runBatch(where, ctorOf(quats), [{ name: 'quats', data: quats, stride: 4, count: n }], 3, n, out, (d) =>
    raw.quats_to_euler(d, n, c, o.degrees === true, o.scalarFirst === true),
  );
}

/**
 * Quaternions (4 per rotation, normalised first) → 3x3 matrices (9 per rotation, row-major
 * unless `columnMajor`).
 * @throws RangeError for a length not a multiple of 4, NaN or zero quaternions.
 */
export function quatsToMatrices<T extends Floats>(quats: T, opts?: BatchMatrixOptions, out?: T): T;
export function quatsToMatrices<T extends Floats>(quats: T, out?: T): T;
export function quatsToMatrices<T extends Floats>(quats: T, optsOrOut?: BatchMatrixOptions | T, maybeOut?: T): T {
  const where = 'quatsToMatrices';
  floats(where, 'quats', quats, 4, 'quaternions');
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, BATCH_MATRIX_OPTS);
  const n = quats.length / 4;
  return runBatch(where, ctorOf(quats), [{ name: 'quats', data: quats, stride: 4, count: n }], 9, n, out, (d) =>
    raw.quats_to_matrices(d, n, o.columnMajor === true, o.scalarFirst === true),
  );
}

/**
 * 3x3 rotation matrices (9 per rotation, row-major unless `columnMajor`) → quaternions (4 per
 * rotation, `w ≥ 0`). Each matrix is checked as by {@link Rotation.fromMatrix}.
 * @throws RangeError for a length not a multiple of 9, NaN, non-orthonormal or reflecting matrices.
 */
export function matricesToQuats<T extends Floats>(matrices: T, opts?: BatchMatrixOptions, out?: T): T;
export function matricesToQuats<T extends Floats>(matrices: T, out?: T): T;
export function matricesToQuats<T extends Floats>(matrices: T, optsOrOut?: BatchMatrixOptions | T, maybeOut?: T): T {
  const where = 'matricesToQuats';
  floats(where, 'matrices', matrices, 9, 'matrices');
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, BATCH_MATRIX_OPTS);
  const n = matrices.length / 9;
  return runBatch(where, ctorOf(matrices), [{ name: 'matrices', data: matrices, stride: 9, count: n }], 4, n, out, (d) =>
    raw.matrices_to_quats(d, n, o.columnMajor === true, o.scalarFirst === true),
  );
}

/**
 * Quaternion products `a[i] * b[i]` (applies `b[i]` first). Either input may hold a single
 * quaternion, which is used for every element.
 * @throws RangeError for lengths that do not fit, NaN or zero quaternions.
 */
export function mulQuats<T extends Floats>(a: T, b: T, opts?: QuatOptions, out?: T): T;
export function mulQuats<T extends Floats>(a: T, b: T, out?: T): T;
export function mulQuats<T extends Floats>(a: T, b: T, optsOrOut?: QuatOptions | T, maybeOut?: T): T {
  const where = 'mulQuats';
  floats(where, 'a', a, 4, 'quaternions');
  floats(where, 'b', b, 4, 'quaternions');
  sameType(where, 'b', b, ctorOf(a) as unknown as FloatsCtor);
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, QUAT_OPTS);
  const n = Math.max(a.length, b.length) / 4;
  const na = quatCount(where, 'a', a, n, 'element');
  const nb = quatCount(where, 'b', b, n, 'element');
  return runBatch(
    where,
    ctorOf(a),
    [
      { name: 'a', data: a, stride: 4, count: na },
      { name: 'b', data: b, stride: 4, count: nb },
    ],
    4,
    n,
    out,
    (d) => raw.mul_quats(d, n, na, nb, o.scalarFirst === true),
  );
}

/**
 * Rotates vectors: `quats[i]` applied to `vectors[i]` (3 numbers each); `quats` may hold a
 * single quaternion for all vectors.
 * @throws RangeError for lengths that do not fit, NaN vectors, NaN or zero quaternions.
 */
export function rotateVectors<T extends Floats>(quats: T, vectors: T, opts?: QuatOptions, out?: T): T;
export function rotateVectors<T extends Floats>(quats: T, vectors: T, out?: T): T;
export function rotateVectors<T extends Floats>(quats: T, vectors: T, optsOrOut?: QuatOptions | T, maybeOut?: T): T {
  const where = 'rotateVectors';
  floats(where, 'quats', quats, 4, 'quaternions');
  floats(where, 'vectors', vectors, 3, 'vectors');
  sameType(where, 'vectors', vectors, ctorOf(quats) as unknown as FloatsCtor);
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, QUAT_OPTS);
  const n = vectors.length / 3;
  const nq = quatCount(where, 'quats', quats, n, 'vector');
  return runBatch(
    where,
    ctorOf(quats),
    [
      { name: 'quats', data: quats, stride: 4, count: nq },
      { name: 'vectors', data: vectors, stride: 3, count: n },
    ],
    3,
    n,
    out,
    (d) => raw.rotate_vectors(d, n, nq, o.scalarFirst === true),
  );
}

/**
 * Short-way slerp from `a[i]` to `b[i]` at `t` (one number for all, or a typed array of one
 * per element). Either quaternion input may hold a single quaternion.
 * @throws RangeError for lengths that do not fit, NaN or zero quaternions, non-finite `t`.
 */
export function slerpQuats<T extends Floats>(a: T, b: T, t: number | T, opts?: QuatOptions, out?: T): T;
export function slerpQuats<T extends Floats>(a: T, b: T, t: number | T, out?: T): T;
export function slerpQuats<T extends Floats>(a: T, b: T, t: number | T, optsOrOut?: QuatOptions | T, maybeOut?: T): T {
  const where = 'slerpQuats';
  floats(where, 'a', a, 4, 'quaternions');
  floats(where, 'b', b, 4, 'quaternions');
  const ctor = ctorOf(a);
  sameType(where, 'b', b, ctor as unknown as FloatsCtor);
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  const o = options(where, opts, QUAT_OPTS);
  let n = Math.max(a.length, b.length) / 4;
  const inputs: Input[] = [];
  let nt = 0;
  let ts = 0;
  if (typeof t === 'number') {
    ts = t;
  } else {
    floats(where, 't', t, 1, 'numbers');
    sameType(where, 't', t, ctor as unknown as FloatsCtor);
    nt = t.length;
    if (n === 1) n = nt;
    if (nt !== n) throw new RangeError(`${where}: t must hold one number per element (${n}), got ${nt}`);
  }
  const na = quatCount(where, 'a', a, n, 'element');
  const nb = quatCount(where, 'b', b, n, 'element');
  inputs.push({ name: 'a', data: a, stride: 4, count: na }, { name: 'b', data: b, stride: 4, count: nb });
  if (typeof t !== 'number') inputs.push({ name: 't', data: t, stride: 1, count: nt });
  return runBatch(where, ctor, inputs, 4, n, out, (d) => raw.slerp_quats(d, n, na, nb, nt, ts, o.scalarFirst === true));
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
