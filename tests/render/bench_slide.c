/* bench_slide.c - how fast slides are made, and what bounds it.
 *
 * Prints (asserts nothing):
 *   - end to end: kick_render_lesson_slide at 1920x1080, render + PNG
 *     encoding on the encoder threads, files written;
 *   - render only: the same frames drawn and read back, not encoded;
 *   - the encode floor: the same number of frames (taken from a sample of
 *     the rendered ones) encoded on as many threads, without rendering;
 *   - kick_render_run with every picture (walker, phase, angles, slide,
 *     poster) for the same ten seconds;
 *   - a table of zlib levels and PNG filters on one frame (time, size),
 *     which is what the default (level from the lesson, filter UP) rests on.
 * The machine is shared: each figure is the best of a few tries.
 * The aim it compares with: >= 60 slide frames/s on 2 cores, end to end
 * within 1.5x of the encode floor.
 */
#include <dirent.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "media/png.h"
#include "kick_config.h"
#include "render/render.h"
#include "render/scene.h"
#include "synth.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void remove_tree(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    char path[1024];
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.')
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        unlink(path);
    }
    closedir(d);
    rmdir(dir);
}

struct enc_job {
    uint8_t **frames;
    size_t nframes, from, to;
    int w, h, level;
    enum kick_png_filter filter;
    const char *dir;
    int failed;
};

static void *encode_range(void *arg)
{
    struct enc_job *j = arg;
    char path[1024], err[256];
    for (size_t i = j->from; i < j->to; i++) {
        snprintf(path, sizeof path, "%s/enc_%05zu.png", j->dir, i);
        if (kick_png_write(path, j->frames[i % j->nframes], j->w, j->h, KICK_SCENE_CHANNELS,
                           (size_t)j->w * KICK_SCENE_CHANNELS, j->level, j->filter, err, sizeof err))
            j->failed = 1;
    }
    return NULL;
}

/* N frames encoded on T threads straight from FRAMES. Seconds. */
static double encode_floor(uint8_t **frames, size_t nframes, size_t n, int t, int w, int h,
                           int level, enum kick_png_filter filter, const char *dir)
{
    pthread_t th[16];
    struct enc_job jobs[16];
    if (t > 16)
        t = 16;
    double t0 = now();
    for (int i = 0; i < t; i++) {
        jobs[i] = (struct enc_job){frames, nframes, n * i / t, n * (i + 1) / t, w, h, level,
                                   filter, dir, 0};
        pthread_create(&th[i], NULL, encode_range, &jobs[i]);
    }
    for (int i = 0; i < t; i++)
        pthread_join(th[i], NULL);
    return now() - t0;
}

static double cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static long file_size(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fclose(f);
    return n;
}

int main(void)
{
    char err[512];
    if (kick_render_init(err, sizeof err)) {
        fprintf(stderr, "bench_slide: %s\n", err);
        return 1;
    }
    const int W = 1920, H = 1080;
    struct kick_params p;
    synth_params(&p, W, H, 30, 1);
    p.render.compression = 1;
    struct kick_trajectory tr;
    /* 10 s of walking: 28 steps of 0.36 s, then half a step. */
    synth_walk(&tr, &p, &(struct synth_opts){27, 0.36, 0, 0});
    struct kick_render_run_input run = {"walk", &p, &tr, NULL};

    char dir[] = "/tmp/kick-bench-XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    int threads = ncpu > 0 ? (int)ncpu : 1;
    const char *title = "Benchmark: ten seconds of walking";

    struct kick_scene sc;
    kick_scene_init(&sc, title, &run, 1, err, sizeof err);
    size_t n = sc.n_frames;
    /* The held frames after the first are file copies, not encoded. */
    size_t distinct = sc.tracks[0].n_clock + 1 < n ? sc.tracks[0].n_clock + 1 : n;

    enum { KEEP = 24 };
    uint8_t *keep[KEEP];
    size_t frame_bytes = (size_t)W * H * KICK_SCENE_CHANNELS;
    uint8_t *buf = malloc(frame_bytes);
    for (int i = 0; i < KEEP; i++) {
        keep[i] = malloc(frame_bytes);
        kick_scene_render(&sc, KICK_VIEW_SLIDE, 0, (size_t)i * n / KEEP, keep[i], err, sizeof err);
    }

    /* The three measures interleaved, three times: on a shared machine the
     * best of each is the least disturbed. Wall time and the process's CPU
     * time (all threads: llvmpipe's, the encoders'). */
    double w_e2e = INFINITY, c_e2e = INFINITY, w_ren = INFINITY, c_ren = INFINITY;
    double w_enc = INFINITY, c_enc = INFINITY;
    long bytes0 = 0;
    for (int rep = 0; rep < 3; rep++) {
        remove_tree(dir);
        mkdir(dir, 0777);
        double t0 = now(), c0 = cpu();
        if (kick_render_lesson_slide(title, &run, 1, dir, NULL, err, sizeof err)) {
            fprintf(stderr, "bench_slide: %s\n", err);
            return 1;
        }
        w_e2e = fmin(w_e2e, now() - t0);
        c_e2e = fmin(c_e2e, cpu() - c0);
        char first[1100];
        snprintf(first, sizeof first, "%s/frame_%05d.png", dir, 1);
        bytes0 = file_size(first);
        remove_tree(dir);
        mkdir(dir, 0777);

        /* Render only: frames from the start (the kept layer rebuilt). */
        kick_scene_free(&sc);
        kick_scene_init(&sc, title, &run, 1, err, sizeof err);
        t0 = now();
        c0 = cpu();
        for (size_t k = 0; k < n; k++)
            kick_scene_render(&sc, KICK_VIEW_SLIDE, 0, k, buf, err, sizeof err);
        w_ren = fmin(w_ren, now() - t0);
        c_ren = fmin(c_ren, cpu() - c0);

        /* Encode floor: the same number of frames encoded on as many
         * threads, straight from memory. */
        t0 = now();
        c0 = cpu();
        encode_floor(keep, KEEP, distinct, threads, W, H, 1, KICK_PNG_DEFAULT_FILTER, dir);
        w_enc = fmin(w_enc, now() - t0);
        c_enc = fmin(c_enc, cpu() - c0);
    }
    double t_floor1 = encode_floor(keep, KEEP, KEEP, 1, W, H, 1, KICK_PNG_DEFAULT_FILTER, dir) / KEEP;

    printf("slide %dx%d, %zu frames (%zu encoded, the rest of the hold copied), %d CPUs, "
           "%d encoder threads, level 1 (%s), filter UP; best of 3\n",
           W, H, n, distinct, threads, threads, KICK_HAVE_ISAL ? "ISA-L's igzip" : "zlib");
    printf("  end to end (render + encode + write): %6.1f frames/s  %.2f s, CPU %.1f ms/frame  (aim >= 60 frames/s)\n",
           n / w_e2e, w_e2e, 1000 * c_e2e / n);
    printf("  render only (draw + read back):       %6.1f frames/s  %.2f s, CPU %.1f ms/frame\n",
           n / w_ren, w_ren, 1000 * c_ren / n);
    printf("  encode floor (no render):             %6.1f frames/s  %.2f s, CPU %.1f ms/frame  (one thread: %.1f ms/frame)\n",
           n / w_enc, w_enc, 1000 * c_enc / n, 1000 * t_floor1);
    printf("  end to end / encode floor:            %6.2f x wall, %.2f x CPU  (aim <= 1.5)\n",
           w_e2e / w_enc, c_e2e / c_enc);
    printf("  first frame: %ld bytes\n", bytes0);

    /* Every picture of the run, as kick run writes them. */
    remove_tree(dir);
    mkdir(dir, 0777);
    double t0 = now(), c0 = cpu();
    if (kick_render_run("Benchmark: ten seconds of walking", &run, dir, NULL, err, sizeof err)) {
        fprintf(stderr, "bench_slide: %s\n", err);
        return 1;
    }
    double t_all = now() - t0, c_all = cpu() - c0;
    printf("  kick_render_run, every picture (4 x %zu frames + poster): %.2f s, CPU %.2f s, for "
           "%.1f s of walking (aim: well under 10 s)\n", n, t_all, c_all, tr.t_end);
    fflush(stdout);
    static const char *subs[] = {"walker", "phase", "angles", "slide"};
    for (int i = 0; i < 4; i++) {
        char sub[1100];
        snprintf(sub, sizeof sub, "%s/%s", dir, subs[i]);
        remove_tree(sub);
    }
    remove_tree(dir);
    mkdir(dir, 0777);

    /* Levels and filters on one mid-run frame. */
    static const struct {
        const char *name;
        enum kick_png_filter f;
    } filters[] = {{"NONE", KICK_PNG_FILTER_NONE}, {"SUB", KICK_PNG_FILTER_SUB},
                   {"UP", KICK_PNG_FILTER_UP}, {"PAETH", KICK_PNG_FILTER_PAETH},
                   {"ALL", KICK_PNG_FILTER_ALL}};
    static const int levels[] = {0, 1, 3, 6, 9};
    printf("  one frame, one thread: level x filter -> ms, bytes (%s)\n",
           KICK_HAVE_ISAL ? "levels 1-3 with NONE or UP through ISA-L's igzip, the rest zlib"
                          : "zlib");
    uint8_t *mid = keep[KEEP / 2];
    for (size_t li = 0; li < sizeof levels / sizeof levels[0]; li++) {
        printf("    level %d:", levels[li]);
        for (size_t fi = 0; fi < sizeof filters / sizeof filters[0]; fi++) {
            char path[1100];
            snprintf(path, sizeof path, "%s/one.png", dir);
            int reps = levels[li] >= 6 ? 1 : 3;
            double a = now();
            for (int r = 0; r < reps; r++)
                kick_png_write(path, mid, W, H, KICK_SCENE_CHANNELS, (size_t)W * KICK_SCENE_CHANNELS,
                               levels[li], filters[fi].f, err, sizeof err);
            double ms = 1000 * (now() - a) / reps;
            printf("  %s %.1f ms %ld B;", filters[fi].name, ms, file_size(path));
        }
        printf("\n");
    }
    fflush(stdout);
    remove_tree(dir);
    for (int i = 0; i < KEEP; i++)
        free(keep[i]);
    free(buf);
    kick_scene_free(&sc);
    synth_free(&tr);
    kick_render_shutdown();
    return 0;
}
