// Typed arrays of whole series in and out of the wasm side's batch slots, for the functions over
// time (gyro recordings, Euler series, spline and glTF sampling): each array copied into a slot
// of its precision, the result copied out of slot 3.
import * as raw from '#glue';
import { outArrayFor } from './checks.js';
import { refused, typeName } from './errors.js';
import { h32, h64 } from './memory.js';
import type { Floats } from './types.js';

/** Times per block of the sampling functions (the wasm side's buffers stay this small). */
export const BLOCK = 4096;

/** A `Float32Array` or `Float64Array` of `stride` numbers per element, checked. */
export function series(where: string, name: string, v: unknown, stride: number, what: string): Floats {
  if (!(v instanceof Float32Array || v instanceof Float64Array)) {
    throw new TypeError(`${where}: ${name} must be a Float32Array (f32 path) or Float64Array (f64 path) of ${what}, got ${typeName(v)}`);
  }
  if (v.length % stride !== 0) {
    throw new RangeError(`${where}: ${name} must hold ${stride} numbers per ${what.replace(/s$/, '')}, got length ${v.length} (not a multiple of ${stride})`);
  }
  return v;
}

/** Copies `v` into batch slot `slot` of precision `f32` (its numbers rounded if need be). */
export function putSlot(where: string, name: string, v: ArrayLike<number>, slot: number, f32: boolean): void {
  const ptr = f32 ? raw.buffer_f32(slot, v.length) : raw.buffer_f64(slot, v.length);
  if (ptr === 0) throw refused(where, `${name} of length ${v.length}`);
  if (f32) h32().set(v, ptr / 4);
  else h64().set(v, ptr / 8);
}

/** The first `len` numbers of slot 3 of precision `f32` copied into `out` (checked, or new). */
export function takeSlot<T extends Floats>(where: string, ctor: { new (n: number): T; name: string }, len: number, out: unknown, f32: boolean): T {
  const result = outArrayFor(where, out, ctor, len, 'out');
  const ptr = f32 ? raw.buffer_f32(3, len) : raw.buffer_f64(3, len);
  if (ptr === 0) throw refused(where, `out of length ${len}`);
  if (f32) result.set(h32().subarray(ptr / 4, ptr / 4 + len));
  else result.set(h64().subarray(ptr / 8, ptr / 8 + len));
  return result;
}

/** The constructor of a typed array of the series functions. */
export function floatsCtor<T extends Floats>(v: T): { new (n: number): T; name: string } {
  return v.constructor as { new (n: number): T; name: string };
}
