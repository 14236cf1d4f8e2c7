#!/usr/bin/env bash
# rot-wasm, the npm package for browsers and Node (crates/rot-wasm): build, test, benchmark.
#
#   bash scripts/wasm.sh build   # the package into crates/rot-wasm/pkg (cargo +simd128, wasm-bindgen,
#                                # wasm-opt from npm binaryen, tsc, esbuild); fails if the .wasm > 100 KB gzipped
#   bash scripts/wasm.sh test    # build, then: clippy for wasm32 (and of crates/rot-wasm/kernels); wasm-bindgen tests in Node and in headless
#                                # Chromium and headless Firefox ESR; node --test against the package (scipy vectors, bad input,
#                                # memory); npm pack -> fresh folder -> import/require smoke, tsc --strict, plain page and
#                                # Vite build in headless Chromium and headless Firefox ESR
#   bash scripts/wasm.sh bench   # build, then the benchmark against gl-matrix and three.js (markdown table),
#                                # then bench/bounds.mjs: the copies a typed-array batch must make, timed alone,
#                                # and bench/kernels.mjs: the batch kernels alone (crates/rot-wasm/kernels)
#   bash scripts/wasm.sh bench-browsers  # build, then bench.mjs's rows in headless Chromium and headless Firefox ESR
#                                # (one markdown table per engine; not part of `test`)
#   bash scripts/wasm.sh size    # build, then where the .wasm's bytes go (scripts/wasm_size.py on the
#                                # same module kept with its names: code bytes per function and per crate/module)
#   bash scripts/wasm.sh pack    # build, then npm pack into target/rot-wasm-js (prints the tarball)
#
# Installs what it needs first (scripts/setup.sh, skipped when scripts/test.sh already ran it).
set -euo pipefail
cd "$(dirname "$0")/.."
[[ ${ROT_SETUP_DONE:-0} == 1 ]] || bash scripts/setup.sh

# Built with wasm SIMD, as the package ships; the tests run the same code.
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="-C target-feature=+simd128"
js=crates/rot-wasm/js

step() { printf '\n=== wasm: %s\n' "$*"; }

build() {
  step "build the package (crates/rot-wasm/pkg)"
  cargo build --quiet -p rot-wasm --target wasm32-unknown-unknown --profile wasm
  node "$js/build.mjs" target/wasm32-unknown-unknown/wasm/rot_wasm.wasm
}

# crates/rot-wasm/kernels: the batch kernels alone, for bench/kernels.mjs (not in the workspace).
kernels() {
  CARGO_TARGET_DIR=target/kernels cargo build --quiet --release --target wasm32-unknown-unknown \
    --manifest-path crates/rot-wasm/kernels/Cargo.toml
}

case "${1:-test}" in
  build)
    build
    ;;
  test)
    build
    step "clippy (wasm32, with the tests)"
    cargo clippy --quiet -p rot-wasm --no-deps --target wasm32-unknown-unknown --all-targets -- -D warnings
    CARGO_TARGET_DIR=target/kernels cargo clippy --quiet --no-deps --target wasm32-unknown-unknown \
      --manifest-path crates/rot-wasm/kernels/Cargo.toml -- -D warnings
    # wasm-bindgen-test-runner takes the driver named by $GECKODRIVER or $CHROMEDRIVER (Gecko first
    # when both are set), else the first one on PATH: each run names its own and unsets the other.
    step "wasm-bindgen tests: Node, then headless Chromium"
    env -u GECKODRIVER CHROMEDRIVER="$(command -v chromedriver)" \
      CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
      cargo test -p rot-wasm --target wasm32-unknown-unknown
    step "wasm-bindgen browser tests: headless Firefox ESR"
    env -u CHROMEDRIVER GECKODRIVER="$(command -v geckodriver)" \
      CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
      cargo test -p rot-wasm --target wasm32-unknown-unknown --test browser
    step "node --test against the built package"
    node --expose-gc --test "$js"/test/*.test.mjs
    step "npm pack -> fresh folder: import, require, tsc --strict, plain page and Vite build in Chromium and Firefox"
    node "$js/test/pack/run.mjs"
    ;;
  bench)
    build
    step "benchmark (Node $(node --version), N = 100000)"
    node "$js/bench/bench.mjs" --markdown
    step "what bounds the typed-array rows: the copies alone"
    node "$js/bench/bounds.mjs"
    step "what bounds the kernels: rot-core's batch kernels in a module of their own"
    kernels
    node "$js/bench/kernels.mjs" target/kernels/wasm32-unknown-unknown/release/rot_wasm_kernels.wasm
    ;;
  bench-browsers)
    build
    step "benchmark in headless browsers (N = 100000)"
    node "$js/bench/browsers.mjs"
    ;;
  size)
    build
    step "where the bytes go (wasm-bindgen --keep-debug, wasm-opt -O3 -g: the package's code, with names)"
    named=target/rot-wasm-js/named
    rm -rf "$named" && mkdir -p "$named"
    wasm-bindgen --keep-debug --target web --out-dir "$named" target/wasm32-unknown-unknown/wasm/rot_wasm.wasm
    "$js/node_modules/.bin/wasm-opt" -O3 -g --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int \
      --enable-sign-ext --enable-reference-types --enable-multivalue "$named/rot_wasm_bg.wasm" -o "$named/opt.wasm"
    python3 scripts/wasm_size.py "$named/opt.wasm" --top 30
    ;;
  pack)
    build
    mkdir -p target/rot-wasm-js
    (cd crates/rot-wasm/pkg && npm pack --silent --pack-destination ../../../target/rot-wasm-js) |
      sed 's|^|target/rot-wasm-js/|'
    ;;
  *)
    echo "usage: bash scripts/wasm.sh [build|test|bench|bench-browsers|size|pack]" >&2
    exit 2
    ;;
esac
