// No manual free(): a Rotation is a plain JS object holding four numbers, so creating millions
// keeps wasm memory where it was; splines (which own wasm memory) are freed by wasm-bindgen's
// FinalizationRegistry when collected (checked when run with --expose-gc, as scripts/wasm.sh does).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { setTimeout as sleep } from 'node:timers/promises';
import { rot } from './util.mjs';

const { Rotation, SquadSpline, RotationSpline } = rot;

test('a loop creating 10^6 rotations keeps wasm memory bounded (unchanged)', () => {
  let r = Rotation.fromRotvec([0.01, 0.02, 0.03]);
  const step = Rotation.fromEuler('ZYX', [1e-3, 2e-3, 3e-3]);
  const before = rot.wasmMemoryBytes();
  let sum = 0;
  for (let i = 0; i < 1e6; i++) {
    const k = Rotation.fromQuat([i, 1, 2, 3]); // a new rotation per iteration, never freed by hand
    r = r.mul(step);
    sum += k.magnitude();
  }
  assert.ok(sum > 0 && Number.isFinite(r.magnitude()));
  assert.equal(rot.wasmMemoryBytes(), before);
  console.log(`measured wasm memory after 10^6 rotations: ${rot.wasmMemoryBytes()} bytes (unchanged)`);
});

for (const S of [SquadSpline, RotationSpline]) {
  test(`10^5 ${S.name}s are freed by the FinalizationRegistry (no free() call)`, { skip: typeof globalThis.gc !== 'function' && 'run with --expose-gc' }, async () => {
  const keys = [Rotation.identity(), Rotation.fromRotvec([0, 0, 1]), Rotation.fromRotvec([1, 0, 0])];
  const times = [0, 1, 2];
  const churn = async (n) => {
    for (let i = 0; i < n; i++) new S(times, keys).at(0.5);
    for (let k = 0; k < 5; k++) {
      globalThis.gc();
      await sleep(10);
    }
  };
  await churn(20000);
  const warm = rot.wasmMemoryBytes();
  for (let round = 0; round < 5; round++) await churn(20000);
  // Unfreed, 10^5 splines of three keys would take over 10 MB.
  assert.ok(rot.wasmMemoryBytes() - warm <= 1 << 20, `${rot.wasmMemoryBytes() - warm} bytes more`);
  console.log(`measured wasm memory growth over 10^5 ${S.name}s: ${rot.wasmMemoryBytes() - warm} bytes`);
  // Control: as many splines kept alive do take memory (beyond the space of one round that
  // `warm` includes), so the measure above would see a leak.
  const alive = Array.from({ length: 100000 }, () => new S(times, keys));
  assert.ok(rot.wasmMemoryBytes() - warm >= 4 << 20, `kept alive: ${rot.wasmMemoryBytes() - warm} bytes`);
  assert.equal(alive.length, 100000);
});
}
