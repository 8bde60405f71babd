/* sweep_kind.h - the kinds of sweep picture, one file each, and what they
 * share (render/ only; the picture's description is sweep_description.h's,
 * its functions sweep_plot.h's, which the kinds' files include).
 *
 * Each kind of panel (enum kick_sweep_plot_kind) is one constant struct
 * kick_sweep_kind, listed in sweep_plot.c's table, as the scene's picture
 * kinds are (scene.h): sweep_heatmap.c (cells in colour, with the colour bar
 * or the categories and the legend of the marks beside them),
 * sweep_line.c, sweep_bars.c and sweep_bifurcation.c (values or points over
 * one axis, laid out alike by sweep_axes.c). sweep_plot.c lays the figure out
 * (the title bar, the panels' grid, what each panel's cells hold) and keeps
 * what several kinds draw: the best cell's outline, labels in a box.
 */
#ifndef KICK_RENDER_SWEEP_KIND_H
#define KICK_RENDER_SWEEP_KIND_H

#include <stddef.h>

#include "render/canvas.h"
#include "render/plot.h"
#include "render/sweep_description.h"

/* Marks' halos and labels' boxes. */
static const struct kick_color white = {255, 255, 255, 255};

/* ------------------------------------------------------------------ */
/* Axes of a frame of our own (heatmaps and choice axes, sweep_axes.c) */

enum ax_kind { AX_NONE, AX_NUMERIC, AX_CHOICE };

struct sweep_ax {
    enum ax_kind kind;
    const struct kick_figure_axis *g;     /* the grid's axis (NULL: a value axis) */
    double lo, hi, step;                  /* coordinate range and numeric tick step */
    char label[200];
    int at_values;                        /* numeric: a tick at each grid value */
    double name_fs;                       /* choices: the size their names fit at */
    int name_every;                       /* choices: name every k-th */
};

/* ------------------------------------------------------------------ */
/* The figure                                                          */

/* What a legend row's swatch shows. */
enum sweep_swatch {
    SWATCH_FILL,  /* a filled colour (a category, undefined cells) */
    SWATCH_BEST,  /* the best cell's outline */
    SWATCH_POINT, /* the reference point's marker */
    SWATCH_LINE,  /* a line */
    SWATCH_EDGE   /* the limit's white edge between two cells */
};

/* A row of a heatmap's legend. */
struct sweep_row {
    enum sweep_swatch kind;  /* its swatch */
    struct kick_color color; /* the swatch's colour (FILL, LINE, EDGE) */
    int hatch;               /* FILL: a reason's hatching (0 none, 1 diagonal, 2 crossed) */
    enum kick_figure_point_style style; /* POINT: the marker */
    char text[200];          /* up to two lines beside it */
};
#define MAX_ROWS 12

#define MAX_XY_LEGEND 10 /* items of a plot's legend */

struct kick_sweep_kind;

/* The description and what the layout made of it. */
struct sweep_fig {
    struct kick_sweep_plot_layout L; /* the public part of the layout */
    const struct kick_figure *d;     /* what is drawn: the page and the grid */
    const struct kick_figure_panel *p; /* the panel this lays out */
    const struct kick_sweep_kind *kind; /* how the panel is laid out and drawn */
    const struct kick_theme *th;     /* the theme in use */
    const double *val;               /* p->values.v */
    size_t best;                     /* the best cell, (size_t)-1: none */
    size_t ties;                     /* cells with the best value */
    size_t n_undefined;              /* cells without a value (or an unknown category) */
    size_t n_why[KICK_FIGURE_MAX_REASONS]; /* of those, for each reason */
    const struct kick_figure_mark *points[KICK_FIGURE_MAX_MARKS]; /* the reference points
                                                                     in the grid */
    size_t n_points;
    const struct kick_figure_mark *limit; /* the limit (NULL: none) */
    double page_s;                    /* the title bar's scale (L.s: the panel's) */
    struct kick_title_bar bar;        /* title, subtitle, rule */
    struct kick_rect body, panel;     /* below the title bar; a heatmap's right-hand panel */
    struct sweep_ax x, y;             /* own frame (heatmap, choice axes) */
    int own_frame;                    /* 1: x and y above; 0: kick_plot_frame */
    struct kick_legend_item legend[MAX_XY_LEGEND]; /* a plot's legend */
    char best_legend[160];            /* bars: the legend item of the outlined best bar */
    size_t nlegend;
    int cell_values;                  /* heatmap: every cell's value written in it */
    double cell_fs;                   /* px: the size they are written at */
    struct sweep_row rows[MAX_ROWS];  /* a heatmap's legend of its marks */
    int n_rows;
};

/* One kind of panel, listed once (sweep_plot.c's table). */
struct kick_sweep_kind {
    enum kick_sweep_plot_kind kind; /* its index in the table */
    int two_axes;                   /* 1: it may have a second axis (a heatmap) */
    /* 1 when panel P of D goes with this kind (its axes, its data). */
    int (*fits)(const struct kick_figure *d, const struct kick_figure_panel *p);
    int points;                     /* 1: the y axis and the legend are the cells' points' */
    int from_zero;                  /* 1: zero in view, the bars standing on it, the best
                                       named in the legend */
    /* Lays panel f->p out (f is the figure's part of it, filled). */
    void (*layout)(struct sweep_fig *f);
    /* Draws it. */
    void (*draw)(struct kick_canvas *c, struct sweep_fig *f);
};

extern const struct kick_sweep_kind kick_sweep_heatmap;     /* sweep_heatmap.c */
extern const struct kick_sweep_kind kick_sweep_line;        /* sweep_line.c */
extern const struct kick_sweep_kind kick_sweep_bars;        /* sweep_bars.c */
extern const struct kick_sweep_kind kick_sweep_bifurcation; /* sweep_bifurcation.c */

static inline double sc(const struct sweep_fig *f) { return f->L.s; }

static inline int is_numeric(const struct kick_figure_axis *a)
{
    return a->kind == KICK_FIGURE_AXIS_NUMERIC;
}

/* ------------------------------------------------------------------ */
/* What several kinds use (sweep_plot.c)                               */

/* Grid axis G's cell I spans E0..E1: numeric cells the midpoints between
 * neighbouring values, choices the unit around their index. */
void kick_sweep_cell_edges(const struct kick_figure_axis *g, int i, double *e0, double *e1);
/* The span of every cell of G. */
void kick_sweep_grid_range(const struct kick_figure_axis *g, double *lo, double *hi);
/* The reason of undefined cell I (-1: none given, plain undefined). */
int kick_sweep_why(const struct sweep_fig *f, size_t i);
/* A value with what it counts: "30 steps", "0.41 m/s". */
void kick_sweep_value_text(char *buf, size_t n, const struct kick_figure_values *fv, double v);
/* A reason's colour where it is a dot (a plot's undefined values): its
 * fill, darkened when hatched, so that the reasons stay apart. */
struct kick_color kick_sweep_reason_dot(const struct kick_figure_reason *w);
/* The dot of undefined cell I in a plot: its reason's, or plain grey. */
struct kick_color kick_sweep_undefined_dot(const struct sweep_fig *f, size_t i);
/* 1 when panel P draws several lines on x values of their own. */
static inline int kick_sweep_own_x(const struct kick_figure_panel *p)
{
    return p->n_series > 0 && p->series[0].x != NULL;
}
/* 1 when panel P has a band of values to shade. */
static inline int kick_sweep_has_band(const struct kick_figure_panel *p)
{
    return p->band_lo < p->band_hi;
}
/* The colour of line K of a panel of several (the first: the one line's). */
struct kick_color kick_sweep_series_color(const struct sweep_fig *f, size_t k);
/* The shade of a panel's band of values. */
struct kick_color kick_sweep_band_color(const struct sweep_fig *f);
/* The shade of a line plot's column of undefined cells of reason W: its
 * grey, lighter, so that the line and the grid read over it. */
struct kick_color kick_sweep_column_color(const struct kick_figure_reason *w);
/* What the best cell is best at, and its value: "lowest cost of
 * transport: 0.012" (the mark's label; none given: "best"). */
void kick_sweep_best_label(const struct sweep_fig *f, char *buf, size_t n);
/* A label in a white box with a thin dark border at X, Y (DRAW 0: only
 * measured); BOX gets where it went. */
void kick_sweep_label_box(struct kick_canvas *c, const struct sweep_fig *f, double x, double y,
                          const char *text, struct kick_rect *box, int draw);
/* 1 when A lies inside IN. */
int kick_sweep_inside(const struct kick_rect *a, const struct kick_rect *in);
/* The best cell's (or bar's) outline O: dark over a white one. */
void kick_sweep_best_outline(struct kick_canvas *c, const struct sweep_fig *f, struct kick_rect o);

/* ------------------------------------------------------------------ */
/* Frames (sweep_axes.c)                                               */

/* A heatmap axis over a grid axis. */
void kick_sweep_grid_axis(struct sweep_ax *a, const struct kick_figure_axis *g);
/* Our frame in F: margins for ticks, names and labels; sets the plot's area. */
void kick_sweep_frame_layout(struct sweep_fig *f, struct kick_rect F);
/* Ticks, numbers or names, axis lines over the cells' edges, labels (plot.c's
 * pieces); GRID: the numeric y grid first. */
void kick_sweep_frame_draw(struct kick_canvas *c, const struct sweep_fig *f, int grid);
/* The layout of a line plot, bars or a bifurcation diagram over the body:
 * the values' (or the points') range, the legend, kick_plot_layout's frame
 * or, for a choice axis, our own. */
void kick_sweep_xy_layout(struct sweep_fig *f);
/* Their frame and reference lines (the limit, the reference points' x),
 * clipped to about the area until the caller unclips; *BASE_Y: the pixel
 * row of zero (or the nearest end of the y axis), *YMARK: where undefined
 * values are shown. */
void kick_sweep_xy_frame(struct kick_canvas *c, const struct sweep_fig *f, double *base_y,
                         double *ymark);
/* What lies under a line plot's or a bifurcation diagram's frame and
 * values (drawn before kick_sweep_xy_frame): the band of values to aim
 * for, and the cells without a value as columns of their reason's shade
 * over each cell's span of x, the plot's full height. */
void kick_sweep_xy_under(struct kick_canvas *c, const struct sweep_fig *f);

#endif
