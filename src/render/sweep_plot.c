/* sweep_plot.c - the picture of a parameter sweep, from its description
 * (see sweep_plot.h).
 *
 * Layout: a title bar (title, subtitle), then the body. A heatmap has its
 * axes on the left and a panel on the right: the colour bar with its ticks,
 * or the categories, and below them the legend of the marks. Line plots and
 * bifurcation diagrams use kick_plot_layout / kick_plot_frame over the whole
 * body; heatmaps and choice axes lay out their own frame (choices are
 * named under their column or beside their row, numbers may stand at the
 * grid's values, and heatmaps have no grid) and draw it with plot.c's
 * pieces (kick_plot_ticks, kick_plot_axes, kick_plot_labels). Every tick
 * step and tick label is plot.c's (kick_axis_fit, kick_axis_tick_label).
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
#include "render/text.h"

/* ------------------------------------------------------------------ */
/* Colours                                                             */

/* viridis at 0, 1/8, ..., 1 (perceptually uniform, readable in grey and
 * by most colour-blind readers); linear in between. */
static const uint8_t viridis[9][3] = {
    {0x44, 0x01, 0x54}, {0x47, 0x2d, 0x7b}, {0x3b, 0x52, 0x8b}, {0x2c, 0x72, 0x8e},
    {0x21, 0x90, 0x8c}, {0x27, 0xad, 0x81}, {0x5d, 0xc8, 0x63}, {0xaa, 0xdc, 0x32},
    {0xfd, 0xe7, 0x25},
};

struct kick_color kick_sweep_plot_colormap(double t)
{
    if (!(t > 0))
        t = 0;
    if (t > 1)
        t = 1;
    double f = t * 8;
    int i = (int)floor(f);
    if (i > 7)
        i = 7;
    f -= i;
    struct kick_color c;
    c.r = (uint8_t)lround(viridis[i][0] + f * (viridis[i + 1][0] - viridis[i][0]));
    c.g = (uint8_t)lround(viridis[i][1] + f * (viridis[i + 1][1] - viridis[i][1]));
    c.b = (uint8_t)lround(viridis[i][2] + f * (viridis[i + 1][2] - viridis[i][2]));
    c.a = 255;
    return c;
}

struct kick_color kick_sweep_plot_undefined_color(void)
{
    return (struct kick_color){0xc4, 0xc4, 0xc4, 255};
}

struct kick_color kick_sweep_plot_mark_color(void)
{
    return (struct kick_color){0x11, 0x11, 0x11, 255};
}

struct kick_color kick_sweep_plot_hatch_color(void)
{
    return (struct kick_color){0x6e, 0x6e, 0x6e, 255};
}

/* A reason's colour where it is a dot (a plot's undefined values): its
 * fill, darkened when hatched, so that the reasons stay apart. */
static struct kick_color reason_dot(const struct kick_figure_reason *w)
{
    return w->hatch ? kick_color_mix(w->color, kick_sweep_plot_hatch_color(), 0.5 * w->hatch)
                    : w->color;
}

static const struct kick_color white = {255, 255, 255, 255};

/* Categories: colours that lie away from viridis' purple-blue-green-yellow
 * path (each at least 90 apart in RGB from every colour of the map; a test
 * holds them to it), so that a category is never read as a value:
 * Okabe-Ito's sky blue, vermillion and reddish purple, a brown, Tol's
 * purple and pale pink. */
static const struct kick_color palette[] = {
    {0x56, 0xb4, 0xe9, 255}, {0xd5, 0x5e, 0x00, 255}, {0xcc, 0x79, 0xa7, 255},
    {0x88, 0x44, 0x11, 255}, {0xaa, 0x33, 0x77, 255}, {0xff, 0xaa, 0xbb, 255},
};

struct kick_color kick_sweep_plot_palette(size_t k)
{
    return palette[k % (sizeof palette / sizeof palette[0])];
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

/* A value with what it counts: "30 steps", "0.41 m/s". */
static void fmt_value(char *buf, size_t n, const struct kick_figure_values *fv, double v)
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
/* Axes of our own frame (heatmaps and choice axes)                    */

enum ax_kind { AX_NONE, AX_NUMERIC, AX_CHOICE };

struct ax {
    enum ax_kind kind;
    const struct kick_figure_axis *g;     /* the grid's axis (NULL: a value axis) */
    double lo, hi, step;                  /* coordinate range and numeric tick step */
    char label[200];
    int at_values;                        /* numeric: a tick at each grid value */
    double name_fs;                       /* choices: the size their names fit at */
    int name_every;                       /* choices: name every k-th */
};

/* A heatmap axis over a grid axis: numeric cells span the midpoints
 * between neighbouring values, choices the unit around their index. */
static void cell_edges(const struct kick_figure_axis *g, int i, double *e0, double *e1)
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

static void grid_range(const struct kick_figure_axis *g, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (int i = 0; i < g->count; i++) {
        double a, b;
        cell_edges(g, i, &a, &b);
        *lo = fmin(*lo, a);
        *hi = fmax(*hi, b);
    }
}

/* ------------------------------------------------------------------ */
/* The figure                                                          */

/* What a legend row's swatch shows. */
enum swatch {
    SWATCH_FILL,  /* a filled colour (a category, undefined cells) */
    SWATCH_BEST,  /* the best cell's outline */
    SWATCH_POINT, /* the reference point's marker */
    SWATCH_LINE,  /* a line */
    SWATCH_EDGE   /* the limit's white edge between two cells */
};

/* A row of a heatmap's legend. */
struct legend_row {
    enum swatch kind;        /* its swatch */
    struct kick_color color; /* the swatch's colour (FILL, LINE, EDGE) */
    int hatch;               /* FILL: a reason's hatching (0 none, 1 diagonal, 2 crossed) */
    enum kick_figure_point_style style; /* POINT: the marker */
    char text[200];          /* up to two lines beside it */
};
#define MAX_ROWS 12

#define MAX_XY_LEGEND 10 /* items of a plot's legend */

/* The description and what the layout made of it. */
struct fig {
    struct kick_sweep_plot_layout L; /* the public part of the layout */
    const struct kick_figure *d;     /* what is drawn: the page and the grid */
    const struct kick_figure_panel *p; /* the panel this lays out */
    const struct kick_theme *th;     /* the theme in use */
    const double *val;               /* p->values.v */
    size_t best;                     /* the best cell, (size_t)-1: none */
    size_t ties;                     /* cells with the best value */
    size_t n_undefined;              /* cells without a value (or an unknown category) */
    size_t n_why[KICK_FIGURE_MAX_REASONS]; /* of those, for each reason */
    const struct kick_figure_mark *points[KICK_FIGURE_MAX_MARKS]; /* the reference points
                                                                     in the grid */
    size_t n_points;
    const struct kick_figure_mark *limit; /* the limit (NULL: none) */
    double page_s;                    /* the title bar's scale (L.s: the panel's) */
    struct kick_title_bar bar;        /* title, subtitle, rule */
    struct kick_rect body, panel;     /* below the title bar; a heatmap's right-hand panel */
    struct ax x, y;                   /* own frame (heatmap, choice axes) */
    int own_frame;                    /* 1: x and y above; 0: kick_plot_frame */
    struct kick_legend_item legend[MAX_XY_LEGEND]; /* a plot's legend */
    char best_legend[160];            /* bars: the legend item of the outlined best bar */
    size_t nlegend;
    int cell_values;                  /* heatmap: every cell's value written in it */
    double cell_fs;                   /* px: the size they are written at */
    struct legend_row rows[MAX_ROWS]; /* a heatmap's legend of its marks */
    int n_rows;
};

static double sc(const struct fig *f) { return f->L.s; }

static int is_numeric(const struct kick_figure_axis *a)
{
    return a->kind == KICK_FIGURE_AXIS_NUMERIC;
}

/* The reference points (in the description's order) that lie in the grid
 * (two numeric axes: both their coordinates; one: their x). */
static void find_points(struct fig *f)
{
    const struct kick_figure *d = f->d;
    f->n_points = 0;
    for (size_t k = 0; k < f->p->n_marks; k++) {
        const struct kick_figure_mark *m = &f->p->marks[k];
        if (m->kind != KICK_MARK_POINT || !is_numeric(&d->x))
            continue;
        double lo, hi;
        grid_range(&d->x, &lo, &hi);
        if (!(m->x >= lo && m->x <= hi))
            continue;
        if (d->y.kind != KICK_FIGURE_AXIS_NONE) {
            if (!is_numeric(&d->y))
                continue;
            grid_range(&d->y, &lo, &hi);
            if (!(m->y >= lo && m->y <= hi))
                continue;
        }
        f->points[f->n_points++] = m;
    }
}

/* 1 when M is one of the points drawn. */
static int is_drawn_point(const struct fig *f, const struct kick_figure_mark *m)
{
    for (size_t k = 0; k < f->n_points; k++)
        if (f->points[k] == m)
            return 1;
    return 0;
}

static const struct kick_figure_mark *find_mark(const struct kick_figure_panel *p,
                                                enum kick_figure_mark_kind kind)
{
    for (size_t k = 0; k < p->n_marks; k++)
        if (p->marks[k].kind == kind)
            return &p->marks[k];
    return NULL;
}

static void add_row(struct fig *f, enum swatch kind, struct kick_color col, const char *text)
{
    if (f->n_rows >= MAX_ROWS)
        return;
    struct legend_row *it = &f->rows[f->n_rows++];
    memset(it, 0, sizeof *it);
    it->kind = kind;
    it->color = col;
    snprintf(it->text, sizeof it->text, "%s", text ? text : "");
}

/* Rows for the cells without a value: each reason that some cell has,
 * with its count, and the cells without a reason. */
static void add_reason_rows(struct fig *f)
{
    char buf[200];
    size_t with = 0;
    for (size_t k = 0; k < f->p->n_reasons; k++) {
        with += f->n_why[k];
        if (!f->n_why[k])
            continue;
        const struct kick_figure_reason *w = &f->p->reasons[k];
        snprintf(buf, sizeof buf, "%s \u00b7 %zu", w->label ? w->label : "undefined",
                 f->n_why[k]);
        add_row(f, SWATCH_FILL, w->color, buf);
        f->rows[f->n_rows - 1].hatch = w->hatch;
    }
    if (f->n_undefined > with) {
        snprintf(buf, sizeof buf, "undefined \u00b7 %zu", f->n_undefined - with);
        add_row(f, SWATCH_FILL, kick_sweep_plot_undefined_color(), buf);
    }
}

/* The colour range of the values: the defined values' extent (a single
 * value is widened); positive values spanning more than a factor 30 go on
 * a log scale when the description allows it. */
static void value_range(struct fig *f)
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

static struct kick_color cell_color(const struct fig *f, double v)
{
    if (f->p->n_categories)
        return kick_sweep_plot_category_color(f->p, v);
    return kick_sweep_plot_value_color(&f->L, v);
}

static int why_of(const struct fig *f, size_t i);

/* Cell I's fill: its value's colour, or its reason's. */
static struct kick_color cell_fill(const struct fig *f, size_t i)
{
    const int w = isfinite(f->val[i]) ? -1 : why_of(f, i);
    return w >= 0 ? f->p->reasons[w].color : cell_color(f, f->val[i]);
}

/* The dot of undefined cell I in a plot: its reason's, or plain grey. */
static struct kick_color undefined_dot(const struct fig *f, size_t i)
{
    const int w = why_of(f, i);
    return w >= 0 ? reason_dot(&f->p->reasons[w]) : kick_sweep_plot_undefined_color();
}

/* Hatching over box R: diagonal lines (1), or crossed (2), every 8 px, on
 * a lattice fixed to the picture so that neighbouring cells' lines meet. */
static void hatch_box(struct kick_canvas *c, const struct fig *f, struct kick_rect r, int style)
{
    if (style <= 0)
        return;
    const double s = sc(f), gap = 8 * s, lw = 1.3 * s;
    const struct kick_color hc = kick_sweep_plot_hatch_color();
    kick_canvas_clip(c, r.x, r.y, r.w, r.h);
    /* lines x - y = k (down to the right), from (r.y + k, r.y) */
    for (double k = floor((r.x - r.y - r.h) / gap) * gap; k <= r.x + r.w - r.y; k += gap)
        kick_canvas_line(c, r.y + k, r.y, r.y + r.h + k, r.y + r.h, lw, KICK_CAP_BUTT, hc);
    /* crossed: x + y = k */
    for (double k = floor((r.x + r.y) / gap) * gap; style >= 2 && k <= r.x + r.w + r.y + r.h;
         k += gap)
        kick_canvas_line(c, k - r.y, r.y, k - r.y - r.h, r.y + r.h, lw, KICK_CAP_BUTT, hc);
    kick_canvas_unclip(c);
}

/* A value's position along the colour bar, 0 (bottom) .. 1 (top). */
static double bar_t(const struct fig *f, double v)
{
    const struct kick_sweep_plot_layout *L = &f->L;
    if (L->log_scale)
        return (log10(v) - log10(L->lo)) / (log10(L->hi) - log10(L->lo));
    return (v - L->lo) / (L->hi - L->lo);
}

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
static void layout_page(struct fig *f)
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

#define MAX_TICKS KICK_AXIS_MAX_TICKS

/* A 1-2-5 step for LO..HI on LEN px (plot.c's kick_axis_fit). */
static double fit_step(double lo, double hi, double len, double min_px, double label_fs,
                       int whole)
{
    struct kick_axis a = {lo, hi, 1, 1};
    kick_axis_fit(&a, len, min_px, label_fs, whole);
    return a.step;
}

/* The ticks of a numeric axis at font size FS: at the grid's values, or at
 * the multiples of the step. */
static void numeric_ticks(const struct ax *x, double fs, struct kick_ticks *t)
{
    if (x->at_values) {
        kick_ticks_at_values(t, x->g->value, x->g->count, fs);
        return;
    }
    const struct kick_axis a = {x->lo, x->hi, x->step, 1};
    kick_ticks_of_axis(t, &a, fs);
}

/* Our frame: margins for ticks, names and labels; sets the plot's area. */
static void own_frame_layout(struct fig *f, struct kick_rect F)
{
    const struct kick_theme *th = f->th;
    double s = sc(f), tick_fs = th->font.tick * s;
    struct ax *x = &f->x, *y = &f->y;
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
static void ax_ticks_of(const struct fig *f, const struct ax *x, double max_w,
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

/* Ticks, numbers or names, axis lines over the cells' edges, labels (plot.c's
 * pieces); GRID: the numeric y grid first. */
static void own_frame_draw(struct kick_canvas *c, const struct fig *f, int grid)
{
    const struct kick_theme *th = f->th;
    const struct kick_plot *p = &f->L.plot;
    const struct kick_rect *a = &p->area;
    const struct ax *x = &f->x, *y = &f->y;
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

/* What the best cell is best at, and its value: "lowest cost of
 * transport: 0.012" (the mark's label; none given: "best"). */
static void best_label(const struct fig *f, char *buf, size_t n)
{
    char v[96];
    const struct kick_figure_mark *m = find_mark(f->p, KICK_MARK_BEST);
    fmt_value(v, sizeof v, &f->p->values, f->val[f->best]);
    snprintf(buf, n, "%s: %s", m && m->label && m->label[0] ? m->label : "best", v);
}

/* The same for the legend, with ties counted. */
static void best_text(const struct fig *f, char *buf, size_t n)
{
    char t[128];
    best_label(f, t, sizeof t);
    if (f->ties > 1)
        snprintf(buf, n, "%s (one of %zu cells with it)", t, f->ties);
    else
        snprintf(buf, n, "%s", t);
}

static void draw_panel(struct kick_canvas *c, struct fig *f, int draw);
static int limit_edges(struct kick_canvas *c, const struct fig *f);

/* A heatmap axis over a grid axis. */
static void grid_ax(struct ax *a, const struct kick_figure_axis *g)
{
    if (g->kind == KICK_FIGURE_AXIS_NONE) {
        a->kind = AX_NONE;
        a->lo = -0.5;
        a->hi = 0.5;
        return;
    }
    a->kind = is_numeric(g) ? AX_NUMERIC : AX_CHOICE;
    a->g = g;
    grid_range(g, &a->lo, &a->hi);
    snprintf(a->label, sizeof a->label, "%s", g->label ? g->label : "");
}

/* The right-hand panel's width and the heatmap's frame beside it. */
static void layout_heatmap(struct fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    double s = sc(f), m = kick_plot_margin(s);
    f->L.kind = KICK_SWEEP_PLOT_HEATMAP;
    f->own_frame = 1;
    grid_ax(&f->x, &d->x);
    grid_ax(&f->y, &d->y);
    double panel_w = fmin(400 * s, 0.3 * f->body.w), gap = 1.6 * m;
    struct kick_rect F = kick_rect_at(f->body.x, f->body.y, f->body.w - panel_w - gap, f->body.h);
    if (d->y.kind == KICK_FIGURE_AXIS_NONE) {
        /* A strip: one row of cells, not the whole height. */
        double tick_fs = th->font.tick * s, label_fs = th->font.label * s;
        double band = fmin(400 * s, 0.5 * F.h);
        F.h = band + 2 * kick_text_line_height(KICK_FACE_REGULAR, tick_fs)
              + kick_text_line_height(KICK_FACE_REGULAR, label_fs);
    }
    f->panel = kick_rect_at(F.x + F.w + gap, f->body.y, panel_w, f->body.h);
    own_frame_layout(f, F);

    /* Every cell's value written in it, when all of them fit. */
    f->cell_values = 0;
    if (!f->p->n_categories) {
        f->cell_fs = th->font.legend * s;
        int fits = 1;
        for (size_t i = 0; i < d->n_cells && fits; i++) {
            struct kick_rect cr = kick_sweep_plot_cell(&f->L, d, i);
            char buf[64];
            kick_format_number(buf, sizeof buf, f->val[i]);
            if (!isfinite(f->val[i]))
                buf[0] = 0;
            if (cr.w < kick_text_width(KICK_FACE_BOLD, f->cell_fs, buf) + 0.8 * f->cell_fs
                || cr.h < 1.6 * f->cell_fs)
                fits = 0;
        }
        f->cell_values = fits;
    }

    /* The legend of the marks: undefined cells, then the marks in the
     * description's order. */
    char buf[200];
    add_reason_rows(f);
    for (size_t k = 0; k < f->p->n_marks; k++) {
        const struct kick_figure_mark *mk = &f->p->marks[k];
        if (mk == f->limit && limit_edges(NULL, f) > 0)
            add_row(f, SWATCH_EDGE, white, mk->legend);
        if (mk->kind == KICK_MARK_BEST && f->best != (size_t)-1) {
            best_text(f, buf, sizeof buf);
            add_row(f, SWATCH_BEST, kick_sweep_plot_mark_color(), buf);
        }
        if (is_drawn_point(f, mk)) {
            add_row(f, SWATCH_POINT, kick_sweep_plot_mark_color(), mk->legend);
            f->rows[f->n_rows - 1].style = mk->style;
        }
    }
    draw_panel(NULL, f, 0);
}

/* ------------------------------------------------------------------ */
/* Line plots, bars and bifurcation diagrams                           */

static void layout_xy(struct fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    double s = sc(f);
    const struct kick_figure_axis *g = &d->x;
    int points = f->p->kind == KICK_SWEEP_PLOT_BIFURCATION;
    f->L.kind = f->p->kind;
    const char *xlabel = g->label ? g->label : "";
    const char *ylabel = f->p->values.label ? f->p->values.label : "";
    /* y: every value drawn (bifurcation: every point). */
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < d->n_cells; i++) {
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
    if (f->p->values.count || f->L.kind == KICK_SWEEP_PLOT_BARS) {
        lo = fmin(lo, 0);
        hi = fmax(hi, 0);
    }
    if (f->limit) {
        lo = fmin(lo, f->limit->x); /* the limit is always in view */
        hi = fmax(hi, f->limit->x);
    }
    struct kick_axis ya;
    kick_axis_nice(&ya, lo, hi, 0.08, 6);
    if (f->L.kind == KICK_SWEEP_PLOT_BARS && lo >= 0)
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
    } else {
        lg[f->nlegend++] = (struct kick_legend_item){f->p->values.name, th->color.hip,
                                                     is_numeric(g) ? 0 : 3};
        if (f->limit)
            lg[f->nlegend++] = (struct kick_legend_item){f->limit->legend_xy, th->color.fall, 1};
    }
    /* Undefined values: a dot under the axis in their reason's grey. */
    size_t with = 0;
    for (size_t k = 0; k < f->p->n_reasons && f->nlegend < MAX_XY_LEGEND; k++) {
        with += f->n_why[k];
        if (f->n_why[k])
            lg[f->nlegend++] = (struct kick_legend_item){f->p->reasons[k].label,
                                                         reason_dot(&f->p->reasons[k]), 2};
    }
    if (f->n_undefined > with && f->nlegend < MAX_XY_LEGEND)
        lg[f->nlegend++] = (struct kick_legend_item){"undefined",
                                                     kick_sweep_plot_undefined_color(), 2};
    if (f->p->kind == KICK_SWEEP_PLOT_BARS && f->best != (size_t)-1) {
        /* bars: the best one outlined, its value bold; the legend says of what */
        best_label(f, f->best_legend, sizeof f->best_legend);
        lg[f->nlegend++] = (struct kick_legend_item){f->best_legend,
                                                     kick_sweep_plot_mark_color(), 2};
    }
    for (size_t k = 0; k < f->n_points && f->nlegend < MAX_XY_LEGEND; k++)
        lg[f->nlegend++] = (struct kick_legend_item){f->points[k]->legend_xy,
                                                     kick_sweep_plot_mark_color(), 1};

    if (is_numeric(g)) {
        struct kick_axis xa;
        double xl, xh;
        grid_range(g, &xl, &xh);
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
    own_frame_layout(f, f->body);
}

/* ------------------------------------------------------------------ */
/* Public layout                                                       */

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
        if (p->kind != KICK_SWEEP_PLOT_HEATMAP && d->y.kind != KICK_FIGURE_AXIS_NONE) {
            snprintf(err, errlen, "only a heatmap has a second axis");
            return -1;
        }
        if ((p->kind == KICK_SWEEP_PLOT_LINE && !is_numeric(&d->x))
            || (p->kind == KICK_SWEEP_PLOT_BARS && d->x.kind != KICK_FIGURE_AXIS_CHOICE)
            || (p->kind == KICK_SWEEP_PLOT_BIFURCATION && !p->points)) {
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

/* The reason of undefined cell I (-1: none given, plain undefined). */
static int why_of(const struct fig *f, size_t i)
{
    if (!f->p->why || f->p->why[i] >= f->p->n_reasons)
        return -1;
    return f->p->why[i];
}

static int fig_layout(struct fig *f, const struct kick_figure *d, size_t panel, char *err,
                      size_t errlen);

/* Stacked panels share their x axis: every panel's data area from the
 * rightmost left edge to the leftmost right edge of them all. */
static int align_stacked(struct fig *f, char *err, size_t errlen)
{
    int cols, rows;
    panel_grid(f->d, &cols, &rows);
    if (cols != 1 || f->d->n_panels < 2)
        return 0;
    struct fig *g = malloc(sizeof *g);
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

static int fig_init(struct fig *f, const struct kick_figure *d, size_t panel, char *err,
                    size_t errlen)
{
    return fig_layout(f, d, panel, err, errlen) || align_stacked(f, err, errlen) ? -1 : 0;
}

/* Panel PANEL's layout on its own (fig_init lines it up with the others). */
static int fig_layout(struct fig *f, const struct kick_figure *d, size_t panel, char *err,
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
            const int w = why_of(f, i);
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
    if (f->p->kind == KICK_SWEEP_PLOT_HEATMAP)
        layout_heatmap(f);
    else
        layout_xy(f);
    return 0;
}

int kick_sweep_plot_layout(const struct kick_figure *d, struct kick_sweep_plot_layout *L,
                           char *err, size_t errlen)
{
    return kick_sweep_plot_panel_layout(d, 0, L, err, errlen);
}

int kick_sweep_plot_panel_layout(const struct kick_figure *d, size_t k,
                                 struct kick_sweep_plot_layout *L, char *err, size_t errlen)
{
    struct fig *f = malloc(sizeof *f);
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
    cell_edges(&d->x, ix, &x0, &x1);
    cell_edges(&d->y, iy, &y0, &y1);
    kick_plot_project(&L->plot, x0, y0, &px0, &py0);
    kick_plot_project(&L->plot, x1, y1, &px1, &py1);
    double a = round(fmin(px0, px1)), b = round(fmax(px0, px1));
    double c = round(fmin(py0, py1)), e = round(fmax(py0, py1));
    struct kick_rect out = {a, c, b - a, e - c};
    return out;
}

/* ------------------------------------------------------------------ */
/* Drawing                                                             */

static void draw_page(struct kick_canvas *c, const struct fig *f)
{
    const char *title = f->d->title && f->d->title[0] ? f->d->title : "kick sweep";
    kick_title_bar_draw(c, &f->bar, f->th, f->page_s, title, f->d->subtitle);
}

static double luminance(struct kick_color c)
{
    return (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255.0;
}

/* A label in a white box with a thin dark border; BOX gets where it went. */
static void label_box(struct kick_canvas *c, const struct fig *f, double x, double y, const char *text,
                      struct kick_rect *box, int draw)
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

static int overlaps(const struct kick_rect *a, const struct kick_rect *b)
{
    return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

static int inside(const struct kick_rect *a, const struct kick_rect *in)
{
    return a->x >= in->x && a->y >= in->y && a->x + a->w <= in->x + in->w
           && a->y + a->h <= in->y + in->h;
}

/* Places a box of W x H beside ANCHOR (right, left, above, below), inside
 * ROOM and clear of the AVOID boxes; the first that works, else the first
 * inside the panel's part of the picture. */
static struct kick_rect place(const struct fig *f, struct kick_rect anchor, double w, double h,
                              const struct kick_rect *room, const struct kick_rect *avoid, int navoid)
{
    double g = 8 * sc(f);
    struct kick_rect cand[4] = {
        {anchor.x + anchor.w + g, anchor.y + 0.5 * (anchor.h - h), w, h},
        {anchor.x - g - w, anchor.y + 0.5 * (anchor.h - h), w, h},
        {anchor.x + 0.5 * (anchor.w - w), anchor.y - g - h, w, h},
        {anchor.x + 0.5 * (anchor.w - w), anchor.y + anchor.h + g, w, h},
    };
    /* Passes: as they are inside ROOM; above or below, slid along inside
     * ROOM; anywhere in the panel's own part of the picture. */
    const struct kick_rect page = f->body;
    for (int pass = 0; pass < 3; pass++)
        for (int k = 0; k < 4; k++) {
            struct kick_rect b = cand[k];
            if (pass == 1) {
                if (k < 2 || w > room->w)
                    continue;
                b.x = fmin(fmax(b.x, room->x), room->x + room->w - w);
            }
            if (!inside(&b, pass == 2 ? &page : room))
                continue;
            int clear = 1;
            for (int j = 0; j < navoid; j++)
                if (overlaps(&b, &avoid[j]))
                    clear = 0;
            if (clear || pass == 2)
                return b;
        }
    return cand[0];
}

/* The best cell: a dark outline over a white one, at least 14 px. */
static struct kick_rect best_outline(const struct fig *f, struct kick_rect cell)
{
    double min = 16 * sc(f);
    if (cell.w < min) {
        cell.x -= 0.5 * (min - cell.w);
        cell.w = min;
    }
    if (cell.h < min) {
        cell.y -= 0.5 * (min - cell.h);
        cell.h = min;
    }
    return cell;
}

static void draw_best_outline(struct kick_canvas *c, const struct fig *f, struct kick_rect o)
{
    double s = sc(f);
    kick_canvas_rect_outline(c, o.x - 2 * s, o.y - 2 * s, o.w + 4 * s, o.h + 4 * s, 0, 7 * s, white);
    kick_canvas_rect_outline(c, o.x - 0.5 * s, o.y - 0.5 * s, o.w + s, o.h + s, 0, 3 * s,
                             kick_sweep_plot_mark_color());
}

/* The paper's point: a dark cross in a dark ring, both edged in white. */
static double point_radius(const struct fig *f) { return 14 * sc(f); }

static void draw_point_marker(struct kick_canvas *c, const struct fig *f,
                              enum kick_figure_point_style style, double x, double y)
{
    double s = sc(f), R = point_radius(f), arm = 0.62 * R;
    struct kick_color dark = kick_sweep_plot_mark_color();
    if (style == KICK_POINT_DIAMOND) {
        /* a white diamond edged dark, a dark dot in it */
        const double q = 1.15 * R, e = q + 3 * s;
        const double outer[8] = {x, y - e, x + e, y, x, y + e, x - e, y};
        const double inner[8] = {x, y - q, x + q, y, x, y + q, x - q, y};
        kick_canvas_quad_flat(c, outer, dark);
        kick_canvas_quad_flat(c, inner, white);
        kick_canvas_disc(c, x, y, 0.32 * R, dark);
        return;
    }
    kick_canvas_ring(c, x, y, R + 2.5 * s, 8 * s, white);
    kick_canvas_ring(c, x, y, R, 3 * s, dark);
    kick_canvas_line(c, x - arm, y - arm, x + arm, y + arm, 6.5 * s, KICK_CAP_ROUND, white);
    kick_canvas_line(c, x - arm, y + arm, x + arm, y - arm, 6.5 * s, KICK_CAP_ROUND, white);
    kick_canvas_line(c, x - arm, y - arm, x + arm, y + arm, 3 * s, KICK_CAP_ROUND, dark);
    kick_canvas_line(c, x - arm, y + arm, x + arm, y - arm, 3 * s, KICK_CAP_ROUND, dark);
}

/* The limit: a white line along each edge between a cell below it and
 * one at or above it (C NULL: only counts them). Returns the count. */
static int limit_edges(struct kick_canvas *c, const struct fig *f)
{
    const struct kick_figure *d = f->d;
    if (!f->limit)
        return 0;
    const double lim = f->limit->x;
    const size_t nx = (size_t)d->x.count, ny = d->n_cells / nx;
    double s = sc(f);
    int n = 0;
    for (size_t i = 0; i < d->n_cells; i++) {
        const size_t ix = i % nx, iy = i / nx;
        const size_t nb[2] = {ix + 1 < nx ? i + 1 : (size_t)-1, iy + 1 < ny ? i + nx : (size_t)-1};
        for (int k = 0; k < 2; k++) {
            size_t j = nb[k];
            if (j == (size_t)-1 || !isfinite(f->val[i]) || !isfinite(f->val[j])
                || (f->val[i] < lim) == (f->val[j] < lim))
                continue;
            n++;
            if (!c)
                continue;
            struct kick_rect a = kick_sweep_plot_cell(&f->L, d, i);
            if (k == 0) /* the right edge of i */
                kick_canvas_line(c, a.x + a.w, a.y, a.x + a.w, a.y + a.h, 4 * s, KICK_CAP_ROUND, white);
            else /* the top edge of i (y grows up the grid) */
                kick_canvas_line(c, a.x, a.y, a.x + a.w, a.y, 4 * s, KICK_CAP_ROUND, white);
        }
    }
    return n;
}

static void draw_heatmap(struct kick_canvas *c, const struct fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    const struct kick_rect *a = &f->L.plot.area;
    double s = sc(f);
    for (size_t i = 0; i < d->n_cells; i++) {
        struct kick_rect cr = kick_sweep_plot_cell(&f->L, d, i);
        if (cr.w >= 1 && cr.h >= 1)
            kick_canvas_rect(c, cr.x, cr.y, cr.w, cr.h, 0, cell_fill(f, i));
    }
    for (size_t i = 0; i < d->n_cells; i++) {
        const int w = isfinite(f->val[i]) ? -1 : why_of(f, i);
        if (w >= 0 && f->p->reasons[w].hatch)
            hatch_box(c, f, kick_sweep_plot_cell(&f->L, d, i), f->p->reasons[w].hatch);
    }
    double ppx[KICK_FIGURE_MAX_MARKS] = {0}, ppy[KICK_FIGURE_MAX_MARKS] = {0};
    const double R = point_radius(f) + 3 * s;
    for (size_t k = 0; k < f->n_points; k++)
        kick_plot_project(&f->L.plot, f->points[k]->x, f->points[k]->y, &ppx[k], &ppy[k]);
    if (f->cell_values) {
        char buf[64];
        for (size_t i = 0; i < d->n_cells; i++) {
            if (!isfinite(f->val[i]))
                continue;
            struct kick_rect cr = kick_sweep_plot_cell(&f->L, d, i);
            kick_format_number(buf, sizeof buf, f->val[i]);
            struct kick_color bg = cell_color(f, f->val[i]);
            struct kick_color tc = luminance(bg) > 0.5 ? th->color.text : white;
            enum kick_face face = i == f->best ? KICK_FACE_BOLD : KICK_FACE_REGULAR;
            double tx = cr.x + 0.5 * cr.w, tw = kick_text_width(face, f->cell_fs, buf);
            int hidden = 0;
            for (size_t k = 0; k < f->n_points; k++)
                if (ppx[k] + R > cr.x && ppx[k] - R < cr.x + cr.w && ppy[k] + R > cr.y
                    && ppy[k] - R < cr.y + cr.h) {
                    /* A point's marker is in this cell: the value beside it, or none. */
                    double room = ppx[k] - R - cr.x;
                    if (room < tw + 0.4 * f->cell_fs)
                        hidden = 1;
                    else
                        tx = cr.x + 0.5 * room;
                }
            if (hidden)
                continue;
            kick_text_draw(c, face, f->cell_fs, tx, cr.y + 0.5 * cr.h, KICK_CENTER, KICK_MIDDLE, tc,
                           buf, NULL);
        }
    }
    limit_edges(c, f);
    own_frame_draw(c, f, 0);

    /* The marks and their labels, kept apart. */
    struct kick_rect avoid[2 * KICK_FIGURE_MAX_MARKS + 2];
    int navoid = 0;
    struct kick_rect best_o = {0, 0, 0, 0}, point_a[KICK_FIGURE_MAX_MARKS];
    if (f->best != (size_t)-1) {
        best_o = best_outline(f, kick_sweep_plot_cell(&f->L, d, f->best));
        avoid[navoid++] = best_o;
    }
    for (size_t k = 0; k < f->n_points; k++) {
        point_a[k] = (struct kick_rect){ppx[k] - R, ppy[k] - R, 2 * R, 2 * R};
        avoid[navoid++] = point_a[k];
    }
    if (f->best != (size_t)-1)
        draw_best_outline(c, f, best_o);
    for (size_t k = 0; k < f->n_points; k++)
        draw_point_marker(c, f, f->points[k]->style, ppx[k], ppy[k]);
    /* Labels beside the marks, unless every cell has its value written in
     * it (they would hide their neighbours'; the legend names the marks). */
    if (f->cell_values)
        return;
    struct kick_rect box;
    if (f->best != (size_t)-1) {
        char t[200];
        best_label(f, t, sizeof t);
        label_box(c, f, 0, 0, t, &box, 0);
        box = place(f, best_o, box.w, box.h, a, avoid, navoid);
        label_box(c, f, box.x, box.y, t, &box, 1);
        avoid[navoid++] = box;
    }
    for (size_t k = 0; k < f->n_points; k++) {
        if (!f->points[k]->label)
            continue;
        label_box(c, f, 0, 0, f->points[k]->label, &box, 0);
        box = place(f, point_a[k], box.w, box.h, a, avoid, navoid);
        label_box(c, f, box.x, box.y, f->points[k]->label, &box, 1);
        avoid[navoid++] = box;
    }
}

/* The swatch of a legend row in the panel, in the box X, Y, W, H. */
static void draw_swatch(struct kick_canvas *c, const struct fig *f, const struct legend_row *it,
                        double x, double y, double w, double h)
{
    double s = sc(f);
    switch (it->kind) {
    case SWATCH_BEST: {
        struct kick_color fill = kick_sweep_plot_colormap(0.85);
        kick_canvas_rect(c, x, y, w, h, 0, fill);
        draw_best_outline(c, f, (struct kick_rect){x + 2 * s, y + 2 * s, w - 4 * s, h - 4 * s});
        break;
    }
    case SWATCH_POINT: {
        double cx = x + 0.5 * w, cy = y + 0.5 * h;
        kick_canvas_rect(c, x, y, w, h, 0, kick_sweep_plot_colormap(0.35));
        draw_point_marker(c, f, it->style, cx, cy);
        break;
    }
    case SWATCH_LINE:
        kick_canvas_line(c, x, y + 0.5 * h, x + w, y + 0.5 * h, 3 * s, KICK_CAP_BUTT, it->color);
        break;
    case SWATCH_EDGE: /* the limit between a cell below it and one above */
        kick_canvas_rect(c, x, y, 0.5 * w, h, 0, kick_sweep_plot_colormap(0.08));
        kick_canvas_rect(c, x + 0.5 * w, y, 0.5 * w, h, 0, kick_sweep_plot_colormap(0.3));
        kick_canvas_line(c, x + 0.5 * w, y, x + 0.5 * w, y + h, 4 * s, KICK_CAP_BUTT, it->color);
        break;
    case SWATCH_FILL:
        kick_canvas_rect(c, x, y, w, h, 0, it->color);
        hatch_box(c, f, (struct kick_rect){x, y, w, h}, it->hatch);
        kick_canvas_rect_outline(c, x, y, w, h, 0, 1 * s,
                                 kick_color_mix(it->color, f->th->color.axis, 0.35));
    }
}

/* Legend rows: swatch and up to three lines of text. Returns the height used
 * (DRAW 0: measures only). */
static double draw_rows(struct kick_canvas *c, const struct fig *f, const struct legend_row *items,
                        int n, double x, double y, double w, int draw)
{
    const struct kick_theme *th = f->th;
    double s = sc(f), fs = th->font.legend * s, lh = kick_text_line_height(KICK_FACE_REGULAR, fs);
    double sw = 1.9 * fs, sh = 1.3 * fs, tx = x + sw + 0.6 * fs, y0 = y;
    for (int k = 0; k < n; k++) {
        char lines[4][KICK_WRAP_LEN];
        int nl = kick_text_wrap(KICK_FACE_REGULAR, fs, items[k].text, x + w - tx, lines, 3);
        double rh = fmax(sh, nl * lh);
        if (draw) {
            draw_swatch(c, f, &items[k], x, y + 0.5 * (rh - sh), sw, sh);
            double ty = y + 0.5 * (rh - nl * lh);
            for (int j = 0; j < nl; j++)
                kick_text_fit(c, KICK_FACE_REGULAR, fs, tx, ty + j * lh, KICK_LEFT, KICK_TOP,
                         th->color.text, lines[j], x + w - tx);
        }
        y += rh + 0.55 * fs;
    }
    return y - y0;
}


/* The panel beside a heatmap; DRAW 0: only sets the colour bar's place. */
static void draw_panel(struct kick_canvas *c, struct fig *f, int draw)
{
    const struct kick_theme *th = f->th;
    const struct kick_figure *d = f->d;
    const struct kick_rect *P = &f->panel, *a = &f->L.plot.area;
    double s = sc(f), label_fs = th->font.label * s, tick_fs = th->font.tick * s;
    double leg_fs = th->font.legend * s, tl = th->line.tick_length * s, pad = 0.45 * tick_fs;
    double y = P->y;
    char lines[4][KICK_WRAP_LEN];
    /* The measure: its name, and what it is. */
    int nl = kick_text_wrap(KICK_FACE_BOLD, label_fs,
                            f->p->values.label ? f->p->values.label : "", P->w, lines, 2);
    for (int j = 0; j < nl; j++) {
        if (draw)
            kick_text_fit(c, KICK_FACE_BOLD, label_fs, P->x, y, KICK_LEFT, KICK_TOP, th->color.text,
                     lines[j], P->w);
        y += kick_text_line_height(KICK_FACE_BOLD, label_fs);
    }
    char about[300];
    snprintf(about, sizeof about, "%s%s", f->p->values.about ? f->p->values.about : "",
             f->L.log_scale ? " (log scale)" : "");
    nl = kick_text_wrap(KICK_FACE_REGULAR, leg_fs, about, P->w, lines, 3);
    for (int j = 0; j < nl; j++) {
        if (draw)
            kick_text_fit(c, KICK_FACE_REGULAR, leg_fs, P->x, y, KICK_LEFT, KICK_TOP, th->color.muted,
                     lines[j], P->w);
        y += kick_text_line_height(KICK_FACE_REGULAR, leg_fs);
    }
    y += 1.2 * pad;

    if (f->p->n_categories) {
        f->L.colorbar = (struct kick_rect){0, 0, 0, 0};
        if (!draw)
            return;
        /* The categories, with their counts. */
        struct legend_row items[MAX_ROWS];
        int n = 0;
        for (size_t k = 0; k < f->p->n_categories && n < MAX_ROWS - 1; k++) {
            const struct kick_figure_category *cat = &f->p->categories[k];
            size_t count = 0;
            for (size_t i = 0; i < d->n_cells; i++)
                if (f->val[i] == cat->value)
                    count++;
            if (!cat->always && count == 0)
                continue;
            memset(&items[n], 0, sizeof items[n]);
            items[n].kind = SWATCH_FILL;
            items[n].color = cat->color;
            snprintf(items[n].text, sizeof items[n].text, "%s \u00b7 %zu", cat->label, count);
            n++;
        }
        y += draw_rows(c, f, items, n, P->x, y, P->w, 1) + pad;
        draw_rows(c, f, f->rows, f->n_rows, P->x, y, P->w, 1);
        return;
    }

    /* The colour bar: from here down to the marks' legend. */
    double marks_h = draw_rows(c, f, f->rows, f->n_rows, P->x, 0, P->w, 0);
    double bw = 36 * s;
    double top = fmax(y + 0.5 * tick_fs, a->y);
    const int strip = d->y.kind == KICK_FIGURE_AXIS_NONE;
    double bottom = (strip ? P->y + P->h : a->y + a->h) - marks_h
                    - (f->n_rows ? 1.5 * label_fs : 0);
    if (strip)
        bottom = fmin(bottom, top + 420 * s);
    if (bottom - top < 120 * s)
        bottom = top + 120 * s;
    struct kick_rect bar = {round(P->x), round(top), round(bw), round(bottom) - round(top)};
    f->L.colorbar = bar;
    if (!draw)
        return;
    /* One band per pixel row: the top row is the top colour, the bottom row
     * the bottom one. */
    for (int j = 0; j < (int)bar.h; j++) {
        double t = 1.0 - j / fmax(bar.h - 1, 1);
        kick_canvas_rect(c, bar.x, bar.y + j, bar.w, 1, 0, kick_sweep_plot_colormap(t));
    }
    kick_canvas_rect_outline(c, bar.x, bar.y, bar.w, bar.h, 0, 1.2 * s, th->color.axis);
    /* Ticks. */
    double tv[MAX_TICKS];
    int nt = 0;
    struct kick_axis ba = {f->L.lo, f->L.hi, 1, 1};
    if (f->L.log_scale) {
        nt = kick_axis_log_ticks(f->L.lo, f->L.hi, tv, MAX_TICKS);
    } else {
        kick_axis_fit(&ba, bar.h, 2.2 * tick_fs, 0, f->p->values.count);
        nt = kick_axis_ticks(&ba, tv, MAX_TICKS);
    }
    const double lim = f->limit ? f->limit->x : NAN;
    int unit_mark = f->limit && f->L.lo <= lim && f->L.hi >= lim;
    double y1 = 0;
    if (unit_mark)
        y1 = bar.y + bar.h * (1 - bar_t(f, lim));
    char buf[64];
    for (int k = 0; k < nt; k++) {
        double ty = bar.y + bar.h * (1 - bar_t(f, tv[k]));
        if (unit_mark && fabs(ty - y1) < 1.1 * kick_text_line_height(KICK_FACE_REGULAR, tick_fs))
            continue; /* the limit's label stands there */
        kick_canvas_line(c, bar.x + bar.w, ty, bar.x + bar.w + tl, ty, th->line.tick * s,
                         KICK_CAP_BUTT, th->color.axis);
        if (f->L.log_scale)
            kick_format_number(buf, sizeof buf, tv[k]);
        else
            kick_axis_tick_label(buf, sizeof buf, tv[k], &ba);
        kick_text_draw(c, KICK_FACE_REGULAR, tick_fs, bar.x + bar.w + tl + pad, ty, KICK_LEFT,
                       KICK_MIDDLE, th->color.text, buf, NULL);
    }
    if (unit_mark) {
        kick_canvas_line(c, bar.x - tl, y1, bar.x + bar.w + tl, y1, 5 * s, KICK_CAP_BUTT, white);
        kick_canvas_line(c, bar.x - tl, y1, bar.x + bar.w + tl, y1, 2.5 * s, KICK_CAP_BUTT,
                         kick_sweep_plot_mark_color());
        kick_text_draw(c, KICK_FACE_BOLD, tick_fs, bar.x + bar.w + tl + pad, y1, KICK_LEFT,
                       KICK_MIDDLE, th->color.text, f->limit->label ? f->limit->label : "", NULL);
        kick_text_draw(c, KICK_FACE_REGULAR, leg_fs, bar.x + bar.w + tl + pad,
                       y1 + 0.6 * kick_text_line_height(KICK_FACE_REGULAR, tick_fs), KICK_LEFT,
                       KICK_TOP, th->color.muted, f->limit->note ? f->limit->note : "", NULL);
    } else if (f->limit) {
        const char *note = f->L.hi < lim ? f->limit->all_below : f->limit->all_above;
        kick_text_fit(c, KICK_FACE_REGULAR, leg_fs, P->x, bar.y + bar.h + 0.5 * pad, KICK_LEFT,
                      KICK_TOP, th->color.muted, note ? note : "", P->w);
    }
    draw_rows(c, f, f->rows, f->n_rows, P->x, bar.y + bar.h + 1.5 * label_fs, P->w, 1);
}

/* How much of the line plot's line and markers box B covers (points about
 * 4 px apart along the line). */
static long line_hits(const struct fig *f, const struct kick_rect *b)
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

/* Line plots, bars and bifurcation diagrams. */
static void draw_xy(struct kick_canvas *c, const struct fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    const struct kick_plot *p = &f->L.plot;
    const struct kick_rect *a = &p->area;
    const struct kick_figure_axis *g = &d->x;
    double s = sc(f), px, py, px1, py1;
    struct kick_color line = th->color.hip, dark = kick_sweep_plot_mark_color();
    if (f->own_frame) {
        own_frame_draw(c, f, 1);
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
    double base_y;
    kick_plot_project(p, p->x.lo, fmax(p->y.lo, fmin(0.0, p->y.hi)), &px, &base_y);
    double ymark;
    kick_plot_project(p, p->x.lo, p->y.lo, &px, &ymark);
    ymark -= 12 * s; /* where undefined values are shown */
    if (f->L.kind == KICK_SWEEP_PLOT_BIFURCATION) {
        struct kick_color faded = kick_color_mix(line, th->color.background, 0.7);
        for (int pass = 0; pass < 2; pass++)
            for (size_t i = 0; i < d->n_cells; i++) {
                const struct kick_figure_points *pt = &f->p->points[i];
                double xv = is_numeric(g) ? g->value[i] : (double)i;
                if (pt->n <= 0) {
                    if (pass == 1) {
                        kick_plot_project(p, xv, p->y.lo, &px, &py);
                        kick_canvas_disc(c, px, ymark, 4 * s, undefined_dot(f, i));
                    }
                    continue;
                }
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
        return;
    }
    if (f->L.kind == KICK_SWEEP_PLOT_BARS) {
        double slot = a->w / g->count, bw = fmin(0.62 * slot, 160 * s);
        for (size_t i = 0; i < d->n_cells; i++) {
            kick_plot_project(p, (double)i, 0, &px, &py);
            if (!isfinite(f->val[i])) {
                const int w = why_of(f, i);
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
            fmt_value(v, sizeof v, &f->p->values, f->val[i]);
            int up = py1 <= base_y;
            kick_text_draw(c, i == f->best ? KICK_FACE_BOLD : KICK_FACE_REGULAR,
                           th->font.legend * s, px, up ? py1 - 6 * s : py1 + 6 * s, KICK_CENTER,
                           up ? KICK_BOTTOM : KICK_TOP, th->color.text, v, NULL);
            if (i == f->best)
                draw_best_outline(c, f, (struct kick_rect){px - 0.5 * bw, y0, bw, fmax(h, 1)});
        }
        kick_canvas_unclip(c);
        return;
    }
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
        if (!isfinite(f->val[i])) {
            kick_plot_project(p, g->value[i], p->y.lo, &px, &py);
            kick_canvas_disc(c, px, ymark, 4 * s, undefined_dot(f, i));
            continue;
        }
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
        best_label(f, t, sizeof t);
        struct kick_rect box;
        label_box(c, f, 0, 0, t, &box, 0);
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
            long score = line_hits(f, &cand[k]) + (inside(&cand[k], a) ? 0 : 100000);
            if (best_score < 0 || score < best_score) {
                best_score = score;
                box = cand[k];
            }
        }
        label_box(c, f, box.x, box.y, t, &box, 1);
    }
}

static void draw(struct kick_canvas *c, struct fig *f)
{
    if (f->L.kind == KICK_SWEEP_PLOT_HEATMAP) {
        draw_heatmap(c, f);
        draw_panel(c, f, 1);
    } else {
        draw_xy(c, f);
    }
}

/* What paint draws: the figure, and where each panel is laid out. */
struct paint_job {
    struct fig *f;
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
    struct fig *f = malloc(sizeof *f);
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
