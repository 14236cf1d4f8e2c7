#!/usr/bin/env bash
# rot-core's public API, one line per item (crates/rot-core/public-api.txt), generated from
# rustdoc's JSON by scripts/public_api.py. A change to the public API shows as a diff of that file.
#
#   bash scripts/public-api.sh check    # regenerate, compare with the committed listing, exit 1 on a difference
#   bash scripts/public-api.sh update   # regenerate the committed listing
#
# rustdoc's JSON output is unstable: RUSTC_BOOTSTRAP=1 lets the pinned stable toolchain emit it.
# It builds in its own target directory, because RUSTC_BOOTSTRAP changes the fingerprints of the
# dependencies and would make the other steps rebuild them.
set -euo pipefail
cd "$(dirname "$0")/.."

listing=crates/rot-core/public-api.txt
target_dir="${CARGO_TARGET_DIR:-target}/public-api"

generate() {
  RUSTC_BOOTSTRAP=1 cargo rustdoc --quiet -p rot-core --all-features --lib --target-dir "$target_dir" \
    -- -Z unstable-options --output-format json
  python3 scripts/public_api.py "$target_dir/doc/rot_core.json" >"$1"
}

case "${1:-}" in
  check)
    fresh="$(mktemp)"
    trap 'rm -f "$fresh"' EXIT
    generate "$fresh"
    if ! diff -u "$listing" "$fresh"; then
      echo
      echo "rot-core's public API differs from $listing (above: - committed, + now)."
      echo "If the change is intended, regenerate the listing and commit it:"
      echo "  bash scripts/public-api.sh update"
      exit 1
    fi
    echo "public API unchanged ($(wc -l <"$listing") items in $listing)"
    ;;
  update)
    generate "$listing"
    echo "wrote $listing ($(wc -l <"$listing") items)"
    ;;
  *)
    echo "usage: bash scripts/public-api.sh check|update" >&2
    exit 2
    ;;
esac
