#!/bin/sh
# test_install.sh BUILD - `make install` and `make uninstall` into a
# DESTDIR of its own (the system is never touched):
#  - install puts every file of `make install-list` there, and nothing else;
#  - a C program builds against the installed tree with pkg-config, and
#    with CMake (find_package(nadir 0.1), target nadir::nadir; and
#    nadir::nadir_shared, run against the installed libnadir.so), and runs:
#    its version is the headers', and the equator at zero height is
#    6378137 m from the centre (WGS84) to 1 nm;
#  - find_package(nadir 1.0) and (nadir 0.2) are refused (version check);
#  - the Python, C++ and Java LCM types import / compile / are in the jar;
#  - each man page renders without a warning (groff -ww) and is what
#    tools/mkman.sh makes of the program's --help today;
#  - uninstall leaves no file and no link, only the shared directories.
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

D=$tmp/dest
P=/usr/local
ver=$(sed -n 's/^#define NADIR_VERSION_STRING "\(.*\)"$/\1/p' include/nadir/version.h)
# a build under a sanitizer (make asan) needs its runtime in what links it
san=""
if nm "$b/libnadir.a" 2>/dev/null | grep -q '__asan_\|__ubsan_'; then
    san="-fsanitize=address,undefined"
fi

mk() { make --no-print-directory B="$b" DESTDIR="$D" PREFIX="$P" SHARED=1 "$@"; }
mk install >"$tmp/install.log" 2>&1; rc=$?
check '[ $rc -eq 0 ]' "make install: exit $rc: $(tail -n 20 "$tmp/install.log")"
[ $rc -eq 0 ] || finish
mk install-list >"$tmp/list" 2>&1
n_list=$(wc -l <"$tmp/list")
echo "make install-list: $n_list files"
(cd "$D" && find . \( -type f -o -type l \) | sed 's|^\.||' | sort) >"$tmp/found"
sort "$tmp/list" >"$tmp/list.s"
check 'cmp -s "$tmp/list.s" "$tmp/found"' "installed files differ from the list: $(diff "$tmp/list.s" "$tmp/found" | head -n 10)"
for f in bin/nadir lib/libnadir.a lib/libnadir.so lib/pkgconfig/nadir.pc \
         lib/cmake/nadir/nadirConfig.cmake include/nadir/nadir.h include/nadir/version.h \
         share/nadir/nadir_rw.dbc share/man/man1/nadir.1 share/doc/nadir/LICENSE \
         share/doc/nadir/docs/conventions.md; do
    check '[ -e "$D$P/$f" ]' "$P/$f not installed"
done
if [ -x "$b/bin/nadir-fsw" ]; then
    for f in bin/nadir-fsw bin/nadir-sil share/java/nadir_types.jar \
             include/nadir/fsw_state_t.hpp lib/python3/dist-packages/nadir/__init__.py \
             share/nadir/lcmtypes/fsw_state_t.lcm; do
        check '[ -e "$D$P/$f" ]' "$P/$f not installed"
    done
fi
"$D$P/bin/nadir" --version >"$tmp/o" 2>&1
check '[ "$(cat "$tmp/o")" = "nadir $ver" ]' "installed nadir --version: $(cat "$tmp/o")"

# --- a user's program, built against the installed tree --------------------
mkdir -p "$tmp/app"
cat >"$tmp/app/app.c" <<'EOF'
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "nadir/nadir.h"

int main(void)
{
    double r_m[3];
    nadir_status_t st = nadir_geo_geodetic_to_itrs(0.0, 0.0, 0.0, r_m);
    printf("nadir %s (headers %s, %d) %s r %.9f %.9f %.9f\n", nadir_version(),
           NADIR_VERSION_STRING, NADIR_VERSION_NUMBER, nadir_status_str(st),
           r_m[0], r_m[1], r_m[2]);
    if (strcmp(nadir_version(), NADIR_VERSION_STRING) != 0 || st != NADIR_OK
        || fabs(r_m[0] - 6378137.0) > 1e-9 || fabs(r_m[1]) > 1e-9 || fabs(r_m[2]) > 1e-9) {
        return 1;
    }
    return 0;
}
EOF
runapp() { # NAME PROGRAM [ENV...]: runs, prints the version and the radius
    name=$1; shift
    "$@" >"$tmp/o" 2>&1; rc=$?
    echo "$name: $(cat "$tmp/o")"
    check '[ $rc -eq 0 ] && grep -q "^nadir $ver (headers $ver" "$tmp/o"' "$name: exit $rc: $(cat "$tmp/o")"
}
export PKG_CONFIG_PATH="$D$P/lib/pkgconfig" PKG_CONFIG_SYSROOT_DIR="$D"
pc_ver=$(pkg-config --modversion nadir 2>&1)
check '[ "$pc_ver" = "$ver" ]' "pkg-config --modversion nadir: $pc_ver"
# shellcheck disable=SC2046
cc -std=c99 -Wall -Werror $san $(pkg-config --cflags nadir) "$tmp/app/app.c" \
    $(pkg-config --libs nadir) -o "$tmp/app/app_pc" >"$tmp/cc.log" 2>&1; rc=$?
check '[ $rc -eq 0 ]' "cc with pkg-config: $(head -n 20 "$tmp/cc.log")"
# with libnadir.so installed, -lnadir takes it (as ld does): run it from
# the DESTDIR's lib/
[ $rc -eq 0 ] && runapp "pkg-config build ($(readelf -d "$tmp/app/app_pc" | grep -o 'libnadir[^]]*'))" \
    env LD_LIBRARY_PATH="$D$P/lib" "$tmp/app/app_pc"
unset PKG_CONFIG_PATH PKG_CONFIG_SYSROOT_DIR

cmake_app() { # DIR FIND_ARGS TARGET
    mkdir -p "$tmp/$1"
    cat >"$tmp/$1/CMakeLists.txt" <<EOF
cmake_minimum_required(VERSION 3.13)
project(app C)
find_package(nadir $2 REQUIRED)
add_executable(app ../app/app.c)
target_link_libraries(app PRIVATE $3)
EOF
    (cd "$tmp/$1" && CFLAGS="$san" LDFLAGS="$san" cmake -S . -B out \
        -DCMAKE_PREFIX_PATH="$D$P" >cmake.log 2>&1 && cmake --build out >>cmake.log 2>&1)
}
if command -v cmake >/dev/null 2>&1; then
    cmake_app cm_static 0.1 nadir::nadir; rc=$?
    check '[ $rc -eq 0 ]' "cmake, nadir::nadir: $(tail -n 20 "$tmp/cm_static/cmake.log")"
    [ $rc -eq 0 ] && runapp "CMake build, nadir::nadir" "$tmp/cm_static/out/app"
    cmake_app cm_shared "$ver EXACT" nadir::nadir_shared; rc=$?
    check '[ $rc -eq 0 ]' "cmake, nadir::nadir_shared: $(tail -n 20 "$tmp/cm_shared/cmake.log")"
    if [ $rc -eq 0 ]; then
        needed=$(readelf -d "$tmp/cm_shared/out/app" | grep NEEDED | grep -o 'libnadir[^]]*')
        check '[ "$needed" = "libnadir.so.${ver%%.*}" ]' "shared build needs '$needed'"
        runapp "CMake build, nadir::nadir_shared ($needed)" env LD_LIBRARY_PATH="$D$P/lib" \
            "$tmp/cm_shared/out/app"
    fi
    for v in 1.0 0.2 "0.0.1 EXACT"; do
        cmake_app "cm_v$(echo "$v" | tr -c '0-9\n' _)" "$v" nadir::nadir; rc=$?
        check '[ $rc -ne 0 ]' "find_package(nadir $v) accepted version $ver"
    done
else
    no "cmake is missing (tools/deps/package.txt)"
fi

# --- the LCM types ----------------------------------------------------------
if [ -x "$b/bin/nadir-fsw" ]; then
    py=$(command -v /usr/bin/python3 || command -v python3)
    PYTHONPATH="$D$P/lib/python3/dist-packages" "$py" -c '
import nadir
m = nadir.fsw_state_t(); m.seq = 7; m.n_wheels = 3
d = nadir.fsw_state_t.decode(m.encode())
assert d.seq == 7 and d.n_wheels == 3
print("python: nadir.fsw_state_t round trip, %d bytes" % len(m.encode()))' >"$tmp/o" 2>&1; rc=$?
    cat "$tmp/o"
    check '[ $rc -eq 0 ]' "installed Python types: $(cat "$tmp/o")"
    printf '#include "nadir/fsw_state_t.hpp"\n#include "nadir/wheel_command_t.hpp"\nint main() { nadir::fsw_state_t s; s.seq = 1; return (int)(s.getEncodedSize() > 0 ? 0 : 1); }\n' >"$tmp/t.cpp"
    g++ -I"$D$P/include" "$tmp/t.cpp" -o "$tmp/t_cpp" >"$tmp/o" 2>&1 && "$tmp/t_cpp"; rc=$?
    check '[ $rc -eq 0 ]' "installed C++ types: $(head -n 10 "$tmp/o")"
    jar tf "$D$P/share/java/nadir_types.jar" >"$tmp/o" 2>&1
    check 'grep -q "^nadir/fsw_state_t.class$" "$tmp/o"' "jar: $(head -n 5 "$tmp/o")"
fi

# --- man pages: render cleanly, and say what --help says -------------------
n_man=0
for m in "$D$P"/share/man/man1/*.1; do
    p=$(basename "$m" .1)
    n_man=$((n_man + 1))
    groff -man -Tutf8 -ww "$m" >"$tmp/o" 2>"$tmp/e"
    check '[ ! -s "$tmp/e" ] && grep -q "$p" "$tmp/o"' "$p.1: groff: $(head -n 5 "$tmp/e")"
    if command -v man >/dev/null 2>&1; then
        man -l "$m" >/dev/null 2>"$tmp/e"
        check '[ ! -s "$tmp/e" ]' "man -l $p.1: $(head -n 5 "$tmp/e")"
    fi
    sh tools/mkman.sh "$b/bin/$p" >"$tmp/gen.1" 2>&1
    check 'cmp -s "$tmp/gen.1" "man/$p.1"' "man/$p.1 is not what tools/mkman.sh makes of $p --help (make man): $(diff "man/$p.1" "$tmp/gen.1" | head -n 6)"
done
echo "$n_man man pages"

# --- uninstall ---------------------------------------------------------------
mk uninstall >"$tmp/uninstall.log" 2>&1; rc=$?
check '[ $rc -eq 0 ]' "make uninstall: exit $rc: $(tail -n 10 "$tmp/uninstall.log")"
left=$(cd "$D" && find . \( -type f -o -type l \) | head -n 10)
check '[ -z "$left" ]' "uninstall left: $left"
echo "directories left (shared ones, not nadir's): $(cd "$D" && find . -mindepth 1 -type d | sort | tr '\n' ' ')"
check '[ -z "$(cd "$D" && find . -type d -name "*nadir*")" ]' "uninstall left nadir's directories: $(cd "$D" && find . -type d -name '*nadir*')"
finish
