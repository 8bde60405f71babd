/* test_lessons.c - what the lessons' texts claim, checked against kick itself,
 * so the curriculum cannot drift from the physics. Every lesson is checked
 * and run (numbers only; lesson 2 also renders its frames). */
#include <dirent.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include <cmocka.h>

#include "common.h"
#include "kick_config.h"

static const char *kick_bin, *src_root;
static char out[256];

static int kick(const char *fmt, ...)
{
    char args[2048], cmd[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(args, sizeof args, fmt, ap);
    va_end(ap);
    snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s --out '%s' >/dev/null 2>&1 </dev/null",
             src_root, kick_bin, args, out);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* The value of KEY in OUT/REL/summary.txt (a static buffer). */
static const char *summary(const char *rel, const char *key)
{
    static char value[512];
    char path[800], line[1024];
    snprintf(path, sizeof path, "%s/%s/summary.txt", out, rel);
    FILE *f = fopen(path, "r");
    if (!f)
        fail_msg("no %s", path);
    size_t kl = strlen(key);
    value[0] = '\0';
    while (fgets(line, sizeof line, f))
        if (!strncmp(line, key, kl) && !strncmp(line + kl, " = ", 3)) {
            snprintf(value, sizeof value, "%s", line + kl + 3);
            value[strcspn(value, "\n")] = '\0';
        }
    fclose(f);
    return value;
}

/* Column COL of row ROW (1 = the first data row) of OUT/REL (a CSV file). */
static double csv(const char *rel, int row, const char *col)
{
    char path[800], line[8192];
    snprintf(path, sizeof path, "%s/%s", out, rel);
    FILE *f = fopen(path, "r");
    if (!f)
        fail_msg("no %s", path);
    int c = -1, r = 0;
    double v = NAN;
    while (fgets(line, sizeof line, f)) {
        char *save = NULL, *tok = strtok_r(line, ",\n", &save);
        for (int i = 0; tok; i++, tok = strtok_r(NULL, ",\n", &save)) {
            if (r == 0 && !strcmp(tok, col))
                c = i;
            if (r == row && i == c)
                v = strtod(tok, NULL);
        }
        if (r == 0 && c < 0)
            fail_msg("%s has no column %s", path, col);
        if (r++ == row)
            break;
    }
    fclose(f);
    return v;
}

/* The smallest value of column COL of OUT/REL (a CSV file). */
static double csv_min(const char *rel, const char *col)
{
    double lo = INFINITY;
    for (int row = 1;; row++) {
        const double v = csv(rel, row, col);
        if (isnan(v))
            return lo;
        lo = fmin(lo, v);
    }
}

/* An edit that swings the leg through the floor (issue 31): the run ends
 * as a fall where the swing foot is KICK_SCUFF_DEPTH l0 (here 5 cm) deep,
 * says so, and records that depth as its lowest point; no row of
 * trajectory.csv is deeper. */
static void check_through_the_floor(const char *rel)
{
    char traj[300];
    snprintf(traj, sizeof traj, "%s/trajectory.csv", rel);
    assert_string_equal(summary(rel, "outcome"), "fell");
    assert_non_null(strstr(summary(rel, "reason"), "the swing foot went through the floor at t = "));
    assert_near(atof(summary(rel, "foot_clearance_min")), -KICK_SCUFF_DEPTH, 1e-9);
    assert_true(csv_min(traj, "foot_y") >= -KICK_SCUFF_DEPTH - 1e-9);
}

/* Row ROW (0: the header) of OUT/REL split at its commas into F (at most
 * N fields); the number of fields, 0 past the end. LINE holds the text. */
static int csv_row(const char *rel, int row, char *line, size_t len, char **f, int n)
{
    char path[2000];
    snprintf(path, sizeof path, "%s/%s", out, rel);
    FILE *in = fopen(path, "r");
    if (!in)
        fail_msg("no %s", path);
    int r = 0, got = 0;
    while (fgets(line, (int)len, in))
        if (r++ == row) {
            line[strcspn(line, "\n")] = '\0';
            for (char *save = NULL, *t = strtok_r(line, ",", &save); t && got < n;
                 t = strtok_r(NULL, ",", &save))
                f[got++] = t;
            break;
        }
    fclose(in);
    return got;
}

static void every_lesson_passes_check(void **state)
{
    (void)state;
    char dir[600];
    snprintf(dir, sizeof dir, "%s/lessons", src_root);
    DIR *d = opendir(dir);
    assert_non_null(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        const char *dot = strrchr(e->d_name, '.');
        if (!dot || strcmp(dot, ".lesson"))
            continue;
        char cmd[1200];
        snprintf(cmd, sizeof cmd, "cd '%s' && '%s' check 'lessons/%s' >/dev/null", src_root,
                 kick_bin, e->d_name);
        if (system(cmd) != 0)
            fail_msg("kick check lessons/%s failed", e->d_name);
        n++;
    }
    closedir(d);
    assert_int_equal(n, 9);
}

/* Lesson 1: "it scuffs near mid-stance, lands after a tiny step and the
 * walker tips back"; with scuffing a fall it ends at the scuff. */
static void lesson1_figure2_start_scuffs_and_tips_back(void **state)
{
    (void)state;
    assert_int_equal(kick("run lessons/01-double-pendulum.lesson --no-frames"), 0);
    assert_string_equal(summary("01-double-pendulum/figure2", "steps"), "1");
    assert_non_null(strstr(summary("01-double-pendulum/figure2", "reason"), "tipped backwards"));
    assert_true(csv("01-double-pendulum/figure2/steps.csv", 1, "step_length") < 0.15);
    assert_string_equal(summary("01-double-pendulum/scuff_is_a_fall", "steps"), "0");
    assert_non_null(strstr(summary("01-double-pendulum/scuff_is_a_fall", "reason"), "scuffed"));
    /* events.backward = allow: the same start rocks back and the run goes on */
    assert_int_equal(kick("run lessons/01-double-pendulum.lesson --run figure2 --no-frames "
                          "--set events.backward=allow"), 0);
    assert_null(strstr(summary("01-double-pendulum/figure2", "reason"), "tipped backwards"));
    assert_true(atof(summary("01-double-pendulum/figure2", "t_end")) > 0.5);
    /* Q3's edit, dphi1 = -1.8: no real step, the swing foot goes under */
    assert_int_equal(kick("run lessons/01-double-pendulum.lesson --run figure2 --no-frames "
                          "--set run.dphi1=-1.8"), 0);
    assert_string_equal(summary("01-double-pendulum/figure2", "steps"), "0");
    check_through_the_floor("01-double-pendulum/figure2");
}

/* Lesson 2: "the strike comes at t = 0.36 s with phi1 = phi2 = -0.20 rad";
 * it also renders its frames (the one lesson CI renders in full). */
static void lesson2_first_step_lands_at_the_mirror_angle(void **state)
{
    (void)state;
    assert_int_equal(kick("run lessons/02-first-step.lesson"), 0);
    assert_near(csv("02-first-step/figure3/steps.csv", 1, "t"), 0.36, 0.01);
    assert_near(csv("02-first-step/figure3/steps.csv", 1, "phi1_pre"), -0.20, 0.002);
    assert_string_equal(summary("02-first-step/figure3", "outcome"), "fell");
    if (KICK_HAVE_RENDER) {
        char path[700];
        snprintf(path, sizeof path, "%s/02-first-step/figure3/slide/frame_00001.png", out);
        FILE *f = fopen(path, "rb");
        assert_non_null(f);
        fclose(f);
    }
    /* the sweep's window (Q2, from the alpha measure): the first strike's
     * post-strike stance angle alpha_1 is within 0.01 rad of the mirror
     * angle 0.2 rad for one run of neighbouring starts, and the starts on
     * either side land short of it and beyond it */
    assert_int_equal(kick("sweep lessons/02-first-step.lesson"), 0);
    int near = 0, first = 0, last = 0, below = 0, above = 0;
    for (int row = 1; row <= 41; row++) {
        const double a = csv("02-first-step/sweep/sweep.csv", row, "alpha_1");
        if (fabs(a - 0.2) < 0.01) {
            near++;
            first = first ? first : row;
            last = row;
        }
        below |= a < 0.19;
        above |= a > 0.21;
    }
    assert_true(near >= 1 && near < 10);
    assert_int_equal(last - first + 1, near);
    assert_true(below && above);
    /* the header's edit dphi1 = -2.3: the stance leg outruns the swing leg,
     * whose foot passes under the floor at mid-stance and stays there */
    assert_int_equal(kick("run lessons/02-first-step.lesson --no-frames --set run.dphi1=-2.3"), 0);
    check_through_the_floor("02-first-step/figure3");
}

/* Lesson 3: every run makes one step and collapses; the elastic strike,
 * whose rebound the pinned foot removes, loses the most. */
static void lesson3_strikes_lose_energy_elastic_most(void **state)
{
    (void)state;
    assert_int_equal(kick("run lessons/03-heel-strike.lesson --no-frames"), 0);
    const char *runs[3] = {"plastic", "figure4", "elastic"};
    double loss[3];
    for (int i = 0; i < 3; i++) {
        char rel[128];
        snprintf(rel, sizeof rel, "03-heel-strike/%s", runs[i]);
        assert_string_equal(summary(rel, "steps"), "1");
        assert_string_equal(summary(rel, "outcome"), "fell");
        snprintf(rel, sizeof rel, "03-heel-strike/%s/steps.csv", runs[i]);
        loss[i] = csv(rel, 1, "impact_loss");
        assert_true(loss[i] > 2.0); /* most of the 3.54 J */
    }
    assert_true(loss[2] > loss[1] && loss[1] > loss[0]);
}

/* Lesson 4: the paper's Figure 5 setting falls after one step; the paper's
 * biped with a push-off, a hip spring and a shortening swing leg walks its
 * 30 steps on a stable gait, with steps of 0.25 m or more (1 m legs), its
 * swing foot at least 2 cm above the floor under the hip (and never below
 * it: scuffing = fall), putting back what it loses. */
static void lesson4_paper_setting_falls_and_the_kicked_walker_walks_30_steps(void **state)
{
    (void)state;
    assert_int_equal(kick("run lessons/04-actuated-gait.lesson --no-frames"), 0);
    assert_string_equal(summary("04-actuated-gait/paper_figure5", "outcome"), "fell");
    assert_string_equal(summary("04-actuated-gait/paper_figure5", "steps"), "1");
    const char *r = "04-actuated-gait/pushed_off";
    assert_string_equal(summary(r, "outcome"), "walking");
    assert_string_equal(summary(r, "steps"), "30");
    double mean = 0.0;
    for (int row = 21; row <= 30; row++)
        mean += csv("04-actuated-gait/pushed_off/steps.csv", row, "step_length") / 10.0;
    assert_true(mean >= 0.25);
    const double w = csv("04-actuated-gait/pushed_off/steps.csv", 30, "actuator_work");
    const double l = csv("04-actuated-gait/pushed_off/steps.csv", 30, "impact_loss");
    assert_near(w, l, 1e-3 * l);
    /* the swing foot's height where it passes under the hip, every step */
    char path[800], line[4096];
    snprintf(path, sizeof path, "%s/%s/trajectory.csv", out, r);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    int step = -1, crossings = 0;
    double prev_dx = NAN, clearance_min = INFINITY;
    while (fgets(line, sizeof line, f)) {
        double v[13];
        if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1],
                   &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8], &v[9], &v[10], &v[11],
                   &v[12]) != 13)
            continue;
        const double dx = v[10] - v[8]; /* foot_x - hip_x */
        if ((int)v[1] != step) {
            step = (int)v[1];
            prev_dx = NAN;
        }
        if (step >= 1 && prev_dx < 0 && dx >= 0) { /* forward +x: behind, then ahead */
            clearance_min = fmin(clearance_min, v[11]);
            crossings++;
        }
        prev_dx = dx;
    }
    fclose(f);
    assert_true(crossings >= 25);
    assert_true(clearance_min >= 0.02);
    assert_int_equal(kick("fixpoint lessons/04-actuated-gait.lesson --run pushed_off"), 0);
    assert_near(csv("04-actuated-gait/pushed_off/fixpoint.csv", 1, "stable"), 1, 0);
    assert_true(csv("04-actuated-gait/pushed_off/fixpoint.csv", 1, "lambda_max") < 0.6);
}

/* Column NAME's index in the header LINE (comma-separated), -1 when absent. */
static int header_column(const char *line, const char *name)
{
    const size_t n = strlen(name);
    int i = 0;
    for (const char *c = line; *c; i++) {
        const size_t len = strcspn(c, ",\n");
        if (len == n && !strncmp(c, name, n))
            return i;
        c += len;
        if (*c == ',')
            c++;
        else
            break;
    }
    return -1;
}

/* Lesson 4's gait rocks back (issue 31 item 6): for about a third of each
 * step the stance leg rotates backwards (dphi1 > 0, up to +0.63 rad/s) and
 * the hip moves back about 6 cm. steps.csv's rock_back_share and
 * rock_back_distance (from the roots of dphi1 and of the hip's velocity)
 * agree with trajectory.csv sampled every 1/2400 s: the share within two
 * samples, the distance (the hip's backward travel along the walking
 * direction, whichever way x points) within 1e-5 m; summary.txt's
 * rock_back_share is the run's, its rock_back_distance the steps' mean. */
static void lesson4_the_gait_rocks_back_a_third_of_each_step(void **state)
{
    (void)state;
    enum { STEPS = 4 };
    const double dt = 1.0 / 2400.0;
    assert_int_equal(kick("run lessons/04-actuated-gait.lesson --run pushed_off --no-frames "
                          "--set render.fps=240 --set render.slowdown=10 --set run.steps=%d",
                          STEPS),
                     0);
    const char *r = "04-actuated-gait/pushed_off";
    assert_string_equal(summary(r, "steps"), "4");
    char path[800], line[4096];
    snprintf(path, sizeof path, "%s/%s/trajectory.csv", out, r);
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    const int c_t = header_column(line, "t"), c_step = header_column(line, "step");
    const int c_w = header_column(line, "dphi1"), c_x = header_column(line, "hip_x");
    assert_true(c_t >= 0 && c_step >= 0 && c_w >= 0 && c_x >= 0);
    /* per step: time with dphi1 > 0 (crossings interpolated), the hip's
     * moves +x and -x (which one is back is the walking direction's) */
    double back_time[STEPS] = {0}, plus_x[STEPS] = {0}, minus_x[STEPS] = {0};
    double w_max = -INFINITY, x_first = NAN, x_last = NAN;
    double pt = NAN, pw = NAN, px = NAN;
    int pstep = -1;
    while (fgets(line, sizeof line, f)) {
        double v[16];
        int n = 0;
        for (char *save = NULL, *tok = strtok_r(line, ",\n", &save); tok && n < 16;
             tok = strtok_r(NULL, ",\n", &save))
            v[n++] = strtod(tok, NULL);
        assert_true(n > c_x && n > c_w);
        const double t = v[c_t], w = v[c_w], x = v[c_x];
        const int step = (int)v[c_step];
        if (isnan(x_first))
            x_first = x;
        x_last = x;
        if (step == pstep && step < STEPS) {
            const double h = t - pt;
            if (pw > 0.0 && w > 0.0)
                back_time[step] += h;
            else if (pw > 0.0 || w > 0.0) /* a crossing: the part with dphi1 > 0 */
                back_time[step] += h * fmax(pw, w) / fabs(w - pw);
            if (x > px)
                plus_x[step] += x - px;
            else
                minus_x[step] += px - x;
            if (w > w_max)
                w_max = w;
        }
        pt = t;
        pw = w;
        px = x;
        pstep = step;
    }
    fclose(f);
    const int forward_is_plus = x_last > x_first;
    double t_prev = 0.0, mean = 0.0;
    for (int k = 0; k < STEPS; k++) {
        const double t_strike = csv("04-actuated-gait/pushed_off/steps.csv", k + 1, "t");
        const double dur = t_strike - t_prev;
        const double share = csv("04-actuated-gait/pushed_off/steps.csv", k + 1, "rock_back_share");
        const double dist = csv("04-actuated-gait/pushed_off/steps.csv", k + 1,
                                "rock_back_distance");
        const double back = forward_is_plus ? minus_x[k] : plus_x[k];
        print_message("step %d: rock_back_share %.6f (samples %.6f), rock_back_distance "
                      "%.6f m (samples %.6f m)\n",
                      k + 1, share, back_time[k] / dur, dist, back);
        assert_true(share > 0.30 && share < 0.40);
        assert_near(share, back_time[k] / dur, 2.0 * dt / dur);
        assert_true(dist > 0.05 && dist < 0.08);
        assert_near(dist, back, 1e-5);
        mean += dist / STEPS;
        t_prev = t_strike;
    }
    assert_true(w_max > 0.6 && w_max < 0.65);
    assert_near(atof(summary(r, "rock_back_distance")), mean, 1e-8);
    assert_near(atof(summary(r, "rock_back_share")),
                atof(summary(r, "rock_back_time")) / atof(summary(r, "t_end")), 1e-8);
    assert_near(atof(summary(r, "rock_back_share")),
                csv("04-actuated-gait/pushed_off/steps.csv", 1, "rock_back_share"), 1e-6);
}

/* Lesson 5: with a scuff a fall, the hip-heavy biped walks on a bump that
 * lengthens the new stance leg early in the step: its swing foot stays
 * clear of the floor (at least 5 mm), stable gaits need the bump to start
 * 0.15 to 0.45 s after the strike, lengthening both legs or the swing leg
 * gives no gait at any delay, and the paper's sine keeps nothing walking. */
static void lesson5_sweeps_answer_when_and_where(void **state)
{
    (void)state;
    assert_int_equal(kick("run lessons/05-when-and-where.lesson --run gait --no-frames"), 0);
    assert_string_equal(summary("05-when-and-where/gait", "events.scuffing"), "fall");
    assert_string_equal(summary("05-when-and-where/gait", "steps"), "30");
    assert_true(atof(summary("05-when-and-where/gait", "foot_clearance_min")) > 0.005);
    assert_int_equal(kick("sweep lessons/05-when-and-where.lesson --sweep delay_amplitude"), 0);
    int stable = 0;
    for (int row = 1; row <= 21 * 16; row++) {
        const char *f = "05-when-and-where/sweep-delay_amplitude/sweep.csv";
        double lm = csv(f, row, "lambda_max");
        if (lm < 1) {
            stable++;
            assert_true(csv(f, row, "actuation.delay") >= 0.15 - 1e-9);
            assert_true(csv(f, row, "actuation.delay") <= 0.45 + 1e-9);
        }
    }
    assert_true(stable >= 50);
    assert_int_equal(kick("sweep lessons/05-when-and-where.lesson --sweep legs"), 0);
    const char *legs = "05-when-and-where/sweep-legs/sweep.csv";
    int gaits[3] = {0, 0, 0}; /* both, stance, swing: rows cycle through them along x */
    for (int row = 1; row <= 3 * 11; row++)
        gaits[(row - 1) % 3] += !isnan(csv(legs, row, "lambda_max"));
    assert_int_equal(gaits[0], 0);
    assert_true(gaits[1] >= 2);
    assert_int_equal(gaits[2], 0);
    assert_true(csv(legs, 3 * 3 + 2, "lambda_max") < 1); /* stance at 0.3 s */
    assert_int_equal(kick("sweep lessons/05-when-and-where.lesson --sweep sine"), 0);
    for (int row = 1; row <= 100; row++)
        assert_true(csv("05-when-and-where/sweep-sine/sweep.csv", row, "steps") < 30);
}

/* The period of the stance angles alpha_1..alpha_16 in row ROW of the
 * sweep F: the smallest P of 1, 2, 4, 8 with alpha_k = alpha_{k+P} (within
 * 1e-5 rad, far below the 1e-3 rad between the branches), 0 when none is
 * (the strides do not repeat within 16). */
static int alpha_period(const char *f, int row)
{
    double a[17];
    for (int k = 1; k <= 16; k++) {
        char col[16];
        snprintf(col, sizeof col, "alpha_%d", k);
        a[k] = csv(f, row, col);
    }
    for (int p = 1; p <= 8; p *= 2) {
        int repeats = 1;
        for (int k = 1; k + p <= 16; k++)
            if (!(fabs(a[k] - a[k + p]) < 1e-5))
                repeats = 0;
        if (repeats)
            return p;
    }
    return 0;
}

/* Lesson 6: kick fixpoint agrees with Garcia et al. (alpha 0.20031, rate
 * -0.19983, stable), and the slope sweep, each slope continued from the
 * one before it, shows what Garcia et al. report: period one below 0.015,
 * period two at 0.016, four at 0.018, eight at 0.0182, strides that never
 * repeat from 0.0184 through 0.0190, a fall at 0.0192. */
static void lesson6_agrees_with_garcia_and_doubles_its_period(void **state)
{
    (void)state;
    assert_int_equal(kick("fixpoint lessons/06-downhill.lesson --run gait"), 0);
    assert_near(csv("06-downhill/gait/fixpoint.csv", 1, "alpha"), 0.20031, 1e-5);
    assert_near(csv("06-downhill/gait/fixpoint.csv", 1, "dphi1"), -0.19983, 1e-5);
    assert_near(csv("06-downhill/gait/fixpoint.csv", 1, "stable"), 1, 0);
    /* kick run replaces the run's folder but keeps what kick fixpoint wrote */
    assert_int_equal(kick("run lessons/06-downhill.lesson --no-frames"), 0);
    assert_near(csv("06-downhill/gait/fixpoint.csv", 1, "alpha"), 0.20031, 1e-5);
    if (KICK_HAVE_RENDER) { /* ... and the fixpoint.png beside it */
        char path[700];
        snprintf(path, sizeof path, "%s/06-downhill/gait/fixpoint.png", out);
        FILE *png = fopen(path, "rb");
        assert_non_null(png);
        fclose(png);
    }
    assert_string_equal(summary("06-downhill/gait", "steps"), "20");
    assert_int_equal(kick("sweep lessons/06-downhill.lesson"), 0);
    const char *f = "06-downhill/sweep/sweep.csv";
    /* row r is slope 0.010 + 0.0002 (r - 1) */
    static const struct {
        int row;
        double slope;
        int period; /* 0: irregular */
    } expect[] = {
        {21, 0.014, 1}, {31, 0.016, 2}, {41, 0.018, 4}, {42, 0.0182, 8}, {43, 0.0184, 0},
        {44, 0.0186, 0}, {45, 0.0188, 0}, {46, 0.019, 0},
    };
    for (size_t k = 0; k < sizeof expect / sizeof expect[0]; k++) {
        assert_near(csv(f, expect[k].row, "model.slope"), expect[k].slope, 1e-9);
        assert_near(csv(f, expect[k].row, "steps"), 200, 0);
        if (alpha_period(f, expect[k].row) != expect[k].period)
            fail_msg("slope %g: period %d, expected %d", expect[k].slope,
                     alpha_period(f, expect[k].row), expect[k].period);
    }
    /* period two's branches are far apart; the walker falls at 0.0192 */
    assert_true(fabs(csv(f, 31, "alpha_1") - csv(f, 31, "alpha_2")) > 0.005);
    assert_near(csv(f, 47, "model.slope"), 0.0192, 1e-9);
    assert_true(csv(f, 47, "steps") < 200);
    if (KICK_HAVE_RENDER) {
        char path[700];
        snprintf(path, sizeof path, "%s/06-downhill/sweep/sweep.png", out);
        FILE *png = fopen(path, "rb");
        assert_non_null(png);
        fclose(png);
    }
}

/* Lesson 7: the printed equations fall before any step; the derived ones
 * make the symmetric step. */
static void lesson7_printed_equations_fall_derived_step(void **state)
{
    (void)state;
    assert_int_equal(kick("run lessons/07-reading-critically.lesson --no-frames"), 0);
    assert_string_equal(summary("07-reading-critically/printed", "steps"), "0");
    assert_string_equal(summary("07-reading-critically/printed", "outcome"), "fell");
    assert_true(atof(summary("07-reading-critically/printed", "t_end")) < 0.3);
    assert_string_equal(summary("07-reading-critically/derived", "steps"), "1");
}

static int setup(void **state)
{
    (void)state;
    kick_bin = getenv("KICK_BIN");
    src_root = getenv("KICK_SOURCE_ROOT");
    if (!kick_bin || !src_root)
        return -1;
    snprintf(out, sizeof out, "/tmp/kick-lessons-XXXXXX");
    return mkdtemp(out) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", out);
    return system(cmd) == 0 ? 0 : -1;
}

/* Lesson 8: the same gait for both timings, the push after the strike
 * costing 4 cos^4(alpha) times the push before it; P = M v tan(alpha). */
static void lesson8_push_before_the_strike_costs_four_cos4_less(void **state)
{
    (void)state;
    assert_int_equal(kick("fixpoint lessons/08-push-off.lesson"), 0);
    const char *b = "08-push-off/before/fixpoint.csv", *a = "08-push-off/after/fixpoint.csv";
    const double alpha = csv(b, 1, "alpha");
    assert_near(csv(a, 1, "alpha"), alpha, 1e-6);
    assert_near(csv(a, 1, "speed"), csv(b, 1, "speed"), 1e-6);
    assert_near(0.0428, fabs(csv(b, 1, "dphi1")) * tan(alpha), 1e-5);
    assert_int_equal(kick("run lessons/08-push-off.lesson --no-frames"), 0);
    const double wb = csv("08-push-off/before/steps.csv", 5, "actuator_work");
    const double wa = csv("08-push-off/after/steps.csv", 5, "actuator_work");
    assert_near(wa / wb, 4 * pow(cos(alpha), 4), 1e-4);
    /* before the strike: the push's work is what the strike takes */
    assert_near(csv("08-push-off/before/steps.csv", 5, "impact_loss"), wb, 1e-6 * wb);
    /* one sweep over impulse x timing (rows 1-8 before, 9-16 after): at every
     * impulse the same speed, and the push after costs more */
    assert_int_equal(kick("sweep lessons/08-push-off.lesson"), 0);
    const char *sw = "08-push-off/sweep/sweep.csv";
    for (int row = 1; row <= 8; row++) {
        assert_near(csv(sw, row + 8, "pushoff.impulse"), csv(sw, row, "pushoff.impulse"), 1e-12);
        assert_near(csv(sw, row + 8, "speed"), csv(sw, row, "speed"), 1e-6);
        assert_true(csv(sw, row + 8, "cost_of_transport")
                    > 3.0 * csv(sw, row, "cost_of_transport"));
    }
}

/* Lesson 9: open loop the gait is unstable and the steps alternate; the
 * feedback makes the same gait stable and the steps settle. */
static void lesson9_feedback_makes_the_unstable_gait_stable(void **state)
{
    (void)state;
    assert_int_equal(kick("fixpoint lessons/09-feedback.lesson"), 0);
    const char *o = "09-feedback/open_loop/fixpoint.csv", *f = "09-feedback/feedback/fixpoint.csv";
    assert_near(csv(o, 1, "stable"), 0, 0);
    assert_true(csv(o, 1, "lambda_max") > 1.1);
    assert_near(csv(f, 1, "stable"), 1, 0);
    assert_true(csv(f, 1, "lambda_max") < 0.75);
    assert_near(csv(f, 1, "alpha"), csv(o, 1, "alpha"), 1e-7);
    assert_int_equal(kick("run lessons/09-feedback.lesson --no-frames"), 0);
    const char *so = "09-feedback/open_loop/steps.csv", *sf = "09-feedback/feedback/steps.csv";
    assert_true(fabs(csv(so, 30, "step_length") - csv(so, 29, "step_length")) > 0.01);
    assert_true(fabs(csv(sf, 30, "step_length") - csv(sf, 29, "step_length")) < 1e-6);
    /* the gain sweep: unstable at gain 0 (row 5), stable from 2e-7 (row 7) on */
    assert_int_equal(kick("sweep lessons/09-feedback.lesson"), 0);
    const char *g = "09-feedback/sweep-gain/sweep.csv";
    assert_near(csv(g, 5, "feedback.gain_dphi1"), 0.0, 1e-12);
    assert_near(csv(g, 5, "lambda_max"), csv(o, 1, "lambda_max"), 1e-3);
    assert_true(csv(g, 6, "lambda_max") > 1.0);
    for (int row = 7; row <= 17; row++)
        assert_true(csv(g, row, "lambda_max") < 1.0);
    /* both moduli: two real eigenvalues apart below 4e-7 (row 9), a complex
     * pair of one modulus from there on */
    for (int row = 1; row <= 8; row++)
        assert_true(csv(g, row, "lambda_2") < csv(g, row, "lambda_max") - 0.1);
    for (int row = 9; row <= 17; row++)
        assert_near(csv(g, row, "lambda_2"), csv(g, row, "lambda_max"), 1e-9);
    /* the basins: open loop no start settles onto the gait, with feedback many do,
     * and more starts keep walking */
    int walk[2] = {0, 0}, settled[2] = {0, 0};
    for (int k = 0; k < 2; k++) {
        const char *b = k ? "09-feedback/sweep-basin_feedback/sweep.csv"
                          : "09-feedback/sweep-basin_open/sweep.csv";
        for (int row = 1; row <= 96; row++) {
            walk[k] += csv(b, row, "steps") == 30;
            settled[k] += csv(b, row, "settled") == 1;
        }
    }
    assert_int_equal(settled[0], 0);
    assert_true(settled[1] >= 20);
    assert_true(walk[1] > 2 * walk[0]);
}

/* Lesson 9's steps.csv records the torque its feedback sets after each
 * strike (issue 31): a column feedback_hip_torque (after the work_
 * columns), gain_dphi1 x (dphi1 after the strike - the open-loop gait's),
 * 5e-7 N m per rad/s, to
 * the 12 digits of the rates and the gait's own tolerance (its rates found
 * to 1e-9 of each other: 5e-16 N m of torques of 1e-11 N m); the run
 * without feedback has no such column. */
static void lesson9_steps_record_the_torque_feedback_sets(void **state)
{
    (void)state;
    assert_int_equal(kick("fixpoint lessons/09-feedback.lesson --run open_loop"), 0);
    assert_int_equal(kick("run lessons/09-feedback.lesson --no-frames"), 0);
    const char *sf = "09-feedback/feedback/steps.csv", *so = "09-feedback/open_loop/steps.csv";
    const double target = csv("09-feedback/open_loop/fixpoint.csv", 1, "dphi1");
    char head[4096], *h[64];
    const int nh = csv_row(sf, 0, head, sizeof head, h, 64);
    /* after the work_ columns, before the rock_back ones (appended later) */
    assert_true(nh >= 3);
    assert_string_equal(h[nh - 3], "feedback_hip_torque");
    assert_string_equal(h[nh - 2], "rock_back_share");
    assert_string_equal(h[nh - 1], "rock_back_distance");
    const int no = csv_row(so, 0, head, sizeof head, h, 64);
    for (int i = 0; i < no; i++)
        assert_null(strstr(h[i], "feedback"));
    double lo = INFINITY, hi = -INFINITY;
    for (int row = 1; row <= 30; row++) {
        const double v = csv(sf, row, "feedback_hip_torque");
        const double want = 5e-7 * (csv(sf, row, "dphi1_post") - target);
        if (!(fabs(v - want) <= 1e-15))
            fail_msg("row %d: feedback_hip_torque %.12g N m, gain x error %.12g", row, v, want);
        lo = fmin(lo, v);
        hi = fmax(hi, v);
    }
    assert_true(hi - lo > 1e-11); /* it does change from strike to strike */
}

/* Every lesson's every run: summary.txt's totals balance, energy_end -
 * energy_start = actuator_work - impact_loss (the pushes and an unfinished
 * last step included), to what the integrator's rtol = 1e-9 and the
 * summary's nine digits allow over 30 steps (2e-6 J); except the printed
 * equations, which are not energy-consistent (lesson 7's point): they miss
 * by joules. */
static void every_runs_energy_ledger_balances(void **state)
{
    (void)state;
    static const char *const lessons[] = {
        "01-double-pendulum", "02-first-step", "03-heel-strike", "04-actuated-gait",
        "05-when-and-where", "06-downhill", "07-reading-critically", "08-push-off",
        "09-feedback"};
    int runs = 0;
    for (size_t k = 0; k < sizeof lessons / sizeof lessons[0]; k++) {
        assert_int_equal(kick("run lessons/%s.lesson --no-frames", lessons[k]), 0);
        char dir[600];
        snprintf(dir, sizeof dir, "%s/%s", out, lessons[k]);
        DIR *d = opendir(dir);
        assert_non_null(d);
        struct dirent *e;
        while ((e = readdir(d))) {
            char rel[700], path[1400];
            snprintf(rel, sizeof rel, "%s/%s", lessons[k], e->d_name);
            snprintf(path, sizeof path, "%s/%s/summary.txt", out, rel);
            FILE *f = fopen(path, "r");
            if (!f)
                continue;
            fclose(f);
            const double e0 = atof(summary(rel, "energy_start"));
            const double e1 = atof(summary(rel, "energy_end"));
            const double w = atof(summary(rel, "actuator_work"));
            const double l = atof(summary(rel, "impact_loss"));
            const double miss = (e1 - e0) - (w - l);
            if (!strcmp(summary(rel, "model.equations"), "paper"))
                assert_true(fabs(miss) > 1.0);
            else if (!(fabs(miss) <= 2e-6))
                fail_msg("%s: energy_end - energy_start - (work - loss) = %g J", rel, miss);
            runs++;
        }
        closedir(d);
    }
    assert_int_equal(runs, 19);
}

/* Every lesson's every run: steps.csv has one work_<drive> column per drive
 * that works (issue 31), and in every row they add up to actuator_work to
 * the rounding of their twelve printed digits (each value within 5e-12 of
 * itself, so the sum within 5e-12 of the values' sizes); summary.txt's
 * work_<drive> add up to its actuator_work to its nine digits (5e-9). A
 * run whose drives did work has at least one such column. */
static void every_runs_work_adds_up_by_drive(void **state)
{
    (void)state;
    static const char *const lessons[] = {
        "01-double-pendulum", "02-first-step", "03-heel-strike", "04-actuated-gait",
        "05-when-and-where", "06-downhill", "07-reading-critically", "08-push-off",
        "09-feedback"};
    int runs = 0, with_work = 0;
    for (size_t k = 0; k < sizeof lessons / sizeof lessons[0]; k++) {
        assert_int_equal(kick("run lessons/%s.lesson --no-frames", lessons[k]), 0);
        char dir[600];
        snprintf(dir, sizeof dir, "%s/%s", out, lessons[k]);
        DIR *d = opendir(dir);
        assert_non_null(d);
        struct dirent *e;
        while ((e = readdir(d))) {
            char rel[700], steps[800], head[4096], line[4096], *h[64], *f[64];
            snprintf(rel, sizeof rel, "%s/%s", lessons[k], e->d_name);
            snprintf(steps, sizeof steps, "%s/steps.csv", rel);
            char probe[2000];
            snprintf(probe, sizeof probe, "%s/%s", out, steps);
            FILE *pf = fopen(probe, "r");
            if (!pf)
                continue;
            fclose(pf);
            runs++;
            const int nh = csv_row(steps, 0, head, sizeof head, h, 64);
            int aw = -1, cols[8], nw = 0;
            for (int i = 0; i < nh; i++) {
                if (!strcmp(h[i], "actuator_work"))
                    aw = i;
                if (!strncmp(h[i], "work_", 5) && nw < 8)
                    cols[nw++] = i;
            }
            assert_true(aw >= 0);
            double total = atof(summary(rel, "actuator_work")), named = 0.0, size = fabs(total);
            for (int i = 0; i < nw; i++) {
                char key[80];
                snprintf(key, sizeof key, "%s", h[cols[i]]);
                named += atof(summary(rel, key));
                size += fabs(atof(summary(rel, key)));
            }
            if (!(fabs(named - total) <= 5e-9 * size))
                fail_msg("%s: summary's work_ add up to %.9g J, actuator_work %.9g J", rel,
                         named, total);
            if (total != 0.0)
                assert_true(nw >= 1);
            with_work += nw >= 1;
            for (int row = 1; csv_row(steps, row, line, sizeof line, f, 64) == nh; row++) {
                double sum = 0.0, size = fabs(atof(f[aw]));
                for (int i = 0; i < nw; i++) {
                    sum += atof(f[cols[i]]);
                    size += fabs(atof(f[cols[i]]));
                }
                if (!(fabs(sum - atof(f[aw])) <= 5e-12 * size))
                    fail_msg("%s row %d: work_ columns add up to %.17g J, actuator_work %s J",
                             steps, row, sum, f[aw]);
            }
        }
        closedir(d);
    }
    assert_int_equal(runs, 19); /* as every_runs_energy_ledger_balances counts */
    print_message("%d of %d runs have drives' work on record\n", with_work, runs);
    assert_true(with_work >= 6);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_lesson_passes_check),
        cmocka_unit_test(lesson1_figure2_start_scuffs_and_tips_back),
        cmocka_unit_test(lesson2_first_step_lands_at_the_mirror_angle),
        cmocka_unit_test(lesson3_strikes_lose_energy_elastic_most),
        cmocka_unit_test(lesson4_paper_setting_falls_and_the_kicked_walker_walks_30_steps),
        cmocka_unit_test(lesson4_the_gait_rocks_back_a_third_of_each_step),
        cmocka_unit_test(lesson5_sweeps_answer_when_and_where),
        cmocka_unit_test(lesson6_agrees_with_garcia_and_doubles_its_period),
        cmocka_unit_test(lesson7_printed_equations_fall_derived_step),
        cmocka_unit_test(lesson8_push_before_the_strike_costs_four_cos4_less),
        cmocka_unit_test(lesson9_feedback_makes_the_unstable_gait_stable),
        cmocka_unit_test(lesson9_steps_record_the_torque_feedback_sets),
        cmocka_unit_test(every_runs_energy_ledger_balances),
        cmocka_unit_test(every_runs_work_adds_up_by_drive),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
