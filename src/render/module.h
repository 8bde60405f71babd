/* module.h - the renderer's entry points as one table.
 *
 * The kick program loads the renderer (OSMesa with LLVM, FreeType, and
 * FFmpeg's codecs: over 140 shared libraries, 0.2 s to load) only when it
 * first draws, from the module kick-render.so beside it
 * (cli/render_gate.h); a run with --no-pictures, `kick check` or `kick keys`
 * never loads it. The module exports this table and nothing else is looked
 * up in it, so the cli calls the renderer through these pointers whether it
 * was loaded or linked in (the tests link it). */
#ifndef KICK_RENDER_MODULE_H
#define KICK_RENDER_MODULE_H

#include <stddef.h>

#include "render/fixpoint_plot.h"
#include "render/render.h"
#include "render/sweep_plot.h"

/* What the table's name is in the module (dlsym). */
#define KICK_RENDER_MODULE_SYMBOL "kick_render_module_table"

struct kick_render_module {
    const char *version; /* KICK_VERSION of the build: a module of another build is refused */
    size_t size;         /* sizeof (struct kick_render_module) of that build */
    int (*init)(char *err, size_t errlen);                     /* kick_render_init */
    void (*shutdown)(void);                                    /* kick_render_shutdown */
    int (*run)(const char *lesson_title, const struct kick_render_run_input *run,
               const char *dir, const struct kick_render_status *st, char *err,
               size_t errlen);                                 /* kick_render_run */
    int (*lesson)(const char *lesson_title, const struct kick_render_run_input *runs, size_t n,
                  const char *frames_dir, const char *video_dir,
                  const struct kick_render_status *st, char *err,
                  size_t errlen);                              /* kick_render_lesson */
    int (*fixpoint_png)(const struct kick_gait_figure *f, const char *dir, char *err,
                        size_t errlen);                        /* kick_fixpoint_plot_png */
    int (*sweep_png)(const struct kick_figure *f, const char *dir, char *err,
                     size_t errlen);                           /* kick_sweep_plot_png */
    struct kick_color (*sweep_palette)(size_t k);              /* kick_sweep_plot_palette */
};

extern const struct kick_render_module kick_render_module_table;

#endif
