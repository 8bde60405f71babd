/* bench_run.c - a whole run against scipy (issue 14): 2000 heel strikes of
 * Garcia's walker (lesson 6's gait run), `kick run --no-frames`, steps.csv
 * and trajectory.csv written, against scipy's solve_ivp doing the same
 * strikes of Garcia's equations and writing nothing
 * (tests/cli/bench_scipy_garcia.py, Debian's python3-scipy), in the same
 * run. Prints strikes per second both ways, the ratio (aim: >= 10x), and
 * where kick's time goes: starting the program (loading its libraries,
 * timed with `kick --version`) and the rest. kick and scipy take ROUNDS
 * turns, kick REPEATS runs a turn, and each side keeps its best, so a drift
 * in the machine's speed slows both alike. Prints; asserts nothing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "timing.h"

#define STRIKES 2000
#define REPEATS 5
#define ROUNDS 3

/* scipy's strikes per second over the same strikes, and the gait it ends
 * on; 0 when Debian's python3-scipy is not installed. */
static double scipy_rate(const char *root, double *th, double *dth)
{
    char cmd[800];
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 %s/tests/cli/bench_scipy_garcia.py %d 2>/dev/null",
             root, STRIKES);
    FILE *py = popen(cmd, "r");
    double rate = 0.0;
    if (!py || fscanf(py, "scipy %lf %lf %lf", &rate, th, dth) != 3 || !(rate > 0.0))
        rate = 0.0;
    if (py)
        pclose(py);
    return rate;
}

int main(void)
{
    const char *kick = getenv("KICK_BIN"), *root = getenv("KICK_SOURCE_ROOT");
    if (!kick || !root) {
        fprintf(stderr, "bench_run: KICK_BIN and KICK_SOURCE_ROOT must be set (meson does)\n");
        return 1;
    }
    char lesson[600], out[100], steps[64];
    snprintf(lesson, sizeof lesson, "%s/lessons/06-downhill.lesson", root);
    snprintf(out, sizeof out, "/tmp/kick-bench-run-%ld", (long)getpid());
    snprintf(steps, sizeof steps, "run.steps=%d", STRIKES);
    char *const run[] = {(char *)kick, "run", lesson, "--run", "gait", "--no-frames", "--out", out,
                         "--set", steps, "--set", "run.duration=9000", "--set",
                         "solver.max_time=9000", NULL};
    char *const version[] = {(char *)kick, "--version", NULL};
    double t_run = -1.0, scipy = 0.0, th = NAN, dth = NAN;
    for (int round = 0; round < ROUNDS; round++) {
        const double t = best_of(REPEATS, kick, run);
        if (t < 0) {
            printf("kick run failed\n");
            return 1;
        }
        if (t_run < 0 || t < t_run)
            t_run = t;
        double a = NAN, b = NAN;
        const double rate = scipy_rate(root, &a, &b);
        if (rate > scipy) {
            scipy = rate;
            th = a;
            dth = b;
        }
    }
    const double t_start = best_of(REPEATS, kick, version);
    if (t_start < 0) {
        printf("kick --version failed\n");
        return 1;
    }
    char csv[700];
    snprintf(csv, sizeof csv, "%s/06-downhill/gait/trajectory.csv", out);
    FILE *f = fopen(csv, "r");
    long rows = -1;
    if (f) {
        int ch;
        rows = 0;
        while ((ch = fgetc(f)) != EOF)
            rows += ch == '\n';
        fclose(f);
    }
    printf("kick run, %d strikes of Garcia's walker, CSVs written (%ld trajectory rows): "
           "%.3f s, %.0f strikes/s (best of %d)\n",
           STRIKES, rows - 1, t_run, STRIKES / t_run, ROUNDS * REPEATS);
    printf("  of that, starting kick (kick --version: loading its shared libraries) %.3f s; "
           "the run itself %.3f s, %.0f strikes/s\n",
           t_start, t_run - t_start, STRIKES / (t_run - t_start));
    if (scipy > 0) {
        printf("scipy solve_ivp DOP853, the same %d strikes, nothing written: %.0f strikes/s "
               "(its gait: theta+ %.6f, theta'+ %.6f; Garcia: 0.20031, -0.19983)\n",
               STRIKES, scipy, th, dth);
        printf("  kick's whole run is %.1fx scipy (aim: >= 10x); without the start-up %.1fx "
               "(best of %d rounds each, taken in turn)\n",
               STRIKES / t_run / scipy, STRIKES / (t_run - t_start) / scipy, ROUNDS);
    } else {
        printf("scipy: not measured (Debian's python3-scipy is not installed)\n");
    }
    char cmd[800];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", out);
    if (system(cmd) != 0)
        printf("could not remove %s\n", out);
    return 0;
}
