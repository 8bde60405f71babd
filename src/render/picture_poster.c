/* picture_poster.c - the poster, one still of one run: the title bar, a
 * line saying why the run ended and how far it went, a chronophotograph of
 * its poses at round intervals over its whole path, and its phase portrait
 * and angle plot drawn whole. */
#include "render/picture.h"

#include <math.h>
#include <stdio.h>

#include "io/paths.h"

/* The title bar, the summary line, the chronophotograph over the plots. */
static void layout_poster(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    kick_picture_still_layout(sc, L, 0.46, &L->walker, &L->phase, &L->angles);
}

/* The chronophotograph's poses of run RUN on WV: their count into *N and
 * the time between them (s), a 1-2-5 step of the labels' time unit, about
 * one every 0.3 leg lengths of progress. */
static double chrono_interval(const struct kick_scene *sc, size_t run,
                              const struct kick_walker_view *wv, int *n_out)
{
    const double s = kick_scene_scale(sc);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    const size_t last = tr->n_samples - 1;
    const double t_end = tr->samples[last].t / tk->t_unit; /* in the labels' units */
    double dist_px = fabs(tr->samples[last].hip_x - tr->samples[0].hip_x) * wv->scale;
    double spacing = fmax(0.3 * sc->l_max * wv->scale, 36 * s);
    int n = (int)lround(dist_px / spacing) + 1;
    if (n < 4) n = 4;
    if (n > 40) n = 40;
    double interval = t_end / (n - 1);
    /* A round interval reads better. */
    if (interval > 0) {
        double e = pow(10, floor(log10(interval))), f = interval / e;
        interval = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * e;
        n = (int)floor(t_end / interval + 1e-9) + 1;
        if (n > 60) n = 60;
    }
    *n_out = n;
    return interval * tk->t_unit;
}

void kick_scene_poster_caption(const struct kick_scene *sc, size_t run, char *buf, size_t len)
{
    struct kick_walker_view wv;
    kick_scene_walker_view(sc, KICK_VIEW_POSTER, run, 0, &wv);
    int n;
    const double shown = chrono_interval(sc, run, &wv, &n) / sc->tracks[run].t_unit;
    char iv[32];
    kick_picture_number(iv, sizeof iv, shown, shown < 0.1 ? 3 : 2);
    snprintf(buf, len, "a pose every %s %s, earlier ones fainter; footprints mark heel strikes",
             iv, kick_scene_unit(sc, run, KICK_Q_TIME));
}

static void draw_poster_chrono(struct kick_canvas *c, const struct kick_scene *sc, size_t run)
{
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    struct kick_walker_view wv;
    kick_scene_walker_view(sc, KICK_VIEW_POSTER, run, 0, &wv);
    size_t last = tr->n_samples - 1;
    double t_end = tr->samples[last].t;
    kick_walker_ground(c, &wv, th);
    kick_walker_floor(c, &wv, th, s, tr, INFINITY, 1);
    kick_walker_trail(c, &wv, th, s, tr->samples, 0, last, 0);
    /* Poses at equal time intervals, earlier ones fainter. */
    int n;
    const double interval = chrono_interval(sc, run, &wv, &n);
    struct kick_pose_style ps;
    kick_scene_pose_style(sc, &ps);
    ps.mark_actuated = 0;
    for (int i = 0; i < n; i++) {
        double t = i * interval;
        size_t j = kick_picture_last_at(tr->samples, tr->n_samples, t);
        ps.faint = n > 1 ? 0.82 * (1.0 - (double)i / (n - 1)) : 0;
        kick_walker_pose(c, &wv, th, s, &tk->in.params->model, &tr->samples[j], &ps);
    }
    if (t_end > (n - 1) * interval + 1e-9) {
        ps.faint = 0;
        kick_walker_pose(c, &wv, th, s, &tk->in.params->model, &tr->samples[last], &ps);
    }
    char caption[160];
    kick_scene_poster_caption(sc, run, caption, sizeof caption);
    kick_text_draw(c, KICK_FACE_REGULAR, th->font.legend * s, wv.r.x + 10 * s,
                   wv.r.y + wv.r.h - 10 * s, KICK_LEFT, KICK_BOTTOM, th->color.muted, caption, NULL);
}

void kick_scene_poster_summary(const struct kick_scene *sc, size_t run, char *buf, size_t n)
{
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    double t_end = tr->samples[tr->n_samples - 1].t;
    /* Scaled: distances in l0, time in sqrt(l0/g), speeds in sqrt(g l0). */
    double l0 = tk->l_unit;
    double v_unit = tk->scaled ? l0 / tk->t_unit : 1;
    char d[32], v[32], te[32];
    kick_picture_number(d, sizeof d, tr->distance / l0, 2);
    kick_picture_number(te, sizeof te, t_end / tk->t_unit, 2);
    kick_picture_number(v, sizeof v, t_end > 0 ? tr->distance / t_end / v_unit : 0, 2);
    char why[300];
    kick_picture_reason(sc, run, why, sizeof why);
    snprintf(buf, n, "%s  \u00b7  %zu heel strike%s, %s %s in %s %s (%s %s)", why, tr->n_strikes,
             tr->n_strikes == 1 ? "" : "s", d, kick_scene_unit(sc, run, KICK_Q_LENGTH), te,
             kick_scene_unit(sc, run, KICK_Q_TIME), v, kick_scene_unit(sc, run, KICK_Q_SPEED));
}

static void draw_poster(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                        enum kick_pass pass)
{
    (void)frame;
    (void)pass;
    struct kick_layout L;
    kick_scene_layout(sc, KICK_VIEW_POSTER, run, &L);
    kick_picture_title(c, sc, &L.title, kick_picture_run_name(sc, run), 0);
    char sum[600];
    kick_scene_poster_summary(sc, run, sum, sizeof sum);
    double s = kick_scene_scale(sc);
    kick_text_fit(c, KICK_FACE_REGULAR, sc->th->font.label * s, L.header.x,
                  L.header.y + L.header.h * 0.5, KICK_LEFT, KICK_MIDDLE,
                  sc->tracks[run].in.tr->outcome == KICK_OUTCOME_WALKING ? sc->th->color.text
                                                                         : sc->th->color.fall,
                  sum, L.header.w);
    draw_poster_chrono(c, sc, run);
    kick_picture_phase_panel(c, sc, KICK_VIEW_POSTER, run, 0, KICK_PASS_FULL);
    kick_picture_angles_panel(c, sc, KICK_VIEW_POSTER, run, 0, KICK_PASS_FULL);
}

const struct kick_picture_kind kick_picture_poster_kind = {
    .view = KICK_VIEW_POSTER, .name = "poster", .bit = KICK_PIC_POSTER, .folder = NULL,
    .file = KICK_FILE_POSTER, .base = -1, .still = 1, .layout = layout_poster,
    .draw = draw_poster,
};
