// The benchmark's tables (bench.mjs's rows), as markdown or console.table.
import { PASSES, SAMPLE_MS, WARM_MS } from './timing.mjs';

const f = (x) => (x === undefined ? '—' : x.toFixed(1));

/**
 * Prints `{ rows, objects, N }` (bench.mjs's `result`) headed by `engine` (say, "Node v20.19.0"
 * or "Firefox 153.9.0"): markdown tables, or console.table when `markdown` is false.
 */
export function printTables({ rows, objects, N }, { engine, markdown = true, log = console.log }) {
  if (markdown) {
    log(`${engine}, N = ${N}, ns per element (median of ${PASSES} passes of samples ≥ ${SAMPLE_MS} ms after ${WARM_MS} ms of warm-up each, a row's implementations timed in turn), ratio = faster rival / rot-wasm:\n`);
    log('| batch, f32 (Float32Array in and out; WasmArray: data in wasm memory) | rot-wasm | gl-matrix 3.4.4 | three.js 0.187 | ratio |');
    log('|---|---:|---:|---:|---:|');
    for (const r of rows) log(`| ${r.name} | ${f(r.rot)} | ${f(r.gl)} | ${f(r.three)} | **${r.ratio.toFixed(1)}×** |`);
    log('\n| object API, ns per call | rot-wasm | gl-matrix 3.4.4 | rot-wasm / gl-matrix |');
    log('|---|---:|---:|---:|');
    for (const o of objects) log(`| \`${o.name}\` vs \`${o.glName}\` | ${f(o.rot)} | ${f(o.gl)} | ${(o.rot / o.gl).toFixed(1)}× |`);
  } else {
    log(`${engine}, N = ${N}, ns/element (median of ${PASSES})`);
    console.table(rows.map((r) => ({ ...r, rot: +f(r.rot), gl: r.gl && +f(r.gl), three: r.three && +f(r.three), ratio: +r.ratio.toFixed(2) })));
    console.table(objects.map((o) => ({ name: o.name, rot: +f(o.rot), gl: +f(o.gl), 'rot/gl': +(o.rot / o.gl).toFixed(2) })));
  }
}
