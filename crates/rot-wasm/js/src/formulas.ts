// Three short formulas of rot-core's f64 object API, written out in JS so that a call need not
// cross into wasm for them: the quaternion product, the rotation matrix and the rotation of a
// vector. Each performs the same IEEE-754 double operations, in the same order, as the Rust code
// it mirrors (wasm has no fused multiply-add and the Rust code uses none), so each gives the same
// bits; `test/formulas.test.mjs` checks that against the shipped .wasm on a million inputs.
// No imports: the test compiles this file on its own.

/** Anything the formulas write into: a plain array or a typed array. */
type Out = { [i: number]: number };

/**
 * The Hamilton product `a b` of the quaternions `[ax, ay, az, aw]` and `[bx, by, bz, bw]` into
 * `out[0..4]` (`[x, y, z, w]`), as glam's `DQuat * DQuat` (rot-core's `Rotation * Rotation`):
 * each component a left-to-right sum of four products, no renormalisation.
 */
export function quatProduct(out: Out, ax: number, ay: number, az: number, aw: number, bx: number, by: number, bz: number, bw: number): void {
  out[0] = aw * bx + ax * bw + ay * bz - az * by;
  out[1] = aw * by - ax * bz + ay * bw + az * bx;
  out[2] = aw * bz + ax * by - ay * bx + az * bw;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
}

/**
 * The rotation matrix of the quaternion `[x, y, z, w]` into `out[0..9]`, row-major, or
 * column-major with `columnMajor`: rot-core's `rows_of_quat` in f64 (the homogeneous form
 * `m00 = (w² + x² − y² − z²)·n`, `m01 = 2(xy − wz)·n`, … with `n = 2 − |q|²`, the first-order
 * inverse of `|q|²`, its dot product summed left to right).
 */
export function matrixOfQuat(out: Out, x: number, y: number, z: number, w: number, columnMajor: boolean): void {
  const ww = w * w;
  const xx = x * x;
  const yy = y * y;
  const zz = z * z;
  const inv = 2 - (x * x + y * y + z * z + w * w);
  const s = inv + inv;
  const xy = x * y * s;
  const xz = x * z * s;
  const yz = y * z * s;
  const wx = w * x * s;
  const wy = w * y * s;
  const wz = w * z * s;
  out[0] = (ww + xx - (yy + zz)) * inv;
  out[4] = (ww + yy - (xx + zz)) * inv;
  out[8] = (ww + zz - (xx + yy)) * inv;
  const m01 = xy - wz;
  const m02 = xz + wy;
  const m10 = xy + wz;
  const m12 = yz - wx;
  const m20 = xz - wy;
  const m21 = yz + wx;
  // Entry (i, j) is at 3i + j row-major, at 3j + i column-major: one branch per layout, so
  // that every store has a constant index.
  if (columnMajor) {
    out[1] = m10;
    out[2] = m20;
    out[3] = m01;
    out[5] = m21;
    out[6] = m02;
    out[7] = m12;
  } else {
    out[1] = m01;
    out[2] = m02;
    out[3] = m10;
    out[5] = m12;
    out[6] = m20;
    out[7] = m21;
  }
}

/**
 * `M v` for the rotation matrix `M` of the quaternion `[x, y, z, w]` (as {@link matrixOfQuat})
 * and the vector `[vx, vy, vz]`, into `out[0..3]`, as glam's `DMat3 * DVec3`: the columns scaled
 * by `vx`, `vy`, `vz` and summed in that order. Returns false, with `out` unspecified, if a
 * component of the result is not finite: rot-core then refuses the input (NaN or infinite `v`)
 * or computes the product on `v / 4` (an overflow), which callers leave to the wasm path.
 */
export function rotateVector(out: Out, x: number, y: number, z: number, w: number, vx: number, vy: number, vz: number): boolean {
  const ww = w * w;
  const xx = x * x;
  const yy = y * y;
  const zz = z * z;
  const inv = 2 - (x * x + y * y + z * z + w * w);
  const s = inv + inv;
  const xy = x * y * s;
  const xz = x * z * s;
  const yz = y * z * s;
  const wx = w * x * s;
  const wy = w * y * s;
  const wz = w * z * s;
  const rx = ((ww + xx - (yy + zz)) * inv * vx + (xy - wz) * vy) + (xz + wy) * vz;
  const ry = ((xy + wz) * vx + (ww + yy - (xx + zz)) * inv * vy) + (yz - wx) * vz;
  const rz = ((xz - wy) * vx + (yz + wx) * vy) + (ww + zz - (xx + yy)) * inv * vz;
  out[0] = rx;
  out[1] = ry;
  out[2] = rz;
  // A sum of zero products is 0 exactly when all three are finite (Infinity · 0 is NaN).
  return rx * 0 + ry * 0 + rz * 0 === 0;
}
