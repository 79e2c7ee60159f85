#!/bin/sh
# install.sh install|uninstall|list - what `make install` puts under
# $DESTDIR$PREFIX and `make uninstall` takes away: one list for both, so
# that uninstall removes exactly what install put (and nothing else).
#
# Environment (from mk/install.mk): B (build dir), PREFIX, DESTDIR,
# BINDIR, LIBDIR, INCLUDEDIR, DATADIR, MANDIR, DOCDIR, JAVADIR, PYTHONDIR,
# VERSION, LCM (yes when the LCM parts are built), SHARED (1: libnadir.so).
#
# Layout (PREFIX=/usr/local):
#   bin/nadir nadir-fsw nadir-ctrl nadir-sil nadir-sil-report nadir-rwbus
#       nadir-rw-emu
#   lib/libnadir.a [libnadir.so.MAJOR.MINOR.PATCH, .so.MAJOR, .so]
#   lib/pkgconfig/nadir.pc
#   lib/cmake/nadir/nadirConfig.cmake, nadirConfigVersion.cmake
#   include/nadir/*.h                the library's API
#   include/nadir/*_t.hpp            LCM types for C++ (lcm-gen -x)
#   share/nadir/lcmtypes/*.lcm       the LCM message definitions
#   share/nadir/nadir_rw.dbc         the wheel bus, for CAN tools
#   share/java/nadir_types.jar       LCM types for Java and lcm-spy
#   lib/python3/dist-packages/nadir/ LCM types for Python (lcm-gen -p)
#   share/man/man1/*.1               one page per program
#   share/doc/nadir/                 README.md, LICENSE, docs/*
set -eu
mode=$1
: "${B:=build}" "${PREFIX:=/usr/local}" "${DESTDIR:=}"
: "${BINDIR:=$PREFIX/bin}" "${LIBDIR:=$PREFIX/lib}" "${INCLUDEDIR:=$PREFIX/include}"
: "${DATADIR:=$PREFIX/share}" "${MANDIR:=$DATADIR/man}" "${DOCDIR:=$DATADIR/doc/nadir}"
: "${JAVADIR:=$DATADIR/java}" "${PYTHONDIR:=$PREFIX/lib/python3/dist-packages}"
: "${LCM:=}" "${SHARED:=}" "${VERSION:?}"
D=$DESTDIR
major=${VERSION%%.*}

# put MODE DIR FILE...: install each FILE into $D/DIR with MODE, or remove
# $D/DIR/basename (uninstall), or print the installed path (list)
put() {
    m=$1; dir=$2; shift 2
    for f in "$@"; do
        case $mode in
        install)
            [ -f "$f" ] || { echo "install.sh: $f is missing (make all first)" >&2; exit 1; }
            install -d "$D$dir"
            install -m "$m" "$f" "$D$dir/" ;;
        uninstall)
            rm -f "$D$dir/${f##*/}"
            # what Python compiled of it when it was imported
            case $f in
            *.py) n=${f##*/}; rm -f "$D$dir/__pycache__/${n%.py}".*.pyc ;;
            esac ;;
        list) echo "$dir/${f##*/}" ;;
        esac
    done
}
# link DIR NAME TARGET: a symbolic link $D/DIR/NAME -> TARGET
link() {
    case $mode in
    install) ln -sf "$2" "$D$1/$3" ;;
    uninstall) rm -f "$D$1/$3" ;;
    list) echo "$1/$3" ;;
    esac
}
# own DIR...: directories that are nadir's alone, removed on uninstall
# when empty (the shared ones, bin/, lib/, share/man/man1/, stay)
own() {
    if [ "$mode" = uninstall ]; then
        for d in "$@"; do
            [ -d "$D$d" ] && rmdir "$D$d" 2>/dev/null || :
        done
    fi
}

progs="nadir nadir-rwbus nadir-rw-emu"
[ "$LCM" = yes ] && progs="$progs nadir-fsw nadir-ctrl nadir-sil nadir-sil-report"
for p in $progs; do
    put 755 "$BINDIR" "$B/bin/$p"
    put 644 "$MANDIR/man1" "man/$p.1"
done

put 644 "$LIBDIR" "$B/libnadir.a"
if [ "$SHARED" = 1 ]; then
    put 755 "$LIBDIR" "$B/libnadir.so.$VERSION"
    link "$LIBDIR" "libnadir.so.$VERSION" "libnadir.so.$major"
    link "$LIBDIR" "libnadir.so.$major" "libnadir.so"
fi
put 644 "$LIBDIR/pkgconfig" "$B/install/nadir.pc"
put 644 "$LIBDIR/cmake/nadir" "$B/install/nadirConfig.cmake" "$B/install/nadirConfigVersion.cmake"
put 644 "$INCLUDEDIR/nadir" include/nadir/*.h

put 644 "$DATADIR/nadir" src/can/nadir_rw.dbc
put 644 "$DATADIR/nadir/lcmtypes" lcmtypes/*.lcm
if [ "$LCM" = yes ]; then
    put 644 "$INCLUDEDIR/nadir" "$B"/lcmgen/cpp/nadir/*.hpp
    put 644 "$JAVADIR" "$B/nadir_types.jar"
    put 644 "$PYTHONDIR/nadir" "$B"/lcmgen/python/nadir/*.py
fi
put 644 "$DOCDIR" README.md LICENSE
put 644 "$DOCDIR/docs" docs/*.md docs/*.png
put 644 "$DOCDIR/examples" examples/*.c examples/*.py

own "$PYTHONDIR/nadir/__pycache__" "$PYTHONDIR/nadir" "$INCLUDEDIR/nadir" \
    "$LIBDIR/cmake/nadir" "$DATADIR/nadir/lcmtypes" "$DATADIR/nadir" \
    "$DOCDIR/docs" "$DOCDIR/examples" "$DOCDIR"
