/* theme.c - built-in theme and the INI reader (see theme.h). */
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

void kick_theme_default(struct kick_theme *t)
{
    memset(t, 0, sizeof *t);
    t->color.background = rgb(0xffffff);
    t->color.text = rgb(0x1a1a1a);
    t->color.muted = rgb(0x6b6b6b);
    t->color.title = rgb(0x111111);
    t->color.rule = rgb(0xd0d0d0);
    t->color.stance = rgb(0x000000);
    t->color.swing = rgb(0xd01c1c);
    t->color.hip = rgb(0x1f4e9c);
    t->color.actuated = rgb(0xffb300);
    t->color.leg_a = rgb(0x1b7837);
    t->color.leg_b = rgb(0x762a83);
    t->color.impulse = rgb(0xc51b7d);
    t->color.push = rgb(0xd95f02);
    t->color.torque = rgb(0x8c510a);
    t->color.floor = rgb(0x3a3a3a);
    t->color.ground = rgb(0xeeebe4);
    t->color.floor_tick = rgb(0x8c8c8c);
    t->color.footprint = rgb(0x5e554a);
    t->color.trail = rgb(0x1f4e9c);
    t->color.axis = rgb(0x333333);
    t->color.grid = rgb(0xe8e8e8);
    t->color.strike = rgb(0x8f8f8f);
    t->color.cursor = rgb(0x1f4e9c);
    t->color.fall = rgb(0xb00020);
    t->color.note_bg = rgb(0xfff4f4);

    t->line.leg = 7;
    t->line.glow = 22;
    t->line.floor = 3;
    t->line.floor_tick = 2;
    t->line.trail = 3;
    t->line.curve = 3;
    t->line.axis = 2;
    t->line.grid = 1;
    t->line.tick = 2;
    t->line.tick_length = 8;
    t->line.strike = 2;
    t->line.dash = 9;
    t->line.gap = 7;
    t->line.cursor = 2;
    t->line.rule = 2;
    t->line.outline = 3;
    t->line.arrow = 5;

    t->font.title = 44;
    t->font.heading = 30;
    t->font.label = 26;
    t->font.tick = 22;
    t->font.readout = 28;
    t->font.legend = 22;
    t->font.note = 30;

    t->walker.disc_max = 0.07;
    t->walker.disc_min = 5;
    t->walker.trail_time = 2.0;
    t->walker.camera_time = 0.5;

    t->anim.hold = 1.0;
    t->anim.future_fade = 0.8;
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

/* The keys, for the reader: section, name, where the value goes. */
enum kind { COLOR, LENGTH, NUMBER };
struct key {
    const char *section, *name;
    enum kind kind;
    size_t offset;
    double lo, hi;
};

#define C(name) {"color", #name, COLOR, offsetof(struct kick_theme, color.name), 0, 0}
#define L(name, lo, hi) {"line", #name, LENGTH, offsetof(struct kick_theme, line.name), lo, hi}
#define F(name) {"font", #name, LENGTH, offsetof(struct kick_theme, font.name), 4, 200}
#define W(sec, name, lo, hi) {#sec, #name, NUMBER, offsetof(struct kick_theme, sec.name), lo, hi}

static const struct key keys[] = {
    C(background), C(text), C(muted), C(title), C(rule), C(stance), C(swing), C(hip),
    C(actuated), C(leg_a), C(leg_b), C(impulse), C(push), C(torque), C(floor), C(ground), C(floor_tick), C(footprint), C(trail), C(axis),
    C(grid), C(strike), C(cursor), C(fall), C(note_bg),
    L(leg, 0.5, 60), L(glow, 0.5, 120), L(floor, 0.5, 30), L(floor_tick, 0.5, 30),
    L(trail, 0.5, 30), L(curve, 0.5, 30), L(axis, 0.5, 30), L(grid, 0.5, 30),
    L(tick, 0.5, 30), L(tick_length, 0, 60), L(strike, 0.5, 30), L(dash, 1, 100),
    L(gap, 1, 100), L(cursor, 0.5, 30), L(rule, 0, 30),
    L(outline, 0, 30), L(arrow, 0.5, 30),
    F(title), F(heading), F(label), F(tick), F(readout), F(legend), F(note),
    W(walker, disc_max, 0.005, 0.5), W(walker, disc_min, 0, 100),
    W(walker, trail_time, 0, 60), W(walker, camera_time, 0.01, 10),
    W(anim, hold, 0, 10), W(anim, future_fade, 0, 1),
};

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

static int on_key(void *user, const char *section, const char *name, const char *value)
{
    struct loader *ld = user;
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        const struct key *k = &keys[i];
        if (strcasecmp(k->section, section) || strcasecmp(k->name, name))
            continue;
        char *base = (char *)ld->t + k->offset;
        if (k->kind == COLOR) {
            struct kick_color c;
            if (kick_color_parse(value, &c))
                problem(ld, section, name, "not a colour (#rrggbb or #rrggbbaa); kept the default");
            else
                memcpy(base, &c, sizeof c);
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
