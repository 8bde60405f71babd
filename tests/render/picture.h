/* picture.h - what the figure tests (test_fixpoint_plot.c, test_sweep_plot.c)
 * share: a PNG read back as RGB, its pixels by position and colour, and the
 * renderer started once for the group (gl_group.h). Included by one test
 * file each. */
#ifndef KICK_TESTS_RENDER_PICTURE_H
#define KICK_TESTS_RENDER_PICTURE_H

#include <ftw.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "media/png.h"
#include "render/render.h"
#include "render/theme.h"

#include "gl_group.h"

struct picture {
    int w, h;
    uint8_t *rgb;
};

/* The pixel at (X, Y), clamped to the picture. */
static inline const uint8_t *at(const struct picture *p, double x, double y)
{
    int i = (int)floor(x), j = (int)floor(y);
    i = i < 0 ? 0 : (i >= p->w ? p->w - 1 : i);
    j = j < 0 ? 0 : (j >= p->h ? p->h - 1 : j);
    return p->rgb + ((size_t)j * p->w + i) * 3;
}

static inline int near_color(const uint8_t *px, struct kick_color c, int tol)
{
    return abs(px[0] - c.r) <= tol && abs(px[1] - c.g) <= tol && abs(px[2] - c.b) <= tol;
}

/* The pixel within one pixel of (X, Y) nearest in colour to C: edges of
 * thin anti-aliased lines fall between pixels. */
static inline const uint8_t *closest(const struct picture *p, double x, double y,
                                     struct kick_color c)
{
    const uint8_t *best = at(p, x, y);
    int bd = 1 << 30;
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            const uint8_t *q = at(p, x + dx, y + dy);
            const int d = abs(q[0] - c.r) + abs(q[1] - c.g) + abs(q[2] - c.b);
            if (d < bd) {
                bd = d;
                best = q;
            }
        }
    return best;
}

static inline int rm_entry(const char *path, const struct stat *st, int flag, struct FTW *f)
{
    (void)st;
    (void)flag;
    (void)f;
    return remove(path);
}

/* Reads DIR/FILE into PIC, then removes DIR (kept, and said so, with
 * KICK_TEST_KEEP set). */
static inline void read_back(const char *dir, const char *file, struct picture *pic)
{
    char err[512], path[256];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    if (kick_png_read(path, &pic->rgb, &pic->w, &pic->h, err, sizeof err))
        fail_msg("kick_png_read: %s", err);
    if (!getenv("KICK_TEST_KEEP"))
        nftw(dir, rm_entry, 8, FTW_DEPTH | FTW_PHYS);
    else
        fprintf(stderr, "kept %s\n", path);
}

#endif
