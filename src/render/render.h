/* render.h - pictures of runs: frame sequences and posters as PNG files.
 *
 * What render/ owns: GL drawing (gl.c) through one context interface
 * (gl_context.h, OSMesa's in gl_osmesa.c), primitives (canvas.c),
 * text (text.c), the theme (theme.c), the figure toolkit of rectangles,
 * margins, title bars, wrapped text, axes, ticks and legends (plot.c), a
 * run's curves (curve.c), the stick figure (walker.c), the scene of
 * one or more runs and the pictures it keeps between frames (scene.c), the
 * picture kinds, one file each (picture_*.c, listed in scene.c's table,
 * sharing picture.c), the frame loops (render.c), and the figures drawn
 * from a plain description (sweep_plot.c, fixpoint_plot.c). The encoder
 * threads and the PNG and video writers its frames go to are media/'s.
 * What it may include: sim/params.h (a run's settings), sim/trajectory.h
 * (what a run produced), media/ (the writers of its frames), io/paths.h
 * (output names), and itself. Nothing from analysis/ or cli/: a caller
 * above turns its results into a description (figure/sweep_figure.c for
 * sweeps). tests/layers checks it.
 *
 * Off-screen through one GL context per process (OSMesa's, gl_osmesa.c); PNG encoding runs on
 * encoder threads while the next frame renders, with a fixed number of
 * frame buffers in flight, so memory stays bounded however long the run.
 * Frames are deterministic: the same input gives byte-identical files.
 *
 * The frame clock: frame k (file frame_%05d.png with k + 1) shows the state
 * at t = k * dt, dt = 1 / (fps * slowdown) s of simulated time (the last
 * sample at that t); after the run's end the last state is held for the
 * theme's hold time (1 s of playback) with the run's reason written on it.
 */
#ifndef KICK_RENDER_H
#define KICK_RENDER_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "render/input.h"
#include "sim/params.h"
#include "sim/trajectory.h"

/* Creates the context, loads the theme (KICK_ASSETS/theme.ini, default
 * KICK_SOURCE_ROOT "/assets"; a missing or broken theme warns on stderr and
 * falls back to the built-in one) and the font ("DejaVu Sans" through
 * fontconfig). 0, or -1 with a message. Call once, from one thread. */
int kick_render_init(char *err, size_t errlen);
void kick_render_shutdown(void);

struct kick_render_status {
    volatile sig_atomic_t *stop; /* checked between frames (may be NULL) */
    int progress;                /* 1: a progress line on stderr */
};

/* Writes into DIR (exists, empty): walker/, phase/, angles/, slide/ (those
 * in params->render.pictures) with frame_00001.png..., poster.png, and
 * slide.mp4, slide.webm, slide.gif when asked (frames of the slide handed
 * to the video encoders as they are rendered: no PNG round trip). Returns 0, -1 with ERR on failure, 1 if *stop was set (partial
 * output; the caller throws DIR away). ST may be NULL. */
int kick_render_run(const char *lesson_title, const struct kick_render_run_input *run,
                    const char *dir, const struct kick_render_status *st, char *err,
                    size_t errlen);

/* The lesson's composite: the N runs side by side on one time base, each
 * on its own axes unless the first run's render.axes is shared, 16:9 (size
 * and fps from the first run's params); runs whose render.pictures is none
 * are left out (none left: nothing is written). PNG frames
 * into FRAMES_DIR/frame_00001.png ... (NULL: none) and the videos the first
 * run's render.pictures asks for into VIDEO_DIR/slide.mp4 ... (NULL: none),
 * each replacing the earlier file only once it is complete. Same return
 * convention as kick_render_run. */
int kick_render_lesson(const char *lesson_title, const struct kick_render_run_input *runs,
                       size_t n, const char *frames_dir, const char *video_dir,
                       const struct kick_render_status *st, char *err, size_t errlen);

/* Fills RGBA (4 * w * h bytes, rows top first) with the picture DESC
 * describes: 0, or -1 with a message. */
typedef int (*kick_render_fn)(const void *desc, uint8_t *rgba, char *err, size_t errlen);

/* Renders the W x H figure DESC with RENDER and writes it to DIR/NAME as a
 * PNG at zlib level COMPRESSION: the one render-to-file path of the
 * figures (fixpoint.png, sweep.png). Opens the GL context for the call
 * (and shuts it down again) when kick_render_init has not been called.
 * A failed render writes nothing. 0, or -1 with a message. */
int kick_render_figure_png(kick_render_fn render, const void *desc, int w, int h,
                           int compression, const char *dir, const char *name, char *err,
                           size_t errlen);

/* kick_render_lesson with PNG frames into DIR and no video. */
int kick_render_lesson_slide(const char *lesson_title, const struct kick_render_run_input *runs,
                             size_t n, const char *dir, const struct kick_render_status *st,
                             char *err, size_t errlen);

#endif
