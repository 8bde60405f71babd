/* bench_video.c - slide videos straight from the renderer against PNG frames
 * and the ffmpeg command line.
 *
 * Prints (asserts nothing), for a 1920x1080 slide of a few seconds of
 * walking (about 176 frames, as in issue 11):
 *   A. kick_render_run with render.pictures = mp4 gif: frames rendered and
 *      handed to libavcodec in memory, slide.mp4 and slide.gif written;
 *   B. kick_render_run with render.pictures = slide (the PNG frames), then
 *      the ffmpeg command line makes an MP4 and a GIF of them (its usual
 *      recipes: libx264 yuv420p +faststart; fps, scale, palettegen and
 *      paletteuse for the GIF);
 * both times and B / A (aim >= 1.5). Also A with one video at a time and
 * the sizes of the files; and
 *   C. one of B's frames turned into the videos' yuv420p (BT.709 limited
 *      range) by kick_video_yuv420 against libswscale's sws_scale with the
 *      flags kick used before (bilinear, accurate rounding, full-chroma
 *      input), from RGBA and from RGB: ms a frame, best of 5 rounds of 20.
 * B needs Debian's `ffmpeg` package; without it the comparison is skipped
 * and says so. The machine is shared: each figure is
 * the best of two tries.
 */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <libavutil/imgutils.h>
#include <libswscale/swscale.h>

#include "media/png.h"
#include "media/video.h"
#include "render/render.h"
#include "synth.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static long file_size(const char *path)
{
    struct stat st;
    return stat(path, &st) ? -1 : (long)st.st_size;
}

/* Empties DIR (one level of subfolders). */
static void clear_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    char path[2048];
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (unlink(path)) {
            clear_dir(path);
            rmdir(path);
        }
    }
    closedir(d);
}

/* Part C: ms a frame to yuv420p of PIXELS (W x H, CH bytes a pixel), by
 * kick (*MINE) and by sws_scale (*SWS); -1 if it could not be set up. */
static int convert_times(const uint8_t *pixels, int w, int h, int ch, double *mine, double *sws)
{
    uint8_t *planes[4];
    int linesize[4];
    if (av_image_alloc(planes, linesize, w, h, AV_PIX_FMT_YUV420P, 32) < 0)
        return -1;
    struct SwsContext *c =
        sws_getContext(w, h, ch == 4 ? AV_PIX_FMT_RGBA : AV_PIX_FMT_RGB24, w, h,
                       AV_PIX_FMT_YUV420P, SWS_BILINEAR | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INP,
                       NULL, NULL, NULL);
    if (!c) {
        av_freep(&planes[0]);
        return -1;
    }
    const int *bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(c, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    const uint8_t *src[4] = {pixels, NULL, NULL, NULL};
    const int stride[4] = {w * ch, 0, 0, 0};
    *mine = *sws = INFINITY;
    for (int round = 0; round < 5; round++) {
        double t0 = now();
        for (int i = 0; i < 20; i++)
            kick_video_yuv420(pixels, ch, (size_t)w * ch, w, h, planes, linesize);
        *mine = fmin(*mine, (now() - t0) / 20 * 1e3);
        t0 = now();
        for (int i = 0; i < 20; i++)
            sws_scale(c, src, stride, 0, h, planes, linesize);
        *sws = fmin(*sws, (now() - t0) / 20 * 1e3);
    }
    sws_freeContext(c);
    av_freep(&planes[0]);
    return 0;
}

static int have_ffmpeg(void)
{
    return system("ffmpeg -version >/dev/null 2>&1") == 0;
}

/* One kick_render_run into DIR with PICTURES; seconds, or -1. */
static double render(struct kick_params *p, const struct kick_render_run_input *run,
                     unsigned pictures, const char *dir)
{
    char err[512];
    clear_dir(dir);
    p->render.pictures = pictures;
    double t0 = now();
    if (kick_render_run("Benchmark: a slide as video", run, dir, NULL, err, sizeof err)) {
        fprintf(stderr, "bench_video: %s\n", err);
        return -1;
    }
    return now() - t0;
}

int main(void)
{
    char err[512];
    if (kick_render_init(err, sizeof err)) {
        fprintf(stderr, "bench_video: %s\n", err);
        return 1;
    }
    struct kick_params p;
    synth_params(&p, 1920, 1080, 30, 1);
    struct kick_trajectory tr;
    /* 13 steps of 0.36 s and the fall: 146 frames + 30 of hold = 176 */
    synth_walk(&tr, &p, &(struct synth_opts){13, 0.36, 0, 0});
    const struct kick_render_run_input run = {"walk", &p, &tr, NULL};
    char dir[] = "/tmp/kick-bench-video-XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    char mp4[2048], gif[2048], cmd[8192];
    snprintf(mp4, sizeof mp4, "%s/slide.mp4", dir);
    snprintf(gif, sizeof gif, "%s/slide.gif", dir);

    double a = INFINITY, a_mp4 = INFINITY, a_gif = INFINITY, b_png = INFINITY;
    double b_mp4 = INFINITY, b_gif = INFINITY;
    long a_mp4_bytes = 0, a_gif_bytes = 0, b_mp4_bytes = 0, b_gif_bytes = 0, png_bytes = 0;
    int ffmpeg = have_ffmpeg();
    for (int rep = 0; rep < 2; rep++) {
        double t = render(&p, &run, KICK_PIC_MP4 | KICK_PIC_GIF, dir);
        if (t < 0)
            return 1;
        a = fmin(a, t);
        a_mp4_bytes = file_size(mp4);
        a_gif_bytes = file_size(gif);
        if ((t = render(&p, &run, KICK_PIC_MP4, dir)) < 0)
            return 1;
        a_mp4 = fmin(a_mp4, t);
        if ((t = render(&p, &run, KICK_PIC_GIF, dir)) < 0)
            return 1;
        a_gif = fmin(a_gif, t);

        if ((t = render(&p, &run, KICK_PIC_SLIDE, dir)) < 0)
            return 1;
        b_png = fmin(b_png, t);
        snprintf(cmd, sizeof cmd, "du -sb %s/slide > %s/du.txt", dir, dir);
        if (system(cmd) == 0) {
            snprintf(cmd, sizeof cmd, "%s/du.txt", dir);
            FILE *f = fopen(cmd, "r");
            if (f && fscanf(f, "%ld", &png_bytes) != 1)
                png_bytes = 0;
            if (f)
                fclose(f);
        }
        if (!ffmpeg)
            continue;
        snprintf(cmd, sizeof cmd,
                 "ffmpeg -nostdin -y -loglevel error -framerate 30 -i %s/slide/frame_%%05d.png "
                 "-c:v libx264 -pix_fmt yuv420p -movflags +faststart %s/cli.mp4",
                 dir, dir);
        double t0 = now();
        if (system(cmd)) {
            fprintf(stderr, "bench_video: failed: %s\n", cmd);
            return 1;
        }
        b_mp4 = fmin(b_mp4, now() - t0);
        snprintf(cmd, sizeof cmd,
                 "ffmpeg -nostdin -y -loglevel error -framerate 30 -i %s/slide/frame_%%05d.png "
                 "-vf \"fps=15,scale=960:-1:flags=lanczos,split[a][b];[a]palettegen[p];"
                 "[b][p]paletteuse\" %s/cli.gif",
                 dir, dir);
        t0 = now();
        if (system(cmd)) {
            fprintf(stderr, "bench_video: failed: %s\n", cmd);
            return 1;
        }
        b_gif = fmin(b_gif, now() - t0);
        snprintf(cmd, sizeof cmd, "%s/cli.mp4", dir);
        b_mp4_bytes = file_size(cmd);
        snprintf(cmd, sizeof cmd, "%s/cli.gif", dir);
        b_gif_bytes = file_size(cmd);
    }
    /* C: a frame of the slide B wrote, to yuv420p */
    double c_mine[2] = {-1, -1}, c_sws[2] = {-1, -1};
    uint8_t *rgb = NULL;
    int fw = 0, fh = 0;
    snprintf(cmd, sizeof cmd, "%s/slide/frame_00100.png", dir);
    if (kick_png_read(cmd, &rgb, &fw, &fh, err, sizeof err) == 0) {
        uint8_t *rgba = malloc((size_t)4 * fw * fh);
        if (rgba) {
            for (size_t i = 0; i < (size_t)fw * fh; i++) {
                memcpy(rgba + 4 * i, rgb + 3 * i, 3);
                rgba[4 * i + 3] = 255;
            }
            if (convert_times(rgba, fw, fh, 4, &c_mine[0], &c_sws[0])
                || convert_times(rgb, fw, fh, 3, &c_mine[1], &c_sws[1]))
                c_mine[0] = -1;
        }
        free(rgba);
        free(rgb);
    } else {
        fprintf(stderr, "bench_video: %s\n", err);
    }
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
    printf("slide 1920x1080 at 30 frames/s, %.2f s of walking, %ld CPUs; best of 2\n", tr.t_end,
           ncpu);
    printf("  A. frames -> mp4 + gif in one run (libavcodec):  %6.2f s   (mp4 %ld kB, gif %ld kB)\n",
           a, a_mp4_bytes / 1024, a_gif_bytes / 1024);
    printf("     mp4 alone %.2f s, gif alone %.2f s\n", a_mp4, a_gif);
    printf("  B. PNG frames (%ld kB) %.2f s", png_bytes / 1024, b_png);
    if (ffmpeg) {
        double b = b_png + b_mp4 + b_gif;
        printf(" + ffmpeg mp4 %.2f s (%ld kB) + ffmpeg gif %.2f s (%ld kB) = %6.2f s\n", b_mp4,
               b_mp4_bytes / 1024, b_gif, b_gif_bytes / 1024, b);
        printf("  B / A = %.2f  (aim >= 1.5)\n", b / a);
    } else {
        printf("\n  no `ffmpeg` on PATH (Debian's ffmpeg package): the comparison with the "
               "command line is skipped\n");
    }
    if (c_mine[0] >= 0)
        printf("  C. a frame to yuv420p: kick_video_yuv420 %.2f ms (RGBA), %.2f ms (RGB); "
               "sws_scale %.2f ms, %.2f ms: %.1fx, %.1fx\n",
               c_mine[0], c_mine[1], c_sws[0], c_sws[1], c_sws[0] / c_mine[0],
               c_sws[1] / c_mine[1]);
    else
        printf("  C. skipped: no frame to convert\n");
    clear_dir(dir);
    rmdir(dir);
    synth_free(&tr);
    kick_render_shutdown();
    return 0;
}
