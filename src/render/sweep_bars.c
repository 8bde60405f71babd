/* sweep_bars.c - bars over a choice axis, standing on zero, each with its
 * value; the best one outlined, its value bold (the legend says of what);
 * a choice without a value says why in its place. */
#include "render/sweep_kind.h"

#include <math.h>

#include "render/sweep_plot.h"
#include "render/text.h"

static int bars_fit(const struct kick_figure *d, const struct kick_figure_panel *p)
{
    (void)p;
    return d->x.kind == KICK_FIGURE_AXIS_CHOICE;
}

static void draw_bars(struct kick_canvas *c, struct sweep_fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    const struct kick_plot *p = &f->L.plot;
    const struct kick_rect *a = &p->area;
    const struct kick_figure_axis *g = &d->x;
    double s = sc(f), px, py, px1, py1;
    struct kick_color line = th->color.hip;
    double base_y, ymark;
    kick_sweep_xy_frame(c, f, &base_y, &ymark);
    double slot = a->w / g->count, bw = fmin(0.62 * slot, 160 * s);
    for (size_t i = 0; i < d->n_cells; i++) {
        kick_plot_project(p, (double)i, 0, &px, &py);
        if (!isfinite(f->val[i])) {
            const int w = kick_sweep_why(f, i);
            const char *why = w >= 0 && f->p->reasons[w].label ? f->p->reasons[w].label
                                                               : "undefined";
            kick_text_draw(c, KICK_FACE_REGULAR, th->font.legend * s, px, base_y - 6 * s,
                           KICK_CENTER, KICK_BOTTOM, th->color.muted, why, NULL);
            continue;
        }
        kick_plot_project(p, (double)i, f->val[i], &px1, &py1);
        double y0 = fmin(base_y, py1), h = fabs(base_y - py1);
        kick_canvas_rect(c, px - 0.5 * bw, y0, bw, fmax(h, 1), 0, line);
        char v[96];
        kick_sweep_value_text(v, sizeof v, &f->p->values, f->val[i]);
        int up = py1 <= base_y;
        kick_text_draw(c, i == f->best ? KICK_FACE_BOLD : KICK_FACE_REGULAR,
                       th->font.legend * s, px, up ? py1 - 6 * s : py1 + 6 * s, KICK_CENTER,
                       up ? KICK_BOTTOM : KICK_TOP, th->color.text, v, NULL);
        if (i == f->best)
            kick_sweep_best_outline(c, f, (struct kick_rect){px - 0.5 * bw, y0, bw, fmax(h, 1)});
    }
    kick_canvas_unclip(c);
}

const struct kick_sweep_kind kick_sweep_bars = {
    .kind = KICK_SWEEP_PLOT_BARS, .fits = bars_fit, .from_zero = 1,
    .layout = kick_sweep_xy_layout, .draw = draw_bars,
};
