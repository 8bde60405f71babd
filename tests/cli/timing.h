/* timing.h - wall-clock timing of kick runs for the CLI benchmarks
 * (bench_run.c, bench_lessons.c). Included by one benchmark file each. */
#ifndef KICK_TESTS_CLI_TIMING_H
#define KICK_TESTS_CLI_TIMING_H

#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static inline double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Seconds of wall time of KICK with ARGV (stdout to /dev/null), or -1; and,
 * when CPU is not NULL, the seconds of CPU (user and system, all its
 * threads) it used. */
static inline double timed_cpu(const char *kick, char *const argv[], double *cpu)
{
    fflush(NULL); /* or the child's freopen writes the parent's buffered lines again */
    const double t0 = now();
    pid_t pid = fork();
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stdout))
            _exit(127);
        execv(kick, argv);
        _exit(127);
    }
    int status;
    struct rusage ru;
    if (pid < 0 || wait4(pid, &status, 0, &ru) < 0 || !WIFEXITED(status) || WEXITSTATUS(status))
        return -1.0;
    if (cpu)
        *cpu = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec
             + (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
    return now() - t0;
}

static inline double timed(const char *kick, char *const argv[])
{
    return timed_cpu(kick, argv, NULL);
}

/* The best of REPEATS runs: on a shared machine the least disturbed; -1
 * when one of them fails. */
static inline double best_of(int repeats, const char *kick, char *const argv[])
{
    double best = -1.0;
    for (int i = 0; i < repeats; i++) {
        const double t = timed(kick, argv);
        if (t < 0)
            return -1.0;
        if (best < 0 || t < best)
            best = t;
    }
    return best;
}

#endif
