// The Time tab's numbers: the angular rate along three interpolants of the same keys, and gyro
// integration of a coning motion. Every rotation comes from the rot-wasm package (exp, log,
// products, slerp, the splines); this file only evaluates the closed-form motion, differences
// rotation vectors and keeps the first-order update that the tab shows as what not to do.
// Shared with the test (Node imports it), which recomputes the page's numbers with it.
import { Rotation, SquadSpline, C2Spline } from './rot.js';

// ------------------------------------------------------------------------------ small vectors
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a, k) => [a[0] * k, a[1] * k, a[2] * k];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => Math.hypot(a[0], a[1], a[2]);

/** A seeded generator of uniform numbers in [0, 1) (mulberry32), so that "random" keys repeat. */
export function seeded(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * `n` random keys (the package's uniform `Rotation.random`) at uneven times: gaps drawn from
 * [0.5, 1.5) s, the first key at t = 0. Returns `{ times, keys }`.
 */
export function randomKeys(n, seed) {
  const rng = seeded(seed);
  const times = [0];
  for (let i = 1; i < n; i++) times.push(times[i - 1] + 0.5 + rng());
  return { times: times.map((t) => Math.round(t * 1000) / 1000), keys: times.map(() => Rotation.random(rng)) };
}

// ------------------------------------------------------------------------- |ω(t)| of the curves

/** The interpolants of the plot, in drawing order. */
export const CURVES = {
  slerp: { name: 'piecewise slerp', css: '#5ad1ff', desc: 'constant rate per segment: |ω| jumps at the keys' },
  squad: { name: 'squad spline', css: '#c08bff', desc: 'C¹: ω continuous, α jumps (kinks in |ω|)' },
  c2: { name: 'C² RotationSpline', css: '#7ee081', desc: 'scipy\'s RotationSpline: ω and α continuous' },
};

/** Whether the package has the C² spline (older packages have only squad and slerp). */
export const hasC2 = C2Spline !== null;

/**
 * The body angular velocity of a curve `at(t) → Rotation` from rotation vectors near `t`:
 * `v(s) = log(q(t)⁻¹ q(t + s))` is smooth in `s` with `v(0) = 0` and `v'(0) = ω_body(t)`, so
 * central differences (`side` 0) and the one-sided three-point formula (`side` ±1: the limit from
 * the right or the left) are second order in `d`, and immune to q/−q sign flips.
 */
export function rateByDifferences(at, t, d, side = 0) {
  const q0inv = at(t).inv();
  const v = (s) => q0inv.mul(at(t + s)).asRotvec();
  if (side === 0) return scale(sub(v(d), v(-d)), 0.5 / d);
  const h = side * d;
  return scale(sub(scale(v(h), 4), v(2 * h)), 0.5 / h);
}

/**
 * The three interpolants of `keys` at `times`: `{ slerp, squad, c2 }`, each with `at(t)` and,
 * where the package gives it, `rate(t)` (the exact body rate). `c2` is null without the C² spline.
 */
export function interpolants(times, keys) {
  const squad = new SquadSpline(times, keys);
  const out = {
    slerp: { at: (t) => squad.slerpAt(t), rate: null },
    squad: { at: (t) => squad.at(t), rate: null },
    c2: null,
  };
  if (C2Spline) {
    const c2 = new C2Spline(times, keys);
    out.c2 = { at: (t) => c2.at(t), rate: (t) => Array.from(c2.angularRate(t)) };
  }
  return out;
}

/**
 * |ω(t)| of each interpolant, sampled `per` times per segment, with the one-sided limits at the
 * keys; and at every inner key the jump of ω (`|ω(t⁺) − ω(t⁻)|`, rad/s) and of the slope of |ω|
 * (a kink, rad/s²), each measured the same way for every curve: one-sided differences of the
 * package's rotations with `d = 1e-4·h` (h the shorter neighbouring segment) for ω, and the
 * one-sided three-point slope of |ω| from its values at the key and `100 d`, `200 d` away.
 */
export function rateCurves(times, keys, per = 80) {
  const curves = interpolants(times, keys);
  const n = times.length;
  const result = {};
  for (const [id, c] of Object.entries(curves)) {
    if (!c) { result[id] = null; continue; }
    const t = [];
    const w = [];
    for (let i = 0; i + 1 < n; i++) {
      const h = times[i + 1] - times[i];
      const d = 1e-4 * h;
      for (let j = 0; j <= per; j++) {
        const tj = j === per ? times[i + 1] : times[i] + (h * j) / per;
        let omega;
        if (j === 0) omega = rateByDifferences(c.at, tj, d, +1);
        else if (j === per) omega = rateByDifferences(c.at, tj, d, -1);
        else omega = c.rate ? c.rate(tj) : rateByDifferences(c.at, tj, d, 0);
        t.push(tj);
        w.push(norm(omega));
      }
    }
    const jumps = [];
    const kinks = [];
    for (let k = 1; k + 1 < n; k++) {
      const d = 1e-4 * Math.min(times[k] - times[k - 1], times[k + 1] - times[k]);
      const right = rateByDifferences(c.at, times[k], d, +1);
      const left = rateByDifferences(c.at, times[k], d, -1);
      jumps.push(norm(sub(right, left)));
      // the slope of |ω| on each side: the one-sided three-point formula on |ω| at 0, e, 2e
      const e = 100 * d;
      const mag = (dt) => norm(rateByDifferences(c.at, times[k] + dt, d, 0));
      const slopeRight = (-3 * norm(right) + 4 * mag(e) - mag(2 * e)) / (2 * e);
      const slopeLeft = (3 * norm(left) - 4 * mag(-e) + mag(-2 * e)) / (2 * e);
      kinks.push(Math.abs(slopeRight - slopeLeft));
    }
    result[id] = { t, w, jumps, kinks };
  }
  return result;
}

// ----------------------------------------------------------------------- the coning motion

/**
 * A coning motion with spin, in closed form: `R(t) = Rz(Ωt) Rx(β) Rz(−Ωt) · Rz(st)`, the rotation
 * by `β` about an axis turning in the x-y plane at `Ω`, followed by a spin `s` about the body z
 * axis. Its body rate, from `ω = Rz(−st) ω_cone + s z` with the cone's
 * `ω_cone = Ω (−sin β sin Ωt, sin β cos Ωt, cos β − 1)`, is
 * `ω(t) = (−Ω sin β sin Ω′t, Ω sin β cos Ω′t, Ω (cos β − 1) + s)`, `Ω′ = Ω − s`; its delta angles
 * are the exact integrals of ω over each interval. Angles in radians, rates in rad/s.
 */
export function coningMotion({ beta, cone, spin }) {
  const sb = Math.sin(beta);
  const cb = Math.cos(beta);
  const wp = cone - spin;
  const wz = cone * (cb - 1) + spin;
  const sinc = (x) => (Math.abs(x) < 1e-4 ? 1 - (x * x) / 6 : Math.sin(x) / x);
  return {
    /** The exact attitude at t. */
    attitude(t) {
      const [s, c] = [Math.sin(beta / 2), Math.cos(beta / 2)];
      const [sc, cc] = [Math.sin(cone * t), Math.cos(cone * t)];
      const [ss, cs] = [Math.sin((spin * t) / 2), Math.cos((spin * t) / 2)];
      // (s cos Ωt, s sin Ωt, 0, c) · (0, 0, sin(st/2), cos(st/2)), [x, y, z, w]
      return Rotation.fromQuat([s * (cc * cs + sc * ss), s * (sc * cs - cc * ss), c * ss, c * cs]);
    },
    /** The body rate at t (what a rate gyro samples). */
    rate(t) {
      return [-cone * sb * Math.sin(wp * t), cone * sb * Math.cos(wp * t), wz];
    },
    /** ∫ω over [t0, t1] (what a delta-angle IMU outputs), differences of sines as products. */
    delta(t0, t1) {
      const h = t1 - t0;
      const m = (wp * (t0 + t1)) / 2;
      const k = cone * sb * h * sinc((wp * h) / 2);
      return [-k * Math.sin(m), k * Math.cos(m), wz * h];
    },
  };
}

/** The integrators of the drift plot, in drawing order. */
export const INTEGRATORS = {
  firstOrder: { name: 'q += q̇·dt; normalise', css: '#ff6b6b', desc: 'first order, rate samples: what not to do' },
  exact: { name: 'exact step (zero-order hold)', css: '#5ad1ff', desc: 'q ← q·exp(ω₀ dt), rate samples' },
  secondOrder: { name: 'second order', css: '#ffc34d', desc: 'φ = ½(ω₀+ω₁)dt + dt²/12 ω₀×ω₁, rate samples' },
  deltaAngles: { name: 'delta angles', css: '#c08bff', desc: 'φ = Δθₖ, uncorrected' },
  coning: { name: 'coning-corrected', css: '#7ee081', desc: 'φ = Δθₖ + (1/12) Δθₖ₋₁×Δθₖ' },
};

/** The Hamilton product of two quaternions [x, y, z, w]. */
function qmul(a, b) {
  return [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
}

/**
 * Every integrator of {@link INTEGRATORS} fed the same samples of `motion` at `hz`, from the exact
 * attitude at t = 0. `step()` advances all of them by one sample interval; `errors()` is the angle
 * (rad) between each integrated attitude and the exact one at the current time.
 *
 * The exact step is the package's exponential map: `q ← q · Rotation.fromRotvec(φ)`, with `φ`
 * from each method; the first-order update works on the raw quaternion, `q += ½ q ω₀ dt`, then
 * normalises it.
 */
export function gyroRun(motion, hz) {
  const dt = 1 / hz;
  const q0 = motion.attitude(0);
  const state = {
    k: 0,
    naive: Array.from(q0.asQuat()),
    exact: q0,
    secondOrder: q0,
    deltaAngles: q0,
    coning: q0,
    previousDelta: null,
  };
  const expStep = (r, phi) => r.mul(Rotation.fromRotvec(phi));
  return {
    dt,
    get steps() { return state.k; },
    get time() { return state.k * dt; },
    step() {
      const t0 = state.k * dt;
      const t1 = (state.k + 1) * dt;
      const w0 = motion.rate(t0);
      const w1 = motion.rate(t1);
      // first order: q̇ = ½ q ω (body rate), one Euler step, normalise
      const qdot = qmul(state.naive, [w0[0], w0[1], w0[2], 0]);
      const q = state.naive.map((c, i) => c + 0.5 * qdot[i] * dt);
      const n = Math.hypot(...q);
      state.naive = q.map((c) => c / n);
      state.exact = expStep(state.exact, scale(w0, dt));
      state.secondOrder = expStep(state.secondOrder, add(scale(add(w0, w1), dt / 2), scale(cross(w0, w1), (dt * dt) / 12)));
      const delta = motion.delta(t0, t1);
      state.deltaAngles = expStep(state.deltaAngles, delta);
      const corrected = state.previousDelta ? add(delta, scale(cross(state.previousDelta, delta), 1 / 12)) : delta;
      state.coning = expStep(state.coning, corrected);
      state.previousDelta = delta;
      state.k += 1;
    },
    errors() {
      const want = motion.attitude(state.k * dt);
      return {
        firstOrder: Rotation.fromQuat(state.naive).angleTo(want),
        exact: state.exact.angleTo(want),
        secondOrder: state.secondOrder.angleTo(want),
        deltaAngles: state.deltaAngles.angleTo(want),
        coning: state.coning.angleTo(want),
      };
    },
  };
}
