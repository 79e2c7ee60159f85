#!/bin/sh
# test_cli_sil_scn.sh BUILD - `nadir propagate` and SIL scenarios, and its
# progress line:
#  - sim/scenarios/sil_default.scn runs (exit 0) with one note on stderr
#    that names the count of sil_ keys (grep of the file) and the line of
#    the first; its CSV equals that of the same scenario without the sil_
#    lines, byte for byte (the keys change nothing);
#  - a sil_ key is still refused when it is malformed as a line (no '='),
#    and a non-sil_ unknown key is refused as before;
#  - on a terminal (script(1) gives stderr a pty) stderr shows the
#    percentage, rising to 100 %, then erased; off a terminal stderr stays
#    empty (no note, no progress) for a plain scenario.
set -u
b=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/tally"
ok() { echo ok >>"$tmp/tally"; }
no() { echo no >>"$tmp/tally"; echo "FAIL $*"; }
check() { if eval "$1"; then ok; else no "$2"; fi; }
x=$b/bin/nadir
scn=sim/scenarios/sil_default.scn

# a short copy: 600 s instead of three orbits
sed 's/^duration_s = .*/duration_s = 600/' "$scn" >"$tmp/sil.scn"
grep -v '^sil_' "$tmp/sil.scn" >"$tmp/plain.scn"
n_sil=$(grep -c '^sil_' "$tmp/sil.scn")
first=$(grep -n '^sil_' "$tmp/sil.scn" | head -n 1 | cut -d: -f1)
"$x" propagate "$tmp/sil.scn" -o "$tmp/sil.csv" 2>"$tmp/e"; rc=$?
echo "stderr: $(cat "$tmp/e")"
check '[ $rc -eq 0 ]' "sil scenario: exit $rc: $(head -c 300 "$tmp/e")"
check '[ "$(wc -l <"$tmp/e")" -eq 1 ] && grep -q "sil.scn:$first: note: $n_sil sil_ keys ignored" "$tmp/e"' \
    "the note (want line $first, $n_sil keys): $(cat "$tmp/e")"
"$x" propagate "$tmp/plain.scn" -o "$tmp/plain.csv" 2>"$tmp/e2"; rc=$?
check '[ $rc -eq 0 ] && [ ! -s "$tmp/e2" ]' "plain scenario: exit $rc, stderr $(head -c 200 "$tmp/e2")"
check 'cmp -s "$tmp/sil.csv" "$tmp/plain.csv"' "the sil_ keys changed the result"
echo "rows: $(wc -l <"$tmp/sil.csv")"

# still refused
printf 'sil_state_hz\n' >>"$tmp/plain.scn"
"$x" propagate "$tmp/plain.scn" -o "$tmp/o.csv" 2>"$tmp/e"; rc=$?
check '[ $rc -ne 0 ] && grep -q "expected .key = value." "$tmp/e" && [ ! -e "$tmp/o.csv" ]' \
    "sil_ line without '=': exit $rc: $(cat "$tmp/e")"
grep -v '^sil_' "$tmp/sil.scn" >"$tmp/plain.scn"
printf 'silx_state_hz = 1\n' >>"$tmp/plain.scn"
"$x" propagate "$tmp/plain.scn" -o "$tmp/o.csv" 2>"$tmp/e"; rc=$?
check '[ $rc -ne 0 ] && grep -q "unknown key .silx_state_hz." "$tmp/e"' "unknown key: exit $rc: $(cat "$tmp/e")"

# progress, on a terminal only
grep -v '^sil_' "$tmp/sil.scn" >"$tmp/plain.scn"
if command -v script >/dev/null 2>&1; then
    script -qec "$x propagate $tmp/plain.scn -o $tmp/tty.csv" /dev/null >"$tmp/tty" 2>&1 </dev/null; rc=$?
    tr '\r' '\n' <"$tmp/tty" | grep -o '[0-9]*%' >"$tmp/pcts"
    n=$(wc -l <"$tmp/pcts")
    echo "on a terminal: $n progress updates, last $(tail -n 1 "$tmp/pcts")"
    check '[ $rc -eq 0 ] && [ "$n" -ge 50 ] && [ "$(tail -n 1 "$tmp/pcts")" = "100%" ]' \
        "progress on a tty: exit $rc, $n updates, last '$(tail -n 1 "$tmp/pcts")'"
    check 'sort -n -c "$tmp/pcts" 2>/dev/null' "progress not rising"
    check 'tail -c 8 "$tmp/tty" | od -c | grep -q "\\\\r 033   \\[   K"' "progress line not erased at the end: $(tail -c 20 "$tmp/tty" | od -c | head -n 2)"
    check 'cmp -s "$tmp/tty.csv" "$tmp/plain.csv"' "the CSV differs on a tty"
else
    no "script(1) is missing (util-linux)"
fi
check '[ ! -s "$tmp/e2" ]' "off a terminal stderr had: $(head -c 200 "$tmp/e2")"

p=$(grep -c ok "$tmp/tally"); f=$(grep -c no "$tmp/tally")
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
