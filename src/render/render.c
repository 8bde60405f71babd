/* render.c - the public entry points: context, theme, font, and the frame
 * loops that stream pictures to the encoder threads (see render.h). */
#include "render/render.h"

#include <assert.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "kick_config.h"
#include "io/paths.h"
#include "media/encode.h"
#include "media/png.h"
#if KICK_HAVE_VIDEO
#include "media/video.h"
#endif
#include "render/gl.h"
#include "render/scene.h"
#include "render/text.h"

static struct kick_theme g_theme;
static int g_ready;

int kick_render_init(char *err, size_t errlen)
{
    if (g_ready)
        return 0;
    if (kick_gl_init(err, errlen))
        return -1;
    const char *dir = getenv("KICK_ASSETS");
    char path[1024];
    snprintf(path, sizeof path, "%s/theme.ini", dir && *dir ? dir : KICK_SOURCE_ROOT "/assets");
    char warn[512];
    if (kick_theme_load(&g_theme, path, warn, sizeof warn))
        fprintf(stderr, "kick: warning: %s\n", warn);
    kick_render_set_theme(&g_theme);
    if (kick_text_init(err, errlen)) {
        kick_gl_shutdown();
        return -1;
    }
    g_ready = 1;
    return 0;
}

void kick_render_shutdown(void)
{
    if (!g_ready)
        return;
    kick_text_shutdown();
    kick_gl_shutdown();
    kick_render_set_theme(NULL);
    g_ready = 0;
}

int kick_render_figure_png(kick_render_fn render, const void *desc, int w, int h,
                           int compression, const char *dir, const char *name, char *err,
                           size_t errlen)
{
    const int own = !kick_gl_ready();
    if (own && kick_render_init(err, errlen))
        return -1;
    int rc = -1;
    uint8_t *rgba = malloc((size_t)w * (size_t)h * 4);
    if (!rgba)
        snprintf(err, errlen, "out of memory");
    else if (render(desc, rgba, err, errlen) == 0) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, name);
        rc = kick_png_write(path, rgba, w, h, 4, (size_t)w * 4, compression,
                            KICK_PNG_DEFAULT_FILTER, err, errlen);
    }
    free(rgba);
    if (own)
        kick_render_shutdown();
    return rc;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

struct progress {
    const struct kick_render_status *st;
    const char *what;
    size_t done, total;
    double t0, last;
};

static void progress_show(struct progress *p, int final)
{
    if (!p->st || !p->st->progress)
        return;
    double t = now();
    if (!final && t - p->last < 0.25)
        return;
    p->last = t;
    double el = t - p->t0, fps = el > 0 ? p->done / el : 0;
    double left = fps > 0 ? (p->total - p->done) / fps : 0;
    fprintf(stderr, "\r%s: %zu/%zu frames, %.1f frames/s, %.0f s left   %s", p->what, p->done,
            p->total, fps, left, final ? "\n" : "");
    fflush(stderr);
}

static int stopped(const struct kick_render_status *st)
{
    return st && st->stop && *st->stop;
}

static int make_dir(const char *path, char *err, size_t errlen)
{
    if (mkdir(path, 0777) && errno != EEXIST) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

/* Runs one lesson slide shows at most (a lesson has at most 16). */
#define KICK_SLIDE_MAX_RUNS 16

static const char *view_dir(enum kick_view v) { return kick_picture_kind(v)->folder; }

/* One picture kind of a frame loop: PNG frames, a video, or both. */
struct picture {
    enum kick_view view;      /* what is drawn */
    int png;                  /* write frame_NNNNN.png */
    struct kick_video *video; /* append to this video, NULL: none */
};

/* Renders one picture into a free buffer and queues it (PATH: its PNG file,
 * NULL: none). 0, -1. */
static int emit(struct kick_scene *sc, struct kick_encoder *enc, enum kick_view v, size_t run,
                size_t frame, const char *path, struct kick_video *video, int level, char *err,
                size_t errlen)
{
    uint8_t *buf = kick_encoder_acquire(enc);
    if (!buf)
        return -1; /* an encoder failed; finish() tells why */
    if (kick_scene_render(sc, v, run, frame, buf, err, errlen)) {
        kick_encoder_release(enc, buf);
        return -1;
    }
    const struct kick_encode_job job = {.png_path = path, .w = sc->w, .h = sc->h,
                                        .channels = KICK_SCENE_CHANNELS, .level = level,
                                        .filter = KICK_PNG_DEFAULT_FILTER, .video = video};
    kick_encoder_submit_job(enc, buf, &job);
    return 0;
}

static int copy_file(const char *from, const char *to, char *err, size_t errlen)
{
    FILE *a = fopen(from, "rb");
    if (!a) {
        snprintf(err, errlen, "%s: %s", from, strerror(errno));
        return -1;
    }
    FILE *b = fopen(to, "wb");
    if (!b) {
        snprintf(err, errlen, "%s: %s", to, strerror(errno));
        fclose(a);
        return -1;
    }
    char buf[1 << 16];
    size_t n;
    int bad = 0;
    while ((n = fread(buf, 1, sizeof buf, a)) > 0)
        if (fwrite(buf, 1, n, b) != n) {
            bad = 1;
            break;
        }
    bad |= ferror(a);
    fclose(a);
    if (fclose(b) != 0 || bad) {
        snprintf(err, errlen, "%s: write failed: %s", to, strerror(errno));
        return -1;
    }
    return 0;
}

/* The hold's frames are the same picture as the first still frame: a hard
 * link to its file costs no space (a copy where the file system has none). */
static int hold_file(const char *from, const char *to, char *err, size_t errlen)
{
    if (link(from, to) == 0)
        return 0;
    return copy_file(from, to, err, errlen);
}

/* The PNG file of frame K of picture P: DIR/<view>/frame_NNNNN.png, or
 * straight in DIR when FLAT. */
static void frame_path(char *path, size_t len, const char *dir, int flat, enum kick_view v,
                       size_t k)
{
    if (flat)
        snprintf(path, len, "%s/" KICK_FILE_FRAME, dir, k + 1);
    else
        snprintf(path, len, "%s/%s/" KICK_FILE_FRAME, dir, view_dir(v), k + 1);
}

/* The frame loop shared by both entry points. PICS lists what each frame
 * writes: PNGs into DIR/<folder>/ (straight into DIR when FLAT), frames of a
 * video, or both; STILLS the stills, each written once as DIR/<its file> (io/paths.h). */
static int run_frames(struct kick_scene *sc, const struct picture *pics, size_t npics, int flat,
                      const enum kick_view *stills, size_t nstills, const char *dir, int level,
                      const struct kick_render_status *st, const char *what, char *err,
                      size_t errlen)
{
    char path[1024];
    for (size_t i = 0; i < npics && !flat; i++) {
        if (!pics[i].png)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, view_dir(pics[i].view));
        if (make_dir(path, err, errlen))
            return -1;
    }
    struct kick_encoder *enc =
        kick_encoder_new(0, 0, (size_t)sc->w * sc->h * KICK_SCENE_CHANNELS, err, errlen);
    if (!enc)
        return -1;
    struct progress pr = {st, what, 0, sc->n_frames * npics + nstills, now(), 0};
    int rc = 0;
    err[0] = 0;
    for (size_t i = 0; i < nstills && rc == 0; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, kick_picture_kind(stills[i])->file);
        if (emit(sc, enc, stills[i], 0, 0, path, NULL, level, err, errlen))
            rc = -1;
        pr.done++;
    }
    /* Once every run has ended the pictures no longer change: the first such
     * frame is rendered, the rest of the hold are links to its files and
     * repeats of it in the videos. */
    size_t still = 0;
    for (size_t i = 0; i < sc->n; i++)
        if (sc->tracks[i].n_clock > still)
            still = sc->tracks[i].n_clock;
    size_t rendered = still < sc->n_frames ? still + 1 : sc->n_frames;
    for (size_t k = 0; k < rendered && rc == 0; k++) {
        if (stopped(st)) {
            rc = 1;
            break;
        }
        for (size_t i = 0; i < npics && rc == 0; i++) {
            frame_path(path, sizeof path, dir, flat, pics[i].view, k);
            if (emit(sc, enc, pics[i].view, 0, k, pics[i].png ? path : NULL, pics[i].video,
                     level, err, errlen))
                rc = -1;
            pr.done++;
        }
        progress_show(&pr, 0);
    }
    for (size_t i = 0; i < npics && rc == 0; i++)
        kick_encoder_repeat(enc, pics[i].video, sc->n_frames - rendered);
    char eerr[512] = "";
    if (kick_encoder_finish(enc, eerr, sizeof eerr) && rc != -1) {
        rc = -1;
        snprintf(err, errlen, "%s", eerr);
    } else if (rc == -1 && !err[0]) {
        snprintf(err, errlen, "%s", eerr[0] ? eerr : "rendering failed");
    }
    for (size_t k = rendered; k < sc->n_frames && rc == 0; k++) {
        if (stopped(st)) {
            rc = 1;
            break;
        }
        for (size_t i = 0; i < npics && rc == 0; i++) {
            if (pics[i].png) {
                char from[1024];
                frame_path(from, sizeof from, dir, flat, pics[i].view, still);
                frame_path(path, sizeof path, dir, flat, pics[i].view, k);
                if (hold_file(from, path, err, errlen))
                    rc = -1;
            }
            pr.done++;
        }
        progress_show(&pr, 0);
    }
    if (rc == 0 && stopped(st))
        rc = 1;
    progress_show(&pr, 1);
    return rc;
}

/* The video formats PICTURES asks for, as enum kick_video_format bits. */
static unsigned video_formats(unsigned pictures)
{
    return (pictures & KICK_PIC_MP4 ? 1u : 0u) | (pictures & KICK_PIC_WEBM ? 2u : 0u) |
           (pictures & KICK_PIC_GIF ? 4u : 0u);
}

/* Opens DIR/slide.mp4 ... for the scene (NULL in *V when PICTURES asks for
 * none). 0, or -1 with a message. */
static int open_videos(const struct kick_scene *sc, const struct kick_params *p,
                       const char *dir, struct kick_video **v, char *err, size_t errlen)
{
    *v = NULL;
    unsigned formats = video_formats(p->render.pictures);
    if (!formats || !dir)
        return 0;
#if KICK_HAVE_VIDEO
    const struct kick_video_spec spec = {.width = sc->w, .height = sc->h, .fps = sc->fps,
                                         .gif_width = p->render.gif_width,
                                         .gif_fps = p->render.gif_fps};
    static_assert(KICK_VIDEO_MP4 == 1u && KICK_VIDEO_WEBM == 2u && KICK_VIDEO_GIF == 4u,
                  "video_formats() spells the formats' bits");
    *v = kick_video_open(dir, KICK_NAME_SLIDE_VIDEO, formats, &spec, err, errlen);
    return *v ? 0 : -1;
#else
    (void)sc;
    snprintf(err, errlen, "render.pictures asks for a video, but this kick was built without "
                          "video: `meson setup build -Dvideo=enabled --reconfigure`");
    return -1;
#endif
}

/* Completes the videos after a frame loop that returned RC (0: finish
 * them, else throw them away). The loop's RC, or -1 when finishing failed. */
static int close_videos(struct kick_video *v, int rc, char *err, size_t errlen)
{
    if (!v)
        return rc;
#if KICK_HAVE_VIDEO
    if (rc != 0) {
        kick_video_abort(v);
        return rc;
    }
    return kick_video_finish(v, err, errlen) ? -1 : 0;
#else
    (void)err;
    (void)errlen;
    return rc;
#endif
}

int kick_render_run(const char *lesson_title, const struct kick_render_run_input *run,
                    const char *dir, const struct kick_render_status *st, char *err,
                    size_t errlen)
{
    if (!g_ready) {
        snprintf(err, errlen, "kick_render_init was not called");
        return -1;
    }
    if (!run || !run->params) {
        snprintf(err, errlen, "no run to render");
        return -1;
    }
    struct kick_scene sc;
    if (kick_scene_init(&sc, lesson_title, run, 1, err, errlen))
        return -1;
    unsigned pics = run->params->render.pictures;
    struct kick_video *video = NULL;
    if (open_videos(&sc, run->params, dir, &video, err, errlen)) {
        kick_scene_free(&sc);
        return -1;
    }
    struct picture views[KICK_VIEW_COUNT];
    enum kick_view stills[KICK_VIEW_COUNT];
    size_t nv = 0, ns = 0;
    for (int v = 0; v < KICK_VIEW_COUNT; v++) {
        const struct kick_picture_kind *k = kick_picture_kind((enum kick_view)v);
        /* the videos are of the slide: it is drawn for them even when its
         * PNG frames are not asked for */
        const int want = (pics & k->bit) != 0, for_video = k->view == KICK_VIEW_SLIDE && video;
        if (!want && !for_video)
            continue;
        if (k->still)
            stills[ns++] = k->view;
        else
            views[nv++] = (struct picture){k->view, want, for_video ? video : NULL};
    }
    int rc = 0;
    if (nv || ns)
        rc = run_frames(&sc, views, nv, 0, stills, ns, dir, run->params->render.compression, st,
                        run->name ? run->name : "run", err, errlen);
    rc = close_videos(video, rc, err, errlen);
    kick_scene_free(&sc);
    return rc;
}

int kick_render_lesson(const char *lesson_title, const struct kick_render_run_input *runs,
                       size_t n, const char *frames_dir, const char *video_dir,
                       const struct kick_render_status *st, char *err, size_t errlen)
{
    if (!g_ready) {
        snprintf(err, errlen, "kick_render_init was not called");
        return -1;
    }
    /* Runs that draw no pictures are left out (a run for a sweep only). */
    struct kick_render_run_input shown[KICK_SLIDE_MAX_RUNS];
    size_t m = 0;
    for (size_t i = 0; i < n && m < KICK_SLIDE_MAX_RUNS; i++)
        if (runs[i].params && kick_params_draws(runs[i].params))
            shown[m++] = runs[i];
    if (m == 0)
        return 0;
    struct kick_scene sc;
    if (kick_scene_init(&sc, lesson_title, shown, m, err, errlen))
        return -1;
    struct kick_video *video = NULL;
    if (open_videos(&sc, shown[0].params, video_dir, &video, err, errlen)) {
        kick_scene_free(&sc);
        return -1;
    }
    const struct picture pic = {KICK_VIEW_SLIDE, frames_dir != NULL, video};
    int rc = 0;
    if (pic.png || pic.video)
        rc = run_frames(&sc, &pic, 1, 1, NULL, 0, frames_dir, shown[0].params->render.compression,
                        st, "slide", err, errlen);
    rc = close_videos(video, rc, err, errlen);
    kick_scene_free(&sc);
    return rc;
}

int kick_render_lesson_slide(const char *lesson_title, const struct kick_render_run_input *runs,
                             size_t n, const char *dir, const struct kick_render_status *st,
                             char *err, size_t errlen)
{
    return kick_render_lesson(lesson_title, runs, n, dir, NULL, st, err, errlen);
}
