/* sweep_csv.c - a sweep's rows as sweep.csv and as shard files, and reading
 * shards back for --merge; see sweep.h (kick_sweep_write_rows,
 * kick_sweep_read_shard). */
#include "analysis/sweep.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lesson/integer.h"

/* ---- CSV ----------------------------------------------------------------- */

/* The measure columns of the header (after the axis keys). */
static void header_measures(FILE *f, const enum kick_measure *ms, int n)
{
    for (int k = 0; k < n; k++)
        kick_measure_write_header(f, ms[k]);
}

static void row_measures(FILE *f, const struct kick_sweep_cell *c, const enum kick_measure *ms,
                         int n)
{
    for (int k = 0; k < n; k++)
        kick_measure_info(ms[k])->write(f, c);
}

static void axes_header(FILE *f, const struct kick_sweep_result *r, int leading_comma)
{
    for (int a = 0; a < r->n_axes; a++)
        fprintf(f, "%s%s", (a || leading_comma) ? "," : "", r->axis[a].key);
}

static void axes_row(FILE *f, const struct kick_sweep_result *r, size_t i, int leading_comma)
{
    const int idx[2] = {(int)(i % (size_t)r->axis[0].count),
                        (int)(i / (size_t)r->axis[0].count)};
    for (int a = 0; a < r->n_axes; a++)
        fprintf(f, "%s%s", (a || leading_comma) ? "," : "", r->axis[a].text[idx[a]]); // NOLINT(clang-analyzer-core.uninitialized.ArraySubscript)
}

/* With start = fixpoint, after the measures: how each cell's gait search
 * went (sweep.h). */
static void gait_header(FILE *f, const struct kick_sweep_result *r)
{
    if (r->start == KICK_SWEEP_START_FIXPOINT)
        fputs(",gait_search,gait_starts", f);
}

static void gait_row(FILE *f, const struct kick_sweep_result *r, const struct kick_sweep_cell *c)
{
    if (r->start == KICK_SWEEP_START_FIXPOINT)
        fprintf(f, ",%s,%d", kick_cell_gait_name(c->gait), c->gait_starts);
}

/* Shard files carry every measure, in the table's order, so the merge
 * loses nothing: the list is the table's (measures.c), not written again
 * here, so a measure added there is in the shards too. */
static void all_measures(enum kick_measure ms[KICK_MEASURE_COUNT])
{
    for (int m = 0; m < KICK_MEASURE_COUNT; m++)
        ms[m] = (enum kick_measure)m;
}

static void shard_header(FILE *f, const struct kick_sweep_result *r)
{
    enum kick_measure all[KICK_MEASURE_COUNT];
    all_measures(all);
    fputs("cell,n_alpha", f);
    axes_header(f, r, 1);
    header_measures(f, all, KICK_MEASURE_COUNT);
    gait_header(f, r);
    fputc('\n', f);
}

void kick_sweep_write_rows(FILE *f, const struct kick_sweep_result *r, int shard, int shards)
{
    if (shards > 1) {
        enum kick_measure all[KICK_MEASURE_COUNT];
        all_measures(all);
        fprintf(f, "# kick sweep shard %d of %d, cells %zu, settings %016llx\n", shard, shards,
                r->n_cells, (unsigned long long)r->fingerprint);
        shard_header(f, r);
        for (size_t i = 0; i < r->n_cells; i++) {
            if (kick_sweep_shard_of(r, i, shards) != shard - 1)
                continue;
            fprintf(f, "%zu,%d", i, r->cells[i].n_alpha);
            axes_row(f, r, i, 1);
            row_measures(f, &r->cells[i], all, KICK_MEASURE_COUNT);
            gait_row(f, r, &r->cells[i]);
            fputc('\n', f);
        }
    } else {
        axes_header(f, r, 0);
        header_measures(f, r->measure, r->n_measures);
        gait_header(f, r);
        fputc('\n', f);
        for (size_t i = 0; i < r->n_cells; i++) {
            axes_row(f, r, i, 0);
            row_measures(f, &r->cells[i], r->measure, r->n_measures);
            gait_row(f, r, &r->cells[i]);
            fputc('\n', f);
        }
    }
}

/* ---- merging shards ------------------------------------------------------ */

/* Splits line (modified) at commas into at most max fields. */
static int split_fields(char *line, char **fields, int max)
{
    int n = 0;
    char *p = line;
    for (;;) {
        if (n == max)
            return -1;
        fields[n++] = p;
        char *c = strchr(p, ',');
        if (!c)
            break;
        *c = '\0';
        p = c + 1;
    }
    return n;
}

#define MAX_FIELDS (4 + 2 + KICK_MEASURE_COUNT + KICK_SWEEP_ALPHA + 2)

/* Steps *at past TEXT when it starts there. 0, or -1. */
static int take_text(const char **at, const char *text)
{
    const size_t n = strlen(text);
    if (strncmp(*at, text, n) != 0)
        return -1;
    *at += n;
    return 0;
}

/* A whole number lo..hi at *at (its digits, lesson/integer.h), stepped past. */
static int take_whole(const char **at, long long lo, long long hi, long long *v)
{
    const size_t n = strspn(*at, "0123456789");
    if (kick_int_parse_n(*at, n, lo, hi, v) != KICK_INT_OK)
        return -1;
    *at += n;
    return 0;
}

/* Sixteen hexadecimal digits at *at (a fingerprint), stepped past. */
static int take_hex64(const char **at, unsigned long long *v)
{
    *v = 0;
    for (int i = 0; i < 16; i++) {
        const char c = (*at)[i];
        const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
        if (d < 0)
            return -1;
        *v = *v << 4 | (unsigned long long)d;
    }
    *at += 16;
    return 0;
}

int kick_sweep_read_shard(FILE *f, const char *shown, int k, int n, struct kick_sweep_result *r,
                          unsigned char *seen, char *err, size_t errlen)
{
    char line[8192], want[8192];
    long long kk, nn, cells;
    unsigned long long fpr;
    const char *at = line;
    if (!fgets(line, sizeof line, f) || take_text(&at, "# kick sweep shard ")
        || take_whole(&at, 1, KICK_SWEEP_MAX_SHARDS, &kk) || take_text(&at, " of ")
        || take_whole(&at, kk, KICK_SWEEP_MAX_SHARDS, &nn) || take_text(&at, ", cells ")
        || take_whole(&at, 0, KICK_SWEEP_MAX_CELLS, &cells) || take_text(&at, ", settings ")
        || take_hex64(&at, &fpr) || take_text(&at, "\n") || *at) {
        snprintf(err, errlen, "%s: not a kick sweep shard (its first line is not "
                              "`# kick sweep shard K of N, cells C, settings F`)", shown);
        return -1;
    }
    if (kk != k || nn != n) {
        snprintf(err, errlen, "%s says it is shard %lld of %lld", shown, kk, nn);
        return -1;
    }
    if ((size_t)cells != r->n_cells || fpr != (unsigned long long)r->fingerprint) {
        snprintf(err, errlen,
                 "%s was computed from other settings or another grid (%lld cells, settings "
                 "%016llx; the lesson now gives %zu cells, settings %016llx): compute that "
                 "shard again",
                 shown, cells, fpr, r->n_cells, (unsigned long long)r->fingerprint);
        return -1;
    }
    FILE *m = fmemopen(want, sizeof want, "w");
    if (!m) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    shard_header(m, r);
    fputc('\0', m);
    fclose(m);
    if (!fgets(line, sizeof line, f) || strcmp(line, want) != 0) {
        snprintf(err, errlen, "%s: its column header is not the one this sweep writes", shown);
        return -1;
    }
    size_t rows = 0;
    while (fgets(line, sizeof line, f)) {
        size_t len = strlen(line);
        if (len == 0 || line[len - 1] != '\n') {
            snprintf(err, errlen, "%s: row %zu is cut short", shown, rows + 1);
            return -1;
        }
        line[--len] = '\0';
        char *fl[MAX_FIELDS];
        const int nf = split_fields(line, fl, MAX_FIELDS);
        int want_fields = 2 + r->n_axes;
        for (int m = 0; m < KICK_MEASURE_COUNT; m++)
            want_fields += kick_measure_info((enum kick_measure)m)->columns;
        const int fixpoint = r->start == KICK_SWEEP_START_FIXPOINT;
        want_fields += fixpoint ? 2 : 0; /* gait_search, gait_starts */
        long long cell = -1;
        if (nf == want_fields)
            kick_int_parse(fl[0], 0, (long long)r->n_cells - 1, &cell);
        const size_t i = (size_t)cell;
        if (cell < 0 || kick_sweep_shard_of(r, i, n) != k - 1) {
            snprintf(err, errlen, "%s: row %zu is not a row of this shard", shown, rows + 1);
            return -1;
        }
        if (seen[i]) {
            snprintf(err, errlen, "%s: cell %zu appears twice", shown, i);
            return -1;
        }
        const int idx[2] = {(int)(i % (size_t)r->axis[0].count),
                            (int)(i / (size_t)r->axis[0].count)};
        for (int a = 0; a < r->n_axes; a++)
            if (strcmp(fl[2 + a], r->axis[a].text[idx[a]]) != 0) {
                snprintf(err, errlen, "%s: cell %zu has %s = %s, the grid says %s", shown, i,
                         r->axis[a].key, fl[2 + a], r->axis[a].text[idx[a]]);
                return -1;
            }
        struct kick_sweep_cell c;
        memset(&c, 0, sizeof c);
        char **v = fl + 2 + r->n_axes;
        const char *bad =
            kick_int_parse_int(fl[1], 0, KICK_SWEEP_ALPHA, &c.n_alpha) == KICK_INT_OK ? NULL
                                                                               : "n_alpha";
        for (int m = 0; m < KICK_MEASURE_COUNT; m++) {
            const struct kick_measure_info *mi = kick_measure_info((enum kick_measure)m);
            if (mi->read(v, &c) != 0 && !bad)
                bad = mi->name;
            v += mi->columns;
        }
        if (fixpoint && !bad) {
            const int g = kick_cell_gait_from_name(v[0]);
            c.gait = g >= 0 ? (enum kick_cell_gait)g : KICK_CELL_GAIT_NOT_SEARCHED;
            if (g < 0)
                bad = "gait_search";
            else if (kick_int_parse_int(v[1], 0, 1000, &c.gait_starts) != KICK_INT_OK)
                bad = "gait_starts";
        }
        if (bad) {
            snprintf(err, errlen, "%s: cell %zu has a %s that is not one kick writes: compute "
                                  "that shard again", shown, i, bad);
            return -1;
        }
        r->cells[i] = c;
        seen[i] = 1;
        rows++;
    }
    if (ferror(f)) {
        snprintf(err, errlen, "%s: read error", shown);
        return -1;
    }
    return 0;
}
