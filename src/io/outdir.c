/* outdir.c - atomic output folders; see outdir.h. */
#include "io/outdir.h"

#include "lesson/integer.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int kick_safe_name(const char *name)
{
    size_t n = strlen(name);
    if (n == 0 || n > 63 || name[0] == '.' || strstr(name, ".."))
        return 0;
    for (size_t i = 0; i < n; i++) {
        char c = name[i];
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')
              || c == '-' || c == '_' || c == '.'))
            return 0;
    }
    return 1;
}

/* The PID of ENTRY when it is a temporary `.NAME.tmp-PID[-...]` (the last
 * ".tmp-" a number follows), NAME's length into *name_len; else -1. */
static long tmp_of(const char *entry, size_t *name_len)
{
    if (entry[0] != '.')
        return -1;
    const char *t = NULL;
    for (const char *p = entry + 2; (p = strstr(p, ".tmp-")); p++)
        if (p[5] >= '0' && p[5] <= '9')
            t = p;
    if (!t)
        return -1;
    const char *at = t + 5;
    const size_t digits = strspn(at, "0123456789");
    long long pid;
    if ((at[digits] != '\0' && at[digits] != '-')
        || kick_int_parse_n(at, digits, 1, LONG_MAX, &pid) != KICK_INT_OK)
        return -1;
    *name_len = (size_t)(t - entry - 1);
    return (long)pid;
}

long kick_outdir_tmp_pid(const char *entry, const char *name)
{
    size_t len;
    const long pid = tmp_of(entry, &len);
    if (pid < 0 || (name && (strlen(name) != len || strncmp(entry + 1, name, len) != 0)))
        return -1;
    return pid;
}

/* 1 when process PID is running on this machine (or may be: one of another
 * user's, or this very process). */
static int running(long pid)
{
    if (pid == (long)getpid())
        return 1;
    return kill((pid_t)pid, 0) == 0 || errno != ESRCH;
}

void kick_outdir_clean_stale(int dirfd, const char *name, int (*skip)(const char *name),
                             struct kick_stale *st)
{
    DIR *d = fdopendir(dup(dirfd));
    if (!d)
        return;
    /* names first, removal after: readdir and unlinking do not mix */
    char (*found)[256] = NULL;
    size_t n = 0, cap = 0;
    const struct dirent *e;
    while ((e = readdir(d))) {
        const long pid = kick_outdir_tmp_pid(e->d_name, name);
        if (pid < 0 || running(pid))
            continue;
        if (skip) {
            size_t len;
            char stands_for[256];
            tmp_of(e->d_name, &len);
            snprintf(stands_for, sizeof stands_for, "%.*s", (int)len, e->d_name + 1);
            if (skip(stands_for))
                continue;
        }
        if (n == cap) {
            const size_t ncap = cap ? 2 * cap : 8;
            char (*g)[256] = realloc(found, ncap * sizeof *g);
            if (!g)
                break;
            found = g;
            cap = ncap;
        }
        memcpy(found[n++], e->d_name, strlen(e->d_name) + 1);
    }
    closedir(d);
    for (size_t i = 0; i < n; i++) {
        kick_outdir_remove_tree(dirfd, found[i]);
        if (st && st->count++ == 0) {
            st->pid = kick_outdir_tmp_pid(found[i], NULL);
            snprintf(st->first, sizeof st->first, "%s", found[i]);
        }
    }
    free(found);
}

/* 1 when PATH has a ".." component. */
static int climbs(const char *path)
{
    for (const char *p = path; (p = strstr(p, "..")); p += 2)
        if ((p == path || p[-1] == '/') && (p[2] == '\0' || p[2] == '/'))
            return 1;
    return 0;
}

/* mkdir -p for the user's output root (symlinks allowed: the user chose it).
 * *made is set to the length of the path's first folder that had to be
 * made (0: none). */
static int make_root(const char *path, size_t *made, char *err, size_t errlen)
{
    *made = 0;
    char buf[KICK_PATH_MAX];
    if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf) {
        snprintf(err, errlen, "%s: the path is too long", path);
        return -1;
    }
    for (char *p = buf + 1; *p; p++) {
        if (*p != '/')
            continue;
        *p = '\0';
        if (mkdir(buf, 0777) == 0) {
            if (!*made)
                *made = strlen(buf);
        } else if (errno != EEXIST) {
            snprintf(err, errlen, "%s: cannot create the folder: %s", buf, strerror(errno));
            return -1;
        }
        *p = '/';
    }
    if (mkdir(buf, 0777) == 0) {
        if (!*made)
            *made = strlen(buf);
    } else if (errno != EEXIST) {
        snprintf(err, errlen, "%s: cannot create the output folder: %s", buf, strerror(errno));
        return -1;
    }
    return 0;
}

/* Opens (creating if needed, then setting *made) the real folder NAME
 * inside dirfd. */
static int open_subdir(int dirfd, const char *name, const char *shown, int *made, char *err,
                       size_t errlen)
{
    *made = mkdirat(dirfd, name, 0777) == 0;
    if (!*made && errno != EEXIST) {
        snprintf(err, errlen, "%s: cannot create the folder: %s", shown, strerror(errno));
        return -1;
    }
    int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        struct stat st;
        if (fstatat(dirfd, name, &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode))
            snprintf(err, errlen,
                     "%s is a symbolic link: kick writes only into real folders inside "
                     "the output folder; remove the link", shown);
        else
            snprintf(err, errlen, "%s: not a folder kick can write into: %s", shown,
                     strerror(errno));
        return -1;
    }
    return fd;
}

void kick_outdir_remove_tree(int dirfd, const char *name)
{
    if (unlinkat(dirfd, name, 0) == 0 || (errno != EISDIR && errno != EPERM))
        return; /* a file (or a link), or nothing there */
    int fd = openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd >= 0) {
        DIR *d = fdopendir(fd);
        if (d) {
            struct dirent *e;
            while ((e = readdir(d))) {
                if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
                    continue;
                if (unlinkat(fd, e->d_name, 0) && (errno == EISDIR || errno == EPERM))
                    kick_outdir_remove_tree(fd, e->d_name);
            }
            closedir(d); /* closes fd */
        } else {
            close(fd);
        }
    }
    unlinkat(dirfd, name, AT_REMOVEDIR);
}

/* Removes the empty folders above final_path that begin made, deepest
 * first (a folder that holds anything stays). */
static void remove_made(const struct kick_outdir *od)
{
    if (!od->made_from)
        return;
    char path[KICK_PATH_MAX];
    snprintf(path, sizeof path, "%s", od->final_path);
    for (char *slash = strrchr(path, '/'); slash && (size_t)(slash - path) >= od->made_from;
         slash = strrchr(path, '/')) {
        *slash = '\0';
        if (rmdir(path) != 0)
            return;
    }
}

int kick_outdir_check_names(const char *out_root, const char *const *dirs, size_t n,
                            char *err, size_t errlen)
{
    if (n == 0) {
        snprintf(err, errlen, "internal error: no output folder named");
        return -1;
    }
    for (size_t i = 0; i < n; i++)
        if (!kick_safe_name(dirs[i])) {
            snprintf(err, errlen,
                     "`%s` cannot be a folder name: use letters, digits, '-', '_' and "
                     "'.', not starting with '.' and without \"..\"", dirs[i]);
            return -1;
        }
    if (climbs(out_root)) {
        snprintf(err, errlen,
                 "%s: the output folder must not go up through \"..\"; name it "
                 "directly (an absolute path is fine)", out_root);
        return -1;
    }
    return 0;
}

int kick_outdir_begin(const char *out_root, const char *const *dirs, size_t n,
                      struct kick_outdir *od, char *err, size_t errlen)
{
    memset(od, 0, sizeof *od);
    od->parent_fd = -1;
    if (kick_outdir_check_names(out_root, dirs, n, err, errlen))
        return -1;
    size_t made_root;
    if (make_root(out_root, &made_root, err, errlen))
        return -1;
    od->made_from = made_root;
    int fd = open(out_root, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, errlen, "%s: cannot open the output folder: %s", out_root, strerror(errno));
        return -1;
    }
    size_t len = (size_t)snprintf(od->final_path, sizeof od->final_path, "%s", out_root);
    for (size_t i = 0; i + 1 < n; i++) {
        len += (size_t)snprintf(od->final_path + len, sizeof od->final_path - len, "/%s", dirs[i]);
        int made = 0;
        int sub = open_subdir(fd, dirs[i], od->final_path, &made, err, errlen);
        close(fd);
        if (made && !od->made_from)
            od->made_from = len; /* the length of this folder's path */
        if (sub < 0) {
            remove_made(od);
            return -1;
        }
        fd = sub;
    }
    snprintf(od->final_path + len, sizeof od->final_path - len, "/%s", dirs[n - 1]);
    snprintf(od->name, sizeof od->name, "%s", dirs[n - 1]);

    /* a symlink in the final place would be swapped away, not followed;
     * still, say so rather than silently replace something of the user's */
    struct stat st;
    if (fstatat(fd, od->name, &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "%s exists and is not a folder (%s): remove it",
                 od->final_path, S_ISLNK(st.st_mode) ? "a symbolic link" : "a file");
        close(fd);
        remove_made(od);
        return -1;
    }
    /* what a killed kick left while writing this output */
    kick_outdir_clean_stale(fd, od->name, NULL, NULL);
    for (int attempt = 0; attempt < 100; attempt++) {
        snprintf(od->tmp_name, sizeof od->tmp_name, ".%s.tmp-%ld-%d", od->name,
                 (long)getpid(), attempt);
        if (mkdirat(fd, od->tmp_name, 0777) == 0) {
            od->parent_fd = fd;
            snprintf(od->tmp_path, sizeof od->tmp_path, "%.*s/%s",
                     (int)(strlen(od->final_path) - strlen(od->name) - 1), od->final_path,
                     od->tmp_name);
            return 0;
        }
        if (errno != EEXIST)
            break;
    }
    snprintf(err, errlen, "%s: cannot create a temporary folder beside it: %s",
             od->final_path, strerror(errno));
    close(fd);
    remove_made(od);
    return -1;
}

static int keep_tree(int from, int to, const char *skip);

/* Hard-links entry NAME of folder `from` into folder `to`: a file as a
 * link, a folder recreated and filled the same way. Symbolic links are
 * neither followed nor kept. A missing entry is not an error. */
static int keep_entry(int from, int to, const char *name)
{
    struct stat st;
    if (fstatat(from, name, &st, AT_SYMLINK_NOFOLLOW) != 0)
        return errno == ENOENT ? 0 : -1;
    if (S_ISREG(st.st_mode))
        return linkat(from, name, to, name, 0) == 0 || errno == EEXIST ? 0 : -1;
    if (!S_ISDIR(st.st_mode))
        return 0;
    if (mkdirat(to, name, 0777) != 0 && errno != EEXIST)
        return -1;
    int sf = openat(from, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    int tf = openat(to, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    int rc = sf < 0 || tf < 0 || keep_tree(sf, tf, NULL) != 0 ? -1 : 0;
    if (sf >= 0)
        close(sf);
    if (tf >= 0)
        close(tf);
    return rc;
}

/* keep_entry for every entry of `from` except `skip` (NULL: none). */
static int keep_tree(int from, int to, const char *skip)
{
    DIR *d = fdopendir(dup(from));
    if (!d)
        return -1;
    struct dirent *e;
    int rc = 0;
    while ((e = readdir(d))) {
        const char *n = e->d_name;
        if (!strcmp(n, ".") || !strcmp(n, "..") || (skip && !strcmp(n, skip)))
            continue;
        if (keep_entry(from, to, n) != 0)
            rc = -1;
    }
    closedir(d);
    return rc;
}

/* Runs keep_entry (name != NULL) or keep_tree (all but skip) from the
 * output being replaced into the temporary folder. */
static int keep_old(const struct kick_outdir *od, const char *name, const char *skip)
{
    int from = openat(od->parent_fd, od->name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (from < 0)
        return errno == ENOENT ? 0 : -1;
    int to = openat(od->parent_fd, od->tmp_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    int rc = -1;
    if (to >= 0) {
        rc = name ? keep_entry(from, to, name) : keep_tree(from, to, skip);
        close(to);
    }
    close(from);
    return rc;
}

int kick_outdir_keep_file(const struct kick_outdir *od, const char *file)
{
    return keep_old(od, file, NULL);
}

int kick_outdir_keep_all_but(const struct kick_outdir *od, const char *skip)
{
    return keep_old(od, NULL, skip);
}

int kick_outdir_open_below(int fd, const char *const *names, size_t n)
{
    int cur = dup(fd);
    for (size_t i = 0; i < n && cur >= 0; i++) {
        int sub = openat(cur, names[i], O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        const int e = errno;
        close(cur);
        errno = e;
        cur = sub;
    }
    return cur;
}

int kick_outdir_link_from(const struct kick_outdir *od, const char *const *from, size_t n)
{
    int src = kick_outdir_open_below(od->parent_fd, from, n);
    if (src < 0)
        return -1;
    int to = openat(od->parent_fd, od->tmp_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    int rc = to < 0 ? -1 : keep_tree(src, to, NULL);
    const int e = errno;
    if (to >= 0)
        close(to);
    close(src);
    errno = e;
    return rc;
}

/* The path OUT/dirs[0]/.../dirs[n-1] for messages. */
static void shown_path(char *shown, size_t len, const char *out_root, const char *const *dirs,
                       size_t n)
{
    size_t at = (size_t)snprintf(shown, len, "%s", out_root);
    for (size_t i = 0; i < n && at < len; i++)
        at += (size_t)snprintf(shown + at, len - at, "/%s", dirs[i]);
}

int kick_outdir_link_file(const char *out_root, const char *const *dirs, size_t n,
                          const char *const *from, size_t nfrom, char *err, size_t errlen)
{
    if (kick_outdir_check_names(out_root, dirs, n, err, errlen)
        || kick_outdir_check_names(out_root, from, nfrom, err, errlen))
        return -1;
    int root = open(out_root, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    int fd = root < 0 ? -1 : kick_outdir_open_below(root, dirs, n - 1);
    int src = fd < 0 ? -1 : kick_outdir_open_below(fd, from, nfrom - 1);
    const char *name = from[nfrom - 1];
    char tmp[128];
    snprintf(tmp, sizeof tmp, ".%s.link-%ld", dirs[n - 1], (long)getpid());
    struct stat st;
    int rc = -1;
    if (src >= 0 && fstatat(src, name, &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(st.st_mode)) {
        errno = EINVAL; /* only a file is linked, never a link or a folder */
    } else if (src >= 0) {
        unlinkat(fd, tmp, 0); /* one left by an earlier process of this number */
        rc = linkat(src, name, fd, tmp, 0);
        if (rc == 0 && (rc = renameat(fd, tmp, fd, dirs[n - 1])) != 0) {
            const int e = errno;
            unlinkat(fd, tmp, 0);
            errno = e;
        }
    }
    if (rc != 0) {
        const int e = errno;
        char shown[KICK_PATH_MAX];
        shown_path(shown, sizeof shown, out_root, dirs, n);
        snprintf(err, errlen, "%s: cannot make it a link to %s: %s", shown, name, strerror(e));
    }
    if (src >= 0)
        close(src);
    if (fd >= 0)
        close(fd);
    if (root >= 0)
        close(root);
    return rc;
}

void kick_outdir_abort(struct kick_outdir *od)
{
    if (od->parent_fd < 0)
        return;
    kick_outdir_remove_tree(od->parent_fd, od->tmp_name);
    close(od->parent_fd);
    od->parent_fd = -1;
    remove_made(od);
}

int kick_outdir_remove(const char *out_root, const char *const *dirs, size_t n, char *err,
                       size_t errlen)
{
    if (kick_outdir_check_names(out_root, dirs, n, err, errlen))
        return -1;
    int fd = open(out_root, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ENOENT)
            return 0;
        snprintf(err, errlen, "%s: cannot open the output folder: %s", out_root, strerror(errno));
        return -1;
    }
    int sub = kick_outdir_open_below(fd, dirs, n - 1);
    close(fd);
    if (sub < 0)
        return 0; /* not there, or not a real folder: nothing of ours below */
    fd = sub;
    const char *name = dirs[n - 1];
    struct stat st;
    int rc = 0;
    if (fstatat(fd, name, &st, AT_SYMLINK_NOFOLLOW) != 0) {
        rc = errno == ENOENT ? 0 : -1;
    } else if (S_ISDIR(st.st_mode)) {
        char aside[128];
        snprintf(aside, sizeof aside, ".%s.tmp-%ld-removed", name, (long)getpid());
        rc = renameat(fd, name, fd, aside) == 0 ? 1 : -1;
        if (rc == 1)
            kick_outdir_remove_tree(fd, aside);
    } else {
        rc = unlinkat(fd, name, 0) == 0 ? 1 : -1;
    }
    if (rc < 0) {
        const int e = errno;
        char shown[KICK_PATH_MAX];
        shown_path(shown, sizeof shown, out_root, dirs, n);
        snprintf(err, errlen, "%s: cannot remove it: %s", shown, strerror(e));
    }
    close(fd);
    return rc;
}
