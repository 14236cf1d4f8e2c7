// Node entry, first import: compiles and instantiates the wasm module synchronously from the
// file beside the bundle, so `require('rot-wasm')` and `import ... from 'rot-wasm'` need no
// init call and no flags. Bundled as CommonJS, where `__dirname` and `require` exist.
import { initSync } from '#glue';

declare const __dirname: string;
declare function require(id: string): unknown;

const fs = require('node:fs') as { readFileSync(path: string): Uint8Array };
const path = require('node:path') as { join(...parts: string[]): string };

initSync({ module: fs.readFileSync(path.join(__dirname, 'rot_wasm_bg.wasm')) });
