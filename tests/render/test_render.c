#define _XOPEN_SOURCE 700 /* nftw */
/* test_render.c - pixels, files and determinism of the pictures (headless).
 *
 * Pixels are checked where the geometry puts things: the hip disc, the
 * legs, the floor line for a given slope, phase-portrait curves through
 * the pixels their data maps to, glyphs inside their box. PNG files are
 * read back and compared with the frames rendered in memory, and the same
 * input must give the same bytes twice.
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

#include "io/png.h"
#include "lesson/lesson.h"
#include "render/canvas.h"
#include "render/plot.h"
#include "render/render.h"
#include "render/scene.h"
#include "render/text.h"
#include "render/theme.h"
#include "render/walker.h"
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
    struct kick_render_run_input in = {"pose", &p, &tr};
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
    assert_color(&pic, 0.5 * (hx + sx), 0.5 * (hy + sy), th->color.stance, 2);
    assert_color(&pic, 0.5 * (hx + fx), 0.5 * (hy + fy), th->color.swing, 2);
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
    struct kick_render_run_input in = {"floor", &p, &tr};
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
        kick_walker_project(&wv, -(wv.cam_u + d), 0, &px, &py);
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
    struct kick_render_run_input in = {"masses", &p, &tr};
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
    double rf = measured_radius(&pic, fx, fy, th->color.swing);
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
    struct kick_render_run_input in = {"glow", &p, &tr};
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
    /* The leg itself stays black on top of its glow. */
    assert_color(&moving, mx, my, th->color.stance, 2);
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
    struct kick_render_run_input in = {"phase", &p, &tr};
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
    struct kick_render_run_input in = {"order", &p, &tr};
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
}

/* ---- files --------------------------------------------------------- */

static void test_png_round_trip(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 640, 360, 30, 2);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){2, 0.36, 0, 0}), 0);
    struct kick_render_run_input in = {"png", &p, &tr};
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

static void test_run_files_match_memory(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 480, 270, 30, 1);
    struct kick_trajectory tr;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0.05, 1}), 0);
    struct kick_render_run_input in = {"files", &p, &tr};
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

/* Every file of A is in B with the same bytes (and as many files). */
static int same_trees(const char *a, const char *b, const char *sub, int *files)
{
    char pa[1200], pb[1200];
    for (int k = 1;; k++) {
        snprintf(pa, sizeof pa, "%s/%s%sframe_%05d.png", a, sub, *sub ? "/" : "", k);
        snprintf(pb, sizeof pb, "%s/%s%sframe_%05d.png", b, sub, *sub ? "/" : "", k);
        uint8_t *da = NULL, *db = NULL;
        long na = file_bytes(pa, &da);
        if (na < 0)
            return access(pb, F_OK) != 0;
        long nb = file_bytes(pb, &db);
        int same = na == nb && memcmp(da, db, (size_t)na) == 0;
        free(da);
        if (nb >= 0)
            free(db);
        if (!same) {
            fprintf(stderr, "%s differs from %s\n", pa, pb);
            return 0;
        }
        (*files)++;
    }
}

static void test_same_input_same_bytes(void **state)
{
    (void)state;
    struct kick_params p;
    synth_params(&p, 480, 270, 30, 1);
    struct kick_trajectory tr, tr2;
    assert_int_equal(synth_walk(&tr, &p, &(struct synth_opts){3, 0.36, 0.05, 0}), 0);
    assert_int_equal(synth_walk(&tr2, &p, &(struct synth_opts){2, 0.4, 0, 1}), 0);
    struct kick_render_run_input in[2] = {{"a", &p, &tr}, {"b", &p, &tr2}};
    char *d1 = make_tmp(), *d2 = make_tmp(), err[512];
    struct kick_render_status st = {NULL, 0};
    assert_int_equal(kick_render_run("Same", &in[0], d1, &st, err, sizeof err), 0);
    assert_int_equal(kick_render_run("Same", &in[0], d2, &st, err, sizeof err), 0);
    int files = 0;
    static const char *dirs[] = {"walker", "phase", "angles", "slide"};
    for (int v = 0; v < 4; v++)
        assert_true(same_trees(d1, d2, dirs[v], &files));
    assert_true(files > 4 * 30);
    char pa[1200], pb[1200];
    uint8_t *da = NULL, *db = NULL;
    snprintf(pa, sizeof pa, "%s/poster.png", d1);
    snprintf(pb, sizeof pb, "%s/poster.png", d2);
    long na = file_bytes(pa, &da), nb = file_bytes(pb, &db);
    assert_true(na > 0 && na == nb && memcmp(da, db, (size_t)na) == 0);
    free(da);
    free(db);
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
    struct kick_render_run_input in = {"stop", &p, &tr};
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
    struct kick_render_run_input in = {"empty", &p, &empty};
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
    struct kick_render_run_input in = {"clock", &p, &tr};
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
    struct kick_render_run_input in = {"fall", &p, &tr};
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
    struct kick_render_run_input in = {"camera", &p, &tr};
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
          "[font]\nwhat = 3\n",
          f);
    fclose(f);
    assert_int_equal(kick_theme_load(&t, path, warn, sizeof warn), 3);
    assert_non_null(strstr(warn, "stance"));
    assert_int_equal(t.color.swing.g, 255);
    assert_int_equal(t.color.swing.r, 0);
    assert_memory_equal(&t.color.stance, &def.color.stance, sizeof t.color.stance);
    assert_true(t.line.leg == def.line.leg);
    assert_true(t.line.curve == 4.5);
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
        assert_int_equal(k->layer < 0, k->still);
    }
    assert_int_equal(all, KICK_PIC_ALL);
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
        cmocka_unit_test(test_text_inside_its_box),
        cmocka_unit_test(test_png_round_trip),
        cmocka_unit_test(test_run_files_match_memory),
        cmocka_unit_test(test_same_input_same_bytes),
        cmocka_unit_test(test_stop_flag),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_frame_clock),
        cmocka_unit_test(test_fall_reason_after_the_end),
        cmocka_unit_test(test_camera_is_smooth),
        cmocka_unit_test(test_theme_file),
        cmocka_unit_test(test_picture_kinds_match_the_lesson_words),
    };
    return cmocka_run_group_tests_name("render", tests, group_setup, group_teardown);
}
