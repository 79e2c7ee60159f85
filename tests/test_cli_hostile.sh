#!/bin/sh
# test_cli_hostile.sh BUILD - the `nadir` tool against hostile input, by
# class: scenario values and bytes, line and file limits, what a scenario,
# stdin or gravity_file can be (devices, fifos, directories, huge files),
# the .gfc parser through the CLI, `frames` and `geodetic` arguments, the
# `-o` target, and signals during a run.  Every attack must exit non-zero
# within a time limit, with a message naming its cause, nothing on stdout
# and no file left behind; positive controls show the limits are exact.
# The count of attacks per class is printed.
set -u
b=${1:-build}
nadir=$(cd "$b/bin" && pwd)/nadir
d=tests/data/cli
g=tests/data/gravity/small.gfc
tmp=$(mktemp -d)
holder=
cleanup() {
    if [ -n "$holder" ]; then kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null; fi
    rm -rf "$tmp"
}
trap cleanup EXIT
: >"$tmp/tally"
ok() { echo ok >>"$tmp/tally"; }
no() { echo no >>"$tmp/tally"; echo "FAIL $*"; }
# a time limit on every run: a hang is a failure, not a stuck test
LIMIT=30
run() { timeout -k 5 $LIMIT "$@"; }
count() { echo "$1" >>"$tmp/classes"; }
: >"$tmp/classes"

# a sanitizer report (make asan builds) is a failure whatever the exit
san_clean() { ! grep -Eq 'runtime error:|Sanitizer' "$1"; }
# expect_bad CLASS NAME PATTERN CMD...: exit 2 (not a crash, not a
# timeout), stderr matching PATTERN, empty stdout
expect_bad() {
    cls=$1; name=$2; pat=$3; shift 3
    count "$cls"
    run "$@" >"$tmp/stdout" 2>"$tmp/err" </dev/null; rc=$?
    if [ $rc -eq 2 ] && [ ! -s "$tmp/stdout" ] && grep -Eq -- "$pat" "$tmp/err" && san_clean "$tmp/err"; then ok
    else no "[$cls] $name: exit $rc, stdout $(wc -c <"$tmp/stdout") bytes, stderr '$(head -c 300 "$tmp/err")', want /$pat/"; fi
}
# scn_bad CLASS NAME PATTERN FILE: the scenario FILE refused, on the
# command line, on stdin and with -o (then no output and no temporary file)
scn_bad() {
    cls=$1; name=$2; pat=$3; f=$4
    expect_bad "$cls" "$name" "$pat" "$nadir" propagate "$f"
    run "$nadir" propagate - <"$f" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
    if [ $rc -eq 2 ] && [ ! -s "$tmp/stdout" ] && grep -Eq -- "$pat" "$tmp/err"; then ok
    else no "[$cls] $name (stdin): exit $rc, stderr '$(head -c 300 "$tmp/err")'"; fi
    rm -f "$tmp/o.csv"
    run "$nadir" propagate "$f" -o "$tmp/o.csv" >/dev/null 2>&1; rc=$?
    if [ $rc -eq 2 ] && [ ! -e "$tmp/o.csv" ] && [ -z "$(ls "$tmp" | grep 'o.csv.tmp')" ]; then ok
    else no "[$cls] $name (-o): exit $rc or a file left"; fi
}
# an unchanged scenario runs (positive control); its CSV is the reference
run "$nadir" propagate $d/spin.scn >"$tmp/ref.csv" 2>"$tmp/err"; rc=$?
if [ $rc -eq 0 ] && [ $(wc -l <"$tmp/ref.csv") -eq 3 ]; then ok; else no "control: spin.scn exit $rc"; fi

# ---- 1. every numeric key with every class of bad number ----------------
# KEY the value replaces (the line of the key if spin.scn has it, else a
# new line); the bad number comes first, so its reason is what is reported
numkeys="epoch_mjd_utc duration_s step_s output_s gm_m3_s2 r_icrf_m v_icrf_m_s mass_kg
inertia_kg_m2 q_icrf_body w_body_rad_s wheel wheel_torque_N_m surface
control_torque_body_N_m density_kg_m3 sun_icrf solar_flux_W_m2 sun_fraction re_m j2
area_m2 cd cr f107 f107a ap dut1_s xp_rad yp_rad"
huge=1$(printf '%0400d' 0)
with_key() {
    # with_key KEY VALUE > FILE
    if grep -q "^$1 " $d/spin.scn; then
        awk -v k="$1" -v v="$2" '$1 == k {print k " = " v; next} {print}' $d/spin.scn
    else
        cat $d/spin.scn; printf '%s = %s\n' "$1" "$2"
    fi
}
for k in $numkeys; do
    for v in nan NAN -nan inf -inf Infinity; do
        with_key $k "$v" >"$tmp/v.scn"
        expect_bad numbers "$k=$v" "key '$k': not a finite number" "$nadir" propagate "$tmp/v.scn"
    done
    for v in 1e999 -1e999 1e309 "$huge" "-$huge" 0x1p1024; do
        with_key $k "$v" >"$tmp/v.scn"
        expect_bad numbers "$k=$v" "key '$k': too large for a double" "$nadir" propagate "$tmp/v.scn"
    done
    for v in 1e-320 -4.9e-324 1e-400 2e-308 0x1p-1074; do
        with_key $k "$v" >"$tmp/v.scn"
        expect_bad numbers "$k=$v" "key '$k': too small: below the smallest normal double" "$nadir" propagate "$tmp/v.scn"
    done
    for v in 1x 0x 1e 1e+ --1 +-1 1..2 1,5 abc 0x1p nanx "1 2 3 4 5 6 7 8 9 10 11"; do
        with_key $k "$v" >"$tmp/v.scn"
        expect_bad numbers "$k=$v" "key '$k': (not a number|too many numbers|not a finite number)" "$nadir" propagate "$tmp/v.scn"
    done
    with_key $k "" >"$tmp/v.scn"
    expect_bad numbers "$k=empty" "key '$k': no value" "$nadir" propagate "$tmp/v.scn"
done
# the word keys: unknown words, empty values, huge and negative degrees
for kv in "gravity=field:99999999999999999999" "gravity=field:-1" "gravity=zonal:4294967298" \
          "gravity=field:2.0" "gravity=" "gravity=POINT" "torques=" "torques=gg,aero" \
          "drag=" "drag=On" "srp=1" "third_body=" "third_body=sun sun" "third_body=mars"; do
    k=${kv%%=*}; v=${kv#*=}
    with_key $k "$v" >"$tmp/v.scn"
    expect_bad words "$kv" "key '$k': " "$nadir" propagate "$tmp/v.scn"
done
# absurd but finite values: refused, or a run whose every number is finite
absurd=0; absurd_refused=0
for k in duration_s step_s output_s r_icrf_m v_icrf_m_s mass_kg inertia_kg_m2 w_body_rad_s \
         control_torque_body_N_m; do
    for v in 1e308 -1e308 1e200 1e-300; do
        case $k in
            r_icrf_m|v_icrf_m_s|w_body_rad_s|control_torque_body_N_m) val="$v 0 0" ;;
            inertia_kg_m2) val="$v $v $v 0 0 0" ;;
            *) val=$v ;;
        esac
        with_key $k "$val" >"$tmp/v.scn"
        absurd=$((absurd + 1)); count absurd
        run "$nadir" propagate "$tmp/v.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
        if [ $rc -ne 0 ]; then absurd_refused=$((absurd_refused + 1)); fi
        if [ $rc -ge 124 ] || ! san_clean "$tmp/err"; then no "[absurd] $k=$val: crash, hang or sanitizer report (exit $rc): $(head -c 300 "$tmp/err")"
        elif [ $rc -ne 0 ] && [ ! -s "$tmp/err" ]; then no "[absurd] $k=$val: exit $rc without a message"
        elif [ $rc -eq 0 ] && grep -Eqi 'nan|inf' "$tmp/stdout"; then no "[absurd] $k=$val: exit 0 with non-finite output"
        elif [ $rc -eq 1 ] && grep -q 'no output written' "$tmp/err"; then no "[absurd] $k=$val: says 'no output written'"
        else ok; fi
    done
done
echo "absurd finite values: $absurd tried, $absurd_refused refused, the rest ran with finite output"

# ---- 2. NUL bytes: every key, at the start, inside and at the end -------
allkeys="$numkeys gravity torques drag srp third_body gravity_file"
for k in $allkeys; do
    n=$(($(wc -l <$d/spin.scn) + 1))
    { cat $d/spin.scn; printf '\000%s = 1\n' $k; } >"$tmp/n.scn"
    expect_bad nul "NUL before $k" ":$n: NUL byte \(column 1\)" "$nadir" propagate "$tmp/n.scn"
    { cat $d/spin.scn; printf '%s\000 = 1\n' $k; } >"$tmp/n.scn"
    expect_bad nul "NUL after $k" ":$n: NUL byte \(column $((${#k} + 1))\)" "$nadir" propagate "$tmp/n.scn"
    { cat $d/spin.scn; printf '%s = 1 # \000\n' $k; } >"$tmp/n.scn"
    expect_bad nul "NUL in a comment after $k" ":$n: NUL byte" "$nadir" propagate "$tmp/n.scn"
done
# the example of the report: a NUL before mass_kg = -5 (was dropped, exit 0)
{ printf '\000mass_kg = -5\n'; cat $d/spin.scn; } >"$tmp/n.scn"
scn_bad nul "NUL mass_kg first line" ":1: NUL byte \(column 1\)" "$tmp/n.scn"
# a long NUL prefix (was: swallowed the next line)
{ head -c 5000 /dev/zero; printf '\nmass_kg = -5\n'; cat $d/spin.scn; } >"$tmp/n.scn"
scn_bad nul "5000 NUL bytes" ":1: NUL byte \(column 1\)" "$tmp/n.scn"
{ cat $d/spin.scn; printf '\000'; } >"$tmp/n.scn"
scn_bad nul "a NUL as the last byte" ":12: NUL byte \(column 1\)" "$tmp/n.scn"

# ---- 3. line length, line count, size: exact limits ---------------------
# a line of L bytes: '#' and L - 1 'x' (a comment), then a newline
line_of() { awk -v n="$1" 'BEGIN {s = "#"; while (length(s) < n) s = s "x"; printf "%s", s}'; }
for L in 4095 4096; do
    { line_of $L; echo; cat $d/spin.scn; } >"$tmp/l.scn"
    count limits
    run "$nadir" propagate "$tmp/l.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
    if [ $rc -eq 0 ] && cmp -s "$tmp/stdout" "$tmp/ref.csv"; then ok; else no "[limits] a $L-byte line refused: exit $rc, '$(cat "$tmp/err")'"; fi
done
{ cat $d/spin.scn; line_of 4096; } >"$tmp/l.scn"
run "$nadir" propagate "$tmp/l.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 0 ]; then ok; else no "[limits] a last 4096-byte line without newline refused: $(cat "$tmp/err")"; fi
for L in 4097 4098 100000; do
    { cat $d/spin.scn; line_of $L; echo; } >"$tmp/l.scn"
    scn_bad limits "a $L-byte line" ":12: line longer than 4096 bytes" "$tmp/l.scn"
done
{ cat $d/spin.scn; line_of 4097; } >"$tmp/l.scn"
scn_bad limits "a last 4097-byte line without newline" ":12: line longer than 4096 bytes" "$tmp/l.scn"
# 65536 lines pass, 65537 do not
{ cat $d/spin.scn; awk 'BEGIN {for (i = 12; i <= 65536; i++) print ""}'; } >"$tmp/c.scn"
run "$nadir" propagate "$tmp/c.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 0 ] && [ $(wc -l <"$tmp/c.scn") -eq 65536 ]; then ok; else no "[limits] 65536 lines refused: exit $rc, '$(cat "$tmp/err")'"; fi
echo >>"$tmp/c.scn"
scn_bad limits "65537 lines" ":65537: more than 65536 lines" "$tmp/c.scn"
# 1 MiB passes, 1 MiB + 1 byte does not (as a file and through a pipe)
sz=$(wc -c <$d/spin.scn)
{ cat $d/spin.scn; awk -v n=$((1048576 - sz)) 'BEGIN {while (n > 0) {k = (n > 4000) ? 4000 : n; s = ""; while (length(s) < k - 1) s = s "#"; print s; n -= k}}'; } >"$tmp/s.scn"
run "$nadir" propagate "$tmp/s.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 0 ] && [ $(wc -c <"$tmp/s.scn") -eq 1048576 ]; then ok; else no "[limits] 1 MiB refused: exit $rc, $(wc -c <"$tmp/s.scn") bytes, '$(cat "$tmp/err")'"; fi
echo >>"$tmp/s.scn"
expect_bad limits "1 MiB + 1 (file)" "1048577 bytes, more than the limit of 1048576 bytes" "$nadir" propagate "$tmp/s.scn"
count limits
cat "$tmp/s.scn" | run "$nadir" propagate - >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q "more than the limit of 1048576 bytes" "$tmp/err"; then ok; else no "[limits] 1 MiB + 1 (pipe): exit $rc, '$(cat "$tmp/err")'"; fi
# CRLF lines are read as lines
sed 's/$/\r/' $d/spin.scn >"$tmp/crlf.scn"
run "$nadir" propagate "$tmp/crlf.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 0 ] && cmp -s "$tmp/stdout" "$tmp/ref.csv"; then ok; else no "[limits] CRLF scenario: exit $rc"; fi

# ---- 4. what a scenario, stdin or gravity_file can be ------------------
mkfifo "$tmp/fifo"
truncate -s 1G "$tmp/huge.scn"
head -c 2000000 /dev/zero | tr '\0' 'x' >"$tmp/endless.scn"
ln -s /dev/zero "$tmp/zero_link.scn"
mkdir "$tmp/dir.scn"
for src in /dev/zero /dev/urandom /dev/null "$tmp/zero_link.scn"; do
    expect_bad sources "$src" "a character device, not a regular file or a pipe" "$nadir" propagate "$src"
done
expect_bad sources "a directory" "a directory, not a regular file or a pipe" "$nadir" propagate "$tmp/dir.scn"
expect_bad sources "1 GiB file" "1073741824 bytes, more than the limit of 1048576 bytes" "$nadir" propagate "$tmp/huge.scn"
expect_bad sources "2 MB one-line file" "2000000 bytes, more than the limit" "$nadir" propagate "$tmp/endless.scn"
head -c 100000 "$tmp/endless.scn" >"$tmp/endless2.scn"
expect_bad sources "100 kB one-line file" ":1: line longer than 4096 bytes" "$nadir" propagate "$tmp/endless2.scn"
expect_bad sources "no such file" "cannot open '.*nothere.scn': No such file or directory" "$nadir" propagate "$tmp/nothere.scn"
chmod 000 "$tmp/endless2.scn"
if [ "$(id -u)" -ne 0 ]; then
    expect_bad sources "unreadable" "cannot open .*: Permission denied" "$nadir" propagate "$tmp/endless2.scn"
fi
for src in /dev/zero /dev/urandom; do
    count sources
    run "$nadir" propagate - <$src >"$tmp/stdout" 2>"$tmp/err"; rc=$?
    if [ $rc -eq 2 ] && grep -q "^-: a character device" "$tmp/err"; then ok; else no "[sources] stdin $src: exit $rc, '$(cat "$tmp/err")'"; fi
done
# a terminal as stdin (a pseudo-terminal from script(1)): refused, not
# waited on
if command -v script >/dev/null 2>&1; then
    count sources
    run script -qec "$nadir propagate -" /dev/null </dev/null >"$tmp/stdout" 2>&1; rc=$?
    if [ $rc -eq 2 ] && grep -q "^-: a character device (a terminal), not a regular file or a pipe" "$tmp/stdout"; then ok
    else no "[sources] stdin a terminal: exit $rc, '$(head -c 300 "$tmp/stdout")'"; fi
fi
count sources
head -c 3000000 /dev/zero | run "$nadir" propagate - >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q "^-:1: NUL byte" "$tmp/err"; then ok; else no "[sources] NULs through a pipe: exit $rc, '$(cat "$tmp/err")'"; fi
count sources
tr '\0' 'x' </dev/zero | head -c 3000000 | run "$nadir" propagate - >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q "^-:1: line longer than 4096 bytes" "$tmp/err"; then ok; else no "[sources] endless line through a pipe: exit $rc, '$(cat "$tmp/err")'"; fi
# fifos: nobody writes; a writer that never writes; then one that does
t0=$(date +%s)
expect_bad sources "fifo with no writer" "timeout: no data for 5 s from a pipe or fifo" "$nadir" propagate "$tmp/fifo"
t1=$(date +%s)
if [ $((t1 - t0)) -le 15 ]; then ok; else no "[sources] fifo timeout took $((t1 - t0)) s"; fi
echo "fifo with no writer: refused after $((t1 - t0)) s"
sleep 60 >"$tmp/fifo" &
holder=$!
count sources
run "$nadir" propagate - <"$tmp/fifo" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 2 ] && grep -q "timeout: no data for 5 s" "$tmp/err"; then ok; else no "[sources] stdin: a silent writer: exit $rc, '$(cat "$tmp/err")'"; fi
kill $holder 2>/dev/null; wait $holder 2>/dev/null; holder=
cat $d/spin.scn >"$tmp/fifo" &
w=$!
run "$nadir" propagate "$tmp/fifo" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
wait $w
if [ $rc -eq 0 ] && cmp -s "$tmp/stdout" "$tmp/ref.csv"; then ok; else no "control: scenario from a fifo: exit $rc, '$(cat "$tmp/err")'"; fi
cat $d/spin.scn | run "$nadir" propagate - >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 0 ] && cmp -s "$tmp/stdout" "$tmp/ref.csv"; then ok; else no "control: scenario from a pipe: exit $rc"; fi

# ---- 5. gravity_file: the same sources, and hostile .gfc content --------
gscn() {
    # gscn FILE: leo.scn with field:4 from FILE (an absolute path)
    cat $d/leo.scn; echo "gravity = field:4"; echo "gravity_file = $1"
}
gbad() {
    # gbad NAME PATTERN GFC
    gscn "$3" >"$tmp/g.scn"
    scn_bad gfc "$1" ":16: key 'gravity_file': $2" "$tmp/g.scn"
}
gbad "/dev/zero" "'/dev/zero': a character device, not a regular file or a pipe" /dev/zero
gbad "/dev/urandom" "'/dev/urandom': a character device" /dev/urandom
gbad "a directory" "'.*/dir.scn': a directory, not a regular file or a pipe" "$tmp/dir.scn"
gbad "missing" "cannot open '.*nothere.gfc': No such file or directory" "$tmp/nothere.gfc"
truncate -s 1G "$tmp/huge.gfc"
gbad "1 GiB" "'.*/huge.gfc': 1073741824 bytes, more than the limit of 536870912 bytes" "$tmp/huge.gfc"
t0=$(date +%s)
gscn "$tmp/fifo" >"$tmp/g.scn"
expect_bad gfc "fifo with no writer" ":16: key 'gravity_file': '.*/fifo': timeout: no data for 5 s" "$nadir" propagate "$tmp/g.scn"
echo "gravity_file fifo with no writer: refused after $(($(date +%s) - t0)) s"
nl=$(wc -l <$g)
{ printf '\000'; cat $g; } >"$tmp/n.gfc"
gbad "NUL first" ".*/n.gfc:1: NUL byte \(column 1\)" "$tmp/n.gfc"
{ head -c 5000 /dev/zero; echo; cat $g; } >"$tmp/n.gfc"
gbad "NUL prefix" ".*/n.gfc:1: NUL byte \(column 1\)" "$tmp/n.gfc"
# a NUL in every line of the file, one file per line
i=1
while [ $i -le $nl ]; do
    awk -v n=$i 'NR == n {printf "%s", substr($0, 1, 3); printf "%c", 0; print substr($0, 4); next} {print}' $g >"$tmp/n.gfc"
    col=$(awk -v n=$i 'NR == n {print length(substr($0, 1, 3)) + 1}' $g)
    gbad "NUL on line $i" ".*/n.gfc:$i: NUL byte \(column $col\)" "$tmp/n.gfc"
    i=$((i + 1))
done
{ cat $g; awk 'BEGIN {s = "gfc 4 4 0.1e-06 0.3e-06"; while (length(s) < 5000) s = s " "; print s}'; } >"$tmp/l.gfc"
gbad "5000-byte line" ".*/l.gfc:$((nl + 1)): line too long \(over 1024 characters\)" "$tmp/l.gfc"
{ cat $g; head -c 3000000 /dev/zero | tr '\0' ' '; } >"$tmp/l.gfc"
gbad "endless line" ".*/l.gfc:$((nl + 1)): line too long" "$tmp/l.gfc"
{ cat $g; printf 'gfc 4 4 %s 0\n' "$huge"; } >"$tmp/h.gfc"
gbad "huge coefficient" ".*/h.gfc:$((nl + 1)): (malformed data line|duplicate)" "$tmp/h.gfc"
{ cat $g; echo "gfc 99999999999999999999 0 0 0"; } >"$tmp/h.gfc"
gbad "huge degree" ".*/h.gfc:$((nl + 1)): malformed data line" "$tmp/h.gfc"
{ cat $g; echo "gfc -2147483648 0 0 0"; } >"$tmp/h.gfc"
gbad "INT_MIN degree" ".*/h.gfc:$((nl + 1)): malformed data line" "$tmp/h.gfc"
sed 's/^max_degree.*/max_degree 99999999999/' $g >"$tmp/h.gfc"
gbad "huge max_degree" ".*/h.gfc:[0-9]+: bad or repeated header value" "$tmp/h.gfc"
for v in nan inf 1e999 1d400 0x10; do
    sed "s/^radius .*/radius $v/" $g >"$tmp/h.gfc"
    gbad "radius $v" ".*/h.gfc:[0-9]+: bad or repeated header value" "$tmp/h.gfc"
done
# positive control: CRLF lines of exactly 1024 characters before the \r
{ sed 's/$/\r/' $g | sed '$d'; awk 'BEGIN {s = "gfc 4 4 0.1e-06 0.3e-06"; while (length(s) < 1024) s = s " "; printf "%s\r\n", s}'; } >"$tmp/crlf.gfc"
gscn "$tmp/crlf.gfc" >"$tmp/g.scn"
run "$nadir" propagate "$tmp/g.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
if [ $rc -eq 0 ]; then ok; else no "control: CRLF .gfc with a 1024-character line: exit $rc, '$(cat "$tmp/err")'"; fi

# ---- 6. frames and geodetic arguments ---------------------------------
T=60841.3
fbad() {
    # fbad NAME PATTERN ARGS...
    name=$1; pat=$2; shift 2
    expect_bad args "$name" "$pat" "$nadir" "$@"
}
for v in nan -nan inf -inf 1e999 -1e999 "$huge" 1e-320 -4.9e-324 1e-400 "" " 1" "1 " 1x 0x 1e "1,5" --- abc; do
    case $v in
        nan|-nan|inf|-inf) why="not a finite number" ;;
        1e999|-1e999|1*0000) why="too large for a double" ;;
        -$huge) why="too large for a double" ;;
        1e-320|-4.9e-324|1e-400) why="too small" ;;
        ---) why="needs [13] numbers?, got [0-2]" ;;
        *) why="not a number" ;;
    esac
    fbad "--mjd-utc '$v'" "'--mjd-utc': ('.*' is )?($why)" frames --mjd-utc "$v"
    fbad "--dut1-s '$v'" "'--dut1-s': ('.*' is )?($why)" frames --mjd-utc $T --dut1-s "$v"
    fbad "--xp-rad '$v'" "'--xp-rad': ('.*' is )?($why)" frames --mjd-utc $T --xp-rad "$v"
    fbad "--yp-rad '$v'" "'--yp-rad': ('.*' is )?($why)" frames --mjd-utc $T --yp-rad "$v"
    fbad "--r-icrf-m '$v'" "'--r-icrf-m': ('.*' is )?($why)" frames --mjd-utc $T --r-icrf-m 7e6 "$v" 0 --v-icrf-m-s 0 7e3 0
    fbad "--v-icrf-m-s '$v'" "'--v-icrf-m-s': ('.*' is )?($why)" frames --mjd-utc $T --r-icrf-m 7e6 0 0 --v-icrf-m-s 0 0 "$v"
    fbad "--site '$v'" "'--site': ('.*' is )?($why)" frames --mjd-utc $T --site 0.9 "$v" 400
    fbad "--itrs-m '$v'" "'--itrs-m': ('.*' is )?($why)" geodetic --itrs-m "$v" 0 7e6
    fbad "--lat-rad '$v'" "'--lat-rad': ('.*' is )?($why)" geodetic --lat-rad "$v" --lon-rad 0 --h-m 0
    fbad "--lon-rad '$v'" "'--lon-rad': ('.*' is )?($why)" geodetic --lat-rad 0 --lon-rad "$v" --h-m 0
    fbad "--h-m '$v'" "'--h-m': ('.*' is )?($why)" geodetic --lat-rad 0 --lon-rad 0 --h-m "$v"
done
# absurd but finite, and integer extremes, for the ranges of the models
for v in 1e308 -1e308 9223372036854775807 -9223372036854775808 2147483648 -2147483649; do
    fbad "--mjd-utc $v" "'--mjd-utc': .* outside the span" frames --mjd-utc "$v"
    fbad "--dut1-s $v" "'--dut1-s': .* out of range" frames --mjd-utc $T --dut1-s "$v"
    fbad "--xp-rad $v" "'--xp-rad': .* out of range" frames --mjd-utc $T --xp-rad "$v"
    fbad "--site lat $v" "'--site': latitude .* outside" frames --mjd-utc $T --site "$v" 0 0
    fbad "--lat-rad $v" "'--lat-rad': .* outside" geodetic --lat-rad "$v" --lon-rad 0 --h-m 0
done
for v in 1e308 -1e308 9223372036854775807 -9223372036854775808 1.000001e12; do
    fbad "--site h $v" "'--site': .* outside" frames --mjd-utc $T --site 0 0 "$v"
    fbad "--itrs-m $v" "'--itrs-m': .* outside" geodetic --itrs-m "$v" 0 0
    fbad "--h-m $v" "'--h-m': .* outside" geodetic --lat-rad 0 --lon-rad 0 --h-m "$v"
done
big=$(head -c 100000 /dev/zero | tr '\0' '1')
fbad "a 100 kB number" "'--mjd-utc': '1+' is too large for a double" frames --mjd-utc "$big"
fbad "a 100 kB option" "unknown option '--$big'" frames --mjd-utc $T "--$big"
fbad "unknown command" "unknown command" "$big"

# ---- 7. the -o target ---------------------------------------------------
obad() {
    # obad NAME PATTERN TARGET: refused before anything runs, TARGET as it was
    name=$1; pat=$2; t=$3
    before=$(ls -ld "$t" 2>&1; stat -c '%i %F %s' "$t" 2>&1)
    expect_bad output "$name" "$pat" "$nadir" propagate $d/spin.scn -o "$t"
    after=$(ls -ld "$t" 2>&1; stat -c '%i %F %s' "$t" 2>&1)
    if [ "$before" = "$after" ] && [ -z "$(ls "$(dirname "$t")" | grep '\.tmp')" ]; then ok
    else no "[output] $name: the target changed ('$before' -> '$after') or a temporary file is left"; fi
}
mkdir "$tmp/o"
# a device node of our own (never the real /dev/null)
if mknod "$tmp/o/null" c 1 3 2>/dev/null; then
    obad "a character device (mknod c 1 3)" "-o '.*/null' is a character device: only a regular file is replaced" "$tmp/o/null"
else
    echo "not root: no device node made, -o on a device not tried"
fi
mkfifo "$tmp/o/fifo"
obad "a fifo" "is a fifo: only a regular file" "$tmp/o/fifo"
mkdir "$tmp/o/dir"
obad "a directory" "is a directory: only a regular file" "$tmp/o/dir"
obad "a directory with a slash" "is a directory" "$tmp/o/dir/"
echo keep >"$tmp/o/real.csv"
ln -s real.csv "$tmp/o/link.csv"
obad "a symbolic link to a file" "is a symbolic link: only a regular file" "$tmp/o/link.csv"
if [ "$(cat "$tmp/o/real.csv")" = keep ]; then ok; else no "[output] the link's target was written"; fi
ln -s nowhere.csv "$tmp/o/dangling.csv"
obad "a dangling symbolic link" "is a symbolic link" "$tmp/o/dangling.csv"
ln -s /dev/null "$tmp/o/devnull_link"
obad "a link to /dev/null" "is a symbolic link" "$tmp/o/devnull_link"
if python3 -c 'import socket,sys; s=socket.socket(socket.AF_UNIX); s.bind(sys.argv[1])' "$tmp/o/sock" 2>/dev/null; then
    obad "a socket" "is a socket: only a regular file" "$tmp/o/sock"
fi
expect_bad output "an empty path" "-o: empty path" "$nadir" propagate $d/spin.scn -o ""
expect_bad output "a missing directory" "cannot write '.*/nodir/x.csv' \(temporary file .*\): No such file or directory" "$nadir" propagate $d/spin.scn -o "$tmp/nodir/x.csv"
expect_bad output "under a regular file" "-o '.*/real.csv/x.csv': Not a directory" "$nadir" propagate $d/spin.scn -o "$tmp/o/real.csv/x.csv"
# modes follow the umask; an existing regular file is replaced
for um in 022 077 002 027; do
    rm -f "$tmp/o/m.csv"
    (umask $um; run "$nadir" propagate $d/spin.scn -o "$tmp/o/m.csv" 2>"$tmp/err"); rc=$?
    want=$(printf '%o' $((0666 & ~0$um)))
    got=$(stat -c '%a' "$tmp/o/m.csv" 2>/dev/null)
    count output
    if [ $rc -eq 0 ] && [ "$got" = "$want" ] && cmp -s "$tmp/o/m.csv" "$tmp/ref.csv"; then ok
    else no "[output] umask $um: exit $rc, mode $got, want $want"; fi
done
run "$nadir" propagate $d/spin.scn -o "$tmp/o/real.csv" 2>"$tmp/err"; rc=$?
if [ $rc -eq 0 ] && cmp -s "$tmp/o/real.csv" "$tmp/ref.csv"; then ok; else no "control: an existing regular file is replaced: exit $rc"; fi
# a run that fails while writing to stdout says what stdout has
{ sed 's/^r_icrf_m.*/r_icrf_m = 6528137 0 0/; s/^v_icrf_m_s.*/v_icrf_m_s = 0 4853.6 6123.5/' $d/leo.scn
  echo "drag = on"; echo "area_m2 = 10"; } >"$tmp/fall.scn"
run "$nadir" propagate "$tmp/fall.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
rows=$(($(wc -l <"$tmp/stdout") - 1))
count output
if [ $rc -eq 1 ] && grep -q "failed; stdout has the header and $rows of [0-9]* rows" "$tmp/err" && ! grep -q "no output written" "$tmp/err"; then ok
else no "[output] a failure on stdout: exit $rc, $rows rows, '$(cat "$tmp/err")'"; fi
echo "a run failing on stdout: '$(tail -n 1 "$tmp/err")'"
echo keep >"$tmp/o/fall.csv"
run "$nadir" propagate "$tmp/fall.scn" -o "$tmp/o/fall.csv" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
count output
if [ $rc -eq 1 ] && [ "$(cat "$tmp/o/fall.csv")" = keep ] && grep -q "'.*/fall.csv' not written (an existing file is left as it was)" "$tmp/err" \
   && [ -z "$(ls "$tmp/o" | grep '\.tmp')" ]; then ok
else no "[output] a failure with -o: exit $rc, '$(cat "$tmp/err")'"; fi
# stdout closed or full
count output
run "$nadir" propagate $d/spin.scn >/dev/full 2>"$tmp/err"; rc=$?
if [ $rc -eq 1 ] && grep -q "cannot write to stdout: No space left on device" "$tmp/err"; then ok; else no "[output] stdout /dev/full: exit $rc, '$(cat "$tmp/err")'"; fi

# ---- 8. signals during a run with -o -----------------------------------
sed 's/^duration_s.*/duration_s = 1e7/; s/^step_s.*/step_s = 0.01/; s/^output_s.*/output_s = 1000/' $d/spin.scn >"$tmp/long.scn"
for sig in INT TERM HUP QUIT; do
    for prev in none file; do
        rm -f "$tmp/o/long.csv"
        if [ $prev = file ]; then echo keep >"$tmp/o/long.csv"; fi
        # the shell runs background jobs with SIGINT and SIGQUIT ignored:
        # env gives them back their default action
        env --default-signal=INT,QUIT "$nadir" propagate "$tmp/long.scn" -o "$tmp/o/long.csv" 2>"$tmp/err" &
        pid=$!
        n=0
        while [ -z "$(ls "$tmp/o" | grep 'long.csv.tmp')" ] && [ $n -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
        had=$(ls "$tmp/o" | grep -c 'long.csv.tmp')
        sleep 0.2
        kill -$sig $pid
        wait $pid; rc=$?
        case $sig in INT) want=130 ;; TERM) want=143 ;; HUP) want=129 ;; QUIT) want=131 ;; esac
        count signals
        left=$(ls "$tmp/o" | grep -c 'long.csv.tmp')
        if [ $prev = file ]; then state=$(cat "$tmp/o/long.csv" 2>&1); else state=$(ls "$tmp/o/long.csv" 2>/dev/null); fi
        if [ "$had" -eq 1 ] && [ $rc -eq $want ] && [ "$left" -eq 0 ] && { { [ $prev = file ] && [ "$state" = keep ]; } || { [ $prev = none ] && [ -z "$state" ]; }; }; then ok
        else no "[signals] SIG$sig ($prev before): temporary file seen $had, exit $rc (want $want), left $left, target '$state'"; fi
    done
done

# ---- summary --------------------------------------------------------------
echo "attacks per class:"
sort "$tmp/classes" | uniq -c | while read n c; do echo "  $c: $n"; done
echo "  total: $(wc -l <"$tmp/classes")"
pass=$(grep -c '^ok$' "$tmp/tally"); fail=$(grep -c '^no$' "$tmp/tally")
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
