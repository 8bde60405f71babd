/* check.c - `kick check`: read and validate lessons without simulating, as
 * `kick run` with the same options would read them. */
#include <stdio.h>
#include <string.h>

#include "cli/commands.h"
#include "cli/common.h"
#include "lesson/lesson.h"

static const char usage_check[] =
    "usage: kick check LESSON... [--set S.K=V]... [--no-pictures]\n"
    "\n"
    "Reads and validates each lesson without simulating, as `kick run` with the\n"
    "same --set and --no-pictures would; prints every problem as FILE:LINE:\n"
    "message and exits 2 if there was any, 0 otherwise.\n"
    "\n"
    "  --set SECTION.KEY=VALUE  override a setting in every run, RUN.SECTION.KEY=VALUE\n"
    "               in the run called RUN only (see kick run --help)\n"
    "  --no-pictures  check as for a run that draws no pictures (no frame-count\n"
    "               limit); --no-frames is its old name\n"
    "\n"
    "example: kick check lessons/*.lesson\n";

int kick_cmd_check(int argc, char **argv)
{
    if (kick_cli_wants_help(argc, argv)) {
        fputs(usage_check, stdout);
        return KICK_EXIT_OK;
    }
    struct kick_cli_sets sets = {.n = 0};
    const char *lessons[64];
    int no_pictures = 0;
    const struct kick_cli_option opts[] = {
        {.name = "--set", .type = KICK_CLI_SET, .to = &sets},
        {.name = "--no-pictures", .type = KICK_CLI_FLAG, .to = &no_pictures, .value = 1},
        {.name = "--no-frames", .type = KICK_CLI_FLAG, .to = &no_pictures, .value = 1},
    };
    struct kick_cli_words words = {.word = lessons, .max = 64,
                                   .too_many = "too many lessons at once (at most 64), at `%s`"};
    const int bad = kick_cli_parse(usage_check, opts, sizeof opts / sizeof opts[0], argc, argv,
                                   &words);
    if (bad)
        return bad;
    const int n = words.n;
    if (n == 0)
        return kick_cli_usage_error(usage_check, "%s", "check needs a lesson file");
    int status = KICK_EXIT_OK;
    for (int i = 0; i < n; i++) {
        struct kick_lesson L;
        if (kick_cli_load_lesson(lessons[i], &sets, no_pictures, 1, &L)) {
            status = KICK_EXIT_USAGE;
            continue;
        }
        printf("%s: ok, %zu run%s\n", lessons[i], L.n_runs, L.n_runs == 1 ? "" : "s");
        kick_lesson_free(&L);
    }
    return status;
}
