/* sweep_description.h - what the picture of a sweep shows, as a plain
 * description (struct kick_figure) the caller fills, and where the picture
 * put things (struct kick_sweep_plot_layout): the types of sweep_plot.h,
 * in a header of their own so that the files of the picture's kinds
 * (sweep_kind.h) can hold them without including the picture's functions.
 */
#ifndef KICK_RENDER_SWEEP_DESCRIPTION_H
#define KICK_RENDER_SWEEP_DESCRIPTION_H

#include <stddef.h>

#include "render/plot.h"
#include "render/theme.h"

enum kick_sweep_plot_kind {
    KICK_SWEEP_PLOT_HEATMAP,     /* two axes, or one axis as a strip of cells */
    KICK_SWEEP_PLOT_LINE,        /* one numeric axis */
    KICK_SWEEP_PLOT_BARS,        /* one choice axis */
    KICK_SWEEP_PLOT_BIFURCATION  /* points over one axis */
};

enum kick_figure_axis_kind {
    KICK_FIGURE_AXIS_NONE,    /* no second axis (count 1) */
    KICK_FIGURE_AXIS_NUMERIC, /* values; a heatmap's cells span the midpoints between them */
    KICK_FIGURE_AXIS_CHOICE   /* names, one unit each, in order */
};

/* One axis of the grid. */
struct kick_figure_axis {
    enum kick_figure_axis_kind kind;
    const char *label;       /* under or above the axis ("" or NULL: none) */
    int count;               /* grid values along it (1 for NONE) */
    const double *value;     /* NUMERIC: count values */
    const char *const *name; /* CHOICE: count names */
};

/* What each cell's value is, for the colour bar or the y axis. */
struct kick_figure_values {
    const double *v;      /* one per cell (NaN: undefined); categories: the category's value */
    const char *name;     /* in a line plot's legend ("speed") */
    const char *label;    /* the colour bar's heading, the y axis' label ("speed (m/s)") */
    const char *about;    /* one line under the colour bar's heading */
    const char *tail;     /* after a value: "m/s" ("" none) */
    const char *tail_one; /* after the value 1 ("step"; NULL: tail) */
    int count;            /* 1: whole numbers from zero (no fractional ticks, zero in view) */
    int log_ok;           /* 1: positive values spanning more than a factor 30 go on a log scale */
};

/* A category of values with its own colour (a heatmap of categories). */
struct kick_figure_category {
    double value;           /* the cells' value for it */
    const char *label;      /* in the legend, with its count */
    struct kick_color color;
    int always;             /* 1: in the legend even when no cell has it */
};

/* Why some cells have no value, and how they look: a grey of their own,
 * hatched, listed in the legend with their count ("no gait · 12"). */
struct kick_figure_reason {
    const char *label;       /* in the legend ("no gait", "settings refused") */
    struct kick_color color; /* the cells' fill */
    int hatch;               /* 0 plain, 1 diagonal lines, 2 crossed lines */
};

enum kick_figure_mark_kind {
    KICK_MARK_BEST,  /* the best cell: outlined (a heatmap) or ringed, labelled "<label>: <value>" */
    KICK_MARK_POINT, /* a reference point: a marker of its style, or a dashed line at x on one
                        axis; drawn only when it lies in the grid */
    KICK_MARK_LIMIT  /* a value that divides good from bad: on the colour bar, as white edges
                        between the cells either side, as a dashed line across a plot */
};

/* How a reference point is drawn. */
enum kick_figure_point_style {
    KICK_POINT_CROSS,  /* a cross in a ring (the paper's setting) */
    KICK_POINT_DIAMOND /* a white diamond with a dark dot (the gait's state) */
};

struct kick_figure_mark {
    enum kick_figure_mark_kind kind;
    enum kick_figure_point_style style; /* POINT: its marker */
    size_t cell;            /* BEST: the cell */
    double x, y;            /* POINT: where, in axis values (one axis: y unused); LIMIT: x is
                               the value */
    const char *label;      /* BEST: what best means ("lowest cost of transport"); POINT:
                               beside the marker; LIMIT: at its value on the colour bar */
    const char *note;       /* LIMIT: under its label on the colour bar ("stable below") */
    const char *legend;     /* POINT, LIMIT: its row in a heatmap's legend */
    const char *legend_xy;  /* POINT, LIMIT: its item in a plot's legend */
    const char *all_below;  /* LIMIT: said under the colour bar when every value is below it */
    const char *all_above;  /* LIMIT: ... when every value is above it */
};

/* Points per cell (a bifurcation diagram). */
struct kick_figure_points {
    int n;           /* y[0..n) (0: the cell has none, drawn as undefined) */
    const double *y; /* the values (NaN ones skipped) */
    int faded;       /* 1: drawn faded, under the others */
};

/* One line of a line panel that draws several (n_series > 0): a measure
 * over the grid's x, or a measure against another, one line per value of
 * the second axis. */
struct kick_figure_series {
    const char *name; /* its legend item ("before", "lambda_2") */
    const double *x;  /* n x values (NULL: the grid's x values, n = x.count) */
    const double *v;  /* n values (NaN: undefined, the line broken there) */
    size_t n;
};

#define KICK_FIGURE_MAX_MARKS 5
#define KICK_FIGURE_MAX_SERIES 4
#define KICK_FIGURE_MAX_REASONS 6
#define KICK_FIGURE_MAX_PANELS 8

/* One panel: one value per cell of the figure's grid, drawn as its kind. */
struct kick_figure_panel {
    enum kick_sweep_plot_kind kind;
    struct kick_figure_values values;
    const struct kick_figure_category *categories; /* n_categories > 0: a heatmap of them */
    size_t n_categories;
    const struct kick_figure_points *points;       /* BIFURCATION: one per cell */
    const char *points_legend;   /* BIFURCATION: the legend of the points */
    const char *faded_legend;    /* BIFURCATION: the legend of faded points */
    const unsigned char *why;    /* per cell: the reason (index into reasons) an undefined
                                    cell has no value; NULL: all plain undefined */
    struct kick_figure_reason reasons[KICK_FIGURE_MAX_REASONS];
    size_t n_reasons;
    struct kick_figure_mark marks[KICK_FIGURE_MAX_MARKS]; /* in legend order */
    size_t n_marks;
    /* LINE: several lines (n_series > 0) instead of values.v's one, each in
     * a colour of its own; values.v stays every cell's value of the first.
     * Series with their own x may stand on a grid of two axes. */
    struct kick_figure_series series[KICK_FIGURE_MAX_SERIES];
    size_t n_series;
    const char *xlabel;          /* series with their own x: the x axis' label */
    /* LINE, BIFURCATION: a band of values to aim for, lo..hi on y, shaded
     * across the plot with its legend item (band_lo < band_hi; else none) */
    double band_lo, band_hi;
    const char *band_legend;
};

/* Everything the picture shows. Pointers are the caller's and must live
 * while the figure is drawn. */
struct kick_figure {
    int w, h;                    /* px, 16..8192 */
    int compression;             /* PNG zlib level 0..9 */
    const char *title;           /* the title bar (NULL or "": "kick sweep") */
    const char *subtitle;        /* the line under it */
    struct kick_figure_axis x, y; /* the grid: cell i at (i % x.count, i / x.count) */
    size_t n_cells;              /* x.count * y.count */
    struct kick_figure_panel panels[KICK_FIGURE_MAX_PANELS]; /* side by side, in order */
    size_t n_panels;             /* 1..KICK_FIGURE_MAX_PANELS */
};

/* Where things are, so tests can find the pixel a value lands on. */
struct kick_sweep_plot_layout {
    enum kick_sweep_plot_kind kind; /* of the panel */
    size_t panel;               /* which panel of the figure */
    struct kick_rect body;      /* the panel's part of the picture */
    int w, h;                   /* px */
    double s;                   /* picture scale */
    /* The data area and its axes: kick_plot_project(&plot, x, y, ...) maps
     * an axis value (a choice axis: the choice's index) and, for line, bars
     * and bifurcation, the value on y, to pixels. A heatmap's y is the
     * second axis (0 for a one-axis strip). */
    struct kick_plot plot;
    struct kick_rect colorbar;  /* the colour bar (w = 0: none) */
    double lo, hi;              /* the values at the colour map's ends */
    int log_scale;              /* 1: colours follow log10 of the value */
};

#endif
