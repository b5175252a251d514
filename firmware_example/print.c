/* Tiny output formatters: hex bit patterns and integers, no printf. */
#include <string.h>

#include "platform.h"

static void put_hex_digits(uint64_t v, int digits)
{
    static const char hex[] = "0123456789abcdef";
    int i;
    plat_putc('0');
    plat_putc('x');
    for (i = digits - 1; i >= 0; --i) {
        plat_putc(hex[(v >> (4 * i)) & 0xfu]);
    }
}

void print_hex32(uint32_t v) { put_hex_digits(v, 8); }
void print_hex64(uint64_t v) { put_hex_digits(v, 16); }

void print_uint(uint32_t v)
{
    char buf[11];
    int n = 0;
    do {
        buf[n++] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v != 0u);
    while (n > 0) {
        plat_putc(buf[--n]);
    }
}

void print_int(int32_t v)
{
    if (v < 0) {
        plat_putc('-');
        print_uint(0u - (uint32_t)v);
    } else {
        print_uint((uint32_t)v);
    }
}

/* For human-readable logs only (rounds to 1e-3); the checks use bits. */
void print_fixed3(float v)
{
    uint32_t milli;
    if (!(v == v)) {
        plat_puts("nan");
        return;
    }
    if (v < 0.0f) {
        plat_putc('-');
        v = -v;
    }
    if (!(v < 2.0e6f)) {
        plat_puts("big");
        return;
    }
    milli = (uint32_t)(v * 1000.0f + 0.5f);
    print_uint(milli / 1000u);
    plat_putc('.');
    plat_putc((char)('0' + milli / 100u % 10u));
    plat_putc((char)('0' + milli / 10u % 10u));
    plat_putc((char)('0' + milli % 10u));
}

/* Bit casts by memcpy: the defined way in C99 (compiles to one move). */
uint32_t f32_bits(float v) { uint32_t b; memcpy(&b, &v, 4); return b; }
uint64_t f64_bits(double v) { uint64_t b; memcpy(&b, &v, 8); return b; }
float f32_from_bits(uint32_t b) { float v; memcpy(&v, &b, 4); return v; }
double f64_from_bits(uint64_t b) { double v; memcpy(&v, &b, 8); return v; }
