// Browser entry, first import: fetches and instantiates the wasm module beside this file with
// top-level await, so importers get a ready module and never call init(). Bundlers (Vite,
// webpack, Rollup) see `new URL('./rot_wasm_bg.wasm', import.meta.url)` and emit the file.
import init from '#glue';

await init({ module_or_path: new URL('./rot_wasm_bg.wasm', import.meta.url) });
