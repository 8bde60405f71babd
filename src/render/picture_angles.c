/* picture_angles.c - the leg angles against time: the whole run faint, the
 * solid curves growing over it frame by frame, the heel strikes dashed, each
 * leg's kicks (where its length changes, its push-offs) shaded in its
 * colour, a cursor at the frame's time; when a leg changes length, the
 * legs' lengths in a panel under it on the same time axis. Its panel is
 * also the slide's and the poster's. */
#include "render/picture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "io/paths.h"

static void layout_angles(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    L->angles = kick_picture_single_panel(sc, L, 0);
}

/* The physical leg that pushes off at strike K: the trailing leg, the
 * stance leg of the step that the strike ends. */
static int push_leg(const struct kick_trajectory *tr, size_t k)
{
    size_t i = kick_picture_first_at(tr->samples, tr->n_samples, tr->strikes[k].t);
    return i < tr->n_samples ? tr->samples[i].stance_leg : 0;
}

/* The lengths panel's legend: the physical legs in their walker colours
 * (none where the legend stands in the title bar: the walker's says it). */
static const struct kick_legend_item *lengths_legend(const struct kick_theme *th, int v, size_t *n)
{
    static struct kick_legend_item it[3];
    struct kick_color shade = kick_color_mix(th->color.leg_a, th->color.background, 0.78);
    it[0] = (struct kick_legend_item){"leg A", th->color.leg_a, 0};
    it[1] = (struct kick_legend_item){"leg B", th->color.leg_b, 0};
    it[2] = (struct kick_legend_item){"shaded: the leg kicks", shade, 3};
    *n = v >= 0 && kick_picture_kind((enum kick_view)v)->legend_in_title ? 0 : 3;
    return it;
}

/* The rate of physical leg LEG's length at sample S (m/s). */
static double leg_rate(const struct kick_sample *s, int leg)
{
    return (s->stance_leg == 1) == (leg == 1) ? s->dl1 : s->dl2;
}

/* A leg whose length changes slower than this (m/s) is not kicking. */
#define KICK_RATE_EPS 1e-6

int kick_scene_leg_kicks(const struct kick_scene *sc, size_t run, int leg, double t)
{
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    size_t i = kick_picture_last_at(tr->samples, tr->n_samples, t);
    if (fabs(leg_rate(&tr->samples[i], leg)) > KICK_RATE_EPS)
        return 1;
    /* A push-off is an instant; it counts within one frame of it. */
    for (size_t k = 0; k < tr->n_strikes; k++) {
        const struct kick_strike *st = &tr->strikes[k];
        if (st->push_impulse > 0 && fabs(st->t - t) <= 0.5 * sc->dt &&
            push_leg(tr, k) == leg)
            return 1;
    }
    return 0;
}

/* The angle plot's rectangle and, when the legs change length, the
 * lengths panel's under it (a third of the height; the time axis's label
 * only under it). */
static int angles_split(const struct kick_scene *sc, enum kick_view v, size_t run,
                        struct kick_rect *angles, struct kick_rect *lengths)
{
    struct kick_layout L;
    kick_scene_layout(sc, v, run, &L);
    *angles = L.angles;
    memset(lengths, 0, sizeof *lengths);
    /* Too short a panel for two plots: the angles alone (still shaded). */
    if (!sc->tracks[run].lengths_vary || L.angles.h < 360 * kick_scene_scale(sc))
        return 0;
    double h = L.angles.h * 0.4;
    angles->h = L.angles.h - h;
    *lengths = kick_rect_at(L.angles.x, L.angles.y + angles->h, L.angles.w, h);
    return 1;
}

/* The angle plot and, when the legs change length, the lengths panel
 * under it, on one time axis: the same left and right edges, the same ticks. */
static int angle_plots(const struct kick_scene *sc, enum kick_view v, size_t run,
                       struct kick_plot *ap, struct kick_plot *lp)
{
    struct kick_rect a, l;
    int split = angles_split(sc, v, run, &a, &l);
    size_t n;
    const struct kick_legend_item *leg = kick_picture_plot_legend(sc->th, (int)v, &n);
    static char tl[64], yl[64];
    kick_picture_time_label(sc, run, tl, sizeof tl);
    const struct kick_track *tk = &sc->tracks[run];
    double s = kick_scene_scale(sc);
    kick_plot_layout(ap, a, tk->time, tk->angle, split ? NULL : tl, "\u03c6 (rad)", leg, n, sc->th,
                     s);
    memset(lp, 0, sizeof *lp);
    if (!split)
        return 0;
    snprintf(yl, sizeof yl, "leg length (%s)", kick_scene_unit(sc, run, KICK_Q_LENGTH));
    size_t nl = 0;
    const struct kick_legend_item *lleg = lengths_legend(sc->th, (int)v, &nl);
    kick_plot_layout(lp, l, tk->time, tk->length, tl, yl, lleg, nl, sc->th, s);
    double x0 = fmax(ap->area.x, lp->area.x);
    double x1 = fmin(ap->area.x + ap->area.w, lp->area.x + lp->area.w);
    ap->area.x = lp->area.x = x0;
    ap->area.w = lp->area.w = x1 - x0;
    lp->x = ap->x;
    return 1;
}

void kick_scene_angles_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                            struct kick_plot *p)
{
    struct kick_plot l;
    angle_plots(sc, v, run, p, &l);
}

int kick_scene_lengths_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                            struct kick_plot *p)
{
    struct kick_plot a;
    return angle_plots(sc, v, run, &a, p);
}

/* Each physical leg's kick windows as bands over plot P in the leg's
 * colour: where its length changes, and a narrow band at each push-off it
 * gives. */
static void draw_kick_shading(struct kick_canvas *c, const struct kick_scene *sc, size_t run,
                              const struct kick_plot *p)
{
    const struct kick_theme *th = sc->th;
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    const struct kick_sample *smp = tr->samples;
    const struct kick_color legs[2] = {th->color.leg_a, th->color.leg_b};
    double px0, py, px1, py1;
    kick_canvas_clip(c, p->area.x, p->area.y, p->area.w, p->area.h);
    for (int leg = 0; leg < 2; leg++) {
        struct kick_color band = legs[leg];
        band.a = 0x38;
        size_t i = 1;
        while (i < tr->n_samples) {
            /* A window: consecutive intervals with the leg's rate non-zero at an end. */
            size_t a = i;
            while (i < tr->n_samples &&
                   (fabs(leg_rate(&smp[i - 1], leg)) > KICK_RATE_EPS ||
                    fabs(leg_rate(&smp[i], leg)) > KICK_RATE_EPS))
                i++;
            if (i > a) {
                kick_plot_project(p, smp[a - 1].t, p->y.hi, &px0, &py);
                kick_plot_project(p, smp[i - 1].t, p->y.lo, &px1, &py1);
                if (px1 - px0 > 0.5)
                    kick_canvas_rect(c, px0, py, px1 - px0, py1 - py, 0, band);
            }
            i++;
        }
        struct kick_color push = legs[leg];
        push.a = 0x90;
        for (size_t k = 0; k < tr->n_strikes; k++) {
            if (!(tr->strikes[k].push_impulse > 0) || push_leg(tr, k) != leg)
                continue;
            kick_plot_project(p, tr->strikes[k].t, p->y.hi, &px0, &py);
            kick_plot_project(p, tr->strikes[k].t, p->y.lo, &px1, &py1);
            double w = 5 * p->s;
            kick_canvas_rect(c, px0 - 0.5 * w, py, w, py1 - py, 0, push);
        }
    }
    kick_canvas_unclip(c);
}

void kick_picture_angles_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                               size_t run, size_t frame, enum kick_pass pass)
{
    const struct kick_theme *th = sc->th;
    struct kick_plot p, lp;
    int lengths = angle_plots(sc, v, run, &p, &lp);
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    size_t last = tr->n_samples - 1;
    double w = th->line.curve * p.s, px, py, px1, py1;
    const enum kick_curve k[2] = {KICK_CURVE_ANGLE2, KICK_CURVE_ANGLE1};
    const struct kick_color col[2] = {th->color.swing, th->color.stance};
    const enum kick_curve kl[2] = {KICK_CURVE_LENGTH_A, KICK_CURVE_LENGTH_B};
    const struct kick_color lcol[2] = {th->color.leg_a, th->color.leg_b};
    struct kick_curve_state *cs = kick_scene_curves(sc, v, run), *ls = NULL;
    if (cs) {
        ls = cs + 4; /* after the phase portrait's and the angles' two each */
        cs += 2;
    }
    size_t idx = kick_scene_sample(sc, run, frame);
    if (pass == KICK_PASS_STATIC || pass == KICK_PASS_FULL) {
        kick_plot_frame(c, &p);
        draw_kick_shading(c, sc, run, &p);
        /* Heel strikes: light dashed verticals. */
        kick_picture_strike_lines(c, sc, tr, &p);
        if (lengths) {
            kick_plot_frame(c, &lp);
            draw_kick_shading(c, sc, run, &lp);
            kick_picture_strike_lines(c, sc, tr, &lp);
        }
    }
    struct kick_color none = {0, 0, 0, 0};
    switch (pass) {
    case KICK_PASS_STATIC: {
        /* The whole run, faint: the solid curve grows over it. Narrower, so
         * the solid line covers it entirely. */
        double f = th->anim.future_fade;
        for (int i = 0; i < 2; i++)
            kick_plot_curve(c, &p, k[i], tr->samples, tr->n_samples, 0, last, w * 0.6,
                            kick_color_mix(col[i], th->color.background, f), none);
        for (int i = 0; i < 2 && lengths; i++)
            kick_plot_curve(c, &lp, kl[i], tr->samples, tr->n_samples, 0, last, w * 0.6,
                            kick_color_mix(lcol[i], th->color.background, f), none);
        break;
    }
    case KICK_PASS_COMMIT:
        for (int i = 0; i < 2; i++)
            kick_curve_advance(c, &p, k[i], tr->samples, tr->n_samples, &cs[i], idx, w, col[i], th->color.strike);
        for (int i = 0; i < 2 && lengths; i++)
            kick_curve_advance(c, &lp, kl[i], tr->samples, tr->n_samples, &ls[i], idx, w, lcol[i], none);
        break;
    case KICK_PASS_DYNAMIC: {
        for (int i = 0; i < 2; i++)
            kick_curve_tail(c, &p, &cs[i], w, col[i]);
        for (int i = 0; i < 2 && lengths; i++)
            kick_curve_tail(c, &lp, &ls[i], w, lcol[i]);
        const struct kick_sample *s = &tr->samples[idx];
        kick_plot_project(&p, s->t, p.y.lo, &px, &py);
        kick_plot_project(&p, s->t, p.y.hi, &px1, &py1);
        kick_canvas_line(c, px, py, px1, py1, th->line.cursor * p.s, KICK_CAP_BUTT,
                         th->color.cursor);
        kick_picture_state_dots(c, &p, th, s, k, 6.5 * p.s);
        if (lengths) {
            kick_plot_project(&lp, s->t, lp.y.lo, &px, &py);
            kick_plot_project(&lp, s->t, lp.y.hi, &px1, &py1);
            kick_canvas_line(c, px, py, px1, py1, th->line.cursor * p.s, KICK_CAP_BUTT,
                             th->color.cursor);
        }
        break;
    }
    case KICK_PASS_FULL:
        for (int i = 0; i < 2; i++)
            kick_plot_curve(c, &p, k[i], tr->samples, tr->n_samples, 0, last, w, col[i], th->color.strike);
        for (int i = 0; i < 2 && lengths; i++)
            kick_plot_curve(c, &lp, kl[i], tr->samples, tr->n_samples, 0, last, w, lcol[i], none);
        break;
    }
}

static void draw_angles(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                        enum kick_pass pass)
{
    kick_picture_one_panel(c, sc, KICK_VIEW_ANGLES, "Leg angles", kick_picture_angles_panel, run,
                           frame, pass);
}

const struct kick_picture_kind kick_picture_angles_kind = {
    .view = KICK_VIEW_ANGLES, .name = "angles", .bit = KICK_PIC_ANGLES,
    .folder = KICK_DIR_ANGLES, .base = 1, .layout = layout_angles, .draw = draw_angles,
};
