#!/usr/bin/env python3
"""target-digest.py HOST M7 M4F - compares the digests of sim/target/digest.c
(lines "V GROUP INDEX HEX") of the host and the two boards: per group, how
many values are bit-identical to the host's and the largest difference,
relative to the value (libm groups: in units in the last place).

Checks (each prints its measured value and its bound):
  - every run printed every value and ended with END;
  - sqrt and fmod (correctly rounded, exact) are bit-identical everywhere;
  - the other libm functions within MAX_ULP of the host;
  - every propagated state within REL of the host's, relative to the norm
    of its vector (position, velocity, quaternion, rate, wheel speeds).
Ends with "N passed, N failed".
"""
import math
import struct
import sys

MAX_ULP = 2.0        # 2x the largest measured (1 ulp: newlib against glibc)
REL = 4e-16          # 3x the largest measured (1.35e-16: one wheel speed, full step)

def load(path):
    vals, end = {}, False
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            p = line.split()
            if p[:1] == ["V"] and len(p) == 4:
                vals[(p[1], int(p[2]))] = struct.unpack(">d", bytes.fromhex(p[3]))[0]
            elif line.strip() == "END":
                end = True
    return vals, end

def ulps(a, b):
    if a == b:
        return 0.0
    if not (math.isfinite(a) and math.isfinite(b)):
        return math.inf
    return abs(a - b) / math.ulp(b)

# the vectors of a state, by index (digest.c's order)
VECS = [("r", 0, 3), ("v", 3, 6), ("q", 6, 10), ("w", 10, 13), ("wheels", 13, 99)]
LIBM = ["sin", "cos", "atan2", "exp", "log", "sqrt", "pow", "fmod"]
EXACT = ["sqrt", "fmod"]

def main():
    host, hend = load(sys.argv[1])
    boards = [("m7", sys.argv[2]), ("m4f", sys.argv[3])]
    npass = nfail = 0

    def check(ok, what):
        nonlocal npass, nfail
        if ok:
            npass += 1
            print("ok   " + what)
        else:
            nfail += 1
            print("FAIL " + what)

    check(hend and len(host) > 0, "host digest complete (%d values)" % len(host))
    groups = []
    for (g, _k) in host:
        if g not in groups:
            groups.append(g)
    for bname, path in boards:
        tv, tend = load(path)
        check(tend and set(tv) == set(host),
              "%s digest complete (%d of %d values)" % (bname, len(tv), len(host)))
        print("%s against the host:" % bname)
        print("  %-26s %9s %12s" % ("group", "identical", "largest"))
        for g in groups:
            keys = sorted(k for k in host if k[0] == g)
            same = sum(1 for k in keys if k in tv and
                       struct.pack(">d", tv[k]) == struct.pack(">d", host[k]))
            if g in LIBM:
                worst = max((ulps(tv.get(k, math.nan), host[k]) for k in keys), default=0.0)
                print("  %-26s %4d/%-4d %9.3g ulp" % (g, same, len(keys), worst))
                if g in EXACT:
                    check(same == len(keys), "%s %s bit-identical (%d/%d)" % (bname, g, same, len(keys)))
                else:
                    check(worst <= MAX_ULP, "%s %s within %g ulp of the host (%.3g)"
                          % (bname, g, MAX_ULP, worst))
                continue
            worst = 0.0
            for vn, lo, hi in VECS:
                ks = [k for k in keys if lo <= k[1] < hi]
                if not ks:
                    continue
                norm = math.sqrt(sum(host[k] ** 2 for k in ks))
                d = math.sqrt(sum((tv.get(k, math.nan) - host[k]) ** 2 for k in ks))
                if norm > 0.0:
                    worst = max(worst, d / norm) if math.isfinite(d) else math.inf
            print("  %-26s %4d/%-4d %9.3g rel" % (g, same, len(keys), worst))
            check(worst <= REL, "%s %s state within %g of the host (%.3g)" % (bname, g, REL, worst))
    print("%d passed, %d failed" % (npass, nfail))
    return 0 if nfail == 0 else 1

if __name__ == "__main__":
    sys.exit(main())
