#!/usr/bin/env bash
# The main job: `rot`, the command-line converter. With no arguments, the lecture's tour.
#
#   echo 30,45,60 | bash scripts/run.sh convert --from euler:ZYX --to quat-wxyz --degrees
#   bash scripts/run.sh --help
#   bash scripts/run.sh            # the tour: every representation of one orientation
#
# Needs only Rust (cargo and rustc 1.89 or newer, as rustup installs them) and a C linker: it
# installs nothing where they are present. The test command's tools (QEMU, Chromium, nightly
# Rust, ...) are scripts/setup.sh's business, not this one's.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

log() { printf '[run] %s\n' "$*" >&2; }

if ! command -v cargo >/dev/null 2>&1; then
  log "rot is built with Rust 1.89 or newer: install it with rustup (which brings cargo), then run this again"
  exit 1
fi
rust_minor=$(rustc --version | sed -E 's/^rustc 1\.([0-9]+).*/\1/')
if [[ "$rust_minor" =~ ^[0-9]+$ ]] && ((rust_minor < 89)); then
  if command -v rustup >/dev/null 2>&1; then
    log "rustc $(rustc --version | cut -d' ' -f2) is older than 1.89: rustup update stable"
    rustup update stable >&2
  else
    log "rot needs rustc 1.89 or newer (found $(rustc --version)); update Rust and run this again"
    exit 1
  fi
fi
# Rust links with the system's C compiler driver.
if ! command -v cc >/dev/null 2>&1; then
  if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    log "apt-get install gcc (the linker Rust uses)"
    apt-get update -qq >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends gcc libc6-dev >&2
  else
    log "no C linker (cc) found: install gcc, then run this again"
    exit 1
  fi
fi
# Stay in the caller's directory, so FILE arguments are relative to it.
if (($# == 0)); then
  exec cargo run --quiet --release --manifest-path "$root/Cargo.toml" -p rot-core --example tour
fi
exec cargo run --quiet --release --manifest-path "$root/Cargo.toml" -p rot-cli -- "$@"
