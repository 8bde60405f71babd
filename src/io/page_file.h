/* page_file.h - what the page writers share: reading OUT without following
 * links, and writing a page atomically (io/page.c, io/page_index.c).
 *
 * Everything is read through folder descriptors opened with O_NOFOLLOW
 * below OUT, as outdir.c writes, so a symbolic link planted in OUT is
 * neither followed nor linked to. A page is written to a temporary file
 * beside it and renamed over it, so a failure leaves the earlier page.
 */
#ifndef KICK_IO_PAGE_FILE_H
#define KICK_IO_PAGE_FILE_H

#include <stddef.h>
#include <stdio.h>

#include "io/commit.h"
#include "io/outdir.h"

#define KICK_PAGE_NAME "index.html"  /* every page's file name */
#define KICK_PAGE_MAX_TEXT (4L << 20) /* bytes of a file the pages read back */

/* The real folder NAME in DIRFD (not a link), or -1 (also for NAME NULL,
 * as the next two: a name kick_page_view says is being removed). */
int kick_page_dir_at(int dirfd, const char *name);

/* 1 when NAME in DIRFD is a regular file (not a link). */
int kick_page_file_at(int dirfd, const char *name);

/* The whole of NAME in DIRFD, NUL-terminated (malloc'd), or NULL when it is
 * missing, not a regular file or longer than KICK_PAGE_MAX_TEXT. */
char *kick_page_read_at(int dirfd, const char *name);

/* OUT/<stem> (OUT may be a link: the user chose it; the stem's folder may
 * not), or -1 with a message. */
int kick_page_lesson_dir(const char *out_root, const char *stem, char *err, size_t errlen);

/* A page being written: a temporary file beside its final name. */
struct kick_page_file {
    int dirfd;                 /* the folder that holds the page (owned) */
    const char *name;          /* its final name (KICK_PAGE_NAME, or _begin_as's) */
    char tmp[64];              /* the temporary file's name in it */
    FILE *f;                   /* open on the temporary file */
    char shown[KICK_PATH_MAX]; /* the final path, for messages */
};

/* Starts DIRFD/index.html, taking DIRFD over (it is closed by commit, or
 * here on failure). SHOWN names the page in messages. 0, or -1. */
int kick_page_file_begin(int dirfd, const char *shown, struct kick_page_file *pf, char *err,
                         size_t errlen);

/* The same for the file NAME (a constant string) in DIRFD. */
int kick_page_file_begin_as(int dirfd, const char *name, const char *shown,
                            struct kick_page_file *pf, char *err, size_t errlen);

/* Closes the temporary file and renames it over the page. 0, or -1 with a
 * message (the temporary file is removed, the earlier page stays). */
int kick_page_file_commit(struct kick_page_file *pf, char *err, size_t errlen);

/* With a commit C: closes the temporary file and adds it to C, to go in
 * place as index.html of the folder LEVEL ("" for OUT, or the lesson's
 * stem) when C is applied; without (C NULL), kick_page_file_commit. 0, or
 * -1 with a message (the temporary file is then removed). DIRFD is closed
 * either way. */
int kick_page_file_stage(struct kick_page_file *pf, struct kick_commit *c, const char *level,
                         char *err, size_t errlen);

/* Where NAME of the folder LEVEL below OUT is read while C is being made
 * (kick_commit_view): NAME itself without a commit, NULL when C removes it. */
const char *kick_page_view(const struct kick_commit *c, const char *level, const char *name);

#endif
