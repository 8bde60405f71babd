/* sweep.c - parameter sweeps over a grid of runs; see sweep.h. */
#include "analysis/sweep.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "analysis/fixpoint.h"
#include "analysis/settle.h"
#include "analysis/start.h"
#include "analysis/stride.h"
#include "sim/sim.h"

/* a lesson may list every measure, and the result holds them all */
_Static_assert(KICK_MEASURE_COUNT <= KICK_SWEEP_MAX_MEASURES,
               "KICK_SWEEP_MAX_MEASURES (lesson.h) below the number of measures");

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---- the grid ------------------------------------------------------------ */

static int split_key(const char *key, char *section, size_t n, const char **name)
{
    const char *dot = strchr(key, '.');
    if (!dot || (size_t)(dot - key) >= n || !dot[1])
        return -1;
    memcpy(section, key, (size_t)(dot - key));
    section[dot - key] = '\0';
    *name = dot + 1;
    return 0;
}

static void fnv(uint64_t *h, const char *s)
{
    for (; *s; s++) {
        *h ^= (unsigned char)*s;
        *h *= 1099511628211ull;
    }
    *h ^= 0xff; /* separator */
    *h *= 1099511628211ull;
}

static void fnv_num(uint64_t *h, double v)
{
    char buf[40];
    snprintf(buf, sizeof buf, "%.17g", v);
    fnv(h, buf);
}

/* Of every setting a cell's result depends on and the grid: each setting
 * of the key table (lesson/keys.c) but [render]'s, as its text, so a
 * setting added to the table is in it without being listed here again. */
static uint64_t fingerprint(const struct kick_params *p, const struct kick_sweep_result *r)
{
    uint64_t h = 14695981039346656037ull;
    size_t nk;
    const struct kick_key_doc *k = kick_key_docs(&nk);
    for (size_t i = 0; i < nk; i++) {
        char v[256];
        if (!strcmp(k[i].section, "render") || kick_params_format(p, i, v, sizeof v) != 0)
            continue;
        fnv(&h, k[i].section);
        fnv(&h, k[i].key);
        fnv(&h, v);
    }
    const double nums[] = {r->start, r->n_axes, r->n_measures};
    for (size_t i = 0; i < sizeof nums / sizeof nums[0]; i++)
        fnv_num(&h, nums[i]);
    for (int a = 0; a < 2; a++) {
        fnv(&h, r->axis[a].key);
        for (int i = 0; i < r->axis[a].count; i++)
            fnv(&h, r->axis[a].text[i]);
    }
    for (int m = 0; m < r->n_measures; m++)
        fnv(&h, kick_measure_name(r->measure[m]));
    return h;
}

static int set_axis(struct kick_sweep_grid_axis *g, const struct kick_sweep_axis *a,
                    char *err, size_t errlen)
{
    char section[32];
    const char *name;
    snprintf(g->key, sizeof g->key, "%s", a->key);
    if (split_key(a->key, section, sizeof section, &name)) {
        snprintf(err, errlen, "sweep axis `%s` is not SECTION.KEY", a->key);
        return -1;
    }
    if (a->count < 1) {
        snprintf(err, errlen, "sweep axis %s has no values", a->key);
        return -1;
    }
    g->numeric = a->numeric;
    g->count = a->count;
    g->value = calloc((size_t)a->count, sizeof *g->value);
    g->text = calloc((size_t)a->count, sizeof *g->text);
    if (!g->value || !g->text) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int i = 0; i < a->count; i++) {
        char buf[128];
        if (kick_lesson_sweep_axis_format(a, i, buf, sizeof buf)) {
            snprintf(err, errlen, "sweep axis %s: value %d cannot be written", a->key, i + 1);
            return -1;
        }
        /* the cell gets exactly this text, so the number is what it reads */
        g->value[i] = a->numeric ? strtod(buf, NULL) : NAN;
        g->text[i] = strdup(buf);
        if (!g->text[i]) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
    }
    return 0;
}

static int wants(const struct kick_sweep_result *r, enum kick_measure m);

int kick_sweep_prepare(const struct kick_sweep *sw, const struct kick_params *base,
                       const char *run, struct kick_sweep_result *r, char *err,
                       size_t errlen)
{
    memset(r, 0, sizeof *r);
    if (sw->n_axes < 1 || sw->n_axes > 2) {
        snprintf(err, errlen, "a sweep has one or two axes (x, y), not %d", sw->n_axes);
        return -1;
    }
    r->n_axes = sw->n_axes;
    r->start = sw->start;
    snprintf(r->run, sizeof r->run, "%s", run ? run : "");
    for (int a = 0; a < sw->n_axes; a++)
        if (set_axis(&r->axis[a], &sw->axis[a], err, errlen)) {
            kick_sweep_result_free(r);
            return -1;
        }
    if (sw->n_axes == 1) {
        struct kick_sweep_grid_axis *y = &r->axis[1];
        y->count = 1;
        y->value = calloc(1, sizeof *y->value);
        y->text = calloc(1, sizeof *y->text);
        if (!y->value || !y->text || !(y->text[0] = strdup(""))) {
            snprintf(err, errlen, "out of memory");
            kick_sweep_result_free(r);
            return -1;
        }
        y->value[0] = NAN;
    }
    for (int m = 0; m < sw->n_measures; m++) {
        const int k = kick_measure_from_name(sw->measures[m]);
        if (k < 0) {
            snprintf(err, errlen, "unknown sweep measure `%s`", sw->measures[m]);
            kick_sweep_result_free(r);
            return -1;
        }
        r->measure[r->n_measures++] = (enum kick_measure)k;
    }
    if (r->n_measures == 0)
        r->measure[r->n_measures++] = KICK_MEASURE_STEPS;
    /* how sweep.png draws them: measures the sweep records */
    const char *draw_key[2] = {"target", "against"};
    const char *draw_word[2] = {sw->target, sw->against};
    int *draw_at[2] = {&r->target, &r->against};
    for (int d = 0; d < 2; d++) {
        if (!draw_word[d][0])
            continue;
        const int k = kick_measure_from_name(draw_word[d]);
        if (k < 0 || !wants(r, (enum kick_measure)k)) {
            snprintf(err, errlen, "sweep.%s: `%s` is not one of sweep.measure: list it there",
                     draw_key[d], draw_word[d]);
            kick_sweep_result_free(r);
            return -1;
        }
        *draw_at[d] = 1 + k;
    }
    r->target_lo = sw->target_lo;
    r->target_hi = sw->target_hi;
    r->n_cells = (size_t)r->axis[0].count * (size_t)r->axis[1].count;
    r->cells = calloc(r->n_cells, sizeof *r->cells);
    if (!r->cells) {
        snprintf(err, errlen, "out of memory for %zu cells", r->n_cells);
        kick_sweep_result_free(r);
        return -1;
    }
    r->fingerprint = fingerprint(base, r);
    return 0;
}

void kick_sweep_result_free(struct kick_sweep_result *r)
{
    for (int a = 0; a < 2; a++) {
        if (r->axis[a].text)
            for (int i = 0; i < r->axis[a].count; i++)
                free(r->axis[a].text[i]);
        free(r->axis[a].text);
        free(r->axis[a].value);
    }
    free(r->cells);
    memset(r, 0, sizeof *r);
}

int kick_sweep_cell_params(const struct kick_sweep_result *r, const struct kick_params *base,
                           size_t i, struct kick_params *out, char *err, size_t errlen)
{
    const int idx[2] = {(int)(i % (size_t)r->axis[0].count),
                        (int)(i / (size_t)r->axis[0].count)};
    *out = *base;
    for (int a = 0; a < r->n_axes; a++) {
        char section[32], msg[400];
        const char *name = "";
        if (split_key(r->axis[a].key, section, sizeof section, &name)) {
            snprintf(err, errlen, "sweep axis `%s` is not SECTION.KEY", r->axis[a].key);
            return -1;
        }
        /* idx[a] < axis[a].count for a < n_axes */
        if (kick_params_set(out, section, name, r->axis[a].text[idx[a]], msg, sizeof msg)) { // NOLINT(clang-analyzer-core.uninitialized.ArraySubscript)
            snprintf(err, errlen, "%s = %s: %s", r->axis[a].key, r->axis[a].text[idx[a]], msg);
            return -1;
        }
    }
    return kick_params_validate(out, err, errlen);
}

/* ---- one cell ------------------------------------------------------------ */

static int wants(const struct kick_sweep_result *r, enum kick_measure m)
{
    for (int k = 0; k < r->n_measures; k++)
        if (r->measure[k] == m)
            return 1;
    return 0;
}

static void undefined_cell(struct kick_sweep_cell *c)
{
    c->lambda_max = c->lambda_2 = c->speed = c->step_length = NAN;
    c->energy_per_step = c->cost_of_transport = NAN;
    c->settled = NAN;
    c->foot_clearance_min = NAN;
    c->rock_back_share = c->rock_back_distance = NAN;
    c->steps = 0;
    c->n_alpha = 0;
    for (int k = 0; k < KICK_SWEEP_ALPHA; k++)
        c->alpha[k] = NAN;
}

/* Where a cell of a continued row starts: the last post-strike state of
 * the cell before it. */
struct handoff {
    int valid;                   /* 0: start from the run's own state */
    struct kick_handoff at;  /* just after that strike */
};

/* What the run TR of settings Q hands on to the next cell: its last
 * strike, the sine's phase and the strikes before it (t = 0 counts as one). */
static void hand_on(const struct kick_params *q, const struct kick_trajectory *tr,
                    struct handoff *to)
{
    const size_t n = tr->n_strikes;
    if (n == 0)
        return; /* no strike: the next cell starts where this one did */
    const struct kick_strike *last = &tr->strikes[n - 1];
    struct kick_handoff *at = &to->at;
    to->valid = 1;
    at->post = last->post;
    at->phase = kick_wrap_angle(q->actuation.omega * last->t + q->actuation.phase);
    at->n_prior = 0;
    for (size_t k = n - 1; at->n_prior < KICK_STRIDE_MAX_CARRY; k--) {
        at->prior[at->n_prior++] = (k > 0 ? tr->strikes[k - 1].t : 0.0) - last->t;
        if (k == 0)
            break;
    }
}

static const char *const cell_gait_names[] = {
    [KICK_CELL_GAIT_NOT_SEARCHED] = "not_searched", [KICK_CELL_GAIT_RUN_STATE] = "run_state",
    [KICK_CELL_GAIT_BEFORE] = "cell_before",        [KICK_CELL_GAIT_AFTER] = "cell_after",
    [KICK_CELL_GAIT_SCALED] = "scaled_start",       [KICK_CELL_GAIT_NONE] = "none",
};
#define N_CELL_GAITS (sizeof cell_gait_names / sizeof cell_gait_names[0])

const char *kick_cell_gait_name(enum kick_cell_gait g)
{
    return (unsigned)g < N_CELL_GAITS ? cell_gait_names[g] : "?";
}

int kick_cell_gait_from_name(const char *name)
{
    for (size_t k = 0; k < N_CELL_GAITS; k++)
        if (!strcmp(name, cell_gait_names[k]))
            return (int)k;
    return -1;
}

/* 1 when cell C (start = fixpoint) started on a gait. */
static int has_gait(const struct kick_sweep_cell *c)
{
    return c->gait != KICK_CELL_GAIT_NOT_SEARCHED && c->gait != KICK_CELL_GAIT_NONE;
}

/* One cell; with FROM (start = continue) from the state it holds, and what
 * the cell hands on in TO. With start = fixpoint, PLAN (NULL: from the
 * run's state alone) says where its gait is searched from, and the gait
 * found goes into AT; a gait found from PLAN's guess is marked
 * KICK_CELL_GAIT_BEFORE, for the caller to say which guess it was. */
static long compute_cell(const struct kick_sweep_result *r, const struct kick_params *base,
                         size_t i, const struct handoff *from, struct handoff *to,
                         const struct kick_start_options *plan, struct kick_sweep_cell *c,
                         struct kick_gait_guess *at)
{
    struct kick_params q;
    char err[512];
    double prior[KICK_STRIDE_MAX_CARRY];
    int n_prior = 0;
    struct kick_fixpoint fp;
    int have_fp = 0;

    memset(c, 0, sizeof *c);
    undefined_cell(c);
    c->outcome = KICK_OUTCOME_FELL;
    if (kick_sweep_cell_params(r, base, i, &q, err, sizeof err)) {
        c->status = KICK_CELL_INVALID;
        return 0;
    }
    const int fixpoint = r->start == KICK_SWEEP_START_FIXPOINT;
    struct kick_start_options so = fixpoint && plan ? *plan : (struct kick_start_options){0};
    so.from = !fixpoint && from && from->valid ? &from->at : NULL;
    so.search = fixpoint;
    const struct kick_sim_options o = {.record_samples = 0};
    struct kick_start_how st;
    struct kick_trajectory tr;
    const int started = kick_start_run(&q, &o, &so, &st, &tr, err, sizeof err);
    if (fixpoint && started >= 0) {
        c->gait_starts = st.starts;
        c->gait = st.from == KICK_GAIT_FROM_RUN     ? KICK_CELL_GAIT_RUN_STATE
                  : st.from == KICK_GAIT_FROM_GUESS ? KICK_CELL_GAIT_BEFORE
                  : st.from == KICK_GAIT_FROM_RETRY ? KICK_CELL_GAIT_SCALED
                                                    : KICK_CELL_GAIT_NONE;
        if (at && has_gait(c))
            *at = st.at;
    }
    if (started != 0) {
        c->status = KICK_CELL_NO_GAIT; /* no gait, or none for the feedback's target */
        return 0;
    }
    if (fixpoint) {
        fp = st.gait;
        have_fp = 1;
    }
    c->status = KICK_CELL_DONE;
    c->outcome = tr.outcome;
    const size_t n = tr.n_strikes;
    c->steps = (int)n;
    if (n > 0) {
        double len = 0.0, loss = 0.0;
        for (size_t k = 0; k < n; k++) {
            len += tr.strikes[k].step_length;
            loss += tr.strikes[k].impact_loss;
        }
        const double t_last = tr.strikes[n - 1].t;
        c->speed = t_last > 0.0 ? tr.distance / t_last : NAN;
        c->step_length = len / (double)n;
        c->energy_per_step = loss / (double)n;
        const struct kick_model *md = &q.model;
        const double weight = (md->hip_mass + 2.0 * md->foot_mass) * md->gravity;
        c->cost_of_transport = tr.distance > 0.0
            ? tr.actuator_work / (weight * tr.distance) : NAN;
        const size_t na = n < KICK_SWEEP_ALPHA ? n : KICK_SWEEP_ALPHA;
        c->n_alpha = (int)na;
        for (size_t k = 0; k < na; k++)
            c->alpha[k] = tr.strikes[n - na + k].post.phi1;
    }
    struct kick_settle settle;
    kick_settle_assess(&tr, &settle);
    c->settled = settle.settled ? 1.0 : 0.0;
    c->foot_clearance_min = tr.foot_clearance_min;
    c->rock_back_share = tr.t_end > 0.0 ? tr.rock_back_time / tr.t_end : NAN;
    if (tr.n_strikes > 0) {
        double back = 0.0;
        for (size_t k = 0; k < tr.n_strikes; k++)
            back += tr.strikes[k].rock_back_distance;
        c->rock_back_distance = back / (double)tr.n_strikes;
    }
    if (to)
        hand_on(&q, &tr, to);
    kick_trajectory_free(&tr);

    if (wants(r, KICK_MEASURE_LAMBDA_MAX) || wants(r, KICK_MEASURE_LAMBDA_2)) {
        if (!have_fp) {
            /* from the state the cell started from, before any fixpoint start */
            struct kick_params g;
            if (kick_sweep_cell_params(r, base, i, &g, err, sizeof err) == 0) {
                if (from && from->valid)
                    kick_start_put(&g, &from->at, prior, &n_prior);
                if (kick_fixpoint_find(&g, NULL, &fp) == 0 && fp.found)
                    have_fp = 1;
            }
        }
        c->lambda_max = have_fp && fp.found ? fp.lambda_max : NAN;
        /* the next eigenvalue by modulus: lambda_max's own when they are a
         * complex pair */
        c->lambda_2 = have_fp && fp.found && fp.n >= 2 ? hypot(fp.eig_re[1], fp.eig_im[1]) : NAN;
    }
    return (long)n;
}

/* 1 when a row is computed together: start = continue (a chain) and start =
 * fixpoint (its cells continue from each other's gaits). */
static int by_rows(const struct kick_sweep_result *r)
{
    return r->start == KICK_SWEEP_START_CONTINUE || r->start == KICK_SWEEP_START_FIXPOINT;
}

int kick_sweep_shard_of(const struct kick_sweep_result *r, size_t i, int shards)
{
    if (shards <= 1)
        return 0;
    const size_t unit = by_rows(r) ? i / (size_t)r->axis[0].count : i;
    return (int)(unit % (size_t)shards);
}

size_t kick_sweep_shard_cells(const struct kick_sweep_result *r, int shard, int shards)
{
    if (shards <= 1)
        return r->n_cells;
    size_t n = 0;
    for (size_t i = 0; i < r->n_cells; i++)
        n += kick_sweep_shard_of(r, i, shards) == shard - 1;
    return n;
}

/* ---- in parallel --------------------------------------------------------- */

struct pool {
    struct kick_sweep_result *r;
    const struct kick_params *base;
    struct kick_gait_guess *gaits; /* start = fixpoint: each cell's gait (when it has one) */
    int rows;           /* 1: todo lists rows (their first cells): a chain (start = continue)
                           or a row's search (start = fixpoint, after its cells' own) */
    const size_t *todo; /* cell indices; start = continue: the first cell of each row */
    size_t n_todo;
    size_t n_cells;     /* cells the todo list stands for */
    atomic_size_t next, done; /* next: of todo; done: cells */
    atomic_long strikes;
    volatile sig_atomic_t *stop;
};

/* Cell I of a start = fixpoint row searched again from GUESS (NULL: none)
 * and with RETRIES scaled starts, not from the run's state (searched
 * before); a gait found from GUESS is marked FROM. The cell's starts add
 * up. */
static void search_again(struct pool *pl, size_t i, const struct kick_gait_guess *guess,
                         int retries, enum kick_cell_gait from)
{
    if (!guess && retries == 0)
        return;
    /* Searched again, Newton stops sooner where it finds nothing: on lesson 5's
     * sweeps every gait found from a neighbour's gait or a scaled start
     * takes 5 iterations without meeting a fall, while the searches that
     * find none take 2 to 28, 49 steps on average (its delay/amplitude sweep,
     * 98 of them); at most 8 iterations, and the edge of falling states
     * (fixpoint.c's EDGE_DELTA) met at ten times its distance, find the same
     * gaits there and in its width sweep, in about 5 % less time. */
    static const struct kick_fixpoint_options again = {.max_iter = 8, .edge = 1e-3};
    const struct kick_start_options plan = {.skip_run_state = 1, .guesses = guess,
                                            .n_guesses = guess ? 1 : 0, .retries = retries,
                                            .newton_others = &again};
    struct kick_sweep_cell cell;
    const long s = compute_cell(pl->r, pl->base, i, NULL, NULL, &plan, &cell, &pl->gaits[i]);
    if (cell.gait == KICK_CELL_GAIT_BEFORE)
        cell.gait = from;
    cell.gait_starts += pl->r->cells[i].gait_starts;
    pl->r->cells[i] = cell;
    atomic_fetch_add(&pl->strikes, s);
}

/* 1 when start = fixpoint cell C is one to search again: its settings were
 * good and no gait was found from the run's state. */
static int searches_again(const struct kick_sweep_cell *c)
{
    return c->status == KICK_CELL_NO_GAIT && c->gait == KICK_CELL_GAIT_NONE;
}

/* Steps 2 and 3 of a start = fixpoint row (sweep.h) that starts at cell I,
 * after every cell's own search: left to right from the gait of the cell
 * before, then right to left from the gait of the cell after, and, for a
 * cell with no gait on either side to continue from, the scaled starts (a
 * cell beside a gait that its branch does not reach is where the branch
 * ends: on lesson 5's delay/amplitude sweep none of the 20 such cells found
 * one from a scaled start). Each step reads the row's cells as the one
 * before left them, so the outcome is the row's alone. */
static void search_row(struct pool *pl, size_t i)
{
    const size_t nx = (size_t)pl->r->axis[0].count;
    struct kick_sweep_cell *c = pl->r->cells + i;
    for (size_t k = 1; k < nx && !(pl->stop && *pl->stop); k++)
        if (searches_again(&c[k]) && has_gait(&c[k - 1]))
            search_again(pl, i + k, &pl->gaits[i + k - 1], 0, KICK_CELL_GAIT_BEFORE);
    for (size_t k = nx; k-- > 0 && !(pl->stop && *pl->stop);) {
        if (!searches_again(&c[k]))
            continue;
        const int before = k > 0 && has_gait(&c[k - 1]), after = k + 1 < nx && has_gait(&c[k + 1]);
        search_again(pl, i + k, after ? &pl->gaits[i + k + 1] : NULL,
                     before || after ? 0 : KICK_SWEEP_RETRIES, KICK_CELL_GAIT_AFTER);
    }
}

/* A cell, or with start = continue the row that starts at cell i, from
 * left to right, each cell started where the one before it ended; or with
 * start = fixpoint, after its cells' own search, that row's search. */
static void work_on(struct pool *pl, size_t i)
{
    if (pl->rows && pl->r->start == KICK_SWEEP_START_FIXPOINT) {
        search_row(pl, i);
        return;
    }
    const int chain = pl->rows;
    const size_t nx = chain ? (size_t)pl->r->axis[0].count : 1;
    struct handoff h = {.valid = 0};
    for (size_t k = 0; k < nx; k++) {
        if (k > 0 && pl->stop && *pl->stop)
            break;
        struct kick_sweep_cell cell;
        const long s = compute_cell(pl->r, pl->base, i + k, chain ? &h : NULL,
                                    chain ? &h : NULL, NULL, &cell,
                                    pl->gaits ? &pl->gaits[i + k] : NULL);
        pl->r->cells[i + k] = cell; /* each index is written by one thread only */
        atomic_fetch_add(&pl->strikes, s);
        atomic_fetch_add(&pl->done, 1);
    }
}

static void *worker(void *arg)
{
    struct pool *pl = arg;
    for (;;) {
        if (pl->stop && *pl->stop)
            break;
        const size_t k = atomic_fetch_add(&pl->next, 1);
        if (k >= pl->n_todo)
            break;
        work_on(pl, pl->todo[k]);
    }
    return NULL;
}

static void show_progress(size_t done, size_t total, double elapsed, int final)
{
    const double left = done > 0 ? elapsed * (double)(total - done) / (double)done : 0.0;
    fprintf(stderr, "\rsweep: %zu/%zu cells (%3.0f%%), %.1f s", done, total,
            total ? 100.0 * (double)done / (double)total : 100.0, elapsed);
    if (!final && done > 0)
        fprintf(stderr, ", about %.0f s left   ", left);
    else
        fprintf(stderr, "                    ");
    if (final)
        fprintf(stderr, "\n");
    fflush(stderr);
}

/* Runs the pool's todo list on JOBS threads (fewer when there are fewer
 * items), with a progress line when PROGRESS. 0, or -1 when not even one
 * thread started (message in err). */
static int run_pool(struct pool *pl, int jobs, int progress, double t0, char *err,
                    size_t errlen)
{
    if ((size_t)jobs > pl->n_todo)
        jobs = pl->n_todo > 0 ? (int)pl->n_todo : 1;
    atomic_store(&pl->next, 0);
    pthread_t *th = calloc((size_t)jobs, sizeof *th);
    int started = 0;
    if (!th) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (int j = 0; j < jobs; j++) {
        if (pthread_create(&th[j], NULL, worker, pl) != 0) {
            if (started == 0) {
                snprintf(err, errlen, "cannot start a thread: %s", strerror(errno));
                free(th);
                return -1;
            }
            break; /* run with the threads we have */
        }
        started++;
    }
    if (progress) {
        while (atomic_load(&pl->done) < pl->n_cells && !(pl->stop && *pl->stop)) {
            show_progress(atomic_load(&pl->done), pl->n_cells, now_seconds() - t0, 0);
            const struct timespec ts = {0, 200 * 1000 * 1000};
            nanosleep(&ts, NULL);
            if (atomic_load(&pl->next) >= pl->n_todo + (size_t)started)
                break; /* every worker has taken its last item */
        }
    }
    for (int j = 0; j < started; j++)
        pthread_join(th[j], NULL);
    free(th);
    return 0;
}

int kick_sweep_compute(struct kick_sweep_result *r, const struct kick_params *base,
                       const struct kick_sweep_options *o, char *err, size_t errlen)
{
    static const struct kick_sweep_options defaults = {0, 0, 0, 0, NULL};
    if (!o)
        o = &defaults;
    int shards = o->shards > 1 ? o->shards : 1;
    int shard = shards > 1 ? o->shard : 1;
    if (shard < 1 || shard > shards) {
        snprintf(err, errlen, "shard %d of %d does not exist", shard, shards);
        return -1;
    }
    const int fixpoint = r->start == KICK_SWEEP_START_FIXPOINT;
    size_t *todo = malloc((r->n_cells ? r->n_cells : 1) * sizeof *todo);
    size_t *rows = malloc((r->n_cells ? r->n_cells : 1) * sizeof *rows);
    struct kick_gait_guess *gaits = fixpoint ? calloc(r->n_cells ? r->n_cells : 1,
                                                       sizeof *gaits) : NULL;
    if (!todo || !rows || (fixpoint && !gaits)) {
        free(todo);
        free(rows);
        free(gaits);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    /* The shard's cells, and the first cell of each of its rows. */
    const size_t nx = (size_t)r->axis[0].count;
    size_t n_cells = 0, n_rows = 0;
    for (size_t i = 0; i < r->n_cells; i++)
        if (kick_sweep_shard_of(r, i, shards) == shard - 1) {
            todo[n_cells++] = i;
            if (i % nx == 0)
                rows[n_rows++] = i;
        }

    int jobs = o->jobs;
    if (jobs <= 0) {
        const long nc = sysconf(_SC_NPROCESSORS_ONLN);
        jobs = nc > 0 ? (int)nc : 1;
    }

    struct pool pl;
    memset(&pl, 0, sizeof pl);
    pl.r = r;
    pl.base = base;
    pl.gaits = gaits;
    /* start = continue: the rows' chains; otherwise every cell on its own
     * (start = fixpoint: its search from the run's state), then with start =
     * fixpoint each row's search */
    pl.rows = r->start == KICK_SWEEP_START_CONTINUE;
    pl.todo = pl.rows ? rows : todo;
    pl.n_todo = pl.rows ? n_rows : n_cells;
    pl.n_cells = n_cells;
    atomic_init(&pl.next, 0);
    atomic_init(&pl.done, 0);
    atomic_init(&pl.strikes, 0);
    pl.stop = o->stop;

    const double t0 = now_seconds();
    int rc = run_pool(&pl, jobs, o->progress, t0, err, errlen);
    if (rc == 0 && fixpoint && !(o->stop && *o->stop)) {
        pl.rows = 1;
        pl.todo = rows;
        pl.n_todo = n_rows;
        rc = run_pool(&pl, jobs, 0, t0, err, errlen);
    }
    if (o->progress && rc == 0)
        show_progress(atomic_load(&pl.done), n_cells, now_seconds() - t0, 1);
    free(todo);
    free(rows);
    free(gaits);
    r->wall_seconds = now_seconds() - t0;
    r->strikes = atomic_load(&pl.strikes);
    if (rc)
        return rc;
    return atomic_load(&pl.done) < n_cells || (o->stop && *o->stop) ? 1 : 0;
}

/* ---- values -------------------------------------------------------------- */

double kick_sweep_value(const struct kick_sweep_result *r, size_t i, enum kick_measure m)
{
    if (i >= r->n_cells)
        return NAN;
    const struct kick_sweep_cell *c = &r->cells[i];
    const struct kick_measure_info *mi = kick_measure_info(m);
    if (!mi || c->status == KICK_CELL_PENDING)
        return NAN;
    return mi->value(c);
}

size_t kick_sweep_best(const struct kick_sweep_result *r)
{
    return kick_sweep_best_of(r, r->measure[0]);
}

size_t kick_sweep_best_of(const struct kick_sweep_result *r, enum kick_measure m)
{
    const struct kick_measure_info *mi = kick_measure_info(m);
    if (!mi || mi->best == KICK_BEST_NONE)
        return (size_t)-1;
    const int lower_is_better = mi->best == KICK_BEST_LOWEST;
    /* among the cells that kept walking, if any did */
    int any_walking = 0;
    for (size_t i = 0; i < r->n_cells; i++)
        if (r->cells[i].status == KICK_CELL_DONE
            && r->cells[i].outcome == KICK_OUTCOME_WALKING)
            any_walking = 1;
    size_t best = (size_t)-1;
    double bv = 0.0;
    for (size_t i = 0; i < r->n_cells; i++) {
        const struct kick_sweep_cell *c = &r->cells[i];
        if (c->status != KICK_CELL_DONE)
            continue;
        if (any_walking && mi->best_walking_only && c->outcome != KICK_OUTCOME_WALKING)
            continue;
        const double v = kick_sweep_value(r, i, m);
        if (isnan(v))
            continue;
        if (best == (size_t)-1 || (lower_is_better ? v < bv : v > bv)) {
            best = i;
            bv = v;
        }
    }
    return best;
}

void kick_sweep_search_summary(const struct kick_sweep_result *r, struct kick_sweep_search *s)
{
    memset(s, 0, sizeof *s);
    for (size_t i = 0; i < r->n_cells; i++) {
        const struct kick_sweep_cell *c = &r->cells[i];
        if (c->status == KICK_CELL_PENDING || (unsigned)c->gait > KICK_CELL_GAIT_NONE)
            continue;
        s->by[c->gait]++;
        s->retried += c->gait_starts > 1;
        if (c->gait == KICK_CELL_GAIT_NONE) {
            if (s->by[c->gait] == 1 || c->gait_starts < s->none_min)
                s->none_min = c->gait_starts;
            if (c->gait_starts > s->none_max)
                s->none_max = c->gait_starts;
        }
    }
}

int kick_sweep_best_info(const struct kick_sweep_result *r, enum kick_measure m,
                         struct kick_sweep_best *b)
{
    memset(b, 0, sizeof *b);
    b->cell = kick_sweep_best_of(r, m);
    if (b->cell == (size_t)-1)
        return -1;
    const double v = kick_sweep_value(r, b->cell, m);
    for (size_t i = 0; i < r->n_cells; i++)
        b->ties += kick_sweep_value(r, i, m) == v;
    const int idx[2] = {(int)(b->cell % (size_t)r->axis[0].count),
                        (int)(b->cell / (size_t)r->axis[0].count)};
    for (int a = 0; a < r->n_axes && a < 2; a++)
        b->edge[a] = r->axis[a].numeric && r->axis[a].count > 1
                     && (idx[a] == 0 || idx[a] == r->axis[a].count - 1);
    return 0;
}
