/* module.c - the renderer's table of entry points (see module.h). */
#include "render/module.h"

#include "kick_config.h"

const struct kick_render_module kick_render_module_table = {
    .version = KICK_VERSION,
    .size = sizeof(struct kick_render_module),
    .init = kick_render_init,
    .shutdown = kick_render_shutdown,
    .run = kick_render_run,
    .lesson = kick_render_lesson,
    .fixpoint_png = kick_fixpoint_plot_png,
    .sweep_png = kick_sweep_plot_png,
    .sweep_palette = kick_sweep_plot_palette,
};
