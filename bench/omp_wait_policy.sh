#!/bin/sh
# The OpenMP wait-policy and schedule experiment of bench/README.md: epoch-major steps (one fork/join
# each) and an empty parallel region, under libgomp's wait policies. Usage: bench/omp_wait_policy.sh BENCH_BINARY
set -eu
bin=${1:?usage: $0 path/to/strapbench_bench}
filter='^(omp/fork_join/threads:2|batch/seed/epoch/N:(512|4096|32768)/threads:(1|2)|omp/seed/epoch_dynamic.*)/'
for env in "" "OMP_WAIT_POLICY=passive" "OMP_WAIT_POLICY=active" "GOMP_SPINCOUNT=10000" "GOMP_SPINCOUNT=0"; do
  echo "== ${env:-default (libgomp: spin ~300k iterations, then sleep)}"
  env $env "$bin" --benchmark_filter="$filter" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_min_time=0.2 2>/dev/null | grep median | sed -E 's/ +B\/vstep.*ns\/vstep=/  ns\/vstep=/; s/ +[0-9]+ +ns\/vstep/ ns\/vstep/'
done
