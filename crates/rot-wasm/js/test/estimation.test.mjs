// Orientation from measurements in the package: Rotation.alignVectors against scipy's reference
// vectors and exact cases, Rotation.fromGravityAndField against attitudes built by hand in NED
// and ENU, the Madgwick and Mahony filters against ahrs' reference runs
// (crates/rot-core/tests/reference), `run` against repeated `update`, and bad input (a refused
// sample leaves the filter unchanged).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { csv, measured, num, quatAngle, rng, rot } from './util.mjs';

const { Rotation, Madgwick, Mahony } = rot;
const EPS = 2 ** -52;
const norm = (v) => Math.hypot(...v);
/** Measured worst cases against scipy, rounded up (`measured` prints them). */
const WORST_ALIGN = { rot: 2.5e-14, rssd: 1e-11, sens: 1.5e-14, near: 1.2 }; // 1.66e-14, 7.43e-12, 1.19e-14, 0.92
const scale = (v, s) => v.map((x) => x * s);

/**
 * `n` well-spread vectors (Fibonacci points on the sphere, turned by a random rotation, lengths
 * from 0.5 to 2): sets whose attitude profile matrix is well conditioned.
 */
function randomVectors(rand, n) {
  const turn = Rotation.random(rand);
  return Array.from({ length: n }, (_, k) => {
    const z = 1 - (2 * (k + 0.5)) / n;
    const r = Math.sqrt(1 - z * z);
    const phi = 2.399963229728653 * k;
    return turn.apply([r * Math.cos(phi), r * Math.sin(phi), z].map((c) => c * (0.5 + 1.5 * rand())));
  });
}

/**
 * σ₁/(σ₂+σ₃) of `B = Σ aᵢ bᵢᵀ` (σ₃ with the sign of det B): the conditioning of the rotation,
 * in which the attainable error is ε·σ₁/(σ₂+σ₃). The singular values from the eigenvalues of
 * the symmetric BᵀB in closed form (Smith, 1961).
 */
function conditioning(a, b) {
  const B = [0, 1, 2].map((i) => [0, 1, 2].map((j) => a.reduce((sum, ai, k) => sum + ai[i] * b[k][j], 0)));
  const M = [0, 1, 2].map((i) => [0, 1, 2].map((j) => B[0][i] * B[0][j] + B[1][i] * B[1][j] + B[2][i] * B[2][j]));
  const q = (M[0][0] + M[1][1] + M[2][2]) / 3;
  const p1 = M[0][1] ** 2 + M[0][2] ** 2 + M[1][2] ** 2;
  const p = Math.sqrt(((M[0][0] - q) ** 2 + (M[1][1] - q) ** 2 + (M[2][2] - q) ** 2 + 2 * p1) / 6);
  const C = M.map((row, i) => row.map((v, j) => (v - (i === j ? q : 0)) / p));
  const detC = C[0][0] * (C[1][1] * C[2][2] - C[1][2] * C[2][1]) - C[0][1] * (C[1][0] * C[2][2] - C[1][2] * C[2][0]) + C[0][2] * (C[1][0] * C[2][1] - C[1][1] * C[2][0]);
  const phi = Math.acos(Math.max(-1, Math.min(1, detC / 2))) / 3;
  const l1 = q + 2 * p * Math.cos(phi);
  const l3 = q + 2 * p * Math.cos(phi + (2 * Math.PI) / 3);
  const l2 = 3 * q - l1 - l3;
  const detB = B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) - B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) + B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]);
  const [s1, s2, s3] = [l1, l2, l3].map((l) => Math.sqrt(Math.max(0, l)));
  return s1 / (s2 + Math.sign(detB) * s3);
}

test('alignVectors recovers the rotation of exactly rotated vectors, a = targets, b = sources', () => {
  const rand = rng(5);
  let worst = 0;
  let worstRad = 0;
  let rssd = 0;
  for (let k = 0; k < 200; k++) {
    const r = Rotation.random(rand);
    const n = 2 + (k % 9);
    const b = randomVectors(rand, n);
    const a = b.map((v) => r.apply(v));
    const found = Rotation.alignVectors(a, b);
    // The other order is the inverse rotation: scipy's order is kept, not (from, to).
    const back = Rotation.alignVectors(b, a);
    const err = Math.max(found.rotation.angleTo(r), back.rotation.angleTo(r.inv()));
    worst = Math.max(worst, err / (EPS * Math.max(1, conditioning(a, b))));
    worstRad = Math.max(worstRad, err);
    rssd = Math.max(rssd, found.rssd / norm(a.flat()), back.rssd / norm(b.flat()));
  }
  measured('alignVectors on exact well-spread sets (n = 2..10), both orders: worst angle / (ε·max(1, σ₁/(σ₂+σ₃)))', worst);
  measured('alignVectors on exact well-spread sets: worst angle to the truth (rad)', worstRad);
  measured('alignVectors on exact sets: worst rssd / |a|', rssd);
  // Measured 4.2 and 1.4e-15: rounding level, at the problem's own conditioning (the worst
  // angle, 1.0e-14 rad, is that of a pair with σ₁/(σ₂+σ₃) above 40).
  assert.ok(worst <= 5, `${worst}`);
  assert.ok(rssd <= 3e-15, `${rssd}`);
});

test('alignVectors takes nested vectors, flat numbers and typed arrays alike (the same bits)', () => {
  const rand = rng(9);
  const b = randomVectors(rand, 5);
  const a = b.map((v) => Rotation.fromRotvec([0.3, -0.2, 1]).apply(v).map((x, i) => x + 1e-3 * (i - 1)));
  const w = [1, 2, 0.5, 3, 1];
  const nested = Rotation.alignVectors(a, b, w);
  const variants = [
    Rotation.alignVectors(a.flat(), b.flat(), w),
    Rotation.alignVectors(new Float64Array(a.flat()), new Float64Array(b.flat()), new Float64Array(w)),
    Rotation.alignVectors(a.map((v) => new Float64Array(v)), b, w),
  ];
  for (const v of variants) {
    assert.deepEqual(v.rotation.asQuat(), nested.rotation.asQuat());
    assert.equal(v.rssd, nested.rssd);
    assert.deepEqual(Array.from(v.sensitivity), Array.from(nested.sensitivity));
  }
  assert.ok(nested.sensitivity instanceof Float64Array && nested.sensitivity.length === 9);
  // Weights scale-invariant in the rotation; rssd scales by √s.
  const scaled = Rotation.alignVectors(a, b, w.map((x) => 4 * x));
  assert.ok(scaled.rotation.angleTo(nested.rotation) <= 4 * EPS);
  assert.ok(Math.abs(scaled.rssd - 2 * nested.rssd) <= 8 * EPS * nested.rssd);
  // Unweighted is all weights 1.
  const ones = Rotation.alignVectors(a, b, [1, 1, 1, 1, 1]);
  const none = Rotation.alignVectors(a, b);
  assert.deepEqual(ones.rotation.asQuat(), none.rotation.asQuat());
  assert.equal(ones.rssd, none.rssd);
});

test('alignVectors: one pair is the smallest rotation, an infinite weight aligns its pair exactly; no sensitivity there', () => {
  const one = Rotation.alignVectors([[0, 2, 0]], [[1, 0, 0]]);
  assert.ok(one.rotation.angleTo(Rotation.fromAxisAngle([0, 0, 1], Math.PI / 2)) <= 4 * EPS, `${one.rotation}`);
  assert.equal(one.sensitivity, null);
  // The primary pair exactly, the secondary only fixes the turn about it.
  const a = [[0, 0, 1], [1, 0.2, 0]];
  const b = [[0, 1, 0], [0.3, 0, 1]];
  const inf = Rotation.alignVectors(a, b, [Infinity, 1]);
  assert.equal(inf.sensitivity, null);
  const moved = inf.rotation.apply(b[0]);
  assert.ok(norm(moved.map((x, i) => x - a[0][i])) <= 8 * EPS, `${moved}`);
});

// ------------------------------------------------------------------ against scipy's vectors

/** A CSV number, scipy's `inf` included. */
const real = (v) => (v === 'inf' ? Infinity : v === '-inf' ? -Infinity : Number(v));

/** The sets of align_pairs.csv / align_results.csv (crates/rot-core/tests/reference). */
function alignSets() {
  const sets = csv('align_results.csv').map((r) => ({ r, a: [], b: [], w: [] }));
  for (const p of csv('align_pairs.csv')) {
    const s = sets[Number(p.set)];
    s.a.push(...num(p, 'ax', 'ay', 'az'));
    s.b.push(...num(p, 'bx', 'by', 'bz'));
    s.w.push(real(p.w));
  }
  return sets;
}

/** The set's vectors' size: √(Σ wᵢ (|aᵢ|² + |bᵢ|²)) over the finite weights. */
function dataScale({ r, a, b, w }) {
  let sum = 0;
  w.forEach((wi, i) => {
    const weight = r.weighted === '1' ? (Number.isFinite(wi) ? wi : 0) : 1;
    sum += weight * (a[3 * i] ** 2 + a[3 * i + 1] ** 2 + a[3 * i + 2] ** 2 + b[3 * i] ** 2 + b[3 * i + 1] ** 2 + b[3 * i + 2] ** 2);
  });
  return Math.sqrt(sum);
}

test('alignVectors agrees with scipy: rotation, rssd and sensitivity on well-conditioned sets', () => {
  const worst = { rot: 0, rssd: 0, sens: 0 };
  let count = 0;
  for (const s of alignSets()) {
    const { r } = s;
    const cond = real(r.cond);
    if (!['random', 'inf', 'antiparallel'].includes(r.kind) || !(cond <= 1e3 || cond === Infinity)) continue;
    count++;
    const fit = Rotation.alignVectors(new Float64Array(s.a), s.b, r.weighted === '1' ? s.w : undefined);
    worst.rot = Math.max(worst.rot, quatAngle(fit.rotation.asQuat(), num(r, 'qx', 'qy', 'qz', 'qw')));
    const rssd = Number(r.rssd);
    // Relative to the rssd, or to the data where the rssd is at rounding level (an exact
    // antiparallel pair: scipy's 1e-16 against 0).
    const scale = Math.max(rssd, 1e-3 * dataScale(s));
    worst.rssd = Math.max(worst.rssd, scale > 0 ? Math.abs(fit.rssd - rssd) / scale : Math.abs(fit.rssd - rssd));
    assert.equal(fit.sensitivity !== null, r.sens === '1', `set ${r.set}: sensitivity present`);
    if (fit.sensitivity !== null) {
      const want = num(r, 's00', 's01', 's02', 's10', 's11', 's12', 's20', 's21', 's22');
      const big = Math.max(...want.map(Math.abs));
      worst.sens = Math.max(worst.sens, ...want.map((v, i) => Math.abs(fit.sensitivity[i] - v) / big));
    }
  }
  measured(`scipy align_vectors (${count} well-conditioned sets): worst rotation (rad)`, worst.rot);
  measured('scipy align_vectors: worst rssd, relative', worst.rssd);
  measured('scipy align_vectors: worst sensitivity, relative to its largest entry', worst.sens);
  assert.ok(count >= 350, `${count}`);
  // The required bounds are 1e-12 rad and 1e-10 relative; these are the measured values
  // rounded up (the same rot-core f64 code as its own test).
  assert.ok(worst.rot <= WORST_ALIGN.rot, `${worst.rot}`);
  assert.ok(worst.rssd <= WORST_ALIGN.rssd, `${worst.rssd}`);
  assert.ok(worst.sens <= WORST_ALIGN.sens, `${worst.sens}`);
});

test('alignVectors near degeneracy: within a small multiple of ε·σ₁/(σ₂+σ₃) of the truth, or refused past 1e-3', () => {
  let ours = 0;
  let theirs = 0;
  let refused = 0;
  let total = 0;
  for (const s of alignSets()) {
    const { r } = s;
    if (r.kind !== 'triad' && r.kind !== 'bunched') continue;
    total++;
    const unit = EPS * real(r.cond);
    const truth = num(r, 'true_qx', 'true_qy', 'true_qz', 'true_qw');
    let fit;
    try {
      fit = Rotation.alignVectors(s.a, s.b, r.weighted === '1' ? s.w : undefined);
    } catch (e) {
      assert.ok(e instanceof RangeError && /degenerate input/.test(e.message), `set ${r.set}: ${e.message}`);
      assert.ok(unit > 1e-3, `set ${r.set} refused at σ₁/(σ₂+σ₃) = ${r.cond}`);
      refused++;
      continue;
    }
    if (unit <= 1e-3) {
      ours = Math.max(ours, quatAngle(fit.rotation.asQuat(), truth) / unit);
      theirs = Math.max(theirs, quatAngle(num(r, 'qx', 'qy', 'qz', 'qw'), truth) / unit);
    }
  }
  measured(`near-degenerate sets (${total}, ${refused} refused): worst error / (ε·σ₁/(σ₂+σ₃)), ours`, ours);
  measured('near-degenerate sets: the same for scipy (reported, not asserted)', theirs);
  assert.ok(total >= 100 && ours <= WORST_ALIGN.near, `${ours}`);
});

// ------------------------------------------------------------------------- gravity and field

/** A body attitude and the readings it gives in the world axes: specific force up, a field. */
function readings(r, up, field) {
  const inv = r.inv();
  return { acc: inv.apply(scale(up, 9.81)), mag: inv.apply(field) };
}

test('fromGravityAndField: the identity for a level body facing north in NED and in ENU', () => {
  // NED: up is −z; the field points north and down (dip).
  const ned = Rotation.fromGravityAndField([0, 0, -9.81], [0.22, 0, 0.41], { world: 'NED' });
  assert.ok(ned.equals(Rotation.identity(), 4 * EPS), `${ned}`);
  // ENU: up is +z, north is +y, the field down is −z.
  const enu = Rotation.fromGravityAndField([0, 0, 9.81], [0, 0.22, -0.41], { world: 'ENU' });
  assert.ok(enu.equals(Rotation.identity(), 4 * EPS), `${enu}`);
});

test('fromGravityAndField recovers random attitudes in NED and ENU, with declination in radians and degrees', () => {
  const rand = rng(13);
  let worst = 0;
  for (let k = 0; k < 300; k++) {
    const r = Rotation.random(rand);
    const dec = 0.4 * (rand() - 0.5);
    const dip = 1.2 * (rand() - 0.5);
    // The field, `dec` east of north, `dip` below the horizon.
    const nedField = [Math.cos(dip) * Math.cos(dec), Math.cos(dip) * Math.sin(dec), Math.sin(dip)];
    const enuField = [nedField[1], nedField[0], -nedField[2]];
    const n = readings(r, [0, 0, -1], scale(nedField, 48));
    const e = readings(r, [0, 0, 1], scale(enuField, 48));
    const gotN = Rotation.fromGravityAndField(n.acc, n.mag, { world: 'NED', declination: dec });
    const gotE = Rotation.fromGravityAndField(e.acc, e.mag, { world: 'ENU', declination: (dec * 180) / Math.PI, degrees: true });
    worst = Math.max(worst, gotN.angleTo(r), gotE.angleTo(r));
  }
  measured('fromGravityAndField on exact readings, NED and ENU: worst angle to the truth (rad)', worst);
  assert.ok(worst <= 8e-16, `${worst}`); // 5.4e-16 measured
  // Without the declination the heading is off by exactly it, about the world's vertical.
  const dec = 0.25;
  const field = [Math.cos(0.9) * Math.cos(dec), Math.cos(0.9) * Math.sin(dec), Math.sin(0.9)];
  const off = Rotation.fromGravityAndField([0, 0, -1], field, { world: 'NED' });
  assert.ok(off.equals(Rotation.fromAxisAngle([0, 0, 1], -dec), 4 * EPS), `${off}`);
});

test('fromGravityAndField refuses a missing frame, zero and non-finite readings and a field along gravity', () => {
  const where = /^Rotation\.fromGravityAndField: /;
  const throwsT = (f) => assert.throws(f, (e) => e instanceof TypeError && where.test(e.message));
  const throwsR = (f) => assert.throws(f, (e) => e instanceof RangeError && where.test(e.message));
  throwsT(() => Rotation.fromGravityAndField([0, 0, -1], [1, 0, 0]));
  throwsT(() => Rotation.fromGravityAndField([0, 0, -1], [1, 0, 0], { frame: 'NED' }));
  throwsT(() => Rotation.fromGravityAndField([0, 0, -1], [1, 0, 0], { world: 3 }));
  throwsT(() => Rotation.fromGravityAndField('0,0,1', [1, 0, 0], { world: 'NED' }));
  throwsR(() => Rotation.fromGravityAndField([0, 0, -1], [1, 0, 0], { world: 'Mars' }));
  throwsR(() => Rotation.fromGravityAndField([0, 0, -1, 0], [1, 0, 0], { world: 'NED' }));
  throwsR(() => Rotation.fromGravityAndField([0, 0, 0], [1, 0, 0], { world: 'NED' }));
  throwsR(() => Rotation.fromGravityAndField([0, 0, -1], [0, 0, 0], { world: 'ENU' }));
  throwsR(() => Rotation.fromGravityAndField([0, NaN, -1], [1, 0, 0], { world: 'NED' }));
  throwsR(() => Rotation.fromGravityAndField([0, 0, -1], [1, 0, Infinity], { world: 'NED' }));
  throwsR(() => Rotation.fromGravityAndField([0, 0, -1], [0, 0, 3], { world: 'NED' }));
  throwsR(() => Rotation.fromGravityAndField([0, 0, -1], [1, 0, 0], { world: 'NED', declination: NaN }));
});

test('alignVectors refuses bad input with named TypeErrors and RangeErrors', () => {
  const where = /^Rotation\.alignVectors: /;
  const throwsT = (f) => assert.throws(f, (e) => e instanceof TypeError && where.test(e.message));
  const throwsR = (f) => assert.throws(f, (e) => e instanceof RangeError && where.test(e.message));
  const a = [[1, 0, 0], [0, 1, 0]];
  throwsT(() => Rotation.alignVectors('a', a));
  throwsT(() => Rotation.alignVectors(a, [[1, 0, 0], [0, '1', 0]]));
  throwsT(() => Rotation.alignVectors(a, a, 'weights'));
  throwsR(() => Rotation.alignVectors(a, [[1, 0, 0]]));
  throwsR(() => Rotation.alignVectors(a, [[1, 0, 0], [0, 1]]));
  throwsR(() => Rotation.alignVectors([1, 0, 0, 0], [1, 0, 0, 0]));
  throwsR(() => Rotation.alignVectors(a, a, [1]));
  throwsR(() => Rotation.alignVectors(a, a, [1, -1]));
  throwsR(() => Rotation.alignVectors(a, a, [Infinity, Infinity]));
  throwsR(() => Rotation.alignVectors(a, a, [1, NaN]));
  throwsR(() => Rotation.alignVectors([[NaN, 0, 0], [0, 1, 0]], a));
  throwsR(() => Rotation.alignVectors([], []));
  // Still works.
  assert.ok(Rotation.alignVectors(a, a).rotation.equals(Rotation.identity(), 4 * EPS));
});

// ----------------------------------------------------------------------------------- filters

/** A smooth synthetic recording: `n` samples of gyroscope, accelerometer, magnetometer (f64). */
function recording(n, seed) {
  const rand = rng(seed);
  const gyr = new Float64Array(3 * n);
  const acc = new Float64Array(3 * n);
  const mag = new Float64Array(3 * n);
  for (let k = 0; k < n; k++) {
    const t = k / 100;
    gyr.set([0.3 * Math.sin(t) + 0.01 * (rand() - 0.5), 0.2 * Math.cos(0.7 * t), 0.5 * Math.sin(0.3 * t + 1)], 3 * k);
    acc.set([0.3 * Math.sin(0.5 * t) + 0.05 * (rand() - 0.5), -0.2 + 0.05 * rand(), 9.8 + 0.1 * (rand() - 0.5)], 3 * k);
    mag.set([22 + rand(), 3 * Math.sin(t), -41 + rand()], 3 * k);
  }
  return { gyr, acc, mag };
}

const FILTERS = [
  ['Madgwick', () => new Madgwick({ gain: 0.1 }), () => new Madgwick({ gain: 0.1, step: 'exact', attitude: Rotation.fromRotvec([0.1, -0.2, 0.3]) })],
  ['Mahony', () => new Mahony({ kp: 0.8, ki: 0.2 }), () => new Mahony({ kp: 0.8, ki: 0.2, step: 'exact', bias: [0.01, -0.02, 0.005], attitude: Rotation.fromRotvec([0.1, -0.2, 0.3]) })],
];

/** The whole state of a filter, as numbers. */
const state = (f) => [...f.attitude.asQuat(), ...(f.bias ?? [])];

test('run equals update sample by sample, bit for bit (both filters, IMU and MARG, both steps)', () => {
  const n = 500;
  const { gyr, acc, mag } = recording(n, 3);
  for (const [name, ...makers] of FILTERS) {
    for (const make of makers) {
      for (const marg of [false, true]) {
        const byUpdate = make();
        const want = new Float64Array(4 * n);
        for (let k = 0; k < n; k++) {
          const s = [3 * k, 3 * k + 3];
          const q = marg
            ? byUpdate.update(gyr.subarray(...s), acc.subarray(...s), mag.subarray(...s), 0.01)
            : byUpdate.update(gyr.subarray(...s), acc.subarray(...s), 0.01);
          want.set(q.asQuat(), 4 * k);
        }
        const byRun = make();
        const got = marg ? byRun.run(gyr, acc, mag, 0.01) : byRun.run(gyr, acc, 0.01);
        assert.ok(got instanceof Float64Array && got.length === 4 * n);
        assert.deepEqual(Array.from(got), Array.from(want), `${name} ${marg ? 'MARG' : 'IMU'} ${byRun.step}`);
        assert.deepEqual(state(byRun), state(byUpdate), `${name}: the state after run`);
        // Into `out`, and continuing from the state a run left.
        const out = new Float64Array(4 * 10);
        const more = byRun.run(gyr.subarray(0, 30), acc.subarray(0, 30), marg ? mag.subarray(0, 30) : null, 0.01, out);
        assert.equal(more, out);
        byUpdate.update(gyr.subarray(0, 3), acc.subarray(0, 3), marg ? mag.subarray(0, 3) : undefined, 0.01);
        assert.deepEqual(Array.from(out.subarray(0, 4)), byUpdate.attitude.asQuat());
      }
    }
  }
});

test('the filters follow ahrs guards: zero gyroscope leaves the attitude, zero accelerometer skips the correction', () => {
  for (const [name, make] of FILTERS) {
    const f = make();
    f.update([0.1, 0.2, -0.1], [0.1, 0.2, 9.7], 0.01);
    const before = state(f);
    const q = f.update([0, 0, 0], [1, 2, 3], [4, 5, 6], 0.01);
    assert.deepEqual(state(f), before, `${name}: zero gyro`);
    assert.deepEqual(q.asQuat(), before.slice(0, 4));
    // Zero accelerometer: the gyroscope alone, which is Rotation's first-order step.
    const g = make();
    const w = [0.3, -0.2, 0.4];
    const a = g.update(w, [0, 0, 0], 0.01);
    const [x, y, z, s] = Rotation.identity().asQuat();
    const dq = Rotation.identity().derivative(w, { frame: 'body' });
    const raw = [x + 0.01 * dq[0], y + 0.01 * dq[1], z + 0.01 * dq[2], s + 0.01 * dq[3]];
    assert.ok(quatAngle(a.asQuat(), scale(raw, 1 / norm(raw))) <= 4 * EPS, `${name}: zero acc ${a}`);
  }
});

test('filters refuse bad samples with named errors and keep their state; gains are checked', () => {
  const good = [[0.1, 0.2, 0.3], [0, 0, 9.8], [20, 0, -40]];
  const { gyr, acc, mag } = recording(20, 4);
  for (const [name, make] of FILTERS) {
    const f = make();
    f.update(...good, 0.01);
    const before = state(f);
    const throwsT = (fn, call) => assert.throws(fn, (e) => e instanceof TypeError && e.message.startsWith(`${name}.${call}: `), `${name}.${call}`);
    const throwsR = (fn, call) => assert.throws(fn, (e) => e instanceof RangeError && e.message.startsWith(`${name}.${call}: `), `${name}.${call}`);
    throwsR(() => f.update([NaN, 0, 0], good[1], good[2], 0.01), 'update');
    throwsR(() => f.update(good[0], [0, Infinity, 0], 0.01), 'update');
    throwsR(() => f.update(good[0], good[1], [0, 0, NaN], 0.01), 'update');
    throwsR(() => f.update(...good, 0), 'update');
    throwsR(() => f.update(...good, -0.01), 'update');
    throwsR(() => f.update(...good, NaN), 'update');
    throwsR(() => f.update([1, 2], good[1], 0.01), 'update');
    throwsT(() => f.update(good[0], good[1], good[2]), 'update');
    throwsT(() => f.update('gyr', good[1], 0.01), 'update');
    throwsT(() => f.update(good[0], good[1], 'mag', 0.01), 'update');
    // A recording with one bad sample deep inside, or bad lengths: nothing is used, `out` untouched.
    const bad = gyr.slice();
    bad[31] = NaN;
    const out = new Float64Array(80).fill(7);
    throwsR(() => f.run(bad, acc, mag, 0.01, out), 'run');
    assert.ok(out.every((v) => v === 7));
    throwsR(() => f.run(gyr, acc.subarray(3), mag, 0.01), 'run');
    throwsR(() => f.run(gyr, acc, mag.subarray(0, 30), 0.01), 'run');
    throwsR(() => f.run(gyr.subarray(1), acc, 0.01), 'run');
    throwsR(() => f.run(gyr, acc, mag, 0), 'run');
    throwsR(() => f.run(gyr, acc, mag, 0.01, new Float64Array(3)), 'run');
    throwsT(() => f.run(new Float32Array(gyr), acc, mag, 0.01), 'run');
    throwsT(() => f.run(Array.from(gyr), acc, 0.01), 'run');
    throwsT(() => f.run(gyr, acc, mag, 0.01, new Float32Array(80)), 'run');
    throwsT(() => f.run(gyr, acc, mag), 'run');
    assert.deepEqual(state(f), before, `${name}: state after refusals`);
    // It still works, from where it was.
    const g = make();
    g.update(...good, 0.01);
    assert.deepEqual(f.update(...good, 0.01).asQuat(), g.update(...good, 0.01).asQuat());
  }
  const newT = (fn, cls) => assert.throws(fn, (e) => e instanceof TypeError && e.message.startsWith(`new ${cls}: `));
  const newR = (fn, cls) => assert.throws(fn, (e) => e instanceof RangeError && e.message.startsWith(`new ${cls}: `));
  newR(() => new Madgwick({ gain: -1 }), 'Madgwick');
  newR(() => new Madgwick({ gain: NaN }), 'Madgwick');
  newR(() => new Madgwick({ step: 'euler' }), 'Madgwick');
  newT(() => new Madgwick({ beta: 0.1 }), 'Madgwick');
  newT(() => new Madgwick({ attitude: [0, 0, 0, 1] }), 'Madgwick');
  newT(() => new Madgwick(0.1), 'Madgwick');
  newR(() => new Mahony({ kp: -1 }), 'Mahony');
  newR(() => new Mahony({ ki: Infinity }), 'Mahony');
  newR(() => new Mahony({ bias: [0, NaN, 0] }), 'Mahony');
  newR(() => new Mahony({ bias: [0, 0] }), 'Mahony');
  newT(() => new Mahony({ k_P: 1 }), 'Mahony');
  newT(() => new Mahony({ bias: 'zero' }), 'Mahony');
  // Defaults: ahrs' gains.
  assert.equal(new Madgwick().gain, 0.033);
  assert.equal(new Madgwick().step, 'firstOrder');
  const m = new Mahony();
  assert.deepEqual([m.kp, m.ki, ...m.bias], [1, 0.3, 0, 0, 0]);
  assert.ok(m.attitude.equals(Rotation.identity(), 0));
});

// --------------------------------------------------------------- against ahrs' reference runs

/** The recordings of ahrs_inputs.csv: per recording, Float64Arrays of gyr, acc, mag and the dts. */
function ahrsRecordings() {
  const recs = new Map();
  for (const r of csv('ahrs_inputs.csv')) {
    if (!recs.has(r.recording)) recs.set(r.recording, []);
    recs.get(r.recording).push(r);
  }
  return new Map(
    [...recs].map(([id, rows]) => [
      id,
      {
        dt: rows.map((r) => Number(r.dt)),
        gyr: new Float64Array(rows.flatMap((r) => num(r, 'gx', 'gy', 'gz'))),
        acc: new Float64Array(rows.flatMap((r) => num(r, 'ax', 'ay', 'az'))),
        mag: new Float64Array(rows.flatMap((r) => num(r, 'mx', 'my', 'mz'))),
      },
    ]),
  );
}

test('Madgwick and Mahony agree with ahrs 0.4.0 along whole runs (IMU and MARG, fixed and jittered rates)', () => {
  const recs = ahrsRecordings();
  const want = csv('ahrs_attitudes.csv');
  const worst = { q: 0, angle: 0, bias: 0 };
  let checked = 0;
  for (const run of csv('ahrs_runs.csv')) {
    const attitude = Rotation.fromQuat(num(run, 'q0w', 'q0x', 'q0y', 'q0z'), { scalarFirst: true });
    const make = () =>
      run.filter === 'madgwick'
        ? new Madgwick({ gain: Number(run.gain1), attitude })
        : new Mahony({ kp: Number(run.gain1), ki: Number(run.gain2), attitude, bias: num(run, 'b0x', 'b0y', 'b0z') });
    const rec = recs.get(run.recording);
    const marg = run.mode === 'marg';
    const n = rec.dt.length;
    // Sample by sample, each with its own dt (the jittered recording needs it).
    const f = make();
    const states = [];
    for (let k = 0; k < n; k++) {
      const s = [3 * k, 3 * k + 3];
      const q = f.update(rec.gyr.subarray(...s), rec.acc.subarray(...s), marg ? rec.mag.subarray(...s) : null, rec.dt[k]);
      states.push([q.asQuat({ scalarFirst: true }), f.bias ?? [0, 0, 0]]);
    }
    // A recording at a fixed rate in one call: the same attitudes.
    if (rec.dt.every((d) => d === rec.dt[0])) {
      const all = make().run(rec.gyr, rec.acc, marg ? rec.mag : null, rec.dt[0]);
      for (let k = 0; k < n; k++) {
        const [x, y, z, w] = all.subarray(4 * k, 4 * k + 4);
        assert.deepEqual([w, x, y, z], states[k][0], `run ${run.run}: run() at sample ${k}`);
      }
    }
    for (const e of want.filter((e) => e.run === run.run)) {
      const [q, b] = states[Number(e.k)];
      const qe = num(e, 'qw', 'qx', 'qy', 'qz');
      q.forEach((v, i) => (worst.q = Math.max(worst.q, Math.abs(v - qe[i]))));
      const toXyzw = ([w, x, y, z]) => [x, y, z, w];
      worst.angle = Math.max(worst.angle, quatAngle(toXyzw(q), toXyzw(qe)));
      num(e, 'bx', 'by', 'bz').forEach((v, i) => (worst.bias = Math.max(worst.bias, Math.abs(v - b[i]))));
      checked++;
    }
  }
  measured(`ahrs runs (${checked} reference attitudes): worst |q − q_ahrs| component`, worst.q);
  measured('ahrs runs: worst angle (rad)', worst.angle);
  measured('ahrs runs: worst bias component (rad/s)', worst.bias);
  assert.ok(checked > 6000, `${checked}`);
  // rot-core's f64 filters, the same numbers as its own test of them (there 7.4e-15, 1.8e-14
  // rad, 3.2e-15 rad/s): rounding-level agreement.
  assert.ok(worst.q <= 1.2e-14, `${worst.q}`);
  assert.ok(worst.angle <= 3e-14, `${worst.angle}`);
  assert.ok(worst.bias <= 5e-15, `${worst.bias}`);
});

test('with a magnetometer, Madgwick rests in NWU world axes and Mahony in ENU: a TRIAD start in them stays there', () => {
  const truth = Rotation.fromEuler('ZYX', [0.7, -0.2, 0.3]);
  const dip = 1.1;
  // Readings at rest of a body at `truth` in a z-up world with the field north and down.
  const up = [0, 0, 9.81];
  const moved = {};
  for (const [world, field] of [['NWU', [Math.cos(dip), 0, -Math.sin(dip)]], ['ENU', [0, Math.cos(dip), -Math.sin(dip)]]]) {
    const acc = truth.inv().apply(up);
    const mag = truth.inv().apply(field.map((x) => 48 * x));
    const start = Rotation.fromGravityAndField(acc, mag, { world });
    assert.ok(start.angleTo(truth) <= 4 * EPS);
    for (const [name, f] of [['Madgwick', new Madgwick({ gain: 0.041, attitude: start })], ['Mahony', new Mahony({ attitude: start })]]) {
      const n = 500;
      const gyr = new Float64Array(3 * n).fill(1e-12); // not exactly zero: the guard would skip the sample
      const all = f.run(gyr, new Float64Array(3 * n).map((_, i) => acc[i % 3]), new Float64Array(3 * n).map((_, i) => mag[i % 3]), 0.01);
      moved[`${name} ${world}`] = quatAngle(Array.from(all.subarray(4 * n - 4)), start.asQuat());
    }
  }
  measured('Madgwick from a NWU start: moved (rad)', moved['Madgwick NWU']);
  measured('Mahony from an ENU start: moved (rad)', moved['Mahony ENU']);
  // Mahony's correction vanishes there; Madgwick's is the normalised gradient, a step of β·dt
  // in whatever direction rounding gives it near zero, so it stays within that of its rest.
  assert.ok(moved['Mahony ENU'] <= 1e-9, JSON.stringify(moved));
  assert.ok(moved['Madgwick NWU'] <= 2 * 0.041 * 0.01, JSON.stringify(moved));
  // Started in the other's axes, each turns away toward its own (a quarter turn in heading).
  assert.ok(moved['Madgwick ENU'] >= 1e-2 && moved['Mahony NWU'] >= 1e-2, JSON.stringify(moved));
});
