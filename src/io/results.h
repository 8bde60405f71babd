/* results.h - a run's numbers as files (docs/design.md, "Output (stable)").
 *
 *   steps.csv       one row per heel strike
 *   trajectory.csv  the samples (frame clock plus every event instant)
 *   summary.txt     `key = value` lines: steps, outcome, reason, t_end, ...
 *   fixpoint.csv    the periodic gait `kick fixpoint` found
 * (names from io/paths.h).
 */
#ifndef KICK_RESULTS_H
#define KICK_RESULTS_H

#include <stddef.h>

#include "analysis/fixpoint.h"
#include "sim/params.h"
#include "lesson/lesson.h"
#include "sim/trajectory.h"

/* The header lines, exactly as docs/design.md fixes them. */
extern const char kick_steps_header[];
extern const char kick_trajectory_header[];

/* How a run was made, for summary.txt. */
struct kick_provenance {
    const char *version;       /* kick's version */
    const char *lesson_path;   /* the lesson file, as given on the command line */
    const char *lesson_sha256; /* its SHA-256, 64 hex digits (io/digest.h) */
    const char *run;           /* the run's name */
    const struct kick_params *settings; /* the run's settings as the lesson and --set
                                           gave them (before a start = fixpoint search
                                           moved the state onto the gait) */
    const char *start;         /* with start = fixpoint, how the run started
                                  (kick_start_describe: "fixpoint (...)", or "initial (no
                                  gait found: ...)"); NULL: no such line */
};

/* Writes the three files into DIR. The trajectory was sampled every
 * 1/ticks_per_frame of the frame clock (kick_samples_per_frame);
 * trajectory.csv keeps the frame clock and the events. summary.txt ends
 * with `settled` (analysis/settle.h), then how the run was made: kick's
 * version, the lesson's SHA-256 and every setting as `section.key = value`.
 * Returns 0, or -1 with a message. */
int kick_write_results(const char *dir, const struct kick_provenance *how,
                       const struct kick_params *p, const struct kick_trajectory *tr,
                       long ticks_per_frame, char *err, size_t errlen);

/* Writes fixpoint.csv into DIR, found at the settings P (its last column,
 * gait_settings_hash: kick_params_gait_hash). Returns 0, or -1 with a
 * message. */
int kick_write_fixpoint(const char *dir, const struct kick_fixpoint *fp,
                        const struct kick_params *p, char *err, size_t errlen);

/* The gait_settings_hash that fixpoint.csv's TEXT records into HEX; 0, or
 * -1 when it records none (a fixpoint.csv of an older kick). */
int kick_fixpoint_hash_of(const char *text, char hex[KICK_GAIT_HASH_LEN]);

#endif
