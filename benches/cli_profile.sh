#!/usr/bin/env bash
# Where `rot convert` spends its time: samples one thread of it with `perf` on generated files
# and sums the samples by stage — reading (line reader, file reads), finding line and field
# ends (memchr), parsing (fields and numbers), conversion (rot_core and the job), formatting
# (numbers and rows to text), writing (the write calls into a file) — for quaternion -> ZYX and quaternion -> quaternion on plain lines, and
# quaternion -> ZYX on a table with 3 pass-through columns.
#
#   benches/cli_profile.sh            # 1 million rows
#   ROWS=200000 benches/cli_profile.sh
#
# Needs `perf` (Debian: linux-perf) allowed to sample user and kernel code
# (/proc/sys/kernel/perf_event_paranoid <= 1, or root). The split is of CPU samples, so it
# holds on a busy machine too; the files are written by rot itself, removed at the end.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rows=${ROWS:-1000000}
command -v perf >/dev/null || { echo "error: perf is not installed" >&2; exit 1; }
(cd "$root" && cargo build --release --quiet -p rot-cli)
rot=${CARGO_TARGET_DIR:-$root/target}/release/rot

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Inputs made by rot: random ZYX angles -> unit quaternions, 17 significant digits.
awk -v n="$rows" 'BEGIN { srand(7); for (k = 0; k < n; k++)
    printf "%.17g,%.17g,%.17g\n", (rand() * 2 - 1) * 3.14159, (rand() * 2 - 1) * 1.5, (rand() * 2 - 1) * 3.14159 }' \
    > "$work/angles.csv"
"$rot" convert --from euler:ZYX --to quat-xyzw "$work/angles.csv" > "$work/quats.csv"
awk -F, 'BEGIN { print "timestamp,seq,name,qx,qy,qz,qw"; split("imu cam gps lidar", n, " ") }
    { printf "%d,%d,%s,%s\n", 1700000000000000000 + NR * 1000003, NR, n[NR % 4 + 1], $0 }' \
    "$work/quats.csv" > "$work/table.csv"

profile() { # LABEL ARGS...
    local label=$1
    shift
    perf record -q -F 4999 -o "$work/perf.data" "$rot" "$@" > "$work/out.csv" 2> "$work/perf.err"
    perf report -i "$work/perf.data" --no-children --sort symbol --stdio 2> /dev/null |
        awk -v label="$label" '
        /^ +[0-9.]+%/ {
            pct = $1; sub("%", "", pct); sym = $0; sub(/^ +[0-9.]+% +/, "", sym)
            if (sym ~ /memchr/) s = 2
            else if (sym ~ /fast_float|parse_numbers|parse_number|split_fields|number_text|dec2flt|Reader::produce/) s = 3
            else if (sym ~ /zmij|Output|push_short|push_field|json/) s = 5
            else if (sym ~ /rot_core|jobs::|encode_block|decode_|Precision|canonical/) s = 4
            else if (sym ~ /LineReader|BufReader|read|filemap|copy_to_iter|page_cache/) s = 1
            else if (sym ~ /write|copy_folio_from_iter|copy_from_iter|ext4|iomap|folio/) s = 6
            else if (sym ~ /memmove|memcpy|memset/) s = 7
            else s = 8
            t[s] += pct
        }
        END {
            printf "| %s |", label
            for (i = 1; i <= 8; i++) printf " %.0f%% |", t[i]
            printf "\n"
        }'
}

echo "$rows rows, one thread (--threads 1), share of CPU samples"
echo
echo "| job | reading | line and field ends (memchr) | parsing | conversion | formatting | writing | memory copies | other |"
echo "|---|---|---|---|---|---|---|---|---|"
profile "quaternion -> ZYX" convert --threads 1 --from quat-xyzw --to euler:ZYX "$work/quats.csv"
profile "quaternion -> quaternion" convert --threads 1 --from quat-xyzw --to quat-xyzw "$work/quats.csv"
profile "table, quaternion -> ZYX" convert --threads 1 --header --columns qx..qw --from quat-xyzw \
    --to euler:ZYX "$work/table.csv"
