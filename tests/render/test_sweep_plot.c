#define _XOPEN_SOURCE 700 /* nftw */
/* test_sweep_plot.c - sweep.png from hand-made sweep results (headless).
 *
 * Each test builds a small kick_sweep_result by hand, describes it the way
 * `kick sweep` does (figure/sweep_figure.c), draws sweep.png from that
 * description into a temporary folder, reads the file back and checks
 * pixels where the layout puts things: the heatmap cells of the largest and smallest values in the
 * colour map's end colours, undefined cells grey, the best cell's outline,
 * the paper's point at the pixel (0.1 m, 10 rad/s) maps to, outcome cells in
 * their categories' colours, a one-axis sweep's line through the pixels its
 * values map to, bars, the branches of a bifurcation diagram, the size.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <ftw.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../core/common.h"
#include "analysis/fixpoint.h"
#include "analysis/sweep.h"
#include "figure/sweep_figure.h"
#include "media/png.h"
#include "render/plot.h"
#include "render/module.h"
#include "render/render.h"
#include "render/scene.h"
#include "render/sweep_plot.h"
#include "render/theme.h"

#include "picture.h"

/* ---- helpers ------------------------------------------------------- */

#define assert_color(pic, x, y, col, tol)                                                      \
    do {                                                                                       \
        const uint8_t *px_ = at((pic), (x), (y));                                              \
        if (!near_color(px_, (col), (tol)))                                                    \
            fail_msg("pixel (%.1f, %.1f) is #%02x%02x%02x, expected #%02x%02x%02x", (x), (y), \
                     px_[0], px_[1], px_[2], (col).r, (col).g, (col).b);                       \
    } while (0)

/* R's picture described as `kick sweep` describes it (free with
 * kick_sweep_figure_free). */
static struct kick_sweep_figure *describe(const struct kick_sweep_result *r,
                                          const struct kick_params *base)
{
    char err[512];
    struct kick_sweep_figure *f = kick_sweep_figure_new(&kick_render_module_table, r, base,
                                                        "A sweep for the test", err, sizeof err);
    if (!f)
        fail_msg("kick_sweep_figure_new: %s", err);
    return f;
}

/* Draws F into a fresh folder and reads sweep.png back. */
static void draw(const struct kick_figure *F, struct picture *pic)
{
    char dir[] = "/tmp/kick-test-sweep-plot-XXXXXX", err[512];
    assert_non_null(mkdtemp(dir));
    if (kick_sweep_plot_png(F, dir, err, sizeof err))
        fail_msg("kick_sweep_plot_png: %s", err);
    read_back(dir, "sweep.png", pic);
}

/* Undefined cell I of panel K in its reason's colour: most of its pixels
 * the reason's fill, and a hatched reason's lines crossing it (an
 * unhatched one has none). */
static void assert_reason_cell(const struct picture *pic, const struct kick_sweep_plot_layout *L,
                               const struct kick_figure *F, size_t k, size_t i)
{
    const struct kick_figure_panel *p = &F->panels[k];
    assert_non_null(p->why);
    assert_true(p->why[i] < p->n_reasons);
    const struct kick_figure_reason *w = &p->reasons[p->why[i]];
    const struct kick_rect c = kick_sweep_plot_cell(L, F, i);
    long fill = 0, hatch = 0, n = 0;
    for (double y = c.y + 2; y < c.y + c.h - 2; y += 1)
        for (double x = c.x + 2; x < c.x + c.w - 2; x += 1, n++) {
            const uint8_t *px = at(pic, x, y);
            fill += near_color(px, w->color, 3);
            hatch += near_color(px, kick_sweep_plot_hatch_color(), 50);
        }
    if (!(n > 0 && fill > n / 3 && (w->hatch ? hatch > n / 30 : hatch == 0)))
        fail_msg("cell %zu (%s): %ld of %ld pixels its fill, %ld hatched", i, w->label, fill, n,
                 hatch);
}

static void layout(const struct kick_figure *F, struct kick_sweep_plot_layout *L)
{
    char err[512];
    if (kick_sweep_plot_layout(F, L, err, sizeof err))
        fail_msg("kick_sweep_plot_layout: %s", err);
}

static void numeric_axis(struct kick_sweep_grid_axis *a, const char *key, double from, double to,
                         int count)
{
    snprintf(a->key, sizeof a->key, "%s", key);
    a->numeric = 1;
    a->count = count;
    a->value = malloc(count * sizeof *a->value);
    a->text = calloc(count, sizeof *a->text);
    assert_non_null(a->value);
    assert_non_null(a->text);
    for (int i = 0; i < count; i++) {
        char buf[64];
        a->value[i] = count > 1 ? from + i * (to - from) / (count - 1) : from;
        snprintf(buf, sizeof buf, "%.15g", a->value[i]);
        a->text[i] = strdup(buf);
    }
}

static void choice_axis(struct kick_sweep_grid_axis *a, const char *key, const char *const *words,
                        int count)
{
    snprintf(a->key, sizeof a->key, "%s", key);
    a->numeric = 0;
    a->count = count;
    a->value = malloc(count * sizeof *a->value);
    a->text = calloc(count, sizeof *a->text);
    assert_non_null(a->value);
    assert_non_null(a->text);
    for (int i = 0; i < count; i++) {
        a->value[i] = NAN;
        a->text[i] = strdup(words[i]);
    }
}

static void single_y(struct kick_sweep_grid_axis *a)
{
    snprintf(a->key, sizeof a->key, "%s", "");
    a->numeric = 1;
    a->count = 1;
    a->value = calloc(1, sizeof *a->value);
    a->text = calloc(1, sizeof *a->text);
    a->text[0] = strdup("");
}

/* Cells of a result whose axes are set: every one walking, its measures 0. */
static void cells(struct kick_sweep_result *r, enum kick_measure m)
{
    r->n_measures = 1;
    r->measure[0] = m;
    r->n_cells = (size_t)r->axis[0].count * (size_t)r->axis[1].count;
    r->cells = calloc(r->n_cells, sizeof *r->cells);
    assert_non_null(r->cells);
    for (size_t i = 0; i < r->n_cells; i++) {
        r->cells[i].status = KICK_CELL_DONE;
        r->cells[i].outcome = KICK_OUTCOME_WALKING;
        r->cells[i].steps = 30;
    }
    snprintf(r->run, sizeof r->run, "figure3");
}

static void base_params(struct kick_params *p, int w, int h)
{
    paper_biped(p);
    p->actuation.profile = KICK_PROFILE_SINE;
    p->render.width = w;
    p->render.height = h;
}

/* A point well inside cell I (clear of its outline and of a value written
 * in its middle). */
static void inside_cell(const struct kick_sweep_plot_layout *L, const struct kick_figure *F,
                        size_t i, double *x, double *y)
{
    struct kick_rect c = kick_sweep_plot_cell(L, F, i);
    *x = c.x + 0.22 * c.w;
    *y = c.y + 0.22 * c.h;
}

/* ---- heatmaps ------------------------------------------------------ */

/* The paper's axes, 10 x 10, speed rising with amplitude and falling with
 * omega; one cell not computed, one without a strike. */
static void test_heatmap(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 2;
    numeric_axis(&r.axis[0], "actuation.amplitude", 0.02, 0.2, 10);
    numeric_axis(&r.axis[1], "actuation.omega", 2, 20, 10);
    cells(&r, KICK_MEASURE_SPEED);
    const size_t nx = 10;
    for (size_t i = 0; i < r.n_cells; i++)
        r.cells[i].speed = 0.5 + 2.0 * (double)(i % nx) - 0.1 * (double)(i / nx);
    const size_t i_max = 9, i_min = 90; /* (0.2, 2) and (0.02, 20) */
    const size_t i_pending = 55, i_nan = 23;
    r.cells[i_pending].status = KICK_CELL_PENDING;
    r.cells[i_nan].speed = NAN; /* it fell before its first strike */
    r.cells[i_nan].outcome = KICK_OUTCOME_FELL;
    r.cells[i_nan].steps = 0;
    struct kick_params base;
    base_params(&base, 1920, 1080);
    assert_int_equal(kick_sweep_best(&r), i_max);

    struct kick_sweep_plot_layout L;
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    layout(F, &L);
    assert_int_equal(L.kind, KICK_SWEEP_PLOT_HEATMAP);
    assert_near(L.hi, r.cells[i_max].speed, 1e-12);
    assert_near(L.lo, r.cells[i_min].speed, 1e-12);
    struct picture pic;
    draw(F, &pic);
    assert_int_equal(pic.w, 1920);
    assert_int_equal(pic.h, 1080);

    double x, y;
    inside_cell(&L, F, i_max, &x, &y);
    assert_color(&pic, x, y, kick_sweep_plot_colormap(1.0), 1);
    inside_cell(&L, F, i_min, &x, &y);
    assert_color(&pic, x, y, kick_sweep_plot_colormap(0.0), 1);
    /* Undefined cells in their reasons' greys: a run without a strike
     * (hatched), a cell not computed (plain). */
    assert_reason_cell(&pic, &L, F, 0, i_nan);
    assert_reason_cell(&pic, &L, F, 0, i_pending);
    assert_int_equal(F->panels[0].why[i_nan], 1);     /* fell before its first strike */
    assert_int_equal(F->panels[0].why[i_pending], 4); /* not computed */
    /* A cell in between has the colour its value maps to. */
    inside_cell(&L, F, 34, &x, &y);
    assert_color(&pic, x, y, kick_sweep_plot_value_color(&L, r.cells[34].speed), 1);

    /* The best cell's outline: dark on its left edge, halfway up, and the
     * cell's own colour a little further in. */
    struct kick_rect c = kick_sweep_plot_cell(&L, F, i_max);
    int dark = 0;
    for (double dx = -3; dx <= 3; dx += 1)
        dark |= near_color(at(&pic, c.x + dx, c.y + 0.5 * c.h), kick_sweep_plot_mark_color(), 40);
    assert_true(dark);
    assert_color(&pic, c.x + 0.15 * c.w, c.y + 0.5 * c.h, kick_sweep_plot_colormap(1.0), 1);
    /* No other cell is outlined: the edge of its neighbour below is not dark. */
    struct kick_rect c2 = kick_sweep_plot_cell(&L, F, i_max + nx);
    for (double dx = -3; dx <= 3; dx += 1)
        assert_false(near_color(at(&pic, c2.x + dx, c2.y + 0.5 * c2.h),
                                kick_sweep_plot_mark_color(), 40));

    /* The paper's point: the centre of its cross is where (0.1, 10) maps to,
     * in the middle of cell (4, 4); its ring is dark, a little beyond it
     * white. */
    double px, py;
    kick_plot_project(&L.plot, 0.1, 10.0, &px, &py);
    struct kick_rect pc = kick_sweep_plot_cell(&L, F, 4 + 4 * nx);
    assert_near(px, pc.x + 0.5 * pc.w, 1.0);
    assert_near(py, pc.y + 0.5 * pc.h, 1.0);
    assert_color(&pic, px, py, kick_sweep_plot_mark_color(), 40);
    /* (the ring: dark from 11 to 14 px, white to 16.5 px, at this size) */
    assert_color(&pic, px + 12.5 * L.s, py, kick_sweep_plot_mark_color(), 40);
    assert_color(&pic, px, py - 12.5 * L.s, kick_sweep_plot_mark_color(), 40);
    assert_color(&pic, px + 15.3 * L.s, py, ((struct kick_color){255, 255, 255, 255}), 40);
    /* ... and the cell around it keeps its colour. */
    assert_color(&pic, pc.x + 0.1 * pc.w, pc.y + 0.15 * pc.h,
                 kick_sweep_plot_value_color(&L, r.cells[4 + 4 * nx].speed), 1);

    /* The colour bar runs from the top colour to the bottom one (3 px in,
     * clear of its frame, where the gradient has hardly moved). */
    assert_true(L.colorbar.w > 0 && L.colorbar.h > 100);
    assert_color(&pic, L.colorbar.x + 0.5 * L.colorbar.w, L.colorbar.y + 3,
                 kick_sweep_plot_colormap(1.0), 6);
    assert_color(&pic, L.colorbar.x + 0.5 * L.colorbar.w, L.colorbar.y + L.colorbar.h - 4,
                 kick_sweep_plot_colormap(0.0), 6);
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* Without both of the paper's keys as axes, no marker; a smaller picture. */
static void test_heatmap_no_paper_small(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 2;
    numeric_axis(&r.axis[0], "actuation.amplitude", 0.02, 0.2, 10);
    numeric_axis(&r.axis[1], "run.dphi1", -2.6, -1.8, 10);
    cells(&r, KICK_MEASURE_STEPS);
    for (size_t i = 0; i < r.n_cells; i++)
        r.cells[i].steps = (int)(i % 7);
    struct kick_params base;
    base_params(&base, 960, 540);
    struct kick_sweep_plot_layout L;
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    layout(F, &L);
    struct picture pic;
    draw(F, &pic);
    assert_int_equal(pic.w, 960);
    assert_int_equal(pic.h, 540);
    /* Where a marker would stand, at the cell centre's amplitude 0.1, only
     * the cell's colour around the middle (its value is written there). */
    const size_t i = 4 + 4 * 10;
    double px, py;
    kick_plot_project(&L.plot, 0.1, r.axis[1].value[4], &px, &py);
    struct kick_color cc = kick_sweep_plot_value_color(&L, r.cells[i].steps);
    const double d = 14 * L.s;
    assert_color(&pic, px + d, py, cc, 1);
    assert_color(&pic, px - d, py, cc, 1);
    assert_color(&pic, px, py + d, cc, 1);
    assert_color(&pic, px, py - d, cc, 1);
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* Outcome: categories in their colours over a choice axis, no best cell. */
static void test_heatmap_outcome(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 2;
    static const char *const legs[3] = {"both", "stance", "swing"};
    choice_axis(&r.axis[0], "actuation.legs", legs, 3);
    numeric_axis(&r.axis[1], "actuation.delay", 0, 0.2, 3);
    cells(&r, KICK_MEASURE_OUTCOME);
    r.cells[1].outcome = KICK_OUTCOME_FELL;
    r.cells[2].outcome = KICK_OUTCOME_DOUBLE_SUPPORT;
    r.cells[3].outcome = KICK_OUTCOME_SOLVER_FAILED;
    r.cells[4].status = KICK_CELL_NO_GAIT;
    r.cells[5].status = KICK_CELL_INVALID;
    r.cells[6].status = KICK_CELL_PENDING;
    assert_int_equal(kick_sweep_best(&r), (size_t)-1);
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_plot_layout L;
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    layout(F, &L);
    assert_int_equal(L.colorbar.w, 0);
    struct picture pic;
    draw(F, &pic);
    /* Runs in their outcome's colour; no run (no gait, settings refused,
     * not computed) undefined, with the reason's grey and hatching. */
    for (size_t i = 0; i < 4; i++) {
        double x, y;
        struct kick_rect c = kick_sweep_plot_cell(&L, F, i);
        x = c.x + 0.5 * c.w;
        y = c.y + 0.5 * c.h;
        assert_color(&pic, x, y,
                     kick_sweep_plot_category_color(&F->panels[0],
                                                    kick_sweep_value(&r, i, r.measure[0])),
                     1);
    }
    for (size_t i = 4; i < 7; i++)
        assert_reason_cell(&pic, &L, F, 0, i);
    assert_int_equal(F->panels[0].why[4], 0); /* no gait */
    assert_int_equal(F->panels[0].why[5], 3); /* invalid settings */
    assert_int_equal(F->panels[0].why[6], 4); /* not computed */
    assert_int_not_equal(F->panels[0].reasons[0].hatch, F->panels[0].reasons[3].hatch);
    /* The columns go both, stance, swing from left to right. */
    assert_true(kick_sweep_plot_cell(&L, F, 0).x < kick_sweep_plot_cell(&L, F, 1).x);
    assert_true(kick_sweep_plot_cell(&L, F, 1).x < kick_sweep_plot_cell(&L, F, 2).x);
    /* The first row (delay 0) is at the bottom. */
    assert_true(kick_sweep_plot_cell(&L, F, 0).y > kick_sweep_plot_cell(&L, F, 3).y);
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* The pixels of panel rectangle P near colour C. */
static long count_near(const struct picture *pic, struct kick_rect P, struct kick_color c, int tol)
{
    long n = 0;
    for (double y = P.y; y < P.y + P.h; y += 1)
        for (double x = P.x; x < P.x + P.w; x += 1)
            n += near_color(at(pic, x, y), c, tol);
    return n;
}

/* A measure that is the same in every cell (lesson 5's steps, 30 in every
 * cell that ran) is written beside the map, not drawn on a colour bar of a
 * made-up range (27 to 33); a yes/no measure (settled) gets two colours,
 * yes and no, with their counts, not a colour bar from 0 to 1. */
static void test_constant_written_yes_no_two_colours(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 2;
    numeric_axis(&r.axis[0], "run.dphi1", -0.38, -0.34, 9);
    numeric_axis(&r.axis[1], "run.dphi2", 0.2, 0.5, 7);
    cells(&r, KICK_MEASURE_STEPS); /* 30 in every cell */
    r.cells[3].status = KICK_CELL_NO_GAIT;
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    struct kick_sweep_plot_layout L;
    layout(F, &L);
    assert_int_equal(L.colorbar.w, 0);
    struct picture pic;
    draw(F, &pic);
    /* Right of the map: none of the map's ends (a bar has both), the
     * cells' colour as the written value's swatch. */
    struct kick_rect panel = {L.plot.area.x + L.plot.area.w + 20, L.plot.area.y,
                              pic.w - (L.plot.area.x + L.plot.area.w + 20), L.plot.area.h};
    double x, y;
    inside_cell(&L, F, 0, &x, &y);
    const uint8_t *cell = at(&pic, x, y);
    struct kick_color cc = {cell[0], cell[1], cell[2], 255};
    long low = count_near(&pic, panel, kick_sweep_plot_colormap(0.0), 2);
    long high = count_near(&pic, panel, kick_sweep_plot_colormap(1.0), 2);
    long swatch = count_near(&pic, panel, cc, 1);
    if (!(low < 20 && high < 20 && swatch > 100))
        fail_msg("beside a constant map: %ld px of the map's low end, %ld of its high, %ld of the "
                 "cells' colour", low, high, swatch);
    free(pic.rgb);
    kick_sweep_figure_free(sf);

    /* settled: 1 in the left half of the cells, 0 elsewhere */
    r.measure[0] = KICK_MEASURE_SETTLED;
    for (size_t i = 0; i < r.n_cells; i++)
        r.cells[i].settled = (i % 9) < 4 ? 1 : 0;
    sf = describe(&r, &base);
    F = kick_sweep_figure_get(sf);
    assert_int_equal(F->panels[0].n_categories, 2);
    layout(F, &L);
    assert_int_equal(L.colorbar.w, 0);
    draw(F, &pic);
    const struct kick_color yes = kick_sweep_plot_palette(0), no = kick_sweep_plot_palette(1);
    inside_cell(&L, F, 0, &x, &y);
    assert_color(&pic, x, y, yes, 1);
    inside_cell(&L, F, 6, &x, &y);
    assert_color(&pic, x, y, no, 1);
    panel = (struct kick_rect){L.plot.area.x + L.plot.area.w + 20, L.plot.area.y,
                               pic.w - (L.plot.area.x + L.plot.area.w + 20), L.plot.area.h};
    if (!(count_near(&pic, panel, yes, 1) > 100 && count_near(&pic, panel, no, 1) > 100 &&
          count_near(&pic, panel, kick_sweep_plot_colormap(1.0), 2) < 20))
        fail_msg("the settled panel's legend is not two swatches");
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* ---- one axis ------------------------------------------------------ */

static void test_line(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 1;
    numeric_axis(&r.axis[0], "run.dphi1", -2.6, -1.8, 9);
    single_y(&r.axis[1]);
    cells(&r, KICK_MEASURE_STEP_LENGTH);
    const double v[9] = {0.2, 0.25, 0.3, 0.34, 0.37, 0.39, 0.4, 0.38, NAN};
    for (size_t i = 0; i < 9; i++)
        r.cells[i].step_length = v[i];
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_plot_layout L;
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    layout(F, &L);
    assert_int_equal(L.kind, KICK_SWEEP_PLOT_LINE);
    struct picture pic;
    draw(F, &pic);
    for (int i = 0; i < 8; i++) {
        double px, py, qx, qy;
        kick_plot_project(&L.plot, r.axis[0].value[i], v[i], &px, &py);
        assert_true(px > L.plot.area.x && px < L.plot.area.x + L.plot.area.w);
        assert_true(py > L.plot.area.y && py < L.plot.area.y + L.plot.area.h);
        assert_color(&pic, px, py, th->color.hip, 8);
        if (i + 1 < 8) {
            /* The line between two markers. */
            kick_plot_project(&L.plot, r.axis[0].value[i + 1], v[i + 1], &qx, &qy);
            assert_color(&pic, 0.5 * (px + qx), 0.5 * (py + qy), th->color.hip, 24);
        }
    }
    /* The best (longest step) marked by a dark ring. */
    assert_int_equal(kick_sweep_best(&r), 6);
    double bx, by;
    kick_plot_project(&L.plot, r.axis[0].value[6], v[6], &bx, &by);
    int dark = 0;
    for (double dy = 10; dy <= 16; dy += 1)
        dark |= near_color(at(&pic, bx, by - dy * L.s), kick_sweep_plot_mark_color(), 50);
    assert_true(dark);
    /* No line past the undefined last value: halfway to where it would be
     * is background. */
    double ux, uy;
    kick_plot_project(&L.plot, r.axis[0].value[8], v[7], &ux, &uy);
    double mx, my;
    kick_plot_project(&L.plot, r.axis[0].value[7], v[7], &mx, &my);
    assert_color(&pic, 0.5 * (mx + ux), my, th->color.background, 24);
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* A line plot's cells without a value are columns of their reason's shade
 * (not dots at a value's height), a first strike that needed double support
 * has a reason of its own, the best beside them says it is where the values
 * end, and sweep.target's band is shaded and counts its cells. */
static void test_line_reasons_and_band(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 1;
    numeric_axis(&r.axis[0], "run.dphi1", -2.6, -1.8, 9);
    single_y(&r.axis[1]);
    cells(&r, KICK_MEASURE_STEP_LENGTH);
    const double v[9] = {NAN, NAN, 0.3, 0.34, 0.37, 0.39, 0.4, NAN, NAN};
    for (size_t i = 0; i < 9; i++) {
        r.cells[i].step_length = v[i];
        if (isnan(v[i])) {
            r.cells[i].steps = 0;
            r.cells[i].outcome = i < 2 ? KICK_OUTCOME_FELL : KICK_OUTCOME_DOUBLE_SUPPORT;
        }
    }
    r.target = 1 + KICK_MEASURE_STEP_LENGTH;
    r.target_lo = 0.29;
    r.target_hi = 0.35;
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_plot_layout L;
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    const struct kick_figure_panel *P = &F->panels[0];
    layout(F, &L);
    assert_int_equal(L.kind, KICK_SWEEP_PLOT_LINE);
    assert_string_equal(P->reasons[P->why[0]].label, "fell before its first strike");
    assert_non_null(strstr(P->reasons[P->why[8]].label, "double support"));
    assert_true(P->why[0] != P->why[8]);
    assert_true(P->band_lo == 0.29 && P->band_hi == 0.35);
    assert_non_null(strstr(P->band_legend, "2 cells in it"));
    int said = 0;
    for (size_t k = 0; k < P->n_marks; k++)
        if (P->marks[k].kind == KICK_MARK_BEST)
            said = strstr(P->marks[k].label, "where the cells with a value end") != NULL;
    assert_true(said);
    struct picture pic;
    draw(F, &pic);
    /* the columns: the plot's full height shaded, low and high, each reason
     * its own shade, no dot at the bottom that reads as a value */
    const double mid_y = L.plot.area.y + 0.3 * L.plot.area.h; /* above the band, below labels */
    double x0, x8, py;
    kick_plot_project(&L.plot, r.axis[0].value[0], 0, &x0, &py);
    kick_plot_project(&L.plot, r.axis[0].value[8], 0, &x8, &py);
    const uint8_t *a = at(&pic, x0, mid_y), *b = at(&pic, x8, mid_y);
    assert_false(near_color(a, th->color.background, 6));
    assert_false(near_color(b, th->color.background, 6));
    print_message("columns #%02x%02x%02x and #%02x%02x%02x\n", a[0], a[1], a[2], b[0], b[1], b[2]);
    assert_false(near_color(a, (struct kick_color){b[0], b[1], b[2], 255}, 6));
    assert_true(near_color(at(&pic, x0, L.plot.area.y + 0.03 * L.plot.area.h),
                           (struct kick_color){a[0], a[1], a[2], 255}, 2));
    assert_true(near_color(at(&pic, x0, L.plot.area.y + 0.3 * L.plot.area.h),
                           (struct kick_color){a[0], a[1], a[2], 255}, 2));
    /* the band: between two markers, at a value inside it, not background */
    double bx, by, cx;
    kick_plot_project(&L.plot, r.axis[0].value[4], 0.32, &bx, &by);
    kick_plot_project(&L.plot, r.axis[0].value[5], 0.32, &cx, &by);
    const uint8_t *band = at(&pic, 0.5 * (bx + cx), by);
    assert_false(near_color(band, th->color.background, 6));
    double ox, oy;
    kick_plot_project(&L.plot, r.axis[0].value[4], 0.25, &ox, &oy); /* below the band */
    assert_false(near_color(at(&pic, 0.5 * (ox + cx), oy),
                            (struct kick_color){band[0], band[1], band[2], 255}, 6));
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* sweep.against: the measures against another, one line per value of the
 * second axis (lesson 8's cost of transport against speed for both
 * timings), and no panel of the measure they are drawn against. */
static void test_against(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 2;
    numeric_axis(&r.axis[0], "pushoff.impulse", 0.01, 0.04, 4);
    static const char *const timing[2] = {"before", "after"};
    choice_axis(&r.axis[1], "pushoff.timing", timing, 2);
    cells(&r, KICK_MEASURE_COST_OF_TRANSPORT);
    r.n_measures = 2;
    r.measure[1] = KICK_MEASURE_SPEED;
    r.against = 1 + KICK_MEASURE_SPEED;
    for (size_t i = 0; i < 8; i++) {
        r.cells[i].speed = 0.05 + 0.02 * (double)(i % 4);
        r.cells[i].cost_of_transport = (i < 4 ? 1.0 : 3.7) * 0.001 * (double)(1 + i % 4);
    }
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_plot_layout L;
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    assert_int_equal(F->n_panels, 1);
    const struct kick_figure_panel *P = &F->panels[0];
    assert_int_equal(P->kind, KICK_SWEEP_PLOT_LINE);
    assert_int_equal(P->n_series, 2);
    assert_string_equal(P->series[1].name, "timing = after");
    assert_non_null(strstr(P->xlabel, "speed"));
    for (size_t k = 0; k < 4; k++) {
        assert_true(P->series[1].x[k] == r.cells[4 + k].speed);
        assert_true(P->series[1].v[k] == r.cells[4 + k].cost_of_transport);
    }
    layout(F, &L);
    struct picture pic;
    draw(F, &pic);
    double px, py;
    kick_plot_project(&L.plot, r.cells[7].speed, r.cells[7].cost_of_transport, &px, &py);
    assert_color(&pic, px, py, kick_sweep_plot_palette(1), 30);
    kick_plot_project(&L.plot, r.cells[3].speed, r.cells[3].cost_of_transport, &px, &py);
    assert_color(&pic, px, py, kick_render_theme()->color.hip, 30);
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

static void test_bars(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 1;
    static const char *const legs[3] = {"both", "stance", "swing"};
    choice_axis(&r.axis[0], "actuation.legs", legs, 3);
    single_y(&r.axis[1]);
    cells(&r, KICK_MEASURE_COST_OF_TRANSPORT);
    r.cells[0].cost_of_transport = 0.3;
    r.cells[1].cost_of_transport = 0.1;
    r.cells[2].cost_of_transport = 0.2;
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_plot_layout L;
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    layout(F, &L);
    assert_int_equal(L.kind, KICK_SWEEP_PLOT_BARS);
    struct picture pic;
    draw(F, &pic);
    for (int i = 0; i < 3; i++) {
        double px, py0, py1, tmp;
        kick_plot_project(&L.plot, i, 0.0, &px, &py0);
        kick_plot_project(&L.plot, i, r.cells[i].cost_of_transport, &tmp, &py1);
        /* The bar's middle, and above its top the background. */
        assert_color(&pic, px + 20 * L.s, 0.5 * (py0 + py1), th->color.hip, 2);
        assert_color(&pic, px + 20 * L.s, py1 - 40 * L.s, th->color.background, 2);
    }
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* Period two past the middle of the slope: two branches, nothing between. */
static void test_bifurcation(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 1;
    numeric_axis(&r.axis[0], "model.slope", 0.009, 0.019, 11);
    single_y(&r.axis[1]);
    cells(&r, KICK_MEASURE_ALPHA);
    for (size_t i = 0; i < r.n_cells; i++) {
        struct kick_sweep_cell *c = &r.cells[i];
        c->n_alpha = KICK_SWEEP_ALPHA;
        double mid = 0.2 + 0.002 * (double)i, split = i >= 6 ? 0.004 * (double)(i - 5) : 0;
        for (int k = 0; k < KICK_SWEEP_ALPHA; k++)
            c->alpha[k] = mid + (k % 2 ? split : -split);
    }
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_plot_layout L;
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    layout(F, &L);
    assert_int_equal(L.kind, KICK_SWEEP_PLOT_BIFURCATION);
    struct picture pic;
    draw(F, &pic);
    for (size_t i = 0; i < r.n_cells; i++) {
        double x = r.axis[0].value[i], px, py;
        for (int k = 0; k < 2; k++) {
            kick_plot_project(&L.plot, x, r.cells[i].alpha[k], &px, &py);
            assert_color(&pic, px, py, th->color.hip, 8);
        }
        if (i >= 8) {
            /* (a grid line may pass there: light grey, far from the dots) */
            kick_plot_project(&L.plot, x, 0.2 + 0.002 * (double)i, &px, &py);
            assert_color(&pic, px, py, th->color.background, 30);
        }
    }
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* ---- several measures, marks, colours -------------------------------- */

/* Every listed measure is drawn, a panel each: two measures of a two-axis
 * grid side by side, each cell in each panel the colour of its own value
 * in that panel's colour map. */
static void test_every_measure_a_panel(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 2;
    numeric_axis(&r.axis[0], "actuation.delay", 0, 0.5, 6);
    numeric_axis(&r.axis[1], "actuation.amplitude", 0.02, 0.1, 5);
    cells(&r, KICK_MEASURE_SPEED);
    r.n_measures = 2;
    r.measure[1] = KICK_MEASURE_COST_OF_TRANSPORT;
    for (size_t i = 0; i < r.n_cells; i++) {
        r.cells[i].speed = 0.1 + 0.01 * (double)i;           /* rises along the cells */
        r.cells[i].cost_of_transport = 1.0 - 0.02 * (double)i; /* falls */
    }
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    assert_int_equal(F->n_panels, 2);
    struct kick_sweep_plot_layout L0, L1;
    char err[256];
    assert_int_equal(kick_sweep_plot_panel_layout(F, 0, &L0, err, sizeof err), 0);
    assert_int_equal(kick_sweep_plot_panel_layout(F, 1, &L1, err, sizeof err), 0);
    assert_true(L1.body.x >= L0.body.x + L0.body.w); /* side by side */
    assert_near(L1.body.y, L0.body.y, 0.5);
    struct picture pic;
    draw(F, &pic);
    const size_t probe[] = {0, 7, 29};
    for (size_t k = 0; k < 3; k++) {
        double x, y;
        const size_t i = probe[k];
        inside_cell(&L0, F, i, &x, &y);
        assert_color(&pic, x, y, kick_sweep_plot_value_color(&L0, r.cells[i].speed), 1);
        inside_cell(&L1, F, i, &x, &y);
        assert_color(&pic, x, y, kick_sweep_plot_value_color(&L1, r.cells[i].cost_of_transport),
                     1);
    }
    /* the first cell is slowest (bottom of panel 0's map) and dearest (top
     * of panel 1's) */
    double x, y;
    inside_cell(&L1, F, 0, &x, &y);
    assert_color(&pic, x, y, kick_sweep_plot_colormap(1.0), 1);
    free(pic.rgb);
    kick_sweep_figure_free(sf);

    /* One axis: the panels stacked, their x axes lined up. */
    kick_sweep_result_free(&r);
    memset(&r, 0, sizeof r);
    r.n_axes = 1;
    numeric_axis(&r.axis[0], "model.slope", 0.01, 0.02, 6);
    single_y(&r.axis[1]);
    cells(&r, KICK_MEASURE_SPEED);
    r.n_measures = 2;
    r.measure[1] = KICK_MEASURE_STEPS;
    for (size_t i = 0; i < r.n_cells; i++) {
        r.cells[i].speed = 1000.0 * (double)i; /* wide tick labels on panel 0 */
        r.cells[i].steps = (int)i;
    }
    sf = describe(&r, &base);
    F = kick_sweep_figure_get(sf);
    assert_int_equal(kick_sweep_plot_panel_layout(F, 0, &L0, err, sizeof err), 0);
    assert_int_equal(kick_sweep_plot_panel_layout(F, 1, &L1, err, sizeof err), 0);
    assert_true(L1.body.y >= L0.body.y + L0.body.h); /* stacked */
    assert_near(L1.plot.area.x, L0.plot.area.x, 1e-9);
    assert_near(L1.plot.area.w, L0.plot.area.w, 1e-9);
    assert_int_equal(L1.kind, KICK_SWEEP_PLOT_LINE);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* "Best" only where it means something, saying best of what: a unique
 * cheapest cell is marked "lowest cost of transport"; when many cells
 * share the most steps (every one that survived the budget), none is. */
static void test_best_says_what_and_only_when_alone(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 2;
    numeric_axis(&r.axis[0], "run.dphi1", -0.3, -0.1, 5);
    numeric_axis(&r.axis[1], "actuation.amplitude", 0.02, 0.1, 4);
    cells(&r, KICK_MEASURE_COST_OF_TRANSPORT);
    r.n_measures = 2;
    r.measure[1] = KICK_MEASURE_STEPS;
    for (size_t i = 0; i < r.n_cells; i++) {
        r.cells[i].cost_of_transport = 0.5 + 0.01 * (double)((i * 7) % 20);
        r.cells[i].steps = i % 3 ? 30 : 4; /* 13 cells tie at 30 */
    }
    r.cells[13].cost_of_transport = 0.2;
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    int cot_best = 0, steps_best = 0;
    for (size_t k = 0; k < F->panels[0].n_marks; k++)
        if (F->panels[0].marks[k].kind == KICK_MARK_BEST) {
            cot_best = 1;
            assert_int_equal(F->panels[0].marks[k].cell, 13);
            assert_string_equal(F->panels[0].marks[k].label, "lowest cost of transport");
        }
    for (size_t k = 0; k < F->panels[1].n_marks; k++)
        steps_best |= F->panels[1].marks[k].kind == KICK_MARK_BEST;
    assert_true(cot_best);
    assert_false(steps_best);
    /* the picture outlines the cheapest cell, and no cell of the steps panel */
    struct kick_sweep_plot_layout L0, L1;
    char err[256];
    assert_int_equal(kick_sweep_plot_panel_layout(F, 0, &L0, err, sizeof err), 0);
    assert_int_equal(kick_sweep_plot_panel_layout(F, 1, &L1, err, sizeof err), 0);
    struct picture pic;
    draw(F, &pic);
    struct kick_rect c = kick_sweep_plot_cell(&L0, F, 13);
    int dark = 0;
    for (double dx = -3; dx <= 3; dx += 1)
        dark |= near_color(at(&pic, c.x + dx, c.y + 0.5 * c.h), kick_sweep_plot_mark_color(), 40);
    assert_true(dark);
    for (size_t i = 0; i < r.n_cells; i++) {
        struct kick_rect q = kick_sweep_plot_cell(&L1, F, i);
        if (q.x <= L1.plot.area.x + 2)
            continue; /* the axis line runs along the left column */
        assert_false(near_color(at(&pic, q.x, q.y + 0.5 * q.h), kick_sweep_plot_mark_color(),
                                40));
    }
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* A fixpoint sweep's cells without a gait say from how many starts they
 * were searched, and a best at an end of the grid says so (issue 31). */
static void test_no_gait_from_n_starts_and_best_at_the_edge(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 1;
    numeric_axis(&r.axis[0], "actuation.width", 0.1, 0.6, 6);
    single_y(&r.axis[1]);
    cells(&r, KICK_MEASURE_LAMBDA_MAX);
    r.start = KICK_SWEEP_START_FIXPOINT;
    for (size_t i = 0; i < r.n_cells; i++) {
        r.cells[i].lambda_max = 0.9 - 0.05 * (double)i; /* the best is the last */
        r.cells[i].gait = KICK_CELL_GAIT_RUN_STATE;
        r.cells[i].gait_starts = 1;
    }
    for (size_t i = 0; i < 2; i++) {
        r.cells[i].status = KICK_CELL_NO_GAIT;
        r.cells[i].gait = KICK_CELL_GAIT_NONE;
        r.cells[i].gait_starts = 2 + (int)i;
    }
    struct kick_params base;
    base_params(&base, 1920, 1080);
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure_panel *p = &kick_sweep_figure_get(sf)->panels[0];
    assert_string_equal(p->reasons[p->why[0]].label, "no gait found from 2 to 3 starts");
    int best = 0;
    for (size_t k = 0; k < p->n_marks; k++)
        if (p->marks[k].kind == KICK_MARK_BEST) {
            best = 1;
            assert_int_equal(p->marks[k].cell, 5);
            assert_string_equal(p->marks[k].label,
                                "most stable gait (smallest |\u03bb|), at the grid's edge");
        }
    assert_true(best);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* Outcome colours cannot be read as the colour map's values: each is at
 * least 90 apart in RGB from every colour of the map. */
static void test_outcome_colours_are_not_on_the_colour_map(void **state)
{
    (void)state;
    for (size_t k = 0; k < 6; k++) {
        const struct kick_color p = kick_sweep_plot_palette(k);
        double nearest = INFINITY;
        for (int j = 0; j <= 512; j++) {
            const struct kick_color v = kick_sweep_plot_colormap(j / 512.0);
            nearest = fmin(nearest, sqrt(pow(p.r - v.r, 2) + pow(p.g - v.g, 2)
                                         + pow(p.b - v.b, 2)));
        }
        if (nearest < 90)
            fail_msg("palette colour %zu (#%02x%02x%02x) is %.0f from the colour map", k, p.r,
                     p.g, p.b, nearest);
    }
}

/* A basin plot (axes of the run's initial state) marks the run's gait:
 * the simplest walker's, as kick fixpoint finds it, a diamond with a dark
 * dot at (dphi1*, dphi2*). */
static void test_basin_marks_the_gait(void **state)
{
    (void)state;
    struct kick_params base;
    simplest_walker(&base);
    base.render.width = 1280;
    base.render.height = 720;
    struct kick_fixpoint fp;
    assert_int_equal(kick_fixpoint_find(&base, NULL, &fp), 0);
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    r.n_axes = 2;
    numeric_axis(&r.axis[0], "run.dphi1", -0.3, -0.1, 9);
    numeric_axis(&r.axis[1], "run.dphi2", 0.1, 0.3, 9);
    cells(&r, KICK_MEASURE_STEPS);
    struct kick_sweep_figure *sf = describe(&r, &base);
    const struct kick_figure *F = kick_sweep_figure_get(sf);
    const struct kick_figure_mark *g = NULL;
    for (size_t k = 0; k < F->panels[0].n_marks; k++)
        if (F->panels[0].marks[k].kind == KICK_MARK_POINT
            && F->panels[0].marks[k].style == KICK_POINT_DIAMOND)
            g = &F->panels[0].marks[k];
    assert_non_null(g);
    assert_near(g->x, fp.dphi1, 1e-12);
    assert_near(g->y, fp.dphi2, 1e-12);
    assert_non_null(strstr(g->legend, "periodic gait"));
    assert_non_null(strstr(g->legend, "stable"));
    struct kick_sweep_plot_layout L;
    layout(F, &L);
    struct picture pic;
    draw(F, &pic);
    double px, py;
    kick_plot_project(&L.plot, fp.dphi1, fp.dphi2, &px, &py);
    const double R = 14 * L.s;
    assert_color(&pic, px, py, kick_sweep_plot_mark_color(), 40);          /* the dot */
    assert_color(&pic, px + 0.6 * R, py, ((struct kick_color){255, 255, 255, 255}), 40);
    assert_color(&pic, px, py - 1.15 * R - 1.5 * L.s, kick_sweep_plot_mark_color(), 60);
    free(pic.rgb);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
    /* not a basin (an axis of another key): no gait marked */
    memset(&r, 0, sizeof r);
    r.n_axes = 2;
    numeric_axis(&r.axis[0], "run.dphi1", -0.3, -0.1, 3);
    numeric_axis(&r.axis[1], "model.slope", 0.005, 0.01, 3);
    cells(&r, KICK_MEASURE_STEPS);
    sf = describe(&r, &base);
    F = kick_sweep_figure_get(sf);
    for (size_t k = 0; k < F->panels[0].n_marks; k++)
        assert_false(F->panels[0].marks[k].kind == KICK_MARK_POINT
                     && F->panels[0].marks[k].style == KICK_POINT_DIAMOND);
    kick_sweep_figure_free(sf);
    kick_sweep_result_free(&r);
}

/* A result without cells is refused with a message. */
static void test_refuses_empty(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    char err[256] = "";
    assert_null(kick_sweep_figure_new(&kick_render_module_table, &r, NULL, "t", err, sizeof err));
    assert_true(strlen(err) > 0);
    /* ... and a description without cells by the renderer. */
    struct kick_figure F = {.w = 640, .h = 360};
    err[0] = 0;
    assert_int_not_equal(kick_sweep_plot_png(&F, "/tmp", err, sizeof err), 0);
    assert_true(strlen(err) > 0);
    /* ... and a panel of a kind that is none of the table's, by its number. */
    static const double xs[2] = {1, 2}, vs[2] = {3, 4};
    struct kick_figure G = {.w = 640, .h = 360, .n_cells = 2, .n_panels = 1};
    G.x = (struct kick_figure_axis){KICK_FIGURE_AXIS_NUMERIC, "x", 2, xs, NULL};
    G.y = (struct kick_figure_axis){KICK_FIGURE_AXIS_NONE, NULL, 1, NULL, NULL};
    G.panels[0].kind = (enum kick_sweep_plot_kind)(KICK_SWEEP_PLOT_BIFURCATION + 1);
    G.panels[0].values = (struct kick_figure_values){.v = vs, .name = "v", .label = "v (m)"};
    struct kick_sweep_plot_layout L;
    assert_int_not_equal(kick_sweep_plot_layout(&G, &L, err, sizeof err), 0);
    assert_non_null(strstr(err, "panel 1 of the sweep picture is of no kind kick draws"));
    /* The same panel as a line plot is drawn. */
    G.panels[0].kind = KICK_SWEEP_PLOT_LINE;
    assert_int_equal(kick_sweep_plot_layout(&G, &L, err, sizeof err), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_heatmap),
        cmocka_unit_test(test_heatmap_no_paper_small),
        cmocka_unit_test(test_heatmap_outcome),
        cmocka_unit_test(test_constant_written_yes_no_two_colours),
        cmocka_unit_test(test_line),
        cmocka_unit_test(test_bars),
        cmocka_unit_test(test_bifurcation),
        cmocka_unit_test(test_every_measure_a_panel),
        cmocka_unit_test(test_best_says_what_and_only_when_alone),
        cmocka_unit_test(test_no_gait_from_n_starts_and_best_at_the_edge),
        cmocka_unit_test(test_outcome_colours_are_not_on_the_colour_map),
        cmocka_unit_test(test_basin_marks_the_gait),
        cmocka_unit_test(test_refuses_empty),
        cmocka_unit_test(test_line_reasons_and_band),
        cmocka_unit_test(test_against),
    };
    return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
