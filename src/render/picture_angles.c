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

/* The colour a leg's kick band has over the background (drawn at this alpha). */
#define KICK_BAND_ALPHA 0x38
struct kick_color kick_picture_kick_band(const struct kick_theme *th, int leg)
{
    struct kick_color c = leg ? th->color.leg_b : th->color.leg_a;
    return kick_color_mix(c, th->color.background, 1.0 - KICK_BAND_ALPHA / 255.0);
}

size_t kick_picture_kick_legend(const struct kick_scene *sc, long run,
                                struct kick_legend_item *it, size_t max)
{
    static const char *const label[2] = {"leg A kicks", "leg B kicks"};
    size_t n = 0;
    for (int leg = 0; leg < 2 && n < max; leg++) {
        int drawn = 0;
        for (size_t i = 0; i < sc->n; i++)
            if (run < 0 || (size_t)run == i)
                drawn |= sc->tracks[i].kick_shaded[leg];
        if (drawn)
            it[n++] = (struct kick_legend_item){label[leg], kick_picture_kick_band(sc->th, leg), 3};
    }
    return n;
}

/* The lengths panel's legend: the physical legs in their walker colours,
 * the bands of their kicks (none where the legend stands in the title bar:
 * the walker's and the title's say it). */
static const struct kick_legend_item *lengths_legend(const struct kick_scene *sc, size_t run,
                                                     int v, size_t *n)
{
    static struct kick_legend_item it[4];
    const struct kick_theme *th = sc->th;
    it[0] = (struct kick_legend_item){"leg A", th->color.leg_a, 0};
    it[1] = (struct kick_legend_item){"leg B", th->color.leg_b, 0};
    *n = 2 + kick_picture_kick_legend(sc, (long)run, it + 2, 2);
    if (v >= 0 && kick_picture_kind((enum kick_view)v)->legend_in_title)
        *n = 0;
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

/* The height of the x tick numbers' row and of the x label's row under a
 * plot at scale S (plot.c's kick_plot_room): a panel with another under it
 * on the same time axis draws neither, the lowest both. */
static double numbers_row(const struct kick_theme *th, double s)
{
    const double tick_fs = th->font.tick * s;
    return 0.45 * tick_fs + kick_text_line_height(KICK_FACE_REGULAR, tick_fs);
}

static double xlabel_row(const struct kick_theme *th, double s)
{
    return 0.45 * th->font.tick * s + kick_text_line_height(KICK_FACE_REGULAR, th->font.label * s);
}

/* The angle plot's rectangle and the panels' under it, on the same time
 * axis: the swing foot's height when it matters, the legs' lengths when
 * they change; as room allows, the foot first (the time axis's numbers
 * and label only under the lowest, which takes their room on top of its
 * share). */
static void angles_split(const struct kick_scene *sc, enum kick_view v, size_t run,
                         struct kick_rect *angles, struct kick_rect *lengths,
                         struct kick_rect *foot, int *has_lengths, int *has_foot)
{
    struct kick_layout L;
    kick_scene_layout(sc, v, run, &L);
    const struct kick_track *tk = &sc->tracks[run];
    const double s = kick_scene_scale(sc), H = L.angles.h;
    *angles = L.angles;
    memset(lengths, 0, sizeof *lengths);
    memset(foot, 0, sizeof *foot);
    *has_foot = tk->foot_matters && H >= 360 * s;
    *has_lengths = tk->lengths_vary && H >= (*has_foot ? 480 : 360) * s;
    int below = *has_foot + *has_lengths;
    if (!below)
        return; /* too short a panel for two plots: the angles alone (still shaded) */
    double h = below == 2 ? 0.24 * H : 0.36 * H;
    double extra = numbers_row(sc->th, s) + xlabel_row(sc->th, s);
    angles->h = H - below * h - extra;
    double y = L.angles.y + angles->h;
    if (*has_lengths) {
        *lengths = kick_rect_at(L.angles.x, y, L.angles.w, h + (*has_foot ? 0 : extra));
        y += lengths->h;
    }
    if (*has_foot)
        *foot = kick_rect_at(L.angles.x, y, L.angles.w, h + extra);
}

/* Run RUN's time axis in its plots when the frame's time is T: its whole
 * run, or for a windowed run the window that ends at T (from the start
 * until the window is full). */
static struct kick_axis time_at(const struct kick_scene *sc, size_t run, double t)
{
    const struct kick_track *tk = &sc->tracks[run];
    if (!(tk->window > 0))
        return tk->time;
    struct kick_axis a;
    double hi = fmax(t, tk->window), lo = hi - tk->window;
    kick_axis_nice_in(&a, lo, hi, 0, 6, tk->t_unit);
    a.lo = lo;
    a.hi = hi;
    return a;
}

/* The angle plot and the panels under it for a frame whose time is T, on
 * one time axis: the same left and right edges, the same ticks. */
static void angle_plots(const struct kick_scene *sc, enum kick_view v, size_t run, double t,
                        struct kick_angle_plots *P)
{
    struct kick_rect a, l, f;
    memset(P, 0, sizeof *P);
    angles_split(sc, v, run, &a, &l, &f, &P->has_lengths, &P->has_foot);
    size_t n;
    const struct kick_legend_item *plot_leg = kick_picture_plot_legend(sc->th, (int)v, &n);
    /* The kick bands' legend goes with the lengths panel, else with the
     * lowest panel (none where the title bar has it). */
    static struct kick_legend_item leg[6], fleg[2];
    memcpy(leg, plot_leg, n * sizeof *leg);
    size_t nf = 0;
    if (n > 0 && !P->has_lengths) {
        if (P->has_foot)
            nf = kick_picture_kick_legend(sc, (long)run, fleg, 2);
        else
            n += kick_picture_kick_legend(sc, (long)run, leg + n, 2);
    }
    static char tl[64], yl[64], fl[64];
    kick_picture_time_label(sc, run, tl, sizeof tl);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_axis time = time_at(sc, run, t);
    double s = kick_scene_scale(sc);
    int below = P->has_lengths || P->has_foot;
    kick_plot_layout(&P->angles, a, time, tk->angle, below ? NULL : tl, "\u03c6 (rad)", leg, n,
                     sc->th, s);
    double x0 = P->angles.area.x, x1 = P->angles.area.x + P->angles.area.w;
    if (P->has_lengths) {
        snprintf(yl, sizeof yl, "leg length (%s)", kick_scene_unit(sc, run, KICK_Q_LENGTH));
        size_t nl = 0;
        const struct kick_legend_item *lleg = lengths_legend(sc, run, (int)v, &nl);
        kick_plot_layout(&P->lengths, l, time, tk->length, P->has_foot ? NULL : tl, yl, lleg, nl,
                         sc->th, s);
        x0 = fmax(x0, P->lengths.area.x);
        x1 = fmin(x1, P->lengths.area.x + P->lengths.area.w);
    }
    if (P->has_foot) {
        snprintf(fl, sizeof fl, "swing foot height (%s)", kick_scene_unit(sc, run, KICK_Q_LENGTH));
        kick_plot_layout(&P->foot, f, time, tk->foot, tl, fl, fleg, nf, sc->th, s);
        x0 = fmax(x0, P->foot.area.x);
        x1 = fmin(x1, P->foot.area.x + P->foot.area.w);
    }
    struct kick_plot *all[3] = {&P->angles, &P->lengths, &P->foot};
    const int on[3] = {1, P->has_lengths, P->has_foot};
    const int lowest = P->has_foot ? 2 : P->has_lengths ? 1 : 0;
    for (int i = 0; i < 3; i++)
        if (on[i]) {
            all[i]->area.x = x0;
            all[i]->area.w = x1 - x0;
            all[i]->x = P->angles.x;
            if (i < lowest) /* its time numbers are the lowest panel's */
                all[i]->area.h += numbers_row(sc->th, s);
        }
}

/* Plot P's frame; with NUMBERS 0 its x ticks without their numbers (a
 * panel under it on the same time axis has them). */
static void panel_frame(struct kick_canvas *c, const struct kick_plot *p, int numbers)
{
    if (numbers) {
        kick_plot_frame(c, p);
        return;
    }
    const double tick_fs = p->th->font.tick * p->s;
    struct kick_ticks t[2];
    kick_ticks_of_axis(&t[0], &p->x, tick_fs);
    kick_ticks_of_axis(&t[1], &p->y, tick_fs);
    for (int k = 0; k < t[0].n; k++)
        t[0].label[k] = "";
    kick_plot_grid(c, p, &t[0], &t[1]);
    kick_plot_axes(c, p, 1);
    kick_plot_ticks(c, p, 0, &t[0]);
    kick_plot_ticks(c, p, 1, &t[1]);
    kick_plot_labels(c, p, 0);
}

/* The time of FRAME in run RUN's plots (a still: its end). */
static double frame_time(const struct kick_scene *sc, size_t run, size_t frame, enum kick_pass pass)
{
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    if (pass == KICK_PASS_FULL)
        return tr->samples[tr->n_samples - 1].t;
    return tr->samples[kick_scene_sample(sc, run, frame)].t;
}

void kick_scene_angle_plots(const struct kick_scene *sc, enum kick_view v, size_t run,
                            size_t frame, struct kick_angle_plots *out)
{
    angle_plots(sc, v, run, frame_time(sc, run, frame, KICK_PASS_DYNAMIC), out);
}

void kick_scene_angles_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                            struct kick_plot *p)
{
    struct kick_angle_plots P;
    angle_plots(sc, v, run, 0, &P);
    *p = P.angles;
}

int kick_scene_lengths_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                            struct kick_plot *p)
{
    struct kick_angle_plots P;
    angle_plots(sc, v, run, 0, &P);
    *p = P.lengths;
    return P.has_lengths;
}

size_t kick_scene_scuffs(const struct kick_scene *sc, size_t run, double *t, size_t max)
{
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    const struct kick_sample *s = tr->samples;
    size_t k = 0;
    for (size_t i = 1; i < tr->n_samples && k < max; i++) {
        /* Down through y = 0 within one step (a strike's pair of samples,
         * and the landing itself, are not scuffs). */
        if (s[i].step != s[i - 1].step || !(s[i - 1].foot_y > 0) || !(s[i].foot_y <= 0))
            continue;
        if (i + 1 < tr->n_samples && s[i + 1].step != s[i].step && s[i + 1].t == s[i].t)
            continue; /* the sample just before a strike: the foot lands */
        double f = s[i - 1].foot_y / (s[i - 1].foot_y - s[i].foot_y);
        t[k++] = s[i - 1].t + f * (s[i].t - s[i - 1].t);
    }
    return k;
}

/* A leg whose windows cover more of its run than this is not shaded (a
 * band over the whole plot says nothing; its lengths panel shows it). */
#define KICK_SHADE_MAX 0.9

/* Physical leg LEG's kick windows of run RUN: calls BAND for each (the
 * first and last sample of the window), returns the time they cover. */
static double kick_windows(const struct kick_trajectory *tr, int leg,
                           void (*band)(void *ctx, size_t a, size_t b), void *ctx)
{
    const struct kick_sample *smp = tr->samples;
    double covered = 0;
    size_t i = 1;
    while (i < tr->n_samples) {
        /* A window: consecutive intervals with the leg's rate non-zero at an end. */
        size_t a = i;
        while (i < tr->n_samples &&
               (fabs(leg_rate(&smp[i - 1], leg)) > KICK_RATE_EPS ||
                fabs(leg_rate(&smp[i], leg)) > KICK_RATE_EPS))
            i++;
        if (i > a) {
            covered += smp[i - 1].t - smp[a - 1].t;
            if (band)
                band(ctx, a - 1, i - 1);
        }
        i++;
    }
    return covered;
}

void kick_picture_kick_shading(struct kick_scene *sc)
{
    for (size_t run = 0; run < sc->n; run++) {
        struct kick_track *tk = &sc->tracks[run];
        const struct kick_trajectory *tr = tk->in.tr;
        double T = tr->samples[tr->n_samples - 1].t - tr->samples[0].t;
        for (int leg = 0; leg < 2; leg++) {
            double covered = kick_windows(tr, leg, NULL, NULL);
            tk->kick_windows[leg] = covered > 0 && !(covered > KICK_SHADE_MAX * T);
            int pushes = 0;
            for (size_t k = 0; k < tr->n_strikes; k++)
                pushes |= tr->strikes[k].push_impulse > 0 && push_leg(tr, k) == leg;
            tk->kick_shaded[leg] = tk->kick_windows[leg] || pushes;
        }
    }
}

struct band_ctx {
    struct kick_canvas *c;
    const struct kick_plot *p;
    const struct kick_sample *smp;
    struct kick_color col;
};

static void draw_band(void *ctx, size_t a, size_t b)
{
    const struct band_ctx *x = ctx;
    const struct kick_plot *p = x->p;
    if (x->smp[b].t < p->x.lo || x->smp[a].t > p->x.hi)
        return; /* outside a window's time axis */
    double px0, py, px1, py1;
    kick_plot_project(p, x->smp[a].t, p->y.hi, &px0, &py);
    kick_plot_project(p, x->smp[b].t, p->y.lo, &px1, &py1);
    if (px1 - px0 > 0.5)
        kick_canvas_rect(x->c, px0, py, px1 - px0, py1 - py, 0, x->col);
}

/* Each physical leg's kick windows as bands over plot P in the leg's
 * colour: where its length changes (unless it does so all through the run),
 * and a narrow band at each push-off it gives. */
static void draw_kick_shading(struct kick_canvas *c, const struct kick_scene *sc, size_t run,
                              const struct kick_plot *p)
{
    const struct kick_theme *th = sc->th;
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    const struct kick_color legs[2] = {th->color.leg_a, th->color.leg_b};
    double px0, py, px1, py1;
    kick_canvas_clip(c, p->area.x, p->area.y, p->area.w, p->area.h);
    for (int leg = 0; leg < 2; leg++) {
        struct band_ctx bc = {c, p, tr->samples, legs[leg]};
        bc.col.a = KICK_BAND_ALPHA;
        if (tk->kick_windows[leg])
            kick_windows(tr, leg, draw_band, &bc);
        struct kick_color push = legs[leg];
        push.a = 0x90;
        for (size_t k = 0; k < tr->n_strikes; k++) {
            if (!(tr->strikes[k].push_impulse > 0) || push_leg(tr, k) != leg)
                continue;
            if (tr->strikes[k].t < p->x.lo || tr->strikes[k].t > p->x.hi)
                continue;
            kick_plot_project(p, tr->strikes[k].t, p->y.hi, &px0, &py);
            kick_plot_project(p, tr->strikes[k].t, p->y.lo, &px1, &py1);
            double w = 5 * p->s;
            kick_canvas_rect(c, px0 - 0.5 * w, py, w, py1 - py, 0, push);
        }
    }
    kick_canvas_unclip(c);
}

/* The foot panel's floor: the ground's colour under y = 0, the floor's
 * line on it, "floor" on the ground at its left; each scuff a ring on the
 * line, the first labelled with its time. */
static void draw_floor(struct kick_canvas *c, const struct kick_scene *sc,
                       const struct kick_plot *p)
{
    const struct kick_theme *th = sc->th;
    double x0, y0, x1, y1;
    kick_plot_project(p, p->x.lo, 0, &x0, &y0);
    kick_plot_project(p, p->x.hi, p->y.lo, &x1, &y1);
    kick_canvas_clip(c, p->area.x, p->area.y, p->area.w, p->area.h);
    if (y1 > y0)
        kick_canvas_rect(c, x0, y0, x1 - x0, y1 - y0, 0, th->color.ground);
    kick_canvas_line(c, x0, y0, x1, y0, th->line.floor * p->s, KICK_CAP_BUTT, th->color.floor);
    kick_canvas_unclip(c);
    const double fs = th->font.legend * p->s;
    if (y1 - y0 > 1.1 * fs)
        kick_text_draw(c, KICK_FACE_REGULAR, fs, x0 + 0.4 * fs, y0 + 0.2 * fs, KICK_LEFT, KICK_TOP,
                       th->color.muted, "floor", NULL);
}

static void draw_scuffs(struct kick_canvas *c, const struct kick_scene *sc, size_t run,
                        const struct kick_plot *p)
{
    const struct kick_theme *th = sc->th;
    double t[64];
    size_t n = kick_scene_scuffs(sc, run, t, 64);
    const double fs = th->font.legend * p->s, r = 0.45 * fs;
    int labelled = 0;
    for (size_t k = 0; k < n; k++) {
        if (t[k] < p->x.lo || t[k] > p->x.hi)
            continue;
        double px, py;
        kick_plot_project(p, t[k], 0, &px, &py);
        kick_canvas_ring(c, px, py, r, 0.3 * r, th->color.fall);
        if (labelled)
            continue;
        labelled = 1;
        char num[32], txt[64];
        const struct kick_track *tk = &sc->tracks[run];
        kick_picture_number(num, sizeof num, t[k] / tk->t_unit, 3);
        snprintf(txt, sizeof txt, "scuff %s %s", num, kick_scene_unit(sc, run, KICK_Q_TIME));
        double w = kick_text_width(KICK_FACE_BOLD, fs, txt);
        int right = px + r + 0.3 * fs + w < p->area.x + p->area.w;
        kick_text_draw(c, KICK_FACE_BOLD, fs, right ? px + r + 0.3 * fs : px - r - 0.3 * fs,
                       py - 0.3 * fs, right ? KICK_LEFT : KICK_RIGHT, KICK_BOTTOM, th->color.fall,
                       txt, NULL);
    }
}

/* The first sample at or after the start of plot P's time axis. */
static size_t first_in(const struct kick_trajectory *tr, const struct kick_plot *p)
{
    size_t i = kick_picture_first_at(tr->samples, tr->n_samples, p->x.lo);
    return i > 0 ? i - 1 : 0;
}

void kick_picture_angles_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                               size_t run, size_t frame, enum kick_pass pass)
{
    const struct kick_theme *th = sc->th;
    const struct kick_track *tk = &sc->tracks[run];
    /* A windowed run's axes move with the frame: nothing of it is kept in
     * the layer, each frame draws the whole of it. */
    const int moving = tk->window > 0;
    if (moving && (pass == KICK_PASS_STATIC || pass == KICK_PASS_COMMIT))
        return;
    struct kick_angle_plots P;
    angle_plots(sc, v, run, frame_time(sc, run, frame, pass), &P);
    struct kick_plot *const p = &P.angles;
    const int nplots = 3;
    struct kick_plot *const plots[3] = {&P.angles, &P.lengths, &P.foot};
    const int on[3] = {1, P.has_lengths, P.has_foot};
    const struct kick_trajectory *tr = tk->in.tr;
    size_t last = tr->n_samples - 1;
    double w = th->line.curve * p->s, px, py, px1, py1;
    /* Each plot's curves: the angles' two, the lengths' two, the foot's one. */
    const enum kick_curve k[2] = {KICK_CURVE_ANGLE2, KICK_CURVE_ANGLE1};
    const enum kick_curve curve[3][2] = {{KICK_CURVE_ANGLE2, KICK_CURVE_ANGLE1},
                                         {KICK_CURVE_LENGTH_A, KICK_CURVE_LENGTH_B},
                                         {KICK_CURVE_FOOT, KICK_CURVE_FOOT}};
    const int ncurves[3] = {2, 2, 1};
    const struct kick_color col[3][2] = {{th->color.swing, th->color.stance},
                                         {th->color.leg_a, th->color.leg_b},
                                         {th->color.swing, th->color.swing}};
    struct kick_color none = {0, 0, 0, 0};
    const struct kick_color jump[3] = {th->color.strike, none, none};
    struct kick_curve_state *cs = kick_scene_curves(sc, v, run), *state[3] = {NULL, NULL, NULL};
    if (cs) { /* after the phase portrait's two: angles two, lengths two, foot one */
        state[0] = cs + 2;
        state[1] = cs + 4;
        state[2] = cs + 6;
    }
    size_t idx = kick_scene_sample(sc, run, frame);
    if (pass == KICK_PASS_STATIC || pass == KICK_PASS_FULL || moving) {
        for (int j = 0; j < nplots; j++) {
            if (!on[j])
                continue;
            panel_frame(c, plots[j], j == (P.has_foot ? 2 : P.has_lengths ? 1 : 0));
            if (j == 2)
                draw_floor(c, sc, plots[j]);
            draw_kick_shading(c, sc, run, plots[j]);
            kick_picture_strike_lines(c, sc, tr, plots[j]);
        }
    }
    /* A moving window draws its samples from the window's start only. */
    size_t from = moving ? first_in(tr, p) : 0;
    double f = th->anim.future_fade;
    if (moving && pass == KICK_PASS_DYNAMIC) {
        /* The window: the run so far solid over what is still to come in it, faint. */
        size_t to = kick_picture_last_at(tr->samples, tr->n_samples, p->x.hi);
        for (int j = 0; j < nplots; j++)
            for (int i = 0; i < ncurves[j] && on[j] && to > idx; i++)
                kick_plot_curve(c, plots[j], curve[j][i], tr->samples, tr->n_samples, idx, to,
                                w * 0.6, kick_color_mix(col[j][i], th->color.background, f), none);
        for (int j = 0; j < nplots; j++)
            for (int i = 0; i < ncurves[j] && on[j]; i++)
                kick_plot_curve(c, plots[j], curve[j][i], tr->samples, tr->n_samples, from, idx,
                                w, col[j][i], jump[j]);
    } else switch (pass) {
    case KICK_PASS_STATIC:
        /* The whole run, faint: the solid curve grows over it. Narrower, so
         * the solid line covers it entirely. */
        for (int j = 0; j < nplots; j++)
            for (int i = 0; i < ncurves[j] && on[j]; i++)
                kick_plot_curve(c, plots[j], curve[j][i], tr->samples, tr->n_samples, 0, last,
                                w * 0.6, kick_color_mix(col[j][i], th->color.background, f), none);
        break;
    case KICK_PASS_COMMIT:
        for (int j = 0; j < nplots; j++)
            for (int i = 0; i < ncurves[j] && on[j] && state[j]; i++)
                kick_curve_advance(c, plots[j], curve[j][i], tr->samples, tr->n_samples,
                                   &state[j][i], idx, w, col[j][i], jump[j]);
        break;
    case KICK_PASS_DYNAMIC:
        for (int j = 0; j < nplots; j++)
            for (int i = 0; i < ncurves[j] && on[j] && state[j]; i++)
                kick_curve_tail(c, plots[j], &state[j][i], w, col[j][i]);
        break;
    case KICK_PASS_FULL:
        for (int j = 0; j < nplots; j++)
            for (int i = 0; i < ncurves[j] && on[j]; i++)
                kick_plot_curve(c, plots[j], curve[j][i], tr->samples, tr->n_samples, from, last,
                                w, col[j][i], jump[j]);
        break;
    }
    if (P.has_foot && (pass == KICK_PASS_FULL || pass == KICK_PASS_DYNAMIC))
        draw_scuffs(c, sc, run, &P.foot);
    if (pass == KICK_PASS_DYNAMIC) {
        const struct kick_sample *s = &tr->samples[idx];
        for (int j = 0; j < nplots; j++) {
            if (!on[j])
                continue;
            const struct kick_plot *q = plots[j];
            kick_plot_project(q, s->t, q->y.lo, &px, &py);
            kick_plot_project(q, s->t, q->y.hi, &px1, &py1);
            kick_canvas_line(c, px, py, px1, py1, th->line.cursor * p->s, KICK_CAP_BUTT,
                             th->color.cursor);
        }
        kick_picture_state_dots(c, p, th, s, k, 6.5 * p->s);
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
