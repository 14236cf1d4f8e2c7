#!/usr/bin/env bash
# The interactive demo page (demo/): builds the rot-wasm npm package if needed, then serves the
# page from localhost (offline: no CDN) and prints its URL. Ctrl-C stops it.
#
#   bash scripts/demo.sh            # http://127.0.0.1:8765/
#   bash scripts/demo.sh 9000       # another port
#   bash scripts/demo.sh test       # the page's test in headless Chromium (demo/test/, screenshots
#                                   # in demo/test-artifacts/); scripts/test.sh runs the same
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
[[ ${ROT_SETUP_DONE:-0} == 1 ]] || bash "$root/scripts/setup.sh" >/dev/null
# The page imports the package from crates/rot-wasm/pkg (demo/node_modules/rot-wasm links it):
# (re)build it, a few seconds when nothing changed.
ROT_SETUP_DONE=1 bash "$root/scripts/wasm.sh" build >/dev/null
if [[ ${1:-} == test ]]; then
  cd "$root/demo"
  exec node --test --test-reporter=spec test/
fi
exec node "$root/demo/serve.mjs" --port "${1:-${PORT:-8765}}"
