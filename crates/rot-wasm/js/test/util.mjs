// Shared helpers of the node --test suites (they test the built package in ../../pkg).
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
export const pkgDir = join(here, '../../pkg');
export const rot = await import(join(pkgDir, 'dist/rot-wasm.mjs'));
export const rotCjs = createRequire(import.meta.url)(join(pkgDir, 'dist/rot-wasm.cjs'));

/** The rows of a scipy reference CSV (crates/rot-core/tests/reference) as objects of strings. */
export function csv(name) {
  const text = readFileSync(join(here, '../../../rot-core/tests/reference', name), 'utf8');
  const [head, ...lines] = text.split('\n').filter((l) => l.length > 0);
  const cols = head.split(',');
  return lines.map((l) => {
    const f = l.split(',');
    return Object.fromEntries(cols.map((c, i) => [c, f[i]]));
  });
}

export const num = (row, ...names) => names.map((n) => Number(row[n]));

/** The angle between two unit quaternions [x, y, z, w] (q ≡ −q), accurate near 0. */
export function quatAngle(a, b) {
  // |a ∓ b| = 2 sin(θ/4) for the angle θ between the rotations (the sign that makes it shortest).
  const s = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
  let c2 = 0;
  for (let i = 0; i < 4; i++) c2 += (a[i] - s * b[i]) ** 2;
  return 4 * Math.asin(Math.min(1, Math.sqrt(c2) / 2));
}

/** The difference of two angles modulo 2π, in [0, π]. */
export function angleDiff(a, b) {
  const d = Math.abs(a - b) % (2 * Math.PI);
  return Math.min(d, 2 * Math.PI - d);
}

/** A small deterministic generator in [0, 1). */
export function rng(seed = 1) {
  let s = seed >>> 0 || 1;
  return () => {
    s ^= s << 13;
    s ^= s >>> 17;
    s ^= s << 5;
    return (s >>> 0) / 4294967296;
  };
}

/** Reports a measured worst case (shown with `node --test` output). */
export function measured(what, value) {
  console.log(`measured ${what}: ${value.toExponential(2)}`);
}
