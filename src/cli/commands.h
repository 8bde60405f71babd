/* commands.h - the kick subcommands, one file each in cli/
 * (docs/design.md, "Command line (stable)"). main.c dispatches to them.
 *
 * Each takes the arguments after its command name (argv[0] is the first
 * argument, not the command) and returns the exit status: 0 success, 1 a
 * simulation, search, rendering or write failed, 2 bad usage or a bad
 * lesson file, 128 + signal number when interrupted.
 */
#ifndef KICK_CLI_COMMANDS_H
#define KICK_CLI_COMMANDS_H

/* kick run LESSON... [--run NAME] [--out DIR] [--no-pictures] [--set S.K=V]... */
int kick_cmd_run(int argc, char **argv);

/* kick check LESSON... */
int kick_cmd_check(int argc, char **argv);

/* kick fixpoint LESSON [--run NAME] [--out DIR] [--verbose] */
int kick_cmd_fixpoint(int argc, char **argv);

/* kick sweep LESSON [--sweep NAME] [--shard K/N] [--merge] [--jobs N] [--out DIR] */
int kick_cmd_sweep(int argc, char **argv);

/* kick keys [--markdown] */
int kick_cmd_keys(int argc, char **argv);

#endif
