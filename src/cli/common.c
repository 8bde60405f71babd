/* common.c - shared command-line plumbing; see common.h. */
#include "cli/common.h"

#include <stdio.h>
#include <string.h>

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

int kick_cli_load_lesson(const char *path, struct kick_lesson *L)
{
    struct kick_diags d = {0};
    int errors = kick_lesson_load(path, L, &d);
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
