/* test_bad_lessons.c - every file in tests/lesson/bad/ is refused with
 * exactly the diagnostics its `; expect: LINE: SUBSTRING` lines announce.
 *
 * The folder is found through KICK_SOURCE_ROOT (set by the test
 * environment) or the first argument; each file is its own test case, so a
 * failure names the file.
 */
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

#define MAX_EXPECT 32
#define MIN_BAD_FILES 24
#define EXPECT_PREFIX "; expect: "

struct expect {
    int line;
    char text[512];
};

struct bad_file {
    char name[256];
    char path[4608];
};

/* The `; expect:` lines of a file; returns how many, -1 if unreadable. */
static int read_expects(const char *path, struct expect *e, int max)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[1024];
    int n = 0;
    while (fgets(line, sizeof line, f)) {
        if (strncmp(line, EXPECT_PREFIX, strlen(EXPECT_PREFIX)))
            continue;
        char *s = line + strlen(EXPECT_PREFIX), *colon;
        long l = strtol(s, &colon, 10);
        if (colon == s || *colon != ':' || n == max) {
            fclose(f);
            return -1;
        }
        s = colon + 1;
        if (*s == ' ')
            s++;
        s[strcspn(s, "\r\n")] = '\0';
        e[n].line = (int)l;
        snprintf(e[n].text, sizeof e[n].text, "%s", s);
        n++;
    }
    fclose(f);
    return n;
}

static void bad_file_is_refused_as_expected(void **state)
{
    const struct bad_file *b = *state;
    struct expect e[MAX_EXPECT];
    int n = read_expects(b->path, e, MAX_EXPECT);
    if (n <= 0)
        print_error("%s: no readable `; expect: LINE: SUBSTRING` line\n", b->name);
    assert_true(n > 0);

    struct kick_lesson l;
    struct kick_diags d = { 0 };
    int rc = kick_lesson_load(b->path, &l, &d);
    int ok = rc != 0 && (size_t)rc == d.count && d.count == (size_t)n;
    int used[MAX_EXPECT * 4] = { 0 };
    for (int i = 0; i < n && ok; i++) {
        int found = 0;
        for (size_t k = 0; k < d.count && k < MAX_EXPECT * 4 && !found; k++)
            if (!used[k] && d.items[k].line == e[i].line && strstr(d.items[k].message, e[i].text))
                found = used[k] = 1;
        if (!found) {
            print_error("%s: missing `%d: %s`\n", b->name, e[i].line, e[i].text);
            ok = 0;
        }
    }
    for (size_t k = 0; k < d.count; k++)
        assert_string_equal(d.items[k].file, b->path);
    if (!ok) {
        print_error("%s: returned %d, expected %d diagnostics; got:\n", b->name, rc, n);
        for (size_t k = 0; k < d.count; k++)
            print_error("  %d: %s\n", d.items[k].line, d.items[k].message);
    }
    assert_true(ok);
    /* A refused lesson is left empty. */
    assert_null(l.runs);
    assert_int_equal(l.n_runs, 0);
    assert_null(l.path);
    kick_lesson_free(&l);
    kick_diags_free(&d);
}

static int is_lesson(const struct dirent *e)
{
    size_t n = strlen(e->d_name);
    return e->d_name[0] != '.' && n > 7 && !strcmp(e->d_name + n - 7, ".lesson");
}

int main(int argc, char **argv)
{
    const char *root = argc > 1 ? argv[1] : getenv("KICK_SOURCE_ROOT");
    if (!root) {
        fprintf(stderr, "set KICK_SOURCE_ROOT or give the source folder\n");
        return 1;
    }
    char dir[4096];
    snprintf(dir, sizeof dir, "%s/tests/lesson/bad", root);
    struct dirent **names;
    int n = scandir(dir, &names, is_lesson, alphasort);
    if (n < 0) {
        perror(dir);
        return 1;
    }
    if (n < MIN_BAD_FILES) {
        fprintf(stderr, "%s: %d bad lessons, expected at least %d\n", dir, n, MIN_BAD_FILES);
        return 1;
    }
    struct bad_file *files = calloc((size_t)n, sizeof *files);
    struct CMUnitTest *tests = calloc((size_t)n, sizeof *tests);
    if (!files || !tests)
        return 1;
    for (int i = 0; i < n; i++) {
        snprintf(files[i].name, sizeof files[i].name, "%s", names[i]->d_name);
        snprintf(files[i].path, sizeof files[i].path, "%s/%s", dir, names[i]->d_name);
        tests[i] = (struct CMUnitTest){ .name = files[i].name,
                                        .test_func = bad_file_is_refused_as_expected,
                                        .initial_state = &files[i] };
        free(names[i]);
    }
    free(names);
    int failed = _cmocka_run_group_tests("bad lessons", tests, (size_t)n, NULL, NULL);
    free(tests);
    free(files);
    return failed;
}
