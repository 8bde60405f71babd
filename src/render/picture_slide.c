/* picture_slide.c - the slide, 16:9: the title bar with the plots' legend,
 * then each run's walker over its phase portrait and angle plot (several
 * runs: one column each, side by side on one frame clock). It is the
 * lesson's side-by-side, and the frames of its videos. */
#include "render/picture.h"

#include "io/paths.h"

/* The title bar, then each run's walker over its two plots (several runs:
 * one column each). */
static void layout_slide(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    struct kick_margins g = kick_picture_margins(sc);
    double s = g.s, W = g.W, H = g.H, m = g.m, gap = g.gap;
    L->title = kick_rect_at(m, m * 0.5, W - 2 * m, g.title_h);
    double y = L->title.y + g.title_h + 0.4 * m;
    double avail = H - y - m * 0.6;
    if (sc->n <= 1) {
        double wh = avail * 0.48;
        L->walker = kick_rect_at(m, y, W - 2 * m, wh);
        double py = y + wh + gap, ph = H - py - m * 0.6, pw = (W - 2 * m - gap) * 0.5;
        L->phase = kick_rect_at(m, py, pw, ph);
        L->angles = kick_rect_at(m + pw + gap, py, pw, ph);
        return;
    }
    /* One column per run (its name leads the walker's readout). */
    double cw = (W - 2 * m - gap * (sc->n - 1)) / sc->n;
    double cx = m + run * (cw + gap);
    if (cw >= 880 * s) {
        double wh = avail * 0.42, pw = (cw - gap) * 0.5;
        L->walker = kick_rect_at(cx, y, cw, wh);
        double py = y + wh + gap, ph = H - py - m * 0.6;
        L->phase = kick_rect_at(cx, py, pw, ph);
        L->angles = kick_rect_at(cx + pw + gap, py, pw, ph);
    } else {
        double wh = avail * 0.36, ph = (avail - wh - 2 * gap) * 0.5;
        L->walker = kick_rect_at(cx, y, cw, wh);
        L->phase = kick_rect_at(cx, y + wh + gap, cw, ph);
        L->angles = kick_rect_at(cx, y + wh + ph + 2 * gap, cw, ph);
    }
}

static void draw_slide(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                       enum kick_pass pass)
{
    if (pass == KICK_PASS_STATIC) {
        struct kick_layout L;
        kick_scene_layout(sc, KICK_VIEW_SLIDE, run, &L);
        kick_picture_title(c, sc, &L.title, NULL, 1);
    }
    for (size_t i = 0; i < sc->n; i++) {
        if (pass != KICK_PASS_COMMIT)
            kick_picture_walker_panel(c, sc, KICK_VIEW_SLIDE, i, frame, 1, pass);
        kick_picture_phase_panel(c, sc, KICK_VIEW_SLIDE, i, frame, pass);
        kick_picture_angles_panel(c, sc, KICK_VIEW_SLIDE, i, frame, pass);
    }
}

const struct kick_picture_kind kick_picture_slide_kind = {
    .view = KICK_VIEW_SLIDE, .name = "slide", .bit = KICK_PIC_SLIDE, .folder = KICK_DIR_SLIDE,
    .base = 2, .all_runs = 1, .legend_in_title = 1, .layout = layout_slide,
    .draw = draw_slide,
};
