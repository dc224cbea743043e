#!/usr/bin/env bash
# Sets up, builds and runs strapbench's main job: the accuracy report (`strapbench report`, default matrix,
# 42–83 s on the 2-core development machine, plus the plots) into report/, then prints its headline tables
# and where the plots are.
# Arguments go to `strapbench report` (e.g. --quick, --full).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target strapbench
OMP_WAIT_POLICY=passive ./build/release/cli/strapbench report --out report "$@"
# The headline sections of report/report.md: seed against the best kernel, the recommendation, the flags.
awk '/^## Headline/,/^## Orders against theory/' report/report.md | sed '$d'
awk '/^Flagged orders/,/^## Closed-form/' report/report.md | sed '$d' | cut -c1-400
grep -E '^Unexplained mismatches' report/report.md
echo "Full report: report/report.md; every number: report/results.json, report/*.csv; timings: report/cost.json"
ls report/plot_*.png 2>/dev/null | sed 's/^/Plot: /' || echo "No plots (see the Plots section of report/report.md)"
