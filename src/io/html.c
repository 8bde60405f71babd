/* html.c - escaping for web pages; see html.h. */
#include "io/html.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

static const char replacement[] = "\xef\xbf\xbd"; /* U+FFFD in UTF-8 */

static void text_char(FILE *f, unsigned char c)
{
    switch (c) {
    case '&': fputs("&amp;", f); break;
    case '<': fputs("&lt;", f); break;
    case '>': fputs("&gt;", f); break;
    case '"': fputs("&quot;", f); break;
    case '\'': fputs("&#39;", f); break;
    default:
        if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7f)
            fputs(replacement, f);
        else
            fputc(c, f);
    }
}

void kick_html_text(FILE *f, const char *s)
{
    for (const unsigned char *p = (const unsigned char *)s; *p; p++)
        text_char(f, *p);
}

void kick_html_text_n(FILE *f, const char *s, size_t n)
{
    for (size_t i = 0; i < n && s[i]; i++)
        text_char(f, (unsigned char)s[i]);
}

void kick_json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        const unsigned char c = *p;
        if (c == '"' || c == '\\') {
            fputc('\\', f);
            fputc(c, f);
        } else if (c < 0x20 || c == 0x7f || c == '<' || c == '>' || c == '&' || c == '\'') {
            fprintf(f, "\\u%04x", c);
        } else if (c == 0xe2 && p[1] == 0x80 && (p[2] == 0xa8 || p[2] == 0xa9)) {
            /* U+2028, U+2029: line ends to older JavaScript parsers */
            fprintf(f, "\\u%04x", p[2] == 0xa8 ? 0x2028 : 0x2029);
            p += 2;
        } else {
            fputc(c, f);
        }
    }
    fputc('"', f);
}

/* ---- prose -------------------------------------------------------------- */

/* Length of the item marker at the start of LINE (`Q12.`, `3.`, `-`), the
 * marker followed by a blank, or 0 when the line does not start an item.
 * Q_ITEM is set to 1 for a `Q<n>.` marker. */
static size_t item_marker(const char *line, int *q_item)
{
    const char *p = line;
    *q_item = 0;
    if (p[0] == '-' && p[1] == ' ')
        return 1;
    if (*p == 'Q') {
        *q_item = 1;
        p++;
    }
    const char *digits = p;
    while (isdigit((unsigned char)*p))
        p++;
    if (p > digits && p[0] == '.' && (p[1] == ' ' || p[1] == '\0'))
        return (size_t)(p + 1 - line);
    *q_item = 0;
    return 0;
}

/* One paragraph: [start, start + len) of the joined text, and whether it
 * starts with `Q<n>.` (marker bytes long). */
struct paragraph {
    char *text;    /* the paragraph's lines joined with single blanks */
    int q_item;    /* starts with a `Q<n>.` marker */
    size_t marker; /* bytes of that marker */
};

/* Writes TEXT with `code` spans; the rest escaped. */
static void inline_text(FILE *f, const char *text)
{
    for (const char *p = text; *p; p++) {
        const char *close = *p == '`' ? strchr(p + 1, '`') : NULL;
        if (close && close > p + 1) {
            fputs("<code>", f);
            for (const char *q = p + 1; q < close; q++)
                text_char(f, (unsigned char)*q);
            fputs("</code>", f);
            p = close;
        } else {
            text_char(f, (unsigned char)*p);
        }
    }
}

/* Splits S into paragraphs (see html.h). Returns how many, or -1 when out
 * of memory; *out is malloc'd, each text too. */
static int split_paragraphs(const char *s, struct paragraph **out)
{
    size_t cap = 8, n = 0;
    struct paragraph *ps = malloc(cap * sizeof *ps);
    if (!ps)
        return -1;
    int open = 0; /* the last paragraph takes more lines */
    const char *line = s;
    while (*line) {
        const char *end = strchr(line, '\n');
        if (!end)
            end = line + strlen(line);
        const char *a = line, *b = end;
        while (a < b && isspace((unsigned char)*a))
            a++;
        while (b > a && isspace((unsigned char)b[-1]))
            b--;
        const size_t len = (size_t)(b - a);
        char first[32];
        snprintf(first, sizeof first, "%.*s", (int)(len < 31 ? len : 31), a);
        int q = 0;
        const size_t marker = item_marker(first, &q);
        if (len == 0) {
            open = 0;
        } else if (open && marker == 0) {
            struct paragraph *p = &ps[n - 1];
            const size_t old = strlen(p->text);
            char *t = realloc(p->text, old + 1 + len + 1);
            if (!t)
                goto oom;
            t[old] = ' ';
            memcpy(t + old + 1, a, len);
            t[old + 1 + len] = '\0';
            p->text = t;
        } else {
            if (n == cap) {
                struct paragraph *g = realloc(ps, 2 * cap * sizeof *ps);
                if (!g)
                    goto oom;
                ps = g;
                cap *= 2;
            }
            char *t = strndup(a, len);
            if (!t)
                goto oom;
            ps[n++] = (struct paragraph){.text = t, .q_item = q, .marker = marker};
            open = 1;
        }
        line = *end ? end + 1 : end;
    }
    *out = ps;
    return (int)n;
oom:
    for (size_t i = 0; i < n; i++)
        free(ps[i].text);
    free(ps);
    return -1;
}

void kick_html_prose(FILE *f, const char *s)
{
    struct paragraph *ps = NULL;
    const int n = split_paragraphs(s, &ps);
    if (n < 0) {
        /* out of memory: the text still goes out, as one paragraph */
        fputs("<p>", f);
        kick_html_text(f, s);
        fputs("</p>\n", f);
        return;
    }
    int n_q = 0;
    for (int i = 0; i < n; i++)
        n_q += ps[i].q_item;
    int in_list = 0;
    for (int i = 0; i < n; i++) {
        const struct paragraph *p = &ps[i];
        if (n_q >= 2 && p->q_item) {
            if (!in_list)
                fputs("<ul class=\"questions\">\n", f);
            in_list = 1;
            fputs("<li><strong>", f);
            for (size_t k = 0; k < p->marker; k++)
                text_char(f, (unsigned char)p->text[k]);
            fputs("</strong>", f);
            inline_text(f, p->text + p->marker);
            fputs("</li>\n", f);
        } else {
            if (in_list)
                fputs("</ul>\n", f);
            in_list = 0;
            fputs("<p>", f);
            inline_text(f, p->text);
            fputs("</p>\n", f);
        }
        free(ps[i].text);
    }
    if (in_list)
        fputs("</ul>\n", f);
    free(ps);
}

char *kick_html_unescape(char *s)
{
    static const struct {
        const char *entity; /* as kick_html_text writes it */
        char c;             /* the character it stands for */
    } table[] = {{"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&#39;", '\''}};
    char *w = s;
    for (const char *r = s; *r;) {
        size_t k = 0;
        while (k < sizeof table / sizeof table[0]
               && strncmp(r, table[k].entity, strlen(table[k].entity)) != 0)
            k++;
        if (k < sizeof table / sizeof table[0]) {
            *w++ = table[k].c;
            r += strlen(table[k].entity);
        } else {
            *w++ = *r++;
        }
    }
    *w = '\0';
    return s;
}
