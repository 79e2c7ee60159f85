#!/bin/sh
# test_can_purity.sh BUILD - the wheel-bus codec and the flight-side logic
# (src/rwbus/rwbus.c, rw_master.c) keep the core's promises: no heap, no
# stdio, no OS, no writable globals (tools/check-purity.sh on an archive of
# their objects); and they build for a flight target with the warning set
# (arm-none-eabi, Cortex-M4, when that cross compiler is installed).
set -u
b=${1:-build}
pass=0; fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
add() { # the "N passed, N failed" line of a log
    line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$1" | tail -n 1)
    if [ -z "$line" ]; then fail=$((fail + 1)); echo "FAIL $2: no result"; return; fi
    p=${line%% passed*}; f=${line#*passed, }; f=${f%% failed*}
    pass=$((pass + p)); fail=$((fail + f))
    [ "$f" -eq 0 ] || grep FAIL "$1"
}
ar rcs "$tmp/host.a" "$b/obj/rwbus/rwbus.o" "$b/obj/can/rw_master.o"
sh tools/check-purity.sh "$tmp/host.a" >"$tmp/host.log" 2>&1
add "$tmp/host.log" "host objects"
if command -v arm-none-eabi-gcc >/dev/null 2>&1; then
    W="-std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion \
       -Wstrict-prototypes -Wmissing-prototypes -Wcast-qual -Wvla -Wundef \
       -Wwrite-strings -Werror"
    ok=1
    for f in rwbus/rwbus can/rw_master; do
        arm-none-eabi-gcc $W -Os -mcpu=cortex-m4 -mthumb -mfloat-abi=hard \
            -mfpu=fpv4-sp-d16 -Iinclude -Isrc/adapter -Isrc/wheel -Isrc/rwbus -Isrc/can -c "src/$f.c" \
            -o "$tmp/${f#*/}.arm.o" >"$tmp/cc.log" 2>&1 || { ok=0; cat "$tmp/cc.log"; }
    done
    if [ $ok -eq 1 ]; then
        pass=$((pass + 1))
        arm-none-eabi-ar rcs "$tmp/arm.a" "$tmp/rwbus.arm.o" "$tmp/rw_master.arm.o"
        NM=arm-none-eabi-nm SIZE=arm-none-eabi-size \
            PURITY_EXTRA_ALLOWED='^__aeabi_[a-z0-9]+$' \
            sh tools/check-purity.sh "$tmp/arm.a" >"$tmp/arm.log" 2>&1
        add "$tmp/arm.log" "Cortex-M4 objects"
        arm-none-eabi-size "$tmp/rwbus.arm.o" "$tmp/rw_master.arm.o" | sed 's/^/  /'
    else
        fail=$((fail + 1)); echo "FAIL the codec does not build for Cortex-M4"
    fi
else
    echo "SKIP arm-none-eabi-gcc not installed: no flight-target build"
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
