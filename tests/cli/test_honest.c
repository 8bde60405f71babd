/* test_honest.c - issue 31's analysis side, as a user meets it: what kick
 * says is what happened. A command that refreshes one run keeps what the
 * lesson page knows of the others; a failed gait search starts the run
 * from the lesson's state and says so; a sweep tells "no gait found from N
 * starts" from "converged to a gait"; an eigenvalue that was not computed
 * is never printed; a --set may name one run. */
#include <math.h>

#include "kick_config.h"

#include "helpers.h"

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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(refreshing_one_run_keeps_the_page_s_other_runs),
        cmocka_unit_test(an_eigenvalue_not_computed_is_never_printed),
        cmocka_unit_test(a_missing_sweep_is_suggested_to_fit_the_lesson),
        cmocka_unit_test(a_failed_gait_search_runs_from_the_lesson_s_state),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
