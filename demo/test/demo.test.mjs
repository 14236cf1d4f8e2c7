// The demo page in headless Chromium (playwright-core, Debian's /usr/bin/chromium), served from
// localhost by serve.mjs. Expected values come from the same rot-wasm package imported in Node.
//
//   node --test demo/test/          (scripts/test.sh runs it; screenshots go to demo/test-artifacts/)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { Rotation, sphericalFromCartesian, sphericalToCartesian } from 'rot-wasm';
import { startServer } from '../serve.mjs';
import { vec } from '../src/format.js';
import { PRESETS, reexpressAttitude } from '../src/frames.js';
import { coningMotion, gyroRun, rateByDifferences } from '../src/time.js';

const HERE = dirname(fileURLToPath(import.meta.url));
const ARTIFACTS = join(HERE, '..', 'test-artifacts');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

let server;
let url;
let context;
let page;
let profile;
const problems = []; // console errors, page errors, failed requests

before(async () => {
  mkdirSync(ARTIFACTS, { recursive: true });
  ({ server, url } = await startServer({ port: 0, quiet: true }));
  profile = mkdtempSync(join(tmpdir(), 'rot-demo-chromium-'));
  context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1400, height: 860 },
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run',
      // WebGL without a GPU: SwiftShader, asked for explicitly (the silent fallback is deprecated)
      '--enable-unsafe-swiftshader',
    ],
  });
  page = context.pages()[0] ?? (await context.newPage());
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  // offline: everything comes from the local server (no CDN)
  page.on('request', (r) => { if (!r.url().startsWith(url) && !r.url().startsWith('data:')) problems.push(`not local: ${r.url()}`); });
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
    return Number(el.value); // what the slider holds after snapping to its step
  }, [id, value]);
}

async function setConvention(seq) {
  await page.selectOption('#seq', seq);
}

async function setAngles(angles) {
  const held = [];
  for (let i = 0; i < 3; i++) held.push(await setSlider(`angle-${i}`, angles[i]));
  return held;
}

const readout = (id) => page.$eval(`#${id}`, (el) => ({ text: el.textContent, exact: JSON.parse(el.dataset.exact) }));

/** Non-background pixels and distinct colours of the WebGL canvas (drawn into a 2D canvas). */
async function canvasStats() {
  return page.evaluate(() => {
    const src = document.getElementById('view');
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const bg = [d[0], d[1], d[2]];
    let lit = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4 * 7) {
      if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 24) lit++;
      colours.add((d[i] >> 3) << 10 | (d[i + 1] >> 3) << 5 | (d[i + 2] >> 3));
    }
    return { lit, samples: d.length / (4 * 7), colours: colours.size, width: c.width, height: c.height };
  });
}

test('the page loads rot-wasm and draws on the canvas (non-blank pixels)', async () => {
  const s = await canvasStats();
  assert.ok(s.width > 300 && s.height > 300, `canvas ${s.width}x${s.height}`);
  assert.ok(s.lit / s.samples > 0.05, `only ${s.lit} of ${s.samples} sampled pixels differ from the background`);
  assert.ok(s.colours > 50, `only ${s.colours} distinct colours: nothing shaded was drawn`);
  assert.match(await page.textContent('#status'), /ready/);
});

test('setting the sliders shows exactly the quaternion the package computes (both orders)', async () => {
  for (const [seq, angles] of [['ZYX', [12.3, -45.6, 78.9]], ['xzy', [-170.2, 33.3, 5.5]], ['ZXZ', [40, 120.5, -65.1]], ['yxy', [0.1, 179.9, -0.1]]]) {
    await setConvention(seq);
    const held = await setAngles(angles);
    assert.deepEqual(held, angles, `slider values for ${seq}`);
    const r = Rotation.fromEuler(seq, held, { degrees: true });
    const xyzw = await readout('out-quat-xyzw');
    const wxyz = await readout('out-quat-wxyz');
    assert.deepEqual(xyzw.exact, r.asQuat(), `${seq} ${held}: quaternion [x, y, z, w]`);
    assert.deepEqual(wxyz.exact, r.asQuat({ scalarFirst: true }), `${seq} ${held}: quaternion [w, x, y, z]`);
    assert.equal(xyzw.text, vec(r.asQuat()));
    assert.equal(wxyz.text, vec(r.asQuat({ scalarFirst: true })));
    assert.deepEqual((await readout('out-matrix')).exact, r.asMatrix(), `${seq}: matrix`);
    assert.deepEqual((await readout('out-rotvec')).exact, r.asRotvec(), `${seq}: rotation vector`);
    assert.deepEqual((await readout('out-axis-angle')).exact, r.asAxisAngle({ degrees: true }), `${seq}: axis-angle`);
  }
});

test('a gimbal-lock configuration shows the indicator, and leaving it clears it', async () => {
  const state = () => page.$eval('#gimbal-indicator', (el) => ({ state: el.dataset.state, text: el.textContent, visible: !el.hidden }));
  for (const [seq, locked, free] of [['ZYX', [30, 90, 10], [30, 60, 10]], ['xyz', [-20, -90, 45], [-20, -80, 45]], ['ZXZ', [25, 0, 40], [25, 45, 40]], ['yzy', [5, 180, -5], [5, 150, -5]]]) {
    await setConvention(seq);
    await setAngles(locked);
    assert.equal(Rotation.fromEuler(seq, locked, { degrees: true }).asEulerChecked(seq).gimbalLock, true, `package: ${seq} ${locked} is locked`);
    let s = await state();
    assert.equal(s.state, 'locked', `${seq} ${locked}: ${s.text}`);
    assert.ok(s.visible);
    assert.match(s.text, /GIMBAL LOCK/);
    assert.equal(await page.$eval('#out-euler', (el) => el.dataset.gimbalLock), 'true');
    await setAngles(free);
    s = await state();
    assert.notEqual(s.state, 'locked', `${seq} ${free}: ${s.text}`);
  }
  await setConvention('ZYX');
  await setAngles([-55, 25, 15]);
  await page.screenshot({ path: join(ARTIFACTS, 'euler.png') });
});

test('the "Show gimbal lock" button animates the middle angle into the lock', async () => {
  await setConvention('ZYX');
  await setAngles([-55, 25, 15]);
  await page.click('#btn-lock-demo');
  await page.waitForFunction(() => document.getElementById('gimbal-indicator').dataset.state === 'locked', null, { timeout: 5000 });
  assert.equal(await page.$eval('#angle-1', (el) => Number(el.value)), 90);
  assert.equal(await page.isVisible('#caption'), true);
  await page.waitForTimeout(2500); // the outer ring turning, at lock
  await page.screenshot({ path: join(ARTIFACTS, 'gimbal-lock.png') });
  await page.click('#btn-lock-demo'); // stop
  assert.equal(await page.isVisible('#caption'), false);
});

test('interpolation tab: trails are drawn and the aircraft follows the chosen method', async () => {
  await setConvention('ZYX');
  await page.click('#tabs button[data-mode="interp"]');
  await page.evaluate(() => { const t = document.getElementById('t'); t.value = '1.5'; t.dispatchEvent(new Event('input', { bubbles: true })); });
  const q = await readout('out-quat-xyzw');
  // keyframes 2 and 3 of the examples (ZYX degrees); slerp halfway between them
  const k2 = Rotation.fromEuler('ZYX', [100, 35, 20], { degrees: true });
  const k3 = Rotation.fromEuler('ZYX', [170, -25, 120], { degrees: true });
  assert.deepEqual(q.exact, Rotation.slerp(k2, k3, 0.5).asQuat());
  const s = await canvasStats();
  assert.ok(s.lit / s.samples > 0.05);
  await page.screenshot({ path: join(ARTIFACTS, 'interpolation.png') });
});

test('spherical tab: dragging the point changes (θ, φ) and the read-outs agree', async () => {
  await page.click('#tabs button[data-mode="sphere"]');
  const before = await readout('out-sph');
  const box = await page.$eval('#view', (el) => { const r = el.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height }; });
  const cx = box.x + box.w / 2;
  const cy = box.y + box.h / 2;
  await page.mouse.move(cx + 40, cy - 60);
  await page.mouse.down();
  await page.mouse.move(cx + 90, cy - 20, { steps: 5 });
  await page.mouse.up();
  const after = await readout('out-sph');
  assert.notDeepEqual(after.exact, before.exact, 'the drag moved the point');
  const cart = (await readout('out-cart')).exact;
  // the point stays on the sphere of the chosen radius, and the two read-outs describe one point
  const r = await page.$eval('#sph-r', (el) => Number(el.value));
  assert.ok(Math.abs(after.exact.r - r) < 1e-12, `r = ${after.exact.r}, slider ${r}`);
  assert.ok(Math.abs(Math.hypot(...cart) - r) < 1e-12);
  await checkSphericalReadout('after the drag');
  await page.screenshot({ path: join(ARTIFACTS, 'spherical.png') });
});

/** A value as it comes back through JSON (the page stores exact values in data-exact: −0 → 0). */
const viaJson = (v) => JSON.parse(JSON.stringify(v));

/** The spherical read-outs are exactly what the package computes for the slider values. */
async function checkSphericalReadout(what) {
  const [r, theta, phi] = await page.$$eval(['#sph-r', '#sph-theta', '#sph-phi'].join(','), (els) => els.map((el) => Number(el.value)));
  const cart = (await readout('out-cart')).exact;
  const sph = await readout('out-sph');
  const want = sphericalToCartesian(r, theta, phi, { degrees: true });
  assert.deepEqual(cart, viaJson(want), `${what}: (x, y, z) of sliders (${r}, ${theta}°, ${phi}°)`);
  const back = sphericalFromCartesian(want);
  assert.deepEqual(sph.exact, viaJson({ ...back, degrees: sphericalFromCartesian(want, { degrees: true }) }), `${what}: (r, θ, φ)`);
  return { sph, back };
}

test('spherical tab: the sliders give exactly the (x, y, z) and (r, θ, φ) the package computes, with the pole flag', async () => {
  await page.click('#tabs button[data-mode="sphere"]');
  for (const [r, theta, phi] of [[2, 50, 120], [1.37, 123.4, -77.7], [2.5, 90, 180], [0.8, 0, 45], [3, 180, -10]]) {
    assert.equal(await setSlider('sph-r', r), r);
    assert.equal(await setSlider('sph-theta', theta), theta);
    assert.equal(await setSlider('sph-phi', phi), phi);
    const { sph, back } = await checkSphericalReadout(`sliders (${r}, ${theta}°, ${phi}°)`);
    // θ = 0 is exactly on the axis; θ = 180° is sin(π) ≈ 1.2e-16 off it (the package's flag,
    // whatever it is, was compared above).
    if (theta === 0) {
      assert.equal(back.singularity, 'pole', `θ = ${theta}° is on the polar axis`);
      assert.match(sph.text, /pole/, 'the read-out says pole');
    } else if (theta !== 180) {
      assert.equal(back.singularity, 'none');
      assert.doesNotMatch(sph.text, /pole|origin/);
    }
  }
  assert.match(await page.textContent('#sph-note'), /computed by rot-wasm/);
  assert.doesNotMatch(await page.textContent('#sph-note'), /plain JavaScript/i);
});

test('frames tab: one attitude in two frames, as the package computes it, with the right angles', async () => {
  await page.click('#tabs button[data-mode="euler"]');
  await setConvention('ZYX');
  const side = async (k) => ({
    quat: (await readout(`out-${k}-quat`)).exact,
    ypr: (await readout(`out-${k}-ypr`)).exact,
    matrix: (await readout(`out-${k}-matrix`)).exact,
  });
  const close = (a, b, what) => a.forEach((x, i) => assert.ok(Math.abs(x - b[i]) < 1e-9, `${what}: ${a} vs ${b}`));
  // the Euler tab's angles are an attitude of FLU body axes in NWU world axes (the drawing's)
  for (const [angles, ned, enu] of [
    [[0, 0, 0], [0, 0, 0], [90, 0, 0]], // facing north, level: PX4 yaw 0, ROS yaw 90° (from east)
    [[-55, 25, 15], [55, -25, 15], [35, 25, 15]], // 55° east of north, nose up 25°, right wing down 15°
  ]) {
    await setAngles(angles);
    await page.click('#tabs button[data-mode="frames"]');
    await page.selectOption('#frame-a', 'NED/FRD');
    await page.selectOption('#frame-b', 'ENU/FLU');
    close((await side('fa')).ypr.angles, ned, `NED/FRD yaw-pitch-roll of ${angles}`);
    close((await side('fb')).ypr.angles, enu, `ENU/FLU yaw-pitch-roll of ${angles}`);
    await page.click('#tabs button[data-mode="euler"]');
  }
  // every preset: exactly the package's rotation of the re-expressed matrix; a frame with itself
  // as body and world sees the reference's identity (facing north, level) as the identity
  const r = Rotation.fromEuler('ZYX', [-55, 25, 15], { degrees: true });
  for (const [angles, rot] of [[[-55, 25, 15], r], [[0, 0, 0], Rotation.identity()]]) {
    await setAngles(angles);
    await page.click('#tabs button[data-mode="frames"]');
    for (const pair of Object.keys(PRESETS)) {
      await page.selectOption('#frame-b', pair);
      const [world, body] = pair.split('/');
      const want = Rotation.fromMatrix(reexpressAttitude(Array.from(rot.asMatrix()), world, body));
      const got = await side('fb');
      assert.deepEqual(got.quat, viaJson(Array.from(want.asQuat())), `${pair} at ${angles}: quaternion`);
      assert.deepEqual(got.matrix, viaJson(Array.from(want.asMatrix())), `${pair}: matrix`);
      if (world === body && angles.every((a) => a === 0)) {
        assert.ok(want.angleTo(Rotation.identity()) < 1e-15, `${pair}: facing north, level is the identity`);
      }
    }
    await page.click('#tabs button[data-mode="euler"]');
  }
  await page.click('#tabs button[data-mode="frames"]');
  await page.selectOption('#frame-b', 'ENU/FLU');
  await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
  const s = await canvasStats();
  // two aircraft and their axes on the grid: fewer lit pixels than the Euler tab's rings
  assert.ok(s.lit / s.samples > 0.02 && s.colours > 50, `the frames view is drawn: ${JSON.stringify(s)}`);
  await page.screenshot({ path: join(ARTIFACTS, 'frames.png') });
  await page.click('#tabs button[data-mode="euler"]');
});

/** Non-background pixels and distinct colours of a 2D canvas of the page. */
async function canvas2dStats(id) {
  return page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const bg = [d[0], d[1], d[2]];
    let lit = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4 * 5) {
      if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 24) lit++;
      colours.add((d[i] >> 3) << 10 | (d[i + 1] >> 3) << 5 | (d[i + 2] >> 3));
    }
    return { lit, samples: d.length / (4 * 5), colours: colours.size, width: c.width, height: c.height, visible: c.offsetParent !== null };
  }, id);
}

const rateData = async () => JSON.parse(await page.$eval('#rate-plot', (el) => el.dataset.exact));
const driftData = async () => JSON.parse(await page.$eval('#drift-readout', (el) => el.dataset.exact));

test('time tab: both plots are drawn on 2D canvases in place of the 3D view', async () => {
  await page.click('#tabs button[data-mode="time"]');
  assert.equal(await page.isVisible('#time-plots'), true);
  assert.equal(await page.isVisible('#view'), false, 'the 3D view makes room for the plots');
  for (const id of ['rate-plot', 'drift-plot']) {
    const s = await canvas2dStats(id);
    assert.ok(s.visible && s.width > 300 && s.height > 150, `${id}: ${JSON.stringify(s)}`);
    // axes, grid, labels and the curves: a few per cent of the pixels, in several colours
    assert.ok(s.lit / s.samples > 0.02 && s.colours > 8, `${id} is drawn: ${JSON.stringify(s)}`);
  }
  await page.screenshot({ path: join(ARTIFACTS, 'time.png') });
});

test('time tab: piecewise slerp\'s plotted |ω| is the package\'s log(qᵢ⁻¹qᵢ₊₁)/hᵢ, jumping at every key', async () => {
  await page.click('#tabs button[data-mode="time"]');
  await page.click('#btn-time-random');
  const { times, keys, curves } = await rateData();
  const rots = keys.map((q) => Rotation.fromQuat(q));
  const n = times.length;
  assert.equal(n, 5);
  const rates = [];
  for (let i = 0; i + 1 < n; i++) {
    const v = rots[i].inv().mul(rots[i + 1]).asRotvec();
    rates.push(v.map((c) => c / (times[i + 1] - times[i])));
  }
  const { t, w } = curves.slerp;
  // every plotted sample of segment i is |rᵢ|/hᵢ: inside, the package's Rotation.angularVelocity;
  // at the ends, the one-sided differences of its slerp
  const per = t.length / (n - 1) - 1;
  for (let i = 0; i + 1 < n; i++) {
    const want = Math.hypot(...rates[i]);
    for (let j = 0; j <= per; j++) {
      const got = w[i * (per + 1) + j];
      assert.ok(Math.abs(got - want) < 1e-9 * want, `segment ${i}, sample ${j}: ${got} vs ${want}`);
    }
  }
  // ω jumps at each inner key by exactly the difference of the neighbouring segments' rates
  for (let k = 1; k + 1 < n; k++) {
    const want = Math.hypot(...rates[k].map((c, j) => c - rates[k - 1][j]));
    assert.ok(Math.abs(curves.slerp.jumps[k - 1] - want) < 1e-8 * want, `key ${k}: jump ${curves.slerp.jumps[k - 1]} vs ${want}`);
    assert.ok(want > 0.1, `random keys make a visible jump at key ${k}: ${want}`);
  }
});

test('time tab: the C² spline\'s |ω| is continuous at the keys with no kink, squad\'s kinks and slerp\'s jumps', async () => {
  await page.click('#tabs button[data-mode="time"]');
  for (let round = 0; round < 3; round++) {
    await page.click('#btn-time-random');
    const { curves } = await rateData();
    const slerpJump = Math.max(...curves.slerp.jumps);
    const squadKink = Math.max(...curves.squad.kinks);
    // measured the same way for each curve (one-sided differences): the estimator's own error is
    // ~1e-7 rad/s for ω and up to ~2e-4 rad/s² for the slope of |ω| (on these keys)
    assert.ok(slerpJump > 0.1, `slerp jumps: ${slerpJump}`);
    for (const j of [...curves.squad.jumps, ...curves.c2.jumps]) assert.ok(j < 1e-5, `squad and C² keep ω continuous: ${j}`);
    assert.ok(squadKink > 0.1, `squad's |ω| has visible kinks: ${curves.squad.kinks}`);
    for (const k of curves.c2.kinks) assert.ok(k < 2e-3, `the C² spline's |ω| has no kink: ${curves.c2.kinks}`);
    // and its plotted |ω| at the keys: left and right limits agree
    const n = curves.c2.t.length;
    for (let i = 1; i + 1 < n; i++) {
      if (curves.c2.t[i] === curves.c2.t[i + 1]) {
        assert.ok(Math.abs(curves.c2.w[i] - curves.c2.w[i + 1]) < 1e-5, `C² |ω| at t = ${curves.c2.t[i]}`);
      }
    }
  }
});

test('time tab: key times are editable; times out of order are the package\'s RangeError, shown', async () => {
  await page.click('#tabs button[data-mode="time"]');
  const setTime = (i, v) => page.evaluate(([i, v]) => {
    const box = document.querySelectorAll('#time-keys input')[i];
    box.value = String(v);
    box.dispatchEvent(new Event('change', { bubbles: true }));
  }, [i, v]);
  const before = await rateData();
  await setTime(2, before.times[1]); // K3 at K2's time
  assert.equal(await page.isVisible('#time-keys-error'), true);
  assert.match(await page.textContent('#time-keys-error'), /^RangeError: new SquadSpline: .*strictly increasing/);
  await setTime(2, (before.times[1] + before.times[3]) / 2);
  assert.equal(await page.isVisible('#time-keys-error'), false);
  const after = await rateData();
  assert.equal(after.times[2], (before.times[1] + before.times[3]) / 2);
  assert.equal(after.curves.slerp.t.at(-1), after.times.at(-1), 'the plot spans the new times');
  // the slerp rate of the two segments around the moved key follows from the new times
  const [k1, k2] = [Rotation.fromQuat(after.keys[1]), Rotation.fromQuat(after.keys[2])];
  const per = after.curves.slerp.t.length / (after.times.length - 1);
  const want = Math.hypot(...k1.inv().mul(k2).asRotvec()) / (after.times[2] - after.times[1]);
  assert.ok(Math.abs(after.curves.slerp.w[per + 1] - want) < 1e-9 * want);
});

test('time tab: "Keys of the Interpolation tab" plots the Interpolation tab\'s keyframes', async () => {
  await page.click('#tabs button[data-mode="time"]');
  await page.click('#btn-time-from-interp');
  const { times, keys, curves } = await rateData();
  // the example keyframes (ZYX degrees), unless a test before added its own
  const want = [[0, 0, 0], [100, 35, 20], [170, -25, 120], [-100, 40, -60]].map((a) => Rotation.fromEuler('ZYX', a, { degrees: true }).asQuat());
  assert.deepEqual(keys, viaJson(want));
  assert.equal(times.length, 4);
  for (let i = 1; i < times.length; i++) assert.ok(times[i] > times[i - 1]);
  assert.equal(curves.c2.jumps.length, 2);
  await page.click('#btn-time-random');
});

test('the coning motion\'s closed-form rate and delta angles are those of its closed-form attitude', () => {
  const motion = coningMotion({ beta: 0.35, cone: 2 * Math.PI * 0.7, spin: 2 * Math.PI * 1.9 });
  for (const t of [0, 0.123, 1.7, 9.99]) {
    const fd = rateByDifferences((s) => motion.attitude(s), t, 1e-4);
    const rate = motion.rate(t);
    fd.forEach((c, i) => assert.ok(Math.abs(c - rate[i]) < 1e-6, `ω(${t}): ${fd} vs ${rate}`));
    // ∫ω over a step by Simpson's rule on 64 panels
    const [t0, t1] = [t, t + 0.02];
    const m = 64;
    const simpson = [0, 1, 2].map((i) => {
      let sum = 0;
      for (let j = 0; j <= m; j++) sum += (j === 0 || j === m ? 1 : j % 2 ? 4 : 2) * motion.rate(t0 + ((t1 - t0) * j) / m)[i];
      return (sum * (t1 - t0)) / (3 * m);
    });
    const delta = motion.delta(t0, t1);
    delta.forEach((c, i) => assert.ok(Math.abs(c - simpson[i]) < 1e-13, `Δθ on [${t0}, ${t1}]: ${delta} vs ${simpson}`));
  }
});

test('time tab: live, the first-order update\'s error grows far above the exact step\'s', async () => {
  await page.click('#tabs button[data-mode="time"]');
  await setSlider('gyro-speed', 20);
  await page.click('#btn-gyro-reset');
  const at = async (seconds) => {
    await page.waitForFunction((s) => JSON.parse(document.getElementById('drift-readout').dataset.exact).time >= s, seconds, { timeout: 20000 });
    return driftData();
  };
  const a = await at(5);
  await at(20);
  await page.click('#btn-gyro-play'); // pause: read-outs and numbers from one moment
  assert.equal((await page.textContent('#btn-gyro-play')).trim(), 'Play');
  const b = await driftData();
  const e = (x) => x.errors;
  // drift: the first-order error keeps growing (about linearly: ~0.016 rad/s here)
  assert.ok(e(b).firstOrder > 2.5 * e(a).firstOrder, `first order at ${a.time} s: ${e(a).firstOrder}, at ${b.time} s: ${e(b).firstOrder}`);
  assert.ok(e(b).firstOrder > 0.1, `first order after ${b.time} s: ${e(b).firstOrder}`);
  // the exact step (same samples, zero-order hold) stays an order of magnitude below, and so do the
  // second-order and coning-corrected steps; coning correction is the best of them
  assert.ok(e(b).firstOrder > 10 * b.worst.exact, `first order ${e(b).firstOrder} vs the exact step's worst ${b.worst.exact}`);
  assert.ok(b.worst.secondOrder < b.worst.exact && b.worst.coning < b.worst.secondOrder / 10, JSON.stringify(b.worst));
  // the numbers shown are those of the same recording integrated in Node in one chunk (the page
  // integrates it in chunks, one per animation frame), to rounding: Node's and Chromium's Math.sin
  // may differ in the last bit, and each chunk boundary rounds once
  const run = gyroRun(coningMotion(b), b.hz);
  run.advance(b.steps);
  for (const [id, want] of Object.entries(run.errors())) {
    assert.ok(Math.abs(b.errors[id] - want) < 1e-9 * want, `${id} after ${b.steps} steps: page ${b.errors[id]}, Node ${want}`);
  }
  assert.equal((await page.textContent('#drift-readout tr[data-method="firstOrder"] .now')).trim(), b.errors.firstOrder.toExponential(2));
  await page.screenshot({ path: join(ARTIFACTS, 'time-drift.png') });
  await page.click('#btn-gyro-play');
  await page.click('#tabs button[data-mode="euler"]');
});

test('no console errors, page errors or failed requests during the whole session', () => {
  assert.deepEqual(problems, []);
});
