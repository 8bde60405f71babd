/* plot.c - axes, ticks, legends, curves (see plot.h). */
#include "render/plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "media/png.h"
#include "render/gl.h"
#include "render/render.h"
#include "render/text.h"

struct kick_rect kick_rect_at(double x, double y, double w, double h)
{
    struct kick_rect r = {x, y, w > 1 ? w : 1, h > 1 ? h : 1};
    return r;
}

/* The 1-2-5 number nearest to RAW (in ratio). */
static double nice_step(double raw)
{
    if (!(raw > 0) || !isfinite(raw))
        return 1;
    double e = floor(log10(raw));
    double base = pow(10, e), f = raw / base;
    double m = f < 1.5 ? 1 : f < 3.2 ? 2 : f < 7.1 ? 5 : 10;
    return m * base;
}

/* The 1-2-5 number after STEP. */
static double next_step(double step)
{
    double e = floor(log10(step) + 1e-9);
    double base = pow(10, e), f = step / base;
    double m = f < 1.5 ? 2 : f < 3.5 ? 5 : 10;
    return m * base;
}

void kick_axis_nice(struct kick_axis *a, double lo, double hi, double margin, int ticks)
{
    if (!isfinite(lo) || !isfinite(hi)) {
        lo = -1;
        hi = 1;
    }
    if (hi < lo) {
        double t = lo;
        lo = hi;
        hi = t;
    }
    double span = hi - lo;
    if (span < 1e-9) {
        double pad = fmax(fabs(lo) * 0.1, 0.1);
        lo -= pad;
        hi += pad;
        span = hi - lo;
    }
    lo -= margin * span;
    hi += margin * span;
    if (ticks < 2)
        ticks = 2;
    a->lo = lo;
    a->hi = hi;
    a->unit = 1;
    a->step = nice_step((hi - lo) / ticks);
    /* At least two ticks inside. */
    while (floor(hi / a->step) - ceil(lo / a->step) < 1 && a->step > 1e-12)
        a->step = nice_step(a->step * 0.45);
    /* No more than about TICKS + 2 ticks. */
    while ((hi - lo) / a->step > ticks + 2)
        a->step = next_step(a->step);
}

/* How much data one unit of A's labels is. */
static double unit_of(const struct kick_axis *a)
{
    return a->unit > 0 ? a->unit : 1;
}

void kick_axis_nice_in(struct kick_axis *a, double lo, double hi, double margin, int ticks,
                       double u)
{
    if (!(u > 0) || !isfinite(u))
        u = 1;
    kick_axis_nice(a, lo / u, hi / u, margin, ticks);
    a->lo *= u;
    a->hi *= u;
    a->step *= u;
    a->unit = u;
}

void kick_axis_label(char *buf, size_t n, double v, double step)
{
    int dec = 0;
    if (step > 0 && step < 1) {
        dec = (int)ceil(-log10(step) - 1e-9);
        /* 0.25-like steps are not produced (1-2-5), so this is enough. */
    }
    if (fabs(v) < step * 1e-6)
        v = 0;
    char tmp[64];
    snprintf(tmp, sizeof tmp, "%.*f", dec, fabs(v));
    snprintf(buf, n, "%s%s", v < 0 ? "\u2212" : "", tmp);
}

/* Drops a decimal number's trailing zeros, and its point when nothing follows. */
static void strip_zeros(char *tmp)
{
    if (!strchr(tmp, '.'))
        return;
    size_t l = strlen(tmp);
    while (l > 0 && tmp[l - 1] == '0')
        tmp[--l] = 0;
    if (l > 0 && tmp[l - 1] == '.')
        tmp[--l] = 0;
}

void kick_format_number(char *buf, size_t n, double v)
{
    if (!isfinite(v)) {
        snprintf(buf, n, "undefined");
        return;
    }
    const char *minus = v < 0 ? "\u2212" : "";
    double a = fabs(v);
    char tmp[64];
    if (a == 0) {
        snprintf(buf, n, "0");
        return;
    }
    if (a >= 1e-3 && a < 1e6) {
        int e = (int)floor(log10(a));
        int dec = 2 - e;
        if (dec < 0)
            dec = 0;
        snprintf(tmp, sizeof tmp, "%.*f", dec, a);
        strip_zeros(tmp);
        snprintf(buf, n, "%s%s", minus, tmp);
        return;
    }
    static const char *const sup[10] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                        "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
    int e = (int)floor(log10(a));
    double mant = a / pow(10, e);
    if (mant >= 9.995) {
        mant /= 10;
        e++;
    }
    char ex[64] = "";
    if (e < 0)
        strcat(ex, "\u207b");
    char digits[16];
    snprintf(digits, sizeof digits, "%d", abs(e));
    for (const char *d = digits; *d; d++)
        strcat(ex, sup[*d - '0']);
    if (fabs(mant - 1) < 5e-3)
        snprintf(buf, n, "%s10%s", minus, ex);
    else
        snprintf(buf, n, "%s%.3g\u00d710%s", minus, mant, ex);
}

void kick_format_sig(char *buf, size_t n, double v, int digits)
{
    char tmp[64];
    if (v == 0 || !isfinite(v)) {
        snprintf(buf, n, "%s", v == 0 ? "0" : "?");
        return;
    }
    int e = (int)floor(log10(fabs(v)));
    int dec = digits - 1 - e;
    if (dec < 0)
        dec = 0;
    if (dec > 12)
        dec = 12;
    snprintf(tmp, sizeof tmp, "%.*f", dec, fabs(v));
    strip_zeros(tmp);
    snprintf(buf, n, "%s%s", v < 0 ? "\u2212" : "", tmp);
}

int kick_values_digits(const double *v, int n)
{
    for (int d = 2; d <= 6; d++) {
        int ok = 1;
        for (int i = 1; i < n && ok; i++) {
            char a[64], b[64];
            kick_format_sig(a, sizeof a, v[i - 1], d);
            kick_format_sig(b, sizeof b, v[i], d);
            if (!strcmp(a, b))
                ok = 0;
        }
        if (ok)
            return d;
    }
    return 6;
}

int kick_values_round(const double *v, int n)
{
    for (int i = 0; i < n; i++) {
        if (v[i] == 0)
            continue;
        if (!isfinite(v[i]))
            return 0;
        double q = pow(10, floor(log10(fabs(v[i]))) - 3);
        if (fabs(v[i] - round(v[i] / q) * q) > 1e-9 * fabs(v[i]))
            return 0;
    }
    return 1;
}

int kick_axis_ticks(const struct kick_axis *a, double *v, int max)
{
    int n = 0;
    /* accumulated, as the slides' frames always placed them */
    for (double t = ceil(a->lo / a->step - 1e-9) * a->step; t <= a->hi + 1e-9 * a->step && n < max;
         t += a->step)
        v[n++] = t;
    return n;
}

void kick_axis_tick_label(char *buf, size_t n, double v, const struct kick_axis *a)
{
    const double u = unit_of(a);
    const struct kick_axis shown = {a->lo / u, a->hi / u, a->step / u, 1};
    v /= u;
    a = &shown;
    const double big = fmax(fabs(a->lo), fabs(a->hi));
    if ((big < 1e-3 || big >= 1e5) && fabs(v) <= 1e-9 * a->step)
        snprintf(buf, n, "0");
    else if (big < 1e-3 || big >= 1e5)
        kick_format_number(buf, n, v);
    else
        kick_axis_label(buf, n, v, a->step);
}

double kick_axis_widest_label(const struct kick_axis *a, double fs)
{
    double v[KICK_AXIS_MAX_TICKS], w = 0;
    char buf[64];
    const int n = kick_axis_ticks(a, v, KICK_AXIS_MAX_TICKS);
    for (int k = 0; k < n; k++) {
        kick_axis_tick_label(buf, sizeof buf, v[k], a);
        w = fmax(w, kick_text_width(KICK_FACE_REGULAR, fs, buf));
    }
    return w;
}

int kick_axis_log_ticks(double lo, double hi, double *t, int max)
{
    int n = 0, k0 = (int)floor(log10(lo)), k1 = (int)ceil(log10(hi));
    static const double m125[3] = {1, 2, 5};
    int decades = k1 - k0, nm = decades >= 3 ? 1 : 3;
    for (int k = k0; k <= k1; k++)
        for (int j = 0; j < nm; j++) {
            double v = m125[j] * pow(10, k);
            if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9) && n < max)
                t[n++] = v;
        }
    return n;
}

double kick_legend_width(const struct kick_legend_item *items, size_t n,
                         const struct kick_theme *th, double s)
{
    double fs = th->font.legend * s, w = 0;
    for (size_t i = 0; i < n; i++) {
        w += 2.2 * fs + 0.4 * fs + kick_text_width(KICK_FACE_REGULAR, fs, items[i].label);
        if (i + 1 < n)
            w += 1.2 * fs;
    }
    return w;
}

static double legend_width(const struct kick_plot *p)
{
    return kick_legend_width(p->legend, p->nlegend, p->th, p->s);
}

/* How many multiples of STEP lie in a's range. */
static int ticks_in(const struct kick_axis *a, double step)
{
    return (int)(floor(a->hi / step + 1e-9) - ceil(a->lo / step - 1e-9)) + 1;
}

void kick_axis_coarsen(struct kick_axis *a, double len_px, double min_px)
{
    for (int i = 0; i < 20; i++) {
        double n = (a->hi - a->lo) / a->step;
        if (n <= 1 || len_px / n >= min_px)
            return;
        double next = next_step(a->step / unit_of(a)) * unit_of(a);
        if (ticks_in(a, next) < 2) {
            /* The next 1-2-5 step leaves one tick: every other tick of this
             * one still gives two, further apart (0.96 and 1.00, not 0.96,
             * 0.98, 1.00 crowded into a short panel). */
            if (ticks_in(a, 2 * a->step) >= 2)
                a->step *= 2;
            return; /* two ticks, even if close, say more than one */
        }
        a->step = next;
    }
}

void kick_axis_fit(struct kick_axis *a, double len_px, double min_px, double label_fs, int whole)
{
    const double lo = a->lo, hi = a->hi, u = unit_of(a);
    kick_axis_nice_in(a, lo, hi, 0, 10, u);
    a->lo = lo;
    a->hi = hi;
    if (whole && a->step < u && hi - lo >= u)
        a->step = u; /* one of the labels' units */
    for (int i = 0; i < 20; i++) {
        double need = min_px;
        if (label_fs > 0)
            need = fmax(need, kick_axis_widest_label(a, label_fs) + 1.5 * label_fs);
        const double n = (hi - lo) / a->step;
        if (n <= 1 || len_px / n >= need)
            return;
        const double next = next_step(a->step / u) * u;
        if (ticks_in(a, next) < 2)
            return; /* two ticks, even if close, say more than one */
        a->step = next;
    }
}

void kick_plot_layout(struct kick_plot *p, struct kick_rect outer, struct kick_axis x,
                      struct kick_axis y, const char *xlabel, const char *ylabel,
                      const struct kick_legend_item *legend, size_t nlegend,
                      const struct kick_theme *th, double s)
{
    memset(p, 0, sizeof *p);
    p->outer = outer;
    p->x = x;
    p->y = y;
    p->s = s;
    p->th = th;
    p->xlabel = xlabel;
    p->ylabel = ylabel;
    p->legend = legend;
    p->nlegend = nlegend;
    double tick_fs = th->font.tick * s, label_fs = th->font.label * s;
    double tl = th->line.tick_length * s, pad = 0.45 * tick_fs;
    /* Widest y tick label. */
    const double wmax = kick_axis_widest_label(&y, tick_fs);
    double left = wmax + tl + 2 * pad;
    double bottom = tl + pad + kick_text_line_height(KICK_FACE_REGULAR, tick_fs)
                    + (xlabel ? pad + kick_text_line_height(KICK_FACE_REGULAR, label_fs) : 0)
                    + pad * 0.5;
    double top_row = kick_text_line_height(KICK_FACE_REGULAR, label_fs) + pad;
    double ylabel_w = ylabel ? kick_text_width(KICK_FACE_REGULAR, label_fs, ylabel) : 0;
    double avail = outer.w - left - pad;
    p->legend_rows = 1;
    if (nlegend && ylabel_w + 2 * label_fs + legend_width(p) > avail)
        p->legend_rows = 2;
    double top = top_row * (p->legend_rows == 2 ? 2 : 1) + pad;
    double right = 0.7 * tick_fs + pad; /* room for half the last x tick label */
    p->area.x = outer.x + left;
    p->area.y = outer.y + top;
    p->area.w = fmax(outer.w - left - right, 10);
    p->area.h = fmax(outer.h - top - bottom, 10);
    /* Ticks no closer than two lines of numbers (y) or a wide number (x). */
    kick_axis_coarsen(&p->y, p->area.h, 2.2 * tick_fs);
    const double xw = kick_axis_widest_label(&p->x, tick_fs);
    kick_axis_coarsen(&p->x, p->area.w, xw + 1.5 * tick_fs);
}

void kick_plot_project(const struct kick_plot *p, double x, double y, double *px, double *py)
{
    *px = p->area.x + (x - p->x.lo) / (p->x.hi - p->x.lo) * p->area.w;
    *py = p->area.y + p->area.h - (y - p->y.lo) / (p->y.hi - p->y.lo) * p->area.h;
}

void kick_legend_draw(struct kick_canvas *c, const struct kick_legend_item *items, size_t n,
                      const struct kick_theme *th, double s, double x_right, double y_mid)
{
    double fs = th->font.legend * s;
    double x = x_right - kick_legend_width(items, n, th, s);
    for (size_t i = 0; i < n; i++) {
        const struct kick_legend_item *it = &items[i];
        double x0 = x, x1 = x + 2.2 * fs;
        switch (it->style) {
        case 1:
            kick_canvas_dashed(c, x0, y_mid, x1, y_mid, th->line.strike * s, th->line.dash * s,
                               th->line.gap * s * 0.6, it->color);
            break;
        case 2:
            kick_canvas_disc(c, (x0 + x1) * 0.5, y_mid, 0.3 * fs, it->color);
            break;
        case 3: {
            double hw = th->line.glow * s * 0.35;
            kick_canvas_line(c, x0 + hw, y_mid, x1 - hw, y_mid, 2 * hw, KICK_CAP_ROUND, it->color);
            break;
        }
        case 4:
            kick_canvas_ring(c, (x0 + x1) * 0.5, y_mid, 0.36 * fs, 0.12 * fs, it->color);
            break;
        case 5: {
            double w = th->line.curve * s, hd = 0.35 * fs;
            kick_canvas_line(c, x0, y_mid, x1 - 0.6 * hd, y_mid, w, KICK_CAP_BUTT, it->color);
            kick_canvas_line(c, x1, y_mid, x1 - hd, y_mid - 0.6 * hd, w, KICK_CAP_ROUND, it->color);
            kick_canvas_line(c, x1, y_mid, x1 - hd, y_mid + 0.6 * hd, w, KICK_CAP_ROUND, it->color);
            break;
        }
        default:
            kick_canvas_line(c, x0, y_mid, x1, y_mid, th->line.curve * s, KICK_CAP_ROUND, it->color);
        }
        struct kick_text_box b;
        kick_text_draw(c, KICK_FACE_REGULAR, fs, x1 + 0.4 * fs, y_mid, KICK_LEFT, KICK_MIDDLE,
                       th->color.text, it->label, &b);
        x = x1 + 0.4 * fs + b.advance + 1.2 * fs;
    }
}

void kick_ticks_of_axis(struct kick_ticks *t, const struct kick_axis *a, double fs)
{
    memset(t, 0, sizeof *t);
    t->n = kick_axis_ticks(a, t->at, KICK_AXIS_MAX_TICKS);
    for (int k = 0; k < t->n; k++) {
        kick_axis_tick_label(t->text[k], sizeof t->text[k], t->at[k], a);
        t->label[k] = t->text[k];
    }
    t->fs = fs;
}

void kick_plot_grid(struct kick_canvas *c, const struct kick_plot *p, const struct kick_ticks *x,
                    const struct kick_ticks *y)
{
    const struct kick_theme *th = p->th;
    const struct kick_rect *a = &p->area;
    const struct kick_color zero = kick_color_mix(th->color.grid, th->color.axis, 0.3);
    double px, py;
    for (int pass = 0; pass < 2; pass++) {
        const struct kick_ticks *t = pass ? y : x;
        const double step = pass ? p->y.step : p->x.step;
        for (int k = 0; t && k < t->n; k++) {
            const double v = t->at[k];
            int is_zero = fabs(v) < step * 1e-6;
            struct kick_color col = is_zero ? zero : th->color.grid;
            double w = th->line.grid * p->s * (is_zero ? 1.6 : 1.0);
            if (pass == 0) {
                kick_plot_project(p, v, p->y.lo, &px, &py);
                kick_canvas_line(c, px, a->y, px, a->y + a->h, w, KICK_CAP_BUTT, col);
            } else {
                kick_plot_project(p, p->x.lo, v, &px, &py);
                kick_canvas_line(c, a->x, py, a->x + a->w, py, w, KICK_CAP_BUTT, col);
            }
        }
    }
}

void kick_plot_axes(struct kick_canvas *c, const struct kick_plot *p, int left)
{
    const struct kick_theme *th = p->th;
    const struct kick_rect *a = &p->area;
    double aw = th->line.axis * p->s;
    if (left)
        kick_canvas_line(c, a->x, a->y, a->x, a->y + a->h + aw * 0.5, aw, KICK_CAP_BUTT,
                         th->color.axis);
    kick_canvas_line(c, a->x - aw * 0.5, a->y + a->h, a->x + a->w, a->y + a->h, aw, KICK_CAP_BUTT,
                     th->color.axis);
}

void kick_plot_ticks(struct kick_canvas *c, const struct kick_plot *p, int y_axis,
                     const struct kick_ticks *t)
{
    const struct kick_theme *th = p->th;
    const double s = p->s, tick_fs = th->font.tick * s;
    const double tl = th->line.tick_length * s, pad = 0.45 * tick_fs;
    const struct kick_rect *a = &p->area;
    double px, py;
    for (int k = 0; k < t->n; k++) {
        double x, y;
        enum kick_halign ha;
        enum kick_valign va;
        if (y_axis) {
            kick_plot_project(p, p->x.lo, t->at[k], &px, &py);
            kick_canvas_line(c, a->x - tl, py, a->x, py, th->line.tick * s, KICK_CAP_BUTT,
                             th->color.axis);
            x = a->x - tl - pad;
            y = py;
            ha = KICK_RIGHT;
            va = KICK_MIDDLE;
        } else {
            kick_plot_project(p, t->at[k], p->y.lo, &px, &py);
            kick_canvas_line(c, px, a->y + a->h, px, a->y + a->h + tl, th->line.tick * s,
                             KICK_CAP_BUTT, th->color.axis);
            x = px;
            y = a->y + a->h + tl + pad * 0.6;
            ha = KICK_CENTER;
            va = KICK_TOP;
        }
        if (t->max_w > 0)
            kick_text_fit(c, KICK_FACE_REGULAR, t->fs, x, y, ha, va, th->color.text, t->label[k],
                          t->max_w);
        else
            kick_text_draw(c, KICK_FACE_REGULAR, t->fs, x, y, ha, va, th->color.text, t->label[k],
                           NULL);
    }
}

void kick_plot_labels(struct kick_canvas *c, const struct kick_plot *p, double max_w)
{
    const struct kick_theme *th = p->th;
    double s = p->s, tick_fs = th->font.tick * s, label_fs = th->font.label * s;
    double tl = th->line.tick_length * s, pad = 0.45 * tick_fs;
    const struct kick_rect *a = &p->area;
    /* x centred below the numbers, y above the axis */
    if (p->xlabel) {
        double a_t, d_t;
        kick_text_metrics(KICK_FACE_REGULAR, tick_fs, &a_t, &d_t, NULL);
        const double x = a->x + a->w * 0.5, y = a->y + a->h + tl + pad * 0.6 + a_t + d_t + pad;
        if (max_w > 0)
            kick_text_fit(c, KICK_FACE_REGULAR, label_fs, x, y, KICK_CENTER, KICK_TOP,
                          th->color.text, p->xlabel, max_w);
        else
            kick_text_draw(c, KICK_FACE_REGULAR, label_fs, x, y, KICK_CENTER, KICK_TOP,
                           th->color.text, p->xlabel, NULL);
    }
    double row = kick_text_line_height(KICK_FACE_REGULAR, label_fs) + pad;
    double y_row = a->y - pad - row * 0.5; /* centre of the row just above the area */
    if (p->ylabel) {
        if (max_w > 0)
            kick_text_fit(c, KICK_FACE_REGULAR, label_fs, p->outer.x, y_row, KICK_LEFT,
                          KICK_MIDDLE, th->color.text, p->ylabel, max_w);
        else
            kick_text_draw(c, KICK_FACE_REGULAR, label_fs, p->outer.x, y_row, KICK_LEFT,
                           KICK_MIDDLE, th->color.text, p->ylabel, NULL);
    }
    if (p->nlegend) {
        double y_leg = p->legend_rows == 2 ? y_row - row : y_row;
        kick_legend_draw(c, p->legend, p->nlegend, th, s, a->x + a->w, y_leg);
    }
}

void kick_plot_frame(struct kick_canvas *c, const struct kick_plot *p)
{
    const double tick_fs = p->th->font.tick * p->s;
    struct kick_ticks t[2];
    kick_ticks_of_axis(&t[0], &p->x, tick_fs);
    kick_ticks_of_axis(&t[1], &p->y, tick_fs);
    /* grid with the zero lines a little darker, axes, ticks, labels, legend */
    kick_plot_grid(c, p, &t[0], &t[1]);
    kick_plot_axes(c, p, 1);
    kick_plot_ticks(c, p, 0, &t[0]);
    kick_plot_ticks(c, p, 1, &t[1]);
    kick_plot_labels(c, p, 0);
}

void kick_curve_point(enum kick_curve k, const struct kick_sample *s, double *x, double *y)
{
    switch (k) {
    case KICK_CURVE_PHASE1: *x = s->phi1; *y = s->dphi1; break;
    case KICK_CURVE_PHASE2: *x = s->phi2; *y = s->dphi2; break;
    case KICK_CURVE_ANGLE1: *x = s->t; *y = s->phi1; break;
    case KICK_CURVE_ANGLE2: *x = s->t; *y = s->phi2; break;
    case KICK_CURVE_LENGTH_A: *x = s->t; *y = s->stance_leg == 1 ? s->l2 : s->l1; break;
    case KICK_CURVE_LENGTH_B: *x = s->t; *y = s->stance_leg == 1 ? s->l1 : s->l2; break;
    }
}

static int is_jump(const struct kick_sample *a, const struct kick_sample *b)
{
    return fabs(b->t - a->t) < 1e-12 && b->step != a->step;
}

/* The rate of the curve's y at sample I, for the phase portrait (y is
 * itself a rate): from the neighbours on the same side of any strike. */
static double rate_of_rate(enum kick_curve k, const struct kick_sample *s, size_t n, size_t i)
{
    double v[3], t[3];
    int have[3] = {0, 1, 0};
    const size_t idx[3] = {i - 1, i, i + 1};
    for (int j = 0; j < 3; j++) {
        if ((j == 0 && i == 0) || (j == 2 && i + 1 >= n))
            continue;
        size_t q = idx[j];
        if (j == 0)
            have[0] = !is_jump(&s[q], &s[i]) && s[i].t - s[q].t > 1e-12;
        if (j == 2)
            have[2] = !is_jump(&s[i], &s[q]) && s[q].t - s[i].t > 1e-12;
        t[j] = s[q].t;
        v[j] = k == KICK_CURVE_PHASE1 ? s[q].dphi1 : s[q].dphi2;
    }
    t[1] = s[i].t;
    v[1] = k == KICK_CURVE_PHASE1 ? s[i].dphi1 : s[i].dphi2;
    if (have[0] && have[2])
        return (v[2] - v[0]) / (t[2] - t[0]);
    if (have[2])
        return (v[2] - v[1]) / (t[2] - t[1]);
    if (have[0])
        return (v[1] - v[0]) / (t[1] - t[0]);
    return 0;
}

static void tangent(enum kick_curve k, const struct kick_sample *s, size_t n, size_t i, double *mx,
                    double *my)
{
    switch (k) {
    case KICK_CURVE_PHASE1: *mx = s[i].dphi1; *my = rate_of_rate(k, s, n, i); break;
    case KICK_CURVE_PHASE2: *mx = s[i].dphi2; *my = rate_of_rate(k, s, n, i); break;
    case KICK_CURVE_ANGLE1: *mx = 1; *my = s[i].dphi1; break;
    case KICK_CURVE_ANGLE2: *mx = 1; *my = s[i].dphi2; break;
    case KICK_CURVE_LENGTH_A: *mx = 1; *my = s[i].stance_leg == 1 ? s[i].dl2 : s[i].dl1; break;
    case KICK_CURVE_LENGTH_B: *mx = 1; *my = s[i].stance_leg == 1 ? s[i].dl1 : s[i].dl2; break;
    }
}

void kick_curve_eval(enum kick_curve k, const struct kick_sample *s, size_t n, size_t i, double f,
                     double *x, double *y)
{
    double x0, y0, x1, y1;
    kick_curve_point(k, &s[i], &x0, &y0);
    if (i + 1 >= n || f <= 0) {
        *x = x0;
        *y = y0;
        return;
    }
    kick_curve_point(k, &s[i + 1], &x1, &y1);
    double dt = s[i + 1].t - s[i].t;
    if (!(dt > 1e-12) || is_jump(&s[i], &s[i + 1])) {
        *x = x0 + f * (x1 - x0);
        *y = y0 + f * (y1 - y0);
        return;
    }
    double mx0, my0, mx1, my1;
    tangent(k, s, n, i, &mx0, &my0);
    tangent(k, s, n, i + 1, &mx1, &my1);
    double f2 = f * f, f3 = f2 * f;
    double h00 = 2 * f3 - 3 * f2 + 1, h10 = f3 - 2 * f2 + f, h01 = -2 * f3 + 3 * f2, h11 = f3 - f2;
    *x = h00 * x0 + h10 * dt * mx0 + h01 * x1 + h11 * dt * mx1;
    *y = h00 * y0 + h10 * dt * my0 + h01 * y1 + h11 * dt * my1;
}

/* Chord simplification: the points since the last one drawn stay within
 * TOL px of the chord from it to the newest point, or the run is cut. */
static int within(const struct kick_curve_state *r, double px, double py, double tol)
{
    double dx = px - r->x[0], dy = py - r->y[0], len = hypot(dx, dy);
    for (int j = 1; j < r->n; j++) {
        double ex = r->x[j] - r->x[0], ey = r->y[j] - r->y[0];
        double d = len > 1e-9 ? fabs(ex * dy - ey * dx) / len : hypot(ex, ey);
        /* Also cut where the curve turns back along the chord. */
        double along = len > 1e-9 ? (ex * dx + ey * dy) / len : 0;
        if (d > tol || along < -tol || along > len + tol)
            return 0;
    }
    return 1;
}

static void clip_to(struct kick_canvas *c, const struct kick_plot *p, double width)
{
    kick_canvas_clip(c, p->area.x - width, p->area.y - width, p->area.w + 2 * width,
                     p->area.h + 2 * width);
}

void kick_curve_begin(struct kick_curve_state *st, size_t from)
{
    st->next = from;
    st->n = 0;
}

/* Adds pixel point (PX, PY) to the run, drawing what the run can no longer
 * hold straight. */
static void run_add(struct kick_canvas *c, struct kick_curve_state *st, double px, double py,
                    double width, struct kick_color col)
{
    const double tol = 0.2; /* px */
    if (st->n == 0) {
        st->x[0] = px;
        st->y[0] = py;
        st->n = 1;
        return;
    }
    if (st->n == KICK_CURVE_RUN || !within(st, px, py, tol)) {
        /* Draw to the last point that kept the run straight. */
        double lx = st->x[st->n - 1], ly = st->y[st->n - 1];
        kick_canvas_line(c, st->x[0], st->y[0], lx, ly, width, KICK_CAP_ROUND, col);
        st->x[0] = lx;
        st->y[0] = ly;
        st->n = 1;
    }
    st->x[st->n] = px;
    st->y[st->n] = py;
    st->n++;
}

static int finite_px(double px, double py)
{
    return isfinite(px) && isfinite(py) && fabs(px) < 1e6 && fabs(py) < 1e6;
}

void kick_curve_advance(struct kick_canvas *c, const struct kick_plot *p, enum kick_curve k,
                        const struct kick_sample *s, size_t n, struct kick_curve_state *st,
                        size_t to, double width, struct kick_color col,
                        struct kick_color strike_col)
{
    if (st->next > to || to >= n)
        return;
    const struct kick_theme *th = p->th;
    clip_to(c, p, width);
    for (size_t i = st->next; i <= to; i++) {
        double x, y, px, py;
        kick_curve_point(k, &s[i], &x, &y);
        kick_plot_project(p, x, y, &px, &py);
        if (!finite_px(px, py))
            continue;
        if (st->n == 0 || i == 0) {
            run_add(c, st, px, py, width, col);
            continue;
        }
        if (is_jump(&s[i - 1], &s[i])) {
            /* Finish the line up to the pre-strike point, then the jump. */
            double lx = st->x[st->n - 1], ly = st->y[st->n - 1];
            if (st->n > 1)
                kick_canvas_line(c, st->x[0], st->y[0], lx, ly, width, KICK_CAP_ROUND, col);
            if (strike_col.a)
                kick_canvas_dashed(c, lx, ly, px, py, th->line.strike * p->s, th->line.dash * p->s,
                                   th->line.gap * p->s, strike_col);
            st->x[0] = px;
            st->y[0] = py;
            st->n = 1;
            continue;
        }
        /* Between samples, points of the Hermite curve about 3 px apart. */
        double lx = st->x[st->n - 1], ly = st->y[st->n - 1];
        int sub = (int)ceil(hypot(px - lx, py - ly) / 3.0);
        if (sub > 32)
            sub = 32;
        for (int j = 1; j < sub; j++) {
            double ix, iy, ipx, ipy;
            kick_curve_eval(k, s, n, i - 1, (double)j / sub, &ix, &iy);
            kick_plot_project(p, ix, iy, &ipx, &ipy);
            if (finite_px(ipx, ipy))
                run_add(c, st, ipx, ipy, width, col);
        }
        run_add(c, st, px, py, width, col);
    }
    st->next = to + 1;
    kick_canvas_unclip(c);
}

void kick_curve_tail(struct kick_canvas *c, const struct kick_plot *p,
                     const struct kick_curve_state *st, double width, struct kick_color col)
{
    if (st->n == 0)
        return;
    clip_to(c, p, width);
    if (st->n == 1)
        kick_canvas_disc(c, st->x[0], st->y[0], width * 0.5, col);
    else
        kick_canvas_line(c, st->x[0], st->y[0], st->x[st->n - 1], st->y[st->n - 1], width,
                         KICK_CAP_ROUND, col);
    kick_canvas_unclip(c);
}

void kick_plot_curve(struct kick_canvas *c, const struct kick_plot *p, enum kick_curve k,
                     const struct kick_sample *s, size_t n, size_t from, size_t to, double width,
                     struct kick_color col, struct kick_color strike_col)
{
    if (to < from)
        return;
    struct kick_curve_state *st = malloc(sizeof *st);
    if (!st)
        return;
    kick_curve_begin(st, from);
    kick_curve_advance(c, p, k, s, n, st, to, width, col, strike_col);
    kick_curve_tail(c, p, st, width, col);
    free(st);
}

int kick_plot_png(kick_plot_render_fn render, const void *desc, int w, int h, int compression,
                  const char *dir, const char *name, char *err, size_t errlen)
{
    const int own = !kick_gl_ready();
    if (own && kick_render_init(err, errlen))
        return -1;
    int rc = -1;
    uint8_t *rgba = malloc((size_t)w * (size_t)h * 4);
    if (!rgba)
        snprintf(err, errlen, "out of memory");
    else if (render(desc, rgba, err, errlen) == 0) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, name);
        rc = kick_png_write(path, rgba, w, h, 4, (size_t)w * 4, compression,
                            KICK_PNG_DEFAULT_FILTER, err, errlen);
    }
    free(rgba);
    if (own)
        kick_render_shutdown();
    return rc;
}
