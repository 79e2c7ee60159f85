#!/bin/sh
# can_suite.sh IFACE BINDIR WORKDIR [--print-capture] - the wheel-bus tests
# on a real (virtual) CAN interface, wherever one exists (the test VM or a
# host whose kernel has vcan):
#  1. can_sil: driver + emulator bring-up, modes, faults, resets, flood;
#  2. a SIL session (nadir-rwbus master beside nadir-rw-emu) captured with
#     candump -L and decoded with the codec: nothing may be rejected.
# Prints "SUITE: N passed, N failed" (and the capture between markers with
# --print-capture, for the host to decode it with the DBC).
set -u
ifc=$1; bin=$2; work=$3; print=${4:-}
pass=0; fail=0
ok() { pass=$((pass + 1)); }
no() { fail=$((fail + 1)); echo "FAIL $*"; }
check() { if eval "$1"; then ok; else no "$2"; fi; }
cangen=$(command -v cangen || echo /bin/cangen)
candump=$(command -v candump || echo /bin/candump)

# 1. driver and emulator, separate processes
"$bin/can_sil" "$ifc" "$bin/nadir-rw-emu" "$cangen" "$work" >"$work/can_sil.log" 2>&1
rc=$?
cat "$work/can_sil.log"
line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$work/can_sil.log" | tail -n 1)
if [ -n "$line" ]; then
    p=${line%% passed*}; f=${line#*passed, }; f=${f%% failed*}
    pass=$((pass + p)); fail=$((fail + f))
    [ "$rc" -ne 0 ] && [ "$f" -eq 0 ] && no "can_sil exit $rc"
else
    no "can_sil: no summary (exit $rc)"
fi

# 2. a captured SIL session
"$candump" -L "$ifc" >"$work/sil.log" 2>/dev/null &
dump=$!
sleep 0.3
"$bin/nadir-rw-emu" -i "$ifc" -n 4 --duration 4 2>"$work/emu.err" &
emu=$!
sleep 0.2
"$bin/nadir-rwbus" master "$ifc" -n 4 --duration 3 --speed 50,-30,100,10 -q \
    >"$work/master.log" 2>&1
mrc=$?
wait "$emu"
sleep 0.2
kill "$dump" 2>/dev/null; wait "$dump" 2>/dev/null
cat "$work/master.log"
check '[ $mrc -eq 0 ]' "SIL session: wheels not all operational and clean at the end"
"$bin/nadir-rwbus" decode "$work/sil.log" >"$work/sil.dec" 2>"$work/sil.sum"
cat "$work/sil.sum"
frames=$(wc -l <"$work/sil.log")
check '[ "$frames" -gt 1000 ]' "SIL capture has $frames frames (want > 1000)"
check '! grep -q REJECT "$work/sil.dec"' "SIL capture: frames rejected: $(grep -c REJECT "$work/sil.dec")"
for m in NMT RW1_Status RW4_Status RW2_Cmd RW3_HK RW4_Heartbeat; do
    check 'grep -q " $m " "$work/sil.dec"' "SIL capture lacks $m"
done
# speed reached on the wire: wheel 3's last status in speed mode (after
# the master stops, the wheels time out and coast)
last=$(grep ' RW3_Status .* Mode=Speed(1) ' "$work/sil.dec" | tail -n 1 | sed 's/.*Speed=\([^ ]*\).*/\1/')
[ -n "$last" ] || last=0
check 'awk "BEGIN {exit !($last > 99.5 && $last < 100.5)}"' "wheel 3 speed on the wire $last"
echo "SUITE: $pass passed, $fail failed"
if [ "$print" = "--print-capture" ]; then
    echo "=== CAPTURE BEGIN ==="
    cat "$work/sil.log"
    echo "=== CAPTURE END ==="
fi
