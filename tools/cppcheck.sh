#!/bin/sh
# cppcheck.sh WORKDIR DIR... - cppcheck over our C code, one run per
# directory (each with the include paths its build uses).  Checks: warning,
# style, performance, portability.  Clean means no finding at all; the one
# style check left out, variableScope ("the scope of a variable can be
# reduced"), asks for declarations inside inner blocks, against the
# declarations-at-the-top-of-a-block layout the code follows.  Findings
# judged false are suppressed where they occur, with the reason beside them
# (cppcheck-suppress comments).  Prints "N passed, N failed" (one check per
# directory).
set -u
w=$1; shift
CPPCHECK=${CPPCHECK:-cppcheck}
mkdir -p "$w"
pass=0; fail=0
if ! command -v "$CPPCHECK" >/dev/null 2>&1; then
    echo "FAIL $CPPCHECK not found (tools/deps/flight.txt)"; echo "0 passed, 1 failed"; exit 1
fi
for d in "$@"; do
    [ -d "$d" ] || continue
    ls "$d"/*.c >/dev/null 2>&1 || continue
    n=$(echo "$d" | tr '/' '_')
    mkdir -p "$w/$n.build"
    # shellcheck disable=SC2046
    "$CPPCHECK" -q --std=c99 --enable=warning,style,performance,portability \
        --suppress=variableScope --inline-suppr --error-exitcode=1 \
        --cppcheck-build-dir="$w/$n.build" \
        -Iinclude -I"$d" -Isrc/adapter -Isrc/scenario -Isrc/wheel -Isrc/rwbus -Isrc/clock -Isrc/cli \
        -Isrc/can -Isrc/lcm -Isrc/fsw \
        -D__GNUC__ -D_POSIX_C_SOURCE=200809L \
        --template='{file}:{line}: {severity}: {id}: {message}' \
        "$d" >"$w/$n.log" 2>&1
    rc=$?
    if [ "$rc" -eq 0 ] && ! grep -q ': \(error\|warning\|style\|performance\|portability\): ' "$w/$n.log"; then
        pass=$((pass + 1)); echo "ok   $d"
    else
        fail=$((fail + 1)); echo "FAIL $d:"; sed -n 1,40p "$w/$n.log"
    fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
