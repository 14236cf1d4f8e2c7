#!/usr/bin/env bash
# `align_vectors` per call: rot (criterion, `est/align_vectors`, n = 3, 10, 100 pairs) and
# scipy's `Rotation.align_vectors` on the same vectors, measured one after the other in this run,
# then the ratio table (`benches/ratios.py`).
#
#   ROT_BENCH_PYTHON=/path/to/venv/bin/python bash benches/align_vs_scipy.sh
#   SKIP_RUST=1 ROT_BENCH_PYTHON=... bash benches/align_vs_scipy.sh   # scipy only, then the table
#
# ROT_BENCH_PYTHON: a python with numpy and scipy >= 1.11 (`python3 -m venv DIR &&
# DIR/bin/pip install numpy scipy`); default `python3`. Not run by CI or scripts/test.sh.
#
# The vectors: `b` uniform in [-1, 1)³, `a = R b` plus noise of 0.01 per component, from the
# splitmix64 stream of `align_pairs` in `benches/rot.rs` (seed 0xA11C + n), written here again
# in Python, so both sides align the same pairs. scipy is timed with and without
# `return_sensitivity=True` (rot always returns the sensitivity matrix where it is defined):
# per call, the median of 31 repeats of a loop of about 20 ms, after a warm-up. Its times go to
# `target/criterion/scipy_align.json`, which `ratios.py` reads beside criterion's.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
python=${ROT_BENCH_PYTHON:-python3}
target=${CARGO_TARGET_DIR:-$root/target}

if ! "$python" -c 'import numpy, scipy.spatial.transform' 2>/dev/null; then
    echo "error: $python has no numpy/scipy; set ROT_BENCH_PYTHON to a python that has them" >&2
    echo "       (python3 -m venv DIR && DIR/bin/pip install numpy scipy)" >&2
    exit 1
fi

if [ -z "${SKIP_RUST:-}" ]; then
    (cd "$root" && cargo bench -p rot-benches --bench rot -- est/align_vectors)
fi

mkdir -p "$target/criterion"
"$python" - "$target/criterion/scipy_align.json" <<'EOF'
import json, statistics, sys, timeit
import numpy as np
import scipy
from scipy.spatial.transform import Rotation

MASK = (1 << 64) - 1


def pairs(n):
    """align_pairs(n) of benches/rot.rs: the same splitmix64 stream, the same rotation."""
    state = (0xA11C + n) & MASK

    def nxt():
        nonlocal state
        state = (state + 0x9E3779B97F4A7C15) & MASK
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return ((z ^ (z >> 31)) >> 11) / float(1 << 53) * 2.0 - 1.0

    r = Rotation.from_quat([0.3, -0.5, 0.4, 0.7])  # scalar last, normalised by scipy
    a, b = [], []
    for _ in range(n):
        v = np.array([nxt(), nxt(), nxt()])
        noise = np.array([nxt(), nxt(), nxt()]) * 0.01
        b.append(v)
        a.append(r.apply(v) + noise)
    return np.array(a), np.array(b)


def per_call(f):
    """Median over 31 repeats of a loop of about 20 ms, in ns per call."""
    for _ in range(200):
        f()
    once = min(timeit.repeat(f, number=100, repeat=3)) / 100
    number = max(1, int(0.02 / once))
    times = timeit.repeat(f, number=number, repeat=31)
    return statistics.median(times) / number * 1e9


out = {"scipy": scipy.__version__, "numpy": np.__version__}
for n in (3, 10, 100):
    a, b = pairs(n)
    rot, rssd = Rotation.align_vectors(a, b)
    out[f"plain/{n}"] = per_call(lambda: Rotation.align_vectors(a, b))
    out[f"sensitivity/{n}"] = per_call(lambda: Rotation.align_vectors(a, b, return_sensitivity=True))
    print(f"scipy {scipy.__version__}, n = {n}: {out[f'plain/{n}']:.0f} ns per call, "
          f"{out[f'sensitivity/{n}']:.0f} ns with the sensitivity (rssd {rssd:.6g})")
with open(sys.argv[1], "w") as f:
    json.dump(out, f, indent=1)
EOF

python3 "$root/benches/ratios.py" "$target" | sed -n '/^`align_vectors`/,$p'
