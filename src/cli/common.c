/* common.c - shared command-line plumbing; see common.h. */
#include "cli/common.h"

#include "io/page.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "io/lesson_file.h"
#include "io/outdir.h"
#include "io/paths.h"
#include "lesson/integer.h"

volatile sig_atomic_t kick_stop_signal = 0;

static void on_signal(int sig)
{
    kick_stop_signal = sig;
}

void kick_cli_catch_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    /* a file over `ulimit -f` then fails its write (EFBIG), which kick
     * reports and cleans up after, instead of killing the process midway */
    signal(SIGXFSZ, SIG_IGN);
}

int kick_cli_interrupted_status(void)
{
    return 128 + (int)(kick_stop_signal ? kick_stop_signal : SIGINT);
}

int kick_cli_wants_help(int argc, char **argv)
{
    for (int i = 0; i < argc; i++)
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
            return 1;
    return 0;
}

int kick_cli_usage_error(const char *usage, const char *fmt, const char *arg)
{
    fprintf(stderr, "kick: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n\n%s", usage);
    return KICK_EXIT_USAGE;
}

static const struct kick_cli_option *find_option(const struct kick_cli_option *opts, size_t n,
                                                 const char *a)
{
    for (size_t i = 0; i < n; i++)
        if (!strcmp(opts[i].name, a))
            return &opts[i];
    return NULL;
}

/* Stores V, the value of option O. 0, or the usage error's status. */
static int take_value(const char *usage, const struct kick_cli_option *o, const char *v)
{
    switch (o->type) {
    case KICK_CLI_TEXT:
        *(const char **)o->to = v;
        return 0;
    case KICK_CLI_INT:
        return kick_cli_int_option(usage, o->name, v, o->lo, o->hi, o->to) ? KICK_EXIT_USAGE : 0;
    case KICK_CLI_SET:
        if (kick_cli_add_set(o->to, v))
            return kick_cli_usage_error(usage, "too many --set options, at `%s`", v);
        return 0;
    case KICK_CLI_CALL:
        return o->read(usage, v, o->to);
    case KICK_CLI_FLAG:
        break;
    }
    return 0;
}

int kick_cli_parse(const char *usage, const struct kick_cli_option *opts, size_t n, int argc,
                   char **argv, struct kick_cli_words *words)
{
    for (int i = 0; i < argc; i++) {
        const char *a = argv[i];
        const struct kick_cli_option *o = find_option(opts, n, a);
        if (o && o->type == KICK_CLI_FLAG) {
            *(int *)o->to = o->value;
        } else if (o) {
            if (i + 1 >= argc)
                return kick_cli_usage_error(usage, "%s needs a value", a);
            const int rc = take_value(usage, o, argv[++i]);
            if (rc)
                return rc;
        } else if (a[0] == '-' && a[1]) {
            return kick_cli_usage_error(usage, "unknown option `%s`", a);
        } else if (words->n < words->max) {
            words->word[words->n++] = a;
        } else {
            return kick_cli_usage_error(usage, words->too_many, a);
        }
    }
    return 0;
}

int kick_cli_int_option(const char *usage, const char *opt, const char *v, int lo, int hi,
                        int *out)
{
    if (kick_int_parse_int(v, lo, hi, out) == KICK_INT_OK)
        return 0;
    char what[160];
    snprintf(what, sizeof what, "%s needs a whole number from %d to %d, not `%%s`", opt, lo, hi);
    return kick_cli_usage_error(usage, what, v);
}

int kick_cli_add_set(struct kick_cli_sets *s, const char *v)
{
    if (s->n == KICK_CLI_MAX_SETS)
        return -1;
    s->set[s->n++] = v;
    return 0;
}

int kick_cli_load_lesson(const char *path, const struct kick_cli_sets *sets, int no_pictures,
                         int records, struct kick_lesson *L)
{
    const struct kick_load_options o = {
        .sets = sets ? sets->set : NULL,
        .n_sets = sets ? sets->n : 0,
        .no_pictures = no_pictures,
        .records = records,
        .run_name_rule = kick_path_reserved_run_name,
        .lesson_stem_rule = kick_path_reserved_lesson_stem,
        .sweep_name_rule = kick_path_reserved_sweep_name,
    };
    struct kick_diags d = {0};
    int errors = kick_lesson_load_with(path, &o, L, &d);
    if (errors)
        kick_diags_print(&d, stderr);
    kick_diags_free(&d);
    if (errors) {
        kick_lesson_free(L);
        return -1;
    }
    return 0;
}

void kick_cli_list_runs(FILE *to, const struct kick_lesson *L)
{
    for (size_t i = 0; i < L->n_runs; i++)
        fprintf(to, " %s", L->runs[i].name);
    fprintf(to, "\n");
}

void kick_cli_say_solver_fix(const struct kick_params *p)
{
    char far[1024];
    const int n = kick_params_extremes(p, far, sizeof far);
    if (n)
        fprintf(stderr, "kick: the solver could not follow this run: %s %s far from the walker's "
                        "own scale, which makes its motion faster than the solver can resolve "
                        "(each is within its key's range, but not together with the rest): "
                        "bring %s nearer 1 in those units\n",
                far, n == 1 ? "is" : "are", n == 1 ? "it" : "them");
    else
        fprintf(stderr, "kick: the solver could not follow this run: raise solver.max_steps, "
                        "loosen solver.rtol and solver.atol, or try solver.method = dopri\n");
}

void kick_cli_say_kept(const char *out, const struct kick_folder *f)
{
    char path[KICK_PATH_MAX];
    size_t len = (size_t)snprintf(path, sizeof path, "%s", out);
    for (size_t i = 0; i < f->n && len < sizeof path; i++)
        len += (size_t)snprintf(path + len, sizeof path - len, "/%s", f->part[i]);
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        fprintf(stderr, "kick: the previous output in %s/ was kept as it was (its files are "
                        "from the earlier run, not this one)\n", path);
    else
        fprintf(stderr, "kick: nothing was written to %s/\n", path);
}

int kick_cli_refresh_page(const char *out, const struct kick_lesson *L, int status)
{
    char err[512];
    if (status == KICK_EXIT_OK && kick_page_refresh(out, L, err, sizeof err)) {
        fprintf(stderr, "kick: %s\n", err);
        return KICK_EXIT_FAILED;
    }
    return status;
}
