/*
 * Linker script for the Arm MPS2 FPGA image AN505 (Cortex-M33 with
 * TrustZone, SSE-200 subsystem), as QEMU's `-M mps2-an505` models it
 * (hw/arm/mps2-tz.c).  The CPU resets into the Secure state with its
 * Secure vector table at 0x10000000 (the board's INITSVTOR0), and the
 * implementation-defined attribution unit makes every address with bit 28
 * set Secure, so this image lives in the Secure aliases of the RAMs:
 *   0x10000000  4 MiB  ZBT SSRAM1      - code and the vector table
 *                                        (Non-secure alias 0x00000000)
 *   0x38000000  4 MiB  ZBT SSRAM2 + 3  - data, bss, stack
 *                                        (Non-secure alias 0x28000000)
 * Executing Secure code from a Non-secure alias would raise a SecureFault,
 * which is why mps2_an386.ld's addresses do not work here.  The memory
 * protection controllers reset with every block Secure.
 */
ENTRY(Reset_Handler)

MEMORY
{
    CODE (rx)  : ORIGIN = 0x10000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x38000000, LENGTH = 4M
}

INCLUDE mps2_sections.ld
