/* fixpoint.c - `kick fixpoint`: the period-one gait of each run and its
 * stability, written as OUT/<lesson>/<run>/fixpoint.csv and fixpoint.png
 * (figure/fixpoint_figure.h) beside what `kick run` wrote there. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "analysis/fixpoint.h"
#include "analysis/stride.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/render_gate.h"
#include "figure/fixpoint_figure.h"
#include "io/commit.h"
#include "io/outdir.h"
#include "io/paths.h"
#include "io/results.h"
#include "lesson/lesson.h"

static const char usage_fixpoint[] =
    "usage: kick fixpoint LESSON [--run NAME] [--out DIR] [--set S.K=V]... [--verbose]\n"
    "\n"
    "Searches the period-one gait of each run (or only --run NAME): the state just\n"
    "after a heel strike that the next step brings back exactly. Newton's method\n"
    "(KINSOL, with a line search) starts from the run's initial state; each\n"
    "evaluation simulates one step. Prints the gait (stance angle alpha, rates,\n"
    "period, step length, speed, cost of transport) and the eigenvalues of the\n"
    "step-to-step map's Jacobian: the gait is stable when all have modulus < 1.\n"
    "Writes OUT/<lesson>/<run>/fixpoint.csv and, when the build has the renderer,\n"
    "fixpoint.png (the eigenvalues and the unit circle, the return map of the\n"
    "post-strike stance rate from a nudged start, the gait's step in the phase\n"
    "plane), keeping the other files of that folder.\n"
    "\n"
    "  --run NAME   only the run called NAME\n"
    "  --out DIR    output folder (default out)\n"
    "  --set SECTION.KEY=VALUE  override a setting in every run, RUN.SECTION.KEY=VALUE\n"
    "               in the run called RUN only (see kick run --help)\n"
    "  --verbose    print every step simulated by the search\n"
    "\n"
    "Exit status: 0 every gait was found, 1 one was not (the residual reached is\n"
    "printed) or its stability could not be computed (what failed is printed, and\n"
    "no fixpoint.csv is written), 2 bad usage or lesson.\n"
    "\n"
    "example: kick fixpoint lessons/06-downhill.lesson --run gait --out /tmp/kick\n";

static int fixpoint_one(const struct kick_lesson *L, const struct kick_run *r,
                        const char *out, int verbose)
{
    struct kick_stride_map m;
    struct kick_fixpoint fp;
    double x0[KICK_STRIDE_MAX_DIM];
    char err[512];
    const struct kick_fixpoint_options o = {0.0, 0, verbose, 0.0};

    printf("%s/%s: ", L->stem, r->name);
    fflush(stdout);
    struct kick_params params = r->params;
    if (kick_feedback_resolve(&params, err, sizeof err)
        || kick_stride_init(&m, &params, err, sizeof err)) {
        printf("cannot search a gait: %s\n", err);
        return KICK_EXIT_FAILED;
    }
    kick_stride_guess(&m, x0);
    const int rc = kick_fixpoint_solve(&m, x0, &o, &fp);
    kick_fixpoint_print(stdout, &m, &fp);
    if (rc != 0)
        return KICK_EXIT_FAILED;

    struct kick_outdir od;
    struct kick_folder folder;
    kick_folder_run(&folder, L->stem, r->name);
    if (isnan(fp.lambda_max)) {
        /* fixpoint.csv and its picture say whether the gait is stable: a
         * gait whose stability was not computed gets neither */
        fprintf(stderr, "kick: %s/%s: no " KICK_FILE_FIXPOINT " written: the gait's stability "
                        "could not be computed (see above)\n", L->stem, r->name);
        kick_cli_say_kept(out, &folder);
        return KICK_EXIT_FAILED;
    }
    if (kick_outdir_begin(out, folder.part, folder.n, &od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_cli_say_kept(out, &folder);
        return KICK_EXIT_FAILED;
    }
    /* the old fixpoint.png's link is dropped before the new one is written:
     * writing through a shared inode would change the old output */
    char png[4200];
    snprintf(png, sizeof png, "%s/" KICK_FILE_FIXPOINT_PNG, od.tmp_path);
    if (kick_outdir_keep_all_but(&od, KICK_FILE_FIXPOINT) != 0
        || (unlink(png) != 0 && errno != ENOENT)) {
        fprintf(stderr, "kick: %s: cannot keep its other files: %s\n", od.final_path,
                strerror(errno));
        kick_outdir_abort(&od);
        kick_cli_say_kept(out, &folder);
        return KICK_EXIT_FAILED;
    }
    if (kick_write_fixpoint(od.tmp_path, &fp, &r->params, err, sizeof err)) {
        fprintf(stderr, "kick: %s: %s\n", od.final_path, err);
        kick_outdir_abort(&od);
        kick_cli_say_kept(out, &folder);
        return KICK_EXIT_FAILED;
    }
    const struct kick_render_module *R;
    const int drawn = kick_cli_figure_renderer(&R, err, sizeof err)
                          ? -1
                          : kick_fixpoint_figure_png(R, &m, &fp, L->title ? L->title : L->stem,
                                                     r->name, od.tmp_path, err, sizeof err);
    if (drawn < 0) {
        fprintf(stderr, "kick: %s: drawing " KICK_FILE_FIXPOINT_PNG " failed: %s\n",
                od.final_path, err);
        kick_outdir_abort(&od);
        kick_cli_say_kept(out, &folder);
        return KICK_EXIT_FAILED;
    }
    if (kick_outdir_commit(&od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_cli_say_kept(out, &folder);
        return KICK_EXIT_FAILED;
    }
    printf("  -> %s/" KICK_FILE_FIXPOINT "%s\n", od.final_path,
           drawn == 0 ? ", " KICK_FILE_FIXPOINT_PNG : "");
    /* the run beside it, when it was made at other settings */
    char summary[4200], hash[KICK_GAIT_HASH_LEN], key[64];
    snprintf(summary, sizeof summary, "%s/" KICK_FILE_SUMMARY, od.final_path);
    snprintf(key, sizeof key, "\n" KICK_GAIT_HASH_KEY " = ");
    kick_params_gait_hash(&r->params, hash);
    FILE *f = fopen(summary, "r");
    if (f) {
        char text[16384];
        const size_t got = fread(text, 1, sizeof text - 1, f);
        text[got] = '\0';
        fclose(f);
        const char *at = strstr(text, key);
        if (!at || strncmp(at + strlen(key), hash, KICK_GAIT_HASH_LEN - 1) != 0)
            printf("  note: the run's own files there (%s and its pictures) are of other "
                   "settings: the lesson page does not show this gait as that run's; `kick run` "
                   "of the run at these settings makes them match\n",
                   KICK_FILE_SUMMARY);
    }
    return KICK_EXIT_OK;
}

int kick_cmd_fixpoint(int argc, char **argv)
{
    const char *lesson = NULL, *only = NULL, *out = "out";
    int verbose = 0;
    struct kick_cli_sets sets = {.n = 0};

    if (kick_cli_wants_help(argc, argv)) {
        fputs(usage_fixpoint, stdout);
        return KICK_EXIT_OK;
    }
    const struct kick_cli_option opts[] = {
        {.name = "--run", .type = KICK_CLI_TEXT, .to = &only},
        {.name = "--out", .type = KICK_CLI_TEXT, .to = &out},
        {.name = "--set", .type = KICK_CLI_SET, .to = &sets},
        {.name = "--verbose", .type = KICK_CLI_FLAG, .to = &verbose, .value = 1},
    };
    struct kick_cli_words words = {.word = &lesson, .max = 1,
                                   .too_many = "one lesson at a time, not also `%s`"};
    const int bad = kick_cli_parse(usage_fixpoint, opts, sizeof opts / sizeof opts[0], argc,
                                   argv, &words);
    if (bad)
        return bad;
    if (!lesson)
        return kick_cli_usage_error(usage_fixpoint, "%s", "fixpoint needs a lesson file");
    if (!out[0])
        return kick_cli_usage_error(usage_fixpoint, "%s", "--out needs a folder name");

    struct kick_lesson L;
    if (kick_cli_load_lesson(lesson, &sets, 1, 0, &L))
        return KICK_EXIT_USAGE;
    int status = KICK_EXIT_OK, any = 0;
    for (size_t i = 0; i < L.n_runs; i++) {
        if (only && strcmp(only, L.runs[i].name))
            continue;
        any = 1;
        const int rc = fixpoint_one(&L, &L.runs[i], out, verbose);
        if (rc > status)
            status = rc;
    }
    if (!any) {
        fprintf(stderr, "%s: no run called `%s`; the runs are:", lesson, only);
        kick_cli_list_runs(stderr, &L);
        status = KICK_EXIT_USAGE;
    }
    kick_cli_render_release();
    status = kick_cli_refresh_page(out, &L, status);
    kick_lesson_free(&L);
    return status;
}

