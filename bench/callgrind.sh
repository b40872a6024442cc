#!/usr/bin/env bash
# Instructions per co-simulation step of bench/drive.c under callgrind:
# (Ir(N2) - Ir(N1)) / (N2 - N1), so loading, instantiation and exit cancel.
#
#   bench/callgrind.sh [LIBRARY.so] [DRIVER]
#
# Defaults: /tmp/target-bench/bench-callgrind/libarmfatigue.so and /tmp/target-bench/drive
# (see BENCHMARKS.md for how both are built). N1, N2 and OUT (the directory of
# the callgrind.out files) can be overridden from the environment;
# DRIVE_MOVING (1: 64 postures in turn; dither: q1 +- 1e-6) is passed on to the driver.
set -euo pipefail
cd "$(dirname "$0")/.."

LIB=${1:-/tmp/target-bench/bench-callgrind/libarmfatigue.so}
DRIVER=${2:-/tmp/target-bench/drive}
N1=${N1:-100000}
N2=${N2:-200000}
OUT=${OUT:-/tmp/target-bench/callgrind}
mkdir -p "$OUT"

total_ir() {
    # The "totals:" line (or, failing that, "summary:") of a callgrind out file.
    local line
    line=$(grep -E '^totals:' "$1" || grep -E '^summary:' "$1")
    awk '{print $2}' <<<"$line"
}

for n in "$N1" "$N2"; do
    valgrind --tool=callgrind --callgrind-out-file="$OUT/callgrind.$n.out" \
        "$DRIVER" "$LIB" "$n" >"$OUT/drive.$n.txt" 2>"$OUT/valgrind.$n.txt"
done

ir1=$(total_ir "$OUT/callgrind.$N1.out")
ir2=$(total_ir "$OUT/callgrind.$N2.out")
echo "Ir($N1) = $ir1"
echo "Ir($N2) = $ir2"
awk -v a="$ir1" -v b="$ir2" -v n1="$N1" -v n2="$N2" \
    'BEGIN { printf "instructions per step: %.1f\n", (b - a) / (n2 - n1) }'
echo "out files: $OUT/callgrind.$N1.out $OUT/callgrind.$N2.out"
echo "per-function view: callgrind_annotate --inclusive=yes $OUT/callgrind.$N2.out"
