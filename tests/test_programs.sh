#!/bin/sh
# test_programs.sh BUILD - the conventions every program of nadir keeps:
#  - `PROG --version` prints "PROG MAJOR.MINOR.PATCH" (the numbers of
#    include/nadir/version.h) on stdout, nothing on stderr, exit 0;
#  - `PROG --help` (and -h) prints its usage on stdout, nothing on stderr,
#    exit 0, and the usage names --version and --help;
#  - no arguments, or an unknown option: the usage on stderr, exit 2;
#  - every program in BUILD/bin is one of the list (a new program must be
#    added here, to `make install` and to man/);
#  - nadir-fsw and nadir-ctrl share one argument parser (src/lcm/lcmopt.c):
#    every class of bad value (missing, empty, zero, negative, NaN, Inf,
#    beyond the range, trailing junk, fraction for a whole number, a
#    second positional, an unknown option) exits 2 before anything runs,
#    with the option's name on stderr and nothing on stdout;
#  - nadir-rw-emu, nadir-rwbus master and nadir-fsw --wheels can: on a CAN
#    interface that is not there (or a kernel without CAN) say what to do:
#    modprobe vcan.
set -u
b=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/tally"
ok() { echo ok >>"$tmp/tally"; }
no() { echo no >>"$tmp/tally"; echo "FAIL $*"; }

progs="nadir nadir-fsw nadir-ctrl nadir-sil nadir-sil-report nadir-rwbus nadir-rw-emu"
maj=$(sed -n 's/^#define NADIR_VERSION_MAJOR \([0-9]*\)$/\1/p' include/nadir/version.h)
min=$(sed -n 's/^#define NADIR_VERSION_MINOR \([0-9]*\)$/\1/p' include/nadir/version.h)
pat=$(sed -n 's/^#define NADIR_VERSION_PATCH \([0-9]*\)$/\1/p' include/nadir/version.h)
ver="$maj.$min.$pat"
str=$(sed -n 's/^#define NADIR_VERSION_STRING "\(.*\)"$/\1/p' include/nadir/version.h)
if [ -n "$maj" ] && [ "$str" = "$ver" ]; then ok
else no "version.h: macros $ver, string '$str'"; fi
echo "version $ver"

for p in $progs; do
    x=$b/bin/$p
    if [ ! -x "$x" ]; then
        # the LCM programs are built only where LCM is (mk/lcm.mk)
        echo "skip $p: not built"; continue
    fi
    "$x" --version >"$tmp/o" 2>"$tmp/e"; rc=$?
    if [ $rc -eq 0 ] && [ "$(cat "$tmp/o")" = "$p $ver" ] && [ ! -s "$tmp/e" ]; then
        ok; echo "$p --version: $(cat "$tmp/o")"
    else no "$p --version: exit $rc, stdout '$(head -c 200 "$tmp/o")', stderr '$(head -c 200 "$tmp/e")'"; fi
    for h in --help -h; do
        "$x" $h >"$tmp/o" 2>"$tmp/e"; rc=$?
        if [ $rc -eq 0 ] && head -n 1 "$tmp/o" | grep -q "^usage: $p " && [ ! -s "$tmp/e" ] \
           && grep -q -- '--version' "$tmp/o" && grep -q -- '--help' "$tmp/o"; then
            ok; echo "$p $h: $(wc -l <"$tmp/o") lines on stdout"
        else no "$p $h: exit $rc, stdout '$(head -c 200 "$tmp/o")', stderr '$(head -c 200 "$tmp/e")'"; fi
    done
    for args in "" "--no-such-option"; do
        # shellcheck disable=SC2086
        "$x" $args >"$tmp/o" 2>"$tmp/e" </dev/null; rc=$?
        if [ $rc -eq 2 ] && grep -q "usage: $p " "$tmp/e" && [ ! -s "$tmp/o" ]; then ok
        else no "$p '$args': exit $rc (want 2, usage on stderr), stdout '$(head -c 200 "$tmp/o")'"; fi
    done
done

# every program built is in the list
for x in "$b"/bin/*; do
    [ -f "$x" ] && [ -x "$x" ] || continue
    n=$(basename "$x")
    case " $progs " in
    *" $n "*) ok ;;
    *) no "$x is a program this test (and make install, man/) does not know" ;;
    esac
done

# --- the shared parser of nadir-fsw and nadir-ctrl -------------------------
scn=sim/scenarios/sil_default.scn
n_bad=0
bad() { # PROG NAME ARGS...: exit 2, NAME on stderr, stdout empty
    p=$1; name=$2; shift 2
    # memq:// first: were a bad value taken, the run stays in the process
    "$b/bin/$p" --url memq:// "$@" >"$tmp/o" 2>"$tmp/e" </dev/null; rc=$?
    n_bad=$((n_bad + 1))
    if [ $rc -eq 2 ] && grep -q -- "$name" "$tmp/e" && [ ! -s "$tmp/o" ]; then ok
    else no "$p $*: exit $rc (want 2 naming '$name'), stderr '$(head -c 200 "$tmp/e")'"; fi
}
if [ -x "$b/bin/nadir-fsw" ] && [ -x "$b/bin/nadir-ctrl" ]; then
    for opt in --rate --duration --wheels-wait --lockstep-wait-ms; do
        for v in "" 0 -1 -0 nan NaN inf -inf 1e400 1x " 5" "5 " +5 0x 0x1p3 '1e13' 5e6e; do
            bad nadir-fsw "$opt" "$scn" --insecure "$opt" "$v"
        done
        bad nadir-fsw "$opt" "$scn" --insecure "$opt"
    done
    bad nadir-fsw --wheels-wait "$scn" --insecure --wheels-wait 3601
    bad nadir-fsw --lockstep-wait-ms "$scn" --insecure --lockstep-wait-ms 1.5
    bad nadir-fsw --lockstep-wait-ms "$scn" --insecure --lockstep-wait-ms 600001
    for p in nadir-fsw nadir-ctrl; do
        for o in --url --chan-state --chan-cmd --chan-status --chan-event --key-file; do
            bad $p "$o" "$scn" --insecure "$o"
        done
        bad $p --chan-state "$scn" --insecure --chan-state ""
        bad $p --chan-cmd "$scn" --insecure --chan-cmd \
            "$(printf '%0100d' 0)"
        bad $p "second.scn" "$scn" --insecure second.scn
        bad $p "--bogus" "$scn" --insecure --bogus
        bad $p "-" "$scn" --insecure -
        bad $p --key-file "$scn" --key-file /dev/zero
        bad $p --key-file "$scn" --key-file /nonexistent/key
        bad $p "no scenario" --insecure
    done
    echo "$n_bad bad command lines refused"
    # and good values still run the parser through to the scenario: a
    # missing scenario file is the first thing refused after it
    "$b/bin/nadir-fsw" "$tmp/none.scn" --url memq:// --insecure --rate 10 --duration 1e3 \
        --lockstep-wait-ms 2000 --wheels-wait 3600 --realtime --lockstep \
        --progress -v >"$tmp/o" 2>"$tmp/e" </dev/null; rc=$?
    if [ $rc -eq 2 ] && grep -q "none.scn" "$tmp/e"; then ok
    else no "good options: exit $rc, stderr '$(head -c 300 "$tmp/e")'"; fi
fi

# --- nadir-rwbus decode: the log's timestamps, enum names -----------------
rb=$b/bin/nadir-rwbus
"$rb" sample >"$tmp/s.log" && "$rb" decode "$tmp/s.log" >"$tmp/s.dec" 2>/dev/null
n_s=$(wc -l <"$tmp/s.log")
n_same=$(awk 'NR == FNR { t[FNR] = $1; next } t[$1] == $2 { n++ } END { print n + 0 }' \
         "$tmp/s.log" "$tmp/s.dec")
echo "decode: $n_same of $n_s sample frames keep their timestamp"
if [ "$n_s" -gt 100 ] && [ "$n_same" -eq "$n_s" ]; then ok; else no "decode timestamps: $n_same of $n_s"; fi
n_enum=$(grep -c 'Mode=\(Idle\|Speed\|Torque\|Brake\)([0-3]) ' "$tmp/s.dec")
n_hb=$(grep -c 'NmtState=\(BootUp\|Stopped\|Operational\|PreOperational\)(' "$tmp/s.dec")
echo "decode: $n_enum Mode and $n_hb NmtState values by name"
if [ "$n_enum" -gt 10 ] && [ "$n_hb" -gt 3 ]; then ok; else no "enum names: $n_enum Mode, $n_hb NmtState"; fi
# forged timestamps are not copied through
f181=$(grep -m 1 ' 181#' "$tmp/s.log" | cut -d' ' -f3)
{ echo "(1.2.3) vcan0 $f181"; echo "($(printf '%050d' 7)) vcan0 $f181"; echo "(12a) vcan0 $f181"
  echo "() vcan0 $f181"; echo "(17028.5) vcan0 $f181"; } >"$tmp/forged.log"
"$rb" decode "$tmp/forged.log" 2>/dev/null | cut -d' ' -f2 | tr '\n' ' ' >"$tmp/o"
if [ "$(cat "$tmp/o")" = "(-) (-) (-) (-) (17028.5) " ]; then ok
else no "forged timestamps: $(cat "$tmp/o")"; fi

# --- a CAN interface that is not there says what to do -------------------
# (here the kernel may have no CAN at all, or no such interface: either
# way the message names modprobe vcan)
can_hint() { # NAME CMD...
    name=$1; shift
    timeout 20 "$@" >"$tmp/o" 2>"$tmp/e" </dev/null; rc=$?
    echo "$name: exit $rc: $(tail -n 1 "$tmp/e")"
    if [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -q "modprobe vcan" "$tmp/e"; then ok
    else no "$name on a missing CAN interface: exit $rc, stderr '$(head -c 300 "$tmp/e")'"; fi
}
can_hint nadir-rw-emu "$b/bin/nadir-rw-emu" -i nadirnone0 --duration 1
can_hint "nadir-rwbus master" "$b/bin/nadir-rwbus" master nadirnone0 --duration 0.1
[ -x "$b/bin/nadir-fsw" ] && can_hint "nadir-fsw --wheels can:" "$b/bin/nadir-fsw" "$scn" \
    --url memq:// --insecure --wheels can:nadirnone0 --wheels-wait 1 --duration 1

p=$(grep -c ok "$tmp/tally"); f=$(grep -c no "$tmp/tally")
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
