// The object API as a user meets it: conventions (DESIGN.md), every constructor, view and
// operation, return types, and that ESM import and require share one module.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { rng, rot, rotCjs } from './util.mjs';

const { Rotation, SquadSpline } = rot;
const D = Math.PI / 180;
const close = (a, b, tol, msg) => {
  assert.equal(a.length, b.length, msg);
  a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tol, `${msg ?? ''} [${i}] ${v} vs ${b[i]} (tol ${tol})`));
};

test('import and require give the same module instance', () => {
  assert.equal(rotCjs.Rotation, Rotation);
  assert.ok(rotCjs.Rotation.identity() instanceof Rotation);
  assert.equal(rot.simd(), true, 'the package is built with +simd128');
  assert.match(rot.version(), /^\d+\.\d+\.\d+/);
});

test('right-hand rule: 90° about y takes +z to +x', () => {
  const r = Rotation.fromAxisAngle([0, 1, 0], 90, { degrees: true });
  close(r.apply([0, 0, 1]), [1, 0, 0], 3e-16);
  close(Rotation.fromRotvec([0, 0, Math.PI / 2]).apply([1, 0, 0]), [0, 1, 0], 3e-16);
});

test('a.mul(b) applies b first, then a (scipy a * b)', () => {
  const a = Rotation.fromEuler('ZYX', [0.3, -0.2, 1.1]);
  const b = Rotation.fromRotvec([0.5, 0.1, -0.7]);
  const v = [0.3, -1, 2];
  close(a.mul(b).apply(v), a.apply(b.apply(v)), 1e-15);
  assert.ok(a.mul(a.inv()).equals(Rotation.identity(), 1e-15));
});

test('intrinsic XYZ equals extrinsic zyx with the angles reversed; yaw-pitch-roll is q_yaw q_pitch q_roll', () => {
  const [a, b, c] = [0.4, -0.9, 2.2];
  assert.ok(Rotation.fromEuler('XYZ', [a, b, c]).equals(Rotation.fromEuler('zyx', [c, b, a]), 1e-15));
  const ypr = Rotation.fromEuler('ZYX', [a, b, c]);
  const prod = Rotation.fromAxisAngle([0, 0, 1], a).mul(Rotation.fromAxisAngle([0, 1, 0], b)).mul(Rotation.fromAxisAngle([1, 0, 0], c));
  assert.ok(ypr.equals(prod, 1e-15));
});

test('all 24 conventions round-trip through canonical Euler angles', () => {
  const seqs = [];
  for (const s of ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ']) seqs.push(s, s.toLowerCase());
  assert.equal(seqs.length, 24);
  const u = rng(3);
  for (let k = 0; k < 50; k++) {
    const r = Rotation.random(u);
    for (const s of seqs) {
      const e = r.asEulerChecked(s);
      assert.equal(e.gimbalLock, false);
      const proper = s[0].toLowerCase() === s[2].toLowerCase();
      assert.ok(Math.abs(e.angles[0]) <= Math.PI && Math.abs(e.angles[2]) <= Math.PI);
      assert.ok(proper ? e.angles[1] >= 0 && e.angles[1] <= Math.PI : Math.abs(e.angles[1]) <= Math.PI / 2);
      assert.ok(Rotation.fromEuler(s, e.angles).equals(r, 2e-15), s);
      const d = r.asEuler(s, { degrees: true });
      assert.ok(Rotation.fromEuler(s, d, { degrees: true }).equals(r, 2e-15), `${s} degrees`);
    }
  }
});

test('gimbal lock sets the third angle to 0 and says so', () => {
  const r = Rotation.fromEuler('ZYX', [50, 90, 20], { degrees: true });
  const e = r.asEulerChecked('ZYX', { degrees: true });
  assert.equal(e.gimbalLock, true);
  assert.equal(e.angles[2], 0);
  assert.ok(Math.abs(e.angles[0] - 30) < 1e-12 && e.angles[1] === 90);
  assert.ok(Rotation.fromEuler('ZYX', e.angles, { degrees: true }).equals(r, 1e-15));
  assert.equal(Rotation.fromEuler('ZYX', [50, 89.99, 20], { degrees: true }).asEulerChecked('ZYX').gimbalLock, false);
});

test('quaternion order is named: scalarFirst, sign kept, canonical on request', () => {
  const r = Rotation.fromQuat([0, 0, -2, -2]);
  close(r.asQuat(), [0, 0, -Math.SQRT1_2, -Math.SQRT1_2], 2e-16);
  close(r.asQuat({ canonical: true }), [0, 0, Math.SQRT1_2, Math.SQRT1_2], 2e-16);
  close(r.asQuat({ scalarFirst: true }), [-Math.SQRT1_2, 0, 0, -Math.SQRT1_2], 2e-16);
  const s = Rotation.fromQuat([1, 0, 0, 0], { scalarFirst: true });
  assert.deepEqual(s.asQuat(), [0, 0, 0, 1]);
  close(Rotation.fromQuat([1e-300, 0, 0, 1e-300]).asQuat(), [Math.SQRT1_2, 0, 0, Math.SQRT1_2], 2e-16);
});

test('matrices: row-major by default, column-major and 4x4 for WebGL', () => {
  const r = Rotation.fromAxisAngle([0, 0, 1], 90, { degrees: true });
  close(r.asMatrix(), [0, -1, 0, 1, 0, 0, 0, 0, 1], 3e-16);
  close(r.asMatrix({ columnMajor: true }), [0, 1, 0, -1, 0, 0, 0, 0, 1], 3e-16);
  close(r.asMatrix4(), [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 3e-16);
  assert.ok(Rotation.fromMatrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]]).equals(r, 3e-16));
  // A drifted matrix: refused by default (the message gives the deviation), accepted on request.
  const m = r.asMatrix().map((v) => v * 1.001);
  assert.throws(() => Rotation.fromMatrix(m), /not orthonormal \(max \|M\^T M - I\| = 2\.00\d*e-3\)/);
  assert.ok(Rotation.fromMatrix(m, { orthonormalize: true }).equals(r, 1e-15));
  // Within about the deviation of the nearest rotation (rot-core's from_matrix contract).
  assert.ok(Rotation.fromMatrix(m, { tolerance: 3e-3 }).equals(r, 2e-3));
});

test('axis-angle, rotation vectors, basis', () => {
  const r = Rotation.fromAxisAngle([0, 0, 5], 0.5);
  const { axis, angle } = r.asAxisAngle();
  close(axis, [0, 0, 1], 3e-16);
  assert.ok(Math.abs(angle - 0.5) < 1e-16);
  assert.ok(Math.abs(r.asAxisAngle({ degrees: true }).angle - 0.5 / D) < 1e-13);
  close(r.asRotvec(), [0, 0, 0.5], 3e-16);
  close(r.asRotvec({ degrees: true }), [0, 0, 0.5 / D], 1e-13);
  assert.deepEqual(Rotation.identity().asAxisAngle(), { axis: [1, 0, 0], angle: 0 });
  // Basis: rows a, b, c are taken onto x, y, z.
  const b = Rotation.fromBasis([0, 1, 0], [0, 0, 1], [1, 0, 0]);
  close(b.apply([0, 1, 0]), [1, 0, 0], 3e-16);
  close(b.apply([0, 0, 1]), [0, 1, 0], 3e-16);
  assert.ok(Math.abs(Rotation.fromRotvec([0.1, -0.2, 0.3]).magnitude() - Math.hypot(0.1, 0.2, 0.3)) < 1e-16);
  assert.ok(Math.abs(Rotation.fromRotvec([0, 0, 0.3]).pow(2).magnitude() - 0.6) < 1e-15);
});

test('random rotations are unit and repeatable with a seeded generator', () => {
  const a = Rotation.random(rng(9));
  const b = Rotation.random(rng(9));
  assert.deepEqual(a.asQuat(), b.asQuat());
  const q = Rotation.random().asQuat();
  assert.ok(Math.abs(Math.hypot(...q) - 1) < 3e-16);
});

test('interpolation: slerp, nlerp, squad, spline, mean', () => {
  const a = Rotation.fromAxisAngle([0, 0, 1], 0.2);
  const b = Rotation.fromAxisAngle([0, 0, 1], 1.0);
  assert.ok(Rotation.slerp(a, b, 0.5).equals(Rotation.fromAxisAngle([0, 0, 1], 0.6), 1e-15));
  assert.deepEqual(Rotation.slerp(a, b, 1).asQuat(), b.asQuat());
  assert.ok(Rotation.nlerp(a, b, 0.5).equals(Rotation.slerp(a, b, 0.5), 1e-15));
  assert.ok(Rotation.squad(a, a, b, b, 0.3).equals(Rotation.slerp(a, b, 0.3), 1e-15));
  const h = Rotation.squadIntermediate(a, b, Rotation.fromAxisAngle([0, 0, 1], 1.8));
  assert.ok(h.equals(b, 1e-15), 'keys on one axis at equal steps: the helper is the key');
  assert.ok(a.rotateTowards(b, 0.3).equals(Rotation.fromAxisAngle([0, 0, 1], 0.5), 1e-15));
  assert.ok(Math.abs(a.angleTo(b) - 0.8) < 1e-15);

  const keys = [Rotation.identity(), Rotation.fromRotvec([0, 0, 1]), Rotation.fromRotvec([1, 0, 0])];
  const s = new SquadSpline([0, 1, 3], keys);
  assert.equal(s.length, 3);
  keys.forEach((k, i) => assert.deepEqual(s.at([0, 1, 3][i]).asQuat(), k.asQuat()));
  assert.deepEqual(s.at(-5).asQuat(), keys[0].asQuat(), 'clamped');
  assert.ok(s.slerpAt(0.5).equals(Rotation.fromRotvec([0, 0, 0.5]), 1e-15));
  const ts = new Float64Array([0.25, 0.5, 2]);
  const many = s.sample(ts);
  assert.ok(many instanceof Float64Array && many.length === 12);
  ts.forEach((t, i) => assert.deepEqual(Array.from(many.subarray(4 * i, 4 * i + 4)), s.at(t).asQuat()));
  const slerped = s.sample(ts, { slerp: true });
  ts.forEach((t, i) => assert.deepEqual(Array.from(slerped.subarray(4 * i, 4 * i + 4)), s.slerpAt(t).asQuat()));

  const m = Rotation.mean([Rotation.fromRotvec([0, 0, 0.1]), Rotation.fromRotvec([0, 0, 0.3])]);
  assert.ok(m.equals(Rotation.fromRotvec([0, 0, 0.2]), 1e-15));
  const wm = Rotation.mean([a, b], [1, 0]);
  assert.ok(wm.equals(a, 1e-15));
});

test('return types: plain arrays from the object API, the input typed array from apply', () => {
  const r = Rotation.fromRotvec([0.1, 0.2, 0.3]);
  for (const v of [r.asQuat(), r.asMatrix(), r.asMatrix4(), r.asRotvec(), r.asEuler('ZYX'), r.apply([1, 2, 3]), r.asAxisAngle().axis]) {
    assert.ok(Array.isArray(v));
  }
  const v64 = new Float64Array([1, 2, 3, 4, 5, 6]);
  const w64 = r.apply(v64);
  assert.ok(w64 instanceof Float64Array && w64.length === 6);
  close(Array.from(w64.subarray(3)), r.apply([4, 5, 6]), 1e-15);
  const v32 = new Float32Array([1, 2, 3]);
  const out = new Float32Array(3);
  assert.equal(r.apply(v32, out), out);
  close(Array.from(out), r.apply([1, 2, 3]), 3e-7);
  // `out` on the views: filled and returned, the same numbers as without.
  const m = new Float32Array(9);
  assert.equal(r.asMatrix({ columnMajor: true }, m), m);
  close(Array.from(m), r.asMatrix({ columnMajor: true }), 1e-7);
  const m16 = new Array(16).fill(0);
  assert.equal(r.asMatrix4(m16), m16);
  assert.deepEqual(m16, r.asMatrix4());
  const q = new Float64Array(4);
  assert.equal(r.asQuat({ scalarFirst: true }, q), q);
  assert.deepEqual(Array.from(q), r.asQuat({ scalarFirst: true }));
  const o3 = [0, 0, 0];
  assert.equal(r.apply([1, 2, 3], o3), o3);
  assert.deepEqual(o3, r.apply([1, 2, 3]));
  assert.equal(String(Rotation.identity()), 'Rotation(quat-xyzw: [0, 0, 0, 1])');
  assert.equal(JSON.stringify(Rotation.identity()), '{"x":0,"y":0,"z":0,"w":1}');
  assert.ok(Object.isFrozen(Object.freeze(r)));
});
