// Facts about the module: its version, its SIMD build, its memory.
import * as raw from '#glue';
import { wasmMemory } from './memory.js';

/** The package version (the same as the Rust crate's). */
export function version(): string {
  return raw.version();
}

/** True if the WebAssembly module was built with SIMD (`+simd128`), as the package is. */
export function simd(): boolean {
  return raw.simd128();
}

/** The bytes of wasm memory in use by the module (it grows for large batches, never per rotation). */
export function wasmMemoryBytes(): number {
  return wasmMemory().buffer.byteLength;
}
