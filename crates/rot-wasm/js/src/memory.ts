// Views of wasm memory, re-created when it grows (which detaches the old ones): the scratch
// area, through which the object API's numbers travel (`OUT`: its results, `IN`: inputs of more
// than a few numbers), and the batch buffers.
import * as raw from '#glue';
import { refused, typeName } from './errors.js';
import type { Matrix3, Matrix4, NumberArray, Numbers, Quat, Vec3 } from './types.js';

let memory: WebAssembly.Memory | undefined;
let heap64 = new Float64Array(0);
let heap32 = new Float32Array(0);
/** Index in `heap64` of the scratch output area. */
export let OUT = 0;
/** Index in `heap64` of the scratch input area. */
export let IN = 0;

/** The module's `WebAssembly.Memory`. */
export function wasmMemory(): WebAssembly.Memory {
  memory ??= raw.module_memory() as WebAssembly.Memory;
  return memory;
}

/** All of wasm memory as f64 numbers. */
export function h64(): Float64Array {
  if (heap64.length === 0) {
    heap64 = new Float64Array(wasmMemory().buffer);
    OUT = raw.scratch_ptr() / 8;
    IN = raw.scratch_in_ptr() / 8;
  }
  return heap64;
}

/** All of wasm memory as f32 numbers. */
export function h32(): Float32Array {
  if (heap32.length === 0) heap32 = new Float32Array(wasmMemory().buffer);
  return heap32;
}

/** Checks an `out` argument of a view: an array or typed array of `n` numbers. */
export function checkOut(where: string, out: unknown, n: number): void {
  if (!((Array.isArray(out) || out instanceof Float64Array || out instanceof Float32Array) && out.length === n)) {
    throw outError(where, out, n);
  }
}

/** The error for an `out` that {@link checkOut} refused (apart, so that checkOut stays small). */
function outError(where: string, out: unknown, n: number): Error {
  if (!(Array.isArray(out) || out instanceof Float64Array || out instanceof Float32Array)) {
    return new TypeError(`${where}: out must be an array, Float32Array or Float64Array of ${n} numbers, got ${typeName(out)}`);
  }
  return new RangeError(`${where}: out must have length ${n}, got ${out.length}`);
}

/**
 * Copies the first `n` (3, 4, 9 or 16) numbers of the scratch output into a checked `out`,
 * unrolled (V8 does not unroll such a loop).
 */
export function fill<T extends NumberArray>(out: T, n: 3 | 4 | 9 | 16): T {
  const h = h64();
  const o = OUT;
  out[0] = h[o];
  out[1] = h[o + 1];
  out[2] = h[o + 2];
  if (n === 3) return out;
  out[3] = h[o + 3];
  if (n === 4) return out;
  out[4] = h[o + 4];
  out[5] = h[o + 5];
  out[6] = h[o + 6];
  out[7] = h[o + 7];
  out[8] = h[o + 8];
  if (n === 9) return out;
  out[9] = h[o + 9];
  out[10] = h[o + 10];
  out[11] = h[o + 11];
  out[12] = h[o + 12];
  out[13] = h[o + 13];
  out[14] = h[o + 14];
  out[15] = h[o + 15];
  return out;
}

/** The first 3 numbers of the scratch output, as a new array. */
export function out3(): Vec3 {
  const h = h64();
  const o = OUT;
  return [h[o], h[o + 1], h[o + 2]];
}

/** The first 4 numbers of the scratch output, as a new array. */
export function out4(): Quat {
  const h = h64();
  const o = OUT;
  return [h[o], h[o + 1], h[o + 2], h[o + 3]];
}

/** The first 9 numbers of the scratch output, as a new array. */
export function out9(): Matrix3 {
  const h = h64();
  const o = OUT;
  return [h[o], h[o + 1], h[o + 2], h[o + 3], h[o + 4], h[o + 5], h[o + 6], h[o + 7], h[o + 8]];
}

/** The first 16 numbers of the scratch output, as a new array. */
export function out16(): Matrix4 {
  const h = h64();
  const o = OUT;
  return [
    h[o], h[o + 1], h[o + 2], h[o + 3], h[o + 4], h[o + 5], h[o + 6], h[o + 7],
    h[o + 8], h[o + 9], h[o + 10], h[o + 11], h[o + 12], h[o + 13], h[o + 14], h[o + 15],
  ];
}

/** Writes numbers to f64 buffer `slot`. */
export function writeNumbers(where: string, name: string, v: Numbers, slot: number): void {
  const ptr = raw.buffer_f64(slot, v.length);
  if (ptr === 0) throw refused(where, name);
  h64().set(v, ptr / 8);
}
