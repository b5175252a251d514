/*
 * Output sections of every MPS2/MPS3 image: the board's script
 * (mps2_an386.ld, mps2_an505.ld, mps3_an547.ld) defines the CODE and RAM
 * regions and INCLUDEs this file (found through the -L that
 * firmware_example/meson.build passes).  The vector table goes first in
 * CODE, so CODE's origin must be where the board's CPU reads its reset
 * vector table.
 */
/* A flight controller would set these to what it budgets; the bench checks
 * the real depth against 256 bytes for the core. */
STACK_SIZE = 16K;

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))          /* must be first: at CODE origin */
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > CODE

    /* Unwind tables (libgcc may bring some); not used at run time. */
    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE

    .data : ALIGN(4)
    {
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > CODE
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(4)
    {
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM

    /* Stack at the top of RAM (full-descending, 8-byte aligned per AAPCS). */
    .stack (NOLOAD) : ALIGN(8)
    {
        __stack_limit = .;
        . = . + STACK_SIZE;
        . = ALIGN(8);
        __stack_top = .;
    } > RAM

    /* No heap: nothing here provides `end` / `_end` for _sbrk, so a stray
     * malloc() fails to link instead of silently using RAM. */
}
