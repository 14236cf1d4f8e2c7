// The Estimation tab: its synthetic IMU recording checked in Node against the package (the truth
// is the exact step of the held rates, the ideal readings are the world's up and field in the
// true body axes, the noise has the asked statistics), the filters' error curves (convergence
// below measured bounds, what a gain does, what the magnetometer does), and the page in headless
// Chromium with WebGL: the 3D replay and the plots drawn, and its numbers those of Node.
//
//   node --test demo/test/          (scripts/test.sh runs it; screenshots go to demo/test-artifacts/)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { Rotation } from 'rot-wasm';
import { startServer } from '../serve.mjs';
import { FIELD, G, RECORDING_DEFAULTS, estimationRun, runFilters, syntheticRecording, errorStats, bodyRateTrajectory } from '../src/estimation.js';

const HERE = dirname(fileURLToPath(import.meta.url));
const ARTIFACTS = join(HERE, '..', 'test-artifacts');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const RAD = Math.PI / 180;

const quatAt = (a, k) => Rotation.fromQuat(a.subarray(4 * k, 4 * k + 4));
const vecAt = (a, k) => Array.from(a.subarray(3 * k, 3 * k + 3));
const close3 = (a, b, tol, what) => a.forEach((c, i) => assert.ok(Math.abs(c - b[i]) <= tol, `${what}: ${a} vs ${b}`));

// ------------------------------------------------------------------------- the recording (Node)

test('the true attitude is the package\'s exact step of the rate held at mid-period', () => {
  const rec = syntheticRecording({ hz: 100, seconds: 20 });
  const rate = bodyRateTrajectory(rec.seed);
  assert.equal(rec.n, 2000);
  let prev = Rotation.fromEuler('ZYX', RECORDING_DEFAULTS.initial);
  let worst = 0;
  for (let k = 0; k < rec.n; k++) {
    const w = vecAt(rec.ideal.gyr, k);
    close3(w, rate((k + 0.5) * rec.dt), 0, `held rate ${k}`);
    assert.equal(rec.t[k], (k + 1) * rec.dt);
    const want = prev.integrate(w, rec.dt, { frame: 'body' });
    const got = quatAt(rec.truth, k);
    worst = Math.max(worst, got.angleTo(want));
    prev = got;
  }
  // one step each from the previous true attitude: rounding only
  assert.ok(worst < 1e-14, `truth against Rotation.integrate, worst ${worst} rad`);
  // the trajectory turns the body about every axis, at up to a few rad/s
  const peak = [0, 1, 2].map((i) => Math.max(...Array.from({ length: rec.n }, (_, k) => Math.abs(rec.ideal.gyr[3 * k + i]))));
  for (const p of peak) assert.ok(p > 0.5 && p < 3, `peak rates ${peak}`);
});

test('the ideal accelerometer and magnetometer are +G up and the field, in the true body axes', () => {
  const rec = syntheticRecording({ hz: 50, seconds: 30 });
  for (let k = 0; k < rec.n; k += 7) {
    const q = quatAt(rec.truth, k);
    close3(q.apply(vecAt(rec.ideal.acc, k)), [0, 0, G], 1e-13 * G, `specific force in the world at sample ${k}`);
    close3(q.apply(vecAt(rec.ideal.mag, k)), FIELD, 1e-13 * 50, `field in the world at sample ${k}`);
  }
});

test('the measured readings add the asked bias and white noise, one stream per sensor', () => {
  const sigma = { gyr: 0.01, acc: 0.03 * G, mag: 0.05 * 50 };
  const rec = syntheticRecording({ gyroNoise: sigma.gyr, gyroBias: 3 * RAD, accNoise: 0.03, magNoise: 0.05 });
  assert.ok(Math.abs(Math.hypot(...rec.bias) - 3 * RAD) < 1e-15, `bias ${rec.bias}`);
  for (const id of ['gyr', 'acc', 'mag']) {
    const n = 3 * rec.n;
    let sum = 0;
    let sq = 0;
    for (let i = 0; i < n; i++) {
      const e = rec[id][i] - rec.ideal[id][i] - (id === 'gyr' ? rec.bias[i % 3] : 0);
      sum += e;
      sq += e * e;
    }
    const mean = sum / n;
    const sd = Math.sqrt(sq / n - mean * mean);
    // 18 000 draws: the mean within 4 standard errors, the deviation within 3 %
    assert.ok(Math.abs(mean) < (4 * sigma[id]) / Math.sqrt(n), `${id}: mean ${mean}`);
    assert.ok(Math.abs(sd / sigma[id] - 1) < 0.03, `${id}: standard deviation ${sd}, asked ${sigma[id]}`);
  }
  // another accelerometer noise level scales the same draws and leaves the other sensors alone
  const other = syntheticRecording({ gyroNoise: sigma.gyr, gyroBias: 3 * RAD, accNoise: 0.06, magNoise: 0.05 });
  assert.deepEqual(other.gyr, rec.gyr);
  assert.deepEqual(other.mag, rec.mag);
  for (let i = 0; i < 30; i++) {
    const want = 2 * (rec.acc[i] - rec.ideal.acc[i]);
    assert.ok(Math.abs(other.acc[i] - other.ideal.acc[i] - want) < 1e-12, `acc draw ${i}`);
  }
});

// ------------------------------------------------------------------------ the filters (Node)

const CLEAN = { gyroNoise: 0, gyroBias: 0, accNoise: 0, magNoise: 0 };

test('without noise or gain, from the truth, the exact step reproduces the truth; the first-order step drifts', (t) => {
  const rec = syntheticRecording(CLEAN);
  for (const marg of [true, false]) {
    const exact = runFilters(rec, { gain: 0, kp: 0, ki: 0, step: 'exact', start: 'truth', marg });
    const first = runFilters(rec, { gain: 0, kp: 0, ki: 0, step: 'firstOrder', start: 'truth', marg });
    for (const id of ['madgwick', 'mahony']) {
      const worst = Math.max(...exact[id].error);
      assert.ok(worst < 1e-12, `${id} (marg ${marg}), exact step: worst error ${worst} rad over ${rec.n} samples`);
      // q + q̇·dt, normalise under-rotates every step by about |φ|³/12: a drift far above rounding
      const drift = first[id].error[rec.n - 1];
      t.diagnostic(`${id} (marg ${marg}): exact step worst ${worst.toExponential(1)} rad, first-order step ${drift.toExponential(1)} rad after ${rec.seconds} s`);
      assert.ok(drift > 1e-6 && drift > 1e4 * worst, `${id} (marg ${marg}), first-order step: error ${drift} rad after ${rec.seconds} s`);
    }
  }
});

test('with the default noise and bias both filters converge from the identity below measured bounds', (t) => {
  const { stats, biasEstimate, rec } = estimationRun();
  for (const id of ['madgwick', 'mahony']) {
    const s = stats[id];
    const d = (x) => (x / RAD).toFixed(2);
    t.diagnostic(`${id}: from ${d(s.error.initial)}°, below 5° from ${s.error.settle} s; second half RMS ${d(s.error.rms)}°, max ${d(s.error.max)}°; tilt RMS ${d(s.tilt.rms)}°, max ${d(s.tilt.max)}°`);
    // the identity is far from the start of the truth, and both filters come from there
    assert.ok(s.error.initial > 100 * RAD, `${id} starts ${s.error.initial / RAD}° away`);
    assert.ok(s.error.settle !== null && s.error.settle < 35, `${id} settles below 5° at ${s.error.settle} s`);
    assert.ok(s.error.rms < 3 * RAD && s.error.max < 6 * RAD, `${id}, second half: RMS ${s.error.rms / RAD}°, max ${s.error.max / RAD}°`);
    assert.ok(s.tilt.rms < 1.2 * RAD && s.tilt.max < 3 * RAD, `${id} tilt, second half: RMS ${s.tilt.rms / RAD}°, max ${s.tilt.max / RAD}°`);
  }
  // Mahony's integral term estimates the gyro bias (2°/s): within 0.4°/s after 60 s
  const miss = Math.hypot(...biasEstimate.map((c, i) => c - rec.bias[i]));
  t.diagnostic(`Mahony's bias estimate ${(miss / RAD).toFixed(3)}°/s from the true bias`);
  assert.ok(miss < 0.4 * RAD, `bias estimate ${biasEstimate.map((c) => c / RAD)} °/s, true ${rec.bias.map((c) => c / RAD)} °/s`);
});

test('a higher gain converges sooner; without k_I Mahony keeps no bias estimate and does worse', () => {
  const slow = estimationRun({}, { gain: 0.033 }).stats.madgwick.error;
  const fast = estimationRun({}, { gain: 0.3 }).stats.madgwick.error;
  assert.ok(fast.settle !== null && (slow.settle === null || fast.settle < slow.settle / 2), `β 0.3 settles at ${fast.settle} s, β 0.033 at ${slow.settle} s`);
  const withKi = estimationRun().stats.mahony.error;
  const withoutKi = estimationRun({}, { ki: 0 });
  assert.deepEqual(withoutKi.biasEstimate, [0, 0, 0]);
  assert.ok(withoutKi.stats.mahony.error.rms > 3 * withKi.rms, `k_I 0: RMS ${withoutKi.stats.mahony.error.rms / RAD}°, k_I 0.3: ${withKi.rms / RAD}°`);
});

test('without the magnetometer the tilt converges and the heading does not', () => {
  const { stats } = estimationRun({}, { marg: false });
  for (const id of ['madgwick', 'mahony']) {
    const s = stats[id];
    assert.ok(s.tilt.settle !== null && s.tilt.settle < 10 && s.tilt.rms < 1.2 * RAD, `${id} tilt: settles at ${s.tilt.settle} s, RMS ${s.tilt.rms / RAD}°`);
    assert.ok(s.error.final > 30 * RAD && s.error.settle === null, `${id}: the heading stays off, final error ${s.error.final / RAD}°`);
  }
});

test('errorStats: settle is the first time after which the curve stays below the threshold', () => {
  const t = [1, 2, 3, 4, 5, 6];
  assert.deepEqual(errorStats(t, [9, 1, 9, 1, 1, 1], 2), { initial: 9, final: 1, rms: 1, max: 1, settle: 4, threshold: 2 });
  assert.equal(errorStats(t, [1, 1, 1, 1, 1, 1], 2).settle, 0);
  assert.equal(errorStats(t, [1, 1, 1, 1, 1, 3], 2).settle, null);
});

// --------------------------------------------------------------------- the page (Chromium)

let server;
let context;
let page;
let profile;
const problems = []; // console errors, page errors, failed requests

before(async () => {
  mkdirSync(ARTIFACTS, { recursive: true });
  let url;
  ({ server, url } = await startServer({ port: 0, quiet: true }));
  profile = mkdtempSync(join(tmpdir(), 'rot-demo-chromium-'));
  context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1400, height: 860 },
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run', '--enable-unsafe-swiftshader',
    ],
  });
  page = context.pages()[0] ?? (await context.newPage());
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 15000 });
});

after(async () => {
  await context?.close();
  server?.close();
  if (profile) rmSync(profile, { recursive: true, force: true });
});

async function setSlider(id, value) {
  return page.evaluate(([id, value]) => {
    const el = document.getElementById(id);
    el.value = String(value);
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
    return Number(el.value);
  }, [id, value]);
}

/** Non-background pixels and distinct colours of a canvas (a WebGL one drawn into a 2D copy). */
async function canvasStats(id) {
  return page.evaluate((id) => {
    const src = document.getElementById(id);
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let lit = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4 * 5) {
      if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24) lit++;
      colours.add((d[i] >> 3) << 10 | (d[i + 1] >> 3) << 5 | (d[i + 2] >> 3));
    }
    return { lit: lit / (d.length / 20), colours: colours.size, width: c.width, height: c.height, visible: src.offsetParent !== null };
  }, id);
}

const pageStats = async () => JSON.parse(await page.$eval('#est-readout', (el) => el.dataset.stats));
const pageNow = async () => JSON.parse(await page.$eval('#est-readout', (el) => el.dataset.exact));
const nextFrames = () => page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));

/** The page's summary numbers are Node's for the page's own settings (V8's Math.sin: to rounding). */
function sameStats(got, want, what) {
  for (const id of ['madgwick', 'mahony']) {
    for (const kind of ['error', 'tilt']) {
      for (const [key, w] of Object.entries(want[id][kind])) {
        const g = got[id][kind][key];
        if (w === null || key === 'settle') assert.equal(g, w, `${what}: ${id} ${kind} ${key}`);
        else assert.ok(Math.abs(g - w) <= 1e-9 * Math.abs(w), `${what}: ${id} ${kind} ${key}: page ${g}, Node ${w}`);
      }
    }
  }
}

test('estimation tab: the 3D replay and both plots are drawn', async () => {
  await page.click('#tabs button[data-mode="estimation"]');
  await page.waitForFunction(() => JSON.parse(document.getElementById('est-readout').dataset.exact || '{"replay":0}').replay > 3, null, { timeout: 20000 });
  for (const id of ['est-error-plot', 'est-bias-plot']) {
    const s = await canvasStats(id);
    assert.ok(s.visible && s.width > 300 && s.height > 100, `${id}: ${JSON.stringify(s)}`);
    assert.ok(s.lit > 0.02 && s.colours > 8, `${id} is drawn: ${JSON.stringify(s)}`);
  }
  const view = await canvasStats('view');
  assert.ok(view.visible && view.lit > 0.02 && view.colours > 50, `the 3D view is drawn: ${JSON.stringify(view)}`);
  assert.equal(await page.isVisible('#est-no-webgl'), false);
  await page.screenshot({ path: join(ARTIFACTS, 'estimation.png') });
  await page.selectOption('#est-layout', 'side');
  await nextFrames();
  await page.screenshot({ path: join(ARTIFACTS, 'estimation-side.png') });
  await page.selectOption('#est-layout', 'overlay');
});

test('estimation tab: the numbers are Node\'s for the same settings, and the replay shows sample by sample', async () => {
  await page.click('#tabs button[data-mode="estimation"]');
  const got = await pageStats();
  const want = estimationRun(got.params.recording, got.params.filters);
  sameStats(got.stats, want.stats, 'defaults');
  close3(got.biasEstimate, want.biasEstimate, 1e-12, 'bias estimate');
  assert.deepEqual(got.worlds, { madgwick: 'NWU', mahony: 'ENU' });
  await page.click('#btn-est-play'); // pause: one moment
  assert.equal((await page.textContent('#btn-est-play')).trim(), 'Play');
  await setSlider('est-t', 12.34);
  const now = await pageNow();
  assert.equal(now.k, 1233, 'the last sample at or before t = 12.34 s');
  for (const id of ['madgwick', 'mahony']) {
    const w = want.runs[id].error[now.k];
    assert.ok(Math.abs(now.now[id].error - w) <= 1e-9 * w, `${id} at sample ${now.k}: page ${now.now[id].error}, Node ${w}`);
    const text = await page.textContent(`#est-readout tr[data-filter="${id}"] .now`);
    assert.equal(text.trim(), (now.now[id].error / RAD).toFixed(2));
  }
  // the view draws every attitude in the recording's NWU world: once converged, both ghosts sit
  // on the truth (Mahony's ENU estimate re-expressed; drawn as it is, it would be 90° off in yaw)
  await setSlider('est-t', 50);
  const late = await pageNow();
  const truth = Rotation.fromQuat(late.drawn.truth);
  // Chromium's and Node's Math.sin may differ in the last bit: the same truth to rounding
  close3(late.drawn.truth, Array.from(want.rec.truth.subarray(4 * late.k, 4 * late.k + 4)), 1e-12, `truth at sample ${late.k}`);
  for (const id of ['madgwick', 'mahony']) {
    const drawn = Rotation.fromQuat(late.drawn[id]);
    const angle = drawn.angleTo(truth);
    assert.ok(Math.abs(angle - want.runs[id].error[late.k]) < 1e-9, `${id} drawn ${angle} rad from the truth, its error ${want.runs[id].error[late.k]}`);
    assert.ok(angle < 5 * RAD, `${id} drawn ${angle / RAD}° from the truth at t = 50 s`);
  }
  const raw = Rotation.fromQuat(want.runs.mahony.q.subarray(4 * late.k, 4 * late.k + 4));
  assert.ok(raw.angleTo(truth) > 80 * RAD, 'Mahony\'s estimate in its own ENU world is a quarter turn from the NWU truth');
});

test('estimation tab: a gain changes its filter\'s curve and leaves the other\'s', async () => {
  await page.click('#tabs button[data-mode="estimation"]');
  const before = await pageStats();
  await setSlider('est-gain', 0.3);
  await nextFrames();
  const after = await pageStats();
  assert.equal(after.params.filters.gain, 0.3);
  assert.deepEqual(after.stats.mahony, before.stats.mahony, 'Madgwick\'s gain leaves Mahony alone');
  assert.ok(after.stats.madgwick.error.settle < before.stats.madgwick.error.settle / 2,
    `β 0.3 settles at ${after.stats.madgwick.error.settle} s, β 0.1 at ${before.stats.madgwick.error.settle} s`);
  sameStats(after.stats, estimationRun(after.params.recording, after.params.filters).stats, 'β 0.3');
  await setSlider('est-ki', 0);
  await nextFrames();
  const noKi = await pageStats();
  assert.deepEqual(noKi.biasEstimate, [0, 0, 0]);
  assert.deepEqual(noKi.stats.madgwick, after.stats.madgwick);
  assert.ok(noKi.stats.mahony.error.rms > 3 * after.stats.mahony.error.rms, `k_I 0: ${noKi.stats.mahony.error.rms}, k_I 0.3: ${after.stats.mahony.error.rms}`);
  await setSlider('est-gain', 0.1);
  await setSlider('est-ki', 0.3);
  await nextFrames();
  sameStats((await pageStats()).stats, before.stats, 'back to the defaults');
});

test('estimation tab: without the magnetometer the tilt converges and the heading does not', async () => {
  await page.click('#tabs button[data-mode="estimation"]');
  await page.selectOption('#est-sensors', 'imu');
  await nextFrames();
  const got = await pageStats();
  assert.equal(got.params.filters.marg, false);
  assert.deepEqual(got.worlds, { madgwick: 'NWU', mahony: 'NWU' });
  for (const id of ['madgwick', 'mahony']) {
    assert.ok(got.stats[id].tilt.rms < 1.2 * RAD && got.stats[id].error.final > 30 * RAD, `${id}: ${JSON.stringify(got.stats[id])}`);
  }
  await page.screenshot({ path: join(ARTIFACTS, 'estimation-imu.png') });
  await page.selectOption('#est-sensors', 'marg');
  await page.click('#tabs button[data-mode="euler"]');
});

test('estimation tab: no console errors, page errors or failed requests', () => {
  assert.deepEqual(problems, []);
});
