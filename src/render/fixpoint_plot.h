/* fixpoint_plot.h - the picture of a periodic gait (fixpoint.png), drawn
 * from a plain description (struct kick_gait_figure). Nothing here
 * knows how the gait was found: the caller (figure/fixpoint_figure.c for
 * `kick fixpoint`) simulates and labels; this draws three panels side by
 * side under a title bar:
 *
 *   eigenvalues  the eigenvalues of the stride map's Jacobian in the
 *                complex plane with the unit circle (equal scales, so the
 *                circle is round): inside it a perturbation dies out;
 *   return map   a cobweb of one post-strike value: the points
 *                (v_k, v_k+1) of successive strides from a perturbed start,
 *                joined by the staircase v_k -> v_k+1 -> v_k+1 on the
 *                diagonal, the diagonal v_k+1 = v_k and the gait's value
 *                on it;
 *   orbit        one step on the gait in the phase plane: (phi1, dphi1) of
 *                the stance leg and (phi2, dphi2) of the swing leg, the heel
 *                strike's jump dashed.
 *
 * Needs the renderer: kick_fixpoint_plot_png initialises it when
 * kick_render_init has not been called (and shuts it down again); the
 * others need kick_render_init first (they measure text).
 */
#ifndef KICK_RENDER_FIXPOINT_PLOT_H
#define KICK_RENDER_FIXPOINT_PLOT_H

#include <stddef.h>
#include <stdint.h>

#include "render/plot.h"
#include "sim/trajectory.h"

#define KICK_FIXPOINT_FIGURE_MAX_EIG 8 /* eigenvalues drawn */

/* Everything fixpoint.png shows. Pointers are the caller's and must live
 * while the figure is drawn. */
struct kick_gait_figure {
    int w, h;                   /* px, 16..8192 */
    int compression;            /* PNG zlib level 0..9 */
    const char *title;          /* the title bar (NULL or "": "kick fixpoint") */
    const char *subtitle;       /* the line under it */

    size_t n_eig;               /* eigenvalues, at most KICK_FIXPOINT_FIGURE_MAX_EIG */
    double eig_re[KICK_FIXPOINT_FIGURE_MAX_EIG]; /* real parts */
    double eig_im[KICK_FIXPOINT_FIGURE_MAX_EIG]; /* imaginary parts */
    const char *eig_note;       /* under the panel ("largest |λ| = 0.59 < 1: stable") */

    size_t n_returns;           /* values v_0..v_{n-1} (n >= 2 for a cobweb) */
    const double *returns;      /* successive post-strike values, v_0 the perturbed start */
    double fixed;               /* the gait's value (NaN: none drawn) */
    const char *return_label;   /* the value's name ("φ̇1"); the axes say "φ̇1 after strike
                                   k (rad/s)" and "... after strike k + 1 (rad/s)" */
    const char *return_unit;    /* its unit ("rad/s"; NULL or "": none) */
    double return_size;         /* how much of the values one unit of the labels is (0: 1) */
    const char *return_note;    /* under the panel ("from the gait with φ̇1 + 5 %: 12 strides") */

    const struct kick_sample *orbit; /* one step on the gait, the strike's two samples last */
    size_t n_orbit;
    const char *orbit_xlabel, *orbit_ylabel; /* "angle (rad)", "rate (rad/s)" */
    double orbit_rate_size;     /* rad/s per unit of the rate labels (0: 1) */
    const char *orbit_note;     /* under the panel ("one step: 0.71 s, 0.28 m") */
};

/* Where things are, so tests can find the pixel a value lands on:
 * kick_plot_project(&eig, re, im, ...), (&ret, v_k, v_k+1, ...),
 * (&orbit, phi, dphi, ...). */
struct kick_fixpoint_plot_layout {
    int w, h;                   /* px */
    double s;                   /* picture scale */
    struct kick_plot eig, ret, orbit; /* the three panels' axes */
};

/* The layout of F's picture. 0, or -1 with a message (nothing to draw). */
int kick_fixpoint_plot_layout(const struct kick_gait_figure *f,
                              struct kick_fixpoint_plot_layout *L, char *err, size_t errlen);

/* The picture into RGBA memory (4 * w * h bytes, rows top first). 0, or -1
 * with a message. */
int kick_fixpoint_plot_render(const struct kick_gait_figure *f, uint8_t *rgba, char *err,
                              size_t errlen);

/* Draws DIR/fixpoint.png. 0, or -1 with a message. */
int kick_fixpoint_plot_png(const struct kick_gait_figure *f, const char *dir, char *err,
                           size_t errlen);

/* The colours of the marks, for tests: eigenvalues and the return map's
 * points, the unit circle, the gait's value. */
struct kick_color kick_fixpoint_plot_point_color(void);
struct kick_color kick_fixpoint_plot_circle_color(void);

#endif
