/* markdown.c - an answer key's Markdown as HTML; see markdown.h. */
#include "io/markdown.h"

#include <stdlib.h>
#include <string.h>

#include "io/html.h"

/* A blank: space, tab, a line end. */
static int space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/* S[0..n) without its comments (`<!-- ... -->`; one left open runs to the
 * end), malloc'd. */
static char *without_comments(const char *s)
{
    const size_t n = strlen(s);
    char *out = malloc(n + 1), *w = out;
    if (!out)
        return NULL;
    for (const char *r = s; *r;) {
        if (!strncmp(r, "<!--", 4)) {
            const char *end = strstr(r + 4, "-->");
            r = end ? end + 3 : r + strlen(r);
        } else {
            *w++ = *r++;
        }
    }
    *w = '\0';
    return out;
}

/* The span of S from a marker at S to its closing MARK (of LEN bytes), or
 * NULL: a closing mark must follow text, not a blank. */
static const char *closing(const char *s, const char *mark, size_t len)
{
    if (!s[len] || space(s[len]))
        return NULL;
    for (const char *c = strstr(s + len, mark); c; c = strstr(c + 1, mark))
        if (!space(c[-1]))
            return c;
    return NULL;
}

/* Text with `code`, **strong** and *emphasis* (not nested in code). */
static void inline_text(FILE *f, const char *s, size_t n)
{
    char *t = strndup(s, n);
    if (!t) {
        kick_html_text_n(f, s, n);
        return;
    }
    for (const char *p = t; *p;) {
        const char *close;
        if (*p == '`' && (close = strchr(p + 1, '`')) && close > p + 1) {
            fputs("<code>", f);
            kick_html_text_n(f, p + 1, (size_t)(close - p - 1));
            fputs("</code>", f);
            p = close + 1;
        } else if (!strncmp(p, "**", 2) && (close = closing(p, "**", 2))) {
            fputs("<strong>", f);
            inline_text(f, p + 2, (size_t)(close - p - 2));
            fputs("</strong>", f);
            p = close + 2;
        } else if (*p == '*' && p[1] != '*' && (close = closing(p, "*", 1))) {
            fputs("<em>", f);
            inline_text(f, p + 1, (size_t)(close - p - 1));
            fputs("</em>", f);
            p = close + 1;
        } else {
            kick_html_text_n(f, p, 1);
            p++;
        }
    }
    free(t);
}

/* The block a line starts. */
enum block { B_NONE, B_PARA, B_LIST, B_TABLE };

static int blank(const char *line, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!space(line[i]))
            return 0;
    return 1;
}

/* A table row `| a | b |`: its cells, trimmed, written as TAG. */
static void table_row(FILE *f, const char *line, size_t n, const char *tag)
{
    while (n && space(line[n - 1]))
        n--;
    const char *p = line + 1, *end = line + n;
    if (end > p && end[-1] == '|')
        end--;
    fputs("<tr>", f);
    while (p <= end) {
        const char *bar = memchr(p, '|', (size_t)(end - p));
        const char *stop = bar ? bar : end;
        const char *a = p, *b = stop;
        while (a < b && space(*a))
            a++;
        while (b > a && space(b[-1]))
            b--;
        fprintf(f, "<%s>", tag);
        inline_text(f, a, (size_t)(b - a));
        fprintf(f, "</%s>", tag);
        if (!bar)
            break;
        p = bar + 1;
    }
    fputs("</tr>\n", f);
}

/* `|---|:--|` */
static int separator_row(const char *line, size_t n)
{
    int dashes = 0;
    for (size_t i = 0; i < n; i++) {
        if (line[i] == '-')
            dashes = 1;
        else if (!strchr("|: \t\r", line[i]))
            return 0;
    }
    return dashes;
}

static void close_block(FILE *f, enum block *b)
{
    static const char *const end[] = {"", "</p>\n", "</li>\n</ul>\n", "</table>\n"};
    fputs(end[*b], f);
    *b = B_NONE;
}

void kick_html_markdown(FILE *f, const char *md)
{
    char *text = without_comments(md);
    if (!text) {
        fputs("<pre>", f);
        kick_html_text(f, md);
        fputs("</pre>\n", f);
        return;
    }
    enum block b = B_NONE;
    for (const char *line = text; *line;) {
        const char *nl = strchr(line, '\n');
        const size_t n = nl ? (size_t)(nl - line) : strlen(line);
        const char *next = nl ? nl + 1 : line + n;
        size_t lead = 0;
        while (lead < n && (line[lead] == ' ' || line[lead] == '\t'))
            lead++;
        const char *body = line + lead;
        const size_t bn = n - lead;
        if (bn >= 3 && !strncmp(body, "```", 3)) {
            close_block(f, &b);
            fputs("<pre><code>", f);
            const char *p = next;
            while (*p) {
                const char *e = strchr(p, '\n');
                const size_t k = e ? (size_t)(e - p) : strlen(p);
                const char *q = p;
                while (q < p + k && (*q == ' ' || *q == '\t'))
                    q++;
                if (p + k - q >= 3 && !strncmp(q, "```", 3)) {
                    p = e ? e + 1 : p + k;
                    break;
                }
                kick_html_text_n(f, p, k);
                fputc('\n', f);
                p = e ? e + 1 : p + k;
            }
            fputs("</code></pre>\n", f);
            line = p;
            continue;
        }
        if (blank(line, n)) {
            close_block(f, &b);
        } else if (lead == 0 && body[0] == '#') {
            size_t level = 0;
            while (level < bn && body[level] == '#')
                level++;
            if (level <= 3 && level < bn && body[level] == ' ') {
                close_block(f, &b);
                fprintf(f, "<h%zu>", level + 2);
                inline_text(f, body + level + 1, bn - level - 1);
                fprintf(f, "</h%zu>\n", level + 2);
            } else { /* `#hashtag`: text */
                if (b != B_PARA) {
                    close_block(f, &b);
                    fputs("<p>", f);
                    b = B_PARA;
                }
                inline_text(f, body, bn);
            }
        } else if (lead == 0 && body[0] == '|') {
            if (b != B_TABLE) {
                close_block(f, &b);
                fputs("<table>\n", f);
                b = B_TABLE;
            }
            const char *nn = strchr(next, '\n');
            const size_t next_n = nn ? (size_t)(nn - next) : strlen(next);
            const int header = *next == '|' && separator_row(next, next_n);
            if (!separator_row(body, bn))
                table_row(f, body, bn, header ? "th" : "td");
        } else if (lead == 0 && bn >= 2 && (body[0] == '-' || body[0] == '*') && body[1] == ' ') {
            if (b == B_LIST) {
                fputs("</li>\n<li>", f);
            } else {
                close_block(f, &b);
                fputs("<ul>\n<li>", f);
                b = B_LIST;
            }
            inline_text(f, body + 2, bn - 2);
        } else if (b == B_LIST || b == B_PARA) { /* a line more of the item or paragraph */
            fputc(' ', f);
            inline_text(f, body, bn);
        } else {
            close_block(f, &b);
            fputs("<p>", f);
            inline_text(f, body, bn);
            b = B_PARA;
        }
        line = next;
    }
    close_block(f, &b);
    free(text);
}
