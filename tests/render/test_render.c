#define _XOPEN_SOURCE 700 /* nftw */
/* test_render.c - pixels, files and determinism of the pictures (headless).
 *
 * Pixels are checked where the geometry puts things: the hip disc, the
 * legs, the floor line for a given slope, phase-portrait curves through
 * the pixels their data maps to, glyphs inside their box. PNG files are
 * read back and compared with the frames rendered in memory, and the same
 * input must give the same pictures twice, pixels and bytes.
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

#include "media/png.h"
#include "kick_config.h"

#include "gl_group.h"
#include "lesson/lesson.h"
#include "render/canvas.h"
#include "render/fixpoint_plot.h"
#include "render/plot.h"
#include "render/render.h"
#include "render/scene.h"
#include "render/sweep_plot.h"
#include "render/text.h"
#include "render/theme.h"
#include "render/walker.h"
#include "sim/sim.h"
#include "synth.h"

#define CH KICK_SCENE_CHANNELS

/* ---- helpers ------------------------------------------------------- */

struct picture {
    int w, h;
    uint8_t *px; /* CH bytes per pixel */
};

static const uint8_t *at(const struct picture *p, int x, int y)
{
    if (x < 0) x = 0;
    if (y < 0) y = 0;
    if (x >= p->w) x = p->w - 1;
    if (y >= p->h) y = p->h - 1;
    return p->px + ((size_t)y * p->w + x) * CH;
}

static int near_color(const uint8_t *px, struct kick_color c, int tol)
{
    return abs(px[0] - c.r) <= tol && abs(px[1] - c.g) <= tol && abs(px[2] - c.b) <= tol;
}

/* The pixel that contains the continuous point (x, y). */
static const uint8_t *pixel_at(const struct picture *p, double x, double y)
{
    return at(p, (int)floor(x), (int)floor(y));
}

#define assert_color(pic, x, y, col, tol)                                                      \
    do {                                                                                       \
        const uint8_t *px_ = pixel_at((pic), (x), (y));                                        \
        if (!near_color(px_, (col), (tol)))                                                    \
            fail_msg("pixel (%.1f, %.1f) is #%02x%02x%02x, expected #%02x%02x%02x", (x), (y), \
                     px_[0], px_[1], px_[2], (col).r, (col).g, (col).b);                       \
    } while (0)

static void render(struct kick_scene *sc, enum kick_view v, size_t run, size_t frame,
                   struct picture *out)
{
    char err[512];
    out->w = sc->w;
    out->h = sc->h;
    out->px = malloc((size_t)sc->w * sc->h * CH);
    assert_non_null(out->px);
    if (kick_scene_render(sc, v, run, frame, out->px, err, sizeof err))
        fail_msg("render: %s", err);
}

static int rm_entry(const char *path, const struct stat *st, int flag, struct FTW *f)
{
    (void)st;
    (void)flag;
    (void)f;
    return remove(path);
}

static void remove_tree(const char *dir) { nftw(dir, rm_entry, 16, FTW_DEPTH | FTW_PHYS); }

static char *make_tmp(void)
{
    char *d = strdup("/tmp/kick-test-render-XXXXXX");
    assert_non_null(mkdtemp(d));
    return d;
}

static long file_bytes(const char *path, uint8_t **data)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    *data = malloc((size_t)n + 1);
    if (fread(*data, 1, (size_t)n, f) != (size_t)n)
        n = -1;
    fclose(f);
    return n;
}

/* ---- the walker ---------------------------------------------------- */

static void test_walker_known_pose(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory tr;
    /* Mid-stride: the hip ahead of the stance foot, the swing foot ahead of
     * the hip and in the air. */
    assert_int_equal(synth_pose(&tr, &p, -0.15, -0.4, 1.0, 1.0, 0.0), 0);
    struct kick_render_run_input in = {"pose", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Test", &in, 1, err, sizeof err), 0);
    struct picture pic;
    render(&sc, KICK_VIEW_WALKER, 0, 0, &pic);
    struct kick_walker_view wv;
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, 0, &wv);
    const struct kick_sample *s = &tr.samples[0];
    double hx, hy, sx, sy, fx, fy;
    kick_walker_project(&wv, s->hip_x, s->hip_y, &hx, &hy);
    kick_walker_project(&wv, s->stance_x, 0, &sx, &sy);
    kick_walker_project(&wv, s->foot_x, s->foot_y, &fx, &fy);
    /* The walker goes toward -x, drawn to the right: stance foot, hip,
     * swing foot from left to right; the swing foot above the floor. */
    assert_true(sx < hx && hx < fx);
    assert_true(fy < sy - 0.05 * wv.scale);
    assert_color(&pic, hx, hy, th->color.hip, 2);
    /* stance_leg 0: leg A stands, leg B swings, each in its own colour. */
    assert_color(&pic, 0.5 * (hx + sx), 0.5 * (hy + sy), th->color.leg_a, 2);
    assert_color(&pic, 0.5 * (hx + fx), 0.5 * (hy + fy), th->color.leg_b, 2);
    /* Half a leg length beside the hip there is nothing but sky. */
    assert_color(&pic, hx - 0.5 * wv.scale, hy, th->color.background, 0);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* The first row from the top in column X whose colour is the floor's. */
static int floor_row(const struct picture *p, int x, int y0, int y1, struct kick_color floor)
{
    for (int y = y0; y < y1; y++)
        if (near_color(at(p, x, y), floor, 12))
            return y;
    return -1;
}

static void check_floor(double slope)
{
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    p.model.slope = slope;
    struct kick_trajectory tr;
    assert_int_equal(synth_pose(&tr, &p, 0.2, -0.2, 1.0, 1.0, 0.0), 0);
    struct kick_render_run_input in = {"floor", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Test", &in, 1, err, sizeof err), 0);
    struct picture pic;
    render(&sc, KICK_VIEW_WALKER, 0, 0, &pic);
    struct kick_walker_view wv;
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, 0, &wv);
    /* Independent of the projection code: the floor point d metres ahead of
     * the camera lies d (cos g, sin g) * scale from the anchor (y down). */
    for (int side = -1; side <= 1; side += 2) {
        double d = side * 0.35 * wv.r.w / wv.scale; /* well inside the picture */
        double ex = wv.ax + wv.scale * d * cos(slope), ey = wv.ay + wv.scale * d * sin(slope);
        double px, py;
        kick_walker_project(&wv, wv.cam_u + d, 0, &px, &py); /* forward +x */
        assert_true(fabs(px - ex) < 1e-6 && fabs(py - ey) < 1e-6);
        int row = floor_row(&pic, (int)floor(ex), (int)wv.r.y, (int)(wv.r.y + wv.r.h),
                            th->color.floor);
        if (abs(row - (int)floor(ey)) > 2)
            fail_msg("slope %g, %+g m: floor at row %d, expected %.1f", slope, d, row, ey);
        /* Well above the floor: sky. */
        assert_color(&pic, ex, ey - 0.25 * wv.scale, th->color.background, 0);
    }
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

static void test_floor_level(void **state)
{
    (void)state;
    check_floor(0.0);
}

static void test_floor_slope(void **state)
{
    (void)state;
    /* Downhill toward the walking direction: the right side is lower. */
    check_floor(0.12);
}

/* A disc's radius measured in pixels: from its centre to the right until
 * the colour leaves it. */
static double measured_radius(const struct picture *p, double cx, double cy, struct kick_color c)
{
    int x = (int)floor(cx), y = (int)floor(cy), r = 0;
    while (near_color(at(p, x + r + 1, y), c, 60))
        r++;
    return r + 0.5 + (floor(cx) + 0.5 - cx);
}

static void test_disc_area_follows_mass(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1920, 1080, 30, 1);
    p.model.hip_mass = 1.0;  /* the heaviest: the largest disc */
    p.model.foot_mass = 0.25; /* a quarter of the mass: half the radius */
    struct kick_trajectory tr;
    assert_int_equal(synth_pose(&tr, &p, 0.25, 0.35, 1.0, 1.0, 0.0), 0); /* feet apart */
    struct kick_render_run_input in = {"masses", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Test", &in, 1, err, sizeof err), 0);
    struct picture pic;
    render(&sc, KICK_VIEW_WALKER, 0, 0, &pic);
    struct kick_walker_view wv;
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, 0, &wv);
    const struct kick_sample *s = &tr.samples[0];
    double hx, hy, fx, fy;
    kick_walker_project(&wv, s->hip_x, s->hip_y, &hx, &hy);
    kick_walker_project(&wv, s->foot_x, s->foot_y, &fx, &fy);
    double rh = measured_radius(&pic, hx, hy, th->color.hip);
    double rf = measured_radius(&pic, fx, fy, th->color.leg_b);
    double want = th->walker.disc_max * 1.0 * wv.scale;
    if (fabs(rh - want) > 1.5)
        fail_msg("hip disc radius %.1f px, expected %.1f", rh, want);
    if (fabs(rf - want * 0.5) > 1.5)
        fail_msg("foot disc radius %.1f px, expected %.1f (area ratio = mass ratio)", rf,
                 want * 0.5);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

static void test_actuated_leg_glows(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    p.actuation.profile = KICK_PROFILE_PULSE;
    p.actuation.amplitude = 0.1;
    struct kick_trajectory tr;
    assert_int_equal(synth_pose(&tr, &p, 0.25, -0.3, 1.05, 1.0, 0.0), 0);
    struct kick_render_run_input in = {"glow", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    struct kick_walker_view wv;
    struct picture still, moving;
    assert_int_equal(kick_scene_init(&sc, "Test", &in, 1, err, sizeof err), 0);
    render(&sc, KICK_VIEW_WALKER, 0, 0, &still);
    tr.samples[0].dl1 = 0.3; /* the stance leg extends */
    render(&sc, KICK_VIEW_WALKER, 0, 0, &moving);
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, 0, &wv);
    const struct kick_sample *s = &tr.samples[0];
    double hx, hy, sx, sy;
    kick_walker_project(&wv, s->hip_x, s->hip_y, &hx, &hy);
    kick_walker_project(&wv, s->stance_x, 0, &sx, &sy);
    /* Beside the middle of the stance leg, across it by 1.3 leg widths. */
    double mx = 0.5 * (hx + sx), my = 0.5 * (hy + sy);
    double dx = sx - hx, dy = sy - hy, len = hypot(dx, dy);
    double off = 1.3 * th->line.leg * kick_scene_scale(&sc);
    double qx = mx - dy / len * off, qy = my + dx / len * off;
    assert_color(&still, qx, qy, th->color.background, 0);
    const uint8_t *g = pixel_at(&moving, qx, qy);
    /* Background mixed with the glow colour: redder than blue, not white. */
    assert_true(g[2] < 200 && g[0] > g[2] + 40);
    /* The leg itself keeps its colour on top of its glow. */
    assert_color(&moving, mx, my, th->color.leg_a, 2);
    free(still.px);
    free(moving.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* ---- plots --------------------------------------------------------- */

/* Distance from (x, y) to segment a-b. */
static double seg_dist(double x, double y, double ax, double ay, double bx, double by)
{
    double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
    double t = l2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / l2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return hypot(x - (ax + t * dx), y - (ay + t * dy));
}

static int is_jump(const struct kick_sample *a, const struct kick_sample *b)
{
    return a->t == b->t && a->step != b->step;
}

/* Distance in px from (x, y) to the other curve, to the jump lines of both
 * curves and to the current-state dots. */
static double clearance(const struct kick_plot *p, const struct kick_trajectory *tr, size_t last,
                        enum kick_curve other, double x, double y)
{
    double best = INFINITY;
    const enum kick_curve ks[2] = {KICK_CURVE_PHASE1, KICK_CURVE_PHASE2};
    for (int c = 0; c < 2; c++)
        for (size_t i = 1; i <= last; i++) {
            int jump = is_jump(&tr->samples[i - 1], &tr->samples[i]);
            if (ks[c] != other && !jump)
                continue;
            double x0, y0, x1, y1, px0, py0, px1, py1;
            kick_curve_point(ks[c], &tr->samples[i - 1], &x0, &y0);
            kick_curve_point(ks[c], &tr->samples[i], &x1, &y1);
            kick_plot_project(p, x0, y0, &px0, &py0);
            kick_plot_project(p, x1, y1, &px1, &py1);
            best = fmin(best, seg_dist(x, y, px0, py0, px1, py1));
        }
    for (int c = 0; c < 2; c++) {
        double dx, dy, px, py;
        kick_curve_point(ks[c], &tr->samples[last], &dx, &dy);
        kick_plot_project(p, dx, dy, &px, &py);
        best = fmin(best, hypot(x - px, y - py) - 12);
    }
    return best;
}

static void test_phase_curve_pixels(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 4);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){4, 0.36, 0, 0}), 0);
    struct kick_render_run_input in = {"phase", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Test", &in, 1, err, sizeof err), 0);
    size_t frame = sc.tracks[0].n_clock / 2;
    /* In order up to the frame, as a sequence is made. */
    struct picture pic = {0, 0, NULL};
    for (size_t k = 0; k <= frame; k++) {
        free(pic.px);
        render(&sc, KICK_VIEW_PHASE, 0, k, &pic);
    }
    struct kick_plot pl;
    kick_scene_phase_plot(&sc, KICK_VIEW_PHASE, 0, &pl);
    size_t last = kick_scene_sample(&sc, 0, frame);
    const enum kick_curve ks[2] = {KICK_CURVE_PHASE1, KICK_CURVE_PHASE2};
    const struct kick_color cols[2] = {th->color.stance, th->color.swing};
    int checked = 0;
    for (int c = 0; c < 2; c++) {
        for (size_t i = 0; i < last; i++) {
            if (is_jump(&tr.samples[i], &tr.samples[i + 1]))
                continue;
            /* A sample, and the middle of its segment to the next one. */
            for (int half = 0; half < 2; half++) {
                /* Between samples the curve is the Hermite through them. */
                double x0, y0, px, py;
                kick_curve_eval(ks[c], tr.samples, tr.n_samples, i, half ? 0.5 : 0.0, &x0, &y0);
                kick_plot_project(&pl, x0, y0, &px, &py);
                if (clearance(&pl, &tr, last, ks[1 - c], px, py) < 6)
                    continue;
                /* The pixel centre nearest to the point. */
                assert_color(&pic, px, py, cols[c], 40);
                checked++;
            }
        }
    }
    assert_true(checked > 50);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

static void test_frames_out_of_order_are_exact(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 960, 540, 30, 2);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0.06, 0}), 0);
    struct kick_render_run_input in = {"order", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Order", &in, 1, err, sizeof err), 0);
    const enum kick_view views[3] = {KICK_VIEW_PHASE, KICK_VIEW_ANGLES, KICK_VIEW_SLIDE};
    for (int v = 0; v < 3; v++) {
        struct picture seq[40];
        size_t n = sc.n_frames < 40 ? sc.n_frames : 40;
        for (size_t k = 0; k < n; k++)
            render(&sc, views[v], 0, k, &seq[k]);
        /* Backwards, then a jump ahead: each must equal the sequence's. */
        const size_t ask[] = {n - 1, 7, 3, 0, 25, 26, n - 1};
        for (size_t i = 0; i < sizeof ask / sizeof ask[0]; i++) {
            struct picture again;
            render(&sc, views[v], 0, ask[i], &again);
            if (memcmp(again.px, seq[ask[i]].px, (size_t)sc.w * sc.h * CH))
                fail_msg("view %d frame %zu differs when asked out of order", views[v], ask[i]);
            free(again.px);
        }
        for (size_t k = 0; k < n; k++)
            free(seq[k].px);
    }
    kick_scene_free(&sc);
    synth_free(&tr);
}

static void test_nice_axes(void **state)
{
    (void)state;
    struct kick_axis a;
    kick_axis_nice(&a, -0.21, 0.2, 0.05, 6);
    assert_true(a.lo < -0.21 && a.hi > 0.2);
    assert_true(fabs(a.step - 0.1) < 1e-12 || fabs(a.step - 0.05) < 1e-12);
    kick_axis_nice(&a, -7.8, 1.3, 0.05, 6);
    assert_true(fabs(a.step - 2) < 1e-12);
    kick_axis_nice(&a, 3, 3, 0.05, 6); /* no span: still drawable */
    assert_true(a.hi > a.lo && a.step > 0);
    char buf[32];
    kick_axis_label(buf, sizeof buf, -0.2, 0.1);
    assert_string_equal(buf, "\u22120.2");
    kick_axis_label(buf, sizeof buf, 1e-17, 0.1);
    assert_string_equal(buf, "0.0");
    kick_axis_label(buf, sizeof buf, 10, 5);
    assert_string_equal(buf, "10");
}

/* A panel too short for three ticks of a 1-2-5 step keeps two, every other
 * one (lesson 4's leg lengths, 0.955..1.005 m on a poster: 0.96 and 1.00,
 * not 0.96, 0.98 and 1.00 on top of each other). */
static void test_short_panel_keeps_two_ticks_apart(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_axis x, y;
    kick_axis_nice(&x, 0, 10, 0, 6);
    kick_axis_nice(&y, 0.955, 1.005, 0, 4);
    assert_true(fabs(y.step - 0.01) < 1e-12 || fabs(y.step - 0.02) < 1e-12);
    struct kick_plot p;
    const double tick_fs = th->font.tick;
    const double h = 3.0 * tick_fs + 2.0 * kick_text_line_height(KICK_FACE_REGULAR, th->font.label);
    kick_plot_layout(&p, (struct kick_rect){0, 0, 800, h + 60}, x, y, "t (s)", "l (m)", NULL, 0,
                     th, 1.0);
    const double lo = ceil(p.y.lo / p.y.step - 1e-9), hi = floor(p.y.hi / p.y.step + 1e-9);
    assert_true(hi - lo >= 1); /* two ticks at least */
    const double gap = p.area.h * p.y.step / (p.y.hi - p.y.lo);
    if (gap < kick_text_line_height(KICK_FACE_REGULAR, tick_fs))
        fail_msg("ticks %.1f px apart on a %.1f px panel (step %g): labels overlap", gap,
                 p.area.h, p.y.step);
    assert_true(fabs(p.y.step - 0.04) < 1e-12);
}

/* ---- text ---------------------------------------------------------- */

static void test_text_inside_its_box(void **state)
{
    (void)state;
    const int W = 800, H = 200;
    struct kick_canvas c;
    memset(&c, 0, sizeof c);
    struct kick_color white = {255, 255, 255, 255}, ink = {0, 0, 0, 255};
    assert_int_equal(kick_canvas_begin(&c, W, H, white), 0);
    struct kick_text_box box;
    const char *s = "\u03c6\u0307 (s\u207b\u00b9) heel strike \u03c6\u2081";
    kick_text_draw(&c, KICK_FACE_REGULAR, 40, 100, 100, KICK_LEFT, KICK_BASELINE, ink, s, &box);
    struct picture pic = {W, H, malloc((size_t)W * H * CH)};
    kick_canvas_end(&c, pic.px);
    kick_canvas_free(&c);
    assert_true(box.x1 > box.x0 + 100 && box.y1 > box.y0 + 20);
    assert_true(fabs(box.advance - kick_text_width(KICK_FACE_REGULAR, 40, s)) < 1e-9);
    /* Ink starts near the pen and sits around the baseline. */
    assert_true(box.x0 >= 95 && box.x0 < 110);
    assert_true(box.y0 < 100 && box.y1 > 100);
    long inside = 0, dark = 0, outside_ink = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            const uint8_t *q = at(&pic, x, y);
            int in = x >= box.x0 - 1 && x < box.x1 + 1 && y >= box.y0 - 1 && y < box.y1 + 1;
            if (in) {
                inside++;
                dark += q[0] < 100;
            } else if (q[0] != 255 || q[1] != 255 || q[2] != 255) {
                outside_ink++;
            }
        }
    assert_int_equal(outside_ink, 0);
    assert_true(dark > inside / 20);
    /* The dot of phi-dot: ink above the phi's own top, within its width. */
    struct kick_text_box phi;
    memset(&c, 0, sizeof c);
    assert_int_equal(kick_canvas_begin(&c, W, H, white), 0);
    kick_text_draw(&c, KICK_FACE_REGULAR, 40, 100, 100, KICK_LEFT, KICK_BASELINE, ink, "\u03c6",
                   &phi);
    kick_canvas_end(&c, pic.px);
    kick_canvas_free(&c);
    free(pic.px);
    struct kick_text_box dotted;
    memset(&c, 0, sizeof c);
    assert_int_equal(kick_canvas_begin(&c, W, H, white), 0);
    kick_text_draw(&c, KICK_FACE_REGULAR, 40, 100, 100, KICK_LEFT, KICK_BASELINE, ink,
                   "\u03c6\u0307", &dotted);
    kick_canvas_free(&c);
    assert_true(dotted.y0 < phi.y0 - 2);
    assert_true(dotted.x0 >= phi.x0 - 1 && dotted.x1 <= phi.x1 + 1);
    assert_true(fabs(dotted.advance - phi.advance) < 1e-9);
    /* Every glyph quad, the dot's too, lies on whole pixels wherever the
     * text is put: gl.c samples the glyph atlas nearest, which is exact
     * only then. */
    const enum kick_halign align[3] = {KICK_LEFT, KICK_CENTER, KICK_RIGHT};
    for (int i = 0; i < 12; i++) {
        const double px = 13 + 3.7 * i, x = 300.37 + 0.29 * i, y = 100.61 - 0.23 * i;
        memset(&c, 0, sizeof c);
        assert_int_equal(kick_canvas_begin(&c, W, H, white), 0);
        kick_text_draw(&c, KICK_FACE_REGULAR, px, x, y, align[i % 3], KICK_MIDDLE, ink,
                       "\u03c6\u0307", &dotted);
        kick_canvas_free(&c);
        if (dotted.x0 != floor(dotted.x0) || dotted.y0 != floor(dotted.y0) ||
            dotted.x1 != floor(dotted.x1) || dotted.y1 != floor(dotted.y1))
            fail_msg("%.1f px at (%.2f, %.2f): box %g,%g-%g,%g is not on whole pixels", px, x,
                     y, dotted.x0, dotted.y0, dotted.x1, dotted.y1);
    }
}

/* ---- files --------------------------------------------------------- */

static void test_png_round_trip(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 640, 360, 30, 2);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){2, 0.36, 0, 0}), 0);
    struct kick_render_run_input in = {"png", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512], path[1024];
    assert_int_equal(kick_scene_init(&sc, "PNG", &in, 1, err, sizeof err), 0);
    struct picture pic;
    render(&sc, KICK_VIEW_SLIDE, 0, 5, &pic);
    char *dir = make_tmp();
    snprintf(path, sizeof path, "%s/one.png", dir);
    for (int level = 0; level <= 9; level += 3) {
        assert_int_equal(kick_png_write(path, pic.px, pic.w, pic.h, CH, (size_t)pic.w * CH, level,
                                        KICK_PNG_FILTER_SUB, err, sizeof err),
                         0);
        uint8_t *rgb;
        int w, h;
        assert_int_equal(kick_png_read(path, &rgb, &w, &h, err, sizeof err), 0);
        assert_int_equal(w, 640);
        assert_int_equal(h, 360);
        for (size_t i = 0; i < (size_t)w * h; i++)
            if (memcmp(rgb + 3 * i, pic.px + CH * i, 3))
                fail_msg("level %d: pixel %zu differs after the round trip", level, i);
        free(rgb);
    }
    /* A folder that does not exist: an error that names the file. */
    snprintf(path, sizeof path, "%s/no/such/dir/x.png", dir);
    assert_int_equal(kick_png_write(path, pic.px, pic.w, pic.h, CH, (size_t)pic.w * CH, 1,
                                    KICK_PNG_FILTER_NONE, err, sizeof err),
                     -1);
    assert_non_null(strstr(err, "x.png"));
    remove_tree(dir);
    free(dir);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* The length of the first IDAT chunk of the PNG at PATH, or -1. */
static long first_idat(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    uint8_t head[8];
    long len = -1;
    if (fread(head, 1, 8, f) == 8)
        while (fread(head, 1, 8, f) == 8) {
            const long n = (long)head[0] << 24 | head[1] << 16 | head[2] << 8 | head[3];
            if (!memcmp(head + 4, "IDAT", 4)) {
                len = n;
                break;
            }
            if (fseek(f, n + 4, SEEK_CUR))
                break;
        }
    fclose(f);
    return len;
}

/* The frame writer's own path (levels 1-3, filters UP and NONE: ISA-L's
 * igzip where kick is built with it): every pixel back, for RGB and RGBA,
 * widths that are not a multiple of the 16-byte filter loop, heights not a
 * multiple of its 64-row blocks, and pictures that need several IDAT chunks
 * (noise: 1.7 MB compressed). Its chunks are 256 kB, libpng's 8 kB: the
 * file says which path wrote it. */
static void test_png_fast_path_round_trip(void **state)
{
    (void)state;
    static const struct {
        int w, h, channels, level;
        enum kick_png_filter filter;
    } cases[] = {
        {1, 1, 3, 1, KICK_PNG_FILTER_UP},     {17, 3, 4, 2, KICK_PNG_FILTER_UP},
        {333, 129, 4, 3, KICK_PNG_FILTER_UP}, {333, 129, 3, 3, KICK_PNG_FILTER_NONE},
        {333, 129, 3, 2, KICK_PNG_FILTER_UP}, {17, 3, 4, 1, KICK_PNG_FILTER_NONE},
        {1000, 700, 4, 3, KICK_PNG_FILTER_UP},
    };
    char *dir = make_tmp(), err[512], path[1024];
    snprintf(path, sizeof path, "%s/fast.png", dir);
    uint32_t seed = 12345;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        const int w = cases[k].w, h = cases[k].h, ch = cases[k].channels;
        const size_t stride = (size_t)w * ch + 5; /* rows need not be packed */
        uint8_t *px = malloc(stride * (size_t)h);
        assert_non_null(px);
        for (size_t i = 0; i < stride * (size_t)h; i++) {
            seed = seed * 1664525u + 1013904223u;
            /* flat runs and noise, as a slide has both */
            px[i] = (i / 97) % 3 == 0 ? (uint8_t)(seed >> 24) : (uint8_t)((i / 1000) * 7);
        }
        assert_int_equal(kick_png_write(path, px, w, h, ch, stride, cases[k].level,
                                        cases[k].filter, err, sizeof err),
                         0);
        uint8_t *rgb;
        int rw, rh;
        assert_int_equal(kick_png_read(path, &rgb, &rw, &rh, err, sizeof err), 0);
        assert_int_equal(rw, w);
        assert_int_equal(rh, h);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                if (memcmp(rgb + 3 * ((size_t)y * w + x), px + (size_t)y * stride + (size_t)x * ch,
                           3))
                    fail_msg("case %zu: pixel (%d, %d) differs after the round trip", k, x, y);
        free(rgb);
        free(px);
    }
    /* the last case is big enough for several chunks */
    const long idat = first_idat(path);
    print_message("first IDAT chunk: %ld bytes\n", idat);
    assert_int_equal(idat, KICK_HAVE_ISAL ? 256 * 1024 : 8192);
    remove_tree(dir);
    free(dir);
}

static void test_run_files_match_memory(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 480, 270, 30, 1);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0.05, 1}), 0);
    struct kick_render_run_input in = {"files", &p, &tr, NULL};
    char *dir = make_tmp(), err[512], path[1200];
    assert_int_equal(kick_render_run("Files", &in, dir, NULL, err, sizeof err), 0);
    struct kick_scene sc;
    assert_int_equal(kick_scene_init(&sc, "Files", &in, 1, err, sizeof err), 0);
    /* Frames on the clock plus one second held at 30 fps. */
    assert_int_equal(sc.n_frames, sc.tracks[0].n_clock + 30);
    static const char *dirs[] = {"walker", "phase", "angles", "slide"};
    const enum kick_view views[] = {KICK_VIEW_WALKER, KICK_VIEW_PHASE, KICK_VIEW_ANGLES,
                                    KICK_VIEW_SLIDE};
    const size_t picks[] = {0, 9, sc.n_frames - 1};
    for (int v = 0; v < 4; v++) {
        snprintf(path, sizeof path, "%s/%s/frame_%05zu.png", dir, dirs[v], sc.n_frames + 1);
        assert_int_not_equal(access(path, F_OK), 0); /* no frame beyond the last */
        for (size_t i = 0; i < 3; i++) {
            snprintf(path, sizeof path, "%s/%s/frame_%05zu.png", dir, dirs[v], picks[i] + 1);
            uint8_t *rgb;
            int w, h;
            if (kick_png_read(path, &rgb, &w, &h, err, sizeof err))
                fail_msg("%s", err);
            assert_int_equal(w, 480);
            assert_int_equal(h, 270);
            struct picture pic;
            render(&sc, views[v], 0, picks[i], &pic);
            for (size_t j = 0; j < (size_t)w * h; j++)
                if (memcmp(rgb + 3 * j, pic.px + CH * j, 3))
                    fail_msg("%s: pixel %zu is not what was rendered", path, j);
            free(rgb);
            free(pic.px);
        }
    }
    snprintf(path, sizeof path, "%s/poster.png", dir);
    uint8_t *rgb;
    int w, h;
    assert_int_equal(kick_png_read(path, &rgb, &w, &h, err, sizeof err), 0);
    assert_int_equal(w, 480);
    free(rgb);
    kick_scene_free(&sc);
    remove_tree(dir);
    free(dir);
    synth_free(&tr);
}

/* PA and PB hold the same picture: the same pixels, and the same bytes. With
 * ISA-L that holds because its compression states keep their addresses for
 * the whole process (src/media/png.c: its output depends on where its state
 * lies); the pixels are compared first, so that a failure says which of the
 * two differs. SAY: print what differs. */
static int same_picture(const char *pa, const char *pb, int say)
{
    char err[512];
    uint8_t *ra = NULL, *rb = NULL;
    int wa, ha, wb, hb;
    if (kick_png_read(pa, &ra, &wa, &ha, err, sizeof err)
        || kick_png_read(pb, &rb, &wb, &hb, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        free(ra);
        return 0;
    }
    int same = wa == wb && ha == hb && memcmp(ra, rb, (size_t)wa * ha * 3) == 0;
    free(ra);
    free(rb);
    if (!same && say)
        fprintf(stderr, "%s has other pixels than %s\n", pa, pb);
    if (same) {
        uint8_t *da = NULL, *db = NULL;
        long na = file_bytes(pa, &da), nb = file_bytes(pb, &db);
        same = na > 0 && na == nb && memcmp(da, db, (size_t)na) == 0;
        free(da);
        free(db);
        if (!same && say)
            fprintf(stderr, "%s has other bytes than %s\n", pa, pb);
    }
    return same;
}

/* Every frame of A is in B, the same picture (and as many files). */
static int same_trees(const char *a, const char *b, const char *sub, int *files)
{
    char pa[1200], pb[1200];
    for (int k = 1;; k++) {
        snprintf(pa, sizeof pa, "%s/%s%sframe_%05d.png", a, sub, *sub ? "/" : "", k);
        snprintf(pb, sizeof pb, "%s/%s%sframe_%05d.png", b, sub, *sub ? "/" : "", k);
        if (access(pa, F_OK) != 0)
            return access(pb, F_OK) != 0;
        if (!same_picture(pa, pb, 1))
            return 0;
        (*files)++;
    }
}

static void test_same_input_same_pictures(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 480, 270, 30, 1);
    struct kick_trajectory tr, tr2;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0.05, 0}), 0);
    assert_int_equal(synth_walk(&tr2, &p, &(struct synth_opts){2, 0.4, 0, 1}), 0);
    struct kick_render_run_input in[2] = {{"a", &p, &tr, NULL}, {"b", &p, &tr2, NULL}};
    char *d1 = make_tmp(), *d2 = make_tmp(), err[512];
    struct kick_render_status st = {NULL, 0};
    assert_int_equal(kick_render_run("Same", &in[0], d1, &st, err, sizeof err), 0);
    assert_int_equal(kick_render_run("Same", &in[0], d2, &st, err, sizeof err), 0);
    int files = 0;
    static const char *dirs[] = {"walker", "phase", "angles", "slide"};
    for (int v = 0; v < 4; v++)
        assert_true(same_trees(d1, d2, dirs[v], &files));
    assert_true(files > 4 * 30);
    char f1[1200], f2[1200]; /* and tells two frames of a walk apart */
    snprintf(f1, sizeof f1, "%s/slide/frame_00001.png", d1);
    snprintf(f2, sizeof f2, "%s/slide/frame_00010.png", d2);
    assert_int_equal(access(f1, R_OK), 0); /* both there: only their pixels may tell them apart */
    assert_int_equal(access(f2, R_OK), 0);
    assert_false(same_picture(f1, f2, 0));
    char pa[1200], pb[1200];
    snprintf(pa, sizeof pa, "%s/poster.png", d1);
    snprintf(pb, sizeof pb, "%s/poster.png", d2);
    assert_true(same_picture(pa, pb, 1));
    remove_tree(d1);
    remove_tree(d2);
    mkdir(d1, 0700);
    mkdir(d2, 0700);
    assert_int_equal(kick_render_lesson_slide("Same", in, 2, d1, &st, err, sizeof err), 0);
    assert_int_equal(kick_render_lesson_slide("Same", in, 2, d2, &st, err, sizeof err), 0);
    files = 0;
    assert_true(same_trees(d1, d2, "", &files));
    assert_true(files > 30);
    remove_tree(d1);
    remove_tree(d2);
    free(d1);
    free(d2);
    synth_free(&tr);
    synth_free(&tr2);
}

static void test_stop_flag(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 320, 180, 30, 1);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){2, 0.36, 0, 0}), 0);
    struct kick_render_run_input in = {"stop", &p, &tr, NULL};
    char *dir = make_tmp(), err[512];
    volatile sig_atomic_t stop = 1;
    struct kick_render_status st = {&stop, 0};
    assert_int_equal(kick_render_run("Stop", &in, dir, &st, err, sizeof err), 1);
    assert_int_equal(kick_render_lesson_slide("Stop", &in, 1, dir, &st, err, sizeof err), 1);
    remove_tree(dir);
    free(dir);
    synth_free(&tr);
}

static void test_bad_input(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 320, 180, 30, 1);
    struct kick_trajectory empty;
    memset(&empty, 0, sizeof empty);
    struct kick_render_run_input in = {"empty", &p, &empty, NULL};
    char err[512];
    assert_int_equal(kick_render_run("Bad", &in, "/nonexistent", NULL, err, sizeof err), -1);
    assert_non_null(strstr(err, "no samples"));
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){1, 0.36, 0, 0}), 0);
    in.tr = &tr;
    p.render.fps = 0;
    assert_int_equal(kick_render_run("Bad", &in, "/nonexistent", NULL, err, sizeof err), -1);
    p.render.fps = 30;
    /* A folder that cannot be written: -1 with the path in the message. */
    assert_int_equal(kick_render_run("Bad", &in, "/nonexistent/x", NULL, err, sizeof err), -1);
    assert_non_null(strstr(err, "/nonexistent/x"));
    synth_free(&tr);
}

/* ---- the frame clock and the end of a run -------------------------- */

static void test_frame_clock(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 320, 180, 10, 1); /* dt = 0.1 s */
    struct kick_trajectory tr;
    memset(&tr, 0, sizeof tr);
    struct kick_sample s[7];
    memset(s, 0, sizeof s);
    const double t[7] = {0.0, 0.1, 0.2, 0.2, 0.25, 0.25, 0.3}; /* strikes at 0.2 and 0.25 */
    const int step[7] = {0, 0, 0, 1, 1, 2, 2};
    for (int i = 0; i < 7; i++) {
        s[i].t = t[i];
        s[i].step = step[i];
        s[i].l1 = s[i].l2 = 1;
        s[i].phi1 = 0.2 - i * 0.05;
        synth_positions(&s[i]);
    }
    tr.samples = s;
    tr.n_samples = 7;
    struct kick_render_run_input in = {"clock", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Clock", &in, 1, err, sizeof err), 0);
    assert_int_equal(sc.tracks[0].n_clock, 4);
    assert_int_equal(sc.n_frames, 4 + 10);
    assert_int_equal(kick_scene_sample(&sc, 0, 0), 0);
    assert_int_equal(kick_scene_sample(&sc, 0, 1), 1);
    assert_int_equal(kick_scene_sample(&sc, 0, 2), 3); /* the post-strike sample */
    assert_int_equal(kick_scene_sample(&sc, 0, 3), 6);
    assert_int_equal(kick_scene_sample(&sc, 0, 13), 6);
    assert_false(kick_scene_ended(&sc, 0, 3));
    assert_true(kick_scene_ended(&sc, 0, 4));
    kick_scene_free(&sc);
}

/* Pixels of colour C in a rectangle. */
static long count_color(const struct picture *p, struct kick_rect r, struct kick_color c, int tol)
{
    long n = 0;
    for (int y = (int)r.y; y < (int)(r.y + r.h); y++)
        for (int x = (int)r.x; x < (int)(r.x + r.w); x++)
            n += near_color(at(p, x, y), c, tol);
    return n;
}

static void test_fall_reason_after_the_end(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 960, 540, 30, 1);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){2, 0.36, 0, 1}), 0);
    struct kick_render_run_input in = {"fall", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Fall", &in, 1, err, sizeof err), 0);
    struct kick_layout L;
    kick_scene_layout(&sc, KICK_VIEW_WALKER, 0, &L);
    struct picture before, after;
    size_t last_clock = sc.tracks[0].n_clock - 1;
    render(&sc, KICK_VIEW_WALKER, 0, last_clock, &before);
    render(&sc, KICK_VIEW_WALKER, 0, last_clock + 1, &after);
    /* The reason is written in the fall colour only once the run is over. */
    assert_int_equal(count_color(&before, L.walker, th->color.fall, 30), 0);
    assert_true(count_color(&after, L.walker, th->color.fall, 30) > 200);
    /* The last frame of the hold still shows it, and the fallen pose. */
    struct picture held;
    render(&sc, KICK_VIEW_WALKER, 0, sc.n_frames - 1, &held);
    assert_true(count_color(&held, L.walker, th->color.fall, 30) > 200);
    struct kick_walker_view wv;
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, sc.n_frames - 1, &wv);
    const struct kick_sample *s = &tr.samples[tr.n_samples - 1];
    double hx, hy;
    kick_walker_project(&wv, s->hip_x, s->hip_y, &hx, &hy);
    assert_true(fabs(hy - wv.ay) < 3); /* the hip is down on the floor */
    assert_color(&held, hx, hy - 1, th->color.hip, 40);
    free(before.px);
    free(after.px);
    free(held.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

static void test_camera_is_smooth(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 960, 540, 30, 4);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){10, 0.36, 0, 0}), 0);
    struct kick_render_run_input in = {"camera", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Camera", &in, 1, err, sizeof err), 0);
    /* Past the first half second, the camera's speed changes little from
     * frame to frame (the hip's own speed jumps at every strike). */
    double max_jerk = 0, max_hip_jerk = 0;
    size_t k0 = 60, k1 = sc.tracks[0].n_clock - 60;
    for (size_t k = k0; k + 2 < k1; k++) {
        struct kick_walker_view a, b, c;
        kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, k, &a);
        kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, k + 1, &b);
        kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, k + 2, &c);
        max_jerk = fmax(max_jerk, fabs(c.cam_u - 2 * b.cam_u + a.cam_u) * a.scale);
        const struct kick_sample *s0 = &tr.samples[kick_scene_sample(&sc, 0, k)];
        const struct kick_sample *s1 = &tr.samples[kick_scene_sample(&sc, 0, k + 1)];
        const struct kick_sample *s2 = &tr.samples[kick_scene_sample(&sc, 0, k + 2)];
        max_hip_jerk = fmax(max_hip_jerk, fabs(s2->hip_x - 2 * s1->hip_x + s0->hip_x) * a.scale);
    }
    /* In px per frame^2: well under a tenth of a pixel, where the hip
     * itself changes speed by several pixels per frame. */
    if (!(max_jerk < 0.1 && max_hip_jerk > 10 * max_jerk))
        fail_msg("camera %.3f px/frame^2, hip %.3f", max_jerk, max_hip_jerk);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* ---- issue 10: the walker reads, the kick and the energy shown ----- */

/* Pixels of colour C (within TOL) in rows Y0..Y1 of columns X0..X1. */
static long count_in(const struct picture *p, double x0, double y0, double x1, double y1,
                     struct kick_color c, int tol)
{
    struct kick_rect r = {x0, y0, x1 - x0, y1 - y0};
    return count_color(p, r, c, tol);
}

static void test_follow_camera_keeps_the_hip_in_the_middle(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 960, 540, 30, 1);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){24, 0.36, 0, 0}), 0);
    struct kick_render_run_input in = {"follow", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Follow", &in, 1, err, sizeof err), 0);
    /* Late frames, 8 m from the start: the hip stays within the middle
     * sixth of the panel (a camera left behind would have lost it). */
    size_t n = sc.tracks[0].n_clock;
    double worst = 0;
    for (size_t k = n / 2; k < n; k++) {
        struct kick_walker_view wv;
        kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, k, &wv);
        const struct kick_sample *s = &tr.samples[kick_scene_sample(&sc, 0, k)];
        double hx, hy;
        kick_walker_project(&wv, s->hip_x, s->hip_y, &hx, &hy);
        worst = fmax(worst, fabs(hx - (wv.r.x + 0.5 * wv.r.w)) / wv.r.w);
    }
    assert_true(tr.samples[tr.n_samples - 1].hip_x > 4.0);
    if (!(worst < 1.0 / 12))
        fail_msg("the hip strays %.3f of the panel's width from its middle", worst);
    kick_scene_free(&sc);
    /* view = fixed: one camera for every frame, the whole path inside it. */
    p.render.view = KICK_RENDER_FIXED;
    assert_int_equal(kick_scene_init(&sc, "Fixed", &in, 1, err, sizeof err), 0);
    struct kick_walker_view a, b;
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, 0, &a);
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, n - 1, &b);
    assert_true(a.cam_u == b.cam_u && a.scale == b.scale && a.ax == b.ax);
    double x0, y0, x1, y1;
    kick_walker_project(&a, tr.samples[0].hip_x, 0, &x0, &y0);
    kick_walker_project(&a, tr.samples[tr.n_samples - 1].hip_x, 0, &x1, &y1);
    assert_true(x0 > a.r.x && x1 < a.r.x + a.r.w && x1 - x0 > 0.6 * a.r.w);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* The pictures and the CSVs agree on forward (issue 31 item 7): a walk the
 * simulator records with growing x (trajectory.csv's hip_x) is drawn going
 * to the right, its footprints at the strikes' stance_x in order left to
 * right, and the floor's labels count up to the right. Garcia's walker,
 * three steps, the whole path in one fixed view. */
static void test_forward_is_to_the_right(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 960, 540, 30, 1);
    p.model = (struct kick_model){.hip_mass = 1.0, .foot_mass = 1e-7, .leg_length = 1.0,
                                  .gravity = 1.0, .slope = 0.009, .equations = KICK_EQ_DERIVED};
    p.impact.restitution = 0.0;
    p.events.max_step_time = 10.0;
    p.run = (struct kick_start){.phi1 = 0.2, .dphi1 = -0.2, .phi2 = 0.2, .dphi2 = 0.18,
                                .steps = 3, .duration = 100.0, .start = KICK_START_INITIAL};
    p.render.slowdown = 0.25;
    p.render.view = KICK_RENDER_FIXED;
    struct kick_trajectory tr;
    const struct kick_sim_options o = {.sample_dt = 0.05, .record_samples = 1};
    assert_int_equal(kick_simulate(&p, &o, &tr), 0);
    assert_int_equal(tr.n_strikes, 3);
    const struct kick_sample *first = &tr.samples[0], *last = &tr.samples[tr.n_samples - 1];
    assert_true(last->hip_x > first->hip_x + 0.9);
    struct kick_render_run_input in = {"forward", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Forward", &in, 1, err, sizeof err), 0);
    struct kick_walker_view wv;
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, 0, &wv);
    double x0, y0, x1, y1;
    kick_walker_project(&wv, first->hip_x, first->hip_y, &x0, &y0);
    kick_walker_project(&wv, last->hip_x, last->hip_y, &x1, &y1);
    print_message("hip_x %.3f -> %.3f m: drawn at x = %.0f -> %.0f px\n", first->hip_x,
                  last->hip_x, x0, x1);
    assert_true(x1 > x0 + 0.9 * wv.scale);
    double prev = -INFINITY;
    for (size_t k = 0; k < tr.n_strikes; k++) {
        double fx, fy;
        kick_walker_project(&wv, tr.strikes[k].stance_x, 0, &fx, &fy);
        assert_true(fx > prev);
        prev = fx;
    }
    /* the picture: the hip disc where the last sample's hip_x puts it */
    struct picture pic;
    render(&sc, KICK_VIEW_WALKER, 0, sc.tracks[0].n_clock - 1, &pic);
    const struct kick_sample *s = &tr.samples[kick_scene_sample(&sc, 0, sc.tracks[0].n_clock - 1)];
    kick_walker_project(&wv, s->hip_x, s->hip_y, &x1, &y1);
    assert_color(&pic, x1, y1, kick_render_theme()->color.hip, 40);
    free(pic.px);
    kick_scene_free(&sc);
    kick_trajectory_free(&tr);
}

/* The leg that stands is where the sample says; its colour is its leg's. */
static void leg_colours_at(struct kick_scene *sc, const struct kick_trajectory *tr, size_t frame,
                           struct kick_color stance, struct kick_color swing)
{
    struct picture pic;
    render(sc, KICK_VIEW_WALKER, 0, frame, &pic);
    struct kick_walker_view wv;
    kick_scene_walker_view(sc, KICK_VIEW_WALKER, 0, frame, &wv);
    const struct kick_sample *s = &tr->samples[kick_scene_sample(sc, 0, frame)];
    double hx, hy, sx, sy, fx, fy;
    kick_walker_project(&wv, s->hip_x, s->hip_y, &hx, &hy);
    kick_walker_project(&wv, s->stance_x, 0, &sx, &sy);
    kick_walker_project(&wv, s->foot_x, s->foot_y, &fx, &fy);
    assert_color(&pic, 0.5 * (hx + sx), 0.5 * (hy + sy), stance, 2);
    assert_color(&pic, 0.4 * hx + 0.6 * fx, 0.4 * hy + 0.6 * fy, swing, 2);
    free(pic.px);
}

static void test_legs_swap_roles_not_colours_at_a_strike(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 960, 540, 30, 1);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0, 0}), 0);
    struct kick_render_run_input in = {"swap", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Swap", &in, 1, err, sizeof err), 0);
    /* The last frame before the first strike and the first after it. */
    size_t before = (size_t)floor(tr.strikes[0].t / sc.dt - 1e-9) - 1, after = before + 2;
    assert_int_equal(tr.samples[kick_scene_sample(&sc, 0, before)].stance_leg, 0);
    assert_int_equal(tr.samples[kick_scene_sample(&sc, 0, after)].stance_leg, 1);
    /* Leg A stands, then swings; leg B swings, then stands. */
    leg_colours_at(&sc, &tr, before, th->color.leg_a, th->color.leg_b);
    leg_colours_at(&sc, &tr, after, th->color.leg_b, th->color.leg_a);
    kick_scene_free(&sc);
    synth_free(&tr);
}

static void test_legs_at_a_small_angle_stay_two_lines(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory tr;
    /* 0.035 rad between the legs. */
    assert_int_equal(synth_pose(&tr, &p, 0.02, 0.015, 1.0, 1.0, 0.0), 0);
    struct kick_render_run_input in = {"close", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Close", &in, 1, err, sizeof err), 0);
    struct picture pic;
    render(&sc, KICK_VIEW_WALKER, 0, 0, &pic);
    struct kick_walker_view wv;
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, 0, &wv);
    const struct kick_sample *s = &tr.samples[0];
    double hx, hy, sx, sy, fx, fy;
    kick_walker_project(&wv, s->hip_x, s->hip_y, &hx, &hy);
    kick_walker_project(&wv, s->stance_x, 0, &sx, &sy);
    kick_walker_project(&wv, s->foot_x, s->foot_y, &fx, &fy);
    /* 0.75 of the way down: across from one leg's centre to the other's
     * runs leg A, a light edge, then leg B. */
    double ax = hx + 0.75 * (sx - hx), ay = hy + 0.75 * (sy - hy);
    double bx = hx + 0.75 * (fx - hx), by = hy + 0.75 * (fy - hy);
    assert_true(fabs(bx - ax) > 0.6 * th->line.leg * kick_scene_scale(&sc) + 2);
    int seen_a = 0, seen_gap = 0, seen_b = 0;
    for (int i = 0; i <= 40; i++) {
        const uint8_t *px = pixel_at(&pic, ax + (bx - ax) * i / 40.0, ay + (by - ay) * i / 40.0);
        if (near_color(px, th->color.leg_a, 30))
            seen_a = 1;
        else if (seen_a && !seen_b && px[0] > 170 && px[1] > 170 && px[2] > 170)
            seen_gap = 1;
        else if (seen_gap && near_color(px, th->color.leg_b, 30))
            seen_b = 1;
    }
    if (!(seen_a && seen_gap && seen_b))
        fail_msg("legs 0.035 rad apart: leg A %d, edge %d, leg B %d", seen_a, seen_gap, seen_b);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* Rows of column X in the plot area tinted green (leg A's band). */
static int tinted_rows(const struct picture *pic, const struct kick_plot *p, double x)
{
    int n = 0;
    for (int y = (int)p->area.y + 2; y < (int)(p->area.y + p->area.h) - 2; y++) {
        const uint8_t *px = at(pic, (int)floor(x), y);
        n += px[1] - px[0] > 12 && px[1] - px[2] > 6;
    }
    return n;
}

static void test_kick_shading_where_a_leg_kicks(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    p.actuation.profile = KICK_PROFILE_PULSE;
    p.actuation.amplitude = 0.05;
    struct kick_trajectory tr;
    /* A bump on the stance leg over 0.1..0.6 of each step; leg A stands first. */
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0.05, 0}), 0);
    struct kick_render_run_input in = {"shade", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Shade", &in, 1, err, sizeof err), 0);
    struct picture pic;
    render(&sc, KICK_VIEW_ANGLES, 0, 0, &pic); /* the first frame: no curve yet but the faint */
    struct kick_plot ap, lp;
    kick_scene_angles_plot(&sc, KICK_VIEW_ANGLES, 0, &ap);
    assert_int_equal(kick_scene_lengths_plot(&sc, KICK_VIEW_ANGLES, 0, &lp), 1);
    assert_true(lp.area.y > ap.area.y + ap.area.h);
    assert_true(fabs(lp.area.x - ap.area.x) < 1e-9 && fabs(lp.area.w - ap.area.w) < 1e-9);
    double T = 0.36, px, py;
    assert_true(kick_scene_leg_kicks(&sc, 0, 0, 0.35 * T));
    assert_false(kick_scene_leg_kicks(&sc, 0, 1, 0.35 * T));
    assert_false(kick_scene_leg_kicks(&sc, 0, 0, 0.8 * T));
    /* Leg A kicks in step 1: shaded most of the height; after its bump:
     * nothing shaded; in step 2 leg B kicks, in its own colour (not green). */
    kick_plot_project(&ap, 0.35 * T, 0, &px, &py);
    int in_kick = tinted_rows(&pic, &ap, px), h = (int)ap.area.h - 4;
    kick_plot_project(&ap, 0.8 * T, 0, &px, &py);
    int after = tinted_rows(&pic, &ap, px);
    kick_plot_project(&ap, 1.35 * T, 0, &px, &py);
    int leg_b = tinted_rows(&pic, &ap, px);
    const uint8_t *b = at(&pic, (int)floor(px), (int)(ap.area.y + 5));
    if (!(in_kick > h * 8 / 10 && after == 0 && leg_b == 0 && b[0] < 250 && b[2] > b[1]))
        fail_msg("shaded rows: %d of %d in the kick, %d after it, %d green in leg B's", in_kick, h,
                 after, leg_b);
    /* The lengths panel is shaded the same way. */
    kick_plot_project(&lp, 0.35 * T, 0, &px, &py);
    assert_true(tinted_rows(&pic, &lp, px) > (int)(lp.area.h - 4) * 6 / 10);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* A strike whose impulse is small beside the scene's largest has a short
 * arrow; its label still stands clear of the floor: above the floor line
 * beside the arrow, none of it on the line or in the ground below (a label
 * placed only by the tip's height sat across the line). */
static void test_a_short_impulse_arrow_s_label_stays_off_the_floor(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0, 0}), 0);
    for (size_t k = 0; k < tr.n_strikes; k++) { /* straight up; the first the largest */
        tr.strikes[k].impulse_normal = k == 0 ? 1.0 : 0.02;
        tr.strikes[k].impulse_tangential = 0;
        tr.strikes[k].push_impulse = 0;
    }
    struct kick_render_run_input in = {"short", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Short", &in, 1, err, sizeof err), 0);
    const struct kick_strike *st = &tr.strikes[1];
    size_t frame = (size_t)ceil(st->t / sc.dt - 1e-9);
    size_t first;
    assert_int_equal(kick_scene_held_strikes(&sc, 0, frame, &first), 1);
    assert_int_equal(first, 1);
    struct kick_walker_view wv;
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, frame, &wv);
    double x0, y0, x1, y1;
    kick_walker_project(&wv, st->stance_x, 0, &x0, &y0);
    kick_walker_project(&wv, st->stance_x, st->impulse_normal * 0.3 * sc.tracks[0].l_max, &x1,
                        &y1);
    const double fs = th->font.legend * kick_scene_scale(&sc);
    assert_true(y0 - y1 < 0.5 * fs); /* the arrow is shorter than its label is tall */
    struct picture pic;
    render(&sc, KICK_VIEW_WALKER, 0, frame, &pic);
    /* The label is to the right of an upright arrow (the arrow's own column left out). */
    const double lx0 = x0 + 0.4 * fs, lx1 = x0 + 8 * fs;
    long above = count_in(&pic, lx0, y0 - 2 * fs, lx1, y0 - 2, th->color.impulse, 40);
    long on_floor = count_in(&pic, lx0, y0 - 1, lx1, y0 + fs, th->color.impulse, 60);
    if (!(above > 50 && on_floor == 0))
        fail_msg("the label: %ld px above the floor line, %ld on it or below", above, on_floor);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

static void test_impulse_arrows_at_a_push_off_and_torque_arc(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0, 0}), 0);
    tr.strikes[0].push_impulse = 0.5;
    tr.strikes[0].impulse_normal = 0.9;
    tr.strikes[0].impulse_tangential = 0.3;
    struct kick_render_run_input in = {"push", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Push", &in, 1, err, sizeof err), 0);
    assert_true(fabs(sc.impulse_max - hypot(0.9, 0.3)) < 1e-12);
    size_t at_strike = (size_t)ceil(tr.strikes[0].t / sc.dt - 1e-9);
    size_t held = at_strike + 5, gone = at_strike + 9;
    size_t first;
    assert_int_equal(kick_scene_held_strikes(&sc, 0, at_strike, &first), 1);
    assert_int_equal(first, 0);
    assert_int_equal(kick_scene_held_strikes(&sc, 0, gone, &first), 0);
    struct kick_walker_view wv;
    kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, at_strike, &wv);
    /* Above the floor only (the legend below shows both colours). */
    double top = wv.r.y, floor_y = wv.ay - 4;
    struct picture a, b, c;
    render(&sc, KICK_VIEW_WALKER, 0, at_strike, &a);
    render(&sc, KICK_VIEW_WALKER, 0, held, &b);
    render(&sc, KICK_VIEW_WALKER, 0, gone, &c);
    long push_a = count_in(&a, wv.r.x, top, wv.r.x + wv.r.w, floor_y, th->color.push, 20);
    long imp_a = count_in(&a, wv.r.x, top, wv.r.x + wv.r.w, floor_y, th->color.impulse, 20);
    long push_c = count_in(&c, wv.r.x, top, wv.r.x + wv.r.w, floor_y, th->color.push, 40);
    long imp_c = count_in(&c, wv.r.x, top, wv.r.x + wv.r.w, floor_y, th->color.impulse, 40);
    if (!(push_a > 200 && imp_a > 200 && push_c == 0 && imp_c == 0))
        fail_msg("push %ld, strike %ld px at the strike; %ld, %ld once gone", push_a, imp_a,
                 push_c, imp_c);
    /* Held a few frames, fading: still there, lighter. */
    struct kick_color faded = kick_color_mix(th->color.push, th->color.background, 0.7 * 5 / 8.0);
    assert_true(count_in(&b, wv.r.x, top, wv.r.x + wv.r.w, floor_y, faded, 12) > 100);
    /* The push arrow starts at the hip and points along the trailing leg,
     * away from its foot (up and forward: to the right in the picture). */
    const struct kick_sample *pre = NULL;
    for (size_t i = 0; i < tr.n_samples && !pre; i++)
        if (tr.samples[i].t == tr.strikes[0].t && tr.samples[i].step == 0)
            pre = &tr.samples[i];
    assert_non_null(pre);
    double hx, hy;
    kick_walker_project(&wv, pre->hip_x, pre->hip_y, &hx, &hy);
    assert_true(count_in(&a, hx, hy - 0.3 * wv.scale, hx + 0.3 * wv.scale, hy - 4,
                         th->color.push, 20) > 100);
    free(a.px);
    free(b.px);
    free(c.px);
    kick_scene_free(&sc);
    /* A hip torque: an arc around the hip, only while it acts. */
    for (size_t i = 0; i < tr.n_samples; i++)
        tr.samples[i].hip_torque = i < tr.n_samples / 2 ? 3.0 : 0.0;
    assert_int_equal(kick_scene_init(&sc, "Torque", &in, 1, err, sizeof err), 0);
    struct picture t1, t2;
    size_t k1 = 2, k2 = sc.tracks[0].n_clock - 2;
    render(&sc, KICK_VIEW_WALKER, 0, k1, &t1);
    render(&sc, KICK_VIEW_WALKER, 0, k2, &t2);
    for (int i = 0; i < 2; i++) {
        size_t k = i ? k2 : k1;
        kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, k, &wv);
        const struct kick_sample *s = &tr.samples[kick_scene_sample(&sc, 0, k)];
        kick_walker_project(&wv, s->hip_x, s->hip_y, &hx, &hy);
        double R = 0.25 * wv.scale;
        long n = count_in(i ? &t2 : &t1, hx - R, hy - R, hx + R, hy + R, th->color.torque, 20);
        if (i ? n != 0 : n < 80)
            fail_msg("frame %zu: %ld torque pixels around the hip", k, n);
    }
    free(t1.px);
    free(t2.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* Feedback (issue 31 item 5): the value it set at each strike is written
 * beside the hip, in its unit and the colour of what it sets, for the step
 * that starts there, and the slide's legend keeps its entry when it has no
 * room for every one (the hip torque's was the first to go). */
static void test_feedback_s_value_is_labelled_at_the_hip(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1920, 1080, 30, 1);
    struct kick_trajectory tr, open;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0, 0}), 0);
    assert_int_equal(synth_walk(&open, &p, &(struct synth_opts){3, 0.36, 0, 0}), 0);
    tr.feedback = KICK_FEEDBACK_HIP_TORQUE;
    tr.feedback_start = 0.25;
    const double set[3] = {-0.0376, 1.5e-9, 0};
    const char *want[4] = {"feedback \u03c4 = 0.25 N m", "feedback \u03c4 = \u22120.038 N m",
                           "feedback \u03c4 = 1.5\u00d710\u207b\u2079 N m",
                           "feedback \u03c4 = 0 N m"};
    for (size_t k = 0; k < 3; k++)
        tr.strikes[k].feedback_value = set[k];
    for (size_t i = 0; i < tr.n_samples; i++)
        tr.samples[i].hip_torque = 0.25 * cos(tr.samples[i].t);
    struct kick_render_run_input in[2] = {{"open_loop", &p, &open, NULL}, {"feedback", &p, &tr, NULL}};
    struct kick_scene sc;
    char err[512], line[128];
    assert_int_equal(kick_scene_init(&sc, "Feedback", in, 2, err, sizeof err), 0);
    assert_int_equal(kick_scene_feedback_label(&sc, 0, 0.1, line, sizeof line), 0);
    assert_string_equal(line, "");
    for (size_t k = 0; k <= 3; k++) {
        const double t = k == 0 ? 0.1 : tr.strikes[k - 1].t + 0.05;
        assert_int_equal(kick_scene_feedback_label(&sc, 1, t, line, sizeof line), 1);
        if (strcmp(line, want[k]))
            fail_msg("at t = %.2f s: \"%s\", expected \"%s\"", t, line, want[k]);
    }
    /* at the strike's own instant it is that strike's value already */
    assert_int_equal(kick_scene_feedback_label(&sc, 1, tr.strikes[0].t, line, sizeof line), 1);
    assert_string_equal(line, want[1]);
    /* drawn: torque-coloured text beside the hip, ahead of the arc (none
     * in the run without feedback), and the legend's entry in the ground */
    const size_t frame = (size_t)ceil((tr.strikes[0].t + 0.05) / sc.dt);
    struct picture pic;
    render(&sc, KICK_VIEW_SLIDE, 0, frame, &pic);
    for (size_t run = 0; run < 2; run++) {
        struct kick_walker_view wv;
        kick_scene_walker_view(&sc, KICK_VIEW_SLIDE, run, frame, &wv);
        const struct kick_sample *s = &in[run].tr->samples[kick_scene_sample(&sc, run, frame)];
        double hx, hy;
        kick_walker_project(&wv, s->hip_x, s->hip_y, &hx, &hy);
        const double fs = th->font.legend * kick_scene_scale(&sc), gap = 0.24 * wv.scale;
        long text = count_in(&pic, hx + gap, hy - fs, wv.r.x + wv.r.w, hy + fs, th->color.torque, 30);
        long legend = count_in(&pic, wv.r.x, wv.ay + 2 * fs, wv.r.x + wv.r.w, wv.r.y + wv.r.h,
                               th->color.torque, 30);
        print_message("run %zu: %ld label, %ld legend pixels in the torque's colour\n", run, text,
                      legend);
        if (run == 0 ? text != 0 || legend != 0 : text < 150 || legend < 20)
            fail_msg("run %zu: %ld label, %ld legend pixels in the torque's colour", run, text,
                     legend);
    }
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
    synth_free(&open);
}

/* A synthetic walk with the energies the energy picture reads. */
static void energy_walk(struct kick_trajectory *tr, const struct kick_params *p)
{
    assert_int_equal(synth_walk(tr, p, &(struct synth_opts){3, 0.36, 0, 0}), 0);
    double work = 0;
    for (size_t i = 0; i < tr->n_samples; i++) {
        struct kick_sample *s = &tr->samples[i];
        s->kinetic = 0.3 + 0.2 * sin(10 * s->t);
        if (i > 0 && s->t > tr->samples[i - 1].t)
            work += 0.5 * (s->t - tr->samples[i - 1].t); /* 0.5 W of drives */
        s->work = work;
    }
    for (size_t k = 0; k < tr->n_strikes; k++) {
        /* 1.2 J lost at each strike, in the strike and in its post sample */
        struct kick_strike *st = &tr->strikes[k];
        st->energy_post = st->energy_pre - 1.2;
        st->impact_loss = 1.2;
        for (size_t i = 1; i < tr->n_samples; i++)
            if (tr->samples[i].t == st->t && tr->samples[i - 1].t == st->t)
                tr->samples[i].energy = st->energy_post;
        tr->strikes[k].actuator_work = 0.18;
        for (int g = 0; g < 3; g++) {
            tr->strikes[k].ke_pre[g] = g == 1 ? 2.0 : 0.2 * g;
            tr->strikes[k].ke_free[g] = g == 1 ? 0.3 : 0.25;
            tr->strikes[k].ke_post[g] = g == 1 ? 0.05 : 0.2;
        }
    }
}

/* Run NAME's energy picture (a scene titled TITLE) drawn into PIC, with the
 * plots it draws: energies PE, ledger per step PL, per mass PM. */
static void energy_picture(const char *name, const char *title, const struct kick_params *p,
                           const struct kick_trajectory *tr, struct kick_scene *sc,
                           struct picture *pic, struct kick_plot *pe, struct kick_plot *pl,
                           struct kick_plot *pm)
{
    const struct kick_render_run_input in = {name, p, tr, NULL};
    char err[512];
    assert_int_equal(kick_scene_init(sc, title, &in, 1, err, sizeof err), 0);
    render(sc, KICK_VIEW_ENERGY, 0, 0, pic);
    kick_scene_energy_plots(sc, 0, pe, pl, pm);
}

static void test_energy_picture_curves_steps_and_bars(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory tr;
    energy_walk(&tr, &p);
    struct kick_scene sc;
    struct picture pic;
    struct kick_plot pe, pl, pm;
    energy_picture("energy", "Energy", &p, &tr, &sc, &pic, &pe, &pl, &pm);
    double px, py, px1, py1;
    /* The total (text colour) and the kinetic energy where their data go. */
    const struct kick_sample *s = &tr.samples[5];
    kick_plot_project(&pe, s->t, s->energy, &px, &py);
    assert_color(&pic, px, py, th->color.text, 40);
    kick_plot_project(&pe, s->t, s->kinetic, &px, &py);
    assert_color(&pic, px, py, th->color.hip, 40);
    /* A strike: a drop in the loss colour from before to after. */
    const struct kick_strike *st = &tr.strikes[1];
    kick_plot_project(&pe, st->t, st->energy_pre, &px, &py);
    kick_plot_project(&pe, st->t, st->energy_post, &px1, &py1);
    assert_true(py1 - py > 6);
    assert_color(&pic, px, 0.5 * (py + py1), th->color.impulse, 30);
    /* The drives' work as a ramp: start + work, dashed in the push colour,
     * somewhere within 3 px of where it belongs. */
    const struct kick_sample *r = &tr.samples[tr.n_samples - 3];
    kick_plot_project(&pe, r->t, tr.samples[0].energy + r->work, &px, &py);
    assert_true(count_in(&pic, px - 12, py - 3, px + 12, py + 4, th->color.push, 40) > 6);
    /* The ledger: step 2's loss and work as bars, half their height in. */
    kick_plot_project(&pl, 2 - 0.18, 0.5 * tr.strikes[1].impact_loss, &px, &py);
    assert_color(&pic, px, py, th->color.impulse, 2);
    kick_plot_project(&pl, 2 + 0.18, 0.5 * 0.18, &px, &py);
    assert_color(&pic, px, py, th->color.push, 2);
    kick_plot_project(&pl, 2 + 0.18, 0.18 * 1.15, &px, &py);
    assert_color(&pic, px, py, th->color.background, 0);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

static void test_energy_per_mass_bars(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory tr;
    energy_walk(&tr, &p);
    struct kick_scene sc;
    struct picture pic;
    struct kick_plot pe, pl, pm;
    energy_picture("masses", "Masses", &p, &tr, &sc, &pic, &pe, &pl, &pm);
    /* The striking foot (group 2): before (muted) 2.0 J high, after the
     * impulse 0.3 J, after the pin 0.05 J: bar tops where the data are. */
    const struct kick_color cols[3] = {
        th->color.muted, kick_color_mix(th->color.impulse, th->color.background, 0.5),
        th->color.impulse};
    const double want[3] = {2.0, 0.3, 0.05};
    for (int b = 0; b < 3; b++) {
        double x = 2 - 0.36 + 0.24 * b + 0.1, px, py0, py1;
        kick_plot_project(&pm, x, 0, &px, &py0);
        kick_plot_project(&pm, x, want[b], &px, &py1);
        int top = (int)floor(py0) - 1;
        while (top > pm.area.y && near_color(at(&pic, (int)px, top - 1), cols[b], 3))
            top--;
        if (fabs(top - py1) > 2)
            fail_msg("bar %d of the striking foot: top at %d px, expected %.1f", b, top, py1);
    }
    /* The hip's before bar is lower than the striking foot's. */
    double px, py;
    kick_plot_project(&pm, 1 - 0.36 + 0.1, 0.5, &px, &py);
    assert_color(&pic, px, py, th->color.background, 0);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* A push-off just before the strike that pays for it exactly (lesson 4):
 * the total does not move across the strike, but the picture still shows
 * both, a rise in the push colour and beside it the drop in the loss
 * colour, each as tall as its energy. */
static void test_energy_push_and_strike_drawn_apart(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory tr;
    energy_walk(&tr, &p);
    for (size_t k = 0; k < tr.n_strikes; k++) {
        struct kick_strike *st = &tr.strikes[k];
        st->push_work = 1.2; /* puts back what the strike takes */
        st->push_impulse = 0.5;
        st->push_after = 0;
        st->energy_post = st->energy_pre;
        for (size_t i = 1; i < tr.n_samples; i++)
            if (tr.samples[i].t == st->t && tr.samples[i - 1].t == st->t)
                tr.samples[i].energy = st->energy_post;
    }
    struct kick_scene sc;
    struct picture pic;
    struct kick_plot pe, pl, pm;
    energy_picture("push", "Push", &p, &tr, &sc, &pic, &pe, &pl, &pm);
    const struct kick_strike *st = &tr.strikes[0];
    const double lw = 2.2 * th->line.curve * kick_scene_scale(&sc);
    double px, py0, py1;
    kick_plot_project(&pe, st->t, st->energy_pre, &px, &py0);
    kick_plot_project(&pe, st->t, st->energy_pre + 1.2, &px, &py1);
    /* two thirds of the way up, left of the strike: the push; right: the loss */
    const double y = py0 + (py1 - py0) * 0.66;
    assert_color(&pic, px - 0.5 * lw, y, th->color.push, 40);
    assert_color(&pic, px + 0.5 * lw, y, th->color.impulse, 40);
    /* the spike's top stands where the push took the total */
    int top = (int)floor(y);
    while (top > pe.area.y && near_color(at(&pic, (int)(px - 0.5 * lw), top - 1), th->color.push, 40))
        top--;
    if (fabs(top - py1) > 2.5)
        fail_msg("the push's rise ends at %d px, expected %.1f", top, py1);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

static void test_own_or_shared_axes(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory a, b;
    assert_int_equal(synth_walk(&a, &p, &(struct synth_opts){2, 0.36, 0, 0}), 0);
    assert_int_equal(synth_walk(&b, &p, &(struct synth_opts){2, 0.36, 0, 0}), 0);
    for (size_t i = 0; i < b.n_samples; i++) { /* run b swings half as far */
        b.samples[i].phi1 *= 0.5;
        b.samples[i].phi2 *= 0.5;
    }
    struct kick_render_run_input in[2] = {{"wide", &p, &a, NULL}, {"narrow", &p, &b, NULL}};
    struct kick_scene sc;
    char err[512];
    struct kick_plot p0, p1;
    for (int shared = 0; shared < 2; shared++) {
        p.render.axes = shared ? KICK_AXES_SHARED : KICK_AXES_OWN;
        assert_int_equal(kick_scene_init(&sc, "Axes", in, 2, err, sizeof err), 0);
        kick_scene_phase_plot(&sc, KICK_VIEW_SLIDE, 0, &p0);
        kick_scene_phase_plot(&sc, KICK_VIEW_SLIDE, 1, &p1);
        if (shared)
            assert_true(p0.x.lo == p1.x.lo && p0.x.hi == p1.x.hi);
        else
            assert_true(p1.x.hi < 0.7 * p0.x.hi && p1.x.lo > 0.7 * p0.x.lo);
        /* Run b's largest angle sits near its plot's right edge on its own
         * axes, near the middle on the shared ones. */
        struct picture pic;
        render(&sc, KICK_VIEW_SLIDE, 0, sc.n_frames - 1, &pic);
        double px, py;
        const struct kick_sample *s = &b.samples[0]; /* phi2 = 0.1, dphi2 as drawn */
        kick_plot_project(&p1, s->phi2, s->dphi2, &px, &py);
        double f = (px - p1.area.x) / p1.area.w;
        assert_true(shared ? f < 0.8 : f > 0.85);
        const uint8_t *c = pixel_at(&pic, px, py);
        assert_true(c[0] > 150 && c[1] < 90); /* on the red swing curve */
        free(pic.px);
        kick_scene_free(&sc);
    }
    synth_free(&a);
    synth_free(&b);
}

/* Runs of one lesson that end at different times share one time axis by
 * default (render.axes = time), not three (issue 32, lesson 3: 0-0.46,
 * 0-0.42, 0-0.38 s); own keeps each run's. */
static void test_runs_share_the_time_axis_by_default(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    kick_params_default(&p);
    assert_int_equal(p.render.axes, KICK_AXES_TIME);
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory a, b;
    assert_int_equal(synth_walk(&a, &p, &(struct synth_opts){3, 0.36, 0, 0}), 0);
    assert_int_equal(synth_walk(&b, &p, &(struct synth_opts){1, 0.36, 0, 0}), 0);
    struct kick_render_run_input in[2] = {{"long", &p, &a, NULL}, {"short", &p, &b, NULL}};
    struct kick_scene sc;
    char err[512];
    for (int k = 0; k < 2; k++) {
        p.render.axes = k ? KICK_AXES_TIME : KICK_AXES_OWN;
        assert_int_equal(kick_scene_init(&sc, "Time", in, 2, err, sizeof err), 0);
        struct kick_plot p0, p1;
        kick_scene_angles_plot(&sc, KICK_VIEW_SLIDE, 0, &p0);
        kick_scene_angles_plot(&sc, KICK_VIEW_SLIDE, 1, &p1);
        double end_a = a.samples[a.n_samples - 1].t, end_b = b.samples[b.n_samples - 1].t;
        assert_true(fabs(p0.x.hi - end_a) < 1e-12);
        if (k)
            assert_true(fabs(p1.x.hi - end_a) < 1e-12); /* the longer run's end */
        else
            assert_true(fabs(p1.x.hi - end_b) < 1e-12);
        /* Its angles keep their own range: only time is shared. */
        assert_true(p1.y.lo == sc.tracks[1].angle.lo);
        kick_scene_free(&sc);
    }
    synth_free(&a);
    synth_free(&b);
}

/* A synthetic walk whose swing foot goes down through the floor half-way
 * through each step (a scuff at (k + 1/2) T) and lands from below. */
static void scuffing_walk(struct kick_trajectory *tr, const struct kick_params *p, int steps,
                          double T)
{
    assert_int_equal(synth_walk(tr, p, &(struct synth_opts){steps, T, 0, 0}), 0);
    for (size_t i = 0; i < tr->n_samples; i++) {
        struct kick_sample *s = &tr->samples[i];
        double x = (s->t - s->step * T) / T;
        s->foot_y = 0.02 * sin(M_PI * x) * (0.5 - x);
    }
}

/* Lesson 1's Q2: the swing foot's height under the angle plot, on its time
 * axis, with the floor (its line at height 0, the ground under it) and
 * each scuff marked (a ring in the fall colour on the floor line). */
static void test_the_foot_panel_marks_the_floor_and_the_scuffs(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1920, 1080, 30, 1);
    struct kick_trajectory tr;
    const double T = 0.36;
    scuffing_walk(&tr, &p, 2, T);
    struct kick_render_run_input in = {"foot", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Foot", &in, 1, err, sizeof err), 0);
    assert_true(sc.tracks[0].foot_matters);
    double t[8];
    assert_int_equal(kick_scene_scuffs(&sc, 0, t, 8), 3); /* two steps and the half after */
    for (int k = 0; k < 3; k++)
        if (fabs(t[k] - (k + 0.5) * T) > 0.01 * T)
            fail_msg("scuff %d at %.4f s, expected %.4f", k, t[k], (k + 0.5) * T);
    struct kick_angle_plots P;
    kick_scene_angle_plots(&sc, KICK_VIEW_POSTER, 0, sc.n_frames - 1, &P);
    assert_true(P.has_foot);
    assert_true(P.foot.area.y > P.angles.area.y + P.angles.area.h);
    assert_true(fabs(P.foot.area.x - P.angles.area.x) < 1e-9 &&
                fabs(P.foot.area.w - P.angles.area.w) < 1e-9);
    assert_true(P.foot.y.lo < 0 && P.foot.y.hi > 0.004);
    struct picture pic;
    render(&sc, KICK_VIEW_POSTER, 0, 0, &pic);
    double px, py, gx, gy;
    /* The floor line at y = 0, away from the curve and the rings. */
    kick_plot_project(&P.foot, 0.25 * T, 0, &px, &py);
    assert_color(&pic, px, py, th->color.floor, 40);
    /* The ground under it. */
    kick_plot_project(&P.foot, 0.25 * T, 0.5 * P.foot.y.lo, &gx, &gy);
    if (gy - py > 3)
        assert_color(&pic, gx, gy, th->color.ground, 6);
    /* A ring at each scuff: the fall colour around the point. */
    for (int k = 0; k < 2; k++) {
        kick_plot_project(&P.foot, t[k], 0, &px, &py);
        double r = 0.45 * th->font.legend * P.foot.s;
        long n = count_in(&pic, px - 1.5 * r, py - 1.5 * r, px + 1.5 * r, py + 1.5 * r,
                          th->color.fall, 40);
        if (n < 20)
            fail_msg("scuff %d: %ld px of the ring at (%.0f, %.0f)", k, n, px, py);
    }
    /* Elsewhere on the floor line no ring. */
    kick_plot_project(&P.foot, 0.2 * T, 0, &px, &py);
    assert_true(count_in(&pic, px - 8, py - 8, px + 8, py + 8, th->color.fall, 40) == 0);
    free(pic.px);
    kick_scene_free(&sc);
    /* A foot that never touches the floor mid-step with scuffing ignored
     * does not matter: no panel. */
    for (size_t i = 0; i < tr.n_samples; i++)
        tr.samples[i].foot_y = fabs(tr.samples[i].foot_y);
    assert_int_equal(kick_scene_init(&sc, "Foot", &in, 1, err, sizeof err), 0);
    assert_false(sc.tracks[0].foot_matters);
    kick_scene_angle_plots(&sc, KICK_VIEW_POSTER, 0, 0, &P);
    assert_false(P.has_foot);
    kick_scene_free(&sc);
    /* With scuffing a fall it does. */
    p.events.scuffing = KICK_SCUFF_FALL;
    assert_int_equal(kick_scene_init(&sc, "Foot", &in, 1, err, sizeof err), 0);
    assert_true(sc.tracks[0].foot_matters);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* Thirty steps on one time axis are a solid stripe (issue 32, lesson 4):
 * a run of many steps shows its last few, the window ending at the frame's
 * time; the still shows the run's end. Few steps: the whole run. */
static void test_many_steps_show_a_window(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1920, 1080, 30, 1);
    p.actuation.profile = KICK_PROFILE_PULSE;
    p.actuation.amplitude = 0.05;
    struct kick_trajectory tr;
    const double T = 0.36;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){30, T, 0.05, 0}), 0);
    struct kick_render_run_input in = {"many", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Many", &in, 1, err, sizeof err), 0);
    const double w = sc.tracks[0].window, end = tr.samples[tr.n_samples - 1].t;
    if (!(w > 3 * T && w < 5 * T))
        fail_msg("window %.3f s for steps of %.3f s", w, T);
    struct kick_angle_plots P;
    kick_scene_angle_plots(&sc, KICK_VIEW_POSTER, 0, sc.n_frames - 1, &P);
    assert_true(fabs(P.angles.x.hi - end) < 1e-9 && fabs(P.angles.x.lo - (end - w)) < 1e-9);
    assert_true(P.has_lengths || P.has_foot);
    assert_true((P.has_foot ? P.foot : P.lengths).x.lo == P.angles.x.lo);
    /* Mid-run, the window ends at the frame's time; at the start it is [0, w]. */
    size_t mid = sc.tracks[0].n_clock / 2;
    double t_mid = tr.samples[kick_scene_sample(&sc, 0, mid)].t;
    kick_scene_angle_plots(&sc, KICK_VIEW_SLIDE, 0, mid, &P);
    assert_true(fabs(P.angles.x.hi - t_mid) < 1e-9);
    kick_scene_angle_plots(&sc, KICK_VIEW_SLIDE, 0, 1, &P);
    assert_true(P.angles.x.lo == 0 && fabs(P.angles.x.hi - w) < 1e-9);
    /* The still: each column of the angle plot crosses the swing curve a
     * few times at most, not a stripe of it (about 8 px a column, not 60). */
    struct picture pic;
    render(&sc, KICK_VIEW_POSTER, 0, 0, &pic);
    kick_scene_angle_plots(&sc, KICK_VIEW_POSTER, 0, sc.n_frames - 1, &P);
    struct kick_rect a = P.angles.area;
    long red = count_color(&pic, a, th->color.swing, 40);
    double per_column = (double)red / a.w;
    if (per_column > 16)
        fail_msg("%.1f swing-curve px per column of the angle plot: a stripe", per_column);
    /* Frames keep the same pixels however they are asked for. */
    struct picture f1, f2;
    render(&sc, KICK_VIEW_SLIDE, 0, mid, &f1);
    render(&sc, KICK_VIEW_SLIDE, 0, 2, &f2);
    free(f2.px);
    render(&sc, KICK_VIEW_SLIDE, 0, mid, &f2);
    assert_memory_equal(f1.px, f2.px, (size_t)f1.w * f1.h * CH);
    free(f1.px);
    free(f2.px);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&tr);
}

/* Every mark has a legend entry (issue 32, lesson 4): the walker's legend
 * wraps onto more rows instead of dropping the hip torque and the glow of
 * an extending leg; the run's label wraps under its readout instead of
 * being cut; the kick bands' swatches are the bands' colours, and a leg
 * that kicks all through its run is not shaded (lesson 4's paper_figure5
 * was a grey plot under a light-green swatch). */
static void test_every_mark_has_its_legend_entry(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1920, 1080, 30, 1);
    p.actuation.profile = KICK_PROFILE_PULSE;
    p.actuation.amplitude = 0.05;
    struct kick_trajectory a, b;
    assert_int_equal(synth_walk(&a, &p, &(struct synth_opts){3, 0.36, 0.05, 0}), 0);
    assert_int_equal(synth_walk(&b, &p, &(struct synth_opts){3, 0.36, 0.05, 0}), 0);
    a.strikes[0].push_impulse = 0.5;
    for (size_t i = 0; i < a.n_samples; i++)
        a.samples[i].hip_torque = 1.0;
    /* Run b's legs both change length all through the run. */
    for (size_t i = 0; i < b.n_samples; i++) {
        b.samples[i].dl1 = 0.1;
        b.samples[i].dl2 = -0.1;
    }
    const char *label = "P = 0.6 N s, timing = before, k = 60 N m/rad, profile = pulse, legs = "
                        "swing, A = \u22120.04 m, delay = 0.1 s, width = 0.2 s";
    struct kick_render_run_input in[2] = {{"pushed_off", &p, &a, label}, {"sine", &p, &b, "x"}};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Legend", in, 2, err, sizeof err), 0);
    assert_true(sc.legend_rows[KICK_VIEW_SLIDE] >= 2);
    assert_int_equal(sc.label_lines[KICK_VIEW_SLIDE], 2);
    struct picture pic;
    render(&sc, KICK_VIEW_SLIDE, 0, 0, &pic);
    struct kick_walker_view wv;
    kick_scene_walker_view(&sc, KICK_VIEW_SLIDE, 0, 0, &wv);
    /* In the ground: the torque's swatch and the glow's. */
    double g0 = wv.ay + 4, g1 = wv.r.y + wv.r.h;
    long torque = count_in(&pic, wv.r.x, g0, wv.r.x + wv.r.w, g1, th->color.torque, 12);
    struct kick_color glow = kick_color_mix(th->color.actuated, th->color.background,
                                            1.0 - 0.6 * th->color.actuated.a / 255.0);
    long glowing = count_in(&pic, wv.r.x, g0, wv.r.x + wv.r.w, g1, glow, 16);
    if (!(torque > 20 && glowing > 20))
        fail_msg("legend swatches in the ground: %ld px torque, %ld px glow", torque, glowing);
    /* The label's second line: bold ink under the first. */
    double s = kick_scene_scale(&sc), fs = th->font.readout * s;
    double ly = wv.r.y + 18 * s + 1.25 * fs;
    double lh = kick_text_line_height(KICK_FACE_BOLD, th->font.legend * s);
    long second = count_in(&pic, wv.r.x, ly + lh, wv.r.x + wv.r.w * 0.5, ly + 2 * lh,
                           th->color.hip, 40);
    if (second < 50)
        fail_msg("%ld px of the label's second line", second);
    /* The title bar's band swatches are the colours of the bands drawn. */
    struct kick_layout L;
    kick_scene_layout(&sc, KICK_VIEW_SLIDE, 0, &L);
    struct kick_color band_a = kick_color_mix(th->color.leg_a, th->color.background,
                                              1.0 - 0x38 / 255.0);
    long in_title = count_color(&pic, L.title, band_a, 3);
    struct kick_angle_plots P;
    kick_scene_angle_plots(&sc, KICK_VIEW_SLIDE, 0, 0, &P);
    double px, py;
    kick_plot_project(&P.angles, 0.35 * 0.36, P.angles.y.hi, &px, &py);
    const uint8_t *c = pixel_at(&pic, px, py + 3);
    if (!(in_title > 50 && near_color(c, band_a, 3)))
        fail_msg("%ld px of leg A's band swatch in the title; the band is #%02x%02x%02x", in_title,
                 c[0], c[1], c[2]);
    /* Run b: no band over its angle plot (background between the curves). */
    kick_scene_angle_plots(&sc, KICK_VIEW_SLIDE, 1, 0, &P);
    struct kick_rect top = {P.angles.area.x + 4, P.angles.area.y + 2, P.angles.area.w - 8, 6};
    long bg = count_color(&pic, top, th->color.background, 2);
    if (bg < (long)(0.8 * top.w * top.h))
        fail_msg("run b's angle plot is shaded: %ld of %.0f px background", bg, top.w * top.h);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&a);
    synth_free(&b);
}

static void test_a_run_without_pictures_is_left_off_the_slide(void **state)
{
    (void)state;
    struct kick_params p, none;
    synth_params(&p, 480, 270, 10, 1);
    none = p;
    none.render.pictures = 0;
    struct kick_trajectory a, b, c;
    assert_int_equal(synth_walk(&a, &p, &(struct synth_opts){2, 0.36, 0, 0}), 0);
    assert_int_equal(synth_walk(&b, &p, &(struct synth_opts){6, 0.36, 0, 0}), 0);
    assert_int_equal(synth_walk(&c, &p, &(struct synth_opts){2, 0.4, 0, 1}), 0);
    struct kick_render_run_input three[3] = {
        {"a", &p, &a, NULL}, {"hidden", &none, &b, NULL}, {"c", &p, &c, NULL}};
    char *dir = make_tmp(), err[512], path[1200];
    struct kick_render_status st = {NULL, 0};
    assert_int_equal(kick_render_lesson_slide("Hide", three, 3, dir, &st, err, sizeof err), 0);
    /* The slide is the one of runs a and c: frame for frame, pixel for
     * pixel, and as long as theirs (the hidden run walks longer). */
    const struct kick_render_run_input two[2] = {three[0], three[2]};
    struct kick_scene sc;
    assert_int_equal(kick_scene_init(&sc, "Hide", two, 2, err, sizeof err), 0);
    snprintf(path, sizeof path, "%s/frame_%05zu.png", dir, sc.n_frames + 1);
    assert_int_not_equal(access(path, F_OK), 0);
    const size_t picks[2] = {3, sc.n_frames - 1};
    for (int i = 0; i < 2; i++) {
        snprintf(path, sizeof path, "%s/frame_%05zu.png", dir, picks[i] + 1);
        uint8_t *rgb;
        int w, h;
        assert_int_equal(kick_png_read(path, &rgb, &w, &h, err, sizeof err), 0);
        struct picture pic;
        render(&sc, KICK_VIEW_SLIDE, 0, picks[i], &pic);
        for (size_t j = 0; j < (size_t)w * h; j++)
            if (memcmp(rgb + 3 * j, pic.px + CH * j, 3))
                fail_msg("%s: pixel %zu is not the two-run slide's", path, j);
        free(rgb);
        free(pic.px);
    }
    kick_scene_free(&sc);
    /* Nothing to show: nothing written. */
    remove_tree(dir);
    mkdir(dir, 0700);
    const struct kick_render_run_input only[1] = {{"hidden", &none, &b, NULL}};
    assert_int_equal(kick_render_lesson_slide("Hide", only, 1, dir, &st, err, sizeof err), 0);
    assert_non_null(dir);
    snprintf(path, sizeof path, "%s/frame_00001.png", dir ? dir : ".");
    assert_int_not_equal(access(path, F_OK), 0);
    remove_tree(dir);
    free(dir);
    synth_free(&a);
    synth_free(&b);
    synth_free(&c);
}

/* A side-by-side of one run (the other draws no pictures) is that run's own
 * slide, frame for frame and pixel for pixel: `kick run` hard-links the
 * run's slide/ and videos into the side-by-side's places on that ground
 * (cli/run.c), so a slide that drew the two apart must fail here. */
static void test_a_one_run_side_by_side_is_the_run_s_slide(void **state)
{
    (void)state;
    struct kick_params p, none;
    synth_params(&p, 480, 270, 10, 1);
    none = p;
    none.render.pictures = 0;
    struct kick_trajectory a, b;
    assert_int_equal(synth_walk(&a, &p, &(struct synth_opts){3, 0.36, 0.05, 0}), 0);
    assert_int_equal(synth_walk(&b, &p, &(struct synth_opts){6, 0.4, 0, 1}), 0);
    const struct kick_render_run_input in[2] = {{"a", &p, &a, "a (a label)"},
                                                {"hidden", &none, &b, NULL}};
    char *d1 = make_tmp(), *d2 = make_tmp(), err[512], side[1200];
    struct kick_render_status st = {NULL, 0};
    assert_int_equal(kick_render_run("One", &in[0], d1, &st, err, sizeof err), 0);
    snprintf(side, sizeof side, "%s/slide", d2);
    assert_int_equal(mkdir(side, 0700), 0);
    assert_int_equal(kick_render_lesson_slide("One", in, 2, side, &st, err, sizeof err), 0);
    int files = 0;
    assert_true(same_trees(d1, d2, "slide", &files));
    assert_true(files > 20);
    remove_tree(d1);
    remove_tree(d2);
    free(d1);
    free(d2);
    synth_free(&a);
    synth_free(&b);
}

/* The first and last rows of R with a pixel near colour C (*top > *bottom: none). */
static void rows_of(const struct picture *p, struct kick_rect r, struct kick_color c, int tol,
                    int *top, int *bottom)
{
    *top = (int)(r.y + r.h);
    *bottom = (int)r.y - 1;
    for (int y = (int)r.y; y < (int)(r.y + r.h); y++)
        for (int x = (int)r.x; x < (int)(r.x + r.w); x++)
            if (near_color(at(p, x, y), c, tol)) {
                if (y < *top) *top = y;
                if (y > *bottom) *bottom = y;
                break;
            }
}

/* The readout ("t = ... step ... E = ...") keeps one size: through a run
 * as its numbers grow longer, and in both panels of a side-by-side, also
 * where one run's label leaves its readout less room. It once shrank a
 * pixel at a time to fit each frame's own text, so its size jumped as t
 * passed 10 s and differed between the panels. Measured as the height of
 * the text's ink in each panel's readout row, right of the run's name. */
static void test_the_readout_keeps_one_size(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 10, 1);
    struct kick_trajectory a, b;
    assert_int_equal(synth_walk(&a, &p, &(struct synth_opts){30, 0.36, 0, 0}), 0);
    assert_int_equal(synth_walk(&b, &p, &(struct synth_opts){30, 0.36, 0, 0}), 0);
    const struct kick_render_run_input in[2] = {
        {"a", &p, &a, "what this run changes, at some length"}, {"b", &p, &b, NULL}};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Readout", in, 2, err, sizeof err), 0);
    assert_true(a.samples[a.n_samples - 1].t >= 10); /* "t = 10.00 s" is longer than "t = 0.00 s" */
    const double fs = th->font.readout * kick_scene_scale(&sc);
    const size_t frames[2] = {0, sc.tracks[0].n_clock - 1};
    int h[2][2];
    for (int k = 0; k < 2; k++) {
        struct picture pic;
        render(&sc, KICK_VIEW_SLIDE, 0, frames[k], &pic);
        for (size_t run = 0; run < 2; run++) {
            struct kick_walker_view wv;
            kick_scene_walker_view(&sc, KICK_VIEW_SLIDE, run, frames[k], &wv);
            const struct kick_rect row = {wv.r.x + 0.15 * wv.r.w, wv.r.y, 0.85 * wv.r.w, 2.5 * fs};
            int top, bottom;
            rows_of(&pic, row, th->color.text, 60, &top, &bottom);
            if (bottom < top)
                fail_msg("frame %zu, run %zu: no readout in its row", frames[k], run);
            h[k][run] = bottom - top + 1;
        }
        free(pic.px);
    }
    for (int k = 0; k < 2; k++)
        for (int run = 0; run < 2; run++)
            if (abs(h[k][run] - h[0][0]) > 1)
                fail_msg("readout heights: frame 0 %d and %d px, the last frame %d and %d px",
                         h[0][0], h[0][1], h[1][0], h[1][1]);
    kick_scene_free(&sc);
    synth_free(&a);
    synth_free(&b);
}

/* A run whose actuators work says under its readout how much the last
 * step took (lesson 8: the two timings' cost side by side); a run without
 * that work has no second line. Measured as text-coloured ink in the row
 * under the readout's. */
static void test_the_readout_says_the_work_per_step(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 10, 1);
    struct kick_trajectory a, b;
    assert_int_equal(synth_walk(&a, &p, &(struct synth_opts){6, 0.36, 0, 0}), 0);
    assert_int_equal(synth_walk(&b, &p, &(struct synth_opts){6, 0.36, 0, 0}), 0);
    assert_true(a.n_strikes > 2);
    for (size_t k = 0; k < a.n_strikes; k++)
        a.strikes[k].actuator_work = 0.25;
    for (size_t k = 0; k < b.n_strikes; k++)
        b.strikes[k].actuator_work = 0;
    const struct kick_render_run_input in[2] = {{"a", &p, &a, NULL}, {"b", &p, &b, NULL}};
    struct kick_scene sc;
    char err[512];
    assert_int_equal(kick_scene_init(&sc, "Work", in, 2, err, sizeof err), 0);
    const size_t frame = sc.tracks[0].n_clock - 1;
    struct picture pic;
    render(&sc, KICK_VIEW_SLIDE, 0, frame, &pic);
    long ink[2] = {0, 0};
    for (size_t run = 0; run < 2; run++) {
        struct kick_walker_view wv;
        kick_scene_walker_view(&sc, KICK_VIEW_SLIDE, run, frame, &wv);
        const double rfs = sc.readout_fs[KICK_VIEW_SLIDE];
        const double lh = kick_text_line_height(KICK_FACE_REGULAR, rfs);
        /* the readout's row, then the one under it */
        const struct kick_rect row = {wv.r.x + 0.15 * wv.r.w, wv.r.y + 0.1 * rfs + 1.3 * lh,
                                      0.85 * wv.r.w, 0.9 * lh};
        for (int y = (int)row.y; y < (int)(row.y + row.h); y++)
            for (int x = (int)row.x; x < (int)(row.x + row.w); x++)
                ink[run] += near_color(at(&pic, x, y), th->color.text, 60);
    }
    print_message("ink under the readout: %ld px (work 0.25 J a step), %ld px (none)\n", ink[0],
                  ink[1]);
    assert_true(ink[0] > 200);
    assert_true(ink[0] > 4 * ink[1]);
    free(pic.px);
    kick_scene_free(&sc);
    synth_free(&a);
    synth_free(&b);
}

/* Left and right ink columns of rows Y0..Y1 (not background). */
static void ink_span(const struct picture *p, int x0, int x1, int y0, int y1, int *l, int *r)
{
    *l = x1;
    *r = x0 - 1;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            const uint8_t *px = at(p, x, y);
            if (px[0] < 200 || px[1] < 200 || px[2] < 200) {
                if (x < *l) *l = x;
                if (x > *r) *r = x;
            }
        }
}

static void test_scaled_units_label_time_and_energy(void **state)
{
    (void)state;
    const struct kick_theme *th = kick_render_theme();
    struct kick_params p;
    synth_params(&p, 1280, 720, 30, 1);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){2, 0.36, 0, 0}), 0);
    struct kick_render_run_input in = {"units", &p, &tr, NULL};
    struct kick_scene sc;
    char err[512];
    const char *want[3] = {"t (s)", "t (\u221a(l/g))", "t (\u221a(l/g))"};
    for (int k = 0; k < 3; k++) {
        /* SI lesson; the same in g = l = 1 (auto: scaled); SI forced scaled. */
        synth_params(&p, 1280, 720, 30, 1);
        if (k == 1) {
            p.model.gravity = 1;
            p.model.hip_mass = 2;
        }
        if (k == 2)
            p.render.units = KICK_UNITS_SCALED;
        assert_int_equal(kick_scene_init(&sc, "Units", &in, 1, err, sizeof err), 0);
        assert_int_equal(sc.tracks[0].scaled, k > 0);
        assert_string_equal(kick_scene_unit(&sc, 0, KICK_Q_ENERGY), k ? "M g l" : "J");
        assert_true(fabs(sc.tracks[0].e_unit - (k == 1 ? 2.0 : k == 2 ? 0.1 * 9.8 : 1)) < 1e-12);
        /* The floor's metre labels read in leg lengths when scaled. */
        struct kick_walker_view wv;
        kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, 0, &wv);
        assert_string_equal(wv.length_unit, k ? "l" : "m");
        char floor_label[32];
        kick_walker_floor_label(floor_label, sizeof floor_label, -2, wv.length_unit);
        assert_string_equal(floor_label, k ? "\u22122 l" : "\u22122 m");
        struct picture pic;
        render(&sc, KICK_VIEW_ANGLES, 0, 0, &pic);
        /* The lowest of the angle plot's panels has the time axis's label. */
        struct kick_angle_plots P;
        kick_scene_angle_plots(&sc, KICK_VIEW_ANGLES, 0, 0, &P);
        struct kick_plot ap = P.has_foot ? P.foot : P.has_lengths ? P.lengths : P.angles;
        /* The x label: the row under the tick numbers, its ink as wide as
         * the label's text. */
        double s = kick_scene_scale(&sc), tfs = th->font.tick * s;
        int y0 = (int)(ap.area.y + ap.area.h + th->line.tick_length * s +
                       kick_text_line_height(KICK_FACE_REGULAR, tfs) + 0.3 * tfs);
        int l, r;
        ink_span(&pic, (int)ap.area.x, (int)(ap.area.x + ap.area.w), y0, (int)(ap.outer.y + ap.outer.h), &l, &r);
        double w = kick_text_width(KICK_FACE_REGULAR, th->font.label * s, want[k]);
        if (fabs((r - l + 1) - w) > 4)
            fail_msg("%s: the label's ink is %d px wide, its text %.1f", want[k], r - l + 1, w);
        free(pic.px);
        kick_scene_free(&sc);
    }
    synth_free(&tr);
}

/* The numbers of tick labels T (U+2212 read as a minus sign) into V. */
static void tick_values(const struct kick_ticks *t, double *v)
{
    for (int k = 0; k < t->n; k++) {
        char buf[64];
        const char *minus = "\u2212";
        if (!strncmp(t->label[k], minus, strlen(minus)))
            snprintf(buf, sizeof buf, "-%s", t->label[k] + strlen(minus));
        else
            snprintf(buf, sizeof buf, "%s", t->label[k]);
        v[k] = strtod(buf, NULL);
    }
}

/* Ticks T of an axis labelled in units of U: each label reads its tick's
 * place divided by U, and the labels step by 1, 2 or 5 times a power of
 * ten of those units. */
static void assert_ticks_read_in(const struct kick_ticks *t, double u, const char *what)
{
    double v[KICK_AXIS_MAX_TICKS] = {0};
    assert_true(t->n >= 2);
    tick_values(t, v);
    const double step = v[1] - v[0];
    for (int k = 0; k < t->n; k++)
        if (fabs(v[k] * u - t->at[k]) > 1e-6 * step * u)
            fail_msg("%s: tick at %g reads \"%s\", expected %g", what, t->at[k], t->label[k],
                     t->at[k] / u);
    const double m = step / pow(10, floor(log10(step)));
    if (fabs(m - 1) > 1e-6 && fabs(m - 2) > 1e-6 && fabs(m - 5) > 1e-6)
        fail_msg("%s: the labels step by %g", what, step);
}

/* A lesson written in SI (g = 9.8, l0 = 0.8 m) and labelled in scaled
 * units: the rates read in sqrt(g/l0), the leg lengths and the floor in
 * l0, the time in sqrt(l0/g), every axis with ticks at round numbers of
 * those units, and the poster's words and the impulses' labels say their
 * numbers in them too; in SI the same axes read the data's own numbers. */
static void test_scaled_units_divide_rates_lengths_and_time(void **state)
{
    (void)state;
    const double g = 9.8, l0 = 0.8;
    for (int scaled = 0; scaled <= 1; scaled++) {
        struct kick_params p;
        synth_params(&p, 1280, 720, 30, 1);
        p.model.gravity = g;
        p.model.leg_length = l0;
        p.render.units = scaled ? KICK_UNITS_SCALED : KICK_UNITS_SI;
        struct kick_trajectory tr;
        assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.7, 0.03, 0}), 0);
        struct kick_render_run_input in = {"units", &p, &tr, NULL};
        struct kick_scene sc;
        char err[512];
        assert_int_equal(kick_scene_init(&sc, "Units", &in, 1, err, sizeof err), 0);
        const double ru = scaled ? sqrt(g / l0) : 1, lu = scaled ? l0 : 1;
        const double tu = scaled ? sqrt(l0 / g) : 1;
        struct kick_plot ph, ap, lp;
        kick_scene_phase_plot(&sc, KICK_VIEW_SLIDE, 0, &ph);
        struct kick_ticks t;
        kick_ticks_of_axis(&t, &ph.y, 12);
        assert_ticks_read_in(&t, ru, "rate");
        kick_scene_angles_plot(&sc, KICK_VIEW_ANGLES, 0, &ap);
        kick_ticks_of_axis(&t, &ap.x, 12);
        assert_ticks_read_in(&t, tu, "time");
        assert_int_equal(kick_scene_lengths_plot(&sc, KICK_VIEW_ANGLES, 0, &lp), 1);
        kick_ticks_of_axis(&t, &lp.y, 12);
        assert_ticks_read_in(&t, lu, "leg length");
        /* The floor: a tick every 0.1 of its unit, labelled at each whole one.
         * Into the ground under the floor line, the tick's grey at one unit
         * (1 l = 0.8 m) and at 1.1 units, the ground between them at 1.05. */
        struct kick_walker_view wv;
        kick_scene_walker_view(&sc, KICK_VIEW_WALKER, 0, 0, &wv);
        assert_true(fabs(wv.length_size - lu) < 1e-12);
        assert_string_equal(wv.length_unit, scaled ? "l" : "m");
        const struct kick_theme *th = kick_render_theme();
        const double sc_s = kick_scene_scale(&sc);
        const double into = th->line.floor * sc_s * 0.5 + th->line.tick_length * sc_s * 0.9 * 0.6;
        struct picture pic;
        render(&sc, KICK_VIEW_WALKER, 0, 0, &pic);
        const double at_units[3] = {1.0, 1.05, 1.1};
        for (int k = 0; k < 3; k++) {
            double px, py;
            kick_walker_project(&wv, -at_units[k] * lu, 0, &px, &py);
            px -= sin(wv.slope) * into;
            py += cos(wv.slope) * into;
            int tick = 0;
            for (int dx = -1; dx <= 1; dx++)
                tick |= near_color(at(&pic, (int)floor(px) + dx, (int)floor(py)),
                                   th->color.floor_tick, 40);
            if (tick != (k != 1))
                fail_msg("%s: at %.2f of the floor's unit, %s tick", scaled ? "scaled" : "SI",
                         at_units[k], tick ? "a" : "no");
        }
        free(pic.px);
        /* The poster's poses a round number of its time unit apart. */
        char caption[160], unit[32];
        double every = 0;
        kick_scene_poster_caption(&sc, 0, caption, sizeof caption);
        assert_int_equal(sscanf(caption, "a pose every %lf %31[^,]", &every, unit), 2);
        assert_string_equal(unit, scaled ? "\u221a(l/g)" : "s");
        const double m = every / pow(10, floor(log10(every)));
        if (fabs(m - 1) > 1e-9 && fabs(m - 2) > 1e-9 && fabs(m - 5) > 1e-9)
            fail_msg("%s", caption);
        /* Why the run ended, in the same units as the numbers after it: the
         * simulator's SI sentence said again, its time from t_end's digits. */
        tr.outcome = KICK_OUTCOME_FELL;
        snprintf(tr.reason, sizeof tr.reason, "fell: the hip hit the floor at t = %.3f s",
                 tr.t_end);
        char line[512], want[128];
        kick_scene_poster_summary(&sc, 0, line, sizeof line);
        snprintf(want, sizeof want, "Fell: the hip hit the floor at t = %.3f %s  \u00b7  ",
                 tr.t_end / tu, unit);
        if (strncmp(line, want, strlen(want)))
            fail_msg("\"%s\", expected it to start \"%s\"", line, want);
        /* An impulse's label: N s, or M sqrt(g l0) (0.7 N s is 0.7 / (M 2.8 m/s)). */
        const double ju = scaled ? p.model.hip_mass * sqrt(g * l0) : 1;
        kick_scene_impulse_label(&sc, 0, 0.7, 1, line, sizeof line);
        double j = 0;
        assert_int_equal(sscanf(line, "push %lf %31[^\n]", &j, unit), 2);
        assert_string_equal(unit, scaled ? "M \u221a(g l)" : "N s");
        if (fabs(j - 0.7 / ju) > 0.005 + 1e-12)
            fail_msg("\"%s\", expected %.2f", line, 0.7 / ju);
        /* the floor's at a strike says it is the total (steps.csv has its
         * normal part): issue 31 */
        kick_scene_impulse_label(&sc, 0, 0.7, 0, line, sizeof line);
        j = 0;
        if (sscanf(line, "total %lf %31[^\n]", &j, unit) != 2 || fabs(j - 0.7 / ju) > 0.005 + 1e-12)
            fail_msg("\"%s\", expected \"total %.2f ...\"", line, 0.7 / ju);
        kick_scene_free(&sc);
        synth_free(&tr);
    }
}

/* ---- the theme ----------------------------------------------------- */

static void test_theme_file(void **state)
{
    (void)state;
    struct kick_theme t, def;
    kick_theme_default(&def);
    char warn[512];
    /* The shipped file says what the built-in theme says. */
    const char *root = getenv("KICK_SOURCE_ROOT");
    char path[1024];
    snprintf(path, sizeof path, "%s/assets/theme.ini", root ? root : ".");
    if (root) {
        assert_int_equal(kick_theme_load(&t, path, warn, sizeof warn), 0);
        assert_memory_equal(&t, &def, sizeof t);
    }
    /* Missing: the built-in theme, with a warning. */
    assert_int_equal(kick_theme_load(&t, "/nonexistent/theme.ini", warn, sizeof warn), 1);
    assert_non_null(strstr(warn, "/nonexistent/theme.ini"));
    assert_memory_equal(&t, &def, sizeof t);
    /* Bad values keep their defaults; good ones are taken. */
    char *dir = make_tmp();
    snprintf(path, sizeof path, "%s/theme.ini", dir);
    FILE *f = fopen(path, "w");
    fputs("[color]\nswing = #00ff00\nstance = black\n[line]\nleg = -3\ncurve = 4.5\n"
          "[font]\nwhat = 3\n[figure]\ncategory = #000000 #111111\n"
          "map = #000000 #111111 #222222 #333333 #444444 #555555 #666666 #777777 #888888\n",
          f);
    fclose(f);
    assert_int_equal(kick_theme_load(&t, path, warn, sizeof warn), 4);
    assert_non_null(strstr(warn, "stance"));
    assert_int_equal(t.color.swing.g, 255);
    assert_int_equal(t.color.swing.r, 0);
    assert_memory_equal(&t.color.stance, &def.color.stance, sizeof t.color.stance);
    assert_true(t.line.leg == def.line.leg);
    assert_true(t.line.curve == 4.5);
    /* A palette takes all its colours or none. */
    assert_memory_equal(t.figure.category, def.figure.category, sizeof t.figure.category);
    assert_int_equal(t.figure.map[8].r, 0x88);
    assert_int_equal(t.figure.map[0].g, 0);
    /* Not INI at all: the built-in theme. */
    f = fopen(path, "w");
    fputs("this is [not\n an ini file\n", f);
    fclose(f);
    assert_int_equal(kick_theme_load(&t, path, warn, sizeof warn), 1);
    assert_memory_equal(&t, &def, sizeof t);
    remove_tree(dir);
    free(dir);
    struct kick_color c;
    assert_int_equal(kick_color_parse("#12345678", &c), 0);
    assert_int_equal(c.a, 0x78);
    assert_int_equal(kick_color_parse("#1234", &c), -1);
}

/* The theme's fields are listed once, in its table, and every field has a
 * row: sorted by where they are, the rows' values follow each other with
 * no room between them but a double's alignment, to the struct's end. */
static void test_theme_table_has_every_field(void **state)
{
    (void)state;
    size_t n = 0;
    const struct kick_theme_key *k = kick_theme_keys(&n);
    assert_true(n > 0);
    size_t at = 0, done = 0;
    while (done < n) {
        const struct kick_theme_key *next = NULL;
        for (size_t i = 0; i < n; i++)
            if (k[i].offset >= at && (!next || k[i].offset < next->offset))
                next = &k[i];
        assert_non_null(next);
        const size_t size = kick_theme_key_size(next);
        const size_t align = size == sizeof(double) ? _Alignof(double) : 1;
        assert_true(next->offset - at < align); /* nothing between two rows */
        at = next->offset + size * next->count;
        done++;
    }
    assert_true(sizeof(struct kick_theme) - at < _Alignof(double));
}

/* The figures' colours are the theme's: a theme with other palettes gives
 * the sweep picture and the gait picture other colours. */
static void test_figure_colours_follow_the_theme(void **state)
{
    (void)state;
    struct kick_theme th;
    kick_theme_default(&th);
    th.figure.category[1] = (struct kick_color){1, 2, 3, 255};
    th.figure.map[0] = (struct kick_color){4, 5, 6, 255};
    th.figure.undefined = (struct kick_color){7, 8, 9, 255};
    th.figure.point = (struct kick_color){10, 11, 12, 255};
    const struct kick_theme *was = kick_render_theme();
    kick_render_set_theme(&th);
    const struct kick_color c = kick_sweep_plot_palette(1 + KICK_THEME_CATEGORIES);
    const struct kick_color m = kick_sweep_plot_colormap(0);
    const struct kick_color u = kick_sweep_plot_undefined_color();
    const struct kick_color p = kick_fixpoint_plot_point_color();
    kick_render_set_theme(was);
    assert_int_equal(c.b, 3);
    assert_int_equal(m.b, 6);
    assert_int_equal(u.b, 9);
    assert_int_equal(p.b, 12);
}

/* The picture kinds are listed once: each kind's bit is the lesson's bit of
 * its word in render.pictures (the key's choices name them in bit order),
 * every bit has a kind, and only stills go without a frame folder. */
static void test_picture_kinds_match_the_lesson_words(void **state)
{
    (void)state;
    size_t n = 0;
    const struct kick_key_doc *d = kick_key_docs(&n);
    const char *range = NULL;
    for (size_t i = 0; i < n; i++)
        if (!strcmp(d[i].section, "render") && !strcmp(d[i].key, "pictures"))
            range = d[i].range;
    assert_non_null(range);
    unsigned all = 0;
    for (int v = 0; v < KICK_VIEW_COUNT; v++) {
        const struct kick_picture_kind *k = kick_picture_kind((enum kick_view)v);
        assert_int_equal(k->view, v);
        all |= k->bit;
        /* The word's position in "walker | phase | ..." is its bit. */
        const char *at = strstr(range, k->name);
        assert_non_null(at);
        unsigned pos = 0;
        for (const char *c = range; c < at; c++)
            pos += *c == '|';
        assert_int_equal(k->bit, 1u << pos);
        assert_int_equal(k->folder == NULL, k->still);
        assert_int_equal(k->file != NULL, k->still); /* a still's one file, named in io/paths.h */
        if (k->still) {
            char want[64];
            snprintf(want, sizeof want, "%s.png", k->name); /* the word of render.pictures */
            assert_string_equal(k->file, want);
        }
        assert_int_equal(k->base < 0, k->still);
    }
    assert_int_equal(all, KICK_PIC_PNGS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_walker_known_pose),
        cmocka_unit_test(test_floor_level),
        cmocka_unit_test(test_floor_slope),
        cmocka_unit_test(test_disc_area_follows_mass),
        cmocka_unit_test(test_actuated_leg_glows),
        cmocka_unit_test(test_phase_curve_pixels),
        cmocka_unit_test(test_frames_out_of_order_are_exact),
        cmocka_unit_test(test_nice_axes),
        cmocka_unit_test(test_short_panel_keeps_two_ticks_apart),
        cmocka_unit_test(test_text_inside_its_box),
        cmocka_unit_test(test_png_round_trip),
        cmocka_unit_test(test_png_fast_path_round_trip),
        cmocka_unit_test(test_run_files_match_memory),
        cmocka_unit_test(test_same_input_same_pictures),
        cmocka_unit_test(test_stop_flag),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_frame_clock),
        cmocka_unit_test(test_fall_reason_after_the_end),
        cmocka_unit_test(test_camera_is_smooth),
        cmocka_unit_test(test_theme_file),
        cmocka_unit_test(test_picture_kinds_match_the_lesson_words),
        cmocka_unit_test(test_theme_table_has_every_field),
        cmocka_unit_test(test_figure_colours_follow_the_theme),
        cmocka_unit_test(test_follow_camera_keeps_the_hip_in_the_middle),
        cmocka_unit_test(test_legs_swap_roles_not_colours_at_a_strike),
        cmocka_unit_test(test_legs_at_a_small_angle_stay_two_lines),
        cmocka_unit_test(test_kick_shading_where_a_leg_kicks),
        cmocka_unit_test(test_impulse_arrows_at_a_push_off_and_torque_arc),
        cmocka_unit_test(test_feedback_s_value_is_labelled_at_the_hip),
        cmocka_unit_test(test_forward_is_to_the_right),
        cmocka_unit_test(test_a_short_impulse_arrow_s_label_stays_off_the_floor),
        cmocka_unit_test(test_the_readout_keeps_one_size),
        cmocka_unit_test(test_the_readout_says_the_work_per_step),
        cmocka_unit_test(test_energy_picture_curves_steps_and_bars),
        cmocka_unit_test(test_energy_per_mass_bars),
        cmocka_unit_test(test_energy_push_and_strike_drawn_apart),
        cmocka_unit_test(test_own_or_shared_axes),
        cmocka_unit_test(test_runs_share_the_time_axis_by_default),
        cmocka_unit_test(test_the_foot_panel_marks_the_floor_and_the_scuffs),
        cmocka_unit_test(test_many_steps_show_a_window),
        cmocka_unit_test(test_every_mark_has_its_legend_entry),
        cmocka_unit_test(test_a_run_without_pictures_is_left_off_the_slide),
        cmocka_unit_test(test_a_one_run_side_by_side_is_the_run_s_slide),
        cmocka_unit_test(test_scaled_units_label_time_and_energy),
        cmocka_unit_test(test_scaled_units_divide_rates_lengths_and_time),
    };
    return cmocka_run_group_tests_name("render", tests, group_setup, group_teardown);
}
