/* integrator.h - the ODE integrator behind the simulator: CVODE or ARKODE.
 *
 * One small interface over the SUNDIALS calls sim.c makes, so that the
 * integration method is a setting (solver.method): ARKODE's explicit
 * Dormand-Prince 5(4) pair (ERKStep; dopri, the default since issue 34), or
 * CVODE's variable-order Adams-Moulton with fixed-point iteration (adams,
 * with which the published checks were first made), with the same
 * tolerances, root functions and stop times. Both locate roots to their
 * own tolerance and restart the same way, so the simulator does not know
 * which one runs.
 *
 * Options weighed (issues 14, 34): per strike of the paper's biped at rtol
 * 1e-9, CVODE takes about twice as many steps as Dormand-Prince but half
 * the RHS evaluations, and dopri is about twice as fast; at rtol 1e-10 and
 * tighter Adams' higher orders win (lessons 6 and 9). Which is faster is
 * measured by bench_sim, not assumed (docs/performance.md).
 */
#ifndef KICK_INTEGRATOR_H
#define KICK_INTEGRATOR_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_nonlinearsolver.h>

#include "sim/params.h"

enum kick_integrate_status {
    KICK_INTEGRATE_FAILED = -1, /* the integrator gave up; its message was reported */
    KICK_INTEGRATE_REACHED = 0, /* reached tout (or the stop time) */
    KICK_INTEGRATE_ROOT = 1     /* stopped at a root of the root functions */
};

struct kick_integrator {
    enum kick_method method;
    void *mem;                /* CVODE or ARKODE memory */
    SUNNonlinearSolver nls;   /* CVODE's fixed-point solver (adams), else NULL */
    int (*f)(sunrealtype t, N_Vector y, N_Vector ydot, void *user); /* ERKStepReInit needs it */
    int n_roots;              /* root functions given (none: no root counts to ask for) */
};

/* The problem: y' = f(t, y) with user data, n_roots root functions g and
 * their directions, tolerances, the step cap, a fixed first step and an
 * error handler (SUNDIALS' signature) that gets the same user data. */
struct kick_integrator_problem {
    int (*f)(sunrealtype t, N_Vector y, N_Vector ydot, void *user);
    int (*g)(sunrealtype t, N_Vector y, sunrealtype *g, void *user);
    int n_roots;              /* 0: no root functions */
    const int *directions;    /* n_roots of -1, 0, +1 */
    double rtol, atol;
    long max_steps;
    double first_step;        /* s, the first step after every (re)start */
    void *user;
    void (*error)(int code, const char *module, const char *function, char *msg, void *user);
    /* the error weights from rtol and atol, with the same user data; NULL:
     * the integrator's own (the same numbers, in more calls) */
    int (*weights)(N_Vector y, N_Vector w, void *user);
};

/* Creates the integrator at t = 0 with y. Returns 0, or -1 (free it anyway). */
int kick_integrator_create(struct kick_integrator *it, enum kick_method method, SUNContext ctx,
                           N_Vector y, const struct kick_integrator_problem *pb);
int kick_integrator_reinit(struct kick_integrator *it, double t, N_Vector y);
int kick_integrator_set_stop(struct kick_integrator *it, double t_stop);

/* Integrates towards tout; *t_reached is where it stopped. With one_step,
 * it takes one internal step at most (tout gives only the direction) and
 * returns there, at a root or at the stop time: the caller then samples
 * that step with kick_integrator_dense. Without, it steps on to tout, a
 * root or the stop time (and interpolates y at tout). Either way the steps
 * and the roots are the same: the root search covers whole steps. */
enum kick_integrate_status kick_integrator_step(struct kick_integrator *it, double tout,
                                                N_Vector y, double *t_reached, int one_step);

/* y at t from the integrator's own interpolant over its last step (CVODE's
 * Nordsieck history, ARKODE's Hermite interpolant): t must lie within that
 * step. The same numbers a tout of t returns, to the last bit. */
int kick_integrator_dense(struct kick_integrator *it, double t, N_Vector y);

/* Which root functions have a root at the last ROOT return (n_roots ints). */
int kick_integrator_roots(struct kick_integrator *it, int *info);

/* Steps, RHS and root-function evaluations since the last (re)start. */
void kick_integrator_stats(struct kick_integrator *it, long *steps, long *rhs, long *roots);

void kick_integrator_free(struct kick_integrator *it);

#endif
