/* curve.c - a run's curves on a plot: its samples joined by cubic Hermite
 * pieces, heel strikes as dashed jumps, drawn whole or a frame at a time
 * (see curve.h). */
#include "render/curve.h"

#include <math.h>
#include <stdlib.h>

void kick_curve_point(enum kick_curve k, const struct kick_sample *s, double *x, double *y)
{
    switch (k) {
    case KICK_CURVE_PHASE1: *x = s->phi1; *y = s->dphi1; break;
    case KICK_CURVE_PHASE2: *x = s->phi2; *y = s->dphi2; break;
    case KICK_CURVE_ANGLE1: *x = s->t; *y = s->phi1; break;
    case KICK_CURVE_ANGLE2: *x = s->t; *y = s->phi2; break;
    case KICK_CURVE_LENGTH_A: *x = s->t; *y = s->stance_leg == 1 ? s->l2 : s->l1; break;
    case KICK_CURVE_LENGTH_B: *x = s->t; *y = s->stance_leg == 1 ? s->l1 : s->l2; break;
    case KICK_CURVE_FOOT: *x = s->t; *y = s->foot_y; break;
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
    case KICK_CURVE_FOOT: /* d/dt of l1 cos phi1 - l2 cos phi2 (the stance foot at y = 0) */
        *mx = 1;
        *my = s[i].dl1 * cos(s[i].phi1) - s[i].l1 * sin(s[i].phi1) * s[i].dphi1 -
              s[i].dl2 * cos(s[i].phi2) + s[i].l2 * sin(s[i].phi2) * s[i].dphi2;
        break;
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
