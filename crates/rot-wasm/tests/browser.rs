//! rot-wasm's exports in a real wasm engine: headless Chromium (wasm-bindgen-test-runner with
//! chromedriver). The cases are in `cases/mod.rs`, shared with `node.rs` (Node).
#![cfg(target_arch = "wasm32")]

wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

mod cases;
