// How a batch function runs, the same for all: its arguments checked, its typed arrays put into
// the wasm side's batch slots (copied, block by block, or lent when they are WasmArrays), the
// kernel called, the result taken out, and a refusal turned into a RangeError that names the
// element.
import * as raw from '#glue';
import { type Known, options } from './checks.js';
import { refused, show, typeName } from './errors.js';
import { h32, h64 } from './memory.js';
import type { Floats } from './types.js';
import { type BatchArray, swapInto, WasmArray } from './wasm-array.js';

/** A typed array constructor of the batch functions. */
export type FloatsCtor = Float32ArrayConstructor | Float64ArrayConstructor;

/** The typed array of a batch argument, checked: `stride` numbers per element. */
export function floats(where: string, name: string, v: unknown, stride: number, what: string): Floats {
  const a = v instanceof WasmArray ? v.array : v;
  if (!(a instanceof Float32Array || a instanceof Float64Array)) {
    throw new TypeError(`${where}: ${name} must be a Float32Array (f32 path), Float64Array (f64 path) or WasmArray of ${what}, got ${typeName(v)}`);
  }
  if (a.length % stride !== 0) {
    throw new RangeError(`${where}: ${name} must hold ${stride} numbers per ${what.replace(/s$/, '')}, got length ${a.length} (not a multiple of ${stride})`);
  }
  return a;
}

/** Checks that `v` has the precision of the first input. */
export function sameType(where: string, name: string, v: Floats, ctor: FloatsCtor): void {
  if (!(v instanceof ctor)) {
    throw new TypeError(`${where}: ${name} must be a ${ctor.name} like the first input (one precision per call), got ${typeName(v)}`);
  }
}

/** The trailing `(opts?, out?)` of a batch call; `opts` may be left out. */
function optsOut(a: unknown, b: unknown): [unknown, unknown] {
  if (a instanceof Float32Array || a instanceof Float64Array || a instanceof WasmArray) return [undefined, a];
  return [a, b];
}

/** One input of a batch call. */
export interface Input {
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
 * wasm side's blocks, `BLOCK` in src/batch/run.rs).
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
export function runBatch<T extends Floats>(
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

/** The typed array constructor of `v`. */
export function ctorOf<T extends Floats>(v: T): { new (n: number): T; name: string } {
  return v.constructor as unknown as { new (n: number): T; name: string };
}

/** A typed-array argument of a batch function: its name, its value, numbers per element, what they are. */
export type Arg = readonly [name: string, value: unknown, stride: number, what: string];

/**
 * The arguments of a batch call, checked in order: the typed arrays of `args` (one precision,
 * the first's), then the trailing `(opts?, out?)` (`opts` may be left out) against the options
 * `known`.
 */
export function checked(
  where: string,
  args: readonly Arg[],
  optsOrOut: unknown,
  maybeOut: unknown,
  known: Known,
): { data: Floats[]; o: Record<string, unknown>; out: unknown } {
  const data: Floats[] = [];
  for (const [name, value, stride, what] of args) {
    const v = floats(where, name, value, stride, what);
    if (data.length > 0) sameType(where, name, v, ctorOf(data[0]) as unknown as FloatsCtor);
    data.push(v);
  }
  const [opts, out] = optsOut(optsOrOut, maybeOut);
  return { data, o: options(where, opts, known), out };
}

/** A quaternion input that holds one quaternion for all or one per `other` (`n` of them). */
export function quatInput(where: string, name: string, data: Floats, arg: unknown, n: number, other: string): Input {
  return { name, data, arg, stride: 4, count: quatCount(where, name, data, n, other) };
}

/** A batch function of one input array (`stride` numbers per element) and the options `known`. */
export function oneInput<T extends Floats>(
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
  const { data: [data], o, out } = checked(where, [[name, arg, stride, what]], optsOrOut, maybeOut, known);
  const n = data.length / stride;
  return runBatch(where, ctorOf(data as T), [{ name, data, arg, stride, count: n }], outStride, n, out, (d, bn) => kernel(d, bn, conv, o));
}
