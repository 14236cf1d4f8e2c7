#!/usr/bin/env bash
# `rot ahrs` and `rot align` side by side with the Python a data person would use for the same
# jobs, on the same generated files, on this machine:
#
#   madgwick  IMU log (a header, a time stamp, gyroscope and accelerometer columns) through
#             Madgwick's filter at a fixed rate:  rot ahrs --filter madgwick  vs  numpy +
#             ahrs (np.loadtxt, ahrs.filters.Madgwick(gyr, acc, frequency, q0), np.savetxt)
#   mahony    the same through Mahony's filter:  rot ahrs --filter mahony  vs  ahrs' Mahony
#   align     lines of 4 vector pairs (12 target, 12 source numbers), one rotation each:
#             rot align --pairs 4 --rssd  vs  numpy + scipy (a loop over
#             Rotation.align_vectors: scipy solves one set per call)
#
# Each is run REPEAT times (default 3); the table gives the median wall time, the CPU time and
# the peak memory of each. It checks that both sides write the same rotations.
#
#   ROT_BENCH_PYTHON=/path/to/venv/bin/python benches/cli_estimation.sh
#   ROT_BENCH_PYTHON=... ROWS=20000 REPEAT=5 benches/cli_estimation.sh
#
# ROT_BENCH_PYTHON: the python of a venv with numpy, scipy and ahrs
# (`python3 -m venv DIR && DIR/bin/pip install numpy scipy ahrs`).
# ROWS: rows per file (default 100000). Files go to a temporary directory, removed at the end.
# Python's times exclude its imports; rot's include starting the process.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
python=${ROT_BENCH_PYTHON:-}
rows=${ROWS:-100000}
repeat=${REPEAT:-3}

if [ -z "$python" ] || ! "$python" -c 'import numpy, scipy, ahrs' 2>/dev/null; then
    echo "error: set ROT_BENCH_PYTHON to a python with numpy, scipy and ahrs" >&2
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
rng = np.random.default_rng(22)
t = np.arange(n) / 250.0
gyr = np.stack([0.8 * np.sin(4.4 * t), 0.5 * np.cos(2.5 * t), 1.2 + 0.3 * np.sin(6.9 * t)], 1)
gyr += rng.normal(0, 0.003, (n, 3))
acc = rng.normal([0.3, -0.4, 9.7], 0.3, (n, 3))
stamps = 123460821 + np.arange(n) * 4000
with open(f"{work}/imu.csv", "w") as f:
    f.write("timestamp,gx,gy,gz,ax,ay,az\n")
    for k in range(n):
        f.write("%d,%.8g,%.8g,%.8g,%.8g,%.8g,%.8g\n" % ((stamps[k],) + tuple(gyr[k]) + tuple(acc[k])))
b = rng.normal(size=(4, 3))
pairs = []
for k in range(n):
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    x, y, z, w = q
    r = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])
    a = b @ r.T + rng.normal(0, 0.01, (4, 3))
    pairs.append(np.concatenate([a.ravel(), b.ravel()]))
np.savetxt(f"{work}/pairs.csv", np.array(pairs), fmt="%.17g", delimiter=",")
EOF


# The Python methods: `python jobs.py METHOD SRC DST` does the job once, timed inside
# (imports excluded), and prints its wall time, CPU time and peak RSS (KiB).
cat > "$work/jobs.py" <<'EOF'
import sys, time, warnings, resource
import numpy as np
from scipy.spatial.transform import Rotation
from ahrs.filters import Madgwick, Mahony
method, src, dst = sys.argv[1:4]
warnings.simplefilter("ignore")
t0, c0 = time.perf_counter(), time.process_time()
if method in ("madgwick", "mahony"):
    d = np.loadtxt(src, delimiter=",", skiprows=1)
    gyr, acc = d[:, 1:4], d[:, 4:7]
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    if method == "madgwick":
        Q = Madgwick(gyr=gyr, acc=acc, frequency=250.0, gain=0.033, q0=q0).Q
    else:
        Q = Mahony(gyr=gyr, acc=acc, frequency=250.0, k_P=1.0, k_I=0.3, q0=q0).Q
    out = np.column_stack([d[:, 0].astype(np.int64).astype(str), np.char.mod("%.17g", Q)])
    with open(dst, "w") as f:
        f.write("timestamp,qw,qx,qy,qz\n")
        f.writelines(",".join(r) + "\n" for r in out)
elif method == "align":
    d = np.loadtxt(src, delimiter=",")
    out = np.empty((len(d), 5))
    for k, row in enumerate(d):
        r, rssd = Rotation.align_vectors(row[:12].reshape(4, 3), row[12:].reshape(4, 3))
        out[k, :4], out[k, 4] = r.as_quat(), rssd
    np.savetxt(dst, out, fmt="%.17g", delimiter=",")
wall, cpu = time.perf_counter() - t0, time.process_time() - c0
print(wall, cpu, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
EOF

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

imu=(--header --rate 250 --gyro gx..gz --accel ax..az --to quat-wxyz "$work/imu.csv")
declare -A res
res[rot-madgwick]=$(rotjob "$work/rot-madgwick.csv" ahrs --filter madgwick "${imu[@]}")
res[py-madgwick]=$(pyjob madgwick "$work/imu.csv" "$work/py-madgwick.csv")
res[rot-mahony]=$(rotjob "$work/rot-mahony.csv" ahrs --filter mahony "${imu[@]}")
res[py-mahony]=$(pyjob mahony "$work/imu.csv" "$work/py-mahony.csv")
res[rot-align]=$(rotjob "$work/rot-align.csv" align --pairs 4 --to quat-xyzw --rssd "$work/pairs.csv")
res[py-align]=$(pyjob align "$work/pairs.csv" "$work/py-align.csv")

"$python" - "$work" <<'EOF'
import sys
import numpy as np
work = sys.argv[1]
def angle(p, q):
    return (2 * np.arcsin(np.minimum(1, np.linalg.norm(p - q * np.sign((p * q).sum(1))[:, None], axis=1) / 2))).max()
for f in ["madgwick", "mahony"]:
    a = np.loadtxt(f"{work}/rot-{f}.csv", delimiter=",", skiprows=1)[:, 1:]
    b = np.loadtxt(f"{work}/py-{f}.csv", delimiter=",", skiprows=1)[:, 1:]
    print(f"check: {f}, rot vs ahrs: worst {angle(a, b):.1e} rad over {len(a)} samples")
a = np.loadtxt(f"{work}/rot-align.csv", delimiter=",")
b = np.loadtxt(f"{work}/py-align.csv", delimiter=",")
print(f"check: align, rot vs scipy: worst {angle(a[:, :4], b[:, :4]):.1e} rad, rssd "
      f"{(np.abs(a[:, 4] - b[:, 4]) / b[:, 4]).max():.1e} relative over {len(a)} sets")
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
        ratio=$(printf '%.0f×' "$(echo "$w / $bw" | bc -l)")
    fi
    printf '| %s | %s | %.3f | %.3f | %.1f | %s |\n' "$1" "$2" "$w" "$c" "$(echo "$p / 1024" | bc -l)" "$ratio"
}
row madgwick "rot ahrs --filter madgwick" rot-madgwick
row madgwick "numpy + ahrs Madgwick" py-madgwick rot-madgwick
row mahony "rot ahrs --filter mahony" rot-mahony
row mahony "numpy + ahrs Mahony" py-mahony rot-mahony
row align "rot align --pairs 4 --rssd" rot-align
row align "numpy + scipy align_vectors (a loop)" py-align rot-align
