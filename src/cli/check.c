/* check.c - `kick check`: read and validate lessons without simulating. */
#include <stdio.h>

#include "cli/commands.h"
#include "cli/common.h"
#include "lesson/lesson.h"

static const char usage_check[] =
    "usage: kick check LESSON...\n"
    "\n"
    "Reads and validates each lesson without simulating; prints every problem as\n"
    "FILE:LINE: message and exits 2 if there was any, 0 otherwise.\n"
    "\n"
    "example: kick check lessons/*.lesson\n";

int kick_cmd_check(int argc, char **argv)
{
    if (kick_cli_wants_help(argc, argv)) {
        fputs(usage_check, stdout);
        return KICK_EXIT_OK;
    }
    if (argc == 0)
        return kick_cli_usage_error(usage_check, "%s", "check needs a lesson file");
    int status = KICK_EXIT_OK;
    for (int i = 0; i < argc; i++) {
        if (argv[i][0] == '-' && argv[i][1])
            return kick_cli_usage_error(usage_check, "unknown option `%s`", argv[i]);
        struct kick_lesson L;
        struct kick_diags d = {0};
        if (kick_lesson_load(argv[i], &L, &d)) {
            kick_diags_print(&d, stderr);
            status = KICK_EXIT_USAGE;
        } else {
            printf("%s: ok, %zu run%s\n", argv[i], L.n_runs, L.n_runs == 1 ? "" : "s");
        }
        kick_diags_free(&d);
        kick_lesson_free(&L);
    }
    return status;
}

