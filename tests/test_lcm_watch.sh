#!/bin/sh
# test_lcm_watch.sh BUILD - `make watch` without a display:
#  - `make -n watch` gives lcm-spy and the run one and the same URL, with
#    ttl=0;
#  - inside a private network namespace (unshare -n, loopback only, the
#    multicast route of the namespace), `make watch` with lcm-logger as the
#    viewer (WATCH_SPY) records what lcm-spy would see: the run's states
#    arrive live on that URL at the scenario's 1 Hz (measured spacing of the
#    wall-clock stamps logged), with its wheel commands, reports, events;
#  - refused before anything starts (exit 2, no run directory made): a URL
#    whose ttl would leave the machine, a URL that is not a shared bus
#    (file://), and lcm-spy without a display.
set -u
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
b=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/tally"
ok() { echo ok >>"$tmp/tally"; }
no() { echo no >>"$tmp/tally"; echo "FAIL $*"; }
check() { if eval "$1"; then ok; else no "$2"; fi; }
finish() {
    p=$(grep -c ok "$tmp/tally"); f=$(grep -c no "$tmp/tally")
    echo "$p passed, $f failed"; [ "$f" -eq 0 ]; exit $?
}
if [ ! -x "$b/bin/nadir-sil" ]; then
    echo "skip: no $b/bin/nadir-sil (LCM not built)"; finish
fi
mk() { make --no-print-directory B="$b" "$@"; }

# --- one URL for both --------------------------------------------------------
# (the recipe's last command; make -n may list others before it)
mk -n watch >"$tmp/n" 2>&1
cmd=$(tr -d '\\\n' <"$tmp/n" | sed -n 's/.*\(LCM_JAR=[^ ]* JCHART_JAR=[^ ]* sh tools\/watch.sh\)/\1/p')
check '[ -n "$cmd" ]' "make -n watch: $(head -n 5 "$tmp/n")"
# the same command with -n: the viewer's and the run's lines
eval "$(echo "$cmd" | sed 's|sh tools/watch.sh|sh tools/watch.sh -n|')" >"$tmp/dry" 2>&1
u_spy=$(sed -n 's/^viewer: .* --lcm-url=\([^ ]*\)$/\1/p' "$tmp/dry")
u_run=$(sed -n 's/^run: .* --url \([^ ]*\).*/\1/p' "$tmp/dry")
echo "viewer URL '$u_spy', run URL '$u_run'"
check '[ -n "$u_spy" ] && [ "$u_spy" = "$u_run" ]' "URLs differ: $(cat "$tmp/dry")"
check 'echo "$u_run" | grep -q "^udpm://.*ttl=0"' "the URL is not udpm with ttl=0: $u_run"
check 'grep -q "^viewer: java .*lcm.spy.Spy" "$tmp/dry"' "the viewer is not lcm-spy: $(cat "$tmp/dry")"

# --- refused before anything runs -------------------------------------------
for u in 'udpm://239.255.76.67:7667?ttl=1' 'udpm://239.255.76.67:7667' "file://$tmp/x.lcm"; do
    mk watch WATCH_URL="$u" RUN_ARGS="--duration 2" B="$b" >"$tmp/o" 2>&1; rc=$?
    check '[ $rc -ne 0 ] && grep -q "watch.sh: " "$tmp/o"' "WATCH_URL=$u: exit $rc: $(tail -n 3 "$tmp/o")"
done
env -u DISPLAY -u WAYLAND_DISPLAY sh tools/watch.sh "$b" sim/scenarios/sil_default.scn \
    "$tmp/nodisp" 'udpm://239.255.76.67:7667?ttl=0' --duration 2 >"$tmp/o" 2>&1; rc=$?
check '[ $rc -eq 2 ] && grep -q "needs a display" "$tmp/o" && [ ! -e "$tmp/nodisp" ]' \
    "no display: exit $rc: $(tail -n 2 "$tmp/o")"

# --- live, inside a private namespace ------------------------------------
if ! unshare -n true 2>/dev/null; then
    echo "SKIP: the live part needs \`unshare -n\` (root)"; finish
fi
if ! command -v lcm-logger >/dev/null 2>&1; then
    no "lcm-logger is missing (liblcm-bin)"; finish
fi
unshare -n sh -c '
    ip link set lo up && ip route add 224.0.0.0/4 dev lo || exit 3
    make --no-print-directory B="$1" WATCH_DIR="$2/run" watch WATCH_SPY="lcm-logger -f $2/seen.lcm" \
        WATCH_SPY_START_S=1 RUN_ARGS="--duration 6"' sh "$b" "$tmp" >"$tmp/watch.out" 2>&1; rc=$?
check '[ $rc -eq 0 ]' "make watch in a namespace: exit $rc: $(tail -n 8 "$tmp/watch.out")"
mkdir -p "$tmp/seen"
"$b/bin/nadir-sil-report" "$tmp/seen.lcm" "$tmp/seen" >"$tmp/rep" 2>&1
head -n 1 "$tmp/rep"
n_state=$(sed -n 's/^log: [0-9]* messages: \([0-9]*\) states.*/\1/p' "$tmp/rep")
n_cmd=$(sed -n 's/^log: .* states, \([0-9]*\) wheel commands.*/\1/p' "$tmp/rep")
n_undec=$(sed -n 's/.*; \([0-9]*\) not decoded$/\1/p' "$tmp/rep")
check '[ "${n_state:-0}" -ge 6 ] && [ "${n_state:-0}" -le 8 ]' "states seen live: '$n_state' (want 7 for 6 s at 1 Hz)"
# the pace: wall-clock spacing of the states in the viewer's log (with
# examples/read_log.py: the venv and the Python types of make python-example)
mk "$b/py/stamp" "$b/lcmgen/python.stamp" >"$tmp/py.log" 2>&1 || no "venv: $(tail -n 5 "$tmp/py.log")"
if [ -x "$b/py/bin/python" ] && [ -d "$b/lcmgen/python" ]; then
    PYTHONPATH="$b/lcmgen/python" "$b/py/bin/python" examples/read_log.py "$tmp/seen.lcm" \
        --csv "$tmp/seen.csv" >"$tmp/py" 2>&1
    sp=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "log_utime_us") c = i; next }
             { if (p != "") { d = ($c - p) * 1e-6; s += d; n++; if (d > mx) mx = d; if (mn == "" || d < mn) mn = d }
               p = $c }
             END { if (n) printf "%.4f %.4f %.4f", s / n, mn, mx }' "$tmp/seen.csv")
    echo "wall spacing of the states seen (mean min max, s): $sp"
    mean=${sp%% *}
    check 'awk -v m="$mean" "BEGIN { exit !(m > 0.9 && m < 1.1) }"' "states not at 1 Hz of wall time: $sp"
else
    no "no venv at $b/py (make python-example's)"
fi
# not decoded: liblcm's LCM_SELF_TEST messages on udpm (one per process
# that opened the URL: lcm-spy shows them as a row of their own)
n_self=$(PYTHONPATH="$b/lcmgen/python" "$b/py/bin/python" -c '
import lcm, sys
print(sum(1 for e in lcm.EventLog(sys.argv[1], "r") if e.channel == "LCM_SELF_TEST"))' "$tmp/seen.lcm" 2>/dev/null)
echo "LCM_SELF_TEST messages seen: ${n_self:-?}"
check '[ "${n_cmd:-0}" -ge 5 ] && [ "${n_undec:-1}" -eq "${n_self:--1}" ]' "commands '$n_cmd', undecoded '$n_undec', LCM_SELF_TEST '$n_self'"
finish
