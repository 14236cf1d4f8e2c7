#!/usr/bin/env bash
# The main job: `rot`, the command-line converter. With no arguments, the lecture's tour.
#
#   echo 30,45,60 | bash scripts/run.sh convert --from euler:ZYX --to quat-wxyz --degrees
#   bash scripts/run.sh --help
#   bash scripts/run.sh            # the tour: every representation of one orientation
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh" >/dev/null
# Stay in the caller's directory, so FILE arguments are relative to it.
if (($# == 0)); then
  exec cargo run --quiet --release --manifest-path "$root/Cargo.toml" -p rot-core --example tour
fi
exec cargo run --quiet --release --manifest-path "$root/Cargo.toml" -p rot-cli -- "$@"
