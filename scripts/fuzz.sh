#!/usr/bin/env bash
# rot's fuzz targets (fuzz/, cargo-fuzz on nightly Rust; the checks are in fuzz/src/).
#
#   bash scripts/fuzz.sh                      # smoke run: every target, ~20 s each, 2 at a time
#   bash scripts/fuzz.sh smoke [SECONDS]      # the same, SECONDS per target
#   bash scripts/fuzz.sh run TARGET [SECONDS] # one target (default 600 s), printing worst cases
#   bash scripts/fuzz.sh long [SECONDS]       # every target for SECONDS (default 600), 2 at a time
#   bash scripts/fuzz.sh list                 # the targets
#
# Seeds (special values in each target's layout) are written by fuzz/seeds.py into
# fuzz/corpus/<target>/, which keeps what the fuzzer finds (gitignored, like fuzz/artifacts/).
# A failing input is saved in fuzz/artifacts/<target>/; replay it with
#   cargo +nightly fuzz run -s none TARGET fuzz/artifacts/TARGET/crash-...
# Logs: fuzz/artifacts/logs/{smoke,long}/<target>.log (exec counts and worst cases).
set -euo pipefail
cd "$(dirname "$0")/.."

TARGETS=(quat matrix euler parse axis_angle plane interp spline batch cli frames rigid estimation)
LOGS=fuzz/artifacts/logs/smoke # long runs: fuzz/artifacts/logs/long
# Safe Rust throughout: no sanitizer (faster), debug assertions and overflow checks on (the
# cargo-fuzz default), 4 KiB inputs, 10 s per input at most.
FUZZ=(cargo +nightly fuzz)
BUILD_FLAGS=(-s none)

build() {
  python3 fuzz/seeds.py
  "${FUZZ[@]}" build "${BUILD_FLAGS[@]}"
}

# run_one TARGET SECONDS [worst]: fuzz one target; log to $LOGS/TARGET.log; status of libFuzzer.
run_one() {
  local t=$1 secs=$2 log=$LOGS/$1.log
  mkdir -p "$LOGS" "fuzz/corpus/$t"
  local env=()
  [[ ${3:-} == worst ]] && env=(ROT_FUZZ_WORST=1)
  # ROT_FUZZ_SEED=S: libFuzzer's seed (scripts/test.sh sets 1, so every machine starts the same
  # way). ROT_FUZZ_RUNS=N: a fixed number of runs instead of a time budget (with a fixed seed,
  # the very same inputs: to replay a run exactly).
  local budget=(-max_total_time="$secs")
  [[ -n ${ROT_FUZZ_RUNS:-} ]] && budget=(-runs="$ROT_FUZZ_RUNS")
  [[ -n ${ROT_FUZZ_SEED:-} ]] && budget+=(-seed="$ROT_FUZZ_SEED")
  local start=$SECONDS
  if env "${env[@]}" "${FUZZ[@]}" run "${BUILD_FLAGS[@]}" "$t" "fuzz/corpus/$t" -- \
      "${budget[@]}" -max_len=4096 -timeout=10 -print_final_stats=1 >"$log" 2>&1; then
    local execs
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    printf '[fuzz] %-10s ok   %4d s  %12s execs\n' "$t" "$((SECONDS - start))" "$execs"
  else
    printf '[fuzz] %-10s FAILED (log: %s)\n' "$t" "$log"
    grep -A12 -m1 'panicked\|ERROR: libFuzzer' "$log" || tail -30 "$log"
    grep -m1 'Test unit written to' "$log" || true
    return 1
  fi
}

# summary TARGET: the worst case of each bound in the last run (each printed line is a new
# maximum, so the last one per bound), and the exec count.
summary() {
  local log=$LOGS/$1.log
  echo "[fuzz] $1: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?') execs"
  grep '^worst' "$log" | awk -F': ' '{w[$1]=$0} END {for (k in w) print "  " w[k]}' | sort || true
}

# run_all SECONDS [worst]: every target, two at a time (the machines have 2 cores).
run_all() {
  local secs=$1 mode=${2:-} status=0
  local pids=() names=()
  for t in "${TARGETS[@]}"; do
    # ROT_FUZZ_SKIP="a b": targets to leave out of this run.
    [[ " ${ROT_FUZZ_SKIP:-} " == *" $t "* ]] && { echo "[fuzz] $t skipped (ROT_FUZZ_SKIP)"; continue; }
    run_one "$t" "$secs" "$mode" &
    pids+=($!)
    names+=("$t")
    if ((${#pids[@]} == 2)); then
      wait "${pids[0]}" || status=1
      pids=("${pids[@]:1}")
    fi
  done
  for p in "${pids[@]}"; do wait "$p" || status=1; done
  return $status
}

cmd=${1:-smoke}
# Installs what it needs first (scripts/setup.sh; skipped when scripts/test.sh already ran it).
[[ $cmd == list || ${ROT_SETUP_DONE:-0} == 1 ]] || bash scripts/setup.sh >/dev/null
case $cmd in
  list) printf '%s\n' "${TARGETS[@]}" ;;
  smoke)
    build
    run_all "${2:-20}"
    ;;
  long)
    LOGS=fuzz/artifacts/logs/long
    build
    status=0
    run_all "${2:-600}" worst || status=1
    for t in "${TARGETS[@]}"; do summary "$t"; done
    exit $status
    ;;
  run)
    t=${2:?usage: fuzz.sh run TARGET [SECONDS]}
    LOGS=fuzz/artifacts/logs/long
    build
    run_one "$t" "${3:-600}" worst
    summary "$t"
    ;;
  *)
    echo "usage: fuzz.sh [smoke [SECONDS] | run TARGET [SECONDS] | long [SECONDS] | list]" >&2
    exit 2
    ;;
esac
