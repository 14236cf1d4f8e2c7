// A Vite app that uses the package by name (bundled by `vite build`, no plugin, no init()).
import * as rot from 'rot-wasm';
import { report } from '../report.js';

report(rot, 'vite');
