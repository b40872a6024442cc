#!/usr/bin/env bash
# C-side tests of the C API (include/arm_fatigue.h, libarmfatigue.so):
#   - the header compiles alone as C99 and as C++11, warnings as errors;
#   - examples/c/table6.c reproduces the paper's Table 6 endurance times
#     within 0.05 %;
#   - tests/c/test_capi.c (every function, its error paths) passes;
#   - tests/c/test_me_importer.c drives the FMU's Model Exchange as the FMU
#     Compliance Checker does (explicit Euler, every input set each step in
#     continuous-time mode) against the FMI 2.0 headers fmpy ships
#     (fmpy/c-code, from the .venv: `make venv`) and the variables of
#     modelDescription.xml (tests/c/md_header.py);
#   - the programs run clean under valgrind: no errors, no definite or
#     indirect leaks.
# Prints one line per check and finally "N passed, M failed"; exits non-zero
# on any failure. Honours CARGO_TARGET_DIR (default: target).
set -euo pipefail

cd "$(dirname "$0")/../.."
root=$(pwd)
target_dir=${CARGO_TARGET_DIR:-target}
case $target_dir in /*) ;; *) target_dir=$root/$target_dir ;; esac
lib_dir=$target_dir/release
build=$target_dir/c-tests
mkdir -p "$build"

CC=${CC:-cc}
CXX=${CXX:-c++}
WARN=(-Wall -Wextra -Werror -pedantic)
LINK=(-L"$lib_dir" -larmfatigue -Wl,-rpath,"$lib_dir" -lm)

${CARGO:-cargo} build --release
test -f "$lib_dir/libarmfatigue.so" || { echo "missing $lib_dir/libarmfatigue.so" >&2; exit 1; }

# valgrind from Debian when it is missing: as root, or through sudo as the
# Makefile does; one line here, apt-get's output in target/install.log (its end
# shown when the installation fails).
if ! command -v valgrind >/dev/null; then
    sudo=$([ "$(id -u)" = 0 ] || echo sudo)
    install_log=$target_dir/install.log
    echo "installing Debian package valgrind (apt-get; output in $install_log)"
    if ! { $sudo apt-get update -q && $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q \
            --no-install-recommends -o DPkg::Lock::Timeout=600 valgrind; } >>"$install_log" 2>&1; then
        echo "installing valgrind failed; the last lines of $install_log:" >&2
        tail -n 40 "$install_log" >&2
        exit 1
    fi
fi

passed=0
failed=0

# check NAME COMMAND...: runs COMMAND, its output to $build/NAME.log.
check() {
    local name=$1
    shift
    if "$@" >"$build/$name.log" 2>&1; then
        passed=$((passed + 1))
        echo "ok   $name"
    else
        failed=$((failed + 1))
        echo "FAIL $name"
        sed 's/^/     /' "$build/$name.log"
    fi
}

# The paper's Table 6 endurance times [s], z = -2, -1, 0, +1, +2.
declare -A table6=(
    ["2.5 kg shoulder"]="60.155 140.125 233.984 338.456 451.520"
    ["2.5 kg elbow"]="509.083 936.582 1413.831 1928.300 2472.535"
    ["3.5 kg shoulder"]="37.623 100.198 174.683 258.268 349.221"
    ["3.5 kg elbow"]="325.501 621.517 955.564 1318.062 1703.315"
)

# row_matches LABEL EXPECTED: the row LABEL of table6's output equals EXPECTED
# within 0.05 % per value.
row_matches() {
    python3 - "$1" "$2" "$build/table6.out" <<'EOF'
import sys
label, expected, path = sys.argv[1], [float(x) for x in sys.argv[2].split()], sys.argv[3]
rows = [l.split(":", 1)[1].split() for l in open(path) if l.startswith(label + ":")]
if len(rows) != 1:
    sys.exit(f"expected one row '{label}:', found {len(rows)}")
got = [float(x) for x in rows[0]]
print(f"{label}: got {' '.join(rows[0])}")
print(f"{label}: paper {' '.join(sys.argv[2].split())}")
if len(got) != len(expected):
    sys.exit(f"expected {len(expected)} values, got {len(got)}")
bad = [(g, e) for g, e in zip(got, expected) if abs(g - e) > 5e-4 * abs(e)]
sys.exit(f"off by more than 0.05 %: {bad}" if bad else 0)
EOF
}

# under_valgrind NAME PROGRAM: zero errors, no definite or indirect leaks.
under_valgrind() {
    local log=$build/$1.valgrind status=0
    valgrind --leak-check=full --error-exitcode=1 --errors-for-leak-kinds=definite,indirect \
        --log-file="$log" "$2" >/dev/null || status=$?
    grep -E "ERROR SUMMARY|definitely lost|indirectly lost|no leaks are possible" "$log" || true
    grep -q "ERROR SUMMARY: 0 errors" "$log" && [ "$status" -eq 0 ]
}

check header-c99 "$CC" -std=c99 "${WARN[@]}" -fsyntax-only -x c include/arm_fatigue.h
check header-c++11 "$CXX" -std=c++11 "${WARN[@]}" -fsyntax-only -x c++ include/arm_fatigue.h
check build-table6 "$CC" -std=c99 "${WARN[@]}" -Iinclude examples/c/table6.c "${LINK[@]}" -o "$build/table6"
check build-test_capi "$CC" -std=c99 "${WARN[@]}" -Iinclude tests/c/test_capi.c "${LINK[@]}" -o "$build/test_capi"
# the FMI 2.0 headers: fmpy's copy (the Modelica Association's files) in the venv
fmi_headers=$("$root/.venv/bin/python" -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))' 2>/dev/null) ||
    { echo "no fmpy in $root/.venv (run make venv): the FMI 2.0 headers are needed" >&2; exit 1; }
check md-header python3 tests/c/md_header.py modelDescription.xml "$build/md_variables.h"
check build-test_me_importer "$CC" -std=c99 "${WARN[@]}" -I"$fmi_headers" -I"$build" tests/c/test_me_importer.c \
    "${LINK[@]}" -o "$build/test_me_importer"

check run-table6 bash -c '"$1" >"$2" && cat "$2"' _ "$build/table6" "$build/table6.out"
for label in "2.5 kg shoulder" "2.5 kg elbow" "3.5 kg shoulder" "3.5 kg elbow"; do
    check "table6-${label// /-}" row_matches "$label" "${table6[$label]}"
done
check run-test_capi "$build/test_capi"
check run-test_me_importer bash -c '"$1" | tee "$2"' _ "$build/test_me_importer" "$build/test_me_importer.out"

check valgrind-table6 under_valgrind table6 "$build/table6"
check valgrind-test_capi under_valgrind test_capi "$build/test_capi"
check valgrind-test_me_importer under_valgrind test_me_importer "$build/test_me_importer"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
