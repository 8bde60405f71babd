/* integer.c - whole numbers from text, range-checked; see integer.h. */
#include "lesson/integer.h"

#include <limits.h>
#include <string.h>

enum kick_int_read kick_int_parse_n(const char *s, size_t n, long long lo, long long hi,
                                    long long *out)
{
    size_t i = 0;
    const int negative = n > 0 && s[0] == '-';
    if (n > 0 && (s[0] == '-' || s[0] == '+'))
        i = 1;
    if (i == n)
        return KICK_INT_NOT_WHOLE;
    /* the magnitude, at most |LLONG_MIN|; past it the text is out of any range */
    const unsigned long long cap = (unsigned long long)LLONG_MAX + 1u;
    unsigned long long mag = 0;
    int over = 0;
    for (; i < n; i++) {
        const char c = s[i];
        if (c < '0' || c > '9')
            return KICK_INT_NOT_WHOLE;
        const unsigned d = (unsigned)(c - '0');
        if (over || mag > (cap - d) / 10)
            over = 1; /* the rest must still be digits */
        else
            mag = mag * 10 + d;
    }
    if (over || (!negative && mag == cap))
        return KICK_INT_OUT_OF_RANGE;
    const long long v = !negative ? (long long)mag : mag == cap ? LLONG_MIN : -(long long)mag;
    if (v < lo || v > hi)
        return KICK_INT_OUT_OF_RANGE;
    *out = v;
    return KICK_INT_OK;
}

enum kick_int_read kick_int_parse(const char *s, long long lo, long long hi, long long *out)
{
    return kick_int_parse_n(s, strlen(s), lo, hi, out);
}

enum kick_int_read kick_int_parse_int(const char *s, int lo, int hi, int *out)
{
    long long v;
    const enum kick_int_read r = kick_int_parse(s, lo, hi, &v);
    if (r == KICK_INT_OK)
        *out = (int)v;
    return r;
}
