/*
 * startup.c - reset, vector table, faults, SysTick and semihosting exit of
 * the MPS2 boards (bsp.h).  Registers: ARMv7-M Architecture Reference
 * Manual (ARM DDI 0403E), B3.2 (System Control Block: CPUID 0xE000ED00,
 * CCR 0xE000ED14, SHCSR 0xE000ED24, CFSR 0xE000ED28, HFSR 0xE000ED2C,
 * MMFAR 0xE000ED34, BFAR 0xE000ED38, CPACR 0xE000ED88) and B3.3 (SysTick
 * 0xE000E010..); semihosting: ARM "Semihosting for AArch32 and AArch64",
 * version 2 (SYS_WRITE0 0x04, SYS_EXIT_EXTENDED 0x20); MPU: B3.5 (PMSAv7,
 * MPU_TYPE 0xE000ED90 .. MPU_RASR 0xE000EDA0).
 */
#include "bsp.h"

#include <stdio.h>
#include <stdlib.h>

#define REG(a) (*(volatile uint32_t *)(uintptr_t)(a))
#define SCB_CPUID 0xE000ED00u
#define SCB_ICSR 0xE000ED04u
#define SCB_CCR 0xE000ED14u
#define SCB_SHPR3 0xE000ED20u
#define SCB_SHCSR 0xE000ED24u
#define SCB_CFSR 0xE000ED28u
#define SCB_HFSR 0xE000ED2Cu
#define SCB_MMFAR 0xE000ED34u
#define SCB_BFAR 0xE000ED38u
#define SCB_CPACR 0xE000ED88u
#define MPU_TYPE 0xE000ED90u
#define MPU_CTRL 0xE000ED94u
#define MPU_RNR 0xE000ED98u
#define MPU_RBAR 0xE000ED9Cu
#define MPU_RASR 0xE000EDA0u
#define SYST_CSR 0xE000E010u
#define SYST_RVR 0xE000E014u
#define SYST_CVR 0xE000E018u

extern uint32_t __data_start__[], __data_end__[], __data_load__[];
extern uint32_t __bss_start__[], __bss_end__[];
extern uint32_t __stack_limit__[], __stack_top__[], __stack_guard__[];
extern uint32_t __fault_stack_top__[];

int main(void);
void initialise_monitor_handles(void);
void __libc_init_array(void);
void nadir_bsp_reset(void);
void nadir_bsp_fault(const uint32_t *frame, uint32_t ipsr);
void nadir_bsp_fault_entry(void);
void nadir_bsp_systick(void);
void _init(void);
void _fini(void);

/* newlib's __libc_init_array calls _init (crti.o's, left out with the
 * start files): nothing to do here */
void _init(void) {}
void _fini(void) {}

/* ---- semihosting (bkpt 0xAB, operation in r0, argument in r1) ---- */
static uint32_t semihost(uint32_t op, const void *arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static void put(const char *s)
{
    (void)semihost(0x04u, s);
}

static void put_hex(const char *name, uint32_t v)
{
    char b[11];
    int i;
    b[0] = '=';
    for (i = 0; i < 8; i++) {
        b[1 + i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 0xFu];
    }
    b[9] = ' ';
    b[10] = '\0';
    put(name);
    put(b);
}

__attribute__((noreturn)) void nadir_bsp_exit(int code)
{
    uint32_t blk[2];
    blk[0] = 0x20026u;              /* ADP_Stopped_ApplicationExit */
    blk[1] = (uint32_t)code;
    for (;;) {                      /* SYS_EXIT_EXTENDED does not return */
        (void)semihost(0x20u, blk);
    }
}

/* newlib's exit() ends in _exit: through the same call */
void _exit(int code);
void _exit(int code)
{
    nadir_bsp_exit(code);
}

/* ---- faults ------------------------------------------------------ */
/* The frame the processor stacked (MSP or PSP per EXC_RETURN bit 2); the
 * report runs on a stack of its own, so that it works after an overflow. */
__attribute__((naked)) void nadir_bsp_fault_entry(void)
{
    __asm__ volatile(
        "tst lr, #4\n"
        "ite eq\n"
        "mrseq r0, msp\n"
        "mrsne r0, psp\n"
        "mrs r1, ipsr\n"
        "ldr r2, =__fault_stack_top__\n"
        "mov sp, r2\n"
        "b nadir_bsp_fault\n");
}

void nadir_bsp_fault(const uint32_t *frame, uint32_t ipsr)
{
    static const char *const names[] = {"?", "?", "NMI", "HardFault", "MemManage",
                                        "BusFault", "UsageFault"};
    uint32_t n = ipsr & 0x1FFu;
    put("\nFAULT ");
    put(n < 7u ? names[n] : "unexpected exception");
    put_hex(" ipsr", n);
    put("\n");
    /* a frame outside the stack (an overflow went through the guard) is
     * not read: only the fault status says what happened */
    if ((uintptr_t)frame < (uintptr_t)__stack_limit__
        || (uintptr_t)frame > (uintptr_t)__stack_top__ - 32u) {
        put("stack overflow: the stack pointer is below the stack\n");
        put_hex("CFSR", REG(SCB_CFSR));
        put_hex("HFSR", REG(SCB_HFSR));
        put_hex("MMFAR", REG(SCB_MMFAR));
        put_hex("BFAR", REG(SCB_BFAR));
        put("\n");
        nadir_bsp_exit((int)(128u + n));
    }
    put_hex("r0", frame[0]);
    put_hex("r1", frame[1]);
    put_hex("r2", frame[2]);
    put_hex("r3", frame[3]);
    put_hex("r12", frame[4]);
    put("\n");
    put_hex("lr", frame[5]);
    put_hex("pc", frame[6]);
    put_hex("xpsr", frame[7]);
    put("\n");
    put_hex("CFSR", REG(SCB_CFSR));
    put_hex("HFSR", REG(SCB_HFSR));
    put_hex("MMFAR", REG(SCB_MMFAR));
    put_hex("BFAR", REG(SCB_BFAR));
    put("\n");
    nadir_bsp_exit((int)(128u + n));
}

/* ---- SysTick ------------------------------------------------------ */
static volatile uint32_t g_periods;   /* written by the SysTick handler only */
static uint32_t g_reload;

void nadir_bsp_systick(void)
{
    g_periods++;
}

int nadir_bsp_clock_start(uint32_t reload_ticks)
{
    if (reload_ticks < 1u || reload_ticks > (1u << 24)) {
        return -1;
    }
    REG(SYST_CSR) = 0u;
    g_reload = reload_ticks;
    g_periods = 0u;
    REG(SYST_RVR) = reload_ticks - 1u;
    REG(SYST_CVR) = 0u;
    REG(SYST_CSR) = 7u;               /* processor clock, interrupt, enable */
    while (REG(SYST_CVR) == 0u) {     /* bound: one tick, until VAL loads */
    }
    g_periods = 0u;
    return 0;
}

uint64_t nadir_bsp_ticks(void)
{
    uint32_t p0, p1, v;
    do {                              /* the period count read around VAL */
        p0 = g_periods;
        v = REG(SYST_CVR);
        p1 = g_periods;
    } while (p0 != p1);
    /* VAL counts reload-1 .. 0; the period ends (and the interrupt
     * pends) when it reaches 0, and it reloads on the next tick.  A wrap
     * whose interrupt is still pending has not been counted yet. */
    if ((REG(SCB_ICSR) & (1u << 26)) != 0u && (v == 0u || v > g_reload / 2u)) {
        p0++;
    }
    return (uint64_t)p0 * g_reload + (uint64_t)(v == 0u ? 0u : g_reload - v);
}

uint32_t nadir_bsp_periods(void)
{
    return g_periods;
}

void nadir_bsp_wait_period(uint32_t period)
{
    while (g_periods <= period) {     /* bound: the next SysTick interrupt */
        __asm__ volatile("wfi");
    }
}

/* ---- stack -------------------------------------------------------- */
/* The linker's symbols are addresses of different objects to C: the
 * regions between them are walked as integers. */
size_t nadir_bsp_stack_used(void)
{
    uintptr_t a = (uintptr_t)__stack_limit__, top = (uintptr_t)__stack_top__;
    while (a < top && REG(a) == NADIR_BSP_PAINT) {   /* bound: the stack */
        a += 4u;
    }
    return (size_t)(top - a);
}

size_t nadir_bsp_stack_repaint(void)
{
    uintptr_t a;
    uint32_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (a = (uintptr_t)__stack_limit__; a < sp - 64u; a += 4u) {
        REG(a) = NADIR_BSP_PAINT;
    }
    return (size_t)((uintptr_t)__stack_top__ - sp);
}

size_t nadir_bsp_stack_size(void)
{
    return (size_t)((uintptr_t)__stack_top__ - (uintptr_t)__stack_limit__);
}

const char *nadir_bsp_cpu(void)
{
    uint32_t part = (REG(SCB_CPUID) >> 4) & 0xFFFu;
    return part == 0xC27u ? "cortex-m7" : part == 0xC24u ? "cortex-m4" : "?";
}

/* ---- reset -------------------------------------------------------- */
void nadir_bsp_reset(void)
{
    uintptr_t d = (uintptr_t)__data_start__, s = (uintptr_t)__data_load__, a;
    uint32_t sp;

    REG(SCB_CPACR) |= 0xFu << 20;     /* CP10, CP11: full access */
    __asm__ volatile("dsb\n isb" ::: "memory");
    for (; d < (uintptr_t)__data_end__; d += 4u, s += 4u) {  /* bound: .data */
        REG(d) = REG(s);
    }
    for (a = (uintptr_t)__bss_start__; a < (uintptr_t)__bss_end__; a += 4u) {
        REG(a) = 0u;
    }
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (a = (uintptr_t)__stack_limit__; a < sp - 64u; a += 4u) {
        REG(a) = NADIR_BSP_PAINT;
    }
    /* the stack guard: region 0, 256 bytes, no access, never executed;
     * the default memory map elsewhere (PRIVDEFENA) */
    if (((REG(MPU_TYPE) >> 8) & 0xFFu) != 0u) {
        REG(MPU_RNR) = 0u;
        REG(MPU_RBAR) = (uint32_t)(uintptr_t)__stack_guard__;
        REG(MPU_RASR) = (1u << 28) | (7u << 1) | 1u;    /* XN, 2^8 bytes, on */
        REG(MPU_CTRL) = (1u << 2) | 1u;
    }
    /* the configurable faults to their own handlers; divide by zero traps */
    REG(SCB_SHCSR) |= (1u << 16) | (1u << 17) | (1u << 18);
    REG(SCB_CCR) |= 1u << 4;
    REG(SCB_SHPR3) &= 0x00FFFFFFu;    /* SysTick at the highest priority */
    __asm__ volatile("dsb\n isb" ::: "memory");
    initialise_monitor_handles();
    __libc_init_array();
    exit(main());
}

/* ---- vector table (ARMv7-M B1.5.3): SP, reset, 14 system, 32 IRQs --
 * every exception but reset and SysTick is unexpected here: it reports as
 * a fault does */
typedef void (*vector_t)(void);
__attribute__((section(".vectors"), used))
static const vector_t g_vectors[16 + 32] = {
    (vector_t)(uintptr_t)__stack_top__,
    nadir_bsp_reset,
    nadir_bsp_fault_entry,           /* NMI */
    nadir_bsp_fault_entry,           /* HardFault */
    nadir_bsp_fault_entry,           /* MemManage */
    nadir_bsp_fault_entry,           /* BusFault */
    nadir_bsp_fault_entry,           /* UsageFault */
    0, 0, 0, 0,
    nadir_bsp_fault_entry,           /* SVCall */
    nadir_bsp_fault_entry,           /* DebugMonitor */
    0,
    nadir_bsp_fault_entry,           /* PendSV */
    nadir_bsp_systick,               /* SysTick */
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry, nadir_bsp_fault_entry,
    nadir_bsp_fault_entry, nadir_bsp_fault_entry,
};
