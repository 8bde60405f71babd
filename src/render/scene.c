/* scene.c - layout and drawing of every view (see scene.h). */
#include "render/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/paths.h"
#include "lesson/lesson.h"
#include "render/gl.h"
#include "render/text.h"

/* ------------------------------------------------------------------ */
/* Building the scene                                                  */

static double readout_size(const struct kick_scene *sc, enum kick_view v, int with_name);
static void widest_readout(const struct kick_scene *sc, size_t run, char *buf, size_t n);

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

/* Widens the ranges by one sample's angles, rates and leg lengths. */
static void track_ranges(const struct kick_sample *s, double *pmin, double *pmax, double *dmin,
                         double *dmax, double *lmin, double *lmax)
{
    const double p[2] = {s->phi1, s->phi2}, d[2] = {s->dphi1, s->dphi2}, l[2] = {s->l1, s->l2};
    for (int k = 0; k < 2; k++) {
        if (isfinite(p[k])) { *pmin = fmin(*pmin, p[k]); *pmax = fmax(*pmax, p[k]); }
        if (isfinite(d[k])) { *dmin = fmin(*dmin, d[k]); *dmax = fmax(*dmax, d[k]); }
        if (isfinite(l[k])) { *lmin = fmin(*lmin, l[k]); *lmax = fmax(*lmax, l[k]); }
    }
}

/* A track's plot axes from its ranges; time from 0 to T_LAST (s), ticks
 * 1-2-5 in the units of its labels. */
static void set_axes(struct kick_track *tk, double pmin, double pmax, double dmin, double dmax,
                     double lmin, double lmax, double t_last, double dt)
{
    kick_axis_nice(&tk->phi, pmin, pmax, 0.06, 6);
    kick_axis_nice_in(&tk->dphi, dmin, dmax, 0.06, 6, tk->r_unit);
    kick_axis_nice(&tk->angle, pmin, pmax, 0.08, 5);
    kick_axis_nice_in(&tk->length, lmin, lmax, 0.12, 3, tk->l_unit);
    double T = t_last > 0 ? t_last : dt;
    kick_axis_nice_in(&tk->time, 0, T, 0, 8, tk->t_unit);
    tk->time.lo = 0;
    tk->time.hi = T;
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
    /* Labels in SI or scaled units. */
    const struct kick_model *m = &in->params->model;
    tk->scaled = kick_params_scaled_units(in->params);
    tk->t_unit = kick_params_unit_size(in->params, KICK_DIM_TIME);
    tk->e_unit = kick_params_unit_size(in->params, KICK_DIM_ENERGY);
    tk->r_unit = kick_params_unit_size(in->params, KICK_DIM_RATE);
    tk->l_unit = kick_params_unit_size(in->params, KICK_DIM_LENGTH);
    /* Its own plot ranges (kick_scene_init shares them when asked). */
    double pmin = INFINITY, pmax = -INFINITY, dmin = INFINITY, dmax = -INFINITY;
    double lmin = INFINITY, lmax = -INFINITY;
    double e_max = 0;
    int negative = 0;
    tk->widest_step = 0;
    for (size_t i = 0; i < tr->n_samples; i++) {
        track_ranges(&s[i], &pmin, &pmax, &dmin, &dmax, &lmin, &lmax);
        e_max = fmax(e_max, fabs(s[i].energy));
        negative |= s[i].energy < 0;
        tk->widest_step = s[i].step > tk->widest_step ? s[i].step : tk->widest_step;
    }
    tk->widest_e = negative ? -e_max : e_max;
    tk->widest_t = t_last;
    set_axes(tk, pmin, pmax, dmin, dmax, lmin, lmax, t_last, dt);
    tk->lengths_vary = lmax - lmin > 1e-6 * m->leg_length;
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
    double lmin = INFINITY, lmax = -INFINITY;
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
            track_ranges(&tr->samples[j], &pmin, &pmax, &dmin, &dmax, &lmin, &lmax);
            double q = fabs(tr->samples[j].hip_torque);
            if (isfinite(q))
                sc->torque_max = fmax(sc->torque_max, q);
        }
        for (size_t j = 0; j < tr->n_strikes; j++) {
            const struct kick_strike *st = &tr->strikes[j];
            double J = hypot(st->impulse_normal, st->impulse_tangential);
            if (isfinite(J))
                sc->impulse_max = fmax(sc->impulse_max, J);
            if (isfinite(st->push_impulse))
                sc->impulse_max = fmax(sc->impulse_max, st->push_impulse);
        }
    }
    if (!(sc->mass_max > 0))
        sc->mass_max = 1;
    /* One set of axes over every run: the shared ones, and what a shared
     * slide gives each of its runs. */
    struct kick_track all = sc->tracks[0];
    set_axes(&all, pmin, pmax, dmin, dmax, lmin, lmax, sc->t_max, sc->dt);
    sc->phi = all.phi;
    sc->dphi = all.dphi;
    sc->angle = all.angle;
    sc->time = all.time;
    sc->shared_axes = r->axes == KICK_AXES_SHARED;
    for (size_t i = 0; i < n && sc->shared_axes; i++) {
        struct kick_track *tk = &sc->tracks[i];
        tk->phi = all.phi;
        tk->dphi = all.dphi;
        tk->angle = all.angle;
        tk->time = all.time;
        tk->length = all.length;
        tk->lengths_vary = 0;
        for (size_t j = 0; j < n; j++)
            tk->lengths_vary |= sc->tracks[j].lengths_vary;
    }
    size_t hold = (size_t)lround(sc->th->anim.hold * sc->fps);
    sc->n_frames = longest + hold;
    /* The pictures with walker panels: the walker alone, and the slide with
     * each run's name. */
    sc->readout_fs[KICK_VIEW_WALKER] = readout_size(sc, KICK_VIEW_WALKER, 0);
    sc->readout_fs[KICK_VIEW_SLIDE] = readout_size(sc, KICK_VIEW_SLIDE, 1);
    for (size_t i = 0; i < n; i++) {
        char widest[256];
        widest_readout(sc, i, widest, sizeof widest);
        for (int v = 0; v < KICK_VIEW_COUNT; v++)
            sc->tracks[i].widest_w[v] = sc->readout_fs[v] > 0
                ? kick_text_width(KICK_FACE_REGULAR, sc->readout_fs[v], widest) : 0;
    }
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

/* A still's page: the title bar, the summary line, a band across the page
 * (FRAC of the height left) over two panels side by side. */
static void still_layout(const struct kick_scene *sc, struct kick_layout *L, double frac,
                         struct kick_rect *band, struct kick_rect *left, struct kick_rect *right)
{
    struct page g = page_of(sc);
    double W = g.W, H = g.H, m = g.m, gap = g.gap;
    L->title = rect(m, m * 0.5, W - 2 * m, g.title_h);
    double y = L->title.y + g.title_h;
    L->header = rect(m, y, W - 2 * m, g.head_h * 0.8);
    y += g.head_h * 0.8 + 0.3 * m;
    double avail = H - y - m * 0.6;
    double bh = avail * frac;
    *band = rect(m, y, W - 2 * m, bh);
    double py = y + bh + gap, ph = H - py - m * 0.6, pw = (W - 2 * m - gap) * 0.5;
    *left = rect(m, py, pw, ph);
    *right = rect(m + pw + gap, py, pw, ph);
}

/* The title bar, the summary line, the chronophotograph over the plots. */
static void layout_poster(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    still_layout(sc, L, 0.46, &L->walker, &L->phase, &L->angles);
}

/* The title bar, the summary line, energies against time over the ledger
 * per step (left) and the first strike's energy per mass (right). */
static void layout_energy(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    still_layout(sc, L, 0.5, &L->energy, &L->ledger, &L->masses);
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

/* The physical leg that pushes off at strike K: the trailing leg, the
 * stance leg of the step that the strike ends. */
static int push_leg(const struct kick_trajectory *tr, size_t k)
{
    size_t i = first_at(tr->samples, tr->n_samples, tr->strikes[k].t);
    return i < tr->n_samples ? tr->samples[i].stance_leg : 0;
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
    wv->length_unit = kick_scene_unit(sc, run, KICK_Q_LENGTH);
    wv->length_size = sc->tracks[run].l_unit;
    const struct kick_rect *r = &wv->r;
    if (kick_picture_kind(v)->still || tk->in.params->render.view == KICK_RENDER_FIXED) {
        /* Fit the whole path: floor, feet and the walker's height (the
         * poster, and a camera that stands still). */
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

const char *kick_scene_unit(const struct kick_scene *sc, size_t run, enum kick_quantity q)
{
    const struct kick_params *p = run < sc->n ? sc->tracks[run].in.params : NULL;
    switch (q) {
    case KICK_Q_TIME: return kick_params_unit_name(p, KICK_DIM_TIME);
    case KICK_Q_ENERGY: return kick_params_unit_name(p, KICK_DIM_ENERGY);
    case KICK_Q_RATE: /* the plots' rates per unit of time, the radian left out */
        return run < sc->n && sc->tracks[run].scaled ? "\u221a(g/l)" : "s\u207b\u00b9";
    case KICK_Q_LENGTH: return kick_params_unit_name(p, KICK_DIM_LENGTH);
    case KICK_Q_SPEED: return kick_params_unit_name(p, KICK_DIM_SPEED);
    }
    return kick_params_unit_name(p, KICK_DIM_TIME);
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
    size_t i = last_at(tr->samples, tr->n_samples, t);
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

/* Frames an impulse stays drawn after it acts. */
#define KICK_IMPULSE_FRAMES 8

size_t kick_scene_held_strikes(const struct kick_scene *sc, size_t run, size_t frame,
                               size_t *first)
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

void kick_scene_phase_plot(const struct kick_scene *sc, enum kick_view v, size_t run,
                           struct kick_plot *p)
{
    struct kick_layout L;
    kick_scene_layout(sc, v, run, &L);
    size_t n;
    const struct kick_legend_item *leg = plot_legend(sc->th, (int)v, &n);
    const struct kick_track *tk = &sc->tracks[run];
    static char yl[64];
    snprintf(yl, sizeof yl, "\u03c6\u0307 (%s)", kick_scene_unit(sc, run, KICK_Q_RATE));
    kick_plot_layout(p, L.phase, tk->phi, tk->dphi, "\u03c6 (rad)", yl, leg, n, sc->th,
                     kick_scene_scale(sc));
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
    *lengths = rect(L.angles.x, L.angles.y + angles->h, L.angles.w, h);
    return 1;
}

static void time_label(const struct kick_scene *sc, size_t run, char *buf, size_t n)
{
    snprintf(buf, n, "t (%s)", kick_scene_unit(sc, run, KICK_Q_TIME));
}

/* The angle plot and, when the legs change length, the lengths panel
 * under it, on one time axis: the same left and right edges, the same ticks. */
static int angle_plots(const struct kick_scene *sc, enum kick_view v, size_t run,
                       struct kick_plot *ap, struct kick_plot *lp)
{
    struct kick_rect a, l;
    int split = angles_split(sc, v, run, &a, &l);
    size_t n;
    const struct kick_legend_item *leg = plot_legend(sc->th, (int)v, &n);
    static char tl[64], yl[64];
    time_label(sc, run, tl, sizeof tl);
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

/* Run RUN's reason in its labels' units, first letter up (the simulator
 * writes whole sentences). */
static void reason_text(const struct kick_scene *sc, size_t run, char *buf, size_t n)
{
    const struct kick_trajectory *tr = sc->tracks[run].in.tr;
    kick_params_say(sc->tracks[run].in.params, tr->reason[0] ? tr->reason : "The run ended.",
                    tr->t_end, buf, n);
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

static int has_push(const struct kick_trajectory *tr)
{
    for (size_t k = 0; k < tr->n_strikes; k++)
        if (tr->strikes[k].push_impulse > 0)
            return 1;
    return 0;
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
    fmt(val, sizeof val, j / kick_params_unit_size(p, KICK_DIM_IMPULSE), 2);
    snprintf(buf, n, "%s%s %s", push ? "push " : "", val,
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
            size_t i = first_at(tr->samples, tr->n_samples, st->t);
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
static void readout_line(const struct kick_scene *sc, size_t run, double t, int step,
                         double energy, char *buf, size_t n)
{
    const struct kick_track *tk = &sc->tracks[run];
    char t_s[32], e_s[32];
    fmt(t_s, sizeof t_s, t / tk->t_unit, 2);
    fmt(e_s, sizeof e_s, energy / tk->e_unit, 3);
    snprintf(buf, n, "t = %s %s    step %d    E = %s %s", t_s,
             kick_scene_unit(sc, run, KICK_Q_TIME), step, e_s,
             kick_scene_unit(sc, run, KICK_Q_ENERGY));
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
    if (sc->n > 1 && tk->in.label && tk->in.label[0]) {
        const double room = r->x + r->w - inset - x;
        *label_w = fmin(kick_text_width(KICK_FACE_BOLD, fs, tk->in.label), 0.55 * room);
        x += *label_w + fs;
    }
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
        const struct kick_model *md = &tk->in.params->model;
        if (tk->scaled) { /* masses in the hip's mass M, the unit of M g l */
            fmt_mass(mf, sizeof mf, md->foot_mass / md->hip_mass);
            snprintf(hip, sizeof hip, "hip M");
            snprintf(foot, sizeof foot, "each foot %s M", mf);
        } else {
            fmt_mass(mh, sizeof mh, md->hip_mass);
            fmt_mass(mf, sizeof mf, md->foot_mass);
            snprintf(hip, sizeof hip, "hip %s kg", mh);
            snprintf(foot, sizeof foot, "each foot %s kg", mf);
        }
        struct kick_color glow = th->color.actuated;
        glow.a = (uint8_t)(glow.a * 0.6);
        /* The legs by their own colours (the plots' are by role), what
         * marks the stance foot, then the masses, the drives' marks. */
        struct kick_legend_item items[10];
        size_t n = 0;
        items[n++] = (struct kick_legend_item){"leg A", th->color.leg_a, 0};
        items[n++] = (struct kick_legend_item){"leg B", th->color.leg_b, 0};
        items[n++] = (struct kick_legend_item){"stance foot", th->color.floor, 4};
        items[n++] = (struct kick_legend_item){hip, th->color.hip, 2};
        items[n++] = (struct kick_legend_item){foot, th->color.floor, 2};
        if (tr->n_strikes > 0)
            items[n++] = (struct kick_legend_item){"strike impulse", th->color.impulse, 5};
        if (has_push(tr))
            items[n++] = (struct kick_legend_item){"push-off", th->color.push, 5};
        if (sc->torque_max > 0 && has_torque(tr))
            items[n++] = (struct kick_legend_item){"hip torque", th->color.torque, 0};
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
    draw_hip_torque(c, sc, run, &wv, smp);
    draw_impulses(c, sc, run, frame, &wv);

    /* Readout, top left, at one size for the whole run (and for all runs
     * side by side), so that it does not shrink as its numbers grow. */
    char line[256];
    readout_line(sc, run, smp->t, smp->step, smp->energy, line, sizeof line);
    double y = r->y + pad, label_w;
    double x = readout_x(sc, run, r, inset, with_name, &label_w);
    if (with_name) {
        const char *name = tk->in.name ? tk->in.name : "run";
        kick_text_draw(c, KICK_FACE_BOLD, fs, r->x + inset, y, KICK_LEFT, KICK_TOP,
                       th->color.text, name, NULL);
        if (label_w > 0) /* what the run changes, so side-by-side runs say how they differ */
            kick_text_fit(c, KICK_FACE_BOLD, fs, x - label_w - fs, y, KICK_LEFT, KICK_TOP,
                          th->color.hip, tk->in.label, label_w);
    }
    const double rfs = sc->readout_fs[v];
    kick_text_fit(c, KICK_FACE_REGULAR, rfs, x, y, KICK_LEFT, KICK_TOP, th->color.text, line,
                  r->x + r->w - x - inset);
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
        reason_text(sc, run, why, sizeof why);
        draw_note(c, sc, tr->outcome != KICK_OUTCOME_WALKING, why, r->x + inset * 0.5,
                  r->y + r->h, r->w - inset);
    }
}

static int base_index(enum kick_view v) { return kick_picture_kind(v)->layer; }

/* The curves of one run in a layer: phase φ2, φ1, angles φ2, φ1, lengths A, B. */
static struct kick_curve_state *curves_of(struct kick_scene *sc, enum kick_view v, size_t run)
{
    const int layer = base_index(v);
    if (layer < 0)
        return NULL; /* a still (poster, energy) keeps no layer: its curves are drawn whole */
    struct kick_base *b = &sc->base[layer];
    return b->curves ? b->curves + KICK_CURVES_PER_RUN * run : NULL;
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

/* Dashed verticals at the heel strikes over plot P. */
static void draw_strike_lines(struct kick_canvas *c, const struct kick_scene *sc,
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

static void draw_angles_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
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
    struct kick_curve_state *cs = curves_of(sc, v, run), *ls = NULL;
    if (cs) {
        ls = cs + 4; /* after the phase portrait's and the angles' two each */
        cs += 2;
    }
    size_t idx = kick_scene_sample(sc, run, frame);
    if (pass == KICK_PASS_STATIC || pass == KICK_PASS_FULL) {
        kick_plot_frame(c, &p);
        draw_kick_shading(c, sc, run, &p);
        /* Heel strikes: light dashed verticals. */
        draw_strike_lines(c, sc, tr, &p);
        if (lengths) {
            kick_plot_frame(c, &lp);
            draw_kick_shading(c, sc, run, &lp);
            draw_strike_lines(c, sc, tr, &lp);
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
        state_dots(c, &p, th, s, k, 6.5 * p.s);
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

/* The chronophotograph's poses of run RUN on WV: their count into *N and
 * the time between them (s), a 1-2-5 step of the labels' time unit, about
 * one every 0.3 leg lengths of progress. */
static double chrono_interval(const struct kick_scene *sc, size_t run,
                              const struct kick_walker_view *wv, int *n_out)
{
    const double s = kick_scene_scale(sc);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    const size_t last = tr->n_samples - 1;
    const double t_end = tr->samples[last].t / tk->t_unit; /* in the labels' units */
    double dist_px = fabs(-tr->samples[last].hip_x + tr->samples[0].hip_x) * wv->scale;
    double spacing = fmax(0.3 * sc->l_max * wv->scale, 36 * s);
    int n = (int)lround(dist_px / spacing) + 1;
    if (n < 4) n = 4;
    if (n > 40) n = 40;
    double interval = t_end / (n - 1);
    /* A round interval reads better. */
    if (interval > 0) {
        double e = pow(10, floor(log10(interval))), f = interval / e;
        interval = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * e;
        n = (int)floor(t_end / interval + 1e-9) + 1;
        if (n > 60) n = 60;
    }
    *n_out = n;
    return interval * tk->t_unit;
}

void kick_scene_poster_caption(const struct kick_scene *sc, size_t run, char *buf, size_t len)
{
    struct kick_walker_view wv;
    kick_scene_walker_view(sc, KICK_VIEW_POSTER, run, 0, &wv);
    int n;
    const double shown = chrono_interval(sc, run, &wv, &n) / sc->tracks[run].t_unit;
    char iv[32];
    fmt(iv, sizeof iv, shown, shown < 0.1 ? 3 : 2);
    snprintf(buf, len, "a pose every %s %s, earlier ones fainter; footprints mark heel strikes",
             iv, kick_scene_unit(sc, run, KICK_Q_TIME));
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
    /* Poses at equal time intervals, earlier ones fainter. */
    int n;
    const double interval = chrono_interval(sc, run, &wv, &n);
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
    char caption[160];
    kick_scene_poster_caption(sc, run, caption, sizeof caption);
    kick_text_draw(c, KICK_FACE_REGULAR, th->font.legend * s, wv.r.x + 10 * s,
                   wv.r.y + wv.r.h - 10 * s, KICK_LEFT, KICK_BOTTOM, th->color.muted, caption, NULL);
}

void kick_scene_poster_summary(const struct kick_scene *sc, size_t run, char *buf, size_t n)
{
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    double t_end = tr->samples[tr->n_samples - 1].t;
    /* Scaled: distances in l0, time in sqrt(l0/g), speeds in sqrt(g l0). */
    double l0 = tk->l_unit;
    double v_unit = tk->scaled ? l0 / tk->t_unit : 1;
    char d[32], v[32], te[32];
    fmt(d, sizeof d, tr->distance / l0, 2);
    fmt(te, sizeof te, t_end / tk->t_unit, 2);
    fmt(v, sizeof v, t_end > 0 ? tr->distance / t_end / v_unit : 0, 2);
    char why[300];
    reason_text(sc, run, why, sizeof why);
    snprintf(buf, n, "%s  \u00b7  %zu heel strike%s, %s %s in %s %s (%s %s)", why, tr->n_strikes,
             tr->n_strikes == 1 ? "" : "s", d, kick_scene_unit(sc, run, KICK_Q_LENGTH), te,
             kick_scene_unit(sc, run, KICK_Q_TIME), v, kick_scene_unit(sc, run, KICK_Q_SPEED));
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

typedef void (*panel_fn)(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                         size_t run, size_t frame, enum kick_pass pass);

/* A one-panel picture of one run: its header ("WHAT · run"), then the panel. */
static void draw_one_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                           const char *what, panel_fn panel, size_t run, size_t frame,
                           enum kick_pass pass)
{
    if (pass == KICK_PASS_STATIC) {
        struct kick_layout L;
        kick_scene_layout(sc, v, run, &L);
        char head[300];
        snprintf(head, sizeof head, "%s \u00b7 %s", what, run_name(sc, run));
        draw_header(c, sc, &L.header, head, sc->title);
    }
    panel(c, sc, v, run, frame, pass);
}

static void draw_phase(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                       enum kick_pass pass)
{
    draw_one_panel(c, sc, KICK_VIEW_PHASE, "Phase portrait", draw_phase_panel, run, frame, pass);
}

static void draw_angles(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                        enum kick_pass pass)
{
    draw_one_panel(c, sc, KICK_VIEW_ANGLES, "Leg angles", draw_angles_panel, run, frame, pass);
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
    kick_scene_poster_summary(sc, run, sum, sizeof sum);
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
/* The energy picture                                                  */

/* What the energy picture plots of a sample, in J. */
enum energy_series { E_KINETIC, E_POTENTIAL, E_TOTAL, E_INPUT };

/* The hip spring's stored energy, J: 1/2 k (theta - theta0)^2 with theta =
 * phi1 + phi2 the angle between the legs (model/drive_hip.c's spring).
 * The simulator's energy is kinetic plus gravity's potential and counts
 * the spring's work as a drive's; the picture counts the spring as
 * potential energy instead, so a stiff spring's swing of energy back and
 * forth within a step does not hide the strikes' losses and the pushes'
 * gains. Continuous through a strike (the sum of the angles is). */
static double spring_energy(const struct kick_params *p, double phi1, double phi2)
{
    double d = phi1 + phi2 - p->hip.rest_angle;
    return 0.5 * p->hip.stiffness * d * d;
}

static double series_value(const struct kick_params *p, const struct kick_trajectory *tr,
                           const struct kick_sample *s, enum energy_series k)
{
    double us = spring_energy(p, s->phi1, s->phi2);
    switch (k) {
    case E_KINETIC: return s->kinetic;
    case E_POTENTIAL: return s->energy - s->kinetic + us;
    case E_TOTAL: return s->energy + us;
    /* E(0) + U(0) plus the work of every drive but the spring, whose work
     * is U(0) - U(t): E(0) + work + U(t). */
    case E_INPUT: return tr->samples[0].energy + s->work + us;
    }
    return 0;
}

static int run_has_work(const struct kick_trajectory *tr)
{
    for (size_t i = 0; i < tr->n_samples; i++)
        if (tr->samples[i].work != 0)
            return 1;
    return 0;
}

/* A category axis: no ticks between LO and HI (its labels are drawn apart). */
static struct kick_axis category_axis(double lo, double hi)
{
    struct kick_axis a = {lo, hi, 1e6, 1};
    return a;
}

/* Steps 1..N on a whole-number axis with at most about ten ticks. */
static struct kick_axis step_axis(size_t n)
{
    double step = 1;
    while (n / step > 10)
        step = step < 1.5 ? 2 : step < 3 ? 5 : step * 2;
    struct kick_axis a = {0.4, (double)n + 0.6, step, 1};
    return a;
}

/* Room kept under the per-mass chart for its note. */
static double masses_note_h(const struct kick_scene *sc)
{
    double s = kick_scene_scale(sc);
    return 3.3 * kick_text_line_height(KICK_FACE_REGULAR, sc->th->font.legend * s);
}

static const struct kick_legend_item *energy_legend(const struct kick_theme *th, int work,
                                                    int spring, int push, size_t *n)
{
    static struct kick_legend_item it[6];
    *n = 0;
    it[(*n)++] = (struct kick_legend_item){"kinetic", th->color.hip, 0};
    it[(*n)++] = (struct kick_legend_item){spring ? "potential (gravity, hip spring)" : "potential",
                                           th->color.leg_a, 0};
    it[(*n)++] = (struct kick_legend_item){"total", th->color.text, 0};
    it[(*n)++] = (struct kick_legend_item){"lost at a strike", th->color.impulse, 0};
    if (push)
        it[(*n)++] = (struct kick_legend_item){"put in by its push-off", th->color.push, 0};
    if (work)
        it[(*n)++] = (struct kick_legend_item){"start + drives' work", th->color.push, 1};
    return it;
}

void kick_scene_energy_plots(const struct kick_scene *sc, size_t run, struct kick_plot *energy,
                             struct kick_plot *ledger, struct kick_plot *masses)
{
    struct kick_layout L;
    kick_scene_layout(sc, KICK_VIEW_ENERGY, run, &L);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc), eu = tk->e_unit;
    int work = run_has_work(tr);
    /* Energies against time. */
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < tr->n_samples; i++)
        for (int k = E_KINETIC; k <= (work ? E_INPUT : E_TOTAL); k++) {
            double v = series_value(tk->in.params, tr, &tr->samples[i], (enum energy_series)k) / eu;
            if (isfinite(v)) {
                lo = fmin(lo, v);
                hi = fmax(hi, v);
            }
        }
    struct kick_axis ey;
    kick_axis_nice(&ey, lo, hi, 0.06, 5);
    static char tl[64], el[64], ll[64], ml[80];
    time_label(sc, run, tl, sizeof tl);
    const char *eunit = kick_scene_unit(sc, run, KICK_Q_ENERGY);
    snprintf(el, sizeof el, "E (%s)", eunit);
    size_t nl;
    const struct kick_legend_item *leg =
        energy_legend(th, work, tk->in.params->hip.stiffness > 0, has_push(tr), &nl);
    kick_plot_layout(energy, L.energy, tk->time, ey, tl, el, leg, nl, th, s);
    /* The ledger: each step's loss at its strike and the drives' work over it. */
    static struct kick_legend_item lleg[2];
    lleg[0] = (struct kick_legend_item){"lost at its strike", th->color.impulse, 0};
    lleg[1] = (struct kick_legend_item){"drives' work", th->color.push, 0};
    double lmax = 0;
    for (size_t k = 0; k < tr->n_strikes; k++) {
        const struct kick_strike *st = &tr->strikes[k];
        if (isfinite(st->impact_loss)) lmax = fmax(lmax, fabs(st->impact_loss) / eu);
        if (isfinite(st->actuator_work)) lmax = fmax(lmax, fabs(st->actuator_work) / eu);
    }
    struct kick_axis ly;
    kick_axis_nice(&ly, 0, lmax > 0 ? lmax : 1, 0.04, 4);
    ly.lo = 0;
    snprintf(ll, sizeof ll, "per step (%s)", eunit);
    kick_plot_layout(ledger, L.ledger, step_axis(tr->n_strikes > 0 ? tr->n_strikes : 1), ly,
                     "step (ending at its heel strike)", ll, lleg, work ? 2 : 1, th, s);
    /* The first strike's kinetic energy per mass. */
    static struct kick_legend_item mleg[3];
    mleg[0] = (struct kick_legend_item){"before", th->color.muted, 0};
    mleg[1] = (struct kick_legend_item){"after the impulse",
                                        kick_color_mix(th->color.impulse, th->color.background, 0.5), 0};
    mleg[2] = (struct kick_legend_item){"after the pin", th->color.impulse, 0};
    double mmax = 0;
    if (tr->n_strikes > 0) {
        const struct kick_strike *st = &tr->strikes[0];
        for (int g = 0; g < 3; g++) {
            const double v[3] = {st->ke_pre[g], st->ke_free[g], st->ke_post[g]};
            for (int b = 0; b < 3; b++)
                if (isfinite(v[b]))
                    mmax = fmax(mmax, v[b] / eu);
        }
    }
    struct kick_axis my;
    kick_axis_nice(&my, 0, mmax > 0 ? mmax : 1, 0.04, 4);
    my.lo = 0;
    snprintf(ml, sizeof ml, "kinetic energy at the first strike (%s)", eunit);
    struct kick_rect mr = L.masses;
    mr.h -= masses_note_h(sc);
    kick_plot_layout(masses, mr, category_axis(0.5, 3.5), my, " ", ml, mleg, 3, th, s);
}

/* Curve K of the samples over plot P: one polyline, broken where a value
 * is not finite; strikes (two samples at one t) join as vertical drops. */
static void energy_curve(struct kick_canvas *c, const struct kick_plot *p,
                         const struct kick_params *pp, const struct kick_trajectory *tr,
                         enum energy_series k, double eu,
                         double width, struct kick_color col, int dashed)
{
    kick_canvas_clip(c, p->area.x - width, p->area.y - width, p->area.w + 2 * width,
                     p->area.h + 2 * width);
    const struct kick_theme *th = p->th;
    double lx = 0, ly = 0;
    int have = 0;
    double *xy = malloc(tr->n_samples * 2 * sizeof *xy);
    size_t m = 0;
    for (size_t i = 0; i < tr->n_samples; i++) {
        double v = series_value(pp, tr, &tr->samples[i], k) / eu, px, py;
        kick_plot_project(p, tr->samples[i].t, v, &px, &py);
        if (!isfinite(px) || !isfinite(py)) {
            have = 0;
            continue;
        }
        if (dashed) {
            if (have && hypot(px - lx, py - ly) > 0.3)
                kick_canvas_dashed(c, lx, ly, px, py, width, th->line.dash * p->s,
                                   th->line.gap * p->s, col);
        } else if (xy) {
            if (!have && m > 1) {
                kick_canvas_polyline(c, xy, m, width, col);
                m = 0;
            }
            xy[2 * m] = px;
            xy[2 * m + 1] = py;
            m++;
        }
        lx = px;
        ly = py;
        have = 1;
    }
    if (xy && m > 1)
        kick_canvas_polyline(c, xy, m, width, col);
    free(xy);
    kick_canvas_unclip(c);
}

static void bar(struct kick_canvas *c, const struct kick_plot *p, double x0, double x1, double v,
                struct kick_color col)
{
    if (!isfinite(v))
        return;
    double px0, py0, px1, py1;
    kick_plot_project(p, x0, 0, &px0, &py0);
    kick_plot_project(p, x1, v, &px1, &py1);
    double top = fmin(py0, py1), h = fabs(py1 - py0);
    if (h < 1)
        h = 1; /* a zero still shows where it stands */
    kick_canvas_rect(c, px0, top, fmax(px1 - px0, 1), h, 0, col);
}

/* A strike's jump of the total energy at its instant, drawn apart from
 * what a push-off at the same instant puts in: a push before the strike
 * rises (push colour) and the strike's loss then drops (loss colour) a
 * line's width to its right, so a push that pays for the strike exactly
 * reads as a spike, not as no change; a push after the strike rises after
 * the drop. Without a push, one drop. */
static void strike_jump(struct kick_canvas *c, const struct kick_plot *pe,
                        const struct kick_params *pp, const struct kick_strike *st, double eu,
                        double w)
{
    const struct kick_theme *th = pe->th;
    const double us = spring_energy(pp, st->pre.phi1, st->pre.phi2);
    const double e0 = (st->energy_pre + us) / eu, push = st->push_work / eu;
    const double loss = st->impact_loss / eu;
    const double lw = 2.2 * w;
    double px, py0, py1, py2;
    if (push == 0.0) {
        kick_plot_project(pe, st->t, e0, &px, &py0);
        kick_plot_project(pe, st->t, e0 - loss, &px, &py1);
        if (isfinite(py0) && isfinite(py1))
            kick_canvas_line(c, px, py0, px, py1, lw, KICK_CAP_BUTT, th->color.impulse);
        return;
    }
    /* the middle level: after the push (before) or after the strike (after) */
    const double mid = st->push_after ? e0 - loss : e0 + push;
    kick_plot_project(pe, st->t, e0, &px, &py0);
    kick_plot_project(pe, st->t, mid, &px, &py1);
    kick_plot_project(pe, st->t, mid + (st->push_after ? push : -loss), &px, &py2);
    if (!isfinite(py0) || !isfinite(py1) || !isfinite(py2))
        return;
    const double x0 = px - 0.5 * lw, x1 = px + 0.5 * lw;
    const struct kick_color first = st->push_after ? th->color.impulse : th->color.push;
    const struct kick_color second = st->push_after ? th->color.push : th->color.impulse;
    kick_canvas_line(c, x0, py0, x0, py1, lw, KICK_CAP_BUTT, first);
    kick_canvas_line(c, x1, py1, x1, py2, lw, KICK_CAP_BUTT, second);
}

static void draw_energy(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                        enum kick_pass pass)
{
    (void)frame;
    (void)pass;
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    double eu = tk->e_unit;
    struct kick_layout L;
    kick_scene_layout(sc, KICK_VIEW_ENERGY, run, &L);
    char head[300];
    snprintf(head, sizeof head, "Energy \u00b7 %s", run_name(sc, run));
    draw_title(c, sc, &L.title, head, 0);
    /* The summary: where the energy went over the whole run. */
    double lost = 0, work = tr->actuator_work + tr->work_unfinished;
    for (size_t k = 0; k < tr->n_strikes; k++)
        lost += tr->strikes[k].impact_loss;
    const char *eunit = kick_scene_unit(sc, run, KICK_Q_ENERGY);
    char e0[32], e1[32], ls[32], ws[32], sum[400];
    const struct kick_params *pp = tk->in.params;
    fmt(e0, sizeof e0, series_value(pp, tr, &tr->samples[0], E_TOTAL) / eu, 3);
    fmt(e1, sizeof e1, series_value(pp, tr, &tr->samples[tr->n_samples - 1], E_TOTAL) / eu, 3);
    fmt(ls, sizeof ls, lost / eu, 3);
    fmt(ws, sizeof ws, work / eu, 3);
    int n_sum = snprintf(sum, sizeof sum, "E from %s to %s %s: %zu heel strike%s took %s %s", e0,
                         e1, eunit, tr->n_strikes, tr->n_strikes == 1 ? "" : "s", ls, eunit);
    if (run_has_work(tr) && n_sum > 0 && (size_t)n_sum < sizeof sum)
        snprintf(sum + n_sum, sizeof sum - (size_t)n_sum, ", the drives did %s %s of work", ws,
                 eunit);
    kick_text_fit(c, KICK_FACE_REGULAR, th->font.label * s, L.header.x,
                  L.header.y + L.header.h * 0.5, KICK_LEFT, KICK_MIDDLE, th->color.text, sum,
                  L.header.w);

    struct kick_plot pe, pl, pm;
    kick_scene_energy_plots(sc, run, &pe, &pl, &pm);
    double w = th->line.curve * s;
    /* Energies against time; strikes as drops of the total in the loss colour. */
    kick_plot_frame(c, &pe);
    draw_strike_lines(c, sc, tr, &pe);
    energy_curve(c, &pe, tk->in.params, tr, E_POTENTIAL, eu, w, th->color.leg_a, 0);
    energy_curve(c, &pe, tk->in.params, tr, E_KINETIC, eu, w, th->color.hip, 0);
    if (run_has_work(tr))
        energy_curve(c, &pe, tk->in.params, tr, E_INPUT, eu, w, th->color.push, 1);
    energy_curve(c, &pe, tk->in.params, tr, E_TOTAL, eu, 1.3 * w, th->color.text, 0);
    kick_canvas_clip(c, pe.area.x, pe.area.y, pe.area.w, pe.area.h);
    for (size_t k = 0; k < tr->n_strikes; k++)
        strike_jump(c, &pe, tk->in.params, &tr->strikes[k], eu, w);
    kick_canvas_unclip(c);

    /* The ledger per step. */
    kick_plot_frame(c, &pl);
    int has_work = run_has_work(tr);
    double bw = has_work ? 0.36 : 0.6;
    for (size_t k = 0; k < tr->n_strikes; k++) {
        const struct kick_strike *st = &tr->strikes[k];
        double x = (double)(k + 1);
        if (has_work) {
            bar(c, &pl, x - bw, x, st->impact_loss / eu, th->color.impulse);
            bar(c, &pl, x, x + bw, st->actuator_work / eu, th->color.push);
        } else {
            bar(c, &pl, x - 0.5 * bw, x + 0.5 * bw, st->impact_loss / eu, th->color.impulse);
        }
    }

    /* The first strike's energy per mass. */
    kick_plot_frame(c, &pm);
    static const char *const groups[3] = {"hip", "striking foot", "trailing foot"};
    const struct kick_color cols[3] = {
        th->color.muted, kick_color_mix(th->color.impulse, th->color.background, 0.5),
        th->color.impulse};
    double tfs = th->font.tick * s;
    for (int g = 0; g < 3; g++) {
        double cx = g + 1.0, px, py;
        if (tr->n_strikes > 0) {
            const struct kick_strike *st = &tr->strikes[0];
            const double v[3] = {st->ke_pre[g], st->ke_free[g], st->ke_post[g]};
            for (int b = 0; b < 3; b++)
                bar(c, &pm, cx - 0.36 + 0.24 * b, cx - 0.36 + 0.24 * (b + 1) - 0.03, v[b] / eu,
                    cols[b]);
        }
        kick_plot_project(&pm, cx, pm.y.lo, &px, &py);
        kick_text_draw(c, KICK_FACE_REGULAR, th->font.label * s, px, py + 0.6 * tfs, KICK_CENTER,
                       KICK_TOP, th->color.text, groups[g], NULL);
    }
    if (tr->n_strikes == 0)
        kick_text_draw(c, KICK_FACE_REGULAR, th->font.label * s, pm.area.x + 0.5 * pm.area.w,
                       pm.area.y + 0.5 * pm.area.h, KICK_CENTER, KICK_MIDDLE, th->color.muted,
                       "no heel strike in this run", NULL);
    /* Why the pin costs: its note under the chart. */
    static const char note[] =
        "Compare each mass's bars to see whose velocity the strike changes most. The pin of "
        "the new stance foot stops its rebound (\u03b7 times its landing speed): the more "
        "the foot bounces, the more the pin takes, so \u03b7 = 1 loses the most.";
    double nfs = th->font.legend * s;
    double lh = kick_text_line_height(KICK_FACE_REGULAR, nfs);
    double ny = L.masses.y + L.masses.h - masses_note_h(sc) + 0.1 * lh;
    const char *rest = note;
    for (int i = 0; i < 3 && *rest; i++) {
        char lines[2][300];
        wrap2(KICK_FACE_REGULAR, nfs, rest, L.masses.w, lines);
        kick_text_fit(c, KICK_FACE_REGULAR, nfs, L.masses.x, ny + i * lh, KICK_LEFT, KICK_TOP,
                      th->color.muted, lines[0], L.masses.w);
        rest += strlen(lines[0]);
        while (*rest == ' ')
            rest++;
    }
}

/* ------------------------------------------------------------------ */
/* The picture kinds                                                   */

/* In enum kick_view order; the bits are the lesson's (lesson/params.h) and
 * the names its words for them (lesson/keys.c's render.pictures, checked
 * against this table by tests/render/test_render.c). */
static const struct kick_picture_kind kinds[KICK_VIEW_COUNT] = {
    [KICK_VIEW_WALKER] = {.view = KICK_VIEW_WALKER, .name = "walker", .bit = KICK_PIC_WALKER,
                          .folder = KICK_DIR_WALKER, .layer = 3, .walker_inset = 28,
                          .layout = layout_walker, .draw = draw_walker},
    [KICK_VIEW_PHASE] = {.view = KICK_VIEW_PHASE, .name = "phase", .bit = KICK_PIC_PHASE,
                         .folder = KICK_DIR_PHASE, .layer = 0, .layout = layout_phase,
                         .draw = draw_phase},
    [KICK_VIEW_ANGLES] = {.view = KICK_VIEW_ANGLES, .name = "angles", .bit = KICK_PIC_ANGLES,
                          .folder = KICK_DIR_ANGLES, .layer = 1, .layout = layout_angles,
                          .draw = draw_angles},
    [KICK_VIEW_SLIDE] = {.view = KICK_VIEW_SLIDE, .name = "slide", .bit = KICK_PIC_SLIDE,
                         .folder = KICK_DIR_SLIDE, .layer = 2, .all_runs = 1, .legend_in_title = 1,
                         .layout = layout_slide, .draw = draw_slide},
    [KICK_VIEW_POSTER] = {.view = KICK_VIEW_POSTER, .name = "poster", .bit = KICK_PIC_POSTER,
                          .folder = NULL, .file = KICK_FILE_POSTER, .layer = -1, .still = 1,
                          .layout = layout_poster,
                          .draw = draw_poster},
    [KICK_VIEW_ENERGY] = {.view = KICK_VIEW_ENERGY, .name = "energy", .bit = KICK_PIC_ENERGY,
                          .folder = NULL, .file = KICK_FILE_ENERGY, .layer = -1, .still = 1,
                          .layout = layout_energy,
                          .draw = draw_energy},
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
        b->curves = calloc(sc->n * KICK_CURVES_PER_RUN, sizeof *b->curves);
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
        for (size_t i = 0; i < sc->n * KICK_CURVES_PER_RUN; i++)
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
