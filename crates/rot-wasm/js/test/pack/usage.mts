// Type-checked with `tsc --noEmit --strict` against the installed package: the API as a
// TypeScript user writes it, and misuse the types must reject (@ts-expect-error fails the check
// if the line is NOT an error).
import {
  Rotation,
  RotationSpline,
  SquadSpline,
  integrateRates,
  integrateDeltaAngles,
  unwrapEuler,
  wrapEuler,
  sampleGltfRotation,
  type RateOptions,
  type IntegrateRatesOptions,
  matricesToQuats,
  mulQuats,
  quatsFromEuler,
  quatsToEuler,
  quatsToMatrices,
  rotateVectors,
  slerpQuats,
  sphericalFromCartesian,
  sphericalToCartesian,
  WasmArray,
  RigidTransform,
  applyTransforms,
  type Pose,
  type ExpCoords,
  type DualQuat,
  type GltfTrs,
  type RigidComponents,
  type SphericalResult,
  type SphericalSingularity,
  type EulerResult,
  type Quat,
  type Reexpression,
  type SwingTwist,
  Madgwick,
  Mahony,
  type Alignment,
  type GravityFieldOptions,
  type FilterStepName,
} from 'rot-wasm';

const r: Rotation = Rotation.fromEuler('ZYX', [0.1, 0.2, 0.3]);
const q: Quat = r.asQuat({ scalarFirst: true });
const [x, y, z, w]: [number, number, number, number] = Rotation.fromQuat(q, { scalarFirst: true }).asQuat();
const e: EulerResult = r.asEulerChecked('zxz', { degrees: true });
const locked: boolean = e.gimbalLock;
const m9: number[] = r.asMatrix({ columnMajor: true });
const m16: number[] = r.asMatrix4();
const v: [number, number, number] = r.apply([1, 2, 3]);
const many: Float32Array = r.apply(new Float32Array(6));
const mat4: Float32Array = r.asMatrix4(new Float32Array(16));
const mat3: number[] = r.asMatrix({ columnMajor: true }, new Array<number>(9));
const rotated: number[] = r.apply([1, 2, 3], [0, 0, 0]);
const aa = r.asAxisAngle({ degrees: true });
const angle: number = aa.angle + r.magnitude() + r.angleTo(Rotation.identity());
const mixed: Rotation = Rotation.slerp(r, Rotation.random(), 0.5).mul(Rotation.nlerp(r, r, 0.1)).inv();
const same: boolean = mixed.equals(r, 1e-9);
const avg: Rotation = Rotation.mean([r, mixed], [1, 2]);
const basis: Rotation = Rotation.fromBasis([1, 0, 0], [0, 1, 0], [0, 0, 1]);
const rows: Rotation = Rotation.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]], { orthonormalize: true });
const sq: Rotation = Rotation.squad(r, Rotation.squadIntermediate(r, r, r), r, r, 0.5);
const spline = new SquadSpline([0, 1], [r, mixed]);
const sampled: Float64Array = spline.sample(new Float64Array([0.5]), { slerp: true });
const c2 = new RotationSpline([0, 1, 3], [r, mixed, r], { endRates: { first: [0, 0, 1], last: [0, 0, 0] } });
const c2at: Rotation = c2.at(0.5);
const c2rate: [number, number, number] = c2.angularRate(0.5);
const c2acc: [number, number, number] = c2.angularAcceleration(0.5);
const c2q: Float32Array = c2.sample(new Float32Array([0.5, 1]));
const c2w: Float64Array = c2.angularRates(new Float64Array([0.5]));
const c2a: Float64Array = c2.angularAccelerations(new Float64Array([0.5]), new Float64Array(3));
const body: RateOptions = { frame: 'body' };
const omega: [number, number, number] = Rotation.angularVelocity(r, mixed, 0.1, body);
const stepped: Rotation = r.integrate(omega, 0.1, { frame: 'world' });
const qdot: [number, number, number, number] = r.derivative(omega, { frame: 'body', scalarFirst: true });
const back: [number, number, number] = r.angularVelocityFromDerivative(qdot, { frame: 'body', scalarFirst: true });
const gyroOpts: IntegrateRatesOptions = { method: 'secondOrder', rate: 1000, initial: r };
const att: Float32Array = integrateRates(new Float32Array(6), gyroOpts);
const att64: Float64Array = integrateDeltaAngles(new Float64Array(6), { method: 'coning' });
const un: Float64Array = unwrapEuler('ZYX', new Float64Array(6), { degrees: true });
const wr: Float32Array = wrapEuler('zxz', new Float32Array(3));
const gq: Float32Array = sampleGltfRotation('CUBICSPLINE', new Float32Array([0, 1]), new Int16Array(24), new Float32Array([0.5]));
// @ts-expect-error the frame of an angular velocity is required
Rotation.angularVelocity(r, mixed, 0.1);
// @ts-expect-error frames are 'body' or 'world'
r.integrate(omega, 0.1, { frame: 'fixed' });
// @ts-expect-error methods are named
integrateRates(new Float32Array(6), { method: 'rk4', rate: 100 });
// @ts-expect-error glTF interpolations are the specification's names
sampleGltfRotation('cubic', new Float32Array([0, 1]), new Float32Array(8), 0);

const a32: Float32Array = quatsFromEuler('ZYX', new Float32Array(3), { degrees: true });
const a64: Float64Array = quatsFromEuler('ZYX', new Float64Array(3));
const e32: Float32Array = quatsToEuler('xyz', a32, new Float32Array(3));
const m32: Float32Array = quatsToMatrices(a32, { columnMajor: true }, new Float32Array(9));
const q64: Float64Array = matricesToQuats(new Float64Array(9));
const p32: Float32Array = mulQuats(a32, a32);
const v64: Float64Array = rotateVectors(a64, new Float64Array(3));
const s32: Float32Array = slerpQuats(a32, a32, 0.5, new Float32Array(4));
const s64: Float64Array = slerpQuats(a64, a64, new Float64Array(1));

const sph: SphericalResult = sphericalFromCartesian([1, 2, 3], { degrees: true });
const flag: SphericalSingularity = sph.singularity;
const cart: [number, number, number] = sphericalToCartesian(sph.r, sph.theta, sph.phi, { degrees: true });

const wa = WasmArray.f32(8);
wa.array.set([0, 0, 0, 1, 0, 0, 0, 1]);
const wOut = WasmArray.f32(8);
const inPlace: Float32Array = mulQuats(wa, wa, wOut);
const mixed64: Float64Array = rotateVectors(WasmArray.f64(4), new Float64Array(3));
wa.free();

// Frames, swing-twist, Davenport angles, MRP.
const px4ToRos: Reexpression = { world: ['NED', 'ENU'], body: ['FRD', 'FLU'] };
const ros: Rotation = r.reexpress(px4ToRos);
const unity: Rotation = r.reexpress({ frames: ['ENU', 'Unity'] });
const rosQuat: Quat = r.asQuat({ reexpress: px4ToRos, scalarFirst: true });
const fromPx4: Rotation = Rotation.fromQuat(q, { reexpress: { frames: ['glTF', 'RDF'] } });
const st: SwingTwist = r.swingTwist([0, 0, 1], { order: 'twistSwing', degrees: true });
const twistAngle: number = st.twistAngle;
const dav: EulerResult = r.asDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 1]], 'extrinsic', { degrees: true });
const fromDav: Rotation = Rotation.fromDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'intrinsic', dav.angles);
const p: [number, number, number] = Rotation.fromMrp([0, 0, 0.1]).asMrp({ shadow: true });

// Rigid transforms (poses).
const pose: RigidTransform = RigidTransform.fromComponents([1, 2, 3], r);
const m4: number[] = pose.asMatrix({ columnMajor: true });
const rosPose: Pose = pose.asPose({ scalarFirst: false });
const tw: ExpCoords = pose.asExpCoords();
const dqs: DualQuat = pose.asDualQuat({ scalarFirst: true });
const trs: GltfTrs = RigidTransform.fromGltf({ translation: [0, 1, 0], rotation: [0, 0, 0, 1] }).asGltf();
const comps: RigidComponents = pose.asComponents();
const moved: [number, number, number] = pose.apply([1, 0, 0], { inverse: true });
const movedMany: Float64Array = pose.apply(new Float64Array(6));
const dirs: Float32Array = pose.applyDirections(new Float32Array(3), { inverse: false }, new Float32Array(3));
const screw: RigidTransform = RigidTransform.sclerp(pose, RigidTransform.fromExpCoords(tw).inv().mul(pose), 0.5).pow(2);
const avgPose: RigidTransform = RigidTransform.mean([pose, screw], [1, 2]).reexpress({ frames: ['ENU', 'Unity'] });
const fromRows: RigidTransform = RigidTransform.fromMatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
const applied32: Float32Array = applyTransforms(new Float32Array(7), new Float32Array(3), { directions: true });
const applied64: Float64Array = applyTransforms(new Float64Array(7), new Float64Array(3), new Float64Array(3));
const poseRot: Rotation = pose.rotation;
const poseT: [number, number, number] = pose.translation;
const samePose: boolean = pose.equals(screw, 1e-9, 1e-6) && RigidTransform.fromPose(rosPose).equals(RigidTransform.fromDualQuat(dqs, { scalarFirst: true }));
export const usedPoses = [m4, trs, comps, moved, movedMany, dirs, avgPose, fromRows, applied32, applied64, poseRot, poseT, samePose, RigidTransform.fromTranslation([1, 2, 3]), RigidTransform.fromRotation(r), RigidTransform.interpolateDecoupled(pose, pose, 0.5)];

// Misuse the types reject:
// @ts-expect-error the constructor is private: use RigidTransform.fromComponents(...)
new RigidTransform();
// @ts-expect-error fromComponents takes a Rotation, not a quaternion
RigidTransform.fromComponents([0, 0, 0], [0, 0, 0, 1]);
// @ts-expect-error mul takes a RigidTransform
pose.mul(r);
// @ts-expect-error applyTransforms takes typed arrays of one precision
applyTransforms(new Float32Array(7), new Float64Array(3));
// @ts-expect-error misspelt option
applyTransforms(new Float64Array(7), new Float64Array(3), { direction: true });
// @ts-expect-error the translation is read-only
pose.translation = [0, 0, 0];
// @ts-expect-error the constructor is private: use Rotation.fromQuat(...)
new Rotation();
// @ts-expect-error misspelt option
Rotation.fromQuat([0, 0, 0, 1], { scalarfirst: true });
// @ts-expect-error degrees is a boolean
Rotation.fromEuler('ZYX', [0, 0, 0], { degrees: 'yes' });
// @ts-expect-error batch functions take typed arrays
quatsToMatrices([0, 0, 0, 1]);
// @ts-expect-error one precision per call
mulQuats(new Float32Array(4), new Float64Array(4));
// @ts-expect-error a WasmArray of f64 where f32 is used
mulQuats(WasmArray.f32(4), WasmArray.f64(4));
// @ts-expect-error the singularity is one of 'none' | 'pole' | 'origin'
const badFlag: SphericalSingularity = 'north';
// @ts-expect-error sphericalToCartesian takes three numbers, not an object
sphericalToCartesian({ r: 1, theta: 0, phi: 0 });
// @ts-expect-error mul takes a Rotation
r.mul([0, 0, 0, 1]);
// @ts-expect-error an attitude needs both pairs
r.reexpress({ world: ['NED', 'ENU'] });
// @ts-expect-error a pair is [from, to]
r.reexpress({ frames: ['NED'] });
// @ts-expect-error the order is 'swingTwist' or 'twistSwing'
r.swingTwist([0, 0, 1], { order: 'twist' });
// @ts-expect-error the Davenport frame is 'intrinsic' or 'extrinsic'
Rotation.fromDavenport([[0, 0, 1], [0, 1, 0], [1, 0, 0]], 'body', [0, 0, 0]);

export const used = [ros, unity, rosQuat, fromPx4, twistAngle, fromDav, p, sph, flag, cart, badFlag, inPlace, mixed64, mat4, mat3, rotated, x, y, z, w, locked, m9, m16, v, many, angle, same, avg, basis, rows, sq, sampled, a64, e32, m32, q64, p32, v64, s32, s64, spline.length];
export const usedTime = [c2at, c2rate, c2acc, c2q, c2w, c2a, omega, stepped, qdot, back, att, att64, un, wr, gq, c2.residual, c2.iterations];

// Orientation from measurements.
const fit: Alignment = Rotation.alignVectors([[0, 1, 0], [0, 0, 1]], new Float64Array([1, 0, 0, 0, 0, 1]), [1, 2]);
const fitRot: Rotation = fit.rotation;
const fitSens: Float64Array | null = fit.sensitivity;
const gravity: GravityFieldOptions = { world: 'NED', declination: 3, degrees: true };
const triad: Rotation = Rotation.fromGravityAndField([0, 0, -9.8], [20, 0, 40], gravity);
const exact: FilterStepName = 'exact';
const madg = new Madgwick({ gain: 0.041, step: exact, attitude: triad });
const madgQ: Rotation = madg.update([0, 0, 0.1], [0, 0, 9.8], [20, 0, -40], 0.01);
const madgImu: Rotation = madg.update([0, 0, 0.1], [0, 0, 9.8], 0.01);
const madgRun: Float64Array = madg.run(new Float64Array(3), new Float64Array(3), null, 0.01);
const madgRunImu: Float64Array = madg.run(new Float64Array(3), new Float64Array(3), 0.01, new Float64Array(4));
const mah = new Mahony({ kp: 1, ki: 0.3, bias: [0, 0, 0] });
const bias: [number, number, number] = mah.bias;
const gains: number = mah.kp + mah.ki + madg.gain;
const mahQ: Rotation = mah.update([0, 0, 0.1], [0, 0, 9.8], undefined, 0.01);
export const usedEstimation = [fitRot, fit.rssd, fitSens, madgQ, madgImu, madgRun, madgRunImu, bias, gains, mahQ, madg.attitude, mah.step];
// @ts-expect-error the world axes are required
Rotation.fromGravityAndField([0, 0, -9.8], [20, 0, 40], { declination: 0.1 });
// @ts-expect-error steps are 'firstOrder' or 'exact'
new Madgwick({ step: 'euler' });
// @ts-expect-error Mahony's gains are kp and ki
new Mahony({ k_P: 1 });
// @ts-expect-error run takes Float64Arrays
madg.run([0, 0, 0], [0, 0, 9.8], null, 0.01);
// @ts-expect-error the attitude is read-only
madg.attitude = triad;
