/* lesson.h - a lesson file, parsed, validated and expanded into runs.
 *
 * A lesson is an INI file (read by kick's own reader, ini.h). Its sections
 * fill a struct kick_params (sim/params.h); each [run NAME] section copies
 * those settings, sets its initial state and may override any setting as
 * `section.key = value`.
 * Every problem found is collected as a diagnostic `FILE:LINE: message`
 * with a hint how to fix it, so `kick check` can print them all at once.
 */
#ifndef KICK_LESSON_H
#define KICK_LESSON_H

#include <stddef.h>
#include <stdio.h>

#include "sim/params.h"

#define KICK_NAME_MAX 64       /* bytes of a run name, with the NUL */
#define KICK_MAX_RUNS 16       /* runs per lesson */
#define KICK_LESSON_MAX_BYTES (1L << 20) /* a lesson file is at most 1 MiB */

/* The defaults every lesson starts from (the paper's biped, level floor),
 * the key table's (keys.c). */
void kick_params_default(struct kick_params *p);

/* The frame clock of a run with settings P: s of simulated time between
 * rendered frames, 1 / (render.fps * render.slowdown). trajectory.csv is
 * sampled on it too, pictures or not. The simulator never reads P's
 * [render]: its caller hands this in (kick_sim_options.sample_dt). */
double kick_sample_dt(const struct kick_params *p);

/* Samples per frame for pictures: curves need a state every KICK_PLOT_DT of
 * the walker's time or closer, whatever the frame rate, within
 * KICK_MAX_SAMPLES for the run. Sampling at kick_sample_dt(p) / this puts
 * every frame's instant among the samples (tick = frame * this). */
#define KICK_PLOT_DT 0.004
#define KICK_MAX_SAMPLES 2000000.0
int kick_samples_per_frame(const struct kick_params *p);

/* One problem with a lesson file. line is 0 for problems of the whole file. */
struct kick_diag {
    char *file;
    int line;
    char *message;
};

struct kick_diags {
    struct kick_diag *items;
    size_t count, cap;
};

void kick_diags_add(struct kick_diags *d, const char *file, int line,
                    const char *fmt, ...) __attribute__((format(printf, 4, 5)));
void kick_diags_print(const struct kick_diags *d, FILE *to);
void kick_diags_free(struct kick_diags *d);

#define KICK_MAX_OVERRIDES 32 /* override lines a run keeps for its label */

/* One `section.key = value` line of a [run NAME] section, as written. */
struct kick_override {
    char key[64];   /* "section.key" */
    char value[64]; /* the value without its comment and spaces (cut at 63 bytes) */
    int line;       /* where it stands in the file */
};

struct kick_run {
    char name[KICK_NAME_MAX]; /* [run NAME]: letters, digits, - _ . only */
    int line;                 /* where its section starts */
    struct kick_params params;
    unsigned pictures;        /* render.pictures as the file and --set give it, also when
                                 the lesson was read with no_pictures (params' is then none):
                                 what the lesson page takes for the pictures an earlier
                                 `kick run` drew */
    struct kick_override overrides[KICK_MAX_OVERRIDES]; /* its override lines, in file order
                                                           (the first KICK_MAX_OVERRIDES) */
    size_t n_overrides;
};

/* What run R changes, compactly, from its override lines: physical
 * settings by their symbols with units ("\u03b7 = 0", "A = \u22120.04 m,
 * P = 0.6 N s"), the rest by key ("profile = pulse"); render.*, solver.*
 * and events.* lines are left out (they change the pictures, the numerics
 * or when a run ends, not the walker). "" when it changes nothing. */
void kick_run_label(const struct kick_run *r, char *buf, size_t n);

/* Whether P's numbers are labelled in scaled units (render.units): time in
 * sqrt(l/g), lengths in l, energy in M g l. `auto` is scaled when the
 * lesson is written with g = l0 = 1. The pictures (render/scene.c) and the
 * lesson page (io/page.c) both ask here. */
int kick_params_scaled_units(const struct kick_params *p);

/* The kinds of number P's labels give a unit to. */
enum kick_dimension {
    KICK_DIM_TIME,
    KICK_DIM_LENGTH,
    KICK_DIM_SPEED,
    KICK_DIM_RATE,
    KICK_DIM_ENERGY,
    KICK_DIM_IMPULSE,
    KICK_DIM_TORQUE
};

/* How much one unit of P's labels for a number of kind D is, in SI units
 * (s, m, m/s, rad/s, J, N s, N m): 1 in SI; in scaled units sqrt(l0/g), l0,
 * sqrt(g l0), sqrt(g/l0), M g l0, M sqrt(g l0) and M g l0, so that the number
 * shown is the SI number divided by it (exactly the SI number in a lesson
 * written with g = l0 = 1, M = 1). 1 where P's model gives no finite
 * positive size, and for P NULL (SI). */
double kick_params_unit_size(const struct kick_params *p, enum kick_dimension d);
/* That unit's name: "s", "m", "m/s", "rad/s", "J", "N s", "N m" (SI, and P
 * NULL), or in scaled units "\u221a(l/g)", "l", "\u221a(g l)",
 * "rad/\u221a(l/g)", "M g l", "M \u221a(g l)", "M g l". */
const char *kick_params_unit_name(const struct kick_params *p, enum kick_dimension d);
/* TEXT, a sentence of the simulator's (a run's reason: "fell: tipped
 * backwards at t = 0.441 s ..."), with each number it gives in s, m, m/s or
 * N s said in P's units, as kick_params_unit_size divides it, to as many
 * decimals as TEXT gave; TEXT as it is in SI. A time in TEXT that is
 * T_EXACT (s) rounded is said from T_EXACT, so that it agrees with T_EXACT
 * shown elsewhere (NAN: none). Into BUF of N bytes. */
void kick_params_say(const struct kick_params *p, const char *text, double t_exact, char *buf,
                     size_t n);

/* One axis of a [sweep]: `x = SECTION.KEY FROM TO COUNT` or a list of values. */
struct kick_sweep_axis {
    char key[64];     /* "section.key", always a settable key */
    int numeric;      /* 1: from..to in count values; 0: the choices below */
    double from, to;
    int count;        /* number of values along the axis (>= 1) */
    char **choices;   /* count strings when !numeric */
};

/* How a sweep's cells start (the [sweep]'s start key; the order of its
 * choices in lesson/keys.c). */
enum kick_sweep_start {
    KICK_SWEEP_START_INITIAL,  /* every cell from the run's initial state */
    KICK_SWEEP_START_FIXPOINT, /* every cell on its own periodic gait, searched from there */
    KICK_SWEEP_START_CONTINUE  /* each cell from the last post-strike state of the cell before
                                  it along x (the first of a row from the run's state): a
                                  branch followed as the setting changes (continuation) */
};

#define KICK_SWEEP_MAX_MEASURES 16
#define KICK_MAX_SWEEPS 8 /* [sweep NAME] sections per lesson */
struct kick_sweep {
    int present;                     /* the lesson has this sweep section */
    char name[KICK_NAME_MAX];        /* [sweep NAME]; "" for a plain [sweep] */
    int line;
    int n_axes;                      /* 1 or 2 */
    struct kick_sweep_axis axis[2];  /* x then y */
    char run[KICK_NAME_MAX];         /* the run whose settings each cell starts from */
    enum kick_sweep_start start;     /* initial | fixpoint | continue */
    int n_measures;
    char measures[KICK_SWEEP_MAX_MEASURES][32]; /* the first one is drawn */
    /* How sweep.png draws them (no cell changes): */
    char target[32];                 /* target: the measure with a band to aim for ("": none) */
    double target_lo, target_hi;     /* its band */
    char against[32];                /* against: line plots of the measures against this
                                        one, a line per y value ("": against x) */
};

/* A suggested edit of the lesson (a line of [lesson] try): one or more
 * overrides made together, each as --set takes it. */
#define KICK_MAX_TRIES 16     /* suggested edits per lesson */
#define KICK_TRY_MAX_EDITS 8  /* overrides in one of them */
#define KICK_EDIT_MAX 160     /* bytes of one override, with the NUL */
struct kick_try {
    int line;                                    /* where it stands in the file */
    size_t n_edits;
    char edit[KICK_TRY_MAX_EDITS][KICK_EDIT_MAX]; /* `[RUN.]SECTION.KEY=VALUE` */
    char text[KICK_TRY_MAX_EDITS * KICK_EDIT_MAX]; /* as a student reads it:
                                                      `RUN.SECTION.KEY = VALUE, ...` */
};

struct kick_lesson {
    char *path;  /* as given */
    char *stem;  /* file name without folder and extension: the output folder */
    char *title, *goal, *questions, *notes; /* [lesson], may be NULL */
    char *text;       /* the bytes parsed, NUL-terminated (the file read once) */
    size_t text_len;  /* how many (the NUL not counted) */
    struct kick_try *tries; /* [lesson] try, in file order (n_tries of them) */
    size_t n_tries;
    struct kick_params base;  /* settings before any run override */
    struct kick_run *runs;
    size_t n_runs;
    struct kick_sweep sweeps[KICK_MAX_SWEEPS]; /* [sweep] and [sweep NAME], file order */
    size_t n_sweeps;
};

/* 1 when NAME may not be used (then the reason, a sentence, in why). */
typedef int (*kick_name_rule_fn)(const char *name, char *why, size_t n);

/* How a command reads a lesson. NULL options: no overrides, pictures
 * drawn, no rule on names beyond their being safe folder names. */
struct kick_load_options {
    const char *const *edits; /* suggested edits (one kick_try's), `[RUN.]SECTION.KEY=VALUE`:
                                 applied as if the file said so, before the --set ones */
    size_t n_edits;
    const char *const *sets;  /* overrides (--set): `SECTION.KEY=VALUE` for every run,
                                 `RUN.SECTION.KEY=VALUE` for the run called RUN */
    size_t n_sets;            /* how many */
    int no_pictures;          /* 1: no picture will be drawn: every run's render.pictures
                                 becomes none, so the limits only pictures need (the frame
                                 count) do not apply */
    int records;              /* 1: the runs are recorded on the sampling clock (kick run,
                                 and kick check for it): the bound on what a run records
                                 applies (kick_params_check_record) */
    kick_name_rule_fn run_name_rule;    /* names a run may not take (io's reserved names) */
    kick_name_rule_fn lesson_stem_rule; /* stems a lesson file may not have */
    kick_name_rule_fn sweep_name_rule;  /* names a [sweep NAME] may not take (its folder would
                                           be another sweep's) */
};

/* Reads and validates the lesson in N bytes of TEXT (at most
 * KICK_LESSON_MAX_BYTES, no NUL bytes), named NAME in every message; NAME's
 * file name without folder and extension is its stem (its output folder).
 * The parser opens no file: io/lesson_file.h reads one from disk
 * (kick_lesson_load) and hands it here. Returns 0 and fills *out when the
 * lesson is good; otherwise returns the number of errors, all added to
 * *diags (may be NULL), and *out is left empty (safe to free).
 * Options O (NULL: none): the edits, then the overrides, are applied to
 * each run they are for after its own lines and before the settings are
 * checked together, exactly as if each run section ended with them, in the
 * order given; one that names no setting, no run of the lesson or has a
 * bad value is reported once, as `NAME: --set S.K=V: message` (`NAME: the
 * suggested edit S.K=V: message` for an edit). A good lesson's suggested
 * edits ([lesson] try) are each checked too, as though the text were
 * edited so (with the same options): one that names no setting or run, or
 * makes any run invalid, is an error at its line. */
int kick_lesson_load_text_with(const char *name, const char *text, size_t n,
                               const struct kick_load_options *o, struct kick_lesson *out,
                               struct kick_diags *diags);
/* The same with NULL options: for the fuzzer and for tests. */
int kick_lesson_load_text(const char *name, const char *text, size_t n,
                          struct kick_lesson *out, struct kick_diags *diags);
void kick_lesson_free(struct kick_lesson *l);

/* TEXT, a lesson, edited so that it says what the overrides EDITS[0..n)
 * (`[RUN.]SECTION.KEY=VALUE`, as a kick_try's or --set's) do when
 * kick_lesson_load_with applies them: in each [run NAME] section they are
 * for, the line that sets SECTION.KEY (KEY for the run's own keys) gets the
 * value, its comment kept; one without it gets the line after its last. A
 * new string (free it), or NULL with a message in err (an edit of another
 * form, a run the text has no section for). The values are not checked:
 * reading the new text does that. For kick live's try buttons (edit.c). */
char *kick_lesson_edit_text(const char *text, const char *const *edits, size_t n, char *err,
                            size_t errlen);

/* The run called NAME, or NULL. */
const struct kick_run *kick_lesson_find_run(const struct kick_lesson *l,
                                            const char *name);

/* Sets one setting from its text, as a lesson line `key = value` in
 * [section] would. Range-checks the value. Returns 0, or -1 with a message
 * (without file and line) in err. Used by run overrides and sweeps. */
int kick_params_set(struct kick_params *p, const char *section,
                    const char *key, const char *value, char *err,
                    size_t errlen);

/* Checks the settings together (what one key alone cannot tell: a kick
 * that would make a leg length jump, a swing foot that starts below the
 * floor, ...). Returns 0, or -1 with a message in err. */
int kick_params_validate(const struct kick_params *p, char *err, size_t errlen);

/* The table of keys, for documentation (docs/lessons.md's key reference). */
struct kick_key_doc {
    const char *section, *key;
    const char *unit;     /* "kg", "rad", "" for choices and text */
    const char *range;    /* human text, "> 0", "0..1", "derived | paper" */
    const char *deflt;    /* default as text */
    const char *doc;      /* one line */
};
const struct kick_key_doc *kick_key_docs(size_t *count);

/* The effective value in p of key I of that table, as text a lesson line
 * would give it (numbers with the fewest digits that read back exactly,
 * choices and lists as words). Returns 0, or -1 when key I is not a setting
 * of a run (the [lesson] and [sweep] keys). */
int kick_params_format(const struct kick_params *p, size_t i, char *buf, size_t n);

/* What the periodic gait `kick fixpoint` finds for a run depends on: every
 * setting of the key table but [render]'s and the run's length (run.steps,
 * run.duration), as their text, hashed (FNV-1a, 64 bits) into 16 hexadecimal
 * digits and a NUL at HEX. summary.txt and fixpoint.csv both record it
 * (gait_settings_hash), so a fixpoint.csv found at other settings than the
 * run beside it is told apart. */
#define KICK_GAIT_HASH_LEN 17
void kick_params_gait_hash(const struct kick_params *p, char hex[KICK_GAIT_HASH_LEN]);

/* ---- Added by the lesson parser: helpers shared by the parser's files and
 * useful to the sweep and the command line. ---- */

#define KICK_SWEEP_MAX_CELLS 100000 /* count_x * count_y of a [sweep] */
#define KICK_SWEEP_MAX_SHARDS 100000 /* N of kick sweep --shard K/N and of a K-of-N folder */
#define KICK_MAX_FRAMES 100000      /* frames one run may render */

/* What kind of value a key takes. */
enum kick_key_type {
    KICK_KEY_NUMBER,  /* a finite real number, range-checked */
    KICK_KEY_INTEGER, /* a whole number, range-checked */
    KICK_KEY_CHOICE,  /* one word of a fixed list */
    KICK_KEY_TEXT,    /* free text, continuation lines joined with "\n" */
    KICK_KEY_LIST,    /* words of a fixed list separated by spaces */
    KICK_KEY_AXIS,    /* [sweep] x, y: SECTION.KEY FROM TO COUNT | VALUE... */
    KICK_KEY_TARGET   /* feedback.target: `fixpoint` or three numbers */
};

/* The type of SECTION.KEY (any section of a lesson, "run" for the keys of
 * a [run NAME] section), or -1 when there is no such key; then, when err
 * is not NULL, writes why and what is allowed (closest match first). */
int kick_key_lookup(const char *section, const char *key, char *err,
                    size_t errlen);

/* The index of WORD among the words a choice or list key allows (for a
 * choice that is the enum value), or -1 with a message in err. */
int kick_key_choice(const char *section, const char *key, const char *word,
                    char *err, size_t errlen);

/* Like kick_params_validate, but finds every problem: calls report once per
 * message and returns how many there were (0: the settings are good). */
typedef void (*kick_report_fn)(void *ctx, const char *message);
int kick_params_check(const struct kick_params *p, kick_report_fn report,
                      void *ctx);

/* After a solver failure: the settings of P far from the walker's own
 * scale (time sqrt(l0/g), energy M g l0, impulse M sqrt(g l0), M the hip
 * mass), which make the motion faster or slower than the solver can follow
 * although each is in its key's range, as "hip.stiffness = 1e+05 N m/rad
 * (1e+05 M g l0 per rad)", joined with "; ", into BUF; "" when there is
 * none. Returns how many. */
int kick_params_extremes(const struct kick_params *p, char *buf, size_t n);

/* What a run records (trajectory.csv, and the samples in memory): one
 * sample every kick_sample_dt(p) / kick_samples_per_frame(p) s of its
 * duration when drawing, one on each tick of the frame clock without
 * pictures (--no-frames, render.pictures = none), and one at each event.
 * At most KICK_MAX_SAMPLES samples, a struct kick_sample of memory and about
 * KICK_ROW_BYTES of trajectory.csv each. The samples on the clock a run
 * with P records over its duration (within solver.max_time). */
#define KICK_ROW_BYTES 160.0 /* a row of trajectory.csv, about (155-157 in the lessons) */
double kick_recorded_samples(const struct kick_params *p);

/* Reports (as kick_params_check) when a run with P would record more than
 * KICK_MAX_SAMPLES, saying how to get it lower; returns how many problems. */
int kick_params_check_record(const struct kick_params *p, kick_report_fn report, void *ctx);

/* The word among words[0..n) closest to WORD (edit distance, a swapped pair
 * of letters counts once), or NULL when none is reasonably close. */
const char *kick_closest_word(const char *word, const char *const *words,
                              size_t n);

/* The text of value I (0..count-1) of a sweep axis, as kick_params_set
 * takes it: FROM + I (TO - FROM) / (COUNT - 1) for numeric axes (FROM and TO
 * exactly at the ends, 15 significant digits, a whole number for integer
 * keys), the I-th choice otherwise. Returns 0, or -1 when I is out of range
 * or the buffer is too small. */
int kick_lesson_sweep_axis_format(const struct kick_sweep_axis *a, int i, char *buf,
                                  size_t n);

/* Sets one key of a [sweep] section (x, y, run, start, measure) from its
 * text, as a lesson line would: an axis must name a number or choice key
 * and every value along it must be valid for that key; `run` must name one
 * of L's runs (empty: the first). Returns 0, or -1 with a message in err. */
int kick_lesson_sweep_set(struct kick_sweep *s, const struct kick_lesson *l,
                          const char *key, const char *value, char *err, size_t errlen);
/* Frees what kick_lesson_sweep_set allocated (the choices of the axes). */
void kick_lesson_sweep_free(struct kick_sweep *s);

#endif
