/* run.c - `kick run`: simulate each run of a lesson and write its numbers
 * and pictures into OUT/<lesson>/<run>/ (docs/design.md, "Output (stable)"). */
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "kick_config.h"
#include "analysis/start.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "io/commit.h"
#include "io/outdir.h"
#include "io/page.h"
#include "io/page_file.h"
#include "io/paths.h"
#include "io/digest.h"
#include "io/results.h"
#include "lesson/lesson.h"
#include "sim/sim.h"
#if KICK_HAVE_RENDER
#include "cli/render_gate.h"
#endif

static const char usage_run[] =
    "usage: kick run LESSON... [--run NAME] [--out DIR] [--no-pictures] [--set S.K=V]...\n"
    "\n"
    "Simulates every run of each lesson (or only --run NAME) and writes\n"
    "OUT/<lesson>/<run>/steps.csv, trajectory.csv, summary.txt and, unless\n"
    "--no-pictures, the pictures render.pictures asks for: the PNG sequences walker/\n"
    "phase/ angles/ slide/, poster.png, and slide.mp4, slide.webm, slide.gif.\n"
    "A lesson with several runs also gets OUT/<lesson>/slide/ and slide.mp4 ...,\n"
    "the runs side by side, as its [render] pictures asks (a run whose own are\n"
    "only `poster` is still on them); a run that replaces one of them without\n"
    "drawing them again (--run NAME, --no-pictures) removes them, and says so.\n"
    "A lesson's runs, side-by-side and page are put in place together: a failed\n"
    "or interrupted run leaves the lesson's previous output as it was, and says so.\n"
    "\n"
    "  --run NAME   only the run called NAME\n"
    "  --out DIR    output folder (default out)\n"
    "  --no-pictures  numbers only, no pictures (and no limit on the frame count);\n"
    "               --no-frames is its old name\n"
    "  --set SECTION.KEY=VALUE  override a setting in every run, as a last line\n"
    "               `section.key = value` of each run section would (e.g. --set\n"
    "               render.width=640); all are applied before the settings are checked\n"
    "  --set RUN.SECTION.KEY=VALUE  the same for the run called RUN only (e.g. --set\n"
    "               figure3.run.dphi1=-2.1)\n"
    "\n"
    "example: kick run lessons/03-heel-strike.lesson --run plastic --out /tmp/kick\n";

struct run_opts {
    const char *only_run;     /* --run NAME, or NULL for every run */
    const char *out;          /* --out DIR */
    int frames;               /* 0 with --no-pictures (or a build without the renderer) */
    struct kick_cli_sets sets; /* --set SECTION.KEY=VALUE, applied to every run at load */
};

/* What one lesson's `kick run` is putting in place: its commit (io/commit.h)
 * and the lines that say what was made, printed once it is in place. */
struct lesson_commit {
    struct kick_commit *c;
    char said[KICK_MAX_RUNS + 2][1024];
    size_t n_said;
};

/* Keeps LINE (printf FMT) to print once the lesson is in place. */
static void say_later(struct lesson_commit *lc, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void say_later(struct lesson_commit *lc, const char *fmt, ...)
{
    if (lc->n_said == sizeof lc->said / sizeof lc->said[0])
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(lc->said[lc->n_said++], sizeof lc->said[0], fmt, ap);
    va_end(ap);
}

/* What the run's earlier folder (OD's final place) holds of `kick fixpoint`:
 * 1 a fixpoint.csv found at the settings P (kick_params_gait_hash), -1 one
 * found at others or of unknown settings, 0 none. */
static int old_fixpoint(const struct kick_outdir *od, const struct kick_params *p)
{
    int fd = kick_page_dir_at(od->parent_fd, od->name);
    char *text = fd >= 0 ? kick_page_read_at(fd, KICK_FILE_FIXPOINT) : NULL;
    if (fd >= 0)
        close(fd);
    if (!text)
        return 0;
    char was[KICK_GAIT_HASH_LEN], now[KICK_GAIT_HASH_LEN];
    kick_params_gait_hash(p, now);
    const int same = kick_fixpoint_hash_of(text, was) == 0 && !strcmp(was, now);
    free(text);
    return same ? 1 : -1;
}

/* Writes one run's folder whole into its temporary and adds it to the
 * lesson's commit; nothing is in place yet. */
static int write_run(const struct kick_lesson *L, const struct kick_run *r,
                     const struct kick_params *p, const struct kick_trajectory *tr,
                     int ticks_per_frame, const struct run_opts *o, const char *sha256,
                     const char *start, struct lesson_commit *lc)
{
    char err[512];
    struct kick_outdir od;
    struct kick_folder folder;
    kick_folder_run(&folder, L->stem, r->name);

    if (kick_outdir_begin(o->out, folder.part, folder.n, &od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        return KICK_EXIT_FAILED;
    }
    const struct kick_provenance how = {
        .version = KICK_VERSION,
        .lesson_path = L->path,
        .lesson_sha256 = sha256,
        .run = r->name,
        .settings = &r->params,
        .start = start,
    };
    if (kick_write_results(od.tmp_path, &how, p, tr, ticks_per_frame, err, sizeof err)) {
        fprintf(stderr, "kick: %s: %s\n", od.final_path, err);
        kick_outdir_abort(&od);
        return KICK_EXIT_FAILED;
    }
#if KICK_HAVE_RENDER
    if (o->frames && p->render.pictures) {
        char label[256];
        kick_run_label(r, label, sizeof label);
        const struct kick_render_run_input in = {.name = r->name, .params = p, .tr = tr,
                                                 .label = label};
        const struct kick_render_status st = {&kick_stop_signal, isatty(STDERR_FILENO)};
        const struct kick_render_module *R = kick_cli_renderer(err, sizeof err);
        int rc = R ? R->run(L->title ? L->title : L->stem, &in, od.tmp_path, &st, err, sizeof err)
                   : -1;
        if (rc != 0) {
            kick_outdir_abort(&od);
            if (rc > 0 || kick_stop_signal)
                return kick_cli_interrupted_status();
            fprintf(stderr, "kick: %s/%s: rendering failed: %s\n", L->stem, r->name, err);
            return KICK_EXIT_FAILED;
        }
    }
#endif
    if (kick_stop_signal) {
        kick_outdir_abort(&od);
        return kick_cli_interrupted_status();
    }
    /* what `kick fixpoint` wrote beside the run's results stays when it was
     * found at these settings, and goes (said once in place) when not */
    const int fix = old_fixpoint(&od, &r->params);
    if (fix < 0)
        say_later(lc, "%s/%s: removed " KICK_FILE_FIXPOINT " and " KICK_FILE_FIXPOINT_PNG
                      ": kick fixpoint found that gait at other settings than this run's; "
                      "`kick fixpoint %s --run %s%s` finds this one's",
                  L->stem, r->name, L->path, r->name, o->sets.n ? " --set ..." : "");
    if (fix > 0
        && (kick_outdir_keep_file(&od, KICK_FILE_FIXPOINT)
            || kick_outdir_keep_file(&od, KICK_FILE_FIXPOINT_PNG))) {
        fprintf(stderr, "kick: %s/" KICK_FILE_FIXPOINT " could not be kept: %s\n",
                od.final_path, strerror(errno));
        kick_outdir_abort(&od);
        return KICK_EXIT_FAILED;
    }
    if (kick_commit_add_dir(lc->c, &od, L->stem, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        return KICK_EXIT_FAILED;
    }
    return KICK_EXIT_OK;
}

/* The lesson's side-by-side at OUT/<lesson>/: its frames and each video. */
static const struct {
    unsigned picture;
    const char *name;
} lesson_slide_outputs[] = {
    {KICK_PIC_SLIDE, KICK_DIR_SLIDE},
    {KICK_PIC_MP4, KICK_FILE_SLIDE_MP4},
    {KICK_PIC_WEBM, KICK_FILE_SLIDE_WEBM},
    {KICK_PIC_GIF, KICK_FILE_SLIDE_GIF},
};
#define N_SLIDE_OUTPUTS (sizeof lesson_slide_outputs / sizeof lesson_slide_outputs[0])

#if KICK_HAVE_RENDER
/* With one run drawn (kick_params_draws: render.c leaves the runs with
 * render.pictures = none off it), the side-by-side is that run's slide
 * again, frame for frame and pixel for pixel (test_render holds the two
 * equal). When the run has just written the slide/ frames and videos the
 * side-by-side asks for (WANT), they are hard-linked from its temporary
 * folder into the side-by-side's (frames into OD, videos into the staging
 * folder STAGE_FD) instead of being drawn and encoded a second time. 0 when
 * done; -1 when a file could not be linked (a file system without hard
 * links, or a run that did not write one of them), and OD and the staging
 * folder may then hold some of them: the caller draws the side-by-side after
 * all. */
static int link_lesson_slide(const struct kick_run *run, const struct kick_params *p,
                             const struct kick_outdir *od, int stage_fd, unsigned want,
                             struct lesson_commit *lc, const char *stem)
{
    if ((want & ~p->render.pictures) != 0)
        return -1;
    const char *run_dir = kick_commit_view(lc->c, stem, run->name); /* its temporary */
    if (want & KICK_PIC_SLIDE) {
        const char *from[2] = {run_dir, KICK_DIR_SLIDE};
        if (kick_outdir_link_from(od, from, 2))
            return -1;
    }
    if (!(want & KICK_PIC_VIDEOS))
        return 0;
    /* the lesson folder: where the staging folder is */
    int run_fd = kick_outdir_open_below(lc->c->stage.parent_fd, &run_dir, 1);
    if (run_fd < 0)
        return -1;
    int rc = 0;
    /* the videos: the table's entries after the frames' */
    for (size_t k = 1; k < N_SLIDE_OUTPUTS && rc == 0; k++)
        if (want & lesson_slide_outputs[k].picture) {
            unlinkat(stage_fd, lesson_slide_outputs[k].name, 0);
            rc = linkat(run_fd, lesson_slide_outputs[k].name, stage_fd,
                        lesson_slide_outputs[k].name, 0);
        }
    close(run_fd);
    return rc;
}

/* The lesson's side-by-side, the pictures of WANT (the lesson's [render]
 * pictures, whatever its runs override for their own): PNG frames for
 * OUT/<lesson>/slide/ and OUT/<lesson>/slide.mp4, .webm, .gif, made whole
 * into temporaries and added to the lesson's commit. */
static int write_lesson_slide(const struct kick_lesson *L, struct kick_trajectory *trs,
                              const struct kick_run **runs, const struct kick_params *params,
                              size_t n, unsigned want, const struct run_opts *o,
                              struct lesson_commit *lc)
{
    char err[512];
    struct kick_outdir od;
    struct kick_folder folder;
    kick_folder_lesson_slide(&folder, L->stem);
    struct kick_render_run_input in[KICK_MAX_RUNS];
    /* each run as drawn on the side-by-side: with its pictures, not its own */
    struct kick_params shown[KICK_MAX_RUNS];
    const int frames = (want & KICK_PIC_SLIDE) != 0;
    const int videos = (want & KICK_PIC_VIDEOS) != 0;
    char labels[KICK_MAX_RUNS][256];

    for (size_t i = 0; i < n; i++) {
        kick_run_label(runs[i], labels[i], sizeof labels[i]);
        in[i].name = runs[i]->name;
        shown[i] = params[i];
        if (kick_params_draws(&params[i]))
            shown[i].render.pictures = want;
        in[i].params = &shown[i];
        in[i].tr = &trs[i];
        in[i].label = labels[i];
    }
    /* the videos are made in the commit's staging folder */
    char video_dir[KICK_PATH_MAX];
    int stage_fd = -1;
    if (videos && kick_commit_stage(lc->c, L->stem, video_dir, &stage_fd, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        return KICK_EXIT_FAILED;
    }
    if (frames && kick_outdir_begin(o->out, folder.part, folder.n, &od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        if (stage_fd >= 0)
            close(stage_fd);
        return KICK_EXIT_FAILED;
    }
    size_t drawn = 0, one = 0;
    for (size_t i = 0; i < n; i++)
        if (kick_params_draws(&params[i])) {
            drawn++;
            one = i;
        }
    int rc = drawn == 1
                 ? link_lesson_slide(runs[one], &params[one], &od, stage_fd, want, lc, L->stem)
                 : -1;
    if (rc != 0) {
        if (drawn == 1 && frames) { /* drawn after all, into a clean folder */
            kick_outdir_abort(&od);
            if (kick_outdir_begin(o->out, folder.part, folder.n, &od, err, sizeof err)) {
                fprintf(stderr, "kick: %s\n", err);
                if (stage_fd >= 0)
                    close(stage_fd);
                return KICK_EXIT_FAILED;
            }
        }
        const struct kick_render_status st = {&kick_stop_signal, isatty(STDERR_FILENO)};
        const struct kick_render_module *R = kick_cli_renderer(err, sizeof err);
        rc = !R ? -1 : R->lesson(L->title ? L->title : L->stem, in, n,
                                 frames ? od.tmp_path : NULL, videos ? video_dir : NULL, &st, err,
                                 sizeof err);
    }
    if (rc != 0 || kick_stop_signal) {
        if (frames)
            kick_outdir_abort(&od);
        if (stage_fd >= 0)
            close(stage_fd);
        if (rc > 0 || kick_stop_signal)
            return kick_cli_interrupted_status();
        fprintf(stderr, "kick: %s/" KICK_DIR_SLIDE ": rendering failed: %s\n", L->stem, err);
        return KICK_EXIT_FAILED;
    }
    int status = KICK_EXIT_OK;
    if (frames && kick_commit_add_dir(lc->c, &od, L->stem, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        status = KICK_EXIT_FAILED;
    }
    if (videos) {
        int lesson_fd = dup(lc->c->stage.parent_fd); /* where the staging folder is */
        for (size_t k = 1; k < N_SLIDE_OUTPUTS && status == KICK_EXIT_OK; k++) {
            if (!(want & lesson_slide_outputs[k].picture))
                continue;
            char shown_path[KICK_PATH_MAX];
            snprintf(shown_path, sizeof shown_path, "%s/%s/%s", o->out, L->stem,
                     lesson_slide_outputs[k].name);
            if (lesson_fd < 0
                || kick_commit_add_file(lc->c, stage_fd, lesson_slide_outputs[k].name, lesson_fd,
                                        lesson_slide_outputs[k].name, L->stem, shown_path, err,
                                        sizeof err)) {
                fprintf(stderr, "kick: %s\n", lesson_fd < 0 ? strerror(errno) : err);
                status = KICK_EXIT_FAILED;
            }
        }
        if (lesson_fd >= 0)
            close(lesson_fd);
        close(stage_fd);
    }
    return status;
}
#endif

/* The side-by-side shows the lesson's runs as they were when it was drawn.
 * Once one of them is replaced, its earlier outputs that this command did
 * not write again (all but KEPT, the pictures it wrote) are removed with the
 * commit, so that neither the page nor a student takes them for the runs
 * just made; says which on stdout once done. */
static int drop_lesson_slide(const struct kick_lesson *L, unsigned kept, const struct run_opts *o,
                             struct lesson_commit *lc)
{
    char err[512], removed[128] = "";
    size_t len = 0;
    for (size_t k = 0; k < N_SLIDE_OUTPUTS; k++) {
        if (kept & lesson_slide_outputs[k].picture)
            continue;
        const char *dirs[2] = {L->stem, lesson_slide_outputs[k].name};
        const int rc = kick_commit_add_removal(lc->c, dirs, 2, L->stem, err, sizeof err);
        if (rc < 0) {
            fprintf(stderr, "kick: %s\n", err);
            return KICK_EXIT_FAILED;
        }
        if (rc > 0)
            len += (size_t)snprintf(removed + len, sizeof removed - len, "%s%s%s",
                                    len ? ", " : "", dirs[1], k == 0 ? "/" : "");
    }
    (void)o;
    if (len)
        say_later(lc, "%s: removed %s, the runs side by side as they were before; `kick run %s` "
                      "draws them again",
                  L->stem, removed, L->path);
    return KICK_EXIT_OK;
}

/* After a lesson that failed or was interrupted before it was put in place:
 * says that nothing of it was replaced, naming what OUT/<lesson>/ still
 * holds from before of what this command would have written (the runs
 * RUNS, the side-by-side, the page). */
static void say_nothing_replaced(const char *out, const struct kick_lesson *L,
                                 const struct kick_run *const *runs, size_t n)
{
    char dir[KICK_PATH_MAX], kept[1024] = "", none[1024] = "";
    size_t lk = 0, ln = 0;
    snprintf(dir, sizeof dir, "%s/%s", out, L->stem);
    const int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    for (size_t i = 0; i < n + N_SLIDE_OUTPUTS + 1; i++) {
        const char *name = i < n                     ? runs[i]->name
                           : i < n + N_SLIDE_OUTPUTS ? lesson_slide_outputs[i - n].name
                                                     : KICK_FILE_INDEX;
        struct stat st;
        const int there = fd >= 0 && fstatat(fd, name, &st, AT_SYMLINK_NOFOLLOW) == 0;
        const int folder = i < n || i == n; /* the runs and slide/ */
        if (there && lk < sizeof kept)
            lk += (size_t)snprintf(kept + lk, sizeof kept - lk, "%s%s%s", lk ? ", " : "", name,
                                   folder ? "/" : "");
        else if (!there && i < n && ln < sizeof none)
            ln += (size_t)snprintf(none + ln, sizeof none - ln, "%s%s/", ln ? ", " : "", name);
    }
    if (fd >= 0)
        close(fd);
    if (lk)
        fprintf(stderr, "kick: nothing in %s/ was replaced: %s %s as %s, from the earlier "
                        "run%s%s%s\n",
                dir, kept, strchr(kept, ',') ? "are" : "is", strchr(kept, ',') ? "they were" : "it was",
                ln ? " (" : "", none,
                ln ? (strchr(none, ',') ? " were not written)" : " was not written)") : "");
    else
        fprintf(stderr, "kick: nothing was written to %s/\n", dir);
}

/* 1 when --set gives render.pictures (to every run). */
static int sets_pictures(const struct kick_cli_sets *s)
{
    static const char key[] = "render.pictures";
    for (size_t i = 0; i < s->n; i++)
        if (!strncmp(s->set[i], key, sizeof key - 1)
            && (s->set[i][sizeof key - 1] == '=' || s->set[i][sizeof key - 1] == ' '))
            return 1;
    return 0;
}

static void say_outcome(const struct kick_lesson *L, const struct kick_run *r,
                        const struct kick_trajectory *tr, const struct run_opts *o,
                        struct lesson_commit *lc)
{
    say_later(lc, "%s/%s: %zu step%s in %.3f s, %.3f m: %s -> %s/%s/%s/", L->stem, r->name,
              tr->n_strikes, tr->n_strikes == 1 ? "" : "s", tr->t_end, tr->distance, tr->reason,
              o->out, L->stem, r->name);
}

/* Removes what a killed kick left in OUT/<lesson>/ and OUT/ (temporaries of
 * processes no longer running), and says so. */
static void clean_stale(const char *out, const char *stem)
{
    struct kick_stale st = {0};
    int root = open(out, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (root < 0)
        return;
    int fd = kick_page_dir_at(root, stem);
    if (fd >= 0) {
        kick_outdir_clean_stale(fd, NULL, NULL, &st);
        close(fd);
    }
    kick_outdir_clean_stale(root, KICK_FILE_INDEX, NULL, &st);
    close(root);
    if (st.count)
        printf("%s: removed %d temporar%s that a kick killed while writing (process %ld) left "
               "in %s/%s/ (%s%s)\n",
               stem, st.count, st.count == 1 ? "y" : "ies", st.pid, out, stem, st.first,
               st.count > 1 ? ", ..." : "");
}

/* Runs one lesson; when it leaves OUT/<lesson>/index.html, the lesson's
 * page, in place, its stem goes to page_stem (else page_stem is empty). */
static int run_lesson(const char *path, const struct run_opts *o, char *page_stem, size_t len)
{
    page_stem[0] = '\0';
    struct kick_lesson L;
    int status = KICK_EXIT_OK;

    if (kick_cli_load_lesson(path, &o->sets, !o->frames, 1, &L))
        return KICK_EXIT_USAGE;
    /* of the bytes parsed, not of a second read of the path */
    char sha256[KICK_SHA256_HEX];
    kick_sha256_hex(L.text, L.text_len, sha256);

    const struct kick_run *runs[KICK_MAX_RUNS];
    size_t n = 0;
    for (size_t i = 0; i < L.n_runs; i++)
        if (!o->only_run || !strcmp(o->only_run, L.runs[i].name))
            runs[n++] = &L.runs[i];
    if (n == 0) {
        fprintf(stderr, "%s: no run called `%s`; the runs are:", path, o->only_run);
        for (size_t i = 0; i < L.n_runs; i++)
            fprintf(stderr, " %s", L.runs[i].name);
        fprintf(stderr, "\n");
        kick_lesson_free(&L);
        return KICK_EXIT_USAGE;
    }

    clean_stale(o->out, L.stem);
    struct lesson_commit *lc = calloc(1, sizeof *lc);
    if (lc)
        lc->c = kick_commit_new(o->out);
    if (!lc || !lc->c) {
        fprintf(stderr, "kick: %s: out of memory\n", path);
        free(lc);
        kick_lesson_free(&L);
        return KICK_EXIT_FAILED;
    }
    struct kick_trajectory trs[KICK_MAX_RUNS];
    memset(trs, 0, sizeof trs);
    struct kick_params params[KICK_MAX_RUNS];
    int spf[KICK_MAX_RUNS];
    for (size_t i = 0; i < n && status == KICK_EXIT_OK; i++) {
        params[i] = runs[i]->params;
        const struct kick_params *p = &params[i];
        char ferr[512];
        /* denser than the frame clock when drawing, so curves are smooth */
        spf[i] = o->frames ? kick_samples_per_frame(p) : 1;
        const double dt = kick_sample_dt(p) / spf[i];
        const struct kick_sim_options so = {dt, 1, &kick_stop_signal, 0, NULL, 0};
        /* on a gait whose kicks run through strikes, with the earlier
         * strikes' kicks; where no gait is found, from the run's own state */
        const int search = p->run.start == KICK_START_FIXPOINT;
        const struct kick_start_options start = {.search = search, .initial_when_none = 1};
        struct kick_start_how st;
        if (kick_start_run(&params[i], &so, &start, &st, &trs[i], ferr, sizeof ferr) != 0) {
            fprintf(stderr, "%s:%d: [run %s]: %s\n", path, runs[i]->line, runs[i]->name, ferr);
            status = KICK_EXIT_FAILED;
            break;
        }
        int rc = st.sim_rc;
        if (kick_stop_signal || trs[i].outcome == KICK_OUTCOME_INTERRUPTED) {
            status = kick_cli_interrupted_status();
            break;
        }
        if (rc != 0) {
            /* a failed simulation never replaces a good earlier output */
            fprintf(stderr, "%s:%d: [run %s]: %s\n", path, runs[i]->line, runs[i]->name,
                    trs[i].reason);
            kick_cli_say_solver_fix(p);
            status = KICK_EXIT_FAILED;
            break;
        }
        char how[700];
        kick_start_describe(&st, how, sizeof how);
        status = write_run(&L, runs[i], p, &trs[i], spf[i], o, sha256, search ? how : NULL, lc);
        if (status == KICK_EXIT_OK && st.from == KICK_GAIT_NONE)
            say_later(lc, "%s/%s: start = fixpoint, but %s; it started from the lesson's own "
                          "state instead",
                      L.stem, runs[i]->name, st.why);
        if (status == KICK_EXIT_OK)
            say_outcome(&L, runs[i], &trs[i], o, lc);
    }
    /* The lesson's slide shows the runs that draw pictures (render.c leaves
     * out those with render.pictures = none), in the slide and videos that
     * the lesson's [render] pictures lists, even where a run asks only for its
     * poster; a run replaced now that was on it (one that draws pictures, or
     * any when --no-pictures or --set render.pictures changed what it draws)
     * makes the earlier one stale. */
    int drawn = 0;
    for (size_t i = 0; i < n; i++)
        drawn += kick_params_draws(&runs[i]->params);
    const int replaced = drawn > 0 || !o->frames || sets_pictures(&o->sets);
    const unsigned want = L.base.render.pictures & (KICK_PIC_SLIDE | KICK_PIC_VIDEOS);
    const int slide = status == KICK_EXIT_OK && o->frames && n > 1 && drawn > 0 && want;
#if KICK_HAVE_RENDER
    if (slide)
        status = write_lesson_slide(&L, trs, runs, params, n, want, o, lc);
#endif
    if (status == KICK_EXIT_OK && (slide || replaced))
        status = drop_lesson_slide(&L, slide ? want : 0u, o, lc);
    /* the lesson's page and the index of pages, from what OUT will hold
     * (with --no-pictures, only a page that is already there): part of the
     * same commit */
    char perr[512];
    if (status == KICK_EXIT_OK
        && (o->frames ? kick_page_update_in(lc->c, o->out, &L, runs, params, n, perr, sizeof perr)
                      : kick_page_refresh_in(lc->c, o->out, &L, perr, sizeof perr))) {
        fprintf(stderr, "kick: %s\n", perr);
        status = KICK_EXIT_FAILED;
    }
    if (status == KICK_EXIT_OK && kick_stop_signal)
        status = kick_cli_interrupted_status();
    /* everything in place together, or nothing; the success lines after */
    if (status == KICK_EXIT_OK && kick_commit_apply(lc->c, perr, sizeof perr)) {
        fprintf(stderr, "kick: %s\n", perr);
        status = KICK_EXIT_FAILED;
    }
    kick_commit_free(lc->c);
    if (status == KICK_EXIT_OK) {
        for (size_t i = 0; i < lc->n_said; i++)
            printf("%s\n", lc->said[i]);
    } else {
        say_nothing_replaced(o->out, &L, runs, n);
    }
    free(lc);
    char page[KICK_PATH_MAX];
    snprintf(page, sizeof page, "%s/%s/" KICK_FILE_INDEX, o->out, L.stem);
    if (status == KICK_EXIT_OK && access(page, F_OK) == 0)
        snprintf(page_stem, len, "%s", L.stem);
    for (size_t i = 0; i < n; i++)
        kick_trajectory_free(&trs[i]);
    kick_lesson_free(&L);
    return status;
}

/* The last line of a run that drew pictures: where to look at them, the
 * index of every lesson's page and, when one lesson ran, its own page. */
static void say_where_to_look(const char *out, const char *page_stem, int pages)
{
    printf("open %s/" KICK_FILE_INDEX " in a browser: every lesson's page", out);
    if (pages == 1)
        printf(" (this one: %s/%s/" KICK_FILE_INDEX ")", out, page_stem);
    printf("\n");
}

/* kick run took --jobs N and did nothing with it: its runs are simulated
 * one after another (a run takes milliseconds), and its pictures are
 * encoded on every core already. */
static int refuse_jobs(const char *usage, const char *value, void *to)
{
    (void)value;
    (void)to;
    return kick_cli_usage_error(usage, "%s",
                                "--jobs is kick sweep's: kick run simulates its runs in turn "
                                "and encodes their pictures on every core; leave it out");
}

int kick_cmd_run(int argc, char **argv)
{
    struct run_opts o = {.only_run = NULL, .out = "out", .frames = 1, .sets = {.n = 0}};
    const char *lessons[64];

    if (kick_cli_wants_help(argc, argv)) {
        fputs(usage_run, stdout);
        return KICK_EXIT_OK;
    }
    const struct kick_cli_option opts[] = {
        {.name = "--no-pictures", .type = KICK_CLI_FLAG, .to = &o.frames, .value = 0},
        {.name = "--no-frames", .type = KICK_CLI_FLAG, .to = &o.frames, .value = 0},
        {.name = "--run", .type = KICK_CLI_TEXT, .to = &o.only_run},
        {.name = "--out", .type = KICK_CLI_TEXT, .to = &o.out},
        {.name = "--jobs", .type = KICK_CLI_CALL, .read = refuse_jobs},
        {.name = "--set", .type = KICK_CLI_SET, .to = &o.sets},
    };
    struct kick_cli_words words = {.word = lessons, .max = 64,
                                   .too_many = "too many lessons at once (at most 64), at `%s`"};
    const int bad = kick_cli_parse(usage_run, opts, sizeof opts / sizeof opts[0], argc, argv,
                                   &words);
    if (bad)
        return bad;
    const int n = words.n;
    if (n == 0)
        return kick_cli_usage_error(usage_run, "%s", "run needs a lesson file");
    if (!o.out[0])
        return kick_cli_usage_error(usage_run, "%s", "--out needs a folder name");

#if KICK_HAVE_RENDER
    char err[512];
    const struct kick_render_module *R = o.frames ? kick_cli_renderer(err, sizeof err) : NULL;
    if (o.frames && (!R || R->init(err, sizeof err))) {
        fprintf(stderr, "kick: cannot render: %s (use --no-pictures for numbers only)\n", err);
        return KICK_EXIT_FAILED;
    }
#else
    if (o.frames)
        fprintf(stderr, "kick: this build has no renderer (OSMesa, libpng, FreeType); "
                        "writing numbers only\n");
    o.frames = 0;
#endif
    int status = KICK_EXIT_OK, pages = 0, done = 0;
    char page_stem[KICK_PATH_MAX], stem[KICK_PATH_MAX];
    for (int i = 0; i < n && !kick_stop_signal; i++) {
        int rc = run_lesson(lessons[i], &o, stem, sizeof stem);
        if (rc > status)
            status = rc;
        done += rc == KICK_EXIT_OK;
        if (stem[0]) {
            pages++;
            snprintf(page_stem, sizeof page_stem, "%s", stem);
        }
    }
#if KICK_HAVE_RENDER
    if (o.frames)
        R->shutdown();
#endif
    if (kick_stop_signal) {
        if (done)
            fprintf(stderr, "kick: interrupted; the %d lesson%s before it %s written whole\n",
                    done, done == 1 ? "" : "s", done == 1 ? "was" : "were");
        else
            fprintf(stderr, "kick: interrupted\n");
        return kick_cli_interrupted_status();
    }
    if (status == KICK_EXIT_OK && o.frames && pages > 0)
        say_where_to_look(o.out, page_stem, pages);
    return status;
}

