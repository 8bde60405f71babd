/* sweep.c - `kick sweep`: a lesson's [sweep] grids, computed whole or in
 * shards and merged, written as sweep.csv (and sweep.png when the build
 * draws) into the sweep's own folder. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "analysis/sweep.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/render_gate.h"
#include "figure/sweep_figure.h"
#include "io/commit.h"
#include "io/outdir.h"
#include "io/paths.h"
#include "io/sweep_files.h"
#include "lesson/integer.h"
#include "lesson/lesson.h"

static const char usage_sweep[] =
    "usage: kick sweep LESSON [--sweep NAME] [--shard K/N] [--merge] [--jobs N] [--out DIR]\n"
    "                  [--set S.K=V]...\n"
    "\n"
    "Runs the lesson's [sweep] grids (each [sweep NAME] section, or only --sweep NAME;\n"
    "a named sweep writes to sweep-NAME/ instead of sweep/): every cell is the sweep's run with the axis\n"
    "values set, started from its initial state or its periodic gait, simulated and\n"
    "measured (steps, outcome, lambda_max, speed, step_length, energy_per_step,\n"
    "cost_of_transport, alpha, settled, foot_clearance_min, lambda_2,\n"
    "rock_back_share, rock_back_distance). Writes OUT/<lesson>/sweep/sweep.csv, one row\n"
    "per cell, and sweep.png when the build has the renderer.\n"
    "\n"
    "  --sweep NAME only the sweep [sweep NAME]\n"
    "  --jobs N     cells computed at once (default: the number of cores)\n"
    "  --shard K/N  compute only the K-th of N interleaved slices of the cells\n"
    "               (cell i when i mod N = K - 1; N <= 100000) and write\n"
    "               OUT/<lesson>/sweep-shards/K-of-N/sweep-K-of-N.csv\n"
    "  --merge      combine the N shards (all must be there, from the same settings)\n"
    "               into OUT/<lesson>/sweep/sweep.csv and sweep.png\n"
    "  --out DIR    output folder (default out)\n"
    "  --set SECTION.KEY=VALUE  override a setting in every run, RUN.SECTION.KEY=VALUE\n"
    "               in the run called RUN only (see kick run --help)\n"
    "\n"
    "examples: kick sweep lessons/05-when-and-where.lesson --sweep width --jobs 2\n"
    "          for k in 1 2 3 4; do kick sweep L.lesson --shard $k/4; done; "
    "kick sweep L.lesson --merge\n";

/* --shard K/N: 1 <= K <= N <= KICK_SWEEP_MAX_SHARDS. */
static int parse_shard(const char *v, int *k, int *n)
{
    const char *slash = strchr(v, '/');
    long long kk, nn;
    if (!slash
        || kick_int_parse_n(v, (size_t)(slash - v), 1, KICK_SWEEP_MAX_SHARDS, &kk) != KICK_INT_OK
        || kick_int_parse(slash + 1, kk, KICK_SWEEP_MAX_SHARDS, &nn) != KICK_INT_OK)
        return -1;
    *k = (int)kk;
    *n = (int)nn;
    return 0;
}

/* --shard K/N as a kick_cli_option reads it. */
struct shard_option {
    int k, n;
};

static int read_shard(const char *usage, const char *v, void *to)
{
    struct shard_option *sh = to;
    if (parse_shard(v, &sh->k, &sh->n) == 0)
        return 0;
    char what[128];
    snprintf(what, sizeof what,
             "--shard needs K/N, whole numbers with 1 <= K <= N <= %d, not `%%s`",
             KICK_SWEEP_MAX_SHARDS);
    return kick_cli_usage_error(usage, what, v);
}

static void print_sweep_summary(const struct kick_sweep_result *r, size_t computed)
{
    size_t walking = 0, done = 0;
    for (size_t i = 0; i < r->n_cells; i++)
        if (r->cells[i].status != KICK_CELL_PENDING) {
            done++;
            if (r->cells[i].status == KICK_CELL_DONE
                && r->cells[i].outcome == KICK_OUTCOME_WALKING)
                walking++;
        }
    printf("  %zu cells, %zu kept walking", done, walking);
    if (computed > 0 && r->wall_seconds > 0.0)
        printf("; %.3g s, %.0f cells/s, %.0f heel strikes/s", r->wall_seconds,
               (double)computed / r->wall_seconds, (double)r->strikes / r->wall_seconds);
    printf("\n");
    if (r->start == KICK_SWEEP_START_FIXPOINT) {
        struct kick_sweep_search s;
        kick_sweep_search_summary(r, &s);
        printf("  gaits found in %zu cells: %zu from the run's state, %zu from the cell before "
               "along x, %zu from the cell after, %zu from scaled starts; %zu cell%s needed "
               "more than one start\n",
               s.by[KICK_CELL_GAIT_RUN_STATE] + s.by[KICK_CELL_GAIT_BEFORE]
                   + s.by[KICK_CELL_GAIT_AFTER] + s.by[KICK_CELL_GAIT_SCALED],
               s.by[KICK_CELL_GAIT_RUN_STATE], s.by[KICK_CELL_GAIT_BEFORE],
               s.by[KICK_CELL_GAIT_AFTER], s.by[KICK_CELL_GAIT_SCALED], s.retried,
               s.retried == 1 ? "" : "s");
        if (s.by[KICK_CELL_GAIT_NONE] > 0) {
            printf("  no gait found in %zu cell%s, from ", s.by[KICK_CELL_GAIT_NONE],
                   s.by[KICK_CELL_GAIT_NONE] == 1 ? "" : "s");
            if (s.none_min == s.none_max)
                printf("%d start%s each\n", s.none_min, s.none_min == 1 ? "" : "s");
            else
                printf("%d to %d starts each\n", s.none_min, s.none_max);
        }
    }
    struct kick_sweep_best b;
    if (kick_sweep_best_info(r, r->measure[0], &b) == 0) {
        const size_t nx = (size_t)r->axis[0].count;
        printf("  %s (%s): %.6g ", kick_measure_info(r->measure[0])->best_words,
               kick_measure_name(r->measure[0]), kick_sweep_value(r, b.cell, r->measure[0]));
        if (b.ties > 1)
            printf("in %zu cells, a tie (the first in cell order at ", b.ties);
        else
            printf("at ");
        printf("%s = %s", r->axis[0].key, r->axis[0].text[b.cell % nx]);
        if (r->n_axes == 2)
            printf(", %s = %s", r->axis[1].key, r->axis[1].text[b.cell / nx]);
        if (b.ties > 1)
            printf(")");
        for (int a = 0; a < r->n_axes && b.ties == 1; a++)
            if (b.edge[a])
                printf("; at an end of the grid's %s, so the best may lie beyond it",
                       r->axis[a].key);
        printf("\n");
    }
}

/* A [sweep] for a lesson that has none, over what drives its first run
 * (the run a sweep takes by default): the sine's amplitude and frequency,
 * the bump's amplitude and delay, the push-off's impulse and the hip
 * spring; for a passive lesson the start's stance rate, around the run's
 * own, and the heel strike's restitution. Each is a sweep the lesson's
 * settings accept (tests/cli/test_honest.c adds it to every lesson without
 * a [sweep] and checks it). */
static void suggest_sweep(FILE *to, const struct kick_lesson *L)
{
    if (L->n_runs == 0)
        return;
    const struct kick_params *p = &L->runs[0].params;
    fputs("  [sweep]\n", to);
    if (p->actuation.profile == KICK_PROFILE_SINE)
        fputs("  x = actuation.amplitude 0 0.2 21\n  y = actuation.omega 2 20 10\n"
              "  measure = steps speed\n", to);
    else if (p->actuation.profile == KICK_PROFILE_PULSE)
        fputs("  x = actuation.amplitude 0 0.2 21\n  y = actuation.delay 0 0.5 11\n"
              "  measure = steps speed\n", to);
    else if (p->pushoff.impulse > 0)
        fputs("  x = pushoff.impulse 0 1 11\n  y = hip.stiffness 0 60 7\n"
              "  measure = steps speed\n", to);
    else if (p->run.dphi1 != 0)
        fprintf(to, "  x = run.dphi1 %.3g %.3g 11\n  y = impact.restitution 0 1 5\n"
                    "  measure = steps step_length\n", 1.5 * p->run.dphi1, 0.5 * p->run.dphi1);
    else
        fputs("  x = run.phi1 0.05 0.3 11\n  y = impact.restitution 0 1 5\n"
              "  measure = steps step_length\n", to);
}

static int write_sweep_folder(const struct kick_lesson *L, const struct kick_sweep *sw,
                              const struct kick_params *base,
                              const struct kick_sweep_result *r, const char *out, int shard,
                              int shards)
{
    char err[512];
    struct kick_outdir od;
    struct kick_folder folder;
    if (shards > 1)
        kick_folder_sweep_shard(&folder, L->stem, sw->name, shard, shards);
    else
        kick_folder_sweep(&folder, L->stem, sw->name);
    if (kick_outdir_begin(out, folder.part, folder.n, &od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_cli_say_kept(out, &folder);
        return KICK_EXIT_FAILED;
    }
    if (kick_write_sweep_csv(od.tmp_path, r, shard, shards, err, sizeof err)) {
        fprintf(stderr, "kick: %s: %s\n", od.final_path, err);
        kick_outdir_abort(&od);
        kick_cli_say_kept(out, &folder);
        return KICK_EXIT_FAILED;
    }
    if (shards <= 1) {
        const struct kick_render_module *R;
        const int drawn = kick_cli_figure_renderer(&R, err, sizeof err)
                              ? -1
                              : kick_sweep_figure_png(R, r, base, L->title ? L->title : L->stem,
                                                      od.tmp_path, err, sizeof err);
        if (drawn < 0) {
            fprintf(stderr, "kick: %s: drawing sweep.png failed: %s\n", od.final_path, err);
            kick_outdir_abort(&od);
            return kick_stop_signal ? 128 + (int)kick_stop_signal : KICK_EXIT_FAILED;
        }
        if (drawn > 0)
            fprintf(stderr, "kick: this build has no renderer; sweep.csv only\n");
    }
    if (kick_stop_signal) {
        kick_outdir_abort(&od);
        return 128 + (int)kick_stop_signal;
    }
    if (kick_outdir_commit(&od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_cli_say_kept(out, &folder);
        return KICK_EXIT_FAILED;
    }
    printf("  -> %s/%s\n", od.final_path, shards > 1 ? "" : KICK_FILE_SWEEP_CSV);
    return KICK_EXIT_OK;
}

static int run_sweep(const char *lesson, const struct kick_lesson *L, const struct kick_sweep *sw,
                     const char *out, int shard, int shards, int merge, int jobs);

int kick_cmd_sweep(int argc, char **argv)
{
    const char *lesson = NULL, *out = "out", *only = NULL;
    int shard = 0, shards = 0, merge = 0, jobs = 0;
    struct kick_cli_sets sets = {.n = 0};

    if (kick_cli_wants_help(argc, argv)) {
        fputs(usage_sweep, stdout);
        return KICK_EXIT_OK;
    }
    struct shard_option sh = {0, 0};
    const struct kick_cli_option opts[] = {
        {.name = "--shard", .type = KICK_CLI_CALL, .to = &sh, .read = read_shard},
        {.name = "--jobs", .type = KICK_CLI_INT, .to = &jobs, .lo = 1, .hi = KICK_CLI_MAX_JOBS},
        {.name = "--out", .type = KICK_CLI_TEXT, .to = &out},
        {.name = "--sweep", .type = KICK_CLI_TEXT, .to = &only},
        {.name = "--set", .type = KICK_CLI_SET, .to = &sets},
        {.name = "--merge", .type = KICK_CLI_FLAG, .to = &merge, .value = 1},
    };
    struct kick_cli_words words = {.word = &lesson, .max = 1,
                                   .too_many = "one lesson at a time, not also `%s`"};
    const int bad = kick_cli_parse(usage_sweep, opts, sizeof opts / sizeof opts[0], argc, argv,
                                   &words);
    if (bad)
        return bad;
    shard = sh.k;
    shards = sh.n;
    if (!lesson)
        return kick_cli_usage_error(usage_sweep, "%s", "sweep needs a lesson file");
    if (merge && shards)
        return kick_cli_usage_error(usage_sweep, "%s", "--merge combines the shards: give it without "
                                              "--shard");
    if (!out[0])
        return kick_cli_usage_error(usage_sweep, "%s", "--out needs a folder name");

    struct kick_lesson L;
    if (kick_cli_load_lesson(lesson, &sets, 1, 0, &L))
        return KICK_EXIT_USAGE;
    if (L.n_sweeps == 0) {
        fprintf(stderr, "%s: the lesson has no [sweep] section: add one, e.g.\n", lesson);
        suggest_sweep(stderr, &L);
        kick_lesson_free(&L);
        return KICK_EXIT_USAGE;
    }
    int status = KICK_EXIT_OK, found = 0;
    kick_cli_catch_signals();
    for (size_t k = 0; k < L.n_sweeps && !kick_stop_signal; k++) {
        const struct kick_sweep *sw = &L.sweeps[k];
        if (only && strcmp(only, sw->name))
            continue;
        found = 1;
        const int rc = run_sweep(lesson, &L, sw, out, shard, shards, merge, jobs);
        if (rc > status)
            status = rc;
    }
    if (!found) {
        fprintf(stderr, "%s: no sweep called `%s`; the sweeps are:", lesson, only);
        for (size_t k = 0; k < L.n_sweeps; k++)
            fprintf(stderr, " %s", L.sweeps[k].name[0] ? L.sweeps[k].name : "(unnamed)");
        fprintf(stderr, "\n");
        status = KICK_EXIT_USAGE;
    }
    kick_cli_render_release();
    status = kick_cli_refresh_page(out, &L, status);
    kick_lesson_free(&L);
    return status;
}

static int run_sweep(const char *lesson, const struct kick_lesson *L, const struct kick_sweep *sw,
                     const char *out, int shard, int shards, int merge, int jobs)
{
    const struct kick_run *run = sw->run[0] ? kick_lesson_find_run(L, sw->run)
                                            : (L->n_runs ? &L->runs[0] : NULL);
    if (!run) {
        fprintf(stderr, "%s:%d: the sweep's run `%s` is not a run of the lesson; the runs are:",
                lesson, sw->line, sw->run);
        kick_cli_list_runs(stderr, L);
        return KICK_EXIT_USAGE;
    }

    char err[512];
    struct kick_folder result;
    kick_folder_sweep(&result, L->stem, sw->name);
    const char *result_dir = result.part[1];
    struct kick_sweep_result r;
    if (kick_sweep_prepare(sw, &run->params, run->name, &r, err, sizeof err)) {
        fprintf(stderr, "%s:%d: %s\n", lesson, sw->line, err);
        return KICK_EXIT_USAGE;
    }
    int status = KICK_EXIT_OK;
    if (merge) {
        int n = 0;
        printf("%s/%s: merging the sweep's shards\n", L->stem, result_dir);
        if (kick_read_sweep_shards(out, L->stem, sw->name, &r, &n, &kick_stop_signal, err,
                                   sizeof err)) {
            fprintf(stderr, "kick: %s\n", err);
            status = kick_stop_signal ? kick_cli_interrupted_status() : KICK_EXIT_FAILED;
        } else {
            print_sweep_summary(&r, 0);
            status = write_sweep_folder(L, sw, &run->params, &r, out, 0, 0);
        }
    } else {
        const struct kick_sweep_options o = {jobs, shard, shards, isatty(STDERR_FILENO),
                                             &kick_stop_signal};
        const size_t n = kick_sweep_shard_cells(&r, shard, shards);
        if (shards > 1 && r.start != KICK_SWEEP_START_INITIAL)
            printf("%s/%s: shard %d of %d (%zu of %zu cells: %zu of the %d rows, as start = "
                   "%s takes whole rows) of run %s\n", L->stem, result_dir, shard, shards,
                   n, r.n_cells, n / (size_t)r.axis[0].count, r.axis[1].count,
                   r.start == KICK_SWEEP_START_CONTINUE ? "continue" : "fixpoint", run->name);
        else if (shards > 1)
            printf("%s/%s: shard %d of %d (%zu of %zu cells) of run %s\n", L->stem,
                   result_dir, shard, shards, n, r.n_cells, run->name);
        else
            printf("%s/%s: %zu cells of run %s\n", L->stem, result_dir, r.n_cells, run->name);
        fflush(stdout);
        const int rc = kick_sweep_compute(&r, &run->params, &o, err, sizeof err);
        if (rc < 0) {
            fprintf(stderr, "kick: %s\n", err);
            status = KICK_EXIT_FAILED;
        } else if (rc > 0 || kick_stop_signal) {
            fprintf(stderr, "kick: interrupted; the previous output was left as it was\n");
            status = 128 + (int)(kick_stop_signal ? kick_stop_signal : SIGINT);
        } else {
            print_sweep_summary(&r, n);
            status = write_sweep_folder(L, sw, &run->params, &r, out, shard, shards);
        }
    }
    kick_sweep_result_free(&r);
    return status;
}
