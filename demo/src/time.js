// The Time tab's numbers: the angular rate along three interpolants of the same keys, and gyro
// integration of a coning motion. Every rotation comes from the rot-wasm package (log, products,
// the splines, the gyro integrators, the quaternion derivative); this file only evaluates the
// closed-form motion, differences rotation vectors and makes the first-order update that the
// tab shows as what not to do. Shared with the test (Node imports it).
import { Rotation, SquadSpline, RotationSpline, integrateRates, integrateDeltaAngles } from './rot.js';

// ------------------------------------------------------------------------------ small vectors
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a, k) => [a[0] * k, a[1] * k, a[2] * k];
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
 * where the package gives it, `rate(t)`, the exact body rate: for piecewise slerp the constant
 * rate of the segment, `Rotation.angularVelocity(kᵢ, kᵢ₊₁, hᵢ)`; for the C² spline its
 * `angularRate`.
 */
export function interpolants(times, keys) {
  const squad = new SquadSpline(times, keys);
  const c2 = new RotationSpline(times, keys);
  const segmentRates = keys.slice(1).map((k, i) => Rotation.angularVelocity(keys[i], k, times[i + 1] - times[i], { frame: 'body' }));
  const segment = (t) => {
    let i = 0;
    while (i + 2 < times.length && t >= times[i + 1]) i++;
    return i;
  };
  return {
    slerp: { at: (t) => squad.slerpAt(t), rate: (t) => segmentRates[segment(t)] },
    squad: { at: (t) => squad.at(t), rate: null },
    c2: { at: (t) => c2.at(t), rate: (t) => c2.angularRate(t) },
  };
}

/**
 * |ω(t)| of each interpolant, sampled `per` times per segment, with the one-sided limits at the
 * keys; and at every inner key the jump of ω (`|ω(t⁺) − ω(t⁻)|`, rad/s) and of the slope of |ω|
 * (a kink, rad/s²), each measured the same way for every curve: one-sided differences of the
 * package's rotations with `d = 1e-4·h` (h the shorter neighbouring segment) for ω, and the
 * one-sided four-point slope of |ω| from its values at the key and 1, 2, 3 × `30 d` away.
 */
export function rateCurves(times, keys, per = 80) {
  const curves = interpolants(times, keys);
  const n = times.length;
  const result = {};
  for (const [id, c] of Object.entries(curves)) {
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
      // the slope of |ω| on each side: the one-sided four-point formula (third order) on |ω| at
      // 0, e, 2e, 3e
      const e = 30 * d;
      const mag = (dt) => norm(rateByDifferences(c.at, times[k] + dt, d, 0));
      const slopeRight = (-11 * norm(right) + 18 * mag(e) - 9 * mag(2 * e) + 2 * mag(3 * e)) / (6 * e);
      const slopeLeft = (11 * norm(left) - 18 * mag(-e) + 9 * mag(-2 * e) - 2 * mag(-3 * e)) / (6 * e);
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
  exact: { name: 'exact step (zero-order hold)', css: '#5ad1ff', desc: "integrateRates, method 'zeroOrderHold': q ← q·exp(ω₀ dt)" },
  secondOrder: { name: 'second order', css: '#ffc34d', desc: "integrateRates, method 'secondOrder': φ = ½(ω₀+ω₁)dt + dt²/12 ω₀×ω₁" },
  deltaAngles: { name: 'delta angles', css: '#c08bff', desc: "integrateDeltaAngles, method 'uncorrected': φ = Δθₖ" },
  coning: { name: 'coning-corrected', css: '#7ee081', desc: "integrateDeltaAngles, method 'coning': φ = Δθₖ + (1/12) Δθₖ₋₁×Δθₖ" },
};

/** Quaternion `k` of a flat array of quaternions [x, y, z, w] as a Rotation. */
const quatAt = (a, k) => Rotation.fromQuat(a.subarray(4 * k, 4 * k + 4));

/**
 * Every integrator of {@link INTEGRATORS} fed the same samples of `motion` at `hz`, from the exact
 * attitude at t = 0, as a stream: `advance(m)` integrates the next `m` sample intervals (one chunk
 * of the recording, as an IMU's FIFO delivers it) and returns the errors at every `every`-th
 * sample of the chunk as `[{ steps, time, errors }]`; `errors()` is the angle (rad) between each
 * integrated attitude and the exact one now.
 *
 * The rate methods and the delta-angle methods are the package's `integrateRates` and
 * `integrateDeltaAngles` on each chunk, continued from the previous chunk's last attitude: a
 * rate chunk starts at the last sample (a step needs both ends), and a coning-corrected chunk
 * one increment early, from the attitude that increment carries to the last one (the correction
 * needs the previous increment). The first-order update is the page's own, one sample at a
 * time: `q += Rotation.derivative(ω₀)·dt` (`q̇ = ½ q ω`, body rate), then normalise.
 */
export function gyroRun(motion, hz, every = 1) {
  const dt = 1 / hz;
  const start = motion.attitude(0);
  let k = 0;
  const now = { firstOrder: start, exact: start, secondOrder: start, deltaAngles: start, coning: start };
  let previousDelta = null;
  const errorsOf = (att, steps) => {
    const want = motion.attitude(steps * dt);
    return Object.fromEntries(Object.keys(INTEGRATORS).map((id) => [id, att[id].angleTo(want)]));
  };
  return {
    dt,
    get steps() { return k; },
    get time() { return k * dt; },
    advance(m) {
      const recorded = [];
      if (!(m >= 1)) return recorded;
      // rate samples at t_k … t_{k+m}; increments over [t_j, t_{j+1}], j = k−1 (if any) … k+m−1
      const rates = new Float64Array(3 * (m + 1));
      for (let j = 0; j <= m; j++) rates.set(motion.rate((k + j) * dt), 3 * j);
      const early = previousDelta ? 1 : 0;
      const deltas = new Float64Array(3 * (m + early));
      if (early) deltas.set(previousDelta, 0);
      for (let j = 0; j < m; j++) deltas.set(motion.delta((k + j) * dt, (k + j + 1) * dt), 3 * (j + early));
      const zoh = integrateRates(rates, { rate: hz, method: 'zeroOrderHold', initial: now.exact });
      const second = integrateRates(rates, { rate: hz, method: 'secondOrder', initial: now.secondOrder });
      const plain = integrateDeltaAngles(deltas.subarray(3 * early), { method: 'uncorrected', initial: now.deltaAngles });
      const coningStart = early ? now.coning.mul(Rotation.fromRotvec(previousDelta.map((c) => -c))) : now.coning;
      const coning = integrateDeltaAngles(deltas, { method: 'coning', initial: coningStart });
      let naive = Array.from(now.firstOrder.asQuat());
      for (let j = 1; j <= m; j++) {
        const qdot = Rotation.fromQuat(naive).derivative(rates.subarray(3 * (j - 1), 3 * j), { frame: 'body' });
        const q = naive.map((c, i) => c + qdot[i] * dt);
        const n = Math.hypot(...q);
        naive = q.map((c) => c / n);
        if ((k + j) % every === 0 || j === m) {
          const att = {
            firstOrder: Rotation.fromQuat(naive),
            exact: quatAt(zoh, j),
            secondOrder: quatAt(second, j),
            deltaAngles: quatAt(plain, j - 1),
            coning: quatAt(coning, j - 1 + early),
          };
          if (j === m) Object.assign(now, att);
          if ((k + j) % every === 0) recorded.push({ steps: k + j, time: (k + j) * dt, errors: errorsOf(att, k + j) });
        }
      }
      previousDelta = Array.from(deltas.subarray(deltas.length - 3));
      k += m;
      return recorded;
    },
    errors() {
      return errorsOf(now, k);
    },
  };
}
