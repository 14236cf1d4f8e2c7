// The Rotation class: constructors, views, operations and interpolation of one rotation, each
// a call into the wasm side with the quaternion's four numbers, except three short formulas
// (product, matrix, vector rotation) that `formulas.ts` computes bit for bit as the wasm side
// would.
import * as raw from '#glue';
import { rotateVectors } from './batch.js';
import {
  AS_QUAT_OPTS,
  convention,
  degFrameOptions,
  FRAME_OPTS,
  FROM_MATRIX_OPTS,
  FROM_QUAT_OPTS,
  isNumbers,
  matrixOptions,
  MRP_OPTS,
  NO_OPTIONS,
  number,
  numbers,
  options,
  DERIVATIVE_OPTS,
  RATE_OPTS,
  rateFrame,
  SWING_TWIST_OPTS,
} from './checks.js';
import { refused, show, typeName } from './errors.js';
import { alignVectors as alignImpl, fromGravityAndField as gravityImpl } from './estimation.js';
import type { Alignment, GravityFieldOptions, Vectors } from './estimation.js';
import { matrixOfQuat, quatProduct, rotateVector } from './formulas.js';
import { reexpression } from './frames.js';
import type { Reexpression, ReexpressOptions } from './frames.js';
import { checkOut, fill, h64, IN, out16, out3, out4, out9, OUT, writeNumbers } from './memory.js';
import type {
  AsQuatOptions,
  AxisAngle,
  DavenportAxes,
  DavenportFrame,
  DegreesOptions,
  EulerResult,
  Floats,
  FromMatrixOptions,
  Matrix3,
  Matrix4,
  MatrixOptions,
  MrpOptions,
  NumberArray,
  Numbers,
  Quat,
  QuatOptions,
  DerivativeOptions,
  RateOptions,
  SwingTwistOptions,
  Vec3,
} from './types.js';

const TOKEN = Symbol('rot-wasm');

/** A Rotation of a unit quaternion computed by rot-core (set in the class's static block). */
let make: (x: number, y: number, z: number, w: number) => Rotation;
/** Writes the quaternion of `r` to `h[at..at + 4]` (set in the class's static block). */
let store: (r: Rotation, h: Float64Array | Float32Array, at: number) => void;

/** The results of the formulas computed in JS (a product, a vector or a matrix), before use. */
const jsOut = new Float64Array(9);

/** Reads a quaternion [x, y, z, w] from the scratch output into a new Rotation. */
export function scratchRotation(): Rotation {
  const h = h64();
  return make(h[OUT], h[OUT + 1], h[OUT + 2], h[OUT + 3]);
}

/** The two factors of {@link Rotation.swingTwist}. */
export interface SwingTwist {
  /** The rotation about an axis perpendicular to the decomposition axis (its quaternion's `w ≥ 0`). */
  swing: Rotation;
  /** The rotation about the decomposition axis. */
  twist: Rotation;
  /** The twist's angle about the normalised axis, right-handed, in `[−π, π]` (or degrees). */
  twistAngle: number;
  /**
   * True if the rotation turns the axis by a half-turn (to within 4ε): the twist is undefined
   * there and reported as the identity (`twistAngle` 0), the swing is the whole rotation.
   */
  degenerate: boolean;
}

/** The refusal of Euler angles (apart, so that `fromEuler` stays small enough to inline). */
function refusedAngles(where: string, seq: string, angles: Numbers): RangeError {
  return refused(where, `${seq} angles ${show(angles)}`);
}

/** Checks Davenport axes (3 vectors of 3 numbers) and writes them to the scratch input. */
function writeAxes(where: string, axes: unknown): void {
  if (!Array.isArray(axes)) throw new TypeError(`${where}: axes must be an array of 3 axes of 3 numbers, got ${typeName(axes)}`);
  if (axes.length !== 3) throw new RangeError(`${where}: axes must be 3 axes of 3 numbers, got ${axes.length}: ${show(axes)}`);
  const h = h64();
  for (let k = 0; k < 3; k++) {
    const v = numbers(where, `axes[${k}]`, axes[k], 3);
    for (let i = 0; i < 3; i++) h[IN + 3 * k + i] = v[i];
  }
}

/** True for `'intrinsic'`, false for `'extrinsic'`. */
function intrinsic(where: string, frame: unknown): boolean {
  if (frame === 'intrinsic') return true;
  if (frame === 'extrinsic') return false;
  if (typeof frame !== 'string') throw new TypeError(`${where}: frame must be 'intrinsic' or 'extrinsic', got ${typeName(frame)}`);
  throw new RangeError(`${where}: frame must be 'intrinsic' or 'extrinsic', got ${JSON.stringify(frame)}`);
}

/** Checks that `v` is a Rotation. */
export function rotation(where: string, name: string, v: unknown): Rotation {
  if (!(v instanceof Rotation)) throw new TypeError(`${where}: ${name} must be a Rotation, got ${typeName(v)}`);
  return v;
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
  static fromQuat(q: Numbers, opts?: QuatOptions & ReexpressOptions): Rotation {
    const where = 'Rotation.fromQuat';
    numbers(where, 'q', q, 4);
    const o = options(where, opts, FROM_QUAT_OPTS);
    const s = raw.from_quat(
      o.scalarFirst ? q[1] : q[0],
      o.scalarFirst ? q[2] : q[1],
      o.scalarFirst ? q[3] : q[2],
      o.scalarFirst ? q[0] : q[3],
    );
    if (s !== 0) throw refused(where, `q = ${show(q)}`);
    return Rotation.#framed(where, o);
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
    return Rotation.#framed(where, o);
  }

  /**
   * The rotation whose rotation vector is `v`: angle `|v|` about `v / |v|` (radians unless
   * `degrees`). The zero vector gives the identity.
   * @throws RangeError for NaN or infinite components.
   */
  static fromRotvec(v: Numbers, opts?: DegreesOptions & ReexpressOptions): Rotation {
    const where = 'Rotation.fromRotvec';
    numbers(where, 'v', v, 3);
    const o = degFrameOptions(where, opts);
    if (raw.from_rotvec(v[0], v[1], v[2], o.degrees === true) !== 0) throw refused(where, `v = ${show(v)}`);
    return Rotation.#framed(where, o);
  }

  /**
   * The rotation by `angle` (radians unless `degrees`) about `axis` (normalised; right-handed:
   * counter-clockwise looking down the axis).
   * @throws RangeError for a zero axis, NaN or infinite input.
   */
  static fromAxisAngle(axis: Numbers, angle: number, opts?: DegreesOptions & ReexpressOptions): Rotation {
    const where = 'Rotation.fromAxisAngle';
    numbers(where, 'axis', axis, 3);
    number(where, 'angle', angle);
    const o = degFrameOptions(where, opts);
    if (raw.from_axis_angle(axis[0], axis[1], axis[2], angle, o.degrees === true) !== 0) {
      throw refused(where, `axis = ${show(axis)}, angle = ${angle}`);
    }
    return Rotation.#framed(where, o);
  }

  /**
   * The rotation with Euler angles `angles` (3 numbers in the order `seq` names its axes,
   * radians unless `degrees`) in the convention `seq`: scipy's text, `'ZYX'` intrinsic (turns
   * about the rotated body axes), `'zyx'` extrinsic (fixed axes); all 24 conventions.
   * Intrinsic `'XYZ'` is `Rx(a)·Ry(b)·Rz(c)`.
   * @throws RangeError for an unknown sequence such as `'xyq'` or a NaN angle.
   */
  static fromEuler(seq: string, angles: Numbers, opts?: DegreesOptions & ReexpressOptions): Rotation {
    const where = 'Rotation.fromEuler';
    const c = convention(where, seq);
    // Checked here rather than by a function that other calls share: the engine's loads of
    // `v[i]` convert arrays of small integers into arrays of doubles once they have seen both.
    const plain = Array.isArray(angles) && angles.length === 3 && typeof angles[0] === 'number' && typeof angles[1] === 'number' && typeof angles[2] === 'number';
    if (!plain) numbers(where, 'angles', angles, 3);
    const o = degFrameOptions(where, opts);
    if (raw.from_euler(c, angles[0], angles[1], angles[2], o.degrees === true) !== 0) throw refusedAngles(where, seq, angles);
    return o.reexpress === undefined ? scratchRotation() : Rotation.#framed(where, o);
  }

  /**
   * The rotation with Davenport angles `angles` (3 numbers in the order of `axes`, radians
   * unless `degrees`) about three arbitrary `axes` (normalised; the middle one perpendicular
   * to the first and the third), turned about the fixed axes (`'extrinsic'`: `R₃ R₂ R₁`) or
   * the rotated ones (`'intrinsic'`: `R₁ R₂ R₃`), as scipy's `from_davenport`. Axes of an
   * orthonormal basis give Euler angles.
   * @throws TypeError for a non-array or a frame that is not a string; RangeError for NaN or
   * infinite input, a zero axis, a middle axis that is not perpendicular to the others, or a
   * frame other than `'intrinsic'` and `'extrinsic'`.
   */
  static fromDavenport(axes: DavenportAxes, frame: DavenportFrame, angles: Numbers, opts?: DegreesOptions & ReexpressOptions): Rotation {
    const where = 'Rotation.fromDavenport';
    writeAxes(where, axes);
    const i = intrinsic(where, frame);
    numbers(where, 'angles', angles, 3);
    const o = degFrameOptions(where, opts);
    if (raw.from_davenport(i, angles[0], angles[1], angles[2], o.degrees === true) !== 0) {
      throw refused(where, `axes ${show(axes)} ${frame}, angles ${show(angles)}`);
    }
    return Rotation.#framed(where, o);
  }

  /**
   * The rotation with modified Rodrigues parameters `p` (3 numbers, `n·tan(θ/4)` for the
   * angle `θ` about the unit axis `n`). Every finite `p` is a rotation: `|p| ≤ 1` up to π,
   * `|p| > 1` a shadow set (`−p/|p|²` is the same rotation), `[0, 0, 0]` the identity.
   * @throws RangeError for NaN or infinite components.
   */
  static fromMrp(p: Numbers, opts?: ReexpressOptions): Rotation {
    const where = 'Rotation.fromMrp';
    numbers(where, 'p', p, 3);
    const o = options(where, opts, FRAME_OPTS);
    if (raw.from_mrp(p[0], p[1], p[2]) !== 0) throw refused(where, `p = ${show(p)}`);
    return Rotation.#framed(where, o);
  }

  /** The rotation in the scratch output, re-expressed if the options `o` say so. */
  static #framed(where: string, o: Record<string, unknown>): Rotation {
    const r = scratchRotation();
    return o.reexpress === undefined ? r : r.#reexpressed(where, 'reexpress', 'reexpress.', o.reexpress);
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
    return scratchRotation();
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
    return scratchRotation();
  }

  // ----------------------------------------------------------------------------------- views

  /**
   * The unit quaternion, `[x, y, z, w]` unless `scalarFirst`; the sign as stored unless
   * `canonical`. With `out` (an array or typed array of 4), fills and returns it.
   */
  asQuat(opts?: AsQuatOptions & ReexpressOptions): Quat;
  asQuat<T extends NumberArray>(opts: (AsQuatOptions & ReexpressOptions) | undefined, out: T): T;
  asQuat(opts?: AsQuatOptions & ReexpressOptions, out?: NumberArray): Quat | NumberArray {
    const o = options('Rotation.asQuat', opts, AS_QUAT_OPTS);
    if (o === NO_OPTIONS && out === undefined) return [this.#x, this.#y, this.#z, this.#w];
    if (out !== undefined) checkOut('Rotation.asQuat', out, 4);
    const r = this.#viewed('Rotation.asQuat', o);
    raw.as_quat(r.#x, r.#y, r.#z, r.#w, o.scalarFirst === true, o.canonical === true);
    return out === undefined ? out4() : fill(out, 4);
  }

  /**
   * The 3x3 rotation matrix as 9 numbers, row-major unless `columnMajor`. With `out` (an array
   * or typed array of 9), fills and returns it (no allocation).
   */
  asMatrix(opts?: MatrixOptions & ReexpressOptions): Matrix3;
  asMatrix<T extends NumberArray>(opts: (MatrixOptions & ReexpressOptions) | undefined, out: T): T;
  asMatrix(opts?: MatrixOptions & ReexpressOptions, out?: NumberArray): Matrix3 | NumberArray {
    const o = matrixOptions('Rotation.asMatrix', opts);
    if (out === undefined || o.reexpress !== undefined) return this.#matrix(o, out);
    // checkOut's test, here so that it sees only this call's `out` (checkOut throws the error).
    if (!((out instanceof Float32Array || out instanceof Float64Array || Array.isArray(out)) && out.length === 9)) checkOut('Rotation.asMatrix', out, 9);
    // rot-core's `to_matrix`, the same bits (formulas.ts).
    matrixOfQuat(out, this.#x, this.#y, this.#z, this.#w, o.columnMajor === true);
    return out;
  }

  /**
   * {@link Rotation.asMatrix} as a new array or re-expressed: kept apart so that the common call
   * (into `out`) stays small enough for the engine to inline whole.
   */
  #matrix(o: Record<string, unknown>, out: NumberArray | undefined): Matrix3 | NumberArray {
    if (out !== undefined) checkOut('Rotation.asMatrix', out, 9);
    const r = this.#viewed('Rotation.asMatrix', o);
    if (out !== undefined) {
      matrixOfQuat(out, r.#x, r.#y, r.#z, r.#w, o.columnMajor === true);
      return out;
    }
    raw.as_matrix(r.#x, r.#y, r.#z, r.#w, o.columnMajor === true);
    return out9();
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
    return out === undefined ? out16() : fill(out, 16);
  }

  /** The rotation vector (axis × angle, `|v| ≤ π`), radians unless `degrees`. */
  asRotvec(opts?: DegreesOptions & ReexpressOptions): Vec3 {
    const o = degFrameOptions('Rotation.asRotvec', opts);
    const r = this.#viewed('Rotation.asRotvec', o);
    raw.as_rotvec(r.#x, r.#y, r.#z, r.#w, o.degrees === true);
    return out3();
  }

  /** The unit axis and the angle in `[0, π]` (or degrees). The identity gives axis `[1, 0, 0]`. */
  asAxisAngle(opts?: DegreesOptions & ReexpressOptions): AxisAngle {
    const o = degFrameOptions('Rotation.asAxisAngle', opts);
    const r = this.#viewed('Rotation.asAxisAngle', o);
    raw.as_axis_angle(r.#x, r.#y, r.#z, r.#w, o.degrees === true);
    const [x, y, z, angle] = out4();
    return { axis: [x, y, z], angle };
  }

  /**
   * The canonical Euler angles in the convention `seq` (first and third in `[−π, π]`, middle
   * in `[−π/2, π/2]` or `[0, π]`). At gimbal lock the third angle is 0; use
   * {@link Rotation.asEulerChecked} to know when that happened.
   */
  asEuler(seq: string, opts?: DegreesOptions & ReexpressOptions): Vec3 {
    return this.#euler('Rotation.asEuler', seq, opts).angles;
  }

  /** As {@link Rotation.asEuler}, with the gimbal-lock flag. */
  asEulerChecked(seq: string, opts?: DegreesOptions & ReexpressOptions): EulerResult {
    return this.#euler('Rotation.asEulerChecked', seq, opts);
  }

  #euler(where: string, seq: string, opts: unknown): EulerResult {
    const c = convention(where, seq);
    const o = degFrameOptions(where, opts);
    const r = this.#viewed(where, o);
    if (raw.as_euler(r.#x, r.#y, r.#z, r.#w, c, o.degrees === true) !== 0) throw refused(where, seq);
    const [a, b, d, lock] = out4();
    return { angles: [a, b, d], gimbalLock: lock === 1 };
  }

  /**
   * The Davenport angles about `axes` (as {@link Rotation.fromDavenport} takes them) and
   * whether they are at gimbal lock, as scipy's `as_davenport`: first and third angle in
   * `[−π, π]`, the middle one in `[−λ, π − λ]` (`λ`: the angle from the first turned axis to
   * the last, about their cross product; Euler axes give Euler ranges). At gimbal lock the third
   * angle is 0 and the first carries the free angle.
   * @throws as {@link Rotation.fromDavenport} for bad axes or frame.
   */
  asDavenport(axes: DavenportAxes, frame: DavenportFrame, opts?: DegreesOptions & ReexpressOptions): EulerResult {
    const where = 'Rotation.asDavenport';
    writeAxes(where, axes);
    const i = intrinsic(where, frame);
    const o = degFrameOptions(where, opts);
    const r = this.#viewed(where, o);
    if (raw.as_davenport(r.#x, r.#y, r.#z, r.#w, i, o.degrees === true) !== 0) throw refused(where, `axes ${show(axes)} ${frame}`);
    const [a, b, d, lock] = out4();
    return { angles: [a, b, d], gimbalLock: lock === 1 };
  }

  /**
   * The modified Rodrigues parameters `n·tan(θ/4)` of norm at most 1 (the angle `θ` in
   * `[0, π]`; at exactly π those of the quaternion with `w ≥ 0` and its first non-zero
   * component positive, so `q` and `−q` agree), or with `shadow` the shadow set `−p/|p|²`.
   * @throws RangeError for `shadow` of the identity, which has none.
   */
  asMrp(opts?: MrpOptions & ReexpressOptions): Vec3 {
    const where = 'Rotation.asMrp';
    const o = options(where, opts, MRP_OPTS);
    const r = this.#viewed(where, o);
    if (raw.as_mrp(r.#x, r.#y, r.#z, r.#w, o.shadow === true) !== 0) throw refused(where, `shadow of ${r}`);
    return out3();
  }

  /** `this`, re-expressed if the options `o` of a view say so. */
  #viewed(where: string, o: Record<string, unknown>): Rotation {
    return o.reexpress === undefined ? this : this.#reexpressed(where, 'reexpress', 'reexpress.', o.reexpress);
  }

  // ------------------------------------------------------------------------------ frames

  /**
   * This rotation in other frames: `{ world: [fromWorld, toWorld], body: [fromBody, toBody] }`
   * for an attitude (body axes to world axes: `C_w R C_bᵀ`), `{ frames: [from, to] }` for an
   * operator within one space (`C R Cᵀ`). Exact up to one product with a multiple of 90°
   * (rot-core's `Rotation::reexpress`, within 6.2e-16 rad of the matrix form).
   * @throws TypeError for a malformed `frames` object or a frame that is not a string;
   * RangeError for an unknown frame or world and body changes of different handedness.
   * @example
   * // PX4 (FRD body in NED world) to ROS (FLU body in ENU world), as mavros does
   * ros = px4.reexpress({ world: ['NED', 'ENU'], body: ['FRD', 'FLU'] });
   */
  reexpress(change: Reexpression): Rotation {
    return this.#reexpressed('Rotation.reexpress', 'change', '', change);
  }

  #reexpressed(where: string, name: string, prefix: string, spec: unknown): Rotation {
    const f = reexpression(where, name, prefix, spec);
    const [fw, fb, tw, tb] = f.codes;
    if (raw.reexpress(this.#x, this.#y, this.#z, this.#w, fw, fb, tw, tb) !== 0) throw refused(where, f.text);
    return scratchRotation();
  }

  // ------------------------------------------------------------------------------ operations

  /** The composition `this ∘ other`: applies `other` first, then `this` (scipy's `a * b`). */
  mul(other: Rotation): Rotation {
    const b = other instanceof Rotation ? other : rotation('Rotation.mul', 'other', other);
    // rot-core's `Rotation * Rotation`, the same bits (formulas.ts).
    const p = jsOut;
    quatProduct(p, this.#x, this.#y, this.#z, this.#w, b.#x, b.#y, b.#z, b.#w);
    return make(p[0], p[1], p[2], p[3]);
  }

  /** The inverse rotation. */
  inv(): Rotation {
    raw.inverse(this.#x, this.#y, this.#z, this.#w);
    return scratchRotation();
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
    // Checked here rather than by a function that other calls share (see fromEuler).
    if (!(Array.isArray(v) && v.length === 3 && typeof v[0] === 'number' && typeof v[1] === 'number' && typeof v[2] === 'number')) {
      return this.#applyOther(v, out);
    }
    // checkOut's test, here so that it sees only this call's `out` (checkOut throws the error).
    if (out !== undefined && !((Array.isArray(out) || out instanceof Float64Array || out instanceof Float32Array) && out.length === 3)) {
      checkOut('Rotation.apply', out, 3);
    }
    // rot-core's `Rotation * Vec3`, the same bits (formulas.ts), where the result is finite.
    const r = jsOut;
    if (!rotateVector(r, this.#x, this.#y, this.#z, this.#w, v[0], v[1], v[2])) return this.#applyWasm(v, out);
    if (out === undefined) return [r[0], r[1], r[2]];
    out[0] = r[0];
    out[1] = r[1];
    out[2] = r[2];
    return out;
  }

  /**
   * {@link Rotation.apply} on anything but a plain array of 3 numbers: typed arrays of vectors
   * through {@link rotateVectors}, other arrays of 3 numbers through the wasm side. Apart, as
   * is {@link Rotation.#applyWasm}, so that the common call stays small enough for the engine
   * to inline.
   */
  #applyOther(v: Numbers, out: NumberArray | undefined): Vec3 | NumberArray {
    if (v instanceof Float64Array || v instanceof Float32Array) {
      const q = v instanceof Float32Array ? new Float32Array(4) : new Float64Array(4);
      store(this, q, 0);
      return rotateVectors(q, v, out as typeof v | undefined);
    }
    numbers('Rotation.apply', 'v', v, 3);
    return this.#applyWasm(v, out);
  }

  /**
   * `R v` by the wasm side: rot-core refuses a NaN or infinite `v` and redoes an overflowing
   * product on `v / 4`.
   */
  #applyWasm(v: Numbers, out: NumberArray | undefined): Vec3 | NumberArray {
    const where = 'Rotation.apply';
    if (out !== undefined) checkOut(where, out, 3);
    if (raw.apply(this.#x, this.#y, this.#z, this.#w, v[0], v[1], v[2]) !== 0) throw refused(where, `v = ${show(v)}`);
    return out === undefined ? out3() : fill(out, 3);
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
    return scratchRotation();
  }

  /**
   * The swing-twist decomposition about `axis` (3 numbers, normalised): the twist about the
   * axis and the swing about an axis perpendicular to it, `this = swing.mul(twist)` (the twist
   * first; `{ order: 'twistSwing' }` for `this = twist.mul(swing)`). `twistAngle` is the
   * twist's angle (radians unless `degrees`). Where the rotation turns the axis by a half-turn
   * the twist is undefined: `degenerate` is true, the twist the identity.
   * @throws RangeError for a zero, NaN or infinite axis or an unknown `order`.
   */
  swingTwist(axis: Numbers, opts?: SwingTwistOptions): SwingTwist {
    const where = 'Rotation.swingTwist';
    numbers(where, 'axis', axis, 3);
    const o = options(where, opts, SWING_TWIST_OPTS);
    const order = o.order ?? 'swingTwist';
    if (order !== 'swingTwist' && order !== 'twistSwing') {
      throw new RangeError(`${where}: order must be 'swingTwist' or 'twistSwing', got ${JSON.stringify(order)}`);
    }
    if (raw.swing_twist(this.#x, this.#y, this.#z, this.#w, axis[0], axis[1], axis[2], order === 'swingTwist', o.degrees === true) !== 0) {
      throw refused(where, `axis = ${show(axis)}`);
    }
    const h = h64();
    const at = OUT;
    return {
      swing: make(h[at], h[at + 1], h[at + 2], h[at + 3]),
      twist: make(h[at + 4], h[at + 5], h[at + 6], h[at + 7]),
      twistAngle: h[at + 8],
      degenerate: h[at + 9] === 1,
    };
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
    return scratchRotation();
  }

  // ------------------------------------------------------------------------------ over time

  /**
   * The constant angular velocity (rad/s) that carries `a` to `b` in `dt` seconds, the short
   * way, in the frame `{ frame: 'body' }` (the axes of `a`) or `{ frame: 'world' }` (fixed
   * axes); `ω_body = a⁻¹ ω_world`. Exact for any angle below π, accurate for tiny ones.
   * @throws TypeError without a frame; RangeError for `dt ≤ 0` or not finite.
   */
  static angularVelocity(a: Rotation, b: Rotation, dt: number, opts: RateOptions): Vec3 {
    const where = 'Rotation.angularVelocity';
    const p = rotation(where, 'a', a);
    const q = rotation(where, 'b', b);
    number(where, 'dt', dt);
    const world = rateFrame(where, options(where, opts, RATE_OPTS));
    if (raw.angular_velocity(p.#x, p.#y, p.#z, p.#w, q.#x, q.#y, q.#z, q.#w, dt, world) !== 0) throw refused(where, `dt = ${dt}`);
    return out3();
  }

  /**
   * `this` turned at the constant angular velocity `omega` (rad/s, 3 numbers, in `frame`) for
   * `dt` seconds: the exact step `q·exp(ω dt/2)` (body) or `exp(ω dt/2)·q` (world), unit for
   * any `ω dt`.
   * @throws TypeError without a frame; RangeError for non-finite `omega` or `dt` (or a
   * product `ω dt` that overflows).
   */
  integrate(omega: Numbers, dt: number, opts: RateOptions): Rotation {
    const where = 'Rotation.integrate';
    numbers(where, 'omega', omega, 3);
    number(where, 'dt', dt);
    const world = rateFrame(where, options(where, opts, RATE_OPTS));
    if (raw.integrate(this.#x, this.#y, this.#z, this.#w, omega[0], omega[1], omega[2], dt, world) !== 0) {
      throw refused(where, `omega = ${show(omega)}, dt = ${dt}`);
    }
    return scratchRotation();
  }

  /**
   * The time derivative of this rotation's quaternion when it turns at `omega` (rad/s, in
   * `frame`): `q̇ = ½ q ω` (body) or `½ ω q` (world), `[x, y, z, w]` unless `scalarFirst`.
   * @throws TypeError without a frame; RangeError for a non-finite `omega`.
   */
  derivative(omega: Numbers, opts: DerivativeOptions): Quat {
    const where = 'Rotation.derivative';
    numbers(where, 'omega', omega, 3);
    const o = options(where, opts, DERIVATIVE_OPTS);
    const world = rateFrame(where, o);
    if (raw.derivative(this.#x, this.#y, this.#z, this.#w, omega[0], omega[1], omega[2], world) !== 0) {
      throw refused(where, `omega = ${show(omega)}`);
    }
    const [x, y, z, w] = out4();
    return o.scalarFirst === true ? [w, x, y, z] : [x, y, z, w];
  }

  /**
   * The angular velocity (in `frame`) of this rotation turning with quaternion derivative
   * `qdot` (4 numbers, `[x, y, z, w]` unless `scalarFirst`): `ω = 2 q* q̇` (body) or `2 q̇ q*`
   * (world), the inverse of {@link Rotation.derivative}. The part of `qdot` along `q` (a
   * change of length) is ignored.
   * @throws TypeError without a frame; RangeError for a non-finite `qdot`.
   */
  angularVelocityFromDerivative(qdot: Numbers, opts: DerivativeOptions): Vec3 {
    const where = 'Rotation.angularVelocityFromDerivative';
    numbers(where, 'qdot', qdot, 4);
    const o = options(where, opts, DERIVATIVE_OPTS);
    const world = rateFrame(where, o);
    const f = o.scalarFirst === true;
    const s = raw.angular_velocity_from_derivative(this.#x, this.#y, this.#z, this.#w,
      f ? qdot[1] : qdot[0], f ? qdot[2] : qdot[1], f ? qdot[3] : qdot[2], f ? qdot[0] : qdot[3], world);
    if (s !== 0) throw refused(where, `qdot = ${show(qdot)}`);
    return out3();
  }

  // -------------------------------------------------------------------- from measurements

  /**
   * The rotation `R` that best maps the source vectors `b` onto the target vectors `a`:
   * `R.apply(b[i]) ≈ a[i]`, minimising `Σᵢ wᵢ |a[i] − R b[i]|²` (Wahba's problem), as scipy's
   * `Rotation.align_vectors(a, b, weights)`, in scipy's argument order: **`a` the targets,
   * `b` the sources** (the reverse of a from → to order). `a` and `b` hold the same number of
   * vectors, each an array of `[x, y, z]` or flat numbers, 3 per vector; `weights` (default
   * all 1) one non-negative number per pair, at most one of them `Infinity`: that pair is then
   * aligned exactly and the others only fix the rotation about it. One pair gives the
   * smallest rotation taking `b[0]` to the direction of `a[0]`.
   *
   * Returns the rotation, the root-sum-square distance `rssd` and scipy's `sensitivity`
   * matrix (`null` where scipy gives none: with an infinite weight, for one pair); rot-core's
   * solver, its method and error bound are in its documentation.
   * @throws TypeError for vectors or weights that are not arrays of numbers; RangeError for
   * lengths that differ, no vectors, non-finite numbers, negative weights or more than one
   * infinite one, and the degenerate inputs rot-core refuses (zero vectors, an infinitely
   * weighted pair without the others fixing the rotation about it, …).
   * @example
   * const { rotation, rssd } = Rotation.alignVectors(targets, sources);
   */
  static alignVectors(a: Vectors, b: Vectors, weights?: Numbers | null): Alignment {
    return alignImpl(a, b, weights);
  }

  /**
   * The attitude (body → world) from one accelerometer reading `acc` and one magnetometer
   * reading `mag` (3 numbers each, body axes, any units), in the world axes `world` (`'NED'`,
   * `'ENU'`, or any frame name), with the magnetic `declination` (east positive, default 0;
   * degrees if `degrees`). The accelerometer reads **specific force**: at rest it points
   * **up**, away from the ground (+g along the world's up axis). Gravity is matched exactly and
   * the field's horizontal part fixes the heading: TRIAD, computed as
   * {@link Rotation.alignVectors} with an infinite weight on gravity.
   * @throws TypeError without `world` or for readings that are not arrays of numbers;
   * RangeError for an unknown frame, zero or non-finite readings, or a field parallel to
   * gravity.
   * @example
   * const att = Rotation.fromGravityAndField(acc, mag, { world: 'NED', declination: 3.2, degrees: true });
   */
  static fromGravityAndField(acc: Numbers, mag: Numbers, opts: GravityFieldOptions): Rotation {
    return gravityImpl(acc, mag, opts);
  }

  /**
   * Shoemake's squad from `a` (`t = 0`) to `b` (`t = 1`) with the helper rotations `helperA`,
   * `helperB` (from {@link Rotation.squadIntermediate}; {@link SquadSpline} does all this
   * for keyframes).
   */
  static squad(a: Rotation, helperA: Rotation, helperB: Rotation, b: Rotation, t: number): Rotation {
    const where = 'Rotation.squad';
    const rs = [rotation(where, 'a', a), rotation(where, 'helperA', helperA), rotation(where, 'helperB', helperB), rotation(where, 'b', b)];
    number(where, 't', t);
    const h = h64();
    for (let k = 0; k < 4; k++) store(rs[k], h, IN + 4 * k);
    if (raw.squad(t) !== 0) throw refused(where, `t = ${t}`);
    return scratchRotation();
  }

  /** Shoemake's squad helper rotation for the key `cur` between `prev` and `next` (equal spacing). */
  static squadIntermediate(prev: Rotation, cur: Rotation, next: Rotation): Rotation {
    const where = 'Rotation.squadIntermediate';
    const rs = [rotation(where, 'prev', prev), rotation(where, 'cur', cur), rotation(where, 'next', next)];
    const h = h64();
    for (let k = 0; k < 3; k++) store(rs[k], h, IN + 4 * k);
    raw.squad_intermediate();
    return scratchRotation();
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
    return scratchRotation();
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
export function writeRotations(where: string, name: string, rs: readonly unknown[], slot: number): void {
  const n = rs.length;
  for (let i = 0; i < n; i++) rotation(where, `${name}[${i}]`, rs[i]);
  const ptr = raw.buffer_f64(slot, 4 * n);
  if (ptr === 0) throw refused(where, name);
  const h = h64();
  const at = ptr / 8;
  for (let i = 0; i < n; i++) store(rs[i] as Rotation, h, at + 4 * i);
}
