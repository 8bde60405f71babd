/* text.h - text through FreeType with one glyph atlas.
 *
 * The font is found through fontconfig ("DejaVu Sans", regular and bold).
 * Each glyph is rasterised once per pixel size, the first time it is used,
 * into the atlas texture; a string is then a run of textured quads. UTF-8 in;
 * U+0307 (combining dot above) is centred over the glyph before it, so
 * "φ\u0307" is phi-dot. Positions are pixel coordinates, y down.
 */
#ifndef KICK_RENDER_TEXT_H
#define KICK_RENDER_TEXT_H

#include "render/canvas.h"

enum kick_face { KICK_FACE_REGULAR, KICK_FACE_BOLD, KICK_FACE_COUNT };
enum kick_halign { KICK_LEFT, KICK_CENTER, KICK_RIGHT };
enum kick_valign {
    KICK_BASELINE, /* y is the baseline */
    KICK_TOP,      /* y is the top of the line (the font's ascender) */
    KICK_MIDDLE,   /* y is half the cap height above the baseline */
    KICK_BOTTOM    /* y is the bottom of the line (the font's descender) */
};

/* What a string covered: its ink (union of its glyphs' bitmaps, px) and the
 * pen's advance. An empty ink box has x1 <= x0. */
struct kick_text_box {
    double x0, y0, x1, y1;
    double advance;
};

/* Needs kick_gl_init first. 0, or -1 with a message. */
int kick_text_init(char *err, size_t errlen);
void kick_text_shutdown(void);

double kick_text_width(enum kick_face face, double px, const char *s);
/* Ascender, descender (positive, below the baseline) and cap height, px. */
void kick_text_metrics(enum kick_face face, double px, double *ascent, double *descent,
                       double *cap);
/* Height of one line of text: ascender plus descender, px. */
double kick_text_line_height(enum kick_face face, double px);
/* Draws S. BOX (may be NULL) gets what was covered. */
void kick_text_draw(struct kick_canvas *c, enum kick_face face, double px, double x, double y,
                    enum kick_halign ha, enum kick_valign va, struct kick_color col,
                    const char *s, struct kick_text_box *box);

/* Decodes one UTF-8 code point at *S and advances it (bad bytes: U+FFFD). */
unsigned kick_utf8_next(const char **s);

/* The size, from PX down to 60 % of it a pixel at a time, at which S fits
 * in MAXW (the smallest one if it never fits). */
double kick_text_fit_size(enum kick_face f, double px, const char *s, double maxw);

/* S drawn at most MAXW wide: shrunk to kick_text_fit_size, then cut with an
 * ellipsis (at a code point) if it still does not fit. */
void kick_text_fit(struct kick_canvas *c, enum kick_face f, double px, double x, double y,
                   enum kick_halign ha, enum kick_valign va, struct kick_color col,
                   const char *s, double maxw);

#endif
