// The demo page's Time and Estimation tabs in headless Firefox ESR, which has no WebGL here: their
// plots are plain 2D canvases, so they must work there as in Chromium. Driven through the rot-wasm package's
// engine helper (selenium-webdriver and geckodriver, installed by scripts/setup.sh).
//
//   node --test demo/test/          (scripts/test.sh runs it; a screenshot goes to demo/test-artifacts/)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch } from '../../crates/rot-wasm/js/test/engines.mjs';
import { startServer } from '../serve.mjs';
import { estimationRun } from '../src/estimation.js';

const HERE = dirname(fileURLToPath(import.meta.url));
const ARTIFACTS = join(HERE, '..', 'test-artifacts');

let server;
let browser;
let page;

before(async () => {
  mkdirSync(ARTIFACTS, { recursive: true });
  let url;
  ({ server, url } = await startServer({ port: 0, quiet: true }));
  browser = await launch('firefox');
  page = await browser.open(url);
  await page.waitFor(() => document.body.dataset.ready === 'true', 20000);
});

after(async () => {
  await page?.close();
  await browser?.close();
  server?.close();
});

test('Firefox: the page loads without WebGL and says so', async () => {
  const got = await page.evaluate(() => ({ webgl: document.body.dataset.webgl, status: document.getElementById('status').textContent }));
  assert.equal(got.webgl, 'false', `${browser.label} has no WebGL here (the premise of this file)`);
  assert.match(got.status, /ready/);
});

test('Firefox: the Time tab draws both plots on 2D canvases', async () => {
  await page.evaluate(() => { document.querySelector('#tabs button[data-mode="time"]').click(); return true; });
  const got = await page.evaluate(() => {
    const lit = (id) => {
      const c = document.getElementById(id);
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 20) if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24) n++;
      return { lit: n / (d.length / 20), width: c.width, height: c.height };
    };
    return { shown: !document.getElementById('time-plots').hidden, rate: lit('rate-plot'), drift: lit('drift-plot') };
  });
  assert.equal(got.shown, true);
  for (const id of ['rate', 'drift']) {
    assert.ok(got[id].width > 300 && got[id].height > 150 && got[id].lit > 0.02, `${id} plot: ${JSON.stringify(got[id])}`);
  }
});

test('Firefox: the C² spline\'s |ω| is continuous at the keys, slerp\'s jumps', async () => {
  const { curves } = await page.evaluate(() => JSON.parse(document.getElementById('rate-plot').dataset.exact));
  assert.ok(Math.max(...curves.slerp.jumps) > 0.1, `slerp: ${curves.slerp.jumps}`);
  for (const j of curves.c2.jumps) assert.ok(j < 1e-5, `C²: ${curves.c2.jumps}`);
  for (const k of curves.c2.kinks) assert.ok(k < 2e-3, `C² kinks: ${curves.c2.kinks}`);
  assert.ok(Math.max(...curves.squad.kinks) > 0.1, `squad kinks: ${curves.squad.kinks}`);
});

test('Firefox: the live drift run puts the first-order error far above the exact step\'s', async () => {
  await page.evaluate(() => {
    const speed = document.getElementById('gyro-speed');
    speed.value = '20';
    speed.dispatchEvent(new Event('input', { bubbles: true }));
    document.getElementById('btn-gyro-reset').click();
    return true;
  });
  await page.waitFor(() => JSON.parse(document.getElementById('drift-readout').dataset.exact).time >= 10, 30000);
  const d = await page.evaluate(() => JSON.parse(document.getElementById('drift-readout').dataset.exact));
  assert.ok(d.errors.firstOrder > 5 * d.worst.exact, `after ${d.time} s: first order ${d.errors.firstOrder}, exact step's worst ${d.worst.exact}`);
  assert.ok(d.worst.coning < d.worst.secondOrder / 10, JSON.stringify(d.worst));
  await page.screenshot(join(ARTIFACTS, 'firefox-time.png'));
});

test('Firefox: the Estimation tab draws its plots without WebGL, and both filters converge', async () => {
  await page.evaluate(() => { document.querySelector('#tabs button[data-mode="estimation"]').click(); return true; });
  await page.waitFor(() => document.getElementById('est-readout').dataset.stats !== undefined, 30000);
  const got = await page.evaluate(() => {
    const lit = (id) => {
      const c = document.getElementById(id);
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 20) if (Math.abs(d[i] - d[0]) + Math.abs(d[i + 1] - d[1]) + Math.abs(d[i + 2] - d[2]) > 24) n++;
      return { lit: n / (d.length / 20), width: c.width, height: c.height };
    };
    return {
      shown: !document.getElementById('est-plots').hidden,
      note: !document.getElementById('est-no-webgl').hidden,
      error: lit('est-error-plot'),
      bias: lit('est-bias-plot'),
      stats: JSON.parse(document.getElementById('est-readout').dataset.stats),
    };
  });
  assert.equal(got.shown, true);
  assert.equal(got.note, true, 'the panel says the 3D replay needs WebGL');
  for (const id of ['error', 'bias']) {
    assert.ok(got[id].width > 300 && got[id].height > 100 && got[id].lit > 0.02, `${id} plot: ${JSON.stringify(got[id])}`);
  }
  // the settings' numbers as Node computes them (the Chromium test compares every field)
  const want = estimationRun(got.stats.params.recording, got.stats.params.filters).stats;
  for (const id of ['madgwick', 'mahony']) {
    const [g, w] = [got.stats.stats[id].error, want[id].error];
    assert.equal(g.settle, w.settle, `${id} settles`);
    assert.ok(Math.abs(g.rms - w.rms) <= 1e-9 * w.rms, `${id}: RMS ${g.rms} in Firefox, ${w.rms} in Node`);
    assert.ok(g.settle !== null && g.rms < 3 * Math.PI / 180, `${id}: ${JSON.stringify(g)}`);
  }
  await page.screenshot(join(ARTIFACTS, 'firefox-estimation.png'));
});

test('Firefox: no page errors or console errors', () => {
  assert.deepEqual(page.problems, []);
});
