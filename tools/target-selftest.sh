#!/bin/sh
# target-selftest.sh MACHINE DIR [MACHINE DIR]... - the target runner's
# promises, on each board with the images of sim/target/selftest.c built
# for it in DIR: a run that
# passes ends with status 0; a failed check, a fault (registers printed),
# a stack overflow (stopped by the MPU's guard) and a hang (killed by the
# timeout) each end non-zero and say why.
# Prints "N passed, N failed".
set -u
pass=0; fail=0
run() { # run NAME WANT-STATUS PATTERN...
    name=$1; want=$2; shift 2
    t0=$(date +%s)
    out=$(sh tools/target-qemu.sh "$m" "${SELFTEST_TIMEOUT:-10}" "$d/$name.elf" 2>&1)
    rc=$?
    t1=$(date +%s)
    ok=1
    [ "$rc" -eq "$want" ] || ok=0
    for pat in "$@"; do
        echo "$out" | grep -Eq -- "$pat" || { ok=0; echo "  missing: $pat"; }
    done
    if [ $ok -eq 1 ]; then
        pass=$((pass + 1)); echo "ok   $m $name: status $rc in $((t1 - t0)) s"
    else
        fail=$((fail + 1)); echo "FAIL $m $name: status $rc (want $want)"; echo "$out" | tail -n 8
    fi
}
while [ $# -ge 2 ]; do
    m=$1; d=$2; shift 2
    run pass 0 '^[0-9]+ passed, 0 failed$'
    run check 1 '^FAIL .*selftest.c' '^[0-9]+ passed, 1 failed$'
    run udf 134 '^FAULT UsageFault' 'pc=[0-9a-f]{8}' 'CFSR=00010000' 'FAIL target: .*fault'
    run bus 133 '^FAULT BusFault' 'pc=[0-9a-f]{8}' 'BFAR=70000000' 'FAIL target: .*fault'
    run div0 134 '^FAULT UsageFault' 'CFSR=02000000' 'FAIL target: .*fault'
    run overflow 132 '^FAULT MemManage' 'stack overflow' 'CFSR=00000082' 'MMFAR=[0-9a-f]{8}' \
        'FAIL target: .*fault'
    run hang 124 'FAIL target: .*did not end within'
    run stack 0 'stack used after a 16384-byte frame' '^[0-9]+ passed, 0 failed$'
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
