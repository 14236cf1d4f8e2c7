#!/usr/bin/env bash
# Times `rot convert --from quat-xyzw --to euler:ZYX` against the same job done with numpy + scipy
# (np.loadtxt, Rotation.from_quat(...).as_euler("ZYX"), np.savetxt) on the same generated file,
# checks that both give the same angles, and prints rows/s and the ratio.
#
#   benches/cli_vs_scipy.sh                    # 1 million rows, python from .venv/bin/python
#   ROT_BENCH_PYTHON=/path/to/python ROWS=200000 REPEAT=5 benches/cli_vs_scipy.sh
#
# ROT_BENCH_PYTHON: a python with numpy and scipy (default .venv/bin/python under the repo root).
# ROWS: rows in the generated file (default 1000000). REPEAT: timed runs of each, best taken
# (default 3). Files go to a temporary directory that is removed at the end.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
python=${ROT_BENCH_PYTHON:-$root/.venv/bin/python}
rows=${ROWS:-1000000}
repeat=${REPEAT:-3}

if ! "$python" -c 'import numpy, scipy' 2>/dev/null; then
    echo "error: $python cannot import numpy and scipy; set ROT_BENCH_PYTHON" >&2
    exit 1
fi

if ! (cd "$root" && cargo build --release --quiet -p rot-cli) 2> "${TMPDIR:-/tmp}/rot-bench-build.log"; then
    cat "${TMPDIR:-/tmp}/rot-bench-build.log" >&2
    exit 1
fi
rot=${CARGO_TARGET_DIR:-$root/target}/release/rot

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
input=$work/quats.csv

"$python" - "$input" "$rows" <<'EOF'
import sys
import numpy as np
path, n = sys.argv[1], int(sys.argv[2])
q = np.random.default_rng(7).normal(size=(n, 4))
q /= np.linalg.norm(q, axis=1, keepdims=True)
np.savetxt(path, q, fmt="%.17g", delimiter=",")
EOF

now() { date +%s.%N; }

best_rot=
for _ in $(seq "$repeat"); do
    t0=$(now)
    "$rot" convert --from quat-xyzw --to euler:ZYX "$input" > "$work/rot.csv" 2> "$work/rot.err"
    t1=$(now)
    t=$(echo "$t1 - $t0" | bc -l)
    if [ -z "$best_rot" ] || [ "$(echo "$t < $best_rot" | bc -l)" = 1 ]; then best_rot=$t; fi
done

best_py=$("$python" - "$input" "$work/scipy.csv" "$repeat" <<'EOF'
import sys, time, warnings
import numpy as np
from scipy.spatial.transform import Rotation
src, dst, repeat = sys.argv[1], sys.argv[2], int(sys.argv[3])
best = None
for _ in range(repeat):
    t0 = time.perf_counter()
    q = np.loadtxt(src, delimiter=",")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # gimbal-lock warnings, as rot's go to a file
        e = Rotation.from_quat(q).as_euler("ZYX")
    np.savetxt(dst, e, delimiter=",")
    t = time.perf_counter() - t0
    best = t if best is None else min(best, t)
print(best)
EOF
)

"$python" - "$work/rot.csv" "$work/scipy.csv" <<'EOF'
import sys
import numpy as np
a = np.loadtxt(sys.argv[1], delimiter=",")
b = np.loadtxt(sys.argv[2], delimiter=",")
d = a - b
d[:, [0, 2]] = (d[:, [0, 2]] + np.pi) % (2 * np.pi) - np.pi
ok = np.abs(d).max(axis=1) <= 1e-12
print(f"agreement: {ok.sum()} of {len(ok)} rows within 1e-12 rad of scipy "
      f"(median difference {np.median(np.abs(d)):.1e})")
EOF

echo "rows:          $rows (quaternion -> ZYX Euler, best of $repeat)"
printf 'rot convert:   %.3f s  %12.0f rows/s\n' "$best_rot" "$(echo "$rows / $best_rot" | bc -l)"
printf 'numpy + scipy: %.3f s  %12.0f rows/s\n' "$best_py" "$(echo "$rows / $best_py" | bc -l)"
printf 'ratio:         rot is %.1fx faster than numpy + scipy\n' "$(echo "$best_py / $best_rot" | bc -l)"
