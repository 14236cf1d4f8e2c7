// Named frames (reexpress), swing-twist, Davenport angles and modified Rodrigues parameters:
// hand-checked cases (PX4 → ROS, ROS → Unity, glTF → Unreal), every pair of named frames
// against the matrix form, and scipy's reference vectors (crates/rot-core/tests/reference).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { angleDiff, csv, measured, num, rng, rot } from './util.mjs';

const { Rotation } = rot;
const close = (a, b, tol, msg) => {
  assert.equal(a.length, b.length, msg);
  a.forEach((v, i) => assert.ok(Math.abs(v - b[i]) <= tol, `${msg ?? ''} [${i}] ${v} vs ${b[i]} (tol ${tol})`));
};

// The named frames, written out here by hand: where x, y, z point in the reference
// (forward/north +x, left/west +y, up +z; east is right, −y).
const F = [1, 0, 0], B = [-1, 0, 0], L = [0, 1, 0], R = [0, -1, 0], U = [0, 0, 1], D = [0, 0, -1];
const FRAMES = {
  ENU: [R, F, U], NED: [F, R, D], NWU: [F, L, U], FLU: [F, L, U], FRD: [F, R, D], RDF: [R, D, F],
  RUB: [R, U, B], Unity: [R, U, F], Unreal: [F, R, U], glTF: [L, U, F], Blender: [L, B, U],
};
const NAMES = Object.keys(FRAMES);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
/** The change of basis from frame `s` to frame `t` as rows: C[i][j] = t_i · s_j. */
const change = (s, t) => FRAMES[t].map((ti) => FRAMES[s].map((sj) => dot(ti, sj)));
const det = (m) =>
  m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
const rows = (flat) => [flat.slice(0, 3), flat.slice(3, 6), flat.slice(6, 9)];
const mul3 = (a, b) => a.map((r) => [0, 1, 2].map((j) => r[0] * b[0][j] + r[1] * b[1][j] + r[2] * b[2][j]));
const tr = (m) => [0, 1, 2].map((i) => [m[0][i], m[1][i], m[2][i]]);
/** `C_w M C_bᵀ` of the rotation `r` (rows). */
const sandwich = (cw, r, cb) => mul3(mul3(cw, rows(r.asMatrix())), tr(cb));
const maxDiff = (a, b) => Math.max(...a.flat().map((v, i) => Math.abs(v - b.flat()[i])));

test('PX4 (NED world, FRD body) to ROS (ENU, FLU): nose east is ROS yaw 0, as mavros does it', () => {
  const px4ToRos = { world: ['NED', 'ENU'], body: ['FRD', 'FLU'] };
  const east = Rotation.fromEuler('ZYX', [90, 0, 0], { degrees: true }); // PX4 yaw 90°
  const ros = east.reexpress(px4ToRos);
  assert.ok(ros.equals(Rotation.identity(), 3e-16), `${ros}`);
  // Yaw 30° (nose 30° east of north), pitch 10° up, roll 5° right wing down, in PX4 terms, is
  // in ROS yaw 60° (from east, counter-clockwise), pitch −10° (ROS pitch down is positive),
  // roll 5°.
  const px4 = Rotation.fromEuler('ZYX', [30, 10, 5], { degrees: true });
  close(px4.reexpress(px4ToRos).asEuler('ZYX', { degrees: true }), [60, -10, 5], 1e-13);
  // The same through the options of a constructor and of a view.
  const q = px4.asQuat();
  assert.ok(Rotation.fromQuat(q, { reexpress: px4ToRos }).equals(px4.reexpress(px4ToRos), 0));
  close(px4.asEuler('ZYX', { degrees: true, reexpress: px4ToRos }), [60, -10, 5], 1e-13);
  // And back.
  assert.ok(px4.reexpress(px4ToRos).reexpress({ world: ['ENU', 'NED'], body: ['FLU', 'FRD'] }).equals(px4, 4e-16));
});

test('ROS (ENU world, FLU body) to Unity: facing north is the identity, Unity +z north', () => {
  const rosToUnity = { world: ['ENU', 'Unity'], body: ['FLU', 'Unity'] };
  const north = Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2);
  assert.ok(north.reexpress(rosToUnity).equals(Rotation.identity(), 3e-16));
  // ENU → Unity as an operator (a turn about ENU up seen in Unity's axes): about Unity's y,
  // with the sign flipped because the handedness changes.
  const turn = Rotation.fromAxisAngle([0, 0, 1], 0.7);
  const unity = turn.reexpress({ frames: ['ENU', 'Unity'] });
  assert.ok(unity.equals(Rotation.fromAxisAngle([0, 1, 0], -0.7), 3e-16), `${unity}`);
  // A frame of direction letters: Unity's world with its x axis north (z then points west).
  // The body's forward (Unity +z) points north (+x of that world): +90° about y.
  const xNorth = north.reexpress({ world: ['ENU', 'NUW'], body: ['FLU', 'Unity'] });
  assert.ok(xNorth.equals(Rotation.fromAxisAngle([0, 1, 0], Math.PI / 2), 1e-15), `${xNorth}`);
  close(xNorth.apply([0, 0, 1]), [1, 0, 0], 3e-16);
});

test('a glTF node rotation in Unreal: a turn about glTF up is a turn about Unreal z, sign flipped', () => {
  const node = Rotation.fromAxisAngle([0, 1, 0], 0.5);
  assert.ok(node.reexpress({ frames: ['glTF', 'Unreal'] }).equals(Rotation.fromAxisAngle([0, 0, 1], -0.5), 3e-16));
  assert.ok(node.reexpress({ frames: ['three.js', 'unreal'] }).equals(Rotation.fromAxisAngle([0, 0, 1], -0.5), 3e-16));
});

test('every pair of named frames: operator C R Cᵀ and attitude C_w R C_bᵀ match the matrix form', () => {
  const u = rng(19);
  const r = Rotation.random(u);
  let op = 0;
  for (const s of NAMES) {
    for (const t of NAMES) {
      const c = change(s, t);
      const got = rows(r.reexpress({ frames: [s, t] }).asMatrix());
      op = Math.max(op, maxDiff(got, sandwich(c, r, c)));
    }
  }
  let att = 0;
  let refused = 0;
  for (const fw of NAMES) {
    for (const tw of NAMES) {
      const cw = change(fw, tw);
      for (const fb of NAMES) {
        for (const tb of NAMES) {
          const cb = change(fb, tb);
          const spec = { world: [fw, tw], body: [fb, tb] };
          if (det(cw) !== det(cb)) {
            assert.throws(() => r.reexpress(spec), (e) => e instanceof RangeError && /^Rotation\.reexpress: world .*: invalid axes: the world and body changes differ in handedness/.test(e.message));
            refused++;
            continue;
          }
          att = Math.max(att, maxDiff(rows(r.reexpress(spec).asMatrix()), sandwich(cw, r, cb)));
        }
      }
    }
  }
  measured('reexpress operator vs C M Cᵀ, 121 pairs: worst matrix entry', op);
  measured(`reexpress attitude vs C_w M C_bᵀ, ${11 ** 4 - refused} pairs of pairs: worst matrix entry`, att);
  assert.ok(refused > 0);
  assert.ok(op <= 4.5e-16, `${op}`);
  assert.ok(att <= 4.5e-16, `${att}`);
});

test('the reexpress option on constructors and views is reexpress before or after', () => {
  const u = rng(5);
  const spec = { world: ['NED', 'ENU'], body: ['FRD', 'FLU'] };
  const op = { frames: ['RDF', 'RUB'] };
  for (let k = 0; k < 20; k++) {
    const r = Rotation.random(u);
    for (const x of [spec, op]) {
      const s = r.reexpress(x);
      assert.ok(Rotation.fromMatrix(r.asMatrix(), { reexpress: x }).equals(s, 1e-15));
      assert.ok(Rotation.fromRotvec(r.asRotvec(), { reexpress: x }).equals(s, 1e-15));
      const aa = r.asAxisAngle();
      assert.ok(Rotation.fromAxisAngle(aa.axis, aa.angle, { reexpress: x }).equals(s, 1e-15));
      assert.ok(Rotation.fromEuler('zxz', r.asEuler('zxz'), { reexpress: x }).equals(s, 1e-15));
      assert.ok(Rotation.fromMrp(r.asMrp(), { reexpress: x }).equals(s, 1e-15));
      assert.deepEqual(r.asQuat({ reexpress: x, scalarFirst: true }), s.asQuat({ scalarFirst: true }));
      assert.deepEqual(r.asMatrix({ reexpress: x, columnMajor: true }), s.asMatrix({ columnMajor: true }));
      assert.deepEqual(r.asRotvec({ reexpress: x }), s.asRotvec());
      assert.deepEqual(r.asAxisAngle({ reexpress: x }), s.asAxisAngle());
      assert.deepEqual(r.asEulerChecked('XYZ', { reexpress: x }), s.asEulerChecked('XYZ'));
      assert.deepEqual(r.asMrp({ reexpress: x }), s.asMrp());
      const axes = [[0, 0, 1], [0, 1, 0], [1, 0, 1]];
      assert.deepEqual(r.asDavenport(axes, 'extrinsic', { reexpress: x }), s.asDavenport(axes, 'extrinsic'));
    }
  }
});

test('frame misuse: TypeError for the wrong shape, RangeError for unknown frames, named by the call', () => {
  const r = Rotation.fromRotvec([0.1, 0.2, 0.3]);
  const cases = [
    [() => r.reexpress(), TypeError, /^Rotation\.reexpress: change must be \{ world: \[from, to\], body: \[from, to\] \} \(an attitude\) or \{ frames: \[from, to\] \} \(an operator\), got undefined/],
    [() => r.reexpress({ world: ['NED', 'ENU'] }), TypeError, /^Rotation\.reexpress: change must be .*, got no body/],
    [() => r.reexpress({ frames: ['NED', 'ENU'], body: ['FRD', 'FLU'] }), TypeError, /not both/],
    [() => r.reexpress({ frame: ['NED', 'ENU'] }), TypeError, /unknown key "frame" \(known: world, body, frames\)/],
    [() => r.reexpress({ frames: 'NED' }), TypeError, /frames must be \[from, to\], two frame names, got string NED/],
    [() => r.reexpress({ frames: ['NED'] }), RangeError, /frames must be \[from, to\], two frame names, got 1: \[NED\]/],
    [() => r.reexpress({ frames: ['NED', 3] }), TypeError, /frames\[1\] must be a frame name/],
    [() => r.reexpress({ frames: ['NED', 'XYZ'] }), RangeError, /^Rotation\.reexpress: frames\[1\] = "XYZ": invalid axes: a direction letter must be one of N S E W F B L R U D/],
    [() => r.reexpress({ frames: ['NED', 'NSU'] }), RangeError, /invalid axes: two axes point along the same line/],
    [() => r.reexpress({ frames: ['NED', 'NLU'] }), RangeError, /invalid axes: compass letters .* are mixed/],
    [() => r.reexpress({ frames: ['Mars', 'ENU'] }), RangeError, /frames\[0\] = "Mars": invalid axes: expected a frame name or three direction letters/],
    [() => r.reexpress({ world: ['ENU', 'Unity'], body: ['FLU', 'FLU'] }), RangeError, /^Rotation\.reexpress: world \[ENU, Unity\], body \[FLU, FLU\]: invalid axes: the world and body changes differ in handedness/],
    [() => Rotation.fromQuat([0, 0, 0, 1], { reexpress: { frames: ['ENU', 'Q'] } }), RangeError, /^Rotation\.fromQuat: reexpress\.frames\[1\] = "Q": invalid axes/],
    [() => Rotation.fromQuat([0, 0, 0, 1], { reexpress: 'ENU' }), TypeError, /^Rotation\.fromQuat: option reexpress must be an object, got string ENU/],
    [() => r.asQuat({ reexpress: null }), TypeError, /^Rotation\.asQuat: reexpress must be \{ world/],
    [() => r.asEuler('ZYX', { reexpress: { world: ['ENU', 'NED'], body: ['FLU', 'Unity'] } }), RangeError, /^Rotation\.asEuler: world .*differ in handedness/],
  ];
  for (const [call, kind, pattern] of cases) {
    assert.throws(call, (e) => e.constructor === kind && pattern.test(e.message), String(call));
  }
  assert.deepEqual(r.reexpress({ frames: ['ENU', 'ENU'] }).asQuat(), r.asQuat(), 'still working');
});

test('swing-twist: swing·twist (or twist·swing) rebuilds the rotation, the twist about the axis, the swing across it', () => {
  const u = rng(7);
  let rebuild = 0;
  let across = 0;
  let along = 0;
  for (let k = 0; k < 300; k++) {
    const r = Rotation.random(u);
    const axis = [u() - 0.5, u() - 0.5, u() - 0.5].map((x) => 3 * x);
    const n = Math.hypot(...axis);
    const st = r.swingTwist(axis);
    const ts = r.swingTwist(axis, { order: 'twistSwing' });
    assert.equal(st.degenerate, false);
    assert.deepEqual(ts.twist.asQuat(), st.twist.asQuat(), 'the twist is the same in both orders');
    rebuild = Math.max(rebuild, st.swing.mul(st.twist).angleTo(r), ts.twist.mul(ts.swing).angleTo(r));
    for (const s of [st.swing, ts.swing]) {
      const [x, y, z, w] = s.asQuat();
      assert.ok(w >= 0);
      across = Math.max(across, Math.abs(x * axis[0] + y * axis[1] + z * axis[2]) / n);
    }
    const [x, y, z] = st.twist.asQuat();
    const c = [y * axis[2] - z * axis[1], z * axis[0] - x * axis[2], x * axis[1] - y * axis[0]];
    along = Math.max(along, Math.hypot(...c) / n);
    assert.ok(Math.abs(st.twistAngle) <= Math.PI);
    assert.ok(Math.abs(Math.abs(st.twistAngle) - st.twist.magnitude()) <= 1e-15);
    assert.ok(Math.abs(r.swingTwist(axis, { degrees: true }).twistAngle - (st.twistAngle * 180) / Math.PI) <= 1e-12);
  }
  measured('swingTwist: worst rebuild (rad)', rebuild);
  measured('swingTwist: worst swing component along the axis', across);
  measured('swingTwist: worst twist component across the axis', along);
  assert.ok(rebuild <= 8e-16, `${rebuild}`); // rot-core's 7.1e-16, then one product
  assert.ok(across <= 4e-16, `${across}`);
  assert.ok(along <= 4e-16, `${along}`);
  // Hand-checked: a twist of 0.7 about z after a swing of 0.3 about x.
  const twist = Rotation.fromAxisAngle([0, 0, 1], 0.7);
  const swing = Rotation.fromAxisAngle([1, 0, 0], 0.3);
  const st = swing.mul(twist).swingTwist([0, 0, 2]);
  assert.ok(st.twist.equals(twist, 3e-16) && st.swing.equals(swing, 3e-16));
  assert.ok(Math.abs(st.twistAngle - 0.7) <= 2e-16);
  const ts = twist.mul(swing).swingTwist([0, 0, 1], { order: 'twistSwing' });
  assert.ok(ts.twist.equals(twist, 3e-16) && ts.swing.equals(swing, 3e-16));
  // A tiny twist keeps its relative accuracy.
  const tiny = Rotation.fromAxisAngle([0, 0, 1], 1e-20).swingTwist([0, 0, 1]);
  assert.ok(Math.abs(tiny.twistAngle / 1e-20 - 1) <= 4e-16, `${tiny.twistAngle}`);
});

test('swing-twist degenerate case: the axis turned by a half-turn has no twist', () => {
  const r = Rotation.fromAxisAngle([1, 0, 0], Math.PI);
  const st = r.swingTwist([0, 0, 1]);
  assert.equal(st.degenerate, true);
  assert.equal(st.twistAngle, 0);
  assert.deepEqual(st.twist.asQuat(), [0, 0, 0, 1]);
  assert.ok(st.swing.equals(r, 0));
  const near = Rotation.fromAxisAngle([1, 0, 0], Math.PI - 1e-9).swingTwist([0, 0, 1]);
  assert.equal(near.degenerate, false);
  assert.ok(near.swing.mul(near.twist).equals(Rotation.fromAxisAngle([1, 0, 0], Math.PI - 1e-9), 1e-15));
  assert.throws(() => r.swingTwist([0, 0, 0]), (e) => e instanceof RangeError && /^Rotation\.swingTwist: axis = \[0, 0, 0\]: input has zero length/.test(e.message));
  assert.throws(() => r.swingTwist([0, NaN, 1]), (e) => e instanceof RangeError && /NaN or infinity/.test(e.message));
  assert.throws(() => r.swingTwist([0, 0, 1], { order: 'twist' }), (e) => e instanceof RangeError && /order must be 'swingTwist' or 'twistSwing', got "twist"/.test(e.message));
  assert.throws(() => r.swingTwist([0, 0, 1], { order: 1 }), (e) => e instanceof TypeError && /option order must be a string/.test(e.message));
});

const axesOf = (row) => [num(row, 'a1x', 'a1y', 'a1z'), num(row, 'a2x', 'a2y', 'a2z'), num(row, 'a3x', 'a3y', 'a3z')];
const frameOf = (row) => (row.order === 'e' ? 'extrinsic' : 'intrinsic');

test('fromDavenport matches scipy (random axes, wide angles, near gimbal lock)', () => {
  const rs = csv('davenport_from.csv');
  let worst = 0;
  for (const row of rs) {
    const got = Rotation.fromDavenport(axesOf(row), frameOf(row), num(row, 't1', 't2', 't3'));
    worst = Math.max(worst, got.angleTo(Rotation.fromQuat(num(row, 'x', 'y', 'z', 'w'))));
  }
  measured(`scipy from_davenport (${rs.length} rows): worst angle (rad)`, worst);
  assert.ok(worst <= 2.3e-15, `${worst}`);
});

test('asDavenport matches scipy away from gimbal lock, and rebuilds scipy rotations near it', () => {
  const rs = csv('davenport_to.csv');
  let angles = 0;
  for (const row of rs) {
    const q = Rotation.fromQuat(num(row, 'in_x', 'in_y', 'in_z', 'in_w'));
    const e = q.asDavenport(axesOf(row), frameOf(row));
    assert.equal(e.gimbalLock, false);
    num(row, 't1', 't2', 't3').forEach((t, i) => (angles = Math.max(angles, angleDiff(e.angles[i], t))));
    const deg = q.asDavenport(axesOf(row), frameOf(row), { degrees: true });
    close(deg.angles, e.angles.map((a) => (a * 180) / Math.PI), 1e-12);
  }
  let rebuild = 0;
  let locked = 0;
  for (const row of csv('davenport_from.csv')) {
    const q = Rotation.fromQuat(num(row, 'x', 'y', 'z', 'w'));
    const e = q.asDavenport(axesOf(row), frameOf(row));
    locked += e.gimbalLock;
    rebuild = Math.max(rebuild, Rotation.fromDavenport(axesOf(row), frameOf(row), e.angles).angleTo(q));
  }
  measured(`scipy as_davenport (${rs.length} rows, >= 0.05 rad from lock): worst angle (rad)`, angles);
  measured(`asDavenport rebuild of scipy's rotations (${locked} locked): worst angle (rad)`, rebuild);
  assert.ok(angles <= 8e-15, `${angles}`);
  assert.ok(rebuild <= 1.5e-15, `${rebuild}`);
  assert.ok(locked > 0);
});

test('Davenport axes of a basis are Euler angles; gimbal lock is flagged; bad axes are refused', () => {
  const ypr = [0.3, -0.4, 1.2];
  const zyx = [[0, 0, 1], [0, 1, 0], [1, 0, 0]];
  assert.ok(Rotation.fromDavenport(zyx, 'intrinsic', ypr).equals(Rotation.fromEuler('ZYX', ypr), 3e-16));
  assert.ok(Rotation.fromDavenport(zyx, 'extrinsic', ypr).equals(Rotation.fromEuler('zyx', ypr), 3e-16));
  assert.ok(Rotation.fromDavenport(zyx, 'intrinsic', [30, 40, 50], { degrees: true }).equals(Rotation.fromEuler('ZYX', [30, 40, 50], { degrees: true }), 3e-16));
  const lock = Rotation.fromEuler('ZYX', [0.5, Math.PI / 2, 0.25]).asDavenport(zyx, 'intrinsic');
  assert.equal(lock.gimbalLock, true);
  assert.equal(lock.angles[2], 0);
  const cases = [
    [() => Rotation.fromDavenport([[0, 0, 1], [1, 0, 1], [1, 0, 0]], 'extrinsic', [0, 0, 0]), RangeError, /^Rotation\.fromDavenport: axes .* extrinsic, angles \[0, 0, 0\]: invalid axes: the middle Davenport axis must be perpendicular to the first and the third/],
    [() => Rotation.fromDavenport([[0, 0, 0], [0, 1, 0], [1, 0, 0]], 'extrinsic', [0, 0, 0]), RangeError, /input has zero length/],
    [() => Rotation.fromDavenport(zyx, 'extrinsic', [0, NaN, 0]), RangeError, /NaN or infinity/],
    [() => Rotation.fromDavenport(zyx, 'Extrinsic', [0, 0, 0]), RangeError, /^Rotation\.fromDavenport: frame must be 'intrinsic' or 'extrinsic', got "Extrinsic"/],
    [() => Rotation.fromDavenport(zyx, 1, [0, 0, 0]), TypeError, /frame must be 'intrinsic' or 'extrinsic', got number 1/],
    [() => Rotation.fromDavenport([[0, 0, 1], [0, 1, 0]], 'extrinsic', [0, 0, 0]), RangeError, /axes must be 3 axes of 3 numbers, got 2/],
    [() => Rotation.fromDavenport('zyx', 'extrinsic', [0, 0, 0]), TypeError, /axes must be an array of 3 axes of 3 numbers, got string zyx/],
    [() => Rotation.identity().asDavenport([[0, 0, 1], [0, 1, 0], [0, 1, 1]], 'intrinsic'), RangeError, /^Rotation\.asDavenport: axes .* intrinsic: invalid axes: the middle Davenport axis/],
  ];
  for (const [call, kind, pattern] of cases) {
    assert.throws(call, (e) => e.constructor === kind && pattern.test(e.message), String(call));
  }
});

test('fromMrp and asMrp match scipy (ties at π equal up to sign); shadows are the same rotation', () => {
  let from = 0;
  for (const row of csv('mrp_from.csv')) {
    from = Math.max(from, Rotation.fromMrp(num(row, 'px', 'py', 'pz')).angleTo(Rotation.fromQuat(num(row, 'x', 'y', 'z', 'w'))));
  }
  let to = 0;
  let ties = 0;
  for (const row of csv('mrp_to.csv')) {
    const q = num(row, 'in_x', 'in_y', 'in_z', 'in_w');
    const r = Rotation.fromQuat(q);
    const p = r.asMrp();
    const want = num(row, 'px', 'py', 'pz');
    assert.ok(Math.hypot(...p) <= 1 + 4.5e-16);
    let e = Math.hypot(...p.map((v, i) => v - want[i]));
    if (q[3] === 0) {
      e = Math.min(e, Math.hypot(...p.map((v, i) => v + want[i])));
      ties++;
    }
    to = Math.max(to, e);
    if (p.some((v) => v !== 0)) {
      const s = r.asMrp({ shadow: true });
      assert.ok(Math.hypot(...s) >= 1 - 4.5e-16);
      assert.ok(Rotation.fromMrp(s).equals(r, 1e-15), `${s}`);
    }
  }
  measured('scipy from_mrp: worst angle (rad)', from);
  measured(`scipy as_mrp (${ties} ties at π): worst |Δp|`, to);
  assert.ok(from <= 4.5e-16, `${from}`);
  assert.ok(to <= 3.4e-16, `${to}`);
  assert.ok(ties >= 3);
  // Hand-checked: 0.5 rad about z is tan(0.125) along z; exactly π about −y is +y (the tie).
  close(Rotation.fromAxisAngle([0, 0, 1], 0.5).asMrp(), [0, 0, Math.tan(0.125)], 2e-17);
  close(Rotation.fromQuat([0, -1, 0, 0]).asMrp(), [0, 1, 0], 0);
  close(Rotation.fromQuat([0, 1, 0, 0]).asMrp(), [0, 1, 0], 0);
  assert.ok(Rotation.fromMrp([0, 0, Math.tan(0.125)]).equals(Rotation.fromAxisAngle([0, 0, 1], 0.5), 3e-16));
  assert.ok(Rotation.fromMrp([1e300, 0, 0]).equals(Rotation.identity(), 1e-15));
  assert.throws(() => Rotation.identity().asMrp({ shadow: true }), (e) => e instanceof RangeError && /^Rotation\.asMrp: .*the identity has no shadow set/.test(e.message));
  assert.throws(() => Rotation.fromMrp([0, Infinity, 0]), (e) => e instanceof RangeError && /^Rotation\.fromMrp: p = \[0, Infinity, 0\]: input contains NaN or infinity/.test(e.message));
  assert.throws(() => Rotation.fromMrp([0, 0]), (e) => e instanceof RangeError && /p must have 3 numbers, got 2/.test(e.message));
});

test('Davenport and MRP round trips on random rotations', () => {
  const u = rng(23);
  let dav = 0;
  let mrp = 0;
  for (let k = 0; k < 300; k++) {
    const r = Rotation.random(u);
    const a1 = [u() - 0.5, u() - 0.5, u() - 0.5];
    const t = [u() - 0.5, u() - 0.5, u() - 0.5];
    // a2 perpendicular to a1, a3 perpendicular to a2.
    const c = [a1[1] * t[2] - a1[2] * t[1], a1[2] * t[0] - a1[0] * t[2], a1[0] * t[1] - a1[1] * t[0]];
    const a3 = [c[1] * t[2] - c[2] * t[1], c[2] * t[0] - c[0] * t[2], c[0] * t[1] - c[1] * t[0]];
    const axes = [a1, c, a3];
    for (const frame of ['intrinsic', 'extrinsic']) {
      const e = r.asDavenport(axes, frame);
      dav = Math.max(dav, Rotation.fromDavenport(axes, frame, e.angles).angleTo(r));
    }
    mrp = Math.max(mrp, Rotation.fromMrp(r.asMrp()).angleTo(r), Rotation.fromMrp(r.asMrp({ shadow: true })).angleTo(r));
  }
  measured('Davenport round trip, random axes: worst angle (rad)', dav);
  measured('MRP round trip (and shadow): worst angle (rad)', mrp);
  assert.ok(dav <= 1.5e-15, `${dav}`);
  assert.ok(mrp <= 8.3e-16, `${mrp}`);
});
