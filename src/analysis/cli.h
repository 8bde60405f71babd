/* cli.h - the `kick fixpoint` and `kick sweep` commands (design.md, Command line).
 *
 * Each takes the arguments after its command name (argv[0] is the first
 * argument, not "fixpoint") and returns the exit status: 0 success, 1 the
 * search or a simulation failed (fixpoint: a gait was not found), 2 bad
 * usage or a bad lesson file, 128 + signal number when interrupted.
 */
#ifndef KICK_ANALYSIS_CLI_H
#define KICK_ANALYSIS_CLI_H

#include <stddef.h>

#include "analysis/sweep.h"
#include "lesson/params.h"

/* kick fixpoint LESSON [--run NAME] [--out DIR] [--verbose] */
int kick_cmd_fixpoint(int argc, char **argv);

/* kick sweep LESSON [--shard K/N] [--merge] [--jobs N] [--out DIR] */
int kick_cmd_sweep(int argc, char **argv);

#endif
