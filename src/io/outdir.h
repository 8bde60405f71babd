/* outdir.h - output folders that appear whole or not at all.
 *
 * A run's results go to OUT/<lesson stem>/<run name>/. They are written into
 * a fresh temporary folder beside the final one and swapped into place at
 * the end (renameat2 RENAME_EXCHANGE, then the old folder is removed), so a
 * failed or interrupted run leaves the previous output exactly as it was;
 * several such folders and files go in place together through a commit
 * (io/commit.h), which also makes them durable first. Beginning a folder
 * removes the temporaries of the same name that a killed kick left.
 *
 * Only OUT itself is taken as given (it is the user's choice on the command
 * line), and even it may not climb through "..". Every folder below it is opened relative to its parent with
 * O_NOFOLLOW, and names must be plain (no '/', no "..", not starting with
 * '.'), so neither a lesson file nor a symbolic link planted inside OUT can
 * make kick write anywhere else.
 */
#ifndef KICK_OUTDIR_H
#define KICK_OUTDIR_H

#include <stddef.h>

#define KICK_PATH_MAX 4096

struct kick_outdir {
    int parent_fd;              /* the folder that will hold the result */
    char name[64];              /* final name inside parent (a safe name) */
    char tmp_name[128];         /* temporary name inside parent */
    char tmp_path[KICK_PATH_MAX]; /* a path to write the files into */
    char final_path[KICK_PATH_MAX]; /* for messages */
    size_t made_from;           /* the parents of final_path whose paths are at least
                                   this long were made by kick_outdir_begin; abort
                                   removes them again when empty. 0: none made */
};

/* 1 when NAME can be a folder name kick creates (letters, digits, - _ .,
 * not starting with '.', no "..", 1..63 bytes). */
int kick_safe_name(const char *name);

/* Creates OUT (and its parents) if needed, then OUT/dirs[0]/.../dirs[n-2]
 * as real folders, and a temporary folder for the final OUT/.../dirs[n-1].
 * Returns 0, or -1 with a message. */
int kick_outdir_begin(const char *out_root, const char *const *dirs, size_t n,
                      struct kick_outdir *od, char *err, size_t errlen);

/* Carries FILE of the output being replaced over into the new one (a hard
 * link), when the new one does not write it itself: `kick run` keeps the
 * fixpoint.csv that `kick fixpoint` wrote beside its results. 0 when done
 * or when there is no such file, -1 otherwise. */
int kick_outdir_keep_file(const struct kick_outdir *od, const char *file);

/* Carries everything of the output being replaced over into the new one
 * except SKIP (hard links; folders recreated), for a command that writes one
 * file into another command's folder: `kick fixpoint` keeps what `kick run`
 * wrote beside its fixpoint.csv. 0 when done or when there is no old
 * output, -1 otherwise. */
int kick_outdir_keep_all_but(const struct kick_outdir *od, const char *skip);

/* Fills the temporary folder with hard links to every file of FROM, a real
 * folder given by its names below the folder that will hold the result
 * (from[0]/.../from[n-1]; folders inside it are recreated, symbolic links
 * neither followed nor kept): for an output that is another one's files
 * again, as a lesson's side-by-side of one run is that run's slide/. 0, or
 * -1 with errno set, when the temporary folder may hold some of the links. */
int kick_outdir_link_from(const struct kick_outdir *od, const char *const *from, size_t n);

/* Makes the file OUT/dirs[0]/.../dirs[n-1] a hard link to the file
 * OUT/dirs[0]/.../dirs[n-2]/from[0]/.../from[nfrom-1] (the side-by-side's
 * slide.mp4 of one run is that run's), replacing what was there in one
 * step: linked under a temporary name, then renamed over it. The rules of
 * kick_outdir_begin hold. 0, or -1 with a message (nothing was replaced). */
int kick_outdir_link_file(const char *out_root, const char *const *dirs, size_t n,
                          const char *const *from, size_t nfrom, char *err, size_t errlen);

/* (kick_outdir_commit, which swaps it into place, is in io/commit.h.) */

/* Removes OUT/dirs[0]/.../dirs[n-1], a file or a folder with all it holds,
 * when it is there: an earlier output that no longer matches the outputs
 * beside it (the lesson's side-by-side, once one of its runs is replaced).
 * The rules of kick_outdir_begin hold: OUT may not climb through "..", the
 * names must be plain, and no symbolic link below OUT is followed (a link
 * in the last place is itself removed). A folder is first renamed out of
 * the way, so it is gone at once even while its files are removed. Returns
 * 1 when something was removed, 0 when nothing was there, -1 with a message. */
int kick_outdir_remove(const char *out_root, const char *const *dirs, size_t n, char *err,
                       size_t errlen);

/* Throws the temporary folder away, and the folders above it that
 * kick_outdir_begin made if they are empty; the old output stays. */
void kick_outdir_abort(struct kick_outdir *od);

/* ---- temporaries ----
 * Every temporary kick makes below OUT is named `.NAME.tmp-PID-...` (or
 * `.NAME.tmp-PID`), NAME the final name it stands for and PID the process
 * that made it, so that one left by a killed process (kill -9, a power cut)
 * can be told apart and removed. */

/* The PID in ENTRY when it is a temporary of NAME (of any name when NAME is
 * NULL), else -1. */
long kick_outdir_tmp_pid(const char *entry, const char *name);

/* What a clean-up removed, for the message. */
struct kick_stale {
    int count;          /* temporaries removed */
    long pid;           /* the process of the first */
    char first[160];    /* the first one's name */
};

/* Removes from folder DIRFD every temporary of NAME (of any name when NAME
 * is NULL, but never one of a name SKIP says to keep) whose process is no
 * longer running on this machine, with all it holds; adds them to *st. A
 * temporary of a running process (this one, or another kick writing now)
 * is left alone. */
void kick_outdir_clean_stale(int dirfd, const char *name, int (*skip)(const char *name),
                             struct kick_stale *st);

/* ---- for io/commit.c ---- */

/* Removes NAME in DIRFD, a file or a folder with all it holds, following no
 * symbolic link. */
void kick_outdir_remove_tree(int dirfd, const char *name);

/* The real folder names[0]/.../names[n-1] below folder FD (FD itself,
 * duplicated, when n is 0), following no symbolic link. -1 with errno set. */
int kick_outdir_open_below(int fd, const char *const *names, size_t n);

/* 0 when OUT may be written below (it does not climb through "..") and
 * every name of DIRS is plain (kick_safe_name); else -1 with a message. */
int kick_outdir_check_names(const char *out_root, const char *const *dirs, size_t n,
                            char *err, size_t errlen);

#endif
