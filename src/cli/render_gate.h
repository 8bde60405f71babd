/* render_gate.h - the renderer, for the commands that draw.
 *
 * kick_cli_renderer returns the renderer's entry points (render/module.h).
 * In the kick program (built with KICK_RENDER_DLOPEN) the first call loads
 * the module kick-render.so from the folder the program is in, so a command
 * that draws nothing starts without loading OSMesa and FFmpeg; in the
 * kickcli library the tests link, the renderer is linked in and this is its
 * table. NULL, with the reason in ERR, when the module cannot be loaded. */
#ifndef KICK_CLI_RENDER_GATE_H
#define KICK_CLI_RENDER_GATE_H

#include <stddef.h>

#include "render/module.h"

const struct kick_render_module *kick_cli_renderer(char *err, size_t errlen);

/* For commands that draw several figures (kick sweep, kick fixpoint): the
 * first figure makes the renderer's GL context (R->init) and keeps it, so
 * the next ones do not make it again, have llvmpipe compile its shaders
 * again, and destroy it (5 x 0.03-0.08 s of lesson 5's sweeps); the
 * command releases it when it is done. When the context cannot be made,
 * nothing is held: the figure then makes its own attempt and says why, as
 * it always did. */
void kick_cli_render_hold(const struct kick_render_module *R);
void kick_cli_render_release(void);

/* The renderer for a command's figures (figure/): 0 with *R, held as
 * above, or with *R NULL in a build without the renderer (the figure then
 * draws nothing and says so); -1 with the reason in ERR when it cannot be
 * loaded. */
int kick_cli_figure_renderer(const struct kick_render_module **R, char *err, size_t errlen);

#endif
