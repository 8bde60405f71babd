/* render.c - the public entry points: context, theme, font, and the frame
 * loops that stream pictures to the encoder threads (see render.h). */
#include "render/render.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "kick_config.h"
#include "render/encode.h"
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

static const char *view_dir(enum kick_view v) { return kick_picture_kind(v)->folder; }

/* Renders one picture into a free buffer and queues it. 0, -1. */
static int emit(struct kick_scene *sc, struct kick_encoder *enc, enum kick_view v, size_t run,
                size_t frame, const char *path, int level, char *err, size_t errlen)
{
    uint8_t *buf = kick_encoder_acquire(enc);
    if (!buf)
        return -1; /* an encoder failed; finish() tells why */
    if (kick_scene_render(sc, v, run, frame, buf, err, errlen)) {
        kick_encoder_release(enc, buf);
        return -1;
    }
    kick_encoder_submit(enc, buf, path, sc->w, sc->h, KICK_SCENE_CHANNELS, level,
                        KICK_PNG_DEFAULT_FILTER);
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

/* The frame loop shared by both entry points. VIEWS lists what each frame
 * writes, into DIR/<folder>/ or straight into DIR when FLAT; STILLS the
 * stills, each written once as DIR/<name>.png. */
static int run_frames(struct kick_scene *sc, const enum kick_view *views, size_t nviews, int flat,
                      const enum kick_view *stills, size_t nstills, const char *dir, int level,
                      const struct kick_render_status *st, const char *what, char *err,
                      size_t errlen)
{
    char path[1024];
    for (size_t i = 0; i < nviews && !flat; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, view_dir(views[i]));
        if (make_dir(path, err, errlen))
            return -1;
    }
    struct kick_encoder *enc =
        kick_encoder_new(0, 0, (size_t)sc->w * sc->h * KICK_SCENE_CHANNELS, err, errlen);
    if (!enc)
        return -1;
    struct progress pr = {st, what, 0, sc->n_frames * nviews + nstills, now(), 0};
    int rc = 0;
    err[0] = 0;
    for (size_t i = 0; i < nstills && rc == 0; i++) {
        snprintf(path, sizeof path, "%s/%s.png", dir, kick_picture_kind(stills[i])->name);
        if (emit(sc, enc, stills[i], 0, 0, path, level, err, errlen))
            rc = -1;
        pr.done++;
    }
    /* Once every run has ended the pictures no longer change: the first such
     * frame is rendered, the rest of the hold are copies of its files. */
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
        for (size_t i = 0; i < nviews && rc == 0; i++) {
            if (flat)
                snprintf(path, sizeof path, "%s/frame_%05zu.png", dir, k + 1);
            else
                snprintf(path, sizeof path, "%s/%s/frame_%05zu.png", dir, view_dir(views[i]), k + 1);
            if (emit(sc, enc, views[i], 0, k, path, level, err, errlen))
                rc = -1;
            pr.done++;
        }
        progress_show(&pr, 0);
    }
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
        for (size_t i = 0; i < nviews && rc == 0; i++) {
            char from[1024];
            const char *vd = view_dir(views[i]);
            if (flat) {
                snprintf(from, sizeof from, "%s/frame_%05zu.png", dir, still + 1);
                snprintf(path, sizeof path, "%s/frame_%05zu.png", dir, k + 1);
            } else {
                snprintf(from, sizeof from, "%s/%s/frame_%05zu.png", dir, vd, still + 1);
                snprintf(path, sizeof path, "%s/%s/frame_%05zu.png", dir, vd, k + 1);
            }
            if (copy_file(from, path, err, errlen))
                rc = -1;
            pr.done++;
        }
        progress_show(&pr, 0);
    }
    if (rc == 0 && stopped(st))
        rc = 1;
    progress_show(&pr, 1);
    return rc;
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
    enum kick_view views[KICK_VIEW_COUNT], stills[KICK_VIEW_COUNT];
    size_t nv = 0, ns = 0;
    for (int v = 0; v < KICK_VIEW_COUNT; v++) {
        const struct kick_picture_kind *k = kick_picture_kind((enum kick_view)v);
        if (!(pics & k->bit))
            continue;
        if (k->still)
            stills[ns++] = k->view;
        else
            views[nv++] = k->view;
    }
    int rc = 0;
    if (nv || ns)
        rc = run_frames(&sc, views, nv, 0, stills, ns, dir, run->params->render.compression, st,
                        run->name ? run->name : "run", err, errlen);
    kick_scene_free(&sc);
    return rc;
}

int kick_render_lesson_slide(const char *lesson_title, const struct kick_render_run_input *runs,
                             size_t n, const char *dir, const struct kick_render_status *st,
                             char *err, size_t errlen)
{
    if (!g_ready) {
        snprintf(err, errlen, "kick_render_init was not called");
        return -1;
    }
    struct kick_scene sc;
    if (kick_scene_init(&sc, lesson_title, runs, n, err, errlen))
        return -1;
    const enum kick_view v = KICK_VIEW_SLIDE;
    int rc = run_frames(&sc, &v, 1, 1, NULL, 0, dir, runs[0].params->render.compression, st,
                        "slide", err, errlen);
    kick_scene_free(&sc);
    return rc;
}
