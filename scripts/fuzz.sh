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
# One libFuzzer process on target $1 for $2 seconds, its log in $runs/T/log$3 and its exit status in
# $runs/T/status$3 (the suffix $3: "" for a whole run, .1 and .2 for the halves of a split one). The halves of
# a split run share the working corpus; the checked-in seeds are only read.
fuzz_run() {
  local t=$1 secs=$2 part=$3 dict
  case $t in
    *npy) dict=fuzz/dict/npy.dict ;;
    param) dict=fuzz/dict/param.dict ;;
    *) dict=fuzz/dict/text.dict ;;
  esac
  local dir=$runs/$t status=0
  mkdir -p "$dir/corpus" "$dir/artifacts$part"
  "build/fuzz/fuzz/fuzz_$t" -max_total_time="$secs" -timeout=5 -rss_limit_mb=2048 -detect_leaks=1 \
    -print_final_stats=1 -dict="$dict" -artifact_prefix="$dir/artifacts$part/" "$dir/corpus" "fuzz/corpus/$t" \
    >"$dir/log$part" 2>&1 || status=$?
  echo "$status" >"$dir/status$part"
}

# The summary row of target $1 from its runs (suffixes $2...) in $runs/T/result, or "FINDING ...": executions
# summed, executions per second per process, coverage and corpus of the last run, and the reader's edges its corpus reaches.
fuzz_summarize() {
  local t=$1 part
  shift
  local dir=$runs/$t bin=build/fuzz/fuzz/fuzz_$t execs=0 rate=0 done_line="" x
  for part in "$@"; do
    x=$(cat "$dir/status$part" 2>/dev/null || echo "no status")
    if [ "$x" != 0 ] || [ -n "$(ls -A "$dir/artifacts$part")" ]; then
      echo "FINDING $x (log$part, artifacts$part)" >"$dir/result"
      return
    fi
    x=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log$part")
    execs=$((execs + x))
    x=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$dir/log$part")
    rate=$((rate + x))
    done_line=$(grep -E '^#[0-9]+.*DONE' "$dir/log$part" | tail -1)
  done
  rate=$((rate / $#))  # per process, as libFuzzer's own figure
  local cov ft corp edges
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

# FUZZ_JOBS targets at a time, each in the background. With two jobs and an odd number of targets the last
# runs as two processes of half the time each on one corpus, so that both cores fuzz to the end: every
# target still gets its SECONDS of fuzzing. The rows are printed in the targets' order.
for t in "${targets[@]}"; do
  rm -rf "$runs/$t"/artifacts* "$runs/$t"/status* "$runs/$t"/log* "$runs/$t/result"
done
split=""
if [ "$fuzz_jobs" -eq 2 ] && [ $((${#targets[@]} % 2)) -eq 1 ] && [ "$seconds" -ge 2 ]; then
  split=${targets[${#targets[@]} - 1]}
fi
running=0
for t in "${targets[@]}"; do
  if [ "$t" = "$split" ]; then
    wait
    fuzz_run "$t" $((seconds / 2)) .1 &
    fuzz_run "$t" $((seconds - seconds / 2)) .2 &
    continue
  fi
  if [ $running -ge "$fuzz_jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
  fuzz_run "$t" "$seconds" "" &
  running=$((running + 1))
done
wait
for t in "${targets[@]}"; do
  if [ "$t" = "$split" ]; then
    fuzz_summarize "$t" .1 .2
  else
    fuzz_summarize "$t" ""
  fi
  dir=$runs/$t
  result=$(cat "$dir/result" 2>/dev/null || echo "FINDING (no result)")
  if [[ $result == FINDING* ]]; then
    failed+=("$t")
    echo "== $t: $result: $dir/log*, input in $dir/artifacts*/"
    grep -hE "ERROR|SUMMARY|fuzz finding|runtime error" "$dir"/log* | head -5 || true
  else
    echo "$result"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]}"
  exit 1
fi
echo "fuzz: no finding in ${#targets[@]} target(s), ${seconds} s each, $fuzz_jobs at a time"
