/* picture.c - what several picture kinds draw alike (see picture.h). */
#include "render/picture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lesson/lesson.h"

struct kick_margins kick_picture_margins(const struct kick_scene *sc)
{
    const struct kick_theme *th = sc->th;
    struct kick_margins g;
    g.s = kick_scene_scale(sc);
    g.W = sc->w;
    g.H = sc->h;
    g.m = kick_plot_margin(g.s);
    g.gap = g.m;
    g.title_h = kick_text_line_height(KICK_FACE_BOLD, th->font.title * g.s) + 0.7 * g.m;
    g.head_h = kick_text_line_height(KICK_FACE_BOLD, th->font.heading * g.s) + 0.5 * g.m;
    return g;
}

struct kick_rect kick_picture_single_panel(const struct kick_scene *sc, struct kick_layout *L,
                                           int edge)
{
    struct kick_margins g = kick_picture_margins(sc);
    L->header = kick_rect_at(g.m, g.m * 0.6, g.W - 2 * g.m, g.head_h);
    double y = L->header.y + g.head_h + 0.3 * g.m;
    if (edge)
        return kick_rect_at(0, y, g.W, g.H - y);
    return kick_rect_at(g.m, y, g.W - 2 * g.m, g.H - y - g.m);
}

void kick_picture_still_layout(const struct kick_scene *sc, struct kick_layout *L, double frac,
                               struct kick_rect *band, struct kick_rect *left,
                               struct kick_rect *right)
{
    struct kick_margins g = kick_picture_margins(sc);
    double W = g.W, H = g.H, m = g.m, gap = g.gap;
    L->title = kick_rect_at(m, m * 0.5, W - 2 * m, g.title_h);
    double y = L->title.y + g.title_h;
    L->header = kick_rect_at(m, y, W - 2 * m, g.head_h * 0.8);
    y += g.head_h * 0.8 + 0.3 * m;
    double avail = H - y - m * 0.6;
    double bh = avail * frac;
    *band = kick_rect_at(m, y, W - 2 * m, bh);
    double py = y + bh + gap, ph = H - py - m * 0.6, pw = (W - 2 * m - gap) * 0.5;
    *left = kick_rect_at(m, py, pw, ph);
    *right = kick_rect_at(m + pw + gap, py, pw, ph);
}

size_t kick_picture_first_at(const struct kick_sample *s, size_t n, double t)
{
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (s[mid].t < t)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

size_t kick_picture_last_at(const struct kick_sample *s, size_t n, double t)
{
    size_t i = kick_picture_first_at(s, n, t + 1e-12);
    while (i < n && s[i].t <= t + 1e-12)
        i++;
    return i > 0 ? i - 1 : 0;
}

int kick_picture_has_push(const struct kick_trajectory *tr)
{
    for (size_t k = 0; k < tr->n_strikes; k++)
        if (tr->strikes[k].push_impulse > 0)
            return 1;
    return 0;
}

const char *kick_picture_run_name(const struct kick_scene *sc, size_t run)
{
    return sc->tracks[run].in.name ? sc->tracks[run].in.name : "run";
}

void kick_picture_time_label(const struct kick_scene *sc, size_t run, char *buf, size_t n)
{
    snprintf(buf, n, "t (%s)", kick_scene_unit(sc, run, KICK_Q_TIME));
}

void kick_picture_number(char *buf, size_t n, double v, int dec)
{
    if (fabs(v) < 0.5 * pow(10, -dec))
        v = 0;
    snprintf(buf, n, "%s%.*f", v < 0 ? "\u2212" : "", dec, fabs(v));
}

void kick_picture_reason(const struct kick_scene *sc, size_t run, char *buf, size_t n)
{
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    kick_params_say(sc->tracks[run].in.params, tr->reason[0] ? tr->reason : "The run ended.",
                    tr->t_end, buf, n);
    if (buf[0] >= 'a' && buf[0] <= 'z')
        buf[0] = (char)(buf[0] - 'a' + 'A');
}

const struct kick_legend_item *kick_picture_plot_legend(const struct kick_theme *th, int v,
                                                        size_t *n)
{
    static struct kick_legend_item it[3];
    it[0] = (struct kick_legend_item){"\u03c6\u2081 stance leg", th->color.stance, 0};
    it[1] = (struct kick_legend_item){"\u03c6\u2082 swing leg", th->color.swing, 0};
    it[2] = (struct kick_legend_item){"heel strike", th->color.strike, 1};
    *n = v >= 0 && kick_picture_kind((enum kick_view)v)->legend_in_title ? 0 : 3;
    return it;
}

void kick_picture_state_dots(struct kick_canvas *c, const struct kick_plot *p,
                             const struct kick_theme *th, const struct kick_sample *s,
                             const enum kick_curve k[2], double r)
{
    const struct kick_color col[2] = {th->color.swing, th->color.stance};
    kick_canvas_clip(c, p->area.x - 2 * r, p->area.y - 2 * r, p->area.w + 4 * r, p->area.h + 4 * r);
    for (int i = 0; i < 2; i++) {
        double x, y, px, py;
        kick_curve_point(k[i], s, &x, &y);
        kick_plot_project(p, x, y, &px, &py);
        kick_canvas_disc(c, px, py, r + 2.5 * p->s, th->color.background);
        kick_canvas_disc(c, px, py, r, col[i]);
    }
    kick_canvas_unclip(c);
}

void kick_picture_strike_lines(struct kick_canvas *c, const struct kick_scene *sc,
                               const struct kick_trajectory *tr, const struct kick_plot *p)
{
    const struct kick_theme *th = sc->th;
    double px, py, px1, py1;
    struct kick_color sc_col = kick_color_mix(th->color.strike, th->color.background, 0.35);
    kick_canvas_clip(c, p->area.x, p->area.y, p->area.w, p->area.h);
    for (size_t i = 0; i < tr->n_strikes; i++) {
        kick_plot_project(p, tr->strikes[i].t, p->y.lo, &px, &py);
        kick_plot_project(p, tr->strikes[i].t, p->y.hi, &px1, &py1);
        kick_canvas_dashed(c, px, py, px1, py1, th->line.strike * p->s, th->line.dash * p->s,
                           th->line.gap * p->s, sc_col);
    }
    kick_canvas_unclip(c);
}

void kick_picture_header(struct kick_canvas *c, const struct kick_scene *sc,
                         const struct kick_rect *h, const char *left, const char *right)
{
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc), fs = th->font.heading * s;
    double ym = h->y + h->h * 0.5;
    struct kick_text_box b = {0, 0, 0, 0, 0};
    kick_text_draw(c, KICK_FACE_BOLD, fs, h->x, ym, KICK_LEFT, KICK_MIDDLE, th->color.title, left, &b);
    if (right && *right) {
        double room = h->w - b.advance - 2 * fs;
        if (room > 4 * fs)
            kick_text_fit(c, KICK_FACE_REGULAR, th->font.label * s, h->x + h->w, ym, KICK_RIGHT,
                     KICK_MIDDLE, th->color.muted, right, room);
    }
}

void kick_picture_title(struct kick_canvas *c, const struct kick_scene *sc,
                        const struct kick_rect *t, const char *right, int legend)
{
    size_t nl = 0;
    const struct kick_legend_item *plot = kick_picture_plot_legend(sc->th, -1, &nl);
    struct kick_legend_item items[8];
    memcpy(items, plot, nl * sizeof *items);
    /* The bands of the legs' kicks, where some run's plots have them. */
    nl += kick_picture_kick_legend(sc, -1, items + nl, 2);
    kick_title_line_draw(c, t, sc->th, kick_scene_scale(sc), sc->title[0] ? sc->title : "kick",
                         right, items, legend ? nl : 0);
}

void kick_picture_one_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                            const char *what, kick_panel_fn panel, size_t run, size_t frame,
                            enum kick_pass pass)
{
    if (pass == KICK_PASS_STATIC) {
        struct kick_layout L;
        kick_scene_layout(sc, v, run, &L);
        char head[300];
        snprintf(head, sizeof head, "%s \u00b7 %s", what, kick_picture_run_name(sc, run));
        kick_picture_header(c, sc, &L.header, head, sc->title);
    }
    panel(c, sc, v, run, frame, pass);
}
