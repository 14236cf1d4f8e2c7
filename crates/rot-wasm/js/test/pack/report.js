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
    time: overTime(rot),
    error,
  };
  document.getElementById('out').textContent = JSON.stringify(window.result, null, 2);
}

/** The calls over time (C2 spline, gyro integration, Euler unwrapping, a glTF sampler), as plain numbers. */
export function overTime(rot) {
  const { Rotation, RotationSpline, integrateRates, unwrapEuler, sampleGltfRotation } = rot;
  const keys = [Rotation.identity(), Rotation.fromRotvec([0, 0, 1]), Rotation.fromRotvec([1, 0.5, 0])];
  const s = new RotationSpline([0, 1, 2.5], keys);
  return {
    spline: [...s.at(0.7).asQuat(), ...s.angularRate(1.2), ...s.angularAcceleration(2), ...s.sample(new Float32Array([0.25, 2]))],
    gyro: Array.from(integrateRates(new Float64Array([0, 0, 1, 0.5, 0, 1, 1, 0, 1]), { rate: 100, method: 'secondOrder' })),
    unwrap: Array.from(unwrapEuler('ZYX', new Float64Array([3, 0.1, 0, -3, 0.1, 0]))),
    gltf: Array.from(sampleGltfRotation('CUBICSPLINE', new Float32Array([0, 1]), new Int16Array([0, 0, 0, 0, 0, 0, 0, 32767, 0, 0, 100, 0, 0, 0, 0, 0, 0, 0, 23170, 23170, 0, 0, 0, 0]), 0.4)),
  };
}
