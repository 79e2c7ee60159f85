/*
 * mps2.ld - memory map of the ARM MPS2 boards as QEMU emulates them
 * (mps2-an500: Cortex-M7; mps2-an386: Cortex-M4): code at 0x00000000 and
 * RAM at 0x20000000, 4 MiB each.  The vector table first, then the code and
 * constants; .data is linked in RAM with its image in the code memory and
 * copied by the start-up code (startup.c), .bss zeroed there.  Above .bss
 * the heap newlib's stdio may take (semihosting buffers), the fault
 * handler's stack, then the stack at the top of RAM: STACK_SIZE bytes,
 * the lowest 256 of them a guard the MPU closes, the rest painted at reset
 * so that the deepest use can be read back (nadir_bsp_stack_used).
 */
MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = DEFINED(STACK_SIZE) ? STACK_SIZE : 0x40000;
HEAP_MIN = 0x8000;

ENTRY(nadir_bsp_reset)

SECTIONS
{
    .vectors : {
        KEEP(*(.vectors))
    } > CODE

    .text : {
        *(.text .text.*)
        KEEP(*(.init))
        KEEP(*(.fini))
        *(.rodata .rodata.*)
        . = ALIGN(8);
    } > CODE

    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
    .ARM.exidx : {
        __exidx_start = .;
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
        __exidx_end = .;
    } > CODE
    .eh_frame : { KEEP(*(.eh_frame)) } > CODE

    .preinit_array : {
        PROVIDE_HIDDEN(__preinit_array_start = .);
        KEEP(*(.preinit_array))
        PROVIDE_HIDDEN(__preinit_array_end = .);
    } > CODE
    .init_array : {
        PROVIDE_HIDDEN(__init_array_start = .);
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        PROVIDE_HIDDEN(__init_array_end = .);
    } > CODE
    .fini_array : {
        PROVIDE_HIDDEN(__fini_array_start = .);
        KEEP(*(SORT(.fini_array.*)))
        KEEP(*(.fini_array))
        PROVIDE_HIDDEN(__fini_array_end = .);
    } > CODE

    .data : {
        . = ALIGN(8);
        __data_start__ = .;
        *(.data .data.*)
        . = ALIGN(8);
        __data_end__ = .;
    } > RAM AT > CODE
    __data_load__ = LOADADDR(.data);

    .bss (NOLOAD) : {
        . = ALIGN(8);
        __bss_start__ = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        __bss_end__ = .;
    } > RAM

    .heap (NOLOAD) : {
        . = ALIGN(8);
        end = .;
        __end__ = .;
        . = . + HEAP_MIN;
    } > RAM

    /* the fault handler's own stack: it reports a stack overflow too */
    .fault_stack ORIGIN(RAM) + LENGTH(RAM) - STACK_SIZE - 0x400 (NOLOAD) : {
        __fault_stack_limit__ = .;
        . = . + 0x400;
        __fault_stack_top__ = .;
    } > RAM
    /* the lowest 256 bytes of the stack are a guard: the MPU forbids
     * every access there, so an overflow faults instead of writing on */
    .stack ORIGIN(RAM) + LENGTH(RAM) - STACK_SIZE (NOLOAD) : {
        __stack_guard__ = .;
        . = . + 0x100;
        __stack_limit__ = .;
        . = __stack_guard__ + STACK_SIZE;
        __stack_top__ = .;
    } > RAM
    __heap_end__ = __fault_stack_limit__;

    ASSERT(__end__ + HEAP_MIN <= __fault_stack_limit__, "RAM overflow: .data + .bss + heap + stack")
    ASSERT((__stack_guard__ & 0xFF) == 0, "the stack guard must be 256-byte aligned")

    /DISCARD/ : { *(.note.GNU-stack) }
}
