/* live.c - kick live's entry point; see live.h. Each step is kick run's
 * (run.c's run_lesson and write_run) for one run without frames, so that
 * the page reports what the command line does. */
#include "cli/live.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "analysis/start.h"
#include "cli/common.h"
#include "io/digest.h"
#include "io/paths.h"
#include "io/results.h"
#include "kick_config.h"
#include "lesson/lesson.h"
#include "sim/sim.h"

static char *messages;

static void say(const char *fmt, const char *a, const char *b, const char *c)
{
    free(messages);
    messages = NULL;
    const int n = snprintf(NULL, 0, fmt, a, b, c);
    if (n >= 0 && (messages = malloc((size_t)n + 1)) != NULL)
        snprintf(messages, (size_t)n + 1, fmt, a, b, c);
}

const char *kick_live_messages(void)
{
    return messages ? messages : "";
}

/* The lesson's problems as kick_diags_print words them for the command line. */
static void say_diags(const struct kick_diags *d)
{
    free(messages);
    messages = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&messages, &len);
    if (!f)
        return;
    kick_diags_print(d, f);
    fclose(f);
}

static int simulate(const struct kick_lesson *L, const struct kick_run *r, const char *dir)
{
    char err[700];
    struct kick_params p = r->params;
    /* as kick run --no-pictures samples it: on the frame clock */
    const int spf = 1;
    const struct kick_sim_options so = {kick_sample_dt(&p) / spf, 1, NULL, 0, NULL, 0};
    const int search = p.run.start == KICK_START_FIXPOINT;
    const struct kick_start_options start = {.search = search, .initial_when_none = 1};
    struct kick_start_how *st = calloc(1, sizeof *st);
    struct kick_trajectory tr;
    memset(&tr, 0, sizeof tr);
    int rc = -1;
    if (!st) {
        say("%s: out of memory%s%s", L->path, "", "");
    } else if (kick_start_run(&p, &so, &start, st, &tr, err, sizeof err) != 0) {
        say("%s: [run %s]: %s", L->path, r->name, err);
    } else if (st->sim_rc != 0) {
        say("%s: [run %s]: %s", L->path, r->name, tr.reason);
    } else if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        say("kick: cannot make %s: %s%s", dir, strerror(errno), "");
    } else {
        char sha256[KICK_SHA256_HEX], how[700];
        kick_sha256_hex(L->text, L->text_len, sha256);
        kick_start_describe(st, how, sizeof how);
        const struct kick_provenance prov = {
            .version = KICK_VERSION,
            .lesson_path = L->path,
            .lesson_sha256 = sha256,
            .run = r->name,
            .settings = &r->params,
            .start = search ? how : NULL,
        };
        if (kick_write_results(dir, &prov, &p, &tr, spf, err, sizeof err))
            say("kick: %s: %s%s", dir, err, "");
        else
            rc = 0;
    }
    kick_trajectory_free(&tr);
    free(st);
    return rc;
}

const char *kick_live_edit(const char *text, const char *edits)
{
    static char *edited;
    free(edited);
    edited = NULL;
    say("%s%s%s", "", "", "");
    enum { MAX = KICK_TRY_MAX_EDITS * 4 };
    const char *list[MAX];
    char *copy = strdup(edits), *next = copy;
    size_t n = 0;
    while (next && n < MAX) {
        list[n++] = next;
        next = strchr(next, '\n');
        if (next)
            *next++ = '\0';
    }
    char err[512];
    if (!copy)
        say("out of memory%s%s%s", "", "", "");
    else if (next)
        say("too many edits at once (at most %s)%s%s", "32", "", "");
    else if ((edited = kick_lesson_edit_text(text, list, n, err, sizeof err)) == NULL)
        say("%s%s%s", err, "", "");
    free(copy);
    return edited;
}

int kick_live_run(const char *name, const char *text, const char *run, const char *dir)
{
    say("%s%s%s", "", "", "");
    /* as kick run --no-pictures reads a lesson (cli/common.c's kick_cli_load_lesson) */
    const struct kick_load_options o = {
        .no_pictures = 1,
        .run_name_rule = kick_path_reserved_run_name,
        .lesson_stem_rule = kick_path_reserved_lesson_stem,
        .sweep_name_rule = kick_path_reserved_sweep_name,
    };
    struct kick_lesson L;
    struct kick_diags d = {0};
    const int errors = kick_lesson_load_text_with(name, text, strlen(text), &o, &L, &d);
    if (errors)
        say_diags(&d);
    kick_diags_free(&d);
    if (errors)
        return errors;
    int rc = 0;
    if (run) {
        const struct kick_run *r = kick_lesson_find_run(&L, run);
        if (!r) {
            char runs[KICK_MAX_RUNS * (KICK_NAME_MAX + 1) + 1] = "";
            for (size_t i = 0; i < L.n_runs; i++) {
                strcat(runs, " ");
                strcat(runs, L.runs[i].name);
            }
            say("%s: no run called `%s`; the runs are:%s", name, run, runs);
            rc = -1;
        } else {
            rc = simulate(&L, r, dir);
        }
    }
    kick_lesson_free(&L);
    return rc;
}
