// Spherical coordinates (ISO 80000-2) through the package: rot-core's `Spherical` (bit for bit
// against rot-core is checked in the wasm-bindgen tests, tests/cases/mod.rs); here the values a
// user sees, the singularity flags, degrees, round trips and bad input.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { rng, rot } from './util.mjs';

const { sphericalFromCartesian, sphericalToCartesian } = rot;
const PI = Math.PI;
const D = 180 / PI;

test('exact values on the axes, the flags at the poles and the origin', () => {
  assert.deepEqual(sphericalFromCartesian([0, 2, 0]), { r: 2, theta: PI / 2, phi: PI / 2, singularity: 'none' });
  assert.deepEqual(sphericalFromCartesian([3, 0, 0]), { r: 3, theta: PI / 2, phi: 0, singularity: 'none' });
  assert.deepEqual(sphericalFromCartesian([-1, 0, 0]), { r: 1, theta: PI / 2, phi: PI, singularity: 'none' });
  // −π (from y = −0) is reported as π, −0 as +0: φ in (−π, π]
  assert.deepEqual(sphericalFromCartesian([-1, -0, 0]), { r: 1, theta: PI / 2, phi: PI, singularity: 'none' });
  assert.ok(Object.is(sphericalFromCartesian([1, -0, 0]).phi, 0));
  assert.deepEqual(sphericalFromCartesian([0, 0, 2.5]), { r: 2.5, theta: 0, phi: 0, singularity: 'pole' });
  assert.deepEqual(sphericalFromCartesian([0, 0, -3]), { r: 3, theta: PI, phi: 0, singularity: 'pole' });
  assert.deepEqual(sphericalFromCartesian([0, 0, 0]), { r: 0, theta: 0, phi: 0, singularity: 'origin' });
  assert.deepEqual(sphericalFromCartesian(new Float64Array([-0, 0, -0])), { r: 0, theta: 0, phi: 0, singularity: 'origin' });
  assert.deepEqual(sphericalFromCartesian([0, 2, 0], { degrees: true }), { r: 2, theta: 90, phi: 90, singularity: 'none' });
  assert.deepEqual(sphericalFromCartesian([0, 0, -1], { degrees: true }), { r: 1, theta: 180, phi: 0, singularity: 'pole' });
  assert.ok(sphericalToCartesian(0, 1, 2).every((x) => x === 0)); // ±0: r sinθ cosφ keeps the sign
  assert.deepEqual(sphericalToCartesian(2, 0, 0.7), [0, 0, 2]);
  assert.deepEqual(sphericalToCartesian(2, 0, 0.7, { degrees: true }), [0, 0, 2]);
});

test('values agree with the textbook formulas and round-trip (random points, radians and degrees)', () => {
  const rand = rng(5);
  let worstAngle = 0;
  let worstPoint = 0;
  for (let k = 0; k < 2000; k++) {
    const scale = 10 ** (rand() * 40 - 20);
    const p = [rand() - 0.5, rand() - 0.5, rand() - 0.5].map((x) => x * scale);
    const s = sphericalFromCartesian(p);
    assert.equal(s.singularity, 'none');
    const r = Math.hypot(...p);
    assert.ok(Math.abs(s.r - r) <= 4e-16 * r, `r of ${p}: ${s.r} vs ${r}`);
    assert.ok(s.theta >= 0 && s.theta <= PI && s.phi > -PI && s.phi <= PI);
    worstAngle = Math.max(worstAngle, Math.abs(s.theta - Math.atan2(Math.hypot(p[0], p[1]), p[2])), Math.abs(s.phi - Math.atan2(p[1], p[0])));
    const back = sphericalToCartesian(s.r, s.theta, s.phi);
    for (let i = 0; i < 3; i++) worstPoint = Math.max(worstPoint, Math.abs(back[i] - p[i]) / r);
    const sd = sphericalFromCartesian(p, { degrees: true });
    assert.deepEqual([sd.r, sd.singularity], [s.r, s.singularity]);
    assert.ok(Math.abs(sd.theta - s.theta * D) <= 1e-13 && Math.abs(sd.phi - s.phi * D) <= 1e-13);
    const backd = sphericalToCartesian(sd.r, sd.theta, sd.phi, { degrees: true });
    for (let i = 0; i < 3; i++) assert.ok(Math.abs(backd[i] - p[i]) <= 2e-15 * r);
  }
  assert.ok(worstAngle <= 1e-15, `angles vs Math.atan2: ${worstAngle}`);
  assert.ok(worstPoint <= 1e-15, `round trip: ${worstPoint}`);
  console.log(`measured spherical: angles vs Math.atan2 ${worstAngle.toExponential(2)} rad, round trip ${worstPoint.toExponential(2)} relative`);
});

test('no overflow or underflow in r; angles outside the canonical ranges name the point they reach', () => {
  const big = sphericalFromCartesian([1e300, -1e300, 1e300]);
  assert.ok(Math.abs(big.r - Math.sqrt(3) * 1e300) <= 1e285);
  const tiny = sphericalFromCartesian([3e-320, 4e-320, 0]);
  assert.ok(Math.abs(tiny.r - 5e-320) <= 1e-323, `${tiny.r}`);
  const a = sphericalToCartesian(1.5, -0.4, 7);
  const b = sphericalToCartesian(1.5, 0.4, 7 - PI);
  for (let i = 0; i < 3; i++) assert.ok(Math.abs(a[i] - b[i]) <= 1e-15);
  const c = sphericalFromCartesian(sphericalToCartesian(1, 4, 10));
  assert.ok(c.theta <= PI && c.phi <= PI && c.phi > -PI);
});

test('bad input: TypeError or RangeError with a message, and the module keeps working', () => {
  const cases = [
    [() => sphericalFromCartesian([1, 2]), RangeError, /^sphericalFromCartesian: v must have 3 numbers, got 2/],
    [() => sphericalFromCartesian('1,2,3'), TypeError, /^sphericalFromCartesian: v must be an array of 3 numbers, got string/],
    [() => sphericalFromCartesian([1, '2', 3]), TypeError, /v\[1\] must be a number, got string 2/],
    [() => sphericalFromCartesian([NaN, 0, 0]), RangeError, /^sphericalFromCartesian: v = \[NaN, 0, 0\]: input contains NaN or infinity/],
    [() => sphericalFromCartesian([0, Infinity, 0]), RangeError, /NaN or infinity/],
    [() => sphericalFromCartesian([1.5e308, 1.5e308, 0]), RangeError, /radius \|v\| overflows the largest finite number/],
    [() => sphericalFromCartesian([1, 2, 3], { degree: true }), TypeError, /unknown option "degree" \(known: degrees\)/],
    [() => sphericalToCartesian(-1, 0, 0), RangeError, /^sphericalToCartesian: r = -1, theta = 0, phi = 0: .*radius must be >= 0/],
    [() => sphericalToCartesian(1, NaN, 0), RangeError, /theta = NaN.*NaN or infinity/],
    [() => sphericalToCartesian(1, 0, -Infinity), RangeError, /NaN or infinity/],
    [() => sphericalToCartesian('1', 0, 0), TypeError, /^sphericalToCartesian: r must be a number, got string 1/],
    [() => sphericalToCartesian(1, 0), TypeError, /phi must be a number, got undefined/],
    [() => sphericalToCartesian(1, 0, 0, { degrees: 'yes' }), TypeError, /option degrees must be a boolean/],
  ];
  for (const [call, E, pattern] of cases) {
    assert.throws(call, (e) => {
      assert.ok(!(e instanceof WebAssembly.RuntimeError), `wasm trap: ${e}`);
      assert.equal(e.constructor, E, `${e.constructor.name}: ${e.message}`);
      assert.match(e.message, pattern);
      return true;
    });
    assert.deepEqual(sphericalFromCartesian([0, 0, 2]), { r: 2, theta: 0, phi: 0, singularity: 'pole' });
  }
});
