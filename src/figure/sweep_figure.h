/* sweep_figure.h - sweep.png for `kick sweep`: a sweep's result turned
 * into render's plain figure description (render/sweep_plot.h), and drawn.
 *
 * This is where what the numbers mean meets how they are drawn: the labels
 * ("section.key (unit)" from the key table, the measure's name, unit and
 * meaning from analysis/measures.h), the kind of picture (two axes or the
 * outcome: a heatmap; alpha: a bifurcation diagram; else a line over a
 * numeric axis or bars over a choice axis), the outcome categories and
 * their colours, the best cell (kick_sweep_best), the measure's limit
 * (lambda_max = 1: stable below), and the paper's point, A = 0.1 m and
 * omega = 10 s^-1, when those two keys are the axes (either way round), or
 * on one of them the paper's value when the run's other setting is the
 * paper's and its profile is the sine.
 *
 * The description's type stays render's: this header only names it, so
 * the sweep command needs nothing of render to call kick_sweep_figure_png.
 * It is drawn, and its outcome colours taken, through the renderer's table
 * (render/module.h) the caller hands in, loaded or linked in as the command
 * has it (cli/render_gate.h), so this layer calls nothing of render directly
 * and builds without it; without a renderer (R NULL) kick_sweep_figure_png
 * draws nothing and says so.
 */
#ifndef KICK_FIGURE_SWEEP_FIGURE_H
#define KICK_FIGURE_SWEEP_FIGURE_H

#include <stddef.h>

#include "analysis/sweep.h"
#include "sim/params.h"

struct kick_render_module; /* render/module.h */
struct kick_figure;        /* render/sweep_plot.h */

/* Draws DIR/sweep.png from a finished sweep r with the renderer R (BASE: the
 * settings every cell starts from, for the picture's size and the paper's
 * point; may be NULL: 1920 x 1080. TITLE: the lesson's title or stem).
 * Returns 0, 1 when R is NULL (the build has no renderer: nothing
 * written), or -1 with a message. */
int kick_sweep_figure_png(const struct kick_render_module *R, const struct kick_sweep_result *r,
                          const struct kick_params *base, const char *title, const char *dir,
                          char *err, size_t errlen);

struct kick_sweep_figure;  /* a description and the storage its pointers point into */

/* Describes the picture of the sweep r in the colours of the renderer R (r
 * must outlive it; free with kick_sweep_figure_free). NULL with a message
 * when r cannot be drawn or R is NULL (no renderer). */
struct kick_sweep_figure *kick_sweep_figure_new(const struct kick_render_module *R,
                                                const struct kick_sweep_result *r,
                                                const struct kick_params *base,
                                                const char *title, char *err, size_t errlen);
const struct kick_figure *kick_sweep_figure_get(const struct kick_sweep_figure *f);
void kick_sweep_figure_free(struct kick_sweep_figure *f);

#endif
