#!/usr/bin/env bash
# The main job: the lecture's tour of every representation, computed with rot.
#
#   bash scripts/run.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
cargo run --quiet -p rot-core --example tour
