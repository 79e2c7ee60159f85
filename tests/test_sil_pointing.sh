#!/bin/sh
# test_sil_pointing.sh BUILD - the closed loop of `make run` (flight module,
# example controller and wheel model, in one process over memq://) still
# points as documented: 1200 s of sim/scenarios/sil_default.scn from the
# 10 deg initial error.  Measured (docs/lcm.md's scenario, this run):
# settling 52 s, steady error from t = 800 s RMS 0.00074 deg, max
# 0.00095 deg.  The bounds are about 1.5x those figures: a loop that lost
# its wheel torque on some steps (RMS about twice) fails them.
set -u
b=${1:-build}
pass=0; fail=0
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT INT TERM
chmod 700 "$t"
out=$t/out
timeout 300 "$b/bin/nadir-sil" sim/scenarios/sil_default.scn -o "$t/r" --duration 1200 \
    --no-netns >"$out" 2>&1
rc=$?
check() {  # check NAME VALUE BOUND: VALUE <= BOUND (both printed)
    if awk -v v="$2" -v b="$3" 'BEGIN { exit !(v != "" && v + 0 <= b + 0) }'; then
        pass=$((pass + 1)); echo "ok   $1 = $2 (bound $3)"
    else
        fail=$((fail + 1)); echo "FAIL $1 = '$2' (bound $3)"
    fi
}
[ "$rc" -eq 0 ] && pass=$((pass + 1)) || { fail=$((fail + 1)); echo "FAIL nadir-sil exit $rc"; tail -5 "$out"; }
settle=$(sed -n 's/^settling time .* \([0-9.]*\) s$/\1/p' "$out")
rms=$(sed -n 's/^steady pointing error .*RMS \([0-9.]*\) deg, max.*/\1/p' "$out")
max=$(sed -n 's/^steady pointing error .*max \([0-9.]*\) deg$/\1/p' "$out")
check "settling time (s)" "$settle" 78
check "steady RMS error (deg)" "$rms" 0.0011
check "steady max error (deg)" "$max" 0.0014
rej=$(sed -n 's/^rejected commands \([0-9]*\),.*/\1/p' "$out")
check "rejected commands" "$rej" 0
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
