/* bench_lessons.c - the lessons as a teacher runs them (issue 14): every
 * lesson's default pictures (`kick run LESSON`, what the lesson asks for),
 * against the aim of 5 s each on 2 cores, with the PNG frames written, the
 * frame rate that makes and the CPU time used (1.7 to 1.9 times the wall
 * time for the big lessons on 2 cores: they are bound by the work, not by
 * waiting); and lesson 5's sweeps (`kick sweep`), against the 8.8 s they
 * took when the issue was filed (aim: 3 times faster, 2.9 s). Renders each
 * lesson once (it takes seconds, so one run's noise is small) and takes
 * the best of three sweeps. Prints; asserts nothing. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "timing.h"

#define RENDER_AIM 5.0   /* s per lesson, default pictures */
#define SWEEP_BEFORE 8.8 /* s, lesson 5's sweeps when issue 14 was filed */
#define SWEEP_AIM 3.0    /* times faster */

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* PNG files below DIR, at any depth. */
static long count_png(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    long n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        const size_t len = strlen(e->d_name);
        if (len > 4 && !strcmp(e->d_name + len - 4, ".png"))
            n++;
        else
            n += count_png(path);
    }
    closedir(d);
    return n;
}

int main(void)
{
    const char *kick = getenv("KICK_BIN"), *root = getenv("KICK_SOURCE_ROOT");
    if (!kick || !root) {
        fprintf(stderr, "bench_lessons: KICK_BIN and KICK_SOURCE_ROOT must be set\n");
        return 1;
    }
    char dir[1024], out[64] = "/tmp/kick-bench-lessons-XXXXXX";
    snprintf(dir, sizeof dir, "%s/lessons", root);
    if (!mkdtemp(out)) {
        perror("mkdtemp");
        return 1;
    }
    char *names[64];
    int n = 0;
    DIR *d = opendir(dir);
    struct dirent *e;
    while (d && (e = readdir(d)) && n < 64) {
        const size_t len = strlen(e->d_name);
        if (len > 7 && !strcmp(e->d_name + len - 7, ".lesson"))
            names[n++] = strdup(e->d_name);
    }
    if (d)
        closedir(d);
    qsort(names, (size_t)n, sizeof *names, by_name);

    const long cores = sysconf(_SC_NPROCESSORS_ONLN);
    printf("every lesson's default pictures (kick run LESSON), %ld CPUs; aim: <= %.0f s each\n",
           cores, RENDER_AIM);
    int met = 0;
    double total = 0.0;
    for (int i = 0; i < n; i++) {
        char lesson[2048], sub[1100];
        snprintf(lesson, sizeof lesson, "%s/%s", dir, names[i]);
        snprintf(sub, sizeof sub, "%s/%d", out, i);
        char *argv[] = {(char *)kick, "run", lesson, "--out", sub, NULL};
        double cpu = 0.0;
        const double t = timed_cpu(kick, argv, &cpu);
        const long frames = count_png(sub);
        if (t < 0) {
            printf("  %-28s failed\n", names[i]);
            continue;
        }
        total += t;
        met += t <= RENDER_AIM;
        printf("  %-28s %6.1f s  %5ld PNG files, %5.0f a second, CPU %5.1f s (%.1f cores busy)  "
               "%s\n", names[i], t, frames, (double)frames / t, cpu, cpu / t,
               t <= RENDER_AIM ? "met" : "over");
    }
    printf("  %d of %d lessons within %.0f s; all of them %.1f s\n", met, n, RENDER_AIM, total);

    char lesson[2048], sub[1100];
    snprintf(lesson, sizeof lesson, "%s/05-when-and-where.lesson", dir);
    snprintf(sub, sizeof sub, "%s/sweep", out);
    char *argv[] = {(char *)kick, "sweep", lesson, "--out", sub, NULL};
    const double t = best_of(3, kick, argv);
    if (t < 0)
        printf("lesson 5's sweeps: failed\n");
    else
        printf("lesson 5's sweeps (kick sweep, every grid): %.2f s, against %.1f s when "
               "issue 14 was filed: %.1fx faster (aim %.0fx)\n",
               t, SWEEP_BEFORE, SWEEP_BEFORE / t, SWEEP_AIM);

    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", out);
    if (system(cmd) != 0)
        fprintf(stderr, "bench_lessons: could not remove %s\n", out);
    for (int i = 0; i < n; i++)
        free(names[i]);
    return 0;
}
