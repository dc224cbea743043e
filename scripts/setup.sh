#!/usr/bin/env bash
# Installs what strapbench needs to build and test, from Debian's packages; does nothing when all is there.
set -euo pipefail
# libbenchmark-tools and python3-scipy: Google Benchmark's compare.py, which a test runs on the bench's JSON.
# clang and libomp-14-dev (Clang's OpenMP): the Clang build that must reproduce the golden hashes.
# python3-numpy, python3-matplotlib: validate/plot_report.py, the report's plots (for Debian's /usr/bin/python3).
# nlohmann-json3-dev: the gates' baselines (ci/gates); valgrind: the work gate's instruction counts.
# libopenmpi-dev, openmpi-bin: propagate and montecarlo over MPI ranks (parallel/), and their mpirun tests.
# python3-pybind11, python3-dev (Python.h), python3-pytest: the Python module (python/) and its tests.
# libclang-rt-14-dev (libFuzzer, Clang's sanitizer runtimes), llvm-14 (llvm-symbolizer): fuzz/.
# libcli11-dev: CLI11, the option parser of strapbench's subcommands and of strapbench_bench.
packages=(cmake ninja-build g++ libeigen3-dev libxsimd-dev libgtest-dev libgmock-dev libbenchmark-dev
          libbenchmark-tools python3-scipy clang libomp-14-dev python3-numpy python3-matplotlib
          nlohmann-json3-dev valgrind libopenmpi-dev openmpi-bin python3-pybind11 python3-dev python3-pytest
          libclang-rt-14-dev llvm-14 libcli11-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
