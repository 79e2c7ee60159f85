#!/bin/sh
# watch.sh [-n] BUILD SCENARIO DIR URL [RUN_ARGS...] - `make watch`: lcm-spy
# and a real-time SIL run on the same LCM URL, so that lcm-spy shows the run
# live (docs/lcm.md, "Watching a live run").
#
#   URL       the bus both use; `make watch` gives
#             udpm://239.255.76.67:7667?ttl=0 (ttl=0: the datagrams stay on
#             this machine)
#   -n        print the two commands, run nothing
#   WATCH_SPY the viewer command, run with --lcm-url=URL appended (default:
#             lcm-spy with the nadir types, as `make spy`); a test puts
#             lcm-logger here, which needs no display
#
# lcm-spy starts first (its subscription must exist before the first
# state); the run then goes at the wall clock (--realtime) until its end
# or Ctrl-C.  lcm-spy stays open after the run: close its window to end.
# Only the processes this script started are stopped, by their pid.
set -eu
dry=0
if [ "${1:-}" = -n ]; then dry=1; shift; fi
[ $# -ge 4 ] || { echo "usage: watch.sh [-n] BUILD SCENARIO DIR URL [RUN_ARGS...]" >&2; exit 2; }
b=$1 scn=$2 dir=$3 url=$4
shift 4
case $url in
udpm://*ttl=0*|memq://*) ;;
udpm://*) echo "watch.sh: $url leaves this machine (ttl above 0): use ?ttl=0" >&2; exit 2 ;;
*) echo "watch.sh: $url: lcm-spy and the run need a shared bus (udpm://...?ttl=0)" >&2; exit 2 ;;
esac
: "${LCM_JAR:=/usr/share/java/lcm.jar}" "${JCHART_JAR:=/usr/share/java/jchart2d.jar}"
spy=${WATCH_SPY:-java -Djava.net.preferIPv4Stack=true -cp $LCM_JAR:$JCHART_JAR:$b/nadir_types.jar lcm.spy.Spy}
echo "viewer: $spy --lcm-url=$url"
echo "run:    $b/bin/nadir-sil $scn -o $dir --realtime --url $url $*"
[ $dry -eq 1 ] && exit 0
if [ -z "${WATCH_SPY:-}" ] && [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    echo "watch.sh: lcm-spy needs a display (DISPLAY is not set): run this in a" \
         "desktop session, over ssh -X, or under xvfb-run" >&2
    exit 2
fi
# shellcheck disable=SC2086
$spy --lcm-url="$url" &
spy_pid=$!
trap 'kill "$spy_pid" 2>/dev/null || :' INT TERM
# lcm-spy (a JVM) subscribes within a second or two
sleep "${WATCH_SPY_START_S:-3}"
rc=0
"$b/bin/nadir-sil" "$scn" -o "$dir" --realtime --url "$url" "$@" || rc=$?
if [ -n "${WATCH_SPY:-}" ]; then
    # a headless viewer ends with the run
    kill -INT "$spy_pid" 2>/dev/null || :
else
    echo "watch.sh: run done (exit $rc); lcm-spy (pid $spy_pid) stays open: close its window to end"
fi
wait "$spy_pid" 2>/dev/null || :
exit $rc
