// The Node entry (CommonJS bundle `dist/rot-wasm.cjs`; `dist/rot-wasm.mjs` re-exports it for
// `import`, so both share one module instance).
import './init-node.js';
export * from './index.js';
