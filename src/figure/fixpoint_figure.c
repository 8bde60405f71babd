/* fixpoint_figure.c - a periodic gait described for render (see
 * fixpoint_figure.h). */
#include "figure/fixpoint_figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/lesson.h"
#include "render/fixpoint_plot.h"
#include "render/module.h"
#include "sim/sim.h"

struct kick_fixpoint_figure {
    struct kick_gait_figure fig;    /* what render/fixpoint_plot.h draws */
    struct kick_trajectory orbit;   /* one step on the gait, with samples */
    double returns[KICK_FIXPOINT_FIGURE_STRIDES + 1]; /* post-strike dphi1, the start first */
    char subtitle[400];             /* the run and its gait */
    char eig_note[300];             /* what the largest |lambda| says, and the eigenvalues */
    char return_note[300];          /* the perturbation and how many strides */
    char orbit_note[300];           /* the step's period, length, speed */
    char orbit_ylabel[80];          /* "its rate (rad/s)" in the lesson's units */
};

/* A run of the map's settings from section state X for STEPS steps, with
 * samples SAMPLE_DT apart when it is > 0. 0, or -1 with a message. */
static int run_from(const struct kick_stride_map *m, const double *x, int steps,
                    double sample_dt, struct kick_trajectory *tr, char *err, size_t errlen)
{
    struct kick_params p;
    double prior[KICK_STRIDE_MAX_CARRY];
    int n_prior = 0;
    if (kick_stride_start(m, x, &p, prior, &n_prior, err, errlen))
        return -1;
    p.run.steps = steps;
    p.run.duration = steps * (p.events.max_step_time + 1.0);
    p.solver.max_time = fmax(p.solver.max_time, p.run.duration);
    const struct kick_sim_options o = {.record_samples = sample_dt > 0.0,
                                       .sample_dt = sample_dt, .prior_strikes = prior,
                                       .n_prior_strikes = n_prior};
    if (kick_simulate(&p, &o, tr)) {
        snprintf(err, errlen, "%s", tr->reason);
        kick_trajectory_free(tr);
        return -1;
    }
    return 0;
}

/* "−0.19 ± 0.558i, 0.0012": the eigenvalues, a complex pair once. */
static void eigen_list(char *buf, size_t n, const struct kick_fixpoint *fp)
{
    size_t at = 0;
    buf[0] = '\0';
    for (int k = 0; k < fp->n && at < n; k++) {
        const double re = fp->eig_re[k], im = fp->eig_im[k];
        if (im < 0 && k > 0 && fp->eig_im[k - 1] == -im)
            continue; /* the conjugate of the one before */
        int w;
        if (hypot(re, im) < 1e-4)
            w = snprintf(buf + at, n - at, "%s\u2248 0", at ? ", " : "");
        else if (im != 0)
            w = snprintf(buf + at, n - at, "%s%.3g \u00b1 %.3gi", at ? ", " : "", re, fabs(im));
        else
            w = snprintf(buf + at, n - at, "%s%.3g", at ? ", " : "", re);
        at += w > 0 ? (size_t)w : 0;
    }
}

static int describe(struct kick_fixpoint_figure *f, const struct kick_stride_map *m,
                    const struct kick_fixpoint *fp, const char *title, const char *run,
                    char *err, size_t errlen)
{
    struct kick_gait_figure *g = &f->fig;
    if (!fp || !fp->found) {
        snprintf(err, errlen, "no gait to draw");
        return -1;
    }
    const struct kick_params *p = &m->p;
    /* Its numbers in the lesson's units (render.units), like the slides'. */
    const double tu = kick_params_unit_size(p, KICK_DIM_TIME);
    const double lu = kick_params_unit_size(p, KICK_DIM_LENGTH);
    const double vu = kick_params_unit_size(p, KICK_DIM_SPEED);
    const double ru = kick_params_unit_size(p, KICK_DIM_RATE);
    const char *tn = kick_params_unit_name(p, KICK_DIM_TIME);
    const char *ln = kick_params_unit_name(p, KICK_DIM_LENGTH);
    const char *vn = kick_params_unit_name(p, KICK_DIM_SPEED);
    const char *rn = kick_params_unit_name(p, KICK_DIM_RATE);
    g->w = p->render.width;
    g->h = p->render.height;
    g->compression = p->render.compression;
    g->title = title;
    snprintf(f->subtitle, sizeof f->subtitle,
             "Periodic gait of run %s \u00b7 stance angle \u03b1 = %.5g rad, after the strike "
             "\u03c6\u03071 = %.5g and \u03c6\u03072 = %.5g %s \u00b7 %s",
             run ? run : "?", fp->alpha, fp->dphi1 / ru, fp->dphi2 / ru, rn,
             fp->stable ? "stable" : "unstable");
    g->subtitle = f->subtitle;

    /* The eigenvalues. */
    g->n_eig = (size_t)fp->n < KICK_FIXPOINT_FIGURE_MAX_EIG ? (size_t)fp->n
                                                            : KICK_FIXPOINT_FIGURE_MAX_EIG;
    for (size_t k = 0; k < g->n_eig; k++) {
        g->eig_re[k] = fp->eig_re[k];
        g->eig_im[k] = fp->eig_im[k];
    }
    char list[200];
    eigen_list(list, sizeof list, fp);
    snprintf(f->eig_note, sizeof f->eig_note,
             "largest |\u03bb| = %.3g %s 1: %s\nby about that factor a step. \u03bb = %s",
             fp->lambda_max, fp->stable ? "<" : ">",
             fp->stable ? "stable, a small perturbation shrinks" : "unstable, a small "
                                                                   "perturbation grows",
             list);
    g->eig_note = f->eig_note;

    /* The return map: post-strike dphi1 of strides from a nudged start,
     * the largest nudge of the list whose run keeps walking (a stable
     * gait's basin may be narrower than the first), else the one that
     * walks longest. */
    static const double nudges[] = {1.0, 0.4, 0.2, 0.1, 0.04, 0.02}; /* of the largest */
    double best_nudge = 0.0;
    size_t best_n = 0;
    int best_walked = 0;
    enum kick_outcome best_outcome = KICK_OUTCOME_FELL;
    char why[256] = "";
    for (size_t q = 0; q < sizeof nudges / sizeof nudges[0] && !best_walked; q++) {
        double x[KICK_STRIDE_MAX_DIM];
        memcpy(x, fp->x, sizeof x);
        const double nudge = nudges[q] * KICK_FIXPOINT_FIGURE_NUDGE
                             * (fabs(x[1]) > 1e-6 ? x[1] : 1.0);
        x[1] += nudge;
        struct kick_trajectory tr;
        double v[KICK_FIXPOINT_FIGURE_STRIDES + 1];
        size_t n = 0;
        v[n++] = x[1];
        if (run_from(m, x, KICK_FIXPOINT_FIGURE_STRIDES, 0.0, &tr, why, sizeof why)) {
            continue;
        }
        for (size_t k = 0; k < tr.n_strikes && n <= KICK_FIXPOINT_FIGURE_STRIDES; k++)
            v[n++] = tr.strikes[k].post.dphi1;
        const int walked = tr.outcome == KICK_OUTCOME_WALKING;
        if (best_n == 0 || walked || n > best_n) {
            best_nudge = nudge;
            best_n = n;
            best_walked = walked;
            best_outcome = tr.outcome;
            memcpy(f->returns, v, n * sizeof *v);
        }
        kick_trajectory_free(&tr);
    }
    const size_t n = best_n;
    if (n == 0) {
        f->returns[0] = fp->x[1];
        snprintf(f->return_note, sizeof f->return_note, "no run from the nudged gait: %s", why);
    } else {
        char end[80] = "";
        if (!best_walked)
            snprintf(end, sizeof end, ", then it %s",
                     best_outcome == KICK_OUTCOME_FELL ? "fell" : kick_outcome_name(best_outcome));
        snprintf(f->return_note, sizeof f->return_note,
                 "start: the gait with \u03c6\u03071 changed by %.2g %% (%+.3g %s); %zu "
                 "strides%s",
                 100 * best_nudge / (fabs(fp->x[1]) > 1e-6 ? fp->x[1] : 1.0), best_nudge / ru,
                 rn, n - 1, end);
    }
    size_t len = strlen(f->return_note);
    snprintf(f->return_note + len, sizeof f->return_note - len, "\n%s",
             fp->stable && best_walked ? "the staircase closes in on the gait (the ring): stable"
             : fp->stable ? "stable, but even the smallest nudge tried left its basin"
                          : "the staircase runs away from the gait (the ring): unstable");
    g->returns = f->returns;
    g->n_returns = n > 0 ? n : 1;
    g->fixed = fp->dphi1;
    g->return_label = "\u03c6\u03071";
    g->return_unit = rn;
    g->return_size = ru;
    g->return_note = f->return_note;

    /* One step on the gait. */
    const double dt = fp->period > 0 ? fp->period / 400.0 : 0.005;
    if (run_from(m, fp->x, 1, dt, &f->orbit, err, errlen))
        return -1;
    g->orbit = f->orbit.samples;
    g->n_orbit = f->orbit.n_samples;
    g->orbit_xlabel = "leg angle \u03c6\u2081, \u03c6\u2082 (rad)";
    snprintf(f->orbit_ylabel, sizeof f->orbit_ylabel, "its rate (%s)", rn);
    g->orbit_ylabel = f->orbit_ylabel;
    g->orbit_rate_size = ru;
    snprintf(f->orbit_note, sizeof f->orbit_note,
             "one step: %.3g %s, %.3g %s at %.3g %s\nfrom \u03c6\u2081 = \u03b1 = %.4g rad "
             "(dots) to the heel strike at \u03c6\u2081 = \u03c6\u2082",
             fp->period / tu, tn, fp->step_length / lu, ln, fp->speed / vu, vn, fp->alpha);
    g->orbit_note = f->orbit_note;
    return 0;
}

struct kick_fixpoint_figure *kick_fixpoint_figure_new(const struct kick_stride_map *m,
                                                      const struct kick_fixpoint *fp,
                                                      const char *title, const char *run,
                                                      char *err, size_t errlen)
{
    struct kick_fixpoint_figure *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    if (describe(f, m, fp, title, run, err, errlen)) {
        kick_fixpoint_figure_free(f);
        return NULL;
    }
    return f;
}

const struct kick_gait_figure *kick_fixpoint_figure_get(const struct kick_fixpoint_figure *f)
{
    return &f->fig;
}

const double *kick_fixpoint_figure_returns(const struct kick_fixpoint_figure *f, size_t *n)
{
    *n = f->fig.n_returns;
    return f->returns;
}

void kick_fixpoint_figure_free(struct kick_fixpoint_figure *f)
{
    if (!f)
        return;
    kick_trajectory_free(&f->orbit);
    free(f);
}

int kick_fixpoint_figure_png(const struct kick_render_module *R, const struct kick_stride_map *m,
                             const struct kick_fixpoint *fp, const char *title, const char *run,
                             const char *dir, char *err, size_t errlen)
{
    if (!R) {
        snprintf(err, errlen, "this build has no renderer");
        return 1;
    }
    struct kick_fixpoint_figure *f = kick_fixpoint_figure_new(m, fp, title, run, err, errlen);
    if (!f)
        return -1;
    const int rc = R->fixpoint_png(&f->fig, dir, err, errlen);
    kick_fixpoint_figure_free(f);
    return rc ? -1 : 0;
}
