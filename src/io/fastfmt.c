/* fastfmt.c - %.12g and %d without printf; see fastfmt.h. */
#include "io/fastfmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define DIGITS 12
#define TIE_MARGIN 1e-6 /* of a unit in the 12th digit: closer to .5 goes to snprintf */

/* 10^k for 0 <= k <= 22: every one exact in a double. */
static const double pow10_table[23] = {
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
};

/* "00" .. "99" */
static const char pairs[201] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/* The six digits of v < 10^6 into d[0..6), leading zeros included. */
static void put6(char *d, uint32_t v)
{
    const uint32_t a = v / 10000, b = v / 100 % 100, c = v % 100;
    memcpy(d, pairs + 2 * a, 2);
    memcpy(d + 2, pairs + 2 * b, 2);
    memcpy(d + 4, pairs + 2 * c, 2);
}

static size_t slow(double x, char *buf)
{
    return (size_t)snprintf(buf, KICK_FMT_G12_MAX, "%.12g", x);
}

size_t kick_fmt_int(int v, char *buf)
{
    char tmp[12];
    size_t n = 0, len = 0;
    unsigned u = v < 0 ? 0u - (unsigned)v : (unsigned)v;
    do {
        tmp[n++] = (char)('0' + u % 10);
        u /= 10;
    } while (u);
    if (v < 0)
        buf[len++] = '-';
    while (n)
        buf[len++] = tmp[--n];
    buf[len] = '\0';
    return len;
}

size_t kick_fmt_g12(double x, char *buf)
{
    const double a = fabs(x);
    /* the fast path covers 1e-11 <= |x| < 1e12 (10^k exact for k <= 22),
     * where every number kick writes lies; the rest goes to snprintf */
    if (!(a >= 1e-11 && a < 1e12))
        return slow(x, buf);
    uint64_t bits;
    memcpy(&bits, &a, sizeof bits);
    const int e2 = (int)(bits >> 52) - 1023; /* a = 1.f 2^e2 (a is normal here) */
    /* floor(e2 log10(2)), within one of floor(log10(a)) (the loop corrects it);
     * 1233 / 4096 ~ log10(2), and the offset keeps the shifted value positive */
    int e = (((e2 + 4096) * 1233) >> 12) - 1233;
    double hi = 0.0, lo = 0.0;
    for (int tries = 0; tries < 3; tries++) {
        const int k = DIGITS - 1 - e;
        if (k < 0 || k > 22)
            return slow(x, buf);
        /* a 10^k = hi + lo exactly: 10^k is exact, fma gives the rounding error */
        hi = a * pow10_table[k];
        lo = fma(a, pow10_table[k], -hi);
        if (hi >= 1e12)
            e++;
        else if (hi < 1e11)
            e--;
        else
            break;
    }
    if (!(hi >= 1e11 && hi < 1e12))
        return slow(x, buf);
    uint64_t m = (uint64_t)hi;
    double frac = (hi - (double)m) + lo; /* hi - m is exact */
    if (frac < 0.0) {
        m--;
        frac += 1.0;
    }
    if (m < 100000000000ULL || fabs(frac - 0.5) < TIE_MARGIN)
        return slow(x, buf); /* at a power of ten, or too close to a tie to round surely */
    if (frac > 0.5)
        m++;
    if (m == 1000000000000ULL) { /* rounded up to the next power of ten */
        m = 100000000000ULL;
        e++;
    }
    /* the digits, then the text in copies of a fixed 16 bytes (the buffer
     * holds KICK_FMT_G12_MAX = 32: what lies past the number's end is
     * overwritten by what comes next or left unused) rather than byte loops */
    char d[32];
    put6(d, (uint32_t)(m / 1000000));
    put6(d + 6, (uint32_t)(m % 1000000));
    memset(d + DIGITS, '0', sizeof d - DIGITS);
    int nd = DIGITS; /* %g drops trailing zeros */
    while (nd > 1 && d[nd - 1] == '0')
        nd--;
    size_t len = 0;
    if (x < 0)
        buf[len++] = '-';
    if (e < -4 || e >= DIGITS) {
        /* d.ddde+XX */
        buf[len++] = d[0];
        if (nd > 1) {
            buf[len++] = '.';
            memcpy(buf + len, d + 1, 16);
            len += (size_t)nd - 1;
        }
        buf[len++] = 'e';
        buf[len++] = e < 0 ? '-' : '+';
        const int ae = e < 0 ? -e : e;
        if (ae >= 100)
            buf[len++] = (char)('0' + ae / 100);
        buf[len++] = (char)('0' + ae / 10 % 10);
        buf[len++] = (char)('0' + ae % 10);
    } else if (e >= 0) {
        /* the integer part is d[0..e] (its zeros are digits of m), then the
         * fraction if any */
        char *o = buf + len;
        memcpy(o, d, 16);
        if (nd > e + 1) {
            o[e + 1] = '.';
            memcpy(o + e + 2, d + e + 1, 16);
            len += (size_t)nd + 1;
        } else {
            len += (size_t)e + 1;
        }
    } else {
        /* 0.000ddd: -e - 1 zeros after the point (at most 3) */
        char *o = buf + len;
        memcpy(o, "0.000000", sizeof "0.000000"); /* its NUL too: overwritten next */
        memcpy(o + 1 - e, d, 16);
        len += (size_t)(1 - e + nd);
    }
    buf[len] = '\0';
    return len;
}
