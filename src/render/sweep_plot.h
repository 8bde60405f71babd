/* sweep_plot.h - the picture of a parameter sweep, drawn from a plain
 * description (struct kick_figure, render/sweep_description.h): a grid of
 * one or two axes, one value per cell, and marks. Nothing here knows what
 * the values measure: the caller (figure/sweep_figure.c for `kick sweep`)
 * writes every label, chooses the kind of picture and which points to mark.
 *
 *   heatmap      one colour per grid cell, from the colour map (viridis,
 *                linear or log) with a colour bar, or from the categories
 *                with a legend of them and their counts; undefined cells
 *                grey, the best cell outlined and labelled with its value,
 *                a reference point marked when it lies in the grid, a
 *                limit drawn as white edges between the cells either side
 *                of it. One axis: a strip of cells.
 *   line         the values against a numeric axis, a line with markers,
 *                the best one ringed;
 *   bars         the values over a choice axis;
 *   bifurcation  for each axis value, a dot for each of a cell's points
 *                (faded cells first, under the others).
 * The picture is fig->w x fig->h: a title bar (title, subtitle), then the
 * body, split into one part per panel (each a measure of the same grid):
 * one axis, up to three panels stacked (their x axes line up), else two
 * columns. Heatmap cells have their edges on whole pixels, so neighbours
 * meet without a seam and every cell is exactly its colour. Cells without
 * a value are grey, or with their reason's grey and hatching.
 *
 * Needs the renderer: kick_sweep_plot_png initialises it itself when
 * kick_render_init has not been called (and shuts it down again); the other
 * functions need kick_render_init first (they measure text).
 */
#ifndef KICK_RENDER_SWEEP_PLOT_H
#define KICK_RENDER_SWEEP_PLOT_H

#include <stddef.h>
#include <stdint.h>

#include "render/plot.h"
#include "render/sweep_description.h"
#include "render/theme.h"

/* Draws DIR/sweep.png. Returns 0, or -1 with a message. */
int kick_sweep_plot_png(const struct kick_figure *f, const char *dir, char *err, size_t errlen);

/* The same picture into RGBA memory (4 * f->w * f->h bytes, rows top
 * first). 0, or -1 with a message. */
int kick_sweep_plot_render(const struct kick_figure *f, uint8_t *rgba, char *err, size_t errlen);

/* The layout of F's first panel. 0, or -1 with a message (nothing to draw). */
int kick_sweep_plot_layout(const struct kick_figure *f, struct kick_sweep_plot_layout *L,
                           char *err, size_t errlen);
/* The layout of panel K of F. 0, or -1 with a message. */
int kick_sweep_plot_panel_layout(const struct kick_figure *f, size_t k,
                                 struct kick_sweep_plot_layout *L, char *err, size_t errlen);

/* A heatmap cell's pixel rectangle (edges on whole pixels). */
struct kick_rect kick_sweep_plot_cell(const struct kick_sweep_plot_layout *L,
                                      const struct kick_figure *f, size_t i);

/* The colour map (0: lowest value .. 1: highest), viridis. */
struct kick_color kick_sweep_plot_colormap(double t);
/* The colour of value V in L's colour map (undefined: the grey below). */
struct kick_color kick_sweep_plot_value_color(const struct kick_sweep_plot_layout *L, double v);
/* The colour of cells without a value. */
struct kick_color kick_sweep_plot_undefined_color(void);
/* The colour of a cell of value V in panel P's categories (none: undefined). */
struct kick_color kick_sweep_plot_category_color(const struct kick_figure_panel *p, double v);
/* The lines a hatched reason's cells are crossed with. */
struct kick_color kick_sweep_plot_hatch_color(void);
/* Colours for categories, told apart by most colour-blind readers and
 * at least 90 apart in RGB from every colour of the colour map, so that no
 * category reads as a value; K wraps around. */
struct kick_color kick_sweep_plot_palette(size_t k);

/* The best cell's outline and the reference point's marker are drawn in
 * this dark colour over a white ring. */
struct kick_color kick_sweep_plot_mark_color(void);

#endif
