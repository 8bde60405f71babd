/* fixpoint.h - period-one gaits: fixed points of the stride map, and their stability.
 *
 * A period-one gait is a section state x with P(x) = x (the sine's phase
 * equal modulo 2 pi), P the stride map of stride.h. It is found by Newton's
 * method with a line search (KINSOL, KIN_LINESEARCH) on G(x) = P(x) - x,
 * from the run's initial state as the guess, with the Jacobian of P by
 * finite differences: coordinate j is stepped by
 *
 *     h_j = delta * max(|x_j|, 0.01).
 *
 * For the Newton steps the differences are forward, one one-step
 * simulation a column, with delta = 0.1 sqrt(tol), tol = max(solver.rtol,
 * solver.atol), 3.2e-6 for the default 1e-9: the step's error varies far
 * more smoothly with x than tol (nearby states take the same integrator
 * steps), so truncation (~h) dominates down to far smaller steps, and this
 * delta is three times more accurate than the central differences at
 * cbrt(tol) used before (fixpoint.c gives the figures); where the forward
 * neighbour falls, the backward one is used. The eigenvalues need more: the
 * maps of small, slow gaits are strongly curved (with alpha = 0.04 rad a
 * relative step of 1e-3 moves the leading eigenvalue by 0.01), so at the
 * fixed point the Jacobian is formed again by central differences (two
 * simulations a column; where one side falls, the other side alone) with
 * the map integrated to rtol = atol = 1e-12 and delta = 1e-4, which holds
 * the eigenvalues to about 1e-4 (checked against smaller steps and tighter
 * tolerances in the tests). A step of the walker that falls inside the
 * search is a large residual for the line search to back away from, not
 * an error.
 *
 * Stability: the eigenvalues of the Jacobian of P at the fixed point
 * (LAPACK dgeev, or eigen.c's QR iteration); the gait is stable when every
 * modulus is below 1. Carried durations add eigenvalues near 0 when the
 * kicks end within their step (the map forgets them).
 */
#ifndef KICK_FIXPOINT_H
#define KICK_FIXPOINT_H

#include <stddef.h>
#include <stdio.h>

#include "analysis/stride.h"
#include "sim/params.h"

struct kick_fixpoint_options {
    double ftol;  /* found when max_i |P(x) - x|_i <= ftol;
                     0: max(1e-9, 20 * max(solver.rtol, solver.atol)), and
                     Newton goes on towards 1e-3 * max(rtol, atol) */
    int max_iter; /* Newton iterations; 0: 40 */
    int verbose;  /* 1: one line per map evaluation on stderr */
    double edge;  /* give up at a fall this close (relative) to a state that stepped
                     (fixpoint.c's EDGE_DELTA); 0: 1e-4 */
};

struct kick_fixpoint {
    int found;               /* 1: converged to ftol */
    int n;                   /* dimension of the map */
    double x[KICK_STRIDE_MAX_DIM]; /* the fixed point (or the best point reached) */
    /* the gait, per docs/design.md's fixpoint.csv (valid when found) */
    double alpha;            /* rad, phi1 just after the strike */
    double phi2;             /* rad, the swing angle there (alpha with equal legs) */
    double dphi1, dphi2;     /* rad/s, post-impact rates */
    double phase;            /* rad, sine: phase at the strike; else 0 */
    double period;           /* s per step */
    double step_length;      /* m */
    double speed;            /* m/s */
    double impact_loss;      /* J lost at each strike */
    double actuator_work;    /* J the actuators put in per step */
    double cost_of_transport; /* actuator work / ((M + 2m) g step_length) */
    double jac[KICK_STRIDE_MAX_DIM * KICK_STRIDE_MAX_DIM]; /* dP/dx, row-major */
    double eig_re[KICK_STRIDE_MAX_DIM], eig_im[KICK_STRIDE_MAX_DIM]; /* by modulus */
    double lambda_max;       /* largest modulus */
    int stable;              /* lambda_max < 1 */
    /* how the search went */
    double residual;         /* max_i |P(x) - x|_i at x (NaN if P(x) is undefined) */
    double ftol;             /* the tolerance used */
    long iterations, map_evals;
    int kinsol_flag;
    char message[512];       /* one sentence: found, or why not */
};

/* Finds the gait of the run p, from p->run (and the sine's phase) as the
 * guess. Returns 0 when found, 1 when not (out->message and out->residual
 * say how far it got), -1 on a solver failure or a setting the map cannot
 * handle (out->message says which). */
int kick_fixpoint_find(const struct kick_params *p, const struct kick_fixpoint_options *o,
                       struct kick_fixpoint *out);

/* The same on a map already set up, from the section state x0
 * (continuation: the previous gait as the guess). */
int kick_fixpoint_solve(const struct kick_stride_map *m, const double *x0,
                        const struct kick_fixpoint_options *o, struct kick_fixpoint *out);

/* Fills the stability fields of fp (eig_*, lambda_max, stable) from fp->jac.
 * Returns 0, or -1 when the eigenvalues could not be computed. */
int kick_fixpoint_stability(struct kick_fixpoint *fp);

/* With feedback.target = fixpoint: finds the open-loop gait (the run with
 * feedback off) and puts its post-strike state into p->feedback.target, so
 * that the closed loop has the same gait. Does nothing when there is no
 * feedback or the target is given or already resolved. Every command calls
 * it before it simulates (the simulator refuses an unresolved target).
 * Returns 0, or -1 with a message. */
int kick_feedback_resolve(struct kick_params *p, char *err, size_t errlen);

/* Writes fixpoint.csv's text (docs/design.md, "Output (stable)": header
 * alpha,dphi1,dphi2,period,step_length,speed,lambda_max,stable and one row,
 * then the column EXTRA_NAME of value EXTRA_VALUE unless it is NULL) to F;
 * io/results.c names, opens and checks the file. */
void kick_fixpoint_write_rows(FILE *f, const struct kick_fixpoint *fp, const char *extra_name,
                              const char *extra_value);

/* Prints a readable summary (the gait, eigenvalues, stable or not; or why
 * none was found). */
void kick_fixpoint_print(FILE *to, const struct kick_stride_map *m,
                         const struct kick_fixpoint *fp);

extern const char kick_fixpoint_header[];

#endif
