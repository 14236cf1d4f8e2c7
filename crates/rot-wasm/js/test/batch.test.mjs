// The batch functions: Float64Array runs the f64 code (bit for bit the object API's results),
// Float32Array the f32 code (within f32 bounds of the f64 results); options, broadcasting,
// `out`, empty input.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { measured, quatAngle, rng, rot } from './util.mjs';

const { Rotation } = rot;
const N = 500;
const u = rng(5);
const rs = Array.from({ length: N }, () => Rotation.random(u));
const ss = Array.from({ length: N }, () => Rotation.random(u));
const q64 = new Float64Array(rs.flatMap((r) => r.asQuat()));
const p64 = new Float64Array(ss.flatMap((r) => r.asQuat()));
const q32 = new Float32Array(q64);
const p32 = new Float32Array(p64);
const at = (a, i, k) => Array.from(a.subarray(k * i, k * i + k));
const f32Rot = (a, i) => Rotation.fromQuat(at(a, i, 4));

/** Largest |a[i] − b[i]|. */
const maxdiff = (a, b) => {
  assert.equal(a.length, b.length);
  return a.reduce((m, v, i) => Math.max(m, Math.abs(v - b[i])), 0);
};

test('Float64Array batches (rot-core SIMD kernels) agree with the object API (per-element f64)', () => {
  const angles = new Float64Array(rs.flatMap((r) => r.asEuler('zxy')));
  const q = rot.quatsFromEuler('zxy', angles);
  const e = rot.quatsToEuler('YXZ', q64, { degrees: true });
  const m = rot.quatsToMatrices(q64, { columnMajor: true });
  const back = rot.matricesToQuats(m, { columnMajor: true });
  const prod = rot.mulQuats(q64, p64);
  const sl = rot.slerpQuats(q64, p64, 0.3);
  const v = new Float64Array(3 * N).map((_, i) => i - 700);
  const w = rot.rotateVectors(q64, v);
  const worst = { fromEuler: 0, toEuler: 0, matrix: 0, mul: 0, slerp: 0, rotate: 0 };
  for (let i = 0; i < N; i++) {
    const a = rs[i];
    worst.fromEuler = Math.max(worst.fromEuler, quatAngle(at(q, i, 4), Rotation.fromEuler('zxy', at(angles, i, 3)).asQuat()));
    worst.toEuler = Math.max(worst.toEuler, maxdiff(at(e, i, 3), a.asEuler('YXZ', { degrees: true })));
    worst.matrix = Math.max(worst.matrix, maxdiff(at(m, i, 9), a.asMatrix({ columnMajor: true })));
    assert.deepEqual(at(back, i, 4), Rotation.fromMatrix(a.asMatrix({ columnMajor: true }), { columnMajor: true }).asQuat());
    worst.mul = Math.max(worst.mul, quatAngle(at(prod, i, 4), a.mul(ss[i]).asQuat()));
    worst.slerp = Math.max(worst.slerp, quatAngle(at(sl, i, 4), Rotation.slerp(a, ss[i], 0.3).asQuat()));
    worst.rotate = Math.max(worst.rotate, maxdiff(at(w, i, 3), a.apply(at(v, i, 3))) / Math.max(1, Math.hypot(...at(v, i, 3))));
  }
  for (const [k, x] of Object.entries(worst)) measured(`Float64Array ${k} vs object API`, x);
  // Measured: from_euler 4.6e-16, to_euler 2.8e-14 degrees (5e-16 rad), matrix 0 and slerp 0
  // (identical), mul 5.0e-16, rotate 4.7e-16 relative.
  assert.ok(worst.fromEuler <= 6e-16 && worst.toEuler <= 4e-14 && worst.matrix <= 2.3e-16, JSON.stringify(worst));
  assert.ok(worst.mul <= 6e-16 && worst.slerp <= 2.3e-16 && worst.rotate <= 5.5e-16, JSON.stringify(worst));
});

test('Float32Array batches run the f32 path, within f32 bounds of the f64 results', () => {
  const angles = new Float32Array(rs.flatMap((r) => r.asEuler('ZYX')));
  const q = rot.quatsFromEuler('ZYX', angles);
  assert.ok(q instanceof Float32Array);
  let worst = 0;
  let unit = 0;
  for (let i = 0; i < N; i++) {
    const exact = Rotation.fromEuler('ZYX', at(angles, i, 3)); // f64 path, same (f32-exact) input
    worst = Math.max(worst, quatAngle(at(q, i, 4), exact.asQuat()));
    unit = Math.max(unit, Math.abs(Math.hypot(...at(q, i, 4)) - 1));
  }
  const prod = rot.mulQuats(q32, p32);
  const sl = rot.slerpQuats(q32, p32, new Float32Array(N).fill(0.7));
  let worstOps = 0;
  for (let i = 0; i < N; i++) {
    const a = f32Rot(q32, i);
    const b = f32Rot(p32, i);
    worstOps = Math.max(worstOps, quatAngle(at(prod, i, 4), a.mul(b).asQuat()), quatAngle(at(sl, i, 4), Rotation.slerp(a, b, 0.7).asQuat()));
  }
  measured('Float32Array quatsFromEuler vs f64 path: worst angle', worst);
  measured('Float32Array quatsFromEuler: worst | |q| - 1 |', unit);
  measured('Float32Array mulQuats / slerpQuats vs f64 path: worst angle', worstOps);
  assert.ok(worst <= 3e-7 && unit <= 1.5e-7 && worstOps <= 4e-7, `${worst} ${unit} ${worstOps}`);
});

test('options: scalarFirst in and out, row-major by default', () => {
  const e = [0.1, 0.2, 0.3];
  const sf = rot.quatsFromEuler('ZYX', new Float64Array(e), { scalarFirst: true });
  const want = Rotation.fromEuler('ZYX', e);
  assert.ok(maxdiff(Array.from(sf), want.asQuat({ scalarFirst: true })) <= 3e-16);
  assert.ok(maxdiff(Array.from(rot.quatsToMatrices(sf, { scalarFirst: true })), want.asMatrix()) <= 3e-16);
  assert.ok(maxdiff(Array.from(rot.quatsToEuler('ZYX', sf, { scalarFirst: true })), e) <= 3e-16);
  const wxyz = new Float64Array([q64[3], q64[0], q64[1], q64[2]]);
  assert.ok(maxdiff(Array.from(rot.mulQuats(wxyz, wxyz, { scalarFirst: true })), rs[0].mul(rs[0]).asQuat({ scalarFirst: true })) <= 3e-16);
  const out = rot.rotateVectors(wxyz, new Float64Array([1, 2, 3]), { scalarFirst: true });
  assert.ok(maxdiff(Array.from(out), rs[0].apply([1, 2, 3])) <= 1e-15);
});

test('one quaternion broadcasts over many', () => {
  const one = q64.subarray(0, 4);
  const prod = rot.mulQuats(one, p64);
  const prod2 = rot.mulQuats(p64, one);
  const v = new Float64Array(3 * N).fill(1);
  const w = rot.rotateVectors(one, v);
  const sl = rot.slerpQuats(one, p64, 0.5);
  const ts = new Float64Array(N).map((_, i) => i / N);
  const sl2 = rot.slerpQuats(one, p64.subarray(0, 4), ts);
  const sl3 = rot.slerpQuats(q64, one, ts); // many pairs at many t
  assert.equal(sl2.length, 4 * N);
  let worst = 0;
  for (let i = 0; i < N; i++) {
    worst = Math.max(
      worst,
      quatAngle(at(prod, i, 4), rs[0].mul(ss[i]).asQuat()),
      quatAngle(at(prod2, i, 4), ss[i].mul(rs[0]).asQuat()),
      maxdiff(at(w, i, 3), rs[0].apply([1, 1, 1])),
      quatAngle(at(sl, i, 4), Rotation.slerp(rs[0], ss[i], 0.5).asQuat()),
      quatAngle(at(sl2, i, 4), Rotation.slerp(rs[0], ss[0], ts[i]).asQuat()),
      quatAngle(at(sl3, i, 4), Rotation.slerp(rs[i], rs[0], ts[i]).asQuat()),
    );
  }
  measured('broadcasting batches vs object API: worst', worst);
  assert.ok(worst <= 1e-15, `${worst}`);
});

test('out: filled and returned, no allocation; opts may be left out', () => {
  const out = new Float32Array(9 * N);
  assert.equal(rot.quatsToMatrices(q32, out), out);
  assert.equal(rot.quatsToMatrices(q32, undefined, out), out);
  assert.deepEqual(Array.from(out.subarray(0, 9)), Array.from(rot.quatsToMatrices(q32.subarray(0, 4))));
  const o4 = new Float64Array(4 * N);
  assert.equal(rot.slerpQuats(q64, p64, 0.25, o4), o4);
  assert.equal(rot.mulQuats(q64, p64, {}, o4), o4);
});

test('empty input gives empty output', () => {
  assert.equal(rot.quatsFromEuler('ZYX', new Float64Array(0)).length, 0);
  assert.equal(rot.quatsToMatrices(new Float32Array(0)).length, 0);
  assert.equal(rot.matricesToQuats(new Float32Array(0)).length, 0);
});

test('non-unit quaternions are normalised first, as fromQuat does', () => {
  const q = new Float64Array([0, 0, 3, 3]);
  assert.deepEqual(Array.from(rot.quatsToMatrices(q)), Rotation.fromQuat([0, 0, 3, 3]).asMatrix());
});

test('a large batch grows wasm memory once, then reuses it', () => {
  const n = 200000;
  const big = new Float32Array(4 * n).fill(0.5);
  const out = new Float32Array(9 * n);
  rot.quatsToMatrices(big, out);
  const after = rot.wasmMemoryBytes();
  for (let k = 0; k < 5; k++) rot.quatsToMatrices(big, out);
  assert.equal(rot.wasmMemoryBytes(), after);
  assert.deepEqual(Array.from(out.subarray(9 * n - 9)), Array.from(rot.quatsToMatrices(big.subarray(0, 4))));
});
