#!/bin/sh
# memory-report.sh OUTDIR - the memory a user of the core provides: the
# size of each caller-owned structure (tools/memory-sizes.c compiled with
# $CC and $CFLAGS_MEM, read back with $NM -S), against the budgets:
#   nadir_state_t  <= MEM_STATE_BUDGET (2048 B): one per propagated object
#   nadir_prop_t   <= MEM_PROP_BUDGET (24576 B): the prepared propagator,
#                     one per propagated object, with its copy of the
#                     gravity model (degree 36) and the orbit integrator's
#                     memory with the copy a step saves to put back
# The core allocates nothing itself and holds no writable global
# (tools/check-purity.sh): this, the stack (tools/stack-graph.py) and the
# read-only tables are all the memory it uses.
# Prints "N passed, N failed".
set -u
out=${1:-build/flight/memory}
CC=${CC:-cc}
NM=${NM:-nm}
state_budget=${MEM_STATE_BUDGET:-2048}
prop_budget=${MEM_PROP_BUDGET:-24576}
mkdir -p "$out"
if ! $CC -std=c99 -Iinclude ${CFLAGS_MEM:-} -c tools/memory-sizes.c -o "$out/sizes.o"; then
    echo "FAIL tools/memory-sizes.c does not compile"
    echo "0 passed, 1 failed"
    exit 1
fi
$NM -S "$out/sizes.o" | awk -v sb="$state_budget" -v pb="$prop_budget" '
    $4 ~ /^nadir_size_/ {
        name = $4; sub(/^nadir_size_/, "", name)
        # awk has no portable hex input: convert by hand
        h = tolower($2); v = 0
        for (i = 1; i <= length(h); i++) v = v * 16 + index("0123456789abcdef", substr(h, i, 1)) - 1
        size[name] = v
        order[++n] = name
    }
    END {
        for (i = 1; i <= n; i++) printf "  %-16s %7d B\n", order[i], size[order[i]]
        pass = 0; fail = 0
        if (!("state" in size) || !("prop" in size)) { print "FAIL sizes not found"; fail++ }
        else {
            if (size["state"] <= sb) { pass++; printf "ok   nadir_state_t %d B <= %d B\n", size["state"], sb }
            else { fail++; printf "FAIL nadir_state_t %d B > budget %d B\n", size["state"], sb }
            if (size["prop"] <= pb) { pass++; printf "ok   nadir_prop_t %d B <= %d B\n", size["prop"], pb }
            else { fail++; printf "FAIL nadir_prop_t %d B > budget %d B\n", size["prop"], pb }
        }
        printf "%d passed, %d failed\n", pass, fail
        exit fail > 0
    }'
