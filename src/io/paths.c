/* paths.c - every output name in one place; see paths.h. */
#include "io/paths.h"

#include "lesson/integer.h"

#include <stdio.h>
#include <string.h>

/* What sits in OUT/<stem>/ besides the runs, and what each holds. */
static const struct {
    const char *name; /* exact name, or a prefix when prefix is 1 */
    int prefix;
    const char *holds; /* for the message: "that folder holds ..." */
} lesson_level[] = {
    {KICK_DIR_SLIDE, 0, "the lesson's side-by-side slide"},
    {KICK_FILE_SLIDE_MP4, 0, "the lesson's side-by-side video"},
    {KICK_FILE_SLIDE_WEBM, 0, "the lesson's side-by-side video"},
    {KICK_FILE_SLIDE_GIF, 0, "the lesson's side-by-side animation"},
    {KICK_FILE_POSTER, 0, "the lesson's poster"},
    {KICK_FILE_INDEX, 0, "the lesson's page"},
    {KICK_DIR_SWEEP, 0, "the lesson's [sweep] results (kick sweep)"},
    {KICK_DIR_SWEEP_PREFIX, 1, "a named sweep's results or a sweep's shards (kick sweep)"},
};
#define N_LESSON_LEVEL (sizeof lesson_level / sizeof lesson_level[0])

static void set(struct kick_folder *f, size_t n, const char *a, const char *b, const char *c)
{
    f->part[0] = a;
    f->part[1] = b;
    f->part[2] = c;
    f->n = n;
}

void kick_folder_run(struct kick_folder *f, const char *stem, const char *run)
{
    set(f, 2, stem, run, NULL);
}

void kick_folder_lesson_slide(struct kick_folder *f, const char *stem)
{
    set(f, 2, stem, KICK_DIR_SLIDE, NULL);
}

void kick_folder_sweep(struct kick_folder *f, const char *stem, const char *sweep)
{
    if (sweep && sweep[0])
        snprintf(f->name[0], sizeof f->name[0], KICK_DIR_SWEEP_PREFIX "%s", sweep);
    else
        snprintf(f->name[0], sizeof f->name[0], KICK_DIR_SWEEP);
    set(f, 2, stem, f->name[0], NULL);
}

void kick_folder_sweep_shard(struct kick_folder *f, const char *stem, const char *sweep, int k,
                             int n)
{
    if (sweep && sweep[0])
        snprintf(f->name[0], sizeof f->name[0], KICK_DIR_SWEEP_PREFIX "%s-shards", sweep);
    else
        snprintf(f->name[0], sizeof f->name[0], KICK_DIR_SWEEP_PREFIX "shards");
    if (k < 1) {
        set(f, 2, stem, f->name[0], NULL);
        return;
    }
    kick_path_shard_folder(f->name[1], sizeof f->name[1], k, n);
    set(f, 3, stem, f->name[0], f->name[1]);
}

void kick_path_shard_folder(char *buf, size_t len, int k, int n)
{
    snprintf(buf, len, "%d-of-%d", k, n);
}

void kick_path_shard_file(char *buf, size_t len, int k, int n)
{
    snprintf(buf, len, KICK_DIR_SWEEP_PREFIX "%d-of-%d.csv", k, n);
}

int kick_path_parse_shard_folder(const char *name, int max_n, int *k, int *n)
{
    const char *of = strstr(name, "-of-");
    if (!of)
        return 0;
    long long kk, nn;
    const enum kick_int_read rk = kick_int_parse_n(name, (size_t)(of - name), 1, max_n, &kk);
    const enum kick_int_read rn = kick_int_parse(of + 4, 1, max_n, &nn);
    if (rk == KICK_INT_NOT_WHOLE || rn == KICK_INT_NOT_WHOLE)
        return 0;
    if (rk != KICK_INT_OK || rn != KICK_INT_OK || kk > nn)
        return -1;
    *k = (int)kk;
    *n = (int)nn;
    return 1;
}

int kick_path_reserved_run_name(const char *name, char *why, size_t n)
{
    for (size_t i = 0; i < N_LESSON_LEVEL; i++) {
        const char *r = lesson_level[i].name;
        if (lesson_level[i].prefix ? strncmp(name, r, strlen(r)) != 0 : strcmp(name, r) != 0)
            continue;
        if (lesson_level[i].prefix)
            snprintf(why, n, "a run cannot be called `%s`: names starting with `%s` are kept "
                             "for %s beside the runs' folders; rename the run (a run may not "
                             "be called %s)", name, r, lesson_level[i].holds,
                     kick_path_reserved_names());
        else
            snprintf(why, n, "a run cannot be called `%s`: OUT/<lesson>/%s holds %s; rename "
                             "the run (a run may not be called %s)", name, r,
                     lesson_level[i].holds, kick_path_reserved_names());
        return 1;
    }
    return 0;
}

int kick_path_reserved_sweep_name(const char *name, char *why, size_t n)
{
    static const char suffix[] = "-shards";
    const size_t len = strlen(name), sl = sizeof suffix - 1;
    if (!strcmp(name, "shards"))
        snprintf(why, n, "a sweep cannot be called `shards`: its results would go to "
                         KICK_DIR_SWEEP_PREFIX "shards/, where the plain [sweep]'s shards go "
                         "(kick sweep --shard K/N); rename the sweep");
    else if (len > sl && !strcmp(name + len - sl, suffix))
        snprintf(why, n, "a sweep cannot be called `%s`: its results would go to "
                         KICK_DIR_SWEEP_PREFIX "%s/, where the shards of [sweep %.*s] go "
                         "(kick sweep --shard K/N); rename the sweep, for example `%.*s-split`",
                 name, name, (int)(len - sl), name, (int)(len - sl), name);
    else
        return 0;
    return 1;
}

int kick_path_reserved_lesson_stem(const char *stem, char *why, size_t n)
{
    if (strcmp(stem, KICK_FILE_INDEX) != 0)
        return 0;
    snprintf(why, n, "the file name gives the output folder `%s`, which is the name of "
                     "OUT/" KICK_FILE_INDEX ", every lesson's page: rename the file", stem);
    return 1;
}

const char *kick_path_reserved_names(void)
{
    return KICK_DIR_SLIDE ", " KICK_FILE_SLIDE_MP4 ", " KICK_FILE_SLIDE_WEBM ", "
           KICK_FILE_SLIDE_GIF ", " KICK_FILE_POSTER ", " KICK_FILE_INDEX ", " KICK_DIR_SWEEP
           " or " KICK_DIR_SWEEP_PREFIX "*";
}
