#!/usr/bin/env bash
# Heap allocations of bench/drive.c for two run lengths, under valgrind's
# memcheck ("total heap usage") and DHAT ("Total: ... in N blocks"). If the
# counts are the same for N1 and N2 steps, the step loop (fmi2SetReal,
# fmi2SetBoolean, fmi2DoStep, fmi2GetReal) allocates nothing: every allocation
# is start-up or shut-down (instantiation, the driver's XML check, stdio).
#
#   bench/heap.sh [LIBRARY.so] [DRIVER]
#
# Defaults as bench/callgrind.sh; N1, N2, OUT and DRIVE_MOVING likewise.
set -euo pipefail
cd "$(dirname "$0")/.."

LIB=${1:-/tmp/target-bench/bench-callgrind/libarmfatigue.so}
DRIVER=${2:-/tmp/target-bench/drive}
N1=${N1:-100000}
N2=${N2:-200000}
OUT=${OUT:-/tmp/target-bench/heap}
mkdir -p "$OUT"

for n in "$N1" "$N2"; do
    valgrind --tool=memcheck --leak-check=no "$DRIVER" "$LIB" "$n" >/dev/null 2>"$OUT/memcheck.$n.txt"
    valgrind --tool=dhat --dhat-out-file="$OUT/dhat.$n.json" "$DRIVER" "$LIB" "$n" >/dev/null 2>"$OUT/dhat.$n.txt"
    printf '%7d steps  memcheck: %s\n' "$n" "$(grep -o 'total heap usage: .*' "$OUT/memcheck.$n.txt")"
    printf '%7d steps  dhat:     %s\n' "$n" "$(grep -o 'Total: .*' "$OUT/dhat.$n.txt")"
done

allocs() { grep -o 'total heap usage: [0-9,]* allocs' "$1" | grep -o '[0-9,]* allocs' | tr -d ', allocs'; }
a1=$(allocs "$OUT/memcheck.$N1.txt")
a2=$(allocs "$OUT/memcheck.$N2.txt")
echo "allocations added by $((N2 - N1)) more steps: $((a2 - a1))"
