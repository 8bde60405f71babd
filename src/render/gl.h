/* gl.h - drawing through the process's one GL context (gl_context.h says
 * what a platform provides: OSMesa's, gl_osmesa.c, today), into off-screen
 * targets of its own.
 *
 * Everything is drawn as quads of one vertex format through one shader:
 * each quad carries its own signed-distance shape (a rounded box in the
 * quad's local frame), and the fragment shader turns the distance into
 * pixel coverage, so every edge is anti-aliased analytically without a
 * multisampled buffer (4x MSAA costs ~13 ms a 1080p frame on llvmpipe just to
 * resolve; see the benchmark). Text quads sample the glyph atlas instead.
 * An optional MSAA target (theme-free, KICK_MSAA=N in the environment) is
 * kept for comparison.
 *
 * Pixel coordinates: x right, y DOWN, (0,0) the top-left corner of the
 * picture; pixel (i, j) covers [i, i+1) x [j, j+1).
 */
#ifndef KICK_RENDER_GL_H
#define KICK_RENDER_GL_H

#include <stddef.h>
#include <stdint.h>

struct kick_vertex {
    float x, y;       /* px */
    float u, v;       /* shape: px in the quad's local frame; text: atlas coordinates 0..1 */
    float hx, hy;     /* shape: half extents of the box, px */
    float radius;     /* shape: corner radius, px (hx = hy = radius: a disc) */
    float stroke;     /* shape: > 0 draws only a band this many px inside the edge;
                         -1: text; -2: flat (full coverage, no anti-aliasing) */
    uint8_t rgba[4];
};

int kick_gl_init(char *err, size_t errlen);
void kick_gl_shutdown(void);
int kick_gl_ready(void);

/* Makes a W x H target current (reallocated only when the size changes) and
 * clears it to RGB. */
int kick_gl_begin(int w, int h, const uint8_t rgb[3], char *err, size_t errlen);
/* Layers: pictures kept between frames (what does not change, or only
 * grows, is drawn into a layer once; each frame starts as a copy of it).
 * A layer is W x H; ids are > 0. */
int kick_gl_layer_new(int w, int h, char *err, size_t errlen);
void kick_gl_layer_free(int id);
/* Makes layer ID the target, cleared to RGB unless RGB is NULL. */
int kick_gl_begin_layer(int id, const uint8_t *rgb, char *err, size_t errlen);
/* Makes the W x H frame target current, starting as a copy of layer ID. */
int kick_gl_begin_from_layer(int id, int w, int h, char *err, size_t errlen);

/* Draws NQUADS quads (4 vertices each, in order). */
void kick_gl_draw(const struct kick_vertex *v, size_t nquads);
/* Blending on (the default) or off (opaque writes, faster for large fills). */
void kick_gl_blend(int on);
/* Limits drawing to a rectangle in pixel coordinates (w <= 0: no limit). */
void kick_gl_clip(int x, int y, int w, int h);
/* Reads the finished picture as RGBA (alpha 255), rows top first, 4*w bytes
 * apart (RGBA is llvmpipe's own layout: a plain copy, where RGB converts). */
void kick_gl_read(uint8_t *rgba);

/* The glyph atlas: one single-channel texture. */
int kick_gl_atlas_size(void);
void kick_gl_atlas_upload(int x, int y, int w, int h, const uint8_t *pixels);

#endif
