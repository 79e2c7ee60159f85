#!/usr/bin/env python3
"""target-bench-report.py TARGETDIR - the tables of `make bench-target`
from TARGETDIR/bench/{m7,m4f,loop-m7,loop-m4f}.txt (sim/target/bench.c and
sim/target/loop.c under qemu -icount shift=0) and the sizes of the images
(arm-none-eabi-size -A): markdown on standard output.

CPU share of a 10 Hz loop: instructions x CPI / (f x 0.1 s), with CPI = 1
(an assumption, not a measurement: the M7 issues up to two instructions
per cycle, wait states and cache misses add cycles; the M4 issues one, a
double-precision library call is integer code) at 600 MHz (M7) and
168 MHz (M4F).
"""
import os
import subprocess
import sys

BOARDS = [("m7", "Cortex-M7 (mps2-an500)", 600e6), ("m4f", "Cortex-M4F (mps2-an386)", 168e6)]
PERIOD_S = 0.1

def parse(path):
    recs = []
    if not os.path.exists(path):
        return recs
    for line in open(path, encoding="utf-8", errors="replace"):
        p = line.split()
        if not p or p[0] not in ("R", "P", "L", "M", "S", "C", "T"):
            continue
        if p[0] == "P":   # part names hold spaces: "P board=X part=NAME... insn_per_call=N"
            body = line[2:].strip()
            board = body.split()[0].split("=", 1)[1]
            name = body[body.index("part=") + 5:body.rindex(" insn_per_call=")]
            recs.append(("P", {"board": board, "part": name,
                               "insn_per_call": body.rsplit("=", 1)[1]}))
            continue
        kv = {}
        for x in p[1:]:
            if "=" in x:
                k, v = x.split("=", 1)
                kv[k] = v
        recs.append((p[0], kv))
    return recs

def share(insn, f):
    return 100.0 * float(insn) / (f * PERIOD_S)

def sizes(elf):
    try:
        out = subprocess.run(["arm-none-eabi-size", "-A", elf], capture_output=True,
                             text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    sec = {}
    for line in out.splitlines():
        p = line.split()
        if len(p) >= 3 and p[0].startswith(".") and p[1].isdigit():
            sec[p[0]] = int(p[1])
    flash = sum(v for k, v in sec.items() if k in (".vectors", ".text", ".ARM.exidx",
                ".ARM.extab", ".eh_frame", ".preinit_array", ".init_array", ".fini_array",
                ".data"))
    ram = sec.get(".data", 0) + sec.get(".bss", 0)
    return flash, ram

def core_in_image(mapfile):
    """Bytes the image's link map places from libnadir.a: code and
    constants (flash), data and bss (RAM)."""
    flash = ram = 0
    try:
        lines = open(mapfile, encoding="utf-8", errors="replace").read().splitlines()
    except OSError:
        return None
    sec = None
    for i, line in enumerate(lines):
        p = line.split()
        if not p:
            continue
        if line.startswith(" .") and len(p) == 1 and i + 1 < len(lines):
            sec = p[0]        # a long section name: its figures on the next line
            continue
        if line.startswith(" ."):
            sec = p[0]
            rest = p[1:]
        elif sec is not None and line.startswith("  ") and len(p) >= 3 and p[0].startswith("0x"):
            rest = p
        else:
            continue
        if len(rest) >= 3 and rest[0].startswith("0x") and "libnadir.a(" in rest[2]:
            n = int(rest[1], 16)
            if sec.startswith((".text", ".rodata")):
                flash += n
            elif sec.startswith(".data"):
                flash += n
                ram += n
            elif sec.startswith(".bss"):
                ram += n
        sec = None if line.startswith("  ") else sec
    return flash, ram

def lib_sizes(lib):
    try:
        out = subprocess.run(["arm-none-eabi-size", "-t", lib], capture_output=True,
                             text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    p = out.strip().splitlines()[-1].split()
    return int(p[0]), int(p[1]), int(p[2])   # text (with rodata), data, bss

def main():
    d = sys.argv[1]
    res = {b: parse(os.path.join(d, "bench", b + ".txt")) for b, _n, _f in BOARDS}
    loop = {b: parse(os.path.join(d, "bench", "loop-" + b + ".txt")) for b, _n, _f in BOARDS}
    print("### Instructions per step (`make bench-target`)\n")
    print("1000 steps of 0.1 s after 200 of warm-up, each counted alone; start-up: "
          "`nadir_prop_start`. Share: of a 10 Hz period at 600 MHz (M7) and 168 MHz (M4F), "
          "1 cycle per instruction assumed.\n")
    print("| configuration | M7 median | M7 max (kind) | M7 start-up | M4F median | "
          "M4F max (kind) | M4F start-up | M4F / M7 | M7 share, median / max | "
          "M4F share, median / max |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    r7 = {kv["cfg"]: kv for t, kv in res["m7"] if t == "R"}
    r4 = {kv["cfg"]: kv for t, kv in res["m4f"] if t == "R"}
    for cfg, a in r7.items():
        b = r4.get(cfg)
        if b is None:
            continue
        print("| %s | %s | %s (%s) | %s | %s | %s (%s) | %s | %.1f | %.3f %% / %.3f %% | "
              "%.2f %% / %.2f %% |" % (
                  cfg, f"{int(a['median_insn']):,}".replace(",", " "),
                  f"{int(a['max_insn']):,}".replace(",", " "), a["max_kind"],
                  f"{int(a['start_insn']):,}".replace(",", " "),
                  f"{int(b['median_insn']):,}".replace(",", " "),
                  f"{int(b['max_insn']):,}".replace(",", " "), b["max_kind"],
                  f"{int(b['start_insn']):,}".replace(",", " "),
                  int(b["median_insn"]) / int(a["median_insn"]),
                  share(a["median_insn"], 600e6), share(a["max_insn"], 600e6),
                  share(b["median_insn"], 168e6), share(b["max_insn"], 168e6)))
    print("\n### The full step over one hour (36 000 steps)\n")
    print("| kind of step | n | M7 max | M4F max |")
    print("|---|---:|---:|---:|")
    l7 = {kv["kind"]: kv for t, kv in res["m7"] if t == "L"}
    l4 = {kv["kind"]: kv for t, kv in res["m4f"] if t == "L"}
    for k, a in l7.items():
        b = l4.get(k, {})
        if k == "all":
            print("| mean of all | %s | %s | %s |" % (a.get("steps", ""), a.get("mean_insn", ""),
                                                    b.get("mean_insn", "")))
        else:
            print("| %s | %s | %s | %s |" % (k, a.get("n", ""), a.get("max_insn", ""),
                                              b.get("max_insn", "")))
    print("\n### Instructions per call of the parts\n")
    print("| part | M7 | M4F | M4F / M7 |")
    print("|---|---:|---:|---:|")
    p7 = {kv["part"]: kv for t, kv in res["m7"] if t == "P"}
    p4 = {kv["part"]: kv for t, kv in res["m4f"] if t == "P"}
    for k, a in p7.items():
        b = p4.get(k)
        if b is None:
            continue
        x, y = int(a["insn_per_call"]), int(b["insn_per_call"])
        print("| %s | %d | %d | %.1f |" % (k, x, y, y / x if x else float("nan")))
    print("\n### The 10 Hz loop, one orbit (`sim/target/loop.c`)\n")
    print("| board | cycles | overruns | median cycle | worst cycle | share at f, worst | "
          "stack of a cycle (painted) | stack of nadir_prop_start (painted) | "
          "stack of the image |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    for b, name, f in BOARDS:
        c = [kv for t, kv in loop[b] if t == "C"]
        s = [kv for t, kv in loop[b] if t == "S"]
        if not c or not s:
            print("| %s | (no run) | | | | | | | |" % name)
            continue
        c, s = c[-1], s[-1]
        print("| %s | %s | %s | %s | %s | %.2f %% | %s B | %s B | %s B |" % (
            name, s["cycles"], c["overruns"], c["median_cycle_insn"], c["max_cycle_insn"],
            share(c["max_cycle_insn"], f), c["cycle_stack"], c.get("start_stack", "-"),
            c["stack_used"]))
    print("\n### Memory on target (bytes)\n")
    print("| board | libnadir.a, all of it: text+rodata / data / bss | the core linked "
          "into the loop: flash / RAM | loop image flash / RAM (.data + .bss) | "
          "bench image flash / RAM |")
    print("|---|---:|---:|---:|---:|")
    for b, name, _f in BOARDS:
        lib = lib_sizes(os.path.join(d, b, "libnadir.a"))
        lo = sizes(os.path.join(d, b, "sim", "loop.elf"))
        be = sizes(os.path.join(d, b, "sim", "bench.elf"))
        co = core_in_image(os.path.join(d, b, "sim", "loop.elf.map"))
        print("| %s | %s | %s | %s | %s |" % (
            name, "%d / %d / %d" % lib if lib else "-", "%d / %d" % co if co else "-",
            "%d / %d" % lo if lo else "-", "%d / %d" % be if be else "-"))
    return 0

if __name__ == "__main__":
    sys.exit(main())
