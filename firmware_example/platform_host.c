/*
 * Host stand-in for startup.c + semihost.c: the same three functions on
 * stdio, so main.c / golden.c run unchanged on a PC (gdb, valgrind, ...).
 */
#include <stdio.h>
#include <stdlib.h>

#include "platform.h"

void plat_puts(const char *s) { fputs(s, stdout); }
void plat_putc(char c) { putchar(c); }

void plat_exit(int code)
{
    fflush(stdout);
    exit(code);
}
