/* start.h - where a run starts, and its simulation from there: the one
 * sequence `kick run` and a sweep's cells share.
 *
 *   1. feedback.target = fixpoint is resolved (kick_feedback_resolve, from
 *      the run's own state), then the run is put on the caller's state when
 *      it gives one (a continued sweep's cells);
 *   2. with a gait search (start = fixpoint), the run's periodic gait is
 *      searched from a list of starts, in order, until Newton converges on
 *      one (analysis/fixpoint.h):
 *        - the run's own state (kick_stride_guess), unless skip_run_state;
 *        - the caller's guesses, in its order (a sweep: the gaits of the
 *          neighbouring cells);
 *        - with retries, the run's state scaled along its ray (stance angle
 *          and both rates times 0.5, 1.5, 2 and 3, the carry kept): each
 *          is tried for one step, and Newton runs from those whose step
 *          lands within 3 % (relative) of where it began, the nearest to a
 *          fixed point first, at most `retries` of them (start.c says why);
 *      the run is put on the gait found (its state, the sine's phase, the
 *      earlier strikes whose kicks are still pending); when none is, it
 *      starts from its own state (initial_when_none) or not at all;
 *   3. the run is simulated.
 * Every step is deterministic: the same settings and guesses give the same
 * start, bit for bit.
 */
#ifndef KICK_ANALYSIS_START_H
#define KICK_ANALYSIS_START_H

#include <stddef.h>

#include "analysis/fixpoint.h"
#include "analysis/stride.h"
#include "sim/params.h"
#include "sim/sim.h"
#include "sim/trajectory.h"

/* A state to start from instead of the run's own: the post-strike state
 * of another run (in a continued sweep, the cell before), the sine's phase
 * there and the strikes before it (s before it, < 0, most recent first) for
 * kicks that run through strikes. */
struct kick_handoff {
    struct kick_state post;
    double phase;
    double prior[KICK_STRIDE_MAX_CARRY];
    int n_prior;
};

/* Puts P on state S: run.phi1, phi2, dphi1, dphi2, run.start = initial, the
 * sine's phase; the earlier strikes into prior[0..*n_prior) when P's kicks
 * carry step durations (else none). */
void kick_start_put(struct kick_params *p, const struct kick_handoff *s, double *prior,
                    int *n_prior);

/* A section state of the stride map (a gait found elsewhere), as a guess. */
struct kick_gait_guess {
    int n;                         /* its dimension (3 + carry): used only by a map of it */
    double x[KICK_STRIDE_MAX_DIM];
};

/* Where the gait a run starts on was found. */
enum kick_gait_from {
    KICK_GAIT_NOT_SEARCHED, /* no search (start = initial) */
    KICK_GAIT_FROM_RUN,     /* from the run's own state */
    KICK_GAIT_FROM_GUESS,   /* from one of the caller's guesses */
    KICK_GAIT_FROM_RETRY,   /* from one of the scaled starts */
    KICK_GAIT_NONE          /* searched from every start, none converged */
};

struct kick_start_options {
    const struct kick_handoff *from; /* not NULL: start there instead of the run's
                                            state (and search from there) */
    int search;                          /* 1: start on the periodic gait */
    int skip_run_state;                  /* 1: not from the run's own state (a search that
                                            tried it before) */
    const struct kick_gait_guess *guesses; /* tried after the run's own state */
    int n_guesses;
    int retries;                         /* Newton searches from the scaled starts, at most */
    const struct kick_fixpoint_options *newton_others; /* Newton's options from the guesses
                                            and scaled starts (NULL: the defaults; the
                                            run's own state always has those) */
    int initial_when_none;               /* no gait: 1 start from the run's own state, 0 not */
};

/* How a run started. */
struct kick_start_how {
    enum kick_gait_from from;
    int starts;                  /* Newton searches run (0 without a search) */
    int guess;                   /* KICK_GAIT_FROM_GUESS: which guess; else -1 */
    struct kick_fixpoint gait;   /* the gait (gait.found), or the search from the run's
                                    own state, which says why it found none */
    struct kick_gait_guess at;   /* the gait's section state (gait.found) */
    double prior[KICK_STRIDE_MAX_CARRY]; /* earlier strikes still pending at t = 0 (of the
                                            gait, or of o->from) */
    int n_prior;
    char why[600];               /* KICK_GAIT_NONE: why (the run's own search, and how many
                                    other starts failed) */
    int sim_rc;                  /* kick_simulate's return (kick_start_run) */
};

/* Steps 1 and 2: resolves P's feedback target, and with o->search puts P on
 * its gait (P->run, actuation.phase, run.start = initial; the earlier
 * strikes in st->prior). Returns 0 when P is ready to simulate (on the
 * gait, or from its own state: st->from says which), 1 when no gait was
 * found and o->initial_when_none is 0, -1 when the feedback's target could
 * not be resolved (message in err). */
int kick_start_prepare(struct kick_params *p, const struct kick_start_options *o,
                       struct kick_start_how *st, char *err, size_t errlen);

/* Steps 1 to 3: kick_start_prepare, then kick_simulate(P, SO, TR) (its
 * return in st->sim_rc) with st's earlier strikes (SO's are not used).
 * Returns what
 * kick_start_prepare returned; TR is filled only when that is 0 (free it
 * then with kick_trajectory_free). */
int kick_start_run(struct kick_params *p, const struct kick_sim_options *so,
                   const struct kick_start_options *o, struct kick_start_how *st,
                   struct kick_trajectory *tr, char *err, size_t errlen);

/* One line for a reader: "fixpoint (the periodic gait found from the run's
 * state)", "initial (no gait found: ...)", ... ("initial" without a
 * search). */
void kick_start_describe(const struct kick_start_how *st, char *buf, size_t n);

#endif
