/*
 * selftest.c - the target runner's own promises (tools/target-selftest.sh):
 * one image per way a run can end, chosen at build time.
 *
 *   SELFTEST_pass   checks that hold: "N passed, 0 failed", status 0
 *   SELFTEST_check  one check that fails: status 1
 *   SELFTEST_udf    an undefined instruction: UsageFault, registers, 134
 *   SELFTEST_bus    a load from an address with no memory: BusFault, 133
 *   SELFTEST_div0   an integer division by zero (CCR.DIV_0_TRP): 134
 *   SELFTEST_hang   a loop that never ends: killed by the runner's timeout
 *   SELFTEST_overflow  a frame larger than the stack, written from its top
 *                   down: the MPU's guard below the stack stops it,
 *                   MemManage, 132
 *   SELFTEST_stack  a frame of a known size: the painted-stack reading
 *                   covers it and not much more
 */
#include <stdio.h>
#include <string.h>

#include "bsp.h"
#include "harness.h"

static volatile uint32_t g_sink;

#if defined(SELFTEST_overflow)
static __attribute__((noinline)) void overflow(size_t n)
{
    volatile uint8_t big[300000];
    size_t i;
    for (i = n; i > 0u; i--) {
        big[i - 1u] = (uint8_t)i;
    }
    g_sink = big[0];
}
#endif

#if defined(SELFTEST_stack)
static __attribute__((noinline)) void deep(size_t n)
{
    volatile uint8_t buf[16384];
    size_t i;
    for (i = 0; i < n && i < sizeof buf; i++) {
        buf[i] = (uint8_t)i;
    }
    g_sink = buf[n / 2];
}
#endif

int main(void)
{
    size_t before = nadir_bsp_stack_used();
    printf("selftest on %s, stack used at main %u of %u bytes\n", nadir_bsp_cpu(),
           (unsigned)before, (unsigned)nadir_bsp_stack_size());
    CHECK(before > 0u && before < 1024u);
    CHECK(strcmp(nadir_bsp_cpu(), "?") != 0);
#if defined(SELFTEST_check)
    CHECK(g_sink == 1u);
#elif defined(SELFTEST_udf)
    __asm__ volatile(".inst.n 0xde00");          /* udf #0 */
#elif defined(SELFTEST_bus)
    g_sink = *(volatile uint32_t *)(uintptr_t)0x70000000u;
#elif defined(SELFTEST_div0)
    {
        volatile uint32_t a = 7u, b = 0u;
        g_sink = a / b;
    }
#elif defined(SELFTEST_hang)
    for (;;) {
        g_sink++;
    }
#elif defined(SELFTEST_overflow)
    overflow(300000u);
#elif defined(SELFTEST_stack)
    deep(16384);
    {
        size_t used = nadir_bsp_stack_used();
        printf("stack used after a 16384-byte frame: %u bytes\n", (unsigned)used);
        CHECK(used >= 16384u && used <= 16384u + 1024u);
    }
#endif
    {
        uint64_t t0, t1;
        volatile uint32_t k;
        CHECK_EQ_INT(nadir_bsp_clock_start(0u), -1);
        CHECK_EQ_INT(nadir_bsp_clock_start((1u << 24) + 1u), -1);
        CHECK_EQ_INT(nadir_bsp_clock_start(1u << 24), 0);
        t0 = nadir_bsp_ticks();
        for (k = 0; k < 1000u; k++) {
        }
        t1 = nadir_bsp_ticks();
        printf("1000 loop iterations: %llu ticks\n", (unsigned long long)(t1 - t0));
        CHECK(t1 > t0);
        /* the FPU is on: a double operation gives the exact result */
        CHECK_NEAR((double)(t1 - t0) * 0.5 * 2.0, (double)(t1 - t0), 0.0);
    }
    return HARNESS_DONE();
}
