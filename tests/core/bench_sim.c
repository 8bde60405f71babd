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
#include "sim/sim.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double bench(const char *name, const struct kick_params *p, int repeats)
{
    long strikes = 0, steps = 0, rhs = 0, roots = 0;
    double sim_time = 0.0;
    const double t0 = now();
    for (int i = 0; i < repeats; i++) {
        struct kick_trajectory tr;
        kick_simulate(p, NULL, &tr);
        strikes += (long)tr.n_strikes;
        steps += tr.cvode_steps;
        rhs += tr.rhs_evals;
        roots += tr.root_evals;
        sim_time += tr.t_end;
        kick_trajectory_free(&tr);
    }
    const double wall = now() - t0;
    printf("%-34s %9.0f heel strikes/s  (%ld strikes in %.3f s wall, %.0f s simulated)\n",
           name, strikes / wall, strikes, wall, sim_time);
    printf("%-34s %9.1f steps, %.1f RHS and %.1f root evaluations per strike\n", "",
           (double)steps / strikes, (double)rhs / strikes, (double)roots / strikes);
    return strikes / wall;
}

/* The Figure 3 step alone (one strike) with each integration method, and
 * scipy's DOP853 on the same step (tests/core/bench_scipy.py, Debian's
 * python3-scipy) in the same run, with the strike times they find. */
static void compare_methods(void)
{
    static const char *const names[] = {"adams", "dopri"};
    struct kick_params p;
    double best = 0.0, t_adams = 0.0;
    printf("\nthe paper's biped's Figure 3 step (one strike) at rtol = atol = 1e-9, by method:\n");
    for (int k = 0; k < 2; k++) {
        paper_biped(&p);
        p.run.steps = 1;
        p.solver.method = (enum kick_method)k;
        char label[64];
        snprintf(label, sizeof label, "  solver.method = %s", names[k]);
        const double rate = bench(label, &p, 5000);
        struct kick_trajectory tr;
        kick_simulate(&p, NULL, &tr);
        const double ts = tr.n_strikes ? tr.strikes[0].t : NAN;
        kick_trajectory_free(&tr);
        if (k == 0)
            t_adams = ts;
        printf("%-34s strike at t = %.10f s (%+.1e s from adams)\n", "", ts, ts - t_adams);
        if (k == 0 || rate > best)
            best = rate;
    }
    FILE *py = popen("/usr/bin/python3 " KICK_SOURCE_ROOT "/tests/core/bench_scipy.py 300 2>/dev/null",
                     "r");
    double scipy = 0.0, t_scipy = NAN;
    if (py && fscanf(py, "scipy %lf %lf", &scipy, &t_scipy) == 2 && scipy > 0.0) {
        printf("  scipy solve_ivp DOP853, same step    %9.1f heel strikes/s, strike at t = "
               "%.10f s (%+.1e s from adams)\n", scipy, t_scipy, t_scipy - t_adams);
        printf("  kick's fastest method is %.0fx scipy (aim: >= 30x)\n", best / scipy);
    } else {
        printf("  scipy: not measured (Debian's python3-scipy is not installed)\n");
    }
    if (py)
        pclose(py);
}

int main(void)
{
    struct kick_params p;
    printf("kick simulator benchmark: one core, rtol = atol = 1e-9 (the default); "
           "aim >= 5000 heel strikes/s\n");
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
    return 0;
}
