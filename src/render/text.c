/* text.c - fontconfig, FreeType, glyph atlas, layout (see text.h). */
#include "render/text.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct glyph {
    int used;
    int face, px;
    unsigned cp;
    int ax, ay, w, h;   /* atlas rectangle */
    int left, top;      /* bitmap offset from the pen on the baseline (top: up) */
    double advance;     /* px */
    unsigned index;     /* FreeType glyph index, for kerning */
};

#define CACHE_SIZE 8192 /* power of two */

static struct {
    FT_Library lib;
    FT_Face face[KICK_FACE_COUNT];
    char file[KICK_FACE_COUNT][512];
    int cur_px[KICK_FACE_COUNT];
    struct glyph *cache;
    size_t cached;
    int atlas, shelf_x, shelf_y, shelf_h;
    int full_warned;
} t;

unsigned kick_utf8_next(const char **sp)
{
    const unsigned char *s = (const unsigned char *)*sp;
    unsigned c = s[0], cp;
    int n;
    if (c < 0x80) { cp = c; n = 1; }
    else if ((c & 0xe0) == 0xc0) { cp = c & 0x1f; n = 2; }
    else if ((c & 0xf0) == 0xe0) { cp = c & 0x0f; n = 3; }
    else if ((c & 0xf8) == 0xf0) { cp = c & 0x07; n = 4; }
    else { *sp += 1; return 0xfffd; }
    for (int i = 1; i < n; i++) {
        if ((s[i] & 0xc0) != 0x80) {
            *sp += i;
            return 0xfffd;
        }
        cp = (cp << 6) | (s[i] & 0x3f);
    }
    *sp += n;
    return cp;
}

static int find_font(const char *name, char *out, size_t outlen, char *err, size_t errlen)
{
    FcPattern *pat = FcNameParse((const FcChar8 *)name);
    if (!pat) {
        snprintf(err, errlen, "fontconfig: cannot parse \"%s\"", name);
        return -1;
    }
    FcConfigSubstitute(NULL, pat, FcMatchPattern);
    FcDefaultSubstitute(pat);
    FcResult res = FcResultNoMatch;
    FcPattern *m = FcFontMatch(NULL, pat, &res);
    FcPatternDestroy(pat);
    FcChar8 *file = NULL, *family = NULL;
    if (!m || FcPatternGetString(m, FC_FILE, 0, &file) != FcResultMatch) {
        snprintf(err, errlen, "fontconfig: no font for \"%s\" (install fonts-dejavu-core)", name);
        if (m)
            FcPatternDestroy(m);
        return -1;
    }
    if (FcPatternGetString(m, FC_FAMILY, 0, &family) == FcResultMatch &&
        strncmp((const char *)family, "DejaVu Sans", 11) != 0)
        fprintf(stderr, "kick: warning: \"%s\" is not installed; using %s (%s)\n", name,
                (const char *)family, (const char *)file);
    snprintf(out, outlen, "%s", (const char *)file);
    FcPatternDestroy(m);
    return 0;
}

int kick_text_init(char *err, size_t errlen)
{
    if (t.lib)
        return 0;
    if (!FcInit()) {
        snprintf(err, errlen, "fontconfig: cannot initialise");
        return -1;
    }
    static const char *names[KICK_FACE_COUNT] = {"DejaVu Sans", "DejaVu Sans:bold"};
    for (int f = 0; f < KICK_FACE_COUNT; f++)
        if (find_font(names[f], t.file[f], sizeof t.file[f], err, errlen))
            return -1;
    if (FT_Init_FreeType(&t.lib)) {
        snprintf(err, errlen, "FreeType: cannot initialise");
        t.lib = NULL;
        return -1;
    }
    for (int f = 0; f < KICK_FACE_COUNT; f++) {
        if (FT_New_Face(t.lib, t.file[f], 0, &t.face[f])) {
            snprintf(err, errlen, "FreeType: cannot open %s", t.file[f]);
            kick_text_shutdown();
            return -1;
        }
        t.cur_px[f] = 0;
    }
    t.cache = calloc(CACHE_SIZE, sizeof *t.cache);
    if (!t.cache) {
        snprintf(err, errlen, "out of memory");
        kick_text_shutdown();
        return -1;
    }
    t.atlas = kick_gl_atlas_size();
    t.shelf_x = t.shelf_y = t.shelf_h = 0;
    t.cached = 0;
    t.full_warned = 0;
    return 0;
}

void kick_text_shutdown(void)
{
    for (int f = 0; f < KICK_FACE_COUNT; f++)
        if (t.face[f])
            FT_Done_Face(t.face[f]);
    if (t.lib)
        FT_Done_FreeType(t.lib);
    free(t.cache);
    memset(&t, 0, sizeof t);
}

static int size_px(double px)
{
    int p = (int)lround(px);
    return p < 4 ? 4 : p > 400 ? 400 : p;
}

static void set_size(int face, int px)
{
    if (t.cur_px[face] != px) {
        FT_Set_Pixel_Sizes(t.face[face], 0, (FT_UInt)px);
        t.cur_px[face] = px;
    }
}

/* Finds room in the atlas (shelves, one pixel apart). */
static int place(int w, int h, int *x, int *y)
{
    if (w + 2 > t.atlas || h + 2 > t.atlas)
        return -1;
    if (t.shelf_x + w + 1 > t.atlas) {
        t.shelf_y += t.shelf_h + 1;
        t.shelf_x = 0;
        t.shelf_h = 0;
    }
    if (t.shelf_y + h + 1 > t.atlas)
        return -1;
    *x = t.shelf_x + 1;
    *y = t.shelf_y + 1;
    t.shelf_x += w + 1;
    if (h > t.shelf_h)
        t.shelf_h = h;
    return 0;
}

static const struct glyph *get_glyph(int face, int px, unsigned cp)
{
    if (!t.lib)
        return NULL;
    size_t hsh = ((size_t)cp * 2654435761u) ^ ((size_t)px * 40503u) ^ ((size_t)face * 977u);
    size_t i = hsh & (CACHE_SIZE - 1);
    for (;;) {
        struct glyph *g = &t.cache[i];
        if (!g->used)
            break;
        if (g->cp == cp && g->px == px && g->face == face)
            return g;
        i = (i + 1) & (CACHE_SIZE - 1);
    }
    if (t.cached + 1 >= CACHE_SIZE * 3 / 4)
        return NULL;
    set_size(face, px);
    FT_Face f = t.face[face];
    unsigned index = FT_Get_Char_Index(f, cp);
    if (FT_Load_Glyph(f, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT))
        return NULL;
    FT_GlyphSlot s = f->glyph;
    struct glyph *g = &t.cache[i];
    memset(g, 0, sizeof *g);
    g->face = face;
    g->px = px;
    g->cp = cp;
    g->index = index;
    g->advance = s->advance.x / 64.0;
    g->left = s->bitmap_left;
    g->top = s->bitmap_top;
    g->w = (int)s->bitmap.width;
    g->h = (int)s->bitmap.rows;
    if (g->w > 0 && g->h > 0) {
        if (place(g->w, g->h, &g->ax, &g->ay)) {
            if (!t.full_warned++)
                fprintf(stderr, "kick: warning: the glyph atlas is full; some text is missing\n");
            g->w = g->h = 0;
        } else {
            uint8_t *buf = malloc((size_t)g->w * g->h);
            if (!buf) {
                g->w = g->h = 0;
            } else {
                for (int r = 0; r < g->h; r++)
                    memcpy(buf + (size_t)r * g->w, s->bitmap.buffer + (ptrdiff_t)r * s->bitmap.pitch,
                           (size_t)g->w);
                kick_gl_atlas_upload(g->ax, g->ay, g->w, g->h, buf);
                free(buf);
            }
        }
    }
    g->used = 1;
    t.cached++;
    return g;
}

void kick_text_metrics(enum kick_face face, double px, double *ascent, double *descent, double *cap)
{
    int p = size_px(px);
    if (!t.lib) {
        if (ascent) *ascent = 0.93 * p;
        if (descent) *descent = 0.24 * p;
        if (cap) *cap = 0.73 * p;
        return;
    }
    set_size(face, p);
    FT_Size_Metrics *m = &t.face[face]->size->metrics;
    if (ascent) *ascent = m->ascender / 64.0;
    if (descent) *descent = -m->descender / 64.0;
    if (cap) {
        const struct glyph *g = get_glyph(face, p, 'H');
        *cap = g ? g->top : 0.73 * p;
    }
}

/* Lays S out from pen (0, 0) on the baseline; calls EMIT for each glyph. */
typedef void (*emit_fn)(void *user, const struct glyph *g, double x, double y);

static double layout(int face, int px, const char *s, emit_fn emit, void *user)
{
    double pen = 0;
    unsigned prev_index = 0;
    const struct glyph *prev = NULL;
    double prev_x = 0;
    int kern = t.lib && FT_HAS_KERNING(t.face[face]);
    while (*s) {
        unsigned cp = kick_utf8_next(&s);
        if (cp == 0x0307) { /* combining dot above the previous glyph */
            const struct glyph *d = get_glyph(face, px, cp);
            if (d && prev && d->w > 0) {
                double cx = prev_x + prev->left + prev->w * 0.5;
                double top = prev->top + 0.08 * px; /* gap above the glyph's ink */
                double gx = floor(cx - d->w * 0.5 + 0.5);
                /* emit expects the pen: undo the glyph's own offsets. */
                if (emit)
                    emit(user, d, gx - d->left, -(top + d->h) + d->top);
            }
            continue;
        }
        const struct glyph *g = get_glyph(face, px, cp);
        if (!g)
            continue;
        if (kern && prev_index && g->index) {
            FT_Vector k;
            set_size(face, px);
            if (!FT_Get_Kerning(t.face[face], prev_index, g->index, FT_KERNING_DEFAULT, &k))
                pen += k.x / 64.0;
        }
        double gx = floor(pen + 0.5);
        if (emit)
            emit(user, g, gx, 0);
        prev = g;
        prev_x = gx;
        prev_index = g->index;
        pen += g->advance;
    }
    return pen;
}

double kick_text_width(enum kick_face face, double px, const char *s)
{
    return layout(face, size_px(px), s, NULL, NULL);
}

struct draw_ctx {
    struct kick_canvas *c;
    double ox, oy;
    struct kick_color col;
    struct kick_text_box *box;
};

/* Every glyph's quad lands on whole pixels (the pens are rounded already; the
 * dot above a letter is not): its quad then covers the atlas texel for texel,
 * which gl.c's nearest sampling needs, and the glyph is drawn as FreeType
 * rasterised it. */
static void emit_glyph(void *user, const struct glyph *g, double x, double y)
{
    struct draw_ctx *d = user;
    if (g->w <= 0 || g->h <= 0)
        return;
    double x0 = d->ox + floor(x + 0.5) + g->left, y0 = d->oy + floor(y + 0.5) - g->top;
    double x1 = x0 + g->w, y1 = y0 + g->h;
    double inv = 1.0 / t.atlas;
    if (d->c)
        kick_canvas_glyph(d->c, x0, y0, x1, y1, g->ax * inv, g->ay * inv, (g->ax + g->w) * inv,
                          (g->ay + g->h) * inv, d->col);
    struct kick_text_box *b = d->box;
    if (b->x1 <= b->x0) {
        b->x0 = x0; b->y0 = y0; b->x1 = x1; b->y1 = y1;
    } else {
        if (x0 < b->x0) b->x0 = x0;
        if (y0 < b->y0) b->y0 = y0;
        if (x1 > b->x1) b->x1 = x1;
        if (y1 > b->y1) b->y1 = y1;
    }
}

double kick_text_line_height(enum kick_face face, double px)
{
    double a, d;
    kick_text_metrics(face, px, &a, &d, NULL);
    return a + d;
}

void kick_text_draw(struct kick_canvas *c, enum kick_face face, double px, double x, double y,
                    enum kick_halign ha, enum kick_valign va, struct kick_color col,
                    const char *s, struct kick_text_box *box)
{
    int p = size_px(px);
    struct kick_text_box local = {0, 0, 0, 0, 0};
    double w = 0;
    if (ha != KICK_LEFT)
        w = layout(face, p, s, NULL, NULL);
    double asc, desc, cap;
    kick_text_metrics(face, p, &asc, &desc, &cap);
    double ox = ha == KICK_CENTER ? x - w * 0.5 : ha == KICK_RIGHT ? x - w : x;
    double oy = va == KICK_TOP ? y + asc : va == KICK_MIDDLE ? y + cap * 0.5
              : va == KICK_BOTTOM ? y - desc : y;
    struct draw_ctx d = {c, floor(ox + 0.5), floor(oy + 0.5), col, &local};
    local.advance = layout(face, p, s, emit_glyph, &d);
    if (box)
        *box = local;
}

double kick_text_fit_size(enum kick_face f, double px, const char *s, double maxw)
{
    double fs = round(px);
    while (kick_text_width(f, fs, s) > maxw && fs - 1 >= 0.6 * px)
        fs -= 1;
    return fs;
}

void kick_text_fit(struct kick_canvas *c, enum kick_face f, double px, double x, double y,
                     enum kick_halign ha, enum kick_valign va, struct kick_color col,
                     const char *s, double maxw)
{
    double fs = kick_text_fit_size(f, px, s, maxw);
    char buf[512];
    snprintf(buf, sizeof buf, "%s", s);
    while (kick_text_width(f, fs, buf) > maxw) {
        size_t len = strlen(buf);
        if (len < 4)
            break;
        /* Drop the last code point (before any ellipsis) and end with one. */
        size_t cut = len;
        if (cut >= 3 && strcmp(buf + len - 3, "\u2026") == 0)
            cut = len - 3;
        while (cut > 0) {
            cut--;
            if (((unsigned char)buf[cut] & 0xc0) != 0x80)
                break;
        }
        strcpy(buf + cut, "\u2026");
    }
    kick_text_draw(c, f, fs, x, y, ha, va, col, buf, NULL);
}
