/* diag.c - the list of problems found in lesson files, printed as
 * `FILE:LINE: message` (or `FILE: message` for the whole file). */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/lesson.h"

void kick_diags_add(struct kick_diags *d, const char *file, int line,
                    const char *fmt, ...)
{
    if (!d)
        return;
    if (d->count == d->cap) {
        size_t cap = d->cap ? 2 * d->cap : 16;
        struct kick_diag *items = realloc(d->items, cap * sizeof *items);
        if (!items)
            return; /* out of memory: the diagnostic is lost, not the program */
        d->items = items;
        d->cap = cap;
    }
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0)
        return;
    char *message = malloc((size_t)n + 1);
    char *name = strdup(file ? file : "kick");
    if (!message || !name) {
        free(message);
        free(name);
        return;
    }
    va_start(ap, fmt);
    vsnprintf(message, (size_t)n + 1, fmt, ap);
    va_end(ap);
    d->items[d->count++] = (struct kick_diag){ .file = name, .line = line, .message = message };
}

void kick_diags_print(const struct kick_diags *d, FILE *to)
{
    if (!d)
        return;
    for (size_t i = 0; i < d->count; i++) {
        const struct kick_diag *g = &d->items[i];
        if (g->line > 0)
            fprintf(to, "%s:%d: %s\n", g->file, g->line, g->message);
        else
            fprintf(to, "%s: %s\n", g->file, g->message);
    }
}

void kick_diags_free(struct kick_diags *d)
{
    if (!d)
        return;
    for (size_t i = 0; i < d->count; i++) {
        free(d->items[i].file);
        free(d->items[i].message);
    }
    free(d->items);
    d->items = NULL;
    d->count = d->cap = 0;
}
