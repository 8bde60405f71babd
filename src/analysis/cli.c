/* cli.c - `kick fixpoint` and `kick sweep`; see cli.h. */
#include "analysis/cli.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "analysis/fixpoint.h"
#include "analysis/stride.h"
#include "cli/common.h"
#include "cli/sweep_figure.h"
#include "io/outdir.h"
#include "io/page.h"
#include "lesson/lesson.h"

static void list_runs(FILE *to, const struct kick_lesson *L)
{
    for (size_t i = 0; i < L->n_runs; i++)
        fprintf(to, " %s", L->runs[i].name);
    fprintf(to, "\n");
}

/* Hard-links every entry of folder `from` except `skip` into folder `to`
 * (subfolders recreated and filled the same way), so that writing one file
 * into a run's output folder through a fresh temporary folder keeps what
 * `kick run` put there. Symbolic links are not followed or kept. */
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
        struct stat st;
        if (fstatat(from, n, &st, AT_SYMLINK_NOFOLLOW) != 0)
            continue;
        if (S_ISREG(st.st_mode)) {
            if (linkat(from, n, to, n, 0) != 0)
                rc = -1;
        } else if (S_ISDIR(st.st_mode)) {
            if (mkdirat(to, n, 0777) != 0 && errno != EEXIST) {
                rc = -1;
                continue;
            }
            int sf = openat(from, n, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            int tf = openat(to, n, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
            if (sf < 0 || tf < 0 || keep_tree(sf, tf, NULL) != 0)
                rc = -1;
            if (sf >= 0)
                close(sf);
            if (tf >= 0)
                close(tf);
        }
    }
    closedir(d);
    return rc;
}

static int keep_old_output(const struct kick_outdir *od, const char *skip)
{
    int from = openat(od->parent_fd, od->name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (from < 0)
        return errno == ENOENT ? 0 : -1;
    int to = openat(od->parent_fd, od->tmp_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    int rc = to >= 0 ? keep_tree(from, to, skip) : -1;
    close(from);
    if (to >= 0)
        close(to);
    return rc;
}

/* ---- fixpoint ------------------------------------------------------------ */

static const char usage_fixpoint[] =
    "usage: kick fixpoint LESSON [--run NAME] [--out DIR] [--verbose]\n"
    "\n"
    "Searches the period-one gait of each run (or only --run NAME): the state just\n"
    "after a heel strike that the next step brings back exactly. Newton's method\n"
    "(KINSOL, with a line search) starts from the run's initial state; each\n"
    "evaluation simulates one step. Prints the gait (stance angle alpha, rates,\n"
    "period, step length, speed, cost of transport) and the eigenvalues of the\n"
    "step-to-step map's Jacobian: the gait is stable when all have modulus < 1.\n"
    "Writes OUT/<lesson>/<run>/fixpoint.csv, keeping the other files of that folder.\n"
    "\n"
    "  --run NAME   only the run called NAME\n"
    "  --out DIR    output folder (default out)\n"
    "  --verbose    print every step simulated by the search\n"
    "\n"
    "Exit status: 0 every gait was found, 1 one was not (the residual reached is\n"
    "printed), 2 bad usage or lesson.\n"
    "\n"
    "example: kick fixpoint lessons/05-periodic-gait.lesson --run downhill --out /tmp/kick\n";

static int fixpoint_one(const struct kick_lesson *L, const struct kick_run *r,
                        const char *out, int verbose)
{
    struct kick_stride_map m;
    struct kick_fixpoint fp;
    double x0[KICK_STRIDE_MAX_DIM];
    char err[512];
    const struct kick_fixpoint_options o = {0.0, 0, verbose};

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
    const char *dirs[2] = {L->stem, r->name};
    if (kick_outdir_begin(out, dirs, 2, &od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        return KICK_EXIT_FAILED;
    }
    if (keep_old_output(&od, "fixpoint.csv") != 0) {
        fprintf(stderr, "kick: %s: cannot keep its other files: %s\n", od.final_path,
                strerror(errno));
        kick_outdir_abort(&od);
        return KICK_EXIT_FAILED;
    }
    if (kick_fixpoint_write_csv(od.tmp_path, &fp, err, sizeof err)
        || kick_outdir_commit(&od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_outdir_abort(&od);
        return KICK_EXIT_FAILED;
    }
    printf("  -> %s/fixpoint.csv\n", od.final_path);
    return KICK_EXIT_OK;
}

/* After a command wrote into OUT without trouble: the lesson's page (when
 * it has one) shows what it wrote. */
static int refresh_page(const char *out, const struct kick_lesson *L, int status)
{
    char err[512];
    if (status == KICK_EXIT_OK && kick_page_refresh(out, L, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        return KICK_EXIT_FAILED;
    }
    return status;
}

int kick_cmd_fixpoint(int argc, char **argv)
{
    const char *lesson = NULL, *only = NULL, *out = "out";
    int verbose = 0;

    if (kick_cli_wants_help(argc, argv)) {
        fputs(usage_fixpoint, stdout);
        return KICK_EXIT_OK;
    }
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--run") || !strcmp(a, "--out")) {
            if (i + 1 >= argc)
                return kick_cli_usage_error(usage_fixpoint, "%s needs a value", a);
            if (!strcmp(a, "--run"))
                only = argv[++i];
            else
                out = argv[++i];
        } else if (!strcmp(a, "--verbose")) {
            verbose = 1;
        } else if (a[0] == '-' && a[1]) {
            return kick_cli_usage_error(usage_fixpoint, "unknown option `%s`", a);
        } else if (lesson) {
            return kick_cli_usage_error(usage_fixpoint, "one lesson at a time, not also `%s`", a);
        } else {
            lesson = a;
        }
    }
    if (!lesson)
        return kick_cli_usage_error(usage_fixpoint, "%s", "fixpoint needs a lesson file");
    if (!out[0])
        return kick_cli_usage_error(usage_fixpoint, "%s", "--out needs a folder name");

    struct kick_lesson L;
    if (kick_cli_load_lesson(lesson, &L))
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
        list_runs(stderr, &L);
        status = KICK_EXIT_USAGE;
    }
    status = refresh_page(out, &L, status);
    kick_lesson_free(&L);
    return status;
}

/* ---- sweep --------------------------------------------------------------- */

static const char usage_sweep[] =
    "usage: kick sweep LESSON [--sweep NAME] [--shard K/N] [--merge] [--jobs N] [--out DIR]\n"
    "\n"
    "Runs the lesson's [sweep] grids (each [sweep NAME] section, or only --sweep NAME;\n"
    "a named sweep writes to sweep-NAME/ instead of sweep/): every cell is the sweep's run with the axis\n"
    "values set, started from its initial state or its periodic gait, simulated and\n"
    "measured (steps, outcome, lambda_max, speed, step_length, energy_per_step,\n"
    "cost_of_transport, alpha). Writes OUT/<lesson>/sweep/sweep.csv, one row per\n"
    "cell, and sweep.png when the build has the renderer.\n"
    "\n"
    "  --sweep NAME only the sweep [sweep NAME]\n"
    "  --jobs N     cells computed at once (default: the number of cores)\n"
    "  --shard K/N  compute only the K-th of N interleaved slices of the cells\n"
    "               (cell i when i mod N = K - 1) and write\n"
    "               OUT/<lesson>/sweep-shards/K-of-N/sweep-K-of-N.csv\n"
    "  --merge      combine the N shards (all must be there, from the same settings)\n"
    "               into OUT/<lesson>/sweep/sweep.csv and sweep.png\n"
    "  --out DIR    output folder (default out)\n"
    "\n"
    "examples: kick sweep lessons/05-when-and-where.lesson --sweep delay --jobs 2\n"
    "          for k in 1 2 3 4; do kick sweep L.lesson --shard $k/4; done; "
    "kick sweep L.lesson --merge\n";

static int parse_shard(const char *v, int *k, int *n)
{
    int used = 0;
    if (sscanf(v, "%d/%d%n", k, n, &used) != 2 || v[used] != '\0')
        return -1;
    return *n >= 1 && *k >= 1 && *k <= *n && *n <= 100000 ? 0 : -1;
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
    const size_t b = kick_sweep_best(r);
    if (b != (size_t)-1) {
        const size_t nx = (size_t)r->axis[0].count;
        printf("  best %s: %.6g at %s = %s", kick_measure_name(r->measure[0]),
               kick_sweep_value(r, b, r->measure[0]), r->axis[0].key,
               r->axis[0].text[b % nx]);
        if (r->n_axes == 2)
            printf(", %s = %s", r->axis[1].key, r->axis[1].text[b / nx]);
        printf("\n");
    }
}

/* The folders of sweep SW below OUT/<stem>/: sweep (or sweep-NAME) for the
 * result, sweep-shards (or sweep-NAME-shards) for the shards. */
static void sweep_folders(const struct kick_sweep *sw, char *result, char *shards, size_t n)
{
    if (sw->name[0]) {
        snprintf(result, n, "sweep-%s", sw->name);
        snprintf(shards, n, "sweep-%s-shards", sw->name);
    } else {
        snprintf(result, n, "sweep");
        snprintf(shards, n, "sweep-shards");
    }
}

static int write_sweep_folder(const struct kick_lesson *L, const struct kick_sweep *sw,
                              const struct kick_params *base,
                              const struct kick_sweep_result *r, const char *out, int shard,
                              int shards)
{
    char err[512], name[64], result_dir[KICK_NAME_MAX + 16], shards_dir[KICK_NAME_MAX + 16];
    struct kick_outdir od;
    const char *dirs[3];
    size_t nd;
    sweep_folders(sw, result_dir, shards_dir, sizeof result_dir);
    if (shards > 1) {
        snprintf(name, sizeof name, "%d-of-%d", shard, shards);
        dirs[0] = L->stem;
        dirs[1] = shards_dir;
        dirs[2] = name;
        nd = 3;
    } else {
        dirs[0] = L->stem;
        dirs[1] = result_dir;
        nd = 2;
    }
    if (kick_outdir_begin(out, dirs, nd, &od, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        return KICK_EXIT_FAILED;
    }
    if (kick_sweep_write_csv(od.tmp_path, r, shard, shards, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        kick_outdir_abort(&od);
        return KICK_EXIT_FAILED;
    }
    if (shards <= 1) {
        const int drawn = kick_sweep_figure_png(r, base, L->title ? L->title : L->stem,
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
        return KICK_EXIT_FAILED;
    }
    printf("  -> %s/%s\n", od.final_path, shards > 1 ? "" : "sweep.csv");
    return KICK_EXIT_OK;
}

static int run_sweep(const char *lesson, const struct kick_lesson *L, const struct kick_sweep *sw,
                     const char *out, int shard, int shards, int merge, int jobs);

int kick_cmd_sweep(int argc, char **argv)
{
    const char *lesson = NULL, *out = "out", *only = NULL;
    int shard = 0, shards = 0, merge = 0, jobs = 0;

    if (kick_cli_wants_help(argc, argv)) {
        fputs(usage_sweep, stdout);
        return KICK_EXIT_OK;
    }
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--shard") || !strcmp(a, "--jobs") || !strcmp(a, "--out")
            || !strcmp(a, "--sweep")) {
            if (i + 1 >= argc)
                return kick_cli_usage_error(usage_sweep, "%s needs a value", a);
            const char *v = argv[++i];
            if (!strcmp(a, "--out")) {
                out = v;
            } else if (!strcmp(a, "--sweep")) {
                only = v;
            } else if (!strcmp(a, "--jobs")) {
                char *end;
                long j = strtol(v, &end, 10);
                if (*end || j < 1 || j > 1024)
                    return kick_cli_usage_error(usage_sweep, "--jobs needs a number 1..1024, not `%s`",
                                       v);
                jobs = (int)j;
            } else if (parse_shard(v, &shard, &shards)) {
                return kick_cli_usage_error(usage_sweep, "--shard needs K/N with 1 <= K <= N, not `%s`",
                                   v);
            }
        } else if (!strcmp(a, "--merge")) {
            merge = 1;
        } else if (a[0] == '-' && a[1]) {
            return kick_cli_usage_error(usage_sweep, "unknown option `%s`", a);
        } else if (lesson) {
            return kick_cli_usage_error(usage_sweep, "one lesson at a time, not also `%s`", a);
        } else {
            lesson = a;
        }
    }
    if (!lesson)
        return kick_cli_usage_error(usage_sweep, "%s", "sweep needs a lesson file");
    if (merge && shards)
        return kick_cli_usage_error(usage_sweep, "%s", "--merge combines the shards: give it without "
                                              "--shard");
    if (!out[0])
        return kick_cli_usage_error(usage_sweep, "%s", "--out needs a folder name");

    struct kick_lesson L;
    if (kick_cli_load_lesson(lesson, &L))
        return KICK_EXIT_USAGE;
    if (L.n_sweeps == 0) {
        fprintf(stderr, "%s: the lesson has no [sweep] section: add one, e.g.\n"
                        "  [sweep]\n  x = actuation.amplitude 0 0.2 21\n"
                        "  y = actuation.delay 0 0.5 11\n  measure = steps speed\n", lesson);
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
    status = refresh_page(out, &L, status);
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
        list_runs(stderr, L);
        return KICK_EXIT_USAGE;
    }

    char err[512], result_dir[KICK_NAME_MAX + 16], shards_dir[KICK_NAME_MAX + 16];
    sweep_folders(sw, result_dir, shards_dir, sizeof result_dir);
    struct kick_sweep_result r;
    if (kick_sweep_prepare(sw, &run->params, run->name, &r, err, sizeof err)) {
        fprintf(stderr, "%s:%d: %s\n", lesson, sw->line, err);
        return KICK_EXIT_USAGE;
    }
    int status = KICK_EXIT_OK;
    if (merge) {
        int n = 0;
        printf("%s/%s: merging the sweep's shards\n", L->stem, result_dir);
        if (kick_sweep_read_shards(out, L->stem, shards_dir, &r, &n, err, sizeof err)) {
            fprintf(stderr, "kick: %s\n", err);
            status = KICK_EXIT_FAILED;
        } else {
            print_sweep_summary(&r, 0);
            status = write_sweep_folder(L, sw, &run->params, &r, out, 0, 0);
        }
    } else {
        const struct kick_sweep_options o = {jobs, shard, shards, isatty(STDERR_FILENO),
                                             &kick_stop_signal};
        size_t n = shards > 1 ? (r.n_cells + (size_t)shards - (size_t)shard) / (size_t)shards
                              : r.n_cells;
        if (shards > 1)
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
