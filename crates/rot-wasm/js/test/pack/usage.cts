// Type-checked as CommonJS (`require` types: dist/index.d.cts).
import rot = require('rot-wasm');

const r: rot.Rotation = rot.Rotation.fromRotvec([0, 0, 1], { degrees: false });
const m: Float64Array = rot.quatsToMatrices(new Float64Array(r.asQuat()));
export = { r, m };
