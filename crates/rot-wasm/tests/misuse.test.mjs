// Randomised misuse of every export of the npm package (the built crates/rot-wasm/pkg): each
// call gets its valid arguments with one to three of them replaced by something wrong —
// undefined, null, strings, objects, arrays of the wrong length, typed arrays of the wrong
// kind, precision or length, NaN, ±Infinity, BigInt, huge arrays. Every call either succeeds
// with a valid result or throws a TypeError or RangeError whose message starts with the name
// of what was called; never a wasm trap or another error. After every call the module still
// computes correctly, and wasm memory does not grow with the number of bad calls.
//
//   node --test crates/rot-wasm/tests/misuse.test.mjs    (after bash scripts/wasm.sh build)
//
// Seeded (ROT_MISUSE_SEED, default 1) and sized (ROT_MISUSE_CALLS per export, default 300).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { rng as makeRng, rot } from '../js/test/util.mjs';

const { Rotation, SquadSpline, RotationSpline, RigidTransform, Madgwick, Mahony } = rot;
const seed = Number(process.env.ROT_MISUSE_SEED ?? 1);
const callsPer = Number(process.env.ROT_MISUSE_CALLS ?? 300);
const rand = makeRng(seed);
const pick = (xs) => xs[Math.floor(rand() * xs.length)];

const r1 = Rotation.fromEuler('ZYX', [0.3, 0.2, 0.1]);
const r2 = Rotation.fromRotvec([-0.4, 1.1, 0.2]);
const t1 = RigidTransform.fromComponents([1, -2, 0.5], r1);
const t2 = RigidTransform.fromExpCoords([0.3, -0.1, 0.2, 1, 2, 3]);
const poses = (n, F = Float64Array) => new F(7 * n).map((_, i) => (i % 7 === 6 ? 1 : 0.1 * (i % 7)));
const spline = new RotationSpline([0, 1, 3], [r1, r2, r1]);
const madgwick = new Madgwick({ gain: 0.1 });
const mahony = new Mahony({ kp: 1, ki: 0.3 });
const readings = (n, at) => new Float64Array(3 * n).map((_, i) => at[i % 3] + 0.01 * i);
const quats = (n, F = Float64Array) => new F(4 * n).map((_, i) => (i % 4 === 3 ? 1 : 0.1 * (i % 4)));

/** Wrong values of every kind (fresh each time: some are mutated by the callee as `out`). */
function bad() {
  const kinds = [
    () => undefined,
    () => null,
    () => '',
    () => '0,0,0,1',
    () => 'ZYX',
    () => 'zyxx',
    () => ({}),
    () => ({ x: 0, y: 0, z: 0, w: 1 }),
    () => ({ length: 4, 0: 0, 1: 0, 2: 0, 3: 1 }),
    () => [],
    () => [1],
    () => [0, 0, 1],
    () => [0, 0, 0, 1, 0],
    () => new Array(9).fill(0.5),
    () => [[1, 0, 0], [0, 1], [0, 0, 1]],
    () => [NaN, 0, 0, 1],
    () => [0, 0, 0, Infinity],
    () => [0, '1', 0, 1],
    () => [0, null, 0, 1],
    () => [, , , 1], // holes
    () => NaN,
    () => Infinity,
    () => -Infinity,
    () => -0,
    () => 1e308,
    () => -1,
    () => 2,
    () => 1n,
    () => true,
    () => Symbol('rot'),
    () => () => 0.5,
    () => r1,
    () => new Int32Array(4),
    () => new Uint8Array(9),
    () => new BigInt64Array(4),
    () => new Float32Array(3),
    () => new Float32Array(4),
    () => new Float64Array(5),
    () => new Float64Array(7),
    () => new Float64Array(0),
    () => new Float64Array([0, 0, 0, NaN]),
    () => new Float64Array(4 * 4096).fill(Infinity),
    () => new Float32Array(1 << 20), // huge, zero quaternions
    () => new Array(1 << 20).fill(0), // huge plain array
    () => new Date(0),
    () => new Map(),
    () => ({ scalarFirst: 'yes' }),
    () => ({ degrees: 1 }),
    () => ({ columnMajor: true, orthonormalize: true, tolerance: NaN }),
    () => ({ slerp: null }),
    () => ({ frame: 'World' }),
    () => ({ frame: 'body', method: 'coning' }),
    () => ({ method: 'secondOrder', rate: 0 }),
    () => ({ method: 'secondOrder', period: 0.01, times: new Float64Array(3) }),
    () => ({ endRates: { first: [0, 0, NaN], last: [0, 0, 0] } }),
    () => ({ endRates: [[0, 0, 1], [0, 0, 1]] }),
    () => 'CUBICSPLINE',
    () => new Int16Array(8),
    () => new Uint16Array(8),
    () => new Float32Array([0, 0, 0]),
    () => new Float64Array([2, 1, 3]),
    () => ({ reexpress: { frames: ['ENU', 'NSU'] } }),
    () => ({ reexpress: 'ENU' }),
    () => ({ world: ['NED', 'ENU'] }),
    () => ({ world: ['NED', 'Unity'], body: ['FRD', 'FLU'] }),
    () => ({ frames: ['ENU', 'Mars'] }),
    () => ({ frames: ['ENU', 'Unity', 'NED'] }),
    () => ['NED', 'ENU'],
    () => 'intrinsic',
    () => 'Extrinsic',
    () => [[0, 0, 1], [1, 0, 1], [1, 0, 0]],
    () => [[0, 0, 0], [0, 1, 0], [1, 0, 0]],
    () => [[0, 0, 1], [0, 1, 0]],
    () => ({ order: 'twist' }),
    () => ({ shadow: 1 }),
    () => t1,
    () => ({ inverse: 'yes' }),
    () => ({ translation: [0, 0, 0], scale: [2, 1, 1] }),
    () => new Float64Array(14),
    () => [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0.5, 1]],
  ];
  return pick(kinds)();
}

/** Every export, by the name its messages use, with valid arguments and a call. */
const exports = [
  ['Rotation.identity', () => [], () => Rotation.identity()],
  ['Rotation.fromQuat', () => [[0.1, 0.2, 0.3, 0.9], { scalarFirst: false, reexpress: { frames: ['ENU', 'NED'] } }], (a) => Rotation.fromQuat(...a)],
  ['Rotation.fromMatrix', () => [[1, 0, 0, 0, 1, 0, 0, 0, 1], { columnMajor: false, orthonormalize: false, tolerance: 1e-6 }], (a) => Rotation.fromMatrix(...a)],
  ['Rotation.fromRotvec', () => [[0.1, 0.2, 0.3], { degrees: false }], (a) => Rotation.fromRotvec(...a)],
  ['Rotation.fromAxisAngle', () => [[0, 0, 1], 0.5, { degrees: false }], (a) => Rotation.fromAxisAngle(...a)],
  ['Rotation.fromEuler', () => ['ZYX', [0.3, 0.2, 0.1], { degrees: false }], (a) => Rotation.fromEuler(...a)],
  ['Rotation.fromBasis', () => [[0, 1, 0], [0, 0, 1], [1, 0, 0]], (a) => Rotation.fromBasis(...a)],
  ['Rotation.random', () => [() => 0.25], (a) => Rotation.random(...a)],
  ['Rotation.fromDavenport', () => [[[0, 0, 1], [0, 1, 0], [1, 0, 1]], 'extrinsic', [0.3, 0.2, 0.1], { degrees: false, reexpress: { frames: ['glTF', 'Unreal'] } }], (a) => Rotation.fromDavenport(...a)],
  ['Rotation.fromMrp', () => [[0.1, -0.2, 0.3], { reexpress: { world: ['NED', 'ENU'], body: ['FRD', 'FLU'] } }], (a) => Rotation.fromMrp(...a)],
  ['Rotation.slerp', () => [r1, r2, 0.3], (a) => Rotation.slerp(...a)],
  ['Rotation.nlerp', () => [r1, r2, 0.3], (a) => Rotation.nlerp(...a)],
  ['Rotation.squad', () => [r1, r1, r2, r2, 0.3], (a) => Rotation.squad(...a)],
  ['Rotation.squadIntermediate', () => [r1, r2, r1], (a) => Rotation.squadIntermediate(...a)],
  ['Rotation.mean', () => [[r1, r2], [1, 2]], (a) => Rotation.mean(...a)],
  ['Rotation.asQuat', () => [{ scalarFirst: true, canonical: true }, new Float64Array(4)], (a) => r1.asQuat(...a)],
  ['Rotation.asMatrix', () => [{ columnMajor: true }, new Array(9).fill(0)], (a) => r1.asMatrix(...a)],
  ['Rotation.asMatrix4', () => [new Float32Array(16)], (a) => r1.asMatrix4(...a)],
  ['Rotation.asRotvec', () => [{ degrees: true }], (a) => r1.asRotvec(...a)],
  ['Rotation.asAxisAngle', () => [{ degrees: true }], (a) => r1.asAxisAngle(...a)],
  ['Rotation.asEuler', () => ['zxz', { degrees: false, reexpress: { world: ['ENU', 'Unity'], body: ['FLU', 'Unity'] } }], (a) => r1.asEuler(...a)],
  ['Rotation.asEulerChecked', () => ['XYZ', { degrees: true }], (a) => r1.asEulerChecked(...a)],
  ['Rotation.asDavenport', () => [[[0, 0, 1], [0, 1, 0], [1, 0, 1]], 'intrinsic', { degrees: true, reexpress: { frames: ['ENU', 'Unity'] } }], (a) => r1.asDavenport(...a)],
  ['Rotation.asMrp', () => [{ shadow: true, reexpress: { frames: ['RDF', 'RUB'] } }], (a) => r1.asMrp(...a)],
  ['Rotation.reexpress', () => [{ world: ['NED', 'ENU'], body: ['FRD', 'FLU'] }], (a) => r1.reexpress(...a)],
  ['Rotation.swingTwist', () => [[0, 0, 1], { order: 'twistSwing', degrees: true }], (a) => r1.swingTwist(...a)],
  ['Rotation.mul', () => [r2], (a) => r1.mul(...a)],
  ['Rotation.inv', () => [], (a) => r1.inv(...a)],
  ['Rotation.apply', () => [new Float64Array([1, 2, 3, 4, 5, 6]), new Float64Array(6)], (a) => r1.apply(...a)],
  ['Rotation.magnitude', () => [], (a) => r1.magnitude(...a)],
  ['Rotation.angleTo', () => [r2], (a) => r1.angleTo(...a)],
  ['Rotation.equals', () => [r2, 1e-6], (a) => r1.equals(...a)],
  ['Rotation.pow', () => [0.5], (a) => r1.pow(...a)],
  ['Rotation.rotateTowards', () => [r2, 0.1], (a) => r1.rotateTowards(...a)],
  ['Rotation.toString', () => [], (a) => r1.toString(...a)],
  ['Rotation.toJSON', () => [], (a) => r1.toJSON(...a)],
  ['new SquadSpline', () => [[0, 1, 3], [r1, r2, r1]], (a) => new SquadSpline(...a)],
  ['SquadSpline.at', () => [0.5], (a) => new SquadSpline([0, 1], [r1, r2]).at(...a)],
  ['SquadSpline.slerpAt', () => [0.5], (a) => new SquadSpline([0, 1], [r1, r2]).slerpAt(...a)],
  ['SquadSpline.sample', () => [new Float64Array([0, 0.5, 1]), { slerp: true }, new Float64Array(12)], (a) => new SquadSpline([0, 1], [r1, r2]).sample(...a)],
  ['new RotationSpline', () => [[0, 1, 3], [r1, r2, r1], { endRates: { first: [0, 0, 1], last: [0.5, 0, 0] } }], (a) => new RotationSpline(...a)],
  ['RotationSpline.at', () => [0.5], (a) => spline.at(...a)],
  ['RotationSpline.angularRate', () => [0.5], (a) => spline.angularRate(...a)],
  ['RotationSpline.angularAcceleration', () => [2.5], (a) => spline.angularAcceleration(...a)],
  ['RotationSpline.sample', () => [new Float32Array([0, 0.5, 1]), new Float32Array(12)], (a) => spline.sample(...a)],
  ['RotationSpline.angularRates', () => [new Float64Array([0, 0.5, 1]), new Float64Array(9)], (a) => spline.angularRates(...a)],
  ['RotationSpline.angularAccelerations', () => [new Float64Array([-1, 4])], (a) => spline.angularAccelerations(...a)],
  ['Rotation.angularVelocity', () => [r1, r2, 0.1, { frame: 'world' }], (a) => Rotation.angularVelocity(...a)],
  ['Rotation.integrate', () => [[0.1, 0.2, 0.3], 0.01, { frame: 'body' }], (a) => r1.integrate(...a)],
  ['Rotation.derivative', () => [[0.1, 0.2, 0.3], { frame: 'body', scalarFirst: true }], (a) => r1.derivative(...a)],
  ['Rotation.angularVelocityFromDerivative', () => [[0.1, 0.2, 0.3, 0], { frame: 'world', scalarFirst: false }], (a) => r1.angularVelocityFromDerivative(...a)],
  ['integrateRates', () => [new Float64Array([0, 0, 1, 0.1, 0, 1, 0, 0.2, 1]), { method: 'secondOrder', rate: 100, initial: r1 }, new Float64Array(12)], (a) => rot.integrateRates(...a)],
  ['integrateRates', () => [new Float32Array([0, 0, 1, 0.1, 0, 1]), { method: 'zeroOrderHold', times: new Float32Array([0, 0.01]) }], (a) => rot.integrateRates(...a)],
  ['integrateDeltaAngles', () => [new Float32Array([0, 0, 0.01, 0.001, 0, 0.01]), { method: 'coning', initial: r2 }, new Float32Array(8)], (a) => rot.integrateDeltaAngles(...a)],
  ['unwrapEuler', () => ['ZYX', new Float64Array([3, 0.1, 0, -3, 0.1, 0]), { degrees: false }, new Float64Array(6)], (a) => rot.unwrapEuler(...a)],
  ['wrapEuler', () => ['zxz', new Float32Array([7, -0.5, 0]), { degrees: false }], (a) => rot.wrapEuler(...a)],
  ['sampleGltfRotation', () => ['CUBICSPLINE', new Float32Array([0, 1]), new Float32Array([0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0]), new Float32Array([0.25, 2])], (a) => rot.sampleGltfRotation(...a)],
  ['sampleGltfRotation', () => ['LINEAR', new Float32Array([0, 1, 2]), new Int8Array([0, 0, 0, 127, 0, 127, 0, 127, -127, 0, 0, 0]), 1.5, new Float32Array(4)], (a) => rot.sampleGltfRotation(...a)],
  ['quatsFromEuler', () => ['ZYX', new Float64Array([0.3, 0.2, 0.1, 0, 1, 0]), { degrees: false, scalarFirst: false }, new Float64Array(8)], (a) => rot.quatsFromEuler(...a)],
  ['quatsToEuler', () => ['zyx', quats(2), { degrees: true }, new Float64Array(6)], (a) => rot.quatsToEuler(...a)],
  ['quatsToMatrices', () => [quats(2, Float32Array), { columnMajor: true }, new Float32Array(18)], (a) => rot.quatsToMatrices(...a)],
  ['matricesToQuats', () => [new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1]), { scalarFirst: true }, new Float64Array(4)], (a) => rot.matricesToQuats(...a)],
  ['mulQuats', () => [quats(2), quats(2), { scalarFirst: false }, new Float64Array(8)], (a) => rot.mulQuats(...a)],
  ['rotateVectors', () => [quats(1), new Float64Array([1, 2, 3, 4, 5, 6]), {}, new Float64Array(6)], (a) => rot.rotateVectors(...a)],
  ['slerpQuats', () => [quats(2), quats(2), new Float64Array([0.2, 0.7]), {}, new Float64Array(8)], (a) => rot.slerpQuats(...a)],
  ['RigidTransform.identity', () => [], () => RigidTransform.identity()],
  ['RigidTransform.fromMatrix', () => [[[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]], { columnMajor: false }], (a) => RigidTransform.fromMatrix(...a)],
  ['RigidTransform.fromComponents', () => [[1, 2, 3], r1], (a) => RigidTransform.fromComponents(...a)],
  ['RigidTransform.fromTranslation', () => [[1, 2, 3]], (a) => RigidTransform.fromTranslation(...a)],
  ['RigidTransform.fromRotation', () => [r2], (a) => RigidTransform.fromRotation(...a)],
  ['RigidTransform.fromExpCoords', () => [[0.1, 0.2, 0.3, 1, 2, 3]], (a) => RigidTransform.fromExpCoords(...a)],
  ['RigidTransform.fromDualQuat', () => [[0, 0, 0, 1, 0.5, 0, 0, 0], { scalarFirst: false }], (a) => RigidTransform.fromDualQuat(...a)],
  ['RigidTransform.fromPose', () => [[1, 2, 3, 0, 0, 0, 1], { scalarFirst: true }], (a) => RigidTransform.fromPose(...a)],
  ['RigidTransform.fromGltf', () => [{ translation: [1, 2, 3], rotation: [0, 0, 0, 1], scale: [1, 1, 1] }], (a) => RigidTransform.fromGltf(...a)],
  ['RigidTransform.asMatrix', () => [{ columnMajor: true }, new Float32Array(16)], (a) => t1.asMatrix(...a)],
  ['RigidTransform.asExpCoords', () => [], (a) => t1.asExpCoords(...a)],
  ['RigidTransform.asDualQuat', () => [{ scalarFirst: true }], (a) => t1.asDualQuat(...a)],
  ['RigidTransform.asPose', () => [{ scalarFirst: true }], (a) => t1.asPose(...a)],
  ['RigidTransform.apply', () => [[1, 2, 3], { inverse: true }, [0, 0, 0]], (a) => t1.apply(...a)],
  ['RigidTransform.applyDirections', () => [new Float64Array([1, 2, 3, 4, 5, 6]), { inverse: false }, new Float64Array(6)], (a) => t1.applyDirections(...a)],
  ['RigidTransform.mul', () => [t2], (a) => t1.mul(...a)],
  ['RigidTransform.inv', () => [], (a) => t1.inv(...a)],
  ['RigidTransform.pow', () => [0.5], (a) => t1.pow(...a)],
  ['RigidTransform.equals', () => [t2, 1e-6, 1e-6], (a) => t1.equals(...a)],
  ['RigidTransform.reexpress', () => [{ world: ['ENU', 'Unity'], body: ['FLU', 'Unity'] }], (a) => t1.reexpress(...a)],
  ['RigidTransform.sclerp', () => [t1, t2, 0.3], (a) => RigidTransform.sclerp(...a)],
  ['RigidTransform.interpolateDecoupled', () => [t1, t2, 0.3], (a) => RigidTransform.interpolateDecoupled(...a)],
  ['RigidTransform.mean', () => [[t1, t2], [1, 2]], (a) => RigidTransform.mean(...a)],
  ['applyTransforms', () => [poses(2), new Float64Array([1, 2, 3, 4, 5, 6]), { inverse: true, directions: false, scalarFirst: false }, new Float64Array(6)], (a) => rot.applyTransforms(...a)],
  ['sphericalFromCartesian', () => [[0.3, -1.2, 2], { degrees: true }], (a) => rot.sphericalFromCartesian(...a)],
  ['sphericalToCartesian', () => [2, 0.5, -1.5, { degrees: false }], (a) => rot.sphericalToCartesian(...a)],
  ['Rotation.alignVectors', () => [[[0, 1, 0], [0, 0, 1], [1, 1, 0]], new Float64Array([1, 0, 0.1, 0, 0, 1, 1, -1, 0]), [1, 2, 0.5]], (a) => Rotation.alignVectors(...a)],
  ['Rotation.fromGravityAndField', () => [[0.5, -0.2, -9.7], [18, 4, 40], { world: 'NED', declination: 3, degrees: true }], (a) => Rotation.fromGravityAndField(...a)],
  ['new Madgwick', () => [{ gain: 0.1, attitude: r1, step: 'exact' }], (a) => new Madgwick(...a)],
  ['Madgwick.update', () => [[0.1, 0.2, 0.3], [0, 0.1, 9.8], [20, 0, -40], 0.01], (a) => madgwick.update(...a)],
  ['Madgwick.run', () => [readings(2, [0.1, 0, 0.2]), readings(2, [0, 0, 9.8]), readings(2, [20, 0, -40]), 0.01, new Float64Array(8)], (a) => madgwick.run(...a)],
  ['new Mahony', () => [{ kp: 1, ki: 0.3, attitude: r2, bias: [0.01, 0, 0], step: 'firstOrder' }], (a) => new Mahony(...a)],
  ['Mahony.update', () => [[0.1, 0.2, 0.3], [0, 0.1, 9.8], 0.01], (a) => mahony.update(...a)],
  ['Mahony.run', () => [readings(3, [0.1, 0, 0.2]), readings(3, [0, 0, 9.8]), null, 0.01], (a) => mahony.run(...a)],
  ['simd', () => [], () => rot.simd()],
  ['version', () => [], () => rot.version()],
  ['wasmMemoryBytes', () => [], () => rot.wasmMemoryBytes()],
];

/** Known: `Rotation.apply` on typed arrays hands over to `rotateVectors`, whose messages then
 * name `rotateVectors` (and call apply's `out` argument "options"). Reported to rot-wasm;
 * accepted here so that every other export is held to naming its own calls. */
const KNOWN_OTHER_NAME = { 'Rotation.apply': ['rotateVectors: '] };

/** A returned value must be valid: rotations unit, numbers not NaN. */
function checkResult(name, v) {
  if (v && typeof v === 'object' && v.swing instanceof Rotation) {
    checkResult(name, v.swing);
    checkResult(name, v.twist);
    assert.ok(Number.isFinite(v.twistAngle) && typeof v.degenerate === 'boolean', `${name} returned ${JSON.stringify(v)}`);
  } else if (v instanceof RigidTransform) {
    const p = v.asPose();
    assert.ok(p.every(Number.isFinite), `${name} returned a transform with ${p}`);
    assert.ok(Math.abs(Math.hypot(...p.slice(3)) - 1) <= 4e-16 * 8, `${name} returned a non-unit rotation ${p}`);
  } else if (v instanceof Rotation) {
    const q = v.asQuat();
    assert.ok(q.every(Number.isFinite), `${name} returned a rotation with ${q}`);
    assert.ok(Math.abs(Math.hypot(...q) - 1) <= 4e-16 * 8, `${name} returned a non-unit rotation ${q}`);
  } else if (ArrayBuffer.isView(v) || Array.isArray(v)) {
    for (const x of v) {
      if (typeof x === 'number') assert.ok(!Number.isNaN(x), `${name} returned NaN`);
    }
  } else if (v && typeof v === 'object' && !(v instanceof SquadSpline) && !(v instanceof RotationSpline)) {
    for (const x of Object.values(v).flat()) {
      if (typeof x === 'number') assert.ok(!Number.isNaN(x), `${name} returned NaN in ${JSON.stringify(v)}`);
    }
  }
}

/** The module still computes what it should. */
const wantQuat = Rotation.fromEuler('ZYX', [0.3, 0.2, 0.1]).asQuat();
const wantMatrices = Array.from(rot.quatsToMatrices(quats(3, Float32Array)));
function stillWorks() {
  assert.deepEqual(Rotation.fromEuler('ZYX', [0.3, 0.2, 0.1]).asQuat(), wantQuat, 'after misuse');
  assert.deepEqual(Array.from(rot.quatsToMatrices(quats(3, Float32Array))), wantMatrices, 'after misuse');
}

test('every export, called with wrong types and values, throws a named TypeError or RangeError or succeeds', () => {
  const tally = { ok: 0, TypeError: 0, RangeError: 0 };
  const memoryBefore = rot.wasmMemoryBytes();
  for (const [name, valid, call] of exports) {
    for (let k = 0; k < callsPer; k++) {
      const args = valid();
      // One to three positions (including one past the end) replaced by something wrong.
      const n = 1 + Math.floor(rand() * 3);
      for (let j = 0; j < n; j++) args[Math.floor(rand() * (args.length + 1))] = bad();
      let result;
      try {
        result = call(args);
      } catch (e) {
        assert.ok(!(e instanceof WebAssembly.RuntimeError), `${name}: wasm trap ${e}`);
        assert.ok(e instanceof TypeError || e instanceof RangeError, `${name}: ${e?.constructor?.name}: ${e}`);
        assert.equal(e.constructor === TypeError || e.constructor === RangeError, true, `${name}: ${e.constructor.name}`);
        const named = e.message.startsWith(`${name}: `) || (KNOWN_OTHER_NAME[name] ?? []).some((p) => e.message.startsWith(p));
        assert.ok(named, `${name}: message does not name the call: ${e.message}`);
        assert.ok(e.message.length > name.length + 8, `${name}: empty message`);
        tally[e.constructor.name]++;
        stillWorks();
        continue;
      }
      checkResult(name, result);
      tally.ok++;
      stillWorks();
    }
  }
  // No leak: the scratch areas are reused, bad calls free what they took.
  const grown = rot.wasmMemoryBytes() - memoryBefore;
  console.log(`misuse: ${JSON.stringify(tally)} calls; wasm memory grew by ${grown} bytes`);
  assert.ok(tally.TypeError > 0 && tally.RangeError > 0 && tally.ok > 0);
  assert.ok(grown <= 64 << 20, `wasm memory grew by ${grown} bytes`);
});

test('wrong values inside otherwise valid batch arrays name the element, at any position of huge arrays', () => {
  const n = 1 << 18;
  for (const F of [Float32Array, Float64Array]) {
    for (let k = 0; k < 8; k++) {
      const q = quats(n, F);
      const at = Math.floor(rand() * n);
      const v = pick([NaN, Infinity, -Infinity]);
      q[4 * at + Math.floor(rand() * 4)] = v;
      assert.throws(
        () => rot.quatsToEuler('ZYX', q),
        (e) => e instanceof RangeError && e.message.startsWith(`quatsToEuler: element ${at} `),
      );
      q.fill(0, 4 * at, 4 * at + 4);
      assert.throws(
        () => rot.quatsToMatrices(q),
        (e) => e instanceof RangeError && e.message.startsWith(`quatsToMatrices: element ${at} `) && /zero length/.test(e.message),
      );
      stillWorks();
    }
  }
});
