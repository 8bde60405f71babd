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

/* Diagnostics with the same file and message, by first appearance. */
static const struct kick_diags *sorting; /* qsort's context: one print at a time */
static int same_text(const void *a, const void *b)
{
    const struct kick_diag *x = &sorting->items[*(const size_t *)a];
    const struct kick_diag *y = &sorting->items[*(const size_t *)b];
    int c = strcmp(x->file, y->file);
    if (!c)
        c = strcmp(x->message, y->message);
    if (!c)
        c = *(const size_t *)a < *(const size_t *)b ? -1 : 1;
    return c;
}

/* How many lines of repeats are named before "...". */
#define REPEATS_NAMED 5

/* A message given at several lines is said once, at its first line, with
 * how many more lines give it and which (the first few and the last): a
 * lesson of 10,000 runs gets one line about too many runs, not 9,984. */
void kick_diags_print(const struct kick_diags *d, FILE *to)
{
    if (!d)
        return;
    size_t *order = malloc((d->count ? d->count : 1) * sizeof *order);
    size_t *first = malloc((d->count ? d->count : 1) * sizeof *first); /* of each one's group */
    size_t *at = malloc((d->count ? d->count : 1) * sizeof *at);       /* i's place in order */
    if (!order || !first || !at) {
        free(order);
        free(first);
        free(at);
        for (size_t i = 0; i < d->count; i++)
            fprintf(to, "%s:%d: %s\n", d->items[i].file, d->items[i].line, d->items[i].message);
        return;
    }
    for (size_t i = 0; i < d->count; i++)
        order[i] = i;
    sorting = d;
    qsort(order, d->count, sizeof *order, same_text);
    for (size_t k = 0; k < d->count; k++) {
        const struct kick_diag *g = &d->items[order[k]];
        const int repeat = k > 0 && !strcmp(g->file, d->items[order[k - 1]].file)
                           && !strcmp(g->message, d->items[order[k - 1]].message);
        first[order[k]] = repeat ? first[order[k - 1]] : order[k];
        at[order[k]] = k;
    }
    for (size_t i = 0; i < d->count; i++) {
        if (first[i] != i)
            continue;
        const size_t k = at[i];
        const struct kick_diag *g = &d->items[i];
        if (g->line > 0)
            fprintf(to, "%s:%d: %s", g->file, g->line, g->message);
        else
            fprintf(to, "%s: %s", g->file, g->message);
        size_t more = 0;
        for (size_t j = k + 1; j < d->count && first[order[j]] == i; j++)
            more++;
        if (more) {
            fprintf(to, " (and at %zu more line%s:", more, more == 1 ? "" : "s");
            for (size_t j = 1; j <= more; j++)
                if (j <= REPEATS_NAMED || j == more)
                    fprintf(to, "%s %d", j > REPEATS_NAMED ? " ..." : j > 1 ? "," : "",
                            d->items[order[k + j]].line);
            fputc(')', to);
        }
        fputc('\n', to);
    }
    free(order);
    free(first);
    free(at);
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
