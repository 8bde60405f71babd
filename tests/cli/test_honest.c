/* test_honest.c - issue 31's analysis side, as a user meets it: what kick
 * says is what happened. A command that refreshes one run keeps what the
 * lesson page knows of the others; a failed gait search starts the run
 * from the lesson's state and says so; a sweep tells "no gait found from N
 * starts" from "converged to a gait"; an eigenvalue that was not computed
 * is never printed; a --set may name one run. */
#include <math.h>

#include "kick_config.h"

#include "helpers.h"

/* |A - B| <= TOL, else a failure naming both. */
#define assert_near(a, b, tol)                                                              \
    do {                                                                                    \
        const double a_ = (a), b_ = (b);                                                    \
        if (!(fabs(a_ - b_) <= (tol)))                                                      \
            fail_msg("%.17g is not within %g of %.17g", a_, (double)(tol), b_);             \
    } while (0)

/* The player's source for the lesson's side-by-side in OUT/<stem>/index.html
 * (malloc'd), or NULL when the page has none. */
static char *side_by_side_source(const char *out, const char *stem)
{
    char path[700];
    snprintf(path, sizeof path, "%s/%s/index.html", out, stem);
    char *page = slurp(path);
    assert_non_null(page);
    const char *from = strstr(page, "{\"label\":\"All runs side by side\"");
    char *source = NULL;
    if (from) {
        const char *to = strstr(from, "]}");
        assert_non_null(to);
        source = strndup(from, (size_t)(to - from) + 2);
    }
    free(page);
    return source;
}

/* Item 9: `kick fixpoint --run NAME` and `kick sweep` read the lesson
 * without pictures; the page they refresh still has both runs on the
 * side-by-side, its end time and its strikes. */
static void refreshing_one_run_keeps_the_page_s_other_runs(void **state)
{
    (void)state;
    char path[400], out[400], *err = NULL;
    lesson_file(path, sizeof path, "page2",
                QUICK_WALKER QUICK_SLIDES QUICK_RUN("a") QUICK_RUN("b")
                "[sweep]\nx = run.phi1 0.19 0.2 2\nrun = b\n");
    snprintf(out, sizeof out, "%s/page", tmp_root);
    assert_int_equal(kick(NULL, &err, "run '%s' --out '%s'", path, out), 0);
    free(err);
    char *before = side_by_side_source(out, "page2");
    assert_non_null(before);
    assert_non_null(strstr(before, "The runs a and b side by side"));
    assert_null(strstr(before, "\"t_end\":0,"));
    assert_non_null(strstr(before, "{\"kind\":\"strike\",\"run\":\"b\",\"step\":2,"));
    const char *cmds[] = {"fixpoint '%s' --run a --out '%s'", "sweep '%s' --out '%s'"};
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
        assert_int_equal(kick(NULL, &err, cmds[i], path, out), 0);
        free(err);
        char *after = side_by_side_source(out, "page2");
        if (!after || strcmp(before, after))
            fail_msg("after kick %s the side-by-side's source is\n%s\nnot\n%s", cmds[i],
                     after ? after : "(none)", before);
        free(after);
    }
    free(before);
}

/* Lesson 5's kicked hip-heavy walker on its gait (run gait), as the lesson
 * gives it. */
#define LESSON5_GAIT                                                                     \
    "[model]\nhip_mass = 1.0\nfoot_mass = 0.1\nleg_length = 1.0\n[impact]\nrestitution = 0.5\n" \
    "[actuation]\nprofile = pulse\namplitude = 0.09\nwidth = 0.25\ndelay = 0.6\nlegs = both\n"  \
    "[run gait]\nphi1 = 0.0385\ndphi1 = -0.141\nphi2 = 0.0385\ndphi2 = 0.141\n"             \
    "start = fixpoint\nsteps = 30\nduration = 40\n"

/* Item 10: a number that was not computed is never printed. The issue's
 * case (the kick on the stance leg at 0.7 s, scuffs that end the run) used
 * to find a "gait" whose stability Jacobian, integrated to 1e-12, scuffed:
 * at the default tolerance the integrator stepped over the foot's dip
 * below the floor at mid-stance (tens of nanometres, where the equal legs
 * pass each other) unless a sample of the frame clock fell inside it.
 * Since issue 31's solid floor the simulator stops at the foot's lowest
 * point, so the dip is a scuff at every tolerance: kick fixpoint says the
 * walker does not complete a step from the guess, exits 1, prints no
 * eigenvalue, no NaN and no verdict, and writes no fixpoint.csv. */
static void an_eigenvalue_not_computed_is_never_printed(void **state)
{
    (void)state;
    char path[400], *out = NULL, *err = NULL;
    lesson_file(path, sizeof path, "stance07", LESSON5_GAIT);
    int st = kick(&out, &err, "fixpoint '%s' --out '%s/eig' --set events.scuffing=fall "
                  "--set actuation.legs=stance --set actuation.delay=0.7", path, tmp_root);
    if (st != 1 || !strstr(out, "no gait found: from the initial guess the walker does not "
                                "complete a step (fell: the swing foot scuffed the floor")
        || strstr(out, "|lambda|") || strstr(out, "nan") || strstr(out, "unstable")
        || strstr(out, "stable") || strstr(out, "largest modulus"))
        fail_msg("kick fixpoint exited %d with\n%s\n%s", st, out, err);
    char csv[600];
    snprintf(csv, sizeof csv, "%s/eig/stance07/gait/fixpoint.csv", tmp_root);
    assert_int_equal(access(csv, F_OK), -1);
    free(out);
    free(err);
}

/* Item 12: `kick sweep` on a lesson without a [sweep] suggests one over
 * what drives the lesson's first run, or for a passive lesson over its
 * start and its heel strike, and the lesson accepts what it suggests. */
static void a_missing_sweep_is_suggested_to_fit_the_lesson(void **state)
{
    (void)state;
    static const struct {
        const char *stem;
        int driven;
    } lessons[] = {{"01-double-pendulum", 0}, {"03-heel-strike", 0}, {"04-actuated-gait", 1},
                   {"07-reading-critically", 0}};
    for (size_t i = 0; i < sizeof lessons / sizeof lessons[0]; i++) {
        char *err = NULL, *text = NULL, src[600], path[400];
        assert_int_equal(kick(NULL, &err, "sweep lessons/%s.lesson --out '%s/none'",
                              lessons[i].stem, tmp_root), 2);
        const char *eg = strstr(err, "add one, e.g.\n");
        assert_non_null(eg);
        eg += strlen("add one, e.g.\n");
        snprintf(src, sizeof src, "%s/lessons/%s.lesson", src_root, lessons[i].stem);
        text = slurp(src);
        assert_non_null(text);
        /* the lesson with the suggestion at its end, unindented */
        size_t n = strlen(text);
        char *with = calloc(1, n + strlen(eg) + 2);
        assert_non_null(with);
        memcpy(with, text, n);
        with[n++] = '\n';
        for (const char *c = eg; *c; c++) {
            if (c == eg || c[-1] == '\n')
                c += strspn(c, " ");
            if (!*c)
                break;
            with[n++] = *c;
        }
        lesson_file(path, sizeof path, lessons[i].stem, with);
        char *cerr = NULL;
        const int st = kick(NULL, &cerr, "check '%s'", path);
        if (st != 0)
            fail_msg("%s with the suggested sweep:\n%s\nkick check: %s", lessons[i].stem, eg,
                     cerr);
        if ((strstr(eg, "actuation.") || strstr(eg, "pushoff.")) != (lessons[i].driven != 0))
            fail_msg("%s (%s): suggested\n%s", lessons[i].stem,
                     lessons[i].driven ? "driven" : "passive", eg);
        free(cerr);
        free(with);
        free(text);
        free(err);
    }
}

/* The value of KEY in DIR/summary.txt (malloc'd), NULL when it has none. */
static char *summary_value(const char *dir, const char *key)
{
    char path[800];
    snprintf(path, sizeof path, "%s/summary.txt", dir);
    char *text = slurp(path);
    if (!text)
        return NULL;
    char want[80];
    snprintf(want, sizeof want, "\n%s = ", key);
    char *at = strstr(text, want), *value = NULL;
    if (at) {
        at += strlen(want);
        value = strndup(at, strcspn(at, "\n"));
    }
    free(text);
    return value;
}

/* Item 8: a run with start = fixpoint whose gait search fails (lesson 4
 * with a soft hip spring, or its Q4 edit: no shortening) runs from the
 * lesson's own state, and says so on stdout and in summary.txt; on its
 * gait it says that too. */
static void a_failed_gait_search_runs_from_the_lesson_s_state(void **state)
{
    (void)state;
    static const char *const sets[] = {"--set hip.stiffness=20",
                                       "--set pushed_off.actuation.amplitude=0"};
    char run_dir[600];
    snprintf(run_dir, sizeof run_dir, "%s/start/04-actuated-gait/pushed_off", tmp_root);
    for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++) {
        char *out = NULL, *err = NULL;
        const int st = kick(&out, &err, "run lessons/04-actuated-gait.lesson --no-frames "
                            "--out '%s/start' %s", tmp_root, sets[i]);
        if (st != 0 || !strstr(out, "04-actuated-gait/pushed_off: start = fixpoint, but no gait "
                                    "found: ")
            || !strstr(out, "; it started from the lesson's own state instead\n"))
            fail_msg("kick run %s exited %d:\n%s\n%s", sets[i], st, out, err);
        char *start = summary_value(run_dir, "start");
        if (!start || strncmp(start, "initial (no gait found: ", 24))
            fail_msg("%s: summary.txt says start = %s", sets[i], start ? start : "(nothing)");
        free(start);
        char *setting = summary_value(run_dir, "run.start");
        assert_string_equal(setting, "fixpoint"); /* the setting is kept as given */
        free(setting);
        /* it ran from the lesson's own state: phi1 = 0.1402 rad at t = 0 */
        char path[700];
        snprintf(path, sizeof path, "%s/trajectory.csv", run_dir);
        char *traj = slurp(path);
        assert_non_null(traj);
        double t = -1, step = -1, phi1 = 0;
        assert_int_equal(sscanf(strchr(traj, '\n') + 1, "%lf,%lf,%lf", &t, &step, &phi1), 3);
        assert_true(t == 0 && fabs(phi1 - 0.1402) < 1e-12);
        free(traj);
        free(out);
        free(err);
    }
    char *out = NULL, *err = NULL;
    assert_int_equal(kick(&out, &err, "run lessons/04-actuated-gait.lesson --no-frames "
                          "--run pushed_off --out '%s/start'", tmp_root), 0);
    assert_null(strstr(out, "no gait found"));
    char *start = summary_value(run_dir, "start");
    assert_non_null(start);
    assert_string_equal(start, "fixpoint (the periodic gait, found from the run's state)");
    free(start);
    free(out);
    free(err);
}

/* Column COL of data row ROW (1: the first) of CSV text TEXT, as text into
 * BUF (""when there is none). */
static const char *csv_cell(const char *text, int row, const char *col, char *buf, size_t n)
{
    buf[0] = '\0';
    int c = -1, r = 0;
    for (const char *line = text; line && *line; r++) {
        const char *end = strchr(line, '\n');
        const size_t len = end ? (size_t)(end - line) : strlen(line);
        int k = 0;
        for (const char *f = line; f < line + len; k++) {
            const char *comma = memchr(f, ',', (size_t)(line + len - f));
            const size_t fl = comma ? (size_t)(comma - f) : (size_t)(line + len - f);
            if (r == 0 && fl == strlen(col) && !strncmp(f, col, fl))
                c = k;
            if (r == row && k == c) {
                snprintf(buf, n, "%.*s", (int)fl, f);
                return buf;
            }
            f += fl + 1;
            if (!comma)
                break;
        }
        line = end ? end + 1 : NULL;
    }
    return buf;
}

/* Lesson 5's sweeps as issue 31 found them, on its walker (LESSON5_GAIT):
 * its file has moved on since, these stay. */
#define LESSON5_SWEEPS                                                                   \
    LESSON5_GAIT                                                                         \
    "[sweep width]\nx = actuation.width 0.05 0.6 12\nrun = gait\nstart = fixpoint\n"       \
    "measure = lambda_max cost_of_transport steps\n"                                     \
    "[sweep delay]\nx = actuation.delay 0.5 0.85 8\ny = actuation.amplitude 0.1 0.16 2\n"  \
    "run = gait\nstart = fixpoint\nmeasure = lambda_max steps\n"

/* Writes LESSON5_SWEEPS as tmp_root/l5.lesson, its path into path. */
static void lesson5_file(char *path, size_t n)
{
    lesson_file(path, n, "l5", LESSON5_SWEEPS);
}

/* OUT/l5/sweep-NAME/sweep.csv's text (malloc'd). */
static char *lesson5_sweep(const char *out, const char *name)
{
    char path[700];
    snprintf(path, sizeof path, "%s/l5/sweep-%s/sweep.csv", out, name);
    char *text = slurp(path);
    if (!text)
        fail_msg("no %s", path);
    return text;
}

/* Item 2: lesson 5's width sweep said "no gait" at 0.45-0.6 s, where
 * kick fixpoint finds stable gaits from a nearby start (|lambda| 0.80,
 * 0.70, 0.48, 0.54). Each cell now continues from the gait of the cell
 * before it, and says how its gait was found; the cell without one says
 * from how many starts; stdout counts them. */
static void a_fixpoint_sweep_continues_from_its_neighbours(void **state)
{
    (void)state;
    char out[400], path[400], *so = NULL, *se = NULL, v[64];
    snprintf(out, sizeof out, "%s/sweeps", tmp_root);
    lesson5_file(path, sizeof path);
    assert_int_equal(kick(&so, &se, "sweep '%s' --sweep width --out '%s'", path, out), 0);
    char *csv = lesson5_sweep(out, "width");
    assert_non_null(strstr(csv, "actuation.width,lambda_max,cost_of_transport,steps,"
                                "gait_search,gait_starts\n"));
    /* the eigenvalues are held to about 1e-4 (fixpoint.h) */
    static const double lambda[] = {0.7954, 0.6967, 0.4830, 0.5448};
    for (int k = 0; k < 4; k++) {
        const int row = 9 + k; /* 0.45, 0.5, 0.55, 0.6 s */
        const double l = strtod(csv_cell(csv, row, "lambda_max", v, sizeof v), NULL);
        if (!(fabs(l - lambda[k]) < 1e-3))
            fail_msg("width row %d: lambda_max %s, expected %.4f", row, v, lambda[k]);
        assert_string_equal(csv_cell(csv, row, "gait_search", v, sizeof v), "cell_before");
        assert_string_equal(csv_cell(csv, row, "gait_starts", v, sizeof v), "2");
        assert_string_equal(csv_cell(csv, row, "steps", v, sizeof v), "30");
    }
    assert_string_equal(csv_cell(csv, 2, "gait_search", v, sizeof v), "run_state");
    assert_string_equal(csv_cell(csv, 2, "gait_starts", v, sizeof v), "1");
    /* 0.05 s: none, from its own state, the cell after's gait and scaled starts */
    assert_string_equal(csv_cell(csv, 1, "lambda_max", v, sizeof v), "nan");
    assert_string_equal(csv_cell(csv, 1, "gait_search", v, sizeof v), "none");
    assert_true(atoi(csv_cell(csv, 1, "gait_starts", v, sizeof v)) >= 2);
    if (!strstr(so, "  gaits found in 11 cells: 7 from the run's state, 4 from the cell before "
                    "along x, 0 from the cell after, 0 from scaled starts; 5 cells needed more "
                    "than one start\n")
        || !strstr(so, "  no gait found in 1 cell, from ")
        /* printed to 6 digits; held to its 1e-4 like the CSV's */
        || !strstr(so, "most stable gait (smallest |\u03bb|) (lambda_max): 0.4830")
        || !strstr(so, " at actuation.width = 0.55\n")
        || !strstr(so, " cells/s"))
        fail_msg("kick sweep said\n%s", so);
    free(csv);
    free(so);
    free(se);
}

/* Item 2: the delay/amplitude sweep missed the stable gaits at delays
 * 0.75-0.8 s that search_gaits finds (|lambda| 0.85, 0.78 at A = 0.1 m;
 * 0.74, 0.57 at A = 0.16 m): its rows at those amplitudes from 0.5 s on. */
static void the_delay_sweep_finds_the_late_kicks_gaits(void **state)
{
    (void)state;
    char out[400], path[400], *so = NULL, *se = NULL, v[64];
    snprintf(out, sizeof out, "%s/sweeps", tmp_root);
    lesson5_file(path, sizeof path);
    assert_int_equal(kick(&so, &se, "sweep '%s' --sweep delay --out '%s'", path, out), 0);
    char *csv = lesson5_sweep(out, "delay");
    /* rows: delay fastest (8 of 0.05 s from 0.5 s), amplitudes 0.1 and 0.16 m */
    static const struct {
        double delay, amplitude, lambda;
    } want[] = {{0.75, 0.10, 0.8508}, {0.8, 0.10, 0.7807}, {0.75, 0.16, 0.7442},
                {0.8, 0.16, 0.5718}};
    for (size_t k = 0; k < sizeof want / sizeof want[0]; k++) {
        const int ix = (int)lround((want[k].delay - 0.5) / 0.05);
        const int row = 1 + ix + 8 * (want[k].amplitude > 0.13);
        assert_near(strtod(csv_cell(csv, row, "actuation.delay", v, sizeof v), NULL),
                    want[k].delay, 1e-12);
        assert_near(strtod(csv_cell(csv, row, "actuation.amplitude", v, sizeof v), NULL),
                    want[k].amplitude, 1e-12);
        const double l = strtod(csv_cell(csv, row, "lambda_max", v, sizeof v), NULL);
        if (!(fabs(l - want[k].lambda) < 2e-3))
            fail_msg("delay %g, A %g: lambda_max %s, search_gaits found %.4f", want[k].delay,
                     want[k].amplitude, v, want[k].lambda);
        assert_string_not_equal(csv_cell(csv, row, "gait_search", v, sizeof v), "none");
    }
    free(csv);
    free(so);
    free(se);
}

/* Item 2: with no neighbour to continue from (one cell), lesson 5's walker
 * at a 0.45 s bump finds its gait from its state scaled. */
static void a_lone_cell_finds_its_gait_from_a_scaled_start(void **state)
{
    (void)state;
    char path[400], out[400], *so = NULL, *se = NULL, v[64];
    lesson_file(path, sizeof path, "lone",
                LESSON5_GAIT "[sweep width]\nx = actuation.width 0.45 0.45 1\nrun = gait\n"
                "start = fixpoint\nmeasure = lambda_max steps\n");
    snprintf(out, sizeof out, "%s/lone", tmp_root);
    assert_int_equal(kick(&so, &se, "sweep '%s' --sweep width --out '%s'", path, out), 0);
    char csvp[700];
    snprintf(csvp, sizeof csvp, "%s/lone/sweep-width/sweep.csv", out);
    char *csv = slurp(csvp);
    assert_non_null(csv);
    assert_string_equal(csv_cell(csv, 1, "gait_search", v, sizeof v), "scaled_start");
    assert_near(strtod(csv_cell(csv, 1, "lambda_max", v, sizeof v), NULL), 0.7954, 1e-3);
    free(csv);
    free(so);
    free(se);
}

/* Item 2: the result does not depend on the threads or the shards: a 2-D
 * fixpoint sweep whose cells continue from each other, with --jobs 1, with
 * --jobs 2, and as three shards merged, byte for byte. */
static void a_fixpoint_sweep_is_the_same_however_it_is_split(void **state)
{
    (void)state;
    char path[400], *so = NULL, *se = NULL;
    lesson_file(path, sizeof path, "split",
                LESSON5_GAIT "[sweep]\nx = actuation.width 0.3 0.6 7\n"
                "y = actuation.amplitude 0.08 0.1 3\nrun = gait\nstart = fixpoint\n"
                "measure = lambda_max steps\n");
    const char *how[] = {"--jobs 1 --out '%s/j1'", "--jobs 2 --out '%s/j2'"};
    for (int k = 0; k < 2; k++) {
        char args[600];
        snprintf(args, sizeof args, how[k], tmp_root);
        assert_int_equal(kick(&so, &se, "sweep '%s' %s", path, args), 0);
        free(so);
        free(se);
    }
    for (int k = 1; k <= 3; k++) {
        assert_int_equal(kick(&so, &se, "sweep '%s' --shard %d/3 --out '%s/sh'", path, k,
                              tmp_root), 0);
        free(so);
        free(se);
    }
    assert_int_equal(kick(&so, &se, "sweep '%s' --merge --out '%s/sh'", path, tmp_root), 0);
    free(so);
    free(se);
    char p1[600], p2[600], p3[600];
    snprintf(p1, sizeof p1, "%s/j1/split/sweep/sweep.csv", tmp_root);
    snprintf(p2, sizeof p2, "%s/j2/split/sweep/sweep.csv", tmp_root);
    snprintf(p3, sizeof p3, "%s/sh/split/sweep/sweep.csv", tmp_root);
    char *a = slurp(p1), *b = slurp(p2), *c = slurp(p3);
    assert_non_null(a);
    assert_non_null(b);
    assert_non_null(c);
    assert_non_null(strstr(a, "cell_before")); /* the cells do continue */
    assert_string_equal(a, b);
    assert_string_equal(a, c);
    free(a);
    free(b);
    free(c);
}

/* Item 2: the best printed says when it is one of a tie, or at an end of
 * the grid (where the best may lie beyond it). */
static void the_best_says_when_it_is_a_tie_or_at_the_edge(void **state)
{
    (void)state;
    char path[400], *so = NULL, *se = NULL;
    lesson_file(path, sizeof path, "edge",
                LESSON5_GAIT "[sweep]\nx = actuation.width 0.1 0.4 4\nrun = gait\n"
                "start = fixpoint\nmeasure = lambda_max steps\n"
                "[sweep tie]\nx = actuation.width 0.1 0.4 4\nrun = gait\n"
                "start = fixpoint\nmeasure = steps\n");
    assert_int_equal(kick(&so, &se, "sweep '%s' --out '%s/edge'", path, tmp_root), 0);
    if (!strstr(so, "at actuation.width = 0.4; at an end of the grid's actuation.width, so the "
                    "best may lie beyond it\n")
        || !strstr(so, "most steps survived (steps): 30 in 4 cells, a tie (the first in cell "
                       "order at actuation.width = 0.1)\n"))
        fail_msg("kick sweep said\n%s", so);
    free(so);
    free(se);
}

/* Item 11: lesson 5's edit `legs = stance` for every run breaks its sine
 * run (a sine on one role is refused); given to the run gait alone
 * (--set RUN.SECTION.KEY=VALUE) it keeps every run valid, and the refusal
 * of the other says how to do that. */
static void a_set_may_name_one_run(void **state)
{
    (void)state;
    char *so = NULL, *se = NULL;
    const char *l = "lessons/05-when-and-where.lesson";
    for (int k = 0; k < 2; k++) {
        const char *legs = k ? "swing" : "stance";
        if (kick(&so, &se, "check %s --set gait.actuation.legs=%s", l, legs) != 0)
            fail_msg("--set gait.actuation.legs=%s: %s", legs, se);
        free(so);
        free(se);
        assert_int_equal(kick(&so, &se, "check %s --set actuation.legs=%s", l, legs), 2);
        if (!strstr(se, "run `sine` (with the --set overrides): actuation.legs = ")
            || !strstr(se, "--set RUN.SECTION.KEY=VALUE changes the run called RUN only"))
            fail_msg("--set actuation.legs=%s: %s", legs, se);
        free(so);
        free(se);
    }
    /* and it runs: the legs sweep with the gait's kick on the stance leg */
    assert_int_equal(kick(&so, &se, "sweep %s --sweep legs --set gait.actuation.legs=stance "
                          "--out '%s/one'", l, tmp_root), 0);
    free(so);
    free(se);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(refreshing_one_run_keeps_the_page_s_other_runs),
        cmocka_unit_test(an_eigenvalue_not_computed_is_never_printed),
        cmocka_unit_test(a_missing_sweep_is_suggested_to_fit_the_lesson),
        cmocka_unit_test(a_failed_gait_search_runs_from_the_lesson_s_state),
        cmocka_unit_test(a_fixpoint_sweep_continues_from_its_neighbours),
        cmocka_unit_test(the_delay_sweep_finds_the_late_kicks_gaits),
        cmocka_unit_test(a_lone_cell_finds_its_gait_from_a_scaled_start),
        cmocka_unit_test(a_fixpoint_sweep_is_the_same_however_it_is_split),
        cmocka_unit_test(the_best_says_when_it_is_a_tie_or_at_the_edge),
        cmocka_unit_test(a_set_may_name_one_run),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
