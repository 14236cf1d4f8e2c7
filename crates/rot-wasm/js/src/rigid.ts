// Rigid transforms (poses): the RigidTransform class (a rotation, then a translation), each
// call into the wasm side with its seven numbers, and the batch function applyTransforms.
import * as raw from '#glue';
import { type Input, checked, ctorOf, runBatch } from './batch-run.js';
import { isNumbers, type Known, number, numbers, options } from './checks.js';
import { refused, show, typeName } from './errors.js';
import { reexpression } from './frames.js';
import type { Reexpression } from './frames.js';
import { checkOut, fill, h64, IN, OUT, out16, out3, writeNumbers } from './memory.js';
import { Rotation, rotation, scratchRotation } from './rotation.js';
import type { Floats, Matrix4, NumberArray, Numbers, Quat, QuatOptions, Vec3 } from './types.js';
import type { BatchArray } from './wasm-array.js';

/** Seven numbers: a pose `[x, y, z, qx, qy, qz, qw]` (ROS), or `[x, y, z, qw, qx, qy, qz]` with `scalarFirst`. */
export type Pose = [number, number, number, number, number, number, number];
/** Six numbers: exponential coordinates `[φx, φy, φz, ρx, ρy, ρz]` (the rotation vector, then the twist's translation part). */
export type ExpCoords = [number, number, number, number, number, number];
/** Eight numbers: a dual quaternion, the real part then the dual part, each `[x, y, z, w]` (or `[w, x, y, z]` with `scalarFirst`). */
export type DualQuat = [number, number, number, number, number, number, number, number];

/** Layout of a 4x4 matrix's 16 numbers (default row-major, as matrices are written on paper). */
export interface Matrix4Options {
  /** The sixteen numbers are the columns one after the other (WebGL, gl-matrix, three.js's `elements`, glTF's `matrix`). */
  columnMajor?: boolean;
}
/** Options of {@link RigidTransform.apply} and {@link RigidTransform.applyDirections}. */
export interface ApplyOptions {
  /** Apply the inverse transform (`Rᵀ (p − t)` for points, `Rᵀ v` for directions; scipy's `inverse=True`). */
  inverse?: boolean;
}
/** Options of {@link applyTransforms}. */
export interface ApplyTransformsOptions extends ApplyOptions, QuatOptions {
  /** The vectors are directions: rotated only, not translated (default: points, `R p + t`). */
  directions?: boolean;
}
/** A transform's translation and rotation (scipy's `as_components`). */
export interface RigidComponents {
  /** Where the body's origin is: `t`. */
  translation: Vec3;
  /** The rotation `R` (applied first). */
  rotation: Rotation;
}
/** A glTF 2.0 node's translation, rotation (`[x, y, z, w]`) and scale, as {@link RigidTransform.asGltf} returns them. */
export interface GltfTrs {
  translation: Vec3;
  rotation: Quat;
  /** Always `[1, 1, 1]`: a rigid transform has no scale. */
  scale: Vec3;
}
/**
 * The transform properties of a glTF 2.0 node: `translation`, `rotation` (`[x, y, z, w]`) and
 * `scale` (each optional, defaults `[0, 0, 0]`, `[0, 0, 0, 1]`, `[1, 1, 1]`), or `matrix` (16
 * numbers, column-major). Other properties of a node (`name`, `mesh`, `children`, ...) are
 * ignored, so a parsed node can be passed as it is.
 */
export interface GltfNode {
  translation?: Numbers;
  rotation?: Numbers;
  scale?: Numbers;
  matrix?: Numbers;
}

/** An option set of names and kinds (see checks.ts). */
function known(kinds: Record<string, 'boolean'>): Known {
  return { names: Object.keys(kinds), kinds: Object.values(kinds) };
}
const MATRIX4_OPTS = known({ columnMajor: 'boolean' });
const SCALAR_FIRST_OPTS = known({ scalarFirst: 'boolean' });
const APPLY_OPTS = known({ inverse: 'boolean' });
const APPLY_TRANSFORMS_OPTS = known({ inverse: 'boolean', directions: 'boolean', scalarFirst: 'boolean' });

const TOKEN = Symbol('rot-wasm');

/** A RigidTransform of a finite translation and a unit quaternion (set in the class's static block). */
let make: (tx: number, ty: number, tz: number, qx: number, qy: number, qz: number, qw: number) => RigidTransform;
/** Writes the seven numbers of `t` (its pose, ROS order) to `h[at..at + 7]` (set in the class's static block). */
let store: (t: RigidTransform, h: Float64Array | Float32Array, at: number) => void;

/** Reads a pose `[tx, ty, tz, qx, qy, qz, qw]` from the scratch output into a new RigidTransform. */
function scratchTransform(): RigidTransform {
  const h = h64();
  const o = OUT;
  return make(h[o], h[o + 1], h[o + 2], h[o + 3], h[o + 4], h[o + 5], h[o + 6]);
}

/** The Rotation of a unit quaternion that came from rot-core (passed through the scratch output, unchanged). */
function rotationOf(x: number, y: number, z: number, w: number): Rotation {
  const h = h64();
  const o = OUT;
  h[o] = x;
  h[o + 1] = y;
  h[o + 2] = z;
  h[o + 3] = w;
  return scratchRotation();
}

/** Checks that `v` is a RigidTransform. */
function transform(where: string, name: string, v: unknown): RigidTransform {
  if (!(v instanceof RigidTransform)) throw new TypeError(`${where}: ${name} must be a RigidTransform, got ${typeName(v)}`);
  return v;
}

/** The trailing `(opts?, out?)` of `apply`: an array or typed array in the options' place is `out`. */
function optsOut(a: unknown, b: unknown): [unknown, unknown] {
  if (Array.isArray(a) || ArrayBuffer.isView(a)) return [undefined, a];
  return [a, b];
}

/**
 * Checks a 4x4 matrix (16 numbers or 4 rows of 4) and writes its 16 numbers, in the order
 * given, to the scratch input.
 */
function writeMatrix4(where: string, name: string, m: unknown): void {
  const h = h64();
  if (Array.isArray(m) && m.length === 4 && Array.isArray(m[0])) {
    for (let r = 0; r < 4; r++) {
      const row = numbers(where, `${name}[${r}]`, m[r], 4);
      for (let c = 0; c < 4; c++) h[IN + 4 * r + c] = row[c];
    }
    return;
  }
  if (isNumbers(m) && m.length !== 16) {
    throw new RangeError(`${where}: ${name} must be 16 numbers or 4 rows of 4, got ${m.length} entries: ${show(m)}`);
  }
  const flat = numbers(where, name, m, 16);
  for (let i = 0; i < 16; i++) h[IN + i] = flat[i];
}

/**
 * A rigid transform (a pose, a proper rigid motion), scipy's `RigidTransform` model: the
 * rotation `R`, then the translation `t`, so that a point `p` goes to `R p + t`. As a pose it
 * takes a point's body (child) coordinates to its world (parent) coordinates: `t` is where the
 * body's origin is, `R` turns the body's axes into the world's. Its homogeneous matrix is
 * `[[R, t], [0, 0, 0, 1]]`.
 *
 * Immutable, seven f64 numbers (the translation and the rotation's unit quaternion); make one
 * with the static constructors. `a.mul(b)` applies `b` first, as rotations compose. Every
 * result is computed by rot-core's f64 `RigidTransform`.
 */
export class RigidTransform {
  readonly #tx: number;
  readonly #ty: number;
  readonly #tz: number;
  readonly #qx: number;
  readonly #qy: number;
  readonly #qz: number;
  readonly #qw: number;

  /** Use the static constructors (`RigidTransform.fromComponents(t, r)`, ...). */
  private constructor(token: symbol, tx: number, ty: number, tz: number, qx: number, qy: number, qz: number, qw: number) {
    if (token !== TOKEN) {
      throw new TypeError('RigidTransform: use a static constructor such as RigidTransform.fromComponents(t, r), not new RigidTransform()');
    }
    this.#tx = tx;
    this.#ty = ty;
    this.#tz = tz;
    this.#qx = qx;
    this.#qy = qy;
    this.#qz = qz;
    this.#qw = qw;
  }

  static {
    make = (tx, ty, tz, qx, qy, qz, qw) => new RigidTransform(TOKEN, tx, ty, tz, qx, qy, qz, qw);
    store = (t, h, at) => {
      h[at] = t.#tx;
      h[at + 1] = t.#ty;
      h[at + 2] = t.#tz;
      h[at + 3] = t.#qx;
      h[at + 4] = t.#qy;
      h[at + 5] = t.#qz;
      h[at + 6] = t.#qw;
    };
  }

  // ---------------------------------------------------------------------------- constructors

  /** The identity transform (no rotation, no translation). */
  static identity(): RigidTransform {
    return make(0, 0, 0, 0, 0, 0, 1);
  }

  /**
   * The transform of a 4x4 homogeneous matrix `[[R, t], [0, 0, 0, 1]]`: 16 numbers (row-major
   * unless `columnMajor`) or 4 rows of 4. Checked: the last row `0 0 0 1` (to 1e-6 per entry)
   * and the rotation block as {@link Rotation.fromMatrix} checks it (`max |MᵀM − I| ≤ 1e-6`,
   * determinant +1).
   * @throws RangeError for NaN or infinite entries, a last row off `0 0 0 1` (the message
   * gives the deviation), a non-orthonormal or reflecting rotation block.
   */
  static fromMatrix(m: Numbers | ArrayLike<Numbers>, opts?: Matrix4Options): RigidTransform {
    const where = 'RigidTransform.fromMatrix';
    const o = options(where, opts, MATRIX4_OPTS);
    writeMatrix4(where, 'm', m);
    if (raw.rigid_from_matrix(o.columnMajor === true) !== 0) throw refused(where, `m = ${show(m)}`);
    return scratchTransform();
  }

  /**
   * The transform that rotates by `rotation`, then translates by `translation` (3 numbers):
   * `p ↦ R p + t` (scipy's `from_components`).
   * @throws TypeError if `rotation` is not a Rotation; RangeError for a NaN or infinite translation.
   */
  static fromComponents(translation: Numbers, rotation: Rotation): RigidTransform {
    return RigidTransform.#components('RigidTransform.fromComponents', translation, rotation);
  }

  /**
   * The pure translation by `translation` (3 numbers).
   * @throws RangeError for a NaN or infinite translation.
   */
  static fromTranslation(translation: Numbers): RigidTransform {
    return RigidTransform.#components('RigidTransform.fromTranslation', translation, Rotation.identity());
  }

  static #components(where: string, translation: unknown, r: unknown): RigidTransform {
    const t = numbers(where, 'translation', translation, 3);
    const [qx, qy, qz, qw] = rotation(where, 'rotation', r).asQuat();
    if (raw.rigid_from_components(t[0], t[1], t[2], qx, qy, qz, qw) !== 0) throw refused(where, `translation = ${show(t)}`);
    return scratchTransform();
  }

  /** The pure rotation `rotation` (no translation). */
  static fromRotation(r: Rotation): RigidTransform {
    const [qx, qy, qz, qw] = rotation('RigidTransform.fromRotation', 'rotation', r).asQuat();
    return make(0, 0, 0, qx, qy, qz, qw);
  }

  /**
   * The transform of exponential coordinates `[φx, φy, φz, ρx, ρy, ρz]` (scipy's
   * `from_exp_coords`): the rotation vector `φ` (any length; beyond π it winds around) and the
   * twist's translation part `ρ`, so `φ = 0` is the pure translation `ρ`, and `ρ` along `φ` a
   * screw along that axis. Exact near zero rotation (series).
   * @throws RangeError for NaN or infinite coordinates.
   */
  static fromExpCoords(e: Numbers): RigidTransform {
    const where = 'RigidTransform.fromExpCoords';
    numbers(where, 'e', e, 6);
    if (raw.rigid_from_exp_coords(e[0], e[1], e[2], e[3], e[4], e[5]) !== 0) throw refused(where, `e = ${show(e)}`);
    return scratchTransform();
  }

  /**
   * The transform of a dual quaternion (8 numbers: the real part, then the dual part, each
   * `[x, y, z, w]` unless `scalarFirst`), normalised as scipy's `from_dual_quat` (any non-zero
   * real part; the dual part made orthogonal to it).
   * @throws RangeError for NaN or infinite numbers or a zero real part.
   */
  static fromDualQuat(dq: Numbers, opts?: QuatOptions): RigidTransform {
    const where = 'RigidTransform.fromDualQuat';
    numbers(where, 'dq', dq, 8);
    const o = options(where, opts, SCALAR_FIRST_OPTS);
    const h = h64();
    for (let i = 0; i < 8; i++) h[IN + i] = dq[i];
    if (raw.rigid_from_dual_quat(o.scalarFirst === true) !== 0) throw refused(where, `dq = ${show(dq)}`);
    return scratchTransform();
  }

  /**
   * The transform of a pose `[x, y, z, qx, qy, qz, qw]` (ROS `geometry_msgs/Pose`: the
   * position, then the orientation) or, with `scalarFirst`, `[x, y, z, qw, qx, qy, qz]`. The
   * quaternion is normalised as by {@link Rotation.fromQuat}.
   * @throws RangeError for NaN or infinite numbers or a zero quaternion.
   */
  static fromPose(pose: Numbers, opts?: QuatOptions): RigidTransform {
    const where = 'RigidTransform.fromPose';
    numbers(where, 'pose', pose, 7);
    const o = options(where, opts, SCALAR_FIRST_OPTS);
    const p = pose;
    if (raw.rigid_from_pose(o.scalarFirst === true, p[0], p[1], p[2], p[3], p[4], p[5], p[6]) !== 0) {
      throw refused(where, `pose = ${show(pose)}`);
    }
    return scratchTransform();
  }

  /**
   * The transform of a glTF 2.0 node: its `translation`, `rotation` (`[x, y, z, w]`,
   * normalised) and `scale` (glTF's defaults for those left out), or its `matrix` (16
   * numbers, column-major, checked as {@link RigidTransform.fromMatrix}). A scale other than
   * 1 (to 1e-6) is refused: a rigid transform has none, and rot does not drop it silently.
   * @throws TypeError if `node` is not an object; RangeError for a scale other than 1, a node
   * with both `matrix` and TRS properties, NaN or infinite numbers, a zero quaternion.
   */
  static fromGltf(node: GltfNode): RigidTransform {
    const where = 'RigidTransform.fromGltf';
    if (typeof node !== 'object' || node === null || Array.isArray(node) || ArrayBuffer.isView(node)) {
      throw new TypeError(`${where}: node must be an object like { translation, rotation, scale } or { matrix }, got ${typeName(node)}`);
    }
    const { translation, rotation: q, scale, matrix } = node;
    if (matrix !== undefined) {
      if (translation !== undefined || q !== undefined || scale !== undefined) {
        throw new RangeError(`${where}: a glTF node has either matrix or translation/rotation/scale, not both`);
      }
      writeMatrix4(where, 'node.matrix', matrix);
      if (raw.rigid_from_matrix(true) !== 0) throw refused(where, `node.matrix = ${show(matrix)}`);
      return scratchTransform();
    }
    const t = translation === undefined ? [0, 0, 0] : numbers(where, 'node.translation', translation, 3);
    const r = q === undefined ? [0, 0, 0, 1] : numbers(where, 'node.rotation', q, 4);
    const s = scale === undefined ? [1, 1, 1] : numbers(where, 'node.scale', scale, 3);
    const h = h64();
    for (let i = 0; i < 3; i++) h[IN + i] = t[i];
    for (let i = 0; i < 4; i++) h[IN + 3 + i] = r[i];
    for (let i = 0; i < 3; i++) h[IN + 7 + i] = s[i];
    if (raw.rigid_from_gltf() !== 0) throw refused(where, `translation ${show(t)}, rotation ${show(r)}, scale ${show(s)}`);
    return scratchTransform();
  }

  // ----------------------------------------------------------------------------------- views

  /**
   * The 4x4 homogeneous matrix `[[R, t], [0, 0, 0, 1]]` as 16 numbers, row-major unless
   * `columnMajor` (WebGL's `uniformMatrix4fv`, three.js's `Matrix4.fromArray`). The last row is
   * exactly `0 0 0 1`. With `out` (an array or typed array of 16), fills and returns it.
   */
  asMatrix(opts?: Matrix4Options): Matrix4;
  asMatrix<T extends NumberArray>(opts: Matrix4Options | undefined, out: T): T;
  asMatrix(opts?: Matrix4Options, out?: NumberArray): Matrix4 | NumberArray {
    const where = 'RigidTransform.asMatrix';
    const o = options(where, opts, MATRIX4_OPTS);
    if (out !== undefined) checkOut(where, out, 16);
    raw.rigid_as_matrix(this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw, o.columnMajor === true);
    return out === undefined ? out16() : fill(out, 16);
  }

  /** The translation and the rotation (scipy's `as_components`): `p ↦ rotation.apply(p) + translation`. */
  asComponents(): RigidComponents {
    return { translation: this.translation, rotation: this.rotation };
  }

  /** The translation `t` (3 numbers): where the body's origin is. */
  get translation(): Vec3 {
    return [this.#tx, this.#ty, this.#tz];
  }

  /** The rotation `R`. */
  get rotation(): Rotation {
    return rotationOf(this.#qx, this.#qy, this.#qz, this.#qw);
  }

  /**
   * The exponential coordinates `[φx, φy, φz, ρx, ρy, ρz]` (scipy's `as_exp_coords`): the
   * rotation vector (`|φ| ≤ π`, the short way), then `ρ = V(φ)⁻¹ t`. The inverse of
   * {@link RigidTransform.fromExpCoords} for rotations under a half turn.
   */
  asExpCoords(): ExpCoords {
    raw.rigid_as_exp_coords(this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw);
    const h = h64();
    const o = OUT;
    return [h[o], h[o + 1], h[o + 2], h[o + 3], h[o + 4], h[o + 5]];
  }

  /**
   * The unit dual quaternion `q + ε ½ (t, 0) q` (scipy's `as_dual_quat` layout: the real part,
   * then the dual part, each `[x, y, z, w]` unless `scalarFirst`). The real part is the stored
   * quaternion (`asPose`'s); scipy may return the other sign (either is the same transform).
   */
  asDualQuat(opts?: QuatOptions): DualQuat {
    const o = options('RigidTransform.asDualQuat', opts, SCALAR_FIRST_OPTS);
    raw.rigid_as_dual_quat(this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw, o.scalarFirst === true);
    const h = h64();
    const at = OUT;
    return [h[at], h[at + 1], h[at + 2], h[at + 3], h[at + 4], h[at + 5], h[at + 6], h[at + 7]];
  }

  /** The pose `[x, y, z, qx, qy, qz, qw]` (ROS), or `[x, y, z, qw, qx, qy, qz]` with `scalarFirst`. */
  asPose(opts?: QuatOptions): Pose {
    const o = options('RigidTransform.asPose', opts, SCALAR_FIRST_OPTS);
    if (o.scalarFirst === true) return [this.#tx, this.#ty, this.#tz, this.#qw, this.#qx, this.#qy, this.#qz];
    return [this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw];
  }

  /** The glTF 2.0 node properties: `translation`, `rotation` (`[x, y, z, w]`) and `scale` (`[1, 1, 1]`). */
  asGltf(): GltfTrs {
    return { translation: [this.#tx, this.#ty, this.#tz], rotation: [this.#qx, this.#qy, this.#qz, this.#qw], scale: [1, 1, 1] };
  }

  // ------------------------------------------------------------------------------ operations

  /**
   * Applies the transform to points: `R p + t` (with `inverse`, `Rᵀ (p − t)`; scipy's
   * `apply`). A plain array of 3 numbers gives a new array of 3 (or fills `out`, an array of
   * 3); a `Float32Array` or `Float64Array` of `3n` numbers (many points) a new typed array of
   * the same type (or fills `out`), through {@link applyTransforms}.
   * @throws RangeError for NaN or infinite components or a length that is not 3 (or a
   * multiple of 3).
   */
  apply<T extends Floats>(points: T, opts?: ApplyOptions, out?: T): T;
  apply<T extends Floats>(points: T, out: T): T;
  apply(points: Numbers, opts?: ApplyOptions): Vec3;
  apply(points: Numbers, opts: ApplyOptions | undefined, out: number[]): number[];
  apply(points: Numbers, out: number[]): number[];
  apply(points: Numbers, optsOrOut?: unknown, maybeOut?: unknown): Vec3 | NumberArray {
    return this.#apply('RigidTransform.apply', false, points, optsOrOut, maybeOut);
  }

  /**
   * Applies the transform to directions (displacements, normals of a rigid body): the rotation
   * only, `R v` (with `inverse`, `Rᵀ v`); a translation does not move a direction. Takes and
   * returns what {@link RigidTransform.apply} does.
   * @throws as {@link RigidTransform.apply}.
   */
  applyDirections<T extends Floats>(vectors: T, opts?: ApplyOptions, out?: T): T;
  applyDirections<T extends Floats>(vectors: T, out: T): T;
  applyDirections(vectors: Numbers, opts?: ApplyOptions): Vec3;
  applyDirections(vectors: Numbers, opts: ApplyOptions | undefined, out: number[]): number[];
  applyDirections(vectors: Numbers, out: number[]): number[];
  applyDirections(vectors: Numbers, optsOrOut?: unknown, maybeOut?: unknown): Vec3 | NumberArray {
    return this.#apply('RigidTransform.applyDirections', true, vectors, optsOrOut, maybeOut);
  }

  #apply(where: string, directions: boolean, v: Numbers, optsOrOut: unknown, maybeOut: unknown): Vec3 | NumberArray {
    const [opts, out] = optsOut(optsOrOut, maybeOut);
    const o = options(where, opts, APPLY_OPTS);
    const name = directions ? 'vectors' : 'points';
    if (v instanceof Float64Array || v instanceof Float32Array) {
      const pose = v instanceof Float32Array ? new Float32Array(7) : new Float64Array(7);
      store(this, pose, 0);
      if (out !== undefined && !(out instanceof v.constructor)) {
        throw new TypeError(`${where}: out must be a ${v.constructor.name} like ${name}, got ${typeName(out)}`);
      }
      try {
        return applyTransforms(pose, v, { inverse: o.inverse === true, directions }, out as typeof v | undefined);
      } catch (e) {
        // The batch function's messages, under this call's name.
        if (e instanceof RangeError) throw new RangeError(e.message.replace(/^applyTransforms: points/, `${where}: ${name}`).replace(/^applyTransforms/, where));
        if (e instanceof TypeError) throw new TypeError(e.message.replace(/^applyTransforms: points/, `${where}: ${name}`).replace(/^applyTransforms/, where));
        throw e;
      }
    }
    numbers(where, name, v, 3);
    if (out !== undefined) checkOut(where, out, 3);
    if (raw.rigid_apply(this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw, v[0], v[1], v[2], o.inverse === true, directions) !== 0) {
      throw refused(where, `${name} = ${show(v)}`);
    }
    return out === undefined ? out3() : fill(out as NumberArray, 3);
  }

  /**
   * The composition `this ∘ other`: applies `other` first, then `this` (scipy's `a * b`, the
   * product of the matrices).
   */
  mul(other: RigidTransform): RigidTransform {
    const b = transform('RigidTransform.mul', 'other', other);
    raw.rigid_mul(this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw, b.#tx, b.#ty, b.#tz, b.#qx, b.#qy, b.#qz, b.#qw);
    return scratchTransform();
  }

  /** The inverse transform `(R⁻¹, −R⁻¹ t)`: `t.inv().mul(t)` is the identity. */
  inv(): RigidTransform {
    raw.rigid_inverse(this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw);
    return scratchTransform();
  }

  /**
   * `this` raised to the power `p` (scipy's `**`): the screw motion taken `p` times as far
   * along the same screw, `exp(p · log(this))`. `p = 0` gives the identity, `1` `this`, `−1`
   * the inverse exactly; `0.5` is the square root.
   * @throws RangeError for a non-finite `p` (or one so large that the translation overflows).
   */
  pow(p: number): RigidTransform {
    const where = 'RigidTransform.pow';
    number(where, 'p', p);
    if (raw.rigid_pow(this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw, p) !== 0) throw refused(where, `p = ${p}`);
    return scratchTransform();
  }

  /**
   * True if `other` is the same motion to within `rotationTolerance` radians (the angle
   * between the rotations; `q` and `−q` are equal) and `translationTolerance` in the distance
   * between the translations (defaults 1e-8 each).
   * @throws RangeError for a negative or NaN tolerance.
   */
  equals(other: RigidTransform, rotationTolerance = 1e-8, translationTolerance = 1e-8): boolean {
    const where = 'RigidTransform.equals';
    const b = transform(where, 'other', other);
    number(where, 'rotationTolerance', rotationTolerance);
    number(where, 'translationTolerance', translationTolerance);
    if (!(rotationTolerance >= 0)) throw new RangeError(`${where}: rotationTolerance must be >= 0, got ${rotationTolerance}`);
    if (!(translationTolerance >= 0)) throw new RangeError(`${where}: translationTolerance must be >= 0, got ${translationTolerance}`);
    return raw.rigid_approx_eq(
      this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw,
      b.#tx, b.#ty, b.#tz, b.#qx, b.#qy, b.#qz, b.#qw,
      rotationTolerance, translationTolerance,
    );
  }

  /**
   * This pose in other frames: `{ world: [fromWorld, toWorld], body: [fromBody, toBody] }`
   * for a pose (body coordinates to world coordinates: `R′ = C_w R C_bᵀ`, `t′ = C_w t`),
   * `{ frames: [from, to] }` for a motion within one space (`C T Cᵀ`: `C R Cᵀ`, `C t`). The
   * translation is permuted and sign-flipped exactly; the rotation as
   * {@link Rotation.reexpress}.
   * @throws TypeError for a malformed `change` or a frame that is not a string; RangeError for
   * an unknown frame or world and body changes of different handedness.
   * @example
   * // a ROS pose (FLU body in ENU world) in Unity's axes
   * unity = ros.reexpress({ world: ['ENU', 'Unity'], body: ['FLU', 'Unity'] });
   */
  reexpress(change: Reexpression): RigidTransform {
    const where = 'RigidTransform.reexpress';
    const f = reexpression(where, 'change', '', change);
    const [fw, fb, tw, tb] = f.codes;
    if (raw.rigid_reexpress(this.#tx, this.#ty, this.#tz, this.#qx, this.#qy, this.#qz, this.#qw, fw, fb, tw, tb) !== 0) throw refused(where, f.text);
    return scratchTransform();
  }

  // ---------------------------------------------------------------------------- interpolation

  /**
   * Screw linear interpolation (ScLERP) from `a` (`t = 0`) to `b` (`t = 1`, exactly) along
   * the constant twist between them, `a · exp(t · log(a⁻¹ b))`: a rotation about one fixed axis
   * at constant speed with a constant speed along it (every point of the body on a helix), the
   * relative rotation the short way. Extrapolates outside `[0, 1]`.
   * @throws RangeError for a non-finite `t` (or a translation that overflows).
   */
  static sclerp(a: RigidTransform, b: RigidTransform, t: number): RigidTransform {
    return RigidTransform.#between('RigidTransform.sclerp', 0, a, b, t);
  }

  /**
   * The decoupled interpolation from `a` to `b`: the rotation by {@link Rotation.slerp}, the
   * translation along the straight line, each at constant speed. The rotations are those of
   * {@link RigidTransform.sclerp}; the body's origin moves on a line instead of a helix.
   * @throws RangeError for a non-finite `t` (or a translation that overflows).
   */
  static interpolateDecoupled(a: RigidTransform, b: RigidTransform, t: number): RigidTransform {
    return RigidTransform.#between('RigidTransform.interpolateDecoupled', 1, a, b, t);
  }

  static #between(where: string, kind: number, a: unknown, b: unknown, t: unknown): RigidTransform {
    const p = transform(where, 'a', a);
    const q = transform(where, 'b', b);
    number(where, 't', t);
    const s = raw.rigid_interpolate(kind, p.#tx, p.#ty, p.#tz, p.#qx, p.#qy, p.#qz, p.#qw, q.#tx, q.#ty, q.#tz, q.#qx, q.#qy, q.#qz, q.#qw, t as number);
    if (s !== 0) throw refused(where, `t = ${t}`);
    return scratchTransform();
  }

  /**
   * The (weighted) mean of transforms, as scipy's `RigidTransform.mean`: the chordal mean of
   * the rotations ({@link Rotation.mean}) and the (weighted) mean of the translations.
   * @throws RangeError for no transforms, a weight count that differs, negative, NaN or all-zero weights.
   */
  static mean(transforms: readonly RigidTransform[], weights?: Numbers): RigidTransform {
    const where = 'RigidTransform.mean';
    if (!Array.isArray(transforms)) throw new TypeError(`${where}: transforms must be an array of RigidTransform, got ${typeName(transforms)}`);
    const n = transforms.length;
    for (let i = 0; i < n; i++) transform(where, `transforms[${i}]`, transforms[i]);
    if (weights !== undefined) numbers(where, 'weights', weights, n);
    const ptr = raw.buffer_f64(0, 7 * n);
    if (ptr === 0) throw refused(where, 'transforms');
    const h = h64();
    for (let i = 0; i < n; i++) store(transforms[i], h, ptr / 8 + 7 * i);
    if (weights !== undefined) writeNumbers(where, 'weights', weights, 1);
    if (raw.rigid_mean(n, weights !== undefined) !== 0) throw refused(where, `${n} transforms`);
    return scratchTransform();
  }

  /** `RigidTransform(pose-xyzw: [x, y, z, qx, qy, qz, qw])`. */
  toString(): string {
    return `RigidTransform(pose-xyzw: [${this.#tx}, ${this.#ty}, ${this.#tz}, ${this.#qx}, ${this.#qy}, ${this.#qz}, ${this.#qw}])`;
  }

  /** `{ translation: [x, y, z], rotation: [qx, qy, qz, qw] }` (what `JSON.stringify` writes). */
  toJSON(): { translation: Vec3; rotation: Quat } {
    return { translation: [this.#tx, this.#ty, this.#tz], rotation: [this.#qx, this.#qy, this.#qz, this.#qw] };
  }

  /** How Node's `console.log` shows a transform. */
  [Symbol.for('nodejs.util.inspect.custom')](): string {
    return this.toString();
  }
}

/**
 * Applies rigid transforms to points: `transforms` holds ROS poses (7 numbers each,
 * `[x, y, z, qx, qy, qz, qw]`, or `[x, y, z, qw, qx, qy, qz]` with `scalarFirst`; quaternions
 * normalised as by {@link Rotation.fromQuat}), `points` 3 numbers each; either may hold a single
 * element, used for all. Element `i` is `R p + t` of transform `i` and point `i`; with
 * `directions`, `R v` (no translation); with `inverse`, the inverse transform's. A
 * `Float32Array` runs rot-core's f32 code, a `Float64Array` its f64 code (the object API's
 * results bit for bit); one precision per call.
 * @throws TypeError for arrays that are not Float32Array/Float64Array/WasmArray or of mixed
 * precision, or unknown options; RangeError for lengths that do not fit, NaN or infinite
 * numbers, zero quaternions.
 */
export function applyTransforms<T extends Floats>(transforms: BatchArray<T>, points: BatchArray<T>, opts?: ApplyTransformsOptions, out?: BatchArray<T>): T;
export function applyTransforms<T extends Floats>(transforms: BatchArray<T>, points: BatchArray<T>, out?: BatchArray<T>): T;
export function applyTransforms<T extends Floats>(transforms: BatchArray<T>, points: BatchArray<T>, optsOrOut?: unknown, maybeOut?: BatchArray<T>): T {
  const where = 'applyTransforms';
  const args = [['transforms', transforms, 7, 'poses'], ['points', points, 3, 'points']] as const;
  const { data: [tv, pv], o, out } = checked(where, args, optsOrOut, maybeOut, APPLY_TRANSFORMS_OPTS);
  const nt = tv.length / 7;
  const np = pv.length / 3;
  const n = Math.max(nt, np);
  if ((nt !== 1 && nt !== n) || (np !== 1 && np !== n)) {
    throw new RangeError(`${where}: transforms and points must each hold one element or as many as the other: got ${nt} transforms and ${np} points`);
  }
  const inputs: Input[] = [
    { name: 'transforms', data: tv, arg: transforms, stride: 7, count: nt },
    { name: 'points', data: pv, arg: points, stride: 3, count: np },
  ];
  return runBatch(where, ctorOf(tv as T), inputs, 3, n, out, (d, bn, ct, cp) =>
    raw.apply_transforms(d, bn, ct, cp, o.inverse === true, o.directions === true, o.scalarFirst === true));
}
