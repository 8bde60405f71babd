/* test_keys.c - the key table: defaults, setting every key from text,
 * cross-key validation, suggestions and sweep axis values. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "kick_config.h"
#include "lesson/lesson.h"
#include "model/drive.h"

#define ERR_LEN 1024

/* Every settable key with one value it takes and one it refuses. The
 * test below also checks that this list and the key table have the same
 * keys, so a new key cannot go untested. */
static const struct {
    const char *section, *key, *good, *bad, *bad_says;
} cases[] = {
    { "model", "hip_mass", "2.5", "0", "is out of range: it must be > 0 kg" },
    { "model", "foot_mass", "0.5", "-1", "it must be > 0 kg" },
    { "model", "leg_length", "0.8", "abc", "is not a number" },
    { "model", "gravity", "1", "inf", "is not a finite number" },
    { "model", "slope", "-0.49", "0.5", "it must be > -0.5 rad and < 0.5 rad" },
    { "model", "equations", "paper", "printed", "write one of derived, paper" },
    { "impact", "restitution", "1", "1.01", "it must be between 0 and 1" },
    { "events", "scuffing", "fall", "falls", "did you mean `fall`?" },
    { "events", "min_step", "0", "1.5", "it must be between 0 and 1 rad" },
    { "events", "max_step_time", "1000", "1001", "it must be > 0 s and <= 1000 s" },
    { "actuation", "profile", "pulse", "square", "write one of none, sine, pulse" },
    { "actuation", "amplitude", "-0.2", "nan", "is not a finite number" },
    { "actuation", "omega", "0", "-1", "it must be between 0 and 10000 rad/s" },
    { "actuation", "phase", "3.14", "1e999", "is not a finite number" },
    { "actuation", "delay", "0.55", "-0.1", "it must be >= 0 s" },
    { "actuation", "width", "0.05", "1e-7", "it must be >= 1e-06 s" },
    { "actuation", "legs", "swing", "left", "write one of both, stance, swing" },
    { "events", "backward", "allow", "forward", "write one of fall, allow" },
    { "pushoff", "impulse", "0.2", "-0.1", "it must be >= 0 N s" },
    { "pushoff", "timing", "after", "during", "write one of before, after" },
    { "hip", "stiffness", "0.5", "-1", "it must be >= 0 N m/rad" },
    { "hip", "rest_angle", "0.3", "4", "it must be > -3.1416 rad and < 3.1416 rad" },
    { "hip", "torque", "-0.2", "strong", "is not a number" },
    { "hip", "delay", "0.1", "-0.1", "it must be >= 0 s" },
    { "hip", "width", "0.3", "0", "it must be >= 1e-06 s" },
    { "feedback", "setting", "hip.torque", "hip.stiffness", "write one of none, pushoff.impulse" },
    { "feedback", "gain_alpha", "0.5", "nan", "is not a finite number" },
    { "feedback", "gain_dphi1", "-0.3", "", "has no value" },
    { "feedback", "gain_dphi2", "0.1", "1/2", "is not a number" },
    { "feedback", "target", "0.2 -1.1 -0.3", "0.2 -1.1", "neither `fixpoint` nor three numbers" },
    { "feedback", "min", "-1", "low", "is not a number" },
    { "feedback", "max", "2", "inf", "is not a finite number" },
    { "solver", "method", "dopri", "rk4", "write one of adams, dopri" },
    { "solver", "rtol", "1e-14", "1e-15", "it must be between 1e-14 and 0.01" },
    { "solver", "atol", "1e-16", "0.1", "it must be between 1e-16 and 0.01" },
    { "solver", "max_time", "100000", "100001", "it must be > 0 s and <= 100000 s" },
    { "solver", "max_steps", "1000", "5", "it must be between 10 and 100000000" },
    { "render", "width", "16", "8193", "it must be between 16 and 8192 px" },
    { "render", "height", "8192", "10.5", "is not a whole number" },
    { "render", "fps", "240", "0.5", "it must be between 1 and 240 frames/s" },
    { "render", "slowdown", "0.01", "101", "it must be between 0.01 and 100" },
    { "render", "pictures", "walker poster", "all walker", "`all` and `none` stand alone" },
    { "render", "compression", "9", "10", "it must be between 0 and 9" },
    { "render", "gif_width", "480", "-1", "it must be between 0 and 8192 px" },
    { "render", "gif_fps", "50", "60", "it must be between 1 and 50 frames/s" },
    { "render", "view", "fixed", "static", "write one of follow, fixed" },
    { "render", "axes", "shared", "same", "write one of own, time, shared" },
    { "render", "units", "scaled", "si", "did you mean `SI`?" },
    { "run", "phi1", "-0.3", "0.2rad", "is not a number" },
    { "run", "dphi1", "-2.165", "", "has no value" },
    { "run", "phi2", "0.3", "x", "is not a number" },
    { "run", "dphi2", "0.5", "-inf", "is not a finite number" },
    { "run", "steps", "1000000", "0", "it must be between 1 and 1000000" },
    { "run", "duration", "100000", "0", "it must be > 0 s and <= 100000 s" },
    { "run", "start", "fixpoint", "fix", "did you mean `fixpoint`?" },
};
#define N_CASES (sizeof cases / sizeof cases[0])

static int is_params_section(const char *s)
{
    return strcmp(s, "lesson") && strcmp(s, "sweep");
}

static void every_key_in_the_table_has_a_case_and_back(void **state)
{
    (void)state;
    size_t n;
    const struct kick_key_doc *docs = kick_key_docs(&n);
    size_t settable = 0;
    for (size_t i = 0; i < n; i++) {
        if (!is_params_section(docs[i].section))
            continue;
        settable++;
        int found = 0;
        for (size_t c = 0; c < N_CASES; c++)
            found |= !strcmp(cases[c].section, docs[i].section) && !strcmp(cases[c].key, docs[i].key);
        if (!found)
            print_error("no test case for %s.%s\n", docs[i].section, docs[i].key);
        assert_true(found);
    }
    assert_int_equal(settable, N_CASES);
}

static void every_key_takes_a_valid_value(void **state)
{
    (void)state;
    char err[ERR_LEN];
    for (size_t c = 0; c < N_CASES; c++) {
        struct kick_params p;
        kick_params_default(&p);
        int rc = kick_params_set(&p, cases[c].section, cases[c].key, cases[c].good, err, sizeof err);
        if (rc)
            print_error("%s.%s = %s: %s\n", cases[c].section, cases[c].key, cases[c].good, err);
        assert_int_equal(rc, 0);
    }
}

static void every_key_refuses_an_invalid_value_and_says_why(void **state)
{
    (void)state;
    char err[ERR_LEN], full[64];
    for (size_t c = 0; c < N_CASES; c++) {
        struct kick_params p, before;
        kick_params_default(&p);
        before = p;
        err[0] = '\0';
        int rc = kick_params_set(&p, cases[c].section, cases[c].key, cases[c].bad, err, sizeof err);
        snprintf(full, sizeof full, "%s.%s", cases[c].section, cases[c].key);
        if (rc != -1 || !strstr(err, cases[c].bad_says) || !strstr(err, full))
            print_error("%s = `%s` gave %d: `%s`, expected `%s`\n", full, cases[c].bad, rc, err,
                        cases[c].bad_says);
        assert_int_equal(rc, -1);
        assert_non_null(strstr(err, cases[c].bad_says));
        assert_non_null(strstr(err, full));
        assert_memory_equal(&p, &before, sizeof p); /* a refused value changes nothing */
    }
}

/* mp4, webm and gif are pictures of every build's lessons; a build without
 * FFmpeg refuses them and names the fix, instead of leaving them out. */
static void a_video_needs_a_build_with_video(void **state)
{
    (void)state;
    char err[ERR_LEN] = "";
    struct kick_params p;
    kick_params_default(&p);
    int rc = kick_params_set(&p, "render", "pictures", "slide webm", err, sizeof err);
    if (KICK_HAVE_VIDEO) {
        assert_int_equal(rc, 0);
        assert_int_equal(p.render.pictures, KICK_PIC_SLIDE | KICK_PIC_WEBM);
    } else {
        assert_int_equal(rc, -1);
        assert_non_null(strstr(err, "render.pictures: `webm` needs kick built with video"));
        assert_non_null(strstr(err, "-Dvideo=enabled"));
    }
}

static void the_defaults_are_the_papers_biped(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    assert_float_equal(p.model.hip_mass, 0.1, 0);
    assert_float_equal(p.model.foot_mass, 1.0, 0);
    assert_float_equal(p.model.leg_length, 1.0, 0);
    assert_float_equal(p.model.gravity, 9.8, 0);
    assert_float_equal(p.model.slope, 0, 0);
    assert_int_equal(p.model.equations, KICK_EQ_DERIVED);
    assert_float_equal(p.impact.restitution, 0.5, 0);
    assert_int_equal(p.events.scuffing, KICK_SCUFF_IGNORE);
    assert_float_equal(p.events.min_step, 0.01, 0);
    assert_float_equal(p.events.max_step_time, 3, 0);
    assert_int_equal(p.actuation.profile, KICK_PROFILE_NONE);
    assert_float_equal(p.actuation.amplitude, 0.1, 0);
    assert_float_equal(p.actuation.omega, 10, 0);
    assert_float_equal(p.actuation.phase, 0, 0);
    assert_float_equal(p.actuation.delay, 0, 0);
    assert_float_equal(p.actuation.width, 0.2, 0);
    assert_int_equal(p.actuation.legs, KICK_LEGS_BOTH);
    assert_float_equal(p.solver.rtol, 1e-9, 0);
    assert_float_equal(p.solver.atol, 1e-9, 0);
    assert_float_equal(p.solver.max_time, 600, 0);
    assert_int_equal(p.render.width, 1920);
    assert_int_equal(p.render.height, 1080);
    assert_float_equal(p.render.fps, 30, 0);
    assert_float_equal(p.render.slowdown, 1, 0);
    /* the slide as PNG frames and, where the build can, as MP4; the poster */
    assert_int_equal(p.render.pictures,
                     KICK_PIC_SLIDE | KICK_PIC_POSTER | (KICK_HAVE_VIDEO ? KICK_PIC_MP4 : 0));
    assert_int_equal(p.render.compression, 3);
    assert_int_equal(p.render.gif_width, 0);
    assert_float_equal(p.render.gif_fps, 15, 0);
    assert_float_equal(p.run.phi1, 0.2, 0);
    assert_float_equal(p.run.dphi1, -2.165, 0);
    assert_float_equal(p.run.phi2, 0.2, 0);
    assert_float_equal(p.run.dphi2, 0, 0);
    assert_int_equal(p.run.steps, 10);
    assert_float_equal(p.run.duration, 10, 0);
    assert_int_equal(p.run.start, KICK_START_INITIAL);
    char err[ERR_LEN];
    assert_int_equal(kick_params_validate(&p, err, sizeof err), 0);
}

static void every_documented_default_is_accepted(void **state)
{
    (void)state;
    size_t n;
    const struct kick_key_doc *docs = kick_key_docs(&n);
    char err[ERR_LEN];
    for (size_t i = 0; i < n; i++) {
        assert_non_null(docs[i].doc);
        assert_true(docs[i].doc[0] != '\0');
        assert_true(docs[i].range[0] != '\0');
        assert_non_null(docs[i].unit);
        if (!is_params_section(docs[i].section))
            continue;
        struct kick_params p;
        kick_params_default(&p);
        assert_int_equal(kick_params_set(&p, docs[i].section, docs[i].key, docs[i].deflt, err,
                                         sizeof err), 0);
    }
}

static void the_docs_spell_ranges_and_units(void **state)
{
    (void)state;
    size_t n;
    const struct kick_key_doc *docs = kick_key_docs(&n);
    int seen = 0;
    for (size_t i = 0; i < n; i++) {
        if (!strcmp(docs[i].key, "hip_mass")) {
            assert_string_equal(docs[i].unit, "kg");
            assert_string_equal(docs[i].range, "> 0");
            assert_string_equal(docs[i].deflt, "0.1");
            seen++;
        } else if (!strcmp(docs[i].key, "equations")) {
            assert_string_equal(docs[i].range, "derived | paper");
            assert_string_equal(docs[i].deflt, "derived");
            seen++;
        } else if (!strcmp(docs[i].key, "slope")) {
            assert_string_equal(docs[i].range, "|slope| < 0.5");
            seen++;
        } else if (!strcmp(docs[i].key, "max_step_time")) {
            assert_string_equal(docs[i].range, "> 0, <= 1000");
            seen++;
        } else if (!strcmp(docs[i].key, "restitution")) {
            assert_string_equal(docs[i].range, "0..1");
            seen++;
        }
    }
    assert_int_equal(seen, 5);
}

/* events.scuffing's help states the depth rule with the number the
 * simulator uses (issue 31: "state the rule and its number"). */
static void the_scuffing_help_states_how_deep_a_scuff_may_go(void **state)
{
    (void)state;
    size_t n;
    const struct kick_key_doc *d = kick_key_docs(&n);
    char want[64];
    snprintf(want, sizeof want, "by at most %g %% of l0", 100.0 * KICK_SCUFF_DEPTH);
    for (size_t i = 0; i < n; i++)
        if (!strcmp(d[i].section, "events") && !strcmp(d[i].key, "scuffing")) {
            assert_non_null(strstr(d[i].doc, want));
            assert_non_null(strstr(d[i].doc, "through the floor"));
            return;
        }
    fail_msg("no events.scuffing in the key table");
}

/* The words steps.csv's feedback column is named by (feedback_hip_torque)
 * are feedback.setting's choices, in the enum's order. */
static void feedback_setting_words_are_the_key_table_s(void **state)
{
    (void)state;
    size_t n;
    const struct kick_key_doc *d = kick_key_docs(&n);
    for (size_t i = 0; i < n; i++)
        if (!strcmp(d[i].section, "feedback") && !strcmp(d[i].key, "setting")) {
            char want[200] = "";
            for (int s = KICK_FEEDBACK_NONE; s <= KICK_FEEDBACK_HIP_TORQUE; s++)
                snprintf(want + strlen(want), sizeof want - strlen(want), "%s%s",
                         s ? " | " : "", kick_feedback_setting_word((enum kick_feedback_setting)s));
            assert_string_equal(d[i].range, want);
            return;
        }
    fail_msg("no feedback.setting in the key table");
}

static void an_unknown_key_suggests_the_closest_and_lists_the_allowed(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    char err[ERR_LEN];
    assert_int_equal(kick_params_set(&p, "model", "hip_mas", "1", err, sizeof err), -1);
    assert_string_equal(err, "unknown key `hip_mas` in [model]; did you mean `hip_mass`? Allowed: "
                             "hip_mass, foot_mass, leg_length, gravity, slope, equations");
    /* Far from every key: no suggestion, only the list. */
    assert_int_equal(kick_params_set(&p, "model", "xyzzy", "1", err, sizeof err), -1);
    assert_null(strstr(err, "did you mean"));
    assert_non_null(strstr(err, "Allowed: hip_mass"));
    assert_int_equal(kick_params_set(&p, "modle", "hip_mass", "1", err, sizeof err), -1);
    assert_non_null(strstr(err, "unknown section `modle`"));
    assert_non_null(strstr(err, "did you mean `model`?"));
    assert_int_equal(kick_params_set(&p, "lesson", "title", "x", err, sizeof err), -1);
    assert_non_null(strstr(err, "is not a setting of a run"));
}

static void lookup_tells_the_type_of_a_key(void **state)
{
    (void)state;
    char err[ERR_LEN];
    assert_int_equal(kick_key_lookup("model", "hip_mass", NULL, 0), KICK_KEY_NUMBER);
    assert_int_equal(kick_key_lookup("run", "steps", NULL, 0), KICK_KEY_INTEGER);
    assert_int_equal(kick_key_lookup("actuation", "legs", NULL, 0), KICK_KEY_CHOICE);
    assert_int_equal(kick_key_lookup("lesson", "questions", NULL, 0), KICK_KEY_TEXT);
    assert_int_equal(kick_key_lookup("render", "pictures", NULL, 0), KICK_KEY_LIST);
    assert_int_equal(kick_key_lookup("sweep", "x", NULL, 0), KICK_KEY_AXIS);
    assert_int_equal(kick_key_lookup("run", "phi", err, sizeof err), -1);
    assert_non_null(strstr(err, "unknown key `phi` in [run NAME]; did you mean `phi1`?"));
    assert_non_null(strstr(err, "SECTION.KEY = value"));
    assert_int_equal(kick_key_lookup("run", "amplitude", err, sizeof err), -1);
    assert_non_null(strstr(err, "write `actuation.amplitude = ...`"));
}

static void choices_map_to_their_enum_values(void **state)
{
    (void)state;
    char err[ERR_LEN];
    assert_int_equal(kick_key_choice("model", "equations", "paper", err, sizeof err), KICK_EQ_PAPER);
    assert_int_equal(kick_key_choice("actuation", "legs", "swing", err, sizeof err), KICK_LEGS_SWING);
    assert_int_equal(kick_key_choice("run", "start", "fixpoint", err, sizeof err), KICK_START_FIXPOINT);
    assert_int_equal(kick_key_choice("sweep", "measure", "alpha", err, sizeof err), 7);
    assert_int_equal(kick_key_choice("sweep", "measure", "lamda_max", err, sizeof err), -1);
    assert_non_null(strstr(err, "did you mean `lambda_max`?"));
    struct kick_params p;
    kick_params_default(&p);
    assert_int_equal(kick_params_set(&p, "render", "pictures", " phase\tslide ", err, sizeof err), 0);
    assert_int_equal(p.render.pictures, KICK_PIC_PHASE | KICK_PIC_SLIDE);
    assert_int_equal(kick_params_set(&p, "render", "pictures", "none", err, sizeof err), 0);
    assert_int_equal(p.render.pictures, 0);
    assert_int_equal(kick_params_set(&p, "render", "pictures", "walker walker", err, sizeof err), -1);
    assert_non_null(strstr(err, "listed twice"));
}

static void numbers_are_read_whole_and_trimmed(void **state)
{
    (void)state;
    char err[ERR_LEN];
    struct kick_params p;
    kick_params_default(&p);
    assert_int_equal(kick_params_set(&p, "model", "hip_mass", "  2.5e-1  ", err, sizeof err), 0);
    assert_float_equal(p.model.hip_mass, 0.25, 0);
    assert_int_equal(kick_params_set(&p, "model", "hip_mass", "1 kg", err, sizeof err), -1);
    assert_non_null(strstr(err, "model.hip_mass = `1 kg` is not a number"));
    assert_int_equal(kick_params_set(&p, "run", "steps", "1e3", err, sizeof err), 0);
    assert_int_equal(p.run.steps, 1000);
    assert_int_equal(kick_params_set(&p, "run", "steps", "10.5", err, sizeof err), -1);
    assert_non_null(strstr(err, "is not a whole number"));
    assert_int_equal(kick_params_set(&p, "run", "phi1", "NaN", err, sizeof err), -1);
    assert_non_null(strstr(err, "not a finite number"));
    /* The message always fits the buffer it is given. */
    char tiny[8];
    assert_int_equal(kick_params_set(&p, "model", "hip_mass", "-1", tiny, sizeof tiny), -1);
    assert_int_equal(strlen(tiny), sizeof tiny - 1);
    assert_int_equal(kick_params_set(&p, "model", "hip_mass", "-1", NULL, 0), -1);
}

/* ---- kick_params_validate / kick_params_check ---- */

static void count_message(void *ctx, const char *message)
{
    (void)message;
    ++*(int *)ctx;
}

static void expect_invalid(const struct kick_params *p, const char *says)
{
    char err[ERR_LEN];
    assert_int_equal(kick_params_validate(p, err, sizeof err), -1);
    if (!strstr(err, says))
        print_error("got `%s`, expected `%s`\n", err, says);
    assert_non_null(strstr(err, says));
}

static void a_sine_on_one_leg_is_refused(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    p.actuation.profile = KICK_PROFILE_SINE;
    p.actuation.legs = KICK_LEGS_SWING;
    expect_invalid(&p, "use profile = pulse to kick one leg");
}

static void a_pulse_on_one_leg_needs_the_derived_equations(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    p.actuation.profile = KICK_PROFILE_PULSE;
    p.actuation.legs = KICK_LEGS_STANCE;
    char err[ERR_LEN];
    assert_int_equal(kick_params_validate(&p, err, sizeof err), 0);
    p.model.equations = KICK_EQ_PAPER;
    expect_invalid(&p, "the printed equations have one leg length for both legs; use equations = "
                       "derived for a kick on one leg");
}

static void the_printed_equations_need_a_level_floor(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    p.model.equations = KICK_EQ_PAPER;
    p.model.slope = 0.01;
    expect_invalid(&p, "the printed equations are for a level floor");
}

static void the_amplitude_must_be_shorter_than_the_leg(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    p.actuation.profile = KICK_PROFILE_PULSE;
    p.actuation.amplitude = -1.0;
    expect_invalid(&p, "must be less than model.leg_length");
    p.actuation.amplitude = 0.99;
    char err[ERR_LEN];
    assert_int_equal(kick_params_validate(&p, err, sizeof err), 0);
}

static void the_duration_must_fit_the_solvers_time_cap(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    p.run.duration = 601;
    expect_invalid(&p, "raise solver.max_time or shorten duration");
}

static void the_swing_foot_must_not_start_below_the_floor(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    p.run.phi1 = 0.3;
    p.run.phi2 = -0.3; /* |phi2| = |phi1|: on the floor, allowed */
    char err[ERR_LEN];
    assert_int_equal(kick_params_validate(&p, err, sizeof err), 0);
    p.run.phi2 = 0.29;
    expect_invalid(&p, "m below the floor: with equal legs it needs |phi2| >= |phi1|");
    /* A sine that starts the legs longer scales the height with them. */
    p.actuation.profile = KICK_PROFILE_SINE;
    p.actuation.amplitude = 0.5;
    p.actuation.phase = M_PI / 2;
    expect_invalid(&p, "below the floor");
}

static void frames_are_limited_unless_no_pictures(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    p.solver.max_time = 10000;
    p.run.duration = 4000; /* 4000 s x 30 fps = 120000 frames */
    expect_invalid(&p, "is 120000 frames; the limit is 100000: lower fps, slowdown or duration");
    p.render.pictures = 0;
    char err[ERR_LEN];
    assert_int_equal(kick_params_validate(&p, err, sizeof err), 0);
}

static void check_reports_every_problem(void **state)
{
    (void)state;
    struct kick_params p;
    kick_params_default(&p);
    p.model.equations = KICK_EQ_PAPER;
    p.model.slope = 0.1;
    p.actuation.profile = KICK_PROFILE_SINE;
    p.actuation.legs = KICK_LEGS_STANCE;
    p.run.duration = 700;
    int n = 0;
    assert_int_equal(kick_params_check(&p, count_message, &n), 3);
    assert_int_equal(n, 3);
    assert_int_equal(kick_params_check(&p, NULL, NULL), 3);
}

/* ---- helpers ---- */

static void the_closest_word_is_suggested_only_when_close(void **state)
{
    (void)state;
    const char *words[] = { "hip_mass", "foot_mass", "leg_length", "gravity", "slope" };
    size_t n = sizeof words / sizeof words[0];
    assert_string_equal(kick_closest_word("hip_mas", words, n), "hip_mass");
    assert_string_equal(kick_closest_word("sloep", words, n), "slope"); /* a swap */
    assert_string_equal(kick_closest_word("Gravity", words, n), "gravity");
    assert_string_equal(kick_closest_word("leg", words, n), "leg_length"); /* a beginning */
    assert_null(kick_closest_word("x", words, n));
    assert_null(kick_closest_word("mass", words, n));
    assert_null(kick_closest_word("", words, n));
}

static void axis_values_run_from_from_to_to(void **state)
{
    (void)state;
    struct kick_sweep_axis a = { .key = "actuation.delay", .numeric = 1, .from = 0, .to = 0.5,
                                 .count = 11 };
    char buf[64];
    assert_int_equal(kick_lesson_sweep_axis_format(&a, 0, buf, sizeof buf), 0);
    assert_string_equal(buf, "0");
    assert_int_equal(kick_lesson_sweep_axis_format(&a, 3, buf, sizeof buf), 0);
    assert_float_equal(strtod(buf, NULL), 0.15, 1e-15);
    assert_int_equal(kick_lesson_sweep_axis_format(&a, 10, buf, sizeof buf), 0);
    assert_string_equal(buf, "0.5");
    assert_int_equal(kick_lesson_sweep_axis_format(&a, 11, buf, sizeof buf), -1);
    struct kick_sweep_axis steps = { .key = "run.steps", .numeric = 1, .from = 1, .to = 10,
                                     .count = 4 };
    assert_int_equal(kick_lesson_sweep_axis_format(&steps, 2, buf, sizeof buf), 0);
    assert_string_equal(buf, "7");
    char *choices[] = { "both", "stance" };
    struct kick_sweep_axis legs = { .key = "actuation.legs", .count = 2, .choices = choices };
    assert_int_equal(kick_lesson_sweep_axis_format(&legs, 1, buf, sizeof buf), 0);
    assert_string_equal(buf, "stance");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_key_in_the_table_has_a_case_and_back),
        cmocka_unit_test(every_key_takes_a_valid_value),
        cmocka_unit_test(every_key_refuses_an_invalid_value_and_says_why),
        cmocka_unit_test(the_defaults_are_the_papers_biped),
        cmocka_unit_test(a_video_needs_a_build_with_video),
        cmocka_unit_test(every_documented_default_is_accepted),
        cmocka_unit_test(the_docs_spell_ranges_and_units),
        cmocka_unit_test(the_scuffing_help_states_how_deep_a_scuff_may_go),
        cmocka_unit_test(feedback_setting_words_are_the_key_table_s),
        cmocka_unit_test(an_unknown_key_suggests_the_closest_and_lists_the_allowed),
        cmocka_unit_test(lookup_tells_the_type_of_a_key),
        cmocka_unit_test(choices_map_to_their_enum_values),
        cmocka_unit_test(numbers_are_read_whole_and_trimmed),
        cmocka_unit_test(a_sine_on_one_leg_is_refused),
        cmocka_unit_test(a_pulse_on_one_leg_needs_the_derived_equations),
        cmocka_unit_test(the_printed_equations_need_a_level_floor),
        cmocka_unit_test(the_amplitude_must_be_shorter_than_the_leg),
        cmocka_unit_test(the_duration_must_fit_the_solvers_time_cap),
        cmocka_unit_test(the_swing_foot_must_not_start_below_the_floor),
        cmocka_unit_test(frames_are_limited_unless_no_pictures),
        cmocka_unit_test(check_reports_every_problem),
        cmocka_unit_test(the_closest_word_is_suggested_only_when_close),
        cmocka_unit_test(axis_values_run_from_from_to_to),
    };
    return cmocka_run_group_tests_name("lesson keys", tests, NULL, NULL);
}
