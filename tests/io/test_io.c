/* test_io.c - the pieces behind summary.txt and trajectory.csv: %.12g
 * without printf, SHA-256, the settled rule, and settings written back as
 * text. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "analysis/settle.h"
#include "io/digest.h"
#include "io/fastfmt.h"
#include "lesson/lesson.h"

static void expect_g12(double x)
{
    char want[64], got[KICK_FMT_G12_MAX];
    snprintf(want, sizeof want, "%.12g", x);
    const size_t n = kick_fmt_g12(x, got);
    if (strcmp(want, got) != 0 || n != strlen(want))
        fail_msg("%.17g: snprintf gives `%s`, kick_fmt_g12 `%s`", x, want, got);
}

/* xorshift64*: the same values every run. */
static uint64_t next(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ULL;
}

static void g12_is_printf_byte_for_byte(void **state)
{
    (void)state;
    const double special[] = {0.0, -0.0, 1.0, -1.0, 0.2, -2.165, 10.0, 1e11, 1e12, 999999999999.5,
                              999999999999.4, 0.1, 1e-4, 9.99999999999e-5, 0.000123456789012345,
                              1e-5, 123456789012.0, 1234567890123.0, 0.5, 2.5, 1e15, 1e-20, 1e20,
                              3.14159265358979, 1.00000000000049, 1.0000000000005,
                              NAN, INFINITY, -INFINITY, 5e-324, 1.7976931348623157e308};
    for (size_t i = 0; i < sizeof special / sizeof special[0]; i++)
        expect_g12(special[i]);
    /* every magnitude kick writes, in random digits; and numbers with few
     * digits (t on the frame clock, lengths like 0.95), where ties live */
    uint64_t s = 0x9e3779b97f4a7c15ULL;
    for (int i = 0; i < 500000; i++) {
        const double u = (double)(next(&s) >> 11) / 9007199254740992.0;
        const int e = (int)(next(&s) % 44) - 22;
        double x = (0.5 + u) * pow(10.0, e);
        if (next(&s) & 1)
            x = -x;
        expect_g12(x);
        expect_g12((double)(int64_t)(next(&s) % 100000000) / 1000.0);
        expect_g12((double)(i % 100000) / 30.0); /* a frame clock */
    }
    /* and the bit patterns next to round decimal numbers */
    for (int k = -12; k <= 12; k++)
        for (int m = 1; m < 1000; m++) {
            const double x = m * pow(10.0, k);
            expect_g12(x);
            expect_g12(nextafter(x, 0.0));
            expect_g12(nextafter(x, INFINITY));
        }
}

static void int_is_printf(void **state)
{
    (void)state;
    const int v[] = {0, 1, -1, 9, 10, 99, 100, 12345, -12345, 2147483647, -2147483647 - 1};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        char want[16], got[16];
        snprintf(want, sizeof want, "%d", v[i]);
        assert_int_equal(kick_fmt_int(v[i], got), strlen(want));
        assert_string_equal(got, want);
    }
}

/* FIPS 180-2's examples. */
static void sha256_matches_the_standard_s_vectors(void **state)
{
    (void)state;
    char hex[KICK_SHA256_HEX];
    kick_sha256_hex("", 0, hex);
    assert_string_equal(hex, "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    kick_sha256_hex("abc", 3, hex);
    assert_string_equal(hex, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    const char *two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    kick_sha256_hex(two, strlen(two), hex);
    assert_string_equal(hex, "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    /* a million `a` */
    char *million = malloc(1000000);
    assert_non_null(million);
    memset(million, 'a', 1000000);
    kick_sha256_hex(million, 1000000, hex);
    assert_string_equal(hex, "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    free(million);
}

/* A trajectory with N strikes whose post-strike phi1 is f(k). */
static void strikes(struct kick_trajectory *tr, size_t n, double (*f)(size_t),
                    enum kick_outcome outcome)
{
    static struct kick_strike s[64];
    memset(s, 0, sizeof s);
    for (size_t k = 0; k < n; k++) {
        s[k].step = (int)k + 1;
        s[k].post.phi1 = f(k);
        s[k].post.dphi1 = -1.0; /* the same every step */
    }
    memset(tr, 0, sizeof *tr);
    tr->strikes = s;
    tr->n_strikes = n;
    tr->outcome = outcome;
}

static double converging(size_t k) { return 0.2 + 0.01 * pow(0.5, (double)k); }
static double dying(size_t k) { return 0.2 - 1e-3 * (double)k; }
static double diverging(size_t k) { return 0.2 + 1e-14 * pow(2.0, (double)k); }
static double steady(size_t k) { return 0.2 + (k % 2 ? 1e-13 : 0.0); }
static double alternating(size_t k) { return k % 2 ? 0.2 : 0.25; }

static void settled_follows_its_rule(void **state)
{
    (void)state;
    struct kick_trajectory tr;
    struct kick_settle st;
    strikes(&tr, 30, converging, KICK_OUTCOME_WALKING);
    kick_settle_assess(&tr, &st);
    /* the last 10 changes: 0.01 * 0.5^k for k = 20..29, all below 1e-4 */
    assert_int_equal(st.settled, 1);
    assert_int_equal(st.changes, KICK_SETTLE_WINDOW);
    assert_float_equal(st.max_change, 0.01 * pow(0.5, 20), 1e-15);
    assert_float_equal(st.last_change, 0.01 * pow(0.5, 29), 1e-15);
    strikes(&tr, 30, dying, KICK_OUTCOME_WALKING); /* 1 mm of angle a step: still changing */
    kick_settle_assess(&tr, &st);
    assert_int_equal(st.settled, 0);
    assert_string_equal(st.why, "still changing");
    assert_float_equal(st.max_change, 1e-3, 1e-12);
    /* tiny but doubling each step, above the noise floor by the end */
    strikes(&tr, 30, diverging, KICK_OUTCOME_WALKING);
    kick_settle_assess(&tr, &st);
    assert_true(st.max_change < KICK_SETTLE_TOLERANCE);
    assert_int_equal(st.settled, 0);
    assert_string_equal(st.why, "changes growing");
    /* noise that goes up and down settles */
    strikes(&tr, 12, steady, KICK_OUTCOME_WALKING);
    kick_settle_assess(&tr, &st);
    assert_int_equal(st.settled, 1);
    /* a period-two gait repeats every other step, not every step */
    strikes(&tr, 30, alternating, KICK_OUTCOME_WALKING);
    kick_settle_assess(&tr, &st);
    assert_int_equal(st.settled, 0);
    /* 10 strikes give 9 changes: too few */
    strikes(&tr, 10, steady, KICK_OUTCOME_WALKING);
    kick_settle_assess(&tr, &st);
    assert_int_equal(st.settled, 0);
    assert_int_equal(st.changes, 9);
    assert_string_equal(st.why, "too few heel strikes");
    /* a fall never settled */
    strikes(&tr, 30, converging, KICK_OUTCOME_FELL);
    kick_settle_assess(&tr, &st);
    assert_int_equal(st.settled, 0);
    assert_string_equal(st.why, "fell");
    strikes(&tr, 0, steady, KICK_OUTCOME_FELL);
    kick_settle_assess(&tr, &st);
    assert_int_equal(st.changes, 0);
    assert_true(isnan(st.max_change));
}

/* Every setting, written as text and read back through the parser, is the
 * value it was: for the defaults and for values off the defaults. */
static void settings_read_back_exactly(void **state)
{
    (void)state;
    struct kick_params p, q;
    kick_params_default(&p);
    p.model.hip_mass = 0.1 + 0.2; /* 0.30000000000000004 */
    p.actuation.phase = -M_PI;
    p.render.pictures = KICK_PIC_WALKER | KICK_PIC_POSTER;
    p.actuation.legs = KICK_LEGS_SWING;
    p.solver.rtol = 1e-9;
    kick_params_default(&q);
    size_t n, settings = 0;
    const struct kick_key_doc *k = kick_key_docs(&n);
    for (size_t i = 0; i < n; i++) {
        char v[256], err[512];
        if (kick_params_format(&p, i, v, sizeof v) != 0)
            continue;
        settings++;
        if (kick_params_set(&q, k[i].section, k[i].key, v, err, sizeof err))
            fail_msg("%s.%s = %s does not read back: %s", k[i].section, k[i].key, v, err);
    }
    assert_true(settings >= 34);
    assert_memory_equal(&p, &q, sizeof p);
    char v[64];
    for (size_t i = 0; i < n; i++) {
        if (kick_params_format(&p, i, v, sizeof v) != 0)
            continue;
        if (!strcmp(k[i].key, "hip_mass"))
            assert_string_equal(v, "0.30000000000000004");
        if (!strcmp(k[i].key, "pictures"))
            assert_string_equal(v, "walker poster");
        if (!strcmp(k[i].key, "max_time"))
            assert_string_equal(v, "600"); /* not 6e+02 */
        if (!strcmp(k[i].key, "legs"))
            assert_string_equal(v, "swing");
    }
    p.render.pictures = 0;
    for (size_t i = 0; i < n; i++)
        if (!strcmp(k[i].key, "pictures")) {
            assert_int_equal(kick_params_format(&p, i, v, sizeof v), 0);
            assert_string_equal(v, "none");
        }
    /* [lesson] and [sweep] keys are not settings of a run */
    assert_int_equal(kick_params_format(&p, 0, v, sizeof v), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(g12_is_printf_byte_for_byte),
        cmocka_unit_test(int_is_printf),
        cmocka_unit_test(sha256_matches_the_standard_s_vectors),
        cmocka_unit_test(settled_follows_its_rule),
        cmocka_unit_test(settings_read_back_exactly),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
