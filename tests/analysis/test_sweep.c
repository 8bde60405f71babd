/* test_sweep.c - sweeps: the grid against its cells run one by one, the
 * same numbers whatever the number of jobs, shards merged equal to the
 * whole, and the fixpoint command's file. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "common.h"
#include "kick_config.h"

#include "cli/commands.h"
#include "analysis/fixpoint.h"
#include "analysis/sweep.h"
#include "io/lesson_file.h"
#include "lesson/lesson.h"
#include "sim/sim.h"

static char *source_path(const char *rel)
{
    static char buf[8][4096];
    static int k = 0;
    const char *root = getenv("KICK_SOURCE_ROOT");
    char *b = buf[k++ % 8];
    snprintf(b, 4096, "%s/%s", root ? root : ".", rel);
    return b;
}

static char *read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (s && fread(s, 1, (size_t)n, f) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s)
        s[n] = '\0';
    fclose(f);
    return s;
}

static char *temp_dir(void)
{
    static char t[8][64];
    static int k = 0;
    char *d = t[k++ % 8];
    snprintf(d, 64, "/tmp/kick-test-sweep-XXXXXX");
    assert_non_null(mkdtemp(d));
    return d;
}

static void remove_tree(const char *d)
{
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", d);
    if (system(cmd) != 0)
        print_message("could not remove %s\n", d);
}

static int sweep_cmd(const char *out, const char *a1, const char *a2)
{
    char *argv[8];
    int argc = 0;
    argv[argc++] = source_path("tests/analysis/sweep-small.lesson");
    argv[argc++] = (char *)"--out";
    argv[argc++] = (char *)out;
    if (a1)
        argv[argc++] = (char *)a1;
    if (a2)
        argv[argc++] = (char *)a2;
    argv[argc] = NULL;
    return kick_cmd_sweep(argc, argv);
}

static char *sweep_csv(const char *out)
{
    char p[4096];
    snprintf(p, sizeof p, "%s/sweep-small/sweep/sweep.csv", out);
    return read_file(p);
}

static void load(struct kick_lesson *L)
{
    struct kick_diags d = {0};
    int rc = kick_lesson_load(source_path("tests/analysis/sweep-small.lesson"), L, &d);
    kick_diags_print(&d, stderr);
    kick_diags_free(&d);
    assert_int_equal(rc, 0);
    assert_true(L->n_sweeps > 0 && L->sweeps[0].present);
}

static void num_text(char *b, size_t n, double v)
{
    if (isnan(v))
        snprintf(b, n, "nan");
    else
        snprintf(b, n, "%.17g", v);
}

/* sweep.csv holds, row by row, what running each cell by hand gives. */
static void grid_matches_cells(void **state)
{
    (void)state;
    struct kick_lesson L;
    load(&L);
    const char *out = temp_dir();
    assert_int_equal(sweep_cmd(out, "--jobs", "2"), 0);
    char *csv = sweep_csv(out);
    assert_non_null(csv);

    const struct kick_sweep *sw = &L.sweeps[0];
    const struct kick_params *base = &L.runs[0].params;
    const int nx = sw->axis[0].count, ny = sw->axis[1].count;
    char *line = strtok(csv, "\n");
    assert_non_null(line);
    assert_string_equal(line, "model.slope,run.dphi1,steps,outcome,speed,step_length,"
                              "energy_per_step,cost_of_transport,lambda_max,"
                              "alpha_1,alpha_2,alpha_3,alpha_4,alpha_5,alpha_6,alpha_7,"
                              "alpha_8,alpha_9,alpha_10,alpha_11,alpha_12,alpha_13,"
                              "alpha_14,alpha_15,alpha_16");
    int walking = 0, fell = 0;
    for (int iy = 0; iy < ny; iy++)
        for (int ix = 0; ix < nx; ix++) {
            char xs[64], ys[64], err[256];
            struct kick_params p = *base;
            assert_int_equal(kick_lesson_sweep_axis_format(&sw->axis[0], ix, xs, sizeof xs), 0);
            assert_int_equal(kick_lesson_sweep_axis_format(&sw->axis[1], iy, ys, sizeof ys), 0);
            assert_int_equal(kick_params_set(&p, "model", "slope", xs, err, sizeof err), 0);
            assert_int_equal(kick_params_set(&p, "run", "dphi1", ys, err, sizeof err), 0);

            struct kick_trajectory tr;
            const struct kick_sim_options o = {.record_samples = 0};
            assert_int_equal(kick_simulate(&p, &o, &tr), 0);
            const size_t n = tr.n_strikes;
            double len = 0, loss = 0;
            for (size_t k = 0; k < n; k++) {
                len += tr.strikes[k].step_length;
                loss += tr.strikes[k].impact_loss;
            }
            const double w = (p.model.hip_mass + 2 * p.model.foot_mass) * p.model.gravity;
            const double vals[5] = {
                n ? tr.distance / tr.strikes[n - 1].t : NAN, n ? len / n : NAN,
                n ? loss / n : NAN, tr.distance > 0 ? tr.actuator_work / (w * tr.distance) : NAN,
                NAN};
            struct kick_fixpoint fp;
            double lam = kick_fixpoint_find(&p, NULL, &fp) == 0 ? fp.lambda_max : NAN;

            char want[4096], b[64];
            int k = snprintf(want, sizeof want, "%s,%s,%zu,%s", xs, ys, n,
                             kick_outcome_name(tr.outcome));
            for (int v = 0; v < 4; v++) {
                num_text(b, sizeof b, vals[v]);
                k += snprintf(want + k, sizeof want - (size_t)k, ",%s", b);
            }
            num_text(b, sizeof b, lam);
            k += snprintf(want + k, sizeof want - (size_t)k, ",%s", b);
            const size_t na = n < 16 ? n : 16;
            for (size_t a = 0; a < 16; a++) {
                num_text(b, sizeof b, a < na ? tr.strikes[n - na + a].post.phi1 : NAN);
                k += snprintf(want + k, sizeof want - (size_t)k, ",%s", b);
            }
            line = strtok(NULL, "\n");
            assert_non_null(line);
            assert_string_equal(line, want);
            if (tr.outcome == KICK_OUTCOME_WALKING)
                walking++;
            else
                fell++;
            kick_trajectory_free(&tr);
        }
    assert_null(strtok(NULL, "\n"));
    print_message("%d cells walking, %d fell\n", walking, fell);
    assert_true(walking > 0); /* the grid is not all one kind */
    free(csv);
    kick_lesson_free(&L);
    remove_tree(out);
}

/* --jobs 1 and --jobs 2 write the same bytes; so do the results in memory. */
static void jobs_do_not_matter(void **state)
{
    (void)state;
    const char *o1 = temp_dir(), *o2 = temp_dir();
    assert_int_equal(sweep_cmd(o1, "--jobs", "1"), 0);
    assert_int_equal(sweep_cmd(o2, "--jobs", "2"), 0);
    char *a = sweep_csv(o1), *b = sweep_csv(o2);
    assert_non_null(a);
    assert_non_null(b);
    assert_string_equal(a, b);
    free(a);
    free(b);

    struct kick_lesson L;
    struct kick_sweep_result r1, r2;
    char err[256];
    load(&L);
    assert_int_equal(kick_sweep_prepare(&L.sweeps[0], &L.runs[0].params, "gait", &r1, err,
                                        sizeof err), 0);
    assert_int_equal(kick_sweep_prepare(&L.sweeps[0], &L.runs[0].params, "gait", &r2, err,
                                        sizeof err), 0);
    const struct kick_sweep_options j1 = {.jobs = 1}, j2 = {.jobs = 2};
    assert_int_equal(kick_sweep_compute(&r1, &L.runs[0].params, &j1, err, sizeof err), 0);
    assert_int_equal(kick_sweep_compute(&r2, &L.runs[0].params, &j2, err, sizeof err), 0);
    for (size_t i = 0; i < r1.n_cells; i++) {
        const struct kick_sweep_cell *c1 = &r1.cells[i], *c2 = &r2.cells[i];
        assert_int_equal(c1->status, c2->status);
        assert_int_equal(c1->outcome, c2->outcome);
        assert_int_equal(c1->steps, c2->steps);
        assert_int_equal(c1->n_alpha, c2->n_alpha);
        const double *d1[] = {&c1->lambda_max, &c1->speed, &c1->step_length,
                              &c1->energy_per_step, &c1->cost_of_transport};
        const double *d2[] = {&c2->lambda_max, &c2->speed, &c2->step_length,
                              &c2->energy_per_step, &c2->cost_of_transport};
        for (int k = 0; k < 5; k++)
            assert_memory_equal(d1[k], d2[k], sizeof(double));
        assert_memory_equal(c1->alpha, c2->alpha, sizeof c1->alpha);
    }
    kick_sweep_result_free(&r1);
    kick_sweep_result_free(&r2);
    kick_lesson_free(&L);
    remove_tree(o1);
    remove_tree(o2);
}

/* The last post-strike state of a run of Q (started from FROM when not
 * NULL) into POST; the run's strikes into *STEPS and its alphas into A. */
static void run_by_hand(struct kick_params *q, const struct kick_state *from,
                        struct kick_state *post, int *steps, double *a)
{
    if (from) {
        q->run.phi1 = from->phi1;
        q->run.phi2 = from->phi2;
        q->run.dphi1 = from->dphi1;
        q->run.dphi2 = from->dphi2;
    }
    const struct kick_sim_options o = {.record_samples = 0};
    struct kick_trajectory tr;
    assert_int_equal(kick_simulate(q, &o, &tr), 0);
    *steps = (int)tr.n_strikes;
    if (tr.n_strikes > 0)
        *post = tr.strikes[tr.n_strikes - 1].post;
    const size_t n = tr.n_strikes, na = n < KICK_SWEEP_ALPHA ? n : KICK_SWEEP_ALPHA;
    for (size_t k = 0; k < na; k++)
        a[k] = tr.strikes[n - na + k].post.phi1;
    kick_trajectory_free(&tr);
}

/* start = continue: along each row every cell starts from the last
 * post-strike state of the cell before it (the first from the run's
 * state), whatever the number of jobs; that is not what start = initial
 * gives; shards take whole rows. */
static void continue_starts_each_cell_where_the_one_before_ended(void **state)
{
    (void)state;
    struct kick_lesson L;
    char err[256];
    load(&L);
    L.sweeps[0].start = KICK_SWEEP_START_CONTINUE;
    const struct kick_params *base = &L.runs[0].params;
    struct kick_sweep_result r, r1, plain, half;
    assert_int_equal(kick_sweep_prepare(&L.sweeps[0], base, "gait", &r, err, sizeof err), 0);
    assert_int_equal(kick_sweep_prepare(&L.sweeps[0], base, "gait", &r1, err, sizeof err), 0);
    assert_int_equal(kick_sweep_prepare(&L.sweeps[0], base, "gait", &half, err, sizeof err), 0);
    const struct kick_sweep_options j1 = {.jobs = 1}, j2 = {.jobs = 2},
                                    s2 = {.jobs = 2, .shard = 2, .shards = 2};
    assert_int_equal(kick_sweep_compute(&r, base, &j2, err, sizeof err), 0);
    assert_int_equal(kick_sweep_compute(&r1, base, &j1, err, sizeof err), 0);
    assert_int_equal(kick_sweep_compute(&half, base, &s2, err, sizeof err), 0);
    L.sweeps[0].start = KICK_SWEEP_START_INITIAL;
    assert_int_equal(kick_sweep_prepare(&L.sweeps[0], base, "gait", &plain, err, sizeof err), 0);
    assert_int_equal(kick_sweep_compute(&plain, base, &j2, err, sizeof err), 0);

    const size_t nx = (size_t)r.axis[0].count;
    int differs = 0;
    for (size_t iy = 0; iy < (size_t)r.axis[1].count; iy++) {
        struct kick_state post = {0};
        int have = 0;
        for (size_t ix = 0; ix < nx; ix++) {
            const size_t i = iy * nx + ix;
            struct kick_params q;
            int steps = 0;
            double a[KICK_SWEEP_ALPHA];
            assert_int_equal(kick_sweep_cell_params(&r, base, i, &q, err, sizeof err), 0);
            run_by_hand(&q, have ? &post : NULL, &post, &steps, a);
            have = have || steps > 0;
            assert_int_equal(r.cells[i].steps, steps);
            assert_memory_equal(r.cells[i].alpha, a,
                                (size_t)r.cells[i].n_alpha * sizeof *a);
            assert_memory_equal(&r.cells[i], &r1.cells[i], sizeof r.cells[i]);
            /* shard 2 of 2 is row 1, whole */
            assert_int_equal(kick_sweep_shard_of(&r, i, 2), (int)(iy % 2));
            if (iy % 2 == 1)
                assert_memory_equal(&half.cells[i], &r.cells[i], sizeof r.cells[i]);
            else
                assert_int_equal(half.cells[i].status, KICK_CELL_PENDING);
            if (ix > 0 && r.cells[i].n_alpha > 0 && plain.cells[i].n_alpha > 0
                && r.cells[i].alpha[0] != plain.cells[i].alpha[0])
                differs = 1;
        }
    }
    assert_true(differs);
    kick_sweep_result_free(&r);
    kick_sweep_result_free(&r1);
    kick_sweep_result_free(&half);
    kick_sweep_result_free(&plain);
    kick_lesson_free(&L);
}

/* Three shards merged give the unsharded sweep.csv byte for byte; a
 * missing shard or one from other settings is refused. */
static void shards_merge_to_the_whole(void **state)
{
    (void)state;
    const char *whole = temp_dir(), *parts = temp_dir();
    assert_int_equal(sweep_cmd(whole, "--jobs", "2"), 0);
    assert_int_equal(sweep_cmd(parts, "--shard", "1/3"), 0);
    assert_int_equal(sweep_cmd(parts, "--shard", "3/3"), 0);
    assert_int_equal(sweep_cmd(parts, "--merge", NULL), 1); /* 2/3 is missing */
    assert_int_equal(sweep_cmd(parts, "--shard", "2/3"), 0);
    assert_int_equal(sweep_cmd(parts, "--merge", NULL), 0);
    char *a = sweep_csv(whole), *b = sweep_csv(parts);
    assert_non_null(a);
    assert_non_null(b);
    assert_string_equal(a, b);
    free(a);
    free(b);

    /* a shard computed from other settings: change its fingerprint line */
    char p[4096];
    snprintf(p, sizeof p, "%s/sweep-small/sweep-shards/2-of-3/sweep-2-of-3.csv", parts);
    char *s = read_file(p);
    assert_non_null(s);
    char *f = strstr(s, "settings ");
    assert_non_null(f);
    f[9] = f[9] == '0' ? '1' : '0';
    FILE *w = fopen(p, "w");
    assert_non_null(w);
    fputs(s, w);
    fclose(w);
    free(s);
    assert_int_equal(sweep_cmd(parts, "--merge", NULL), 1);

    assert_int_equal(sweep_cmd(parts, "--shard", "0/3"), 2);
    assert_int_equal(sweep_cmd(parts, "--shard", "4/3"), 2);
    assert_int_equal(sweep_cmd(parts, "--merge", "--shard"), 2);
    remove_tree(whole);
    remove_tree(parts);
}

/* The test lesson with its [sweep] measuring every measure of the table
 * (analysis/measures.c) and starting as START, at DIR/every.lesson. */
static const char *every_measure_lesson(const char *dir, const char *start)
{
    static char path[4096];
    char *text = read_file(source_path("tests/analysis/sweep-small.lesson"));
    assert_non_null(text);
    char *sweep = strstr(text, "\n[sweep]");
    assert_non_null(sweep);
    sweep[1] = '\0';
    /* long enough for the walking cells to settle */
    char *steps = strstr(text, "steps = 12\n");
    assert_non_null(steps);
    memcpy(steps, "steps = 40\n", 11);
    snprintf(path, sizeof path, "%s/every.lesson", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "%s[sweep]\nx = model.slope 0.006 0.016 4\ny = run.dphi1 -0.23 -0.17 3\n"
               "run = gait\nstart = %s\nmeasure =", text, start);
    for (int m = 0; m < KICK_MEASURE_COUNT; m++)
        fprintf(f, " %s", kick_measure_name((enum kick_measure)m));
    fputc('\n', f);
    fclose(f);
    free(text);
    return path;
}

/* 1 when some row of CSV has VALUE in column NAME. */
static int column_has(const char *csv, const char *name, const char *value)
{
    int col = -1, i = 0;
    const char *c = csv;
    for (const char *end = csv + strcspn(csv, "\n"); c < end; i++) {
        const size_t n = strcspn(c, ",\n");
        if (n == strlen(name) && !strncmp(c, name, n))
            col = i;
        c += n + (c[n] == ',');
    }
    if (col < 0)
        return 0;
    for (const char *row = strchr(csv, '\n'); row && row[1]; row = strchr(row + 1, '\n')) {
        const char *f = row + 1;
        for (int k = 0; k < col && f; k++) {
            f = strpbrk(f, ",\n");
            f = f && *f == ',' ? f + 1 : NULL;
        }
        if (f && !strncmp(f, value, strlen(value)) && strchr(",\n", f[strlen(value)]))
            return 1;
    }
    return 0;
}

static int every_cmd(const char *lesson, const char *out, const char *a1, const char *a2)
{
    char *argv[] = {(char *)lesson, (char *)"--out", (char *)out, (char *)a1, (char *)a2, NULL};
    return kick_cmd_sweep(a1 ? (a2 ? 5 : 4) : 3, argv);
}

/* Four shards merged are the unsplit sweep byte for byte, in every column
 * of every measure the table lists (so a measure added later cannot fall
 * out of the shard files) and in every start mode; with start = continue
 * a shard takes whole rows, so the fourth of the three rows is empty. */
static void every_measure_merges_as_computed_in_every_start_mode(void **state)
{
    (void)state;
    const char *starts[] = {"initial", "fixpoint", "continue"};
    for (size_t s = 0; s < sizeof starts / sizeof starts[0]; s++) {
        const char *dir = temp_dir(), *whole = temp_dir(), *parts = temp_dir();
        const char *lesson = every_measure_lesson(dir, starts[s]);
        assert_int_equal(every_cmd(lesson, whole, "--jobs", "2"), 0);
        for (int k = 1; k <= 4; k++) {
            char shard[16];
            snprintf(shard, sizeof shard, "%d/4", k);
            assert_int_equal(every_cmd(lesson, parts, "--shard", shard), 0);
        }
        assert_int_equal(every_cmd(lesson, parts, "--merge", NULL), 0);
        char pa[4200], pb[4200];
        snprintf(pa, sizeof pa, "%s/every/sweep/sweep.csv", whole);
        snprintf(pb, sizeof pb, "%s/every/sweep/sweep.csv", parts);
        char *a = read_file(pa), *b = read_file(pb);
        assert_non_null(a);
        assert_non_null(b);
        /* every measure is a column; some cells settled, some did not */
        if (!column_has(a, "settled", "1") || !column_has(a, "settled", "0"))
            fail_msg("start = %s: settled is one value in every cell:\n%s", starts[s], a);
        for (int m = 0; m < KICK_MEASURE_COUNT; m++) {
            const struct kick_measure_info *mi = kick_measure_info((enum kick_measure)m);
            char col[64];
            snprintf(col, sizeof col, mi->columns == 1 ? ",%s" : ",%s_1", mi->name);
            if (!strstr(a, col))
                fail_msg("start = %s: sweep.csv has no column %s", starts[s], col + 1);
        }
        if (strcmp(a, b) != 0) {
            size_t at = 0, line = 0;
            for (; a[at] && a[at] == b[at]; at++)
                line += a[at] == '\n';
            while (at > 0 && a[at - 1] != '\n')
                at--;
            fail_msg("start = %s: the merged sweep.csv differs from the unsplit one at row "
                     "%zu:\n  merged  %.*s\n  unsplit %.*s", starts[s], line,
                     (int)strcspn(b + at, "\n"), b + at, (int)strcspn(a + at, "\n"), a + at);
        }
        free(a);
        free(b);
        remove_tree(dir);
        remove_tree(whole);
        remove_tree(parts);
    }
}

/* Another value setting I of the key table may take than P has (a number
 * moved, another choice, three numbers for a target), set in P; 0, or -1
 * when none was found. */
static int change_setting(struct kick_params *p, size_t i)
{
    size_t nk;
    const struct kick_key_doc *k = kick_key_docs(&nk);
    char now[256], err[512];
    if (kick_params_format(p, i, now, sizeof now) != 0)
        return -1;
    char tries[16][64];
    size_t n = 0;
    const int type = kick_key_lookup(k[i].section, k[i].key, NULL, 0);
    if (type != KICK_KEY_NUMBER && type != KICK_KEY_INTEGER) { /* words, or a target */
        const char *w = k[i].range;
        while (*w && n < 12) {
            const size_t len = strcspn(w, " |()");
            if (len && len < 64) {
                snprintf(tries[n++], 64, "%.*s", (int)len, w);
            }
            w += len;
            w += strspn(w, " |()");
        }
        snprintf(tries[n++], 64, "0.2 -1.1 -0.3");
    } else {
        const double v = strtod(now, NULL);
        const double c[] = {v * 2, v / 2, v + 1, v - 1, v + 0.01, v - 0.01, 0.5, 1e-3, 1e-6};
        for (size_t j = 0; j < sizeof c / sizeof c[0]; j++)
            snprintf(tries[n++], 64, "%.17g", c[j]);
    }
    for (size_t j = 0; j < n; j++) {
        struct kick_params q = *p;
        char then[256];
        if (kick_params_set(&q, k[i].section, k[i].key, tries[j], err, sizeof err) == 0
            && kick_params_format(&q, i, then, sizeof then) == 0 && strcmp(then, now) != 0) {
            *p = q;
            return 0;
        }
    }
    return -1;
}

/* Every setting outside [render] is in the shards' fingerprint, so shards
 * computed with any one of them changed do not merge (a setting added to
 * the key table is in it without a list to extend); [render]'s are not
 * (they change no number of a sweep). */
static void every_setting_but_render_is_in_the_fingerprint(void **state)
{
    (void)state;
    struct kick_lesson L;
    load(&L);
    char err[256];
    struct kick_sweep_result r;
    assert_int_equal(kick_sweep_prepare(&L.sweeps[0], &L.runs[0].params, "gait", &r, err,
                                        sizeof err), 0);
    const uint64_t base = r.fingerprint;
    kick_sweep_result_free(&r);
    size_t nk, tried = 0;
    const struct kick_key_doc *k = kick_key_docs(&nk);
    for (size_t i = 0; i < nk; i++) {
        struct kick_params p = L.runs[0].params;
        if (change_setting(&p, i) != 0) {
            char v[64];
            if (kick_params_format(&p, i, v, sizeof v) == 0)
                fail_msg("no other value found for %s.%s", k[i].section, k[i].key);
            continue; /* not a setting of a run ([lesson], [sweep]) */
        }
        assert_int_equal(kick_sweep_prepare(&L.sweeps[0], &p, "gait", &r, err, sizeof err), 0);
        const int render = !strcmp(k[i].section, "render");
        if (render ? r.fingerprint != base : r.fingerprint == base)
            fail_msg("%s.%s %s the fingerprint", k[i].section, k[i].key,
                     render ? "changes" : "does not change");
        kick_sweep_result_free(&r);
        tried++;
    }
    assert_true(tried >= 50); /* 58 settings when this was written */
    kick_lesson_free(&L);
}

/* kick fixpoint writes docs/design.md's fixpoint.csv for the simplest walker,
 * keeps what else the run's folder holds, and fails plainly where there is
 * no gait. */
static void fixpoint_command(void **state)
{
    (void)state;
    const char *out = temp_dir();
    char dir[4096], path[4200];
    snprintf(dir, sizeof dir, "%s/fixpoint-simplest/gait", out);
    char *argv[] = {source_path("tests/analysis/fixpoint-simplest.lesson"), (char *)"--run",
                    (char *)"gait", (char *)"--out", (char *)out, NULL};
    assert_int_equal(kick_cmd_fixpoint(5, argv), 0);

    /* with the renderer, fixpoint.png beside fixpoint.csv; a second search
     * writes a new one and leaves the old file as it was (atomic output) */
    char png[4200], saved[4200];
    char *first = NULL;
    snprintf(png, sizeof png, "%s/fixpoint.png", dir);
    snprintf(saved, sizeof saved, "%s/saved.png", out);
    if (KICK_HAVE_RENDER) {
        first = read_file(png);
        assert_non_null(first);
        assert_memory_equal(first, "\x89PNG", 4);
        assert_int_equal(link(png, saved), 0);
    } else {
        assert_int_equal(access(png, F_OK), -1);
    }

    /* a file kick run would have left there survives a second search */
    snprintf(path, sizeof path, "%s/steps.csv", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("kept\n", f);
    fclose(f);
    assert_int_equal(kick_cmd_fixpoint(5, argv), 0);
    char *kept = read_file(path);
    assert_non_null(kept);
    assert_string_equal(kept, "kept\n");
    free(kept);
    if (KICK_HAVE_RENDER) {
        struct stat a, b;
        assert_int_equal(stat(png, &a), 0);
        assert_int_equal(stat(saved, &b), 0);
        assert_true(a.st_ino != b.st_ino);
        char *old = read_file(saved);
        assert_non_null(old);
        assert_memory_equal(old, first, (size_t)b.st_size);
        free(old);
        free(first);
    }

    snprintf(path, sizeof path, "%s/fixpoint.csv", dir);
    char *csv = read_file(path);
    assert_non_null(csv);
    char *nl = strchr(csv, '\n');
    assert_non_null(nl);
    *nl = '\0';
    assert_string_equal(csv, "alpha,dphi1,dphi2,period,step_length,speed,lambda_max,stable,"
                             "gait_settings_hash");
    double v[7];
    int stable = -1;
    assert_int_equal(sscanf(nl + 1, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%d", &v[0], &v[1], &v[2],
                            &v[3], &v[4], &v[5], &v[6], &stable), 8);
    assert_near(v[0], 0.20031, 1e-5);
    assert_near(v[1], -0.19983, 1e-5);
    assert_near(v[5], v[4] / v[3], 1e-12);
    assert_true(v[6] < 1.0);
    assert_int_equal(stable, 1);
    free(csv);

    char *argv2[] = {source_path("tests/analysis/fixpoint-simplest.lesson"), (char *)"--run",
                     (char *)"paper", (char *)"--out", (char *)out, NULL};
    assert_int_equal(kick_cmd_fixpoint(5, argv2), 1);
    char *argv3[] = {source_path("tests/analysis/fixpoint-simplest.lesson"), (char *)"--run",
                     (char *)"nosuchrun", (char *)"--out", (char *)out, NULL};
    assert_int_equal(kick_cmd_fixpoint(5, argv3), 2);
    char *argv4[] = {(char *)"--bogus", NULL};
    assert_int_equal(kick_cmd_fixpoint(1, argv4), 2);
    remove_tree(out);
}

/* The measures are listed once (analysis/measures.c); the lesson's key
 * table, which lies below analysis, names the same words in the same order
 * as sweep.measure's choices, and each row knows its own place. */
static void measure_words_are_the_lessons(void **state)
{
    (void)state;
    size_t n = 0;
    const struct kick_key_doc *d = kick_key_docs(&n);
    const char *range = NULL;
    for (size_t i = 0; i < n; i++)
        if (!strcmp(d[i].section, "sweep") && !strcmp(d[i].key, "measure"))
            range = d[i].range;
    assert_non_null(range);
    char want[512] = "";
    for (int m = 0; m < KICK_MEASURE_COUNT; m++) {
        const struct kick_measure_info *mi = kick_measure_info((enum kick_measure)m);
        assert_non_null(mi);
        assert_int_equal(mi->id, m);
        assert_int_equal(kick_measure_from_name(mi->name), m);
        strcat(want, m ? " | " : "");
        strcat(want, mi->name);
    }
    /* ("any of steps | ... | alpha (separated by spaces)") */
    const char *at = strstr(range, want);
    if (!at)
        fail_msg("sweep.measure's choices are `%s`, the table's `%s`", range, want);
    assert_true(at == range || at[-1] == ' ');
    assert_true(at[strlen(want)] == '\0' || at[strlen(want)] == ' ');
    assert_null(kick_measure_info(KICK_MEASURE_COUNT));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(grid_matches_cells),
        cmocka_unit_test(jobs_do_not_matter),
        cmocka_unit_test(continue_starts_each_cell_where_the_one_before_ended),
        cmocka_unit_test(shards_merge_to_the_whole),
        cmocka_unit_test(every_measure_merges_as_computed_in_every_start_mode),
        cmocka_unit_test(every_setting_but_render_is_in_the_fingerprint),
        cmocka_unit_test(fixpoint_command),
        cmocka_unit_test(measure_words_are_the_lessons),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
