/* walker.h - the stick figure, the floor and what the walker leaves on it.
 *
 * World points are in the floor frame of trajectory.h (x along the floor,
 * forward +x; y up from the floor). The view puts forward to the right and
 * tilts the floor by the slope (downhill to the right). Pixel coordinates
 * as in gl.h (y down).
 */
#ifndef KICK_RENDER_WALKER_H
#define KICK_RENDER_WALKER_H

#include "sim/params.h"
#include "render/canvas.h"
#include "render/plot.h"
#include "render/theme.h"
#include "sim/trajectory.h"

struct kick_walker_view {
    struct kick_rect r; /* panel (drawing is clipped to it) */
    double scale;       /* px per m */
    double slope;       /* rad, gamma */
    double cam_u;       /* m: the floor coordinate x (forward) drawn at the anchor */
    double ax, ay;      /* px: the anchor, where floor point cam_u appears */
    const char *length_unit; /* the floor labels' unit: "m", or "l" in scaled units */
    double length_size;      /* m in one of it (0: 1) */
};

/* World (x, y) in the floor frame to pixel coordinates. */
void kick_walker_project(const struct kick_walker_view *v, double x, double y, double *px,
                         double *py);

/* The ground below the floor line (it does not move with the camera: a
 * picture kept between frames can hold it). */
void kick_walker_ground(struct kick_canvas *c, const struct kick_walker_view *v,
                        const struct kick_theme *th);

/* The floor as a line over the ground, tick marks every 0.1 of the
 * length unit (labelled at every whole one when LABELS), footprints of the heel strikes up to
 * time T (and of the first stance foot). */
/* The floor's label at WHOLE units of length from the start ("\u22122 m",
 * "3 l"; UNIT NULL: metres). */
void kick_walker_floor_label(char *buf, size_t n, long whole, const char *unit);

void kick_walker_floor(struct kick_canvas *c, const struct kick_walker_view *v,
                       const struct kick_theme *th, double s, const struct kick_trajectory *tr,
                       double t, int labels);

/* The hip's path over samples FROM..TO, fading out toward FROM (fade: 1), or
 * in a constant colour (fade: 0). */
void kick_walker_trail(struct kick_canvas *c, const struct kick_walker_view *v,
                       const struct kick_theme *th, double s, const struct kick_sample *smp,
                       size_t from, size_t to, int fade);

struct kick_pose_style {
    double mass_max;   /* kg: the heaviest mass drawn (the largest disc) */
    double l_ref;      /* m: leg length the disc sizes refer to */
    double faint;      /* 0: full colour, toward 1: mixed into the background */
    int mark_actuated; /* glow under a leg while it extends */
};

/* Radius in px of the disc for MASS. */
double kick_walker_disc_radius(const struct kick_walker_view *v, const struct kick_theme *th,
                               double s, const struct kick_pose_style *ps, double mass);

/* Both legs, feet and hip of one sample. Each physical leg keeps its own
 * colour through every strike (theme leg_a for leg 0, leg_b for leg 1), drawn
 * over a background edge so two legs at a small angle stay two lines; a
 * ring around the stance foot says which one stands. */
void kick_walker_pose(struct kick_canvas *c, const struct kick_walker_view *v,
                      const struct kick_theme *th, double s, const struct kick_model *m,
                      const struct kick_sample *smp, const struct kick_pose_style *ps);

/* An arrow from (X0, Y0) to (X1, Y1), px, its head at the end. */
void kick_walker_arrow(struct kick_canvas *c, double x0, double y0, double x1, double y1,
                       double width, struct kick_color col);

/* An arc of radius R around (CX, CY) from angle A0 to A1 (rad, screen
 * angles: 0 right, pi/2 down), with arrow heads at both ends pointing away
 * from the middle when OPENING, toward it otherwise. */
void kick_walker_arc(struct kick_canvas *c, double cx, double cy, double r, double a0, double a1,
                     int opening, double width, struct kick_color col);

#endif
