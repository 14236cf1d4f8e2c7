#!/usr/bin/env bash
# Installs what rot's build and tests need on a fresh Debian machine of this kind, skipping
# whatever is already there at the right version. Safe to run again; a warm run takes seconds.
#
#   bash scripts/setup.sh
#
# Sourced by scripts/test.sh and scripts/run.sh, so nobody needs to call it by hand.
set -euo pipefail

log() { printf '[setup] %s\n' "$*"; }

# --- Rust: components and cross targets -------------------------------------------------------------
need_components=(rustfmt clippy)
installed_components=$(rustup component list --installed 2>/dev/null || true)
for c in "${need_components[@]}"; do
  if ! grep -q "^$c" <<<"$installed_components"; then
    log "rustup component add $c"
    rustup component add "$c"
  fi
done

# aarch64 and wasm32: the NEON and simd128 batch backends are compiled (and linted) for them.
need_targets=(thumbv6m-none-eabi thumbv7em-none-eabihf riscv32imac-unknown-none-elf
  aarch64-unknown-linux-gnu wasm32-unknown-unknown)
installed_targets=$(rustup target list --installed)
missing=()
for t in "${need_targets[@]}"; do
  grep -qx "$t" <<<"$installed_targets" || missing+=("$t")
done
if ((${#missing[@]})); then
  log "rustup target add ${missing[*]}"
  rustup target add "${missing[@]}"
fi

# --- QEMU for the Cortex-M firmware tests (Debian package) ---------------------------------------
if ! command -v qemu-system-arm >/dev/null 2>&1; then
  log "apt-get install qemu-system-arm"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends qemu-system-arm
fi

# --- WebAssembly package (crates/rot-wasm, scripts/wasm.sh) ----------------------------------------
# The wasm32 target; the wasm-bindgen CLI pinned to the crate's wasm-bindgen (=0.2.130), which also
# brings wasm-bindgen-test-runner (not --locked: its lock file wants a crate the registry lacks);
# Chromium and chromedriver from Debian for the browser tests; the JS tools from npm, exactly as
# crates/rot-wasm/js/package-lock.json pins them (wasm-opt from binaryen 132, never Debian's
# binaryen, which corrupts wasm-bindgen 0.2.130 output; no browser download).
if ! grep -qx wasm32-unknown-unknown <<<"$installed_targets"; then
  log "rustup target add wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi
wasm_bindgen_version=0.2.130
if [[ "$(wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $wasm_bindgen_version" ]] ||
  ! command -v wasm-bindgen-test-runner >/dev/null 2>&1; then
  log "cargo install wasm-bindgen-cli --version $wasm_bindgen_version (about 3 minutes)"
  cargo install wasm-bindgen-cli --version "$wasm_bindgen_version" --force
fi
if ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1; then
  log "apt-get install chromium chromium-driver"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium chromium-driver
fi
# Firefox ESR (SpiderMonkey) from Debian and geckodriver from crates.io: the second engine of the
# browser tests (wasm-bindgen-test-runner finds geckodriver through $GECKODRIVER; the page tests
# drive it through selenium-webdriver).
if ! command -v firefox-esr >/dev/null 2>&1; then
  log "apt-get install firefox-esr"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends firefox-esr
fi
geckodriver_version=0.37.1
if [[ "$(geckodriver --version 2>/dev/null | head -n1 | cut -d' ' -f2)" != "$geckodriver_version" ]]; then
  log "cargo install geckodriver --version $geckodriver_version (about 2 minutes)"
  cargo install geckodriver --version "$geckodriver_version" --locked --force
fi
node_major=$(node --version 2>/dev/null | sed -E 's/^v([0-9]+).*/\1/')
if [[ -z "$node_major" || "$node_major" -lt 20 ]]; then
  log "Node.js 20 or newer is needed for the wasm package (found: $(node --version 2>/dev/null || echo none))"
  exit 1
fi
js_dir="$(dirname "$0")/../crates/rot-wasm/js"
lock_sum=$(sha256sum "$js_dir/package-lock.json" | cut -d' ' -f1)
if [[ "$(cat "$js_dir/node_modules/.rot-lock-sha256" 2>/dev/null)" != "$lock_sum" ]]; then
  log "npm ci in crates/rot-wasm/js"
  (cd "$js_dir" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$lock_sum" >"$js_dir/node_modules/.rot-lock-sha256"
fi

# --- Fuzzing (scripts/fuzz.sh): the nightly toolchain and cargo-fuzz ---------------------------
if ! rustup toolchain list | grep -q '^nightly'; then
  log "rustup toolchain install nightly"
  rustup toolchain install nightly --profile minimal
fi
if [[ "$(cargo +nightly fuzz --version 2>/dev/null || true)" != "cargo-fuzz 0.13.2" ]]; then
  log "cargo +nightly install cargo-fuzz --version 0.13.2"
  cargo +nightly install cargo-fuzz --version 0.13.2
fi
# fuzz/seeds.py writes the seed corpora.
if ! command -v python3 >/dev/null 2>&1; then
  log "apt-get install python3"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends python3
fi

# --- Demo page (demo/): Chromium for its headless test, its npm packages ---------------------------
# Debian's Chromium (playwright-core drives /usr/bin/chromium; it never downloads a browser). The
# wasm section above installs the same packages; this check is a no-op then, and stands alone if
# that section ever changes.
if [ ! -x /usr/bin/chromium ] || ! command -v chromedriver >/dev/null 2>&1; then
  log "apt-get install chromium chromium-driver"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium chromium-driver
fi
# npm ci only when demo/package-lock.json changed since the last install (stamp in node_modules).
# rot-wasm is a link to crates/rot-wasm/pkg (built by `scripts/wasm.sh build`), so a rebuilt
# package needs no reinstall.
demo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/demo"
demo_lock_sum=$(sha256sum "$demo_dir/package-lock.json" | cut -d' ' -f1)
if [ "$(cat "$demo_dir/node_modules/.rot-setup-stamp" 2>/dev/null || true)" != "$demo_lock_sum" ]; then
  log "npm ci (demo/)"
  (cd "$demo_dir" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$demo_lock_sum" >"$demo_dir/node_modules/.rot-setup-stamp"
fi

# --- aarch64 cross linker and user-mode QEMU: the NEON batch backend's tests run under emulation -
if ! command -v qemu-aarch64 >/dev/null 2>&1 || ! command -v aarch64-linux-gnu-gcc >/dev/null 2>&1 \
  || [ ! -d /usr/aarch64-linux-gnu/lib ]; then
  log "apt-get install qemu-user gcc-aarch64-linux-gnu libc6-dev-arm64-cross"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    qemu-user gcc-aarch64-linux-gnu libc6-dev-arm64-cross
fi

log "ready"
