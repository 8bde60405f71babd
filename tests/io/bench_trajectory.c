/* bench_trajectory.c - how fast trajectory.csv is written: rows per second
 * of kick_write_results on a run the size of issue 12's (2000 strikes at
 * 30 fps: 237,000 rows), against the fprintf("%.12g") writer it replaced
 * (kept here, the loop exactly as it was), and that both write the same
 * bytes. Prints; fails only when the bytes differ. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "io/results.h"

#define ROWS 237000

static double now(void)
{
    struct timespec ts;
    /* CPU time, not wall time: the machine is shared, and this measures the
     * writer's own work (the file goes to the page cache either way) */
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A walk-like trajectory: smooth angles, rates and positions. */
static void fill(struct kick_trajectory *tr)
{
    memset(tr, 0, sizeof *tr);
    tr->samples = calloc(ROWS, sizeof *tr->samples);
    tr->n_samples = ROWS;
    for (size_t i = 0; i < ROWS; i++) {
        struct kick_sample *s = &tr->samples[i];
        const double t = (double)i / 30.0;
        *s = (struct kick_sample){
            .t = t, .tick = (long)i, .step = (int)(i / 118),
            .phi1 = 0.2 * cos(t), .phi2 = 0.2 * sin(1.3 * t), .dphi1 = -2.165 * sin(t),
            .dphi2 = 0.26 * cos(1.3 * t), .l1 = 1.0 + 0.05 * sin(10 * t), .l2 = 1.0,
            .hip_x = 0.35 * t, .hip_y = 0.98 + 0.01 * cos(t), .foot_x = 0.35 * t + 0.1,
            .foot_y = 0.02 * sin(t), .energy = 19.6 - 1e-6 * t,
        };
    }
}

/* The writer before issue 12: one fprintf a row. */
static void old_writer(const char *path, const struct kick_trajectory *tr)
{
    FILE *f = fopen(path, "w");
    fprintf(f, "%s\n", kick_trajectory_header);
    for (size_t i = 0; i < tr->n_samples; i++) {
        const struct kick_sample *s = &tr->samples[i];
        fprintf(f, "%.12g,%d,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n",
                s->t, s->step, s->phi1, s->phi2, s->dphi1, s->dphi2, s->l1, s->l2, s->hip_x,
                s->hip_y, s->foot_x, s->foot_y, s->energy);
    }
    fclose(f);
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *b = calloc(1, (size_t)n + 1);
    if (fread(b, 1, (size_t)n, f) != (size_t)n)
        b[0] = '\0';
    fclose(f);
    return b;
}

int main(void)
{
    char dir[] = "/tmp/kick-bench-traj-XXXXXX", old_path[64], new_path[64], err[512];
    if (!mkdtemp(dir))
        return 1;
    struct kick_trajectory tr;
    fill(&tr);
    struct kick_params p;
    memset(&p, 0, sizeof p);
    const struct kick_provenance how = {.version = "bench", .lesson_path = "none",
                                        .lesson_sha256 = "0", .run = "bench", .settings = &p};
    snprintf(old_path, sizeof old_path, "%s/old.csv", dir);
    snprintf(new_path, sizeof new_path, "%s/trajectory.csv", dir);

    double best_old = 1e30, best_new = 1e30;
    for (int rep = 0; rep < 5; rep++) {
        double t0 = now();
        old_writer(old_path, &tr);
        best_old = fmin(best_old, now() - t0);
        t0 = now();
        if (kick_write_results(dir, &how, &p, &tr, 1, err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            return 1;
        }
        best_new = fmin(best_new, now() - t0); /* includes steps.csv and summary.txt */
    }
    char *a = slurp(old_path), *b = slurp(new_path);
    const int same = strcmp(a, b) == 0;
    printf("trajectory.csv, %d rows (CPU time, best of 5):\n", ROWS);
    printf("  fprintf %%.12g (before): %.3f s, %.0f rows/s, %.2f us/row\n", best_old,
           ROWS / best_old, 1e6 * best_old / ROWS);
    printf("  io/fastfmt (now):       %.3f s, %.0f rows/s, %.2f us/row\n", best_new,
           ROWS / best_new, 1e6 * best_new / ROWS);
    printf("  %.1fx faster; the bytes are %s (%zu bytes)\n", best_old / best_new,
           same ? "identical" : "DIFFERENT", strlen(a));
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        return 1;
    free(a);
    free(b);
    free(tr.samples);
    return same ? 0 : 1;
}
