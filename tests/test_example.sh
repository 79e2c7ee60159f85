#!/bin/sh
# test_example.sh BUILD - the library example of the README
# (examples/propagate.c): the README shows it verbatim, it runs cleanly, and
# what it prints makes physical sense for one orbit of a 500 km
# sun-synchronous CubeSat whose one wheel is spun up by 1 uN m:
#  - one line every 600 s and the last at 5700 s, every field a number;
#  - the radius stays within 15 km of the initial 6878.137 km (a 500 km
#    circular orbit in an 8x8 field: J2 moves it by ~7 km), the height
#    above the ellipsoid within 485..536 km (that plus the 21 km flattening);
#  - the ground track reaches, and does not pass, the latitude the
#    inclination allows (180 - 97.4 = 82.6 deg, geodetic up to 0.2 more);
#  - the quaternion stays unit to 2 ulp;
#  - the wheel's momentum is the motor torque times the time (no friction:
#    h = 1e-6 N m * t) and its speed relative to the body is h / J - w_z;
#  - the body turns the other way, w_z = -h / (Izz - J), up to the
#    gravity-gradient torque (the measured difference is logged).
set -u
b=${1:-build}
ex=$b/examples/propagate
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/tally"
ok() { echo ok >>"$tmp/tally"; }
no() { echo no >>"$tmp/tally"; echo "FAIL $*"; }
check() { if eval "$1"; then ok; else no "$2"; fi; }

# --- the README shows the program as it is --------------------------------
awk '/^## Using the library/ { s = 1 } s && /^```c$/ { c = 1; next }
     c && /^```$/ { exit } c { print }' README.md >"$tmp/readme.c"
if [ -s "$tmp/readme.c" ] && cmp -s "$tmp/readme.c" examples/propagate.c; then ok
else no "the README's C block under 'Using the library' is not examples/propagate.c:"
     diff "$tmp/readme.c" examples/propagate.c | head -n 20; fi

# --- it runs -----------------------------------------------------------
"$ex" >"$tmp/out" 2>"$tmp/err"; rc=$?
check '[ $rc -eq 0 ]' "exit $rc"
check '[ ! -s "$tmp/err" ]' "stderr: $(head -c 300 "$tmp/err")"
cat "$tmp/out"
want='t_s r_km alt_km lat_deg lon_deg v_m_s qnorm_err wz_body_rad_s wheel_h_N_m_s wheel_rad_s'
check '[ "$(head -n 1 "$tmp/out")" = "$want" ]' "header: $(head -n 1 "$tmp/out")"
check '[ "$(awk "NR>1" "$tmp/out" | wc -l)" -eq 11 ]' "rows: $(awk 'NR>1' "$tmp/out" | wc -l) (want 11)"
check '[ "$(awk "NR>1 {printf \"%s \", \$1}" "$tmp/out")" = "0.0 600.0 1200.0 1800.0 2400.0 3000.0 3600.0 4200.0 4800.0 5400.0 5700.0 " ]' \
      "times: $(awk 'NR>1 {printf "%s ", $1}' "$tmp/out")"
check '[ "$(awk "NR>1 && (NF != 10 || \$0 ~ /nan|inf/)" "$tmp/out" | wc -l)" -eq 0 ]' \
      "every row: 10 finite numbers"

# the output the README shows is the output
awk '/^Its output/ { s = 1 } s && /^```$/ { if (c) exit; c = 1; next }
     c && $0 != "..." { print }' README.md >"$tmp/readme.out"
n=$(wc -l <"$tmp/readme.out"); m=0
while IFS= read -r line; do
    grep -qxF -- "$line" "$tmp/out" && m=$((m + 1))
done <"$tmp/readme.out"
check '[ "$n" -ge 3 ] && [ "$m" -eq "$n" ]' "README output: $m of $n lines are in the program's output"

# --- the physics --------------------------------------------------------
# each check: an awk program that prints "ok MEASURED" or "no MEASURED"
phys() {
    name=$1; prog=$2
    res=$(awk "NR>1 { $prog }" "$tmp/out" | tail -n 1)
    echo "$name: ${res#* }"
    case $res in ok*) ok ;; *) no "$name: ${res#* }" ;; esac
}
phys "radius" '
    d = $2 - 6878.137; if (d < 0) d = -d; if (d > m) m = d
    print (m < 15 ? "ok" : "no"), "max |r - r0| " m " km (bound 15)"'
phys "height" '
    if (NR == 2 || $3 < lo) lo = $3; if (NR == 2 || $3 > hi) hi = $3
    print (lo > 485 && hi < 536 ? "ok" : "no"), "height " lo " .. " hi " km (bound 485 .. 536)"'
phys "latitude" '
    l = $4 < 0 ? -$4 : $4; if (l > m) m = l
    print (m > 75 && m <= 82.8 ? "ok" : "no"), "max |lat| " m " deg (sampled every 600 s; bound 75 .. 82.8)"'
phys "quaternion" '
    e = $7 < 0 ? -$7 : $7; if (e > m + 0) m = e
    print (m + 0 <= 4.5e-16 ? "ok" : "no"), "max ||q| - 1| " m + 0 " (bound 4.5e-16)"'
phys "wheel momentum" '
    w = 1e-6 * $1; d = $9 - w; if (d < 0) d = -d
    if (d > 5e-7 * w + 1e-12) bad = 1; if (d > m) m = d
    print (bad ? "no" : "ok"), "max |h - tau t| " m " N m s (print precision 5e-7 relative)"'
phys "wheel speed" '
    d = $10 - ($9 / 2e-5 - $8); if (d < 0) d = -d; if (d > m) m = d
    print (m < 0.003 ? "ok" : "no"), "max |Omega - (h/J - w_z)| " m " rad/s (print precision 0.0015)"'
phys "body rate" '
    d = $8 + $9 / (0.06 - 2e-5); if (d < 0) d = -d; if (d > m) m = d
    print (m < 2.7e-4 && $8 < -0.09 ? "ok" : "no"), "max |w_z + h/(Izz - J)| " m " rad/s (bound 2.7e-4, gravity gradient), final w_z " $8'

p=$(grep -c '^ok$' "$tmp/tally"); f=$(grep -c '^no$' "$tmp/tally")
echo "$p passed, $f failed"
[ "$f" -eq 0 ]
