/* picture_energy.c - the energy picture, one still of one run: its
 * energies against time (kinetic, potential, total, and the start plus the
 * drives' work) with each strike's loss and push as a jump of the total, the
 * ledger per step, and the first strike's kinetic energy per mass before
 * and after the impulse and the pin. */
#include "render/picture.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/paths.h"

/* The title bar, the summary line, energies against time over the ledger
 * per step (left) and the first strike's energy per mass (right). */
static void layout_energy(const struct kick_scene *sc, size_t run, struct kick_layout *L)
{
    (void)run;
    kick_picture_still_layout(sc, L, 0.5, &L->energy, &L->ledger, &L->masses);
}

/* What the energy picture plots of a sample, in J. */
enum energy_series { E_KINETIC, E_POTENTIAL, E_TOTAL, E_INPUT };

/* The sample's energy is the walker's, kinetic + gravitational + the hip
 * spring's stored energy (sim/trajectory.h), so the potential curve holds
 * gravity and the spring, and a stiff spring's swing of energy back and
 * forth within a step does not hide the strikes' losses and the pushes'
 * gains. The drives' work leaves the spring out (it stores, it does not
 * work): E(0) + work is what the drives have put in. */
static double series_value(const struct kick_trajectory *tr, const struct kick_sample *s,
                           enum energy_series k)
{
    switch (k) {
    case E_KINETIC: return s->kinetic;
    case E_POTENTIAL: return s->energy - s->kinetic;
    case E_TOTAL: return s->energy;
    case E_INPUT: return tr->samples[0].energy + s->work;
    }
    return 0;
}

static int run_has_work(const struct kick_trajectory *tr)
{
    for (size_t i = 0; i < tr->n_samples; i++)
        if (tr->samples[i].work != 0)
            return 1;
    return 0;
}

/* A category axis: no ticks between LO and HI (its labels are drawn apart). */
static struct kick_axis category_axis(double lo, double hi)
{
    struct kick_axis a = {lo, hi, 1e6, 1};
    return a;
}

/* Steps 1..N on a whole-number axis with at most about ten ticks. */
static struct kick_axis step_axis(size_t n)
{
    double step = 1;
    while (n / step > 10)
        step = step < 1.5 ? 2 : step < 3 ? 5 : step * 2;
    struct kick_axis a = {0.4, (double)n + 0.6, step, 1};
    return a;
}

/* Room kept under the per-mass chart for its note. */
static double masses_note_h(const struct kick_scene *sc)
{
    double s = kick_scene_scale(sc);
    return 3.3 * kick_text_line_height(KICK_FACE_REGULAR, sc->th->font.legend * s);
}

static const struct kick_legend_item *energy_legend(const struct kick_theme *th, int work,
                                                    int spring, int push, size_t *n)
{
    static struct kick_legend_item it[6];
    *n = 0;
    it[(*n)++] = (struct kick_legend_item){"kinetic", th->color.hip, 0};
    it[(*n)++] = (struct kick_legend_item){spring ? "potential (gravity, hip spring)" : "potential",
                                           th->color.leg_a, 0};
    it[(*n)++] = (struct kick_legend_item){"total", th->color.text, 0};
    it[(*n)++] = (struct kick_legend_item){"lost at a strike", th->color.impulse, 0};
    if (push)
        it[(*n)++] = (struct kick_legend_item){"put in by its push-off", th->color.push, 0};
    if (work)
        it[(*n)++] = (struct kick_legend_item){"start + drives' work", th->color.push, 1};
    return it;
}

void kick_scene_energy_plots(const struct kick_scene *sc, size_t run, struct kick_plot *energy,
                             struct kick_plot *ledger, struct kick_plot *masses)
{
    struct kick_layout L;
    kick_scene_layout(sc, KICK_VIEW_ENERGY, run, &L);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc), eu = tk->e_unit;
    int work = run_has_work(tr);
    /* Energies against time. */
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < tr->n_samples; i++)
        for (int k = E_KINETIC; k <= (work ? E_INPUT : E_TOTAL); k++) {
            double v = series_value(tr, &tr->samples[i], (enum energy_series)k) / eu;
            if (isfinite(v)) {
                lo = fmin(lo, v);
                hi = fmax(hi, v);
            }
        }
    struct kick_axis ey;
    kick_axis_nice(&ey, lo, hi, 0.06, 5);
    static char tl[64], el[64], ll[64], ml[80];
    kick_picture_time_label(sc, run, tl, sizeof tl);
    const char *eunit = kick_scene_unit(sc, run, KICK_Q_ENERGY);
    snprintf(el, sizeof el, "E (%s)", eunit);
    size_t nl;
    const struct kick_legend_item *leg =
        energy_legend(th, work, tk->in.params->hip.stiffness > 0, kick_picture_has_push(tr), &nl);
    kick_plot_layout(energy, L.energy, tk->time, ey, tl, el, leg, nl, th, s);
    /* The ledger: each step's loss at its strike and the drives' work over it. */
    static struct kick_legend_item lleg[2];
    lleg[0] = (struct kick_legend_item){"lost at its strike", th->color.impulse, 0};
    lleg[1] = (struct kick_legend_item){"drives' work", th->color.push, 0};
    double lmax = 0;
    for (size_t k = 0; k < tr->n_strikes; k++) {
        const struct kick_strike *st = &tr->strikes[k];
        if (isfinite(st->impact_loss)) lmax = fmax(lmax, fabs(st->impact_loss) / eu);
        if (isfinite(st->actuator_work)) lmax = fmax(lmax, fabs(st->actuator_work) / eu);
    }
    struct kick_axis ly;
    kick_axis_nice(&ly, 0, lmax > 0 ? lmax : 1, 0.04, 4);
    ly.lo = 0;
    snprintf(ll, sizeof ll, "per step (%s)", eunit);
    kick_plot_layout(ledger, L.ledger, step_axis(tr->n_strikes > 0 ? tr->n_strikes : 1), ly,
                     "step (ending at its heel strike)", ll, lleg, work ? 2 : 1, th, s);
    /* The first strike's kinetic energy per mass. */
    static struct kick_legend_item mleg[3];
    mleg[0] = (struct kick_legend_item){"before", th->color.muted, 0};
    mleg[1] = (struct kick_legend_item){"after the impulse",
                                        kick_color_mix(th->color.impulse, th->color.background, 0.5), 0};
    mleg[2] = (struct kick_legend_item){"after the pin", th->color.impulse, 0};
    double mmax = 0;
    if (tr->n_strikes > 0) {
        const struct kick_strike *st = &tr->strikes[0];
        for (int g = 0; g < 3; g++) {
            const double v[3] = {st->ke_pre[g], st->ke_free[g], st->ke_post[g]};
            for (int b = 0; b < 3; b++)
                if (isfinite(v[b]))
                    mmax = fmax(mmax, v[b] / eu);
        }
    }
    struct kick_axis my;
    kick_axis_nice(&my, 0, mmax > 0 ? mmax : 1, 0.04, 4);
    my.lo = 0;
    snprintf(ml, sizeof ml, "kinetic energy at the first strike (%s)", eunit);
    struct kick_rect mr = L.masses;
    mr.h -= masses_note_h(sc);
    kick_plot_layout(masses, mr, category_axis(0.5, 3.5), my, " ", ml, mleg, 3, th, s);
}

/* Curve K of the samples over plot P: one polyline, broken where a value
 * is not finite; strikes (two samples at one t) join as vertical drops. */
static void energy_curve(struct kick_canvas *c, const struct kick_plot *p,
                         const struct kick_trajectory *tr,
                         enum energy_series k, double eu, double width, struct kick_color col,
                         int dashed)
{
    kick_canvas_clip(c, p->area.x - width, p->area.y - width, p->area.w + 2 * width,
                     p->area.h + 2 * width);
    const struct kick_theme *th = p->th;
    double lx = 0, ly = 0;
    int have = 0;
    double *xy = malloc(tr->n_samples * 2 * sizeof *xy);
    size_t m = 0;
    for (size_t i = 0; i < tr->n_samples; i++) {
        double v = series_value(tr, &tr->samples[i], k) / eu, px, py;
        kick_plot_project(p, tr->samples[i].t, v, &px, &py);
        if (!isfinite(px) || !isfinite(py)) {
            have = 0;
            continue;
        }
        if (dashed) {
            if (have && hypot(px - lx, py - ly) > 0.3)
                kick_canvas_dashed(c, lx, ly, px, py, width, th->line.dash * p->s,
                                   th->line.gap * p->s, col);
        } else if (xy) {
            if (!have && m > 1) {
                kick_canvas_polyline(c, xy, m, width, col);
                m = 0;
            }
            xy[2 * m] = px;
            xy[2 * m + 1] = py;
            m++;
        }
        lx = px;
        ly = py;
        have = 1;
    }
    if (xy && m > 1)
        kick_canvas_polyline(c, xy, m, width, col);
    free(xy);
    kick_canvas_unclip(c);
}

static void bar(struct kick_canvas *c, const struct kick_plot *p, double x0, double x1, double v,
                struct kick_color col)
{
    if (!isfinite(v))
        return;
    double px0, py0, px1, py1;
    kick_plot_project(p, x0, 0, &px0, &py0);
    kick_plot_project(p, x1, v, &px1, &py1);
    double top = fmin(py0, py1), h = fabs(py1 - py0);
    if (h < 1)
        h = 1; /* a zero still shows where it stands */
    kick_canvas_rect(c, px0, top, fmax(px1 - px0, 1), h, 0, col);
}

/* A strike's jump of the total energy at its instant, drawn apart from
 * what a push-off at the same instant puts in: a push before the strike
 * rises (push colour) and the strike's loss then drops (loss colour) a
 * line's width to its right, so a push that pays for the strike exactly
 * reads as a spike, not as no change; a push after the strike rises after
 * the drop. Without a push, one drop. */
static void strike_jump(struct kick_canvas *c, const struct kick_plot *pe,
                        const struct kick_strike *st, double eu, double w)
{
    const struct kick_theme *th = pe->th;
    const double e0 = st->energy_pre / eu, push = st->push_work / eu;
    const double loss = st->impact_loss / eu;
    const double lw = 2.2 * w;
    double px, py0, py1, py2;
    if (push == 0.0) {
        kick_plot_project(pe, st->t, e0, &px, &py0);
        kick_plot_project(pe, st->t, e0 - loss, &px, &py1);
        if (isfinite(py0) && isfinite(py1))
            kick_canvas_line(c, px, py0, px, py1, lw, KICK_CAP_BUTT, th->color.impulse);
        return;
    }
    /* the middle level: after the push (before) or after the strike (after) */
    const double mid = st->push_after ? e0 - loss : e0 + push;
    kick_plot_project(pe, st->t, e0, &px, &py0);
    kick_plot_project(pe, st->t, mid, &px, &py1);
    kick_plot_project(pe, st->t, mid + (st->push_after ? push : -loss), &px, &py2);
    if (!isfinite(py0) || !isfinite(py1) || !isfinite(py2))
        return;
    const double x0 = px - 0.5 * lw, x1 = px + 0.5 * lw;
    const struct kick_color first = st->push_after ? th->color.impulse : th->color.push;
    const struct kick_color second = st->push_after ? th->color.push : th->color.impulse;
    kick_canvas_line(c, x0, py0, x0, py1, lw, KICK_CAP_BUTT, first);
    kick_canvas_line(c, x1, py1, x1, py2, lw, KICK_CAP_BUTT, second);
}

static void draw_energy(struct kick_canvas *c, struct kick_scene *sc, size_t run, size_t frame,
                        enum kick_pass pass)
{
    (void)frame;
    (void)pass;
    const struct kick_theme *th = sc->th;
    double s = kick_scene_scale(sc);
    const struct kick_track *tk = &sc->tracks[run];
    const struct kick_trajectory *tr = tk->in.tr;
    double eu = tk->e_unit;
    struct kick_layout L;
    kick_scene_layout(sc, KICK_VIEW_ENERGY, run, &L);
    char head[300];
    snprintf(head, sizeof head, "Energy \u00b7 %s", kick_picture_run_name(sc, run));
    kick_picture_title(c, sc, &L.title, head, 0);
    /* The summary: where the energy went over the whole run. */
    double lost = 0, work = tr->actuator_work + tr->work_unfinished;
    for (size_t k = 0; k < tr->n_strikes; k++)
        lost += tr->strikes[k].impact_loss;
    const char *eunit = kick_scene_unit(sc, run, KICK_Q_ENERGY);
    char e0[32], e1[32], ls[32], ws[32], sum[400];
    kick_picture_number(e0, sizeof e0, series_value(tr, &tr->samples[0], E_TOTAL) / eu, 3);
    kick_picture_number(e1, sizeof e1,
                        series_value(tr, &tr->samples[tr->n_samples - 1], E_TOTAL) / eu, 3);
    kick_picture_number(ls, sizeof ls, lost / eu, 3);
    kick_picture_number(ws, sizeof ws, work / eu, 3);
    int n_sum = snprintf(sum, sizeof sum, "E from %s to %s %s: %zu heel strike%s took %s %s", e0,
                         e1, eunit, tr->n_strikes, tr->n_strikes == 1 ? "" : "s", ls, eunit);
    if (run_has_work(tr) && n_sum > 0 && (size_t)n_sum < sizeof sum)
        snprintf(sum + n_sum, sizeof sum - (size_t)n_sum, ", the drives did %s %s of work", ws,
                 eunit);
    kick_text_fit(c, KICK_FACE_REGULAR, th->font.label * s, L.header.x,
                  L.header.y + L.header.h * 0.5, KICK_LEFT, KICK_MIDDLE, th->color.text, sum,
                  L.header.w);

    struct kick_plot pe, pl, pm;
    kick_scene_energy_plots(sc, run, &pe, &pl, &pm);
    double w = th->line.curve * s;
    /* Energies against time; strikes as drops of the total in the loss colour. */
    kick_plot_frame(c, &pe);
    kick_picture_strike_lines(c, sc, tr, &pe);
    energy_curve(c, &pe, tr, E_POTENTIAL, eu, w, th->color.leg_a, 0);
    energy_curve(c, &pe, tr, E_KINETIC, eu, w, th->color.hip, 0);
    if (run_has_work(tr))
        energy_curve(c, &pe, tr, E_INPUT, eu, w, th->color.push, 1);
    energy_curve(c, &pe, tr, E_TOTAL, eu, 1.3 * w, th->color.text, 0);
    kick_canvas_clip(c, pe.area.x, pe.area.y, pe.area.w, pe.area.h);
    for (size_t k = 0; k < tr->n_strikes; k++)
        strike_jump(c, &pe, &tr->strikes[k], eu, w);
    kick_canvas_unclip(c);

    /* The ledger per step. */
    kick_plot_frame(c, &pl);
    int has_work = run_has_work(tr);
    double bw = has_work ? 0.36 : 0.6;
    for (size_t k = 0; k < tr->n_strikes; k++) {
        const struct kick_strike *st = &tr->strikes[k];
        double x = (double)(k + 1);
        if (has_work) {
            bar(c, &pl, x - bw, x, st->impact_loss / eu, th->color.impulse);
            bar(c, &pl, x, x + bw, st->actuator_work / eu, th->color.push);
        } else {
            bar(c, &pl, x - 0.5 * bw, x + 0.5 * bw, st->impact_loss / eu, th->color.impulse);
        }
    }
    if (tr->n_strikes == 0) /* an empty chart would read as a loss of nothing */
        kick_text_draw(c, KICK_FACE_REGULAR, th->font.label * s, pl.area.x + 0.5 * pl.area.w,
                       pl.area.y + 0.5 * pl.area.h, KICK_CENTER, KICK_MIDDLE, th->color.muted,
                       "no heel strike, so no step to account for", NULL);

    /* The first strike's energy per mass. */
    kick_plot_frame(c, &pm);
    static const char *const groups[3] = {"hip", "striking foot", "trailing foot"};
    const struct kick_color cols[3] = {
        th->color.muted, kick_color_mix(th->color.impulse, th->color.background, 0.5),
        th->color.impulse};
    double tfs = th->font.tick * s;
    for (int g = 0; g < 3; g++) {
        double cx = g + 1.0, px, py;
        if (tr->n_strikes > 0) {
            const struct kick_strike *st = &tr->strikes[0];
            const double v[3] = {st->ke_pre[g], st->ke_free[g], st->ke_post[g]};
            for (int b = 0; b < 3; b++)
                bar(c, &pm, cx - 0.36 + 0.24 * b, cx - 0.36 + 0.24 * (b + 1) - 0.03, v[b] / eu,
                    cols[b]);
        }
        kick_plot_project(&pm, cx, pm.y.lo, &px, &py);
        kick_text_draw(c, KICK_FACE_REGULAR, th->font.label * s, px, py + 0.6 * tfs, KICK_CENTER,
                       KICK_TOP, th->color.text, groups[g], NULL);
    }
    if (tr->n_strikes == 0)
        kick_text_draw(c, KICK_FACE_REGULAR, th->font.label * s, pm.area.x + 0.5 * pm.area.w,
                       pm.area.y + 0.5 * pm.area.h, KICK_CENTER, KICK_MIDDLE, th->color.muted,
                       "no heel strike in this run", NULL);
    /* Why the pin costs: its note under the chart, with what it took in
     * this run (a lesson compares runs; the note answers none of them). */
    char note[400];
    int n_note = snprintf(note, sizeof note,
                          "Compare each mass's bars to see whose velocity the strike changes "
                          "most. The pin of the new stance foot stops its rebound (\u03b7 times "
                          "its landing speed)");
    if (tr->n_strikes > 0 && n_note > 0 && (size_t)n_note < sizeof note) {
        const struct kick_strike *st = &tr->strikes[0];
        char eta[32], took[32];
        snprintf(eta, sizeof eta, "%g", tk->in.params->impact.restitution);
        kick_picture_number(took, sizeof took, (st->ke_free[1] - st->ke_post[1]) / eu, 3);
        snprintf(note + n_note, sizeof note - (size_t)n_note,
                 ": here, with \u03b7 = %s, it took %s %s.", eta, took, eunit);
    } else if (n_note > 0 && (size_t)n_note + 1 < sizeof note) {
        snprintf(note + n_note, sizeof note - (size_t)n_note, ".");
    }
    double nfs = th->font.legend * s;
    double lh = kick_text_line_height(KICK_FACE_REGULAR, nfs);
    double ny = L.masses.y + L.masses.h - masses_note_h(sc) + 0.1 * lh;
    /* Three lines at most (what does not fit in them is left out). */
    char lines[4][KICK_WRAP_LEN];
    const int nl = kick_text_wrap(KICK_FACE_REGULAR, nfs, note, L.masses.w, lines, 4);
    for (int i = 0; i < nl && i < 3; i++)
        kick_text_fit(c, KICK_FACE_REGULAR, nfs, L.masses.x, ny + i * lh, KICK_LEFT, KICK_TOP,
                      th->color.muted, lines[i], L.masses.w);
}

const struct kick_picture_kind kick_picture_energy_kind = {
    .view = KICK_VIEW_ENERGY, .name = "energy", .bit = KICK_PIC_ENERGY, .folder = NULL,
    .file = KICK_FILE_ENERGY, .base = -1, .still = 1, .layout = layout_energy,
    .draw = draw_energy,
};
