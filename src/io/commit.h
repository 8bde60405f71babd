/* commit.h - a command's outputs put in place together: all or none.
 *
 * `kick run` of a lesson makes its runs' folders, the side-by-side (slide/
 * and its videos), the lesson's page and the index of pages. Each is first
 * written whole under a temporary name beside its final place (a
 * kick_outdir folder, a page's temporary file, or a file in the commit's
 * staging folder); nothing is in place yet. kick_commit_apply then
 *   1. makes every new file durable before any of them is renamed: fsync of
 *      each file and folder when there are few, one syncfs of the file
 *      system when there are many (a lesson's thousands of frames, where an
 *      fsync each costs about 2 ms and syncfs writes the same data once), so
 *      a power loss after a rename cannot leave an empty file under a final
 *      name, as build tools and databases do;
 *   2. puts each in place in turn, exchanging it with the output it replaces
 *      (renameat2 RENAME_EXCHANGE; a plain rename where there was none) and
 *      moving aside each output to remove, the old ones waiting under the
 *      temporary names; when a step fails, every step before it is undone
 *      the same way, so the earlier outputs are back as they were;
 *   3. fsyncs the folders whose entries changed, and removes the old outputs.
 * Until the second step a failure, an interruption or a kill leaves every
 * earlier output as it was, and only temporaries: kick_commit_free removes
 * them, and after a kill -9 the next command that writes the same output
 * does (kick_outdir_clean_stale). A SIGINT during the renames only sets
 * kick's stop flag, so they finish: a lesson is committed whole or not at
 * all, and only a crash inside the second step can leave some outputs
 * replaced (each one whole) and others not.
 *
 * While the commit is being made, kick_commit_view says where a staged
 * output can be read, so the page is written from what OUT will hold.
 */
#ifndef KICK_IO_COMMIT_H
#define KICK_IO_COMMIT_H

#include <stddef.h>

#include "io/outdir.h"

#define KICK_COMMIT_MAX 48 /* outputs of one commit: 16 runs, the side-by-side, pages */

struct kick_commit_entry {
    int remove;             /* 1: the output at the final place is to be removed */
    struct kick_outdir od;  /* a folder (put) or, for a file, only parent_fd and names:
                               od.parent_fd the final place's folder (owned) */
    int from_fd;            /* put: the folder holding the new output (owned; may be
                               od.parent_fd's folder, then a second descriptor of it) */
    char from[128];         /* put: the new output's temporary name in from_fd */
    char level[64];         /* the final place's folder below OUT: "" for OUT itself, or
                               the lesson's stem */
    char view[256];         /* put: the new output's path from the final place's folder,
                               until applied */
    char aside[160];        /* where the old output waits in od.parent_fd while applying */
    int done;               /* applying: 0 not yet, 1 exchanged with the old one, 2 renamed
                               (there was none), 3 the old one moved aside (remove, or a
                               file system without RENAME_EXCHANGE, then also renamed) */
};

struct kick_commit {
    char out[KICK_PATH_MAX];          /* OUT */
    struct kick_commit_entry e[KICK_COMMIT_MAX];
    size_t n;
    struct kick_outdir stage;         /* the staging folder of single files (parent_fd -1:
                                         none) */
    char stage_level[64];             /* the folder below OUT it sits in */
    int synced_whole_fs;              /* the last apply used syncfs (for the benchmark) */
};

/* A new, empty commit for outputs below OUT (malloc'd: it is large). NULL
 * when out of memory. */
struct kick_commit *kick_commit_new(const char *out_root);

/* Adds the folder OD began (kick_outdir_begin) and filled: it goes in place
 * at apply. OD is taken over (its descriptor moves into the commit: do not
 * abort or commit it). LEVEL is the folder below OUT that holds it ("" or
 * the lesson stem). 0, or -1 with a message (OD is then aborted). */
int kick_commit_add_dir(struct kick_commit *c, struct kick_outdir *od, const char *level,
                        char *err, size_t errlen);

/* Adds the file FROM of folder FROM_FD, complete, to go in place as NAME in
 * folder TO_FD (the two descriptors are duplicated; may be one folder).
 * LEVEL as above, SHOWN the final path for messages. 0, or -1 with a message
 * (the file FROM is then removed). */
int kick_commit_add_file(struct kick_commit *c, int from_fd, const char *from, int to_fd,
                         const char *name, const char *level, const char *shown, char *err,
                         size_t errlen);

/* Adds the removal of OUT/dirs[0]/.../dirs[n-1] (a file or a folder with all
 * it holds; kick_outdir_remove's rules) when it is there; LEVEL as above.
 * 1 when added, 0 when there is nothing there, -1 with a message. */
int kick_commit_add_removal(struct kick_commit *c, const char *const *dirs, size_t n,
                            const char *level, char *err, size_t errlen);

/* The staging folder for single files of the commit that go in place in
 * OUT/<stem>/ (the side-by-side's videos): made on the first call, its path
 * into PATH (KICK_PATH_MAX bytes) and an open descriptor of it into *fd
 * (owned by the commit). Removed by apply and by free. 0, or -1 with a
 * message. */
int kick_commit_stage(struct kick_commit *c, const char *stem, char *path, int *fd,
                      char *err, size_t errlen);

/* Where NAME in the folder LEVEL below OUT is to be read before the commit
 * is applied: the staged output's path relative to that folder when one is
 * staged there, NULL when it is to be removed, NAME itself otherwise. */
const char *kick_commit_view(const struct kick_commit *c, const char *level, const char *name);

/* 1 when NAME in LEVEL is staged or to be removed. */
int kick_commit_has(const struct kick_commit *c, const char *level, const char *name);

/* Swaps the temporary folder into place, its files made durable first
 * (a commit of this one output). Returns 0, or -1 with a
 * message (the temporary folder is then removed and the old output stays). */
int kick_outdir_commit(struct kick_outdir *od, char *err, size_t errlen);

/* Puts everything in place (the three steps above). 0, or -1 with a message;
 * then nothing was replaced, and the temporaries are still there for
 * kick_commit_free to remove. */
int kick_commit_apply(struct kick_commit *c, char *err, size_t errlen);

/* Removes whatever temporaries the commit still holds (all of them when it
 * was not applied, and the folders kick_outdir_begin made for them if they
 * are empty) and frees it. NULL is fine. */
void kick_commit_free(struct kick_commit *c);

#endif
