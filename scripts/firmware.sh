#!/usr/bin/env bash
# rot-core on Cortex-M: self-test under QEMU, the no-panic link check, and the size report.
#
#   bash scripts/firmware.sh          # test: run the self-tests on both boards + no-panic builds
#   bash scripts/firmware.sh size     # print the .text + .rodata table (README "Using rot in firmware")
#   bash scripts/firmware.sh find-panics [TARGET [BIN]]  # source lines of reachable panics
#                                     # (BIN: nopanic, nopanic_estimation or nopanic_time), if the check fails
#
# Needs qemu-system-arm and the thumb targets (scripts/setup.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/../firmware"

# target → QEMU board (runner in firmware/.cargo/config.toml)
boards=("thumbv7em-none-eabihf:mps2-an386 (Cortex-M4F)" "thumbv6m-none-eabi:microbit (Cortex-M0, no FPU)")

# The no-panic proofs: every checked API of rot-core, in three images (one per part of the crate).
nopanic_bins=(nopanic nopanic_estimation nopanic_time)

# llvm-size and llvm-objdump come with rustup's llvm-tools component, which a fresh machine
# lacks: installed on first use.
llvm_tool() {
  local bin
  bin="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin/$1"
  if [ ! -x "$bin" ]; then
    echo "[firmware] rustup component add llvm-tools (for $1)" >&2
    rustup component add llvm-tools >&2
  fi
  shift
  "$bin" "$@"
}

llvm_size() { llvm_tool llvm-size "$@"; }

text_rodata() { # ELF → bytes of .text + .rodata
  llvm_size -A "$1" | awk '$1 == ".text" || $1 == ".rodata" { s += $2 } END { print s + 0 }'
}

case "${1:-test}" in
test)
  for entry in "${boards[@]}"; do
    target=${entry%%:*}
    board=${entry#*:}
    # Two images (the estimation layer in its own), so that each fits the Cortex-M0's flash.
    for bin in selftest selftest_estimation; do
      echo "--- $bin on $board [$target]"
      # the runner is QEMU; a hung firmware must not hang the suite
      timeout 300 cargo run --quiet --release --target "$target" --bin "$bin"
    done
    echo "--- no-panic link check [$target]"
    for bin in "${nopanic_bins[@]}"; do
      cargo build --quiet --release --target "$target" --bin "$bin"
    done
    cargo build --quiet --release --target "$target" --bin size --features size-all
    echo "no reachable panic in rot-core's checked APIs (${nopanic_bins[*]} and size firmwares link)"
  done
  echo "--- the no-panic check catches a panic (a deliberate out-of-bounds index must not link)"
  for bin in "${nopanic_bins[@]}"; do
    if out=$(cargo build --quiet --release --target thumbv7em-none-eabihf --bin "$bin" \
      --features deliberate-panic 2>&1); then
      echo "FAIL: $bin with a reachable panic linked" >&2
      exit 1
    fi
    grep -q "undefined symbol: rot_core_has_a_reachable_panic" <<<"$out"
    echo "ok: $bin's deliberate panic was refused at link time"
  done
  echo "--- no_std build for riscv32imac-unknown-none-elf"
  (cd .. && cargo build --quiet -p rot-core --no-default-features --features libm \
    --target riscv32imac-unknown-none-elf)
  ;;
size)
  # The thumb targets, for a fresh machine that has not run scripts/setup.sh.
  for target in thumbv7em-none-eabihf thumbv6m-none-eabi; do
    rustup target list --installed | grep -qx "$target" || rustup target add "$target" >&2
  done
  variants=("" size-from-euler size-to-euler size-to-matrix size-mul size-slerp size-slerp-fast size-all size-all-fast size-reexpress size-reexpress-operator size-swing-twist size-rigid-compose size-rigid-inverse size-rigid-apply size-integrate size-rate-integrator size-angular-velocity size-rotation-spline size-align-vectors size-triad size-madgwick-imu size-madgwick-marg size-mahony-imu size-mahony-marg size-madgwick-marg,size-filter-step size-mahony-marg,size-filter-step)
  printf '| features | %s | %s |\n|---|---|---|\n' thumbv7em-none-eabihf thumbv6m-none-eabi
  for f in "${variants[@]}"; do
    row="| ${f:-none (empty firmware)} |"
    for target in thumbv7em-none-eabihf thumbv6m-none-eabi; do
      cargo build --quiet --release --target "$target" --bin size ${f:+--features "$f"}
      row+=" $(text_rodata "target/$target/release/size") |"
    done
    echo "$row"
  done
  ;;
find-panics)
  # Lists the source lines of reachable panics in a no-panic firmware (when its check fails).
  target=${2:-thumbv7em-none-eabihf}
  bin=${3:-nopanic}
  CARGO_PROFILE_RELEASE_DEBUG=1 cargo build --quiet --release --target "$target" --bin "$bin" \
    --features find-panics
  llvm_tool llvm-objdump -d -l --demangle \
    "target/$target/release/$bin" | grep -B12 -E "bl.*<core::(panicking|slice::index)" | grep -E "^; /" || true
  ;;
*)
  echo "usage: $0 [test|size|find-panics [TARGET [BIN]]]" >&2
  exit 2
  ;;
esac
