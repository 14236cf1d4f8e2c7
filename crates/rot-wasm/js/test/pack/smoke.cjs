// Smoke test of the installed tarball, as a CommonJS user writes it (no init, no flags).
const assert = require('node:assert/strict');
const rot = require('rot-wasm');

const q = rot.Rotation.fromAxisAngle([0, 1, 0], Math.PI / 2).apply([0, 0, 1]);
q.forEach((v, i) => assert.ok(Math.abs(v - [1, 0, 0][i]) < 1e-15));
assert.throws(() => rot.Rotation.fromEuler('xyq', [0, 0, 0]), RangeError);
const m = rot.quatsToMatrices(new Float32Array([0, 0, 0, 1]));
assert.ok(m instanceof Float32Array && m.length === 9);
console.log(`smoke.cjs ok: rot-wasm ${rot.version()} (require)`);
