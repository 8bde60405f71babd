/* sweep_figure.c - a sweep's result described for render (see
 * sweep_figure.h). */
#include "figure/sweep_figure.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/fixpoint.h"
#include "analysis/measures.h"
#include "lesson/lesson.h"
#include "render/module.h"
#include "render/sweep_plot.h"

/* What one panel's pointers point into. */
struct panel_store {
    double *values;                    /* the measure's value of each cell (NaN: undefined) */
    unsigned char *why;                /* each undefined cell's reason (enum reason) */
    struct kick_figure_points *points; /* alpha: each cell's stance angles */
    char vlabel[200];                  /* the measure's "name (unit)" */
    char series_name[KICK_FIGURE_MAX_SERIES][120]; /* against: each line's y value */
    char band_legend[200];             /* target: the band and how many cells lie in it */
    char points_legend[80];            /* alpha: "α after each of the last N heel strikes" */
};

struct kick_sweep_figure {
    struct kick_figure fig;            /* what render/sweep_plot.h draws */
    struct panel_store store[KICK_FIGURE_MAX_PANELS]; /* one per measure drawn */
    struct kick_figure_category categories[8]; /* the outcomes */
    struct kick_figure_category yes_no[2];     /* a yes/no measure's: yes, no */
    char xlabel[200], ylabel[200];     /* "section.key (unit)" of the axes */
    char subtitle[400];                /* the run, its start, the grid, how many kept walking */
    char gait_legend[200];             /* the gait's mark: where it is */
    char no_gait[120];                 /* the no-gait reason's legend: from how many starts */
    char best_label[KICK_FIGURE_MAX_PANELS][160]; /* each panel's best, where it lies */
    double *axis_value[2];             /* an axis' values in the lesson's units, when scaled */
    double axis_size[2];               /* how many SI units one of the axis' unit is */
    double *against;                   /* sweep.against: its measure's value of each cell */
    char against_label[200];           /* its "name (unit)", the x axis' label */
};

/* The outcomes of a run, as kick_sweep_value gives them, in the legend's
 * order (the first four always in it), each with the next colour of
 * render's categorical palette. Cells without a run have no outcome: they
 * are undefined, with their reason. */
static const struct {
    double value;      /* enum kick_outcome */
    const char *label; /* in the legend */
    int always;        /* 1: listed even when no cell has it */
} outcomes[] = {
    {KICK_OUTCOME_WALKING, "walking", 1},
    {KICK_OUTCOME_FELL, "fell", 1},
    {KICK_OUTCOME_DOUBLE_SUPPORT, "double support", 1},
    {KICK_OUTCOME_SOLVER_FAILED, "solver failed", 1},
    {KICK_OUTCOME_INTERRUPTED, "interrupted", 0},
};
#define N_OUTCOMES (sizeof outcomes / sizeof outcomes[0])

/* Why a cell has no value, in the legend's order. */
enum reason {
    REASON_NO_GAIT,   /* no periodic gait was found (start = fixpoint, or lambda_max) */
    REASON_FELL,      /* the run fell before its first heel strike */
    REASON_NO_STRIKE, /* the run ended without a heel strike, not by falling */
    REASON_INVALID,   /* the cell's settings were refused */
    REASON_PENDING,   /* not computed (another shard's, or interrupted) */
    REASON_DOUBLE,    /* its first heel strike needed a double support */
    N_REASONS
};

static const struct kick_figure_reason reasons[N_REASONS] = {
    [REASON_NO_GAIT] = {.label = "no gait", .color = {0xc4, 0xc4, 0xc4, 255}, .hatch = 0},
    [REASON_FELL] = {.label = "fell before its first strike", .color = {0xdc, 0xdc, 0xdc, 255},
                     .hatch = 1},
    [REASON_DOUBLE] = {.label = "its first strike needed double support",
                       .color = {0xcc, 0x79, 0xa7, 255}, .hatch = 0},
    [REASON_NO_STRIKE] = {.label = "no heel strike", .color = {0xea, 0xea, 0xea, 255},
                          .hatch = 1},
    [REASON_INVALID] = {.label = "invalid settings", .color = {0xdc, 0xdc, 0xdc, 255},
                        .hatch = 2},
    [REASON_PENDING] = {.label = "not computed", .color = {0xf2, 0xf2, 0xf2, 255}, .hatch = 0},
};

/* The reason cell C has no value of measure M. */
static enum reason reason_of(const struct kick_sweep_cell *c, enum kick_measure m)
{
    switch (c->status) {
    case KICK_CELL_PENDING: return REASON_PENDING;
    case KICK_CELL_INVALID: return REASON_INVALID;
    case KICK_CELL_NO_GAIT: return REASON_NO_GAIT;
    case KICK_CELL_DONE: break;
    }
    if (m == KICK_MEASURE_LAMBDA_MAX || m == KICK_MEASURE_LAMBDA_2)
        return REASON_NO_GAIT;
    return c->outcome == KICK_OUTCOME_WALKING          ? REASON_NO_STRIKE
           : c->outcome == KICK_OUTCOME_DOUBLE_SUPPORT ? REASON_DOUBLE
                                                       : REASON_FELL;
}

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
    {KICK_MEASURE_FOOT_CLEARANCE, "the floor", "scuffed below",
     "white line: the floor (0 m), the foot scuffed on its darker side",
     "0 m: the floor, scuffed below", "every swing foot passed below the floor",
     "every swing foot cleared the floor"},
};

/* The paper's actuation (Section 4): amplitude and frequency of the sine. */
static const char *const paper_a_key = "actuation.amplitude", *const paper_w_key = "actuation.omega";
static const double paper_a = 0.1, paper_w = 10.0; /* m, rad/s */

static int is_value(double a, double b) { return fabs(a - b) <= 1e-9 * fmax(1, fabs(b)); }

/* UNIT (an SI unit of the key table or of a measure) in BASE's units
 * (render.units, lesson/lesson.h): *NAME gets its name there, and the
 * return is how many SI units one of it is (1 in SI, or for a unit kick
 * does not scale). */
static double unit_in(const struct kick_params *base, const char *unit, const char **name)
{
    static const struct {
        const char *si;
        enum kick_dimension d;
    } dims[] = {{"s", KICK_DIM_TIME},       {"m", KICK_DIM_LENGTH},  {"m/s", KICK_DIM_SPEED},
                {"rad/s", KICK_DIM_RATE},   {"J", KICK_DIM_ENERGY},  {"N m", KICK_DIM_ENERGY},
                {"N s", KICK_DIM_IMPULSE}};
    *name = unit;
    if (!base || !unit || !kick_params_scaled_units(base))
        return 1;
    for (size_t i = 0; i < sizeof dims / sizeof dims[0]; i++)
        if (!strcmp(unit, dims[i].si)) {
            *name = kick_params_unit_name(base, dims[i].d);
            return kick_params_unit_size(base, dims[i].d);
        }
    return 1;
}

/* "section.key (unit)" from the key table, the unit in BASE's units;
 * *SIZE (when given) how many SI units one of it is. */
static void key_label(char *buf, size_t n, const char *key, const struct kick_params *base,
                      double *size)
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
    const double u = unit_in(base, unit, &unit);
    if (size)
        *size = u;
    if (unit[0] && strcmp(unit, "-") != 0)
        snprintf(buf, n, "%s (%s)", key, unit);
    else
        snprintf(buf, n, "%s", key);
}

/* Axis A of grid axis G in BASE's units (its values copied into *STORE
 * when they are scaled). 0, or -1 out of memory. */
static int axis_of(struct kick_figure_axis *a, const struct kick_sweep_grid_axis *g, char *label,
                   size_t n, const struct kick_params *base, double **store, double *size_out)
{
    double size = 1;
    key_label(label, n, g->key, base, &size);
    *size_out = size;
    a->kind = g->numeric ? KICK_FIGURE_AXIS_NUMERIC : KICK_FIGURE_AXIS_CHOICE;
    a->label = label;
    a->count = g->count;
    a->value = g->value;
    a->name = (const char *const *)g->text;
    if (g->numeric && size != 1) {
        *store = malloc((size_t)g->count * sizeof **store);
        if (!*store)
            return -1;
        for (int i = 0; i < g->count; i++)
            (*store)[i] = g->value[i] / size;
        a->value = *store;
    }
    return 0;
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
    const char *start = r->start == KICK_SWEEP_START_FIXPOINT   ? "each cell on its own gait"
                        : r->start == KICK_SWEEP_START_CONTINUE ? "each cell where the one "
                                                                  "before it along x ended"
                                                                : "the run's state";
    snprintf(buf, n, "Sweep of run %s \u00b7 start: %s \u00b7 %s, %zu kept walking%s",
             r->run[0] ? r->run : "?", start, grid, walking, extra);
}

/* The paper's point when the grid's axes are its two keys (either way
 * round), or its value on one of them when the run's other setting is the
 * paper's. Render draws it only when it lies in the grid. */
static void paper_point(struct kick_figure_panel *fig, const struct kick_sweep_result *r,
                        const struct kick_params *base)
{
    struct kick_figure_mark m = {.kind = KICK_MARK_POINT, .style = KICK_POINT_CROSS,
                                 .label = "paper",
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

/* The run's state variable a key of [run] sets, in the gait FP (NULL: the
 * key is not one). */
static const double *gait_value(const char *key, const struct kick_fixpoint *fp)
{
    if (!strcmp(key, "run.phi1"))
        return &fp->alpha;
    if (!strcmp(key, "run.phi2"))
        return &fp->phi2;
    if (!strcmp(key, "run.dphi1"))
        return &fp->dphi1;
    if (!strcmp(key, "run.dphi2"))
        return &fp->dphi2;
    return NULL;
}

/* A basin plot (every axis a key of the run's initial state): the gait
 * near the run's state, found as `kick fixpoint` finds it, marked where
 * it lies. 0 and the mark, or -1 when the axes are not such keys or there
 * is no gait. */
static int gait_point(struct kick_sweep_figure *f, const struct kick_sweep_result *r,
                      const struct kick_params *base, struct kick_figure_mark *m)
{
    if (!base)
        return -1;
    for (int a = 0; a < r->n_axes; a++)
        if (!r->axis[a].numeric || !gait_value(r->axis[a].key, &(struct kick_fixpoint){0}))
            return -1;
    struct kick_params q = *base;
    struct kick_fixpoint fp;
    char err[256];
    if (kick_feedback_resolve(&q, err, sizeof err) || kick_fixpoint_find(&q, NULL, &fp) != 0
        || !fp.found)
        return -1;
    const double x = *gait_value(r->axis[0].key, &fp) / f->axis_size[0];
    const double y = r->n_axes == 2 ? *gait_value(r->axis[1].key, &fp) / f->axis_size[1] : 0.0;
    if (r->n_axes == 2)
        snprintf(f->gait_legend, sizeof f->gait_legend,
                 "periodic gait, %s = %.3g, %s = %.3g (%s)",
                 r->axis[0].key + 4, x, r->axis[1].key + 4, y,
                 fp.stable ? "stable" : "unstable");
    else
        snprintf(f->gait_legend, sizeof f->gait_legend,
                 "periodic gait, %s = %.3g (%s)", r->axis[0].key + 4, x,
                 fp.stable ? "stable" : "unstable");
    *m = (struct kick_figure_mark){.kind = KICK_MARK_POINT, .style = KICK_POINT_DIAMOND,
                                   .x = x, .y = y, .label = "gait", .legend = f->gait_legend,
                                   .legend_xy = f->gait_legend};
    return 0;
}

/* 1 when cell I has a neighbour along an axis without a value of M: a
 * best there lies at the edge of the cells that have one. */
static int beside_undefined(const struct kick_sweep_result *r, size_t i, enum kick_measure m)
{
    const size_t nx = (size_t)r->axis[0].count, ny = (size_t)r->axis[1].count;
    const size_t ix = i % nx, iy = i / nx;
    const size_t nb[4] = {ix > 0 ? i - 1 : i, ix + 1 < nx ? i + 1 : i, iy > 0 ? i - nx : i,
                          iy + 1 < ny ? i + nx : i};
    for (int k = 0; k < 4; k++)
        if (nb[k] != i && !isfinite(kick_sweep_value(r, nb[k], m)))
            return 1;
    return 0;
}

/* "name (unit)" of measure MI, the unit in BASE's units; the return: how
 * many SI units one of it is. */
static double measure_label(char *buf, size_t n, const struct kick_measure_info *mi,
                            const struct kick_params *base)
{
    const char *unit;
    const double size = unit_in(base, mi->unit, &unit);
    if (unit[0])
        snprintf(buf, n, "%s (%s)", mi->name, unit);
    else
        snprintf(buf, n, "%s", mi->name);
    return size;
}

/* Panel K: measure M of every cell. */
static int describe_panel(struct kick_sweep_figure *f, size_t k, const struct kick_sweep_result *r,
                          enum kick_measure m, const struct kick_params *base,
                          const struct kick_figure_mark *gait, char *err, size_t errlen)
{
    struct kick_figure_panel *pn = &f->fig.panels[k];
    struct panel_store *st = &f->store[k];
    const struct kick_measure_info *mi = kick_measure_info(m);
    const int categories = mi->values == KICK_VALUES_CATEGORY;
    const int against = f->against && !categories;
    const int yes_no = mi->yes_no && !against; /* two colours, not a colour bar from 0 to 1 */
    if (against)
        pn->kind = KICK_SWEEP_PLOT_LINE;
    else if (r->n_axes == 2 || categories || yes_no)
        pn->kind = KICK_SWEEP_PLOT_HEATMAP;
    else if (mi->values == KICK_VALUES_PER_STRIDE)
        pn->kind = KICK_SWEEP_PLOT_BIFURCATION;
    else
        pn->kind = r->axis[0].numeric ? KICK_SWEEP_PLOT_LINE : KICK_SWEEP_PLOT_BARS;

    st->values = malloc(r->n_cells * sizeof *st->values);
    st->why = calloc(r->n_cells, 1);
    if (!st->values || !st->why) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (size_t i = 0; i < r->n_cells; i++) {
        const struct kick_sweep_cell *c = &r->cells[i];
        /* a value only of a run; settings refused, no gait: undefined with
         * the reason (sweep.csv writes 0 steps for them, the picture says
         * why) */
        st->values[i] = c->status != KICK_CELL_DONE ? NAN : kick_sweep_value(r, i, m);
        if (!isfinite(st->values[i]))
            st->why[i] = (unsigned char)reason_of(c, m);
    }
    pn->why = st->why;
    for (size_t q = 0; q < N_REASONS; q++)
        pn->reasons[q] = reasons[q];
    pn->reasons[REASON_NO_GAIT].label = f->no_gait;
    pn->n_reasons = N_REASONS;

    if (pn->kind == KICK_SWEEP_PLOT_BIFURCATION)
        snprintf(st->vlabel, sizeof st->vlabel, "%s (%s): post-strike stance angle", mi->name,
                 mi->unit);
    else
        measure_label(st->vlabel, sizeof st->vlabel, mi, base);
    /* its values in the lesson's units (the CSV keeps SI) */
    const char *tail = mi->tail;
    const double size = unit_in(base, mi->unit, &tail);
    if (strcmp(mi->tail, mi->unit) != 0)
        tail = mi->tail;
    if (size != 1)
        for (size_t i = 0; i < r->n_cells; i++)
            st->values[i] /= size;
    pn->values = (struct kick_figure_values){
        .v = st->values, .name = mi->name, .label = st->vlabel, .about = mi->about,
        .tail = tail, .tail_one = mi->tail_one, .count = mi->values == KICK_VALUES_COUNT,
        .log_ok = mi->log_scale};

    if (yes_no) {
        pn->categories = f->yes_no;
        pn->n_categories = 2;
    } else if (categories) {
        pn->categories = f->categories;
        pn->n_categories = N_OUTCOMES;
    }

    if (pn->kind == KICK_SWEEP_PLOT_BIFURCATION) {
        st->points = calloc(r->n_cells, sizeof *st->points);
        if (!st->points) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        int most = 0, walking = 0;
        for (size_t i = 0; i < r->n_cells; i++)
            walking |= r->cells[i].status == KICK_CELL_DONE
                       && r->cells[i].outcome == KICK_OUTCOME_WALKING;
        for (size_t i = 0; i < r->n_cells; i++) {
            const struct kick_sweep_cell *c = &r->cells[i];
            if (c->n_alpha > most)
                most = c->n_alpha;
            if (c->status != KICK_CELL_DONE)
                continue;
            /* the runs that fell faded, when others kept walking */
            st->points[i] = (struct kick_figure_points){
                .n = c->n_alpha < KICK_SWEEP_ALPHA ? c->n_alpha : KICK_SWEEP_ALPHA,
                .y = c->alpha, .faded = walking && c->outcome != KICK_OUTCOME_WALKING};
        }
        if (most < KICK_SWEEP_ALPHA)
            snprintf(st->points_legend, sizeof st->points_legend,
                     "\u03b1 after each heel strike");
        else
            snprintf(st->points_legend, sizeof st->points_legend,
                     "\u03b1 after each of the last %d heel strikes", most);
        pn->points = st->points;
        pn->points_legend = st->points_legend;
        pn->faded_legend = "run did not keep walking";
    }

    /* Against another measure: a line for each value of y (its row). */
    if (against) {
        const size_t nx = (size_t)r->axis[0].count, ny = (size_t)r->axis[1].count;
        for (size_t k = 0; k < ny; k++) {
            struct kick_figure_series *se = &pn->series[pn->n_series++];
            const struct kick_sweep_grid_axis *y = &r->axis[1];
            const char *dot = strchr(y->key, '.');
            if (r->n_axes == 2)
                snprintf(st->series_name[k], sizeof st->series_name[k], "%.50s = %.60s",
                         dot ? dot + 1 : y->key, y->text[k]);
            else
                snprintf(st->series_name[k], sizeof st->series_name[k], "%.100s", mi->name);
            *se = (struct kick_figure_series){.name = st->series_name[k],
                                              .x = f->against + k * nx,
                                              .v = st->values + k * nx, .n = nx};
        }
        pn->xlabel = f->against_label;
    }
    /* The band to aim for, and how many cells lie in it. */
    if (r->target == 1 + (int)m) {
        size_t in = 0;
        const double blo = r->target_lo / size, bhi = r->target_hi / size;
        for (size_t i = 0; i < r->n_cells; i++)
            in += st->values[i] >= blo && st->values[i] <= bhi;
        char lo[32], hi[32];
        const char *unit;
        unit_in(base, mi->unit, &unit);
        snprintf(lo, sizeof lo, "%.4g", blo);
        snprintf(hi, sizeof hi, "%.4g", bhi);
        snprintf(st->band_legend, sizeof st->band_legend, "target %s to %s%s%s: %zu cell%s in it",
                 lo, hi, unit[0] ? " " : "", unit, in, in == 1 ? "" : "s");
        pn->band_lo = blo;
        pn->band_hi = bhi;
        pn->band_legend = st->band_legend;
    }

    /* The marks, in the legend's order: the limit, the best cell, the
     * paper's point, the gait. */
    for (size_t q = 0; q < sizeof limits / sizeof limits[0]; q++)
        if (limits[q].m == m && isfinite(mi->limit))
            pn->marks[pn->n_marks++] = (struct kick_figure_mark){
                .kind = KICK_MARK_LIMIT, .x = mi->limit, .label = limits[q].label,
                .note = limits[q].note, .legend = limits[q].legend,
                .legend_xy = limits[q].legend_xy, .all_below = limits[q].all_below,
                .all_above = limits[q].all_above};
    /* The best only where it means something: a measure with a best, one
     * cell alone at it (a tie of many, as of every cell that survived the
     * step budget, says nothing). */
    struct kick_sweep_best best;
    if (against)
        return 0; /* the lines are their own story: no best, no point on x */
    if (kick_sweep_best_info(r, m, &best) == 0 && best.ties == 1) {
        /* at the grid's edge, the best may lie beyond it, and beside cells
         * without a value it is where they stop: the label says so */
        char *label = f->best_label[k];
        const int edge = best.edge[0] || best.edge[1];
        const int beside = !edge && beside_undefined(r, best.cell, m);
        snprintf(label, sizeof f->best_label[k], "%s%s", mi->best_words,
                 edge     ? ", at the grid's edge"
                 : beside ? ", where the cells with a value end"
                          : "");
        pn->marks[pn->n_marks++] = (struct kick_figure_mark){
            .kind = KICK_MARK_BEST, .cell = best.cell, .label = label};
    }
    const size_t before = pn->n_marks;
    paper_point(pn, r, base);
    for (size_t q = before; q < pn->n_marks; q++) { /* in the axes' units */
        pn->marks[q].x /= f->axis_size[0];
        pn->marks[q].y /= r->n_axes == 2 ? f->axis_size[1] : 1.0;
    }
    if (gait)
        pn->marks[pn->n_marks++] = *gait;
    return 0;
}

static int describe(struct kick_sweep_figure *f, const struct kick_render_module *R,
                    const struct kick_sweep_result *r, const struct kick_params *base,
                    const char *title, char *err, size_t errlen)
{
    struct kick_figure *fig = &f->fig;
    if (!r || r->n_cells == 0 || !r->cells || r->n_axes < 1 || r->n_axes > 2
        || r->n_measures < 1 || !kick_measure_info(r->measure[0])) {
        snprintf(err, errlen, "the sweep has no cells to draw");
        return -1;
    }
    fig->w = base ? base->render.width : 1920;
    fig->h = base ? base->render.height : 1080;
    fig->compression = base ? base->render.compression : 6;
    fig->title = title;
    subtitle(f->subtitle, sizeof f->subtitle, r);
    fig->subtitle = f->subtitle;
    f->axis_size[0] = f->axis_size[1] = 1;
    if (axis_of(&fig->x, &r->axis[0], f->xlabel, sizeof f->xlabel, base, &f->axis_value[0],
                &f->axis_size[0])
        || (r->n_axes == 2
            && axis_of(&fig->y, &r->axis[1], f->ylabel, sizeof f->ylabel, base,
                       &f->axis_value[1], &f->axis_size[1]))) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    if (r->n_axes != 2)
        fig->y = (struct kick_figure_axis){.kind = KICK_FIGURE_AXIS_NONE, .count = 1};
    fig->n_cells = r->n_cells;
    for (size_t k = 0; k < N_OUTCOMES; k++)
        f->categories[k] = (struct kick_figure_category){
            .value = outcomes[k].value, .label = outcomes[k].label,
            .color = R->sweep_palette(k), .always = outcomes[k].always};
    /* A yes/no measure's: yes in walking's colour, no in a fall's. */
    f->yes_no[0] = (struct kick_figure_category){.value = 1, .label = "yes",
                                                 .color = R->sweep_palette(0), .always = 1};
    f->yes_no[1] = (struct kick_figure_category){.value = 0, .label = "no",
                                                 .color = R->sweep_palette(1), .always = 1};

    /* No gait: from how many starts (sweep.h), or from the cell's own state */
    if (r->start == KICK_SWEEP_START_FIXPOINT) {
        struct kick_sweep_search s;
        kick_sweep_search_summary(r, &s);
        if (s.none_min == s.none_max)
            snprintf(f->no_gait, sizeof f->no_gait, "no gait found from %d start%s",
                     s.none_max, s.none_max == 1 ? "" : "s");
        else
            snprintf(f->no_gait, sizeof f->no_gait, "no gait found from %d to %d starts",
                     s.none_min, s.none_max);
    } else {
        snprintf(f->no_gait, sizeof f->no_gait, "no gait found from the cell's state");
    }
    struct kick_figure_mark gait;
    const int have_gait = gait_point(f, r, base, &gait) == 0;
    /* sweep.against: its values, the x of the other measures' lines */
    if (r->against > 0) {
        if (r->axis[1].count > KICK_FIGURE_MAX_SERIES) {
            snprintf(err, errlen, "sweep.against draws a line for each value of y: at most %d",
                     KICK_FIGURE_MAX_SERIES);
            return -1;
        }
        const enum kick_measure am = (enum kick_measure)(r->against - 1);
        f->against = malloc(r->n_cells * sizeof *f->against);
        if (!f->against) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        const double size =
            measure_label(f->against_label, sizeof f->against_label, kick_measure_info(am), base);
        for (size_t i = 0; i < r->n_cells; i++)
            f->against[i] = r->cells[i].status != KICK_CELL_DONE ? NAN
                                                                 : kick_sweep_value(r, i, am) / size;
    }
    /* every measure listed, a panel each, in the lesson's order (not the
     * one the others are drawn against) */
    for (int k = 0; k < r->n_measures && k < KICK_FIGURE_MAX_PANELS; k++) {
        if (!kick_measure_info(r->measure[k]) || 1 + (int)r->measure[k] == r->against)
            continue;
        if (describe_panel(f, fig->n_panels, r, r->measure[k], base, have_gait ? &gait : NULL,
                           err, errlen))
            return -1;
        fig->n_panels++;
    }
    return 0;
}

struct kick_sweep_figure *kick_sweep_figure_new(const struct kick_render_module *R,
                                                const struct kick_sweep_result *r,
                                                const struct kick_params *base,
                                                const char *title, char *err, size_t errlen)
{
    if (!R) {
        snprintf(err, errlen, "this build has no renderer");
        return NULL;
    }
    struct kick_sweep_figure *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    if (describe(f, R, r, base, title, err, errlen)) {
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
    for (size_t k = 0; k < KICK_FIGURE_MAX_PANELS; k++) {
        free(f->store[k].values);
        free(f->store[k].why);
        free(f->store[k].points);
    }
    free(f->against);
    free(f->axis_value[0]);
    free(f->axis_value[1]);
    free(f);
}

int kick_sweep_figure_png(const struct kick_render_module *R, const struct kick_sweep_result *r,
                          const struct kick_params *base, const char *title, const char *dir,
                          char *err, size_t errlen)
{
    if (!R) {
        snprintf(err, errlen, "this build has no renderer");
        return 1;
    }
    struct kick_sweep_figure *f = kick_sweep_figure_new(R, r, base, title, err, errlen);
    if (!f)
        return -1;
    int rc = R->sweep_png(&f->fig, dir, err, errlen);
    kick_sweep_figure_free(f);
    return rc ? -1 : 0;
}
