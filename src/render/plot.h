/* plot.h - the figure toolkit of every picture (the scene's kinds,
 * fixpoint.png, sweep.png): rectangles and the margin, title bars, wrapped
 * text, axes with "nice" ticks and their labels, legends, and a plot's frame
 * (grid, axes, ticks, labels). A run's curves on a plot are curve.h's.
 * Pixel coordinates as in gl.h (y down).
 */
#ifndef KICK_RENDER_PLOT_H
#define KICK_RENDER_PLOT_H

#include <stddef.h>
#include <stdint.h>

#include "render/canvas.h"
#include "render/text.h"
#include "render/theme.h"

struct kick_rect {
    double x, y, w, h;
};

/* ------------------------------------------------------------------ */
/* A picture's frame: rectangles, its margin, its title bar, wrapped   */
/* text (every picture's: the scene's kinds, fixpoint.png, sweep.png)  */

/* A rectangle at X, Y at least 1 px wide and high (a layout's parts never vanish). */
struct kick_rect kick_rect_at(double x, double y, double w, double h);
/* px between a picture's edges and what it holds, at picture scale S. */
double kick_plot_margin(double s);

/* A figure's title bar across a picture W px wide at scale S: the title
 * and, under it, the subtitle on lines of their own, then a rule. */
struct kick_title_bar {
    struct kick_rect title, sub; /* their lines (the text's tops at y) */
    double rule_y;               /* the rule under them */
    double bottom;               /* where what the bar heads starts */
};
void kick_title_bar_layout(struct kick_title_bar *b, double w, double s,
                           const struct kick_theme *th);
void kick_title_bar_draw(struct kick_canvas *c, const struct kick_title_bar *b,
                         const struct kick_theme *th, double s, const char *title,
                         const char *subtitle);

/* Bytes of one wrapped line, its terminator included. */
#define KICK_WRAP_LEN 300
/* Splits S into at most MAXL lines of at most MAXW px in face F at size
 * PX, greedily at spaces: a word wider than MAXW stands on a line of its
 * own, the last line takes the rest (kick_text_fit shortens it when drawn).
 * Returns the count. */
int kick_text_wrap(enum kick_face f, double px, const char *s, double maxw,
                   char out[][KICK_WRAP_LEN], int maxl);

/* A data range and its tick step; ticks are the multiples of step in it.
 * UNIT: how much data one unit of the tick labels is (0 or 1: the data's
 * own), so that an axis of seconds can read in sqrt(l/g); its step is then
 * a 1-2-5 step of the labels' units, and every function below works in them. */
struct kick_axis {
    double lo, hi, step;
    double unit;
};

/* LO..HI widened by MARGIN (a fraction of the span) on both sides, with a
 * 1-2-5 tick step giving at most about TICKS ticks, labelled in the data's
 * own units. A zero or non-finite span is widened to something drawable. */
void kick_axis_nice(struct kick_axis *a, double lo, double hi, double margin, int ticks);
/* The same for a range of data labelled in units of U data each: LO..HI
 * made nice as LO/U..HI/U, with its ticks labelled in those units. */
void kick_axis_nice_in(struct kick_axis *a, double lo, double hi, double margin, int ticks,
                       double u);
/* Tick label of V for STEP: just enough decimals, a real minus sign (U+2212). */
void kick_axis_label(char *buf, size_t n, double v, double step);

/* The one tick toolkit of every picture's axes (the slides' plots, fixpoint.png,
 * sweep.png): where ticks go, what they read, how far apart they stand. */
#define KICK_AXIS_MAX_TICKS 64 /* ticks of one axis at most */
/* The ticks of A, the multiples of a->step in lo..hi, into V (at most MAX); their count. */
int kick_axis_ticks(const struct kick_axis *a, double *v, int max);
/* Tick label of V on A: kick_axis_label's, or on a range whose largest
 * magnitude is below 1e-3 or at least 1e5, kick_format_number's 4×10⁻⁷
 * rather than 0.0000004. */
void kick_axis_tick_label(char *buf, size_t n, double v, const struct kick_axis *a);
/* Width in px of A's widest tick label at font size FS. */
double kick_axis_widest_label(const struct kick_axis *a, double fs);
/* A larger 1-2-5 step while ticks on LEN_PX would stand closer than MIN_PX
 * (never fewer than two ticks). */
void kick_axis_coarsen(struct kick_axis *a, double len_px, double min_px);
/* A's step chosen afresh for its lo..hi on LEN_PX: the finest 1-2-5 step
 * (about ten ticks) coarsened while ticks stand closer than MIN_PX or, with
 * LABEL_FS > 0 (labels side by side), than the widest label and 1.5
 * LABEL_FS. WHOLE: counts, no step below 1 on a range of 1 or more. */
void kick_axis_fit(struct kick_axis *a, double len_px, double min_px, double label_fs, int whole);

/* Ticks of a log axis LO..HI (0 < LO < HI) into T (at most MAX): 1, 2, 5
 * times the powers of ten in range, only the powers over three decades or
 * more. Their count. */
int kick_axis_log_ticks(double lo, double hi, double *t, int max);

/* A number for people: 3 significant digits, no trailing zeros, a real
 * minus sign, 1.2×10⁻⁵ rather than 1.2e-05, "undefined" when not finite. */
void kick_format_number(char *buf, size_t n, double v);
/* V to DIGITS significant digits, trailing zeros dropped, a real minus sign. */
void kick_format_sig(char *buf, size_t n, double v, int digits);
/* The fewest significant digits (2..6) that tell V[0..N) apart (as ticks at grid values). */
int kick_values_digits(const double *v, int n);
/* 1 when every V[i] is a round number (at most 4 significant digits), so
 * ticks at the values say them exactly. */
int kick_values_round(const double *v, int n);

struct kick_legend_item {
    const char *label;
    struct kick_color color;
    int style; /* 0 line, 1 dashed line, 2 dot, 3 glow (wide faint line), 4 ring, 5 arrow,
                  6 filled box (a shaded band) */
};

/* Width of a one-row legend at the theme's legend size, and the legend
 * drawn with its right end at X_RIGHT, centred on Y_MID. */
double kick_legend_width(const struct kick_legend_item *items, size_t n,
                         const struct kick_theme *th, double s);
void kick_legend_draw(struct kick_canvas *c, const struct kick_legend_item *items, size_t n,
                      const struct kick_theme *th, double s, double x_right, double y_mid);

/* The room a plot's frame takes around its data area, px, at scale S: on
 * the left for y tick labels WY px wide, on the right for half an x tick
 * label, under it for the x ticks' labels (TICK_GAP paddings below the
 * tick marks) and, with XLABEL, the x label's row, and above it for
 * TOP_ROWS rows of labels (the y label, the legend). */
struct kick_plot_room {
    double left, right, top, bottom;
};
void kick_plot_room(const struct kick_theme *th, double s, double wy, int xlabel, double tick_gap,
                    int top_rows, struct kick_plot_room *r);

/* A title bar on one line T (the slides', the posters'): TITLE, then at its
 * right end the NLEGEND items of LEGEND or, with none, the note RIGHT
 * (NULL: none), the title shortened to leave them room; a rule under T. */
void kick_title_line_draw(struct kick_canvas *c, const struct kick_rect *t,
                          const struct kick_theme *th, double s, const char *title,
                          const char *right, const struct kick_legend_item *legend,
                          size_t nlegend);

/* A plot: the outer rectangle it was given, its data area and axes. */
struct kick_plot {
    struct kick_rect outer, area;
    struct kick_axis x, y;
    double s; /* picture scale (theme lengths are multiplied by it) */
    const struct kick_theme *th;
    const char *xlabel, *ylabel;
    const struct kick_legend_item *legend;
    size_t nlegend;
    int legend_rows; /* 1: legend beside the y label, 2: on a row of its own */
};

/* Fits axes, labels and the legend into OUTER; sets p->area. */
void kick_plot_layout(struct kick_plot *p, struct kick_rect outer, struct kick_axis x,
                      struct kick_axis y, const char *xlabel, const char *ylabel,
                      const struct kick_legend_item *legend, size_t nlegend,
                      const struct kick_theme *th, double s);
/* Data (X, Y) to pixel coordinates. */
void kick_plot_project(const struct kick_plot *p, double x, double y, double *px, double *py);
/* Grid, zero lines, axes, ticks, numbers, labels and legend: the pieces
 * below, in this order, with the ticks of p->x and p->y. */
void kick_plot_frame(struct kick_canvas *c, const struct kick_plot *p);

/* The ticks one axis shows: where, and what they read. */
struct kick_ticks {
    int n;                                     /* how many */
    double at[KICK_AXIS_MAX_TICKS];            /* data coordinate of each */
    const char *label[KICK_AXIS_MAX_TICKS];    /* what each reads (text[] or the caller's) */
    char text[KICK_AXIS_MAX_TICKS][48];        /* storage for labels made here */
    double fs;                                 /* px, the labels' font size */
    double max_w;                              /* px a label may take (fitted), 0: its own */
};
/* A's multiples of its step, labelled by kick_axis_tick_label (in A's
 * units), at font size FS. */
void kick_ticks_of_axis(struct kick_ticks *t, const struct kick_axis *a, double fs);
/* 1 when ticks at the N values V (a grid's) read well as they are: at
 * most 12 of them, all round numbers (kick_values_round). */
int kick_values_tickable(const double *v, int n);
/* Ticks at the N values V, labelled with the fewest significant digits
 * that tell them apart (kick_values_digits), at font size FS. */
void kick_ticks_at_values(struct kick_ticks *t, const double *v, int n, double fs);
/* The width of T's widest label, px. */
double kick_ticks_widest(const struct kick_ticks *t);
/* Grid lines at the ticks X (vertical) and Y (horizontal), zero a little
 * darker; NULL: none along that axis. */
void kick_plot_grid(struct kick_canvas *c, const struct kick_plot *p, const struct kick_ticks *x,
                    const struct kick_ticks *y);
/* The bottom axis line, and the left one when LEFT. */
void kick_plot_axes(struct kick_canvas *c, const struct kick_plot *p, int left);
/* Tick marks and labels T under the area (Y_AXIS 0) or left of it (1). */
void kick_plot_ticks(struct kick_canvas *c, const struct kick_plot *p, int y_axis,
                     const struct kick_ticks *t);
/* The axis labels (fitted into MAX_W px when > 0) and the legend. */
void kick_plot_labels(struct kick_canvas *c, const struct kick_plot *p, double max_w);

#endif
