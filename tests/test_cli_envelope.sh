#!/bin/sh
# test_cli_envelope.sh BUILD - every scenario key that feeds the library's
# input envelope (include/nadir/envelope.h): a value just outside it, one
# absurdly outside and one inside, each from the LEO reference scenario.
# An outside value must fail with exit 2, nothing on stdout, and a message
# that names the line, the key, the value and the allowed range
# ("key 'K': V is outside [LO, HI] UNIT"); the inside one must run.
set -u
b=${1:-build}
nadir=$(cd "$b/bin" && pwd)/nadir
d=tests/data/cli
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: >"$tmp/tally"
ok() { echo ok >>"$tmp/tally"; }
no() { echo no >>"$tmp/tally"; echo "FAIL $*"; }
n=0

# out NAME PATTERN KEY-LINE...: leo.scn with the lines replaced or appended
# must fail with PATTERN (an extended regular expression) on stderr.
scn() {
    # the reference scenario with every KEY = ... line of the arguments
    # replacing its own (or appended)
    cp $d/leo.scn "$tmp/s.scn"
    for l in "$@"; do
        k=${l%% =*}
        if grep -q "^$k *=" "$tmp/s.scn"; then
            awk -v k="$k" -v l="$l" '{ if ($0 ~ "^" k " *=") print l; else print }' \
                "$tmp/s.scn" >"$tmp/s2.scn" && mv "$tmp/s2.scn" "$tmp/s.scn"
        else
            echo "$l" >>"$tmp/s.scn"
        fi
    done
}
out() {
    name=$1; pat=$2; shift 2
    scn "$@"
    n=$((n + 1))
    "$nadir" propagate "$tmp/s.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
    if [ $rc -eq 2 ] && [ ! -s "$tmp/stdout" ] && grep -Eq "$pat" "$tmp/err"; then ok
    else no "$name: rc $rc, stdout $(wc -c <"$tmp/stdout") bytes, stderr '$(cat "$tmp/err")' (want '$pat')"; fi
}
runs() {
    name=$1; shift
    scn "$@"
    n=$((n + 1))
    "$nadir" propagate "$tmp/s.scn" >"$tmp/stdout" 2>"$tmp/err"; rc=$?
    if [ $rc -eq 0 ] && [ -s "$tmp/stdout" ]; then ok
    else no "$name: rc $rc, stderr '$(cat "$tmp/err")' (want a run)"; fi
}

# the example of the report: a control torque of 1e200 N m
out control_1e200 "key 'control_torque_body_N_m': 1e\+200 is outside \[-10000, 10000\] N m" \
    "control_torque_body_N_m = 1e200 0 0"
out control_just "key 'control_torque_body_N_m': -10001 is outside \[-10000, 10000\] N m" \
    "control_torque_body_N_m = 0 -10001 0"
runs control_small "control_torque_body_N_m = 0 0 1e-6"
# step: below the clock's 1 ns, above a day
out step_small ":6: key 'step_s': 4e-10 is outside \[1e-09, 86400\] s" "step_s = 4e-10"
out step_denormal ":6: key 'step_s': 1e-300 is outside \[1e-09, 86400\] s" "step_s = 1e-300"
out step_big ":6: key 'step_s': 172800 is outside \[1e-09, 86400\] s" "step_s = 172800" "duration_s = 172800" "output_s = 172800"
# the state
out r_far ":8: key 'r_icrf_m': \|r\| = 2e\+10 is outside \[1, 1e\+10\] m" "r_icrf_m = 2e10 0 0"
out r_absurd ":8: key 'r_icrf_m': \|r\| = 1e\+300 is outside" "r_icrf_m = 0 1e300 0"
out r_tiny ":8: key 'r_icrf_m': \|r\| = 0.5 is outside \[1, 1e\+10\] m" "r_icrf_m = 0.5 0 0"
out v_fast ":9: key 'v_icrf_m_s': \|v\| = 200000 is outside \[0, 100000\] m/s" "v_icrf_m_s = 0 2e5 0"
out w_fast ":13: key 'w_body_rad_s': \|w\| = 1e\+30 is outside \[0, 100\] rad/s" "w_body_rad_s = 1e30 0 0"
out w_just ":13: key 'w_body_rad_s': \|w\| = 101 is outside \[0, 100\] rad/s" "w_body_rad_s = 0 101 0"
runs w_fast_ok "w_body_rad_s = 0 0 99" "step_s = 1" "duration_s = 10" "output_s = 10"
# the spacecraft
out mass_big ":10: key 'mass_kg': 1e\+08 is outside \[0.001, 1e\+07\] kg" "mass_kg = 1e8"
out mass_small ":10: key 'mass_kg': 0.0001 is outside \[0.001, 1e\+07\] kg" "mass_kg = 1e-4"
out inertia_big ":11: key 'inertia_kg_m2': moment 1e\+11 is outside \[1e-09, 1e\+10\] kg m\^2" "inertia_kg_m2 = 1e11 1e11 1e11 0 0 0"
out inertia_small ":11: key 'inertia_kg_m2': moment 1e-10 is outside" "inertia_kg_m2 = 1e-10 1e-10 1e-10 0 0 0"
out inertia_product ":11: key 'inertia_kg_m2': product 1e\+30 is outside" "inertia_kg_m2 = 1 1 1 1e30 0 0"
# wheels: ax ay az J speed max_torque max_speed [coulomb viscous]
out wheel_speed_over ":15: key 'wheel': speed_rad_s 700 is outside \[-600, 600\] rad/s \(the wheel's max_speed_rad_s\)" "wheel = 0 0 1 1e-3 700 0.01 600"
out wheel_speed_1e31 ":15: key 'wheel': speed_rad_s 1e\+31 is outside" "wheel = 0 0 1 1e-3 1e31 0.01 600"
runs wheel_speed_at "wheel = 0 0 1 1e-3 -600 0.01 600"
out wheel_j ":15: key 'wheel': J_kg_m2 1e\+04 is outside \[1e-09, 1000\] kg m\^2|:15: key 'wheel': J_kg_m2 10000 is outside" "wheel = 0 0 1 1e4 0 0.01 600"
out wheel_j_tiny ":15: key 'wheel': J_kg_m2 1e-12 is outside \[1e-09, 1000\] kg m\^2" "wheel = 0 0 1 1e-12 0 0.01 600"
out wheel_torque ":15: key 'wheel': max_torque_N_m 5000 is outside \[0, 1000\] N m" "wheel = 0 0 1 1e-3 0 5000 600"
out wheel_maxspeed ":15: key 'wheel': max_speed_rad_s 1e\+05 is outside \[0, 10000\] rad/s|max_speed_rad_s 100000 is outside" "wheel = 0 0 1 1e-3 0 0.01 1e5"
out wheel_coulomb ":15: key 'wheel': coulomb_N_m 2000 is outside \[0, 1000\] N m" "wheel = 0 0 1 1e-3 0 0.01 600 2000 0"
out wheel_viscous ":15: key 'wheel': viscous_N_m_s 1e\+20 is outside \[0, 1000\] N m s" "wheel = 0 0 1 1e-3 0 0.01 600 0 1e20"
out wheel_cmd ":16: key 'wheel_torque_N_m': 1e\+26 is outside \[-1000, 1000\] N m" "wheel = 0 0 1 1e-3 0 0.01 600" "wheel_torque_N_m = 1e26"
runs wheel_cmd_clamped "wheel = 0 0 1 1e-3 0 0.01 600" "wheel_torque_N_m = 5"
# surfaces: area nx ny nz cpx cpy cpz cd rho_spec rho_diff
out surf_area ":16: key 'surface': area_m2 1e\+06 is outside \[0, 100000\] m\^2" "torques = srp" "surface = 1e6 1 0 0 0 0 0 2 0 0"
out surf_cp ":16: key 'surface': 5000 is outside \[-1000, 1000\] m \(centre of pressure\)" "torques = srp" "surface = 1 1 0 0 5000 0 0 2 0 0"
out surf_cd ":16: key 'surface': cd 50 is outside \[0, 10\]" "torques = srp" "surface = 1 1 0 0 0 0 0 50 0 0"
# the environment, fixed by the file
out density ":17: key 'density_kg_m3': 1e\+20 is outside \[0, 10\] kg/m\^3" "torques = aero" "surface = 1 1 0 0 0.1 0 0 2 0 0" "density_kg_m3 = 1e20"
runs density_ok "torques = aero" "surface = 1 1 0 0 0.1 0 0 2 0 0" "density_kg_m3 = 1e-12"
out flux ":18: key 'solar_flux_W_m2': 1e\+07 is outside \[0, 1e\+06\] W/m\^2" "torques = srp" "surface = 1 1 0 0 0.1 0 0 2 0 0" "sun_icrf = 1 0 0" "solar_flux_W_m2 = 1e7"
# the force model
out gm ":15: key 'gm_m3_s2': 1e\+30 is outside \[0, 1e\+21\] m\^3/s\^2" "gm_m3_s2 = 1e30"
out re ":16: key 're_m': 1e\+12 is outside \[0, 1e\+10\] m" "gravity = j2" "re_m = 1e12"
out area ":16: key 'area_m2': 1e\+09 is outside \[0, 100000\] m\^2" "drag = on" "area_m2 = 1e9"
out cd ":17: key 'cd': 100 is outside \[0, 10\]" "drag = on" "area_m2 = 1" "cd = 100"
out cr ":17: key 'cr': 3 is outside \[0, 2\]" "srp = on" "area_m2 = 1" "cr = 3"
runs cr_ok "srp = on" "area_m2 = 1" "cr = 2"

total=$(wc -l <"$tmp/tally")
passed=$(grep -c '^ok$' "$tmp/tally")
failed=$((total - passed))
echo "$n envelope cases"
[ "$n" -eq "$total" ] || { echo "FAIL $n cases but $total results"; failed=$((failed + 1)); }
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
