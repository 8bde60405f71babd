/* main.c - the kick command line's entry: dispatch to the commands of
 * cli/ (docs/design.md, "Command line (stable)").
 *
 *   kick                         runs the default lesson into out/
 *   kick run LESSON... [--run NAME] [--out DIR] [--no-pictures] [--set S.K=V]...
 *   kick check LESSON...
 *   kick fixpoint LESSON [--run NAME] [--out DIR]
 *   kick sweep LESSON [--shard K/N] [--merge] [--jobs N] [--out DIR]
 *   kick keys [--markdown]
 *
 * Exit status: 0 success; 1 a simulation or rendering failed; 2 bad usage
 * or a bad lesson file; 128 + signal number when interrupted.
 */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "kick_config.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "io/outdir.h"

#define DEFAULT_LESSON "lessons/04-actuated-gait.lesson"

static const char usage_main[] =
    "kick " KICK_VERSION " - a quasi-passive bipedal walker, simulated and drawn for a class\n"
    "\n"
    "usage: kick                        render the default lesson into out/\n"
    "       kick run LESSON... [--run NAME] [--out DIR] [--no-pictures] [--set S.K=V]\n"
    "       kick check LESSON...        validate lesson files, print every error\n"
    "       kick fixpoint LESSON [--run NAME] [--out DIR]   periodic gait and its stability\n"
    "       kick sweep LESSON [--shard K/N] [--merge] [--jobs N] [--out DIR]\n"
    "                                   the lesson's [sweep] grid, sweep.csv and sweep.png\n"
    "       kick keys [--markdown]      every lesson key with unit, range and default\n"
    "       kick --version | --help | COMMAND --help\n"
    "\n"
    "example: kick run lessons/02-first-step.lesson --no-pictures\n";

static const char *default_lesson(void)
{
    static char path[KICK_PATH_MAX];
    struct stat st;
    if (stat(DEFAULT_LESSON, &st) == 0)
        return DEFAULT_LESSON;
    snprintf(path, sizeof path, "%s/%s", KICK_SOURCE_ROOT, DEFAULT_LESSON);
    return path;
}

int main(int argc, char **argv)
{
    kick_cli_catch_signals();
    if (argc < 2) {
        char *def[1] = {(char *)default_lesson()};
        return kick_cmd_run(1, def);
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--version")) {
        printf("kick %s\n", KICK_VERSION);
        return KICK_EXIT_OK;
    }
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) {
        fputs(usage_main, stdout);
        return KICK_EXIT_OK;
    }
    if (!strcmp(cmd, "run"))
        return kick_cmd_run(argc - 2, argv + 2);
    if (!strcmp(cmd, "check"))
        return kick_cmd_check(argc - 2, argv + 2);
    if (!strcmp(cmd, "keys"))
        return kick_cmd_keys(argc - 2, argv + 2);
    if (!strcmp(cmd, "fixpoint"))
        return kick_cmd_fixpoint(argc - 2, argv + 2);
    if (!strcmp(cmd, "sweep"))
        return kick_cmd_sweep(argc - 2, argv + 2);
    fprintf(stderr, "kick: unknown command `%s`\n\n%s", cmd, usage_main);
    return KICK_EXIT_USAGE;
}
