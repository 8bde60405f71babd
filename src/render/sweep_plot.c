/* sweep_plot.c - the picture of a parameter sweep, from its description
 * (see sweep_plot.h): the title bar (title, subtitle), then the body, split
 * into one part per panel, each laid out and drawn by its kind (the table
 * below, one file each: sweep_kind.h). Here: the colours, what a panel's
 * cells hold (their range, the undefined ones and why, the best cell, the
 * marks in the grid), the panels' grid, and what several kinds draw alike.
 */
#include "render/sweep_plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/paths.h"
#include "render/canvas.h"
#include "render/gl.h"
#include "render/render.h"
#include "render/sweep_kind.h"
#include "render/text.h"

/* ------------------------------------------------------------------ */
/* Colours                                                             */

struct kick_color kick_sweep_plot_colormap(double t)
{
    if (!(t > 0))
        t = 0;
    if (t > 1)
        t = 1;
    double f = t * (KICK_THEME_MAP_STOPS - 1);
    int i = (int)floor(f);
    if (i > KICK_THEME_MAP_STOPS - 2)
        i = KICK_THEME_MAP_STOPS - 2;
    f -= i;
    const struct kick_color *map = kick_render_theme()->figure.map, a = map[i], b = map[i + 1];
    struct kick_color c;
    c.r = (uint8_t)lround(a.r + f * (b.r - a.r));
    c.g = (uint8_t)lround(a.g + f * (b.g - a.g));
    c.b = (uint8_t)lround(a.b + f * (b.b - a.b));
    c.a = 255;
    return c;
}

struct kick_color kick_sweep_plot_undefined_color(void)
{
    return kick_render_theme()->figure.undefined;
}

struct kick_color kick_sweep_plot_mark_color(void) { return kick_render_theme()->figure.mark; }

struct kick_color kick_sweep_plot_hatch_color(void) { return kick_render_theme()->figure.hatch; }

struct kick_color kick_sweep_reason_dot(const struct kick_figure_reason *w)
{
    return w->hatch ? kick_color_mix(w->color, kick_sweep_plot_hatch_color(), 0.5 * w->hatch)
                    : w->color;
}

struct kick_color kick_sweep_plot_palette(size_t k)
{
    return kick_render_theme()->figure.category[k % KICK_THEME_CATEGORIES];
}

/* The category of value V, or -1. */
static int category_of(const struct kick_figure_panel *d, double v)
{
    if (isnan(v))
        return -1;
    for (size_t k = 0; k < d->n_categories; k++)
        if (v == d->categories[k].value)
            return (int)k;
    return -1;
}

struct kick_color kick_sweep_plot_category_color(const struct kick_figure_panel *d, double v)
{
    int k = category_of(d, v);
    return k < 0 ? kick_sweep_plot_undefined_color() : d->categories[k].color;
}

void kick_sweep_value_text(char *buf, size_t n, const struct kick_figure_values *fv, double v)
{
    char num[64];
    kick_format_number(num, sizeof num, v);
    const char *tail = fv->tail ? fv->tail : "";
    if (v == 1 && fv->tail_one)
        tail = fv->tail_one;
    if (tail[0])
        snprintf(buf, n, "%s %s", num, tail);
    else
        snprintf(buf, n, "%s", num);
}

/* ------------------------------------------------------------------ */
/* What a panel's cells hold                                           */

void kick_sweep_cell_edges(const struct kick_figure_axis *g, int i, double *e0, double *e1)
{
    if (g->kind != KICK_FIGURE_AXIS_NUMERIC) {
        *e0 = i - 0.5;
        *e1 = i + 0.5;
        return;
    }
    const double *v = g->value;
    int n = g->count;
    if (n == 1) {
        double pad = fabs(v[0]) > 0 ? 0.1 * fabs(v[0]) : 0.5;
        *e0 = v[0] - pad;
        *e1 = v[0] + pad;
        return;
    }
    double lo = i > 0 ? 0.5 * (v[i - 1] + v[i]) : v[0] - 0.5 * (v[1] - v[0]);
    double hi = i + 1 < n ? 0.5 * (v[i] + v[i + 1]) : v[n - 1] + 0.5 * (v[n - 1] - v[n - 2]);
    *e0 = fmin(lo, hi);
    *e1 = fmax(lo, hi);
}

void kick_sweep_grid_range(const struct kick_figure_axis *g, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (int i = 0; i < g->count; i++) {
        double a, b;
        kick_sweep_cell_edges(g, i, &a, &b);
        *lo = fmin(*lo, a);
        *hi = fmax(*hi, b);
    }
}

/* The reference points (in the description's order) that lie in the grid
 * (two numeric axes: both their coordinates; one: their x). */
static void find_points(struct sweep_fig *f)
{
    const struct kick_figure *d = f->d;
    f->n_points = 0;
    for (size_t k = 0; k < f->p->n_marks; k++) {
        const struct kick_figure_mark *m = &f->p->marks[k];
        if (m->kind != KICK_MARK_POINT || !is_numeric(&d->x))
            continue;
        double lo, hi;
        kick_sweep_grid_range(&d->x, &lo, &hi);
        if (!(m->x >= lo && m->x <= hi))
            continue;
        if (d->y.kind != KICK_FIGURE_AXIS_NONE) {
            if (!is_numeric(&d->y))
                continue;
            kick_sweep_grid_range(&d->y, &lo, &hi);
            if (!(m->y >= lo && m->y <= hi))
                continue;
        }
        f->points[f->n_points++] = m;
    }
}

static const struct kick_figure_mark *find_mark(const struct kick_figure_panel *p,
                                                enum kick_figure_mark_kind kind)
{
    for (size_t k = 0; k < p->n_marks; k++)
        if (p->marks[k].kind == kind)
            return &p->marks[k];
    return NULL;
}

/* The colour range of the values: the defined values' extent (a single
 * value is widened); positive values spanning more than a factor 30 go on
 * a log scale when the description allows it. */
static void value_range(struct sweep_fig *f)
{
    const struct kick_figure_values *fv = &f->p->values;
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < f->d->n_cells; i++)
        if (isfinite(f->val[i])) {
            lo = fmin(lo, f->val[i]);
            hi = fmax(hi, f->val[i]);
        }
    if (!(lo <= hi)) {
        lo = 0;
        hi = 1;
    }
    f->L.log_scale = fv->log_ok && lo > 0 && hi / lo > 30;
    if (!f->L.log_scale && hi - lo <= 1e-12 * fmax(1, fabs(hi))) {
        double pad = fabs(lo) > 0 ? 0.1 * fabs(lo) : 0.5;
        if (fv->count)
            pad = fmax(pad, 1);
        /* counts stay whole and not below zero: one value v shows as v-1..v+1 or 0..1 */
        lo = fv->count && lo >= 0 ? fmax(lo - pad, 0) : lo - pad;
        hi += pad;
    }
    f->L.lo = lo;
    f->L.hi = hi;
}

struct kick_color kick_sweep_plot_value_color(const struct kick_sweep_plot_layout *L, double v)
{
    if (!isfinite(v))
        return kick_sweep_plot_undefined_color();
    double t;
    if (L->log_scale)
        t = v > 0 ? (log10(v) - log10(L->lo)) / (log10(L->hi) - log10(L->lo)) : 0;
    else
        t = (v - L->lo) / (L->hi - L->lo);
    return kick_sweep_plot_colormap(t);
}

int kick_sweep_why(const struct sweep_fig *f, size_t i)
{
    if (!f->p->why || f->p->why[i] >= f->p->n_reasons)
        return -1;
    return f->p->why[i];
}

struct kick_color kick_sweep_undefined_dot(const struct sweep_fig *f, size_t i)
{
    const int w = kick_sweep_why(f, i);
    return w >= 0 ? kick_sweep_reason_dot(&f->p->reasons[w]) : kick_sweep_plot_undefined_color();
}

struct kick_color kick_sweep_series_color(const struct sweep_fig *f, size_t k)
{
    /* the one line's blue, then the palette's orange, pink, brown */
    return k == 0 ? f->th->color.hip : kick_sweep_plot_palette(k);
}

struct kick_color kick_sweep_band_color(const struct sweep_fig *f)
{
    return kick_color_mix(f->th->color.background, kick_sweep_plot_palette(0), 0.3);
}

struct kick_color kick_sweep_column_color(const struct kick_figure_reason *w)
{
    return kick_color_mix(kick_sweep_reason_dot(w), white, 0.5);
}

void kick_sweep_best_label(const struct sweep_fig *f, char *buf, size_t n)
{
    char v[96];
    const struct kick_figure_mark *m = find_mark(f->p, KICK_MARK_BEST);
    kick_sweep_value_text(v, sizeof v, &f->p->values, f->val[f->best]);
    snprintf(buf, n, "%s: %s", m && m->label && m->label[0] ? m->label : "best", v);
}

/* ------------------------------------------------------------------ */
/* The kinds                                                           */

/* One kind per file (sweep_kind.h), in enum kick_sweep_plot_kind order. */
static const struct kick_sweep_kind *const kinds[] = {
    [KICK_SWEEP_PLOT_HEATMAP] = &kick_sweep_heatmap,
    [KICK_SWEEP_PLOT_LINE] = &kick_sweep_line,
    [KICK_SWEEP_PLOT_BARS] = &kick_sweep_bars,
    [KICK_SWEEP_PLOT_BIFURCATION] = &kick_sweep_bifurcation,
};

/* The kind K names (NULL: none). */
static const struct kick_sweep_kind *kind_of(enum kick_sweep_plot_kind k)
{
    return (unsigned)k < sizeof kinds / sizeof kinds[0] ? kinds[k] : NULL;
}

/* ------------------------------------------------------------------ */
/* The figure's layout                                                 */

/* The panels' grid: one axis, up to three stacked; else two columns. */
static void panel_grid(const struct kick_figure *d, int *cols, int *rows)
{
    const int n = (int)d->n_panels;
    if (n <= 1) {
        *cols = *rows = 1;
    } else if (d->y.kind == KICK_FIGURE_AXIS_NONE && n <= 3) {
        *cols = 1;
        *rows = n;
    } else {
        *cols = 2;
        *rows = (n + 1) / 2;
    }
}

/* Title, subtitle, and the body of the panel f->L.panel. */
static void layout_page(struct sweep_fig *f)
{
    double s = f->page_s, W = f->L.w, H = f->L.h, m = kick_plot_margin(s);
    kick_title_bar_layout(&f->bar, W, s, f->th);
    double y = f->bar.bottom;
    const struct kick_rect all = kick_rect_at(m, y, W - 2 * m, H - y - 0.6 * m);
    int cols, rows;
    panel_grid(f->d, &cols, &rows);
    const double gx = 2.0 * m, gy = 1.0 * m;
    const double pw = (all.w - (cols - 1) * gx) / cols, ph = (all.h - (rows - 1) * gy) / rows;
    const int k = (int)f->L.panel, col = k % cols, row = k / cols;
    f->body = kick_rect_at(round(all.x + col * (pw + gx)), round(all.y + row * (ph + gy)),
                           floor(pw), floor(ph));
    f->L.body = f->body;
}

/* Refuses a description that cannot be drawn. 0, or -1 with a message. */
static int check(const struct kick_figure *d, char *err, size_t errlen)
{
    if (!d || d->n_cells == 0 || d->n_panels < 1 || d->n_panels > KICK_FIGURE_MAX_PANELS) {
        snprintf(err, errlen, "the sweep has no cells to draw");
        return -1;
    }
    const struct kick_figure_axis *ax[2] = {&d->x, &d->y};
    for (int k = 0; k < 2; k++) {
        const struct kick_figure_axis *a = ax[k];
        if (a->count < 1 || (k == 0 && a->kind == KICK_FIGURE_AXIS_NONE)
            || (a->kind == KICK_FIGURE_AXIS_NONE && a->count != 1)
            || (a->kind == KICK_FIGURE_AXIS_NUMERIC && !a->value)
            || (a->kind == KICK_FIGURE_AXIS_CHOICE && !a->name)) {
            snprintf(err, errlen, "sweep axis %s has no values", a->label ? a->label : "?");
            return -1;
        }
    }
    const size_t nx = (size_t)d->x.count, ny = (size_t)d->y.count;
    if (nx * ny != d->n_cells) {
        snprintf(err, errlen, "the sweep has %zu cells, its axes %zu", d->n_cells, nx * ny);
        return -1;
    }
    if (d->w < 16 || d->h < 16 || d->w > 8192 || d->h > 8192) {
        snprintf(err, errlen, "picture size %dx%d is outside 16..8192", d->w, d->h);
        return -1;
    }
    for (size_t q = 0; q < d->n_panels; q++) {
        const struct kick_figure_panel *p = &d->panels[q];
        if (!p->values.v) {
            snprintf(err, errlen, "the sweep has no cells to draw");
            return -1;
        }
        const struct kick_sweep_kind *k = kind_of(p->kind);
        if (!k) {
            snprintf(err, errlen, "panel %zu of the sweep picture is of no kind kick draws", q + 1);
            return -1;
        }
        if (p->n_series > KICK_FIGURE_MAX_SERIES) {
            snprintf(err, errlen, "a panel has more than %d lines", KICK_FIGURE_MAX_SERIES);
            return -1;
        }
        for (size_t j = 0; j < p->n_series; j++)
            if (!p->series[j].v || (!p->series[j].x) != (!p->series[0].x)
                || (!p->series[j].x && p->series[j].n != (size_t)d->x.count)) {
                snprintf(err, errlen, "line %zu of panel %zu has no values", j + 1, q + 1);
                return -1;
            }
        if (!k->two_axes && d->y.kind != KICK_FIGURE_AXIS_NONE && !kick_sweep_own_x(p)) {
            snprintf(err, errlen, "only a heatmap has a second axis");
            return -1;
        }
        if (!k->fits(d, p)) {
            snprintf(err, errlen, "this kind of sweep picture does not go with its axes");
            return -1;
        }
        if (p->n_marks > KICK_FIGURE_MAX_MARKS || p->n_reasons > KICK_FIGURE_MAX_REASONS) {
            snprintf(err, errlen, "a panel has too many marks or reasons");
            return -1;
        }
        for (size_t k = 0; k < p->n_marks; k++)
            if (p->marks[k].kind == KICK_MARK_BEST && p->marks[k].cell >= d->n_cells) {
                snprintf(err, errlen, "the best cell %zu is not in the grid", p->marks[k].cell);
                return -1;
            }
        if (p->why)
            for (size_t i = 0; i < d->n_cells; i++)
                if (p->why[i] >= p->n_reasons && !isfinite(p->values.v[i])) {
                    snprintf(err, errlen, "cell %zu's reason is not listed", i);
                    return -1;
                }
    }
    return 0;
}

static int fig_layout(struct sweep_fig *f, const struct kick_figure *d, size_t panel, char *err,
                      size_t errlen);

/* Stacked panels share their x axis: every panel's data area from the
 * rightmost left edge to the leftmost right edge of them all. */
static int align_stacked(struct sweep_fig *f, char *err, size_t errlen)
{
    int cols, rows;
    panel_grid(f->d, &cols, &rows);
    if (cols != 1 || f->d->n_panels < 2)
        return 0;
    struct sweep_fig *g = malloc(sizeof *g);
    if (!g) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    double x0 = -INFINITY, x1 = INFINITY;
    for (size_t k = 0; k < f->d->n_panels; k++) {
        if (fig_layout(g, f->d, k, err, errlen)) {
            free(g);
            return -1;
        }
        x0 = fmax(x0, g->L.plot.area.x);
        x1 = fmin(x1, g->L.plot.area.x + g->L.plot.area.w);
    }
    free(g);
    if (x1 - x0 > 10) {
        f->L.plot.area.x = x0;
        f->L.plot.area.w = x1 - x0;
    }
    return 0;
}

static int fig_init(struct sweep_fig *f, const struct kick_figure *d, size_t panel, char *err,
                    size_t errlen)
{
    return fig_layout(f, d, panel, err, errlen) || align_stacked(f, err, errlen) ? -1 : 0;
}

/* Panel PANEL's layout on its own (fig_init lines it up with the others). */
static int fig_layout(struct sweep_fig *f, const struct kick_figure *d, size_t panel, char *err,
                      size_t errlen)
{
    memset(f, 0, sizeof *f);
    if (check(d, err, errlen))
        return -1;
    if (panel >= d->n_panels) {
        snprintf(err, errlen, "the sweep picture has no panel %zu", panel + 1);
        return -1;
    }
    f->d = d;
    f->p = &d->panels[panel];
    f->kind = kind_of(f->p->kind);
    f->L.kind = f->kind->kind;
    f->th = kick_render_theme();
    f->L.w = d->w;
    f->L.h = d->h;
    f->L.panel = panel;
    f->page_s = kick_theme_scale(d->w, d->h);
    /* Several panels: smaller text and marks, so that each keeps room. */
    f->L.s = f->page_s * (d->n_panels > 1 ? 0.8 : 1.0);
    f->val = f->p->values.v;
    for (size_t i = 0; i < d->n_cells; i++) {
        if (!isfinite(f->val[i]) || (f->p->n_categories && category_of(f->p, f->val[i]) < 0)) {
            f->n_undefined++;
            const int w = kick_sweep_why(f, i);
            if (w >= 0)
                f->n_why[w]++;
        }
    }
    const struct kick_figure_mark *best = find_mark(f->p, KICK_MARK_BEST);
    f->best = best ? best->cell : (size_t)-1;
    if (f->best != (size_t)-1)
        for (size_t i = 0; i < d->n_cells; i++)
            if (f->val[i] == f->val[f->best])
                f->ties++;
    find_points(f);
    f->limit = find_mark(f->p, KICK_MARK_LIMIT);
    value_range(f);
    layout_page(f);
    f->kind->layout(f);
    return 0;
}

int kick_sweep_plot_layout(const struct kick_figure *d, struct kick_sweep_plot_layout *L, char *err,
                           size_t errlen)
{
    return kick_sweep_plot_panel_layout(d, 0, L, err, errlen);
}

int kick_sweep_plot_panel_layout(const struct kick_figure *d, size_t k,
                                 struct kick_sweep_plot_layout *L, char *err, size_t errlen)
{
    struct sweep_fig *f = malloc(sizeof *f);
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    int rc = fig_init(f, d, k, err, errlen);
    if (rc == 0)
        *L = f->L;
    free(f);
    return rc;
}

struct kick_rect kick_sweep_plot_cell(const struct kick_sweep_plot_layout *L,
                                      const struct kick_figure *d, size_t i)
{
    const size_t nx = (size_t)d->x.count;
    const int ix = (int)(i % nx), iy = (int)(i / nx);
    double x0, x1, y0, y1, px0, px1, py0, py1;
    kick_sweep_cell_edges(&d->x, ix, &x0, &x1);
    kick_sweep_cell_edges(&d->y, iy, &y0, &y1);
    kick_plot_project(&L->plot, x0, y0, &px0, &py0);
    kick_plot_project(&L->plot, x1, y1, &px1, &py1);
    double a = round(fmin(px0, px1)), b = round(fmax(px0, px1));
    double c = round(fmin(py0, py1)), e = round(fmax(py0, py1));
    struct kick_rect out = {a, c, b - a, e - c};
    return out;
}

/* ------------------------------------------------------------------ */
/* Drawing                                                             */

static void draw_page(struct kick_canvas *c, const struct sweep_fig *f)
{
    const char *title = f->d->title && f->d->title[0] ? f->d->title : "kick sweep";
    kick_title_bar_draw(c, &f->bar, f->th, f->page_s, title, f->d->subtitle);
}

void kick_sweep_label_box(struct kick_canvas *c, const struct sweep_fig *f, double x, double y,
                          const char *text, struct kick_rect *box, int draw)
{
    const struct kick_theme *th = f->th;
    double s = sc(f), fs = th->font.legend * s, padx = 0.45 * fs, pady = 0.25 * fs;
    double w = kick_text_width(KICK_FACE_BOLD, fs, text) + 2 * padx;
    double h = kick_text_line_height(KICK_FACE_BOLD, fs) + 2 * pady;
    *box = (struct kick_rect){x, y, w, h};
    if (!draw)
        return;
    struct kick_color bg = white;
    bg.a = 240;
    kick_canvas_rect(c, x, y, w, h, 4 * s, bg);
    kick_canvas_rect_outline(c, x, y, w, h, 4 * s, 1.5 * s, kick_sweep_plot_mark_color());
    kick_text_draw(c, KICK_FACE_BOLD, fs, x + padx, y + pady, KICK_LEFT, KICK_TOP,
                   kick_sweep_plot_mark_color(), text, NULL);
}

int kick_sweep_inside(const struct kick_rect *a, const struct kick_rect *in)
{
    return a->x >= in->x && a->y >= in->y && a->x + a->w <= in->x + in->w
           && a->y + a->h <= in->y + in->h;
}

void kick_sweep_best_outline(struct kick_canvas *c, const struct sweep_fig *f, struct kick_rect o)
{
    double s = sc(f);
    kick_canvas_rect_outline(c, o.x - 2 * s, o.y - 2 * s, o.w + 4 * s, o.h + 4 * s, 0, 7 * s, white);
    kick_canvas_rect_outline(c, o.x - 0.5 * s, o.y - 0.5 * s, o.w + s, o.h + s, 0, 3 * s,
                             kick_sweep_plot_mark_color());
}

static void draw(struct kick_canvas *c, struct sweep_fig *f) { f->kind->draw(c, f); }

/* What paint draws: the figure, and where each panel is laid out. */
struct paint_job {
    struct sweep_fig *f;
    const struct kick_figure *d;
};

/* The title bar and the panels, one after the other (each panel lays the
 * figure out anew), as a kick_canvas_draw_fn. */
static int paint(struct kick_canvas *c, const void *ctx, char *err, size_t errlen)
{
    const struct paint_job *pg = ctx;
    draw_page(c, pg->f);
    for (size_t k = 0; k < pg->d->n_panels; k++) {
        if (k > 0 && fig_init(pg->f, pg->d, k, err, errlen))
            return -1;
        draw(c, pg->f);
    }
    return 0;
}

int kick_sweep_plot_render(const struct kick_figure *d, uint8_t *rgba, char *err, size_t errlen)
{
    if (!kick_gl_ready()) {
        snprintf(err, errlen, "kick_render_init was not called");
        return -1;
    }
    struct sweep_fig *f = malloc(sizeof *f);
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    if (fig_init(f, d, 0, err, errlen)) {
        free(f);
        return -1;
    }
    const struct paint_job pg = {f, d};
    const int rc = kick_canvas_paint(f->L.w, f->L.h, f->th->color.background, paint, &pg, rgba,
                                     err, errlen);
    free(f);
    return rc;
}

/* kick_sweep_plot_render as a kick_render_fn. */
static int render_figure(const void *d, uint8_t *rgba, char *err, size_t errlen)
{
    return kick_sweep_plot_render(d, rgba, err, errlen);
}

int kick_sweep_plot_png(const struct kick_figure *d, const char *dir, char *err, size_t errlen)
{
    if (check(d, err, errlen))
        return -1;
    return kick_render_figure_png(render_figure, d, d->w, d->h, d->compression, dir,
                                  KICK_FILE_SWEEP_PNG, err, errlen);
}
