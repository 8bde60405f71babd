/* measures.h - what a sweep records in each cell, listed once.
 *
 * One row per measure in measures.c: its word (the lesson's sweep.measure
 * and the CSV column), what it means, its unit, which cell is best, how its
 * values are read from a cell and written to and read from a CSV row. The
 * sweep (sweep.c) computes and writes through it; the command line's
 * figure (figure/sweep_figure.c) takes its labels from it. The lesson's key
 * table (lesson/keys.c) lists the words again as sweep.measure's choices,
 * because the lesson lies below analysis; tests/analysis/test_sweep.c
 * checks that both lists agree.
 */
#ifndef KICK_ANALYSIS_MEASURES_H
#define KICK_ANALYSIS_MEASURES_H

#include <stdio.h>

#define KICK_SWEEP_ALPHA 16 /* stance angles kept for the bifurcation diagram */

enum kick_measure {
    KICK_MEASURE_STEPS,             /* heel strikes survived */
    KICK_MEASURE_OUTCOME,           /* walking | fell | double_support | solver_failed, or
                                       invalid (the cell's settings do not go together) or
                                       no_gait (start = fixpoint and no gait was found) */
    KICK_MEASURE_LAMBDA_MAX,        /* largest eigenvalue modulus of the stride map at the
                                       cell's periodic gait (searched from the cell's state);
                                       NaN when there is none */
    KICK_MEASURE_SPEED,             /* m/s, distance / time of the last heel strike */
    KICK_MEASURE_STEP_LENGTH,       /* m, mean over the strikes */
    KICK_MEASURE_ENERGY_PER_STEP,   /* J, mean kinetic energy lost per heel strike (what the
                                       actuators or the slope must put back each step) */
    KICK_MEASURE_COST_OF_TRANSPORT, /* actuator work / ((M + 2m) g distance), dimensionless */
    KICK_MEASURE_ALPHA,             /* the post-strike stance angles of the last
                                       KICK_SWEEP_ALPHA strikes, oldest first (the bifurcation
                                       diagram's points); CSV columns alpha_1..alpha_16 */
    KICK_MEASURE_SETTLED,           /* 1 when the post-strike state stopped changing by the
                                       end (analysis/settle.h's rule), else 0: a cell that
                                       walked its steps while dying is not a gait */
    KICK_MEASURE_FOOT_CLEARANCE,    /* m, the lowest the swing foot came in mid-swing
                                       (sim/trajectory.h's foot_clearance_min); < 0: it
                                       passed below the floor */
    KICK_MEASURE_LAMBDA_2,          /* the second largest eigenvalue modulus there (the
                                       same as lambda_max's when the two are a complex
                                       pair); NaN when there is no gait */
    KICK_MEASURE_ROCK_BACK_SHARE,   /* the share of the run's time with the stance leg
                                       rotating backwards (dphi1 > 0; sim/trajectory.h) */
    KICK_MEASURE_ROCK_BACK_DISTANCE, /* m per heel strike, the hip's travel against the
                                       walking direction (mean over the strikes) */
    KICK_MEASURE_COUNT
};

/* What kind of values a measure has. */
enum kick_measure_values {
    KICK_VALUES_COUNT,     /* whole numbers >= 0 */
    KICK_VALUES_CATEGORY,  /* an outcome: enum kick_outcome, -1 settings refused, -2 no gait */
    KICK_VALUES_REAL,      /* real numbers */
    KICK_VALUES_PER_STRIDE /* one real number per stride kept (the cell's value: the last) */
};

/* Which cell of a sweep is its best. */
enum kick_measure_best {
    KICK_BEST_NONE,    /* no best (categories, per-stride lists) */
    KICK_BEST_HIGHEST, /* the largest value */
    KICK_BEST_LOWEST   /* the smallest value */
};

struct kick_sweep_cell;

struct kick_measure_info {
    const char *name;                /* the lesson's word and the CSV column ("steps") */
    const char *unit;                /* of its values, for labels ("m/s"; "" none) */
    const char *about;               /* one line for the reader */
    const char *tail;                /* after a value: "steps", "m/s" ("" none) */
    const char *tail_one;            /* after the value 1 ("step"); NULL: tail */
    const char *best_words;          /* what the best cell is best at ("lowest cost of
                                        transport"); NULL with KICK_BEST_NONE */
    enum kick_measure id;            /* its row in the table */
    enum kick_measure_values values; /* what kind of values */
    enum kick_measure_best best;     /* which cell is best */
    int best_walking_only;           /* 1: the best among the cells that kept walking, if any did */
    int log_scale;                   /* 1: positive values spanning decades read better on a log scale */
    int yes_no;                      /* 1: its values are 1 (yes) or 0 (no): two colours, not a map */
    int columns;                     /* CSV columns it takes (alpha: KICK_SWEEP_ALPHA) */
    double limit;                    /* a value that divides good from bad (NaN: none) */
    /* The value of a computed cell (not pending) as a number, NaN when undefined. */
    double (*value)(const struct kick_sweep_cell *c);
    /* Writes its columns of cell C, each after a comma. */
    void (*write)(FILE *f, const struct kick_sweep_cell *c);
    /* Reads its columns (FIELDS[0..columns)) into C. 0, or -1 when one is not a value. */
    int (*read)(char *const *fields, struct kick_sweep_cell *c);
};

/* The row of M (an unknown M: NULL). */
const struct kick_measure_info *kick_measure_info(enum kick_measure m);

/* "steps", "outcome", ... and back (-1 when unknown). */
const char *kick_measure_name(enum kick_measure m);
int kick_measure_from_name(const char *name);

/* Writes M's CSV header columns, each after a comma ("alpha_1,...,alpha_16"
 * for alpha). */
void kick_measure_write_header(FILE *f, enum kick_measure m);

#endif
