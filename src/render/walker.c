/* walker.c - stick figure, floor, footprints, trail (see walker.h). */
#include "render/walker.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "render/text.h"

void kick_walker_project(const struct kick_walker_view *v, double x, double y, double *px,
                         double *py)
{
    double u = x - v->cam_u, cg = cos(v->slope), sg = sin(v->slope);
    double X = u * cg + y * sg, Y = -u * sg + y * cg;
    *px = v->ax + v->scale * X;
    *py = v->ay - v->scale * Y;
}

void kick_walker_ground(struct kick_canvas *c, const struct kick_walker_view *v,
                        const struct kick_theme *th)
{
    const struct kick_rect *r = &v->r;
    kick_canvas_clip(c, r->x, r->y, r->w, r->h);
    double k = tan(v->slope);
    /* A flat quad from the floor line down: its edge lies under the floor
     * line, which is drawn over it anti-aliased. */
    double xl = r->x - 4, xr = r->x + r->w + 4, bottom = r->y + r->h + 4;
    double yl = v->ay + (xl - v->ax) * k, yr = v->ay + (xr - v->ax) * k;
    const double ground[8] = {xl, yl, xr, yr, xr, fmax(bottom, yr + 1), xl, fmax(bottom, yl + 1)};
    kick_canvas_quad_flat(c, ground, th->color.ground);
    kick_canvas_unclip(c);
}

void kick_walker_floor_label(char *buf, size_t n, long whole, const char *unit)
{
    snprintf(buf, n, "%s%ld %s", whole < 0 ? "\u2212" : "", labs(whole), unit ? unit : "m");
}

void kick_walker_floor(struct kick_canvas *c, const struct kick_walker_view *v,
                       const struct kick_theme *th, double s, const struct kick_trajectory *tr,
                       double t, int labels)
{
    const struct kick_rect *r = &v->r;
    kick_canvas_clip(c, r->x, r->y, r->w, r->h);
    double cg = cos(v->slope), sg = sin(v->slope);
    /* Screen directions (y down): along the floor forward, and into the ground. */
    double dx = cg, dy = sg, nx = -sg, ny = cg;
    double big = 2.0 * (r->w + r->h);
    double fw = th->line.floor * s;
    /* Ticks, into the ground. */
    double span_m = big / v->scale;
    const double tenth = 0.1 * (v->length_size > 0 ? v->length_size : 1); /* m between ticks */
    long k0 = (long)floor((v->cam_u - span_m) / tenth), k1 = (long)ceil((v->cam_u + span_m) / tenth);
    double minor = th->line.tick_length * s * 0.9, major = minor * 2.0;
    double tick_fs = th->font.tick * s * 0.9;
    int sparse = tenth * v->scale < 6.0; /* too dense to read: whole units only */
    for (long k = k0; k <= k1; k++) {
        int metre = k % 10 == 0;
        if (sparse && !metre)
            continue;
        double px, py;
        kick_walker_project(v, k * tenth, 0, &px, &py);
        if (px < r->x - 50 || px > r->x + r->w + 50)
            continue;
        double len = metre ? major : minor;
        kick_canvas_line(c, px, py, px + nx * (len + fw * 0.5), py + ny * (len + fw * 0.5),
                         th->line.floor_tick * s * (metre ? 1.3 : 1.0), KICK_CAP_BUTT,
                         th->color.floor_tick);
        if (labels && metre) {
            char buf[32];
            kick_walker_floor_label(buf, sizeof buf, k / 10, v->length_unit);
            double hw = 0.5 * kick_text_width(KICK_FACE_REGULAR, tick_fs, buf) + 2;
            double lxp = px + nx * (major + 0.4 * tick_fs);
            if (lxp - hw < r->x || lxp + hw > r->x + r->w)
                continue; /* a cut label reads wrong */
            kick_text_draw(c, KICK_FACE_REGULAR, tick_fs, px + nx * (major + 0.4 * tick_fs),
                           py + ny * (major + 0.4 * tick_fs), KICK_CENTER, KICK_TOP,
                           th->color.muted, buf, NULL);
        }
    }
    /* The floor line. */
    kick_canvas_line(c, v->ax - dx * big, v->ay - dy * big, v->ax + dx * big, v->ay + dy * big, fw,
                     KICK_CAP_BUTT, th->color.floor);
    /* Footprints: where a stance foot stood. */
    double fp_w = fmax(0.07 * v->scale, 9 * s) * 0.5, fp_h = fmax(3.5 * s, 1.5);
    for (size_t i = 0; i <= tr->n_strikes; i++) {
        double x = 0;
        if (i > 0) {
            if (tr->strikes[i - 1].t > t + 1e-12)
                break;
            x = tr->strikes[i - 1].stance_x;
        }
        double px, py;
        kick_walker_project(v, x, 0, &px, &py);
        kick_canvas_box(c, px + nx * fp_h * 0.6, py + ny * fp_h * 0.6, dx, dy, fp_w,
                        fp_h, fp_h, 0, th->color.footprint);
    }
    kick_canvas_unclip(c);
}

/* The hip's velocity in the floor frame, forward +x as the samples' x (from
 * the stance leg's rates, in the paper's angles: its x is mirrored). */
static void hip_velocity(const struct kick_sample *s, double *vx, double *vy)
{
    *vx = -(s->dl1 * sin(s->phi1) + s->l1 * s->dphi1 * cos(s->phi1));
    *vy = s->dl1 * cos(s->phi1) - s->l1 * s->dphi1 * sin(s->phi1);
}

/* The hip between samples A and A + 1, a fraction F of the way: a cubic
 * Hermite with the hip's velocities, so sparse samples draw a smooth path. */
static void hip_at(const struct kick_sample *smp, size_t a, double f, double *x, double *y)
{
    const struct kick_sample *p = &smp[a], *q = &smp[a + 1];
    double dt = q->t - p->t;
    if (!(dt > 1e-12)) {
        *x = p->hip_x + f * (q->hip_x - p->hip_x);
        *y = p->hip_y + f * (q->hip_y - p->hip_y);
        return;
    }
    double vx0, vy0, vx1, vy1;
    hip_velocity(p, &vx0, &vy0);
    hip_velocity(q, &vx1, &vy1);
    double f2 = f * f, f3 = f2 * f;
    double h00 = 2 * f3 - 3 * f2 + 1, h10 = f3 - 2 * f2 + f, h01 = -2 * f3 + 3 * f2, h11 = f3 - f2;
    *x = h00 * p->hip_x + h10 * dt * vx0 + h01 * q->hip_x + h11 * dt * vx1;
    *y = h00 * p->hip_y + h10 * dt * vy0 + h01 * q->hip_y + h11 * dt * vy1;
}

void kick_walker_trail(struct kick_canvas *c, const struct kick_walker_view *v,
                       const struct kick_theme *th, double s, const struct kick_sample *smp,
                       size_t from, size_t to, int fade)
{
    if (to <= from)
        return;
    kick_canvas_clip(c, v->r.x, v->r.y, v->r.w, v->r.h);
    double w = th->line.trail * s;
    double t0 = smp[from].t, t1 = smp[to].t, span = t1 - t0 > 1e-9 ? t1 - t0 : 1;
    double lx, ly;
    kick_walker_project(v, smp[from].hip_x, smp[from].hip_y, &lx, &ly);
    for (size_t i = from + 1; i <= to; i++) {
        double px, py;
        kick_walker_project(v, smp[i].hip_x, smp[i].hip_y, &px, &py);
        /* The hip's path bends gently (radius about a leg length): 8 px
         * chords stay within a tenth of a pixel of it. */
        int sub = (int)ceil(hypot(px - lx, py - ly) / 8.0);
        if (sub > 32)
            sub = 32;
        if (sub < 1)
            sub = 1;
        for (int j = 1; j <= sub; j++) {
            double x, y, qx = px, qy = py;
            if (j < sub) {
                hip_at(smp, i - 1, (double)j / sub, &x, &y);
                kick_walker_project(v, x, y, &qx, &qy);
            }
            if (!(i == to && j == sub) && (qx - lx) * (qx - lx) + (qy - ly) * (qy - ly) < 16)
                continue;
            double tt = smp[i - 1].t + (smp[i].t - smp[i - 1].t) * j / sub;
            double f = fade ? (tt - t0) / span : 1.0;
            /* Opaque colours (see canvas.h): the trail mixed into the background. */
            struct kick_color col =
                kick_color_mix(th->color.background, th->color.trail, 0.08 + 0.5 * f);
            kick_canvas_line(c, lx, ly, qx, qy, w, KICK_CAP_ROUND, col);
            lx = qx;
            ly = qy;
        }
    }
    kick_canvas_unclip(c);
}

double kick_walker_disc_radius(const struct kick_walker_view *v, const struct kick_theme *th,
                               double s, const struct kick_pose_style *ps, double mass)
{
    double ref = ps->mass_max > 0 ? ps->mass_max : 1;
    double f = mass > 0 ? sqrt(mass / ref) : 0; /* area follows mass */
    double r = th->walker.disc_max * ps->l_ref * f * v->scale;
    double rmin = th->walker.disc_min * s;
    return r > rmin ? r : rmin;
}

void kick_walker_pose(struct kick_canvas *c, const struct kick_walker_view *v,
                      const struct kick_theme *th, double s, const struct kick_model *m,
                      const struct kick_sample *smp, const struct kick_pose_style *ps)
{
    kick_canvas_clip(c, v->r.x, v->r.y, v->r.w, v->r.h);
    double sx, sy, hx, hy, fx, fy;
    kick_walker_project(v, smp->stance_x, 0, &sx, &sy);
    kick_walker_project(v, smp->hip_x, smp->hip_y, &hx, &hy);
    kick_walker_project(v, smp->foot_x, smp->foot_y, &fx, &fy);
    struct kick_color bg = th->color.background;
    /* By physical leg, not by role: the stance leg is leg stance_leg. */
    int a_stands = smp->stance_leg != 1;
    struct kick_color la = kick_color_mix(th->color.leg_a, bg, ps->faint);
    struct kick_color lb = kick_color_mix(th->color.leg_b, bg, ps->faint);
    struct kick_color stance = a_stands ? la : lb, swing = a_stands ? lb : la;
    struct kick_color hip = kick_color_mix(th->color.hip, bg, ps->faint);
    double lw = th->line.leg * s, edge = th->line.outline * s;
    if (ps->mark_actuated) {
        /* Glow grows in over the first 5 cm/s so it does not flicker. */
        const double rates[2] = {smp->dl1, smp->dl2};
        const double *ends[2][4] = {{&sx, &sy, &hx, &hy}, {&hx, &hy, &fx, &fy}};
        for (int leg = 1; leg >= 0; leg--) {
            double a = rates[leg] / 0.05;
            if (!(a > 0.02))
                continue;
            if (a > 1)
                a = 1;
            struct kick_color g = th->color.actuated;
            g.a = (uint8_t)lround(g.a * (0.25 + 0.5 * a));
            kick_canvas_line(c, *ends[leg][0], *ends[leg][1], *ends[leg][2], *ends[leg][3],
                             th->line.glow * s, KICK_CAP_ROUND, g);
        }
    }
    double rf = kick_walker_disc_radius(v, th, s, ps, m->foot_mass);
    double rh = kick_walker_disc_radius(v, th, s, ps, m->hip_mass);
    /* The swing leg, then the stance leg over it, each on a background edge
     * as wide as the theme's outline: where they meet at the hip or cross in
     * mid-swing the edge keeps them apart. A faint pose (the poster's
     * earlier ones) has no edge, so it does not cut the poses behind it. */
    double e = ps->faint > 0 ? 0 : edge;
    if (e > 0)
        kick_canvas_line(c, hx, hy, fx, fy, lw + 2 * e, KICK_CAP_ROUND, bg);
    kick_canvas_line(c, hx, hy, fx, fy, lw, KICK_CAP_ROUND, swing);
    if (e > 0)
        kick_canvas_disc(c, fx, fy, rf + e, bg);
    kick_canvas_disc(c, fx, fy, rf, swing);
    if (e > 0)
        kick_canvas_line(c, sx, sy, hx, hy, lw + 2 * e, KICK_CAP_ROUND, bg);
    kick_canvas_line(c, sx, sy, hx, hy, lw, KICK_CAP_ROUND, stance);
    kick_canvas_disc(c, sx, sy, rf, stance);
    /* The stance foot is pinned: a ring around it in the floor's colour. */
    kick_canvas_ring(c, sx, sy, rf + 2.0 * edge + 0.5 * lw, fmax(0.4 * lw, 1.5),
                     kick_color_mix(th->color.floor, bg, ps->faint));
    kick_canvas_disc(c, hx, hy, rh, hip);
    kick_canvas_unclip(c);
}

void kick_walker_arrow(struct kick_canvas *c, double x0, double y0, double x1, double y1,
                       double width, struct kick_color col)
{
    double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
    if (!(len > 1e-6))
        return;
    dx /= len;
    dy /= len;
    double head = fmin(4.0 * width, 0.6 * len);
    /* The shaft stops short of the tip, so the head's point stays sharp. */
    kick_canvas_line(c, x0, y0, x1 - dx * head * 0.6, y1 - dy * head * 0.6, width, KICK_CAP_BUTT,
                     col);
    const double sp = 0.5; /* half the head's opening, rad */
    for (int k = -1; k <= 1; k += 2) {
        double cs = cos(sp), sn = k * sin(sp);
        double bx = -(dx * cs - dy * sn), by = -(dx * sn + dy * cs);
        kick_canvas_line(c, x1, y1, x1 + bx * head, y1 + by * head, width, KICK_CAP_ROUND, col);
    }
}

void kick_walker_arc(struct kick_canvas *c, double cx, double cy, double r, double a0, double a1,
                     int opening, double width, struct kick_color col)
{
    int n = (int)ceil(fabs(a1 - a0) * r / 4.0) + 1;
    if (n > 64)
        n = 64;
    double xy[2 * 65];
    for (int i = 0; i <= n; i++) {
        double a = a0 + (a1 - a0) * i / n;
        xy[2 * i] = cx + r * cos(a);
        xy[2 * i + 1] = cy + r * sin(a);
    }
    kick_canvas_polyline(c, xy, (size_t)n + 1, width, col);
    /* Heads: tangent at each end, pointing out of the arc when opening. */
    double head = 3.5 * width;
    for (int end = 0; end < 2; end++) {
        double a = end ? a1 : a0, dir = (a1 > a0 ? 1 : -1) * (end ? 1 : -1);
        if (!opening)
            dir = -dir;
        double tx = -sin(a) * dir, ty = cos(a) * dir;
        double px = cx + r * cos(a), py = cy + r * sin(a);
        for (int k = -1; k <= 1; k += 2) {
            double cs = cos(0.5), sn = k * sin(0.5);
            double bx = -(tx * cs - ty * sn), by = -(tx * sn + ty * cs);
            kick_canvas_line(c, px, py, px + bx * head, py + by * head, width, KICK_CAP_ROUND, col);
        }
    }
}
