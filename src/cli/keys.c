/* keys.c - `kick keys`: every lesson key from the parser's own table. */
#include <stdio.h>
#include <string.h>

#include "cli/commands.h"
#include "cli/common.h"
#include "lesson/lesson.h"

static const char usage_keys[] =
    "usage: kick keys [--markdown]\n"
    "\n"
    "Lists every lesson-file key with its unit, range, default and meaning,\n"
    "from the table the parser itself uses. --markdown prints a table for docs/lessons.md.\n"
    "\n"
    "example: kick keys --markdown > keys.md\n";


int kick_cmd_keys(int argc, char **argv)
{
    int markdown = 0;
    if (kick_cli_wants_help(argc, argv)) {
        fputs(usage_keys, stdout);
        return KICK_EXIT_OK;
    }
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--markdown"))
            markdown = 1;
        else
            return kick_cli_usage_error(usage_keys, "unknown argument `%s`", argv[i]);
    }
    size_t n;
    const struct kick_key_doc *k = kick_key_docs(&n);
    if (markdown) {
        printf("| section | key | unit | range | default | meaning |\n"
               "|---|---|---|---|---|---|\n");
        for (size_t i = 0; i < n; i++) {
            const char *cells[4] = {k[i].unit, k[i].range, k[i].deflt, k[i].doc};
            printf("| `[%s]` | `%s` |", k[i].section, k[i].key);
            for (int c = 0; c < 4; c++) {
                putchar(' ');
                for (const char *q = cells[c]; *q; q++) {
                    if (*q == '|')
                        putchar('\\'); /* a bar inside a cell must not end it */
                    putchar(*q);
                }
                fputs(" |", stdout);
            }
            putchar('\n');
        }
        return KICK_EXIT_OK;
    }
    for (size_t i = 0; i < n; i++)
        printf("%s.%s (%s; %s; default %s): %s\n", k[i].section, k[i].key,
               k[i].unit[0] ? k[i].unit : "-", k[i].range, k[i].deflt[0] ? k[i].deflt : "none",
               k[i].doc);
    return KICK_EXIT_OK;
}

