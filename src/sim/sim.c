/* sim.c - hybrid integration of the walker: CVODE steps, heel strikes, falls.
 *
 * Problem. Between heel strikes the state y = (phi1, phi2, dphi1, dphi2, W,
 * W_1 .. W_n) obeys y' = (dphi1, dphi2, ddphi1, ddphi2, P, P_1 .. P_n) with
 * the accelerations of model/eom.c and the drives' powers (from the leg
 * forces, model/eom.c, and the generalised forces), so the works are
 * integrated independently of the energy. W_k is the work of the k-th
 * drive that works between strikes (a leg profile, the hip's torque), the
 * books of the run (steps.csv's work_<drive>, their sum actuator_work);
 * W is the power of every drive's force and leg together, a stored
 * energy's (the hip spring's) included: the number the integrator's error
 * test has always held to the tolerances along with the angles. The W_k
 * are left out of that test (error weight 0, sim/small_vector.h): they
 * follow the same steps, so the angles, W and every event are the same
 * whatever drives are on record, bit for bit. CVODE (Adams-Moulton, fixed-point iteration: the problem is not
 * stiff) integrates each step with root functions (enum sim_root lists them
 * all; these three end a step or the run):
 *   g0 = swing foot height, falling through zero: a heel strike when the
 *        foot is ahead of the stance foot (x < 0), the swing angle past
 *        vertical (phi2 < 0) and phi1 <= -min_step; anywhere else the foot
 *        scuffs (ignored, or a fall: events.scuffing);
 *   g1 = hip height l1 cos phi1, falling through zero: the hip is on the floor;
 *   g2 = phi1 - phi1(step start), rising through zero: tipped backwards
 *        (only with events.backward = fall).
 * The drives (model/drive.h) give the leg lengths and a generalised force;
 * W integrates the leg actuators' power plus the force's, Q . dphi. At a
 * strike the drives' push-off impulses act (model/impact.h) and their work
 * is booked into the step that the strike ends.
 * The integrator also restarts where a kick begins or ends (the lengths'
 * second derivative jumps there) and stops at the run's duration and at
 * max_step_time after the step began (no heel strike in time is a fall).
 * A heel strike, located by CVODE's root finding to its tolerance, applies
 * the map of model/impact.c, swaps the legs' roles and starts the next step.
 */
#include "sim/sim.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "model/drive.h"
#include "model/biped.h"
#include "model/impact.h"
#include "sim/integrator.h"
#include "sim/sim_state.h"
#include "sim/small_vector.h"


/* The leg lengths at t, for the integrator's calls. */
static void lengths_at(struct sim *s, double t, struct kick_leg_lengths *L)
{
    if (!s->len_ok || t != s->len_t || signbit(t) != signbit(s->len_t)
        || s->len_stance != s->stance_leg
        || s->len_generation != s->drv.generation) {
        kick_drives_lengths(&s->drv, t, s->stance_leg, &s->len);
        s->len_ok = 1;
        s->len_t = t;
        s->len_stance = s->stance_leg;
        s->len_generation = s->drv.generation;
    }
    *L = s->len;
}

/* Which drives' work is on record, and their components of y. */
static void work_on_record(struct sim *s)
{
    for (int k = 0; k < KICK_N_DRIVES; k++) {
        const struct kick_drive_type *dt = kick_drive_type_of((enum kick_drive_id)k);
        int on = 0;
        for (int i = 0; i < s->drv.n_on; i++)
            on |= s->drv.on[i] == dt;
        s->slot[k] = -1;
        if (!on || !(dt->leg || dt->force || dt->pushoff))
            continue;
        s->work_id[s->n_work++] = (enum kick_drive_id)k;
        if (dt->leg || dt->force)
            s->slot[k] = s->n_slots++;
        s->n_leg_drives += dt->leg != NULL;
    }
}

/* Each drive's power apart, W: the work it does between strikes. A leg
 * drive's is f . (its own dl1, dl2), the leg forces f being the same for
 * all (the one drive that moves the legs: f . dl, LEGS, as the total); a
 * force's is its Q . dphi, a stored energy's force left out (it does no
 * work). */
static void drive_powers(struct sim *s, double t, const struct kick_state *st, double legs,
                         const double f[2], sunrealtype *P)
{
    for (int k = 0; k < KICK_N_DRIVES; k++) {
        if (s->slot[k] < 0)
            continue;
        const struct kick_drive_type *dt = kick_drive_type_of((enum kick_drive_id)k);
        double p = 0.0;
        if (dt->leg && s->n_leg_drives == 1) {
            p = legs;
        } else if (dt->leg) {
            double l = 0.0, ddl = 0.0, dl1 = 0.0, dl2 = 0.0;
            dt->leg(&s->drv, t, s->stance_leg, &l, &dl1, &ddl);
            dt->leg(&s->drv, t, 1 - s->stance_leg, &l, &dl2, &ddl);
            p = f[0] * dl1 + f[1] * dl2;
        }
        if (dt->force) {
            double Q[2] = {0.0, 0.0};
            dt->force(&s->drv, t, st, Q);
            p += Q[0] * st->dphi1 + Q[1] * st->dphi2;
        }
        P[s->slot[k]] = p;
    }
}

static int rhs(sunrealtype t, N_Vector yv, N_Vector ydotv, void *user)
{
    struct sim *s = user;
    const sunrealtype *y = N_VGetArrayPointer(yv);
    sunrealtype *yd = N_VGetArrayPointer(ydotv);
    const struct kick_state st = {y[0], y[1], y[2], y[3]};
    struct kick_leg_lengths L;
    double acc[2];

    lengths_at(s, t, &L);
    double Q[2] = {0.0, 0.0};
    if (s->drv.has_force) {
        kick_drives_force(&s->drv, t, &st, Q);
        kick_biped_accel_forced(&s->biped, &st, &L, Q, acc);
    } else {
        kick_biped_accel(&s->biped, &st, &L, acc);
    }
    yd[0] = st.dphi1;
    yd[1] = st.dphi2;
    yd[2] = acc[0];
    yd[3] = acc[1];
    double f[2] = {0.0, 0.0}, legs = 0.0;
    const int moving = L.dl1 != 0.0 || L.dl2 != 0.0;
    if (moving || s->n_leg_drives > 1) /* two drives' rates may cancel */
        kick_leg_forces(&s->biped, &st, &L, acc, f);
    if (moving) /* the leg actuators' power f1 dl1 + f2 dl2 */
        legs = f[0] * L.dl1 + f[1] * L.dl2;
    yd[4] = legs;
    if (s->drv.has_force)
        yd[4] += Q[0] * st.dphi1 + Q[1] * st.dphi2; /* the generalised force's power */
    if (s->n_slots > 0)
        drive_powers(s, t, &st, legs, f, yd + Y_WORK);
    return isfinite(acc[0]) && isfinite(acc[1]) ? 0 : 1;
}

static int roots(sunrealtype t, N_Vector yv, sunrealtype *g, void *user)
{
    struct sim *s = user;
    const sunrealtype *y = N_VGetArrayPointer(yv);
    const struct kick_state st = {y[0], y[1], y[2], y[3]};
    struct kick_leg_lengths L;

    lengths_at(s, t, &L);
    const double h = kick_swing_foot_height(&st, &L);
    g[ROOT_FOOT] = h;
    g[ROOT_HIP] = L.l1 * cos(st.phi1);
    /* a constant where the rule is off: never a root */
    g[ROOT_TIP] = s->p->events.backward == KICK_BACKWARD_FALL
                ? st.phi1 - s->phi1_start - TIP_MARGIN : -1.0;
    g[ROOT_DEEP] = s->p->events.scuffing == KICK_SCUFF_IGNORE ? h + s->scuff_depth : 1.0;
    g[ROOT_FOOT_MIN] = kick_swing_foot_rise_rate(&st, &L);
    g[ROOT_ROCK] = st.dphi1;
    g[ROOT_HIP_BACK] = kick_hip_back_rate(&st, &L);
    return 0;
}

static void cvode_error(int code, const char *module, const char *function,
                        char *msg, void *user)
{
    struct sim *s = user;
    (void)code;
    snprintf(s->cvode_msg, sizeof s->cvode_msg, "%s (%s in %s)", msg, function, module);
}

const char *kick_outcome_name(enum kick_outcome o)
{
    switch (o) {
    case KICK_OUTCOME_WALKING: return "walking";
    case KICK_OUTCOME_FELL: return "fell";
    case KICK_OUTCOME_DOUBLE_SUPPORT: return "double_support";
    case KICK_OUTCOME_SOLVER_FAILED: return "solver_failed";
    case KICK_OUTCOME_INTERRUPTED: return "interrupted";
    }
    return "unknown";
}

void kick_trajectory_free(struct kick_trajectory *tr)
{
    free(tr->samples);
    free(tr->strikes);
    memset(tr, 0, sizeof *tr);
}

/* x as the outputs give it (struct kick_sample, kick_strike; docs/physics.md,
 * section 1): kick integrates in the paper's frame, where the walker
 * advances toward -x, and every output has forward +x. 0.0 - x, not -x,
 * so that a zero stays +0 (a CSV never says "-0"). */
static double forward_x(double x) { return 0.0 - x; }


/* The drives' work over the step so far, J, their sum in table order. */
static double step_work(const struct sim *s, const sunrealtype *y)
{
    double w = 0.0;
    for (int k = 0; k < KICK_N_DRIVES; k++)
        if (s->slot[k] >= 0)
            w += y[Y_WORK + s->slot[k]];
    return w;
}

/* Drive K's work over the step so far, J. */
static double drive_step_work(const struct sim *s, const sunrealtype *y, int k)
{
    return s->slot[k] >= 0 ? y[Y_WORK + s->slot[k]] : 0.0;
}

/* The energy drive K stores in state st, J. */
static double drive_stored(const struct sim *s, int k, const struct kick_state *st)
{
    const struct kick_drive_type *dt = kick_drive_type_of((enum kick_drive_id)k);
    double dU[2] = {0.0, 0.0};
    return dt->stored ? dt->stored(&s->drv, st, dU) : 0.0;
}

/* The walker's energy at t in state st, J: kinetic + gravitational + every
 * drive's stored energy (the hip spring's). */
static double total_energy(struct sim *s, double t, const struct kick_state *st)
{
    struct kick_leg_lengths L;
    kick_drives_lengths(&s->drv, t, s->stance_leg, &L);
    return kick_kinetic_energy(&s->biped, st, &L)
         + kick_potential_energy(&s->biped, st, &L, s->stance_x)
         + kick_drives_stored(&s->drv, st);
}

/* Records the sample at t in state st; yw holds the step's work so far
 * (the integrator's state at t, or the dense output's at a sample). */
static int record(struct sim *s, struct kick_trajectory *tr, double t, long tick, int step,
                  const struct kick_state *st, const sunrealtype *yw)
{
    if (kick_sim_grow((void **)&tr->samples, &tr->cap_samples, tr->n_samples + 1,
             sizeof *tr->samples))
        return -1;
    struct kick_leg_lengths L;
    struct kick_points pt;
    kick_drives_lengths(&s->drv, t, s->stance_leg, &L);
    kick_biped_points(st, &L, &pt);
    struct kick_sample *o = &tr->samples[tr->n_samples++];
    o->t = t;
    o->tick = tick;
    o->step = step;
    o->stance_leg = s->stance_leg;
    o->phi1 = st->phi1;
    o->phi2 = st->phi2;
    o->dphi1 = st->dphi1;
    o->dphi2 = st->dphi2;
    o->l1 = L.l1;
    o->l2 = L.l2;
    o->dl1 = L.dl1;
    o->dl2 = L.dl2;
    o->stance_x = forward_x(s->stance_x);
    o->hip_x = forward_x(s->stance_x + pt.hip[0]);
    o->hip_y = pt.hip[1];
    o->foot_x = forward_x(s->stance_x + pt.foot[0]);
    o->foot_y = pt.foot[1];
    o->kinetic = kick_kinetic_energy(&s->biped, st, &L);
    o->energy = o->kinetic + kick_potential_energy(&s->biped, st, &L, s->stance_x)
              + kick_drives_stored(&s->drv, st);
    double Q[2] = {0.0, 0.0};
    if (s->drv.has_force)
        kick_drives_force(&s->drv, t, st, Q);
    o->hip_torque = Q[0];
    o->work = s->work_done + (yw ? step_work(s, yw) : 0.0);
    return 0;
}


static void end_run_v(struct kick_trajectory *tr, enum kick_outcome o, double t,
                      const char *fmt, va_list ap) __attribute__((format(printf, 4, 0)));
static void end_run_v(struct kick_trajectory *tr, enum kick_outcome o, double t,
                      const char *fmt, va_list ap)
{
    tr->outcome = o;
    tr->t_end = t;
    vsnprintf(tr->reason, sizeof tr->reason, fmt, ap);
}

static void end_run(struct kick_trajectory *tr, enum kick_outcome o, double t,
                    const char *fmt, ...) __attribute__((format(printf, 4, 5)));
static void end_run(struct kick_trajectory *tr, enum kick_outcome o, double t,
                    const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    end_run_v(tr, o, t, fmt, ap);
    va_end(ap);
}

static void add_stats(struct kick_integrator *mem, struct kick_trajectory *tr)
{
    long steps, rhs_evals, roots_evals;
    kick_integrator_stats(mem, &steps, &rhs_evals, &roots_evals);
    tr->cvode_steps += steps;
    tr->rhs_evals += rhs_evals;
    tr->root_evals += roots_evals;
}

/* The integrator's error weights from the run's tolerances, in one pass. */
static int error_weights(N_Vector y, N_Vector w, void *user)
{
    const struct sim *s = user;
    return kick_small_vector_weights(y, w, s->p->solver.rtol, s->p->solver.atol, Y_WORK);
}

/* Sets up the integrator for the first segment; the caller frees it. */
static int integrator_setup(struct sim *s, SUNContext ctx, N_Vector y, struct kick_integrator *it)
{
    static const int dirs[N_ROOTS] = {
        [ROOT_FOOT] = -1, [ROOT_HIP] = -1, [ROOT_TIP] = +1, [ROOT_DEEP] = -1,
        [ROOT_FOOT_MIN] = +1, [ROOT_ROCK] = 0, [ROOT_HIP_BACK] = 0,
    };
    const struct kick_integrator_problem pb = {
        .f = rhs,
        .g = roots,
        .n_roots = s->no_events ? 0 : N_ROOTS,
        .directions = dirs,
        .rtol = s->p->solver.rtol,
        .atol = s->p->solver.atol,
        .max_steps = s->p->solver.max_steps > 0 ? s->p->solver.max_steps : 500000,
        .first_step = KICK_FIRST_STEP,
        .user = s,
        .error = cvode_error,
        .weights = error_weights,
    };
    return kick_integrator_create(it, s->p->solver.method, ctx, y, &pb);
}

/* What ended an integration stretch of a step. */
enum stretch_end {
    STRETCH_ON,     /* nothing: integrate on */
    STRETCH_STRIKE, /* a heel strike at t */
    STRETCH_DONE,   /* the run ended (tr says how) */
    STRETCH_FAILED  /* solver failure or out of memory (tr says which) */
};

/* Ends the run at t with outcome o. The work of a step that the end cuts
 * short goes into the run's total (so energy_end - energy_start balances
 * against the work and the losses), as does the energy at the end. */
static void finish(struct sim *s, struct kick_integrator *mem, struct kick_trajectory *tr,
                   const sunrealtype *y, double t, enum kick_outcome o, const char *fmt, ...)
    __attribute__((format(printf, 7, 8)));
static void finish(struct sim *s, struct kick_integrator *mem, struct kick_trajectory *tr,
                   const sunrealtype *y, double t, enum kick_outcome o, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    end_run_v(tr, o, t, fmt, ap);
    va_end(ap);
    if (mem)
        add_stats(mem, tr);
    const struct kick_state st = {y[0], y[1], y[2], y[3]};
    tr->work_unfinished = step_work(s, y); /* actuator_work stays the sum over the strikes */
    for (int k = 0; k < KICK_N_DRIVES; k++)
        tr->drive_work_unfinished[k] = drive_step_work(s, y, k);
    tr->energy_end = total_energy(s, t, &st);
    if (!s->on_floor && !s->no_events) /* a run that ends mid-swing: its last height counts */
        kick_sim_lowest_point(s, tr, t, &st);
    if (s->no_events) {
        tr->rock_back_time = tr->rock_back_distance = NAN;
    } else if (!s->rock_booked) { /* the step the end cut short */
        double time, distance;
        kick_sim_rock_so_far(s, t, &st, &time, &distance);
        tr->rock_back_time += time;
        tr->rock_back_distance += distance;
    }
}

static enum stretch_end failed(struct sim *s, struct kick_integrator *mem, struct kick_trajectory *tr,
                               double t, int no_memory)
{
    if (mem)
        add_stats(mem, tr);
    if (no_memory)
        end_run(tr, KICK_OUTCOME_SOLVER_FAILED, t, "out of memory while recording the run");
    else
        end_run(tr, KICK_OUTCOME_SOLVER_FAILED, t, "solver failure: CVODE: %s",
                s->cvode_msg[0] ? s->cvode_msg : "unknown error");
    return STRETCH_FAILED;
}

/* A root at t: a fall, a heel strike, or a scuff that is ignored. */
static enum stretch_end classify_root(struct sim *s, struct kick_integrator *mem, const struct kick_sim_options *o,
                                      struct kick_trajectory *tr, const sunrealtype *y,
                                      double t, int step)
{
    const struct kick_params *p = s->p;
    const struct kick_state st = {y[0], y[1], y[2], y[3]};
    int info[N_ROOTS] = {0};
    if (kick_integrator_roots(mem, info) != 0)
        return failed(s, mem, tr, t, 0);
    if (info[ROOT_FOOT_MIN])
        kick_sim_lowest_point(s, tr, t, &st);
    if (info[ROOT_ROCK] || info[ROOT_HIP_BACK])
        kick_sim_rock_root(s, t, &st, info[ROOT_ROCK], info[ROOT_HIP_BACK]);
    if (info[ROOT_HIP] || info[ROOT_TIP] || info[ROOT_DEEP]) {
        if (o->record_samples && record(s, tr, t, -1, step, &st, s->y))
            return failed(s, mem, tr, t, 1);
        if (info[ROOT_HIP])
            finish(s, mem, tr, y, t, KICK_OUTCOME_FELL,
                   "fell: the hip hit the floor at t = %.3f s", t);
        else if (info[ROOT_TIP])
            finish(s, mem, tr, y, t, KICK_OUTCOME_FELL,
                   "fell: tipped backwards at t = %.3f s (the stance leg rotated back past "
                   "its starting angle %.3f rad)",
                   t, s->phi1_start);
        else
            finish(s, mem, tr, y, t, KICK_OUTCOME_FELL,
                   "fell: the swing foot went through the floor at t = %.3f s: it reached "
                   "%.3f m below it, deeper than a scuff may go (events.scuffing = ignore "
                   "allows %g %% of l0)",
                   t, s->scuff_depth, 100.0 * KICK_SCUFF_DEPTH);
        return STRETCH_DONE;
    }
    if (!info[ROOT_FOOT])
        return STRETCH_ON;
    /* The swing foot reached the floor: a heel strike when it is ahead of
     * the stance foot, both angles past vertical and the stance angle past
     * -min_step; anywhere else it scuffs. */
    struct kick_leg_lengths L;
    struct kick_points pt;
    kick_drives_lengths(&s->drv, t, s->stance_leg, &L);
    kick_biped_points(&st, &L, &pt);
    if (pt.foot[0] < 0.0 && st.phi2 < 0.0 && st.phi1 <= -p->events.min_step)
        return STRETCH_STRIKE;
    if (p->events.scuffing == KICK_SCUFF_FALL) {
        if (o->record_samples && record(s, tr, t, -1, step, &st, s->y))
            return failed(s, mem, tr, t, 1);
        finish(s, mem, tr, y, t, KICK_OUTCOME_FELL,
               "fell: the swing foot scuffed the floor at t = %.3f s "
               "(phi1 = %.3f rad, not a step ahead; events.scuffing = fall)",
               t, st.phi1);
        return STRETCH_DONE;
    }
    return STRETCH_ON; /* scuffing ignored: the foot passes through */
}

/* Integrates one step from t until its heel strike, a fall or the end of
 * the run, sampling on the frame clock and restarting at the drives'
 * breaks. */
static enum stretch_end integrate_step(struct sim *s, struct kick_integrator *mem, N_Vector yv,
                                       const struct kick_sim_options *o,
                                       struct kick_trajectory *tr, double *tp, long *k_sample,
                                       int step)
{
    const struct kick_params *p = s->p;
    sunrealtype *y = N_VGetArrayPointer(yv);
    const double t_run_end = fmin(p->run.duration, p->solver.max_time);
    const double dt = o->sample_dt;
    const int sampling = o->record_samples && dt > 0.0;
    const double t_fail = s->no_events ? INFINITY : *tp + p->events.max_step_time;
    double t = *tp;
    long steps_taken = 0; /* sampled: since the last sample or root (solver.max_steps) */

    for (;;) {
        if (o->stop && *o->stop) {
            finish(s, mem, tr, y, t, KICK_OUTCOME_INTERRUPTED, "interrupted by a signal");
            return STRETCH_DONE;
        }
        const double t_break = kick_drives_next_break(&s->drv, t);
        const double t_limit = fmin(fmin(t_fail, t_run_end), t_break);
        if (kick_integrator_set_stop(mem, t_limit) != 0)
            return failed(s, mem, tr, t, 0);
        /* Sampled, the integrator takes one step a call and the samples in
         * it come from its interpolant (kick_integrator_dense): the steps
         * and the roots are those of an unsampled run, whatever the frame
         * clock, and a sample costs no call of the integrator, nor a root
         * function's evaluation (a tout would split the root search at
         * every sample, and so move the strikes in their last bits with
         * the frame clock). Unsampled, it steps on to the stop time. */
        double tret;
        const enum kick_integrate_status flag =
            kick_integrator_step(mem, t_limit, yv, &tret, sampling);
        if (flag == KICK_INTEGRATE_FAILED)
            return failed(s, mem, tr, t, 0);
        /* the samples due up to here: strictly before a root, and at the
         * stop time within rounding (a kick's start may fall on the frame
         * clock: the sample takes the state there rather than ask for one
         * a few ulps ahead) */
        const double t_last = flag == KICK_INTEGRATE_ROOT || tret < t_limit
                            ? tret : tret + 1e-9 * dt;
        while (sampling && (*k_sample * dt < tret
                            || (*k_sample * dt <= t_last && flag != KICK_INTEGRATE_ROOT))) {
            const double ts = *k_sample * dt;
            const sunrealtype *ys = y;
            double at = tret;
            if (ts < tret) {
                if (kick_integrator_dense(mem, ts, s->dense) != 0)
                    return failed(s, mem, tr, t, 0);
                ys = N_VGetArrayPointer(s->dense);
                at = ts;
            }
            const struct kick_state st = {ys[0], ys[1], ys[2], ys[3]};
            if (record(s, tr, at, *k_sample, step, &st, ys))
                return failed(s, mem, tr, t, 1);
            (*k_sample)++;
            steps_taken = 0;
        }
        /* sampled, solver.max_steps bounds the steps between two samples
         * (or roots), as the integrator's mxstep does between two returns */
        if (sampling && flag != KICK_INTEGRATE_ROOT && ++steps_taken > p->solver.max_steps) {
            snprintf(s->cvode_msg, sizeof s->cvode_msg, "At t = %.17g, mxstep steps taken "
                     "before the next sample (solver.max_steps = %d)", tret,
                     p->solver.max_steps);
            return failed(s, mem, tr, tret, 0);
        }
        t = *tp = tret;

        if (flag == KICK_INTEGRATE_ROOT) {
            steps_taken = 0;
            const enum stretch_end e = classify_root(s, mem, o, tr, y, t, step);
            if (e != STRETCH_ON)
                return e;
            continue;
        }
        if (t < t_limit)
            continue;
        if (t_limit == t_run_end) {
            finish(s, mem, tr, y, t, KICK_OUTCOME_WALKING,
                   "walking: reached the run's duration of %g s after %d step%s",
                   p->run.duration, step, step == 1 ? "" : "s");
            return STRETCH_DONE;
        }
        if (t_limit == t_fail) {
            finish(s, mem, tr, y, t, KICK_OUTCOME_FELL,
                   "fell: no heel strike within events.max_step_time = %g s "
                   "of the step's start", p->events.max_step_time);
            return STRETCH_DONE;
        }
        /* a drive's piece starts or ends: restart the integrator there */
        add_stats(mem, tr);
        kick_drives_restart(&s->drv, t);
        if (kick_integrator_reinit(mem, t, yv) != 0)
            return failed(s, mem, tr, t, 0);
    }
}

/* The heel strike at t: pushes, the strike's map, the books, the swap and
 * the drives' hooks. Returns STRETCH_ON to go on with the next step. */
static enum stretch_end heel_strike(struct sim *s, struct kick_integrator *mem, sunrealtype *y,
                                    const struct kick_sim_options *o,
                                    struct kick_trajectory *tr, double t, int step)
{
    const struct kick_params *p = s->p;
    add_stats(mem, tr);
    s->on_floor = 1; /* until the next step begins */
    const struct kick_state pre = {y[0], y[1], y[2], y[3]};
    struct kick_leg_lengths L;
    struct kick_impact_result res;
    kick_drives_lengths(&s->drv, t, s->stance_leg, &L);
    const double e_pre = total_energy(s, t, &pre);
    if (o->record_samples && record(s, tr, t, -1, step, &pre, s->y))
        return failed(s, NULL, tr, t, 1);
    double push_work = 0.0;
    if (s->drv.has_pushoff) {
        const struct kick_impact_push push = {
            .before = kick_drives_pushoff(&s->drv, KICK_PUSH_BEFORE),
            .after = kick_drives_pushoff(&s->drv, KICK_PUSH_AFTER),
        };
        kick_impact_apply_push(&s->biped, p->impact.restitution, &pre, &L, &push, &res);
        push_work = res.push_work_before + res.push_work_after;
    } else {
        kick_impact_apply(&s->biped, p->impact.restitution, &pre, &L, &res);
    }
    if (!(res.impulse[1] >= 0.0)) {
        if (res.push_work_before != 0.0)
            finish(s, NULL, tr, y, t, KICK_OUTCOME_FELL,
                   "fell: the push-off just before the strike at t = %.3f s lifts the leading "
                   "foot off the floor (the strike would need the floor to pull it down, "
                   "normal impulse %.3g N s); lower pushoff.impulse or push after the strike",
                   t, res.impulse[1]);
        else
            finish(s, NULL, tr, y, t, KICK_OUTCOME_FELL,
                   "fell: the heel strike at t = %.3f s would need the floor to pull the foot "
                   "down (normal impulse %.3g N s): the foot was not landing",
                   t, res.impulse[1]);
        return STRETCH_DONE;
    }
    if (res.trailing_vy <= 0.0) {
        finish(s, NULL, tr, y, t, KICK_OUTCOME_DOUBLE_SUPPORT,
               "double support needed at t = %.3f s: the strike would push the "
               "trailing foot into the floor (%.3f m/s downward); the model has "
               "no double-support phase", t, -res.trailing_vy);
        return STRETCH_DONE;
    }
    if (kick_sim_grow((void **)&tr->strikes, &tr->cap_strikes, tr->n_strikes + 1, sizeof *tr->strikes))
        return failed(s, NULL, tr, t, 1);
    /* each drive's work over the step, its push and the jump of its stored
     * energy at the swap (a spring between the legs by role, theta -> -theta:
     * none when its rest angle is 0) included */
    double work[KICK_N_DRIVES], actuator_work = 0.0, strike_work = push_work;
    for (int k = 0; k < KICK_N_DRIVES; k++) {
        work[k] = drive_step_work(s, y, k);
        if (k == KICK_DRIVE_PUSHOFF)
            work[k] += push_work;
        const double jump = drive_stored(s, k, &res.post) - drive_stored(s, k, &pre);
        work[k] += jump;
        strike_work += jump;
    }
    for (int i = 0; i < s->n_work; i++)
        actuator_work += work[s->work_id[i]];
    double rock_time, rock_distance;
    kick_sim_rock_so_far(s, t, &pre, &rock_time, &rock_distance);
    tr->rock_back_time += rock_time;
    tr->rock_back_distance += rock_distance;
    s->rock_booked = 1;
    struct kick_strike *ks = &tr->strikes[tr->n_strikes++];
    *ks = (struct kick_strike){
        .step = step + 1,
        .t = t,
        .pre = pre,
        .actuator_work = actuator_work,
        .push_work = push_work,
        .step_length = -res.foot_step[0],
        .impulse_normal = res.impulse[1],
        .friction_needed = res.impulse[1] > 0.0 ? fabs(res.impulse[0]) / res.impulse[1] : INFINITY,
        .impulse_tangential = forward_x(res.impulse[0]),
        .push_impulse = res.push_work_before != 0.0 || res.push_work_after != 0.0
                            ? kick_drives_pushoff(&s->drv, KICK_PUSH_BEFORE)
                                  + kick_drives_pushoff(&s->drv, KICK_PUSH_AFTER)
                            : 0.0,
        .push_after = res.push_work_after != 0.0,
        .rock_back_time = rock_time,
        .rock_back_share = t > s->t_step ? rock_time / (t - s->t_step) : 0.0,
        .rock_back_distance = rock_distance,
    };
    memcpy(ks->ke_pre, res.ke_pre, sizeof ks->ke_pre);
    memcpy(ks->ke_free, res.ke_free, sizeof ks->ke_free);
    memcpy(ks->ke_post, res.ke_post, sizeof ks->ke_post);
    memcpy(ks->work, work, sizeof ks->work);
    for (int k = 0; k < KICK_N_DRIVES; k++)
        tr->drive_work[k] += work[k];
    tr->actuator_work += actuator_work;
    s->work_done += actuator_work;
    s->stance_x += res.foot_step[0];
    s->stance_leg = 1 - s->stance_leg;
    ks->stance_x = forward_x(s->stance_x);
    ks->post = res.post;
    ks->energy_pre = e_pre;
    ks->energy_post = total_energy(s, t, &res.post);
    /* what the event put in (the pushes, a stored energy's jump) less what
     * it took out */
    ks->impact_loss = strike_work != 0.0 ? ks->energy_pre + strike_work - ks->energy_post
                                         : ks->energy_pre - ks->energy_post;
    tr->distance = forward_x(s->stance_x);

    y[0] = res.post.phi1;
    y[1] = res.post.phi2;
    y[2] = res.post.dphi1;
    y[3] = res.post.dphi2;
    for (int k = 4; k < Y_WORK + s->n_slots; k++)
        y[k] = 0.0;
    if (o->record_samples && record(s, tr, t, -1, step + 1, &res.post, s->y))
        return failed(s, NULL, tr, t, 1);
    const int fed = kick_drives_strike(&s->drv, t, s->stance_leg, &res.post);
    /* the value feedback just set (the hook above), for the step that starts */
    ks->feedback_value = tr->feedback != KICK_FEEDBACK_NONE ? s->drv.feedback.value : NAN;
    if (fed) {
        end_run(tr, KICK_OUTCOME_SOLVER_FAILED, t,
                "more than %d kicks overlap: shorten actuation.width", KICK_MAX_BUMPS);
        return STRETCH_FAILED;
    }
    kick_drives_restart(&s->drv, t);
    const double t_run_end = fmin(p->run.duration, p->solver.max_time);
    if (step + 1 >= p->run.steps) {
        finish(s, NULL, tr, y, t, KICK_OUTCOME_WALKING, "walking: took its %d step%s",
               p->run.steps, p->run.steps == 1 ? "" : "s");
        return STRETCH_DONE;
    }
    if (t >= t_run_end) {
        finish(s, NULL, tr, y, t, KICK_OUTCOME_WALKING,
               "walking: reached the run's duration of %g s after %d step%s",
               p->run.duration, step + 1, step == 0 ? "" : "s");
        return STRETCH_DONE;
    }
    return STRETCH_ON;
}

/* Integrates the whole run, step by step. Returns 0, or -1 on solver
 * failure or no memory. */
static int run_steps(struct sim *s, struct kick_integrator *mem, N_Vector yv, const struct kick_sim_options *o,
                     struct kick_trajectory *tr)
{
    sunrealtype *y = N_VGetArrayPointer(yv);
    long k_sample = 1; /* the next sample on the frame clock is k_sample * dt */
    double t = 0.0;

    for (int step = 0;; step++) {
        s->phi1_start = y[0];
        s->on_floor = 0;
        kick_sim_rock_begin(s, t, &(const struct kick_state){y[0], y[1], y[2], y[3]});
        for (int k = 4; k < Y_WORK + s->n_slots; k++)
            y[k] = 0.0;
        if (step > 0 && kick_integrator_reinit(mem, t, yv) != 0)
            return failed(s, mem, tr, t, 0), -1;
        enum stretch_end e = integrate_step(s, mem, yv, o, tr, &t, &k_sample, step);
        if (e == STRETCH_STRIKE)
            e = heel_strike(s, mem, y, o, tr, t, step);
        if (e == STRETCH_DONE)
            return 0;
        if (e == STRETCH_FAILED)
            return -1;
    }
}

int kick_simulate(const struct kick_params *p, const struct kick_sim_options *o,
                  struct kick_trajectory *tr)
{
    static const struct kick_sim_options none = {0.0, 0, NULL, 0, NULL, 0};
    struct sim s;
    SUNContext ctx = NULL;
    N_Vector y = NULL;
    struct kick_integrator integ = {.mem = NULL};
    int rc = -1;

    if (!o)
        o = &none;
    memset(tr, 0, sizeof *tr);
    tr->foot_clearance_min = NAN; /* until the foot's first lowest point */
    tr->foot_clearance_min_t = NAN;
    if (p->feedback.setting != KICK_FEEDBACK_NONE && !p->feedback.target.resolved) {
        end_run(tr, KICK_OUTCOME_SOLVER_FAILED, 0.0, "internal error: feedback.target = "
                "fixpoint was not resolved (kick_feedback_resolve) before the run");
        return -1;
    }
    memset(&s, 0, sizeof s);
    s.p = p;
    s.no_events = o->no_events;
    s.scuff_depth = KICK_SCUFF_DEPTH * p->model.leg_length;
    s.clearance_tie = KICK_CLEARANCE_TIE * p->model.leg_length;
    kick_biped_init(&s.biped, &p->model);
    const struct kick_drive_settings ds = kick_params_drives(p);
    kick_drives_init(&s.drv, &ds, p->model.leg_length);
    work_on_record(&s);
    tr->n_work = s.n_work;
    memcpy(tr->work_id, s.work_id, sizeof tr->work_id);
    /* earlier strikes first, oldest first, so bumps keep their order */
    for (int k = o->n_prior_strikes - 1; k >= 0; k--) {
        if (!(o->prior_strikes[k] < 0.0)) {
            end_run(tr, KICK_OUTCOME_SOLVER_FAILED, 0.0,
                    "internal error: an earlier strike at t = %g s is not before the start",
                    o->prior_strikes[k]);
            return -1;
        }
        if (kick_drives_strike(&s.drv, o->prior_strikes[k], (k % 2 == 0) ? 1 : 0, NULL)) {
            end_run(tr, KICK_OUTCOME_SOLVER_FAILED, 0.0, "more than %d kicks overlap: "
                    "shorten actuation.width", KICK_MAX_BUMPS);
            return -1;
        }
    }
    const struct kick_state st0 = {p->run.phi1, p->run.phi2, p->run.dphi1, p->run.dphi2};
    /* the start of the run counts as a strike */
    kick_drives_strike(&s.drv, 0.0, 0, &st0);
    kick_drives_restart(&s.drv, 0.0);
    tr->feedback = p->feedback.setting;
    tr->feedback_start = tr->feedback != KICK_FEEDBACK_NONE ? s.drv.feedback.value : NAN;

    tr->energy_start = total_energy(&s, 0.0, &st0);

    if (SUNContext_Create(NULL, &ctx) != 0) {
        end_run(tr, KICK_OUTCOME_SOLVER_FAILED, 0.0, "solver failure: no SUNContext");
        return -1;
    }
    y = N_VNew_Serial(Y_WORK + s.n_slots, ctx);
    if (!y) {
        end_run(tr, KICK_OUTCOME_SOLVER_FAILED, 0.0, "out of memory");
        goto out;
    }
    sunrealtype *yv = N_VGetArrayPointer(y);
    s.y = yv;
    yv[0] = st0.phi1;
    yv[1] = st0.phi2;
    yv[2] = st0.dphi1;
    yv[3] = st0.dphi2;
    for (int k = 4; k < Y_WORK + s.n_slots; k++)
        yv[k] = 0.0;
    if (o->record_samples && record(&s, tr, 0.0, 0, 0, &st0, s.y)) {
        end_run(tr, KICK_OUTCOME_SOLVER_FAILED, 0.0, "out of memory");
        goto out;
    }
    if (integrator_setup(&s, ctx, y, &integ)) {
        end_run(tr, KICK_OUTCOME_SOLVER_FAILED, 0.0, "solver failure: CVODE setup: %s",
                s.cvode_msg[0] ? s.cvode_msg : "invalid settings");
        goto out;
    }
    /* cloned once the integrator has set y's operations (kick's own and
     * the fused ones): its interpolant sums into this vector with them */
    if (o->record_samples && o->sample_dt > 0.0 && !(s.dense = N_VClone(y))) {
        end_run(tr, KICK_OUTCOME_SOLVER_FAILED, 0.0, "out of memory");
        goto out;
    }
    rc = run_steps(&s, &integ, y, o, tr);
out:
    free(s.lows);
    kick_integrator_free(&integ);
    if (s.dense)
        N_VDestroy(s.dense);
    if (y)
        N_VDestroy(y);
    SUNContext_Free(&ctx);
    return rc;
}
