/*
 * Linker script for the Arm MPS3 FPGA image AN547 (Cortex-M55 with
 * TrustZone, SSE-300 subsystem), as QEMU's `-M mps3-an547` models it
 * (hw/arm/mps2-tz.c).  The CPU resets into the Secure state, and the
 * implementation-defined attribution unit makes every address with bit 28
 * set Secure, so this image lives in the Secure aliases of the tightly
 * coupled memories:
 *   0x10000000  512 KiB  ITCM - code; the vector table at its start, which
 *                               the CPU also sees at 0x00000000 (Non-secure
 *                               alias)
 *   0x30000000  512 KiB  DTCM - data, bss, stack (Non-secure alias
 *                               0x20000000)
 * Executing Secure code from a Non-secure alias would raise a SecureFault.
 * The images need well under 128 KiB of each.
 */
ENTRY(Reset_Handler)

MEMORY
{
    CODE (rx)  : ORIGIN = 0x10000000, LENGTH = 512K
    RAM  (rwx) : ORIGIN = 0x30000000, LENGTH = 512K
}

INCLUDE mps2_sections.ld
