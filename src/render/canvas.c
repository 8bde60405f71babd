/* canvas.c - primitives as signed-distance quads (see canvas.h). */
#include "render/canvas.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CANVAS_QUADS 16384 /* per draw call: 16-bit indices */

static int prepare(struct kick_canvas *c, int w, int h);

int kick_canvas_begin(struct kick_canvas *c, int w, int h, struct kick_color bg)
{
    if (c->nquads)
        kick_canvas_flush(c);
    if (prepare(c, w, h))
        return -1;
    const uint8_t rgb[3] = {bg.r, bg.g, bg.b};
    return kick_gl_begin(w, h, rgb, c->err, sizeof c->err);
}

static int prepare(struct kick_canvas *c, int w, int h)
{
    c->err[0] = 0;
    if (!c->v) {
        c->v = malloc(CANVAS_QUADS * 4 * sizeof *c->v);
        if (!c->v) {
            snprintf(c->err, sizeof c->err, "out of memory");
            return -1;
        }
        c->cap = CANVAS_QUADS;
    }
    c->w = w;
    c->h = h;
    c->nquads = 0;
    c->stat_quads = c->stat_draws = 0;
    c->clip[2] = c->clip[3] = 0;
    return 0;
}

int kick_canvas_begin_layer(struct kick_canvas *c, int id, int w, int h, int clear,
                            struct kick_color bg)
{
    if (c->nquads)
        kick_canvas_flush(c);
    if (prepare(c, w, h))
        return -1;
    const uint8_t rgb[3] = {bg.r, bg.g, bg.b};
    return kick_gl_begin_layer(id, clear ? rgb : NULL, c->err, sizeof c->err);
}

int kick_canvas_begin_from_layer(struct kick_canvas *c, int id, int w, int h)
{
    if (c->nquads)
        kick_canvas_flush(c);
    if (prepare(c, w, h))
        return -1;
    return kick_gl_begin_from_layer(id, w, h, c->err, sizeof c->err);
}

void kick_canvas_flush(struct kick_canvas *c)
{
    if (c->nquads) {
        kick_gl_draw(c->v, c->nquads);
        c->stat_quads += c->nquads;
        c->stat_draws++;
    }
    c->nquads = 0;
}

void kick_canvas_end(struct kick_canvas *c, uint8_t *rgba)
{
    kick_canvas_flush(c);
    kick_gl_read(rgba);
}

void kick_canvas_free(struct kick_canvas *c)
{
    free(c->v);
    memset(c, 0, sizeof *c);
}

int kick_canvas_paint(int w, int h, struct kick_color bg, kick_canvas_draw_fn draw,
                      const void *ctx, uint8_t *rgba, char *err, size_t errlen)
{
    struct kick_canvas c;
    memset(&c, 0, sizeof c);
    int rc = 0;
    if (kick_canvas_begin(&c, w, h, bg)) {
        snprintf(err, errlen, "%s", c.err);
        rc = -1;
    } else {
        rc = draw(&c, ctx, err, errlen);
        kick_canvas_end(&c, rgba);
        if (rc == 0 && c.err[0]) {
            snprintf(err, errlen, "%s", c.err);
            rc = -1;
        }
    }
    kick_canvas_free(&c);
    return rc;
}

void kick_canvas_clip(struct kick_canvas *c, double x, double y, double w, double h)
{
    kick_canvas_flush(c);
    int x0 = (int)floor(x), y0 = (int)floor(y);
    int x1 = (int)ceil(x + w), y1 = (int)ceil(y + h);
    c->clip[0] = x0;
    c->clip[1] = y0;
    c->clip[2] = x1 - x0;
    c->clip[3] = y1 - y0;
    kick_gl_clip(x0, y0, x1 - x0, y1 - y0);
}

void kick_canvas_unclip(struct kick_canvas *c)
{
    kick_canvas_flush(c);
    c->clip[2] = c->clip[3] = 0;
    kick_gl_clip(0, 0, 0, 0);
}

static struct kick_vertex *quad(struct kick_canvas *c)
{
    if (c->nquads == c->cap)
        kick_canvas_flush(c);
    return c->v + 4 * c->nquads++;
}

static void set_color(struct kick_vertex *v, struct kick_color col)
{
    for (int i = 0; i < 4; i++) {
        v[i].rgba[0] = col.r;
        v[i].rgba[1] = col.g;
        v[i].rgba[2] = col.b;
        v[i].rgba[3] = col.a;
    }
}

void kick_canvas_box(struct kick_canvas *c, double cx, double cy, double dx, double dy,
                     double hx, double hy, double radius, double stroke, struct kick_color col)
{
    if (!(hx > 0) || !(hy > 0) || col.a == 0)
        return;
    if (!isfinite(cx) || !isfinite(cy) || fabs(cx) > 1e6 || fabs(cy) > 1e6)
        return;
    if (radius > hx) radius = hx;
    if (radius > hy) radius = hy;
    /* One pixel of margin for the coverage ramp. */
    double ex = hx + 1.0, ey = hy + 1.0;
    double nx = -dy, ny = dx;
    static const double su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    struct kick_vertex *v = quad(c);
    for (int i = 0; i < 4; i++) {
        double lu = su[i] * ex, lv = sv[i] * ey;
        v[i].x = (float)(cx + lu * dx + lv * nx);
        v[i].y = (float)(cy + lu * dy + lv * ny);
        v[i].u = (float)lu;
        v[i].v = (float)lv;
        v[i].hx = (float)hx;
        v[i].hy = (float)hy;
        v[i].radius = (float)radius;
        v[i].stroke = (float)(stroke > 0 ? stroke * 0.5 : 0.0);
    }
    set_color(v, col);
}

void kick_canvas_line(struct kick_canvas *c, double x0, double y0, double x1, double y1,
                      double width, enum kick_cap cap, struct kick_color col)
{
    double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
    double hw = width * 0.5;
    if (len < 1e-9) {
        if (cap == KICK_CAP_ROUND)
            kick_canvas_disc(c, x0, y0, hw, col);
        return;
    }
    dx /= len;
    dy /= len;
    double hx = len * 0.5 + (cap == KICK_CAP_ROUND ? hw : 0.0);
    kick_canvas_box(c, (x0 + x1) * 0.5, (y0 + y1) * 0.5, dx, dy, hx, hw,
                    cap == KICK_CAP_ROUND ? hw : 0.0, 0, col);
}

void kick_canvas_polyline(struct kick_canvas *c, const double *xy, size_t n, double width,
                          struct kick_color col)
{
    if (n == 1)
        kick_canvas_disc(c, xy[0], xy[1], width * 0.5, col);
    for (size_t i = 1; i < n; i++)
        kick_canvas_line(c, xy[2 * i - 2], xy[2 * i - 1], xy[2 * i], xy[2 * i + 1], width,
                         KICK_CAP_ROUND, col);
}

void kick_canvas_dashed(struct kick_canvas *c, double x0, double y0, double x1, double y1,
                        double width, double dash, double gap, struct kick_color col)
{
    double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
    if (len < 1e-9)
        return;
    dx /= len;
    dy /= len;
    /* Round caps add width/2 at each end: shorten the core of each dash. */
    double core = dash - width;
    if (core < 0.5)
        core = 0.5;
    double period = dash + gap;
    /* Centre the pattern so both ends look alike. */
    size_t n = (size_t)floor((len + gap) / period);
    if (n == 0) {
        kick_canvas_line(c, x0, y0, x1, y1, width, KICK_CAP_ROUND, col);
        return;
    }
    double used = n * period - gap;
    double s = (len - used) * 0.5 + width * 0.5;
    for (size_t i = 0; i < n; i++, s += period) {
        double a = s, b = s + core;
        kick_canvas_line(c, x0 + a * dx, y0 + a * dy, x0 + b * dx, y0 + b * dy, width,
                         KICK_CAP_ROUND, col);
    }
}

void kick_canvas_disc(struct kick_canvas *c, double x, double y, double r, struct kick_color col)
{
    kick_canvas_box(c, x, y, 1, 0, r, r, r, 0, col);
}

void kick_canvas_ring(struct kick_canvas *c, double x, double y, double r, double thickness,
                      struct kick_color col)
{
    kick_canvas_box(c, x, y, 1, 0, r, r, r, thickness, col);
}

void kick_canvas_rect(struct kick_canvas *c, double x, double y, double w, double h,
                      double radius, struct kick_color col)
{
    kick_canvas_box(c, x + w * 0.5, y + h * 0.5, 1, 0, w * 0.5, h * 0.5, radius, 0, col);
}

void kick_canvas_rect_outline(struct kick_canvas *c, double x, double y, double w, double h,
                              double radius, double thickness, struct kick_color col)
{
    kick_canvas_box(c, x + w * 0.5, y + h * 0.5, 1, 0, w * 0.5, h * 0.5, radius, thickness, col);
}

void kick_canvas_quad_flat(struct kick_canvas *c, const double xy[8], struct kick_color col)
{
    /* Opaque: drawn without blending (llvmpipe's read-modify-write per pixel
     * is most of a large fill's cost). */
    int opaque = col.a == 255;
    if (opaque)
        kick_canvas_flush(c);
    struct kick_vertex *v = quad(c);
    for (int i = 0; i < 4; i++) {
        v[i].x = (float)xy[2 * i];
        v[i].y = (float)xy[2 * i + 1];
        v[i].u = v[i].v = v[i].hx = v[i].hy = v[i].radius = 0;
        v[i].stroke = -2;
    }
    set_color(v, col);
    if (opaque) {
        kick_gl_blend(0);
        kick_canvas_flush(c);
        kick_gl_blend(1);
    }
}

void kick_canvas_glyph(struct kick_canvas *c, double x0, double y0, double x1, double y1,
                       double u0, double v0, double u1, double v1, struct kick_color col)
{
    struct kick_vertex *v = quad(c);
    const double px[4] = {x0, x1, x1, x0}, py[4] = {y0, y0, y1, y1};
    const double pu[4] = {u0, u1, u1, u0}, pv[4] = {v0, v0, v1, v1};
    for (int i = 0; i < 4; i++) {
        v[i].x = (float)px[i];
        v[i].y = (float)py[i];
        v[i].u = (float)pu[i];
        v[i].v = (float)pv[i];
        v[i].hx = v[i].hy = v[i].radius = 0;
        v[i].stroke = -1;
    }
    set_color(v, col);
}
