/* test_ini_libinih.c - kick's INI reader reads what libinih 55 reads.
 *
 * kick's reader (lesson/ini.c) replaced libinih, whose source the web build
 * cannot fetch, and keeps its dialect so that no lesson reads differently.
 * This test holds it to that where libinih is installed: random texts made
 * of the pieces the dialect turns on (white space, `;`, `#`, brackets, `=`,
 * `:`, carriage returns, byte-order marks, lines longer than the buffer)
 * go through both, and every handler call (section, name, value) and the
 * first error line must be the same. libinih cuts the section and the
 * previous key's name at 49 bytes, which parse.c never reads; only those
 * 49 are compared. Prints how many texts it read. */
#include <ini.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ini_text.h"
#include "lesson/ini.h"

#define TEXTS 300000

struct calls {
    char log[1 << 15];
    size_t n;
    int count, refuse_every; /* the handler refuses every refuse_every-th call */
};

static int record(void *user, const char *section, const char *name, const char *value)
{
    struct calls *c = user;
    c->count++;
    int w = snprintf(c->log + c->n, sizeof c->log - c->n, "[%.49s]{%.49s}=<%s>\n", section,
                     name, value);
    if (w > 0 && (size_t)w < sizeof c->log - c->n)
        c->n += (size_t)w;
    return c->refuse_every ? c->count % c->refuse_every : 1;
}

/* A random text of the dialect's pieces into t (size bytes). */
static void make_text(char *t, size_t size, unsigned *seed)
{
    static const char *const pieces[] = {
        " ", "\t", ";", "#", "[", "]", "=", ":", "a", "b", "\r", "\n", "\n", "\n",
        "\xEF\xBB\xBF", "  ", "key", " = ", "[run x]", " ; c", "\v", "\f", "x y",
        "mass = 2.5", "[model]", "  more text",
    };
    const size_t n_pieces = sizeof pieces / sizeof pieces[0];
    size_t n = 0;
    int len = rand_r(seed) % 40;
    if (rand_r(seed) % 50 == 0)
        len += 200; /* lines longer than the buffer, in pieces */
    for (int k = 0; k < len; k++) {
        const char *p = rand_r(seed) % 100 == 0 ? "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
                                                  "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaa"
                                                : pieces[(size_t)rand_r(seed) % n_pieces];
        size_t m = strlen(p);
        if (n + m >= size)
            break;
        memcpy(t + n, p, m);
        n += m;
    }
    t[n] = '\0';
}

static void print_text(const char *t)
{
    for (; *t; t++)
        printf(*t >= 32 && *t < 127 ? "%c" : "\\x%02x", (unsigned char)*t);
    printf("\n");
}

int main(void)
{
    static char text[4096];
    static struct calls theirs, ours;
    unsigned seed = 36;
    for (long i = 0; i < TEXTS; i++) {
        make_text(text, sizeof text, &seed);
        int refuse = rand_r(&seed) % 4;
        theirs = (struct calls){ .refuse_every = refuse };
        ours = (struct calls){ .refuse_every = refuse };
        struct ini_text a = { text }, b = { text };
        int rc_theirs = ini_parse_stream(ini_text_line, &a, record, &theirs);
        int rc_ours = kick_ini_parse(ini_text_line, &b, record, &ours);
        if (rc_theirs != rc_ours || theirs.n != ours.n || memcmp(theirs.log, ours.log, ours.n)) {
            printf("text %ld reads differently: first error line %d (libinih), %d (kick)\n", i,
                   rc_theirs, rc_ours);
            print_text(text);
            printf("libinih:\n%s\nkick:\n%s\n", theirs.log, ours.log);
            return 1;
        }
    }
    printf("%d texts read alike by libinih and kick's reader\n", TEXTS);
    return 0;
}
