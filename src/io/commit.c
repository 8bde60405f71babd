/* commit.c - outputs put in place together, all or none; see commit.h. */
#define _GNU_SOURCE /* renameat2, syncfs */
#include "io/commit.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifdef __EMSCRIPTEN__
/* emscripten's libc (the web build) has no renameat2 and no syncfs: as on a
 * file system without RENAME_EXCHANGE, the old output is moved aside first,
 * and every file is fsync'd. */
#define RENAME_EXCHANGE (1 << 1)
static int renameat2(int olddirfd, const char *oldpath, int newdirfd, const char *newpath,
                     unsigned flags)
{
    (void)olddirfd, (void)oldpath, (void)newdirfd, (void)newpath, (void)flags;
    errno = ENOSYS;
    return -1;
}
/* declared but not there: fsync each file instead */
#define syncfs(fd) fsync(fd)
#define FSYNC_EACH_MAX ((size_t)-2)
#endif

/* Files a commit fsyncs one by one; above this, one syncfs is cheaper. */
#ifndef FSYNC_EACH_MAX
#define FSYNC_EACH_MAX 64
#endif

struct kick_commit *kick_commit_new(const char *out_root)
{
    struct kick_commit *c = calloc(1, sizeof *c);
    if (!c)
        return NULL;
    snprintf(c->out, sizeof c->out, "%s", out_root);
    c->stage.parent_fd = -1;
    return c;
}

static struct kick_commit_entry *next_entry(struct kick_commit *c, const char *shown,
                                            char *err, size_t errlen)
{
    if (c->n == KICK_COMMIT_MAX) {
        snprintf(err, errlen, "%s: too many outputs in one commit (at most %d)", shown,
                 KICK_COMMIT_MAX);
        return NULL;
    }
    struct kick_commit_entry *e = &c->e[c->n];
    memset(e, 0, sizeof *e);
    e->od.parent_fd = e->from_fd = -1;
    return e;
}

int kick_commit_add_dir(struct kick_commit *c, struct kick_outdir *od, const char *level,
                        char *err, size_t errlen)
{
    struct kick_commit_entry *e = next_entry(c, od->final_path, err, errlen);
    const int from = e ? dup(od->parent_fd) : -1;
    if (!e || from < 0) {
        if (e)
            snprintf(err, errlen, "%s: %s", od->final_path, strerror(errno));
        kick_outdir_abort(od);
        return -1;
    }
    e->od = *od;
    od->parent_fd = -1; /* the commit's now */
    e->from_fd = from;
    snprintf(e->from, sizeof e->from, "%s", od->tmp_name);
    snprintf(e->view, sizeof e->view, "%s", od->tmp_name);
    snprintf(e->level, sizeof e->level, "%s", level);
    c->n++;
    return 0;
}

/* 1 when FD is the commit's staging folder. */
static int is_stage(const struct kick_commit *c, int fd)
{
    struct stat a, b;
    return c->stage.parent_fd >= 0 && fstat(fd, &a) == 0
           && fstatat(c->stage.parent_fd, c->stage.tmp_name, &b, AT_SYMLINK_NOFOLLOW) == 0
           && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

int kick_commit_add_file(struct kick_commit *c, int from_fd, const char *from, int to_fd,
                         const char *name, const char *level, const char *shown, char *err,
                         size_t errlen)
{
    struct kick_commit_entry *e = next_entry(c, shown, err, errlen);
    if (e) {
        e->from_fd = dup(from_fd);
        e->od.parent_fd = dup(to_fd);
    }
    if (!e || e->from_fd < 0 || e->od.parent_fd < 0) {
        if (e) {
            snprintf(err, errlen, "%s: %s", shown, strerror(errno));
            if (e->from_fd >= 0)
                close(e->from_fd);
            if (e->od.parent_fd >= 0)
                close(e->od.parent_fd);
        }
        unlinkat(from_fd, from, 0);
        return -1;
    }
    /* a file replaces only a file: never a folder or a link of the user's */
    struct stat st;
    if (fstatat(to_fd, name, &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: cannot put the new output in place: %s is there and is not "
                              "a file: remove it",
                 shown, S_ISDIR(st.st_mode) ? "a folder" : "something else");
        close(e->from_fd);
        close(e->od.parent_fd);
        unlinkat(from_fd, from, 0);
        return -1;
    }
    snprintf(e->from, sizeof e->from, "%s", from);
    snprintf(e->od.name, sizeof e->od.name, "%s", name);
    snprintf(e->od.final_path, sizeof e->od.final_path, "%s", shown);
    snprintf(e->level, sizeof e->level, "%s", level);
    /* from the final place's folder: the same folder, or the staging folder in it */
    if (is_stage(c, from_fd))
        snprintf(e->view, sizeof e->view, "%s/%s", c->stage.tmp_name, from);
    else
        snprintf(e->view, sizeof e->view, "%s", from);
    c->n++;
    return 0;
}

int kick_commit_add_removal(struct kick_commit *c, const char *const *dirs, size_t n,
                            const char *level, char *err, size_t errlen)
{
    if (kick_outdir_check_names(c->out, dirs, n, err, errlen))
        return -1;
    int root = open(c->out, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    int fd = root < 0 ? -1 : kick_outdir_open_below(root, dirs, n - 1);
    if (root >= 0)
        close(root);
    struct stat st;
    if (fd < 0 || fstatat(fd, dirs[n - 1], &st, AT_SYMLINK_NOFOLLOW) != 0) {
        if (fd >= 0)
            close(fd);
        return 0; /* not there: nothing to remove */
    }
    struct kick_commit_entry *e = next_entry(c, dirs[n - 1], err, errlen);
    if (!e) {
        close(fd);
        return -1;
    }
    e->remove = 1;
    e->od.parent_fd = fd;
    snprintf(e->od.name, sizeof e->od.name, "%s", dirs[n - 1]);
    char shown[KICK_PATH_MAX];
    size_t at = (size_t)snprintf(shown, sizeof shown, "%s", c->out);
    for (size_t i = 0; i < n && at < sizeof shown; i++)
        at += (size_t)snprintf(shown + at, sizeof shown - at, "/%s", dirs[i]);
    memcpy(e->od.final_path, shown, sizeof shown);
    snprintf(e->level, sizeof e->level, "%s", level);
    c->n++;
    return 1;
}

int kick_commit_stage(struct kick_commit *c, const char *stem, char *path, int *fd, char *err,
                      size_t errlen)
{
    if (c->stage.parent_fd < 0) {
        const char *dirs[2] = {stem, "stage"};
        if (kick_outdir_begin(c->out, dirs, 2, &c->stage, err, errlen))
            return -1;
        snprintf(c->stage_level, sizeof c->stage_level, "%s", stem);
    }
    *fd = openat(c->stage.parent_fd, c->stage.tmp_name,
                 O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (*fd < 0) {
        snprintf(err, errlen, "%s: %s", c->stage.tmp_path, strerror(errno));
        return -1;
    }
    snprintf(path, KICK_PATH_MAX, "%s", c->stage.tmp_path);
    return 0;
}

static const struct kick_commit_entry *find(const struct kick_commit *c, const char *level,
                                            const char *name)
{
    for (size_t i = c->n; i-- > 0;)
        if (!strcmp(c->e[i].level, level) && !strcmp(c->e[i].od.name, name))
            return &c->e[i];
    return NULL;
}

const char *kick_commit_view(const struct kick_commit *c, const char *level, const char *name)
{
    const struct kick_commit_entry *e = c ? find(c, level, name) : NULL;
    if (!e)
        return name;
    return e->remove ? NULL : e->view;
}

int kick_commit_has(const struct kick_commit *c, const char *level, const char *name)
{
    return c && find(c, level, name) != NULL;
}

/* ---- durable before renamed --------------------------------------------- */

/* Regular files in NAME of DIRFD (NAME itself when it is one), at most
 * LIMIT + 1 counted. */
static size_t count_files(int dirfd, const char *name, size_t limit)
{
    struct stat st;
    if (fstatat(dirfd, name, &st, AT_SYMLINK_NOFOLLOW) != 0)
        return 0;
    if (S_ISREG(st.st_mode))
        return 1;
    if (!S_ISDIR(st.st_mode))
        return 0;
    int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
    if (!d) {
        if (fd >= 0)
            close(fd);
        return 0;
    }
    size_t n = 0;
    const struct dirent *e;
    while (n <= limit && (e = readdir(d)))
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n += count_files(fd, e->d_name, limit - n);
    closedir(d);
    return n;
}

/* fsync of NAME in DIRFD and, for a folder, of everything in it. 0, or -1. */
static int fsync_tree(int dirfd, const char *name)
{
    int fd = openat(dirfd, name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return -1;
    struct stat st;
    int rc = fstat(fd, &st);
    if (rc == 0 && S_ISDIR(st.st_mode)) {
        DIR *d = fdopendir(dup(fd));
        const struct dirent *e;
        while (rc == 0 && d && (e = readdir(d)))
            if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
                rc = fsync_tree(fd, e->d_name);
        if (d)
            closedir(d);
    }
    if (rc == 0 && (S_ISDIR(st.st_mode) || S_ISREG(st.st_mode)))
        rc = fsync(fd);
    close(fd);
    return rc;
}

/* Step 1: every staged output on disk. */
static int make_durable(struct kick_commit *c, char *err, size_t errlen)
{
    size_t files = 0;
    for (size_t i = 0; i < c->n && files <= FSYNC_EACH_MAX; i++)
        if (!c->e[i].remove)
            files += count_files(c->e[i].from_fd, c->e[i].from, FSYNC_EACH_MAX - files);
    c->synced_whole_fs = files > FSYNC_EACH_MAX;
    for (size_t i = 0; i < c->n; i++) {
        const struct kick_commit_entry *e = &c->e[i];
        if (e->remove)
            continue;
        const int rc = c->synced_whole_fs ? syncfs(e->from_fd) : fsync_tree(e->from_fd, e->from);
        if (rc != 0) {
            snprintf(err, errlen, "%s: cannot make it durable before it goes in place: %s",
                     e->od.final_path, strerror(errno));
            return -1;
        }
        if (c->synced_whole_fs)
            break; /* the whole file system, once */
    }
    return 0;
}

/* ---- in place, or back ---------------------------------------------------- */

static int step(struct kick_commit_entry *e)
{
    const int to = e->od.parent_fd;
    if (e->remove) {
        snprintf(e->aside, sizeof e->aside, ".%s.tmp-%ld-removed", e->od.name, (long)getpid());
        if (renameat(to, e->od.name, to, e->aside) == 0) {
            e->done = 3;
            return 0;
        }
        return errno == ENOENT ? 0 : -1; /* gone meanwhile: nothing to remove */
    }
    if (renameat2(e->from_fd, e->from, to, e->od.name, RENAME_EXCHANGE) == 0) {
        e->done = 1; /* the old output now sits under the temporary name */
        return 0;
    }
    if (errno == ENOENT && renameat(e->from_fd, e->from, to, e->od.name) == 0) {
        e->done = 2;
        return 0;
    }
    if (errno != EINVAL && errno != ENOSYS)
        return -1;
    /* a file system without RENAME_EXCHANGE: move the old one aside first */
    snprintf(e->aside, sizeof e->aside, ".%s.tmp-%ld-old", e->od.name, (long)getpid());
    if (renameat(to, e->od.name, to, e->aside) != 0) {
        if (errno != ENOENT || renameat(e->from_fd, e->from, to, e->od.name) != 0)
            return -1;
        e->done = 2; /* there was none */
        return 0;
    }
    if (renameat(e->from_fd, e->from, to, e->od.name) != 0) {
        const int saved = errno;
        renameat(to, e->aside, to, e->od.name);
        errno = saved;
        return -1;
    }
    e->done = 3;
    return 0;
}

static void undo(struct kick_commit_entry *e)
{
    const int to = e->od.parent_fd;
    switch (e->done) {
    case 1:
        renameat2(e->from_fd, e->from, to, e->od.name, RENAME_EXCHANGE);
        break;
    case 2:
        renameat(to, e->od.name, e->from_fd, e->from);
        break;
    case 3:
        if (!e->remove)
            renameat(to, e->od.name, e->from_fd, e->from);
        renameat(to, e->aside, to, e->od.name);
        break;
    default:
        break;
    }
    e->done = 0;
}

/* Closes an entry's descriptors once its temporaries are dealt with. */
static void close_entry(struct kick_commit_entry *e)
{
    if (e->from_fd >= 0)
        close(e->from_fd);
    if (e->od.parent_fd >= 0)
        close(e->od.parent_fd);
    e->from_fd = e->od.parent_fd = -1;
}

int kick_commit_apply(struct kick_commit *c, char *err, size_t errlen)
{
    if (make_durable(c, err, errlen))
        return -1;
    for (size_t i = 0; i < c->n; i++) {
        if (step(&c->e[i]) == 0)
            continue;
        const int saved = errno;
        snprintf(err, errlen, "%s: cannot put the new output in place: %s",
                 c->e[i].od.final_path, strerror(saved));
        while (i-- > 0)
            undo(&c->e[i]);
        return -1;
    }
    /* step 3: the renames durable, then the old outputs gone */
    for (size_t i = 0; i < c->n; i++) {
        struct kick_commit_entry *e = &c->e[i];
        fsync(e->od.parent_fd);
        if (e->done == 1)
            kick_outdir_remove_tree(e->from_fd, e->from);
        else if (e->done == 3)
            kick_outdir_remove_tree(e->od.parent_fd, e->aside);
        close_entry(e);
    }
    int root = c->out[0] ? open(c->out, O_RDONLY | O_DIRECTORY | O_CLOEXEC) : -1;
    if (root >= 0) {
        fsync(root); /* a lesson folder made now */
        close(root);
    }
    c->n = 0;
    return 0;
}

int kick_outdir_commit(struct kick_outdir *od, char *err, size_t errlen)
{
    struct kick_commit *c = kick_commit_new("");
    if (!c) {
        snprintf(err, errlen, "%s: out of memory", od->final_path);
        kick_outdir_abort(od);
        return -1;
    }
    int rc = kick_commit_add_dir(c, od, "", err, errlen);
    if (rc == 0)
        rc = kick_commit_apply(c, err, errlen);
    kick_commit_free(c);
    return rc;
}

void kick_commit_free(struct kick_commit *c)
{
    if (!c)
        return;
    /* the staging folder, then the latest first: the folders kick_outdir_begin
     * made are removed once they are empty */
    kick_outdir_abort(&c->stage);
    for (size_t i = c->n; i-- > 0;) {
        struct kick_commit_entry *e = &c->e[i];
        if (e->remove) {
            close_entry(e);
        } else if (e->od.tmp_name[0]) { /* a folder: its temporary and the folders made */
            close(e->from_fd);
            e->from_fd = -1;
            kick_outdir_abort(&e->od);
        } else {
            unlinkat(e->from_fd, e->from, 0);
            close_entry(e);
        }
    }
    free(c);
}
