/* picture_walker.c - the walker picture: the stick figure of one run on its
 * floor, followed by a smoothed camera (or fitted to its whole path), with
 * its trail, the strikes' and pushes' impulses, the hip torque, a readout of
 * time, step and energy, and why the run ended once it has. Its panel is
 * also the slide's; its view (kick_scene_walker_view) is the poster's. */
#include "render/picture.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/paths.h"
#include "lesson/lesson.h"

static void layout_walker(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    L->walker = kick_picture_single_panel(sc, L, 1);
}

/* A walker panel from the top: the readout line, the walker, the floor,
 * then in the ground the metre labels and the legend line. */
static double legend_line(const struct kick_theme *th, double s)
{
    return kick_text_line_height(KICK_FACE_REGULAR, fmax(th->font.legend, th->font.note) * s);
}

static double label_line(const struct kick_theme *th, double s)
{
    return kick_text_line_height(KICK_FACE_BOLD, th->font.legend * s);
}

/* The readout's band (with the runs' labels' lines under it) and the
 * ground's (the metre labels, the legend's rows) of view V. */
static void walker_bands(const struct kick_scene *sc, enum kick_view v, double *top_h,
                         double *ground_h)
{
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc), pad = 18 * s;
    double tick_fs = th->font.tick * s * 0.9, major = th->line.tick_length * s * 1.8;
    const int rows = sc->legend_rows[v] > 1 ? sc->legend_rows[v] : 1;
    *top_h = pad + kick_text_line_height(KICK_FACE_REGULAR, th->font.readout * s) + pad +
             sc->label_lines[v] * label_line(th, s);
    *ground_h = th->line.floor * s * 0.5 + major + 0.4 * tick_fs +
                kick_text_line_height(KICK_FACE_REGULAR, tick_fs) + 0.5 * pad +
                rows * legend_line(th, s) + 0.6 * pad;
}

void kick_scene_walker_view(const struct kick_scene *sc, enum kick_view v, size_t run, size_t frame,
                            struct kick_walker_view *wv)
{
    struct kick_layout L;
    kick_scene_layout(sc, v, run, &L);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    memset(wv, 0, sizeof *wv);
    wv->r = L.walker;
    wv->slope = tk->in.params->model.slope;
    wv->length_unit = kick_scene_unit(sc, run, KICK_Q_LENGTH);
    wv->length_size = sc->tracks[run].l_unit;
    const struct kick_rect *r = &wv->r;
    if (kick_picture_kind(v)->still || tk->in.params->render.view == KICK_RENDER_FIXED) {
        /* Fit the whole path: floor, feet and the walker's height (the
         * poster, and a camera that stands still). */
        double umin = 0, umax = 0;
        for (size_t i = 0; i < tr->n_samples; i++) {
            const struct kick_sample *s = &tr->samples[i];
            const double u[3] = {s->hip_x, s->foot_x, s->stance_x};
            for (int k = 0; k < 3; k++)
                if (isfinite(u[k])) {
                    umin = fmin(umin, u[k]);
                    umax = fmax(umax, u[k]);
                }
        }
        double l = sc->l_max, pad = 0.35 * l;
        umin -= pad;
        umax += pad;
        if (umax - umin < 3 * l) {
            double c = (umin + umax) * 0.5;
            umin = c - 1.5 * l;
            umax = c + 1.5 * l;
        }
        double cg = cos(wv->slope), sg = sin(wv->slope), cu = (umin + umax) * 0.5;
        double X0 = INFINITY, X1 = -INFINITY, Y0 = INFINITY, Y1 = -INFINITY;
        const double us[2] = {umin - cu, umax - cu}, ys[2] = {-0.12 * l, 1.05 * l};
        for (int a = 0; a < 2; a++)
            for (int b = 0; b < 2; b++) {
                double X = us[a] * cg + ys[b] * sg, Y = -us[a] * sg + ys[b] * cg;
                X0 = fmin(X0, X); X1 = fmax(X1, X);
                Y0 = fmin(Y0, Y); Y1 = fmax(Y1, Y);
            }
        double scale = fmin(r->w * 0.96 / (X1 - X0), r->h * 0.80 / (Y1 - Y0));
        scale = fmin(scale, 0.62 * r->h / l);
        wv->scale = scale;
        wv->cam_u = cu;
        wv->ax = r->x + r->w * 0.5 - scale * (X0 + X1) * 0.5;
        wv->ay = r->y + r->h * 0.47 + scale * (Y0 + Y1) * 0.5;
        return;
    }
    double top_h, ground_h;
    walker_bands(sc, v, &top_h, &ground_h);
    wv->ax = r->x + r->w * 0.5;
    wv->ay = r->y + r->h - ground_h;
    double mid = wv->ay - (r->y + top_h);
    /* The walker fills the space between the readout and the ground, up to
     * 55 % of the panel (a tall picture keeps some floor in view). */
    wv->scale = fmax(fmin(0.9 * mid, 0.55 * r->h), 0.3 * r->h) / sc->l_max;
    size_t k = frame < tk->n_clock ? frame : tk->n_clock - 1;
    double cam = tk->cam_u[k];
    /* Keep the walker well inside the panel whatever the smoothing did. */
    const struct kick_sample *s = &tr->samples[kick_scene_sample(sc, run, frame)];
    double lim = 0.32 * r->w / wv->scale, hu = s->hip_x;
    if (isfinite(hu)) {
        if (cam < hu - lim) cam = hu - lim;
        if (cam > hu + lim) cam = hu + lim;
    }
    wv->cam_u = cam;
}

/* Frames an impulse stays drawn after it acts. */
#define KICK_IMPULSE_FRAMES 8

size_t kick_scene_held_strikes(const struct kick_scene *sc, size_t run, size_t frame, size_t *first)
{
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    double t = frame * sc->dt, hold = KICK_IMPULSE_FRAMES * sc->dt;
    size_t a = 0, n = 0;
    for (size_t k = 0; k < tr->n_strikes; k++) {
        double ts = tr->strikes[k].t;
        if (ts <= t + 1e-9 * sc->dt && ts > t - hold) {
            if (!n)
                a = k;
            n++;
        }
    }
    *first = a;
    return n;
}

void kick_scene_pose_style(const struct kick_scene *sc, struct kick_pose_style *ps)
{
    memset(ps, 0, sizeof *ps);
    ps->mass_max = sc->mass_max;
    ps->l_ref = sc->l_max;
    ps->faint = 0;
    ps->mark_actuated = 1;
}

/* A number for people: V to PLAIN significant digits between 1e-3 and
 * 1e5, else as M×10ⁿ with M to MANT digits (2.5×10⁻⁷, 10⁻⁷; not 2.5e-07),
 * a negative one with a minus sign (U+2212). */
static void fmt_sci(char *buf, size_t n, double v, int plain, int mant)
{
    const char *minus = v < 0 ? "\u2212" : "";
    v = fabs(v);
    if (v == 0 || (v >= 1e-3 && v < 1e5)) {
        snprintf(buf, n, "%s%.*g", minus, plain, v);
        return;
    }
    int e = (int)floor(log10(v));
    double m = v / pow(10, e);
    if (m >= 10 - 0.5 * pow(10, 1 - mant)) { /* 9.99... shown as 10: one more power */
        e++;
        m /= 10;
    }
    static const char *sup[10] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                  "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
    char ex[40] = "";
    if (e < 0)
        strcat(ex, "\u207b");
    char digits[12];
    snprintf(digits, sizeof digits, "%d", abs(e));
    for (char *d = digits; *d; d++)
        strcat(ex, sup[*d - '0']);
    if (fabs(m - 1) < 1e-9)
        snprintf(buf, n, "%s10%s", minus, ex);
    else
        snprintf(buf, n, "%s%.*g\u00d710%s", minus, mant, m, ex);
}

/* A mass for people: 0.1, 2.5, 1×10⁻⁷ (not 1e-07). */
static void fmt_mass(char *buf, size_t n, double v) { fmt_sci(buf, n, v, 6, 3); }

static int actuated(const struct kick_params *p)
{
    return p->actuation.profile != KICK_PROFILE_NONE && p->actuation.amplitude != 0;
}

/* The end-of-run note: a box at the bottom of a walker panel, over the
 * ground, with the reason on one or two lines. */
static void draw_note(struct kick_canvas *c, const struct kick_scene *sc, enum kick_view v,
                      int bad, const char *text, double x, double bottom, double w)
{
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc), fs = th->font.note * s, pad = 0.45 * fs;
    double top_h, ground_h;
    walker_bands(sc, v, &top_h, &ground_h);
    char lines[2][KICK_WRAP_LEN];
    int n = 1;
    double lh = 0;
    /* The largest size (down to 60 %) at which two lines hold the text and
     * the box fits in the ground band. */
    for (;;) {
        n = kick_text_wrap(KICK_FACE_BOLD, fs, text, w - 2 * pad, lines, 2);
        lh = kick_text_line_height(KICK_FACE_BOLD, fs);
        int fits = n * lh + 1.2 * pad <= ground_h - 4 * s &&
                   (n == 1 || kick_text_width(KICK_FACE_BOLD, fs, lines[1]) <= w - 2 * pad);
        if (fits || fs <= th->font.note * s * 0.6)
            break;
        fs *= 0.93;
        pad = 0.45 * fs;
    }
    /* At least as tall as the legend's rows, which it covers. */
    const int rows = sc->legend_rows[v] > 1 ? sc->legend_rows[v] : 1;
    double bh = fmax(n * lh + 1.2 * pad, rows * legend_line(th, s) + 18 * s * 0.6);
    double by = bottom - bh - 4 * s;
    struct kick_color bg = bad ? th->color.note_bg : th->color.background;
    struct kick_color edge = bad ? th->color.fall : th->color.rule;
    struct kick_color col = bad ? th->color.fall : th->color.text;
    kick_canvas_rect(c, x, by, w, bh, 6 * s, bg);
    kick_canvas_rect_outline(c, x, by, w, bh, 6 * s, 2 * s, edge);
    const double ty = by + 0.5 * (bh - n * lh); /* the lines in the middle of the box */
    for (int i = 0; i < n; i++)
        kick_text_fit(c, KICK_FACE_BOLD, fs, x + pad, ty + i * lh, KICK_LEFT, KICK_TOP, col,
                 lines[i], w - 2 * pad);
}

static int has_torque(const struct kick_trajectory *tr)
{
    for (size_t i = 0; i < tr->n_samples; i++)
        if (tr->samples[i].hip_torque != 0)
            return 1;
    return 0;
}

/* The hip torque: an arc around the hip between the legs, its length
 * following |torque| (a full arc at the scene's largest), its heads
 * pointing out when it opens the legs, in when it closes them. */
static void draw_hip_torque(struct kick_canvas *c, const struct kick_scene *sc, size_t run,
                            const struct kick_walker_view *wv, const struct kick_sample *smp)
{
    double q = smp->hip_torque;
    if (!(sc->torque_max > 0) || !(fabs(q) > 1e-3 * sc->torque_max))
        return;
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc);
    double hx, hy, sx, sy, fx, fy;
    kick_walker_project(wv, smp->hip_x, smp->hip_y, &hx, &hy);
    kick_walker_project(wv, smp->stance_x, 0, &sx, &sy);
    kick_walker_project(wv, smp->foot_x, smp->foot_y, &fx, &fy);
    double as = atan2(sy - hy, sx - hx), af = atan2(fy - hy, fx - hx);
    double am = atan2(sin(as) + sin(af), cos(as) + cos(af)); /* between the legs */
    double span = 0.3 + 2.2 * fabs(q) / sc->torque_max;
    double R = 0.16 * sc->tracks[run].l_max * wv->scale;
    kick_canvas_clip(c, wv->r.x, wv->r.y, wv->r.w, wv->r.h);
    kick_walker_arc(c, hx, hy, R, am - 0.5 * span, am + 0.5 * span, q > 0, th->line.arrow * s * 0.7,
                    th->color.torque);
    kick_canvas_unclip(c);
}

/* What feedback setting S is drawn as: the symbol of its label beside the
 * hip, its legend entry and the dimension of its unit. */
static const struct feedback_mark {
    const char *symbol, *legend;
    enum kick_dimension dim;
} *feedback_mark(enum kick_feedback_setting s)
{
    static const struct feedback_mark torque = {"\u03c4", "hip torque set by feedback",
                                                KICK_DIM_TORQUE},
                                      push = {"P", "push-off set by feedback", KICK_DIM_IMPULSE},
                                      amp = {"A", "kick's size set by feedback", KICK_DIM_LENGTH};
    switch (s) {
    case KICK_FEEDBACK_HIP_TORQUE: return &torque;
    case KICK_FEEDBACK_PUSHOFF_IMPULSE: return &push;
    case KICK_FEEDBACK_AMPLITUDE: return &amp;
    case KICK_FEEDBACK_NONE: break;
    }
    return NULL;
}

/* The colour of feedback setting S's label and legend entry: that of the
 * mark of what it sets (the hip torque's arc, the push-off's arrow, the
 * extending leg's glow). */
static struct kick_color feedback_color(const struct kick_theme *th, enum kick_feedback_setting s)
{
    return s == KICK_FEEDBACK_HIP_TORQUE        ? th->color.torque
           : s == KICK_FEEDBACK_PUSHOFF_IMPULSE ? th->color.push
                                                : th->color.actuated;
}

int kick_scene_feedback_label(const struct kick_scene *sc, size_t run, double t, char *buf,
                              size_t n)
{
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    const struct feedback_mark *fm = feedback_mark(tr->feedback);
    if (!fm) {
        if (n)
            buf[0] = 0;
        return 0;
    }
    /* the value set at the last strike by T (at the run's start before the
     * first): each strike's is for the step that starts there */
    double v = tr->feedback_start;
    for (size_t k = 0; k < tr->n_strikes && tr->strikes[k].t <= t + 1e-9 * sc->dt; k++)
        v = tr->strikes[k].feedback_value;
    char val[48];
    fmt_sci(val, sizeof val, v / kick_params_unit_size(tk->in.params, fm->dim), 2, 2);
    snprintf(buf, n, "feedback %s = %s %s", fm->symbol, val,
             kick_params_unit_name(tk->in.params, fm->dim));
    return 1;
}

/* The feedback's label: what it set at the step's strike, beside the hip
 * on the side ahead (behind it when the panel has no room there), in the
 * colour of what it sets. */
static void draw_feedback(struct kick_canvas *c, const struct kick_scene *sc, size_t run,
                          const struct kick_walker_view *wv, const struct kick_sample *smp)
{
    char txt[128];
    if (!kick_scene_feedback_label(sc, run, smp->t, txt, sizeof txt))
        return;
    const struct kick_theme *th = sc->th;
    const double fs = th->font.legend * kick_scene_scale(sc);
    const double gap = 0.24 * sc->tracks[run].l_max * wv->scale;
    double hx, hy;
    kick_walker_project(wv, smp->hip_x, smp->hip_y, &hx, &hy);
    const double w = kick_text_width(KICK_FACE_BOLD, fs, txt);
    const int ahead = hx + gap + w <= wv->r.x + wv->r.w - 0.3 * fs;
    kick_canvas_clip(c, wv->r.x, wv->r.y, wv->r.w, wv->r.h);
    kick_text_draw(c, KICK_FACE_BOLD, fs, ahead ? hx + gap : hx - gap, hy,
                   ahead ? KICK_LEFT : KICK_RIGHT, KICK_MIDDLE,
                   feedback_color(th, sc->tracks[run].in.tr->feedback), txt, NULL);
    kick_canvas_unclip(c);
}

/* An arrow's value just past its tip, on the side it points to. */
static void arrow_label(struct kick_canvas *c, double x0, double y0, double x1, double y1,
                        double fs, struct kick_color col, const char *txt)
{
    double dx = x1 - x0, dy = y1 - y0, len = hypot(dx, dy);
    if (!(len > 0))
        return;
    /* Mostly up or down: beside the tip, and clear of where the arrow starts
     * (a short arrow's label would sit on the floor line); else past it. */
    int upright = fabs(dy) > 1.5 * fabs(dx);
    double x = x1 + (upright ? (dx < 0 ? -0.6 : 0.6) * fs : dx / len * 0.5 * fs);
    double y = upright ? y1 + 0.3 * fs * (dy < 0 ? 1 : -1) : y1 + dy / len * 0.5 * fs;
    if (upright)
        y = dy < 0 ? fmin(y, y0 - 0.75 * fs) : fmax(y, y0 + 0.75 * fs);
    kick_text_draw(c, KICK_FACE_BOLD, fs, x, y, dx < 0 ? KICK_RIGHT : KICK_LEFT,
                   upright ? KICK_MIDDLE : dy < 0 ? KICK_BOTTOM : KICK_TOP, col, txt, NULL);
}

void kick_scene_impulse_label(const struct kick_scene *sc, size_t run, double j, int push,
                              char *buf, size_t n)
{
    const struct kick_params *p = run < sc->n ? sc->tracks[run].in.params : NULL;
    char val[32];
    kick_picture_number(val, sizeof val, j / kick_params_unit_size(p, KICK_DIM_IMPULSE), 2);
    /* the strike's arrow is the floor's whole impulse, normal and friction
     * together (steps.csv's impulse_normal is its normal part): "total" */
    snprintf(buf, n, "%s%s %s", push ? "push " : "total ", val,
             kick_params_unit_name(p, KICK_DIM_IMPULSE));
}

/* The impulses of the strikes held at FRAME: the floor's on the striking
 * foot, the push-off along the trailing leg at the hip; arrows drawn where
 * they acted, their length following the impulse (0.3 leg lengths at the
 * scene's largest), fading over the frames they are held. */
static void draw_impulses(struct kick_canvas *c, const struct kick_scene *sc, size_t run,
                          size_t frame, const struct kick_walker_view *wv)
{
    size_t first, n = kick_scene_held_strikes(sc, run, frame, &first);
    if (!n || !(sc->impulse_max > 0))
        return;
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc), aw = th->line.arrow * s;
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    double m_per_ns = 0.3 * sc->tracks[run].l_max / sc->impulse_max;
    double t = frame * sc->dt, hold = KICK_IMPULSE_FRAMES * sc->dt;
    double lfs = th->font.legend * s;
    kick_canvas_clip(c, wv->r.x, wv->r.y, wv->r.w, wv->r.h);
    for (size_t k = first; k < first + n; k++) {
        const struct kick_strike *st = &tr->strikes[k];
        double fade = 0.7 * fmin(fmax((t - st->t) / hold, 0), 1);
        char txt[64];
        /* The floor's impulse on the foot that lands, from its contact point. */
        double J = hypot(st->impulse_normal, st->impulse_tangential);
        if (J > 0 && isfinite(J)) {
            double x0, y0, x1, y1;
            kick_walker_project(wv, st->stance_x, 0, &x0, &y0);
            kick_walker_project(wv, st->stance_x + st->impulse_tangential * m_per_ns,
                                st->impulse_normal * m_per_ns, &x1, &y1);
            struct kick_color col = kick_color_mix(th->color.impulse, th->color.background, fade);
            kick_walker_arrow(c, x0, y0, x1, y1, aw, col);
            kick_scene_impulse_label(sc, run, J, 0, txt, sizeof txt);
            arrow_label(c, x0, y0, x1, y1, lfs, col, txt);
        }
        /* The push along the trailing leg, from its foot toward the hip. */
        if (st->push_impulse > 0 && isfinite(st->push_impulse)) {
            size_t i = kick_picture_first_at(tr->samples, tr->n_samples, st->t);
            if (i >= tr->n_samples)
                continue;
            const struct kick_sample *pre = &tr->samples[i];
            double foot_x = pre->stance_x; /* the step's stance foot: the trailing one */
            double ux = pre->hip_x - foot_x, uy = pre->hip_y, ul = hypot(ux, uy);
            if (!(ul > 0))
                continue;
            double L = st->push_impulse * m_per_ns / ul;
            double x0, y0, x1, y1;
            kick_walker_project(wv, pre->hip_x, pre->hip_y, &x0, &y0);
            kick_walker_project(wv, pre->hip_x + ux * L, pre->hip_y + uy * L, &x1, &y1);
            struct kick_color col = kick_color_mix(th->color.push, th->color.background, fade);
            kick_walker_arrow(c, x0, y0, x1, y1, aw, col);
            kick_scene_impulse_label(sc, run, st->push_impulse, 1, txt, sizeof txt);
            arrow_label(c, x0, y0, x1, y1, lfs, col, txt);
        }
    }
    kick_canvas_unclip(c);
}

/* Run RUN's readout at time T (s), STEP and ENERGY (J), in its units. */
/* The decimals run RUN's work per step is written with (3 significant
 * digits of the largest), or -1 when its actuators do no work worth
 * showing (none, or a feedback's vanishing torques: under 1e-9 of its
 * energy); *WIDEST gets the work of the most digits. */
static int work_decimals(const struct kick_track *tk, double *widest)
{
    const struct kick_trajectory *tr = tk->in.tr;
    double w_max = 0;
    int negative = 0;
    for (size_t k = 0; k < tr->n_strikes; k++) {
        w_max = fmax(w_max, fabs(tr->strikes[k].actuator_work));
        negative |= tr->strikes[k].actuator_work < 0;
    }
    *widest = negative ? -w_max : w_max;
    if (!(w_max > 1e-9 * fmax(fabs(tk->widest_e), 1e-300)) || !isfinite(w_max))
        return -1;
    const int d = 2 - (int)floor(log10(w_max / tk->e_unit));
    return d < 0 ? 0 : d > 9 ? 9 : d;
}

static void readout_line(const struct kick_scene *sc, size_t run, double t, int step, double energy,
                         char *buf, size_t n)
{
    const struct kick_track *tk = &sc->tracks[run];
    char t_s[32], e_s[32];
    kick_picture_number(t_s, sizeof t_s, t / tk->t_unit, 2);
    kick_picture_number(e_s, sizeof e_s, energy / tk->e_unit, 3);
    snprintf(buf, n, "t = %s %s    step %d    E = %s %s", t_s,
             kick_scene_unit(sc, run, KICK_Q_TIME), step, e_s,
             kick_scene_unit(sc, run, KICK_Q_ENERGY));
}

/* The readout's second line, for a run whose actuators work: the work of
 * the last step done by time T (lesson 8: what each timing's push costs),
 * "work per step -" before the first. 0, or -1 when the run shows none. */
static int work_line(const struct kick_scene *sc, size_t run, double t, char *buf, size_t n)
{
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    double widest;
    const int dec = work_decimals(tk, &widest);
    if (dec < 0)
        return -1;
    double work = NAN;
    for (size_t k = 0; k < tr->n_strikes && tr->strikes[k].t <= t; k++)
        work = tr->strikes[k].actuator_work;
    char w_s[32] = "\u2013";
    if (isfinite(work))
        kick_picture_number(w_s, sizeof w_s, work / tk->e_unit, dec);
    snprintf(buf, n, "actuator work of the last step %s %s", w_s,
             kick_scene_unit(sc, run, KICK_Q_ENERGY));
    return 0;
}

/* The longest readout run RUN shows: its last time and step, its energy
 * of the most digits (the font's digits are all one width). */
static void widest_readout(const struct kick_scene *sc, size_t run, char *buf, size_t n)
{
    const struct kick_track *tk = &sc->tracks[run];
    readout_line(sc, run, tk->widest_t, tk->widest_step, tk->widest_e, buf, n);
}

/* Where run RUN's readout starts in its walker panel R: after its name and
 * the label of what it changes (WITH_NAME), whose width goes in *LABEL_W
 * (0: none). */
static double readout_x(const struct kick_scene *sc, size_t run, const struct kick_rect *r,
                        double inset, int with_name, double *label_w)
{
    const struct kick_track *tk = &sc->tracks[run];
    const double fs = sc->th->font.readout * kick_scene_scale(sc);
    double x = r->x + inset;
    *label_w = 0;
    if (!with_name)
        return x;
    x += kick_text_width(KICK_FACE_BOLD, fs, tk->in.name ? tk->in.name : "run") + fs;
    (void)r;
    return x;
}

/* The readouts' size in view V: the theme's, or as much smaller (to 60 %)
 * as the widest readout of every run drawn side by side needs to fit in
 * its walker panel (the same in every frame: kick_scene_init keeps it). */
static double readout_size(const struct kick_scene *sc, enum kick_view v, int with_name)
{
    const struct kick_theme *th = sc->th;
    const double s = kick_scene_scale(sc), fs = th->font.readout * s;
    const double inset = kick_picture_kind(v)->walker_inset * s;
    double size = round(fs);
    for (size_t run = 0; run < sc->n; run++) {
        struct kick_layout L;
        kick_scene_layout(sc, v, run, &L);
        double label_w;
        const double x = readout_x(sc, run, &L.walker, inset, with_name, &label_w);
        char widest[256];
        widest_readout(sc, run, widest, sizeof widest);
        size = fmin(size, kick_text_fit_size(KICK_FACE_REGULAR, fs, widest,
                                             L.walker.x + L.walker.w - x - inset));
    }
    return size;
}

/* The walker panel's legend of run RUN: the legs by their own colours (the
 * plots' are by role), what marks the stance foot, the masses, then the
 * drives' marks that its run draws. */
#define KICK_WALKER_LEGEND_MAX 10
struct walker_legend {
    struct kick_legend_item items[KICK_WALKER_LEGEND_MAX];
    char hip[64], foot[64];
};

static size_t walker_legend(const struct kick_scene *sc, size_t run, struct walker_legend *wl)
{
    const struct kick_theme *th = sc->th;
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    char mh[40], mf[40];
    const struct kick_model *md = &tk->in.params->model;
    if (tk->scaled) { /* masses in the hip's mass M, the unit of M g l */
        fmt_mass(mf, sizeof mf, md->foot_mass / md->hip_mass);
        snprintf(wl->hip, sizeof wl->hip, "hip M");
        snprintf(wl->foot, sizeof wl->foot, "each foot %s M", mf);
    } else {
        fmt_mass(mh, sizeof mh, md->hip_mass);
        fmt_mass(mf, sizeof mf, md->foot_mass);
        snprintf(wl->hip, sizeof wl->hip, "hip %s kg", mh);
        snprintf(wl->foot, sizeof wl->foot, "each foot %s kg", mf);
    }
    struct kick_color glow = th->color.actuated;
    glow.a = (uint8_t)(glow.a * 0.6);
    struct kick_legend_item *items = wl->items;
    size_t n = 0;
    items[n++] = (struct kick_legend_item){"leg A", th->color.leg_a, 0};
    items[n++] = (struct kick_legend_item){"leg B", th->color.leg_b, 0};
    items[n++] = (struct kick_legend_item){"stance foot", th->color.floor, 4};
    items[n++] = (struct kick_legend_item){wl->hip, th->color.hip, 2};
    items[n++] = (struct kick_legend_item){wl->foot, th->color.floor, 2};
    if (tr->n_strikes > 0)
        items[n++] = (struct kick_legend_item){"strike impulse", th->color.impulse, 5};
    /* what feedback sets replaces its mark's entry (it is drawn in its
     * colour, its value beside the hip) */
    const enum kick_feedback_setting fb = tr->feedback;
    if (kick_picture_has_push(tr) && fb != KICK_FEEDBACK_PUSHOFF_IMPULSE)
        items[n++] = (struct kick_legend_item){"push-off", th->color.push, 5};
    if (sc->torque_max > 0 && has_torque(tr) && fb != KICK_FEEDBACK_HIP_TORQUE)
        items[n++] = (struct kick_legend_item){"hip torque", th->color.torque, 0};
    if (actuated(tk->in.params))
        items[n++] = (struct kick_legend_item){"leg extending", glow, 3};
    const struct feedback_mark *fm = feedback_mark(fb);
    if (fm)
        items[n++] = (struct kick_legend_item){fm->legend, feedback_color(th, fb),
                                               fb == KICK_FEEDBACK_PUSHOFF_IMPULSE ? 5 : 0};
    return n;
}

/* ITEMS[0..N) on rows at most ROOM px wide, greedily: row k is
 * START[k]..START[k+1]; the count of rows returned (at least 1). */
static int legend_wrap(const struct kick_scene *sc, const struct kick_legend_item *items, size_t n,
                       double room, size_t *start)
{
    const double s = kick_scene_scale(sc);
    int rows = 0;
    size_t i = 0;
    start[0] = 0;
    while (i < n) {
        size_t j = i + 1;
        while (j < n && kick_legend_width(items + i, j + 1 - i, sc->th, s) <= room)
            j++;
        start[++rows] = j;
        i = j;
    }
    if (rows == 0)
        start[++rows] = 0;
    return rows;
}

/* Run RUN's label (what it changes) wrapped to the walker panel R's width
 * in view V, up to two lines; the count returned. */
static int label_wrap(const struct kick_scene *sc, enum kick_view v, size_t run,
                      const struct kick_rect *r, char lines[2][KICK_WRAP_LEN])
{
    const struct kick_track *tk = &sc->tracks[run];
    if (sc->n <= 1 || !tk->in.label || !tk->in.label[0])
        return 0;
    const double s = kick_scene_scale(sc), inset = kick_picture_kind(v)->walker_inset * s;
    return kick_text_wrap(KICK_FACE_BOLD, sc->th->font.legend * s, tk->in.label,
                          r->w - 2 * inset - 0.3 * sc->th->font.legend * s, lines, 2);
}

void kick_picture_walker_panel(struct kick_canvas *c, const struct kick_scene *sc, enum kick_view v,
                               size_t run, size_t frame, int with_name, enum kick_pass pass)
{
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    struct kick_walker_view wv;
    kick_scene_walker_view(sc, v, run, frame, &wv);
    size_t idx = kick_scene_sample(sc, run, frame);
    const struct kick_sample *smp = &tr->samples[idx];
    const struct kick_rect *r = &wv.r;

    double pad = 18 * s, fs = th->font.readout * s;
    const struct kick_picture_kind *kind = kick_picture_kind(v);
    double inset = kind->walker_inset * s;
    double lfs = th->font.legend * s;
    double a_l, d_l;
    kick_text_metrics(KICK_FACE_REGULAR, fmax(th->font.legend, th->font.note) * s, &a_l, &d_l, NULL);
    double y_bottom = r->y + r->h - 0.6 * pad - (a_l + d_l) * 0.5;
    double lx = r->x + inset + (kind->walker_inset > 0 ? 0 : 0.3 * lfs);
    if (pass == KICK_PASS_STATIC) {
        kick_walker_ground(c, &wv, th);
        /* The legend, on the ground's bottom rows (the end-of-run note
         * covers it when the run is over): every item, on as many rows as
         * the view's runs need. */
        struct walker_legend wl;
        size_t n = walker_legend(sc, run, &wl);
        size_t start[KICK_WALKER_LEGEND_MAX + 1];
        int rows = legend_wrap(sc, wl.items, n, r->x + r->w - lx - inset, start);
        const int below = (sc->legend_rows[v] > 1 ? sc->legend_rows[v] : 1) - rows;
        for (int k = 0; k < rows; k++) {
            const size_t m = start[k + 1] - start[k];
            double lw = kick_legend_width(wl.items + start[k], m, th, s);
            double y = y_bottom - (rows - 1 - k + below) * legend_line(th, s);
            kick_legend_draw(c, wl.items + start[k], m, th, s, lx + lw, y);
        }
        return;
    }
    kick_walker_floor(c, &wv, th, s, tr, smp->t, 1);
    /* The trail covers the theme's time or the last two steps, whichever is longer. */
    double trail = th->walker.trail_time;
    if (tr->n_strikes > 0)
        trail = fmax(trail, 2.0 * tr->strikes[tr->n_strikes - 1].t / tr->n_strikes);
    size_t from = kick_picture_first_at(tr->samples, tr->n_samples, smp->t - trail);
    if (from > idx)
        from = idx;
    kick_walker_trail(c, &wv, th, s, tr->samples, from, idx, 1);
    struct kick_pose_style ps;
    kick_scene_pose_style(sc, &ps);
    kick_walker_pose(c, &wv, th, s, &tk->in.params->model, smp, &ps);
    draw_hip_torque(c, sc, run, &wv, smp);
    draw_feedback(c, sc, run, &wv, smp);
    draw_impulses(c, sc, run, frame, &wv);

    /* Readout, top left, at one size for the whole run (and for all runs
     * side by side), so that it does not shrink as its numbers grow. */
    char line[256];
    readout_line(sc, run, smp->t, smp->step, smp->energy, line, sizeof line);
    double y = r->y + pad, label_w;
    double x = readout_x(sc, run, r, inset, with_name, &label_w);
    int n_label = 0; /* the label's lines under the readout */
    if (with_name) {
        const char *name = tk->in.name ? tk->in.name : "run";
        kick_text_draw(c, KICK_FACE_BOLD, fs, r->x + inset, y, KICK_LEFT, KICK_TOP,
                       th->color.text, name, NULL);
        /* What the run changes, so side-by-side runs say how they differ:
         * under the readout, wrapped. */
        char lines[2][KICK_WRAP_LEN];
        int nl = label_wrap(sc, v, run, r, lines);
        const double lfs = th->font.legend * s, ly = y + fs * 1.25;
        n_label = nl;
        for (int i = 0; i < nl; i++)
            kick_text_fit(c, KICK_FACE_BOLD, lfs, r->x + inset, ly + i * label_line(th, s),
                          KICK_LEFT, KICK_TOP, th->color.hip, lines[i],
                          r->w - 2 * inset);
    }
    const double rfs = sc->readout_fs[v];
    kick_text_fit(c, KICK_FACE_REGULAR, rfs, x, y, KICK_LEFT, KICK_TOP, th->color.text, line,
                  r->x + r->w - x - inset);
    /* The work of the last step, under the label's lines, in their room
     * (kick_picture_readouts counts it among them) */
    if (work_line(sc, run, smp->t, line, sizeof line) == 0)
        kick_text_fit(c, KICK_FACE_REGULAR, lfs, r->x + inset,
                      y + fs * 1.25 + n_label * label_line(th, s), KICK_LEFT, KICK_TOP,
                      th->color.text, line, r->w - 2 * inset);
    const double lw_line = tk->widest_w[v];
    const struct kick_render *rp = &tk->in.params->render;
    if (rp->slowdown != 1) {
        char slow[64];
        if (rp->slowdown > 1)
            snprintf(slow, sizeof slow, "%g\u00d7 slower than real time", rp->slowdown);
        else
            snprintf(slow, sizeof slow, "%g\u00d7 faster than real time", 1 / rp->slowdown);
        double sw = kick_text_width(KICK_FACE_REGULAR, th->font.legend * s, slow);
        if (x + lw_line + fs + sw < r->x + r->w - inset)
            kick_text_draw(c, KICK_FACE_REGULAR, th->font.legend * s, r->x + r->w - inset,
                           y + fs * 0.55, KICK_RIGHT, KICK_MIDDLE, th->color.muted, slow, NULL);
    }

    /* Why the run ended, over the legend, once it has. */
    if (kick_scene_ended(sc, run, frame)) {
        char why[300];
        kick_picture_reason(sc, run, why, sizeof why);
        draw_note(c, sc, v, tr->outcome != KICK_OUTCOME_WALKING, why, r->x + inset * 0.5,
                  r->y + r->h, r->w - inset);
    }
}

void kick_picture_readouts(struct kick_scene *sc)
{
    /* The legend's rows and the labels' lines first: the walker's place
     * depends on them. */
    const enum kick_view views[2] = {KICK_VIEW_WALKER, KICK_VIEW_SLIDE};
    for (int k = 0; k < 2; k++) {
        enum kick_view v = views[k];
        const struct kick_picture_kind *kind = kick_picture_kind(v);
        const double s = kick_scene_scale(sc), inset = kind->walker_inset * s;
        const double lfs = sc->th->font.legend * s;
        sc->legend_rows[v] = 1;
        sc->label_lines[v] = 0;
        for (size_t run = 0; run < sc->n && (run == 0 || kind->all_runs); run++) {
            struct kick_layout L;
            kick_scene_layout(sc, v, run, &L);
            const struct kick_rect *r = &L.walker;
            double lx = r->x + inset + (kind->walker_inset > 0 ? 0 : 0.3 * lfs);
            struct walker_legend wl;
            size_t start[KICK_WALKER_LEGEND_MAX + 1];
            size_t n = walker_legend(sc, run, &wl);
            int rows = legend_wrap(sc, wl.items, n, r->x + r->w - lx - inset, start);
            sc->legend_rows[v] = rows > sc->legend_rows[v] ? rows : sc->legend_rows[v];
            char lines[2][KICK_WRAP_LEN];
            int nl = v == KICK_VIEW_SLIDE ? label_wrap(sc, v, run, r, lines) : 0;
            double work;
            nl += work_decimals(&sc->tracks[run], &work) >= 0; /* the work line under them */
            sc->label_lines[v] = nl > sc->label_lines[v] ? nl : sc->label_lines[v];
        }
    }
    /* The pictures with walker panels: the walker alone, and the slide with
     * each run's name. */
    sc->readout_fs[KICK_VIEW_WALKER] = readout_size(sc, KICK_VIEW_WALKER, 0);
    sc->readout_fs[KICK_VIEW_SLIDE] = readout_size(sc, KICK_VIEW_SLIDE, 1);
    for (size_t i = 0; i < sc->n; i++) {
        char widest[256];
        widest_readout(sc, i, widest, sizeof widest);
        for (int v = 0; v < KICK_VIEW_COUNT; v++)
            sc->tracks[i].widest_w[v] = sc->readout_fs[v] > 0
                ? kick_text_width(KICK_FACE_REGULAR, sc->readout_fs[v], widest) : 0;
    }
}

/* Its header, then the panel (which has no part in KICK_PASS_COMMIT: it
 * keeps no curves). */
static void draw_walker(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                        enum kick_pass pass)
{
    struct kick_layout L;
    kick_scene_layout(sc, KICK_VIEW_WALKER, run, &L);
    if (pass == KICK_PASS_STATIC)
        kick_picture_header(c, sc, &L.header, kick_picture_run_name(sc, run), sc->title);
    if (pass != KICK_PASS_COMMIT)
        kick_picture_walker_panel(c, sc, KICK_VIEW_WALKER, run, frame, 0, pass);
}

const struct kick_picture_kind kick_picture_walker_kind = {
    .view = KICK_VIEW_WALKER, .name = "walker", .bit = KICK_PIC_WALKER,
    .folder = KICK_DIR_WALKER, .base = 3, .walker_inset = 28,
    .layout = layout_walker, .draw = draw_walker,
};
