/* sweep.c - the keys of a [sweep] section: its axes, the run its cells
 * start from, how they start and what they measure.
 *
 * An axis is `SECTION.KEY FROM TO COUNT` for a number key (COUNT values
 * evenly spaced from FROM to TO, both included) or `SECTION.KEY VALUE ...`
 * for a choice key. `start` says where each cell starts: the run's state,
 * its periodic gait, or (continue) where the cell before it along x ended.
 * Every value along an axis is set on a scratch copy of
 * the run's settings when the axis is read, so a sweep never starts a cell
 * with a value the lesson parser would have refused.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/integer.h"
#include "lesson/lesson.h"

#define ERR_LEN 1024
#define MAX_TOKENS 1024 /* words of one axis */

static void clear_axis(struct kick_sweep_axis *a)
{
    if (a->choices)
        for (int i = 0; i < a->count; i++)
            free(a->choices[i]);
    free(a->choices);
    memset(a, 0, sizeof *a);
}

void kick_lesson_sweep_free(struct kick_sweep *s)
{
    if (!s)
        return;
    clear_axis(&s->axis[0]);
    clear_axis(&s->axis[1]);
    memset(s, 0, sizeof *s);
}

/* Splits s (modified) at white space; returns the number of words. */
static int split_words(char *s, char **words, int max)
{
    int n = 0;
    char *save = NULL;
    for (char *w = strtok_r(s, " \t\r\n", &save); w; w = strtok_r(NULL, " \t\r\n", &save)) {
        if (n == max)
            return max + 1;
        words[n++] = w;
    }
    return n;
}

/* Splits "section.key" into its parts; -1 when there is no dot. */
static int split_key(const char *full, char *section, size_t ns, char *key, size_t nk)
{
    const char *dot = strchr(full, '.');
    if (!dot)
        return -1;
    snprintf(section, ns, "%.*s", (int)(dot - full), full);
    snprintf(key, nk, "%s", dot + 1);
    return 0;
}

static double axis_value(const struct kick_sweep_axis *a, int i)
{
    if (a->count == 1 || i == 0)
        return a->from;
    if (i == a->count - 1)
        return a->to;
    return a->from + (a->to - a->from) * i / (a->count - 1);
}

int kick_lesson_sweep_axis_format(const struct kick_sweep_axis *a, int i, char *buf,
                                  size_t n)
{
    if (!a || i < 0 || i >= a->count || !n)
        return -1;
    int w;
    if (!a->numeric) {
        w = snprintf(buf, n, "%s", a->choices[i]);
        return w < 0 || (size_t)w >= n ? -1 : 0;
    }
    double v = axis_value(a, i);
    char section[64], key[64];
    int type = -1;
    if (!split_key(a->key, section, sizeof section, key, sizeof key))
        type = kick_key_lookup(section, key, NULL, 0);
    if (type == KICK_KEY_INTEGER && fabs(v - round(v)) < 1e-9) {
        w = snprintf(buf, n, "%.0f", round(v));
    } else {
        /* 15 digits: the decimal grid the lesson meant (0.0094, not
         * 0.0093999999999999986), within rounding of v. */
        w = snprintf(buf, n, "%.15g", v);
    }
    return w < 0 || (size_t)w >= n ? -1 : 0;
}

/* A whole number >= 1, the whole of s. */
static int parse_count(const char *s, int *out)
{
    return kick_int_parse_int(s, 1, 1000000000, out) == KICK_INT_OK ? 0 : -1;
}

/* A key written without its section: say which section has it. */
static const char *section_of(const char *key)
{
    size_t n;
    const struct kick_key_doc *d = kick_key_docs(&n);
    for (size_t i = 0; i < n; i++)
        if (!strcmp(d[i].key, key) && strcmp(d[i].section, "lesson") && strcmp(d[i].section, "sweep"))
            return d[i].section;
    return NULL;
}

static int parse_axis(struct kick_sweep_axis *a, const char *name, const char *value,
                      const struct kick_params *base, char *err, size_t errlen)
{
    char *copy = malloc(strlen(value) + 1);
    char **words = malloc(MAX_TOKENS * sizeof *words);
    struct kick_params *scratch = malloc(sizeof *scratch);
    int rc = -1;
    if (!copy || !words || !scratch) {
        snprintf(err, errlen, "out of memory");
        goto done;
    }
    strcpy(copy, value);
    *scratch = *base;
    int nw = split_words(copy, words, MAX_TOKENS);
    if (nw == 0) {
        snprintf(err, errlen,
                 "sweep.%s has no value: write `%s = SECTION.KEY FROM TO COUNT`, for example "
                 "`%s = actuation.delay 0 0.5 11`",
                 name, name, name);
        goto done;
    }
    if (nw > MAX_TOKENS) {
        snprintf(err, errlen, "sweep.%s has more than %d values: sweep fewer", name,
                 MAX_TOKENS - 1);
        goto done;
    }
    char section[64], key[64], msg[ERR_LEN];
    if (split_key(words[0], section, sizeof section, key, sizeof key)) {
        const char *home = section_of(words[0]);
        if (home)
            snprintf(err, errlen,
                     "sweep.%s: name the setting with its section: write `%s.%s` instead of "
                     "`%s`",
                     name, home, words[0], words[0]);
        else
            snprintf(err, errlen,
                     "sweep.%s: `%s` is not SECTION.KEY: write the setting to sweep first, for "
                     "example `%s = actuation.delay 0 0.5 11`",
                     name, words[0], name);
        goto done;
    }
    if (strlen(words[0]) >= sizeof a->key) {
        snprintf(err, errlen, "sweep.%s: `%.40s...` is not a setting", name, words[0]);
        goto done;
    }
    if (!strcmp(section, "lesson") || !strcmp(section, "sweep")) {
        snprintf(err, errlen,
                 "sweep.%s: `%s` cannot be swept: an axis takes a setting of [model], "
                 "[impact], [events], [actuation], [solver], [render] or [run NAME]",
                 name, words[0]);
        goto done;
    }
    int type = kick_key_lookup(section, key, msg, sizeof msg);
    if (type < 0) {
        snprintf(err, errlen, "sweep.%s: %s", name, msg);
        goto done;
    }
    struct kick_sweep_axis t = { 0 };
    snprintf(t.key, sizeof t.key, "%s", words[0]);
    if (type == KICK_KEY_NUMBER || type == KICK_KEY_INTEGER) {
        if (nw != 4) {
            snprintf(err, errlen,
                     "sweep.%s: `%s` is a number, so its axis is `%s FROM TO COUNT`, for "
                     "example `%s = %s 0 1 11`",
                     name, words[0], words[0], name, words[0]);
            goto done;
        }
        for (int k = 1; k <= 2; k++)
            if (kick_params_set(scratch, section, key, words[k], msg, sizeof msg)) {
                snprintf(err, errlen, "sweep.%s: %s: %s", name, k == 1 ? "FROM" : "TO", msg);
                goto done;
            }
        if (parse_count(words[3], &t.count)) {
            snprintf(err, errlen,
                     "sweep.%s: COUNT = `%s` must be a whole number >= 1 (the number of "
                     "values from FROM to TO)",
                     name, words[3]);
            goto done;
        }
        t.numeric = 1;
        t.from = strtod(words[1], NULL);
        t.to = strtod(words[2], NULL);
        /* The values in between (integer keys may fall between whole
         * numbers); a count beyond the cell limit is reported as such. */
        for (int i = 0; i < t.count && t.count <= KICK_SWEEP_MAX_CELLS; i++) {
            char v[64];
            if (kick_lesson_sweep_axis_format(&t, i, v, sizeof v) ||
                kick_params_set(scratch, section, key, v, msg, sizeof msg)) {
                snprintf(err, errlen,
                         "sweep.%s: value %d of %d: %s; choose FROM, TO and COUNT so every "
                         "value is allowed",
                         name, i + 1, t.count, msg);
                goto done;
            }
        }
    } else if (type == KICK_KEY_CHOICE) {
        if (nw < 2) {
            snprintf(err, errlen,
                     "sweep.%s: `%s` is a choice, so its axis lists the values, for example "
                     "`%s = actuation.legs both stance swing`",
                     name, words[0], name);
            goto done;
        }
        for (int k = 1; k < nw; k++) {
            if (kick_params_set(scratch, section, key, words[k], msg, sizeof msg)) {
                snprintf(err, errlen, "sweep.%s: %s", name, msg);
                goto done;
            }
            for (int j = 1; j < k; j++)
                if (!strcmp(words[j], words[k])) {
                    snprintf(err, errlen, "sweep.%s: `%s` is listed twice: name each value once",
                             name, words[k]);
                    goto done;
                }
        }
        t.count = nw - 1;
        t.choices = calloc((size_t)t.count, sizeof *t.choices);
        if (!t.choices) {
            snprintf(err, errlen, "out of memory");
            goto done;
        }
        for (int k = 0; k < t.count; k++) {
            t.choices[k] = malloc(strlen(words[k + 1]) + 1);
            if (!t.choices[k]) {
                clear_axis(&t);
                snprintf(err, errlen, "out of memory");
                goto done;
            }
            strcpy(t.choices[k], words[k + 1]);
        }
    } else {
        snprintf(err, errlen,
                 "sweep.%s: `%s` cannot be swept: an axis takes a number key (`FROM TO COUNT`) "
                 "or a choice key (`VALUE VALUE ...`)",
                 name, words[0]);
        goto done;
    }
    clear_axis(a);
    *a = t;
    rc = 0;
done:
    free(copy);
    free(words);
    free(scratch);
    return rc;
}

static int set_run(struct kick_sweep *s, const struct kick_lesson *l, const char *value,
                   char *err, size_t errlen)
{
    char name[KICK_NAME_MAX];
    const char *v = value;
    while (isspace((unsigned char)*v))
        v++;
    size_t n = strlen(v);
    while (n && isspace((unsigned char)v[n - 1]))
        n--;
    if (n == 0) {
        snprintf(s->run, sizeof s->run, "%s", l->n_runs ? l->runs[0].name : "");
        return 0;
    }
    snprintf(name, sizeof name, "%.*s", (int)n, v);
    if (n < KICK_NAME_MAX && kick_lesson_find_run(l, name)) {
        memcpy(s->run, name, sizeof s->run);
        return 0;
    }
    const char *names[KICK_MAX_RUNS];
    size_t k = 0;
    for (; k < l->n_runs && k < KICK_MAX_RUNS; k++)
        names[k] = l->runs[k].name;
    const char *close = kick_closest_word(name, names, k);
    int w = snprintf(err, errlen, "sweep.run: there is no run named `%s`;", name);
    size_t at = w > 0 ? (size_t)w : 0;
    if (close && at < errlen) {
        w = snprintf(err + at, errlen - at, " did you mean `%s`?", close);
        at += w > 0 ? (size_t)w : 0;
    }
    for (size_t i = 0; i < k && at < errlen; i++) {
        w = snprintf(err + at, errlen - at, "%s%s", i ? ", " : " the runs are: ", names[i]);
        at += w > 0 ? (size_t)w : 0;
    }
    return -1;
}

static int set_measures(struct kick_sweep *s, const char *value, char *err, size_t errlen)
{
    char *copy = malloc(strlen(value) + 1);
    if (!copy) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    strcpy(copy, value);
    char *words[KICK_SWEEP_MAX_MEASURES + 1];
    int n = split_words(copy, words, KICK_SWEEP_MAX_MEASURES);
    int rc = -1;
    if (n == 0) {
        int i = kick_key_choice("sweep", "measure", "", err, errlen);
        (void)i;
        goto done;
    }
    for (int k = 0; k < n && k < KICK_SWEEP_MAX_MEASURES; k++) {
        if (kick_key_choice("sweep", "measure", words[k], err, errlen) < 0)
            goto done;
        for (int j = 0; j < k; j++)
            if (!strcmp(words[j], words[k])) {
                snprintf(err, errlen, "sweep.measure: `%s` is listed twice: name each once",
                         words[k]);
                goto done;
            }
    }
    if (n > KICK_SWEEP_MAX_MEASURES) {
        snprintf(err, errlen, "sweep.measure: at most %d measures: drop some",
                 KICK_SWEEP_MAX_MEASURES);
        goto done;
    }
    s->n_measures = n;
    for (int k = 0; k < n; k++)
        snprintf(s->measures[k], sizeof s->measures[k], "%s", words[k]);
    rc = 0;
done:
    free(copy);
    return rc;
}

/* target = MEASURE LO HI: a band of values to aim for on MEASURE's panel. */
static int set_target(struct kick_sweep *s, const char *value, char *err, size_t errlen)
{
    char copy[256];
    snprintf(copy, sizeof copy, "%s", value);
    char *w[4];
    const int n = split_words(copy, w, 3);
    char *e1 = NULL, *e2 = NULL;
    double lo = 0, hi = 0;
    if (n == 3) {
        lo = strtod(w[1], &e1);
        hi = strtod(w[2], &e2);
    }
    if (n != 3 || *e1 || *e2 || !isfinite(lo) || !isfinite(hi) || !(lo < hi)) {
        snprintf(err, errlen, "sweep.target = `%s`: write MEASURE LO HI, two numbers with "
                              "LO < HI (alpha 0.19 0.21)", value);
        return -1;
    }
    if (kick_key_choice("sweep", "measure", w[0], err, errlen) < 0)
        return -1;
    snprintf(s->target, sizeof s->target, "%s", w[0]);
    s->target_lo = lo;
    s->target_hi = hi;
    return 0;
}

/* against = MEASURE: line plots against it. */
static int set_against(struct kick_sweep *s, const char *value, char *err, size_t errlen)
{
    char copy[256];
    snprintf(copy, sizeof copy, "%s", value);
    char *w[2];
    if (split_words(copy, w, 1) != 1) {
        snprintf(err, errlen, "sweep.against = `%s`: name one measure (speed)", value);
        return -1;
    }
    if (kick_key_choice("sweep", "measure", w[0], err, errlen) < 0)
        return -1;
    snprintf(s->against, sizeof s->against, "%s", w[0]);
    return 0;
}

int kick_lesson_sweep_set(struct kick_sweep *s, const struct kick_lesson *l, const char *key,
                          const char *value, char *err, size_t errlen)
{
    char local[8];
    if (!err || !errlen) {
        err = local;
        errlen = sizeof local;
    }
    err[0] = '\0';
    if (!value)
        value = "";
    s->present = 1;
    if (!strcmp(key, "run"))
        return set_run(s, l, value, err, errlen);
    if (!strcmp(key, "measure"))
        return set_measures(s, value, err, errlen);
    if (!strcmp(key, "target"))
        return set_target(s, value, err, errlen);
    if (!strcmp(key, "against"))
        return set_against(s, value, err, errlen);
    if (!strcmp(key, "start")) {
        char word[64];
        const char *v = value;
        while (isspace((unsigned char)*v))
            v++;
        size_t n = strcspn(v, " \t\r\n");
        snprintf(word, sizeof word, "%.*s", (int)(n < 63 ? n : 63), v);
        if (v[n] && v[n + strspn(v + n, " \t\r\n")]) {
            snprintf(err, errlen, "sweep.start = `%s` is not allowed: write one of initial, "
                                  "fixpoint, continue", v);
            return -1;
        }
        int i = kick_key_choice("sweep", "start", word, err, errlen);
        if (i < 0)
            return -1;
        s->start = (enum kick_sweep_start)i;
        return 0;
    }
    if (!strcmp(key, "x") || !strcmp(key, "y")) {
        int i = key[0] == 'y';
        const struct kick_run *r = kick_lesson_find_run(l, s->run);
        if (parse_axis(&s->axis[i], key, value, r ? &r->params : &l->base, err, errlen))
            return -1;
        if (s->n_axes < i + 1)
            s->n_axes = i + 1;
        return 0;
    }
    kick_key_lookup("sweep", key, err, errlen);
    return -1;
}
