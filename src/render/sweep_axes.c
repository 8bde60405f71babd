/* sweep_axes.c - the frames of the sweep picture's panels (sweep_kind.h):
 * our own for heatmaps and choice axes (choices are named under their
 * column or beside their row, numbers may stand at the grid's values, and
 * heatmaps have no grid), drawn with plot.c's pieces (kick_plot_ticks,
 * kick_plot_axes, kick_plot_labels), and the layout and frame that line
 * plots, bars and bifurcation diagrams share: kick_plot_layout's over the
 * whole body for a numeric axis, our own for a choice axis. Every tick step
 * and tick label is plot.c's (kick_axis_fit, kick_ticks_of_axis,
 * kick_ticks_at_values).
 */
#include "render/sweep_kind.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render/sweep_plot.h"
#include "render/text.h"

#define MAX_TICKS KICK_AXIS_MAX_TICKS

/* A 1-2-5 step for LO..HI on LEN px (plot.c's kick_axis_fit). */
static double fit_step(double lo, double hi, double len, double min_px, double label_fs, int whole)
{
    struct kick_axis a = {lo, hi, 1, 1};
    kick_axis_fit(&a, len, min_px, label_fs, whole);
    return a.step;
}

/* The ticks of a numeric axis at font size FS: at the grid's values, or at
 * the multiples of the step. */
static void numeric_ticks(const struct sweep_ax *x, double fs, struct kick_ticks *t)
{
    if (x->at_values) {
        kick_ticks_at_values(t, x->g->value, x->g->count, fs);
        return;
    }
    const struct kick_axis a = {x->lo, x->hi, x->step, 1};
    kick_ticks_of_axis(t, &a, fs);
}

void kick_sweep_frame_layout(struct sweep_fig *f, struct kick_rect F)
{
    const struct kick_theme *th = f->th;
    double s = sc(f), tick_fs = th->font.tick * s;
    struct sweep_ax *x = &f->x, *y = &f->y;
    /* Ticks' labels just under the tick marks, as kick_plot_ticks draws them. */
    struct kick_plot_room room;
    kick_plot_room(th, s, 0, x->label[0] != 0, 0.6, y->label[0] ? 1 : 0, &room);
    struct kick_rect *a = &f->L.plot.area;
    a->y = F.y + room.top;
    a->h = fmax(F.h - room.top - room.bottom, 10);
    /* y: the width its numbers or names need. */
    double wy = 0;
    struct kick_ticks tk;
    if (y->kind == AX_NUMERIC) {
        y->at_values = 0;
        y->step = fit_step(y->lo, y->hi, a->h, 2.2 * tick_fs, 0, !y->g && f->p->values.count);
        if (y->g && kick_values_tickable(y->g->value, y->g->count)
            && a->h / y->g->count >= 1.3 * kick_text_line_height(KICK_FACE_REGULAR, tick_fs))
            y->at_values = 1;
        numeric_ticks(y, tick_fs, &tk);
        wy = kick_ticks_widest(&tk);
    } else if (y->kind == AX_CHOICE) {
        double cap = 0.25 * F.w;
        y->name_fs = tick_fs;
        for (int i = 0; i < y->g->count; i++)
            y->name_fs = fmin(y->name_fs, kick_text_fit_size(KICK_FACE_REGULAR, tick_fs, y->g->name[i], cap));
        for (int i = 0; i < y->g->count; i++)
            wy = fmax(wy, fmin(cap, kick_text_width(KICK_FACE_REGULAR, y->name_fs, y->g->name[i])));
        double slot = a->h / y->g->count;
        y->name_every = (int)ceil(1.3 * kick_text_line_height(KICK_FACE_REGULAR, y->name_fs) / slot);
        if (y->name_every < 1)
            y->name_every = 1;
    }
    kick_plot_room(th, s, wy, x->label[0] != 0, 0.6, y->label[0] ? 1 : 0, &room);
    double left = (y->kind == AX_NONE ? 0 : room.left);
    a->x = F.x + left;
    a->w = fmax(F.w - left - room.right, 10);
    /* Whole pixels. */
    double x0 = round(a->x), y0 = round(a->y), x1 = round(a->x + a->w), y1 = round(a->y + a->h);
    a->x = x0;
    a->y = y0;
    a->w = x1 - x0;
    a->h = y1 - y0;
    if (x->kind == AX_NUMERIC) {
        x->at_values = 0;
        x->step = fit_step(x->lo, x->hi, a->w, 0, tick_fs, 0);
        if (x->g && kick_values_tickable(x->g->value, x->g->count)) {
            x->at_values = 1;
            numeric_ticks(x, tick_fs, &tk);
            if (a->w / x->g->count < kick_ticks_widest(&tk) + 1.2 * tick_fs)
                x->at_values = 0;
        }
    } else if (x->kind == AX_CHOICE) {
        double slot = a->w / x->g->count;
        x->name_fs = tick_fs;
        for (int i = 0; i < x->g->count; i++)
            x->name_fs = fmin(x->name_fs,
                              kick_text_fit_size(KICK_FACE_REGULAR, tick_fs, x->g->name[i], slot - 0.6 * tick_fs));
        double wmax = 0;
        for (int i = 0; i < x->g->count; i++)
            wmax = fmax(wmax, kick_text_width(KICK_FACE_REGULAR, x->name_fs, x->g->name[i]));
        x->name_every = (int)ceil((wmax + 0.8 * tick_fs) / slot);
        if (x->name_every < 1)
            x->name_every = 1;
    }
    f->L.plot.outer = F;
    f->L.plot.x = (struct kick_axis){x->lo, x->hi, x->kind == AX_NUMERIC ? x->step : 1, 1};
    f->L.plot.y = (struct kick_axis){y->kind == AX_NONE ? -0.5 : y->lo,
                                     y->kind == AX_NONE ? 0.5 : y->hi,
                                     y->kind == AX_NUMERIC ? y->step : 1, 1};
    f->L.plot.s = s;
    f->L.plot.th = th;
    f->L.plot.xlabel = x->label[0] ? x->label : NULL;
    f->L.plot.ylabel = y->label[0] ? y->label : NULL;
}

/* The ticks of our axis X in plot.c's form: numbers (at the grid's values
 * or the step's multiples), or every name_every-th choice's name fitted
 * into MAX_W px. */
static void ax_ticks_of(const struct sweep_fig *f, const struct sweep_ax *x, double max_w,
                        struct kick_ticks *t)
{
    const double tick_fs = f->th->font.tick * sc(f);
    memset(t, 0, sizeof *t);
    t->fs = tick_fs;
    if (x->kind == AX_NUMERIC) {
        numeric_ticks(x, tick_fs, t);
    } else if (x->kind == AX_CHOICE) {
        for (int i = 0; i < x->g->count && t->n < KICK_AXIS_MAX_TICKS; i += x->name_every) {
            t->at[t->n] = i;
            t->label[t->n++] = x->g->name[i];
        }
        t->fs = x->name_fs;
        t->max_w = max_w;
    }
}

void kick_sweep_frame_draw(struct kick_canvas *c, const struct sweep_fig *f, int grid)
{
    const struct kick_theme *th = f->th;
    const struct kick_plot *p = &f->L.plot;
    const struct kick_rect *a = &p->area;
    const struct sweep_ax *x = &f->x, *y = &f->y;
    const double s = sc(f), tick_fs = th->font.tick * s;
    const double tl = th->line.tick_length * s, pad = 0.45 * tick_fs;
    struct kick_ticks t[2];
    ax_ticks_of(f, x, x->kind == AX_CHOICE ? a->w / x->g->count * x->name_every - 0.6 * tick_fs : 0,
                &t[0]);
    ax_ticks_of(f, y, a->x - tl - pad - p->outer.x, &t[1]);
    if (grid && y->kind == AX_NUMERIC)
        kick_plot_grid(c, p, NULL, &t[1]);
    kick_plot_ticks(c, p, 0, &t[0]);
    kick_plot_ticks(c, p, 1, &t[1]);
    kick_plot_axes(c, p, y->kind != AX_NONE);
    struct kick_plot bare = *p; /* the legend is the caller's to place */
    bare.nlegend = 0;
    kick_plot_labels(c, &bare, p->outer.w);
}

void kick_sweep_grid_axis(struct sweep_ax *a, const struct kick_figure_axis *g)
{
    if (g->kind == KICK_FIGURE_AXIS_NONE) {
        a->kind = AX_NONE;
        a->lo = -0.5;
        a->hi = 0.5;
        return;
    }
    a->kind = is_numeric(g) ? AX_NUMERIC : AX_CHOICE;
    a->g = g;
    kick_sweep_grid_range(g, &a->lo, &a->hi);
    snprintf(a->label, sizeof a->label, "%s", g->label ? g->label : "");
}

/* ------------------------------------------------------------------ */
/* Line plots, bars and bifurcation diagrams                           */

void kick_sweep_xy_layout(struct sweep_fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    double s = sc(f);
    const struct kick_figure_axis *g = &d->x;
    int points = f->kind->points;
    const struct kick_figure_panel *pn = f->p;
    const int own_x = kick_sweep_own_x(pn);
    const char *xlabel = own_x ? (pn->xlabel ? pn->xlabel : "") : g->label ? g->label : "";
    const char *ylabel = f->p->values.label ? f->p->values.label : "";
    /* y: every value drawn (bifurcation: every point; several lines: theirs). */
    double lo = INFINITY, hi = -INFINITY;
    for (size_t k = 0; k < pn->n_series; k++)
        for (size_t i = 0; i < pn->series[k].n; i++)
            if (isfinite(pn->series[k].v[i])) {
                lo = fmin(lo, pn->series[k].v[i]);
                hi = fmax(hi, pn->series[k].v[i]);
            }
    for (size_t i = 0; i < d->n_cells && !pn->n_series; i++) {
        if (points) {
            const struct kick_figure_points *pt = &f->p->points[i];
            for (int k = 0; k < pt->n; k++)
                if (isfinite(pt->y[k])) {
                    lo = fmin(lo, pt->y[k]);
                    hi = fmax(hi, pt->y[k]);
                }
        } else if (isfinite(f->val[i])) {
            lo = fmin(lo, f->val[i]);
            hi = fmax(hi, f->val[i]);
        }
    }
    if (!(lo <= hi)) {
        lo = 0;
        hi = 1;
    }
    if (f->p->values.count || f->kind->from_zero) {
        lo = fmin(lo, 0);
        hi = fmax(hi, 0);
    }
    if (f->limit) {
        lo = fmin(lo, f->limit->x); /* the limit is always in view */
        hi = fmax(hi, f->limit->x);
    }
    if (kick_sweep_has_band(pn)) {
        lo = fmin(lo, pn->band_lo); /* and so is the band */
        hi = fmax(hi, pn->band_hi);
    }
    struct kick_axis ya;
    kick_axis_nice(&ya, lo, hi, 0.08, 6);
    if (f->kind->from_zero && lo >= 0)
        ya.lo = fmax(ya.lo, 0); /* bars stand on zero */
    if (f->p->values.count && ya.step < 1)
        ya.step = 1; /* whole numbers */
    f->L.lo = lo;
    f->L.hi = hi;

    /* Legend over the plot. */
    f->nlegend = 0;
    struct kick_legend_item *lg = f->legend;
    if (points) {
        lg[f->nlegend++] = (struct kick_legend_item){f->p->points_legend, th->color.hip, 2};
        int faded = 0;
        for (size_t i = 0; i < d->n_cells; i++)
            if (f->p->points[i].faded && f->p->points[i].n > 0)
                faded = 1;
        if (faded)
            lg[f->nlegend++] = (struct kick_legend_item){
                f->p->faded_legend, kick_color_mix(th->color.hip, th->color.background, 0.7), 2};
    } else if (pn->n_series) {
        for (size_t k = 0; k < pn->n_series && f->nlegend < MAX_XY_LEGEND; k++)
            lg[f->nlegend++] = (struct kick_legend_item){pn->series[k].name,
                                                         kick_sweep_series_color(f, k), 0};
        if (f->limit)
            lg[f->nlegend++] = (struct kick_legend_item){f->limit->legend_xy, th->color.fall, 1};
    } else {
        lg[f->nlegend++] = (struct kick_legend_item){f->p->values.name, th->color.hip,
                                                     is_numeric(g) ? 0 : 3};
        if (f->limit)
            lg[f->nlegend++] = (struct kick_legend_item){f->limit->legend_xy, th->color.fall, 1};
    }
    if (kick_sweep_has_band(pn) && f->nlegend < MAX_XY_LEGEND)
        lg[f->nlegend++] = (struct kick_legend_item){
            pn->band_legend ? pn->band_legend : "target", kick_sweep_band_color(f), 6};
    /* Undefined values: a column of their reason's grey (a line plot, a
     * bifurcation diagram) or a dot under the axis (bars); none among
     * several lines. */
    const int columns = f->kind->kind == KICK_SWEEP_PLOT_LINE
                        || f->kind->kind == KICK_SWEEP_PLOT_BIFURCATION;
    size_t with = 0;
    for (size_t k = 0; k < f->p->n_reasons && f->nlegend < MAX_XY_LEGEND && !pn->n_series; k++) {
        with += f->n_why[k];
        if (f->n_why[k])
            lg[f->nlegend++] = (struct kick_legend_item){
                f->p->reasons[k].label,
                columns ? kick_sweep_column_color(&f->p->reasons[k])
                        : kick_sweep_reason_dot(&f->p->reasons[k]),
                columns ? 6 : 2};
    }
    if (f->n_undefined > with && f->nlegend < MAX_XY_LEGEND && !pn->n_series)
        lg[f->nlegend++] = (struct kick_legend_item){"undefined",
                                                     kick_sweep_plot_undefined_color(),
                                                     columns ? 6 : 2};
    if (f->kind->from_zero && f->best != (size_t)-1) {
        /* bars: the best one outlined, its value bold; the legend says of what */
        kick_sweep_best_label(f, f->best_legend, sizeof f->best_legend);
        lg[f->nlegend++] = (struct kick_legend_item){f->best_legend,
                                                     kick_sweep_plot_mark_color(), 2};
    }
    for (size_t k = 0; k < f->n_points && f->nlegend < MAX_XY_LEGEND; k++)
        lg[f->nlegend++] = (struct kick_legend_item){f->points[k]->legend_xy,
                                                     kick_sweep_plot_mark_color(), 1};

    if (own_x) {
        /* the lines' own x values: every defined point in view */
        double vl = INFINITY, vh = -INFINITY;
        for (size_t k = 0; k < pn->n_series; k++)
            for (size_t i = 0; i < pn->series[k].n; i++)
                if (isfinite(pn->series[k].x[i]) && isfinite(pn->series[k].v[i])) {
                    vl = fmin(vl, pn->series[k].x[i]);
                    vh = fmax(vh, pn->series[k].x[i]);
                }
        if (!(vl <= vh)) {
            vl = 0;
            vh = 1;
        }
        struct kick_axis xa;
        kick_axis_nice(&xa, vl, vh, 0.05, 8);
        f->own_frame = 0;
        kick_plot_layout(&f->L.plot, f->body, xa, ya, xlabel, ylabel, f->legend, f->nlegend, th,
                         s);
        return;
    }
    if (is_numeric(g)) {
        struct kick_axis xa;
        double xl, xh;
        kick_sweep_grid_range(g, &xl, &xh);
        double vl = INFINITY, vh = -INFINITY;
        for (int i = 0; i < g->count; i++) {
            vl = fmin(vl, g->value[i]);
            vh = fmax(vh, g->value[i]);
        }
        kick_axis_nice(&xa, vl, vh, g->count > 1 ? 0.03 : 0, 8);
        if (g->count == 1) {
            xa.lo = xl;
            xa.hi = xh;
        }
        f->own_frame = 0;
        kick_plot_layout(&f->L.plot, f->body, xa, ya, xlabel, ylabel, f->legend, f->nlegend, th,
                         s);
        return;
    }
    /* A choice axis: our frame, with the y grid; the legend is drawn over it. */
    f->own_frame = 1;
    f->x.kind = AX_CHOICE;
    f->x.g = g;
    f->x.lo = -0.5;
    f->x.hi = g->count - 0.5;
    snprintf(f->x.label, sizeof f->x.label, "%s", xlabel);
    f->y.kind = AX_NUMERIC;
    f->y.g = NULL;
    f->y.lo = ya.lo;
    f->y.hi = ya.hi;
    snprintf(f->y.label, sizeof f->y.label, "%s", ylabel);
    kick_sweep_frame_layout(f, f->body);
}

/* The cells without a value: a column of their reason's grey over each
 * cell's span of x, the plot's full height, under the line (no point of
 * its own, so that nothing reads as a value). */
static void undefined_columns(struct kick_canvas *c, const struct sweep_fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_plot *p = &f->L.plot;
    const struct kick_rect *a = &p->area;
    for (size_t i = 0; i < d->n_cells; i++) {
        if (isfinite(f->val[i]))
            continue;
        double e0, e1, x0, x1, py;
        kick_sweep_cell_edges(&d->x, (int)i, &e0, &e1);
        kick_plot_project(p, e0, p->y.lo, &x0, &py);
        kick_plot_project(p, e1, p->y.lo, &x1, &py);
        x0 = fmax(round(x0), a->x);
        x1 = fmin(round(x1), a->x + a->w);
        const int w = kick_sweep_why(f, i);
        const struct kick_color col =
            w >= 0 ? kick_sweep_column_color(&f->p->reasons[w]) : kick_sweep_plot_undefined_color();
        if (x1 > x0)
            kick_canvas_rect(c, x0, a->y, x1 - x0, a->h, 0, col);
    }
}

/* The band of values to aim for: shaded across the plot, under the lines. */
static void draw_band(struct kick_canvas *c, const struct sweep_fig *f)
{
    const struct kick_figure_panel *pn = f->p;
    if (!kick_sweep_has_band(pn))
        return;
    const struct kick_plot *p = &f->L.plot;
    const struct kick_rect *a = &p->area;
    double px, y0, y1;
    kick_plot_project(p, p->x.lo, pn->band_hi, &px, &y0);
    kick_plot_project(p, p->x.lo, pn->band_lo, &px, &y1);
    y0 = fmax(y0, a->y);
    y1 = fmin(y1, a->y + a->h);
    if (y1 > y0)
        kick_canvas_rect(c, a->x, y0, a->w, y1 - y0, 0, kick_sweep_band_color(f));
}

void kick_sweep_xy_under(struct kick_canvas *c, const struct sweep_fig *f)
{
    if (!f->p->n_series)
        undefined_columns(c, f);
    draw_band(c, f);
}

void kick_sweep_xy_frame(struct kick_canvas *c, const struct sweep_fig *f, double *base_y,
                         double *ymark)
{
    const struct kick_theme *th = f->th;
    const struct kick_plot *p = &f->L.plot;
    const struct kick_rect *a = &p->area;
    double s = sc(f), px, py;
    struct kick_color dark = kick_sweep_plot_mark_color();
    if (f->own_frame) {
        kick_sweep_frame_draw(c, f, 1);
        if (f->nlegend) {
            double row = kick_text_line_height(KICK_FACE_REGULAR, th->font.label * s) + 0.45 * th->font.tick * s;
            kick_legend_draw(c, f->legend, f->nlegend, th, s, a->x + a->w,
                             a->y - 0.45 * th->font.tick * s - 0.5 * row);
        }
    } else {
        kick_plot_frame(c, p);
    }
    kick_canvas_clip(c, a->x - 20 * s, a->y - 20 * s, a->w + 40 * s, a->h + 40 * s);
    /* Reference lines: the limit, the reference point's x. */
    if (f->limit) {
        kick_plot_project(p, p->x.lo, f->limit->x, &px, &py);
        kick_canvas_dashed(c, a->x, py, a->x + a->w, py, th->line.strike * s * 1.2,
                           th->line.dash * s, th->line.gap * s, th->color.fall);
    }
    for (size_t k = 0; k < f->n_points; k++) {
        kick_plot_project(p, f->points[k]->x, p->y.lo, &px, &py);
        kick_canvas_dashed(c, px, a->y, px, a->y + a->h, th->line.strike * s * 1.2, th->line.dash * s,
                           th->line.gap * s, dark);
    }
    kick_plot_project(p, p->x.lo, fmax(p->y.lo, fmin(0.0, p->y.hi)), &px, base_y);
    kick_plot_project(p, p->x.lo, p->y.lo, &px, ymark);
    *ymark -= 12 * s; /* where undefined values are shown */
}
