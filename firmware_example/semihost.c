/*
 * Minimal ARM semihosting (Arm "Semihosting for AArch32 and AArch64",
 * v2.0): the debugger or QEMU (-semihosting-config enable=on) services a
 * BKPT 0xAB with the operation number in r0 and its parameter in r1.
 * Without a semihosting host attached, BKPT faults: do not ship this.
 */
#include "platform.h"

#define SYS_WRITEC 0x03u          /* r1 -> one character */
#define SYS_WRITE0 0x04u          /* r1 -> NUL-terminated string */
#define SYS_EXIT 0x18u            /* r1 = reason (status lost on A32/T32) */
#define SYS_EXIT_EXTENDED 0x20u   /* r1 -> {reason, subcode} */
#define ADP_Stopped_ApplicationExit 0x20026u

/* arg: a pointer to the parameter block, or (SYS_EXIT) the value itself. */
static uint32_t semihost(uint32_t op, uintptr_t arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register uintptr_t r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void plat_puts(const char *s) { (void)semihost(SYS_WRITE0, (uintptr_t)s); }

void plat_putc(char c) { (void)semihost(SYS_WRITEC, (uintptr_t)&c); }

void plat_exit(int code)
{
    /* SYS_EXIT_EXTENDED carries the exit code (QEMU: exit(subcode)).  A
     * host without it ignores the call; then fall back to SYS_EXIT, whose
     * only outcomes are "application exit" (0) or an error (1). */
    const uint32_t block[2] = {ADP_Stopped_ApplicationExit, (uint32_t)code};
    (void)semihost(SYS_EXIT_EXTENDED, (uintptr_t)block);
    (void)semihost(SYS_EXIT, code == 0 ? ADP_Stopped_ApplicationExit
                                       : 0x20024u /* InternalError */);
    for (;;) {
    }
}
