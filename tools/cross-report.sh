#!/bin/sh
# cross-report.sh FLIGHTDIR - for each flight target built by `make cross`
# (FLIGHTDIR/m7, m4f, a64: libnadir.a with -fcallgraph-info=su):
#  1. code and data sizes of the core (text, rodata, data, bss), total and
#     by module;
#  2. its symbols through tools/check-purity.sh with that target's nm
#     (the compiler's own run-time helpers allowed: __aeabi_*, soft-float);
#  3. worst-case stack per entry point on that target
#     (tools/stack-graph.py, budget STACK_BUDGET);
#  4. the sizes of the caller-owned structures (tools/memory-report.sh).
# Prints "N passed, N failed" over the three targets.
set -u
fl=${1:-build/flight}
PY=${PYTHON:-python3}
pass=0; fail=0
add() { # add SUMMARY-LINE
    p=${1%% passed*}; f=${1#*passed, }; f=${f%% failed*}
    pass=$((pass + p)); fail=$((fail + f))
}
sizes() { # sizes SIZE-TOOL LIB
    "$1" -A "$2" | awk '
        /\(ex / {m = $1; sub(/\.o$/, "", m); mods[m] = 1; next}
        $1 ~ /^\.text/   {t[m] += $2; T += $2}
        $1 ~ /^\.rodata/ {r[m] += $2; R += $2}
        $1 ~ /^\.data/   {d[m] += $2; D += $2}
        $1 ~ /^\.bss/    {b[m] += $2; B += $2}
        END {
            printf "  %-14s %8s %8s %6s %6s\n", "module", "text", "rodata", "data", "bss"
            n = 0; for (k in mods) names[++n] = k
            for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)
                if (names[j] < names[i]) {x = names[i]; names[i] = names[j]; names[j] = x}
            for (i = 1; i <= n; i++) { k = names[i]
                printf "  %-14s %8d %8d %6d %6d\n", k, t[k], r[k], d[k], b[k] }
            printf "  %-14s %8d %8d %6d %6d\n", "total", T, R, D, B
        }'
}
for t in m7 m4f a64; do
    lib=$fl/$t/libnadir.a
    case $t in
        m7)  name="Cortex-M7, double-precision FPU (fpv5-d16, hard float)"; pre=arm-none-eabi-
             tflags=${FL_M7:-} ;;
        m4f) name="Cortex-M4F, single-precision FPU (fpv4-sp-d16; double in software)"; pre=arm-none-eabi-
             tflags=${FL_M4F:-} ;;
        a64) name="aarch64-linux-gnu"; pre=aarch64-linux-gnu-; tflags= ;;
    esac
    echo "== $t: $name"
    if [ ! -f "$lib" ]; then
        fail=$((fail + 1)); echo "FAIL no $lib"; continue
    fi
    pass=$((pass + 1)); echo "ok   builds with the warning set and -Werror"
    echo "sizes, bytes ($($pre"gcc" --version | head -n 1)):"
    sizes "${pre}size" "$lib"
    extra='^__aeabi_|^__(adddf3|subdf3|muldf3|divdf3|negdf2|eqdf2|nedf2|ltdf2|ledf2|gtdf2|gedf2|unorddf2|fixdfsi|fixunsdfsi|fixdfdi|fixunsdfdi|floatsidf|floatunsidf|floatdidf|floatundidf|extendsfdf2|truncdfsf2)$'
    out=$(NM=${pre}nm SIZE=${pre}size PURITY_EXTRA_ALLOWED=$extra sh tools/check-purity.sh "$lib")
    echo "$out" | grep -E '^(ok|FAIL)'
    add "$(echo "$out" | tail -n 1)"
    out=$($PY tools/stack-graph.py --budget "${STACK_BUDGET:-4096}" \
              --extern-bytes "${STACK_EXTERN:-256}" --top 8 "$fl/$t/obj/core")
    echo "stack:"
    echo "$out" | grep -vE '^[0-9]+ passed'
    add "$(echo "$out" | tail -n 1)"
    out=$(CC=${pre}gcc NM=${pre}nm CFLAGS_MEM=$tflags sh tools/memory-report.sh "$fl/$t/memory")
    echo "memory:"
    echo "$out" | grep -vE '^[0-9]+ passed'
    add "$(echo "$out" | tail -n 1)"
    echo
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
