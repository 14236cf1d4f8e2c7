// The one place the page imports the rot-wasm package (the browser entry: it instantiates the
// .wasm with top-level await, so there is no init() to call). Every rotation the page shows or
// draws is computed by the package; the rest of the page passes numbers around and draws them.
import * as rot from 'rot-wasm';

// SquadSpline: squad through the keys (C1), and piecewise slerp; RotationSpline: the C2 spline
// (scipy's); integrateRates / integrateDeltaAngles: gyro recordings on typed arrays;
// rotateVectors: many vectors rotated at once; Madgwick / Mahony: the AHRS filters, one update
// per sample or a run over a whole recording.
export const { Rotation, SquadSpline, RotationSpline, integrateRates, integrateDeltaAngles, rotateVectors, Madgwick, Mahony } = rot;

/** Package version and whether its SIMD build is running. */
export const about = { version: rot.version(), simd: rot.simd() };

/**
 * Spherical coordinates (ISO 80000-2: θ from +z, φ from +x toward +y), the package's
 * rot-core `Spherical`: toCartesian(r, θ, φ, opts) → [x, y, z];
 * fromCartesian([x, y, z], opts) → { r, theta, phi, singularity: 'none' | 'pole' | 'origin' }.
 * Radians unless `{ degrees: true }`.
 */
export const spherical = {
  toCartesian: (r, theta, phi, opts) => rot.sphericalToCartesian(r, theta, phi, opts),
  fromCartesian: (p, opts) => rot.sphericalFromCartesian(p, opts),
};
