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

need_targets=(thumbv6m-none-eabi thumbv7em-none-eabihf riscv32imac-unknown-none-elf)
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

# --- Demo page (demo/): Chromium for its headless test, its npm packages ---------------------------
# Debian's Chromium (playwright-core drives /usr/bin/chromium; it never downloads a browser).
# The rot-wasm browser tests install the same packages: whichever runs first does it, once.
if [ ! -x /usr/bin/chromium ] || ! command -v chromedriver >/dev/null 2>&1; then
  log "apt-get install chromium chromium-driver"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium chromium-driver
fi
# npm ci only when demo/package-lock.json changed since the last install (stamp in node_modules).
# rot-wasm is a link to crates/rot-wasm/pkg (built by the test suite / scripts/demo.sh), so a
# rebuilt package needs no reinstall.
demo_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/demo"
demo_lock_sum=$(sha256sum "$demo_dir/package-lock.json" | cut -d' ' -f1)
if [ "$(cat "$demo_dir/node_modules/.rot-setup-stamp" 2>/dev/null || true)" != "$demo_lock_sum" ]; then
  log "npm ci (demo/)"
  (cd "$demo_dir" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$demo_lock_sum" >"$demo_dir/node_modules/.rot-setup-stamp"
fi

log "ready"
