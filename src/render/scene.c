/* scene.c - a scene built from its runs, the pictures it keeps between
 * frames, and the table of picture kinds that lay out and draw each view
 * (see scene.h; the kinds are one file each, picture.h). */
#include "render/scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/lesson.h"
#include "render/gl.h"
#include "render/text.h"

/* ------------------------------------------------------------------ */
/* Building the scene                                                  */

static double hip_u(const struct kick_sample *s) { return s->hip_x; }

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

/* Time from 0 to T (s; at least one frame's DT), ticks 1-2-5 in UNIT. */
static struct kick_axis time_axis(double T, double dt, double unit)
{
    struct kick_axis a;
    if (!(T > 0))
        T = dt;
    kick_axis_nice_in(&a, 0, T, 0, 8, unit);
    a.lo = 0;
    a.hi = T;
    return a;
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
    tk->time = time_axis(t_last, dt, tk->t_unit);
}

/* A run of more strikes than this shows the last KICK_WINDOW_STEPS of its
 * steps in its plots against time (a window that moves with the frame):
 * thirty steps on one axis are a solid stripe. */
#define KICK_WINDOW_STRIKES 6
#define KICK_WINDOW_STEPS 4

/* The swing foot's height panel's axis (the floor always in it), whether
 * the foot matters (it dips below the floor mid-step, or touching it there
 * is a fall), and the window of a many-step run. */
static void foot_and_window(struct kick_track *tk, const struct kick_trajectory *tr, double t_last)
{
    const struct kick_params *p = tk->in.params;
    const double l0 = p->model.leg_length;
    double lo = 0, hi = 0;
    int dips = 0;
    for (size_t i = 0; i < tr->n_samples; i++) {
        double y = tr->samples[i].foot_y;
        if (!isfinite(y))
            continue;
        lo = fmin(lo, y);
        hi = fmax(hi, y);
        dips |= y < -1e-6 * l0;
    }
    tk->foot_matters = dips || p->events.scuffing == KICK_SCUFF_FALL;
    if (!(hi - lo > 1e-4 * l0))
        hi = lo + 1e-2 * l0;
    kick_axis_nice_in(&tk->foot, lo, hi, 0.12, 3, tk->l_unit);
    tk->window = 0;
    size_t n = tr->n_strikes;
    if (n > KICK_WINDOW_STRIKES) {
        double step = (tr->strikes[n - 1].t - tr->strikes[0].t) / (double)(n - 1);
        double w = KICK_WINDOW_STEPS * step;
        if (w > 0 && w < 0.8 * t_last)
            tk->window = w;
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
    foot_and_window(tk, tr, t_last);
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
    /* Time (render.axes = time, the default, or shared): one axis over the
     * runs that show the whole of theirs, so runs of one lesson compare at
     * a glance; a windowed run keeps its window. */
    double t_whole = 0, f_lo = 0, f_hi = 0;
    int lengths_vary = 0, foot_matters = 0;
    for (size_t i = 0; i < n; i++) {
        const struct kick_track *tk = &sc->tracks[i];
        const struct kick_trajectory *tr = tk->in.tr;
        if (tk->window == 0)
            t_whole = fmax(t_whole, tr->samples[tr->n_samples - 1].t);
        f_lo = fmin(f_lo, tk->foot.lo);
        f_hi = fmax(f_hi, tk->foot.hi);
        lengths_vary |= tk->lengths_vary;
        foot_matters |= tk->foot_matters;
    }
    for (size_t i = 0; i < n && r->axes != KICK_AXES_OWN; i++)
        if (sc->tracks[i].window == 0)
            sc->tracks[i].time = time_axis(t_whole, sc->dt, sc->tracks[i].t_unit);
    for (size_t i = 0; i < n && sc->shared_axes; i++) {
        struct kick_track *tk = &sc->tracks[i];
        tk->phi = all.phi;
        tk->dphi = all.dphi;
        tk->angle = all.angle;
        tk->length = all.length;
        tk->lengths_vary = lengths_vary;
        kick_axis_nice_in(&tk->foot, f_lo, f_hi, 0, 3, tk->l_unit);
        tk->foot_matters = foot_matters;
    }
    size_t hold = (size_t)lround(sc->th->anim.hold * sc->fps);
    sc->n_frames = longest + hold;
    kick_picture_readouts(sc);
    kick_picture_kick_shading(sc);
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

/* ------------------------------------------------------------------ */
/* The picture kinds                                                   */

/* One kind per file (scene.h), in enum kick_view order; the bits are the
 * lesson's (sim/params.h) and the names its words for them
 * (lesson/keys.c's render.pictures, checked against this table by
 * tests/render/test_render.c). */
static const struct kick_picture_kind *const kinds[KICK_VIEW_COUNT] = {
    [KICK_VIEW_WALKER] = &kick_picture_walker_kind,
    [KICK_VIEW_PHASE] = &kick_picture_phase_kind,
    [KICK_VIEW_ANGLES] = &kick_picture_angles_kind,
    [KICK_VIEW_SLIDE] = &kick_picture_slide_kind,
    [KICK_VIEW_POSTER] = &kick_picture_poster_kind,
    [KICK_VIEW_ENERGY] = &kick_picture_energy_kind,
};

const struct kick_picture_kind *kick_picture_kind(enum kick_view v)
{
    return kinds[(unsigned)v < KICK_VIEW_COUNT ? v : KICK_VIEW_WALKER];
}

void kick_scene_layout(const struct kick_scene *sc, enum kick_view v, size_t run,
                       struct kick_layout *L)
{
    memset(L, 0, sizeof *L);
    kick_picture_kind(v)->layout(sc, run, L);
}

/* ------------------------------------------------------------------ */
/* The pictures kept between frames                                    */

static int base_index(enum kick_view v) { return kick_picture_kind(v)->base; }

struct kick_curve_state *kick_scene_curves(struct kick_scene *sc, enum kick_view v, size_t run)
{
    const int kept = base_index(v);
    if (kept < 0)
        return NULL; /* a still (poster, energy) keeps no layer: its curves are drawn whole */
    struct kick_base *b = &sc->base[kept];
    return b->curves ? b->curves + KICK_CURVES_PER_RUN * run : NULL;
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
    if (kind->base < 0) {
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
