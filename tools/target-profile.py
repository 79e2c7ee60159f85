#!/usr/bin/env python3
"""target-profile.py ELF < QEMU-LOG - instructions by function from qemu's
log of a bare-metal run (-d in_asm,exec,nochain: every translated block
with its instructions, then every execution of a block with its address
and the symbol it starts in; nochain makes every execution appear).
Only the blocks executed between a call of bench_mark_begin and one of
bench_mark_end count (sim/target/bench.c's profile build marks each
nadir_prop_step so); the figures are per marked step.

Blocks are charged to the function they start in (a block ends at a
branch, so it lies in one function; the run-time helpers of the software
double, __aeabi_dadd and the rest, are functions of their own).  Prints the
functions by instructions executed, per step of the profiled run (the
image's "R" line says how many), and the share of the soft-float and libm
routines.  A block translated more than once (qemu's icount budget may
cut one short) counts with its longest translation: an upper bound within
a few instructions per block.
"""
import collections
import re
import sys

SOFT = re.compile(r"^__aeabi_d|^__(add|sub|mul|div|neg|eq|ne|lt|le|gt|ge|unord)df|"
                  r"^__(fix|fixuns|float|floatun|extend|trunc)\w*df|^__aeabi_[fil]2d|^__aeabi_d2|"
                  r"^__aeabi_cd|^__aeabi_ul?[0-9]?d|^__ieee754|^__kernel|^__clz|^__aeabi_l")
LIBM = {"sin", "cos", "tan", "atan", "atan2", "asin", "acos", "exp", "log", "log10", "pow",
        "sqrt", "fmod", "floor", "ceil", "fabs", "hypot", "modf", "ldexp", "frexp", "scalbn",
        "copysign", "round", "trunc", "sinh", "cosh", "tanh", "cbrt"}

def main():
    size = {}
    cur_pc = None
    count = 0
    execs = collections.Counter()
    names = {}
    steps = None
    total_lines = 0
    inside = False
    for line in sys.stdin:
        total_lines += 1
        if line.startswith("Trace "):
            m = re.search(r"\[([0-9a-f]+)/([0-9a-f]+)/[0-9a-f]+/[0-9a-f]+\]\s*(\S*)", line)
            if m:
                fn = m.group(3) or "?"
                if fn.startswith("bench_mark_begin"):
                    inside = True
                    steps = (steps or 0) + 1
                elif fn.startswith("bench_mark_end"):
                    inside = False
                elif inside:
                    pc = int(m.group(2), 16)
                    execs[pc] += 1
                    if pc not in names:
                        names[pc] = fn
            continue
        if line.startswith("IN:"):
            cur_pc, count = None, 0
            continue
        m = re.match(r"^0x([0-9a-f]{8}):\s", line)
        if m:
            if cur_pc is None:
                cur_pc = int(m.group(1), 16)
            count += 1
            continue
        if line.strip() == "" and cur_pc is not None:
            size[cur_pc] = max(size.get(cur_pc, 0), count)
            cur_pc, count = None, 0
            continue
    if cur_pc is not None:
        size[cur_pc] = max(size.get(cur_pc, 0), count)
    by_fn = collections.Counter()
    for pc, n in execs.items():
        by_fn[names.get(pc, "?")] += n * size.get(pc, 0)
    total = sum(by_fn.values())
    per = steps if steps else 1
    print("profile of %s: %d instructions in all (%d log lines)%s" % (
        sys.argv[1] if len(sys.argv) > 1 else "?", total, total_lines,
        ", %d steps: per step below" % steps if steps else ""))
    soft = sum(v for k, v in by_fn.items() if SOFT.search(k))
    libm = sum(v for k, v in by_fn.items() if k in LIBM)
    print("software double (__aeabi_d*, ...): %.1f %%; libm: %.1f %%; the rest: %.1f %%"
          % (100.0 * soft / total, 100.0 * libm / total, 100.0 * (total - soft - libm) / total))
    print("%-36s %12s %7s" % ("function", "insn/step", "share"))
    for k, v in by_fn.most_common(25):
        print("%-36s %12.0f %6.1f%%" % (k, v / per, 100.0 * v / total))
    return 0

if __name__ == "__main__":
    sys.exit(main())
