/* theme.c - the theme's table of keys, the built-in theme it gives and the
 * INI reader that reads a file over it (see theme.h). */
#include "render/theme.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "lesson/ini.h"

static struct kick_color rgb(unsigned v)
{
    struct kick_color c = {(uint8_t)(v >> 16), (uint8_t)(v >> 8), (uint8_t)v, 255};
    return c;
}

int kick_color_parse(const char *s, struct kick_color *c)
{
    while (*s == ' ' || *s == '\t')
        s++;
    if (*s != '#')
        return -1;
    s++;
    size_t n = strspn(s, "0123456789abcdefABCDEF");
    const char *rest = s + n;
    while (*rest == ' ' || *rest == '\t')
        rest++;
    if ((n != 6 && n != 8) || *rest)
        return -1;
    unsigned long v = strtoul(s, NULL, 16);
    if (n == 6)
        v = (v << 8) | 0xff;
    c->r = (uint8_t)(v >> 24);
    c->g = (uint8_t)(v >> 16);
    c->b = (uint8_t)(v >> 8);
    c->a = (uint8_t)v;
    return 0;
}

struct kick_color kick_color_mix(struct kick_color a, struct kick_color b, double f)
{
    if (f < 0)
        f = 0;
    if (f > 1)
        f = 1;
    struct kick_color c;
    c.r = (uint8_t)lround(a.r + (b.r - a.r) * f);
    c.g = (uint8_t)lround(a.g + (b.g - a.g) * f);
    c.b = (uint8_t)lround(a.b + (b.b - a.b) * f);
    c.a = (uint8_t)lround(a.a + (b.a - a.a) * f);
    return c;
}

/* The theme kick_render_set_theme put in place (NULL: the built-in one). */
static const struct kick_theme *g_theme_ptr;

const struct kick_theme *kick_render_theme(void)
{
    static struct kick_theme builtin;
    static int have;
    if (g_theme_ptr)
        return g_theme_ptr;
    if (!have) {
        kick_theme_default(&builtin);
        have = 1;
    }
    return &builtin;
}

void kick_render_set_theme(const struct kick_theme *th) { g_theme_ptr = th; }

double kick_theme_scale(int w, int h)
{
    double s = fmin(w / 1920.0, h / 1080.0);
    return s > 0.05 ? s : 0.05;
}

/* ------------------------------------------------------------------ */
/* The theme's fields, listed once                                     */

#define C(sec, name, v) \
    {#sec, #name, KICK_THEME_COLOR, offsetof(struct kick_theme, sec.name), 1, 0, 0, 0, \
     (const uint32_t[]){v}}
#define CS(sec, name, ...) \
    {#sec, #name, KICK_THEME_COLORS, offsetof(struct kick_theme, sec.name), \
     sizeof((const uint32_t[]){__VA_ARGS__}) / sizeof(uint32_t), 0, 0, 0, \
     (const uint32_t[]){__VA_ARGS__}}
#define L(name, v, lo, hi) \
    {"line", #name, KICK_THEME_LENGTH, offsetof(struct kick_theme, line.name), 1, lo, hi, v, NULL}
#define F(name, v) \
    {"font", #name, KICK_THEME_LENGTH, offsetof(struct kick_theme, font.name), 1, 4, 200, v, NULL}
#define W(sec, name, v, lo, hi) \
    {#sec, #name, KICK_THEME_NUMBER, offsetof(struct kick_theme, sec.name), 1, lo, hi, v, NULL}

/* Every field of struct kick_theme, its built-in value and the range a
 * file's value must lie in (tests/render/test_render.c checks that the
 * rows cover the struct, and that assets/theme.ini says what they say). */
static const struct kick_theme_key keys[] = {
    C(color, background, 0xffffff), C(color, text, 0x1a1a1a), C(color, muted, 0x6b6b6b),
    C(color, title, 0x111111), C(color, rule, 0xd0d0d0), C(color, stance, 0x000000),
    C(color, swing, 0xd01c1c), C(color, hip, 0x1f4e9c), C(color, actuated, 0xffb300),
    C(color, leg_a, 0x1b7837), C(color, leg_b, 0x762a83), C(color, impulse, 0xc51b7d),
    C(color, push, 0xd95f02), C(color, torque, 0x8c510a), C(color, floor, 0x3a3a3a),
    C(color, ground, 0xeeebe4), C(color, floor_tick, 0x8c8c8c), C(color, footprint, 0x5e554a),
    C(color, trail, 0x1f4e9c), C(color, axis, 0x333333), C(color, grid, 0xe8e8e8),
    C(color, strike, 0x8f8f8f), C(color, cursor, 0x1f4e9c), C(color, fall, 0xb00020),
    C(color, note_bg, 0xfff4f4),
    /* viridis (perceptually uniform, readable in grey and by most
     * colour-blind readers) */
    CS(figure, map, 0x440154, 0x472d7b, 0x3b528b, 0x2c728e, 0x21908c, 0x27ad81, 0x5dc863,
       0xaadc32, 0xfde725),
    /* away from viridis' purple-blue-green-yellow path (each at least 90
     * apart in RGB from every colour of the map; a test holds them to it),
     * so that a category is never read as a value: Okabe-Ito's sky blue,
     * vermillion and reddish purple, a brown, Tol's purple and pale pink */
    CS(figure, category, 0x56b4e9, 0xd55e00, 0xcc79a7, 0x884411, 0xaa3377, 0xffaabb),
    C(figure, undefined, 0xc4c4c4), C(figure, mark, 0x111111), C(figure, hatch, 0x6e6e6e),
    C(figure, point, 0xd55e00), /* Okabe-Ito vermillion */
    C(figure, circle, 0x0072b2), /* Okabe-Ito blue */
    L(leg, 7, 0.5, 60), L(glow, 22, 0.5, 120), L(floor, 3, 0.5, 30), L(floor_tick, 2, 0.5, 30),
    L(trail, 3, 0.5, 30), L(curve, 3, 0.5, 30), L(axis, 2, 0.5, 30), L(grid, 1, 0.5, 30),
    L(tick, 2, 0.5, 30), L(tick_length, 8, 0, 60), L(strike, 2, 0.5, 30), L(dash, 9, 1, 100),
    L(gap, 7, 1, 100), L(cursor, 2, 0.5, 30), L(rule, 2, 0, 30), L(outline, 3, 0, 30),
    L(arrow, 5, 0.5, 30),
    F(title, 44), F(heading, 30), F(label, 26), F(tick, 22), F(readout, 28), F(legend, 22),
    F(note, 30),
    W(walker, disc_max, 0.07, 0.005, 0.5), W(walker, disc_min, 5, 0, 100),
    W(walker, trail_time, 2.0, 0, 60), W(walker, camera_time, 0.5, 0.01, 10),
    W(anim, hold, 1.0, 0, 10), W(anim, future_fade, 0.8, 0, 1),
};

const struct kick_theme_key *kick_theme_keys(size_t *n)
{
    *n = sizeof keys / sizeof keys[0];
    return keys;
}

size_t kick_theme_key_size(const struct kick_theme_key *key)
{
    return key->kind == KICK_THEME_COLOR || key->kind == KICK_THEME_COLORS
               ? sizeof(struct kick_color)
               : sizeof(double);
}

void kick_theme_default(struct kick_theme *t)
{
    memset(t, 0, sizeof *t);
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        const struct kick_theme_key *k = &keys[i];
        char *at = (char *)t + k->offset;
        if (k->kind == KICK_THEME_LENGTH || k->kind == KICK_THEME_NUMBER) {
            memcpy(at, &k->value, sizeof k->value);
            continue;
        }
        for (size_t j = 0; j < k->count; j++) {
            const struct kick_color c = rgb(k->rgb[j]);
            memcpy(at + j * sizeof c, &c, sizeof c);
        }
    }
}

struct loader {
    struct kick_theme *t;
    int problems;
    const char *path;
    char *warn;
    size_t warnlen;
};

static void problem(struct loader *ld, const char *section, const char *name, const char *what)
{
    if (ld->problems++ == 0 && ld->warn && ld->warnlen)
        snprintf(ld->warn, ld->warnlen, "%s: [%s] %s: %s", ld->path, section, name, what);
}

/* KEY's colours from VALUE (COUNT of them, apart by blanks) into AT. 0, or -1. */
static int read_colors(const char *value, const struct kick_theme_key *key, char *at)
{
    char buf[512];
    snprintf(buf, sizeof buf, "%s", value);
    size_t n = 0;
    struct kick_color c[KICK_THEME_MAP_STOPS > KICK_THEME_CATEGORIES ? KICK_THEME_MAP_STOPS
                                                                     : KICK_THEME_CATEGORIES];
    for (char *save = NULL, *w = strtok_r(buf, " \t", &save); w; w = strtok_r(NULL, " \t", &save))
        if (n >= key->count || n >= sizeof c / sizeof c[0] || kick_color_parse(w, &c[n++]))
            return -1;
    if (n != key->count)
        return -1;
    memcpy(at, c, n * sizeof c[0]);
    return 0;
}

static int on_key(void *user, const char *section, const char *name, const char *value)
{
    struct loader *ld = user;
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        const struct kick_theme_key *k = &keys[i];
        if (strcasecmp(k->section, section) || strcasecmp(k->name, name))
            continue;
        char *base = (char *)ld->t + k->offset;
        if (k->kind == KICK_THEME_COLOR) {
            struct kick_color c;
            if (kick_color_parse(value, &c))
                problem(ld, section, name, "not a colour (#rrggbb or #rrggbbaa); kept the default");
            else
                memcpy(base, &c, sizeof c);
        } else if (k->kind == KICK_THEME_COLORS) {
            if (read_colors(value, k, base))
                problem(ld, section, name, "not the right number of colours (#rrggbb or "
                                           "#rrggbbaa, apart by blanks); kept the default");
        } else {
            char *end;
            double v = strtod(value, &end);
            while (*end == ' ' || *end == '\t')
                end++;
            if (end == value || *end || !isfinite(v))
                problem(ld, section, name, "not a number; kept the default");
            else if (v < k->lo || v > k->hi)
                problem(ld, section, name, "out of range; kept the default");
            else
                memcpy(base, &v, sizeof v);
        }
        return 1;
    }
    problem(ld, section, name, "unknown key, ignored");
    return 1;
}

static char *read_line(char *line, int size, void *f)
{
    return fgets(line, size, f);
}

int kick_theme_load(struct kick_theme *t, const char *path, char *warn, size_t warnlen)
{
    kick_theme_default(t);
    if (warn && warnlen)
        warn[0] = 0;
    struct kick_theme tmp = *t;
    struct loader ld = {&tmp, 0, path, warn, warnlen};
    FILE *f = fopen(path, "r");
    int rc = f ? kick_ini_parse(read_line, f, on_key, &ld) : -1;
    if (f)
        fclose(f);
    if (rc < 0) {
        if (warn && warnlen)
            snprintf(warn, warnlen, "%s: cannot read the theme; using the built-in one", path);
        return 1;
    }
    if (rc > 0) {
        if (warn && warnlen)
            snprintf(warn, warnlen, "%s:%d: not INI; using the built-in theme", path, rc);
        return 1;
    }
    *t = tmp;
    return ld.problems;
}
