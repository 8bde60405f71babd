/* png.h - PNG files through libpng: the writer the frame encoders use and a
 * reader for tests and tools.
 *
 * Pixels are 8-bit RGB or RGBA (CHANNELS 3 or 4; the alpha byte is not
 * written: the files are RGB), rows top first, `stride` bytes apart. Files
 * carry no time stamp or other varying chunk: the same pixels give the same
 * bytes.
 * Part of the media library (it needs libpng), linked only into the renderer;
 * the core builds without it.
 */
#ifndef KICK_MEDIA_PNG_H
#define KICK_MEDIA_PNG_H

#include <stddef.h>
#include <stdint.h>

/* Row filters (PNG's own; NONE and SUB are the fast ones for flat pictures). */
enum kick_png_filter {
    KICK_PNG_FILTER_NONE,
    KICK_PNG_FILTER_SUB,
    KICK_PNG_FILTER_UP,
    KICK_PNG_FILTER_PAETH,
    KICK_PNG_FILTER_ALL /* libpng's adaptive choice per row (slow) */
};

/* The filter the frame writers use unless told otherwise. Measured on five
 * 1080p frames of the lessons (slides and a poster; bytes a frame, ms a
 * frame on one core) with zlib's default strategy:
 *            level 1        level 3        level 4        level 6
 *   NONE   220 kB 13.5    210 kB 13.1    192 kB 21.5    183 kB 28.3
 *   SUB    263 kB 14.8    254 kB 15.5    235 kB 23.8    230 kB 29.3
 *   UP     204 kB 13.7    194 kB 14.8    175 kB 23.7    168 kB 28.5
 *   PAETH  212 kB 20.9    203 kB 21.8    183 kB 30.4    177 kB 35.4
 *   all    200 kB 39.5    190 kB 39.1    169 kB 47.8    163 kB 52.7
 * (Z_FILTERED is no better, Z_RLE 10-120 % bigger.) UP wins at every level:
 * rows of a slide repeat the row above (white, the floor, vertical lines).
 * An indexed PNG would be lossy: the anti-aliased frames have 2,000-6,000
 * colours.
 * zlib's deflate itself is most of that time (12.7 ms of lesson 4's slide
 * frame at level 1, UP; libdeflate, tried, is no faster here). ISA-L's
 * igzip compresses the same rows in 2.4 ms, 6 % bigger than zlib's level 3
 * (290 against 274 kB): in a build with it (KICK_HAVE_ISAL) levels 1-3 with
 * NONE or UP go through it (level 1: igzip's level 1, 2 and 3: its level 2,
 * no smaller at its level 3 and five times slower), and a frame takes 5.6
 * ms instead of 16. Level 3 is the default (render.compression); 4-9 are
 * zlib's, smaller and three to ten times slower. */
#define KICK_PNG_DEFAULT_FILTER KICK_PNG_FILTER_UP

/* Writes PATH (created or truncated). LEVEL 0..9 (clamped): 0 stored, 1-3
 * fast (ISA-L where built with it, above), 4-9 zlib's.
 * 0 on success, -1 with a message in ERR. Thread-safe. */
int kick_png_write(const char *path, const uint8_t *pixels, int w, int h, int channels,
                   size_t stride, int level, enum kick_png_filter filter, char *err,
                   size_t errlen);

/* Reads any 8-bit PNG into freshly allocated RGB (alpha dropped, palette and
 * grey expanded), rows top first, 3*w bytes apart. Free *rgb with free(). */
int kick_png_read(const char *path, uint8_t **rgb, int *w, int *h, char *err, size_t errlen);

#endif
