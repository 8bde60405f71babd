/* fixpoint_figure.h - fixpoint.png for `kick fixpoint`: a periodic gait
 * turned into render's plain description (render/fixpoint_plot.h) and drawn.
 *
 * What it simulates, from the stride map and the gait that
 * kick_fixpoint_solve found:
 *   - one step on the gait with samples (its orbit in the phase plane),
 *     started on the fixed point as kick_stride_start puts a run there;
 *   - a run of KICK_FIXPOINT_FIGURE_STRIDES strides from the gait with its
 *     post-strike stance rate dphi1 changed by KICK_FIXPOINT_FIGURE_NUDGE
 *     of itself (or by 2/5, 1/5, 1/10, 1/25, 1/50 of that, the largest
 *     whose run keeps walking: a stable gait's basin may be narrow), whose
 *     successive post-strike dphi1 make the return map (a run that falls
 *     gives fewer);
 * and the words: the run, the gait, what the largest eigenvalue modulus
 * says about a perturbation, the perturbation, the step's period, length
 * and speed.
 *
 * The description's type stays render's: this header only names it. It is
 * drawn through the renderer's table (render/module.h) the caller hands in,
 * loaded or linked in as the command has it (cli/render_gate.h), so this
 * layer calls nothing of render directly and builds without it; without a
 * renderer (R NULL) kick_fixpoint_figure_png draws nothing and says so.
 */
#ifndef KICK_FIGURE_FIXPOINT_FIGURE_H
#define KICK_FIGURE_FIXPOINT_FIGURE_H

#include <stddef.h>

#include "analysis/fixpoint.h"
#include "analysis/stride.h"

#define KICK_FIXPOINT_FIGURE_STRIDES 20  /* strides of the return map's run */
#define KICK_FIXPOINT_FIGURE_NUDGE 0.05  /* its start: dphi1 of the gait times 1 + this, at most */

struct kick_render_module;   /* render/module.h */
struct kick_gait_figure;     /* render/fixpoint_plot.h */

/* Draws DIR/fixpoint.png of the gait FP (found) of the map M with the
 * renderer R (TITLE: the lesson's title or stem; RUN: the run's name).
 * Returns 0, 1 when R is NULL (the build has no renderer: nothing
 * written), or -1 with a message. */
int kick_fixpoint_figure_png(const struct kick_render_module *R, const struct kick_stride_map *m,
                             const struct kick_fixpoint *fp, const char *title, const char *run,
                             const char *dir, char *err, size_t errlen);

struct kick_fixpoint_figure; /* a description and the storage its pointers point into */

/* Describes FP's picture (M and FP must outlive it; free with
 * kick_fixpoint_figure_free). NULL with a message when the gait cannot be
 * drawn. */
struct kick_fixpoint_figure *kick_fixpoint_figure_new(const struct kick_stride_map *m,
                                                      const struct kick_fixpoint *fp,
                                                      const char *title, const char *run,
                                                      char *err, size_t errlen);
const struct kick_gait_figure *kick_fixpoint_figure_get(const struct kick_fixpoint_figure *f);
/* The return map's values (post-strike dphi1, the perturbed start first). */
const double *kick_fixpoint_figure_returns(const struct kick_fixpoint_figure *f, size_t *n);
void kick_fixpoint_figure_free(struct kick_fixpoint_figure *f);

#endif
