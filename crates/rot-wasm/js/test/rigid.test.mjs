// RigidTransform and applyTransforms: against scipy's RigidTransform (the reference vectors of
// crates/rot-core/tests/reference/rigid_*.csv, scipy 1.17.1), the promises of the class
// (composition order, round trips, ScLERP's ends and screw, frames), the batch function
// (Float64Array bit for bit the object API, Float32Array within f32 bounds, broadcasting,
// blocks, WasmArray), bad input and memory.
//
// Errors are measured as rot-core's tests measure them: rotation entries and rotation vectors
// absolute, translations relative to the scale of the inputs (the largest translation or point
// involved). Each test prints its measured worst case; the asserted bounds are those
// measurements rounded up.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { csv, measured, num, quatAngle, rng, rot } from './util.mjs';

const { Rotation, RigidTransform, WasmArray } = rot;

const TQ = ['tx', 'ty', 'tz', 'qx', 'qy', 'qz', 'qw'];
const M12 = ['m00', 'm01', 'm02', 'm03', 'm10', 'm11', 'm12', 'm13', 'm20', 'm21', 'm22', 'm23'];
const norm = (v) => Math.hypot(...v);
const dist = (a, b) => Math.hypot(...a.map((x, i) => x - b[i]));
const rel = (err, scale) => (scale > 0 ? err / scale : err);
const pre = (p, names) => names.map((n) => p + n);

/** The transform of the columns `p` + tx .. qw (scipy's from_components(t, from_quat(q))). */
function components(row, p = '') {
  const [tx, ty, tz, ...q] = num(row, ...pre(p, TQ));
  return RigidTransform.fromComponents([tx, ty, tz], Rotation.fromQuat(q));
}

/** [worst rotation entry error, translation distance, scipy's translation] against the columns `p` + m00 .. m23. */
function matrixError(tf, row, p = '') {
  const want = num(row, ...pre(p, M12));
  const m = tf.asMatrix();
  let r = 0;
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) r = Math.max(r, Math.abs(m[4 * i + j] - want[4 * i + j]));
  assert.deepEqual(m.slice(12), [0, 0, 0, 1]);
  const t = [want[3], want[7], want[11]];
  return [r, dist([m[3], m[7], m[11]], t), t];
}

class Worst {
  value = 0;
  see(v) {
    assert.ok(!Number.isNaN(v));
    this.value = Math.max(this.value, v);
  }
}

test('asMatrix, inv and apply (forward and inverse) match scipy', () => {
  const rows = csv('rigid_transforms.csv');
  const w = { mRot: new Worst(), mTr: new Worst(), iRot: new Worst(), iTr: new Worst(), ap: new Worst(), apInv: new Worst() };
  for (const r of rows) {
    const tf = components(r);
    const scale = norm(num(r, 'tx', 'ty', 'tz'));
    let [er, et] = matrixError(tf, r);
    w.mRot.see(er);
    w.mTr.see(rel(et, scale));
    [er, et] = matrixError(tf.inv(), r, 'inv_');
    w.iRot.see(er);
    w.iTr.see(rel(et, scale));
    const p = num(r, 'px', 'py', 'pz');
    const s = Math.max(scale, norm(p));
    w.ap.see(rel(dist(tf.apply(p), num(r, 'ax', 'ay', 'az')), s));
    w.apInv.see(rel(dist(tf.apply(p, { inverse: true }), num(r, 'bx', 'by', 'bz')), s));
  }
  for (const [k, v] of Object.entries(w)) measured(`scipy rigid_transforms (${rows.length} rows) ${k}`, v.value);
  // Measured: rotation entries 4.4e-16 (matrix and inverse); the matrix's translation is the
  // input's (0), the inverse's within 5.6e-16 relative; apply 6.1e-16 and 5.9e-16 relative.
  assert.ok(w.mRot.value <= 4.5e-16 && w.iRot.value <= 4.5e-16, `${w.mRot.value} ${w.iRot.value}`);
  assert.ok(w.mTr.value === 0 && w.iTr.value <= 6e-16, `${w.mTr.value} ${w.iTr.value}`);
  assert.ok(w.ap.value <= 6.5e-16 && w.apInv.value <= 6.5e-16, `${w.ap.value} ${w.apInv.value}`);
});

test('asExpCoords and fromExpCoords match scipy (tiny angles, near and beyond π, wound, large translations)', () => {
  const phi = new Worst();
  const rho = new Worst();
  const rows = csv('rigid_transforms.csv');
  for (const r of rows) {
    const got = components(r).asExpCoords();
    const want = num(r, 'exp0', 'exp1', 'exp2', 'exp3', 'exp4', 'exp5');
    const scale = Math.max(norm(num(r, 'tx', 'ty', 'tz')), norm(want.slice(3)));
    phi.see(dist(got.slice(0, 3), want.slice(0, 3)));
    rho.see(rel(dist(got.slice(3), want.slice(3)), scale));
  }
  const eRot = new Worst();
  const eTr = new Worst();
  const exps = csv('rigid_exp.csv');
  for (const r of exps) {
    const e = num(r, 'e0', 'e1', 'e2', 'e3', 'e4', 'e5');
    const [er, et, t] = matrixError(RigidTransform.fromExpCoords(e), r);
    eRot.see(er);
    eTr.see(rel(et, Math.max(norm(e.slice(3)), norm(t))));
  }
  measured(`scipy as_exp_coords (${rows.length} rows) rotation vector`, phi.value);
  measured('scipy as_exp_coords translation part (relative)', rho.value);
  measured(`scipy from_exp_coords (${exps.length} rows) rotation entries`, eRot.value);
  measured('scipy from_exp_coords translation (relative)', eTr.value);
  // Measured: 9.9e-16 rad, 7.3e-16, 5.6e-16, 1.4e-15.
  assert.ok(phi.value <= 1e-15 && rho.value <= 7.5e-16, `${phi.value} ${rho.value}`);
  assert.ok(eRot.value <= 6e-16 && eTr.value <= 1.5e-15, `${eRot.value} ${eTr.value}`);
});

test('asDualQuat and fromDualQuat match scipy (unit, scaled and non-orthogonal dual quaternions)', () => {
  const real = new Worst();
  const dual = new Worst();
  const rows = csv('rigid_transforms.csv');
  for (const r of rows) {
    const tf = components(r);
    const got = tf.asDualQuat();
    const want = num(r, 'dq0', 'dq1', 'dq2', 'dq3', 'dq4', 'dq5', 'dq6', 'dq7');
    // (q, d) and (−q, −d) are the same transform: scipy's sign is its matrix pivot's, rot's the
    // stored quaternion's.
    const s = got.slice(0, 4).reduce((d, x, i) => d + x * want[i], 0) < 0 ? -1 : 1;
    for (let i = 0; i < 4; i++) real.see(Math.abs(s * got[i] - want[i]));
    const half = 0.5 * norm(num(r, 'tx', 'ty', 'tz'));
    for (let i = 4; i < 8; i++) dual.see(rel(Math.abs(s * got[i] - want[i]), half));
    const [x, y, z, w, dx, dy, dz, dw] = got;
    assert.deepEqual(tf.asDualQuat({ scalarFirst: true }), [w, x, y, z, dw, dx, dy, dz]);
    assert.deepEqual(RigidTransform.fromDualQuat([w, x, y, z, dw, dx, dy, dz], { scalarFirst: true }).asPose(), RigidTransform.fromDualQuat(got).asPose());
  }
  const dRot = new Worst();
  const dTr = new Worst();
  const duals = csv('rigid_dual.csv');
  for (const r of duals) {
    const dq = num(r, 'dq0', 'dq1', 'dq2', 'dq3', 'dq4', 'dq5', 'dq6', 'dq7');
    const [er, et, t] = matrixError(RigidTransform.fromDualQuat(dq), r);
    dRot.see(er);
    dTr.see(rel(et, norm(t)));
  }
  measured(`scipy as_dual_quat (${rows.length} rows) real part`, real.value);
  measured('scipy as_dual_quat dual part (relative)', dual.value);
  measured(`scipy from_dual_quat (${duals.length} rows) rotation entries`, dRot.value);
  measured('scipy from_dual_quat translation (relative)', dTr.value);
  // Measured: 2.2e-16, 3.4e-16, 4.4e-16, 6.7e-16.
  assert.ok(real.value <= 2.3e-16 && dual.value <= 3.5e-16, `${real.value} ${dual.value}`);
  assert.ok(dRot.value <= 4.5e-16 && dTr.value <= 7e-16, `${dRot.value} ${dTr.value}`);
});

test('mul (the right operand first) matches scipy a * b, and equals the dual quaternion product', () => {
  const cRot = new Worst();
  const cTr = new Worst();
  const rows = csv('rigid_compose.csv');
  for (const r of rows) {
    const a = components(r, 'a_');
    const b = components(r, 'b_');
    const scale = Math.max(norm(num(r, 'a_tx', 'a_ty', 'a_tz')), norm(num(r, 'b_tx', 'b_ty', 'b_tz')));
    const [er, et] = matrixError(a.mul(b), r);
    cRot.see(er);
    cTr.see(rel(et, scale));
  }
  measured(`scipy compose (${rows.length} rows) rotation entries`, cRot.value);
  measured('scipy compose translation (relative)', cTr.value);
  // Measured: 6.9e-16, 4.3e-16.
  assert.ok(cRot.value <= 7e-16 && cTr.value <= 4.5e-16, `${cRot.value} ${cTr.value}`);
});

test('mean (weighted and not) matches scipy', () => {
  const rows = csv('rigid_mean.csv');
  const mRot = new Worst();
  const mTr = new Worst();
  let groups = 0;
  for (let i = 0; i < rows.length; ) {
    const members = [];
    const weights = [];
    const weighted = rows[i].weighted === '1';
    let scale = 0;
    while (rows[i].role === 'in') {
      members.push(components(rows[i]));
      weights.push(Number(rows[i].weight));
      scale = Math.max(scale, norm(num(rows[i], 'tx', 'ty', 'tz')));
      i++;
    }
    const got = weighted ? RigidTransform.mean(members, weights) : RigidTransform.mean(members);
    const [tx, ty, tz, ...q] = num(rows[i], ...TQ);
    mRot.see(quatAngle(got.asPose().slice(3), q));
    mTr.see(rel(dist(got.translation, [tx, ty, tz]), scale));
    groups++;
    i++;
  }
  measured(`scipy mean (${groups} groups) rotation (rad)`, mRot.value);
  measured('scipy mean translation (relative)', mTr.value);
  // Measured: 1.5e-15 rad, 1.0e-16.
  assert.ok(mRot.value <= 1.6e-15 && mTr.value <= 1.1e-16, `${mRot.value} ${mTr.value}`);
});

// ------------------------------------------------------------------------------------ promises

const u = rng(20);
const randomTransform = () => {
  const t = [0, 0, 0].map(() => (u() - 0.5) * 10 ** (4 * u() - 1));
  return RigidTransform.fromComponents(t, Rotation.random(u));
};
const close = (a, b, tol, what) => assert.ok(dist(a, b) <= tol, `${what}: ${a} vs ${b}`);

test('a.mul(b) applies b first; inv undoes; points translate, directions do not', () => {
  for (let k = 0; k < 200; k++) {
    const a = randomTransform();
    const b = randomTransform();
    const p = [u() - 0.5, u() - 0.5, u() - 0.5].map((x) => 100 * x);
    const scale = Math.max(norm(a.translation), norm(b.translation), norm(p));
    close(a.mul(b).apply(p), a.apply(b.apply(p)), 8e-16 * 4 * scale, 'a.mul(b).apply(p)');
    close(a.inv().apply(a.apply(p)), p, 8e-16 * 4 * scale, 'a.inv() after a');
    close(a.apply(a.apply(p), { inverse: true }), p, 8e-16 * 4 * scale, 'apply inverse after apply');
    assert.ok(a.mul(a.inv()).equals(RigidTransform.identity(), 1e-15, 4e-16 * 4 * scale));
    // A direction turns with the rotation only; the difference of two points is a direction.
    assert.deepEqual(a.applyDirections(p), a.rotation.apply(p));
    assert.deepEqual(a.applyDirections(p, { inverse: true }), a.rotation.inv().apply(p));
    const q = [1, 2, 3];
    const d = a.apply(p).map((x, i) => x - a.apply(q)[i]);
    close(d, a.applyDirections(p.map((x, i) => x - q[i])), 8e-16 * 4 * scale, 'difference of points');
  }
  // The lecture's homogeneous matrix: a quarter turn about z, then 5 along x.
  const t = RigidTransform.fromMatrix([[0, -1, 0, 5], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
  assert.deepEqual(t.apply([1, 0, 0]), [5, 1, 0]);
  assert.deepEqual(t.applyDirections([1, 0, 0]), [0, 1, 0]);
});

test('matrices: row-major by default, columnMajor the transpose, 4 rows or 16 numbers, out filled', () => {
  for (let k = 0; k < 50; k++) {
    const a = randomTransform();
    const m = a.asMatrix();
    const c = a.asMatrix({ columnMajor: true });
    for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) assert.equal(c[4 * j + i], m[4 * i + j]);
    assert.deepEqual(m.slice(12), [0, 0, 0, 1]);
    assert.deepEqual([m[3], m[7], m[11]], a.translation);
    const rows = [m.slice(0, 4), m.slice(4, 8), m.slice(8, 12), m.slice(12)];
    const back = RigidTransform.fromMatrix(m);
    assert.deepEqual(RigidTransform.fromMatrix(rows).asPose(), back.asPose());
    assert.deepEqual(RigidTransform.fromMatrix(c, { columnMajor: true }).asPose(), back.asPose());
    assert.ok(back.equals(a, 2e-16 * 4, 0));
    const out = new Float32Array(16);
    assert.equal(a.asMatrix({ columnMajor: true }, out), out);
    assert.deepEqual(Array.from(out), Array.from(new Float32Array(c)));
  }
});

test('components, poses, glTF TRS, dual quaternions and exponential coordinates round-trip', () => {
  for (let k = 0; k < 100; k++) {
    const a = randomTransform();
    const { translation, rotation } = a.asComponents();
    assert.deepEqual(RigidTransform.fromComponents(translation, rotation).asPose(), a.asPose());
    const [x, y, z, qx, qy, qz, qw] = a.asPose();
    assert.deepEqual(a.asPose({ scalarFirst: true }), [x, y, z, qw, qx, qy, qz]);
    assert.deepEqual(RigidTransform.fromPose(a.asPose()).asPose(), a.asPose());
    assert.deepEqual(RigidTransform.fromPose(a.asPose({ scalarFirst: true }), { scalarFirst: true }).asPose(), a.asPose());
    assert.deepEqual(rotation.asQuat(), [qx, qy, qz, qw]);
    const node = a.asGltf();
    assert.deepEqual(node, { translation: [x, y, z], rotation: [qx, qy, qz, qw], scale: [1, 1, 1] });
    assert.deepEqual(RigidTransform.fromGltf(node).asPose(), a.asPose());
    assert.ok(RigidTransform.fromGltf({ matrix: a.asMatrix({ columnMajor: true }), name: 'n', mesh: 0 }).equals(a, 1e-15, 4e-16 * norm(a.translation)));
    assert.ok(RigidTransform.fromDualQuat(a.asDualQuat()).equals(a, 1e-15, 4e-16 * 2 * norm(a.translation)));
    const e = a.asExpCoords();
    assert.ok(norm(e.slice(0, 3)) <= Math.PI);
    assert.ok(RigidTransform.fromExpCoords(e).equals(a, 4e-15, 4e-15 * norm(a.translation)));
    assert.deepEqual(RigidTransform.fromRotation(rotation).asPose(), [0, 0, 0, qx, qy, qz, qw]);
    assert.deepEqual(RigidTransform.fromTranslation(translation).asPose(), [x, y, z, 0, 0, 0, 1]);
    assert.deepEqual(JSON.parse(JSON.stringify(a)), { translation: [x, y, z], rotation: [qx, qy, qz, qw] });
  }
  // glTF's defaults for missing properties; a quaternion is normalised like fromQuat.
  assert.deepEqual(RigidTransform.fromGltf({}).asPose(), [0, 0, 0, 0, 0, 0, 1]);
  assert.deepEqual(RigidTransform.fromGltf({ rotation: [0, 0, 2, 0] }).asPose(), [0, 0, 0, 0, 0, 1, 0]);
  assert.deepEqual(RigidTransform.fromPose([1, 2, 3, 0, 0, 0, 5]).asPose(), [1, 2, 3, 0, 0, 0, 1]);
  assert.equal(String(RigidTransform.identity()), 'RigidTransform(pose-xyzw: [0, 0, 0, 0, 0, 0, 1])');
  // A screw: half a turn about z while moving 1 along z takes (1, 0, 0) to (−1, 0, 1).
  const screw = RigidTransform.fromExpCoords([0, 0, Math.PI, 0, 0, 1]);
  close(screw.apply([1, 0, 0]), [-1, 0, 1], 4e-16, 'screw');
});

test('sclerp: exact ends, constant screw, the door on its hinge; interpolateDecoupled cuts across', () => {
  for (let k = 0; k < 100; k++) {
    const a = randomTransform();
    const b = randomTransform();
    assert.deepEqual(RigidTransform.sclerp(a, b, 0).asPose(), a.asPose());
    assert.deepEqual(RigidTransform.sclerp(a, b, 1).asPose(), b.asPose());
    const scale = Math.max(norm(a.translation), norm(b.translation));
    // Half the way twice is the whole way: a constant twist.
    const half = RigidTransform.sclerp(a, b, 0.5);
    const step = a.inv().mul(half);
    assert.ok(a.mul(step).mul(step).equals(b, 1e-13, 1e-13 * scale), `k = ${k}`);
    // The rotations of the two interpolations agree.
    assert.ok(half.rotation.equals(RigidTransform.interpolateDecoupled(a, b, 0.5).rotation, 1e-14));
    assert.ok(RigidTransform.sclerp(a, b, 0.5).equals(a.mul(a.inv().mul(b).pow(0.5)), 1e-14, 1e-14 * scale));
  }
  const hinge = [0, 1, 0];
  const r = Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2);
  const rh = r.apply(hinge);
  const open = RigidTransform.fromComponents(hinge.map((x, i) => x - rh[i]), r);
  const closed = RigidTransform.identity();
  for (const t of [0.25, 0.5, 0.75]) {
    const screw = RigidTransform.sclerp(closed, open, t).apply([0, 0, 0]);
    const line = RigidTransform.interpolateDecoupled(closed, open, t).apply([0, 0, 0]);
    assert.ok(Math.abs(dist(screw, hinge) - 1) <= 4e-16, `corner on the circle at t = ${t}`);
    assert.ok(dist(line, hinge) < 0.99, `decoupled inside the circle at t = ${t}`);
  }
  const d = RigidTransform.interpolateDecoupled(closed, open, 0.5);
  assert.deepEqual(d.translation, open.translation.map((x) => x / 2));
});

test('pow: 0, 1, −1 exact; the square root squared', () => {
  for (let k = 0; k < 50; k++) {
    const a = randomTransform();
    assert.deepEqual(a.pow(0).asPose(), [0, 0, 0, 0, 0, 0, 1]);
    assert.deepEqual(a.pow(1).asPose(), a.asPose());
    assert.deepEqual(a.pow(-1).asPose(), a.inv().asPose());
    const h = a.pow(0.5);
    assert.ok(h.mul(h).equals(a, 1e-14, 1e-14 * norm(a.translation)));
  }
});

test('reexpress: translations permuted exactly, points map by the change of axes', () => {
  // A step 1 east with a left turn in ENU is, in NED, a step along +y with a turn about down.
  const enu = RigidTransform.fromComponents([1, 0, 0], Rotation.fromAxisAngle([0, 0, 1], 0.5));
  const ned = enu.reexpress({ frames: ['ENU', 'NED'] });
  assert.deepEqual(ned.translation.map((x) => x + 0), [0, 1, 0]); // −0 from the negated z
  assert.ok(ned.rotation.equals(Rotation.fromAxisAngle([0, 0, 1], -0.5), 1e-15));
  // ENU → NED swaps x and y and negates z: (C T Cᵀ)(C p) = C (T p).
  const C = ([x, y, z]) => [y, x, -z];
  for (let k = 0; k < 50; k++) {
    const a = randomTransform();
    const b = a.reexpress({ frames: ['ENU', 'NED'] });
    const [tx, ty, tz] = a.translation;
    assert.ok(b.translation.every((x, i) => Object.is(x, [ty, tx, -tz][i])), 'translation permuted and negated exactly');
    const p = [u() - 0.5, u() - 0.5, u() - 0.5];
    close(b.apply(C(p)), C(a.apply(p)), 8e-16 * Math.max(1, norm(a.translation)), 'C T Cᵀ');
  }
  // A ROS pose (FLU body in ENU world) in Unity: 3 m north and 1 m up, facing north.
  const ros = RigidTransform.fromComponents([0, 3, 1], Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2));
  const unity = ros.reexpress({ world: ['ENU', 'Unity'], body: ['FLU', 'Unity'] });
  assert.deepEqual(unity.translation, [0, 1, 3]);
  assert.ok(unity.rotation.equals(Rotation.identity(), 1e-15));
});

// ----------------------------------------------------------------------------------------- batch

const N = 3000; // more than one block (2048)
const ts = Array.from({ length: N }, randomTransform);
const poses64 = new Float64Array(ts.flatMap((t) => t.asPose()));
const pts64 = new Float64Array(3 * N).map(() => (u() - 0.5) * 200);
const at = (a, i, k) => Array.from(a.subarray(k * i, k * i + k));

test('applyTransforms on Float64Array: the object API bit for bit (points, directions, inverse, broadcast)', () => {
  const cases = [
    [{}, (t, p) => t.apply(p)],
    [{ inverse: true }, (t, p) => t.apply(p, { inverse: true })],
    [{ directions: true }, (t, p) => t.applyDirections(p)],
    [{ directions: true, inverse: true }, (t, p) => t.applyDirections(p, { inverse: true })],
  ];
  for (const [opts, one] of cases) {
    const got = rot.applyTransforms(poses64, pts64, opts);
    assert.ok(got instanceof Float64Array && got.length === 3 * N);
    for (let i = 0; i < N; i++) assert.deepEqual(at(got, i, 3), one(ts[i], at(pts64, i, 3)), `${JSON.stringify(opts)} element ${i}`);
    // One transform for all points, and one point for all transforms.
    const first = new Float64Array(poses64.subarray(0, 7));
    const a = rot.applyTransforms(first, pts64, opts);
    const b = rot.applyTransforms(poses64, new Float64Array(pts64.subarray(0, 3)), opts);
    for (let i = 0; i < N; i++) {
      assert.deepEqual(at(a, i, 3), one(ts[0], at(pts64, i, 3)));
      assert.deepEqual(at(b, i, 3), one(ts[i], at(pts64, 0, 3)));
    }
    // RigidTransform.apply on a typed array is the batch with one transform.
    const many = opts.directions ? ts[0].applyDirections(pts64, { inverse: opts.inverse === true }) : ts[0].apply(pts64, { inverse: opts.inverse === true });
    assert.deepEqual(Array.from(many), Array.from(a));
  }
  // Scalar-first poses, and `out` given (with or without options).
  const sf = new Float64Array(ts.flatMap((t) => t.asPose({ scalarFirst: true })));
  const out = new Float64Array(3 * N);
  assert.equal(rot.applyTransforms(sf, pts64, { scalarFirst: true }, out), out);
  assert.deepEqual(Array.from(out), Array.from(rot.applyTransforms(poses64, pts64)));
  const out2 = new Float64Array(3 * N);
  assert.equal(rot.applyTransforms(poses64, pts64, out2), out2);
  assert.deepEqual(Array.from(out2), Array.from(out));
  // Non-unit quaternions are normalised as fromPose does.
  const scaled = poses64.map((x, i) => (i % 7 >= 3 ? 3 * x : x));
  assert.deepEqual(Array.from(rot.applyTransforms(scaled, pts64)), Array.from(rot.applyTransforms(new Float64Array(ts.flatMap((t, i) => RigidTransform.fromPose(at(scaled, i, 7)).asPose())), pts64)));
  // Empty input.
  assert.equal(rot.applyTransforms(new Float64Array(0), new Float64Array(0)).length, 0);
});

test('applyTransforms on Float32Array runs the f32 path, within f32 bounds of the f64 results', () => {
  const poses32 = new Float32Array(poses64);
  const pts32 = new Float32Array(pts64);
  const exact32 = rot.applyTransforms(new Float64Array(poses32), new Float64Array(pts32));
  for (const opts of [{}, { inverse: true }, { directions: true }]) {
    const got = rot.applyTransforms(poses32, pts32, opts);
    assert.ok(got instanceof Float32Array);
    const want = rot.applyTransforms(new Float64Array(poses32), new Float64Array(pts32), opts);
    let worst = 0;
    for (let i = 0; i < N; i++) {
      const v = norm(at(pts32, i, 3));
      const scale = opts.directions ? v : Math.max(norm(at(poses32, i, 7).slice(0, 3)), v);
      worst = Math.max(worst, rel(dist(at(got, i, 3), at(want, i, 3)), scale));
    }
    measured(`Float32Array applyTransforms ${JSON.stringify(opts)} vs f64 on the same inputs (relative)`, worst);
    // Measured: 2.4e-7 (points), 2.8e-7 (inverse: p − t rounded first), 1.7e-7 (directions, relative to |v|).
    assert.ok(worst <= 3e-7, `${worst}`);
    assert.ok(worst > 0, 'the f32 path is not the f64 one');
  }
  assert.ok(exact32 instanceof Float64Array);
});

test('applyTransforms with WasmArrays: in place, the same numbers', () => {
  const p = WasmArray.f64(7 * N);
  const v = WasmArray.f64(3 * N);
  const o = WasmArray.f64(3 * N);
  p.array.set(poses64);
  v.array.set(pts64);
  assert.equal(rot.applyTransforms(p, v, { inverse: true }, o), o.array);
  assert.deepEqual(Array.from(o.array), Array.from(rot.applyTransforms(poses64, pts64, { inverse: true })));
  p.free();
  v.free();
  o.free();
});

// ------------------------------------------------------------------------------------ bad input

const t0 = RigidTransform.fromComponents([1, 2, 3], Rotation.fromRotvec([0.1, 0.2, 0.3]));
const identityRows = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/** [description, call, error class, message pattern] */
const bad = [
  ['new RigidTransform', () => new RigidTransform(), TypeError, /^RigidTransform: use a static constructor/],
  ['matrix of 15 numbers', () => RigidTransform.fromMatrix(identityRows.slice(1)), RangeError, /^RigidTransform\.fromMatrix: m must be 16 numbers or 4 rows of 4, got 15/],
  ['matrix row of 3', () => RigidTransform.fromMatrix([[1, 0, 0, 0], [0, 1, 0], [0, 0, 1, 0], [0, 0, 0, 1]]), RangeError, /m\[1\] must have 4 numbers, got 3/],
  ['projective last row', () => RigidTransform.fromMatrix([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -1, 1]), RangeError, /fromMatrix: m = .*: 4x4 matrix is not homogeneous \(last row off 0,0,0,1 by 1e0\)/],
  ['column-major read as rows', () => RigidTransform.fromMatrix(t0.asMatrix({ columnMajor: true })), RangeError, /not homogeneous/],
  ['reflection', () => RigidTransform.fromMatrix([-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), RangeError, /fromMatrix: .*reflection/],
  ['scaled rotation block', () => RigidTransform.fromMatrix([2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]), RangeError, /fromMatrix: .*not orthonormal/],
  ['NaN matrix entry', () => RigidTransform.fromMatrix([NaN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), RangeError, /fromMatrix: .*(NaN|finite)/i],
  ['misspelt option', () => RigidTransform.fromMatrix(identityRows, { colMajor: true }), TypeError, /^RigidTransform\.fromMatrix: unknown option "colMajor" \(known: columnMajor\)/],
  ['components: a quaternion for the rotation', () => RigidTransform.fromComponents([0, 0, 0], [0, 0, 0, 1]), TypeError, /^RigidTransform\.fromComponents: rotation must be a Rotation, got an array/],
  ['components: NaN translation', () => RigidTransform.fromComponents([0, NaN, 0], Rotation.identity()), RangeError, /^RigidTransform\.fromComponents: translation = \[0, NaN, 0\]/],
  ['translation of 2', () => RigidTransform.fromTranslation([1, 2]), RangeError, /^RigidTransform\.fromTranslation: translation must have 3 numbers, got 2/],
  ['translation infinite', () => RigidTransform.fromTranslation([Infinity, 0, 0]), RangeError, /^RigidTransform\.fromTranslation: /],
  ['fromRotation of a transform', () => RigidTransform.fromRotation(t0), TypeError, /^RigidTransform\.fromRotation: rotation must be a Rotation/],
  ['exp coords of 3', () => RigidTransform.fromExpCoords([1, 2, 3]), RangeError, /^RigidTransform\.fromExpCoords: e must have 6 numbers, got 3/],
  ['exp coords NaN', () => RigidTransform.fromExpCoords([0, 0, 0, 0, 0, NaN]), RangeError, /^RigidTransform\.fromExpCoords: e = /],
  ['dual quaternion of zero real part', () => RigidTransform.fromDualQuat([0, 0, 0, 0, 1, 0, 0, 0]), RangeError, /^RigidTransform\.fromDualQuat: dq = .*zero length/],
  ['dual quaternion of 7', () => RigidTransform.fromDualQuat([0, 0, 0, 1, 0, 0, 0]), RangeError, /dq must have 8 numbers, got 7/],
  ['dual quaternion option', () => RigidTransform.fromDualQuat([0, 0, 0, 1, 0, 0, 0, 0], { scalarfirst: true }), TypeError, /unknown option "scalarfirst"/],
  ['pose with zero quaternion', () => RigidTransform.fromPose([1, 2, 3, 0, 0, 0, 0]), RangeError, /^RigidTransform\.fromPose: pose = \[1, 2, 3, 0, 0, 0, 0\]: input has zero length/],
  ['pose of 6', () => RigidTransform.fromPose([1, 2, 3, 0, 0, 1]), RangeError, /pose must have 7 numbers, got 6/],
  ['pose with a string', () => RigidTransform.fromPose([1, '2', 3, 0, 0, 0, 1]), TypeError, /pose\[1\] must be a number, got string 2/],
  ['glTF scale 2', () => RigidTransform.fromGltf({ scale: [2, 1, 1] }), RangeError, /^RigidTransform\.fromGltf: .*a rigid transform has no scale \(scale off 1 by 1e0\)/],
  ['glTF mirror', () => RigidTransform.fromGltf({ scale: [-1, 1, 1] }), RangeError, /no scale \(scale off 1 by 2e0\)/],
  ['glTF matrix and TRS', () => RigidTransform.fromGltf({ matrix: identityRows, translation: [0, 0, 0] }), RangeError, /either matrix or translation\/rotation\/scale, not both/],
  ['glTF matrix with a scale', () => RigidTransform.fromGltf({ matrix: [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] }), RangeError, /^RigidTransform\.fromGltf: node\.matrix = .*not orthonormal/],
  ['glTF not an object', () => RigidTransform.fromGltf([0, 0, 0]), TypeError, /^RigidTransform\.fromGltf: node must be an object/],
  ['glTF rotation of 3', () => RigidTransform.fromGltf({ rotation: [0, 0, 1] }), RangeError, /node\.rotation must have 4 numbers, got 3/],
  ['asMatrix out of 9', () => t0.asMatrix(undefined, new Float64Array(9)), RangeError, /^RigidTransform\.asMatrix: out must have length 16, got 9/],
  ['asDualQuat option', () => t0.asDualQuat({ canonical: true }), TypeError, /^RigidTransform\.asDualQuat: unknown option "canonical"/],
  ['apply to 2 numbers', () => t0.apply([1, 2]), RangeError, /^RigidTransform\.apply: points must have 3 numbers, got 2/],
  ['apply to NaN', () => t0.apply([1, NaN, 2]), RangeError, /^RigidTransform\.apply: points = \[1, NaN, 2\]: /],
  ['apply option', () => t0.apply([1, 2, 3], { inverted: true }), TypeError, /^RigidTransform\.apply: unknown option "inverted" \(known: inverse\)/],
  ['apply typed array not a multiple of 3', () => t0.apply(new Float64Array(4)), RangeError, /^RigidTransform\.apply: points must hold 3 numbers per point, got length 4/],
  ['apply typed array, NaN inside', () => t0.apply(new Float32Array([0, 0, 0, 1, NaN, 0])), RangeError, /^RigidTransform\.apply: element 1 /],
  ['apply typed array, out of the other precision', () => t0.apply(new Float32Array(3), new Float64Array(3)), TypeError, /^RigidTransform\.apply: out must be a Float32Array/],
  ['applyDirections infinite', () => t0.applyDirections([Infinity, 0, 0]), RangeError, /^RigidTransform\.applyDirections: vectors = /],
  ['mul by a Rotation', () => t0.mul(Rotation.identity()), TypeError, /^RigidTransform\.mul: other must be a RigidTransform/],
  ['pow NaN', () => t0.pow(NaN), RangeError, /^RigidTransform\.pow: p = NaN: /],
  ['pow of a string', () => t0.pow('2'), TypeError, /^RigidTransform\.pow: p must be a number/],
  ['equals negative tolerance', () => t0.equals(t0, -1), RangeError, /^RigidTransform\.equals: rotationTolerance must be >= 0/],
  ['equals NaN translation tolerance', () => t0.equals(t0, 1e-8, NaN), RangeError, /translationTolerance must be >= 0/],
  ['sclerp infinite t', () => RigidTransform.sclerp(t0, t0, Infinity), RangeError, /^RigidTransform\.sclerp: t = Infinity: /],
  ['sclerp of a Rotation', () => RigidTransform.sclerp(t0, Rotation.identity(), 0.5), TypeError, /^RigidTransform\.sclerp: b must be a RigidTransform/],
  ['decoupled NaN t', () => RigidTransform.interpolateDecoupled(t0, t0, NaN), RangeError, /^RigidTransform\.interpolateDecoupled: t = NaN/],
  ['mean of none', () => RigidTransform.mean([]), RangeError, /^RigidTransform\.mean: 0 transforms: /],
  ['mean weights count', () => RigidTransform.mean([t0, t0], [1]), RangeError, /^RigidTransform\.mean: weights must have 2 numbers, got 1/],
  ['mean negative weight', () => RigidTransform.mean([t0, t0], [1, -1]), RangeError, /^RigidTransform\.mean: 2 transforms: /],
  ['mean of a non-transform', () => RigidTransform.mean([t0, Rotation.identity()]), TypeError, /^RigidTransform\.mean: transforms\[1\] must be a RigidTransform/],
  ['mean not an array', () => RigidTransform.mean(t0), TypeError, /^RigidTransform\.mean: transforms must be an array/],
  ['reexpress unknown frame', () => t0.reexpress({ frames: ['ENU', 'Mars'] }), RangeError, /^RigidTransform\.reexpress: frames\[1\] = "Mars"/],
  ['reexpress handedness', () => t0.reexpress({ world: ['ENU', 'Unity'], body: ['FLU', 'FLU'] }), RangeError, /^RigidTransform\.reexpress: .*differ in handedness/],
  ['reexpress malformed', () => t0.reexpress('ENU'), TypeError, /^RigidTransform\.reexpress: change must be/],
  ['batch: plain arrays', () => rot.applyTransforms([0, 0, 0, 0, 0, 0, 1], [1, 2, 3]), TypeError, /^applyTransforms: transforms must be a Float32Array/],
  ['batch: mixed precision', () => rot.applyTransforms(new Float64Array(7), new Float32Array(3)), TypeError, /^applyTransforms: points must be a Float64Array like the first input/],
  ['batch: poses not a multiple of 7', () => rot.applyTransforms(new Float64Array(8), new Float64Array(3)), RangeError, /^applyTransforms: transforms must hold 7 numbers per pose, got length 8/],
  ['batch: counts', () => rot.applyTransforms(new Float64Array(14), new Float64Array(9)), RangeError, /^applyTransforms: transforms and points must each hold one element or as many as the other: got 2 transforms and 3 points/],
  ['batch: option', () => rot.applyTransforms(new Float64Array(7), new Float64Array(3), { direction: true }), TypeError, /^applyTransforms: unknown option "direction" \(known: inverse, directions, scalarFirst\)/],
  ['batch: out length', () => rot.applyTransforms(poses64, pts64, new Float64Array(3)), RangeError, /^applyTransforms: out must have length 9000, got 3/],
];

test('bad input: TypeError or RangeError naming the call, and the module keeps working', () => {
  const want = t0.mul(t0).asPose();
  for (const [what, call, type, pattern] of bad) {
    assert.throws(call, (e) => e.constructor === type && pattern.test(e.message), what);
    assert.deepEqual(t0.mul(t0).asPose(), want, `after ${what}`);
  }
  console.log(`bad input: ${bad.length} cases`);
});

test('applyTransforms names the refused element, in any block of a large batch', () => {
  for (const F of [Float32Array, Float64Array]) {
    for (const i of [0, 5, 2047, 2048, N - 1]) {
      const p = new F(poses64);
      p.fill(0, 7 * i + 3, 7 * i + 7);
      assert.throws(() => rot.applyTransforms(p, new F(pts64)), (e) => e instanceof RangeError && e.message.startsWith(`applyTransforms: element ${i} (transforms[${7 * i}..${7 * i + 7}] = [`) && /zero length/.test(e.message));
      const v = new F(pts64);
      v[3 * i + 2] = NaN;
      assert.throws(() => rot.applyTransforms(new F(poses64), v), (e) => e instanceof RangeError && e.message.startsWith(`applyTransforms: element ${i} `) && /NaN/.test(e.message));
      const inf = new F(poses64);
      inf[7 * i] = -Infinity;
      assert.throws(() => rot.applyTransforms(inf, new F(pts64)), (e) => e instanceof RangeError && e.message.startsWith(`applyTransforms: element ${i} `));
    }
  }
});

test('memory: 10⁵ transforms and their operations leave wasm memory unchanged', () => {
  const before = rot.wasmMemoryBytes();
  let acc = RigidTransform.identity();
  const step = RigidTransform.fromExpCoords([0.001, 0.002, 0.003, 0.01, 0, 0]);
  for (let i = 0; i < 1e5; i++) acc = acc.mul(step).inv().inv();
  assert.ok(acc.equals(step.pow(1e5), 1e-9, 1e-9 * norm(acc.translation)));
  assert.equal(rot.wasmMemoryBytes(), before);
});
