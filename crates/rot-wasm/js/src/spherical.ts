// Spherical coordinates (ISO 80000-2) to and from Cartesian points.
import * as raw from '#glue';
import { DEG_OPTS, number, numbers, options } from './checks.js';
import { refused, show } from './errors.js';
import { out3, out4 } from './memory.js';
import type { DegreesOptions, Numbers, Vec3 } from './types.js';

/**
 * Where spherical coordinates are degenerate: `'pole'` on the polar axis (x = y = 0, r > 0: the
 * azimuth is undefined and reported as 0), `'origin'` at the origin (both angles reported as 0),
 * else `'none'`.
 */
export type SphericalSingularity = 'none' | 'pole' | 'origin';

/**
 * Spherical coordinates (ISO 80000-2, the physics convention): radius `r ≥ 0`, polar angle
 * `theta` from +z in `[0, π]`, azimuth `phi` from +x toward +y in `(−π, π]`.
 */
export interface Spherical {
  /** Distance from the origin. */
  r: number;
  /** Polar angle from +z, `[0, π]` (or `[0, 180]` degrees). */
  theta: number;
  /** Azimuth from +x toward +y, `(−π, π]` (or `(−180, 180]` degrees). */
  phi: number;
}

/** What {@link sphericalFromCartesian} returns: the coordinates and where they are degenerate. */
export interface SphericalResult extends Spherical {
  /** `'pole'` (then `phi` is 0), `'origin'` (then `theta` and `phi` are 0) or `'none'`. */
  singularity: SphericalSingularity;
}

const SINGULARITIES: readonly SphericalSingularity[] = ['none', 'pole', 'origin'];

/**
 * The Cartesian point `[r sinθ cosφ, r sinθ sinφ, r cosθ]` of the spherical coordinates
 * `(r, theta, phi)` (ISO 80000-2; angles in radians unless `degrees`). Angles outside their
 * canonical ranges are accepted and name the point they reach (rot-core's `Spherical::new`).
 * @throws TypeError for a non-number; RangeError for NaN or infinite input or `r < 0`.
 */
export function sphericalToCartesian(r: number, theta: number, phi: number, opts?: DegreesOptions): Vec3 {
  const where = 'sphericalToCartesian';
  number(where, 'r', r);
  number(where, 'theta', theta);
  number(where, 'phi', phi);
  const o = options(where, opts, DEG_OPTS);
  if (raw.spherical_to_cartesian(r, theta, phi, o.degrees === true) !== 0) {
    throw refused(where, `r = ${r}, theta = ${theta}, phi = ${phi}`);
  }
  return out3();
}

/**
 * The canonical spherical coordinates of the point `v` (3 numbers; ISO 80000-2, angles in
 * radians unless `degrees`): `r = |v|`, `theta = atan2(hypot(x, y), z)`, `phi = atan2(y, x)`
 * (rot-core's `Spherical::from_cartesian`: no overflow or underflow in `r`, `−π` reported as
 * `π`), and whether `v` is on the polar axis or at the origin.
 * @throws TypeError for a non-array; RangeError for a length other than 3, NaN or infinite
 * components, or `|v|` beyond the largest finite number.
 */
export function sphericalFromCartesian(v: Numbers, opts?: DegreesOptions): SphericalResult {
  const where = 'sphericalFromCartesian';
  numbers(where, 'v', v, 3);
  const o = options(where, opts, DEG_OPTS);
  if (raw.spherical_from_cartesian(v[0], v[1], v[2], o.degrees === true) !== 0) throw refused(where, `v = ${show(v)}`);
  const [r, theta, phi, flag] = out4();
  return { r, theta, phi, singularity: SINGULARITIES[flag] ?? 'none' };
}
