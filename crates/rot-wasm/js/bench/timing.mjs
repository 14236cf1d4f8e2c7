// The timing of the benchmarks (rows.mjs, bounds.mjs): medians of samples taken in turn, in Node
// or in a browser page.

/**
 * Nanoseconds from an arbitrary origin: `performance.now()`, which Node and browsers both have
 * (Node: sub-microsecond; a cross-origin-isolated page: 5 µs in Chromium, 20 µs in Firefox).
 */
const now = () => performance.now() * 1e6;

const median = (xs) => {
  const s = xs.slice().sort((a, b) => a - b);
  return s[s.length >> 1];
};

/** Timed passes per row. */
export const PASSES = 25;

/**
 * Warm-up per implementation, in milliseconds of calls. V8 runs a WebAssembly function in its
 * baseline compiler (Liftoff) until the function has used up its tiering budget and the
 * optimised (TurboFan) code compiled in the background has been installed: measured here, the
 * batch kernels reached their steady time after 3 to 120 passes of 100 000 elements (0.01 to
 * 1.2 s), depending on the other load on the machine. A fixed count of warm-up passes then
 * times baseline code in some runs and not in others; this warms every implementation, the
 * rivals' JavaScript included, for the same time.
 */
export const WARM_MS = 1500;

/**
 * Shortest timed sample, in milliseconds: a sample repeats an implementation's call until it
 * lasts this long. Measured here, a short call (a 0.3 ms batch on data in wasm memory) that
 * follows another implementation's 7 ms loop ran up to twice as slowly as the same call
 * repeated, whatever that loop did (a `Date.now()` spin did it too, also on data that fits in
 * L2): a state of the machine that lasts about a millisecond. One call per sample would time
 * that state for the fast implementations and not for the slow ones; samples of at least this
 * length time every implementation in the state its own work leaves.
 */
export const SAMPLE_MS = 8;

/**
 * Median ns per element of each function of `fns` (each processes `N` elements), timed in turn
 * in each of PASSES passes after WARM_MS of warm-up calls each; a sample is as many calls as
 * fill SAMPLE_MS (counted from the warm-up).
 */
export function timeAll(fns, N) {
  const names = Object.keys(fns).filter((k) => fns[k] !== undefined);
  const calls = Object.fromEntries(names.map((k) => [k, 0]));
  const spent = Object.fromEntries(names.map((k) => [k, 0]));
  const until = Date.now() + WARM_MS * names.length;
  for (let i = 0; i < 5 || Date.now() < until; i++) {
    for (const k of names) {
      const t0 = now();
      fns[k]();
      spent[k] += now() - t0;
      calls[k]++;
    }
  }
  const reps = Object.fromEntries(names.map((k) => [k, Math.max(1, Math.ceil((SAMPLE_MS * 1e6) / Math.max(1, spent[k] / calls[k])))]));
  const t = Object.fromEntries(names.map((k) => [k, []]));
  for (let p = 0; p < PASSES; p++) {
    for (const k of names) {
      const r = reps[k];
      const t0 = now();
      for (let i = 0; i < r; i++) fns[k]();
      t[k].push((now() - t0) / N / r);
    }
  }
  return Object.fromEntries(names.map((k) => [k, median(t[k])]));
}
