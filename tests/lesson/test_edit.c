/* test_edit.c - kick_lesson_edit_text (lesson/edit.c): a lesson's text
 * edited as an override says means what the override means. For every
 * suggested edit of every lesson in lessons/, the text edited by it reads
 * (kick_lesson_load_text) to the same settings of every run, key for key,
 * as the lesson read with the edit as an override (kick_lesson_load_with's
 * edits: what kick run --set and the try checks do); and the edits keep
 * the text around them: comments, their column, where a new line goes. */
#include <dirent.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "io/lesson_file.h"
#include "lesson/lesson.h"

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    char *buf = malloc(KICK_LESSON_MAX_BYTES + 1);
    assert_non_null(buf);
    size_t n = fread(buf, 1, KICK_LESSON_MAX_BYTES, f);
    buf[n] = '\0';
    fclose(f);
    return buf;
}

static void print_diags(const struct kick_diags *d)
{
    for (size_t i = 0; i < d->count; i++)
        print_message("%s:%d: %s\n", d->items[i].file, d->items[i].line, d->items[i].message);
}

/* Every run's settings in A and B, key by key, the same. */
static void same_settings(const struct kick_lesson *a, const struct kick_lesson *b,
                          const char *what)
{
    assert_int_equal(a->n_runs, b->n_runs);
    size_t nk;
    const struct kick_key_doc *k = kick_key_docs(&nk);
    for (size_t r = 0; r < a->n_runs; r++) {
        assert_string_equal(a->runs[r].name, b->runs[r].name);
        for (size_t i = 0; i < nk; i++) {
            char va[256], vb[256];
            const int ra = kick_params_format(&a->runs[r].params, i, va, sizeof va);
            const int rb = kick_params_format(&b->runs[r].params, i, vb, sizeof vb);
            assert_int_equal(ra, rb);
            if (ra == 0 && strcmp(va, vb)) {
                print_message("%s: run %s: %s.%s = %s as an override, %s in the text\n", what,
                              a->runs[r].name, k[i].section, k[i].key, va, vb);
                fail();
            }
        }
    }
}

static void every_lesson_try(void **state)
{
    (void)state;
    const char *root = getenv("KICK_SOURCE_ROOT");
    assert_non_null(root);
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/lessons", root);
    DIR *d = opendir(dir);
    assert_non_null(d);
    int tried = 0, changed = 0;
    for (struct dirent *e; (e = readdir(d)) != NULL;) {
        const size_t len = strlen(e->d_name);
        if (len < 8 || strcmp(e->d_name + len - 7, ".lesson"))
            continue;
        char path[4200];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        char *text = slurp(path);
        struct kick_lesson L;
        struct kick_diags diags = {0};
        assert_int_equal(kick_lesson_load(path, &L, &diags), 0);
        for (size_t t = 0; t < L.n_tries; t++) {
            const struct kick_try *try = &L.tries[t];
            const char *edits[KICK_TRY_MAX_EDITS];
            for (size_t i = 0; i < try->n_edits; i++)
                edits[i] = try->edit[i];
            const struct kick_load_options o = {.edits = edits, .n_edits = try->n_edits};
            struct kick_lesson as_set, as_text;
            assert_int_equal(kick_lesson_load_with(path, &o, &as_set, &diags), 0);
            char err[512];
            char *edited = kick_lesson_edit_text(text, edits, try->n_edits, err, sizeof err);
            if (!edited)
                print_message("%s: try `%s`: %s\n", path, try->text, err);
            assert_non_null(edited);
            const int bad = kick_lesson_load_text(path, edited, strlen(edited), &as_text, &diags);
            if (bad) {
                print_diags(&diags);
                print_message("%s: try `%s` edited into the text:\n%s\n", path, try->text,
                              edited);
            }
            assert_int_equal(bad, 0);
            char what[2048];
            snprintf(what, sizeof what, "%s: try `%s`", e->d_name, try->text);
            same_settings(&as_set, &as_text, what);
            changed += strcmp(edited, text) != 0;
            tried++;
            free(edited);
            kick_lesson_free(&as_set);
            kick_lesson_free(&as_text);
        }
        kick_lesson_free(&L);
        kick_diags_free(&diags);
        free(text);
    }
    closedir(d);
    print_message("%d suggested edits of the lessons, %d changing the text\n", tried, changed);
    assert_true(tried >= 20);
    assert_int_equal(changed, tried);
}

static char *edit(const char *text, const char *one)
{
    char err[512];
    const char *edits[1] = {one};
    char *out = kick_lesson_edit_text(text, edits, 1, err, sizeof err);
    if (!out)
        print_message("%s\n", err);
    return out;
}

static void the_text_around_stays(void **state)
{
    (void)state;
    static const char lesson[] =
        "[model]\n"
        "slope = 0\n"
        "\n"
        "[run a]\n"
        "pushoff.impulse = 0.6          ; N s along the leg\n"
        "phi1 = 0.1\n"
        "\n"
        "; the second run\n"
        "[run b]\n"
        "phi1 = 0.2 ; rad\n"
        "hip.stiffness = 4\n"
        "\n";
    char *out = edit(lesson, "a.pushoff.impulse=0.75");
    assert_non_null(out);
    assert_non_null(strstr(out, "pushoff.impulse = 0.75         ; N s along the leg\n"));
    free(out);
    /* the run's own keys are written without run. */
    out = edit(lesson, "b.run.phi1 = -0.25");
    assert_non_null(out);
    assert_non_null(strstr(out, "[run b]\nphi1 = -0.25 ; rad\n"));
    assert_non_null(strstr(out, "[run a]\npushoff.impulse = 0.6 "));
    free(out);
    /* every run: a new line after each section's last, before the blank
     * line and the comment that lead to the next */
    out = edit(lesson, "model.slope=0.01");
    assert_non_null(out);
    assert_string_equal(out, "[model]\n"
                             "slope = 0\n"
                             "\n"
                             "[run a]\n"
                             "pushoff.impulse = 0.6          ; N s along the leg\n"
                             "phi1 = 0.1\n"
                             "model.slope = 0.01\n"
                             "\n"
                             "; the second run\n"
                             "[run b]\n"
                             "phi1 = 0.2 ; rad\n"
                             "hip.stiffness = 4\n"
                             "model.slope = 0.01\n"
                             "\n");
    free(out);
    /* a value longer than the gap before its comment: one space left */
    out = edit("[run a]\nphi1 = 0.1 ; rad", "run.phi1=0.123456");
    assert_string_equal(out, "[run a]\nphi1 = 0.123456 ; rad");
    free(out);
    /* no line end at the end of the file, a new line */
    out = edit("[run a]\nphi1 = 0.1", "a.run.steps=3");
    assert_string_equal(out, "[run a]\nphi1 = 0.1\nsteps = 3\n");
    free(out);
    /* a value's continuation lines go with it; CR LF lines stay so */
    out = edit("[run a]\r\nlesson.x = one\r\n  two\r\nphi1 = 0\r\n", "lesson.x=three");
    assert_string_equal(out, "[run a]\r\nlesson.x = three\r\nphi1 = 0\r\n");
    free(out);
}

static void refused(void **state)
{
    (void)state;
    char err[512];
    static const char *const bad[] = {"phi1=1", "model.slope", ".slope=1", "a..slope=1",
                                      "model.=1", "model.slope=", "model.slope=1\nx"};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        err[0] = '\0';
        const char *one[1] = {bad[i]};
        char *out = kick_lesson_edit_text("[run a]\nphi1 = 0\n", one, 1, err, sizeof err);
        if (out)
            print_message("`%s` was taken: %s\n", bad[i], out);
        assert_null(out);
        assert_non_null(strstr(err, "is not an edit"));
    }
    const char *one[1] = {"b.model.slope=1"};
    assert_null(kick_lesson_edit_text("[run a]\nphi1 = 0\n", one, 1, err, sizeof err));
    assert_string_equal(err, "`b.model.slope=1`: the lesson has no [run b]");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_lesson_try),
        cmocka_unit_test(the_text_around_stays),
        cmocka_unit_test(refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
