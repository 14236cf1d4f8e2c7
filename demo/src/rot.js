// The one place the page imports the rot-wasm package (the browser entry: it instantiates the
// .wasm with top-level await, so there is no init() to call). Every rotation the page shows or
// draws is computed by the package; the rest of the page passes numbers around and draws them.
import * as rot from 'rot-wasm';

export const { Rotation, RotationSpline } = rot;

export const DEG = Math.PI / 180;

/** Package version and whether its SIMD build is running. */
export const about = { version: rot.version(), simd: rot.simd() };

/**
 * Spherical coordinates (ISO 80000-2), radians: toCartesian(r, θ, φ) → [x, y, z];
 * fromCartesian([x, y, z]) → { r, theta, phi, singular }.
 *
 * rot-wasm 0.1 does not export rot-core's `Spherical` (issue 6 does not ask for it), so this
 * read-out is plain trigonometry, written to match rot-core's `Spherical::from_cartesian`
 * (θ = atan2(ρ, z), φ = atan2(y, x) in (−π, π], φ = 0 on the polar axis). It is the only maths
 * on the page that is not the package's; the page says so next to the read-out.
 */
export const spherical = {
  source: 'plain JavaScript trigonometry: rot-wasm 0.1 does not export spherical coordinates',
  toCartesian(r, theta, phi) {
    const s = Math.sin(theta);
    return [r * s * Math.cos(phi), r * s * Math.sin(phi), r * Math.cos(theta)];
  },
  fromCartesian([x, y, z]) {
    const rho = Math.hypot(x, y);
    const r = Math.hypot(rho, z);
    if (r === 0) return { r: 0, theta: 0, phi: 0, singular: 'origin' };
    const theta = Math.atan2(rho, z);
    if (rho === 0) return { r, theta, phi: 0, singular: 'pole' };
    const phi = Math.atan2(y, x);
    return { r, theta, phi: phi <= -Math.PI ? Math.PI : phi + 0, singular: 'none' };
  },
};
