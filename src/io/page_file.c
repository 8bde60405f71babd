/* page_file.c - reading OUT and writing pages for the page writers; see
 * page_file.h. */
#include "io/page_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int kick_page_dir_at(int dirfd, const char *name)
{
    if (!name)
        return -1;
    return openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
}

/* 1 when NAME in DIRFD is a regular file (not a link). */
int kick_page_file_at(int dirfd, const char *name)
{
    struct stat st;
    return name && fstatat(dirfd, name, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISREG(st.st_mode);
}

/* The whole of NAME in DIRFD, NUL-terminated (malloc'd), or NULL when it is
 * missing, not a regular file or longer than KICK_PAGE_MAX_TEXT. */
char *kick_page_read_at(int dirfd, const char *name)
{
    int fd = name ? openat(dirfd, name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC) : -1;
    if (fd < 0)
        return NULL;
    struct stat st;
    char *text = NULL;
    if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size < KICK_PAGE_MAX_TEXT) {
        text = malloc((size_t)st.st_size + 1);
        size_t got = 0;
        while (text && got < (size_t)st.st_size) {
            ssize_t r = read(fd, text + got, (size_t)st.st_size - got);
            if (r <= 0)
                break;
            got += (size_t)r;
        }
        if (text)
            text[got] = '\0';
    }
    close(fd);
    return text;
}

int kick_page_lesson_dir(const char *out_root, const char *stem, char *err, size_t errlen)
{
    if (!kick_safe_name(stem)) {
        snprintf(err, errlen, "`%s` cannot be a folder name", stem);
        return -1;
    }
    int out_fd = open(out_root, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (out_fd < 0) {
        snprintf(err, errlen, "%s: cannot open the output folder: %s", out_root, strerror(errno));
        return -1;
    }
    int fd = kick_page_dir_at(out_fd, stem);
    if (fd < 0)
        snprintf(err, errlen, "%s/%s: not a folder kick can write its page into: %s", out_root,
                 stem, strerror(errno));
    close(out_fd);
    return fd;
}

int kick_page_file_begin(int dirfd, const char *shown, struct kick_page_file *pf, char *err,
                         size_t errlen)
{
    return kick_page_file_begin_as(dirfd, KICK_PAGE_NAME, shown, pf, err, errlen);
}

int kick_page_file_begin_as(int dirfd, const char *name, const char *shown,
                            struct kick_page_file *pf, char *err, size_t errlen)
{
    pf->dirfd = dirfd;
    pf->name = name;
    pf->f = NULL;
    snprintf(pf->shown, sizeof pf->shown, "%s", shown);
    int fd = -1;
    for (int attempt = 0; attempt < 100 && fd < 0; attempt++) {
        snprintf(pf->tmp, sizeof pf->tmp, ".%s.tmp-%ld-%d", name, (long)getpid(), attempt);
        fd = openat(dirfd, pf->tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST)
            break;
    }
    if (fd >= 0)
        pf->f = fdopen(fd, "w");
    if (!pf->f) {
        snprintf(err, errlen, "%s: cannot write a temporary file beside it: %s", shown,
                 strerror(errno));
        if (fd >= 0) {
            close(fd);
            unlinkat(dirfd, pf->tmp, 0);
        }
        close(dirfd);
        return -1;
    }
    return 0;
}

/* Closes the temporary file, its bytes on disk first (a power loss after
 * the rename cannot leave an empty page). 0, or -1 with a message (the
 * temporary file is then removed and DIRFD closed). */
static int page_file_close(struct kick_page_file *pf, char *err, size_t errlen)
{
    int bad = fflush(pf->f) != 0 || ferror(pf->f) || fsync(fileno(pf->f)) != 0;
    if (fclose(pf->f) || bad) {
        snprintf(err, errlen, "%s: write failed: %s", pf->shown, strerror(errno));
        unlinkat(pf->dirfd, pf->tmp, 0);
        close(pf->dirfd);
        return -1;
    }
    return 0;
}

int kick_page_file_commit(struct kick_page_file *pf, char *err, size_t errlen)
{
    if (page_file_close(pf, err, errlen))
        return -1;
    if (renameat(pf->dirfd, pf->tmp, pf->dirfd, pf->name)) {
        snprintf(err, errlen, "%s: cannot put the page in place: %s", pf->shown, strerror(errno));
        unlinkat(pf->dirfd, pf->tmp, 0);
        close(pf->dirfd);
        return -1;
    }
    fsync(pf->dirfd); /* the rename itself */
    close(pf->dirfd);
    return 0;
}

int kick_page_file_stage(struct kick_page_file *pf, struct kick_commit *c, const char *level,
                         char *err, size_t errlen)
{
    if (!c)
        return kick_page_file_commit(pf, err, errlen);
    if (page_file_close(pf, err, errlen))
        return -1;
    struct stat st;
    if (fstatat(pf->dirfd, pf->name, &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(st.st_mode)) {
        snprintf(err, errlen, "%s: cannot put the page in place: %s is there, not a file: "
                              "remove it",
                 pf->shown, S_ISDIR(st.st_mode) ? "a folder" : "something else");
        unlinkat(pf->dirfd, pf->tmp, 0);
        close(pf->dirfd);
        return -1;
    }
    int rc = kick_commit_add_file(c, pf->dirfd, pf->tmp, pf->dirfd, pf->name, level,
                                  pf->shown, err, errlen);
    close(pf->dirfd);
    return rc;
}

const char *kick_page_view(const struct kick_commit *c, const char *level, const char *name)
{
    return c ? kick_commit_view(c, level, name) : name;
}
