/* edit.c - a lesson's text edited as an override says (lesson.h,
 * kick_lesson_edit_text): kick live's try buttons write the lesson's
 * suggested edits into the text in its editor, so that the student sees,
 * keeps and downloads what the button changed.
 *
 * An override `[RUN.]SECTION.KEY=VALUE` is applied by kick_lesson_load_with
 * to each run it is for after the run's own lines. The same meaning in the
 * text: in each such [run NAME] section, the line that sets SECTION.KEY (KEY
 * alone for the run's own keys, SECTION `run`) gets VALUE, its comment kept
 * where it was; a section without one gets the line `SECTION.KEY = VALUE`
 * after its last line. Lines are read by ini.h's rules: a comment line
 * starts with `;` or `#`, an indented line after a key is more of its value
 * (dropped with the value it continues), a section header starts with `[`. */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/lesson.h"

/* A growing string. */
struct text {
    char *s;
    size_t len, cap;
    int failed;
};

static void put(struct text *t, const char *s, size_t n)
{
    if (t->failed)
        return;
    if (t->len + n + 1 > t->cap) {
        size_t cap = t->cap ? t->cap : 256;
        while (cap < t->len + n + 1)
            cap *= 2;
        char *grown = realloc(t->s, cap);
        if (!grown) {
            t->failed = 1;
            return;
        }
        t->s = grown;
        t->cap = cap;
    }
    memcpy(t->s + t->len, s, n);
    t->len += n;
    t->s[t->len] = '\0';
}

/* S[0..n) without the white space around it. */
static const char *trim(const char *s, size_t *n)
{
    while (*n && isspace((unsigned char)*s)) {
        s++;
        (*n)--;
    }
    while (*n && isspace((unsigned char)s[*n - 1]))
        (*n)--;
    return s;
}

/* One line of the text: [at, at + n), without its line end. */
struct line {
    const char *at;
    size_t n;
    size_t end; /* with its line end */
};

static int blank_or_comment(const struct line *l)
{
    size_t n = l->n;
    const char *s = trim(l->at, &n);
    return n == 0 || *s == ';' || *s == '#';
}

/* The section a header line names, trimmed, into BUF; 0 when L is no header. */
static int header(const struct line *l, char *buf, size_t size)
{
    size_t n = l->n;
    const char *s = trim(l->at, &n);
    if (n == 0 || *s != '[')
        return 0;
    const char *close = memchr(s, ']', n);
    size_t m = close ? (size_t)(close - s - 1) : n - 1;
    const char *name = trim(s + 1, &m);
    snprintf(buf, size, "%.*s", (int)(m < size ? m : size - 1), name);
    return 1;
}

/* 1 when section NAME ("run walk") is the run RUN's (any run's for RUN ""). */
static int run_section(const char *name, const char *run)
{
    if (strncmp(name, "run", 3) || !isspace((unsigned char)name[3]))
        return 0;
    const char *rest = name + 3;
    while (isspace((unsigned char)*rest))
        rest++;
    return !*run || !strcmp(rest, run);
}

/* The name of a key line L (the text before its first `=` or `:`, trimmed)
 * and where its value starts and ends (before a ` ;` comment): 0 when L is
 * no key line. */
static int key_line(const struct line *l, const char **name, size_t *name_n, size_t *v_from,
                    size_t *v_to)
{
    if (blank_or_comment(l) || isspace((unsigned char)l->at[0]) || l->at[0] == '[')
        return 0;
    size_t sep = 0;
    while (sep < l->n && l->at[sep] != '=' && l->at[sep] != ':')
        sep++;
    if (sep == l->n)
        return 0;
    *name_n = sep;
    *name = trim(l->at, name_n);
    size_t from = sep + 1;
    while (from < l->n && isspace((unsigned char)l->at[from]))
        from++;
    size_t to = from;
    while (to < l->n && !(l->at[to] == ';' && to > 0 && isspace((unsigned char)l->at[to - 1])))
        to++;
    while (to > from && isspace((unsigned char)l->at[to - 1]))
        to--;
    *v_from = from;
    *v_to = to;
    return 1;
}

/* The lines of TEXT. */
static struct line *split_lines(const char *text, size_t *count)
{
    size_t cap = 64, n = 0;
    struct line *lines = malloc(cap * sizeof *lines);
    if (!lines)
        return NULL;
    for (const char *at = text; *at;) {
        if (n == cap) {
            struct line *grown = realloc(lines, (cap *= 2) * sizeof *lines);
            if (!grown) {
                free(lines);
                return NULL;
            }
            lines = grown;
        }
        size_t len = strcspn(at, "\n");
        size_t end = len + (at[len] == '\n');
        size_t body = len > 0 && at[len - 1] == '\r' ? len - 1 : len;
        lines[n++] = (struct line){at, body, end};
        at += end;
    }
    *count = n;
    return lines;
}

/* TEXT with one override applied: a new string, or NULL with a message. */
static char *edit_one(const char *text, const char *edit, char *err, size_t errlen)
{
    const char *eq = strchr(edit, '=');
    size_t kn = eq ? (size_t)(eq - edit) : 0, vn = eq ? strlen(eq + 1) : 0;
    const char *key = eq ? trim(edit, &kn) : NULL, *value = eq ? trim(eq + 1, &vn) : NULL;
    const char *last = NULL, *before = NULL;
    for (size_t i = 0; key && i < kn; i++)
        if (key[i] == '.') {
            before = last;
            last = key + i;
        }
    if (!eq || !last || last == key || (before && (before == key || last == before + 1))
        || last + 1 == key + kn
        || vn == 0 || strpbrk(value, "\r\n") || kn >= KICK_EDIT_MAX) {
        snprintf(err, errlen, "`%s` is not an edit: write SECTION.KEY=VALUE for every run, or "
                              "RUN.SECTION.KEY=VALUE for the run called RUN", edit);
        return NULL;
    }
    char run[KICK_NAME_MAX] = "", name[KICK_EDIT_MAX];
    const char *sk = before ? before + 1 : key;
    if (before)
        snprintf(run, sizeof run, "%.*s", (int)(before - key), key);
    /* the run's own keys stand in its section without `run.` */
    if (!strncmp(sk, "run.", 4))
        sk += 4;
    snprintf(name, sizeof name, "%.*s", (int)(key + kn - sk), sk);

    size_t n;
    struct line *lines = split_lines(text, &n);
    if (!lines) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    struct text out = {0};
    put(&out, "", 0);
    int in_run = 0, set = 0, sections = 0, continues = 0;
    size_t last_line = 0; /* of the run section: where a new line goes after */
    char section[KICK_NAME_MAX + 8];
    for (size_t i = 0; i <= n; i++) {
        const int is_header = i < n && header(&lines[i], section, sizeof section);
        if (i == n || is_header) { /* the end of a section */
            if (in_run && !set) {
                /* after its last line: move the lines after it on */
                const size_t keep = out.len;
                char *tail = NULL;
                size_t tail_n = 0;
                for (size_t j = last_line + 1; j < i; j++)
                    tail_n += lines[j].end;
                if (tail_n) {
                    tail = malloc(tail_n);
                    if (!tail) {
                        out.failed = 1;
                    } else {
                        memcpy(tail, out.s + keep - tail_n, tail_n);
                        out.len = keep - tail_n;
                    }
                }
                if (out.len && out.s[out.len - 1] != '\n')
                    put(&out, "\n", 1);
                put(&out, name, strlen(name));
                put(&out, " = ", 3);
                put(&out, value, vn);
                put(&out, "\n", 1);
                if (tail)
                    put(&out, tail, tail_n);
                free(tail);
            }
            if (i == n)
                break;
            in_run = run_section(section, run);
            sections += in_run;
            set = 0;
            continues = 0;
            last_line = i;
            put(&out, lines[i].at, lines[i].end);
            continue;
        }
        const struct line *l = &lines[i];
        const int cont = continues && isspace((unsigned char)l->at[0]) && !blank_or_comment(l);
        const char *ln;
        size_t ln_n, from, to;
        const int is_key = !cont && key_line(l, &ln, &ln_n, &from, &to);
        if (!cont)
            continues = is_key;
        if (in_run && !blank_or_comment(l))
            last_line = i;
        if (in_run && is_key && ln_n == strlen(name) && !memcmp(ln, name, ln_n)) {
            /* the value replaced, the comment kept in its column */
            put(&out, l->at, from);
            put(&out, value, vn);
            size_t gap = 0;
            while (to + gap < l->n && isspace((unsigned char)l->at[to + gap]))
                gap++;
            if (to + gap < l->n) {
                const long pad = (long)gap + (long)(to - from) - (long)vn;
                for (long k = 0; k < (pad > 1 ? pad : 1); k++)
                    put(&out, " ", 1);
                put(&out, l->at + to + gap, l->end - to - gap);
            } else {
                put(&out, l->at + l->n, l->end - l->n);
            }
            set = 1;
            /* its continuation lines are the old value's */
            while (i + 1 < n && isspace((unsigned char)lines[i + 1].at[0])
                   && !blank_or_comment(&lines[i + 1]))
                i++;
            continues = 0;
            if (in_run)
                last_line = i;
            continue;
        }
        if (in_run && cont)
            last_line = i;
        put(&out, l->at, l->end);
    }
    free(lines);
    if (out.failed) {
        free(out.s);
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    if (!sections) {
        if (*run)
            snprintf(err, errlen, "`%s`: the lesson has no [run %s]", edit, run);
        else
            snprintf(err, errlen, "`%s`: the lesson has no [run NAME] section", edit);
        free(out.s);
        return NULL;
    }
    return out.s;
}

char *kick_lesson_edit_text(const char *text, const char *const *edits, size_t n, char *err,
                            size_t errlen)
{
    char *now = strdup(text);
    for (size_t i = 0; now && i < n; i++) {
        char *next = edit_one(now, edits[i], err, errlen);
        free(now);
        now = next;
    }
    if (!now && n == 0)
        snprintf(err, errlen, "out of memory");
    return now;
}
