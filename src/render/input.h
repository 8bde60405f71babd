/* input.h - what the renderer is given of one run: the scene (scene.h) is
 * built from these and the entry points (render.h) take them. A header of
 * its own, so that the scene need not include the entry points that use it.
 */
#ifndef KICK_RENDER_INPUT_H
#define KICK_RENDER_INPUT_H

#include "sim/params.h"
#include "sim/trajectory.h"

struct kick_render_run_input {
    const char *name;                 /* the run's name (its folder) */
    const struct kick_params *params; /* its settings */
    const struct kick_trajectory *tr; /* what it did */
    const char *label;                /* what it changes, e.g. "η = 0" (NULL: nothing) */
};

#endif
