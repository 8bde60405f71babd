/* fuzz_shard.h - what the shard reader's harness (fuzz_shard.c) shares with
 * its regression test: the sweep it reads into, and how an input's first
 * two bytes choose the start mode and the shard. */
#ifndef KICK_TESTS_FUZZ_SHARD_H
#define KICK_TESTS_FUZZ_SHARD_H

#include <stdint.h>

#include "analysis/sweep.h"

/* The harness's sweep with start mode MODE (0 initial, 1 continue, 2
 * fixpoint) into r; 0, or -1. Free with kick_sweep_result_free. */
int kick_fuzz_shard_prepare(int mode, struct kick_sweep_result *r);

/* The settings its cells start from. */
const struct kick_params *kick_fuzz_shard_base(void);

/* MODE, K and N of an input (at least two bytes). */
void kick_fuzz_shard_split(const uint8_t *data, int *mode, int *k, int *n);

#endif
