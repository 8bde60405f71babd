/* bench_run.c - a whole run against scipy (issue 14): 2000 heel strikes of
 * Garcia's walker (lesson 6's gait run), `kick run --no-frames`, steps.csv
 * and trajectory.csv written, against scipy's solve_ivp doing the same
 * strikes of Garcia's equations and writing nothing
 * (tests/cli/bench_scipy_garcia.py, Debian's python3-scipy), in the same
 * run. Prints strikes per second both ways, the ratio (aim: >= 10x), and
 * where kick's time goes: starting the program (loading its libraries,
 * timed with `kick --version`), the trajectory rows (the same run at
 * render.fps = 1, with a thirtieth of the rows: the difference over the
 * rows it leaves out is what sampling and writing a row costs; aim: <=
 * 0.25 us, issue 34) and the rest. kick and scipy take ROUNDS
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

/* The least CPU time (user and system) of REPEATS runs of KICK with ARGV,
 * or -1 when one fails: the row cost is a small difference of two runs, and
 * CPU time drifts less with the machine's load than wall time does. */
static double best_cpu(int repeats, const char *kick, char *const argv[])
{
    double best = -1.0;
    for (int i = 0; i < repeats; i++) {
        double cpu = 0.0;
        if (timed_cpu(kick, argv, &cpu) < 0)
            return -1.0;
        if (best < 0 || cpu < best)
            best = cpu;
    }
    return best;
}

/* The rows of OUT's trajectory.csv, its header left out; -1 if unread. */
static long trajectory_rows(const char *out)
{
    char csv[700];
    snprintf(csv, sizeof csv, "%s/06-downhill/gait/trajectory.csv", out);
    FILE *f = fopen(csv, "r");
    if (!f)
        return -1;
    long rows = 0;
    int ch;
    while ((ch = fgetc(f)) != EOF)
        rows += ch == '\n';
    fclose(f);
    return rows - 1;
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
    char *const run_fps1[] = {(char *)kick, "run", lesson, "--run", "gait", "--no-frames",
                              "--out", out, "--set", steps, "--set", "run.duration=9000",
                              "--set", "solver.max_time=9000", "--set", "render.fps=1", NULL};
    double t_run = -1.0, cpu_fps1 = -1.0, cpu_run = -1.0, scipy = 0.0, th = NAN, dth = NAN;
    long rows_fps1 = -1;
    for (int round = 0; round < ROUNDS; round++) {
        const double c1 = best_cpu(REPEATS, kick, run_fps1);
        if (c1 < 0) {
            printf("kick run at render.fps = 1 failed\n");
            return 1;
        }
        if (cpu_fps1 < 0 || c1 < cpu_fps1)
            cpu_fps1 = c1;
        if (round == 0)
            rows_fps1 = trajectory_rows(out);
        const double c30 = best_cpu(REPEATS, kick, run);
        if (c30 < 0) {
            printf("kick run failed\n");
            return 1;
        }
        if (cpu_run < 0 || c30 < cpu_run)
            cpu_run = c30;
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
    const long rows = trajectory_rows(out);
    printf("kick run, %d strikes of Garcia's walker, CSVs written (%ld trajectory rows): "
           "%.3f s, %.0f strikes/s (best of %d)\n",
           STRIKES, rows, t_run, STRIKES / t_run, ROUNDS * REPEATS);
    printf("  of that, starting kick (kick --version: loading its shared libraries) %.3f s; "
           "the run itself %.3f s, %.0f strikes/s\n",
           t_start, t_run - t_start, STRIKES / (t_run - t_start));
    if (rows > rows_fps1 && rows_fps1 > 0)
        printf("  the trajectory rows, in CPU time: the run takes %.3f s, at render.fps = 1 "
               "(%ld rows) %.3f s, so sampling and writing a row costs %.2f us "
               "(aim: <= 0.25 us)\n", cpu_run, rows_fps1, cpu_fps1,
               1e6 * (cpu_run - cpu_fps1) / (double)(rows - rows_fps1));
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
