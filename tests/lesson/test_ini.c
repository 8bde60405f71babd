/* test_ini.c - kick's INI reader, rule by rule (the dialect in ini.h,
 * libinih 55's as Debian builds it): what the handler is given for each
 * kind of line, and which line is reported as the first error. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "ini_text.h"
#include "lesson/ini.h"

/* Every call, as "[section] name=<value>|", into a string. */
struct calls {
    char log[2048];
    int refuse; /* the handler refuses the value "bad" */
};

static int record(void *user, const char *section, const char *name, const char *value)
{
    struct calls *c = user;
    size_t n = strlen(c->log);
    snprintf(c->log + n, sizeof c->log - n, "[%s] %s=<%s>|", section, name, value);
    return !(c->refuse && !strcmp(value, "bad"));
}

/* Reads TEXT; *rc gets the reader's result. */
static const char *read_ini(const char *text, int *rc, int refuse)
{
    static struct calls c;
    memset(&c, 0, sizeof c);
    c.refuse = refuse;
    struct ini_text t = { text };
    *rc = kick_ini_parse(ini_text_line, &t, record, &c);
    return c.log;
}

static void key_and_value_lose_the_space_around_them(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("  mass =  2.5 kg \r\n", &rc, 0), "[] mass=<2.5 kg>|");
    assert_int_equal(rc, 0);
}

static void the_first_equals_or_colon_splits_the_line(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("a: b = c\nx = y:z\n", &rc, 0), "[] a=<b = c>|[] x=<y:z>|");
    assert_string_equal(read_ini("= v\n", &rc, 0), "[] =<v>|");
    assert_int_equal(rc, 0);
}

static void a_semicolon_after_space_starts_a_comment(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("a = 1 ; one\nb = 1;2\nc =;x\nd = ;x\ne =\t; e\n", &rc, 0),
                        "[] a=<1>|[] b=<1;2>|[] c=<;x>|[] d=<>|[] e=<>|");
    assert_int_equal(rc, 0);
}

static void comment_and_blank_lines_call_nothing(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("; a = 1\n# b = 2\n\n   \n\t# c\n", &rc, 0), "");
    assert_int_equal(rc, 0);
}

static void a_header_names_the_section_up_to_its_first_bracket(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("[run a]b] more\nk = v\n[ model ]\nm = 1\n", &rc, 0),
                        "[run a] k=<v>|[ model ] m=<1>|");
    assert_int_equal(rc, 0);
}

static void a_header_without_its_bracket_is_an_error(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("[model\nk = v\n[a ;]\n", &rc, 0), "[] k=<v>|");
    assert_int_equal(rc, 1);
}

static void a_line_without_equals_is_an_error_and_reading_goes_on(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("a = 1\njust words\nb ; = 2\nc = 3\n", &rc, 0),
                        "[] a=<1>|[] c=<3>|");
    assert_int_equal(rc, 2);
}

static void an_indented_line_continues_the_key_before_it_whole(void **state)
{
    (void)state;
    int rc;
    /* blank and comment lines do not end it; a ` ;` in it is text */
    assert_string_equal(read_ini("q = one\n  two ; 2\n\n  ; not text\n\tthree = 3\n", &rc, 0),
                        "[] q=<one>|[] q=<two ; 2>|[] q=<three = 3>|");
    assert_int_equal(rc, 0);
}

static void a_header_or_an_empty_key_ends_the_continuation(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("q = 1\n[s]\n  r = 2\n= 3\n  t = 4\n", &rc, 0),
                        "[] q=<1>|[s] r=<2>|[s] =<3>|[s] t=<4>|");
    assert_int_equal(rc, 0);
}

static void a_byte_order_mark_opens_line_one_only(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("\xEF\xBB\xBF[s]\nk = v\n", &rc, 0), "[s] k=<v>|");
    assert_string_equal(read_ini("k = v\n\xEF\xBB\xBF[s]\n", &rc, 0), "[] k=<v>|");
    assert_int_equal(rc, 2);
}

static void a_refused_value_is_the_first_error_line(void **state)
{
    (void)state;
    int rc;
    assert_string_equal(read_ini("a = 1\nb = bad\nc = bad\n", &rc, 1),
                        "[] a=<1>|[] b=<bad>|[] c=<bad>|");
    assert_int_equal(rc, 2);
}

static void a_line_is_what_fits_the_buffer(void **state)
{
    (void)state;
    char text[KICK_INI_LINE + 16];
    memset(text, 'a', KICK_INI_LINE - 1);
    strcpy(text + KICK_INI_LINE - 1, "=b\n");
    int rc;
    /* the first KICK_INI_LINE - 1 bytes are one line; "=b" the next */
    assert_string_equal(read_ini(text, &rc, 0), "[] =<b>|");
    assert_int_equal(rc, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(key_and_value_lose_the_space_around_them),
        cmocka_unit_test(the_first_equals_or_colon_splits_the_line),
        cmocka_unit_test(a_semicolon_after_space_starts_a_comment),
        cmocka_unit_test(comment_and_blank_lines_call_nothing),
        cmocka_unit_test(a_header_names_the_section_up_to_its_first_bracket),
        cmocka_unit_test(a_header_without_its_bracket_is_an_error),
        cmocka_unit_test(a_line_without_equals_is_an_error_and_reading_goes_on),
        cmocka_unit_test(an_indented_line_continues_the_key_before_it_whole),
        cmocka_unit_test(a_header_or_an_empty_key_ends_the_continuation),
        cmocka_unit_test(a_byte_order_mark_opens_line_one_only),
        cmocka_unit_test(a_refused_value_is_the_first_error_line),
        cmocka_unit_test(a_line_is_what_fits_the_buffer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
