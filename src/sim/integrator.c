/* integrator.c - CVODE or ARKODE's ERKStep behind one interface; see
 * integrator.h. Every SUNDIALS return value is checked here. */
#include "sim/integrator.h"

#include <arkode/arkode.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <cvode/cvode.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "sim/small_vector.h"

int kick_integrator_create(struct kick_integrator *it, enum kick_method method, SUNContext ctx,
                           N_Vector y, const struct kick_integrator_problem *pb)
{
    it->method = method;
    it->mem = NULL;
    it->nls = NULL;
    it->f = pb->f;
    it->n_roots = pb->n_roots;
    /* fused vector operations: a Runge-Kutta step's sums in one call each
     * (dopri: 10,300 -> 13,900 strikes/s on the Figure 3 step, bench_sim);
     * CVODE's Adams updates its history with them too, bit for bit the same
     * sums (every lesson's CSVs byte-identical) in fewer calls */
    if (N_VEnableFusedOps_Serial(y, SUNTRUE) != 0 || kick_small_vector_ops(y) != 0)
        return -1;
    if (method == KICK_METHOD_ADAMS) {
        void *mem = CVodeCreate(CV_ADAMS, ctx);
        it->mem = mem;
        if (!mem)
            return -1;
        if (CVodeSetErrHandlerFn(mem, pb->error, pb->user) != CV_SUCCESS
            || CVodeInit(mem, pb->f, 0.0, y) != CV_SUCCESS
            || (pb->weights ? CVodeWFtolerances(mem, pb->weights)
                            : CVodeSStolerances(mem, pb->rtol, pb->atol)) != CV_SUCCESS
            || CVodeSetUserData(mem, pb->user) != CV_SUCCESS
            || CVodeSetMaxNumSteps(mem, pb->max_steps) != CV_SUCCESS
            /* a fixed first step, so that the steps CVODE takes (and so the
             * results, to the last bit) do not depend on the output clock:
             * its own first-step estimate looks at the first output time */
            || CVodeSetInitStep(mem, pb->first_step) != CV_SUCCESS)
            return -1;
        if (pb->n_roots > 0 && (CVodeRootInit(mem, pb->n_roots, pb->g) != CV_SUCCESS
                                || CVodeSetRootDirection(mem, (int *)pb->directions) != CV_SUCCESS))
            return -1;
        it->nls = SUNNonlinSol_FixedPoint(y, 0, ctx);
        if (!it->nls || CVodeSetNonlinearSolver(mem, it->nls) != CV_SUCCESS)
            return -1;
        return 0;
    }
    void *mem = ERKStepCreate(pb->f, 0.0, y, ctx);
    it->mem = mem;
    if (!mem)
        return -1;
    if (ERKStepSetErrHandlerFn(mem, pb->error, pb->user) != ARK_SUCCESS
        || ERKStepSetTableNum(mem, ARKODE_DORMAND_PRINCE_7_4_5) != ARK_SUCCESS
        || (pb->weights ? ERKStepWFtolerances(mem, pb->weights)
                        : ERKStepSStolerances(mem, pb->rtol, pb->atol)) != ARK_SUCCESS
        || ERKStepSetUserData(mem, pb->user) != ARK_SUCCESS
        || ERKStepSetMaxNumSteps(mem, pb->max_steps) != ARK_SUCCESS
        || ERKStepSetInitStep(mem, pb->first_step) != ARK_SUCCESS)
        return -1;
    if (pb->n_roots > 0 && (ERKStepRootInit(mem, pb->n_roots, pb->g) != ARK_SUCCESS
                            || ERKStepSetRootDirection(mem, (int *)pb->directions) != ARK_SUCCESS))
        return -1;
    return 0;
}

int kick_integrator_reinit(struct kick_integrator *it, double t, N_Vector y)
{
    if (it->method == KICK_METHOD_ADAMS)
        return CVodeReInit(it->mem, t, y) == CV_SUCCESS ? 0 : -1;
    /* ERKStepReInit keeps the options, the table and the root functions */
    return ERKStepReInit(it->mem, it->f, t, y) == ARK_SUCCESS ? 0 : -1;
}

int kick_integrator_set_stop(struct kick_integrator *it, double t_stop)
{
    if (it->method == KICK_METHOD_ADAMS)
        return CVodeSetStopTime(it->mem, t_stop) == CV_SUCCESS ? 0 : -1;
    return ERKStepSetStopTime(it->mem, t_stop) == ARK_SUCCESS ? 0 : -1;
}

enum kick_integrate_status kick_integrator_step(struct kick_integrator *it, double tout,
                                                N_Vector y, double *t_reached, int one_step)
{
    sunrealtype tret = 0.0;
    int flag;
    if (it->method == KICK_METHOD_ADAMS) {
        flag = CVode(it->mem, tout, y, &tret, one_step ? CV_ONE_STEP : CV_NORMAL);
        *t_reached = tret;
        return flag < 0 ? KICK_INTEGRATE_FAILED
             : flag == CV_ROOT_RETURN ? KICK_INTEGRATE_ROOT : KICK_INTEGRATE_REACHED;
    }
    flag = ERKStepEvolve(it->mem, tout, y, &tret, one_step ? ARK_ONE_STEP : ARK_NORMAL);
    *t_reached = tret;
    return flag < 0 ? KICK_INTEGRATE_FAILED
         : flag == ARK_ROOT_RETURN ? KICK_INTEGRATE_ROOT : KICK_INTEGRATE_REACHED;
}

int kick_integrator_dense(struct kick_integrator *it, double t, N_Vector y)
{
    if (it->method == KICK_METHOD_ADAMS)
        return CVodeGetDky(it->mem, t, 0, y) == CV_SUCCESS ? 0 : -1;
    return ERKStepGetDky(it->mem, t, 0, y) == ARK_SUCCESS ? 0 : -1;
}

int kick_integrator_roots(struct kick_integrator *it, int *info)
{
    if (it->method == KICK_METHOD_ADAMS)
        return CVodeGetRootInfo(it->mem, info) == CV_SUCCESS ? 0 : -1;
    return ERKStepGetRootInfo(it->mem, info) == ARK_SUCCESS ? 0 : -1;
}

void kick_integrator_stats(struct kick_integrator *it, long *steps, long *rhs, long *roots)
{
    long n = 0;
    *steps = *rhs = *roots = 0;
    if (it->method == KICK_METHOD_ADAMS) {
        if (CVodeGetNumSteps(it->mem, &n) == CV_SUCCESS)
            *steps = n;
        if (CVodeGetNumRhsEvals(it->mem, &n) == CV_SUCCESS)
            *rhs = n;
        if (it->n_roots > 0 && CVodeGetNumGEvals(it->mem, &n) == CV_SUCCESS)
            *roots = n;
        return;
    }
    long fe = 0;
    if (ERKStepGetNumSteps(it->mem, &n) == ARK_SUCCESS)
        *steps = n;
    if (ERKStepGetNumRhsEvals(it->mem, &fe) == ARK_SUCCESS)
        *rhs = fe;
    if (it->n_roots > 0 && ERKStepGetNumGEvals(it->mem, &n) == ARK_SUCCESS)
        *roots = n;
}

void kick_integrator_free(struct kick_integrator *it)
{
    if (it->mem) {
        if (it->method == KICK_METHOD_ADAMS)
            CVodeFree(&it->mem);
        else
            ERKStepFree(&it->mem);
    }
    if (it->nls)
        SUNNonlinSolFree(it->nls);
    it->mem = NULL;
    it->nls = NULL;
}
