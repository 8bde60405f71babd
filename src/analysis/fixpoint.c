/* fixpoint.c - period-one gaits with KINSOL; see fixpoint.h. */
#include "analysis/fixpoint.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "analysis/eigen.h"
#include "sim/sim.h"

const char kick_fixpoint_header[] =
    "alpha,dphi1,dphi2,period,step_length,speed,lambda_max,stable";

/* What G = P(x) - x is where P is undefined (the walker falls): large
 * against any residual of a walking state, so the line search backs off. */
#define PENALTY 1e3
#define FD_FLOOR 0.01     /* h_j = delta * max(|x_j|, FD_FLOOR) */
/* Newton's Jacobian: one-sided differences, delta = NEWTON_DELTA sqrt(tol).
 * One step a column instead of central differences' two. Measured at lesson
 * 5's gait (tol = 1e-9) against a central Jacobian at tol = 1e-12: the
 * error is 6 delta in the largest entry down to delta = 1e-7 (the
 * step's noise is far below tol there: the same x a little moved takes the
 * same integrator steps), so this delta, 3.2e-6, errs by 1.8e-3, three
 * times less than the central differences at cbrt(tol) that Newton used
 * before (5.8e-3); a jump of tol in the step (a different integrator step
 * sequence) costs at most tol / delta = 3e-4 more. Newton needs no more,
 * and a shorter difference crosses less often into states that fall. */
#define NEWTON_DELTA 0.1
#define STABILITY_TOL 1e-12 /* integrator tolerance for the stability Jacobian */
#define STABILITY_DELTA 1e-4
/* A search that cannot find a gait spends most of its steps in two ways,
 * measured on lesson 5's delay/amplitude sweep (229 of its 336 cells have
 * no gait): its line search bisects the edge between states that take a
 * step and states that fall (down to KINSOL's step tolerance, 1e-13: some
 * 35 falls of nearly three seconds each), and Newton crawls along that edge
 * for 40 iterations with the residual stuck. The search stops there:
 * EDGE_DELTA: a fall this close (relative, as FD_FLOOR scales it) to the
 *   last state that stepped: ten times below the central differences that
 *   Newton used when this was measured (cbrt(tol), 1e-3 at tol = 1e-9),
 *   far above the integrator's noise;
 * STALL_ITERATIONS: 25 (2n + 1) steps, as many as 25 iterations took with
 *   central differences, without halving the best residual; with today's
 *   one-sided differences the gaits of lesson 5's sweeps stall at most 90
 *   steps (n = 5, delay 0.95 s, A = 0.03 m), against 275 here.
 * Neither moves a found gait: the search that finds one never meets them
 * (every sweep.csv of lesson 5 byte-identical), and the sweep of delay and
 * amplitude took 4.7 s instead of 7.8 s. */
#define EDGE_DELTA 1e-4
#define STALL_ITERATIONS 25
enum give_up { GO_ON, AT_EDGE, STALLED };

struct solve_ctx {
    const struct kick_stride_map *m;
    const struct kick_fixpoint_options *o;
    long evals;
    double best_res; /* smallest max-norm residual seen, and where */
    double best_x[KICK_STRIDE_MAX_DIM];
    char last_reason[256];
    char kin_msg[200];
    int jac_failed; /* the coordinate whose neighbours both fell (jacobian_of), or -1 */
    /* for giving up (EDGE_DELTA, STALL_ITERATIONS) */
    double stepped_x[KICK_STRIDE_MAX_DIM]; /* the last point that took a step (x0 first) */
    double mark_res; /* the best residual when it last halved, and the evals then */
    long mark_evals;
    enum give_up gave_up;
    /* The last step simulated, handed back when the same point is asked
     * for again with the same map: KINSOL evaluates P at an iterate and
     * then its Jacobian there, which starts from P at that same iterate, and
     * the search checks the point KINSOL stopped at once more. The step is
     * deterministic, so the answer is bit for bit the one a new simulation
     * would give; about one step in eight of a search is saved. */
    const struct kick_stride_map *memo_map; /* NULL: nothing held */
    double memo_rtol, memo_atol;            /* the map's tolerances then */
    double memo_x[KICK_STRIDE_MAX_DIM];     /* the point */
    struct kick_stride memo;                /* the step from it */
    int memo_rc;                            /* and kick_stride_apply's return */
};

/* "s" after a count other than one. */
static const char *plural(long n)
{
    return n == 1 ? "" : "s";
}

static double max_norm(int n, const double *r)
{
    double m = 0.0;
    for (int i = 0; i < n; i++)
        m = fmax(m, fabs(r[i]));
    return m;
}

static double tolerance_of(const struct kick_params *p)
{
    return fmax(p->solver.rtol, p->solver.atol);
}

/* P at x; returns 0, or nonzero when undefined (out->reason says why). */
static int eval_map(struct solve_ctx *c, const double *x, struct kick_stride *s)
{
    const size_t bytes = (size_t)c->m->n * sizeof *x;
    if (c->memo_map == c->m && c->memo_rtol == c->m->p.solver.rtol
        && c->memo_atol == c->m->p.solver.atol && memcmp(c->memo_x, x, bytes) == 0) {
        *s = c->memo;
        if (c->memo_rc != 0)
            snprintf(c->last_reason, sizeof c->last_reason, "%s", s->reason);
        return c->memo_rc;
    }
    const int rc = kick_stride_apply(c->m, x, s);
    c->evals++;
    c->memo_map = c->m;
    c->memo_rtol = c->m->p.solver.rtol;
    c->memo_atol = c->m->p.solver.atol;
    memcpy(c->memo_x, x, bytes);
    c->memo = *s;
    c->memo_rc = rc;
    if (c->o && c->o->verbose) {
        fprintf(stderr, "fixpoint: P(");
        for (int i = 0; i < c->m->n; i++)
            fprintf(stderr, "%s%.10g", i ? ", " : "", x[i]);
        if (rc == 0) {
            double r[KICK_STRIDE_MAX_DIM];
            kick_stride_residual(c->m, x, s->x_next, r);
            fprintf(stderr, ") residual %.3e\n", max_norm(c->m->n, r));
        } else {
            fprintf(stderr, ") undefined: %s\n", s->reason);
        }
    }
    if (rc != 0)
        snprintf(c->last_reason, sizeof c->last_reason, "%s", s->reason);
    return rc;
}

/* A fall within EDGE_DELTA of the last point that stepped. */
static int at_edge(const struct solve_ctx *c, const double *x)
{
    for (int i = 0; i < c->m->n; i++)
        if (fabs(x[i] - c->stepped_x[i])
            > (c->o && c->o->edge > 0.0 ? c->o->edge : EDGE_DELTA) * fmax(fabs(x[i]), FD_FLOOR))
            return 0;
    return 1;
}

static int kin_func(N_Vector u, N_Vector f, void *user)
{
    struct solve_ctx *c = user;
    const int n = c->m->n;
    const double *x = N_VGetArrayPointer(u);
    double *g = N_VGetArrayPointer(f);
    struct kick_stride s;
    if (eval_map(c, x, &s) != 0) {
        if (at_edge(c, x)) {
            c->gave_up = AT_EDGE;
            return -1; /* KINSOL stops with KIN_SYSFUNC_FAIL */
        }
        for (int i = 0; i < n; i++)
            g[i] = PENALTY;
        return 0;
    }
    memcpy(c->stepped_x, x, (size_t)n * sizeof *x);
    kick_stride_residual(c->m, x, s.x_next, g);
    const double r = max_norm(n, g);
    if (r < c->best_res) {
        c->best_res = r;
        memcpy(c->best_x, x, (size_t)n * sizeof *x);
    }
    if (c->best_res <= 0.5 * c->mark_res) {
        c->mark_res = c->best_res;
        c->mark_evals = c->evals;
    } else if (c->evals - c->mark_evals > (long)STALL_ITERATIONS * (2 * n + 1)) {
        c->gave_up = STALLED;
        return -1;
    }
    return 0;
}

/* Differences of P (the map of c, or m when given), step delta relative:
 * CENTRAL, or forward only; one-sided the other way where a neighbour is
 * undefined. */
static int jacobian_of(struct solve_ctx *c, const struct kick_stride_map *m, double delta,
                       int central, const double *x, double *jac, double *px)
{
    const struct kick_stride_map *saved = c->m;
    c->m = m;
    const int n = m->n;
    const double step = delta;
    struct kick_stride s0, sp, sm;
    int rc = 1;

    c->jac_failed = -1;
    if (eval_map(c, x, &s0) != 0)
        goto out;
    if (px)
        memcpy(px, s0.x_next, (size_t)n * sizeof *px);
    for (int j = 0; j < n; j++) {
        double xp[KICK_STRIDE_MAX_DIM], xm[KICK_STRIDE_MAX_DIM];
        const double h = step * fmax(fabs(x[j]), FD_FLOOR);
        memcpy(xp, x, (size_t)n * sizeof *x);
        memcpy(xm, x, (size_t)n * sizeof *x);
        xp[j] += h;
        xm[j] -= h;
        const int okp = eval_map(c, xp, &sp) == 0;
        const int okm = (central || !okp) && eval_map(c, xm, &sm) == 0;
        const double *hi = okp ? sp.x_next : s0.x_next, *lo = okm ? sm.x_next : s0.x_next;
        const double span = (okp ? h : 0.0) + (okm ? h : 0.0);
        if (span == 0.0) {
            c->jac_failed = j;
            goto out;
        }
        for (int i = 0; i < n; i++) {
            double d = hi[i] - lo[i];
            if (kick_stride_is_phase(m, i))
                d = kick_wrap_angle(d);
            jac[i * n + j] = d / span;
        }
    }
    rc = 0;
out:
    c->m = saved;
    return rc;
}

/* For Newton: the lesson's tolerance, forward, delta = NEWTON_DELTA sqrt(tol). */
static int jacobian(struct solve_ctx *c, const double *x, double *jac, double *px)
{
    return jacobian_of(c, c->m, NEWTON_DELTA * sqrt(tolerance_of(&c->m->p)), 0, x, jac, px);
}

/* For the eigenvalues: the same map integrated to STABILITY_TOL. */
static int stability_jacobian(struct solve_ctx *c, const double *x, double *jac)
{
    struct kick_stride_map tight = *c->m;
    tight.p.solver.rtol = fmin(tight.p.solver.rtol, STABILITY_TOL);
    tight.p.solver.atol = fmin(tight.p.solver.atol, STABILITY_TOL);
    const int rc = jacobian_of(c, &tight, STABILITY_DELTA, 1, x, jac, NULL);
    if (c->memo_map == &tight)
        c->memo_map = NULL; /* the memo may not outlive the map it names */
    return rc;
}

/* KINSOL wants dG/dx = dP/dx - I, column-major in a dense SUNMatrix. */
static int kin_jac(N_Vector u, N_Vector fu, SUNMatrix J, void *user, N_Vector t1, N_Vector t2)
{
    struct solve_ctx *c = user;
    const int n = c->m->n;
    double jac[KICK_STRIDE_MAX_DIM * KICK_STRIDE_MAX_DIM];
    (void)fu;
    (void)t1;
    (void)t2;
    if (jacobian(c, N_VGetArrayPointer(u), jac, NULL) != 0)
        return 1;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            SM_ELEMENT_D(J, i, j) = jac[i * n + j] - (i == j ? 1.0 : 0.0);
    return 0;
}

static void kin_error(int code, const char *module, const char *function, char *msg,
                      void *user)
{
    struct solve_ctx *c = user;
    (void)code;
    (void)module;
    snprintf(c->kin_msg, sizeof c->kin_msg, "%s: %s", function, msg);
}

/* KINSOL's own KINGetReturnFlagName allocates; these are the ones KINSol returns. */
static const char *kin_flag_name(int flag)
{
    switch (flag) {
    case KIN_SUCCESS: return "KIN_SUCCESS";
    case KIN_INITIAL_GUESS_OK: return "KIN_INITIAL_GUESS_OK";
    case KIN_STEP_LT_STPTOL: return "KIN_STEP_LT_STPTOL (no further progress)";
    case KIN_LINESEARCH_NONCONV: return "KIN_LINESEARCH_NONCONV (the line search failed)";
    case KIN_MAXITER_REACHED: return "KIN_MAXITER_REACHED";
    case KIN_MXNEWT_5X_EXCEEDED: return "KIN_MXNEWT_5X_EXCEEDED (five maximal steps)";
    case KIN_LINESEARCH_BCFAIL: return "KIN_LINESEARCH_BCFAIL";
    case KIN_LINSOLV_NO_RECOVERY: return "KIN_LINSOLV_NO_RECOVERY";
    case KIN_LSETUP_FAIL: return "KIN_LSETUP_FAIL (the Jacobian could not be formed)";
    case KIN_LSOLVE_FAIL: return "KIN_LSOLVE_FAIL (singular Jacobian)";
    case KIN_SYSFUNC_FAIL: return "KIN_SYSFUNC_FAIL";
    case KIN_FIRST_SYSFUNC_ERR: return "KIN_FIRST_SYSFUNC_ERR";
    case KIN_REPTD_SYSFUNC_ERR: return "KIN_REPTD_SYSFUNC_ERR";
    default: return "a KINSOL error";
    }
}

int kick_fixpoint_stability(struct kick_fixpoint *fp)
{
    if (kick_eigenvalues(fp->n, fp->jac, fp->eig_re, fp->eig_im) != 0) {
        fp->lambda_max = NAN;
        fp->stable = 0;
        return -1;
    }
    fp->lambda_max = hypot(fp->eig_re[0], fp->eig_im[0]);
    fp->stable = fp->lambda_max < 1.0;
    return 0;
}

/* Fills the gait's fields from one step at x. */
static void describe(const struct kick_stride_map *m, const struct kick_stride *s,
                     struct kick_fixpoint *fp)
{
    const struct kick_model *md = &m->p.model;
    fp->alpha = fp->x[0];
    fp->phi2 = s->phi2;
    fp->dphi1 = fp->x[1];
    fp->dphi2 = fp->x[2];
    fp->phase = m->carry == KICK_CARRY_PHASE ? fp->x[3] : 0.0;
    fp->period = s->period;
    fp->step_length = s->step_length;
    fp->speed = s->period > 0.0 ? s->step_length / s->period : 0.0;
    fp->impact_loss = s->impact_loss;
    fp->actuator_work = s->actuator_work;
    const double weight = (md->hip_mass + 2.0 * md->foot_mass) * md->gravity;
    fp->cost_of_transport = s->step_length > 0.0
        ? s->actuator_work / (weight * s->step_length) : NAN;
}

int kick_fixpoint_solve(const struct kick_stride_map *m, const double *x0,
                        const struct kick_fixpoint_options *o, struct kick_fixpoint *out)
{
    static const struct kick_fixpoint_options defaults = {0.0, 0, 0, 0.0};
    const int n = m->n;
    struct solve_ctx c;
    struct kick_stride s;
    SUNContext ctx = NULL;
    N_Vector u = NULL, scale = NULL;
    SUNMatrix J = NULL;
    SUNLinearSolver LS = NULL;
    void *kin = NULL;
    int rc = -1;

    if (!o)
        o = &defaults;
    memset(out, 0, sizeof *out);
    memset(&c, 0, sizeof c);
    c.m = m;
    c.o = o;
    c.best_res = INFINITY;
    out->n = n;
    out->lambda_max = NAN;
    out->residual = NAN;
    /* Found below ftol; but Newton is asked for more (the noise of one
     * step's integration is far below the tolerance, and the state's error
     * is the residual times |(I - P')^-1|, hundreds for slow gaits), and a
     * search that ends on that noise floor is still accepted at ftol. */
    out->ftol = o->ftol > 0.0 ? o->ftol : fmax(1e-9, 20.0 * tolerance_of(&m->p));
    const double aim = o->ftol > 0.0 ? o->ftol : fmax(1e-14, 1e-3 * tolerance_of(&m->p));
    memcpy(out->x, x0, (size_t)n * sizeof *x0);
    for (int i = n; i < KICK_STRIDE_MAX_DIM; i++)
        out->x[i] = 0.0;

    /* The guess must at least take a step. */
    const int rc0 = eval_map(&c, x0, &s);
    if (rc0 != 0) {
        snprintf(out->message, sizeof out->message,
                 "no gait found: from the initial guess the walker does not complete a "
                 "step (%.200s)", s.reason);
        out->map_evals = c.evals;
        return rc0 < 0 ? -1 : 1;
    }
    {
        double r[KICK_STRIDE_MAX_DIM];
        kick_stride_residual(m, x0, s.x_next, r);
        c.best_res = max_norm(n, r);
        memcpy(c.best_x, x0, (size_t)n * sizeof *x0);
        c.mark_res = c.best_res;
        c.mark_evals = c.evals;
        memcpy(c.stepped_x, x0, (size_t)n * sizeof *x0);
    }

    if (SUNContext_Create(NULL, &ctx) != 0) {
        snprintf(out->message, sizeof out->message, "KINSOL: no SUNContext");
        return -1;
    }
    u = N_VNew_Serial(n, ctx);
    scale = N_VNew_Serial(n, ctx);
    J = u ? SUNDenseMatrix(n, n, ctx) : NULL;
    LS = J ? SUNLinSol_Dense(u, J, ctx) : NULL;
    kin = KINCreate(ctx);
    if (!u || !scale || !J || !LS || !kin) {
        snprintf(out->message, sizeof out->message, "KINSOL: out of memory");
        goto done;
    }
    memcpy(N_VGetArrayPointer(u), x0, (size_t)n * sizeof *x0);
    N_VConst(1.0, scale); /* rad, rad/s, s: all of order one */
    if (KINSetErrHandlerFn(kin, kin_error, &c) != KIN_SUCCESS
        || KINInit(kin, kin_func, u) != KIN_SUCCESS
        || KINSetUserData(kin, &c) != KIN_SUCCESS
        || KINSetLinearSolver(kin, LS, J) != KIN_SUCCESS
        || KINSetJacFn(kin, kin_jac) != KIN_SUCCESS
        || KINSetFuncNormTol(kin, aim) != KIN_SUCCESS
        || KINSetScaledStepTol(kin, 1e-13) != KIN_SUCCESS
        || KINSetNumMaxIters(kin, o->max_iter > 0 ? o->max_iter : 40) != KIN_SUCCESS
        || KINSetMaxSetupCalls(kin, 1) != KIN_SUCCESS /* a fresh Jacobian every step */
        || KINSetMaxNewtonStep(kin, 1.0) != KIN_SUCCESS) {
        snprintf(out->message, sizeof out->message, "KINSOL setup failed: %s", c.kin_msg);
        goto done;
    }
    const int flag = KINSol(kin, u, KIN_LINESEARCH, scale, scale);
    out->kinsol_flag = flag;
    long nni = 0;
    out->iterations = KINGetNumNonlinSolvIters(kin, &nni) == KIN_SUCCESS ? nni : -1;

    /* Where KINSOL stopped, or the best point it passed if that is better
     * (a line search that gave up may leave u at a worse point). */
    double *xu = N_VGetArrayPointer(u);
    double r[KICK_STRIDE_MAX_DIM];
    double res = INFINITY;
    if (eval_map(&c, xu, &s) == 0) {
        kick_stride_residual(m, xu, s.x_next, r);
        res = max_norm(n, r);
    }
    if (!(res <= c.best_res)) {
        memcpy(xu, c.best_x, (size_t)n * sizeof *xu);
        if (eval_map(&c, xu, &s) == 0) {
            kick_stride_residual(m, xu, s.x_next, r);
            res = max_norm(n, r);
        }
    }
    memcpy(out->x, xu, (size_t)n * sizeof *xu);
    if (m->carry == KICK_CARRY_PHASE)
        out->x[3] = fmod(out->x[3], 2.0 * M_PI) + (out->x[3] < 0.0 ? 2.0 * M_PI : 0.0);
    out->residual = isfinite(res) ? res : NAN;
    out->found = res <= out->ftol;

    if (!out->found) {
        if (c.gave_up == GO_ON)
            snprintf(out->message, sizeof out->message,
                     "no gait found: Newton (KINSOL) stopped with %s after %ld iteration%s; "
                     "the residual |P(x) - x| reached %.3g (tolerance %.3g)%s%.150s",
                     kin_flag_name(flag), nni, plural(nni), out->residual, out->ftol,
                     c.kin_msg[0] ? "; KINSOL: " : "", c.kin_msg);
        else
            snprintf(out->message, sizeof out->message,
                     "no gait found: Newton stopped after %ld iteration%s, %s; the residual "
                     "|P(x) - x| reached %.3g (tolerance %.3g)",
                     nni, plural(nni), c.gave_up == AT_EDGE
                         ? "its line search on the edge between states that take a step and "
                           "states that fall"
                         : "the residual no longer shrinking",
                     out->residual, out->ftol);
        describe(m, &s, out);
        rc = 1;
        goto done;
    }
    describe(m, &s, out);
    if (stability_jacobian(&c, out->x, out->jac) != 0) {
        /* Nothing of the Jacobian is kept: its columns before the one that
         * failed are not the map's derivative at a gait whose stability is
         * known, and no eigenvalue is made of them. */
        memset(out->jac, 0, sizeof out->jac);
        if (c.jac_failed >= 0)
            snprintf(out->message, sizeof out->message,
                     "gait found (residual %.3g), but its stability could not be computed: "
                     "the Jacobian of the stride map needs a step from the gait with %s "
                     "changed by %.0e (relative) up or down, and both fall (%.200s)",
                     out->residual, kick_stride_coord_name(m, c.jac_failed), STABILITY_DELTA,
                     c.last_reason);
        else
            snprintf(out->message, sizeof out->message,
                     "gait found (residual %.3g), but its stability could not be computed: "
                     "the step from the gait itself, integrated to %.0e, falls (%.200s)",
                     out->residual, STABILITY_TOL, c.last_reason);
        out->lambda_max = NAN;
        out->stable = 0;
        rc = 0;
        goto done;
    }
    if (kick_fixpoint_stability(out) != 0) {
        snprintf(out->message, sizeof out->message,
                 "gait found (residual %.3g), but its stability could not be computed: "
                 "the eigenvalue solver (%s) did not converge on its Jacobian",
                 out->residual, kick_eigen_uses_lapacke() ? "LAPACK dgeev" : "QR iteration");
        rc = 0;
        goto done;
    }
    snprintf(out->message, sizeof out->message,
             "%s gait found: residual %.3g after %ld Newton iteration%s; largest eigenvalue "
             "modulus %.6g", out->stable ? "stable" : "unstable", out->residual, nni,
             plural(nni), out->lambda_max);
    rc = 0;
done:
    out->map_evals = c.evals;
    if (kin)
        KINFree(&kin);
    if (LS)
        SUNLinSolFree(LS);
    if (J)
        SUNMatDestroy(J);
    if (u)
        N_VDestroy(u);
    if (scale)
        N_VDestroy(scale);
    SUNContext_Free(&ctx);
    return rc;
}

int kick_feedback_resolve(struct kick_params *p, char *err, size_t errlen)
{
    struct kick_feedback_target *tg = &p->feedback.target;
    if (p->feedback.setting == KICK_FEEDBACK_NONE || tg->resolved)
        return 0;
    struct kick_params q = *p;
    struct kick_fixpoint fp;
    q.feedback.setting = KICK_FEEDBACK_NONE;
    if (kick_fixpoint_find(&q, NULL, &fp) != 0 || !fp.found) {
        snprintf(err, errlen,
                 "feedback.target = fixpoint, but the open-loop gait (feedback off) was not "
                 "found: %s; give the target as three numbers (feedback.target = ALPHA DPHI1 "
                 "DPHI2) or start nearer a gait",
                 fp.message);
        return -1;
    }
    tg->value[0] = fp.alpha;
    tg->value[1] = fp.dphi1;
    tg->value[2] = fp.dphi2;
    tg->resolved = 1;
    return 0;
}

int kick_fixpoint_find(const struct kick_params *p_in, const struct kick_fixpoint_options *o,
                       struct kick_fixpoint *out)
{
    struct kick_stride_map m;
    double x0[KICK_STRIDE_MAX_DIM];
    struct kick_params resolved = *p_in;
    const struct kick_params *p = &resolved;
    memset(out, 0, sizeof *out);
    if (kick_feedback_resolve(&resolved, out->message, sizeof out->message)) {
        out->residual = NAN;
        out->lambda_max = NAN;
        return -1;
    }
    if (kick_stride_init(&m, p, out->message, sizeof out->message)) {
        out->residual = NAN;
        out->lambda_max = NAN;
        return -1;
    }
    kick_stride_guess(&m, x0);
    return kick_fixpoint_solve(&m, x0, o, out);
}

void kick_fixpoint_write_rows(FILE *f, const struct kick_fixpoint *fp, const char *extra_name,
                              const char *extra_value)
{
    fprintf(f, "%s%s%s\n", kick_fixpoint_header, extra_name ? "," : "",
            extra_name ? extra_name : "");
    fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d%s%s\n", fp->alpha, fp->dphi1,
            fp->dphi2, fp->period, fp->step_length, fp->speed, fp->lambda_max,
            fp->stable ? 1 : 0, extra_name ? "," : "", extra_name ? extra_value : "");
}

void kick_fixpoint_print(FILE *to, const struct kick_stride_map *m,
                         const struct kick_fixpoint *fp)
{
    if (!fp->found) {
        fprintf(to, "%s\n", fp->message);
        if (isfinite(fp->residual)) {
            fprintf(to, "  closest state reached:");
            for (int i = 0; i < fp->n; i++)
                fprintf(to, " %s = %.6g", kick_stride_coord_name(m, i), fp->x[i]);
            fprintf(to, "\n");
        }
        return;
    }
    fprintf(to, "period-one gait (%s), residual %.2g after %ld Newton iteration%s, "
                "%ld one-step simulation%s\n",
            isnan(fp->lambda_max) ? "stability unknown" : fp->stable ? "STABLE" : "UNSTABLE",
            fp->residual, fp->iterations, plural(fp->iterations), fp->map_evals,
            plural(fp->map_evals));
    fprintf(to, "  alpha (stance angle after the strike)  %12.6f rad\n", fp->alpha);
    if (fp->phi2 != fp->alpha)
        fprintf(to, "  phi2 (swing angle after the strike)    %12.6f rad\n", fp->phi2);
    fprintf(to, "  dphi1, dphi2 after the strike          %12.6f %12.6f rad/s\n", fp->dphi1,
            fp->dphi2);
    if (m->carry == KICK_CARRY_PHASE)
        fprintf(to, "  sine phase at the strike               %12.6f rad\n", fp->phase);
    fprintf(to, "  step period                            %12.6f s\n", fp->period);
    fprintf(to, "  step length                            %12.6f m\n", fp->step_length);
    fprintf(to, "  speed                                  %12.6f m/s\n", fp->speed);
    fprintf(to, "  energy lost per strike                 %12.6g J\n", fp->impact_loss);
    fprintf(to, "  actuator work per step                 %12.6g J\n", fp->actuator_work);
    fprintf(to, "  cost of transport                      %12.6g\n", fp->cost_of_transport);
    if (isnan(fp->lambda_max)) {
        /* no eigenvalue was computed: none is printed */
        fprintf(to, "  %s\n", fp->message);
        return;
    }
    fprintf(to, "  eigenvalues of the stride map's Jacobian (%s):\n",
            kick_eigen_uses_lapacke() ? "LAPACK dgeev" : "QR iteration");
    for (int i = 0; i < fp->n; i++) {
        if (fp->eig_im[i] != 0.0)
            fprintf(to, "    %12.6f %+12.6fi   |lambda| = %.6f\n", fp->eig_re[i],
                    fp->eig_im[i], hypot(fp->eig_re[i], fp->eig_im[i]));
        else
            fprintf(to, "    %12.6f                |lambda| = %.6f\n", fp->eig_re[i],
                    fabs(fp->eig_re[i]));
    }
    fprintf(to, "  largest modulus %.6f: %s\n", fp->lambda_max,
            fp->stable ? "stable (all inside the unit circle)"
                       : "unstable (an eigenvalue on or outside the unit circle)");
}
