/* picture_phase.c - the phase portrait: each leg's angle against its rate,
 * the curves growing frame by frame in the kept picture (scene.h: passes),
 * the state as a dot on each. Its panel is also the slide's and the
 * poster's. */
#include "render/picture.h"

#include <stdio.h>

#include "io/paths.h"

static void layout_phase(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    L->phase = kick_picture_single_panel(sc, L, 0);
}

void kick_scene_phase_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                           struct kick_plot *p)
{
    struct kick_layout L;
    kick_scene_layout(sc, v, run, &L);
    size_t n;
    const struct kick_legend_item *leg = kick_picture_plot_legend(sc->th, (int)v, &n);
    const struct kick_track *tk = &sc->tracks[run];
    static char yl[64];
    snprintf(yl, sizeof yl, "\u03c6\u0307 (%s)", kick_scene_unit(sc, run, KICK_Q_RATE));
    kick_plot_layout(p, L.phase, tk->phi, tk->dphi, "\u03c6 (rad)", yl, leg, n, sc->th,
                     kick_scene_scale(sc));
}

void kick_picture_phase_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                              size_t run, size_t frame, enum kick_pass pass)
{
    const struct kick_theme *th = sc->th;
    struct kick_plot p;
    kick_scene_phase_plot(sc, v, run, &p);
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    double w = th->line.curve * p.s;
    const enum kick_curve k[2] = {KICK_CURVE_PHASE2, KICK_CURVE_PHASE1};
    const struct kick_color col[2] = {th->color.swing, th->color.stance};
    struct kick_curve_state *cs = kick_scene_curves(sc, v, run);
    size_t idx = kick_scene_sample(sc, run, frame);
    switch (pass) {
    case KICK_PASS_STATIC:
        kick_plot_frame(c, &p);
        break;
    case KICK_PASS_COMMIT:
        for (int i = 0; i < 2; i++)
            kick_curve_advance(c, &p, k[i], tr->samples, tr->n_samples, &cs[i], idx, w, col[i], th->color.strike);
        break;
    case KICK_PASS_DYNAMIC:
        for (int i = 0; i < 2; i++)
            kick_curve_tail(c, &p, &cs[i], w, col[i]);
        kick_picture_state_dots(c, &p, th, &tr->samples[idx], k, 7.5 * p.s);
        break;
    case KICK_PASS_FULL:
        kick_plot_frame(c, &p);
        for (int i = 0; i < 2; i++)
            kick_plot_curve(c, &p, k[i], tr->samples, tr->n_samples, 0, tr->n_samples - 1, w, col[i],
                            th->color.strike);
        break;
    }
}

static void draw_phase(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                       enum kick_pass pass)
{
    kick_picture_one_panel(c, sc, KICK_VIEW_PHASE, "Phase portrait", kick_picture_phase_panel, run,
                           frame, pass);
}

const struct kick_picture_kind kick_picture_phase_kind = {
    .view = KICK_VIEW_PHASE, .name = "phase", .bit = KICK_PIC_PHASE, .folder = KICK_DIR_PHASE,
    .base = 0, .layout = layout_phase, .draw = draw_phase,
};
