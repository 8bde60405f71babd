/* search_gaits.c - a multi-start search for period-one gaits over a grid of
 * kicks (not a test: the tool behind the figures of issue 4's "What it must
 * find").
 *
 *   search_gaits LESSON [--run NAME] [--jobs N] [--walk STEPS] [--starts N] [--carry K]
 *                --axis SECTION.KEY FROM TO COUNT | --axis SECTION.KEY V1,V2,...
 *                [--axis ...]   (up to 5, their product is the grid)
 *
 * For every combination of axis values (applied to the run's settings with
 * kick_params_set) it
 *   1. screens section states x = (phi1, dphi1, dphi2[, phase | durations])
 *      on a fixed grid (phi1 0.01..0.40 rad, dphi1 -4..-0.05 rad/s, dphi2
 *      -2..3 rad/s, 6 sine phases or 3 step durations) with one simulated
 *      step each, keeping the 6 (--starts) with the smallest relative
 *      residual |P(x) - x| / (|x| + 0.05); pulses carry K step durations
 *      (--carry, default sized from the run's first step);
 *   2. runs Newton (kick_fixpoint_solve) from each of those and prints every
 *      distinct gait found, with its eigenvalues;
 *   3. walks up to --walk steps (default 200) from each of them and keeps
 *      the longest walk, with the energy lost per strike and put in per step.
 * Output: one `gait ...` line per gait, one `walk ...` line per combination
 * (the longest walk), and a summary. Deterministic for any --jobs. */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analysis/fixpoint.h"
#include "analysis/stride.h"
#include "io/lesson_file.h"
#include "lesson/lesson.h"
#include "sim/sim.h"

#define MAX_AXES 5
#define MAX_VALUES 64
#define MAX_KEEP 64
#define MAX_GAITS 8

struct axis {
    char section[32], key[32];
    int n;
    char value[MAX_VALUES][32];
};

struct combo_result {
    int n_gaits;
    struct kick_fixpoint gait[MAX_GAITS];
    int n_state;
    int walk_steps;          /* longest walk */
    double walk_x[KICK_STRIDE_MAX_DIM];
    double walk_loss, walk_work; /* J per strike / per step over that walk */
    char walk_reason[256];   /* how it ended */
    int invalid;
    char err[256];
};

static struct axis axes[MAX_AXES];
static int n_axes;
static struct kick_params base;
static int walk_budget = 200;
static int keep = 6;    /* Newton starts per setting (--starts) */
static int carry = -1;  /* carried step durations for pulses (--carry), -1: sized by
                           kick_stride_init from the run's first step */
static size_t n_combos;
static struct combo_result *results;
static atomic_size_t next_combo;

static void combo_params(size_t c, struct kick_params *p, char *desc, size_t n)
{
    *p = base;
    size_t len = 0;
    desc[0] = '\0';
    for (int a = 0; a < n_axes; a++) {
        const int i = (int)(c % (size_t)axes[a].n);
        c /= (size_t)axes[a].n;
        char err[256];
        if (kick_params_set(p, axes[a].section, axes[a].key, axes[a].value[i], err,
                            sizeof err)) {
            fprintf(stderr, "%s.%s = %s: %s\n", axes[a].section, axes[a].key,
                    axes[a].value[i], err);
            exit(2);
        }
        len += (size_t)snprintf(desc + len, n - len, "%s%s.%s=%s", a ? " " : "",
                                axes[a].section, axes[a].key, axes[a].value[i]);
    }
}

static double rel_residual(const struct kick_stride_map *m, const double *x, const double *px)
{
    double r[KICK_STRIDE_MAX_DIM], s = 0.0;
    kick_stride_residual(m, x, px, r);
    for (int i = 0; i < m->n; i++) {
        const double w = fabs(x[i]) + 0.05;
        s = fmax(s, fabs(r[i]) / w);
    }
    return s;
}

/* The longest walk from section state x: steps, and mean loss / work. */
static void walk(const struct kick_stride_map *m, const double *x, struct combo_result *res)
{
    struct kick_params q;
    double prior[KICK_STRIDE_MAX_CARRY];
    int np;
    char err[256];
    if (kick_stride_start(m, x, &q, prior, &np, err, sizeof err))
        return;
    q.run.steps = walk_budget;
    q.run.duration = 1e4;
    q.solver.max_time = 1e5;
    const struct kick_sim_options o = {.record_samples = 0, .prior_strikes = prior,
                                       .n_prior_strikes = np};
    struct kick_trajectory tr;
    kick_simulate(&q, &o, &tr);
    if ((int)tr.n_strikes > res->walk_steps) {
        res->walk_steps = (int)tr.n_strikes;
        memcpy(res->walk_x, x, sizeof res->walk_x);
        double loss = 0.0, work = 0.0;
        for (size_t k = 0; k < tr.n_strikes; k++) {
            loss += tr.strikes[k].impact_loss;
            work += tr.strikes[k].actuator_work;
        }
        res->walk_loss = tr.n_strikes ? loss / (double)tr.n_strikes : 0.0;
        res->walk_work = tr.n_strikes ? work / (double)tr.n_strikes : 0.0;
        snprintf(res->walk_reason, sizeof res->walk_reason, "%s", tr.reason);
    }
    kick_trajectory_free(&tr);
}

static void search_combo(size_t c, struct combo_result *res)
{
    struct kick_params p;
    char desc[512];
    struct kick_stride_map m;
    memset(res, 0, sizeof *res);
    combo_params(c, &p, desc, sizeof desc);
    if (kick_params_validate(&p, res->err, sizeof res->err)
        || (carry < 0 ? kick_stride_init(&m, &p, res->err, sizeof res->err)
                      : kick_stride_init_k(&m, &p, carry, res->err, sizeof res->err))) {
        res->invalid = 1;
        return;
    }
    /* 1. screen */
    struct cand {
        double score;
        double x[KICK_STRIDE_MAX_DIM];
    } best[MAX_KEEP];
    int n_best = 0;
    const int NA = 10, ND1 = 12, ND2 = 9;
    const int nc = m.carry == KICK_CARRY_PHASE ? 6 : m.carry == KICK_CARRY_DURATIONS ? 3 : 1;
    for (int ia = 0; ia < NA; ia++)
        for (int i1 = 0; i1 < ND1; i1++)
            for (int i2 = 0; i2 < ND2; i2++)
                for (int ic = 0; ic < nc; ic++) {
                    double x[KICK_STRIDE_MAX_DIM] = {0};
                    x[0] = 0.01 * pow(40.0, ia / (double)(NA - 1));          /* 0.01..0.4 */
                    x[1] = -0.05 * pow(80.0, i1 / (double)(ND1 - 1));        /* -0.05..-4 */
                    x[2] = -2.0 + 5.0 * i2 / (ND2 - 1);                      /* -2..3 */
                    if (m.carry == KICK_CARRY_PHASE)
                        x[3] = 2.0 * M_PI * ic / nc;
                    for (int k = 0; k < m.n_durations; k++)
                        x[3 + k] = 0.35 * pow(2.0, ic);                      /* .35 .7 1.4 */
                    struct kick_stride s;
                    if (kick_stride_apply(&m, x, &s) != 0)
                        continue;
                    const double sc = rel_residual(&m, x, s.x_next);
                    if (n_best < keep || sc < best[n_best - 1].score) {
                        int j = n_best < keep ? n_best++ : keep - 1;
                        while (j > 0 && best[j - 1].score > sc) {
                            best[j] = best[j - 1];
                            j--;
                        }
                        best[j].score = sc;
                        memcpy(best[j].x, x, sizeof x);
                    }
                }
    res->n_state = n_best;
    /* 2. Newton from the best, 3. walks */
    for (int b = 0; b < n_best; b++) {
        struct kick_fixpoint fp;
        walk(&m, best[b].x, res);
        if (kick_fixpoint_solve(&m, best[b].x, NULL, &fp) != 0 || !fp.found)
            continue;
        int dup = 0;
        for (int g = 0; g < res->n_gaits; g++) {
            double d = 0.0;
            for (int i = 0; i < m.n; i++) {
                double e = fp.x[i] - res->gait[g].x[i];
                if (kick_stride_is_phase(&m, i))
                    e = kick_wrap_angle(e);
                d = fmax(d, fabs(e));
            }
            if (d < 1e-5)
                dup = 1;
        }
        if (!dup && res->n_gaits < MAX_GAITS) {
            res->gait[res->n_gaits++] = fp;
            walk(&m, fp.x, res);
        }
    }
}

static void *worker(void *arg)
{
    (void)arg;
    for (;;) {
        const size_t c = atomic_fetch_add(&next_combo, 1);
        if (c >= n_combos)
            return NULL;
        search_combo(c, &results[c]);
    }
}

static int parse_axis(int argc, char **argv, int i, struct axis *a)
{
    const char *k = argv[i];
    const char *dot = strchr(k, '.');
    if (!dot || dot - k >= 32)
        return -1;
    memcpy(a->section, k, (size_t)(dot - k));
    a->section[dot - k] = '\0';
    snprintf(a->key, sizeof a->key, "%s", dot + 1);
    if (i + 1 >= argc)
        return -1;
    char *e1 = NULL, *e2 = NULL, *e3 = NULL;
    double from = 0, to = 0;
    long n = 0;
    if (i + 3 < argc) {
        from = strtod(argv[i + 1], &e1);
        to = strtod(argv[i + 2], &e2);
        n = strtol(argv[i + 3], &e3, 10);
    }
    if (i + 3 < argc && e1 != argv[i + 1] && !*e1 && e2 != argv[i + 2] && !*e2
        && e3 != argv[i + 3] && !*e3) {
        if (n < 1 || n > MAX_VALUES)
            return -1;
        a->n = (int)n;
        for (int j = 0; j < n; j++)
            snprintf(a->value[j], sizeof a->value[j], "%.10g",
                     n == 1 ? from : from + j * (to - from) / (n - 1));
        return 4;
    }
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", argv[i + 1]);
    a->n = 0;
    for (char *t = strtok(buf, ","); t && a->n < MAX_VALUES; t = strtok(NULL, ","))
        snprintf(a->value[a->n++], sizeof a->value[0], "%s", t);
    return 2;
}

static void print_gait(const char *desc, const struct kick_stride_map *m,
                       const struct kick_fixpoint *g)
{
    printf("gait %s: alpha %.5f phi2 %.5f dphi1 %.5f dphi2 %.5f", desc, g->alpha, g->phi2,
           g->dphi1, g->dphi2);
    for (int i = 3; i < g->n; i++)
        printf(" %s %.5f", kick_stride_coord_name(m, i), g->x[i]);
    printf(" | T %.4f s, step %.4f m, speed %.4f m/s, loss %.4g J, work %.4g J, CoT %.4g"
           " | lambda",
           g->period, g->step_length, g->speed, g->impact_loss, g->actuator_work,
           g->cost_of_transport);
    for (int i = 0; i < g->n; i++) {
        if (g->eig_im[i] != 0.0)
            printf(" %.4f%+.4fi", g->eig_re[i], g->eig_im[i]);
        else
            printf(" %.4f", g->eig_re[i]);
    }
    printf(" | max %.4f %s\n", g->lambda_max, g->stable ? "STABLE" : "unstable");
}

int main(int argc, char **argv)
{
    const char *lesson = NULL, *run = NULL;
    int jobs = (int)sysconf(_SC_NPROCESSORS_ONLN);
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--run") && i + 1 < argc) {
            run = argv[++i];
        } else if (!strcmp(argv[i], "--jobs") && i + 1 < argc) {
            jobs = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--starts") && i + 1 < argc) {
            keep = atoi(argv[++i]);
            keep = keep < 1 ? 1 : keep > MAX_KEEP ? MAX_KEEP : keep;
        } else if (!strcmp(argv[i], "--carry") && i + 1 < argc) {
            carry = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--walk") && i + 1 < argc) {
            walk_budget = atoi(argv[++i]);
        } else if (!strcmp(argv[i], "--axis") && i + 2 < argc && n_axes < MAX_AXES) {
            const int used = parse_axis(argc, argv, i + 1, &axes[n_axes]);
            if (used < 0) {
                fprintf(stderr, "bad --axis at %s\n", argv[i + 1]);
                return 2;
            }
            n_axes++;
            i += used;
        } else if (argv[i][0] != '-' && !lesson) {
            lesson = argv[i];
        } else {
            fprintf(stderr, "usage: search_gaits LESSON [--run NAME] [--jobs N] [--walk STEPS] "
                            "[--starts N] [--carry K] "
                            "--axis SECTION.KEY FROM TO COUNT|V1,V2,... ...\n");
            return 2;
        }
    }
    if (!lesson) {
        fprintf(stderr, "search_gaits: no lesson\n");
        return 2;
    }
    struct kick_lesson L;
    struct kick_diags d = {0};
    if (kick_lesson_load(lesson, &L, &d)) {
        kick_diags_print(&d, stderr);
        return 2;
    }
    const struct kick_run *r = run ? kick_lesson_find_run(&L, run) : &L.runs[0];
    if (!r) {
        fprintf(stderr, "no run %s\n", run);
        return 2;
    }
    base = r->params;
    n_combos = 1;
    for (int a = 0; a < n_axes; a++)
        n_combos *= (size_t)axes[a].n;
    results = calloc(n_combos, sizeof *results);
    if (jobs < 1)
        jobs = 1;
    pthread_t th[64];
    if (jobs > 64)
        jobs = 64;
    for (int j = 0; j < jobs; j++)
        pthread_create(&th[j], NULL, worker, NULL);
    for (int j = 0; j < jobs; j++)
        pthread_join(th[j], NULL);

    size_t gaits = 0, stable = 0, invalid = 0, best_walk_c = 0;
    int best_walk = -1;
    double best_lam = INFINITY;
    for (size_t c = 0; c < n_combos; c++) {
        struct kick_params p;
        struct kick_stride_map m;
        char desc[512], err[256];
        combo_params(c, &p, desc, sizeof desc);
        const struct combo_result *res = &results[c];
        if (res->invalid) {
            invalid++;
            printf("invalid %s: %s\n", desc, res->err);
            continue;
        }
        if (carry < 0)
            kick_stride_init(&m, &p, err, sizeof err);
        else
            kick_stride_init_k(&m, &p, carry, err, sizeof err);
        for (int g = 0; g < res->n_gaits; g++) {
            print_gait(desc, &m, &res->gait[g]);
            gaits++;
            stable += res->gait[g].stable;
            best_lam = fmin(best_lam, res->gait[g].lambda_max);
        }
        printf("walk %s: %d steps (loss %.4g J per strike, work %.4g J per step) from", desc,
               res->walk_steps, res->walk_loss, res->walk_work);
        for (int i = 0; i < m.n; i++)
            printf(" %s %.5g", kick_stride_coord_name(&m, i), res->walk_x[i]);
        printf(": %s\n", res->walk_reason);
        if (res->walk_steps > best_walk) {
            best_walk = res->walk_steps;
            best_walk_c = c;
        }
    }
    char desc[512];
    struct kick_params p;
    combo_params(best_walk_c, &p, desc, sizeof desc);
    printf("summary: %zu settings (%zu invalid), %zu gaits, %zu stable, smallest lambda_max "
           "%.4f; longest walk %d steps at %s\n",
           n_combos, invalid, gaits, stable, best_lam, best_walk, desc);
    free(results);
    kick_lesson_free(&L);
    return 0;
}
