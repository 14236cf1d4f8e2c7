#!/usr/bin/env bash
# The interactive demo page (demo/): builds the rot-wasm npm package if needed, then serves the
# page from localhost (offline: no CDN) and prints its URL. Ctrl-C stops it.
#
#   bash scripts/demo.sh            # http://127.0.0.1:8765/
#   bash scripts/demo.sh 9000       # another port
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh" >/dev/null
# The page imports the package from crates/rot-wasm/pkg (demo/node_modules/rot-wasm links it):
# (re)build it, a few seconds when nothing changed.
ROT_SETUP_DONE=1 bash "$root/scripts/wasm.sh" build >/dev/null
exec node "$root/demo/serve.mjs" --port "${1:-${PORT:-8765}}"
