#!/bin/sh
# test_lcm_replay.sh BUILD - the LCM log of the software-in-the-loop run:
# made exactly as `make run` makes it (nadir-sil, 600 s instead of three
# orbits), it decodes message by message with the generated C types
# (nadir-sil-report) and with the generated Java types found by fingerprint
# the way lcm-spy finds them (NadirLogCheck), and lcm-logplayer replays it
# into a file:// log with nothing lost, and over UDP multicast inside a
# private network namespace when `unshare -n` is allowed.  The run's key
# is private (0700 directory, 0600 file), in no process's argv or
# environment, and removed after the run and on SIGINT.  A log that a
# `make run` left in BUILD/run is checked too.
set -u
b=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { pass=$((pass + 1)); }
no() { fail=$((fail + 1)); echo "FAIL $*"; }
check() { if eval "$1"; then ok; else no "$2"; fi; }
cp_="/usr/share/java/lcm.jar:$b/nadir_types.jar:$b/nadir_lcmtools.jar"

# --- the run ---
"$b/bin/nadir-sil" sim/scenarios/sil_default.scn -o "$tmp/run" --duration 600 \
    >"$tmp/sil.out" 2>"$tmp/sil.err"; rc=$?
check '[ $rc -eq 0 ]' "nadir-sil exit $rc: $(tail -n 5 "$tmp/sil.err")"
log=$tmp/run/sil.lcm
check '[ -s "$log" ]' "no log written"
for f in sil.csv summary.txt plots.gp pointing.png rates.png wheels.png torques.png; do
    check '[ -s "$tmp/run/$f" ]' "nadir-sil did not leave $f"
done
check 'grep -q "^log: .* 0 not decoded$" "$tmp/sil.out"' "summary: $(head -n 1 "$tmp/sil.out")"
check 'grep -q "^settling time (error stays below 0.1 deg) [0-9]* s$" "$tmp/sil.out"' \
    "no settling time: $(grep settling "$tmp/sil.out")"
check '[ $(wc -l <"$tmp/run/sil.csv") -eq 602 ]' "CSV rows: $(wc -l <"$tmp/run/sil.csv") (want header + 601)"

# --- C: every message decodes with the generated types ---
decode_c() {   # LOG OUTDIR -> "states commands reports events undecoded"
    mkdir -p "$2"
    "$b/bin/nadir-sil-report" "$1" "$2" >"$2/out" 2>"$2/err" || echo "report-exit-$?" >>"$2/err"
    sed -n 's/^log: \([0-9]*\) messages: \([0-9]*\) states, \([0-9]*\) wheel commands, \([0-9]*\) wheel reports, \([0-9]*\) events; \([0-9]*\) not decoded$/\1 \2 \3 \4 \5 \6/p' "$2/out"
}
c=$(decode_c "$log" "$tmp/c")
set -- $c 0 0 0 0 0 0
total=$1 states=$2 cmds=$3 reps=$4 evs=$5 undec=$6
check '[ -n "$c" ] && [ $undec -eq 0 ] && [ $states -eq 601 ] && [ $cmds -eq 600 ] && [ $reps -eq 600 ] && [ $evs -gt 0 ]' \
    "C decode: '$c' (want 601 states, 600 commands, 600 reports, events, 0 undecoded)"

# --- Java: lcm-spy's way (class by fingerprint on the class path) ---
java -cp "$cp_" NadirLogCheck "$log" >"$tmp/java.out" 2>"$tmp/java.err"; rc=$?
check '[ $rc -eq 0 ]' "NadirLogCheck exit $rc: $(cat "$tmp/java.err" | head -n 5)"
check 'grep -q "^$total decoded, 0 failed$" "$tmp/java.out"' "Java: $(tail -n 1 "$tmp/java.out") (want $total decoded)"
check 'grep -q "^nadir.fsw_state_t 601$" "$tmp/java.out"' "Java states: $(grep fsw_state "$tmp/java.out")"
check 'grep -q "^nadir.wheel_command_t 600$" "$tmp/java.out"' "Java commands"
check 'grep -q "^nadir.wheel_report_t 600$" "$tmp/java.out"' "Java reports"
check 'grep -q "^nadir.fsw_event_t " "$tmp/java.out"' "Java events"

# --- lcm-logplayer replays it: into a file:// log (no network) ---
lcm-logplayer -s 10 -l "file://$tmp/replay.lcm?mode=w" "$log" >/dev/null 2>"$tmp/play.err"; rc=$?
check '[ $rc -eq 0 ]' "lcm-logplayer exit $rc: $(head -n 3 "$tmp/play.err")"
r=$(decode_c "$tmp/replay.lcm" "$tmp/r")
check '[ "$r" = "$c" ]' "replayed log: '$r', original '$c'"

# --- lcm-logplayer over udpm inside a private namespace, lcm-logger records ---
if unshare -n true 2>/dev/null; then
    # UDP and liblcm's per-subscription queue may drop a few messages of a
    # burst (measured: 0-5 % at these rates), so this checks that the
    # replayed messages all decode and that at least 90 % arrive
    rm -f "$tmp/net.lcm"
    unshare -n sh -c '
        ip link set lo up && ip route add 224.0.0.0/4 dev lo || exit 3
        url="udpm://239.255.76.67:7667?ttl=0"
        lcm-logger -f --lcm-url="$url" "$1/net.lcm" >/dev/null 2>&1 &
        lg=$!
        i=0; while [ ! -e "$1/net.lcm" ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
        sleep 1
        lcm-logplayer -s 0.5 -l "$url" "$2" >/dev/null 2>&1; rc=$?
        sleep 1
        kill -INT $lg; wait $lg
        exit $rc' sh "$tmp" "$log"; rc=$?
    n=$(decode_c "$tmp/net.lcm" "$tmp/n")
    set -- $n 0 0 0 0 0 0
    ntotal=$1 nundec=$6
    check '[ $rc -eq 0 ]' "udpm replay exit $rc"
    check '[ -n "$n" ] && [ $nundec -eq 0 ] && [ $((ntotal * 10)) -ge $((total * 9)) ]' \
        "udpm replay recorded '$n', original '$c'"
else
    echo "SKIP: udpm replay needs \`unshare -n\` (root)"
fi

# --- the run's key: private while it runs, in no argv, gone after it ---
# (nadir-sil runs in its own process group here, so that SIGINT reaches
# it as from a terminal; every pid is one this script started)
# (its own TMPDIR: other runs on the machine make key directories of their own)
mkdir -m 700 "$tmp/keys"
keys_before=$(ls -d "$tmp/keys"/nadir-sil-key-* 2>/dev/null | wc -l); hex=no-key-seen
TMPDIR="$tmp/keys" setsid "$b/bin/nadir-sil" sim/scenarios/sil_default.scn -o "$tmp/krun" --realtime \
    --duration 60 >"$tmp/krun.out" 2>&1 &
spid=$!
i=0; kdir=
while [ $i -lt 100 ] && [ -z "$kdir" ]; do
    sleep 0.05; i=$((i + 1))
    kdir=$(ls -d "$tmp/keys"/nadir-sil-key-* 2>/dev/null | head -n 1)
done
sleep 0.5
if [ -n "$kdir" ] && [ -f "$kdir/cmd.key" ]; then
    check '[ "$(stat -c %a "$kdir")" = 700 ] && [ "$(stat -c %a "$kdir/cmd.key")" = 600 ]' \
        "key modes: $(stat -c %a "$kdir") $(stat -c %a "$kdir/cmd.key")"
    check '[ $(wc -c <"$kdir/cmd.key") -eq 65 ]' "key file size $(wc -c <"$kdir/cmd.key")"
    hex=$(head -c 64 "$kdir/cmd.key")
    leak=0; nproc=0
    for p in $(pgrep -s "$spid" 2>/dev/null); do
        nproc=$((nproc + 1))
        if tr '\0' ' ' <"/proc/$p/cmdline" 2>/dev/null | grep -q "$hex"; then leak=1; fi
        if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -q "$hex"; then leak=1; fi
    done
    check '[ $leak -eq 0 ] && [ $nproc -ge 3 ]' "key in the argv or environment of a process ($nproc seen)"
    check 'grep -q -- "--key-file" /proc/$(pgrep -s "$spid" -f nadir-fsw | head -n 1)/cmdline' \
        "nadir-fsw was not given --key-file"
else
    no "no key directory while nadir-sil runs"
fi
kill -INT -- -"$spid" 2>/dev/null
wait "$spid" 2>/dev/null
sleep 0.2
keys_after=$(ls -d "$tmp/keys"/nadir-sil-key-* 2>/dev/null | wc -l)
check '[ "$keys_after" -le "$keys_before" ] && [ ! -e "$kdir" ]' "key left after SIGINT: $kdir"
grep -q "$hex" "$tmp/krun.out" 2>/dev/null && no "the key appears in nadir-sil's output" || ok
# and after a normal end (the 600 s run above): none left
check '[ ! -e "$kdir" ]' "key directory left"

# --- a log left by `make run` in this build directory (one made with
# the current message types: an older log has other fingerprints) ---
if [ -s "$b/run/sil.lcm" ] && [ ! "$b/run/sil.lcm" -ot "$b/nadir_types.jar" ]; then
    m=$(decode_c "$b/run/sil.lcm" "$tmp/m")
    set -- $m 0 0 0 0 0 0
    mtotal=$1 mstates=$2 mundec=$6
    check '[ -n "$m" ] && [ $mundec -eq 0 ] && [ $mstates -gt 17000 ]' "make run's log: '$m'"
    java -cp "$cp_" NadirLogCheck "$b/run/sil.lcm" >"$tmp/mj.out" 2>&1
    check 'grep -q "^$mtotal decoded, 0 failed$" "$tmp/mj.out"' "make run's log, Java: $(tail -n 1 "$tmp/mj.out")"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
