#!/usr/bin/env bash
# Wall time per step of bench/drive.c: R runs of N steps (defaults 11 and 10^6),
# median, min and max of the per-step times, and the checksum of the last run.
#
#   bench/wall.sh [LIBRARY.so] [DRIVER]
#
# Defaults as bench/callgrind.sh; N, R and DRIVE_MOVING from the environment.
set -euo pipefail
cd "$(dirname "$0")/.."

LIB=${1:-/tmp/target-bench/bench-callgrind/libarmfatigue.so}
DRIVER=${2:-/tmp/target-bench/drive}
N=${N:-1000000}
R=${R:-11}

"$DRIVER" "$LIB" 1 modelDescription.xml >/dev/null   # checks the value references
times=()
for _ in $(seq "$R"); do
    out=$("$DRIVER" "$LIB" "$N")
    times+=("$(grep -o 'per step [0-9.]* ns' <<<"$out" | awk '{print $3}')")
done
sorted=$(printf '%s\n' "${times[@]}" | sort -g)
median=$(sed -n "$(((R + 1) / 2))p" <<<"$sorted")
echo "$R runs of $N steps: per step median $median ns, min $(head -1 <<<"$sorted") ns, max $(tail -1 <<<"$sorted") ns"
grep checksum <<<"$out"
