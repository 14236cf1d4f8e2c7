// WasmArray: numbers kept in wasm memory, which the batch functions read and write in place.
import * as raw from '#glue';
import { refused } from './errors.js';
import { wasmMemory } from './memory.js';
import type { Floats } from './types.js';

const TOKEN = Symbol('rot-wasm');

/** What a batch function reads or fills: a typed array, or a {@link WasmArray} (no copy). */
export type BatchArray<T extends Floats> = T | WasmArray<T>;

/** The lend/return operation of a WasmArray (set in its static block). */
export let swapInto: (w: WasmArray, slot: number) => boolean;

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
    const ctor = this.#f64 ? Float64Array : Float32Array;
    return new ctor(wasmMemory().buffer, this.#raw.ptr(), this.length) as T;
  }

  /** Frees the wasm memory now (the WasmArray must not be used afterwards). */
  free(): void {
    this.#raw.free();
  }

  static {
    swapInto = (w, slot) => w.#raw.swap(slot);
  }
}
