/* bench_sweep.c - a 40 x 40 sweep of 30-step runs on every core.
 *
 * Prints cells per second and heel strikes per second per core; the aim
 * (issue 4) is the whole sweep, 48,000 heel strikes, in under 30 s on a
 * two-core machine. Also times one core alone, to show how the work
 * scales with --jobs. CPU seconds are printed too: on a machine shared with
 * other work the wall time of N jobs says less than the heel strikes per
 * CPU second. */

#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <unistd.h>

#include "analysis/sweep.h"
#include "io/lesson_file.h"
#include "lesson/lesson.h"

static double cpu_seconds(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return (double)u.ru_utime.tv_sec + 1e-6 * (double)u.ru_utime.tv_usec
         + (double)u.ru_stime.tv_sec + 1e-6 * (double)u.ru_stime.tv_usec;
}

static int bench(const struct kick_lesson *L, int jobs)
{
    struct kick_sweep_result r;
    char err[512];
    const struct kick_params *base = &L->runs[0].params;
    if (kick_sweep_prepare(&L->sweeps[0], base, L->runs[0].name, &r, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    const struct kick_sweep_options o = {.jobs = jobs, .progress = 0};
    const double cpu0 = cpu_seconds();
    if (kick_sweep_compute(&r, base, &o, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        kick_sweep_result_free(&r);
        return 1;
    }
    const double cpu = cpu_seconds() - cpu0;
    size_t walking = 0;
    for (size_t i = 0; i < r.n_cells; i++)
        walking += r.cells[i].outcome == KICK_OUTCOME_WALKING;
    printf("%zu cells (%zu walked all 30 steps), %d job%s: %.2f s wall, %.0f cells/s, "
           "%ld heel strikes, %.0f heel strikes/s per core; %.2f s CPU, %.0f heel "
           "strikes per CPU second\n",
           r.n_cells, walking, jobs, jobs == 1 ? "" : "s", r.wall_seconds,
           (double)r.n_cells / r.wall_seconds, r.strikes,
           (double)r.strikes / r.wall_seconds / jobs, cpu, (double)r.strikes / cpu);
    kick_sweep_result_free(&r);
    return 0;
}

int main(void)
{
    const char *root = getenv("KICK_SOURCE_ROOT");
    char path[4096];
    snprintf(path, sizeof path, "%s/tests/analysis/bench-sweep.lesson", root ? root : ".");
    struct kick_lesson L;
    struct kick_diags d = {0};
    if (kick_lesson_load(path, &L, &d)) {
        kick_diags_print(&d, stderr);
        kick_diags_free(&d);
        return 1;
    }
    kick_diags_free(&d);
    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    printf("kick sweep benchmark: 40 x 40 cells of 30 steps, the simplest walking model, "
           "rtol = atol = 1e-9; aim: under 30 s on 2 cores\n");
    int rc = bench(&L, cores > 0 ? (int)cores : 1);
    if (rc == 0 && cores > 1)
        rc = bench(&L, 1);
    kick_lesson_free(&L);
    return rc;
}
