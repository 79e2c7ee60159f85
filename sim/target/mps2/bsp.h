/*
 * bsp.h - board support of the ARM MPS2 boards as QEMU emulates them
 * (mps2-an500: Cortex-M7 with the FPv5-D16 double-precision FPU;
 * mps2-an386: Cortex-M4 with the FPv4-SP single-precision FPU, where
 * double runs in software).  No vendor code: the registers used are the
 * architectural ones of ARMv7-M (System Control Block, SysTick, CPACR).
 *
 * What start-up (startup.c) does before main: the FPU on (CPACR), .data
 * copied from its image in the code memory, .bss zeroed, the stack below
 * the current frame painted with NADIR_BSP_PAINT, the configurable faults
 * (memory management, bus, usage, divide by zero) enabled so that each
 * reaches its own handler, newlib's semihosting handles opened and the
 * constructors run.  main's return value leaves QEMU as its exit status
 * (semihosting SYS_EXIT_EXTENDED).  A fault prints the stacked registers
 * (r0-r3, r12, lr, pc, xpsr) and CFSR, HFSR, MMFAR, BFAR and ends the run
 * with status 128 + the exception number.
 *
 * The clock: SysTick counts the processor clock (25 MHz on these images);
 * under `qemu-system-arm -icount shift=0` the virtual clock advances 1 ns
 * per instruction, so one tick is NADIR_BSP_INSN_PER_TICK instructions and
 * every count is deterministic.
 */
#ifndef NADIR_SIM_TARGET_BSP_H
#define NADIR_SIM_TARGET_BSP_H

#include <stddef.h>
#include <stdint.h>

/** Processor clock of the emulated boards, Hz (SysTick's source). */
#define NADIR_BSP_CPU_HZ 25000000u
/** Instructions per SysTick tick under -icount shift=0 (1 ns each). */
#define NADIR_BSP_INSN_PER_TICK 40u
/** The word painted over the unused stack at reset. */
#define NADIR_BSP_PAINT 0xA5C3A5C3u

/*
 * Starts SysTick from the processor clock with a period of reload_ticks
 * (1 .. 2^24 ticks); its interrupt counts the periods.  Returns 0, or -1
 * (nothing changed) when reload_ticks is out of range.
 */
int nadir_bsp_clock_start(uint32_t reload_ticks);

/** Ticks since nadir_bsp_clock_start, monotonic, 64 bits. */
uint64_t nadir_bsp_ticks(void);

/** SysTick periods elapsed since nadir_bsp_clock_start. */
uint32_t nadir_bsp_periods(void);

/** Sleeps (WFI) until the SysTick period count exceeds `period`. */
void nadir_bsp_wait_period(uint32_t period);

/** Bytes of the stack ever used: the part of the painted region that no
 *  longer holds NADIR_BSP_PAINT, counted from its low end. */
size_t nadir_bsp_stack_used(void);

/** Paints the stack again below the caller's frame (64 bytes under the
 *  stack pointer) and returns the bytes in use above that point: the
 *  depth of what is called after it is nadir_bsp_stack_used() minus it. */
size_t nadir_bsp_stack_repaint(void);

/** Size of the stack region, bytes (linker script STACK_SIZE). */
size_t nadir_bsp_stack_size(void);

/** Name of the processor, from CPUID ("cortex-m7", "cortex-m4", "?"). */
const char *nadir_bsp_cpu(void);

/** Ends the run with `code` as QEMU's exit status (semihosting). */
__attribute__((noreturn)) void nadir_bsp_exit(int code);

#endif /* NADIR_SIM_TARGET_BSP_H */
