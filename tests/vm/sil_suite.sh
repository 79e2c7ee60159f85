#!/bin/sh
# sil_suite.sh IFACE BINDIR WORKDIR SCENARIO - the whole
# flight loop over a real (virtual) CAN bus, three processes:
#   nadir-rw-emu -i IFACE -n 4   the wheels (the scenario's), faults from LCM
#   nadir-ctrl SCENARIO          the controller
#   nadir-fsw SCENARIO --wheels can:IFACE   flight module and plant (real time)
# with LCM between them on udpm loopback (LCM_DEFAULT_URL, ttl=0; run it
# only where loopback is the only network: the test VM, or a network
# namespace of its own), sil_vcan (tests/vm/sil_vcan.c) watching LCM and
# injecting a silent wheel over LCM, and candump -L capturing the bus.
# Leaves the capture in WORKDIR/silv.log (for the DBC check on the host)
# and prints "SILVCAN: N passed, N failed".
set -u
ifc=$1; bin=$2; work=$3; scn=$4
pass=0; fail=0
ok() { pass=$((pass + 1)); }
no() { fail=$((fail + 1)); echo "FAIL $*"; }
check() { if eval "$1"; then ok; else no "$2"; fi; }
candump=$(command -v candump || echo /bin/candump)
: "${LCM_DEFAULT_URL:=udpm://239.255.76.67:7667?ttl=0}"
export LCM_DEFAULT_URL
# the timeline (flight seconds, real time) and the stated bounds; the
# defaults fit tests/vm/sil_vcan.scn (3 deg, 0.3 rad/s, 40 s); SIL_* from
# the environment set them for another scenario (e.g. sil_default.scn:
# SIL_DUR=300 SIL_FAULT_AT=200 SIL_CLEAR_AT=205 SIL_SETTLE_BY=80
# SIL_STATE_HZ=1 SIL_STATUS_HZ=1)
DUR=${SIL_DUR:-40}; FAULT_AT=${SIL_FAULT_AT:-25}; CLEAR_AT=${SIL_CLEAR_AT:-28}
SETTLE_BY=${SIL_SETTLE_BY:-20}; STEADY_MAX=${SIL_STEADY_MAX:-0.02}
STATE_HZ=${SIL_STATE_HZ:-5}; STATUS_HZ=${SIL_STATUS_HZ:-10}
# a state (and a wheel status) is due every 1/STATE_HZ (1/STATUS_HZ) s
STATE_S=$(awk "BEGIN {print 1.0 / $STATE_HZ + 0.3}")
STATUS_S=$(awk "BEGIN {print 1.0 / $STATUS_HZ + 0.3}")

# never multicast onto a real network: only loopback and CAN interfaces
# (ARPHRD_LOOPBACK 772, ARPHRD_CAN 280) may be up
others=
for d in /sys/class/net/*; do
    t=$(cat "$d/type" 2>/dev/null || echo 0)
    fl=$(cat "$d/flags" 2>/dev/null || echo 0)
    if [ "$t" != 772 ] && [ "$t" != 280 ] && [ $((fl & 1)) -ne 0 ]; then
        others="$others $(basename "$d")"
    fi
done
if [ -n "$others" ]; then
    no "interfaces other than loopback are up ($others): refusing to send multicast"
    echo "SILVCAN: $pass passed, $fail failed"; exit 1
fi
ip route add 224.0.0.0/4 dev lo 2>/dev/null || true

# the run's command key (docs/security.md): 32 random bytes as 64 hex
# characters, mode 0600, handed to nadir-ctrl and nadir-fsw by path
key=$work/cmd.key
( umask 077; od -An -tx1 -N32 /dev/urandom | tr -d ' \n' >"$key" )
check '[ $(wc -c <"$key") -eq 64 ]' "the command key was not made"

t0=$(date +%s)
"$candump" -L "$ifc" >"$work/silv.log" 2>/dev/null &
dump=$!
# the scenario's wheels (tests/vm/sil_vcan.scn): J, limits, friction, speeds
"$bin/nadir-rw-emu" -i "$ifc" -n 4 --inertia 1.5e-5 --max-torque 0.002 \
    --max-speed 628 --coulomb 5e-6 --viscous 1e-8 --speed 100,-100,100,-100 \
    --lcm-faults NADIR_RW_FAULT --rt-prio 50 -v 2>"$work/emu.err" &
emu=$!
"$bin/sil_vcan" --fault silent --node 2 --fault-at "$FAULT_AT" --clear-at "$CLEAR_AT" \
    --settle-band 0.1 --settle-by "$SETTLE_BY" --steady-max "$STEADY_MAX" \
    --speed-tol 0.25 --detect-ms 100 --state-s "$STATE_S" --status-s "$STATUS_S" \
    --recover-s "$(awk "BEGIN {print 2.0 + 1.0 / $STATUS_HZ}")" \
    --min-states $((DUR * STATE_HZ * 9 / 10)) --wall-s $((DUR + 40)) \
    >"$work/mon.log" 2>&1 &
mon=$!
"$bin/nadir-ctrl" "$scn" --key-file "$key" >"$work/ctrl.log" 2>&1 &
ctrl=$!
sleep 0.3
# the sender of the command line (a no-op fault message: clear all)
"$bin/nadir-rw-emu" --lcm-send NADIR_RW_FAULT 'clear 0'
src=$?
sleep 0.2
"$bin/nadir-fsw" "$scn" --wheels "can:$ifc" --duration "$DUR" --key-file "$key" \
    >"$work/fsw.log" 2>&1
frc=$?
wait "$mon"; mrc=$?
wait "$ctrl"; crc=$?
kill "$emu" 2>/dev/null; wait "$emu"
sleep 0.2
kill "$dump" 2>/dev/null; wait "$dump" 2>/dev/null
echo "three-process SIL over $ifc: $DUR s of flight took $(( $(date +%s) - t0 )) s"
cat "$work/fsw.log" "$work/mon.log"
grep -E 'LCM faults|node 2|longest' "$work/emu.err"
check '[ $frc -eq 0 ]' "nadir-fsw exit $frc"
check '[ $crc -eq 0 ]' "nadir-ctrl exit $crc"
check '! grep -q "NOT operational" "$work/fsw.log"' "a wheel was not operational at the start"
check '[ $src -eq 0 ]' "nadir-rw-emu --lcm-send exit $src"
check 'grep -q "LCM faults: 3 applied, 0 rejected" "$work/emu.err"' \
    "the emulator did not apply the three fault messages"
line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$work/mon.log" | tail -n 1)
if [ -n "$line" ]; then
    p=${line%% passed*}; f=${line#*passed, }; f=${f%% failed*}
    pass=$((pass + p)); fail=$((fail + f))
    [ "$mrc" -ne 0 ] && [ "$f" -eq 0 ] && no "sil_vcan exit $mrc"
else
    no "sil_vcan: no summary (exit $mrc)"
fi
# the plant against the bus (nadir-fsw's own figures)
sp=$(sed -n 's/.*plant - bus wheel speed: rms \([^ ]*\) rad\/s, max \([^ ]*\) rad\/s.*/\1 \2/p' "$work/fsw.log")
tq=$(sed -n 's/.*from the speeds: mean \([^ ]*\) N m, rms \([^ ]*\) N m, max \([^ ]*\) N m.*/\1 \2 \3/p' "$work/fsw.log")
set -- $sp $tq
if [ $# -eq 5 ]; then
    echo "FIGURE plant_bus_speed_rms_rad_s $1 rad/s"
    echo "FIGURE plant_bus_speed_max_rad_s $2 rad/s"
    echo "FIGURE torque_reported_minus_net_mean_N_m $3 N m"
    echo "FIGURE torque_reported_minus_net_rms_N_m $4 N m"
    ok
else
    no "nadir-fsw printed no bus coupling figures"
fi
over=$(sed -n 's/.*overruns \([0-9]*\).*/\1/p' "$work/fsw.log")
echo "FIGURE realtime_overruns ${over:-?} steps"
# the capture: every frame decodes with the codec (a silent wheel sends
# nothing wrong), and the whole session is there
"$bin/nadir-rwbus" decode "$work/silv.log" >"$work/silv.dec" 2>"$work/silv.sum"
cat "$work/silv.sum"
frames=$(wc -l <"$work/silv.log")
check '[ "$frames" -gt $((DUR * 400)) ]' "capture has $frames frames (want > $((DUR * 400)))"
check '! grep -q REJECT "$work/silv.dec"' "capture: frames rejected: $(grep -c REJECT "$work/silv.dec")"
for m in RW1_Status RW2_Cmd RW3_HK RW4_Heartbeat NMT; do
    check 'grep -q " $m " "$work/silv.dec"' "capture lacks $m"
done
# torque mode on the wire (the controller commands torques)
check 'grep -q " RW1_Cmd .*Mode=Torque(2) " "$work/silv.dec"' "no torque command on the wire"
# authenticated commands: every one the controller sent was taken, and
# nadir-fsw never ran insecure
check 'grep -q "commands [1-9][0-9]* accepted, 0 rejected" "$work/fsw.log"' \
    "authenticated commands: $(grep -o 'commands [0-9]* accepted, [0-9]* rejected' "$work/fsw.log")"
check '! grep -q INSECURE "$work/fsw.log"' "nadir-fsw ran insecure"
rm -f "$key"
echo "SILVCAN: $pass passed, $fail failed"
