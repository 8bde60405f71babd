/* test_page_writer.c - the lesson page and the index as io/page.c writes
 * them from what OUT holds, checked in the HTML itself (no browser: the
 * browser tests are test_page.py). */
#include <errno.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "io/page.h"
#include "lesson/lesson.h"

static const char lesson_text[] =
    "[lesson]\n"
    "title = <b>T</b> & \"more\"\n"
    "goal = Watch `a` step (Eq. 1).\n"
    "  It falls. Then more.\n"
    "[render]\n"
    "fps = 25\n"
    "slowdown = 2\n"
    "[run a]\nphi1 = 0.2\ndphi1 = -2.165\nphi2 = 0.2\ndphi2 = 0\nsteps = 3\nduration = 2\n"
    "[run b]\nphi1 = 0.2\ndphi1 = -2.165\nphi2 = 0.2\ndphi2 = 0\nsteps = 3\nduration = 2\n"
    "[run c]\nphi1 = 0.2\ndphi1 = -2.165\nphi2 = 0.2\ndphi2 = 0\nsteps = 3\nduration = 2\n";

static char root[256], out[300];

static void put(const char *rel, const char *text)
{
    char path[600];
    snprintf(path, sizeof path, "%s/%s", out, rel);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static void dir(const char *rel)
{
    char path[600];
    snprintf(path, sizeof path, "%s/%s", out, rel);
    assert_true(mkdir(path, 0777) == 0 || errno == EEXIST);
}

static char *slurp(const char *rel)
{
    char path[600];
    snprintf(path, sizeof path, "%s/%s", out, rel);
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *b = calloc(1, (size_t)n + 1);
    assert_int_equal(fread(b, 1, (size_t)n, f), (size_t)n);
    fclose(f);
    return b;
}

static int count(const char *hay, const char *needle)
{
    int n = 0;
    for (const char *p = hay; (p = strstr(p, needle)); p += strlen(needle))
        n++;
    return n;
}

/* Run a's summary.txt as setup writes it; a test that changes it puts
 * this back in its teardown, so the later tests see it whatever failed. */
static const char A_SUMMARY[] = "lesson = x.lesson\nrun = a\nsteps = 2\noutcome = fell\n"
                                "reason = fell: <hip> & down\nt_end = 0.5\ndistance = 0.3965671\n";

/* OUT/lesson/: run a with results, a poster and three slide frames, two
 * strikes and a fall; run b not made; run c a symbolic link to a; the
 * lesson's slide with a gap in its frames. */
static int setup(void **state)
{
    (void)state;
    snprintf(root, sizeof root, "/tmp/kick-page-writer-XXXXXX");
    assert_non_null(mkdtemp(root));
    snprintf(out, sizeof out, "%s/out", root);
    assert_int_equal(mkdir(out, 0777), 0);
    dir("lesson");
    dir("lesson/a");
    dir("lesson/a/slide");
    put("lesson/a/summary.txt", A_SUMMARY);
    put("lesson/a/steps.csv", "step,t,phi1_pre\n1,0.25,0.1\n2,0.4,0.1\n");
    put("lesson/a/trajectory.csv", "t\n");
    put("lesson/a/poster.png", "png");
    for (int k = 1; k <= 3; k++) {
        char rel[64];
        snprintf(rel, sizeof rel, "lesson/a/slide/frame_%05d.png", k);
        put(rel, "png");
    }
    dir("lesson/slide");
    put("lesson/slide/frame_00001.png", "png");
    put("lesson/slide/frame_00003.png", "png");
    char target[600], link[600];
    snprintf(target, sizeof target, "%s/lesson/a", out);
    snprintf(link, sizeof link, "%s/lesson/c", out);
    assert_int_equal(symlink(target, link), 0);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[400];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", root);
    return system(cmd) == 0 ? 0 : -1;
}

/* A lesson from TEXT, as NAME. */
static void load_text(const char *name, const char *text, struct kick_lesson *L)
{
    struct kick_diags d = {0};
    int rc = kick_lesson_load_text(name, text, strlen(text), L, &d);
    if (rc)
        kick_diags_print(&d, stderr);
    kick_diags_free(&d);
    assert_int_equal(rc, 0);
}

/* The lesson OUT holds (setup). */
static void load(struct kick_lesson *L)
{
    load_text("lesson.lesson", lesson_text, L);
}

/* The other tests' OUT holds one lesson: a test that makes another removes
 * it, whether it passed or not (so that a failure stays its own). */
static int remove_other_lessons(void **state)
{
    (void)state;
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s/hide' '%s/walk'", out, out);
    return system(cmd) == 0 ? 0 : -1;
}

/* Puts run a's summary back as setup wrote it, after a test that changed
 * it, whether that test passed or not. */
static int restore_a_summary(void **state)
{
    (void)state;
    char path[600];
    snprintf(path, sizeof path, "%s/lesson/a/summary.txt", out);
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    const int ok = fputs(A_SUMMARY, f) >= 0;
    return fclose(f) == 0 && ok ? 0 : -1;
}

/* Writes lesson L's page from what OUT/STEM holds (no runs just made) and
 * returns its text, to be freed. */
static char *written_page(const struct kick_lesson *L, const char *stem)
{
    char err[512] = "", rel[128];
    assert_int_equal(kick_page_write_lesson(out, L, NULL, NULL, 0, err, sizeof err), 0);
    snprintf(rel, sizeof rel, "%s/index.html", stem);
    char *page = slurp(rel);
    assert_non_null(page);
    return page;
}

static void lesson_page_escapes_the_lesson_and_shows_the_runs_in_out(void **state)
{
    (void)state;
    struct kick_lesson L;
    load(&L);
    char *page = written_page(&L, "lesson");
    assert_non_null(strstr(page, "<h1>&lt;b&gt;T&lt;/b&gt; &amp; &quot;more&quot;</h1>"));
    assert_non_null(strstr(page, "<title>&lt;b&gt;T&lt;/b&gt; &amp; &quot;more&quot;</title>"));
    assert_null(strstr(page, "<b>T"));
    assert_non_null(strstr(page, "<p>Watch <code>a</code> step (Eq. 1). It falls. Then more.</p>"));
    /* a is on the page; b was never made; c is a link, not followed */
    assert_non_null(strstr(page, "id=\"run-a\""));
    assert_null(strstr(page, "id=\"run-b\""));
    assert_null(strstr(page, "id=\"run-c\""));
    assert_non_null(strstr(page, "<a href=\"a/steps.csv\">"));
    assert_non_null(strstr(page, "<a href=\"a/poster.png\">"));
    assert_null(strstr(page, "a/fixpoint.csv"));
    assert_non_null(strstr(page, "<td>fell: &lt;hip&gt; &amp; down</td>"));
    assert_non_null(strstr(page, "<td title=\"0.3965671\">0.3966 m</td>"));
    /* the player's data: only a's slide (the lesson's has a gap), two
     * strikes and a fall at t_end, on the lesson's frame clock */
    const char *data = strstr(page, "<script type=\"application/json\" id=\"kick-data\">");
    assert_non_null(data);
    assert_non_null(strstr(data, "{\"sources\":[{\"label\":\"Run a: slide\",\"dir\":\"a/slide/\""));
    assert_non_null(strstr(data, "\"frames\":3,\"fps\":25,\"slowdown\":2,\"t_unit\":\"s\",\"t_end\":0.5"));
    assert_int_equal(count(data, "\"kind\":\"strike\""), 2);
    assert_non_null(strstr(data, "{\"kind\":\"strike\",\"run\":\"a\",\"step\":2,\"t\":0.4}"));
    assert_non_null(strstr(data, "{\"kind\":\"fall\",\"run\":\"a\",\"t\":0.5,"
                                 "\"text\":\"fell: \\u003chip\\u003e \\u0026 down\"}"));
    assert_int_equal(count(data, "\"label\""), 1);
    free(page);
    kick_lesson_free(&L);
}

static void settings_of_the_runs_just_made_set_the_frame_clock(void **state)
{
    (void)state;
    struct kick_lesson L;
    load(&L);
    struct kick_params p = L.runs[0].params;
    p.render.fps = 60; /* as --set render.fps=60 would */
    const struct kick_run *runs[1] = {&L.runs[0]};
    char err[512] = "";
    assert_int_equal(kick_page_write_lesson(out, &L, runs, &p, 1, err, sizeof err), 0);
    char *page = slurp("lesson/index.html");
    assert_non_null(strstr(page, "\"frames\":3,\"fps\":60,\"slowdown\":2"));
    free(page);
    kick_lesson_free(&L);
}

/* A run labelled in scaled units (render.units = scaled) in a lesson
 * written in SI: the summary's numbers are divided by the units' sizes,
 * not only renamed (t_end 0.5004 s is 0.5004 / sqrt(0.8 / 9.8) = 1.751 sqrt(l/g),
 * 0.3965671 m is 0.4957 l with l0 = 0.8 m), and the player's clock is told
 * how long its unit is. In SI the file's own numbers, and no size. */
static void scaled_units_divide_the_numbers_on_the_page(void **state)
{
    (void)state;
    struct kick_lesson L;
    load(&L);
    struct kick_params p = L.runs[0].params;
    p.render.units = KICK_UNITS_SCALED; /* as --set render.units=scaled would */
    p.model.gravity = 9.8;
    p.model.leg_length = 0.8;
    /* the reason's time too, from t_end's own digits (0.5004 s: 1.751) */
    static const char summary[] = "lesson = x.lesson\nrun = a\nsteps = 2\noutcome = fell\n"
                                  "reason = fell: the hip hit the floor at t = 0.500 s\n"
                                  "t_end = 0.5004\ndistance = 0.3965671\n";
    put("lesson/a/summary.txt", summary);
    const struct kick_run *runs[1] = {&L.runs[0]};
    char err[512] = "";
    assert_int_equal(kick_page_write_lesson(out, &L, runs, &p, 1, err, sizeof err), 0);
    char *page = slurp("lesson/index.html");
    assert_non_null(page);
    assert_non_null(strstr(page, "<td title=\"1.7514\">1.751 \u221a(l/g)</td>"));
    assert_non_null(strstr(page, "<td title=\"0.495708875\">0.4957 l</td>"));
    assert_non_null(strstr(page, "\"t_unit\":\"\u221a(l/g)\",\"t_size\":0.285714286"));
    const char *said = "fell: the hip hit the floor at t = 1.751 \u221a(l/g)";
    /* the summary's table and the player's mark; "All of summary.txt" is the file's SI */
    assert_int_equal(count(page, said), 2);
    assert_int_equal(count(page, "fell: the hip hit the floor at t = 0.500 s"), 1);
    free(page);
    p.render.units = KICK_UNITS_SI;
    assert_int_equal(kick_page_write_lesson(out, &L, runs, &p, 1, err, sizeof err), 0);
    page = slurp("lesson/index.html");
    assert_non_null(page);
    assert_non_null(strstr(page, "<td title=\"0.5004\">0.5004 s</td>"));
    assert_non_null(strstr(page, "<td title=\"0.3965671\">0.3966 m</td>"));
    assert_null(strstr(page, "\"t_size\":"));
    assert_int_equal(count(page, "fell: the hip hit the floor at t = 0.500 s"), 3);
    free(page);
    kick_lesson_free(&L);
}

/* A still FILE of run `a` (energy.png from render.pictures energy,
 * fixpoint.png from kick fixpoint) is shown and linked on the run's card
 * when the run's folder holds one, and not mentioned when it does not. */
static void still_is_linked_when_present(const char *file)
{
    struct kick_lesson L;
    load(&L);
    char rel[300], want[700];
    char *page = written_page(&L, "lesson");
    assert_null(strstr(page, file));
    free(page);

    snprintf(rel, sizeof rel, "lesson/a/%s", file);
    put(rel, "png");
    page = written_page(&L, "lesson");
    const char *card = strstr(page, "id=\"run-a\"");
    assert_non_null(card);
    snprintf(want, sizeof want, "<a href=\"a/%s\"><img src=\"a/%s\"", file, file);
    assert_non_null(strstr(card, want));
    snprintf(want, sizeof want, "<li><a href=\"a/%s\">%s</a> ", file, file);
    assert_non_null(strstr(card, want));
    /* the link is relative to the page and names the file the run wrote */
    char path[600];
    snprintf(path, sizeof path, "%s/%s", out, rel);
    assert_int_equal(access(path, R_OK), 0);
    free(page);
    assert_int_equal(unlink(path), 0);
    kick_lesson_free(&L);
}

static void energy_picture_is_linked_when_the_run_wrote_one(void **state)
{
    (void)state;
    still_is_linked_when_present("energy.png");
}

static void fixpoint_picture_is_linked_when_the_search_drew_one(void **state)
{
    (void)state;
    still_is_linked_when_present("fixpoint.png");
}

/* A run that draws no pictures is not on the side-by-side (render.c leaves
 * it off), so the side-by-side's timeline has none of its strikes or its
 * fall, its time does not lengthen the side-by-side's, and its text does
 * not name it; its own card stays. */
static void a_run_without_pictures_is_not_on_the_side_by_side_s_timeline(void **state)
{
    (void)state;
    static const char text[] =
        "[render]\nfps = 25\n"
        "[run a]\nphi1 = 0.2\ndphi1 = -2.165\nphi2 = 0.2\ndphi2 = 0\nsteps = 3\nduration = 2\n"
        "[run quiet]\nphi1 = 0.2\ndphi1 = -2.165\nphi2 = 0.2\ndphi2 = 0\nsteps = 3\n"
        "duration = 2\nrender.pictures = none\n";
    struct kick_lesson L;
    load_text("hide.lesson", text, &L);
    dir("hide");
    dir("hide/a");
    dir("hide/quiet");
    dir("hide/slide");
    put("hide/a/summary.txt", "run = a\nsteps = 2\noutcome = walking\nt_end = 0.5\n");
    put("hide/a/steps.csv", "step,t,phi1_pre\n1,0.25,0.1\n2,0.4,0.1\n");
    put("hide/quiet/summary.txt", "run = quiet\nsteps = 1\noutcome = fell\nreason = fell: quiet\n"
                                  "t_end = 3.5\n");
    put("hide/quiet/steps.csv", "step,t,phi1_pre\n1,1.75,0.1\n");
    for (int k = 1; k <= 3; k++) {
        char rel[64];
        snprintf(rel, sizeof rel, "hide/slide/frame_%05d.png", k);
        put(rel, "png");
    }
    char *page = written_page(&L, "hide");
    assert_non_null(strstr(page, "id=\"run-quiet\"")); /* its card and results */
    const char *data = strstr(page, "id=\"kick-data\">");
    assert_non_null(data);
    assert_non_null(strstr(data, "{\"label\":\"All runs side by side\",\"dir\":\"slide/\","
                                 "\"alt\":\"The run a: the walker, its phase portrait"));
    assert_non_null(strstr(data, "\"t_end\":0.5"));
    assert_null(strstr(data, "3.5"));
    assert_int_equal(count(data, "\"kind\":\"strike\""), 2);
    assert_null(strstr(data, "\"run\":\"quiet\""));
    assert_null(strstr(data, "fell: quiet"));
    free(page);
    kick_lesson_free(&L);
}

/* The page's still and the poster the index shows (its kick-poster line)
 * are of the first run that kept walking: a lesson that sets a fall beside a
 * walk (lesson 4) is about the walk. With no run walking, the first run's. */
static void the_lesson_s_poster_is_of_the_first_run_that_walked(void **state)
{
    (void)state;
    static const char text[] =
        "[run down]\nphi1 = 0.2\ndphi1 = -2.165\nphi2 = 0.2\ndphi2 = 0\nsteps = 3\n"
        "[run up]\nphi1 = 0.2\ndphi1 = -2.165\nphi2 = 0.2\ndphi2 = 0\nsteps = 3\n"
        "[run also]\nphi1 = 0.2\ndphi1 = -2.165\nphi2 = 0.2\ndphi2 = 0\nsteps = 3\n";
    struct kick_lesson L;
    load_text("walk.lesson", text, &L);
    dir("walk");
    const char *names[] = {"down", "up", "also"};
    for (int i = 0; i < 3; i++) {
        char rel[64], sum[128];
        snprintf(rel, sizeof rel, "walk/%s", names[i]);
        dir(rel);
        snprintf(rel, sizeof rel, "walk/%s/poster.png", names[i]);
        put(rel, "png");
        snprintf(rel, sizeof rel, "walk/%s/summary.txt", names[i]);
        snprintf(sum, sizeof sum, "run = %s\nsteps = 1\noutcome = %s\nt_end = 0.5\n", names[i],
                 i == 0 ? "fell" : "walking");
        put(rel, sum);
    }
    char *page = written_page(&L, "walk");
    assert_non_null(strstr(page, "<meta name=\"kick-poster\" content=\"up/poster.png\">"));
    assert_non_null(strstr(page, "<img class=\"still\" src=\"up/poster.png\""));
    assert_null(strstr(page, "content=\"down/poster.png\""));
    free(page);
    /* no run walked: the first one's */
    put("walk/up/summary.txt", "run = up\nsteps = 1\noutcome = fell\nt_end = 0.5\n");
    put("walk/also/summary.txt", "run = also\nsteps = 1\noutcome = fell\nt_end = 0.5\n");
    page = written_page(&L, "walk");
    assert_non_null(strstr(page, "<meta name=\"kick-poster\" content=\"down/poster.png\">"));
    assert_non_null(strstr(page, "<img class=\"still\" src=\"down/poster.png\""));
    free(page);
    kick_lesson_free(&L);
}

static void no_pictures_no_page(void **state)
{
    (void)state;
    struct kick_lesson L;
    load(&L);
    char path[600];
    snprintf(path, sizeof path, "%s/lesson/index.html", out);
    unlink(path);
    struct kick_params p = L.runs[0].params;
    p.render.pictures = 0;
    const struct kick_run *runs[1] = {&L.runs[0]};
    char err[512] = "";
    assert_int_equal(kick_page_update(out, &L, runs, &p, 1, err, sizeof err), 0);
    assert_int_equal(access(path, F_OK), -1);
    p.render.pictures = L.runs[0].params.render.pictures;
    assert_int_equal(kick_page_update(out, &L, runs, &p, 1, err, sizeof err), 0);
    assert_int_equal(access(path, F_OK), 0);
    kick_lesson_free(&L);
}

static void index_lists_kick_pages_in_name_order_and_checks_posters(void **state)
{
    (void)state;
    struct kick_lesson L;
    load(&L);
    char err[512] = "";
    assert_int_equal(kick_page_write_lesson(out, &L, NULL, NULL, 0, err, sizeof err), 0);
    /* a page kick did not write, and one whose poster climbs out */
    dir("aaa-other");
    put("aaa-other/index.html", "<html><meta name=\"kick-title\" content=\"not ours\"></html>");
    dir("0-climb");
    dir("0-climb/x");
    put("0-climb/x/poster.png", "png");
    put("0-climb/index.html", "<meta name=\"generator\" content=\"kick\">\n"
                              "<meta name=\"kick-title\" content=\"&lt;i&gt;C\">\n"
                              "<meta name=\"kick-poster\" content=\"x/../x/poster.png\">\n");
    assert_int_equal(kick_page_write_index(out, err, sizeof err), 0);
    char *index = slurp("index.html");
    assert_non_null(index);
    assert_null(strstr(index, "not ours"));
    const char *climb = strstr(index, "<h2>&lt;i&gt;C</h2>");
    const char *lesson = strstr(index, "<h2>&lt;b&gt;T&lt;/b&gt; &amp; &quot;more&quot;</h2>");
    assert_non_null(climb);
    assert_non_null(lesson);
    assert_true(climb < lesson); /* "0-climb" sorts before "lesson" */
    assert_null(strstr(index, "x/../x/poster.png"));
    assert_non_null(strstr(index, "<img src=\"lesson/a/poster.png\""));
    assert_non_null(strstr(index, "<p>Watch `a` step (Eq. 1).</p>"));
    assert_int_equal(count(index, "<li class=\"card lesson\">"), 2);
    free(index);
    kick_lesson_free(&L);
}

static void refresh_brings_an_existing_page_up_to_date_and_makes_none(void **state)
{
    (void)state;
    struct kick_lesson L;
    load(&L);
    char err[512] = "", path[600];
    snprintf(path, sizeof path, "%s/lesson/index.html", out);
    unlink(path);
    assert_int_equal(kick_page_refresh(out, &L, err, sizeof err), 0);
    assert_int_equal(access(path, F_OK), -1); /* no page: none made */
    assert_int_equal(kick_page_write_lesson(out, &L, NULL, NULL, 0, err, sizeof err), 0);
    put("lesson/a/fixpoint.csv", "alpha,dphi1,dphi2,period,step_length,speed,lambda_max,stable\n"
                                 "0.2003108845,-0.1998,0.184,3.88,0.398,0.1025,0.589,1\n");
    assert_int_equal(kick_page_refresh(out, &L, err, sizeof err), 0);
    char *page = slurp("lesson/index.html");
    assert_non_null(strstr(page, "<a href=\"a/fixpoint.csv\">"));
    assert_non_null(strstr(page, "<tr data-key=\"alpha\"><th scope=\"row\">Leg angle at the "
                                 "strike <code>alpha</code></th><td title=\"0.2003108845\">"
                                 "0.2003 rad</td></tr>"));
    assert_non_null(strstr(page, "<tr data-key=\"stable\">"));
    free(page);
    char fix[600];
    snprintf(fix, sizeof fix, "%s/lesson/a/fixpoint.csv", out);
    unlink(fix);
    kick_lesson_free(&L);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(lesson_page_escapes_the_lesson_and_shows_the_runs_in_out),
        cmocka_unit_test(settings_of_the_runs_just_made_set_the_frame_clock),
        cmocka_unit_test_teardown(scaled_units_divide_the_numbers_on_the_page, restore_a_summary),
        cmocka_unit_test(no_pictures_no_page),
        cmocka_unit_test_teardown(a_run_without_pictures_is_not_on_the_side_by_side_s_timeline,
                                  remove_other_lessons),
        cmocka_unit_test_teardown(the_lesson_s_poster_is_of_the_first_run_that_walked,
                                  remove_other_lessons),
        cmocka_unit_test(energy_picture_is_linked_when_the_run_wrote_one),
        cmocka_unit_test(fixpoint_picture_is_linked_when_the_search_drew_one),
        cmocka_unit_test(index_lists_kick_pages_in_name_order_and_checks_posters),
        cmocka_unit_test(refresh_brings_an_existing_page_up_to_date_and_makes_none),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
