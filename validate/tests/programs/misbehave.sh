#!/bin/sh
# Programs that fail in one way each, for program_test.cpp: misbehave.sh MODE IMU OUT [ARGS...].
# Their epochs are the IMU file's times with a fixed, finite state (wrong, but readable).
mode=$1 imu=$2 out=$3
epochs() { awk '!/^#/ && NF { print $1, 45, 7, 100, 1, 2, 0, 0, 0, 30 }' "$imu"; }
case $mode in
  exit1) echo "misbehave: giving up" >&2; exit 1 ;;
  args) shift 3; echo "$@" >&2; exit 3 ;;
  sleep) sleep 30 ;;
  garbage) echo "this is not a navigation file" > "$out" ;;
  nan) epochs | awk 'NR == 3 { $2 = "nan" } { print }' > "$out" ;;
  skip) epochs | awk 'NR != 4' > "$out" ;;
  repeat) epochs | awk '{ print } NR == 4 { print }' > "$out" ;;
  short) epochs | head -n 5 > "$out" ;;
  silent) ;;
  good) epochs > "$out" ;;
  every2) epochs | awk 'NR % 2 == 0' > "$out" ;;
esac
