#!/bin/sh
# target-digest.sh TARGETDIR - runs sim/target/digest.c on the host
# (TARGETDIR/host/digest) and on both boards (TARGETDIR/{m7,m4f}/sim/
# digest.elf) and compares the results (tools/target-digest.py): which are
# bit-identical, and by how much the others differ.  Output of the runs in
# TARGETDIR/digest/.  Ends with "N passed, N failed".
set -u
d=$1
o=$d/digest
mkdir -p "$o"
"$d/host/digest" >"$o/host.txt" || echo "FAIL host digest: status $?"
sh tools/target-qemu.sh mps2-an500 "${TG_TIMEOUT:-600}" "$d/m7/sim/digest.elf" >"$o/m7.txt" 2>&1 \
    || echo "FAIL m7 digest: status $?"
sh tools/target-qemu.sh mps2-an386 "${TG_TIMEOUT:-600}" "$d/m4f/sim/digest.elf" >"$o/m4f.txt" 2>&1 \
    || echo "FAIL m4f digest: status $?"
exec "${PYTHON:-python3}" tools/target-digest.py "$o/host.txt" "$o/m7.txt" "$o/m4f.txt"
