/* page.c - the lesson page; see page.h (the index is page_index.c).
 *
 * The page is HTML written here (the parts that depend on the lesson and on
 * what is in OUT) around three embedded assets: the style, the player's
 * controls and the player's script (assets/page/). The script reads one
 * JSON data block written here; the rest of the page is plain HTML that
 * reads well without it (the player then shows the poster).
 */
#include "io/page.h"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "io/html.h"
#include "io/markdown.h"
#include "io/outdir.h"
#include "io/page_assets.h"
#include "io/page_file.h"
#include "io/page_read.h"
#include "io/paths.h"
#include "io/results.h"
#include "lesson/integer.h"

/* ---- the lesson page ---------------------------------------------------- */

/* How P labels a number of SI unit SI ("s", "m", "m/s", "J", "rad/s"):
 * the unit's name, and how much SI one of it is, so that the number shown
 * is the SI number divided by it (kick_params_unit_size). */
struct shown_unit {
    const char *label;
    double size;
};

static struct shown_unit unit_of(const char *si, const struct kick_params *p)
{
    static const enum kick_dimension dims[] = {KICK_DIM_TIME, KICK_DIM_LENGTH, KICK_DIM_SPEED,
                                               KICK_DIM_RATE, KICK_DIM_ENERGY};
    for (size_t i = 0; p && kick_params_scaled_units(p) && i < sizeof dims / sizeof dims[0]; i++)
        if (!strcmp(si, kick_params_unit_name(NULL, dims[i])))
            return (struct shown_unit){kick_params_unit_name(p, dims[i]),
                                       kick_params_unit_size(p, dims[i])};
    return (struct shown_unit){si, 1};
}

static void json_number(FILE *f, double x)
{
    fprintf(f, "%.9g", isfinite(x) ? x : 0.0);
}

/* The frame clock of P: frames per second of playback and the slowdown. */
static void json_clock(FILE *f, const struct kick_params *p)
{
    fputs(",\"fps\":", f);
    json_number(f, p->render.fps > 0 ? p->render.fps : 30.0);
    fputs(",\"slowdown\":", f);
    json_number(f, p->render.slowdown > 0 ? p->render.slowdown : 1.0);
    const struct shown_unit t = unit_of("s", p);
    fputs(",\"t_unit\":", f);
    kick_json_string(f, t.label);
    if (t.size != 1) { /* seconds per unit shown: only where it is not 1 */
        fputs(",\"t_size\":", f);
        json_number(f, t.size);
    }
}

static void json_marks(FILE *f, const struct page_run *r, int *first)
{
    for (size_t k = 0; k < r->n_strikes; k++) {
        fputs(*first ? "" : ",", f);
        *first = 0;
        fputs("{\"kind\":\"strike\",\"run\":", f);
        kick_json_string(f, r->name);
        fprintf(f, ",\"step\":%d,\"t\":", r->strikes[k].step);
        json_number(f, r->strikes[k].t);
        fputc('}', f);
    }
    if (r->fell) {
        fputs(*first ? "" : ",", f);
        *first = 0;
        const char *reason = kick_page_kv_get(r->kv, r->n_kv, "reason");
        fputs("{\"kind\":\"fall\",\"run\":", f);
        kick_json_string(f, r->name);
        fputs(",\"t\":", f);
        json_number(f, r->t_end);
        char said[512];
        kick_params_say(r->p, reason ? reason : "", r->t_end, said, sizeof said);
        fputs(",\"text\":", f);
        kick_json_string(f, said);
        fputc('}', f);
    }
}

/* The videos of a slide in DIR ("" for the lesson's, "run/" for a run's). */
static void json_videos(FILE *f, const char *dir, int mp4, int webm)
{
    fputs(",\"videos\":[", f);
    if (mp4) {
        fputs("{\"src\":", f);
        fprintf(f, "\"%s%s\",\"type\":\"video/mp4\"}", dir, KICK_FILE_SLIDE_MP4);
    }
    if (webm) {
        fputs(mp4 ? ",{\"src\":" : "{\"src\":", f);
        fprintf(f, "\"%s%s\",\"type\":\"video/webm\"}", dir, KICK_FILE_SLIDE_WEBM);
    }
    fputc(']', f);
}

/* The poster that stands for the lesson (the page's still, the index's
 * card): the first run with a poster that kept walking, else the first run
 * with a poster, else NULL. A lesson that sets a run that falls beside one
 * that walks (lesson 4: the paper's proposal, then the push-off) is about
 * the one that walks. */
static const struct page_run *poster_run(const struct page_lesson *pl)
{
    const struct page_run *first = NULL;
    for (size_t i = 0; i < pl->n_runs; i++) {
        const struct page_run *r = &pl->runs[i];
        if (!r->has[RF_POSTER])
            continue;
        const char *outcome = kick_page_kv_get(r->kv, r->n_kv, "outcome");
        if (outcome && !strcmp(outcome, "walking"))
            return r;
        if (!first)
            first = r;
    }
    return first;
}

/* 1 when run R is on the lesson's side-by-side: it is in OUT and draws
 * pictures (kick_params_draws), as the lesson asks even when this
 * command read it without pictures (kick fixpoint, kick sweep). */
static int on_slide(const struct page_run *r)
{
    return r->present && kick_params_draws(&r->shown);
}

static void write_run_names(FILE *f, const struct page_lesson *pl, int json)
{
    size_t n = 0, k = 0;
    for (size_t i = 0; i < pl->n_runs; i++)
        n += on_slide(&pl->runs[i]);
    for (size_t i = 0; i < pl->n_runs; i++) {
        if (!on_slide(&pl->runs[i]))
            continue;
        k++;
        fputs(k == 1 ? "" : k == n ? " and " : ", ", f);
        if (json)
            fputs(pl->runs[i].name, f); /* a safe name: nothing to escape */
        else
            kick_html_text(f, pl->runs[i].name);
    }
}

/* The data block the player reads: its sources, best first. Run names are
 * safe folder names and so need no escaping in JSON, but go through
 * kick_json_string all the same where they are values. */
static int write_data(FILE *f, const struct page_lesson *pl)
{
    int n_sources = 0;
    const struct page_run *pr = poster_run(pl);
    fputs("<script type=\"application/json\" id=\"kick-data\">{\"sources\":[", f);
    const int lesson_video = pl->has_video[0] || pl->has_video[1];
    if (pl->slide_frames > 0 || lesson_video) {
        const struct kick_params *clock = pl->n_runs ? pl->runs[0].p : NULL;
        double t_end = 0.0;
        size_t shown = 0;
        for (size_t i = 0; i < pl->n_runs; i++)
            if (on_slide(&pl->runs[i])) {
                shown++;
                if (pl->runs[i].t_end > t_end)
                    t_end = pl->runs[i].t_end;
            }
        fputs("{\"label\":\"All runs side by side\",\"dir\":\"" KICK_DIR_SLIDE "/\",\"alt\":\"", f);
        fputs(shown == 1 ? "The run " : "The runs ", f);
        write_run_names(f, pl, 1);
        fputs(shown == 1 ? ": the walker, its phase portrait and its leg angles over time\""
                         : " side by side on one time base: each walker, its phase portrait and "
                           "its leg angles over time\"",
              f);
        fprintf(f, ",\"frames\":%ld", pl->slide_frames);
        if (clock)
            json_clock(f, clock);
        fputs(",\"t_end\":", f);
        json_number(f, t_end);
        if (pr)
            fprintf(f, ",\"poster\":\"%s/" KICK_FILE_POSTER "\"", pr->name);
        json_videos(f, "", pl->has_video[0], pl->has_video[1]);
        fputs(",\"marks\":[", f);
        int first = 1;
        for (size_t i = 0; i < pl->n_runs; i++)
            if (on_slide(&pl->runs[i]))
                json_marks(f, &pl->runs[i], &first);
        fputs("]}", f);
        n_sources++;
    }
    for (size_t i = 0; i < pl->n_runs; i++) {
        const struct page_run *r = &pl->runs[i];
        for (int v = 0; v < VIEW_COUNT && r->present; v++) {
            const int video = v == VIEW_SLIDE && (r->has[RF_MP4] || r->has[RF_WEBM]);
            if (r->frames[v] == 0 && !video)
                continue;
            fputs(n_sources ? ",{" : "{", f);
            fprintf(f, "\"label\":\"Run %s: %s\",\"dir\":\"%s/%s/\"", r->name, kick_page_view_label[v],
                    r->name, kick_page_view_dir[v]);
            fprintf(f, ",\"alt\":\"Run %s, %s: ", r->name, kick_page_view_label[v]);
            fputs(v == VIEW_SLIDE ? "the walker, its phase portrait and its leg angles over "
                                    "time\""
                  : v == VIEW_WALKER ? "the walker stepping along the floor\""
                  : v == VIEW_PHASE  ? "leg angle against angular rate for both legs\""
                                     : "both leg angles over time\"",
                  f);
            fprintf(f, ",\"frames\":%ld", r->frames[v]);
            json_clock(f, r->p);
            fputs(",\"t_end\":", f);
            json_number(f, r->t_end);
            if (r->has[RF_POSTER])
                fprintf(f, ",\"poster\":\"%s/" KICK_FILE_POSTER "\"", r->name);
            if (video) {
                char dir[KICK_NAME_MAX + 2];
                snprintf(dir, sizeof dir, "%s/", r->name);
                json_videos(f, dir, r->has[RF_MP4], r->has[RF_WEBM]);
            } else {
                fputs(",\"videos\":[]", f);
            }
            fputs(",\"marks\":[", f);
            int first = 1;
            json_marks(f, r, &first);
            fputs("]}", f);
            n_sources++;
        }
    }
    fputs("]}</script>\n", f);
    return n_sources;
}

/* A table's cell: VALUE (a file's text) in UNIT, a number to four
 * significant digits with the file's own text in the cell's title, divided
 * by UNIT's size where that is not 1 (scaled units: the title then gives
 * the quotient to nine); other text as it is. */
static void write_value(FILE *f, const char *value, struct shown_unit unit)
{
    char *end;
    double x = strtod(value, &end);
    const int number = end != value && *end == '\0' && isfinite(x);
    const int whole = number && strspn(value, "-0123456789") == strlen(value);
    if (number && unit.size != 1) {
        x /= unit.size;
        fprintf(f, "<td title=\"%.9g\">%.4g", x, x);
    } else if (number && !whole) {
        fputs("<td title=\"", f);
        kick_html_text(f, value);
        fprintf(f, "\">%.4g", x);
    } else {
        fputs("<td>", f);
        kick_html_text(f, value);
    }
    if (unit.label[0] && number)
        fprintf(f, " %s", unit.label);
    fputs("</td>", f);
}

/* A row label with the file's own key beside it (the lessons' questions
 * name the keys). */
static void write_label(FILE *f, const char *label, const char *key)
{
    fputs("<th scope=\"row\">", f);
    kick_html_text(f, label);
    fputs(" <code>", f);
    kick_html_text(f, key);
    fputs("</code></th>", f);
}

/* One row of a labelled table. */
struct row {
    const char *key;   /* the key in summary.txt or the column of fixpoint.csv */
    const char *label; /* what it means, for a student */
    const char *unit;  /* after numbers, "" for none */
};

static const struct row summary_rows[] = {
    {.key = "steps", .label = "Heel strikes", .unit = ""},
    {.key = "outcome", .label = "Outcome", .unit = ""},
    {.key = "reason", .label = "Why it ended", .unit = ""},
    {.key = "t_end", .label = "Time simulated", .unit = "s"},
    {.key = "distance", .label = "Distance walked", .unit = "m"},
    {.key = "speed", .label = "Mean speed", .unit = "m/s"},
    {.key = "energy_start", .label = "Energy at the start", .unit = "J"},
    {.key = "energy_end", .label = "Energy at the end", .unit = "J"},
    {.key = "impact_loss", .label = "Lost in heel strikes", .unit = "J"},
    {.key = "actuator_work", .label = "Work of the actuators", .unit = "J"},
    {.key = "equations", .label = "Equations of motion", .unit = ""},
};

static const struct row fixpoint_rows[] = {
    {.key = "alpha", .label = "Leg angle at the strike", .unit = "rad"},
    {.key = "dphi1", .label = "Stance rate after it", .unit = "rad/s"},
    {.key = "dphi2", .label = "Swing rate after it", .unit = "rad/s"},
    {.key = "period", .label = "Step period", .unit = "s"},
    {.key = "step_length", .label = "Step length", .unit = "m"},
    {.key = "speed", .label = "Speed", .unit = "m/s"},
    {.key = "lambda_max", .label = "Largest |eigenvalue| of the stride map", .unit = ""},
    {.key = "stable", .label = "Stable (1) or not (0)", .unit = ""},
};

static void write_table(FILE *f, const char *caption, const struct row *rows, size_t n_rows,
                        const struct kv *kv, size_t n_kv, const char *cls,
                        const struct kick_params *p)
{
    fprintf(f, "<table class=\"%s\"><caption class=\"muted\">", cls);
    kick_html_text(f, caption);
    fputs("</caption>\n", f);
    for (size_t i = 0; i < n_rows; i++) {
        const char *v = kick_page_kv_get(kv, n_kv, rows[i].key);
        if (!v)
            continue;
        fprintf(f, "<tr data-key=\"%s\">", rows[i].key);
        write_label(f, rows[i].label, rows[i].key);
        if (!strcmp(rows[i].key, "outcome")) {
            fprintf(f, "<td class=\"outcome-%s\">", !strcmp(v, "fell") ? "fell" : "walking");
            kick_html_text(f, v);
            fputs("</td>", f);
        } else if (!strcmp(rows[i].key, "reason")) { /* a sentence with its own units */
            char said[512];
            const char *t_end = kick_page_kv_get(kv, n_kv, "t_end");
            kick_params_say(p, v, t_end ? strtod(t_end, NULL) : NAN, said, sizeof said);
            write_value(f, said, unit_of("", p));
        } else {
            write_value(f, v, unit_of(rows[i].unit, p));
        }
        fputs("</tr>\n", f);
    }
    fputs("</table>\n", f);
}

static void write_link(FILE *f, const char *dir, const char *file, const char *what)
{
    fprintf(f, "<li><a href=\"%s/%s\">%s</a> ", dir, file, file);
    kick_html_text(f, what);
    fputs("</li>\n", f);
}

/* A still of run RUN on its card, linked to itself: alt "WHAT RUN: DESCRIPTION"
 * (WHAT and DESCRIPTION are this file's constants, with nothing to escape in
 * an attribute; RUN is a safe folder name). */
static void write_picture(FILE *f, const char *run, const char *file, const char *what,
                          const char *description)
{
    fprintf(f, "<a href=\"%s/%s\"><img src=\"%s/%s\" loading=\"lazy\" alt=\"%s %s: ", run, file,
            run, file, what, run);
    fputs(description, f);
    fputs("\"></a>\n", f);
}

static void write_run(FILE *f, const struct page_run *r)
{
    fprintf(f, "<article class=\"card run\" id=\"run-%s\">\n<h3>Run %s", r->name, r->name);
    const char *outcome = kick_page_kv_get(r->kv, r->n_kv, "outcome");
    if (outcome) {
        fprintf(f, ": <span class=\"outcome-%s\">", r->fell ? "fell" : "walking");
        kick_html_text(f, outcome);
        fputs("</span>", f);
    }
    fputs("</h3>\n", f);
    if (r->has[RF_POSTER]) {
        fprintf(f, "<a href=\"%s/" KICK_FILE_POSTER "\"><img src=\"%s/" KICK_FILE_POSTER
                   "\" loading=\"lazy\" alt=\"Poster of run %s: the walker's path, phase "
                   "portrait and leg angles over the whole run",
                r->name, r->name, r->name);
        if (outcome) {
            fputs(" (", f);
            kick_html_text(f, outcome);
            fputc(')', f);
        }
        fputs("\"></a>\n", f);
    }
    if (r->has[RF_ENERGY])
        write_picture(f, r->name, KICK_FILE_ENERGY, "Energy of run",
                      "kinetic, potential and total energy over time, what each step lost at "
                      "its heel strike, and each mass's kinetic energy at the first strike");
    if (r->fix_stale)
        fprintf(f, "<p class=\"muted\">This folder's <code>" KICK_FILE_FIXPOINT "</code> is "
                   "of a gait <code>kick fixpoint</code> found at other settings than this "
                   "run's, so it is not shown as this run's gait: <code>kick fixpoint --run "
                   "%s</code> finds this one's.</p>\n",
                r->name);
    if (r->has[RF_FIXPOINT_PNG] && !r->fix_stale)
        write_picture(f, r->name, KICK_FILE_FIXPOINT_PNG, "The periodic gait of run",
                      "the eigenvalues of its step-to-step map against the unit circle (kick "
                      "fixpoint), the return map from a nudged start, and the gait's step in "
                      "the phase plane");
    if (r->n_kv)
        write_table(f, KICK_FILE_SUMMARY, summary_rows, sizeof summary_rows / sizeof summary_rows[0],
                    r->kv, r->n_kv, "summary", r->p);
    if (r->n_fix && !r->fix_stale)
        write_table(f, "The periodic gait (" KICK_FILE_FIXPOINT ")", fixpoint_rows,
                    sizeof fixpoint_rows / sizeof fixpoint_rows[0], r->fix, r->n_fix,
                    "fixpoint", r->p);
    fputs("<ul class=\"files\">\n", f);
    static const char *const what[RF_COUNT] = {
        [RF_STEPS] = "one row per heel strike",
        [RF_TRAJECTORY] = "the samples on the frame clock",
        [RF_SUMMARY] = "every number of the run",
        [RF_FIXPOINT] = "the periodic gait and its stability",
        [RF_POSTER] = "one picture of the whole run",
        [RF_ENERGY] = "the energies over the run and the ledger of each heel strike",
        [RF_FIXPOINT_PNG] = "the periodic gait's eigenvalues, return map and phase plane",
        [RF_MP4] = "the slide as video (H.264)",
        [RF_WEBM] = "the slide as video (VP9)",
        [RF_GIF] = "the slide as animated GIF",
    };
    for (int i = 0; i < RF_COUNT; i++)
        if (r->has[i])
            write_link(f, r->name, kick_page_run_file_name[i], what[i]);
    char first[32];
    kick_page_first_frame(first, sizeof first);
    for (int v = 0; v < VIEW_COUNT; v++)
        if (r->frames[v])
            fprintf(f, "<li><a href=\"%s/%s/%s\">%s/</a> %ld frame%s</li>\n", r->name,
                    kick_page_view_dir[v], first, kick_page_view_dir[v], r->frames[v], r->frames[v] == 1 ? "" : "s");
    fputs("</ul>\n", f);
    if (r->n_kv) {
        fputs("<details><summary>All of " KICK_FILE_SUMMARY "</summary>\n<table class=\"all\">\n",
              f);
        for (size_t i = 0; i < r->n_kv; i++) {
            fputs("<tr><th scope=\"row\"><code>", f);
            kick_html_text(f, r->kv[i].key);
            fputs("</code></th><td>", f);
            kick_html_text(f, r->kv[i].value);
            fputs("</td></tr>\n", f);
        }
        fputs("</table>\n</details>\n", f);
    }
    fputs("</article>\n", f);
}

static void write_sweeps(FILE *f, const struct page_lesson *pl)
{
    int any = 0;
    for (size_t i = 0; i < pl->L->n_sweeps; i++)
        any |= pl->sweep_png[i] | pl->sweep_csv[i];
    if (!any)
        return;
    fputs("<section class=\"sweeps\">\n<h2>Sweeps</h2>\n<div class=\"cards\">\n", f);
    for (size_t i = 0; i < pl->L->n_sweeps; i++) {
        if (!pl->sweep_png[i] && !pl->sweep_csv[i])
            continue;
        const struct kick_sweep *s = &pl->L->sweeps[i];
        char dir[KICK_NAME_MAX + 8];
        kick_page_sweep_dir(s, dir, sizeof dir);
        fprintf(f, "<figure class=\"card sweep\" id=\"%s\">\n", dir);
        if (pl->sweep_png[i]) {
            fprintf(f, "<a href=\"%s/" KICK_FILE_SWEEP_PNG "\"><img src=\"%s/" KICK_FILE_SWEEP_PNG
                       "\" loading=\"lazy\" alt=\"The sweep%s%s: ", dir, dir, s->name[0] ? " " : "", s->name);
            kick_html_text(f, s->n_measures ? s->measures[0] : "the outcome");
            fputs(" over ", f);
            kick_html_text(f, s->axis[0].key);
            if (s->n_axes > 1) {
                fputs(" and ", f);
                kick_html_text(f, s->axis[1].key);
            }
            fputs("\"></a>\n", f);
        }
        fprintf(f, "<figcaption><strong>%s</strong>: ", dir);
        kick_html_text(f, s->axis[0].key);
        if (s->n_axes > 1) {
            fputs(" × ", f);
            kick_html_text(f, s->axis[1].key);
        }
        if (pl->sweep_csv[i])
            fprintf(f, " · <a href=\"%s/" KICK_FILE_SWEEP_CSV "\">" KICK_FILE_SWEEP_CSV "</a>",
                    dir);
        fputs("</figcaption>\n</figure>\n", f);
    }
    fputs("</div>\n</section>\n", f);
}

/* The lesson's goal as one line, for the index's meta data. */
static void write_flat(FILE *f, const char *s)
{
    for (const char *p = s; *p; p++) {
        if (*p == '\n') {
            fputc(' ', f);
            while (p[1] == ' ')
                p++;
        } else {
            char c[2] = {*p, '\0'};
            kick_html_text(f, c);
        }
    }
}

static const char *base_name(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

/* S as one word of a shell command: as it is when it holds only
 * characters no shell treats specially, else in single quotes. */
static void shell_word(FILE *f, const char *s)
{
    if (s[0] && strspn(s, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789"
                          "_.,:=+-/@%") == strlen(s)) {
        kick_html_text(f, s);
        return;
    }
    fputs("&#39;", f);
    for (const char *p = s; *p; p++) {
        if (*p == '\'')
            fputs("&#39;\\&#39;&#39;", f); /* ' ends the quotes, \' is one, ' opens again */
        else
            kick_html_text_n(f, p, 1);
    }
    fputs("&#39;", f);
}

/* The lesson's suggested edits, each as it is made in the file and as the
 * command that makes it without editing the file. */
static void write_tries(FILE *f, const struct kick_lesson *L)
{
    if (!L->n_tries)
        return;
    fputs("<section class=\"tries\" id=\"tries\">\n<h2>Try this</h2>\n<p>Make one of these "
          "edits in the lesson file and run it again, or run it without editing the file:</p>\n"
          "<ul>\n", f);
    for (size_t k = 0; k < L->n_tries; k++) {
        const struct kick_try *t = &L->tries[k];
        fputs("<li><code class=\"edit\">", f);
        kick_html_text(f, t->text);
        fputs("</code><br><code class=\"command\">build/kick run ", f);
        shell_word(f, L->path);
        for (size_t i = 0; i < t->n_edits; i++) {
            fputs(" --set ", f);
            shell_word(f, t->edit[i]);
        }
        fputs("</code></li>\n", f);
    }
    fputs("</ul>\n</section>\n", f);
}

/* The live panel (assets/page/live.js, docs/live.md): the lesson's text in
 * an editor, kick's parser and simulator run in the page by kick-live.js,
 * which kick writes beside the lesson pages (io/page_live.c). Without
 * JavaScript, or without kick-live.js, the panel stays hidden and says why;
 * the pictures kick made are on the page either way. */
static void write_live(FILE *f, const struct page_lesson *pl)
{
    const struct kick_lesson *L = pl->L;
    const struct page_run *pr = poster_run(pl);
    fputs("<section class=\"live\" id=\"live\" data-state=\"off\" aria-label=\"Live\">\n"
          "<h2>Edit it and run it here</h2>\n"
          "<p class=\"live-off\">The live panel is off: it needs JavaScript, which this "
          "browser does not run for this page. The pictures and numbers on the page are those "
          "kick made.</p>\n"
          "<div class=\"live-panel\" hidden>\n"
          "<p>Edit the lesson below: kick checks it as you type and runs the chosen run again "
          "on every edit it can read, here in the browser (nothing is sent anywhere).</p>\n"
          "<div class=\"live-bar\"><label>Run <select class=\"live-run\">", f);
    for (size_t i = 0; i < L->n_runs; i++) {
        const char *name = L->runs[i].name;
        fputs("<option value=\"", f);
        kick_html_text(f, name);
        fputs(pr && !strcmp(pr->name, name) ? "\" selected>" : "\">", f);
        kick_html_text(f, name);
        fputs("</option>", f);
    }
    fputs("</select></label>\n<button type=\"button\" class=\"live-reset\">Reset to the lesson"
          "</button>\n<button type=\"button\" class=\"live-download\">Download the lesson</button>\n"
          "<span class=\"live-status\" aria-live=\"polite\"></span></div>\n", f);
    if (L->n_tries) {
        fputs("<div class=\"live-tries\" role=\"group\" aria-label=\"Suggested edits\">", f);
        for (size_t k = 0; k < L->n_tries; k++) {
            const struct kick_try *t = &L->tries[k];
            fputs("<button type=\"button\" class=\"live-try\" data-edits=\"", f);
            for (size_t i = 0; i < t->n_edits; i++) {
                if (i)
                    fputs("&#10;", f);
                kick_html_text(f, t->edit[i]);
            }
            fputs("\">", f);
            kick_html_text(f, t->text);
            fputs("</button>", f);
        }
        fputs("</div>\n", f);
    }
    /* the parser drops one line end right after <textarea>: this one */
    fputs("<div class=\"live-editor\"><pre class=\"live-marks\" aria-hidden=\"true\"></pre>"
          "<textarea class=\"live-text\" spellcheck=\"false\" wrap=\"off\" autocomplete=\"off\" "
          "autocapitalize=\"off\" aria-label=\"The lesson file\" data-name=\"", f);
    kick_html_text(f, base_name(L->path));
    fputs("\">\n", f);
    kick_html_text_n(f, L->text, L->text_len);
    fputs("</textarea></div>\n<ul class=\"live-errors\" hidden></ul>\n"
          "<div class=\"live-results\">\n<div><h3>Summary</h3><div class=\"live-summary\"></div>"
          "<details><summary>Every line of summary.txt</summary><div class=\"live-all\"></div>"
          "</details></div>\n<div><h3>Steps</h3><div class=\"live-steps\"></div></div>\n</div>\n"
          "<p class=\"live-downloads\"><button type=\"button\" class=\"live-summary-csv\">Download "
          "summary.txt</button> <button type=\"button\" class=\"live-steps-csv\">Download "
          "steps.csv</button></p>\n</div>\n</section>\n", f);
}

static void write_lesson_page(FILE *f, const struct page_lesson *pl)
{
    const struct kick_lesson *L = pl->L;
    const char *title = L->title && L->title[0] ? L->title : L->stem;
    const struct page_run *pr = poster_run(pl);

    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
          "<meta name=\"generator\" content=\"kick\">\n<meta name=\"kick-title\" content=\"", f);
    kick_html_text(f, title);
    fputs("\">\n", f);
    if (L->goal) {
        fputs("<meta name=\"kick-goal\" content=\"", f);
        write_flat(f, L->goal);
        fputs("\">\n", f);
    }
    if (pr)
        fprintf(f, "<meta name=\"kick-poster\" content=\"%s/" KICK_FILE_POSTER "\">\n", pr->name);
    fputs("<title>", f);
    kick_html_text(f, title);
    fprintf(f, "</title>\n<style>\n%s</style>\n</head>\n<body>\n", kick_page_css);
    fputs("<header class=\"band\">\n<nav><a href=\"../" KICK_FILE_INDEX "\">All lessons</a></nav>\n<h1>", f);
    kick_html_text(f, title);
    fputs("</h1>\n</header>\n<main>\n", f);
    if (L->goal) {
        fputs("<section class=\"goal lead\" aria-label=\"Goal\">\n", f);
        kick_html_prose(f, L->goal);
        fputs("</section>\n", f);
    }

    /* the player: the poster until the script takes over */
    fputs("<section class=\"player\" id=\"player\" aria-label=\"Player\">\n<figure class=\"screen\">", f);
    if (pr)
        fprintf(f, "<img class=\"still\" src=\"%s/" KICK_FILE_POSTER "\" alt=\"Poster of run %s: the "
                   "walker's path, phase portrait and leg angles over the whole run\">",
                pr->name, pr->name);
    else
        fputs("<p class=\"muted\">No pictures yet.</p>", f);
    fprintf(f, "</figure>\n%s</section>\n", kick_page_player_html);

    if (L->questions || L->notes) {
        fputs("<div class=\"columns\">\n", f);
        if (L->questions) {
            fputs("<section class=\"ask\">\n<h2>Questions</h2>\n", f);
            kick_html_prose(f, L->questions);
            fputs("</section>\n", f);
        }
        if (L->notes) {
            fputs("<section class=\"notes\">\n<h2>Notes</h2>\n", f);
            kick_html_prose(f, L->notes);
            fputs("</section>\n", f);
        }
        fputs("</div>\n", f);
    }

    write_tries(f, L);
    write_live(f, pl);
    if (pl->answers) {
        fputs("<section class=\"answers\" id=\"answers\">\n<h2>Answers</h2>\n"
              "<details>\n<summary><span class=\"when-closed\">Show answers</span>"
              "<span class=\"when-open\">Hide answers</span></summary>\n"
              "<div class=\"answer-key\">\n", f);
        kick_html_markdown(f, pl->answers);
        fputs("</div>\n</details>\n</section>\n", f);
    }

    fputs("<section class=\"runs\">\n<h2>Runs</h2>\n<div class=\"cards\">\n", f);
    int any = 0;
    for (size_t i = 0; i < pl->n_runs; i++)
        if (pl->runs[i].present) {
            write_run(f, &pl->runs[i]);
            any = 1;
        }
    if (!any)
        fputs("<p class=\"muted\">No run has been made yet.</p>\n", f);
    fputs("</div>\n</section>\n", f);
    write_sweeps(f, pl);

    const int lesson_files = pl->slide_frames || pl->has_video[0] || pl->has_video[1]
                           || pl->has_video[2];
    if (lesson_files) {
        fputs("<section class=\"downloads\">\n<h2>The runs side by side</h2>\n<ul class=\"files\">\n", f);
        static const char *const what[3] = {"video (H.264): plays in slides and every browser",
                                            "video (VP9)", "animated GIF"};
        for (int v = 0; v < 3; v++)
            if (pl->has_video[v])
                write_link(f, ".", kick_page_run_file_name[RF_MP4 + v], what[v]);
        char first[32];
        kick_page_first_frame(first, sizeof first);
        if (pl->slide_frames)
            fprintf(f, "<li><a href=\"%s/%s\">%s/</a> %ld frame%s</li>\n", KICK_DIR_SLIDE,
                    first, KICK_DIR_SLIDE, pl->slide_frames, pl->slide_frames == 1 ? "" : "s");
        fputs("</ul>\n</section>\n", f);
    }
    fputs("</main>\n<footer>Made by kick from <code>", f);
    kick_html_text(f, base_name(L->path));
    fputs("</code>. Run it again to bring this page up to date.</footer>\n", f);
    write_data(f, pl);
    fprintf(f, "<script>\n%s</script>\n<script src=\"../" KICK_PAGE_LIVE_NAME "\"></script>\n"
               "<script>\n%s</script>\n</body>\n</html>\n", kick_page_js, kick_page_live_js);
}

/* The lesson page, from what OUT holds, or (with C) will hold once C is
 * applied; with C its page goes into C. */
static int write_lesson(struct kick_commit *c, const char *out_root, const struct kick_lesson *L,
                        const struct kick_run *const *runs, const struct kick_params *params,
                        size_t n, char *err, size_t errlen)
{
    int fd = kick_page_lesson_dir(out_root, L->stem, err, errlen);
    if (fd < 0)
        return -1;
    struct page_lesson *pl = malloc(sizeof *pl); /* ~80 KB: not on the stack */
    if (!pl) {
        snprintf(err, errlen, "%s/%s: out of memory", out_root, L->stem);
        close(fd);
        return -1;
    }
    kick_page_read_lesson(fd, c, L, runs, params, n, pl);
    char shown[KICK_PATH_MAX];
    snprintf(shown, sizeof shown, "%s/%s/%s", out_root, L->stem, KICK_PAGE_NAME);
    struct kick_page_file pf;
    int rc = kick_page_file_begin(fd, shown, &pf, err, errlen);
    if (rc == 0) {
        write_lesson_page(pf.f, pl);
        rc = kick_page_file_stage(&pf, c, L->stem, err, errlen);
    }
    kick_page_free_lesson(pl);
    free(pl);
    return rc;
}

int kick_page_write_lesson(const char *out_root, const struct kick_lesson *L,
                           const struct kick_run *const *runs,
                           const struct kick_params *params, size_t n, char *err,
                           size_t errlen)
{
    return write_lesson(NULL, out_root, L, runs, params, n, err, errlen);
}

int kick_page_update_in(struct kick_commit *c, const char *out_root,
                        const struct kick_lesson *L, const struct kick_run *const *runs,
                        const struct kick_params *params, size_t n, char *err, size_t errlen)
{
    int pictures = 0;
    for (size_t i = 0; i < n; i++)
        pictures |= params[i].render.pictures != 0;
    if (!pictures)
        return kick_page_refresh_in(c, out_root, L, err, errlen); /* only a page already there */
    if (write_lesson(c, out_root, L, runs, params, n, err, errlen))
        return -1;
    return kick_page_write_index_in(c, out_root, err, errlen);
}

int kick_page_update(const char *out_root, const struct kick_lesson *L,
                     const struct kick_run *const *runs, const struct kick_params *params,
                     size_t n, char *err, size_t errlen)
{
    return kick_page_update_in(NULL, out_root, L, runs, params, n, err, errlen);
}

int kick_page_refresh_in(struct kick_commit *c, const char *out_root, const struct kick_lesson *L,
                         char *err, size_t errlen)
{
    char ignored[8];
    int fd = kick_page_lesson_dir(out_root, L->stem, ignored, sizeof ignored);
    if (fd < 0)
        return 0; /* no lesson folder: no page to bring up to date */
    const int has_page = kick_page_file_at(fd, kick_page_view(c, L->stem, KICK_PAGE_NAME));
    close(fd);
    if (!has_page)
        return 0;
    if (write_lesson(c, out_root, L, NULL, NULL, 0, err, errlen))
        return -1;
    return kick_page_write_index_in(c, out_root, err, errlen);
}

int kick_page_refresh(const char *out_root, const struct kick_lesson *L, char *err,
                      size_t errlen)
{
    return kick_page_refresh_in(NULL, out_root, L, err, errlen);
}
