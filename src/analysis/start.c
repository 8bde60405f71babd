/* start.c - where a run starts, and its simulation from there; see start.h. */
#include "analysis/start.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The run's state scaled along its ray, for the retries: gaits of one
 * walker and one kick differ mostly in size (the stance angle and both
 * rates grow together: lesson 5's gaits keep dphi1 / alpha within 1 % of
 * -3.66 from alpha = 0.04 to 0.1 rad). */
static const double retry_scale[] = {0.5, 1.5, 2.0, 3.0};
#define N_RETRY_SCALES (sizeof retry_scale / sizeof retry_scale[0])

/* A scaled start is tried only when one step from it lands this near
 * where it began (relative_residual): lesson 5's gaits at widths 0.45-0.6 s,
 * which its run's state misses, are found from scaled starts at 0.007 to
 * 0.028, while over the delays of its delay/amplitude sweep that have no
 * gait, nine in ten scaled starts that step are further (0.01 to 0.7), and
 * each search from one costs some 40 simulated steps. */
#define RETRY_NEAR 0.03

/* max_i |P(x) - x|_i / (|x_i| + 0.05): how near a fixed point x is, in
 * proportion (the order in which the retries are tried). */
static double relative_residual(const struct kick_stride_map *m, const double *x,
                                const double *px)
{
    double r[KICK_STRIDE_MAX_DIM], s = 0.0;
    kick_stride_residual(m, x, px, r);
    for (int i = 0; i < m->n; i++)
        s = fmax(s, fabs(r[i]) / (fabs(x[i]) + 0.05));
    return s;
}

/* Newton from X on map M; 1 when it converged (the gait in *fp). */
/* Newton from X on map M with options FO (NULL: the defaults); 1 when it
 * converged (the gait in *fp). */
static int converges(const struct kick_stride_map *m, const double *x, struct kick_fixpoint *fp,
                     const struct kick_fixpoint_options *fo)
{
    return kick_fixpoint_solve(m, x, fo, fp) == 0 && fp->found;
}

/* The scaled starts that take a step, nearest a fixed point first (ties in
 * the list's order), into x[]; how many. */
static int retry_starts(const struct kick_stride_map *m, const double *x0,
                        double x[N_RETRY_SCALES][KICK_STRIDE_MAX_DIM])
{
    double score[N_RETRY_SCALES] = {0}; /* set below for every j < n; cppcheck cannot see it */
    int n = 0;
    for (size_t k = 0; k < N_RETRY_SCALES; k++) {
        double y[KICK_STRIDE_MAX_DIM];
        memcpy(y, x0, sizeof y);
        for (int i = 0; i < 3; i++)
            y[i] *= retry_scale[k];
        struct kick_stride s;
        if (kick_stride_apply(m, y, &s) != 0)
            continue;
        const double sc = relative_residual(m, y, s.x_next);
        if (!(sc <= RETRY_NEAR))
            continue;
        int j = n++;
        for (; j > 0 && score[j - 1] > sc; j--) {
            score[j] = score[j - 1];
            memcpy(x[j], x[j - 1], sizeof x[j]);
        }
        score[j] = sc;
        memcpy(x[j], y, sizeof x[j]);
    }
    return n;
}

/* Puts P on the gait st->gait of map M (found). 0, or -1 when the gait is
 * not a state a run can start from (message in err). */
static int put_on_gait(struct kick_params *p, const struct kick_stride_map *m,
                       struct kick_start_how *st, char *err, size_t errlen)
{
    struct kick_params q;
    if (kick_stride_start(m, st->gait.x, &q, st->prior, &st->n_prior, err, errlen))
        return -1;
    p->run.phi1 = q.run.phi1;
    p->run.phi2 = q.run.phi2;
    p->run.dphi1 = q.run.dphi1;
    p->run.dphi2 = q.run.dphi2;
    p->actuation.phase = q.actuation.phase;
    p->run.start = KICK_START_INITIAL;
    st->at.n = m->n;
    memcpy(st->at.x, st->gait.x, sizeof st->at.x);
    return 0;
}


/* Step 2: the search. Sets st->from (never NOT_SEARCHED) and, when a gait
 * was found, puts P on it. */
static void search(struct kick_params *p, const struct kick_start_options *o,
                   struct kick_start_how *st)
{
    struct kick_stride_map m;
    char err[512];
    double x0[KICK_STRIDE_MAX_DIM];
    st->from = KICK_GAIT_NONE;
    /* the run's own map and state, for its own search and the scaled starts */
    const int own_map = !o->skip_run_state || o->retries > 0;
    if (own_map) {
        if (kick_stride_init(&m, p, err, sizeof err)) {
            snprintf(st->why, sizeof st->why, "no gait found: %s", err);
            return;
        }
        kick_stride_guess(&m, x0);
    }
    if (!o->skip_run_state) {
        st->starts = 1;
        if (converges(&m, x0, &st->gait, NULL)) {
            st->from = KICK_GAIT_FROM_RUN;
            if (put_on_gait(p, &m, st, err, sizeof err) == 0)
                return;
            st->from = KICK_GAIT_NONE;
            snprintf(st->why, sizeof st->why, "no gait found: %s", err);
            return;
        }
    } else {
        snprintf(st->gait.message, sizeof st->gait.message,
                 "no gait found from the run's state (searched before)");
    }
    const struct kick_fixpoint own = st->gait;
    struct kick_fixpoint fp;
    for (int g = 0; g < o->n_guesses; g++) {
        /* the map of the guess's own carry (pulses: as many step durations) */
        const struct kick_gait_guess *gs = &o->guesses[g];
        struct kick_stride_map mg;
        if (gs->n < 3 || kick_stride_init_k(&mg, p, gs->n - 3, err, sizeof err) || mg.n != gs->n)
            continue; /* a state of another map */
        st->starts++;
        if (converges(&mg, gs->x, &fp, o->newton_others)) {
            st->gait = fp;
            st->from = KICK_GAIT_FROM_GUESS;
            st->guess = g;
            if (put_on_gait(p, &mg, st, err, sizeof err) == 0)
                return;
            st->from = KICK_GAIT_NONE;
        }
    }
    if (o->retries > 0) {
        double x[N_RETRY_SCALES][KICK_STRIDE_MAX_DIM];
        const int n = retry_starts(&m, x0, x);
        for (int k = 0; k < n && k < o->retries; k++) {
            st->starts++;
            if (converges(&m, x[k], &fp, o->newton_others)) {
                st->gait = fp;
                st->from = KICK_GAIT_FROM_RETRY;
                if (put_on_gait(p, &m, st, err, sizeof err) == 0)
                    return;
                st->from = KICK_GAIT_NONE;
            }
        }
    }
    st->gait = own;
    const int others = st->starts - (o->skip_run_state ? 0 : 1);
    if (others > 0)
        snprintf(st->why, sizeof st->why, "%.400s; nor from %d other start%s", own.message,
                 others, others == 1 ? "" : "s");
    else
        snprintf(st->why, sizeof st->why, "%s", own.message);
}

int kick_start_prepare(struct kick_params *p, const struct kick_start_options *o,
                       struct kick_start_how *st, char *err, size_t errlen)
{
    memset(st, 0, sizeof *st);
    st->from = KICK_GAIT_NOT_SEARCHED;
    st->guess = -1;
    st->gait.lambda_max = NAN;
    st->gait.residual = NAN;
    if (kick_feedback_resolve(p, err, errlen))
        return -1;
    if (o && o->from)
        kick_start_put(p, o->from, st->prior, &st->n_prior);
    if (!o || !o->search)
        return 0;
    const struct kick_params own = *p;
    double own_prior[KICK_STRIDE_MAX_CARRY];
    const int n_own = st->n_prior;
    memcpy(own_prior, st->prior, sizeof own_prior);
    search(p, o, st);
    if (st->from != KICK_GAIT_NONE)
        return 0;
    if (!o->initial_when_none)
        return 1;
    /* from the run's own state (or the caller's) */
    *p = own;
    p->run.start = KICK_START_INITIAL;
    st->n_prior = n_own;
    memcpy(st->prior, own_prior, sizeof own_prior);
    return 0;
}

void kick_start_put(struct kick_params *p, const struct kick_handoff *s, double *prior,
                    int *n_prior)
{
    p->run.phi1 = s->post.phi1;
    p->run.phi2 = s->post.phi2;
    p->run.dphi1 = s->post.dphi1;
    p->run.dphi2 = s->post.dphi2;
    p->run.start = KICK_START_INITIAL;
    if (p->actuation.profile == KICK_PROFILE_SINE)
        p->actuation.phase = s->phase;
    const struct kick_drive_settings ds = kick_params_drives(p);
    *n_prior = kick_drives_carry(&ds) == KICK_CARRY_DURATIONS ? s->n_prior : 0;
    for (int k = 0; k < *n_prior; k++)
        prior[k] = s->prior[k];
}

int kick_start_run(struct kick_params *p, const struct kick_sim_options *so,
                   const struct kick_start_options *o, struct kick_start_how *st,
                   struct kick_trajectory *tr, char *err, size_t errlen)
{
    const int rc = kick_start_prepare(p, o, st, err, errlen);
    if (rc != 0)
        return rc;
    struct kick_sim_options with = so ? *so : (struct kick_sim_options){.record_samples = 0};
    with.prior_strikes = st->prior;
    with.n_prior_strikes = st->n_prior;
    st->sim_rc = kick_simulate(p, &with, tr);
    return 0;
}

void kick_start_describe(const struct kick_start_how *st, char *buf, size_t n)
{
    switch (st->from) {
    case KICK_GAIT_NOT_SEARCHED:
        snprintf(buf, n, "initial");
        return;
    case KICK_GAIT_FROM_RUN:
        snprintf(buf, n, "fixpoint (the periodic gait, found from the run's state)");
        return;
    case KICK_GAIT_FROM_GUESS:
        snprintf(buf, n, "fixpoint (the periodic gait, found from gait %d given, start %d)",
                 st->guess + 1, st->starts);
        return;
    case KICK_GAIT_FROM_RETRY:
        snprintf(buf, n, "fixpoint (the periodic gait, found from the run's state scaled, "
                         "start %d)", st->starts);
        return;
    case KICK_GAIT_NONE:
        snprintf(buf, n, "initial (%s)", st->why);
        return;
    }
}
