/* sweep_bifurcation.c - a bifurcation diagram: for each value of the one
 * axis, a dot for each of the cell's points (a settled walk's values of a
 * measure stride after stride), faded cells' first, under the others;
 * cells without points a column of their reason's grey; a band of values
 * to aim for shaded under them. */
#include "render/sweep_kind.h"

#include <math.h>

#include "render/sweep_plot.h"

static int bifurcation_fits(const struct kick_figure *d, const struct kick_figure_panel *p)
{
    (void)d;
    return p->points != NULL;
}

static void draw_bifurcation(struct kick_canvas *c, struct sweep_fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    const struct kick_plot *p = &f->L.plot;
    const struct kick_figure_axis *g = &d->x;
    double s = sc(f), px, py;
    struct kick_color line = th->color.hip;
    double base_y, ymark;
    kick_sweep_xy_under(c, f);
    kick_sweep_xy_frame(c, f, &base_y, &ymark);
    struct kick_color faded = kick_color_mix(line, th->color.background, 0.7);
    for (int pass = 0; pass < 2; pass++)
        for (size_t i = 0; i < d->n_cells; i++) {
            const struct kick_figure_points *pt = &f->p->points[i];
            double xv = is_numeric(g) ? g->value[i] : (double)i;
            if (pt->n <= 0)
                continue; /* its column says why */
            int walk = !pt->faded;
            if (walk != pass)
                continue; /* faded ones first, under the rest */
            for (int k = 0; k < pt->n; k++) {
                if (!isfinite(pt->y[k]))
                    continue;
                kick_plot_project(p, xv, pt->y[k], &px, &py);
                kick_canvas_disc(c, px, py, 3.8 * s, walk ? line : faded);
            }
        }
    kick_canvas_unclip(c);
}

const struct kick_sweep_kind kick_sweep_bifurcation = {
    .kind = KICK_SWEEP_PLOT_BIFURCATION, .fits = bifurcation_fits, .points = 1,
    .layout = kick_sweep_xy_layout, .draw = draw_bifurcation,
};
