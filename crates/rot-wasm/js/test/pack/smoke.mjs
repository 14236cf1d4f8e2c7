// Smoke test of the installed tarball, as an ES module user writes it (no init, no flags).
import assert from 'node:assert/strict';
import { Rotation, quatsToEuler, simd, version } from 'rot-wasm';

const r = Rotation.fromEuler('ZYX', [30, 45, 60], { degrees: true });
const e = r.asEuler('ZYX', { degrees: true });
e.forEach((v, i) => assert.ok(Math.abs(v - [30, 45, 60][i]) < 1e-12));
assert.throws(() => Rotation.fromQuat([0, 0, 0, 0]), RangeError);
const back = quatsToEuler('ZYX', new Float64Array(r.asQuat()), { degrees: true });
assert.ok(back instanceof Float64Array && Math.abs(back[1] - 45) < 1e-12);
assert.equal(simd(), true);
console.log(`smoke.mjs ok: rot-wasm ${version()} (import)`);
