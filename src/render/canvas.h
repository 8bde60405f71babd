/* canvas.h - anti-aliased 2D primitives in pixel coordinates, batched into
 * quads for gl.c. Pixel coordinates as in gl.h (y down).
 *
 * Lines have real width (round or butt caps); polylines are chains of
 * round-capped segments, so draw them in an opaque colour (mix a faint
 * colour with the background rather than lowering its alpha, or the joints
 * show). Everything is drawn in call order.
 */
#ifndef KICK_RENDER_CANVAS_H
#define KICK_RENDER_CANVAS_H

#include <stddef.h>
#include <stdint.h>

#include "render/gl.h"
#include "render/theme.h"

struct kick_canvas {
    int w, h;
    struct kick_vertex *v; /* 4 per quad */
    size_t nquads, cap;
    int clip[4];           /* current clip (w <= 0: none) */
    char err[256];         /* first problem met while drawing ("" if none) */
    size_t stat_quads, stat_draws; /* since begin: quads and draw calls sent */
};

enum kick_cap { KICK_CAP_ROUND, KICK_CAP_BUTT };

/* Starts a W x H picture cleared to BG. 0 or -1 (message in c->err). */
int kick_canvas_begin(struct kick_canvas *c, int w, int h, struct kick_color bg);
/* Starts drawing into layer ID (see gl.h), cleared to BG when CLEAR. */
int kick_canvas_begin_layer(struct kick_canvas *c, int id, int w, int h, int clear,
                            struct kick_color bg);
/* Starts a W x H picture as a copy of layer ID. */
int kick_canvas_begin_from_layer(struct kick_canvas *c, int id, int w, int h);

/* Draws what is pending and reads the picture back as RGBA (4*w*h bytes). */
void kick_canvas_end(struct kick_canvas *c, uint8_t *rgba);
void kick_canvas_flush(struct kick_canvas *c);
void kick_canvas_free(struct kick_canvas *c);

/* A whole still: begins a W x H canvas on BG, lets DRAW paint it (0, or -1
 * with a message in ERR), reads it back into RGBA (4*w*h bytes) and frees
 * the canvas. 0, or -1 with DRAW's or the canvas's message in ERR. */
typedef int (*kick_canvas_draw_fn)(struct kick_canvas *c, const void *ctx, char *err,
                                   size_t errlen);
int kick_canvas_paint(int w, int h, struct kick_color bg, kick_canvas_draw_fn draw,
                      const void *ctx, uint8_t *rgba, char *err, size_t errlen);

void kick_canvas_clip(struct kick_canvas *c, double x, double y, double w, double h);
void kick_canvas_unclip(struct kick_canvas *c);

void kick_canvas_line(struct kick_canvas *c, double x0, double y0, double x1, double y1,
                      double width, enum kick_cap cap, struct kick_color col);
void kick_canvas_polyline(struct kick_canvas *c, const double *xy, size_t n, double width,
                          struct kick_color col);
/* A dashed line; dash and gap lengths in px (dashes have round caps). */
void kick_canvas_dashed(struct kick_canvas *c, double x0, double y0, double x1, double y1,
                        double width, double dash, double gap, struct kick_color col);
void kick_canvas_disc(struct kick_canvas *c, double x, double y, double r, struct kick_color col);
void kick_canvas_ring(struct kick_canvas *c, double x, double y, double r, double thickness,
                      struct kick_color col);
/* A flat quad (corners XY[0..7] in order), no anti-aliasing: cheap for
 * large areas whose edges something else covers. */
void kick_canvas_quad_flat(struct kick_canvas *c, const double xy[8], struct kick_color col);
/* Axis-aligned box, corners rounded by RADIUS (0: square). */
void kick_canvas_rect(struct kick_canvas *c, double x, double y, double w, double h,
                      double radius, struct kick_color col);
void kick_canvas_rect_outline(struct kick_canvas *c, double x, double y, double w, double h,
                              double radius, double thickness, struct kick_color col);
/* A box centred at (CX, CY), half extents HX along (DX, DY) (a unit vector) and
 * HY across it. */
void kick_canvas_box(struct kick_canvas *c, double cx, double cy, double dx, double dy,
                     double hx, double hy, double radius, double stroke, struct kick_color col);
/* A textured quad from the glyph atlas (x0,y0 top-left; atlas coordinates 0..1). */
void kick_canvas_glyph(struct kick_canvas *c, double x0, double y0, double x1, double y1,
                       double u0, double v0, double u1, double v1, struct kick_color col);

#endif
