/* parse.c - reading a lesson file: kick's INI reader (ini.c) for the
 * lines, this file for sections, keys and the diagnostics, build.c for
 * what the keys make (settings, runs, sweeps; parse.h is what both see).
 *
 * The INI reader splits lines into `key = value` pairs but tells nothing
 * about the lines it rejects (only the first bad line's number) and hands
 * over a line of at most so many bytes (KICK_LINE_BYTES here, room for
 * KICK_LINE_CHARS characters of up to four bytes). So it reads through our
 * own line reader, which keeps a copy of each line and its number: a line
 * for which the reader did not call the handler is then classified here
 * (blank, comment, section header, or an error), and a line longer than
 * the reader's buffer is reported and handed over as a blank line, so the
 * reader never sees half a line. Section headers are read from that copy
 * too. (The reader keeps libinih's dialect and limits, which lesson files
 * were read with before: ini.h says why kick has its own.)
 *
 * Reading happens in two passes, so the order of sections in the file does
 * not matter: the first (here) collects every key (checking only that it
 * exists and is not given twice), the second (build.c) applies the base sections to the
 * defaults, then each run's keys to a copy of the base, validates each run
 * and reads the [sweep].
 */
#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/ini.h"
#include "lesson/lesson.h"
#include "lesson/parse.h"

#define KICK_LINE_CHARS 197 /* characters of a line (what libinih's 200-byte buffer took) */
#define KICK_LINE_BYTES (4 * KICK_LINE_CHARS + 3) /* its buffer: with "\r\n" and the NUL */

/* The sections a lesson file may have, in the order messages list them:
 * the one list of them (which keys each holds is the key table's, keys.c). */
enum section_naming {
    NAME_NONE,    /* [model] */
    NAME_NEEDED,  /* [run NAME] */
    NAME_OPTIONAL /* [sweep] or [sweep NAME] */
};
static const struct section_info {
    const char *name;
    enum section_naming naming;
} sections[] = {
    {"lesson", NAME_NONE},  {"model", NAME_NONE},  {"impact", NAME_NONE},
    {"events", NAME_NONE},  {"actuation", NAME_NONE}, {"pushoff", NAME_NONE},
    {"hip", NAME_NONE},     {"feedback", NAME_NONE}, {"solver", NAME_NONE},
    {"render", NAME_NONE},  {"run", NAME_NEEDED},  {"sweep", NAME_OPTIONAL},
};
#define N_SECTIONS (sizeof sections / sizeof sections[0])

/* s without the spaces around it, written into s. */
static char *trim_in_place(char *s)
{
    while (isspace((unsigned char)*s))
        s++;
    size_t n = strlen(s);
    while (n && isspace((unsigned char)s[n - 1]))
        s[--n] = '\0';
    return s;
}

/* ---- names that become folder names ---- */

/* 0 when NAME is 1..63 bytes of [A-Za-z0-9_.-], not starting with '.' and
 * without "..": safe as a folder name under the output folder. Otherwise -1
 * with the reason in why (a phrase: "contains `/`"). */
static int check_folder_name(const char *name, char *why, size_t n)
{
    size_t len = strlen(name);
    if (len == 0) {
        snprintf(why, n, "is empty");
        return -1;
    }
    if (len >= KICK_NAME_MAX) {
        snprintf(why, n, "is %zu characters long; the limit is %d", len, KICK_NAME_MAX - 1);
        return -1;
    }
    for (size_t i = 0; i < len; i++) {
        unsigned char c = (unsigned char)name[i];
        if (isalnum(c) || c == '_' || c == '-' || c == '.')
            continue;
        if (c == '/')
            snprintf(why, n, "contains `/`");
        else if (isgraph(c))
            snprintf(why, n, "contains `%c`", c);
        else if (c == ' ' || c == '\t')
            snprintf(why, n, "contains a space");
        else
            snprintf(why, n, "contains the byte 0x%02x", c);
        return -1;
    }
    if (name[0] == '.') {
        snprintf(why, n, "starts with `.`");
        return -1;
    }
    if (strstr(name, "..")) {
        snprintf(why, n, "contains `..`");
        return -1;
    }
    return 0;
}

/* A safe name close to NAME, for the message: bad bytes become '-'. */
static void suggest_folder_name(const char *name, char *out, size_t n)
{
    size_t j = 0;
    for (size_t i = 0; name[i] && j + 1 < n && j < KICK_NAME_MAX - 1; i++) {
        unsigned char c = (unsigned char)name[i];
        char o = (isalnum(c) || c == '_' || c == '-' || c == '.') ? (char)c : '-';
        if ((o == '.' || o == '-') && (j == 0 || out[j - 1] == o))
            continue; /* no leading `.` or `-`, no `..` or `--` */
        out[j++] = o;
    }
    out[j] = '\0';
    if (j == 0)
        snprintf(out, n, "walk");
}

#define FOLDER_NAME_RULE \
    "use only letters, digits, `-`, `_` and `.` (not first, and never `..`), at most 63"

/* ---- pass 1: collecting keys ---- */

static struct entry *find_entry(struct parser *ps, int scope, const char *section, const char *key)
{
    for (size_t i = 0; i < ps->n_entries; i++) {
        struct entry *e = &ps->entries[i];
        if (e->scope == scope && !strcmp(e->section, section) && !strcmp(e->key, key))
            return e;
    }
    return NULL;
}

static const char *scope_name(struct parser *ps, int scope, const char *section, char *buf,
                              size_t n)
{
    if (scope >= 0)
        snprintf(buf, n, "[run %s]", ps->runs[scope].name);
    else if (scope <= SWEEP_SCOPE(0) && ps->sweeps[SWEEP_SCOPE(0) - scope].name[0])
        snprintf(buf, n, "[sweep %s]", ps->sweeps[SWEEP_SCOPE(0) - scope].name);
    else
        snprintf(buf, n, "[%s]", section);
    return buf;
}

static void add_entry(struct parser *ps, int scope, const char *section, const char *key,
                      const char *value, int type)
{
    int line = ps->lineno;
    struct entry *first = find_entry(ps, scope, section, key);
    if (first) {
        char where[KICK_NAME_MAX + 16];
        int is_override = scope >= 0 && strcmp(section, "run");
        report(ps, line, "`%s%s%s` is given twice in %s: first at line %d; remove one of them",
               is_override ? section : "", is_override ? "." : "", key,
               scope_name(ps, scope, section, where, sizeof where), first->line);
        return;
    }
    if (ps->n_entries == ps->cap_entries) {
        size_t cap = ps->cap_entries ? 2 * ps->cap_entries : 32;
        struct entry *e = realloc(ps->entries, cap * sizeof *e);
        if (!e) {
            ps->out_of_memory = 1;
            return;
        }
        ps->entries = e;
        ps->cap_entries = cap;
    }
    struct entry *e = &ps->entries[ps->n_entries];
    *e = (struct entry){ .scope = scope, .line = line, .type = type };
    snprintf(e->section, sizeof e->section, "%s", section);
    snprintf(e->key, sizeof e->key, "%s", key);
    e->value = strdup(value);
    e->lines = malloc(sizeof *e->lines);
    if (!e->value || !e->lines) {
        ps->out_of_memory = 1;
        return;
    }
    e->lines[0] = line;
    e->n_lines = 1;
    ps->last_entry = (int)ps->n_entries++;
    ps->last_line = line;
}

/* An indented line after a key: the reader hands it over as more of that key. */
static void continue_entry(struct parser *ps, const char *value)
{
    if (ps->last_entry < 0)
        return; /* the key itself was rejected and reported */
    struct entry *e = &ps->entries[ps->last_entry];
    if (e->type != KICK_KEY_TEXT && e->type != KICK_KEY_LIST && e->type != KICK_KEY_AXIS) {
        report(ps, ps->lineno,
               "this indented line continues `%s` from line %d, which takes one value: remove "
               "the indent if it starts a new key",
               e->key, e->line);
        ps->last_entry = -1;
        return;
    }
    size_t old = strlen(e->value), add = strlen(value);
    char *v = realloc(e->value, old + add + 2);
    if (!v) {
        ps->out_of_memory = 1;
        return;
    }
    const int first = old == 0; /* the key's own line was empty: this is value's first */
    if (old)
        v[old++] = '\n';
    memcpy(v + old, value, add + 1);
    e->value = v;
    if (first) {
        e->lines[0] = ps->lineno;
        return;
    }
    int *lines = realloc(e->lines, (e->n_lines + 1) * sizeof *lines);
    if (!lines) {
        ps->out_of_memory = 1;
        return;
    }
    e->lines = lines;
    e->lines[e->n_lines++] = ps->lineno;
}

/* The section a key belongs to, for a key written before any header. */
static const char *home_section(const char *key)
{
    size_t n;
    const struct kick_key_doc *docs = kick_key_docs(&n);
    for (size_t i = 0; i < n; i++)
        if (!strcmp(docs[i].key, key))
            return docs[i].section;
    return NULL;
}

static void key_in_run(struct parser *ps, const char *name, const char *value)
{
    char err[ERR_LEN];
    char section[64], key[64];
    const char *dot = strchr(name, '.');
    if (dot) {
        size_t ls = (size_t)(dot - name);
        snprintf(section, sizeof section, "%.*s", (int)(ls < 63 ? ls : 63), name);
        snprintf(key, sizeof key, "%s", dot + 1);
    } else {
        snprintf(section, sizeof section, "run");
        snprintf(key, sizeof key, "%s", name);
    }
    if (!strcmp(section, "lesson") || !strcmp(section, "sweep")) {
        report(ps, ps->lineno,
               "`%s` cannot change per run: [%s] holds one value for the whole lesson; set it "
               "in [%s]",
               name, section, section);
        return;
    }
    int type = kick_key_lookup(section, key, err, sizeof err);
    if (type < 0) {
        report(ps, ps->lineno, "%s", err);
        return;
    }
    add_entry(ps, ps->run, section, key, value, type);
}

static void key_in_base(struct parser *ps, const char *name, const char *value)
{
    char err[ERR_LEN];
    const char *section = ps->section;
    const char *dot = strchr(name, '.');
    if (dot && kick_key_lookup(section, name, NULL, 0) < 0) {
        int n = (int)(dot - name);
        if (n == (int)strlen(section) && !strncmp(name, section, (size_t)n))
            report(ps, ps->lineno,
                   "`%s` in [%s]: write the key without its section, `%s = %s`", name,
                   section, dot + 1, value);
        else
            report(ps, ps->lineno,
                   "`%s` in [%s]: `SECTION.KEY = value` changes a setting in a [run NAME] "
                   "section only; here write the key under [%.*s]",
                   name, section, n, name);
        return;
    }
    int type = kick_key_lookup(section, name, err, sizeof err);
    if (type < 0) {
        report(ps, ps->lineno, "%s", err);
        return;
    }
    add_entry(ps, strcmp(section, "sweep") ? -1 : SWEEP_SCOPE(ps->sweep), section, name, value,
              type);
}

static int on_key(void *user, const char *section, const char *name, const char *value)
{
    struct parser *ps = user;
    (void)section; /* we track sections ourselves, from the raw lines */
    ps->handled = 1;
    if (ps->too_long)
        return 1;
    /* the reader's rule: an indented line after a key continues that key. */
    int continuation = ps->have_prev && isspace((unsigned char)ps->raw[0]);
    if (continuation) {
        continue_entry(ps, value);
        return 1;
    }
    ps->have_prev = name[0] != '\0';
    ps->last_entry = -1;
    if (!name[0]) {
        report(ps, ps->lineno, "this line has a value but no key: write `key = value`");
        return 1;
    }
    switch (ps->kind) {
    case SEC_NONE: {
        const char *home = home_section(name);
        if (home && !strcmp(home, "run"))
            report(ps, ps->lineno,
                   "`%s` comes before any section: put it in a [run NAME] section, e.g. "
                   "after `[run walk]`",
                   name);
        else
            report(ps, ps->lineno,
                   "`%s` comes before any section: put it under [%s]", name,
                   home ? home : "the section it belongs to, e.g. [model]");
        break;
    }
    case SEC_IGNORE:
        break;
    case SEC_BASE:
        key_in_base(ps, name, value);
        break;
    case SEC_RUN:
        key_in_run(ps, name, value);
        break;
    }
    return 1;
}

/* "[lesson], [model], ..., [run NAME], [sweep] or [sweep NAME]". */
static void sections_allowed(char *buf, size_t n)
{
    size_t at = 0;
    for (size_t i = 0; i < N_SECTIONS && at < n; i++) {
        const char *s = sections[i].name, *sep = i ? ", " : "";
        int w;
        if (sections[i].naming == NAME_NEEDED)
            w = snprintf(buf + at, n - at, "%s[%s NAME]", sep, s);
        else if (sections[i].naming == NAME_OPTIONAL)
            w = snprintf(buf + at, n - at, "%s[%s] or [%s NAME]", sep, s, s);
        else
            w = snprintf(buf + at, n - at, "%s[%s]", sep, s);
        at += w > 0 ? (size_t)w : 0;
    }
}

/* `[...]` with its brackets removed and trimmed. */
static void section_header(struct parser *ps, char *name)
{
    int line = ps->lineno;
    name = trim_in_place(name);
    ps->have_prev = 0;
    ps->last_entry = -1;
    ps->kind = SEC_IGNORE;

    size_t wl = strcspn(name, " \t");
    char *rest = trim_in_place(name + wl);
    char word[64];
    snprintf(word, sizeof word, "%.*s", (int)(wl < 63 ? wl : 63), name);

    if (!strcmp(word, "run")) {
        char why[ERR_LEN], better[KICK_NAME_MAX];
        if (!*rest) {
            report(ps, line, "[run] has no name: name the run, for example `[run walk]`");
        } else if (check_folder_name(rest, why, sizeof why)) {
            suggest_folder_name(rest, better, sizeof better);
            report(ps, line,
                   "the run name `%s` %s: run names become folder names, so " FOLDER_NAME_RULE
                   " characters, for example `[run %s]`",
                   rest, why, better);
        } else if (ps->opts->run_name_rule
                   && ps->opts->run_name_rule(rest, why, sizeof why)) {
            report(ps, line, "%s", why);
        } else {
            for (size_t i = 0; i < ps->n_runs; i++)
                if (!strcmp(ps->runs[i].name, rest)) {
                    report(ps, line,
                           "a run named `%s` is already at line %d: give each run its own name",
                           rest, ps->runs[i].line);
                    break;
                }
        }
        if (ps->n_runs == KICK_MAX_RUNS) {
            report(ps, line,
                   "too many runs: a lesson has at most %d [run NAME] sections; move the others "
                   "into another lesson",
                   KICK_MAX_RUNS);
            return;
        }
        struct run_info *r = &ps->runs[ps->n_runs];
        snprintf(r->name, sizeof r->name, "%s", rest);
        r->line = line;
        ps->kind = SEC_RUN;
        ps->run = (int)ps->n_runs++;
        return;
    }
    if (!strcmp(word, "sweep")) {
        char why[ERR_LEN], better[KICK_NAME_MAX];
        if (*rest && check_folder_name(rest, why, sizeof why)) {
            suggest_folder_name(rest, better, sizeof better);
            report(ps, line,
                   "the sweep name `%s` %s: sweep names become folder names (sweep-NAME), "
                   "so " FOLDER_NAME_RULE " characters, for example `[sweep %s]`",
                   rest, why, better);
            return;
        }
        if (*rest && ps->opts->sweep_name_rule
            && ps->opts->sweep_name_rule(rest, why, sizeof why)) {
            report(ps, line, "%s", why);
            return;
        }
        for (size_t i = 0; i < ps->n_sweeps; i++)
            if (!strcmp(ps->sweeps[i].name, rest)) {
                if (*rest)
                    report(ps, line, "a sweep named `%s` is already at line %d: give each "
                                     "sweep its own name", rest, ps->sweeps[i].line);
                else
                    report(ps, line, "a second [sweep] (the first is at line %d): name them, "
                                     "for example `[sweep delay]` and `[sweep width]`",
                           ps->sweeps[i].line);
                return;
            }
        if (ps->n_sweeps == KICK_MAX_SWEEPS) {
            report(ps, line, "too many sweeps: a lesson has at most %d [sweep NAME] sections",
                   KICK_MAX_SWEEPS);
            return;
        }
        struct run_info *w = &ps->sweeps[ps->n_sweeps];
        snprintf(w->name, sizeof w->name, "%s", rest);
        w->line = line;
        ps->kind = SEC_BASE;
        ps->section = "sweep";
        ps->sweep = (int)ps->n_sweeps++;
        return;
    }
    for (size_t i = 0; i < N_SECTIONS; i++) {
        if (sections[i].naming != NAME_NONE || strcmp(word, sections[i].name))
            continue;
        if (*rest)
            report(ps, line, "[%s %s]: only [run NAME] and [sweep NAME] sections take a name; "
                             "write `[%s]`", word, rest, word);
        ps->kind = SEC_BASE;
        ps->section = sections[i].name;
        return;
    }
    const char *names[N_SECTIONS];
    for (size_t i = 0; i < N_SECTIONS; i++)
        names[i] = sections[i].name;
    char allowed[256];
    sections_allowed(allowed, sizeof allowed);
    const char *close = kick_closest_word(word, names, N_SECTIONS);
    if (!*name)
        report(ps, line, "`[]` names no section: write one of %s", allowed);
    else if (close && !strcmp(close, "run"))
        report(ps, line, "unknown section [%s]; did you mean [run %s]? Allowed: %s", name,
               *rest ? rest : "NAME", allowed);
    else if (close)
        report(ps, line, "unknown section [%s]; did you mean [%s]? Allowed: %s", name, close,
               allowed);
    else
        report(ps, line, "unknown section [%s]; Allowed: %s", name, allowed);
}

/* The current line, copied from raw, after the reader is done with it: a
 * line it did not hand to the handler is blank, a comment, a section
 * header or an error. */
static void finish_line(struct parser *ps)
{
    if (ps->finished || !ps->lineno)
        return;
    ps->finished = 1;
    if (ps->handled || ps->too_long)
        return;
    char *s = ps->raw;
    if (ps->lineno == 1 && !strncmp(s, "\xEF\xBB\xBF", 3))
        s += 3;
    s = trim_in_place(s);
    if (!*s || *s == ';' || *s == '#')
        return;
    if (*s == '[') {
        /* the reader's rule: the header ends at the first `]`, unless a comment
         * (` ;`) comes first. */
        char *end = s + 1;
        while (*end && *end != ']' && !(*end == ';' && isspace((unsigned char)end[-1])))
            end++;
        if (*end == ']') {
            *end = '\0';
            char *after = trim_in_place(end + 1);
            if (*after && *after != ';' && *after != '#')
                report(ps, ps->lineno,
                       "cannot read this line: text after the section header `[%s]`: put "
                       "`%.*s` on a line of its own",
                       s + 1, QUOTE_MAX, after);
            section_header(ps, s + 1);
        } else {
            if (*end)
                *end = '\0';
            char *name = trim_in_place(s + 1);
            report(ps, ps->lineno,
                   "cannot read this line: expected `key = value` or `[section]`; the section "
                   "header `[%.*s` has no closing `]`: write `[%.*s]`",
                   QUOTE_MAX, name, QUOTE_MAX, name);
            ps->kind = SEC_IGNORE;
            ps->last_entry = -1;
        }
        return;
    }
    report(ps, ps->lineno,
           "cannot read this line: expected `key = value` or `[section]`, not `%.*s%s`",
           QUOTE_MAX, s, strlen(s) > QUOTE_MAX ? "..." : "");
}

static int blank_or_comment(const char *s, int first_line)
{
    if (first_line && !strncmp(s, "\xEF\xBB\xBF", 3))
        s += 3;
    while (isspace((unsigned char)*s))
        s++;
    return !*s || *s == ';' || *s == '#';
}

/* The characters of the N bytes at S as UTF-8: every byte but the
 * continuation bytes 10xxxxxx (a byte that is not UTF-8 counts as one). */
static size_t utf8_chars(const char *s, size_t n)
{
    size_t c = 0;
    for (size_t i = 0; i < n; i++)
        c += ((unsigned char)s[i] & 0xC0) != 0x80;
    return c;
}

/* The INI reader's line reader: one physical line per call, so its line
 * numbers are ours. A line longer than its buffer allows is reported here
 * and handed over as a blank line. */
static char *read_line(char *str, int num, void *stream)
{
    struct parser *ps = stream;
    finish_line(ps);
    if (num < 4 || !fgets(str, num, ps->f))
        return NULL;
    ps->lineno++;
    ps->handled = ps->too_long = ps->finished = 0;

    size_t len = strlen(str), total = len, chars = utf8_chars(str, len);
    char last = len ? str[len - 1] : 0, before = len > 1 ? str[len - 2] : 0;
    if (last != '\n') {
        char chunk[512];
        while (fgets(chunk, sizeof chunk, ps->f)) {
            size_t k = strlen(chunk);
            total += k;
            chars += utf8_chars(chunk, k);
            before = k > 1 ? chunk[k - 2] : last;
            last = chunk[k - 1];
            if (last == '\n')
                break;
        }
    }
    const size_t end = last == '\n' ? 1u + (before == '\r') : 0u; /* "\n" or "\r\n" */
    const size_t content = total - end;
    chars -= end;
    /* the buffer holds KICK_LINE_CHARS of the widest UTF-8 characters */
    if (chars > KICK_LINE_CHARS || content > (size_t)num - 3) {
        ps->too_long = 1;
        ps->content++;
        report(ps, ps->lineno,
               "line too long (%zu characters, at most %d): split it; a text continues on "
               "indented lines below its key",
               chars, KICK_LINE_CHARS);
        str[0] = '\n';
        str[1] = '\0';
        return str;
    }
    if (ps->raw_cap < (size_t)num) {
        char *r = realloc(ps->raw, (size_t)num);
        if (!r) {
            ps->out_of_memory = 1;
            return NULL;
        }
        ps->raw = r;
        ps->raw_cap = (size_t)num;
    }
    memcpy(ps->raw, str, len + 1);
    if (!blank_or_comment(str, ps->lineno == 1))
        ps->content++;
    return str;
}

/* ---- the file ---- */

/* The file name without folder and extension. */
static char *file_stem(const char *path)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    size_t n = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    char *s = malloc(n + 1);
    if (s) {
        memcpy(s, base, n);
        s[n] = '\0';
    }
    return s;
}

/* Parses TEXT (n bytes, NUL-terminated at n) as the lesson at ps->path. */
static void load_text(struct parser *ps, struct kick_lesson *l, char *text, long n)
{
    l->path = strdup(ps->path);
    l->stem = file_stem(ps->path);
    if (!l->path || !l->stem) {
        ps->out_of_memory = 1;
        return;
    }
    char why[ERR_LEN], better[KICK_NAME_MAX];
    if (check_folder_name(l->stem, why, sizeof why)) {
        suggest_folder_name(l->stem, better, sizeof better);
        report(ps, 0,
               "the file name gives the output folder `%s`, which %s: rename the file; "
               FOLDER_NAME_RULE " characters before the extension, for example `%s.lesson`",
               l->stem, why, better);
    } else if (ps->opts->lesson_stem_rule
               && ps->opts->lesson_stem_rule(l->stem, why, sizeof why)) {
        report(ps, 0, "%s", why);
    }

    if (n > 0) {
        ps->f = fmemopen(text, (size_t)n, "r");
        if (!ps->f) {
            report(ps, 0, "cannot read the file: %s", strerror(errno));
            return;
        }
        if (kick_ini_parse_lines(read_line, ps, on_key, ps, KICK_LINE_BYTES) < 0)
            ps->out_of_memory = 1;
        finish_line(ps);
        fclose(ps->f);
        ps->f = NULL;
    }

    if (ps->content == 0) {
        report(ps, 0, "the file is empty: a lesson needs at least one run, for example "
                      "`[run walk]` with `steps = 10` below it");
        return;
    }
    if (ps->n_runs == 0) {
        report(ps, 0, "no [run NAME] section: add one, for example `[run walk]` with "
                      "`steps = 10` below it");
        /* Still check the settings that are there. */
        kick_params_default(&l->base);
        kick_parse_apply(ps, -1, &l->base);
        return;
    }
    kick_parse_build(ps, l);
}

/* Parses N bytes of TEXT_IN, checked to be a lesson's text first. */
static void load(struct parser *ps, struct kick_lesson *l, const char *text_in, size_t n_in)
{
    if (n_in > KICK_LESSON_MAX_BYTES) {
        report(ps, 0, "the file is more than 1 MiB; a lesson is at most 1 MiB: split it into "
                      "several lessons");
        return;
    }
    if (memchr(text_in, '\0', n_in)) {
        report(ps, 0, "the file contains NUL bytes, so it is not a text file: give the path of "
                      "a .lesson text file");
        return;
    }
    char *text = malloc(n_in + 1);
    if (!text) {
        ps->out_of_memory = 1;
        return;
    }
    memcpy(text, text_in, n_in);
    text[n_in] = '\0';
    load_text(ps, l, text, (long)n_in);
    /* kept: what was parsed is what summary.txt's SHA-256 is of (a second
     * read of the path may give other bytes, or none from a pipe) */
    l->text = text;
    l->text_len = n_in;
}

/* Stable sort of the diagnostics added by this load, by line. */
struct numbered {
    struct kick_diag d;
    size_t order;
};

static int by_line(const void *a, const void *b)
{
    const struct numbered *x = a, *y = b;
    if (x->d.line != y->d.line)
        return x->d.line < y->d.line ? -1 : 1;
    return x->order < y->order ? -1 : x->order > y->order;
}

static void sort_diags(struct kick_diags *d, size_t from)
{
    size_t n = d->count - from;
    if (n < 2)
        return;
    struct numbered *tmp = malloc(n * sizeof *tmp);
    if (!tmp)
        return; /* unsorted is still correct, only less tidy */
    for (size_t i = 0; i < n; i++)
        tmp[i] = (struct numbered){ d->items[from + i], i };
    qsort(tmp, n, sizeof *tmp, by_line);
    for (size_t i = 0; i < n; i++)
        d->items[from + i] = tmp[i].d;
    free(tmp);
}

static int load_lesson(const char *path, const char *text, size_t n,
                       const struct kick_load_options *o, struct kick_lesson *out,
                       struct kick_diags *diags);

/* Checks each suggested edit of L (a good lesson, read from PATH or TEXT
 * with options O) by reading the lesson again with it; what that finds is
 * reported at the edit's line. Returns how many problems were reported. */
static int check_tries(const char *path, const char *text, size_t n,
                       const struct kick_load_options *o, const struct kick_lesson *L,
                       struct kick_diags *diags)
{
    int failed = 0;
    for (size_t k = 0; k < L->n_tries; k++) {
        const struct kick_try *t = &L->tries[k];
        const char *edits[KICK_TRY_MAX_EDITS];
        for (size_t i = 0; i < t->n_edits; i++)
            edits[i] = t->edit[i];
        struct kick_load_options with = *o;
        with.edits = edits;
        with.n_edits = t->n_edits;
        struct kick_diags found = {0};
        struct kick_lesson tried;
        if (load_lesson(path, text, n, &with, &tried, &found)) {
            for (size_t i = 0; i < found.count; i++) {
                const struct kick_diag *d = &found.items[i];
                char at[32] = "";
                if (d->line && d->line != t->line)
                    snprintf(at, sizeof at, " at line %d", d->line);
                if (d->line)
                    kick_diags_add(diags, path, t->line,
                                   "the suggested edit `%s` would make the lesson invalid%s: %s",
                                   t->text, at, d->message);
                else /* the edit itself: its form, its run, its key or its value */
                    kick_diags_add(diags, path, t->line, "the suggested edit `%s`: %s", t->text,
                                   d->message);
            }
            failed += (int)found.count;
        }
        kick_lesson_free(&tried);
        kick_diags_free(&found);
    }
    return failed;
}

static int load_lesson(const char *path, const char *text, size_t n,
                       const struct kick_load_options *o, struct kick_lesson *out,
                       struct kick_diags *diags)
{
    static const struct kick_load_options plain = { .n_sets = 0 };
    struct kick_diags local = { 0 };
    struct parser ps = { .path = path, .opts = o ? o : &plain,
                         .diags = diags ? diags : &local, .last_entry = -1 };
    size_t from = ps.diags->count;
    memset(out, 0, sizeof *out);

    load(&ps, out, text, n);
    if (ps.out_of_memory)
        report(&ps, 0, "out of memory while reading the lesson");

    for (size_t i = 0; i < ps.n_entries; i++) {
        free(ps.entries[i].value);
        free(ps.entries[i].lines);
    }
    free(ps.entries);
    free(ps.raw);

    /* a good lesson's suggested edits, each read as the file edited so */
    if (!ps.errors && !ps.opts->n_edits && out->n_tries)
        ps.errors += check_tries(path, text, n, ps.opts, out, ps.diags);

    sort_diags(ps.diags, from);
    kick_diags_free(&local);
    if (ps.errors)
        kick_lesson_free(out);
    return ps.errors;
}

int kick_lesson_load_text_with(const char *name, const char *text, size_t n,
                               const struct kick_load_options *o, struct kick_lesson *out,
                               struct kick_diags *diags)
{
    return load_lesson(name, text, n, o, out, diags);
}

int kick_lesson_load_text(const char *name, const char *text, size_t n,
                          struct kick_lesson *out, struct kick_diags *diags)
{
    return load_lesson(name, text, n, NULL, out, diags);
}

void kick_lesson_free(struct kick_lesson *l)
{
    if (!l)
        return;
    free(l->path);
    free(l->stem);
    free(l->title);
    free(l->goal);
    free(l->questions);
    free(l->notes);
    free(l->text);
    free(l->tries);
    free(l->runs);
    for (size_t k = 0; k < KICK_MAX_SWEEPS; k++)
        kick_lesson_sweep_free(&l->sweeps[k]);
    memset(l, 0, sizeof *l);
}

const struct kick_run *kick_lesson_find_run(const struct kick_lesson *l, const char *name)
{
    if (!l || !name)
        return NULL;
    for (size_t i = 0; i < l->n_runs; i++)
        if (!strcmp(l->runs[i].name, name))
            return &l->runs[i];
    return NULL;
}
