// The one place the page imports the rot-wasm package (the browser entry: it instantiates the
// .wasm with top-level await, so there is no init() to call). Every rotation the page shows or
// draws is computed by the package; the rest of the page passes numbers around and draws them.
import * as rot from 'rot-wasm';

export const { Rotation } = rot;

/**
 * The squad spline (C1) and the C2 spline (scipy's `RotationSpline`: continuous angular rate and
 * acceleration). Packages that predate the C2 spline export the squad spline under the name
 * `RotationSpline`; there `C2Spline` is null and the page says that the curve is missing.
 */
export const SquadSpline = rot.SquadSpline ?? rot.RotationSpline;
export const C2Spline = rot.SquadSpline ? rot.RotationSpline : null;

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
