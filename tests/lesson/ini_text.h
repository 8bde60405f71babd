/* ini_text.h - a kick_ini_reader over a string, for the INI reader's tests:
 * hands TEXT over a line at a time, as fgets does (at most SIZE - 1 bytes,
 * the newline included). */
#ifndef KICK_TESTS_INI_TEXT_H
#define KICK_TESTS_INI_TEXT_H

struct ini_text {
    const char *p; /* what is left to read */
};

static char *ini_text_line(char *line, int size, void *stream)
{
    struct ini_text *t = stream;
    if (!*t->p)
        return NULL;
    int n = 0;
    while (n < size - 1 && t->p[n] && (n == 0 || t->p[n - 1] != '\n')) {
        line[n] = t->p[n];
        n++;
    }
    line[n] = '\0';
    t->p += n;
    return line;
}

#endif
