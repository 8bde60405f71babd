/* sweep_files.c - writing sweep.csv and shards, merging shards; see
 * sweep_files.h. */
#include "io/sweep_files.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/outdir.h"
#include "io/paths.h"
#include "lesson/lesson.h"

int kick_write_sweep_csv(const char *dir, const struct kick_sweep_result *r, int shard,
                         int shards, char *err, size_t errlen)
{
    char path[KICK_PATH_MAX], file[64];
    if (shards > 1)
        kick_path_shard_file(file, sizeof file, shard, shards);
    else
        snprintf(file, sizeof file, KICK_FILE_SWEEP_CSV);
    snprintf(path, sizeof path, "%s/%s", dir, file);
    FILE *f = fopen(path, "w");
    if (!f) {
        snprintf(err, errlen, "cannot write %s: %s", file, strerror(errno));
        return -1;
    }
    kick_sweep_write_rows(f, r, shard, shards);
    if (ferror(f) | (fclose(f) != 0)) {
        snprintf(err, errlen, "cannot write %s: %s", file, strerror(errno));
        return -1;
    }
    return 0;
}

static int open_dir_at(int fd, const char *name)
{
    return openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
}

int kick_read_sweep_shards(const char *out, const char *stem, const char *sweep,
                           struct kick_sweep_result *r, int *shards_out,
                           volatile sig_atomic_t *stop, char *err, size_t errlen)
{
    struct kick_folder all;
    kick_folder_sweep_shard(&all, stem, sweep, 0, 0);
    const char *shards_dir = all.part[1];
    char shown[4096];
    snprintf(shown, sizeof shown, "%s/%s/%s", out, stem, shards_dir);
    int root = open(out, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    int sd = root >= 0 ? open_dir_at(root, stem) : -1;
    int dir = sd >= 0 ? open_dir_at(sd, shards_dir) : -1;
    if (root >= 0)
        close(root);
    if (sd >= 0)
        close(sd);
    if (dir < 0) {
        snprintf(err, errlen, "%s: no shards to merge (%s); compute them with --shard K/N",
                 shown, strerror(errno));
        return -1;
    }
    /* which N: every K-of-N folder must agree, and be a split kick makes */
    int n = 0, conflict = 0;
    char beyond[256] = ""; /* a folder name (at most 255 bytes) */
    DIR *d = fdopendir(dup(dir));
    if (d) {
        struct dirent *e;
        while ((e = readdir(d)) && !(stop && *stop)) {
            int k, nn;
            const int is = kick_path_parse_shard_folder(e->d_name, KICK_SWEEP_MAX_SHARDS, &k, &nn);
            if (is < 0 && !beyond[0])
                memcpy(beyond, e->d_name, strlen(e->d_name) + 1);
            if (is <= 0)
                continue;
            if (!n)
                n = nn;
            else if (nn != n)
                conflict = nn;
        }
        closedir(d);
    }
    if (stop && *stop) {
        snprintf(err, errlen, "%s: interrupted before the shards were read", shown);
        close(dir);
        return -1;
    }
    if (beyond[0]) {
        snprintf(err, errlen, "%s/%s is not a shard kick makes (K-of-N needs 1 <= K <= N <= %d): "
                              "remove it", shown, beyond, KICK_SWEEP_MAX_SHARDS);
        close(dir);
        return -1;
    }
    if (n == 0) {
        snprintf(err, errlen, "%s holds no K-of-N shard folders", shown);
        close(dir);
        return -1;
    }
    if (conflict) {
        snprintf(err, errlen, "%s holds shards of different splits (of %d and of %d): remove "
                              "the old ones", shown, conflict, n);
        close(dir);
        return -1;
    }
    unsigned char *seen = calloc(r->n_cells ? r->n_cells : 1, 1);
    if (!seen) {
        close(dir);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    int rc = 0, n_missing = 0;
    char missing[96] = ""; /* the first 8 missing */
    size_t ml = 0;
    for (int k = 1; k <= n && rc == 0; k++) {
        if (stop && *stop) {
            snprintf(err, errlen, "%s: interrupted while reading the shards", shown);
            rc = -1;
            break;
        }
        char name[64], file[80], path[4400];
        kick_path_shard_folder(name, sizeof name, k, n);
        kick_path_shard_file(file, sizeof file, k, n);
        snprintf(path, sizeof path, "%s/%s/%s", shown, name, file);
        int kd = open_dir_at(dir, name);
        int fd = kd >= 0 ? openat(kd, file, O_RDONLY | O_NOFOLLOW | O_CLOEXEC) : -1;
        if (kd >= 0)
            close(kd);
        if (fd < 0) {
            if (n_missing < 8)
                ml += (size_t)snprintf(missing + ml, sizeof missing - ml, "%s%d",
                                       ml ? ", " : "", k);
            n_missing++;
            continue;
        }
        FILE *f = fdopen(fd, "r");
        if (!f) {
            close(fd);
            snprintf(err, errlen, "%s: %s", path, strerror(errno));
            rc = -1;
            break;
        }
        rc = kick_sweep_read_shard(f, path, k, n, r, seen, err, errlen);
        fclose(f);
    }
    close(dir);
    if (rc == 0 && n_missing) {
        const int many = n_missing > 1;
        snprintf(err, errlen, "%s: shard%s %s%s of %d %s missing (%d of %d): compute %s with "
                              "--shard K/%d", shown, many ? "s" : "", missing,
                 n_missing > 8 ? ", ..." : "", n, many ? "are" : "is", n_missing, n,
                 many ? "them" : "it", n);
        rc = -1;
    }
    for (size_t i = 0; rc == 0 && i < r->n_cells; i++)
        if (!seen[i]) {
            snprintf(err, errlen, "%s: cell %zu is in no shard", shown, i);
            rc = -1;
        }
    free(seen);
    if (rc == 0)
        *shards_out = n;
    return rc;
}
