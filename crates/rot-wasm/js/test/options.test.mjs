// Options objects used again after they changed: every call checks the object as it is then
// (keys own and inherited, the values the call reads), in the engine's optimised code as in the
// first calls, and refuses it with the same error as a new object of that content.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { rot } from './util.mjs';

const { Rotation } = rot;
const r = Rotation.fromRotvec([0.1, 0.2, 0.3]);
const rowMajor = r.asMatrix();
const colMajor = r.asMatrix({ columnMajor: true });

/** Calls `call(opts)` often enough for the engine to optimise the call site, each result checked. */
function warm(call, opts, expected) {
  for (let i = 0; i < 20000; i++) {
    const got = call(opts);
    if (i % 1000 === 0) assert.deepEqual(Array.from(got), expected);
  }
}

/** `call(opts)` throws `ErrorClass` with a message matching `pattern`. */
function refuses(call, opts, ErrorClass, pattern) {
  assert.throws(() => call(opts), (e) => {
    assert.equal(e.constructor, ErrorClass, `${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

const out = new Float64Array(9);
const asMatrixOut = (o) => r.asMatrix(o, out);
const asMatrixNew = (o) => r.asMatrix(o);

for (const [name, call] of [['asMatrix(opts, out)', asMatrixOut], ['asMatrix(opts)', asMatrixNew]]) {
  test(`${name}: an options object changed after calls is checked again`, () => {
    const o = { columnMajor: true };
    warm(call, o, colMajor);
    o.colMajor = true;
    refuses(call, o, TypeError, /^Rotation\.asMatrix: unknown option "colMajor" \(known: columnMajor, reexpress\)$/);
    delete o.colMajor;
    assert.deepEqual(Array.from(call(o)), colMajor);
    o.columnMajor = 'yes';
    refuses(call, o, TypeError, /^Rotation\.asMatrix: option columnMajor must be a boolean, got string yes$/);
    o.columnMajor = false;
    assert.deepEqual(Array.from(call(o)), rowMajor);
    o.reexpress = 3;
    refuses(call, o, TypeError, /^Rotation\.asMatrix: option reexpress must be an object, got number 3$/);
    delete o.reexpress;
    o.columnMajor = true;
    warm(call, o, colMajor);
  });

  test(`${name}: a key added to the options' prototype after calls is refused`, () => {
    const proto = {};
    const o = Object.create(proto);
    o.columnMajor = true;
    warm(call, o, colMajor);
    proto.extra = 1;
    refuses(call, o, TypeError, /^Rotation\.asMatrix: unknown option "extra"/);
    delete proto.extra;
    assert.deepEqual(Array.from(call(o)), colMajor);
    // A known option inherited and enumerable is read, and checked, like an own one.
    proto.columnMajor = 'no';
    delete o.columnMajor;
    refuses(call, o, TypeError, /^Rotation\.asMatrix: option columnMajor must be a boolean, got string no$/);
    proto.columnMajor = true;
    assert.deepEqual(Array.from(call(o)), colMajor);
  });

  test(`${name}: a known option that is not enumerable is checked too`, () => {
    const o = { columnMajor: true };
    warm(call, o, colMajor);
    Object.defineProperty(o, 'columnMajor', { value: 1, enumerable: false, configurable: true });
    refuses(call, o, TypeError, /^Rotation\.asMatrix: option columnMajor must be a boolean, got number 1$/);
    Object.defineProperty(o, 'columnMajor', { value: true, enumerable: false });
    assert.deepEqual(Array.from(call(o)), colMajor);
  });

  test(`${name}: after an accepted object, other kinds of options are refused`, () => {
    const o = { columnMajor: true };
    warm(call, o, colMajor);
    const objectLike = /^Rotation\.asMatrix: options must be an object like \{ columnMajor, reexpress \}, got /;
    for (const bad of [[], [true], new Float64Array(1), new DataView(new ArrayBuffer(8)), null, true, 'columnMajor', 1]) {
      refuses(call, bad, TypeError, objectLike);
    }
    refuses(call, { columnMajor: true, rowMajor: false }, TypeError, /unknown option "rowMajor"/);
    assert.deepEqual(Array.from(call(o)), colMajor);
    assert.deepEqual(Array.from(call(undefined)), rowMajor);
  });
}

test('the angle calls: an options object changed after calls is checked again', () => {
  const angles = [30, 20, 10];
  const expected = Rotation.fromEuler('ZYX', angles.map((d) => (d * Math.PI) / 180)).asQuat();
  const fromEuler = (o) => Rotation.fromEuler('ZYX', angles, o).asQuat();
  const o = { degrees: true };
  warm(fromEuler, o, expected);
  o.degree = true;
  refuses(fromEuler, o, TypeError, /^Rotation\.fromEuler: unknown option "degree" \(known: degrees, reexpress\)$/);
  delete o.degree;
  o.degrees = 1;
  refuses(fromEuler, o, TypeError, /^Rotation\.fromEuler: option degrees must be a boolean, got number 1$/);
  o.degrees = true;
  warm(fromEuler, o, expected);

  // The same object for another call of the same options: each call names itself.
  const asRotvec = (p) => r.asRotvec(p);
  const deg = r.asRotvec({ degrees: true });
  warm(asRotvec, o, deg);
  o.reexpress = 'frame';
  refuses(asRotvec, o, TypeError, /^Rotation\.asRotvec: option reexpress must be an object, got string frame$/);
  refuses(fromEuler, o, TypeError, /^Rotation\.fromEuler: option reexpress must be an object, got string frame$/);
});
