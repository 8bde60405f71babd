/* theme.h - colours, palettes, line widths and font sizes of every picture.
 *
 * Read once at start-up from assets/theme.ini (see that file for the keys);
 * anything missing or wrong keeps its built-in default. Lengths are pixels
 * of a 1920x1080 picture and scale with the picture (kick_theme_scale).
 * Each field is listed once, in theme.c's table of keys (its section and
 * name in the file, its built-in value, its range), which fills the
 * built-in theme and reads the file; a new field is a member here and a
 * row there (a test fails on a field without one), and a line in
 * assets/theme.ini (a test holds the file to the table).
 */
#ifndef KICK_RENDER_THEME_H
#define KICK_RENDER_THEME_H

#include <stddef.h>
#include <stdint.h>

struct kick_color {
    uint8_t r, g, b, a;
};

#define KICK_THEME_MAP_STOPS 9  /* colours of the figures' colour map */
#define KICK_THEME_CATEGORIES 6 /* colours of their categories (then they repeat) */

struct kick_theme {
    struct {
        struct kick_color background, text, muted, title, rule;
        struct kick_color stance, swing, hip, actuated;
        struct kick_color leg_a, leg_b;          /* the walker's two physical legs, each its own */
        struct kick_color impulse, push, torque; /* heel-strike impulse, push-off, hip torque */
        struct kick_color floor, ground, floor_tick, footprint, trail;
        struct kick_color axis, grid, strike, cursor, fall, note_bg;
    } color;
    struct { /* the figures' palettes (sweep.png, fixpoint.png) */
        struct kick_color map[KICK_THEME_MAP_STOPS]; /* the colour map at 0, 1/8, ..., 1, linear
                                                        in between (viridis) */
        struct kick_color category[KICK_THEME_CATEGORIES]; /* categories, away from the map */
        struct kick_color undefined; /* cells without a value */
        struct kick_color mark;      /* over the map: the best cell's outline, reference points */
        struct kick_color hatch;     /* the lines across cells a reason left undefined */
        struct kick_color point;     /* fixpoint.png: eigenvalues, the return map's points */
        struct kick_color circle;    /* fixpoint.png: the unit circle */
    } figure;
    struct {
        double leg, glow, floor, floor_tick, trail, curve, axis, grid, tick, tick_length;
        double strike, dash, gap, cursor, rule;
        double outline; /* background edge around each leg, so two legs never merge */
        double arrow;   /* impulse arrows and the hip torque's arc */
    } line;
    struct {
        double title, heading, label, tick, readout, legend, note;
    } font;
    struct {
        double disc_max;    /* radius of the heaviest mass, in leg lengths */
        double disc_min;    /* px: no mass is drawn smaller */
        double trail_time;  /* s of simulated time the hip trail covers */
        double camera_time; /* s: width of the camera's smoothing window */
    } walker;
    struct {
        double hold;        /* s of playback the last frame is held */
        double future_fade; /* 0..1: how far the not-yet curve fades to the background */
    } anim;
};

/* The theme's fields, listed once (theme.c's table, in the manner of
 * lesson/keys.c): each one's section and key in the file, where it is in
 * struct kick_theme and how big, its built-in value and range. */
enum kick_theme_kind {
    KICK_THEME_COLOR,  /* #rrggbb or #rrggbbaa */
    KICK_THEME_COLORS, /* COUNT colours, one after the other */
    KICK_THEME_LENGTH, /* px at 1920 x 1080 */
    KICK_THEME_NUMBER  /* in the unit its comment says */
};
struct kick_theme_key {
    const char *section, *name;
    enum kick_theme_kind kind;
    size_t offset;             /* in struct kick_theme */
    size_t count;              /* colours of a COLORS key, else 1 */
    double lo, hi;             /* LENGTH, NUMBER: a file's value must lie in lo..hi */
    double value;              /* LENGTH, NUMBER: the built-in value */
    const uint32_t *rgb;       /* COLOR, COLORS: the built-in colours, 0xrrggbb (opaque) */
};
const struct kick_theme_key *kick_theme_keys(size_t *n);
/* The bytes of one of KEY's values (a colour's or a number's). */
size_t kick_theme_key_size(const struct kick_theme_key *key);

/* The built-in theme (the file in assets/ repeats it). */
void kick_theme_default(struct kick_theme *t);

/* Loads PATH over the defaults. Returns 0 when every line was understood,
 * else the number of problems with the first one described in WARN; a file
 * that is missing or not INI leaves the whole theme at its defaults. */
int kick_theme_load(struct kick_theme *t, const char *path, char *warn, size_t warnlen);

/* Parses "#rrggbb" or "#rrggbbaa". 0 or -1. */
int kick_color_parse(const char *s, struct kick_color *c);

/* Mixes A toward B by F (0: A, 1: B), alpha included. */
struct kick_color kick_color_mix(struct kick_color a, struct kick_color b, double f);

/* The theme in use (kick_render_init loads it; built-in until then). A
 * caller may put its own in place (it must outlive every scene). */
const struct kick_theme *kick_render_theme(void);
void kick_render_set_theme(const struct kick_theme *th);

/* Picture scale: 1 for 1920x1080, less for smaller pictures. */
double kick_theme_scale(int w, int h);

#endif
