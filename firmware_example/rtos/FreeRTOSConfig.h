/*
 * FreeRTOS configuration of the RTOS example (rtos_main.c): Cortex-M4F on
 * QEMU mps2-an386, the kernel's ARM_CM4F port (FPU context saved on the
 * task's stack, lazy stacking on: the port sets FPCCR.ASPEN and LSPEN),
 * SysTick tick, static allocation only (no heap file is linked).
 */
#ifndef FREERTOS_CONFIG_H
#define FREERTOS_CONFIG_H

#include <stdint.h>

/* Scheduler. */
#define configUSE_PREEMPTION 1
#define configUSE_TIME_SLICING 1
#define configUSE_PORT_OPTIMISED_TASK_SELECTION 0
#define configMAX_PRIORITIES 5
#define configMINIMAL_STACK_SIZE 128 /* words: the idle task's stack */
#define configMAX_TASK_NAME_LEN 16
#define configTICK_TYPE_WIDTH_IN_BITS TICK_TYPE_WIDTH_32_BITS
#define configIDLE_SHOULD_YIELD 1
#define configUSE_TASK_NOTIFICATIONS 1
#define configTASK_NOTIFICATION_ARRAY_ENTRIES 1
#define configUSE_MUTEXES 0
#define configUSE_RECURSIVE_MUTEXES 0
#define configUSE_COUNTING_SEMAPHORES 0
#define configQUEUE_REGISTRY_SIZE 0
#define configUSE_QUEUE_SETS 0
#define configUSE_TIMERS 0 /* the preempting task is woken by the tick */
#define configUSE_CO_ROUTINES 0
#define configUSE_NEWLIB_REENTRANT 0
#define configENABLE_BACKWARD_COMPATIBILITY 0

/* Clock: QEMU's mps2-an386 runs the CPU and SysTick at 25 MHz. */
#define configCPU_CLOCK_HZ 25000000u
#define configTICK_RATE_HZ 20000u

/* Memory: static allocation only (every task, stack and queue is a static
 * object of the application); the kernel provides the idle task's. */
#define configSUPPORT_STATIC_ALLOCATION 1
#define configSUPPORT_DYNAMIC_ALLOCATION 0
#define configKERNEL_PROVIDED_STATIC_MEMORY 1

/* Stack checks: method 2 (the last 16 bytes of the stack still hold the
 * fill pattern at every switch), and the high-water mark. */
#define configCHECK_FOR_STACK_OVERFLOW 2
#define INCLUDE_uxTaskGetStackHighWaterMark 1

/* Hooks. */
#define configUSE_IDLE_HOOK 0
#define configUSE_TICK_HOOK 0
#define configUSE_MALLOC_FAILED_HOOK 0
#define configUSE_TRACE_FACILITY 0
#define configGENERATE_RUN_TIME_STATS 0
#define configUSE_STATS_FORMATTING_FUNCTIONS 0

/* API. */
#define INCLUDE_vTaskDelay 1
#define INCLUDE_vTaskSuspend 1 /* portMAX_DELAY blocks without a timeout */
#define INCLUDE_vTaskDelete 0
#define INCLUDE_vTaskPrioritySet 0
#define INCLUDE_uxTaskPriorityGet 0
#define INCLUDE_xTaskGetSchedulerState 0

/* Interrupt priorities (Cortex-M: lower number = more urgent).  The kernel
 * (SysTick, PendSV) at the lowest; no interrupt of this example calls the
 * API.  0xa0 uses only the top three priority bits, which every Cortex-M
 * NVIC implements. */
#define configKERNEL_INTERRUPT_PRIORITY 0xffu
#define configMAX_SYSCALL_INTERRUPT_PRIORITY 0xa0u

/* The port's handlers under the names the vector table of
 * firmware_example/startup.c uses. */
#define vPortSVCHandler SVC_Handler
#define xPortPendSVHandler PendSV_Handler
#define xPortSysTickHandler SysTick_Handler

/* A failed kernel assertion stops the run with its line (rtos_main.c). */
void rtos_assert_failed(const char *file, int line);
#define configASSERT(x)                                                     \
    do {                                                                    \
        if (!(x)) {                                                         \
            rtos_assert_failed(__FILE__, __LINE__);                         \
        }                                                                   \
    } while (0)

#endif /* FREERTOS_CONFIG_H */
