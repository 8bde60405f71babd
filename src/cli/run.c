/* run.c - `kick run`: simulate each run of a lesson and write its numbers
 * and pictures into OUT/<lesson>/<run>/ (docs/design.md, "Output (stable)"). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "kick_config.h"
#include "analysis/start.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "io/outdir.h"
#include "io/page.h"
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
    "A failed or interrupted run leaves the previous output as it was, and says so.\n"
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

/* Writes one run's folder whole, or leaves the earlier one as it was and
 * says so. */
static int write_run(const struct kick_lesson *L, const struct kick_run *r,
                     const struct kick_params *p, const struct kick_trajectory *tr,
                     int ticks_per_frame, const struct run_opts *o, const char *sha256,
                     const char *start)
{
    char err[512];
    struct kick_outdir od;
    struct kick_folder folder;
    kick_folder_run(&folder, L->stem, r->name);

    if (kick_outdir_begin(o->out, folder.part, folder.n, &od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_cli_say_kept(o->out, &folder);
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
        kick_cli_say_kept(o->out, &folder);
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
            kick_cli_say_kept(o->out, &folder);
            return KICK_EXIT_FAILED;
        }
    }
#endif
    if (kick_stop_signal) {
        kick_outdir_abort(&od);
        return kick_cli_interrupted_status();
    }
    /* what `kick fixpoint` wrote beside the run's results stays */
    if (kick_outdir_keep_file(&od, KICK_FILE_FIXPOINT)
        || kick_outdir_keep_file(&od, KICK_FILE_FIXPOINT_PNG)) {
        fprintf(stderr, "kick: %s/" KICK_FILE_FIXPOINT " could not be kept: %s\n",
                od.final_path, strerror(errno));
        kick_outdir_abort(&od);
        kick_cli_say_kept(o->out, &folder);
        return KICK_EXIT_FAILED;
    }
    if (kick_outdir_commit(&od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_cli_say_kept(o->out, &folder);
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

#if KICK_HAVE_RENDER
/* With one run drawn (kick_params_draws: render.c leaves the runs with
 * render.pictures = none off it), the side-by-side is that run's slide
 * again, frame for frame and pixel for pixel (test_render holds the two
 * equal). When the run has just written the slide/ frames and videos the
 * side-by-side asks for (WANT), they are hard-linked into the side-by-side's
 * places instead of being drawn and encoded a second time; its frames go into
 * OD. 0 when done; -1 when a file could not be linked (a file system without
 * hard links, or a run that did not write one of them), and OD may then hold
 * some of them: the caller draws the side-by-side after all. */
static int link_lesson_slide(const struct kick_lesson *L, const struct kick_run *run,
                             const struct kick_params *p, const struct kick_outdir *od,
                             unsigned want, const struct run_opts *o)
{
    if ((want & ~p->render.pictures) != 0)
        return -1;
    if (want & KICK_PIC_SLIDE) {
        const char *from[2] = {run->name, KICK_DIR_SLIDE};
        if (kick_outdir_link_from(od, from, 2))
            return -1;
    }
    /* the videos: the table's entries after the frames' */
    for (size_t k = 1; k < sizeof lesson_slide_outputs / sizeof lesson_slide_outputs[0]; k++) {
        if (!(want & lesson_slide_outputs[k].picture))
            continue;
        char err[512];
        const char *to[2] = {L->stem, lesson_slide_outputs[k].name};
        const char *from[2] = {run->name, lesson_slide_outputs[k].name};
        if (kick_outdir_link_file(o->out, to, 2, from, 2, err, sizeof err))
            return -1;
    }
    return 0;
}

/* The lesson's side-by-side, the pictures of WANT (the lesson's [render]
 * pictures, whatever its runs override for their own): PNG frames in
 * OUT/<lesson>/slide/ (swapped in whole) and OUT/<lesson>/slide.mp4, .webm,
 * .gif (each replaced once complete). */
static int write_lesson_slide(const struct kick_lesson *L, struct kick_trajectory *trs,
                              const struct kick_run **runs, const struct kick_params *params,
                              size_t n, unsigned want, const struct run_opts *o)
{
    char err[512];
    struct kick_outdir od;
    struct kick_folder folder;
    kick_folder_lesson_slide(&folder, L->stem);
    struct kick_render_run_input in[KICK_MAX_RUNS];
    /* each run as drawn on the side-by-side: with its pictures, not its own */
    struct kick_params shown[KICK_MAX_RUNS];
    const int frames = (want & KICK_PIC_SLIDE) != 0;
    char video_dir[KICK_PATH_MAX];
    snprintf(video_dir, sizeof video_dir, "%s/%s", o->out, L->stem); /* the runs made it */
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
    if (frames && kick_outdir_begin(o->out, folder.part, folder.n, &od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_cli_say_kept(o->out, &folder);
        return KICK_EXIT_FAILED;
    }
    const int videos = (want & KICK_PIC_VIDEOS) != 0;
    size_t drawn = 0, one = 0;
    for (size_t i = 0; i < n; i++)
        if (kick_params_draws(&params[i])) {
            drawn++;
            one = i;
        }
    int rc = drawn == 1 ? link_lesson_slide(L, runs[one], &params[one], &od, want, o)
                        : -1;
    if (rc != 0) {
        if (drawn == 1 && frames) { /* drawn after all, into a clean folder */
            kick_outdir_abort(&od);
            if (kick_outdir_begin(o->out, folder.part, folder.n, &od, err, sizeof err)) {
                fprintf(stderr, "kick: %s\n", err);
                kick_cli_say_kept(o->out, &folder);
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
        if (rc > 0 || kick_stop_signal)
            return kick_cli_interrupted_status();
        fprintf(stderr, "kick: %s/" KICK_DIR_SLIDE ": rendering failed: %s\n", L->stem, err);
        kick_cli_say_kept(o->out, &folder);
        return KICK_EXIT_FAILED;
    }
    if (frames && kick_outdir_commit(&od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_cli_say_kept(o->out, &folder);
        return KICK_EXIT_FAILED;
    }
    return KICK_EXIT_OK;
}
#endif

/* The side-by-side shows the lesson's runs as they were when it was drawn.
 * Once one of them is replaced, its earlier outputs that this command did
 * not write again (all but KEPT, the pictures it wrote) are removed, so that
 * neither the page nor a student takes them for the runs just made; says
 * which on stdout. */
static int drop_lesson_slide(const struct kick_lesson *L, unsigned kept, const struct run_opts *o)
{
    char err[512], removed[128] = "";
    size_t len = 0;
    for (size_t k = 0; k < sizeof lesson_slide_outputs / sizeof lesson_slide_outputs[0]; k++) {
        if (kept & lesson_slide_outputs[k].picture)
            continue;
        const char *dirs[2] = {L->stem, lesson_slide_outputs[k].name};
        const int rc = kick_outdir_remove(o->out, dirs, 2, err, sizeof err);
        if (rc < 0) {
            fprintf(stderr, "kick: %s\n", err);
            return KICK_EXIT_FAILED;
        }
        if (rc > 0)
            len += (size_t)snprintf(removed + len, sizeof removed - len, "%s%s%s",
                                    len ? ", " : "", dirs[1], k == 0 ? "/" : "");
    }
    if (len)
        printf("%s: removed %s, the runs side by side as they were before; `kick run %s` "
               "draws them again\n",
               L->stem, removed, L->path);
    return KICK_EXIT_OK;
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

static void print_outcome(const struct kick_lesson *L, const struct kick_run *r,
                          const struct kick_trajectory *tr, const struct run_opts *o)
{
    printf("%s/%s: %zu step%s in %.3f s, %.3f m: %s -> %s/%s/%s/\n", L->stem, r->name,
           tr->n_strikes, tr->n_strikes == 1 ? "" : "s", tr->t_end, tr->distance, tr->reason,
           o->out, L->stem, r->name);
}

/* Runs one lesson; when it leaves OUT/<lesson>/index.html, the lesson's
 * page, in place, its stem goes to page_stem (else page_stem is empty). */
static int run_lesson(const char *path, const struct run_opts *o, char *page_stem, size_t len)
{
    page_stem[0] = '\0';
    struct kick_lesson L;
    int status = KICK_EXIT_OK;

    if (kick_cli_load_lesson(path, &o->sets, !o->frames, &L))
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

    struct kick_trajectory trs[KICK_MAX_RUNS];
    memset(trs, 0, sizeof trs);
    struct kick_params params[KICK_MAX_RUNS];
    int spf[KICK_MAX_RUNS];
    for (size_t i = 0; i < n && status == KICK_EXIT_OK; i++) {
        params[i] = runs[i]->params;
        const struct kick_params *p = &params[i];
        struct kick_folder folder;
        kick_folder_run(&folder, L.stem, runs[i]->name);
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
            fprintf(stderr, "%s: [run %s]: %s\n", path, runs[i]->name, trs[i].reason);
            kick_cli_say_kept(o->out, &folder);
            status = KICK_EXIT_FAILED;
            break;
        }
        /* the success line only once the folder is in place */
        char how[700];
        kick_start_describe(&st, how, sizeof how);
        status = write_run(&L, runs[i], p, &trs[i], spf[i], o, sha256, search ? how : NULL);
        if (status == KICK_EXIT_OK && st.from == KICK_GAIT_NONE)
            printf("%s/%s: start = fixpoint, but %s; it started from the lesson's own state "
                   "instead\n",
                   L.stem, runs[i]->name, st.why);
        if (status == KICK_EXIT_OK)
            print_outcome(&L, runs[i], &trs[i], o);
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
        status = write_lesson_slide(&L, trs, runs, params, n, want, o);
#endif
    if (status == KICK_EXIT_OK && (slide || replaced))
        status = drop_lesson_slide(&L, slide ? want : 0u, o);
    /* the lesson's page and the index of pages, from what OUT now holds
     * (with --no-pictures, only a page that is already there) */
    char perr[512];
    if (status == KICK_EXIT_OK
        && (o->frames ? kick_page_update(o->out, &L, runs, params, n, perr, sizeof perr)
                      : kick_page_refresh(o->out, &L, perr, sizeof perr))) {
        fprintf(stderr, "kick: %s\n", perr);
        status = KICK_EXIT_FAILED;
    }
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
    int status = KICK_EXIT_OK, pages = 0;
    char page_stem[KICK_PATH_MAX], stem[KICK_PATH_MAX];
    for (int i = 0; i < n && !kick_stop_signal; i++) {
        int rc = run_lesson(lessons[i], &o, stem, sizeof stem);
        if (rc > status)
            status = rc;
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
        fprintf(stderr, "kick: interrupted; the previous output was left as it was\n");
        return kick_cli_interrupted_status();
    }
    if (status == KICK_EXIT_OK && o.frames && pages > 0)
        say_where_to_look(o.out, page_stem, pages);
    return status;
}

