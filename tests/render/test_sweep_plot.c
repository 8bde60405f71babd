#define _XOPEN_SOURCE 700 /* nftw */
/* test_sweep_plot.c - sweep.png from hand-made sweep results (headless).
 *
 * Each test builds a small kick_sweep_result by hand, describes it the way
 * `kick sweep` does (cli/sweep_figure.c), draws sweep.png from that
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
#include "analysis/sweep.h"
#include "cli/sweep_figure.h"
#include "io/png.h"
#include "render/plot.h"
#include "render/render.h"
#include "render/scene.h"
#include "render/sweep_plot.h"
#include "render/theme.h"

/* ---- helpers ------------------------------------------------------- */

struct picture {
    int w, h;
    uint8_t *rgb;
};

static const uint8_t *at(const struct picture *p, double x, double y)
{
    int i = (int)floor(x), j = (int)floor(y);
    if (i < 0) i = 0;
    if (j < 0) j = 0;
    if (i >= p->w) i = p->w - 1;
    if (j >= p->h) j = p->h - 1;
    return p->rgb + ((size_t)j * p->w + i) * 3;
}

static int near_color(const uint8_t *px, struct kick_color c, int tol)
{
    return abs(px[0] - c.r) <= tol && abs(px[1] - c.g) <= tol && abs(px[2] - c.b) <= tol;
}

#define assert_color(pic, x, y, col, tol)                                                      \
    do {                                                                                       \
        const uint8_t *px_ = at((pic), (x), (y));                                              \
        if (!near_color(px_, (col), (tol)))                                                    \
            fail_msg("pixel (%.1f, %.1f) is #%02x%02x%02x, expected #%02x%02x%02x", (x), (y), \
                     px_[0], px_[1], px_[2], (col).r, (col).g, (col).b);                       \
    } while (0)

static int rm_entry(const char *path, const struct stat *st, int flag, struct FTW *f)
{
    (void)st;
    (void)flag;
    (void)f;
    return remove(path);
}

/* R's picture described as `kick sweep` describes it (free with
 * kick_sweep_figure_free). */
static struct kick_sweep_figure *describe(const struct kick_sweep_result *r,
                                          const struct kick_params *base)
{
    char err[512];
    struct kick_sweep_figure *f = kick_sweep_figure_new(r, base, "A sweep for the test", err,
                                                        sizeof err);
    if (!f)
        fail_msg("kick_sweep_figure_new: %s", err);
    return f;
}

/* Draws F into a fresh folder and reads sweep.png back. */
static void draw(const struct kick_figure *F, struct picture *pic)
{
    char dir[] = "/tmp/kick-test-sweep-plot-XXXXXX", err[512], path[128];
    assert_non_null(mkdtemp(dir));
    if (kick_sweep_plot_png(F, dir, err, sizeof err))
        fail_msg("kick_sweep_plot_png: %s", err);
    snprintf(path, sizeof path, "%s/sweep.png", dir);
    if (kick_png_read(path, &pic->rgb, &pic->w, &pic->h, err, sizeof err))
        fail_msg("kick_png_read: %s", err);
    if (!getenv("KICK_TEST_KEEP"))
        nftw(dir, rm_entry, 8, FTW_DEPTH | FTW_PHYS);
    else
        fprintf(stderr, "kept %s\n", path);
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

static int group_setup(void **state)
{
    (void)state;
    char err[512];
    if (kick_render_init(err, sizeof err)) {
        fprintf(stderr, "kick_render_init: %s\n", err);
        return -1;
    }
    return 0;
}

static int group_teardown(void **state)
{
    (void)state;
    kick_render_shutdown();
    return 0;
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
    r.cells[i_nan].speed = NAN;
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
    inside_cell(&L, F, i_nan, &x, &y);
    assert_color(&pic, x, y, kick_sweep_plot_undefined_color(), 1);
    inside_cell(&L, F, i_pending, &x, &y);
    assert_color(&pic, x, y, kick_sweep_plot_undefined_color(), 1);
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
    for (size_t i = 0; i < r.n_cells; i++) {
        double x, y;
        struct kick_rect c = kick_sweep_plot_cell(&L, F, i);
        x = c.x + 0.5 * c.w;
        y = c.y + 0.5 * c.h;
        assert_color(&pic, x, y, kick_sweep_plot_category_color(F, kick_sweep_value(&r, i, r.measure[0])),
                     1);
    }
    assert_true(near_color(at(&pic, kick_sweep_plot_cell(&L, F, 6).x + 5,
                              kick_sweep_plot_cell(&L, F, 6).y + 5),
                           kick_sweep_plot_undefined_color(), 1));
    /* The columns go both, stance, swing from left to right. */
    assert_true(kick_sweep_plot_cell(&L, F, 0).x < kick_sweep_plot_cell(&L, F, 1).x);
    assert_true(kick_sweep_plot_cell(&L, F, 1).x < kick_sweep_plot_cell(&L, F, 2).x);
    /* The first row (delay 0) is at the bottom. */
    assert_true(kick_sweep_plot_cell(&L, F, 0).y > kick_sweep_plot_cell(&L, F, 3).y);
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

/* A result without cells is refused with a message. */
static void test_refuses_empty(void **state)
{
    (void)state;
    struct kick_sweep_result r;
    memset(&r, 0, sizeof r);
    char err[256] = "";
    assert_null(kick_sweep_figure_new(&r, NULL, "t", err, sizeof err));
    assert_true(strlen(err) > 0);
    /* ... and a description without cells by the renderer. */
    struct kick_figure F = {.w = 640, .h = 360};
    err[0] = 0;
    assert_int_not_equal(kick_sweep_plot_png(&F, "/tmp", err, sizeof err), 0);
    assert_true(strlen(err) > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_heatmap),
        cmocka_unit_test(test_heatmap_no_paper_small),
        cmocka_unit_test(test_heatmap_outcome),
        cmocka_unit_test(test_line),
        cmocka_unit_test(test_bars),
        cmocka_unit_test(test_bifurcation),
        cmocka_unit_test(test_refuses_empty),
    };
    return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
