// The batch functions over typed arrays (Float32Array → rot-core's f32 code, Float64Array →
// f64): each names its arguments, their layout and its kernel; batch-run.ts does the rest.
import * as raw from '#glue';
import { type Arg, checked, ctorOf, floats, type FloatsCtor, oneInput, quatInput, runBatch, sameType } from './batch-run.js';
import { BATCH_EULER_OPTS, BATCH_MATRIX_OPTS, convention, QUAT_OPTS } from './checks.js';
import type { DegreesOptions, Floats, MatrixOptions, QuatOptions } from './types.js';
import type { BatchArray } from './wasm-array.js';

/** Options of {@link quatsFromEuler} and {@link quatsToEuler}. */
export interface BatchEulerOptions extends DegreesOptions, QuatOptions {}
/** Options of {@link quatsToMatrices} and {@link matricesToQuats}. */
export interface BatchMatrixOptions extends MatrixOptions, QuatOptions {}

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
  const { data: [av, bv], o, out } = checked(where, [['a', a, 4, 'quaternions'], ['b', b, 4, 'quaternions']], optsOrOut, maybeOut, QUAT_OPTS);
  const n = Math.max(av.length, bv.length) / 4;
  const inputs = [quatInput(where, 'a', av, a, n, 'element'), quatInput(where, 'b', bv, b, n, 'element')];
  return runBatch(where, ctorOf(av as T), inputs, 4, n, out, (d, bn, ca, cb) => raw.mul_quats(d, bn, ca, cb, o.scalarFirst === true));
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
  const args: Arg[] = [['quats', quats, 4, 'quaternions'], ['vectors', vectors, 3, 'vectors']];
  const { data: [qv, vv], o, out } = checked(where, args, optsOrOut, maybeOut, QUAT_OPTS);
  const n = vv.length / 3;
  const inputs = [quatInput(where, 'quats', qv, quats, n, 'vector'), { name: 'vectors', data: vv, arg: vectors, stride: 3, count: n }];
  return runBatch(where, ctorOf(qv as T), inputs, 3, n, out, (d, bn, cq) => raw.rotate_vectors(d, bn, cq, o.scalarFirst === true));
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
  const { data: [av, bv], o, out } = checked(where, [['a', a, 4, 'quaternions'], ['b', b, 4, 'quaternions']], optsOrOut, maybeOut, QUAT_OPTS);
  const ctor = ctorOf(av as T);
  let n = Math.max(av.length, bv.length) / 4;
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
  const inputs = [quatInput(where, 'a', av, a, n, 'element'), quatInput(where, 'b', bv, b, n, 'element')];
  if (tv !== undefined) inputs.push({ name: 't', data: tv, arg: t, stride: 1, count: nt });
  return runBatch(where, ctor, inputs, 4, n, out, (d, bn, ca, cb, ct) => raw.slerp_quats(d, bn, ca, cb, ct, ts, o.scalarFirst === true));
}
