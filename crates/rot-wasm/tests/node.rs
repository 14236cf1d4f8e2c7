//! rot-wasm's exports in a real wasm engine: Node (wasm-bindgen-test-runner). The cases are in
//! `cases/mod.rs`, shared with `browser.rs` (headless Chromium).
#![cfg(target_arch = "wasm32")]

mod cases;
