/* plot.c - axes, ticks, legends, curves (see plot.h). */
#include "render/plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/text.h"

/* ------------------------------------------------------------------ */
/* A picture's frame                                                   */

struct kick_rect kick_rect_at(double x, double y, double w, double h)
{
    struct kick_rect r = {x, y, w > 1 ? w : 1, h > 1 ? h : 1};
    return r;
}

double kick_plot_margin(double s) { return 28 * s; }

void kick_title_bar_layout(struct kick_title_bar *b, double w, double s,
                           const struct kick_theme *th)
{
    const double m = kick_plot_margin(s);
    const double title_h = kick_text_line_height(KICK_FACE_BOLD, th->font.title * s);
    const double sub_h = kick_text_line_height(KICK_FACE_REGULAR, th->font.label * s);
    b->title = kick_rect_at(m, 0.5 * m, w - 2 * m, title_h);
    b->sub = kick_rect_at(m, b->title.y + title_h + 0.1 * m, w - 2 * m, sub_h);
    b->rule_y = b->sub.y + sub_h + 0.35 * m;
    b->bottom = b->rule_y + 0.6 * m;
}

void kick_title_bar_draw(struct kick_canvas *c, const struct kick_title_bar *b,
                         const struct kick_theme *th, double s, const char *title,
                         const char *subtitle)
{
    kick_text_fit(c, KICK_FACE_BOLD, th->font.title * s, b->title.x, b->title.y, KICK_LEFT,
                  KICK_TOP, th->color.title, title, b->title.w);
    kick_text_fit(c, KICK_FACE_REGULAR, th->font.label * s, b->sub.x, b->sub.y, KICK_LEFT,
                  KICK_TOP, th->color.muted, subtitle ? subtitle : "", b->sub.w);
    if (th->line.rule > 0)
        kick_canvas_line(c, b->title.x, b->rule_y, b->title.x + b->title.w, b->rule_y,
                         th->line.rule * s, KICK_CAP_BUTT, th->color.rule);
}

int kick_text_wrap(enum kick_face f, double px, const char *s, double maxw,
                   char out[][KICK_WRAP_LEN], int maxl)
{
    int n = 0;
    while (*s && n < maxl) {
        while (*s == ' ')
            s++;
        size_t len = strlen(s), best = 0;
        if (n == maxl - 1 || kick_text_width(f, px, s) <= maxw) {
            snprintf(out[n++], KICK_WRAP_LEN, "%s", s);
            break;
        }
        for (size_t i = 1; i < len && i < KICK_WRAP_LEN - 1; i++) {
            if (s[i] != ' ')
                continue;
            char head[KICK_WRAP_LEN];
            memcpy(head, s, i);
            head[i] = 0;
            if (kick_text_width(f, px, head) > maxw)
                break;
            best = i;
        }
        if (!best) { /* one long word: it goes on its own line */
            const char *sp = strchr(s, ' ');
            best = sp ? (size_t)(sp - s) : len;
            if (best >= KICK_WRAP_LEN)
                best = KICK_WRAP_LEN - 1;
        }
        memcpy(out[n], s, best);
        out[n][best] = 0;
        n++;
        s += best;
    }
    return n;
}

/* ------------------------------------------------------------------ */
/* Axes and ticks                                                      */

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

void kick_plot_room(const struct kick_theme *th, double s, double wy, int xlabel, double tick_gap,
                    int top_rows, struct kick_plot_room *r)
{
    const double tick_fs = th->font.tick * s, label_fs = th->font.label * s;
    const double tl = th->line.tick_length * s, pad = 0.45 * tick_fs;
    const double label_h = kick_text_line_height(KICK_FACE_REGULAR, label_fs);
    r->left = wy + tl + 2 * pad;
    r->right = 0.7 * tick_fs + pad; /* room for half the last x tick label */
    r->top = (label_h + pad) * top_rows + pad;
    r->bottom = tl + tick_gap * pad + kick_text_line_height(KICK_FACE_REGULAR, tick_fs)
                + (xlabel ? pad + label_h : 0) + 0.5 * pad;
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
    double pad = 0.45 * tick_fs;
    /* Widest y tick label. */
    const double wmax = kick_axis_widest_label(&y, tick_fs);
    struct kick_plot_room r;
    kick_plot_room(th, s, wmax, xlabel != NULL, 1, 1, &r);
    double ylabel_w = ylabel ? kick_text_width(KICK_FACE_REGULAR, label_fs, ylabel) : 0;
    double avail = outer.w - r.left - pad;
    p->legend_rows = 1;
    if (nlegend && ylabel_w + 2 * label_fs + legend_width(p) > avail) {
        p->legend_rows = 2;
        kick_plot_room(th, s, wmax, xlabel != NULL, 1, 2, &r);
    }
    p->area.x = outer.x + r.left;
    p->area.y = outer.y + r.top;
    p->area.w = fmax(outer.w - r.left - r.right, 10);
    p->area.h = fmax(outer.h - r.top - r.bottom, 10);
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
        case 6: /* a filled box: a shaded band or column */
            kick_canvas_rect(c, x0 + 0.3 * fs, y_mid - 0.45 * fs, x1 - x0 - 0.6 * fs, 0.9 * fs,
                             0, it->color);
            kick_canvas_rect_outline(c, x0 + 0.3 * fs, y_mid - 0.45 * fs, x1 - x0 - 0.6 * fs,
                                     0.9 * fs, 0, 0.06 * fs,
                                     kick_color_mix(it->color, th->color.text, 0.35));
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

void kick_title_line_draw(struct kick_canvas *c, const struct kick_rect *t,
                          const struct kick_theme *th, double s, const char *title,
                          const char *right, const struct kick_legend_item *legend,
                          size_t nlegend)
{
    const double fs = th->font.title * s;
    const double ym = t->y + t->h * 0.5;
    double rw = 0;
    if (nlegend)
        rw = kick_legend_width(legend, nlegend, th, s);
    else if (right && *right)
        rw = kick_text_width(KICK_FACE_REGULAR, th->font.heading * s, right);
    const double maxw = t->w - (rw > 0 ? rw + 1.5 * fs : 0);
    kick_text_fit(c, KICK_FACE_BOLD, fs, t->x, ym, KICK_LEFT, KICK_MIDDLE, th->color.title, title,
                  maxw);
    if (nlegend)
        kick_legend_draw(c, legend, nlegend, th, s, t->x + t->w, ym);
    else if (rw > 0)
        kick_text_draw(c, KICK_FACE_REGULAR, th->font.heading * s, t->x + t->w, ym, KICK_RIGHT,
                       KICK_MIDDLE, th->color.muted, right, NULL);
    if (th->line.rule > 0)
        kick_canvas_line(c, t->x, t->y + t->h, t->x + t->w, t->y + t->h, th->line.rule * s,
                         KICK_CAP_BUTT, th->color.rule);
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

int kick_values_tickable(const double *v, int n) { return n <= 12 && kick_values_round(v, n); }

void kick_ticks_at_values(struct kick_ticks *t, const double *v, int n, double fs)
{
    memset(t, 0, sizeof *t);
    const int digits = kick_values_digits(v, n);
    for (int k = 0; k < n && k < KICK_AXIS_MAX_TICKS; k++) {
        t->at[k] = v[k];
        kick_format_sig(t->text[k], sizeof t->text[k], v[k], digits);
        t->label[k] = t->text[k];
        t->n = k + 1;
    }
    t->fs = fs;
}

double kick_ticks_widest(const struct kick_ticks *t)
{
    double w = 0;
    for (int k = 0; k < t->n; k++)
        w = fmax(w, kick_text_width(KICK_FACE_REGULAR, t->fs, t->label[k]));
    return w;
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
