#!/usr/bin/env bash
# Gates an outside project's kernel plugin in that project's own CI: builds the plugin against an installed
# strapbench (find_package(strapbench), strapbench_add_kernel_plugin), then runs the accuracy gate on it
# against the project's committed baseline. Exits as the gate does: 0 pass, 1 a regression (the job fails),
# 2 the gate could not run; a build failure exits non-zero too. plugin-gate.yml calls it from a workflow;
# examples_plugins runs it on examples/ (a pass, and the coning-less plugin's failure).
#
# usage: ci/examples/gate-plugin.sh PREFIX PROJECT_DIR TARGET BASELINE [--update]
#   PREFIX       where strapbench is installed (cmake --install build/release --prefix PREFIX)
#   PROJECT_DIR  the CMake project that builds the plugin
#   TARGET       its strapbench_add_kernel_plugin target (the plugin is TARGET.so)
#   BASELINE     the committed baseline of its kernels (--update writes it, in the commit that changes them)
set -euo pipefail
if [ $# -lt 4 ] || [ $# -gt 5 ] || { [ $# -eq 5 ] && [ "$5" != --update ]; }; then
  echo "usage: $0 PREFIX PROJECT_DIR TARGET BASELINE [--update]" >&2
  exit 2
fi
prefix=$(realpath "$1") project=$(realpath "$2") target=$3 baseline=$(realpath -m "$4")
build=$(mktemp -d)
trap 'rm -rf "$build"' EXIT
cmake -S "$project" -B "$build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target "$target" >/dev/null
"$prefix/bin/strapbench" gate accuracy --plugin "$build/$target.so" --baseline "$baseline" ${5:-} \
  --json "${GATE_JSON:-/dev/null}"
