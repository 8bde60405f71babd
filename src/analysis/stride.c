/* stride.c - the step-to-step map on the post-strike section; see stride.h. */
#include "analysis/stride.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/drive.h"
#include "sim/sim.h"

/* Carried durations are sized so that K steps this much shorter than the
 * first simulated step still cover delay + width. */
#define CARRY_MARGIN 0.7

double kick_wrap_angle(double a)
{
    double w = remainder(a, 2.0 * M_PI); /* [-pi, pi] */
    if (w <= -M_PI)
        w += 2.0 * M_PI;
    return w;
}

/* Pulses whose bumps may outlast their step (the drives say what they carry). */
static int pulses(const struct kick_params *p)
{
    const struct kick_drive_settings ds = kick_params_drives(p);
    return kick_drives_carry(&ds) == KICK_CARRY_DURATIONS;
}

int kick_stride_is_phase(const struct kick_stride_map *m, int i)
{
    return m->carry == KICK_CARRY_PHASE && i == 3;
}

const char *kick_stride_coord_name(const struct kick_stride_map *m, int i)
{
    static const char *const base[3] = {"phi1", "dphi1", "dphi2"};
    static const char *const tau[KICK_STRIDE_MAX_CARRY] = {"tau1", "tau2", "tau3", "tau4"};
    if (i >= 0 && i < 3)
        return base[i];
    if (m->carry == KICK_CARRY_PHASE && i == 3)
        return "phase";
    if (m->carry == KICK_CARRY_DURATIONS && i >= 3 && i < 3 + m->n_durations)
        return tau[i - 3];
    return "?";
}

/* One step from p->run as the run itself would take it (no earlier bumps):
 * its duration, or 0 when it does not end with a heel strike. */
static double first_step_duration(const struct kick_params *p)
{
    struct kick_params q = *p;
    struct kick_trajectory tr;
    q.run.steps = 1;
    q.run.duration = q.events.max_step_time + 1.0;
    q.solver.max_time = fmax(q.solver.max_time, q.run.duration);
    const struct kick_sim_options o = {.record_samples = 0};
    double T = 0.0;
    if (kick_simulate(&q, &o, &tr) == 0 && tr.n_strikes == 1)
        T = tr.strikes[0].t;
    kick_trajectory_free(&tr);
    return T;
}

int kick_stride_init_k(struct kick_stride_map *m, const struct kick_params *p, int k,
                       char *err, size_t errlen)
{
    memset(m, 0, sizeof *m);
    m->p = *p;
    m->n = 3;
    m->carry = KICK_CARRY_NONE;
    const struct kick_drive_settings ds = kick_params_drives(p);
    const enum kick_carry carry = kick_drives_carry(&ds);
    if (carry == KICK_CARRY_PHASE) {
        m->carry = KICK_CARRY_PHASE;
        m->n = 4;
    } else if (carry == KICK_CARRY_DURATIONS && k > 0) {
        if (p->feedback.setting == KICK_FEEDBACK_AMPLITUDE) {
            snprintf(err, errlen,
                     "feedback on actuation.amplitude with kicks that outlast their step "
                     "(delay + width = %.3g s): the stride map would have to carry each "
                     "earlier kick's amplitude; shorten the delay or the width so that each "
                     "kick ends within its step",
                     p->actuation.delay + p->actuation.width);
            return -1;
        }
        if (k > KICK_STRIDE_MAX_CARRY) {
            snprintf(err, errlen,
                     "the kicks last %.3g s (actuation.delay + width), longer than %d steps: "
                     "the stride map carries at most %d earlier steps; shorten the delay or "
                     "the width",
                     p->actuation.delay + p->actuation.width, KICK_STRIDE_MAX_CARRY,
                     KICK_STRIDE_MAX_CARRY);
            return -1;
        }
        m->carry = KICK_CARRY_DURATIONS;
        m->n_durations = k;
        m->n = 3 + k;
    }
    return 0;
}

int kick_stride_init(struct kick_stride_map *m, const struct kick_params *p, char *err,
                     size_t errlen)
{
    int k = 0;
    double first = 0.0;
    if (pulses(p)) {
        first = first_step_duration(p);
        const double T = first > 0.0 ? first : 1.0;
        const double span = p->actuation.delay + p->actuation.width;
        if (span > CARRY_MARGIN * T)
            k = (int)ceil(span / (CARRY_MARGIN * T));
    }
    const int rc = kick_stride_init_k(m, p, k, err, errlen);
    if (rc == 0 && pulses(p)) {
        /* kick_stride_guess needs the same step: simulated once */
        m->first_step_known = 1;
        m->first_step = first;
    }
    return rc;
}

void kick_stride_guess(const struct kick_stride_map *m, double *x)
{
    x[0] = m->p.run.phi1;
    x[1] = m->p.run.dphi1;
    x[2] = m->p.run.dphi2;
    if (m->carry == KICK_CARRY_PHASE) {
        x[3] = kick_wrap_angle(m->p.actuation.phase);
    } else if (m->carry == KICK_CARRY_DURATIONS) {
        double T = m->first_step_known ? m->first_step : first_step_duration(&m->p);
        if (T <= 0.0)
            T = 1.0;
        for (int i = 0; i < m->n_durations; i++)
            x[3 + i] = T;
    }
}

int kick_stride_start(const struct kick_stride_map *m, const double *x,
                      struct kick_params *p, double *prior, int *n_prior, char *err,
                      size_t errlen)
{
    *p = m->p;
    *n_prior = 0;
    for (int i = 0; i < m->n; i++)
        if (!isfinite(x[i])) {
            snprintf(err, errlen, "the section state's %s is not a number",
                     kick_stride_coord_name(m, i));
            return -1;
        }
    p->run.phi1 = x[0];
    p->run.dphi1 = x[1];
    p->run.dphi2 = x[2];
    p->run.phi2 = x[0];
    if (m->carry == KICK_CARRY_PHASE)
        p->actuation.phase = x[3];
    if (m->carry != KICK_CARRY_DURATIONS)
        return 0; /* equal legs at the section: phi2 = phi1 */

    const double span = m->p.actuation.delay + m->p.actuation.width;
    double t = 0.0;
    for (int i = 0; i < m->n_durations; i++) {
        if (!(x[3 + i] > 0.0)) {
            snprintf(err, errlen, "the section state's step duration tau%d = %g s is not "
                                  "positive", i + 1, x[3 + i]);
            return -1;
        }
        t -= x[3 + i];
        prior[i] = t;
    }
    if (-t < span) {
        snprintf(err, errlen,
                 "the kicks (delay + width = %.3g s) outlast the %d carried steps (%.3g s): "
                 "older strikes' kicks would still run",
                 span, m->n_durations, -t);
        return -1;
    }
    *n_prior = m->n_durations;

    /* The lengths at t = 0 as the simulator will have them: the earlier
     * strikes' bumps (the stance legs alternate; the strike at t = 0 leaves
     * physical leg 0 as the stance leg), then this strike's. */
    struct kick_drives a;
    struct kick_leg_lengths L;
    const struct kick_state st0 = {.phi1 = x[0], .phi2 = x[0], .dphi1 = x[1], .dphi2 = x[2]};
    const struct kick_drive_settings ds = kick_params_drives(&m->p);
    kick_drives_init(&a, &ds, m->p.model.leg_length);
    for (int i = *n_prior - 1; i >= 0; i--)
        /* prior[0..n_prior) was filled above */
        if (kick_drives_strike(&a, prior[i], (i + 1) % 2, NULL)) { // NOLINT(clang-analyzer-core.CallAndMessage)
            snprintf(err, errlen, "too many kicks overlap");
            return -1;
        }
    kick_drives_strike(&a, 0.0, 0, &st0);
    kick_drives_restart(&a, 0.0);
    kick_drives_lengths(&a, 0.0, 0, &L);
    if (L.l1 != L.l2) {
        const double c = L.l1 * cos(x[0]) / L.l2;
        if (!(fabs(c) <= 1.0)) {
            snprintf(err, errlen, "no swing angle puts the trailing foot on the floor "
                                  "(l1 cos phi1 / l2 = %.4g)", c);
            return -1;
        }
        p->run.phi2 = copysign(acos(c), x[0]);
    }
    return 0;
}

int kick_stride_apply(const struct kick_stride_map *m, const double *x,
                      struct kick_stride *out)
{
    struct kick_params p;
    double prior[KICK_STRIDE_MAX_CARRY];
    int n_prior = 0;

    memset(out, 0, sizeof *out);
    out->outcome = KICK_OUTCOME_FELL;
    if (kick_stride_start(m, x, &p, prior, &n_prior, out->reason, sizeof out->reason))
        return 1;
    out->phi2 = p.run.phi2;
    p.run.steps = 1;
    p.run.duration = p.events.max_step_time + 1.0;
    p.solver.max_time = fmax(p.solver.max_time, p.run.duration);

    const struct kick_sim_options o = {.record_samples = 0, .prior_strikes = prior,
                                       .n_prior_strikes = n_prior};
    struct kick_trajectory tr;
    const int rc = kick_simulate(&p, &o, &tr);
    out->outcome = tr.outcome;
    snprintf(out->reason, sizeof out->reason, "%s", tr.reason);
    if (rc != 0) {
        kick_trajectory_free(&tr);
        return -1;
    }
    if (tr.n_strikes != 1) {
        if (out->outcome == KICK_OUTCOME_WALKING)
            out->outcome = KICK_OUTCOME_FELL;
        kick_trajectory_free(&tr);
        return 1;
    }
    const struct kick_strike *s = &tr.strikes[0];
    const double T = s->t;
    out->period = T;
    out->step_length = s->step_length;
    out->impact_loss = s->impact_loss;
    out->actuator_work = s->actuator_work;
    out->pre = s->pre;
    out->post = s->post;
    kick_trajectory_free(&tr);

    out->x_next[0] = out->post.phi1;
    out->x_next[1] = out->post.dphi1;
    out->x_next[2] = out->post.dphi2;
    if (m->carry == KICK_CARRY_PHASE) {
        double th = fmod(x[3] + m->p.actuation.omega * T, 2.0 * M_PI);
        out->x_next[3] = th < 0.0 ? th + 2.0 * M_PI : th;
    } else if (m->carry == KICK_CARRY_DURATIONS) {
        out->x_next[3] = T;
        for (int i = 1; i < m->n_durations; i++)
            out->x_next[3 + i] = x[3 + i - 1];
    } else if (pulses(&m->p)
               && m->p.actuation.delay + m->p.actuation.width > T) {
        /* this step's kick is still pending or running at the strike: the
         * three-coordinate map does not describe what follows */
        out->outcome = KICK_OUTCOME_FELL;
        snprintf(out->reason, sizeof out->reason,
                 "the kick (delay + width = %.3g s) runs through the heel strike at "
                 "%.3g s: the map needs the earlier steps' durations",
                 m->p.actuation.delay + m->p.actuation.width, T);
        return 1;
    }
    return 0;
}

void kick_stride_residual(const struct kick_stride_map *m, const double *x,
                          const double *x_next, double *r)
{
    for (int i = 0; i < m->n; i++) {
        r[i] = x_next[i] - x[i];
        if (kick_stride_is_phase(m, i))
            r[i] = kick_wrap_angle(r[i]);
    }
}
