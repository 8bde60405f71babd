/* sweep_files.h - a sweep's files: sweep.csv and the shards (formats in
 * analysis/sweep.h, names in io/paths.h). */
#ifndef KICK_SWEEP_FILES_H
#define KICK_SWEEP_FILES_H

#include <signal.h>
#include <stddef.h>

#include "analysis/sweep.h"

/* Writes sweep.csv (every cell) into DIR, or, with shards > 1, shard K's
 * file sweep-K-of-N.csv. Returns 0, or -1 with a message. */
int kick_write_sweep_csv(const char *dir, const struct kick_sweep_result *r, int shard,
                         int shards, char *err, size_t errlen);

/* Reads every shard of sweep SWEEP ("" for the plain [sweep]) of lesson
 * STEM below OUT into r (prepared for the same sweep): checks that all N
 * are there (N at most KICK_SWEEP_MAX_SHARDS, as --shard takes it: a
 * folder named for a larger split is refused, not looked through), computed
 * from the same settings and grid, and that every cell is in exactly one.
 * Stops early once *stop is set (may be NULL). Returns 0 (N in *shards),
 * or -1 with a message. */
int kick_read_sweep_shards(const char *out, const char *stem, const char *sweep,
                           struct kick_sweep_result *r, int *shards,
                           volatile sig_atomic_t *stop, char *err, size_t errlen);

#endif
