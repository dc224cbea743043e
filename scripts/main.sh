#!/usr/bin/env bash
# Sets up, builds and runs strapbench's main job, printing its results.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)"
./build/release/cli/strapbench suite "$@"
