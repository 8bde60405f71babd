/* page_read.c - reading a lesson's outputs back for its page; see page_read.h. */
#include "io/page_read.h"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/html.h"
#include "io/markdown.h"
#include "io/outdir.h"
#include "io/page_assets.h"
#include "io/page_file.h"
#include "io/paths.h"
#include "io/results.h"
#include "lesson/integer.h"

const char *const kick_page_run_file_name[RF_COUNT] = {
    [RF_STEPS] = KICK_FILE_STEPS,        [RF_TRAJECTORY] = KICK_FILE_TRAJECTORY,
    [RF_SUMMARY] = KICK_FILE_SUMMARY,    [RF_FIXPOINT] = KICK_FILE_FIXPOINT,
    [RF_POSTER] = KICK_FILE_POSTER,      [RF_ENERGY] = KICK_FILE_ENERGY,
    [RF_FIXPOINT_PNG] = KICK_FILE_FIXPOINT_PNG,
    [RF_MP4] = KICK_FILE_SLIDE_MP4,      [RF_WEBM] = KICK_FILE_SLIDE_WEBM,
    [RF_GIF] = KICK_FILE_SLIDE_GIF,
};

const char *const kick_page_view_dir[VIEW_COUNT] = {
    [VIEW_SLIDE] = KICK_DIR_SLIDE, [VIEW_WALKER] = KICK_DIR_WALKER,
    [VIEW_PHASE] = KICK_DIR_PHASE, [VIEW_ANGLES] = KICK_DIR_ANGLES,
};

const char *const kick_page_view_label[VIEW_COUNT] = {"slide", "walker", "phase portrait",
                                                   "leg angles"};

/* The name of a picture folder's first frame (KICK_FILE_FRAME's frame 1),
 * what the page links a folder by. */
void kick_page_first_frame(char *buf, size_t n)
{
    snprintf(buf, n, KICK_FILE_FRAME, (size_t)1);
}

/* ---- reading OUT -------------------------------------------------------- */

/* The frames of the picture folder NAME in DIRFD: N when it holds exactly
 * frame_00001.png .. frame_N.png (what the renderer writes), 0 otherwise. */
static long count_frames(int dirfd, const char *name)
{
    int fd = kick_page_dir_at(dirfd, name);
    if (fd < 0)
        return 0;
    DIR *d = fdopendir(fd);
    if (!d) {
        close(fd);
        return 0;
    }
    long count = 0, last = 0;
    const struct dirent *e;
    while ((e = readdir(d))) {
        /* frame_NNNNN.png: five digits or more, from 1 */
        if (strncmp(e->d_name, "frame_", 6) != 0)
            continue;
        const char *digits = e->d_name + 6;
        const size_t nd = strspn(digits, "0123456789");
        long long k;
        if (nd >= 5 && !strcmp(digits + nd, ".png")
            && kick_int_parse_n(digits, nd, 1, LONG_MAX, &k) == KICK_INT_OK) {
            count++;
            if (k > last)
                last = (long)k;
        }
    }
    closedir(d);
    return count == last ? count : 0;
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    char *e = s + strlen(s);
    while (e > s && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r'))
        e--;
    *e = '\0';
    return s;
}

/* Splits summary.txt's text into its `key = value` lines, in place. */
static void parse_summary(struct page_run *r)
{
    for (char *line = r->summary; line && *line && r->n_kv < MAX_KV;) {
        char *end = strchr(line, '\n');
        if (end)
            *end = '\0';
        char *eq = strstr(line, " = ");
        if (eq) {
            *eq = '\0';
            r->kv[r->n_kv++] = (struct kv){.key = trim(line), .value = trim(eq + 3)};
        }
        line = end ? end + 1 : NULL;
    }
}

/* fixpoint.csv: its header's names with the first row's values. */
static void parse_fixpoint(struct page_run *r)
{
    char *header = r->fixpoint, *row = strchr(header, '\n');
    if (!row)
        return;
    *row++ = '\0';
    char *end = strchr(row, '\n');
    if (end)
        *end = '\0';
    char *hs = NULL, *rs = NULL;
    for (char *h = strtok_r(header, ",", &hs), *v = strtok_r(row, ",", &rs);
         h && v && r->n_fix < MAX_FIX; h = strtok_r(NULL, ",", &hs), v = strtok_r(NULL, ",", &rs))
        r->fix[r->n_fix++] = (struct kv){.key = trim(h), .value = trim(v)};
}

const char *kick_page_kv_get(const struct kv *kv, size_t n, const char *key)
{
    for (size_t i = 0; i < n; i++)
        if (!strcmp(kv[i].key, key))
            return kv[i].value;
    return NULL;
}

/* The heel strikes of steps.csv (step and t, its first two columns). */
static void read_strikes(int run_fd, struct page_run *r)
{
    char *text = kick_page_read_at(run_fd, KICK_FILE_STEPS);
    if (!text)
        return;
    size_t cap = 0;
    char *line = strchr(text, '\n'); /* past the header */
    while (line && *++line) {
        /* step,t,...: a whole number, then a number */
        const size_t nd = strcspn(line, ",\n");
        long long step;
        const double t = line[nd] == ',' ? strtod(line + nd + 1, NULL) : NAN;
        if (kick_int_parse_n(line, nd, 0, INT_MAX, &step) == KICK_INT_OK && isfinite(t)) {
            if (r->n_strikes == cap) {
                size_t ncap = cap ? 2 * cap : 64;
                struct strike *g = realloc(r->strikes, ncap * sizeof *g);
                if (!g)
                    break;
                r->strikes = g;
                cap = ncap;
            }
            r->strikes[r->n_strikes++] = (struct strike){.step = (int)step, .t = t};
        }
        line = strchr(line, '\n');
    }
    free(text);
}

static void read_run(int lesson_fd, const char *dir, struct page_run *r)
{
    int fd = kick_page_dir_at(lesson_fd, dir);
    if (fd < 0)
        return;
    r->present = 1;
    for (int i = 0; i < RF_COUNT; i++)
        r->has[i] = kick_page_file_at(fd, kick_page_run_file_name[i]);
    for (int v = 0; v < VIEW_COUNT; v++)
        r->frames[v] = count_frames(fd, kick_page_view_dir[v]);
    r->summary = kick_page_read_at(fd, KICK_FILE_SUMMARY);
    parse_summary(r);
    const char *outcome = kick_page_kv_get(r->kv, r->n_kv, "outcome");
    const char *t_end = kick_page_kv_get(r->kv, r->n_kv, "t_end");
    r->fell = outcome && !strcmp(outcome, "fell");
    r->t_end = t_end ? strtod(t_end, NULL) : 0.0;
    if (!isfinite(r->t_end) || r->t_end < 0)
        r->t_end = 0.0;
    r->fixpoint = kick_page_read_at(fd, KICK_FILE_FIXPOINT);
    if (r->fixpoint) {
        /* the gait is the run's only when both record the same settings */
        const char *run_hash = kick_page_kv_get(r->kv, r->n_kv, KICK_GAIT_HASH_KEY);
        char fix_hash[KICK_GAIT_HASH_LEN];
        r->fix_stale = run_hash && (kick_fixpoint_hash_of(r->fixpoint, fix_hash) != 0
                                    || strcmp(run_hash, fix_hash) != 0);
        parse_fixpoint(r);
    }
    read_strikes(fd, r);
    close(fd);
}

/* The answer key of the lesson at PATH: answers/<stem>.md beside it
 * (lessons/answers/02-first-step.md), or NULL. */
static char *read_answers(const char *path, const char *stem)
{
    const char *slash = strrchr(path, '/');
    char dir[KICK_PATH_MAX], name[KICK_NAME_MAX + 8];
    if (slash)
        snprintf(dir, sizeof dir, "%.*s/answers", (int)(slash - path), path);
    else
        snprintf(dir, sizeof dir, "answers");
    snprintf(name, sizeof name, "%s.md", stem);
    const int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return NULL;
    char *text = kick_page_read_at(fd, name);
    close(fd);
    return text;
}

void kick_page_sweep_dir(const struct kick_sweep *s, char *buf, size_t n)
{
    if (s->name[0])
        snprintf(buf, n, KICK_DIR_SWEEP_PREFIX "%s", s->name);
    else
        snprintf(buf, n, KICK_DIR_SWEEP);
}

/* Fills PL from OUT/<lesson> (LESSON_FD). */
void kick_page_read_lesson(int lesson_fd, const struct kick_commit *c,
                           const struct kick_lesson *L, const struct kick_run *const *runs,
                           const struct kick_params *params, size_t n, struct page_lesson *pl)
{
    const char *stem = L->stem;
    memset(pl, 0, sizeof *pl);
    pl->L = L;
    for (size_t i = 0; i < L->n_runs && i < KICK_MAX_RUNS; i++) {
        struct page_run *r = &pl->runs[pl->n_runs++];
        r->name = L->runs[i].name;
        r->p = &L->runs[i].params;
        r->shown = L->runs[i].params;
        r->shown.render.pictures = L->runs[i].pictures;
        for (size_t k = 0; k < n; k++)
            if (!strcmp(runs[k]->name, r->name)) {
                r->p = &params[k];
                r->shown = params[k];
            }
        if (kick_safe_name(r->name))
            read_run(lesson_fd, kick_page_view(c, stem, r->name), r);
    }
    pl->slide_frames = count_frames(lesson_fd, kick_page_view(c, stem, KICK_DIR_SLIDE));
    pl->answers = read_answers(L->path, L->stem);
    for (int v = 0; v < 3; v++)
        pl->has_video[v] =
            kick_page_file_at(lesson_fd, kick_page_view(c, stem, kick_page_run_file_name[RF_MP4 + v]));
    for (size_t i = 0; i < L->n_sweeps; i++) {
        char dir[KICK_NAME_MAX + 8];
        kick_page_sweep_dir(&L->sweeps[i], dir, sizeof dir);
        int fd = kick_safe_name(dir) ? kick_page_dir_at(lesson_fd, dir) : -1;
        if (fd >= 0) {
            pl->sweep_png[i] = kick_page_file_at(fd, KICK_FILE_SWEEP_PNG);
            pl->sweep_csv[i] = kick_page_file_at(fd, KICK_FILE_SWEEP_CSV);
            close(fd);
        }
    }
}

void kick_page_free_lesson(struct page_lesson *pl)
{
    free(pl->answers);
    for (size_t i = 0; i < pl->n_runs; i++) {
        free(pl->runs[i].summary);
        free(pl->runs[i].fixpoint);
        free(pl->runs[i].strikes);
    }
}
