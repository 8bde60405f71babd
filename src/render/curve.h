/* curve.h - a run's curves on a plot (plot.h): which quantity of a sample
 * a curve follows, its points between samples, and the curve drawn whole
 * or a piece at a time for frames that keep what they drew.
 */
#ifndef KICK_RENDER_CURVE_H
#define KICK_RENDER_CURVE_H

#include <stddef.h>

#include "render/canvas.h"
#include "render/plot.h"
#include "sim/trajectory.h"

/* Which quantity of a sample a curve follows. */
enum kick_curve {
    KICK_CURVE_PHASE1, /* (phi1, dphi1) */
    KICK_CURVE_PHASE2, /* (phi2, dphi2) */
    KICK_CURVE_ANGLE1, /* (t, phi1) */
    KICK_CURVE_ANGLE2, /* (t, phi2) */
    KICK_CURVE_LENGTH_A, /* (t, length of physical leg A, stance_leg 0) */
    KICK_CURVE_LENGTH_B, /* (t, length of physical leg B) */
    KICK_CURVE_FOOT      /* (t, the swing foot's height above the floor, foot_y) */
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

#endif
