/* sweep.h - a lesson's [sweep]: a one- or two-axis grid of runs, measured.
 *
 * Each cell copies the sweep's run, sets the axis values through
 * kick_params_set (so any key works: actuation.amplitude, run.phi1,
 * actuation.legs, ...), checks the settings together, starts from the run's
 * initial state or, with the [sweep]'s start = fixpoint, on its periodic
 * gait (with the earlier strikes' kicks pending when they run through
 * strikes; the run's own start key is not used), runs run.steps steps
 * without samples and computes the measures (listed once, in
 * analysis/measures.h and measures.c).
 * Undefined values (no strike, no gait) are NaN, written `nan`.
 *
 * With start = fixpoint a cell's gait is searched (analysis/start.h) from,
 * in this order, until Newton converges:
 *   1. the run's state;
 *   2. the gait of the cell before it along x (a row is searched left to
 *      right);
 *   3. the gait of the cell after it along x (then right to left), and, for
 *      a cell with no gait on either side, the run's state scaled
 *      (KICK_SWEEP_RETRIES of start.h's scaled starts);
 * the first pass (1) is every cell's alone, the others follow a row. A
 * cell without a gait is "no gait found from N starts", N the Newton
 * searches it took (sweep.csv's gait_search and gait_starts columns, after
 * the measures; kick_cell_gait).
 *
 * With start = continue each cell starts instead from the last post-strike
 * state (phi1, phi2, dphi1, dphi2) of the cell before it along x, for the
 * sine at the phase it reached, for pulses that run through strikes with
 * its last strikes still pending (the first cell of a row starts from the
 * run's state; a cell without a strike hands on what it started from), so
 * that a bifurcation sweep follows the branch it is on instead of
 * starting every setting from one state.
 *
 * Cells are numbered x fastest: cell i has ix = i % nx, iy = i / nx. They
 * are computed in parallel (one thread per job, each simulation with its
 * own solver memory) and stored by index, so the results do not depend on
 * the number of jobs. With start = continue a row is a chain, so a thread
 * takes a whole row and computes it from left to right; with start =
 * fixpoint the cells are searched each on its own first (in parallel),
 * then a thread takes a row for steps 2 and 3, which read only that row's
 * earlier results: nothing depends on which thread did what, or when. A
 * shard K of N (1 <= K <= N) computes the cells with i % N == K - 1
 * (interleaved, so that slow regions of the grid spread over all shards),
 * with start = continue or fixpoint the rows with iy % N == K - 1
 * (kick_sweep_shard_of), so that a shard has every neighbour a cell of it
 * continues from.
 *
 * Files (named and written by io/sweep_files.c, through atomic output
 * folders): sweep.csv, the whole grid, and one file per shard.
 * sweep.csv: a header `<x key>[,<y key>],<measure columns>` (with start =
 * fixpoint then `gait_search,gait_starts`) and one row per cell in cell
 * order; numbers as %.17g (they read back exactly).
 * A shard file starts with a line `# kick sweep shard K of N, cells C,
 * settings F` (F a fingerprint of the run's settings and the grid), then
 * the header with a leading `cell` column, then its cells' rows.
 */
#ifndef KICK_SWEEP_H
#define KICK_SWEEP_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "analysis/measures.h"
#include "lesson/lesson.h"
#include "sim/params.h"
#include "sim/trajectory.h"

enum kick_cell_status {
    KICK_CELL_PENDING,  /* not computed (another shard's, or interrupted) */
    KICK_CELL_DONE,     /* simulated: outcome and measures are valid */
    KICK_CELL_INVALID,  /* kick_params_set / validate refused the cell's settings */
    KICK_CELL_NO_GAIT   /* start = fixpoint and the search failed */
};

/* How a start = fixpoint cell's gait was found (sweep.csv's gait_search:
 * kick_cell_gait_name). */
enum kick_cell_gait {
    KICK_CELL_GAIT_NOT_SEARCHED, /* not searched: no fixpoint start, settings refused, or
                                    the feedback's own target not found */
    KICK_CELL_GAIT_RUN_STATE,    /* Newton from the run's state converged */
    KICK_CELL_GAIT_BEFORE,       /* from the gait of the cell before it along x */
    KICK_CELL_GAIT_AFTER,        /* from the gait of the cell after it along x */
    KICK_CELL_GAIT_SCALED,       /* from the run's state scaled (analysis/start.h) */
    KICK_CELL_GAIT_NONE          /* from none of its gait_starts starts */
};
#define KICK_SWEEP_RETRIES 2 /* Newton searches from scaled starts, at most, per cell */

/* "not_searched", "run_state", "cell_before", "cell_after", "scaled_start",
 * "none"; and back (-1 when unknown). */
const char *kick_cell_gait_name(enum kick_cell_gait g);
int kick_cell_gait_from_name(const char *name);

struct kick_sweep_cell {
    enum kick_cell_status status;
    enum kick_outcome outcome;  /* when status is DONE */
    int steps;
    double lambda_max, speed, step_length, energy_per_step, cost_of_transport;
    int n_alpha;                      /* alpha[0..n_alpha) valid, oldest first */
    double alpha[KICK_SWEEP_ALPHA];
    double settled;                   /* 1 or 0 (analysis/settle.h), NaN when undefined */
    double foot_clearance_min;        /* m (sim/trajectory.h), NaN when undefined */
    double rock_back_share;           /* of the run's time (sim/trajectory.h), NaN: undefined */
    double rock_back_distance;        /* m per strike, NaN when undefined */
    enum kick_cell_gait gait;         /* start = fixpoint: how its gait was found */
    int gait_starts;                  /* start = fixpoint: Newton searches it took */
    double lambda_2;                  /* the second |eigenvalue| by modulus, NaN when undefined */
};

/* One axis of the grid, values resolved. */
struct kick_sweep_grid_axis {
    char key[64];       /* "section.key" */
    int numeric;        /* 1: value[] holds the numbers */
    int count;          /* values along the axis (1 for the missing y axis) */
    double *value;      /* count numbers (numeric axes; NaN for choices) */
    char **text;        /* count texts, as given to kick_params_set */
};

/* Everything a sweep produced; what the renderer draws sweep.png from. */
struct kick_sweep_result {
    int n_axes;                        /* 1 or 2 */
    struct kick_sweep_grid_axis axis[2]; /* x, y (y has count 1 when n_axes == 1) */
    int n_measures;                    /* as the lesson lists them; the first is drawn */
    enum kick_measure measure[KICK_SWEEP_MAX_MEASURES];
    size_t n_cells;                    /* axis[0].count * axis[1].count */
    struct kick_sweep_cell *cells;     /* cell i at (i % nx, i / nx) */
    enum kick_sweep_start start;       /* how the cells start (lesson.h) */
    char run[KICK_NAME_MAX];           /* the run every cell starts from */
    int target;                        /* 1 + sweep.target's measure (enum kick_measure),
                                          0: none (a result zeroed has none) */
    double target_lo, target_hi;       /* its band */
    int against;                       /* 1 + sweep.against's measure, 0: plots against x */
    uint64_t fingerprint;              /* of the run's settings and the grid */
    long strikes;                      /* heel strikes simulated, all cells */
    double wall_seconds;               /* time the computation took */
};

/* The value of cell i for measure m as a number (outcome: its
 * enum kick_outcome value, -1 invalid, -2 no gait; alpha: the last one),
 * NaN when undefined or pending. */
double kick_sweep_value(const struct kick_sweep_result *r, size_t i, enum kick_measure m);

/* The best cell for the first measure (most steps, fastest, least cost of
 * transport, smallest lambda_max, ...), or (size_t)-1 when none is
 * defined. */
size_t kick_sweep_best(const struct kick_sweep_result *r);
/* The same for measure M. */
size_t kick_sweep_best_of(const struct kick_sweep_result *r, enum kick_measure m);

/* How a start = fixpoint sweep's gait searches went, over its computed cells. */
struct kick_sweep_search {
    size_t by[KICK_CELL_GAIT_NONE + 1]; /* cells per enum kick_cell_gait */
    size_t retried;                     /* cells that took more than one start */
    int none_min, none_max;             /* starts of the cells without a gait (0 0: none) */
};
void kick_sweep_search_summary(const struct kick_sweep_result *r, struct kick_sweep_search *s);

/* What a best cell is worth saying about it. */
struct kick_sweep_best {
    size_t cell;  /* kick_sweep_best_of's, the first of a tie in cell order */
    size_t ties;  /* cells with its value (1: it alone) */
    int edge[2];  /* 1: it lies at the first or last value of numeric axis x (0), y (1), so
                     the best may lie beyond the grid */
};
/* The best cell of measure M and how it stands. 0, or -1 when none is. */
int kick_sweep_best_info(const struct kick_sweep_result *r, enum kick_measure m,
                         struct kick_sweep_best *b);

struct kick_sweep_options {
    int jobs;          /* threads; <= 0: the number of online cores */
    int shard, shards; /* compute only shard K of N; 0/0 or 1/1: everything */
    int progress;      /* 1: a progress line on stderr */
    volatile sig_atomic_t *stop; /* when set, stop early (cells stay pending) */
};

/* Sets up the grid of sweep sw over the run's settings base (run name for
 * the record). Returns 0, or -1 with a message. Free with kick_sweep_result_free. */
int kick_sweep_prepare(const struct kick_sweep *sw, const struct kick_params *base,
                       const char *run, struct kick_sweep_result *r, char *err,
                       size_t errlen);

/* The settings of cell i: base with the axis values set. Returns 0, or -1
 * with a message when a value is refused or the settings do not go
 * together. */
int kick_sweep_cell_params(const struct kick_sweep_result *r, const struct kick_params *base,
                           size_t i, struct kick_params *out, char *err, size_t errlen);

/* The shard (0..shards-1) that computes cell i: i % shards, or with
 * start = continue or fixpoint its row's iy % shards. */
int kick_sweep_shard_of(const struct kick_sweep_result *r, size_t i, int shards);

/* How many cells shard K of N computes (all of them when N <= 1): with
 * start = continue whole rows, so it is a multiple of the row's length and
 * may be 0 when there are fewer rows than shards. */
size_t kick_sweep_shard_cells(const struct kick_sweep_result *r, int shard, int shards);

/* Computes the cells (all, or one shard's). Returns 0, 1 when stopped
 * early, -1 on a thread error (message in err). */
int kick_sweep_compute(struct kick_sweep_result *r, const struct kick_params *base,
                       const struct kick_sweep_options *o, char *err, size_t errlen);

/* Writes sweep.csv's text (every cell) to F, or, with shards > 1, the
 * shard file's text (shard K of N). The caller opens and closes F and checks
 * it for errors (io/sweep_files.c names and writes the files). */
void kick_sweep_write_rows(FILE *f, const struct kick_sweep_result *r, int shard, int shards);

/* Reads the shard file F (named SHOWN in messages), shard K of N, into r
 * (prepared for the same sweep): checks that it was computed from the same
 * settings (fingerprint) and the same grid, and marks its cells in seen[]
 * (r->n_cells bytes), refusing a cell seen before. Returns 0, or -1 with a
 * message. */
int kick_sweep_read_shard(FILE *f, const char *shown, int k, int n, struct kick_sweep_result *r,
                          unsigned char *seen, char *err, size_t errlen);

void kick_sweep_result_free(struct kick_sweep_result *r);

#endif
