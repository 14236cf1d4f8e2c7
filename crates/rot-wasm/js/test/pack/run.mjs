// The package as users get it: `npm pack` → install the tarball into a fresh temp project →
// smoke tests there (ESM import, CommonJS require), `tsc --noEmit --strict` on usage files, a
// plain `<script type="module">` page and a Vite build, both loaded in each engine of
// ../engines.mjs: headless Chromium and headless Firefox ESR (Debian's browsers; no download).
// ROT_ENGINES=firefox (a comma-separated list) runs the page checks in those engines only.
//
//   node crates/rot-wasm/js/test/pack/run.mjs     (after the package is built into ../../pkg)
//
// Prints one line per check and "N passed, 0 failed" at the end; exits non-zero on failure.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { dirname, extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ENGINES, launch } from '../engines.mjs';
import { fromMeasurements, overTime } from './report.js';

const here = dirname(fileURLToPath(import.meta.url));
const js = join(here, '../..');
const pkgDir = join(js, '../pkg');
const bin = join(js, 'node_modules/.bin');
const tmp = mkdtempSync(join(tmpdir(), 'rot-wasm-pack-'));
let passed = 0;
let failed = 0;

async function check(name, fn) {
  const t0 = Date.now();
  try {
    await fn();
    passed++;
    console.log(`ok   ${name} (${Date.now() - t0} ms)`);
  } catch (e) {
    failed++;
    console.log(`FAIL ${name}\n${e.stack ?? e}`);
  }
}

function run(cmd, args, opts = {}) {
  try {
    return execFileSync(cmd, args, { cwd: tmp, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'], ...opts });
  } catch (e) {
    throw new Error(`${cmd} ${args.join(' ')} failed:\n${e.stdout ?? ''}${e.stderr ?? ''}`);
  }
}

let tarball;
await check('npm pack gives a tarball with the package files', () => {
  const info = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', tmp], { cwd: pkgDir }))[0];
  tarball = join(tmp, info.filename);
  const files = info.files.map((f) => f.path).sort();
  assert.deepEqual(files, [
    'LICENSE-APACHE',
    'LICENSE-MIT',
    'README.md',
    'dist/index.d.cts',
    'dist/index.d.ts',
    'dist/rot-wasm.cjs',
    'dist/rot-wasm.mjs',
    'dist/rot_wasm_bg.wasm',
    'dist/web.js',
    'package.json',
  ]);
  console.log(`     ${info.filename}: ${info.size} bytes packed, ${info.unpackedSize} unpacked`);
});

await check('the tarball installs into a fresh folder (no registry needed)', () => {
  writeFileSync(join(tmp, 'package.json'), JSON.stringify({ name: 'rot-wasm-smoke', private: true, type: 'module' }, null, 2));
  run('npm', ['install', '--offline', '--no-audit', '--no-fund', '--loglevel=error', tarball]);
  const installed = JSON.parse(readFileSync(join(tmp, 'node_modules/rot-wasm/package.json'), 'utf8'));
  assert.equal(installed.name, 'rot-wasm');
  for (const f of ['smoke.mjs', 'smoke.cjs', 'usage.mts', 'usage.cts', 'report.js']) cpSync(join(here, f), join(tmp, f));
  cpSync(join(here, 'page/index.html'), join(tmp, 'index.html'));
  cpSync(join(here, 'vite'), join(tmp, 'vite'), { recursive: true });
});

await check('Node 20: import works with no flags and no init', () => {
  process.stdout.write(`     ${run('node', ['smoke.mjs'])}`);
});

await check('Node 20: require works with no flags and no init', () => {
  process.stdout.write(`     ${run('node', ['smoke.cjs'])}`);
});

await check('tsc --noEmit --strict accepts the usage files and rejects the misuse in them', () => {
  run(join(bin, 'tsc'), ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext', '--target', 'es2022', '--lib', 'es2022', 'usage.mts', 'usage.cts']);
});

await check('vite build bundles a page that imports the package by name', () => {
  run('node', [join(js, 'node_modules/vite/bin/vite.js'), 'build', 'vite', '--outDir', '../vite-dist', '--base', './', '--logLevel', 'warn', '--emptyOutDir']);
  assert.ok(existsSync(join(tmp, 'vite-dist/index.html')));
});

// A static server on localhost for the pages (application/wasm for streaming compilation).
const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm' };
const server = createServer((req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
  const file = join(tmp, path.endsWith('/') ? `${path}index.html` : path);
  if (!file.startsWith(tmp) || !existsSync(file)) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const base = `http://127.0.0.1:${server.address().port}`;

const installed = await import(join(tmp, 'node_modules/rot-wasm/dist/rot-wasm.mjs'));
const { Rotation, RigidTransform, applyTransforms, quatsFromEuler } = installed;
const r = Rotation.fromEuler('ZYX', [30, 45, 60], { degrees: true });
const expected = {
  quat: r.asQuat(),
  euler: r.asEuler('ZYX', { degrees: true }),
  batch: Array.from(quatsFromEuler('zyx', new Float32Array([0.1, 0.2, 0.3]))),
  pose: RigidTransform.fromComponents([1, 2, 3], r).mul(RigidTransform.fromExpCoords([0.1, 0.2, 0.3, 4, 5, 6])).asMatrix(),
  poseBatch: Array.from(applyTransforms(new Float32Array([1, 2, 3, 0, 0, 0.6, 0.8]), new Float32Array([1, 0, 0, 0, 1, 0]))),
  time: overTime(installed),
  estimation: fromMeasurements(installed),
};

const engines = process.env.ROT_ENGINES ? process.env.ROT_ENGINES.split(',') : ENGINES;
try {
  for (const engine of engines) {
    let browser;
    await check(`headless ${engine} starts`, async () => {
      browser = await launch(engine);
      console.log(`     ${browser.label}`);
    });
    if (!browser) continue;
    try {
      for (const [name, url] of [
        ['plain <script type="module"> page', `${base}/index.html`],
        ['Vite-built page', `${base}/vite-dist/index.html`],
      ]) {
        await check(`${browser.label} runs the ${name}: same numbers as Node, errors as RangeError`, async () => {
          const page = await browser.open(url);
          await page.waitFor(() => window.result !== undefined, 15000);
          const got = await page.evaluate(() => window.result);
          await page.screenshot(join(tmp, `${got.page}-${engine}.png`));
          await page.close();
          assert.deepEqual(page.problems, []);
          assert.equal(got.simd, true);
          assert.deepEqual(got.quat, expected.quat);
          assert.deepEqual(got.euler, expected.euler);
          assert.deepEqual(got.batch, expected.batch);
          assert.deepEqual(got.pose, expected.pose);
          assert.deepEqual(got.poseBatch, expected.poseBatch);
          assert.deepEqual(got.time, expected.time);
          assert.deepEqual(got.estimation, expected.estimation);
          assert.match(got.error, /^RangeError: Rotation\.fromQuat: q = \[0, 0, 0, 0\]: input has zero length/);
        });
      }
    } finally {
      await browser.close();
    }
  }
} finally {
  server.close();
}

if (failed === 0 && !process.env.ROT_WASM_KEEP) rmSync(tmp, { recursive: true, force: true });
else console.log(`     kept ${tmp}`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
