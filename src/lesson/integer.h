/* integer.h - the one reader of whole numbers written as text: command-line
 * options (--jobs, --shard K/N), shard files and their folder names, what
 * the page reads back. Decimal digits with an optional sign, nothing else
 * (no spaces, no "1abc", no "0x10", no "1e3"), checked against a range
 * before the number is stored: no text overflows into another number, as
 * strtol's silent truncation, atoi's "1abc" and sscanf's undefined
 * behaviour past INT_MAX did. (A lesson file's numbers, integer keys
 * included, are read by the key table, lesson/keys.c, with its own range
 * checks and messages.) */
#ifndef KICK_LESSON_INTEGER_H
#define KICK_LESSON_INTEGER_H

#include <stddef.h>

enum kick_int_read {
    KICK_INT_OK = 0,            /* *out holds the number */
    KICK_INT_NOT_WHOLE = -1,    /* empty, or not only digits after an optional sign */
    KICK_INT_OUT_OF_RANGE = -2  /* digits, but below lo or above hi (overflow included) */
};

/* Reads the whole of S as a whole number in lo..hi into *out (untouched
 * unless KICK_INT_OK). */
enum kick_int_read kick_int_parse(const char *s, long long lo, long long hi, long long *out);

/* The same for the N bytes at S (S need not end there). */
enum kick_int_read kick_int_parse_n(const char *s, size_t n, long long lo, long long hi,
                                    long long *out);

/* kick_int_parse into an int. */
enum kick_int_read kick_int_parse_int(const char *s, int lo, int hi, int *out);

#endif
