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

#endif
