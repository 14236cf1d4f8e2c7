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

test('Float64Array batches equal the object API bit for bit', () => {
  const angles = new Float64Array(rs.flatMap((r) => r.asEuler('zxy')));
  const q = rot.quatsFromEuler('zxy', angles);
  const e = rot.quatsToEuler('YXZ', q64, { degrees: true });
  const m = rot.quatsToMatrices(q64, { columnMajor: true });
  const back = rot.matricesToQuats(m, { columnMajor: true });
  const prod = rot.mulQuats(q64, p64);
  const sl = rot.slerpQuats(q64, p64, 0.3);
  const v = new Float64Array(3 * N).map((_, i) => i - 700);
  const w = rot.rotateVectors(q64, v);
  for (let i = 0; i < N; i++) {
    const a = rs[i];
    assert.deepEqual(at(q, i, 4), Rotation.fromEuler('zxy', at(angles, i, 3)).asQuat());
    assert.deepEqual(at(e, i, 3), a.asEuler('YXZ', { degrees: true }));
    assert.deepEqual(at(m, i, 9), a.asMatrix({ columnMajor: true }));
    assert.deepEqual(at(back, i, 4), Rotation.fromMatrix(a.asMatrix()).asQuat());
    assert.deepEqual(at(prod, i, 4), a.mul(ss[i]).asQuat());
    assert.deepEqual(at(sl, i, 4), Rotation.slerp(a, ss[i], 0.3).asQuat());
    assert.deepEqual(at(w, i, 3), a.apply(at(v, i, 3)));
  }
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
  const sf = rot.quatsFromEuler('ZYX', new Float64Array([0.1, 0.2, 0.3]), { scalarFirst: true });
  assert.deepEqual(Array.from(sf), Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3]).asQuat({ scalarFirst: true }));
  assert.deepEqual(Array.from(rot.quatsToMatrices(sf, { scalarFirst: true })), Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3]).asMatrix());
  const wxyz = new Float64Array([q64[3], q64[0], q64[1], q64[2]]);
  assert.deepEqual(Array.from(rot.mulQuats(wxyz, wxyz, { scalarFirst: true })), rs[0].mul(rs[0]).asQuat({ scalarFirst: true }));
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
  assert.equal(sl2.length, 4 * N);
  for (let i = 0; i < N; i++) {
    assert.deepEqual(at(prod, i, 4), rs[0].mul(ss[i]).asQuat());
    assert.deepEqual(at(prod2, i, 4), ss[i].mul(rs[0]).asQuat());
    assert.deepEqual(at(w, i, 3), rs[0].apply([1, 1, 1]));
    assert.deepEqual(at(sl, i, 4), Rotation.slerp(rs[0], ss[i], 0.5).asQuat());
    assert.deepEqual(at(sl2, i, 4), Rotation.slerp(rs[0], ss[0], ts[i]).asQuat());
  }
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
