// glTF 2.0 rotation samplers on the typed arrays a glTF loader hands over (key times, and the
// output accessor's data as float or normalized signed integers), evaluated by rot-core.
import * as raw from '#glue';
import { outArrayFor } from './checks.js';
import { refused, typeName } from './errors.js';
import { wasmMemory } from './memory.js';
import { BLOCK, putSlot, takeSlot } from './series.js';

/** A glTF sampler's `interpolation` (the specification's default is `'LINEAR'`). */
export type GltfInterpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';
/** A rotation output accessor's data: float, or normalized signed byte or short. */
export type GltfRotationOutput = Float32Array | Int16Array | Int8Array;

const MODES = ['STEP', 'LINEAR', 'CUBICSPLINE'];

/**
 * Evaluates a glTF 2.0 rotation animation sampler exactly as the specification (§3.11,
 * Appendix C) defines it, at the time `t` or at each time of a `Float32Array`: quaternions
 * `[x, y, z, w]` (4 per time) in a new `Float32Array` (or `out`).
 *
 * `times` is the input accessor (seconds, strictly increasing); `output` the output accessor
 * as stored, `[x, y, z, w]` per key (`CUBICSPLINE`: in-tangent, value, out-tangent per key),
 * float or normalized `Int16Array`/`Int8Array` (decoded as the specification says,
 * `max(c / 32767, −1)`, `max(c / 127, −1)`). `STEP` holds the previous key, `LINEAR` is the
 * specification's slerp (the short way), `CUBICSPLINE` the Hermite cubic of the four components
 * with tangents scaled by the key interval, normalised at the end. Before the first key and
 * after the last the end keys are held. Computed in f32, as glTF stores its data.
 * @throws TypeError for arrays of other types; RangeError for an unknown interpolation, no keys
 * (`CUBICSPLINE`: fewer than two), an output length that does not fit, times that are not
 * finite and strictly increasing, non-finite or zero keys, a NaN `t`, or a `CUBICSPLINE` cubic
 * through the zero quaternion.
 */
export function sampleGltfRotation(
  interpolation: GltfInterpolation | undefined,
  times: Float32Array,
  output: GltfRotationOutput,
  t: number | Float32Array,
  out?: Float32Array,
): Float32Array {
  const where = 'sampleGltfRotation';
  const mode = MODES.indexOf(interpolation ?? 'LINEAR');
  if (mode < 0) {
    if (typeof interpolation !== 'string') throw new TypeError(`${where}: interpolation must be 'STEP', 'LINEAR' or 'CUBICSPLINE', got ${typeName(interpolation)}`);
    throw new RangeError(`${where}: interpolation must be 'STEP', 'LINEAR' or 'CUBICSPLINE', got ${JSON.stringify(interpolation)}`);
  }
  if (!(times instanceof Float32Array)) throw new TypeError(`${where}: times must be a Float32Array (the input accessor), got ${typeName(times)}`);
  const kind = output instanceof Float32Array ? 0 : output instanceof Int8Array ? 1 : output instanceof Int16Array ? 2 : -1;
  if (kind < 0) throw new TypeError(`${where}: output must be a Float32Array, Int16Array or Int8Array (normalized), got ${typeName(output)}`);
  let ts: ArrayLike<number>;
  if (typeof t === 'number') {
    ts = [t];
  } else if (t instanceof Float32Array) {
    ts = t;
  } else {
    throw new TypeError(`${where}: t must be a number or a Float32Array of times, got ${typeName(t)}`);
  }
  const m = ts.length;
  const result = outArrayFor(where, out, Float32Array, 4 * m, 'out');
  // Block by block, so that wasm memory stays small for long arrays of times.
  for (let at = 0; at < m || at === 0; at += BLOCK) {
    const b = Math.min(BLOCK, m - at);
    putSlot(where, 'times', times, 0, true);
    putSlot(where, 't', t instanceof Float32Array ? t.subarray(at, at + b) : ts, 2, true);
    if (kind === 0) {
      putSlot(where, 'output', output, 1, true);
    } else {
      const ptr = raw.gltf_ints(kind, output.length);
      if (ptr === 0) throw refused(where, `output of length ${output.length}`);
      const view = kind === 1 ? new Int8Array(wasmMemory().buffer, ptr, output.length) : new Int16Array(wasmMemory().buffer, ptr, output.length);
      view.set(output);
    }
    if (raw.sample_gltf(mode, times.length, kind, output.length, b) !== 0) {
      const i = raw.error_index();
      throw refused(where, i >= 0 ? (m > 1 ? `t[${at + i}] = ${ts[at + i]}` : `t = ${ts[i]}`) : `${MODES[mode]} sampler of ${times.length} keys`);
    }
    result.set(takeSlot(where, Float32Array, 4 * b, undefined, true), 4 * at);
    if (m === 0) break;
  }
  return result;
}
