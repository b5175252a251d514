/*
 * Reset and vector table for a Cortex-M4F (QEMU mps2-an386); the same for
 * the other boards of the target matrix (M3 on mps2-an385, M7 on
 * mps2-an500, M33 on mps2-an505 and M55 on mps3-an547 in their Secure
 * state).
 *
 * On reset the CPU loads SP from word 0 of the vector table and jumps to
 * word 1 (Reset_Handler).  Reset_Handler then, in this order:
 *   1. enables the FPU (CPACR CP10/CP11 = full access): the core and
 *      main.c are built with -mfloat-abi=hard, so any float instruction
 *      before this point would fault (UsageFault -> HardFault -> lockup);
 *   2. copies .data from its load address in code memory to RAM;
 *   3. zeroes .bss;
 *   4. calls main() and passes its return value to plat_exit(), which ends
 *      the QEMU process with that exit status (semihosting).
 */
#include <stdint.h>

#include "platform.h"

extern int main(void);

/* Symbols from mps2_an386.ld. */
extern uint32_t __data_start[], __data_end[], __data_load[];
extern uint32_t __bss_start[], __bss_end[];
extern uint32_t __stack_top[];

#define CPACR (*(volatile uint32_t *)0xE000ED88u)

void Reset_Handler(void);
void Fault_Handler(void);
/* The three handlers an RTOS port provides (firmware_example/rtos/: the
 * FreeRTOS ARM_CM4F port's, renamed to these in its FreeRTOSConfig.h);
 * where none does, they are Unhandled_Exception: the fault handler. */
void Unhandled_Exception(void);
void SVC_Handler(void) __attribute__((weak, alias("Unhandled_Exception")));
void PendSV_Handler(void) __attribute__((weak, alias("Unhandled_Exception")));
void SysTick_Handler(void) __attribute__((weak, alias("Unhandled_Exception")));

/* Plain word loops; the attribute keeps gcc from turning them into
 * memcpy/memset calls (harmless here, but startup should not need libc). */
__attribute__((noreturn, optimize("no-tree-loop-distribute-patterns")))
void Reset_Handler(void)
{
    uint32_t *dst;
    const uint32_t *src;

#if defined(__ARM_FP) /* no FPU (Cortex-M3, soft-float): nothing to enable */
    CPACR |= 0xFu << 20; /* CP10, CP11: full access */
    __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif

    for (src = __data_load, dst = __data_start; dst < __data_end;) {
        *dst++ = *src++;
    }
    for (dst = __bss_start; dst < __bss_end;) {
        *dst++ = 0u;
    }
    plat_exit(main());
}

/* Any fault or unexpected interrupt: say so and stop with status 99. */
__attribute__((noreturn)) void Fault_Handler(void)
{
    plat_puts("FAULT: unexpected exception\n");
    plat_exit(99);
}

void Unhandled_Exception(void)
{
    Fault_Handler();
}

/* The 16 Cortex-M system vectors; no device interrupts are enabled, so
 * the external vectors are left out. */
__attribute__((section(".vectors"), used))
static void (*const vector_table[16])(void) = {
    (void (*)(void))(uintptr_t)__stack_top, /* 0: initial SP */
    Reset_Handler,                          /* 1: reset */
    Fault_Handler,                          /* 2: NMI */
    Fault_Handler,                          /* 3: HardFault */
    Fault_Handler,                          /* 4: MemManage */
    Fault_Handler,                          /* 5: BusFault */
    Fault_Handler,                          /* 6: UsageFault */
    0, 0, 0, 0,                             /* 7-10: reserved */
    SVC_Handler,                            /* 11: SVCall */
    Fault_Handler,                          /* 12: DebugMonitor */
    0,                                      /* 13: reserved */
    PendSV_Handler,                         /* 14: PendSV */
    SysTick_Handler,                        /* 15: SysTick */
};
