/* common.h - settings the physics tests start from, written out in full so
 * each test states the physics it checks without relying on the parser. */
#ifndef KICK_TEST_COMMON_H
#define KICK_TEST_COMMON_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim/params.h"

/* cmocka 1.1.5 (Debian 12) has no assert_double_equal: |a - b| <= tol, with
 * both values in the message when it fails. */
#define assert_near(a, b, tol)                                                      \
    do {                                                                            \
        const double a_ = (a), b_ = (b), t_ = (tol);                                \
        if (!(fabs(a_ - b_) <= t_))                                                 \
            fail_msg("%s = %.12g, expected %s = %.12g within %.3g", #a, a_, #b, b_, \
                     t_);                                                           \
    } while (0)

/* The integrator the tests use: ARKODE's Dormand-Prince (the default), or
 * the one KICK_TEST_METHOD names (adams), so that meson runs the physics,
 * the drives and the records once more with CVODE's Adams at the same
 * tolerances (tests/core/meson.build): every method a user can choose
 * holds every physics test. */
static inline enum kick_method test_method(void)
{
    const char *m = getenv("KICK_TEST_METHOD");
    return m && !strcmp(m, "adams") ? KICK_METHOD_ADAMS : KICK_METHOD_DOPRI;
}

/* The paper's biped: M = 0.1 kg, m = 1 kg, l = 1 m, g = 9.8, eta = 0.5,
 * level floor, constant legs, from the paper's Figure 3 start. */
static inline void paper_biped(struct kick_params *p)
{
    *p = (struct kick_params){
        .model = {.hip_mass = 0.1, .foot_mass = 1.0, .leg_length = 1.0, .gravity = 9.8,
                  .slope = 0.0, .equations = KICK_EQ_DERIVED},
        .impact = {.restitution = 0.5},
        .events = {.scuffing = KICK_SCUFF_IGNORE, .min_step = 0.01, .max_step_time = 3.0,
                   .backward = KICK_BACKWARD_FALL},
        .actuation = {.profile = KICK_PROFILE_NONE, .amplitude = 0.1, .omega = 10.0,
                      .phase = 0.0, .delay = 0.0, .width = 0.2, .legs = KICK_LEGS_BOTH},
        .pushoff = {.impulse = 0.0, .timing = KICK_PUSH_BEFORE},
        .hip = {.stiffness = 0.0, .rest_angle = 0.0, .torque = 0.0, .delay = 0.0, .width = 0.2},
        .feedback = {.setting = KICK_FEEDBACK_NONE, .target = {.fixpoint = 1}, .min = 0.0,
                     .max = 1000.0},
        .solver = {.rtol = 1e-9, .atol = 1e-9, .max_time = 600.0, .max_steps = 500000,
                   .method = test_method()},
        .render = {.width = 1920, .height = 1080, .fps = 30.0, .slowdown = 1.0,
                   .pictures = KICK_PIC_PNGS, .compression = 1, .gif_width = 0,
                   .gif_fps = 15.0},
        .run = {.phi1 = 0.2, .dphi1 = -2.165, .phi2 = 0.2, .dphi2 = 0.0, .steps = 10,
                .duration = 10.0, .start = KICK_START_INITIAL},
    };
}

/* Garcia et al.'s simplest walking model: g = l = 1, m/M = 1e-7, eta = 0,
 * slope 0.009, started near its period-one gait. */
static inline void simplest_walker(struct kick_params *p)
{
    paper_biped(p);
    p->model = (struct kick_model){.hip_mass = 1.0, .foot_mass = 1e-7, .leg_length = 1.0,
                                   .gravity = 1.0, .slope = 0.009, .equations = KICK_EQ_DERIVED};
    p->impact.restitution = 0.0;
    p->events.max_step_time = 10.0;
    p->run = (struct kick_start){.phi1 = 0.2, .dphi1 = -0.2, .phi2 = 0.2, .dphi2 = 0.18,
                                 .steps = 20, .duration = 1000.0, .start = KICK_START_INITIAL};
}

/* The hip-heavy biped (M = 1 kg, m = 0.1 kg, eta as given) kicked by a
 * sin^2 bump of amplitude A, `delay` after every strike, lasting `width`,
 * on the legs given. */
static inline void kicked_hip_heavy(struct kick_params *p, double eta, enum kick_legs legs,
                                    double amplitude, double delay, double width)
{
    paper_biped(p);
    p->model.hip_mass = 1.0;
    p->model.foot_mass = 0.1;
    p->impact.restitution = eta;
    p->actuation.profile = KICK_PROFILE_PULSE;
    p->actuation.legs = legs;
    p->actuation.amplitude = amplitude;
    p->actuation.delay = delay;
    p->actuation.width = width;
}

#endif
