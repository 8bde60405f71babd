/* drive_pulse.c - a sin^2 bump on the chosen legs after each heel strike.
 *
 * At the run's start and after every strike, the leg(s) with the chosen
 * role get a bump A sin^2(pi (t - t_s) / width) for t_s <= t <= t_s + width,
 * t_s = t_strike + delay. A bump belongs to its physical leg until it ends,
 * through a strike if need be, and overlapping bumps add. Every bump starts
 * and ends at zero length and zero rate, so lengths and rates stay
 * continuous. Bumps that outlast their step make the stride map carry the
 * durations of the earlier steps (analysis/stride.h).
 */
#include "model/drive.h"

#include <math.h>

static int pulse_active(const struct kick_drive_settings *p)
{
    return p->actuation->profile == KICK_PROFILE_PULSE;
}

static void pulse_init(struct kick_drives *d, const struct kick_drive_settings *p)
{
    d->pulse = (struct kick_drive_pulse){
        .amplitude = p->actuation->amplitude,
        .delay = p->actuation->delay,
        .width = p->actuation->width,
        .legs = p->actuation->legs,
    };
}

static int add_bump(struct kick_drive_pulse *a, int leg, double t_start)
{
    if (a->n_bumps >= KICK_MAX_BUMPS)
        return -1;
    a->bumps[a->n_bumps++] = (struct kick_bump){
        .leg = leg, .t_start = t_start, .amplitude = a->amplitude, .on = 0};
    a->segment = 0;
    return 0;
}

static int pulse_strike(struct kick_drives *d, double t, int stance_leg,
                        const struct kick_state *post)
{
    (void)post;
    struct kick_drive_pulse *a = &d->pulse;
    if (a->amplitude == 0.0)
        return 0;
    const double ts = t + a->delay;
    int rc = 0;
    if (a->legs == KICK_LEGS_BOTH || a->legs == KICK_LEGS_STANCE)
        rc |= add_bump(a, stance_leg, ts);
    if (a->legs == KICK_LEGS_BOTH || a->legs == KICK_LEGS_SWING)
        rc |= add_bump(a, 1 - stance_leg, ts);
    return rc;
}

/* Drops bumps that ended before t0, then fixes from the middle of [t0, t1]
 * which bumps run: until the next strike or break the lengths are then the
 * running bumps' formulas at any t, with no test of t against the bumps'
 * ends, so an integrator that evaluates a few ulps past a break sees the
 * same smooth profile instead of the jump in the second derivative. */
static void pulse_segment(struct kick_drives *d, double t0, double t1)
{
    struct kick_drive_pulse *a = &d->pulse;
    int k = 0;
    for (int i = 0; i < a->n_bumps; i++)
        if (a->bumps[i].t_start + a->width >= t0)
            a->bumps[k++] = a->bumps[i];
    a->n_bumps = k;
    /* no break ahead: no bump starts or ends later, so none runs */
    const double tm = isfinite(t1) ? 0.5 * (t0 + t1) : t0 + 1.0;
    for (int i = 0; i < a->n_bumps; i++) {
        const double tau = tm - a->bumps[i].t_start;
        a->bumps[i].on = tau > 0.0 && tau < a->width;
    }
    a->segment = 1;
}

static void pulse_leg(const struct kick_drives *d, double t, int leg, double *l, double *dl,
                      double *ddl)
{
    const struct kick_drive_pulse *a = &d->pulse;
    const double k = M_PI / a->width;
    for (int i = 0; i < a->n_bumps; i++) {
        const struct kick_bump *b = &a->bumps[i];
        const double tau = t - b->t_start;
        if (b->leg != leg)
            continue;
        if (a->segment ? !b->on : (tau < 0.0 || tau > a->width))
            continue;
        /* A sin^2(k tau), A k sin(2 k tau), 2 A k^2 cos(2 k tau) */
        const double s = sin(k * tau);
        *l += b->amplitude * s * s;
        *dl += b->amplitude * k * sin(2.0 * k * tau);
        *ddl += 2.0 * b->amplitude * k * k * cos(2.0 * k * tau);
    }
}

static double pulse_next_break(const struct kick_drives *d, double t)
{
    const struct kick_drive_pulse *a = &d->pulse;
    double next = INFINITY;
    for (int i = 0; i < a->n_bumps; i++) {
        const double ends[2] = {a->bumps[i].t_start, a->bumps[i].t_start + a->width};
        for (int j = 0; j < 2; j++)
            if (ends[j] > t && ends[j] < next)
                next = ends[j];
    }
    return next;
}

static enum kick_carry pulse_carry(const struct kick_drive_settings *p)
{
    /* whether the bumps outlast a step is known only from a simulated
     * step: analysis/stride.c sizes the carried durations */
    return p->actuation->amplitude != 0.0 || p->feedback->setting == KICK_FEEDBACK_AMPLITUDE
               ? KICK_CARRY_DURATIONS : KICK_CARRY_NONE;
}

static double pulse_setting(const struct kick_drive_settings *p)
{
    return p->actuation->amplitude;
}

/* The bumps scheduled from now on get AMPLITUDE; running ones keep theirs. */
static void pulse_set(struct kick_drives *d, double amplitude)
{
    d->pulse.amplitude = amplitude;
}

const struct kick_drive_type kick_drive_pulse_type = {
    .name = "pulse",
    .active = pulse_active,
    .init = pulse_init,
    .leg = pulse_leg,
    .next_break = pulse_next_break,
    .segment = pulse_segment,
    .strike = pulse_strike,
    .carry = pulse_carry,
    .owns = KICK_FEEDBACK_AMPLITUDE,
    .setting = pulse_setting,
    .set = pulse_set,
};
