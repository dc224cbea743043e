#!/bin/bash
# The soak (issue 19): `propagate` of N vehicles over E epochs with an output every K epochs, streamed to one
# --out-file, under /usr/bin/time -v (peak RSS); then the same N vehicles as P runs of N/P, whose files must
# hold, byte for byte, the big run's lines of their vehicles. A bench entry, not a test.
#
#   bench/soak.sh STRAPBENCH [N=1000000] [E=10000] [P=10] [K=100] [THREADS=2] [DIR=soak/] [BLOCK=16]
#
# The full issue-19 scale is the default (10^10 vehicle-steps, ~20 GB of output per side); bench/README.md
# quotes a reduced one. The vehicles: one shared IMU stream (`reference flight` at 100 Hz, E samples: the
# seed kernel, one sample per epoch), each vehicle its own start (latitude, height, speed, heading).
set -euo pipefail
exe=${1:?usage: bench/soak.sh STRAPBENCH [N] [E] [P] [K] [THREADS] [DIR] [BLOCK]}
n=${2:-1000000} epochs=${3:-10000} parts=${4:-10} every=${5:-100} threads=${6:-2} dir=${7:-soak} block=${8:-16}
(( n % parts == 0 )) || { echo "soak: N must be a multiple of P" >&2; exit 2; }
m=$((n / parts))
mkdir -p "$dir"
export OMP_WAIT_POLICY=passive
"$exe" reference flight --rate 100 --duration "$(awk -v e="$epochs" 'BEGIN{printf "%.2f", e/100}')" \
  --out "$dir/ref" 2>/dev/null
# Vehicle i: latitude over -60..60 deg, heading over 0..360 deg, 100..1100 m, 50..250 m/s north-east.
awk -v n="$n" 'BEGIN{for(i=0;i<n;i++){f=i/n; printf "0 %.6f %.6f %.3f %.4f %.4f 0 0 1 %.5f\n",
  -60+120*f, 10+0.001*(i%1000), 100+1000*((i*7)%n)/n, 50+200*f, 30-20*f, 360*((i*13)%n)/n}}' >"$dir/fleet.nav"
split -l "$m" -d -a 3 "$dir/fleet.nav" "$dir/fleet_part_"

run() {  # run LABEL INIT OUT
  /usr/bin/time -v "$exe" propagate --init-file "$2" --imu "$dir/ref/imu.txt" --every "$every" --block "$block" \
    --threads "$threads" --timing --out-file "$3" 2>"$dir/$1.log"
  local rss wall rate
  rss=$(awk -F': ' '/Maximum resident set size/{print $2}' "$dir/$1.log")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/{print $2}' "$dir/$1.log")
  rate=$(grep -o '[0-9.e+]* vehicle-steps/s in the engine ([0-9.e+]* s)' "$dir/$1.log" || true)
  echo "$1: peak RSS ${rss} kB, wall ${wall}, ${rate}"
}
run big "$dir/fleet.nav" "$dir/big.nav"
for p in "$dir"/fleet_part_[0-9][0-9][0-9]; do
  j=${p##*_}
  run "part_$j" "$p" "$dir/part_$j.nav"
done
# The big file's lines, per output epoch n of them in vehicle order, dealt to the parts they belong to.
awk -v n="$n" -v m="$m" -v d="$dir" '/^#/{next} {i=c%n; c++; print > (d "/cut_" sprintf("%03d", int(i/m)) ".nav")}' \
  "$dir/big.nav"
same=0
for p in "$dir"/part_[0-9][0-9][0-9].nav; do
  j=${p##*part_}
  if grep -v '^#' "$p" | cmp -s - "$dir/cut_$j"; then same=$((same + 1)); else echo "soak: part ${j%.nav} differs"; fi
done
echo "soak: $n vehicles x $epochs epochs, output every $every: $same of $parts parts byte-identical to the big run"
echo "soak: sha256 of the big run's output: $(sha256sum "$dir/big.nav" | cut -c1-16)…, $(grep -vc '^#' "$dir/big.nav") lines"
rm -f "$dir"/cut_*.nav
(( same == parts ))
