// What bounds the benchmark rows that miss their targets (not a test): rot-core's batch kernels
// in a module of their own (crates/rot-wasm/kernels: no wasm-bindgen, no argument checks, data
// already in wasm memory), beside loops that only move the same data. Run by
//
//   bash scripts/wasm.sh bench       (builds crates/rot-wasm/kernels first)
//   node crates/rot-wasm/js/bench/kernels.mjs path/to/rot_wasm_kernels.wasm
//
// ns per element, the best of 40 rounds of 5 calls (the functions timed in turn in each round,
// after 300 warm-up calls of each), N = 100000 unless the row says otherwise.
import { readFileSync } from 'node:fs';

const file = process.argv[2];
const { instance } = await WebAssembly.instantiate(readFileSync(file), {});
const k = instance.exports;
const N = 100000;
// The buffers go above all the module has at start (its static data, constants included, and
// its stack), in memory grown for them.
const base = k.memory.buffer.byteLength;
const floats = 40 * N; // 4 quaternion arrays, plus room for matrices
k.memory.grow(Math.ceil((4 * floats) / 65536) + 1);
const f = new Float32Array(k.memory.buffer);
const F = (bytes) => bytes / 4;
// Layout (byte offsets): angles (3N), a, b (4N each), out (9N), spare.
const E = base, A = E + 12 * N, B = A + 16 * N, O = B + 16 * N, Y = O + 36 * N;

// Inputs as in bench.mjs: yaw and roll in ±175°, pitch in ±85° (radians); unit quaternions.
let seed = 0x2545f491;
const rnd = () => {
  seed ^= seed << 13;
  seed ^= seed >>> 17;
  seed ^= seed << 5;
  return (seed >>> 0) / 4294967296;
};
for (let i = 0; i < 3 * N; i++) f[F(E) + i] = (((i % 3 === 1 ? 170 : 350) * (rnd() - 0.5)) * Math.PI) / 180;
for (const at of [A, B]) {
  for (let i = 0; i < N; i++) {
    const q = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5, rnd() - 0.5];
    const l = Math.hypot(...q);
    for (let c = 0; c < 4; c++) f[F(at) + 4 * i + c] = q[c] / l;
  }
}

function time(rows) {
  const best = rows.map(() => Infinity);
  for (const r of rows) for (let i = 0; i < 300; i++) r.call();
  for (let round = 0; round < 40; round++) {
    rows.forEach((r, i) => {
      const t = process.hrtime.bigint();
      for (let j = 0; j < 5; j++) r.call();
      best[i] = Math.min(best[i], Number(process.hrtime.bigint() - t) / (5 * r.n));
    });
  }
  return best;
}

const ok = (name, v) => {
  if (v !== 1) throw new Error(`${name}: the kernel refused its input (${v})`);
};
const ZYX = 5; // Convention.ALL[5]: intrinsic ZYX
const n2048 = 2048;
const rows = [
  { name: 'Euler → quaternion (ZYX), `batch::euler_to_quat`', n: N, call: () => ok('e2q', k.euler_to_quat(E, O, N, ZYX)) },
  { name: 'quaternion → Euler (ZYX), `batch::quat_to_euler`', n: N, call: () => ok('q2e', k.quat_to_euler(A, O, N, ZYX)) },
  { name: '… its three `atan2` lanes per element alone (`batch::atan2` of 3N pairs)', n: N, call: () => ok('atan2', k.atan2_x3(A, B, Y, N)) },
  { name: '… its data movement alone (16 B in, 12 B out per element, no arithmetic)', n: N, call: () => ok('moves', k.quat_to_euler_moves(A, O, N)) },
  { name: 'quaternion product: `a + b` stored (the same 32 B in, 16 B out)', n: N, call: () => ok('add', k.add_quats(A, B, O, N)) },
  { name: 'quaternion product, `batch::quat_mul` (no checks)', n: N, call: () => ok('mul', k.quat_mul(A, B, O, N)) },
  { name: 'quaternion product, `fused::quat_mul` (the unit checks of `mulQuats`)', n: N, call: () => ok('mul checked', k.quat_mul_checked(A, B, O, N)) },
  { name: 'quaternion → matrix, `fused::quat_to_mat3` (column-major)', n: N, call: () => ok('mat', k.quat_to_mat3_checked(A, O, N)) },
  { name: 'quaternion → matrix, the same, N = 2048 (in cache: a typed-array block)', n: n2048, call: () => ok('mat 2048', k.quat_to_mat3_checked(A, O, n2048)) },
];
const best = time(rows);
console.log(`Node ${process.version}, ns per element (best of 40 rounds of 5 calls, timed in turn)\n`);
console.log('| kernel alone (data in wasm memory) | ns per element |');
console.log('|---|---:|');
rows.forEach((r, i) => console.log(`| ${r.name} | ${best[i].toFixed(2)} |`));
