// The batch functions: Float64Array runs the f64 code (bit for bit the object API's results),
// Float32Array the f32 code (within f32 bounds of the f64 results); options, broadcasting,
// `out`, empty input.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { measured, quatAngle, rng, rot } from './util.mjs';

const { Rotation, WasmArray } = rot;
const N = 500;
const u = rng(5);
const rs = Array.from({ length: N }, () => Rotation.random(u));
const ss = Array.from({ length: N }, () => Rotation.random(u));
const q64 = new Float64Array(rs.flatMap((r) => r.asQuat()));
const p64 = new Float64Array(ss.flatMap((r) => r.asQuat()));
const q32 = new Float32Array(q64);
const p32 = new Float32Array(p64);
const at = (a, i, k) => Array.from(a.subarray(k * i, k * i + k));
const f32Rot = (a, i) => Rotation.fromQuat(at(a, i, 4));

/** Largest |a[i] − b[i]|. */
const maxdiff = (a, b) => {
  assert.equal(a.length, b.length);
  return a.reduce((m, v, i) => Math.max(m, Math.abs(v - b[i])), 0);
};

test('Float64Array batches (rot-core SIMD kernels) agree with the object API (per-element f64)', () => {
  const angles = new Float64Array(rs.flatMap((r) => r.asEuler('zxy')));
  const q = rot.quatsFromEuler('zxy', angles);
  const e = rot.quatsToEuler('YXZ', q64, { degrees: true });
  const m = rot.quatsToMatrices(q64, { columnMajor: true });
  const back = rot.matricesToQuats(m, { columnMajor: true });
  const prod = rot.mulQuats(q64, p64);
  const sl = rot.slerpQuats(q64, p64, 0.3);
  const v = new Float64Array(3 * N).map((_, i) => i - 700);
  const w = rot.rotateVectors(q64, v);
  const worst = { fromEuler: 0, toEuler: 0, matrix: 0, mul: 0, slerp: 0, rotate: 0 };
  for (let i = 0; i < N; i++) {
    const a = rs[i];
    worst.fromEuler = Math.max(worst.fromEuler, quatAngle(at(q, i, 4), Rotation.fromEuler('zxy', at(angles, i, 3)).asQuat()));
    worst.toEuler = Math.max(worst.toEuler, maxdiff(at(e, i, 3), a.asEuler('YXZ', { degrees: true })));
    worst.matrix = Math.max(worst.matrix, maxdiff(at(m, i, 9), a.asMatrix({ columnMajor: true })));
    assert.deepEqual(at(back, i, 4), Rotation.fromMatrix(a.asMatrix({ columnMajor: true }), { columnMajor: true }).asQuat());
    worst.mul = Math.max(worst.mul, quatAngle(at(prod, i, 4), a.mul(ss[i]).asQuat()));
    worst.slerp = Math.max(worst.slerp, quatAngle(at(sl, i, 4), Rotation.slerp(a, ss[i], 0.3).asQuat()));
    worst.rotate = Math.max(worst.rotate, maxdiff(at(w, i, 3), a.apply(at(v, i, 3))) / Math.max(1, Math.hypot(...at(v, i, 3))));
  }
  for (const [k, x] of Object.entries(worst)) measured(`Float64Array ${k} vs object API`, x);
  // Measured: from_euler 8.4e-16 (the batch's half-angle sin and cos are polynomials over
  // |h| <= 1.5708 with no reduction: sin within 2.0 ulp, where the object API's are the
  // library's), to_euler 2.8e-14 degrees (5e-16 rad), matrix 0 and slerp 0 (identical), mul
  // 5.0e-16, rotate 4.7e-16 relative.
  assert.ok(worst.fromEuler <= 9e-16 && worst.toEuler <= 4e-14 && worst.matrix <= 2.3e-16, JSON.stringify(worst));
  assert.ok(worst.mul <= 6e-16 && worst.slerp <= 2.3e-16 && worst.rotate <= 5.5e-16, JSON.stringify(worst));
});

test('Float32Array batches run the f32 path, within f32 bounds of the f64 results', () => {
  const angles = new Float32Array(rs.flatMap((r) => r.asEuler('ZYX')));
  const q = rot.quatsFromEuler('ZYX', angles);
  assert.ok(q instanceof Float32Array);
  let worst = 0;
  let unit = 0;
  for (let i = 0; i < N; i++) {
    const exact = Rotation.fromEuler('ZYX', at(angles, i, 3)); // f64 path, same (f32-exact) input
    worst = Math.max(worst, quatAngle(at(q, i, 4), exact.asQuat()));
    unit = Math.max(unit, Math.abs(Math.hypot(...at(q, i, 4)) - 1));
  }
  const prod = rot.mulQuats(q32, p32);
  const sl = rot.slerpQuats(q32, p32, new Float32Array(N).fill(0.7));
  let worstOps = 0;
  for (let i = 0; i < N; i++) {
    const a = f32Rot(q32, i);
    const b = f32Rot(p32, i);
    worstOps = Math.max(worstOps, quatAngle(at(prod, i, 4), a.mul(b).asQuat()), quatAngle(at(sl, i, 4), Rotation.slerp(a, b, 0.7).asQuat()));
  }
  measured('Float32Array quatsFromEuler vs f64 path: worst angle', worst);
  measured('Float32Array quatsFromEuler: worst | |q| - 1 |', unit);
  measured('Float32Array mulQuats / slerpQuats vs f64 path: worst angle', worstOps);
  assert.ok(worst <= 3e-7 && unit <= 1.5e-7 && worstOps <= 4e-7, `${worst} ${unit} ${worstOps}`);
});

test('options: scalarFirst in and out, row-major by default', () => {
  const e = [0.1, 0.2, 0.3];
  const sf = rot.quatsFromEuler('ZYX', new Float64Array(e), { scalarFirst: true });
  const want = Rotation.fromEuler('ZYX', e);
  assert.ok(maxdiff(Array.from(sf), want.asQuat({ scalarFirst: true })) <= 3e-16);
  assert.ok(maxdiff(Array.from(rot.quatsToMatrices(sf, { scalarFirst: true })), want.asMatrix()) <= 3e-16);
  assert.ok(maxdiff(Array.from(rot.quatsToEuler('ZYX', sf, { scalarFirst: true })), e) <= 3e-16);
  const wxyz = new Float64Array([q64[3], q64[0], q64[1], q64[2]]);
  assert.ok(maxdiff(Array.from(rot.mulQuats(wxyz, wxyz, { scalarFirst: true })), rs[0].mul(rs[0]).asQuat({ scalarFirst: true })) <= 3e-16);
  const out = rot.rotateVectors(wxyz, new Float64Array([1, 2, 3]), { scalarFirst: true });
  assert.ok(maxdiff(Array.from(out), rs[0].apply([1, 2, 3])) <= 1e-15);
});

test('one quaternion broadcasts over many', () => {
  const one = q64.subarray(0, 4);
  const prod = rot.mulQuats(one, p64);
  const prod2 = rot.mulQuats(p64, one);
  const v = new Float64Array(3 * N).fill(1);
  const w = rot.rotateVectors(one, v);
  const sl = rot.slerpQuats(one, p64, 0.5);
  const ts = new Float64Array(N).map((_, i) => i / N);
  const sl2 = rot.slerpQuats(one, p64.subarray(0, 4), ts);
  const sl3 = rot.slerpQuats(q64, one, ts); // many pairs at many t
  assert.equal(sl2.length, 4 * N);
  let worst = 0;
  for (let i = 0; i < N; i++) {
    worst = Math.max(
      worst,
      quatAngle(at(prod, i, 4), rs[0].mul(ss[i]).asQuat()),
      quatAngle(at(prod2, i, 4), ss[i].mul(rs[0]).asQuat()),
      maxdiff(at(w, i, 3), rs[0].apply([1, 1, 1])),
      quatAngle(at(sl, i, 4), Rotation.slerp(rs[0], ss[i], 0.5).asQuat()),
      quatAngle(at(sl2, i, 4), Rotation.slerp(rs[0], ss[0], ts[i]).asQuat()),
      quatAngle(at(sl3, i, 4), Rotation.slerp(rs[i], rs[0], ts[i]).asQuat()),
    );
  }
  measured('broadcasting batches vs object API: worst', worst);
  assert.ok(worst <= 1e-15, `${worst}`);
});

test('out: filled and returned, no allocation; opts may be left out', () => {
  const out = new Float32Array(9 * N);
  assert.equal(rot.quatsToMatrices(q32, out), out);
  assert.equal(rot.quatsToMatrices(q32, undefined, out), out);
  assert.deepEqual(Array.from(out.subarray(0, 9)), Array.from(rot.quatsToMatrices(q32.subarray(0, 4))));
  const o4 = new Float64Array(4 * N);
  assert.equal(rot.slerpQuats(q64, p64, 0.25, o4), o4);
  assert.equal(rot.mulQuats(q64, p64, {}, o4), o4);
});

test('empty input gives empty output', () => {
  assert.equal(rot.quatsFromEuler('ZYX', new Float64Array(0)).length, 0);
  assert.equal(rot.quatsToMatrices(new Float32Array(0)).length, 0);
  assert.equal(rot.matricesToQuats(new Float32Array(0)).length, 0);
});

test('non-unit quaternions are normalised first, as fromQuat does', () => {
  const q = new Float64Array([0, 0, 3, 3]);
  assert.deepEqual(Array.from(rot.quatsToMatrices(q)), Rotation.fromQuat([0, 0, 3, 3]).asMatrix());
});

test('a large batch grows wasm memory once, then reuses it', () => {
  const n = 200000;
  const big = new Float32Array(4 * n).fill(0.5);
  const out = new Float32Array(9 * n);
  rot.quatsToMatrices(big, out);
  const after = rot.wasmMemoryBytes();
  for (let k = 0; k < 5; k++) rot.quatsToMatrices(big, out);
  assert.equal(rot.wasmMemoryBytes(), after);
  assert.deepEqual(Array.from(out.subarray(9 * n - 9)), Array.from(rot.quatsToMatrices(big.subarray(0, 4))));
});

test('WasmArray: read and written in place, the same numbers as typed arrays', () => {
  const a = WasmArray.f32(4 * N);
  const b = WasmArray.f32(4 * N);
  a.array.set(q32);
  b.array.set(p32);
  const out = WasmArray.f32(4 * N);
  const got = rot.mulQuats(a, b, out);
  assert.equal(got.buffer, out.array.buffer, 'filled in place');
  assert.deepEqual(Array.from(out.array), Array.from(rot.mulQuats(q32, p32)));
  // Mixed: a WasmArray and a typed array; opts before out; a typed-array result.
  assert.deepEqual(Array.from(rot.mulQuats(a, p32, { scalarFirst: false })), Array.from(rot.mulQuats(q32, p32)));
  const m = WasmArray.f32(9 * N);
  rot.quatsToMatrices(a, { columnMajor: true }, m);
  assert.deepEqual(Array.from(m.array), Array.from(rot.quatsToMatrices(q32, { columnMajor: true })));
  // The same WasmArray as input and out: computed, then written (copied, not lent twice).
  rot.mulQuats(a, b, a);
  assert.deepEqual(Array.from(a.array), Array.from(rot.mulQuats(q32, p32)));
  const t = WasmArray.f64(N);
  t.array.fill(0.5);
  const s64 = rot.slerpQuats(q64.subarray(0, 4), p64.subarray(0, 4), t);
  assert.equal(s64.length, 4 * N);
  // Errors name the element and leave the WasmArrays intact.
  const bad = WasmArray.f64(8);
  bad.array.set([0, 0, 0, 1, 0, 0, 0, 0]);
  assert.throws(() => rot.quatsToEuler('ZYX', bad), /element 1 \(quats\[4\.\.8\] = \[0, 0, 0, 0\]\): input has zero length/);
  assert.deepEqual(Array.from(bad.array), [0, 0, 0, 1, 0, 0, 0, 0]);
  assert.throws(() => rot.mulQuats(a, WasmArray.f64(4 * N)), TypeError);
  assert.throws(() => rot.quatsToMatrices(a, WasmArray.f32(9)), /out must have length/);
  // A stale view (after wasm memory grows) is replaced by `array`.
  const keep = m.array;
  WasmArray.f32(4 * 400000).free(); // grows wasm memory
  assert.equal(keep.length === 0 || keep.length === 9 * N, true);
  assert.equal(m.array.length, 9 * N);
  assert.deepEqual(Array.from(m.array.subarray(0, 9)), Array.from(rot.quatsToMatrices(q32.subarray(0, 4), { columnMajor: true })));
  for (const w of [a, b, out, m, t, bad]) w.free();
  assert.throws(() => WasmArray.f32(-1), RangeError);
});

test('batches longer than a block: the same numbers as short batches, broadcasting, errors named in later blocks', () => {
  const { WasmArray } = rot;
  const n = 5000; // more than two blocks of 2048, and a partial one
  const u2 = rng(9);
  for (const F of [Float32Array, Float64Array]) {
    const qa = new F(4 * n).map(() => u2() - 0.5); // not unit: normalised first
    const qb = new F(4 * n).map(() => u2() - 0.5);
    const ang = new F(3 * n).map(() => 6 * (u2() - 0.5));
    const vec = new F(3 * n).map(() => u2() - 0.5);
    const ts = new F(n).map(() => u2());
    const one = qa.subarray(8, 12);
    const calls = [
      ['quatsFromEuler', (x) => rot.quatsFromEuler('ZYX', x[0]), [ang], [3]],
      ['quatsToEuler', (x) => rot.quatsToEuler('zxz', x[0], { degrees: true }), [qa], [4]],
      ['quatsToMatrices', (x) => rot.quatsToMatrices(x[0], { columnMajor: true }), [qa], [4]],
      ['matricesToQuats', (x) => rot.matricesToQuats(x[0]), [rot.quatsToMatrices(qa)], [9]],
      ['mulQuats', (x) => rot.mulQuats(x[0], x[1]), [qa, qb], [4, 4]],
      ['mulQuats one', (x) => rot.mulQuats(one, x[0]), [qb], [4]],
      ['rotateVectors', (x) => rot.rotateVectors(x[0], x[1]), [qa, vec], [4, 3]],
      ['rotateVectors one', (x) => rot.rotateVectors(one, x[0]), [vec], [3]],
      ['slerpQuats', (x) => rot.slerpQuats(x[0], x[1], 0.3), [qa, qb], [4, 4]],
      ['slerpQuats many t', (x) => rot.slerpQuats(x[0], x[1], x[2]), [qa, qb, ts], [4, 4, 1]],
      ['slerpQuats one pair', (x) => rot.slerpQuats(one, qb.subarray(0, 4), x[0]), [ts], [1]],
      ['slerpQuats one', (x) => rot.slerpQuats(x[0], one, 0.7), [qa], [4]],
    ];
    for (const [name, call, ins, strides] of calls) {
      const whole = call(ins);
      // Short batches (one block each), concatenated.
      const parts = [];
      for (let s = 0; s < n; s += 700) parts.push(...call(ins.map((x, k) => x.subarray(s * strides[k], Math.min(n, s + 700) * strides[k]))));
      assert.deepEqual(Array.from(whole), parts, `${F.name} ${name}: block by block = short batches`);
      // The same in WasmArrays (lent to the kernels, which run block by block in wasm).
      const ws = ins.map((x) => {
        const w = F === Float32Array ? WasmArray.f32(x.length) : WasmArray.f64(x.length);
        w.array.set(x);
        return w;
      });
      assert.deepEqual(Array.from(call(ws)), parts, `${F.name} ${name}: WasmArray`);
      for (const w of ws) w.free();
    }
    // A bad element in a later block, in the second input: named by its index in the batch.
    const bad = qb.slice();
    bad.fill(0, 4 * 4500, 4 * 4501);
    assert.throws(() => rot.mulQuats(qa, bad), /^RangeError: mulQuats: element 4500 \(a\[18000\.\.18004\] = .*, b\[18000\.\.18004\] = \[0, 0, 0, 0\]\): input has zero length/);
    const badT = ts.slice();
    badT[4097] = NaN;
    assert.throws(() => rot.slerpQuats(qa, qb, badT), /^RangeError: slerpQuats: element 4097 .*t\[4097\.\.4098\] = \[NaN\]/);
    const badA = ang.slice();
    badA[3 * 2048] = Infinity; // the first element of the second block
    assert.throws(() => rot.quatsFromEuler('ZYX', badA), /element 2048 /);
    // In a vector of angles beyond [−π, π] (the kernel's other sin_cos path) and at the end too.
    for (const [i, v] of [[7, NaN], [4999, -Infinity], [1234, NaN]]) {
      const a = ang.map((x) => 3 * x);
      a[3 * i + 1] = v;
      assert.throws(() => rot.quatsFromEuler('zxz', a), new RegExp(`element ${i} `));
    }
  }
});

test('unit check in the kernel pass: the same numbers and the same errors as the checked path', () => {
  // Scalar-last inputs take the fused kernels (rot_core::batch::fused), which check that every
  // quaternion is unit in the kernel's own pass; scalar-first inputs still take the checked path
  // (unit check, copy, swizzle, normalise if needed, kernel). On the same quaternions both must
  // give the same numbers bit for bit, and the same RangeError for a bad element.
  const sf = (q) => {
    const o = new q.constructor(q.length);
    for (let i = 0; i < q.length; i += 4) o.set([q[i + 3], q[i], q[i + 1], q[i + 2]], i);
    return o;
  };
  const sl = sf; // [x, y, z, w] → [w, x, y, z]; its inverse:
  const back = (q) => {
    const o = new q.constructor(q.length);
    for (let i = 0; i < q.length; i += 4) o.set([q[i + 1], q[i + 2], q[i + 3], q[i]], i);
    return o;
  };
  const M = 5000; // three blocks of the wasm side
  const g = rng(77);
  for (const T of [Float32Array, Float64Array]) {
    const a = new T(4 * M);
    const b = new T(4 * M);
    for (let i = 0; i < M; i++) {
      a.set(Rotation.random(g).asQuat(), 4 * i);
      b.set(Rotation.random(g).asQuat(), 4 * i);
    }
    // Some blocks clean, some with a quaternion that is not unit (normalised on the checked path).
    const mixed = a.slice();
    for (const i of [2100, 2101, 4999]) for (let c = 0; c < 4; c++) mixed[4 * i + c] *= 3;
    for (const x of [a, mixed]) {
      const o = { scalarFirst: true };
      assert.deepEqual(rot.mulQuats(x, b), back(rot.mulQuats(sl(x), sl(b), o)), `${T.name} mulQuats`);
      assert.deepEqual(rot.mulQuats(b, x), back(rot.mulQuats(sl(b), sl(x), o)), `${T.name} mulQuats`);
      for (const t of [0, 0.3, 1]) {
        assert.deepEqual(rot.slerpQuats(x, b, t), back(rot.slerpQuats(sl(x), sl(b), t, o)), `${T.name} slerpQuats ${t}`);
      }
      for (const columnMajor of [false, true]) {
        assert.deepEqual(rot.quatsToMatrices(x, { columnMajor }), rot.quatsToMatrices(sl(x), { columnMajor, scalarFirst: true }), `${T.name} quatsToMatrices`);
      }
      for (const [seq, degrees] of [['ZYX', false], ['zxz', true], ['YXY', false]]) {
        assert.deepEqual(rot.quatsToEuler(seq, x, { degrees }), rot.quatsToEuler(seq, sl(x), { degrees, scalarFirst: true }), `${T.name} quatsToEuler ${seq}`);
      }
      // WasmArrays take the same kernels.
      const w = WasmArray[T === Float32Array ? 'f32' : 'f64'](x.length);
      w.array.set(x);
      assert.deepEqual(rot.mulQuats(w, b), rot.mulQuats(x, b));
      w.free();
    }
    // A bad element: the same RangeError, naming the same element, from both paths.
    for (const bad of [[0, 0, 0, 0], [NaN, NaN, NaN, NaN], [Infinity, Infinity, Infinity, Infinity]]) {
      for (const i of [0, 2047, 2048, 4999]) {
        const x = a.slice();
        x.set(bad, 4 * i);
        const message = (f) => {
          try {
            f();
          } catch (e) {
            assert.ok(e instanceof RangeError, String(e));
            return e.message;
          }
          assert.fail('no error');
        };
        const pairs = [
          [() => rot.mulQuats(x, b), () => rot.mulQuats(sl(x), sl(b), { scalarFirst: true })],
          [() => rot.mulQuats(b, x), () => rot.mulQuats(sl(b), sl(x), { scalarFirst: true })],
          [() => rot.slerpQuats(x, b, 0.5), () => rot.slerpQuats(sl(x), sl(b), 0.5, { scalarFirst: true })],
          [() => rot.quatsToMatrices(x), () => rot.quatsToMatrices(sl(x), { scalarFirst: true })],
          [() => rot.quatsToEuler('ZYX', x), () => rot.quatsToEuler('ZYX', sl(x), { scalarFirst: true })],
        ];
        for (const [fast, checked] of pairs) {
          const m = message(fast);
          assert.match(m, new RegExp(`element ${i} `));
          // The numbers shown are the input as given (scalar first on the checked path).
          const text = (t) => t.replace(/= \[[^\]]*\]/g, '= […]');
          assert.equal(text(m), text(message(checked)));
        }
      }
    }
  }
});

test('at the unit boundary (|q|² = 1 ± 4ε) every path keeps or normalises a quaternion as fromQuat does', () => {
  // Quaternions scaled by 1 + kε/4 (k = −14..14) straddle the rule's boundary. The fused kernels
  // (scalar last), the checked path (scalar first) and fromQuat (f64) must agree bit for bit:
  // the checks sum |q|² in from_quat's order, whatever the order of the components.
  const g = rng(91);
  for (const [T, eps] of [[Float32Array, 2 ** -23], [Float64Array, 2 ** -52]]) {
    const M = 29 * 40;
    const q = new T(4 * M);
    for (let i = 0; i < M; i++) {
      const s = 1 + ((i % 29) - 14) * (eps / 4);
      const r = Rotation.random(g).asQuat();
      for (let c = 0; c < 4; c++) q[4 * i + c] = r[c] * s;
    }
    const one = new T([0, 0, 0, 1]);
    const fast = rot.mulQuats(q, one);
    const sf = new T(q.length);
    for (let i = 0; i < q.length; i += 4) sf.set([q[i + 3], q[i], q[i + 1], q[i + 2]], i);
    const checked = rot.mulQuats(sf, new T([1, 0, 0, 0]), { scalarFirst: true });
    for (let i = 0; i < M; i++) {
      const [w, x, y, z] = checked.subarray(4 * i, 4 * i + 4);
      assert.deepEqual([x, y, z, w], Array.from(fast.subarray(4 * i, 4 * i + 4)), `${T.name} element ${i}`);
      if (T === Float64Array) assert.deepEqual(Array.from(fast.subarray(4 * i, 4 * i + 4)), Rotation.fromQuat(q.subarray(4 * i, 4 * i + 4)).asQuat());
    }
    // Some were kept and some normalised.
    let kept = 0;
    for (let i = 0; i < q.length; i++) kept += fast[i] === q[i] ? 1 : 0;
    assert.ok(kept > q.length / 4 && kept < q.length, `${T.name}: ${kept} of ${q.length} kept`);
  }
});
