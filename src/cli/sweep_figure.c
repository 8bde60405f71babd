/* sweep_figure.c - a sweep's result described for render (see
 * sweep_figure.h). */
#include "cli/sweep_figure.h"

#include <stdio.h>

#include "kick_config.h"

#if KICK_HAVE_RENDER

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/measures.h"
#include "lesson/lesson.h"
#include "render/sweep_plot.h"

struct kick_sweep_figure {
    struct kick_figure fig;            /* what render/sweep_plot.h draws */
    double *values;                    /* kick_sweep_value of each cell for the first measure */
    struct kick_figure_points *points; /* alpha: each cell's stance angles */
    struct kick_figure_category categories[8]; /* the outcomes */
    char xlabel[200], ylabel[200];     /* "section.key (unit)" of the axes */
    char vlabel[200];                  /* the measure's "name (unit)" */
    char subtitle[400];                /* the run, its start, the grid, how many kept walking */
    char points_legend[80];            /* alpha: "α after each of the last N heel strikes" */
};

/* The outcomes as kick_sweep_value gives them, in the legend's order (the
 * first five always in it, the others when some cell has them), each with
 * the next colour of render's palette. */
static const struct {
    double value;      /* enum kick_outcome, -1 settings refused, -2 no gait */
    const char *label; /* in the legend */
    int always;        /* 1: listed even when no cell has it */
} outcomes[] = {
    {KICK_OUTCOME_WALKING, "walking", 1},
    {KICK_OUTCOME_FELL, "fell", 1},
    {KICK_OUTCOME_DOUBLE_SUPPORT, "double support", 1},
    {KICK_OUTCOME_SOLVER_FAILED, "solver failed", 1},
    {-2, "no gait", 1},
    {-1, "settings refused", 0},
    {KICK_OUTCOME_INTERRUPTED, "interrupted", 0},
};
#define N_OUTCOMES (sizeof outcomes / sizeof outcomes[0])

/* What a measure's limit says, where it is drawn. */
static const struct {
    enum kick_measure m;   /* the measure (its limit is in analysis/measures.c) */
    const char *label;     /* at the limit on the colour bar */
    const char *note;      /* under that label */
    const char *legend;    /* a heatmap's legend row for the white edges */
    const char *legend_xy; /* a plot's legend item for the dashed line */
    const char *all_below; /* when every value is below it */
    const char *all_above; /* when every value is above it */
} limits[] = {
    {KICK_MEASURE_LAMBDA_MAX, "|\u03bb| = 1", "stable below",
     "white line: |\u03bb|\u00a0=\u00a01, stable on its darker side", "|\u03bb| = 1: stable below",
     "every gait found is stable (|\u03bb| < 1)", "no gait found is stable (|\u03bb| > 1)"},
};

/* The paper's actuation (Section 4): amplitude and frequency of the sine. */
static const char *const paper_a_key = "actuation.amplitude", *const paper_w_key = "actuation.omega";
static const double paper_a = 0.1, paper_w = 10.0; /* m, rad/s */

static int is_value(double a, double b) { return fabs(a - b) <= 1e-9 * fmax(1, fabs(b)); }

/* "section.key (unit)" from the key table. */
static void key_label(char *buf, size_t n, const char *key)
{
    const char *dot = strchr(key, '.');
    const char *unit = "";
    if (dot) {
        size_t count = 0;
        const struct kick_key_doc *d = kick_key_docs(&count);
        size_t sl = (size_t)(dot - key);
        for (size_t i = 0; i < count; i++)
            if (strlen(d[i].section) == sl && !strncmp(d[i].section, key, sl)
                && !strcmp(d[i].key, dot + 1)) {
                unit = d[i].unit ? d[i].unit : "";
                break;
            }
    }
    if (unit[0] && strcmp(unit, "-") != 0)
        snprintf(buf, n, "%s (%s)", key, unit);
    else
        snprintf(buf, n, "%s", key);
}

static void axis_of(struct kick_figure_axis *a, const struct kick_sweep_grid_axis *g, char *label,
                    size_t n)
{
    key_label(label, n, g->key);
    a->kind = g->numeric ? KICK_FIGURE_AXIS_NUMERIC : KICK_FIGURE_AXIS_CHOICE;
    a->label = label;
    a->count = g->count;
    a->value = g->value;
    a->name = (const char *const *)g->text;
}

/* The run, its start, the grid, how many cells kept walking. */
static void subtitle(char *buf, size_t n, const struct kick_sweep_result *r)
{
    size_t walking = 0, pending = 0;
    for (size_t i = 0; i < r->n_cells; i++) {
        if (r->cells[i].status == KICK_CELL_PENDING)
            pending++;
        if (r->cells[i].status == KICK_CELL_DONE && r->cells[i].outcome == KICK_OUTCOME_WALKING)
            walking++;
    }
    char grid[80];
    if (r->n_axes == 2)
        snprintf(grid, sizeof grid, "%zu cell%s (%d \u00d7 %d)", r->n_cells,
                 r->n_cells == 1 ? "" : "s", r->axis[0].count, r->axis[1].count);
    else
        snprintf(grid, sizeof grid, "%zu cell%s", r->n_cells, r->n_cells == 1 ? "" : "s");
    char extra[80] = "";
    if (pending)
        snprintf(extra, sizeof extra, " \u00b7 %zu not computed", pending);
    snprintf(buf, n, "Sweep of run %s \u00b7 start: %s \u00b7 %s, %zu kept walking%s \u00b7 showing %s",
             r->run[0] ? r->run : "?", r->start == KICK_SWEEP_START_FIXPOINT   ? "fixpoint"
             : r->start == KICK_SWEEP_START_CONTINUE ? "continued along x"
                                                      : "initial",
             grid, walking, extra, kick_measure_name(r->measure[0]));
}

/* The paper's point when the grid's axes are its two keys (either way
 * round), or its value on one of them when the run's other setting is the
 * paper's. Render draws it only when it lies in the grid. */
static void paper_point(struct kick_figure *fig, const struct kick_sweep_result *r,
                        const struct kick_params *base)
{
    struct kick_figure_mark m = {.kind = KICK_MARK_POINT, .label = "paper",
                                 .legend = "the paper's point: A\u00a0=\u00a00.1\u00a0m, "
                                           "\u03c9\u00a0=\u00a010\u00a0s\u207b\u00b9",
                                 .legend_xy = "the paper's value"};
    if (r->n_axes == 2 && r->axis[0].numeric && r->axis[1].numeric) {
        double p[2] = {NAN, NAN};
        for (int k = 0; k < 2; k++) {
            if (!strcmp(r->axis[k].key, paper_a_key))
                p[k] = paper_a;
            if (!strcmp(r->axis[k].key, paper_w_key))
                p[k] = paper_w;
        }
        if (isnan(p[0]) || isnan(p[1]) || p[0] == p[1])
            return;
        m.x = p[0];
        m.y = p[1];
    } else if (r->n_axes == 1 && r->axis[0].numeric && base
               && base->actuation.profile == KICK_PROFILE_SINE) {
        if (!strcmp(r->axis[0].key, paper_a_key) && is_value(base->actuation.omega, paper_w))
            m.x = paper_a;
        else if (!strcmp(r->axis[0].key, paper_w_key)
                 && is_value(base->actuation.amplitude, paper_a))
            m.x = paper_w;
        else
            return;
    } else {
        return;
    }
    fig->marks[fig->n_marks++] = m;
}

static int describe(struct kick_sweep_figure *f, const struct kick_sweep_result *r,
                    const struct kick_params *base, const char *title, char *err, size_t errlen)
{
    struct kick_figure *fig = &f->fig;
    if (!r || r->n_cells == 0 || !r->cells || r->n_axes < 1 || r->n_axes > 2
        || r->n_measures < 1 || !kick_measure_info(r->measure[0])) {
        snprintf(err, errlen, "the sweep has no cells to draw");
        return -1;
    }
    const enum kick_measure m = r->measure[0];
    const struct kick_measure_info *mi = kick_measure_info(m);
    const int categories = mi->values == KICK_VALUES_CATEGORY;
    fig->w = base ? base->render.width : 1920;
    fig->h = base ? base->render.height : 1080;
    fig->compression = base ? base->render.compression : 6;
    fig->title = title;
    subtitle(f->subtitle, sizeof f->subtitle, r);
    fig->subtitle = f->subtitle;
    if (r->n_axes == 2 || categories)
        fig->kind = KICK_SWEEP_PLOT_HEATMAP;
    else if (mi->values == KICK_VALUES_PER_STRIDE)
        fig->kind = KICK_SWEEP_PLOT_BIFURCATION;
    else
        fig->kind = r->axis[0].numeric ? KICK_SWEEP_PLOT_LINE : KICK_SWEEP_PLOT_BARS;
    axis_of(&fig->x, &r->axis[0], f->xlabel, sizeof f->xlabel);
    if (r->n_axes == 2)
        axis_of(&fig->y, &r->axis[1], f->ylabel, sizeof f->ylabel);
    else
        fig->y = (struct kick_figure_axis){.kind = KICK_FIGURE_AXIS_NONE, .count = 1};
    fig->n_cells = r->n_cells;

    f->values = malloc(r->n_cells * sizeof *f->values);
    if (!f->values) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (size_t i = 0; i < r->n_cells; i++)
        f->values[i] = kick_sweep_value(r, i, m);
    if (fig->kind == KICK_SWEEP_PLOT_BIFURCATION)
        snprintf(f->vlabel, sizeof f->vlabel, "%s (%s): post-strike stance angle", mi->name,
                 mi->unit);
    else if (mi->unit[0])
        snprintf(f->vlabel, sizeof f->vlabel, "%s (%s)", mi->name, mi->unit);
    else
        snprintf(f->vlabel, sizeof f->vlabel, "%s", mi->name);
    fig->values = (struct kick_figure_values){
        .v = f->values, .name = mi->name, .label = f->vlabel, .about = mi->about,
        .tail = mi->tail, .tail_one = mi->tail_one, .count = mi->values == KICK_VALUES_COUNT,
        .log_ok = mi->log_scale};

    if (categories) {
        for (size_t k = 0; k < N_OUTCOMES; k++)
            f->categories[k] = (struct kick_figure_category){
                .value = outcomes[k].value, .label = outcomes[k].label,
                .color = kick_sweep_plot_palette(k), .always = outcomes[k].always};
        fig->categories = f->categories;
        fig->n_categories = N_OUTCOMES;
    }

    if (fig->kind == KICK_SWEEP_PLOT_BIFURCATION) {
        f->points = calloc(r->n_cells, sizeof *f->points);
        if (!f->points) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        int most = 0;
        for (size_t i = 0; i < r->n_cells; i++) {
            const struct kick_sweep_cell *c = &r->cells[i];
            if (c->n_alpha > most)
                most = c->n_alpha;
            if (c->status != KICK_CELL_DONE)
                continue;
            f->points[i] = (struct kick_figure_points){
                .n = c->n_alpha < KICK_SWEEP_ALPHA ? c->n_alpha : KICK_SWEEP_ALPHA,
                .y = c->alpha, .faded = c->outcome != KICK_OUTCOME_WALKING};
        }
        snprintf(f->points_legend, sizeof f->points_legend,
                 "\u03b1 after each of the last %d heel strikes", most);
        fig->points = f->points;
        fig->points_legend = f->points_legend;
        fig->faded_legend = "run did not keep walking";
    }

    /* The marks, in the legend's order: the limit, the best cell, the paper. */
    for (size_t k = 0; k < sizeof limits / sizeof limits[0]; k++)
        if (limits[k].m == m && isfinite(mi->limit))
            fig->marks[fig->n_marks++] = (struct kick_figure_mark){
                .kind = KICK_MARK_LIMIT, .x = mi->limit, .label = limits[k].label,
                .note = limits[k].note, .legend = limits[k].legend,
                .legend_xy = limits[k].legend_xy, .all_below = limits[k].all_below,
                .all_above = limits[k].all_above};
    const size_t best = kick_sweep_best(r);
    if (best != (size_t)-1)
        fig->marks[fig->n_marks++] = (struct kick_figure_mark){.kind = KICK_MARK_BEST,
                                                               .cell = best};
    paper_point(fig, r, base);
    return 0;
}

struct kick_sweep_figure *kick_sweep_figure_new(const struct kick_sweep_result *r,
                                                const struct kick_params *base,
                                                const char *title, char *err, size_t errlen)
{
    struct kick_sweep_figure *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    if (describe(f, r, base, title, err, errlen)) {
        kick_sweep_figure_free(f);
        return NULL;
    }
    return f;
}

const struct kick_figure *kick_sweep_figure_get(const struct kick_sweep_figure *f)
{
    return &f->fig;
}

void kick_sweep_figure_free(struct kick_sweep_figure *f)
{
    if (!f)
        return;
    free(f->values);
    free(f->points);
    free(f);
}

int kick_sweep_figure_png(const struct kick_sweep_result *r, const struct kick_params *base,
                          const char *title, const char *dir, char *err, size_t errlen)
{
    struct kick_sweep_figure *f = kick_sweep_figure_new(r, base, title, err, errlen);
    if (!f)
        return -1;
    int rc = kick_sweep_plot_png(&f->fig, dir, err, errlen);
    kick_sweep_figure_free(f);
    return rc ? -1 : 0;
}

#else /* no renderer in this build */

struct kick_sweep_figure *kick_sweep_figure_new(const struct kick_sweep_result *r,
                                                const struct kick_params *base,
                                                const char *title, char *err, size_t errlen)
{
    (void)r;
    (void)base;
    (void)title;
    snprintf(err, errlen, "this build has no renderer");
    return NULL;
}

const struct kick_figure *kick_sweep_figure_get(const struct kick_sweep_figure *f)
{
    (void)f;
    return NULL;
}

void kick_sweep_figure_free(struct kick_sweep_figure *f) { (void)f; }

int kick_sweep_figure_png(const struct kick_sweep_result *r, const struct kick_params *base,
                          const char *title, const char *dir, char *err, size_t errlen)
{
    (void)r;
    (void)base;
    (void)title;
    (void)dir;
    snprintf(err, errlen, "this build has no renderer");
    return 1;
}

#endif
