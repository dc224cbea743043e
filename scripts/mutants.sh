#!/usr/bin/env bash
# Mutation harness: applies each one-line mutant of ci/mutants.txt to the tree, one at a time, rebuilds
# incrementally, runs the tests, records which tests killed it, restores the file, and prints the score.
#
#   scripts/mutants.sh                       every mutant, every test (takes minutes; on demand, not in CI)
#   scripts/mutants.sh --only ID[,ID...]     some mutants
#   scripts/mutants.sh --tests REGEX         only the ctest tests matching REGEX (ctest -R)
#   scripts/mutants.sh --targets "T1 T2"     build only these targets (default: everything but the bench)
#   scripts/mutants.sh --self-test           one mutant that a test must kill, in a copy of the tree (ctest
#                                            runs this: ci_mutation_harness_self_test, about a minute)
#
# Cheap rebuilds: the build directory (BUILD_DIR, default build/rel, Release, bench off) is reused, so ninja
# recompiles only the translation units that include the mutated file; each mutant's source is restored with
# cp (not git), so the next build recompiles those units once more and nothing else. A mutant whose sed
# expression does not change its file is reported as NOT APPLIED (a stale list), never as survived.
#
# ci/mutants.txt: one mutant per line, `ID|file|sed expression|what it models`; # starts a comment.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD_DIR=${BUILD_DIR:-build/rel}
LIST=${MUTANTS_LIST:-ci/mutants.txt}
ONLY="" TESTS="" TARGETS="" SELF=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --only) ONLY=$2; shift 2 ;;
    --tests) TESTS=$2; shift 2 ;;
    --targets) TARGETS=$2; shift 2 ;;
    --self-test) SELF=1; shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
if [[ $SELF == 1 ]]; then
  # In a copy of the tree with its own build directory, so that neither the sources nor an existing build
  # are touched (CI runs this inside ctest, next to other tests).
  if [[ -z ${MUTANTS_IN_COPY:-} ]]; then
    copy=$(mktemp -d)
    tar -C "$ROOT" --exclude=./build --exclude=./.git -cf - . | tar -C "$copy" -xf -
    rc=0
    MUTANTS_IN_COPY=1 BUILD_DIR="$copy/build" "$copy/scripts/mutants.sh" --self-test || rc=$?
    rm -rf "$copy"
    exit $rc
  fi
  ONLY=earth-flattening TESTS='Wgs84Published' TARGETS=kernels_wgs84_published_test
fi
if [[ ! -f $BUILD_DIR/build.ninja ]]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSTRAPBENCH_BUILD_BENCH=OFF >/dev/null
fi
JOBS=${JOBS:-2}
build() {
  if [[ -n $TARGETS ]]; then
    # shellcheck disable=SC2086
    cmake --build "$BUILD_DIR" -j"$JOBS" --target $TARGETS >"$LOG/build.log" 2>&1
  else
    cmake --build "$BUILD_DIR" -j"$JOBS" >"$LOG/build.log" 2>&1
  fi
}
run_tests() {  # prints the names of the failing tests, one per line
  local args=(--test-dir "$BUILD_DIR" -j"$JOBS" --timeout 300 -E '^kernels_package_consumer$')
  [[ -n $TESTS ]] && args+=(-R "$TESTS")
  ctest "${args[@]}" >"$LOG/ctest.log" 2>&1 || true
  sed -n 's/^[[:space:]]*[0-9]* - \(.*\) (\(Failed\|Timeout\|SEGFAULT\|Subprocess aborted\|Exception\).*/\1/p' "$LOG/ctest.log"
}

LOG=$(mktemp -d)
BACKUP=""
FILE=""
restore() { if [[ -n $BACKUP && -f $BACKUP ]]; then cp "$BACKUP" "$FILE"; rm -f "$BACKUP"; BACKUP=""; fi; }
trap restore EXIT INT TERM

echo "baseline build and tests ($BUILD_DIR)..."
build || { echo "baseline build failed: $LOG/build.log" >&2; exit 1; }
base_fail=$(run_tests)
if [[ -n $base_fail ]]; then
  echo "baseline has failing tests; fix them first:" >&2
  echo "$base_fail" >&2
  exit 1
fi

total=0 killed=0 survived=() results=()
while IFS='|' read -r id file expr what; do
  [[ -z $id || $id == \#* ]] && continue
  if [[ -n $ONLY && ",$ONLY," != *",$id,"* ]]; then continue; fi
  total=$((total + 1))
  FILE=$ROOT/$file
  BACKUP=$(mktemp)
  cp "$FILE" "$BACKUP"
  sed -i -e "$expr" "$FILE"
  if cmp -s "$FILE" "$BACKUP"; then
    restore
    results+=("$id|NOT APPLIED|$what")
    echo "[$id] NOT APPLIED: the expression no longer matches $file" >&2
    continue
  fi
  if ! build; then
    restore
    results+=("$id|killed by the build|$what")
    killed=$((killed + 1))
    echo "[$id] killed by the build"
    continue
  fi
  fails=$(run_tests | tr '\n' ' ')
  restore
  if [[ -n $fails ]]; then
    killed=$((killed + 1))
    results+=("$id|$fails|$what")
    echo "[$id] killed by: $fails"
  else
    survived+=("$id")
    results+=("$id|SURVIVED|$what")
    echo "[$id] SURVIVED ($what)"
  fi
done <"$LIST"
restore
build >/dev/null 2>&1 || true  # leave the build matching the tree

echo
echo "| mutant | killed by | what |"
echo "|---|---|---|"
for r in "${results[@]}"; do
  IFS='|' read -r id by what <<<"$r"
  echo "| $id | $by | $what |"
done
echo
echo "score: $killed / $total killed${survived:+; survivors: ${survived[*]}}"
rm -rf "$LOG"
if [[ $SELF == 1 ]]; then
  [[ $killed == 1 && $total == 1 ]] || { echo "self-test failed: the mutant was not killed" >&2; exit 1; }
fi
[[ $killed == "$total" ]]
