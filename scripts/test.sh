#!/usr/bin/env bash
# Sets up, builds and runs every test (ci/README.md, "The test suite"), stage by stage:
#   release     GCC -O3 -march=native: every target, every test, the accuracy gate
#   sanitize    Clang -O1, AddressSanitizer + UndefinedBehaviorSanitizer: every test binary (no bench, no
#               Python module)
#   golden-v2   GCC at x86-64-v2 (SSE4.2, 2 lanes, no hardware FMA): strapbench_golden only
#   golden-clang  Clang -O3 -march=native: strapbench_golden only
#   fuzz        the file readers' libFuzzer targets, 60 s each, two at a time (scripts/fuzz.sh)
#   release-v3  GCC -O3 -march=x86-64-v3 (AVX2, 4 lanes): the golden hashes and the tests labelled `lanes`
#               (whose outcome depends on the lane width), the work gate's probes; the work gate (Valgrind)
#               and its self-test, driven by the release build's CLI
# Every build reproduces ci/golden/hashes.txt (the floating-point rule, kernels/README.md). Exits non-zero on
# the first failure, and when the whole run took longer than its budget (README.md), after printing the table
# of stages: wall time, and for each build its compile and test parts; and the ten slowest tests of each.
#
#   scripts/test.sh            the full run (what CI runs)
#   scripts/test.sh --quick    the edit-test loop: the release build, `ctest -L fast`, the accuracy gate
#
# STRAPBENCH_TEST_BUDGET_MIN overrides the budget (minutes); STRAPBENCH_CTEST_TIMEOUT the per-test timeout
# (seconds) for tests without a TIMEOUT of their own.
set -euo pipefail
cd "$(dirname "$0")/.."

quick=0
case ${1:-} in
  "") ;;
  --quick) quick=1 ;;
  *) echo "usage: scripts/test.sh [--quick]" >&2; exit 2 ;;
esac
budget_min=${STRAPBENCH_TEST_BUDGET_MIN:-$([ $quick = 1 ] && echo 15 || echo 45)}
ctest_timeout=${STRAPBENCH_CTEST_TIMEOUT:-600}
jobs=$(nproc)
logs=build/test-logs
t_start=$(date +%s)
table=()     # stage|compile s|tests s|other s|wall s
slowest=()   # lines of the ten slowest tests, per preset
current=""

now() { date +%s; }
fmt() { awk -v s="$1" 'BEGIN { if (s == "") print "-"; else printf "%d:%02d", s / 60, s % 60 }'; }

print_table() {
  echo
  echo "== Stages ($(fmt $(($(now) - t_start))) in all; budget ${budget_min} min)"
  printf '%-12s %8s %8s %8s %8s\n' stage compile tests other wall
  local row s c t o w
  for row in "${table[@]}"; do
    IFS='|' read -r s c t o w <<<"$row"
    printf '%-12s %8s %8s %8s %8s\n' "$s" "$(fmt "$c")" "$(fmt "$t")" "$(fmt "$o")" "$(fmt "$w")"
  done
  if [ ${#slowest[@]} -gt 0 ]; then
    echo
    printf '%s\n' "${slowest[@]}"
  fi
}
on_exit() {
  local rc=$?
  if [ $rc -ne 0 ] && [ -n "$current" ]; then
    echo "test.sh: FAILED in stage $current (exit $rc)" >&2
  fi
  print_table
  exit $rc
}
trap on_exit EXIT

# A stage's parts: `part compile|tests|other CMD...` runs CMD and adds its time to that column.
stage_begin() { current=$1; s_compile=""; s_tests=""; s_other=""; s_t0=$(now); echo "== $1"; }
part() {
  local kind=$1 t0
  shift
  t0=$(now)
  "$@"
  local dt=$(($(now) - t0))
  case $kind in
    compile) s_compile=$((${s_compile:-0} + dt)) ;;
    tests) s_tests=$((${s_tests:-0} + dt)) ;;
    *) s_other=$((${s_other:-0} + dt)) ;;
  esac
}
stage_end() { table+=("$current|$s_compile|$s_tests|$s_other|$(($(now) - s_t0))"); current=""; }

# ctest with the default timeout; keeps the log and records the ten slowest tests of the preset.
run_ctest() {
  local preset=$1
  shift
  mkdir -p "$logs"
  local rc=0
  ctest --preset "$preset" -j "$jobs" --timeout "$ctest_timeout" "$@" 2>&1 | tee "$logs/ctest-$preset.log" ||
    rc=$?
  slowest+=("ten slowest tests, $preset:")
  while IFS= read -r line; do slowest+=("  $line"); done < <(
    sed -n 's/^ *[0-9]*\/[0-9]* Test *#[0-9]*: \([^ ]*\) .* \([0-9.]*\) sec$/\2 \1/p' "$logs/ctest-$preset.log" |
      sort -rn | head -10 | awk '{ printf "%8.1f s  %s\n", $1, $2 }')
  return $rc
}

configure() { cmake --preset "$1" >/dev/null; }
build() {
  local preset=$1
  shift
  if [ $# -gt 0 ]; then
    cmake --build --preset "$preset" -j "$jobs" --target "$@"
  else
    cmake --build --preset "$preset" -j "$jobs"
  fi
}

stage_begin setup
part other ./scripts/setup.sh
stage_end

stage_begin release
part other configure release
part compile build release
if [ $quick = 1 ]; then
  part tests run_ctest release -L fast
else
  part tests run_ctest release
fi
echo "== Accuracy gate (ci/baselines/accuracy.json)"
part tests build/release/cli/strapbench gate accuracy --json build/release/gate-accuracy.json
stage_end

if [ $quick = 0 ]; then
  stage_begin sanitize
  part other configure sanitize
  part compile build sanitize
  part tests run_ctest sanitize
  stage_end

  for preset in golden-v2 golden-clang; do
    stage_begin $preset
    part other configure $preset
    part compile build $preset
    part tests build/$preset/ci/strapbench_golden --check ci/golden/hashes.txt
    stage_end
  done

  stage_begin fuzz
  part compile ./scripts/fuzz.sh --build-only
  part tests ./scripts/fuzz.sh 60
  stage_end

  stage_begin release-v3
  part other configure release-v3
  part compile build release-v3
  part tests run_ctest release-v3
  echo "== Work gate (ci/baselines/work.json; Valgrind on the x86-64-v3 probe)"
  part tests build/release/cli/strapbench gate work --probe build/release-v3/ci/strapbench_work_probe \
    --json build/release-v3/gate-work.json
  part tests /usr/bin/python3 ci/gates/tests/work_selftest.py build/release/cli/strapbench \
    build/release-v3/ci/gates/tests/gates_probe_plain build/release-v3/ci/gates/tests/gates_probe_heavy valgrind
  stage_end
fi

elapsed=$(($(now) - t_start))
if [ $elapsed -gt $((budget_min * 60)) ]; then
  echo "test.sh: the run took $(fmt $elapsed), over its budget of ${budget_min} min (README.md): see the stages" \
    "below; a change that slows the suite must win the time back or raise the budget in README.md and here" >&2
  exit 1
fi
echo "test.sh: all stages passed in $(fmt $elapsed) (budget ${budget_min} min)"
