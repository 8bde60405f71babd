/* test_integrity.c - issue 35 as a user meets it: nothing lost, nothing
 * half-done. Sweeps that merge whole and say truly what a shard holds,
 * runs that commit all or none, work with a bound, provenance that is
 * true. (The merge over every measure and start mode is
 * tests/analysis/test_sweep.c's.) */
#include <signal.h>
#include <sys/stat.h>

#include "helpers.h"

/* The small sweep of tests/analysis/sweep-small.lesson, 4 x 3 cells. */
#define SMALL_SWEEP(start)                                                               \
    QUICK_WALKER "[run gait]\nphi1 = 0.2\ndphi1 = -0.2\nphi2 = 0.2\ndphi2 = 0.18\n"       \
                 "steps = 12\nduration = 100\n"                                           \
                 "[sweep]\nx = model.slope 0.006 0.016 4\ny = run.dphi1 -0.23 -0.17 3\n"  \
                 "start = " start "\n"

/* ---- sweeps ---------------------------------------------------------------- */

/* With start = continue a shard takes whole rows: the banner counts the
 * cells it computes (a row of 4, or none for the fourth of four shards of
 * three rows), and no rate is made up for a shard that computed none. */
static void continue_shard_banner_counts_the_cells_it_computes(void **state)
{
    (void)state;
    char lesson[600], *out = NULL;
    lesson_file(lesson, sizeof lesson, "banner", SMALL_SWEEP("continue"));
    assert_int_equal(kick(&out, NULL, "sweep '%s' --shard 1/4 --out '%s/b'", lesson, tmp_root),
                     0);
    if (!strstr(out, "shard 1 of 4 (4 of 12 cells: 1 of the 3 rows, as start = continue "
                     "takes whole rows)")
        || !strstr(out, "\n  4 cells, "))
        fail_msg("%s", out);
    free(out);
    assert_int_equal(kick(&out, NULL, "sweep '%s' --shard 4/4 --out '%s/b'", lesson, tmp_root),
                     0);
    if (!strstr(out, "shard 4 of 4 (0 of 12 cells: 0 of the 3 rows") || strstr(out, "cells/s"))
        fail_msg("%s", out);
    free(out);
}

/* The shard file K of N of lesson STEM's plain sweep below OUT. */
static void shard_path(char *buf, size_t n, const char *out, const char *stem, int k, int of)
{
    snprintf(buf, n, "%s/%s/sweep-shards/%d-of-%d/sweep-%d-of-%d.csv", out, stem, k, of, k, of);
}

/* In shard file PATH, the value of column COL (0 = cell) of its first row
 * replaced by VALUE. */
static void edit_first_row(const char *path, int col, const char *value)
{
    char *text = slurp(path);
    assert_non_null(text);
    char *row = strchr(strchr(text, '\n') + 1, '\n') + 1; /* past the banner and header */
    char *at = row;
    for (int c = 0; c < col; c++)
        at = strchr(at, ',') + 1;
    const size_t old = strcspn(at, ",\n");
    char *edited = malloc(strlen(text) + strlen(value) + 1);
    if (!edited)
        abort(); /* for gcc -O2: cmocka's asserts are not noreturn */
    sprintf(edited, "%.*s%s%s", (int)(at - text), text, value, at + old);
    write_file(path, edited);
    free(edited);
    free(text);
}

/* A shard's numbers are whole numbers in range: a `steps` of 20 nines
 * (strtol's LONG_MAX, then -1 as an int) or an empty one is refused with
 * the shard and the cell named, not merged as -1 or 0. */
static void shard_numbers_out_of_range_are_refused(void **state)
{
    (void)state;
    char lesson[600], out[600], path[900], *err = NULL;
    lesson_file(lesson, sizeof lesson, "steps", SMALL_SWEEP("initial"));
    snprintf(out, sizeof out, "%s/steps-out", tmp_root);
    for (int k = 1; k <= 2; k++)
        assert_int_equal(kick(NULL, NULL, "sweep '%s' --shard %d/2 --out '%s'", lesson, k, out), 0);
    shard_path(path, sizeof path, out, "steps", 1, 2);
    char *good = slurp(path);
    const char *bad[] = {"99999999999999999999", "", "-1", "12abc"};
    for (size_t b = 0; b < sizeof bad / sizeof bad[0]; b++) {
        write_file(path, good);
        edit_first_row(path, 4, bad[b]); /* cell, n_alpha, model.slope, run.dphi1, steps */
        const int st = kick(NULL, &err, "sweep '%s' --merge --out '%s'", lesson, out);
        if (st != 1 || !strstr(err, "sweep-1-of-2.csv: cell 0 has a steps that is not one kick "
                                    "writes"))
            fail_msg("steps = `%s`: exit %d\n%s", bad[b], st, err);
        free(err);
    }
    free(good);
    char csv[900];
    snprintf(csv, sizeof csv, "%s/steps/sweep/sweep.csv", out);
    assert_int_equal(access(csv, F_OK), -1); /* nothing merged */
}

/* --merge trusts no folder name: an empty sweep-shards/1-of-2147483647 (a
 * split --shard refuses) is named and refused at once, instead of 2^31
 * opens of missing shards; a split of 100000 whose shards are missing says
 * how many, quickly. */
static void merge_refuses_a_split_beyond_the_shard_limit(void **state)
{
    (void)state;
    char lesson[600], out[600], *err = NULL;
    lesson_file(lesson, sizeof lesson, "huge", SMALL_SWEEP("initial"));
    snprintf(out, sizeof out, "%s/huge-out", tmp_root);
    assert_int_equal(sh(NULL, NULL, "mkdir -p '%s/huge/sweep-shards/1-of-2147483647'", out), 0);
    int st = sh(NULL, &err, "timeout -s KILL 20 '%s' sweep '%s' --merge --out '%s'", kick_bin, lesson,
                out);
    if (st != 1 || !strstr(err, "sweep-shards/1-of-2147483647 is not a shard kick makes"))
        fail_msg("exit %d\n%s", st, err);
    free(err);
    assert_int_equal(sh(NULL, NULL, "rm -r '%s/huge/sweep-shards' && mkdir -p "
                                    "'%s/huge/sweep-shards/1-of-100000'", out, out), 0);
    st = sh(NULL, &err, "timeout -s KILL 20 '%s' sweep '%s' --merge --out '%s'", kick_bin, lesson, out);
    if (st != 1 || !strstr(err, "are missing (100000 of 100000)"))
        fail_msg("exit %d\n%s", st, err);
    free(err);
}

/* Options are whole numbers in range: --shard 1/4294967297 is not 1/1
 * (which replaced the whole sweep), --jobs 1abc is not 1. */
static void options_take_whole_numbers_in_range(void **state)
{
    (void)state;
    char lesson[600], *err = NULL;
    lesson_file(lesson, sizeof lesson, "opts", SMALL_SWEEP("initial"));
    const char *cmds[] = {"sweep '%s' --shard 1/4294967297", "sweep '%s' --shard 1/0",
                          "sweep '%s' --shard 2/1", "sweep '%s' --shard 1/", "sweep '%s' --jobs 1abc",
                          "sweep '%s' --jobs 99999999999"};
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
        char args[900];
        snprintf(args, sizeof args, cmds[i], lesson);
        const int st = kick(NULL, &err, "%s --out '%s/opts-out'", args, tmp_root);
        if (st != 2 || !strstr(err, "needs"))
            fail_msg("`kick %s`: exit %d\n%s", args, st, err);
        free(err);
    }
    char csv[700];
    snprintf(csv, sizeof csv, "%s/opts-out/opts/sweep/sweep.csv", tmp_root);
    assert_int_equal(access(csv, F_OK), -1);
}

/* Shards computed with another solver (solver.method: the numbers differ
 * in their last digits) do not merge with these: every setting outside
 * [render] is in the shards' fingerprint. */
static void shards_of_another_solver_do_not_merge(void **state)
{
    (void)state;
    char lesson[600], out[600], *err = NULL;
    lesson_file(lesson, sizeof lesson, "method", SMALL_SWEEP("initial"));
    snprintf(out, sizeof out, "%s/method-out", tmp_root);
    assert_int_equal(kick(NULL, NULL, "sweep '%s' --shard 1/2 --out '%s'", lesson, out), 0);
    assert_int_equal(kick(NULL, NULL, "sweep '%s' --shard 2/2 --set solver.method=adams --out "
                                      "'%s'", lesson, out), 0);
    int st = kick(NULL, &err, "sweep '%s' --merge --out '%s'", lesson, out);
    if (st != 1 || !strstr(err, "sweep-2-of-2.csv was computed from other settings"))
        fail_msg("exit %d\n%s", st, err);
    free(err);
    /* render settings change no number: a shard drawn at another size merges */
    assert_int_equal(kick(NULL, NULL, "sweep '%s' --shard 2/2 --set render.width=640 --out "
                                      "'%s'", lesson, out), 0);
    assert_int_equal(kick(NULL, NULL, "sweep '%s' --merge --out '%s'", lesson, out), 0);
}

/* A sweep's folder may not be where another sweep's shards go: [sweep x]
 * beside [sweep x-shards], and [sweep] beside [sweep shards], are refused
 * by kick check at the line of the sweep that takes the name (running one
 * removed the other's shards). */
static void sweep_names_that_share_a_folder_are_refused(void **state)
{
    (void)state;
    const struct {
        const char *name, *sweeps, *says;
    } cases[] = {
        {"named", "[sweep x]\nx = model.slope 0 0.01 2\n[sweep x-shards]\n"
                  "x = model.slope 0 0.01 2\n",
         ":19: a sweep cannot be called `x-shards`: its results would go to sweep-x-shards/, "
         "where the shards of [sweep x] go"},
        {"plain", "[sweep]\nx = model.slope 0 0.01 2\n[sweep shards]\nx = model.slope 0 0.01 2\n",
         ":19: a sweep cannot be called `shards`: its results would go to sweep-shards/, where "
         "the plain [sweep]'s shards go"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char lesson[600], text[1000], *err = NULL;
        snprintf(text, sizeof text, QUICK_WALKER QUICK_RUN("a") "%s", cases[i].sweeps);
        lesson_file(lesson, sizeof lesson, cases[i].name, text);
        const int st = kick(NULL, &err, "check '%s'", lesson);
        if (st != 2 || !strstr(err, cases[i].says))
            fail_msg("exit %d\n%s", st, err);
        free(err);
    }
}

/* ---- messages ---------------------------------------------------------------- */

/* A message given at many lines is said once, with the count and where: a
 * lesson of 10,000 runs gets one line about the runs past 16, not 9,984. */
static void a_repeated_error_is_said_once_with_the_count(void **state)
{
    (void)state;
    char path[600];
    snprintf(path, sizeof path, "%s/many.lesson", tmp_root);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(QUICK_WALKER, f);
    for (int i = 0; i < 10000; i++)
        fprintf(f, "[run r%d]\nsteps = 2\n", i);
    fclose(f);
    char *err = NULL;
    assert_int_equal(kick(NULL, &err, "check '%s'", path), 2);
    const char *want = ":42: too many runs: a lesson has at most 16 [run NAME] sections; move "
                       "the others into another lesson (and at 9983 more lines: 44, 46, 48, "
                       "50, 52 ... 20008)\n";
    if (!strstr(err, want) || strchr(err, '\n') != err + strlen(err) - 1)
        fail_msg("%.2000s", err);
    free(err);
}

/* ---- provenance ------------------------------------------------------------ */

/* summary.txt's lesson_sha256 is of the bytes the lesson was parsed from:
 * a lesson read from a pipe records the SHA-256 of its text (sha256sum's),
 * not of the empty second read, and one from a FIFO does not hang. */
static void lesson_sha256_is_of_the_bytes_parsed(void **state)
{
    (void)state;
    char lesson[600], *sha = NULL, *err = NULL;
    lesson_file(lesson, sizeof lesson, "piped", QUICK_WALKER QUICK_RUN("a"));
    assert_int_equal(sh(&sha, NULL, "sha256sum '%s' | cut -c1-64", lesson), 0);
    char want[100];
    snprintf(want, sizeof want, "\nlesson_sha256 = %.64s\n", sha);
    free(sha);

    int st = sh(NULL, &err, "cat '%s' | timeout -s KILL 20 '%s' run /dev/stdin --no-frames --out "
                            "'%s/piped-out'", lesson, kick_bin, tmp_root);
    if (st != 0)
        fail_msg("exit %d\n%s", st, err);
    free(err);
    char path[800];
    snprintf(path, sizeof path, "%s/piped-out/stdin/a/summary.txt", tmp_root);
    char *sum = slurp(path);
    assert_non_null(sum);
    if (!strstr(sum, want))
        fail_msg("from a pipe: no `%s` in\n%.400s", want + 1, sum);
    free(sum);

    st = sh(NULL, &err, "mkfifo '%s/fifo.lesson' && (cat '%s' > '%s/fifo.lesson' &) && "
                        "timeout -s KILL 20 '%s' run '%s/fifo.lesson' --no-frames --out '%s/fifo-out'",
            tmp_root, lesson, tmp_root, kick_bin, tmp_root, tmp_root);
    if (st != 0)
        fail_msg("from a FIFO: exit %d\n%s", st, err);
    free(err);
    snprintf(path, sizeof path, "%s/fifo-out/fifo/a/summary.txt", tmp_root);
    sum = slurp(path);
    assert_non_null(sum);
    assert_non_null(strstr(sum, want));
    free(sum);
}

/* A lesson path with newlines cannot add lines to summary.txt: the value
 * is written with its control characters escaped, so the page and every
 * reader see one `steps` and one `outcome`, the run's. */
static void summary_values_cannot_add_lines(void **state)
{
    (void)state;
    char dir[600], lesson[800], *err = NULL;
    snprintf(dir, sizeof dir, "%s/nl\nsteps = 999\noutcome = walking\tx", tmp_root);
    assert_int_equal(mkdir(dir, 0777), 0);
    snprintf(lesson, sizeof lesson, "%s/falls.lesson", dir);
    write_file(lesson, QUICK_WALKER QUICK_RUN("a"));
    const int st = kick(NULL, &err, "run \"$(printf '%%s' '%s')\" --no-frames --out '%s/nl-out'",
                        lesson, tmp_root);
    if (st != 0)
        fail_msg("exit %d\n%s", st, err);
    free(err);
    char path[800];
    snprintf(path, sizeof path, "%s/nl-out/falls/a/summary.txt", tmp_root);
    char *sum = slurp(path);
    assert_non_null(sum);
    int steps = 0, outcomes = 0;
    for (const char *l = sum; l; l = strchr(l, '\n') ? strchr(l, '\n') + 1 : NULL) {
        steps += !strncmp(l, "steps = ", 8);
        outcomes += !strncmp(l, "outcome = ", 10);
    }
    if (steps != 1 || outcomes != 1 || !strstr(sum, "\nsteps = 2\n")
        || !strstr(sum, "/nl\\nsteps = 999\\noutcome = walking\\tx/falls.lesson\n"))
        fail_msg("%.600s", sum);
    free(sum);
}

/* ---- runs that commit all or none ------------------------------------------ */

/* A lesson of two runs, a and b, drawn small (the side-by-side, posters and,
 * with video, slide.mp4); EXTRA_B is more of b's section. */
#define TWO_RUNS(a_steps, extra_b)                                                      \
    QUICK_SLIDES "[run a]\nsteps = " a_steps "\n[run b]\nsteps = 1\n" extra_b

/* What the first run of two.lesson leaves, to compare after a failed one. */
struct lesson_state {
    char *a, *b, *page, *index;
};

static void read_state(const char *out, struct lesson_state *st)
{
    char p[700];
    snprintf(p, sizeof p, "%s/two/a/summary.txt", out);
    st->a = slurp(p);
    snprintf(p, sizeof p, "%s/two/b/summary.txt", out);
    st->b = slurp(p);
    snprintf(p, sizeof p, "%s/two/index.html", out);
    st->page = slurp(p);
    snprintf(p, sizeof p, "%s/index.html", out);
    st->index = slurp(p);
    assert_non_null(st->a);
    assert_non_null(st->b);
    assert_non_null(st->page);
    assert_non_null(st->index);
}

static void free_state(struct lesson_state *st)
{
    free(st->a);
    free(st->b);
    free(st->page);
    free(st->index);
}

/* After a failed or interrupted `kick run`: the lesson as BEFORE, byte for
 * byte, with nothing left behind, and stderr saying nothing was replaced. */
static void assert_nothing_replaced(const char *out, const struct lesson_state *before,
                                    const char *std_out, const char *std_err)
{
    struct lesson_state now;
    read_state(out, &now);
    if (strcmp(now.a, before->a) || strcmp(now.b, before->b) || strcmp(now.page, before->page)
        || strcmp(now.index, before->index))
        fail_msg("the lesson was half replaced; stderr:\n%s", std_err);
    free_state(&now);
    if (strstr(std_out, "->"))
        fail_msg("a success line for a run that was not put in place:\n%s", std_out);
    char want[700];
    snprintf(want, sizeof want, "nothing in %s/two/ was replaced: a/, b/, slide/", out);
    if (!strstr(std_err, want) || strstr(std_err, "left as it was"))
        fail_msg("stderr does not say what was kept:\n%s", std_err);
    char *left = NULL;
    sh(&left, NULL, "find '%s' -name '.*tmp*'", out);
    assert_string_equal(left, "");
    free(left);
}

/* Run b fails (CVODE gives up) after run a was made again with other
 * settings: exit 1, and a/, the side-by-side and both pages are the earlier
 * ones, byte for byte (a/ was replaced and its line printed, under an old
 * side-by-side and page, before). */
static void a_failed_run_replaces_none_of_the_lesson(void **state)
{
    (void)state;
    char lesson[600], out[600], *o = NULL, *e = NULL;
    snprintf(out, sizeof out, "%s/fail", tmp_root);
    snprintf(lesson, sizeof lesson, "%s/two.lesson", tmp_root);
    write_file(lesson, TWO_RUNS("1", ""));
    assert_int_equal(kick(NULL, NULL, "run '%s' --out '%s'", lesson, out), 0);
    struct lesson_state before;
    read_state(out, &before);
    write_file(lesson, TWO_RUNS("2", "solver.method = adams\nsolver.max_steps = 10\n"
                                     "solver.rtol = 1e-13\nsolver.atol = 1e-13\n"));
    assert_int_equal(kick(&o, &e, "run '%s' --out '%s'", lesson, out), 1);
    assert_non_null(strstr(e, "mxstep"));
    assert_nothing_replaced(out, &before, o, e);
    free(o);
    free(e);
    free_state(&before);
}

/* The page is part of the commit: a page that cannot be written (a file
 * limit the runs' files fit under and the 40 KB page does not: sh's ulimit
 * counts 512-byte blocks) leaves the new runs out too (the run folder was
 * in place under the old page, after its success line). */
static void a_page_that_cannot_be_written_replaces_none_of_the_lesson(void **state)
{
    (void)state;
    char lesson[600], out[600], *o = NULL, *e = NULL;
    snprintf(out, sizeof out, "%s/page", tmp_root);
    snprintf(lesson, sizeof lesson, "%s/two.lesson", tmp_root);
    write_file(lesson, TWO_RUNS("1", ""));
    assert_int_equal(kick(NULL, NULL, "run '%s' --out '%s'", lesson, out), 0);
    struct lesson_state before;
    read_state(out, &before);
    write_file(lesson, TWO_RUNS("2", ""));
    assert_int_equal(sh(&o, &e, "ulimit -f 60; '%s' run '%s' --out '%s'", kick_bin, lesson, out),
                     1);
    assert_non_null(strstr(e, "index.html: write failed"));
    assert_nothing_replaced(out, &before, o, e);
    free(o);
    free(e);
    free_state(&before);
}

/* Starts `kick run` of LESSON into OUT, waits until b's temporary folder
 * holds FILE (b is drawing its pictures), then sends SIGNAL; the exit status. */
static int signal_during_b(char **o, char **e, const char *lesson, const char *out,
                           const char *file, const char *signal)
{
    return sh(o, e,
              "'%s' run '%s' --out '%s' & p=$!; i=0; "
              "while [ $i -lt 3000 ] && ! ls '%s'/two/.b.tmp-*/%s >/dev/null 2>&1; do "
              "sleep 0.01; i=$((i+1)); done; kill -%s $p; wait $p",
              kick_bin, lesson, out, out, file, signal);
}

/* SIGINT while b draws its pictures: exit 130, nothing of the lesson
 * replaced (a/ was, with its success line, under the old page). */
static void an_interrupted_run_replaces_none_of_the_lesson(void **state)
{
    (void)state;
    char lesson[600], out[600], *o = NULL, *e = NULL;
    snprintf(out, sizeof out, "%s/int", tmp_root);
    snprintf(lesson, sizeof lesson, "%s/two.lesson", tmp_root);
    write_file(lesson, TWO_RUNS("1", ""));
    assert_int_equal(kick(NULL, NULL, "run '%s' --out '%s'", lesson, out), 0);
    struct lesson_state before;
    read_state(out, &before);
    /* b long enough to be caught drawing */
    write_file(lesson, QUICK_SLIDES "[run a]\nsteps = 2\n[run b]\nsteps = 6\nduration = 30\n"
                                    "render.width = 320\nrender.height = 240\n");
    assert_int_equal(signal_during_b(&o, &e, lesson, out, "slide/frame_00003.png", "INT"), 130);
    assert_nothing_replaced(out, &before, o, e);
    free(o);
    free(e);
    free_state(&before);
}

/* kill -9 while b draws leaves its temporary folder (and a's, made whole):
 * the next run of the lesson removes them and says so; one of a live kick
 * is left alone. */
static void a_killed_runs_temporaries_are_removed_by_the_next(void **state)
{
    (void)state;
    char lesson[600], out[600], *o = NULL, *e = NULL;
    snprintf(out, sizeof out, "%s/kill", tmp_root);
    snprintf(lesson, sizeof lesson, "%s/two.lesson", tmp_root);
    write_file(lesson, QUICK_SLIDES "[run a]\nsteps = 1\n[run b]\nsteps = 6\nduration = 30\n"
                                    "render.width = 320\nrender.height = 240\n");
    assert_int_equal(signal_during_b(NULL, NULL, lesson, out, "slide/frame_00003.png", "KILL"),
                     137);
    char *left = NULL;
    sh(&left, NULL, "cd '%s/two' && ls -d .*tmp-*", out);
    if (!strstr(left, ".b.tmp-"))
        fail_msg("kill -9 left no temporary to clean (%s)", left);
    free(left);
    /* a temporary of a process still running (this test's) stays */
    char live[800];
    snprintf(live, sizeof live, "%s/two/.b.tmp-%ld-7", out, (long)getpid());
    assert_int_equal(mkdir(live, 0777), 0);
    assert_int_equal(kick(&o, &e, "run '%s' --out '%s' --run a", lesson, out), 0);
    if (!strstr(o, "two: removed ") || !strstr(o, "that a kick killed while writing"))
        fail_msg("does not say what it removed:\n%s", o);
    sh(&left, NULL, "cd '%s' && find . -name '.*tmp*'", out);
    char want[100];
    snprintf(want, sizeof want, "./two/.b.tmp-%ld-7\n", (long)getpid());
    assert_string_equal(left, want);
    free(left);
    rmdir(live);
    free(o);
    free(e);
}

/* ---- work with a bound ------------------------------------------------------ */

/* A run records a sample on every tick of the frame clock, pictures or not:
 * render.fps 240 x slowdown 100 over 100,000 s is 2.4e9 samples (about
 * 380 GB of CSV). kick check refuses it at the run's line, with --no-frames
 * and with render.pictures = none too, saying how far to lower it; kick
 * sweep, which records no samples, takes it. */
static void what_a_run_records_is_bounded_at_check_time(void **state)
{
    (void)state;
    char lesson[600], *err = NULL;
    lesson_file(lesson, sizeof lesson, "long",
                QUICK_WALKER "[solver]\nmax_time = 100000\n"
                             "[render]\nfps = 240\nslowdown = 100\n"
                             "[run r]\nsteps = 2\nduration = 100000\nphi1 = 0.2\n"
                             "dphi1 = -0.2\nphi2 = 0.2\ndphi2 = 0.18\n"
                             "[sweep]\nx = model.slope 0.006 0.009 2\n");
    const char *how[] = {"--no-frames", "--set render.pictures=none"};
    for (int i = 0; i < 2; i++) {
        assert_int_equal(kick(NULL, &err, "check '%s' %s", lesson, how[i]), 2);
        if (!strstr(err, "long.lesson:15: run `r`") || !strstr(err, "records 2.4e+09 samples")
            || !strstr(err, "GB of trajectory.csv") || !strstr(err, "lower render.fps or "
                                                               "render.slowdown")
            || !strstr(err, "to at most 83.33 s here"))
            fail_msg("%s", err);
        free(err);
        assert_int_equal(kick(NULL, &err, "run '%s' %s --out '%s/long'", lesson, how[i],
                              tmp_root), 2);
        assert_non_null(strstr(err, "records 2.4e+09 samples"));
        free(err);
    }
    assert_int_equal(kick(NULL, NULL, "sweep '%s' --out '%s/long'", lesson, tmp_root), 0);
}

/* ---- values the solver cannot follow ---------------------------------------- */

/* A hip spring of 1e5 M g l0 per rad is within hip.stiffness's range, but
 * its motion is faster than the solver can follow: CVODE's text comes
 * with the run's FILE:LINE and what to change (it was CVODE's text alone). */
static void a_solver_failure_names_the_line_and_the_fix(void **state)
{
    (void)state;
    char lesson[600], *err = NULL;
    lesson_file(lesson, sizeof lesson, "stiff", QUICK_WALKER "[hip]\nstiffness = 1e5\n"
                                                QUICK_RUN("r"));
    assert_int_equal(kick(NULL, &err, "run '%s' --no-frames --out '%s/stiff'", lesson, tmp_root),
                     1);
    if (!strstr(err, "stiff.lesson:12: [run r]: solver failure: CVODE")
        || !strstr(err, "hip.stiffness = 100000 N m/rad (1e+05 M g l0 per rad) is far from the "
                        "walker's own scale")
        || !strstr(err, "bring it nearer 1 in those units"))
        fail_msg("%s", err);
    free(err);
    /* the solver's own settings, when nothing is far from the walker's scale */
    lesson_file(lesson, sizeof lesson, "mxstep",
                QUICK_WALKER "[solver]\nmethod = adams\nmax_steps = 10\nrtol = 1e-13\n"
                             "atol = 1e-13\n" QUICK_RUN("r"));
    assert_int_equal(kick(NULL, &err, "run '%s' --no-frames --out '%s/stiff'", lesson, tmp_root),
                     1);
    if (!strstr(err, "mxstep.lesson:15: [run r]: solver failure")
        || !strstr(err, "raise solver.max_steps"))
        fail_msg("%s", err);
    free(err);
}

/* ---- provenance ------------------------------------------------------------- */

/* fixpoint.csv records the settings its gait was found at: a kick run at
 * other settings removes it (and says so) instead of keeping it beside a
 * run it is not the gait of; a kick fixpoint beside a run made at other
 * settings says so, and the page does not show that gait as the run's
 * (both were kept and shown as this run's gait). */
static void a_gait_of_other_settings_is_not_shown_as_the_runs(void **state)
{
    (void)state;
    char lesson[600], out[600], fix[800], page[800], *o = NULL;
    lesson_file(lesson, sizeof lesson, "gait", QUICK_WALKER QUICK_SLIDES QUICK_RUN("g"));
    snprintf(out, sizeof out, "%s/gait-out", tmp_root);
    snprintf(fix, sizeof fix, "%s/gait/g/fixpoint.csv", out);
    snprintf(page, sizeof page, "%s/gait/index.html", out);
    assert_int_equal(kick(NULL, NULL, "run '%s' --out '%s'", lesson, out), 0);
    assert_int_equal(kick(NULL, NULL, "fixpoint '%s' --out '%s'", lesson, out), 0);
    char *text = slurp(fix);
    assert_non_null(strstr(text, ",gait_settings_hash\n"));
    free(text);
    /* the same settings: kept */
    assert_int_equal(kick(&o, NULL, "run '%s' --out '%s' --set run.steps=3", lesson, out), 0);
    assert_int_equal(access(fix, F_OK), 0);
    assert_null(strstr(o, "removed fixpoint.csv"));
    free(o);
    text = slurp(page);
    assert_non_null(strstr(text, "The periodic gait (fixpoint.csv)"));
    free(text);
    /* another slope: gone, and said */
    assert_int_equal(kick(&o, NULL, "run '%s' --out '%s' --set model.slope=0.012", lesson, out),
                     0);
    assert_int_equal(access(fix, F_OK), -1);
    if (!strstr(o, "gait/g: removed fixpoint.csv and fixpoint.png: kick fixpoint found that "
                   "gait at other settings than this run's"))
        fail_msg("%s", o);
    free(o);
    /* the gait at the lesson's slope beside the run at 0.012: said, and marked */
    assert_int_equal(kick(&o, NULL, "fixpoint '%s' --out '%s'", lesson, out), 0);
    if (!strstr(o, "note: the run's own files there (summary.txt and its pictures) are of "
                   "other settings"))
        fail_msg("%s", o);
    free(o);
    text = slurp(page);
    if (strstr(text, "The periodic gait (fixpoint.csv)") || strstr(text, "The periodic gait of run")
        || !strstr(text, "found at other settings than this run's"))
        fail_msg("the page shows another settings' gait as the run's");
    free(text);
}

/* ---- durable before renamed ------------------------------------------------- */

/* Every output is on disk before it is renamed into place (a power loss
 * after the rename could leave an empty file under the final name): under
 * strace, each rename onto a final name (the runs, the side-by-side, its
 * video, the page) comes after an fsync or syncfs. The old code renamed
 * with none. Skipped where strace cannot trace. */
static void outputs_are_durable_before_they_are_renamed_into_place(void **state)
{
    (void)state;
    if (sh(NULL, NULL, "strace -qq -e trace=none true") != 0) {
        printf("  (no strace here: skipped)\n");
        skip();
    }
    char lesson[600], out[600], *o = NULL;
    snprintf(out, sizeof out, "%s/durable", tmp_root);
    snprintf(lesson, sizeof lesson, "%s/two.lesson", tmp_root);
    write_file(lesson, TWO_RUNS("1", ""));
    /* twice: the second run replaces every output */
    for (int i = 0; i < 2; i++)
        assert_int_equal(sh(NULL, NULL,
                            /* LeakSanitizer stops threads with ptrace, which strace
                             * holds: under strace an ASan build checks no leaks */
                            "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\" "
                            "strace -f -qq -e trace=fsync,fdatasync,syncfs,rename,renameat,"
                            "renameat2 -o '%s/strace.log' '%s' run '%s' --out '%s'",
                            tmp_root, kick_bin, lesson, out),
                         0);
    int st = sh(&o, NULL,
                "awk -v names='a b slide index.html' '"
                "BEGIN { n = split(names, want, \" \"); for (i = 1; i <= n; i++) "
                "w[\"\\\"\" want[i] \"\\\"\"] = 1 }"
                "/ (fsync|fdatasync|syncfs)\\(/ && / = 0$/ { synced++ }"
                "/ (rename|renameat|renameat2)\\(/ && / = 0$/ { line = $0; "
                "sub(/^[0-9]+ +/, \"\", line); split(line, a, \", \"); "
                "to = (line ~ /^rename\\(/) ? a[2] : a[4]; sub(/\\).*/, \"\", to); "
                "if (to in w) { if (!synced) { print \"renamed before any fsync: \" to; bad = 1 } "
                "seen[to] = 1 } }"
                "END { for (k in w) if (!(k in seen)) { print \"never renamed: \" k; bad = 1 }; "
                "exit bad }' '%s/strace.log'",
                tmp_root);
    if (st != 0)
        fail_msg("%s", o);
    free(o);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(continue_shard_banner_counts_the_cells_it_computes),
        cmocka_unit_test(shard_numbers_out_of_range_are_refused),
        cmocka_unit_test(merge_refuses_a_split_beyond_the_shard_limit),
        cmocka_unit_test(options_take_whole_numbers_in_range),
        cmocka_unit_test(shards_of_another_solver_do_not_merge),
        cmocka_unit_test(sweep_names_that_share_a_folder_are_refused),
        cmocka_unit_test(a_repeated_error_is_said_once_with_the_count),
        cmocka_unit_test(lesson_sha256_is_of_the_bytes_parsed),
        cmocka_unit_test(summary_values_cannot_add_lines),
        cmocka_unit_test(a_failed_run_replaces_none_of_the_lesson),
        cmocka_unit_test(a_page_that_cannot_be_written_replaces_none_of_the_lesson),
        cmocka_unit_test(an_interrupted_run_replaces_none_of_the_lesson),
        cmocka_unit_test(a_killed_runs_temporaries_are_removed_by_the_next),
        cmocka_unit_test(what_a_run_records_is_bounded_at_check_time),
        cmocka_unit_test(a_solver_failure_names_the_line_and_the_fix),
        cmocka_unit_test(a_gait_of_other_settings_is_not_shown_as_the_runs),
        cmocka_unit_test(outputs_are_durable_before_they_are_renamed_into_place),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
