/* test_small_vector.c - the simulator's own vector operations
 * (sim/small_vector.h) give SUNDIALS' serial results to the last bit: every
 * special case of the linear sum (each rounds differently from a x + b y),
 * with the result in place of either operand or apart, the WRMS norm and
 * the scale-add-multi, the linear combination and the error weights, on
 * lengths 1 to 7 and values whose products round. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "sim/integrator.h"
#include "sim/small_vector.h"

static SUNContext ctx;
static uint64_t seed = 88172645463325252ull;

/* xorshift: values of every magnitude from 1e-3 to 1e3, both signs */
static double random_value(void)
{
    seed ^= seed << 13;
    seed ^= seed >> 7;
    seed ^= seed << 17;
    const double u = (double)(seed >> 11) / 9007199254740992.0; /* [0, 1) */
    const double v = exp((u * 2.0 - 1.0) * log(1e3)) * (1.0 + u / 7.0);
    return (seed & 1) ? v : -v;
}

static void fill(N_Vector v)
{
    for (sunindextype i = 0; i < NV_LENGTH_S(v); i++)
        NV_DATA_S(v)[i] = random_value();
}

static void copy(N_Vector to, N_Vector from)
{
    memcpy(NV_DATA_S(to), NV_DATA_S(from), (size_t)NV_LENGTH_S(from) * sizeof(sunrealtype));
}

static void assert_same_bits(N_Vector a, N_Vector b, const char *what, double ca, double cb)
{
    if (memcmp(NV_DATA_S(a), NV_DATA_S(b), (size_t)NV_LENGTH_S(a) * sizeof(sunrealtype)))
        fail_msg("%s differs from SUNDIALS' at a = %g, b = %g, length %ld", what, ca, cb,
                 (long)NV_LENGTH_S(a));
}

/* Each (a, b) that picks a branch of N_VLinearSum_Serial, and where the
 * result goes: apart (z), onto x, onto y, and x and y the same vector. */
static void linear_sum_matches_every_case(void **state)
{
    (void)state;
    static const double coef[] = {1.0, -1.0, 0.0, 2.5, -2.5, 0.1, -0.37, 3.0};
    const size_t nc = sizeof coef / sizeof coef[0];
    int compared = 0;
    for (sunindextype n = 1; n <= 7; n++) {
        N_Vector x = N_VNew_Serial(n, ctx), y = N_VNew_Serial(n, ctx), z = N_VNew_Serial(n, ctx);
        N_Vector x2 = N_VNew_Serial(n, ctx), y2 = N_VNew_Serial(n, ctx), z2 = N_VNew_Serial(n, ctx);
        assert_int_equal(kick_small_vector_ops(x2), 0);
        void (*ours)(sunrealtype, N_Vector, sunrealtype, N_Vector, N_Vector) = x2->ops->nvlinearsum;
        assert_ptr_not_equal(ours, N_VLinearSum_Serial);
        for (size_t i = 0; i < nc; i++)
            for (size_t j = 0; j < nc; j++)
                for (int where = 0; where < 4; where++)
                    for (int rep = 0; rep < 4; rep++) {
                        const double a = coef[i], b = coef[j];
                        fill(x);
                        fill(y);
                        fill(z);
                        copy(x2, x);
                        copy(y2, y);
                        copy(z2, z);
                        N_Vector out = where == 1 ? x : where == 2 ? y : z;
                        N_Vector out2 = where == 1 ? x2 : where == 2 ? y2 : z2;
                        N_Vector second = where == 3 ? x : y, second2 = where == 3 ? x2 : y2;
                        N_VLinearSum_Serial(a, x, b, second, out);
                        ours(a, x2, b, second2, out2);
                        assert_same_bits(out, out2, "the linear sum", a, b);
                        compared++;
                    }
        N_VDestroy(x);
        N_VDestroy(y);
        N_VDestroy(z);
        N_VDestroy(x2);
        N_VDestroy(y2);
        N_VDestroy(z2);
    }
    assert_int_equal(compared, 7 * 8 * 8 * 4 * 4);
}

static void wrms_norm_matches(void **state)
{
    (void)state;
    for (sunindextype n = 1; n <= 7; n++) {
        N_Vector x = N_VNew_Serial(n, ctx), w = N_VNew_Serial(n, ctx);
        assert_int_equal(kick_small_vector_ops(x), 0);
        for (int rep = 0; rep < 200; rep++) {
            fill(x);
            fill(w);
            const double theirs = N_VWrmsNorm_Serial(x, w), ours = x->ops->nvwrmsnorm(x, w);
            if (memcmp(&theirs, &ours, sizeof ours))
                fail_msg("WRMS norm %.17g against SUNDIALS' %.17g (length %ld)", ours, theirs,
                         (long)n);
        }
        N_VConst(0.0, x); /* the zero vector: sqrt is not asked for a zero */
        assert_true(x->ops->nvwrmsnorm(x, w) == 0.0);
        N_VDestroy(x);
        N_VDestroy(w);
    }
}

/* Z[k] = a[k] x + Y[k], into separate vectors and in place, for one vector
 * (a linear sum) and for three. */
static void scale_add_multi_matches(void **state)
{
    (void)state;
    const sunindextype n = 5;
    N_Vector x = N_VNew_Serial(n, ctx);
    assert_int_equal(N_VEnableFusedOps_Serial(x, SUNTRUE), 0);
    assert_int_equal(kick_small_vector_ops(x), 0);
    assert_ptr_not_equal(x->ops->nvscaleaddmulti, N_VScaleAddMulti_Serial);
    N_Vector Y[3], Z[3], Y2[3], Z2[3];
    for (int k = 0; k < 3; k++) {
        Y[k] = N_VNew_Serial(n, ctx);
        Z[k] = N_VNew_Serial(n, ctx);
        Y2[k] = N_VNew_Serial(n, ctx);
        Z2[k] = N_VNew_Serial(n, ctx);
    }
    for (int nvec = 1; nvec <= 3; nvec += 2)
        for (int in_place = 0; in_place < 2; in_place++)
            for (int rep = 0; rep < 50; rep++) {
                sunrealtype a[3] = {random_value(), rep % 2 ? 1.0 : random_value(), -1.0};
                fill(x);
                for (int k = 0; k < 3; k++) {
                    fill(Y[k]);
                    copy(Y2[k], Y[k]);
                }
                assert_int_equal(N_VScaleAddMulti_Serial(nvec, a, x, Y, in_place ? Y : Z), 0);
                assert_int_equal(x->ops->nvscaleaddmulti(nvec, a, x, Y2, in_place ? Y2 : Z2), 0);
                for (int k = 0; k < nvec; k++)
                    assert_same_bits(in_place ? Y[k] : Z[k], in_place ? Y2[k] : Z2[k],
                                     "the scale-add-multi", a[k], (double)nvec);
            }
    for (int k = 0; k < 3; k++) {
        N_VDestroy(Y[k]);
        N_VDestroy(Z[k]);
        N_VDestroy(Y2[k]);
        N_VDestroy(Z2[k]);
    }
    N_VDestroy(x);
}

/* z = sum c[k] X[k] for 1 to 9 vectors: into z apart, onto X[0] (with c[0]
 * one, which adds to it, and not, which scales it first), and onto X[2]
 * (read back half summed); coefficients one, minus one, zero or any. */
static void linear_combination_matches(void **state)
{
    (void)state;
    enum { MAXV = 9 };
    int compared = 0;
    for (sunindextype n = 1; n <= 7; n++) {
        N_Vector X[MAXV + 1], X2[MAXV + 1];
        for (int k = 0; k <= MAXV; k++) {
            X[k] = N_VNew_Serial(n, ctx);
            X2[k] = N_VNew_Serial(n, ctx);
        }
        assert_int_equal(N_VEnableFusedOps_Serial(X2[0], SUNTRUE), 0);
        assert_int_equal(kick_small_vector_ops(X2[0]), 0);
        int (*ours)(int, sunrealtype *, N_Vector *, N_Vector) = X2[0]->ops->nvlinearcombination;
        assert_ptr_not_equal(ours, N_VLinearCombination_Serial);
        for (int nvec = 1; nvec <= MAXV; nvec++)
            for (int where = 0; where < 4; where++)
                for (int rep = 0; rep < 12; rep++) {
                    if (where == 3 && nvec < 3)
                        continue;
                    sunrealtype c[MAXV];
                    for (int k = 0; k < nvec; k++) {
                        const int pick = (rep + 3 * k) % 6;
                        c[k] = pick == 0 ? 1.0 : pick == 1 ? -1.0 : pick == 2 ? 0.0
                                                                           : random_value();
                    }
                    if (where == 1)
                        c[0] = 1.0;
                    if (where == 2 && c[0] == 1.0)
                        c[0] = 0.75;
                    for (int k = 0; k <= MAXV; k++) {
                        fill(X[k]);
                        copy(X2[k], X[k]);
                    }
                    /* the result: a vector apart, X[0] or X[2] */
                    const int out = where == 0 ? MAXV : where == 3 ? 2 : 0;
                    assert_int_equal(N_VLinearCombination_Serial(nvec, c, X, X[out]), 0);
                    assert_int_equal(ours(nvec, c, X2, X2[out]), 0);
                    assert_same_bits(X[out], X2[out], "the linear combination", c[0],
                                     (double)nvec);
                    compared++;
                }
        assert_int_equal(ours(0, NULL, X2, X2[0]), -1);
        for (int k = 0; k <= MAXV; k++) {
            N_VDestroy(X[k]);
            N_VDestroy(X2[k]);
        }
    }
    assert_int_equal(compared, 7 * (MAXV * 3 + (MAXV - 2)) * 12);
}

/* The error weights against CVODE's and ARKODE's way to them: |y|, scaled
 * by rtol, plus atol, inverted; and a zero denominator refused. */
static void weights_match(void **state)
{
    (void)state;
    static const double tol[][2] = {{1e-9, 1e-9}, {1e-10, 1e-10}, {1e-6, 1e-8}, {3e-4, 0.0}};
    for (sunindextype n = 1; n <= 7; n++) {
        N_Vector y = N_VNew_Serial(n, ctx), w = N_VNew_Serial(n, ctx);
        N_Vector t = N_VNew_Serial(n, ctx), w2 = N_VNew_Serial(n, ctx);
        for (size_t k = 0; k < sizeof tol / sizeof tol[0]; k++)
            for (int rep = 0; rep < 50; rep++) {
                const double rtol = tol[k][0], atol = tol[k][1];
                fill(y);
                N_VAbs_Serial(y, t);
                N_VScale_Serial(rtol, t, t);
                N_VAddConst_Serial(t, atol, t);
                N_VInv_Serial(t, w);
                assert_int_equal(kick_small_vector_weights(y, w2, rtol, atol, n), 0);
                assert_same_bits(w, w2, "the error weights", rtol, atol);
            }
        N_VConst(0.0, y);
        assert_int_equal(kick_small_vector_weights(y, w2, 1e-9, 0.0, n), -1);
        assert_int_equal(kick_small_vector_weights(y, w2, 1e-9, 1e-9, n), 0);
        assert_true(NV_DATA_S(w2)[n - 1] == 1.0 / 1e-9);
        N_VDestroy(y);
        N_VDestroy(w);
        N_VDestroy(t);
        N_VDestroy(w2);
    }
}

/* Components past TESTED get weight 0, and the norm of a vector with
 * them is the norm of the vector without them, to the bit. */
static void untested_components_weigh_nothing(void **state)
{
    (void)state;
    for (sunindextype n = 1; n <= 5; n++)
        for (sunindextype extra = 1; extra <= 3; extra++) {
            N_Vector y = N_VNew_Serial(n, ctx), w = N_VNew_Serial(n, ctx);
            N_Vector Y = N_VNew_Serial(n + extra, ctx), W = N_VNew_Serial(n + extra, ctx);
            assert_int_equal(kick_small_vector_ops(y), 0);
            assert_int_equal(kick_small_vector_ops(Y), 0);
            for (int rep = 0; rep < 50; rep++) {
                fill(Y);
                memcpy(NV_DATA_S(y), NV_DATA_S(Y), (size_t)n * sizeof(sunrealtype));
                assert_int_equal(kick_small_vector_weights(y, w, 1e-9, 1e-10, n), 0);
                assert_int_equal(kick_small_vector_weights(Y, W, 1e-9, 1e-10, n), 0);
                for (sunindextype i = 0; i < n + extra; i++)
                    assert_true(i < n ? NV_DATA_S(W)[i] == NV_DATA_S(w)[i]
                                      : NV_DATA_S(W)[i] == 0.0);
                const sunrealtype a = N_VWrmsNorm(y, w), b = N_VWrmsNorm(Y, W);
                if (memcmp(&a, &b, sizeof a))
                    fail_msg("norm %.17g with %ld untested components, %.17g without",
                             (double)b, (long)extra, (double)a);
            }
            N_VDestroy(y);
            N_VDestroy(w);
            N_VDestroy(Y);
            N_VDestroy(W);
        }
}

/* A small nonlinear system of five numbers (two coupled pendulums and an
 * accumulated power, like the walker's state), for the integrators, and
 * (extra) two untested ones: a copy of the power and another integral. */
struct toy {
    double rtol, atol;
    int extra;
};

static int toy_rhs(sunrealtype t, N_Vector yv, N_Vector dv, void *user)
{
    (void)t;
    const sunrealtype *y = NV_DATA_S(yv);
    sunrealtype *d = NV_DATA_S(dv);
    d[0] = y[2];
    d[1] = y[3];
    d[2] = -sin(y[0]) + 0.3 * sin(y[1] - y[0]);
    d[3] = -2.0 * sin(y[1]) - 0.3 * sin(y[1] - y[0]);
    d[4] = y[2] * y[2] + 0.5 * y[3] * y[3];
    if (((const struct toy *)user)->extra) {
        d[5] = y[2] * y[2] + 0.5 * y[3] * y[3];
        d[6] = y[2] * y[3];
    }
    return 0;
}

static int toy_weights(N_Vector y, N_Vector w, void *user)
{
    const struct toy *tp = user;
    return kick_small_vector_weights(y, w, tp->rtol, tp->atol, 5);
}

/* Integrates the toy system to t = 20 with METHOD, with kick's weight
 * function or (WEIGHTS 0) the integrator's scalar tolerances; the state at
 * the end into Y_END and the steps taken. */
static long toy_run_n(enum kick_method method, int weights, int extra, sunrealtype *y_end)
{
    struct toy tp = {1e-9, 1e-10, extra};
    const int n = extra ? 7 : 5;
    N_Vector y = N_VNew_Serial(n, ctx);
    static const sunrealtype y0[7] = {0.9, -0.4, 0.0, 1.1, 0.0, 0.0, 0.0};
    memcpy(NV_DATA_S(y), y0, (size_t)n * sizeof *y0);
    const struct kick_integrator_problem pb = {
        .f = toy_rhs,
        .rtol = tp.rtol,
        .atol = tp.atol,
        .max_steps = 100000,
        .first_step = 1e-6,
        .user = &tp,
        .weights = weights ? toy_weights : NULL,
    };
    struct kick_integrator it;
    assert_int_equal(kick_integrator_create(&it, method, ctx, y, &pb), 0);
    double t = 0.0;
    assert_int_equal(kick_integrator_step(&it, 20.0, y, &t, 0), KICK_INTEGRATE_REACHED);
    long steps, rhs, roots;
    kick_integrator_stats(&it, &steps, &rhs, &roots);
    memcpy(y_end, NV_DATA_S(y), (size_t)n * sizeof *y_end);
    kick_integrator_free(&it);
    N_VDestroy(y);
    return steps;
}

static long toy_run(enum kick_method method, int weights, sunrealtype y_end[5])
{
    return toy_run_n(method, weights, 0, y_end);
}

/* The integrators with kick's weight function take the steps their own
 * scalar tolerances take, to the last bit of the state, with both methods
 * (a weight of other tolerances, or of |y| unscaled, takes other steps). */
static void integrators_step_alike_with_kick_weights(void **state)
{
    (void)state;
    for (int m = 0; m < 2; m++) {
        sunrealtype a[5], b[5];
        const long sa = toy_run((enum kick_method)m, 0, a);
        const long sb = toy_run((enum kick_method)m, 1, b);
        print_message("method %d: %ld steps either way\n", m, sa);
        assert_true(sa > 100);
        assert_int_equal(sa, sb);
        if (memcmp(a, b, sizeof a))
            fail_msg("method %d: the state after t = 20 differs with kick's weights", m);
    }
}

/* Two more components of weight 0 change no step of either integrator: the
 * five numbers after t = 20 are the same to the bit, and the copy of the
 * power integrates to the same bits as the power (the simulator's per-drive
 * works against its total, sim.c). */
static void untested_components_change_no_step(void **state)
{
    (void)state;
    for (int m = 0; m < 2; m++) {
        sunrealtype a[5], b[7];
        const long sa = toy_run_n((enum kick_method)m, 1, 0, a);
        const long sb = toy_run_n((enum kick_method)m, 1, 1, b);
        assert_int_equal(sa, sb);
        if (memcmp(a, b, sizeof a))
            fail_msg("method %d: the state after t = 20 differs with untested components", m);
        assert_memory_equal(&b[5], &b[4], sizeof b[4]);
        assert_true(b[6] != 0.0);
    }
}

static int setup(void **state)
{
    (void)state;
    return SUNContext_Create(NULL, &ctx);
}

static int teardown(void **state)
{
    (void)state;
    return SUNContext_Free(&ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(linear_sum_matches_every_case),
        cmocka_unit_test(wrms_norm_matches),
        cmocka_unit_test(scale_add_multi_matches),
        cmocka_unit_test(linear_combination_matches),
        cmocka_unit_test(weights_match),
        cmocka_unit_test(integrators_step_alike_with_kick_weights),
        cmocka_unit_test(untested_components_weigh_nothing),
        cmocka_unit_test(untested_components_change_no_step),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
