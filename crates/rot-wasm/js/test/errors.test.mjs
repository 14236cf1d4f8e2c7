// Bad input: every case throws a TypeError (wrong type) or RangeError (wrong value) whose
// message says what was wrong — never a wasm trap — and the module keeps working afterwards.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { rot } from './util.mjs';

const { Rotation, SquadSpline } = rot;
const r = Rotation.fromRotvec([0.1, 0.2, 0.3]);
const f64 = (n) => new Float64Array(n).map((_, i) => (i % 4 === 3 ? 1 : 0));
const f32 = (n) => new Float32Array(n).map((_, i) => (i % 4 === 3 ? 1 : 0));

/** [description, call, error class, message pattern] */
const cases = [
  // wrong lengths
  ['quaternion of 3 numbers', () => Rotation.fromQuat([0, 0, 1]), RangeError, /fromQuat: q must have 4 numbers, got 3/],
  ['quaternion of 5 numbers', () => Rotation.fromQuat(new Float64Array(5)), RangeError, /q must have 4 numbers, got 5/],
  ['matrix of 8 numbers', () => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0]), RangeError, /m must be 9 numbers or 3 rows of 3, got 8/],
  ['matrix row of 2', () => Rotation.fromMatrix([[1, 0, 0], [0, 1], [0, 0, 1]]), RangeError, /m\[1\] must have 3 numbers, got 2/],
  ['Euler angles of 2', () => Rotation.fromEuler('ZYX', [1, 2]), RangeError, /angles must have 3 numbers, got 2/],
  ['rotation vector of 4', () => Rotation.fromRotvec([1, 2, 3, 4]), RangeError, /v must have 3 numbers, got 4/],
  ['apply to 2 numbers', () => r.apply([1, 2]), RangeError, /v must have 3 numbers, got 2/],
  ['batch angles not a multiple of 3', () => rot.quatsFromEuler('ZYX', new Float64Array(7)), RangeError, /angles must hold 3 numbers per angle, got length 7/],
  ['batch quats not a multiple of 4', () => rot.quatsToMatrices(new Float32Array(6)), RangeError, /quats must hold 4 numbers per quaternion, got length 6/],
  ['batch matrices not a multiple of 9', () => rot.matricesToQuats(new Float64Array(10)), RangeError, /matrices must hold 9 numbers per matri/],
  ['mulQuats 2 vs 3 quaternions', () => rot.mulQuats(f64(8), f64(12)), RangeError, /a must hold one quaternion or one per element \(3\), got 2/],
  ['rotateVectors 2 quats for 3 vectors', () => rot.rotateVectors(f64(8), new Float64Array(9)), RangeError, /quats must hold one quaternion or one per vector \(3\), got 2/],
  ['slerpQuats t of wrong length', () => rot.slerpQuats(f64(8), f64(8), new Float64Array(3)), RangeError, /t must hold one number per element \(2\), got 3/],
  ['out of wrong length', () => rot.quatsToMatrices(f64(4), new Float64Array(8)), RangeError, /out must have length 9, got 8/],
  ['view out of wrong length', () => r.asMatrix(undefined, new Float64Array(16)), RangeError, /asMatrix: out must have length 9, got 16/],
  ['view out not an array', () => r.asMatrix4({}), TypeError, /asMatrix4: out must be an array, Float32Array or Float64Array of 16 numbers, got an object/],
  ['mean weights count', () => Rotation.mean([r, r], [1]), RangeError, /weights must have 2 numbers, got 1/],
  ['spline times vs keys', () => new SquadSpline([0, 1], [r]), RangeError, /times and keys must have the same length, got 2 and 1/],
  // NaN and infinity
  ['NaN quaternion', () => Rotation.fromQuat([NaN, 0, 0, 1]), RangeError, /fromQuat: q = \[NaN, 0, 0, 1\]: input contains NaN or infinity/],
  ['infinite Euler angle', () => Rotation.fromEuler('xyz', [0, Infinity, 0]), RangeError, /xyz angles \[0, Infinity, 0\]: input contains NaN or infinity/],
  ['NaN matrix', () => Rotation.fromMatrix([1, 0, 0, 0, NaN, 0, 0, 0, 1]), RangeError, /NaN or infinity/],
  ['NaN rotation vector', () => Rotation.fromRotvec([0, NaN, 0]), RangeError, /NaN or infinity/],
  ['NaN angle of axis-angle', () => Rotation.fromAxisAngle([0, 0, 1], NaN), RangeError, /angle = NaN: input contains NaN/],
  ['NaN vector to apply', () => r.apply([0, NaN, 0]), RangeError, /v = \[0, NaN, 0\]: input contains NaN/],
  ['NaN slerp t', () => Rotation.slerp(r, r, NaN), RangeError, /slerp: t = NaN/],
  ['NaN spline time', () => new SquadSpline([0, 1], [r, r]).at(NaN), RangeError, /t = NaN/],
  ['NaN in batch angles, element named', () => rot.quatsFromEuler('ZYX', new Float64Array([0, 0, 0, 0, NaN, 0])), RangeError, /quatsFromEuler: element 1 \(angles\[3\.\.6\] = \[0, NaN, 0\]\): input contains NaN/],
  ['NaN in batch vectors', () => rot.rotateVectors(f32(4), new Float32Array([1, 2, 3, NaN, 0, 0])), RangeError, /element 1 .*vectors\[3\.\.6\] = \[NaN, 0, 0\]/],
  ['Infinity batch slerp t', () => rot.slerpQuats(f64(4), f64(4), Infinity), RangeError, /element 0.*NaN or infinity/],
  ['NaN weight', () => Rotation.mean([r, r], [1, NaN]), RangeError, /mean: 2 rotations: input contains NaN/],
  // zero quaternions and axes
  ['zero quaternion', () => Rotation.fromQuat([0, 0, 0, 0]), RangeError, /q = \[0, 0, 0, 0\]: input has zero length \(no direction\)/],
  ['zero axis', () => Rotation.fromAxisAngle([0, 0, 0], 1), RangeError, /axis = \[0, 0, 0\], angle = 1: input has zero length/],
  ['zero quaternion in a batch, element named', () => rot.quatsToEuler('ZYX', new Float32Array([0, 0, 0, 1, 0, 0, 0, 0])), RangeError, /quatsToEuler: element 1 \(quats\[4\.\.8\] = \[0, 0, 0, 0\]\): input has zero length/],
  ['zero quaternion in mulQuats b', () => rot.mulQuats(f64(8), new Float64Array(4)), RangeError, /mulQuats: element 0 \(a\[0\.\.4\] = \[0, 0, 0, 1\], b\[0\.\.4\] = \[0, 0, 0, 0\]\): input has zero length/],
  // matrices
  ['non-orthonormal matrix', () => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, 2]), RangeError, /matrix is not orthonormal \(max \|M\^T M - I\| = 3e0\)/],
  ['reflecting matrix', () => Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, -1]]), RangeError, /reflection \(determinant < 0\), not a rotation/],
  ['reflection even with orthonormalize', () => Rotation.fromMatrix([-1, 0, 0, 0, 1, 0, 0, 0, 1], { orthonormalize: true }), RangeError, /reflection/],
  ['singular matrix with orthonormalize', () => Rotation.fromMatrix(new Array(9).fill(0), { orthonormalize: true }), RangeError, /singular/],
  ['negative tolerance', () => Rotation.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1], { tolerance: -1 }), RangeError, /tolerance must be >= 0/],
  ['reflecting matrix in a batch', () => rot.matricesToQuats(new Float64Array([1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, -1])), RangeError, /matricesToQuats: element 1 \(matrices\[9\.\.18\] = .*\): matrix is a reflection/],
  ['left-handed basis', () => Rotation.fromBasis([1, 0, 0], [0, 1, 0], [0, 0, -1]), RangeError, /fromBasis: .*reflection/],
  ['non-orthonormal basis', () => Rotation.fromBasis([1, 0, 0], [1, 1, 0], [0, 0, 1]), RangeError, /not orthonormal/],
  // sequences
  ["unknown sequence 'xyq'", () => Rotation.fromEuler('xyq', [0, 0, 0]), RangeError, /fromEuler: sequence "xyq": invalid Euler sequence: axis letters must be x, y or z/],
  ["mixed-case sequence 'ZYx'", () => r.asEuler('ZYx'), RangeError, /asEuler: sequence "ZYx": invalid Euler sequence: mixed case/],
  ["repeated axis 'xxy'", () => rot.quatsToEuler('xxy', f64(4)), RangeError, /quatsToEuler: sequence "xxy": .*consecutive axes must differ/],
  ["two letters 'xy'", () => rot.quatsFromEuler('xy', new Float64Array(3)), RangeError, /expected exactly three axis letters/],
  ['sequence not a string', () => Rotation.fromEuler(123, [0, 0, 0]), TypeError, /seq must be a string such as 'ZYX'.*got number 123/],
  // non-arrays and wrong element types
  ['quaternion as a string', () => Rotation.fromQuat('0,0,0,1'), TypeError, /q must be an array of 4 numbers, got string 0,0,0,1/],
  ['quaternion as an object', () => Rotation.fromQuat({ x: 0, y: 0, z: 0, w: 1 }), TypeError, /q must be an array of 4 numbers, got an object/],
  ['undefined quaternion', () => Rotation.fromQuat(), TypeError, /got undefined/],
  ['string element', () => Rotation.fromEuler('ZYX', [0, '1', 0]), TypeError, /angles\[1\] must be a number, got string 1/],
  ['BigInt64Array', () => Rotation.fromQuat(new BigInt64Array(4)), TypeError, /must be an array of 4 numbers, got a BigInt64Array/],
  ['batch with a plain array', () => rot.quatsToMatrices([0, 0, 0, 1]), TypeError, /quats must be a Float32Array \(f32 path\), Float64Array \(f64 path\) or WasmArray .*got an array/],
  ['batch with an Int32Array', () => rot.mulQuats(new Int32Array(4), f64(4)), TypeError, /a must be a Float32Array .* got a Int32Array/],
  ['mixed precisions', () => rot.mulQuats(f32(4), f64(4)), TypeError, /b must be a Float32Array like the first input \(one precision per call\), got a Float64Array/],
  ['out of the other precision', () => rot.quatsToMatrices(f32(4), new Float64Array(9)), TypeError, /out must be a Float32Array \(or a WasmArray of it\) like the input, got a Float64Array/],
  ['mul with a non-Rotation', () => r.mul([0, 0, 0, 1]), TypeError, /mul: other must be a Rotation, got an array/],
  ['slerp with a quaternion array', () => Rotation.slerp(r, { x: 0 }, 0.5), TypeError, /slerp: b must be a Rotation/],
  ['mean of non-Rotations', () => Rotation.mean([r, 5]), TypeError, /rotations\[1\] must be a Rotation, got number 5/],
  ['mean of nothing', () => Rotation.mean([]), RangeError, /mean: 0 rotations: out of range/],
  ['mean of a non-array', () => Rotation.mean(r), TypeError, /rotations must be an array of Rotation/],
  ['spline keys not Rotations', () => new SquadSpline([0], [[0, 0, 0, 1]]), TypeError, /keys\[0\] must be a Rotation/],
  ['spline times decreasing', () => new SquadSpline([1, 0], [r, r]), RangeError, /strictly increasing/],
  ['spline with no keys', () => new SquadSpline([], []), RangeError, /at least one key/],
  ['spline sample with a plain array', () => new SquadSpline([0], [r]).sample([0.5]), TypeError, /times must be a Float64Array/],
  ['new Rotation()', () => new Rotation(0, 0, 0, 1), TypeError, /use a static constructor such as Rotation\.fromQuat/],
  ['rng out of range', () => Rotation.random(() => 1.5), RangeError, /random: rng\(\) gave 1\.5.*\[0, 1\]/],
  ['rng not a function', () => Rotation.random(42), TypeError, /rng must be a function/],
  ['equals with negative tolerance', () => r.equals(r, -1), RangeError, /tolerance must be >= 0/],
  // options
  ['misspelt option', () => Rotation.fromQuat([0, 0, 0, 1], { scalarfirst: true }), TypeError, /unknown option "scalarfirst" \(known: scalarFirst, reexpress\)/],
  ['option of the wrong type', () => Rotation.fromEuler('ZYX', [0, 0, 0], { degrees: 'yes' }), TypeError, /option degrees must be a boolean, got string yes/],
  ['options not an object', () => r.asMatrix(true), TypeError, /options must be an object like \{ columnMajor, reexpress \}, got boolean true/],
  ['batch option misspelt', () => rot.quatsToMatrices(f64(4), { columnmajor: true }), TypeError, /unknown option "columnmajor" \(known: columnMajor, scalarFirst\)/],
];

for (const [what, call, ErrorClass, pattern] of cases) {
  test(`bad input: ${what} → ${ErrorClass.name}`, () => {
    assert.throws(call, (e) => {
      assert.ok(!(e instanceof WebAssembly.RuntimeError), `wasm trap: ${e}`);
      assert.equal(e.constructor, ErrorClass, `${e.constructor.name}: ${e.message}`);
      assert.match(e.message, pattern);
      return true;
    });
    // The module keeps working.
    const q = Rotation.fromEuler('ZYX', [0.3, 0.2, 0.1]).asQuat();
    assert.ok(Math.abs(Math.hypot(...q) - 1) < 3e-16);
    assert.equal(rot.quatsToMatrices(f32(8)).length, 18);
  });
}
