#!/bin/sh
# misra.sh WORKDIR DIR... - the MISRA C:2012 addon of cppcheck over DIR,
# counted by rule and by file (WORKDIR/report.txt, the findings in
# WORKDIR/findings.txt).  Every rule that fires must have its deviation
# written in docs/flight-readiness.md (a table row "| R.N | ..." in the
# section "MISRA C:2012 deviations"); a rule without one fails.
# Prints "N passed, N failed" (one check per rule that fires).
set -u
w=$1; shift
CPPCHECK=${CPPCHECK:-cppcheck}
doc=docs/flight-readiness.md
# a fresh build directory: cppcheck's cache of an earlier tree can report
# whole-program rules (8.5) from files as they were
rm -rf "$w/build"
mkdir -p "$w/build"
"$CPPCHECK" -q --std=c99 --addon=misra --inline-suppr --cppcheck-build-dir="$w/build" \
    -Iinclude -D__GNUC__ --template='{file}:{line}: {id}' "$@" >"$w/findings.txt" 2>&1
grep -E 'misra-c2012-[0-9]+\.[0-9]+' "$w/findings.txt" \
    | sed -E 's/^([^:]+):[0-9]+: misra-c2012-([0-9]+\.[0-9]+).*/\2 \1/' >"$w/pairs.txt"
{
    echo "MISRA C:2012 addon findings ($("$CPPCHECK" --version)), $*"
    echo
    echo "by rule:"
    cut -d' ' -f1 "$w/pairs.txt" | sort | uniq -c | sort -k2,2V
    echo
    echo "by rule and file:"
    sort "$w/pairs.txt" | uniq -c | sort -k2,2 -k1,1nr
} >"$w/report.txt"
cat "$w/report.txt"
pass=0; fail=0
# the justified rules: table rows of the deviations section
just=$(awk '/^## MISRA C:2012 deviations/ {on = 1; next} /^## / {on = 0}
            on && /^\| *[0-9]+\.[0-9]+ *\|/ {gsub(/[| ]/, "", $2); print $2}' FS='|' "$doc" 2>/dev/null)
for r in $(cut -d' ' -f1 "$w/pairs.txt" | sort -u); do
    if echo "$just" | grep -qx "$r"; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1)); echo "FAIL rule $r fires and has no deviation in $doc"
    fi
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
