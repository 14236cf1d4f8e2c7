// The browser / bundler entry (ES module `dist/web.js`, top-level await inside).
import './init-web.js';
export * from './index.js';
