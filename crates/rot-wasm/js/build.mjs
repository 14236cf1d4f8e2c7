// Builds the npm package `rot-wasm` into crates/rot-wasm/pkg/ from the .wasm that cargo built.
//
//   node crates/rot-wasm/js/build.mjs path/to/rot_wasm.wasm
//
// Steps: wasm-bindgen (CLI 0.2.130, `--target web` glue) → wasm-opt -O3 (npm binaryen 132; the
// result is cached by input hash, since it takes seconds) → the error message templates
// (examples/messages.rs, on the host) → tsc (declarations, strict) →
// esbuild (Node CommonJS bundle, its ESM re-export, browser ESM bundle) → package.json, README,
// the two licence texts of the repository root.
// scripts/wasm.sh calls this after `cargo build --profile wasm` with +simd128.
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import * as esbuild from 'esbuild';

const here = dirname(fileURLToPath(import.meta.url));
const crate = resolve(here, '..');
const root = resolve(crate, '../..');
const work = join(root, 'target/rot-wasm-js');
const glue = join(work, 'glue');
const pkg = join(crate, 'pkg');
const dist = join(pkg, 'dist');
const bin = join(here, 'node_modules/.bin');

const input = process.argv[2];
if (!input || !existsSync(input)) {
  console.error('usage: node build.mjs path/to/rot_wasm.wasm (built by cargo for wasm32-unknown-unknown)');
  process.exit(2);
}

function run(cmd, args, opts = {}) {
  execFileSync(cmd, args, { stdio: 'inherit', ...opts });
}

// 1. wasm-bindgen: the JS glue and the bindgen-processed .wasm.
rmSync(glue, { recursive: true, force: true });
mkdirSync(glue, { recursive: true });
run('wasm-bindgen', ['--target', 'web', '--out-dir', glue, input]);

// 2. wasm-opt from npm binaryen (never Debian's, which corrupts wasm-bindgen 0.2.130 output).
const bg = join(glue, 'rot_wasm_bg.wasm');
const bgBytes = readFileSync(bg);
const hash = createHash('sha256').update(bgBytes).digest('hex').slice(0, 16);
const cached = join(work, 'opt-cache', `${hash}.wasm`);
if (!existsSync(cached)) {
  mkdirSync(dirname(cached), { recursive: true });
  run(join(bin, 'wasm-opt'), ['-O3', '--enable-simd', '--enable-bulk-memory', '--enable-nontrapping-float-to-int',
    '--enable-sign-ext', '--enable-reference-types', '--enable-multivalue', bg, '-o', `${cached}.tmp`]);
  copyFileSync(`${cached}.tmp`, cached);
  rmSync(`${cached}.tmp`);
}

// 3. rot-core's error texts as templates (printed on the host from its Display), so the .wasm
// needs no float formatting.
const messages = execFileSync('cargo', ['run', '--quiet', '-p', 'rot-wasm', '--example', 'messages'], {
  cwd: root,
  encoding: 'utf8',
  stdio: ['ignore', 'pipe', 'inherit'],
  env: { ...process.env, CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS: '' },
});
JSON.parse(messages);
writeFileSync(join(work, 'messages.json'), messages);

// 4. Declarations (strict type check of the sources on the way), one file for the package:
// src/index.ts re-exports the public API from the modules of src/, and the declarations of the
// names it re-exports are put together in its order.
rmSync(join(work, 'types'), { recursive: true, force: true });
run(join(bin, 'tsc'), ['-p', join(here, 'tsconfig.json')]);
const dts = bundleDeclarations(join(work, 'types/crates/rot-wasm/js/src'));
if (/#glue|import\s/.test(dts)) {
  throw new Error('index.d.ts refers to the private glue module; keep raw types out of the public API');
}

// 5. Bundles.
rmSync(pkg, { recursive: true, force: true });
mkdirSync(dist, { recursive: true });
copyFileSync(cached, join(dist, 'rot_wasm_bg.wasm'));
const common = { bundle: true, tsconfig: join(here, 'tsconfig.json'), logLevel: 'warning', legalComments: 'none', charset: 'utf8' };
await esbuild.build({
  ...common,
  entryPoints: [join(here, 'src/node.ts')],
  outfile: join(dist, 'rot-wasm.cjs'),
  format: 'cjs',
  platform: 'node',
  target: 'node20',
  // The glue's browser-only default path mentions import.meta.url; Node never takes it.
  logOverride: { 'empty-import-meta': 'silent' },
});
await esbuild.build({
  ...common,
  entryPoints: [join(here, 'src/web.ts')],
  outfile: join(dist, 'web.js'),
  format: 'esm',
  platform: 'browser',
  target: 'es2022',
});
const names = Object.keys(createRequire(import.meta.url)(join(dist, 'rot-wasm.cjs'))).filter((k) => k !== 'default');
writeFileSync(
  join(dist, 'rot-wasm.mjs'),
  `// ES module entry for Node: re-exports the CommonJS bundle, so import and require share one instance.\n` +
    `import rot from './rot-wasm.cjs';\n\nexport const {\n${names.map((n) => `  ${n},`).join('\n')}\n} = rot;\n`,
);
writeFileSync(join(dist, 'index.d.ts'), dts);
writeFileSync(join(dist, 'index.d.cts'), dts);

// 6. package.json, README and licences.
const version = /\[workspace\.package\][^[]*?version\s*=\s*"([^"]+)"/s.exec(readFileSync(join(root, 'Cargo.toml'), 'utf8'))[1];
const manifest = {
  name: 'rot-wasm',
  version,
  description:
    '3D rotations for browsers and Node: quaternions, matrices, all 24 Euler conventions, axis-angle, rotation vectors, slerp/squad; exact (rot-core in WebAssembly with SIMD), typed, batch-fast.',
  license: 'MIT OR Apache-2.0',
  keywords: ['quaternion', 'rotation', 'euler', 'slerp', 'matrix', 'wasm', 'webassembly', '3d'],
  type: 'module',
  main: './dist/rot-wasm.cjs',
  module: './dist/web.js',
  types: './dist/index.d.ts',
  exports: {
    '.': {
      node: {
        import: { types: './dist/index.d.ts', default: './dist/rot-wasm.mjs' },
        require: { types: './dist/index.d.cts', default: './dist/rot-wasm.cjs' },
      },
      types: './dist/index.d.ts',
      default: './dist/web.js',
    },
    './web': { types: './dist/index.d.ts', default: './dist/web.js' },
    './rot_wasm_bg.wasm': './dist/rot_wasm_bg.wasm',
    './package.json': './package.json',
  },
  files: ['dist', 'README.md', 'LICENSE-MIT', 'LICENSE-APACHE'],
  engines: { node: '>=20' },
};
writeFileSync(join(pkg, 'package.json'), `${JSON.stringify(manifest, null, 2)}\n`);
copyFileSync(join(crate, 'README.md'), join(pkg, 'README.md'));
for (const f of ['LICENSE-MIT', 'LICENSE-APACHE']) copyFileSync(join(root, f), join(pkg, f));

const wasm = readFileSync(join(dist, 'rot_wasm_bg.wasm'));
const gz = gzipSync(wasm, { level: 9 }).length;
console.log(`[wasm] built ${pkg}: rot-wasm ${version}, .wasm ${wasm.length} bytes, ${gz} gzipped (gzip -9; budget 102400)`);
if (gz > 100 * 1024) {
  console.error(`[wasm] the .wasm is ${gz} bytes gzipped, over the 100 KB budget`);
  process.exit(1);
}

/**
 * The package's declaration file from tsc's, one per module of src/: the comment that opens
 * index.d.ts, then each name that it re-exports (`export { a, b } from './m.js'`), in its order,
 * declared as m.d.ts declares it.
 */
function bundleDeclarations(dir) {
  const index = readFileSync(join(dir, 'index.d.ts'), 'utf8');
  const body = index.search(/^export /m);
  const reexport = /^export (?:type )?\{([^}]*)\} from '\.\/([\w-]+)\.js';\n/gm;
  const rest = index.slice(body).replace(reexport, '');
  if (body < 0 || rest.trim() !== '') {
    throw new Error(`src/index.ts must only re-export names from the modules beside it, found: ${rest.trim()}`);
  }
  let out = index.slice(0, body);
  const modules = new Map();
  for (const [, names, from] of index.matchAll(reexport)) {
    if (!modules.has(from)) modules.set(from, declarations(readFileSync(join(dir, `${from}.d.ts`), 'utf8')));
    for (const name of names.split(',').map((n) => n.trim()).filter(Boolean)) {
      const text = modules.get(from).get(name);
      if (text === undefined) throw new Error(`index.d.ts re-exports ${name}, which ${from}.d.ts does not declare`);
      out += text;
    }
  }
  return out;
}

/**
 * The exported top-level declarations of a .d.ts as tsc writes it, by name: each with the doc
 * comment before it and the lines of its body (the overloads of a function together).
 */
function declarations(text) {
  const found = new Map();
  let name;
  let comment = '';
  let inComment = false;
  for (const line of text.split('\n')) {
    if (inComment || line.startsWith('/**')) {
      comment = inComment ? comment + line + '\n' : line + '\n';
      inComment = !line.includes('*/');
      continue;
    }
    const declared = /^export (?:declare )?(?:abstract class|class|interface|type|function|const|let|enum) ([\w$]+)/.exec(line);
    if (declared) {
      name = declared[1];
      found.set(name, (found.get(name) ?? '') + comment + line + '\n');
    } else if (name !== undefined && /^[\s})\]]/.test(line) && line !== '') {
      found.set(name, found.get(name) + line + '\n');
    } else {
      name = undefined;
    }
    comment = '';
  }
  return found;
}
