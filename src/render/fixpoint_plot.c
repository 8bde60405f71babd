/* fixpoint_plot.c - fixpoint.png from its description (see fixpoint_plot.h).
 *
 * Layout: a title bar, then three panels of equal width, each a heading
 * above kick_plot_layout's axes and a note below them. The eigenvalue and
 * return-map panels' data areas are shrunk until a unit is the same number
 * of pixels on both axes, so the unit circle is a circle and the diagonal
 * is at 45 degrees.
 */
#include "render/fixpoint_plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/paths.h"
#include "render/canvas.h"
#include "render/curve.h"
#include "render/gl.h"
#include "render/render.h"
#include "render/text.h"
#include "render/theme.h"

struct kick_color kick_fixpoint_plot_point_color(void) { return kick_render_theme()->figure.point; }

struct kick_color kick_fixpoint_plot_circle_color(void)
{
    return kick_render_theme()->figure.circle;
}

static const struct kick_color white = {255, 255, 255, 255};

/* What the layout made of the description. */
struct fig {
    struct kick_fixpoint_plot_layout L;  /* the public part */
    const struct kick_gait_figure *d; /* what is drawn */
    const struct kick_theme *th;          /* the theme in use */
    struct kick_title_bar bar;            /* title, subtitle, rule */
    struct kick_rect head[3], note[3];    /* each panel's heading and note lines */
    struct kick_legend_item eig_legend[2], ret_legend[2], orbit_legend[3]; /* over the axes */
    char ret_xlabel[160], ret_ylabel[160]; /* "<value> after strike k", "... k + 1" */
};

static int check(const struct kick_gait_figure *d, char *err, size_t errlen)
{
    if (!d) {
        snprintf(err, errlen, "no gait to draw");
        return -1;
    }
    if (d->w < 16 || d->h < 16 || d->w > 8192 || d->h > 8192) {
        snprintf(err, errlen, "picture size %dx%d is outside 16..8192", d->w, d->h);
        return -1;
    }
    if (d->n_eig > KICK_FIXPOINT_FIGURE_MAX_EIG || (d->n_returns && !d->returns)
        || (d->n_orbit && !d->orbit)) {
        snprintf(err, errlen, "the gait's description is incomplete");
        return -1;
    }
    return 0;
}

/* The eigenvalue panel's range: the unit circle and every eigenvalue. */
static void eig_range(const struct kick_gait_figure *d, double *r)
{
    *r = 1.0;
    for (size_t k = 0; k < d->n_eig; k++)
        if (isfinite(d->eig_re[k]) && isfinite(d->eig_im[k]))
            *r = fmax(*r, fmax(fabs(d->eig_re[k]), fabs(d->eig_im[k])));
}

/* The return map's range: every value and the gait's. */
static void ret_range(const struct kick_gait_figure *d, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = -INFINITY;
    for (size_t k = 0; k < d->n_returns; k++)
        if (isfinite(d->returns[k])) {
            *lo = fmin(*lo, d->returns[k]);
            *hi = fmax(*hi, d->returns[k]);
        }
    if (isfinite(d->fixed)) {
        *lo = fmin(*lo, d->fixed);
        *hi = fmax(*hi, d->fixed);
    }
    if (!(*lo <= *hi)) {
        *lo = 0;
        *hi = 1;
    }
}

/* Shrinks P's area (about its centre across, from the bottom up) so that
 * both axes have the same pixels per unit. */
static void equal_scales(struct kick_plot *p)
{
    struct kick_rect *a = &p->area;
    const double kx = a->w / (p->x.hi - p->x.lo), ky = a->h / (p->y.hi - p->y.lo);
    if (kx > ky) {
        const double w = ky * (p->x.hi - p->x.lo);
        a->x += 0.5 * (a->w - w);
        a->w = w;
    } else {
        a->h = kx * (p->y.hi - p->y.lo); /* kept at the top, under its labels */
    }
}

static int fig_init(struct fig *f, const struct kick_gait_figure *d, char *err, size_t errlen)
{
    memset(f, 0, sizeof *f);
    if (check(d, err, errlen))
        return -1;
    f->d = d;
    f->th = kick_render_theme();
    const struct kick_theme *th = f->th;
    f->L.w = d->w;
    f->L.h = d->h;
    const double s = f->L.s = kick_theme_scale(d->w, d->h);
    const double m = kick_plot_margin(s), W = d->w, H = d->h;
    const double head_h = kick_text_line_height(KICK_FACE_BOLD, th->font.label * s);
    const double note_h = kick_text_line_height(KICK_FACE_REGULAR, th->font.legend * s);
    kick_title_bar_layout(&f->bar, W, s, th);
    const double top = f->bar.bottom, gap = 1.4 * m;
    const double pw = (W - 2 * m - 2 * gap) / 3;
    for (int k = 0; k < 3; k++) {
        const double x = m + k * (pw + gap);
        f->head[k] = kick_rect_at(x, top, pw, head_h);
        f->note[k] = kick_rect_at(x, H - 0.6 * m - 2 * note_h, pw, 2 * note_h);
    }
    const double py = top + head_h + 0.4 * m, ph = f->note[0].y - 0.3 * m - py;

    /* Eigenvalues: a square range about 0 that holds the circle. */
    double r;
    eig_range(d, &r);
    struct kick_axis ea;
    kick_axis_nice(&ea, -r, r, 0.12, 6);
    f->eig_legend[0] = (struct kick_legend_item){"eigenvalue", kick_fixpoint_plot_point_color(), 2};
    f->eig_legend[1] = (struct kick_legend_item){"|\u03bb| = 1", kick_fixpoint_plot_circle_color(),
                                                 0};
    kick_plot_layout(&f->L.eig, kick_rect_at(f->head[0].x, py, pw, ph), ea, ea, "Re \u03bb",
                     "Im \u03bb", f->eig_legend, 2, th, s);
    equal_scales(&f->L.eig);

    /* Return map: the same range on both axes. */
    double lo, hi;
    ret_range(d, &lo, &hi);
    struct kick_axis ra;
    kick_axis_nice_in(&ra, lo, hi, 0.08, 6, d->return_size);
    f->ret_legend[0] = (struct kick_legend_item){"strike k \u2192 k + 1",
                                                 kick_fixpoint_plot_point_color(), 2};
    f->ret_legend[1] = (struct kick_legend_item){"no change", th->color.muted, 1};
    const char *v = d->return_label && d->return_label[0] ? d->return_label : "v";
    const char *u = d->return_unit && d->return_unit[0] ? d->return_unit : NULL;
    snprintf(f->ret_xlabel, sizeof f->ret_xlabel, "%s after strike k%s%s%s", v, u ? " (" : "",
             u ? u : "", u ? ")" : "");
    snprintf(f->ret_ylabel, sizeof f->ret_ylabel, "%s after strike k + 1%s%s%s", v,
             u ? " (" : "", u ? u : "", u ? ")" : "");
    kick_plot_layout(&f->L.ret, kick_rect_at(f->head[1].x, py, pw, ph), ra, ra, f->ret_xlabel,
                     f->ret_ylabel, f->ret_legend, 2, th, s);
    equal_scales(&f->L.ret);

    /* Orbit: both legs' (angle, rate) over the step. */
    double xl = INFINITY, xh = -INFINITY, yl = INFINITY, yh = -INFINITY;
    for (size_t i = 0; i < d->n_orbit; i++) {
        const struct kick_sample *q = &d->orbit[i];
        xl = fmin(xl, fmin(q->phi1, q->phi2));
        xh = fmax(xh, fmax(q->phi1, q->phi2));
        yl = fmin(yl, fmin(q->dphi1, q->dphi2));
        yh = fmax(yh, fmax(q->dphi1, q->dphi2));
    }
    if (!(xl <= xh)) {
        xl = yl = -1;
        xh = yh = 1;
    }
    struct kick_axis ox, oy;
    kick_axis_nice(&ox, xl, xh, 0.06, 6);
    kick_axis_nice_in(&oy, yl, yh, 0.08, 6, d->orbit_rate_size);
    f->orbit_legend[0] = (struct kick_legend_item){"stance leg",
                                                   th->color.stance, 0};
    f->orbit_legend[1] = (struct kick_legend_item){"swing leg",
                                                   th->color.swing, 0};
    f->orbit_legend[2] = (struct kick_legend_item){"strike", th->color.strike, 1};
    kick_plot_layout(&f->L.orbit, kick_rect_at(f->head[2].x, py, pw, ph), ox, oy,
                     d->orbit_xlabel ? d->orbit_xlabel : "angle (rad)",
                     d->orbit_ylabel ? d->orbit_ylabel : "rate (rad/s)", f->orbit_legend, 3, th,
                     s);
    return 0;
}

int kick_fixpoint_plot_layout(const struct kick_gait_figure *d,
                              struct kick_fixpoint_plot_layout *L, char *err, size_t errlen)
{
    struct fig *f = malloc(sizeof *f);
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    const int rc = fig_init(f, d, err, errlen);
    if (rc == 0)
        *L = f->L;
    free(f);
    return rc;
}

/* A panel's heading and its note (up to two lines, split at "\n"). */
static void draw_words(struct kick_canvas *c, const struct fig *f, int k, const char *heading,
                       const char *note)
{
    const struct kick_theme *th = f->th;
    const double s = f->L.s, fs = th->font.legend * s;
    kick_text_fit(c, KICK_FACE_BOLD, th->font.label * s, f->head[k].x, f->head[k].y, KICK_LEFT,
                  KICK_TOP, th->color.text, heading, f->head[k].w);
    if (!note)
        return;
    char buf[400];
    snprintf(buf, sizeof buf, "%s", note);
    char *second = strchr(buf, '\n');
    if (second)
        *second++ = '\0';
    const double lh = kick_text_line_height(KICK_FACE_REGULAR, fs);
    kick_text_fit(c, KICK_FACE_REGULAR, fs, f->note[k].x, f->note[k].y, KICK_LEFT, KICK_TOP,
                  th->color.muted, buf, f->note[k].w);
    if (second)
        kick_text_fit(c, KICK_FACE_REGULAR, fs, f->note[k].x, f->note[k].y + lh, KICK_LEFT,
                      KICK_TOP, th->color.muted, second, f->note[k].w);
}

/* A dot edged in the background colour, so that dots on lines stand out. */
static void dot(struct kick_canvas *c, const struct fig *f, double x, double y, double r,
                struct kick_color col)
{
    kick_canvas_disc(c, x, y, r + 1.5 * f->L.s, f->th->color.background);
    kick_canvas_disc(c, x, y, r, col);
}

static void draw_eigenvalues(struct kick_canvas *c, const struct fig *f)
{
    const struct kick_gait_figure *d = f->d;
    const struct kick_plot *p = &f->L.eig;
    const double s = f->L.s;
    double cx, cy, ex, ey;
    kick_plot_frame(c, p);
    kick_plot_project(p, 0, 0, &cx, &cy);
    kick_plot_project(p, 1, 0, &ex, &ey);
    const double R = ex - cx;
    /* Inside the circle a perturbation dies out: tint it. */
    struct kick_color inside = kick_color_mix(kick_fixpoint_plot_circle_color(),
                                              f->th->color.background, 0.92);
    kick_canvas_disc(c, cx, cy, R, inside);
    kick_canvas_ring(c, cx, cy, R, 3 * s, kick_fixpoint_plot_circle_color());
    kick_canvas_clip(c, p->area.x, p->area.y, p->area.w, p->area.h);
    for (size_t k = 0; k < d->n_eig; k++) {
        if (!isfinite(d->eig_re[k]) || !isfinite(d->eig_im[k]))
            continue;
        kick_plot_project(p, d->eig_re[k], d->eig_im[k], &ex, &ey);
        dot(c, f, ex, ey, 8 * s, kick_fixpoint_plot_point_color());
    }
    kick_canvas_unclip(c);
}

static void draw_return_map(struct kick_canvas *c, const struct fig *f)
{
    const struct kick_gait_figure *d = f->d;
    const struct kick_plot *p = &f->L.ret;
    const struct kick_theme *th = f->th;
    const double s = f->L.s;
    const struct kick_color pc = kick_fixpoint_plot_point_color();
    const struct kick_color stair = kick_color_mix(pc, th->color.background, 0.45);
    double x0, y0, x1, y1;
    kick_plot_frame(c, p);
    kick_canvas_clip(c, p->area.x, p->area.y, p->area.w, p->area.h);
    kick_plot_project(p, p->x.lo, p->x.lo, &x0, &y0);
    kick_plot_project(p, p->x.hi, p->x.hi, &x1, &y1);
    kick_canvas_dashed(c, x0, y0, x1, y1, 2 * s, th->line.dash * s, th->line.gap * s,
                       th->color.muted);
    /* The staircase: up from the diagonal to the point, across to the diagonal. */
    for (size_t k = 0; k + 1 < d->n_returns; k++) {
        const double a = d->returns[k], b = d->returns[k + 1];
        if (!isfinite(a) || !isfinite(b))
            continue;
        kick_plot_project(p, a, a, &x0, &y0);
        kick_plot_project(p, a, b, &x1, &y1);
        kick_canvas_line(c, x0, y0, x1, y1, 2 * s, KICK_CAP_ROUND, stair);
        kick_plot_project(p, b, b, &x0, &y0);
        kick_canvas_line(c, x1, y1, x0, y0, 2 * s, KICK_CAP_ROUND, stair);
    }
    for (size_t k = 0; k + 1 < d->n_returns; k++) {
        if (!isfinite(d->returns[k]) || !isfinite(d->returns[k + 1]))
            continue;
        kick_plot_project(p, d->returns[k], d->returns[k + 1], &x0, &y0);
        dot(c, f, x0, y0, (k == 0 ? 7.5 : 5.5) * s, pc);
    }
    if (isfinite(d->fixed)) {
        kick_plot_project(p, d->fixed, d->fixed, &x0, &y0);
        kick_canvas_ring(c, x0, y0, 11 * s, 6 * s, white);
        kick_canvas_ring(c, x0, y0, 11 * s, 3 * s, th->color.text);
    }
    kick_canvas_unclip(c);
}

static void draw_orbit(struct kick_canvas *c, const struct fig *f)
{
    const struct kick_gait_figure *d = f->d;
    const struct kick_plot *p = &f->L.orbit;
    const struct kick_theme *th = f->th;
    const double s = f->L.s;
    kick_plot_frame(c, p);
    if (d->n_orbit < 2)
        return;
    kick_plot_curve(c, p, KICK_CURVE_PHASE2, d->orbit, d->n_orbit, 0, d->n_orbit - 1,
                    th->line.curve * s, th->color.swing, th->color.strike);
    kick_plot_curve(c, p, KICK_CURVE_PHASE1, d->orbit, d->n_orbit, 0, d->n_orbit - 1,
                    th->line.curve * s, th->color.stance, th->color.strike);
    /* The step's start: a dot on each curve. */
    double x, y;
    kick_plot_project(p, d->orbit[0].phi1, d->orbit[0].dphi1, &x, &y);
    dot(c, f, x, y, 6 * s, th->color.stance);
    kick_plot_project(p, d->orbit[0].phi2, d->orbit[0].dphi2, &x, &y);
    dot(c, f, x, y, 6 * s, th->color.swing);
}

static void draw(struct kick_canvas *c, const struct fig *f)
{
    const struct kick_gait_figure *d = f->d;
    const struct kick_theme *th = f->th;
    const double s = f->L.s;
    const char *title = d->title && d->title[0] ? d->title : "kick fixpoint";
    kick_title_bar_draw(c, &f->bar, th, s, title, d->subtitle);
    draw_words(c, f, 0, "Eigenvalues of the stride map", d->eig_note);
    draw_words(c, f, 1, "Return map from a perturbed start", d->return_note);
    draw_words(c, f, 2, "One step on the gait (phase plane)", d->orbit_note);
    draw_eigenvalues(c, f);
    draw_return_map(c, f);
    draw_orbit(c, f);
}

/* draw as a kick_canvas_draw_fn */
static int paint(struct kick_canvas *c, const void *f, char *err, size_t errlen)
{
    (void)err;
    (void)errlen;
    draw(c, f);
    return 0;
}

int kick_fixpoint_plot_render(const struct kick_gait_figure *d, uint8_t *rgba, char *err,
                              size_t errlen)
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
    if (fig_init(f, d, err, errlen)) {
        free(f);
        return -1;
    }
    const int rc = kick_canvas_paint(f->L.w, f->L.h, f->th->color.background, paint, f, rgba,
                                     err, errlen);
    free(f);
    return rc;
}

/* kick_fixpoint_plot_render as a kick_render_fn. */
static int render_figure(const void *d, uint8_t *rgba, char *err, size_t errlen)
{
    return kick_fixpoint_plot_render(d, rgba, err, errlen);
}

int kick_fixpoint_plot_png(const struct kick_gait_figure *d, const char *dir, char *err,
                           size_t errlen)
{
    if (check(d, err, errlen))
        return -1;
    return kick_render_figure_png(render_figure, d, d->w, d->h, d->compression, dir,
                                  KICK_FILE_FIXPOINT_PNG, err, errlen);
}
