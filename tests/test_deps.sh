#!/bin/sh
# test_deps.sh BUILD - the layers point one way (tools/check-deps.py):
# core <- adapter <- {scenario, wheel, rwbus, clock} <- {cli, can, lcm} <- fsw
# <- sim.
#  - The tree as it is: no include and no archive of BUILD goes the wrong
#    way; the graph found is printed.
#  - The check is shown to catch each kind of violation: in a copy of the
#    tree one wrong-way include is planted at a time (upward, sideways, a
#    core-private header, a "../" path, a header no module holds), and in a
#    copy of the archives one wrong object or symbol at a time; each must
#    fail, naming the planted file (and line) or archive.
set -u
b=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/tally"
ok() { echo ok >>"$tmp/tally"; }
no() { echo no >>"$tmp/tally"; echo "FAIL $*"; }
py=${PYTHON:-python3}

# --- the tree as it is --------------------------------------------------
if "$py" tools/check-deps.py --build "$b" >"$tmp/clean.log" 2>&1; then ok
else no "the tree has wrong-way dependencies:"; grep WRONG "$tmp/clean.log"; fi
cat "$tmp/clean.log"
for m in scenario cli can lcm fsw sim; do
    if grep -q "^  $m  *-> " "$tmp/clean.log"; then ok; else no "graph names no use by $m"; fi
done
for a in libnadir.a libnadir_scenario.a libnadir_cli.a libnadir_rwbus.a libnadir_can.a; do
    if [ -f "$b/$a" ]; then ok; else no "$b/$a not built"; fi
done

# --- planted includes ----------------------------------------------------
copy() {
    rm -rf "$tmp/t"; mkdir -p "$tmp/t"
    cp -R src sim include examples "$tmp/t/"
}
# plant FILE LINE-TEXT EXPECT: append LINE-TEXT to the copy's FILE, the
# check must fail with a WRONG-WAY line naming FILE and the line and EXPECT
plant() {
    copy
    printf '%s\n' "$2" >>"$tmp/t/$1"
    ln=$(wc -l <"$tmp/t/$1" | tr -d ' ')
    "$py" tools/check-deps.py --root "$tmp/t" >"$tmp/p.log" 2>&1; rc=$?
    if [ $rc -eq 1 ] && grep -q "^WRONG-WAY $1:$ln: .*$3" "$tmp/p.log"; then ok
        echo "refused: $(grep "^WRONG-WAY $1:$ln" "$tmp/p.log" | head -n 1)"
    else no "planted '$2' in $1 (exit $rc) not refused as '$3':"; tail -n 3 "$tmp/p.log"; fi
}
plant src/can/rw_master.c  '#include "fsw.h"'            'can may not use fsw'
plant src/can/can_wheels.h '#include "bridge.h"'         'can may not use lcm'
plant src/lcm/bridge.h     '#include "../fsw/wheels.h"'  'a path out of its directory'
plant src/lcm/bridge.c     '#include "wheels.h"'         'lcm may not use fsw'
plant src/lcm/netns.c      '#include "rwbus.h"'          'lcm may not use rwbus'
plant src/fsw/fsw.c        '#include "ctrl.h"'           'fsw may not use sim'
plant src/fsw/silcfg.c     '#include "commands.h"'       'fsw may not use cli'
plant src/cli/frames.c     '#include "body_impl.h"'      'private to the core'
plant src/cli/propagate.c  '#include "rw_master.h"'      'cli may not use can'
plant src/scenario/input.c '#include "commands.h"'       'scenario may not use cli'
plant src/wheel/wheel_if.h '#include "can_wheels.h"'     'wheel may not use can'
plant src/rwbus/rwbus.h    '#include "rw_master.h"'      'rwbus may not use can'
plant src/rwbus/rwbus_link.h '#include "wheel_if.h"'     'rwbus may not use wheel'
plant src/clock/host_clock.c '#include "nadir/status.h"' 'clock may not use core'
plant src/adapter/adapter_errno.h '#include "scenario.h"' 'adapter may not use scenario'
plant src/core/prop.c      '#include "scenario.h"'       'core may not use scenario'
plant include/nadir/prop.h '#include "wheel_if.h"'       'core may not use wheel'
plant examples/propagate.c '#include "scenario.h"'       'examples may not use scenario'
plant src/can/rwbus_tool.c '#include "no_such_header.h"' 'no module holds it'
# a header two modules hold (the emulator includes can_sock.h)
copy; cp "$tmp/t/src/can/can_sock.h" "$tmp/t/src/lcm/can_sock.h"
"$py" tools/check-deps.py --root "$tmp/t" >"$tmp/p.log" 2>&1; rc=$?
if [ $rc -eq 1 ] && grep -q '^WRONG-WAY sim/rw_emu/main.c:[0-9]*: #include "can_sock.h": ambiguous' "$tmp/p.log"; then ok
else no "a header held by two modules (exit $rc) not refused"; fi

# --- planted archives ----------------------------------------------------
if [ -f "$b/libnadir_can.a" ] && [ -f "$b/obj/fsw/wheels.o" ] && [ -f "$b/obj/sim/ctrl/ctrl.o" ]; then
    # arch_plant ARCHIVE OBJECT EXPECT
    arch_plant() {
        rm -rf "$tmp/b"; mkdir -p "$tmp/b"; cp "$b"/lib*.a "$tmp/b/"
        ar q "$tmp/b/$1" "$2"
        "$py" tools/check-deps.py --build "$tmp/b" >"$tmp/p.log" 2>&1; rc=$?
        if [ $rc -eq 1 ] && grep -q "^WRONG-WAY $1: .*$3" "$tmp/p.log"; then ok
            echo "refused: $(grep "^WRONG-WAY $1: .*$3" "$tmp/p.log" | head -n 1)"
        else no "$2 in $1 (exit $rc) not refused as '$3':"; tail -n 3 "$tmp/p.log"; fi
    }
    arch_plant libnadir_fsw.a "$b/obj/sim/ctrl/ctrl.o" 'holds ctrl.o, not a source of fsw'
    arch_plant libnadir_can.a "$b/obj/fsw/wheels.o"    'holds wheels.o, not a source of can'
    # an object of can's own name that calls up into fsw and sideways into lcm
    printf 'void fsw_wheels_close(void *w);\nint nadir_lcm_only_loopback(void);\nint up(void);\nint up(void) { fsw_wheels_close(0); return nadir_lcm_only_loopback(); }\n' >"$tmp/rw_master.c"
    cc -c "$tmp/rw_master.c" -o "$tmp/rw_master.o"
    arch_plant libnadir_can.a "$tmp/rw_master.o" 'takes fsw_wheels_close from libnadir_fsw.a'
    arch_plant libnadir_can.a "$tmp/rw_master.o" 'takes nadir_lcm_only_loopback from libnadir_lcm.a'
    printf 'int cmd_frames(int argc, char **argv);\nint up(void);\nint up(void) { return cmd_frames(0, 0); }\n' >"$tmp/scenario.c"
    cc -c "$tmp/scenario.c" -o "$tmp/scenario.o"
    arch_plant libnadir_scenario.a "$tmp/scenario.o" 'takes cmd_frames from libnadir_cli.a'
else
    echo "SKIP archive plants: no LCM/CAN build in $b"
fi

p=$(grep -c '^ok$' "$tmp/tally"); f=$(grep -c '^no$' "$tmp/tally")
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
