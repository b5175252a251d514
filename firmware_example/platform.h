/*
 * The three things the example programs need from the platform: write a
 * string, write a character, stop with an exit code.
 *
 * Target (QEMU mps2-an386): semihost.c, ARM semihosting (BKPT 0xAB).
 * Host (a PC, for stepping through with a debugger): platform_host.c, stdio.
 */
#ifndef PLATFORM_H
#define PLATFORM_H

#include <stdint.h>

void plat_puts(const char *s); /* no newline appended */
void plat_putc(char c);
/* Never returns; the process (QEMU) exit status is `code` (0..255). */
void plat_exit(int code) __attribute__((noreturn));

/* Tiny formatters on top of plat_putc (no printf: newlib-nano's has no %a
 * and is big).  print.c. */
void print_hex32(uint32_t v);   /* 0x + 8 hex digits */
void print_hex64(uint64_t v);   /* 0x + 16 hex digits */
void print_uint(uint32_t v);    /* decimal */
void print_int(int32_t v);      /* decimal, with '-' */
void print_fixed3(float v);     /* decimal with 3 fraction digits, |v|<2e6 */
uint32_t f32_bits(float v);
uint64_t f64_bits(double v);
float f32_from_bits(uint32_t b);
double f64_from_bits(uint64_t b);

#endif /* PLATFORM_H */
