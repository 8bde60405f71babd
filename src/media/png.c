/* png.c - PNG writer and reader on libpng (see png.h). */
#include "media/png.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kick_config.h"
#if KICK_HAVE_ISAL
#include <isa-l/igzip_lib.h>
#include <pthread.h>
#include <stdint.h>
#include <sys/mman.h>

#include "media/clones.h"
#endif

struct png_ctx {
    char *err;
    size_t errlen;
};

static void on_error(png_structp png, png_const_charp msg)
{
    struct png_ctx *c = png_get_error_ptr(png);
    if (c && c->err && c->errlen)
        snprintf(c->err, c->errlen, "libpng: %s", msg);
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg; /* warnings (e.g. about profiles) are not worth a line per frame */
}

static int filter_flags(enum kick_png_filter f)
{
    switch (f) {
    case KICK_PNG_FILTER_NONE: return PNG_FILTER_NONE;
    case KICK_PNG_FILTER_SUB: return PNG_FILTER_SUB;
    case KICK_PNG_FILTER_UP: return PNG_FILTER_UP;
    case KICK_PNG_FILTER_PAETH: return PNG_FILTER_PAETH;
    case KICK_PNG_FILTER_ALL: break;
    }
    return PNG_ALL_FILTERS;
}

struct write_args {
    const uint8_t *rgb;
    int w, h, channels, level;
    size_t stride;
    enum kick_png_filter filter;
};

/* The libpng part, alone in its function so that setjmp has nothing of
 * ours to clobber. 0, or -1 (message already in the context). */
static int encode(png_structp png, png_infop info, FILE *f, const struct write_args *a)
{
    if (setjmp(png_jmpbuf(png)))
        return -1;
    png_init_io(png, f);
    png_set_compression_level(png, a->level);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, filter_flags(a->filter));
    png_set_IHDR(png, info, (png_uint_32)a->w, (png_uint_32)a->h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
    png_write_info(png, info);
    if (a->channels == 4)
        png_set_filler(png, 0, PNG_FILLER_AFTER); /* drop the 4th byte of each pixel */
    for (int y = 0; y < a->h; y++)
        png_write_row(png, (png_const_bytep)(a->rgb + (size_t)y * a->stride));
    png_write_end(png, info);
    return 0;
}

#if KICK_HAVE_ISAL
/* ISA-L's igzip in place of zlib (png.h says when): the rows are filtered
 * here (NONE or UP, the alpha byte dropped), compressed as one zlib stream
 * in blocks of rows, and handed to libpng as IDAT chunks, so libpng still
 * writes the signature, the header and every chunk's CRC. */
#define FAST_ROWS 64          /* rows filtered and compressed at a time */
#define FAST_OUT (256u << 10) /* bytes of an IDAT chunk */

/* One row of W pixels of CH bytes as RGB into OUT, less ABOVE's bytes
 * (NULL: none). Plain loops, vectorised once CH is a constant. */
static inline __attribute__((always_inline)) void pack_row(const uint8_t *restrict cur,
                                                           const uint8_t *restrict above,
                                                           const int ch, int w,
                                                           uint8_t *restrict out)
{
    if (ch == 3 && !above) {
        memcpy(out, cur, (size_t)3 * w);
    } else if (above) {
        for (int x = 0; x < w; x++)
            for (int k = 0; k < 3; k++)
                out[3 * x + k] = (uint8_t)(cur[ch * x + k] - above[ch * x + k]);
    } else {
        for (int x = 0; x < w; x++)
            for (int k = 0; k < 3; k++)
                out[3 * x + k] = cur[ch * x + k];
    }
}

/* Row Y of A as PNG filters it into OUT: the filter byte, then the row's
 * 3 w bytes of RGB (an RGBA source's fourth byte dropped), for UP each less
 * the byte above it (modulo 256; the first row has zeros above it). */
KICK_CLONES static void filter_row(const struct write_args *a, int y, uint8_t *out)
{
    const int up = a->filter == KICK_PNG_FILTER_UP;
    out[0] = up ? 2 : 0; /* PNG's filter types: 0 none, 2 up */
    const uint8_t *cur = a->rgb + (size_t)y * a->stride;
    const uint8_t *above = up && y > 0 ? cur - a->stride : NULL;
    if (a->channels == 4)
        pack_row(cur, above, 4, a->w, out + 1);
    else
        pack_row(cur, above, 3, a->w, out + 1);
}

/* ISA-L 2.30 does not give the same bytes wherever its stream state lies:
 * what its match finder keeps after the first rows changes with the address
 * of the isal_zstream in steps of 64 KiB, and now and then (4 of lesson 9's
 * 2,735 frames with the state one step further on) so does the stream, into
 * another one as valid. At one address it gives the same bytes in every
 * process. The heap, which ASLR moves from run to run, would give a frame
 * other bytes in another run; so the states are two mappings at fixed
 * addresses, and a file's name says which compresses it, so that a frame
 * always gets the same one and two frames can still be compressed at once.
 * Where such an address is taken (another mapping there) that state comes
 * from the heap, and only then can a PNG's bytes, never its pixels, change
 * from run to run. */
#define FAST_STATES 2
#define FAST_STATE_AT(i) ((uintptr_t)0x7a5000000000u + (uintptr_t)(i) * (16u << 20))
static struct fast_state {
    pthread_mutex_t mu;       /* one PNG at a time in this state */
    struct isal_zstream *z;   /* NULL until first used */
    uint8_t *level_buf, *out; /* its buffers, kept for the process's life */
    uint8_t *rows;            /* FAST_ROWS filtered rows, rows_size bytes */
    size_t rows_size;
} fast_states[FAST_STATES] = {{.mu = PTHREAD_MUTEX_INITIALIZER}, {.mu = PTHREAD_MUTEX_INITIALIZER}};

/* The state (with its buffers) for the file PATH, whose FAST_ROWS filtered
 * rows take ROWS_SIZE bytes, locked; NULL when none can be had. */
static struct fast_state *lock_state(const char *path, size_t rows_size)
{
    const char *base = strrchr(path, '/');
    unsigned sum = 0;
    for (const char *c = base ? base + 1 : path; *c; c++)
        sum += (unsigned char)*c; /* frame_00001.png, frame_00002.png: one, then the other */
    struct fast_state *st = &fast_states[sum % FAST_STATES];
    pthread_mutex_lock(&st->mu);
    if (!st->z) {
        const size_t size = (sizeof *st->z + 4095) / 4096 * 4096;
        void *want = (void *)FAST_STATE_AT(st - fast_states); // NOLINT(performance-no-int-to-ptr): the fixed address is the point
        void *p = mmap(want, size, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED_NOREPLACE, -1, 0);
        if (p != MAP_FAILED && p != want) { /* a kernel that does not know the flag */
            munmap(p, size);
            p = MAP_FAILED;
        }
        st->z = p != MAP_FAILED ? p : malloc(sizeof *st->z);
    }
    if (!st->level_buf)
        st->level_buf = malloc(ISAL_DEF_LVL2_DEFAULT);
    if (!st->out)
        st->out = malloc(FAST_OUT);
    if (st->rows_size < rows_size) {
        free(st->rows);
        st->rows = malloc(rows_size);
        st->rows_size = st->rows ? rows_size : 0;
    }
    if (!st->z || !st->level_buf || !st->out || !st->rows) {
        pthread_mutex_unlock(&st->mu);
        return NULL;
    }
    memset(st->z, 0, sizeof *st->z);
    return st;
}

static int encode_fast(png_structp png, png_infop info, FILE *f, const struct write_args *a,
                       struct fast_state *st)
{
    if (setjmp(png_jmpbuf(png)))
        return -1;
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)a->w, (png_uint_32)a->h, 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
    png_write_info(png, info);
    struct isal_zstream *z = st->z;
    isal_deflate_init(z);
    z->level = a->level == 1 ? 1 : 2;
    z->level_buf = st->level_buf;
    z->level_buf_size = ISAL_DEF_LVL2_DEFAULT;
    z->gzip_flag = IGZIP_ZLIB;
    z->flush = NO_FLUSH;
    z->next_out = st->out;
    z->avail_out = FAST_OUT;
    const size_t row = 1 + (size_t)a->w * 3;
    for (int y0 = 0; y0 < a->h; y0 += FAST_ROWS) {
        const int y1 = y0 + FAST_ROWS < a->h ? y0 + FAST_ROWS : a->h;
        for (int y = y0; y < y1; y++)
            filter_row(a, y, st->rows + (size_t)(y - y0) * row);
        z->next_in = st->rows;
        z->avail_in = (uint32_t)((size_t)(y1 - y0) * row);
        z->end_of_stream = y1 == a->h;
        for (;;) {
            if (isal_deflate(z) != COMP_OK)
                png_error(png, "ISA-L could not compress the rows");
            const int done = z->end_of_stream ? z->internal_state.state == ZSTATE_END
                                              : z->avail_in == 0;
            if (z->avail_out == 0 || (done && z->end_of_stream)) {
                png_write_chunk(png, (png_const_bytep) "IDAT", st->out, FAST_OUT - z->avail_out);
                z->next_out = st->out;
                z->avail_out = FAST_OUT;
            }
            if (done)
                break;
        }
    }
    png_write_chunk(png, (png_const_bytep) "IEND", NULL, 0);
    return 0;
}

/* 0 when A was written by encode_fast; 1 when it is not for it (another
 * filter or level) or its buffers could not be had: libpng's way then. */
static int try_fast(png_structp png, png_infop info, FILE *f, const struct write_args *a,
                    const char *path, int *rc)
{
    if (a->level < 1 || a->level > 3
        || (a->filter != KICK_PNG_FILTER_UP && a->filter != KICK_PNG_FILTER_NONE))
        return 1;
    struct fast_state *st = lock_state(path, (1 + (size_t)a->w * 3) * FAST_ROWS);
    if (!st)
        return 1;
    *rc = encode_fast(png, info, f, a, st);
    pthread_mutex_unlock(&st->mu);
    return 0;
}
#endif

int kick_png_write(const char *path, const uint8_t *rgb, int w, int h, int channels,
                   size_t stride, int level, enum kick_png_filter filter, char *err,
                   size_t errlen)
{
    struct png_ctx ctx = {err, errlen};
    if (w <= 0 || h <= 0 || !rgb || (channels != 3 && channels != 4)) {
        snprintf(err, errlen, "%s: bad picture %dx%dx%d", path, w, h, channels);
        return -1;
    }
    const struct write_args a = {rgb, w, h, channels, level < 0 ? 0 : level > 9 ? 9 : level,
                                 stride, filter};
    FILE *f = fopen(path, "wb");
    if (!f) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    /* A big stdio buffer: a frame is written in a handful of syscalls. */
    static const size_t bufsize = 1u << 20;
    char *iobuf = malloc(bufsize);
    if (iobuf)
        setvbuf(f, iobuf, _IOFBF, bufsize);

    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        snprintf(err, errlen, "%s: out of memory", path);
        png_destroy_write_struct(&png, &info);
        fclose(f);
        free(iobuf);
        return -1;
    }
    int rc = 0;
#if KICK_HAVE_ISAL
    if (try_fast(png, info, f, &a, path, &rc))
#endif
        rc = encode(png, info, f, &a);
    png_destroy_write_struct(&png, &info);
    if (rc) {
        fclose(f);
        free(iobuf);
        char tmp[256];
        snprintf(tmp, sizeof tmp, "%s", err);
        snprintf(err, errlen, "%s: %s", path, tmp);
        return -1;
    }
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        snprintf(err, errlen, "%s: write failed: %s", path, strerror(errno));
        free(iobuf);
        return -1;
    }
    free(iobuf);
    return 0;
}

int kick_png_read(const char *path, uint8_t **out, int *w, int *h, char *err, size_t errlen)
{
    struct png_ctx ctx = {err, errlen};
    *out = NULL;
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: %s", path, strerror(errno));
        return -1;
    }
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        snprintf(err, errlen, "%s: out of memory", path);
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return -1;
    }
    uint8_t *volatile pixels = NULL;
    FILE *volatile vf = f;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(vf);
        free(pixels);
        char tmp[256];
        snprintf(tmp, sizeof tmp, "%s", err);
        snprintf(err, errlen, "%s: %s", path, tmp);
        return -1;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    png_uint_32 pw = png_get_image_width(png, info), ph = png_get_image_height(png, info);
    int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
    if (depth == 16)
        png_set_strip_16(png);
    if (type == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if ((type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA) && depth < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (type == PNG_COLOR_TYPE_GRAY || type == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    if (type & PNG_COLOR_MASK_ALPHA)
        png_set_strip_alpha(png);
    png_read_update_info(png, info);
    if (png_get_rowbytes(png, info) != (size_t)pw * 3) {
        snprintf(err, errlen, "%s: unexpected pixel layout", path);
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return -1;
    }
    pixels = malloc((size_t)pw * ph * 3);
    if (!pixels) {
        snprintf(err, errlen, "%s: out of memory", path);
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return -1;
    }
    for (png_uint_32 y = 0; y < ph; y++)
        png_read_row(png, pixels + (size_t)y * pw * 3, NULL);
    png_read_end(png, NULL);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
    *out = pixels;
    *w = (int)pw;
    *h = (int)ph;
    return 0;
}
