#!/bin/sh
# test_cli_frames.sh BUILD - `nadir frames` and `nadir geodetic`: values
# against independent references (tests/data/cli_frames/ref.txt, made by
# make_ref.py beside it from ERFA, JPL DE421 and numpy), the output layout
# (key names and order, %.17g numbers, single spaces), the geodetic round
# trip, and every kind of bad input (a message naming the option, exit 2,
# nothing on stdout).
set -u
b=${1:-build}
nadir=$b/bin/nadir
ref=tests/data/cli_frames/ref.txt
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
ok() { pass=$((pass + 1)); }
no() { fail=$((fail + 1)); echo "FAIL $*"; }
check() { if eval "$1"; then ok; else no "$2"; fi; }

# Tolerance and measure of each key: absolute, on the largest element
# ("elem") or on the norm of the difference vector ("norm").
#  - TAI-UTC, TT-UTC: exact in both (1e-9 s allows for decimal printing).
#  - ERA against eraEra00: nadir/earth.h states 1.4e-14 rad; the UTC MJD
#    resolves ~0.6 us = 4e-11 rad, but both sides read the same double.
#  - ICRF->ITRS against eraC2t06a (full IAU 2000A): nadir's truncated
#    nutation is documented to 0.259 mas = 1.26e-9 rad (rotation angle,
#    1900-2100), which bounds every element's error; TOPO inherits it.
#  - site position: 1.26e-9 rad x 6.4e6 m = 8 mm.
#  - Moon orientation: the same IAU model (Archinal et al. 2011) in numpy;
#    only rounding differs.
#  - LVLH: the same definition (docs/conventions.md §4) in numpy; rounding only.
#  - Sun 100 km, Moon 20 km against DE421 (nadir/ephem.h: 60 km, 7.5 km
#    2000-2035).
tol() {
    case $1 in
    tai_minus_utc_s | tt_minus_utc_s) echo "1e-9 elem" ;;
    leap_table_expired) echo "0 elem" ;;
    era_rad) echo "1e-12 elem" ;;
    icrf_to_geoc | icrf_to_topo) echo "1.26e-9 elem" ;;
    site_icrf_m) echo "0.008 norm" ;;
    icrf_to_selc) echo "1e-12 elem" ;;
    icrf_to_lvlh) echo "1e-15 elem" ;;
    moon_icrf_m) echo "20e3 norm" ;;
    sun_icrf_m) echo "100e3 norm" ;;
    *) echo "" ;;
    esac
}

# cmpkey KEY TOL MODE REF OUT: exactly one `KEY = ...` line in OUT with as
# many numbers as in REF, within TOL; prints the error measured.
cmpkey() {
    awk -v key="$1" -v tol="$2" -v mode="$3" '
        FNR == NR { if ($1 == key && $2 == "=") { nr = NF - 2; for (i = 3; i <= NF; i++) r[i - 2] = $i } next }
        $1 == key && $2 == "=" { no++; n = NF - 2; for (i = 3; i <= NF; i++) o[i - 2] = $i }
        END {
            if (no != 1 || n != nr) { printf "%s: %d lines with %d numbers (want 1 with %d)\n", key, no, n, nr; exit 1 }
            worst = 0; s = 0
            for (i = 1; i <= n; i++) { d = o[i] - r[i]; if (d < 0) d = -d; if (d > worst) worst = d; s += d * d }
            err = (mode == "norm") ? sqrt(s) : worst
            printf "%s: error %.3g (tolerance %g, %s)\n", key, err, tol, mode
            exit !(err <= tol)
        }' "$4" "$5"
}

# Layout: every line is `key = N N ...`, one space apart, each number as
# %.17g prints it.
layout_ok() {
    awk '{ if (NF < 3 || $2 != "=" || $0 !~ /^[a-z_]+ = [^ ]+( [^ ]+)*$/) exit 1
           for (i = 3; i <= NF; i++) if (sprintf("%.17g", $i + 0) != $i) exit 1 }' "$1"
}

# --- frames: each reference case ---
cases=$(awk '$1 == "case" { print $2 }' "$ref")
check '[ -n "$cases" ]' "no cases in $ref"
for c in $cases; do
    awk -v c="$c" '$1 == "case" { on = ($2 == c); next } $1 == "end" { on = 0 } on' "$ref" >"$tmp/$c.ref"
    args=$(sed -n 's/^args //p' "$tmp/$c.ref")
    # shellcheck disable=SC2086
    "$nadir" frames $args >"$tmp/$c.out" 2>"$tmp/$c.err"; rc=$?
    check '[ $rc -eq 0 ]' "frames $c: exit $rc: $(cat "$tmp/$c.err")"
    want=$(awk '$2 == "=" { print $1 }' "$tmp/$c.ref" | tr '\n' ' ')
    got=$(awk '{ print $1 }' "$tmp/$c.out" | tr '\n' ' ')
    check '[ "$got" = "$want" ]' "frames $c: keys '$got', want '$want'"
    check 'layout_ok "$tmp/$c.out"' "frames $c: layout: $(cat "$tmp/$c.out")"
    for k in $want; do
        set -- $(tol "$k")
        if [ $# -ne 2 ]; then no "frames $c: no tolerance for $k"; continue; fi
        if msg=$(cmpkey "$k" "$1" "$2" "$tmp/$c.ref" "$tmp/$c.out"); then ok; echo "  $c $msg"
        else no "frames $c: $msg"; fi
    done
done
check 'grep -q "past the leap-second table" "$tmp/expired.err"' "expired: no warning on stderr"
check '[ ! -s "$tmp/eop.err" ]' "eop: unexpected stderr: $(cat "$tmp/eop.err")"
# Matrices are rotations: rows orthonormal to rounding (icrf_to_geoc, eop).
check 'awk "\$1 == \"icrf_to_geoc\" { w = 0; for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) { s = 0; for (k = 0; k < 3; k++) s += \$(3 + 3 * i + k) * \$(3 + 3 * j + k); d = s - (i == j); if (d < 0) d = -d; if (d > w) w = d }; exit !(w < 1e-15) }" "$tmp/eop.out"' "icrf_to_geoc not orthonormal"

# --- geodetic: against eraGd2gc, the inverse, and the round trip ---
geos=$(awk '$1 == "geo" { print $2 }' "$ref")
for g in $geos; do
    awk -v c="$g" '$1 == "geo" { on = ($2 == c); next } $1 == "end" { on = 0 } on' "$ref" >"$tmp/g.ref"
    set -- $(sed -n 's/^lat_lon_h //p' "$tmp/g.ref")
    lat=$1; lon=$2; h=$3
    "$nadir" geodetic --lat-rad "$lat" --lon-rad "$lon" --h-m "$h" >"$tmp/g.out" 2>"$tmp/g.err"; rc=$?
    check '[ $rc -eq 0 ] && [ "$(wc -l <"$tmp/g.out")" -eq 1 ] && layout_ok "$tmp/g.out"' "geodetic $g forward: exit $rc, $(cat "$tmp/g.out" "$tmp/g.err")"
    # eraGd2gc and nadir use the same closed formula: rounding only.
    if msg=$(cmpkey itrs_m 1e-8 norm "$tmp/g.ref" "$tmp/g.out"); then ok; echo "  geo $g $msg"
    else no "geodetic $g: $msg"; fi
    # Inverse of the ERFA position, and of nadir's own (round trip).
    for src in ref out; do
        set -- $(sed -n 's/^itrs_m = //p' "$tmp/g.$src")
        "$nadir" geodetic --itrs-m "$1" "$2" "$3" >"$tmp/gi.out" 2>"$tmp/g.err"; rc=$?
        check '[ $rc -eq 0 ] && [ "$(awk "{print \$1}" "$tmp/gi.out" | tr "\n" " ")" = "lat_rad lon_rad h_m " ] && layout_ok "$tmp/gi.out"' "geodetic $g inverse ($src): exit $rc, $(cat "$tmp/gi.out" "$tmp/g.err")"
        # Tolerances as distances on the surface: 1e-13 rad of latitude
        # (0.6 um), 1e-13 rad / cos(lat) of longitude; 4e-8 m of height
        # (nadir/geo.h: round trip <= 4.1e-8 m).
        msg=$(awk -v lat="$lat" -v lon="$lon" -v h="$h" '
            { v[$1] = $3 }
            END {
                dl = v["lat_rad"] - lat; if (dl < 0) dl = -dl
                dn = v["lon_rad"] - lon; if (dn < 0) dn = -dn
                dh = v["h_m"] - h; if (dh < 0) dh = -dh
                c = cos(lat)
                printf "dlat %.3g rad, dlon*cos(lat) %.3g rad, dh %.3g m", dl, dn * c, dh
                exit !(dl <= 1e-13 && dn * c <= 1e-13 && dh <= 4.1e-8)
            }' "$tmp/gi.out")
        if [ $? -eq 0 ]; then ok; echo "  geo $g inverse ($src): $msg"; else no "geodetic $g inverse ($src): $msg"; fi
    done
done

# --- bad input: exit 2, the option named on stderr, nothing on stdout ---
bad() {
    # bad CMD PATTERN ARGS...
    cmd=$1; pat=$2; shift 2
    "$nadir" "$cmd" "$@" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
    if [ $rc -eq 2 ] && [ ! -s "$tmp/stdout" ] && grep -Eq -- "$pat" "$tmp/err"; then ok
    else no "$cmd $*: exit $rc, stdout '$(cat "$tmp/stdout")', stderr '$(cat "$tmp/err")', want /$pat/"; fi
}
T=60841.3
bad frames "'--mjd-utc' is required"
bad frames "'--mjd-utc' is required" --dut1-s 0.1
bad frames "unknown option '--foo'" --mjd-utc $T --foo
bad frames "unknown option '-x'" -x --mjd-utc $T
bad frames "unexpected argument 'foo'" foo --mjd-utc $T
bad frames "'--mjd-utc': needs 1 number, got 0" --mjd-utc
bad frames "'--mjd-utc': needs 1 number, got 0" --mjd-utc --dut1-s 0
bad frames "'--r-icrf-m': needs 3 numbers, got 2" --mjd-utc $T --r-icrf-m 7e6 0 --v-icrf-m-s 0 7e3 0
bad frames "'--v-icrf-m-s': needs 3 numbers, got 1" --mjd-utc $T --r-icrf-m 7e6 0 0 --v-icrf-m-s 0
bad frames "'--site': needs 3 numbers, got 2" --mjd-utc $T --site 0.5 0.5
bad frames "'--mjd-utc': takes 1 number; extra argument '60842'" --mjd-utc $T 60842
bad frames "'--site': takes 3 numbers; extra argument '5'" --mjd-utc $T --site 0 0 0 5
bad frames "'--dut1-s': takes 1 number; extra argument '-0.2'" --mjd-utc $T --dut1-s 0.1 -0.2
bad frames "'--mjd-utc': 'abc' is not a number" --mjd-utc abc
bad frames "'--mjd-utc': '6e4x' is not a number" --mjd-utc 6e4x
bad frames "'--mjd-utc': '' is not a number" --mjd-utc ""
bad frames "'--mjd-utc': ' 60000' is not a number" --mjd-utc " 60000"
bad frames "'--mjd-utc': '60000 ' is not a number" --mjd-utc "60000 "
bad frames "'--xp-rad': '1e-6,' is not a number" --mjd-utc $T --xp-rad 1e-6,
bad frames "'--mjd-utc': 'nan' is not a finite number" --mjd-utc nan
bad frames "'--dut1-s': 'inf' is not a finite number" --mjd-utc $T --dut1-s inf
bad frames "'--r-icrf-m': '-inf' is not a finite number" --mjd-utc $T --r-icrf-m 1 -inf 0 --v-icrf-m-s 0 1 0
bad frames "'--site': '1e999' is too large for a double" --mjd-utc $T --site 0 0 1e999
bad frames "'--mjd-utc': given twice" --mjd-utc $T --mjd-utc $T
bad frames "'--site': given twice" --mjd-utc $T --site 0 0 0 --site 0 0 0
bad frames "'--r-icrf-m' needs '--v-icrf-m-s'" --mjd-utc $T --r-icrf-m 7e6 0 0
bad frames "'--v-icrf-m-s' needs '--r-icrf-m'" --mjd-utc $T --v-icrf-m-s 0 7e3 0
bad frames "'--mjd-utc': 41316.9 is outside the span of the time scales" --mjd-utc 41316.9
bad frames "'--mjd-utc': 200000 is outside the span of the time scales" --mjd-utc 200000
bad frames "'--mjd-utc': 70000 is outside the span of the Sun and Moon" --mjd-utc 70000
bad frames "'--dut1-s': 2.5 is out of range" --mjd-utc $T --dut1-s 2.5
bad frames "'--dut1-s': -3 is out of range" --mjd-utc $T --dut1-s -3
bad frames "'--xp-rad': 2e-5 is out of range" --mjd-utc $T --xp-rad 2e-5
bad frames "'--yp-rad': -2e-5 is out of range" --mjd-utc $T --yp-rad -2e-5
bad frames "'--site': latitude 1.6 rad is outside" --mjd-utc $T --site 1.6 0 0
bad frames "'--site': latitude -2 rad is outside" --mjd-utc $T --site -2 0 0
bad frames "'--site': height -7e6 m is outside" --mjd-utc $T --site 0.5 0 -7e6
bad frames "'--site': height 2e12 m is outside" --mjd-utc $T --site 0.5 0 2e12
bad frames "'--r-icrf-m', '--v-icrf-m-s': the LVLH frame is undefined" --mjd-utc $T --r-icrf-m 0 0 0 --v-icrf-m-s 0 7e3 0
bad frames "'--r-icrf-m', '--v-icrf-m-s': the LVLH frame is undefined" --mjd-utc $T --r-icrf-m 7e6 0 0 --v-icrf-m-s 0 0 0
bad frames "'--r-icrf-m', '--v-icrf-m-s': the LVLH frame is undefined" --mjd-utc $T --r-icrf-m 7e6 1e6 0 --v-icrf-m-s 7e3 1e3 0
bad geodetic "'--lat-rad' is missing"
bad geodetic "'--h-m' is missing" --lat-rad 0.5 --lon-rad 0.1
bad geodetic "'--lon-rad' is missing" --lat-rad 0.5 --h-m 0
bad geodetic "'--h-m' cannot be combined with '--itrs-m'" --itrs-m 7e6 0 0 --h-m 0
bad geodetic "'--itrs-m': needs 3 numbers, got 2" --itrs-m 7e6 0
bad geodetic "'--itrs-m': takes 3 numbers; extra argument '4'" --itrs-m 7e6 0 0 4
bad geodetic "'--itrs-m': 'x' is not a number" --itrs-m 7e6 x 0
bad geodetic "'--lat-rad': 'nan' is not a finite number" --lat-rad nan --lon-rad 0 --h-m 0
bad geodetic "'--itrs-m': \|r\| = 0 m is outside" --itrs-m 0 0 0
bad geodetic "'--itrs-m': \|r\| = 99999 m is outside" --itrs-m 99999 0 0
bad geodetic "'--itrs-m': \|r\| = 1e\+13 m is outside" --itrs-m 1e13 0 0
bad geodetic "'--lat-rad': 1.571 is outside" --lat-rad 1.571 --lon-rad 0 --h-m 0
bad geodetic "'--h-m': -6000001 is outside" --lat-rad 0.5 --lon-rad 0 --h-m -6000001
bad geodetic "'--h-m': given twice" --lat-rad 0.5 --lon-rad 0 --h-m 1 --h-m 2
bad geodetic "unknown option '--site'" --site 0 0 0

# --- help ---
for c in frames geodetic; do
    "$nadir" $c --help >"$tmp/stdout" 2>"$tmp/err"; rc=$?
    check '[ $rc -eq 0 ] && grep -q "usage: nadir $c" "$tmp/stdout" && [ ! -s "$tmp/err" ]' "$c --help: exit $rc"
done
"$nadir" help >"$tmp/stdout" 2>&1
check 'grep -q "frames" "$tmp/stdout" && grep -q "geodetic" "$tmp/stdout"' "nadir help lists frames and geodetic"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
