// Benchmark (not a test): rot-wasm's batch functions and object API against gl-matrix 3.4.4 and
// three.js 0.187 loops doing the same work over typed arrays, in one run. The rows are defined
// here only; this module runs them in Node, or in a page that imports it (browsers.mjs).
//
//   bash scripts/wasm.sh bench          (builds the package first)
//   node crates/rot-wasm/js/bench/bench.mjs [--n 100000] [--markdown]
//   bash scripts/wasm.sh bench-browsers (the same rows in headless Chromium and Firefox)
//
// Every row is nanoseconds per element: the median of PASSES timed passes after WARM_MS of
// warm-up (samples of at least SAMPLE_MS each), the implementations of a row timed in turn
// within each pass (so that load from other work on the machine falls on all of them alike);
// the ratio is the time of the faster of gl-matrix / three.js divided by rot-wasm's.
//
// ROT_BENCH_PKG=path/to/pkg times another build of the package (say, one of an older commit,
// for a before/after comparison); ROT_BENCH_ROWS=slerp,quaternion times only the batch rows
// whose names start so (and the object API).
//
// In a page: set `globalThis.rotBench = { rot, N, only }` (the package's browser entry, the
// element count, the row-name prefixes or null) before importing this module; its export
// `result` ({ rows, objects, N }) then holds the times, for table.mjs's printTables.
import { glMatrix, mat3, mat4, quat, vec3 } from 'gl-matrix';
import { printTables } from './table.mjs';
import { timeAll } from './timing.mjs';
import * as THREE from 'three';

const inNode = globalThis.rotBench === undefined;
const { rot, N, only, markdown } = inNode ? await nodeOptions() : globalThis.rotBench;

async function nodeOptions() {
  const pkgDir = process.env.ROT_BENCH_PKG ?? new URL('../../pkg', import.meta.url).pathname;
  const args = process.argv.slice(2);
  return {
    rot: await import(`${pkgDir}/dist/rot-wasm.mjs`),
    N: Number(args[args.indexOf('--n') + 1] || 100000) || 100000,
    only: process.env.ROT_BENCH_ROWS ? process.env.ROT_BENCH_ROWS.split(',') : null,
    markdown: args.includes('--markdown'),
  };
}

/** Yields to the event loop (before each row, so that a page stays responsive between rows). */
const tick = () => new Promise((resolve) => setTimeout(resolve, 0));

glMatrix.setMatrixArrayType(Float32Array);

// Deterministic inputs (xorshift), in the layouts users have.
let seed = 0x2545f491;
function rnd() {
  seed ^= seed << 13;
  seed ^= seed >>> 17;
  seed ^= seed << 5;
  return (seed >>> 0) / 4294967296;
}
const deg = new Float32Array(3 * N); // [yaw, pitch, roll] in degrees
for (let i = 0; i < 3 * N; i++) deg[i] = (i % 3 === 1 ? 170 : 350) * (rnd() - 0.5);
const rad = deg.map((d) => (d * Math.PI) / 180);
const qa = rot.quatsFromEuler('ZYX', rad);
const qb = rot.quatsFromEuler('ZYX', rad.slice().reverse());
const out4 = new Float32Array(4 * N);
const out3 = new Float32Array(3 * N);
const out9 = new Float32Array(9 * N);
const out16 = new Float32Array(16 * N);
const T = 0.3;

// The same inputs and outputs in WasmArrays (wasm memory: no copies in or out).
const wasmArray = (src) => {
  const w = rot.WasmArray.f32(src.length);
  w.array.set(src);
  return w;
};
const [wrad, wqa, wqb] = [wasmArray(rad), wasmArray(qa), wasmArray(qb)];
const [w4, w3, w9] = [rot.WasmArray.f32(4 * N), rot.WasmArray.f32(3 * N), rot.WasmArray.f32(9 * N)];

const rows = [];
const wasmRows = [];
/** A row of typed-array batches and its WasmArray row, all timed in turn in each pass. */
async function row(name, fns) {
  if (only && !only.some((r) => name.startsWith(r))) return;
  await tick();
  const times = timeAll(fns, N);
  const best = Math.min(...['gl', 'three'].filter((k) => times[k] !== undefined).map((k) => times[k]));
  rows.push({ name, rot: times.rot, gl: times.gl, three: times.three, ratio: best / times.rot });
  wasmRows.push({ name: `${name}, WasmArray`, rot: times.wasm, gl: times.gl, three: times.three, ratio: best / times.wasm });
}

// --- Euler (intrinsic ZYX = yaw, pitch, roll) → quaternion. gl-matrix's fromEuler(x, y, z) in
// its default order is the same rotation (Rz·Ry·Rx) and takes degrees; three.js takes radians.
{
  const q = quat.create();
  const e = new THREE.Euler();
  const tq = new THREE.Quaternion();
  await row('Euler → quaternion (ZYX)', {
    rot: () => rot.quatsFromEuler('ZYX', rad, out4),
    wasm: () => rot.quatsFromEuler('ZYX', wrad, w4),
    gl: () => {
      for (let i = 0; i < N; i++) {
        quat.fromEuler(q, deg[3 * i + 2], deg[3 * i + 1], deg[3 * i]);
        out4.set(q, 4 * i);
      }
    },
    three: () => {
      for (let i = 0; i < N; i++) {
        e.set(rad[3 * i + 2], rad[3 * i + 1], rad[3 * i], 'ZYX');
        tq.setFromEuler(e);
        tq.toArray(out4, 4 * i);
      }
    },
  });
}

// --- quaternion → Euler (gl-matrix has no quaternion → Euler).
{
  const e = new THREE.Euler();
  const tq = new THREE.Quaternion();
  await row('quaternion → Euler (ZYX)', {
    rot: () => rot.quatsToEuler('ZYX', qa, out3),
    wasm: () => rot.quatsToEuler('ZYX', wqa, w3),
    three: () => {
      for (let i = 0; i < N; i++) {
        tq.fromArray(qa, 4 * i);
        e.setFromQuaternion(tq, 'ZYX');
        out3[3 * i] = e.z;
        out3[3 * i + 1] = e.y;
        out3[3 * i + 2] = e.x;
      }
    },
  });
}

// --- quaternion product a[i] * b[i].
{
  const x = quat.create();
  const y = quat.create();
  const r = quat.create();
  await row('quaternion product', {
    rot: () => rot.mulQuats(qa, qb, out4),
    wasm: () => rot.mulQuats(wqa, wqb, w4),
    gl: () => {
      for (let i = 0; i < N; i++) {
        const k = 4 * i;
        quat.set(x, qa[k], qa[k + 1], qa[k + 2], qa[k + 3]);
        quat.set(y, qb[k], qb[k + 1], qb[k + 2], qb[k + 3]);
        quat.multiply(r, x, y);
        out4.set(r, k);
      }
    },
    three: () => {
      for (let i = 0; i < N; i++) THREE.Quaternion.multiplyQuaternionsFlat(out4, 4 * i, qa, 4 * i, qb, 4 * i);
    },
  });
}

// --- slerp at t = 0.3.
{
  const x = quat.create();
  const y = quat.create();
  const r = quat.create();
  await row('slerp', {
    rot: () => rot.slerpQuats(qa, qb, T, out4),
    wasm: () => rot.slerpQuats(wqa, wqb, T, w4),
    gl: () => {
      for (let i = 0; i < N; i++) {
        const k = 4 * i;
        quat.set(x, qa[k], qa[k + 1], qa[k + 2], qa[k + 3]);
        quat.set(y, qb[k], qb[k + 1], qb[k + 2], qb[k + 3]);
        quat.slerp(r, x, y, T);
        out4.set(r, k);
      }
    },
    three: () => {
      for (let i = 0; i < N; i++) THREE.Quaternion.slerpFlat(out4, 4 * i, qa, 4 * i, qb, 4 * i, T);
    },
  });
}

// --- quaternion → 3x3 matrix (column-major, as gl-matrix and three.js store it).
{
  const x = quat.create();
  const m = mat3.create();
  const tq = new THREE.Quaternion();
  const m4 = new THREE.Matrix4();
  await row('quaternion → matrix', {
    rot: () => rot.quatsToMatrices(qa, { columnMajor: true }, out9),
    wasm: () => rot.quatsToMatrices(wqa, { columnMajor: true }, w9),
    gl: () => {
      for (let i = 0; i < N; i++) {
        const k = 4 * i;
        quat.set(x, qa[k], qa[k + 1], qa[k + 2], qa[k + 3]);
        mat3.fromQuat(m, x);
        out9.set(m, 9 * i);
      }
    },
    three: () => {
      for (let i = 0; i < N; i++) {
        tq.fromArray(qa, 4 * i);
        m4.makeRotationFromQuaternion(tq);
        m4.toArray(out16, 16 * i);
      }
    },
  });
}

// --- rigid transforms (poses [x, y, z, qx, qy, qz, qw]) applied to points, pose i to point i.
// gl-matrix and three.js store each transform as a 4x4 matrix (formed once, outside the timing,
// as glam's Affine3A is), then transform each point by it; rot-wasm reads the 7-number poses
// (checking and normalising each quaternion, as RigidTransform.fromPose does).
{
  const poses = new Float32Array(7 * N);
  const pts = new Float32Array(3 * N);
  for (let i = 0; i < N; i++) {
    for (let c = 0; c < 3; c++) {
      poses[7 * i + c] = 10 * (rnd() - 0.5);
      pts[3 * i + c] = 10 * (rnd() - 0.5);
    }
    poses.set(qa.subarray(4 * i, 4 * i + 4), 7 * i + 3);
  }
  const gmats = Array.from({ length: N }, (_, i) => {
    const k = 7 * i;
    const m = mat4.create();
    mat4.fromRotationTranslation(m, poses.subarray(k + 3, k + 7), poses.subarray(k, k + 3));
    return m;
  });
  const tmats = gmats.map((m) => new THREE.Matrix4().fromArray(m));
  const [wposes, wpts] = [wasmArray(poses), wasmArray(pts)];
  const gv = vec3.create();
  const gp = vec3.create();
  const tv = new THREE.Vector3();
  await row('applyTransforms (pose i to point i)', {
    rot: () => rot.applyTransforms(poses, pts, out3),
    wasm: () => rot.applyTransforms(wposes, wpts, w3),
    gl: () => {
      for (let i = 0; i < N; i++) {
        const k = 3 * i;
        vec3.set(gp, pts[k], pts[k + 1], pts[k + 2]);
        vec3.transformMat4(gv, gp, gmats[i]);
        out3.set(gv, k);
      }
    },
    three: () => {
      for (let i = 0; i < N; i++) {
        tv.fromArray(pts, 3 * i).applyMatrix4(tmats[i]).toArray(out3, 3 * i);
      }
    },
  });
}

rows.push(...wasmRows);

// --- Object API, per call: f64 Rotation objects (immutable: every result is a new object or
// array unless `out` is given) against the idiomatic gl-matrix call, which writes into `out`.
const objects = [];
{
  const M = Math.min(N, 10000);
  const rs = Array.from({ length: M }, (_, i) => rot.Rotation.fromQuat(qa.subarray(4 * i, 4 * i + 4)));
  const gq = Array.from({ length: M }, (_, i) => quat.fromValues(qa[4 * i], qa[4 * i + 1], qa[4 * i + 2], qa[4 * i + 3]));
  const g = quat.create();
  const gm = mat3.create();
  const gv = vec3.create();
  const v = vec3.fromValues(1, 2, 3);
  const m9 = new Float64Array(9);
  const v3 = [1, 2, 3];
  const o3 = [0, 0, 0];
  const cm = { columnMajor: true };
  const deg1 = { degrees: true };
  const per = (fn) => () => { for (let k = 0; k < N / M; k++) fn(); };
  const pairs = [
    ['a.mul(b) (new Rotation)', 'quat.multiply', () => { for (let i = 1; i < M; i++) rs[i].mul(rs[i - 1]); },
      () => { for (let i = 1; i < M; i++) quat.multiply(g, gq[i], gq[i - 1]); }],
    ["Rotation.fromEuler('ZYX', [...], degrees)", 'quat.fromEuler', () => { for (let i = 0; i < M; i++) rot.Rotation.fromEuler('ZYX', [deg[3 * i], deg[3 * i + 1], deg[3 * i + 2]], deg1); },
      () => { for (let i = 0; i < M; i++) quat.fromEuler(g, deg[3 * i + 2], deg[3 * i + 1], deg[3 * i]); }],
    ['Rotation.slerp(a, b, t)', 'quat.slerp', () => { for (let i = 1; i < M; i++) rot.Rotation.slerp(rs[i], rs[i - 1], T); },
      () => { for (let i = 1; i < M; i++) quat.slerp(g, gq[i], gq[i - 1], T); }],
    ['r.asMatrix({ columnMajor }, out)', 'mat3.fromQuat', () => { for (let i = 0; i < M; i++) rs[i].asMatrix(cm, m9); },
      () => { for (let i = 0; i < M; i++) mat3.fromQuat(gm, gq[i]); }],
    ['r.asMatrix() (new array)', 'mat3.fromQuat', () => { for (let i = 0; i < M; i++) rs[i].asMatrix(); },
      () => { for (let i = 0; i < M; i++) mat3.fromQuat(gm, gq[i]); }],
    ['r.apply(v, out)', 'vec3.transformQuat', () => { for (let i = 0; i < M; i++) rs[i].apply(v3, o3); },
      () => { for (let i = 0; i < M; i++) vec3.transformQuat(gv, v, gq[i]); }],
    ['r.apply([x, y, z]) (new input and output arrays)', 'vec3.transformQuat', () => { for (let i = 0; i < M; i++) rs[i].apply([1, 2, 3]); },
      () => { for (let i = 0; i < M; i++) vec3.transformQuat(gv, v, gq[i]); }],
  ];
  for (const [name, glName, a, b] of pairs) {
    await tick();
    const t = timeAll({ rot: per(a), gl: per(b) }, N);
    objects.push({ name, glName, rot: t.rot, gl: t.gl });
  }
}

/** The times of every row, as printTables takes them. */
export const result = { rows, objects, N };

if (inNode) printTables(result, { engine: `Node ${process.version}`, markdown });
