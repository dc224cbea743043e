#!/usr/bin/env bash
# Sets up, builds and runs every test: a Release build, the same tests under AddressSanitizer and
# UndefinedBehaviorSanitizer, the golden hashes of an SSE-only (x86-64-v2) and a Clang build, and a Release
# build at x86-64-v3 (AVX2, 4 lanes) with every test. Every build must reproduce ci/golden/hashes.txt (the
# floating-point rule, kernels/README.md). The accuracy gate runs on the Release build and the work gate
# (Valgrind instruction counts, which need a build without AVX-512) on the x86-64-v3 one, against
# ci/baselines/ (ci/README.md). The file readers are fuzzed for 60 s each (scripts/fuzz.sh, fuzz/README.md).
# Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
jobs=$(nproc)

echo "== Release build and tests (-march=native)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"
echo "== Accuracy gate (ci/baselines/accuracy.json)"
build/release/cli/strapbench gate accuracy --json build/release/gate-accuracy.json

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j "$jobs"
ctest --preset sanitize -j "$jobs"

for preset in golden-v2 golden-clang; do
  echo "== Golden hashes, $preset"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  "build/$preset/ci/strapbench_golden" --check ci/golden/hashes.txt
done

echo "== Fuzzing (60 s per target)"
./scripts/fuzz.sh 60

echo "== Release build and tests (-march=x86-64-v3)"
cmake --preset release-v3 >/dev/null
cmake --build --preset release-v3 -j "$jobs"
ctest --preset release-v3 -j "$jobs"
echo "== Work gate (ci/baselines/work.json; Valgrind on the x86-64-v3 build)"
build/release-v3/cli/strapbench gate work --json build/release-v3/gate-work.json
