/* test_fixpoint.c - the stride map, its fixed points and their stability. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdlib.h>
#include <string.h>

#include "common.h"

#include "analysis/eigen.h"
#include "analysis/fixpoint.h"
#include "analysis/start.h"
#include "analysis/stride.h"
#include "sim/sim.h"

/* The hip-heavy biped (M = 1 kg, m = 0.1 kg, eta = 0.5, level floor) with
 * both-leg bumps A = 0.09 m, 0.25 s long, 0.6 s after each strike: a
 * stable gait near alpha = 0.0385 rad, 1.21 s per step (found by walking
 * 60 steps from a coarse grid of kicks and starts, then Newton). */
static void hip_heavy_kicked(struct kick_params *p)
{
    paper_biped(p);
    p->model.hip_mass = 1.0;
    p->model.foot_mass = 0.1;
    p->impact.restitution = 0.5;
    p->actuation = (struct kick_actuation){KICK_PROFILE_PULSE, 0.09, 10.0, 0.0, 0.6, 0.25,
                                           KICK_LEGS_BOTH};
    p->run.phi1 = p->run.phi2 = 0.0385;
    p->run.dphi1 = -0.141;
    p->run.dphi2 = 0.141;
}

static double modulus(const struct kick_fixpoint *fp, int i)
{
    return hypot(fp->eig_re[i], fp->eig_im[i]);
}

/* Garcia et al.'s simplest walking model at slope 0.009: alpha = 0.20031,
 * post-impact stance rate -0.19983, stable. */
static void simplest_walker_gait(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_fixpoint fp;
    simplest_walker(&p);
    int rc = kick_fixpoint_find(&p, NULL, &fp);
    print_message("%s\n", fp.message);
    assert_int_equal(rc, 0);
    assert_true(fp.found);
    assert_int_equal(fp.n, 3); /* constant legs: phi1, dphi1, dphi2 */
    assert_near(fp.alpha, 0.20031, 1e-5);
    assert_near(fp.dphi1, -0.19983, 1e-5);
    assert_near(fp.phi2, fp.alpha, 0.0);
    assert_true(fp.residual <= fp.ftol);
    assert_true(fp.stable);
    assert_true(fp.lambda_max < 0.7);
    /* a complex pair, and m/M -> 0 makes the swing rate a function of the
     * rest: the third eigenvalue is zero */
    assert_true(fp.eig_im[0] > 0.0);
    assert_near(fp.eig_im[1], -fp.eig_im[0], 1e-12);
    assert_near(modulus(&fp, 2), 0.0, 1e-3);
    for (int i = 0; i < fp.n; i++)
        print_message("lambda %d = %.8f %+.8fi\n", i, fp.eig_re[i], fp.eig_im[i]);
    /* speed and cost of transport follow from the step */
    assert_near(fp.speed, fp.step_length / fp.period, 1e-12);
    assert_near(fp.cost_of_transport, 0.0, 0.0); /* passive: no actuator work */
    /* on the gait the strike takes what the slope gives: M g sin(gamma) x */
    assert_near(fp.impact_loss, 1.0 * 1.0 * sin(0.009) * fp.step_length, 1e-7);
}

/* A count of one is singular, in the search's message and in its print
 * (issue 31: "Newton stopped after 1 iterations"). */
static void one_iteration_is_one_iteration(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_fixpoint fp;
    simplest_walker(&p);
    /* its start is seven Newton steps from the gait */
    const struct kick_fixpoint_options one = {.max_iter = 1};
    assert_int_equal(kick_fixpoint_find(&p, &one, &fp), 1);
    print_message("%s\n", fp.message);
    assert_non_null(strstr(fp.message, " after 1 iteration"));
    assert_null(strstr(fp.message, " 1 iterations"));
    /* found: the print's counts */
    simplest_walker(&p);
    assert_int_equal(kick_fixpoint_find(&p, NULL, &fp), 0);
    fp.iterations = 1;
    fp.map_evals = 1;
    char buf[4096] = "";
    struct kick_stride_map m;
    char err[256];
    assert_int_equal(kick_stride_init(&m, &p, err, sizeof err), 0);
    FILE *f = fmemopen(buf, sizeof buf - 1, "w");
    assert_non_null(f);
    kick_fixpoint_print(f, &m, &fp);
    fclose(f);
    assert_non_null(strstr(buf, " after 1 Newton iteration, 1 one-step simulation\n"));
}

/* Raising the slope, the period-one gait loses stability near 0.015 with a
 * real eigenvalue leaving the unit circle through -1 (period doubling).
 * Continuation: each gait is the guess for the next slope. */
static void period_doubling_near_0015(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_stride_map m;
    struct kick_fixpoint fp;
    char err[256];
    double x[KICK_STRIDE_MAX_DIM] = {0.2, -0.2, 0.18};
    double below = 0.0, above = 0.0;
    simplest_walker(&p);
    for (int k = 0; k <= 13; k++) {
        const double gamma = 0.009 + 0.0005 * k; /* ... 0.0145, 0.0150, 0.0155 */
        p.model.slope = gamma;
        assert_int_equal(kick_stride_init(&m, &p, err, sizeof err), 0);
        assert_int_equal(kick_fixpoint_solve(&m, x, NULL, &fp), 0);
        memcpy(x, fp.x, sizeof x);
        /* the eigenvalue nearest -1 */
        int near = 0;
        for (int i = 1; i < fp.n; i++)
            if (hypot(fp.eig_re[i] + 1, fp.eig_im[i]) < hypot(fp.eig_re[near] + 1, fp.eig_im[near]))
                near = i;
        if (fabs(gamma - 0.0145) < 1e-9) {
            print_message("slope 0.0145: lambda = %.6f %+.6fi, max %.6f\n", fp.eig_re[near],
                          fp.eig_im[near], fp.lambda_max);
            assert_true(fp.stable);
            assert_near(fp.eig_im[near], 0.0, 0.0);
            assert_true(fp.eig_re[near] > -1.0 && fp.eig_re[near] < -0.5);
        }
        if (fabs(gamma - 0.0150) < 1e-9)
            below = fp.eig_re[near];
        if (fabs(gamma - 0.0155) < 1e-9) {
            print_message("slope 0.0155: lambda = %.6f %+.6fi, max %.6f\n", fp.eig_re[near],
                          fp.eig_im[near], fp.lambda_max);
            assert_false(fp.stable);
            assert_near(fp.eig_im[near], 0.0, 0.0);
            assert_true(fp.eig_re[near] < -1.0);
            assert_near(fp.lambda_max, -fp.eig_re[near], 1e-12); /* it is the one that leaves */
            above = fp.eig_re[near];
        }
    }
    /* where it crosses -1, by linear interpolation: Garcia et al. give 0.0151 */
    const double crossing = 0.0150 + 0.0005 * (-1.0 - below) / (above - below);
    print_message("eigenvalue through -1 at slope %.5f\n", crossing);
    assert_true(crossing > 0.0149 && crossing < 0.0153);
}

/* The QR fallback agrees with LAPACK (when the build has it) and with
 * matrices whose eigenvalues are known. */
static void eigenvalues_fallback(void **state)
{
    (void)state;
    double re[KICK_EIGEN_MAX_N], im[KICK_EIGEN_MAX_N];
    /* companion matrix of (x - 2)(x + 0.5)(x - 0.1)(x^2 + 0.25) */
    /* x^5 - 1.6x^4 - 0.6x^3 - 0.3x^2 - 0.2125x + 0.025 = 0 */
    const double c[25] = {1.6, 0.6, 0.3, 0.2125, -0.025,
                          1,   0,   0,   0,    0,
                          0,   1,   0,   0,    0,
                          0,   0,   1,   0,    0,
                          0,   0,   0,   1,    0};
    assert_int_equal(kick_eigenvalues_qr(5, c, re, im), 0);
    assert_near(re[0], 2.0, 1e-10);
    assert_near(im[0], 0.0, 1e-10);
    /* |0.5 i| = |-0.5|: the larger real part first, +i before -i */
    assert_near(re[1], 0.0, 1e-10);
    assert_near(im[1], 0.5, 1e-10);
    assert_near(im[2], -0.5, 1e-10);
    assert_near(re[3], -0.5, 1e-10);
    assert_near(im[3], 0.0, 1e-10);
    assert_near(re[4], 0.1, 1e-10);
    /* a rotation by 0.3 rad scaled by 0.9 */
    const double r[4] = {0.9 * cos(0.3), -0.9 * sin(0.3), 0.9 * sin(0.3), 0.9 * cos(0.3)};
    assert_int_equal(kick_eigenvalues_qr(2, r, re, im), 0);
    assert_near(hypot(re[0], im[0]), 0.9, 1e-12);
    assert_near(atan2(im[0], re[0]), 0.3, 1e-12);
    /* random matrices against LAPACK */
    if (kick_eigen_uses_lapacke()) {
        srand(4);
        for (int t = 0; t < 200; t++) {
            const int n = 1 + t % 7;
            double a[49], r1[7], i1[7], r2[7], i2[7];
            for (int k = 0; k < n * n; k++)
                a[k] = (double)rand() / RAND_MAX - 0.5;
            assert_int_equal(kick_eigenvalues(n, a, r1, i1), 0);
            assert_int_equal(kick_eigenvalues_qr(n, a, r2, i2), 0);
            for (int k = 0; k < n; k++)
                assert_near(hypot(r1[k], i1[k]), hypot(r2[k], i2[k]), 1e-9);
        }
    }
    assert_int_equal(kick_eigenvalues(0, c, re, im), -1);
}

/* A gait found with actuation, run for 100 steps from its fixed point,
 * repeats it to the solver's tolerance. */
static void actuated_gait_repeats(void **state)
{
    (void)state;
    struct kick_params p, q;
    struct kick_fixpoint fp;
    double prior[KICK_STRIDE_MAX_CARRY];
    int n_prior;
    char err[600];
    hip_heavy_kicked(&p);
    p.solver.rtol = p.solver.atol = 1e-10;
    q = p;
    struct kick_start_how st;
    const struct kick_start_options search = {.search = 1};
    assert_int_equal(kick_start_prepare(&q, &search, &st, err, sizeof err), 0);
    assert_int_equal(st.from, KICK_GAIT_FROM_RUN);
    fp = st.gait;
    n_prior = st.n_prior;
    memcpy(prior, st.prior, sizeof prior);
    print_message("%s\n", fp.message);
    print_message("alpha %.6f, dphi1 %.6f, dphi2 %.6f, T %.6f s, CoT %.3g, lambda %.5f %.5f\n",
                  fp.alpha, fp.dphi1, fp.dphi2, fp.period, fp.cost_of_transport,
                  modulus(&fp, 0), modulus(&fp, 1));
    assert_true(fp.stable);
    assert_true(fp.lambda_max > 0.9 && fp.lambda_max < 1.0);
    assert_true(fp.alpha > 0.02 && fp.alpha < 0.055); /* physics.md's range */
    assert_near(fp.period, 1.2, 0.05);
    /* level floor: the kicks put back what the strike takes */
    assert_near(fp.actuator_work, fp.impact_loss, 1e-8);
    assert_true(fp.cost_of_transport > 0.0);
    assert_int_equal(q.run.start, KICK_START_INITIAL);

    q.run.steps = 100;
    q.run.duration = 1000.0;
    const struct kick_sim_options o = {.record_samples = 0, .prior_strikes = prior,
                                       .n_prior_strikes = n_prior};
    struct kick_trajectory tr;
    assert_int_equal(kick_simulate(&q, &o, &tr), 0);
    assert_int_equal(tr.n_strikes, 100);
    double dev = 0.0, dt = 0.0, t_prev = 0.0;
    for (size_t i = 0; i < tr.n_strikes; i++) {
        const struct kick_strike *s = &tr.strikes[i];
        dev = fmax(dev, fabs(s->post.phi1 - fp.alpha));
        dev = fmax(dev, fabs(s->post.dphi1 - fp.dphi1));
        dev = fmax(dev, fabs(s->post.dphi2 - fp.dphi2));
        dt = fmax(dt, fabs(s->t - t_prev - fp.period));
        t_prev = s->t;
    }
    /* A run integrates each step a little differently from the map (it
     * restarts CVODE at the strike's time, not at 0), and those one-step
     * differences add up through |(I - P')^-1|, about 350 for this slow
     * gait: at rtol = atol = 1e-10 the run stays within 1e-8 of the gait
     * (at 1e-9, within a few 1e-6). */
    print_message("100 steps: state within %.2g, period within %.2g of the gait\n", dev, dt);
    assert_true(dev < 100 * p.solver.rtol);
    assert_true(dt < 100 * p.solver.rtol);
    kick_trajectory_free(&tr);
}

/* Two applications of the map are two steps of one run: for the sine (the
 * phase carried), for kicks within their step, and (when the simulator can
 * start with kicks pending) for kicks that run through the strike. */
static void map_composes_like_a_run(void **state)
{
    (void)state;
    struct kick_params cases[2];
    simplest_walker(&cases[0]); /* a small sine on both legs, one clock */
    cases[0].actuation = (struct kick_actuation){KICK_PROFILE_SINE, 0.01, 1.0, 0.3, 0.0, 0.2,
                                                 KICK_LEGS_BOTH};
    hip_heavy_kicked(&cases[1]);
    for (int c = 0; c < 2; c++) {
        struct kick_params p = cases[c];
        struct kick_stride_map m;
        char err[400];
        p.solver.rtol = p.solver.atol = 1e-11;
        assert_int_equal(kick_stride_init(&m, &p, err, sizeof err), 0);
        assert_int_equal(m.carry, c == 0 ? KICK_CARRY_PHASE : KICK_CARRY_NONE);
        double x[KICK_STRIDE_MAX_DIM];
        kick_stride_guess(&m, x);
        struct kick_stride s1, s2;
        assert_int_equal(kick_stride_apply(&m, x, &s1), 0);
        assert_int_equal(kick_stride_apply(&m, s1.x_next, &s2), 0);

        struct kick_params q;
        double prior[KICK_STRIDE_MAX_CARRY];
        int np;
        assert_int_equal(kick_stride_start(&m, x, &q, prior, &np, err, sizeof err), 0);
        q.run.steps = 2;
        q.run.duration = 100;
        const struct kick_sim_options o = {.record_samples = 0, .prior_strikes = prior,
                                           .n_prior_strikes = np};
        struct kick_trajectory tr;
        assert_int_equal(kick_simulate(&q, &o, &tr), 0);
        assert_int_equal(tr.n_strikes, 2);
        print_message("case %d (n = %d): x2 = %.10f %.10f %.10f, run %.10f %.10f %.10f\n", c,
                      m.n, s2.x_next[0], s2.x_next[1], s2.x_next[2], tr.strikes[1].post.phi1,
                      tr.strikes[1].post.dphi1, tr.strikes[1].post.dphi2);
        assert_near(s2.x_next[0], tr.strikes[1].post.phi1, 1e-8);
        assert_near(s2.x_next[1], tr.strikes[1].post.dphi1, 1e-8);
        assert_near(s2.x_next[2], tr.strikes[1].post.dphi2, 1e-8);
        assert_near(s1.period + s2.period, tr.strikes[1].t, 1e-8);
        if (m.carry == KICK_CARRY_PHASE)
            assert_near(kick_wrap_angle(s2.x_next[3] - (0.3 + 1.0 * tr.strikes[1].t)), 0.0,
                        1e-7);
        kick_trajectory_free(&tr);
    }
}

/* Kicks that run through the next strike (delay + width = 1.4 s, steps of
 * 1.2 s): the section state after strike 2 of a run, with the two step
 * durations before it, maps onto strikes 3 and 4 of the same run. */
static void map_carries_pending_kicks(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_stride_map m;
    char err[400];
    hip_heavy_kicked(&p);
    p.actuation.amplitude = 0.01;
    p.actuation.delay = 0.9;
    p.actuation.width = 0.5;
    p.solver.rtol = p.solver.atol = 1e-11;
    assert_int_equal(kick_stride_init(&m, &p, err, sizeof err), 0);
    assert_int_equal(m.carry, KICK_CARRY_DURATIONS);
    assert_true(m.n_durations >= 2);
    p.run.steps = 5;
    p.run.duration = 100;
    struct kick_trajectory tr;
    assert_int_equal(kick_simulate(&p, NULL, &tr), 0);
    assert_int_equal(tr.n_strikes, 5);
    const struct kick_strike *s = tr.strikes;
    double x[KICK_STRIDE_MAX_DIM] = {s[1].post.phi1, s[1].post.dphi1, s[1].post.dphi2};
    const double t_strikes[3] = {s[1].t, s[0].t, 0.0}; /* 2, 1 and the start */
    for (int k = 0; k < m.n_durations; k++)
        x[3 + k] = k < 2 ? t_strikes[k] - t_strikes[k + 1] : 10.0; /* long over */
    struct kick_stride s3, s4;
    assert_int_equal(kick_stride_apply(&m, x, &s3), 0);
    assert_near(s3.phi2, s[1].post.phi2, 1e-9);
    assert_int_equal(kick_stride_apply(&m, s3.x_next, &s4), 0);
    const struct kick_stride *got[2] = {&s3, &s4};
    for (int k = 0; k < 2; k++) {
        const struct kick_strike *w = &s[2 + k];
        print_message("strike %d: map %.10f %.10f %.10f, run %.10f %.10f %.10f\n", 3 + k,
                      got[k]->x_next[0], got[k]->x_next[1], got[k]->x_next[2], w->post.phi1,
                      w->post.dphi1, w->post.dphi2);
        assert_near(got[k]->x_next[0], w->post.phi1, 1e-8);
        assert_near(got[k]->x_next[1], w->post.dphi1, 1e-8);
        assert_near(got[k]->x_next[2], w->post.dphi2, 1e-8);
        assert_near(got[k]->period, w->t - s[1 + k].t, 1e-8);
        assert_near(got[k]->actuator_work, w->actuator_work, 1e-8);
    }
    assert_near(s4.x_next[4], s3.period, 0.0); /* the durations shift on */
    kick_trajectory_free(&tr);
}

/* start = fixpoint puts a run on the gait; a run with no gait says so with
 * the residual it reached. */
static void start_on_the_gait(void **state)
{
    (void)state;
    struct kick_params p;
    char err[600];
    struct kick_start_how st;
    const struct kick_start_options search = {.search = 1};
    simplest_walker(&p);
    p.run.start = KICK_START_FIXPOINT;
    assert_int_equal(kick_start_prepare(&p, &search, &st, err, sizeof err), 0);
    assert_int_equal(st.from, KICK_GAIT_FROM_RUN);
    assert_int_equal(p.run.start, KICK_START_INITIAL);
    assert_near(p.run.phi1, 0.20031, 1e-5);
    assert_near(p.run.phi2, p.run.phi1, 0.0);
    struct kick_trajectory tr;
    assert_int_equal(kick_simulate(&p, NULL, &tr), 0);
    assert_int_equal(tr.n_strikes, 20);
    for (size_t i = 0; i < tr.n_strikes; i++)
        assert_near(tr.strikes[i].post.phi1, p.run.phi1, 1e-7);
    kick_trajectory_free(&tr);

    struct kick_fixpoint fp;
    paper_biped(&p);
    assert_int_equal(kick_fixpoint_find(&p, NULL, &fp), 1);
    print_message("%s\n", fp.message);
    assert_false(fp.found);
    assert_non_null(strstr(fp.message, "no gait found"));
    assert_non_null(strstr(fp.message, "residual"));
    assert_true(isfinite(fp.residual) && fp.residual > fp.ftol);
    assert_int_equal(kick_start_prepare(&p, &search, &st, err, sizeof err), 1);
    assert_int_equal(st.from, KICK_GAIT_NONE);
    assert_non_null(strstr(st.why, "no gait found"));
}

/* Lesson 5's walker where no gait is (cells of its delay/amplitude sweep):
 * the search stops on the edge between stepping and falling, or when its
 * residual stops shrinking, instead of spending KINSOL's line search and
 * 40 iterations there (the steps it simulates without those rules are in
 * `before`; the limits sit between). Where a gait is, after a long stall, it is still
 * found. */
static void hopeless_searches_stop_early(void **state)
{
    (void)state;
    struct kick_params p;
    struct kick_fixpoint fp;
    static const struct {
        double delay, amplitude;
        const char *why;
        long most, before;
    } none[] = {
        {0.05, 0.02, "on the edge between states that take a step and states that fall", 60, 78},
        {0.0, 0.04, "on the edge between states that take a step and states that fall", 60, 83},
        {1.0, 0.11, "the residual no longer shrinking", 330, 365},
    };
    for (size_t k = 0; k < sizeof none / sizeof none[0]; k++) {
        hip_heavy_kicked(&p);
        /* the cells and their step counts are adams' (with dopri, the
         * default, the third stops first on KINSOL's failed line search,
         * after 258 steps, and so checks no rule of ours) */
        p.solver.method = KICK_METHOD_ADAMS;
        p.actuation.delay = none[k].delay;
        p.actuation.amplitude = none[k].amplitude;
        assert_int_equal(kick_fixpoint_find(&p, NULL, &fp), 1);
        print_message("delay %g, A %g: %ld steps (%ld before): %s\n", none[k].delay,
                      none[k].amplitude, fp.map_evals, none[k].before, fp.message);
        assert_false(fp.found);
        assert_non_null(strstr(fp.message, none[k].why));
        assert_true(fp.map_evals <= none[k].most);
    }
    /* delay 0.95 s, A = 0.03 m: 90 steps without the residual halving (the
     * longest stall of a gait that lesson 5's sweeps find), then found (five
     * unknowns: the state and the two strikes before it) */
    hip_heavy_kicked(&p);
    p.actuation.delay = 0.95;
    p.actuation.amplitude = 0.03;
    assert_int_equal(kick_fixpoint_find(&p, NULL, &fp), 0);
    print_message("delay 0.95, A 0.03: %ld steps: %s\n", fp.map_evals, fp.message);
    assert_true(fp.found);
    assert_int_equal(fp.n, 5);
    assert_true(fp.stable);
    assert_near(fp.lambda_max, 0.837054, 1e-5);
    assert_true(fp.map_evals > 100);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(simplest_walker_gait),
        cmocka_unit_test(one_iteration_is_one_iteration),
        cmocka_unit_test(hopeless_searches_stop_early),
        cmocka_unit_test(period_doubling_near_0015),
        cmocka_unit_test(eigenvalues_fallback),
        cmocka_unit_test(actuated_gait_repeats),
        cmocka_unit_test(map_composes_like_a_run),
        cmocka_unit_test(map_carries_pending_kicks),
        cmocka_unit_test(start_on_the_gait),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
