#!/bin/sh
# test_sil_outputs.sh BUILD - nadir-sil writes its run directory's files
# (sil.lcm, sil.csv, summary.txt, plots.gp, *.png) only as regular files
# of a directory that only the user can write: a symbolic link, a fifo or
# a device planted under one of those names is refused and nothing is
# written through it; a directory that others can write is refused.
set -u
b=${1:-build}
sil=$b/bin/nadir-sil
scn=sim/scenarios/sil_default.scn
pass=0; fail=0
ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL $*"; }
if [ ! -x "$sil" ]; then
    echo "FAIL no $sil"; echo "0 passed, 1 failed"; exit 1
fi
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT INT TERM
run() {   # run DIR: a 5 s run in one process (memq://), no namespace
    timeout 120 "$sil" "$scn" -o "$1" --duration 5 --no-netns >"$t/out" 2>&1
}
# a baseline: a fresh directory gets every file, with the user's umask
umask 022
run "$t/fresh"; rc=$?
[ "$rc" -eq 0 ] && ok || bad "fresh run exit $rc: $(tail -3 "$t/out")"
m=$(stat -c %a "$t/fresh/sil.csv" 2>/dev/null)
[ "$m" = 644 ] && ok || bad "sil.csv mode $m with umask 022 (want 644)"
n=0
for name in sil.lcm sil.csv summary.txt plots.gp pointing.png torques.png; do
    for kind in symlink fifo; do
        d="$t/d-$name-$kind"; mkdir -m 700 "$d"
        echo keep > "$t/victim"
        case $kind in
        symlink) ln -s "$t/victim" "$d/$name" ;;
        fifo) mkfifo "$d/$name" ;;
        esac
        run "$d"; rc=$?
        n=$((n + 1))
        [ "$rc" -ne 0 ] && ok || bad "$name as a $kind: exit 0"
        [ "$(cat "$t/victim")" = keep ] && ok || bad "$name as a $kind: victim changed"
        case $kind in
        symlink) [ -L "$d/$name" ] && ok || bad "$name: the link was replaced" ;;
        fifo) [ -p "$d/$name" ] && ok || bad "$name: the fifo was replaced" ;;
        esac
        grep -q "$name" "$t/out" && ok || bad "$name as a $kind: message does not name it: $(tail -2 "$t/out")"
    done
done
# directories others can write, and a file where the directory should be
for mode in 777 770 1777; do
    d="$t/w$mode"; mkdir "$d"; chmod "$mode" "$d"
    run "$d"; rc=$?
    n=$((n + 1))
    [ "$rc" -ne 0 ] && ok || bad "directory mode $mode accepted"
    [ -z "$(ls -A "$d")" ] && ok || bad "directory mode $mode: files written"
done
: > "$t/afile"
run "$t/afile"; rc=$?; n=$((n + 1))
[ "$rc" -ne 0 ] && ok || bad "a regular file as the directory accepted"
# nadir-fsw --log: the same rule for the LCM log it writes
fsw=$b/bin/nadir-fsw
for kind in symlink fifo query; do
    d="$t/log-$kind"; mkdir -m 700 "$d"; echo keep > "$t/victim"
    case $kind in
    symlink) ln -s "$t/victim" "$d/x.lcm"; p="$d/x.lcm" ;;
    fifo) mkfifo "$d/x.lcm"; p="$d/x.lcm" ;;
    query) p="$d/x.lcm?mode=r" ;;
    esac
    timeout 30 "$fsw" "$scn" --insecure --url memq:// --duration 1 --log "$p" >"$t/out" 2>&1
    rc=$?; n=$((n + 1))
    [ "$rc" -ne 0 ] && ok || bad "nadir-fsw --log on a $kind: exit 0"
    [ "$(cat "$t/victim")" = keep ] && ok || bad "nadir-fsw --log on a $kind: victim changed"
    grep -q "cannot write the LCM log" "$t/out" && ok || bad "nadir-fsw --log on a $kind: $(tail -1 "$t/out")"
done
timeout 30 "$fsw" "$scn" --insecure --url memq:// --duration 1 --log "$t/fresh/f.lcm" >"$t/out" 2>&1 \
    && [ -s "$t/fresh/f.lcm" ] && ok || bad "nadir-fsw --log on a new file: $(tail -1 "$t/out")"
echo "sil outputs: $n hostile targets tried"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
