/* keys.c - the one table of lesson keys, and setting a key from its text.
 *
 * KICK_KEY_TABLE below is the only place a key is described: section, name,
 * type, where it lives in struct kick_params, its range, its choices, its
 * default, unit and documentation line. It is expanded twice, into the
 * descriptors the parser checks values against and into the documentation
 * kick_key_docs() returns, so the two cannot drift; kick_params_default()
 * sets every key from the table's default text through the same parser a
 * lesson line goes through.
 *
 * Ranges are written as a kind and two bounds, e.g. GT_LE(0, 1000): the
 * parser reads the numbers, the documentation gets their spelling ("> 0,
 * <= 1000") by stringification. Choices are written "a | b | c"; a choice's
 * position in that text is its enum value.
 */
#include <assert.h>
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kick_config.h"
#include "lesson/lesson.h"

/* The pictures a run writes unless its lesson says otherwise: the slide as
 * PNG frames and as MP4, and the poster; a build without FFmpeg makes no MP4. */
#if KICK_HAVE_VIDEO
#define PICTURES_DEFAULT "slide poster mp4"
#else
#define PICTURES_DEFAULT "slide poster"
#endif

/* P: a setting in struct kick_params; O: a key of [lesson] or [sweep],
 * stored by the lesson parser itself (no field here).
 * P(section, key, TYPE, field, RANGE, lo, hi, choices, default, unit, doc)
 * O(section, key, TYPE, RANGE, lo, hi, choices, default, unit, doc)
 * TYPE is a kick_key_type without its prefix; RANGE one of the kinds below
 * (ANY, GT, GE, GT_LE, IN, ABS_LT, CHOICE, LIST_ALL, LIST, TEXT, AXIS). */
#define KICK_KEY_TABLE(P, O)                                                                    \
    O("lesson", "title", TEXT, TEXT, 0, 0, "", "", "",                                          \
      "the lesson's title, shown on slides and posters")                                        \
    O("lesson", "goal", TEXT, TEXT, 0, 0, "", "", "",                                           \
      "what the student should see; indent further lines to continue")                          \
    O("lesson", "questions", TEXT, TEXT, 0, 0, "", "", "",                                      \
      "questions for the student; indent further lines to continue")                            \
    O("lesson", "notes", TEXT, TEXT, 0, 0, "", "", "",                                          \
      "notes for the teacher; indent further lines to continue")                                \
    O("lesson", "try", TEXT, TEXT, 0, 0, "", "", "",                                            \
      "suggested edits, each as a student would make it in this file and kick check checks "    \
      "it: RUN.SECTION.KEY = VALUE (the run called RUN) or SECTION.KEY = VALUE (every run), "   \
      "several made together separated by `,` (a line ending with `,` goes on); suggestions "   \
      "separated by `|` or on lines of their own. The page lists them, and each runs as "      \
      "kick run LESSON --set RUN.SECTION.KEY=VALUE")                                           \
    P("model", "hip_mass", NUMBER, model.hip_mass, GT, 0, 0, "", "0.1", "kg",                   \
      "M, the point mass at the hip")                                                           \
    P("model", "foot_mass", NUMBER, model.foot_mass, GT, 0, 0, "", "1.0", "kg",                 \
      "m, the point mass of each foot")                                                         \
    P("model", "leg_length", NUMBER, model.leg_length, IN, 0.001, 1000, "", "1.0", "m",         \
      "l0, the length of both legs when not actuated")                                          \
    P("model", "gravity", NUMBER, model.gravity, IN, 0.001, 1000, "", "9.8", "m/s^2",           \
      "g, the acceleration of gravity")                                                         \
    P("model", "slope", NUMBER, model.slope, ABS_LT, 0, 0.5, "", "0", "rad",                    \
      "gamma, the floor's tilt, downhill in the walking direction")                             \
    P("model", "equations", CHOICE, model.equations, CHOICE, 0, 0, "derived | paper",           \
      "derived", "",                                                                            \
      "derived: our derivation from the Lagrangian; paper: Eqs. (2)-(5) as printed")            \
    P("impact", "restitution", NUMBER, impact.restitution, IN, 0, 1, "", "0.5", "",             \
      "eta: the striking foot's normal velocity after the strike is -eta times before")         \
    P("events", "scuffing", CHOICE, events.scuffing, CHOICE, 0, 0, "ignore | fall", "ignore",   \
      "",                                                                                       \
      "ignore: the swing foot may scuff, passing below the floor at mid-stance by at most "  \
      "5 % of l0 (5 cm of a 1 m leg); deeper, it went through the floor and the run ends as a " \
      "fall; fall: any touch of the floor but a heel strike ends the run")                     \
    P("events", "min_step", NUMBER, events.min_step, IN, 0, 1, "", "0.01", "rad",               \
      "a heel strike counts only once the stance angle phi1 <= -min_step")                      \
    P("events", "max_step_time", NUMBER, events.max_step_time, GT_LE, 0, 1000, "", "3", "s",    \
      "no heel strike within this long counts as a fall")                                       \
    P("events", "backward", CHOICE, events.backward, CHOICE, 0, 0, "fall | allow", "fall", "",  \
      "fall: the stance leg rotating back past its starting angle ends the run; allow: it "     \
      "may rock back and walk on")                                                              \
    P("actuation", "profile", CHOICE, actuation.profile, CHOICE, 0, 0, "none | sine | pulse",   \
      "none", "",                                                                               \
      "none: constant legs; sine: l0 + A sin(omega t + phase) on both legs; "                   \
      "pulse: a sin^2 bump after each heel strike")                                             \
    P("actuation", "amplitude", NUMBER, actuation.amplitude, ANY, 0, 0, "", "0.1", "m",         \
      "A, how far the legs lengthen; |A| must be less than model.leg_length")                   \
    P("actuation", "omega", NUMBER, actuation.omega, IN, 0, 1e4, "", "10", "rad/s",             \
      "sine: angular frequency")                                                                \
    P("actuation", "phase", NUMBER, actuation.phase, ANY, 0, 0, "", "0", "rad",                 \
      "sine: phase at t = 0")                                                                   \
    P("actuation", "delay", NUMBER, actuation.delay, GE, 0, 0, "", "0", "s",                    \
      "pulse: time from the heel strike to the start of the bump")                              \
    P("actuation", "width", NUMBER, actuation.width, GE, 1e-6, 0, "", "0.2", "s",               \
      "pulse: how long the bump lasts")                                                         \
    P("actuation", "legs", CHOICE, actuation.legs, CHOICE, 0, 0, "both | stance | swing",       \
      "both", "",                                                                               \
      "pulse: the legs that get the bump, by their role just after the strike")                 \
    P("pushoff", "impulse", NUMBER, pushoff.impulse, GE, 0, 0, "", "0", "N s",                  \
      "P, the push along the trailing leg at each heel strike (Kuo 2002)")                      \
    P("pushoff", "timing", CHOICE, pushoff.timing, CHOICE, 0, 0, "before | after", "before",    \
      "", "before: just before the strike, the leading foot still in the air; after: just "     \
      "after it, the new stance foot pinned")                                                   \
    P("hip", "stiffness", NUMBER, hip.stiffness, GE, 0, 0, "", "0", "N m/rad",                  \
      "k, a spring between the legs: torque -k (theta - rest_angle), theta = phi1 + phi2")      \
    P("hip", "rest_angle", NUMBER, hip.rest_angle, ABS_LT, 0, 3.1416, "", "0", "rad",          \
      "theta0, the angle between the legs at which the spring is slack")                        \
    P("hip", "torque", NUMBER, hip.torque, ANY, 0, 0, "", "0", "N m",                           \
      "peak of a sin^2 torque pulse after each strike; > 0 swings the swing leg forward")       \
    P("hip", "delay", NUMBER, hip.delay, GE, 0, 0, "", "0", "s",                                \
      "time from the heel strike to the start of the torque pulse")                             \
    P("hip", "width", NUMBER, hip.width, GE, 1e-6, 0, "", "0.2", "s",                           \
      "how long the torque pulse lasts (the next strike cuts it short)")                        \
    P("feedback", "setting", CHOICE, feedback.setting, CHOICE, 0, 0,                            \
      "none | pushoff.impulse | actuation.amplitude | hip.torque", "none", "",                  \
      "the setting that feedback changes after each strike (none: no feedback)")                \
    P("feedback", "gain_alpha", NUMBER, feedback.gain_alpha, ANY, 0, 0, "", "0", "per rad",     \
      "change of the setting per rad of the post-strike stance angle off target")               \
    P("feedback", "gain_dphi1", NUMBER, feedback.gain_dphi1, ANY, 0, 0, "", "0", "per rad/s",   \
      "change of the setting per rad/s of the post-strike stance rate off target")              \
    P("feedback", "gain_dphi2", NUMBER, feedback.gain_dphi2, ANY, 0, 0, "", "0", "per rad/s",   \
      "change of the setting per rad/s of the post-strike swing rate off target")               \
    P("feedback", "target", TARGET, feedback.target, TARGET, 0, 0, "", "fixpoint", "",          \
      "fixpoint: the open-loop periodic gait's post-strike state; or three numbers "            \
      "alpha dphi1 dphi2")                                                                      \
    P("feedback", "min", NUMBER, feedback.min, ANY, 0, 0, "", "0", "",                          \
      "the setting is kept >= min (in the setting's unit)")                                     \
    P("feedback", "max", NUMBER, feedback.max, ANY, 0, 0, "", "1000", "",                       \
      "the setting is kept <= max (in the setting's unit)")                                     \
    P("solver", "rtol", NUMBER, solver.rtol, IN, 1e-14, 1e-2, "", "1e-9", "",                   \
      "the integrator's relative tolerance")                                                    \
    P("solver", "atol", NUMBER, solver.atol, IN, 1e-16, 1e-2, "", "1e-9", "",                   \
      "the integrator's absolute tolerance on angles (rad) and rates (rad/s)")                  \
    P("solver", "max_time", NUMBER, solver.max_time, GT_LE, 0, 1e5, "", "600", "s",             \
      "hard cap on a run's simulated time")                                                     \
    P("solver", "max_steps", INTEGER, solver.max_steps, IN, 10, 100000000, "", "500000", "",    \
      "CVODE steps allowed between two outputs before it gives up (its mxstep)")                \
    P("solver", "method", CHOICE, solver.method, CHOICE, 0, 0, "adams | dopri", "dopri", "",    \
      "dopri: ARKODE's explicit Dormand-Prince 5(4), the faster at rtol >= 1e-9; adams: "       \
      "CVODE's variable-order Adams-Moulton, the faster at rtol <= 1e-10 (docs/performance.md)") \
    P("render", "width", INTEGER, render.width, IN, 16, 8192, "", "1920", "px",                 \
      "width of every picture")                                                                 \
    P("render", "height", INTEGER, render.height, IN, 16, 8192, "", "1080", "px",               \
      "height of every picture")                                                                \
    P("render", "fps", NUMBER, render.fps, IN, 1, 240, "", "30", "frames/s",                    \
      "frames per second of playback")                                                          \
    P("render", "slowdown", NUMBER, render.slowdown, IN, 0.01, 100, "", "1", "",                \
      "playback is this many times slower than the walker's time")                              \
    P("render", "pictures", LIST, render.pictures, LIST_ALL, 0, 0,                              \
      "walker | phase | angles | slide | poster | mp4 | webm | gif | energy", PICTURES_DEFAULT, \
      "",                                                                                       \
      "the pictures each run writes, separated by spaces: PNG frames in walker/ phase/ "        \
      "angles/ slide/, poster.png, energy.png, and the slide as slide.mp4 (H.264), slide.webm " \
      "(VP9) and slide.gif; all: every PNG picture; mp4, webm and gif need kick built with "    \
      "video; none: no picture, and the run is left off the lesson's side-by-side slide. The "  \
      "side-by-side draws the slide and videos of [render] pictures, whatever a run's own say") \
    P("render", "compression", INTEGER, render.compression, IN, 0, 9, "", "3", "",              \
      "PNG compression: 0 none; 1-3 fast (ISA-L's igzip in a build with it); 4-9 zlib's "       \
      "levels, smaller and slower")                                                             \
    P("render", "gif_width", INTEGER, render.gif_width, IN, 0, 8192, "", "0", "px",             \
      "width of slide.gif, at most render.width; 0: half of render.width")                      \
    P("render", "gif_fps", NUMBER, render.gif_fps, IN, 1, 50, "", "15", "frames/s",             \
      "frames per second of slide.gif; at most render.fps (a higher value is render.fps)")      \
    P("render", "view", CHOICE, render.view, CHOICE, 0, 0, "follow | fixed", "follow", "",      \
      "follow: the camera follows the walker smoothly; fixed: it stands still, the whole "      \
      "path in view")                                                                           \
    P("render", "axes", CHOICE, render.axes, CHOICE, 0, 0, "own | time | shared", "time", "",   \
      "side-by-side slides: own: each run's plots fit its own ranges; time: their own ranges "  \
      "but one time axis (a run that shows only its last steps keeps its window); shared: one " \
      "range for all runs")                                                                     \
    P("render", "units", CHOICE, render.units, CHOICE, 0, 0, "auto | SI | scaled", "auto", "",  \
      "the numbers on the slides, posters, energy pictures, fixpoint.png and the lesson page "  \
      "in SI or in scaled units (time in sqrt(l/g), lengths in l, rates in sqrt(g/l), speeds "  \
      "in sqrt(g l), energy in M g l, impulses in M sqrt(g l): each number divided by its "     \
      "unit, in the sentence that says why a run ended too); auto: scaled when model.gravity "  \
      "= model.leg_length = 1; sweep.png too (the sweep's run's units). The CSV files, "       \
      "summary.txt and what kick prints stay in SI")                                                                             \
    P("run", "phi1", NUMBER, run.phi1, IN, -1.5, 1.5, "", "0.2", "rad",                         \
      "initial stance-leg angle (the paper's phi1)")                                            \
    P("run", "dphi1", NUMBER, run.dphi1, IN, -1000, 1000, "", "-2.165", "rad/s",                \
      "initial stance-leg rate")                                                                \
    P("run", "phi2", NUMBER, run.phi2, IN, -3.1416, 3.1416, "", "0.2", "rad",                   \
      "initial swing-leg angle (the paper's phi2)")                                             \
    P("run", "dphi2", NUMBER, run.dphi2, IN, -1000, 1000, "", "0", "rad/s",                     \
      "initial swing-leg rate")                                                                 \
    P("run", "steps", INTEGER, run.steps, IN, 1, 1000000, "", "10", "",                         \
      "heel strikes to simulate")                                                               \
    P("run", "duration", NUMBER, run.duration, GT_LE, 0, 100000, "", "10", "s",                 \
      "simulated time at most")                                                                 \
    P("run", "start", CHOICE, run.start, CHOICE, 0, 0, "initial | fixpoint", "initial", "",     \
      "initial: start from phi1, dphi1, phi2, dphi2; fixpoint: on the periodic gait searched "  \
      "from them (none found: from them, and summary.txt's start line says why)")              \
    O("sweep", "x", AXIS, AXIS, 0, 0, "", "", "",                                               \
      "first axis: SECTION.KEY FROM TO COUNT, or SECTION.KEY VALUE VALUE ... for a choice")     \
    O("sweep", "y", AXIS, AXIS, 0, 0, "", "", "",                                               \
      "second axis, optional, written like x")                                                  \
    O("sweep", "run", TEXT, TEXT, 0, 0, "", "", "",                                             \
      "the run whose settings every cell starts from (empty: the first run)")                   \
    O("sweep", "start", CHOICE, CHOICE, 0, 0, "initial | fixpoint | continue", "initial", "",   \
      "initial: every cell starts from the run's state; fixpoint: on its periodic gait, "       \
      "searched from the run's state, its row's neighbours' gaits and scaled starts "          \
      "(sweep.csv's gait_search says which); "                                                 \
      "continue: from the last post-strike state of the cell before it along x (the first "     \
      "from the run's state), following a branch")                                              \
    O("sweep", "measure", LIST, LIST, 0, 0,                                                     \
      "steps | outcome | lambda_max | speed | step_length | energy_per_step | "                 \
      "cost_of_transport | alpha | settled | foot_clearance_min | lambda_2 | rock_back_share | " \
      "rock_back_distance",                                                                     \
      "steps", "", "what each cell records, separated by spaces; the first is drawn")          \
    O("sweep", "target", TEXT, TEXT, 0, 0, "MEASURE LO HI", "", "",                             \
      "sweep.png: a band of values to aim for, LO to HI, shaded on the panel of MEASURE (one "  \
      "of sweep.measure), e.g. alpha 0.19 0.21")                                                \
    O("sweep", "against", TEXT, TEXT, 0, 0, "MEASURE", "", "",                                  \
      "sweep.png: the other measures drawn against MEASURE (one of sweep.measure) instead of "  \
      "against x, one line for each value of y (e.g. cost_of_transport against speed for "     \
      "each pushoff.timing)")

enum bound { B_NONE, B_OPEN, B_CLOSED };

struct key_desc {
    const char *section, *key;
    enum kick_key_type type;
    int in_params;    /* 1: a field of struct kick_params at offset */
    size_t offset;
    enum bound lo_kind, hi_kind;
    double lo, hi;
    const char *choices; /* "a | b | c" for choice and list keys */
    int all_none;     /* a list that also takes `all` or `none` */
    const char *deflt;
};

/* Bounds of each range kind, as designated initializers. */
#define BOUNDS_ANY(L, H) .lo_kind = B_NONE, .hi_kind = B_NONE
#define BOUNDS_GT(L, H) .lo_kind = B_OPEN, .lo = (L), .hi_kind = B_NONE
#define BOUNDS_GE(L, H) .lo_kind = B_CLOSED, .lo = (L), .hi_kind = B_NONE
#define BOUNDS_GT_LE(L, H) .lo_kind = B_OPEN, .lo = (L), .hi_kind = B_CLOSED, .hi = (H)
#define BOUNDS_IN(L, H) .lo_kind = B_CLOSED, .lo = (L), .hi_kind = B_CLOSED, .hi = (H)
#define BOUNDS_ABS_LT(L, H) .lo_kind = B_OPEN, .lo = -(H), .hi_kind = B_OPEN, .hi = (H)
#define BOUNDS_CHOICE(L, H) .lo_kind = B_NONE, .hi_kind = B_NONE
#define BOUNDS_LIST_ALL(L, H) .lo_kind = B_NONE, .hi_kind = B_NONE, .all_none = 1
#define BOUNDS_LIST(L, H) .lo_kind = B_NONE, .hi_kind = B_NONE
#define BOUNDS_TEXT(L, H) .lo_kind = B_NONE, .hi_kind = B_NONE
#define BOUNDS_AXIS(L, H) .lo_kind = B_NONE, .hi_kind = B_NONE
#define BOUNDS_TARGET(L, H) .lo_kind = B_NONE, .hi_kind = B_NONE

/* The same ranges as text for the documentation. */
#define RANGE_ANY(K, L, H, C) "any finite number"
#define RANGE_GT(K, L, H, C) "> " #L
#define RANGE_GE(K, L, H, C) ">= " #L
#define RANGE_GT_LE(K, L, H, C) "> " #L ", <= " #H
#define RANGE_IN(K, L, H, C) #L ".." #H
#define RANGE_ABS_LT(K, L, H, C) "|" K "| < " #H
#define RANGE_CHOICE(K, L, H, C) C
#define RANGE_LIST_ALL(K, L, H, C) "any of " C " (separated by spaces), or all, or none"
#define RANGE_LIST(K, L, H, C) "any of " C " (separated by spaces)"
#define RANGE_TEXT(K, L, H, C) "text"
#define RANGE_AXIS(K, L, H, C) "SECTION.KEY FROM TO COUNT | SECTION.KEY VALUE..."
#define RANGE_TARGET(K, L, H, C) "fixpoint | ALPHA DPHI1 DPHI2"

#define DESC_P(S, K, T, F, R, L, H, C, D, U, DOC) \
    { .section = S, .key = K, .type = KICK_KEY_##T, .in_params = 1, \
      .offset = offsetof(struct kick_params, F), .choices = C, .deflt = D, BOUNDS_##R(L, H) },
#define DESC_O(S, K, T, R, L, H, C, D, U, DOC) \
    { .section = S, .key = K, .type = KICK_KEY_##T, .in_params = 0, .offset = 0, \
      .choices = C, .deflt = D, BOUNDS_##R(L, H) },
#define DOC_P(S, K, T, F, R, L, H, C, D, U, DOC) \
    { .section = S, .key = K, .unit = U, .range = RANGE_##R(K, L, H, C), .deflt = D, .doc = DOC },
#define DOC_O(S, K, T, R, L, H, C, D, U, DOC) \
    { .section = S, .key = K, .unit = U, .range = RANGE_##R(K, L, H, C), .deflt = D, .doc = DOC },

static const struct key_desc key_table[] = { KICK_KEY_TABLE(DESC_P, DESC_O) };
static const struct kick_key_doc doc_table[] = { KICK_KEY_TABLE(DOC_P, DOC_O) };

#define N_KEYS (sizeof key_table / sizeof key_table[0])
static_assert(sizeof key_table / sizeof key_table[0] == sizeof doc_table / sizeof doc_table[0],
              "one documentation line per key");

/* Choices are stored into enum fields as int. */
static_assert(sizeof(enum kick_equations) == sizeof(int), "enum as int");
static_assert(sizeof(enum kick_scuffing) == sizeof(int), "enum as int");
static_assert(sizeof(enum kick_profile) == sizeof(int), "enum as int");
static_assert(sizeof(enum kick_legs) == sizeof(int), "enum as int");
static_assert(sizeof(enum kick_start_kind) == sizeof(int), "enum as int");
static_assert(sizeof(enum kick_pushoff_timing) == sizeof(int), "enum as int");
static_assert(sizeof(enum kick_events_backward) == sizeof(int), "enum as int");
static_assert(sizeof(enum kick_feedback_setting) == sizeof(int), "enum as int");
static_assert(sizeof(enum kick_method) == sizeof(int), "enum as int");

#define MAX_WORDS 16 /* choices of one key, sections of the table */
#define WORD_LEN 32

const struct kick_key_doc *kick_key_docs(size_t *count)
{
    if (count)
        *count = N_KEYS;
    return doc_table;
}

/* ---- a small bounded string builder for messages ---- */

struct msg {
    char *buf;
    size_t cap, len;
};

static void msg_init(struct msg *m, char *buf, size_t cap)
{
    m->buf = buf;
    m->cap = buf ? cap : 0;
    m->len = 0;
    if (m->cap)
        buf[0] = '\0';
}

__attribute__((format(printf, 2, 3))) static void msg_add(struct msg *m, const char *fmt, ...)
{
    if (!m->cap || m->len + 1 >= m->cap)
        return;
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(m->buf + m->len, m->cap - m->len, fmt, ap);
    va_end(ap);
    if (n > 0)
        m->len = m->len + (size_t)n < m->cap ? m->len + (size_t)n : m->cap - 1;
}

/* ---- the table ---- */

static const struct key_desc *find_key(const char *section, const char *key)
{
    for (size_t i = 0; i < N_KEYS; i++)
        if (!strcmp(key_table[i].section, section) && !strcmp(key_table[i].key, key))
            return &key_table[i];
    return NULL;
}

/* The sections of the table in order, each once; params_only leaves out
 * [lesson] and [sweep]. Returns how many. */
static size_t table_sections(const char **out, int params_only)
{
    size_t n = 0;
    for (size_t i = 0; i < N_KEYS; i++) {
        if (params_only && !key_table[i].in_params)
            continue;
        size_t j = 0;
        while (j < n && strcmp(out[j], key_table[i].section))
            j++;
        if (j == n && n < MAX_WORDS)
            out[n++] = key_table[i].section;
    }
    return n;
}

static int section_known(const char *section)
{
    for (size_t i = 0; i < N_KEYS; i++)
        if (!strcmp(key_table[i].section, section))
            return 1;
    return 0;
}

/* Splits "a | b | c" into words; returns how many. */
static size_t split_choices(const char *choices, char words[][WORD_LEN], const char **ptrs)
{
    size_t n = 0;
    const char *s = choices;
    while (*s && n < MAX_WORDS) {
        while (*s == ' ' || *s == '|')
            s++;
        size_t len = strcspn(s, " |");
        if (!len)
            break;
        if (len >= WORD_LEN)
            len = WORD_LEN - 1;
        memcpy(words[n], s, len);
        words[n][len] = '\0';
        ptrs[n] = words[n];
        n++;
        s += strcspn(s, " |");
    }
    return n;
}

/* "a, b, c" into m. */
static void add_word_list(struct msg *m, const char *const *words, size_t n, const char *sep)
{
    for (size_t i = 0; i < n; i++)
        msg_add(m, "%s%s", i ? sep : "", words[i]);
}

static void unknown_key_message(struct msg *m, const char *section, const char *key)
{
    const char *names[N_KEYS];
    size_t n = 0;
    for (size_t i = 0; i < N_KEYS; i++)
        if (!strcmp(key_table[i].section, section))
            names[n++] = key_table[i].key;
    int is_run = !strcmp(section, "run");
    msg_add(m, "unknown key `%s` in [%s]; ", key, is_run ? "run NAME" : section);
    const char *close = kick_closest_word(key, names, n);
    /* A key of another section is a common slip: say where it belongs. */
    const char *elsewhere = NULL;
    for (size_t i = 0; i < N_KEYS && !close; i++)
        if (!strcmp(key_table[i].key, key))
            elsewhere = key_table[i].section;
    if (close)
        msg_add(m, "did you mean `%s`? ", close);
    else if (elsewhere && !strcmp(elsewhere, "run"))
        msg_add(m, "`%s` belongs in a [run NAME] section. ", key);
    else if (elsewhere && is_run)
        msg_add(m, "to change it for this run write `%s.%s = ...`. ", elsewhere, key);
    else if (elsewhere)
        msg_add(m, "`%s` belongs in [%s]. ", key, elsewhere);
    msg_add(m, "Allowed: ");
    add_word_list(m, names, n, ", ");
    if (is_run)
        msg_add(m, ", or `SECTION.KEY = value` to change a setting for this run only "
                   "(e.g. `actuation.amplitude = 0.1`)");
}

static void unknown_section_message(struct msg *m, const char *section, const char *key,
                                    int params_only)
{
    const char *names[MAX_WORDS];
    size_t n = table_sections(names, params_only);
    msg_add(m, "unknown section `%s` in `%s.%s`; ", section, section, key);
    const char *close = kick_closest_word(section, names, n);
    if (close)
        msg_add(m, "did you mean `%s`? ", close);
    msg_add(m, "Allowed: ");
    add_word_list(m, names, n, ", ");
}

int kick_key_lookup(const char *section, const char *key, char *err, size_t errlen)
{
    struct msg m;
    msg_init(&m, err, errlen);
    const struct key_desc *d = find_key(section, key);
    if (d)
        return (int)d->type;
    if (section_known(section))
        unknown_key_message(&m, section, key);
    else
        unknown_section_message(&m, section, key, 1);
    return -1;
}

/* ---- values ---- */

/* " text " -> start and length without the spaces around it. */
static const char *trim(const char *s, size_t *len)
{
    while (isspace((unsigned char)*s))
        s++;
    size_t n = strlen(s);
    while (n && isspace((unsigned char)s[n - 1]))
        n--;
    *len = n;
    return s;
}

static int blank_from(const char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    return *s == '\0';
}


static const char *unit_of(const struct key_desc *d)
{
    return doc_table[d - key_table].unit;
}

/* "kg" -> " kg", "" -> "" */
static const char *space_unit(const struct key_desc *d, char *buf, size_t n)
{
    const char *u = unit_of(d);
    snprintf(buf, n, "%s%s", *u ? " " : "", u);
    return buf;
}

/* The range as a sentence, e.g. "> 0 kg" or "between 16 and 8192 px". */
static void add_range(struct msg *m, const struct key_desc *d)
{
    char u[32];
    space_unit(d, u, sizeof u);
    if (d->lo_kind == B_CLOSED && d->hi_kind == B_CLOSED) {
        msg_add(m, "between %.15g and %.15g%s", d->lo, d->hi, u);
        return;
    }
    if (d->lo_kind != B_NONE)
        msg_add(m, "%s %.15g%s", d->lo_kind == B_OPEN ? ">" : ">=", d->lo, u);
    if (d->lo_kind != B_NONE && d->hi_kind != B_NONE)
        msg_add(m, " and ");
    if (d->hi_kind != B_NONE)
        msg_add(m, "%s %.15g%s", d->hi_kind == B_OPEN ? "<" : "<=", d->hi, u);
    if (d->lo_kind == B_NONE && d->hi_kind == B_NONE)
        msg_add(m, "a finite number%s", u);
}

static int in_range(const struct key_desc *d, double x)
{
    if (d->lo_kind == B_OPEN && !(x > d->lo))
        return 0;
    if (d->lo_kind == B_CLOSED && !(x >= d->lo))
        return 0;
    if (d->hi_kind == B_OPEN && !(x < d->hi))
        return 0;
    if (d->hi_kind == B_CLOSED && !(x <= d->hi))
        return 0;
    return 1;
}

/* "write a number > 0 kg, for example `hip_mass = 0.1`" */
static void add_how_to_write(struct msg *m, const struct key_desc *d)
{
    int whole = d->type == KICK_KEY_INTEGER;
    msg_add(m, "write a %s", whole ? "whole number" : "number");
    if (d->lo_kind != B_NONE || d->hi_kind != B_NONE) {
        msg_add(m, " ");
        add_range(m, d);
    } else if (*unit_of(d)) {
        msg_add(m, " in %s", unit_of(d));
    }
    msg_add(m, ", for example `%s = %s`", d->key, d->deflt);
}

/* Reads a real number that is the whole of v[0..n). */
static int parse_number(const struct key_desc *d, const char *v, size_t n, double *out,
                        struct msg *m)
{
    if (n == 0) {
        msg_add(m, "%s.%s has no value: ", d->section, d->key);
        add_how_to_write(m, d);
        return -1;
    }
    char *end;
    double x = strtod(v, &end);
    if (end == v || !blank_from(end)) {
        msg_add(m, "%s.%s = `%.*s` is not a number: ", d->section, d->key, (int)n, v);
        add_how_to_write(m, d);
        return -1;
    }
    if (!isfinite(x)) {
        msg_add(m, "%s.%s = %.*s is not a finite number: ", d->section, d->key, (int)n, v);
        add_how_to_write(m, d);
        return -1;
    }
    if (d->type == KICK_KEY_INTEGER && x != floor(x)) {
        msg_add(m, "%s.%s = %.*s is not a whole number: ", d->section, d->key, (int)n, v);
        add_how_to_write(m, d);
        return -1;
    }
    if (!in_range(d, x)) {
        char u[32];
        msg_add(m, "%s.%s = %.*s%s is out of range: it must be ", d->section, d->key, (int)n, v,
                space_unit(d, u, sizeof u));
        add_range(m, d);
        return -1;
    }
    *out = x;
    return 0;
}

/* Three finite numbers separated by spaces: alpha dphi1 dphi2. */
static int parse_target(const struct key_desc *d, const char *v, size_t n, double out[3],
                        struct msg *m)
{
    char buf[256];
    if (n >= sizeof buf)
        n = sizeof buf - 1;
    memcpy(buf, v, n);
    buf[n] = '\0';
    const char *s = buf;
    for (int i = 0; i < 3; i++) {
        char *end;
        out[i] = strtod(s, &end);
        if (end == s || !isfinite(out[i]) || (*end && !isspace((unsigned char)*end)))
            goto bad;
        s = end;
    }
    if (blank_from(s))
        return 0;
bad:
    msg_add(m, "%s.%s = `%s` is neither `fixpoint` nor three numbers: write `%s = fixpoint` "
               "(the open-loop gait) or `%s = ALPHA DPHI1 DPHI2`, for example "
               "`%s = 0.2 -1.1 -0.3`",
            d->section, d->key, buf, d->key, d->key, d->key);
    return -1;
}

/* Index of v[0..n) among d's choices, or -1. */
static int choice_index(const struct key_desc *d, const char *v, size_t n)
{
    char words[MAX_WORDS][WORD_LEN];
    const char *ptrs[MAX_WORDS];
    size_t k = split_choices(d->choices, words, ptrs);
    for (size_t i = 0; i < k; i++)
        if (strlen(ptrs[i]) == n && !strncmp(ptrs[i], v, n))
            return (int)i;
    return -1;
}

/* "write one of a, b (did you mean `a`?)" */
static void add_choices_hint(struct msg *m, const struct key_desc *d, const char *v, size_t n)
{
    char words[MAX_WORDS][WORD_LEN];
    const char *ptrs[MAX_WORDS];
    size_t k = split_choices(d->choices, words, ptrs);
    if (d->type == KICK_KEY_LIST) {
        msg_add(m, "write any of ");
        add_word_list(m, ptrs, k, ", ");
        msg_add(m, " separated by spaces%s", d->all_none ? ", or all, or none" : "");
    } else {
        msg_add(m, "write one of ");
        add_word_list(m, ptrs, k, ", ");
    }
    char word[WORD_LEN * 2];
    if (n > 0 && n < sizeof word) {
        memcpy(word, v, n);
        word[n] = '\0';
        const char *close = kick_closest_word(word, ptrs, k);
        if (close)
            msg_add(m, " (did you mean `%s`?)", close);
    }
}

int kick_key_choice(const char *section, const char *key, const char *word, char *err,
                    size_t errlen)
{
    struct msg m;
    msg_init(&m, err, errlen);
    const struct key_desc *d = find_key(section, key);
    if (!d) {
        kick_key_lookup(section, key, err, errlen);
        return -1;
    }
    if (d->type != KICK_KEY_CHOICE && d->type != KICK_KEY_LIST) {
        msg_add(&m, "%s.%s is not a choice", section, key);
        return -1;
    }
    size_t n = strlen(word);
    int i = choice_index(d, word, n);
    if (i < 0) {
        msg_add(&m, "%s.%s: `%s` is not allowed: ", section, key, word);
        add_choices_hint(&m, d, word, n);
    }
    return i;
}

/* A list of words from d's choices, as bits; `all` and `none` alone. */
static int parse_list(const struct key_desc *d, const char *v, size_t n, unsigned *out,
                      struct msg *m)
{
    if (n == 0) {
        msg_add(m, "%s.%s has no value: ", d->section, d->key);
        add_choices_hint(m, d, v, 0);
        return -1;
    }
    unsigned bits = 0;
    int special = 0, words = 0;
    const char *s = v, *stop = v + n;
    while (s < stop) {
        while (s < stop && isspace((unsigned char)*s))
            s++;
        const char *w = s;
        while (s < stop && !isspace((unsigned char)*s))
            s++;
        size_t len = (size_t)(s - w);
        if (!len)
            break;
        words++;
        int is_special = d->all_none && ((len == 3 && !strncmp(w, "all", 3)) ||
                                         (len == 4 && !strncmp(w, "none", 4)));
        if (is_special || special) {
            if (words > 1) {
                msg_add(m, "%s.%s: `all` and `none` stand alone: write `%s = all`, "
                           "`%s = none` or a list of pictures",
                        d->section, d->key, d->key, d->key);
                return -1;
            }
            special = 1;
            bits = len == 3 ? KICK_PIC_PNGS : 0;
            continue;
        }
        int i = choice_index(d, w, len);
        if (i < 0) {
            msg_add(m, "%s.%s: `%.*s` is not allowed: ", d->section, d->key, (int)len, w);
            add_choices_hint(m, d, w, len);
            return -1;
        }
        if (bits & (1u << i)) {
            msg_add(m, "%s.%s: `%.*s` is listed twice: name each once", d->section, d->key,
                    (int)len, w);
            return -1;
        }
        bits |= 1u << i;
    }
    *out = bits;
    return 0;
}

static_assert(KICK_PIC_WALKER == 1u << 0 && KICK_PIC_PHASE == 1u << 1 &&
                  KICK_PIC_ANGLES == 1u << 2 && KICK_PIC_SLIDE == 1u << 3 &&
                  KICK_PIC_POSTER == 1u << 4 && KICK_PIC_PNGS == 0x11fu &&
                  KICK_PIC_MP4 == 1u << 5 && KICK_PIC_WEBM == 1u << 6 &&
                  KICK_PIC_GIF == 1u << 7 && KICK_PIC_VIDEOS == 0xe0u && KICK_PIC_ENERGY == 1u << 8,
              "render.pictures lists the pictures in the order of their bits");

/* A video asked of a build that cannot make one is an error of the lesson
 * (it names the fix), not a picture silently left out. */
static int check_video_build(const struct key_desc *d, unsigned bits, struct msg *m)
{
    if (KICK_HAVE_VIDEO || d->offset != offsetof(struct kick_params, render.pictures) ||
        !(bits & KICK_PIC_VIDEOS))
        return 0;
    const char *name = bits & KICK_PIC_MP4 ? "mp4" : bits & KICK_PIC_WEBM ? "webm" : "gif";
    msg_add(m, "%s.%s: `%s` needs kick built with video (FFmpeg's libavcodec, libavformat, "
               "libswscale): install libavcodec-dev libavformat-dev libswscale-dev and run "
               "`meson setup build -Dvideo=enabled --reconfigure`, or leave %s out",
            d->section, d->key, name, name);
    return -1;
}

int kick_params_set(struct kick_params *p, const char *section, const char *key,
                    const char *value, char *err, size_t errlen)
{
    struct msg m;
    msg_init(&m, err, errlen);
    const struct key_desc *d = find_key(section, key);
    if (!d) {
        if (section_known(section))
            unknown_key_message(&m, section, key);
        else
            unknown_section_message(&m, section, key, 1);
        return -1;
    }
    if (!d->in_params) {
        const char *names[MAX_WORDS];
        size_t k = table_sections(names, 1);
        msg_add(&m, "%s.%s is not a setting of a run: a run or a sweep can change keys of ",
                section, key);
        add_word_list(&m, names, k, ", ");
        return -1;
    }
    size_t n;
    const char *v = trim(value ? value : "", &n);
    char *field = (char *)p + d->offset;
    switch (d->type) {
    case KICK_KEY_NUMBER: {
        double x;
        if (parse_number(d, v, n, &x, &m))
            return -1;
        memcpy(field, &x, sizeof x);
        return 0;
    }
    case KICK_KEY_INTEGER: {
        double x;
        if (parse_number(d, v, n, &x, &m))
            return -1;
        int i = (int)x; /* in range: every integer key has bounds within int */
        memcpy(field, &i, sizeof i);
        return 0;
    }
    case KICK_KEY_CHOICE: {
        int i = choice_index(d, v, n);
        if (i < 0) {
            if (n == 0)
                msg_add(&m, "%s.%s has no value: ", section, key);
            else
                msg_add(&m, "%s.%s = `%.*s` is not allowed: ", section, key, (int)n, v);
            add_choices_hint(&m, d, v, n);
            return -1;
        }
        memcpy(field, &i, sizeof i);
        return 0;
    }
    case KICK_KEY_LIST: {
        unsigned bits;
        if (parse_list(d, v, n, &bits, &m) || check_video_build(d, bits, &m))
            return -1;
        memcpy(field, &bits, sizeof bits);
        return 0;
    }
    case KICK_KEY_TARGET: {
        struct kick_feedback_target tg = {.fixpoint = 0};
        if (n == 8 && !strncmp(v, "fixpoint", 8)) {
            tg.fixpoint = 1;
        } else if (parse_target(d, v, n, tg.value, &m)) {
            return -1;
        } else {
            tg.resolved = 1;
        }
        memcpy(field, &tg, sizeof tg);
        return 0;
    }
    case KICK_KEY_TEXT:
    case KICK_KEY_AXIS:
        break;
    }
    msg_add(&m, "%s.%s cannot be set here", section, key);
    return -1;
}

void kick_params_default(struct kick_params *p)
{
    memset(p, 0, sizeof *p);
    for (size_t i = 0; i < N_KEYS; i++) {
        if (!key_table[i].in_params)
            continue;
        int rc = kick_params_set(p, key_table[i].section, key_table[i].key, key_table[i].deflt,
                                 NULL, 0);
        assert(rc == 0 && "every default in the key table is valid");
        (void)rc;
    }
}

/* ---- reading a setting back as text (summary.txt) ---- */

/* X with the fewest significant digits (up to 17) that read back exactly,
 * and at least its integer digits, so that 600 is not written 6e+02. */
static void format_exact(double x, char *buf, size_t n)
{
    const int whole = fabs(x) >= 1 && fabs(x) < 1e15 ? (int)floor(log10(fabs(x))) + 1 : 1;
    for (int digits = whole; digits <= 17; digits++) {
        snprintf(buf, n, "%.*g", digits, x);
        if (strtod(buf, NULL) == x)
            return;
    }
}

static void fnv_text(uint64_t *h, const char *s)
{
    for (; *s; s++) {
        *h ^= (unsigned char)*s;
        *h *= 1099511628211ull;
    }
    *h ^= 0xff; /* separator */
    *h *= 1099511628211ull;
}

void kick_params_gait_hash(const struct kick_params *p, char hex[KICK_GAIT_HASH_LEN])
{
    uint64_t h = 14695981039346656037ull;
    for (size_t i = 0; i < N_KEYS; i++) {
        const struct kick_key_doc *k = &doc_table[i];
        char v[256];
        if (!strcmp(k->section, "render")
            || (!strcmp(k->section, "run") && (!strcmp(k->key, "steps") || !strcmp(k->key, "duration")))
            || kick_params_format(p, i, v, sizeof v) != 0)
            continue;
        fnv_text(&h, k->section);
        fnv_text(&h, k->key);
        fnv_text(&h, v);
    }
    snprintf(hex, KICK_GAIT_HASH_LEN, "%016llx", (unsigned long long)h);
}

int kick_params_format(const struct kick_params *p, size_t i, char *buf, size_t n)
{
    if (i >= N_KEYS || !key_table[i].in_params || n == 0)
        return -1;
    const struct key_desc *d = &key_table[i];
    const char *field = (const char *)p + d->offset;
    char words[MAX_WORDS][WORD_LEN];
    const char *ptrs[MAX_WORDS];
    switch (d->type) {
    case KICK_KEY_NUMBER: {
        double x;
        memcpy(&x, field, sizeof x);
        format_exact(x, buf, n);
        return 0;
    }
    case KICK_KEY_INTEGER:
    case KICK_KEY_CHOICE: {
        int v;
        memcpy(&v, field, sizeof v);
        size_t k = d->type == KICK_KEY_CHOICE ? split_choices(d->choices, words, ptrs) : 0;
        if (d->type == KICK_KEY_CHOICE && v >= 0 && (size_t)v < k)
            snprintf(buf, n, "%s", ptrs[v]);
        else
            snprintf(buf, n, "%d", v);
        return 0;
    }
    case KICK_KEY_LIST: {
        unsigned bits;
        memcpy(&bits, field, sizeof bits);
        size_t k = split_choices(d->choices, words, ptrs), len = 0;
        buf[0] = '\0';
        for (size_t w = 0; w < k && len < n; w++)
            if (bits & (1u << w))
                len += (size_t)snprintf(buf + len, n - len, "%s%s", len ? " " : "", ptrs[w]);
        if (!len)
            snprintf(buf, n, "none");
        return 0;
    }
    case KICK_KEY_TARGET: {
        struct kick_feedback_target tg;
        memcpy(&tg, field, sizeof tg);
        if (tg.fixpoint) {
            snprintf(buf, n, "fixpoint");
            return 0;
        }
        char v[3][32];
        for (int c = 0; c < 3; c++)
            format_exact(tg.value[c], v[c], sizeof v[c]);
        snprintf(buf, n, "%s %s %s", v[0], v[1], v[2]);
        return 0;
    }
    case KICK_KEY_TEXT:
    case KICK_KEY_AXIS:
        break;
    }
    return -1;
}
