/* parse.h - what the two passes of the lesson parser share (lesson/ only):
 * parse.c reads the lines, sections and keys into entries (pass 1),
 * build.c turns the entries into settings, runs, sweeps and suggested
 * edits (pass 2, kick_parse_build). */
#ifndef KICK_LESSON_PARSE_H
#define KICK_LESSON_PARSE_H

#include <stdarg.h>
#include <stdio.h>

#include "lesson/lesson.h"

#define ERR_LEN 1024
#define QUOTE_MAX 60 /* bytes of a bad line quoted in its message */


/* Scope of the entries of sweep k (runs are k >= 0, the lesson's sections -1). */
#define SWEEP_SCOPE(k) (-2 - (int)(k))

/* One `key = value` line (with its continuation lines), kept until pass 2. */
struct entry {
    int scope;        /* -1: a section of the lesson; k >= 0: run k; SWEEP_SCOPE(k): sweep k */
    char section[16]; /* the key's own section: "model", ..., "run" */
    char key[32];
    char *value;      /* continuation lines joined with "\n" */
    int line;
    int *lines;       /* the line of each of value's lines (n_lines of them) */
    size_t n_lines;
    int type;         /* enum kick_key_type */
};

enum section_kind {
    SEC_NONE,   /* before the first header */
    SEC_IGNORE, /* a bad header: its keys are not checked (it was reported) */
    SEC_BASE,   /* [lesson], [model], ..., [sweep] */
    SEC_RUN
};

struct run_info {
    char name[KICK_NAME_MAX];
    int line;
};

struct parser {
    FILE *f;
    const char *path;
    const struct kick_load_options *opts; /* never NULL */
    struct kick_diags *diags;
    int errors;

    /* the line the INI reader is working on */
    int lineno;
    char *raw;        /* a copy of it, as read */
    size_t raw_cap;
    int handled;      /* the reader called the handler for it */
    int too_long;     /* reported, and handed over as a blank line */
    int finished;     /* finish_line has looked at it */
    int content;      /* lines that are neither blank nor comments */

    /* where we are */
    enum section_kind kind;
    const char *section; /* SEC_BASE: a name of sections[] */
    int run;             /* SEC_RUN: index into runs */
    int have_prev;       /* the reader has a previous key, so indented lines continue it */
    int last_entry;      /* the entry continuation lines extend, -1: none */
    int last_line;       /* the line of the key they continue */

    struct entry *entries;
    size_t n_entries, cap_entries;
    struct run_info runs[KICK_MAX_RUNS];
    size_t n_runs;
    struct run_info sweeps[KICK_MAX_SWEEPS]; /* [sweep] ("" name) and [sweep NAME] */
    size_t n_sweeps;
    int sweep;           /* SEC_BASE "sweep": index into sweeps */
    int out_of_memory;
};

/* Adds a diagnostic at LINE of the file and counts the error. */
__attribute__((format(printf, 3, 4))) static inline void report(struct parser *ps, int line,
                                                         const char *fmt, ...)
{
    char m[ERR_LEN + 256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m, sizeof m, fmt, ap);
    va_end(ap);
    kick_diags_add(ps->diags, ps->path, line, "%s", m);
    ps->errors++;
}

/* Applies the entries of SCOPE to p; returns how many failed. */
int kick_parse_apply(struct parser *ps, int scope, struct kick_params *p);

/* Pass 2: the entries of PS into L (settings, runs, sweeps, tries). */
void kick_parse_build(struct parser *ps, struct kick_lesson *l);

#endif
