// The package's public types: numbers in and out, the quaternion, vector and matrix tuples, and
// the option objects that several functions share.

/** Numbers as given: a plain array or a typed array. */
export type Numbers = ArrayLike<number>;
/** The typed arrays of the batch functions: `Float32Array` → f32 path, `Float64Array` → f64. */
export type Floats = Float32Array | Float64Array;
/** A quaternion with the scalar last (`[x, y, z, w]`) or first (`[w, x, y, z]`). */
export type Quat = [number, number, number, number];
/** Three numbers. */
export type Vec3 = [number, number, number];
/** Nine numbers: a 3x3 matrix, row-major unless `columnMajor`. */
export type Matrix3 = [number, number, number, number, number, number, number, number, number];
/**
 * Sixteen numbers: a 4x4 matrix; column-major (WebGL's layout) from `Rotation.asMatrix4`,
 * row-major unless `columnMajor` from `RigidTransform.asMatrix`.
 */
export type Matrix4 = [
  number, number, number, number, number, number, number, number,
  number, number, number, number, number, number, number, number,
];

/** Quaternion order of an input or output (default scalar last, `[x, y, z, w]`). */
export interface QuatOptions {
  /** `[w, x, y, z]` instead of `[x, y, z, w]`. */
  scalarFirst?: boolean;
}
/** Options of {@link Rotation.asQuat}. */
export interface AsQuatOptions extends QuatOptions {
  /** Return the sign with `w ≥ 0` (scipy's `canonical=True`); by default as stored. */
  canonical?: boolean;
}
/** Angle unit (default radians). */
export interface DegreesOptions {
  /** Angles in degrees instead of radians. */
  degrees?: boolean;
}
/** Matrix layout (default row-major, as matrices are written on paper). */
export interface MatrixOptions {
  /** The nine numbers are the columns one after the other (WebGL, gl-matrix, glam). */
  columnMajor?: boolean;
}
/** Options of {@link Rotation.fromMatrix}. */
export interface FromMatrixOptions extends MatrixOptions {
  /**
   * Accept any matrix with positive determinant and use its nearest rotation (polar
   * decomposition), for matrices that drifted or carry a scale. By default a matrix farther
   * than `tolerance` from orthonormal is refused.
   */
  orthonormalize?: boolean;
  /** Largest accepted `max |MᵀM − I|` (default 1e-6). */
  tolerance?: number;
}
/** Euler angles and whether they are at gimbal lock. */
export interface EulerResult {
  /** The three angles in the order the sequence names its axes, canonical ranges. */
  angles: Vec3;
  /**
   * True at gimbal lock (the middle angle at its singularity): then the third angle is 0 and
   * the first carries the whole free angle.
   */
  gimbalLock: boolean;
}
/** A unit axis and an angle. */
export interface AxisAngle {
  /** Unit axis (`[1, 0, 0]` for the identity). */
  axis: Vec3;
  /** Angle in `[0, π]` (or `[0, 180]` degrees). */
  angle: number;
}

/** A writable array of numbers (for `out` arguments of the views). */
export type NumberArray = number[] | Float32Array | Float64Array;

/** How Davenport angles turn: about the fixed axes (`'extrinsic'`) or the rotated ones (`'intrinsic'`). */
export type DavenportFrame = 'intrinsic' | 'extrinsic';
/**
 * Three Davenport axes, each 3 numbers (any non-zero length: normalised), in the order the
 * turns are named; the middle one perpendicular to the first and the third (to 1e-7).
 */
export type DavenportAxes = readonly [Numbers, Numbers, Numbers];
/** Options of {@link Rotation.asMrp}. */
export interface MrpOptions {
  /** The shadow set `−p/|p|²` (norm ≥ 1) instead of the set of norm ≤ 1. */
  shadow?: boolean;
}
/** Options of {@link Rotation.swingTwist}. */
export interface SwingTwistOptions extends DegreesOptions {
  /**
   * `'swingTwist'` (default): `r = swing.mul(twist)`, the twist applied first;
   * `'twistSwing'`: `r = twist.mul(swing)`. The twist is the same in both orders.
   */
  order?: 'swingTwist' | 'twistSwing';
}

/** The frame of an angular velocity: the rotating body's axes or the fixed world axes. */
export type RateFrameName = 'body' | 'world';
/** The frame of an angular velocity, always given (`ω_body = R⁻¹ ω_world`). */
export interface RateOptions {
  /** `'body'`: about the axes of the rotating body; `'world'`: about the fixed axes. */
  frame: RateFrameName;
}
/** Options of {@link Rotation.derivative} and {@link Rotation.angularVelocityFromDerivative}. */
export interface DerivativeOptions extends RateOptions, QuatOptions {}
