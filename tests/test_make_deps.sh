#!/bin/sh
# test_make_deps.sh BUILD - the build's promises about itself, checked in a
# copy of the tree (the tree and BUILD are never touched):
#  - plain `make` builds what `make all` builds (not the first rule of an
#    mk/*.mk);
#  - `make help` exits 0 and names every target of the Makefile;
#  - every header an object or program read, public or private, rebuilds it
#    when it changes: for each object of the core, the CLI and the wheel bus,
#    and for three programs, each header of its .d file is made newer in
#    turn; `make -n` must then recompile it, and with the header back to its
#    old time `make -q` must find it up to date.
# Compiled at -O0 in the copy (the rules, not the code, are under test).
set -u
# a make that runs this script must not pass its flags and variables on
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/tally"
ok() { echo ok >>"$tmp/tally"; }
no() { echo no >>"$tmp/tally"; echo "FAIL $*"; }

src=$tmp/src
mkdir -p "$src"
tar -cf - --exclude=./build --exclude=./.git . | tar -xf - -C "$src" || {
    echo "FAIL cannot copy the tree"; echo "0 passed, 1 failed"; exit 1; }
# everything in the copy one day old: a header "changes" by getting the
# current time, and goes back by getting its old time again
old=$(( $(date +%s) - 86400 ))
find "$src" -exec touch -h -d "@$old" {} +
b=$tmp/b
mk() { make --no-print-directory -C "$src" B="$b" CFLAGS=-O0 "$@"; }

# --- the default goal ---------------------------------------------------
mk -n >"$tmp/default.n" 2>&1; rc1=$?
mk -n all >"$tmp/all.n" 2>&1; rc2=$?
if [ $rc1 -eq 0 ] && [ $rc2 -eq 0 ] && cmp -s "$tmp/default.n" "$tmp/all.n"; then ok
else no "plain make (exit $rc1) differs from make all (exit $rc2)"; fi
for t in "$b/libnadir.a" "$b/bin/nadir"; do
    if grep -q -- "-o $t\$\|rcs $t " "$tmp/default.n"; then ok
    else no "plain make does not build $t"; fi
done
echo "plain make: $(grep -c ' -o ' "$tmp/default.n") compile/link commands, as make all"

# --- make help ----------------------------------------------------------
mk help >"$tmp/help" 2>"$tmp/help.err"; rc=$?
if [ $rc -eq 0 ] && [ ! -s "$tmp/help.err" ]; then ok
else no "make help: exit $rc, stderr: $(head -c 200 "$tmp/help.err")"; fi
targets=$(sed -n 's/^\.PHONY: *//p' "$src/Makefile")
n=0
for t in $targets; do
    n=$((n + 1))
    if [ "$t" = all ]; then
        pat='^  make  '
    else
        pat="^  make $t\( \|\$\)"
    fi
    if grep -q "$pat" "$tmp/help"; then ok
    else no "make help does not name make $t"; fi
done
echo "make help: $(wc -l <"$tmp/help") lines, names the $n targets of the Makefile"

# --- header dependencies ------------------------------------------------
objs=""
for f in "$src"/src/core/*.c; do objs="$objs obj/core/$(basename "$f" .c).o"; done
for f in "$src"/src/cli/*.c; do
    [ "$(basename "$f")" = main.c ] && continue
    objs="$objs obj/cli/$(basename "$f" .c).o"
done
for f in "$src"/src/scenario/*.c; do objs="$objs obj/scenario/$(basename "$f" .c).o"; done
[ -f "$src/src/rwbus/rwbus.c" ] && objs="$objs obj/rwbus/rwbus.o"
for f in rw_master can_sock can_wheels; do
    [ -f "$src/src/can/$f.c" ] && objs="$objs obj/can/$f.o"
done
progs="bin/nadir tests/test_vecmath"
[ -f "$src/src/can/rwbus_tool.c" ] && progs="$progs bin/nadir-rwbus"

# shellcheck disable=SC2086
if mk $(for t in $objs $progs; do printf '%s ' "$b/$t"; done) >"$tmp/build.log" 2>&1; then ok
else no "build of the objects under test failed:"; tail -n 20 "$tmp/build.log"; fi

pairs=0; private=0
for t in $objs $progs; do
    d=$b/${t%.o}.d
    if [ ! -f "$d" ]; then no "$t: no dependency file ${d#"$b"/}"; continue; fi
    # the prerequisites of the first rule, headers only (paths are relative
    # to the top of the copy)
    hdrs=$(sed -e '/^$/,$d' -e 's/\\$//' "$d" | tr ' ' '\n' | grep '\.h$' | sort -u)
    if [ -z "$hdrs" ]; then no "$t: its .d names no header"; continue; fi
    if ! mk -q "$b/$t" >/dev/null 2>&1; then no "$t: not up to date after its build"; continue; fi
    for h in $hdrs; do
        pairs=$((pairs + 1))
        case $h in include/nadir/*) ;; *) private=$((private + 1)) ;; esac
        touch "$src/$h"
        if mk -n "$b/$t" 2>/dev/null | grep -q -- "-o $b/$t\$\|-o $b/$t "; then ok
        else no "$t is not rebuilt when $h changes"; fi
        touch -d "@$old" "$src/$h"
        if mk -q "$b/$t" >/dev/null 2>&1; then ok
        else no "$t is out of date with $h back to its old time"; fi
    done
done
echo "header dependencies: $pairs (object, header) pairs, $private of them private headers"
if [ "$private" -gt 0 ]; then ok; else no "no private header was checked"; fi

p=$(grep -c '^ok$' "$tmp/tally"); f=$(grep -c '^no$' "$tmp/tally")
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
