/* small_vector.c - the busiest N_Vector operations for the simulator's
 * state of four or five numbers; see small_vector.h.
 *
 * Each computes what SUNDIALS' serial vector computes, case for case and
 * in the same order, so the results are the same to the last bit (every
 * lesson's CSVs byte-identical, checked when this was written). What they
 * leave out is the cost of being general: the serial operations are built
 * for vectors of any length, and on five numbers their loop set-up
 * (alignment and overlap checks for the vectorised body, then the scalar
 * rest) costs several times the arithmetic: 134 instructions a call for
 * N_VLinearSum on lesson 5's sweep, measured with callgrind. */
#include "sim/small_vector.h"

#include <math.h>

#define DATA(v) NV_DATA_S(v)
#define LENGTH(v) NV_LENGTH_S(v)

/* dst += a src, as SUNDIALS' axpy: adding or subtracting when a is 1 or -1 */
static void axpy(sunindextype n, sunrealtype a, const sunrealtype *src, sunrealtype *dst)
{
    if (a == 1.0)
        for (sunindextype i = 0; i < n; i++)
            dst[i] += src[i];
    else if (a == -1.0)
        for (sunindextype i = 0; i < n; i++)
            dst[i] -= src[i];
    else
        for (sunindextype i = 0; i < n; i++)
            dst[i] += a * src[i];
}

/* z = a x + b y, with the serial vector's special cases: each of them
 * rounds differently from the general formula (c (x + y) is not c x + c y),
 * so each is kept. */
static void linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z)
{
    const sunindextype n = LENGTH(x);
    const sunrealtype *xd = DATA(x), *yd = DATA(y);
    sunrealtype *zd = DATA(z);

    if (b == 1.0 && z == y) { /* y += a x */
        axpy(n, a, xd, zd);
        return;
    }
    if (a == 1.0 && z == x) { /* x += b y */
        axpy(n, b, yd, zd);
        return;
    }
    if (a == 1.0 && b == 1.0) {
        for (sunindextype i = 0; i < n; i++)
            zd[i] = xd[i] + yd[i];
        return;
    }
    if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
        const sunrealtype *plus = a == 1.0 ? xd : yd, *minus = a == 1.0 ? yd : xd;
        for (sunindextype i = 0; i < n; i++)
            zd[i] = plus[i] - minus[i];
        return;
    }
    if (a == 1.0 || b == 1.0) { /* c v1 + v2, v2 the one with coefficient 1 */
        const sunrealtype c = a == 1.0 ? b : a;
        const sunrealtype *v1 = a == 1.0 ? yd : xd, *v2 = a == 1.0 ? xd : yd;
        for (sunindextype i = 0; i < n; i++)
            zd[i] = (c * v1[i]) + v2[i];
        return;
    }
    if (a == -1.0 || b == -1.0) { /* c v1 - v2, v2 the one with coefficient -1 */
        const sunrealtype c = a == -1.0 ? b : a;
        const sunrealtype *v1 = a == -1.0 ? yd : xd, *v2 = a == -1.0 ? xd : yd;
        for (sunindextype i = 0; i < n; i++)
            zd[i] = (c * v1[i]) - v2[i];
        return;
    }
    if (a == b) {
        for (sunindextype i = 0; i < n; i++)
            zd[i] = a * (xd[i] + yd[i]);
        return;
    }
    if (a == -b) {
        for (sunindextype i = 0; i < n; i++)
            zd[i] = a * (xd[i] - yd[i]);
        return;
    }
    for (sunindextype i = 0; i < n; i++)
        zd[i] = (a * xd[i]) + (b * yd[i]);
}

/* sqrt(sum (x_i w_i)^2 / n), summed in order, n the components with a
 * weight: a component of weight 0 is not in the error test (small_vector.h),
 * so a state with such components has the norm of the state without them,
 * to the bit (their terms add 0). All weighted: the serial vector's norm. */
static sunrealtype wrms_norm(N_Vector x, N_Vector w)
{
    const sunindextype n = LENGTH(x);
    const sunrealtype *xd = DATA(x), *wd = DATA(w);
    sunrealtype sum = 0.0;
    sunindextype tested = 0;
    for (sunindextype i = 0; i < n; i++) {
        const sunrealtype p = xd[i] * wd[i];
        sum += p * p;
        tested += wd[i] != 0.0;
    }
    sum /= (sunrealtype)(tested > 0 ? tested : n);
    return sum <= 0.0 ? 0.0 : sqrt(sum);
}

/* Z[k] = a[k] x + Y[k] (in place when Y is Z) */
static int scale_add_multi(int nvec, sunrealtype *a, N_Vector x, N_Vector *Y, N_Vector *Z)
{
    if (nvec == 1) {
        linear_sum(a[0], x, 1.0, Y[0], Z[0]);
        return 0;
    }
    const sunindextype n = LENGTH(x);
    const sunrealtype *xd = DATA(x);
    for (int k = 0; k < nvec; k++) {
        const sunrealtype *yd = DATA(Y[k]);
        sunrealtype *zd = DATA(Z[k]);
        if (Y == Z)
            for (sunindextype i = 0; i < n; i++)
                zd[i] += a[k] * xd[i];
        else
            for (sunindextype i = 0; i < n; i++)
                zd[i] = a[k] * xd[i] + yd[i];
    }
    return 0;
}

/* Combinations of at most this many vectors are summed here; more (no
 * method of kick's has that many stages) go to SUNDIALS' own. */
#define COMBINATION_MAX 16

/* z = sum c[i] X[i], as SUNDIALS' serial vector: a scaling for one vector,
 * the linear sum for two, else c[0] X[0] then each c[i] X[i] added in turn.
 * Each element is summed in a register in that order, so the roundings are
 * the serial vector's. (The serial vector skips the scaling when X[0] is z
 * and c[0] is 1, and scales z in place when X[0] is z: the same numbers as
 * c[0] X[0], since 1 x = x and x c = c x exactly.) When z is one of X[1..] that one
 * must be read back half summed, as the serial vector does, so that case
 * is left to it. ARKODE forms every stage and the solution with this: a
 * quarter of an explicit step's time in SUNDIALS' general loops. */
static int linear_combination(int nvec, sunrealtype *c, N_Vector *X, N_Vector z)
{
    if (nvec < 1)
        return -1;
    if (nvec == 1) {
        N_VScale_Serial(c[0], X[0], z);
        return 0;
    }
    if (nvec == 2) {
        linear_sum(c[0], X[0], c[1], X[1], z);
        return 0;
    }
    if (nvec > COMBINATION_MAX)
        return N_VLinearCombination_Serial(nvec, c, X, z);
    const sunrealtype *xd[COMBINATION_MAX];
    for (int i = 1; i < nvec; i++) {
        if (X[i] == z)
            return N_VLinearCombination_Serial(nvec, c, X, z);
        xd[i] = DATA(X[i]);
    }
    const sunindextype n = LENGTH(z);
    sunrealtype *zd = DATA(z);
    const sunrealtype *x0 = DATA(X[0]), c0 = c[0];
    for (sunindextype j = 0; j < n; j++) {
        sunrealtype sum = c0 * x0[j];
        for (int i = 1; i < nvec; i++)
            sum += c[i] * xd[i][j];
        zd[j] = sum;
    }
    return 0;
}

int kick_small_vector_weights(N_Vector y, N_Vector w, double rtol, double atol, long tested)
{
    const sunindextype n = LENGTH(y);
    const sunrealtype *yd = DATA(y);
    sunrealtype *wd = DATA(w);
    for (sunindextype i = 0; i < n; i++) {
        if (i >= tested) {
            wd[i] = 0.0;
            continue;
        }
        const sunrealtype d = fabs(yd[i]) * rtol + atol;
        if (d <= 0.0) /* refused, as theirs (W is not used then) */
            return -1;
        wd[i] = 1.0 / d;
    }
    return 0;
}

int kick_small_vector_ops(N_Vector v)
{
    if (!v || !v->ops || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
        return -1;
    v->ops->nvlinearsum = linear_sum;
    v->ops->nvwrmsnorm = wrms_norm;
    if (v->ops->nvscaleaddmulti) /* only where fused operations are on */
        v->ops->nvscaleaddmulti = scale_add_multi;
    if (v->ops->nvlinearcombination)
        v->ops->nvlinearcombination = linear_combination;
    return 0;
}
