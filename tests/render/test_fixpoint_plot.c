#define _XOPEN_SOURCE 700 /* nftw */
/* test_fixpoint_plot.c - fixpoint.png (headless).
 *
 * A hand-made gait description is drawn, read back from the PNG and its
 * pixels checked where the layout puts things: each eigenvalue's dot (one
 * outside the unit circle still in view), the unit circle round and at
 * modulus 1, its inside tinted; the return map's points at (v_k, v_k+1),
 * its staircase, the gait's ring on the diagonal; the orbit's two curves.
 * Then `kick fixpoint`'s own description of Garcia's simplest walker: its
 * return map starts 5 % off the gait and closes in on it as the
 * eigenvalues (|lambda| = 0.589) say, and its orbit is one step.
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

#include "analysis/fixpoint.h"
#include "analysis/stride.h"
#include "figure/fixpoint_figure.h"
#include "media/png.h"
#include "io/lesson_file.h"
#include "lesson/lesson.h"
#include "render/fixpoint_plot.h"
#include "render/render.h"
#include "render/theme.h"

#include "picture.h"

#define assert_color(pic, x, y, col, tol)                                                      \
    do {                                                                                       \
        const uint8_t *px_ = closest((pic), (x), (y), (col));                                  \
        if (!near_color(px_, (col), (tol)))                                                    \
            fail_msg("pixel (%.1f, %.1f) is #%02x%02x%02x, expected #%02x%02x%02x", (x), (y), \
                     px_[0], px_[1], px_[2], (col).r, (col).g, (col).b);                       \
    } while (0)

/* Draws F into a fresh folder and reads fixpoint.png back. */
static void draw(const struct kick_gait_figure *F, struct picture *pic)
{
    char dir[] = "/tmp/kick-test-fixpoint-plot-XXXXXX", err[512];
    assert_non_null(mkdtemp(dir));
    if (kick_fixpoint_plot_png(F, dir, err, sizeof err))
        fail_msg("kick_fixpoint_plot_png: %s", err);
    read_back(dir, "fixpoint.png", pic);
}

/* An orbit: the stance leg from (0.2, -0.2) to (-0.2, -0.2) under an arc,
 * the swing leg around an ellipse's right half, then a strike. */
#define N_ORBIT 101
static struct kick_sample orbit[N_ORBIT + 1];

static void make_orbit(void)
{
    for (int i = 0; i < N_ORBIT; i++) {
        const double u = (double)i / (N_ORBIT - 1);
        orbit[i] = (struct kick_sample){.t = u, .tick = i, .step = 0,
                                        .phi1 = 0.2 - 0.4 * u,
                                        .dphi1 = -0.2 + 0.15 * sin(M_PI * u),
                                        .phi2 = 0.2 + 0.1 * sin(M_PI * u) - 0.4 * u,
                                        .dphi2 = 0.2 * cos(M_PI * u)};
    }
    orbit[N_ORBIT] = orbit[0];
    orbit[N_ORBIT].t = 1.0;
    orbit[N_ORBIT].tick = -1;
    orbit[N_ORBIT].step = 1;
}

static const double returns[] = {-0.22, -0.19, -0.205, -0.197, -0.201};

static struct kick_gait_figure hand_made(void)
{
    make_orbit();
    struct kick_gait_figure F = {
        .w = 1280, .h = 720, .compression = 1, .title = "A gait for the test",
        .subtitle = "hand-made", .n_eig = 3, .eig_re = {0.5, 0.5, -1.2},
        .eig_im = {0.3, -0.3, 0}, .eig_note = "largest |\u03bb| = 1.2",
        .n_returns = 5, .returns = returns, .fixed = -0.2, .return_label = "\u03c6\u03071",
        .return_unit = "rad/s", .return_note = "five strides", .orbit = orbit,
        .n_orbit = N_ORBIT + 1, .orbit_note = "one step"};
    return F;
}

/* Eigenvalues: dots where they are (one outside the circle), the circle
 * round, of radius 1 and tinted inside. */
static void eigenvalues_sit_on_a_round_unit_circle(void **state)
{
    (void)state;
    struct kick_gait_figure F = hand_made();
    struct kick_fixpoint_plot_layout L;
    char err[256];
    assert_int_equal(kick_fixpoint_plot_layout(&F, &L, err, sizeof err), 0);
    struct picture pic;
    draw(&F, &pic);
    assert_int_equal(pic.w, 1280);
    assert_int_equal(pic.h, 720);
    const struct kick_color dot = kick_fixpoint_plot_point_color();
    const struct kick_color ring = kick_fixpoint_plot_circle_color();
    double x, y, cx, cy;
    for (int k = 0; k < 3; k++) {
        kick_plot_project(&L.eig, F.eig_re[k], F.eig_im[k], &x, &y);
        assert_true(x > L.eig.area.x && x < L.eig.area.x + L.eig.area.w);
        assert_color(&pic, x, y, dot, 12);
    }
    kick_plot_project(&L.eig, 0, 0, &cx, &cy);
    double rx, ry, ux, uy;
    kick_plot_project(&L.eig, 1, 0, &rx, &ry);
    kick_plot_project(&L.eig, 0, 1, &ux, &uy);
    assert_true(fabs((rx - cx) - (cy - uy)) < 1.0); /* equal scales: a circle */
    assert_color(&pic, rx, ry, ring, 40);
    assert_color(&pic, ux, uy, ring, 40);
    kick_plot_project(&L.eig, -M_SQRT1_2, -M_SQRT1_2, &x, &y);
    assert_color(&pic, x, y, ring, 40);
    /* inside: the tint, not the background; outside: the background */
    kick_plot_project(&L.eig, -0.3, 0.6, &x, &y);
    const uint8_t *in = at(&pic, x, y);
    assert_true(in[2] > in[0] + 5); /* bluish */
    kick_plot_project(&L.eig, -1.1, 1.1, &x, &y);
    assert_color(&pic, x, y, kick_render_theme()->color.background, 3);
    free(pic.rgb);
}

/* The return map: each (v_k, v_k+1) a dot, the staircase's vertical from
 * the diagonal up (or down) to it, the gait's ring on the diagonal, the
 * same scale on both axes. */
static void return_map_is_a_cobweb_onto_the_gait(void **state)
{
    (void)state;
    struct kick_gait_figure F = hand_made();
    struct kick_fixpoint_plot_layout L;
    char err[256];
    assert_int_equal(kick_fixpoint_plot_layout(&F, &L, err, sizeof err), 0);
    struct picture pic;
    draw(&F, &pic);
    const struct kick_color dot = kick_fixpoint_plot_point_color();
    double x, y, x1, y1;
    for (int k = 0; k + 1 < 5; k++) {
        kick_plot_project(&L.ret, returns[k], returns[k + 1], &x, &y);
        assert_color(&pic, x, y, dot, 12);
    }
    /* the first stride's vertical, halfway from (v0, v0) to (v0, v1) */
    kick_plot_project(&L.ret, returns[0], 0.5 * (returns[0] + returns[1]), &x, &y);
    const uint8_t *st = at(&pic, x, y);
    assert_true(st[0] > st[2] + 40); /* orange, faded: not grey, not background */
    assert_false(near_color(st, kick_render_theme()->color.background, 10));
    /* the ring around (v*, v*): dark at its radius, 11 px at scale s */
    kick_plot_project(&L.ret, F.fixed, F.fixed, &x, &y);
    const double R = 11 * L.s;
    int dark = 0;
    for (int a = 0; a < 8; a++) {
        const uint8_t *px = closest(&pic, x + R * cos(a * M_PI / 4), y + R * sin(a * M_PI / 4),
                                    kick_render_theme()->color.text);
        dark += px[0] < 80 && px[1] < 80 && px[2] < 80;
    }
    assert_true(dark >= 4); /* some of the ring may lie under a dot */
    kick_plot_project(&L.ret, -0.21, -0.21, &x, &y);
    kick_plot_project(&L.ret, -0.19, -0.19, &x1, &y1);
    assert_true(fabs((x1 - x) - (y - y1)) < 1.0); /* the diagonal at 45 degrees */
    free(pic.rgb);
}

/* The orbit: the stance curve in the stance colour, the swing curve in
 * the swing colour, at their samples. */
static void orbit_draws_both_legs_in_their_colours(void **state)
{
    (void)state;
    struct kick_gait_figure F = hand_made();
    struct kick_fixpoint_plot_layout L;
    char err[256];
    assert_int_equal(kick_fixpoint_plot_layout(&F, &L, err, sizeof err), 0);
    struct picture pic;
    draw(&F, &pic);
    const struct kick_theme *th = kick_render_theme();
    double x, y;
    const int probe[] = {25, 50, 75};
    for (int k = 0; k < 3; k++) {
        const struct kick_sample *q = &orbit[probe[k]];
        kick_plot_project(&L.orbit, q->phi1, q->dphi1, &x, &y);
        assert_color(&pic, x, y, th->color.stance, 40);
        kick_plot_project(&L.orbit, q->phi2, q->dphi2, &x, &y);
        assert_color(&pic, x, y, th->color.swing, 40);
    }
    free(pic.rgb);
}

/* kick fixpoint's figure of the simplest walker (tests/analysis/
 * fixpoint-simplest.lesson) at gravity G, its starting rates scaled by
 * sqrt(G) so that the search starts near the same gait, labelled in units
 * U; its gait into FP. */
static struct kick_fixpoint_figure *simplest_figure(double g, enum kick_render_units u,
                                                    struct kick_fixpoint *fp)
{
    struct kick_lesson les;
    struct kick_diags d = {0};
    char path[1024], err[512];
    const char *root = getenv("KICK_SOURCE_ROOT");
    snprintf(path, sizeof path, "%s/tests/analysis/fixpoint-simplest.lesson", root ? root : ".");
    assert_int_equal(kick_lesson_load(path, &les, &d), 0);
    kick_diags_free(&d);
    struct kick_params *p = &les.runs[0].params;
    p->model.gravity = g;
    p->run.dphi1 *= sqrt(g);
    p->run.dphi2 *= sqrt(g);
    p->render.units = u;
    struct kick_stride_map m;
    double x0[KICK_STRIDE_MAX_DIM];
    assert_int_equal(kick_stride_init(&m, p, err, sizeof err), 0);
    kick_stride_guess(&m, x0);
    assert_int_equal(kick_fixpoint_solve(&m, x0, NULL, fp), 0);
    struct kick_fixpoint_figure *f = kick_fixpoint_figure_new(&m, fp, "t", "gait", err, sizeof err);
    if (!f)
        fail_msg("kick_fixpoint_figure_new: %s", err);
    kick_lesson_free(&les);
    return f;
}

/* kick fixpoint's description of Garcia's simplest walker: the return
 * map starts at the gait's rate + 5 %, and after 20 strides the distance
 * is below 0.589^12 of that (|lambda| = 0.589; a margin of 8 strides for
 * the transient, which first grows: a nudge of dphi1 alone is not along an
 * eigenvector); the orbit is one step from the gait's state to a strike. */
static void kick_fixpoint_describes_the_simplest_walker(void **state)
{
    (void)state;
    struct kick_fixpoint fp;
    struct kick_fixpoint_figure *f = simplest_figure(1, KICK_UNITS_AUTO, &fp);
    size_t n = 0;
    const double *v = kick_fixpoint_figure_returns(f, &n);
    assert_int_equal(n, KICK_FIXPOINT_FIGURE_STRIDES + 1);
    const double d0 = fabs(v[0] - fp.dphi1);
    assert_true(fabs(d0 - KICK_FIXPOINT_FIGURE_NUDGE * fabs(fp.dphi1)) < 1e-12);
    assert_true(fabs(v[n - 1] - fp.dphi1) < pow(0.589, 12) * d0);
    const struct kick_gait_figure *g = kick_fixpoint_figure_get(f);
    assert_int_equal(g->n_eig, (size_t)fp.n);
    assert_true(g->n_orbit > 100);
    assert_true(fabs(g->orbit[0].phi1 - fp.alpha) < 1e-12);
    assert_true(fabs(g->orbit[0].dphi1 - fp.dphi1) < 1e-12);
    assert_int_equal(g->orbit[g->n_orbit - 1].step, 1);
    assert_non_null(strstr(g->eig_note, "0.589 < 1"));
    kick_fixpoint_figure_free(f);
}

/* The figure of one lesson's gait in M = l = 1 units (g = 1: scaled on
 * its own) and of the same walker at g = 4 (its rates twice, its times
 * half as long) labelled in scaled units: the same numbers, since sqrt(l/g)
 * is then 0.5 s; and at g = 4 in SI its own seconds and rad/s. */
static void the_figure_reads_in_the_lesson_s_units(void **state)
{
    (void)state;
    struct kick_fixpoint fp1, fp4, fs4;
    struct kick_fixpoint_figure *f1 = simplest_figure(1, KICK_UNITS_AUTO, &fp1);
    struct kick_fixpoint_figure *f4 = simplest_figure(4, KICK_UNITS_SCALED, &fp4);
    struct kick_fixpoint_figure *s4 = simplest_figure(4, KICK_UNITS_SI, &fs4);
    const struct kick_gait_figure *g1 = kick_fixpoint_figure_get(f1);
    const struct kick_gait_figure *g4 = kick_fixpoint_figure_get(f4);
    const struct kick_gait_figure *gs = kick_fixpoint_figure_get(s4);
    /* the same gait, in seconds half as long */
    assert_true(fabs(fp4.period - 0.5 * fp1.period) < 1e-6 * fp1.period);
    assert_string_equal(g1->return_unit, "rad/\u221a(l/g)");
    assert_string_equal(g4->return_unit, "rad/\u221a(l/g)");
    assert_string_equal(gs->return_unit, "rad/s");
    assert_true(g1->return_size == 1 && g1->orbit_rate_size == 1);
    assert_true(fabs(g4->return_size - 2) < 1e-15 && fabs(g4->orbit_rate_size - 2) < 1e-15);
    assert_true(gs->return_size == 1 && gs->orbit_rate_size == 1);
    assert_string_equal(g4->orbit_note, g1->orbit_note);
    assert_string_equal(g4->orbit_ylabel, "its rate (rad/\u221a(l/g))");
    char want[64];
    snprintf(want, sizeof want, "one step: %.3g s, ", fs4.period);
    assert_non_null(strstr(gs->orbit_note, want));
    /* the return map's ticks read the rates halved */
    struct kick_fixpoint_plot_layout L;
    char err[256];
    assert_int_equal(kick_fixpoint_plot_layout(g4, &L, err, sizeof err), 0);
    assert_true(fabs(L.ret.x.unit - 2) < 1e-15 && fabs(L.orbit.y.unit - 2) < 1e-15);
    char tick[64];
    kick_axis_tick_label(tick, sizeof tick, -0.4, &L.ret.x);
    assert_true(!strncmp(tick, "\u2212", 3) && fabs(strtod(tick + 3, NULL) - 0.2) < 1e-9);
    kick_fixpoint_figure_free(f1);
    kick_fixpoint_figure_free(f4);
    kick_fixpoint_figure_free(s4);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(eigenvalues_sit_on_a_round_unit_circle),
        cmocka_unit_test(return_map_is_a_cobweb_onto_the_gait),
        cmocka_unit_test(orbit_draws_both_legs_in_their_colours),
        cmocka_unit_test(kick_fixpoint_describes_the_simplest_walker),
        cmocka_unit_test(the_figure_reads_in_the_lesson_s_units),
    };
    return cmocka_run_group_tests(tests, group_setup, group_teardown);
}
