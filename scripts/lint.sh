#!/usr/bin/env bash
# Style and static checks over all code: clang-format (must be clean), clang-tidy with the root .clang-tidy.
# Needs a configured release build (compile_commands.json): ./scripts/test.sh or cmake --preset release.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
clang-format --dry-run --Werror "${files[@]}"
# fuzz/ is built only by the fuzz preset (Clang): clang-tidy -p build/fuzz fuzz/*.cpp checks it.
mapfile -t sources < <(git ls-files '*.cpp' ':!fuzz/')
# The GCC build's compile commands lack the Clang-only step limit kernels/CMakeLists.txt sets for fiter16's
# compile-time Chebyshev tables; without it every file that includes the catalogue reports an error.
clang-tidy -p build/release --quiet --extra-arg=-fconstexpr-steps=268435456 "${sources[@]}" 2>/dev/null | grep -E "(warning|error):" && exit 1
echo "lint: clean"
