/* test_html.c - what goes into a page from a lesson file is text, never
 * markup or script: the escapers of io/html.h, byte for byte. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "io/html.h"
#include "io/markdown.h"

/* What WRITE puts out for S, as a string (malloc'd). */
static char *written(void (*write)(FILE *, const char *), const char *s)
{
    char *buf = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&buf, &n);
    assert_non_null(f);
    write(f, s);
    fclose(f);
    return buf;
}

static void expect(void (*write)(FILE *, const char *), const char *in, const char *want)
{
    char *got = written(write, in);
    assert_string_equal(got, want);
    free(got);
}

static void html_text_escapes_the_five_markup_characters(void **state)
{
    (void)state;
    expect(kick_html_text, "<script>alert(\"x\" & 'y')</script>",
           "&lt;script&gt;alert(&quot;x&quot; &amp; &#39;y&#39;)&lt;/script&gt;");
    expect(kick_html_text, "phi1 = 0.2 rad, \xcf\x86\xe2\x82\x81", /* UTF-8 passes */
           "phi1 = 0.2 rad, \xcf\x86\xe2\x82\x81");
}

static void html_text_replaces_control_characters_but_keeps_tab_and_newline(void **state)
{
    (void)state;
    expect(kick_html_text, "a\x01" "b\tc\nd\x7f", "a\xef\xbf\xbd" "b\tc\nd\xef\xbf\xbd");
}

static void json_string_cannot_end_the_script_element(void **state)
{
    (void)state;
    expect(kick_json_string, "</script><!--", "\"\\u003c/script\\u003e\\u003c!--\"");
    expect(kick_json_string, "a\"b\\c\nd&'", "\"a\\\"b\\\\c\\u000ad\\u0026\\u0027\"");
    expect(kick_json_string, "x\xe2\x80\xa8y\xe2\x80\xa9z", "\"x\\u2028y\\u2029z\"");
}

static void prose_joins_wrapped_lines_and_lists_the_questions(void **state)
{
    (void)state;
    expect(kick_html_prose, "Q1. How many\n  steps?\nQ2. Why `walks` <b>?</b>",
           "<ul class=\"questions\">\n"
           "<li><strong>Q1.</strong> How many steps?</li>\n"
           "<li><strong>Q2.</strong> Why <code>walks</code> &lt;b&gt;?&lt;/b&gt;</li>\n"
           "</ul>\n");
}

static void prose_starts_paragraphs_at_items_and_blank_lines(void **state)
{
    (void)state;
    expect(kick_html_prose, "First line\nwrapped.\n\nSecond.\n- an item\n1. a step\n"
                            "1.5 m is not an item",
           "<p>First line wrapped.</p>\n<p>Second.</p>\n<p>- an item</p>\n"
           "<p>1. a step 1.5 m is not an item</p>\n");
    /* one question alone is a paragraph */
    expect(kick_html_prose, "Q1. Only one.", "<p>Q1. Only one.</p>\n");
}

static void prose_code_spans_are_escaped_and_a_lone_backtick_stays(void **state)
{
    (void)state;
    expect(kick_html_prose, "`a<b` and ` alone", "<p><code>a&lt;b</code> and ` alone</p>\n");
    expect(kick_html_prose, "``", "<p>``</p>\n");
}

/* An answer key's Markdown: headings a level below the page's <h2>,
 * paragraphs of joined lines, lists, code blocks and tables; the comments
 * that say where each number comes from are left out. */
static void markdown_writes_the_answer_keys_subset(void **state)
{
    (void)state;
    expect(kick_html_markdown,
           "# Answers\n\n## Q1\nThe strike comes at t = 0.361<!-- csv(\"f/steps.csv\", \"t\", 1)"
           " | %.3f --> s,\nwith `phi1` **equal** to *phi2*.\n\n"
           "- one\n  still one\n- two\n\n"
           "```sh\nbuild/kick run a.lesson --set 'r.run.dphi1=-2' # x < y\n```\n"
           "| slope | period |\n|---|---:|\n| 0.016 | 2 |\n",
           "<h3>Answers</h3>\n<h4>Q1</h4>\n<p>The strike comes at t = 0.361 s, with "
           "<code>phi1</code> <strong>equal</strong> to <em>phi2</em>.</p>\n"
           "<ul>\n<li>one still one</li>\n<li>two</li>\n</ul>\n"
           "<pre><code>build/kick run a.lesson --set &#39;r.run.dphi1=-2&#39; # x &lt; y\n"
           "</code></pre>\n"
           "<table>\n<tr><th>slope</th><th>period</th></tr>\n<tr><td>0.016</td><td>2</td>"
           "</tr>\n</table>\n");
}

/* Nothing in a key is markup: tags, attributes and links are text; a lone
 * `*` or `**` and a comment left open do no harm. */
static void markdown_is_text_never_markup(void **state)
{
    (void)state;
    expect(kick_html_markdown,
           "<script>alert(1)</script> [x](javascript:alert(1)) `<b>` a * b ** c\n"
           "<img src=x onerror=alert(1)> <!-- open",
           "<p>&lt;script&gt;alert(1)&lt;/script&gt; [x](javascript:alert(1)) "
           "<code>&lt;b&gt;</code> a * b ** c &lt;img src=x onerror=alert(1)&gt; </p>\n");
}

static void unescape_inverts_html_text(void **state)
{
    (void)state;
    const char *raw = "<img src=x onerror=\"go()\"> & 'q' &nbsp;";
    char *esc = written(kick_html_text, raw);
    assert_string_equal(kick_html_unescape(esc), raw);
    free(esc);
    char other[] = "&nbsp;&amp;lt;";
    assert_string_equal(kick_html_unescape(other), "&nbsp;&lt;"); /* one level only */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(html_text_escapes_the_five_markup_characters),
        cmocka_unit_test(html_text_replaces_control_characters_but_keeps_tab_and_newline),
        cmocka_unit_test(json_string_cannot_end_the_script_element),
        cmocka_unit_test(prose_joins_wrapped_lines_and_lists_the_questions),
        cmocka_unit_test(prose_starts_paragraphs_at_items_and_blank_lines),
        cmocka_unit_test(prose_code_spans_are_escaped_and_a_lone_backtick_stays),
        cmocka_unit_test(markdown_writes_the_answer_keys_subset),
        cmocka_unit_test(markdown_is_text_never_markup),
        cmocka_unit_test(unescape_inverts_html_text),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
