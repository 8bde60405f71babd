/* test_drives.c - the drives (model/drive.h) against the laws they must obey:
 * energy balance with each drive, Kuo's push-off identities in the
 * point-mass limit, Kuo's actuated simplest walker against an independent
 * integrator written here, and feedback that stabilises an unstable gait
 * (physics.md, "Push-off, hip spring"). */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "analysis/fixpoint.h"
#include "common.h"
#include "lesson/lesson.h"
#include "model/biped.h"
#include "model/drive.h"
#include "model/impact.h"
#include "sim/sim.h"

/* Kuo's walker in units M = g = l = 1, feet m = 1e-8 M, level floor, plastic
 * strikes, started near the gait of Horchler's actuwm.m (step 0.4 l). */
static void kuo_walker(struct kick_params *p, double P, enum kick_pushoff_timing timing,
                       double k_spring)
{
    paper_biped(p);
    p->model = (struct kick_model){.hip_mass = 1.0, .foot_mass = 1e-8, .leg_length = 1.0,
                                   .gravity = 1.0, .slope = 0.0, .equations = KICK_EQ_DERIVED};
    p->impact.restitution = 0.0;
    p->events.max_step_time = 10.0;
    p->pushoff = (struct kick_pushoff){.impulse = P, .timing = timing};
    /* k in units of m g l, the swing leg's scale (physics.md) */
    p->hip.stiffness = k_spring * p->model.foot_mass * p->model.gravity * p->model.leg_length;
    p->run = (struct kick_start){.phi1 = 0.2014, .dphi1 = -0.2094, .phi2 = 0.2014,
                                 .dphi2 = 0.1925, .steps = 20, .duration = 1000.0,
                                 .start = KICK_START_INITIAL};
}

static void find_gait(const struct kick_params *p, struct kick_fixpoint *fp)
{
    assert_int_equal(kick_fixpoint_find(p, NULL, fp), 0);
    assert_true(fp->found);
}

/* Point-mass limit, level ground, periodic gait: the hip's velocity is
 * turned by 2 alpha at an unchanged size v, so P = M v tan(alpha) whichever
 * the timing. Before the strike the push does P^2 / 2M and the strike loses
 * as much; after it, M v^2 sin^2(2 alpha) / 2; their ratio is 4 cos^4 alpha.
 * With m / M = 1e-8 the finite feet move these by ~1e-8; the gait is found
 * to ftol 2e-8 in its rates (fixpoint.h), so 1e-5 relative is the margin of
 * both, not slack for a wrong law (a push with the wrong direction or
 * work misses by O(alpha^2) = 4 %). */
static void pushoff_point_mass_limit_identities(void **state)
{
    (void)state;
    const double P = 0.0428;
    struct kick_params pb, pa;
    struct kick_fixpoint fb, fa;
    kuo_walker(&pb, P, KICK_PUSH_BEFORE, 0.0);
    kuo_walker(&pa, P, KICK_PUSH_AFTER, 0.0);
    find_gait(&pb, &fb);
    find_gait(&pa, &fa);
    const double M = 1.0;
    for (int k = 0; k < 2; k++) {
        const struct kick_fixpoint *f = k ? &fa : &fb;
        const double v = fabs(f->dphi1); /* l = 1 */
        assert_near(P, M * v * tan(f->alpha), 1e-5 * P);
    }
    /* the same gait for both timings */
    assert_near(fa.alpha, fb.alpha, 1e-6);
    const double vb = fabs(fb.dphi1), va = fabs(fa.dphi1);
    const double wb = P * P / (2 * M), wa = 0.5 * M * va * va * pow(sin(2 * fa.alpha), 2);
    assert_near(fb.actuator_work, wb, 1e-5 * wb);
    assert_near(fb.impact_loss, wb, 1e-5 * wb);
    assert_near(fa.actuator_work, wa, 1e-5 * wa);
    assert_near(fa.actuator_work / fb.actuator_work, 4 * pow(cos(fb.alpha), 4), 1e-5 * 4);
    (void)vb;
}

/* ---- an independent integrator: Garcia's scaled simplest walker ---------
 * theta'' = sin(theta - gamma),
 * phi''   = sin(theta - gamma) + sin(phi) (theta'^2 - cos(theta - gamma)) - k phi,
 * heel strike when phi - 2 theta crosses zero upward (after mid-stance):
 * theta+ = -theta-, theta'+ = cos(2 theta) theta'- + P sin(2 theta) (push at
 * the strike, Kuo 2002, as in actuwm.m), phi+ = -2 theta-, phi'+ =
 * (1 - cos 2 theta-) theta'+. Classic RK4 with a fixed step h = 2e-4 (error
 * ~h^4 per unit time, ~1e-14), the strike located by bisection on a
 * re-integrated sub-step. */
struct garcia { double k, P; };

static void garcia_rhs(const struct garcia *g, const double y[4], double d[4])
{
    d[0] = y[1];
    d[1] = sin(y[0]);
    d[2] = y[3];
    d[3] = sin(y[0]) + sin(y[2]) * (y[1] * y[1] - cos(y[0])) - g->k * y[2];
}

static void rk4(const struct garcia *g, const double y[4], double h, double out[4])
{
    double k1[4], k2[4], k3[4], k4[4], t[4];
    garcia_rhs(g, y, k1);
    for (int i = 0; i < 4; i++) t[i] = y[i] + 0.5 * h * k1[i];
    garcia_rhs(g, t, k2);
    for (int i = 0; i < 4; i++) t[i] = y[i] + 0.5 * h * k2[i];
    garcia_rhs(g, t, k3);
    for (int i = 0; i < 4; i++) t[i] = y[i] + h * k3[i];
    garcia_rhs(g, t, k4);
    for (int i = 0; i < 4; i++) out[i] = y[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/* One step from the post-strike (theta, theta'); returns the next. */
static void garcia_map(const struct garcia *g, const double x[2], double xn[2])
{
    double y[4] = {x[0], x[1], 2 * x[0], (1 - cos(2 * x[0])) * x[1]}, yn[4];
    const double h = 2e-4;
    int passed_mid = 0;
    for (int n = 0; n < 200000; n++) {
        rk4(g, y, h, yn);
        const double c0 = y[2] - 2 * y[0], c1 = yn[2] - 2 * yn[0];
        if (yn[0] < -0.05)
            passed_mid = 1;
        if (passed_mid && c0 < 0 && c1 >= 0) {
            double lo = 0, hi = h;
            for (int it = 0; it < 60; it++) {
                const double mid = 0.5 * (lo + hi);
                double ym[4];
                rk4(g, y, mid, ym);
                if (ym[2] - 2 * ym[0] < 0) lo = mid; else hi = mid;
            }
            rk4(g, y, hi, yn);
            const double th = yn[0];
            xn[0] = -th;
            xn[1] = cos(2 * th) * yn[1] + g->P * sin(2 * th);
            return;
        }
        memcpy(y, yn, sizeof y);
    }
    fail_msg("the independent walker did not strike");
}

/* Newton on x -> map(x) - x with central differences. */
static void garcia_gait(const struct garcia *g, double x[2])
{
    for (int it = 0; it < 30; it++) {
        double f[2], J[2][2];
        garcia_map(g, x, f);
        f[0] -= x[0];
        f[1] -= x[1];
        if (fabs(f[0]) + fabs(f[1]) < 1e-13)
            return;
        for (int j = 0; j < 2; j++) {
            double xp[2] = {x[0], x[1]}, xm[2] = {x[0], x[1]}, fp[2], fm[2];
            xp[j] += 1e-6;
            xm[j] -= 1e-6;
            garcia_map(g, xp, fp);
            garcia_map(g, xm, fm);
            for (int i = 0; i < 2; i++)
                J[i][j] = (fp[i] - xp[i] - fm[i] + xm[i]) / 2e-6;
        }
        const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        x[0] -= (J[1][1] * f[0] - J[0][1] * f[1]) / det;
        x[1] -= (-J[1][0] * f[0] + J[0][0] * f[1]) / det;
    }
}

/* Kuo's actuated simplest walker: push-off at the strike and a hip spring
 * k = 0.08 m g l (actuwm.m). kick's gait (finite feet m = 1e-8 M, its own
 * equations, CVODE, its push-off law) equals the independent scaled model
 * to 1e-6 in alpha: the feet move it by ~1e-8, the two integrators by
 * < 1e-9. */
static void kuo_actuated_walker_matches_an_independent_integrator(void **state)
{
    (void)state;
    const double P = 0.0428, k = 0.08;
    struct kick_params p;
    struct kick_fixpoint fp;
    kuo_walker(&p, P, KICK_PUSH_BEFORE, k);
    find_gait(&p, &fp);
    const struct garcia g = {.k = k, .P = P};
    double x[2] = {p.run.phi1, p.run.dphi1};
    garcia_gait(&g, x);
    assert_near(fp.alpha, x[0], 1e-6);
    assert_near(fp.dphi1, x[1], 1e-6);
    /* the spring changes the gait: it is not the spring-free one */
    struct kick_params q;
    struct kick_fixpoint fq;
    kuo_walker(&q, P, KICK_PUSH_BEFORE, 0.0);
    find_gait(&q, &fq);
    assert_true(fabs(fq.period - fp.period) > 1e-3);
}

/* ---- energy balance with each drive --------------------------------------
 * Between two strikes the energy changes by the work the drives did, W,
 * which the simulator integrates from the power (leg forces from Newton's
 * law for each mass, f1 dl1 + f2 dl2, plus Q . dphi of the generalised
 * force, a spring's left out): independent of the energy (kinetic +
 * gravitational + the spring's), which is computed from the state.
 * At rtol = atol = 1e-11 both agree to 1e-7 J over every step. Returns
 * the work done, pushes included, in J. */
static double step_balance(const struct kick_params *p, int min_steps)
{
    struct kick_trajectory tr;
    const struct kick_sim_options o = {.record_samples = 0};
    assert_int_equal(kick_simulate(p, &o, &tr), 0);
    assert_true((int)tr.n_strikes >= min_steps);
    double e_prev = tr.energy_start, total_push = 0.0, total_cont = 0.0;
    for (size_t i = 0; i < tr.n_strikes; i++) {
        const struct kick_strike *s = &tr.strikes[i];
        const double continuous = s->actuator_work - s->push_work;
        assert_near(s->energy_pre - e_prev, continuous, 1e-7);
        total_push += s->push_work;
        total_cont += continuous;
        e_prev = s->energy_post;
    }
    /* the run's ledger, an unfinished last step included */
    double loss = 0.0;
    for (size_t i = 0; i < tr.n_strikes; i++)
        loss += tr.strikes[i].impact_loss;
    assert_near(tr.energy_end - tr.energy_start,
                tr.actuator_work + tr.work_unfinished - loss, 1e-7);
    kick_trajectory_free(&tr);
    return fabs(total_push) + fabs(total_cont) + fabs(tr.work_unfinished);
}

/* The balance, for drives that do work. */
static void check_step_balance(const struct kick_params *p, int min_steps)
{
    assert_true(step_balance(p, min_steps) > 1e-4);
}

/* Lesson 4's hip-heavy walker (M = 1 kg, m = 0.1 kg) near its kicked gait. */
static void hip_heavy_walking(struct kick_params *p)
{
    kicked_hip_heavy(p, 0.5, KICK_LEGS_BOTH, 0.09, 0.6, 0.25);
    p->run = (struct kick_start){.phi1 = 0.0385, .dphi1 = -0.141, .phi2 = 0.0385,
                                 .dphi2 = 0.141, .steps = 6, .duration = 40.0,
                                 .start = KICK_START_INITIAL};
}

static void tight(struct kick_params *p)
{
    p->solver.rtol = 1e-11;
    p->solver.atol = 1e-11;
}

/* A spring stores energy and does no work (issue 31: one energy): with a
 * hip spring alone the walker's energy, kinetic + gravitational + the
 * spring's 1/2 k theta^2, is constant between strikes to what the
 * tolerance gives (1e-7 J over a step at 1e-11, as the balances above),
 * while the spring's own energy swings by more than 0.1 J within each step
 * (so kinetic + gravitational alone is not constant), and the drives'
 * work is zero, exactly, at every strike. */
static void energy_balance_with_a_hip_spring(void **state)
{
    (void)state;
    struct kick_params p;
    paper_biped(&p);
    tight(&p);
    p.hip.stiffness = 3.0;
    p.events.backward = KICK_BACKWARD_ALLOW;
    p.run.steps = 3;
    p.run.duration = 2.0;
    assert_true(step_balance(&p, 1) == 0.0);
    struct kick_trajectory tr;
    const struct kick_sim_options o = {.sample_dt = 1e-3, .record_samples = 1};
    assert_int_equal(kick_simulate(&p, &o, &tr), 0);
    assert_true(tr.n_strikes >= 1);
    double e_step = tr.samples[0].energy, u_lo = INFINITY, u_hi = -INFINITY, worst = 0.0;
    int step = 0;
    for (size_t i = 0; i < tr.n_samples; i++) {
        const struct kick_sample *smp = &tr.samples[i];
        if (smp->step != step) {
            step = smp->step;
            e_step = smp->energy; /* the strike's loss is the strike's */
        }
        const double th = smp->phi1 + smp->phi2, u = 0.5 * p.hip.stiffness * th * th;
        u_lo = fmin(u_lo, u);
        u_hi = fmax(u_hi, u);
        worst = fmax(worst, fabs(smp->energy - e_step));
        assert_true(smp->work == 0.0);
    }
    print_message("spring energy %.3g..%.3g J, energy constant to %.2g J\n", u_lo, u_hi, worst);
    assert_true(u_hi - u_lo > 0.1);
    assert_true(worst < 1e-7);
    for (size_t i = 0; i < tr.n_strikes; i++) {
        assert_true(tr.strikes[i].actuator_work == 0.0);
        assert_true(tr.strikes[i].work[KICK_DRIVE_HIP] == 0.0);
    }
    kick_trajectory_free(&tr);
}

static void energy_balance_with_a_hip_torque_pulse(void **state)
{
    (void)state;
    struct kick_params p;
    hip_heavy_walking(&p);
    tight(&p);
    p.hip.torque = 0.05;
    p.hip.delay = 0.2;
    p.hip.width = 0.4;
    check_step_balance(&p, 5);
}

static void energy_balance_with_a_pushoff_and_a_pulse(void **state)
{
    (void)state;
    struct kick_params p;
    hip_heavy_walking(&p);
    tight(&p);
    p.pushoff.impulse = 0.01; /* a larger push before the strike lifts this walker's
                                 leading foot: the run would end there (sim.c) */
    check_step_balance(&p, 5);
    p.pushoff.timing = KICK_PUSH_AFTER;
    check_step_balance(&p, 5);
}

/* The push after the strike, constant legs: the energy it adds is the
 * work P times the mean rate at which the hip recedes from the trailing
 * foot, exactly (no other force acts in the impulse); found from the
 * states, not from the work formula. */
static void pushoff_after_adds_exactly_its_work(void **state)
{
    (void)state;
    struct kick_params p;
    paper_biped(&p);
    struct kick_biped b;
    kick_biped_init(&b, &p.model);
    const struct kick_state pre = {.phi1 = -0.2, .phi2 = -0.2, .dphi1 = -1.3, .dphi2 = 0.4};
    const struct kick_leg_lengths L = {.l1 = 1, .l2 = 1};
    struct kick_impact_result r0, r1;
    kick_impact_apply(&b, 0.5, &pre, &L, &r0);
    const struct kick_impact_push push = {.before = 0.0, .after = 0.3};
    kick_impact_apply_push(&b, 0.5, &pre, &L, &push, &r1);
    assert_true(r1.push_work_after > 0.0);
    assert_near(r1.kinetic_post - r0.kinetic_post, r1.push_work_after, 1e-12);
    /* the hip's velocity changed only across the new stance leg */
    struct kick_points p0, p1;
    kick_biped_points(&r0.post, &L, &p0);
    kick_biped_points(&r1.post, &L, &p1);
    const double e1[2] = {sin(r0.post.phi1), cos(r0.post.phi1)};
    assert_near((p1.dhip[0] - p0.dhip[0]) * e1[0] + (p1.dhip[1] - p0.dhip[1]) * e1[1], 0.0,
                1e-12);
}

/* The strike's energy per mass adds up to the kinetic energy before and
 * after it, and the pin takes exactly the striking foot's rebound from
 * every mass (so eta = 1, the largest rebound, loses the most there). */
static void strike_energy_per_mass_adds_up(void **state)
{
    (void)state;
    struct kick_params p;
    paper_biped(&p);
    struct kick_biped b;
    kick_biped_init(&b, &p.model);
    const struct kick_state pre = {.phi1 = -0.2, .phi2 = -0.2, .dphi1 = -1.3, .dphi2 = 0.4};
    const struct kick_leg_lengths L = {.l1 = 1, .l2 = 1};
    double pin_loss[2];
    for (int k = 0; k < 2; k++) {
        struct kick_impact_result r;
        kick_impact_apply(&b, k ? 1.0 : 0.0, &pre, &L, &r);
        assert_near(r.ke_pre[0] + r.ke_pre[1] + r.ke_pre[2], r.kinetic_pre, 1e-12);
        assert_near(r.ke_post[0] + r.ke_post[1] + r.ke_post[2], r.kinetic_post, 1e-12);
        pin_loss[k] = r.ke_free[0] + r.ke_free[1] + r.ke_free[2] - r.kinetic_post;
        assert_true(pin_loss[k] >= -1e-12);
    }
    assert_true(pin_loss[1] > pin_loss[0]);
}

/* A foot that reaches the floor moving up (after a push-off, say) could
 * only be stopped by a floor that pulls: the normal impulse is negative,
 * and the simulator ends such a run (sim.c, heel_strike). */
static void a_rising_foot_needs_a_pulling_floor(void **state)
{
    (void)state;
    struct kick_params p;
    paper_biped(&p);
    struct kick_biped b;
    kick_biped_init(&b, &p.model);
    const struct kick_leg_lengths L = {.l1 = 1, .l2 = 1};
    struct kick_impact_result r;
    /* landing: the foot falls, the floor pushes */
    const struct kick_state down = {.phi1 = -0.2, .phi2 = -0.2, .dphi1 = -1.3, .dphi2 = 0.4};
    kick_impact_apply(&b, 0.0, &down, &L, &r);
    assert_true(r.impulse[1] > 0.0);
    /* the same place with the swing leg swinging back up: the foot rises */
    const struct kick_state up = {.phi1 = -0.2, .phi2 = -0.2, .dphi1 = -1.3, .dphi2 = -3.0};
    struct kick_points pt;
    kick_biped_points(&up, &L, &pt);
    assert_true(pt.dfoot[1] > 0.0);
    kick_impact_apply(&b, 0.0, &up, &L, &r);
    assert_true(r.impulse[1] < 0.0);
}

/* ---- feedback ----------------------------------------------------------
 * Garcia's walker on slope 0.016 is past its period doubling: the
 * period-one gait is unstable (an eigenvalue below -1). A hip torque
 * pulse set after each strike from the stance rate's error (target: the
 * open-loop gait, so the gait itself is the same) makes it stable; the
 * closed loop's largest eigenvalue from kick fixpoint is the decay rate
 * of a perturbed run, measured from the post-strike rates. */
static void feedback_stabilises_an_unstable_gait(void **state)
{
    (void)state;
    struct kick_params p;
    simplest_walker(&p);
    p.model.slope = 0.016;
    p.solver.rtol = p.solver.atol = 1e-10;
    p.run.phi1 = 0.241739;
    p.run.phi2 = 0.241739;
    p.run.dphi1 = -0.235746;
    p.run.dphi2 = 0.208725;
    struct kick_fixpoint open, closed;
    find_gait(&p, &open);
    assert_false(open.stable);
    struct kick_params q = p;
    q.feedback = (struct kick_feedback){.setting = KICK_FEEDBACK_HIP_TORQUE,
                                        .gain_dphi1 = 0.0, .target = {.fixpoint = 1},
                                        .min = -1, .max = 1};
    q.hip.delay = 0.0;
    q.hip.width = 1.0;
    q.feedback.gain_dphi1 = 5e-7; /* N m per rad/s: the torque scale is m g l = 1e-7 */
    find_gait(&q, &closed);
    print_message("open loop lambda_max %.6f, closed loop %.6f, alpha %.9f vs %.9f\n",
                  open.lambda_max, closed.lambda_max, open.alpha, closed.alpha);
    assert_near(closed.alpha, open.alpha, 1e-7);
    assert_true(closed.stable);

    /* a perturbed run decays at the rate of the largest eigenvalue */
    struct kick_params r = q;
    assert_int_equal(kick_feedback_resolve(&r, NULL, 0), 0);
    r.run.phi1 = closed.alpha;
    r.run.phi2 = closed.alpha;
    r.run.dphi1 = closed.dphi1 + 1e-4;
    r.run.dphi2 = closed.dphi2;
    r.run.steps = 20;
    struct kick_trajectory tr;
    const struct kick_sim_options o = {.record_samples = 0};
    assert_int_equal(kick_simulate(&r, &o, &tr), 0);
    assert_int_equal((int)tr.n_strikes, 20);
    /* the error's size over 10 strikes, late enough for the leading mode */
    double e[2];
    for (int k = 0; k < 2; k++) {
        const struct kick_strike *s = &tr.strikes[k ? 15 : 5];
        e[k] = hypot(hypot(s->post.phi1 - closed.alpha, s->post.dphi1 - closed.dphi1),
                     s->post.dphi2 - closed.dphi2);
    }
    const double rate = pow(e[1] / e[0], 1.0 / 10.0);
    print_message("measured decay per step %.5f\n", rate);
    assert_near(rate, closed.lambda_max, 0.03);
    kick_trajectory_free(&tr);
}

/* Each feedback setting has one owner among the drives (drive.h's owns),
 * and a strike sets exactly that drive's setting: base + gain_alpha alpha
 * for a post-strike alpha of 0.1 rad, clamped; the other settings keep
 * their lesson values. */
static void feedback_sets_its_setting_through_the_drive_that_owns_it(void **state)
{
    (void)state;
    assert_null(kick_drive_owner_of(KICK_FEEDBACK_NONE));
    const enum kick_feedback_setting settings[3] = {
        KICK_FEEDBACK_PUSHOFF_IMPULSE, KICK_FEEDBACK_AMPLITUDE, KICK_FEEDBACK_HIP_TORQUE};
    const char *owners[3] = {"pushoff", "pulse", "hip"};
    for (int k = 0; k < 3; k++) {
        struct kick_params p;
        kick_params_default(&p);
        p.actuation = (struct kick_actuation){.profile = KICK_PROFILE_PULSE, .amplitude = 0.05,
                                              .delay = 0.1, .width = 0.3, .legs = KICK_LEGS_BOTH};
        p.pushoff = (struct kick_pushoff){.impulse = 0.3, .timing = KICK_PUSH_BEFORE};
        p.hip.torque = 0.02;
        p.hip.width = 0.2;
        p.feedback = (struct kick_feedback){
            .setting = settings[k], .gain_alpha = 2.0, .min = -10.0, .max = 10.0,
            .target = {.fixpoint = 0, .value = {0.0, 0.0, 0.0}, .resolved = 1}};
        const struct kick_drive_type *owner = kick_drive_owner_of(settings[k]);
        assert_non_null(owner);
        assert_string_equal(owner->name, owners[k]);
        assert_int_equal(owner->owns, settings[k]);

        const struct kick_drive_settings ds = kick_params_drives(&p);
        struct kick_drives d;
        kick_drives_init(&d, &ds, 1.0);
        const struct kick_state post = {.phi1 = 0.1, .phi2 = -0.1, .dphi1 = -1.0, .dphi2 = 0.5};
        assert_int_equal(kick_drives_strike(&d, 0.0, 0, &post), 0);
        const double got[3] = {d.pushoff.impulse, d.pulse.amplitude, d.hip.torque};
        const double lesson[3] = {0.3, 0.05, 0.02};
        for (int j = 0; j < 3; j++)
            assert_near(got[j], j == k ? lesson[j] + 2.0 * 0.1 : lesson[j], 1e-15);
        assert_near(d.feedback.value, lesson[k] + 0.2, 1e-15);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(pushoff_point_mass_limit_identities),
        cmocka_unit_test(kuo_actuated_walker_matches_an_independent_integrator),
        cmocka_unit_test(energy_balance_with_a_hip_spring),
        cmocka_unit_test(energy_balance_with_a_hip_torque_pulse),
        cmocka_unit_test(energy_balance_with_a_pushoff_and_a_pulse),
        cmocka_unit_test(pushoff_after_adds_exactly_its_work),
        cmocka_unit_test(strike_energy_per_mass_adds_up),
        cmocka_unit_test(a_rising_foot_needs_a_pulling_floor),
        cmocka_unit_test(feedback_stabilises_an_unstable_gait),
        cmocka_unit_test(feedback_sets_its_setting_through_the_drive_that_owns_it),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
