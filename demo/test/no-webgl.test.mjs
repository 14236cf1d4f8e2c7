// The demo page in headless Chromium with WebGL turned off (as in headless Firefox, or with a
// blocklisted GPU): the page says that the 3D view needs WebGL, and every control and read-out
// still works, with exactly the values the rot-wasm package computes in Node.
//
//   node --test demo/test/          (scripts/test.sh runs it; a screenshot goes to demo/test-artifacts/)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { Rotation, sphericalToCartesian } from 'rot-wasm';
import { startServer } from '../serve.mjs';
import { reexpressAttitude } from '../src/frames.js';
import { estimationRun } from '../src/estimation.js';

const HERE = dirname(fileURLToPath(import.meta.url));
const ARTIFACTS = join(HERE, '..', 'test-artifacts');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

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
      '--disable-component-update', '--disable-sync', '--no-first-run',
      // no WebGL at all (and no SwiftShader fallback)
      '--disable-webgl', '--disable-3d-apis',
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

/** Moves a range input the way a user's drag does: set the value, fire input and change. */
async function setSlider(id, value) {
  return page.evaluate(([id, value]) => {
    const el = document.getElementById(id);
    el.value = String(value);
    el.dispatchEvent(new Event('input', { bubbles: true }));
    el.dispatchEvent(new Event('change', { bubbles: true }));
    return Number(el.value);
  }, [id, value]);
}

const readout = (id) => page.$eval(`#${id}`, (el) => ({ text: el.textContent, exact: JSON.parse(el.dataset.exact) }));

test('without WebGL the browser really has none (the premise of this file)', async () => {
  assert.equal(await page.evaluate(() => document.createElement('canvas').getContext('webgl2')), null);
  assert.equal(await page.evaluate(() => document.createElement('canvas').getContext('webgl')), null);
});

test('without WebGL the page loads, says the 3D view needs WebGL, and hides the canvas', async () => {
  assert.match(await page.textContent('#status'), /ready/);
  assert.doesNotMatch(await page.textContent('#status'), /loading/);
  assert.equal(await page.getAttribute('body', 'data-webgl'), 'false');
  assert.equal(await page.isVisible('#no-webgl'), true);
  assert.match(await page.textContent('#no-webgl'), /3D view needs WebGL/);
  assert.equal(await page.isVisible('#view'), false);
  // every tab's controls are there
  for (const id of ['seq', 'angle-0', 'angle-1', 'angle-2', 'btn-lock-demo', 'btn-random', 'btn-to-key']) {
    assert.equal(await page.isVisible(`#${id}`), true, `#${id} is visible`);
  }
  await page.screenshot({ path: join(ARTIFACTS, 'no-webgl.png') });
});

test('without WebGL the Euler sliders give exactly the package\'s read-outs', async () => {
  for (const [seq, angles] of [['ZYX', [12.3, -45.6, 78.9]], ['xzy', [-170.2, 33.3, 5.5]], ['ZXZ', [40, 120.5, -65.1]]]) {
    await page.selectOption('#seq', seq);
    const held = [];
    for (let i = 0; i < 3; i++) held.push(await setSlider(`angle-${i}`, angles[i]));
    assert.deepEqual(held, angles);
    const r = Rotation.fromEuler(seq, held, { degrees: true });
    assert.deepEqual((await readout('out-quat-xyzw')).exact, r.asQuat(), `${seq}: quaternion`);
    assert.deepEqual((await readout('out-quat-wxyz')).exact, r.asQuat({ scalarFirst: true }));
    assert.deepEqual((await readout('out-matrix')).exact, r.asMatrix(), `${seq}: matrix`);
    assert.deepEqual((await readout('out-rotvec')).exact, r.asRotvec(), `${seq}: rotation vector`);
    assert.deepEqual((await readout('out-axis-angle')).exact, r.asAxisAngle({ degrees: true }));
  }
});

test('without WebGL the gimbal-lock indicator and its animation work', async () => {
  const state = () => page.$eval('#gimbal-indicator', (el) => el.dataset.state);
  await page.selectOption('#seq', 'ZYX');
  for (const [i, v] of [30, 90, 10].entries()) await setSlider(`angle-${i}`, v);
  assert.equal(await state(), 'locked');
  await setSlider('angle-1', 25);
  assert.notEqual(await state(), 'locked');
  await page.click('#btn-lock-demo');
  await page.waitForFunction(() => document.getElementById('gimbal-indicator').dataset.state === 'locked', null, { timeout: 5000 });
  assert.equal(await page.$eval('#angle-1', (el) => Number(el.value)), 90);
  await page.click('#btn-lock-demo'); // stop
  assert.equal(await page.isVisible('#caption'), false);
});

test('without WebGL the interpolation tab follows its t slider', async () => {
  await page.click('#tabs button[data-mode="interp"]');
  await setSlider('t', 1.5);
  const k2 = Rotation.fromEuler('ZYX', [100, 35, 20], { degrees: true });
  const k3 = Rotation.fromEuler('ZYX', [170, -25, 120], { degrees: true });
  assert.deepEqual((await readout('out-quat-xyzw')).exact, Rotation.slerp(k2, k3, 0.5).asQuat());
  assert.equal(await page.textContent('#t-out'), '1.500');
});

test('without WebGL the spherical sliders give the package\'s (x, y, z)', async () => {
  await page.click('#tabs button[data-mode="sphere"]');
  for (const [r, theta, phi] of [[2, 50, 120], [1.37, 123.4, -77.7]]) {
    await setSlider('sph-r', r);
    await setSlider('sph-theta', theta);
    await setSlider('sph-phi', phi);
    const want = JSON.parse(JSON.stringify(sphericalToCartesian(r, theta, phi, { degrees: true })));
    assert.deepEqual((await readout('out-cart')).exact, want);
  }
  await page.click('#tabs button[data-mode="euler"]');
  assert.equal(await page.isVisible('#no-webgl'), true, 'the note stays on every tab');
});

test('without WebGL the frames tab shows both frames\' numbers', async () => {
  await page.click('#tabs button[data-mode="frames"]');
  await page.selectOption('#frame-a', 'NED/FRD');
  await page.selectOption('#frame-b', 'Unity/Unity');
  const angles = await page.$$eval(['#angle-0', '#angle-1', '#angle-2'].join(','), (els) => els.map((el) => Number(el.value)));
  const seq = await page.$eval('#seq', (el) => el.value);
  const r = Rotation.fromEuler(seq, angles, { degrees: true });
  for (const [k, world, body] of [['fa', 'NED', 'FRD'], ['fb', 'Unity', 'Unity']]) {
    const want = Rotation.fromMatrix(reexpressAttitude(Array.from(r.asMatrix()), world, body));
    assert.deepEqual((await readout(`out-${k}-quat`)).exact, JSON.parse(JSON.stringify(Array.from(want.asQuat()))), `${world}/${body}`);
  }
  assert.equal(await page.isVisible('#no-webgl'), true);
  await page.click('#tabs button[data-mode="euler"]');
});

test('without WebGL the Time tab draws its 2D plots and runs the gyro integration', async () => {
  await page.click('#tabs button[data-mode="time"]');
  assert.equal(await page.isVisible('#time-plots'), true);
  assert.equal(await page.isVisible('#no-webgl'), false, 'the Time tab needs no WebGL: no note over its plots');
  const drawn = (id) => page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let lit = 0;
    for (let i = 0; i < d.length; i += 20) if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24) lit++;
    return lit / (d.length / 20);
  }, id);
  for (const id of ['rate-plot', 'drift-plot']) assert.ok(await drawn(id) > 0.02, `${id} is drawn`);
  const time = async () => JSON.parse(await page.$eval('#drift-readout', (el) => el.dataset.exact)).time;
  const t0 = await time();
  await page.waitForFunction((t0) => JSON.parse(document.getElementById('drift-readout').dataset.exact).time > t0 + 1, t0, { timeout: 10000 });
  const { errors } = JSON.parse(await page.$eval('#drift-readout', (el) => el.dataset.exact));
  assert.ok(errors.firstOrder > errors.coning, JSON.stringify(errors));
  await page.screenshot({ path: join(ARTIFACTS, 'no-webgl-time.png') });
  await page.click('#tabs button[data-mode="euler"]');
  assert.equal(await page.isVisible('#no-webgl'), true, 'the note is back on the 3D tabs');
});

test('without WebGL the Estimation tab fills the stage with its plots and computes', async () => {
  await page.click('#tabs button[data-mode="estimation"]');
  assert.equal(await page.isVisible('#est-plots'), true);
  assert.equal(await page.isVisible('#no-webgl'), false, 'no note over the plots');
  assert.equal(await page.isVisible('#est-no-webgl'), true, 'the panel says the 3D replay is not drawn');
  const box = await page.$eval('#est-plots', (el) => { const r = el.getBoundingClientRect(); const s = document.getElementById('stage').getBoundingClientRect(); return { h: r.height, stage: s.height }; });
  assert.ok(box.h > 0.9 * box.stage, `the plots take the stage: ${JSON.stringify(box)}`);
  const drawn = (id) => page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let lit = 0;
    for (let i = 0; i < d.length; i += 20) if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24) lit++;
    return lit / (d.length / 20);
  }, id);
  for (const id of ['est-error-plot', 'est-bias-plot']) assert.ok(await drawn(id) > 0.02, `${id} is drawn`);
  const got = JSON.parse(await page.$eval('#est-readout', (el) => el.dataset.stats));
  const want = estimationRun(got.params.recording, got.params.filters).stats;
  for (const id of ['madgwick', 'mahony']) {
    assert.equal(got.stats[id].error.settle, want[id].error.settle, `${id} settles`);
    assert.ok(Math.abs(got.stats[id].error.rms - want[id].error.rms) <= 1e-9 * want[id].error.rms, `${id} RMS`);
  }
  // the replay runs: the read-out's sample moves on
  const k0 = JSON.parse(await page.$eval('#est-readout', (el) => el.dataset.exact)).k;
  await page.waitForFunction((k0) => JSON.parse(document.getElementById('est-readout').dataset.exact).k > k0 + 50, k0, { timeout: 10000 });
  await page.screenshot({ path: join(ARTIFACTS, 'no-webgl-estimation.png') });
  await page.click('#tabs button[data-mode="euler"]');
  assert.equal(await page.isVisible('#no-webgl'), true, 'the note is back on the 3D tabs');
});

test('without WebGL: no console errors, page errors or failed requests', () => {
  assert.deepEqual(problems, []);
});
