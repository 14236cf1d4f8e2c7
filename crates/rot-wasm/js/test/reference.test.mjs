// The package against scipy's reference vectors (crates/rot-core/tests/reference, scipy 1.17.1),
// through the object API (f64) and the batch functions (Float64Array; Float32Array for the rows
// whose inputs are exact in f32). Each test prints its measured worst case; the asserted bounds
// are those measurements rounded up.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { angleDiff, csv, measured, num, quatAngle, rot } from './util.mjs';

const { Rotation } = rot;

test('fromQuat, asQuat, asMatrix, asRotvec, magnitude match scipy', () => {
  const rows = csv('quaternions.csv');
  let comp = 0;
  let rv = 0;
  let mag = 0;
  for (const r of rows) {
    const q = Rotation.fromQuat(num(r, 'in_x', 'in_y', 'in_z', 'in_w'));
    const want = num(r, 'x', 'y', 'z', 'w');
    q.asQuat().forEach((v, i) => (comp = Math.max(comp, Math.abs(v - want[i]))));
    q.asQuat({ scalarFirst: true }).forEach((v, i) => (comp = Math.max(comp, Math.abs(v - Number(r[['sf_w', 'sf_x', 'sf_y', 'sf_z'][i]])))));
    const m = num(r, 'm00', 'm01', 'm02', 'm10', 'm11', 'm12', 'm20', 'm21', 'm22');
    q.asMatrix().forEach((v, i) => (comp = Math.max(comp, Math.abs(v - m[i]))));
    // Rotation vectors: compare as rotations (at 180° the sign of the vector is a convention).
    const v = q.asRotvec();
    rv = Math.max(rv, Rotation.fromRotvec(v).angleTo(Rotation.fromRotvec(num(r, 'rv_x', 'rv_y', 'rv_z'))));
    const vd = q.asRotvec({ degrees: true });
    rv = Math.max(rv, Rotation.fromRotvec(vd, { degrees: true }).angleTo(Rotation.fromRotvec(num(r, 'rvdeg_x', 'rvdeg_y', 'rvdeg_z'), { degrees: true })));
    mag = Math.max(mag, Math.abs(q.magnitude() - Number(r.magnitude)));
  }
  measured(`scipy quaternions (${rows.length} rows): worst component`, comp);
  measured('scipy rotation vectors: worst angle (rad)', rv);
  measured('scipy magnitude: worst difference (rad)', mag);
  assert.ok(comp <= 5e-16, `component ${comp}`);
  assert.ok(rv <= 1.5e-15, `rotvec ${rv}`); // two conversions (ours and scipy's vector, rebuilt)
  assert.ok(mag <= 5e-16, `magnitude ${mag}`);
});

test('fromRotvec matches scipy (radians and degrees)', () => {
  const rows = csv('rotvecs.csv');
  let worst = 0;
  for (const r of rows) {
    const got = Rotation.fromRotvec(num(r, 'vx', 'vy', 'vz'), { degrees: r.unit === 'deg' });
    worst = Math.max(worst, quatAngle(got.asQuat(), num(r, 'x', 'y', 'z', 'w')));
  }
  measured(`scipy from_rotvec (${rows.length} rows): worst angle (rad)`, worst);
  // Measured 5.3e-16: most of it is scipy's own rounding (on the worst rows rot is within
  // 1.8e-16 rad of a 50-digit evaluation, scipy within 3.7e-16), so the bound is 2.7 ε.
  assert.ok(worst <= 6e-16, `${worst}`);
});

test('fromEuler and quatsFromEuler match scipy in all 24 conventions (at and near gimbal lock too)', () => {
  const rows = csv('euler_from.csv');
  const bySeq = new Map();
  let obj = 0;
  for (const r of rows) {
    const want = num(r, 'x', 'y', 'z', 'w');
    const deg = r.unit === 'deg';
    const got = Rotation.fromEuler(r.conv, num(r, 'a', 'b', 'c'), { degrees: deg });
    obj = Math.max(obj, quatAngle(got.asQuat(), want));
    const key = `${r.conv}/${r.unit}`;
    if (!bySeq.has(key)) bySeq.set(key, []);
    bySeq.get(key).push(r);
  }
  let b64 = 0;
  let b32 = 0;
  for (const [key, rs] of bySeq) {
    const [seq, unit] = key.split('/');
    const opts = { degrees: unit === 'deg' };
    const angles = new Float64Array(rs.flatMap((r) => num(r, 'a', 'b', 'c')));
    const q = rot.quatsFromEuler(seq, angles, opts);
    rs.forEach((r, i) => (b64 = Math.max(b64, quatAngle(Array.from(q.subarray(4 * i, 4 * i + 4)), num(r, 'x', 'y', 'z', 'w')))));
    const exact = rs.filter((r) => r.f32 === '1');
    const q32 = rot.quatsFromEuler(seq, new Float32Array(exact.flatMap((r) => num(r, 'a', 'b', 'c'))), opts);
    exact.forEach((r, i) => (b32 = Math.max(b32, quatAngle(Array.from(q32.subarray(4 * i, 4 * i + 4)), num(r, 'x', 'y', 'z', 'w')))));
  }
  measured(`scipy from_euler (${rows.length} rows): worst angle, object API`, obj);
  measured('scipy from_euler: worst angle, Float64Array batch', b64);
  measured('scipy from_euler: worst angle, Float32Array batch', b32);
  assert.ok(obj <= 8e-16, `object ${obj}`);
  assert.ok(b64 <= 8e-16, `f64 ${b64}`);
  // f32: 3.4e-7 measured (2.9 ulp of 1; the f32 half-angle sin within 1.9 ulp).
  assert.ok(b32 <= 3.5e-7, `f32 ${b32}`);
});

test('asEuler and quatsToEuler match scipy in all 24 conventions', () => {
  const rows = csv('euler_to.csv');
  let obj = 0;
  let b64 = 0;
  let b32 = 0;
  for (const r of rows) {
    const q = num(r, 'in_x', 'in_y', 'in_z', 'in_w');
    const want = num(r, 'a', 'b', 'c');
    const e = Rotation.fromQuat(q).asEulerChecked(r.conv);
    assert.equal(e.gimbalLock, false);
    e.angles.forEach((v, i) => (obj = Math.max(obj, angleDiff(v, want[i]))));
    rot.quatsToEuler(r.conv, new Float64Array(q)).forEach((v, i) => (b64 = Math.max(b64, angleDiff(v, want[i]))));
    if (r.f32 === '1') {
      // Error relative to the distance from lock (the angles' condition number), f32 input exact.
      const d = Number(r.lock_distance);
      rot.quatsToEuler(r.conv, new Float32Array(q)).forEach((v, i) => (b32 = Math.max(b32, angleDiff(v, want[i]) * Math.min(1, d))));
    }
  }
  measured(`scipy as_euler (${rows.length} rows): worst angle, object API`, obj);
  measured('scipy as_euler: worst angle, Float64Array batch', b64);
  measured('scipy as_euler: worst angle × min(1, lock distance), Float32Array batch', b32);
  assert.ok(obj <= 1.2e-15, `object ${obj}`);
  assert.ok(b64 <= 1.2e-15, `f64 ${b64}`);
  assert.ok(b32 <= 2.5e-7, `f32 ${b32}`);
});

test('fromMatrix and matricesToQuats match scipy', () => {
  const rows = csv('matrices.csv');
  let obj = 0;
  let b64 = 0;
  const all = new Float64Array(rows.flatMap((r) => num(r, 'm00', 'm01', 'm02', 'm10', 'm11', 'm12', 'm20', 'm21', 'm22')));
  const batch = rot.matricesToQuats(all);
  rows.forEach((r, i) => {
    const m = num(r, 'm00', 'm01', 'm02', 'm10', 'm11', 'm12', 'm20', 'm21', 'm22');
    const want = num(r, 'x', 'y', 'z', 'w');
    obj = Math.max(obj, quatAngle(Rotation.fromMatrix(m).asQuat(), want));
    const rows3 = [m.slice(0, 3), m.slice(3, 6), m.slice(6, 9)];
    assert.deepEqual(Rotation.fromMatrix(rows3).asQuat(), Rotation.fromMatrix(m).asQuat());
    const cols = [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
    assert.deepEqual(Rotation.fromMatrix(cols, { columnMajor: true }).asQuat(), Rotation.fromMatrix(m).asQuat());
    b64 = Math.max(b64, quatAngle(Array.from(batch.subarray(4 * i, 4 * i + 4)), want));
  });
  measured(`scipy from_matrix (${rows.length} rows): worst angle, object API`, obj);
  measured('scipy from_matrix: worst angle, Float64Array batch', b64);
  assert.ok(obj <= 5e-16, `object ${obj}`);
  assert.ok(b64 <= 5e-16, `f64 ${b64}`);
});
