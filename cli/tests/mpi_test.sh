#!/usr/bin/env bash
# `mpirun -np R strapbench propagate|montecarlo ...` against the one-process run, on loopback and shared
# memory only (no connection to any other address): the same bytes for R = 1, 2, 3 and 1 or 2 threads; bad
# input stops every rank with exit code 2 and one message; a rank that fails alone aborts the job.
# usage: mpi_test.sh CASE STRAPBENCH MPIEXEC SCRATCH   (CASE: montecarlo, propagate, bad-input, failing-rank)
set -euo pipefail
case_name=$1 exe=$2 mpiexec=$3 dir=$4
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
# Shared memory (vader) and self only, the runtime's own channel on lo; root allowed (CI); 3 ranks on 2 cores.
mpi=("$mpiexec" --allow-run-as-root --oversubscribe --bind-to none --mca pml ob1 --mca btl self,vader
     --mca oob_tcp_if_include lo --mca btl_tcp_if_include lo)
export OMP_WAIT_POLICY=passive
fail() { echo "FAIL: $*" >&2; exit 1; }
same() { cmp "$1" "$2" || fail "$1 and $2 differ"; }

case $case_name in
montecarlo)
  # 200 vehicles in blocks of 64 (64, 64, 64, 8): ranks own 1-4 blocks; the statistics must not notice.
  args=(montecarlo cruise --imu-errors tactical --n 200 --vehicle-block 64 --duration 10 --every 2 --seed 5
        --no-plot)
  "$exe" "${args[@]}" --out one >one.log 2>&1 || fail "one process: $(cat one.log)"
  "$exe" "${args[@]}" --threads 2 --out threads2 >/dev/null 2>&1 || fail "2 threads"
  same one/statistics.txt threads2/statistics.txt
  for r in 1 2 3; do
    "${mpi[@]}" -np $r "$exe" "${args[@]}" --out np$r >np$r.log 2>&1 || fail "-np $r: $(cat np$r.log)"
    same one/statistics.txt np$r/statistics.txt
    diff <(grep '"t":' one/montecarlo.json) <(grep '"t":' np$r/montecarlo.json) >/dev/null ||
      fail "-np $r: montecarlo.json's epochs differ"
    grep -q "\"ranks\": $r," np$r/montecarlo.json || fail "-np $r: ranks not recorded"
    [ "$(grep -c 'Test: sigma_MC' np$r.log)" = 1 ] || fail "-np $r: the summary not printed once"
  done
  # and a run with two ranks of two threads
  "${mpi[@]}" -np 2 "$exe" "${args[@]}" --threads 2 --out np2t2 >/dev/null 2>&1 || fail "-np 2 --threads 2"
  same one/statistics.txt np2t2/statistics.txt
  # the statistics are not trivially equal: 200 vehicles, 6 output times, non-zero covariances
  [ "$(grep -vc '^#' one/statistics.txt)" = 6 ] || fail "statistics.txt has not 6 output times"
  ;;
propagate)
  "$exe" reference flight --rate 100 --duration 2 --out ref >/dev/null
  init="--init 0,45,7,3000,200,0,0,0,0,0"
  "$exe" propagate $init --n 200 --vehicle-block 64 --imu ref/imu.txt --threads 1 >one.txt
  for r in 2 3; do
    "${mpi[@]}" -np $r "$exe" propagate $init --n 200 --vehicle-block 64 --imu ref/imu.txt --threads 1 >np$r.txt
    same one.txt np$r.txt
  done
  # one IMU file per vehicle, read by the rank that owns it; per-vehicle tracks written by that rank
  awk 'NR == 2' ref/truth.txt >first.nav  # the initial epoch (line 1 is the header)
  for i in $(seq 0 19); do
    awk -v i=$i '{ $2 = $2 - 2 * i; $4 = $4 + 10 * i; print }' first.nav >>fleet.nav
    awk -v i=$i '/^#/ { print; next } { $2 = $2 * (1 + 0.01 * i); print }' ref/imu.txt >imu_$i.txt
  done
  mkdir tracks_one tracks_np3
  "$exe" propagate --init-file fleet.nav --imu-each 'imu_{}.txt' --vehicle-block 8 --every 20 \
    --out tracks_one --threads 1
  "${mpi[@]}" -np 3 "$exe" propagate --init-file fleet.nav --imu-each 'imu_{}.txt' --vehicle-block 8 \
    --every 20 --out tracks_np3 --threads 1
  [ "$(ls tracks_one | wc -l)" = 20 ] || fail "not 20 tracks"
  diff -r tracks_one tracks_np3 || fail "tracks differ"
  "$exe" propagate --init-file fleet.nav --imu-each 'imu_{}.txt' >fleet_one.txt
  "${mpi[@]}" -np 2 "$exe" propagate --init-file fleet.nav --imu-each 'imu_{}.txt' --vehicle-block 8 \
    >fleet_np2.txt
  same fleet_one.txt fleet_np2.txt
  ;;
bad-input)
  # Each rank prints its own exit code after strapbench's (sh keeps the launcher's environment).
  report='"$0" "$@"; echo "rank-exit $?" >&2'
  "${mpi[@]}" -np 3 sh -c "$report" "$exe" montecarlo cruise --imu-errors nonsense --duration 5 --out never \
    >out.txt 2>err.txt || true
  [ "$(grep -c '^rank-exit 2$' err.txt)" = 3 ] || fail "not exit 2 on 3 ranks: $(cat err.txt)"
  [ "$(grep -c 'error:' err.txt)" = 1 ] || fail "not one message: $(cat err.txt)"
  grep -q -- '--imu-errors' err.txt || fail "the option is not named"
  [ ! -e never ] || fail "an output was written"
  # an input that one rank alone reads: vehicle 17's IMU file (the third rank's) is missing
  "$exe" reference flight --rate 100 --duration 1 --out ref >/dev/null
  for i in $(seq 0 19); do
    awk 'NR == 2' ref/truth.txt >>fleet.nav
    [ $i = 17 ] || cp ref/imu.txt imu_$i.txt
  done
  "${mpi[@]}" -np 3 sh -c "$report" "$exe" propagate --init-file fleet.nav --imu-each 'imu_{}.txt' \
    --vehicle-block 8 >out.txt 2>err.txt || true
  [ "$(grep -c '^rank-exit 2$' err.txt)" = 3 ] || fail "not exit 2 on 3 ranks: $(cat err.txt)"
  [ "$(grep -c 'error:' err.txt)" = 1 ] || fail "not one message: $(cat err.txt)"
  grep -q 'imu_17.txt' err.txt || fail "the file is not named: $(cat err.txt)"
  [ ! -s out.txt ] || fail "output written: $(cat out.txt)"
  ;;
failing-rank)
  # Rank 1 of 2 owns vehicles 128..199; its file vehicle_150.nav cannot be written (a directory is in
  # its place), after the input was agreed: rank 1 names the error and aborts the job; no hang.
  "$exe" reference flight --rate 100 --duration 1 --out ref >/dev/null
  mkdir -p tracks/vehicle_150.nav
  rc=0
  "${mpi[@]}" -np 2 "$exe" propagate --init 0,45,7,3000,200,0,0,0,0,0 --n 200 --vehicle-block 64 \
    --imu ref/imu.txt --every 50 --out tracks --threads 1 >out.txt 2>err.txt || rc=$?
  [ $rc -ne 0 ] || fail "the job succeeded"
  grep -q 'rank 1 of 2: error: .*vehicle_150.nav.*aborting the job' err.txt || fail "no named error: $(cat err.txt)"
  echo "mpirun exit code $rc; stderr:"
  cat err.txt
  ;;
*)
  fail "unknown case $case_name"
  ;;
esac
echo "PASS $case_name"
