#!/bin/sh
# mkman.sh PROGRAM - the manual page (roff, man(7)) of one of nadir's
# programs, from its --help and --version and the description below.
# `make man` writes man/*.1 with it; tests/test_install.sh checks that the
# pages in man/ are what it makes of today's --help.
set -eu
x=$1
p=${x##*/}
ver=$("$x" --version | sed 's/^[^ ]* //')
case $p in
nadir) what='orbit and attitude propagation from the command line'
    desc='Runs a scenario (docs/scenario.md) and writes the trajectory as CSV
(nadir propagate), prints time scales and frame matrices at an epoch (nadir
frames) and converts between WGS84 geodetic and ITRS positions (nadir
geodetic). Each command takes --help. See docs/cli.md.' ;;
nadir-fsw) what='the flight module: propagation, LCM state, wheel commands'
    desc='Propagates the scenario'"'"'s spacecraft, publishes its state on LCM, takes
authenticated wheel commands from LCM and drives the wheels through the wheel
interface (a model, or a CAN bus with can:IFACE). A SIL scenario is a
propagate scenario plus sil_ keys. See docs/lcm.md and docs/security.md.' ;;
nadir-ctrl) what='the example attitude controller on LCM'
    desc='Answers each state of nadir-fsw with a wheel command (torque mode) and
exits when the flight module reports STOP. See docs/lcm.md.' ;;
nadir-sil) what='a software-in-the-loop run: nadir-fsw and nadir-ctrl on LCM'
    desc='Runs nadir-fsw and nadir-ctrl (from its own directory) on LCM, by default
in a private network namespace or in one process over memq://, and writes the
log, CSV, summary and plots of the run into DIR. See docs/lcm.md.' ;;
nadir-sil-report) what='the CSV, summary and plots of a SIL run from its LCM log'
    desc='Decodes the LCM log of a run and writes sil.csv, summary.txt, plots.gp
and the PNG plots (gnuplot). See docs/lcm.md.' ;;
nadir-rwbus) what='ground tool for the reaction-wheel CAN bus'
    desc='Decodes candump -L logs with the DBC'"'"'s names, prints the DBC, a sample
log and the worst-case bus load, and runs the flight bus master against
wheels on a SocketCAN interface. See docs/rwbus.md.' ;;
nadir-rw-emu) what='reaction-wheel emulator on a SocketCAN interface'
    desc='Emulates N wheels on the bus (docs/rwbus.md), with injected faults from
options, a control FIFO or LCM. See docs/rwbus.md and docs/sil-vcan.md.' ;;
*) echo "mkman.sh: no description of $p" >&2; exit 1 ;;
esac
up=$(echo "$p" | tr 'a-z' 'A-Z')
# roff: a backslash is \e, a minus \-, and no line may begin with . or '
esc() { sed -e 's/\\/\\e/g' -e 's/-/\\-/g' -e "s/^[.']/\\\\\\&&/"; }
cat <<EOF
.TH $up 1 "" "nadir $ver" "nadir manual"
.SH NAME
$p \\- $what
.SH SYNOPSIS
.B $p
EOF
"$x" --help | head -n 1 | sed "s/^usage: $p //" | esc
echo ".SH DESCRIPTION"
echo "$desc" | esc
echo ".SH OPTIONS"
"$x" --help | tail -n +2 | esc | awk '
function flush() { if (term != "") { print ".TP"; print ".B " term; if (text != "") print text } term = ""; text = "" }
/^[^ ]/ { flush(); inprose = 0; h = $0; sub(/:$/, "", h); print ".SS " toupper(substr(h, 1, 1)) substr(h, 2); next }
/^  [^ ]/ {
    s = substr($0, 3)
    if (match(s, /  +/)) { flush(); inprose = 0; term = substr(s, 1, RSTART - 1); text = substr(s, RSTART + RLENGTH); next }
    # prose of the usage (a capital, and its lines until an option): the
    # DESCRIPTION above says it
    if (s ~ /^[A-Z]/ || (inprose && s !~ /^-/)) { flush(); inprose = 1; next }
    flush(); inprose = 0; term = s; text = ""; next
}
/^   +/ { s = $0; sub(/^ +/, "", s); if (term != "") { text = (text == "" ? s : text " " s) } next }
END { flush() }'
cat <<EOF
.SH EXIT STATUS
0 on success (and after --help or --version), 1 when the work failed, 2 on
bad usage or input.
.SH SEE ALSO
The documents under share/doc/nadir (README.md and docs/*.md).
EOF
