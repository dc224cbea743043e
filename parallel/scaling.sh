#!/usr/bin/env bash
# 1 rank x 1 thread, 1 rank x 2 threads and 2 ranks x 1 thread of one Monte Carlo and one propagate run,
# interleaved over ROUNDS rounds on this machine; prints each run's engine-loop time (the slowest rank's)
# wall time (mpirun's start-up included) and CPU time (user + system of every process: the cost that does not
# depend on how many cores the machine gives at the moment), and the ratios within each round.
# usage: parallel/scaling.sh STRAPBENCH [ROUNDS]
set -euo pipefail
exe=$1 rounds=${2:-5}
dir=$(mktemp -d) && trap 'rm -rf "$dir"' EXIT
mpi=(mpirun --allow-run-as-root --bind-to none --mca pml ob1 --mca btl self,vader --mca oob_tcp_if_include lo)
export OMP_WAIT_POLICY=passive
mc=(montecarlo cruise --imu-errors tactical --n 10000 --duration 60 --no-plot)
"$exe" reference cruise --rate 100 --duration 60 --out "$dir/ref" >/dev/null
pr=(propagate --init-file "$dir/init.nav" --imu "$dir/ref/imu.txt" --timing)
awk 'NR == 2 { for (i = 0; i < 20000; ++i) print }' "$dir/ref/truth.txt" >"$dir/init.nav"  # 2·10⁴ vehicles
engine_mc() { sed -n 's/.*"engine_seconds": \([0-9.e+-]*\),/\1/p' "$1/montecarlo.json"; }
engine_pr() { sed -n 's/.* in the engine (\([0-9.e+-]*\) s).*/\1/p' "$1"; }
now() { date +%s.%N; }
printf '%-6s %-10s %12s %12s %12s %10s\n' round run "1x1 [s]" "1x2 [s]" "2x1 [s]" "1x1/2x1, 1x2/2x1"
# How many cores the machine gives now: one spin loop, then two at once (2 cores free: the same time).
spin() { awk 'BEGIN { for (i = 0; i < 3e7; ++i) x += i; }'; }
a=$(now); spin; b=$(now); spin & spin & wait; c=$(now)
echo "calibration: two spin loops at once take $(echo "($c - $b) / ($b - $a)" | bc -l | cut -c1-4)x one"
for r in $(seq 1 "$rounds"); do
  declare -A eng wall cpu
  for cfg in 1x1 1x2 2x1; do
    case $cfg in
    1x1) pre=() t=1 ;; 1x2) pre=() t=2 ;; 2x1) pre=("${mpi[@]}" -np 2) t=1 ;;
    esac
    a=$(now)
    /usr/bin/time -f '%U %S' -o "$dir/cpu" "${pre[@]}" "$exe" "${mc[@]}" --threads $t --out "$dir/mc_$cfg" \
      >/dev/null 2>&1
    b=$(now)
    eng[mc_$cfg]=$(engine_mc "$dir/mc_$cfg") wall[mc_$cfg]=$(echo "$b - $a" | bc -l)
    cpu[mc_$cfg]=$(awk '{ print $1 + $2 }' "$dir/cpu")
    a=$(now)
    /usr/bin/time -f '%U %S' -o "$dir/cpu" "${pre[@]}" "$exe" "${pr[@]}" --threads $t >/dev/null \
      2>"$dir/pr_$cfg.log"
    b=$(now)
    eng[pr_$cfg]=$(engine_pr "$dir/pr_$cfg.log") wall[pr_$cfg]=$(echo "$b - $a" | bc -l)
    cpu[pr_$cfg]=$(awk '{ print $1 + $2 }' "$dir/cpu")
  done
  for job in mc pr; do
    for what in engine wall cpu; do
      case $what in
      engine) x1=${eng[${job}_1x1]} x2=${eng[${job}_1x2]} x3=${eng[${job}_2x1]} ;;
      wall) x1=${wall[${job}_1x1]} x2=${wall[${job}_1x2]} x3=${wall[${job}_2x1]} ;;
      cpu) x1=${cpu[${job}_1x1]} x2=${cpu[${job}_1x2]} x3=${cpu[${job}_2x1]} ;;
      esac
      printf '%-6s %-10s %12.3f %12.3f %12.3f %8.2f %6.2f\n' "$r" "$job.$what" "$x1" "$x2" "$x3" \
        "$(echo "$x1 / $x3" | bc -l)" "$(echo "$x2 / $x3" | bc -l)"
    done
  done
done
