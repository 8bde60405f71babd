/* measures.c - the table of sweep measures (see measures.h). */
#include "analysis/measures.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/sweep.h"
#include "lesson/integer.h"

/* ---- CSV cells ----------------------------------------------------------- */

static void put_num(FILE *f, double v)
{
    if (isnan(v))
        fputs(",nan", f);
    else
        fprintf(f, ",%.17g", v);
}

static int parse_double(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0' ? 0 : -1;
}

/* The outcome column's word: the run's outcome, or why there was no run. */
static const char *cell_outcome_word(const struct kick_sweep_cell *c)
{
    switch (c->status) {
    case KICK_CELL_DONE: return kick_outcome_name(c->outcome);
    case KICK_CELL_INVALID: return "invalid";
    case KICK_CELL_NO_GAIT: return "no_gait";
    case KICK_CELL_PENDING: return "pending";
    }
    return "?";
}

/* ---- one measure each ---------------------------------------------------- */

static double steps_value(const struct kick_sweep_cell *c) { return (double)c->steps; }
static void steps_write(FILE *f, const struct kick_sweep_cell *c) { fprintf(f, ",%d", c->steps); }
static int steps_read(char *const *v, struct kick_sweep_cell *c)
{
    return kick_int_parse_int(v[0], 0, INT_MAX, &c->steps) == KICK_INT_OK ? 0 : -1;
}

/* enum kick_outcome, -1 settings refused, -2 no gait. */
static double outcome_value(const struct kick_sweep_cell *c)
{
    switch (c->status) {
    case KICK_CELL_DONE: return (double)c->outcome;
    case KICK_CELL_INVALID: return -1.0;
    case KICK_CELL_NO_GAIT: return -2.0;
    case KICK_CELL_PENDING: return NAN;
    }
    return NAN;
}
static void outcome_write(FILE *f, const struct kick_sweep_cell *c)
{
    fprintf(f, ",%s", cell_outcome_word(c));
}
static int outcome_read(char *const *v, struct kick_sweep_cell *c)
{
    const char *w = v[0];
    if (!strcmp(w, "invalid")) {
        c->status = KICK_CELL_INVALID;
        return 0;
    }
    if (!strcmp(w, "no_gait")) {
        c->status = KICK_CELL_NO_GAIT;
        return 0;
    }
    for (int o = KICK_OUTCOME_WALKING; o <= KICK_OUTCOME_INTERRUPTED; o++)
        if (!strcmp(w, kick_outcome_name((enum kick_outcome)o))) {
            c->status = KICK_CELL_DONE;
            c->outcome = (enum kick_outcome)o;
            return 0;
        }
    return -1;
}

/* The real-valued measures: one field of the cell each. */
#define REAL(fn, field)                                                                     \
    static double fn##_value(const struct kick_sweep_cell *c) { return c->field; }          \
    static void fn##_write(FILE *f, const struct kick_sweep_cell *c) { put_num(f, c->field); } \
    static int fn##_read(char *const *v, struct kick_sweep_cell *c)                          \
    {                                                                                       \
        return parse_double(v[0], &c->field);                                              \
    }
REAL(lambda, lambda_max)
REAL(speed, speed)
REAL(step_length, step_length)
REAL(energy, energy_per_step)
REAL(cot, cost_of_transport)
REAL(settled, settled)
REAL(clearance, foot_clearance_min)
REAL(lambda2, lambda_2)
REAL(rock_share, rock_back_share)
REAL(rock_distance, rock_back_distance)
#undef REAL

static double alpha_value(const struct kick_sweep_cell *c)
{
    return c->n_alpha > 0 ? c->alpha[c->n_alpha - 1] : NAN;
}
static void alpha_write(FILE *f, const struct kick_sweep_cell *c)
{
    for (int a = 0; a < KICK_SWEEP_ALPHA; a++)
        put_num(f, a < c->n_alpha ? c->alpha[a] : NAN);
}
static int alpha_read(char *const *v, struct kick_sweep_cell *c)
{
    int ok = 1;
    for (int a = 0; a < KICK_SWEEP_ALPHA; a++)
        ok &= parse_double(v[a], &c->alpha[a]) == 0;
    return ok ? 0 : -1;
}

/* ---- the table ----------------------------------------------------------- */

static const struct kick_measure_info table[KICK_MEASURE_COUNT] = {
    [KICK_MEASURE_STEPS] = {.id = KICK_MEASURE_STEPS, .name = "steps", .unit = "heel strikes",
                            .about = "heel strikes survived", .tail = "steps",
                            .tail_one = "step", .values = KICK_VALUES_COUNT,
                            .best = KICK_BEST_HIGHEST, .best_words = "most steps survived",
                            .limit = NAN, .columns = 1, .value = steps_value, .write = steps_write, .read = steps_read},
    [KICK_MEASURE_OUTCOME] = {.id = KICK_MEASURE_OUTCOME, .name = "outcome", .unit = "",
                              .about = "how each cell's run ended", .tail = "",
                              .values = KICK_VALUES_CATEGORY, .best = KICK_BEST_NONE,
                              .limit = NAN, .columns = 1, .value = outcome_value,
                              .write = outcome_write, .read = outcome_read},
    [KICK_MEASURE_LAMBDA_MAX] = {.id = KICK_MEASURE_LAMBDA_MAX, .name = "lambda_max",
                                 .unit = "",
                                 .about = "largest |\u03bb| of the stride map at the periodic "
                                          "gait; stable below 1",
                                 .tail = "", .values = KICK_VALUES_REAL,
                                 .best = KICK_BEST_LOWEST,
                                 .best_words = "most stable gait (smallest |\u03bb|)",
                                 .best_walking_only = 1, .limit = 1.0,
                                 .log_scale = 1, .columns = 1,
                                 .value = lambda_value, .write = lambda_write,
                                 .read = lambda_read},
    [KICK_MEASURE_SPEED] = {.id = KICK_MEASURE_SPEED, .name = "speed", .unit = "m/s",
                            .about = "distance / time at the last heel strike", .tail = "m/s",
                            .values = KICK_VALUES_REAL, .best = KICK_BEST_HIGHEST,
                            .best_words = "fastest", .best_walking_only = 1, .limit = NAN,
                            .columns = 1, .value = speed_value, .write = speed_write, .read = speed_read},
    [KICK_MEASURE_STEP_LENGTH] = {.id = KICK_MEASURE_STEP_LENGTH, .name = "step_length",
                                  .unit = "m", .about = "mean over the heel strikes",
                                  .tail = "m", .values = KICK_VALUES_REAL,
                                  .best = KICK_BEST_HIGHEST, .best_words = "longest steps",
                                  .best_walking_only = 1, .limit = NAN, .columns = 1,
                                  .value = step_length_value,
                                  .write = step_length_write, .read = step_length_read},
    [KICK_MEASURE_ENERGY_PER_STEP] = {.id = KICK_MEASURE_ENERGY_PER_STEP,
                                      .name = "energy_per_step", .unit = "J",
                                      .about = "kinetic energy lost per heel strike",
                                      .tail = "J", .values = KICK_VALUES_REAL,
                                      .best = KICK_BEST_LOWEST,
                                      .best_words = "least energy lost per strike",
                                      .best_walking_only = 1, .limit = NAN, .columns = 1,
                                      .value = energy_value,
                                      .write = energy_write, .read = energy_read},
    [KICK_MEASURE_COST_OF_TRANSPORT] = {.id = KICK_MEASURE_COST_OF_TRANSPORT,
                                        .name = "cost_of_transport", .unit = "dimensionless",
                                        .about = "actuator work / (weight \u00d7 distance)",
                                        .tail = "", .values = KICK_VALUES_REAL,
                                        .best = KICK_BEST_LOWEST,
                                        .best_words = "lowest cost of transport",
                                        .best_walking_only = 1, .limit = NAN, .columns = 1,
                                        .value = cot_value,
                                        .write = cot_write, .read = cot_read},
    [KICK_MEASURE_ALPHA] = {.id = KICK_MEASURE_ALPHA, .name = "alpha", .unit = "rad",
                            .about = "post-strike stance angle of the last stride",
                            .tail = "rad", .values = KICK_VALUES_PER_STRIDE,
                            .best = KICK_BEST_NONE, .limit = NAN, .columns = KICK_SWEEP_ALPHA,
                            .value = alpha_value, .write = alpha_write, .read = alpha_read},
    [KICK_MEASURE_SETTLED] = {.id = KICK_MEASURE_SETTLED, .name = "settled", .unit = "",
                              .about = "1: the post-strike state stopped changing, 0: not",
                              .tail = "", .values = KICK_VALUES_COUNT, .yes_no = 1,
                              .best = KICK_BEST_NONE, .limit = NAN, .columns = 1,
                              .value = settled_value, .write = settled_write,
                              .read = settled_read},
    [KICK_MEASURE_FOOT_CLEARANCE] = {.id = KICK_MEASURE_FOOT_CLEARANCE,
                                     .name = "foot_clearance_min", .unit = "m",
                                     .about = "the lowest the swing foot came in mid-swing; "
                                              "below 0 it passed under the floor",
                                     .tail = "m", .values = KICK_VALUES_REAL,
                                     .best = KICK_BEST_HIGHEST,
                                     .best_words = "most foot clearance",
                                     .best_walking_only = 1, .limit = 0.0, .columns = 1,
                                     .value = clearance_value, .write = clearance_write,
                                     .read = clearance_read},
    [KICK_MEASURE_LAMBDA_2] = {.id = KICK_MEASURE_LAMBDA_2, .name = "lambda_2", .unit = "",
                               .about = "second |\u03bb| of the stride map at the periodic "
                                        "gait; equals lambda_max for a complex pair",
                               .tail = "", .values = KICK_VALUES_REAL,
                               .best = KICK_BEST_NONE, .limit = NAN, .log_scale = 1,
                               .columns = 1, .value = lambda2_value, .write = lambda2_write,
                               .read = lambda2_read},
    [KICK_MEASURE_ROCK_BACK_SHARE] = {.id = KICK_MEASURE_ROCK_BACK_SHARE,
                                      .name = "rock_back_share", .unit = "",
                                      .about = "share of the run's time with the stance leg "
                                               "rotating backwards (0: never)",
                                      .tail = "", .values = KICK_VALUES_REAL,
                                      .best = KICK_BEST_LOWEST,
                                      .best_words = "least rocking back",
                                      .best_walking_only = 1, .limit = NAN, .columns = 1,
                                      .value = rock_share_value, .write = rock_share_write,
                                      .read = rock_share_read},
    [KICK_MEASURE_ROCK_BACK_DISTANCE] = {.id = KICK_MEASURE_ROCK_BACK_DISTANCE,
                                         .name = "rock_back_distance", .unit = "m",
                                         .about = "the hip's travel against the walking "
                                                  "direction per step (0: never back)",
                                         .tail = "m", .values = KICK_VALUES_REAL,
                                         .best = KICK_BEST_LOWEST,
                                         .best_words = "least backward travel of the hip",
                                         .best_walking_only = 1, .limit = NAN, .columns = 1,
                                         .value = rock_distance_value,
                                         .write = rock_distance_write,
                                         .read = rock_distance_read},
};

const struct kick_measure_info *kick_measure_info(enum kick_measure m)
{
    return (unsigned)m < KICK_MEASURE_COUNT ? &table[m] : NULL;
}

const char *kick_measure_name(enum kick_measure m)
{
    return (unsigned)m < KICK_MEASURE_COUNT ? table[m].name : "?";
}

int kick_measure_from_name(const char *name)
{
    for (int i = 0; i < KICK_MEASURE_COUNT; i++)
        if (!strcmp(name, table[i].name))
            return i;
    return -1;
}

void kick_measure_write_header(FILE *f, enum kick_measure m)
{
    const struct kick_measure_info *mi = kick_measure_info(m);
    if (!mi)
        return;
    if (mi->columns == 1) {
        fprintf(f, ",%s", mi->name);
        return;
    }
    for (int a = 1; a <= mi->columns; a++)
        fprintf(f, ",%s_%d", mi->name, a);
}
