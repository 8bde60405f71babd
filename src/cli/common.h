/* common.h - what every kick subcommand shares: exit statuses, --help,
 * usage errors, loading a lesson with its diagnostics, and the one flag a
 * SIGINT or SIGTERM sets (the only process-wide state besides the GL
 * context: a signal handler can reach nothing else). */
#ifndef KICK_CLI_COMMON_H
#define KICK_CLI_COMMON_H

#include <signal.h>
#include <stdio.h>

#include "io/paths.h"
#include "lesson/lesson.h"

enum { KICK_EXIT_OK = 0, KICK_EXIT_FAILED = 1, KICK_EXIT_USAGE = 2 };

/* The signal that asked kick to stop, 0 while none has. */
extern volatile sig_atomic_t kick_stop_signal;

/* Installs the SIGINT and SIGTERM handlers that set kick_stop_signal. */
void kick_cli_catch_signals(void);

/* 128 + the signal's number: the exit status of an interrupted command. */
int kick_cli_interrupted_status(void);

/* 1 when ARGV has --help or -h. */
int kick_cli_wants_help(int argc, char **argv);

/* Prints `kick: ` FMT (with ARG) and USAGE to stderr; returns KICK_EXIT_USAGE. */
int kick_cli_usage_error(const char *usage, const char *fmt, const char *arg);

#define KICK_CLI_MAX_JOBS 1024 /* --jobs N */

/* Reads option OPT's value V as a whole number lo..hi (lesson/integer.h)
 * into *out. 0, or the usage error printed with USAGE and KICK_EXIT_USAGE
 * returned ("--jobs needs a whole number from 1 to 1024, not `1abc`"). */
int kick_cli_int_option(const char *usage, const char *opt, const char *v, int lo, int hi,
                        int *out);

/* The --set SECTION.KEY=VALUE overrides of one command line. */
#define KICK_CLI_MAX_SETS 256 /* enough to give every setting of a summary.txt back */
struct kick_cli_sets {
    const char *set[KICK_CLI_MAX_SETS]; /* as given, "SECTION.KEY=VALUE" */
    size_t n;                           /* how many */
};

/* Adds V to S. 0, or -1 when there are too many. */
int kick_cli_add_set(struct kick_cli_sets *s, const char *v);

/* The command line's options, one table per command: each row names an
 * option and where its value goes, and kick_cli_parse reads argv by it. */
enum kick_cli_option_type {
    KICK_CLI_FLAG, /* --merge: *(int *)to = value */
    KICK_CLI_TEXT, /* --out DIR: *(const char **)to = DIR */
    KICK_CLI_INT,  /* --jobs N: a whole number lo..hi into *(int *)to */
    KICK_CLI_SET,  /* --set S.K=V: added to *(struct kick_cli_sets *)to */
    KICK_CLI_CALL  /* --shard K/N: read(USAGE, VALUE, to), 0 or the usage error's status */
};
struct kick_cli_option {
    const char *name; /* "--out" */
    void *to;
    int (*read)(const char *usage, const char *value, void *to); /* CALL */
    enum kick_cli_option_type type;
    int value;        /* FLAG: what it stores */
    int lo, hi;       /* INT: the range */
};

/* What a command takes besides its options: lesson files, at most MAX. */
struct kick_cli_words {
    const char **word; /* MAX of them */
    int max, n;
    const char *too_many; /* the usage error for one more (a format with one %s) */
};

/* Reads ARGV by the N options OPTS: an option's value is the next
 * argument; a word that starts with '-' (but "-" alone) and is no option is
 * an error, any other goes into WORDS. 0, or the usage error printed with
 * USAGE and KICK_EXIT_USAGE returned. */
int kick_cli_parse(const char *usage, const struct kick_cli_option *opts, size_t n, int argc,
                   char **argv, struct kick_cli_words *words);

/* Loads PATH with the overrides SETS (may be NULL), refusing run names and
 * lesson stems that io/paths.h reserves; no_pictures lifts the limits only
 * pictures need. Prints every diagnostic to stderr. 0, or -1 (L is empty). */
int kick_cli_load_lesson(const char *path, const struct kick_cli_sets *sets, int no_pictures,
                         int records,
                         struct kick_lesson *L);

/* Prints " NAME" for each of L's runs and a newline, after "the runs are:". */
void kick_cli_list_runs(FILE *to, const struct kick_lesson *L);

/* After the solver gave up on a run with settings P (each in its key's
 * range): says on stderr what to change, the settings far from the
 * walker's scale (kick_params_extremes) or, with none, the solver's own. */
void kick_cli_say_solver_fix(const struct kick_params *p);

/* After a failure: tells stderr that OUT/<folder>/ was left as it was, or
 * that there was none and nothing was written there. */
void kick_cli_say_kept(const char *out, const struct kick_folder *f);

/* After a command that changed OUT/<lesson>/ (fixpoint, sweep): brings an
 * existing lesson page up to date (io/page.h). Returns status, or
 * KICK_EXIT_FAILED when status was OK and the page could not be written. */
int kick_cli_refresh_page(const char *out, const struct kick_lesson *L, int status);

#endif
