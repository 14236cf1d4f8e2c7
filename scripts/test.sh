#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run calls exactly this). Installs what it needs first.
#
#   bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

step() { printf '\n=== %s\n' "$*"; }

step "format"
cargo fmt --all -- --check
# cargo fmt does not follow the `#[path]` modules inside `shared_sources!`: check them directly.
find crates/rot-core/src -name "*.rs" -print0 | xargs -0 rustfmt --check --edition 2021
cargo fmt --manifest-path firmware/Cargo.toml -- --check

step "clippy (default features, then all features)"
cargo clippy --workspace --all-targets -- -D warnings
cargo clippy -p rot-core --all-targets --all-features -- -D warnings
cargo clippy -p rot-core --all-targets --no-default-features --features libm -- -D warnings

step "tests (std maths)"
cargo test --workspace

step "the README's cheap commands, as a new user types them: the main job, cargo install, firmware size"
# The README's worked examples of rot are checked by crates/rot-cli/tests/readme.rs (above).
main_job=$(echo 30,45,60 | bash scripts/run.sh convert --from euler:ZYX --to quat-wxyz --degrees)
echo "$main_job"
[[ "$main_job" == 0.82236317190599*,0.36042340565035*,0.43967973954090*,0.02226002671473* ]] ||
  { echo "FAIL: the main job printed the wrong quaternion" >&2; exit 1; }
install_root=$(mktemp -d)
cargo install --quiet --path crates/rot-cli --root "$install_root" --target-dir target
"$install_root/bin/rot" --version
rm -rf "$install_root"
bash scripts/firmware.sh size

# Conversions with other glam versions and nalgebra (crates/rot-core/src/interop/).
interop=glam-0_29,glam-0_30,glam-0_31,glam-0_32,glam-0_33,nalgebra-0_35,rand_core-0_10

step "tests (libm maths, as firmware computes; all optional features)"
cargo test -p rot-core --no-default-features --features "libm,alloc,serde,mint,bytemuck,$interop"

step "no_std builds for Cortex-M"
for target in thumbv6m-none-eabi thumbv7em-none-eabihf; do
  cargo build -p rot-core --no-default-features --features libm --target "$target"
done
# The foreign crates of the interop features build without std too.
cargo build -p rot-core --no-default-features --features "libm,$interop" --target thumbv7em-none-eabihf

step "batch backends for other CPUs: NEON (aarch64) and simd128 (wasm32), linted"
cargo clippy --quiet -p rot-core --target aarch64-unknown-linux-gnu -- -D warnings
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="-C target-feature=+simd128" \
  cargo clippy --quiet -p rot-core --target wasm32-unknown-unknown -- -D warnings

step "batch kernels on aarch64 (NEON backend against the scalar path), under qemu-user"
CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc \
CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER="qemu-aarch64 -L /usr/aarch64-linux-gnu" \
  cargo test --quiet -p rot-core --target aarch64-unknown-linux-gnu --test batch --test batch_vmath

step "firmware: self-test under QEMU (Cortex-M4F, Cortex-M0), no-panic link check, riscv32 build"
cargo clippy --quiet --manifest-path firmware/Cargo.toml --release --target thumbv7em-none-eabihf \
  --bins -- -D warnings
bash scripts/firmware.sh test

step "docs (as docs.rs builds them: all features, --cfg docsrs)"
RUSTDOCFLAGS="-D warnings --cfg docsrs" cargo doc -p rot-core --no-deps --all-features

step "layers: rot-core imports only downward (ARCHITECTURE.md)"
python3 scripts/layers.py

step "public API: crates/rot-core/public-api.txt matches the code (else: bash scripts/public-api.sh update)"
bash scripts/public-api.sh check

step "publish dry run: rot-core and rot-cli packaged together, each built from its package"
# rot-cli is verified against the packaged rot-core (cargo >= 1.90); nothing is uploaded.
# Cargo unpacks the packaged crates from its temporary registry into CARGO_HOME and reuses a copy
# of the same version unpacked by an earlier run, so rot-cli would build against old sources:
# remove those copies first (crates.io's sources live under index.crates.io-*, not -*).
rm -rf "${CARGO_HOME:-$HOME/.cargo}"/registry/src/-*/rot-core-* "${CARGO_HOME:-$HOME/.cargo}"/registry/src/-*/rot-cli-*
cargo publish --dry-run -p rot-core -p rot-cli --allow-dirty --quiet

step "wasm package (crates/rot-wasm): build, wasm-bindgen tests in Node and Chromium, JS tests, npm pack"
ROT_SETUP_DONE=1 bash scripts/wasm.sh test

step "npm publish dry run of the package the wasm stage built (crates/rot-wasm/pkg)"
# Nothing is uploaded; npm warns that no one is logged in, and fails on a broken package.json.
(cd crates/rot-wasm/pkg && npm publish --dry-run --loglevel=warn)

step "bad input: fuzz targets for 20 s each from a fixed seed (longer: scripts/fuzz.sh run|long), JS misuse"
cargo fmt --manifest-path fuzz/Cargo.toml -- --check
cargo clippy --quiet --manifest-path fuzz/Cargo.toml --lib -- -D warnings
# 20 s a target (two at a time) from libFuzzer seed 1 and the seed corpora of fuzz/seeds.py; a
# failure prints its input and saves it in fuzz/artifacts/ (replay: see scripts/fuzz.sh).
ROT_FUZZ_SEED=1 ROT_SETUP_DONE=1 bash scripts/fuzz.sh smoke 20
# Every export of the npm package (built by the wasm stage above) with wrong types and values.
node --test crates/rot-wasm/tests/misuse.test.mjs

step "demo page in headless Chromium (playwright-core) and Firefox (its Time and Estimation tabs): loads, draws, read-outs = rot-wasm"
# Uses the package the wasm stage just built (demo/node_modules/rot-wasm links crates/rot-wasm/pkg).
# Screenshots: demo/test-artifacts/*.png
(cd demo && node --test --test-reporter=spec test/)

step "all passed"
