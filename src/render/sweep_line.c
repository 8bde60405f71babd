/* sweep_line.c - a line plot: the values against a numeric axis, a line
 * broken where a value is undefined, a marker at each value (the undefined
 * cells a column of their reason's grey), the best one ringed and labelled
 * where its label covers the least of the line; a band of values to aim
 * for shaded under it. Or several lines, each in its colour, over the grid's
 * x or against x values of their own (a measure against another). */
#include "render/sweep_kind.h"

#include <math.h>

#include "render/sweep_plot.h"

/* How much of the line plot's line and markers box B covers (points about
 * 4 px apart along the line). */
static long line_hits(const struct sweep_fig *f, const struct kick_rect *b)
{
    const struct kick_figure *d = f->d;
    const struct kick_plot *p = &f->L.plot;
    double m = 6 * sc(f), x0 = b->x - m, y0 = b->y - m, x1 = b->x + b->w + m, y1 = b->y + b->h + m;
    long hits = 0;
    double qx = 0, qy = 0;
    int have = 0;
    for (size_t i = 0; i < d->n_cells; i++) {
        if (!isfinite(f->val[i])) {
            have = 0;
            continue;
        }
        double px, py;
        kick_plot_project(p, d->x.value[i], f->val[i], &px, &py);
        int n = have ? (int)ceil(hypot(px - qx, py - qy) / 4.0) : 0;
        if (n > 1000)
            n = 1000;
        for (int k = 0; k <= n; k++) {
            double t = n ? (double)k / n : 1.0;
            double x = qx + t * (px - qx), y = qy + t * (py - qy);
            if (!have) {
                x = px;
                y = py;
            }
            if (x >= x0 && x <= x1 && y >= y0 && y <= y1)
                hits++;
        }
        qx = px;
        qy = py;
        have = 1;
    }
    return hits;
}

static int line_fits(const struct kick_figure *d, const struct kick_figure_panel *p)
{
    return is_numeric(&d->x) || kick_sweep_own_x(p);
}

/* Several lines, each in its colour, markers discs, squares, ... in turn. */
static void draw_series(struct kick_canvas *c, const struct sweep_fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    const struct kick_plot *p = &f->L.plot;
    const double s = sc(f);
    for (size_t k = 0; k < f->p->n_series; k++) {
        const struct kick_figure_series *se = &f->p->series[k];
        const struct kick_color col = kick_sweep_series_color(f, k);
        double qx = 0, qy = 0, px, py;
        int have = 0;
        for (size_t i = 0; i < se->n; i++) {
            const double x = se->x ? se->x[i] : d->x.value[i];
            if (!isfinite(x) || !isfinite(se->v[i])) {
                have = 0;
                continue;
            }
            kick_plot_project(p, x, se->v[i], &px, &py);
            /* the first line widest: where lines coincide, each shows */
            if (have)
                kick_canvas_line(c, qx, qy, px, py, th->line.curve * s * (k == 0 ? 2.2 : 1.0),
                                 KICK_CAP_ROUND, col);
            qx = px;
            qy = py;
            have = 1;
        }
        const double mr = (se->n > 120 ? 3 * s : 5.5 * s) * (k == 0 ? 1.3 : 0.75);
        for (size_t i = 0; i < se->n; i++) {
            const double x = se->x ? se->x[i] : d->x.value[i];
            if (!isfinite(x) || !isfinite(se->v[i]))
                continue;
            kick_plot_project(p, x, se->v[i], &px, &py);
            if (k % 2 == 0) {
                kick_canvas_disc(c, px, py, mr + 1.5 * s, th->color.background);
                kick_canvas_disc(c, px, py, mr, col);
            } else {
                const double h = 0.9 * mr;
                kick_canvas_rect(c, px - h - 1.5 * s, py - h - 1.5 * s, 2 * h + 3 * s,
                                 2 * h + 3 * s, 0, th->color.background);
                kick_canvas_rect(c, px - h, py - h, 2 * h, 2 * h, 0, col);
            }
        }
    }
}

static void draw_line(struct kick_canvas *c, struct sweep_fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    const struct kick_plot *p = &f->L.plot;
    const struct kick_rect *a = &p->area;
    const struct kick_figure_axis *g = &d->x;
    double s = sc(f), px, py;
    struct kick_color line = th->color.hip, dark = kick_sweep_plot_mark_color();
    double base_y, ymark;
    kick_sweep_xy_under(c, f);
    if (f->p->n_series) {
        kick_sweep_xy_frame(c, f, &base_y, &ymark);
        draw_series(c, f);
        kick_canvas_unclip(c);
        return;
    }
    kick_sweep_xy_frame(c, f, &base_y, &ymark);
    /* A line through the defined values, broken where one is undefined. */
    double prev_x = 0, prev_y = 0;
    int have_prev = 0;
    for (size_t i = 0; i < d->n_cells; i++) {
        if (!isfinite(f->val[i])) {
            have_prev = 0;
            continue;
        }
        kick_plot_project(p, g->value[i], f->val[i], &px, &py);
        if (have_prev)
            kick_canvas_line(c, prev_x, prev_y, px, py, th->line.curve * s, KICK_CAP_ROUND, line);
        prev_x = px;
        prev_y = py;
        have_prev = 1;
    }
    double mr = d->n_cells > 120 ? 3 * s : 5.5 * s;
    for (size_t i = 0; i < d->n_cells; i++) {
        if (!isfinite(f->val[i]))
            continue; /* its column says why */
        kick_plot_project(p, g->value[i], f->val[i], &px, &py);
        kick_canvas_disc(c, px, py, mr + 1.5 * s, th->color.background);
        kick_canvas_disc(c, px, py, mr, line);
    }
    kick_canvas_unclip(c);
    if (f->best != (size_t)-1) {
        kick_plot_project(p, g->value[f->best], f->val[f->best], &px, &py);
        double R = 13 * s;
        kick_canvas_ring(c, px, py, R + 2 * s, 7 * s, white);
        kick_canvas_ring(c, px, py, R, 3 * s, dark);
        char t[200];
        kick_sweep_best_label(f, t, sizeof t);
        struct kick_rect box;
        kick_sweep_label_box(c, f, 0, 0, t, &box, 0);
        /* Around the ring, where the box covers the least of the line. */
        double g8 = R + 8 * s, w = box.w, h = box.h;
        const struct kick_rect cand[8] = {
            {px - 0.5 * w, py - g8 - h, w, h}, {px - 0.5 * w, py + g8, w, h},
            {px + g8, py - 0.5 * h, w, h},     {px - g8 - w, py - 0.5 * h, w, h},
            {px + 0.7 * g8, py - 0.7 * g8 - h, w, h}, {px - 0.7 * g8 - w, py - 0.7 * g8 - h, w, h},
            {px + 0.7 * g8, py + 0.7 * g8, w, h},     {px - 0.7 * g8 - w, py + 0.7 * g8, w, h},
        };
        long best_score = -1;
        for (int k = 0; k < 8; k++) {
            long score = line_hits(f, &cand[k]) + (kick_sweep_inside(&cand[k], a) ? 0 : 100000);
            if (best_score < 0 || score < best_score) {
                best_score = score;
                box = cand[k];
            }
        }
        kick_sweep_label_box(c, f, box.x, box.y, t, &box, 1);
    }
}

const struct kick_sweep_kind kick_sweep_line = {
    .kind = KICK_SWEEP_PLOT_LINE, .fits = line_fits, .layout = kick_sweep_xy_layout,
    .draw = draw_line,
};
