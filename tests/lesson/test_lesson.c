/* test_lesson.c - reading lesson files: good lessons give the expected
 * settings; problems of the whole file (missing, a folder, too big,
 * binary, empty) are reported as `FILE: message`. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "io/lesson_file.h"
#include "lesson/lesson.h"

/* A scratch folder for the files the tests write, removed at the end. */
struct scratch {
    char dir[4096];
    char path[8192]; /* the last file written */
};

static int make_scratch(void **state)
{
    struct scratch *s = calloc(1, sizeof *s);
    if (!s)
        return -1;
    const char *tmp = getenv("TMPDIR");
    snprintf(s->dir, sizeof s->dir, "%s/kick-lesson-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(s->dir)) {
        free(s);
        return -1;
    }
    *state = s;
    return 0;
}

static int remove_scratch(void **state)
{
    struct scratch *s = *state;
    DIR *d = opendir(s->dir);
    if (d) {
        struct dirent *e;
        char p[8192];
        while ((e = readdir(d))) {
            if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
                continue;
            snprintf(p, sizeof p, "%s/%s", s->dir, e->d_name);
            if (remove(p))
                rmdir(p);
        }
        closedir(d);
    }
    rmdir(s->dir);
    free(s);
    return 0;
}

/* Writes n bytes of text to DIR/name; returns the path. */
static const char *write_bytes(struct scratch *s, const char *name, const char *text, size_t n)
{
    snprintf(s->path, sizeof s->path, "%s/%s", s->dir, name);
    FILE *f = fopen(s->path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, n, f), n);
    assert_int_equal(fclose(f), 0);
    return s->path;
}

static const char *write_file(struct scratch *s, const char *name, const char *text)
{
    return write_bytes(s, name, text, strlen(text));
}

/* Loads a lesson that must be good; prints the diagnostics if not. */
static void load_good(const char *path, struct kick_lesson *l)
{
    struct kick_diags d = { 0 };
    int rc = kick_lesson_load(path, l, &d);
    if (rc)
        kick_diags_print(&d, stderr);
    assert_int_equal(rc, 0);
    assert_int_equal(d.count, 0);
    kick_diags_free(&d);
}

/* Loads a lesson that must fail with one diagnostic at LINE containing SAYS. */
static void load_bad(const char *path, int line, const char *says)
{
    struct kick_lesson l;
    struct kick_diags d = { 0 };
    int rc = kick_lesson_load(path, &l, &d);
    if (rc != 1 || d.count != 1 || d.items[0].line != line || !strstr(d.items[0].message, says)) {
        print_error("expected one `%d: %s`, got %d:\n", line, says, rc);
        kick_diags_print(&d, stderr);
    }
    assert_int_equal(rc, 1);
    assert_int_equal(d.count, 1);
    assert_int_equal(d.items[0].line, line);
    assert_non_null(strstr(d.items[0].message, says));
    assert_null(l.runs);
    kick_lesson_free(&l);
    kick_diags_free(&d);
}

/* ---- good lessons ---- */

static void a_lone_run_gets_every_default(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "01-walk.lesson", "[run walk]\n"), &l);
    struct kick_params def;
    kick_params_default(&def);
    assert_string_equal(l.stem, "01-walk");
    assert_string_equal(l.path, s->path);
    assert_null(l.title);
    assert_null(l.questions);
    assert_int_equal(l.n_runs, 1);
    assert_string_equal(l.runs[0].name, "walk");
    assert_int_equal(l.runs[0].line, 1);
    assert_memory_equal(&l.base, &def, sizeof def);
    assert_memory_equal(&l.runs[0].params, &def, sizeof def);
    assert_int_equal(l.n_sweeps, 0);
    kick_lesson_free(&l);
    assert_null(l.stem);
}

/* A run's label says what it changes, from its own override lines, in
 * their order: symbols with units, choices by key and word, and nothing of
 * the pictures, the solver or the rules of its end. */
static void a_run_label_says_what_its_overrides_change(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "label.lesson",
                         "[impact]\nrestitution = 0.5\n"
                         "[run plastic]\nimpact.restitution = 0   ; no bounce\n"
                         "[run kicked]\nactuation.profile = pulse\nactuation.amplitude = -0.04\n"
                         "actuation.delay = 0.1\nrender.slowdown = 2\nevents.scuffing = fall\n"
                         "solver.rtol = 1e-8\nphi1 = 0.1\n"
                         "[run plain]\nphi1 = 0.2\n"),
              &l);
    char label[256];
    kick_run_label(&l.runs[0], label, sizeof label);
    assert_string_equal(label, "\u03b7 = 0");
    assert_int_equal(l.runs[0].n_overrides, 1);
    assert_string_equal(l.runs[0].overrides[0].key, "impact.restitution");
    assert_int_equal(l.runs[0].overrides[0].line, 4);
    kick_run_label(&l.runs[1], label, sizeof label);
    assert_string_equal(label, "profile = pulse, A = \u22120.04 m, delay = 0.1 s");
    kick_run_label(&l.runs[2], label, sizeof label);
    assert_string_equal(label, "");
    /* Too small a buffer cuts between items, never inside one. */
    char small[20];
    kick_run_label(&l.runs[1], small, sizeof small);
    assert_string_equal(small, "profile = pulse");
    kick_lesson_free(&l);
}

/* The size of a label unit: 1 in SI and in a lesson written with
 * g = l0 = M = 1 (auto: scaled); in a lesson written in SI but labelled in
 * scaled units, sqrt(l0/g), l0, sqrt(g l0), sqrt(g/l0) and M g l0. */
static void scaled_units_have_the_sizes_of_the_lesson_s_walker(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "units.lesson",
                         "[model]\nhip_mass = 2\nleg_length = 0.8\ngravity = 9.8\n"
                         "[run si]\nphi1 = 0.2\n"
                         "[run scaled]\nrender.units = scaled\n"
                         "[run one]\nmodel.gravity = 1\nmodel.leg_length = 1\nmodel.hip_mass = 1\n"),
              &l);
    const double g = 9.8, l0 = 0.8, M = 2;
    const struct {
        enum kick_dimension d;
        double scaled;
    } want[] = {
        {KICK_DIM_TIME, sqrt(l0 / g)},  {KICK_DIM_LENGTH, l0}, {KICK_DIM_SPEED, sqrt(g * l0)},
        {KICK_DIM_RATE, sqrt(g / l0)},  {KICK_DIM_ENERGY, M * g * l0},
        {KICK_DIM_IMPULSE, M * sqrt(g * l0)}, {KICK_DIM_TORQUE, M * g * l0},
    };
    assert_false(kick_params_scaled_units(&l.runs[0].params));
    assert_true(kick_params_scaled_units(&l.runs[1].params));
    assert_true(kick_params_scaled_units(&l.runs[2].params));
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        assert_true(kick_params_unit_size(&l.runs[0].params, want[i].d) == 1);
        const double got = kick_params_unit_size(&l.runs[1].params, want[i].d);
        if (!(fabs(got - want[i].scaled) <= 1e-12 * want[i].scaled))
            fail_msg("dimension %d: %.17g, expected %.17g", (int)want[i].d, got, want[i].scaled);
        assert_true(kick_params_unit_size(&l.runs[2].params, want[i].d) == 1);
    }
    /* a torque is not an energy by name: N m, scaled M g l */
    assert_string_equal(kick_params_unit_name(&l.runs[0].params, KICK_DIM_TORQUE), "N m");
    assert_string_equal(kick_params_unit_name(&l.runs[1].params, KICK_DIM_TORQUE), "M g l");
    kick_lesson_free(&l);
}

/* The simulator's sentences say their numbers in SI; a run labelled in
 * scaled units says them divided by its units (sqrt(l0/g) = 2/7 s,
 * sqrt(g l0) = 2.8 m/s, M sqrt(g l0) = 5.6 N s here), a run in SI as they
 * are, and numbers without a unit never change. */
static void a_reason_is_said_in_the_run_s_units(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "say.lesson",
                         "[model]\nhip_mass = 2\nleg_length = 0.8\ngravity = 9.8\n"
                         "[run si]\nphi1 = 0.2\n"
                         "[run scaled]\nrender.units = scaled\n"
                         "[run one]\nmodel.gravity = 1\nmodel.leg_length = 1\nmodel.hip_mass = 1\n"),
              &l);
    const struct kick_params *si = &l.runs[0].params, *scaled = &l.runs[1].params,
                             *one = &l.runs[2].params;
    const struct {
        const char *text, *scaled, *one;
        double t_exact;
    } cases[] = {
        {"fell: tipped backwards at t = 0.400 s (the stance leg rotated back past its "
         "starting angle 0.097 rad)",
         "fell: tipped backwards at t = 1.400 \u221a(l/g) (the stance leg rotated back past "
         "its starting angle 0.097 rad)",
         "fell: tipped backwards at t = 0.400 \u221a(l/g) (the stance leg rotated back past "
         "its starting angle 0.097 rad)",
         NAN},
        /* the end time's own digits, not its rounding's (0.4004 s: 1.4014, not 1.400) */
        {"fell: the hip hit the floor at t = 0.400 s", "fell: the hip hit the floor at t = 1.401 \u221a(l/g)",
         "fell: the hip hit the floor at t = 0.400 \u221a(l/g)", 0.4004},
        {"walking: reached the run's duration of 10 s after 3 steps",
         "walking: reached the run's duration of 35 \u221a(l/g) after 3 steps",
         "walking: reached the run's duration of 10 \u221a(l/g) after 3 steps", NAN},
        {"fell: the heel strike at t = 0.280 s would need the floor to pull the foot down "
         "(normal impulse -0.0123 N s): the foot was not landing",
         "fell: the heel strike at t = 0.980 \u221a(l/g) would need the floor to pull the foot "
         "down (normal impulse -0.0022 M \u221a(g l)): the foot was not landing",
         "fell: the heel strike at t = 0.280 \u221a(l/g) would need the floor to pull the foot "
         "down (normal impulse -0.0123 M \u221a(g l)): the foot was not landing",
         NAN},
        {"double support needed at t = 1.000 s: the strike would push the trailing foot into "
         "the floor (0.056 m/s downward)",
         "double support needed at t = 3.500 \u221a(l/g): the strike would push the trailing "
         "foot into the floor (0.020 \u221a(g l) downward)",
         "double support needed at t = 1.000 \u221a(l/g): the strike would push the trailing "
         "foot into the floor (0.056 \u221a(g l) downward)",
         NAN},
        {"fell: the swing foot scuffed the floor at t = 0.700 s (phi1 = 0.150 rad, not a step "
         "ahead; events.scuffing = fall)",
         "fell: the swing foot scuffed the floor at t = 2.450 \u221a(l/g) (phi1 = 0.150 rad, not "
         "a step ahead; events.scuffing = fall)",
         "fell: the swing foot scuffed the floor at t = 0.700 \u221a(l/g) (phi1 = 0.150 rad, not "
         "a step ahead; events.scuffing = fall)",
         NAN},
        {"walking: took its 30 steps", "walking: took its 30 steps", "walking: took its 30 steps",
         NAN},
        /* a unit that ends the sentence, its full stop kept; "s.t" stays a word */
        {"fell at t = 0.400 s. Then 2 s.t", "fell at t = 1.400 \u221a(l/g). Then 2 s.t",
         "fell at t = 0.400 \u221a(l/g). Then 2 s.t", NAN},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char got[512];
        kick_params_say(si, cases[i].text, cases[i].t_exact, got, sizeof got);
        assert_string_equal(got, cases[i].text);
        kick_params_say(scaled, cases[i].text, cases[i].t_exact, got, sizeof got);
        assert_string_equal(got, cases[i].scaled);
        kick_params_say(one, cases[i].text, cases[i].t_exact, got, sizeof got);
        assert_string_equal(got, cases[i].one);
    }
    /* a short buffer gets as much as fits, terminated */
    char small[24];
    kick_params_say(scaled, cases[0].text, NAN, small, sizeof small);
    assert_string_equal(small, "fell: tipped backwards ");
    kick_params_say(scaled, "at t = 0.400 s", NAN, small, 12);
    assert_string_equal(small, "at t = 1.40");
    kick_lesson_free(&l);
}

static void runs_copy_the_base_whatever_the_order_and_override_it(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "order.lesson",
                         "[run plain]\n"
                         "steps = 20\n"
                         "[run kicked]\n"
                         "phi1 = 0.15\n"
                         "actuation.amplitude = 0.05\n"
                         "run.dphi1 = -1.5\n"
                         "model.hip_mass = 2\n"
                         "[model]\n"
                         "hip_mass = 1.5 ; kg, a heavier hip\n"
                         "foot_mass: 0.1\n"
                         "[actuation]\n"
                         "profile = pulse\n"
                         "legs = stance\n"
                         "[render]\n"
                         "pictures = walker poster\n"),
              &l);
    assert_int_equal(l.n_runs, 2);
    const struct kick_run *plain = kick_lesson_find_run(&l, "plain");
    const struct kick_run *kicked = kick_lesson_find_run(&l, "kicked");
    assert_non_null(plain);
    assert_non_null(kicked);
    assert_null(kick_lesson_find_run(&l, "nope"));
    assert_float_equal(l.base.model.hip_mass, 1.5, 0);
    assert_int_equal(l.base.run.steps, 10); /* run keys do not touch the base */
    /* Base settings reach runs written before them. */
    assert_float_equal(plain->params.model.hip_mass, 1.5, 0);
    assert_float_equal(plain->params.model.foot_mass, 0.1, 0);
    assert_int_equal(plain->params.actuation.profile, KICK_PROFILE_PULSE);
    assert_int_equal(plain->params.actuation.legs, KICK_LEGS_STANCE);
    assert_int_equal(plain->params.render.pictures, KICK_PIC_WALKER | KICK_PIC_POSTER);
    assert_int_equal(plain->params.run.steps, 20);
    assert_float_equal(plain->params.actuation.amplitude, 0.1, 0);
    /* The run's own keys win over the base. */
    assert_float_equal(kicked->params.model.hip_mass, 2, 0);
    assert_float_equal(kicked->params.actuation.amplitude, 0.05, 0);
    assert_float_equal(kicked->params.run.phi1, 0.15, 0);
    assert_float_equal(kicked->params.run.dphi1, -1.5, 0);
    assert_int_equal(kicked->params.run.steps, 10);
    assert_int_equal(kicked->line, 3);
    kick_lesson_free(&l);
}

static void text_keys_join_their_continuation_lines(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "text.lesson",
                         "[lesson]\n"
                         "title = The paper's biped\n"
                         "goal = See it fall.\n"
                         "questions = 1. Why does it fall?\n"
                         "    2. What does the restitution change?\n"
                         "\n"
                         "    ; a comment inside is skipped\n"
                         "    3. And the slope?\n"
                         "notes =\n"
                         "  first note\n"
                         "  second note\n"
                         "[run walk]\n"),
              &l);
    assert_string_equal(l.title, "The paper's biped");
    assert_string_equal(l.goal, "See it fall.");
    assert_string_equal(l.questions, "1. Why does it fall?\n2. What does the restitution change?\n"
                                     "3. And the slope?");
    assert_string_equal(l.notes, "first note\nsecond note");
    kick_lesson_free(&l);
}

/* [lesson] try: tries separated by `|` or on lines of their own (comments
 * and blank lines between them skipped), each one or more edits separated
 * by `,`, kept as --set takes them and as a student reads them, each with
 * its own line. */
static void suggested_edits_are_read_with_their_lines(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "tries.lesson",
                         "[lesson]\n"
                         "try =\n"
                         "  walk.run.dphi1 = -2.1 | run.steps=2 ,  a.b.model.slope = 0.01\n"
                         "\n"
                         "  ; a comment\n"
                         "  | render.pictures = slide poster |\n"
                         "  walk.run.steps = 3,\n"
                         "    ; a comment inside a try that goes on\n"
                         "    walk.run.duration = 4 | run.steps = 5\n"
                         "[run walk]\n"
                         "[run a.b]\n"),
              &l);
    assert_int_equal(l.n_tries, 5);
    assert_int_equal(l.tries[0].line, 3);
    assert_int_equal(l.tries[0].n_edits, 1);
    assert_string_equal(l.tries[0].edit[0], "walk.run.dphi1=-2.1");
    assert_string_equal(l.tries[0].text, "walk.run.dphi1 = -2.1");
    assert_int_equal(l.tries[1].line, 3);
    assert_int_equal(l.tries[1].n_edits, 2);
    assert_string_equal(l.tries[1].edit[0], "run.steps=2");
    assert_string_equal(l.tries[1].edit[1], "a.b.model.slope=0.01");
    assert_string_equal(l.tries[1].text, "run.steps = 2, a.b.model.slope = 0.01");
    assert_int_equal(l.tries[2].line, 6);
    assert_string_equal(l.tries[2].edit[0], "render.pictures=slide poster");
    /* a line that ends with `,` goes on with the same try on the next */
    assert_int_equal(l.tries[3].line, 7);
    assert_int_equal(l.tries[3].n_edits, 2);
    assert_string_equal(l.tries[3].text, "walk.run.steps = 3, walk.run.duration = 4");
    assert_int_equal(l.tries[4].line, 7);
    assert_string_equal(l.tries[4].edit[0], "run.steps=5");
    /* the edits change nothing of the lesson itself */
    assert_int_equal(l.runs[0].params.run.steps, 10);
    kick_lesson_free(&l);
}

static void a_list_may_continue_on_indented_lines(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "list.lesson",
                         "[render]\n"
                         "pictures = walker\n"
                         "   phase angles\n"
                         "[run walk]\n"),
              &l);
    assert_int_equal(l.runs[0].params.render.pictures,
                     KICK_PIC_WALKER | KICK_PIC_PHASE | KICK_PIC_ANGLES);
    kick_lesson_free(&l);
}

static void a_sweep_has_numeric_and_choice_axes(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "sweep.lesson",
                         "[sweep]\n"
                         "x = actuation.delay 0 0.5 11\n"
                         "y = actuation.legs both stance swing\n"
                         "run = kick\n"
                         "start = fixpoint\n"
                         "measure = lambda_max speed\n"
                         "[run walk]\n"
                         "[run kick]\n"
                         "actuation.profile = pulse\n"),
              &l);
    const struct kick_sweep *w = &l.sweeps[0];
    assert_int_equal(w->present, 1);
    assert_int_equal(w->line, 1);
    assert_int_equal(w->n_axes, 2);
    assert_string_equal(w->axis[0].key, "actuation.delay");
    assert_int_equal(w->axis[0].numeric, 1);
    assert_float_equal(w->axis[0].from, 0, 0);
    assert_float_equal(w->axis[0].to, 0.5, 0);
    assert_int_equal(w->axis[0].count, 11);
    assert_string_equal(w->axis[1].key, "actuation.legs");
    assert_int_equal(w->axis[1].numeric, 0);
    assert_int_equal(w->axis[1].count, 3);
    assert_string_equal(w->axis[1].choices[2], "swing");
    assert_string_equal(w->run, "kick");
    assert_int_equal(w->start, KICK_SWEEP_START_FIXPOINT);
    assert_int_equal(w->n_measures, 2);
    assert_string_equal(w->measures[0], "lambda_max");
    assert_string_equal(w->measures[1], "speed");
    kick_lesson_free(&l);
}

static void a_sweep_defaults_to_the_first_run_and_steps(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "sweep2.lesson",
                         "[run first]\n"
                         "[run second]\n"
                         "[sweep]\n"
                         "x = run.phi1 0.1 0.3 5\n"),
              &l);
    assert_int_equal(l.sweeps[0].n_axes, 1);
    assert_string_equal(l.sweeps[0].axis[0].key, "run.phi1");
    assert_string_equal(l.sweeps[0].run, "first");
    assert_int_equal(l.sweeps[0].start, KICK_SWEEP_START_INITIAL);
    assert_int_equal(l.sweeps[0].n_measures, 1);
    assert_string_equal(l.sweeps[0].measures[0], "steps");
    kick_lesson_free(&l);
}

/* start = continue is a sweep's word only: a run cannot start so. */
static void a_sweep_may_continue_along_x_but_a_run_may_not(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "sweep3.lesson",
                         "[run first]\n"
                         "[sweep]\n"
                         "x = model.slope 0.01 0.02 3\n"
                         "start = continue\n"),
              &l);
    assert_int_equal(l.sweeps[0].start, KICK_SWEEP_START_CONTINUE);
    kick_lesson_free(&l);
    load_bad(write_file(s, "run-continue.lesson", "[run first]\nstart = continue\n"), 2,
             "run.start = `continue` is not allowed");
}

static void windows_line_ends_and_a_bom_are_read(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "crlf.lesson",
                         "\xEF\xBB\xBF[model]\r\n"
                         "hip_mass = 0.3\r\n"
                         "\r\n"
                         "[run walk]\r\n"
                         "steps = 3\r\n"),
              &l);
    assert_float_equal(l.runs[0].params.model.hip_mass, 0.3, 0);
    assert_int_equal(l.runs[0].params.run.steps, 3);
    kick_lesson_free(&l);
}

static void the_stem_drops_folder_and_extension(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    load_good(write_file(s, "02-kick.v2.ini", "[run a]\n"), &l);
    assert_string_equal(l.stem, "02-kick.v2");
    kick_lesson_free(&l);
    load_good(write_file(s, "noext", "[run a]\n"), &l);
    assert_string_equal(l.stem, "noext");
    kick_lesson_free(&l);
    load_bad(write_file(s, "bad name.lesson", "[run a]\n"), 0,
             "the file name gives the output folder `bad name`, which contains a space");
}

static void the_lessons_in_tests_good_load(void **state)
{
    (void)state;
    const char *root = getenv("KICK_SOURCE_ROOT");
    assert_non_null(root);
    char dir[4096], path[8192];
    snprintf(dir, sizeof dir, "%s/tests/lesson/good", root);
    DIR *d = opendir(dir);
    assert_non_null(d);
    struct dirent *e;
    int n = 0;
    while ((e = readdir(d))) {
        size_t len = strlen(e->d_name);
        if (len < 8 || strcmp(e->d_name + len - 7, ".lesson"))
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        struct kick_lesson l;
        load_good(path, &l);
        assert_true(l.n_runs >= 1);
        kick_lesson_free(&l);
        n++;
    }
    closedir(d);
    assert_true(n >= 1);
}

/* ---- problems of the whole file ---- */

static void a_missing_file_says_why(void **state)
{
    struct scratch *s = *state;
    char path[8192];
    snprintf(path, sizeof path, "%s/no-such.lesson", s->dir);
    load_bad(path, 0, "cannot open the file: No such file or directory");
}

static void a_folder_is_not_a_lesson(void **state)
{
    struct scratch *s = *state;
    char path[8192];
    snprintf(path, sizeof path, "%s/folder.lesson", s->dir);
    assert_int_equal(mkdir(path, 0700), 0);
    load_bad(path, 0, "this is a folder, not a lesson file");
}

static void a_file_of_two_mib_is_too_big(void **state)
{
    struct scratch *s = *state;
    size_t n = 2u << 20;
    char *big = malloc(n);
    assert_non_null(big);
    for (size_t i = 0; i < n; i++)
        big[i] = i % 64 == 63 ? '\n' : ';';
    const char *path = write_bytes(s, "big.lesson", big, n);
    free(big);
    load_bad(path, 0, "the file is 2.0 MiB; a lesson is at most 1 MiB");
}

static void a_file_with_nul_bytes_is_binary(void **state)
{
    struct scratch *s = *state;
    load_bad(write_bytes(s, "binary.lesson", "[run a]\n\0\x01\x02", 11), 0,
             "the file contains NUL bytes");
}

static void a_file_of_zero_bytes_is_empty(void **state)
{
    struct scratch *s = *state;
    load_bad(write_bytes(s, "zero.lesson", "", 0), 0, "the file is empty");
    load_bad(write_file(s, "blank.lesson", "\n  \n; only a comment\n"), 0, "the file is empty");
}

static void an_unreadable_file_says_why(void **state)
{
    struct scratch *s = *state;
    const char *path = write_file(s, "secret.lesson", "[run a]\n");
    assert_int_equal(chmod(path, 0), 0);
    FILE *f = fopen(path, "r");
    if (f) { /* running as root: permissions do not stop us */
        fclose(f);
        skip();
    }
    load_bad(path, 0, "cannot open the file: Permission denied");
}

/* ---- diagnostics ---- */

static void diagnostics_print_as_file_line_message(void **state)
{
    (void)state;
    struct kick_diags d = { 0 };
    kick_diags_add(&d, "a.lesson", 3, "bad %s", "value");
    kick_diags_add(&d, "a.lesson", 0, "the file is empty");
    char buf[256] = { 0 };
    FILE *f = fmemopen(buf, sizeof buf - 1, "w");
    assert_non_null(f);
    kick_diags_print(&d, f);
    fclose(f);
    assert_string_equal(buf, "a.lesson:3: bad value\na.lesson: the file is empty\n");
    kick_diags_free(&d);
    assert_int_equal(d.count, 0);
    assert_null(d.items);
}

static void diagnostics_are_in_file_order_and_appended(void **state)
{
    struct scratch *s = *state;
    struct kick_diags d = { 0 };
    kick_diags_add(&d, "earlier", 99, "kept");
    struct kick_lesson l;
    /* The run's cross-check (reported at its header, line 2) comes before
     * the bad key of line 6, although it is found after it. */
    int rc = kick_lesson_load(write_file(s, "order2.lesson",
                                         "; two problems\n"
                                         "[run low]\n"
                                         "phi1 = 0.3\n"
                                         "phi2 = 0.1\n"
                                         "[lesson]\n"
                                         "titel = x\n"),
                              &l, &d);
    assert_int_equal(rc, 2);
    assert_int_equal(d.count, 3);
    assert_string_equal(d.items[0].message, "kept");
    assert_int_equal(d.items[1].line, 2);
    assert_non_null(strstr(d.items[1].message, "run `low`: the swing foot starts"));
    assert_int_equal(d.items[2].line, 6);
    assert_non_null(strstr(d.items[2].message, "did you mean `title`?"));
    kick_lesson_free(&l);
    kick_diags_free(&d);
}

static void loading_without_a_diagnostics_list_still_counts(void **state)
{
    struct scratch *s = *state;
    struct kick_lesson l;
    assert_int_equal(kick_lesson_load(write_file(s, "c.lesson", "[model]\nslope = 1\n"), &l, NULL), 2);
    kick_lesson_free(&l);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_lone_run_gets_every_default),
        cmocka_unit_test(a_run_label_says_what_its_overrides_change),
        cmocka_unit_test(scaled_units_have_the_sizes_of_the_lesson_s_walker),
        cmocka_unit_test(a_reason_is_said_in_the_run_s_units),
        cmocka_unit_test(runs_copy_the_base_whatever_the_order_and_override_it),
        cmocka_unit_test(text_keys_join_their_continuation_lines),
        cmocka_unit_test(suggested_edits_are_read_with_their_lines),
        cmocka_unit_test(a_list_may_continue_on_indented_lines),
        cmocka_unit_test(a_sweep_has_numeric_and_choice_axes),
        cmocka_unit_test(a_sweep_defaults_to_the_first_run_and_steps),
        cmocka_unit_test(a_sweep_may_continue_along_x_but_a_run_may_not),
        cmocka_unit_test(windows_line_ends_and_a_bom_are_read),
        cmocka_unit_test(the_stem_drops_folder_and_extension),
        cmocka_unit_test(the_lessons_in_tests_good_load),
        cmocka_unit_test(a_missing_file_says_why),
        cmocka_unit_test(a_folder_is_not_a_lesson),
        cmocka_unit_test(a_file_of_two_mib_is_too_big),
        cmocka_unit_test(a_file_with_nul_bytes_is_binary),
        cmocka_unit_test(a_file_of_zero_bytes_is_empty),
        cmocka_unit_test(an_unreadable_file_says_why),
        cmocka_unit_test(diagnostics_print_as_file_line_message),
        cmocka_unit_test(diagnostics_are_in_file_order_and_appended),
        cmocka_unit_test(loading_without_a_diagnostics_list_still_counts),
    };
    return cmocka_run_group_tests_name("lesson files", tests, make_scratch, remove_scratch);
}
