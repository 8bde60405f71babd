/* test_physics.c - the simulator against the laws it must obey and the
 * published results it must reproduce (physics.md). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>

#include <cmocka.h>

#include "common.h"
#include "model/drive.h"
#include "model/biped.h"
#include "model/impact.h"
#include "sim/sim.h"

static void simulate(const struct kick_params *p, double dt, int no_events,
                     struct kick_trajectory *tr)
{
    const struct kick_sim_options o = {dt, dt > 0, NULL, no_events, NULL, 0};
    int rc = kick_simulate(p, &o, tr);
    assert_int_equal(rc, 0);
}

/* Constant legs, no impact: T + V is a constant of the motion. At
 * rtol = atol = 1e-13 the integrator's local errors, summed over the ~9000
 * steps of 10 s, stay below 1e-9 of the energy (measured: 6.5e-10; at 1e-12
 * it is 2.8e-9, so the bound is what the tolerance buys, not slack). The motion is the free
 * double pendulum from the Figure 3 start, spinning chaotically through the
 * floor (no events), which exercises every term of the equations. */
static void energy_is_conserved_with_constant_legs(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    paper_biped(&p);
    p.solver.rtol = 1e-13;
    p.solver.atol = 1e-13;
    p.run.duration = 10.0;
    simulate(&p, 0.01, 1, &tr);
    assert_true(tr.n_samples > 900);
    assert_near(tr.samples[tr.n_samples - 1].t, 10.0, 1e-12);
    double worst = 0.0, e0 = tr.samples[0].energy;
    for (size_t i = 0; i < tr.n_samples; i++)
        worst = fmax(worst, fabs(tr.samples[i].energy - e0) / fabs(e0));
    print_message("largest relative energy change %.3g over %zu samples\n", worst, tr.n_samples);
    assert_true(worst < 1e-9);
    /* and the motion is not trivial: the swing leg went all the way round */
    double maxphi2 = 0.0;
    for (size_t i = 0; i < tr.n_samples; i++)
        maxphi2 = fmax(maxphi2, fabs(tr.samples[i].phi2));
    assert_true(maxphi2 > M_PI);
    kick_trajectory_free(&tr);
}

/* The same law on a slope, for a hip-heavy walker: gravity along the floor
 * is in the potential, so it must be in the equations with the right sign. */
static void energy_is_conserved_on_a_slope(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    paper_biped(&p);
    p.model.hip_mass = 1.0;
    p.model.foot_mass = 0.1;
    p.model.slope = 0.1;
    p.solver.rtol = 1e-12;
    p.solver.atol = 1e-12;
    p.run.duration = 5.0;
    simulate(&p, 0.01, 1, &tr);
    double e0 = tr.samples[0].energy, worst = 0.0;
    for (size_t i = 0; i < tr.n_samples; i++)
        worst = fmax(worst, fabs(tr.samples[i].energy - e0) / fabs(e0));
    assert_true(worst < 1e-9);
    kick_trajectory_free(&tr);
}

/* With l(t), the energy change over a swing equals the actuators' work.
 * The work W is integrated alongside the motion as the power f1 dl1 + f2
 * dl2 of the axial leg forces, which come from Newton's second law for each
 * mass (model/eom.c), never from the energy; E comes from positions and
 * velocities. Agreement to 1e-7 J at rtol 1e-11 (E ~ 1-4 J) is what the
 * tolerance allows over a few hundred steps; a wrong sign or a missing
 * ddl term in the equations breaks it by 1e-2 J or more. */
static void check_work_balance(struct kick_params *p)
{
    struct kick_trajectory tr;
    p->solver.rtol = 1e-11;
    p->solver.atol = 1e-11;
    simulate(p, 0.0, 0, &tr);
    assert_true(tr.n_strikes >= 1);
    double e_start = tr.energy_start;
    double moved = 0.0;
    for (size_t i = 0; i < tr.n_strikes; i++) {
        const struct kick_strike *s = &tr.strikes[i];
        assert_near(s->energy_pre - e_start, s->actuator_work, 1e-7);
        moved += fabs(s->actuator_work);
        e_start = s->energy_post;
    }
    assert_true(moved > 1e-3); /* the actuators did real work */
    kick_trajectory_free(&tr);
}

static void energy_change_equals_actuator_work_sine(void **state)
{
    (void)state;
    struct kick_params p;
    paper_biped(&p);
    p.actuation.profile = KICK_PROFILE_SINE;
    p.actuation.amplitude = 0.1;
    p.actuation.omega = 10.0;
    p.run = (struct kick_start){0.1, -1.5, 0.1, 0.0, 5, 10.0, KICK_START_INITIAL};
    check_work_balance(&p);
}

static void energy_change_equals_actuator_work_one_leg_kick(void **state)
{
    (void)state;
    struct kick_params p;
    /* the swing leg shortens by 5 cm (lengthened, it would push its foot
     * through the floor in mid-swing: a fall since issue 31) */
    kicked_hip_heavy(&p, 0.0, KICK_LEGS_SWING, -0.05, 0.05, 0.2);
    p.run = (struct kick_start){0.2, -1.0, 0.2, -1.0, 3, 10.0, KICK_START_INITIAL};
    check_work_balance(&p);
}

/* The free double pendulum with a sine on both legs, no events: E(t) - E(0)
 * = W(t) at every sample, long after the first swing. */
static void energy_balance_holds_through_a_long_actuated_swing(void **state)
{
    (void)state;
    struct kick_params p;
    paper_biped(&p);
    p.actuation.profile = KICK_PROFILE_PULSE;
    p.actuation.legs = KICK_LEGS_BOTH;
    p.actuation.amplitude = 0.2;
    p.actuation.width = 0.7;
    p.solver.rtol = 1e-11;
    p.solver.atol = 1e-11;
    p.run.duration = 1.0;
    p.run.steps = 1;
    struct kick_trajectory tr;
    simulate(&p, 0.0, 0, &tr);
    assert_int_equal(tr.n_strikes, 1);
    assert_near(tr.strikes[0].energy_pre - tr.energy_start,
                        tr.strikes[0].actuator_work, 1e-7);
    assert_true(fabs(tr.strikes[0].actuator_work) > 1e-2);
    kick_trajectory_free(&tr);
}

/* ---- heel strike ------------------------------------------------------ */

static const struct kick_biped paper_b = {0.1, 1.0, 9.8, 0.0, 1.0, KICK_EQ_DERIVED};
static const struct kick_biped heavy_hip_b = {1.0, 0.1, 9.8, 0.0, 1.0, KICK_EQ_DERIVED};

/* A pre-strike state: legs at equal angles alpha < 0, rates that bring the
 * swing foot down. */
static struct kick_state strike_state(double alpha, double d1, double d2)
{
    struct kick_state s = {alpha, alpha, d1, d2};
    return s;
}

static void plastic_strike_conserves_angular_momentum_about_the_foot(void **state)
{
    (void)state;
    const struct kick_leg_lengths L = {1.0, 0, 0, 1.0, 0, 0};
    const struct kick_biped *bs[2] = {&paper_b, &heavy_hip_b};
    for (int k = 0; k < 2; k++) {
        for (double a = -0.05; a >= -0.45; a -= 0.1) {
            struct kick_state pre = strike_state(a, -2.0, 0.3);
            struct kick_points pt;
            struct kick_impact_result r;
            kick_biped_points(&pre, &L, &pt);
            const double Lpre = kick_angular_momentum(bs[k], &pre, &L, pt.foot);
            kick_impact_apply(bs[k], 0.0, &pre, &L, &r);
            const double origin[2] = {0, 0};
            const double Lpost = kick_angular_momentum(bs[k], &r.post, &L, origin);
            assert_near(Lpost, Lpre, 1e-12 * fabs(Lpre) + 1e-14);
            /* and something happened: the rates changed */
            assert_true(fabs(r.post.dphi1 + pre.dphi2) > 1e-3);
        }
    }
}

static void no_strike_gains_energy_without_actuators(void **state)
{
    (void)state;
    const struct kick_leg_lengths L = {1.0, 0, 0, 1.0, 0, 0};
    srand(12345);
    int lost = 0;
    for (int i = 0; i < 2000; i++) {
        const struct kick_biped *b = (i & 1) ? &paper_b : &heavy_hip_b;
        const double a = -0.02 - 0.5 * rand() / (double)RAND_MAX;
        const double d1 = -4.0 * rand() / (double)RAND_MAX;
        const double d2 = 6.0 * rand() / (double)RAND_MAX - 3.0;
        const double eta = rand() / (double)RAND_MAX;
        struct kick_state pre = strike_state(a, d1, d2);
        struct kick_impact_result r;
        kick_impact_apply(b, eta, &pre, &L, &r);
        assert_true(r.kinetic_post <= r.kinetic_pre * (1.0 + 1e-12));
        lost += r.kinetic_post < r.kinetic_pre * (1.0 - 1e-6);
    }
    assert_true(lost > 1900); /* a strike almost always loses energy */
}

static void strike_swaps_roles_and_pins_the_new_stance_foot(void **state)
{
    (void)state;
    const struct kick_leg_lengths L = {1.0, 0, 0, 1.1, 0, 0}; /* unequal legs */
    /* l1 cos phi1 = l2 cos phi2 with both negative: the foot is on the floor */
    const double phi1 = -0.2, phi2 = -acos(cos(phi1) / 1.1);
    struct kick_state pre = {phi1, phi2, -1.5, 0.4};
    struct kick_impact_result r;
    struct kick_points before, after;
    kick_impact_apply(&paper_b, 0.3, &pre, &L, &r);
    assert_near(r.post.phi1, -pre.phi2, 1e-15);
    assert_near(r.post.phi2, -pre.phi1, 1e-15);
    /* the hip, seen from the new stance foot, is where it was */
    const struct kick_leg_lengths Ls = {1.1, 0, 0, 1.0, 0, 0};
    kick_biped_points(&pre, &L, &before);
    kick_biped_points(&r.post, &Ls, &after);
    assert_near(after.hip[0], before.hip[0] - before.foot[0], 1e-12);
    assert_near(after.hip[1], before.hip[1] - before.foot[1], 1e-12);
    /* the new swing foot is the old stance foot, on the floor */
    assert_near(after.foot[0], -before.foot[0], 1e-12);
    assert_near(after.foot[1], 0.0, 1e-12);
    assert_near(r.foot_step[1], 0.0, 1e-12);
    /* and it leaves the floor */
    assert_true(r.trailing_vy > 0.0);
    assert_near(after.dfoot[1], r.trailing_vy, 1e-12);
}

/* The impulse-momentum law itself: right after the impulse the striking
 * foot moves with (0, -eta v_n) (no slip, Newton restitution), the change of
 * the masses' linear momentum is the impulse, the angular momentum about
 * the striking foot is unchanged, and the trailing foot, free of impulses,
 * changed its velocity only along its massless leg. */
static void strike_obeys_impulse_momentum_and_restitution(void **state)
{
    (void)state;
    const struct kick_leg_lengths L = {1.0, 0, 0, 1.0, 0, 0};
    const struct kick_biped *b = &paper_b;
    for (double eta = 0.0; eta <= 1.0; eta += 0.25) {
        struct kick_state pre = strike_state(-0.2, -2.0, 0.1);
        struct kick_points pt;
        struct kick_impact_result r;
        kick_biped_points(&pre, &L, &pt);
        const double vn = pt.dfoot[1];
        assert_true(vn < 0);
        kick_impact_apply(b, eta, &pre, &L, &r);
        assert_near(r.v_free[2][0], 0.0, 1e-12);
        assert_near(r.v_free[2][1], -eta * vn, 1e-12);
        const double m = b->foot_mass, M = b->hip_mass;
        for (int k = 0; k < 2; k++) {
            const double dP = m * r.v_free[0][k] + M * (r.v_free[1][k] - pt.dhip[k])
                            + m * (r.v_free[2][k] - pt.dfoot[k]);
            assert_near(dP, r.impulse[k], 1e-12);
        }
        /* angular momentum about F, before and after the impulse */
        double Hb = 0, Ha = 0;
        const double rS[2] = {-pt.foot[0], -pt.foot[1]};
        const double rH[2] = {pt.hip[0] - pt.foot[0], pt.hip[1] - pt.foot[1]};
        Hb = M * (rH[0] * pt.dhip[1] - rH[1] * pt.dhip[0]);
        Ha = m * (rS[0] * r.v_free[0][1] - rS[1] * r.v_free[0][0])
           + M * (rH[0] * r.v_free[1][1] - rH[1] * r.v_free[1][0]);
        assert_near(Ha, Hb, 1e-12);
        /* trailing foot: velocity change along e1 = (sin phi1, cos phi1) only */
        const double cross = r.v_free[0][0] * cos(pre.phi1) - r.v_free[0][1] * sin(pre.phi1);
        assert_near(cross, 0.0, 1e-12);
    }
}

/* ---- the paper's and Garcia's results ----------------------------------- */

static void figure3_start_makes_one_symmetric_step(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    paper_biped(&p);
    simulate(&p, 0.0, 0, &tr);
    assert_true(tr.n_strikes >= 1);
    const struct kick_strike *s = &tr.strikes[0];
    assert_near(s->t, 0.36, 0.01);
    assert_near(s->pre.phi1, -0.20, 0.002);
    assert_near(s->pre.phi2, -0.20, 0.002);
    /* the strike is located to the solver's tolerance: phi1 = phi2 there */
    assert_near(s->pre.phi1, s->pre.phi2, 1e-8);
    /* Figure 4: the second step fails */
    assert_int_equal(tr.n_strikes, 1);
    assert_int_equal(tr.outcome, KICK_OUTCOME_FELL);
    kick_trajectory_free(&tr);
}

static void figure2_start_does_not_walk(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    paper_biped(&p);
    p.run = (struct kick_start){0.1, -1.5, 0.1, 0.0, 10, 10.0, KICK_START_INITIAL};
    simulate(&p, 0.0, 0, &tr);
    assert_int_equal(tr.outcome, KICK_OUTCOME_FELL);
    assert_true(tr.n_strikes <= 2);
    assert_true(tr.t_end < 1.0);
    kick_trajectory_free(&tr);
}

static void simplest_walking_model_reaches_garcias_gait(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    simplest_walker(&p);
    p.solver.rtol = 1e-10;
    p.solver.atol = 1e-10;
    simulate(&p, 0.0, 0, &tr);
    assert_int_equal(tr.outcome, KICK_OUTCOME_WALKING);
    assert_int_equal(tr.n_strikes, 20);
    const struct kick_strike *s = &tr.strikes[19];
    assert_near(s->post.phi1, 0.20031, 1e-4);
    assert_near(s->post.dphi1, -0.19983, 1e-4);
    /* passive walking: what the slope gives per step, the strike takes */
    const double drop = p.model.hip_mass * p.model.gravity * sin(p.model.slope) * s->step_length;
    assert_near(s->impact_loss, drop, 1e-4 * drop + 1e-7);
    kick_trajectory_free(&tr);
}

/* The printed Eq. (3) has + m g l sin phi2: the swing leg is an inverted
 * pendulum, and from the Figure 3 start the legs spin away within 0.3 s
 * instead of making the step (physics.md). */
static void printed_equations_diverge_from_figure3_start(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    paper_biped(&p);
    p.model.equations = KICK_EQ_PAPER;
    simulate(&p, 0.005, 0, &tr);
    assert_int_equal(tr.n_strikes, 0);
    assert_int_equal(tr.outcome, KICK_OUTCOME_FELL);
    double t_away = INFINITY;
    for (size_t i = 0; i < tr.n_samples; i++)
        if (fabs(tr.samples[i].phi2) > 1.0 || fabs(tr.samples[i].phi1) > 1.0) {
            t_away = tr.samples[i].t;
            break;
        }
    assert_true(t_away < 0.3);
    kick_trajectory_free(&tr);

    /* while the derived equations keep phi2 below 0.25 rad over that time */
    paper_biped(&p);
    simulate(&p, 0.005, 0, &tr);
    for (size_t i = 0; i < tr.n_samples && tr.samples[i].t < 0.3; i++)
        assert_true(fabs(tr.samples[i].phi2) < 0.25);
    kick_trajectory_free(&tr);
}

/* With constant legs the printed and derived equations differ only by the
 * sign of Eq. (3)'s gravity term: with g = 0 they must agree exactly. */
static void printed_equations_equal_derived_without_gravity_and_actuation(void **state)
{
    (void)state;
    struct kick_biped b = paper_b;
    const struct kick_leg_lengths L = {1.0, 0, 0, 1.0, 0, 0};
    b.gravity = 0.0;
    for (double a = -1.0; a <= 1.0; a += 0.25) {
        struct kick_state s = {a, 0.3 - a, -1.2 + a, 0.7};
        double ad[2], ap[2];
        b.equations = KICK_EQ_DERIVED;
        kick_biped_accel(&b, &s, &L, ad);
        b.equations = KICK_EQ_PAPER;
        kick_biped_accel(&b, &s, &L, ap);
        assert_near(ad[0], ap[0], 1e-12);
        assert_near(ad[1], ap[1], 1e-12);
    }
}

/* ---- actuation -------------------------------------------------------- */

static void kick_bump_has_exact_rates_and_starts_and_ends_at_rest(void **state)
{
    (void)state;
    struct kick_params p;
    paper_biped(&p);
    p.actuation = (struct kick_actuation){.profile = KICK_PROFILE_PULSE, .amplitude = 0.08,
                                          .delay = 0.1, .width = 0.3, .legs = KICK_LEGS_STANCE};
    struct kick_drives act;
    const struct kick_drive_settings ds = kick_params_drives(&p);
    kick_drives_init(&act, &ds, 1.0);
    kick_drives_strike(&act, 0.0, 0, NULL);
    double l, dl, ddl;
    kick_drives_leg(&act, 0.1, 0, &l, &dl, &ddl);
    assert_near(l, 1.0, 1e-15);
    assert_near(dl, 0.0, 1e-15);
    kick_drives_leg(&act, 0.25, 0, &l, &dl, &ddl);
    assert_near(l, 1.08, 1e-12); /* the middle of the bump */
    kick_drives_leg(&act, 0.4, 0, &l, &dl, &ddl);
    assert_near(l, 1.0, 1e-12);
    assert_near(dl, 0.0, 1e-12);
    /* the other leg is untouched */
    kick_drives_leg(&act, 0.25, 1, &l, &dl, &ddl);
    assert_near(l, 1.0, 0.0);
    /* central differences of l and dl give dl and ddl */
    const double h = 1e-6;
    for (double t = 0.11; t < 0.4; t += 0.037) {
        double lp, dlp, ddlp, lm, dlm, ddlm;
        kick_drives_leg(&act, t + h, 0, &lp, &dlp, &ddlp);
        kick_drives_leg(&act, t - h, 0, &lm, &dlm, &ddlm);
        kick_drives_leg(&act, t, 0, &l, &dl, &ddl);
        assert_near((lp - lm) / (2 * h), dl, 1e-6);
        assert_near((dlp - dlm) / (2 * h), ddl, 1e-4);
    }
}

/* A kick on the stance leg that runs through the next strike stays on its
 * physical leg: leg lengths are continuous through the swap. */
static void one_leg_kick_keeps_leg_lengths_continuous_through_strikes(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory tr;
    kicked_hip_heavy(&p, 0.0, KICK_LEGS_STANCE, 0.03, 0.2, 0.5);
    p.run = (struct kick_start){0.2, -1.0, 0.2, -1.0, 3, 10.0, KICK_START_INITIAL};
    simulate(&p, 0.01, 0, &tr);
    assert_true(tr.n_strikes >= 1);
    int through = 0;
    for (size_t i = 1; i < tr.n_samples; i++) {
        const struct kick_sample *a = &tr.samples[i - 1], *b = &tr.samples[i];
        if (a->t != b->t)
            continue; /* a strike: pre and post share t */
        assert_int_not_equal(a->stance_leg, b->stance_leg);
        assert_near(b->l1, a->l2, 1e-15);
        assert_near(b->l2, a->l1, 1e-15);
        assert_near(b->dl1, a->dl2, 1e-15);
        assert_near(b->dl2, a->dl1, 1e-15);
        through += a->l1 != 1.0;
    }
    assert_true(through > 0); /* a bump really ran through a strike */
    kick_trajectory_free(&tr);
}

/* Starting in the middle of a walk: a run that begins just after strike k,
 * with the earlier strikes given as prior strikes, takes the same next
 * step as the long run does, although kicks run through the strikes. */
static void a_run_can_start_mid_walk_with_kicks_pending(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_trajectory whole, rest;
    kicked_hip_heavy(&p, 0.0, KICK_LEGS_STANCE, 0.04, 0.3, 0.5);
    p.solver.rtol = p.solver.atol = 1e-11;
    p.run = (struct kick_start){0.15, -1.0, 0.15, -1.0, 2, 10.0, KICK_START_INITIAL};
    simulate(&p, 0.0, 0, &whole);
    assert_int_equal(whole.n_strikes, 2);
    const struct kick_strike *k1 = &whole.strikes[0], *k2 = &whole.strikes[1];
    /* the kick of the start (0.3..0.8 s) runs through the strike at k1->t */
    assert_true(k1->t > 0.3 && k1->t < 0.8);

    struct kick_params q = p;
    q.run = (struct kick_start){k1->post.phi1, k1->post.dphi1, k1->post.phi2, k1->post.dphi2,
                                1, 10.0, KICK_START_INITIAL};
    const double prior[1] = {-k1->t};
    const struct kick_sim_options o = {0.0, 0, NULL, 0, prior, 1};
    assert_int_equal(kick_simulate(&q, &o, &rest), 0);
    assert_int_equal(rest.n_strikes, 1);
    assert_near(rest.strikes[0].t, k2->t - k1->t, 1e-8);
    const struct kick_state *got = &rest.strikes[0].post, *want = &k2->post;
    assert_near(got->phi1, want->phi1, 1e-7);
    assert_near(got->phi2, want->phi2, 1e-7);
    assert_near(got->dphi1, want->dphi1, 1e-7);
    assert_near(got->dphi2, want->dphi2, 1e-7);
    assert_near(rest.strikes[0].actuator_work, k2->actuator_work, 1e-8);

    /* without the prior strike the pending kick is missing: another step */
    const struct kick_sim_options none = {0.0, 0, NULL, 0, NULL, 0};
    struct kick_trajectory wrong;
    assert_int_equal(kick_simulate(&q, &none, &wrong), 0);
    assert_true(wrong.n_strikes == 0 || fabs(wrong.strikes[0].post.phi1 - k2->post.phi1) > 1e-4);
    kick_trajectory_free(&wrong);
    kick_trajectory_free(&whole);
    kick_trajectory_free(&rest);
}

/* The step's duration is a smooth function of the start even when a kick
 * ends during the step: the integrator restarts at the kick's end and sees
 * one smooth profile on each side (kick_drives_restart). Second
 * differences with steps h and 2h then agree (the curvature of a smooth
 * function); a profile that flips a few ulps past the kick's end adds
 * noise of order 1e-10 s to each duration, which at h = 1e-5 rad/s shows in
 * the second differences. */
static void step_duration_is_smooth_across_a_kick_end(void **state)
{
    (void)state;
    struct kick_params p;
    kicked_hip_heavy(&p, 0.5, KICK_LEGS_BOTH, 0.09, 0.6, 0.25);
    p.solver.rtol = p.solver.atol = 1e-12;
    const double h = 1e-5, d0 = -0.141;
    double T[5];
    for (int k = 0; k < 5; k++) {
        struct kick_trajectory tr;
        p.run = (struct kick_start){0.0385, d0 + (k - 2) * h, 0.0385, 0.141, 1, 10.0,
                                    KICK_START_INITIAL};
        simulate(&p, 0.0, 0, &tr);
        assert_int_equal(tr.n_strikes, 1);
        assert_true(tr.strikes[0].t > 0.85); /* the kick (0.6..0.85 s) ended in the step */
        T[k] = tr.strikes[0].t;
        kick_trajectory_free(&tr);
    }
    const double c1 = (T[3] - 2 * T[2] + T[1]) / (h * h);
    const double c2 = (T[4] - 2 * T[2] + T[0]) / (4 * h * h);
    /* measured: c = 3671.65 both ways with the fix (they differ by 0.01);
     * 3674.45 against 3672.28 when the profile flips past the kick's end */
    assert_near(c1, c2, 0.5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(energy_is_conserved_with_constant_legs),
        cmocka_unit_test(energy_is_conserved_on_a_slope),
        cmocka_unit_test(energy_change_equals_actuator_work_sine),
        cmocka_unit_test(energy_change_equals_actuator_work_one_leg_kick),
        cmocka_unit_test(energy_balance_holds_through_a_long_actuated_swing),
        cmocka_unit_test(plastic_strike_conserves_angular_momentum_about_the_foot),
        cmocka_unit_test(no_strike_gains_energy_without_actuators),
        cmocka_unit_test(strike_swaps_roles_and_pins_the_new_stance_foot),
        cmocka_unit_test(strike_obeys_impulse_momentum_and_restitution),
        cmocka_unit_test(figure3_start_makes_one_symmetric_step),
        cmocka_unit_test(figure2_start_does_not_walk),
        cmocka_unit_test(simplest_walking_model_reaches_garcias_gait),
        cmocka_unit_test(printed_equations_diverge_from_figure3_start),
        cmocka_unit_test(printed_equations_equal_derived_without_gravity_and_actuation),
        cmocka_unit_test(kick_bump_has_exact_rates_and_starts_and_ends_at_rest),
        cmocka_unit_test(one_leg_kick_keeps_leg_lengths_continuous_through_strikes),
        cmocka_unit_test(a_run_can_start_mid_walk_with_kicks_pending),
        cmocka_unit_test(step_duration_is_smooth_across_a_kick_end),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
