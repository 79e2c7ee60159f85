#!/bin/sh
# test_python_example.sh BUILD - examples/read_log.py, through the one
# command users run (make python-example), on a log this test makes:
#  - a 30 s SIL run (nadir-sil --no-netns: one process on memq://) writes
#    its log; read_log.py reads it into pandas: one row per state, the sim
#    time 0..30 s at the scenario's 1 Hz, the first pointing error the
#    scenario's 10 deg, and the last one equal (to the 1e-6 deg the CSV
#    prints) to the last line of the run's own sil.csv (nadir-sil-report,
#    the C decoder of the same log);
#  - its --csv has the same number of rows;
#  - what is not a log is refused, and nothing hangs: /dev/zero and a FIFO
#    (not a regular file: exit 2), a missing file (2), an empty file, a
#    CSV and a log without states (exit 1, "no NADIR_STATE message").
# Needs the LCM programs (mk/lcm.mk) and PyPI for the lcm module (a venv
# under BUILD/py).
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

"$b/bin/nadir-sil" sim/scenarios/sil_default.scn -o "$tmp/run" --no-netns --duration 30 \
    >"$tmp/sil.log" 2>&1; rc=$?
check '[ $rc -eq 0 ] && [ -s "$tmp/run/sil.lcm" ]' "nadir-sil: exit $rc: $(tail -n 5 "$tmp/sil.log")"

make --no-print-directory B="$b" python-example LOG="$tmp/run/sil.lcm" >"$tmp/out" 2>&1; rc=$?
cat "$tmp/out" | grep -v '^PYTHONPATH=\|pip install\|venv\|^touch\|^rm -rf'
check '[ $rc -eq 0 ]' "make python-example: exit $rc: $(tail -n 10 "$tmp/out")"
check 'grep -q "^states: 31 rows x [0-9]* columns" "$tmp/out"' "rows: $(grep '^states' "$tmp/out")"
check 'grep -q "^sim time: 0.000 .. 30.000 s" "$tmp/out"' "span: $(grep '^sim time' "$tmp/out")"
check 'grep -q "^state rate: 1.000 Hz" "$tmp/out"' "rate: $(grep '^state rate' "$tmp/out")"
first=$(sed -n 's/^pointing error: first \([0-9.]*\) deg.*/\1/p' "$tmp/out")
last=$(sed -n 's/^pointing error: .* last \([0-9.]*\) deg.*/\1/p' "$tmp/out")
csv_last=$(tail -n 1 "$tmp/run/sil.csv" | cut -d, -f3)
echo "pointing error: pandas first $first last $last deg; sil.csv last $csv_last deg"
check '[ "$first" = "10.000000" ]' "first pointing error $first"
check 'awk -v a="$last" -v c="$csv_last" "BEGIN { d = a - c; exit !(a != \"\" && d < 1e-6 && d > -1e-6) }"' \
    "last pointing error $last vs sil.csv $csv_last"

# --csv, called as the docs show it (the make rule's command)
py="$b/py/bin/python"
run() { PYTHONPATH="$b/lcmgen/python" timeout 60 "$py" examples/read_log.py "$@"; }
run "$tmp/run/sil.lcm" --csv "$tmp/states.csv" >"$tmp/o" 2>&1; rc=$?
n=$(wc -l <"$tmp/states.csv" 2>/dev/null || echo 0)
check '[ $rc -eq 0 ] && [ "$n" -eq 32 ]' "--csv: exit $rc, $n lines (want 32)"

# what is not a log
mkfifo "$tmp/fifo"
: >"$tmp/empty"
for case in "2 /dev/zero" "2 $tmp/fifo" "2 $tmp/missing.lcm" "1 $tmp/empty" "1 $tmp/run/sil.csv"; do
    want=${case%% *}; f=${case#* }
    run "$f" >"$tmp/o" 2>"$tmp/e"; rc=$?
    check '[ $rc -eq "$want" ] && [ -s "$tmp/e" ] && ! grep -q Traceback "$tmp/e"' \
        "$f: exit $rc (want $want): $(head -c 300 "$tmp/e")"
    echo "$f: exit $rc: $(head -n 1 "$tmp/e")"
done
run "$tmp/run/sil.lcm" --channel NO_SUCH >"$tmp/o" 2>"$tmp/e"; rc=$?
check '[ $rc -eq 1 ] && grep -q "no NO_SUCH message" "$tmp/e"' "--channel NO_SUCH: exit $rc"
finish
