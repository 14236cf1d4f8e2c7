// Benchmark (not a test): bench.mjs's rows in headless browsers, one markdown table per engine
// (the engines of ../test/engines.mjs: Chromium and Firefox ESR), on a page served from
// localhost that imports the package's browser entry and bench.mjs itself (the rows are not
// copied here). The page is cross-origin isolated (COOP and COEP headers), as a page that wants
// a fine `performance.now()` would be: 5 µs steps in Chromium, 20 µs in Firefox, against samples
// of at least 8 ms.
//
//   bash scripts/wasm.sh bench-browsers      (builds the package first)
//   node crates/rot-wasm/js/bench/browsers.mjs [--n 100000]
//
// ROT_BENCH_PKG and ROT_BENCH_ROWS as in bench.mjs; ROT_ENGINES=firefox (a comma-separated list)
// picks the engines.
import { existsSync, readFileSync, statSync } from 'node:fs';
import { createServer } from 'node:http';
import { cpus } from 'node:os';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { ENGINES, launch } from '../test/engines.mjs';
import { printTables } from './table.mjs';

const js = fileURLToPath(new URL('..', import.meta.url));
const pkgDir = resolve(process.env.ROT_BENCH_PKG ?? join(js, '../pkg'));
const args = process.argv.slice(2);
const N = Number(args[args.indexOf('--n') + 1] || 100000) || 100000;
const only = process.env.ROT_BENCH_ROWS ? process.env.ROT_BENCH_ROWS.split(',') : null;
const engines = process.env.ROT_ENGINES ? process.env.ROT_ENGINES.split(',') : ENGINES;

// The page: an import map for the bare specifiers bench.mjs imports, then the package and the rows.
const page = `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><link rel="icon" href="data:,"><title>rot-wasm benchmark</title>
<script type="importmap">
${JSON.stringify({ imports: { 'gl-matrix': '/js/node_modules/gl-matrix/esm/index.js', three: '/js/node_modules/three/build/three.module.js' } })}
</script>
</head>
<body>
<pre id="out">running…</pre>
<script type="module">
  try {
    const rot = await import('/pkg/dist/web.js');
    globalThis.rotBench = { rot, N: ${N}, only: ${JSON.stringify(only)} };
    const { result } = await import('/js/bench/bench.mjs');
    window.bench = { result, isolated: globalThis.crossOriginIsolated, simd: rot.simd() };
  } catch (e) {
    window.bench = { error: String(e && e.stack ? e.stack : e) };
  }
  document.getElementById('out').textContent = 'done';
</script>
</body>
</html>
`;

const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json' };
const roots = { js, pkg: pkgDir };
const server = createServer((req, res) => {
  const headers = { 'cross-origin-opener-policy': 'same-origin', 'cross-origin-embedder-policy': 'require-corp' };
  const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  if (path === '/' || path === '/bench.html') {
    res.writeHead(200, { ...headers, 'content-type': 'text/html' }).end(page);
    return;
  }
  const [, top, ...rest] = path.split('/');
  const root = roots[top];
  const file = root && join(root, normalize(rest.join('/')).replace(/^(\.\.[/\\])+/, ''));
  if (!file || !file.startsWith(root) || !existsSync(file) || !statSync(file).isFile()) {
    res.writeHead(404, headers).end();
    return;
  }
  res.writeHead(200, { ...headers, 'content-type': types[extname(file)] ?? 'application/octet-stream' }).end(readFileSync(file));
});
await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
const url = `http://127.0.0.1:${server.address().port}/bench.html`;

const cpu = cpus()[0]?.model ?? 'unknown CPU';
let failed = false;
try {
  for (const engine of engines) {
    const browser = await launch(engine);
    try {
      console.error(`[bench] ${browser.label}: running (about a minute and a half)`);
      const p = await browser.open(url);
      await p.waitFor(() => window.bench !== undefined, 30 * 60 * 1000);
      const got = await p.evaluate(() => window.bench);
      await p.close();
      if (got.error) throw new Error(`${browser.label}: ${got.error}`);
      if (p.problems.length) throw new Error(`${browser.label}: ${p.problems.join('\n')}`);
      const notes = [got.simd ? 'wasm SIMD' : 'no wasm SIMD', got.isolated ? 'cross-origin isolated' : 'not cross-origin isolated'];
      console.log(`\n${browser.label} (headless, ${notes.join(', ')}) on ${cpu}\n`);
      printTables(got.result, { engine: browser.label });
    } finally {
      await browser.close();
    }
  }
} catch (e) {
  failed = true;
  console.error(e.stack ?? e);
} finally {
  server.close();
}
process.exit(failed ? 1 : 0);
