//! rot-wasm's exports in real browser engines: headless Chromium and headless Firefox ESR
//! (wasm-bindgen-test-runner with chromedriver, or geckodriver when `$GECKODRIVER` names it;
//! `scripts/wasm.sh test` runs both). The cases are in `cases/mod.rs`, shared with `node.rs`
//! (Node).
#![cfg(target_arch = "wasm32")]

wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

mod cases;
