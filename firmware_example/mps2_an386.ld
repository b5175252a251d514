/*
 * Linker script for the Arm MPS2 FPGA image AN386 (Cortex-M4F), as QEMU's
 * `-M mps2-an386` models it (hw/arm/mps2.c):
 *   0x00000000  4 MiB  ZBT SSRAM1   - code; the CPU fetches the initial SP
 *                                     and reset vector from 0x0 (VTOR = 0)
 *   0x20000000  4 MiB  ZBT SSRAM2/3 - data, bss, stack
 * (Also present but unused here: 16 KiB block RAM at 0x01000000, 16 MiB
 * PSRAM at 0x21000000.)  On the real board SSRAM1 is loaded by the MCC
 * from SD card; QEMU's -kernel loads the ELF's load addresses directly.
 */
ENTRY(Reset_Handler)

MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* A flight controller would set these to what it budgets; the bench checks
 * the real depth against 256 bytes for the core. */
STACK_SIZE = 16K;

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))          /* must be first: at address 0 */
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
