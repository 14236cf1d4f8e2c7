// Orientation over time in the package: angular velocity and the exact step, the quaternion
// derivative, the gyro integrators, Euler unwrapping, the C2 RotationSpline against scipy's
// reference vectors (crates/rot-core/tests/reference/spline_*.csv, scipy's algorithm iterated
// to convergence), and the glTF samplers against the specification's formulas written out here.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { csv, measured, num, quatAngle, rng, rot } from './util.mjs';

const { Rotation, RotationSpline, SquadSpline, integrateRates, integrateDeltaAngles, unwrapEuler, wrapEuler, sampleGltfRotation } = rot;
const EPS = 2 ** -52;

/** Hamilton product of [x, y, z, w] quaternions. */
function qmul([ax, ay, az, aw], [bx, by, bz, bw]) {
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}
const norm = (v) => Math.hypot(...v);
const sub = (a, b) => a.map((x, i) => x - b[i]);

/** The keys of the scipy cases, by case number. */
function cases(file) {
  const byCase = new Map();
  for (const r of csv(file)) {
    if (!byCase.has(r.case)) byCase.set(r.case, { times: [], keys: [] });
    const c = byCase.get(r.case);
    c.times.push(Number(r.t));
    c.keys.push(Rotation.fromQuat(num(r, 'x', 'y', 'z', 'w')));
  }
  return byCase;
}

test('angularVelocity inverts integrate in both frames; world = a · body', () => {
  const rand = rng(7);
  let worst = 0;
  for (let k = 0; k < 500; k++) {
    const a = Rotation.random(rand);
    const scale = 10 ** (-8 + 8 * rand());
    const w = [rand() - 0.5, rand() - 0.5, rand() - 0.5].map((x) => x * scale);
    const dt = 0.001 + rand();
    for (const frame of ['body', 'world']) {
      const b = a.integrate(w, dt, { frame });
      const back = Rotation.angularVelocity(a, b, dt, { frame });
      // The quaternions carry rounding of ε each, so the rotation vector does: ε / dt in ω.
      worst = Math.max(worst, norm(sub(back, w)) / (EPS * (norm(w) + 1 / dt)));
    }
    const b = a.integrate(w, dt, { frame: 'body' });
    const world = Rotation.angularVelocity(a, b, dt, { frame: 'world' });
    const viaBody = a.apply(Rotation.angularVelocity(a, b, dt, { frame: 'body' }));
    assert.ok(norm(sub(world, viaBody)) <= 8 * EPS * (norm(w) + 1 / dt), `world ${world} vs a·body ${viaBody}`);
  }
  measured('angularVelocity(a, a.integrate(ω, dt)) vs ω, in units of ε (|ω| + 1/dt), |ω dt| from 1e-8 to 1', worst);
  assert.ok(worst <= 4, `${worst}`);
});

test('integrate is the exponential map: identity turned at ω for dt is fromRotvec(ω dt), also for tiny and large angles', () => {
  let worst = 0;
  for (const angle of [1e-12, 1e-6, 0.3, 2, 3.1, 10]) {
    const w = [0.6, -0.8, 0].map((x) => (x * angle) / 0.5);
    const r = Rotation.identity().integrate(w, 0.5, { frame: 'world' });
    worst = Math.max(worst, r.angleTo(Rotation.fromRotvec(w.map((x) => x * 0.5))));
    // Body and world steps differ by the frame: a·exp(ω_b) = exp(a ω_b)·a.
    const a = Rotation.fromEuler('ZYX', [0.4, -0.2, 1.1]);
    const body = a.integrate(w, 0.5, { frame: 'body' });
    const world = a.integrate(a.apply(w), 0.5, { frame: 'world' });
    worst = Math.max(worst, body.angleTo(world));
  }
  measured('integrate vs fromRotvec and body vs world step (rad)', worst);
  assert.ok(worst <= 4e-15, `${worst}`);
});

test('derivative is ½ q ω (body) and ½ ω q (world); angularVelocityFromDerivative inverts it', () => {
  const rand = rng(11);
  for (let k = 0; k < 200; k++) {
    const r = Rotation.random(rand);
    const w = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
    const q = r.asQuat();
    const body = qmul(q, [...w, 0]).map((x) => x / 2);
    const world = qmul([...w, 0], q).map((x) => x / 2);
    const db = r.derivative(w, { frame: 'body' });
    const dw = r.derivative(w, { frame: 'world' });
    assert.ok(norm(sub(db, body)) <= 4 * EPS && norm(sub(dw, world)) <= 4 * EPS, `${db} vs ${body}`);
    const [x, y, z, s] = db;
    assert.deepEqual(r.derivative(w, { frame: 'body', scalarFirst: true }), [s, x, y, z]);
    for (const frame of ['body', 'world']) {
      const back = r.angularVelocityFromDerivative(r.derivative(w, { frame }), { frame });
      assert.ok(norm(sub(back, w)) <= 8 * EPS, `${frame}: ${back} vs ${w}`);
    }
    assert.ok(norm(sub(r.angularVelocityFromDerivative([s, x, y, z], { frame: 'body', scalarFirst: true }), w)) <= 8 * EPS);
  }
});

// A motion whose attitude is known in closed form: q(t) = Rz(a t) · Rx(b t), so the body rate
// is ω(t) = Rx(b t)⁻¹ [0, 0, a] + [b, 0, 0] (coning-like: the rate axis turns in the body).
const A = 2.0;
const B = 3.0;
const exact = (t) => Rotation.fromRotvec([0, 0, A * t]).mul(Rotation.fromRotvec([B * t, 0, 0]));
function bodyRate(t) {
  const [x, y, z] = Rotation.fromRotvec([B * t, 0, 0]).inv().apply([0, 0, A]);
  return [x + B, y, z];
}
function rates(n, dt, F = Float64Array) {
  const out = new F(3 * n);
  for (let k = 0; k < n; k++) out.set(bodyRate(k * dt), 3 * k);
  return out;
}
function finalError(q, n, dt) {
  return quatAngle(Array.from(q.subarray(4 * (n - 1), 4 * n)), exact((n - 1) * dt).asQuat());
}

test('integrateRates: error orders of zeroOrderHold (1) and secondOrder (2) on a closed-form motion', () => {
  const err = {};
  for (const method of ['zeroOrderHold', 'secondOrder']) {
    err[method] = [1000, 2000].map((hz) => {
      const n = hz + 1; // one second
      return finalError(integrateRates(rates(n, 1 / hz), { rate: hz, method }), n, 1 / hz);
    });
    measured(`integrateRates ${method}, attitude error after 1 s at 1 kHz (rad)`, err[method][0]);
  }
  const zoh = err.zeroOrderHold[0] / err.zeroOrderHold[1];
  const so = err.secondOrder[0] / err.secondOrder[1];
  console.log(`error ratio for halving dt: zeroOrderHold ${zoh.toFixed(3)}, secondOrder ${so.toFixed(3)}`);
  assert.ok(zoh > 1.9 && zoh < 2.1, `zeroOrderHold is first order: ratio ${zoh}`);
  assert.ok(so > 3.8 && so < 4.2, `secondOrder is second order: ratio ${so}`);
});

test('integrateRates: rate, period and times give the same attitudes; initial and out are honoured; f32 path', () => {
  const n = 201;
  const dt = 1 / 200;
  const w = rates(n, dt);
  const initial = Rotation.fromEuler('ZYX', [0.5, 0.1, -0.3]);
  const byRate = integrateRates(w, { rate: 200, method: 'secondOrder', initial });
  const byPeriod = integrateRates(w, { period: dt, method: 'secondOrder', initial });
  const times = new Float64Array(n).map((_, k) => k * dt);
  const out = new Float64Array(4 * n);
  const byTimes = integrateRates(w, { times, method: 'secondOrder', initial }, out);
  assert.equal(byTimes, out);
  assert.deepEqual(byRate, byPeriod);
  let worst = 0;
  for (let k = 0; k < n; k++) worst = Math.max(worst, quatAngle(Array.from(byRate.subarray(4 * k, 4 * k + 4)), Array.from(byTimes.subarray(4 * k, 4 * k + 4))));
  assert.ok(worst <= 1e-13, `times vs rate: ${worst}`);
  assert.deepEqual(Array.from(byRate.subarray(0, 4)), initial.asQuat());
  // A constant rate is integrated exactly by both methods.
  const c = new Float64Array(3 * 101).map((_, i) => [0.3, -0.2, 0.9][i % 3]);
  for (const method of ['zeroOrderHold', 'secondOrder']) {
    const q = integrateRates(c, { rate: 100, method });
    assert.ok(quatAngle(Array.from(q.subarray(400, 404)), Rotation.fromRotvec([0.3, -0.2, 0.9]).asQuat()) <= 1e-14);
  }
  const q32 = integrateRates(rates(n, dt, Float32Array), { rate: 200, method: 'secondOrder', initial });
  assert.ok(q32 instanceof Float32Array);
  const e32 = finalError(q32, n, dt);
  const e64 = finalError(byRate, n, dt);
  measured('integrateRates f32 vs f64 path, final attitude error (rad)', Math.abs(e32 - e64));
  assert.ok(Math.abs(e32 - e64) <= 2e-6, `${e32} vs ${e64}`);
});

test('integrateDeltaAngles: coning correction beats the uncorrected sum on a closed-form motion', () => {
  const hz = 1000;
  const n = hz;
  const dt = 1 / hz;
  // Δθ_k = ∫ω over interval k, by composite Simpson (64 panels: exact to rounding here).
  const deltas = new Float64Array(3 * n);
  const m = 64;
  for (let k = 0; k < n; k++) {
    const acc = [0, 0, 0];
    for (let j = 0; j <= m; j++) {
      const wgt = j === 0 || j === m ? 1 : j % 2 ? 4 : 2;
      bodyRate((k + j / m) * dt).forEach((v, i) => (acc[i] += (wgt * v * dt) / (3 * m)));
    }
    deltas.set(acc, 3 * k);
  }
  const err = {};
  for (const method of ['uncorrected', 'coning']) {
    const q = integrateDeltaAngles(deltas, { method });
    err[method] = quatAngle(Array.from(q.subarray(4 * (n - 1), 4 * n)), exact(n * dt).asQuat());
    measured(`integrateDeltaAngles ${method}, attitude error after 1 s at 1 kHz (rad)`, err[method]);
  }
  assert.ok(err.coning < err.uncorrected / 100, `coning ${err.coning} vs uncorrected ${err.uncorrected}`);
  const q32 = integrateDeltaAngles(new Float32Array(deltas), { method: 'coning', initial: Rotation.identity() });
  assert.ok(q32 instanceof Float32Array && q32.length === 4 * n);
});

test('unwrapEuler makes yaw through ±180° and pitch through 90° continuous, same rotations; wrapEuler undoes it', () => {
  const n = 200;
  const quats = new Float64Array(4 * n);
  for (let k = 0; k < n; k++) {
    // Yaw turning steadily, pitch rising past 90° and back, some roll.
    const t = k / (n - 1);
    quats.set(Rotation.fromEuler('ZYX', [1 + 6 * t, 2.2 * Math.sin(Math.PI * t), 0.3]).asQuat(), 4 * k);
  }
  const canonical = rot.quatsToEuler('ZYX', quats);
  const un = unwrapEuler('ZYX', canonical);
  let jump = 0;
  let same = 0;
  for (let k = 0; k < n; k++) {
    const a = Array.from(un.subarray(3 * k, 3 * k + 3));
    same = Math.max(same, Rotation.fromEuler('ZYX', a).angleTo(Rotation.fromQuat(Array.from(quats.subarray(4 * k, 4 * k + 4)))));
    if (k > 0) for (let i = 0; i < 3; i++) jump = Math.max(jump, Math.abs(un[3 * k + i] - un[3 * k - 3 + i]));
  }
  let canonicalJump = 0;
  for (let k = 3; k < 3 * n; k++) canonicalJump = Math.max(canonicalJump, Math.abs(canonical[k] - canonical[k - 3]));
  measured('unwrapEuler: rotation change of the unwrapped triples (rad)', same);
  assert.ok(canonicalJump > 3, 'the canonical series jumps');
  assert.ok(jump < 0.1, `unwrapped series jumps by ${jump}`);
  assert.ok(same <= 1e-14, `${same}`);
  assert.ok(Math.max(...Array.from({ length: n }, (_, k) => un[3 * k + 1])) > Math.PI / 2 + 0.5, 'pitch continues past 90°');
  const back = wrapEuler('ZYX', un);
  let diff = 0;
  for (let k = 0; k < 3 * n; k++) diff = Math.max(diff, Math.abs(back[k] - canonical[k]));
  assert.ok(diff <= 1e-13, `wrapEuler(unwrapEuler(x)) vs x: ${diff}`);
  const deg = unwrapEuler('ZYX', canonical.map((x) => (x * 180) / Math.PI), { degrees: true });
  for (let k = 0; k < 3 * n; k++) assert.ok(Math.abs(deg[k] - (un[k] * 180) / Math.PI) <= 1e-11);
  const u32 = unwrapEuler('ZYX', new Float32Array(canonical));
  assert.ok(u32 instanceof Float32Array);
  for (let k = 0; k < 3 * n; k++) assert.ok(Math.abs(u32[k] - un[k]) <= 2e-5, `f32 ${k}: ${u32[k]} vs ${un[k]}`);
  // In place.
  const inPlace = new Float64Array(canonical);
  assert.equal(unwrapEuler('ZYX', inPlace, {}, inPlace), inPlace);
  assert.deepEqual(inPlace, un);
});

test('RotationSpline matches scipy RotationSpline iterated to convergence: 1e-12 rad, rates and accelerations 1e-10 relative', () => {
  const keys = cases('spline_keys.csv');
  const evals = new Map();
  for (const r of csv('spline_eval.csv')) {
    if (!evals.has(r.case)) evals.set(r.case, []);
    evals.get(r.case).push(r);
  }
  let rotErr = 0;
  let farErr = 0;
  let rateErr = 0;
  let accErr = 0;
  let stock = 0;
  let n = 0;
  for (const [c, rows] of evals) {
    const { times, keys: ks } = keys.get(c);
    const s = new RotationSpline(times, ks);
    assert.ok(s.residual <= 64 * EPS, `case ${c}: residual ${s.residual}`);
    const rateMax = Math.max(...rows.map((r) => norm(num(r, 'wx', 'wy', 'wz'))));
    // Accelerations relative to the largest of the case, or to the largest rate squared where
    // that is larger (with two keys the acceleration is 0 but for rounding).
    const accMax = Math.max(rateMax ** 2, ...rows.map((r) => norm(num(r, 'ax', 'ay', 'az'))));
    const [lo, hi] = [times[0], times[times.length - 1]];
    const ts = new Float64Array(rows.map((r) => Number(r.t)));
    const q = s.sample(ts);
    const w = s.angularRates(ts);
    const a = s.angularAccelerations(ts);
    rows.forEach((r, i) => {
      const t = ts[i];
      const at = s.at(t).asQuat();
      // Extrapolated: the end cubic's rotation vector grows as τ³, and its rounding with it.
      const e = quatAngle(at, num(r, 'x', 'y', 'z', 'w'));
      if (t >= lo && t <= hi) rotErr = Math.max(rotErr, e);
      else farErr = Math.max(farErr, e);
      rateErr = Math.max(rateErr, norm(sub(s.angularRate(t), num(r, 'wx', 'wy', 'wz'))) / rateMax);
      accErr = Math.max(accErr, norm(sub(s.angularAcceleration(t), num(r, 'ax', 'ay', 'az'))) / accMax);
      stock = Math.max(stock, quatAngle(at, num(r, 's_x', 's_y', 's_z', 's_w')));
      // The batch methods compute what the per-time calls do, bit for bit.
      assert.deepEqual(Array.from(q.subarray(4 * i, 4 * i + 4)), at);
      assert.deepEqual(Array.from(w.subarray(3 * i, 3 * i + 3)), s.angularRate(t));
      assert.deepEqual(Array.from(a.subarray(3 * i, 3 * i + 3)), s.angularAcceleration(t));
      n++;
    });
    // Float32Array times: the f64 results rounded to f32.
    const q32 = s.sample(new Float32Array(ts));
    const t32 = new Float32Array(ts);
    for (let i = 0; i < t32.length; i++) {
      assert.deepEqual(Array.from(q32.subarray(4 * i, 4 * i + 4)), s.at(t32[i]).asQuat().map(Math.fround));
    }
  }
  measured(`RotationSpline vs converged scipy (${n} points): rotation (rad)`, rotErr);
  measured('RotationSpline vs converged scipy, extrapolated: rotation (rad)', farErr);
  measured('RotationSpline vs converged scipy: rate (relative)', rateErr);
  measured('RotationSpline vs converged scipy: acceleration (relative)', accErr);
  measured('RotationSpline vs stock scipy (10 iterations): rotation (rad)', stock);
  assert.ok(rotErr <= 1e-12 && rateErr <= 1e-10 && accErr <= 1e-10, `${rotErr} ${rateErr} ${accErr}`);
  assert.ok(farErr <= 1e-10, `extrapolated: ${farErr}`);
});

test('SquadSpline is not scipy\'s RotationSpline (which is why the name moved)', () => {
  let worst = 0;
  for (const { times, keys } of cases('spline_keys.csv').values()) {
    const c2 = new RotationSpline(times, keys);
    const squad = new SquadSpline(times, keys);
    for (let k = 0; k + 1 < times.length; k++) {
      const t = (times[k] + times[k + 1]) / 2;
      worst = Math.max(worst, c2.at(t).angleTo(squad.at(t)));
    }
  }
  measured('SquadSpline vs RotationSpline on scipy\'s keys, mid-segment (rad)', worst);
  assert.ok(worst > 0.1, `${worst}`);
});

test('RotationSpline: clamped end rates are met; clamping to the mean rates gives the default spline; keys are hit', () => {
  const { times, keys } = cases('spline_keys.csv').values().next().value;
  const mean = new RotationSpline(times, keys);
  const last = times.length - 1;
  const first = mean.angularRate(times[0]);
  const end = mean.angularRate(times[last]);
  const clamped = new RotationSpline(times, keys, { endRates: { first, last: end } });
  let worst = 0;
  for (let t = times[0] - 0.2; t <= times[last] + 0.2; t += 0.01) worst = Math.max(worst, clamped.at(t).angleTo(mean.at(t)));
  assert.ok(worst <= 1e-12, `${worst}`);
  const other = new RotationSpline(times, keys, { endRates: { first: [0, 0, 1], last: [1, 0, 0] } });
  assert.ok(norm(sub(other.angularRate(times[0]), [0, 0, 1])) <= 1e-12);
  assert.ok(norm(sub(other.angularRate(times[last]), [1, 0, 0])) <= 1e-12);
  keys.forEach((k, i) => assert.ok(other.at(times[i]).angleTo(k) <= 1e-15, `key ${i}`));
  assert.equal(other.length, keys.length);
});

test('RotationSpline through the keys where scipy\'s fixed point diverges: built by Newton, or refused with the residual', () => {
  let built = 0;
  for (const [c, { times, keys }] of cases('spline_diverged_keys.csv')) {
    try {
      const s = new RotationSpline(times, keys);
      assert.ok(s.residual <= 64 * EPS, `case ${c}: residual ${s.residual}`);
      keys.forEach((k, i) => assert.ok(s.at(times[i]).angleTo(k) <= 1e-12));
      built++;
    } catch (e) {
      assert.ok(e instanceof RangeError && /did not converge/.test(e.message), `case ${c}: ${e}`);
    }
  }
  console.log(`diverged scipy cases built by RotationSpline: ${built}`);
});

// glTF 2.0 Appendix C, written out: slerp the short way, and the Hermite cubic of the four
// components with the tangents scaled by the key interval, normalised.
function specSlerp(a, b, t) {
  const d = a.reduce((s, x, i) => s + x * b[i], 0);
  const s = d < 0 ? -1 : 1;
  const ang = Math.acos(Math.min(1, Math.abs(d)));
  if (ang < 1e-6) return normalize(a.map((x, i) => x + t * (s * b[i] - x)));
  return a.map((x, i) => (x * Math.sin(ang * (1 - t)) + s * b[i] * Math.sin(ang * t)) / Math.sin(ang));
}
const normalize = (v) => v.map((x) => x / norm(v));
function specCubic(vk, bk, vk1, ak1, td, t) {
  const t2 = t * t;
  const t3 = t2 * t;
  return normalize(vk.map((_, i) => (2 * t3 - 3 * t2 + 1) * vk[i] + td * (t3 - 2 * t2 + t) * bk[i] + (-2 * t3 + 3 * t2) * vk1[i] + td * (t3 - t2) * ak1[i]));
}

test('sampleGltfRotation: STEP, LINEAR (short way) and CUBICSPLINE as the specification defines them, clamped', () => {
  const rand = rng(5);
  const times = new Float32Array([0.5, 0.75, 1.5, 2.0]);
  const keys = [];
  for (let k = 0; k < 4; k++) {
    const q = Rotation.random(rand).asQuat();
    keys.push(k === 2 ? q.map((x) => -x) : q); // a sign flip between keys: LINEAR still goes the short way
  }
  const linear = new Float32Array(keys.flat());
  const tangents = Array.from({ length: 8 }, () => [rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5]);
  const cubic = new Float32Array(keys.flatMap((v, k) => [...tangents[2 * k], ...v, ...tangents[2 * k + 1]]));
  const f = (v) => Array.from(v, Math.fround);
  const ts = new Float32Array(Array.from({ length: 50 }, (_, i) => 0.3 + i * 0.04));
  const step = sampleGltfRotation('STEP', times, linear, ts);
  const lin = sampleGltfRotation('LINEAR', times, linear, ts);
  const cub = sampleGltfRotation('CUBICSPLINE', times, cubic, ts);
  let worst = 0;
  for (let i = 0; i < ts.length; i++) {
    const t = ts[i];
    const k = Math.max(0, Math.min(times.length - 2, times.findLastIndex((x) => x <= t)));
    const clampedLo = t <= times[0];
    const clampedHi = t >= times[times.length - 1];
    const u = (t - times[k]) / (times[k + 1] - times[k]);
    const want = {
      step: clampedHi ? keys[3] : keys[times.findLastIndex((x) => x <= t) < 0 ? 0 : times.findLastIndex((x) => x <= t)],
      linear: clampedLo ? keys[0] : clampedHi ? keys[3] : specSlerp(f(keys[k]), f(keys[k + 1]), u),
      cubic: clampedLo ? keys[0] : clampedHi ? keys[3] : specCubic(f(cubic.subarray(12 * k + 4, 12 * k + 8)), f(cubic.subarray(12 * k + 8, 12 * k + 12)),
        f(cubic.subarray(12 * (k + 1) + 4, 12 * (k + 1) + 8)), f(cubic.subarray(12 * (k + 1), 12 * (k + 1) + 4)), times[k + 1] - times[k], u),
    };
    for (const [name, got] of [['step', step], ['linear', lin], ['cubic', cub]]) {
      // Outputs are quaternions of the same rotation; for CUBICSPLINE the sign is the cubic's own.
      const g = Array.from(got.subarray(4 * i, 4 * i + 4));
      const w = normalize(want[name]);
      const e = name === 'cubic' ? norm(sub(g, w)) : quatAngle(g, w);
      worst = Math.max(worst, e);
      assert.ok(e <= 2e-6, `${name} at t = ${t}: ${g} vs ${w}`);
    }
  }
  measured('sampleGltfRotation vs the specification\'s formulas (f32)', worst);
  // One number t gives one quaternion; out is filled.
  const out = new Float32Array(4);
  assert.equal(sampleGltfRotation('LINEAR', times, linear, ts[7], out), out);
  assert.deepEqual(out, lin.subarray(28, 32));
  assert.deepEqual(sampleGltfRotation(undefined, times, linear, ts), lin, 'LINEAR is the default');
});

test('sampleGltfRotation: normalized Int16 and Int8 outputs decode as the specification says', () => {
  const times = new Float32Array([0, 1, 2]);
  const shorts = new Int16Array([0, 0, 0, 32767, 0, 23170, 0, 23170, -32768, 0, 0, 12]);
  const bytes = new Int8Array([0, 0, 0, 127, 0, 90, 0, 90, -128, 0, 0, 3]);
  const ts = new Float32Array([0, 0.3, 1, 1.7, 2.5]);
  for (const [ints, d] of [[shorts, 32767], [bytes, 127]]) {
    const decoded = new Float32Array(Array.from(ints, (c) => Math.max(c / d, -1)));
    for (const mode of ['STEP', 'LINEAR']) {
      const a = sampleGltfRotation(mode, times, ints, ts);
      const b = sampleGltfRotation(mode, times, decoded, ts);
      for (let i = 0; i < a.length; i++) assert.ok(Math.abs(a[i] - b[i]) <= 1e-7, `${mode} ${ints.constructor.name}: ${a} vs ${b}`);
    }
  }
});

test('the new calls refuse bad input with a TypeError or RangeError naming the call', () => {
  const r = Rotation.identity();
  const times = new Float32Array([0, 1]);
  const cases = [
    [() => Rotation.angularVelocity(r, r, 1), TypeError, /^Rotation\.angularVelocity: the frame of the angular velocity is required/],
    [() => Rotation.angularVelocity(r, r, 0, { frame: 'body' }), RangeError, /^Rotation\.angularVelocity: dt = 0: out of range/],
    [() => r.integrate([0, 0, 1], 0.1, { frame: 'fixed' }), RangeError, /^Rotation\.integrate: frame must be 'body' or 'world', got "fixed"/],
    [() => r.integrate([0, 0, NaN], 0.1, { frame: 'body' }), RangeError, /^Rotation\.integrate: .*NaN or infinity/],
    [() => r.derivative([0, 0, 1], { frame: 'body', scalar: true }), TypeError, /^Rotation\.derivative: unknown option "scalar"/],
    [() => new RotationSpline([0], [r]), RangeError, /^new RotationSpline: .*out of range/],
    [() => new RotationSpline([0, 1], [r, r], { endRates: { first: [0, 0, 1] } }), TypeError, /^new RotationSpline: endRates\.last must be an array of 3 numbers/],
    [() => new RotationSpline([0, 1], [r, r]).at(Infinity), RangeError, /^RotationSpline\.at: t = Infinity/],
    [() => new RotationSpline([0, 1], [r, r]).sample(new Float64Array([0, NaN])), RangeError, /^RotationSpline\.sample: times\[1\] = NaN/],
    [() => new RotationSpline([0, 1], [r, r]).angularRates([0.5]), TypeError, /^RotationSpline\.angularRates: times must be a Float32Array/],
    [() => integrateRates(new Float64Array(6), { rate: 100 }), TypeError, /^integrateRates: the method is required/],
    [() => integrateRates(new Float64Array(6), { method: 'euler', rate: 100 }), RangeError, /^integrateRates: method must be 'zeroOrderHold' or 'secondOrder'/],
    [() => integrateRates(new Float64Array(6), { method: 'secondOrder' }), RangeError, /^integrateRates: give exactly one of rate/],
    [() => integrateRates(new Float64Array(6), { method: 'secondOrder', times: new Float64Array([1, 1]) }), RangeError, /^integrateRates: .*strictly increasing/],
    [() => integrateRates(new Float64Array(6), { method: 'secondOrder', times: new Float32Array([0, 1]) }), TypeError, /^integrateRates: times must be a Float64Array/],
    [() => integrateRates(new Float64Array(5), { method: 'secondOrder', rate: 1 }), RangeError, /^integrateRates: rates must hold 3 numbers per rate sample/],
    [() => integrateDeltaAngles(new Float32Array([0, NaN, 0]), { method: 'coning' }), RangeError, /^integrateDeltaAngles: .*NaN or infinity/],
    [() => unwrapEuler('ZYQ', new Float64Array(3)), RangeError, /^unwrapEuler: sequence "ZYQ"/],
    [() => wrapEuler('ZYX', new Float64Array([0, Infinity, 0])), RangeError, /^wrapEuler: .*NaN or infinity/],
    [() => sampleGltfRotation('CUBIC', times, new Float32Array(8), 0), RangeError, /^sampleGltfRotation: interpolation must be/],
    [() => sampleGltfRotation('LINEAR', new Float32Array([1, 0]), new Float32Array([0, 0, 0, 1, 0, 0, 0, 1]), 0), RangeError, /^sampleGltfRotation: .*strictly increasing/],
    [() => sampleGltfRotation('CUBICSPLINE', new Float32Array([0]), new Float32Array(12).fill(1), 0), RangeError, /^sampleGltfRotation: .*at least two keys/],
    [() => sampleGltfRotation('LINEAR', times, new Float32Array([0, 0, 0, 0, 0, 0, 0, 1]), 0), RangeError, /^sampleGltfRotation: .*zero length/],
    [() => sampleGltfRotation('LINEAR', times, new Uint16Array(8), 0), TypeError, /^sampleGltfRotation: output must be a Float32Array, Int16Array or Int8Array/],
    [() => sampleGltfRotation('LINEAR', times, new Float32Array([0, 0, 0, 1, 0, 0, 0, 1]), NaN), RangeError, /^sampleGltfRotation: t = NaN/],
  ];
  for (const [call, type, pattern] of cases) {
    assert.throws(call, (e) => e.constructor === type && pattern.test(e.message), String(call));
  }
  // The module still works afterwards.
  assert.ok(r.integrate([0, 0, 1], 0.5, { frame: 'body' }).angleTo(Rotation.fromRotvec([0, 0, 0.5])) <= 1e-16);
});
