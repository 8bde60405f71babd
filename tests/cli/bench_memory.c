/* bench_memory.c - peak memory of long renders: it must not grow with the
 * number of frames (frames are streamed to the encoder, never kept).
 *
 * Renders the hip-heavy walk (tests/cli/hip-heavy.lesson, once lesson 4's)
 * as 300 and as 3,000 slide frames at 1920x1080 and prints each run's peak
 * resident memory (wait4's ru_maxrss) against the size of one frame buffer.
 * Prints; asserts nothing, but fails when a render fails. */
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double render(const char *kick, const char *root, double seconds)
{
    char duration[64], out[600], lesson[600];
    snprintf(duration, sizeof duration, "run.duration=%g", seconds);
    snprintf(out, sizeof out, "/tmp/kick-bench-memory-%ld", (long)getpid());
    snprintf(lesson, sizeof lesson, "%s/tests/cli/hip-heavy.lesson", root);
    const double t0 = now();
    fflush(stdout); /* or the child's copy of the buffer prints it again */
    pid_t pid = fork();
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stdout))
            _exit(127);
        execl(kick, kick, "run", lesson, "--run", "hip_heavy", "--out", out, "--set",
              duration, "--set", "run.steps=100000", "--set", "render.slowdown=1", "--set",
              "render.pictures=slide", (char *)NULL);
        _exit(127);
    }
    int status;
    struct rusage ru;
    if (pid < 0 || wait4(pid, &status, 0, &ru) < 0 || !WIFEXITED(status) || WEXITSTATUS(status)) {
        printf("render of %g s failed\n", seconds);
        return -1.0;
    }
    const double wall = now() - t0;
    const double frame_mib = 1920.0 * 1080 * 4 / (1024 * 1024);
    const double frames = seconds * 30;
    printf("%6.0f frames 1920x1080: peak RSS %6.1f MiB = %4.1f frame buffers of %.1f MiB; "
           "%.1f s, %.0f frames/s\n",
           frames, ru.ru_maxrss / 1024.0, ru.ru_maxrss / 1024.0 / frame_mib, frame_mib, wall,
           frames / wall);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", out);
    if (system(cmd) != 0)
        printf("could not remove %s\n", out);
    return ru.ru_maxrss / 1024.0;
}

int main(void)
{
    const char *kick = getenv("KICK_BIN"), *root = getenv("KICK_SOURCE_ROOT");
    if (!kick || !root)
        return 1;
    printf("kick memory benchmark: peak memory must stay flat as the frame count grows\n");
    const double a = render(kick, root, 10.0), b = render(kick, root, 100.0);
    if (a < 0.0 || b < 0.0)
        return 1; /* no growth to report from a render that did not happen */
    printf("growth from 300 to 3000 frames: %.1f MiB (%.2f frame buffers); the rest is the "
           "process itself (Mesa's llvmpipe, fonts) and the encoder queue\n",
           b - a, (b - a) / (1920.0 * 1080 * 4 / (1024 * 1024)));
    return 0;
}
