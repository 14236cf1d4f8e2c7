// The formulas that the object API computes in JS (src/formulas.ts: the quaternion product,
// the rotation matrix, the rotation of a vector) give the same bits as rot-core's code in the
// shipped .wasm, which the package calls for them otherwise: Object.is on every component (so
// -0 and NaN count), on a million inputs each, the edge cases among them; then the Rotation
// methods that use them, against the same wasm exports.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { test } from 'node:test';
import { fileURLToPath, pathToFileURL } from 'node:url';
import * as esbuild from 'esbuild';
import { pkgDir, rng, rot } from './util.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const { Rotation } = rot;

// The formulas as the package compiles them (one file, no imports).
const source = readFileSync(join(here, '../src/formulas.ts'), 'utf8');
const { code } = esbuild.transformSync(source, { loader: 'ts', format: 'esm', target: 'node20' });
const twin = await import(`data:text/javascript;base64,${Buffer.from(code).toString('base64')}`);

// A second instance of the shipped module, called directly (its wasm-bindgen glue is the one the
// build bundled into the package).
const glue = await import(pathToFileURL(join(here, '../../../../target/rot-wasm-js/glue/rot_wasm.js')).href);
glue.initSync({ module: readFileSync(join(pkgDir, 'dist/rot_wasm_bg.wasm')) });
let view = new Float64Array(0);
/** The scratch output of the wasm instance (the view made anew if its memory grew). */
const scratch = () => {
  if (view.length === 0) view = new Float64Array(glue.module_memory().buffer, glue.scratch_ptr(), 16);
  return view;
};

const N = 1_000_000;
const rand = rng(17);

/** A double from one of many ranges: ordinary, ±0, subnormal, tiny, near 1, huge (if `huge`). */
function component(huge) {
  const sign = rand() < 0.5 ? -1 : 1;
  const kind = rand();
  if (kind < 0.55) return 2 * rand() - 1;
  if (kind < 0.62) return sign * 0;
  if (kind < 0.68) return sign * Math.floor(rand() * 2 ** 40) * 2 ** -1074; // subnormal (or 0)
  if (kind < 0.76) return sign * rand() * 2 ** -(1 + Math.floor(rand() * 1020)); // tiny to normal
  if (kind < 0.84) return sign * (1 - Math.floor(rand() * 8) * 2 ** -53); // 1 and its neighbours
  if (kind < 0.92) return sign * [0.5, Math.SQRT1_2, 1, 0.25][Math.floor(rand() * 4)];
  if (!huge) return sign * rand();
  return sign * rand() * 2 ** Math.floor(rand() * 1024); // up to the largest doubles
}

/** The quaternions of the edge cases: identity, half-turns, ±0 parts, the unit ones of 90°. */
const h = Math.SQRT1_2;
const EDGE_QUATS = [
  [0, 0, 0, 1], [-0, -0, -0, 1], [0, 0, 0, -1], [-0, 0, -0, -1],
  [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [-1, -0, 0, -0], [0, -1, -0, 0], [-0, -0, -1, -0],
  [h, 0, 0, h], [0, h, 0, h], [0, 0, h, h], [-h, 0, 0, h], [0.5, 0.5, 0.5, 0.5], [-0.5, 0.5, -0.5, 0.5],
  [5e-324, 0, 0, 1], [0, -5e-324, 0, 1], [1e-300, 1e-300, 1e-300, 1], [0, 0, 0, 1 - 2 ** -53], [0, 0, 0, 1 + 2 ** -52],
];

/**
 * Quaternion `k` of a test: the edge cases first, then unit quaternions (normalised in JS, so
 * within an ulp or so of unit, as stored ones are), then arbitrary components (products drift;
 * the formulas must agree whatever is stored), some huge.
 */
function quat(k) {
  if (k < EDGE_QUATS.length) return EDGE_QUATS[k];
  const q = [component(false), component(false), component(false), component(false)];
  if (k % 3 === 0) return [component(true), component(true), component(true), component(true)];
  if (k % 3 === 1) {
    const n = Math.hypot(...q);
    if (n > 1e-150) return q.map((c) => c / n);
  }
  return q;
}

const same = (a, b, n) => {
  for (let i = 0; i < n; i++) if (!Object.is(a[i], b[i])) return false;
  return true;
};
const show = (a, n) => `[${Array.from(a).slice(0, n).map((x) => (Object.is(x, -0) ? '-0' : String(x))).join(', ')}]`;

test('quatProduct equals the wasm product (rot-core Rotation * Rotation) bit for bit, 10^6 pairs', () => {
  const out = new Float64Array(4);
  for (let k = 0; k < N; k++) {
    const a = quat(k % 997 === 0 ? k % EDGE_QUATS.length : k);
    const b = quat((k * 7 + 3) % N);
    twin.quatProduct(out, a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
    glue.mul(a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
    const s = scratch();
    if (!same(out, s, 4)) assert.fail(`a = ${show(a, 4)}, b = ${show(b, 4)}: JS ${show(out, 4)}, wasm ${show(s, 4)}`);
  }
});

test('matrixOfQuat equals the wasm matrix (rot-core to_matrix) bit for bit, row- and column-major, 10^6 quaternions', () => {
  const out = new Float64Array(9);
  for (let k = 0; k < N; k++) {
    const q = quat(k);
    const columnMajor = (k & 1) === 1;
    twin.matrixOfQuat(out, q[0], q[1], q[2], q[3], columnMajor);
    glue.as_matrix(q[0], q[1], q[2], q[3], columnMajor);
    const s = scratch();
    if (!same(out, s, 9)) assert.fail(`q = ${show(q, 4)}, columnMajor ${columnMajor}: JS ${show(out, 9)}, wasm ${show(s, 9)}`);
  }
});

test('rotateVector equals the wasm rotation (rot-core Rotation * Vec3) bit for bit where it reports a finite result, 10^6 pairs', () => {
  const out = new Float64Array(3);
  const special = [NaN, Infinity, -Infinity, Number.MAX_VALUE, -Number.MAX_VALUE, 2 ** 1022, 1e308];
  let handedOver = 0;
  for (let k = 0; k < N; k++) {
    // Unit quaternions (as stored), vectors of every range; some with NaN, infinite or huge parts.
    const q = quat(k % 3 === 0 ? k + 1 : k);
    const v = [component(true), component(true), component(true)];
    if (k % 50 === 0) v[k % 3] = special[(k / 50) % special.length];
    const finite = twin.rotateVector(out, q[0], q[1], q[2], q[3], v[0], v[1], v[2]);
    const status = glue.apply(q[0], q[1], q[2], q[3], v[0], v[1], v[2]);
    if (!finite) {
      // Left to the wasm side, which refuses non-finite input and redoes an overflow on v / 4.
      if (Array.from(out).every(Number.isFinite)) assert.fail(`finite result reported as not: ${show(out, 3)}`);
      handedOver++;
      continue;
    }
    if (!v.every(Number.isFinite)) assert.fail(`v = ${show(v, 3)} not finite, yet a finite result`);
    if (status !== 0) assert.fail(`q = ${show(q, 4)}, v = ${show(v, 3)}: refused by wasm`);
    const s = scratch();
    if (!same(out, s, 3)) assert.fail(`q = ${show(q, 4)}, v = ${show(v, 3)}: JS ${show(out, 3)}, wasm ${show(s, 3)}`);
  }
  // The hand-over happened (non-finite inputs, overflows) and was not the rule.
  assert.ok(handedOver > N / 200 && handedOver < N / 4, `${handedOver} results left to wasm`);
});

test('Rotation.mul, asMatrix and apply give what the wasm exports give for the stored quaternions', () => {
  const M = 200_000;
  const m64 = new Float64Array(9);
  const m32 = new Float32Array(9);
  const mArr = new Array(9).fill(0);
  const v64 = new Float64Array(3);
  const vArr = [0, 0, 0];
  let prev = Rotation.identity();
  let refusedCount = 0;
  for (let k = 0; k < M; k++) {
    const q = quat(k).slice();
    if (q.every((c) => c === 0)) q[3] = 1;
    const r = Rotation.fromQuat(q);
    const [x, y, z, w] = r.asQuat();
    // mul: stored quaternions of both factors; and the result stored as the product's bits.
    const [px, py, pz, pw] = prev.asQuat();
    const product = r.mul(prev);
    const p = product.asQuat();
    glue.mul(x, y, z, w, px, py, pz, pw);
    if (!same(p, scratch(), 4)) assert.fail(`${r}.mul(${prev}): ${show(p, 4)}, wasm ${show(scratch(), 4)}`);
    // Now and then a product as the next factor: stored quaternions that drift from unit.
    prev = k % 5 === 0 ? product : r;
    // asMatrix, every layout and kind of out.
    const columnMajor = k % 3 === 0 ? undefined : k % 3 === 1;
    glue.as_matrix(x, y, z, w, columnMajor === true);
    const want = Array.from(scratch().subarray(0, 9));
    const opts = columnMajor === undefined ? undefined : { columnMajor };
    for (const got of [r.asMatrix(opts), r.asMatrix(opts, m64), r.asMatrix(opts, mArr)]) {
      if (!same(got, want, 9)) assert.fail(`${r}.asMatrix(${JSON.stringify(opts)}): ${show(got, 9)}, wasm ${show(want, 9)}`);
    }
    r.asMatrix(opts, m32);
    if (!same(m32, want.map(Math.fround), 9)) assert.fail(`${r}.asMatrix into a Float32Array: ${show(m32, 9)}`);
    // apply: new array, into out; vectors of every range, overflowing ones and non-finite ones.
    const v = [component(true), component(true), component(true)];
    if (k % 40 === 0) v[k % 3] = [NaN, Infinity, Number.MAX_VALUE][(k / 40) % 3];
    const status = glue.apply(x, y, z, w, v[0], v[1], v[2]);
    if (status !== 0) {
      assert.throws(() => r.apply(v), (e) => e instanceof RangeError && /^Rotation\.apply: v = .*NaN or infinity/.test(e.message));
      assert.throws(() => r.apply(v, vArr), RangeError);
      refusedCount++;
      continue;
    }
    const wantV = Array.from(scratch().subarray(0, 3));
    for (const got of [r.apply(v), r.apply(v, v64), r.apply(v, vArr)]) {
      if (!same(got, wantV, 3)) assert.fail(`${r}.apply(${show(v, 3)}): ${show(got, 3)}, wasm ${show(wantV, 3)}`);
    }
  }
  assert.ok(refusedCount > 0);
});
