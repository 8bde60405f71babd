/* bench_sim.c - heel strikes simulated per second, one core.
 *
 * Prints, for the paper's biped (the Figure 3 start, one step and a fall,
 * repeated) and for the simplest walking model (a long passive walk down
 * the slope), heel strikes per second at rtol = atol = 1e-9 and the
 * solver's work per strike. The aim (issue 2) is >= 5,000 strikes/s. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <math.h>

#include "common.h"
#include "kick_config.h"
#include "lesson/lesson.h"
#include "sim/sim.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* What a benchmark measures: strikes per second, and the solver's work. */
struct rate {
    double per_s, sim_time;
    long strikes, steps, rhs, roots;
};

static struct rate measure(const struct kick_params *p, int repeats)
{
    struct rate r = {0};
    const double t0 = now();
    for (int i = 0; i < repeats; i++) {
        struct kick_trajectory tr;
        kick_simulate(p, NULL, &tr);
        r.strikes += (long)tr.n_strikes;
        r.steps += tr.cvode_steps;
        r.rhs += tr.rhs_evals;
        r.roots += tr.root_evals;
        r.sim_time += tr.t_end;
        kick_trajectory_free(&tr);
    }
    r.per_s = r.strikes / (now() - t0);
    return r;
}

static void print_rate(const char *name, const struct rate *r)
{
    printf("%-34s %9.0f heel strikes/s  (%ld strikes in %.3f s wall, %.0f s simulated)\n",
           name, r->per_s, r->strikes, r->strikes / r->per_s, r->sim_time);
    printf("%-34s %9.1f steps, %.1f RHS and %.1f root evaluations per strike\n", "",
           (double)r->steps / r->strikes, (double)r->rhs / r->strikes,
           (double)r->roots / r->strikes);
}

static double bench(const char *name, const struct kick_params *p, int repeats)
{
    const struct rate r = measure(p, repeats);
    print_rate(name, &r);
    return r.per_s;
}

/* Rounds of the method comparison: kick's methods and scipy take turns, and
 * each keeps its best round, so a machine whose speed drifts with its
 * neighbours' load (this one's does, by a third within minutes) slows both
 * sides alike instead of whichever ran in the slow minute. */
#define ROUNDS 3

/* scipy's strikes per second on the step (and its strike time), 0 when
 * Debian's python3-scipy is not installed. */
static double scipy_rate(double *t_strike)
{
    FILE *py = popen("/usr/bin/python3 " KICK_SOURCE_ROOT "/tests/core/bench_scipy.py 300 2>/dev/null",
                     "r");
    double rate = 0.0;
    if (!py || fscanf(py, "scipy %lf %lf", &rate, t_strike) != 2 || !(rate > 0.0))
        rate = 0.0;
    if (py)
        pclose(py);
    return rate;
}

/* The methods, in enum kick_method's order. */
static const char *const method_names[] = {"adams", "dopri"};
#define N_METHODS 2

/* The Figure 3 step alone (one strike) with each integration method, and
 * scipy's DOP853 on the same step (tests/core/bench_scipy.py, Debian's
 * python3-scipy) in the same run, with the strike times they find: the
 * best of ROUNDS turns each. The ratio that counts is the default
 * method's (the one a user gets). */
static void compare_methods(void)
{
    struct kick_params p[N_METHODS];
    struct rate best[N_METHODS] = {{0}};
    double scipy = 0.0, t_scipy = NAN;
    for (int k = 0; k < N_METHODS; k++) {
        paper_biped(&p[k]);
        p[k].run.steps = 1;
        p[k].solver.method = (enum kick_method)k;
    }
    for (int round = 0; round < ROUNDS; round++) {
        for (int k = 0; k < N_METHODS; k++) {
            const struct rate r = measure(&p[k], 5000);
            if (r.per_s > best[k].per_s)
                best[k] = r;
        }
        double t = NAN;
        const double rate = scipy_rate(&t);
        if (rate > scipy) {
            scipy = rate;
            t_scipy = t;
        }
    }
    struct kick_params d;
    kick_params_default(&d);
    printf("\nthe paper's biped's Figure 3 step (one strike) at rtol = atol = 1e-9, by method"
           " (best of %d rounds, taken in turn with scipy's):\n", ROUNDS);
    double t_adams = 0.0;
    for (int k = 0; k < N_METHODS; k++) {
        char label[64];
        snprintf(label, sizeof label, "  solver.method = %s%s", method_names[k],
                 k == (int)d.solver.method ? " (default)" : "");
        print_rate(label, &best[k]);
        struct kick_trajectory tr;
        kick_simulate(&p[k], NULL, &tr);
        const double ts = tr.n_strikes ? tr.strikes[0].t : NAN;
        kick_trajectory_free(&tr);
        if (k == 0)
            t_adams = ts;
        printf("%-34s strike at t = %.10f s (%+.1e s from adams)\n", "", ts, ts - t_adams);
    }
    if (scipy > 0.0) {
        printf("  scipy solve_ivp DOP853, same step    %9.1f heel strikes/s, strike at t = "
               "%.10f s (%+.1e s from adams)\n", scipy, t_scipy, t_scipy - t_adams);
        printf("  the default method (%s) is %.0fx scipy (aim: >= 30x); adams %.0fx, "
               "dopri %.0fx\n",
               method_names[d.solver.method], best[d.solver.method].per_s / scipy,
               best[0].per_s / scipy, best[1].per_s / scipy);
    } else {
        printf("  scipy: not measured (Debian's python3-scipy is not installed)\n");
    }
}

/* Which method is faster where (docs/performance.md, "Which integrator"):
 * each method on a walk at several tolerances, the best of ROUNDS turns. */
static void methods_by_tolerance(void)
{
    static const double tols[] = {1e-8, 1e-9, 1e-10, 1e-11, 1e-12};
    static const struct {
        const char *name;
        int simplest, strikes, repeats;
    } walks[] = {
        {"paper's biped, Figure 3 step", 0, 1, 500},
        {"simplest walker, 200 strikes", 1, 200, 1},
    };
    printf("\nheel strikes/s by method and tolerance (rtol = atol; best of %d rounds):\n",
           ROUNDS);
    for (size_t w = 0; w < sizeof walks / sizeof walks[0]; w++) {
        printf("  %s\n", walks[w].name);
        for (size_t i = 0; i < sizeof tols / sizeof tols[0]; i++) {
            struct rate best[N_METHODS] = {{0}};
            for (int round = 0; round < ROUNDS; round++)
                for (int k = 0; k < N_METHODS; k++) {
                    struct kick_params p;
                    if (walks[w].simplest) {
                        simplest_walker(&p);
                        p.run.steps = walks[w].strikes;
                    } else {
                        paper_biped(&p);
                        p.run.steps = 1;
                    }
                    p.solver.rtol = p.solver.atol = tols[i];
                    p.solver.method = (enum kick_method)k;
                    const struct rate r = measure(&p, walks[w].repeats);
                    if (r.per_s > best[k].per_s)
                        best[k] = r;
                }
            printf("    rtol %-6g adams %8.0f/s (%5.1f steps, %6.1f RHS a strike)  "
                   "dopri %8.0f/s (%5.1f steps, %6.1f RHS)  faster: %s by %.0f %%\n",
                   tols[i], best[0].per_s, (double)best[0].steps / best[0].strikes,
                   (double)best[0].rhs / best[0].strikes, best[1].per_s,
                   (double)best[1].steps / best[1].strikes,
                   (double)best[1].rhs / best[1].strikes,
                   best[0].per_s > best[1].per_s ? "adams" : "dopri",
                   100.0 * (fmax(best[0].per_s, best[1].per_s)
                            / fmin(best[0].per_s, best[1].per_s) - 1.0));
        }
    }
}

int main(void)
{
    struct kick_params p;
    printf("kick simulator benchmark: one core, rtol = atol = 1e-9 (the default), the default "
           "method; aim >= 5000 heel strikes/s\n");
    paper_biped(&p);
    bench("paper's biped, Figure 3 start", &p, 20000);
    simplest_walker(&p);
    p.run.steps = 20000;
    p.run.duration = 1e5;
    p.solver.max_time = 1e5;
    bench("simplest walker, gamma = 0.009", &p, 1);
    p.solver.rtol = p.solver.atol = 1e-6;
    bench("simplest walker at rtol 1e-6", &p, 1);
    compare_methods();
    methods_by_tolerance();
    return 0;
}
