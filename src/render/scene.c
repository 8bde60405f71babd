/* scene.c - layout and drawing of every view (see scene.h). */
#include "render/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/gl.h"
#include "render/text.h"

/* ------------------------------------------------------------------ */
/* Building the scene                                                  */

static double hip_u(const struct kick_sample *s) { return -s->hip_x; }

/* Camera: a local linear fit of the hip's forward position over a Gaussian
 * window (no lag at constant speed, none of the step-to-step wobble, no
 * overshoot at the ends). Deterministic: a function of the samples only. */
static void smooth_camera(struct kick_track *tk, const struct kick_sample *smp, double dt,
                          double sigma)
{
    size_t n = tk->n_clock;
    long half = (long)ceil(3.0 * sigma / dt);
    for (size_t k = 0; k < n; k++) {
        double sw = 0, st = 0, su = 0, stt = 0, stu = 0;
        long a = (long)k - half, b = (long)k + half;
        if (a < 0) a = 0;
        if (b > (long)n - 1) b = (long)n - 1;
        for (long j = a; j <= b; j++) {
            double t = (j - (long)k) * dt, w = exp(-0.5 * t * t / (sigma * sigma));
            /* frame_sample[0..n) is filled before the camera is smoothed */
            double u = hip_u(&smp[tk->frame_sample[j]]); // NOLINT(clang-analyzer-core.uninitialized.ArraySubscript)
            if (!isfinite(u))
                continue; /* a broken sample does not carry the camera away */
            sw += w;
            st += w * t;
            su += w * u;
            stt += w * t * t;
            stu += w * t * u;
        }
        double det = sw * stt - st * st;
        /* Value of the fitted line at t = 0 (the frame itself). */
        double u0 = fabs(det) > 1e-12 * sw * sw * dt * dt ? (su * stt - st * stu) / det
                    : sw > 0 ? su / sw : 0;
        tk->cam_u[k] = isfinite(u0) ? u0 : 0;
    }
}

static int build_track(struct kick_track *tk, const struct kick_render_run_input *in, double dt,
                       double sigma, char *err, size_t errlen)
{
    memset(tk, 0, sizeof *tk);
    tk->in = *in;
    const struct kick_trajectory *tr = in->tr;
    const char *name = in->name ? in->name : "run";
    if (!tr || !in->params) {
        snprintf(err, errlen, "run %s: nothing to render", name);
        return -1;
    }
    if (tr->n_samples == 0 || !tr->samples) {
        snprintf(err, errlen, "run %s: the trajectory has no samples", name);
        return -1;
    }
    const struct kick_sample *s = tr->samples;
    for (size_t i = 1; i < tr->n_samples; i++)
        if (!(s[i].t >= s[i - 1].t)) {
            snprintf(err, errlen, "run %s: samples out of time order at %zu", name, i);
            return -1;
        }
    double t_last = s[tr->n_samples - 1].t;
    if (!isfinite(t_last) || t_last < 0 || t_last / dt > 1e7) {
        snprintf(err, errlen, "run %s: cannot render %.3g s at this frame rate", name, t_last);
        return -1;
    }
    tk->n_clock = (size_t)floor(t_last / dt + 1e-6) + 1;
    tk->frame_sample = malloc(tk->n_clock * sizeof *tk->frame_sample);
    tk->cam_u = malloc(tk->n_clock * sizeof *tk->cam_u);
    if (!tk->frame_sample || !tk->cam_u) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    size_t j = 0;
    for (size_t k = 0; k < tk->n_clock; k++) {
        double target = k * dt + 1e-6 * dt;
        while (j + 1 < tr->n_samples && s[j + 1].t <= target)
            j++;
        tk->frame_sample[k] = j;
    }
    smooth_camera(tk, s, dt, sigma);
    tk->l_max = in->params->model.leg_length;
    for (size_t i = 0; i < tr->n_samples; i++) {
        if (s[i].l1 > tk->l_max) tk->l_max = s[i].l1;
        if (s[i].l2 > tk->l_max) tk->l_max = s[i].l2;
    }
    if (!(tk->l_max > 0))
        tk->l_max = 1;
    return 0;
}

int kick_scene_init(struct kick_scene *sc, const char *title,
                    const struct kick_render_run_input *runs, size_t n, char *err, size_t errlen)
{
    memset(sc, 0, sizeof *sc);
    sc->th = kick_render_theme();
    sc->title = title ? title : "";
    if (n == 0 || !runs || !runs[0].params) {
        snprintf(err, errlen, "no run to render");
        return -1;
    }
    const struct kick_render *r = &runs[0].params->render;
    if (r->width < 16 || r->height < 16 || r->width > 8192 || r->height > 8192) {
        snprintf(err, errlen, "picture size %dx%d is outside 16..8192", r->width, r->height);
        return -1;
    }
    if (!(r->fps > 0) || !(r->slowdown > 0) || !isfinite(r->fps * r->slowdown)) {
        snprintf(err, errlen, "fps (%g) and slowdown (%g) must be positive", r->fps, r->slowdown);
        return -1;
    }
    sc->w = r->width;
    sc->h = r->height;
    sc->fps = r->fps;
    sc->dt = 1.0 / (r->fps * r->slowdown);
    sc->tracks = calloc(n, sizeof *sc->tracks);
    if (!sc->tracks) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    sc->n = n;
    size_t longest = 0;
    double pmin = INFINITY, pmax = -INFINITY, dmin = INFINITY, dmax = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        if (build_track(&sc->tracks[i], &runs[i], sc->dt, sc->th->walker.camera_time, err, errlen)) {
            kick_scene_free(sc);
            return -1;
        }
        const struct kick_track *tk = &sc->tracks[i];
        const struct kick_trajectory *tr = tk->in.tr;
        if (tk->n_clock > longest)
            longest = tk->n_clock;
        double t_last = tr->samples[tr->n_samples - 1].t;
        if (t_last > sc->t_max)
            sc->t_max = t_last;
        if (tk->l_max > sc->l_max)
            sc->l_max = tk->l_max;
        const struct kick_model *m = &tk->in.params->model;
        sc->mass_max = fmax(sc->mass_max, fmax(m->hip_mass, m->foot_mass));
        for (size_t j = 0; j < tr->n_samples; j++) {
            const struct kick_sample *s = &tr->samples[j];
            const double p[2] = {s->phi1, s->phi2}, d[2] = {s->dphi1, s->dphi2};
            for (int k = 0; k < 2; k++) {
                if (isfinite(p[k])) { pmin = fmin(pmin, p[k]); pmax = fmax(pmax, p[k]); }
                if (isfinite(d[k])) { dmin = fmin(dmin, d[k]); dmax = fmax(dmax, d[k]); }
            }
        }
    }
    if (!(sc->mass_max > 0))
        sc->mass_max = 1;
    kick_axis_nice(&sc->phi, pmin, pmax, 0.06, 6);
    kick_axis_nice(&sc->dphi, dmin, dmax, 0.06, 6);
    kick_axis_nice(&sc->angle, pmin, pmax, 0.08, 5);
    /* Time from 0 to the end, ticks 1-2-5. */
    kick_axis_nice(&sc->time, 0, sc->t_max > 0 ? sc->t_max : sc->dt, 0, 8);
    sc->time.lo = 0;
    sc->time.hi = sc->t_max > 0 ? sc->t_max : sc->dt;
    size_t hold = (size_t)lround(sc->th->anim.hold * sc->fps);
    sc->n_frames = longest + hold;
    return 0;
}

void kick_scene_free(struct kick_scene *sc)
{
    for (size_t i = 0; i < sc->n && sc->tracks; i++) {
        free(sc->tracks[i].frame_sample);
        free(sc->tracks[i].cam_u);
    }
    free(sc->tracks);
    for (int i = 0; i < 4; i++) {
        if (sc->base[i].layer)
            kick_gl_layer_free(sc->base[i].layer);
        free(sc->base[i].curves);
    }
    kick_canvas_free(&sc->canvas);
    memset(sc, 0, sizeof *sc);
}

size_t kick_scene_sample(const struct kick_scene *sc, size_t run, size_t frame)
{
    const struct kick_track *tk = &sc->tracks[run];
    if (frame < tk->n_clock)
        return tk->frame_sample[frame];
    return tk->in.tr->n_samples - 1;
}

int kick_scene_ended(const struct kick_scene *sc, size_t run, size_t frame)
{
    return frame >= sc->tracks[run].n_clock;
}

double kick_scene_scale(const struct kick_scene *sc) { return kick_theme_scale(sc->w, sc->h); }

/* ------------------------------------------------------------------ */
/* Layout                                                              */

static struct kick_rect rect(double x, double y, double w, double h)
{
    struct kick_rect r = {x, y, w > 1 ? w : 1, h > 1 ? h : 1};
    return r;
}

/* Sizes every layout shares: the margin, the title bar's and a header's height. */
struct page {
    double s, W, H, m, gap, title_h, head_h;
};

static struct page page_of(const struct kick_scene *sc)
{
    const struct kick_theme *th = sc->th;
    struct page g;
    g.s = kick_scene_scale(sc);
    g.W = sc->w;
    g.H = sc->h;
    g.m = 28 * g.s;
    g.gap = g.m;
    g.title_h = kick_text_line_height(KICK_FACE_BOLD, th->font.title * g.s) + 0.7 * g.m;
    g.head_h = kick_text_line_height(KICK_FACE_BOLD, th->font.heading * g.s) + 0.5 * g.m;
    return g;
}

/* A header line over one panel: the walker's reaches the picture's edges. */
static struct kick_rect single_panel(const struct kick_scene *sc, struct kick_layout *L, int edge)
{
    struct page g = page_of(sc);
    L->header = rect(g.m, g.m * 0.6, g.W - 2 * g.m, g.head_h);
    double y = L->header.y + g.head_h + 0.3 * g.m;
    if (edge)
        return rect(0, y, g.W, g.H - y);
    return rect(g.m, y, g.W - 2 * g.m, g.H - y - g.m);
}

static void layout_walker(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    L->walker = single_panel(sc, L, 1);
}

static void layout_phase(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    L->phase = single_panel(sc, L, 0);
}

static void layout_angles(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    L->angles = single_panel(sc, L, 0);
}

/* The title bar, then each run's walker over its two plots (several runs:
 * one column each). */
static void layout_slide(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    struct page g = page_of(sc);
    double s = g.s, W = g.W, H = g.H, m = g.m, gap = g.gap;
    L->title = rect(m, m * 0.5, W - 2 * m, g.title_h);
    double y = L->title.y + g.title_h + 0.4 * m;
    double avail = H - y - m * 0.6;
    if (sc->n <= 1) {
        double wh = avail * 0.48;
        L->walker = rect(m, y, W - 2 * m, wh);
        double py = y + wh + gap, ph = H - py - m * 0.6, pw = (W - 2 * m - gap) * 0.5;
        L->phase = rect(m, py, pw, ph);
        L->angles = rect(m + pw + gap, py, pw, ph);
        return;
    }
    /* One column per run (its name leads the walker's readout). */
    double cw = (W - 2 * m - gap * (sc->n - 1)) / sc->n;
    double cx = m + run * (cw + gap);
    if (cw >= 880 * s) {
        double wh = avail * 0.42, pw = (cw - gap) * 0.5;
        L->walker = rect(cx, y, cw, wh);
        double py = y + wh + gap, ph = H - py - m * 0.6;
        L->phase = rect(cx, py, pw, ph);
        L->angles = rect(cx + pw + gap, py, pw, ph);
    } else {
        double wh = avail * 0.36, ph = (avail - wh - 2 * gap) * 0.5;
        L->walker = rect(cx, y, cw, wh);
        L->phase = rect(cx, y + wh + gap, cw, ph);
        L->angles = rect(cx, y + wh + ph + 2 * gap, cw, ph);
    }
}

/* The title bar, the summary line, the chronophotograph over the plots. */
static void layout_poster(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    struct page g = page_of(sc);
    double W = g.W, H = g.H, m = g.m, gap = g.gap;
    L->title = rect(m, m * 0.5, W - 2 * m, g.title_h);
    double y = L->title.y + g.title_h;
    L->header = rect(m, y, W - 2 * m, g.head_h * 0.8);
    y += g.head_h * 0.8 + 0.3 * m;
    double avail = H - y - m * 0.6;
    double ch = avail * 0.46;
    L->walker = rect(m, y, W - 2 * m, ch);
    double py = y + ch + gap, ph = H - py - m * 0.6, pw = (W - 2 * m - gap) * 0.5;
    L->phase = rect(m, py, pw, ph);
    L->angles = rect(m + pw + gap, py, pw, ph);
}

void kick_scene_layout(const struct kick_scene *sc, enum kick_view v, size_t run,
                       struct kick_layout *L)
{
    memset(L, 0, sizeof *L);
    kick_picture_kind(v)->layout(sc, run, L);
}

/* ------------------------------------------------------------------ */
/* Views                                                               */

/* Index of the first sample with t >= T. */
static size_t first_at(const struct kick_sample *s, size_t n, double t)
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

/* Index of the last sample with t <= T (0 if none). */
static size_t last_at(const struct kick_sample *s, size_t n, double t)
{
    size_t i = first_at(s, n, t + 1e-12);
    while (i < n && s[i].t <= t + 1e-12)
        i++;
    return i > 0 ? i - 1 : 0;
}

/* A walker panel from the top: the readout line, the walker, the floor,
 * then in the ground the metre labels and the legend line. */
static void walker_bands(const struct kick_scene *sc, double *top_h, double *ground_h)
{
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc), pad = 18 * s;
    double tick_fs = th->font.tick * s * 0.9, major = th->line.tick_length * s * 1.8;
    *top_h = pad + kick_text_line_height(KICK_FACE_REGULAR, th->font.readout * s) + pad;
    *ground_h = th->line.floor * s * 0.5 + major + 0.4 * tick_fs +
                kick_text_line_height(KICK_FACE_REGULAR, tick_fs) + 0.5 * pad +
                kick_text_line_height(KICK_FACE_REGULAR, fmax(th->font.legend, th->font.note) * s) + 0.6 * pad;
}

void kick_scene_walker_view(const struct kick_scene *sc, enum kick_view v, size_t run,
                            size_t frame, struct kick_walker_view *wv)
{
    struct kick_layout L;
    kick_scene_layout(sc, v, run, &L);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    memset(wv, 0, sizeof *wv);
    wv->r = L.walker;
    wv->slope = tk->in.params->model.slope;
    const struct kick_rect *r = &wv->r;
    if (kick_picture_kind(v)->still) {
        /* Fit the whole path: floor, feet and the walker's height. */
        double umin = 0, umax = 0;
        for (size_t i = 0; i < tr->n_samples; i++) {
            const struct kick_sample *s = &tr->samples[i];
            const double u[3] = {-s->hip_x, -s->foot_x, -s->stance_x};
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
    walker_bands(sc, &top_h, &ground_h);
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
    double lim = 0.32 * r->w / wv->scale, hu = -s->hip_x;
    if (isfinite(hu)) {
        if (cam < hu - lim) cam = hu - lim;
        if (cam > hu + lim) cam = hu + lim;
    }
    wv->cam_u = cam;
}

/* The plots' legend; in pictures that put it in the title bar (the
 * slide), none over the plots (V < 0: the whole legend, for that bar). */
static const struct kick_legend_item *plot_legend(const struct kick_theme *th, int v, size_t *n)
{
    static struct kick_legend_item it[3];
    it[0] = (struct kick_legend_item){"\u03c6\u2081 stance leg", th->color.stance, 0};
    it[1] = (struct kick_legend_item){"\u03c6\u2082 swing leg", th->color.swing, 0};
    it[2] = (struct kick_legend_item){"heel strike", th->color.strike, 1};
    *n = v >= 0 && kick_picture_kind((enum kick_view)v)->legend_in_title ? 0 : 3;
    return it;
}

void kick_scene_phase_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                           struct kick_plot *p)
{
    struct kick_layout L;
    kick_scene_layout(sc, v, run, &L);
    size_t n;
    const struct kick_legend_item *leg = plot_legend(sc->th, (int)v, &n);
    kick_plot_layout(p, L.phase, sc->phi, sc->dphi, "\u03c6 (rad)", "\u03c6\u0307 (s\u207b\u00b9)",
                     leg, n, sc->th, kick_scene_scale(sc));
}

void kick_scene_angles_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                            struct kick_plot *p)
{
    struct kick_layout L;
    kick_scene_layout(sc, v, run, &L);
    size_t n;
    const struct kick_legend_item *leg = plot_legend(sc->th, (int)v, &n);
    kick_plot_layout(p, L.angles, sc->time, sc->angle, "t (s)", "\u03c6 (rad)", leg, n, sc->th,
                     kick_scene_scale(sc));
}

void kick_scene_pose_style(const struct kick_scene *sc, struct kick_pose_style *ps)
{
    memset(ps, 0, sizeof *ps);
    ps->mass_max = sc->mass_max;
    ps->l_ref = sc->l_max;
    ps->faint = 0;
    ps->mark_actuated = 1;
}

/* Numbers with a real minus sign. */
static void fmt(char *buf, size_t n, double v, int dec)
{
    if (fabs(v) < 0.5 * pow(10, -dec))
        v = 0;
    snprintf(buf, n, "%s%.*f", v < 0 ? "\u2212" : "", dec, fabs(v));
}

/* A mass for people: 0.1, 2.5, 1×10⁻⁷ (not 1e-07). */
static void fmt_mass(char *buf, size_t n, double v)
{
    if (v == 0 || (fabs(v) >= 1e-3 && fabs(v) < 1e5)) {
        snprintf(buf, n, "%g", v);
        return;
    }
    int e = (int)floor(log10(fabs(v)));
    double m = v / pow(10, e);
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
        snprintf(buf, n, "10%s", ex);
    else
        snprintf(buf, n, "%.3g\u00d710%s", m, ex);
}

static int actuated(const struct kick_params *p)
{
    return p->actuation.profile != KICK_PROFILE_NONE && p->actuation.amplitude != 0;
}

/* Text that must fit in MAXW: shrinks a pixel size at a time down to 60 %,
 * then cuts with an ellipsis. */
/* The run's reason, first letter up (the simulator writes whole sentences). */
static void reason_text(const struct kick_trajectory *tr, char *buf, size_t n)
{
    snprintf(buf, n, "%s", tr->reason[0] ? tr->reason : "The run ended.");
    if (buf[0] >= 'a' && buf[0] <= 'z')
        buf[0] = (char)(buf[0] - 'a' + 'A');
}

/* Splits S into at most two lines that fit MAXW at PX (the second one may
 * still be too long: fit_text shortens it). */
static int wrap2(enum kick_face f, double px, const char *s, double maxw, char out[2][300])
{
    snprintf(out[0], 300, "%s", s);
    out[1][0] = 0;
    if (kick_text_width(f, px, s) <= maxw)
        return 1;
    size_t best = 0;
    for (size_t i = 1; i < 299 && s[i]; i++) {
        if (s[i] != ' ')
            continue;
        char head[300];
        memcpy(head, s, i);
        head[i] = 0;
        if (kick_text_width(f, px, head) > maxw)
            break;
        best = i;
    }
    if (!best)
        return 1;
    memcpy(out[0], s, best);
    out[0][best] = 0;
    snprintf(out[1], 300, "%s", s + best + 1);
    return 2;
}

/* The end-of-run note: a box at the bottom of a walker panel, over the
 * ground, with the reason on one or two lines. */
static void draw_note(struct kick_canvas *c, const struct kick_scene *sc, int bad, const char *text,
                      double x, double bottom, double w)
{
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc), fs = th->font.note * s, pad = 0.45 * fs;
    double top_h, ground_h;
    walker_bands(sc, &top_h, &ground_h);
    char lines[2][300];
    int n = 1;
    double lh = 0;
    /* The largest size (down to 60 %) at which two lines hold the text and
     * the box fits in the ground band. */
    for (;;) {
        n = wrap2(KICK_FACE_BOLD, fs, text, w - 2 * pad, lines);
        lh = kick_text_line_height(KICK_FACE_BOLD, fs);
        int fits = n * lh + 1.2 * pad <= ground_h - 4 * s &&
                   (n == 1 || kick_text_width(KICK_FACE_BOLD, fs, lines[1]) <= w - 2 * pad);
        if (fits || fs <= th->font.note * s * 0.6)
            break;
        fs *= 0.93;
        pad = 0.45 * fs;
    }
    double bh = n * lh + 1.2 * pad, by = bottom - bh - 4 * s;
    struct kick_color bg = bad ? th->color.note_bg : th->color.background;
    struct kick_color edge = bad ? th->color.fall : th->color.rule;
    struct kick_color col = bad ? th->color.fall : th->color.text;
    kick_canvas_rect(c, x, by, w, bh, 6 * s, bg);
    kick_canvas_rect_outline(c, x, by, w, bh, 6 * s, 2 * s, edge);
    for (int i = 0; i < n; i++)
        kick_text_fit(c, KICK_FACE_BOLD, fs, x + pad, by + 0.6 * pad + i * lh, KICK_LEFT, KICK_TOP, col,
                 lines[i], w - 2 * pad);
}

/* A walker panel in two parts: what stays (the ground, the legend) for
 * the kept layer, and the rest for each frame. */
static void draw_walker_panel(struct kick_canvas *c, const struct kick_scene *sc,
                              enum kick_view v, size_t run, size_t frame, int with_name,
                              enum kick_pass pass)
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
        /* The legend, on the ground's bottom line (the end-of-run note
         * covers it when the run is over). */
        char hip[64], foot[64], mh[40], mf[40];
        fmt_mass(mh, sizeof mh, tk->in.params->model.hip_mass);
        fmt_mass(mf, sizeof mf, tk->in.params->model.foot_mass);
        snprintf(hip, sizeof hip, "hip %s kg", mh);
        snprintf(foot, sizeof foot, "each foot %s kg", mf);
        struct kick_color glow = th->color.actuated;
        glow.a = (uint8_t)(glow.a * 0.6);
        struct kick_legend_item items[5];
        size_t n = 0;
        if (!kind->legend_in_title) {
            items[n++] = (struct kick_legend_item){"stance leg", th->color.stance, 0};
            items[n++] = (struct kick_legend_item){"swing leg", th->color.swing, 0};
        }
        items[n++] = (struct kick_legend_item){hip, th->color.hip, 2};
        items[n++] = (struct kick_legend_item){foot, th->color.stance, 2};
        if (actuated(tk->in.params))
            items[n++] = (struct kick_legend_item){"leg extending", glow, 3};
        while (n > 1 && kick_legend_width(items, n, th, s) > r->x + r->w - lx - inset)
            n--;
        double lw = kick_legend_width(items, n, th, s);
        kick_legend_draw(c, items, n, th, s, lx + lw, y_bottom);
        return;
    }
    kick_walker_floor(c, &wv, th, s, tr, smp->t, 1);
    /* The trail covers the theme's time or the last two steps, whichever is longer. */
    double trail = th->walker.trail_time;
    if (tr->n_strikes > 0)
        trail = fmax(trail, 2.0 * tr->strikes[tr->n_strikes - 1].t / tr->n_strikes);
    size_t from = first_at(tr->samples, tr->n_samples, smp->t - trail);
    if (from > idx)
        from = idx;
    kick_walker_trail(c, &wv, th, s, tr->samples, from, idx, 1);
    struct kick_pose_style ps;
    kick_scene_pose_style(sc, &ps);
    kick_walker_pose(c, &wv, th, s, &tk->in.params->model, smp, &ps);

    /* Readout, top left. */
    char t_s[32], e_s[32], line[256];
    fmt(t_s, sizeof t_s, smp->t, 2);
    fmt(e_s, sizeof e_s, smp->energy, 3);
    snprintf(line, sizeof line, "t = %s s    step %d    E = %s J", t_s, smp->step, e_s);
    double x = r->x + inset, y = r->y + pad;
    struct kick_text_box b = {0, 0, 0, 0, 0};
    if (with_name) {
        const char *name = tk->in.name ? tk->in.name : "run";
        kick_text_draw(c, KICK_FACE_BOLD, fs, x, y, KICK_LEFT, KICK_TOP, th->color.text, name, &b);
        x += b.advance + fs;
    }
    kick_text_fit(c, KICK_FACE_REGULAR, fs, x, y, KICK_LEFT, KICK_TOP, th->color.text, line,
             r->x + r->w - x - inset);
    double lw_line = kick_text_width(KICK_FACE_REGULAR, fs, line);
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
        reason_text(tr, why, sizeof why);
        draw_note(c, sc, tr->outcome != KICK_OUTCOME_WALKING, why, r->x + inset * 0.5,
                  r->y + r->h, r->w - inset);
    }
}

static int base_index(enum kick_view v) { return kick_picture_kind(v)->layer; }

/* The curves of one run in a layer: phase φ2, φ1, then angles φ2, φ1. */
static struct kick_curve_state *curves_of(struct kick_scene *sc, enum kick_view v, size_t run)
{
    struct kick_base *b = &sc->base[base_index(v)];
    return b->curves ? b->curves + 4 * run : NULL;
}

static void state_dots(struct kick_canvas *c, const struct kick_plot *p, const struct kick_theme *th,
                       const struct kick_sample *s, const enum kick_curve k[2], double r)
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

static void draw_phase_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                             size_t run, size_t frame, enum kick_pass pass)
{
    const struct kick_theme *th = sc->th;
    struct kick_plot p;
    kick_scene_phase_plot(sc, v, run, &p);
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    double w = th->line.curve * p.s;
    const enum kick_curve k[2] = {KICK_CURVE_PHASE2, KICK_CURVE_PHASE1};
    const struct kick_color col[2] = {th->color.swing, th->color.stance};
    struct kick_curve_state *cs = curves_of(sc, v, run);
    size_t idx = kick_scene_sample(sc, run, frame);
    switch (pass) {
    case KICK_PASS_STATIC:
        kick_plot_frame(c, &p);
        break;
    case KICK_PASS_COMMIT:
        for (int i = 0; i < 2; i++)
            kick_curve_advance(c, &p, k[i], tr->samples, tr->n_samples, &cs[i], idx, w, col[i], th->color.strike);
        break;
    case KICK_PASS_DYNAMIC:
        for (int i = 0; i < 2; i++)
            kick_curve_tail(c, &p, &cs[i], w, col[i]);
        state_dots(c, &p, th, &tr->samples[idx], k, 7.5 * p.s);
        break;
    case KICK_PASS_FULL:
        kick_plot_frame(c, &p);
        for (int i = 0; i < 2; i++)
            kick_plot_curve(c, &p, k[i], tr->samples, tr->n_samples, 0, tr->n_samples - 1, w, col[i],
                            th->color.strike);
        break;
    }
}

static void draw_angles_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                              size_t run, size_t frame, enum kick_pass pass)
{
    const struct kick_theme *th = sc->th;
    struct kick_plot p;
    kick_scene_angles_plot(sc, v, run, &p);
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    size_t last = tr->n_samples - 1;
    double w = th->line.curve * p.s, px, py, px1, py1;
    const enum kick_curve k[2] = {KICK_CURVE_ANGLE2, KICK_CURVE_ANGLE1};
    const struct kick_color col[2] = {th->color.swing, th->color.stance};
    struct kick_curve_state *cs = curves_of(sc, v, run);
    if (cs)
        cs += 2; /* after the phase portrait's two */
    size_t idx = kick_scene_sample(sc, run, frame);
    if (pass == KICK_PASS_STATIC || pass == KICK_PASS_FULL) {
        kick_plot_frame(c, &p);
        /* Heel strikes: light dashed verticals. */
        struct kick_color sc_col = kick_color_mix(th->color.strike, th->color.background, 0.35);
        kick_canvas_clip(c, p.area.x, p.area.y, p.area.w, p.area.h);
        for (size_t i = 0; i < tr->n_strikes; i++) {
            kick_plot_project(&p, tr->strikes[i].t, p.y.lo, &px, &py);
            kick_plot_project(&p, tr->strikes[i].t, p.y.hi, &px1, &py1);
            kick_canvas_dashed(c, px, py, px1, py1, th->line.strike * p.s, th->line.dash * p.s,
                               th->line.gap * p.s, sc_col);
        }
        kick_canvas_unclip(c);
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
        break;
    }
    case KICK_PASS_COMMIT:
        for (int i = 0; i < 2; i++)
            kick_curve_advance(c, &p, k[i], tr->samples, tr->n_samples, &cs[i], idx, w, col[i], th->color.strike);
        break;
    case KICK_PASS_DYNAMIC: {
        for (int i = 0; i < 2; i++)
            kick_curve_tail(c, &p, &cs[i], w, col[i]);
        const struct kick_sample *s = &tr->samples[idx];
        kick_plot_project(&p, s->t, p.y.lo, &px, &py);
        kick_plot_project(&p, s->t, p.y.hi, &px1, &py1);
        kick_canvas_line(c, px, py, px1, py1, th->line.cursor * p.s, KICK_CAP_BUTT,
                         th->color.cursor);
        state_dots(c, &p, th, s, k, 6.5 * p.s);
        break;
    }
    case KICK_PASS_FULL:
        for (int i = 0; i < 2; i++)
            kick_plot_curve(c, &p, k[i], tr->samples, tr->n_samples, 0, last, w, col[i], th->color.strike);
        break;
    }
}

static const char *run_name(const struct kick_scene *sc, size_t run)
{
    return sc->tracks[run].in.name ? sc->tracks[run].in.name : "run";
}

static void draw_header(struct kick_canvas *c, const struct kick_scene *sc, const struct kick_rect *h,
                        const char *left, const char *right)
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

/* Title bar: the lesson's title, then on the right either a note (RIGHT)
 * or, on slides, the legend of every panel. */
static void draw_title(struct kick_canvas *c, const struct kick_scene *sc, const struct kick_rect *t,
                       const char *right, int legend)
{
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc), fs = th->font.title * s;
    double ym = t->y + t->h * 0.5;
    size_t nl = 0;
    const struct kick_legend_item *items = plot_legend(th, -1, &nl);
    double rw = 0;
    if (legend)
        rw = kick_legend_width(items, nl, th, s);
    else if (right && *right)
        rw = kick_text_width(KICK_FACE_REGULAR, th->font.heading * s, right);
    double maxw = t->w - (rw > 0 ? rw + 1.5 * fs : 0);
    kick_text_fit(c, KICK_FACE_BOLD, fs, t->x, ym, KICK_LEFT, KICK_MIDDLE, th->color.title,
             sc->title[0] ? sc->title : "kick", maxw);
    if (legend)
        kick_legend_draw(c, items, nl, th, s, t->x + t->w, ym);
    else if (rw > 0)
        kick_text_draw(c, KICK_FACE_REGULAR, th->font.heading * s, t->x + t->w, ym, KICK_RIGHT,
                       KICK_MIDDLE, th->color.muted, right, NULL);
    if (th->line.rule > 0)
        kick_canvas_line(c, t->x, t->y + t->h, t->x + t->w, t->y + t->h, th->line.rule * s,
                         KICK_CAP_BUTT, th->color.rule);
}

static void draw_poster_chrono(struct kick_canvas *c, const struct kick_scene *sc, size_t run)
{
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    struct kick_walker_view wv;
    kick_scene_walker_view(sc, KICK_VIEW_POSTER, run, 0, &wv);
    size_t last = tr->n_samples - 1;
    double t_end = tr->samples[last].t;
    kick_walker_ground(c, &wv, th);
    kick_walker_floor(c, &wv, th, s, tr, INFINITY, 1);
    kick_walker_trail(c, &wv, th, s, tr->samples, 0, last, 0);
    /* Poses at equal time intervals, about one every 0.3 leg lengths of
     * progress, earlier ones fainter. */
    double dist_px = fabs(-tr->samples[last].hip_x + tr->samples[0].hip_x) * wv.scale;
    double spacing = fmax(0.3 * sc->l_max * wv.scale, 36 * s);
    int n = (int)lround(dist_px / spacing) + 1;
    if (n < 4) n = 4;
    if (n > 40) n = 40;
    double interval = t_end / (n - 1);
    /* A round interval reads better: 1-2-5 steps of the frame time. */
    if (interval > 0) {
        double e = pow(10, floor(log10(interval))), f = interval / e;
        interval = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * e;
        n = (int)floor(t_end / interval + 1e-9) + 1;
        if (n > 60) n = 60;
    }
    struct kick_pose_style ps;
    kick_scene_pose_style(sc, &ps);
    ps.mark_actuated = 0;
    for (int i = 0; i < n; i++) {
        double t = i * interval;
        size_t j = last_at(tr->samples, tr->n_samples, t);
        ps.faint = n > 1 ? 0.82 * (1.0 - (double)i / (n - 1)) : 0;
        kick_walker_pose(c, &wv, th, s, &tk->in.params->model, &tr->samples[j], &ps);
    }
    if (t_end > (n - 1) * interval + 1e-9) {
        ps.faint = 0;
        kick_walker_pose(c, &wv, th, s, &tk->in.params->model, &tr->samples[last], &ps);
    }
    char iv[32], caption[160];
    fmt(iv, sizeof iv, interval, interval < 0.1 ? 3 : 2);
    snprintf(caption, sizeof caption, "a pose every %s s, earlier ones fainter; footprints mark heel strikes", iv);
    kick_text_draw(c, KICK_FACE_REGULAR, th->font.legend * s, wv.r.x + 10 * s,
                   wv.r.y + wv.r.h - 10 * s, KICK_LEFT, KICK_BOTTOM, th->color.muted, caption, NULL);
}

static void poster_summary(const struct kick_scene *sc, size_t run, char *buf, size_t n)
{
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    double t_end = tr->samples[tr->n_samples - 1].t;
    char d[32], v[32], te[32];
    fmt(d, sizeof d, tr->distance, 2);
    fmt(te, sizeof te, t_end, 2);
    fmt(v, sizeof v, t_end > 0 ? tr->distance / t_end : 0, 2);
    char why[300];
    reason_text(tr, why, sizeof why);
    snprintf(buf, n, "%s  \u00b7  %zu heel strike%s, %s m in %s s (%s m/s)", why, tr->n_strikes,
             tr->n_strikes == 1 ? "" : "s", d, te, v);
}

/* Each picture kind in pass PASS (walker pictures and posters have a single
 * pass, drawn as KICK_PASS_DYNAMIC and KICK_PASS_FULL). */
static void draw_walker(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                        enum kick_pass pass)
{
    struct kick_layout L;
    kick_scene_layout(sc, KICK_VIEW_WALKER, run, &L);
    if (pass == KICK_PASS_STATIC)
        draw_header(c, sc, &L.header, run_name(sc, run), sc->title);
    if (pass != KICK_PASS_COMMIT)
        draw_walker_panel(c, sc, KICK_VIEW_WALKER, run, frame, 0, pass);
}

static void draw_phase(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                       enum kick_pass pass)
{
    if (pass == KICK_PASS_STATIC) {
        struct kick_layout L;
        kick_scene_layout(sc, KICK_VIEW_PHASE, run, &L);
        char head[300];
        snprintf(head, sizeof head, "Phase portrait \u00b7 %s", run_name(sc, run));
        draw_header(c, sc, &L.header, head, sc->title);
    }
    draw_phase_panel(c, sc, KICK_VIEW_PHASE, run, frame, pass);
}

static void draw_angles(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                        enum kick_pass pass)
{
    if (pass == KICK_PASS_STATIC) {
        struct kick_layout L;
        kick_scene_layout(sc, KICK_VIEW_ANGLES, run, &L);
        char head[300];
        snprintf(head, sizeof head, "Leg angles \u00b7 %s", run_name(sc, run));
        draw_header(c, sc, &L.header, head, sc->title);
    }
    draw_angles_panel(c, sc, KICK_VIEW_ANGLES, run, frame, pass);
}

static void draw_slide(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                       enum kick_pass pass)
{
    if (pass == KICK_PASS_STATIC) {
        struct kick_layout L;
        kick_scene_layout(sc, KICK_VIEW_SLIDE, run, &L);
        draw_title(c, sc, &L.title, NULL, 1);
    }
    for (size_t i = 0; i < sc->n; i++) {
        if (pass != KICK_PASS_COMMIT)
            draw_walker_panel(c, sc, KICK_VIEW_SLIDE, i, frame, 1, pass);
        draw_phase_panel(c, sc, KICK_VIEW_SLIDE, i, frame, pass);
        draw_angles_panel(c, sc, KICK_VIEW_SLIDE, i, frame, pass);
    }
}

static void draw_poster(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                        enum kick_pass pass)
{
    (void)frame;
    (void)pass;
    struct kick_layout L;
    kick_scene_layout(sc, KICK_VIEW_POSTER, run, &L);
    draw_title(c, sc, &L.title, run_name(sc, run), 0);
    char sum[600];
    poster_summary(sc, run, sum, sizeof sum);
    double s = kick_scene_scale(sc);
    kick_text_fit(c, KICK_FACE_REGULAR, sc->th->font.label * s, L.header.x,
                  L.header.y + L.header.h * 0.5, KICK_LEFT, KICK_MIDDLE,
                  sc->tracks[run].in.tr->outcome == KICK_OUTCOME_WALKING ? sc->th->color.text
                                                                         : sc->th->color.fall,
                  sum, L.header.w);
    draw_poster_chrono(c, sc, run);
    draw_phase_panel(c, sc, KICK_VIEW_POSTER, run, 0, KICK_PASS_FULL);
    draw_angles_panel(c, sc, KICK_VIEW_POSTER, run, 0, KICK_PASS_FULL);
}

/* ------------------------------------------------------------------ */
/* The picture kinds                                                   */

/* In enum kick_view order; the bits are the lesson's (lesson/params.h) and
 * the names its words for them (lesson/keys.c's render.pictures, checked
 * against this table by tests/render/test_render.c). */
static const struct kick_picture_kind kinds[KICK_VIEW_COUNT] = {
    [KICK_VIEW_WALKER] = {.view = KICK_VIEW_WALKER, .name = "walker", .bit = KICK_PIC_WALKER,
                          .folder = "walker", .layer = 3, .walker_inset = 28,
                          .layout = layout_walker, .draw = draw_walker},
    [KICK_VIEW_PHASE] = {.view = KICK_VIEW_PHASE, .name = "phase", .bit = KICK_PIC_PHASE,
                         .folder = "phase", .layer = 0, .layout = layout_phase,
                         .draw = draw_phase},
    [KICK_VIEW_ANGLES] = {.view = KICK_VIEW_ANGLES, .name = "angles", .bit = KICK_PIC_ANGLES,
                          .folder = "angles", .layer = 1, .layout = layout_angles,
                          .draw = draw_angles},
    [KICK_VIEW_SLIDE] = {.view = KICK_VIEW_SLIDE, .name = "slide", .bit = KICK_PIC_SLIDE,
                         .folder = "slide", .layer = 2, .all_runs = 1, .legend_in_title = 1,
                         .layout = layout_slide, .draw = draw_slide},
    [KICK_VIEW_POSTER] = {.view = KICK_VIEW_POSTER, .name = "poster", .bit = KICK_PIC_POSTER,
                          .folder = NULL, .layer = -1, .still = 1, .layout = layout_poster,
                          .draw = draw_poster},
};

const struct kick_picture_kind *kick_picture_kind(enum kick_view v)
{
    return &kinds[(unsigned)v < KICK_VIEW_COUNT ? v : KICK_VIEW_WALKER];
}

/* Brings the layer of view V up to FRAME: rebuilt from the start when it
 * is ahead (frames asked out of order), else extended frame by frame. */
static int update_base(struct kick_scene *sc, enum kick_view v, size_t frame, char *err,
                       size_t errlen)
{
    struct kick_canvas *c = &sc->canvas;
    struct kick_base *b = &sc->base[base_index(v)];
    if (!b->layer) {
        b->curves = calloc(sc->n * 4, sizeof *b->curves);
        if (!b->curves) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        b->layer = kick_gl_layer_new(sc->w, sc->h, err, errlen);
        if (b->layer < 0) {
            b->layer = 0;
            return -1;
        }
        b->committed = 0;
        b->valid = 0;
    }
    int rebuild = !b->valid || b->committed > frame + 1;
    if (kick_canvas_begin_layer(c, b->layer, sc->w, sc->h, rebuild, sc->th->color.background)) {
        snprintf(err, errlen, "%s", c->err);
        return -1;
    }
    if (rebuild) {
        for (size_t i = 0; i < sc->n * 4; i++)
            kick_curve_begin(&b->curves[i], 0);
        kick_picture_kind(v)->draw(c, sc, 0, 0, KICK_PASS_STATIC);
        b->committed = 0;
        b->valid = 1;
    }
    /* One commit per frame, in order: the layer is the same however the
     * frames were asked for. */
    for (size_t f = b->committed; f <= frame; f++)
        kick_picture_kind(v)->draw(c, sc, 0, f, KICK_PASS_COMMIT);
    b->committed = frame + 1;
    kick_canvas_flush(c);
    return 0;
}

int kick_scene_render(struct kick_scene *sc, enum kick_view v, size_t run, size_t frame,
                      uint8_t *rgba, char *err, size_t errlen)
{
    if (run >= sc->n) {
        snprintf(err, errlen, "no run %zu in this scene", run);
        return -1;
    }
    struct kick_canvas *c = &sc->canvas;
    const struct kick_picture_kind *kind = kick_picture_kind(v);
    if (kind->layer < 0) {
        if (kick_canvas_begin(c, sc->w, sc->h, sc->th->color.background)) {
            snprintf(err, errlen, "%s", c->err);
            return -1;
        }
        kick_picture_kind(v)->draw(c, sc, run, frame, KICK_PASS_FULL);
    } else {
        if (!kind->all_runs && run != 0) {
            snprintf(err, errlen, "walker, phase and angle pictures show the scene's first run");
            return -1;
        }
        if (update_base(sc, v, frame, err, errlen))
            return -1;
        struct kick_base *b = &sc->base[base_index(v)];
        if (kick_canvas_begin_from_layer(c, b->layer, sc->w, sc->h)) {
            snprintf(err, errlen, "%s", c->err);
            return -1;
        }
        kick_picture_kind(v)->draw(c, sc, 0, frame, KICK_PASS_DYNAMIC);
    }
    kick_canvas_end(c, rgba);
    return 0;
}
