#!/bin/sh
# target-selftest.sh DIR - the target runner's promises, on the Cortex-M7
# board, with the images of sim/target/selftest.c in DIR: a run that
# passes ends with status 0; a failed check, a fault (registers printed)
# and a hang (killed by the timeout) each end non-zero and say why.
# Prints "N passed, N failed".
set -u
d=$1
pass=0; fail=0
run() { # run NAME WANT-STATUS PATTERN...
    name=$1; want=$2; shift 2
    t0=$(date +%s)
    out=$(sh tools/target-qemu.sh mps2-an500 "${SELFTEST_TIMEOUT:-10}" "$d/$name.elf" 2>&1)
    rc=$?
    t1=$(date +%s)
    ok=1
    [ "$rc" -eq "$want" ] || ok=0
    for pat in "$@"; do
        echo "$out" | grep -Eq -- "$pat" || { ok=0; echo "  missing: $pat"; }
    done
    if [ $ok -eq 1 ]; then
        pass=$((pass + 1)); echo "ok   $name: status $rc in $((t1 - t0)) s"
    else
        fail=$((fail + 1)); echo "FAIL $name: status $rc (want $want)"; echo "$out" | tail -n 8
    fi
}
run pass 0 '^[0-9]+ passed, 0 failed$'
run check 1 '^FAIL .*selftest.c' '^[0-9]+ passed, 1 failed$'
run udf 134 '^FAULT UsageFault' 'pc=[0-9a-f]{8}' 'CFSR=00010000' 'FAIL target: .*fault'
run bus 133 '^FAULT BusFault' 'pc=[0-9a-f]{8}' 'BFAR=70000000' 'FAIL target: .*fault'
run div0 134 '^FAULT UsageFault' 'CFSR=02000000' 'FAIL target: .*fault'
run hang 124 'FAIL target: .*did not end within'
run stack 0 'stack used after a 16384-byte frame' '^[0-9]+ passed, 0 failed$'
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
