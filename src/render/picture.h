/* picture.h - the picture kinds, one file each, and what they share.
 *
 * Each kind of picture of a run (scene.h's enum kick_view) is one file that
 * fills one constant struct kick_picture_kind, as each drive is one file
 * (model/drive.h): picture_walker.c, picture_phase.c, picture_angles.c
 * (with the legs' lengths under the angles), picture_slide.c,
 * picture_poster.c and picture_energy.c. scene.c builds the scene, keeps
 * the pictures kept between frames and lists the kinds in its one table;
 * picture.c holds what several kinds draw alike (the margins, a header, the
 * title bar, the plots' legend). Nothing outside render/ includes this.
 */
#ifndef KICK_RENDER_PICTURE_H
#define KICK_RENDER_PICTURE_H

#include <stddef.h>

#include "render/scene.h"
#include "render/text.h"

/* The kinds, listed in scene.c's table. */
extern const struct kick_picture_kind kick_picture_walker_kind; /* picture_walker.c */
extern const struct kick_picture_kind kick_picture_phase_kind;  /* picture_phase.c */
extern const struct kick_picture_kind kick_picture_angles_kind; /* picture_angles.c */
extern const struct kick_picture_kind kick_picture_slide_kind;  /* picture_slide.c */
extern const struct kick_picture_kind kick_picture_poster_kind; /* picture_poster.c */
extern const struct kick_picture_kind kick_picture_energy_kind; /* picture_energy.c */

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
/* The walker panels' readout size in the walker picture and the slide, and
 * each run's widest readout at it (kick_scene_init, once per scene). */
void kick_picture_readouts(struct kick_scene *sc);

/* The curves run RUN keeps in view V's kept picture (KICK_CURVES_PER_RUN:
 * phase phi2, phi1; angles phi2, phi1; lengths A, B), NULL for a still
 * (scene.c). */
struct kick_curve_state *kick_scene_curves(struct kick_scene *sc, enum kick_view v, size_t run);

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
/* Splits S into at most two lines that fit MAXW at PX (the second one may
 * still be too long: kick_text_fit shortens it). Returns the count. */
int kick_picture_wrap2(enum kick_face f, double px, const char *s, double maxw,
                       char out[2][300]);

/* ------------------------------------------------------------------ */
/* Drawing (picture.c)                                                 */

/* The plots' legend; in pictures that put it in the title bar (the
 * slide), none over the plots (V < 0: the whole legend, for that bar). */
const struct kick_legend_item *kick_picture_plot_legend(const struct kick_theme *th, int v,
                                                        size_t *n);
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
