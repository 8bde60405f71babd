/* ini.c - kick's INI reader (the dialect is described in ini.h). */
#include "lesson/ini.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

/* s without its trailing white space, cut in place. */
static char *cut_trailing_space(char *s)
{
    size_t n = strlen(s);
    while (n && isspace((unsigned char)s[n - 1]))
        s[--n] = '\0';
    return s;
}

static char *skip_space(char *s)
{
    while (*s && isspace((unsigned char)*s))
        s++;
    return s;
}

/* The first of STOPS in s (any, when STOPS is NULL: none), or where a
 * comment (`;` after white space) starts, or the end of s. */
static char *find_stop(char *s, const char *stops)
{
    int after_space = 0;
    while (*s && !(stops && strchr(stops, *s)) && !(after_space && *s == ';')) {
        after_space = isspace((unsigned char)*s);
        s++;
    }
    return s;
}

int kick_ini_parse(kick_ini_reader reader, void *stream, kick_ini_handler handler,
                   void *user)
{
    return kick_ini_parse_lines(reader, stream, handler, user, KICK_INI_LINE);
}

int kick_ini_parse_lines(kick_ini_reader reader, void *stream, kick_ini_handler handler,
                         void *user, size_t line_size)
{
    if (line_size < 4 || line_size > (size_t)1 << 20)
        return -1;
    char *buffers = calloc(3, line_size);
    if (!buffers)
        return -1;
    char *line = buffers, *section = buffers + line_size;
    char *prev_name = buffers + 2 * line_size; /* the key indented lines continue, "" none */
    int lineno = 0, first_error = 0;

    while (reader(line, (int)line_size, stream)) {
        lineno++;
        char *start = line;
        if (lineno == 1 && !strncmp(start, "\xEF\xBB\xBF", 3))
            start += 3;
        start = skip_space(cut_trailing_space(start));
        int ok = 1;
        if (!*start || *start == ';' || *start == '#') {
            /* blank or a comment */
        } else if (prev_name[0] && start > line) {
            ok = handler(user, section, prev_name, start);
        } else if (*start == '[') {
            char *end = find_stop(start + 1, "]");
            if (*end == ']') {
                *end = '\0';
                memmove(section, start + 1, strlen(start + 1) + 1);
                prev_name[0] = '\0';
            } else {
                ok = 0;
            }
        } else {
            char *end = find_stop(start, "=:");
            if (*end == '=' || *end == ':') {
                *end = '\0';
                char *name = cut_trailing_space(start);
                char *value = end + 1;
                *find_stop(value, NULL) = '\0';
                value = cut_trailing_space(skip_space(value));
                memmove(prev_name, name, strlen(name) + 1);
                ok = handler(user, section, name, value);
            } else {
                ok = 0;
            }
        }
        if (!ok && !first_error)
            first_error = lineno;
    }
    free(buffers);
    return first_error;
}
