// A Vite app that uses the package by name (bundled by `vite build`, no plugin, no init()).
import { Rotation, quatsFromEuler, simd, version } from 'rot-wasm';

let error = null;
try {
  Rotation.fromQuat([0, 0, 0, 0]);
} catch (e) {
  error = `${e.constructor.name}: ${e.message}`;
}
const r = Rotation.fromEuler('ZYX', [30, 45, 60], { degrees: true });
window.result = {
  page: 'vite',
  version: version(),
  simd: simd(),
  quat: r.asQuat(),
  euler: r.asEuler('ZYX', { degrees: true }),
  batch: Array.from(quatsFromEuler('zyx', new Float32Array([0.1, 0.2, 0.3]))),
  error,
};
document.getElementById('out').textContent = JSON.stringify(window.result, null, 2);
