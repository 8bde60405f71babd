/* sweep_heatmap.c - a heatmap: one colour per grid cell, from the colour
 * map (viridis, linear or log) or from the categories; undefined cells grey
 * or their reason's grey, hatched; every cell's value written in it when all
 * fit; the best cell outlined, the reference points marked, a limit drawn as
 * white edges between the cells either side of it, their labels kept apart.
 * One axis: a strip of cells. Its axes are on the left (our own frame,
 * sweep_axes.c), and on the right a panel: the measure's name, the colour
 * bar with its ticks or the categories with their counts, and below them
 * the legend of the marks. Cells have their edges on whole pixels, so
 * neighbours meet without a seam and every cell is exactly its colour.
 */
#include "render/sweep_kind.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "render/sweep_plot.h"
#include "render/text.h"

#define MAX_TICKS KICK_AXIS_MAX_TICKS

/* 1 when M is one of the points drawn. */
static int is_drawn_point(const struct sweep_fig *f, const struct kick_figure_mark *m)
{
    for (size_t k = 0; k < f->n_points; k++)
        if (f->points[k] == m)
            return 1;
    return 0;
}

static void add_row(struct sweep_fig *f, enum sweep_swatch kind, struct kick_color col,
                    const char *text)
{
    if (f->n_rows >= MAX_ROWS)
        return;
    struct sweep_row *it = &f->rows[f->n_rows++];
    memset(it, 0, sizeof *it);
    it->kind = kind;
    it->color = col;
    snprintf(it->text, sizeof it->text, "%s", text ? text : "");
}

/* Rows for the cells without a value: each reason that some cell has,
 * with its count, and the cells without a reason. */
static void add_reason_rows(struct sweep_fig *f)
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

static struct kick_color cell_color(const struct sweep_fig *f, double v)
{
    if (f->p->n_categories)
        return kick_sweep_plot_category_color(f->p, v);
    return kick_sweep_plot_value_color(&f->L, v);
}

/* Cell I's fill: its value's colour, or its reason's. */
static struct kick_color cell_fill(const struct sweep_fig *f, size_t i)
{
    const int w = isfinite(f->val[i]) ? -1 : kick_sweep_why(f, i);
    return w >= 0 ? f->p->reasons[w].color : cell_color(f, f->val[i]);
}

/* Hatching over box R: diagonal lines (1), or crossed (2), every 8 px, on
 * a lattice fixed to the picture so that neighbouring cells' lines meet. */
static void hatch_box(struct kick_canvas *c, const struct sweep_fig *f, struct kick_rect r,
                      int style)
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
static double bar_t(const struct sweep_fig *f, double v)
{
    const struct kick_sweep_plot_layout *L = &f->L;
    if (L->log_scale)
        return (log10(v) - log10(L->lo)) / (log10(L->hi) - log10(L->lo));
    return (v - L->lo) / (L->hi - L->lo);
}

/* The same for the legend, with ties counted. */
static void best_text(const struct sweep_fig *f, char *buf, size_t n)
{
    char t[128];
    kick_sweep_best_label(f, t, sizeof t);
    if (f->ties > 1)
        snprintf(buf, n, "%s (one of %zu cells with it)", t, f->ties);
    else
        snprintf(buf, n, "%s", t);
}

static double luminance(struct kick_color c)
{
    return (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255.0;
}

static int overlaps(const struct kick_rect *a, const struct kick_rect *b)
{
    return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

/* Places a box of W x H beside ANCHOR (right, left, above, below), inside
 * ROOM and clear of the AVOID boxes; the first that works, else the first
 * inside the panel's part of the picture. */
static struct kick_rect place(const struct sweep_fig *f, struct kick_rect anchor, double w,
                              double h, const struct kick_rect *room, const struct kick_rect *avoid,
                              int navoid)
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
            if (!kick_sweep_inside(&b, pass == 2 ? &page : room))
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
static struct kick_rect best_outline(const struct sweep_fig *f, struct kick_rect cell)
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

/* The paper's point: a dark cross in a dark ring, both edged in white. */
static double point_radius(const struct sweep_fig *f) { return 14 * sc(f); }

static void draw_point_marker(struct kick_canvas *c, const struct sweep_fig *f,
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
static int limit_edges(struct kick_canvas *c, const struct sweep_fig *f)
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

/* The swatch of a legend row in the panel, in the box X, Y, W, H. */
static void draw_swatch(struct kick_canvas *c, const struct sweep_fig *f,
                        const struct sweep_row *it, double x, double y, double w, double h)
{
    double s = sc(f);
    switch (it->kind) {
    case SWATCH_BEST: {
        struct kick_color fill = kick_sweep_plot_colormap(0.85);
        kick_canvas_rect(c, x, y, w, h, 0, fill);
        kick_sweep_best_outline(c, f,
                                (struct kick_rect){x + 2 * s, y + 2 * s, w - 4 * s, h - 4 * s});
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
static double draw_rows(struct kick_canvas *c, const struct sweep_fig *f,
                        const struct sweep_row *items, int n, double x, double y, double w,
                        int draw)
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

/* The panel's heading: the measure's name, and what it is (DRAW 0: only
 * measured). Returns where what follows starts. */
static double panel_heading(struct kick_canvas *c, const struct sweep_fig *f, int draw)
{
    const struct kick_theme *th = f->th;
    const struct kick_rect *P = &f->panel;
    double s = sc(f), label_fs = th->font.label * s, tick_fs = th->font.tick * s;
    double leg_fs = th->font.legend * s, pad = 0.45 * tick_fs;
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
    return y;
}

/* The categories with their counts under the heading, from Y, then the
 * legend of the marks. */
static void draw_categories(struct kick_canvas *c, const struct sweep_fig *f, double y)
{
    const struct kick_figure *d = f->d;
    const struct kick_rect *P = &f->panel;
    const double tick_fs = f->th->font.tick * sc(f), pad = 0.45 * tick_fs;
    /* The categories, with their counts. */
    struct sweep_row items[MAX_ROWS];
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
}

/* 1 when every cell with a value has the same one, *V (at least two
 * such cells, *N of them): a colour bar would spread one number over a
 * made-up range. */
static int constant_value(const struct sweep_fig *f, double *v, size_t *n)
{
    *n = 0;
    *v = NAN;
    for (size_t i = 0; i < f->d->n_cells; i++) {
        if (!isfinite(f->val[i]))
            continue;
        if (*n > 0 && f->val[i] != *v)
            return 0;
        *v = f->val[i];
        (*n)++;
    }
    return *n > 1;
}

/* A constant measure's value written under the heading, from Y, with the
 * cells' colour as its swatch and their count, then the legend of the
 * marks. */
static void draw_constant(struct kick_canvas *c, const struct sweep_fig *f, double y, double v,
                          size_t n)
{
    const struct kick_rect *P = &f->panel;
    const double tick_fs = f->th->font.tick * sc(f), pad = 0.45 * tick_fs;
    struct sweep_row item;
    memset(&item, 0, sizeof item);
    item.kind = SWATCH_FILL;
    item.color = cell_color(f, v);
    char num[100];
    kick_sweep_value_text(num, sizeof num, &f->p->values, v);
    snprintf(item.text, sizeof item.text, "%s in every cell%s \u00b7 %zu", num,
             n < f->d->n_cells ? " with a value" : "", n);
    y += draw_rows(c, f, &item, 1, P->x, y, P->w, 1) + pad;
    draw_rows(c, f, f->rows, f->n_rows, P->x, y, P->w, 1);
}

/* The colour bar from Y down to the legend of the marks, its ticks and the
 * limit's mark on it, then that legend (DRAW 0: only sets where the bar
 * goes). */
static void draw_colorbar(struct kick_canvas *c, struct sweep_fig *f, double y, int draw)
{
    const struct kick_theme *th = f->th;
    const struct kick_figure *d = f->d;
    const struct kick_rect *P = &f->panel, *a = &f->L.plot.area;
    double s = sc(f), label_fs = th->font.label * s, tick_fs = th->font.tick * s;
    double leg_fs = th->font.legend * s, tl = th->line.tick_length * s, pad = 0.45 * tick_fs;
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
/* The panel beside a heatmap; DRAW 0: only sets the colour bar's place. */
static void draw_panel(struct kick_canvas *c, struct sweep_fig *f, int draw)
{
    const double y = panel_heading(c, f, draw);
    double v = NAN;
    size_t nv = 0;
    if (!f->p->n_categories && constant_value(f, &v, &nv)) {
        f->L.colorbar = (struct kick_rect){0, 0, 0, 0};
        if (draw)
            draw_constant(c, f, y, v, nv);
        return;
    }
    if (!f->p->n_categories) {
        draw_colorbar(c, f, y, draw);
        return;
    }
    f->L.colorbar = (struct kick_rect){0, 0, 0, 0};
    if (draw)
        draw_categories(c, f, y);
}

/* The right-hand panel's width and the heatmap's frame beside it. */
static void layout_heatmap(struct sweep_fig *f)
{
    const struct kick_figure *d = f->d;
    const struct kick_theme *th = f->th;
    double s = sc(f), m = kick_plot_margin(s);
    f->own_frame = 1;
    kick_sweep_grid_axis(&f->x, &d->x);
    kick_sweep_grid_axis(&f->y, &d->y);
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
    kick_sweep_frame_layout(f, F);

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

static void draw_heatmap(struct kick_canvas *c, const struct sweep_fig *f)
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
        const int w = isfinite(f->val[i]) ? -1 : kick_sweep_why(f, i);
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
    kick_sweep_frame_draw(c, f, 0);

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
        kick_sweep_best_outline(c, f, best_o);
    for (size_t k = 0; k < f->n_points; k++)
        draw_point_marker(c, f, f->points[k]->style, ppx[k], ppy[k]);
    /* Labels beside the marks, unless every cell has its value written in
     * it (they would hide their neighbours'; the legend names the marks). */
    if (f->cell_values)
        return;
    struct kick_rect box;
    if (f->best != (size_t)-1) {
        char t[200];
        kick_sweep_best_label(f, t, sizeof t);
        kick_sweep_label_box(c, f, 0, 0, t, &box, 0);
        box = place(f, best_o, box.w, box.h, a, avoid, navoid);
        kick_sweep_label_box(c, f, box.x, box.y, t, &box, 1);
        avoid[navoid++] = box;
    }
    for (size_t k = 0; k < f->n_points; k++) {
        if (!f->points[k]->label)
            continue;
        kick_sweep_label_box(c, f, 0, 0, f->points[k]->label, &box, 0);
        box = place(f, point_a[k], box.w, box.h, a, avoid, navoid);
        kick_sweep_label_box(c, f, box.x, box.y, f->points[k]->label, &box, 1);
        avoid[navoid++] = box;
    }
}

static void draw(struct kick_canvas *c, struct sweep_fig *f)
{
    draw_heatmap(c, f);
    draw_panel(c, f, 1);
}

/* Every panel can be a heatmap (two axes, or one as a strip). */
static int heatmap_fits(const struct kick_figure *d, const struct kick_figure_panel *p)
{
    (void)d;
    (void)p;
    return 1;
}

const struct kick_sweep_kind kick_sweep_heatmap = {
    .kind = KICK_SWEEP_PLOT_HEATMAP, .two_axes = 1, .fits = heatmap_fits,
    .layout = layout_heatmap, .draw = draw,
};
