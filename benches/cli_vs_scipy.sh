#!/usr/bin/env bash
# `rot` side by side with the Python a data person would use for the same jobs, on the same
# generated files, on this machine:
#
#   plain   quaternion -> ZYX Euler, lines of 4 numbers:   rot convert  vs  numpy + scipy
#           (np.loadtxt, Rotation.from_quat(...).as_euler("ZYX"), np.savetxt)
#   table   the same with 3 pass-through columns (a 19-digit time stamp, an integer, a short
#           string) and a header:  rot convert --header --columns qx..qw  vs
#           pandas (C parser) + scipy, pandas (pyarrow engine) + scipy, polars + scipy
#           (read_csv, Rotation.from_quat(...).as_euler("ZYX"), to_csv / write_csv)
#   q2q     quaternion -> quaternion, lines of 4 numbers (rot only: text in and out, no angle)
#
# Each is run REPEAT times (default 3); the table gives the median wall time, the CPU time
# and the peak memory of each. It checks that every method writes the same angles (to
# 1e-12 rad) and, for the table, the same pass-through text.
#
#   ROT_BENCH_PYTHON=/path/to/venv/bin/python benches/cli_vs_scipy.sh
#   ROT_BENCH_PYTHON=... ROWS=200000 REPEAT=5 benches/cli_vs_scipy.sh
#
# ROT_BENCH_PYTHON: the python of a venv with numpy, scipy, pandas, pyarrow and polars
# (`python3 -m venv DIR && DIR/bin/pip install numpy scipy pandas pyarrow polars`).
# ROWS: rows per file (default 1000000). Files go to a temporary directory, removed at the end.
# Python's times exclude its imports (about 0.5 s); rot's include starting the process.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
python=${ROT_BENCH_PYTHON:-}
rows=${ROWS:-1000000}
repeat=${REPEAT:-3}

if [ -z "$python" ] || ! "$python" -c 'import numpy, scipy, pandas, pyarrow, polars' 2>/dev/null; then
    echo "error: set ROT_BENCH_PYTHON to a python with numpy, scipy, pandas, pyarrow and polars" >&2
    exit 1
fi

if ! (cd "$root" && cargo build --release --quiet -p rot-cli) 2> "${TMPDIR:-/tmp}/rot-bench-build.log"; then
    cat "${TMPDIR:-/tmp}/rot-bench-build.log" >&2
    exit 1
fi
rot=${CARGO_TARGET_DIR:-$root/target}/release/rot

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$python" - "$work" "$rows" <<'EOF'
import sys
import numpy as np
work, n = sys.argv[1], int(sys.argv[2])
q = np.random.default_rng(7).normal(size=(n, 4))
q /= np.linalg.norm(q, axis=1, keepdims=True)
np.savetxt(f"{work}/quats.csv", q, fmt="%.17g", delimiter=",")
stamps = (1_700_000_000_000_000_000 + np.arange(n, dtype=np.int64) * 1_000_003).tolist()
names = ["imu", "cam", "gps", "lidar"]
ql = q.tolist()
with open(f"{work}/table.csv", "w") as f:
    f.write("timestamp,seq,name,qx,qy,qz,qw\n")
    f.writelines(
        f"{stamps[k]},{k},{names[k % 4]},{ql[k][0]!r},{ql[k][1]!r},{ql[k][2]!r},{ql[k][3]!r}\n"
        for k in range(n)
    )
EOF


# The Python methods: `python jobs.py METHOD SRC DST` does the job once, timed inside
# (imports excluded), and prints its wall time, CPU time (all threads) and peak RSS (KiB).
cat > "$work/jobs.py" <<'EOF'
import sys, time, warnings
import numpy as np
from scipy.spatial.transform import Rotation
method, src, dst = sys.argv[1:4]
Q = ["qx", "qy", "qz", "qw"]
warnings.simplefilter("ignore")  # gimbal-lock warnings, as rot's go to stderr
t0, c0 = time.perf_counter(), time.process_time()
if method == "numpy":
    q = np.loadtxt(src, delimiter=",")
    e = Rotation.from_quat(q).as_euler("ZYX")
    np.savetxt(dst, e, delimiter=",")
elif method in ("pandas-c", "pandas-pyarrow"):
    import pandas as pd
    df = pd.read_csv(src, engine="c" if method == "pandas-c" else "pyarrow")
    e = Rotation.from_quat(df[Q].to_numpy()).as_euler("ZYX")
    out = df[["timestamp", "seq", "name"]].copy()
    out["yaw"], out["pitch"], out["roll"] = e[:, 0], e[:, 1], e[:, 2]
    out.to_csv(dst, index=False)
elif method == "polars":
    import polars as pl
    df = pl.read_csv(src)
    e = Rotation.from_quat(df.select(Q).to_numpy()).as_euler("ZYX")
    out = df.select(["timestamp", "seq", "name"]).with_columns(
        pl.Series("yaw", e[:, 0]), pl.Series("pitch", e[:, 1]), pl.Series("roll", e[:, 2])
    )
    out.write_csv(dst)
import resource
wall, cpu = time.perf_counter() - t0, time.process_time() - c0
print(wall, cpu, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
EOF

# Python: the medians of REPEAT processes' in-process times, the largest peak.
pyjob() { # METHOD SRC DST -> "wall cpu peak"
    local runs
    runs=$(for _ in $(seq "$repeat"); do "$python" "$work/jobs.py" "$@"; done)
    "$python" -c 'import statistics as s, sys
r = [list(map(float, l.split())) for l in sys.stdin if l.strip()]
print(s.median(x[0] for x in r), s.median(x[1] for x in r), int(max(x[2] for x in r)))' <<<"$runs"
}
rotjob() { # OUT ARGS... -> "wall cpu peak"
    local out=$1
    shift
    "$python" "$root/benches/measure.py" "$repeat" "$out" "$rot" "$@"
}

declare -A res
res[rot-plain]=$(rotjob "$work/rot-plain.csv" convert --from quat-xyzw --to euler:ZYX "$work/quats.csv")
res[rot-plain-1]=$(rotjob "$work/rot-plain.csv" convert --threads 1 --from quat-xyzw --to euler:ZYX "$work/quats.csv")
res[numpy]=$(pyjob numpy "$work/quats.csv" "$work/numpy.csv")
res[rot-q2q]=$(rotjob "$work/rot-q2q.csv" convert --from quat-xyzw --to quat-xyzw "$work/quats.csv")
res[rot-q2q-1]=$(rotjob "$work/rot-q2q.csv" convert --threads 1 --from quat-xyzw --to quat-xyzw "$work/quats.csv")
tab=(convert --header --columns qx..qw --from quat-xyzw --to euler:ZYX "$work/table.csv")
res[rot-table]=$(rotjob "$work/rot-table.csv" "${tab[@]}")
res[rot-table-1]=$(rotjob "$work/rot-table.csv" convert --threads 1 "${tab[@]:1}")
for m in pandas-c pandas-pyarrow polars; do
    res[$m]=$(pyjob "$m" "$work/table.csv" "$work/$m.csv")
done

"$python" - "$work" <<'EOF'
import sys
import numpy as np
import pandas as pd
work = sys.argv[1]
def close(a, b):
    d = a - b
    d[:, [0, 2]] = (d[:, [0, 2]] + np.pi) % (2 * np.pi) - np.pi
    return np.abs(d).max()
a = np.loadtxt(f"{work}/rot-plain.csv", delimiter=",")
b = np.loadtxt(f"{work}/numpy.csv", delimiter=",")
print(f"check: plain, rot vs numpy + scipy: worst {close(a, b):.1e} rad over {len(a)} rows")
r = pd.read_csv(f"{work}/rot-table.csv", dtype={"timestamp": str, "seq": str, "name": str})
for m in ["pandas-c", "pandas-pyarrow", "polars"]:
    p = pd.read_csv(f"{work}/{m}.csv", dtype={"timestamp": str, "seq": str, "name": str})
    same = all((r[c] == p[c]).all() for c in ["timestamp", "seq", "name"])
    worst = close(r[["yaw", "pitch", "roll"]].to_numpy(), p[["yaw", "pitch", "roll"]].to_numpy())
    print(f"check: table, rot vs {m}: pass-through text {'identical' if same else 'DIFFERS'}, "
          f"angles worst {worst:.1e} rad")
EOF

echo
echo "$rows rows, median of $repeat runs; $(nproc) cores, $(uname -m); $(date -u +%Y-%m-%d)"
echo
echo "| job | method | wall (s) | CPU (s) | peak RSS (MB) | rot is faster by |"
echo "|---|---|---|---|---|---|"
row() { # JOB LABEL KEY [BASE]
    local w c p
    read -r w c p <<<"${res[$3]}"
    local ratio=""
    if [ -n "${4:-}" ]; then
        local bw
        read -r bw _ <<<"${res[$4]}"
        ratio=$(printf '%.1f×' "$(echo "$w / $bw" | bc -l)")
    fi
    printf '| %s | %s | %.3f | %.3f | %.1f | %s |\n' "$1" "$2" "$w" "$c" "$(echo "$p / 1024" | bc -l)" "$ratio"
}
row plain "rot convert (2 threads)" rot-plain
row plain "rot convert --threads 1" rot-plain-1
row plain "numpy + scipy" numpy rot-plain
row table "rot convert --columns (2 threads)" rot-table
row table "rot convert --columns --threads 1" rot-table-1
row table "pandas (C parser) + scipy" pandas-c rot-table
row table "pandas (pyarrow engine) + scipy" pandas-pyarrow rot-table
row table "polars + scipy" polars rot-table
row q2q "rot convert (2 threads)" rot-q2q
row q2q "rot convert --threads 1" rot-q2q-1
