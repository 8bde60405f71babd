/* test_integer.c - the one reader of whole numbers (lesson/integer.h):
 * digits with an optional sign, the whole text, inside its range; nothing
 * that strtol, atoi or sscanf would have truncated, wrapped or half-read. */
#include <limits.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include "lesson/integer.h"

static enum kick_int_read parse(const char *s, long long lo, long long hi, long long *v)
{
    *v = 12345; /* untouched unless read */
    return kick_int_parse(s, lo, hi, v);
}

static void whole_numbers_in_range_are_read(void **state)
{
    (void)state;
    long long v;
    assert_int_equal(parse("0", 0, 10, &v), KICK_INT_OK);
    assert_int_equal(v, 0);
    assert_int_equal(parse("-0", 0, 10, &v), KICK_INT_OK);
    assert_int_equal(v, 0);
    assert_int_equal(parse("+7", 0, 10, &v), KICK_INT_OK);
    assert_int_equal(v, 7);
    assert_int_equal(parse("0010", 0, 10, &v), KICK_INT_OK);
    assert_int_equal(v, 10);
    assert_int_equal(parse("-3", -5, 5, &v), KICK_INT_OK);
    assert_int_equal(v, -3);
    assert_int_equal(parse("9223372036854775807", LLONG_MIN, LLONG_MAX, &v), KICK_INT_OK);
    assert_true(v == LLONG_MAX);
    assert_int_equal(parse("-9223372036854775808", LLONG_MIN, LLONG_MAX, &v), KICK_INT_OK);
    assert_true(v == LLONG_MIN);
}

/* What strtol truncated (20 nines to LONG_MAX, then (int) to -1), sscanf's
 * %d made undefined (4294967297 read as 1) and atoi half-read ("1abc"). */
static void overflow_and_junk_are_refused_not_wrapped(void **state)
{
    (void)state;
    long long v;
    const char *out[] = {"99999999999999999999", "9223372036854775808",
                         "-9223372036854775809", "4294967297", "11", "-1"};
    for (size_t i = 0; i < sizeof out / sizeof out[0]; i++) {
        const long long hi = i < 2 ? LLONG_MAX : 10;
        const long long lo = i < 3 ? LLONG_MIN : 0;
        if (parse(out[i], lo, hi, &v) != KICK_INT_OUT_OF_RANGE)
            fail_msg("`%s` was not refused as out of range", out[i]);
        assert_int_equal(v, 12345);
    }
    const char *junk[] = {"", "-", "+", "1abc", " 1", "1 ", "0x10", "1e3", "1.0", "--1",
                          "1-", "१"};
    for (size_t i = 0; i < sizeof junk / sizeof junk[0]; i++) {
        if (parse(junk[i], LLONG_MIN, LLONG_MAX, &v) != KICK_INT_NOT_WHOLE)
            fail_msg("`%s` was not refused as not a whole number", junk[i]);
        assert_int_equal(v, 12345);
    }
    /* digits past any range, then junk: not a whole number either */
    assert_int_equal(parse("99999999999999999999x", LLONG_MIN, LLONG_MAX, &v),
                     KICK_INT_NOT_WHOLE);
}

static void a_prefix_and_an_int_are_read_the_same_way(void **state)
{
    (void)state;
    long long v;
    assert_int_equal(kick_int_parse_n("12-of-40", 2, 1, 100, &v), KICK_INT_OK);
    assert_int_equal(v, 12);
    assert_int_equal(kick_int_parse_n("12-of-40", 3, 1, 100, &v), KICK_INT_NOT_WHOLE);
    assert_int_equal(kick_int_parse_n("12", 0, 1, 100, &v), KICK_INT_NOT_WHOLE);
    int i = 5;
    assert_int_equal(kick_int_parse_int("2147483648", INT_MIN, INT_MAX, &i),
                     KICK_INT_OUT_OF_RANGE);
    assert_int_equal(i, 5);
    assert_int_equal(kick_int_parse_int("-2147483648", INT_MIN, INT_MAX, &i), KICK_INT_OK);
    assert_true(i == INT_MIN);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(whole_numbers_in_range_are_read),
        cmocka_unit_test(overflow_and_junk_are_refused_not_wrapped),
        cmocka_unit_test(a_prefix_and_an_int_are_read_the_same_way),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
