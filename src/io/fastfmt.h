/* fastfmt.h - printf's %.12g and %d, byte for byte, without printf.
 *
 * trajectory.csv has 13 numbers a row and hundreds of thousands of rows;
 * glibc's printf spends ~400 ns on one %.12g (it converts exactly, with
 * big numbers). Here the 12 significant digits come from one product with
 * an exact power of ten, kept exactly as the sum of two doubles (fma gives
 * the rounding error), so the rounding to 12 digits is decided on the exact
 * value; a value whose 13th digit is too close to a tie to be sure of (or
 * that is not finite, or zero, or outside 1e-11..1e12) goes to snprintf.
 * So the text is always exactly what snprintf("%.12g") writes; tests/io
 * checks it against snprintf on millions of values.
 */
#ifndef KICK_FASTFMT_H
#define KICK_FASTFMT_H

#include <stddef.h>

#define KICK_FMT_G12_MAX 32 /* bytes kick_fmt_g12 may write, with the NUL */

/* Writes X as "%.12g" into buf (at least KICK_FMT_G12_MAX bytes), NUL-
 * terminated; returns the length. */
size_t kick_fmt_g12(double x, char *buf);

/* Writes V as "%d" into buf (at least 12 bytes); returns the length. */
size_t kick_fmt_int(int v, char *buf);

#endif
