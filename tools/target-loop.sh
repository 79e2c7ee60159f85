#!/bin/sh
# target-loop.sh TARGETDIR - the 10 Hz flight loop (sim/target/loop.c) for
# one orbit on the Cortex-M7 board (-icount shift=0: SysTick-paced in
# emulated time) and the same loop on the host; checks the loop's own
# results on each (every step succeeded, settled, on the board no overrun)
# and that the board's summary matches the host's: the settling time to
# the step, the pointing error (RMS, maximum) and wheel speed range and the
# final orbit radius within REL (relative).  Measured with gcc 12.2 and
# newlib: the wheel speeds, the radius and the settling time identical,
# the RMS error 3.2e-16 and the largest error 7.2e-13 apart (libm's sin,
# cos and atan2 differ from glibc's by an ulp at times: see
# tools/target-digest.py); REL is 3x the largest.
# Ends with "N passed, N failed".
set -u
d=$1
REL=${LOOP_REL:-2e-12}
o=$d/loop
mkdir -p "$o"
"$d/host/loop" >"$o/host.txt" 2>&1; hrc=$?
sh tools/target-qemu.sh mps2-an500 "${TG_TIMEOUT:-600}" "$d/m7/sim/loop.elf" \
    -icount shift=0,sleep=off >"$o/m7.txt" 2>&1; trc=$?
grep -E '^(loop|S |C )' "$o/m7.txt"
grep -E '^(loop|S )' "$o/host.txt"
grep -E '^FAIL' "$o/host.txt" "$o/m7.txt"
exec "${PYTHON:-python3}" - "$o/host.txt" "$o/m7.txt" "$hrc" "$trc" "$REL" <<'PY'
import sys
def summary(path):
    kv = {}
    res = None
    for line in open(path, encoding="utf-8", errors="replace"):
        if line.startswith("S "):
            kv = dict(p.split("=", 1) for p in line.split()[1:])
        if line.rstrip().endswith(" failed") and " passed, " in line:
            res = line.split()
    return kv, res
h, hres = summary(sys.argv[1])
t, tres = summary(sys.argv[2])
hrc, trc, rel = int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
n_ok = n_bad = 0
def check(ok, what):
    global n_ok, n_bad
    print(("ok   " if ok else "FAIL ") + what)
    if ok:
        n_ok += 1
    else:
        n_bad += 1
check(hrc == 0 and hres is not None and hres[2] == "0", "host loop: its checks pass (%s)" % " ".join(hres or ["none"]))
check(trc == 0 and tres is not None and tres[2] == "0", "m7 loop: its checks pass (%s)" % " ".join(tres or ["none"]))
check(h.get("cycles") is not None and h.get("cycles") == t.get("cycles"), "same number of cycles (%s)" % t.get("cycles"))
check(h.get("settle_s") is not None and h.get("settle_s") == t.get("settle_s"),
      "settling time the same to the step (host %s s, m7 %s s)" % (h.get("settle_s"), t.get("settle_s")))
for k in ["rms_deg", "max_deg", "wheel_min_rad_s", "wheel_max_rad_s", "r_final_m"]:
    try:
        a, b = float(h[k]), float(t[k])
        d = abs(a - b) / abs(a) if a != 0.0 else abs(b)
    except (KeyError, ValueError):
        a = b = d = float("nan")
    check(d <= rel, "%s: host %.17g, m7 %.17g, relative difference %.3g (<= %g)" % (k, a, b, d, rel))
print("%d passed, %d failed" % (n_ok, n_bad))
sys.exit(0 if n_bad == 0 else 1)
PY
