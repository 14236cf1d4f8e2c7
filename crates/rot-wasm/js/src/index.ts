/**
 * rot-wasm: 3D rotations for browsers and Node, computed by rot-core (Rust, compiled to
 * WebAssembly with SIMD).
 *
 * Conventions (the same as rot-core's, see the README): right-handed, active rotations
 * (`v' = R v`), Hamilton quaternions `[x, y, z, w]` (scalar last) unless `{ scalarFirst: true }`,
 * `a.mul(b)` applies `b` first, 9-number matrices row-major unless `{ columnMajor: true }`,
 * scipy's Euler text (`'ZYX'` intrinsic, `'zyx'` extrinsic), radians unless `{ degrees: true }`.
 *
 * What comes back:
 * - the object API (`Rotation`) returns plain arrays of numbers (`number[]`, typed as tuples);
 * - the batch functions (and `apply` on a typed array) return the typed array type they were
 *   given (`Float32Array` runs rot-core's f32 code, `Float64Array` its f64 code), or fill `out`.
 *
 * Bad input throws: `TypeError` for a wrong type (not an array, not a number, unknown option),
 * `RangeError` for a wrong value (wrong length, NaN, zero quaternion, non-orthonormal or
 * reflecting matrix, unknown Euler sequence), with a message that says what was wrong. The
 * module keeps working after an error. Nothing needs `free()`: a `Rotation` is a plain JS object
 * holding four numbers.
 *
 * This package only checks and moves numbers: every result is rot-core's, computed in wasm, or
 * for the product, the matrix and the rotation of a vector by the same floating-point operations
 * in JS (the same bits; its tests compare them with the wasm code).
 * @module
 */

export type {
  Numbers,
  Floats,
  Quat,
  Vec3,
  Matrix3,
  Matrix4,
  QuatOptions,
  AsQuatOptions,
  DegreesOptions,
  MatrixOptions,
  FromMatrixOptions,
  EulerResult,
  AxisAngle,
  NumberArray,
  DavenportFrame,
  DavenportAxes,
  MrpOptions,
  SwingTwistOptions,
  RateFrameName,
  RateOptions,
  DerivativeOptions,
} from './types.js';
export type { FrameName, Reexpression, ReexpressOptions } from './frames.js';
export type { SwingTwist } from './rotation.js';
export { Rotation } from './rotation.js';
export { SquadSpline } from './spline.js';
export type { EndRates, RotationSplineOptions } from './rotation-spline.js';
export { RotationSpline } from './rotation-spline.js';
export type { RateMethodName, DeltaAngleMethodName, IntegrateRatesOptions, IntegrateDeltaAnglesOptions } from './time.js';
export { integrateRates, integrateDeltaAngles, unwrapEuler, wrapEuler } from './time.js';
export type { Vectors, Alignment, GravityFieldOptions, FilterStepName, MadgwickOptions, MahonyOptions } from './estimation.js';
export { Madgwick, Mahony } from './estimation.js';
export type { GltfInterpolation, GltfRotationOutput } from './gltf.js';
export { sampleGltfRotation } from './gltf.js';
export type {
  Pose,
  ExpCoords,
  DualQuat,
  Matrix4Options,
  ApplyOptions,
  ApplyTransformsOptions,
  RigidComponents,
  GltfTrs,
  GltfNode,
} from './rigid.js';
export { RigidTransform, applyTransforms } from './rigid.js';
export type { SphericalSingularity, Spherical, SphericalResult } from './spherical.js';
export { sphericalToCartesian, sphericalFromCartesian } from './spherical.js';
export type { BatchEulerOptions, BatchMatrixOptions } from './batch.js';
export type { BatchArray } from './wasm-array.js';
export { WasmArray } from './wasm-array.js';
export {
  quatsFromEuler,
  quatsToEuler,
  quatsToMatrices,
  matricesToQuats,
  mulQuats,
  rotateVectors,
  slerpQuats,
} from './batch.js';
export { version, simd, wasmMemoryBytes } from './module.js';
