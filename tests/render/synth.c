/* synth.c - hand-made trajectories (see synth.h). */
#include "synth.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void synth_params(struct kick_params *p, int w, int h, double fps, double slowdown)
{
    /* Field by field: a setting added to params.h later starts at zero. */
    memset(p, 0, sizeof *p);
    p->model.hip_mass = 0.1;
    p->model.foot_mass = 1.0;
    p->model.leg_length = 1.0;
    p->model.gravity = 9.8;
    p->model.slope = 0.0;
    p->model.equations = KICK_EQ_DERIVED;
    p->impact.restitution = 0.5;
    p->events.scuffing = KICK_SCUFF_IGNORE;
    p->events.min_step = 0.01;
    p->events.max_step_time = 3.0;
    p->actuation.profile = KICK_PROFILE_NONE;
    p->actuation.omega = 10.0;
    p->actuation.width = 0.2;
    p->actuation.legs = KICK_LEGS_STANCE;
    p->solver.rtol = 1e-9;
    p->solver.atol = 1e-9;
    p->solver.max_time = 600.0;
    p->solver.max_steps = 500000;
    p->render.width = w;
    p->render.height = h;
    p->render.fps = fps;
    p->render.slowdown = slowdown;
    p->render.pictures = KICK_PIC_PNGS;
    p->render.compression = 1;
    p->run.phi1 = 0.2;
    p->run.dphi1 = -1.1;
    p->run.phi2 = 0.2;
    p->run.steps = 10;
    p->run.duration = 10.0;
    p->run.start = KICK_START_INITIAL;
}

void synth_positions(struct kick_sample *s)
{
    /* the paper's positions, x mirrored: forward +x, as the simulator's samples */
    s->hip_x = s->stance_x - s->l1 * sin(s->phi1);
    s->hip_y = s->l1 * cos(s->phi1);
    s->foot_x = s->hip_x - s->l2 * sin(s->phi2);
    s->foot_y = s->hip_y - s->l2 * cos(s->phi2);
}

static double energy(const struct kick_params *p, const struct kick_sample *s)
{
    double M = p->model.hip_mass, m = p->model.foot_mass, g = p->model.gravity;
    double l = s->l1, v1 = l * s->dphi1, v2 = s->l2 * s->dphi2;
    double ke = 0.5 * M * v1 * v1 +
                0.5 * m * (v1 * v1 + v2 * v2 + 2 * v1 * v2 * cos(s->phi1 + s->phi2));
    return ke + (M + m) * g * s->hip_y + m * g * s->foot_y;
}

static int push(struct kick_trajectory *tr, const struct kick_sample *s)
{
    if (tr->n_samples == tr->cap_samples) {
        size_t cap = tr->cap_samples ? 2 * tr->cap_samples : 256;
        void *n = realloc(tr->samples, cap * sizeof *tr->samples);
        if (!n)
            return -1;
        tr->samples = n;
        tr->cap_samples = cap;
    }
    tr->samples[tr->n_samples++] = *s;
    return 0;
}

/* State at time tau into a step (x = tau / period). */
static void step_state(const struct kick_params *p, const struct synth_opts *o, double tau,
                       struct kick_sample *s)
{
    double T = o->period, x = tau / T, w = 2 * M_PI / T;
    s->phi1 = 0.2 - 0.4 * x + 0.03 * sin(2 * M_PI * x);
    s->dphi1 = (-0.4 + 0.03 * 2 * M_PI * cos(2 * M_PI * x)) / T;
    s->phi2 = 0.2 * cos(M_PI * x) - 0.06 * sin(M_PI * x);
    s->dphi2 = (-0.2 * M_PI * sin(M_PI * x) - 0.06 * M_PI * cos(M_PI * x)) / T;
    double l0 = p->model.leg_length;
    s->l1 = s->l2 = l0;
    s->dl1 = s->dl2 = 0;
    if (o->amplitude != 0 && x > 0.1 && x < 0.6) {
        /* a sin^2 bump over 0.1..0.6 of the step, on the stance leg */
        double ph = (x - 0.1) / 0.5 * M_PI;
        s->l1 = l0 + o->amplitude * sin(ph) * sin(ph);
        s->dl1 = o->amplitude * 2 * sin(ph) * cos(ph) * M_PI / (0.5 * T);
    }
    (void)w;
}

int synth_walk(struct kick_trajectory *tr, const struct kick_params *p,
               const struct synth_opts *o)
{
    memset(tr, 0, sizeof *tr);
    double dt = 1.0 / (p->render.fps * p->render.slowdown);
    double T = o->period;
    double t_fall = o->fall ? 0.45 : 0.0; /* s the fall lasts */
    double t_end = o->steps * T + (o->fall ? t_fall : T * 0.5);
    tr->strikes = calloc((size_t)o->steps + 1, sizeof *tr->strikes);
    if (!tr->strikes)
        return -1;
    tr->cap_strikes = (size_t)o->steps + 1;
    double stance_x = 0;
    int step = 0, leg = 0;
    size_t k = 0;
    for (;;) {
        double t_clock = k * dt;
        double t_strike = (step + 1) * T;
        int strike_next = step < o->steps && t_strike <= t_clock + 1e-9 * dt;
        double t = strike_next ? t_strike : t_clock;
        if (t > t_end + 1e-12 && !strike_next)
            break;
        struct kick_sample s;
        memset(&s, 0, sizeof s);
        s.t = t;
        s.step = step;
        s.stance_leg = leg;
        s.stance_x = stance_x;
        double tau = t - step * T;
        if (step >= o->steps && o->fall) {
            /* Topples forward: the stance leg rotates down to the floor. */
            double f = fmin(tau / t_fall, 1.0);
            struct kick_sample s0;
            step_state(p, o, 0, &s0);
            s.phi1 = s0.phi1 - (s0.phi1 + M_PI / 2) * f * f;
            s.dphi1 = -(s0.phi1 + M_PI / 2) * 2 * f / t_fall;
            s.phi2 = s0.phi2 + 0.6 * f;
            s.dphi2 = 0.6 / t_fall;
            s.l1 = s.l2 = p->model.leg_length;
        } else {
            step_state(p, o, tau, &s);
        }
        synth_positions(&s);
        s.energy = energy(p, &s);
        if (strike_next) {
            /* pre: the end of the step */
            step_state(p, o, T, &s);
            s.t = t_strike;
            synth_positions(&s);
            s.energy = energy(p, &s);
            struct kick_sample pre = s;
            if (push(tr, &pre))
                return -1;
            struct kick_strike *st = &tr->strikes[tr->n_strikes++];
            st->step = step + 1;
            st->t = t_strike;
            st->pre = (struct kick_state){
                .phi1 = pre.phi1, .phi2 = pre.phi2, .dphi1 = pre.dphi1, .dphi2 = pre.dphi2,
            };
            st->energy_pre = pre.energy;
            double new_stance = pre.foot_x;
            st->step_length = fabs(new_stance - stance_x);
            stance_x = new_stance;
            st->stance_x = stance_x;
            step++;
            leg ^= 1;
            struct kick_sample post;
            memset(&post, 0, sizeof post);
            step_state(p, o, 0, &post);
            post.t = t_strike;
            post.step = step;
            post.stance_leg = leg;
            post.stance_x = stance_x;
            if (step >= o->steps && o->fall) {
                post.dphi1 *= 0.6;
                post.dphi2 *= 0.6;
            }
            synth_positions(&post);
            post.energy = energy(p, &post) * 0.97;
            st->post = (struct kick_state){
                .phi1 = post.phi1, .phi2 = post.phi2, .dphi1 = post.dphi1, .dphi2 = post.dphi2,
            };
            st->energy_post = post.energy;
            st->impact_loss = st->energy_pre - st->energy_post;
            if (push(tr, &post))
                return -1;
            continue;
        }
        if (push(tr, &s))
            return -1;
        k++;
    }
    /* The end instant itself, when it is not on the clock. */
    const struct kick_sample *last = &tr->samples[tr->n_samples - 1];
    if (last->t < t_end - 1e-12) {
        struct kick_sample s = *last;
        double tau = t_end - step * T;
        s.t = t_end;
        if (o->fall) {
            struct kick_sample s0;
            step_state(p, o, 0, &s0);
            s.phi1 = -M_PI / 2;
            s.phi2 = s0.phi2 + 0.6;
        } else {
            step_state(p, o, tau, &s);
            s.t = t_end;
        }
        synth_positions(&s);
        s.energy = energy(p, &s);
        if (push(tr, &s))
            return -1;
    }
    tr->t_end = t_end;
    tr->distance = stance_x;
    tr->energy_start = tr->samples[0].energy;
    tr->outcome = o->fall ? KICK_OUTCOME_FELL : KICK_OUTCOME_WALKING;
    if (o->fall)
        snprintf(tr->reason, sizeof tr->reason, "the hip reached the floor at t = %.2f s", t_end);
    else
        snprintf(tr->reason, sizeof tr->reason, "reached its budget of %d steps", o->steps);
    return 0;
}

int synth_pose(struct kick_trajectory *tr, const struct kick_params *p, double phi1,
               double phi2, double l1, double l2, double stance_x)
{
    memset(tr, 0, sizeof *tr);
    struct kick_sample s;
    memset(&s, 0, sizeof s);
    s.phi1 = phi1;
    s.phi2 = phi2;
    s.dphi1 = -1.0;
    s.dphi2 = 0.5;
    s.l1 = l1;
    s.l2 = l2;
    s.stance_x = stance_x;
    synth_positions(&s);
    s.energy = energy(p, &s);
    if (push(tr, &s))
        return -1;
    tr->outcome = KICK_OUTCOME_WALKING;
    snprintf(tr->reason, sizeof tr->reason, "a single pose");
    return 0;
}

void synth_free(struct kick_trajectory *tr)
{
    free(tr->samples);
    free(tr->strikes);
    memset(tr, 0, sizeof *tr);
}
