/* plot.h - axes with "nice" ticks, legends and data curves, for the phase
 * portrait and the angle plot. Pixel coordinates as in gl.h (y down).
 */
#ifndef KICK_RENDER_PLOT_H
#define KICK_RENDER_PLOT_H

#include <stddef.h>
#include <stdint.h>

#include "render/canvas.h"
#include "render/theme.h"
#include "sim/trajectory.h"

struct kick_rect {
    double x, y, w, h;
};
/* A rectangle at X, Y at least 1 px wide and high (a layout's parts never vanish). */
struct kick_rect kick_rect_at(double x, double y, double w, double h);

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
    int style; /* 0 line, 1 dashed line, 2 dot, 3 glow (wide faint line), 4 ring, 5 arrow */
};

/* Width of a one-row legend at the theme's legend size, and the legend
 * drawn with its right end at X_RIGHT, centred on Y_MID. */
double kick_legend_width(const struct kick_legend_item *items, size_t n,
                         const struct kick_theme *th, double s);
void kick_legend_draw(struct kick_canvas *c, const struct kick_legend_item *items, size_t n,
                      const struct kick_theme *th, double s, double x_right, double y_mid);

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

/* Which quantity of a sample a curve follows. */
enum kick_curve {
    KICK_CURVE_PHASE1, /* (phi1, dphi1) */
    KICK_CURVE_PHASE2, /* (phi2, dphi2) */
    KICK_CURVE_ANGLE1, /* (t, phi1) */
    KICK_CURVE_ANGLE2, /* (t, phi2) */
    KICK_CURVE_LENGTH_A, /* (t, length of physical leg A, stance_leg 0) */
    KICK_CURVE_LENGTH_B  /* (t, length of physical leg B) */
};
void kick_curve_point(enum kick_curve k, const struct kick_sample *s, double *x, double *y);
/* The point of curve K a fraction F (0..1) of the way from sample I to
 * I + 1 of the N samples S: a cubic Hermite through both with the samples'
 * rates as tangents (for the phase portrait, the second derivative comes
 * from the neighbouring samples). Sparse samples still draw smooth curves. */
void kick_curve_eval(enum kick_curve k, const struct kick_sample *s, size_t n, size_t i, double f,
                     double *x, double *y);

/* A curve drawn a piece at a time: finished segments go wherever the
 * canvas draws when kick_curve_advance runs (a layer kept between frames),
 * the unfinished end is drawn by kick_curve_tail (on each frame). The
 * segments are the same however the samples are handed over, so a curve
 * advanced frame by frame looks exactly like one drawn in one go. */
#define KICK_CURVE_RUN 128
struct kick_curve_state {
    size_t next; /* the next sample to take */
    int n;       /* points in the run; x[0], y[0] is the last point drawn to */
    double x[KICK_CURVE_RUN], y[KICK_CURVE_RUN];
};
void kick_curve_begin(struct kick_curve_state *st, size_t from);
/* Takes samples up to TO (inclusive), drawing the finished segments and
 * heel strikes (dashed jumps in STRIKE_COL, none when its alpha is 0). */
void kick_curve_advance(struct kick_canvas *c, const struct kick_plot *p, enum kick_curve k,
                        const struct kick_sample *s, size_t n, struct kick_curve_state *st,
                        size_t to, double width, struct kick_color col,
                        struct kick_color strike_col);
/* Draws the unfinished end of the curve. */
void kick_curve_tail(struct kick_canvas *c, const struct kick_plot *p,
                     const struct kick_curve_state *st, double width, struct kick_color col);

/* Draws samples FROM..TO (inclusive, of N) of a curve as a solid line, heel
 * strikes (two samples at one t) as dashed jumps in STRIKE_COL (skipped when
 * its alpha is 0). Runs of points within 0.2 px of a chord become one segment
 * (a smooth curve needs few quads). Clipped to the area. */
void kick_plot_curve(struct kick_canvas *c, const struct kick_plot *p, enum kick_curve k,
                     const struct kick_sample *s, size_t n, size_t from, size_t to, double width,
                     struct kick_color col, struct kick_color strike_col);

/* Fills RGBA (4 * w * h bytes, rows top first) with the picture DESC
 * describes: 0, or -1 with a message. */
typedef int (*kick_plot_render_fn)(const void *desc, uint8_t *rgba, char *err, size_t errlen);

/* Renders the W x H figure DESC with RENDER and writes it to DIR/NAME as a
 * PNG at zlib level COMPRESSION: the one render-to-file path of the
 * analysis pictures (fixpoint.png, sweep.png). Opens the GL context for the
 * call (and shuts it down again) when kick_render_init has not been called.
 * A failed render writes nothing. 0, or -1 with a message. */
int kick_plot_png(kick_plot_render_fn render, const void *desc, int w, int h, int compression,
                  const char *dir, const char *name, char *err, size_t errlen);

#endif
