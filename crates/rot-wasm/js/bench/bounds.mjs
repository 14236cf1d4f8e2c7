// What bounds the typed-array batch rows (not a test): the time of the copies alone that a
// batch call on typed arrays must make (JS memory → wasm memory and back, block by block, as
// `runBatch` in js/src/batch-run.ts does), next to three.js's time for the same work and the
// time a target ratio allows. A typed array outside wasm memory cannot be read by wasm code, so these
// copies are part of every such call, whatever the kernel.
//
//   node crates/rot-wasm/js/bench/bounds.mjs        (after `bash scripts/wasm.sh build`)
import * as THREE from 'three';
import * as rot from '../../pkg/dist/rot-wasm.mjs';
import { PASSES, SAMPLE_MS, timeAll } from './timing.mjs';

const N = 100000;
const BLOCK = 2048; // as in js/src/batch-run.ts and src/batch/run.rs
const rad = new Float32Array(3 * N).map((_, i) => Math.sin(i) * 3);
const qa = rot.quatsFromEuler('ZYX', rad);
const qb = rot.quatsFromEuler('ZYX', rad.slice().reverse());
const out4 = new Float32Array(4 * N);
const out9 = new Float32Array(9 * N);
const out16 = new Float32Array(16 * N);
// One-block buffers in wasm memory, like the batch slots.
const slot = [4, 4, 4, 9].map((k) => rot.WasmArray.f32(k * BLOCK));
// The same data in wasm memory (no copies: checks and kernel only).
const inWasm = (src) => {
  const w = rot.WasmArray.f32(src.length);
  w.array.set(src);
  return w;
};
const [wa, wb, w4, w9] = [inWasm(qa), inWasm(qb), rot.WasmArray.f32(4 * N), rot.WasmArray.f32(9 * N)];

/** Copies `ins` (k numbers per element) in and `out` (k numbers) out, block by block. */
function copies(ins, out, kout) {
  return () => {
    const views = slot.map((w) => w.array);
    for (let f = 0; f < N; f += BLOCK) {
      const e = Math.min(N, f + BLOCK);
      for (let i = 0; i < ins.length; i++) views[i].set(ins[i].subarray(4 * f, 4 * e));
      out.set(views[3].subarray(0, kout * (e - f)), kout * f);
    }
  };
}

const tq = new THREE.Quaternion();
const m4 = new THREE.Matrix4();
const t = timeAll(
  {
    productCopies: copies([qa, qb], out4, 4),
    product: () => rot.mulQuats(qa, qb, out4),
    productWasm: () => rot.mulQuats(wa, wb, w4),
    productThree: () => {
      for (let i = 0; i < N; i++) THREE.Quaternion.multiplyQuaternionsFlat(out4, 4 * i, qa, 4 * i, qb, 4 * i);
    },
    matrixCopies: copies([qa], out9, 9),
    matrix: () => rot.quatsToMatrices(qa, { columnMajor: true }, out9),
    matrixWasm: () => rot.quatsToMatrices(wa, { columnMajor: true }, w9),
    matrixThree: () => {
      for (let i = 0; i < N; i++) {
        tq.fromArray(qa, 4 * i);
        m4.makeRotationFromQuaternion(tq);
        m4.toArray(out16, 16 * i);
      }
    },
  },
  N,
);
const f = (x) => x.toFixed(2);
console.log(`Node ${process.version}, N = ${N}, ns per element (median of ${PASSES} samples ≥ ${SAMPLE_MS} ms)\n`);
console.log('| row | copies alone (in + out) | rot-wasm, WasmArrays (checks + kernel) | rot-wasm, typed arrays (copies + checks + kernel) | three.js 0.187 | time the target allows |');
console.log('|---|---:|---:|---:|---:|---:|');
console.log(`| quaternion product (32 B in, 16 B out) | ${f(t.productCopies)} | ${f(t.productWasm)} | ${f(t.product)} | ${f(t.productThree)} | ${f(t.productThree / 3)} (3×) |`);
console.log(`| quaternion → matrix (16 B in, 36 B out) | ${f(t.matrixCopies)} | ${f(t.matrixWasm)} | ${f(t.matrix)} | ${f(t.matrixThree)} | ${f(t.matrixThree / 5)} (5×) |`);
