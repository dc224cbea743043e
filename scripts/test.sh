#!/usr/bin/env bash
# Sets up, builds and runs every test: a Release build, the same tests under AddressSanitizer and
# UndefinedBehaviorSanitizer, the golden hashes of an SSE-only (x86-64-v2) and a Clang build, and a Release
# build at x86-64-v3 (AVX2, 4 lanes) with every test. Every build must reproduce ci/golden/hashes.txt (the
# floating-point rule, kernels/README.md). Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
jobs=$(nproc)

echo "== Release build and tests (-march=native)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"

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

echo "== Release build and tests (-march=x86-64-v3)"
cmake --preset release-v3 >/dev/null
cmake --build --preset release-v3 -j "$jobs"
ctest --preset release-v3 -j "$jobs"
