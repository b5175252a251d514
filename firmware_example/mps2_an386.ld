/*
 * Linker script for the Arm MPS2 FPGA image AN386 (Cortex-M4F), as QEMU's
 * `-M mps2-an386` models it (hw/arm/mps2.c):
 *   0x00000000  4 MiB  ZBT SSRAM1   - code; the CPU fetches the initial SP
 *                                     and reset vector from 0x0 (VTOR = 0)
 *   0x20000000  4 MiB  ZBT SSRAM2/3 - data, bss, stack
 * (Also present but unused here: 16 KiB block RAM at 0x01000000, 16 MiB
 * PSRAM at 0x21000000.)  On the real board SSRAM1 is loaded by the MCC
 * from SD card; QEMU's -kernel loads the ELF's load addresses directly.
 * QEMU gives AN385 (Cortex-M3) and AN500 (Cortex-M7) the same map, so
 * their cross files (cross/cortex-m3.ini, cross/cortex-m7.ini) use this
 * script too.
 */
ENTRY(Reset_Handler)

MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

INCLUDE mps2_sections.ld
