/* theme.h - colours, line widths and font sizes of every picture.
 *
 * Read once at start-up from assets/theme.ini (see that file for the keys);
 * anything missing or wrong keeps its built-in default. Lengths are pixels
 * of a 1920x1080 picture and scale with the picture (kick_theme_scale).
 */
#ifndef KICK_RENDER_THEME_H
#define KICK_RENDER_THEME_H

#include <stddef.h>
#include <stdint.h>

struct kick_color {
    uint8_t r, g, b, a;
};

struct kick_theme {
    struct {
        struct kick_color background, text, muted, title, rule;
        struct kick_color stance, swing, hip, actuated;
        struct kick_color leg_a, leg_b;          /* the walker's two physical legs, each its own */
        struct kick_color impulse, push, torque; /* heel-strike impulse, push-off, hip torque */
        struct kick_color floor, ground, floor_tick, footprint, trail;
        struct kick_color axis, grid, strike, cursor, fall, note_bg;
    } color;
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
