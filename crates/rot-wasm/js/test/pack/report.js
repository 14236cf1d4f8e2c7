// What both test pages compute (the plain page and the Vite build), given the loaded package:
// the runner compares it with the same calls made in Node.
export function report(rot, page) {
  const { Rotation, RigidTransform, applyTransforms, quatsFromEuler, simd, version } = rot;
  let error = null;
  try {
    Rotation.fromQuat([0, 0, 0, 0]);
  } catch (e) {
    error = `${e.constructor.name}: ${e.message}`;
  }
  const r = Rotation.fromEuler('ZYX', [30, 45, 60], { degrees: true });
  window.result = {
    page,
    version: version(),
    simd: simd(),
    quat: r.asQuat(),
    euler: r.asEuler('ZYX', { degrees: true }),
    batch: Array.from(quatsFromEuler('zyx', new Float32Array([0.1, 0.2, 0.3]))),
    pose: RigidTransform.fromComponents([1, 2, 3], r).mul(RigidTransform.fromExpCoords([0.1, 0.2, 0.3, 4, 5, 6])).asMatrix(),
    poseBatch: Array.from(applyTransforms(new Float32Array([1, 2, 3, 0, 0, 0.6, 0.8]), new Float32Array([1, 0, 0, 0, 1, 0]))),
    error,
  };
  document.getElementById('out').textContent = JSON.stringify(window.result, null, 2);
}
