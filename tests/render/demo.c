/* demo.c - writes pictures of hand-made and simulated runs, to look at.
 *
 *   render_demo OUTDIR            a few frames of every view as PNG files
 *   render_demo OUTDIR --full     whole sequences through kick_render_run
 *   render_demo --crop IN X Y W H ZOOM OUT   a magnified piece of a PNG
 *
 * Not a test: a tool for whoever changes how the pictures look.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "media/png.h"
#include "lesson/lesson.h"
#include "render/render.h"
#include "render/scene.h"
#include "sim/sim.h"
#include "synth.h"

static void biped(struct kick_params *p)
{
    synth_params(p, 1920, 1080, 30, 4);
    p->run.dphi1 = -2.165;
    p->run.dphi2 = 0.0;
}

static void simplest(struct kick_params *p)
{
    synth_params(p, 1920, 1080, 30, 1);
    p->model.hip_mass = 1.0;
    p->model.foot_mass = 0.001;
    p->model.gravity = 1.0;
    p->model.slope = 0.009;
    p->impact.restitution = 0.0;
    p->events.max_step_time = 10.0;
    p->run.phi1 = 0.2;
    p->run.dphi1 = -0.2;
    p->run.phi2 = 0.2;
    p->run.dphi2 = 0.18;
    p->run.steps = 8;
    p->run.duration = 60.0;
}

static void kicked(struct kick_params *p)
{
    synth_params(p, 1920, 1080, 30, 2);
    p->model.hip_mass = 1.0;
    p->model.foot_mass = 0.1;
    p->actuation.profile = KICK_PROFILE_PULSE;
    p->actuation.amplitude = 0.08;
    p->actuation.delay = 0.05;
    p->actuation.width = 0.2;
    p->actuation.legs = KICK_LEGS_BOTH;
    p->run.phi1 = 0.05;
    p->run.dphi1 = -0.3;
    p->run.phi2 = 0.05;
    p->run.dphi2 = 0.0;
    p->run.steps = 8;
    p->run.duration = 15.0;
}

static int save(struct kick_scene *sc, enum kick_view v, size_t run, size_t frame,
                const char *path)
{
    static uint8_t *buf;
    static size_t cap;
    size_t need = (size_t)sc->w * sc->h * KICK_SCENE_CHANNELS;
    if (need > cap) {
        free(buf);
        buf = malloc(need);
        cap = need;
    }
    char err[512];
    if (kick_scene_render(sc, v, run, frame, buf, err, sizeof err) ||
        kick_png_write(path, buf, sc->w, sc->h, KICK_SCENE_CHANNELS,
                       (size_t)sc->w * KICK_SCENE_CHANNELS, 6, KICK_PNG_FILTER_SUB, err,
                       sizeof err)) {
        fprintf(stderr, "%s: %s\n", path, err);
        return -1;
    }
    printf("%s\n", path);
    return 0;
}

static void frames(const char *out, const char *title, const struct kick_render_run_input *in)
{
    struct kick_scene sc;
    char err[512], path[1024];
    if (kick_scene_init(&sc, title, in, 1, err, sizeof err)) {
        fprintf(stderr, "%s: %s\n", in->name, err);
        return;
    }
    /* A third of the way, the last clock frame, the last held frame, and
     * the middle of the second kick (when a leg extends). */
    size_t pick[4] = {sc.n_frames / 3, sc.tracks[0].n_clock - 1, sc.n_frames - 1, 0};
    int npick = 3, kicks = 0;
    for (size_t k = 0; k < sc.tracks[0].n_clock && npick == 3; k++) {
        const struct kick_sample *s = &in->tr->samples[kick_scene_sample(&sc, 0, k)];
        int ext = s->dl1 > 0.1 || s->dl2 > 0.1;
        if (ext && ++kicks > 15)
            pick[npick++] = k;
    }
    static const char *names[] = {"walker", "phase", "angles", "slide", "poster"};
    for (int v = 0; v <= KICK_VIEW_POSTER; v++)
        for (int i = 0; i < (v == KICK_VIEW_POSTER ? 1 : npick); i++) {
            snprintf(path, sizeof path, "%s/%s_%s_%zu.png", out, in->name, names[v], pick[i]);
            save(&sc, (enum kick_view)v, 0, pick[i], path);
        }
    kick_scene_free(&sc);
}

static int crop(char **a)
{
    uint8_t *img;
    int w, h;
    char err[512];
    if (kick_png_read(a[0], &img, &w, &h, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    int x0 = atoi(a[1]), y0 = atoi(a[2]), cw = atoi(a[3]), ch = atoi(a[4]), z = atoi(a[5]);
    if (z < 1) z = 1;
    uint8_t *out = malloc((size_t)cw * z * ch * z * 3);
    for (int y = 0; y < ch * z; y++)
        for (int x = 0; x < cw * z; x++) {
            int sx = x0 + x / z, sy = y0 + y / z;
            uint8_t *d = out + ((size_t)y * cw * z + x) * 3;
            if (sx < 0 || sy < 0 || sx >= w || sy >= h)
                d[0] = d[1] = d[2] = 128;
            else
                memcpy(d, img + ((size_t)sy * w + sx) * 3, 3);
        }
    int rc = kick_png_write(a[6], out, cw * z, ch * z, 3, (size_t)cw * z * 3, 6,
                            KICK_PNG_FILTER_SUB, err, sizeof err);
    free(img);
    free(out);
    return rc ? 1 : 0;
}

int main(int argc, char **argv)
{
    if (argc == 9 && strcmp(argv[1], "--crop") == 0)
        return crop(argv + 2);
    if (argc < 2) {
        fprintf(stderr, "usage: %s OUTDIR [--full]\n", argv[0]);
        return 2;
    }
    const char *out = argv[1];
    int full = argc > 2 && strcmp(argv[2], "--full") == 0;
    mkdir(out, 0777);
    char err[512];
    if (kick_render_init(err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    struct kick_params pw, pf, pa, pb, pg, pk;
    synth_params(&pw, 1920, 1080, 30, 4);
    pf = pw;
    pa = pw;
    struct kick_trajectory tw, tf, ta, tb, tg, tk;
    synth_walk(&tw, &pw, &(struct synth_opts){8, 0.36, 0, 0});
    synth_walk(&tf, &pf, &(struct synth_opts){3, 0.36, 0, 1});
    pa.actuation.profile = KICK_PROFILE_PULSE;
    pa.actuation.amplitude = 0.08;
    synth_walk(&ta, &pa, &(struct synth_opts){6, 0.36, 0.08, 0});
    biped(&pb);
    simplest(&pg);
    kicked(&pk);
    struct kick_sim_options so = {.sample_dt = kick_sample_dt(&pb), .record_samples = 1};
    kick_simulate(&pb, &so, &tb);
    so.sample_dt = kick_sample_dt(&pg);
    kick_simulate(&pg, &so, &tg);
    so.sample_dt = kick_sample_dt(&pk);
    kick_simulate(&pk, &so, &tk);
    struct kick_render_run_input runs[] = {
        {"synthetic", &pw, &tw, NULL}, {"synthetic-fall", &pf, &tf, NULL}, {"synthetic-kick", &pa, &ta, NULL},
        {"paper-biped", &pb, &tb, NULL}, {"simplest-walker", &pg, &tg, NULL}, {"hip-heavy-kicked", &pk, &tk, NULL},
    };
    size_t n = sizeof runs / sizeof runs[0];
    for (size_t i = 0; i < n; i++)
        printf("%s: %zu samples, %zu strikes, %s: %s\n", runs[i].name, runs[i].tr->n_samples,
               runs[i].tr->n_strikes, runs[i].tr->outcome == KICK_OUTCOME_WALKING ? "walking" : "ended",
               runs[i].tr->reason);
    const char *title = "Lesson 1: does a kick keep the biped walking?";
    if (!full) {
        for (size_t i = 0; i < n; i++)
            frames(out, title, &runs[i]);
        struct kick_scene sc;
        const struct kick_render_run_input two[] = {runs[0], runs[2]};
        if (!kick_scene_init(&sc, title, two, 2, err, sizeof err)) {
            char path[1024];
            snprintf(path, sizeof path, "%s/lesson_slide_%zu.png", out, sc.n_frames / 2);
            save(&sc, KICK_VIEW_SLIDE, 0, sc.n_frames / 2, path);
            kick_scene_free(&sc);
        }
        const struct kick_render_run_input three[] = {runs[3], runs[4], runs[5]};
        if (!kick_scene_init(&sc, title, three, 3, err, sizeof err)) {
            char path[1024];
            snprintf(path, sizeof path, "%s/lesson3_slide_%zu.png", out, sc.n_frames / 4);
            save(&sc, KICK_VIEW_SLIDE, 0, sc.n_frames / 4, path);
            kick_scene_free(&sc);
        }
    } else {
        struct kick_render_status st = {NULL, 1};
        for (size_t i = 0; i < n; i++) {
            char dir[1024];
            snprintf(dir, sizeof dir, "%s/%s", out, runs[i].name);
            mkdir(dir, 0777);
            if (kick_render_run(title, &runs[i], dir, &st, err, sizeof err) != 0)
                fprintf(stderr, "%s: %s\n", runs[i].name, err);
        }
        char dir[1024];
        snprintf(dir, sizeof dir, "%s/lesson", out);
        mkdir(dir, 0777);
        if (kick_render_lesson_slide(title, runs + 3, 3, dir, &st, err, sizeof err) != 0)
            fprintf(stderr, "lesson: %s\n", err);
    }
    kick_render_shutdown();
    return 0;
}
