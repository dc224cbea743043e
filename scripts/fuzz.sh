#!/usr/bin/env bash
# Builds the libFuzzer targets of the file readers (the `fuzz` preset: Clang, -fsanitize=fuzzer,address,
# undefined) and runs each for SECONDS (default 60), FUZZ_JOBS at a time (default: the number of cores, at
# most 2; each target is one process on one core); fails on any crash, hang (5 s), leak, undefined
# behaviour or memory beyond 2 GB. Prints each target's executions per second and coverage.
# usage: scripts/fuzz.sh [--build-only] [SECONDS] [TARGET ...]
#        (targets: imu_text imu_npy nav_text nav_npy nav_kf-gins init param)
set -euo pipefail
cd "$(dirname "$0")/.."
build_only=0
if [ "${1:-}" = --build-only ]; then
  build_only=1
  shift
fi
seconds=${1:-60}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(imu_text imu_npy nav_text nav_npy nav_kf-gins init param)
fi
cores=$(nproc)
fuzz_jobs=${FUZZ_JOBS:-$((cores < 2 ? cores : 2))}

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$cores" >/dev/null
if [ $build_only = 1 ]; then
  exit 0
fi

export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
runs=build/fuzz/runs
failed=()
printf '%-9s %8s %9s %6s %6s %7s %s  %s\n' target seconds execs exec/s cov ft corpus \
  "reader edges covered (io/src, reference/src/params.cpp: functions reached)"
# One target's run: its log in $runs/T/log, and one line in $runs/T/result, the summary row or "FINDING".
fuzz_one() {
  local t=$1 dict
  case $t in
    *npy) dict=fuzz/dict/npy.dict ;;
    param) dict=fuzz/dict/param.dict ;;
    *) dict=fuzz/dict/text.dict ;;
  esac
  local bin=build/fuzz/fuzz/fuzz_$t dir=$runs/$t
  # The working corpus (what the run adds) is kept between runs; the checked-in seeds are only read.
  mkdir -p "$dir/corpus" "$dir/artifacts"
  rm -f "$dir"/artifacts/* "$dir/result"
  local status=0
  "$bin" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -detect_leaks=1 -print_final_stats=1 \
    -dict="$dict" -artifact_prefix="$dir/artifacts/" "$dir/corpus" "fuzz/corpus/$t" >"$dir/log" 2>&1 ||
    status=$?
  if [ "$status" -ne 0 ] || [ -n "$(ls -A "$dir/artifacts")" ]; then
    echo "FINDING $status" >"$dir/result"
    return
  fi
  local done_line execs rate cov ft corp edges
  done_line=$(grep -E '^#[0-9]+.*DONE' "$dir/log" | tail -1)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$dir/log")
  cov=$(sed -E 's/.* cov: ([0-9]+).*/\1/' <<<"$done_line")
  ft=$(sed -E 's/.* ft: ([0-9]+).*/\1/' <<<"$done_line")
  corp=$(sed -E 's/.* corp: ([^ ]+).*/\1/' <<<"$done_line")
  # Edges of the reader's own functions reached by the corpus (libFuzzer's -print_coverage, one pass).
  edges=$("$bin" -runs=0 -print_coverage=1 "$dir/corpus" "fuzz/corpus/$t" 2>&1 |
    awk '/^COVERED_FUNC:/ && (/\/io\/src\// || /\/reference\/src\/params.cpp/) {
           split($5, e, "/"); c += e[1]; n += e[2]; f++ }
         END { if (n) printf "%d/%d (%.0f%%, %d functions)", c, n, 100 * c / n, f }')
  printf '%-9s %8s %9s %6s %6s %7s %s  %s\n' "$t" "$seconds" "$execs" "$rate" "$cov" "$ft" "$corp" "$edges" \
    >"$dir/result"
}

# FUZZ_JOBS targets at a time, each in the background; the rows are printed in the targets' order.
running=0
for t in "${targets[@]}"; do
  if [ $running -ge "$fuzz_jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
wait
for t in "${targets[@]}"; do
  dir=$runs/$t
  result=$(cat "$dir/result" 2>/dev/null || echo "FINDING (no result)")
  if [[ $result == FINDING* ]]; then
    failed+=("$t")
    echo "== $t: $result: $dir/log, input in $dir/artifacts/"
    grep -E "ERROR|SUMMARY|fuzz finding|runtime error" "$dir/log" | head -5 || true
  else
    echo "$result"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]}"
  exit 1
fi
echo "fuzz: no finding in ${#targets[@]} target(s), ${seconds} s each, $fuzz_jobs at a time"
