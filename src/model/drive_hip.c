/* drive_hip.c - torques between the legs: a spring and a pulse per step.
 *
 * With theta = phi1 + phi2, the angle between the legs in the paper's
 * convention (positive while the swing foot is behind), a torque tau that
 * acts between the legs (on the swing leg, its reaction on the stance leg)
 * has the generalised forces Q1 = Q2 = tau, since theta's rate is
 * dphi1 + dphi2; its power is tau dtheta/dt (docs/physics.md, "Hip spring
 * and hip torques").
 *   spring: tau = -k (theta - theta0), Kuo's hip spring;
 *   pulse:  tau = -T sin^2(pi (t - t_s) / width) for t_s <= t <= t_s + width,
 *           t_s = t_strike + delay: T > 0 closes theta, swinging the swing
 *           leg forward. The next strike ends the pulse: a torque may jump
 *           at a strike (it is a force, not a length), and the integrator
 *           restarts there anyway.
 * The spring stores U = 1/2 k (theta - theta0)^2 (`stored`): its torque is
 * -dU/dtheta on both angles and does no work; U is part of the walker's
 * energy, and the hip's work is the pulse's alone. theta is the angle
 * between the legs by role, and the roles swap at a strike: theta becomes
 * -theta (phi1+ = -phi2-, phi2+ = -phi1-), so with theta0 != 0 U jumps
 * there, an input the simulator books as the hip's work at that strike.
 */
#include "model/drive.h"

#include <math.h>

static int hip_active(const struct kick_drive_settings *p)
{
    return p->hip->stiffness != 0.0 || p->hip->torque != 0.0
        || p->feedback->setting == KICK_FEEDBACK_HIP_TORQUE;
}

static void hip_init(struct kick_drives *d, const struct kick_drive_settings *p)
{
    d->hip = (struct kick_drive_hip){
        .stiffness = p->hip->stiffness,
        .rest_angle = p->hip->rest_angle,
        .torque = p->hip->torque,
        .delay = p->hip->delay,
        .width = p->hip->width,
        .t_start = INFINITY, /* no pulse before the first strike hook */
    };
}

static void hip_force(const struct kick_drives *d, double t, const struct kick_state *s,
                      double Q[2])
{
    const struct kick_drive_hip *h = &d->hip;
    double tau = 0.0;
    (void)s;
    if (h->torque != 0.0) {
        const double u = t - h->t_start;
        if (h->segment ? h->on : (u >= 0.0 && u <= h->width)) {
            const double sn = sin(M_PI * u / h->width);
            tau -= h->torque * sn * sn;
        }
    }
    Q[0] += tau;
    Q[1] += tau;
}

/* The spring: U = 1/2 k (theta - theta0)^2, dU/dphi1 = dU/dphi2 = k (theta - theta0). */
static double hip_stored(const struct kick_drives *d, const struct kick_state *s, double dU[2])
{
    const struct kick_drive_hip *h = &d->hip;
    if (h->stiffness == 0.0)
        return 0.0;
    const double e = s->phi1 + s->phi2 - h->rest_angle;
    const double f = h->stiffness * e;
    dU[0] += f;
    dU[1] += f;
    return 0.5 * f * e;
}

static int hip_strike(struct kick_drives *d, double t, int stance_leg,
                      const struct kick_state *post)
{
    (void)stance_leg;
    if (post) /* strikes before the run's start leave no pulse running */
        d->hip.t_start = t + d->hip.delay;
    d->hip.segment = 0;
    return 0;
}

static double hip_next_break(const struct kick_drives *d, double t)
{
    const struct kick_drive_hip *h = &d->hip;
    if (h->torque == 0.0 || !isfinite(h->t_start))
        return INFINITY;
    if (h->t_start > t)
        return h->t_start;
    if (h->t_start + h->width > t)
        return h->t_start + h->width;
    return INFINITY;
}

static void hip_segment(struct kick_drives *d, double t0, double t1)
{
    struct kick_drive_hip *h = &d->hip;
    const double tm = isfinite(t1) ? 0.5 * (t0 + t1) : t0 + 1.0;
    const double u = tm - h->t_start;
    h->on = u > 0.0 && u < h->width;
    h->segment = 1;
}

static double hip_setting(const struct kick_drive_settings *p)
{
    return p->hip->torque;
}

static void hip_set(struct kick_drives *d, double torque)
{
    d->hip.torque = torque;
}

const struct kick_drive_type kick_drive_hip_type = {
    .name = "hip",
    .active = hip_active,
    .init = hip_init,
    .force = hip_force,
    .stored = hip_stored,
    .next_break = hip_next_break,
    .segment = hip_segment,
    .strike = hip_strike,
    .owns = KICK_FEEDBACK_HIP_TORQUE,
    .setting = hip_setting,
    .set = hip_set,
};
