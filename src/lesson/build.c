/* build.c - the lesson parser's second pass (parser.h): the base sections
 * applied to the defaults, each run's keys to a copy of the base, each run
 * validated, the --set overrides and [lesson] try's edits, the sweeps. */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/parse.h"


/* ---- pass 2: settings, runs, sweep ---- */

static void set_text(struct parser *ps, struct kick_lesson *l, const struct entry *e)
{
    char **field = !strcmp(e->key, "title")       ? &l->title
                   : !strcmp(e->key, "goal")      ? &l->goal
                   : !strcmp(e->key, "questions") ? &l->questions
                   : !strcmp(e->key, "notes")     ? &l->notes
                                                  : NULL;
    if (!field || !e->value[0])
        return;
    free(*field);
    *field = strdup(e->value);
    if (!*field)
        ps->out_of_memory = 1;
}

struct run_report {
    struct parser *ps;
    const char *name;
    int line;
    int with_sets; /* the run's settings include --set overrides: 1; a suggested edit: 2 */
    int side_by_side; /* the problem is the side-by-side's, drawn at the run's settings */
};

static void report_run_problem(void *ctx, const char *message)
{
    struct run_report *r = ctx;
    /* an override meant for another run that this one cannot take: say how
     * to give it to one run only */
    const int every_run = r->with_sets == 1 && r->ps->n_runs > 1;
    report(r->ps, r->line, "run `%s`%s%s: %s%s", r->name,
           r->with_sets == 2 ? " (with the suggested edit)"
           : r->with_sets ? " (with the --set overrides)"
                          : "",
           r->side_by_side ? " (the lesson's side-by-side, drawn at its settings in [render] "
                             "pictures)"
                           : "",
           message,
           every_run ? " (--set SECTION.KEY=VALUE changes every run; --set "
                       "RUN.SECTION.KEY=VALUE changes the run called RUN only)"
                     : "");
}

int kick_parse_apply(struct parser *ps, int scope, struct kick_params *p)
{
    char err[ERR_LEN];
    int failed = 0;
    for (size_t i = 0; i < ps->n_entries; i++) {
        const struct entry *e = &ps->entries[i];
        if (e->scope != scope || !strcmp(e->section, "lesson") || !strcmp(e->section, "sweep"))
            continue;
        if (kick_params_set(p, e->section, e->key, e->value, err, sizeof err)) {
            report(ps, e->line, "%s", err);
            failed++;
        }
    }
    return failed;
}

/* The override lines of run SCOPE, as written, for its label. */
static void keep_overrides(struct parser *ps, int scope, struct kick_run *r)
{
    r->n_overrides = 0;
    for (size_t i = 0; i < ps->n_entries && r->n_overrides < KICK_MAX_OVERRIDES; i++) {
        const struct entry *e = &ps->entries[i];
        if (e->scope != scope || !strcmp(e->section, "run"))
            continue;
        struct kick_override *o = &r->overrides[r->n_overrides++];
        snprintf(o->key, sizeof o->key, "%s.%s", e->section, e->key);
        snprintf(o->value, sizeof o->value, "%s", e->value);
        o->line = e->line;
    }
}

static void read_sweep(struct parser *ps, struct kick_lesson *l, size_t k)
{
    char err[ERR_LEN];
    struct kick_sweep *s = &l->sweeps[k];
    s->present = 1;
    s->line = ps->sweeps[k].line;
    snprintf(s->name, sizeof s->name, "%s", ps->sweeps[k].name);
    /* Defaults first, from the key table, through the same path as a line. */
    size_t n;
    const struct kick_key_doc *docs = kick_key_docs(&n);
    for (size_t i = 0; i < n; i++)
        if (!strcmp(docs[i].section, "sweep") && docs[i].deflt[0] &&
            kick_lesson_sweep_set(s, l, docs[i].key, docs[i].deflt, err, sizeof err))
            report(ps, s->line, "%s", err);
    if (l->n_runs)
        snprintf(s->run, sizeof s->run, "%s", l->runs[0].name);
    /* `run` before the axes: their values are checked against its settings. */
    int x_line = 0, y_line = 0, bad_axis = 0;
    for (int pass = 0; pass < 2; pass++) {
        for (size_t i = 0; i < ps->n_entries; i++) {
            const struct entry *e = &ps->entries[i];
            if (e->scope != SWEEP_SCOPE(k) || (pass == 0) != !strcmp(e->key, "run"))
                continue;
            int rc = kick_lesson_sweep_set(s, l, e->key, e->value, err, sizeof err);
            if (rc)
                report(ps, e->line, "%s", err);
            if (!strcmp(e->key, "x")) {
                x_line = e->line;
                bad_axis |= rc != 0;
            } else if (!strcmp(e->key, "y")) {
                y_line = e->line;
                bad_axis |= rc != 0;
            }
        }
    }
    if (!x_line) {
        report(ps, s->line,
               "the [sweep] has no x axis: add one, for example `x = actuation.delay 0 0.5 11`");
        return;
    }
    if (bad_axis)
        return;
    if (y_line && !strcmp(s->axis[0].key, s->axis[1].key)) {
        report(ps, y_line, "x and y both sweep `%s`: sweep two different settings, or drop y",
               s->axis[0].key);
        return;
    }
    double cells = (double)s->axis[0].count * (y_line ? s->axis[1].count : 1);
    if (cells > KICK_SWEEP_MAX_CELLS)
        report(ps, y_line ? y_line : x_line,
               "the sweep has %.0f cells; the limit is %d: lower the COUNT of x%s", cells,
               KICK_SWEEP_MAX_CELLS, y_line ? " or y" : "");
}

/* One override `[RUN.]SECTION.KEY=VALUE`: the run is everything before
 * the last two dots of the name (run names may hold dots; sections and keys
 * do not), none for every run. Returns 0, or -1 with how to write it in err. */
struct set_parts {
    char run[KICK_NAME_MAX]; /* "" for every run */
    char section[64], key[64];
    const char *value;
};

static int split_set(const char *set, struct set_parts *sp, char *err, size_t errlen)
{
    const char *eq = strchr(set, '=');
    const char *last = NULL, *before = NULL;
    for (const char *c = set; eq && c < eq; c++)
        if (*c == '.') {
            before = last;
            last = c;
        }
    const char *section = before ? before + 1 : set;
    const long run_len = before ? before - set : 0;
    if (!eq || !last || last == section || eq == last + 1 || (before && run_len == 0)
        || run_len >= KICK_NAME_MAX || last - section >= (long)sizeof sp->section
        || eq - last - 1 >= (long)sizeof sp->key) {
        snprintf(err, errlen, "write it as SECTION.KEY=VALUE for every run, or "
                              "RUN.SECTION.KEY=VALUE for the run called RUN, for example "
                              "render.width=640");
        return -1;
    }
    snprintf(sp->run, sizeof sp->run, "%.*s", (int)run_len, set);
    snprintf(sp->section, sizeof sp->section, "%.*s", (int)(last - section), section);
    snprintf(sp->key, sizeof sp->key, "%.*s", (int)(eq - last - 1), last + 1);
    sp->value = eq + 1;
    return 0;
}

/* Says which runs there are when an override names another: "no run
 * `x` (did you mean `y`?): the runs are a, b". */
static void no_such_run(struct parser *ps, const char *run, char *err, size_t errlen)
{
    const char *names[KICK_MAX_RUNS];
    size_t len = 0;
    for (size_t i = 0; i < ps->n_runs; i++)
        names[i] = ps->runs[i].name;
    const char *close = kick_closest_word(run, names, ps->n_runs);
    len += (size_t)snprintf(err, errlen, "the lesson has no run `%s`", run);
    if (close && len < errlen)
        len += (size_t)snprintf(err + len, errlen - len, " (did you mean `%s`?)", close);
    for (size_t i = 0; i < ps->n_runs && len < errlen; i++)
        len += (size_t)snprintf(err + len, errlen - len, "%s`%s`", i ? ", " : ": its runs are ",
                                names[i]);
    if (len < errlen)
        snprintf(err + len, errlen - len, "; without a run name the override changes every run");
}

/* Applies the suggested edits and then the --set overrides to p: those
 * for every run, and when RUN is not NULL those that name it. With RUN
 * NULL, every one is checked (its form, its run, its key and value, on p)
 * and each bad one reported, at line 0: they are not lines of the file.
 * Returns how many failed. */
static int apply_sets(struct parser *ps, struct kick_params *p, const char *run,
                      int report_them)
{
    char err[ERR_LEN];
    int failed = 0;
    const size_t n_edits = ps->opts->n_edits;
    for (size_t i = 0; i < n_edits + ps->opts->n_sets; i++) {
        const char *set = i < n_edits ? ps->opts->edits[i] : ps->opts->sets[i - n_edits];
        struct set_parts sp;
        int bad = split_set(set, &sp, err, sizeof err);
        if (!bad && sp.run[0] && !run) {
            size_t k = 0;
            while (k < ps->n_runs && strcmp(ps->runs[k].name, sp.run))
                k++;
            if (k == ps->n_runs) {
                no_such_run(ps, sp.run, err, sizeof err);
                bad = 1;
            }
        }
        if (!bad && run && sp.run[0] && strcmp(sp.run, run))
            continue; /* another run's */
        if (bad || kick_params_set(p, sp.section, sp.key, sp.value, err, sizeof err)) {
            if (report_them && i < n_edits) /* check_tries says which edit */
                report(ps, 0, "%s", err);
            else if (report_them)
                report(ps, 0, "--set %s: %s", set, err);
            failed++;
        }
    }
    return failed;
}

/* ---- [lesson] try: the suggested edits ---- */

/* S[0..n) without the blanks around it. */
static const char *span_trim(const char *s, size_t *n)
{
    while (*n && isspace((unsigned char)*s)) { // NOLINT(clang-analyzer-core.uninitialized.ArraySubscript)
        s++;
        (*n)--;
    }
    while (*n && isspace((unsigned char)s[*n - 1]))
        (*n)--;
    return s;
}

/* One override `NAME = VALUE` of a try, s[0..n), into t's next edit.
 * Returns 0, or -1 after reporting at LINE why not. */
static int read_edit(struct parser *ps, struct kick_try *t, const char *s, size_t n, int line)
{
    s = span_trim(s, &n);
    if (!n) {
        report(ps, line, "try: an empty edit (two `,` in a row, or a `,` that ends the last "
                         "line): remove the `,` or write the edit after it");
        return -1;
    }
    const char *eq = memchr(s, '=', n);
    size_t nl = eq ? (size_t)(eq - s) : 0, vl = eq ? n - nl - 1 : 0;
    const char *name = eq ? span_trim(s, &nl) : s, *value = eq ? span_trim(eq + 1, &vl) : s;
    int spaced = 0;
    for (size_t i = 0; i < nl; i++)
        spaced |= isspace((unsigned char)name[i]);
    if (!eq || !nl || !vl || spaced || !memchr(name, '.', nl)) {
        report(ps, line, "try: `%.*s` is not an edit: write `SECTION.KEY = VALUE` (every run) or "
                         "`RUN.SECTION.KEY = VALUE` (the run called RUN), several in one try "
                         "separated by `,`, tries separated by `|` or on lines of their own, "
                         "for example `try = figure3.run.dphi1 = -2.1 | model.slope = 0.01`",
               (int)(n < QUOTE_MAX ? n : QUOTE_MAX), s);
        return -1;
    }
    if (t->n_edits == KICK_TRY_MAX_EDITS || nl + vl + 2 > KICK_EDIT_MAX) {
        report(ps, line, "try: `%.*s` is too long: a try makes at most %d edits of at most %d "
                         "characters each; split it",
               (int)(n < QUOTE_MAX ? n : QUOTE_MAX), s, KICK_TRY_MAX_EDITS, KICK_EDIT_MAX - 2);
        return -1;
    }
    snprintf(t->edit[t->n_edits], KICK_EDIT_MAX, "%.*s=%.*s", (int)nl, name, (int)vl, value);
    size_t len = strlen(t->text);
    snprintf(t->text + len, sizeof t->text - len, "%s%.*s = %.*s", t->n_edits ? ", " : "",
             (int)nl, name, (int)vl, value);
    t->n_edits++;
    return 0;
}

/* The tries of one logical line of [lesson] try, s[0..len) (`A | B`, each
 * one or more edits separated by `,`), at LINE, into l->tries. Returns -1
 * when there is no room for more. */
static int read_try_line(struct parser *ps, struct kick_lesson *l, const char *s, size_t len,
                         int line)
{
    for (const char *a = s; a <= s + len;) {
        const char *bar = memchr(a, '|', (size_t)(s + len - a));
        const char *b = bar ? bar : s + len;
        size_t n = (size_t)(b - a);
        span_trim(a, &n);
        if (n) {
            if (l->n_tries == KICK_MAX_TRIES) {
                report(ps, line, "try: at most %d suggested edits per lesson; move the others "
                                 "into another lesson", KICK_MAX_TRIES);
                return -1;
            }
            struct kick_try *t = &l->tries[l->n_tries];
            *t = (struct kick_try){.line = line};
            int bad = 0;
            for (const char *c = a; c <= b && !bad;) {
                const char *comma = memchr(c, ',', (size_t)(b - c));
                const char *d = comma ? comma : b;
                bad = read_edit(ps, t, c, (size_t)(d - c), line) != 0;
                c = d + 1;
            }
            if (!bad)
                l->n_tries++;
        }
        a = b + 1;
    }
    return 0;
}

/* The tries of E (`try = A | B`, or one per line; a line that ends with
 * `,` goes on with more edits of its last try on the next) into l->tries. */
static void read_tries(struct parser *ps, struct kick_lesson *l, const struct entry *e)
{
    free(l->tries);
    l->tries = calloc(KICK_MAX_TRIES, sizeof *l->tries);
    l->n_tries = 0;
    char *joined = malloc(strlen(e->value) + 1);
    if (!l->tries || !joined) {
        free(joined);
        ps->out_of_memory = 1;
        return;
    }
    size_t used = 0;
    int first = 0; /* the line the logical line starts at */
    const char *line = e->value;
    for (size_t k = 0; k < e->n_lines && line; k++) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        const char *text = span_trim(line, &len);
        if (!used)
            first = e->lines[k];
        else
            joined[used++] = ' ';
        memcpy(joined + used, text, len);
        used += len;
        const int more = len && text[len - 1] == ',' && end; /* the try goes on */
        if (!more) {
            if (read_try_line(ps, l, joined, used, first))
                break;
            used = 0;
        }
        line = end ? end + 1 : NULL;
    }
    free(joined);
}

void kick_parse_build(struct parser *ps, struct kick_lesson *l)
{
    kick_params_default(&l->base);
    for (size_t i = 0; i < ps->n_entries; i++)
        if (ps->entries[i].scope == -1 && !strcmp(ps->entries[i].section, "lesson")) {
            if (!strcmp(ps->entries[i].key, "try"))
                read_tries(ps, l, &ps->entries[i]);
            else
                set_text(ps, l, &ps->entries[i]);
        }
    int base_failed = kick_parse_apply(ps, -1, &l->base);
    /* the overrides, checked once (on a copy of the base: an override for
     * one run is not the lesson's); each run gets its own below */
    struct kick_params scratch = l->base;
    int sets_failed = apply_sets(ps, &scratch, NULL, 1);
    apply_sets(ps, &l->base, "", 0);
    const unsigned pictures = l->base.render.pictures; /* for kick_run's pictures */
    if (ps->opts->no_pictures)
        l->base.render.pictures = 0;

    if (ps->n_runs) {
        l->runs = calloc(ps->n_runs, sizeof *l->runs);
        if (!l->runs) {
            ps->out_of_memory = 1;
            return;
        }
    }
    int slide_seen = 0; /* a run before this one is on the lesson's side-by-side */
    for (size_t k = 0; k < ps->n_runs; k++) {
        struct kick_run *r = &l->runs[k];
        snprintf(r->name, sizeof r->name, "%s", ps->runs[k].name);
        r->line = ps->runs[k].line;
        r->params = l->base;
        r->params.render.pictures = pictures;
        keep_overrides(ps, (int)k, r);
        int failed = kick_parse_apply(ps, (int)k, &r->params);
        /* the overrides last, as if the run section ended with them */
        if (!sets_failed)
            apply_sets(ps, &r->params, r->name, 0);
        r->pictures = r->params.render.pictures;
        if (ps->opts->no_pictures)
            r->params.render.pictures = 0;
        /* The lesson's side-by-side takes its size and frame clock from
         * the first run on it (render.c). */
        const int sets_slide = r->params.render.pictures && !slide_seen;
        slide_seen |= r->params.render.pictures != 0;
        /* Cross-checks only on settings that were all read as written: a
         * value left at its default by an error would only confuse. */
        if (!failed && !base_failed && !sets_failed) {
            struct run_report rr = { ps, r->name, r->line,
                                      ps->opts->n_edits ? 2 : ps->opts->n_sets > 0, 0 };
            /* That run's settings drawn in the pictures of [render] pictures,
             * even those it does not make itself (an MP4 at an odd size):
             * checked once its own settings are good, so what this finds is
             * the side-by-side's. */
            struct kick_params shown = r->params;
            shown.render.pictures = l->base.render.pictures & (KICK_PIC_SLIDE | KICK_PIC_VIDEOS);
            if (!kick_params_check(&r->params, report_run_problem, &rr) && ps->n_runs > 1
                && sets_slide && (shown.render.pictures & ~r->params.render.pictures)) {
                rr.side_by_side = 1;
                kick_params_check(&shown, report_run_problem, &rr);
            }
            rr.side_by_side = 0;
            if (ps->opts->records)
                kick_params_check_record(&r->params, report_run_problem, &rr);
        }
    }
    l->n_runs = ps->n_runs;
    for (size_t k = 0; k < ps->n_sweeps; k++)
        read_sweep(ps, l, k);
    l->n_sweeps = ps->n_sweeps;
}
