/* picture.h - what the picture kinds (picture_*.c, scene.h) share: the
 * panels the slide and the poster put together from the one-run kinds, and
 * what several kinds lay out and draw alike (picture.c: the margins, a
 * header, the title bar, the plots' legend). Only the kinds' files include
 * it; scene.c reaches the kinds through their entries in scene.h, so the
 * kinds sit above the scene and nothing below includes them.
 */
#ifndef KICK_RENDER_PICTURE_H
#define KICK_RENDER_PICTURE_H

#include <stddef.h>

#include "render/scene.h"
#include "render/text.h"

/* The panels the slide and the poster put together from the one-run kinds,
 * drawn for run RUN in view V at FRAME in pass PASS. The walker panel
 * (WITH_NAME: the run's name and label lead its readout) has what stays
 * (the ground, the legend) in KICK_PASS_STATIC and the rest in every other
 * pass but KICK_PASS_COMMIT, which it has no part in. */
void kick_picture_walker_panel(struct kick_canvas *c, const struct kick_scene *sc,
                               enum kick_view v, size_t run, size_t frame, int with_name,
                               enum kick_pass pass);
void kick_picture_phase_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                              size_t run, size_t frame, enum kick_pass pass);
void kick_picture_angles_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                               size_t run, size_t frame, enum kick_pass pass);

/* ------------------------------------------------------------------ */
/* Layout (picture.c)                                                  */

/* Sizes every layout shares: the margin, the title bar's and a header's height. */
struct kick_margins {
    double s, W, H, m, gap, title_h, head_h;
};
struct kick_margins kick_picture_margins(const struct kick_scene *sc);
/* A header line over one panel: the walker's reaches the picture's edges. */
struct kick_rect kick_picture_single_panel(const struct kick_scene *sc, struct kick_layout *L,
                                           int edge);
/* A still's page: the title bar, the summary line, a band across the page
 * (FRAC of the height left) over two panels side by side. */
void kick_picture_still_layout(const struct kick_scene *sc, struct kick_layout *L, double frac,
                               struct kick_rect *band, struct kick_rect *left,
                               struct kick_rect *right);

/* ------------------------------------------------------------------ */
/* Samples and words (picture.c)                                       */

/* Index of the first of the N samples S with t >= T. */
size_t kick_picture_first_at(const struct kick_sample *s, size_t n, double t);
/* Index of the last sample with t <= T (0 if none). */
size_t kick_picture_last_at(const struct kick_sample *s, size_t n, double t);
/* 1 when some strike of TR has a push-off. */
int kick_picture_has_push(const struct kick_trajectory *tr);
/* Run RUN's name ("run" when it has none). */
const char *kick_picture_run_name(const struct kick_scene *sc, size_t run);
/* The time axis' label, "t (s)" in run RUN's units. */
void kick_picture_time_label(const struct kick_scene *sc, size_t run, char *buf, size_t n);
/* V with DEC decimals and a real minus sign. */
void kick_picture_number(char *buf, size_t n, double v, int dec);
/* Run RUN's reason in its labels' units, first letter up (the simulator
 * writes whole sentences). */
void kick_picture_reason(const struct kick_scene *sc, size_t run, char *buf, size_t n);

/* ------------------------------------------------------------------ */
/* Drawing (picture.c)                                                 */

/* The plots' legend; in pictures that put it in the title bar (the
 * slide), none over the plots (V < 0: the whole legend, for that bar). */
const struct kick_legend_item *kick_picture_plot_legend(const struct kick_theme *th, int v,
                                                        size_t *n);
/* The colour of physical leg LEG's kick band over the background, and the
 * legend of the bands drawn for run RUN (RUN < 0: any run of the scene),
 * up to MAX items in IT; the count returned (picture_angles.c). */
struct kick_color kick_picture_kick_band(const struct kick_theme *th, int leg);
size_t kick_picture_kick_legend(const struct kick_scene *sc, long run,
                                struct kick_legend_item *it, size_t max);
/* The state of sample S on plot P: a dot of radius R on each of the curves
 * K (swing leg, then stance leg), edged in the background. */
void kick_picture_state_dots(struct kick_canvas *c, const struct kick_plot *p,
                             const struct kick_theme *th, const struct kick_sample *s,
                             const enum kick_curve k[2], double r);
/* Dashed verticals at the heel strikes over plot P. */
void kick_picture_strike_lines(struct kick_canvas *c, const struct kick_scene *sc,
                               const struct kick_trajectory *tr, const struct kick_plot *p);
/* A header line H: LEFT in bold, RIGHT muted at its end when there is room. */
void kick_picture_header(struct kick_canvas *c, const struct kick_scene *sc,
                         const struct kick_rect *h, const char *left, const char *right);
/* Title bar: the lesson's title, then on the right either a note (RIGHT)
 * or, on slides, the legend of every panel (LEGEND 1). */
void kick_picture_title(struct kick_canvas *c, const struct kick_scene *sc,
                        const struct kick_rect *t, const char *right, int legend);

/* A panel of view V for run RUN at FRAME in pass PASS. */
typedef void (*kick_panel_fn)(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                              size_t run, size_t frame, enum kick_pass pass);
/* A one-panel picture of one run: its header ("WHAT · run"), then the panel. */
void kick_picture_one_panel(struct kick_canvas *c, struct kick_scene *sc, enum kick_view v,
                            const char *what, kick_panel_fn panel, size_t run, size_t frame,
                            enum kick_pass pass);

#endif
