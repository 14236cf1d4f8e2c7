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
    estimation: fromMeasurements(rot),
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

/**
 * Orientation from measurements (align vectors, gravity and field, both filters one sample at a
 * time and over a recording), as plain numbers.
 */
export function fromMeasurements(rot) {
  const { Rotation, Madgwick, Mahony } = rot;
  const fit = Rotation.alignVectors([[0, 1, 0], [0, 0, 2], [1, 1, 0]], [[1, 0, 0.1], [0, 0, 2], [0.9, -1, 0]], [1, 2, 0.5]);
  const triad = Rotation.fromGravityAndField([0.5, -0.2, -9.7], [18, 4, 40], { world: 'NED', declination: 3, degrees: true });
  const gyr = new Float64Array([0.1, -0.2, 0.3, 0.2, 0.1, -0.1, 0, 0.3, 0.2]);
  const acc = new Float64Array([0.3, 0.1, 9.8, 0.2, 0.2, 9.7, 0.1, 0.3, 9.9]);
  const mag = new Float64Array([20, 1, -40, 21, 0, -41, 19, 2, -39]);
  const madgwick = new Madgwick({ gain: 0.1, step: 'exact' });
  const mahony = new Mahony({ kp: 1, ki: 0.3, bias: [0.01, 0, 0] });
  return {
    align: [...fit.rotation.asQuat(), fit.rssd, ...fit.sensitivity],
    triad: triad.asQuat(),
    madgwick: [...madgwick.update([0.1, 0.2, 0.3], [0, 0.1, 9.8], [20, 0, -40], 0.01).asQuat(), ...madgwick.run(gyr, acc, mag, 0.01)],
    mahony: [...mahony.update([0.1, 0.2, 0.3], [0, 0.1, 9.8], 0.01).asQuat(), ...mahony.run(gyr, acc, 0.01), ...mahony.bias],
  };
}
